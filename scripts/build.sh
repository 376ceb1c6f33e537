#!/usr/bin/env bash
# Configures and builds the release preset (idempotent; ccache makes rebuilds cheap).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${SI_PRESET:-release}
[ -f "build/$preset/build.ninja" ] || cmake --preset "$preset"
cmake --build "build/$preset" -j "${SI_JOBS:-$(nproc)}"
