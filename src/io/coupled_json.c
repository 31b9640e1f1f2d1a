/* The JSON summary of a coupled run (fv_coupled_write_json). Built with
 * cJSON, but every double is written by us with 17 significant digits (as a
 * raw item): cJSON's own printing keeps 15 digits whenever they read back
 * within an epsilon, which loses the last bit, and two runs that agree
 * bitwise (client-server against in-process) must compare equal from their
 * files. Non-finite values become null. Keys: docs/COUPLING.md. */
#include "flexvlm/coupling.h"
#include "flexvlm/section_loads.h"

#include <math.h>
#include <stdlib.h>
#include "flexvlm/io.h"
#include "section_json.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *model_name(const fv_case *c)
{
    if (!c->has_structure)
        return "none";
    return c->structure.model == FV_STRUCT_CALCULIX ? "calculix" : "beam";
}

static cJSON *dnum(double v)
{
    char buf[40];
    if (!isfinite(v))
        return cJSON_CreateNull();
    snprintf(buf, sizeof buf, "%.17g", v);
    return cJSON_CreateRaw(buf);
}

static cJSON *darray(const double *v, int n)
{
    cJSON *a = cJSON_CreateArray();
    for (int i = 0; a && i < n; i++)
        if (!cJSON_AddItemToArray(a, dnum(v[i]))) {
            cJSON_Delete(a);
            return NULL;
        }
    return a;
}

static cJSON *vec3(const double v[3])
{
    return darray(v, 3);
}

/* Attaches v to o, or frees it: on failure nothing leaks. */
static int add(cJSON *o, const char *k, cJSON *v)
{
    if (!v)
        return 0;
    if (!cJSON_AddItemToObject(o, k, v)) {
        cJSON_Delete(v);
        return 0;
    }
    return 1;
}

/* A double; an allocation failure drops the key, as cJSON's Add helpers do
 * for the integers next to it. */
static void put(cJSON *o, const char *k, double v)
{
    add(o, k, dnum(v));
}

/* A new array attached to o under k (NULL on failure). */
static cJSON *add_array(cJSON *o, const char *k)
{
    cJSON *a = cJSON_CreateArray();
    return add(o, k, a) ? a : NULL;
}

static cJSON *increment_entry(const fv_increment_summary *s)
{
    cJSON *e = cJSON_CreateObject();
    if (!e)
        return NULL;
    cJSON_AddNumberToObject(e, "increment", s->increment);
    put(e, "ramp", s->ramp);
    cJSON_AddNumberToObject(e, "iterations", s->iterations);
    cJSON_AddBoolToObject(e, "converged", s->converged);
    put(e, "residual", s->residual);
    put(e, "rel_residual", s->rel_residual);
    put(e, "CL", s->CL);
    put(e, "CDi", s->CDi);
    put(e, "lift", s->lift);
    put(e, "alpha_deg", s->alpha_deg);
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
    put(e, "residual", it->residual);
    put(e, "rel_residual", it->rel_residual);
    put(e, "CL", it->CL);
    put(e, "lift", it->lift);
    put(e, "alpha_deg", it->alpha_deg);
    put(e, "omega", it->omega);
    cJSON_AddStringToObject(e, "path", fv_solve_path_name(it->path));
    cJSON_AddBoolToObject(e, "refactorised", it->refactorised);
    cJSON_AddBoolToObject(e, "krylov", it->krylov);
    cJSON_AddNumberToObject(e, "krylov_iterations", it->krylov_iterations);
    put(e, "t_aero", it->t_aero);
    put(e, "t_struct", it->t_struct);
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
    if (!add(root, "span", s))
        return 0;
    return add(s, "y", darray(g->strip_y, n)) &&
           add(s, "cl_rigid", darray(g->strip_cl, n)) &&
           add(s, "cl", darray(f->strip_cl, n)) &&
           (!f->strip_load || !g->strip_load ||
            (add(s, "load_rigid", darray(g->strip_load, n)) &&
             add(s, "load", darray(f->strip_load, n))));
}

/* One entry per station: the aerodynamic loads in body axes (y, shear,
 * bending, torque: the first keys, unchanged) and local axes, then the
 * totals (aerodynamic + weight + point loads) when the structure's loads are
 * known. */
static cJSON *section_array(const fv_case *c, const fv_mesh *m, const fv_coupled_result *r, int rigid)
{
    fv_section_station *a = calloc(2 * ((size_t)m->nb + 1), sizeof *a), *t = a ? a + m->nb + 1 : NULL;
    fv_error e;
    int has_total = 0;
    if (!a || fv_coupled_section_loads(c, m, r, rigid, a, t, &has_total, &e) != FV_OK) {
        free(a);
        return cJSON_CreateNull(); /* not computable (failed run): null, not zeros */
    }
    cJSON *arr = fvio_section_array(a, has_total ? t : NULL, m->nb + 1, put);
    free(a);
    return arr;
}

/* Section loads, flexible and rigid side by side. */
static int add_section_loads(cJSON *root, const fv_case *c, const fv_mesh *m, const fv_coupled_result *r)
{
    double f = fv_section_axis_fraction(c);
    put(root, "section_axis_chord_fraction", m->ea_row >= 0 ? NAN : f);
    cJSON_AddBoolToObject(root, "section_loads_total", r->has_struct_items);
    if (r->has_struct_items)
        put(root, "section_loads_ramp", r->struct_items_ramp);
    return add(root, "section_loads", section_array(c, m, r, 0)) &&
           add(root, "section_loads_rigid", section_array(c, m, r, 1));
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
    put(root, "CL", r->CL);
    put(root, "CL_rigid", r->CL_rigid);
    put(root, "lift", r->lift);
    put(root, "lift_rigid", r->has_results && !isnan(r->CL_rigid) ? r->rigid.lift : NAN);
    put(root, "CDi", r->CDi);
    put(root, "CDi_rigid", r->has_results && !isnan(r->CL_rigid) ? r->rigid.CDi : NAN);
    ok = ok && add(root, "tip_displacement", vec3(r->tip_displacement));
    put(root, "residual", r->residual);
    put(root, "rel_residual", r->rel_residual);
    put(root, "alpha_deg", r->alpha_deg);
    put(root, "alpha_rigid_deg", r->alpha_rigid_deg);
    put(root, "nz", r->nz);
    if (r->trimmed) {
        put(root, "alpha_trim_deg", r->alpha_deg);
        put(root, "alpha_trim_rigid_deg", r->alpha_rigid_deg);
        put(root, "load_factor", r->load_factor);
    }
    cJSON *tm = ok ? cJSON_CreateObject() : NULL;
    ok = ok && add(root, "timing", tm);
    if (ok) {
        put(tm, "aero_s", r->timing.aero_s);
        put(tm, "structure_s", r->timing.structure_s);
        cJSON_AddNumberToObject(tm, "factorisations", r->timing.factorisations);
        cJSON_AddNumberToObject(tm, "krylov_solves", r->timing.krylov_solves);
        cJSON_AddNumberToObject(tm, "krylov_iterations", r->timing.krylov_iterations);
    }

    cJSON *incs = ok ? add_array(root, "per_increment") : NULL;
    ok = incs != NULL;
    for (int i = 0; ok && i < r->n_increments; i++)
        ok = cJSON_AddItemToArray(incs, increment_entry(&r->increments[i]));
    if (ok && r->has_results)
        ok = add_span(root, r);
    if (ok && r->has_results && m && r->xyz && r->n_nodes == m->n_nodes)
        ok = add_section_loads(root, c, m, r);
    if (ok && r->xyz && m && r->n_nodes == m->n_nodes) {
        cJSON *nodes = add_array(root, "nodes");
        ok = nodes != NULL;
        for (int k = 0; ok && k < r->n_nodes; k++)
            ok = cJSON_AddItemToArray(nodes, vec3(r->xyz + 3 * k));
    }
    if (ok && h) {
        cJSON *hist = add_array(root, "history");
        ok = hist != NULL;
        for (int i = 0; ok && i < h->n; i++)
            ok = cJSON_AddItemToArray(hist, history_entry(&h->items[i]));
    }
    if (!ok) {
        cJSON_Delete(root);
        return NULL;
    }
    return root;
}

int fv_coupled_json(const fv_case *c, const fv_mesh *m, const fv_coupled_result *r,
                    const fv_iteration_log *history, const char *error_msg, char **out, fv_error *err)
{
    if (!c || !r || !out)
        return fv_fail(err, FV_ERR_INVALID, "fv_coupled_json: NULL argument");
    *out = NULL;
    cJSON *root = build(c, m, r, history, error_msg);
    char *text = root ? cJSON_Print(root) : NULL;
    cJSON_Delete(root);
    /* copied so that the caller frees it with free(), whatever cJSON's allocator */
    size_t n = text ? strlen(text) + 1 : 0;
    *out = text ? malloc(n) : NULL;
    if (*out)
        memcpy(*out, text, n);
    cJSON_free(text);
    return *out ? FV_OK : fv_fail(err, FV_ERR_NOMEM, "coupled JSON: building the document");
}

int fv_coupled_write_json(const char *path, const fv_case *c, const fv_mesh *m,
                          const fv_coupled_result *r, const fv_iteration_log *history,
                          const char *error_msg, fv_error *err)
{
    if (!path || !c || !r)
        return fv_fail(err, FV_ERR_INVALID, "fv_coupled_write_json: NULL argument");
    char *text = NULL;
    if (fv_coupled_json(c, m, r, history, error_msg, &text, err) != FV_OK)
        return fv_fail(err, FV_ERR_NOMEM, "%s: building the JSON document", path);
    int rc = fv_output_text(path, text, err);
    free(text);
    return rc;
}
