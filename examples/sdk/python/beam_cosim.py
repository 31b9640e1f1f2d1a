#!/usr/bin/python3
"""Bring your own structural solver: a linear beam written in Python with
numpy, co-simulating with flexvlm-server through the flexvlm package.

The structure is a finite-element beam of its own (not flexvlm's built-in
nonlinear beam) along the wing's elastic axis: 2-node elements with
Euler-Bernoulli bending in both planes (EI_flap out of the wing plane,
EI_chord in it), Saint-Venant torsion (GJ) and extension (EA), section
properties from the case's structure.sections, the root clamped. Each
aerodynamic node is rigidly linked to the beam node of its spanwise station:
its force goes to that node with the moment of its arm, and it moves with
the node's displacement and rotation (u + theta x arm, the linear link).

The coupling is a fixed point on the aerodynamic nodes' displacements with
Aitken's dynamic relaxation (Irons-Tuck / Kuettler-Wall), written below.

    export CYCLONEDDS_URI=file://$PWD/deploy/dds/loopback.xml
    build/server/flexvlm-server &
    PYTHONPATH=build/sdk/python/stage FLEXVLM_LIBRARY_PATH=build/sdk \\
        /usr/bin/python3 examples/sdk/python/beam_cosim.py examples/goland.json

(installed: no PYTHONPATH / FLEXVLM_LIBRARY_PATH needed with the .deb).
"""

import argparse
import json
import sys

import numpy as np

import flexvlm


def _per_strip(value, key, strips_per_region):
    """A section value (one number, or one per region) for every strip."""
    if isinstance(value, (int, float)):
        return np.full(sum(strips_per_region), float(value))
    if isinstance(value, list) and len(value) == len(strips_per_region):
        return np.repeat(np.asarray(value, dtype=float), strips_per_region)
    raise flexvlm.BadInput("structure.%s: one number or one per region expected" % key)


class LinearBeam:
    """Clamped 3-D frame of 2-node elements (12 dof each), global axes.

    xyz: (n+1, 3) node positions, chord: (n, 3) chord direction of each
    element, EA, GJ, EI_flap, EI_chord: (n,) per element.
    """

    def __init__(self, xyz, chord, EA, GJ, EI_flap, EI_chord):
        n = len(xyz) - 1
        self.xyz = np.asarray(xyz, dtype=float)
        K = np.zeros((6 * (n + 1), 6 * (n + 1)))
        for e in range(n):
            d = self.xyz[e + 1] - self.xyz[e]
            L = np.linalg.norm(d)
            e1 = d / L
            e2 = chord[e] - (chord[e] @ e1) * e1  # chord made normal to the element
            e2 /= np.linalg.norm(e2)
            e3 = np.cross(e1, e2)
            R = np.array([e1, e2, e3])  # global -> local
            k = np.zeros((12, 12))
            # local dof per node: u1 u2 u3 t1 t2 t3
            a = EA[e] / L
            for i, j, s in ((0, 0, 1), (0, 6, -1), (6, 0, -1), (6, 6, 1)):
                k[i, j] += s * a
                k[i + 3, j + 3] += s * GJ[e] / L
            # bending: deflection w with slope w' = s t, (w, t) at dofs (iw, it)
            for EI, iw, it, s in ((EI_flap[e], 2, 4, -1.0), (EI_chord[e], 1, 5, 1.0)):
                kb = EI / L**3 * np.array([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L * L, -6 * L, 2 * L * L],
                                           [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L * L, -6 * L, 4 * L * L]])
                idx = [iw, it, iw + 6, it + 6]
                sg = np.array([1.0, s, 1.0, s])
                k[np.ix_(idx, idx)] += kb * np.outer(sg, sg)
            T = np.kron(np.eye(4), R)
            kg = T.T @ k @ T
            sl = slice(6 * e, 6 * e + 12)
            K[sl, sl] += kg
        self.K = K[6:, 6:]  # node 0 clamped
        self.n_nodes = n + 1

    def solve(self, force, moment):
        """Displacements (n+1, 3) and rotations (n+1, 3) under nodal forces
        and moments (n+1, 3) each."""
        f = np.hstack([force, moment]).ravel()[6:]
        q = np.linalg.solve(self.K, f)
        q = np.concatenate([np.zeros(6), q]).reshape(-1, 6)
        return q[:, :3], q[:, 3:]


class WingStructure:
    """The beam of a case along its elastic axis and the rigid link of the
    aerodynamic nodes to it (node (i, j) of the lattice to station i)."""

    def __init__(self, case):
        d = case.to_dict()
        st = d.get("structure")
        if not st or st.get("model") != "beam":
            raise flexvlm.BadInput("structure.model: \"beam\" expected (EA, GJ, EI_flap, EI_chord)")
        nb, npc = case.nb, case.npc
        x0 = case.nodes
        node = lambda i, j: i + j * (nb + 1)
        le = x0[[node(i, 0) for i in range(nb + 1)]]
        te = x0[[node(i, npc) for i in range(nb + 1)]]
        if case.ea_row >= 0:  # a node row on the elastic axis
            axis = x0[[node(i, case.ea_row) for i in range(nb + 1)]]
        else:
            axis = le + st.get("axis_chord_fraction", 0.5) * (te - le)
        strips = [r["n_span"] for r in d["wing"]["regions"]]
        props = [_per_strip(st[k], k, strips) for k in ("EA", "GJ", "EI_flap", "EI_chord")]
        chord = 0.5 * ((te - le)[:-1] + (te - le)[1:])
        self.beam = LinearBeam(axis, chord, *props)
        self.station = np.arange(case.n_nodes) % (nb + 1)  # beam node of every aerodynamic node
        self.arm = x0 - axis[self.station]
        self.axis = axis
        self.n = nb + 1

    def deflect(self, node_force):
        """Aerodynamic forces (n_nodes, 3) in, displacements of the
        aerodynamic nodes (n_nodes, 3) and of the beam nodes out."""
        F = np.zeros((self.n, 3))
        M = np.zeros((self.n, 3))
        np.add.at(F, self.station, node_force)
        np.add.at(M, self.station, np.cross(self.arm, node_force))
        u, th = self.beam.solve(F, M)
        return u[self.station] + np.cross(th[self.station], self.arm), u


def cosimulate(case, handle, client=None, tol=1e-9, max_iter=100, omega0=0.5, log=print):
    """Fixed point x = S(x) on the aerodynamic nodes' displacements with
    Aitken relaxation; the loads come from the server (handle.loads)."""
    wing = WingStructure(case)
    x0 = handle.nodes
    x = np.zeros_like(x0)
    r_prev, omega = None, omega0
    rigid = handle.loads(x0, increment=0, iteration=0)
    history = []
    for it in range(1, max_iter + 1):
        res = handle.loads(x0 + x, increment=1, iteration=it)
        sx, u_beam = wing.deflect(res.node_force)
        r = (sx - x).ravel()
        norm = np.linalg.norm(r)
        scale = max(np.linalg.norm(sx), 1e-300)
        history.append({"iteration": it, "residual": norm, "CL": res.CL, "tip_dz": u_beam[-1, 2], "omega": omega})
        log("it %3d  residual %.3e m  CL %.6f  tip dz %+.6f m  omega %.3f" % (it, norm, res.CL, u_beam[-1, 2], omega))
        if client is not None:
            client.publish_iteration(handle, 1, it, CL=res.CL, CDi=res.CDi, residual=norm,
                                     tip_deflection=u_beam[-1, 2], converged=norm <= tol * scale,
                                     strip_y=res.strip_y, strip_load=res.strip_load)
        if norm <= tol * scale:
            return {"converged": True, "iterations": it, "CL": res.CL, "CL_rigid": rigid.CL,
                    "tip_displacement": u_beam[-1].tolist(), "beam_displacement": u_beam.tolist(),
                    "node_force": res.node_force.tolist(), "nodes": (x0 + x).tolist(), "history": history}
        if r_prev is not None:  # Aitken: omega_k = -omega_{k-1} r_{k-1}.(r_k - r_{k-1}) / |r_k - r_{k-1}|^2
            dr = r - r_prev
            omega = -omega * (r_prev @ dr) / (dr @ dr)
        x = x + omega * r.reshape(x.shape)
        r_prev = r
    raise flexvlm.ConvergenceError("coupling: not converged in %d iterations (residual %.3e m)" % (max_iter, norm),
                                   7)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", help="case JSON with a beam structure (e.g. examples/goland.json)")
    p.add_argument("--server", help="server id of the pool (default: FLEXVLM_SERVER or the least loaded)")
    p.add_argument("--json", help="write the result here")
    p.add_argument("--tol", type=float, default=1e-9, help="relative residual (default 1e-9)")
    p.add_argument("--max-iter", type=int, default=100)
    a = p.parse_args(argv)
    try:
        case = flexvlm.Case.from_file(a.case)
        with flexvlm.Client(name="python-beam", server=a.server) as c:
            with c.open_case(case) as h:
                out = cosimulate(case, h, client=c, tol=a.tol, max_iter=a.max_iter)
    except flexvlm.Error as e:
        print("beam_cosim: %s" % e, file=sys.stderr)
        return 2 if isinstance(e, flexvlm.BadInput) else 1
    print("converged in %d iterations: CL %.6f (rigid %.6f), tip displacement [%+.6f %+.6f %+.6f] m"
          % (out["iterations"], out["CL"], out["CL_rigid"], *out["tip_displacement"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
