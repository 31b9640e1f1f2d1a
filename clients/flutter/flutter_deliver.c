#include "flutter_deliver.h"
#include "flutter_write.h"

#include <stdio.h>
#include <string.h>

/* The files fvfl_flutter_write_files (and fvfl_flutter_write_compare)
 * write for name into dir. */
static int plan_files(fv_output_plan *p, const char *dir, const char *name, fv_error *err)
{
    static const char *const files[] = {"_vg.csv", "_vf.csv", "_vg.gp", "_vf.gp", "_vg.png", "_vf.png", "_vg.svg",
                                        "_vf.svg", "_vgf.gp", "_vgf.png", "_vgf.svg", "_compare.gp", "_compare.png",
                                        "_compare.svg", "_flutter_mode.pvd", NULL};
    char mode[300], flutter_mode[300];
    snprintf(mode, sizeof mode, "%s_mode", name);
    snprintf(flutter_mode, sizeof flutter_mode, "%s_flutter_mode_", name);
    int rc = fv_output_plan_add_files(p, "--out", dir, name, files, err);
    if (!rc)
        rc = fv_output_plan_add_series(p, "--out", dir, mode, ".pvd", err);
    if (!rc)
        rc = fv_output_plan_add_series(p, "--out", dir, mode, ".vtp", err);
    if (!rc)
        rc = fv_output_plan_add_series(p, "--out", dir, flutter_mode, ".vtp", err);
    return rc;
}

int fvfl_flutter_plan_outputs(fvfl_flutter_outputs *w, const fv_case *c, fv_output_plan *p, char *json_buf,
                                size_t n, fv_error *err)
{
    int derived = !w->json_path && w->out_dir;
    if (derived) {
        snprintf(json_buf, n, "%s/%s_flutter.json", w->out_dir, c->name);
        w->json_path = json_buf;
    }
    if (w->nastran && c->structure.model != FV_STRUCT_BEAM)
        return fv_fail(err, FV_ERR_INVALID, "--nastran: the deck is written for the beam (structure.model \"beam\")");
    int rc = FV_OK;
    if (w->out_dir) {
        char und[300];
        snprintf(und, sizeof und, "%s_undeformed", c->name);
        if (!(rc = fv_output_plan_add_dir(p, "--out", w->out_dir, err)) &&
            !(rc = plan_files(p, w->out_dir, c->name, err)))
            rc = plan_files(p, w->out_dir, und, err);
    }
    if (!rc)
        rc = fv_output_plan_add(p, derived ? "--out" : "--json", w->json_path, err);
    if (!rc)
        rc = fv_output_plan_add(p, "--nastran", w->nastran, err);
    return rc;
}

int fvfl_flutter_check_outputs(fvfl_flutter_outputs *w, const fv_case *c, const char *const *inputs,
                                 char *json_buf, size_t n, fv_error *err)
{
    fv_output_plan p;
    fv_output_plan_init(&p);
    int rc = fvfl_flutter_plan_outputs(w, c, &p, json_buf, n, err);
    if (!rc)
        rc = fv_output_plan_check(&p, inputs, err);
    fv_output_plan_free(&p);
    return rc;
}

int fvfl_flutter_deliver(const fvfl_flutter_outputs *w, const fv_case *c, const fv_mesh *m,
                           const fv_flutter_analysis *main_run, const fv_flutter_analysis *und, fv_error *err)
{
    int deformed = main_run->deformed;
    /* standard output carries the JSON alone with --json - */
    int json_stdout = (w->json_path && !strcmp(w->json_path, "-")) || w->stdout_taken;
    FILE *say = json_stdout ? stderr : stdout;
    int quiet = w->quiet || json_stdout;
    char line[512];
    fvfl_flutter_summary(main_run, line, sizeof line);
    fprintf(say, "%s%s\n", deformed ? (main_run->matched ? "matched: " : "deformed: ") : "", line);
    if (main_run->has_static)
        fprintf(say, "  static state at %.4g m/s: CL %.6f, tip displacement [%+.5f %+.5f %+.5f] m\n",
                main_run->static_speed, main_run->CL, main_run->tip[0], main_run->tip[1], main_run->tip[2]);
    if (und) {
        fvfl_flutter_summary(und, line, sizeof line);
        fprintf(say, "undeformed: %s\n", line);
        if (und->res.has_flutter && main_run->res.has_flutter)
            fprintf(say, "  flutter speed change %+.2f %%\n",
                    100.0 * (main_run->res.flutter_speed / und->res.flutter_speed - 1.0));
    }
    int rc;
    if (w->out_dir) {
        if ((rc = fvfl_flutter_write_files(w->out_dir, c->name, c, m, main_run, w->gnuplot, err)))
            return rc;
        if (und) {
            char name[200];
            snprintf(name, sizeof name, "%s_undeformed", c->name);
            if ((rc = fvfl_flutter_write_files(w->out_dir, name, c, m, und, w->gnuplot, err)) ||
                (rc = fvfl_flutter_write_compare(w->out_dir, c->name, c, main_run, und, w->gnuplot, err)))
                return rc;
        }
    }
    if (w->json_path) {
        if ((rc = fvfl_flutter_write_json(w->json_path, c, main_run, und, err)))
            return rc;
        if (!quiet)
            fprintf(say, "  wrote %s\n", w->json_path);
    }
    if (w->nastran) {
        FILE *f;
        if ((rc = fv_output_open(w->nastran, &f, err)) == FV_OK) {
            fputs(main_run->nastran ? main_run->nastran : "", f);
            rc = fv_output_close(f, w->nastran, err);
        }
        if (rc)
            return rc;
        if (!quiet)
            fprintf(say, "  wrote %s (Nastran SOL 145)\n", w->nastran);
    }
    if (w->out_dir && !quiet)
        fprintf(say, "  wrote %s/%s_vgf.{png,svg} (V-g above V-f)%s, _vg.{csv,png,svg}, _vf.{csv,png,svg}, _mode<N>.pvd%s\n",
                w->out_dir, c->name, und ? ", _compare.{png,svg}" : "", main_run->res.has_flutter ? ", _flutter_mode.pvd" : "");
    fflush(stdout);
    return FV_OK;
}
