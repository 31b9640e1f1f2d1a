/* `flexvlm gust CASE.json [--json F|-] [--out DIR]`: gust loads of the
 * case's wing (docs/GUST.md): the discrete 1-cos gusts of CS-25.341(a) and
 * von Karman turbulence of CS-25.341(b) by the modal frequency response
 * about the static equilibrium (or the undeformed wing), loads by force
 * summation over the 1 g state. Progress on stderr, the summary on stdout,
 * files only after the analyses succeeded. Exit 0 done, 1 failed, 2 bad input. */
#include "commands.h"
#include "flexvlm_intree/validated.h"
#include "analysis_args.h"
#include "case_start.h"
#include "fvargs.h"
#include "fvplot.h"
#include "flexvlm/gust_analysis.h"
#include "gust_write.h"
#include "flutter_say.h"
#include "report.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef fva_analysis_args options;

static fva_result parse_args(int argc, char **argv, options *o)
{
    const fva_analysis_spec as = {
        .program = "flexvlm gust",
        .about = "Gust loads of the case's wing (its `gust` object: docs/GUST.md): 1-cos "
                 "gusts and von Karman turbulence about its static equilibrium.",
        .json_help = "results JSON (default DIR/<case>_gust.json with --out; '-' = standard output)",
        .out_help = "time-history, envelope and station CSV and their plots (created if missing)"};
    return fva_parse_analysis(&as, argc, argv, o);
}

/* ---- results ---------------------------------------------------------------- */


/* ---- the command ------------------------------------------------------------------ */

static int fail(const options *o, const fv_error *err)
{
    fva_error("flexvlm gust", o->case_path, err->msg);
    return fva_exit_status_of(err->code);
}

static int run(const options *o, const fv_case *c, const char *json_path)
{
    fv_error err;
    fv_error_clear(&err);
    fv_mesh m;
    memset(&m, 0, sizeof m);
    fv_gust_analysis main_run, und;
    memset(&main_run, 0, sizeof main_run);
    memset(&und, 0, sizeof und);
    int have_und = 0, json_stdout = json_path && !strcmp(json_path, "-");
    FILE *say = json_stdout ? stderr : stdout;
    fv_gust_analysis_opts go = {.quiet = o->quiet, .say = fvfl_say_stderr, .label = c->gust.deformed ? "deformed " : ""};
    int rc = fv_mesh_build_validated(c, &m, &err);
    if (rc == FV_OK)
        rc = fv_gust_analysis_run(c, &m, c->gust.deformed, &go, &main_run, &err);
    if (rc == FV_OK && c->gust.compare && c->gust.deformed) {
        go.label = "undeformed ";
        rc = fv_gust_analysis_run(c, &m, 0, &go, &und, &err);
        have_und = rc == FV_OK;
    }
    fvfl_gust_outputs w = {.out_dir = o->out_dir, .json_path = json_path, .gnuplot = o->gnuplot,
                             .quiet = o->quiet, .program = "flexvlm gust"};
    if (rc == FV_OK)
        rc = fvfl_gust_deliver(&w, say, c, &main_run, have_und ? &und : NULL, &err);
    int status = rc == FV_OK ? 0 : fail(o, &err);
    fv_gust_analysis_free(&main_run);
    fv_gust_analysis_free(&und);
    fv_mesh_free(&m);
    return status;
}

/* --out's files (write_csvs, write_plots; the undeformed set beside them)
 * and the JSON, checked together: none an input, no two the same file. */
static int check_outputs(const options *o, const fv_case *c, const char *json_path, const char *const *inputs,
                         fv_error *err)
{
    fv_output_plan p;
    fv_output_plan_init(&p);
    int rc = o->out_dir ? fvfl_gust_plan_outputs(&p, o->out_dir, c, err) : FV_OK;
    if (!rc)
        rc = fv_output_plan_add(&p, o->json_path ? "--json" : "--out", json_path, err);
    if (!rc)
        rc = fv_output_plan_check(&p, inputs, err);
    fv_output_plan_free(&p);
    return rc;
}

int cli_cmd_gust(int argc, char **argv)
{
    options o;
    fv_case c;
    fva_result pr = parse_args(argc, argv, &o);
    int status = fva_case_start(pr, "flexvlm gust", o.case_path, &c);
    if (status >= 0)
        return status;
    fv_error err;
    char json_buf[4096];
    const char *json_path = o.json_path;
    if (!json_path && o.out_dir) {
        snprintf(json_buf, sizeof json_buf, "%s/%s_gust.json", o.out_dir, c.name);
        json_path = json_buf;
    }
    const char *inputs[] = {o.case_path, NULL};
    if (!c.has_gust) {
        fva_error("flexvlm gust", o.case_path, "gust: the case has no gust object (docs/GUST.md)");
        status = 2;
    } else if (check_outputs(&o, &c, json_path, inputs, &err) != FV_OK) {
        fva_error("flexvlm gust", o.case_path, err.msg);
        status = 2;
    } else {
        for (int h = 0; c.gust.has_discrete && h < c.gust.n_gradients; h++)
            if (c.gust.gradients[h] < 9.0 || c.gust.gradients[h] > 107.0)
                fprintf(stderr, "flexvlm gust: warning: gust.discrete.gradients[%d] = %g m is outside CS-25.341(a)'s "
                                "9-107 m\n", h, c.gust.gradients[h]);
        if (json_path && !strcmp(json_path, "-"))
            o.quiet = 1;
        status = run(&o, &c, json_path);
    }
    fv_case_free(&c);
    return status;
}
