/* The beam object's layout, shared by the files of src/beam (creation and
 * accessors, loads, the Newton solver); not part of the public API. */
#ifndef FLEXVLM_BEAM_IMPL_H
#define FLEXVLM_BEAM_IMPL_H

#include "flexvlm/beam.h"

#include "element.h"

/* LAPACK band storage of the tangent (the beam is a chain: half-bandwidth
 * 11); entry (i, j) of the free dofs is ab[j LDAB + KL + KU + i - j]. */
#define FVB_KL 11
#define FVB_KU 11
#define FVB_LDAB (2 * FVB_KL + FVB_KU + 1)

/* Loads reduced to the nodes: dead force F and moment M, and for the forces
 * applied at linked points B = sum arm F^T (3x3, row-major), which gives the
 * configuration-dependent moment axial(R B) = sum (R arm) x F. Linear in the
 * loads, so a load path is a straight line between two such sets. */
typedef struct {
    double *F, *M, *B; /* 3n, 3n, 9n */
    double g;          /* effective gravity [m/s^2] of the element end moments */
} fvb_nodal_set;

struct fv_beam {
    int n;                 /* nodes */
    double *X;             /* 3n undeformed */
    double *u;             /* 3n displacement */
    double *q;             /* 4n rotation quaternions */
    fvb_element *el;       /* n - 1 */
    double *gmass;         /* n lumped mass [kg] */
    double *gmarm;         /* 3n lumped first moment of mass about the node [kg m] */
    double *emass;         /* n - 1 mass per length of each element [kg/m] */
    double *einertia;      /* 4 (n - 1): mass offset [m] and the rotary inertias per length about
                            * the mass centre [kg m]: torsion, flap, chord (element axes) */
    int n_pm;
    fv_beam_point_mass *pm; /* n_pm, copied */
    double gravity;
    double length;         /* sum of element lengths, the scale of translations */
    double k_axial_max;    /* max EA / l0: sets the round-off floor of the residual */
    fv_beam_options opt;
    fvb_nodal_set applied; /* loads of the last converged state */
    fvb_nodal_set target, path; /* work: the new loads, and the loads at a step */
    fv_beam_report report;
    /* work for Newton */
    double *ab, *rhs, *fint, *u_save, *q_save;
    /* converged states of the last two load steps of this solve (0 newest)
     * and their load levels, for the predictor */
    double *hist_u[2], *hist_q[2], hist_lam[2];
    int n_hist;
    int *ipiv;
};

int fvb_nodal_set_alloc(fvb_nodal_set *s, int n);
void fvb_nodal_set_free(fvb_nodal_set *s);
void fvb_nodal_set_zero(fvb_nodal_set *s, int n);
/* Reduces loads (and the scaled gravity) to nodal sets; validates indices. */
int fvb_loads_reduce(const fv_beam *b, const fv_beam_loads *loads, fvb_nodal_set *out, fv_error *err);
/* Current external moment at node k of a set: M + axial(R_k B). */
void fvb_set_moment(const fv_beam *b, const fvb_nodal_set *s, int k, double m[3]);
/* Consistent end moments of the weight of element e (q = -m g e_z per
 * length): +-(l0^2 / 12) e1 x q with the current chord e1; ma = -mb. They
 * complete the lumped end forces to the consistent load of the cubic
 * element (no effect on the resultant). dm (9, row-major, may be NULL) =
 * d ma / d ub = -d ma / d ua. */
void fvb_gravity_end_moment(const fv_beam *b, const fvb_nodal_set *s, int e, double ma[3], double dm[9]);

/* Predictor of the load steps (predictor.c): forget the history (a new
 * solve); record the state a step started from (u_save, q_save, converged
 * at load level lam) once the step has converged; move the converged state
 * at lam to the extrapolation at trial (no change without history). */
void fvb_history_clear(fv_beam *b);
void fvb_history_push(fv_beam *b, double lam);
void fvb_predict(fv_beam *b, double lam, double trial);

/* The tangent at the last converged state and loads into b->ab (band
 * storage above); the residual's infinity norm is returned. */
double fvb_tangent_at_state(fv_beam *b);

#endif
