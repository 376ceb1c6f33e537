#!/usr/bin/env bash
# README command 1: install dependencies, build, and run the default case end to end:
# the paper's calibration case (gelatin cylinder on Wilbeck's rigid plate at 117 m/s), then its
# plots (P_N vs t_N against the theory, force, energies) and a section image of the gelatin.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
case_file=${1:-resources/cases/wilbeck_117.toml}
name=$(basename "$case_file" .toml)
exe=build/release/cli/softimpact
"$exe" run "$case_file" -o "runs/$name"
"$exe" plot "runs/$name" -o "runs/$name/plots"
"$exe" render "runs/$name" --view section -o "runs/$name/images/final_section.png"
echo "results: runs/$name (open runs/$name/results.pvd in ParaView)"
