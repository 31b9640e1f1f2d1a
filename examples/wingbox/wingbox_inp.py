#!/usr/bin/python3
"""Writes a CalculiX model (.inp, no *STEP) of a rectangular wing box sized
to carry the section properties of a beam: by default the Goland wing of
examples/goland.json (Goland 1945; the common benchmark values: semi-span
6.096 m, chord 1.8288 m, EI = 9.7734e6 N m^2, GJ = 0.98768e6 N m^2,
m = 35.7187 kg/m, elastic axis at 33 % chord, centre of mass at 43 %).

The box: upper and lower skins (thickness ts), front and rear spars (tw),
ribs every --rib-every span elements and at the tip (tr), all S4 shells on
their mid-surfaces, root section clamped. The thicknesses solve the
thin-walled formulas

    EI = E sum t z^2 ds = E (ts b h^2 / 2 + tw h^3 / 6)
    GJ = 4 A^2 G / sum(ds / t) + G sum(t^3 ds) / 3
       = 4 (b h)^2 G / (2 b / ts + 2 h / tw) + G (2 b ts^3 + 2 h tw^3) / 3

(b box width, h box depth, both between mid-surfaces). Eliminating ts gives
a quadratic in tw with two roots (the walls' own torsion, the second term, is printed: 13 % of GJ
with the default box's 3 cm spars): one where the skins carry the bending
(thin spar webs: in bending their shear flexibility is about
3 (EI/GJ) (b/L)^2 of the bending deflection, 17 % for the Goland wing) and
one where the spars carry it (thick webs, thin skins: 0.1 %). The default
is the second (--bending spars).

The box is symmetric about its centre, which is therefore its shear centre:
it sits on the elastic axis. The wing's mass (mass per length and centre of
mass) is non-structural *MASS on the spar web nodes, split between the
spars by the lever rule; the shells carry stiffness only unless --density
is given (then their mass counts and the rest is non-structural). The
torsional inertia follows from where the masses sit (printed; the box's
own, not the beam case's).

Sets: NALL, EALL (shells and masses), ROOT (clamped), TIP (every node of
the tip section, tip rib included), UPPER (upper-skin nodes), WETTED (upper
skin nodes on a spar or a rib: where a rib or a spar carries the load into
the box; the skin between them is a shear panel, not a pressure panel),
SPARF, SPARR (web nodes), SKINU, SKINL, SPARFE, SPARRE, RIBS (elements).

Standard library only; run with Debian's /usr/bin/python3.
"""
import argparse
import json
import math
import sys


def box_GJ(G, b, h, ts, tw):
    """Bredt's closed cell plus the walls' own Saint-Venant torsion (open
    strips, G t^3 ds / 3): with spars a few centimetres thick the second
    term is a large part of the total and cannot be left out."""
    return 4.0 * (b * h) ** 2 * G / (2.0 * b / ts + 2.0 * h / tw) + G * (2.0 * b * ts ** 3 + 2.0 * h * tw ** 3) / 3.0


def solve_thicknesses(EI, GJ, E, G, b, h, bending):
    """(ts, tw) meeting EI and GJ by the thin-walled formulas."""
    # EI fixes ts as a linear function of tw; GJ(tw) - GJ then has (at most)
    # two roots on 0 < tw < tw_max (where ts reaches 0): found by a scan and
    # bisection, the larger for --bending spars, the smaller for skins
    def ts_of(tw):
        return 2.0 * (EI / E - tw * h ** 3 / 6.0) / (b * h * h)
    tw_max = 6.0 * EI / (E * h ** 3)
    f = lambda tw: box_GJ(G, b, h, ts_of(tw), tw) - GJ
    n = 4000
    grid = [tw_max * (1e-7 ** (1.0 - i / n)) for i in range(n)] + [tw_max * (1.0 - 1e-12)]
    roots = []
    for lo, hi in zip(grid[:-1], grid[1:]):
        if (f(lo) > 0.0) != (f(hi) > 0.0):
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if (f(mid) > 0.0) == (f(lo) > 0.0):
                    lo = mid
                else:
                    hi = mid
            roots.append(0.5 * (lo + hi))
    if not roots:
        raise ValueError("no thicknesses give EI = %g and GJ = %g with b = %g m, h = %g m: "
                         "make the box deeper or narrower" % (EI, GJ, b, h))
    tw = roots[-1] if bending == "spars" else roots[0]
    return ts_of(tw), tw


def section_properties(E, G, b, h, ts, tw):
    A = b * h
    EI = E * (ts * b * h * h / 2.0 + tw * h ** 3 / 6.0)
    GJ = box_GJ(G, b, h, ts, tw)
    # warping of the free section (Saint-Venant): omega is linear along each
    # wall, 0 at mid-wall, omega_c at the corners; Gamma = int omega^2 t ds
    psi = A / (b / ts + h / tw)
    omega_c = 0.5 * b * (0.5 * h - psi / ts)
    Gamma = 2.0 / 3.0 * omega_c ** 2 * (ts * b + tw * h)
    EI_chord = E * (tw * h * b * b / 2.0 + ts * b ** 3 / 6.0)
    return {"EI_flap": EI, "GJ": GJ, "GJ_open": G * (2.0 * b * ts ** 3 + 2.0 * h * tw ** 3) / 3.0, "EI_chord": EI_chord, "EA": E * 2.0 * (ts * b + tw * h),
            "warping_constant": Gamma, "polar_Ip": 2.0 * ts * b * (h / 2) ** 2 + 2.0 * tw * h * (b / 2) ** 2}


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("-o", "--output", required=True, help=".inp to write")
    p.add_argument("--props", help="also write the achieved properties as JSON here")
    p.add_argument("--n-span", type=int, default=24, help="span elements (24)")
    p.add_argument("--n-chord", type=int, default=6, help="elements across each skin (6)")
    p.add_argument("--n-height", type=int, default=2, help="elements across each spar (2)")
    p.add_argument("--rib-every", type=int, default=2, help="a rib every N span elements (2); 0: tip rib only")
    p.add_argument("--span", type=float, default=6.096)
    p.add_argument("--chord", type=float, default=1.8288)
    p.add_argument("--elastic-axis", type=float, default=0.33, help="chord fraction (0.33)")
    p.add_argument("--cg", type=float, default=0.43, help="centre of mass, chord fraction (0.43)")
    p.add_argument("--width", type=float, default=0.26, help="box width, chord fraction (0.26: spars at 20 and 46 %%)")
    p.add_argument("--inertia", type=float,
                   help="torsional inertia about the elastic axis [kg m]: sets --width so that the web "
                   "masses give it (with --density 0; the Goland beam's is 8.6429)")
    p.add_argument("--depth", type=float, default=0.30, help="box depth between skin mid-surfaces [m] (0.30)")
    p.add_argument("--EI", type=float, default=9.7734e6, help="flap bending stiffness [N m^2]")
    p.add_argument("--GJ", type=float, default=0.98768e6, help="torsional stiffness [N m^2]")
    p.add_argument("--mass", type=float, default=35.7187, help="mass per length [kg/m]")
    p.add_argument("--E", type=float, default=70e9, help="Young's modulus [Pa] (aluminium)")
    p.add_argument("--nu", type=float, default=0.33)
    p.add_argument("--density", type=float, default=0.0, help="shell density [kg/m^3] (0: massless shells)")
    p.add_argument("--rib-thickness", type=float, default=0.002,
                   help="[m] (0.002: a rib resists the warping of the section out of its plane, so "
                   "thick ribs stiffen the box in torsion: 10 mm ones by 5 %%)")
    p.add_argument("--bending", choices=["spars", "skins"], default="spars",
                   help="which walls carry the bending (see the module text)")
    a = p.parse_args(argv)
    for name in ("n_span", "n_chord", "n_height"):
        if getattr(a, name) < 1:
            p.error("--%s: must be >= 1" % name.replace("_", "-"))
    if a.rib_every < 0:
        p.error("--rib-every: must be >= 0")
    for name in ("span", "chord", "width", "depth", "EI", "GJ", "mass", "E", "rib_thickness"):
        if not getattr(a, name) > 0.0:
            p.error("--%s: must be > 0" % name.replace("_", "-"))
    if not -1.0 < a.nu < 0.5:
        p.error("--nu: must be in (-1, 0.5)")
    if a.density < 0.0:
        p.error("--density: must be >= 0")

    G = a.E / (2.0 * (1.0 + a.nu))
    if a.inertia is not None:
        # I = m (b^2 / 4 + <z^2>), <z^2> the mean z^2 of one web's nodes
        # (trapezoidal weights over the depth, as the masses are spread)
        if a.density != 0.0:
            p.error("--inertia: only with --density 0 (the shells' own inertia would depend on the width)")
        zz = sum((0.5 if l in (0, a.n_height) else 1.0) / a.n_height * (-0.5 * a.depth + a.depth * l / a.n_height) ** 2
                 for l in range(a.n_height + 1))
        if not a.inertia > a.mass * zz:
            p.error("--inertia: must be > %g kg m (the masses' own depth)" % (a.mass * zz))
        a.width = 2.0 * math.sqrt(a.inertia / a.mass - zz) / a.chord
    b, h, L = a.width * a.chord, a.depth, a.span
    x_ea, x_cg = a.elastic_axis * a.chord, a.cg * a.chord
    xf, xr = x_ea - b / 2, x_ea + b / 2
    if not xf <= x_cg <= xr:
        p.error("--cg: the centre of mass (x = %g m) must lie between the spars (%g .. %g m)" % (x_cg, xf, xr))
    try:
        ts, tw = solve_thicknesses(a.EI, a.GJ, a.E, G, b, h, a.bending)
    except ValueError as e:
        p.error(str(e))
    sp = section_properties(a.E, G, b, h, ts, tw)

    nc, nh, ns = a.n_chord, a.n_height, a.n_span
    # ring of one station: upper skin front -> rear, rear spar top -> bottom,
    # lower skin rear -> front, front spar bottom -> top (k = 0 front top)
    ring = []
    for i in range(nc):
        ring.append((xf + b * i / nc, 0.5 * h))
    for i in range(nh):
        ring.append((xr, 0.5 * h - h * i / nh))
    for i in range(nc):
        ring.append((xr - b * i / nc, -0.5 * h))
    for i in range(nh):
        ring.append((xf, -0.5 * h + h * i / nh))
    nr = len(ring)

    def rid(j, k):
        return j * nr + (k % nr) + 1

    nodes = [(x, L * j / ns, z) for j in range(ns + 1) for (x, z) in ring]
    rib_stations = sorted(set([j for j in range(1, ns + 1) if a.rib_every and j % a.rib_every == 0] + [ns]))

    # rib grid (i across, l up): boundary nodes are ring nodes, interior new
    def ring_index(i, l):
        if l == nh:
            return i if i < nc else nc
        if i == nc:
            return nc + (nh - l)
        if l == 0:
            return nc + nh + (nc - i)
        return (2 * nc + nh + l) % nr   # i == 0, front spar
    rib_node = {}
    for j in rib_stations:
        for i in range(1, nc):
            for l in range(1, nh):
                nodes.append((xf + b * i / nc, L * j / ns, -0.5 * h + h * l / nh))
                rib_node[(j, i, l)] = len(nodes)

    def grid(j, i, l):
        if 0 < i < nc and 0 < l < nh:
            return rib_node[(j, i, l)]
        return rid(j, ring_index(i, l))

    sets = {"SKINU": [], "SPARR": [], "SKINL": [], "SPARF": [], "RIBS": []}
    elems = []
    part_of = ["SKINU"] * nc + ["SPARR"] * nh + ["SKINL"] * nc + ["SPARF"] * nh
    for j in range(ns):
        for k in range(nr):   # normal (P2 - P1) x (P4 - P1) points out of the box
            elems.append((rid(j, k), rid(j, k + 1), rid(j + 1, k + 1), rid(j + 1, k)))
            sets[part_of[k]].append(len(elems))
    for j in rib_stations:
        for i in range(nc):
            for l in range(nh):
                elems.append((grid(j, i, l), grid(j, i + 1, l), grid(j, i + 1, l + 1), grid(j, i, l + 1)))
                sets["RIBS"].append(len(elems))

    # non-structural mass on the web nodes: lever rule between the spars
    Aw = 2.0 * (ts * b + tw * h)   # wall area per length (ribs left out)
    m_shell, xm_shell = a.density * Aw, x_ea   # the walls are symmetric about the box centre
    m_ns = a.mass - m_shell
    if m_ns < 0.0:
        p.error("--density: the shells alone weigh %g kg/m > --mass %g" % (m_shell, a.mass))
    m_r = (a.mass * x_cg - m_shell * xm_shell - m_ns * xf) / b
    m_f = m_ns - m_r
    node_mass = {}
    for j in range(ns + 1):
        wy = (0.5 if j in (0, ns) else 1.0) * L / ns
        for k in range(nr):
            x, z = ring[k]
            if k == 0 or k == nc or (nc <= k <= nc + nh) or k >= 2 * nc + nh:
                on_front = (k == 0 or k >= 2 * nc + nh)
                corner = k in (0, nc, nc + nh, 2 * nc + nh)
                wz = (0.5 if corner else 1.0) / nh
                node_mass[rid(j, k)] = (m_f if on_front else m_r) * wy * wz
    # achieved mass properties per length (interior stations)
    mm = sum(v for (n, v) in node_mass.items() if nodes[n - 1][1] == L / ns)
    scale = 1.0 / (L / ns)
    m_tot = (mm * scale) + m_shell
    sx = sum(v * nodes[n - 1][0] for (n, v) in node_mass.items() if nodes[n - 1][1] == L / ns) * scale
    cg = (sx + m_shell * xm_shell) / m_tot
    I_ea = scale * sum(v * ((nodes[n - 1][0] - x_ea) ** 2 + nodes[n - 1][2] ** 2)
                       for (n, v) in node_mass.items() if nodes[n - 1][1] == L / ns)
    I_ea += a.density * (2 * ts * b * ((b * b) / 12 + (h / 2) ** 2) + 2 * tw * h * ((b / 2) ** 2 + h * h / 12))
    flap_rot = scale * sum(v * nodes[n - 1][2] ** 2 for (n, v) in node_mass.items() if nodes[n - 1][1] == L / ns)
    flap_rot += a.density * (2 * ts * b * (h / 2) ** 2 + 2 * tw * h ** 3 / 12)
    chord_rot = scale * sum(v * (nodes[n - 1][0] - cg) ** 2 for (n, v) in node_mass.items()
                            if nodes[n - 1][1] == L / ns)
    chord_rot += a.density * (2 * ts * b ** 3 / 12 + 2 * tw * h * (b / 2) ** 2) + m_shell * (x_ea - cg) ** 2

    upper = [rid(j, k) for j in range(ns + 1) for k in range(nc + 1)]
    wetted = [rid(j, k) for j in range(ns + 1) for k in range(nc + 1)
              if k in (0, nc) or j in rib_stations or j == 0]
    tip = [rid(ns, k) for k in range(nr)] + sorted(v for (key, v) in rib_node.items() if key[0] == ns)
    sparf = [rid(j, k) for j in range(ns + 1) for k in [0] + list(range(2 * nc + nh, nr))]
    sparr = [rid(j, k) for j in range(ns + 1) for k in range(nc, nc + nh + 1)]

    out = []
    w = out.append
    opts = [v for i, v in enumerate(argv) if v not in ("-o", "--output", "--props") and
            (i == 0 or argv[i - 1] not in ("-o", "--output", "--props")) and
            not v.startswith(("--output=", "--props="))]
    w("** Wing box written by examples/wingbox/wingbox_inp.py %s" % (" ".join(opts) or "(default options)"))
    w("** b = %.6g m, h = %.6g m, spars at x = %.6g and %.6g m, E = %.6g Pa, nu = %.4g"
      % (b, h, xf, xr, a.E, a.nu))
    w("** skins ts = %.6e m, spars tw = %.6e m, ribs tr = %.6g m" % (ts, tw, a.rib_thickness))
    w("** thin-walled EI_flap = %.6e N m^2, GJ = %.6e N m^2" % (sp["EI_flap"], sp["GJ"]))
    w("*NODE, NSET=NALL")
    for n, (x, y, z) in enumerate(nodes, 1):
        w("%d, %.9g, %.9g, %.9g" % (n, x, y, z))
    for name in ("SKINU", "SKINL", "SPARF", "SPARR", "RIBS"):
        w("*ELEMENT, TYPE=S4, ELSET=%s" % name)
        for e in sets[name]:
            w("%d, %d, %d, %d, %d" % ((e,) + elems[e - 1]))
    # one mass elset per distinct value (ccx: one *MASS card per elset)
    groups = {}
    for n in sorted(node_mass):
        groups.setdefault("%.9e" % node_mass[n], []).append(n)
    eid = len(elems)
    mass_sets = []
    for gi, (val, ns_) in enumerate(sorted(groups.items())):
        name = "MASS%d" % (gi + 1)
        w("*ELEMENT, TYPE=MASS, ELSET=%s" % name)
        for n in ns_:
            eid += 1
            w("%d, %d" % (eid, n))
        mass_sets.append((name, val))

    def nset(name, ids, kind="NSET"):
        w("*%s, %s=%s" % (kind, kind, name))
        ids = list(ids)
        for i in range(0, len(ids), 16):
            w(", ".join(str(v) for v in ids[i:i + 16]))
    nset("ROOT", [rid(0, k) for k in range(nr)])
    nset("TIP", tip)
    nset("UPPER", upper)
    nset("WETTED", wetted)
    nset("SPARF", sparf)
    nset("SPARR", sparr)
    w("*ELSET, ELSET=EALL")
    w(", ".join(["SKINU", "SKINL", "SPARF", "SPARR", "RIBS"] + [s for s, _ in mass_sets]))
    w("*MATERIAL, NAME=BOX")
    w("*ELASTIC")
    w("%.9g, %.9g" % (a.E, a.nu))
    if a.density > 0.0:
        w("*DENSITY")
        w("%.9g" % a.density)
    for name, t in (("SKINU", ts), ("SKINL", ts), ("SPARF", tw), ("SPARR", tw), ("RIBS", a.rib_thickness)):
        w("*SHELL SECTION, ELSET=%s, MATERIAL=BOX" % name)
        w("%.9e" % t)
    for name, val in mass_sets:
        w("*MASS, ELSET=%s" % name)
        w(val)
    w("*BOUNDARY")
    w("ROOT, 1, 6")
    with open(a.output, "w") as f:
        f.write("\n".join(out) + "\n")

    props = {
        "span": L, "chord": a.chord, "x_elastic_axis": x_ea, "x_front_spar": xf, "x_rear_spar": xr,
        "width": b, "depth": h, "E": a.E, "nu": a.nu, "G": G,
        "skin_thickness": ts, "spar_thickness": tw, "rib_thickness": a.rib_thickness,
        "EI_flap": sp["EI_flap"], "GJ": sp["GJ"], "EI_chord": sp["EI_chord"], "EA": sp["EA"],
        "warping_constant": sp["warping_constant"], "GJ_open": sp["GJ_open"], "polar_Ip": sp["polar_Ip"],
        "web_shear_stiffness": G * 2.0 * tw * h,
        "mass_per_length": m_tot, "x_mass_centre": cg, "mass_offset": cg - x_ea,
        "torsional_inertia": I_ea, "flap_rotary_inertia": flap_rot, "chord_rotary_inertia": chord_rot,
        "n_nodes": len(nodes), "n_shells": len(elems), "n_span": ns, "n_chord": nc, "n_height": nh,
        "rib_stations": rib_stations, "nodes_tip": len(tip), "nodes_wetted": len(wetted),
    }
    if a.props:
        with open(a.props, "w") as f:
            json.dump(props, f, indent=1)
            f.write("\n")
    print("wing box %s: %d nodes, %d shells, %d ribs" % (a.output, len(nodes), len(elems), len(rib_stations)))
    print("  spars at x = %.4f and %.4f m (b = %.4f m), depth h = %.4f m" % (xf, xr, b, h))
    print("  skins ts = %.4f mm, spars tw = %.4f mm, ribs %.4f mm (E = %.4g Pa, nu = %.3g)"
          % (ts * 1e3, tw * 1e3, a.rib_thickness * 1e3, a.E, a.nu))
    print("  EI_flap = %.6e N m^2 (asked %.6e), GJ = %.6e N m^2 (asked %.6e)" % (sp["EI_flap"], a.EI, sp["GJ"], a.GJ))
    print("  of GJ the walls' own torsion G sum(t^3 ds)/3 is %.1f %%; EI_chord = %.4e N m^2, warping constant %.4e m^6"
          % (100.0 * sp["GJ_open"] / sp["GJ"], sp["EI_chord"], sp["warping_constant"]))
    print("  mass %.6g kg/m (asked %.6g), centre of mass x = %.6g m (asked %.6g), torsional inertia %.6g kg m"
          % (m_tot, a.mass, cg, x_cg, I_ea))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
