#!/usr/bin/env bash
# Fuzzes the case and material readers with libFuzzer (issue 13): configures the clang `fuzz`
# preset (build/fuzz), builds the two targets and runs ctest's `fuzz` label, each target for
# SI_FUZZ_SECONDS (default 60) over a corpus seeded from resources/. Any finding (an exception
# other than InputError, a crash, an ASan/UBSan report) fails the test and leaves a crash-* file
# in build/fuzz/tests/fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${SI_FUZZ_SECONDS:-60}
cmake --preset fuzz -DSI_FUZZ_SECONDS="$seconds" >/dev/null
cmake --build build/fuzz --target si_fuzz_case si_fuzz_material -j "${SI_JOBS:-$(nproc)}"
ctest --test-dir build/fuzz -L fuzz --output-on-failure "$@"
