/* Bookkeeping of runs for the monitor: find-or-create by (client, case),
 * append points, keep the last span loading. */
#include "monitor_runs.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void mon_runs_free(mon_runs *r)
{
    for (int i = 0; i < r->n_runs; i++) {
        free(r->runs[i].points);
        free(r->runs[i].strip_y);
        free(r->runs[i].strip_load);
        free(r->runs[i].rigid_y);
        free(r->runs[i].rigid_load);
    }
    free(r->runs);
    memset(r, 0, sizeof *r);
}

/* Keeps a copy of n values of y and load in *py, *pl (sizes in *pn). */
static void keep_span(int n, const double *y, const double *l, int *pn, double **py, double **pl)
{
    double *ny = realloc(*py, (size_t)n * sizeof *ny);
    if (!ny)
        return;
    *py = ny;
    double *nl = realloc(*pl, (size_t)n * sizeof *nl);
    if (!nl)
        return;
    *pl = nl;
    memcpy(ny, y, (size_t)n * sizeof *ny);
    memcpy(nl, l, (size_t)n * sizeof *nl);
    *pn = n;
}

/* The array items (n used of *cap, each size bytes) with room for one
 * more: itself, or grown to twice *cap (first when empty); NULL when out of
 * memory, items then unchanged. */
static void *room_for_one(void *items, int n, int *cap, int first, size_t size)
{
    if (n < *cap)
        return items;
    int c = *cap ? 2 * *cap : first;
    void *p = realloc(items, (size_t)c * size);
    if (p)
        *cap = c;
    return p;
}

static mon_run *find_or_create(mon_runs *r, const fvc_iteration_sample *s)
{
    for (int i = 0; i < r->n_runs; i++)
        if (r->runs[i].case_handle == s->case_handle && strcmp(r->runs[i].client_hex, s->client_hex) == 0)
            return &r->runs[i];
    mon_run *nr = room_for_one(r->runs, r->n_runs, &r->cap_runs, 8, sizeof *nr);
    if (!nr)
        return NULL;
    r->runs = nr;
    mon_run *run = &r->runs[r->n_runs++];
    memset(run, 0, sizeof *run);
    memcpy(run->client_hex, s->client_hex, sizeof run->client_hex);
    memcpy(run->client_name, s->client_name, sizeof run->client_name);
    memcpy(run->case_name, s->case_name, sizeof run->case_name);
    run->case_handle = s->case_handle;
    run->CL_rigid = NAN;
    return run;
}

mon_run *mon_runs_add(mon_runs *r, const fvc_iteration_sample *s, int *is_new)
{
    *is_new = 0;
    mon_run *run = find_or_create(r, s);
    if (!run)
        return NULL;
    for (int i = run->n_points - 1; i >= 0; i--)
        if (run->points[i].increment == s->increment && run->points[i].iteration == s->iteration)
            return run;
    mon_point *np = room_for_one(run->points, run->n_points, &run->cap_points, 32, sizeof *np);
    if (!np)
        return NULL;
    run->points = np;
    run->points[run->n_points++] = (mon_point){s->increment, s->iteration, s->residual, s->CL, s->CDi,
                                               s->tip_deflection, s->solve_time, s->refactorised, s->converged};
    *is_new = 1;
    if (s->increment == 0)
        run->CL_rigid = s->CL;
    if (s->converged && s->n_increments > 0 && s->increment == s->n_increments)
        run->converged = 1;
    if (s->n_strips > 0) {
        keep_span(s->n_strips, s->strip_y, s->strip_load, &run->n_strips, &run->strip_y, &run->strip_load);
        run->span_CL = s->CL;
        if (s->increment == 0)
            keep_span(s->n_strips, s->strip_y, s->strip_load, &run->n_rigid, &run->rigid_y, &run->rigid_load);
    }
    return run;
}
