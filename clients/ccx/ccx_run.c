/* Runs ccx as a child process. fork/exec rather than system() so that the
 * program path, the environment (OMP_NUM_THREADS) and the working directory
 * are exact and no shell interprets anything; the child gets its own process
 * group so that a timeout kills ccx and anything it started. stdout goes to
 * a file in the job directory instead of a pipe: nothing to drain while
 * waiting, and the log stays for a kept job. Success needs both exit status
 * 0 and "Job finished" in the log (ccx can exit 0 after an error it only
 * printed, and a killed run prints no "Job finished": either alone is a
 * failure sign). The environment is built before fork(): the DDS client is
 * multi-threaded, and only async-signal-safe calls are allowed in the child. */
#include "fvccx.h"
#include "flexvlm/clock.h"

#include <errno.h>
#include <limits.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

/* environ without OMP_NUM_THREADS / CCX_NPROC_*, plus our own values. */
static char **child_environment(const char *omp, const char *nproc)
{
    size_t n = 0;
    while (environ && environ[n])
        n++;
    char **envp = malloc((n + 3) * sizeof *envp);
    if (!envp)
        return NULL;
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (strncmp(environ[i], "OMP_NUM_THREADS=", 16) && strncmp(environ[i], "CCX_NPROC_EQUATION_SOLVER=", 26))
            envp[k++] = environ[i];
    envp[k++] = (char *)omp;
    envp[k++] = (char *)nproc;
    envp[k] = NULL;
    return envp;
}

static int is_executable_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode) && access(path, X_OK) == 0;
}

int fvccx_find_program(const char *ccx_path, char *resolved, size_t n, fv_error *err)
{
    if (!ccx_path || !*ccx_path)
        ccx_path = "ccx";
    if (strchr(ccx_path, '/')) {
        if (!is_executable_file(ccx_path))
            return fv_fail(err, FV_ERR_EXTERNAL, "ccx not found: %s is not an executable file", ccx_path);
        if (strlen(ccx_path) >= n)
            return fv_fail(err, FV_ERR_INVALID, "calculix.ccx_path: too long");
        strcpy(resolved, ccx_path);
        return FV_OK;
    }
    const char *path = getenv("PATH");
    if (!path || !*path)
        path = "/usr/local/bin:/usr/bin:/bin";
    const char *p = path;
    while (*p) {
        const char *colon = strchr(p, ':');
        size_t len = colon ? (size_t)(colon - p) : strlen(p);
        int w = len ? snprintf(resolved, n, "%.*s/%s", (int)len, p, ccx_path) : snprintf(resolved, n, "./%s", ccx_path);
        if (w > 0 && (size_t)w < n && is_executable_file(resolved))
            return FV_OK;
        if (!colon)
            break;
        p = colon + 1;
    }
    return fv_fail(err, FV_ERR_EXTERNAL,
                   "ccx not found: no executable '%s' in PATH (install calculix-ccx or set the ccx path)", ccx_path);
}

/* Child side: never returns. Only async-signal-safe calls after fork. */
static void exec_child(const char *prog, const char *dir, const char *job, const char *log, char **envp)
{
    setpgid(0, 0);
    if (chdir(dir) != 0)
        _exit(126);
    int in = open("/dev/null", O_RDONLY);
    int out = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0)
        _exit(126);
    dup2(in, 0);
    dup2(out, 1);
    dup2(out, 2);
    close(in);
    close(out);
    char *argv[] = {(char *)"ccx", (char *)"-i", (char *)job, NULL};
    execve(prog, argv, envp);
    _exit(127);
}

/* Last non-empty line of the log, for the error message. */
static void last_line(const char *text, char *buf, size_t n)
{
    buf[0] = '\0';
    if (!text)
        return;
    size_t len = strlen(text);
    while (len > 0 && (text[len - 1] == '\n' || text[len - 1] == '\r' || text[len - 1] == ' '))
        len--;
    size_t start = len;
    while (start > 0 && text[start - 1] != '\n')
        start--;
    size_t k = len - start;
    if (k >= n)
        k = n - 1;
    memcpy(buf, text + start, k);
    buf[k] = '\0';
}

/* path made absolute against the working directory (not resolved). */
static int absolute(const char *path, char *out, size_t n)
{
    char cwd[PATH_MAX];
    if (path[0] == '/')
        return snprintf(out, n, "%s", path) >= (int)n;
    return !getcwd(cwd, sizeof cwd) || snprintf(out, n, "%s/%s", cwd, path) >= (int)n;
}

int fvccx_run(const char *ccx_path, const char *dir, const char *job, double timeout_s, int threads,
              fvccx_run_info *info, fv_error *err)
{
    fvccx_run_info local;
    if (!info)
        info = &local;
    memset(info, 0, sizeof *info);
    info->exit_status = -1;
    if (!dir || !job || !*job)
        return fv_fail(err, FV_ERR_INVALID, "calculix run: job directory and name are required");
    if (!(timeout_s > 0.0))
        return fv_fail(err, FV_ERR_INVALID, "calculix.timeout: must be > 0 s (got %g)", timeout_s);
    if (threads < 1)
        threads = 1;

    /* The child changes into the job directory before it opens the log and
     * execs ccx: both paths must not depend on our working directory. */
    char found[4096], prog[PATH_MAX], absdir[PATH_MAX];
    int rc = fvccx_find_program(ccx_path, found, sizeof found, err);
    if (rc)
        return rc;
    if (absolute(found, prog, sizeof prog) || absolute(dir, absdir, sizeof absdir))
        return fv_fail(err, FV_ERR_IO, "calculix run: cannot make %s and %s absolute paths", found, dir);
    dir = absdir;
    char log[PATH_MAX + 16], omp[48], nproc[64];
    if (snprintf(log, sizeof log, "%s/ccx.log", dir) >= (int)sizeof log)
        return fv_fail(err, FV_ERR_INVALID, "calculix run: job directory path too long");
    snprintf(omp, sizeof omp, "OMP_NUM_THREADS=%d", threads);
    snprintf(nproc, sizeof nproc, "CCX_NPROC_EQUATION_SOLVER=%d", threads);
    char **envp = child_environment(omp, nproc);
    if (!envp)
        return fv_fail(err, FV_ERR_NOMEM, "calculix run: environment");

    double t0 = fv_monotonic_seconds();
    pid_t pid = fork();
    if (pid < 0) {
        int e = errno;
        free(envp);
        return fv_fail(err, FV_ERR_EXTERNAL, "calculix run: fork failed: %s", strerror(e));
    }
    if (pid == 0)
        exec_child(prog, dir, job, log, envp);
    free(envp);
    setpgid(pid, pid); /* both sides, so the group exists before any kill */

    int status = 0;
    for (;;) {
        pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid)
            break;
        if (w < 0 && errno != EINTR) {
            int e = errno;
            kill(-pid, SIGKILL); /* never leave a ccx running behind us */
            return fv_fail(err, FV_ERR_EXTERNAL, "calculix run: waitpid failed: %s", strerror(e));
        }
        if (fv_monotonic_seconds() - t0 > timeout_s) {
            kill(-pid, SIGKILL);
            kill(pid, SIGKILL);
            while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            info->timed_out = 1;
            break;
        }
        struct timespec nap = {0, 2000000}; /* 2 ms: runs take 0.1 s and more */
        nanosleep(&nap, NULL);
    }
    info->seconds = fv_monotonic_seconds() - t0;
    if (WIFEXITED(status))
        info->exit_status = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
        info->term_signal = WTERMSIG(status);

    char *text = NULL;
    fv_error ignore;
    if (fvccx_read_file(log, &text, &ignore) == FV_OK)
        info->finished = strstr(text, "Job finished") != NULL;
    char tail[200];
    last_line(text, tail, sizeof tail);
    free(text);

    if (info->timed_out)
        return fv_fail(err, FV_ERR_EXTERNAL, "ccx timed out after %.1f s in %s (killed)", timeout_s, dir);
    if (info->term_signal)
        return fv_fail(err, FV_ERR_EXTERNAL, "ccx killed by signal %d in %s; last output: %s", info->term_signal,
                       dir, tail);
    if (info->exit_status == 127)
        return fv_fail(err, FV_ERR_EXTERNAL, "ccx not found: could not execute %s", prog);
    if (info->exit_status != 0)
        return fv_fail(err, FV_ERR_EXTERNAL, "ccx failed with exit status %d in %s; last output: %s",
                       info->exit_status, dir, tail);
    if (!info->finished)
        return fv_fail(err, FV_ERR_EXTERNAL, "ccx did not report \"Job finished\" in %s; last output: %s", dir,
                       tail);
    return FV_OK;
}
