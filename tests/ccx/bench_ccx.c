/* Benchmark (prints figures, asserts only that the runs succeed): wall-clock
 * time of one CalculiX run of the AE-249 plate per mesh, for a small load
 * (one increment) and a large one (tip ~70 % of the span, twice: the second
 * run starts with the adapted increment), with ccx's Newton iteration
 * counts. Labelled slow. */
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include <stdlib.h>

static void bench(int npc, int nb, double q, int runs)
{
    plate p;
    FVT_CHECK(plate_build(&p, npc, nb, 0.33) == 0);
    fvccx_options o;
    fvccx_options_init(&o);
    fv_structure_solver s;
    fv_error err;
    if (fvccx_structure_create(&p.c, &p.m, &o, &s, &err) != FV_OK) {
        FVT_CHECK(0);
        plate_free(&p);
        return;
    }
    double *dps = malloc((size_t)p.m.n_panels * sizeof *dps);
    double *xyz = malloc(3 * (size_t)p.m.n_nodes * sizeof *xyz);
    for (int k = 0; k < p.m.n_panels; k++)
        dps[k] = q;
    fv_struct_loads L = {p.m.n_nodes, p.m.n_panels, p.m.xyz, NULL, dps, 1.0};
    for (int r = 0; r < runs; r++) {
        int rc = s.solve(s.ctx, &L, xyz, &err);
        FVT_CHECK(rc == FV_OK);
        fvccx_stats st;
        fvccx_structure_stats(&s, &st, &err);
        printf("%2d x %-3d dp %6.1f Pa run %d: %7.3f s  tip/span %.4f  increments %d  iterations %3d  "
               "cut-backs %d\n",
               npc, nb, q, r + 1, st.last_seconds, rc ? 0.0 : plate_tip_w(&p, xyz) / PLATE_SPAN,
               st.last_sta.increments, st.last_sta.iterations, st.last_sta.failed_attempts);
    }
    free(dps);
    free(xyz);
    s.destroy(s.ctx);
    plate_free(&p);
}

int main(void)
{
    bench(4, 10, 2.0, 2);
    bench(6, 20, 2.0, 2);
    bench(16, 64, 2.0, 1);
    bench(4, 10, 600.0, 2);
    bench(6, 20, 600.0, 2);
    return fvt_finish("bench_ccx");
}
