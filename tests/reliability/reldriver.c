/* Driver-side helpers of the reliability tests (reldriver.h). */
#include "reldriver.h"

#include <cjson/cJSON.h>
#include "relcommon.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *rel_client_exe(void) { return FVREL_CLIENT_EXE; }

int rel_spawn_load(fvp_child *c, const char *tag, int seed, int nc, int ns, int n, int check)
{
    return rel_spawn_load_lat(c, tag, seed, nc, ns, n, check, NULL);
}

int rel_read_latencies(const char *lat_path, double **v, int *n)
{
    FILE *f = fopen(lat_path, "r");
    if (!f)
        return 0;
    double x;
    int got = 0;
    while (fscanf(f, "%lf", &x) == 1) {
        double *w = realloc(*v, sizeof(double) * (size_t)(*n + 1));
        if (!w)
            break;
        *v = w;
        (*v)[(*n)++] = x;
        got++;
    }
    fclose(f);
    return got;
}

int rel_spawn_load_lat(fvp_child *c, const char *tag, int seed, int nc, int ns, int n, int check,
                       const char *lat_path)
{
    char a[5][24];
    snprintf(a[0], sizeof a[0], "%d", seed);
    snprintf(a[1], sizeof a[1], "%d", nc);
    snprintf(a[2], sizeof a[2], "%d", ns);
    snprintf(a[3], sizeof a[3], "%d", n);
    snprintf(a[4], sizeof a[4], "%d", check);
    const char *argv[] = { rel_client_exe(), "load", tag, a[0], a[1], a[2], a[3], a[4], lat_path, NULL };
    return fvp_spawn(c, (char *const *)argv, 1);
}

int rel_wait_line(fvp_child *c, const char *want, double timeout)
{
    double deadline = fv_monotonic_seconds() + timeout;
    char line[512];
    while (fv_monotonic_seconds() < deadline)
        if (fvp_read_line(c, line, sizeof line, deadline - fv_monotonic_seconds()) && strcmp(line, want) == 0)
            return 1;
    return 0;
}

int rel_read_done(fvp_child *c, rel_done *d, double timeout)
{
    double deadline = fv_monotonic_seconds() + timeout;
    char line[512];
    memset(d, 0, sizeof *d);
    while (fv_monotonic_seconds() < deadline) {
        if (!fvp_read_line(c, line, sizeof line, deadline - fv_monotonic_seconds()))
            return 0;
        if (sscanf(line, "done %d %d %lf %lf %lf %lf %lf", &d->n, &d->bad, &d->p50, &d->p90, &d->p99, &d->max,
                   &d->wall) == 7)
            return 1;
    }
    return 0;
}

static int is_path_key(const char *k)
{
    return !strcmp(k, "path") || !strcmp(k, "refactorised") || !strcmp(k, "krylov") ||
           !strcmp(k, "krylov_iterations");
}

/* 1 if a and b are equal, numbers bitwise, skipping keys "t_*" and the
 * solve path of each iteration; *where
 * names the first difference. */
int rel_same_json(const cJSON *a, const cJSON *b, char *where, size_t n)
{
    if (!a || !b || a->type != b->type) {
        snprintf(where, n, "%s (type)", a && a->string ? a->string : "?");
        return 0;
    }
    if (cJSON_IsNumber(a)) {
        if (memcmp(&a->valuedouble, &b->valuedouble, sizeof(double))) {
            snprintf(where, n, "%s: %.17g vs %.17g", a->string ? a->string : "[]", a->valuedouble, b->valuedouble);
            return 0;
        }
        return 1;
    }
    if (cJSON_IsString(a))
        return strcmp(a->valuestring, b->valuestring) == 0 || (snprintf(where, n, "%s", a->string), 0);
    if (cJSON_IsArray(a) || cJSON_IsObject(a)) {
        const cJSON *x = a->child, *y = b->child;
        for (; x && y; x = x->next, y = y->next) {
            /* timings, the "timing" block (seconds and the solver's work
             * counters: a re-opened case factorises again) and, for the
             * same reason, how each iteration's solve went (its path) */
            if (x->string && (strncmp(x->string, "t_", 2) == 0 || strcmp(x->string, "timing") == 0 ||
                              is_path_key(x->string)))
                continue;
            if ((x->string || y->string) && (!x->string || !y->string || strcmp(x->string, y->string))) {
                snprintf(where, n, "key %s vs %s", x->string ? x->string : "-", y->string ? y->string : "-");
                return 0;
            }
            if (!rel_same_json(x, y, where, n))
                return 0;
        }
        if (x || y) {
            snprintf(where, n, "%s: lengths", a->string ? a->string : "[]");
            return 0;
        }
    }
    return 1;
}
