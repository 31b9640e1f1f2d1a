/* The built-in geometrically nonlinear beam: a chain of 2-node corotational
 * frame elements (6 dof per node, node 0 clamped) solved for static
 * equilibrium by Newton-Raphson with load increments and automatic cut-back.
 * Loads are dead forces and moments at beam nodes, plus dead forces applied
 * at points rigidly attached to a node's cross-section (the aerodynamic
 * nodes, the offset centre of mass): their moment arm turns with the
 * section, so force and moment are transferred exactly in the deformed shape.
 *
 * It is also an fv_structure_solver built from a case and its aerodynamic
 * mesh (fv_beam_structure_create): docs/BEAM.md describes the model, the
 * link to the mesh and the choices made. */
#ifndef FLEXVLM_BEAM_H
#define FLEXVLM_BEAM_H

#include "case.h"
#include "dynamics.h"
#include "mesh.h"
#include "section_item.h"
#include "structure.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fv_beam fv_beam;

/* A concentrated mass rigidly attached to a beam node's cross-section. */
typedef struct {
    int node;            /* beam node index */
    double arm[3];       /* its centre of mass - the undeformed node [m] */
    double mass;         /* kg */
    double inertia[3];   /* Ixx, Iyy, Izz about its own centre, undeformed global axes [kg m^2] */
} fv_beam_point_mass;

/* Geometry and properties, copied by fv_beam_create. Element e joins nodes
 * e and e + 1; node 0 is clamped. */
typedef struct {
    int n_nodes;                 /* >= 2 */
    const double *xyz;           /* 3 n_nodes, undeformed node positions [m] */
    const double *chord_ref;     /* 3 (n_nodes - 1): per element, the section's chord
                                  * direction (made normal to the element by the beam) */
    const fv_section *sections;  /* EA, GJ, EI_flap, EI_chord, mass_per_length, mass_offset,
                                  * torsional_inertia (about the axis), flap/chord_rotary_inertia */
    const int *element_section;  /* n_nodes - 1 indices into sections, NULL = all 0 */
    int n_sections;
    double gravity;              /* m/s^2 along -z (0 = none); the mass sits
                                  * mass_offset along the chord direction (aft +) */
    int n_point_masses;          /* concentrated masses (weight and inertia), 0 = none */
    const fv_beam_point_mass *point_masses;
} fv_beam_def;

typedef struct {
    int max_iterations;          /* Newton iterations per load step (default 30) */
    double tolerance;            /* residual / load scale (default 1e-9); residuals
                                  * below the round-off floor 4 eps max(EA/l) max|u|
                                  * count as converged too */
    double increment_tolerance;  /* or step / (beam length, 1 rad) (default 1e-10) */
    int initial_steps;           /* first try the load change in this many steps (1) */
    int max_cutbacks;            /* halvings of the step before giving up (default 40) */
    double max_rotation_step;    /* a Newton update rotating a node more [rad] is
                                  * treated as divergence (default 1.0) */
    int predictor;               /* 1: a load step starts from the extrapolation of
                                  * the states of the previous steps of the solve,
                                  * 0: from the last converged state (default 1) */
} fv_beam_options;

void fv_beam_options_default(fv_beam_options *o);

typedef struct {
    const double *node_force;    /* 3 n_nodes [N] global, or NULL */
    const double *node_moment;   /* 3 n_nodes [N m] global, or NULL */
    int n_points;                /* forces at points rigidly linked to a node's section */
    const int *point_node;       /* n_points beam node indices */
    const double *point_arm;     /* 3 n_points: undeformed point - undeformed node [m] */
    const double *point_force;   /* 3 n_points [N] global (dead) */
    double gravity_scale;        /* multiplies the beam's own weight (0 = none) */
} fv_beam_loads;

typedef struct {
    int steps;            /* converged load steps of the last solve */
    int iterations;       /* Newton iterations, all steps (failed ones too) */
    int cutbacks;         /* step halvings */
    double load_reached;  /* fraction of the load change of the last solve reached */
    double residual;      /* final residual (infinity norm) [N, N m] */
} fv_beam_report;

int fv_beam_create(const fv_beam_def *def, const fv_beam_options *opt /* NULL = defaults */,
                   fv_beam **out, fv_error *err);
void fv_beam_destroy(fv_beam *b);
int fv_beam_set_options(fv_beam *b, const fv_beam_options *opt, fv_error *err);

/* Static equilibrium under loads, starting from the last converged state and
 * ramping from the last converged loads to these (warm start). On failure
 * returns FV_ERR_CONVERGENCE naming the load level reached; the beam stays
 * at that last converged state. */
int fv_beam_solve(fv_beam *b, const fv_beam_loads *loads, fv_error *err);
/* Back to the undeformed, unloaded state. */
void fv_beam_reset(fv_beam *b);

int fv_beam_n_nodes(const fv_beam *b);
const fv_beam_report *fv_beam_last_report(const fv_beam *b);
/* Displacement and rotation vector [rad] of node k (rotation of the section
 * from the undeformed one, global axes). */
void fv_beam_node_displacement(const fv_beam *b, int k, double u[3]);
void fv_beam_node_rotation(const fv_beam *b, int k, double rotvec[3]);
void fv_beam_node_rotation_matrix(const fv_beam *b, int k, double R[9]); /* row-major */
/* Undeformed position of node k. */
void fv_beam_node_position(const fv_beam *b, int k, double xyz[3]);
/* Current position of a point rigidly linked to node k at undeformed arm a. */
void fv_beam_point_position(const fv_beam *b, int k, const double arm[3], double out[3]);
/* The equivalent nodal forces/moments (3 n_nodes each) that loads produce in
 * the current configuration, gravity and linked points included: what the
 * equilibrium balances, and what the rigid-link conservation test checks. */
int fv_beam_nodal_loads(const fv_beam *b, const fv_beam_loads *loads, double *force, double *moment,
                        fv_error *err);
/* The internal force and moment (3 n_nodes each, global axes) at every node
 * in the last converged state: at node k >= 1 the end force of element k - 1
 * there, i.e. the resultant of every load at nodes >= k about node k's
 * current position (a cut just inboard of node k); at node 0 the resultant of
 * all loads about the root (minus the clamp's reaction). From the elements'
 * internal forces, so it equals the sum of the loads outboard to the
 * equilibrium residual. */
int fv_beam_internal_forces(const fv_beam *b, double *force, double *moment, fv_error *err);
/* The beam's weight (gravity_scale x gravity, along -z) as section items:
 * one per element at its mass centre (station e + 0.5 in beam-node units),
 * then one per point mass (station = its node), on the current shape
 * (deformed 1) or the undeformed one. *n = n_nodes - 1 + point masses;
 * items NULL or cap < *n: the count only. */
int fv_beam_weight_items(const fv_beam *b, int deformed, double gravity_scale, fv_section_item *items, int cap,
                         int *n, fv_error *err);
/* Strain energy [J] in the current configuration. */
double fv_beam_strain_energy(const fv_beam *b);

/* ---- normal modes about the current state (src/beam/modes.c) ---- */

/* Degrees of freedom of the modal problem: 6 (n_nodes - 1), the root clamped. */
int fv_beam_n_dof(const fv_beam *b);
/* The tangent stiffness K (material + geometric stiffness of the current
 * internal forces + load stiffness of the applied loads, symmetrised) and the
 * consistent mass matrix M at the current state, dense nd x nd (nd =
 * fv_beam_n_dof; dof 6 (k - 1) + i of node k >= 1: i = 0..2 translation,
 * 3..5 spin, global axes). Either pointer may be NULL. At the undeformed,
 * unloaded state K is the linear stiffness. */
int fv_beam_modal_matrices(fv_beam *b, double *K, double *M, fv_error *err);
/* Which stiffness the modes use. TANGENT: the tangent at the current state
 * (above; the prestressed modes). DEFORMED_LINEAR: the linear material
 * stiffness of the current shape without its stress, i.e. every element
 * rebuilt straight and unstrained between its current end points in its
 * current frame: no geometric stiffness of the internal forces, no load
 * stiffness (a linear modal analysis, Nastran SOL 103 style, of the
 * deformed geometry). Both equal the linear stiffness at the undeformed,
 * unloaded state; the mass matrix is the same for both. */
typedef enum { FV_BEAM_K_TANGENT = 0, FV_BEAM_K_DEFORMED_LINEAR = 1 } fv_beam_modal_stiffness;
int fv_beam_modal_matrices_kind(fv_beam *b, fv_beam_modal_stiffness kind, double *K, double *M, fv_error *err);
/* The lowest n_modes normal modes of K phi = omega^2 M phi (LAPACK dsygvx):
 * omega[n_modes] ascending [rad/s] (an unstable mode, omega^2 < 0, is given
 * as -sqrt(-omega^2)), phi[m * 6 n_nodes + 6 k + i] mass-normalised
 * (phi^T M phi = 1), the root node's entries 0, sign fixed so the entry of
 * largest magnitude is positive. FV_ERR_INVALID when n_modes is outside
 * 1..nd, FV_ERR_SINGULAR naming the dof when M is not positive definite. */
int fv_beam_modes(fv_beam *b, int n_modes, double *omega, double *phi, fv_error *err);
/* fv_beam_modes with the stiffness of kind (fv_beam_modes = TANGENT). */
int fv_beam_modes_kind(fv_beam *b, fv_beam_modal_stiffness kind, int n_modes, double *omega, double *phi,
                       fv_error *err);

/* ---- the fv_structure_solver on an aerodynamic mesh ---- */

/* Beam along the elastic axis (mesh row ea_row, else axis_chord_fraction of
 * every chord), a node at every aerodynamic station i (refined by an integer
 * factor when structure.elements > nb; at a subset of the stations, region
 * boundaries included, when structure.elements < nb), sections per region;
 * every aero node rigidly linked to its station's beam node, or, between
 * beam nodes, to both neighbours with the weights 1 - t, t of its place
 * along the axis (docs/BEAM.md). solve() applies loads->node_force at the
 * aero nodes plus gravity * loads->ramp. */
int fv_beam_structure_create(const fv_case *c, const fv_mesh *m, const fv_beam_options *opt,
                             fv_structure_solver *out, fv_error *err);
/* The beam inside a solver made by fv_beam_structure_create (NULL otherwise). */
fv_beam *fv_beam_structure_beam(const fv_structure_solver *s);
/* Beam node of aero station i (i = 0..nb), -1 if the station has none (a
 * beam with fewer elements than strips). */
int fv_beam_structure_station_node(const fv_structure_solver *s, int i);
/* solve() with, in addition to the aero loads (NULL = none), dead forces and
 * moments at the beam nodes (3 n_beam_nodes each, NULL = none): the
 * structural-only mode of `flexvlm beam`. */
int fv_beam_structure_solve_extra(const fv_structure_solver *s, const fv_struct_loads *aero,
                                  const double *beam_force, const double *beam_moment, double *xyz_out,
                                  fv_error *err);
/* The beam-node forces and moments (3 n_beam_nodes each) the aero node forces
 * (plus gravity * ramp) of loads amount to in the current shape: the exact
 * rigid-link transfer, for output and for the conservation test. */
int fv_beam_structure_nodal_loads(const fv_structure_solver *s, const fv_struct_loads *loads, double *force,
                                  double *moment, fv_error *err);
/* Normal modes of the beam about its current state (last solve: the
 * prestressed modes; before any solve: the linear ones), on the aerodynamic
 * nodes through the linearised rigid link du + dtheta x (R arm): out is
 * allocated here (fv_modes_free it), gen_mass = 1. */
int fv_beam_structure_modes(const fv_structure_solver *s, int n_modes, fv_modes *out, fv_error *err);
/* The same with the stiffness of kind (fv_beam_structure_modes = TANGENT). */
int fv_beam_structure_modes_kind(const fv_structure_solver *s, fv_beam_modal_stiffness kind, int n_modes,
                                 fv_modes *out, fv_error *err);
/* Displacement of the elastic-axis tip (last beam node) [m]. */
void fv_beam_structure_tip_displacement(const fv_structure_solver *s, double u[3]);

#ifdef __cplusplus
}
#endif

#endif
