/* The in-process runs behind `flexvlm solve`, `flexvlm coupled` and
 * `flexvlm flutter`, as library calls: a case given as JSON text in, the
 * results (and the very JSON document the command writes with --json) out.
 * They make the same calls as the commands, in the same order, so their
 * numbers are the commands' to the last bit; language bindings (the Python
 * package, sdk/python) use them instead of re-assembling the runs.
 *
 * One flight point per call: a case with load_cases is refused
 * (FV_ERR_INVALID naming load_cases); run each load case as its own case.
 * Errors are fv_code values with an fv_error naming the field, as in the
 * rest of libflexvlm. Text out of these functions is freed with
 * fv_run_free. */
#ifndef FLEXVLM_RUN_H
#define FLEXVLM_RUN_H

#include "flexvlm/flexvlm.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A parsed and meshed case, with its solver made on the first solve. */
typedef struct fv_run_case fv_run_case;

/* What a binding needs to know about an open case (pointers borrowed from
 * the case, valid until fv_run_case_close). */
typedef struct {
    const char *name;
    int nb, npc, n_nodes, n_panels, n_strips, n_root, ea_row;
    const double *nodes;        /* 3 n_nodes undeformed coordinates */
    const int *root_nodes;      /* n_root clamped nodes */
    double s_ref, c_ref, b_ref;
    double speed, density, alpha_deg, mach;   /* the case's flow */
    int has_structure, has_flutter, n_load_cases;
} fv_run_case_info;

/* Parses case_json (fv_case_parse_json) and builds the mesh. */
int fv_run_case_open(const char *case_json, fv_run_case **out, fv_error *err);
void fv_run_case_close(fv_run_case *rc);
void fv_run_case_get_info(const fv_run_case *rc, fv_run_case_info *out);
/* Corner nodes of every panel, 4 n_panels: LE_A, TE_A, TE_B, LE_B (A
 * inboard; around the quad, the order of fvc_case_info.connectivity). */
int fv_run_case_connectivity(const fv_run_case *rc, int *out, int n_values, fv_error *err);

/* One aerodynamic solve as `flexvlm solve` makes it (trimmed when the case
 * asks for it) on node set xyz (n_values = 3 n_nodes; NULL/0 = undeformed).
 * res must be zeroed: it is allocated here (release with fv_results_free).
 * json, when not NULL, receives the document of `flexvlm solve --json`
 * (fv_results_json_mesh). Refuses a case with load_cases. */
int fv_run_solve(fv_run_case *rc, const double *xyz, int n_values, fv_results *res, char **json, fv_error *err);
/* The `flexvlm solve --json` document of results res obtained elsewhere (the
 * server) for this case on node set xyz (NULL/0 = undeformed). */
int fv_run_results_json(const fv_run_case *rc, const double *xyz, int n_values, const fv_results *res, char **json,
                        fv_error *err);

/* Q(k) of the case's lattice on node set xyz (NULL/0 = undeformed) for the
 * mode shapes modes (n_nodes = the mesh's), as an in-process flutter
 * analysis and flexvlm-server's GafRequest compute it: aero "strip"
 * (Theodorsen strips about the elastic-axis row, else
 * structure.axis_chord_fraction) or "dlm" (the doublet lattice, mirrored
 * about the root). gaf: allocated for modes->n_modes (fv_gaf_alloc) with
 * k[], b_ref and mach set; Q is filled. */
int fv_run_gaf(fv_run_case *rc, const char *aero, const double *xyz, int n_values, const fv_modes *modes, fv_gaf *gaf,
               fv_error *err);

/* `flexvlm solve CASE --json -`: *out_json the document. */
int fv_run_solve_json(const char *case_json, char **out_json, fv_error *err);
/* `flexvlm coupled CASE --json -`: the static aeroelastic run in process
 * (VLM + the case's structure: the beam, or CalculiX from PATH). A run that
 * fails after it started still gives its document (partial results, the
 * error under "error") in *out_json and returns the run's error code. */
int fv_run_coupled_json(const char *case_json, char **out_json, fv_error *err);
/* `flexvlm flutter CASE --json -`: the case's flutter analyses (its flutter
 * object), *out_json the results document. */
int fv_run_flutter_json(const char *case_json, char **out_json, fv_error *err);

/* Releases text returned by the functions above (NULL is fine). */
void fv_run_free(char *text);

#ifdef __cplusplus
}
#endif

#endif
