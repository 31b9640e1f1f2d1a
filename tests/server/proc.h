/* Child processes for the server integration tests: spawn with a pipe on
 * stdout, read lines with a timeout, wait with a timeout, kill. Every wait is
 * bounded so that a hung server or client fails the test instead of hanging
 * ctest. */
#ifndef FVS_TEST_PROC_H
#define FVS_TEST_PROC_H

#include <sys/types.h>

#include "flexvlm/flexvlm.h"

typedef struct {
    pid_t pid;
    int out_fd;        /* child's stdout (-1 if not captured) */
    char buf[4096];
    int len;
} fvp_child;

/* argv[0] is the executable path. capture: pipe the child's stdout. */
int fvp_spawn(fvp_child *c, char *const argv[], int capture);
/* Reads one line (without '\n') within timeout s; 1 on success. */
int fvp_read_line(fvp_child *c, char *line, int n, double timeout);
/* Waits up to timeout s; returns the exit status (0..255), 128+signal if
 * killed by a signal, or -1 on timeout (the child is then SIGKILLed). */
int fvp_wait(fvp_child *c, double timeout);
void fvp_signal(fvp_child *c, int sig);
/* Test environment: OpenBLAS single-threaded (bitwise-reproducible results in
 * every process), this test's DDS domain for every child. */
void fvp_test_env(int domain_id);
/* Path of the server / test client executables (compile-time). */
const char *fvp_server_exe(void);
const char *fvp_client_exe(void);
/* Source-tree path of a file under examples/. */
const char *fvp_example(const char *name, char *buf, int n);
/* OpenBLAS reads its thread count when the library loads, before main: a
 * test whose in-process reference must factorise exactly like the server's
 * single-threaded workers re-executes itself once with one thread. Returns
 * only when OPENBLAS_NUM_THREADS is already 1 (exits 1 if exec fails). */
void fvp_single_blas_thread(char **argv);
/* Reads examples/<name> into c and builds its mesh m; returns the case's
 * JSON text (the caller frees it; tests open the same case on a server), or
 * NULL after saying why (c and m are then safe to free). */
char *fvp_load_example(const char *name, fv_case *c, fv_mesh *m);

#endif
