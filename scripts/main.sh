#!/usr/bin/env bash
# Sets up the machine, builds Flotilla (Release) and runs the main job: the paper's
# comparison of PNDSC against NDSC (docs/scenario.md), into out/paper/ (comparison.md, the
# runs in out/paper/<choice>/, Figures 4-8 in out/paper/figures/, the browser report
# report.html), its Section 4
# (relative positions only against velocity information) into out/paper_position/, the
# closed loop's eigenvalues into out/paper_spectrum/,
# the three sweep studies of diagrams/paper/studies into out/studies/<study>/ (across the
# machine's cores with mpirun when Open MPI is there), then the example diagrams into
# out/examples/<diagram>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
build_dir=${FLOTILLA_BUILD_DIR:-build}
"$build_dir/flotilla" compare diagrams/paper/formation.json --variant adaptation=pndsc,ndsc --out out/paper \
  --report
"$build_dir/flotilla" compare diagrams/paper/formation.json --variant information=velocity,position \
  --out out/paper_position --report
# The closed loop's eigenvalues at the start and at the end of the run (docs/analysis.md).
"$build_dir/flotilla" linearize diagrams/paper/formation.json --at 0,70 --figure --out out/paper_spectrum
# The studies (docs/sweeps.md): one MPI rank per core. Open MPI refuses to run as root
# unless told to.
sweep=("$build_dir/flotilla" sweep)
if command -v mpirun >/dev/null 2>&1 && (($(nproc) > 1)); then
  if [[ $(id -u) -eq 0 ]]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
  sweep=(mpirun -n "$(nproc)" "$build_dir/flotilla" sweep)
fi
for study in seeds predictor_gain learning_rate; do
  "${sweep[@]}" "diagrams/paper/studies/$study.json" --quiet --out "out/studies/$study"
done
for diagram in diagrams/examples/*.json; do
  name=$(basename "$diagram" .json)
  "$build_dir/flotilla" run "$diagram" --out "out/examples/$name"
done
echo "main: Section 3 (PNDSC against NDSC): out/paper/comparison.md, figures out/paper/figures/*.png, report out/paper/report.html"
echo "main: Section 4 (position only): out/paper_position/comparison.md, figures out/paper_position/figures/*.png, report out/paper_position/report.html"
echo "main: the closed loop's eigenvalues at t = 0 and 70 s: out/paper_spectrum/linearization.json, spectrum.png"
echo "main: studies (seeds, predictor gain, learning rate): out/studies/*/summary.md and cases.csv"
