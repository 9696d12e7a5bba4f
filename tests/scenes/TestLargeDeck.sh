#!/usr/bin/env bash
# tools/make-large-deck.py writes a scene that loads and runs: 60 persons on two decks (30 each),
# every one reaching an assembly station; bad arguments are refused with status 2. Then
# velos-vs-detour runs on it: every row (ours, ours with bodies and density off, dtCrowd) has the
# 60 persons walking.
#   TestLargeDeck.sh VELOS_SIM SOURCE_DIR WORK_DIR VELOS_VS_DETOUR
set -euo pipefail
sim=$1 src=$2 work=$3 vs=$4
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
"$vs" "$work/scene" --steps 20 --warmup 5 --threads 1,2 --json "$work/vs.json"
python3 - "$work/vs.json" <<'PY'
import json, sys
rows = json.load(open(sys.argv[1]))
assert [r["side"] for r in rows].count("dtCrowd") == 1 and len(rows) == 5, rows
for r in rows:
    assert r["agents"] == 60 and r["steps"] == 20, r
    assert r["agent_steps_per_s"] > 0 and r["bytes_per_agent"] > 0, r
    assert r["moved_m"] > 0.3, r  # 1 s of walking at 0.3 m/s at least
PY
set +e
"$vs" "$work/no-such-scene" 2>/dev/null
status=$?
set -e
[ $status -eq 2 ] || { echo "velos-vs-detour on a missing scene: status $status, expected 2"; exit 1; }
echo "the large-deck scene runs: 60 of 60 arrived; velos-vs-detour ran on it"
