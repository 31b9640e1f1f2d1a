/* CalculiX behind the fv_structure_solver interface. Every solve() runs the
 * complete nonlinear analysis from the undeformed state with the given
 * pressures: exact and simple (CALCULIX.md: *RESTART chains were no faster
 * and grew the disk by ~46 MB per restart). The model deck does not change
 * between calls, so it is rendered once into memory at create time; the step
 * and the loads file are new each call.
 *
 * Increment adaptation: a large-deflection run started at the full load
 * fails, is cut back, fails again... (at 70 % span deflection 1.0 -> 0.5 ->
 * 0.125, ~30 wasted Newton iterations). The outer loop calls with similar
 * loads each time, so the next run starts with the first increment that
 * converged in this one; it grows back (x2) after a run without cut-backs
 * that converged easily (at most 6 iterations per increment). */
#include "fvccx.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    int n_nodes, n_panels;
    double *xyz0;            /* undeformed nodes, 3 n_nodes */
    double *u;               /* scratch displacements, 3 n_nodes */
    char *model;             /* rendered model deck */
    size_t model_len;
    double gravity;          /* m/s^2 along -z at ramp 1 */
    char *ccx_path, *work_base;
    double timeout_s, max_pressure;
    int keep_jobs, threads, nlgeom, adapt;
    double initial_increment;  /* the option: upper bound of next_increment */
    fvccx_stats stats;
} ccx_ctx;

static const char *const LOADS_NAME = "loads.inp";

static char *dup_or_null(const char *s)
{
    if (!s)
        return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static void ctx_destroy(void *p)
{
    ccx_ctx *c = p;
    if (!c)
        return;
    free(c->xyz0);
    free(c->u);
    free(c->model);
    free(c->ccx_path);
    free(c->work_base);
    free(c);
}

static int join(char *path, size_t n, const char *dir, const char *name, fv_error *err)
{
    int w = snprintf(path, n, "%s/%s", dir, name);
    return w < 0 || (size_t)w >= n ? fv_fail(err, FV_ERR_INVALID, "calculix job: path too long: %s", dir) : FV_OK;
}

/* The fixed model text followed by this run's step. */
static int write_deck(const ccx_ctx *c, const char *dir, fv_error *err)
{
    char path[4096];
    if (join(path, sizeof path, dir, "job.inp", err))
        return err ? err->code : FV_ERR_INVALID;
    FILE *f = fopen(path, "w");
    if (!f)
        return fv_fail(err, FV_ERR_IO, "calculix job: cannot write %s", path);
    int rc = fwrite(c->model, 1, c->model_len, f) == c->model_len
                 ? fvccx_write_step(f, c->nlgeom, c->stats.next_increment, LOADS_NAME, err)
                 : fv_fail(err, FV_ERR_IO, "calculix job: write failed: %s", path);
    if (fclose(f) != 0 && rc == FV_OK)
        rc = fv_fail(err, FV_ERR_IO, "calculix job: write failed: %s", path);
    return rc;
}

/* Learns from the .sta file of a successful run (see the top comment). */
static void learn_from_sta(ccx_ctx *c, const char *dir)
{
    char path[4096];
    char *text = NULL;
    fv_error ignore;
    fvccx_sta sta;
    if (join(path, sizeof path, dir, "job.sta", &ignore) || fvccx_read_file(path, &text, &ignore) ||
        fvccx_parse_sta(text, &sta, &ignore)) {
        free(text);
        return;
    }
    free(text);
    c->stats.last_sta = sta;
    c->stats.ccx_iterations += sta.iterations;
    c->stats.ccx_cutbacks += sta.failed_attempts;
    if (!c->adapt || sta.increments < 1 || !(sta.first_increment > 0.0))
        return;
    double next = sta.first_increment;
    if (sta.failed_attempts == 0 && sta.max_iterations <= 6)
        next *= 2.0;
    c->stats.next_increment = next < c->initial_increment ? next : c->initial_increment;
}

static int write_loads(const ccx_ctx *c, const char *dir, const double *dp, double gravity, fv_error *err)
{
    char path[4096];
    if (join(path, sizeof path, dir, LOADS_NAME, err))
        return err ? err->code : FV_ERR_INVALID;
    FILE *f = fopen(path, "w");
    if (!f)
        return fv_fail(err, FV_ERR_IO, "calculix job: cannot write %s", path);
    int rc = fvccx_write_loads(f, c->n_panels, dp, c->max_pressure, gravity, err);
    if (fclose(f) != 0 && rc == FV_OK)
        rc = fv_fail(err, FV_ERR_IO, "calculix job: write failed: %s", path);
    return rc;
}

static int ctx_solve(void *p, const fv_struct_loads *loads, double *xyz_out, fv_error *err)
{
    ccx_ctx *c = p;
    if (!loads || !xyz_out)
        return fv_fail(err, FV_ERR_INVALID, "calculix solve: loads and output are required");
    if (loads->n_nodes != c->n_nodes || loads->n_panels != c->n_panels)
        return fv_fail(err, FV_ERR_INVALID, "loads: %d nodes / %d panels, the shell model has %d / %d",
                       loads->n_nodes, loads->n_panels, c->n_nodes, c->n_panels);
    if (!loads->panel_dp)
        return fv_fail(err, FV_ERR_INVALID, "loads.panel_dp: the CalculiX solver needs panel pressures");
    /* Gravity ramps with the dynamic pressure, as in the beam: the loop's
     * increments are the dissertation's Abaqus step time for all loads. */
    if (!isfinite(loads->ramp) || loads->ramp < 0.0)
        return fv_fail(err, FV_ERR_INVALID, "loads.ramp: must be finite and >= 0 (got %g)", loads->ramp);
    double gravity = c->gravity * loads->ramp;
    /* Check the loads before creating anything on disk. */
    int rc = fvccx_write_loads(NULL, c->n_panels, loads->panel_dp, c->max_pressure, gravity, err);
    if (rc)
        return rc;

    char dir[4096];
    rc = fvccx_job_create(c->work_base, dir, sizeof dir, err);
    if (rc)
        return rc;
    rc = write_deck(c, dir, err);
    if (!rc)
        rc = write_loads(c, dir, loads->panel_dp, gravity, err);
    fvccx_run_info info;
    if (!rc)
        rc = fvccx_run(c->ccx_path, dir, "job", c->timeout_s, c->threads, &info, err);
    char *dat = NULL;
    if (!rc) {
        char path[4096];
        rc = join(path, sizeof path, dir, "job.dat", err);
        if (!rc)
            rc = fvccx_read_file(path, &dat, err);
    }
    if (!rc)
        rc = fvccx_parse_displacements(dat, c->n_nodes, c->u, err);
    free(dat);
    if (!rc) {
        learn_from_sta(c, dir);
        for (int k = 0; k < 3 * c->n_nodes; k++)
            xyz_out[k] = c->xyz0[k] + c->u[k];
        c->stats.runs++;
        c->stats.last_seconds = info.seconds;
        c->stats.total_seconds += info.seconds;
    }
    /* A failed job is kept when asked, so its log can be read. */
    if (rc != FV_OK && !c->keep_jobs && err) {
        size_t n = strlen(err->msg);
        snprintf(err->msg + n, sizeof err->msg - n, " (job directory removed; keep_jobs keeps it)");
    }
    if (c->keep_jobs) {
        if (snprintf(c->stats.last_job_dir, sizeof c->stats.last_job_dir, "%s", dir) >=
            (int)sizeof c->stats.last_job_dir)
            c->stats.last_job_dir[0] = '\0'; /* too long to report; still on disk */
    } else {
        c->stats.last_job_dir[0] = '\0';
        fv_error rm;
        if (fvccx_job_remove(dir, &rm) != FV_OK && rc == FV_OK)
            rc = fv_fail(err, rm.code, "%s", rm.msg);
    }
    return rc;
}

int fvccx_structure_create(const fv_case *cs, const fv_mesh *m, const fvccx_options *o, fv_structure_solver *out,
                           fv_error *err)
{
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "calculix: output solver is required");
    memset(out, 0, sizeof *out);
    fvccx_options defaults;
    if (!o) {
        fvccx_options_init(&defaults);
        o = &defaults;
    }
    int rc = fvccx_check_model(cs, m, err);
    if (rc)
        return rc;
    if (!(o->initial_increment > 0.0 && o->initial_increment <= 1.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.initial_increment: must be in (0, 1] (got %g)",
                       o->initial_increment);
    if (!(o->timeout_s > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.timeout: must be > 0 s (got %g)", o->timeout_s);
    if (!(o->max_pressure > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.max_pressure: must be > 0 Pa (got %g)", o->max_pressure);
    if (!(o->gravity_scale >= 0.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.gravity_scale: must be >= 0 (got %g)", o->gravity_scale);

    ccx_ctx *c = calloc(1, sizeof *c);
    if (!c)
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    c->n_nodes = m->n_nodes;
    c->n_panels = m->n_panels;
    c->gravity = cs->structure.gravity * o->gravity_scale;
    c->timeout_s = o->timeout_s;
    c->max_pressure = o->max_pressure;
    c->keep_jobs = o->keep_jobs;
    c->threads = o->threads > 0 ? o->threads : 1;
    c->nlgeom = o->nlgeom;
    c->adapt = o->adapt_increment;
    c->initial_increment = o->initial_increment;
    c->stats.next_increment = o->initial_increment;
    c->xyz0 = malloc(3 * (size_t)m->n_nodes * sizeof *c->xyz0);
    c->u = malloc(3 * (size_t)m->n_nodes * sizeof *c->u);
    c->ccx_path = dup_or_null(o->ccx_path ? o->ccx_path : "ccx");
    c->work_base = dup_or_null(o->work_base);
    if (!c->xyz0 || !c->u || !c->ccx_path || (o->work_base && !c->work_base)) {
        ctx_destroy(c);
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    }
    memcpy(c->xyz0, m->xyz, 3 * (size_t)m->n_nodes * sizeof *c->xyz0);

    FILE *f = open_memstream(&c->model, &c->model_len);
    if (!f) {
        ctx_destroy(c);
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver: model buffer");
    }
    rc = fvccx_write_model_data(f, cs, m, err);
    if (fclose(f) != 0 && rc == FV_OK)
        rc = fv_fail(err, FV_ERR_NOMEM, "calculix solver: model buffer");
    if (rc) {
        ctx_destroy(c);
        return rc;
    }
    /* Fail early and clearly if ccx is not there, not at the first solve. */
    char prog[4096];
    rc = fvccx_find_program(c->ccx_path, prog, sizeof prog, err);
    if (rc) {
        ctx_destroy(c);
        return rc;
    }
    out->name = "calculix";
    out->ctx = c;
    out->solve = ctx_solve;
    out->destroy = ctx_destroy;
    return FV_OK;
}

int fvccx_structure_stats(const fv_structure_solver *s, fvccx_stats *out, fv_error *err)
{
    if (!s || !out || s->solve != ctx_solve || !s->ctx)
        return fv_fail(err, FV_ERR_INVALID, "calculix stats: not a CalculiX structure solver");
    *out = ((const ccx_ctx *)s->ctx)->stats;
    return FV_OK;
}
