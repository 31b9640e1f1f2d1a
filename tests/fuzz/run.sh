#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (ASan + UBSan + fuzzer) into
# their own build folder and runs each for a bounded time on a copy of the
# seed corpus. A crash leaves its input in $out/crashes/<harness>/ and fails
# this script; copy it into tests/fuzz/regressions/<harness>/ (replayed by
# ctest in the normal build) once the bug is fixed.
#   tests/fuzz/run.sh [SECONDS_PER_HARNESS (default 20)] [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
secs=${1:-20}
dir=${2:-$root/build-fuzz}
out=$dir/fuzz-out
command -v clang >/dev/null || { echo "run.sh: clang is needed (apt-get install clang)"; exit 1; }
# The library is instrumented for coverage too. Only the three harnesses are
# built (no DDS code is compiled), but the tree is configured with DDS on:
# some test folders do not configure with FLEXVLM_WITH_DDS=OFF.
CC=clang cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLEXVLM_FUZZ=ON \
  -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" >/dev/null
cmake --build "$dir" -j2 --target fuzz_case_json fuzz_nodes fuzz_loads >/dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for h in case_json nodes loads; do
  work=$out/corpus/$h
  mkdir -p "$work" "$out/crashes/$h"
  cp -n "$root/tests/fuzz/corpus/$h/"* "$work/" 2>/dev/null || true
  dict=()
  [ -f "$root/tests/fuzz/$h.dict" ] && dict=(-dict="$root/tests/fuzz/$h.dict")
  echo "== fuzz_$h for ${secs} s"
  if ! (cd "$out/crashes/$h" && "$dir/tests/fuzz/fuzz_$h" "${dict[@]}" -max_total_time="$secs" -timeout=10 \
        -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 "$work" 2>&1 | tail -n 12); then
    status=1
  fi
  if ls "$out/crashes/$h"/crash-* "$out/crashes/$h"/leak-* "$out/crashes/$h"/timeout-* >/dev/null 2>&1; then
    echo "fuzz_$h: inputs that failed are in $out/crashes/$h"
    status=1
  fi
done
exit $status
