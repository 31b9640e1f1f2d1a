/* Where the progress lines of the library's flutter and gust analyses go in
 * the programs: standard error, one line each (the library never prints; it
 * hands each line to the fv_line_fn of its options). */
#ifndef FLEXVLM_FLUTTER_SAY_H
#define FLEXVLM_FLUTTER_SAY_H

/* An fv_line_fn (flexvlm/analysis_structure.h); ctx unused. */
void fvfl_say_stderr(void *ctx, const char *line);

#endif
