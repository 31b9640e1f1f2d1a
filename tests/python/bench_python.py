#!/usr/bin/python3
"""Per-request cost of the Python client against the C client, on one
flexvlm-server in one run (docs/PYTHON.md, "Overhead"). For 100 and 1000
panels and two kinds of request (same nodes: the server reuses its
factors, so the figure is the round trip plus the client's own cost;
changed nodes: the server re-solves), N requests each from bench_client
(C, fvc_request_loads) and from flexvlm.CaseHandle.loads (Python: checks
the node array, calls the same C function, wraps the results), and from the
same Python process as bare ctypes calls of fvc_request_loads on one reused
results struct (the layer's own cost is the difference to CaseHandle.loads),
(N / 4 of the changed kind), a fresh process of each per round, five
rounds alternated so that drift of the machine hits both. Prints the
medians and the ratio; asserts nothing (a benchmark).

    CYCLONEDDS_URI=file://$PWD/deploy/dds/loopback.xml \\
    FLEXVLM_LIBRARY_PATH=build/sdk PYTHONPATH=build/sdk/python/stage:tests/python \\
        /usr/bin/python3 tests/python/bench_python.py [N] [BENCH_CLIENT]
"""

import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import flexvlm
from fvpy import BINARY, Server, example_dict

DOMAIN = 215
WARMUP = 10  # as bench_client.c


def case_of(n_chord, n_span):
    d = example_dict("ae249_flexible.json")
    d["name"] = "bench_%dx%d" % (n_chord, n_span)
    d["wing"]["n_chord"] = n_chord
    d["wing"]["regions"][0]["n_span"] = n_span
    d.setdefault("solver", {})["resolve"] = "refactor"  # changed nodes: one dgetrf each, a fixed cost
    return d


def python_client(path, n, kind):
    """What bench_client does, from Python: the median of n requests through
    CaseHandle.loads, and of n requests as bare ctypes calls of
    fvc_request_loads on one reused results struct, alternated request by
    request so that both see the same server and machine."""
    import ctypes
    from flexvlm import _lib
    case = flexvlm.Case.from_file(path)
    with flexvlm.Client(name="bench-py") as c:
        h = c.open_case(case)
        x0 = h.nodes
        x = x0.copy()
        for k in range(WARMUP):
            h.loads(x, increment=0, iteration=k)
        lib = _lib.client().lib
        r = _lib.fv_results()
        err = _lib.fv_error()
        t, raw = [], []
        for k in range(2 * n):
            if kind == "changed":
                x[:, 2] = x0[:, 2] + 1e-4 * (k + 1) * x0[:, 1]
            t0 = time.perf_counter()
            if k % 2 == 0:
                h.loads(x, increment=1, iteration=k + 1)
                t.append(time.perf_counter() - t0)
            else:
                rc = lib.fvc_request_loads(c._h, h.handle, 1, k + 1, x.ctypes.data_as(ctypes.POINTER(ctypes.c_double)),
                                           x.size, None, ctypes.byref(c.call), ctypes.byref(r), None,
                                           ctypes.byref(err))
                raw.append(time.perf_counter() - t0)
                assert rc == 0, err.msg
        _lib.core().lib.fv_results_free(ctypes.byref(r))
        h.close()
    t.sort()
    raw.sort()
    return {"median_s": t[n // 2], "raw_median_s": raw[n // 2], "n": n, "n_panels": case.n_panels}


def layer_cost(case_dict, n=5000):
    """The package's own work per request without the round trip: the node
    array checked, the reply wrapped in Results (node_force copied out) and
    its struct released, on a real solve's results [s per request]."""
    from flexvlm import _core
    case = flexvlm.Case.from_dict(case_dict)
    ref = flexvlm.solve(case)
    x = case.nodes.copy()
    t0 = time.perf_counter()
    for _ in range(n):
        a = case.check_nodes(x)
        r = _core.Results(case, ref._r, a, lambda p: None)
        r.node_force
        del r
    return (time.perf_counter() - t0) / n


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--client":  # one Python client process
        print(json.dumps(python_client(sys.argv[2], int(sys.argv[3]), sys.argv[4])))
        return 0
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 50
    exe = sys.argv[2] if len(sys.argv) > 2 else os.path.join(BINARY, "tests", "python", "fvpy_bench_client")
    s = Server(DOMAIN)
    os.environ["FLEXVLM_SERVER"] = s.server_id
    time.sleep(0.5)
    try:
        with tempfile.TemporaryDirectory() as d:
            for nc, ns in ((4, 25), (10, 100)):
                case = case_of(nc, ns)
                path = os.path.join(d, case["name"] + ".json")
                with open(path, "w") as f:
                    json.dump(case, f)
                own = layer_cost(case)
                print("%5d panels  the package's own work per request: %.1f us" % (nc * ns, 1e6 * own), flush=True)
                for kind in ("same", "changed"):
                    tc, tp, tr = [], [], []
                    m = n if kind == "same" else max(10, n // 4)
                    for _ in range(5):  # rounds, alternated: a fresh process of each per round
                        p = subprocess.run([exe, path, str(m), kind], capture_output=True, text=True, check=True)
                        tc.append(json.loads(p.stdout)["median_s"])
                        p = subprocess.run([sys.executable, __file__, "--client", path, str(m), kind],
                                           capture_output=True, text=True, check=True)
                        tp.append(json.loads(p.stdout)["median_s"])
                        tr.append(json.loads(p.stdout)["raw_median_s"])
                    c_med, p_med, r_med = float(np.median(tc)), float(np.median(tp)), float(np.median(tr))
                    print("%5d panels  %-7s  C %8.3f ms  Python %8.3f ms (bare ctypes %8.3f ms)  Python/C %.3f  "
                          "own work / C round trip %.1f %%"
                          % (nc * ns, kind, 1e3 * c_med, 1e3 * p_med, 1e3 * r_med, p_med / c_med,
                             100 * own / c_med), flush=True)
    finally:
        s.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
