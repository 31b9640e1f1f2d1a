#!/bin/sh
# The C_COMPILER_LAUNCHER and C_LINKER_LAUNCHER of sdk_doc_probe: writes the
# command the build runs for it to $1 (the folder it runs in, then one
# argument per line) and runs it. test_sdk_docs replays these two commands
# on the snippets of docs/SDK.md, so a snippet is compiled and linked with
# exactly the flags, include folders and libraries of this build (optimised
# or ASan/UBSan) without a second list of them to keep in step.
out=$1
shift
{ pwd && for a in "$@"; do printf '%s\n' "$a"; done; } > "$out.tmp" && mv "$out.tmp" "$out" || exit 1
exec "$@"
