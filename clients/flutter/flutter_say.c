/* The programs print the analyses' progress on standard error, as they did
 * when the analyses lived here: the same text, a newline after each line. */
#include "flutter_say.h"

#include <stdio.h>

void fvfl_say_stderr(void *ctx, const char *line)
{
    (void)ctx;
    fprintf(stderr, "%s\n", line);
}
