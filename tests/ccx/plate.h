/* A flat rectangular cantilever plate built by hand (no dependency on the
 * mesh builder): the AE-249 wing planform, nodes numbered as in mesh.h, root
 * at y = 0 clamped. Shared by the CalculiX tests. */
#ifndef FVCCX_TEST_PLATE_H
#define FVCCX_TEST_PLATE_H

#include "flexvlm/case.h"
#include "flexvlm/mesh.h"
#include "flexvlm/structure.h"

typedef struct {
    fv_case c;
    fv_region region;
    fv_section section;
    fv_mesh m;
} plate;

/* AE-249 size: span 0.35, chord 0.04, t 8.124e-4, E 69 GPa, rho 2800. */
#define PLATE_SPAN 0.35
#define PLATE_CHORD 0.04
#define PLATE_T 8.124e-4
#define PLATE_E 69e9
#define PLATE_RHO 2800.0

int plate_build(plate *p, int npc, int nb, double nu);
void plate_free(plate *p);
/* Mean z displacement of the tip nodes (i = nb) from a deformed node set. */
double plate_tip_w(const plate *p, const double *xyz_deformed);
/* Euler-Bernoulli tip deflection of the plate as a beam under a uniform
 * pressure q: q b L^4 / (8 E I), I = b t^3 / 12. */
double plate_eb_tip(double q);
/* Ends a comparison of the ccx (sc) and the beam (sbm) solver of plate p:
 * both destroyed, their node sets (xyz, xb) and the zero loads (zero, dp)
 * freed, the plate freed. */
void plate_pair_end(plate *p, fv_structure_solver *sc, fv_structure_solver *sbm, double *xyz, double *xb, double *zero,
                    double *dp);

#endif
