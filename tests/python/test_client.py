"""The Python client against a real flexvlm-server of the build (loopback
DDS configuration, a domain of its own): loads over the service equal the
in-process solve bit for bit; errors of the service raise the documented
exceptions."""

import csv
import os
import subprocess
import tempfile
import time
import unittest

import numpy as np

import flexvlm
from fvpy import MONITOR, Server, example

DOMAIN = 221


class ClientServer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = Server(DOMAIN)

    @classmethod
    def tearDownClass(cls):
        cls.server.stop()

    def test_loads_equal_in_process(self):
        case = flexvlm.Case.from_file(example("ae249_flexible.json"))
        x = case.nodes.copy()
        x[:, 2] += 0.05 * (x[:, 1] / 0.35) ** 2
        with flexvlm.Client(name="py-test", server=self.server.server_id) as c:
            self.assertEqual(c.server_id, self.server.server_id)
            self.assertTrue(c.alive())
            h = c.open_case(case)
            np.testing.assert_array_equal(h.nodes, case.nodes)
            np.testing.assert_array_equal(h.connectivity, case.connectivity)
            np.testing.assert_array_equal(h.root_nodes, case.root_nodes)
            self.assertEqual((h.n_nodes, h.n_panels, h.nb, h.npc), (147, 120, 20, 6))
            for k, nodes in enumerate((None, x, h.nodes)):
                with self.subTest(request=k):
                    r = h.loads(nodes, increment=1, iteration=k + 1)
                    ref = flexvlm.solve(case, nodes=nodes)
                    self.assertEqual(r.to_dict(), ref.to_dict())
                    for a in ("panel_dp", "panel_dcp", "node_force", "gamma", "strip_cl"):
                        np.testing.assert_array_equal(getattr(r, a), getattr(ref, a), a)
                    self.assertEqual((r.CL, r.CDi, r.CM, r.lift), (ref.CL, ref.CDi, ref.CM, ref.lift))
            self.assertEqual(h.last_info.status, 0)
            # a flow override against the same case at that flow in process: the
            # server recombines its two basis solutions (path flow_only), a
            # fresh solve factorises, so they agree to round-off, not bitwise
            d = case.to_dict()
            d["flow"]["alpha_deg"] = 3.0
            r = h.loads(h.nodes, iteration=9, flow={"alpha_deg": 3.0, "speed": 45.0, "density": 1.225, "mach": 0.0})
            self.assertEqual(r.path, "flow_only")
            self.assertAlmostEqual(r.CL, flexvlm.solve(d).CL, delta=1e-13)
            c.publish_iteration(h, 1, 1, CL=r.CL, residual=1e-3, tip_deflection=0.01,
                                strip_y=r.strip_y, strip_load=r.strip_load)
            h.close()

    def test_pipelined_requests(self):
        case = flexvlm.Case.from_file(example("ae249_flexible.json"))
        shapes = []
        for k in range(4):
            x = case.nodes.copy()
            x[:, 2] += 0.02 * (k + 1) * (x[:, 1] / 0.35) ** 2
            shapes.append(x)
        # in process in the order the server solves them (the same paths:
        # re-solves preconditioned by the same earlier factors, same bits)
        fresh = flexvlm.Case.from_file(example("ae249_flexible.json"))
        refs = [flexvlm.solve(fresh, nodes=x).to_dict() for x in shapes]
        with flexvlm.Client(name="py-pipe", server=self.server.server_id) as c:
            h = c.open_case(case)
            seqs = [h.send_loads(x, increment=1, iteration=k + 1) for k, x in enumerate(shapes)]
            for x in shapes:
                x[:, 2] = 0.0  # the caller's arrays are theirs again
            self.assertEqual(h.outstanding(), 4)
            with self.assertRaises(flexvlm.Error):
                h.loads()  # refused while requests are outstanding
            for k in reversed(range(4)):  # any order
                r = h.receive_loads(seqs[k])
                self.assertEqual(r.to_dict(), refs[k])
            self.assertEqual(h.outstanding(), 0)
            with self.assertRaises(flexvlm.BadInput):
                h.receive_loads(seqs[0])
            self.assertEqual(h.loads().CL, flexvlm.solve(case).CL)

    def test_gaf_equals_in_process(self):
        from test_inprocess import goland_modes
        case = flexvlm.Case.from_file(example("goland.json"))
        modes = goland_modes(case)
        x = case.nodes.copy()
        x[:, 2] += 0.1 * (x[:, 1] / x[:, 1].max()) ** 2
        with flexvlm.Client(name="py-gaf", server=self.server.server_id) as c:
            h = c.open_case(case)
            for aero, nodes in (("strip", None), ("strip", x), ("dlm", x)):
                with self.subTest(aero=aero, deformed=nodes is not None):
                    q = h.gaf(modes, [0.0, 0.05, 0.3], aero=aero, nodes=nodes)
                    ref = flexvlm.gaf(case, modes, [0.0, 0.05, 0.3], aero=aero, nodes=nodes)
                    np.testing.assert_array_equal(q, ref)
                    self.assertEqual(h.last_gaf_info.status, 0)
            # the server's own admission, past the package's checks: its limit on modes
            with self.assertRaises(flexvlm.BadInput) as e:
                h.gaf(np.repeat(modes, 40, axis=0), [0.1])
            self.assertIn("n_modes", str(e.exception))

    def test_bad_input_through_the_service(self):
        case = flexvlm.Case.from_file(example("ae249_flexible.json"))
        with flexvlm.Client(name="py-bad", server=self.server.server_id) as c:
            h = c.open_case(case)
            with self.assertRaises(flexvlm.BadInput) as e:
                h.loads(np.zeros((3, 3)))
            self.assertIn("nodes", str(e.exception))
            with self.assertRaises(flexvlm.BadInput) as e:
                h.loads(flow={"alpha_deg": 3.0})
            self.assertIn("flow.speed", str(e.exception))
            with self.assertRaises(flexvlm.BadInput) as e:
                h.loads(flow={"alpha_deg": 3.0, "speed": 45.0, "density": 1.225, "mach": 1.5})
            self.assertIn("mach", str(e.exception))
            self.assertTrue(c.alive())
            # the server's own validation: a mesh too large for its limit is refused by name
            d = case.to_dict()
            d["wing"]["regions"][0]["n_span"] = 5000
            d["wing"]["n_chord"] = 8
            with self.assertRaises(flexvlm.BadInput) as e:
                c.open_case(d)
        with self.assertRaises(flexvlm.BadInput) as e:
            flexvlm.Client(name="")
        self.assertIn("name", str(e.exception))

    def test_monitor_sees_published_iteration(self):
        # a real flexvlm-monitor (this client's runs only, stops after one
        # converged run) records what publish_iteration sent
        case = flexvlm.Case.from_file(example("goland.json"))
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "mon.csv")
            mon = subprocess.Popen([MONITOR, "--runs", "1", "--client", "py-monitor", "--csv", path, "--quiet",
                                    "--duration", "60"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            try:
                with flexvlm.Client(name="py-monitor", server=self.server.server_id) as c:
                    h = c.open_case(case)
                    r = h.loads()
                    # volatile samples: published until the monitor has matched and taken one
                    for k in range(300):
                        c.publish_iteration(h, 1, 7, CL=r.CL, CDi=r.CDi, residual=2.5e-7, tip_deflection=0.0293,
                                            converged=True, strip_y=r.strip_y, strip_load=r.strip_load)
                        if mon.poll() is not None:
                            break
                        time.sleep(0.1)
                self.assertEqual(mon.wait(30), 0)
            finally:
                if mon.poll() is None:
                    mon.kill()
                    mon.wait()
            with open(path) as f:
                rows = list(csv.DictReader(f))
        self.assertGreaterEqual(len(rows), 1)
        row = rows[0]
        self.assertEqual((row["client"], row["case"], row["iteration"], row["converged"]), ("py-monitor", "goland", "7", "1"))
        self.assertAlmostEqual(float(row["CL"]), r.CL, delta=1e-11)
        self.assertAlmostEqual(float(row["residual"]), 2.5e-7, delta=1e-15)
        self.assertAlmostEqual(float(row["tip_deflection"]), 0.0293, delta=1e-12)

    def test_no_server_is_unavailable(self):
        with self.assertRaises(flexvlm.Unavailable) as e:
            flexvlm.Client(name="py-none", server="no-such-server", connect_timeout=1.0)
        self.assertEqual(e.exception.code_name, "io")


class DeadServer(unittest.TestCase):
    def test_killed_server_is_unavailable(self):
        s = Server(DOMAIN + 1)
        try:
            case = flexvlm.Case.from_file(example("ae249_flexible.json"))
            c = flexvlm.Client(name="py-dead", server=s.server_id, timeout=5.0, retries=0)
            h = c.open_case(case)
            h.loads()
            s.kill()
            with self.assertRaises((flexvlm.Unavailable, flexvlm.Timeout)) as e:
                h.loads(iteration=2)
            self.assertEqual(e.exception.code_name, "io")
            c.close()
        finally:
            s.stop()


class StoppedServer(unittest.TestCase):
    def test_stopped_server_times_out(self):
        # SIGSTOP: alive by its liveliness lease for a while, but silent
        import signal
        s = Server(DOMAIN + 2)
        try:
            case = flexvlm.Case.from_file(example("ae249_flexible.json"))
            with flexvlm.Client(name="py-stopped", server=s.server_id, timeout=0.5, retries=1) as c:
                h = c.open_case(case)
                h.loads()
                s.proc.send_signal(signal.SIGSTOP)
                try:
                    with self.assertRaises(flexvlm.Timeout) as e:
                        h.loads(iteration=2)
                    self.assertIn("no reply", str(e.exception))
                    self.assertEqual(e.exception.code_name, "io")
                finally:
                    s.proc.send_signal(signal.SIGCONT)
        finally:
            s.stop()


if __name__ == "__main__":
    unittest.main()
