#!/usr/bin/python3
"""Twist of the wing box along the span under a tip torque: CalculiX on the
box that wingbox_inp.py writes (its default options unless given after
--), Saint-Venant's T y / GJ (what the flexvlm beam does) and Vlasov's
solution with the root's warping held. Needs ccx in PATH and matplotlib
(Debian's /usr/bin/python3).

    /usr/bin/python3 examples/wingbox/plot_twist.py docs/figures/wingbox_twist.png [-- generator options]
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if not argv or argv[0].startswith("-"):
        print(__doc__)
        return 2
    out, gen_opts = argv[0], (argv[argv.index("--") + 1:] if "--" in argv else [])
    here = os.path.dirname(os.path.abspath(__file__))
    T = 1000.0
    with tempfile.TemporaryDirectory() as d:
        subprocess.run(["/usr/bin/python3", os.path.join(here, "wingbox_inp.py"), "-o", os.path.join(d, "box.inp"),
                        "--props", os.path.join(d, "box.json")] + gen_opts, check=True, stdout=subprocess.DEVNULL)
        p = json.load(open(os.path.join(d, "box.json")))
        nodes, lines = {}, open(os.path.join(d, "box.inp")).read().split("\n")
        i = lines.index("*NODE, NSET=NALL") + 1
        while not lines[i].startswith("*"):
            a = lines[i].split(",")
            nodes[int(a[0])] = tuple(float(v) for v in a[1:])
            i += 1
        L, xe, ns = p["span"], p["x_elastic_axis"], p["n_span"]
        tip = [n for n, c in nodes.items() if abs(c[1] - L) < 1e-9 * L]
        sxx = sum((nodes[n][0] - xe) ** 2 for n in tip)
        with open(os.path.join(d, "torque.inp"), "w") as f:
            f.write("*INCLUDE, INPUT=box.inp\n*STEP\n*STATIC\n*CLOAD\n")
            for n in tip:   # vertical forces linear in x: a pure torque T, nose up
                f.write("%d, 3, %.12e\n" % (n, -T * (nodes[n][0] - xe) / sxx))
            f.write("*NODE PRINT, NSET=NALL\nU\n*END STEP\n")
        subprocess.run(["ccx", "-i", "torque"], cwd=d, check=True, stdout=subprocess.DEVNULL)
        w = {}
        for line in open(os.path.join(d, "torque.dat")):
            a = line.split()
            if len(a) == 4 and a[0].isdigit():
                w[int(a[0])] = float(a[3])

    def twist(j):   # minus the least-squares slope of w over x at station j
        y = L * j / ns
        pts = [(nodes[n][0], w[n]) for n in nodes if abs(nodes[n][1] - y) < 1e-9 * L]
        mx = sum(x for x, _ in pts) / len(pts)
        mw = sum(v for _, v in pts) / len(pts)
        return -sum((x - mx) * (v - mw) for x, v in pts) / sum((x - mx) ** 2 for x, _ in pts)

    GJ = p["GJ"]
    mu = 1.0 - GJ / p["G"] / p["polar_Ip"]
    k = math.sqrt(mu * GJ / (p["E"] * p["warping_constant"]))
    ys = [L * j / ns for j in range(ns + 1)]
    box = [1e3 * twist(j) for j in range(ns + 1)]
    yf = [L * i / 400 for i in range(401)]
    sv = [1e3 * T * y / GJ for y in yf]
    # theta = T/GJ (y - (sinh kL - sinh k(L - y)) / (k cosh kL))
    vl = [1e3 * T / GJ * (y - (math.sinh(k * L) - math.sinh(k * (L - y))) / (k * math.cosh(k * L))) for y in yf]

    fig, ax = plt.subplots(figsize=(7.5, 4.6), dpi=130)
    ax.plot(yf, sv, "-", color="tab:blue", lw=2, label="Saint-Venant T y / GJ (the flexvlm beam)")
    ax.plot(yf, vl, "--", color="tab:red", lw=2, label="Vlasov, root warping held (1/k = %.2f m)" % (1 / k))
    ax.plot(ys, box, "o", color="k", ms=5, label="CalculiX wing box (S4 shells)")
    ax.set_xlabel("span station y [m]")
    ax.set_ylabel("twist [mrad]")
    ax.set_title("Goland wing box under a 1 kN m tip torque: tip %.3f mrad (box), %.3f (Vlasov), %.3f (beam)"
                 % (box[-1], vl[-1], sv[-1]), fontsize=9)
    ax.set_xlim(0, 1.02 * L)   # the tip marker whole
    ax.set_ylim(0, None)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out)
    print("wrote %s (tip twist: box %.4f mrad, Vlasov %.4f, Saint-Venant %.4f)" % (out, box[-1], vl[-1], sv[-1]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
