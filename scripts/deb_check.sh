#!/usr/bin/env bash
# Builds the Debian package (cpack -G DEB) of a build folder, installs it
# with apt-get (root; meant for a throwaway CI machine), checks what it
# installed from a folder outside the source tree, prints the .deb size,
# installed size and install time, and removes it again.
#   bash scripts/deb_check.sh [BUILD_DIR]     (default: build/, configured
#                                              and built first if missing)
# Exit status 0 when every check passed, 1 otherwise (the package is
# removed either way).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$(cd "${1:-$root/build}" 2>/dev/null && pwd || echo "${1:-$root/build}")
[ "$(id -u)" = 0 ] || { echo "deb_check.sh: must run as root (apt-get install)" >&2; exit 1; }
if [ ! -f "$dir/CMakeCache.txt" ]; then
    bash "$root/scripts/build.sh" "$dir"
fi
grep -q '^FLEXVLM_SANITIZE:BOOL=ON' "$dir/CMakeCache.txt" \
    && { echo "deb_check.sh: $dir is a sanitizer build; package an optimised one" >&2; exit 1; }

tmp=$(mktemp -d /tmp/flexvlm_deb.XXXXXX)
server_pid=
installed=0
cleanup() {
    if [ -n "$server_pid" ]; then
        kill -TERM "$server_pid" 2>/dev/null || true
        wait "$server_pid" 2>/dev/null || true
    fi
    if [ "$installed" = 1 ]; then
        apt-get remove -y flexvlm > "$tmp/remove.log" 2>&1 || { cat "$tmp/remove.log"; echo "FAIL: apt-get remove" >&2; }
    fi
    rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { print b - a }'; }   # seconds from $1 to $2
t0=$(date +%s.%N)

echo "== package ($dir)"
cmake --build "$dir" -j"$(nproc)" > "$tmp/build.log" 2>&1 || { tail -50 "$tmp/build.log"; fail "build"; }
tp0=$(date +%s.%N)
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$dir/CMakeCache.txt")
rm -f "$dir"/flexvlm_*.deb
(cd "$dir" && cpack -G DEB) > "$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
tp1=$(date +%s.%N)
deb=$dir/flexvlm_${version}_amd64.deb
[ -f "$deb" ] || { cat "$tmp/cpack.log"; fail "no $deb"; }
dpkg-deb -f "$deb" Package Version Architecture Depends Recommends Suggests Installed-Size
grep -q libddsc <<< "$(dpkg-deb -f "$deb" Depends)" || fail "Depends lacks the DDS library (shlibdeps)"
grep -q calculix-ccx <<< "$(dpkg-deb -f "$deb" Recommends)" || fail "Recommends lacks calculix-ccx"

echo "== install"
if dpkg -s flexvlm > /dev/null 2>&1; then
    apt-get remove -y flexvlm > /dev/null 2>&1 || fail "a flexvlm package is installed and cannot be removed"
fi
cp "$deb" "$tmp/"
cd "$tmp"    # outside the source tree from here on
ti0=$(date +%s.%N)
apt-get install -y ./"$(basename "$deb")" > "$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "apt-get install"; }
ti1=$(date +%s.%N)
installed=1
grep -q '^Status: install ok installed' <<< "$(dpkg -s flexvlm)" || fail "dpkg does not list flexvlm as installed"

echo "== programs"
for p in flexvlm flexvlm-server flexvlm-beam flexvlm-ccx flexvlm-monitor; do
    [ "$(command -v $p)" = "/usr/bin/$p" ] || fail "$p is not /usr/bin/$p"
    $p --help > "$tmp/help.txt" 2>&1 || fail "$p --help"
done
[ "$(flexvlm --version)" = "flexvlm $version" ] || fail "flexvlm --version is not $version"
cp /usr/share/flexvlm/examples/ae249_4x10.json "$tmp/case.json"
flexvlm solve case.json --out out > solve.log 2>&1 || { cat solve.log; fail "flexvlm solve"; }
grep -m1 "CL" solve.log || true
[ -n "$(ls -A out 2>/dev/null)" ] || fail "flexvlm solve wrote nothing in out/"

echo "== libraries (pkg-config)"
cat > lib.c <<'EOF'
#include <stdio.h>
#include <string.h>
#include <flexvlm/flexvlm.h>
#include <flexvlm/flexvlm_client.h>
int main(void)
{
    fv_error err;
    fv_error_clear(&err);
    printf("fv_version %s (header %s), protocol %u (header %u), %s\n", fv_version(), FLEXVLM_VERSION_STRING,
           fvc_protocol_version(), FLEXVLM_PROTOCOL_VERSION, fv_code_name(FV_ERR_INVALID));
    return strcmp(fv_version(), FLEXVLM_VERSION_STRING) != 0 || fvc_protocol_version() != FLEXVLM_PROTOCOL_VERSION;
}
EOF
gcc -std=c11 -Wall -Wextra -Werror lib.c -o lib $(pkg-config --cflags --libs flexvlm) -lflexvlm-client \
    || fail "compile against pkg-config flexvlm"
gcc -std=c11 -Wall -Wextra -Werror lib.c -o lib2 $(pkg-config --cflags --libs flexvlm-client) \
    || fail "compile against pkg-config flexvlm-client"
./lib || fail "versions of headers and libraries differ"
[ "$(pkg-config --modversion flexvlm)" = "$version" ] || fail "pkg-config --modversion flexvlm != $version"

echo "== SDK example against the installed server"
cp -r /usr/share/flexvlm/examples/sdk/c example
make -C example > make.log 2>&1 || { cat make.log; fail "examples/sdk/c: make"; }
# find_package(flexvlm) from /usr with no hint.
cmake -S example -B example/build > cmake.log 2>&1 && cmake --build example/build >> cmake.log 2>&1 \
    || { cat cmake.log; fail "examples/sdk/c: cmake"; }
grep "flexvlm .* from" cmake.log || true
export CYCLONEDDS_URI=file:///usr/share/flexvlm/dds/loopback.xml FLEXVLM_DOMAIN_ID=${FLEXVLM_DOMAIN_ID:-198}
export OPENBLAS_NUM_THREADS=1
flexvlm-server --id deb-check --workers 1 --log-level warn > server.log 2>&1 &
server_pid=$!
example/linear_beam_client case.json > example.log 2>&1 || { cat example.log server.log; fail "example client"; }
grep -q "^result converged=1 " example.log || fail "example client did not converge"
grep "^result" example.log | cut -c1-120
kill -TERM "$server_pid"
rc=0
wait "$server_pid" || rc=$?
server_pid=
[ "$rc" = 0 ] || { cat server.log; fail "flexvlm-server exit status $rc after SIGTERM"; }

dpkg -L flexvlm > files.txt   # (not piped into grep -q: pipefail would see dpkg's SIGPIPE)
if grep -q '/dist-packages/flexvlm/__init__.py$' files.txt; then
    echo "== Python package"
    /usr/bin/python3 -c "import flexvlm; print(flexvlm.__version__)" > py.txt 2>&1 || { cat py.txt; fail "import flexvlm"; }
    cat py.txt
    [ "$(cat py.txt)" = "$version" ] || fail "flexvlm.__version__ is not $version"
fi

echo "== figures"
deb_kb=$(( $(stat -c %s "$deb") / 1024 ))
inst_kb=$(dpkg-query -W -f='${Installed-Size}' flexvlm)
files_kb=$(while read -r f; do if [ -f "$f" ] && [ ! -L "$f" ]; then echo "$f"; fi; done < files.txt \
           | xargs du -ck | tail -1 | cut -f1)
printf 'deb %s: %d kB; Installed-Size %s kB (files on disk %s kB); cpack %.1f s; apt-get install %.2f s; whole check %.1f s\n' \
    "$(basename "$deb")" "$deb_kb" "$inst_kb" "$files_kb" "$(elapsed "$tp0" "$tp1")" "$(elapsed "$ti0" "$ti1")" \
    "$(elapsed "$t0" "$(date +%s.%N)")"
cd /
apt-get remove -y flexvlm > "$tmp/remove.log" 2>&1 || { cat "$tmp/remove.log"; fail "apt-get remove"; }
installed=0
[ ! -e /usr/bin/flexvlm-server ] || fail "apt-get remove left /usr/bin/flexvlm-server"
echo "deb_check: all checks passed"
