#!/usr/bin/env bash
# The real-shape experiment (paper Sec. 6, Figs. 9-12): installs what is
# missing (with libcgal-demo, which ships CGAL's data set), builds the
# experiment in Release into build/, unpacks the meshes it needs from
# /usr/share/doc/libcgal-dev/data.tar.gz into build/data (nothing is fetched
# from the network), and runs it into out/real_shapes/ (or the directory
# given as the first argument).  Further arguments go to the experiment,
# e.g.  scripts/real_shapes.sh out/real_shapes --shapes knot1,fandisk --base-size 1000
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$repo/out/real_shapes}"
[ $# -gt 0 ] && shift

MESHLESS_EXTRA_PACKAGES="${MESHLESS_EXTRA_PACKAGES:-} libcgal-demo" \
MESHLESS_BUILD_TARGETS="${MESHLESS_BUILD_TARGETS:-real_shapes_experiment}" \
  bash "$repo/scripts/setup.sh"

build="${MESHLESS_BUILD_DIR:-$repo/build}"
tarball=/usr/share/doc/libcgal-dev/data.tar.gz
[ -f "$tarball" ] || tarball=/usr/share/doc/libcgal-demo/data.tar.gz
if [ ! -f "$tarball" ]; then
  echo "real_shapes: CGAL's data set is missing (/usr/share/doc/libcgal-dev/data.tar.gz, package libcgal-demo)" >&2
  exit 1
fi

# the meshes of every shape the experiment knows; only these are unpacked
meshes=(armadillo fandisk camel knot1 elephant refined_elephant fandisk_large anchor_dense bunny00 diplodocus rotor_small)
data="$build/data"
mkdir -p "$data"
need=()
for m in "${meshes[@]}"; do
  [ -s "$data/data/meshes/$m.off" ] || need+=("data/meshes/$m.off")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "real_shapes: unpacking ${#need[@]} mesh(es) from $tarball into $data" >&2
  # into a temporary directory first, so that an interrupted run leaves no partial mesh
  tmp="$(mktemp -d "$data/.unpack-XXXXXX")"
  trap 'rm -rf "$tmp"' EXIT
  tar -xzf "$tarball" -C "$tmp" "${need[@]}"
  mkdir -p "$data/data/meshes"
  for f in "${need[@]}"; do mv -f "$tmp/$f" "$data/$f"; done
  rm -rf "$tmp"
  trap - EXIT
fi

mkdir -p "$out"
"$build/bin/real_shapes_experiment" --data "$data/data/meshes" --output "$out" "$@"
