/* The 2-node corotational frame element of the beam (internal to src/beam).
 * Its local behaviour is the linear Euler-Bernoulli/St-Venant element (axial
 * EA, torsion GJ, bending EI about the two section axes) written in a frame
 * that follows the element chord and the mean of the two nodal section
 * triads; all geometric nonlinearity lives in that frame, so large
 * displacements and rotations are exact for small strains (Crisfield 1990,
 * Battini & Pacoste 2002 use the same idea). The internal force is derived
 * analytically from the strain energy; the tangent is its central
 * finite-difference derivative (accurate to ~1e-8 relative, enough for
 * Newton to converge to round-off), which avoids hand-deriving the lengthy
 * consistent tangent. */
#ifndef FLEXVLM_BEAM_ELEMENT_H
#define FLEXVLM_BEAM_ELEMENT_H

#include <stddef.h>

typedef struct {
    double l0;
    double D0[3];   /* undeformed chord xb - xa */
    double E0[9];   /* row-major, columns: axis e1, chord e2, normal e3 = e1 x e2 */
    double EA, GJ;
    double EI2;     /* about e2 (deflection along e3, out of the wing plane: flap) */
    double EI3;     /* about e3 (deflection along e2, in the wing plane: chord) */
} fvb_element;

/* Returns 0, or 1 if the element has zero length, 2 if ref is parallel to it. */
int fvb_element_init(fvb_element *e, const double xa[3], const double xb[3], const double ref[3]);

/* Internal force f (12: force a, moment a, force b, moment b; global axes,
 * conjugate to translations and spatial spins) and strain energy, at nodal
 * displacements ua, ub and nodal rotations qa, qb (quaternions). The
 * elongation is computed from the displacements, not from positions, so that
 * a large EA does not amplify the round-off of l - l0. */
void fvb_element_force(const fvb_element *e, const double ua[3], const double ub[3],
                       const double qa[4], const double qb[4], double f[12], double *energy);

/* The corotated frame (row-major, columns: current axis e1, chord e2,
 * normal e3) of the element at these nodal states. */
void fvb_element_frame(const fvb_element *e, const double ua[3], const double ub[3], const double qa[4],
                       const double qb[4], double Rr[9]);

/* K (12 x 12, row-major) = d f / d (dxa, dwa, dxb, dwb), dw spins applied as q <- exp(dw) q. */
void fvb_element_tangent(const fvb_element *e, const double ua[3], const double ub[3],
                         const double qa[4], const double qb[4], double K[144]);

/* Adds the 12 x 12 row-major matrix Ke of element e (nodes e, e + 1) into
 * a global matrix of the free dofs (node k >= 1 at 6 (k - 1); the root's
 * six are clamped and dropped) whose entry (gi, gj) is
 * G[gj col_stride + gi]: a dense column-major nd x nd matrix with
 * col_stride nd, or LAPACK's band storage from its diagonal offset. */
void fvb_element_scatter(const double Ke[144], int e, double *G, size_t col_stride);

#endif
