/* The flexvlm-ccx program: CalculiX as a structural client of flexvlm-server.
 * Split into the command line (ccx_main.c) and the run itself
 * (ccx_client_run.c) so the run reads as one sequence: load the case, build
 * the shell model, connect, open the case on the server, couple, report. */
#ifndef FLEXVLM_CCX_CLIENT_H
#define FLEXVLM_CCX_CLIENT_H

typedef struct {
    const char *case_path, *json_path, *out_dir;
    const char *ccx;            /* ccx program (default "ccx" from PATH) */
    const char *work_dir;       /* parent of the ccx job directories */
    const char *name;           /* client name shown by the server and monitor */
    const char *acceleration;   /* override of coupling.acceleration, NULL = the case's */
    double relaxation;          /* > 0 overrides */
    double tolerance;           /* > 0 overrides */
    int increments, max_iterations;   /* > 0 override */
    double ccx_timeout;         /* s per ccx run, > 0 overrides */
    double call_timeout;        /* s per server request, > 0 overrides */
    double connect_timeout;     /* s to find the server, > 0 overrides */
    int domain_id;              /* -1 = FLEXVLM_DOMAIN_ID or the DDS default */
    int keep_jobs, quiet;
} fvccx_client_args;

/* Exit status: 0 converged, 1 failed (message on stderr). */
int fvccx_client_run(const fvccx_client_args *a);

#endif
