#!/usr/bin/env bash
# One shard of a VELOS Monte Carlo batch, as one task of a Slurm job array (docs/slurm.md).
#
#   sbatch --array=0-$((K-1)) tools/slurm/velos-batch.sbatch SCENE RUNS OUT [velos-sim batch options]
#
# Task i of K runs `velos-sim batch SCENE --runs RUNS --shard (i+1)/K --out OUT/shards/shard-(i+1)`
# with as many threads as the task has CPUs. OUT must be on a file system every node sees.
# velos-sim is $VELOS_SIM, else the one on PATH. tools/slurm/submit-batch.sh submits the array
# and the merge after it.
#SBATCH --job-name=velos-batch
#SBATCH --cpus-per-task=1
set -euo pipefail

fail() { echo "velos-batch.sbatch: $*" >&2; exit 2; }
[ $# -ge 3 ] || fail "usage: sbatch --array=0-(K-1) velos-batch.sbatch SCENE RUNS OUT [velos-sim batch options]"
scene=$1 runs=$2 out=$3
shift 3
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || fail "not a task of a job array: submit with sbatch --array=0-(K-1)"
sim=${VELOS_SIM:-$(command -v velos-sim || true)}
[ -x "$sim" ] || fail "velos-sim not found: set VELOS_SIM to its path"

index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))
count=${SLURM_ARRAY_TASK_COUNT:?}
mkdir -p "$out/shards"
echo "velos-batch.sbatch: shard $index/$count of $scene on $(hostname), ${SLURM_CPUS_PER_TASK:-1} threads" >&2
exec "$sim" batch "$scene" --runs "$runs" --shard "$index/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$out/shards/shard-$index" "$@"
