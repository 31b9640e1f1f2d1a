#!/usr/bin/env bash
# The Fortran example structural client, end to end: the build is installed
# into a temporary prefix, examples/sdk/fortran is built OUT OF TREE against
# that prefix only (its Makefile with pkg-config, and its CMakeLists.txt when
# the install has the flexvlm CMake package, and with flexvlm-fortran's
# package alone), a real flexvlm-server and a
# real flexvlm-monitor are started on this test's own DDS domain (186) and
# service partition, and fv_cantilever couples its own linear cantilever to
# the server until converged. Asserted:
#  - the run converged (fixed-point residual below 1e-10);
#  - the loads the example applied are the server's: beam z force plus the
#    clamp's equals the server's right-wing force_z, and the server's lift is
#    2 (Fz cos a - Fx sin a) of that force, to round-off;
#  - every station's deflection and twist equal the closed forms of a
#    clamped Euler-Bernoulli / Saint-Venant beam under the final nodal
#    loads (superposed point loads and torques), to 1e-10 of the largest
#    value (round-off of the Gaussian elimination times the condition
#    number of the stiffness matrix; measured 1e-12);
#  - the twist is nose up and CL is above the rigid CL (the aerodynamic
#    centre, near the quarter chord, is ahead of the mid-chord elastic axis:
#    wash-in), the tip deflection is positive (upward lift);
#  - the monitor saw every published iteration, its last row (converged)
#    carrying the example's final CL and tip deflection;
#  - the other build of the example gives the same results to every digit;
#  - --help exits 0; bad usage and a missing case file exit 2 naming them.
# Arguments: BUILD_DIR SOURCE_DIR SERVER MONITOR SANITIZE(0|1) FC CMAKE
set -euo pipefail
build=$1 src=$2 server=$3 monitor=$4 sanitize=$5 fc=$6 cmake=$7
py=/usr/bin/python3
: "${CYCLONEDDS_URI:?CYCLONEDDS_URI is not set: refusing to run DDS processes}"
export FLEXVLM_DOMAIN_ID=186
export FLEXVLM_SERVICE=flexvlm.test.fortran.$$
export OPENBLAS_NUM_THREADS=1

work=$(mktemp -d "${TMPDIR:-/tmp}/fv_fortran.XXXXXX")
srv_pid= mon_pid=
cleanup() {
  for p in $mon_pid $srv_pid; do
    kill "$p" 2>/dev/null || true
    wait "$p" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "test_fortran_example: FAIL: $*" >&2; exit 1; }

# ---- Install and build out of tree -------------------------------------
prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
lib=$(find "$prefix" -name libflexvlm-fortran.a | head -n 1)
[ -n "$lib" ] || fail "libflexvlm-fortran.a not installed"
libdir=$(dirname "$lib")
mod=$(find "$prefix" -name flexvlm.mod | head -n 1)
[ -n "$mod" ] || fail "flexvlm.mod not installed"
[ -f "$(dirname "$mod")/flexvlm.f90" ] || fail "flexvlm.f90 not installed beside flexvlm.mod"
echo "installed: $lib, $mod"
client_libdir=$libdir
if [ ! -e "$libdir/libflexvlm-client.so" ]; then
  # Not (yet) installed by this tree's install rules: the build's own.
  client_libdir=$build/sdk
  echo "note: the install has no libflexvlm-client.so; linking the build's ($client_libdir)"
fi

fflags="-O2 -g -Werror"
run_env=()
if [ "$sanitize" = 1 ]; then
  # The installed libraries are ASan/UBSan-built: so is the example, which
  # makes libasan the program's first library (no LD_PRELOAD needed) and
  # checks the example's own memory use too.
  fflags="$fflags -fsanitize=address,undefined -fno-omit-frame-pointer"
fi

export PKG_CONFIG_PATH=$libdir/pkgconfig
pkg-config --exists flexvlm-fortran || fail "pkg-config does not find flexvlm-fortran in $PKG_CONFIG_PATH"
echo "pkg-config flexvlm-fortran: $(pkg-config --cflags --libs flexvlm-fortran)"
mkdir "$work/make"
make -C "$work/make" -f "$src/examples/sdk/fortran/Makefile" PREFIX="$prefix" LIBDIR="$libdir" \
  CLIENT_LIBDIR="$client_libdir" FC="$fc" FFLAGS="$fflags" > "$work/make.log" 2>&1 \
  || { cat "$work/make.log"; fail "the example's Makefile build"; }
exe=$work/make/fv_cantilever
[ -x "$exe" ] || fail "no fv_cantilever from the Makefile"
if readelf -d "$exe" | grep -q "$build"; then
  [ "$client_libdir" = "$build/sdk" ] || fail "the example refers to the build tree: $(readelf -d "$exe" | grep "$build")"
fi

if find "$prefix" -name 'flexvlm-config.cmake' -o -name 'flexvlmConfig.cmake' | grep -q .; then
  "$cmake" -S "$src/examples/sdk/fortran" -B "$work/cmake" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_Fortran_COMPILER="$fc" -DCMAKE_Fortran_FLAGS="$fflags" -DCMAKE_BUILD_TYPE=None > "$work/cmake.log" 2>&1 \
    && "$cmake" --build "$work/cmake" >> "$work/cmake.log" 2>&1 \
    || { cat "$work/cmake.log"; fail "the example's CMake build against the install"; }
  [ -x "$work/cmake/fv_cantilever" ] || fail "no fv_cantilever from the CMake build"
  exe_make=$work/make/fv_cantilever
  exe=$work/cmake/fv_cantilever
  echo "built with CMake (find_package(flexvlm), find_package(flexvlm-fortran)) and with the Makefile; running the CMake one"
else
  echo "note: the install has no flexvlm CMake package: built with the Makefile only"
fi
# flexvlm-fortran's own fallback, without the flexvlm package: the client
# libraries found beside it.
mkdir "$work/cmake_alone"
cat > "$work/cmake_alone/CMakeLists.txt" <<CMEOF
cmake_minimum_required(VERSION 3.20)
project(alone LANGUAGES Fortran)
find_package(flexvlm-fortran CONFIG REQUIRED)
if(TARGET flexvlm::client)
  message(FATAL_ERROR "flexvlm::client defined although the flexvlm package is disabled")
endif()
add_executable(fv_cantilever "$src/examples/sdk/fortran/cantilever.f90")
target_link_libraries(fv_cantilever PRIVATE flexvlm::fortran)
CMEOF
"$cmake" -S "$work/cmake_alone" -B "$work/cmake_alone/b" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_DISABLE_FIND_PACKAGE_flexvlm=TRUE \
  -DCMAKE_Fortran_COMPILER="$fc" -DCMAKE_Fortran_FLAGS="$fflags" > "$work/cmake_alone.log" 2>&1 \
  && "$cmake" --build "$work/cmake_alone/b" >> "$work/cmake_alone.log" 2>&1 \
  || { cat "$work/cmake_alone.log"; fail "find_package(flexvlm-fortran) without the flexvlm package"; }
"$work/cmake_alone/b/fv_cantilever" --help > /dev/null || fail "the flexvlm-fortran-only build does not run"
echo "ok   find_package(flexvlm-fortran) alone (the flexvlm package disabled) builds and runs the example"

# ---- Bad usage is refused before any DDS --------------------------------
"$exe" --help > "$work/help.txt" || fail "--help exited $?"
grep -q "^usage: fv_cantilever CASE.json" "$work/help.txt" || fail "--help: no usage line"
set +e
"$exe" --EI -3 x.json > /dev/null 2> "$work/usage.err"; rc=$?
set -e
[ $rc -eq 2 ] || fail "--EI -3: exit $rc, expected 2"
grep -q -- "--EI" "$work/usage.err" || fail "--EI -3: the message does not name --EI: $(cat "$work/usage.err")"
set +e
"$exe" "$work/none.json" > /dev/null 2> "$work/usage.err"; rc=$?
set -e
[ $rc -eq 2 ] || fail "missing case file: exit $rc, expected 2"
grep -q "none.json' does not exist" "$work/usage.err" || fail "missing case file: $(cat "$work/usage.err")"

# ---- Server, monitor, example --------------------------------------------
"$server" --log-level warn --workers 1 > "$work/server.log" 2>&1 &
srv_pid=$!
"$monitor" --runs 1 --duration 120 --quiet --csv "$work/monitor.csv" > "$work/monitor.log" 2>&1 &
mon_pid=$!
case_json=$src/examples/ae249_4x10.json
set +e
"$exe" "$case_json" --EI 1.0 --GJ 1.0 --omega 0.8 --tol 1e-10 --name fortran-test --out "$work/result.txt" \
  > "$work/stdout.txt" 2> "$work/stderr.txt"
rc=$?
set -e
cat "$work/stderr.txt"
[ $rc -eq 0 ] || { cat "$work/server.log"; fail "fv_cantilever exited $rc"; }
cmp -s "$work/stdout.txt" "$work/result.txt" || fail "--out differs from standard output"
set +e
wait "$mon_pid"; mrc=$?
set -e
mon_pid=
[ $mrc -eq 0 ] || { cat "$work/monitor.log"; fail "flexvlm-monitor exited $mrc (did not see the run converge?)"; }

# The other build (Makefile) of the same source against the same server:
# the same run, bit for bit (every printed digit).
if [ -n "${exe_make:-}" ]; then
  "$exe_make" "$case_json" --EI 1.0 --GJ 1.0 --omega 0.8 --tol 1e-10 --name fortran-test-make \
    --out "$work/result_make.txt" > /dev/null 2>&1 || fail "the Makefile build's run failed"
  cmp -s "$work/result.txt" "$work/result_make.txt" \
    || { diff "$work/result.txt" "$work/result_make.txt" >&2; fail "the Makefile and CMake builds' runs differ"; }
  echo "ok   the Makefile build's run = the CMake build's, every digit"
fi

"$py" - "$work/result.txt" "$work/monitor.csv" <<'PYEOF'
import csv, math, sys
kv, st = {}, []
for line in open(sys.argv[1]):
    w = line.split()
    if not w:
        continue
    if w[0] == 'station':
        st.append([float(v) for v in w[1:]])
    else:
        kv[w[0]] = w[1]
num = lambda k: float(kv[k])
bad = []
def check(ok, what):
    print(('ok   ' if ok else 'FAIL ') + what)
    if not ok:
        bad.append(what)

check(kv['converged'] == '1' and num('residual') < 1e-10, 'converged: %s iterations, residual %.3e' % (kv['iterations'], num('residual')))
fz, fx = num('force_z'), num('force_x')
app = num('applied_Fz') + num('clamp_Fz')
check(abs(app - fz) <= 1e-13 * abs(fz), 'beam + clamp z force %.17g = server force_z %.17g (rel %.1e)' % (app, fz, abs(app - fz) / abs(fz)))
s_st = sum(r[1] for r in st)
check(abs(s_st - num('applied_Fz')) <= 1e-14 * abs(fz), 'station loads sum to applied_Fz')
a = math.radians(num('alpha_deg'))
lift2 = 2 * (fz * math.cos(a) - fx * math.sin(a))
check(abs(lift2 - num('lift')) <= 1e-12 * abs(num('lift')), 'lift %.17g = 2 (Fz cos a - Fx sin a) %.17g (rel %.1e)' % (num('lift'), lift2, abs(lift2 - num('lift')) / num('lift')))

# Closed forms: clamped at s = 0, point load P, moment M, torque T at s = a.
EI, GJ = num('EI'), num('GJ')
def w_at(x):
    w = 0.0
    for a_, P, M, T, *_ in st:
        if x <= a_:
            w += P * x * x * (3 * a_ - x) / (6 * EI) + M * x * x / (2 * EI)
        else:
            w += P * a_ * a_ * (3 * x - a_) / (6 * EI) + M * a_ * (2 * x - a_) / (2 * EI)
    return w
def th_at(x):
    return sum(T * min(x, a_) for a_, P, M, T, *_ in st) / GJ
wt = max(abs(r[4]) for r in st)
tt = max(abs(r[6]) for r in st)
ew = max(abs(r[4] - w_at(r[0])) for r in st)
et = max(abs(r[6] - th_at(r[0])) for r in st)
check(ew <= 1e-10 * wt, 'deflection of %d stations = closed form, max |diff| %.2e m of tip %.6e m' % (len(st), ew, num('tip_w')))
check(et <= 1e-10 * tt, 'twist of %d stations = closed form, max |diff| %.2e rad of tip %.6e rad' % (len(st), et, num('tip_theta')))
check(abs(num('tip_w') - st[-1][4]) == 0 and abs(num('tip_theta') - st[-1][6]) == 0, 'tip values are the last station')
check(num('tip_w') > 0 and num('tip_theta') > 0, 'tip up (%.4e m) and nose up (%.4e rad)' % (num('tip_w'), num('tip_theta')))
check(num('CL') > num('CL_rigid'), 'wash-in: CL %.9f above rigid %.9f' % (num('CL'), num('CL_rigid')))

rows = list(csv.DictReader(open(sys.argv[2])))
rows = [r for r in rows if r['client'] == 'fortran-test']
n_it = int(kv['iterations'])
check(len(rows) == n_it + 1, 'monitor: %d rows for iterations 0..%d' % (len(rows), n_it))
if rows:
    last = rows[-1]
    check(last['converged'] == '1' and int(last['iteration']) == n_it and last['case'] == kv['case'],
          'monitor: last row converged, iteration %s, case %s' % (last['iteration'], last['case']))
    check(abs(float(last['CL']) - num('CL')) <= 1e-11 * num('CL') and
          abs(float(last['tip_deflection']) - num('tip_w')) <= 1e-8 * num('tip_w'),
          'monitor: final CL %s, tip %s as the example' % (last['CL'], last['tip_deflection']))
    check(float(rows[0]['CL']) == float('%.12g' % num('CL_rigid')), 'monitor: iteration 0 is the rigid CL')
sys.exit(1 if bad else 0)
PYEOF
echo "test_fortran_example: passed"
