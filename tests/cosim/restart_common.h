/* What the two restart tests of the client link (test_cosim_gaf_restart,
 * test_cosim_gust_restart) share: the Goland wing with its beam modes, a
 * link to a test server, and the server killed and started again at once
 * or after a delay. Only the table each asks for and compares differs. */
#ifndef FV_COSIM_RESTART_COMMON_H
#define FV_COSIM_RESTART_COMMON_H

#include "cosim_link.h"
#include "driver.h"

typedef struct {
    fv_case c;
    fv_mesh m;
    char *json;
    fv_structure_solver st;
    fv_modes md;
} rs_wing;

/* The test's start (single-threaded BLAS, the environment of DDS domain
 * domain) and examples/goland.json, its mesh and n_modes beam modes into
 * w; 0 if it could not be read (w is then freed). */
int rs_start(char **argv, int domain, rs_wing *w, int n_modes);
void rs_wing_free(rs_wing *w);
/* A link (not yet opened) of client name to the case of w, as program. */
void rs_link_init(fvcosim_link *l, const rs_wing *w, const char *name, const char *program);
/* The server (id) killed, then started again: after delay s by a shell, or
 * at once (delay 0) by the test driver, waiting until it answers. */
void rs_kill_restart(fvp_child *srv, const char *id, double delay);

#endif
