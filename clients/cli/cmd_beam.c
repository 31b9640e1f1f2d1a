/* `flexvlm beam CASE.json --loads LOADS.json [--json OUT] [--quiet]`: the
 * structural-only mode of the built-in nonlinear beam, for checking the model
 * on its own: the case's wing and `structure` section make the beam (as the
 * coupled run does), the loads file gives forces at aerodynamic nodes and/or
 * forces and moments at beam nodes (format in docs/BEAM.md), one static
 * solve, and the beam node displacements/rotations and the deformed
 * aerodynamic nodes come out as JSON. Exit status: 0 converged, 1 failed
 * (message on stderr; the JSON, if asked for, still holds the state reached),
 * 2 bad usage, case, loads file or output path (checked before the solve). */
#include "flexvlm_intree/validated.h"
#include "beam_loads.h"
#include "commands.h"
#include "fvargs.h"
#include "json_get.h"
#include "report.h"

#include "flexvlm/flexvlm.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *case_path, *loads_path, *json_path;
    int quiet;
} options;

typedef fvcli_beam_loads loads_in;

static fva_result parse_args(int argc, char **argv, options *o)
{
    memset(o, 0, sizeof *o);
    const fva_option opts[] = {
        {.name = "--loads", .kind = FVA_STRING, .target = &o->loads_path, .metavar = "FILE", .flags = FVA_REQUIRED,
         .help = "forces at aerodynamic nodes and/or forces and moments at beam nodes (docs/BEAM.md)"},
        {.name = "--json", .kind = FVA_STRING, .target = &o->json_path, .metavar = "FILE",
         .help = "write displacements and rotations as JSON to FILE ('-' = standard output)"},
        {.name = "--quiet", .kind = FVA_FLAG, .target = &o->quiet, .help = "no summary on standard output"},
        {.kind = FVA_END},
    };
    const fva_positional pos[] = {{"CASE.json", &o->case_path, 1}, {NULL, NULL, 0}};
    const fva_spec spec = {.program = "flexvlm beam", .synopsis = "CASE.json --loads LOADS.json [options]",
                           .about = "Static solve of the case's nonlinear beam (structure.model \"beam\") under given loads.",
                           .positional = pos, .groups = {opts}};
    return fva_parse(&spec, argc, argv);
}

/* Bounds that keep every load the beam sees finite: a component above 1e15
 * N (N m) is a unit slip, not a wing load, and the sums of at most a file's
 * worth of them stay far from overflow; a gravity scale is a load factor,
 * and the weight times 1e6 is still finite for any mass the case accepts. */
#define LOAD_MAX 1e15
#define GRAVITY_SCALE_MAX 1e6

/* A [x, y, z] array of finite numbers of at most LOAD_MAX. */
static int vec3(const cJSON *v, const char *where, double out[3], fv_error *e)
{
    if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) != 3)
        return fv_fail(e, FV_ERR_PARSE, "loads: %s: must be an array of 3 numbers", where);
    for (int k = 0; k < 3; k++) {
        const cJSON *x = cJSON_GetArrayItem(v, k);
        if (!cJSON_IsNumber(x))
            return fv_fail(e, FV_ERR_PARSE, "loads: %s[%d]: not a number", where, k);
        if (fabs(x->valuedouble) > LOAD_MAX)
            return fv_fail(e, FV_ERR_PARSE, "loads: %s[%d]: %g is beyond +-%g", where, k, x->valuedouble, LOAD_MAX);
        out[k] = x->valuedouble;
    }
    return FV_OK;
}

static int node_index(const cJSON *item, const char *where, int n, fv_error *e)
{
    const cJSON *k = cJSON_GetObjectItemCaseSensitive(item, "node");
    if (!cJSON_IsNumber(k) || k->valuedouble != floor(k->valuedouble) || k->valuedouble < 0 || k->valuedouble >= n)
        return fv_fail(e, FV_ERR_PARSE, "loads: %s.node: must be an integer in 0..%d", where, n - 1), -1;
    return (int)k->valuedouble;
}

/* item's [x, y, z] key, when given, added to sum. */
static int add_vec3(const cJSON *item, const char *where, const char *key, double sum[3], fv_error *e)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(item, key);
    if (!v)
        return FV_OK;
    char w[96];
    snprintf(w, sizeof w, "%s.%s", where, key);
    double x[3];
    int rc = vec3(v, w, x, e);
    if (!rc)
        for (int i = 0; i < 3; i++)
            sum[i] += x[i];
    return rc;
}

static int add_entry(const cJSON *item, const char *where, int n, double *force, double *moment, fv_error *e)
{
    for (const cJSON *m = item->child; m; m = m->next)
        if (strcmp(m->string, "node") && strcmp(m->string, "force") && (!moment || strcmp(m->string, "moment")))
            return fv_fail(e, FV_ERR_PARSE, "loads: %s: unknown key \"%s\"", where, m->string);
    int k = node_index(item, where, n, e);
    if (k < 0)
        return FV_ERR_PARSE;
    int rc = add_vec3(item, where, "force", &force[3 * k], e);
    if (!rc && moment)
        rc = add_vec3(item, where, "moment", &moment[3 * k], e);
    return rc;
}

static int parse_members(const cJSON *root, int n_aero, int n_beam, fvcli_beam_loads *L, fv_error *e)
{
    int rc = FV_OK;
    char where[64];
    for (const cJSON *m = root->child; m && !rc; m = m->next) {
        if (!strcmp(m->string, "node_forces")) {
            if (!cJSON_IsArray(m) || cJSON_GetArraySize(m) != n_aero)
                return fv_fail(e, FV_ERR_PARSE,
                               "loads: node_forces: must hold %d [fx, fy, fz] (one per aerodynamic node)", n_aero);
            int p = 0;
            for (const cJSON *v = m->child; v && !rc; v = v->next, p++) {
                double f[3];
                snprintf(where, sizeof where, "node_forces[%d]", p);
                if (!(rc = vec3(v, where, f, e)))
                    for (int i = 0; i < 3; i++)
                        L->aero_force[3 * p + i] += f[i];
            }
        } else if (!strcmp(m->string, "aero_node_loads") || !strcmp(m->string, "beam_node_loads")) {
            int beam = m->string[0] == 'b';
            if (!cJSON_IsArray(m))
                return fv_fail(e, FV_ERR_PARSE, "loads: %s: must be an array of {\"node\", ...}", m->string);
            int p = 0;
            for (const cJSON *v = m->child; v && !rc; v = v->next, p++) {
                snprintf(where, sizeof where, "%s[%d]", m->string, p);
                if (!cJSON_IsObject(v))
                    rc = fv_fail(e, FV_ERR_PARSE, "loads: %s: must be an object", where);
                else
                    rc = beam ? add_entry(v, where, n_beam, L->beam_force, L->beam_moment, e)
                              : add_entry(v, where, n_aero, L->aero_force, NULL, e);
            }
        } else if (!strcmp(m->string, "gravity_scale")) {
            if (!cJSON_IsNumber(m))
                rc = fv_fail(e, FV_ERR_PARSE, "loads: gravity_scale: must be a number");
            else if (fabs(m->valuedouble) > GRAVITY_SCALE_MAX)
                rc = fv_fail(e, FV_ERR_PARSE, "loads: gravity_scale: %g is beyond +-%g (a load factor on the weight)",
                             m->valuedouble, GRAVITY_SCALE_MAX);
            else
                L->gravity_scale = m->valuedouble;
        } else if (!strcmp(m->string, "steps")) {
            if (!cJSON_IsNumber(m) || m->valuedouble != floor(m->valuedouble) || m->valuedouble < 1 ||
                m->valuedouble > 1e6)
                rc = fv_fail(e, FV_ERR_PARSE, "loads: steps: must be an integer in 1..1000000");
            else
                L->steps = (int)m->valuedouble;
        } else if (!strcmp(m->string, "description")) {
            if (!cJSON_IsString(m))
                rc = fv_fail(e, FV_ERR_PARSE, "loads: description: must be a string");
        } else {
            rc = fv_fail(e, FV_ERR_PARSE, "loads: unknown key \"%s\"", m->string);
        }
    }
    return rc;
}

int fvcli_beam_loads_parse(const char *text, int n_aero, int n_beam, fvcli_beam_loads *L, fv_error *e)
{
    /* The one JSON reader of every file: line and column, duplicate keys,
     * NaN, \u0000 and numbers beyond a double refused by key. */
    cJSON *root = NULL;
    int rc = fvj_parse(text, "loads", "", &root, e);
    if (rc)
        return rc;
    L->gravity_scale = 1.0;
    L->steps = 1;
    rc = cJSON_IsObject(root) ? parse_members(root, n_aero, n_beam, L, e)
                              : fv_fail(e, FV_ERR_PARSE, "loads: the top level must be a JSON object");
    cJSON_Delete(root);
    return rc;
}

static cJSON *vec_json(const double v[3]) { return cJSON_CreateDoubleArray(v, 3); }

static cJSON *result_json(const fv_case *c, const fv_structure_solver *s, const fv_mesh *m, const double *xyz,
                          int rc, const fv_error *e)
{
    const fv_beam *b = fv_beam_structure_beam(s);
    const fv_beam_report *rep = fv_beam_last_report(b);
    int n = fv_beam_n_nodes(b);
    cJSON *j = cJSON_CreateObject();
    cJSON_AddStringToObject(j, "case", c->name);
    cJSON_AddBoolToObject(j, "converged", rc == FV_OK);
    if (rc)
        cJSON_AddStringToObject(j, "error", e->msg);
    cJSON_AddNumberToObject(j, "load_reached", rep->load_reached);
    cJSON_AddNumberToObject(j, "steps", rep->steps);
    cJSON_AddNumberToObject(j, "iterations", rep->iterations);
    cJSON_AddNumberToObject(j, "cutbacks", rep->cutbacks);
    cJSON_AddNumberToObject(j, "residual", rep->residual);
    cJSON_AddNumberToObject(j, "strain_energy", fv_beam_strain_energy(b));
    double u[3], r[3], x[3];
    fv_beam_node_displacement(b, n - 1, u);
    fv_beam_node_rotation(b, n - 1, r);
    cJSON_AddItemToObject(j, "tip_displacement", vec_json(u));
    cJSON_AddItemToObject(j, "tip_rotation", vec_json(r));
    cJSON *bn = cJSON_AddArrayToObject(j, "beam_nodes");
    for (int k = 0; k < n; k++) {
        cJSON *o = cJSON_CreateObject();
        fv_beam_node_position(b, k, x);
        fv_beam_node_displacement(b, k, u);
        fv_beam_node_rotation(b, k, r);
        cJSON_AddNumberToObject(o, "node", k);
        cJSON_AddItemToObject(o, "xyz", vec_json(x));
        cJSON_AddItemToObject(o, "displacement", vec_json(u));
        cJSON_AddItemToObject(o, "rotation", vec_json(r));
        cJSON_AddItemToArray(bn, o);
    }
    cJSON *st = cJSON_AddArrayToObject(j, "station_nodes");
    for (int i = 0; i <= m->nb; i++)
        cJSON_AddItemToArray(st, cJSON_CreateNumber(fv_beam_structure_station_node(s, i)));
    cJSON *an = cJSON_AddArrayToObject(j, "aero_node_displacements");
    for (int p = 0; p < m->n_nodes; p++) {
        double d[3] = {xyz[3 * p] - m->xyz[3 * p], xyz[3 * p + 1] - m->xyz[3 * p + 1], xyz[3 * p + 2] - m->xyz[3 * p + 2]};
        cJSON_AddItemToArray(an, vec_json(d));
    }
    return j;
}

static int write_json(const char *path, cJSON *j, fv_error *e)
{
    char *text = cJSON_Print(j);
    if (!text)
        return fv_fail(e, FV_ERR_NOMEM, "--json %s: out of memory", path);
    int rc = fv_output_text(path, text, e);
    free(text);
    return rc;
}

/* The loads file (its text freed here): the three load arrays allocated,
 * zeroed and filled; a message of the file's prefixed with its path. */
static int read_loads(const char *path, int n_aero, int n_beam, loads_in *L, fv_error *e)
{
    L->aero_force = calloc((size_t)3 * n_aero, sizeof(double));
    L->beam_force = calloc((size_t)3 * n_beam, sizeof(double));
    L->beam_moment = calloc((size_t)3 * n_beam, sizeof(double));
    if (!L->aero_force || !L->beam_force || !L->beam_moment)
        return fv_fail(e, FV_ERR_NOMEM, "beam loads");
    char *text = NULL;
    int rc = fv_read_text_file(path, (size_t)64 << 20, &text, e);
    if (!rc && (rc = fvcli_beam_loads_parse(text, n_aero, n_beam, L, e)) != FV_OK) {
        char msg[FV_ERROR_MSG_LEN];
        snprintf(msg, sizeof msg, "%s", e->msg);
        fv_fail(e, e->code, "%s: %s", path, msg);
    }
    free(text);
    return rc;
}

static void print_report(const options *o, const fv_case *c, const fv_structure_solver *s, int rc)
{
    const fv_beam *b = fv_beam_structure_beam(s);
    const fv_beam_report *rep = fv_beam_last_report(b);
    int nbeam = fv_beam_n_nodes(b);
    double u[3], r[3];
    fv_beam_structure_tip_displacement(s, u);
    fv_beam_node_rotation(b, nbeam - 1, r);
    printf("flexvlm beam: %s (%s), %d beam nodes, loads %s\n", c->name, o->case_path, nbeam, o->loads_path);
    printf("  %s: %d load steps, %d Newton iterations, %d cut-backs, load reached %.6g\n",
           rc == FV_OK ? "converged" : "FAILED", rep->steps, rep->iterations, rep->cutbacks, rep->load_reached);
    printf("  tip displacement  %.6e %.6e %.6e m\n", u[0], u[1], u[2]);
    printf("  tip rotation      %.6e %.6e %.6e rad\n", r[0], r[1], r[2]);
}

int cli_cmd_beam(int argc, char **argv)
{
    options o;
    fva_result a = parse_args(argc, argv, &o);
    if (a != FVA_PARSED)
        return fva_exit_status(a);
    if (o.json_path && !strcmp(o.json_path, "-"))
        o.quiet = 1;
    fv_error e;
    fv_error_clear(&e);
    fv_case c;
    fv_mesh m;
    fv_structure_solver s;
    loads_in L = {0};
    double *xyz = NULL;
    int have_case = 0, have_mesh = 0, have_s = 0, status = 1, bad_input = 1;
    memset(&s, 0, sizeof s);
    const char *inputs[] = {o.case_path, o.loads_path, NULL};

    if (fv_case_load_file(o.case_path, &c, &e) != FV_OK)
        goto fail;
    have_case = 1;
    if (o.json_path && fv_output_check("--json", o.json_path, inputs, &e) != FV_OK)
        goto fail;
    if (!c.has_structure || c.structure.model != FV_STRUCT_BEAM) {
        fv_fail(&e, FV_ERR_INVALID, "%s: structure.model must be \"beam\"", o.case_path);
        goto fail;
    }
    if (fv_mesh_build_validated(&c, &m, &e) != FV_OK)
        goto fail;
    have_mesh = 1;
    if (fv_beam_structure_create(&c, &m, NULL, &s, &e) != FV_OK)
        goto fail;
    have_s = 1;
    fv_beam *b = fv_beam_structure_beam(&s);
    int nbeam = fv_beam_n_nodes(b);
    xyz = malloc(sizeof(double) * 3 * (size_t)m.n_nodes);
    if (!xyz) {
        fv_fail(&e, FV_ERR_NOMEM, "beam loads");
        goto fail;
    }
    if (read_loads(o.loads_path, m.n_nodes, nbeam, &L, &e) != FV_OK)
        goto fail;
    bad_input = 0;
    if (L.steps > 1) {
        fv_beam_options opt;
        fv_beam_options_default(&opt);
        opt.initial_steps = L.steps;
        if (fv_beam_set_options(b, &opt, &e) != FV_OK)
            goto fail;
    }
    fv_struct_loads aero = {.n_nodes = m.n_nodes, .n_panels = m.n_panels, .xyz = m.xyz,
                            .node_force = L.aero_force, .ramp = L.gravity_scale};
    int rc = fv_beam_structure_solve_extra(&s, &aero, L.beam_force, L.beam_moment, xyz, &e);
    if (!o.quiet)
        print_report(&o, &c, &s, rc);
    if (o.json_path) {
        cJSON *j = result_json(&c, &s, &m, xyz, rc, &e);
        fv_error we;
        int bad = !j ? fv_fail(&we, FV_ERR_NOMEM, "--json: out of memory") : write_json(o.json_path, j, &we);
        cJSON_Delete(j);
        if (bad) {
            fprintf(stderr, "flexvlm beam: %s\n", we.msg);
            if (rc == FV_OK) {
                status = 1;
                goto done;
            }
        }
    }
    if (rc != FV_OK)
        goto fail;
    status = 0;
    goto done;
fail:
    fva_error("flexvlm beam", NULL, e.msg);
    status = bad_input ? 2 : 1;
done:
    free(xyz);
    free(L.aero_force);
    free(L.beam_force);
    free(L.beam_moment);
    if (have_s)
        s.destroy(s.ctx);
    if (have_mesh)
        fv_mesh_free(&m);
    if (have_case)
        fv_case_free(&c);
    return status;
}
