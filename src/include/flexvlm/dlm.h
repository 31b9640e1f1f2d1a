/* The subsonic doublet-lattice method (src/dynamics/dlm_*.c): oscillatory
 * pressures on the vortex lattice as analysed (deformed or not) and the
 * generalized aerodynamic forces Q(k) on a modal basis, as an fv_gaf_fn.
 *
 * Method (Albano & Rodden 1969; Rodden, Taylor & McIntosh 1998): one
 * acceleration-potential doublet line on the quarter-chord line of every
 * lattice panel, collocation at the three-quarter-chord point of its centre
 * strip, normalwash w/U = D(k, M) dCp. D = D0 + D1: D0 is the steady
 * vortex-lattice influence of the same lattice (our Biot-Savart horseshoes,
 * on the Prandtl-Glauert stretched lattice x/beta when M > 0); D1 is the
 * incremental oscillatory kernel (planar K1 and nonplanar K2 parts, their
 * steady values subtracted), approximated by a quartic along each doublet
 * line and integrated in closed form. The left semi-wing is the mirror
 * image about y = y_sym (symmetric motion) unless mirror is 0.
 *
 * Conventions (those of dynamics.h): harmonic motion e^{i omega t},
 * k = omega b_ref / V; the normalwash of a mode at a collocation point is
 * w/U = i (k / b_ref) h + dh/dx, h = phi . n the displacement along the
 * panel's unit normal n (+z side) and dh/dx its derivative along the free
 * stream; dCp > 0 pushes along +n; Q_ij = sum over the panels of
 * (phi_i(quarter-chord centre) . n) dCp_j area (the semi-wing modelled).
 * Panel order is the mesh's: panel (i, j) = i + j nb. */
#ifndef FLEXVLM_DLM_H
#define FLEXVLM_DLM_H

#include <stddef.h>
#include "dynamics.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int mirror;          /* 1: symmetric half-model, image about y = y_sym */
    double y_sym;        /* symmetry plane (the case's y_offset, or 0) */
    int threads;         /* kernel assembly threads (>= 1); results do not depend on it */
    size_t max_bytes;    /* budget for cached factorisations; 0 = cache none */
} fv_dlm_options;

typedef struct {
    long n_assemble;     /* D(k) assemblies (= factorisations) */
    long n_cache_hits;   /* factorisations reused */
    long n_steady;       /* steady parts D0 built (one per geometry and Mach) */
    long n_kernel;       /* incremental kernel evaluations (points on doublet lines) */
    /* Seconds, accumulated over the handle's life. */
    double t_steady, t_kernel, t_factor, t_gaf;
    size_t bytes;        /* memory held now (geometry, D0, cached factors) */
} fv_dlm_stats;

typedef struct fv_dlm fv_dlm;

/* mirror 1, y_sym 0, threads 1, max_bytes 256 MiB. */
void fv_dlm_options_default(fv_dlm_options *o);
int fv_dlm_create(const fv_dlm_options *o, fv_dlm **out, fv_error *err);
void fv_dlm_destroy(fv_dlm *d);
void fv_dlm_get_stats(const fv_dlm *d, fv_dlm_stats *st);

/* The fv_gaf_fn: ctx is an fv_dlm. Fills gaf->Q for gaf->k[] at gaf->mach
 * with gaf->b_ref. The factorisation of each (geometry, Mach, k) is made
 * once and reused for all modes (and kept within max_bytes for later calls
 * on the same geometry). */
int fv_dlm_gaf(void *ctx, const fv_mesh *m, const double *xyz, const fv_modes *modes,
               fv_gaf *gaf, fv_error *err);

/* Pressures for given normalwash: w and dcp hold n_rhs columns of
 * n_panels complex values interleaved (re, im), column c at
 * 2 (c n_panels + p). xyz NULL = the mesh's own nodes. */
int fv_dlm_pressures(fv_dlm *d, const fv_mesh *m, const double *xyz, double mach, double k,
                     double b_ref, int n_rhs, const double *w, double *dcp, fv_error *err);

/* Normalwash of every mode at the collocation points (see the conventions):
 * w: n_modes columns of n_panels complex values as above. */
int fv_dlm_mode_downwash(const fv_mesh *m, const double *xyz, const fv_modes *modes, double k,
                         double b_ref, double *w, fv_error *err);

#ifdef __cplusplus
}
#endif

#endif
