/* Figures, not a timed test: modes of a 64-element beam (Goland), Q(k) of
 * strip theory and a 20-speed x 8-mode p-k (and g) sweep, and the whole
 * `flexvlm flutter` on the Goland case (undeformed, and deformed + compare). */
#define _POSIX_C_SOURCE 200809L
#include "../cli/clirun.h"
#include "fvtest.h"
#include "goland_case.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

static void library(void)
{
    char path[1024];
    fv_case c;
    fv_error err;
    if (fv_case_load_file(fvt_source_path("examples/goland.json", path, sizeof path), &c, &err) != FV_OK) {
        printf("goland.json: %s\n", err.msg);
        fvt_check_(0, __FILE__, __LINE__, "goland.json");
        return;
    }
    c.regions[0].n_span = 32;
    c.structure.elements = 64;
    fv_mesh m;
    fv_structure_solver st;
    fv_modes md;
    fv_gaf g;
    fv_flutter_result r;
    int reps = 20, ok = fv_mesh_build(&c, &m, &err) == FV_OK && fv_beam_structure_create(&c, &m, NULL, &st, &err) == FV_OK;
    double t0 = fv_monotonic_seconds();
    for (int i = 0; ok && i < reps; i++) {
        if (i)
            fv_modes_free(&md);
        ok = fv_beam_structure_modes(&st, 8, &md, &err) == FV_OK;
    }
    double t_modes = (fv_monotonic_seconds() - t0) / reps;
    double ks[FV_FLUTTER_MAX_K];
    int nk = ok ? fv_default_reduced_frequencies(md.omega[7], 0.5 * c.c_ref, 50.0, ks, FV_FLUTTER_MAX_K) : 0;
    ok = ok && fv_gaf_alloc(&g, 8, nk, &err) == FV_OK;
    double t_gaf = 0, t_pk = 0, t_g = 0;
    if (ok) {
        memcpy(g.k, ks, (size_t)nk * sizeof *ks);
        g.b_ref = 0.5 * c.c_ref;
        t0 = fv_monotonic_seconds();
        for (int i = 0; ok && i < reps; i++)
            ok = fv_strip_gaf(NULL, &m, m.xyz, &md, &g, &err) == FV_OK;
        t_gaf = (fv_monotonic_seconds() - t0) / reps;
        fv_flutter_options o;
        fv_flutter_options_default(&o);
        o.density = c.flow.density;
        o.v_min = 50;
        o.v_max = 240;
        o.v_step = 10; /* 20 speeds */
        for (int meth = 0; ok && meth < 2; meth++) {
            o.method = meth ? FV_FLUTTER_G : FV_FLUTTER_PK;
            t0 = fv_monotonic_seconds();
            for (int i = 0; ok && i < reps; i++) {
                ok = fv_flutter_solve(&md, &g, &o, &r, &err) == FV_OK && r.n_speeds == 20;
                if (i < reps - 1 || !ok)
                    fv_flutter_result_free(&r);
            }
            *(meth ? &t_g : &t_pk) = (fv_monotonic_seconds() - t0) / reps;
            if (ok) {
                printf("  %s: flutter %.3f m/s, %.3f rad/s\n", meth ? "g" : "p-k", r.flutter_speed, r.flutter_omega);
                fv_flutter_result_free(&r);
            }
        }
        fv_gaf_free(&g);
    }
    FVT_CHECK(ok);
    if (!ok)
        printf("  %s\n", err.msg);
    printf("modes of a 64-element beam (8 modes, 384 dof): %.2f ms\n", 1e3 * t_modes);
    printf("strip-theory Q(k), 8 modes x %d k, 32 strips: %.3f ms\n", nk, 1e3 * t_gaf);
    printf("p-k sweep 20 speeds x 8 modes (crossings refined): %.2f ms; g-method: %.2f ms\n", 1e3 * t_pk, 1e3 * t_g);
    fv_modes_free(&md);
    if (st.destroy)
        st.destroy(st.ctx);
    fv_mesh_free(&m);
    fv_case_free(&c);
}

static void command(void)
{
    char exe[1024], casep[1200], cmp[1200], args[3000];
    if (clirun_init() != 0)
        return;
    clirun_program("clients/cli/flexvlm", exe, sizeof exe);
    snprintf(casep, sizeof casep, "%s/goland.json", clirun_dir());
    snprintf(cmp, sizeof cmp, "%s/goland_cmp.json", clirun_dir());
    FVT_CHECK(fvt_goland_case("{\"speeds\":{\"min\":50,\"max\":250,\"step\":10}}", NULL, casep) == 0);
    FVT_CHECK(fvt_goland_case("{\"speeds\":{\"min\":50,\"max\":250,\"step\":10},\"deformed\":true,\"compare\":true}", NULL,
                              cmp) == 0);
    const char *what[] = { "undeformed, JSON only", "undeformed, --out (CSV, plots, series)", "deformed + compare, JSON" };
    for (int i = 0; i < 3; i++) {
        if (i == 1)
            snprintf(args, sizeof args, "flutter '%s' --quiet --out '%s/out'", casep, clirun_dir());
        else
            snprintf(args, sizeof args, "flutter '%s' --quiet --json '%s/r.json'", i ? cmp : casep, clirun_dir());
        double t0 = fv_monotonic_seconds();
        clirun_result r = clirun(exe, args);
        double t = fv_monotonic_seconds() - t0;
        FVT_CHECK(r.rc == 0);
        printf("flexvlm flutter goland (%s): %.3f s wall   %s", what[i], t, r.out);
        clirun_free(&r);
    }
}

int main(void)
{
    library();
    command();
    return fvt_finish("bench_flutter");
}
