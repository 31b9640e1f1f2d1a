/* Child processes for the security tests: each one runs with its own
 * CYCLONEDDS_URI (its identity), its stdout goes to a file the test parses
 * afterwards, and every wait is bounded so that a hung participant fails the
 * test instead of hanging it. */
#ifndef SECPROC_H
#define SECPROC_H

#include <stddef.h>
#include <sys/types.h>

/* Starts argv[0] with CYCLONEDDS_URI=file://<config> (NULL: inherited) and
 * stdout+stderr to out_path. Returns the pid, or -1. */
pid_t sp_spawn(const char *config, const char *out_path, char *const argv[]);
/* Like sp_spawn with extra "NAME=VALUE" environment entries (NULL-terminated). */
pid_t sp_spawn_env(const char *config, const char *out_path, char *const argv[], char *const extra_env[]);
/* Waits at most timeout_s; on timeout kills the child (SIGKILL) and returns
 * -2. Otherwise returns the exit status, or 128+signal. */
int sp_wait(pid_t pid, double timeout_s);
/* Sends SIGTERM and waits up to timeout_s (then SIGKILL). */
int sp_stop(pid_t pid, double timeout_s);
/* Runs to completion (bounded). */
int sp_run(const char *config, const char *out_path, char *const argv[], double timeout_s);

/* In a file of "key value..." lines: the first value after "key " as a
 * number (NAN if absent), or as a word copied to buf (NULL if absent). */
double sp_value(const char *path, const char *key);
const char *sp_word(const char *path, const char *key, char *buf, size_t n);
/* Polls until a line starting with key appears, at most timeout_s. */
int sp_wait_for_line(const char *path, const char *key, double timeout_s);
/* Polls until some line contains needle, at most timeout_s. */
int sp_wait_for_text(const char *path, const char *needle, double timeout_s);
/* Prints every file of dir ending in suffix to stderr (diagnostics of a
 * failed test), without the security plugins' handshake chatter. */
void sp_dump_dir(const char *dir, const char *suffix);
/* mkdir -p (0755). */
int sp_mkdirs(const char *dir);
/* Reads a whole small file into buf (trailing newline stripped). */
int sp_read_file(const char *path, char *buf, size_t n);



/* FLEXVLM_SOURCE_DIR, else the source tree this was built from. */
const char *sp_source_dir(void);
/* Runs deploy/security/make-test-pki.sh into dir (extra args: client specs,
 * NULL-terminated). Returns 0 on success, 77 when the DDS Security plugins
 * are not installed (the caller skips visibly), another value on failure. */
int sp_make_pki(const char *dir, char *const clients[]);
#endif
