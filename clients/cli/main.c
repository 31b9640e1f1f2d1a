/* Entry point of the `flexvlm` command: global options (--help, --version)
 * and dispatch to one sub-command per cmd_*.c file. Each sub-command parses
 * its own arguments (argv[0] is the sub-command name) and returns the exit
 * status: 0 success, 1 failure (message on stderr), 2 usage error. */
#include "commands.h"
#include "fvargs.h"

#include "flexvlm/flexvlm.h"

#include <stdio.h>
#include <string.h>

typedef struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
} command;

static const command COMMANDS[] = {
    { "solve", cli_cmd_solve, "rigid aerodynamic solve of a case (VLM4FW method), writes loads and mesh files" },
    { "coupled", cli_cmd_coupled, "static aeroelastic equilibrium in one process (VLM + beam or CalculiX)" },
    { "flutter", cli_cmd_flutter, "flutter and divergence (modes, strip theory, p-k / g), undeformed or deformed" },
    { "gust", cli_cmd_gust, "gust loads: 1-cos gusts and von Karman turbulence about the static equilibrium" },
    { "beam", cli_cmd_beam, "nonlinear beam under given loads" },
    { "bench", cli_cmd_bench, "speed and memory benchmark of the solver" },
};

static void usage(FILE *f)
{
    fputs("usage: flexvlm COMMAND [ARGS...]\n"
          "       flexvlm --help | --version\n"
          "Vortex-lattice aerodynamics of flexible wings.\n\ncommands:\n", f);
    for (size_t k = 0; k < sizeof COMMANDS / sizeof *COMMANDS; k++)
        fprintf(f, "  %-8s %s\n", COMMANDS[k].name, COMMANDS[k].summary);
    fputs("\n'flexvlm COMMAND --help' describes the arguments of a command.\n"
          "Case files: docs/CASE_FORMAT.md; output files: docs/FILES.md.\n", f);
}

static int run(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return 2;
    }
    const char *a = argv[1];
    if (!strcmp(a, "--help") || !strcmp(a, "-h") || !strcmp(a, "help")) {
        usage(stdout);
        return 0;
    }
    if (!strcmp(a, "--version") || !strcmp(a, "-V")) {
        printf("flexvlm %s\n", FLEXVLM_VERSION_STRING);
        return 0;
    }
    for (size_t k = 0; k < sizeof COMMANDS / sizeof *COMMANDS; k++)
        if (!strcmp(a, COMMANDS[k].name))
            return COMMANDS[k].run(argc - 1, argv + 1);
    fprintf(stderr, "flexvlm: unknown command '%s' (try 'flexvlm --help')\n", a);
    return 2;
}

int main(int argc, char **argv)
{
    fva_program_start();
    return fva_finish("flexvlm", run(argc, argv));
}
