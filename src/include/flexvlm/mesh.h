/* The aerodynamic (and structural shell) mesh of the right semi-wing, built as
 * in Appendix A of the dissertation: global spanwise-first numbering, node
 * (i, j) = i + j (nb + 1), panel (i, j) = i + j nb, 0-based here (files are
 * 1-based). */
#ifndef FLEXVLM_MESH_H
#define FLEXVLM_MESH_H

#include "case.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int nb;            /* spanwise panels (all regions) */
    int npc;           /* chordwise panels */
    int n_nodes;       /* (nb + 1) (npc + 1) */
    int n_panels;      /* nb npc */
    double *xyz;       /* 3 n_nodes, undeformed coordinates, owned */
    int n_root;        /* clamped root nodes (i = 0, every j) */
    int *root_nodes;   /* owned */
    int *strip_region; /* nb entries: region of each strip, owned */
    int ea_row;        /* node row j on the elastic axis, -1 if none */
} fv_mesh;

int fv_mesh_build(const fv_case *c, fv_mesh *out, fv_error *err);
int fv_mesh_copy(fv_mesh *dst, const fv_mesh *src, fv_error *err);
void fv_mesh_free(fv_mesh *m);

static inline int fv_mesh_node(const fv_mesh *m, int i, int j) { return i + j * (m->nb + 1); }

/* Corner nodes of panel p: LE_A, LE_B, TE_A, TE_B (A inboard, B outboard). */
void fv_mesh_panel_corners(const fv_mesh *m, int p, int corners[4]);
/* The node of m->xyz nearest to p (the first of equally near ones; -1 for a
 * mesh without nodes). */
int fv_mesh_nearest_node(const fv_mesh *m, const double p[3]);

#ifdef __cplusplus
}
#endif

#endif
