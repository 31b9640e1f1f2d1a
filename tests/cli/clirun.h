/* Running a flexvlm program from a test: its exit status, standard output
 * and standard error captured into files of a scratch folder. */
#ifndef FV_TEST_CLIRUN_H
#define FV_TEST_CLIRUN_H

typedef struct {
    int rc;          /* exit status, -1 if it did not exit normally */
    char *out, *err; /* captured text (never NULL after clirun) */
} clirun_result;

/* Sets the scratch folder and the build folder (FLEXVLM_BINARY_DIR). */
int clirun_init(void);
const char *clirun_dir(void);
/* Path of a program below the build folder, e.g. "clients/cli/flexvlm". */
const char *clirun_program(const char *rel, char *buf, unsigned long n);
/* Runs "PROGRAM ARGS" through the shell (ARGS quoted by the caller);
 * stdin_from NULL = /dev/null. */
clirun_result clirun(const char *program, const char *args);
void clirun_free(clirun_result *r);
int clirun_contains(const char *text, const char *what);

#endif
