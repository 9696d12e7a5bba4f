#!/usr/bin/env bash
# tools/make-large-deck.py writes a scene that loads and runs: 60 persons on two decks (30 each),
# every one reaching an assembly station; bad arguments are refused with status 2.
#   TestLargeDeck.sh VELOS_SIM SOURCE_DIR WORK_DIR
set -euo pipefail
sim=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
python3 "$src/tools/make-large-deck.py" --agents 60 --per-deck 30 --out "$work/scene"
[ -f "$work/scene/deck-1.obj" ] && [ -f "$work/scene/deck-2.obj" ] && [ ! -e "$work/scene/deck-3.obj" ] ||
  { echo "expected exactly two decks"; ls "$work/scene"; exit 1; }
"$sim" run "$work/scene" --out "$work/run"
python3 - "$work/run/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["agents"] == 60 and s["arrived"] == 60, s
PY
for bad in "--agents 0" "--agents 10 --per-deck 0" "--agents x"; do
  set +e
  python3 "$src/tools/make-large-deck.py" $bad --out "$work/bad" 2>/dev/null
  status=$?
  set -e
  [ $status -eq 2 ] || { echo "make-large-deck.py $bad: status $status, expected 2"; exit 1; }
done
echo "the large-deck scene runs: 60 of 60 arrived"
