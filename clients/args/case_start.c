/* The common start of the case sub-commands (case_start.h): the exit status
 * of the parse, and the case file loaded with its message on stderr. */
#include "case_start.h"

#include <stdio.h>

int fva_case_start(fva_result pr, const char *program, const char *case_path, fv_case *c)
{
    if (pr != FVA_PARSED)
        return fva_exit_status(pr);
    fv_error err;
    if (fv_case_load_file(case_path, c, &err) != FV_OK) {
        fprintf(stderr, "%s: %s\n", program, err.msg);
        return 2;
    }
    return -1;
}
