#!/usr/bin/env bash
# Installs the package from the build tree BUILD into a fresh prefix, then
# configures, builds and runs the outside project against it with
# find_package(Meshless_subdivision): the test install_find_package.
set -euo pipefail
build="$1"; here="$(cd "$(dirname "$0")" && pwd)"
work="$build/outside_project"
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/include/CGAL/meshless_subdivision.h"
test -f "$work/prefix/lib/cmake/Meshless_subdivision/Meshless_subdivisionConfig.cmake"
# the compiler of the package's own build
compiler="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")"
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" \
      ${compiler:+-DCMAKE_CXX_COMPILER="$compiler"} > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
"$work/build/user"
