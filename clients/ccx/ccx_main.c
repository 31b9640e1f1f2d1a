/* `flexvlm-ccx CASE.json [--json FILE] [--out DIR] [options]`: command line
 * of the CalculiX structural client (the run is in ccx_client_run.c).
 * Exit status: 0 converged, 1 failed, 2 usage. */
#include "ccx_client.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    fputs("usage: flexvlm-ccx CASE.json [--json FILE] [--out DIR] [options]\n"
          "  Static aeroelastic equilibrium: CalculiX shells (this process, ccx runs)\n"
          "  with the aerodynamic loads from flexvlm-server over DDS.\n"
          "  --json FILE             summary JSON (default DIR/<case>_coupled.json with --out)\n"
          "  --out DIR               VTK series DIR/<case>.pvd + DIR/<case>_NNNN.vtp\n"
          "  --ccx PROGRAM           ccx executable (default: ccx from PATH)\n"
          "  --work-dir DIR          where the ccx job directories go (default $TMPDIR or /tmp)\n"
          "  --keep-jobs             keep every ccx job directory\n"
          "  --ccx-timeout S         limit per ccx run (default 300)\n"
          "  --name NAME             client name for the server and the monitor\n"
          "  --domain N              DDS domain id\n"
          "  --connect-timeout S     to find the server (default 10)\n"
          "  --call-timeout S        per loads request attempt (default 30)\n"
          "  --acceleration constant|aitken|iqn-ils  --relaxation W  --increments N\n"
          "  --max-iterations N  --tolerance T       override the case's coupling\n"
          "  --quiet                 no per-iteration lines\n"
          "  DDS: set CYCLONEDDS_URI (e.g. file://.../deploy/dds/loopback.xml).\n",
          f);
}

static int number(const char *opt, const char *v, double *out)
{
    char *end;
    double x = strtod(v, &end);
    if (end == v || *end) {
        fprintf(stderr, "flexvlm-ccx: %s: '%s' is not a number\n", opt, v);
        return 2;
    }
    *out = x;
    return 0;
}

static int parse(int argc, char **argv, fvccx_client_args *a)
{
    memset(a, 0, sizeof *a);
    a->domain_id = -1;
    for (int i = 1; i < argc; i++) {
        const char *o = argv[i];
        if (!strcmp(o, "-h") || !strcmp(o, "--help")) {
            usage(stdout);
            exit(0);
        }
        if (!strcmp(o, "--keep-jobs")) {
            a->keep_jobs = 1;
            continue;
        }
        if (!strcmp(o, "--quiet")) {
            a->quiet = 1;
            continue;
        }
        if (o[0] != '-') {
            if (a->case_path) {
                fprintf(stderr, "flexvlm-ccx: unexpected argument '%s'\n", o);
                return 2;
            }
            a->case_path = o;
            continue;
        }
        if (i + 1 >= argc) {
            fprintf(stderr, "flexvlm-ccx: %s: missing value or unknown option\n", o);
            return 2;
        }
        const char *v = argv[++i];
        double x = 0;
        int rc = 0;
        if (!strcmp(o, "--json")) a->json_path = v;
        else if (!strcmp(o, "--out")) a->out_dir = v;
        else if (!strcmp(o, "--ccx")) a->ccx = v;
        else if (!strcmp(o, "--work-dir")) a->work_dir = v;
        else if (!strcmp(o, "--name")) a->name = v;
        else if (!strcmp(o, "--acceleration")) a->acceleration = v;
        else if (!strcmp(o, "--relaxation")) rc = number(o, v, &a->relaxation);
        else if (!strcmp(o, "--tolerance")) rc = number(o, v, &a->tolerance);
        else if (!strcmp(o, "--ccx-timeout")) rc = number(o, v, &a->ccx_timeout);
        else if (!strcmp(o, "--call-timeout")) rc = number(o, v, &a->call_timeout);
        else if (!strcmp(o, "--connect-timeout")) rc = number(o, v, &a->connect_timeout);
        else if (!strcmp(o, "--increments")) { rc = number(o, v, &x); a->increments = (int)x; }
        else if (!strcmp(o, "--max-iterations")) { rc = number(o, v, &x); a->max_iterations = (int)x; }
        else if (!strcmp(o, "--domain")) { rc = number(o, v, &x); a->domain_id = (int)x; }
        else {
            fprintf(stderr, "flexvlm-ccx: unknown option '%s'\n", o);
            return 2;
        }
        if (rc)
            return rc;
    }
    if (!a->case_path) {
        usage(stderr);
        return 2;
    }
    return 0;
}

int main(int argc, char **argv)
{
    fvccx_client_args a;
    int rc = parse(argc, argv, &a);
    return rc ? rc : fvccx_client_run(&a);
}
