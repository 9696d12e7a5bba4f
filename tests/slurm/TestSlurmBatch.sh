#!/usr/bin/env bash
# A batch of the paper's example (scenes/ropax-deck5, every case, 4 runs) submitted in 4 shards to
# a real single-node Slurm through tools/slurm/submit-batch.sh (sbatch: a job array, then the
# merge), compared byte for byte with the same batch run here. Skips (77) only where Slurm cannot
# start: not root, the packages missing, or its ports taken.
#
#   TestSlurmBatch.sh VELOS_SIM SOURCE_DIR WORK_DIR
set -euo pipefail

sim=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cluster="$work/slurm"
stop() { "$src/tools/slurm/local-slurm.sh" stop "$cluster" || true; }
trap stop EXIT

set +e
conf=$(VELOS_SLURM_PORT=${VELOS_SLURM_PORT:-16917} "$src/tools/slurm/local-slurm.sh" start "$cluster")
status=$?
set -e
if [ $status -eq 3 ]; then
  echo "SKIPPED: Slurm cannot start on this machine (reason above)"
  exit 77
fi
[ $status -eq 0 ] || { echo "local-slurm.sh start failed with status $status"; exit 1; }
eval "$conf"

scene="$src/scenes/ropax-deck5"
"$sim" batch "$scene" --runs 4 --cases all --jobs 2 --out "$work/local" > "$work/local.log" 2>&1 ||
  { cat "$work/local.log"; exit 1; }

start=$(date +%s)
timeout 600 "$src/tools/slurm/submit-batch.sh" "$scene" --runs 4 --shards 4 --out "$work/cluster" --sim "$sim" --wait \
  -- --cases all || { echo "the Slurm batch failed"; tail -n 20 "$work/cluster/logs/"*.out "$cluster/log/slurmctld.log"; exit 1; }
echo "the Slurm batch took $(( $(date +%s) - start )) s"

# Each shard ran as its own task of the array, on the node.
for i in 1 2 3 4; do
  grep -q "shard $i/4 of" "$work/cluster/logs/shard-$((i - 1)).out" ||
    { echo "no log of shard $i/4 from its array task"; ls "$work/cluster/logs"; exit 1; }
  grep -q '"shard": "'$i'/4"' "$work/cluster/shards/shard-$i/batch.json" ||
    { echo "shard $i's batch.json does not say shard $i/4"; exit 1; }
done
# batch.log holds wall times and speeds, not results.
if ! diff -r --exclude=batch.log "$work/local" "$work/cluster/merged"; then
  echo "the merged Slurm batch differs from the local batch"
  exit 1
fi
echo "the merged Slurm batch equals the local batch: $(find "$work/local" -type f ! -name batch.log | wc -l) files"
