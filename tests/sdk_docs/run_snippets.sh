#!/usr/bin/env bash
# test_sdk_docs: every C snippet of docs/SDK.md compiles, and its complete
# programs run against a real flexvlm-server.
#
# usage: run_snippets.sh DOC BUILD_DIR PROBE_SOURCE SERVER_EXE
#
# Convention in the document. Every ```c block is preceded (blank lines
# allowed) by an HTML comment that says what it is; a ```c block without
# one fails the test, so no snippet goes untested:
#   <!-- sdk-snippet: prelude -->   the declarations the fragments assume
#                                   (includes, the user's own functions);
#                                   one per document, compiled on its own too
#   <!-- sdk-snippet: fragment -->  statements: compiled inside the body of
#                                   a function whose parameters are the
#                                   variables the guide's fragments share:
#                                     fvc_client *c, fvc_case_info ci,
#                                     const char *case_json, fv_error err,
#                                     fv_results res, fvc_loads_info info,
#                                     fvc_call call, double *x,
#                                     int increment, int iteration
#                                   (after the prelude; unused-variable
#                                   warnings are off for fragments only)
#   <!-- sdk-snippet: file -->      a translation unit of its own (helper
#                                   functions): compiled, not linked
#   <!-- sdk-snippet: program -->   a whole program: compiled, linked, and
#                                   run with the test's server up; it must
#                                   exit 0 (its own checks decide)
#   <!-- sdk-snippet: failover -->  a whole program run beside a pool of two
#                                   servers: when it prints the line
#                                   "kill server ID" the test SIGKILLs that
#                                   server; it must exit 0
# Snippets are written to BUILD_DIR/snippets/ with #line directives, so a
# compiler error names the line of docs/SDK.md.
#
# Compiling: the build records the compile and link commands of
# sdk_doc_probe (record_command.sh); each snippet is compiled and linked by
# the same commands with the probe's source, object and executable swapped
# for the snippet's. So snippets see this build's flags (-Werror, the
# sanitizers of the ASan build), its headers and its libraries.
#
# The servers: flexvlm-server from this build, on DDS domain 227 and a
# service partition of this run (FLEXVLM_SERVICE), so nothing else on the
# machine can see them or be seen; CYCLONEDDS_URI comes from ctest (the
# loopback configuration). One serves the programs and is then stopped;
# each failover program gets a fresh pool of two. Every server not killed
# must stop cleanly (exit 0; in the ASan build that includes no leaks).
set -u
doc=${1:?usage: run_snippets.sh DOC BUILD_DIR PROBE_SOURCE SERVER_EXE}
bin=${2:?}
probe_src=${3:?}
server=${4:?}
work=$bin/snippets
fail=0

say() { printf '%s\n' "$*"; }
bad() { say "FAIL: $*"; fail=1; }

for f in "$bin/compile.cmd" "$bin/link.cmd"; do
    [ -s "$f" ] || { say "FAIL: $f missing: build the target sdk_doc_probe first"; exit 1; }
done
[ -r "$doc" ] || { say "FAIL: cannot read $doc"; exit 1; }
rm -rf "$work"
mkdir -p "$work" || exit 1

# ---- Extraction: one file per snippet, a list "kind file line" ----------
awk -v work="$work" -v docname="docs/SDK.md" '
    function flush_marker() { pending = "" }
    /^<!-- sdk-snippet: [a-z]+ -->[ \t]*$/ {
        k = $0; sub(/^<!-- sdk-snippet: /, "", k); sub(/ -->.*$/, "", k)
        if (k != "prelude" && k != "fragment" && k != "file" && k != "program" && k != "failover") {
            printf "BAD %d unknown snippet kind \"%s\"\n", NR, k; next
        }
        if (pending != "") printf "BAD %d marker without a ```c block after it\n", marker_line
        pending = k; marker_line = NR; next
    }
    in_block && /^```[ \t]*$/ {
        in_block = 0; close(file); next
    }
    in_block { print > file; next }
    /^```c[ \t]*$/ {
        n++
        if (pending == "") { printf "BAD %d ```c block without an sdk-snippet marker before it\n", NR; pending = "none" }
        file = sprintf("%s/raw_%02d.c", work, n)
        printf "#line %d \"%s\"\n", NR + 1, docname > file
        printf "%s %s %d\n", pending, file, NR + 1
        in_block = 1; pending = ""; next
    }
    /^```/ { if (pending != "") { printf "BAD %d marker before a block that is not ```c\n", marker_line; pending = "" } ; next }
    /^[ \t]*$/ { next }
    { if (pending != "") { printf "BAD %d marker not followed by a ```c block\n", marker_line; pending = "" } }
    END { if (in_block) printf "BAD %d unterminated ```c block\n", NR }
' "$doc" > "$work/list" || { say "FAIL: extraction"; exit 1; }

if grep '^BAD' "$work/list"; then
    sed -n 's/^BAD \([0-9]*\) \(.*\)/FAIL: docs\/SDK.md:\1: \2/p' "$work/list"
    exit 1
fi
n_prelude=$(grep -c '^prelude ' "$work/list")
[ "$n_prelude" -eq 1 ] || { say "FAIL: docs/SDK.md has $n_prelude prelude snippets (want 1)"; exit 1; }
prelude=$(awk '$1 == "prelude" { print $2 }' "$work/list")

# ---- Replaying the probe's commands ----------------------------------
# read_cmd FILE: the folder into $cmd_dir, the arguments into cmd[].
read_cmd() {
    cmd=()
    local first=1 line
    while IFS= read -r line; do
        if [ $first = 1 ]; then cmd_dir=$line; first=0; else cmd+=("$line"); fi
    done < "$1"
}

# compile SRC OBJ [extra flags...]
compile() {
    local src=$1 obj=$2
    shift 2
    read_cmd "$bin/compile.cmd"
    local out=() skip=0 a
    for a in "${cmd[@]}"; do
        if [ $skip = 1 ]; then skip=0; continue; fi
        case $a in
            -MD) continue ;;
            -MT|-MF) skip=1; continue ;;
            -o) out+=(-o "$obj"); skip=1; continue ;;
        esac
        if [ "$a" = "$probe_src" ]; then out+=("$src"); else out+=("$a"); fi
    done
    # The extra flags after the build's own, so that they win.
    (cd "$cmd_dir" && "${out[@]}" "$@")
}

# link OBJ EXE
link() {
    local obj=$1 exe=$2
    read_cmd "$bin/link.cmd"
    local out=() skip=0 a
    for a in "${cmd[@]}"; do
        if [ $skip = 1 ]; then skip=0; continue; fi
        case $a in
            -o) out+=(-o "$exe"); skip=1; continue ;;
            *sdk_doc_probe.dir/probe.c.o) out+=("$obj"); continue ;;
        esac
        out+=("$a")
    done
    (cd "$cmd_dir" && "${out[@]}")
}

# The fragment wrapper's shared variables (see the top of this file).
wrap_fragment() {
    local raw=$1 idx=$2
    cat "$prelude"
    cat <<EOF
int sdk_fragment_$idx(fvc_client *c, fvc_case_info ci, const char *case_json, fv_error err, fv_results res,
                      fvc_loads_info info, fvc_call call, double *x, int increment, int iteration);
int sdk_fragment_$idx(fvc_client *c, fvc_case_info ci, const char *case_json, fv_error err, fv_results res,
                      fvc_loads_info info, fvc_call call, double *x, int increment, int iteration)
{
    (void)c; (void)ci; (void)case_json; (void)err; (void)res; (void)info; (void)call; (void)x;
    (void)increment; (void)iteration;
    {
EOF
    cat "$raw"
    printf '\n#line 1 "sdk_fragment_wrapper"\n    }\n    return 0;\n}\n'
}

programs=()
count=0
while read -r kind raw line; do
    count=$((count + 1))
    idx=$(printf '%02d' "$count")
    src=$work/snippet_$idx.c
    obj=$work/snippet_$idx.o
    case $kind in
        fragment)
            wrap_fragment "$raw" "$idx" > "$src"
            extra=(-Wno-unused-variable -Wno-unused-but-set-variable -Wno-unused-parameter) ;;
        *)
            cp "$raw" "$src"
            extra=() ;;
    esac
    if compile "$src" "$obj" "${extra[@]}" > "$work/snippet_$idx.log" 2>&1; then
        say "ok: $kind snippet at docs/SDK.md:$line compiles"
    else
        cat "$work/snippet_$idx.log"
        bad "$kind snippet at docs/SDK.md:$line does not compile ($src)"
        continue
    fi
    if [ "$kind" = program ] || [ "$kind" = failover ]; then
        if link "$obj" "$work/program_$idx" > "$work/program_$idx.link.log" 2>&1; then
            say "ok: $kind program at docs/SDK.md:$line links"
            programs+=("$kind:$work/program_$idx:$line")
        else
            cat "$work/program_$idx.link.log"
            bad "program at docs/SDK.md:$line does not link"
        fi
    fi
done < "$work/list"
say "$count snippets, ${#programs[@]} programs"
[ "$count" -gt 0 ] || bad "no snippets in $doc"

# ---- Running the programs against real servers -------------------------
# run_program EXE LINE: runs it (at most 90 s), shows its output, judges it.
run_program() {
    local exe=$1 line=$2 rc
    say "--- running the program at docs/SDK.md:$line"
    timeout 90 "$exe" > "$exe.out" 2>&1
    rc=$?
    cat "$exe.out"
    if [ $rc -eq 0 ]; then
        say "ok: program at docs/SDK.md:$line exits 0"
    else
        bad "program at docs/SDK.md:$line exits $rc$([ $rc -eq 124 ] && echo ' (killed after 90 s)')"
        say "--- server logs (last lines)"
        tail -n 20 "$work"/server_*.log
    fi
}

# run_failover EXE LINE: runs it beside two servers, SIGKILLs the one it
# names on its line "kill server ID", and judges its exit status.
run_failover() {
    local exe=$1 line=$2 rc id victim="" i
    say "--- running the failover program at docs/SDK.md:$line (two servers)"
    timeout 120 "$exe" > "$exe.out" 2>&1 &
    local prog=$!
    for i in $(seq 600); do
        id=$(sed -n 's/^kill server \([^ ]*\)$/\1/p' "$exe.out" | head -n 1)
        [ -n "$id" ] && break
        kill -0 "$prog" 2> /dev/null || break
        sleep 0.1
    done
    if [ -n "$id" ]; then
        for k in "${!srv_ids[@]}"; do
            [ "${srv_ids[$k]}" = "$id" ] && victim=$k
        done
    fi
    if [ -n "$victim" ]; then
        kill -KILL "${srv_pids[$victim]}"
        wait "${srv_pids[$victim]}" 2> /dev/null
        say "killed server $id (SIGKILL)"
        srv_pids[$victim]=""
    else
        bad "failover program at docs/SDK.md:$line named no server of ours to kill (\"$id\")"
    fi
    wait "$prog"
    rc=$?
    cat "$exe.out"
    if [ $rc -eq 0 ]; then
        say "ok: failover program at docs/SDK.md:$line exits 0"
    else
        bad "failover program at docs/SDK.md:$line exits $rc"
        tail -n 20 "$work"/server_*.log
    fi
}

# start_server INDEX: flexvlm-server sdkdoc-<pid>-<index> in the background.
start_server() {
    srv_ids[$1]=sdkdoc-$$-$1
    "$server" --id "${srv_ids[$1]}" --workers 2 > "$work/server_$1.log" 2>&1 &
    srv_pids[$1]=$!
}

stop_servers() {
    local k
    for k in "${!srv_pids[@]}"; do
        [ -n "${srv_pids[$k]}" ] && kill -TERM "${srv_pids[$k]}" 2> /dev/null
    done
}

if [ ${#programs[@]} -gt 0 ]; then
    export FLEXVLM_DOMAIN_ID=227
    export FLEXVLM_SERVICE=sdkdoc$$
    export OPENBLAS_NUM_THREADS=1
    unset FLEXVLM_SERVER FLEXVLM_CLIENT_ID
    [ -n "${CYCLONEDDS_URI:-}" ] || bad "CYCLONEDDS_URI is not set (ctest sets the loopback configuration)"
    srv_ids=()
    srv_pids=()
    # A test stopped by ctest's timeout (SIGTERM) or an error must not
    # leave a server running.
    trap 'stop_servers; exit 1' INT TERM
    trap 'stop_servers' EXIT
    # The servers still alive must stop cleanly (exit 0: in the ASan build
    # also leak-free).
    stop_and_check() {
        local k pid src_rc
        for k in "${!srv_pids[@]}"; do
            pid=${srv_pids[$k]}
            [ -n "$pid" ] || continue
            kill -TERM "$pid" 2> /dev/null
            wait "$pid"
            src_rc=$?
            srv_pids[$k]=""
            if [ $src_rc -ne 0 ]; then
                tail -n 40 "$work/server_$k.log"
                bad "flexvlm-server ${srv_ids[$k]} exits $src_rc after the programs (want 0)"
            else
                say "ok: flexvlm-server ${srv_ids[$k]} stops cleanly"
            fi
        done
    }
    # The programs on one server, which then stops; the failover programs
    # on a fresh pool of two, one of which they see killed.
    start_server 1
    for p in "${programs[@]}"; do
        kind=${p%%:*}
        rest=${p#*:}
        exe=${rest%%:*}
        line=${rest##*:}
        [ "$kind" = program ] && run_program "$exe" "$line"
    done
    stop_and_check
    for p in "${programs[@]}"; do
        kind=${p%%:*}
        rest=${p#*:}
        exe=${rest%%:*}
        line=${rest##*:}
        [ "$kind" = failover ] || continue
        start_server 2
        start_server 3
        run_failover "$exe" "$line"
        stop_and_check
    done
    trap - EXIT INT TERM
fi

if [ $fail -ne 0 ]; then
    say "test_sdk_docs: FAILED"
    exit 1
fi
say "test_sdk_docs: every snippet compiles, every program ran and passed"
exit 0
