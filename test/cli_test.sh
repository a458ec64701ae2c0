#!/usr/bin/env bash
# Copyright (c) 2026 The Meshless subdivision authors.
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
#
# Drives meshless_subdivide, meshless_simplify and meshless_geodesics as a user does (and checks
# the option errors of real_shapes_experiment): good runs
# (the sphere oracle, the default fast-marching oracle and the extrinsic one
# on points of the unit sphere, geodesic distances against great circles),
# and bad input and usage that must be refused with exit 2, a message on
# stderr that names the problem, no output file, no temporary file, and the
# input unchanged.
#
#   bash test/cli_test.sh BIN_DIR        (BIN_DIR holds meshless_subdivide and meshless_geodesics)
#
# Prints one line per case and, last, "N passed, M failed"; exits non-zero if
# any case failed.

set -u
export LC_ALL=C

bin="${1:?usage: cli_test.sh BIN_DIR (the directory that holds meshless_subdivide)}"
tool="$bin/meshless_subdivide"
geodesics="$bin/meshless_geodesics"
if [ ! -x "$tool" ]; then
  echo "FAIL: $tool is not an executable; build the target meshless_subdivide"
  echo "0 passed, 1 failed"
  exit 1
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/meshless_cli.XXXXXX")"
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
skipped=0
# the highest --dimension of the tools under test (the build's MESHLESS_MAX_DIMENSION)
max_dimension="${MESHLESS_MAX_DIMENSION:-6}"

pass() { echo "PASS  $1"; passed=$((passed + 1)); }
# a case that needs what this build leaves out (MESHLESS_MAX_DIMENSION)
skip() { echo "SKIP  $1: this build handles R^3 to R^$max_dimension only"; skipped=$((skipped + 1)); }
fail() {
  echo "FAIL  $1: $2"
  failed=$((failed + 1))
}

# ---------------------------------------------------------------------------
# Data

# n well-spread points on the unit sphere (a Fibonacci spiral): every
# iteration maps them to exactly 4n - 6 points.
sphere_points() {
  awk -v n="$1" 'BEGIN {
    pi = atan2(0, -1); g = pi * (3 - sqrt(5));
    for (i = 0; i < n; i++) {
      z = 1 - (2 * i + 1) / n; r = sqrt(1 - z * z); t = g * i;
      x = r * cos(t); y = r * sin(t); s = sqrt(x * x + y * y + z * z);
      printf "%.17g %.17g %.17g\n", x / s, y / s, z / s
    }
  }'
}

# n seeded random points on the unit sphere S^3 of R^4 (rejection sampling in the ball).
sphere4_points() {
  awk -v n="$1" -v seed="$2" 'BEGIN {
    srand(seed); k = 0;
    while (k < n) {
      x = 2 * rand() - 1; y = 2 * rand() - 1; z = 2 * rand() - 1; w = 2 * rand() - 1;
      r = sqrt(x * x + y * y + z * z + w * w);
      if (r < 0.1 || r > 1) continue;
      printf "%.17g %.17g %.17g %.17g\n", x / r, y / r, z / r, w / r; k++
    }
  }'
}

# the largest distance between the points of FILE, moved by (SHIFT, 0, 0),
# and those of standard input, line by line (x y z columns):
#   largest_distance FILE SHIFT
largest_distance() {
  awk -v shift="$2" 'NR == FNR { x[FNR] = $1; y[FNR] = $2; z[FNR] = $3; next }
       { d = ($1 - shift - x[FNR]) ^ 2 + ($2 - y[FNR]) ^ 2 + ($3 - z[FNR]) ^ 2; if (d > w) w = d }
       END { printf "%.3g\n", sqrt(w) }' "$1" -
}

# the vertex count of a PLY header
ply_vertices() { awk '/^end_header/ { exit } $1 == "element" && $2 == "vertex" { print $3 }' "$1"; }

temporaries() { find "$work" -name '*.tmp-*' | head -1; }

n=200
sphere_points "$n" > "$work/sphere.xyz"
nf=400  # the fast-marching subdivisions
sphere_points "$nf" > "$work/sphere_fm.xyz"
# the geodesic distances: the band's geodesics come out shorter than the
# great circles by a fraction that grows with the distance and falls with the
# density (mean relative error 3.6% on 400 of these points, 2.0% on 800)
ng=800
sphere_points "$ng" > "$work/sphere_geo.xyz"
awk '{ print 2 * $1, 2 * $2, 2 * $3 }' "$work/sphere.xyz" > "$work/big.xyz"
: > "$work/empty.xyz"
printf '# only a comment\n\n' > "$work/comments.xyz"
awk 'NR == 3 { print "0.5 abc 0.5"; next } { print }' "$work/sphere.xyz" > "$work/text.xyz"
head -n 3 "$work/sphere.xyz" > "$work/few.xyz"
printf '1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n' > "$work/few4.xyz"
awk 'NR == 5 { print "nan 0.6 0.8"; next } { print }' "$work/sphere.xyz" > "$work/nan.xyz"
awk 'NR == 7 { print "0.6 inf 0.8"; next } { print }' "$work/sphere.xyz" > "$work/inf.xyz"
awk 'NR == 9 { print "0.6 0.8"; next } { print }' "$work/sphere.xyz" > "$work/short.xyz"
{ cat "$work/sphere.xyz"; sed -n 10p "$work/sphere.xyz"; } > "$work/dup.xyz"
ln "$work/sphere.xyz" "$work/hardlink.xyz"
sphere4_points 1500 20260101 > "$work/sphere4.xyz"

# ---------------------------------------------------------------------------
# Good runs

run() { "$tool" "$@" > "$work/stdout" 2> "$work/stderr"; }

# a binary PLY of the input, by 0 iterations (also the source of the truncated PLY)
if run "$work/sphere.xyz" "$work/sphere.ply" --iterations 0 &&
   [ "$(ply_vertices "$work/sphere.ply")" = "$n" ] &&
   grep -q -a '^format binary_little_endian 1.0' "$work/sphere.ply"; then
  pass "0 iterations convert $n points to a binary PLY"
else
  fail "0 iterations" "exit $?; $(head -c 300 "$work/stderr")"
fi
size=$(wc -c < "$work/sphere.ply")
head -c $((size / 2)) "$work/sphere.ply" > "$work/truncated.ply"
head -c 60 "$work/sphere.ply" > "$work/truncated_header.ply"

if run "$work/sphere.xyz" "$work/out.ply" --oracle sphere; then
  v="$(ply_vertices "$work/out.ply")"
  if [ "$v" = "$((4 * n - 6))" ]; then
    pass "1 iteration on $n sphere points, --oracle sphere: exit 0, a PLY of 4n-6 = $v vertices"
  else
    fail "1 iteration on $n sphere points, --oracle sphere" "the PLY has '$v' vertices, expected $((4 * n - 6))"
  fi
  grep -q 'iteration 1/1' "$work/stderr" && grep -q 'wrote' "$work/stderr" &&
    pass "the phases are reported on stderr" || fail "phase report" "$(head -c 300 "$work/stderr")"
else
  fail "1 iteration on $n sphere points, --oracle sphere" "exit $?; $(head -c 300 "$work/stderr")"
fi

if run "$work/sphere.ply" "$work/out2.ply" --iterations 2 --ascii --quiet --oracle sphere; then
  v="$(ply_vertices "$work/out2.ply")"
  m1=$((4 * n - 6))
  if [ "$v" = "$((4 * m1 - 6))" ] && grep -q '^format ascii 1.0' "$work/out2.ply" && [ ! -s "$work/stderr" ]; then
    pass "2 iterations from a binary PLY to an ASCII PLY, quiet: $v vertices, nothing on stderr"
  else
    fail "2 iterations, ASCII, quiet" "$v vertices (expected $((4 * m1 - 6))), stderr: $(head -c 200 "$work/stderr")"
  fi
else
  fail "2 iterations, ASCII, quiet" "exit $?; $(head -c 300 "$work/stderr")"
fi

# the normals of a PLY output: nx ny nz after x y z, unit, within 1 degree of x/|x| (outward);
# the input above was itself a PLY with normals, read back
ply_normals_check() {
  awk 'BEGIN { body = 0; props = "" }
       !body { if ($1 == "property") props = props " " $3; if ($1 == "end_header") body = 1; next }
       { n++; r = sqrt($1 * $1 + $2 * $2 + $3 * $3); l = sqrt($4 * $4 + $5 * $5 + $6 * $6);
         c = ($1 * $4 + $2 * $5 + $3 * $6) / (r * l);
         if (NF != 6 || l < 1 - 1e-9 || l > 1 + 1e-9 || c < cos(atan2(1, 1) / 45)) b++ }
       END { if (props != " x y z nx ny nz") print "properties" props; else print b + 0 }' "$1"
}
bad="$(ply_normals_check "$work/out2.ply")"
if [ "$bad" = 0 ]; then
  pass "a PLY OUTPUT holds nx ny nz: unit, within 1 degree of x/|x|, outward (from a PLY input with normals)"
else
  fail "normals in the PLY output" "$bad"
fi
if run "$work/sphere.xyz" "$work/no_normals.ply" --ascii -q --oracle sphere --no-normals &&
   ! grep -q -a 'property double nx' "$work/no_normals.ply" &&
   [ "$(ply_vertices "$work/no_normals.ply")" = "$((4 * n - 6))" ]; then
  pass "--no-normals writes x y z only"
else
  fail "--no-normals" "exit $?; $(head -c 300 "$work/stderr")"
fi

# --output-size: whole iterations, then a partial one, to exactly the points asked
want=$((4 * (4 * n - 6) + 100))
if run "$work/sphere.xyz" "$work/sized.ply" --output-size "$want" -q --oracle sphere &&
   [ "$(ply_vertices "$work/sized.ply")" = "$want" ]; then
  pass "--output-size $want from $n sphere points: $want vertices"
else
  fail "--output-size $want" "$(ply_vertices "$work/sized.ply" 2> /dev/null) vertices; exit $?; $(head -c 300 "$work/stderr")"
fi

if run "$work/sphere.xyz" "$work/t1.xyz" --iterations 2 --threads 1 -q --oracle sphere &&
   run "$work/sphere.xyz" "$work/t2.xyz" --iterations 2 --threads 2 -q --oracle sphere &&
   run "$work/sphere.xyz" "$work/tall.xyz" --iterations 2 -q --oracle sphere &&
   cmp -s "$work/t1.xyz" "$work/t2.xyz" && cmp -s "$work/t1.xyz" "$work/tall.xyz"; then
  pass "--threads 1, --threads 2 and the default give the same bytes"
else
  fail "--threads" "the outputs differ or a run failed: $(head -c 300 "$work/stderr")"
fi

if [ "$max_dimension" -lt 4 ]; then
  skip "--dimension 4 on 1500 random points of S^3"
elif run "$work/sphere4.xyz" "$work/out4.xyz" --dimension 4 --oracle sphere; then
  bad=$(awk '{ r = sqrt($1 * $1 + $2 * $2 + $3 * $3 + $4 * $4); d = r - 1; if (d < 0) d = -d;
               if (NF != 4 || d > 1e-9) b++ } END { print b + 0 }' "$work/out4.xyz")
  lines=$(wc -l < "$work/out4.xyz")
  if [ "$bad" = 0 ] && [ "$lines" -gt 1500 ]; then
    pass "--dimension 4 on 1500 random points of S^3: exit 0, $lines points, all of norm 1 to 1e-9"
  else
    fail "--dimension 4" "$bad of $lines output points are not 4 numbers of norm 1 to 1e-9"
  fi
else
  fail "--dimension 4" "exit $?; $(head -c 300 "$work/stderr")"
fi

if run "$work/dup.xyz" "$work/merged.ply" --merge-duplicates --oracle sphere &&
   grep -q 'merged 1 duplicate' "$work/stderr" &&
   [ "$(ply_vertices "$work/merged.ply")" = "$((4 * n - 6))" ]; then
  pass "--merge-duplicates merges the planted duplicate with a warning"
else
  fail "--merge-duplicates" "$(head -c 300 "$work/stderr")"
fi

if run "$work/big.xyz" "$work/projected.ply" --project-to-sphere -q --oracle sphere &&
   grep -q "projected $n of $n points" "$work/stderr" &&
   [ "$(ply_vertices "$work/projected.ply")" = "$((4 * n - 6))" ]; then
  pass "--project-to-sphere projects the $n points with a warning, even with --quiet"
else
  fail "--project-to-sphere" "$(head -c 300 "$work/stderr")"
fi

if run --help && grep -q 'usage: meshless_subdivide' "$work/stdout" &&
   grep -q 'fast-marching (default)' "$work/stdout" && grep -q -e '--grid-spacing' "$work/stdout"; then
  pass "--help prints the usage (fast-marching the default, --grid-spacing) and exits 0"
else
  fail "--help" "exit $?"
fi

# --version: every tool prints the version of version.h and exits 0
version="$(sed -n 's/^#define CGAL_MESHLESS_SUBDIVISION_VERSION "\(.*\)"$/\1/p' \
  "$(dirname "$0")/../include/CGAL/Meshless_subdivision/version.h")"
for t in meshless_subdivide meshless_simplify meshless_geodesics; do
  if [ -n "$version" ] && "$bin/$t" --version > "$work/stdout" 2> "$work/stderr" &&
     grep -q "^$t $version " "$work/stdout" && grep -q 'GPL-3.0-or-later' "$work/stdout"; then
    pass "$t --version prints $version and the licence, and exits 0"
  else
    fail "$t --version" "$(head -c 300 "$work/stdout") $(head -c 300 "$work/stderr")"
  fi
done

# The fast-marching and extrinsic oracles, on nf sphere points: about 4n - 6
# points, all near the unit sphere.
# check_sphere_run NAME FILE: the vertex count within 3% of 4nf-6, every point within 0.01 of the sphere
check_sphere_run() {
  local name="$1" file="$2" v target far
  v="$(ply_vertices "$file")"
  target=$((4 * nf - 6))
  far=$(awk '/^end_header/ { body = 1; next } body { r = sqrt($1 * $1 + $2 * $2 + $3 * $3); d = r - 1;
             if (d < 0) d = -d; if (d > 0.01) b++; if (d > w) w = d } END { printf "%d %.3g\n", b + 0, w }' "$file")
  if [ -n "$v" ] && awk -v v="$v" -v t="$target" 'BEGIN { d = v - t; if (d < 0) d = -d; exit !(d <= 0.03 * t) }' &&
     [ "${far%% *}" = 0 ]; then
    pass "$name: exit 0, $v vertices (4n-6 = $target), largest distance to the sphere ${far#* }"
  else
    fail "$name" "$v vertices (4n-6 = $target, 3% allowed), $far (points farther than 0.01 from the sphere, largest)"
  fi
}

if run "$work/sphere_fm.xyz" "$work/fm.ply" --ascii; then
  check_sphere_run "the default oracle (fast-marching), 1 iteration on $nf sphere points" "$work/fm.ply"
  bad="$(ply_normals_check "$work/fm.ply")"
  [ "$bad" = 0 ] && pass "the default oracle's normals: unit, within 1 degree of x/|x|, outward" ||
    fail "the default oracle's normals" "$bad"
  grep -q 'natural neighbours from the local charts (every chart certified), no band built' "$work/stderr" &&
    grep -q 'fast-marching oracle' "$work/stderr" &&
    pass "the fast-marching oracle reports natural neighbours from the local charts on stderr (every chart certified on the sphere)" ||
    fail "fast-marching report" "$(head -c 400 "$work/stderr")"
  # --chart-neighbors 0: every natural neighbour from the band's Voronoi diagram
  if run "$work/sphere_fm.xyz" "$work/fm_band.ply" --ascii --chart-neighbors 0; then
    check_sphere_run "--chart-neighbors 0 (the band's neighbours), 1 iteration on $nf sphere points" "$work/fm_band.ply"
    grep -q 'grid spacing dx = ' "$work/stderr" && grep -q 'band radius r = ' "$work/stderr" &&
      grep -q 'band vertices' "$work/stderr" &&
      pass "--chart-neighbors 0: the oracle reports dx, r, the band half-width and its vertices on stderr" ||
      fail "--chart-neighbors 0 report" "$(head -c 400 "$work/stderr")"
  else
    fail "--chart-neighbors 0" "exit $?; $(head -c 300 "$work/stderr")"
  fi
else
  fail "the default oracle (fast-marching)" "exit $?; $(head -c 300 "$work/stderr")"
fi

# the input's per-point properties carried to the output: an ASCII PLY of the
# 400 sphere points with normals, colours red = 127.5 (z + 1), green =
# 127.5 (x + 1), blue = 7 (uchar) and intensity = z (float); each output
# point's values are the weighted averages of its neighbourhood's, so they
# follow the linear functions at the neighbourhood's Euclidean centroid,
# which lies inside the sphere by about the chord's sagitta (1 - cos 0.18 =
# 0.016 a rule at this spacing): red and green within 6 (mean within 2),
# intensity within 0.05; blue stays 7; the normals are the output's own
awk 'BEGIN { print "ply\nformat ascii 1.0\nelement vertex '"$nf"'";
             print "property double x\nproperty double y\nproperty double z";
             print "property float nx\nproperty float ny\nproperty float nz";
             print "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float intensity";
             print "end_header" }
     { printf "%s %s %s %s %s %s %d %d 7 %.9g\n", $1, $2, $3, $1, $2, $3, int(127.5 * ($3 + 1) + 0.5),
              int(127.5 * ($1 + 1) + 0.5), $3 }' "$work/sphere_fm.xyz" > "$work/coloured.ply"
if run "$work/coloured.ply" "$work/coloured_out.ply" --ascii; then
  bad="$(awk 'BEGIN { body = 0; props = "" }
       !body { if ($1 == "property") props = props " " $3; if ($1 == "end_header") body = 1; next }
       { n++; dr = $7 - 127.5 * ($3 + 1); dg = $8 - 127.5 * ($1 + 1); di = $10 - $3;
         if (dr < 0) dr = -dr; if (dg < 0) dg = -dg; if (di < 0) di = -di;
         sr += dr; if (NF != 10 || dr > 6 || dg > 6 || $9 != 7 || di > 0.05 || $7 != int($7)) b++ }
       END { if (sr > 2 * n) b++;
             if (props != " x y z nx ny nz red green blue intensity") print "properties" props; else print b + 0, n }' \
       "$work/coloured_out.ply")"
  normals_bad="$(awk '!body { if ($1 == "end_header") body = 1; next }
       { r = sqrt($1 * $1 + $2 * $2 + $3 * $3); l = sqrt($4 * $4 + $5 * $5 + $6 * $6);
         if ((($1 * $4 + $2 * $5 + $3 * $6) / (r * l)) < cos(atan2(1, 1) / 45)) b++ }
       END { print b + 0 }' "$work/coloured_out.ply")"
  if [ "${bad%% *}" = 0 ] && [ "${bad#* }" = "$(ply_vertices "$work/coloured_out.ply")" ] && [ "$normals_bad" = 0 ] &&
     grep -q "carrying 4 properties" "$work/stderr"; then
    pass "a PLY with normals and colours gives normals and colours out: ${bad#* } points, colours within 6 of the input's linear colouring (mean within 2), blue kept"
  else
    fail "properties carried to the output" "$bad; normals off: $normals_bad; $(head -c 300 "$work/stderr")"
  fi
else
  fail "properties carried to the output" "exit $?; $(head -c 300 "$work/stderr")"
fi
# properties through the parts, the outliers and the simplification: the
# coloured sphere, the same moved by (3, 0, 0), and 3 outliers coloured
# (1, 2, 3) far away, simplified to 600 base points: two parts subdivided,
# every output point of the spheres coloured as the linear colouring of its
# own position (within 12: at the base's spacing of about 0.2 the averaged
# colour lags by up to 8.5 near the poles), the outliers copied last
# with their own colours and intensities
{ sed -n '1,/^end_header/p' "$work/coloured.ply" | sed "s/^element vertex .*/element vertex $((2 * nf + 3))/"
  sed '1,/^end_header/d' "$work/coloured.ply"
  sed '1,/^end_header/d' "$work/coloured.ply" | awk '{ $1 = sprintf("%.17g", $1 + 3); print }'
  printf '40 40 40 0 0 1 1 2 3 0.5\n-40 40 40 0 0 1 1 2 3 0.5\n40 -40 -40 0 0 1 1 2 3 0.5\n'; } > "$work/coloured_parts.ply"
if run "$work/coloured_parts.ply" "$work/coloured_parts_out.ply" --ascii --simplify 600; then
  bad="$(awk '!body { if ($1 == "end_header") body = 1; next }
       { n++; rows[n] = $0; r[n] = $7; g[n] = $8; b[n] = $9; z[n] = $3; x[n] = $1; it[n] = $10 }
       END { for (k = 1; k <= n - 3; k++) { dr = r[k] - 127.5 * (z[k] + 1); if (dr < 0) dr = -dr;
                                             if (dr > 12 || b[k] != 7) e++ }
             for (k = n - 2; k <= n; k++) if (r[k] != 1 || g[k] != 2 || b[k] != 3 || it[k] != 0.5) e++;
             print e + 0, n }' "$work/coloured_parts_out.ply")"
  if [ "${bad%% *}" = 0 ] && grep -q "2 separate parts" "$work/stderr" && grep -q "set aside 3 isolated points" "$work/stderr"; then
    pass "properties through two parts, 3 outliers and --simplify 600: ${bad#* } points, each coloured as its position, the outliers' colours kept"
  else
    fail "properties through parts, outliers and simplification" "$bad; $(head -c 400 "$work/stderr")"
  fi
else
  fail "properties through parts, outliers and simplification" "exit $?; $(head -c 300 "$work/stderr")"
fi
if run "$work/coloured.ply" "$work/coloured_out.xyz" && grep -q "red, green, blue, intensity) are not written" "$work/stderr"; then
  pass "an .xyz OUTPUT of a coloured input says that the properties are not written"
else
  fail "properties to an .xyz output" "exit $?; $(head -c 300 "$work/stderr")"
fi

if run "$work/sphere_fm.xyz" "$work/ex.ply" --ascii --oracle extrinsic -q; then
  check_sphere_run "--oracle extrinsic, 1 iteration on $nf sphere points" "$work/ex.ply"
else
  fail "--oracle extrinsic" "exit $?; $(head -c 300 "$work/stderr")"
fi

if run "$work/sphere_fm.xyz" "$work/sp.ply" --oracle sphere -q &&
   [ "$(ply_vertices "$work/sp.ply")" = "$((4 * nf - 6))" ]; then
  pass "--oracle sphere on the same $nf points: exactly 4n-6 = $((4 * nf - 6)) vertices"
else
  fail "--oracle sphere on $nf points" "$(ply_vertices "$work/sp.ply" 2> /dev/null) vertices; $(head -c 300 "$work/stderr")"
fi

# meshless_geodesics: the distances from point 0 against the great circles
if [ ! -x "$geodesics" ]; then
  fail "meshless_geodesics" "$geodesics is not an executable; build the target meshless_geodesics"
elif "$geodesics" "$work/sphere_geo.xyz" "$work/dist.txt" --source 0 > "$work/stdout" 2> "$work/stderr"; then
  lines=$(wc -l < "$work/dist.txt")
  first=$(head -n 1 "$work/dist.txt")
  err=$(awk 'NR == FNR { x[NR] = $1; y[NR] = $2; z[NR] = $3; next }
             { j = FNR; c = x[1] * x[j] + y[1] * y[j] + z[1] * z[j]; if (c > 1) c = 1; if (c < -1) c = -1;
               g = atan2(sqrt(1 - c * c), c);
               if (g > 0.3) { e = ($1 - g) / g; if (e < 0) e = -e; s += e; k++ } }
             END { if (k) printf "%.4f %d\n", s / k, k; else print "nan 0" }' "$work/sphere_geo.xyz" "$work/dist.txt")
  if [ "$lines" = "$ng" ] && [ "$first" = 0 ] &&
     awk -v e="${err%% *}" 'BEGIN { exit !(e == e + 0 && e < 0.03) }'; then
    pass "meshless_geodesics --source 0 on $ng sphere points: $lines lines, line 1 is 0, mean relative error ${err%% *} against acos(p0.pj) over the ${err#* } points farther than 0.3"
  else
    fail "meshless_geodesics --source 0" "$lines lines (expected $ng), line 1 '$first' (expected 0), mean relative error '${err%% *}' (expected < 0.03)"
  fi
  grep -q 'grid spacing dx = ' "$work/stderr" && grep -q 'band vertices' "$work/stderr" &&
    pass "meshless_geodesics reports dx, r and the band on stderr" ||
    fail "meshless_geodesics report" "$(head -c 400 "$work/stderr")"
  # --grid-spacing-factor 0.5: twice the default factor 0.25, so twice the dx,
  # and the distances still within 4% (1.35% at 0.25, 2.96% at 0.5 on these 800 points)
  dx_default=$(sed -n 's/.*grid spacing dx = \([0-9.e+-]*\).*/\1/p' "$work/stderr" | head -n 1)
  if "$geodesics" "$work/sphere_geo.xyz" "$work/dist_coarse.txt" --source 0 --grid-spacing-factor 0.5 \
       > "$work/stdout" 2> "$work/stderr"; then
    dx_coarse=$(sed -n 's/.*grid spacing dx = \([0-9.e+-]*\).*/\1/p' "$work/stderr" | head -n 1)
    err=$(awk 'NR == FNR { x[NR] = $1; y[NR] = $2; z[NR] = $3; next }
               { j = FNR; c = x[1] * x[j] + y[1] * y[j] + z[1] * z[j]; if (c > 1) c = 1; if (c < -1) c = -1;
                 g = atan2(sqrt(1 - c * c), c);
                 if (g > 0.3) { e = ($1 - g) / g; if (e < 0) e = -e; s += e; k++ } }
               END { if (k) printf "%.4f\n", s / k; else print "nan" }' "$work/sphere_geo.xyz" "$work/dist_coarse.txt")
    if awk -v a="$dx_default" -v b="$dx_coarse" -v e="$err" \
         'BEGIN { exit !(a > 0 && b / a > 1.99 && b / a < 2.01 && e == e + 0 && e < 0.04) }'; then
      pass "meshless_geodesics --grid-spacing-factor 0.5: dx $dx_coarse, twice the default $dx_default; mean relative error $err"
    else
      fail "meshless_geodesics --grid-spacing-factor 0.5" "dx '$dx_coarse' against the default '$dx_default' (expected twice), mean relative error '$err' (expected < 0.04)"
    fi
  else
    fail "meshless_geodesics --grid-spacing-factor 0.5" "exit $?; $(head -c 300 "$work/stderr")"
  fi
else
  fail "meshless_geodesics --source 0" "exit $?; $(head -c 300 "$work/stderr")"
fi

# ---------------------------------------------------------------------------
# Refusals: expect_refusal NAME CODE WORD INPUT OUTPUT [OPTIONS...]
# checks the exit code, a non-empty stderr holding WORD, no new OUTPUT (an
# OUTPUT that existed, such as the input itself, unchanged), no temporary
# file, and an unchanged input.

state() {
  if [ -d "$1" ]; then echo "directory: $(ls -a "$1" | tr '\n' ' ')"
  elif [ -e "$1" ]; then cksum < "$1"
  else echo absent; fi
}

expect_refusal() {
  local name="$1" code="$2" word="$3" input="$4" output="$5"
  shift 5
  local input_before output_before rc why=""
  input_before="$(state "$input")"
  output_before="$(state "$output")"
  "$tool" "$input" "$output" "$@" > "$work/stdout" 2> "$work/stderr"
  rc=$?
  [ "$rc" -eq "$code" ] || why="exit $rc, expected $code"
  if [ ! -s "$work/stderr" ]; then
    why="${why:+$why; }nothing on stderr"
  elif ! grep -q -F -e "$word" "$work/stderr"; then
    why="${why:+$why; }stderr lacks '$word'"
  fi
  [ "$(state "$output")" = "$output_before" ] || why="${why:+$why; }the output $output was written"
  [ "$(state "$input")" = "$input_before" ] || why="${why:+$why; }the input changed"
  [ -z "$(temporaries)" ] || why="${why:+$why; }a temporary file is left: $(temporaries)"
  if [ -z "$why" ]; then
    pass "$name: exit $rc, '$(grep -m 1 'error:' "$work/stderr" | cut -c 1-160)'"
  else
    fail "$name" "$why; stderr: $(head -c 300 "$work/stderr")"
  fi
}

o="$work/refused.ply"
expect_refusal "empty file" 2 "contains no points" "$work/empty.xyz" "$o"
expect_refusal "only comments" 2 "contains no points" "$work/comments.xyz" "$o"
expect_refusal "text that is not numbers" 2 "line 3" "$work/text.xyz" "$o"
expect_refusal "text that is not numbers names the token" 2 "'abc'" "$work/text.xyz" "$o"
expect_refusal "a line with 2 numbers" 2 "line 9" "$work/short.xyz" "$o"
expect_refusal "fewer than m+1 points" 2 "at least 4" "$work/few.xyz" "$o"
if [ "$max_dimension" -ge 4 ]; then
  expect_refusal "fewer than m+1 points in R^4" 2 "at least 5" "$work/few4.xyz" "$o" --dimension 4
else
  expect_refusal "--dimension 4 in a build up to R^3" 2 "MESHLESS_MAX_DIMENSION=3" "$work/few4.xyz" "$o" --dimension 4
fi
expect_refusal "NaN" 2 "NaN" "$work/nan.xyz" "$o"
expect_refusal "NaN names the line" 2 "line 5" "$work/nan.xyz" "$o"
expect_refusal "inf" 2 "infinite" "$work/inf.xyz" "$o"
expect_refusal "a truncated binary PLY" 2 "truncated" "$work/truncated.ply" "$o"
expect_refusal "a truncated binary PLY gives the header's count" 2 "announces $n vertices" "$work/truncated.ply" "$o"
expect_refusal "a PLY cut in its header" 2 "end_header" "$work/truncated_header.ply" "$o"
expect_refusal "duplicate points" 2 "--merge-duplicates" "$work/dup.xyz" "$o"
expect_refusal "duplicate points name the indices" 2 "points 9 and $n" "$work/dup.xyz" "$o"
expect_refusal "points off the sphere" 2 "--project-to-sphere" "$work/big.xyz" "$o" --oracle sphere
expect_refusal "a missing input file" 2 "no such file" "$work/missing.xyz" "$o"
expect_refusal "an output in a missing directory" 2 "does not exist" "$work/sphere.xyz" "$work/nodir/out.ply"
[ -e "$work/nodir" ] && fail "an output in a missing directory" "the directory was created"
expect_refusal "an unsupported output extension" 2 "not supported" "$work/sphere.xyz" "$work/out.obj"
expect_refusal "an output that is a directory" 2 "directory" "$work/sphere.xyz" "$work"
expect_refusal "OUTPUT == INPUT" 2 "same file" "$work/sphere.xyz" "$work/sphere.xyz"
expect_refusal "OUTPUT == INPUT spelt otherwise" 2 "same file" "$work/sphere.xyz" "$work/./sphere.xyz"
expect_refusal "OUTPUT a hard link of INPUT" 2 "same file" "$work/sphere.xyz" "$work/hardlink.xyz"
expect_refusal "an unknown option" 2 "--frobnicate" "$work/sphere.xyz" "$o" --frobnicate
expect_refusal "--iterations -1" 2 "--iterations must be a whole number >= 0" "$work/sphere.xyz" "$o" --iterations -1
expect_refusal "--iterations abc" 2 "--iterations" "$work/sphere.xyz" "$o" --iterations abc
expect_refusal "--output-size with --iterations" 2 "not both" "$work/sphere.xyz" "$o" --output-size 1000 --iterations 2
expect_refusal "--output-size below the input" 2 "only adds points" "$work/sphere.xyz" "$o" --output-size 100
expect_refusal "--dimension 2" 2 "--dimension must be 3, 4, 5 or 6" "$work/sphere.xyz" "$o" --dimension 2
expect_refusal "--threads 0" 2 "--threads" "$work/sphere.xyz" "$o" --threads 0
expect_refusal "--weights unknown" 2 "reciprocal" "$work/sphere.xyz" "$o" --weights bad
expect_refusal "--oracle unknown" 2 "fast-marching" "$work/sphere.xyz" "$o" --oracle geodesic
expect_refusal "--project-to-sphere with the fast-marching oracle" 2 "--oracle sphere" "$work/big.xyz" "$o" --project-to-sphere
expect_refusal "--grid-spacing with the sphere oracle" 2 "fast-marching" "$work/sphere.xyz" "$o" --oracle sphere --grid-spacing 0.1
expect_refusal "--band-radius 0 (must be > 0)" 2 "--band-radius must be" "$work/sphere.xyz" "$o" --band-radius 0
expect_refusal "--grid-spacing -1 (must be > 0)" 2 "--grid-spacing must be" "$work/sphere.xyz" "$o" --grid-spacing -1
expect_refusal "--grid-spacing-factor 0 (must be > 0)" 2 "--grid-spacing-factor must be" "$work/sphere.xyz" "$o" --grid-spacing-factor 0
expect_refusal "--grid-spacing and --grid-spacing-factor together" 2 "not both" "$work/sphere.xyz" "$o" --grid-spacing 0.1 --grid-spacing-factor 0.5
expect_refusal "--grid-spacing-factor with the sphere oracle" 2 "fast-marching" "$work/sphere.xyz" "$o" --oracle sphere --grid-spacing-factor 0.5
expect_refusal "--manifold-dimension 3 in R^3" 2 "--manifold-dimension" "$work/sphere.xyz" "$o" --manifold-dimension 3
expect_refusal "--band-radius 0.001: too thin a band" 2 "radius" "$work/sphere_fm.xyz" "$o" --band-radius 0.001
expect_refusal "--grid-spacing 1e-6: beyond the memory budget" 2 "GiB" "$work/sphere_fm.xyz" "$o" --grid-spacing 1e-6
grep -q -e '--grid-spacing' "$work/stderr" && grep -q -e '--memory-budget' "$work/stderr" &&
  pass "the memory refusal names --memory-budget and --grid-spacing" ||
  fail "the memory refusal" "$(grep error: "$work/stderr" | head -c 400)"
if [ "$max_dimension" -ge 4 ]; then
  expect_refusal "a 3D file read in R^4" 2 "line 1" "$work/sphere.xyz" "$o" --dimension 4
else
  skip "a 3D file read in R^4"
fi
expect_refusal "too many iterations for the memory" 2 "fewer iterations" "$work/sphere.xyz" "$o" --iterations 40

# a failure while computing: on the octahedron the refinement neighbourhood of
# an edge is all six points, whose centroid (the origin) has no direction
printf '1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n' > "$work/octahedron.xyz"
expect_refusal "a failure while computing (octahedron)" 3 "subdivision failed" "$work/octahedron.xyz" "$o" --oracle sphere

# missing arguments: no INPUT, no OUTPUT
for args in "" "$work/sphere.xyz"; do
  # shellcheck disable=SC2086
  "$tool" $args > "$work/stdout" 2> "$work/stderr"
  rc=$?
  if [ "$rc" -eq 2 ] && grep -q 'missing' "$work/stderr"; then
    pass "missing arguments ('${args:+INPUT}'): exit 2, '$(head -n 1 "$work/stderr" | cut -c 1-150)'"
  else
    fail "missing arguments ('$args')" "exit $rc; $(head -c 300 "$work/stderr")"
  fi
done

# meshless_geodesics refusals: the same checks, with its own tool
if [ -x "$geodesics" ]; then
  tool="$geodesics"
  g="$work/refused.txt"
  expect_refusal "meshless_geodesics --source $nf (out of range)" 2 "out of range" "$work/sphere_fm.xyz" "$g" --source "$nf"
  expect_refusal "meshless_geodesics without --source" 2 "--source" "$work/sphere_fm.xyz" "$g"
  expect_refusal "meshless_geodesics --source -1" 2 "--source" "$work/sphere_fm.xyz" "$g" --source -1
  expect_refusal "meshless_geodesics --band-radius 0.001" 2 "radius" "$work/sphere_fm.xyz" "$g" --source 0 --band-radius 0.001
  expect_refusal "meshless_geodesics --grid-spacing 1e-6" 2 "GiB" "$work/sphere_fm.xyz" "$g" --source 0 --grid-spacing 1e-6
  expect_refusal "meshless_geodesics on a missing file" 2 "no such file" "$work/missing.xyz" "$g" --source 0
  expect_refusal "meshless_geodesics OUTPUT == INPUT" 2 "same file" "$work/sphere_fm.xyz" "$work/sphere_fm.xyz" --source 0
  expect_refusal "meshless_geodesics on duplicate points" 2 "same point" "$work/dup.xyz" "$g" --source 0
fi

# meshless_simplify: intrinsic farthest point simplification of ns sphere
# points, then meshless_subdivide --simplify
simplify="$bin/meshless_simplify"
tool="$bin/meshless_subdivide"
ns=1500
sphere_points "$ns" > "$work/sphere_dense.xyz"
if [ ! -x "$simplify" ]; then
  fail "meshless_simplify" "$simplify is not an executable; build the target meshless_simplify"
else
  if "$simplify" "$work/sphere_dense.xyz" "$work/base.xyz" --size 300 --indices "$work/base_idx.txt" \
       > "$work/stdout" 2> "$work/stderr"; then
    # every chosen point is an input point (the same text line), 300 distinct indices, the first is 0
    k=$(wc -l < "$work/base.xyz")
    distinct=$(sort -u "$work/base_idx.txt" | wc -l)
    first=$(head -n 1 "$work/base_idx.txt")
    same=$(awk 'NR == FNR { line[FNR - 1] = $0; next } { print line[$1] }' "$work/sphere_dense.xyz" "$work/base_idx.txt" |
           cmp -s - "$work/base.xyz" && echo yes || echo no)
    if [ "$k" = 300 ] && [ "$distinct" = 300 ] && [ "$first" = 0 ] && [ "$same" = yes ]; then
      pass "meshless_simplify --size 300 of $ns: 300 distinct input points, the first is point 0, --indices names them"
    else
      fail "meshless_simplify --size 300" "$k points, $distinct distinct indices, first '$first', points are the input's: $same"
    fi
    grep -q 'covering radius' "$work/stderr" && grep -q 'band vertices' "$work/stderr" &&
      pass "meshless_simplify reports the band and the covering radius" ||
      fail "meshless_simplify report" "$(head -c 400 "$work/stderr")"
  else
    fail "meshless_simplify --size 300" "exit $?; $(head -c 300 "$work/stderr")"
  fi
  # the farthest-point guarantee on the output: the smallest great-circle
  # distance between chosen points >= half the largest distance from an input
  # point to its nearest chosen point
  if "$simplify" "$work/sphere_dense.xyz" "$work/base_h.xyz" --spacing 0.2 -q > "$work/stdout" 2> "$work/stderr"; then
    cover=$(awk 'NR == FNR { bx[FNR] = $1; by[FNR] = $2; bz[FNR] = $3; nb = FNR; next }
                 { best = 10; for (j = 1; j <= nb; j++) { c = $1 * bx[j] + $2 * by[j] + $3 * bz[j];
                   if (c > 1) c = 1; g = atan2(sqrt(1 - c * c), c); if (g < best) best = g }
                   if (best > worst) worst = best }
                 END { sep = 10; for (i = 1; i <= nb; i++) for (j = i + 1; j <= nb; j++) {
                   c = bx[i] * bx[j] + by[i] * by[j] + bz[i] * bz[j]; if (c > 1) c = 1;
                   g = atan2(sqrt(1 - c * c), c); if (g < sep) sep = g }
                   printf "%.4f %.4f %d\n", worst, sep, nb }' "$work/base_h.xyz" "$work/sphere_dense.xyz")
    set -- $cover
    if awk -v c="$1" -v s="$2" 'BEGIN { exit !(c <= 0.2 * 1.05 && s >= 0.5 * c) }'; then
      pass "meshless_simplify --spacing 0.2: $3 points, covering radius $1 (great circles), separation $2 >= half of it"
    else
      fail "meshless_simplify --spacing 0.2" "$3 points, covering radius $1 (expected <= 0.21), separation $2 (expected >= $1 / 2)"
    fi
  else
    fail "meshless_simplify --spacing 0.2" "exit $?; $(head -c 300 "$work/stderr")"
  fi
  if run "$work/sphere_dense.xyz" "$work/simp.ply" --ascii --simplify 400; then
    check_sphere_run "meshless_subdivide --simplify 400: 1 iteration on 400 of $ns sphere points" "$work/simp.ply"
    grep -q "simplif" "$work/stderr" && grep -q "Voronoi diagram" "$work/stderr" &&
      pass "meshless_subdivide --simplify reports the simplification and reuses its Voronoi diagram" ||
      fail "meshless_subdivide --simplify report" "$(head -c 400 "$work/stderr")"
  else
    fail "meshless_subdivide --simplify 400" "exit $?; $(head -c 300 "$work/stderr")"
  fi
  ! grep -q "too coarse" "$work/stderr" &&
    pass "meshless_subdivide --simplify 400 of the sphere: no coarse-base warning" ||
    fail "meshless_subdivide --simplify 400 of the sphere warns of a coarse base set" "$(grep "too coarse" "$work/stderr" | head -c 400)"
  # a thin torus (tube radius 0.06 around a circle of radius 1, 200 x 12
  # points): 60 base points, 0.2 apart, cannot hold the tube, 1200 can
  awk 'BEGIN { pi = atan2(0, -1);
    for (i = 0; i < 200; i++) for (j = 0; j < 12; j++) {
      a = 2 * pi * (i + 0.5 * (j % 2)) / 200; b = 2 * pi * j / 12; r = 1 + 0.06 * cos(b);
      printf "%.17g %.17g %.17g\n", r * cos(a), r * sin(a), 0.06 * sin(b) } }' > "$work/thin_torus.xyz"
  if run "$work/thin_torus.xyz" "$work/thin_torus_60.xyz" --simplify 60; then
    grep -q "base set of 60 points is too coarse" "$work/stderr" && grep -q "thinner than the base set's spacing" "$work/stderr" &&
      pass "meshless_subdivide --simplify 60 of a thin torus warns that the base set is too coarse for a thin part" ||
      fail "meshless_subdivide --simplify 60 of a thin torus: no coarse-base warning" "$(head -c 600 "$work/stderr")"
  else
    fail "meshless_subdivide --simplify 60 of a thin torus" "exit $?; $(head -c 300 "$work/stderr")"
  fi
  # 20 sphere points: too coarse, and the size the warning names is not
  if run "$work/sphere_dense.xyz" "$work/sphere_20.xyz" --simplify 20 --iterations 0; then
    k=$(grep "base set of 20 points is too coarse" "$work/stderr" | grep -o "give --simplify [0-9]*" | grep -o "[0-9]*$")
    if [ -n "$k" ] && run "$work/sphere_dense.xyz" "$work/sphere_k.xyz" --simplify "$k" --iterations 0 &&
      ! grep -q "too coarse" "$work/stderr"; then
      pass "meshless_subdivide --simplify 20 of $ns sphere points warns and names --simplify $k, which does not warn"
    else
      fail "meshless_subdivide --simplify 20 of the sphere: the size named ('$k')" "$(head -c 600 "$work/stderr")"
    fi
  else
    fail "meshless_subdivide --simplify 20 of the sphere" "exit $?; $(head -c 300 "$work/stderr")"
  fi
  if run "$work/thin_torus.xyz" "$work/thin_torus_1200.xyz" --simplify 1200; then
    ! grep -q "too coarse" "$work/stderr" &&
      pass "meshless_subdivide --simplify 1200 of a thin torus: no coarse-base warning" ||
      fail "meshless_subdivide --simplify 1200 of a thin torus warns of a coarse base set" "$(grep "too coarse" "$work/stderr" | head -c 400)"
  else
    fail "meshless_subdivide --simplify 1200 of a thin torus" "exit $?; $(head -c 300 "$work/stderr")"
  fi
  o="$work/refused.ply"
  expect_refusal "meshless_subdivide --simplify beyond the input" 2 "--simplify" "$work/sphere_fm.xyz" "$o" --simplify 500
  expect_refusal "meshless_subdivide --simplify 2" 2 "--simplify" "$work/sphere_fm.xyz" "$o" --simplify 2
  tool="$simplify"
  expect_refusal "meshless_simplify without --size or --spacing" 2 "--size" "$work/sphere_fm.xyz" "$o"
  expect_refusal "meshless_simplify --size and --spacing" 2 "not both" "$work/sphere_fm.xyz" "$o" --size 10 --spacing 0.1
  expect_refusal "meshless_simplify --size beyond the input" 2 "more points" "$work/sphere_fm.xyz" "$o" --size 401
  expect_refusal "meshless_simplify --size -3" 2 "--size" "$work/sphere_fm.xyz" "$o" --size -3
  expect_refusal "meshless_simplify --spacing 0" 2 "--spacing" "$work/sphere_fm.xyz" "$o" --spacing 0
  expect_refusal "meshless_simplify --first out of range" 2 "out of range" "$work/sphere_fm.xyz" "$o" --size 10 --first 400
  expect_refusal "meshless_simplify on duplicate points" 2 "same point" "$work/dup.xyz" "$o" --size 10
  expect_refusal "meshless_simplify on NaN" 2 "NaN" "$work/nan.xyz" "$o" --size 10
  expect_refusal "meshless_simplify --band-radius 0.001" 2 "radius" "$work/sphere_fm.xyz" "$o" --size 10 --band-radius 0.001
  expect_refusal "meshless_simplify OUTPUT == INPUT" 2 "same file" "$work/sphere_fm.xyz" "$work/sphere_fm.xyz" --size 10
fi

# the real-shape experiment's own options: refused before any work, nothing written
experiment="$bin/real_shapes_experiment"
if [ -x "$experiment" ]; then
  while IFS='|' read -r args word; do
    # shellcheck disable=SC2086
    "$experiment" --data "$work" --output "$work/rs_out" $args > "$work/stdout" 2> "$work/stderr"
    rc=$?
    if [ "$rc" -eq 2 ] && grep -q -F -e "$word" "$work/stderr" && [ ! -e "$work/rs_out" ]; then
      pass "real_shapes_experiment $args: exit 2, '$(grep -m 1 'error:' "$work/stderr" | cut -c 1-160)'"
    else
      fail "real_shapes_experiment $args" "exit $rc, expected 2 and '$word'; stderr: $(head -c 300 "$work/stderr")"
    fi
  done <<'CASES'
--memory-budget 0|--memory-budget
--memory-budget -2|--memory-budget
--base-size 5|--base-size
--shapes nosuch|unknown shape 'nosuch'
CASES
fi

# ---------------------------------------------------------------------------
# Files: outputs that are not regular files, named pipes as input, long names,
# several outputs all or none, header counts checked against the file size

tool="$bin/meshless_subdivide"
# an output that is a FIFO, a device or a symbolic link: refused before any
# work, left as it is (a FIFO is not opened: timeout guards against a hang)
mkfifo "$work/out_fifo.ply"
timeout 60 "$tool" "$work/sphere.xyz" "$work/out_fifo.ply" --oracle sphere > "$work/stdout" 2> "$work/stderr"
rc=$?
if [ "$rc" = 2 ] && grep -q 'named pipe' "$work/stderr" && [ -p "$work/out_fifo.ply" ] &&
   ! grep -q '^read ' "$work/stderr" && [ -z "$(temporaries)" ]; then
  pass "an output that is a FIFO: exit 2 before reading, '$(grep -m 1 'error:' "$work/stderr" | cut -c 1-160)'"
else
  fail "an output that is a FIFO" "exit $rc; $(head -c 300 "$work/stderr")"
fi
timeout 60 "$tool" "$work/sphere.xyz" /dev/null --oracle sphere > "$work/stdout" 2> "$work/stderr"
rc=$?
if [ "$rc" = 2 ] && grep -q 'device' "$work/stderr" && [ -c /dev/null ]; then
  pass "an output that is a device (/dev/null): exit 2, '$(grep -m 1 'error:' "$work/stderr" | cut -c 1-160)'"
else
  fail "an output that is a device (/dev/null)" "exit $rc; $(head -c 300 "$work/stderr")"
fi
cp "$work/sphere.xyz" "$work/link_target.xyz"
ln -s "$work/link_target.xyz" "$work/link.xyz"
expect_refusal "an output that is a symbolic link" 2 "symbolic link" "$work/sphere.xyz" "$work/link.xyz" --oracle sphere
[ -L "$work/link.xyz" ] && cmp -s "$work/link_target.xyz" "$work/sphere.xyz" &&
  pass "the symbolic link and its target are left as they were" ||
  fail "the symbolic link output" "the link or its target changed"

# a named pipe as input: opened once and read as a stream (a reader that
# opened it twice would wait for a second writer, or read nothing)
for ext in ply xyz; do
  mkfifo "$work/in_fifo.$ext"
  if [ "$ext" = ply ]; then src="$work/sphere.ply"; else src="$work/sphere.xyz"; fi
  cat "$src" > "$work/in_fifo.$ext" &
  writer=$!
  timeout 60 "$tool" "$work/in_fifo.$ext" "$work/from_fifo.ply" --oracle sphere > "$work/stdout" 2> "$work/stderr"
  rc=$?
  kill "$writer" 2> /dev/null
  wait "$writer" 2> /dev/null
  v="$(ply_vertices "$work/from_fifo.ply" 2> /dev/null)"
  if [ "$rc" = 0 ] && [ "$v" = "$((4 * n - 6))" ]; then
    pass "a named pipe as input (.$ext): exit 0, $v vertices (4n-6)"
  else
    fail "a named pipe as input (.$ext)" "exit $rc, '$v' vertices; $(head -c 300 "$work/stderr")"
  fi
  rm -f "$work/in_fifo.$ext" "$work/from_fifo.ply"
done

# a name that leaves no room for the temporary suffix: refused before the work
long="$work/$(printf 'a%.0s' $(seq 1 250)).ply"   # 254 characters
expect_refusal "a 254-character output name" 2 "temporary" "$work/sphere_fm.xyz" "$long"
grep -q '^read \|subdividing' "$work/stderr" && fail "a 254-character output name" "refused only after reading"
long_idx="$work/$(printf 'b%.0s' $(seq 1 250)).txt"
tool="$bin/meshless_simplify"
expect_refusal "a 254-character --indices name" 2 "temporary" "$work/sphere_fm.xyz" "$work/simp_ok.xyz" --size 10 --indices "$long_idx"
tool="$bin/meshless_geodesics"
expect_refusal "a 254-character meshless_geodesics output name" 2 "temporary" "$work/sphere_fm.xyz" "$long_idx" --source 0
tool="$bin/meshless_subdivide"

# a PLY header whose counts the file cannot hold, and unknown property types
{ printf 'ply\nformat binary_little_endian 1.0\nelement nothing 1000000000000\nelement vertex %s\n' "$n"
  printf 'property double x\nproperty double y\nproperty double z\nend_header\n'
} > "$work/empty_element.ply"
tail -c $((24 * n)) "$work/sphere.ply" >> "$work/empty_element.ply"
expect_refusal "a PLY header with an empty element of 10^12 entries" 2 "1000000000000" "$work/empty_element.ply" "$o"
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex %s\n' "$n"
  printf 'property double x\nproperty double y\nproperty double z\n'
  printf 'element face 2000000000\nproperty list uint int vertex_indices\nend_header\n'; } > "$work/huge_faces.ply"
tail -c $((24 * n)) "$work/sphere.ply" >> "$work/huge_faces.ply"
printf '\377\377\377\177' >> "$work/huge_faces.ply"
expect_refusal "a PLY header with 2e9 faces in a small file" 2 "2000000000" "$work/huge_faces.ply" "$o"
# a list count of 2^31 - 1 in the data: read past when its element follows the vertices, refused before them
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex %s\n' "$n"
  printf 'property double x\nproperty double y\nproperty double z\n'
  printf 'element face 1\nproperty list uint int vertex_indices\nend_header\n'; } > "$work/huge_list.ply"
tail -c $((24 * n)) "$work/sphere.ply" >> "$work/huge_list.ply"
printf '\377\377\377\177\0\0\0\0' >> "$work/huge_list.ply"
if timeout 60 "$tool" "$work/huge_list.ply" "$work/huge_list_out.ply" --oracle sphere -q > "$work/stdout" 2> "$work/stderr" &&
   [ "$(ply_vertices "$work/huge_list_out.ply")" = "$((4 * n - 6))" ]; then
  pass "a PLY whose face after the vertices has a list count of 2^31 - 1: the vertices read, exit 0"
else
  fail "a PLY with a huge list count after the vertices" "exit $?; $(head -c 300 "$work/stderr")"
fi
{ printf 'ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uint int vertex_indices\n'
  printf 'element vertex %s\nproperty double x\nproperty double y\nproperty double z\nend_header\n' "$n"
  printf '\377\377\377\177'; } > "$work/huge_list_first.ply"
tail -c $((24 * n)) "$work/sphere.ply" >> "$work/huge_list_first.ply"
expect_refusal "a PLY list count of 2^31 - 1 before the vertices" 2 "2147483647 items" "$work/huge_list_first.ply" "$o"
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex %s\n' "$n"
  printf 'property double x\nproperty double y\nproperty double z\nproperty float128 w\nend_header\n'; } > "$work/float128.ply"
expect_refusal "a PLY vertex property of type float128" 2 "float128" "$work/float128.ply" "$o"

# an OFF file whose comment lines start with blanks, as CGAL's reader accepts
{ printf 'OFF\n  # an indented comment\n%s 0 0\n' "$n"; cat "$work/sphere.xyz"; } > "$work/indented.off"
if run "$work/indented.off" "$work/indented.ply" --oracle sphere -q &&
   [ "$(ply_vertices "$work/indented.ply")" = "$((4 * n - 6))" ]; then
  pass "an OFF comment line that starts with blanks is accepted"
else
  fail "an indented OFF comment" "exit $?; $(head -c 300 "$work/stderr")"
fi

# decimal commas: refused at the first such line, within seconds
awk '{ gsub(/\./, ","); print }' "$work/sphere_fm.xyz" > "$work/commas.xyz"
tool="$bin/meshless_geodesics"
expect_refusal "an XYZ file with decimal commas (meshless_geodesics)" 2 "decimal comma" "$work/commas.xyz" "$work/refused.txt" --source 0
tool="$bin/meshless_subdivide"

# ---------------------------------------------------------------------------
# Answers within seconds: option values checked against what they imply
# (each of these ran for minutes or hours before it was checked)

o="$work/refused.ply"
for t in meshless_subdivide meshless_simplify meshless_geodesics; do
  tool="$bin/$t"
  case "$t" in
    meshless_subdivide) out="$o"; extra="" ;;
    meshless_simplify) out="$work/refused.xyz"; extra="--size 50" ;;
    meshless_geodesics) out="$work/refused.txt"; extra="--source 0" ;;
  esac
  # shellcheck disable=SC2086
  expect_refusal "$t --grid-spacing 100 (the grid coarser than the points)" 2 "--grid-spacing 100 is larger than the mean distance" \
    "$work/sphere_fm.xyz" "$out" --grid-spacing 100 $extra
  # shellcheck disable=SC2086
  expect_refusal "$t --grid-spacing-factor 1e9" 2 "--grid-spacing-factor at most 1" \
    "$work/sphere_fm.xyz" "$out" --grid-spacing-factor 1e9 $extra
done
tool="$bin/meshless_subdivide"
# the largest factor allowed runs
if run "$work/sphere_fm.xyz" "$work/factor1.ply" --grid-spacing-factor 1 -q; then
  pass "--grid-spacing-factor 1, the largest allowed, runs: exit 0, $(ply_vertices "$work/factor1.ply") vertices"
else
  fail "--grid-spacing-factor 1" "exit $?; $(head -c 300 "$work/stderr")"
fi

# ---------------------------------------------------------------------------
# Messages that name the true cause

expect_refusal "--band-radius 1e9 (wider than the cloud)" 2 "larger than the diameter" "$work/sphere_fm.xyz" "$o" --band-radius 1e9
grep -q 'increase --grid-spacing' "$work/stderr" && fail "--band-radius 1e9" "the message says 'increase --grid-spacing'"
awk '{ printf "%.17g %.17g %.17g\n", $1 * 1e200, $2 * 1e200, $3 * 1e200 }' "$work/sphere_fm.xyz" > "$work/huge.xyz"
expect_refusal "coordinates of 1e200" 2 "scale the points down" "$work/huge.xyz" "$o"
grep -q 'must be positive' "$work/stderr" && fail "coordinates of 1e200" "the message speaks of the grid spacing"
awk '{ printf "%.17fe-310 %.17fe-310 %.17fe-310\n", $1, $2, $3 }' "$work/sphere_fm.xyz" > "$work/denormal.xyz"
if [ "$(sort -u "$work/denormal.xyz" | wc -l)" = "$nf" ]; then
  expect_refusal "distinct denormal points" 2 "scale the points up" "$work/denormal.xyz" "$o"
  grep -q 'same point' "$work/stderr" && fail "distinct denormal points" "called duplicates"
else
  fail "distinct denormal points" "the test data holds repeated points"
fi
run "$work/sphere.xyz" "$work/sphere_ascii.ply" --iterations 0 --ascii --no-normals
header_lines=$(awk '/^end_header/ { print NR; exit }' "$work/sphere_ascii.ply")
awk -v l=$((header_lines + 7)) 'NR == l { print "0.5 nan 0.5"; next } { print }' "$work/sphere_ascii.ply" > "$work/nan_ascii.ply"
expect_refusal "a NaN in an ASCII PLY names its line" 2 "line $((header_lines + 7))" "$work/nan_ascii.ply" "$o"

# ---------------------------------------------------------------------------
# Degenerate inputs: an error or a warning naming the cause, never a collapsed result

printf '1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n' > "$work/tetrahedron.xyz"
expect_refusal "a regular tetrahedron's 4 vertices" 2 "too few points for a neighbourhood" "$work/tetrahedron.xyz" "$o"
for k in 5 6 7 8 9 10; do
  sphere_points "$k" > "$work/few$k.xyz"
  expect_refusal "$k points of the sphere" 2 "too few points for a neighbourhood" "$work/few$k.xyz" "$o"
done
# the ellipsoid of axes (1, 1, 0.1) sampled like the 2144-point sphere: its
# rim is more curved than the spacing (meshless_geodesics: one band, the
# same oracle and warnings as meshless_subdivide)
sphere_points 2144 | awk '{ printf "%.17g %.17g %.17g\n", $1, $2, 0.1 * $3 }' > "$work/ellipsoid.xyz"
tool="$bin/meshless_geodesics"
if "$tool" "$work/ellipsoid.xyz" "$work/ellipsoid.txt" --source 0 > "$work/stdout" 2> "$work/stderr" &&
   grep -q 'warning: at [0-9]* of the 2144 points (.*%.*more curved, than the spacing' "$work/stderr"; then
  pass "the (1, 1, 0.1) ellipsoid: a warning, '$(grep -m 1 'warning: at' "$work/stderr" | cut -c 1-150)'"
else
  fail "the (1, 1, 0.1) ellipsoid" "no warning about the curvature; $(head -c 400 "$work/stderr")"
fi
sphere_points 2144 > "$work/sphere2144.xyz"
if "$tool" "$work/sphere2144.xyz" "$work/sphere2144.txt" --source 0 > "$work/stdout" 2> "$work/stderr" &&
   ! grep -q 'more curved' "$work/stderr"; then
  pass "the 2144-point sphere: no such warning"
else
  fail "the 2144-point sphere" "$(head -c 400 "$work/stderr")"
fi
tool="$bin/meshless_subdivide"

# 300 random points of S^5 in R^6: at the default grid (a quarter of the
# spacing in all 6 dimensions) the band would hold about 10^5 vertices per
# point and take minutes; it is refused before it is built, with the remedies
if [ "$max_dimension" -lt 6 ]; then
  skip "300 points of S^5 in R^6"
else
  awk 'BEGIN { srand(5); pi = atan2(0, -1);
               for (i = 0; i < 300; i++) { s = 0;
                 for (k = 0; k < 6; k++) { x[k] = sqrt(-2 * log(1 - rand())) * cos(2 * pi * rand()); s += x[k] * x[k] }
                 s = sqrt(s); printf "%.17g %.17g %.17g %.17g %.17g %.17g\n", x[0] / s, x[1] / s, x[2] / s, x[3] / s, x[4] / s, x[5] / s } }' \
    > "$work/sphere5.xyz"
  started=$(date +%s.%N)
  expect_refusal "300 points of S^5 in R^6 at the default grid" 2 "--max-band-vertices-per-point" \
    "$work/sphere5.xyz" "$work/sphere5_out.xyz" --dimension 6 --manifold-dimension 5
  echo "      (answered in $(awk -v a="$started" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }') s)"
  expect_refusal "300 points of S^5 in R^6: the grid named" 2 "--grid-spacing-factor 0.25" \
    "$work/sphere5.xyz" "$work/sphere5_out.xyz" --dimension 6 --manifold-dimension 5
  expect_refusal "--max-band-vertices-per-point -1" 2 "a number >= 0" \
    "$work/sphere5.xyz" "$work/sphere5_out.xyz" --dimension 6 --manifold-dimension 5 --max-band-vertices-per-point -1
fi

# ---------------------------------------------------------------------------
# Outliers: the 2144-point sphere with 21 points (1%) scattered 10 to 100
# radii away, inserted among the others.  They are set aside with a warning:
# the sphere comes out exactly as without them (the same lines, in the same
# order), and the outliers are copied after it unchanged; --drop-outliers
# leaves them out; --keep-outliers keeps them in the band, which is refused.

awk 'BEGIN { srand(20261218); pi = atan2(0, -1);
             for (k = 0; k < 21; k++) {
               z = 2 * rand() - 1; t = 2 * pi * rand(); r = 10 + 90 * rand(); s = sqrt(1 - z * z);
               printf "%.17g %.17g %.17g\n", r * s * cos(t), r * s * sin(t), r * z } }' > "$work/outliers.xyz"
awk 'NR == FNR { o[FNR] = $0; next } { print } FNR % 100 == 50 && k < 21 { print o[++k] }' \
  "$work/outliers.xyz" "$work/sphere2144.xyz" > "$work/sphere_outliers.xyz"
if run "$work/sphere2144.xyz" "$work/clean.xyz" -q &&
   run "$work/sphere_outliers.xyz" "$work/dirty.xyz"; then
  clean=$(wc -l < "$work/clean.xyz")
  dirty=$(wc -l < "$work/dirty.xyz")
  same=$(head -n "$clean" "$work/dirty.xyz" | cmp -s - "$work/clean.xyz" && echo yes || echo no)
  copied=$(tail -n 21 "$work/dirty.xyz" | largest_distance "$work/outliers.xyz" 0)
  if [ "$dirty" = $((clean + 21)) ] && [ "$same" = yes ] && [ "$copied" = 0 ] &&
     awk -v c="$clean" 'BEGIN { d = c - 8570; if (d < 0) d = -d; exit !(d <= 0.03 * 8570) }' &&
     grep -q 'warning: set aside 21 isolated points (outliers; the first is point 50,' "$work/stderr"; then
    pass "the sphere with 21 outliers: $clean sphere points as without them, the outliers copied unchanged, '$(grep -m 1 'set aside' "$work/stderr" | cut -c 1-90)'"
  else
    fail "the sphere with 21 outliers" "$dirty points (expected $clean + 21), sphere part the same: $same, outliers moved by up to $copied; $(grep -m 1 'set aside' "$work/stderr" | cut -c 1-200)"
  fi
  if run "$work/sphere_outliers.xyz" "$work/dropped.xyz" -q --drop-outliers &&
     cmp -s "$work/dropped.xyz" "$work/clean.xyz" && grep -q 'set aside 21 isolated points' "$work/stderr"; then
    pass "--drop-outliers: the output is that of the sphere alone, with the warning"
  else
    fail "--drop-outliers" "the output differs from the clean run's; $(head -c 300 "$work/stderr")"
  fi
else
  fail "the sphere with 21 outliers" "exit $?; $(head -c 300 "$work/stderr")"
fi
expect_refusal "--keep-outliers: the band must reach the outliers" 2 "band" "$work/sphere_outliers.xyz" "$o" \
  --keep-outliers
expect_refusal "--drop-outliers with --keep-outliers" 2 "contradict" "$work/sphere_outliers.xyz" "$o" \
  --drop-outliers --keep-outliers

# Clouds in parts: two copies of the nf-point sphere, 3 apart.  Each part is
# subdivided on its own: the first part's output is the lone sphere's, line
# for line, and the second's is it moved by (3, 0, 0) up to rounding;
# --expect-connected refuses the cloud.
cp "$work/sphere_fm.xyz" "$work/two_spheres.xyz"
awk '{ printf "%.17g %s %s\n", $1 + 3, $2, $3 }' "$work/sphere_fm.xyz" >> "$work/two_spheres.xyz"
if run "$work/sphere_fm.xyz" "$work/one.xyz" -q && run "$work/two_spheres.xyz" "$work/two.xyz"; then
  one=$(wc -l < "$work/one.xyz")
  two=$(wc -l < "$work/two.xyz")
  same=$(head -n "$one" "$work/two.xyz" | cmp -s - "$work/one.xyz" && echo yes || echo no)
  moved=$(tail -n +"$((one + 1))" "$work/two.xyz" | largest_distance "$work/one.xyz" 3)
  if [ "$two" = $((2 * one)) ] && [ "$same" = yes ] && awk -v w="$moved" 'BEGIN { exit !(w < 1e-9) }' &&
     grep -q "the cloud has 2 separate parts ($nf, $nf points)" "$work/stderr" &&
     awk -v v="$one" -v t=$((4 * nf - 6)) 'BEGIN { d = v - t; if (d < 0) d = -d; exit !(d <= 0.03 * t) }'; then
    pass "two spheres 3 apart: each subdivided on its own, $one points each (4n-6 = $((4 * nf - 6))), the second the first moved (largest difference $moved)"
  else
    fail "two spheres 3 apart" "$two points (expected 2 x $one), first part the lone sphere's: $same, second moved by (3, 0, 0) within $moved; $(grep -m 1 'parts' "$work/stderr")"
  fi
else
  fail "two spheres 3 apart" "exit $?; $(head -c 300 "$work/stderr")"
fi
expect_refusal "two spheres 3 apart with --expect-connected" 2 "--expect-connected" "$work/two_spheres.xyz" "$o" \
  --expect-connected --band-radius 0.2
# Close sheets: the sphere and a turned copy of it 1.5 times as large (the
# gap, 0.5, about two spacings of the outer sphere; the balls of the band join the two, its thin
# band does not).  Each is subdivided on its own: the inner sphere's output
# is the lone sphere's line for line, the outer's the lone sphere's turned
# and scaled within 1e-6, and no output point lies between the two (all
# within 0.01 of radius 1 or 1.5); --expect-connected refuses them.
cp "$work/sphere_fm.xyz" "$work/nested.xyz"
awk '{ printf "%.17g %.17g %.17g\n", 1.5 * $2, 1.5 * $3, 1.5 * $1 }' "$work/sphere_fm.xyz" >> "$work/nested.xyz"
awk '{ printf "%.17g %.17g %.17g\n", 1.5 * $2, 1.5 * $3, 1.5 * $1 }' "$work/one.xyz" > "$work/one_turned.xyz"
if run "$work/nested.xyz" "$work/nested_out.xyz"; then
  two=$(wc -l < "$work/nested_out.xyz")
  same=$(head -n "$one" "$work/nested_out.xyz" | cmp -s - "$work/one.xyz" && echo yes || echo no)
  outer=$(tail -n +"$((one + 1))" "$work/nested_out.xyz" | largest_distance "$work/one_turned.xyz" 0)
  between=$(awk '{ r = sqrt($1 * $1 + $2 * $2 + $3 * $3); if ((r - 1) ^ 2 > 1e-4 && (r - 1.5) ^ 2 > 1e-4) n++ }
                 END { print n + 0 }' "$work/nested_out.xyz")
  if [ "$two" = $((2 * one)) ] && [ "$same" = yes ] && awk -v w="$outer" 'BEGIN { exit !(w < 1e-6) }' &&
     [ "$between" = 0 ] && grep -q "separates the points into 2 surfaces ($nf, $nf points)" "$work/stderr"; then
    pass "nested spheres two spacings apart: each subdivided on its own, $one points each, none between them"
  else
    fail "nested spheres two spacings apart" "$two points (expected 2 x $one), inner the lone sphere's: $same, outer the lone sphere's turned and scaled within $outer, $between points between; $(grep -m 1 'surfaces' "$work/stderr" | head -c 300)"
  fi
else
  fail "nested spheres two spacings apart" "exit $?; $(head -c 300 "$work/stderr")"
fi
expect_refusal "nested spheres with --expect-connected" 2 "separate surfaces" "$work/nested.xyz" "$o" --expect-connected
# Close sheets with --simplify: 2000 sphere points and a turned copy 1.3
# times as large (0.3 apart, about three spacings), simplified to 300 points,
# whose spacing (about 0.3) would join the spheres: the simplification's band
# holds them apart, and each sphere is simplified and subdivided on its own,
# no output point between them (simplified first without the split, all
# 1299 output points lie between them).
sphere_points 2000 > "$work/nested_dense.xyz"
awk '{ printf "%.17g %.17g %.17g\n", 1.3 * $2, 1.3 * $3, 1.3 * $1 }' "$work/nested_dense.xyz" > "$work/outer.xyz"
cat "$work/outer.xyz" >> "$work/nested_dense.xyz"
if run "$work/nested_dense.xyz" "$work/nested_simplified.xyz" --simplify 300; then
  count=$(wc -l < "$work/nested_simplified.xyz")
  between=$(awk '{ r = sqrt($1 * $1 + $2 * $2 + $3 * $3); if ((r - 1) ^ 2 > 1e-4 && (r - 1.3) ^ 2 > 1e-4) n++ }
                 END { print n + 0 }' "$work/nested_simplified.xyz")
  if [ "$between" = 0 ] && [ "$count" -gt 1000 ] &&
     grep -q "the band of the input separates it into 2 surfaces (2000, 2000 points)" "$work/stderr"; then
    pass "nested spheres, --simplify 300: each simplified and subdivided on its own, $count points, none between them"
  else
    fail "nested spheres, --simplify 300" "$count points, $between between the spheres; $(grep -m 1 'surfaces' "$work/stderr" | head -c 300)"
  fi
else
  fail "nested spheres, --simplify 300" "exit $?; $(head -c 300 "$work/stderr")"
fi
# Two parts whose spacings differ 100 times: the sphere and a copy of it
# scaled by 0.01, 3 away.  Each part is subdivided at its own spacing: the
# second part's output, scaled back, is the lone sphere's within 1e-6.
cp "$work/sphere_fm.xyz" "$work/two_scales.xyz"
awk '{ printf "%.17g %.17g %.17g\n", 3 + 0.01 * $1, 0.01 * $2, 0.01 * $3 }' "$work/sphere_fm.xyz" >> "$work/two_scales.xyz"
if run "$work/two_scales.xyz" "$work/two_scales_out.xyz"; then
  two=$(wc -l < "$work/two_scales_out.xyz")
  back=$(tail -n +"$((one + 1))" "$work/two_scales_out.xyz" |
         awk '{ printf "%.17g %.17g %.17g\n", ($1 - 3) / 0.01, $2 / 0.01, $3 / 0.01 }' | largest_distance "$work/one.xyz" 0)
  if [ "$two" = $((2 * one)) ] && awk -v w="$back" 'BEGIN { exit !(w < 1e-6) }' &&
     grep -q "the cloud has 2 separate parts ($nf, $nf points)" "$work/stderr"; then
    pass "two parts 100 times apart in spacing: each subdivided at its own, $one points each, the small one the lone sphere scaled (largest difference $back)"
  else
    fail "two parts 100 times apart in spacing" "$two points (expected 2 x $one), the small part scaled back within $back; $(grep -m 1 'parts' "$work/stderr")"
  fi
else
  fail "two parts 100 times apart in spacing" "exit $?; $(head -c 300 "$work/stderr")"
fi
if run "$work/two_spheres.xyz" "$work/two_sized.xyz" -q --output-size 3000 &&
   [ "$(wc -l < "$work/two_sized.xyz")" = 3000 ]; then
  pass "two spheres, --output-size 3000: 3000 points, shared between the parts"
else
  fail "two spheres, --output-size 3000" "$(wc -l < "$work/two_sized.xyz" 2> /dev/null) points; $(head -c 300 "$work/stderr")"
fi

# ---------------------------------------------------------------------------
# Signals: SIGINT, SIGTERM, SIGHUP and SIGPIPE sent during the work, and
# SIGXFSZ from the file-size limit while writing: a message, no output, no
# temporary file

for sig in INT TERM HUP PIPE XFSZ; do
  env --default-signal="SIG$sig" "$tool" "$work/sphere_dense.xyz" "$work/signalled.ply" --iterations 3 \
    > "$work/stdout" 2> "$work/stderr" &
  pid=$!
  for _ in $(seq 1 600); do  # until the work has started (at most 60 s)
    grep -q '^subdividing:' "$work/stderr" 2> /dev/null && break
    sleep 0.1
  done
  kill -s "$sig" "$pid"
  { wait "$pid"; } 2> /dev/null  # (without the shell's note on a job ended by a signal)
  rc=$?
  expected=$((128 + $(kill -l "$sig")))
  [ "$sig" = XFSZ ] && expected=3
  if [ "$rc" = "$expected" ] && grep -q "stopped by SIG$sig" "$work/stderr" && [ ! -e "$work/signalled.ply" ] &&
     [ -z "$(temporaries)" ]; then
    pass "SIG$sig during the work: exit $rc, '$(grep -m 1 'stopped by' "$work/stderr" | cut -c 1-120)', no output, no temporary file"
  else
    fail "SIG$sig during the work" "exit $rc (expected $expected); $(tail -c 300 "$work/stderr")"
  fi
done
# SIGXFSZ raised by the kernel while the temporary file is written: both
# outputs of meshless_simplify absent (the points and --indices are written
# all or none), the temporary files removed
simplify="$bin/meshless_simplify"
( ulimit -f 8; exec "$simplify" "$work/sphere_dense.xyz" "$work/limited.xyz" --size 1000 --indices "$work/limited_idx.txt" ) \
  > "$work/stdout" 2> "$work/stderr"
rc=$?
if [ "$rc" = 3 ] && grep -q 'stopped by SIGXFSZ' "$work/stderr" && [ ! -e "$work/limited.xyz" ] &&
   [ ! -e "$work/limited_idx.txt" ] && [ -z "$(temporaries)" ]; then
  pass "the file-size limit (ulimit -f 8) while meshless_simplify writes: exit 3, neither file written, no temporary file"
else
  fail "the file-size limit while writing" "exit $rc; files: $(ls "$work" | grep limited); $(tail -c 300 "$work/stderr")"
fi

echo "$passed passed, $failed failed${skipped:+, $skipped skipped}"
[ "$failed" -eq 0 ]
