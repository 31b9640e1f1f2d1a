#!/usr/bin/env bash
# Runs a command against a real flexvlm-server started here on the given DDS
# domain and an own service partition (loopback config from CYCLONEDDS_URI),
# then stops the server (also when the command fails) and reports the
# command's status; a server that did not exit cleanly fails the test too.
# Arguments: SERVER DOMAIN COMMAND...
set -uo pipefail
server=$1 domain=$2
shift 2
: "${CYCLONEDDS_URI:?CYCLONEDDS_URI is not set: refusing to run DDS processes}"
export FLEXVLM_DOMAIN_ID=$domain
export FLEXVLM_SERVICE=flexvlm.test.fortran.$$
export OPENBLAS_NUM_THREADS=1
log=$(mktemp "${TMPDIR:-/tmp}/fv_fortran_server.XXXXXX")
"$server" --log-level warn --workers 1 > "$log" 2>&1 &
srv=$!
trap 'kill $srv 2>/dev/null; wait $srv 2>/dev/null; rm -f "$log"' EXIT
"$@"
rc=$?
kill -TERM $srv
wait $srv
src=$?
trap 'rm -f "$log"' EXIT
if [ $src -ne 0 ]; then
  echo "run_with_server: flexvlm-server exited $src" >&2
  cat "$log" >&2
  [ $rc -ne 0 ] || rc=1
fi
exit $rc
