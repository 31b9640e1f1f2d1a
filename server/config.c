/* Server configuration from defaults, a JSON file and the command line. The
 * JSON reader rejects unknown keys and wrong types by name, like the case
 * reader, so that a typo in a deployed config is an error, not a silent
 * default. */
#include "config.h"

#include <cjson/cJSON.h>
#include <math.h>
#include "flexvlm/io.h"
#include "flexvlm_wire.h"
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void fvs_config_defaults(fvs_config *c)
{
    memset(c, 0, sizeof *c);
    char host[64] = "host";
    gethostname(host, sizeof host - 1);
    host[sizeof host - 1] = '\0';
    snprintf(c->server_id, sizeof c->server_id, "flexvlm@%s:%ld", host, (long)getpid());
    c->domain_id = -1;
    c->workers = 2;
    c->cache_budget_mb = 1024;
    c->log_level = FVS_LOG_INFO;
    c->status_period_ms = 1000;
    c->max_panels = 20000;
    c->max_modes = 64;
    c->max_reduced_frequencies = 64;
    c->max_cases_per_client = 16;
    c->max_clients = 64;
    c->max_message_kb = 64 * 1024;
    c->reply_cache = 4;
    c->max_inflight = 16;
    c->max_request_rate = 10000;
}

const char *fvs_log_level_name(fvs_log_level l)
{
    switch (l) {
    case FVS_LOG_ERROR: return "error";
    case FVS_LOG_WARN: return "warn";
    case FVS_LOG_INFO: return "info";
    case FVS_LOG_DEBUG: return "debug";
    }
    return "?";
}

static int parse_level(const char *s, fvs_log_level *out)
{
    for (int l = FVS_LOG_ERROR; l <= FVS_LOG_DEBUG; l++)
        if (strcmp(s, fvs_log_level_name((fvs_log_level)l)) == 0) {
            *out = (fvs_log_level)l;
            return 1;
        }
    return 0;
}

static int parse_int(const char *s, long lo, long hi, int *out)
{
    fv_error ignored;
    return fv_parse_int(s, "", lo, hi, out, &ignored) == FV_OK;
}

static int parse_double(const char *s, double lo, double *out)
{
    fv_error ignored;
    double v;
    if (fv_parse_double(s, "", &v, &ignored) != FV_OK || !(v >= lo))
        return 0;
    *out = v;
    return 1;
}

/* server_id and service become part of DDS partition names (the pool's
 * per-server request partition, docs/SERVER.md): they must be non-empty and
 * free of the partition wildcards '*' and '?', backslashes and control
 * characters, which would make one name match several servers. */
int fvs_config_check_name(const char *what, const char *v, int allow_empty, fv_error *err)
{
    if (!*v && !allow_empty)
        return fv_fail(err, FV_ERR_INVALID, "%s: must not be empty", what);
    for (const char *p = v; *p; p++)
        if (*p == '*' || *p == '?' || *p == '\\' || (unsigned char)*p < 0x20 || *p == 0x7f)
            return fv_fail(err, FV_ERR_INVALID, "%s: character %d ('%c') is not allowed (no *, ?, \\ or control characters)",
                           what, (int)(p - v), (unsigned char)*p >= 0x20 ? *p : '?');
    return FV_OK;
}

/* ---- JSON file ---------------------------------------------------------- */

static int json_int(const cJSON *it, const char *key, long lo, long hi, int *out, fv_error *err)
{
    /* Range first: (long) of an out-of-range or infinite double (1e400 parses
     * to inf) is undefined. */
    if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble) || it->valuedouble < lo || it->valuedouble > hi ||
        it->valuedouble != (double)(long)it->valuedouble)
        return fv_fail(err, FV_ERR_INVALID, "config.%s: must be an integer in [%ld, %ld]", key, lo, hi);
    *out = (int)it->valuedouble;
    return FV_OK;
}

static int json_num(const cJSON *it, const char *key, double lo, double *out, fv_error *err)
{
    if (!cJSON_IsNumber(it) || !isfinite(it->valuedouble) || !(it->valuedouble >= lo))
        return fv_fail(err, FV_ERR_INVALID, "config.%s: must be a finite number >= %g", key, lo);
    *out = it->valuedouble;
    return FV_OK;
}

static int json_str(const cJSON *it, const char *key, char *dst, size_t n, fv_error *err)
{
    if (!cJSON_IsString(it) || strlen(it->valuestring) >= n)
        return fv_fail(err, FV_ERR_INVALID, "config.%s: must be a string shorter than %zu", key, n);
    memcpy(dst, it->valuestring, strlen(it->valuestring) + 1);
    return FV_OK;
}

/* JSON allows duplicate keys and cJSON keeps both; a config with two
 * "workers" would silently take one of them. */
static int no_duplicates(const cJSON *obj, const char *path, fv_error *err)
{
    for (const cJSON *it = obj->child; it; it = it->next)
        for (const cJSON *prev = obj->child; prev != it; prev = prev->next)
            if (strcmp(prev->string, it->string) == 0)
                return fv_fail(err, FV_ERR_INVALID, "config.%s%s: duplicate key", path, it->string);
    return FV_OK;
}

static int apply_limits(fvs_config *c, const cJSON *obj, fv_error *err)
{
    if (!cJSON_IsObject(obj))
        return fv_fail(err, FV_ERR_INVALID, "config.limits: must be an object");
    if (no_duplicates(obj, "limits.", err))
        return err->code;
    for (const cJSON *it = obj->child; it; it = it->next) {
        const char *k = it->string;
        int rc;
        if (!strcmp(k, "max_panels")) rc = json_int(it, "limits.max_panels", 1, INT_MAX / 8, &c->max_panels, err);
        else if (!strcmp(k, "max_modes")) rc = json_int(it, "limits.max_modes", 1, 4096, &c->max_modes, err);
        else if (!strcmp(k, "max_reduced_frequencies")) rc = json_int(it, "limits.max_reduced_frequencies", 1, 4096, &c->max_reduced_frequencies, err);
        else if (!strcmp(k, "max_cases_per_client")) rc = json_int(it, "limits.max_cases_per_client", 1, 100000, &c->max_cases_per_client, err);
        else if (!strcmp(k, "max_clients")) rc = json_int(it, "limits.max_clients", 1, 100000, &c->max_clients, err);
        else if (!strcmp(k, "max_message_kb")) rc = json_num(it, "limits.max_message_kb", 1, &c->max_message_kb, err);
        else if (!strcmp(k, "reply_cache")) rc = json_int(it, "limits.reply_cache", 1, 1024, &c->reply_cache, err);
        else if (!strcmp(k, "max_inflight")) rc = json_int(it, "limits.max_inflight", 1, 1024, &c->max_inflight, err);
        else if (!strcmp(k, "max_request_rate")) rc = json_num(it, "limits.max_request_rate", 0, &c->max_request_rate, err);
        else return fv_fail(err, FV_ERR_INVALID, "config.limits.%s: unknown key", k);
        if (rc)
            return rc;
    }
    return FV_OK;
}

static void line_col(const char *text, const char *at, int *line, int *col)
{
    *line = 1;
    *col = 1;
    for (const char *p = text; *p && p < at; p++) {
        if (*p == '\n') {
            (*line)++;
            *col = 1;
        } else {
            (*col)++;
        }
    }
}

int fvs_config_load_json(fvs_config *c, const char *path, fv_error *err)
{
    char *text = NULL;
    fv_error rerr;
    if (fv_read_text_file(path, (size_t)1 << 20, &text, &rerr))
        return fv_fail(err, rerr.code, "config file %s: %s", path, rerr.msg);
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithOpts(text, &end, 1);
    if (!root) {
        int line, col;
        line_col(text, end ? end : text, &line, &col);
        int at_end = end && !*end;
        free(text);
        return fv_fail(err, FV_ERR_PARSE, "config file %s: malformed JSON at line %d, column %d%s", path, line, col,
                       at_end ? " (the file ends early: truncated?)" : "");
    }
    free(text);
    if (!cJSON_IsObject(root)) {
        cJSON_Delete(root);
        return fv_fail(err, FV_ERR_PARSE, "config file %s: the top level must be a JSON object", path);
    }
    if (no_duplicates(root, "", err)) {
        cJSON_Delete(root);
        return err->code;
    }
    int rc = FV_OK;
    for (const cJSON *it = root->child; it && !rc; it = it->next) {
        const char *k = it->string;
        if (!strcmp(k, "server_id")) {
            rc = json_str(it, k, c->server_id, sizeof c->server_id, err);
            if (!rc)
                rc = fvs_config_check_name("config.server_id", c->server_id, 0, err);
        }
        else if (!strcmp(k, "domain_id")) rc = json_int(it, k, -1, FVW_DOMAIN_MAX, &c->domain_id, err);
        else if (!strcmp(k, "service")) {
            rc = json_str(it, k, c->service, sizeof c->service, err);
            if (!rc)
                rc = fvs_config_check_name("config.service", c->service, 1, err);
        }
        else if (!strcmp(k, "dds_config")) rc = json_str(it, k, c->dds_config, sizeof c->dds_config, err);
        else if (!strcmp(k, "workers")) rc = json_int(it, k, 1, 256, &c->workers, err);
        else if (!strcmp(k, "cache_budget_mb")) rc = json_num(it, k, 0, &c->cache_budget_mb, err);
        else if (!strcmp(k, "status_period_ms")) rc = json_int(it, k, 50, 60000, &c->status_period_ms, err);
        else if (!strcmp(k, "log_level")) {
            if (!cJSON_IsString(it) || !parse_level(it->valuestring, &c->log_level))
                rc = fv_fail(err, FV_ERR_INVALID, "config.log_level: must be error, warn, info or debug");
        } else if (!strcmp(k, "limits")) rc = apply_limits(c, it, err);
        else rc = fv_fail(err, FV_ERR_INVALID, "config.%s: unknown key", k);
    }
    cJSON_Delete(root);
    return rc;
}

/* ---- Command line ------------------------------------------------------- */

void fvs_config_usage(FILE *f, const char *prog)
{
    fprintf(f,
            "usage: %s [options]\n"
            "  --config FILE             JSON config (keys as below, limits in \"limits\")\n"
            "  --id NAME                 server id shown to clients\n"
            "  --domain N                DDS domain id (default: FLEXVLM_DOMAIN_ID or DDS default)\n"
            "  --dds-config URI|XML      Cyclone DDS config (default: inherit CYCLONEDDS_URI)\n"
            "  --service NAME            service partition (default: FLEXVLM_SERVICE or none)\n"
            "  --workers N               solver threads (default 2)\n"
            "  --cache-mb X              budget for all factorisations (default 1024)\n"
            "  --log-level L             error|warn|info|debug (default info)\n"
            "  --status-period-ms N      ServerStatus period (default 1000)\n"
            "  --max-panels N            per case (default 20000)\n"
            "  --max-modes N             mode shapes per GafRequest (default 64)\n"
            "  --max-reduced-frequencies N  k values per GafRequest (default 64)\n"
            "  --max-cases-per-client N  (default 16)\n"
            "  --max-clients N           (default 64)\n"
            "  --max-message-kb X        largest case JSON / node array (default 65536)\n"
            "  --reply-cache N           replies kept per client (default 4)\n"
            "  --max-inflight N          outstanding requests per client (default 16)\n"
            "  --max-request-rate R      requests/s per client, burst of one second (default 10000, 0 = none)\n",
            prog);
}

int fvs_config_from_args(fvs_config *c, int argc, char **argv, int *show_help, fv_error *err)
{
    *show_help = 0;
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--config")) {
            if (i + 1 >= argc)
                return fv_fail(err, FV_ERR_INVALID, "--config: missing file name");
            int rc = fvs_config_load_json(c, argv[i + 1], err);
            if (rc)
                return rc;
        }
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            *show_help = 1;
            return FV_OK;
        }
        if (i + 1 >= argc)
            return fv_fail(err, FV_ERR_INVALID, "%s: unknown option or missing value", a);
        const char *v = argv[++i];
        int ok = 1;
        if (!strcmp(a, "--config")) ok = 1;
        else if (!strcmp(a, "--id")) {
            if (strlen(v) >= sizeof c->server_id)
                return fv_fail(err, FV_ERR_INVALID, "--id: longer than %zu characters", sizeof c->server_id - 1);
            if (fvs_config_check_name("--id", v, 0, err))
                return err->code;
            strcpy(c->server_id, v);
        }
        else if (!strcmp(a, "--domain")) ok = parse_int(v, -1, FVW_DOMAIN_MAX, &c->domain_id);
        else if (!strcmp(a, "--service")) {
            if (strlen(v) >= sizeof c->service)
                return fv_fail(err, FV_ERR_INVALID, "--service: longer than %zu characters", sizeof c->service - 1);
            if (fvs_config_check_name("--service", v, 1, err))
                return err->code;
            strcpy(c->service, v);
        }
        else if (!strcmp(a, "--dds-config")) ok = strlen(v) < sizeof c->dds_config && (strcpy(c->dds_config, v), 1);
        else if (!strcmp(a, "--workers")) ok = parse_int(v, 1, 256, &c->workers);
        else if (!strcmp(a, "--cache-mb")) ok = parse_double(v, 0, &c->cache_budget_mb);
        else if (!strcmp(a, "--log-level")) ok = parse_level(v, &c->log_level);
        else if (!strcmp(a, "--status-period-ms")) ok = parse_int(v, 50, 60000, &c->status_period_ms);
        else if (!strcmp(a, "--max-panels")) ok = parse_int(v, 1, INT_MAX / 8, &c->max_panels);
        else if (!strcmp(a, "--max-modes")) ok = parse_int(v, 1, 4096, &c->max_modes);
        else if (!strcmp(a, "--max-reduced-frequencies")) ok = parse_int(v, 1, 4096, &c->max_reduced_frequencies);
        else if (!strcmp(a, "--max-cases-per-client")) ok = parse_int(v, 1, 100000, &c->max_cases_per_client);
        else if (!strcmp(a, "--max-clients")) ok = parse_int(v, 1, 100000, &c->max_clients);
        else if (!strcmp(a, "--max-message-kb")) ok = parse_double(v, 1, &c->max_message_kb);
        else if (!strcmp(a, "--reply-cache")) ok = parse_int(v, 1, 1024, &c->reply_cache);
        else if (!strcmp(a, "--max-inflight")) ok = parse_int(v, 1, 1024, &c->max_inflight);
        else if (!strcmp(a, "--max-request-rate")) ok = parse_double(v, 0, &c->max_request_rate);
        else return fv_fail(err, FV_ERR_INVALID, "%s: unknown option", a);
        if (!ok)
            return fv_fail(err, FV_ERR_INVALID, "%s: bad value '%s'", a, v);
    }
    return FV_OK;
}
