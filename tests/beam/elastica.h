/* Reference solution of the inextensible elastica cantilever under a dead
 * tip load perpendicular to its undeformed axis (Mattiasson 1981), by
 * shooting on the tip-moment condition with RK4: the reference the beam
 * tests compare against, itself checked against Mattiasson's table. */
#ifndef FLEXVLM_TEST_ELASTICA_H
#define FLEXVLM_TEST_ELASTICA_H

/* alpha = P L^2 / EI; out: tip deflection along the load / L, shortening of
 * the horizontal projection / L, tip rotation [rad]. */
void elastica_tip(double alpha, double *v, double *h, double *theta);

#endif
