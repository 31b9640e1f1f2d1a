#!/usr/bin/env bash
# The bits of flexvlm's results, for refactoring: runs a fixed set of cases
# through every path a user has (stand-alone solve, coupled, flutter, gust,
# load cases, and the server with the beam and CalculiX clients over DDS) and
# prints one sha256 line per result file. Two builds whose outputs print the
# same lines give the same numbers to the last bit. Only files that carry
# timings or process ids are normalised first (the fields named below).
#   usage: results_fingerprint.sh BUILD_DIR OUT_DIR > fingerprint.txt
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
out=$2
cli=$build/clients/cli/flexvlm
rm -rf "$out"
mkdir -p "$out"
export CYCLONEDDS_URI="file://$root/deploy/dds/loopback.xml"
export FLEXVLM_DOMAIN_ID=${FLEXVLM_DOMAIN_ID:-211}
ex=$root/examples
run() { # NAME CMD...: one run in out/NAME, its exit status recorded
  local name=$1; shift
  mkdir -p "$out/$name"
  local rc=0
  (cd "$out/$name" && "$@" >stdout.txt 2>stderr.txt) || rc=$?
  echo "$rc" >"$out/$name/exit_status"
}
for c in ae249_4x10 ae249_6x20 cranked garner goland saunders_00 saunders_15 saunders_30 saunders_45 \
         ae249_load_cases; do
  run "solve_$c" "$cli" solve "$ex/$c.json" --out . --json solve.json --quiet
done
run solve_nodes "$cli" solve "$ex/ae249_6x20.json" --out . --quiet
for c in ae249_flexible ae249_load_cases goland; do
  run "coupled_$c" "$cli" coupled "$ex/$c.json" --out . --json coupled.json --quiet
done
run coupled_ae249_flexible_ccx "$cli" coupled "$ex/ae249_flexible_ccx.json" --out . --json coupled.json --quiet
for c in goland_flutter_strip goland_flutter_dlm ae249_flutter_beam; do
  run "flutter_$c" "$cli" flutter "$ex/$c.json" --out . --json flutter.json --quiet
done
run gust_goland "$cli" gust "$ex/gust_goland.json" --out . --json gust.json --quiet

# the service: one server, the beam client (static, then flutter and gust
# through GafRequest) and the CalculiX client
srv=$out/server
mkdir -p "$srv"
export FLEXVLM_SERVICE=fingerprint$$
"$build/server/flexvlm-server" --id fp-server --workers 2 >"$srv/server.log" 2>&1 &
spid=$!
trap 'kill -TERM $spid 2>/dev/null || true; wait $spid 2>/dev/null || true' EXIT
sleep 1
run client_beam_flutter "$build/clients/beam/flexvlm-beam" "$ex/ae249_flutter_beam.json" --out . --flutter
run client_beam_gust "$build/clients/beam/flexvlm-beam" "$ex/gust_goland.json" --out . --gust
run client_beam_load_cases "$build/clients/beam/flexvlm-beam" "$ex/ae249_load_cases.json" --out .
run client_ccx "$build/clients/ccx/flexvlm-ccx" "$ex/ae249_flexible_ccx.json" --out . --work-dir .
kill -TERM $spid; wait $spid 2>/dev/null || true
trap - EXIT

# Normalise what legitimately differs between runs: wall and CPU times
# (JSON keys "seconds", t_aero, t_struct and *_s), the run folder's path and
# the service name. JSON is compared as parsed, floats by their exact repr.
cd "$out"
find . -type f \( -name '*.png' -o -name '*.svg' -o -name '*.log' -o -name '*.gp' -o -name '*.sta' \
  -o -name '*.dat' -o -name '*.frd' -o -name '*.cvg' -o -name '*.inp' -o -name '*.12d' -o -name 'spooles.out' \) \
  -delete
find . -type f | LC_ALL=C sort | /usr/bin/python3 -c '
import hashlib, json, re, sys
out = sys.argv[1]
def is_time(k):
    return k in ("seconds", "t_aero", "t_struct") or k.endswith("_s")
def strip(x):
    if isinstance(x, dict):
        return {k: ("T" if is_time(k) else strip(v)) for k, v in x.items()}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
for path in sys.stdin.read().split("\n"):
    if not path:
        continue
    data = open(path, "rb").read()
    try:
        text = data.decode()
    except UnicodeDecodeError:
        text = None
    if text is not None:
        text = text.replace(out, "<OUT>")
        text = re.sub(r"fingerprint[0-9]+", "SERVICE", text)
        if path.endswith(".json"):
            try:
                text = json.dumps(strip(json.loads(text)), sort_keys=True)
            except ValueError:
                pass
        elif path.endswith(("stdout.txt", "stderr.txt")):
            text = re.sub(r"[0-9]+(\.[0-9]+)? ?(ms|s)\b", "T", text)
        data = text.encode()
    print(hashlib.sha256(data).hexdigest()[:16], path)
' "$out"
