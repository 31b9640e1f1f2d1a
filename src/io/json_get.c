/* Strict typed getters over cJSON (see json_get.h). Numbers must be finite:
 * JSON has no NaN, but cJSON turns 1e999 into inf, which must not reach the
 * solver. Integers must be integral and are capped so that products of sizes
 * cannot overflow before the case validator compares them with its limits. */
#include "json_get.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define FVJ_INT_CAP 1e9

static const char *sep(const char *path) { return path[0] ? "." : ""; }

int fvj_check_keys(const cJSON *obj, const char *path, const char *const *allowed, fv_error *err)
{
    for (const cJSON *it = obj->child; it; it = it->next) {
        int ok = 0;
        for (const char *const *a = allowed; *a; a++)
            if (it->string && strcmp(it->string, *a) == 0)
                ok = 1;
        if (!ok)
            return fv_fail(err, FV_ERR_INVALID, "%s%s%s: unknown key", path, sep(path), it->string ? it->string : "?");
        for (const cJSON *prev = obj->child; prev != it; prev = prev->next)
            if (strcmp(prev->string, it->string) == 0)
                return fv_fail(err, FV_ERR_INVALID, "%s%s%s: duplicate key", path, sep(path), it->string);
    }
    return FV_OK;
}

int fvj_member(const cJSON *obj, const char *path, const char *key, int required,
               const cJSON **out, fv_error *err)
{
    *out = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (!*out && required)
        return fv_fail(err, FV_ERR_INVALID, "%s%s%s: required key missing", path, sep(path), key);
    return FV_OK;
}

int fvj_item_number(const cJSON *item, const char *keypath, double *out, fv_error *err)
{
    if (!cJSON_IsNumber(item))
        return fv_fail(err, FV_ERR_INVALID, "%s: expected a number", keypath);
    if (!isfinite(item->valuedouble))
        return fv_fail(err, FV_ERR_INVALID, "%s: number must be finite (got %g)", keypath, item->valuedouble);
    *out = item->valuedouble;
    return FV_OK;
}

int fvj_number(const cJSON *obj, const char *path, const char *key, int required, double *out, fv_error *err)
{
    const cJSON *it;
    int rc = fvj_member(obj, path, key, required, &it, err);
    if (rc || !it)
        return rc;
    char kp[256];
    snprintf(kp, sizeof kp, "%s%s%s", path, sep(path), key);
    return fvj_item_number(it, kp, out, err);
}

int fvj_int(const cJSON *obj, const char *path, const char *key, int required, int *out, fv_error *err)
{
    double v = 0.0;
    const cJSON *it;
    int rc = fvj_member(obj, path, key, required, &it, err);
    if (rc || !it)
        return rc;
    if ((rc = fvj_number(obj, path, key, required, &v, err)))
        return rc;
    if (v != floor(v))
        return fv_fail(err, FV_ERR_INVALID, "%s%s%s: expected an integer (got %g)", path, sep(path), key, v);
    if (fabs(v) > FVJ_INT_CAP)
        return fv_fail(err, FV_ERR_LIMIT, "%s%s%s: %g is too large", path, sep(path), key, v);
    *out = (int)v;
    return FV_OK;
}

int fvj_bool(const cJSON *obj, const char *path, const char *key, int required, int *out, fv_error *err)
{
    const cJSON *it;
    int rc = fvj_member(obj, path, key, required, &it, err);
    if (rc || !it)
        return rc;
    if (!cJSON_IsBool(it))
        return fv_fail(err, FV_ERR_INVALID, "%s%s%s: expected true or false", path, sep(path), key);
    *out = cJSON_IsTrue(it) ? 1 : 0;
    return FV_OK;
}

int fvj_vec3(const cJSON *obj, const char *path, const char *key, int required, double out[3], fv_error *err)
{
    const cJSON *it;
    int rc = fvj_member(obj, path, key, required, &it, err);
    if (rc || !it)
        return rc;
    if (!cJSON_IsArray(it) || cJSON_GetArraySize(it) != 3)
        return fv_fail(err, FV_ERR_INVALID, "%s%s%s: expected an array of 3 numbers", path, sep(path), key);
    double v[3];
    int k = 0;
    for (const cJSON *e = it->child; e; e = e->next, k++) {
        if (!cJSON_IsNumber(e))
            return fv_fail(err, FV_ERR_INVALID, "%s%s%s: expected an array of 3 numbers", path, sep(path), key);
        if (!isfinite(e->valuedouble))
            return fv_fail(err, FV_ERR_INVALID, "%s%s%s[%d]: number must be finite (got %g)", path, sep(path), key, k,
                           e->valuedouble);
        v[k] = e->valuedouble;
    }
    memcpy(out, v, sizeof v);
    return FV_OK;
}

int fvj_string(const cJSON *obj, const char *path, const char *key, int required,
               char *buf, size_t n, fv_error *err)
{
    const cJSON *it;
    int rc = fvj_member(obj, path, key, required, &it, err);
    if (rc || !it)
        return rc;
    if (!cJSON_IsString(it) || !it->valuestring)
        return fv_fail(err, FV_ERR_INVALID, "%s%s%s: expected a string", path, sep(path), key);
    size_t len = strlen(it->valuestring);
    if (len >= n)
        return fv_fail(err, FV_ERR_LIMIT, "%s%s%s: string longer than %zu characters", path, sep(path), key, n - 1);
    memcpy(buf, it->valuestring, len + 1);
    return FV_OK;
}

int fvj_enum(const cJSON *obj, const char *path, const char *key, int required,
             const char *const *names, int *out, fv_error *err)
{
    const cJSON *it;
    int rc = fvj_member(obj, path, key, required, &it, err);
    if (rc || !it)
        return rc;
    char list[256] = "";
    for (const char *const *s = names; *s; s++) {
        if (cJSON_IsString(it) && strcmp(it->valuestring, *s) == 0) {
            *out = (int)(s - names);
            return FV_OK;
        }
        size_t l = strlen(list);
        snprintf(list + l, sizeof list - l, "%s\"%s\"", l ? ", " : "", *s);
    }
    if (!cJSON_IsString(it))
        return fv_fail(err, FV_ERR_INVALID, "%s%s%s: expected a string, one of %s", path, sep(path), key, list);
    return fv_fail(err, FV_ERR_INVALID, "%s%s%s: unknown value \"%.64s\", expected one of %s", path, sep(path), key,
                   it->valuestring, list);
}
