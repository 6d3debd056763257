#!/usr/bin/env bash
# Sets up the machine, builds Flotilla (Release) and runs the main job.
# Until the paper's diagrams exist the main job is the example diagrams; their
# outputs go to out/examples/<diagram>/ (signals.csv, run.json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build_dir=${FLOTILLA_BUILD_DIR:-build}
for diagram in diagrams/examples/*.json; do
  name=$(basename "$diagram" .json)
  "$build_dir/flotilla" run "$diagram" --out "out/examples/$name"
done
echo "main: results in out/examples/<diagram>/signals.csv and run.json"
