/* The library's own version, compiled in from the generated version.h, so a
 * program can tell which libflexvlm.so it actually loaded (the header it was
 * compiled with may be older). */
#include "flexvlm/flexvlm.h"

const char *fv_version(void)
{
    return FLEXVLM_VERSION_STRING;
}
