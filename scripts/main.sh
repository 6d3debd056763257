#!/usr/bin/env bash
# Sets up the machine, builds Flotilla (Release) and runs the main job: the paper's
# comparison of PNDSC against NDSC (SCENARIO.md), into out/paper/ (comparison.md, the
# runs in out/paper/<choice>/, Figures 4-8 in out/paper/figures/), then the example
# diagrams into out/examples/<diagram>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build_dir=${FLOTILLA_BUILD_DIR:-build}
"$build_dir/flotilla" compare diagrams/paper/formation.json --variant adaptation=pndsc,ndsc --out out/paper
for diagram in diagrams/examples/*.json; do
  name=$(basename "$diagram" .json)
  "$build_dir/flotilla" run "$diagram" --out "out/examples/$name"
done
echo "main: the comparison table is out/paper/comparison.md, the figures out/paper/figures/*.png"
