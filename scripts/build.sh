#!/usr/bin/env bash
# Configures and builds Flotilla (Release) into build/ (or $FLOTILLA_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FLOTILLA_BUILD_DIR:-build}
generator=()
if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
else
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
fi
cmake --build "$build_dir" --parallel "$(nproc)"
