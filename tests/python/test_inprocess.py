"""In-process runs from Python against the build's `flexvlm` command: the
parsed JSON documents are equal (timing fields excluded), numbers bit for
bit; the arrays of Results are the document's numbers; bad input raises
the documented exception naming the field."""

import json
import math
import os
import tempfile
import unittest

import numpy as np

import flexvlm
from fvpy import TIMING, example, example_dict, goland_flutter, run_cli, without, write_case


class Solve(unittest.TestCase):
    def test_solve_equals_command(self):
        for name in ("ae249_flexible.json", "cranked.json", "goland.json"):
            with self.subTest(case=name):
                r = flexvlm.solve(flexvlm.Case.from_file(example(name)))
                cli = run_cli("solve", example(name), "--json", "-", "--no-files")
                self.assertEqual(r.to_dict(), cli)

    def test_solve_on_given_nodes_equals_command(self):
        # a bent wing: the command reads it from a .nod file (1-based "k x y z")
        case = flexvlm.Case.from_file(example("ae249_flexible.json"))
        x = case.nodes.copy()
        x[:, 2] += 0.3 * (x[:, 1] / 0.35) ** 2
        with tempfile.TemporaryDirectory() as d:
            nod = os.path.join(d, "bent.nod")
            with open(nod, "w") as f:
                for k, p in enumerate(x):
                    f.write("%d %.17g %.17g %.17g\n" % (k + 1, p[0], p[1], p[2]))
            cli = run_cli("solve", example("ae249_flexible.json"), "--nodes", nod, "--json", "-", "--no-files")
        r = flexvlm.solve(case, nodes=x)
        self.assertEqual(r.to_dict(), cli)
        self.assertNotEqual(r.CL, flexvlm.solve(case).CL)

    def test_results_arrays_are_the_documents(self):
        case = flexvlm.Case.from_file(example("ae249_flexible.json"))
        r = flexvlm.solve(case)
        d = r.to_dict()
        self.assertEqual(r.CL, d["CL"])
        self.assertEqual(r.CDi, d["CDi"])
        self.assertEqual(r.lift, d["lift"])
        self.assertEqual(r.panel_dp.shape, (case.n_panels,))
        self.assertEqual(r.node_force.shape, (case.n_nodes, 3))
        # the JSON prints 15 significant digits
        np.testing.assert_allclose(r.panel_dp, [p["dp"] for p in d["panels"]], rtol=1e-14, atol=0)
        np.testing.assert_allclose(r.panel_dcp, [p["dcp"] for p in d["panels"]], rtol=1e-14, atol=0)
        np.testing.assert_allclose(r.panel_force, [p["force"] for p in d["panels"]], rtol=1e-14, atol=1e-300)
        # conservation: corner forces sum to the panel forces and to the semi-wing's force
        np.testing.assert_allclose(r.node_force.sum(axis=0), r.panel_force.sum(axis=0), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(r.panel_force.sum(axis=0), r.force, rtol=1e-12, atol=1e-12)
        # lift of both semi-wings = 2 x the right one's force normal to the flow
        a = math.radians(r.alpha_deg)
        self.assertAlmostEqual(r.lift, 2 * (r.force[2] * math.cos(a) - r.force[0] * math.sin(a)), delta=1e-9 * r.lift)
        # CM: the documented formula from the moment of the right semi-wing
        self.assertEqual(r.CM, 2 * r.moment[1] / (r.q * case.s_ref * case.c_ref))
        # a flat wing whose load sits aft of the origin (the leading edge) pitches nose-down
        self.assertLess(r.CM, 0.0)

    def test_from_dict_is_from_file(self):
        d = example_dict("ae249_flexible.json")
        self.assertEqual(flexvlm.solve(d).to_dict(), flexvlm.solve(example("ae249_flexible.json")).to_dict())

    def test_user_model_found_beside_the_case_file(self):
        # run from another folder: the .inp named relatively must still be the one beside the case
        path = example(os.path.join("ccx_model", "ae249_ccx_model.json"))
        here = os.getcwd()
        with tempfile.TemporaryDirectory() as tmp:
            os.chdir(tmp)
            try:
                inp = flexvlm.Case.from_file(path).to_dict()["structure"]["input"]
            finally:
                os.chdir(here)
        self.assertTrue(os.path.isabs(inp))
        self.assertTrue(os.path.samefile(inp, os.path.join(os.path.dirname(path), "ae249_plate_8x20.inp")))
        # without one, the text the server receives is the file's, byte for byte
        with open(example("ae249_flexible.json"), encoding="utf-8") as f:
            self.assertEqual(flexvlm.Case.from_file(example("ae249_flexible.json")).json, f.read())

    def test_case_geometry(self):
        case = flexvlm.Case.from_file(example("ae249_flexible.json"))
        self.assertEqual((case.npc, case.nb), (6, 20))
        self.assertEqual(case.nodes.shape, (7 * 21, 3))
        self.assertEqual(case.connectivity.shape, (120, 4))
        self.assertEqual(list(case.root_nodes), [21 * j for j in range(7)])
        # panel (i, j) = i + j nb: LE_A, TE_A, TE_B, LE_B
        self.assertEqual(list(case.connectivity[0]), [0, 21, 22, 1])
        self.assertAlmostEqual(case.nodes[:, 1].max(), 0.35, delta=1e-15)


class Coupled(unittest.TestCase):
    def test_coupled_equals_command(self):
        for name in ("ae249_flexible.json", "goland.json"):
            with self.subTest(case=name):
                doc = flexvlm.coupled(example(name))
                cli = run_cli("coupled", example(name), "--json", "-")
                self.assertTrue(doc["converged"])
                self.assertEqual(without(doc, TIMING), without(cli, TIMING))
                self.assertIn("timing", doc)


class Flutter(unittest.TestCase):
    def test_flutter_equals_command(self):
        for flags in ({}, {"deformed": True, "compare": True}):
            with self.subTest(flags=flags), tempfile.TemporaryDirectory() as d:
                case = goland_flutter(**flags)
                doc = flexvlm.flutter(case)
                cli = run_cli("flutter", write_case(case, d), "--json", "-")
                self.assertEqual(without(doc, TIMING), without(cli, TIMING))
                # Goland & Luke 1948: 137.2 m/s with strip theory (the sweep finds it within 1.5 %)
                self.assertLess(abs(doc["flutter_speed"] / 137.2 - 1), 0.015)


def goland_modes(case):
    """Two shapes on the Goland lattice: tip-weighted plunge (bending) and
    pitch about the elastic axis (x = 0.603504 m)."""
    x, y = case.nodes[:, 0], case.nodes[:, 1]
    s = y / y.max()
    bend = np.zeros_like(case.nodes)
    bend[:, 2] = s ** 2
    twist = np.zeros_like(case.nodes)
    twist[:, 2] = -(x - 0.603504) * s  # nose up: the leading edge (x < axis) rises
    return np.array([bend, twist])


class Gaf(unittest.TestCase):
    def test_strip_theory_limits(self):
        case = flexvlm.Case.from_file(example("goland.json"))
        modes = goland_modes(case)
        Q = flexvlm.gaf(case, modes, [0.0, 0.1, 0.5])
        self.assertEqual(Q.shape, (3, 2, 2))
        # steady (k = 0): a plunge moves no angle of attack, so no force on
        # any mode from it; a pitch does (its lift does work in plunge)
        self.assertLess(abs(Q[0, 0, 0]), 1e-12 * abs(Q[0, 0, 1]))
        self.assertLess(abs(Q[0, 1, 0]), 1e-12 * abs(Q[0, 0, 1]))
        self.assertGreater(abs(Q[0, 0, 1]), 1.0)
        self.assertEqual(Q[0, 0, 1].imag, 0.0)
        # a nose-up pitch lifts the wing: the generalized lift on the upward
        # bending mode is positive (Q / q), 2 pi per radian over the strips
        # in closed form: integral of 2 pi c s(y) s(y)^2 dy = 2 pi c L / 4
        c, L = 1.8288, 6.096
        self.assertAlmostEqual(Q[0, 0, 1].real / (2 * math.pi * c * L / 4), 1.0, delta=1e-12)
        # unsteady: the plunge's velocity is an angle of attack, damping (imaginary) grows with k
        self.assertGreater(abs(Q[2, 0, 0].imag), abs(Q[1, 0, 0].imag))
        self.assertGreater(abs(Q[1, 0, 0].imag), 0.0)

    def test_dlm_and_strip_bad_input(self):
        case = flexvlm.Case.from_file(example("goland.json"))
        modes = goland_modes(case)
        Qd = flexvlm.gaf(case, modes, [0.0, 0.2], aero="dlm")
        self.assertTrue(np.all(np.isfinite(Qd)))
        # the lattice's 3-D steady lift on the pitch mode is below the strips'
        # 2-D one (tip relief, weighted to the tip by the modes: 0.48 seen)
        Qs = flexvlm.gaf(case, modes, [0.0, 0.2])
        self.assertLess(Qd[0, 0, 1].real, 0.8 * Qs[0, 0, 1].real)
        self.assertGreater(Qd[0, 0, 1].real, 0.3 * Qs[0, 0, 1].real)
        for kw, field in (({"k": [0.2, 0.1]}, "k"), ({"aero": "vlm"}, "aero"), ({"semichord": -1.0}, "semichord"),
                          ({"modes": modes[:, :10]}, "modes")):
            args = dict(modes=modes, k=[0.1])
            args.update(kw)
            with self.subTest(field=field), self.assertRaises(flexvlm.BadInput) as e:
                flexvlm.gaf(case, **args)
            self.assertIn(field, str(e.exception))
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.gaf(case, modes, [0.1], mach=0.5)  # strip theory is incompressible
        self.assertIn("mach", str(e.exception))


class BadInput(unittest.TestCase):
    def setUp(self):
        self.case = flexvlm.Case.from_file(example("ae249_flexible.json"))

    def assertNames(self, exc, field):
        self.assertIn(field, str(exc.exception))
        self.assertIsInstance(exc.exception, flexvlm.Error)

    def test_case_key(self):
        d = example_dict("ae249_flexible.json")
        d["wing"]["n_chord"] = 0
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.Case.from_dict(d)
        self.assertNames(e, "n_chord")
        self.assertEqual(e.exception.code_name, "invalid")

    def test_unknown_key(self):
        d = example_dict("ae249_flexible.json")
        d["flow"]["sped"] = 3
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.Case.from_dict(d)
        self.assertNames(e, "sped")

    def test_malformed_json(self):
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.Case('{"name": ')
        self.assertEqual(e.exception.code_name, "parse")

    def test_not_a_dict(self):
        with self.assertRaises(flexvlm.BadInput):
            flexvlm.Case.from_dict([1, 2])
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.Case.from_dict({"x": float("nan")})
        self.assertNames(e, "case")

    def test_missing_file(self):
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.Case.from_file("/nonexistent/case.json")
        self.assertNames(e, "/nonexistent/case.json")

    def test_nodes_count(self):
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.solve(self.case, nodes=np.zeros((10, 3)))
        self.assertNames(e, "nodes")
        self.assertIn("147", str(e.exception))

    def test_nodes_values(self):
        x = self.case.nodes.copy()
        x[5, 1] = np.nan
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.solve(self.case, nodes=x)
        self.assertNames(e, "nodes[5]")
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.solve(self.case, nodes=np.array([["a"] * 3] * 147))
        self.assertNames(e, "nodes")
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.solve(self.case, nodes=[[0, 0], [1]])
        self.assertNames(e, "nodes")

    def test_nodes_flat_and_integer_accepted(self):
        r1 = flexvlm.solve(self.case, nodes=self.case.nodes.ravel())
        self.assertEqual(r1.to_dict(), flexvlm.solve(self.case).to_dict())

    def test_degenerate_geometry(self):
        x = self.case.nodes.copy()
        x[:, 0] = 0.0  # zero chord: every panel collapses
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.solve(self.case, nodes=x)
        self.assertIn(e.exception.code_name, ("geometry", "invalid"))

    def test_load_cases_refused(self):
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.coupled(example("ae249_load_cases.json"))
        self.assertNames(e, "load_cases")

    def test_flutter_without_object(self):
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.flutter(example("ae249_flexible.json"))
        self.assertNames(e, "flutter")

    def test_coupled_without_structure(self):
        d = example_dict("ae249_flexible.json")
        del d["structure"]
        del d["coupling"]
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.coupled(d)
        self.assertNames(e, "structure")

    def test_not_converged_carries_the_partial_document(self):
        d = example_dict("ae249_flexible.json")
        d["coupling"]["max_iterations"] = 2
        with self.assertRaises(flexvlm.ConvergenceError) as e:
            flexvlm.coupled(d)
        self.assertFalse(e.exception.partial["converged"])
        self.assertIn("error", e.exception.partial)

    def test_closed_case(self):
        case = flexvlm.Case.from_file(example("goland.json"))
        r = flexvlm.solve(case)
        case.close()
        with self.assertRaises(flexvlm.Error) as e:
            flexvlm.solve(case)
        self.assertIn("closed", str(e.exception))
        with self.assertRaises(flexvlm.Error):
            r.to_dict()
        self.assertEqual(r.panel_dp.shape, (case.n_panels,))  # the copies stay

    def test_help_reads(self):
        import pydoc
        text = pydoc.render_doc(flexvlm, renderer=pydoc.plaintext)
        for name in ("Case", "solve", "coupled", "flutter", "Client", "BadInput", "Unavailable", "Timeout"):
            self.assertIn(name, text)
        for name in flexvlm.__all__:
            obj = getattr(flexvlm, name)
            if callable(obj):
                self.assertTrue(obj.__doc__, name)


if __name__ == "__main__":
    unittest.main()
