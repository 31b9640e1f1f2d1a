/* Assembly of the influence matrix and evaluation of induced velocity fields
 * by row sweeps (biot_savart.c). Kept apart from the solver so that the
 * cache logic and the numerics can be read (and tested) separately. */
#include "influence.h"
#include "biot_savart.h"

#include <string.h>

static fv_bs_row row_of(const fv_panels *g, int j)
{
    fv_bs_row r;
    size_t o = (size_t)j * g->nq;
    r.nq = g->nq;
    r.row = j;
    r.qx = g->qx + o;
    r.qy = g->qy + o;
    r.qz = g->qz + o;
    r.ysym = g->ysym;
    r.rc2 = g->rc2;
    return r;
}

/* Targets are swept in blocks so that the target arrays, the columns or
 * accumulators and the 1/|r| of the previous line stay in the L1/L2 cache
 * while a block meets every horseshoe. */
#define FV_TARGET_BLOCK 512

static fv_bs_targets block_of(const fv_bs_targets *t, int m0, int n)
{
    fv_bs_targets b = *t;
    b.n = n;
    b.x += m0; b.y += m0; b.z += m0;
    if (b.nx) { b.nx += m0; b.ny += m0; b.nz += m0; }
    if (b.row) b.row += m0;
    if (b.line) b.line += m0;
    return b;
}

void fv_influence_assemble(const fv_panels *g, double *a, double *work)
{
    fv_bs_targets t = {g->n_sys, g->cx, g->cy, g->cz, g->nx, g->ny, g->nz, NULL, NULL};
    for (int m0 = 0; m0 < t.n; m0 += FV_TARGET_BLOCK) {
        int nbk = t.n - m0 < FV_TARGET_BLOCK ? t.n - m0 : FV_TARGET_BLOCK;
        fv_bs_targets b = block_of(&t, m0, nbk);
        for (int j = 0; j < g->npc; j++) {
            fv_bs_row r = row_of(g, j);
            fv_bs_row_columns(&r, &b, a + (size_t)j * g->ns * g->n_sys + m0, g->n_sys, work);
        }
    }
}

int fv_field_size(const fv_panels *g, fv_field_kind kind)
{
    return kind == FV_FIELD_PIECES ? g->n_piece : g->n_wing;
}

void fv_influence_field(const fv_panels *g, fv_field_kind kind, const double *gam0,
                        const double *gam1, double *u, double *work)
{
    fv_bs_targets t;
    memset(&t, 0, sizeof t);
    switch (kind) {
    case FV_FIELD_BACKWASH:
        t.n = g->n_wing; t.x = g->mx; t.y = g->my; t.z = g->mz; t.row = g->row_mask;
        break;
    case FV_FIELD_SIDEWASH:
        t.n = g->n_wing; t.x = g->sx; t.y = g->sy; t.z = g->sz; t.line = g->edge_line;
        break;
    case FV_FIELD_BOUND_MID:
        t.n = g->n_wing; t.x = g->mx; t.y = g->my; t.z = g->mz;
        break;
    case FV_FIELD_PIECES:
        t.n = g->n_piece; t.x = g->px; t.y = g->py; t.z = g->pz; t.line = g->piece_line;
        break;
    }
    memset(u, 0, sizeof(double) * 6 * (size_t)t.n);
    for (int m0 = 0; m0 < t.n; m0 += FV_TARGET_BLOCK) {
        int nbk = t.n - m0 < FV_TARGET_BLOCK ? t.n - m0 : FV_TARGET_BLOCK;
        fv_bs_targets b = block_of(&t, m0, nbk);
        for (int j = 0; j < g->npc; j++) {
            fv_bs_row r = row_of(g, j);
            size_t o = (size_t)j * g->ns;
            fv_bs_row_field(&r, &b, gam0 + o, gam1 + o, u + m0, t.n, work);
        }
    }
}
