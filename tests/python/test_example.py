"""The examples of examples/sdk/python: the Python beam co-simulating with a
real flexvlm-server converges, and its tip deflection agrees with the
built-in beam's linear solution of the same wing under the same
aerodynamic loads within 0.5 % (the built-in beam is geometrically
nonlinear: its linear solution is its response to the loads scaled by 1e-4,
scaled back, where the nonlinear terms are 1e-4 of the linear ones); the
alpha sweep writes its plot."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import flexvlm
from fvpy import CLI, SOURCE, Server, example, run_cli

sys.path.insert(0, os.path.join(SOURCE, "examples", "sdk", "python"))
import beam_cosim  # noqa: E402

DOMAIN = 225
EPS = 1e-4


def builtin_linear_tip(case_path, node_force):
    """Tip displacement of `flexvlm beam` (the built-in beam) in its linear
    range: loads x EPS, result / EPS."""
    with tempfile.TemporaryDirectory() as d:
        loads = os.path.join(d, "loads.json")
        with open(loads, "w") as f:
            json.dump({"node_forces": (EPS * np.asarray(node_force)).tolist(), "gravity_scale": 0.0}, f)
        out = run_cli("beam", case_path, "--loads", loads, "--json", "-", "--quiet")
    return np.asarray(out["tip_displacement"]) / EPS


class BeamExample(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = Server(DOMAIN)

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()

    def test_goland_against_builtin_linear_beam(self):
        path = example("goland.json")
        case = flexvlm.Case.from_file(path)
        with flexvlm.Client(name="py-beam-example", server=self.server.server_id) as c:
            with c.open_case(case) as h:
                out = beam_cosim.cosimulate(case, h, client=c, tol=1e-10, log=lambda *a: None)
        self.assertTrue(out["converged"])
        self.assertLess(out["iterations"], 30)
        tip = np.asarray(out["tip_displacement"])
        ref = builtin_linear_tip(path, out["node_force"])
        rel = abs(tip[2] / ref[2] - 1)
        print("\nGoland, 100 m/s, 2 deg: Python beam tip dz %.9f m, built-in linear %.9f m (%.2e relative); "
              "%d iterations" % (tip[2], ref[2], rel, out["iterations"]))
        self.assertLess(rel, 0.005)
        self.assertGreater(tip[2], 0.02)  # a real deflection (29 mm), not a trivial agreement
        # the built-in coupled run's equilibrium agrees too, within the
        # nonlinear effect (< 0.5 %); the flexible CL is above the rigid one
        # (the elastic axis at 33 % chord lies aft of the load: nose-up twist)
        doc = flexvlm.coupled(case)
        self.assertLess(abs(tip[2] / doc["tip_displacement"][2] - 1), 0.005)
        self.assertLess(abs(out["CL"] / doc["CL"] - 1), 0.005)
        self.assertGreater(out["CL"], out["CL_rigid"])

    def test_script(self):
        with tempfile.TemporaryDirectory() as d:
            js = os.path.join(d, "out.json")
            p = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "sdk", "python", "beam_cosim.py"),
                                example("goland.json"), "--server", self.server.server_id, "--json", js],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("converged in", p.stdout)
            with open(js) as f:
                self.assertTrue(json.load(f)["converged"])
            # a case without a beam is refused by name, exit 2
            p = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "sdk", "python", "beam_cosim.py"),
                                example("cranked.json"), "--server", self.server.server_id],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("structure", p.stderr)


class SweepExample(unittest.TestCase):
    def test_sweep_plot(self):
        with tempfile.TemporaryDirectory() as d:
            png, js = os.path.join(d, "sweep.png"), os.path.join(d, "sweep.json")
            p = subprocess.run([sys.executable, os.path.join(SOURCE, "examples", "sdk", "python", "alpha_sweep.py"),
                                example("goland.json"), "--alpha", "0", "4", "2", "--out", png, "--json", js],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stderr)
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            with open(js) as f:
                rows = json.load(f)
        self.assertEqual([r["alpha_deg"] for r in rows], [0.0, 2.0, 4.0])
        # alpha 2 is the case's own flow: the coupled run of the case file
        doc = flexvlm.coupled(example("goland.json"))
        self.assertEqual(rows[1]["CL"], doc["CL"])
        self.assertEqual(rows[1]["tip_dz"], doc["tip_displacement"][2])
        self.assertEqual(rows[0]["CL_rigid"], 0.0)


if __name__ == "__main__":
    unittest.main()
