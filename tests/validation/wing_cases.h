/* Published test wings built as fv_case structs in C (so the validation
 * tests do not depend on the JSON reader), and a one-call solve. */
#ifndef FV_TEST_WING_CASES_H
#define FV_TEST_WING_CASES_H

#include "flexvlm/flexvlm.h"

/* Rectangular wing, root chord on the x axis at y = 0, semi-span b2 measured
 * along the dihedral. S, c_ref, b_ref as given. */
void wc_rect(fv_case *c, double chord, double b2, double dihedral_deg, int npc, int nspan,
             double alpha_deg, double S, double cref, double bref);
void wc_garner(fv_case *c);                    /* AR 2, 10 x 20, 2 deg */
void wc_saunders(fv_case *c, double dihedral); /* AR 4, 10 x 20, 2 deg */
void wc_ae249(fv_case *c, int npc, int nspan); /* 7.90194 deg */

/* Meshes, solves once with the case's flow, fills r (allocated here).
 * Returns the fv_code; prints the error message on failure. */
int wc_solve(const fv_case *c, fv_results *r);

#endif
