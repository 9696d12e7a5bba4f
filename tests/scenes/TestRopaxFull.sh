#!/usr/bin/env bash
# scenes/ropax-full is what tools/make-ropax-full.py writes (its meshes byte for byte, its scene
# but for the relative path to scenes/data), every case loads with 2,000 persons, and in case 1
# (night) and case 4 (day, the restaurant's main exit closed) every one reaches an assembly
# station within the run.
#   TestRopaxFull.sh VELOS_SIM SOURCE_DIR WORK_DIR
set -euo pipefail
sim=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
python3 "$src/tools/make-ropax-full.py" --out "$work/scene"
for f in deck-5.obj deck-6.obj deck-7.obj deck-8.obj; do
  cmp "$work/scene/$f" "$src/scenes/ropax-full/$f" || { echo "scenes/ropax-full/$f is not what tools/make-ropax-full.py writes"; exit 1; }
done
python3 - "$work/scene/scene.yaml" "$src/scenes/ropax-full/scene.yaml" <<'PY'
import re, sys
strip = lambda t: re.sub(r"^(demographics|tilted_walking): .*/", r"\1: ", t, flags=re.M)
a, b = (strip(open(p).read()) for p in sys.argv[1:])
assert a == b, "scenes/ropax-full/scene.yaml is not what tools/make-ropax-full.py writes: run it again"
PY
for c in case1-night case4-day-restaurant-exit-closed; do
  "$sim" run "$work/scene" --case "$c" --out "$work/$c"
  python3 - "$work/$c/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["agents"] == 2000 and s["arrived"] == 2000, (s["case"], s["agents"], s["arrived"])
PY
done
echo "scenes/ropax-full is its generator's; cases 1 and 4: 2000 of 2000 arrived"
