#!/usr/bin/env bash
# check_doxygen.sh DOXYGEN DOXYFILE OUTPUT_DIR SOURCE_DIR
# Runs Doxygen on DOXYFILE (its output and warning log in OUTPUT_DIR) and
# fails if a warning names a file under SOURCE_DIR.  Prints every warning.
set -uo pipefail
doxygen="$1" doxyfile="$2" out="$3" src="$4"
log="$out/doxygen_warnings.log"
rm -f "$log"
cd "$out" || exit 2
if ! "$doxygen" "$doxyfile" >"$out/doxygen_stdout.log" 2>"$out/doxygen_stderr.log"; then
  echo "doxygen failed:" >&2
  cat "$out/doxygen_stderr.log" >&2
  exit 1
fi
[ -f "$log" ] || { echo "no warning log $log" >&2; exit 1; }
total=$(grep -c 'warning:' "$log" || true)
ours=$(grep -E "^$src/[^:]+:[0-9]+: warning:" "$log" || true)
count=$(printf '%s' "$ours" | grep -c 'warning:' || true)
if [ "$total" -gt 0 ]; then
  echo "Doxygen warnings ($total; $count name a file of the package):"
  sed "s|$src/||g" "$log"
fi
if [ "$count" -gt 0 ]; then
  echo "FAILED: $count Doxygen warnings name a file of the package (above, paths relative to $src)" >&2
  exit 1
fi
echo "Doxygen: no warning names a file of the package; the reference is in $out/html"
