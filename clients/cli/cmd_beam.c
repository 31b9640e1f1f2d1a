/* Placeholder for `flexvlm beam` so that the command links; its owner
 * replaces this file with the real sub-command. */
#include "commands.h"

#include <stdio.h>

int fv_cmd_beam(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    fputs("flexvlm beam: not implemented yet\n", stderr);
    return 2;
}
