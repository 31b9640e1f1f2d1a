#!/usr/bin/env bash
# The installable SDK, end to end, against a temporary prefix:
#  1. cmake --install of this build into the prefix; the files and SONAMEs
#  2. every installed header compiles alone as C11 and as C++ with only
#     -I PREFIX/include; a C++ program links both libraries (extern "C")
#  3. ABI: each .so exports exactly the functions of its installed headers
#     (abi_check.py); the version macros, fv_version() and the protocol
#  4. examples/sdk/c, copied out of the source tree, built with CMake
#     (find_package) and with its Makefile (pkg-config)
#  5. the installed flexvlm-server and the example's linear beam coupled to
#     convergence: force conservation of the transfer to round-off, and the
#     CL against the built-in beam (installed `flexvlm coupled`) on the same
#     wing and stiffness
# Environment (ctest): FLEXVLM_BINARY_DIR, FLEXVLM_SOURCE_DIR,
# FLEXVLM_SANITIZE (ON: the example is built with the sanitizers too, since
# the installed libraries need their runtime first), FLEXVLM_DOMAIN_ID.
set -euo pipefail

bin=${FLEXVLM_BINARY_DIR:?FLEXVLM_BINARY_DIR: the build folder to install}
src=${FLEXVLM_SOURCE_DIR:?FLEXVLM_SOURCE_DIR: the source tree}
here=$(cd "$(dirname "$0")" && pwd)
py=/usr/bin/python3
tmp=$(mktemp -d /tmp/flexvlm_sdk.XXXXXX)
server_pid=
cleanup() {
    if [ -n "$server_pid" ]; then
        kill -TERM "$server_pid" 2>/dev/null || true
        wait "$server_pid" 2>/dev/null || true
    fi
    rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "== $*"; }

P=$tmp/prefix
step "1. install into $P"
cmake --install "$bin" --prefix "$P" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
libdir=$(dirname "$(find "$P" -name libflexvlm.so.0 | head -1)")
[ -d "$libdir" ] || fail "libflexvlm.so.0 not installed"
echo "libdir $libdir"
for f in "$libdir"/libflexvlm.so "$libdir"/libflexvlm-client.so \
         "$P"/include/flexvlm/flexvlm.h "$P"/include/flexvlm/version.h "$P"/include/flexvlm/flexvlm_client.h \
         "$P"/include/flexvlm/flexvlm_monitor.h "$P"/include/flexvlm/flexvlm_flutter_status.h \
         "$libdir"/pkgconfig/flexvlm.pc "$libdir"/pkgconfig/flexvlm-client.pc \
         "$libdir"/cmake/flexvlm/flexvlmConfig.cmake "$libdir"/cmake/flexvlm/flexvlmConfigVersion.cmake \
         "$P"/bin/flexvlm "$P"/bin/flexvlm-server "$P"/bin/flexvlm-beam "$P"/bin/flexvlm-ccx "$P"/bin/flexvlm-monitor \
         "$P"/share/flexvlm/dds/loopback.xml "$P"/share/flexvlm/systemd/flexvlm-server.service \
         "$P"/share/doc/flexvlm/INSTALL.md "$P"/share/flexvlm/examples/sdk/c/linear_beam_client.c; do
    [ -e "$f" ] || fail "not installed: ${f#$P/}"
done
# Every header of the source tree's public sets is installed.
for h in "$src"/src/include/flexvlm/*.h "$src"/clients/common/flexvlm_client.h \
         "$src"/clients/common/flexvlm_monitor.h "$src"/clients/common/flexvlm_flutter_status.h \
         $(ls "$src"/clients/run/flexvlm_*.h 2>/dev/null); do
    cmp -s "$h" "$P/include/flexvlm/$(basename "$h")" || fail "header not installed as is: $(basename "$h")"
done
version=$(sed -n 's/^project(flexvlm VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
major=${version%%.*}
for l in flexvlm flexvlm-client; do
    so=$(readelf -d "$libdir/lib$l.so" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
    [ "$so" = "lib$l.so.$major" ] || fail "lib$l.so: SONAME '$so', expected lib$l.so.$major"
    [ "$(readlink "$libdir/lib$l.so.$major")" = "lib$l.so.$version" ] || fail "lib$l.so.$major -> lib$l.so.$version expected"
done
grep -q "ExecStart=$P/bin/flexvlm-server" "$P/share/flexvlm/systemd/flexvlm-server.service" \
    || fail "systemd unit does not name the installed server"
grep -q "^prefix=$P\$" "$libdir/pkgconfig/flexvlm.pc" || fail "flexvlm.pc: prefix is not $P"
[ "$("$P/bin/flexvlm" --version)" = "flexvlm $version" ] || fail "installed flexvlm --version is not $version"
echo "installed $(find "$P" -type f | wc -l) files, $(du -sk "$P" | cut -f1) kB; version $version, SONAME major $major"

step "2. headers alone: C11 and C++, only -I $P/include"
nh=0
for h in "$P"/include/flexvlm/*.h; do
    b=$(basename "$h")
    printf '#include <flexvlm/%s>\n#include <flexvlm/%s>\nint flexvlm_header_check;\n' "$b" "$b" > "$tmp/h.c"
    gcc -std=c11 -Wall -Wextra -Werror -pedantic -I "$P/include" -c "$tmp/h.c" -o "$tmp/h.o" \
        || fail "$b does not compile alone as C11"
    cp "$tmp/h.c" "$tmp/h.cpp"
    g++ -std=c++11 -Wall -Wextra -Werror -pedantic -I "$P/include" -c "$tmp/h.cpp" -o "$tmp/h.o" \
        || fail "$b does not compile alone as C++"
    nh=$((nh + 1))
done
echo "$nh headers compile alone (twice included) as C11 and C++11"
san=()
if [ "${FLEXVLM_SANITIZE:-OFF}" = "ON" ]; then
    # The installed libraries are instrumented: their runtime must come first.
    san=(-fsanitize=address,undefined -fno-omit-frame-pointer)
fi
# C++: the extern "C" guards give the libraries' C names, and the versions
# agree between headers and loaded libraries.
cat > "$tmp/v.cpp" <<'EOF'
#include <flexvlm/flexvlm.h>
#include <flexvlm/flexvlm_client.h>
#include <cstdio>
#include <cstring>
int main()
{
    std::printf("fv_version %s FLEXVLM_VERSION_STRING %s %d.%d.%d protocol %u/%u\n", fv_version(),
                FLEXVLM_VERSION_STRING, FLEXVLM_VERSION_MAJOR, FLEXVLM_VERSION_MINOR, FLEXVLM_VERSION_PATCH,
                fvc_protocol_version(), FLEXVLM_PROTOCOL_VERSION);
    char v[64];
    std::snprintf(v, sizeof v, "%d.%d.%d", FLEXVLM_VERSION_MAJOR, FLEXVLM_VERSION_MINOR, FLEXVLM_VERSION_PATCH);
    return std::strcmp(fv_version(), FLEXVLM_VERSION_STRING) || std::strcmp(v, FLEXVLM_VERSION_STRING) ||
           fvc_protocol_version() != FLEXVLM_PROTOCOL_VERSION;
}
EOF
g++ "${san[@]}" -Wall -Wextra -Werror -I "$P/include" "$tmp/v.cpp" -o "$tmp/v" -L "$libdir" -lflexvlm-client -lflexvlm \
    || fail "C++ program does not link against the libraries"
out=$(LD_LIBRARY_PATH=$libdir "$tmp/v") || fail "versions disagree: $out"
echo "$out"
echo "$out" | grep -q "fv_version $version FLEXVLM_VERSION_STRING $version " || fail "version is not project(VERSION) $version"
# The protocol: the header's macro is the idl constant (the server checks it at hello).
idl=$(sed -n 's/.*const unsigned long PROTOCOL_VERSION = \([0-9]*\);.*/\1/p' "$src/idl/flexvlm_types.idl")
echo "$out" | grep -q "protocol $idl/$idl\$" || fail "protocol version is not idl/flexvlm_types.idl's $idl"

step "3. ABI: exported symbols = declared functions"
"$py" "$here/abi_check.py" "$P" "$libdir" || fail "ABI differs from the installed headers"
for l in flexvlm flexvlm-client; do
    syms=$(nm -D --defined-only "$libdir/lib$l.so")
    if grep -qi 'cjson\|dds_\|flexvlm_[A-Z]' <<< "$syms"; then
        fail "lib$l.so exports cJSON, DDS or idl symbols"
    fi
done
# The private dependencies appear in no installed header.
if grep -l 'cjson\|cJSON\|dds/\|lapacke\|flexvlm_types.h\|cholmod' "$P"/include/flexvlm/*.h; then
    fail "an installed header includes a private dependency"
fi

step "4. examples/sdk/c out of the tree, CMake and pkg-config"
cp -r "$src/examples/sdk/c" "$tmp/ex_cmake"
cp -r "$src/examples/sdk/c" "$tmp/ex_make"
cflags=""
[ ${#san[@]} -gt 0 ] && cflags="${san[*]}"
cmake -S "$tmp/ex_cmake" -B "$tmp/ex_cmake/build" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_FLAGS="-Werror $cflags" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > "$tmp/ex_cmake.log" \
    || { cat "$tmp/ex_cmake.log"; fail "example: cmake configure"; }
cmake --build "$tmp/ex_cmake/build" > "$tmp/ex_build.log" 2>&1 || { cat "$tmp/ex_build.log"; fail "example: cmake build"; }
if grep -q -- "$src" "$tmp/ex_cmake/build/compile_commands.json"; then
    fail "the example's CMake build reaches into the source tree"
fi
make -C "$tmp/ex_make" PKG_CONFIG_PATH="$libdir/pkgconfig" CFLAGS="-O2 -Werror $cflags" LDFLAGS="$cflags" \
    > "$tmp/ex_make.log" 2>&1 || { cat "$tmp/ex_make.log"; fail "example: make"; }
if grep -q -- "$src" "$tmp/ex_make.log"; then
    fail "the example's make build reaches into the source tree"
fi
grep -E "^(cc|gcc)" "$tmp/ex_make.log" || true
# The package version file: same major version only (the SONAME policy).
mkdir -p "$tmp/vercheck"
cat > "$tmp/vercheck/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.16)
project(vercheck NONE)
find_package(flexvlm $((major + 1)) CONFIG QUIET)
if(flexvlm_FOUND)
  message(FATAL_ERROR "flexvlm $version accepted for a request of major version $((major + 1))")
endif()
find_package(flexvlm $version CONFIG REQUIRED)
if(NOT TARGET flexvlm::flexvlm OR NOT TARGET flexvlm::client OR NOT flexvlm_VERSION STREQUAL "$version")
  message(FATAL_ERROR "flexvlm package: targets or version missing")
endif()
EOF
cmake -S "$tmp/vercheck" -B "$tmp/vercheck/build" -DCMAKE_PREFIX_PATH="$P" > "$tmp/vercheck.log" 2>&1 \
    || { cat "$tmp/vercheck.log"; fail "CMake package version check"; }
echo "CMake package: $version found, major $((major + 1)) refused"

step "5. installed server + the example's linear beam"
export FLEXVLM_DOMAIN_ID=${FLEXVLM_DOMAIN_ID:-197}
export CYCLONEDDS_URI=file://$P/share/flexvlm/dds/loopback.xml
export OPENBLAS_NUM_THREADS=1
case=$here/ae249_linear.json
"$P/bin/flexvlm-server" --id sdk-test --workers 1 --log-level warn > "$tmp/server.log" 2>&1 &
server_pid=$!
run_example() {   # $1: executable, $2: output file
    if ! "$1" "$case" 0.123321154 0.1831364 10 > "$2" 2> "$2.err"; then
        cat "$2" "$2.err" "$tmp/server.log"
        fail "example $1 failed"
    fi
}
run_example "$tmp/ex_cmake/build/linear_beam_client" "$tmp/run_cmake.txt"
LD_LIBRARY_PATH=$libdir run_example "$tmp/ex_make/linear_beam_client" "$tmp/run_make.txt"
grep -E "^(flexvlm|connected|case|iteration +(1|2|3) |result)" "$tmp/run_cmake.txt"
kill -TERM "$server_pid"
rc=0
wait "$server_pid" || rc=$?
server_pid=
[ "$rc" = 0 ] || { cat "$tmp/server.log"; fail "server exit status $rc after SIGTERM"; }

# The built-in (nonlinear) beam on the same wing, stiffness and flow.
"$P/bin/flexvlm" coupled "$case" --json "$tmp/coupled.json" > "$tmp/coupled.log" 2>&1 \
    || { cat "$tmp/coupled.log"; fail "flexvlm coupled"; }
"$py" - "$tmp/run_cmake.txt" "$tmp/run_make.txt" "$tmp/coupled.json" <<'EOF'
import json, math, sys
def result(path):
    line = [l for l in open(path) if l.startswith("result ")][-1]
    return {k: float(v) for k, v in (kv.split("=") for kv in line.split()[1:])}
a, b = result(sys.argv[1]), result(sys.argv[2])
doc = json.load(open(sys.argv[3]))
CL_beam = doc.get("CL")
ok = True
def check(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
check(a["converged"] == 1 and b["converged"] == 1, "both example builds converged (%d iterations)" % a["iterations"])
check(a == b, "CMake and pkg-config builds give the same result, bit for bit")
# Conservation of the transfer: the beam's loads plus the root's (into the
# support) are the server's node forces, whose sum is its semi-wing force.
rel = lambda x, y: abs(x - y) / max(abs(y), 1e-300)
check(rel(a["beam_Fz"] + a["root_Fz"], a["sum_Fz"]) < 1e-12,
      "beam Fz %.15g + root Fz %.15g = node forces %.15g" % (a["beam_Fz"], a["root_Fz"], a["sum_Fz"]))
check(rel(a["sum_Fz"], a["server_Fz"]) < 1e-12 and abs(a["sum_Fx"] - a["server_Fx"]) < 1e-12 * abs(a["server_Fz"]),
      "node forces sum to the server's semi-wing force (Fz %.15g vs %.15g)" % (a["sum_Fz"], a["server_Fz"]))
al = math.radians(a["alpha_deg"])
lift = 2 * (a["sum_Fz"] * math.cos(al) - a["sum_Fx"] * math.sin(al))
check(rel(lift, a["lift"]) < 1e-12, "2 (Fz cos a - Fx sin a) = %.15g = server lift %.15g" % (lift, a["lift"]))
# Two structural models of one wing: the example's linear Euler-Bernoulli
# beam (lumped loads) and the built-in geometrically nonlinear beam.
check(CL_beam is not None and doc.get("converged") in (1, True), "flexvlm coupled converged and reports the flexible CL")
check(rel(a["CL_rigid"], doc.get("CL_rigid", float("nan"))) < 1e-12,
      "rigid CL through the server %.15g = in process %.15g" % (a["CL_rigid"], doc.get("CL_rigid", float("nan"))))
if CL_beam is not None:
    d = abs(a["CL"] - CL_beam) / abs(CL_beam - a["CL_rigid"])
    print("CL rigid %.6f, example (linear beam) %.6f, built-in beam %.6f: difference %.2f %% of the flexible change"
          % (a["CL_rigid"], a["CL"], CL_beam, 100 * d))
    check(d < 0.05, "example CL within 5 % of the built-in beam's flexible change")
tip = doc.get("tip_displacement")
check(isinstance(tip, list) and len(tip) == 3, "flexvlm coupled reports the tip displacement")
if isinstance(tip, list) and len(tip) == 3:
    d = abs(a["tip_w"] - tip[2]) / abs(tip[2])
    print("tip deflection: example %.6e m, built-in beam %.6e m: %.3f %% apart" % (a["tip_w"], tip[2], 100 * d))
    check(d < 0.01, "example tip deflection within 1 % of the built-in beam's")
sys.exit(0 if ok else 1)
EOF
echo "test_sdk: all checks passed"
