"""In-process runs: cases, one aerodynamic solve, coupled and flutter runs."""

import ctypes
import json
import os
import math

import numpy as np

from . import _lib
from ._errors import BadInput, Error, error_for


def _raise(code, err):
    raise error_for(code, err.msg.decode(errors="replace"))


def _take_text(lib, ptr):
    """The C string at address ptr as str, freed with fv_run_free."""
    if not ptr.value:
        return None
    try:
        return ctypes.string_at(ptr.value).decode()
    finally:
        lib.fv_run_free(ptr.value)


def _as_nodes(nodes, n_nodes, what="nodes"):
    """nodes as a C-contiguous float64 (n_nodes, 3) array, checked here so
    that the library only ever sees finite arrays of the right size."""
    try:
        a = np.asarray(nodes)
    except Exception as e:  # e.g. ragged lists
        raise BadInput("%s: not an array of numbers (%s)" % (what, e))
    if a.dtype.kind not in "iuf":
        raise BadInput("%s: numbers expected, got dtype %s" % (what, a.dtype))
    if a.ndim == 1 and a.size == 3 * n_nodes:
        a = a.reshape(n_nodes, 3)
    if a.shape != (n_nodes, 3):
        raise BadInput("%s: shape %s, the case's mesh has %d nodes: (%d, 3) expected"
                       % (what, a.shape, n_nodes, n_nodes))
    # our own copy: the results keep it (to_dict), so the caller may go on
    # changing theirs
    a = np.array(a, dtype=np.float64, order="C", copy=True)
    if not np.all(np.isfinite(a)):
        k = int(np.argwhere(~np.isfinite(a))[0][0])
        raise BadInput("%s[%d]: not a finite number" % (what, k))
    return a


def _ptr(a):
    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) if a is not None else None


class Case:
    """A flight case (the JSON of docs/CASE_FORMAT.md), parsed and meshed.

    Make one with :meth:`Case.from_file` or :meth:`Case.from_dict`; the JSON
    text is kept (``case.json``) so the same case can be opened on a server
    (:meth:`Client.open_case`). Attributes: ``name``, ``n_nodes``,
    ``n_panels``, ``n_strips``, ``nb`` (spanwise panels), ``npc``
    (chordwise panels), ``nodes`` (undeformed aerodynamic nodes, numpy
    (n_nodes, 3) [m]), ``connectivity`` ((n_panels, 4) corner nodes LE_A,
    TE_A, TE_B, LE_B), ``root_nodes``, ``ea_row`` (node row on the elastic
    axis, -1 if none), ``s_ref``, ``c_ref``, ``b_ref``, ``speed``,
    ``density``, ``alpha_deg``, ``mach``, ``has_structure``, ``has_flutter``.
    Raises :class:`BadInput` naming the key for a bad case.
    """

    def __init__(self, text):
        """From JSON text (prefer from_file / from_dict)."""
        if not isinstance(text, str):
            raise BadInput("case: JSON text (str) expected, got %s" % type(text).__name__)
        core = _lib.core()
        self._core = core
        self.json = text
        h = ctypes.c_void_p()
        err = _lib.fv_error()
        rc = core.lib.fv_run_case_open(text.encode(), ctypes.byref(h), ctypes.byref(err))
        if rc:
            _raise(rc, err)
        self._h = h
        info = _lib.fv_run_case_info()
        core.lib.fv_run_case_get_info(h, ctypes.byref(info))
        self.name = info.name.decode()
        for k in ("nb", "npc", "n_nodes", "n_panels", "n_strips", "ea_row", "s_ref", "c_ref", "b_ref",
                  "speed", "density", "alpha_deg", "mach"):
            setattr(self, k, getattr(info, k))
        self.has_structure = bool(info.has_structure)
        self.has_flutter = bool(info.has_flutter)
        self.nodes = np.ctypeslib.as_array(info.nodes, shape=(info.n_nodes, 3)).copy()
        self.nodes.setflags(write=False)
        self.root_nodes = np.ctypeslib.as_array(info.root_nodes, shape=(info.n_root,)).copy()
        conn = np.zeros((info.n_panels, 4), dtype=np.intc)
        rc = core.lib.fv_run_case_connectivity(h, conn.ctypes.data_as(ctypes.POINTER(ctypes.c_int)),
                                               conn.size, ctypes.byref(err))
        if rc:
            _raise(rc, err)
        self.connectivity = conn

    @classmethod
    def from_file(cls, path):
        """The case file at path (JSON, docs/CASE_FORMAT.md)."""
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise BadInput("%s: %s" % (path, e.strerror or e), 5)
        return cls(_with_input_beside(text, path))

    @classmethod
    def from_dict(cls, d):
        """A case from a dict with the keys of a case file."""
        if not isinstance(d, dict):
            raise BadInput("case: a dict expected, got %s" % type(d).__name__)
        try:
            text = json.dumps(d, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise BadInput("case: not representable as JSON (%s)" % e)
        return cls(text)

    def to_dict(self):
        """The case's JSON as a dict."""
        return json.loads(self.json)

    def check_nodes(self, nodes):
        """nodes as the (n_nodes, 3) float64 array the library takes;
        BadInput naming ``nodes`` for a wrong shape, dtype or a non-finite
        value."""
        return _as_nodes(nodes, self.n_nodes)

    def close(self):
        """Releases the C case (also done when the object is collected)."""
        h = getattr(self, "_h", None)
        if h is not None and h.value:
            self._core.lib.fv_run_case_close(h)
        self._h = None

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    def __repr__(self):
        return "<flexvlm.Case %r: %d x %d panels, %d nodes>" % (self.name, self.npc, self.nb, self.n_nodes)


class Results:
    """The loads of one aerodynamic solve (in process or from a server).

    Scalars (whole wing, both semi-wings): ``CL``, ``CL_alpha`` [1/rad],
    ``CDi``, ``CDi_CL2``, ``lift`` [N], ``induced_drag`` [N], ``nz``, ``q``
    [Pa], ``alpha_deg``, ``mach``; ``CM``: pitching-moment coefficient about
    the origin of the case's axes (nose-up positive), 2 moment[1] / (q S c)
    from the right semi-wing's moment (the left one's equal by symmetry);
    ``force``, ``moment``: right semi-wing, body axes, about the origin.
    Arrays (numpy copies of the library's): ``gamma`` (n_panels),
    ``panel_dp`` [Pa], ``panel_dcp``, ``panel_force`` (n_panels, 3) [N],
    ``panel_point``, ``panel_normal``, ``node_force`` (n_nodes, 3) [N], and
    per strip ``strip_y``, ``strip_chord``, ``strip_cl``, ``strip_load``,
    ``strip_cdi``. ``path``: how the solve got its circulations.
    :meth:`to_dict` is the document of ``flexvlm solve --json``.
    """

    _SCALARS = ("CL", "CL_alpha", "CL_spanwise", "CL_chordwise", "CDi", "CDi_CL2", "CDi_tip_corrected",
                "lift", "induced_drag", "nz", "q", "alpha_deg", "mach")
    _PATHS = ("same_geometry", "flow_only", "refactorised", "krylov", "krylov_refactorised")

    def __init__(self, case, c_results, nodes, owner_free, json_text=None):
        # c_results stays alive (owned) so to_dict can call the library's
        # writer on the very arrays; owner_free releases it.
        self._case = case
        self._r = c_results
        self._free = owner_free
        self._nodes = nodes
        self._json = json_text
        r = c_results
        self.n_panels, self.n_strips, self.n_nodes = r.n_panels, r.n_strips, r.n_nodes
        for k in self._SCALARS:
            setattr(self, k, r.__getattribute__(k))
        self.path = self._PATHS[r.path] if 0 <= r.path < len(self._PATHS) else "?"
        self.force = np.array(r.force[:])
        self.moment = np.array(r.moment[:])
        qsc = self.q * case.s_ref * case.c_ref
        self.CM = 2.0 * self.moment[1] / qsc if qsc > 0 else math.nan


    # name: (field of fv_results, size attribute, values per entry). Copied
    # from the C arrays on first access (the C struct lives as long as this
    # object), so a loop that reads node_force only pays for node_force.
    _ARRAYS = {
        "gamma": ("gamma", "n_panels", 1), "panel_dp": ("panel_dp", "n_panels", 1),
        "panel_dcp": ("panel_dcp", "n_panels", 1), "panel_force": ("panel_force", "n_panels", 3),
        "panel_point": ("panel_point", "n_panels", 3), "panel_normal": ("panel_normal", "n_panels", 3),
        "node_force": ("node_force", "n_nodes", 3), "strip_y": ("strip_y", "n_strips", 1),
        "strip_chord": ("strip_chord", "n_strips", 1), "strip_cl": ("strip_cl", "n_strips", 1),
        "strip_load": ("strip_load", "n_strips", 1), "strip_cdi": ("strip_cdi", "n_strips", 1),
        "strip_alpha_i_deg": ("strip_alpha_i_deg", "n_strips", 1),
        "strip_alpha_eff_deg": ("strip_alpha_eff_deg", "n_strips", 1),
    }

    def __getattr__(self, name):
        spec = Results._ARRAYS.get(name)
        if spec is None:
            raise AttributeError(name)
        field, count, w = spec
        n = getattr(self, count)
        p = getattr(self._r, field)
        a = np.empty((n, w) if w > 1 else n)
        if p and n:
            ctypes.memmove(a.ctypes.data, p, a.nbytes)
        else:
            a.fill(0.0)
        self.__dict__[name] = a
        return a

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(Results._ARRAYS))

    def to_json(self):
        """The JSON text of ``flexvlm solve --json`` for this solve (the
        library's own writer, fv_results_json_mesh)."""
        if self._json is None:
            if not self._case._h:
                raise Error("case %s: closed (the results' document needs its case)" % self._case.name)
            core = self._case._core
            out = ctypes.c_void_p()
            err = _lib.fv_error()
            n = 0 if self._nodes is None else self._nodes.size
            rc = core.lib.fv_run_results_json(self._case._h, _ptr(self._nodes), n, ctypes.byref(self._r),
                                              ctypes.byref(out), ctypes.byref(err))
            if rc:
                _raise(rc, err)
            self._json = _take_text(core.lib, out)
        return self._json

    def to_dict(self):
        """The document of ``flexvlm solve --json`` as a dict (json.loads of
        :meth:`to_json`)."""
        return json.loads(self.to_json())

    def __del__(self):
        try:
            if self._free is not None:
                self._free(ctypes.byref(self._r))
                self._free = None
        except Exception:
            pass

    def __repr__(self):
        return "<flexvlm.Results CL=%.6f CDi=%.6f lift=%.6g N, %d panels>" % (
            self.CL, self.CDi, self.lift, self.n_panels)


def _as_case(case):
    if isinstance(case, Case):
        if not case._h:
            raise Error("case %s: closed" % case.name)
        return case
    if isinstance(case, dict):
        return Case.from_dict(case)
    if isinstance(case, str):
        return Case.from_file(case)
    raise BadInput("case: a flexvlm.Case, a dict or a file path expected, got %s" % type(case).__name__)


def solve(case, nodes=None):
    """One aerodynamic solve of case, as ``flexvlm solve`` makes it (trimmed
    when the case has a trim), on the undeformed mesh or on ``nodes``
    (n_nodes, 3) [m]. case: a :class:`Case`, a dict or a file path.
    Returns :class:`Results`. Raises :class:`BadInput` naming the field."""
    case = _as_case(case)
    a = None if nodes is None else _as_nodes(nodes, case.n_nodes)
    core = case._core
    r = _lib.fv_results()
    err = _lib.fv_error()
    rc = core.lib.fv_run_solve(case._h, _ptr(a), 0 if a is None else a.size, ctypes.byref(r), None,
                               ctypes.byref(err))
    if rc:
        _raise(rc, err)
    return Results(case, r, a, core.lib.fv_results_free)


class _GafArgs:
    """Checked arguments of a Q(k) request and the C structs over them
    (numpy owns every array; the structs only point into them)."""

    def __init__(self, n_nodes, modes, k, semichord, mach, aero, nodes):
        if aero not in ("strip", "dlm"):
            raise BadInput('aero: "strip" or "dlm" expected, got %r' % (aero,))
        try:
            m = np.asarray(modes, dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise BadInput("modes: not an array of numbers (%s)" % e)
        if m.ndim == 2:
            m = m[np.newaxis]
        if m.ndim != 3 or m.shape[1:] != (n_nodes, 3) or m.shape[0] < 1:
            raise BadInput("modes: shape %s, (n_modes, %d, 3) expected (a displacement per node and mode)"
                           % (np.shape(modes), n_nodes))
        if not np.all(np.isfinite(m)):
            raise BadInput("modes: not finite numbers")
        try:
            kk = np.array(k, dtype=np.float64, ndmin=1)
        except (TypeError, ValueError) as e:
            raise BadInput("k: not numbers (%s)" % e)
        if kk.ndim != 1 or kk.size < 1 or not np.all(np.isfinite(kk)) or np.any(kk < 0) or \
                np.any(np.diff(kk) <= 0):
            raise BadInput("k: reduced frequencies >= 0, strictly ascending, at least one expected")
        for name, v in (("semichord", semichord), ("mach", mach)):
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise BadInput("%s: a finite number expected" % name)
        if not semichord > 0:
            raise BadInput("semichord: must be > 0 [m]")
        if not 0 <= mach < 1:
            raise BadInput("mach: %g, must be in [0, 1) (subsonic)" % mach)
        if aero == "strip" and mach != 0:
            raise BadInput("mach: %g, strip theory (Theodorsen) is incompressible: 0 only" % mach)
        self.nodes = None if nodes is None else _as_nodes(nodes, n_nodes)
        self.shape = np.ascontiguousarray(m)
        self.k = np.ascontiguousarray(kk)
        self.Q = np.zeros(2 * kk.size * m.shape[0] ** 2)
        self.aero = aero
        self.modes = _lib.fv_modes(n_modes=m.shape[0], n_nodes=n_nodes, shape=_ptr(self.shape))
        self.gaf = _lib.fv_gaf(n_modes=m.shape[0], n_k=kk.size, b_ref=float(semichord), mach=float(mach),
                               k=_ptr(self.k), Q=_ptr(self.Q))

    def result(self):
        """Q as complex (n_k, n_modes, n_modes): Q[l, i, j] = the force of
        mode j's motion on mode i at k[l] (from the interleaved,
        column-major blocks of fv_gaf)."""
        n = self.gaf.n_modes
        q = self.Q.reshape(self.gaf.n_k, n, n, 2)  # [l][j][i][re/im]: column-major blocks
        return np.ascontiguousarray((q[..., 0] + 1j * q[..., 1]).transpose(0, 2, 1))


def gaf(case, modes, k, semichord=None, mach=0.0, aero="strip", nodes=None):
    """Generalized aerodynamic forces Q(k) of the case's lattice in process,
    as a flutter analysis (and flexvlm-server) computes them.

    modes: mode shapes, (n_modes, n_nodes, 3) displacements of the lattice
    nodes [m per unit modal coordinate]; k: reduced frequencies (ascending,
    >= 0); semichord: reference semichord b of k (default reference chord /
    2); aero: "strip" (Theodorsen strip theory, mach 0) or "dlm" (doublet
    lattice); nodes: the lattice geometry analysed (default undeformed).
    Returns complex Q, shape (n_k, n_modes, n_modes), Q[l, i, j] the work of
    mode j's loads on mode i's motion divided by the dynamic pressure."""
    case = _as_case(case)
    a = _GafArgs(case.n_nodes, modes, k, 0.5 * case.c_ref if semichord is None else semichord, mach, aero, nodes)
    err = _lib.fv_error()
    rc = case._core.lib.fv_run_gaf(case._h, a.aero.encode(), _ptr(a.nodes), 0 if a.nodes is None else a.nodes.size,
                                   ctypes.byref(a.modes), ctypes.byref(a.gaf), ctypes.byref(err))
    if rc:
        _raise(rc, err)
    return a.result()


def _run_json(fn_name, case):
    case = _as_case(case)
    core = case._core
    out = ctypes.c_void_p()
    err = _lib.fv_error()
    rc = getattr(core.lib, fn_name)(case.json.encode(), ctypes.byref(out), ctypes.byref(err))
    text = _take_text(core.lib, out)
    if rc:
        e = error_for(rc, err.msg.decode(errors="replace"))
        e.partial = json.loads(text) if text else None
        raise e
    return json.loads(text)


def coupled(case):
    """The static aeroelastic run of case in process (VLM + the case's
    structure: the built-in beam, or CalculiX's ccx from PATH), as ``flexvlm
    coupled``: returns the dict of ``flexvlm coupled --json`` (CL, CL_rigid,
    tip_displacement [m], per_increment, span, section_loads, nodes,
    history, ...; docs/COUPLING.md). A run that does not converge raises
    :class:`ConvergenceError` whose ``partial`` is that document."""
    return _run_json("fv_run_coupled_json", case)


def flutter(case):
    """The case's flutter and divergence analyses (its ``flutter`` object,
    docs/FLUTTER.md) in process, as ``flexvlm flutter``: returns the dict of
    ``flexvlm flutter --json``."""
    return _run_json("fv_run_flutter_json", case)


def library_version():
    """fv_version() of the loaded libflexvlm (None if it has none)."""
    return _lib.core().version


def library_path():
    """The file of the loaded libflexvlm."""
    return _lib.core().path


__all__ = ["Case", "Results", "solve", "coupled", "flutter", "gaf", "library_version", "library_path", "Error"]


def _with_input_beside(text, path):
    """The case text with a relative structure.input made absolute against
    the case file's folder, as the C programs resolve it (fv_case.base_dir);
    the text is kept byte for byte when there is none (the server receives
    it as written). Malformed JSON is left for the library to name."""
    try:
        d = json.loads(text)
    except ValueError:
        return text
    st = d.get("structure") if isinstance(d, dict) else None
    inp = st.get("input") if isinstance(st, dict) else None
    if not isinstance(inp, str) or os.path.isabs(inp):
        return text
    st["input"] = os.path.join(os.path.dirname(os.path.abspath(path)), inp)
    return json.dumps(d)
