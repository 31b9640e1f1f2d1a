/* `flexvlm bench [--panels N] [--json FILE]`: speed and memory of the
 * solver on a rectangular wing (chord 1 m, semi-span 8 m, 16 chordwise
 * panels) at N = 256 .. 8192 panels, or the N given. Each size also times
 * LAPACK dgetrf alone on a random N x N matrix in the same run, so that the
 * figures to judge are ratios (total / dgetrf, flow re-solve / total) that
 * carry over between machines. Memory is the solver's own accounting of
 * what it holds (peak_bytes) and the process high-water mark (max_rss).
 *
 * The handle solves three node sets in turn (each a small deformation of
 * the last): the first two each touch a fresh N x N buffer, whose page
 * faults cost here as much as the assembly (first_solve_s reports the
 * first), the third and fourth reuse a buffer, as every later step of a
 * coupling loop does; the faster of them gives the table's figures. On a
 * shared machine the minimum of repeats is the least noisy figure, so
 * dgetrf alone is also timed twice and the minimum kept. */
#include "commands.h"
#include "fvargs.h"
#include "flexvlm/flexvlm.h"

#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

typedef struct {
    int n_panels, nb, npc;
    double geometry, assembly, factorisation, solve, loads, drag, total;
    double flow_resolve, dgetrf, first_solve;
    double CL;
    size_t peak_bytes;
    long max_rss;
} bench_row;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static long max_rss_bytes(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss * 1024L;
}

/* dgetrf alone on a random, diagonally weighted N x N matrix. */
static int time_dgetrf(int n, double *seconds)
{
    double *a = malloc(sizeof(double) * (size_t)n * (size_t)n);
    int *ipiv = malloc(sizeof(int) * (size_t)n);
    if (!a || !ipiv) {
        free(a);
        free(ipiv);
        return 1;
    }
    unsigned long long x = 88172645463325252ULL;
    for (size_t k = 0; k < (size_t)n * (size_t)n; k++) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        a[k] = (double)(x >> 11) * (1.0 / 9007199254740992.0) - 0.5;
    }
    for (int k = 0; k < n; k++)
        a[k + (size_t)k * n] += 2.0;
    double t0 = now_s();
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, a, n, ipiv);
    *seconds = now_s() - t0;
    free(a);
    free(ipiv);
    return info != 0;
}

static int bench_one(int n_panels, bench_row *row)
{
    int npc = n_panels >= 256 ? 16 : 4;
    if (n_panels % npc)
        npc = 1;
    int nb = n_panels / npc;
    memset(row, 0, sizeof *row);
    row->n_panels = nb * npc;
    row->nb = nb;
    row->npc = npc;
    if (time_dgetrf(row->n_panels, &row->dgetrf)) {
        fprintf(stderr, "bench: dgetrf on %d x %d failed\n", row->n_panels, row->n_panels);
        return 1;
    }
    double again;
    if (time_dgetrf(row->n_panels, &again)) {
        fprintf(stderr, "bench: dgetrf on %d x %d failed\n", row->n_panels, row->n_panels);
        return 1;
    }

    fv_case c;
    fv_case_init(&c);
    fv_region reg;
    memset(&reg, 0, sizeof reg);
    reg.root_te[0] = 1.0;
    reg.tip_le[1] = 8.0;
    reg.tip_te[0] = 1.0;
    reg.tip_te[1] = 8.0;
    reg.n_span = nb;
    c.n_regions = 1;
    c.regions = &reg;
    c.n_chord = npc;
    c.s_ref = 16.0;
    c.c_ref = 1.0;
    c.b_ref = 16.0;
    c.flow.speed = 10.0;
    c.flow.density = 1.225;
    c.flow.alpha_deg = 3.0;

    fv_error err;
    fv_mesh m;
    fv_solver *s = NULL;
    fv_results r;
    int rc = fv_mesh_build(&c, &m, &err);
    if (!rc) {
        rc = fv_solver_create(&c, &m, &s, &err);
        fv_mesh_free(&m);
    }
    c.regions = NULL; /* reg is on the stack; the solver took a copy */
    row->dgetrf = again < row->dgetrf ? again : row->dgetrf;
    if (!rc)
        rc = fv_solver_results_alloc(s, &r, &err);
    if (rc) {
        fprintf(stderr, "bench: %s\n", err.msg);
        fv_solver_destroy(s);
        return 1;
    }
    size_t nx = 3 * (size_t)fv_solver_mesh(s)->n_nodes;
    double *x = malloc(nx * sizeof *x);
    if (!x) {
        fv_results_free(&r);
        fv_solver_destroy(s);
        return 1;
    }
    memcpy(x, fv_solver_mesh(s)->xyz, nx * sizeof *x);
    fv_solver_stats st;
    memset(&st, 0, sizeof st);
    fv_solver_stats best;
    memset(&best, 0, sizeof best);
    for (int step = 0; step < 4 && !rc; step++) {
        for (size_t k = 2; k < nx; k += 3) /* bend the wing a little more */
            x[k] += 1e-4 * x[k - 1] * x[k - 1];
        rc = fv_solver_solve(s, x, NULL, &r, &err);
        fv_solver_get_stats(s, &st);
        if (step == 0)
            row->first_solve = st.t_total;
        if (step >= 2 && (step == 2 || st.t_total < best.t_total))
            best = st;
    }
    st = best;
    row->geometry = st.t_geometry;
    row->assembly = st.t_assemble;
    row->factorisation = st.t_factorise;
    row->solve = st.t_solve;
    row->loads = st.t_loads;
    row->drag = st.t_drag;
    row->total = st.t_total;
    row->peak_bytes = st.bytes;
    row->CL = r.CL;
    if (!rc) {
        fv_flow f = c.flow;
        f.alpha_deg = 4.0;
        f.speed = 12.0;
        double t0 = now_s();
        rc = fv_solver_solve(s, x, &f, &r, &err); /* same nodes: no refactorisation */
        row->flow_resolve = now_s() - t0;
    }
    free(x);
    row->max_rss = max_rss_bytes();
    if (rc)
        fprintf(stderr, "bench: %s\n", err.msg);
    fv_results_free(&r);
    fv_solver_destroy(s);
    return rc != 0;
}

static void write_json(FILE *f, const bench_row *rows, int n)
{
    fprintf(f, "{\n  \"benchmark\": \"rectangular wing, chord 1 m, semi-span 8 m\",\n  \"sizes\": [\n");
    for (int k = 0; k < n; k++) {
        const bench_row *b = &rows[k];
        fprintf(f,
                "    {\"n_panels\": %d, \"n_span\": %d, \"n_chord\": %d, \"geometry_s\": %.6f, "
                "\"assembly_s\": %.6f, \"factorisation_s\": %.6f, \"solve_s\": %.6f, "
                "\"loads_s\": %.6f, \"drag_s\": %.6f, \"total_s\": %.6f, \"dgetrf_s\": %.6f, "
                "\"total_over_dgetrf\": %.4f, \"flow_resolve_s\": %.6f, "
                "\"flow_resolve_over_total\": %.6f, \"first_solve_s\": %.6f, \"peak_bytes\": %zu, "
                "\"peak_over_n2_doubles\": %.4f, \"max_rss_bytes\": %ld, \"CL\": %.8f}%s\n",
                b->n_panels, b->nb, b->npc, b->geometry, b->assembly, b->factorisation, b->solve,
                b->loads, b->drag, b->total, b->dgetrf, b->total / b->dgetrf, b->flow_resolve,
                b->flow_resolve / b->total, b->first_solve, b->peak_bytes,
                (double)b->peak_bytes / (8.0 * b->n_panels * (double)b->n_panels), b->max_rss, b->CL,
                k + 1 < n ? "," : "");
    }
    fprintf(f, "  ]\n}\n");
}

int fv_cmd_bench(int argc, char **argv)
{
    int sizes[6] = {256, 512, 1024, 2048, 4096, 8192}, n_sizes = 6, panels = 0, dlm = 0, threads = 0;
    const char *json = NULL;
    const fva_option opts[] = {
        {.name = "--panels", .kind = FVA_INT, .target = &panels, .metavar = "N", .lo = 4, .hi = 20000,
         .help = "only this size, 4..20000 panels (default 256 .. 8192)"},
        {.name = "--json", .kind = FVA_STRING, .target = &json, .metavar = "FILE", .help = "also write the table as JSON"},
        {.name = "--dlm", .kind = FVA_FLAG, .target = &dlm,
         .help = "doublet-lattice Q(k) at 12 reduced frequencies against 12 zgetrf (default 2000 panels)"},
        {.name = "--threads", .kind = FVA_INT, .target = &threads, .metavar = "T", .lo = 1, .hi = 256,
         .help = "--dlm: kernel assembly threads (default: online cores)"},
        {.kind = FVA_END},
    };
    const fva_spec spec = {.program = "flexvlm bench", .synopsis = "[--panels N] [--json FILE] [--dlm [--threads T]]",
                           .about = "Speed and memory of the solver on a rectangular wing, against LAPACK dgetrf alone.",
                           .groups = {opts}};
    fv_error err0;
    fva_result pr = fva_parse(&spec, argc, argv);
    if (pr != FVA_PARSED)
        return fva_exit_status(pr);
    if (json && fv_output_check("--json", json, NULL, &err0) != FV_OK) {
        fprintf(stderr, "flexvlm bench: %s\n", err0.msg);
        return 2;
    }
    if (dlm)
        return fv_bench_dlm(panels ? panels : 2000, threads, json);
    if (panels) {
        sizes[0] = panels;
        n_sizes = 1;
    }
    fv_error err;
    bench_row rows[6];
    printf("%7s %8s %8s %8s %8s %8s %8s %8s %8s %8s %9s %9s %8s %8s\n", "panels", "geom_s", "asm_s",
           "fact_s", "solve_s", "loads_s", "drag_s", "total_s", "dgetrf_s", "tot/getrf",
           "flow_s", "flow/tot", "mem/N2", "first_s");
    for (int k = 0; k < n_sizes; k++) {
        if (bench_one(sizes[k], &rows[k]))
            return 1;
        const bench_row *b = &rows[k];
        printf("%7d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.3f %9.5f %9.5f %8.3f %8.4f\n",
               b->n_panels, b->geometry, b->assembly, b->factorisation, b->solve, b->loads, b->drag,
               b->total, b->dgetrf, b->total / b->dgetrf, b->flow_resolve, b->flow_resolve / b->total,
               (double)b->peak_bytes / (8.0 * b->n_panels * (double)b->n_panels), b->first_solve);
        fflush(stdout);
    }
    if (json) {
        FILE *f = stdout;
        int to_stdout = !strcmp(json, "-");
        if ((!to_stdout && fv_output_open(json, &f, &err) != FV_OK)) {
            fprintf(stderr, "flexvlm bench: %s\n", err.msg);
            return 1;
        }
        write_json(f, rows, n_sizes);
        int bad = to_stdout ? fflush(stdout) != 0 || ferror(stdout) : fv_output_close(f, json, &err) != FV_OK;
        if (bad) {
            fprintf(stderr, "flexvlm bench: %s\n", to_stdout ? "standard output: write failed" : err.msg);
            return 1;
        }
    }
    return 0;
}
