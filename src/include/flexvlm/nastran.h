/* A Nastran SOL 145 (flutter) input deck of the analysed wing, for users who
 * cross-check flexvlm in MSC/NX Nastran (src/io). The structure is the beam
 * as a CBAR stick with CONM2 masses; every aerodynamic node is a GRID tied
 * rigidly to its station's beam node (RBE2), as in flexvlm's own beam link;
 * the aerodynamics are one CAERO1 per lattice strip in its own plane (a
 * CORD2R per strip, so bent and twisted strips keep their geometry) splined
 * to the strip's nodes with SPLINE1 (infinite plate). docs/FILES.md gives
 * the cards, fields and ids. Pure writer: no globals, errors name the
 * field. */
#ifndef FLEXVLM_NASTRAN_H
#define FLEXVLM_NASTRAN_H

#include <stdio.h>

#include "case.h"
#include "error.h"
#include "mesh.h"
#include "structure.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A concentrated mass (CONM2) at a beam node. */
typedef struct {
    int node;          /* beam node, 0-based */
    double mass;       /* kg, >= 0 */
    double offset[3];  /* centre of mass - node [m], global (basic) axes */
    double inertia[6]; /* about the centre of mass, global axes: I11, I21, I22, I31, I32, I33 with
                        * I_ij = integral (r^2 delta_ij - x_i x_j) dm (Nastran's CONM2 convention) */
} fv_nastran_mass;

typedef struct {
    const char *title;          /* TITLE line (may be NULL) */
    /* The lattice as analysed (deformed or not). */
    const fv_mesh *mesh;
    const double *xyz;          /* 3 mesh->n_nodes; NULL = mesh->xyz */
    double y_symmetry;          /* symmetry plane y = this (case y_offset); the deck is a half model */
    double ref_chord;           /* reference chord [m]: AERO REFC, k = omega REFC / (2 V) */
    /* The beam. */
    int n_beam_nodes;           /* >= 2; node 0 is clamped */
    const double *beam_xyz;     /* 3 n_beam_nodes, as analysed */
    const double *element_chord;/* 3 (n_beam_nodes - 1): chord direction of each element (CBAR v) */
    const fv_section *sections; /* EA, GJ, EI_flap, EI_chord used (> 0) */
    int n_sections;
    const int *element_section; /* n_beam_nodes - 1 indices, NULL = all 0 */
    const int *station_node;    /* mesh->nb + 1: beam node of each aerodynamic station */
    int n_masses;
    const fv_nastran_mass *masses;
    /* The flutter request. */
    int n_modes;                /* EIGRL ND, PARAM LMODES */
    double density;             /* AERO RHOREF [kg/m^3]; FLFACT density ratio 1 */
    double mach;                /* MKAERO1, FLFACT, in [0, 1) */
    int n_speeds;
    const double *speeds;       /* FLFACT velocities [m/s], > 0 */
    int n_k;
    const double *k;            /* MKAERO1 reduced frequencies, >= 0 (0 is written as 1e-4) */
    double structural_damping;  /* g >= 0: TABDMP1 + SDAMP when > 0 */
} fv_nastran_flutter;

/* Ids of the deck (also for readers and tests). base > every mesh/beam
 * count, a power of ten >= 1000: beam GRID k + 1, aero GRID base + n + 1
 * (mesh node n), CBAR e + 1, CONM2 base + m + 1, RBE2 2 base + i + 1 (station
 * i), CAERO1 of strip i 3 base + i npc + 1 (its boxes follow chordwise),
 * AEFACT 4 base + i + 1, SET1 and SPLINE1 5 base + i + 1, CORD2R i + 1 (and
 * nb + 1 for the aerodynamic frame when y_symmetry != 0), PBAR s + 1,
 * MAT1 1, SPC 1, EIGRL 10, FLUTTER 30 (FLFACT 1 density, 2 Mach,
 * 3 velocities), TABDMP1 40. */
int fv_nastran_id_base(const fv_nastran_flutter *d);

/* Nastran real in a fixed field of width 8 or 16: always a decimal point,
 * as many significant digits as fit, the short exponent form (1.2345-5)
 * when it keeps more; out needs width + 1 chars. Non-finite: -1. */
int fv_nastran_real(double v, int width, char *out);

/* Checks d (names the field) and writes the whole input file: executive
 * and case control (SOL 145, SPC, METHOD, FMETHOD, SDAMP) and the bulk data.
 * Nothing is written if a check fails. */
int fv_nastran_flutter_write(FILE *f, const fv_nastran_flutter *d, fv_error *err);
int fv_nastran_flutter_write_file(const char *path, const fv_nastran_flutter *d, fv_error *err);

/* The description of a beam model as analysed: the beam of s (made by
 * fv_beam_structure_create) in its current state (deformed after a solve),
 * its sections, station nodes and mass model lumped into CONM2s (each
 * element's mass half to each end node at the section's mass offset with
 * the half length's inertias about the c.g.; point masses at their nearest
 * beam node with offset and inertia turned with it), the lattice xyz
 * (3 n_nodes, the aerodynamic nodes as analysed; NULL = undeformed), the
 * reference chord (2 flutter.semichord, else reference.chord), flow.mach
 * and the flutter density (flutter.density, else flow.density). The caller
 * sets n_modes, speeds, k and structural_damping of out->deck (what its
 * own flutter run used) before writing. Arrays owned by out. */
typedef struct {
    fv_nastran_flutter deck;
    double *beam_xyz, *element_chord;
    int *element_section, *station_node;
    fv_nastran_mass *masses;
} fv_nastran_beam_deck;

int fv_nastran_describe_beam(const fv_case *c, const fv_mesh *m, const fv_structure_solver *s, const double *xyz,
                             fv_nastran_beam_deck *out, fv_error *err);
void fv_nastran_beam_deck_free(fv_nastran_beam_deck *b);

#ifdef __cplusplus
}
#endif

#endif
