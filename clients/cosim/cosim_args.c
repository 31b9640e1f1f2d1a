/* The command-line options every structural client shares, parsed in one
 * place so flexvlm-beam and flexvlm-ccx accept the same spelling. */
#include "cosim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void fvcosim_args_init(fvcosim_args *a)
{
    memset(a, 0, sizeof *a);
    a->domain_id = -1;
    a->reconnect_timeout = 60.0;
}

const char *fvcosim_usage(void)
{
    return "  --json FILE             summary JSON (default DIR/<case>_coupled.json with --out)\n"
           "  --out DIR               VTK series DIR/<case>.pvd + DIR/<case>_NNNN.vtp\n"
           "  --name NAME             client name for the server and the monitor\n"
           "  --domain N              DDS domain id\n"
           "  --connect-timeout S     to find the server (default 10)\n"
           "  --call-timeout S        per loads request attempt (default 30)\n"
           "  --reconnect-timeout S   wait this long for a restarted server (default 60, 0 = fail)\n"
           "  --checkpoint FILE       written after every converged increment\n"
           "                          (default DIR/<case>.checkpoint.json with --out)\n"
           "  --resume                continue from the checkpoint's last converged increment\n"
           "  --acceleration constant|aitken|iqn-ils  --relaxation W  --increments N\n"
           "  --max-iterations N  --tolerance T       override the case's coupling\n"
           "  --quiet                 no per-iteration lines\n"
           "  DDS: set CYCLONEDDS_URI (e.g. file://.../deploy/dds/loopback.xml).\n";
}

static int number(const char *program, const char *opt, const char *v, double *out)
{
    char *end;
    double x = strtod(v, &end);
    if (end == v || *end) {
        fprintf(stderr, "%s: %s: '%s' is not a number\n", program, opt, v);
        return -1;
    }
    *out = x;
    return 0;
}

int fvcosim_parse_option(const char *program, int argc, char **argv, int i, fvcosim_args *a)
{
    const char *o = argv[i];
    if (!strcmp(o, "--quiet") || !strcmp(o, "--resume")) {
        if (o[2] == 'q')
            a->quiet = 1;
        else
            a->resume = 1;
        return 1;
    }
    static const char *with_value[] = {"--json", "--out", "--checkpoint", "--name", "--acceleration", "--relaxation",
                                       "--tolerance", "--call-timeout", "--connect-timeout", "--reconnect-timeout", "--increments",
                                       "--max-iterations", "--domain"};
    int known = 0;
    for (size_t k = 0; k < sizeof with_value / sizeof with_value[0]; k++)
        known |= !strcmp(o, with_value[k]);
    if (!known)
        return 0;
    if (i + 1 >= argc) {
        fprintf(stderr, "%s: %s needs a value\n", program, o);
        return -1;
    }
    const char *v = argv[i + 1];
    double x = 0;
    int rc = 0;
    if (!strcmp(o, "--json")) a->json_path = v;
    else if (!strcmp(o, "--out")) a->out_dir = v;
    else if (!strcmp(o, "--checkpoint")) a->checkpoint = v;
    else if (!strcmp(o, "--name")) a->name = v;
    else if (!strcmp(o, "--acceleration")) a->acceleration = v;
    else if (!strcmp(o, "--relaxation")) rc = number(program, o, v, &a->relaxation);
    else if (!strcmp(o, "--tolerance")) rc = number(program, o, v, &a->tolerance);
    else if (!strcmp(o, "--call-timeout")) rc = number(program, o, v, &a->call_timeout);
    else if (!strcmp(o, "--connect-timeout")) rc = number(program, o, v, &a->connect_timeout);
    else if (!strcmp(o, "--reconnect-timeout")) rc = number(program, o, v, &a->reconnect_timeout);
    else {
        rc = number(program, o, v, &x);
        if (!rc && (x != (int)x || x < 0)) {
            fprintf(stderr, "%s: %s: '%s' is not a non-negative whole number\n", program, o, v);
            rc = -1;
        }
        if (!strcmp(o, "--increments")) a->increments = (int)x;
        else if (!strcmp(o, "--max-iterations")) a->max_iterations = (int)x;
        else a->domain_id = (int)x;
    }
    return rc ? -1 : 2;
}
