/* The structure's own loads for the section loads of a coupled run: asked
 * of the structural solver when it can say where it applies them (the beam),
 * else taken from the case as the shell model of the CalculiX client applies
 * them (shell weight of each panel at its centre, point masses and point
 * loads at their nearest node). */
#include "flexvlm/coupling.h"
#include "flexvlm/section_loads.h"
#include "../core/vec3.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double panel_area(const fv_mesh *m, int i, int j)
{
    const double *a = m->xyz + 3 * fv_mesh_node(m, i, j), *b = m->xyz + 3 * fv_mesh_node(m, i + 1, j + 1);
    const double *c = m->xyz + 3 * fv_mesh_node(m, i + 1, j), *d = m->xyz + 3 * fv_mesh_node(m, i, j + 1);
    double p[3], q[3], x[3];
    fv_v3_sub(b, a, p);
    fv_v3_sub(d, c, q);
    fv_v3_cross(p, q, x);
    return 0.5 * fv_v3_norm(x);
}

int fv_section_structure_items(const fv_case *c, const fv_mesh *m, const double *xyz, double ramp,
                               double gravity_scale, fv_section_item *items, int cap, int *n, fv_error *err)
{
    if (!c || !m || !n)
        return fv_fail(err, FV_ERR_INVALID, "fv_section_structure_items: NULL argument");
    const fv_structure *s = &c->structure;
    int shells = c->has_structure && s->model == FV_STRUCT_CALCULIX && s->sections;
    int npm = c->has_structure && s->point_masses ? s->n_point_masses : 0;
    int npl = c->has_structure && s->point_loads ? s->n_point_loads : 0;
    *n = (shells ? m->n_panels : 0) + npm + npl;
    if (!items || cap < *n)
        return FV_OK;
    const double *x = xyz ? xyz : m->xyz;
    double g = s->gravity * gravity_scale * fv_trim_load_factor(c) * ramp;
    int k = 0;
    for (int p = 0; shells && p < m->n_panels; p++, k++) {
        int i = p % m->nb, j = p / m->nb, r = m->strip_region ? m->strip_region[i] : 0;
        const fv_section *sec = &s->sections[r >= 0 && r < c->n_regions ? r : 0];
        fv_section_item *it = &items[k];
        memset(it, 0, sizeof *it);
        it->station = i + 0.5;
        int cn[4];
        fv_mesh_panel_corners(m, p, cn);
        for (int q = 0; q < 4; q++)
            for (int d = 0; d < 3; d++)
                it->point[d] += 0.25 * x[3 * cn[q] + d];
        it->force[2] = -sec->density * sec->thickness * panel_area(m, i, j) * g;
    }
    for (int p = 0; p < npm + npl; p++, k++) {
        const double *pos = p < npm ? s->point_masses[p].position : s->point_loads[p - npm].position;
        int node = fv_mesh_nearest_node(m, pos);
        if (node < 0)
            return fv_fail(err, FV_ERR_INVALID, "section loads: a mesh without nodes");
        fv_section_item *it = &items[k];
        memset(it, 0, sizeof *it);
        it->station = node % (m->nb + 1);
        memcpy(it->point, x + 3 * node, sizeof it->point);
        if (p < npm)
            it->force[2] = -s->point_masses[p].mass * g;
        else
            for (int d = 0; d < 3; d++)
                it->force[d] = ramp * s->point_loads[p - npm].force[d];
    }
    return FV_OK;
}

static int make_items(const fv_case *c, const fv_mesh *m, const fv_structure_solver *st, const double *xyz,
                      double ramp, fv_section_item **out, int *n, fv_error *err)
{
    int rc = st->section_items ? st->section_items(st->ctx, c, m, xyz, ramp, NULL, 0, n, err)
                               : fv_section_structure_items(c, m, xyz, ramp, 1.0, NULL, 0, n, err);
    if (rc)
        return rc;
    *out = malloc(sizeof **out * (size_t)(*n > 0 ? *n : 1));
    if (!*out)
        return fv_fail(err, FV_ERR_NOMEM, "section loads: %d structural loads", *n);
    return st->section_items ? st->section_items(st->ctx, c, m, xyz, ramp, *out, *n, n, err)
                             : fv_section_structure_items(c, m, xyz, ramp, 1.0, *out, *n, n, err);
}

void fv_coupled_section_items(const fv_case *c, const fv_mesh *m, const fv_structure_solver *st,
                              fv_coupled_result *r)
{
    if (!r->has_results || !r->xyz || !st)
        return;
    double ramp = r->n_increments > 0 ? r->increments[r->n_increments - 1].ramp : 1.0;
    if (!(ramp > 0.0))
        ramp = 1.0;
    int n1 = 0, n0 = 0;
    fv_error e;
    if (make_items(c, m, st, r->xyz, ramp, &r->struct_items, &n1, &e) == FV_OK &&
        make_items(c, m, st, NULL, 1.0, &r->struct_items_rigid, &n0, &e) == FV_OK && n0 == n1) {
        r->has_struct_items = 1;
        r->n_struct_items = n1;
        r->struct_items_ramp = ramp;
    }
}

int fv_coupled_section_loads(const fv_case *c, const fv_mesh *m, const fv_coupled_result *r, int rigid,
                             fv_section_station *aero, fv_section_station *total, int *has_total, fv_error *err)
{
    if (!c || !m || !r || !aero)
        return fv_fail(err, FV_ERR_INVALID, "fv_coupled_section_loads: NULL argument");
    if (has_total)
        *has_total = 0;
    if (!r->has_results || !r->xyz || r->n_nodes != m->n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "section loads: the run has no results");
    int tot = total && r->has_struct_items;
    const fv_section_item *items = rigid ? r->struct_items_rigid : r->struct_items;
    int rc = fv_section_loads_full(m, rigid ? m->xyz : r->xyz, rigid ? &r->rigid : &r->results,
                                   fv_section_axis_fraction(c), tot ? items : NULL, tot ? r->n_struct_items : 0,
                                   aero, tot ? total : NULL, err);
    if (!rc && has_total)
        *has_total = tot;
    return rc;
}
