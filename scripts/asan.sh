#!/usr/bin/env bash
# Address + UndefinedBehavior sanitizer run: configures and builds the asan preset (build/asan,
# RelWithDebInfo, no GUI or bench) and runs the unit + verification tests under it. The test
# preset sets ASAN/UBSAN/LSAN_OPTIONS (stack traces, scripts/lsan.supp for libgmsh's leaks).
# A full build takes about 25 min and the tests about 4 min on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${SI_JOBS:-$(nproc)}
[ -f build/asan/build.ninja ] || cmake --preset asan
cmake --build build/asan -j "$jobs"
ctest --preset asan -j "$jobs" "$@"
