#!/usr/bin/env bash
# README command 1: install dependencies, build, and run the default case end to end.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
case_file=${1:-resources/cases/plate_154.toml}
build/release/cli/softimpact mesh "$case_file" -o runs/default_mesh
