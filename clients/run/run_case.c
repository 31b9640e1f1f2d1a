/* fv_run_case: a case and its mesh, the solver made on the first solve;
 * fv_run_solve does what `flexvlm solve` (clients/cli/cmd_solve.c) does for
 * one flight point, in the same order, so the JSON is the command's. */
#include "run_internal.h"

#include "flexvlm/coupling.h"
#include "flexvlm/dlm.h"
#include "flexvlm/flutter.h"

#include <stdlib.h>
#include <string.h>

struct fv_run_case {
    fv_case c;
    fv_mesh m;
    fv_solver *solver;  /* NULL until the first solve */
};

int fvr_parse_case(const char *case_json, fv_case *c, fv_error *err)
{
    if (!case_json)
        return fv_fail(err, FV_ERR_INVALID, "case: NULL JSON text");
    int rc = fv_case_parse_json(case_json, c, err);
    if (rc != FV_OK)
        return rc;
    if (c->n_load_cases > 0) {
        fv_case_free(c);
        return fv_fail(err, FV_ERR_INVALID,
                       "load_cases: an in-process run takes one flight point; run each load case as a case of "
                       "its own (or use the command, which runs them all)");
    }
    return FV_OK;
}

int fv_run_case_open(const char *case_json, fv_run_case **out, fv_error *err)
{
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "fv_run_case_open: NULL out");
    *out = NULL;
    fv_run_case *rc = calloc(1, sizeof *rc);
    if (!rc)
        return fv_fail(err, FV_ERR_NOMEM, "case");
    int code = fvr_parse_case(case_json, &rc->c, err);
    if (code != FV_OK) {
        free(rc);
        return code;
    }
    code = fv_mesh_build_validated(&rc->c, &rc->m, err);
    if (code != FV_OK) {
        fv_case_free(&rc->c);
        free(rc);
        return code;
    }
    *out = rc;
    return FV_OK;
}

void fv_run_case_close(fv_run_case *rc)
{
    if (!rc)
        return;
    if (rc->solver)
        fv_solver_destroy(rc->solver);
    fv_mesh_free(&rc->m);
    fv_case_free(&rc->c);
    free(rc);
}

void fv_run_case_get_info(const fv_run_case *rc, fv_run_case_info *o)
{
    memset(o, 0, sizeof *o);
    if (!rc)
        return;
    const fv_case *c = &rc->c;
    const fv_mesh *m = &rc->m;
    o->name = c->name;
    o->nb = m->nb;
    o->npc = m->npc;
    o->n_nodes = m->n_nodes;
    o->n_panels = m->n_panels;
    o->n_strips = m->nb;
    o->n_root = m->n_root;
    o->ea_row = m->ea_row;
    o->nodes = m->xyz;
    o->root_nodes = m->root_nodes;
    o->s_ref = c->s_ref;
    o->c_ref = c->c_ref;
    o->b_ref = c->b_ref;
    o->speed = c->flow.speed;
    o->density = c->flow.density;
    o->alpha_deg = c->flow.alpha_deg;
    o->mach = c->flow.mach;
    o->has_structure = c->has_structure && c->structure.model != FV_STRUCT_NONE;
    o->has_flutter = c->has_flutter;
    o->n_load_cases = c->n_load_cases;
}

int fv_run_case_connectivity(const fv_run_case *rc, int *out, int n_values, fv_error *err)
{
    if (!rc || !out)
        return fv_fail(err, FV_ERR_INVALID, "connectivity: NULL argument");
    if (n_values != 4 * rc->m.n_panels)
        return fv_fail(err, FV_ERR_INVALID, "connectivity: %d values for %d panels (4 each)", n_values,
                       rc->m.n_panels);
    for (int p = 0; p < rc->m.n_panels; p++) {
        int k[4];
        fv_mesh_panel_corners(&rc->m, p, k);
        int *o = out + 4 * p; /* the wire's order (fvc_case_info): around the quad */
        o[0] = k[0];
        o[1] = k[2];
        o[2] = k[3];
        o[3] = k[1];
    }
    return FV_OK;
}

static int check_nodes(const fv_run_case *rc, const double *xyz, int n_values, fv_error *err)
{
    if (!xyz)
        return n_values == 0 ? FV_OK : fv_fail(err, FV_ERR_INVALID, "nodes: NULL with %d values", n_values);
    if (n_values != 3 * rc->m.n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "nodes: %d values, the case's mesh has %d nodes (3 values each)",
                       n_values, rc->m.n_nodes);
    return FV_OK;
}

int fv_run_solve(fv_run_case *rc, const double *xyz, int n_values, fv_results *res, char **json, fv_error *err)
{
    if (!rc || !res)
        return fv_fail(err, FV_ERR_INVALID, "fv_run_solve: NULL argument");
    if (json)
        *json = NULL;
    int code = check_nodes(rc, xyz, n_values, err);
    if (code != FV_OK)
        return code;
    fv_case *c = &rc->c;
    if (!rc->solver && (code = fv_solver_create_validated(c, &rc->m, &rc->solver, err)) != FV_OK)
        return code;
    memset(res, 0, sizeof *res);
    if ((code = fv_solver_results_alloc(rc->solver, res, err)) != FV_OK)
        return code;
    if (c->trim.kind != FV_TRIM_NONE) {
        double target;
        fv_trim_result tr;
        memset(&tr, 0, sizeof tr);
        code = fv_trim_target(c, &target, err);
        if (code == FV_OK)
            code = fv_trim_solve(&c->trim, target, fv_aero_solver_fn, rc->solver, xyz, &c->flow, c->flow.alpha_deg,
                                 0, 0, res, &tr, err);
    } else {
        code = fv_solver_solve(rc->solver, xyz, NULL, res, err);
    }
    if (code == FV_OK && json)
        code = fv_results_json_mesh(c, &rc->m, xyz, res, json, err);
    if (code != FV_OK)
        fv_results_free(res);
    return code;
}

int fv_run_results_json(const fv_run_case *rc, const double *xyz, int n_values, const fv_results *res, char **json,
                        fv_error *err)
{
    if (!rc || !res || !json)
        return fv_fail(err, FV_ERR_INVALID, "fv_run_results_json: NULL argument");
    *json = NULL;
    int code = check_nodes(rc, xyz, n_values, err);
    if (code != FV_OK)
        return code;
    if (res->n_panels != rc->m.n_panels || res->n_nodes != rc->m.n_nodes || res->n_strips != rc->m.nb)
        return fv_fail(err, FV_ERR_INVALID, "results: sized for %d panels, %d nodes; the case has %d, %d",
                       res->n_panels, res->n_nodes, rc->m.n_panels, rc->m.n_nodes);
    return fv_results_json_mesh(&rc->c, &rc->m, xyz, res, json, err);
}

int fv_run_gaf(fv_run_case *rc, const char *aero, const double *xyz, int n_values, const fv_modes *modes, fv_gaf *gaf,
               fv_error *err)
{
    if (!rc || !modes || !gaf || !aero)
        return fv_fail(err, FV_ERR_INVALID, "fv_run_gaf: NULL argument");
    int code = check_nodes(rc, xyz, n_values, err);
    if (code != FV_OK)
        return code;
    if (modes->n_nodes != rc->m.n_nodes || modes->n_modes < 1 || !modes->shape)
        return fv_fail(err, FV_ERR_INVALID, "modes: %d shapes on %d nodes, the case's mesh has %d nodes",
                       modes->n_modes, modes->n_nodes, rc->m.n_nodes);
    if (gaf->n_modes != modes->n_modes || gaf->n_k < 1 || !gaf->k || !gaf->Q)
        return fv_fail(err, FV_ERR_INVALID, "gaf: not allocated for %d modes", modes->n_modes);
    const fv_case *c = &rc->c;
    const double *x = xyz ? xyz : rc->m.xyz;
    /* the producers and options of clients/flutter/flutter_analysis.c
     * gaf_producer and server/gaf_handler.c */
    if (!strcmp(aero, "strip")) {
        fv_strip_options so = {.axis_chord_fraction = c->structure.axis_chord_fraction};
        return fv_strip_gaf(&so, &rc->m, x, modes, gaf, err);
    }
    if (strcmp(aero, "dlm"))
        return fv_fail(err, FV_ERR_INVALID, "aero: \"%s\" is neither \"strip\" nor \"dlm\"", aero);
    fv_dlm_options o;
    fv_dlm_options_default(&o);
    o.mirror = 1;
    o.y_sym = c->root_gap == FV_ROOT_GAP_OFFSET ? c->y_offset : 0.0;
    fv_dlm *d = NULL;
    code = fv_dlm_create(&o, &d, err);
    if (code == FV_OK)
        code = fv_dlm_gaf(d, &rc->m, x, modes, gaf, err);
    fv_dlm_destroy(d);
    return code;
}

int fv_run_solve_json(const char *case_json, char **out_json, fv_error *err)
{
    if (!out_json)
        return fv_fail(err, FV_ERR_INVALID, "fv_run_solve_json: NULL out_json");
    *out_json = NULL;
    fv_run_case *rc;
    int code = fv_run_case_open(case_json, &rc, err);
    if (code != FV_OK)
        return code;
    fv_results r;
    memset(&r, 0, sizeof r);
    code = fv_run_solve(rc, NULL, 0, &r, out_json, err);
    if (code == FV_OK)
        fv_results_free(&r);
    fv_run_case_close(rc);
    return code;
}

void fv_run_free(char *text)
{
    free(text);
}
