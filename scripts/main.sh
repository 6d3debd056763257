#!/usr/bin/env bash
# Sets up the machine, builds Flotilla (Release) and runs the main job: the paper's
# comparison of PNDSC against NDSC (SCENARIO.md), into out/paper/ (comparison.md, the
# runs in out/paper/<choice>/, Figures 4-8 in out/paper/figures/), its Section 4
# (relative positions only against velocity information) into out/paper_position/,
# then the example diagrams into out/examples/<diagram>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build_dir=${FLOTILLA_BUILD_DIR:-build}
"$build_dir/flotilla" compare diagrams/paper/formation.json --variant adaptation=pndsc,ndsc --out out/paper
"$build_dir/flotilla" compare diagrams/paper/formation.json --variant information=velocity,position \
  --out out/paper_position
for diagram in diagrams/examples/*.json; do
  name=$(basename "$diagram" .json)
  "$build_dir/flotilla" run "$diagram" --out "out/examples/$name"
done
echo "main: Section 3 (PNDSC against NDSC): out/paper/comparison.md, figures out/paper/figures/*.png"
echo "main: Section 4 (position only): out/paper_position/comparison.md, figures out/paper_position/figures/*.png"
