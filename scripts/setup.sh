#!/usr/bin/env bash
# Installs Flotilla's build and run dependencies from Debian packages, when missing.
# Idempotent: a second run installs nothing. Needs root (or sudo) only if something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsundials-dev libsuitesparse-dev nlohmann-json3-dev libcli11-dev libmimalloc-dev
  libgtest-dev googletest openmpi-bin libopenmpi-dev
  gnuplot-nox python3-jsonschema
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-pandas
  time
  graphviz nodejs chromium
)
# npm: Debian's package, unless the machine's Node.js brings its own (NodeSource's does, and
# conflicts with Debian's npm).
if ! command -v npm >/dev/null 2>&1; then packages+=(npm); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all Debian packages present"
else
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The report's JavaScript (report/package.json: uPlot, inlined into every report.html, and
# puppeteer-core for its tests in headless Chromium), exactly as report/package-lock.json
# pins it. Again only when the lock file changed since the last install.
cd "$(dirname "$0")/../report"
if ! cmp -s package-lock.json node_modules/.flotilla-installed-lock 2>/dev/null; then
  echo "setup: npm ci in report/"
  npm ci --no-audit --no-fund --loglevel=error
  cp package-lock.json node_modules/.flotilla-installed-lock
else
  echo "setup: report/node_modules matches report/package-lock.json"
fi
