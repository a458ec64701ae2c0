#!/usr/bin/env bash
# Copyright (c) 2026 The Meshless subdivision authors.
# SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
#
# Drives meshless_subdivide as a user does: good runs, and bad input and
# usage that must be refused with exit 2, a message on stderr that names the
# problem, no output file, no temporary file, and the input unchanged.
#
#   bash test/cli_test.sh BIN_DIR        (BIN_DIR holds meshless_subdivide)
#
# Prints one line per case and, last, "N passed, M failed"; exits non-zero if
# any case failed.

set -u
export LC_ALL=C

bin="${1:?usage: cli_test.sh BIN_DIR (the directory that holds meshless_subdivide)}"
tool="$bin/meshless_subdivide"
if [ ! -x "$tool" ]; then
  echo "FAIL: $tool is not an executable; build the target meshless_subdivide"
  echo "0 passed, 1 failed"
  exit 1
fi

work="$(mktemp -d "${TMPDIR:-/tmp}/meshless_cli.XXXXXX")"
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

pass() { echo "PASS  $1"; passed=$((passed + 1)); }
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

# the vertex count of a PLY header
ply_vertices() { awk '/^end_header/ { exit } $1 == "element" && $2 == "vertex" { print $3 }' "$1"; }

temporaries() { find "$work" -name '*.tmp-*' | head -1; }

n=200
sphere_points "$n" > "$work/sphere.xyz"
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

if run "$work/sphere.xyz" "$work/out.ply"; then
  v="$(ply_vertices "$work/out.ply")"
  if [ "$v" = "$((4 * n - 6))" ]; then
    pass "1 iteration on $n sphere points: exit 0, a PLY of 4n-6 = $v vertices"
  else
    fail "1 iteration on $n sphere points" "the PLY has '$v' vertices, expected $((4 * n - 6))"
  fi
  grep -q 'iteration 1/1' "$work/stderr" && grep -q 'wrote' "$work/stderr" &&
    pass "the phases are reported on stderr" || fail "phase report" "$(head -c 300 "$work/stderr")"
else
  fail "1 iteration on $n sphere points" "exit $?; $(head -c 300 "$work/stderr")"
fi

if run "$work/sphere.ply" "$work/out2.ply" --iterations 2 --ascii --quiet; then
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

if run "$work/sphere.xyz" "$work/t1.xyz" --iterations 2 --threads 1 -q &&
   run "$work/sphere.xyz" "$work/t2.xyz" --iterations 2 --threads 2 -q &&
   run "$work/sphere.xyz" "$work/tall.xyz" --iterations 2 -q &&
   cmp -s "$work/t1.xyz" "$work/t2.xyz" && cmp -s "$work/t1.xyz" "$work/tall.xyz"; then
  pass "--threads 1, --threads 2 and the default give the same bytes"
else
  fail "--threads" "the outputs differ or a run failed: $(head -c 300 "$work/stderr")"
fi

if run "$work/sphere4.xyz" "$work/out4.xyz" --dimension 4 --oracle sphere; then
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

if run "$work/dup.xyz" "$work/merged.ply" --merge-duplicates &&
   grep -q 'merged 1 duplicate' "$work/stderr" &&
   [ "$(ply_vertices "$work/merged.ply")" = "$((4 * n - 6))" ]; then
  pass "--merge-duplicates merges the planted duplicate with a warning"
else
  fail "--merge-duplicates" "$(head -c 300 "$work/stderr")"
fi

if run "$work/big.xyz" "$work/projected.ply" --project-to-sphere -q &&
   grep -q "projected $n of $n points" "$work/stderr" &&
   [ "$(ply_vertices "$work/projected.ply")" = "$((4 * n - 6))" ]; then
  pass "--project-to-sphere projects the $n points with a warning, even with --quiet"
else
  fail "--project-to-sphere" "$(head -c 300 "$work/stderr")"
fi

if run --help && grep -q 'usage: meshless_subdivide' "$work/stdout"; then
  pass "--help prints the usage and exits 0"
else
  fail "--help" "exit $?"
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
expect_refusal "fewer than m+1 points in R^4" 2 "at least 5" "$work/few4.xyz" "$o" --dimension 4
expect_refusal "NaN" 2 "NaN" "$work/nan.xyz" "$o"
expect_refusal "NaN names the line" 2 "line 5" "$work/nan.xyz" "$o"
expect_refusal "inf" 2 "infinite" "$work/inf.xyz" "$o"
expect_refusal "a truncated binary PLY" 2 "truncated" "$work/truncated.ply" "$o"
expect_refusal "a truncated binary PLY gives the header's count" 2 "announces $n vertices" "$work/truncated.ply" "$o"
expect_refusal "a PLY cut in its header" 2 "end_header" "$work/truncated_header.ply" "$o"
expect_refusal "duplicate points" 2 "--merge-duplicates" "$work/dup.xyz" "$o"
expect_refusal "duplicate points name the indices" 2 "points 9 and $n" "$work/dup.xyz" "$o"
expect_refusal "points off the sphere" 2 "--project-to-sphere" "$work/big.xyz" "$o"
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
expect_refusal "--dimension 2" 2 "--dimension must be 3, 4, 5 or 6" "$work/sphere.xyz" "$o" --dimension 2
expect_refusal "--threads 0" 2 "--threads" "$work/sphere.xyz" "$o" --threads 0
expect_refusal "--weights unknown" 2 "reciprocal" "$work/sphere.xyz" "$o" --weights bad
expect_refusal "--oracle fast-marching (not yet available)" 2 "not available" "$work/sphere.xyz" "$o" --oracle fast-marching
expect_refusal "--oracle extrinsic (not yet available)" 2 "--oracle sphere" "$work/sphere.xyz" "$o" --oracle extrinsic
expect_refusal "a 3D file read in R^4" 2 "line 1" "$work/sphere.xyz" "$o" --dimension 4
expect_refusal "too many iterations for the memory" 2 "fewer iterations" "$work/sphere.xyz" "$o" --iterations 40

# a failure while computing: on the octahedron the refinement neighbourhood of
# an edge is all six points, whose centroid (the origin) has no direction
printf '1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n' > "$work/octahedron.xyz"
expect_refusal "a failure while computing (octahedron)" 3 "subdivision failed" "$work/octahedron.xyz" "$o"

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

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
