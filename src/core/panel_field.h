/* The basis fields as the two load methods read them (internal header,
 * used by loads_tnd.c and loads_kj.c only): the induced velocity of one
 * flow at a target, and how a chordwise vortex on a node line is shared
 * between its two strips. Apart from loads.c so that the methods depend
 * on nothing that calls them. */
#ifndef FV_PANEL_FIELD_H
#define FV_PANEL_FIELD_H

#include <stddef.h>

/* Induced velocity of this flow at target m of a basis field (6 n). */
static inline void fv_field_at(const double *f, int n, int m, double V, double ca, double sa, double v[3])
{
    for (int c = 0; c < 3; c++)
        v[c] = V * (ca * f[(size_t)c * n + m] + sa * f[(size_t)(3 + c) * n + m]);
}

/* Share of the chordwise vortex on real node line l that goes to the strip
 * on its inboard (side 0) or outboard (side 1) side: half each, all of it
 * when the other side is the root or beyond the tip. */
static inline double fv_piece_share(int l, int side, int nb)
{
    if (side == 0)
        return l == 0 ? 0.0 : (l == nb ? 1.0 : 0.5);
    return l == nb ? 0.0 : (l == 0 ? 1.0 : 0.5);
}

#endif
