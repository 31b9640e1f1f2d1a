/* `flexvlm bench --matched [--case FILE] [--exact] [--json FILE]`: the
 * matched-point flutter sweep against the deformed (fixed-geometry)
 * analysis of the same case and speeds, in one process: both wall-clock
 * times and their ratio, both flutter speeds and their relative
 * difference, and what the matched sweep computed (speeds solved, whole
 * Q(k) tables, subset tables, reduced frequencies evaluated). --exact also
 * runs the straightforward matched sweep (every k at every speed) and
 * gives the accelerated sweep's flutter speed against it. The default case
 * is the Goland wing at sea level on a 16 x 64 lattice (1024 panels), 32
 * beam elements, doublet lattice, 8 modes, 140 ... 190 m/s by 5; --case
 * takes any case with a flutter object (its deformed / matched flags are
 * set here). Each analysis runs once; beside the wall-clock times the
 * process CPU time of each (all its threads) is given, the steadier figure
 * on a machine shared with other work. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "commands.h"
#include "flexvlm/flutter_analysis.h"
#include "flexvlm/flexvlm.h"
#include "cli_structure.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

/* examples/goland.json refined: the case of docs/PERFORMANCE.md. */
static const char goland_text[] =
    "{\"name\": \"goland_bench\","
    " \"wing\": {\"regions\": [{\"root_le\": [0, 0, 0], \"root_te\": [1.8288, 0, 0],"
    " \"tip_le\": [0, 6.096, 0], \"tip_te\": [1.8288, 6.096, 0], \"n_span\": 64,"
    " \"elastic_axis\": {\"root\": [0.603504, 0, 0], \"tip\": [0.603504, 6.096, 0]}}], \"n_chord\": 16},"
    " \"reference\": {\"area\": 22.2967296, \"chord\": 1.8288, \"span\": 12.192},"
    " \"flow\": {\"speed\": 100.0, \"density\": 1.22557, \"alpha_deg\": 2.0},"
    " \"structure\": {\"model\": \"beam\", \"elements\": 32, \"EA\": 1e10, \"GJ\": 0.98768e6,"
    " \"EI_flap\": 9.7734e6, \"EI_chord\": 9.7734e9, \"mass_per_length\": 35.7187,"
    " \"mass_offset\": 0.18288, \"torsional_inertia\": 8.6429},"
    " \"coupling\": {\"increments\": 2, \"max_iterations\": 60, \"tolerance\": 1e-8, \"acceleration\": \"iqn-ils\"},"
    " \"flutter\": {\"aero\": \"dlm\", \"modes\": 8, \"speeds\": {\"min\": 140, \"max\": 190, \"step\": 5}}}";

typedef struct {
    const char *label;
    double seconds, cpu, speed, omega;
    int has_flutter;
    fv_flutter_matched_stats ms;
} bench_run;

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int run_one(const fv_case *c, const fv_mesh *m, int matched, int exact, bench_run *r, fv_error *err)
{
    fv_flutter_analysis out;
    fv_flutter_analysis_opts o = {.quiet = 1, .matched_exact = exact, .make_structure = fv_run_structure_make_seam,
                                  .structure_modes = fv_run_structure_modes_seam};
    double c0 = cpu_now();
    int rc = fv_flutter_analysis_run(c, m, !matched, matched, &o, &out, err);
    r->cpu = cpu_now() - c0;
    if (rc)
        return rc;
    r->seconds = out.seconds;
    r->has_flutter = out.res.has_flutter;
    r->speed = out.res.flutter_speed;
    r->omega = out.res.flutter_omega;
    r->ms = out.matched_stats;
    fv_flutter_analysis_free(&out);
    return FV_OK;
}

static double rel(const bench_run *a, const bench_run *b)
{
    return a->has_flutter && b->has_flutter ? a->speed / b->speed - 1.0 : NAN;
}

static void print_run(const bench_run *r)
{
    if (r->has_flutter)
        printf("%-18s %8.2f s (CPU %8.2f s)  flutter %.6f m/s, %.4f rad/s\n", r->label, r->seconds, r->cpu,
               r->speed, r->omega);
    else
        printf("%-18s %8.2f s (CPU %8.2f s)  no flutter in the range\n", r->label, r->seconds, r->cpu);
}

static void json_num(FILE *f, const char *key, double v, const char *sep)
{
    if (isfinite(v))
        fprintf(f, "\"%s\": %.10g%s", key, v, sep);
    else
        fprintf(f, "\"%s\": null%s", key, sep);
}

static void json_run(FILE *f, const char *key, const bench_run *r, const char *sep)
{
    fprintf(f, "  \"%s\": {", key);
    json_num(f, "seconds", r->seconds, ", ");
    json_num(f, "cpu_seconds", r->cpu, ", ");
    json_num(f, "flutter_speed", r->has_flutter ? r->speed : NAN, ", ");
    json_num(f, "flutter_frequency", r->has_flutter ? r->omega : NAN, ", ");
    fprintf(f,
            "\"speeds_solved\": %d, \"full_tables\": %d, \"subset_tables\": %d, \"interpolated\": %d, "
            "\"k_evaluated\": %ld}%s\n",
            r->ms.speeds, r->ms.full_tables, r->ms.subset_tables, r->ms.interpolated, r->ms.k_evaluated, sep);
}

int cli_bench_matched(const char *case_path, int exact, const char *json)
{
    fv_case c;
    fv_mesh m;
    fv_error err = {0, ""};
    memset(&m, 0, sizeof m);
    int rc = case_path ? fv_case_load_file(case_path, &c, &err) : fv_case_parse_json(goland_text, &c, &err);
    if (rc) {
        fprintf(stderr, "flexvlm bench --matched: %s: %s\n", case_path ? case_path : "built-in case", err.msg);
        return 2;
    }
    if (!(c.flutter.v_max > c.flutter.v_min)) {
        fprintf(stderr, "flexvlm bench --matched: %s: flutter.speeds: the case needs a flutter object\n",
                case_path);
        fv_case_free(&c);
        return 2;
    }
    bench_run def = {.label = "deformed (fixed)"}, mat = {.label = "matched"}, ref = {.label = "matched, every k"};
    rc = fv_mesh_build(&c, &m, &err);
    if (!rc)
        rc = run_one(&c, &m, 0, 0, &def, &err);
    if (!rc)
        rc = run_one(&c, &m, 1, 0, &mat, &err);
    if (!rc && exact)
        rc = run_one(&c, &m, 1, 1, &ref, &err);
    if (rc) {
        fprintf(stderr, "flexvlm bench --matched: %s\n", err.msg);
        fv_mesh_free(&m);
        fv_case_free(&c);
        return err.code == FV_ERR_INVALID ? 2 : 1;
    }
    int ns = (int)floor((c.flutter.v_max - c.flutter.v_min) / c.flutter.v_step + 1e-9) + 1;
    printf("matched-point flutter: %s, %d panels, %d modes, %s, %g ... %g m/s by %g (%d speeds)\n", c.name,
           m.n_panels, c.flutter.modes, c.flutter.aero == FV_FLUTTER_AERO_DLM ? "doublet lattice" : "strip theory",
           c.flutter.v_min, c.flutter.v_max, c.flutter.v_step, ns);
    print_run(&def);
    print_run(&mat);
    printf("  %d speeds solved: %d whole Q(k) tables, %d subset tables, %d interpolated in V, %ld reduced"
           " frequencies evaluated (estimated Q error <= %.1e, anchors' extrapolation miss <= %.1e)\n",
           mat.ms.speeds, mat.ms.full_tables, mat.ms.subset_tables, mat.ms.interpolated, mat.ms.k_evaluated,
           mat.ms.max_err_est, mat.ms.max_v_miss);
    printf("matched / deformed time %.2f, CPU time %.2f (target <= 4)\n", mat.seconds / def.seconds,
           mat.cpu / def.cpu);
    printf("flutter speed matched vs deformed %+.3e\n", rel(&mat, &def));
    if (exact) {
        print_run(&ref);
        printf("  %d speeds solved, %ld reduced frequencies evaluated\n", ref.ms.speeds, ref.ms.k_evaluated);
        printf("straightforward / deformed time %.2f, CPU time %.2f; straightforward / accelerated time %.2f;"
               " flutter speed accelerated vs straightforward %+.3e (target |.| <= 1e-4)\n",
               ref.seconds / def.seconds, ref.cpu / def.cpu, ref.seconds / mat.seconds, rel(&mat, &ref));
    }
    if (json) {
        FILE *f = !strcmp(json, "-") ? stdout : NULL;
        if (!f && fv_output_open(json, &f, &err) != FV_OK) {
            fprintf(stderr, "flexvlm bench --matched: %s\n", err.msg);
            rc = 1;
        } else {
            fprintf(f, "{\n  \"benchmark\": \"matched-point flutter\", \"case\": \"%s\", \"n_panels\": %d, ", c.name,
                    m.n_panels);
            fprintf(f, "\"n_modes\": %d, \"n_speeds\": %d,\n", c.flutter.modes, ns);
            json_run(f, "deformed", &def, ",");
            json_run(f, "matched", &mat, ",");
            if (exact)
                json_run(f, "matched_exact", &ref, ",");
            fprintf(f, "  ");
            json_num(f, "matched_over_deformed", mat.seconds / def.seconds, ", ");
            json_num(f, "matched_over_deformed_cpu", mat.cpu / def.cpu, ", ");
            json_num(f, "speed_matched_vs_deformed", rel(&mat, &def), exact ? ", " : "");
            if (exact)
                json_num(f, "speed_accelerated_vs_exact", rel(&mat, &ref), "");
            fprintf(f, "\n}\n");
            if (f != stdout && fv_output_close(f, json, &err) != FV_OK) {
                fprintf(stderr, "flexvlm bench --matched: %s\n", err.msg);
                rc = 1;
            }
        }
    }
    fv_mesh_free(&m);
    fv_case_free(&c);
    return rc;
}
