/* Load cases (docs/CASE_FORMAT.md, "load_cases"): a set of flight
 * conditions of one wing run in one command, each as the single case it
 * stands for, and the envelope of their root loads and tip deflections with
 * the critical case of every extreme. The ISA standard atmosphere turns an
 * altitude into density and speed of sound (src/core/atmosphere.c). */
#ifndef FLEXVLM_LOAD_CASES_H
#define FLEXVLM_LOAD_CASES_H

#include <stddef.h>

#include "case.h"
#include "mesh.h"
#include "results.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- ISA (ISO 2533 / ICAO) up to 20 km ------------------------------------ */
/* Troposphere: T = 288.15 K - 6.5 K/km h up to 11 km; isothermal 216.65 K
 * above to 20 km; p from hydrostatics with g0 = 9.80665 m/s^2,
 * R = 287.05287 J/(kg K); rho = p / (R T); a = sqrt(1.4 R T). Altitude is
 * geopotential [m]. */
#define FV_ISA_MIN_ALTITUDE (-2000.0)
#define FV_ISA_MAX_ALTITUDE 20000.0
typedef struct {
    double temperature;     /* K */
    double pressure;        /* Pa */
    double density;         /* kg/m^3 */
    double speed_of_sound;  /* m/s */
} fv_atmosphere;

/* FV_ERR_INVALID naming key ("load_cases[2].altitude") outside
 * [FV_ISA_MIN_ALTITUDE, FV_ISA_MAX_ALTITUDE] or not finite. */
int fv_isa(double altitude, const char *key, fv_atmosphere *out, fv_error *err);

/* ---- Names ----------------------------------------------------------------- */
/* The load case name made file-name safe: every character outside
 * [A-Za-z0-9._-] becomes '_' (out: at least FV_LOAD_CASE_NAME_LEN bytes). */
void fv_load_case_file_name(const char *name, char out[FV_LOAD_CASE_NAME_LEN]);
/* Name of the single case that load case k stands for: "<case>_<file name>";
 * its output files are named after it. */
int fv_load_case_case_name(const fv_case *c, int k, char *out, size_t n, fv_error *err);

/* Load case k as a case file of its own (malloc'ed JSON text): case_text
 * (the case file c was read from) with load_cases and trim removed, name =
 * fv_load_case_case_name, flow.speed/density/mach/alpha_deg and trim of the
 * load case (numbers with 17 digits: read back bit for bit). Running it is
 * running the load case: every program derives its load cases this way. */
int fv_load_case_json(const char *case_text, const fv_case *c, int k, char **out, fv_error *err);
/* Load case k as the case it stands for: fv_load_case_json read back with
 * fv_case_parse_json (ck: free with fv_case_free). text (may be NULL): that
 * JSON kept for the caller (malloc'ed), e.g. to send it to a server. On
 * failure ck and *text hold nothing. */
int fv_load_case_case(const char *case_text, const fv_case *c, int k, fv_case *ck, char **text, fv_error *err);

/* ---- Outcome and envelope -------------------------------------------------- */
enum { FV_ENV_ROOT_SHEAR = 0, FV_ENV_ROOT_BENDING, FV_ENV_ROOT_TORQUE, FV_ENV_TIP_DEFLECTION, FV_ENV_N };

typedef struct {
    char name[FV_LOAD_CASE_NAME_LEN];  /* the load case's */
    char case_name[128];               /* its single case: output files */
    int ok;                            /* computed (0: failed, values NaN) */
    double speed, density, mach, alpha_deg, nz, lift, CL;
    double alpha_rigid_deg;            /* coupled trimmed runs: rigid trim alpha, else NaN */
    int factorisations;                /* dgetrf calls its run made (rigid: 1 for the first of its
                                        * Mach number, 0 for the others), -1 not known */
    /* Root shear [N], root bending moment [N m], root torque [N m] (root
     * station, right semi-wing, body axes: fv_section_loads of the results;
     * coupled runs, fv_coupled_load_case_outcome, the totals with the
     * structure's own loads) and tip deflection dz [m]. */
    double value[FV_ENV_N];
} fv_load_case_outcome;

/* Sets the name, flow and NaN values (a case not yet computed). */
void fv_load_case_outcome_init(fv_load_case_outcome *o, const fv_case *c, int k, const char *case_name);
/* Fills o from the loads r on node set xyz (NULL = undeformed) of case ck
 * (the load case's single case) and its tip deflection; ok = 1. */
int fv_load_case_outcome_set(fv_load_case_outcome *o, const fv_case *ck, const fv_mesh *m, const double *xyz,
                             const fv_results *r, double tip_dz, fv_error *err);

typedef struct {
    int n_ok;                                    /* cases computed */
    double max[FV_ENV_N], min[FV_ENV_N];
    int max_case[FV_ENV_N], min_case[FV_ENV_N];  /* index of the critical case, -1 if none */
} fv_envelope;

/* Max and min of every quantity over the computed cases; a tie goes to the
 * first case. */
void fv_envelope_compute(const fv_load_case_outcome *o, int n, fv_envelope *env);
const char *fv_envelope_key(int q);   /* "root_shear", "root_bending", "root_torque", "tip_deflection" */
const char *fv_envelope_unit(int q);  /* "N", "N m", "N m", "m" */

/* ---- Files (src/io/load_cases_out.c, docs/FILES.md) ------------------------ */
/* One row per load case: name,case,ok,speed,density,mach,alpha_deg,
 * alpha_rigid_deg,nz,lift,CL,factorisations,root_shear,root_bending,
 * root_torque,tip_deflection. */
int fv_write_load_cases_csv(const char *path, const fv_load_case_outcome *o, int n, fv_error *err);
/* One row per quantity: quantity,unit,max,max_case,min,min_case. */
int fv_write_envelope_csv(const char *path, const fv_load_case_outcome *o, const fv_envelope *env,
                          fv_error *err);
/* Both as one JSON object (malloc'ed text): name, factorisations (the sum
 * over the load cases; omitted when one is not known), load_cases[],
 * envelope[]. */
int fv_load_cases_json(const char *case_name, const fv_load_case_outcome *o, int n, const fv_envelope *env,
                       char **out, fv_error *err);
/* Sum of the load cases' factorisations, -1 when one is not known. */
long fv_load_case_factorisations(const fv_load_case_outcome *o, int n);

#ifdef __cplusplus
}
#endif

#endif
