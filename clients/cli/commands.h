/* Sub-commands of the `flexvlm` command; each lives in its own cmd_*.c file
 * and returns the process exit status. */
#ifndef FLEXVLM_CLI_COMMANDS_H
#define FLEXVLM_CLI_COMMANDS_H

int cli_cmd_solve(int argc, char **argv);    /* flexvlm solve CASE.json ... */
int cli_cmd_bench(int argc, char **argv);    /* flexvlm bench [--panels N] [--json FILE] */
int cli_cmd_beam(int argc, char **argv);     /* flexvlm beam CASE.json --loads F [--json F] */
int cli_cmd_coupled(int argc, char **argv);  /* flexvlm coupled CASE.json [--json F] [--out DIR] */
int cli_cmd_flutter(int argc, char **argv);  /* flexvlm flutter CASE.json [--json F] [--out DIR] */
int cli_cmd_gust(int argc, char **argv);     /* flexvlm gust CASE.json [--json F|-] [--out DIR] */
/* flexvlm bench --dlm (bench_dlm.c): doublet-lattice Q(k) against zgetrf; threads < 1 = online cores */
int cli_bench_dlm(int n_panels, int threads, const char *json);
/* flexvlm bench --matched (bench_matched.c): matched-point flutter against the
 * deformed analysis; case_path NULL = the built-in Goland case */
int cli_bench_matched(const char *case_path, int exact, const char *json);

#endif
