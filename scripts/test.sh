#!/usr/bin/env bash
# README command 2: install dependencies, build, and run the default test set
# (labels unit + verification + gui; gui tests need an X server, so ctest runs under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
labels=${SI_TEST_LABELS:-unit|verification|gui}
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --test-dir build/release -L "$labels" --output-on-failure -j "${SI_JOBS:-$(nproc)}"
