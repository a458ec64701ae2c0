#!/usr/bin/env bash
# Installs what the package needs (Debian 12 packages) and builds it in
# Release into build/.  Sourced by scripts/demo.sh and scripts/test.sh;
# runs alone too.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(g++ clang cmake make ccache pkg-config libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev
          libboost-dev libboost-program-options-dev libopenmesh-dev libtbb-dev libpng-dev
          libgtest-dev libbenchmark-dev doxygen python3-dev python3-numpy pybind11-dev
          ${MESHLESS_EXTRA_PACKAGES:-})
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: not root and no sudo: install ${missing[*]} by hand" >&2; exit 1; }
    sudo="sudo"
  fi
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build="${MESHLESS_BUILD_DIR:-$repo/build}"
# clang++ compiles the package's units three to four times faster than g++ 12,
# in half the memory (doc/Meshless_subdivision/Design.md, "The build"); any
# C++17 compiler works: CXX=g++ scripts/test.sh.  (A build tree keeps the
# compiler it was configured with.)
compiler=()
if [ ! -f "$build/CMakeCache.txt" ]; then
  cxx="${CXX:-$(command -v clang++ || true)}"
  [ -n "$cxx" ] && compiler=(-DCMAKE_CXX_COMPILER="$cxx")
fi
# (MESHLESS_CMAKE_ARGS: more cache settings, e.g. those of scripts/sanitize.sh)
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release "${compiler[@]}" ${MESHLESS_CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j"$(nproc)" ${MESHLESS_BUILD_TARGETS:+--target $MESHLESS_BUILD_TARGETS}
