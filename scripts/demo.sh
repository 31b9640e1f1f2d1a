#!/usr/bin/env bash
# The main job: an end-to-end co-simulation of the flexible AE-249/B wing of
# the dissertation (45 m/s, 5 deg, 6 x 20 panels). Builds flexvlm, starts the
# aero server, a live monitor and two structural clients at once (the built-in
# nonlinear beam and CalculiX shells), waits for both to reach aeroelastic
# equilibrium, prints rigid vs flexible CL, tip deflection and iteration
# counts, leaves plots, JSON and VTK series in out/demo/, and stops
# everything. All DDS traffic stays on loopback (deploy/dds/loopback.xml).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FLEXVLM_BUILD_DIR:-$root/build}
out=${FLEXVLM_DEMO_OUT:-$root/out/demo}
export CYCLONEDDS_URI="file://$root/deploy/dds/loopback.xml"
# A domain of our own so a demo never meets another flexvlm run on this host.
export FLEXVLM_DOMAIN_ID=${FLEXVLM_DOMAIN_ID:-42}

echo "== building flexvlm in $build"
bash "$root/scripts/build.sh" "$build" >/dev/null
rm -rf "$out"
mkdir -p "$out/plots" "$out/beam" "$out/ccx"

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
}
trap cleanup EXIT

echo "== starting flexvlm-server (log: $out/server.log)"
"$build/server/flexvlm-server" --id demo-server --workers 2 >"$out/server.log" 2>&1 &
server=$!; pids+=("$server")
echo "== starting flexvlm-monitor (log: $out/monitor.log)"
"$build/clients/monitor/flexvlm-monitor" --runs 2 --duration 600 --plots "$out/plots" --csv "$out/iterations.csv" \
  >"$out/monitor.log" 2>&1 &
monitor=$!; pids+=("$monitor")
sleep 1

echo "== running two structural clients on one server: beam and CalculiX"
"$build/clients/beam/flexvlm-beam" "$root/examples/ae249_flexible.json" --name beam --out "$out/beam" \
  >"$out/beam.log" 2>&1 &
beam=$!
"$build/clients/ccx/flexvlm-ccx" "$root/examples/ae249_flexible_ccx.json" --name calculix --out "$out/ccx" \
  --work-dir "$out/ccx" >"$out/ccx.log" 2>&1 &
ccx=$!
status=0
wait "$beam" || { echo "flexvlm-beam failed (see $out/beam.log)"; status=1; }
wait "$ccx" || { echo "flexvlm-ccx failed (see $out/ccx.log)"; status=1; }
wait "$monitor" || true
pids=("$server")

echo
echo "== monitor (last lines)"
tail -n 4 "$out/monitor.log"
echo
echo "== results"
for who in beam ccx; do
  echo "-- $who"; sed -n '/^case /,$p' "$out/$who.log"
done
echo
echo "files: $out/plots/{convergence,span_load}.{png,svg}, $out/iterations.csv,"
echo "       $out/beam/*.pvd and $out/ccx/*.pvd (ParaView), $out/*/ae249_flexible*_coupled.json"
exit $status
