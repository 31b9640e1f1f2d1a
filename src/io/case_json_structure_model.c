/* The keys of `structure` that put CalculiX on the user's own model:
 * input (a .inp), wetted_nset and mapping (docs/CASE_FORMAT.md). Only the
 * strings and numbers are read here: the .inp itself is read by the
 * CalculiX client, which knows the case file's folder (fv_case.base_dir). */
#include "case_json_parts.h"

#include <string.h>

static int parse_mapping(const cJSON *s, fv_mapping_options *o, fv_error *err)
{
    static const char *const keys[] = { "method", "kernel", "support_radius", "max_distance", NULL };
    /* Indexed as fv_map_method / fv_rbf_kernel; "beam" is the beam
     * client's, not a shell model's. */
    static const char *const methods[] = { "rbf", "ips", "nearest", NULL };
    static const char *const kernels[] = { "auto", "tps", "wendland", NULL };
    const cJSON *m;
    int rc = fvj_member(s, "structure", "mapping", FVJ_OPTIONAL, &m, err);
    if (rc || !m)
        return rc;
    if (!cJSON_IsObject(m))
        return fv_fail(err, FV_ERR_INVALID, "structure.mapping: expected an object");
    int method = (int)o->method, kernel = (int)o->kernel;
    if ((rc = fvj_check_keys(m, "structure.mapping", keys, err)) ||
        (rc = fvj_enum(m, "structure.mapping", "method", FVJ_OPTIONAL, methods, &method, err)) ||
        (rc = fvj_enum(m, "structure.mapping", "kernel", FVJ_OPTIONAL, kernels, &kernel, err)) ||
        (rc = fvj_number(m, "structure.mapping", "support_radius", FVJ_OPTIONAL, &o->support_radius, err)) ||
        (rc = fvj_number(m, "structure.mapping", "max_distance", FVJ_OPTIONAL, &o->max_distance, err)))
        return rc;
    /* A kernel given to a method without one would be silently ignored. */
    if (method != FV_MAP_RBF)
        for (const char *const *k = keys + 1; k < keys + 3; k++)
            if (cJSON_GetObjectItemCaseSensitive(m, *k))
                return fv_fail(err, FV_ERR_INVALID, "structure.mapping.%s: only with method \"rbf\" (got \"%s\")",
                               *k, methods[method]);
    o->method = (fv_map_method)method;
    o->kernel = (fv_rbf_kernel)kernel;
    return FV_OK;
}

int fv_case_json_structure_model(const cJSON *s, int calculix, fv_case *c, fv_error *err)
{
    static const char *const model_keys[] = { "input", "wetted_nset", "mapping", NULL };
    /* Keys whose values the user's model carries itself. */
    static const char *const plate_keys[] = { "thickness", "E", "nu", "density", "point_masses", "point_loads",
                                              NULL };
    fv_structure *st = &c->structure;
    int has_input = cJSON_GetObjectItemCaseSensitive(s, "input") != NULL;
    if (!calculix || !has_input) {
        for (const char *const *k = model_keys; *k; k++)
            if (cJSON_GetObjectItemCaseSensitive(s, *k))
                return calculix ? fv_fail(err, FV_ERR_INVALID, "structure.%s: only with structure.input", *k)
                                : fv_fail(err, FV_ERR_INVALID, "structure.%s: not a key of model \"beam\"", *k);
        return FV_OK;
    }
    for (const char *const *k = plate_keys; *k; k++)
        if (cJSON_GetObjectItemCaseSensitive(s, *k))
            return fv_fail(err, FV_ERR_INVALID,
                           "structure.%s: not a key with structure.input (the .inp holds the model: materials, "
                           "sections, *MASS)",
                           *k);
    int rc;
    if ((rc = fvj_string(s, "structure", "input", FVJ_REQUIRED, st->input, sizeof st->input, err)) ||
        (rc = fvj_string(s, "structure", "wetted_nset", FVJ_REQUIRED, st->wetted_nset, sizeof st->wetted_nset, err)) ||
        (rc = parse_mapping(s, &st->mapping, err)))
        return rc;
    return FV_OK;
}
