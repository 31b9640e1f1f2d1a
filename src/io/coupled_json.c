/* The JSON summary of a coupled run (fv_coupled_write_json). Built with
 * cJSON, whose number printing round-trips doubles, so two runs that agree
 * to round-off can be compared from their files (client-server against
 * in-process). Keys are documented in docs/COUPLING.md. */
#include "flexvlm/coupling.h"

#include <cjson/cJSON.h>
#include <stdio.h>
#include <string.h>

static const char *model_name(const fv_case *c)
{
    if (!c->has_structure)
        return "none";
    return c->structure.model == FV_STRUCT_CALCULIX ? "calculix" : "beam";
}

static cJSON *vec3(const double v[3])
{
    return cJSON_CreateDoubleArray(v, 3);
}

static int add(cJSON *o, const char *k, cJSON *v)
{
    return v && cJSON_AddItemToObject(o, k, v);
}

static cJSON *increment_entry(const fv_increment_summary *s)
{
    cJSON *e = cJSON_CreateObject();
    if (!e)
        return NULL;
    cJSON_AddNumberToObject(e, "increment", s->increment);
    cJSON_AddNumberToObject(e, "ramp", s->ramp);
    cJSON_AddNumberToObject(e, "iterations", s->iterations);
    cJSON_AddBoolToObject(e, "converged", s->converged);
    cJSON_AddNumberToObject(e, "residual", s->residual);
    cJSON_AddNumberToObject(e, "rel_residual", s->rel_residual);
    cJSON_AddNumberToObject(e, "CL", s->CL);
    cJSON_AddNumberToObject(e, "CDi", s->CDi);
    cJSON_AddNumberToObject(e, "lift", s->lift);
    if (!add(e, "tip_displacement", vec3(s->tip_displacement))) {
        cJSON_Delete(e);
        return NULL;
    }
    return e;
}

static cJSON *history_entry(const fv_iteration_info *it)
{
    cJSON *e = cJSON_CreateObject();
    if (!e)
        return NULL;
    cJSON_AddNumberToObject(e, "increment", it->increment);
    cJSON_AddNumberToObject(e, "iteration", it->iteration);
    cJSON_AddNumberToObject(e, "residual", it->residual);
    cJSON_AddNumberToObject(e, "rel_residual", it->rel_residual);
    cJSON_AddNumberToObject(e, "CL", it->CL);
    cJSON_AddNumberToObject(e, "lift", it->lift);
    cJSON_AddNumberToObject(e, "omega", it->omega);
    cJSON_AddBoolToObject(e, "refactorised", it->refactorised);
    cJSON_AddNumberToObject(e, "t_aero", it->t_aero);
    cJSON_AddNumberToObject(e, "t_struct", it->t_struct);
    if (!add(e, "tip_displacement", vec3(it->tip))) {
        cJSON_Delete(e);
        return NULL;
    }
    return e;
}

static int add_span(cJSON *root, const fv_coupled_result *r)
{
    const fv_results *f = &r->results, *g = &r->rigid;
    int n = f->n_strips;
    if (!f->strip_y || !f->strip_cl || !g->strip_cl || n < 1)
        return 1;
    cJSON *s = cJSON_CreateObject();
    if (!s || !add(root, "span", s)) {
        cJSON_Delete(s);
        return 0;
    }
    return add(s, "y", cJSON_CreateDoubleArray(g->strip_y, n)) &&
           add(s, "cl_rigid", cJSON_CreateDoubleArray(g->strip_cl, n)) &&
           add(s, "cl", cJSON_CreateDoubleArray(f->strip_cl, n)) &&
           (!f->strip_load || !g->strip_load ||
            (add(s, "load_rigid", cJSON_CreateDoubleArray(g->strip_load, n)) &&
             add(s, "load", cJSON_CreateDoubleArray(f->strip_load, n))));
}

static cJSON *build(const fv_case *c, const fv_mesh *m, const fv_coupled_result *r,
                    const fv_iteration_log *h, const char *error_msg)
{
    cJSON *root = cJSON_CreateObject();
    if (!root)
        return NULL;
    int ok = 1;
    cJSON_AddStringToObject(root, "case", c->name);
    cJSON_AddStringToObject(root, "structure", model_name(c));
    cJSON_AddStringToObject(root, "acceleration", fv_accel_name(c->coupling.acceleration));
    cJSON_AddBoolToObject(root, "converged", r->converged);
    cJSON_AddNumberToObject(root, "iterations", r->total_iterations);
    cJSON_AddNumberToObject(root, "increments", c->coupling.increments);
    if (error_msg && error_msg[0])
        cJSON_AddStringToObject(root, "error", error_msg);
    if (r->failed_increment) {
        cJSON_AddNumberToObject(root, "failed_increment", r->failed_increment);
        cJSON_AddNumberToObject(root, "failed_iteration", r->failed_iteration);
    }
    cJSON_AddNumberToObject(root, "CL", r->CL);
    cJSON_AddNumberToObject(root, "CL_rigid", r->CL_rigid);
    cJSON_AddNumberToObject(root, "lift", r->lift);
    cJSON_AddNumberToObject(root, "lift_rigid", r->has_results ? r->rigid.lift : 0.0);
    cJSON_AddNumberToObject(root, "CDi", r->CDi);
    cJSON_AddNumberToObject(root, "CDi_rigid", r->has_results ? r->rigid.CDi : 0.0);
    ok = ok && add(root, "tip_displacement", vec3(r->tip_displacement));
    cJSON_AddNumberToObject(root, "residual", r->residual);
    cJSON_AddNumberToObject(root, "rel_residual", r->rel_residual);

    cJSON *incs = cJSON_CreateArray();
    ok = ok && add(root, "per_increment", incs);
    for (int i = 0; ok && i < r->n_increments; i++)
        ok = cJSON_AddItemToArray(incs, increment_entry(&r->increments[i]));
    if (ok && r->has_results)
        ok = add_span(root, r);
    if (ok && r->xyz && m && r->n_nodes == m->n_nodes) {
        cJSON *nodes = cJSON_CreateArray();
        ok = add(root, "nodes", nodes);
        for (int k = 0; ok && k < r->n_nodes; k++)
            ok = cJSON_AddItemToArray(nodes, vec3(r->xyz + 3 * k));
    }
    if (ok && h) {
        cJSON *hist = cJSON_CreateArray();
        ok = add(root, "history", hist);
        for (int i = 0; ok && i < h->n; i++)
            ok = cJSON_AddItemToArray(hist, history_entry(&h->items[i]));
    }
    if (!ok) {
        cJSON_Delete(root);
        return NULL;
    }
    return root;
}

int fv_coupled_write_json(const char *path, const fv_case *c, const fv_mesh *m,
                          const fv_coupled_result *r, const fv_iteration_log *history,
                          const char *error_msg, fv_error *err)
{
    if (!path || !c || !r)
        return fv_fail(err, FV_ERR_INVALID, "fv_coupled_write_json: NULL argument");
    cJSON *root = build(c, m, r, history, error_msg);
    char *text = root ? cJSON_Print(root) : NULL;
    cJSON_Delete(root);
    if (!text)
        return fv_fail(err, FV_ERR_NOMEM, "%s: building the JSON document", path);
    FILE *f = fopen(path, "w");
    if (!f) {
        cJSON_free(text);
        return fv_fail(err, FV_ERR_IO, "%s: cannot open for writing", path);
    }
    size_t len = strlen(text);
    int bad = fwrite(text, 1, len, f) != len || fputc('\n', f) == EOF;
    bad = fclose(f) != 0 || bad;
    cJSON_free(text);
    if (bad)
        return fv_fail(err, FV_ERR_IO, "%s: write failed", path);
    return FV_OK;
}
