/* Test wings of the dissertation's chapter 5 as C structs. */
#include "wing_cases.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void wc_rect(fv_case *c, double chord, double b2, double dihedral_deg, int npc, int nspan,
             double alpha_deg, double S, double cref, double bref)
{
    fv_case_init(c);
    c->n_regions = 1;
    c->regions = calloc(1, sizeof *c->regions);
    double g = dihedral_deg * 3.14159265358979323846 / 180.0;
    fv_region *r = &c->regions[0];
    r->root_le[0] = 0.0;
    r->root_te[0] = chord;
    r->tip_le[0] = 0.0;
    r->tip_le[1] = b2 * cos(g);
    r->tip_le[2] = b2 * sin(g);
    r->tip_te[0] = chord;
    r->tip_te[1] = b2 * cos(g);
    r->tip_te[2] = b2 * sin(g);
    r->n_span = nspan;
    c->n_chord = npc;
    c->s_ref = S;
    c->c_ref = cref;
    c->b_ref = bref;
    c->flow.speed = 10.0;
    c->flow.density = 1.225;
    c->flow.alpha_deg = alpha_deg;
}

void wc_garner(fv_case *c) { wc_rect(c, 1.0, 1.0, 0.0, 10, 20, 2.0, 2.0, 1.0, 2.0); }
void wc_saunders(fv_case *c, double dihedral) { wc_rect(c, 1.0, 2.0, dihedral, 10, 20, 2.0, 4.0, 1.0, 4.0); }
void wc_ae249(fv_case *c, int npc, int nspan)
{
    wc_rect(c, 0.04, 0.35, 0.0, npc, nspan, 7.90194, 0.028, 0.04, 0.70);
}

int wc_solve(const fv_case *c, fv_results *r)
{
    fv_error err = {0, ""};
    fv_mesh m;
    fv_solver *s = NULL;
    int rc = fv_mesh_build(c, &m, &err);
    if (rc)
        goto out;
    rc = fv_solver_create(c, &m, &s, &err);
    fv_mesh_free(&m);
    if (rc)
        goto out;
    rc = fv_solver_results_alloc(s, r, &err);
    if (!rc)
        rc = fv_solver_solve(s, NULL, NULL, r, &err);
    fv_solver_destroy(s);
out:
    if (rc)
        fprintf(stderr, "wc_solve: %s\n", err.msg);
    return rc;
}
