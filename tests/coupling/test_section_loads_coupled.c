/* Section loads of a coupled run (AE-249/B, beam, own weight, point mass,
 * plus a point load added here) against the beam's own internal forces:
 * - equilibrium: after the run the beam is solved once more with the final
 *   aerodynamic loads; the section loads summed (fv_section_stations) from
 *   the loads the beam balances (its nodal loads, weight and point loads
 *   included, on its deformed shape) equal the internal forces of its
 *   elements at every station node (fv_beam_internal_forces) to the beam's
 *   equilibrium residual (Newton at its round-off floor: 5e-8 of the root
 *   values), in body and local axes;
 * - the reported totals (panel forces + weight + point loads) at the root
 *   equal the clamp's resultant (to the coupling tolerance: the panel forces
 *   are those of the last aerodynamic solve), at the interior stations they
 *   lie inside the jump of the beam's shear at the node, and rigid minus aerodynamic
 *   at the root is the weight nz g (m L + point mass) minus the point load;
 * - the point load alone gives P times its arm inboard of it, 0 outboard
 *   (hand values, undeformed wing);
 * - the CalculiX shell model's weight taken from the case: root shear and
 *   bending of the plate plus the tip mass against the hand values. */
#include "fvtest.h"
#include "flexvlm/beam.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LOAD_STATION 10
static const double P_LOAD[3] = {0.0, 0.0, -0.4}; /* N, down */
static const double LOAD_AFT = 0.02;                /* m aft of the reference point */

static double norm3(const double *a) { return sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

static void add_point_load(fv_case *c, const fv_mesh *m, const double ref[3])
{
    (void)m;
    c->structure.point_loads = calloc(1, sizeof *c->structure.point_loads);
    c->structure.n_point_loads = 1;
    fv_point_load *p = &c->structure.point_loads[0];
    memcpy(p->position, ref, sizeof p->position);
    p->position[0] += LOAD_AFT;
    memcpy(p->force, P_LOAD, sizeof p->force);
}

/* The shell model's loads from the case (no structural solver needed): the
 * plate's weight rho t c b g plus the point mass at the tip, and a point
 * load, as section items; their root resultant against the hand values. */
static void shell_items(void)
{
    fv_case c;
    fv_mesh m;
    fv_error e = {0, ""};
    FVT_CHECK(fvt_case_mesh("examples/ae249_flexible_ccx.json", &c, &m) == 0);
    const fv_region *g = &c.regions[0];
    double area = (g->root_te[0] - g->root_le[0]) * (g->tip_le[1] - g->root_le[1]);
    double w = c.structure.gravity * (c.structure.sections[0].density * c.structure.sections[0].thickness * area +
                                      c.structure.point_masses[0].mass);
    int n = 0;
    FVT_CHECK(fv_section_structure_items(&c, &m, NULL, 1.0, 1.0, NULL, 0, &n, &e) == FV_OK);
    FVT_CHECK(n == m.n_panels + 1);
    fv_section_item *it = calloc((size_t)n, sizeof *it);
    fv_section_station *st = calloc((size_t)m.nb + 1, sizeof *st);
    FVT_CHECK(fv_section_structure_items(&c, &m, NULL, 1.0, 1.0, it, n, &n, &e) == FV_OK);
    FVT_CHECK(fv_section_stations(&m, NULL, 0.5, it, n, st, &e) == FV_OK);
    /* uniform plate from the root to y = b plus the mass at the tip node: M = -(w_plate b / 2 + m g b) */
    double b = g->tip_le[1], wp = w - c.structure.gravity * c.structure.point_masses[0].mass;
    double M = -(0.5 * wp * b + c.structure.gravity * c.structure.point_masses[0].mass * b);
    printf("shell model weight from the case: root shear %.12g N (rho t S g + m g = %.12g), bending %.12g N m "
           "(%.12g), tip shear %.6g N (the tip mass)\n", st[0].force[2], -w, st[0].moment[0], M, st[m.nb].force[2]);
    FVT_REL(st[0].force[2], -w, 1e-12);
    FVT_REL(st[0].moment[0], M, 1e-12);
    FVT_REL(st[m.nb].force[2], -c.structure.gravity * c.structure.point_masses[0].mass, 1e-12);
    free(it);
    free(st);
    fv_mesh_free(&m);
    fv_case_free(&c);
}

int main(void)
{
    shell_items();
    fv_case c;
    fv_mesh m;
    fv_error e = {0, ""};
    FVT_CHECK(fvt_case_mesh("examples/ae249_flexible.json", &c, &m) == 0);
    c.coupling.tolerance = 1e-9;
    const int nb = m.nb, ns = nb + 1;
    double f = fv_section_axis_fraction(&c);
    fv_section_station *st0 = calloc((size_t)ns, sizeof *st0);
    FVT_CHECK(fv_section_stations(&m, NULL, f, NULL, 0, st0, &e) == FV_OK);
    add_point_load(&c, &m, st0[LOAD_STATION].point);

    fv_solver *s = NULL;
    fv_structure_solver str;
    memset(&str, 0, sizeof str);
    fv_coupled_result r;
    FVT_CHECK(fv_solver_create(&c, &m, &s, &e) == FV_OK);
    FVT_CHECK(fv_beam_structure_create(&c, &m, NULL, &str, &e) == FV_OK);
    int rc = fv_coupled_run(&c, &m, fv_aero_solver_fn, s, &str, NULL, &r, &e);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        fprintf(stderr, "%s\n", e.msg);
        return fvt_finish("coupling_section_loads");
    }
    FVT_CHECK(r.has_struct_items);
    fv_beam *b = fv_beam_structure_beam(&str);
    int nbn = fv_beam_n_nodes(b);

    /* (1) equilibrium with the beam: solve once more with the final loads */
    double *xyz2 = malloc(sizeof(double) * 3 * (size_t)m.n_nodes);
    fv_struct_loads L = {.n_nodes = m.n_nodes, .n_panels = m.n_panels, .xyz = r.xyz,
                         .node_force = r.results.node_force, .panel_dp = r.results.panel_dp, .ramp = 1.0};
    /* Newton to its round-off floor (the coupling needed only 1e-9 of the load scale) */
    fv_beam_options bo;
    fv_beam_options_default(&bo);
    bo.tolerance = 1e-13;
    bo.increment_tolerance = 1e-15;
    FVT_CHECK(fv_beam_set_options(b, &bo, &e) == FV_OK);
    FVT_CHECK(str.solve(str.ctx, &L, xyz2, &e) == FV_OK);
    printf("beam re-solved with the final loads: residual %.2e N\n", fv_beam_last_report(b)->residual);
    double *F = malloc(sizeof(double) * 3 * (size_t)nbn), *M = malloc(sizeof(double) * 3 * (size_t)nbn);
    double *Fi = malloc(sizeof(double) * 3 * (size_t)nbn), *Mi = malloc(sizeof(double) * 3 * (size_t)nbn);
    FVT_CHECK(fv_beam_structure_nodal_loads(&str, &L, F, M, &e) == FV_OK);
    FVT_CHECK(fv_beam_internal_forces(b, Fi, Mi, &e) == FV_OK);
    fv_section_item *it = calloc((size_t)nbn, sizeof *it);
    int refine = fv_beam_structure_station_node(&str, 1);
    for (int k = 0; k < nbn; k++) {
        double u[3];
        fv_beam_node_position(b, k, it[k].point);
        fv_beam_node_displacement(b, k, u);
        for (int d = 0; d < 3; d++) {
            it[k].point[d] += u[d];
            it[k].force[d] = F[3 * k + d];
            it[k].moment[d] = M[3 * k + d];
        }
        it[k].station = (double)k / refine;
    }
    fv_section_station *sn = calloc((size_t)ns, sizeof *sn);
    FVT_CHECK(fv_section_stations(&m, xyz2, f, it, nbn, sn, &e) == FV_OK);
    double Fs = norm3(sn[0].force), Ms = norm3(sn[0].moment), worst_f = 0.0, worst_m = 0.0, worst_l = 0.0;
    for (int i = 0; i <= nb; i++) {
        int k = fv_beam_structure_station_node(&str, i);
        double dF[3], dM[3];
        for (int d = 0; d < 3; d++) {
            dF[d] = sn[i].force[d] - Fi[3 * k + d];
            dM[d] = sn[i].moment[d] - Mi[3 * k + d];
        }
        worst_f = fmax(worst_f, norm3(dF) / Fs);
        worst_m = fmax(worst_m, norm3(dM) / Ms);
        /* local components of the beam's internal force */
        const double *t = sn[i].axis, *cn = sn[i].chord, *n = sn[i].normal, *fb = &Fi[3 * k], *mb = &Mi[3 * k];
        double ls = fb[0] * n[0] + fb[1] * n[1] + fb[2] * n[2], lb = mb[0] * cn[0] + mb[1] * cn[1] + mb[2] * cn[2];
        double lt = mb[0] * t[0] + mb[1] * t[1] + mb[2] * t[2];
        worst_l = fmax(worst_l, fmax(fabs(sn[i].shear - ls) / Fs, fmax(fabs(sn[i].bending - lb), fabs(sn[i].torque - lt)) / Ms));
    }
    printf("equilibrium: section loads of the beam's nodal loads vs its element internal forces at %d stations: "
           "force %.2e, moment %.2e, local components %.2e (relative to the root |F| %.6g N, |M| %.6g N m)\n",
           ns, worst_f, worst_m, worst_l, Fs, Ms);
    /* to the equilibrium residual: the difference at a station is the sum
     * of the nodal residuals outboard of it (Newton stops at its round-off
     * floor 4 eps EA/l |u|, here ~3e-8 N per node) */
    double res = fv_beam_last_report(b)->residual, bound = 2.0 * nbn * res;
    printf("  bound from the residual: force %.2e, moment %.2e relative\n", bound / Fs, bound * (1.0 + 0.5 * c.b_ref) / Ms);
    FVT_CHECK(worst_f * Fs <= bound && worst_m * Ms <= bound * (1.0 + 0.5 * c.b_ref));
    FVT_CHECK(worst_f < 1e-7 && worst_m < 1e-7 && worst_l < 1e-7);

    /* (2) the reported totals at the root: the clamp's resultant */
    fv_section_station *a = calloc(4 * (size_t)ns, sizeof *a), *t = a + ns, *ar = a + 2 * ns, *tr = a + 3 * ns;
    int has = 0;
    FVT_CHECK(fv_coupled_section_loads(&c, &m, &r, 0, a, t, &has, &e) == FV_OK && has);
    FVT_CHECK(fv_coupled_section_loads(&c, &m, &r, 1, ar, tr, &has, &e) == FV_OK && has);
    double dF[3], dM[3];
    for (int d = 0; d < 3; d++) {
        dF[d] = t[0].force[d] - Fi[d];
        dM[d] = t[0].moment[d] - Mi[d];
    }
    printf("root totals: shear %.9g N, bending %.9g N m, torque %.9g N m; beam clamp %.9g, %.9g, %.9g "
           "(differences %.2e, %.2e relative)\n", t[0].force[2], t[0].moment[0], t[0].moment[1], Fi[2], Mi[0], Mi[1],
           norm3(dF) / Fs, norm3(dM) / Ms);
    FVT_CHECK(norm3(dF) / Fs < 1e-6 && norm3(dM) / Ms < 1e-6);
    /* inside the beam's jump at every interior node line: the beam's shear
     * just inboard (nodes >= k) and just outboard (nodes > k) of station
     * node k bracket the reported total, which counts strip i whole */
    int inside = 1;
    double widest = 0.0;
    for (int i = 1; i < nb; i++) {
        int k = fv_beam_structure_station_node(&str, i);
        double lo = fmin(Fi[3 * k + 2], Fi[3 * (k + 1) + 2]), hi = fmax(Fi[3 * k + 2], Fi[3 * (k + 1) + 2]);
        int in = t[i].force[2] >= lo - 1e-6 * Fs && t[i].force[2] <= hi + 1e-6 * Fs;
        if (!in)
            printf("  station %d: total shear %.9g N outside the beam's [%.9g, %.9g]\n", i, t[i].force[2], lo, hi);
        if (i != LOAD_STATION) /* the point load on that line is counted whole there, its strips half */
            inside = inside && in;
        widest = fmax(widest, (hi - lo) / Fs);
    }
    printf("reported total shear inside the beam's jump at the %d interior stations without the point load: %s "
           "(widest jump %.3f of the root)\n", nb - 2, inside ? "yes" : "no", widest);
    FVT_CHECK(inside);
    /* the aerodynamic root values are the solver's totals, and rigid total - aero = weight + point load */
    FVT_REL(ar[0].force[2], r.rigid.force[2], 1e-12);
    FVT_REL(ar[0].moment[0], r.rigid.moment[0] - st0[0].point[1] * r.rigid.force[2], 1e-12);
    double length = 0.0;
    for (int i = 0; i < nb; i++) {
        double d[3] = {st0[i + 1].point[0] - st0[i].point[0], st0[i + 1].point[1] - st0[i].point[1],
                       st0[i + 1].point[2] - st0[i].point[2]};
        length += norm3(d);
    }
    double pm = 0.0;
    for (int p = 0; p < c.structure.n_point_masses; p++)
        pm += c.structure.point_masses[p].mass;
    double weight = c.structure.gravity * fv_trim_load_factor(&c) * (c.structure.sections[0].mass_per_length * length + pm);
    printf("rigid root: total - aerodynamic shear %.12g N, expected -(weight %.12g N) %+.3g N\n",
           tr[0].force[2] - ar[0].force[2], weight, P_LOAD[2]);
    FVT_REL(tr[0].force[2] - ar[0].force[2], -weight + P_LOAD[2], 1e-12);

    /* (3) the point load alone, undeformed: P x arm inboard, 0 outboard */
    int n_items = 0;
    FVT_CHECK(str.section_items(str.ctx, &c, &m, NULL, 1.0, NULL, 0, &n_items, &e) == FV_OK && n_items > 0);
    fv_section_item *si = calloc((size_t)n_items, sizeof *si);
    FVT_CHECK(str.section_items(str.ctx, &c, &m, NULL, 1.0, si, n_items, &n_items, &e) == FV_OK);
    fv_section_station *sp = calloc((size_t)ns, sizeof *sp);
    FVT_CHECK(fv_section_stations(&m, NULL, f, &si[n_items - 1], 1, sp, &e) == FV_OK);
    const double *pos = c.structure.point_loads[0].position;
    double worst = 0.0;
    for (int i = 0; i <= nb; i++) {
        int in = i <= LOAD_STATION;
        double dy = pos[1] - st0[i].point[1], dz = pos[2] - st0[i].point[2], dx = pos[0] - st0[i].point[0];
        double Mx = in ? dy * P_LOAD[2] - dz * P_LOAD[1] : 0.0, My = in ? dz * P_LOAD[0] - dx * P_LOAD[2] : 0.0;
        double Fz = in ? P_LOAD[2] : 0.0;
        worst = fmax(worst, fmax(fabs(sp[i].force[2] - Fz), fmax(fabs(sp[i].moment[0] - Mx), fabs(sp[i].moment[1] - My))));
        FVT_NEAR(sp[i].force[2], Fz, 1e-15);
        FVT_NEAR(sp[i].moment[0], Mx, 1e-15);
        FVT_NEAR(sp[i].moment[1], My, 1e-15);
        FVT_NEAR(sp[i].bending, Mx, 1e-15); /* plain wing: local = body */
    }
    printf("point load %.3g N at y = %.4f m, %.3f m aft: root bending %.9g N m (P arm %.9g), torque %.9g N m "
           "(%.9g), worst error %.1e\n", P_LOAD[2], pos[1], LOAD_AFT, sp[0].moment[0], P_LOAD[2] * (pos[1] - st0[0].point[1]),
           sp[0].moment[1], -LOAD_AFT * P_LOAD[2], worst);

    free(sp);
    free(si);
    free(a);
    free(sn);
    free(it);
    free(F);
    free(M);
    free(Fi);
    free(Mi);
    free(xyz2);
    free(st0);
    fv_coupled_result_free(&r);
    str.destroy(str.ctx);
    fv_solver_destroy(s);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("coupling_section_loads");
}
