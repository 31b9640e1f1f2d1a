"""The lattice <-> structure mapping of libflexvlm (flexvlm/mapping.h)."""

import ctypes

import numpy as np

from . import _lib
from ._errors import BadInput
from ._core import _raise


def _points(a, what):
    """a as a C-contiguous finite float64 (n, 3) array."""
    try:
        x = np.asarray(a, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise BadInput("%s: not an array of numbers (%s)" % (what, e))
    if x.ndim != 2 or x.shape[1] != 3 or x.shape[0] < 1:
        raise BadInput("%s: shape %s, (n, 3) expected" % (what, x.shape))
    if not np.all(np.isfinite(x)):
        k = int(np.argwhere(~np.isfinite(x))[0][0])
        raise BadInput("%s[%d]: not finite" % (what, k))
    return np.ascontiguousarray(x)


def _ptr(a):
    return a.ctypes.data_as(_lib._P_double)


class Mapping:
    """Displacements from a structural point set to the aerodynamic points,
    and forces back by the exact transpose (virtual work, total force and,
    for rbf and beam, total moment conserved).

    ``Mapping(structure_points, aero_points, method="rbf", kernel="auto",
    support_radius=0, dense_max=4000, max_distance=0)``: points as (n, 3)
    arrays [m]. Methods: "rbf" (thin-plate spline or Wendland C2 with a
    linear part), "ips" (infinite-plate spline), "nearest", "beam" (rigid
    link to the nearest beam node; structural points carry 6 dof:
    translations and small rotations). Errors: :class:`BadInput` naming the
    option or the point (duplicates, collinear sets, an aero point far from
    the structure). See docs/MAPPING.md.

    ``displace(u)``: u (n_struct, dof) -> (n_aero, 3);
    ``forces(f)``: f (n_aero, 3) -> (n_struct, dof); ``info`` a dict of
    the method and kernel used, support radius, condition estimate, factor
    nonzeros, largest aero-to-structure distance and build time.
    """

    def __init__(self, structure_points, aero_points, method="rbf", kernel="auto", support_radius=0.0,
                 dense_max=4000, max_distance=0.0):
        lib = _lib.core().lib
        xs = _points(structure_points, "structure_points")
        xa = _points(aero_points, "aero_points")
        o = _lib.fv_mapping_options()
        lib.fv_mapping_options_default(ctypes.byref(o))
        m = lib.fv_map_method_from_name(str(method).encode())
        if m < 0:
            raise BadInput('mapping.method: "%s" is none of rbf, ips, nearest, beam' % method)
        k = lib.fv_rbf_kernel_from_name(str(kernel).encode())
        if k < 0:
            raise BadInput('mapping.kernel: "%s" is none of auto, tps, wendland' % kernel)
        o.method, o.kernel = m, k
        o.support_radius, o.dense_max, o.max_distance = float(support_radius), int(dense_max), float(max_distance)
        err = _lib.fv_error()
        h = ctypes.c_void_p()
        rc = lib.fv_mapping_create(ctypes.byref(o), xs.shape[0], _ptr(xs), xa.shape[0], _ptr(xa), ctypes.byref(h),
                                   ctypes.byref(err))
        if rc:
            _raise(rc, err)
        self._lib, self._h = lib, h
        self.n_struct, self.n_aero = xs.shape[0], xa.shape[0]
        self.dof = lib.fv_mapping_struct_dof(h)

    def _handle(self):
        if not self._h:
            raise BadInput("mapping: closed")
        return self._h

    def displace(self, u_struct):
        """Aerodynamic displacements (n_aero, 3) of structural ones (n_struct, dof)."""
        h = self._handle()
        u = np.ascontiguousarray(np.asarray(u_struct, dtype=np.float64))
        if u.shape != (self.n_struct, self.dof):
            raise BadInput("u_struct: shape %s, (%d, %d) expected" % (u.shape, self.n_struct, self.dof))
        out = np.empty((self.n_aero, 3))
        err = _lib.fv_error()
        rc = self._lib.fv_mapping_displace(h, _ptr(u), _ptr(out), ctypes.byref(err))
        if rc:
            _raise(rc, err)
        return out

    def forces(self, f_aero):
        """Structural loads (n_struct, dof) of aerodynamic forces (n_aero, 3): the transpose."""
        h = self._handle()
        f = np.ascontiguousarray(np.asarray(f_aero, dtype=np.float64))
        if f.shape != (self.n_aero, 3):
            raise BadInput("f_aero: shape %s, (%d, 3) expected" % (f.shape, self.n_aero))
        out = np.empty((self.n_struct, self.dof))
        err = _lib.fv_error()
        rc = self._lib.fv_mapping_forces(h, _ptr(f), _ptr(out), ctypes.byref(err))
        if rc:
            _raise(rc, err)
        return out

    @property
    def info(self):
        """What the build chose and measured (a dict)."""
        i = _lib.fv_mapping_info()
        self._lib.fv_mapping_get_info(self._handle(), ctypes.byref(i))
        return {"method": self._lib.fv_map_method_name(i.method).decode(),
                "kernel": self._lib.fv_rbf_kernel_name(i.kernel).decode(), "support_radius": i.support_radius,
                "condition": i.condition, "nnz": i.nnz, "max_distance": i.max_distance, "t_build": i.t_build}

    def close(self):
        """Frees the operator (also on garbage collection)."""
        if getattr(self, "_h", None):
            self._lib.fv_mapping_destroy(self._h)
            self._h = None

    def __del__(self):
        self.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
