#!/usr/bin/env bash
# Set up quadevo on a fresh Debian 12 machine: install the system packages it
# needs (apt-get, as root or through sudo) and build it in Release into build/.
# Safe to run again: it installs only what is missing and rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libode-dev libmujoco-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin iproute2 libpagmo-dev
  gnuplot-nox graphviz chromium python3
  python3-dev pybind11-dev python3-pybind11 python3-numpy
)
# The report's 3D replay (three.js) and its browser test (playwright-core) come
# from npm. A node that brings its own npm (NodeSource's nodejs) conflicts with
# Debian's npm package, so node and npm are installed only when missing.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# viewer/node_modules from the committed lock file, when missing or older than it.
if [ ! -f viewer/node_modules/.package-lock.json ] || [ viewer/package-lock.json -nt viewer/node_modules/.package-lock.json ]; then
  echo "setup: npm ci --prefix viewer"
  npm ci --prefix viewer --no-audit --no-fund --loglevel=error
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$jobs"
echo "setup: built build/quadevo ($(build/quadevo --version))"
