/* Placeholder for `flexvlm bench` so that the command links; its owner
 * replaces this file with the real sub-command. */
#include "commands.h"

#include <stdio.h>

int fv_cmd_bench(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fputs("flexvlm bench: not implemented yet\n", stderr);
    return 2;
}
