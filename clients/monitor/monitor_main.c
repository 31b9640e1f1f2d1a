/* flexvlm-monitor: follows the coupling iterations of every run on the DDS
 * domain as they arrive, one line each, tagged by case and client, with a
 * summary when a run's last increment converges. It only listens, so any
 * number of monitors can run beside the clients; a late one still sees the
 * recent history that live publishers keep (TRANSIENT_LOCAL). Plots and CSV
 * are written at the end (SIGINT/SIGTERM, --runs, --duration) or on SIGUSR1.
 * Flutter sweeps (monitor_flutter.c) print a line per speed and draw their
 * V-g / V-f plots when their final message arrives. */
#include "flexvlm_monitor.h"
#include "flexvlm_wire.h"
#include "fvargs.h"
#include "report.h"

#include "flexvlm/io.h"
#include "monitor_flutter.h"
#include "monitor_plot.h"
#include "monitor_runs.h"
#include "flexvlm/clock.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct {
    const char *case_filter, *client_filter, *csv_path, *plot_dir, *gnuplot;
    int runs_wanted;       /* exit after this many runs converged, 0 = never */
    int sweeps_wanted;     /* ... and this many flutter sweeps finished, 0 = never */
    double duration;       /* exit after this many seconds, 0 = never */
    int quiet;
} mon_options;

static volatile sig_atomic_t g_stop, g_plot_now;

static void on_stop(int sig) { (void)sig; g_stop = 1; }
static void on_usr1(int sig) { (void)sig; g_plot_now = 1; }

static fva_result parse_args(int argc, char **argv, mon_options *o)
{
    memset(o, 0, sizeof *o);
    o->gnuplot = "gnuplot";
    const fva_option opts[] = {
        {.name = "--case", .kind = FVA_STRING, .target = &o->case_filter, .metavar = "NAME",
         .help = "only runs of this case name"},
        {.name = "--client", .kind = FVA_STRING, .target = &o->client_filter, .metavar = "NAME",
         .help = "only runs of this client name"},
        {.name = "--csv", .kind = FVA_STRING, .target = &o->csv_path, .metavar = "FILE",
         .help = "write every iteration as CSV"},
        {.name = "--plots", .kind = FVA_STRING, .target = &o->plot_dir, .metavar = "DIR",
         .help = "write convergence and span-load plots (PNG, SVG) at the end\nand on SIGUSR1, V-g / V-f plots of each flutter sweep when it\nends (unfinished ones at the end and on SIGUSR1; created if missing)"},
        {.name = "--runs", .kind = FVA_INT, .target = &o->runs_wanted, .metavar = "N", .lo = 0, .hi = 1000000,
         .help = "stop after N runs have converged (0 = never)"},
        {.name = "--sweeps", .kind = FVA_INT, .target = &o->sweeps_wanted, .metavar = "N", .lo = 0, .hi = 1000000,
         .help = "stop after N flutter sweeps have finished (with --runs: both)"},
        {.name = "--duration", .kind = FVA_DOUBLE, .target = &o->duration, .metavar = "S", .lo = 0, .hi = 1e9,
         .help = "stop after S seconds (0 = never)"},
        {.name = "--gnuplot", .kind = FVA_STRING, .target = &o->gnuplot, .metavar = "PATH",
         .help = "gnuplot program (default gnuplot)"},
        {.name = "--quiet", .kind = FVA_FLAG, .target = &o->quiet, .help = "no per-iteration or per-speed lines"},
        {.kind = FVA_END},
    };
    const fva_spec spec = {.program = "flexvlm-monitor", .synopsis = "[options]",
                           .about = "Live view of every coupled run's iterations and every flutter sweep's speeds\n"
                                    "on the DDS domain.",
                           .groups = {opts},
                           .epilog = "DDS: CYCLONEDDS_URI selects the configuration, FLEXVLM_DOMAIN_ID the domain.\n"};
    return fva_parse(&spec, argc, argv);
}

static void print_point(const fvc_iteration_sample *s)
{
    if (s->increment == 0) {
        printf("[%s/%s] rigid      CL %.6f  CDi %.6f\n", s->case_name, s->client_name, s->CL, s->CDi);
        return;
    }
    char path[48];
    printf("[%s/%s] inc %d/%d it %3d  residual %.3e  CL %.6f  tip %+.5f m  %s  %.1f ms%s\n", s->case_name,
           s->client_name, s->increment, s->n_increments, s->iteration, s->residual, s->CL, s->tip_deflection,
           fva_path_text(s->path, s->krylov_iterations, path, sizeof path), 1e3 * s->solve_time,
           s->converged ? "  converged" : "");
}

static void print_summary(const mon_run *r)
{
    int iters = 0;
    for (int i = 0; i < r->n_points; i++)
        if (r->points[i].increment > 0)
            iters++;
    const mon_point *last = &r->points[r->n_points - 1];
    char rigid[32];
    printf("== [%s/%s] converged: CL rigid %s -> flexible %.6f, tip deflection %+.5f m, %d iterations in %d "
           "increments\n",
           r->case_name, r->client_name, fva_num("%.6f", r->CL_rigid, rigid, sizeof rigid), last->CL,
           last->tip_deflection, iters, last->increment);
}

static void write_csv_row(FILE *f, const fvc_iteration_sample *s)
{
    fprintf(f, "%s,%s,%llu,%s,%d,%d,%d,%.9e,%.12g,%.12g,%.9e,%d,%s,%d,%.6e,%d\n", s->client_hex, s->client_name,
            (unsigned long long)s->case_handle, s->case_name, s->increment, s->n_increments, s->iteration,
            s->residual, s->CL, s->CDi, s->tip_deflection, s->refactorised, fv_solve_path_name(s->path),
            s->krylov_iterations, s->solve_time, s->converged);
}

/* 0 written, 1 not (message printed). */
static int plot(const mon_runs *runs, const mon_options *o, int sweeps_seen)
{
    char msg[512];
    if (runs->n_runs == 0 && sweeps_seen)
        return 0; /* a flutter-only session: its plots are the sweeps' */
    int rc = mon_write_plots(runs, o->plot_dir, o->gnuplot, msg, sizeof msg);
    if (rc != 0) {
        fprintf(stderr, "flexvlm-monitor: plots: %s\n", msg);
        return rc < 0;
    }
    fprintf(stderr, "flexvlm-monitor: plots written to %s (convergence, span_load: .png .svg)\n", o->plot_dir);
    return 0;
}

/* --plots and --csv checked together (fv_output_plan): the CSV may not be
 * one of the files the plots folder receives (mon_write_plots). */
static int check_outputs(const mon_options *o, fv_error *err)
{
    static const char *const plots[] = {"convergence.dat", "span_load.dat", "convergence.gp", "convergence.png",
                                        "convergence.svg", "span_load.gp", "span_load.png", "span_load.svg", NULL};
    fv_output_plan p;
    fv_output_plan_init(&p);
    int rc = FV_OK;
    if (o->plot_dir && !(rc = fv_output_plan_add_dir(&p, "--plots", o->plot_dir, err)))
        rc = fv_output_plan_add_files(&p, "--plots", o->plot_dir, "", plots, err);
    if (!rc)
        rc = fv_output_plan_add(&p, "--csv", o->csv_path, err);
    if (!rc)
        rc = fv_output_plan_check(&p, NULL, err);
    fv_output_plan_free(&p);
    return rc;
}

/* Arguments, the output plan, the domain and the CSV with its header
 * (*csv, NULL without --csv): -1 to go on and listen, else the exit status. */
static int prepare(int argc, char **argv, mon_options *o, FILE **csv)
{
    *csv = NULL;
    fva_result pr = parse_args(argc, argv, o);
    if (pr != FVA_PARSED)
        return fva_exit_status(pr);
    /* Output folders made and checked before listening; the CSV is a live
     * log (one line per iteration as it arrives), written in place. */
    fv_error err;
    if (check_outputs(o, &err) != FV_OK) {
        fprintf(stderr, "flexvlm-monitor: %s\n", err.msg);
        return 2;
    }
    /* FLEXVLM_DOMAIN_ID and FLEXVLM_SERVICE through the one parser of the server and the clients:
     * a bad value is bad usage, refused before listening. */
    dds_domainid_t dom;
    if (fvw_domain_id(-1, NULL, &dom, &err) != FV_OK || fvw_service_check(&err)) {
        fprintf(stderr, "flexvlm-monitor: %s\n", err.msg);
        return 2;
    }
    if (o->csv_path) {
        *csv = fopen(o->csv_path, "w");
        if (!*csv) {
            fprintf(stderr, "flexvlm-monitor: --csv %s: cannot write\n", o->csv_path);
            return 2;
        }
        fprintf(*csv, "client_id,client,case_handle,case,increment,n_increments,iteration,residual,CL,CDi,"
                      "tip_deflection,refactorised,solve_path,krylov_iterations,solve_time,converged\n");
    }
    return -1;
}

enum { BATCH = 32 };

/* What one listening session holds between batches. */
typedef struct {
    mon_options o;
    FILE *csv;
    fvc_monitor *m;
    fvc_iteration_sample *buf;
    fvc_flutter_sample *fbuf;
    mon_runs runs;
    mon_flutter fl;
    int converged_runs;
    long warned_rejected;
} listener;

/* One iteration sample past the filters: added to its run, printed,
 * logged, and the run's summary when it has just converged. 0, or 1 when
 * out of memory. */
static int on_iteration(listener *l, const fvc_iteration_sample *s)
{
    int was_converged = 0, is_new = 0;
    for (int r = 0; r < l->runs.n_runs; r++)
        if (l->runs.runs[r].case_handle == s->case_handle && !strcmp(l->runs.runs[r].client_hex, s->client_hex))
            was_converged = l->runs.runs[r].converged;
    mon_run *run = mon_runs_add(&l->runs, s, &is_new);
    if (!run)
        return 1;
    if (!is_new)
        return 0;
    if (!l->o.quiet)
        print_point(s);
    if (l->csv)
        write_csv_row(l->csv, s);
    if (run->converged && !was_converged) {
        print_summary(run);
        l->converged_runs++;
    }
    return 0;
}

/* The iteration samples that arrived within 0.2 s. 0, or 1 when the monitor
 * failed (stop listening); out of memory sets *rc and g_stop only. */
static int take_iterations(listener *l, int *rc)
{
    fv_error err;
    int n = 0;
    if (fvc_monitor_take(l->m, l->buf, BATCH, 0.2, &n, &err) != FV_OK) {
        fprintf(stderr, "flexvlm-monitor: %s\n", err.msg);
        *rc = 1;
        return 1;
    }
    long rejected;
    const char *why = fvc_monitor_rejected(l->m, &rejected);
    if (rejected > l->warned_rejected) {
        fprintf(stderr, "flexvlm-monitor: warning: %ld iteration sample(s) dropped so far, last: %s\n", rejected,
                why);
        l->warned_rejected = rejected;
    }
    for (int i = 0; i < n; i++) {
        const fvc_iteration_sample *s = &l->buf[i];
        if ((l->o.case_filter && strcmp(l->o.case_filter, s->case_name)) ||
            (l->o.client_filter && strcmp(l->o.client_filter, s->client_name)))
            continue;
        if (on_iteration(l, s)) {
            fprintf(stderr, "flexvlm-monitor: out of memory\n");
            g_stop = 1;
            *rc = 1;
            break;
        }
    }
    return 0;
}

/* One batch of iteration then flutter samples, and the plots SIGUSR1 asked
 * for. 0 to go on, 1 to stop listening (a failure, in *rc, or all the runs
 * and sweeps wanted were seen). */
static int listen_once(listener *l, int *rc)
{
    if (take_iterations(l, rc))
        return 1;
    fv_error err;
    int n = 0;
    if (fvc_monitor_take_flutter(l->m, l->fbuf, BATCH, &n, &err) != FV_OK) {
        fprintf(stderr, "flexvlm-monitor: %s\n", err.msg);
        *rc = 1;
        return 1;
    }
    for (int i = 0; i < n && !g_stop; i++)
        if (mon_flutter_handle(&l->fl, &l->fbuf[i]) != 0) {
            fprintf(stderr, "flexvlm-monitor: out of memory\n");
            g_stop = 1;
            *rc = 1;
        }
    fflush(stdout);
    if ((l->o.runs_wanted > 0 || l->o.sweeps_wanted > 0) && l->converged_runs >= l->o.runs_wanted &&
        l->fl.finished >= l->o.sweeps_wanted)
        return 1;
    if (g_plot_now && l->o.plot_dir) {
        g_plot_now = 0;
        plot(&l->runs, &l->o, l->fl.sweeps.n_sweeps);
        mon_flutter_plot_unfinished(&l->fl);
    }
    return 0;
}

/* The final plots, the summary line and the CSV closed: rc, or 1 when one
 * of them failed. Frees what the listener holds. */
static int finish(listener *l, int rc)
{
    if (l->o.plot_dir && plot(&l->runs, &l->o, l->fl.sweeps.n_sweeps) != 0)
        rc = 1;
    mon_flutter_plot_unfinished(&l->fl);
    if (l->fl.plot_failures)
        rc = 1;
    printf("flexvlm-monitor: %d runs seen, %d converged; %d flutter sweeps seen, %d finished, %ld bad flutter "
           "samples refused\n",
           l->runs.n_runs, l->converged_runs, l->fl.sweeps.n_sweeps, l->fl.finished, l->fl.bad);
    if (l->csv) {
        int bad = ferror(l->csv);
        if (fclose(l->csv) != 0 || bad) {
            fprintf(stderr, "flexvlm-monitor: --csv %s: write failed\n", l->o.csv_path);
            rc = 1;
        }
    }
    free(l->buf);
    free(l->fbuf);
    mon_runs_free(&l->runs);
    mon_flutter_free(&l->fl);
    fvc_monitor_destroy(l->m);
    return rc;
}

static int run(int argc, char **argv)
{
    listener l = {0};
    int status = prepare(argc, argv, &l.o, &l.csv);
    if (status >= 0)
        return status;
    signal(SIGINT, on_stop);
    signal(SIGTERM, on_stop);
    signal(SIGUSR1, on_usr1);

    fv_error err;
    if (fvc_monitor_create(-1, &l.m, &err) != FV_OK) {
        fprintf(stderr, "flexvlm-monitor: %s\n", err.msg);
        if (l.csv)
            fclose(l.csv);
        return 1;
    }
    const mon_options *o = &l.o;
    if (fvc_monitor_warning(l.m))
        fprintf(stderr, "flexvlm-monitor: %s\n", fvc_monitor_warning(l.m));
    fprintf(stderr, "flexvlm-monitor: listening%s%s%s%s\n", o->case_filter ? " case=" : "",
            o->case_filter ? o->case_filter : "", o->client_filter ? " client=" : "",
            o->client_filter ? o->client_filter : "");

    l.buf = malloc(BATCH * sizeof *l.buf);
    l.fbuf = malloc(BATCH * sizeof *l.fbuf);
    l.fl = (mon_flutter){.case_filter = o->case_filter, .client_filter = o->client_filter, .plot_dir = o->plot_dir,
                         .gnuplot = o->gnuplot, .quiet = o->quiet};
    int rc = 0;
    double t0 = fv_monotonic_seconds();
    while (!g_stop && l.buf && l.fbuf) {
        if (o->duration > 0 && fv_monotonic_seconds() - t0 >= o->duration)
            break;
        if (listen_once(&l, &rc))
            break;
    }
    return finish(&l, rc);
}

int main(int argc, char **argv)
{
    fva_program_start();
    return fva_finish("flexvlm-monitor", run(argc, argv));
}
