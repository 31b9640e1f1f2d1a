"""The flexvlm service: a client of flexvlm-server over Cyclone DDS."""

import ctypes
import math
import os

import numpy as np

from . import _lib
from ._core import Case, Results, _GafArgs, _as_case, _as_nodes, _ptr, _raise
from ._errors import BadInput, Error


def _call(timeout, retries):
    c = _lib.fvc_call()
    c.timeout = float(timeout)
    c.retries = int(retries)
    return c


class Client:
    """A connection to a flexvlm-server (fvc_connect).

    ``with flexvlm.Client(name="my-solver") as c:`` ... The DDS domain and
    configuration come from the environment as for the C programs
    (FLEXVLM_DOMAIN_ID, CYCLONEDDS_URI; FLEXVLM_SERVER picks a server of the
    pool when ``server`` is None). ``domain``: a DDS domain id instead of
    FLEXVLM_DOMAIN_ID. ``timeout``/``retries``: per request (30 s, 2).
    Raises :class:`Unavailable` when no server answers within
    ``connect_timeout`` s.
    """

    def __init__(self, name="python", server=None, domain=None, connect_timeout=10.0, timeout=30.0,
                 retries=2):
        if not isinstance(name, str) or not name:
            raise BadInput("name: a non-empty string expected")
        if server is not None and not isinstance(server, str):
            raise BadInput("server: a server id (str) or None expected")
        if domain is not None and (not isinstance(domain, int) or not 0 <= domain <= 232):
            raise BadInput("domain: an integer DDS domain id in 0..232 expected")
        if not (isinstance(connect_timeout, (int, float)) and connect_timeout > 0):
            raise BadInput("connect_timeout: a number > 0 [s] expected")
        self._lib = _lib.client().lib
        self._h = ctypes.c_void_p()
        o = _lib.fvc_options()
        self._lib.fvc_options_init(ctypes.byref(o))
        self._name = name.encode()
        self._server = server.encode() if server else None
        o.name = self._name
        o.server = self._server
        o.connect_timeout = float(connect_timeout)
        if domain is not None:
            o.domain_id = domain
        self.call = _call(timeout, retries)
        err = _lib.fv_error()
        rc = self._lib.fvc_connect(ctypes.byref(o), ctypes.byref(self._h), ctypes.byref(err))
        if rc:
            self._h = None
            _raise(rc, err)
        self.name = name
        self.client_id = self._lib.fvc_client_id_hex(self._h).decode()
        self.server_id = self._lib.fvc_server_id(self._h).decode()
        self._cases = []

    def _handle(self):
        if not self._h:
            raise Error("client: closed")
        return self._h

    def alive(self):
        """True while this client's server is alive (its liveliness)."""
        return bool(self._lib.fvc_server_alive(self._handle()))

    def open_case(self, case):
        """Opens case on the server (a :class:`Case`, a dict or a file
        path); returns a :class:`CaseHandle`."""
        case = _as_case(case)
        info = _lib.fvc_case_info()
        err = _lib.fv_error()
        rc = self._lib.fvc_open_case(self._handle(), case.json.encode(), ctypes.byref(self.call),
                                     ctypes.byref(info), ctypes.byref(err))
        if rc:
            _raise(rc, err)
        h = CaseHandle(self, case, info)
        self._cases.append(h)
        return h

    def publish_iteration(self, case, increment, iteration, CL=math.nan, CDi=math.nan, residual=math.nan,
                          tip_deflection=math.nan, solve_time=0.0, n_increments=1, converged=False,
                          strip_y=None, strip_load=None):
        """Publishes one coupling iteration for live monitors
        (fvc_publish_iteration). case: a :class:`CaseHandle`."""
        if not isinstance(case, CaseHandle):
            raise BadInput("case: a CaseHandle (Client.open_case) expected")
        it = _lib.fvc_iteration()
        it.case_handle = case.handle
        name = case.name.encode()
        it.case_name = name
        it.increment, it.n_increments, it.iteration = int(increment), int(n_increments), int(iteration)
        it.residual, it.CL, it.CDi = float(residual), float(CL), float(CDi)
        it.tip_deflection, it.solve_time = float(tip_deflection), float(solve_time)
        it.converged = 1 if converged else 0
        ys = ls = None
        if strip_y is not None or strip_load is not None:
            ys = np.ascontiguousarray(strip_y, dtype=np.float64).ravel()
            ls = np.ascontiguousarray(strip_load, dtype=np.float64).ravel()
            if ys.shape != ls.shape:
                raise BadInput("strip_load: %d values for %d strip_y" % (ls.size, ys.size))
            it.n_strips = ys.size
            it.strip_y, it.strip_load = _ptr(ys), _ptr(ls)
        err = _lib.fv_error()
        rc = self._lib.fvc_publish_iteration(self._handle(), ctypes.byref(it), ctypes.byref(err))
        if rc:
            _raise(rc, err)

    def close(self):
        """Closes the cases still open and disconnects (fvc_disconnect)."""
        if self._h:
            for h in list(self._cases):
                try:
                    h.close()
                except Error:
                    pass
            self._lib.fvc_disconnect(self._h)
        self._h = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass


class CaseHandle:
    """A case open on a server (:meth:`Client.open_case`).

    Attributes from the server: ``handle``, ``name``, ``nodes`` (undeformed
    aerodynamic nodes, numpy (n_nodes, 3) [m]), ``connectivity``
    ((n_panels, 4) LE_A, TE_A, TE_B, LE_B, the wire's order), ``root_nodes``
    (clamped nodes), ``n_nodes``, ``n_panels``, ``nb``, ``npc``, ``ea_row``,
    ``s_ref``, ``c_ref``, ``b_ref``, ``speed``, ``density``, ``alpha_deg``,
    ``mach``; ``case`` the :class:`Case` it was opened from.
    """

    def __init__(self, client, case, info):
        self.client = client
        self.case = case
        self.handle = info.handle
        self.name = info.name.decode()
        for k in ("nb", "npc", "n_nodes", "n_panels", "ea_row", "s_ref", "c_ref", "b_ref", "speed",
                  "density", "alpha_deg", "mach"):
            setattr(self, k, getattr(info, k))
        self.nodes = np.ctypeslib.as_array(info.nodes, shape=(info.n_nodes, 3)).copy()
        self.connectivity = np.ctypeslib.as_array(info.connectivity, shape=(info.n_panels, 4)).copy()
        self.root_nodes = np.ctypeslib.as_array(info.root_nodes, shape=(info.n_root,)).copy()
        client._lib.fvc_case_info_free(ctypes.byref(info))
        self._open = True
        self.last_info = None
        self._pool = []
        self._sent = {}  # seq -> node array of the outstanding send_loads requests
        self._free = case._core.lib.fv_results_free

    def __del__(self):
        try:
            for r in self._pool:
                self._free(ctypes.byref(r))
            self._pool = []
        except Exception:
            pass

    def loads(self, nodes=None, increment=1, iteration=1, flow=None):
        """Loads on node set ``nodes`` ((n_nodes, 3) [m]; None = undeformed)
        from the server: a :class:`Results` (the same class as
        :func:`solve`'s, ``to_dict()`` the ``flexvlm solve --json``
        document). ``flow``: None (the case's flow) or a dict with
        alpha_deg, speed, density and mach replacing the whole flow.
        ``last_info`` then holds the reply's timing and solve path."""
        a, f = self._request_args(nodes, increment, iteration, flow)
        # a results struct of an earlier reply that is no longer referenced
        # is reused (the library refills its arrays): no allocation per reply
        r = self._pool.pop() if self._pool else _lib.fv_results()
        info = _lib.fvc_loads_info()
        err = _lib.fv_error()
        lib = self.client._lib
        rc = lib.fvc_request_loads(self.client._handle(), self.handle, increment, iteration, _ptr(a),
                                   0 if a is None else a.size, ctypes.byref(f) if f is not None else None,
                                   ctypes.byref(self.client.call), ctypes.byref(r), ctypes.byref(info),
                                   ctypes.byref(err))
        if rc:
            self._release(ctypes.byref(r))
            _raise(rc, err)
        self.last_info = info
        return Results(self.case, r, a, self._release)

    def send_loads(self, nodes=None, increment=1, iteration=1, flow=None):
        """Sends a loads request without waiting (fvc_send_loads) and
        returns its sequence number for :meth:`receive_loads`; arguments as
        :meth:`loads`. At most 16 outstanding (BadInput, FV_ERR_LIMIT);
        :meth:`loads` is refused while any is."""
        a, f = self._request_args(nodes, increment, iteration, flow)
        seq = ctypes.c_uint64()
        err = _lib.fv_error()
        rc = self.client._lib.fvc_send_loads(self.client._handle(), self.handle, increment, iteration, _ptr(a),
                                             0 if a is None else a.size,
                                             ctypes.byref(f) if f is not None else None, ctypes.byref(seq),
                                             ctypes.byref(err))
        if rc:
            _raise(rc, err)
        self._sent[seq.value] = a
        return seq.value

    def receive_loads(self, seq, timeout=30.0):
        """The reply to a request of :meth:`send_loads` (in any order),
        waiting up to timeout s (fvc_receive_loads): a :class:`Results`.
        :class:`Timeout` leaves the request outstanding."""
        if seq not in self._sent:
            raise BadInput("seq: %r is not an outstanding request of this case" % (seq,))
        r = self._pool.pop() if self._pool else _lib.fv_results()
        info = _lib.fvc_loads_info()
        err = _lib.fv_error()
        rc = self.client._lib.fvc_receive_loads(self.client._handle(), seq, float(timeout), ctypes.byref(r),
                                                ctypes.byref(info), ctypes.byref(err))
        if rc:
            self._release(ctypes.byref(r))
            if rc != 5 or "gone" in err.msg.decode(errors="replace"):
                self._sent.pop(seq, None)
            _raise(rc, err)
        self.last_info = info
        return Results(self.case, r, self._sent.pop(seq), self._release)

    def gaf(self, modes, k, semichord=None, mach=0.0, aero="strip", nodes=None):
        """Q(k) of the case's lattice from the server (fvc_request_gaf):
        arguments and result as :func:`flexvlm.gaf` (complex, (n_k,
        n_modes, n_modes)), and bit for bit its numbers. ``last_gaf_info``
        then holds the reply's fvc_gaf_info."""
        if not self._open:
            raise Error("case %s: closed" % self.name)
        a = _GafArgs(self.n_nodes, modes, k, 0.5 * self.c_ref if semichord is None else semichord, mach, aero,
                     nodes)
        info = _lib.fvc_gaf_info()
        err = _lib.fv_error()
        rc = self.client._lib.fvc_request_gaf(self.client._handle(), self.handle, a.aero.encode(), _ptr(a.nodes),
                                              0 if a.nodes is None else a.nodes.size, ctypes.byref(a.modes),
                                              ctypes.byref(a.gaf), ctypes.byref(self.client.call),
                                              ctypes.byref(info), ctypes.byref(err))
        if rc:
            _raise(rc, err)
        self.last_gaf_info = info
        return a.result()

    def outstanding(self):
        """Requests of this client sent and not yet received."""
        return self.client._lib.fvc_loads_outstanding(self.client._handle())

    def _request_args(self, nodes, increment, iteration, flow):
        """Checked node array (or None) and fvc_flow (or None)."""
        if not self._open:
            raise Error("case %s: closed" % self.name)
        a = None if nodes is None else _as_nodes(nodes, self.n_nodes)
        f = None
        if flow is not None:
            if not isinstance(flow, dict):
                raise BadInput("flow: a dict with alpha_deg, speed, density, mach expected")
            f = _lib.fvc_flow()
            for k in ("alpha_deg", "speed", "density", "mach"):
                if k not in flow:
                    raise BadInput("flow.%s: missing (the override replaces the whole flow)" % k)
                v = flow[k]
                if not isinstance(v, (int, float)) or not math.isfinite(v):
                    raise BadInput("flow.%s: not a finite number" % k)
                setattr(f, k, float(v))
            unknown = set(flow) - {"alpha_deg", "speed", "density", "mach"}
            if unknown:
                raise BadInput("flow.%s: unknown key" % sorted(unknown)[0])
        for k, v in (("increment", increment), ("iteration", iteration)):
            if not isinstance(v, int) or v < 0:
                raise BadInput("%s: an integer >= 0 expected" % k)
        return a, f

    def _release(self, ref):
        """A reply's results struct back to the pool (at most two kept)."""
        r = ref._obj
        if len(self._pool) < 2 and r.n_nodes == self.n_nodes:
            self._pool.append(r)
        else:
            self._free(ref)

    def close(self):
        """Closes the case on the server (fvc_close_case)."""
        if not self._open:
            return
        self._open = False
        if self in self.client._cases:
            self.client._cases.remove(self)
        if not self.client._h:
            return
        err = _lib.fv_error()
        rc = self.client._lib.fvc_close_case(self.client._h, self.handle, ctypes.byref(self.client.call),
                                             ctypes.byref(err))
        if rc:
            _raise(rc, err)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False
