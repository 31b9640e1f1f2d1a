/* Panel geometry of the vortex system built from the current node
 * coordinates (internal header). Structure of arrays throughout, because the
 * Biot-Savart sweeps loop over these arrays.
 *
 * Two numberings: the *system* (what the influence matrix sees) has
 * ns = nb + dummy strips, the dummy root strip first when present; the
 * *wing* has the nb real strips. System panel (is, j) = is + j ns, wing panel
 * (i, j) = i + j nb with is = i + dummy. Quarter-chord points Q sit on the
 * ns + 1 system node lines, Q(l, j) at index l + j (ns + 1): the bound
 * vortex of system panel (is, j) runs Q(is, j) -> Q(is + 1, j) and the legs
 * leave every Q. */
#ifndef FV_PANEL_GEOMETRY_H
#define FV_PANEL_GEOMETRY_H

#include "flexvlm/case.h"
#include "flexvlm/mesh.h"

typedef struct {
    int nb, npc, dummy, ns, nq, n_sys, n_wing, n_nodes;
    double ysym;      /* symmetry plane y */
    double rc2;       /* squared vortex core radius */

    /* Quarter-chord points, (ns + 1) npc. */
    double *qx, *qy, *qz;

    /* System panels: control points and unit normals (n_sys); masks for
     * the sweeps (row and the system line of the outboard edge). */
    double *cx, *cy, *cz, *nx, *ny, *nz;

    /* Wing panels (n_wing). */
    double *mx, *my, *mz;      /* AB mid-point (backwash, KJ, point of action) */
    double *sx, *sy, *sz;      /* 3/4 chord of the outboard edge (sidewash) */
    double *row_mask;          /* j, as double */
    double *edge_line;         /* system line of the outboard edge, as double */
    double *abx, *aby, *abz;   /* bound vortex vector B - A */
    double *cA, *cB, *cmean;   /* edge chords, mean chord */
    double *s;                 /* |AB| projected on the y-z plane */
    double *phi, *theta, *psi; /* dihedral, nose-up torsion, sweep [rad] */
    double *area;              /* true panel area */
    double *pnx, *pny, *pnz;   /* unit normal (copy of the system normal) */

    /* On-wing chordwise leg pieces: real node lines 0..nb (system line
     * l + dummy), rows j; index l + j (nb + 1). Piece from Q(l, j) to
     * Q(l, j + 1), the last row to the trailing edge. */
    int n_piece;
    double *px, *py, *pz;      /* mid-points */
    double *pdx, *pdy, *pdz;   /* piece vectors */
    double *piece_line;        /* system line, as double (mask) */
} fv_panels;

/* Builds (or rebuilds, reusing the arrays) from nodes xyz (3 n_nodes).
 * Validates the nodes (finite) and the panels (not collapsed), naming the
 * node or panel at fault with FV_ERR_GEOMETRY. */
int fv_panels_build(fv_panels *g, const fv_case *c, const fv_mesh *m,
                    const double *xyz, fv_error *err);
void fv_panels_free(fv_panels *g);
size_t fv_panels_bytes(const fv_panels *g);

#endif
