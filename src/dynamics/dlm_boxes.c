/* Boxes of the doublet lattice, taken from the vortex-lattice panel geometry
 * of the same nodes (core/panel_geometry.c) so that both methods see the
 * same quarter-chord lines, collocation points and normals; and the steady
 * part D0, which is the vortex-lattice influence of those horseshoes itself
 * (the one Biot-Savart kernel), on the lattice stretched to x/beta for
 * M > 0 (Prandtl-Glauert/Goethert: the steady compressible kernel
 * 1 + x0/R is the incompressible one at x0/beta). */
#include "dlm_internal.h"
#include "../core/panel_geometry.h"
#include "../core/influence.h"
#include "../core/biot_savart.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define N_ARR 15

void fv_dlm_boxes_free(fv_dlm_boxes *bx)
{
    if (!bx)
        return;
    free(bx->cx); /* one block */
    free(bx->line);
    memset(bx, 0, sizeof *bx);
}

size_t fv_dlm_boxes_bytes(const fv_dlm_boxes *bx)
{
    return (size_t)bx->n * (N_ARR * sizeof(double) + (bx->image ? 2 : 1) * sizeof(fv_dlm_line));
}

/* The minimal case the panel geometry reads: the symmetry plane. */
static void sym_case(fv_case *c, int mirror, double y_sym)
{
    fv_case_init(c);
    c->root_gap = mirror ? FV_ROOT_GAP_OFFSET : FV_ROOT_GAP_NONE;
    c->y_offset = mirror ? y_sym : 0.0;
}

static void make_line(fv_dlm_line *L, const double a[3], const double b[3])
{
    memcpy(L->a, a, sizeof L->a);
    memcpy(L->b, b, sizeof L->b);
    double dy = b[1] - a[1], dz = b[2] - a[2], len = sqrt(dy * dy + dz * dz);
    L->e = 0.5 * len;
    L->ny = -dz / len;
    L->nz = dy / len;
}

int fv_dlm_boxes_build(fv_dlm_boxes *bx, const fv_mesh *m, const double *xyz, int mirror,
                       double y_sym, fv_error *err)
{
    memset(bx, 0, sizeof *bx);
    fv_case c;
    fv_panels g;
    memset(&g, 0, sizeof g);
    sym_case(&c, mirror, y_sym);
    int rc = fv_panels_build(&g, &c, m, xyz, err);
    if (rc) {
        fv_panels_free(&g);
        return rc;
    }
    const int n = g.n_wing;
    double *blk = malloc(sizeof(double) * N_ARR * (size_t)n);
    fv_dlm_line *lines = malloc(sizeof(fv_dlm_line) * (size_t)n * (mirror ? 2 : 1));
    if (!blk || !lines) {
        free(blk);
        free(lines);
        fv_panels_free(&g);
        return fv_fail(err, FV_ERR_NOMEM, "doublet lattice: boxes of %d panels", n);
    }
    bx->n = n;
    bx->nb = m->nb;
    bx->npc = m->npc;
    double **arr[N_ARR] = {&bx->cx, &bx->cy, &bx->cz, &bx->nx, &bx->ny, &bx->nz, &bx->nry,
                           &bx->nrz, &bx->px, &bx->py, &bx->pz, &bx->dx, &bx->area, NULL, NULL};
    for (int k = 0; k < N_ARR && arr[k]; k++)
        *arr[k] = blk + (size_t)k * n;
    bx->line = lines;
    bx->image = mirror ? lines + n : NULL;
    const int nq = g.nq;
    for (int p = 0; p < n; p++) {
        int i = p % m->nb, j = p / m->nb;
        bx->cx[p] = g.cx[p]; bx->cy[p] = g.cy[p]; bx->cz[p] = g.cz[p];
        bx->nx[p] = g.nx[p]; bx->ny[p] = g.ny[p]; bx->nz[p] = g.nz[p];
        double h = sqrt(g.ny[p] * g.ny[p] + g.nz[p] * g.nz[p]);
        bx->nry[p] = g.ny[p] / h;
        bx->nrz[p] = g.nz[p] / h;
        bx->px[p] = g.mx[p]; bx->py[p] = g.my[p]; bx->pz[p] = g.mz[p];
        bx->dx[p] = g.cmean[p];
        bx->area[p] = g.area[p];
        size_t qa = (size_t)i + (size_t)j * nq, qb = qa + 1;
        double a[3] = {g.qx[qa], g.qy[qa], g.qz[qa]}, b[3] = {g.qx[qb], g.qy[qb], g.qz[qb]};
        make_line(&bx->line[p], a, b);
        if (mirror) {
            /* the image runs from the mirror of B to the mirror of A, so that
             * its normal is the mirror of the normal */
            double ia[3] = {b[0], 2.0 * y_sym - b[1], b[2]}, ib[3] = {a[0], 2.0 * y_sym - a[1], a[2]};
            make_line(&bx->image[p], ia, ib);
        }
    }
    fv_panels_free(&g);
    return FV_OK;
}

int fv_dlm_steady(const fv_mesh *m, const double *xyz, const fv_dlm_boxes *bx, double mach,
                  int mirror, double y_sym, double *d0, fv_error *err)
{
    const double beta = sqrt(1.0 - mach * mach);
    const size_t nn = 3 * (size_t)m->n_nodes;
    double *sx = malloc(sizeof(double) * nn);
    if (!sx)
        return fv_fail(err, FV_ERR_NOMEM, "doublet lattice: stretched nodes");
    for (size_t k = 0; k < nn; k += 3) {
        sx[k] = xyz[k] / beta;
        sx[k + 1] = xyz[k + 1];
        sx[k + 2] = xyz[k + 2];
    }
    fv_case c;
    fv_panels g;
    memset(&g, 0, sizeof g);
    sym_case(&c, mirror, y_sym);
    int rc = fv_panels_build(&g, &c, m, sx, err);
    free(sx);
    if (rc) {
        fv_panels_free(&g);
        return rc;
    }
    const int n = g.n_sys;
    if (mirror) {
        fv_influence_assemble(&g, d0, 1); /* one thread, as before: bitwise the same for any count */
    } else {
        /* full-span lattice: the same horseshoes without an image */
        for (int s = 0; s < n; s++) {
            int i = s % g.ns, j = s / g.ns;
            size_t qa = (size_t)i + (size_t)j * g.nq;
            double a[3] = {g.qx[qa], g.qy[qa], g.qz[qa]};
            double b[3] = {g.qx[qa + 1], g.qy[qa + 1], g.qz[qa + 1]};
            for (int r = 0; r < n; r++) {
                double p[3] = {g.cx[r], g.cy[r], g.cz[r]}, v[3] = {0.0, 0.0, 0.0};
                fv_bs_horseshoe(p, a, b, 0, 0.0, g.rc2, v);
                d0[r + (size_t)n * s] = v[0] * g.nx[r] + v[1] * g.ny[r] + v[2] * g.nz[r];
            }
        }
    }
    /* circulation of a box carrying dCp: Gamma = U dx dCp / 2 */
    for (int s = 0; s < n; s++) {
        double f = 0.5 * bx->dx[s];
        double *col = d0 + (size_t)n * s;
        for (int r = 0; r < n; r++)
            col[r] *= f;
    }
    fv_panels_free(&g);
    return FV_OK;
}
