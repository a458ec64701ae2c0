#!/usr/bin/env bash
# Copyright (c) 2026 The Meshless subdivision authors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
#
# Times what a user runs on a real shape: meshless_subdivide MESH.off OUT.ply
# --simplify 2000 --iterations 2 (defaults otherwise) on the vertex clouds of
# five of CGAL's meshes, and prints a Markdown table: wall-clock time, the
# processor time of all threads, peak memory, the points out, and whether the
# tool warned that the base set is too coarse (with the size it named).
#
#   benchmark/real_shapes_tool.sh BUILD_DIR MESH_DIR
#
# MESH_DIR holds the meshes (scripts/real_shapes.sh unpacks them into
# BUILD_DIR/data/data/meshes from Debian's libcgal-demo data set).
set -euo pipefail
build="$(cd "$1" && pwd)"
meshes="$2"
tool="$build/bin/meshless_subdivide"
[ -x "$tool" ] || { echo "real_shapes_tool.sh: $tool is missing; build the target meshless_subdivide" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

echo "| shape | input points | output points | wall (s) | CPU, all threads (s) | peak memory (MiB) | coarse-base warning |"
echo "|---|---|---|---|---|---|---|"
for shape in armadillo fandisk_large camel knot1 refined_elephant; do
  mesh="$meshes/$shape.off"
  [ -s "$mesh" ] || { echo "| $shape | missing: $mesh | | | | | |"; continue; }
  input=$(awk 'NR == 1 && $1 != "OFF" { exit } NR == 2 { print $1; exit }' "$mesh")
  if /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$tool" "$mesh" "$work/out.ply" --simplify 2000 --iterations 2 \
    --quiet 2> "$work/stderr"; then
    read -r wall user sys kb < "$work/time"
    out=$(awk '/^element vertex/ { print $3; exit }' "$work/out.ply")
    warning=$(grep -o "give --simplify [0-9]*\|thinner than the base set's spacing\|no base set smaller than the input" \
      "$work/stderr" | head -1 || true)
    [ -n "$warning" ] || warning="none"
    awk -v s="$shape" -v n="$input" -v o="$out" -v w="$wall" -v u="$user" -v y="$sys" -v k="$kb" -v g="$warning" \
      'BEGIN { printf "| %s | %s | %s | %.1f | %.1f | %.0f | %s |\n", s, n, o, w, u + y, k / 1024, g }'
  else
    echo "| $shape | $input | failed: $(head -c 200 "$work/stderr" | tr '\n|' '  ') | | | | |"
  fi
done
