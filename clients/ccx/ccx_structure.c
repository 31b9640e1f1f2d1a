/* CalculiX behind the fv_structure_solver interface. Every solve() runs the
 * complete nonlinear analysis from the undeformed state with the given
 * pressures: exact and simple (measured while this client was written:
 * *RESTART chains were no faster and grew the disk by ~46 MB per restart). The model deck does not change
 * between calls, so it is rendered once into memory at create time; the step
 * and the loads file are new each call.
 *
 * Increment adaptation: a large-deflection run started at the full load
 * fails, is cut back, fails again... (at 70 % span deflection 1.0 -> 0.5 ->
 * 0.125, ~30 wasted Newton iterations). The outer loop calls with similar
 * loads each time, so the next run starts with the first increment that
 * converged in this one; it grows back (x2) after a run without cut-backs
 * that converged easily (at most 6 iterations per increment). */
#include "ccx_model.h"
#include "flexvlm/io.h"
#include "fvccx.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct {
    int n_nodes, n_panels;
    double *xyz0;            /* undeformed nodes, 3 n_nodes */
    double *u;               /* scratch displacements, 3 n_nodes */
    char *model;             /* rendered model deck */
    size_t model_len;
    char *modal;             /* the plate's linear modal model, undeformed (ballast bodies) */
    size_t modal_len;
    double *last_xyz;        /* shape of the last successful solve, 3 n_nodes */
    fv_case case_copy;       /* the plate's case and mesh: the deformed modal model */
    fv_mesh mesh_copy;
    int have_copies;
    double gravity;          /* m/s^2 along -z at ramp 1 */
    double gravity_scale;    /* the option: the section loads' weight follows it */
    char *ccx_path, *work_base;
    double timeout_s, max_pressure;
    int keep_jobs, threads, nlgeom, adapt;
    double initial_increment;  /* the option: upper bound of next_increment */
    int has_density;         /* every used section has a density: modes possible */
    double *last_dp;         /* pressures of the last successful solve, n_panels */
    double *point_force;     /* case point loads at their nearest nodes, 3 n_nodes; NULL if none */
    double last_ramp;        /* and its ramp; -1 before the first solve */
    fvccx_user *user;        /* the user's model (structure.input); NULL: the plate */
    double *last_force;      /* user model: node forces of the last successful solve, 3 n_nodes */
    fvccx_stats stats;
} ccx_ctx;

static const char *const LOADS_NAME = "loads.inp";

/* The section loads' structural items are the case's, as this deck applies
 * them (fv_section_structure_items), with the weight the deck carries:
 * case gravity times calculix.gravity_scale. */
static int ctx_section_items(void *p, const fv_case *cs, const fv_mesh *m, const double *xyz, double ramp,
                             fv_section_item *items, int cap, int *n, fv_error *err)
{
    const ccx_ctx *c = p;
    return fv_section_structure_items(cs, m, xyz, ramp, c->gravity_scale, items, cap, n, err);
}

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
    free(c->last_dp);
    free(c->point_force);
    free(c->last_force);
    free(c->last_xyz);
    fvccx_user_destroy(c->user);
    free(c->model);
    free(c->modal);
    if (c->have_copies) {
        fv_case_free(&c->case_copy);
        fv_mesh_free(&c->mesh_copy);
    }
    free(c->ccx_path);
    free(c->work_base);
    free(c);
}

static int join(char *path, size_t n, const char *dir, const char *name, fv_error *err)
{
    int w = snprintf(path, n, "%s/%s", dir, name);
    return w < 0 || (size_t)w >= n ? fv_fail(err, FV_ERR_INVALID, "calculix job: path too long: %s", dir) : FV_OK;
}

/* The model text (model, or the static model for NULL) followed by this
 * run's steps: the static step with the loads unless there are none to
 * apply (preload = 0), then, for n_modes > 0, the frequency step
 * (PERTURBATION about the static state). */
static int write_deck(const ccx_ctx *c, const char *dir, const char *model, size_t model_len, int preload,
                      int n_modes, fv_error *err)
{
    if (!model) {
        model = c->model;
        model_len = c->model_len;
    }
    char path[4096];
    if (join(path, sizeof path, dir, "job.inp", err))
        return err ? err->code : FV_ERR_INVALID;
    FILE *f = fopen(path, "w");
    if (!f)
        return fv_fail(err, FV_ERR_IO, "calculix job: cannot write %s", path);
    int rc = fwrite(model, 1, model_len, f) == model_len
                 ? FV_OK
                 : fv_fail(err, FV_ERR_IO, "calculix job: write failed: %s", path);
    const char *nset = c->user ? fvccx_user_nset(c->user) : "NALL";
    if (!rc && preload)
        rc = fvccx_write_step_set(f, c->nlgeom, c->stats.next_increment, LOADS_NAME, nset, err);
    if (!rc && n_modes > 0)
        rc = fvccx_write_frequency_step_set(f, n_modes, preload, nset, err);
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

/* Pressures (plate) or node forces (user model: load) and gravity as given,
 * point loads with the gravity's ramp. */
static int write_loads(const ccx_ctx *c, const char *dir, const double *load, double gravity, double ramp,
                       fv_error *err)
{
    const double *dp = load;
    char path[4096];
    if (join(path, sizeof path, dir, LOADS_NAME, err))
        return err ? err->code : FV_ERR_INVALID;
    FILE *f = fopen(path, "w");
    if (!f)
        return fv_fail(err, FV_ERR_IO, "calculix job: cannot write %s", path);
    int rc = c->user ? fvccx_user_write_loads(c->user, f, load, gravity, err)
                     : fvccx_write_loads(f, c->n_panels, dp, c->max_pressure, gravity, err);
    if (rc == FV_OK)
        rc = fvccx_write_point_loads(f, c->n_nodes, c->point_force, ramp, err);
    if (fclose(f) != 0 && rc == FV_OK)
        rc = fv_fail(err, FV_ERR_IO, "calculix job: write failed: %s", path);
    return rc;
}

static int any_load(const ccx_ctx *c, const double *load, double gravity, double ramp)
{
    if (gravity > 0.0 || (c->point_force && ramp > 0.0))
        return 1;
    int n = c->user ? 3 * c->n_nodes : c->n_panels;
    for (int p = 0; p < n; p++)
        if (load[p] != 0.0)
            return 1;
    return 0;
}

/* The user's model file, linked into the job folder as model.inp. */
static int link_model(const ccx_ctx *c, const char *dir, fv_error *err)
{
    char path[4096];
    if (join(path, sizeof path, dir, "model.inp", err))
        return err ? err->code : FV_ERR_INVALID;
    if (symlink(fvccx_user_path(c->user), path) != 0) {
        int e = errno;
        return fv_fail(err, FV_ERR_IO, "calculix job: cannot link %s: %s", path, strerror(e));
    }
    return FV_OK;
}

/* One ccx job: directory, deck, loads, run, and the .dat text (*dat, the
 * caller frees). dir receives the job directory for finish_job. */
static int run_job(ccx_ctx *c, const char *model, size_t model_len, const double *dp, double gravity, double ramp,
                   int preload, int n_modes, char *dir, size_t n, char **dat, fvccx_run_info *info, fv_error *err)
{
    *dat = NULL;
    int rc = fvccx_job_create(c->work_base, dir, n, err);
    if (rc) {
        dir[0] = '\0';
        return rc;
    }
    rc = c->user ? link_model(c, dir, err) : FV_OK;
    if (!rc)
        rc = write_deck(c, dir, model, model_len, preload, n_modes, err);
    if (!rc && preload)
        rc = write_loads(c, dir, dp, gravity, ramp, err);
    if (!rc)
        rc = fvccx_run(c->ccx_path, dir, "job", c->timeout_s, c->threads, info, err);
    if (!rc) {
        char path[4096];
        rc = join(path, sizeof path, dir, "job.dat", err);
        if (!rc)
            rc = fvccx_read_file(path, dat, err);
    }
    return rc;
}

/* Keeps or removes the job directory; a failed job is kept when asked, so
 * its log can be read. */
static int finish_job(ccx_ctx *c, const char *dir, int rc, fv_error *err)
{
    if (!dir[0])
        return rc;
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

static int check_loads(const ccx_ctx *c, const fv_struct_loads *loads, double *gravity, fv_error *err)
{
    if (loads->n_nodes != c->n_nodes || loads->n_panels != c->n_panels)
        return fv_fail(err, FV_ERR_INVALID, "loads: %d nodes / %d panels, the shell model has %d / %d",
                       loads->n_nodes, loads->n_panels, c->n_nodes, c->n_panels);
    if (c->user) {
        if (!isfinite(loads->ramp) || loads->ramp < 0.0)
            return fv_fail(err, FV_ERR_INVALID, "loads.ramp: must be finite and >= 0 (got %g)", loads->ramp);
        *gravity = c->gravity * loads->ramp;
        return fvccx_user_check_forces(c->user, loads->node_force, err);
    }
    if (!loads->panel_dp)
        return fv_fail(err, FV_ERR_INVALID, "loads.panel_dp: the CalculiX solver needs panel pressures");
    /* Gravity ramps with the dynamic pressure, as in the beam: the loop's
     * increments are the dissertation's Abaqus step time for all loads. */
    if (!isfinite(loads->ramp) || loads->ramp < 0.0)
        return fv_fail(err, FV_ERR_INVALID, "loads.ramp: must be finite and >= 0 (got %g)", loads->ramp);
    *gravity = c->gravity * loads->ramp;
    /* Check the loads before creating anything on disk. */
    return fvccx_write_loads(NULL, c->n_panels, loads->panel_dp, c->max_pressure, *gravity, err);
}

static int ctx_solve(void *p, const fv_struct_loads *loads, double *xyz_out, fv_error *err)
{
    ccx_ctx *c = p;
    if (!loads || !xyz_out)
        return fv_fail(err, FV_ERR_INVALID, "calculix solve: loads and output are required");
    double gravity;
    int rc = check_loads(c, loads, &gravity, err);
    if (rc)
        return rc;

    char dir[4096], *dat = NULL;
    fvccx_run_info info;
    const double *load = c->user ? loads->node_force : loads->panel_dp;
    rc = run_job(c, NULL, 0, load, gravity, loads->ramp, 1, 0, dir, sizeof dir, &dat, &info, err);
    if (!rc)
        rc = c->user ? fvccx_user_displacements(c->user, dat, c->u, err)
                     : fvccx_parse_displacements(dat, c->n_nodes, c->u, err);
    free(dat);
    if (!rc) {
        learn_from_sta(c, dir);
        for (int k = 0; k < 3 * c->n_nodes; k++)
            xyz_out[k] = c->xyz0[k] + c->u[k];
        memcpy(c->last_xyz, xyz_out, 3 * (size_t)c->n_nodes * sizeof *c->last_xyz);
        c->stats.runs++;
        c->stats.last_seconds = info.seconds;
        c->stats.total_seconds += info.seconds;
        if (c->user) {
            memcpy(c->last_force, loads->node_force, 3 * (size_t)c->n_nodes * sizeof *c->last_force);
        } else {
            memcpy(c->last_dp, loads->panel_dp, (size_t)c->n_panels * sizeof *c->last_dp);
        }
        c->last_ramp = loads->ramp;
    }
    return finish_job(c, dir, rc, err);
}

static int modes_checks(fv_structure_solver *s, int n_modes, fv_modes *out, fv_error *err)
{
    if (!s || s->solve != ctx_solve || !s->ctx)
        return fv_fail(err, FV_ERR_INVALID, "calculix modes: not a CalculiX structure solver");
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "calculix modes: output modes are required");
    memset(out, 0, sizeof *out);
    const ccx_ctx *c = s->ctx;
    if (n_modes < 1 || n_modes > FVCCX_MAX_MODES)
        return fv_fail(err, FV_ERR_INVALID, "modes: must be in 1..%d (got %d)", FVCCX_MAX_MODES, n_modes);
    if (!c->has_density)
        return fv_fail(err, FV_ERR_INVALID, "structure.sections[].density: must be > 0 kg/m^3 for modes");
    return FV_OK;
}

/* One modes job on model (NULL: the static model) and its reading; the
 * shape the modes are about is base + the static displacements (zero
 * without a preload) and goes to xyz_static. */
static int modes_job(ccx_ctx *c, const char *model, size_t model_len, const double *dp, double gravity,
                     double ramp, int preload, int n_modes, fv_modes *out, const double *base, double *xyz_static,
                     fv_error *err)
{
    char dir[4096], *dat = NULL;
    fvccx_run_info info;
    int rc = run_job(c, model, model_len, dp, gravity, ramp, preload, n_modes, dir, sizeof dir, &dat, &info, err);
    if (!rc)
        rc = c->user ? fvccx_user_modes(c->user, dat, n_modes, out, c->u, err)
                     : fvccx_parse_modes(dat, c->n_nodes, n_modes, out, c->u, err);
    free(dat);
    if (!rc) {
        c->stats.mode_runs++;
        c->stats.last_seconds = info.seconds;
        c->stats.total_seconds += info.seconds;
        if (xyz_static)
            for (int k = 0; k < 3 * c->n_nodes; k++)
                xyz_static[k] = base[k] + c->u[k];
    }
    rc = finish_job(c, dir, rc, err);
    if (rc)
        fv_modes_free(out);
    return rc;
}

int fvccx_structure_modes(fv_structure_solver *s, const fv_struct_loads *loads, int n_modes, fv_modes *out,
                          double *xyz_static, fv_error *err)
{
    int rc = modes_checks(s, n_modes, out, err);
    if (rc)
        return rc;
    ccx_ctx *c = s->ctx;

    /* The state: the given loads, else those of the last solve, else none. */
    const double *dp = NULL;
    double gravity = 0.0, ramp = 0.0;
    if (loads) {
        rc = check_loads(c, loads, &gravity, err);
        dp = c->user ? loads->node_force : loads->panel_dp;
        ramp = loads->ramp;
    } else if (c->last_ramp >= 0.0) {
        dp = c->user ? c->last_force : c->last_dp;
        ramp = c->last_ramp;
        gravity = c->gravity * ramp;
    }
    if (rc)
        return rc;
    int preload = dp && any_load(c, dp, gravity, ramp);
    /* unloaded: the linear modal model, whose ballast has its inertia */
    const char *model = preload || c->user ? NULL : c->modal;
    return modes_job(c, model, c->modal_len, dp, gravity, ramp, preload, n_modes, out, c->xyz0, xyz_static, err);
}

int fvccx_structure_modes_linear(fv_structure_solver *s, int n_modes, fv_modes *out, double *xyz_shape,
                                 fv_error *err)
{
    int rc = modes_checks(s, n_modes, out, err);
    if (rc)
        return rc;
    ccx_ctx *c = s->ctx;
    if (c->user)
        return fv_fail(err, FV_ERR_INVALID,
                       "flutter.prestress: false (linear modes of the deformed shape) needs the built-in plate; "
                       "structure.input models give the prestressed modes only");
    if (c->last_ramp < 0.0) /* no solve yet: the undeformed shell */
        return modes_job(c, c->modal, c->modal_len, NULL, 0.0, 0.0, 0, n_modes, out, c->xyz0, xyz_shape, err);
    char *model = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&model, &len);
    if (!f)
        return fv_fail(err, FV_ERR_NOMEM, "calculix modes: model buffer");
    rc = fvccx_write_modal_model_data(f, &c->case_copy, &c->mesh_copy, c->last_xyz, err);
    if (fclose(f) != 0 && rc == FV_OK)
        rc = fv_fail(err, FV_ERR_NOMEM, "calculix modes: model buffer");
    if (rc == FV_OK)
        rc = modes_job(c, model, len, NULL, 0.0, 0.0, 0, n_modes, out, c->last_xyz, xyz_shape, err);
    free(model);
    return rc;
}

/* What the user's model needs of the lattice: nodes to map to. */
static int check_user_mesh(const fv_case *cs, const fv_mesh *m, fv_error *err)
{
    if (!m || !m->xyz || m->n_nodes < 1 || m->n_panels < 1)
        return fv_fail(err, FV_ERR_INVALID, "mesh: no nodes");
    if (!cs->has_structure || cs->structure.model != FV_STRUCT_CALCULIX)
        return fv_fail(err, FV_ERR_INVALID, "structure.model: must be \"calculix\" for the ccx solver");
    if (!isfinite(cs->structure.gravity) || cs->structure.gravity < 0.0)
        return fv_fail(err, FV_ERR_INVALID, "structure.gravity: must be >= 0 m/s^2 (got %g)", cs->structure.gravity);
    if (cs->structure.n_point_masses > 0 || cs->structure.n_point_loads > 0)
        return fv_fail(err, FV_ERR_INVALID, "structure.point_masses / point_loads: not with structure.input");
    for (int k = 0; k < 3 * m->n_nodes; k++)
        if (!isfinite(m->xyz[k]))
            return fv_fail(err, FV_ERR_GEOMETRY, "mesh.xyz: node %d has a non-finite coordinate", k / 3 + 1);
    return FV_OK;
}

/* The first "*ERROR" line of the job's ccx.log into msg ("" if none). */
static void first_ccx_error(const char *dir, char *msg, size_t n)
{
    char path[4096], *text = NULL;
    fv_error ignore;
    msg[0] = '\0';
    if (join(path, sizeof path, dir, "ccx.log", &ignore) || fv_read_text_file(path, 0, &text, &ignore))
        return;
    const char *e = strstr(text, "*ERROR");
    /* the line and the next ones up to a blank line (ccx wraps its message
     * and prints the card image it could not read after it) */
    for (int k = 0; e && k < 4; k++) {
        while (*e == ' ' || *e == '\t')
            e++;
        size_t len = strcspn(e, "\n");
        while (len > 0 && (e[len - 1] == '\r' || e[len - 1] == ' '))
            len--;
        size_t used = strlen(msg);
        if (len == 0 || used + len + 2 >= n)
            break;
        snprintf(msg + used, n - used, "%s%.*s", used ? " " : "", (int)len, e);
        e = e[strcspn(e, "\n")] ? e + strcspn(e, "\n") + 1 : NULL;
    }
    free(text);
}

/* The user's model run once with no load before the coupled run: a file
 * ccx rejects (a misspelt keyword, a section without material, ...) or a
 * wetted set that ccx prints differently is a bad input now, with ccx's own
 * words, rather than a failed first iteration. */
static int check_job(ccx_ctx *c, fv_error *err)
{
    char dir[4096], *dat = NULL;
    fvccx_run_info info;
    double zero_gravity = 0.0;
    int rc = run_job(c, NULL, 0, NULL, zero_gravity, 0.0, 1, 0, dir, sizeof dir, &dat, &info, err);
    if (rc && dir[0]) {
        char first[400];
        first_ccx_error(dir, first, sizeof first);
        if (first[0])
            rc = fv_fail(err, FV_ERR_INVALID, "structure.input: ccx rejects %s: %s", fvccx_user_path(c->user), first);
    }
    if (!rc) {
        rc = fvccx_user_displacements(c->user, dat, c->u, err);
        if (rc) {
            char msg[FV_ERROR_MSG_LEN];
            snprintf(msg, sizeof msg, "%s", err ? err->msg : "");
            rc = fv_fail(err, FV_ERR_INVALID, "structure.wetted_nset: the check run of %s: %s",
                         fvccx_user_path(c->user), msg);
        }
    }
    free(dat);
    /* the check run's increments are no guide to the loaded ones */
    return finish_job(c, dir, rc, err);
}

/* The calculix.* options the solver is created with, checked. */
static int check_options(const fvccx_options *o, fv_error *err)
{
    if (!(o->initial_increment > 0.0 && o->initial_increment <= 1.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.initial_increment: must be in (0, 1] (got %g)",
                       o->initial_increment);
    if (!(o->timeout_s > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.timeout: must be > 0 s (got %g)", o->timeout_s);
    if (!(o->max_pressure > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.max_pressure: must be > 0 Pa (got %g)", o->max_pressure);
    if (!(o->gravity_scale >= 0.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.gravity_scale: must be >= 0 (got %g)", o->gravity_scale);
    return FV_OK;
}

/* The solver's state for mesh m, its buffers allocated (user: the user's
 * model, without the plate's section data), the options copied. */
static int ctx_new(const fv_case *cs, const fv_mesh *m, const fvccx_options *o, int user, ccx_ctx **out,
                   fv_error *err)
{
    ccx_ctx *c = calloc(1, sizeof *c);
    if (!c)
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    c->n_nodes = m->n_nodes;
    c->n_panels = m->n_panels;
    c->gravity = cs->structure.gravity * o->gravity_scale * fv_trim_load_factor(cs); /* weight as nz g when trimmed */
    c->gravity_scale = o->gravity_scale;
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
    c->last_dp = calloc((size_t)m->n_panels, sizeof *c->last_dp);
    c->last_ramp = -1.0;
    c->last_xyz = malloc(3 * (size_t)m->n_nodes * sizeof *c->last_xyz);
    if (!c->last_xyz) {
        ctx_destroy(c);
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    }
    if (user) {
        c->last_force = calloc(3 * (size_t)m->n_nodes, sizeof *c->last_force);
        if (!c->last_force) {
            ctx_destroy(c);
            return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
        }
    }
    if (!user && cs->structure.n_point_loads > 0) {
        c->point_force = malloc(3 * (size_t)m->n_nodes * sizeof *c->point_force);
        if (c->point_force && !fvccx_point_load_forces(cs, m, c->point_force)) {
            free(c->point_force); /* all zero: nothing to apply */
            c->point_force = NULL;
        } else if (!c->point_force) {
            ctx_destroy(c);
            return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
        }
    }
    c->has_density = 1; /* the user's model: ccx says if its mass is missing */
    for (int i = 0; !user && i < m->nb; i++)
        if (!(cs->structure.sections[m->strip_region[i]].density > 0.0))
            c->has_density = 0;
    c->ccx_path = dup_or_null(o->ccx_path ? o->ccx_path : "ccx");
    c->work_base = dup_or_null(o->work_base);
    if (!c->xyz0 || !c->u || !c->last_dp || !c->ccx_path || (o->work_base && !c->work_base)) {
        ctx_destroy(c);
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    }
    memcpy(c->xyz0, m->xyz, 3 * (size_t)m->n_nodes * sizeof *c->xyz0);
    *out = c;
    return FV_OK;
}

/* The model deck (and for the plate its undeformed modal deck and the case
 * and mesh copies the deformed one needs; for the user's model its own
 * deck) rendered into c. On failure the caller destroys c. */
static int render_models(ccx_ctx *c, const fv_case *cs, const fv_mesh *m, int user, fv_error *err)
{
    int rc;
    FILE *f = open_memstream(&c->model, &c->model_len);
    if (!f)
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver: model buffer");
    rc = user ? FV_OK : fvccx_write_model_data(f, cs, m, err);
    if (fclose(f) != 0 && rc == FV_OK)
        rc = fv_fail(err, FV_ERR_NOMEM, "calculix solver: model buffer");
    if (!rc && !user) {
        /* the linear modal model of the undeformed plate, and what the
         * deformed one needs */
        f = open_memstream(&c->modal, &c->modal_len);
        rc = f ? fvccx_write_modal_model_data(f, cs, m, NULL, err)
               : fv_fail(err, FV_ERR_NOMEM, "calculix solver: model buffer");
        if (f && fclose(f) != 0 && rc == FV_OK)
            rc = fv_fail(err, FV_ERR_NOMEM, "calculix solver: model buffer");
        if (!rc && !(rc = fv_case_copy(&c->case_copy, cs, err))) {
            if ((rc = fv_mesh_copy(&c->mesh_copy, m, err)))
                fv_case_free(&c->case_copy);
            else
                c->have_copies = 1;
        }
    }
    if (!rc && user) {
        free(c->model);
        c->model = NULL;
        rc = fvccx_user_create(cs, m, &c->user, &c->model, &c->model_len, err);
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
    int user = cs && cs->structure.input[0];
    int rc = user ? check_user_mesh(cs, m, err) : fvccx_check_model(cs, m, err);
    if (!rc)
        rc = check_options(o, err);
    ccx_ctx *c = NULL;
    if (!rc)
        rc = ctx_new(cs, m, o, user, &c, err);
    if (rc)
        return rc;
    rc = render_models(c, cs, m, user, err);
    /* Fail early and clearly if ccx is not there, not at the first solve. */
    char prog[4096];
    if (!rc)
        rc = fvccx_find_program(c->ccx_path, prog, sizeof prog, err);
    if (!rc && user)
        rc = check_job(c, err);
    if (rc) {
        ctx_destroy(c);
        return rc;
    }
    out->name = "calculix";
    out->ctx = c;
    out->solve = ctx_solve;
    out->destroy = ctx_destroy;
    out->section_items = ctx_section_items;
    return FV_OK;
}

int fvccx_structure_stats(const fv_structure_solver *s, fvccx_stats *out, fv_error *err)
{
    if (!s || !out || s->solve != ctx_solve || !s->ctx)
        return fv_fail(err, FV_ERR_INVALID, "calculix stats: not a CalculiX structure solver");
    *out = ((const ccx_ctx *)s->ctx)->stats;
    return FV_OK;
}
