"""flexvlm.Mapping from Python: a plate lattice on a non-matching wing-box
point set; rigid motions reproduced, force and moment conserved by the
transpose, virtual work equal, a smooth field close; bad input named."""

import unittest

import numpy as np

import flexvlm


def plate(nx, ny, lx=1.0, ly=4.0, z=0.0):
    x, y = np.meshgrid(np.linspace(0, lx, nx), np.linspace(0, ly, ny), indexing="ij")
    return np.column_stack([x.ravel(), y.ravel(), np.full(x.size, z)])


def box(nx, ny):
    """Upper and lower skins 0.1 m apart: a non-planar structural set."""
    return np.vstack([plate(nx, ny, z=0.05), plate(nx, ny, z=-0.05)])


def moment(x, f, about):
    return np.cross(x - about, f).sum(axis=0)


class Conservation(unittest.TestCase):
    def setUp(self):
        self.xs = box(9, 23)
        self.xa = plate(6, 17)[:, :] + np.array([0.0, 0.0, 0.0])
        self.xa[:, 0] = 0.02 + 0.96 * self.xa[:, 0]  # inside the box, on no structural point

    def check(self, method, **kw):
        m = flexvlm.Mapping(self.xs, self.xa, method=method, **kw)
        rng = np.random.default_rng(7)
        # a rigid motion: translation t and small rotation w about p0
        t, w, p0 = np.array([0.01, -0.02, 0.03]), np.array([0.002, -0.001, 0.003]), np.array([0.3, 1.0, 0.0])
        ua = m.displace(t + np.cross(w, self.xs - p0))
        np.testing.assert_allclose(ua, t + np.cross(w, self.xa - p0), rtol=0, atol=1e-13)
        f = rng.normal(size=(m.n_aero, 3))
        fs = m.forces(f)
        np.testing.assert_allclose(fs.sum(axis=0), f.sum(axis=0), rtol=0, atol=1e-11)
        about = np.array([1.7, -0.4, 2.2])
        np.testing.assert_allclose(moment(self.xs, fs, about), moment(self.xa, f, about), rtol=0, atol=1e-10)
        u = rng.normal(size=(m.n_struct, 3))
        self.assertAlmostEqual(float(np.sum(f * m.displace(u))), float(np.sum(fs * u)), delta=1e-10)
        return m

    def test_tps(self):
        m = self.check("rbf", kernel="tps")
        i = m.info
        self.assertEqual((i["method"], i["kernel"]), ("rbf", "tps"))
        self.assertGreater(i["condition"], 1.0)

    def test_wendland(self):
        m = self.check("rbf", kernel="wendland", support_radius=1.0)
        self.assertEqual(m.info["kernel"], "wendland")
        self.assertGreater(m.info["nnz"], 0)

    def test_smooth_field(self):
        m = flexvlm.Mapping(self.xs, self.xa, method="rbf", kernel="tps")
        field = lambda x: np.column_stack([0 * x[:, 0], 0 * x[:, 0], 0.01 * (x[:, 1] / 4) ** 2])  # a bending shape
        err = np.abs(m.displace(field(self.xs)) - field(self.xa)).max()
        self.assertLess(err, 1e-5)  # 1e-2 m tip: the interpolation error a thousandth of it

    def test_beam(self):
        xb = np.column_stack([np.full(11, 0.4), np.linspace(0, 4, 11), np.zeros(11)])
        m = flexvlm.Mapping(xb, self.xa, method="beam", max_distance=1.0)  # the chord is 1 m
        self.assertEqual(m.dof, 6)
        f = np.random.default_rng(3).normal(size=(m.n_aero, 3))
        fs = m.forces(f)
        about = np.zeros(3)
        total_m = moment(xb, fs[:, :3], about) + fs[:, 3:].sum(axis=0)
        np.testing.assert_allclose(total_m, moment(self.xa, f, about), rtol=0, atol=1e-11)


class Errors(unittest.TestCase):
    def test_method_named(self):
        with self.assertRaisesRegex(flexvlm.BadInput, "mapping.method"):
            flexvlm.Mapping(box(3, 3), plate(2, 2), method="spline")

    def test_duplicates(self):
        xs = box(4, 5)
        xs[7] = xs[3]
        with self.assertRaisesRegex(flexvlm.BadInput, "coincide"):
            flexvlm.Mapping(xs, plate(2, 2), method="rbf")

    def test_far_point_units(self):
        with self.assertRaisesRegex(flexvlm.BadInput, "units"):
            flexvlm.Mapping(box(4, 5), plate(3, 3) * 1000.0, method="rbf")

    def test_shapes(self):
        m = flexvlm.Mapping(box(4, 5), plate(3, 3), method="nearest")
        with self.assertRaisesRegex(flexvlm.BadInput, "u_struct"):
            m.displace(np.zeros((3, 3)))
        with self.assertRaisesRegex(flexvlm.BadInput, "aero_points"):
            flexvlm.Mapping(box(4, 5), np.array([[0.0, np.nan, 0.0]]))
        m.close()
        with self.assertRaisesRegex(flexvlm.BadInput, "closed"):
            m.forces(np.zeros((9, 3)))


if __name__ == "__main__":
    unittest.main()
