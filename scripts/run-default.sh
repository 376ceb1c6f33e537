#!/usr/bin/env bash
# README command 1: install dependencies, build, and run the default case end to end:
# the paper's calibration case (gelatin cylinder on Wilbeck's rigid plate at 117 m/s), then its
# plots (P_N vs t_N against the theory, force, the energy balance), and the impact itself: a strip
# of 5 frames of the gelatin's section coloured by pressure (MPa) on the wall, and a movie of it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
case_file=${1:-resources/cases/wilbeck_117.toml}
name=$(basename "$case_file" .toml)
exe=build/release/cli/softimpact
"$exe" run "$case_file" -o "runs/$name"
"$exe" plot "runs/$name" -o "runs/$name/plots"
"$exe" render "runs/$name" --view section --field pressure -o "runs/$name/images/final_section.png"
"$exe" render "runs/$name" --view section --field pressure --strip 5 --until 1.2e-3 \
  -o "runs/$name/images/impact_strip.png"
"$exe" render "runs/$name" --view section --field pressure --animate --size 480x300 --fps 8 \
  -o "runs/$name/images/impact.gif"
"$exe" render "runs/$name" --view section --field pressure --animate --size 960x600 --fps 8 \
  -o "runs/$name/images/impact.ogv"
echo "results: runs/$name (open runs/$name/results.pvd in ParaView;"
echo "  the impact: runs/$name/images/impact_strip.png, impact.gif, impact.ogv)"
