#!/usr/bin/env bash
# The main job: installs what is missing, builds Release into build/, and runs
# the sphere experiment (paper Sec. 6.1): 2144 points on the unit sphere, two
# meshless and two Loop iterations side by side, every point set written to
# out/sphere/ as PLY with pictures.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/scripts/setup.sh"
out="${1:-$repo/out/sphere}"
mkdir -p "$out"
"$repo/build/bin/sphere_experiment" --output "$out"
