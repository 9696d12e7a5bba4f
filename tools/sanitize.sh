#!/usr/bin/env bash
# The unit and integration tests built with AddressSanitizer + UndefinedBehaviorSanitizer (gcc,
# RelWithDebInfo at -O1) in build-asan/, then run; exits non-zero on any failure or sanitizer
# finding. Arguments are passed to ctest (e.g. -R unit.SessionHost). The browser tests (label web)
# are left out: they drive Chromium against the gateway and need minutes each even unsanitised.
# --ci builds and runs only what CI has time for: the unit tests of the core, the readers, the
# server and the client, and the tests of live sessions with the server in its own process
# (clients' inputs good and bad, secure sessions, resume). See docs/fuzzing.md.
set -euo pipefail
if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ]; then
  cat <<'USAGE'
usage: tools/sanitize.sh [--ci] [CTEST ARGS...]
  Configures and builds build-asan/ (gcc, -fsanitize=address,undefined, RelWithDebInfo -O1,
  ninja, ccache) and runs `ctest -L 'unit|integration' -LE web` there with sanitizer options set.
  --ci: builds only the unit tests of the core, readers, server and client, and the session
  tests test_session_clients, test_security and test_resume (with velos-server), and runs
  them: what tools/test.sh runs after the normal suite. Not in it: the gateway, renderer,
  capture, velos-sim and the multi-process session test (their build would not fit in CI).
  Environment: VELOS_JOBS (default 2) build and test jobs; VELOS_ASAN_BUILD_DIR (default
  build-asan); ASAN_OPTIONS, LSAN_OPTIONS, UBSAN_OPTIONS replace the defaults (see the script).
USAGE
  exit 0
fi
ci=0
if [ "${1:-}" = "--ci" ]; then
  ci=1
  shift
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VELOS_ASAN_BUILD_DIR:-$root/build-asan}"
jobs="${VELOS_JOBS:-2}"

"$root/tools/install-deps.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=g++ -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DVELOS_SANITIZE=address,undefined
fi
# CI's share: the programs of every unit test, and of the tests of live sessions.
ci_targets=(test_common test_ship test_nav test_demographics test_idl test_server test_client test_client_script
            test_fuzz_regressions test_session_clients test_security test_resume)
ci_tests='^(unit\.(.*)|integration\.(SessionClients|JoiningClients|SecureSession|ResumeSession)\..*)$'
if [ "$ci" = 1 ]; then
  cmake --build "$build" -j "$jobs" --target "${ci_targets[@]}"
else
  cmake --build "$build" -j "$jobs"
fi

# new_delete_type_mismatch: Fast DDS 2.9 deletes some of its objects with the wrong size (inside
# libfastrtps, not ours). Leaks are checked at every program's exit, except Mesa's: libOSMesa keeps
# a few hundred bytes of per-thread state after its context is destroyed (docs/fuzzing.md).
export ASAN_OPTIONS="${ASAN_OPTIONS:-new_delete_type_mismatch=0:detect_leaks=1}"
# And libcrypto's: Fast DDS's PKI-DH leaks OpenSSL objects (CRYPTO_zalloc, BN_MONT_CTX_new,
# ASN1_STRING_set) when it refuses a handshake (SecureSession.ForeignCertificateIsNotDiscovered,
# when the refused side starts it). libcrypto has no frame pointers, so its stacks stop there.
printf 'leak:libOSMesa.so\nleak:libcrypto.so\n' >"$build/lsan.supp"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$build/lsan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
cd "$build"
if [ "$ci" = 1 ]; then
  ctest -R "$ci_tests" -j "$jobs" --timeout 600 --output-on-failure "$@"
else
  ctest -L 'unit|integration' -LE web -j "$jobs" --output-on-failure "$@"
fi
