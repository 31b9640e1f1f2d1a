#!/usr/bin/env bash
# Layout check of the Fortran mirrors: runs the C and the Fortran layout
# programs and compares their "name value" lines (sizeof / offsetof of the
# C structs against c_sizeof / c_loc distances of the bind(C) types). Any
# difference -- a size, an offset, a member missing on one side -- fails.
# The comparison is first shown to catch a mismatch: one offset changed on
# purpose must make it fail.
set -euo pipefail
c_prog=$1
f_prog=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$c_prog" > "$work/c.txt"
"$f_prog" > "$work/f.txt"
n=$(wc -l < "$work/c.txt")
echo "layout: $n lines from C, $(wc -l < "$work/f.txt") from Fortran"
if [ "$n" -lt 100 ]; then
  echo "layout: the C program printed only $n lines" >&2
  exit 1
fi
compare() { cmp -s "$1" "$2"; }
# The detector itself: an altered offset must be seen.
awk '$1 == "fv_results.node_force" { $2 = $2 + 8 } { print }' "$work/f.txt" > "$work/f_bad.txt"
if compare "$work/c.txt" "$work/f_bad.txt"; then
  echo "layout: the comparison did not see a changed offset" >&2
  exit 1
fi
if ! compare "$work/c.txt" "$work/f.txt"; then
  echo "layout: the Fortran mirrors differ from the C structs (< C, > Fortran):" >&2
  diff "$work/c.txt" "$work/f.txt" >&2 || true
  exit 1
fi
grep -E '^[a-z_]+ ' "$work/c.txt" | sed 's/^/layout: sizeof /'
echo "layout: every size and offset agrees"
