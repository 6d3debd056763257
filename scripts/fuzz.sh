#!/usr/bin/env bash
# Fuzzes the diagram loader and builder (tests/fuzz/load_diagram_fuzzer.cpp) for SECONDS seconds.
#
#   bash scripts/fuzz.sh SECONDS
#
# Builds flotilla_fuzz_loader with Clang, libFuzzer, ASan and UBSan into build-fuzz/ (or
# $FLOTILLA_FUZZ_BUILD_DIR), seeds build-fuzz/corpus-seed/ with every *.json under diagrams/ and
# tests/data/, grows the working corpus build-fuzz/corpus/ (kept between runs), and writes
# crash/timeout/oom reproducers to build-fuzz/artifacts/. Prints the number of executions and
# every reproducer found. Exits non-zero if libFuzzer found something.
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ $# -ne 1 || ! $1 =~ ^[0-9]+$ ]]; then
  echo "usage: $0 SECONDS" >&2
  exit 64
fi
seconds=$1
build_dir=${FLOTILLA_FUZZ_BUILD_DIR:-build-fuzz}

# Clang and its libFuzzer/sanitizer runtimes, when missing (on top of scripts/setup.sh's packages).
# Clang 16, not Debian's default 14: Clang 14 rejects lambdas that capture structured bindings
# (C++20 P1091/P1381, used in framework/studies/metrics.cpp), which Clang 16 accepts. libomp: SUNDIALS'
# CMake config needs OpenMP for the compiler in use.
packages=(clang-16 libclang-rt-16-dev libomp-16-dev)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]} > 0)); then
  echo "fuzz: installing ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Build: -O1 -g with assertions on (no -DNDEBUG) for useful stack traces.
generator=()
if command -v ninja >/dev/null 2>&1 && [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  generator=(-G Ninja)
fi
# A build dir configured with another compiler cannot be reconfigured in place.
if [[ -f "$build_dir/CMakeCache.txt" ]] &&
   ! grep -q "^CMAKE_CXX_COMPILER:[A-Z]*=.*${CXX:-clang++-16}\$" "$build_dir/CMakeCache.txt"; then
  echo "fuzz: $build_dir was configured with another compiler; reconfiguring from scratch"
  rm -rf "$build_dir/CMakeCache.txt" "$build_dir/CMakeFiles"
  if command -v ninja >/dev/null 2>&1; then generator=(-G Ninja); fi
fi
CC=${CC:-clang-16} CXX=${CXX:-clang++-16} cmake -S . -B "$build_dir" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DFLOTILLA_BUILD_FUZZER=ON -DFLOTILLA_BUILD_TESTS=OFF >/dev/null
cmake --build "$build_dir" --target flotilla_fuzz_loader --parallel "$(nproc)"

# Corpora: the seeds (rebuilt every run) and the working corpus (kept).
seed_dir=$build_dir/corpus-seed
corpus_dir=$build_dir/corpus
artifact_dir=$build_dir/artifacts
rm -rf "$seed_dir"
mkdir -p "$seed_dir" "$corpus_dir" "$artifact_dir"
while IFS= read -r -d '' f; do
  cp "$f" "$seed_dir/$(echo "${f%.json}" | tr '/' '_').json"
done < <(find diagrams tests/data -name '*.json' -type f -print0)
echo "fuzz: $(find "$seed_dir" -type f | wc -l) seed files"

log=$build_dir/fuzz.log
before=$(find "$artifact_dir" -type f | sort)
set +e
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
FLOTILLA_SOURCE_DIR=$PWD \
"$build_dir/tests/fuzz/flotilla_fuzz_loader" \
  -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
  -dict=tests/fuzz/diagram.dict -artifact_prefix="$artifact_dir/" -print_final_stats=1 \
  "$corpus_dir" "$seed_dir" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e

echo
executions=$(grep -oE '^stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' | tail -1 || true)
if [[ -z $executions ]]; then
  executions=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#' || true)
fi
echo "fuzz: executions: ${executions:-unknown} (libFuzzer exit status $status; log: $log)"
found=0
while IFS= read -r f; do
  [[ -z $f ]] && continue
  if ! grep -qxF "$f" <<<"$before"; then
    echo "fuzz: new reproducer: $f"
    found=1
  fi
done < <(find "$artifact_dir" -type f | sort)
grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error:|terminate called|  what\(\):)' "$log" || true
if ((found == 0 && status == 0)); then
  echo "fuzz: no crashes"
fi
exit "$status"
