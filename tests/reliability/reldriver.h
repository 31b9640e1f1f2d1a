/* Driver-side helpers of the reliability tests: start fvrel_client children
 * and read their one-line summaries. Built on tests/server's proc/driver. */
#ifndef FVREL_DRIVER_H
#define FVREL_DRIVER_H

#include "driver.h"
#include "proc.h"

#include <stddef.h>

typedef struct {
    int n, bad;
    double p50, p90, p99, max;  /* ms */
    double wall;                /* s */
} rel_done;

const char *rel_client_exe(void);
/* fvrel_client load TAG SEED NC NS N CHECK, stdout captured. */
int rel_spawn_load(fvp_child *c, const char *tag, int seed, int nc, int ns, int n, int check);
/* The same with every latency written to lat_path (ms, one a line). */
int rel_spawn_load_lat(fvp_child *c, const char *tag, int seed, int nc, int ns, int n, int check,
                       const char *lat_path);
/* Appends the latencies of lat_path to *v (grown, caller frees); count. */
int rel_read_latencies(const char *lat_path, double **v, int *n);
/* Reads lines until "done ..." (parsed into *d) or until timeout / EOF;
 * "started" lines are skipped. 1 when a summary was read. */
int rel_read_done(fvp_child *c, rel_done *d, double timeout);
/* Waits for the line `want` (other lines skipped). */
int rel_wait_line(fvp_child *c, const char *want, double timeout);

/* 1 if two JSON documents are equal, numbers bitwise, keys "t_*" and the
 * "timing" object (seconds, work counters) skipped; *where names the first
 * difference. */
struct cJSON;
int rel_same_json(const struct cJSON *a, const struct cJSON *b, char *where, size_t n);

#endif
