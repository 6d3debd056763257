#!/usr/bin/env bash
# Sets up the machine, builds Flotilla (Release) and runs the whole test suite.
#   bash scripts/test.sh              the Release build in build/
#   bash scripts/test.sh --sanitize   the same suite built with AddressSanitizer and
#                                     UndefinedBehaviorSanitizer, in build-sanitize/
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
if [[ "${1:-}" == "--sanitize" ]]; then
  export FLOTILLA_BUILD_DIR=${FLOTILLA_BUILD_DIR:-build-sanitize}
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  # -O1, as the sanitizers' authors advise: the instrumented code compiles in about half
  # the time of -O3 and still runs fast enough.
  # No benchmark program: no test runs it.
  bash scripts/build.sh -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DFLOTILLA_BUILD_BENCHMARK=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
elif [[ -n "${1:-}" ]]; then
  echo "usage: bash scripts/test.sh [--sanitize]" >&2
  exit 2
else
  bash scripts/build.sh
fi
build_dir=${FLOTILLA_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure --parallel "$(nproc)"
