#!/usr/bin/env bash
# Submits a VELOS Monte Carlo batch to Slurm: a job array of K shards, then a merge that runs when
# every shard has succeeded (docs/slurm.md).
#
#   tools/slurm/submit-batch.sh SCENE --runs N --shards K --out DIR [options] [-- velos-sim batch options]
#
# Options:
#   --cpus C        CPUs (velos-sim threads) per shard (default 1)
#   --partition P   Slurm partition (default: the cluster's default)
#   --time T        time limit of each job, as sbatch --time takes it (default: the partition's)
#   --wait          wait for the merge to end; exit with its status
#   --sim PATH      velos-sim to run (default: build/server/velos-sim beside this script, else PATH)
#
# Results: DIR/merged (what `velos-sim batch` writes), DIR/shards/shard-I, DIR/logs/*.out.
# DIR must be on a file system that every node sees.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
usage() { sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
fail() { echo "submit-batch: $*" >&2; exit 2; }

scene="" runs="" shards="" out="" cpus=1 partition="" time_limit="" wait=0
sim="${VELOS_SIM:-}"
[ -z "$sim" ] && [ -x "$here/../../build/server/velos-sim" ] && sim="$(cd "$here/../../build/server" && pwd)/velos-sim"
[ -z "$sim" ] && sim="$(command -v velos-sim || true)"
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --runs) runs=${2:?--runs needs a value}; shift 2 ;;
    --shards) shards=${2:?--shards needs a value}; shift 2 ;;
    --out) out=${2:?--out needs a value}; shift 2 ;;
    --cpus) cpus=${2:?--cpus needs a value}; shift 2 ;;
    --partition) partition=${2:?--partition needs a value}; shift 2 ;;
    --time) time_limit=${2:?--time needs a value}; shift 2 ;;
    --sim) sim=${2:?--sim needs a value}; shift 2 ;;
    --wait) wait=1; shift ;;
    --) shift; extra=("$@"); break ;;
    -*) fail "unknown option $1 (see --help)" ;;
    *) [ -z "$scene" ] || fail "one scene only (got $scene and $1)"; scene=$1; shift ;;
  esac
done
[ -n "$scene" ] || fail "no scene given (see --help)"
[ -e "$scene" ] || fail "scene $scene: no such file or folder"
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || fail "--runs: expected a positive whole number, got '${runs}'"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "--shards: expected a positive whole number, got '${shards}'"
[[ "$cpus" =~ ^[1-9][0-9]*$ ]] || fail "--cpus: expected a positive whole number, got '${cpus}'"
[ "$shards" -le "$runs" ] || fail "--shards $shards is more than --runs $runs: some shards would have no run"
[ -n "$out" ] || fail "no --out folder given"
[ -x "$sim" ] || fail "velos-sim not found: build it (tools/build.sh) or give --sim PATH"
command -v sbatch >/dev/null || fail "sbatch not found: is this a Slurm login node?"
[ -e "$out/merged" ] && fail "$out/merged exists already: give another --out"

# The jobs run in DIR: every path they get is absolute.
scene="$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")"
sim="$(cd "$(dirname "$sim")" && pwd)/$(basename "$sim")"
mkdir -p "$out/logs"
out="$(cd "$out" && pwd)"
common=(--parsable --export="ALL,VELOS_SIM=$sim" --chdir="$out")
[ -n "$partition" ] && common+=(--partition="$partition")
[ -n "$time_limit" ] && common+=(--time="$time_limit")

array=$(sbatch "${common[@]}" --array="0-$((shards - 1))" --cpus-per-task="$cpus" \
  --output="$out/logs/shard-%a.out" "$here/velos-batch.sbatch" "$scene" "$runs" "$out" "${extra[@]}")
array=${array%%;*}
merge_args=("${common[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes --output="$out/logs/merge.out")
[ "$wait" -eq 1 ] && merge_args+=(--wait)
echo "submit-batch: shards: job array $array ($shards tasks, $cpus CPUs each); results in $out/merged" >&2
if [ "$wait" -eq 1 ]; then
  echo "submit-batch: waiting for the merge" >&2
  set +e
  merge=$(sbatch "${merge_args[@]}" "$here/velos-merge.sbatch" "$out" "$shards")
  status=$?
  set -e
  merge=${merge%%;*}
  # sbatch --wait exits 0 for a merge cancelled because a shard failed: ask for its state.
  state=$(scontrol show job "$merge" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2 || true)
  if [ "$status" -ne 0 ] || [ "$state" != "COMPLETED" ]; then
    echo "submit-batch: the merge (job $merge) did not complete: ${state:-state unknown}, status $status" >&2
    scontrol show job "$array" 2>/dev/null | grep -o 'JobId=[0-9]* ArrayJobId=[0-9]* ArrayTaskId=[0-9]*\|JobState=[A-Z_]*\|ExitCode=[0-9:]*' |
      paste - - - >&2 || true
    echo "submit-batch: see $out/logs/*.out" >&2
    exit 1
  fi
  echo "submit-batch: merged into $out/merged" >&2
  exit 0
fi
merge=$(sbatch "${merge_args[@]}" "$here/velos-merge.sbatch" "$out" "$shards")
echo "submit-batch: merge: job ${merge%%;*}, after the array succeeds (squeue -j $array,${merge%%;*})" >&2
echo "$array ${merge%%;*}"
