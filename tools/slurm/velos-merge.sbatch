#!/usr/bin/env bash
# Merges the shards of a batch that velos-batch.sbatch ran into OUT/merged, which is then exactly
# what one unsharded `velos-sim batch` writes (docs/slurm.md). Submit it to run after the array:
#
#   sbatch --dependency=afterok:ARRAY_JOB --kill-on-invalid-dep=yes tools/slurm/velos-merge.sbatch OUT K
#SBATCH --job-name=velos-merge
#SBATCH --cpus-per-task=1
set -euo pipefail

fail() { echo "velos-merge.sbatch: $*" >&2; exit 2; }
[ $# -eq 2 ] || fail "usage: sbatch velos-merge.sbatch OUT K"
out=$1 count=$2
sim=${VELOS_SIM:-$(command -v velos-sim || true)}
[ -x "$sim" ] || fail "velos-sim not found: set VELOS_SIM to its path"
shards=()
for i in $(seq 1 "$count"); do
  [ -d "$out/shards/shard-$i" ] || fail "shard $i of $count is missing ($out/shards/shard-$i)"
  shards+=("$out/shards/shard-$i")
done
exec "$sim" merge "${shards[@]}" --out "$out/merged"
