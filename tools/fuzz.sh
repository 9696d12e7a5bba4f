#!/usr/bin/env bash
# Runs one libFuzzer target of tests/fuzz for a while (docs/fuzzing.md): builds build-fuzz/ with
# clang (-fsanitize=fuzzer,address,undefined), fuzzes from a working copy of the target's seeds,
# keeps what crashes in build-fuzz/crashes/TARGET/ and prints a summary.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VELOS_FUZZ_BUILD_DIR:-$root/build-fuzz}"
targets=(scene motion rao wamit accelerometer recording script server_input)

usage() {
  cat <<'USAGE'
usage: tools/fuzz.sh TARGET SECONDS
       tools/fuzz.sh --list
  Builds build-fuzz/ (clang, -fsanitize=fuzzer,address,undefined) and runs fuzz_TARGET for
  SECONDS (a whole number >= 1) at nice 15, on build-fuzz/corpus/TARGET: a working copy of
  tests/fuzz/corpus/TARGET that grows from run to run (the committed seeds are never written).
  Crashes, leaks and timeouts go to build-fuzz/crashes/TARGET/, the log to build-fuzz/logs/.
  Exit status: 0 if nothing was found, 1 if something was, 2 on bad arguments.
  A crash is replayed with: build-fuzz/tests/fuzz/fuzz_TARGET FILE
  Environment: VELOS_JOBS (default 2) build jobs.
USAGE
}

case "${1:-}" in
  --help|-h) usage; exit 0 ;;
  --list) printf '%s\n' "${targets[@]}"; exit 0 ;;
esac
if [ $# -ne 2 ]; then
  usage >&2
  exit 2
fi
target="$1" seconds="$2"
if [[ ! " ${targets[*]} " == *" $target "* ]]; then
  echo "fuzz.sh: unknown target '$target'; one of: ${targets[*]}" >&2
  exit 2
fi
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz.sh: SECONDS must be a whole number >= 1, not '$seconds'" >&2
  exit 2
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  nice -n 10 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DVELOS_FUZZ=ON -DVELOS_SANITIZE=address,undefined -DBUILD_TESTING=OFF
fi
nice -n 10 cmake --build "$build" --target "fuzz_$target" -j "${VELOS_JOBS:-2}"

corpus="$build/corpus/$target"
crashes="$build/crashes/$target"
mkdir -p "$corpus" "$crashes" "$build/logs"
cp -n "$root/tests/fuzz/corpus/$target/"* "$corpus/"
log="$build/logs/$target-$(date -u +%Y%m%dT%H%M%SZ).log"
dict=()
if [ -f "$root/tests/fuzz/dict/$target.dict" ]; then
  dict=(-dict="$root/tests/fuzz/dict/$target.dict")
fi

# Fast DDS 2.9 deletes through a mismatched type inside libfastrtps (not ours): see docs/fuzzing.md.
export ASAN_OPTIONS="${ASAN_OPTIONS:-new_delete_type_mismatch=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
before=$(find "$crashes" -type f | wc -l)
status=0
# One job at a time in fork mode: a crash is kept and the run goes on for the whole time.
nice -n 15 "$build/tests/fuzz/fuzz_$target" "$corpus" "${dict[@]}" -max_total_time="$seconds" -timeout=25 \
  -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -artifact_prefix="$crashes/" >"$log" 2>&1 || status=$?
after=$(find "$crashes" -type f | wc -l)

# Fork mode's status lines: "#EXECS: cov: C ft: F corp: N exec/s: E oom/timeout/crash: O/T/X time: S ...".
last=$(grep -E '^#[0-9]+: cov:' "$log" | tail -n 1 || true)
execs=$(sed -E -n 's/^#([0-9]+): cov:.*/\1/p' <<<"$last")
echo "fuzz.sh: $target for ${seconds} s: ${execs:-?} executions; last status: ${last:-none}"
echo "fuzz.sh: corpus $(find "$corpus" -type f | wc -l) files; new findings in $crashes: $((after - before)); log $log"
if [ "$status" -ne 0 ] || [ "$after" -gt "$before" ]; then
  grep -E 'SUMMARY: |runtime error|CRASH|TIMEOUT|OOM' "$log" | sort | uniq -c | head -n 20 || true
  exit 1
fi
