/* Section loads: at every node line the force and the moment (about the
 * station's reference point) of every load outboard of it, accumulated from
 * the tip inward, in body axes and in the local axes of the reference line
 * of the node set the loads are on. The loads are concentrated items (a
 * panel force at its point of action, a strip's weight at its mass centre, a
 * point load): the moment is exact for the discrete loads whatever the shape
 * of the wing (deformed, swept, with dihedral), and the root holds them all,
 * so its values equal the totals of the solver (and of the structure). */
#include "flexvlm/section_loads.h"
#include "vec3.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


static int unit(double a[3])
{
    double l = sqrt(fv_v3_dot(a, a));
    if (!(l > 0.0) || !isfinite(l))
        return 0;
    for (int k = 0; k < 3; k++)
        a[k] /= l;
    return 1;
}

static void reference_point(const fv_mesh *m, const double *x, int i, double f, double R[3])
{
    if (m->ea_row >= 0 && m->ea_row <= m->npc) {
        memcpy(R, x + 3 * (size_t)fv_mesh_node(m, i, m->ea_row), sizeof(double) * 3);
        return;
    }
    const double *le = x + 3 * (size_t)fv_mesh_node(m, i, 0), *te = x + 3 * (size_t)fv_mesh_node(m, i, m->npc);
    for (int k = 0; k < 3; k++)
        R[k] = le[k] + f * (te[k] - le[k]);
}

/* Reference points, arc length and local axes of every station. The axis
 * direction at a station is the chord of the reference line through its
 * neighbours (one-sided at root and tip): on a kinked line, the bisector. */
static int frames(const fv_mesh *m, const double *x, double f, fv_section_station *out, fv_error *err)
{
    const int nb = m->nb;
    for (int i = 0; i <= nb; i++) {
        memset(&out[i], 0, sizeof out[i]);
        reference_point(m, x, i, f, out[i].point);
        out[i].y = out[i].point[1];
    }
    for (int i = 0; i <= nb; i++) {
        const double *a = out[i > 0 ? i - 1 : 0].point, *b = out[i < nb ? i + 1 : nb].point;
        double *t = out[i].axis, *c = out[i].chord, *n = out[i].normal;
        for (int k = 0; k < 3; k++)
            t[k] = b[k] - a[k];
        const double *le = x + 3 * (size_t)fv_mesh_node(m, i, 0), *te = x + 3 * (size_t)fv_mesh_node(m, i, m->npc);
        for (int k = 0; k < 3; k++)
            c[k] = te[k] - le[k];
        if (!unit(t))
            return fv_fail(err, FV_ERR_GEOMETRY, "section loads: station %d has no axis direction", i);
        /* a pointed tip has no chord: the body x axis, or z for an axis along x */
        static const double fallback[2][3] = {{1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}};
        for (int tries = 0;; tries++) {
            double ct = fv_v3_dot(c, t);
            for (int k = 0; k < 3; k++)
                c[k] -= ct * t[k];
            if (sqrt(fv_v3_dot(c, c)) > 1e-9 * (sqrt(fv_v3_dot(c, c)) + fabs(ct)) && unit(c))
                break;
            if (tries == 2)
                return fv_fail(err, FV_ERR_GEOMETRY, "section loads: station %d has no chord direction", i);
            memcpy(c, fallback[tries], sizeof fallback[tries]);
        }
        fv_v3_cross(c, t, n);
        if (i > 0) {
            double d[3] = {out[i].point[0] - out[i - 1].point[0], out[i].point[1] - out[i - 1].point[1],
                           out[i].point[2] - out[i - 1].point[2]};
            out[i].s = out[i - 1].s + sqrt(fv_v3_dot(d, d));
        }
    }
    return FV_OK;
}

static int item_bucket(const fv_section_item *it, int nb)
{
    double s = floor(it->station);
    return s <= 0.0 ? 0 : s >= nb ? nb : (int)s;
}

int fv_section_stations(const fv_mesh *m, const double *xyz, double axis_fraction, const fv_section_item *items,
                        int n_items, fv_section_station *out, fv_error *err)
{
    if (!m || !out || n_items < 0 || (n_items > 0 && !items))
        return fv_fail(err, FV_ERR_INVALID, "fv_section_stations: NULL argument");
    if (!(axis_fraction >= 0.0 && axis_fraction <= 1.0))
        return fv_fail(err, FV_ERR_INVALID, "section loads: axis chord fraction %g not in [0, 1]", axis_fraction);
    const double *x = xyz ? xyz : m->xyz;
    const int nb = m->nb;
    int rc = frames(m, x, axis_fraction, out, err);
    if (rc)
        return rc;
    for (int p = 0; p < n_items; p++)
        if (!isfinite(items[p].station))
            return fv_fail(err, FV_ERR_INVALID, "section loads: item %d has no station", p);
    /* per-station sums of force and moment about the origin, then from the tip inward */
    double *acc = calloc(6 * ((size_t)nb + 1), sizeof *acc);
    if (!acc)
        return fv_fail(err, FV_ERR_NOMEM, "section loads: %d stations", nb + 1);
    for (int p = 0; p < n_items; p++) {
        const fv_section_item *it = &items[p];
        double *a = acc + 6 * (size_t)item_bucket(it, nb), pf[3];
        fv_v3_cross(it->point, it->force, pf);
        for (int k = 0; k < 3; k++) {
            a[k] += it->force[k];
            a[3 + k] += pf[k] + it->moment[k];
        }
    }
    double F[3] = {0.0, 0.0, 0.0}, Mo[3] = {0.0, 0.0, 0.0};
    for (int i = nb; i >= 0; i--) {
        fv_section_station *s = &out[i];
        for (int k = 0; k < 3; k++) {
            F[k] += acc[6 * (size_t)i + k];
            Mo[k] += acc[6 * (size_t)i + 3 + k];
        }
        double rf[3];
        fv_v3_cross(s->point, F, rf); /* M about R = M about the origin - R x F */
        for (int k = 0; k < 3; k++) {
            s->force[k] = F[k];
            s->moment[k] = Mo[k] - rf[k];
        }
        s->axial = fv_v3_dot(s->force, s->axis);
        s->shear = fv_v3_dot(s->force, s->normal);
        s->shear_chord = fv_v3_dot(s->force, s->chord);
        s->bending = fv_v3_dot(s->moment, s->chord);
        s->bending_chord = fv_v3_dot(s->moment, s->normal);
        s->torque = fv_v3_dot(s->moment, s->axis);
        if (!isfinite(s->shear) || !isfinite(s->bending) || !isfinite(s->torque) || !isfinite(s->axial) ||
            !isfinite(s->shear_chord) || !isfinite(s->bending_chord)) {
            free(acc);
            return fv_fail(err, FV_ERR_GEOMETRY, "section loads: station %d not finite", i);
        }
    }
    free(acc);
    return FV_OK;
}

int fv_section_panel_items(const fv_mesh *m, const fv_results *r, fv_section_item *out, fv_error *err)
{
    if (!m || !r || !out || !r->panel_force || !r->panel_point)
        return fv_fail(err, FV_ERR_INVALID, "fv_section_panel_items: NULL argument");
    if (r->n_panels != m->n_panels || r->n_strips != m->nb)
        return fv_fail(err, FV_ERR_INVALID, "section loads: results of %d panels for a mesh of %d", r->n_panels,
                       m->n_panels);
    for (int p = 0; p < m->n_panels; p++) {
        fv_section_item *it = &out[p];
        it->station = p % m->nb + 0.5;
        memcpy(it->point, r->panel_point + 3 * (size_t)p, sizeof it->point);
        memcpy(it->force, r->panel_force + 3 * (size_t)p, sizeof it->force);
        it->moment[0] = it->moment[1] = it->moment[2] = 0.0;
    }
    return FV_OK;
}

fv_section_load fv_section_station_body(const fv_section_station *s)
{
    fv_section_load l = {.y = s->y, .shear = s->force[2], .bending = s->moment[0], .torque = s->moment[1]};
    return l;
}

int fv_section_loads(const fv_mesh *m, const double *xyz, const fv_results *r, double axis_fraction,
                     fv_section_load *out, fv_error *err)
{
    if (!m || !r || !out || !r->panel_force || !r->panel_point)
        return fv_fail(err, FV_ERR_INVALID, "fv_section_loads: NULL argument");
    fv_section_item *it = malloc(sizeof *it * (size_t)(m->n_panels > 0 ? m->n_panels : 1));
    fv_section_station *st = malloc(sizeof *st * ((size_t)m->nb + 1));
    int rc = !it || !st ? fv_fail(err, FV_ERR_NOMEM, "section loads: %d panels", m->n_panels) : FV_OK;
    if (!rc)
        rc = fv_section_panel_items(m, r, it, err);
    if (!rc)
        rc = fv_section_stations(m, xyz, axis_fraction, it, m->n_panels, st, err);
    for (int i = 0; !rc && i <= m->nb; i++)
        out[i] = fv_section_station_body(&st[i]);
    free(it);
    free(st);
    return rc;
}

double fv_section_axis_fraction(const fv_case *c)
{
    if (c && c->has_structure && c->structure.model == FV_STRUCT_BEAM)
        return c->structure.axis_chord_fraction;
    return 0.25;
}

int fv_section_loads_full(const fv_mesh *m, const double *xyz, const fv_results *r, double axis_fraction,
                          const fv_section_item *extra, int n_extra, fv_section_station *aero,
                          fv_section_station *total, fv_error *err)
{
    if (!m || !r || !aero || n_extra < 0 || (n_extra > 0 && !extra))
        return fv_fail(err, FV_ERR_INVALID, "fv_section_loads_full: NULL argument");
    size_t n = (size_t)m->n_panels + (total ? (size_t)n_extra : 0);
    fv_section_item *it = malloc(sizeof *it * (n > 0 ? n : 1));
    if (!it)
        return fv_fail(err, FV_ERR_NOMEM, "section loads: %zu loads", n);
    int rc = fv_section_panel_items(m, r, it, err);
    if (!rc)
        rc = fv_section_stations(m, xyz, axis_fraction, it, m->n_panels, aero, err);
    if (!rc && total) {
        if (n_extra > 0)
            memcpy(it + m->n_panels, extra, sizeof *it * (size_t)n_extra);
        rc = fv_section_stations(m, xyz, axis_fraction, it, (int)n, total, err);
    }
    free(it);
    return rc;
}
