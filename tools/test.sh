#!/usr/bin/env bash
# Builds VELOS (installing what is missing) and runs the whole CTest suite, then the sanitizer
# build's share (tools/sanitize.sh --ci: AddressSanitizer + UndefinedBehaviorSanitizer on the unit
# tests and the live-session tests); non-zero on any failure. This is CI (.ci/run).
# Arguments go to ctest, e.g. `tools/test.sh -L unit` for one label; with arguments, or with
# VELOS_SANITIZERS=0, the sanitizer share is left out.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VELOS_BUILD_DIR:-$root/build}"

"$root/tools/build.sh"
cd "$build"
ctest --output-on-failure -j "${VELOS_JOBS:-2}" --timeout 300 "$@"
if [ $# -eq 0 ] && [ "${VELOS_SANITIZERS:-1}" != 0 ]; then
  "$root/tools/sanitize.sh" --ci
fi
