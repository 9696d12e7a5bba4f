#!/usr/bin/env bash
# The unit and integration tests built with AddressSanitizer + UndefinedBehaviorSanitizer (gcc,
# RelWithDebInfo at -O1) in build-asan/, then run; exits non-zero on any failure or sanitizer
# finding. Arguments are passed to ctest (e.g. -R unit.SessionHost). The browser tests (label web)
# are left out: they drive Chromium against the gateway and need minutes each even unsanitised.
# See docs/fuzzing.md.
set -euo pipefail
if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ]; then
  cat <<'USAGE'
usage: tools/sanitize.sh [CTEST ARGS...]
  Configures and builds build-asan/ (gcc, -fsanitize=address,undefined, RelWithDebInfo -O1,
  ninja, ccache) and runs `ctest -L 'unit|integration' -LE web` there with sanitizer options set.
  Environment: VELOS_JOBS (default 2) build and test jobs; VELOS_ASAN_BUILD_DIR (default
  build-asan); ASAN_OPTIONS, LSAN_OPTIONS, UBSAN_OPTIONS replace the defaults (see the script).
USAGE
  exit 0
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VELOS_ASAN_BUILD_DIR:-$root/build-asan}"
jobs="${VELOS_JOBS:-2}"

"$root/tools/install-deps.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=g++ -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DVELOS_SANITIZE=address,undefined
fi
cmake --build "$build" -j "$jobs"

# new_delete_type_mismatch: Fast DDS 2.9 deletes some of its objects with the wrong size (inside
# libfastrtps, not ours). Leaks are checked at every program's exit, except Mesa's: libOSMesa keeps
# a few hundred bytes of per-thread state after its context is destroyed (docs/fuzzing.md).
export ASAN_OPTIONS="${ASAN_OPTIONS:-new_delete_type_mismatch=0:detect_leaks=1}"
printf 'leak:libOSMesa.so\n' >"$build/lsan.supp"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$build/lsan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cd "$build"
ctest -L 'unit|integration' -LE web -j "$jobs" --output-on-failure "$@"
