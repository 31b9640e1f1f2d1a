/* The command-line options every structural client shares, one table so
 * flexvlm-beam and flexvlm-ccx accept the same spelling and ranges. */
#include "cosim.h"
#include "flexvlm_wire.h"

#include <stdio.h>
#include <string.h>

void fvcosim_args_init(fvcosim_args *a)
{
    memset(a, 0, sizeof *a);
    a->domain_id = -1;
    a->reconnect_timeout = 60.0;
    fva_coupling_init(&a->overrides);
}

void fvcosim_option_table(fvcosim_args *a, fva_option out[FVCOSIM_TABLE_LEN])
{
    int k = 0;
    out[k++] = (fva_option){.name = "--json", .kind = FVA_STRING, .target = &a->json_path, .metavar = "FILE",
                            .help = "summary JSON (default DIR/<case>_coupled.json with --out); with\n"
                                    "load_cases the load-case table and envelope (per-case summaries in DIR)"};
    out[k++] = (fva_option){.name = "--out", .kind = FVA_STRING, .target = &a->out_dir, .metavar = "DIR",
                            .help = "VTK series DIR/<case>.pvd + DIR/<case>_NNNN.vtp (created if missing)"};
    out[k++] = (fva_option){.name = "--name", .kind = FVA_STRING, .target = &a->name, .metavar = "NAME",
                            .help = "client name for the server and the monitor"};
    out[k++] = (fva_option){.name = "--domain", .kind = FVA_INT, .target = &a->domain_id, .metavar = "N",
                            .lo = 0, .hi = 232, .help = "DDS domain id, 0..232 (default FLEXVLM_DOMAIN_ID or 0)"};
    out[k++] = (fva_option){.name = "--server", .kind = FVA_STRING, .target = &a->server, .metavar = "ID",
                            .help = "use this server of the pool (default FLEXVLM_SERVER, else the least loaded)"};
    out[k++] = (fva_option){.name = "--connect-timeout", .kind = FVA_DOUBLE, .target = &a->connect_timeout,
                            .metavar = "S", .lo = 0, .hi = 86400, .flags = FVA_LO_OPEN,
                            .help = "to find the server (default 10)"};
    out[k++] = (fva_option){.name = "--call-timeout", .kind = FVA_DOUBLE, .target = &a->call_timeout,
                            .metavar = "S", .lo = 0, .hi = 86400, .flags = FVA_LO_OPEN,
                            .help = "per loads request attempt (default 30; Q(k) requests 20 times that)"};
    out[k++] = (fva_option){.name = "--reconnect-timeout", .kind = FVA_DOUBLE, .target = &a->reconnect_timeout,
                            .metavar = "S", .lo = 0, .hi = 86400,
                            .help = "wait this long for a live server when ours died (default 60, 0 = fail)"};
    out[k++] = (fva_option){.name = "--checkpoint", .kind = FVA_STRING, .target = &a->checkpoint, .metavar = "FILE",
                            .help = "written after every converged increment\n"
                                    "(default DIR/<case>.checkpoint.json with --out)"};
    out[k++] = (fva_option){.name = "--resume", .kind = FVA_FLAG, .target = &a->resume,
                            .help = "continue from the checkpoint's last converged increment"};
    out[k++] = (fva_option){.name = "--flutter", .kind = FVA_FLAG, .target = &a->flutter,
                            .help = "then the case's flutter analyses, Q(k) from the server\n"
                                    "(DIR/<case>_flutter.json and the files of `flexvlm flutter --out DIR`)"};
    out[k++] = (fva_option){.name = "--gust", .kind = FVA_FLAG, .target = &a->gust,
                            .help = "then the case's gust analysis, its aerodynamic table from the\n"
                                    "server (the files of `flexvlm gust --out DIR`, DIR/<case>_gust.json; needs --out)"};
    out[k++] = (fva_option){.name = "--gnuplot", .kind = FVA_STRING, .target = &a->gnuplot, .metavar = "PROGRAM",
                            .help = "gnuplot executable for the flutter plots (default: gnuplot from PATH)"};
    out[k++] = (fva_option){.name = "--quiet", .kind = FVA_FLAG, .target = &a->quiet, .help = "no per-iteration lines"};
    out[k++] = (fva_option){.kind = FVA_END};
}

fva_result fvcosim_parse(const char *program, const char *about, const fva_option *own, int argc, char **argv,
                         fvcosim_args *a)
{
    fva_option shared[FVCOSIM_TABLE_LEN], coupling[FVA_COUPLING_TABLE_LEN];
    fvcosim_option_table(a, shared);
    fva_coupling_table(&a->overrides, coupling);
    const fva_positional pos[] = {{"CASE.json", &a->case_path, 1}, {NULL, NULL, 0}};
    fva_spec spec = {.program = program, .synopsis = "CASE.json [--json FILE] [--out DIR] [options]",
                     .about = about, .positional = pos,
                     .epilog = "DDS: set CYCLONEDDS_URI (e.g. file://.../deploy/dds/loopback.xml).\n"};
    int g = 0;
    if (own) {
        spec.group_titles[g] = "structure";
        spec.groups[g++] = own;
    }
    spec.group_titles[g] = "run";
    spec.groups[g++] = shared;
    spec.group_titles[g] = "coupling overrides";
    spec.groups[g++] = coupling;
    fva_result r = fva_parse(&spec, argc, argv);
    /* The domain (--domain or FLEXVLM_DOMAIN_ID) and FLEXVLM_SERVICE through
     * the one parser the server and the monitor use, now: a bad value is bad
     * usage (exit 2)
     * before the case is read or any work is done. */
    dds_domainid_t dom;
    fv_error err;
    if (r == FVA_PARSED && (fvw_domain_id(a->domain_id, "--domain", &dom, &err) != FV_OK || fvw_service_check(&err))) {
        fprintf(stderr, "%s: %s\n", program, err.msg);
        return FVA_BAD_USAGE;
    }
    return r;
}

static int parse_and_run(const fvcosim_structure *s, const char *about, const fva_option *own, int (*ready)(void *ctx),
                         int argc, char **argv)
{
    fvcosim_args a;
    fvcosim_args_init(&a);
    fva_result pr = fvcosim_parse(s->program, about, own, argc, argv, &a);
    if (pr != FVA_PARSED)
        return fva_exit_status(pr);
    int status = ready ? ready(s->ctx) : 0;
    return status ? status : fvcosim_run(&a, s);
}

int fvcosim_main(const fvcosim_structure *s, const char *about, const fva_option *own, int (*ready)(void *ctx),
                 int argc, char **argv)
{
    fva_program_start();
    return fva_finish(s->program, parse_and_run(s, about, own, ready, argc, argv));
}
