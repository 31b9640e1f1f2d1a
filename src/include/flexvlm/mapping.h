/* Mapping between the aerodynamic lattice and a structural point set that is
 * not it (src/mapping). Built once from the aerodynamic points (where the
 * lattice needs displacements and where its forces act) and the structural
 * points (surface nodes of a shell or solid model, or beam nodes that also
 * carry rotations). It holds one linear operator H (aero displacements =
 * H structural displacements, "consistent") and applies its exact transpose
 * to forces (structural forces = H^T aero forces, "conservative"), so the
 * virtual work of the forces is the same on both sides. Every method
 * reproduces rigid translations, so the total force is conserved to
 * round-off; rbf and beam also reproduce (linearised) rigid rotations and so
 * conserve the total moment about any point; ips does so only for plane
 * structural point sets (off a plane it interpolates in the best-fit plane:
 * moments about in-plane axes are approximate); nearest conserves force only
 * (docs/MAPPING.md). Pure library: no I/O, no globals; not thread-safe per
 * handle. */
#ifndef FLEXVLM_MAPPING_H
#define FLEXVLM_MAPPING_H

#include "error.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    FV_MAP_RBF = 0,   /* radial basis functions + linear polynomial, in 3-D */
    FV_MAP_IPS,       /* infinite-plate spline (Harder & Desmarais, Nastran SPLINE1): thin-plate
                       * spline in the best-fit plane of the structural points, linear polynomial */
    FV_MAP_NEAREST,   /* each aero point follows its nearest structural point (translations only) */
    FV_MAP_BEAM       /* rigid link to the nearest beam node: u_a = u_s + theta_s x (x_a - x_s);
                       * structural points carry 6 dof (rotations as small-angle vectors) */
} fv_map_method;

typedef enum {
    FV_RBF_AUTO = 0,      /* thin-plate spline up to fv_mapping_options.dense_max points, else Wendland */
    FV_RBF_TPS,           /* phi(r) = r^2 log r, dense LU of the saddle-point system */
    FV_RBF_WENDLAND_C2    /* phi(r) = (1 - r/R)^4 (4 r/R + 1), compact support R, sparse Cholesky */
} fv_rbf_kernel;

typedef struct {
    fv_map_method method;
    fv_rbf_kernel kernel;     /* FV_MAP_RBF only */
    double support_radius;    /* Wendland R [m]; 0 = chosen from the structural point spacing */
    int dense_max;            /* FV_RBF_AUTO: TPS up to this many structural points (default 4000) */
    /* An aero point farther than this from every structural point is refused
     * (a model in other units, a lattice beside the structure). 0 = auto: 10 %
     * of the larger extent of the two point sets. < 0 = no check. */
    double max_distance;
} fv_mapping_options;

void fv_mapping_options_default(fv_mapping_options *o);
/* method / kernel names as the case file spells them: "rbf", "ips",
 * "nearest", "beam"; "auto", "tps", "wendland". -1 if unknown. */
int fv_map_method_from_name(const char *name);
const char *fv_map_method_name(fv_map_method m);
int fv_rbf_kernel_from_name(const char *name);
const char *fv_rbf_kernel_name(fv_rbf_kernel k);

typedef struct fv_mapping fv_mapping;

/* xs: 3 n_struct structural points, xa: 3 n_aero aerodynamic points (both
 * copied). Errors name the cause: FV_ERR_INVALID for sizes and options
 * ("mapping.support_radius ..."), FV_ERR_GEOMETRY for duplicate structural
 * points ("structural points 12 and 40 coincide"), points that cannot
 * carry the linear part (all collinear for RBF/IPS) and an aero point
 * farther than max_distance ("aero point 7 is 3.2 m from the nearest
 * structural point (limit 0.5 m): units?"), FV_ERR_SINGULAR for a system
 * that did not factorise. */
int fv_mapping_create(const fv_mapping_options *o, int n_struct, const double *xs, int n_aero,
                      const double *xa, fv_mapping **out, fv_error *err);
void fv_mapping_destroy(fv_mapping *m);

/* Degrees of freedom per structural point: 6 for FV_MAP_BEAM, else 3. */
int fv_mapping_struct_dof(const fv_mapping *m);
int fv_mapping_n_struct(const fv_mapping *m);
int fv_mapping_n_aero(const fv_mapping *m);

/* Structure -> lattice. u_struct: dof n_struct values (per point ux uy uz
 * [thx thy thz]); u_aero: 3 n_aero. */
int fv_mapping_displace(const fv_mapping *m, const double *u_struct, double *u_aero, fv_error *err);
/* Lattice -> structure, the exact transpose: f_aero 3 n_aero forces [N];
 * f_struct dof n_struct (per point fx fy fz [mx my mz]). */
int fv_mapping_forces(const fv_mapping *m, const double *f_aero, double *f_struct, fv_error *err);

typedef struct {
    fv_map_method method;
    fv_rbf_kernel kernel;     /* the one used (AUTO resolved) */
    double support_radius;    /* Wendland: the one used */
    double condition;         /* estimate of the 1-norm condition number of the system, 0 if none */
    long nnz;                 /* nonzeros of the factor (sparse), n^2 (dense), 0 otherwise */
    double max_distance;      /* largest aero-to-nearest-structural-point distance found [m] */
    double t_build;           /* seconds to build */
} fv_mapping_info;

void fv_mapping_get_info(const fv_mapping *m, fv_mapping_info *info);

#ifdef __cplusplus
}
#endif

#endif
