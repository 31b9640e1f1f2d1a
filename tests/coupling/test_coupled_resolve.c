/* The Krylov re-solve inside a coupled run: the HALE wing of
 * examples/hale_4096.json at 8 x 32 panels (fast), run with solver.resolve
 * "auto", "krylov" and "refactor". The converged tip displacements agree to
 * 1e-8 m (the promise; the coupling tolerance is 1e-6 relative, so
 * only the last bits of the aero solves differ), the automatic run
 * factorises less often than it solves, and the timing counters add up. */
#include "fvtest.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static int run(const fv_case *c0, fv_resolve_mode mode, fv_coupled_result *r)
{
    fv_case c = *c0;
    c.solver.resolve = mode;
    fv_error err;
    fv_mesh m;
    fv_solver *s = NULL;
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    memset(r, 0, sizeof *r);
    int rc = fv_mesh_build(&c, &m, &err);
    if (rc == FV_OK)
        rc = fv_solver_create(&c, &m, &s, &err);
    if (rc == FV_OK)
        rc = fv_beam_structure_create(&c, &m, NULL, &st, &err);
    if (rc == FV_OK)
        rc = fv_coupled_run(&c, &m, fv_aero_solver_fn, s, &st, NULL, r, &err);
    if (rc)
        fprintf(stderr, "run: %s\n", err.msg);
    if (st.destroy)
        st.destroy(st.ctx);
    fv_solver_destroy(s);
    fv_mesh_free(&m);
    return rc;
}

int main(void)
{
    char path[1024];
    fv_case c;
    fv_error err;
    fvt_source_path("examples/hale_4096.json", path, sizeof path);
    if (fv_case_load_file(path, &c, &err) != FV_OK) {
        fprintf(stderr, "%s: %s\n", path, err.msg);
        return 1;
    }
    c.n_chord = 8;
    c.regions[0].n_span = 32;
    c.structure.elements = 32; /* one per strip, as the full case has */
    fv_coupled_result ra, rk, rf;
    FVT_CHECK(run(&c, FV_RESOLVE_AUTO, &ra) == FV_OK);
    FVT_CHECK(run(&c, FV_RESOLVE_KRYLOV, &rk) == FV_OK);
    FVT_CHECK(run(&c, FV_RESOLVE_REFACTOR, &rf) == FV_OK);
    printf("tip z: auto %.12f krylov %.12f refactor %.12f m\n", ra.tip_displacement[2],
           rk.tip_displacement[2], rf.tip_displacement[2]);
    printf("auto: %d factorisations, %d Krylov solves (%d steps); refactor: %d factorisations; "
           "iterations %d / %d / %d\n", ra.timing.factorisations, ra.timing.krylov_solves,
           ra.timing.krylov_iterations, rf.timing.factorisations, ra.total_iterations,
           rk.total_iterations, rf.total_iterations);
    FVT_CHECK(ra.converged && rk.converged && rf.converged);
    FVT_CHECK(rf.tip_displacement[2] > 1.0); /* a clear deflection (~3 m) */
    for (int k = 0; k < 3; k++) {
        FVT_NEAR(ra.tip_displacement[k], rf.tip_displacement[k], 1e-8);
        FVT_NEAR(rk.tip_displacement[k], rf.tip_displacement[k], 1e-8);
    }
    FVT_REL(ra.CL, rf.CL, 1e-9);
    /* refactor: every aero call on new nodes factorises, nothing else */
    FVT_CHECK(rf.timing.krylov_solves == 0 && rf.timing.krylov_iterations == 0);
    FVT_CHECK(rf.timing.factorisations == rf.total_iterations); /* rigid + iterations 2.. */
    /* krylov: one factorisation (the rigid solve) unless GMRES failed */
    FVT_CHECK(rk.timing.krylov_solves >= 1 && rk.timing.factorisations < rf.timing.factorisations);
    FVT_CHECK(ra.timing.factorisations + ra.timing.krylov_solves >= ra.total_iterations - 1);
    FVT_CHECK(ra.timing.krylov_solves >= 1);
    FVT_CHECK(ra.timing.aero_s > 0.0 && ra.timing.structure_s > 0.0);
    fv_coupled_result_free(&ra);
    fv_coupled_result_free(&rk);
    fv_coupled_result_free(&rf);
    fv_case_free(&c);
    return fvt_finish("coupling_resolve");
}
