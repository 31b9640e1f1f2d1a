/* How every case sub-command of `flexvlm` starts (coupled, flutter, gust):
 * its arguments parsed, then its case file loaded, with the same exit
 * statuses and the same one-line error, in one place. */
#ifndef FLEXVLM_ARGS_CASE_START_H
#define FLEXVLM_ARGS_CASE_START_H

#include "fvargs.h"
#include "flexvlm/flexvlm.h"

/* pr: what the command's parser returned; program: "flexvlm flutter".
 * -1: go on, *c loaded (the caller frees it); else the exit status to
 * return (help shown 0, bad usage 2, a case that does not load 2, its
 * message on stderr), *c not loaded. */
int fva_case_start(fva_result pr, const char *program, const char *case_path, fv_case *c);

#endif
