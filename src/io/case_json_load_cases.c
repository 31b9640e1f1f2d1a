/* The `load_cases` array of a case: flight conditions of the same wing,
 * each with a name, speed, density or an ISA altitude, an optional Mach
 * number and alpha_deg and/or trim. An altitude is resolved here into the
 * ISA density and, unless the load case gives its Mach number, into
 * M = speed / ISA speed of sound, so the case holds the values solved with.
 * Range checks are fv_case_validate's (check_load_cases). A load case runs
 * as the case it stands for (fv_load_case_case), the one derivation every
 * program uses. */
#include "case_json_parts.h"
#include "flexvlm/load_cases.h"

#include <stdio.h>
#include <stdlib.h>

static int parse_load_case(const cJSON *o, const fv_case *c, int k, fv_load_case *lc, fv_error *err)
{
    static const char *const keys[] = { "name", "speed", "density", "altitude", "mach", "alpha_deg", "trim", NULL };
    char path[48], key[64];
    snprintf(path, sizeof path, "load_cases[%d]", k);
    if (!cJSON_IsObject(o))
        return fv_fail(err, FV_ERR_INVALID, "%s: expected an object", path);
    lc->trim = c->trim; /* the defaults of fv_case_init (a top-level trim is refused) */
    lc->trim.kind = FV_TRIM_NONE;
    int rc;
    if ((rc = fvj_check_keys(o, path, keys, err)) ||
        (rc = fvj_string(o, path, "name", FVJ_REQUIRED, lc->name, sizeof lc->name, err)) ||
        (rc = fvj_number(o, path, "speed", FVJ_REQUIRED, &lc->speed, err)))
        return rc;
    int has_rho = cJSON_GetObjectItemCaseSensitive(o, "density") != NULL;
    lc->has_altitude = cJSON_GetObjectItemCaseSensitive(o, "altitude") != NULL;
    if (has_rho == lc->has_altitude)
        return fv_fail(err, FV_ERR_INVALID, "%s: give exactly one of \"density\" [kg/m^3] or \"altitude\" [m, ISA]%s",
                       path, has_rho ? " (both given)" : "");
    lc->mach_given = cJSON_GetObjectItemCaseSensitive(o, "mach") != NULL;
    lc->has_alpha = cJSON_GetObjectItemCaseSensitive(o, "alpha_deg") != NULL;
    if ((rc = fvj_number(o, path, "density", FVJ_OPTIONAL, &lc->density, err)) ||
        (rc = fvj_number(o, path, "altitude", FVJ_OPTIONAL, &lc->altitude, err)) ||
        (rc = fvj_number(o, path, "mach", FVJ_OPTIONAL, &lc->mach, err)) ||
        (rc = fvj_number(o, path, "alpha_deg", FVJ_OPTIONAL, &lc->alpha_deg, err)))
        return rc;
    const cJSON *t = cJSON_GetObjectItemCaseSensitive(o, "trim");
    snprintf(key, sizeof key, "%s.trim", path);
    if (t && (rc = fv_case_json_trim(t, key, &lc->trim, err)))
        return rc;
    if (lc->has_altitude) {
        fv_atmosphere a;
        snprintf(key, sizeof key, "%s.altitude", path);
        if ((rc = fv_isa(lc->altitude, key, &a, err)))
            return rc;
        lc->density = a.density;
        if (!lc->mach_given)
            lc->mach = lc->speed / a.speed_of_sound;
    }
    return FV_OK;
}

int fv_case_json_load_cases(const cJSON *root, fv_case *c, fv_error *err)
{
    const cJSON *arr;
    int rc = fvj_member(root, "", "load_cases", FVJ_OPTIONAL, &arr, err);
    if (rc || !arr)
        return rc;
    int n = cJSON_IsArray(arr) ? cJSON_GetArraySize(arr) : 0;
    if (n < 1)
        return fv_fail(err, FV_ERR_INVALID, "load_cases: expected a non-empty array of load case objects");
    if (n > FV_CASE_MAX_LOAD_CASES)
        return fv_fail(err, FV_ERR_LIMIT, "load_cases: %d load cases, at most %d allowed", n, FV_CASE_MAX_LOAD_CASES);
    c->load_cases = calloc((size_t)n, sizeof *c->load_cases);
    if (!c->load_cases)
        return fv_fail(err, FV_ERR_NOMEM, "load_cases");
    c->n_load_cases = n;
    int k = 0;
    for (const cJSON *o = arr->child; o; o = o->next, k++)
        if ((rc = parse_load_case(o, c, k, &c->load_cases[k], err)))
            return rc;
    return FV_OK;
}

int fv_load_case_case(const char *case_text, const fv_case *c, int k, fv_case *ck, char **text, fv_error *err)
{
    char *t = NULL;
    int rc = fv_load_case_json(case_text, c, k, &t, err);
    if (!rc)
        rc = fv_case_parse_json(t, ck, err);
    if (rc || !text)
        free(t);
    else
        *text = t;
    return rc;
}
