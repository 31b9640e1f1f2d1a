#!/usr/bin/env bash
# docs/FORTRAN.md compiles and runs: every ```fortran block of the guide
# that is a whole program ("program" on its first line) is compiled with
# the build's Fortran compiler, module and libraries (strict: -std=f2008
# -Werror; sanitizers in the ASan build) and run from the source folder
# against a real flexvlm-server (run_with_server.sh, domain 188).
# Arguments: SOURCE_DIR FC MODDIR LIBFORTRAN CLIENT_LIBDIR SANITIZE SERVER
set -euo pipefail
src=$1 fc=$2 moddir=$3 libf=$4 libdir=$5 sanitize=$6 server=$7
work=$(mktemp -d "${TMPDIR:-/tmp}/fv_fortran_doc.XXXXXX")
trap 'rm -rf "$work"' EXIT
awk -v dir="$work" '
  /^```fortran$/ { inblk = 1; n++; file = sprintf("%s/snippet_%d.f90", dir, n); next }
  /^```$/ && inblk { inblk = 0; close(file); next }
  inblk { print > file }
' "$src/docs/FORTRAN.md"
flags="-std=f2008 -pedantic -Wall -Wextra -Werror -Wimplicit-interface"
[ "$sanitize" = 1 ] && flags="$flags -fsanitize=address,undefined -fno-omit-frame-pointer"
count=0
for f in "$work"/snippet_*.f90; do
  [ -e "$f" ] || continue
  head -n 1 "$f" | grep -q '^program ' || { echo "skip $(basename "$f") (not a whole program)"; continue; }
  exe=${f%.f90}
  # shellcheck disable=SC2086
  "$fc" $flags -I"$moddir" -J"$work" "$f" -o "$exe" "$libf" -L"$libdir" -lflexvlm-client -lflexvlm \
    -Wl,-rpath,"$libdir" || { echo "FAIL: $(basename "$f") does not compile" >&2; exit 1; }
  (cd "$src" && bash "$src/tests/fortran/run_with_server.sh" "$server" 188 "$exe") > "$work/out.txt" 2>&1 \
    || { cat "$work/out.txt" >&2; echo "FAIL: $(basename "$f") failed" >&2; exit 1; }
  cat "$work/out.txt"
  count=$((count + 1))
done
[ $count -ge 1 ] || { echo "FAIL: no whole program in docs/FORTRAN.md" >&2; exit 1; }
echo "doc_snippets: $count program(s) of docs/FORTRAN.md compiled and ran"
