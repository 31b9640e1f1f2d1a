#!/usr/bin/python3
"""Angle-of-attack sweep in process: rigid and flexible CL and the tip
deflection of the flexible wing against alpha, plotted to a PNG.

    PYTHONPATH=build/sdk/python/stage FLEXVLM_LIBRARY_PATH=build/sdk \\
        /usr/bin/python3 examples/sdk/python/alpha_sweep.py examples/goland.json --out sweep.png

Every point is one flexvlm.solve (rigid) and one flexvlm.coupled (the case's
structure, the built-in beam) of the case with its flow.alpha_deg replaced.
The "# %%" lines split it into cells for editors that run scripts as
notebooks (VS Code, Spyder, Jupytext); run as a whole it is a command.
"""

# %% the sweep

import argparse
import copy
import json
import sys

import numpy as np

import flexvlm


def sweep(case_dict, alphas):
    """Rigid CL, flexible CL and tip deflection [m] at each alpha [deg]."""
    rows = []
    for a in alphas:
        d = copy.deepcopy(case_dict)
        d["flow"]["alpha_deg"] = float(a)
        rigid = flexvlm.solve(d)
        flex = flexvlm.coupled(d)
        rows.append({"alpha_deg": float(a), "CL_rigid": rigid.CL, "CL": flex["CL"],
                     "tip_dz": flex["tip_displacement"][2], "iterations": flex["iterations"],
                     "converged": flex["converged"]})
    return rows


# %% the plot: CL against alpha (rigid and flexible), tip deflection against alpha
def plot(rows, title, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    a = np.array([r["alpha_deg"] for r in rows])
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    ax1.plot(a, [r["CL_rigid"] for r in rows], "o--", color="tab:gray", label="rigid wing")
    ax1.plot(a, [r["CL"] for r in rows], "o-", color="tab:blue", label="flexible wing (static equilibrium)")
    ax1.set_xlabel("angle of attack alpha [deg]")
    ax1.set_ylabel("lift coefficient CL [-]")
    ax1.set_title("Lift")
    ax1.grid(True, alpha=0.4)
    ax1.legend(loc="upper left")
    ax2.plot(a, [1e3 * r["tip_dz"] for r in rows], "s-", color="tab:red", label="tip deflection (elastic axis)")
    ax2.set_xlabel("angle of attack alpha [deg]")
    ax2.set_ylabel("tip deflection dz [mm]")
    ax2.set_title("Tip deflection of the flexible wing")
    ax2.grid(True, alpha=0.4)
    ax2.legend(loc="upper left")
    fig.suptitle(title)
    fig.savefig(path, dpi=110)
    plt.close(fig)


# %% as a command
def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="case JSON with a structure (e.g. examples/goland.json)")
    p.add_argument("--alpha", type=float, nargs=3, default=[-2.0, 6.0, 1.0], metavar=("MIN", "MAX", "STEP"),
                   help="alpha range [deg] (default -2 6 1)")
    p.add_argument("--out", default="alpha_sweep.png", help="PNG file (default alpha_sweep.png)")
    p.add_argument("--json", help="also the table as JSON")
    a = p.parse_args(argv)
    lo, hi, step = a.alpha
    if not step > 0 or hi < lo:
        print("alpha_sweep: --alpha: MIN <= MAX and STEP > 0 expected", file=sys.stderr)
        return 2
    alphas = np.arange(lo, hi + 0.5 * step, step)
    try:
        with open(a.case) as f:
            d = json.load(f)
        rows = sweep(d, alphas)
    except (OSError, ValueError) as e:
        print("alpha_sweep: %s: %s" % (a.case, e), file=sys.stderr)
        return 2
    except flexvlm.Error as e:
        print("alpha_sweep: %s" % e, file=sys.stderr)
        return 2 if isinstance(e, flexvlm.BadInput) else 1
    for r in rows:
        print("alpha %+6.2f deg  CL rigid %.5f  flexible %.5f  tip dz %+.5f m  (%d iterations)"
              % (r["alpha_deg"], r["CL_rigid"], r["CL"], r["tip_dz"], r["iterations"]))
    s = d["flow"]
    plot(rows, "%s: V = %g m/s, $\\rho$ = %.4g kg/m$^3$, in process (flexvlm.solve / flexvlm.coupled)"
         % (d.get("name", a.case), s["speed"], s["density"]), a.out)
    print("wrote %s" % a.out)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
