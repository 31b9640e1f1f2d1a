/* `flexvlm bench [--panels N | --from N] [--threads T] [--json FILE]`: speed and
 * memory of the solver on a rectangular wing (chord 1 m, semi-span 8 m, 16
 * chordwise panels) at N = 256 .. 8192 panels, those from N up, or the N given. Each size also times
 * LAPACK dgetrf alone on a random N x N matrix in the same run, so that the
 * figures to judge are ratios (total / dgetrf, flow re-solve / total) that
 * carry over between machines. Memory is the solver's own accounting of
 * what it holds (peak_bytes) and the process high-water mark (max_rss).
 *
 * The full-solve figures come from a handle with solver.resolve "refactor"
 * solving four node sets in turn (each bent 1e-4 y^2 more than the last):
 * the first touches a fresh N x N buffer, whose page faults cost here as
 * much as the assembly (first_solve_s reports it), the third and fourth
 * reuse it, as every later step of a coupling loop does; the faster of them
 * gives the table's figures. The deformed figures are late-coupling-like
 * changes (1e-7 y^2 more, 6.4 um at the tip): deformed_refactor_s on the
 * same handle, deformed_resolve_s on an "auto" handle whose factors are of
 * the first full solve (GMRES steps in krylov_iterations), which is
 * auto_first_solve_s (single-precision factorisation refined by GMRES,
 * fresh buffers: compare with first_solve_s); auto_full_solve_s is the
 * same after fv_solver_release, on buffers allocated again. On a shared
 * machine the minimum of repeats is the least noisy figure, so dgetrf alone
 * is also timed twice and the minimum kept. --threads sets solver.threads
 * (0 = online cores). */
#include "commands.h"
#include "bench_common.h"
#include "fvargs.h"
#include "flexvlm/flexvlm.h"
#include "flexvlm/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

typedef struct {
    int n_panels, nb, npc;
    double geometry, assembly, factorisation, solve, loads, drag, total;
    double flow_resolve, dgetrf, first_solve, auto_first_solve, auto_first_factorise, auto_full_solve;
    int auto_first_refine;
    double deformed_resolve, deformed_refactor, krylov_time, deformed_assembly, deformed_loads;
    double krylov_residual;
    int krylov_iterations, krylov_path;
    double CL, deformed_CL;
    size_t peak_bytes, deformed_peak_bytes;
    long max_rss;
} bench_row;

static long max_rss_bytes(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss * 1024L;
}

/* The benchmark wing at 3 deg with the solver options of the run. */
static void bench_case(fv_case *c, fv_region *reg, int nb, int npc, fv_resolve_mode mode, int threads)
{
    cli_bench_wing(c, reg, nb, npc);
    c->flow.alpha_deg = 3.0;
    c->solver.resolve = mode;
    c->solver.threads = threads;
}

typedef struct {
    fv_solver *s;
    fv_results r;
    double *x;
    size_t nx;
} bench_handle;

static int handle_open(bench_handle *h, int nb, int npc, fv_resolve_mode mode, int threads)
{
    fv_case c;
    fv_region reg;
    fv_mesh m;
    fv_error err;
    memset(h, 0, sizeof *h);
    bench_case(&c, &reg, nb, npc, mode, threads);
    int rc = fv_mesh_build(&c, &m, &err);
    if (!rc) {
        rc = fv_solver_create(&c, &m, &h->s, &err);
        fv_mesh_free(&m);
    }
    if (!rc)
        rc = fv_solver_results_alloc(h->s, &h->r, &err);
    if (!rc) {
        h->nx = 3 * (size_t)fv_solver_mesh(h->s)->n_nodes;
        h->x = malloc(h->nx * sizeof *h->x);
        if (h->x)
            memcpy(h->x, fv_solver_mesh(h->s)->xyz, h->nx * sizeof *h->x);
        else
            rc = fv_fail(&err, FV_ERR_NOMEM, "bench nodes");
    }
    if (rc) {
        fprintf(stderr, "bench: %s\n", err.msg);
        if (h->s)
            fv_results_free(&h->r);
        fv_solver_destroy(h->s);
        free(h->x);
        memset(h, 0, sizeof *h);
    }
    return rc != 0;
}

static void handle_close(bench_handle *h)
{
    free(h->x);
    fv_results_free(&h->r);
    fv_solver_destroy(h->s);
}

/* Bend the wing by k y^2 more and solve; stats of that solve. */
static int bend_solve(bench_handle *h, double k, fv_solver_stats *st)
{
    fv_error err;
    for (size_t j = 2; j < h->nx; j += 3)
        h->x[j] += k * h->x[j - 1] * h->x[j - 1];
    int rc = fv_solver_solve(h->s, h->x, NULL, &h->r, &err);
    if (rc)
        fprintf(stderr, "bench: %s\n", err.msg);
    fv_solver_get_stats(h->s, st);
    return rc != 0;
}

/* A late coupling iteration moves the nodes by micrometres: 1e-7 y^2 is
 * 6.4 um at the tip, on top of the 1e-4 y^2 steps of the full solves. */
#define BENCH_LATE_BEND 1e-7

static int bench_one(int n_panels, int threads, bench_row *row)
{
    int npc = n_panels >= 256 ? 16 : 4;
    if (n_panels % npc)
        npc = 1;
    int nb = n_panels / npc;
    memset(row, 0, sizeof *row);
    row->n_panels = nb * npc;
    row->nb = nb;
    row->npc = npc;
    if (cli_bench_time_getrf(row->n_panels, 0, &row->dgetrf)) {
        fprintf(stderr, "bench: dgetrf on %d x %d failed\n", row->n_panels, row->n_panels);
        return 1;
    }
    double again;
    if (cli_bench_time_getrf(row->n_panels, 0, &again)) {
        fprintf(stderr, "bench: dgetrf on %d x %d failed\n", row->n_panels, row->n_panels);
        return 1;
    }
    row->dgetrf = again < row->dgetrf ? again : row->dgetrf;

    /* Full solves: forced refactorisation (today's figures). */
    bench_handle h;
    if (handle_open(&h, nb, npc, FV_RESOLVE_REFACTOR, threads))
        return 1;
    fv_solver_stats st, best;
    memset(&best, 0, sizeof best);
    int rc = 0;
    for (int step = 0; step < 4 && !rc; step++) {
        rc = bend_solve(&h, 1e-4, &st);
        if (step == 0)
            row->first_solve = st.t_total;
        if (step >= 2 && (step == 2 || st.t_total < best.t_total))
            best = st;
    }
    row->geometry = best.t_geometry;
    row->assembly = best.t_assemble;
    row->factorisation = best.t_factorise;
    row->solve = best.t_solve;
    row->loads = best.t_loads;
    row->drag = best.t_drag;
    row->total = best.t_total;
    row->peak_bytes = best.bytes;
    row->CL = h.r.CL;
    if (!rc) {
        fv_flow f = fv_solver_case(h.s)->flow;
        f.alpha_deg = 4.0;
        f.speed = 12.0;
        fv_error err;
        double t0 = fv_monotonic_seconds();
        rc = fv_solver_solve(h.s, h.x, &f, &h.r, &err); /* same nodes: no refactorisation */
        row->flow_resolve = fv_monotonic_seconds() - t0;
        if (rc)
            fprintf(stderr, "bench: %s\n", err.msg);
    }
    /* a late-iteration deformation, forced refactorisation */
    for (int k = 0; k < 2 && !rc; k++) {
        rc = bend_solve(&h, BENCH_LATE_BEND, &st);
        if (k == 0 || st.t_total < row->deformed_refactor)
            row->deformed_refactor = st.t_total;
    }
    handle_close(&h);
    if (rc)
        return 1;

    /* The same late deformations, automatic path (GMRES on the factors of
     * the first, full solve). */
    if (handle_open(&h, nb, npc, FV_RESOLVE_AUTO, threads))
        return 1;
    rc = bend_solve(&h, 1e-4, &st);
    row->auto_first_solve = st.t_total;
    row->auto_first_factorise = st.t_factorise;
    row->auto_first_refine = st.last_krylov_steps;
    for (int k = 0; k < 3 && !rc; k++) {
        rc = bend_solve(&h, BENCH_LATE_BEND, &st);
        if (k == 0 || st.t_total < row->deformed_resolve) {
            row->deformed_resolve = st.t_total;
            row->krylov_time = st.t_krylov;
            row->deformed_assembly = st.t_assemble;
            row->deformed_loads = st.t_loads;
        }
        row->krylov_iterations = st.last_krylov_steps;
        row->krylov_path = st.last_path == FV_PATH_KRYLOV;
        row->krylov_residual = st.last_residual;
    }
    row->deformed_peak_bytes = st.bytes;
    row->deformed_CL = h.r.CL;
    /* the default mode's full solve on buffers the process has touched
     * before (released and allocated again, as a server's next case is) */
    if (!rc) {
        fv_solver_release(h.s);
        rc = bend_solve(&h, BENCH_LATE_BEND, &st);
        row->auto_full_solve = st.t_total;
    }
    handle_close(&h);
    row->max_rss = max_rss_bytes();
    return rc != 0;
}

static void write_json(FILE *f, const bench_row *rows, int n, int threads)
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
                "\"peak_over_n2_doubles\": %.4f, \"max_rss_bytes\": %ld, \"CL\": %.8f, "
                "\"deformed_resolve_s\": %.6f, \"deformed_refactor_s\": %.6f, "
                "\"deformed_resolve_over_total\": %.4f, \"deformed_resolve_over_dgetrf\": %.4f, \"krylov_iterations\": %d, "
                "\"krylov_path\": %s, \"krylov_s\": %.6f, \"krylov_residual\": %.3e, "
                "\"deformed_assembly_s\": %.6f, \"deformed_loads_s\": %.6f, "
                "\"deformed_peak_bytes\": %zu, \"auto_first_solve_s\": %.6f, \"auto_first_factorisation_s\": %.6f, "
                "\"auto_first_refine_steps\": %d, \"auto_full_solve_s\": %.6f, \"auto_full_over_dgetrf\": %.4f, "
                "\"threads\": %d}%s\n",
                b->n_panels, b->nb, b->npc, b->geometry, b->assembly, b->factorisation, b->solve,
                b->loads, b->drag, b->total, b->dgetrf, b->total / b->dgetrf, b->flow_resolve,
                b->flow_resolve / b->total, b->first_solve, b->peak_bytes,
                (double)b->peak_bytes / (8.0 * b->n_panels * (double)b->n_panels), b->max_rss, b->CL,
                b->deformed_resolve, b->deformed_refactor, b->deformed_resolve / b->total,
                b->deformed_resolve / b->dgetrf, b->krylov_iterations, b->krylov_path ? "true" : "false", b->krylov_time,
                b->krylov_residual, b->deformed_assembly, b->deformed_loads, b->deformed_peak_bytes,
                b->auto_first_solve, b->auto_first_factorise, b->auto_first_refine, b->auto_full_solve,
                b->auto_full_solve / b->dgetrf, threads, k + 1 < n ? "," : "");
    }
    fprintf(f, "  ]\n}\n");
}

/* The table's rows of one size on standard output. */
static void print_row(const bench_row *b)
{
    printf("%7d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.3f %9.5f %9.5f %8.3f %8.4f\n",
           b->n_panels, b->geometry, b->assembly, b->factorisation, b->solve, b->loads, b->drag,
           b->total, b->dgetrf, b->total / b->dgetrf, b->flow_resolve, b->flow_resolve / b->total,
           (double)b->peak_bytes / (8.0 * b->n_panels * (double)b->n_panels), b->first_solve);
    printf("%7s deformed: resolve_s %.4f (%.3f of total, %.3f of dgetrf, %s, %d GMRES steps, "
           "residual %.1e, asm %.4f krylov %.4f loads %.4f), refactor_s %.4f, mem/N2 %.3f\n",
           "", b->deformed_resolve, b->deformed_resolve / b->total, b->deformed_resolve / b->dgetrf,
           b->krylov_path ? "krylov" : "refactorised", b->krylov_iterations, b->krylov_residual,
           b->deformed_assembly, b->krylov_time, b->deformed_loads, b->deformed_refactor,
           (double)b->deformed_peak_bytes / (8.0 * b->n_panels * (double)b->n_panels));
    printf("%7s first solve, fresh buffers: refactor %.4f s, auto %.4f s (sgetrf %.4f s + %d GMRES steps); "
           "auto full solve, buffers reallocated: %.4f s (%.3f of dgetrf)\n", "",
           b->first_solve, b->auto_first_solve, b->auto_first_factorise, b->auto_first_refine,
           b->auto_full_solve, b->auto_full_solve / b->dgetrf);
    printf("%7s memory: refactor %.1f MB, auto %.1f MB, process high-water %.1f MB\n", "",
           b->peak_bytes / 1048576.0, b->deformed_peak_bytes / 1048576.0, b->max_rss / 1048576.0);
}

/* The table as JSON to json ("-": standard output); the exit status. */
static int write_json_file(const char *json, const bench_row *rows, int n, int threads)
{
    fv_error err;
    FILE *f = stdout;
    int to_stdout = !strcmp(json, "-");
    if ((!to_stdout && fv_output_open(json, &f, &err) != FV_OK)) {
        fprintf(stderr, "flexvlm bench: %s\n", err.msg);
        return 1;
    }
    write_json(f, rows, n, threads);
    int bad = to_stdout ? fflush(stdout) != 0 || ferror(stdout) : fv_output_close(f, json, &err) != FV_OK;
    if (bad) {
        fprintf(stderr, "flexvlm bench: %s\n", to_stdout ? "standard output: write failed" : err.msg);
        return 1;
    }
    return 0;
}

int cli_cmd_bench(int argc, char **argv)
{
    int sizes[6] = {256, 512, 1024, 2048, 4096, 8192}, n_sizes = 6, panels = 0, dlm = 0, threads = 0, from = 0;
    int matched = 0, exact = 0;
    const char *json = NULL, *case_path = NULL;
    const fva_option opts[] = {
        {.name = "--panels", .kind = FVA_INT, .target = &panels, .metavar = "N", .lo = 4, .hi = 20000,
         .help = "only this size, 4..20000 panels (default 256 .. 8192)"},
        {.name = "--from", .kind = FVA_INT, .target = &from, .metavar = "N", .lo = 4, .hi = 8192,
         .help = "the sizes of the default list from N panels up (--from 1024: the scaling table 1024 .. 8192)"},
        {.name = "--json", .kind = FVA_STRING, .target = &json, .metavar = "FILE", .help = "also write the table as JSON"},
        {.name = "--dlm", .kind = FVA_FLAG, .target = &dlm,
         .help = "doublet-lattice Q(k) at 12 reduced frequencies against 12 zgetrf (default 2000 panels)"},
        {.name = "--matched", .kind = FVA_FLAG, .target = &matched,
         .help = "matched-point flutter sweep against the deformed analysis of the same case and speeds "
                 "(default case: Goland, 1024 panels, DLM, 8 modes, 140 .. 190 m/s)"},
        {.name = "--case", .kind = FVA_STRING, .target = &case_path, .metavar = "FILE",
         .help = "with --matched: a case with a flutter object instead of the built-in one"},
        {.name = "--exact", .kind = FVA_FLAG, .target = &exact,
         .help = "with --matched: also the straightforward matched sweep (every k at every speed)"},
        {.name = "--threads", .kind = FVA_INT, .target = &threads, .metavar = "T", .lo = 0, .hi = FV_MAX_THREADS,
         .help = "threads: solver.threads of the benchmark handles, or the --dlm kernel assembly (default 0 = online cores)"},
        {.kind = FVA_END},
    };
    const fva_spec spec = {.program = "flexvlm bench",
                           .synopsis = "[--panels N | --from N] [--threads T] [--json FILE] [--dlm] "
                                       "[--matched [--case FILE] [--exact]]",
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
    if ((case_path || exact) && !matched) {
        fprintf(stderr, "flexvlm bench: --case and --exact go with --matched\n");
        return 2;
    }
    if (matched && (dlm || panels || from)) {
        fprintf(stderr, "flexvlm bench: --matched takes its sizes from the case (no --dlm, --panels, --from)\n");
        return 2;
    }
    if (matched)
        return cli_bench_matched(case_path, exact, json);
    if (dlm)
        return cli_bench_dlm(panels ? panels : 2000, threads, json);
    if (panels && from) {
        fprintf(stderr, "flexvlm bench: --panels and --from exclude each other\n");
        return 2;
    }
    if (panels) {
        sizes[0] = panels;
        n_sizes = 1;
    }
    if (from) {
        int k = 0;
        for (int i = 0; i < n_sizes; i++)
            if (sizes[i] >= from)
                sizes[k++] = sizes[i];
        n_sizes = k;
        if (!n_sizes) {
            fprintf(stderr, "flexvlm bench: --from %d: no size of the default list (256 .. 8192) is that large\n", from);
            return 2;
        }
    }
    bench_row rows[6];
    printf("%7s %8s %8s %8s %8s %8s %8s %8s %8s %8s %9s %9s %8s %8s\n", "panels", "geom_s", "asm_s",
           "fact_s", "solve_s", "loads_s", "drag_s", "total_s", "dgetrf_s", "tot/getrf",
           "flow_s", "flow/tot", "mem/N2", "first_s");
    for (int k = 0; k < n_sizes; k++) {
        if (bench_one(sizes[k], threads, &rows[k]))
            return 1;
        print_row(&rows[k]);
        fflush(stdout);
    }
    return json ? write_json_file(json, rows, n_sizes, threads) : 0;
}
