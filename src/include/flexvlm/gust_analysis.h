/* The analysis behind `flexvlm gust` and the structural clients' --gust (docs/GUST.md): the beam structure of
 * the case (the caller's, through flexvlm/analysis_structure.h), its static
 * equilibrium in the case's flow when deformed (fv_coupled_run, as `flexvlm
 * coupled`), the modes about that state, the gust table (strip or doublet
 * lattice) on the analysed lattice, the consistent-mass inertia of the force
 * summation, and the discrete and continuous gust responses. */
#ifndef FLEXVLM_GUST_ANALYSIS_H
#define FLEXVLM_GUST_ANALYSIS_H

#include "flexvlm.h"
#include "gust.h"
#include "analysis_structure.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The four quantities every gust result reports, in this order. */
enum { FV_GQ_SHEAR = 0, FV_GQ_BENDING, FV_GQ_TORQUE, FV_GQ_TIP, FV_GQ_N };
extern const char *const fv_gust_quantity_key[FV_GQ_N]; /* "root_shear", ... */

typedef struct {
    double H, U_ds;             /* gradient [m], design velocity at H [m/s EAS] */
    double U_tas;               /* the amplitude analysed [m/s TAS] */
    double max[FV_GQ_N], min[FV_GQ_N];   /* incremental, over the time history (positive gust) */
    double *y;                  /* n_write x FV_GQ_N incremental time history (positive gust), owned */
    double *w;                  /* n_write gust velocity at x_ref [m/s] */
    double *station_max, *station_min;   /* 3 (nb + 1): incremental shear, bending, torque per station */
} fv_gust_analysis_one;

typedef struct {
    int deformed;
    double seconds, seconds_setup, seconds_table, seconds_discrete, seconds_continuous;
    double speed, density, q, b_ref, x_ref;
    int n_modes;
    double *freq_hz;            /* n_modes natural frequencies [Hz], owned */
    int n, n_write, n_k;        /* time grid samples, samples written, table size */
    double dt, d_omega;
    int n_panels, nb;
    /* static 1 g state: root quantities and per station (3 (nb + 1): shear, bending, torque), body axes */
    double stat[FV_GQ_N];
    double *station_static;
    double *station_y;          /* nb + 1 stations' y [m] */
    int n_gusts;
    fv_gust_analysis_one *gust;      /* one per gradient (positive; the negative is its mirror) */
    int has_continuous;
    double A_bar[FV_GQ_N], N0[FV_GQ_N];
} fv_gust_analysis;

typedef struct {
    int quiet;                  /* no progress lines */
    const char *label;          /* progress prefix ("deformed ", "undeformed ") */
    /* Where the progress lines go; NULL = nowhere. */
    fv_line_fn say;
    void *say_ctx;
    /* Where the aerodynamics come from: NULL = in process (fv_solver for the
     * static equilibrium, fv_gust_strip_aero / fv_gust_dlm_aero for the
     * table); a structural client gives the server's (fvc_aero_eval-like
     * loads, fvc_gust_eval), which computes them with the same functions. */
    fv_aero_fn aero_fn;
    void *aero_ctx;
    fv_gust_aero_fn table_fn;
    void *table_ctx;
    /* The structure and its modes (NULL = the beam, fv_analysis_beam_make /
     * fv_analysis_beam_modes; the force summation needs the beam anyway). */
    fv_structure_make_fn make_structure;
    fv_structure_modes_fn structure_modes;
    void *structure_ctx;
    /* Progress (may be NULL), the flutter sweeps' callback: step 0 the
     * table done, then one per discrete gradient, then the turbulence;
     * n_steps in all (fv_gust_analysis_n_steps); speed the flight speed, omega
     * the modes' natural frequencies [rad/s], damping their structural
     * damping g. A monitor shows it as a "gust-..." run (docs/GUST.md). */
    fv_flutter_progress_fn progress;
    void *progress_ctx;
} fv_gust_analysis_opts;

/* Steps of a gust analysis's progress: the table, the gradients, the turbulence. */
int fv_gust_analysis_n_steps(const fv_case *c);

/* One analysis, deformed (about the equilibrium) or not. Errors of the
 * input are FV_ERR_INVALID naming the key. */
int fv_gust_analysis_run(const fv_case *c, const fv_mesh *m, int deformed, const fv_gust_analysis_opts *o, fv_gust_analysis *out,
                    fv_error *err);
void fv_gust_analysis_free(fv_gust_analysis *g);
/* U_ds at gradient H of the case's gust.discrete [m/s EAS]. */
double fv_gust_u_ds(const fv_case *c, double H);

#ifdef __cplusplus
}
#endif

#endif
