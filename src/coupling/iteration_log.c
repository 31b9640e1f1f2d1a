/* fv_iteration_log: keeps every fv_iteration_info of a run for the JSON
 * history, the benchmark and the clients' summaries. It is a void callback
 * by the loop's contract, so it degrades (truncated) instead of failing. */
#include "flexvlm/coupling.h"

#include <stdlib.h>

void fv_iteration_log_append(void *ctx, const fv_iteration_info *it)
{
    fv_iteration_log *l = ctx;
    if (!l || !it)
        return;
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 64;
        fv_iteration_info *p = realloc(l->items, (size_t)cap * sizeof *p);
        if (!p) {
            l->truncated = 1;
            return;
        }
        l->items = p;
        l->cap = cap;
    }
    l->items[l->n++] = *it;
}

void fv_iteration_log_free(fv_iteration_log *l)
{
    if (!l)
        return;
    free(l->items);
    l->items = NULL;
    l->n = l->cap = l->truncated = 0;
}
