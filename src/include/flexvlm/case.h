/* The case description: wing geometry, reference values, flow, solver options
 * and, for coupled runs, the structure and the coupling scheme. It is plain
 * data filled by the JSON reader (io) or by hand (tests); docs/CASE_FORMAT.md
 * documents every JSON key that maps onto these fields. */
#ifndef FLEXVLM_CASE_H
#define FLEXVLM_CASE_H

#include <stddef.h>

#include "error.h"
#include "mapping.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double root_le[3], root_te[3], tip_le[3], tip_te[3];
    int n_span;                 /* spanwise panels of this region */
    int has_elastic_axis;       /* elastic_axis given: a node row runs on it */
    double ea_root[3], ea_tip[3];
} fv_region;

typedef enum { FV_ROOT_GAP_NONE = 0, FV_ROOT_GAP_DUMMY, FV_ROOT_GAP_OFFSET } fv_root_gap;
typedef enum { FV_LOADS_TND6142 = 0, FV_LOADS_KJ } fv_loads_method;
typedef enum { FV_SPACING_UNIFORM = 0, FV_SPACING_COSINE } fv_spacing;
/* How a solve on changed nodes is done (docs/PERFORMANCE.md): automatic,
 * always a fresh LU factorisation, or GMRES preconditioned by the factors of
 * the last factorised geometry (refactorising only if it fails). */
#define FV_MAX_THREADS 256
typedef enum { FV_RESOLVE_AUTO = 0, FV_RESOLVE_REFACTOR, FV_RESOLVE_KRYLOV } fv_resolve_mode;
/* Their names in the case file (solver.resolve) and on command lines,
 * indexed by fv_resolve_mode, NULL-terminated. */
extern const char *const fv_resolve_names[];

typedef struct {
    double speed;      /* m/s, > 0 */
    double density;    /* kg/m^3, > 0 */
    double alpha_deg;  /* angle of attack */
    double beta_deg;   /* sideslip: must be 0 (the symmetric half-model cannot represent it) */
    double cd0;        /* parasite drag coefficient of the sections */
    double mach;       /* free-stream Mach number, [0, 1): Prandtl-Glauert (Goethert) similarity */
} fv_flow;

/* Trim: the angle of attack is found so that the lift of both semi-wings
 * equals nz * weight (FV_TRIM_NZ) or a given lift (FV_TRIM_LIFT). */
typedef enum { FV_TRIM_NONE = 0, FV_TRIM_NZ, FV_TRIM_LIFT } fv_trim_kind;

typedef struct {
    fv_trim_kind kind;
    double nz;             /* FV_TRIM_NZ: load factor (needs the case's weight) */
    double lift;           /* FV_TRIM_LIFT: target lift [N], both semi-wings */
    double alpha_max_deg;  /* |alpha| above this is "trim not reachable" (default 20) */
    double tolerance;      /* |lift - target| <= tolerance |target| (default 1e-9) */
    int max_iterations;    /* secant steps (default 30) */
} fv_trim;

/* One flight condition of a load-case set (docs/CASE_FORMAT.md,
 * "load_cases"): run as the case with this flow and trim. The reader
 * resolves an altitude into density (and Mach, when not given) through the
 * ISA (fv_isa), so density and mach always hold the values solved with. */
#define FV_LOAD_CASE_NAME_LEN 64
#define FV_CASE_MAX_LOAD_CASES 1000
typedef struct {
    char name[FV_LOAD_CASE_NAME_LEN]; /* unique; files use fv_load_case_file_name */
    double speed;          /* m/s */
    double density;        /* kg/m^3 (from the ISA when has_altitude) */
    int has_altitude;
    double altitude;       /* m, ISA geopotential altitude */
    int mach_given;        /* 0: 0 with density, speed / ISA speed of sound with altitude */
    double mach;
    int has_alpha;         /* alpha_deg given (with trim: the first guess) */
    double alpha_deg;
    fv_trim trim;          /* kind FV_TRIM_NONE: fixed alpha_deg */
} fv_load_case;

typedef struct {
    fv_loads_method loads;
    int tip_correction;          /* KGR tip/root correction (corraitip) */
    double geometry_tolerance;   /* max |dx| [m] treated as unchanged; 0 = bitwise */
    fv_spacing span_spacing;
    fv_resolve_mode resolve;     /* changed nodes: auto / refactor / krylov */
    int threads;                 /* threads of the O(N^2) sweeps, 0 = online cores (<= FV_MAX_THREADS) */
} fv_solver_options;

typedef enum { FV_STRUCT_NONE = 0, FV_STRUCT_BEAM, FV_STRUCT_CALCULIX } fv_struct_model;

/* Section properties of one wing region (beam or shell). */
typedef struct {
    double EA, GJ, EI_flap, EI_chord;  /* N, N m^2 */
    double mass_per_length;            /* kg/m */
    double mass_offset;                /* m, chordwise (aft +) from the elastic axis */
    double torsional_inertia;          /* kg m: mass moment of inertia per length about the
                                        * beam axis (includes mass_per_length mass_offset^2) */
    double flap_rotary_inertia;        /* kg m: about the chord axis through the mass centre */
    double chord_rotary_inertia;       /* kg m: about the section normal through the mass centre */
    double thickness, E, nu, density;  /* CalculiX shell: m, Pa, -, kg/m^3 */
} fv_section;

/* A concentrated mass rigidly attached to the nearest structural node. */
typedef struct {
    double position[3];  /* its centre of mass, undeformed [m] */
    double mass;         /* kg, >= 0 */
    double inertia[3];   /* Ixx, Iyy, Izz about its own centre, body = global axes [kg m^2] */
} fv_point_mass;

/* A dead force applied at a point rigidly attached to the nearest structural node. */
typedef struct {
    double position[3];  /* undeformed [m] */
    double force[3];     /* N, global axes, fixed direction */
} fv_point_load;

#define FV_CASE_PATH_LEN 1024
#define FV_CASE_NSET_LEN 81       /* CalculiX set names: up to 80 characters */

typedef struct {
    fv_struct_model model;
    int elements;                 /* beam: elements along the span (total) */
    double axis_chord_fraction;   /* beam axis, 0 = LE, 1 = TE, when no elastic axis */
    double gravity;               /* m/s^2 along -z, 0 = off */
    fv_section *sections;         /* one per region (n_regions), owned */
    int n_point_masses;
    fv_point_mass *point_masses;  /* owned, NULL when none */
    int n_point_loads;
    fv_point_load *point_loads;   /* owned, NULL when none; scaled with gravity by the ramp */
    /* CalculiX on the user's own model (docs/CALCULIX_CLIENT.md): input is
     * the .inp as the case spells it ("" = the plate built from the
     * lattice), relative to fv_case.base_dir; its nodes of wetted_nset carry
     * the aerodynamic forces and move the lattice through the mapping. */
    char input[FV_CASE_PATH_LEN];
    char wetted_nset[FV_CASE_NSET_LEN];
    fv_mapping_options mapping;   /* method, kernel, support_radius, max_distance from the case */
} fv_structure;

typedef enum { FV_ACCEL_CONSTANT = 0, FV_ACCEL_AITKEN, FV_ACCEL_IQN_ILS } fv_accel;

typedef struct {
    int increments;        /* dynamic-pressure ramp steps, >= 1 */
    int min_iterations;
    int max_iterations;
    double tolerance;      /* relative displacement residual */
    double abs_tolerance;  /* absolute displacement residual [m] */
    double relaxation;     /* constant factor / Aitken start value */
    fv_accel acceleration;
    int iqn_reuse;         /* IQN-ILS: increments whose columns are kept */
    double divergence_factor; /* residual growth that counts as divergence */
} fv_coupling;

/* The `flutter` object of a case (docs/FLUTTER.md): what the dynamic
 * stability analysis of `flexvlm flutter` runs. */
typedef enum { FV_FLUTTER_AERO_STRIP = 0, FV_FLUTTER_AERO_DLM } fv_flutter_aero;
#define FV_FLUTTER_MAX_K 200
typedef struct {
    fv_flutter_aero aero;
    int method;                  /* 0 p-k, 1 g-method (fv_flutter_method) */
    int modes;                   /* structural modes kept (default 8) */
    double v_min, v_max, v_step; /* m/s */
    double density;              /* kg/m^3, 0 = flow.density */
    int n_k;                     /* 0 = the default list */
    double k[FV_FLUTTER_MAX_K];  /* reduced frequencies, ascending */
    double structural_damping;   /* g */
    int deformed, compare, matched;
    double semichord;            /* reference semichord [m], 0 = reference.chord / 2 */
    double mach;                 /* Mach number of the doublet lattice, [0, 1) */
    int prestress;               /* 1 (default): modes from the tangent at the equilibrium;
                                  * 0: linear modes of the deformed shape (beam only) */
    double damping_threshold;    /* g of the flutter criterion, [0, 1]; 0 = the onset with structural_damping */
    double weak_hump_limit;      /* with threshold 0: closing humps peaking below this g are weak (default 1e-3) */
    double plot_damping[2];      /* V-g axis [low, high] of the figures; equal = automatic */
    double plot_frequency_hz[2]; /* V-f axis [low, high] Hz; equal = automatic */
} fv_flutter_case;

/* The `gust` object of a case (docs/GUST.md): what `flexvlm gust` runs.
 * Defaults are set by the reader when the object is present (has_gust). */
#define FV_GUST_MAX_GRADIENTS 64
typedef struct {
    fv_flutter_aero aero;        /* default dlm */
    double mach;                 /* doublet lattice Mach number, [0, 1) */
    int modes;                   /* structural modes kept (default 8) */
    double structural_damping;   /* g (default 0.02) */
    int deformed, compare;       /* about the static equilibrium (default 1); also undeformed (0) */
    double semichord;            /* reference semichord [m], 0 = reference.chord / 2 */
    int has_discrete;
    int n_gradients;             /* gust gradients H [m] */
    double gradients[FV_GUST_MAX_GRADIENTS];
    double U_ds;                 /* design gust velocity at H = 107 m [m/s EAS], 0 = U_ref F_g */
    double U_ref, F_g;           /* CS-25.341(a)(5) reference velocity [m/s EAS], alleviation factor */
    int both_signs;              /* positive and negative gusts (default 1) */
    int has_continuous;
    double U_sigma;              /* design RMS gust velocity [m/s TAS] */
    double scale_length;         /* von Karman scale [m] (default 762) */
    double f_max, df;            /* frequency grid overrides [Hz], 0 = automatic */
    int n_k;                     /* reduced frequencies of the table, 0 = automatic */
    double k[FV_FLUTTER_MAX_K];
} fv_gust_case;

typedef struct {
    char name[128];
    /* Folder of the case file, set by fv_case_load_file ("" from
     * fv_case_parse_json: the working directory); files the case names
     * (structure.input) are relative to it. */
    char base_dir[FV_CASE_PATH_LEN];
    int n_regions;
    fv_region *regions;          /* owned */
    int n_chord;
    fv_root_gap root_gap;
    double y_offset;             /* FV_ROOT_GAP_OFFSET: symmetry plane at y = y_offset */
    double s_ref, c_ref, b_ref;  /* full-span reference area, chord, span */
    fv_flow flow;
    double weight;               /* N; 0 = not given (nz reported as 0) */
    fv_trim trim;                /* kind FV_TRIM_NONE: fixed flow.alpha_deg */
    fv_solver_options solver;
    int has_structure;
    fv_structure structure;
    int has_coupling;
    fv_coupling coupling;
    int has_flutter;
    fv_flutter_case flutter;
    int n_load_cases;            /* 0 = the single flight point of flow/trim */
    fv_load_case *load_cases;    /* owned, NULL when none */
    int has_gust;
    fv_gust_case gust;
} fv_case;

/* Sizes above these are refused with FV_ERR_LIMIT (dense N x N system). */
#define FV_CASE_MAX_PANELS 100000
#define FV_CASE_MAX_REGIONS 1000
#define FV_CASE_MAX_POINTS 10000  /* point masses, point loads (each) */

/* Defaults for every optional field; regions NULL. */
void fv_case_init(fv_case *c);
/* Defaults of one region's section (all zero except nu = 0.3). */
void fv_section_defaults(fv_section *s);
/* Deep copy (regions, sections, point masses and loads, load cases duplicated). */
int fv_case_copy(fv_case *dst, const fv_case *src, fv_error *err);
void fv_case_free(fv_case *c);

/* Geometric and range checks shared by every producer of a case (JSON or
 * code): names the offending field, e.g. "wing.regions[1].n_span". */
int fv_case_validate(const fv_case *c, fv_error *err);

/* Flow checks shared by the case validation and every solve that takes a
 * flow of its own (src/core/flow_checks.c); key names the field in the
 * message, e.g. "flow.mach" or "load_cases[2].mach". */
#define FV_MACH_VALIDITY_LIMIT 0.8  /* Prandtl-Glauert similarity above this: warn */
int fv_check_mach(double mach, const char *key, fv_error *err);      /* finite, 0 <= M < 1 */
int fv_check_sideslip(double beta_deg, const char *key, fv_error *err); /* must be 0 */
/* Speed and density finite and > 0, and the dynamic pressure 0.5 rho V^2
 * they make inside [FV_Q_MIN, FV_Q_MAX] Pa: every pressure is a force / q
 * and every coefficient a load / q, so q must be an ordinary number well
 * clear of overflow and underflow (1e308 kg/m^3 or 1e-300 m/s are not
 * flows). The message names speed_key and density_key. */
#define FV_Q_MIN 1e-6
#define FV_Q_MAX 1e9
int fv_check_dynamic_pressure(double speed, double density, const char *speed_key, const char *density_key,
                              fv_error *err);
/* The one check of a whole flow, used by every boundary a flow crosses
 * (the case validation, fv_solver_solve, the server's loads admission):
 * speed and density by their dynamic pressure, alpha finite in (-90, 90),
 * no sideslip, a subsonic Mach number, cd0 finite and >= 0, in that order.
 * path prefixes every key of the message ("flow" gives "flow.speed",
 * "flow.mach", ...). */
int fv_flow_check(const fv_flow *f, const char *path, fv_error *err);
/* Above FV_MACH_VALIDITY_LIMIT: writes the warning the programs print
 * (key names the field) into buf and returns 1; else 0. */
int fv_mach_warning(double mach, const char *key, char *buf, size_t n);
/* Compressibility factor beta = sqrt(1 - M^2) of a checked Mach number. */
double fv_mach_beta(double mach);

/* JSON reader (src/io). Rejects unknown keys and wrong types, naming the key. */
int fv_case_parse_json(const char *text, fv_case *out, fv_error *err);
int fv_case_load_file(const char *path, fv_case *out, fv_error *err);
/* c->base_dir = the folder of case_path (what fv_case_load_file does), for
 * a case parsed from a file's text with fv_case_parse_json. */
int fv_case_set_base_dir(fv_case *c, const char *case_path, fv_error *err);

#ifdef __cplusplus
}
#endif

#endif
