/* The user's own CalculiX model behind the CalculiX structure solver
 * (private to clients/ccx; ccx_structure.c drives the jobs). */
#ifndef FLEXVLM_CCX_MODEL_H
#define FLEXVLM_CCX_MODEL_H

#include "fvccx.h"
#include "flexvlm/mapping.h"

typedef struct fvccx_user fvccx_user;

/* Resolves structure.input against the case's folder, reads the .inp,
 * builds the mapping between the wetted nodes and the lattice nodes, and
 * renders the model text (*INCLUDE of the file, the all-elements set) into
 * *model (malloc'd, *model_len bytes). Errors are FV_ERR_INVALID naming the
 * file, line, set or the mapping's distance (units). */
int fvccx_user_create(const fv_case *cs, const fv_mesh *m, fvccx_user **out, char **model, size_t *model_len,
                      fv_error *err);
void fvccx_user_destroy(fvccx_user *u);

/* The wetted set as ccx prints it (upper case). */
const char *fvccx_user_nset(const fvccx_user *u);
/* The input file's absolute path. */
const char *fvccx_user_path(const fvccx_user *u);
int fvccx_user_n_wetted(const fvccx_user *u);

/* Checks the aerodynamic node forces (3 n_aero) without writing. */
int fvccx_user_check_forces(const fvccx_user *u, const double *node_force, fv_error *err);
/* The loads file: the node forces' parts along the undeformed lattice's
 * node normals, mapped to the wetted nodes (H^T f): follower pressures
 * (*DLOAD P) on the wetted shell elements, dead *CLOAD on wetted nodes of
 * no shell; gravity (m/s^2, -z) on every element read. node_force may be
 * NULL (no aerodynamic load). */
int fvccx_user_write_loads(const fvccx_user *u, FILE *f, const double *node_force, double gravity, fv_error *err);
/* Displacements of the last block of the wetted set in dat, mapped to the
 * lattice (u_aero: 3 n_aero). */
int fvccx_user_displacements(const fvccx_user *u, const char *dat, double *u_aero, fv_error *err);
/* The modes of a frequency step at the wetted nodes, mapped to the lattice
 * (out unallocated, on n_aero nodes); u_static (3 n_aero, may be NULL):
 * the static state mapped the same way. */
int fvccx_user_modes(const fvccx_user *u, const char *dat, int n_modes, fv_modes *out, double *u_static,
                     fv_error *err);

#endif
