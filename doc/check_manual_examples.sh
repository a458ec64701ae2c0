#!/usr/bin/env bash
# check_manual_examples.sh SOURCE_DIR FILE.md...
# Every code block of the manual preceded by a marker line
#     <!-- example: examples/NAME.cpp -->
# (the fence may follow after blank lines) must be the file SOURCE_DIR/NAME,
# verbatim.  Fails when a marked block differs from its file, when the file
# is missing, or when a marker has no code block after it.
set -uo pipefail
src="$1"
shift
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
checked=0
for md in "$@"; do
  [ -f "$md" ] || continue
  # split the marked blocks into work/N.block, their paths in work/N.path
  awk -v dir="$work" -v md="$md" '
    function finish_marker() { if (want) { printf "%s:%d: marker without a code block\n", md, mline > "/dev/stderr"; bad = 1 } }
    /^<!-- example: [^ ]+ -->[ \t]*$/ {
      finish_marker()
      path = $0; sub(/^<!-- example: /, "", path); sub(/ -->[ \t]*$/, "", path)
      want = 1; mline = NR; next }
    want && /^[ \t]*$/ { next }
    want && /^```/ { n++; printf "%s", path > (dir "/" n ".path"); close(dir "/" n ".path")
                     printf "%d", mline > (dir "/" n ".line"); close(dir "/" n ".line")
                     printf "" > (dir "/" n ".block"); inside = 1; want = 0; next }
    want { finish_marker(); want = 0 }
    inside && /^```[ \t]*$/ { inside = 0; close(dir "/" n ".block"); next }
    inside { print > (dir "/" n ".block"); next }
    END { finish_marker(); if (inside) { printf "%s: unterminated code block\n", md > "/dev/stderr"; bad = 1 }
          exit bad }
  ' "$md" || status=1
  for p in "$work"/*.path; do
    [ -e "$p" ] || continue
    n="${p%.path}"
    path="$(cat "$p")"
    line="$(cat "$n.line")"
    checked=$((checked + 1))
    if [ ! -f "$src/$path" ]; then
      echo "$md:$line: the example $path does not exist" >&2
      status=1
    elif ! diff -u "$src/$path" "$n.block" >"$work/diff"; then
      echo "$md:$line: the block differs from $path (- the file, + the manual):" >&2
      cat "$work/diff" >&2
      status=1
    else
      echo "$md:$line: $path quoted verbatim"
    fi
    rm -f "$p" "$n.line" "$n.block"
  done
done
echo "$checked marked blocks checked"
exit $status
