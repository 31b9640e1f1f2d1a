#!/usr/bin/python3
"""ABI check of an installed flexvlm SDK: the dynamic symbols each shared
library defines (nm -D --defined-only) must be exactly the functions its
installed headers declare, static inline ones excepted: no internal fv_*
function, no cJSON or idl symbol, nothing declared and missing.

The declarations are read from the preprocessed headers (gcc -E, so macros
and includes are resolved the way a consumer's compiler sees them), not by
the regular expression that writes the version scripts
(sdk/cmake/exports.cmake): two independent readings of the headers.

usage: abi_check.py PREFIX LIBDIR"""
import os
import re
import subprocess
import sys

CLIENT_HEADERS = {"flexvlm_client.h", "flexvlm_monitor.h", "flexvlm_flutter_status.h"}


def declared_functions(prefix, headers):
    """Names of the non-static functions declared at file scope in headers
    (paths under PREFIX/include/flexvlm), their own declarations only."""
    inc = os.path.join(prefix, "include")
    src = "".join('#include <flexvlm/%s>\n' % os.path.basename(h) for h in headers)
    out = subprocess.run(["gcc", "-std=c11", "-E", "-I", inc, "-x", "c", "-"], input=src, text=True,
                         capture_output=True, check=True).stdout
    wanted = {os.path.realpath(h) for h in headers}
    text, keep = [], False
    for line in out.splitlines():
        m = re.match(r'^# \d+ "([^"]+)"', line)
        if m:
            keep = os.path.realpath(m.group(1)) in wanted
            continue
        if keep:
            text.append(line)
    text = "\n".join(text)
    # Top-level statements: brace bodies (structs, enums, inline functions)
    # removed, split at ';' and at a closing brace back at depth 0.
    stmts, cur, depth = [], [], 0
    for ch in text:
        if ch == "{":
            depth += 1
            if depth == 1:
                cur.append("{}")
            continue
        if ch == "}":
            depth -= 1
            if depth == 0 and "".join(cur).lstrip().startswith("static"):
                stmts.append("".join(cur))
                cur = []
            continue
        if depth:
            continue
        if ch == ";":
            stmts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    names = set()
    for s in stmts:
        s = " ".join(s.split())
        if not s or s.startswith("typedef") or s.startswith("static") or s.startswith("extern \"C\""):
            continue
        # The declarator: the first identifier directly followed by '(' with
        # no '(' before it (function pointers "(*f)(" are variables).
        m = re.match(r"^[^()]*?\b([A-Za-z_][A-Za-z0-9_]*)\s*\(", s)
        if m and m.group(1) != "__attribute__":
            names.add(m.group(1))
    return names


def exported(lib):
    out = subprocess.run(["nm", "-D", "--defined-only", lib], text=True, capture_output=True, check=True).stdout
    syms = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 3:
            syms[parts[2].split("@")[0]] = parts[1]
    return syms


def main():
    prefix, libdir = sys.argv[1], sys.argv[2]
    hdir = os.path.join(prefix, "include", "flexvlm")
    headers = sorted(os.path.join(hdir, h) for h in os.listdir(hdir) if h.endswith(".h"))
    groups = {"libflexvlm.so": [h for h in headers if os.path.basename(h) not in CLIENT_HEADERS]}
    client = [h for h in headers if os.path.basename(h) in CLIENT_HEADERS]
    if os.path.exists(os.path.join(libdir, "libflexvlm-client.so")):
        groups["libflexvlm-client.so"] = client
    bad = 0
    for lib, hs in groups.items():
        want = declared_functions(prefix, hs)
        have = exported(os.path.join(libdir, lib))
        not_func = sorted(n for n, t in have.items() if t not in ("T", "W", "i"))
        extra = sorted(set(have) - want)
        missing = sorted(want - set(have))
        print("%s: %d functions declared in %d headers, %d symbols exported" % (lib, len(want), len(hs), len(have)))
        for n in extra:
            print("  EXPORTED, NOT DECLARED: %s (%s)" % (n, have[n]))
        for n in missing:
            print("  DECLARED, NOT EXPORTED: %s" % n)
        for n in not_func:
            print("  NOT A FUNCTION: %s (%s)" % (n, have[n]))
        bad += len(extra) + len(missing) + len(not_func)
        if len(want) < 10:
            print("  too few declarations found: the header reading is broken")
            bad += 1
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
