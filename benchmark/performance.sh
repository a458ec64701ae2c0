#!/usr/bin/env bash
# Copyright (c) 2026 The Meshless subdivision authors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
#
# Runs every benchmark of benchmark/ from a Release build tree and writes
# their figures to doc/Meshless_subdivision/Performance.md, the manual's
# performance page (whole or not at all).
#
#   benchmark/performance.sh [BUILD_DIR]        (default: build)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$repo/build}" && pwd)"
bin="$build/bin"
out="$repo/doc/Meshless_subdivision/Performance.md"
tmp="$(mktemp "$out.XXXXXX")"
trap 'rm -f "$tmp"' EXIT

grep -q '^CMAKE_BUILD_TYPE:STRING=Release' "$build/CMakeCache.txt" ||
  { echo "performance.sh: $build is not a Release build: the figures would mean nothing" >&2; exit 2; }
compiler="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")"

# name | what it measures
benchmarks=(
  "bench_sphere_iteration|one iteration on the exact sphere oracle (2144 -> 8570 and 8570 -> 34274 points), one thread and TBB, beside one CGAL Loop iteration of the same base set's convex hull"
  "bench_grid_spacing|one iteration of the 2144-point sphere on the fast-marching oracle for several grid spacings, with its accuracy figures, beside CGAL's jet normals + edge_aware_upsample_point_set to the same size"
  "bench_point_cloud_iteration|one iteration on the fast-marching oracle of the 2144 sphere and of a 20,000-point torus beside edge_aware_upsample_point_set, and the memory of one reset on a 200,000-point torus"
  "bench_growth|one iteration of tori of 2K to 512K points on the fast-marching oracle beside edge_aware_upsample_point_set to the same size, each run in a process of its own: time, processor time of all threads, peak memory, cost per output point; and the 131K iteration on one thread against all"
  "bench_fast_marching|the fast march alone (vertices per second: one source, the Voronoi march, local maps) and one reset of the oracle on the 2144 and 8570 sphere"
)

{
  echo "# Performance {#Meshless_subdivisionPerformance}"
  echo
  echo "Produced by \`benchmark/performance.sh\` on $(date -u +%Y-%m-%d), commit"
  echo "$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown), Release, $(basename "$compiler"), on a"
  echo "machine with $(nproc) cores ($(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1))."
  echo "Each benchmark times the package and its peer in the same run: other"
  echo "programs may have run beside it, so compare the ratios of one table,"
  echo "not times across tables.  \"Time\" is the wall-clock time, \"CPU\" the"
  echo "time of the benchmark's own thread (TBB's worker threads are not in it)."
} > "$tmp"

for entry in "${benchmarks[@]}"; do
  name="${entry%%|*}"; what="${entry#*|}"
  [ -x "$bin/$name" ] || { echo "performance.sh: $bin/$name is missing (Google Benchmark, or the comparison part, not found?)" >&2; exit 2; }
  echo "performance.sh: running $name" >&2
  log="$(mktemp)"
  # (the benchmarks' own reporter colours its lines: the colours are removed)
  (cd "$build" && "$bin/$name" --benchmark_color=false) 2>/dev/null | sed 's/\x1b\[[0-9;]*m//g' > "$log"
  {
    echo
    echo "## $name"
    echo
    echo "$what."
    echo
    echo '~~~'
    # Google Benchmark's own table
    sed -n '/^-\{10,\}/,/^$/p' "$log" | sed '/^$/d'
    echo '~~~'
    # the tables and notes the benchmark prints after it
    awk 'seen && !/^-{10,}/ && !/^BM_/ {print} /^BM_/ {seen=1}' "$log" | sed '/^Benchmark /d'
  } >> "$tmp"
  rm -f "$log"
done
# what a user runs on a real shape, when the data set is unpacked (scripts/real_shapes.sh does)
meshes="${MESHLESS_MESH_DIR:-$build/data/data/meshes}"
{
  echo
  echo "## meshless_subdivide on real shapes"
  echo
  echo "\`meshless_subdivide MESH.off OUT.ply --simplify 2000 --iterations 2\` on the"
  echo "vertex clouds of five of CGAL's meshes (\`benchmark/real_shapes_tool.sh\`),"
  echo "the whole tool: reading, simplification, two iterations, normals, writing."
  echo
  if [ -s "$meshes/armadillo.off" ]; then
    echo "performance.sh: running real_shapes_tool.sh" >&2
    bash "$repo/benchmark/real_shapes_tool.sh" "$build" "$meshes"
  else
    echo "Not run: the meshes are not unpacked in $meshes (run \`scripts/real_shapes.sh\` first)."
  fi
} >> "$tmp"
mv "$tmp" "$out"
trap - EXIT
echo "performance.sh: wrote $out" >&2
