/* A load case's own case made ready for a coupled run, and its outcome and
 * Mach warning begun (load_case_expand.h): the same for `flexvlm solve`,
 * `flexvlm coupled` and the structural clients. */
#include "load_case_expand.h"

#include <stdio.h>

int fva_load_case_coupled(const char *case_text, const fv_case *c, int k, const char *case_path,
                          const fva_coupling *overrides, fv_case *ck, fv_error *err)
{
    int rc = fv_load_case_case(case_text, c, k, ck, NULL, err);
    if (rc)
        return rc;
    rc = fv_case_set_base_dir(ck, case_path, err);
    if (!rc)
        rc = fva_coupling_apply(overrides, ck, err);
    if (rc)
        fv_case_free(ck);
    return rc;
}

void fva_load_case_begin(const char *program, const fv_case *c, int k, const fv_case *ck, fv_load_case_outcome *out)
{
    fv_load_case_outcome_init(out, c, k, ck->name);
    char warn[256], key[64];
    snprintf(key, sizeof key, "load_cases[%d].mach", k);
    if (fv_mach_warning(ck->flow.mach, key, warn, sizeof warn))
        fprintf(stderr, "%s: warning: %s\n", program, warn);
}
