"""Layout check of the Fortran mirrors: the Fortran program's "name value"
lines (c_sizeof of each bind(C) type, "T.member offset" from c_loc
distances) against the C table that tests/common/abi_layout.c prints as JSON
(sizeof, offsetof). Every size and offset must agree, and every member of a
struct the Fortran side mirrors must be there, in the C order. The check is
first shown to catch a mismatch: one offset changed on purpose must fail.
Usage: compare_layout.py C_LAYOUT_PROGRAM FORTRAN_LAYOUT_PROGRAM"""

import json
import subprocess
import sys


def problems(c, lines):
    """What is wrong with the Fortran lines against the C table (empty: none)."""
    out, seen = [], {}
    for name, value in lines:
        struct, _, member = name.partition(".")
        if struct not in c:
            out.append("%s: no such C struct in the table" % struct)
            continue
        seen.setdefault(struct, [])
        if not member:
            if value != c[struct]["size"]:
                out.append("sizeof %s: C %d, Fortran %d" % (struct, c[struct]["size"], value))
            continue
        seen[struct].append(member)
        f = c[struct]["fields"].get(member)
        if f is None:
            out.append("%s: not a member of the C struct" % name)
        elif f[0] != value:
            out.append("offset %s: C %d, Fortran %d" % (name, f[0], value))
    for struct, members in seen.items():
        if members != list(c[struct]["fields"]):
            out.append("%s: Fortran mirrors %s, C has %s" % (struct, members, list(c[struct]["fields"])))
    return out


def main(c_prog, f_prog):
    c = json.loads(subprocess.run([c_prog], check=True, capture_output=True, text=True).stdout)
    lines = []
    for text in subprocess.run([f_prog], check=True, capture_output=True, text=True).stdout.splitlines():
        name, value = text.split()
        lines.append((name, int(value)))
    print("layout: %d lines from Fortran, %d structs mirrored" % (len(lines), sum(1 for n, _ in lines if "." not in n)))
    if len(lines) < 100:
        print("layout: the Fortran program printed only %d lines" % len(lines), file=sys.stderr)
        return 1
    bad = [(n, v + 8 if n == "fv_results.node_force" else v) for n, v in lines]
    if not problems(c, bad):
        print("layout: the comparison did not see a changed offset", file=sys.stderr)
        return 1
    p = problems(c, lines)
    if p:
        print("layout: the Fortran mirrors differ from the C structs:\n  " + "\n  ".join(p), file=sys.stderr)
        return 1
    for n, v in lines:
        if "." not in n:
            print("layout: sizeof %s %d" % (n, v))
    print("layout: every size and offset agrees")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
