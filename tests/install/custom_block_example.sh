#!/usr/bin/env bash
# The installed package, as an outside project uses it (issue: blocks of one's own):
# installs the build into a temporary prefix, configures and builds examples/custom_block
# against it in a folder of its own (find_package(Flotilla 0.2)), runs the block's unit
# test (Flotilla::testing's BlockHarness), runs its diagram with the installed flotilla
# (the plugin found through FLOTILLA_PLUGIN_PATH) and compares the run with the closed form;
# runs it again with the installed Python module and compares it with the command line's.
#
# Usage: custom_block_example.sh BUILD_DIR SOURCE_DIR [CXX_FLAGS] [LINKER_FLAGS]
# (CTest passes the build's flags, so that a sanitized build tests a sanitized example.)
set -euo pipefail
build_dir=$1
source_dir=$2
cxx_flags=${3:-}
linker_flags=${4:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/flotilla-install-XXXXXX")
trap 'rm -rf "$work"' EXIT

step() { echo "custom_block_example: $*"; }

step "installing $build_dir into $work/prefix"
cmake --install "$build_dir" --prefix "$work/prefix" >"$work/install.log"
for f in bin/flotilla include/flotilla/framework/engine/plugin.hpp \
         include/flotilla/framework/engine/version.hpp \
         include/flotilla/framework/testing/block_harness.hpp \
         lib/cmake/Flotilla/FlotillaConfig.cmake lib/cmake/Flotilla/FlotillaConfigVersion.cmake; do
  [[ -e "$work/prefix/$f" ]] || { echo "custom_block_example: not installed: $f" >&2; exit 1; }
done
"$work/prefix/bin/flotilla" --version

step "configuring examples/custom_block against it"
# Only the prefix: the example must not find the build tree's package.
cmake -S "$source_dir/examples/custom_block" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$linker_flags" \
  -DCMAKE_MODULE_LINKER_FLAGS="$linker_flags" >"$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
step "building it"
cmake --build "$work/build" --parallel 2 >"$work/build.log" || { cat "$work/build.log"; exit 1; }

step "its unit test"
"$work/build/nomoto_ship_test"

step "its diagram, with the installed flotilla"
FLOTILLA_PLUGIN_PATH="$work/build" "$work/prefix/bin/flotilla" --plugin libship_blocks.so blocks NomotoShip | tee "$work/blocks.txt"
grep -q "from plugin $work/build/libship_blocks.so" "$work/blocks.txt"
FLOTILLA_PLUGIN_PATH="$work/build" "$work/prefix/bin/flotilla" run \
  "$source_dir/examples/custom_block/diagrams/heading_autopilot.json" --out "$work/out"
/usr/bin/python3 "$source_dir/examples/custom_block/check_closed_form.py" "$work/out/signals.csv"

step "the installed Python module: the same diagram, the same numbers"
python_env=(PYTHONPATH="$work/prefix/lib/python3/dist-packages" FLOTILLA_PLUGIN_PATH="$work/build")
if [[ "$cxx_flags" == *-fsanitize=*address* ]]; then  # the interpreter is not instrumented
  python_env+=(LD_PRELOAD="$(c++ -print-file-name=libasan.so):$(c++ -print-file-name=libubsan.so)"
               ASAN_OPTIONS=detect_leaks=0)
fi
env "${python_env[@]}" /usr/bin/python3 - "$work/prefix" "$source_dir" "$work/out/signals.csv" <<'PYTHON'
import csv, sys
import flotilla
prefix, source, cli_csv = sys.argv[1:]
assert flotilla.__file__.startswith(prefix), flotilla.__file__
r = flotilla.load(f"{source}/examples/custom_block/diagrams/heading_autopilot.json").run()
rows = list(csv.reader(open(cli_csv)))
assert r.columns == rows[0], (r.columns, rows[0])
assert [[float(x) for x in row] for row in rows[1:]] == r.data.tolist()
assert flotilla.blocks()["NomotoShip"]["plugin"].endswith("libship_blocks.so")
print(f"custom_block_example: {flotilla.__file__}: {len(r.time)} rows equal to the CLI's")
PYTHON

step "without the plugin's folder, the diagram is refused with exit code 2"
set +e
env -u FLOTILLA_PLUGIN_PATH "$work/prefix/bin/flotilla" run \
  "$source_dir/examples/custom_block/diagrams/heading_autopilot.json" --out "$work/out2" 2>"$work/err.txt"
code=$?
set -e
cat "$work/err.txt"
[[ $code -eq 2 ]] && grep -q "plugin 'libship_blocks.so' not found" "$work/err.txt"
step "passed"
