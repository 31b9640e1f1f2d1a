/* Benchmark: sub-iterations to converge the flexible AE-249/B case
 * (examples/ae249_flexible.json, VLM + beam in process) with constant
 * relaxation (several factors), Aitken and IQN-ILS (without and with reuse
 * of the previous increment's columns), then Aitken and IQN-ILS over other
 * numbers of load increments. Prints tables of iteration counts, results and
 * wall-clock time; registered as a `slow` test that checks only what must
 * hold whatever the machine: every converged run reaches the same
 * equilibrium; Aitken and IQN-ILS need at most 2/3 of the iterations of
 * constant relaxation with the same factor (0.5), and IQN-ILS at most 0.6 of
 * the best constant factor tried. Timings are printed, never checked. */
#include "fvtest.h"
#include "flexvlm/beam.h"
#include "flexvlm/flexvlm.h"
#include "flexvlm/clock.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct {
    const char *label;
    fv_accel kind;
    double w;
    int reuse;
    int increments;  /* 0 = the case's */
} method;

typedef struct {
    int rc, converged, total, n_inc, per_inc[64];
    double CL, CL_rigid, tip, seconds;
} outcome;

static void run_one(const fv_case *c0, const fv_mesh *m, const method *me, outcome *o)
{
    fv_case c;
    fv_error err;
    memset(o, 0, sizeof *o);
    if (fv_case_copy(&c, c0, &err) != FV_OK) {
        o->rc = err.code;
        return;
    }
    c.coupling.acceleration = me->kind;
    c.coupling.relaxation = me->w;
    c.coupling.iqn_reuse = me->reuse;
    c.coupling.max_iterations = 200;
    if (me->increments > 0)
        c.coupling.increments = me->increments;
    fv_solver *s = NULL;
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    fv_coupled_result r;
    memset(&r, 0, sizeof r);
    double t0 = fv_monotonic_seconds();
    int rc = fv_solver_create(&c, m, &s, &err);
    if (rc == FV_OK)
        rc = fv_beam_structure_create(&c, m, NULL, &st, &err);
    if (rc == FV_OK)
        rc = fv_coupled_run(&c, m, fv_aero_solver_fn, s, &st, NULL, &r, &err);
    o->seconds = fv_monotonic_seconds() - t0;
    o->rc = rc;
    if (rc != FV_OK)
        printf("  %s: %s\n", me->label, err.msg);
    o->converged = r.converged;
    o->total = r.total_iterations;
    o->n_inc = r.n_increments < 64 ? r.n_increments : 64;
    for (int i = 0; i < o->n_inc; i++)
        o->per_inc[i] = r.increments[i].iterations;
    o->CL = r.CL;
    o->CL_rigid = r.CL_rigid;
    o->tip = r.tip_displacement[2];
    fv_coupled_result_free(&r);
    if (st.destroy)
        st.destroy(st.ctx);
    if (s)
        fv_solver_destroy(s);
    fv_case_free(&c);
}

static void print_row(const method *me, const outcome *o)
{
    char per[160] = "";
    for (int k = 0; k < o->n_inc; k++) {
        size_t l = strlen(per);
        snprintf(per + l, sizeof per - l, "%s%d", k ? " " : "", o->per_inc[k]);
    }
    printf("%-16s %4d %-5s %6d  %-26s %10.6f %10.6f %9.5f %8.3f\n", me->label, o->n_inc,
           o->converged ? "yes" : "NO", o->total, per, o->CL, o->CL_rigid, o->tip, o->seconds);
    fflush(stdout);
}

int main(void)
{
    static const method methods[] = {
        { "constant w=0.3", FV_ACCEL_CONSTANT, 0.3, 0, 0 },
        { "constant w=0.5", FV_ACCEL_CONSTANT, 0.5, 0, 0 },
        { "constant w=0.7", FV_ACCEL_CONSTANT, 0.7, 0, 0 },
        { "constant w=1.0", FV_ACCEL_CONSTANT, 1.0, 0, 0 },
        { "aitken", FV_ACCEL_AITKEN, 0.5, 0, 0 },
        { "iqn-ils", FV_ACCEL_IQN_ILS, 0.5, 0, 0 },
        { "iqn-ils reuse 1", FV_ACCEL_IQN_ILS, 0.5, 1, 0 },
        { "iqn-ils reuse 3", FV_ACCEL_IQN_ILS, 0.5, 3, 0 },
        { "aitken", FV_ACCEL_AITKEN, 0.5, 0, 1 },
        { "iqn-ils", FV_ACCEL_IQN_ILS, 0.5, 0, 1 },
        { "aitken", FV_ACCEL_AITKEN, 0.5, 0, 2 },
        { "iqn-ils", FV_ACCEL_IQN_ILS, 0.5, 0, 2 },
        { "aitken", FV_ACCEL_AITKEN, 0.5, 0, 8 },
        { "iqn-ils", FV_ACCEL_IQN_ILS, 0.5, 0, 8 },
        { "iqn-ils reuse 1", FV_ACCEL_IQN_ILS, 0.5, 1, 8 },
    };
    enum { NM = sizeof methods / sizeof methods[0], CONST_W05 = 1, AITKEN = 4, IQN = 5, REF = 6 };
    char path[1024];
    fv_case c;
    fv_mesh m;
    fv_error err;
    fvt_source_path("examples/ae249_flexible.json", path, sizeof path);
    if (fv_case_load_file(path, &c, &err) != FV_OK || fv_mesh_build(&c, &m, &err) != FV_OK) {
        fprintf(stderr, "%s: %s\n", path, err.msg);
        return 1;
    }
    printf("flexible AE-249/B, tolerance %.0e, %d x %d panels, at most 200 iterations per increment\n",
           c.coupling.tolerance, m.npc, m.nb);
    printf("%-16s %4s %-5s %6s  %-26s %10s %10s %9s %8s\n", "method", "incs", "conv", "iters",
           "per increment", "CL", "CL_rigid", "tip dz", "time s");
    outcome out[NM];
    for (int i = 0; i < NM; i++) {
        run_one(&c, &m, &methods[i], &out[i]);
        print_row(&methods[i], &out[i]);
    }
    int best_constant = 0;
    for (int i = 0; i < NM; i++)
        if (methods[i].kind == FV_ACCEL_CONSTANT && out[i].converged &&
            (!best_constant || out[i].total < best_constant))
            best_constant = out[i].total;
    FVT_CHECK(out[REF].converged && out[CONST_W05].converged);
    for (int i = 0; i < NM; i++) {
        if (!out[i].converged)
            continue;
        FVT_REL(out[i].CL, out[REF].CL, 5e-5);
        FVT_REL(out[i].tip, out[REF].tip, 5e-5);
    }
    FVT_CHECK(out[AITKEN].converged && 3 * out[AITKEN].total <= 2 * out[CONST_W05].total);
    FVT_CHECK(out[IQN].converged && 3 * out[IQN].total <= 2 * out[CONST_W05].total);
    FVT_CHECK(out[REF].converged && 3 * out[REF].total <= 2 * out[CONST_W05].total);
    FVT_CHECK(10 * out[IQN].total <= 6 * best_constant);
    printf("constant w=0.5: %d iterations, best constant: %d, aitken: %d, iqn-ils: %d\n",
           out[CONST_W05].total, best_constant, out[AITKEN].total, out[IQN].total);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("coupling/bench_accel");
}
