/* The analyses behind `flexvlm flutter`: the static aeroelastic equilibrium
 * when asked (fv_coupled_run, as `flexvlm coupled`), the normal modes about
 * the state, Q(k) of the case's unsteady aerodynamics on the analysed
 * geometry, and the p-k / g sweep; or, matched, all of it again at every
 * speed of the sweep. */
#ifndef FLEXVLM_FLUTTER_ANALYSIS_H
#define FLEXVLM_FLUTTER_ANALYSIS_H

#include "flexvlm.h"
#include "coupling.h"
#include "analysis_structure.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a matched sweep computed: speeds solved (equilibrium and modes),
 * how many of them computed the whole Q(k) table and how many only its
 * subset, the reduced frequencies evaluated in all, the speed of the last
 * reference table and the largest estimated relative error of Q(k) taken
 * from the subset (docs/PERFORMANCE.md, "Matched-point flutter"). */
typedef struct {
    int speeds, full_tables, subset_tables, interpolated;
    int refined;                /* k added to the subset where its estimate was too large */
    double max_v_miss;          /* largest miss of an anchor's Q extrapolated from the anchors below */
    long k_evaluated;
    double full_speed, max_err_est;
} fv_flutter_matched_stats;

typedef struct {
    int deformed;               /* about a static equilibrium */
    int matched;                /* re-solved at every speed */
    int has_static;
    double static_speed;        /* speed of the static state reported */
    double tip[3], CL;          /* static state (deformed: of the case's flow; matched: at flutter) */
    int n_nodes;
    double *xyz;                /* 3 n_nodes geometry the modes and Q(k) are about (owned) */
    fv_modes modes;
    fv_gaf gaf;
    fv_flutter_result res;
    double seconds;             /* wall-clock of the analysis */
    fv_flutter_matched_stats matched_stats; /* matched: what the sweep computed */
    char *nastran;              /* Nastran SOL 145 deck of the analysed wing when asked (owned) */
} fv_flutter_analysis;

/* A structure already at the static equilibrium of the case's own flow
 * (a structural client's coupled run, through the same fv_coupled_run a
 * deformed analysis would make): the deformed analysis takes its modes
 * about it instead of solving the equilibrium again. Borrowed. */
typedef struct {
    fv_structure_solver *st;
    const double *xyz;          /* 3 n_nodes equilibrium shape */
    double tip[3], CL;
} fv_flutter_equilibrium;

/* The seams of an analysis. Every function pointer NULL = in process, as
 * `flexvlm flutter` runs; a structural client of flexvlm-server plugs in
 * the service (its loads adapter, fvc_gaf_eval) and its own structure, and
 * gets the in-process numbers bit for bit because only the producer of
 * loads and Q(k) changes, never the arithmetic around them. */
typedef struct {
    int quiet;                  /* no progress lines */
    const char *label;          /* progress prefix ("deformed", "undeformed") */
    /* Where the progress lines go (one per speed); NULL = nowhere. */
    fv_line_fn say;
    void *say_ctx;
    int nastran;                /* 1: also render the Nastran deck (beam structures) */
    /* Matched: every k of the list computed at every speed (the
     * straightforward sweep, for checking the default subset one). */
    int matched_exact;
    /* Loads of the static solves (deformed, matched); NULL = an fv_solver of
     * the case behind fv_aero_solver_fn. */
    fv_aero_fn aero_fn;
    void *aero_ctx;
    /* Q(k) on the analysed geometry; NULL = the case's flutter.aero in
     * process (fv_strip_gaf, fv_dlm_gaf). */
    fv_gaf_fn gaf_fn;
    void *gaf_ctx;
    /* Builds the structure (a fresh, undeformed one per analysis) and its
     * modes; NULL = the beam (fv_analysis_beam_make, fv_analysis_beam_modes). */
    fv_structure_make_fn make_structure;
    fv_structure_modes_fn structure_modes;
    void *structure_ctx;
    /* Used by a deformed (not matched) analysis when given; NULL = solve. */
    const fv_flutter_equilibrium *equilibrium;
    /* Called once per speed of the sweep, after the speed's roots are
     * found, in addition to the progress line (also with quiet):
     * index 0..n_speeds-1, the speed [m/s], damping g and frequency omega
     * [rad/s] of every branch (n_modes values each, valid only during the
     * call). The library's fv_flutter_progress_fn (flexvlm/flutter.h);
     * e.g. to publish the sweep on the live monitor. NULL = none. */
    fv_flutter_progress_fn progress;
    void *progress_ctx;
} fv_flutter_analysis_opts;

/* deformed / matched override the case's flags (compare runs both). Errors
 * of the input name the key (FV_ERR_INVALID), others the failing step. */
int fv_flutter_analysis_run(const fv_case *c, const fv_mesh *m, int deformed, int matched, const fv_flutter_analysis_opts *o,
                       fv_flutter_analysis *out, fv_error *err);
void fv_flutter_analysis_free(fv_flutter_analysis *f);
/* The analyses the case's flutter object asks for: the main one
 * (undeformed, deformed or matched per the case's flags) and, with compare
 * on a deformed or matched case, the undeformed one in *und (*have_und set).
 * o->label is chosen here ("deformed ", "undeformed "). */
int fv_flutter_analysis_case_run(const fv_case *c, const fv_mesh *m, const fv_flutter_analysis_opts *o, fv_flutter_analysis *main_run,
                            fv_flutter_analysis *und, int *have_und, fv_error *err);
/* Reference semichord of the case (flutter.semichord or reference.chord / 2). */
double fv_flutter_semichord(const fv_case *c);

#ifdef __cplusplus
}
#endif

#endif
