/* Every program and sub-command parses its options with the one strict
 * parser (clients/args): --help on standard output with exit 0, unknown
 * options named as unknown, bad values (a count given as 1e3, 0 where a
 * count must be positive, a word or nan for a number, a domain id above
 * 232) refused with exit 2 and a message naming the option, before any
 * work is done. */
#include "clirun.h"
#include "fvtest.h"

#include <stdio.h>
#include <string.h>

static char flexvlm[1024], beam[1024], ccx[1024], monitor[1024], example[1100];

static void help_ok(const char *program, const char *args, const char *usage_line)
{
    clirun_result r = clirun(program, args);
    fvt_check_(r.rc == 0, __FILE__, __LINE__, args);
    fvt_check_(clirun_contains(r.out, usage_line), __FILE__, __LINE__, usage_line);
    fvt_check_(r.err[0] == '\0', __FILE__, __LINE__, "help: nothing on stderr");
    clirun_free(&r);
}

/* Exit 2, one message on stderr naming want (and nothing computed). */
static void usage_error(const char *program, const char *args, const char *want)
{
    clirun_result r = clirun(program, args);
    if (r.rc != 2 || !clirun_contains(r.err, want))
        fprintf(stderr, "  %s %s -> rc %d, stderr: %s", program, args, r.rc, r.err);
    fvt_check_(r.rc == 2, __FILE__, __LINE__, args);
    fvt_check_(clirun_contains(r.err, want), __FILE__, __LINE__, want);
    fvt_check_(!clirun_contains(r.out, "CL"), __FILE__, __LINE__, "nothing computed");
    clirun_free(&r);
}

int main(void)
{
    if (clirun_init())
        return 1;
    clirun_program("clients/cli/flexvlm", flexvlm, sizeof flexvlm);
    clirun_program("clients/beam/flexvlm-beam", beam, sizeof beam);
    clirun_program("clients/ccx/flexvlm-ccx", ccx, sizeof ccx);
    clirun_program("clients/monitor/flexvlm-monitor", monitor, sizeof monitor);
    char src[1024], args[4096];
    fvt_source_path("examples/ae249_flexible.json", src, sizeof src);
    snprintf(example, sizeof example, "'%s'", src);

    help_ok(flexvlm, "--help", "usage: flexvlm COMMAND");
    help_ok(flexvlm, "solve --help", "usage: flexvlm solve CASE.json");
    help_ok(flexvlm, "coupled --help", "usage: flexvlm coupled CASE.json");
    help_ok(flexvlm, "beam --help", "usage: flexvlm beam CASE.json");
    help_ok(flexvlm, "bench --help", "usage: flexvlm bench");
    help_ok(flexvlm, "coupled x.json -h", "--max-iterations N");

    const char *bad_coupling[][2] = {
        {"--max-iterations 1e3", "--max-iterations: '1e3' is not an integer"},
        {"--max-iterations 0", "--max-iterations: 0 is out of range"},
        {"--increments -2", "--increments: -2 is out of range"},
        {"--relaxation abc", "--relaxation: 'abc' is not a number"},
        {"--relaxation 0", "--relaxation: 0 is out of range"},
        {"--tolerance nan", "--tolerance: 'nan' is not a finite"},
        {"--tolerance 1e400", "--tolerance: '1e400' is not a finite"},
        {"--acceleration fast", "--acceleration: 'fast' is not one of constant|aitken|iqn-ils"},
        {"--max-iterations", "--max-iterations needs a value"},
        {"--frob", "unknown option '--frob'"},
        {"--frob 3", "unknown option '--frob'"},
    };
    for (size_t k = 0; k < sizeof bad_coupling / sizeof *bad_coupling; k++) {
        snprintf(args, sizeof args, "coupled %s %s", example, bad_coupling[k][0]);
        usage_error(flexvlm, args, bad_coupling[k][1]);
    }
    snprintf(args, sizeof args, "solve %s --frob", example);
    usage_error(flexvlm, args, "flexvlm solve: unknown option '--frob'");
    snprintf(args, sizeof args, "solve %s --json", example);
    usage_error(flexvlm, args, "--json needs a value");
    snprintf(args, sizeof args, "solve %s %s", example, example);
    usage_error(flexvlm, args, "unexpected argument");
    snprintf(args, sizeof args, "beam %s", example);
    usage_error(flexvlm, args, "--loads FILE is required");
    usage_error(flexvlm, "bench --panels 1e3", "--panels: '1e3' is not an integer");
    usage_error(flexvlm, "bench --panels 3", "--panels: 3 is out of range [4, 20000]");
    usage_error(flexvlm, "bench --frob", "flexvlm bench: unknown option '--frob'");

#ifdef FV_TEST_DDS_CLIENTS
    help_ok(beam, "--help", "usage: flexvlm-beam CASE.json");
    help_ok(ccx, "--help", "--work-dir DIR");
    help_ok(monitor, "--help", "usage: flexvlm-monitor");
    char server[1024];
    clirun_program("server/flexvlm-server", server, sizeof server);
    help_ok(server, "--help", "--config FILE");
    usage_error(monitor, "--frob", "flexvlm-monitor: unknown option '--frob'");
    usage_error(monitor, "--runs 1.5", "--runs: '1.5' is not an integer");
    usage_error(monitor, "--duration -1", "--duration: -1 is out of range");
    const char *progs[] = {beam, ccx};
    for (int p = 0; p < 2; p++) {
        for (size_t k = 0; k < sizeof bad_coupling / sizeof *bad_coupling; k++) {
            snprintf(args, sizeof args, "%s %s", example, bad_coupling[k][0]);
            usage_error(progs[p], args, bad_coupling[k][1]);
        }
        snprintf(args, sizeof args, "%s --domain 233", example);
        usage_error(progs[p], args, "--domain: 233 is out of range [0, 232]");
        snprintf(args, sizeof args, "%s --domain 156abc", example);
        usage_error(progs[p], args, "--domain: '156abc' is not an integer");
        snprintf(args, sizeof args, "%s --call-timeout 0", example);
        usage_error(progs[p], args, "--call-timeout: 0 is out of range");
        usage_error(progs[p], "--quiet", "no CASE.json given");
    }
    snprintf(args, sizeof args, "%s --ccx-timeout nan", example);
    usage_error(ccx, args, "--ccx-timeout: 'nan' is not a finite");
#endif
    return fvt_finish("cli_options");
}
