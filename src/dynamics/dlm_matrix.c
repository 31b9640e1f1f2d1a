/* Assembly of the doublet-lattice matrix D(k) = D0 + D1(k). The O(N^2)
 * incremental kernel work is split by receiving point (rows) over threads
 * with the library's deterministic parallel-for: every entry is computed
 * from its own inputs in one fixed order, so the matrix has the same bits
 * whatever the thread count. */
#include "dlm_internal.h"
#include "../core/parallel.h"

typedef struct {
    const fv_dlm_boxes *bx;
    const double *d0;
    double kb, mach;
    int variant;
    double complex *d;
} assemble_job;

static void assemble_rows(void *ctx, int r0, int r1, int worker)
{
    (void)worker;
    const assemble_job *J = ctx;
    const fv_dlm_boxes *bx = J->bx;
    const size_t n = (size_t)bx->n;
    for (size_t s = 0; s < n; s++) {
        const double dxs = bx->dx[s];
        for (int r = r0; r < r1; r++) {
            double c[3] = {bx->cx[r], bx->cy[r], bx->cz[r]};
            double complex v = fv_dlm_line_integral(&bx->line[s], c, bx->nry[r], bx->nrz[r], J->kb,
                                                    J->mach, J->variant);
            if (bx->image)
                v += fv_dlm_line_integral(&bx->image[s], c, bx->nry[r], bx->nrz[r], J->kb, J->mach,
                                          J->variant);
            J->d[r + n * s] = (J->d0 ? J->d0[r + n * s] : 0.0) + dxs * v;
        }
    }
}

void fv_dlm_assemble(const fv_dlm_boxes *bx, const double *d0, double kb, double mach,
                     int threads, int variant, double complex *d)
{
    const size_t nn = (size_t)bx->n * (size_t)bx->n;
    if (kb == 0.0 && d0 && !(variant & FV_DLM_TOTAL_KERNEL)) { /* steady: the incremental kernel vanishes identically */
        for (size_t k = 0; k < nn; k++)
            d[k] = d0[k];
        return;
    }
    assemble_job J = {bx, d0, kb, mach, variant, d};
    fv_parallel_for(bx->n, 8, threads, assemble_rows, &J);
}
