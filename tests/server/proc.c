/* Process helpers of the server integration tests (see proc.h). */
#include "proc.h"
#include "fvtest.h"
#include "flexvlm/clock.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

int fvp_spawn(fvp_child *c, char *const argv[], int capture)
{
    memset(c, 0, sizeof *c);
    c->out_fd = -1;
    int fds[2] = { -1, -1 };
    if (capture && pipe(fds) != 0)
        return 0;
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0)
        return 0;
    if (pid == 0) {
        if (capture) {
            dup2(fds[1], 1);
            close(fds[0]);
            close(fds[1]);
        }
        execv(argv[0], argv);
        fprintf(stderr, "exec %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    if (capture) {
        close(fds[1]);
        c->out_fd = fds[0];
    }
    c->pid = pid;
    return 1;
}

int fvp_read_line(fvp_child *c, char *line, int n, double timeout)
{
    double deadline = fv_monotonic_seconds() + timeout;
    for (;;) {
        char *nl = memchr(c->buf, '\n', (size_t)c->len);
        if (nl) {
            int k = (int)(nl - c->buf);
            snprintf(line, (size_t)n, "%.*s", k, c->buf);
            memmove(c->buf, nl + 1, (size_t)(c->len - k - 1));
            c->len -= k + 1;
            return 1;
        }
        double left = deadline - fv_monotonic_seconds();
        if (left <= 0 || c->out_fd < 0 || c->len >= (int)sizeof c->buf - 1)
            return 0;
        struct pollfd p = { c->out_fd, POLLIN, 0 };
        if (poll(&p, 1, (int)(left * 1000) + 1) <= 0)
            continue;
        ssize_t got = read(c->out_fd, c->buf + c->len, sizeof c->buf - 1 - (size_t)c->len);
        if (got <= 0)
            return 0;
        c->len += (int)got;
    }
}

int fvp_wait(fvp_child *c, double timeout)
{
    double deadline = fv_monotonic_seconds() + timeout;
    int st = 0;
    for (;;) {
        pid_t r = waitpid(c->pid, &st, WNOHANG);
        if (r == c->pid)
            break;
        if (fv_monotonic_seconds() > deadline) {
            kill(c->pid, SIGKILL);
            waitpid(c->pid, &st, 0);
            if (c->out_fd >= 0)
                close(c->out_fd);
            c->out_fd = -1;
            return -1;
        }
        struct timespec ts = { 0, 10000000 };
        nanosleep(&ts, NULL);
    }
    if (c->out_fd >= 0)
        close(c->out_fd);
    c->out_fd = -1;
    if (WIFEXITED(st))
        return WEXITSTATUS(st);
    return 128 + WTERMSIG(st);
}

void fvp_signal(fvp_child *c, int sig)
{
    if (c->pid > 0)
        kill(c->pid, sig);
}

void fvp_test_env(int domain_id)
{
    char d[16];
    snprintf(d, sizeof d, "%d", domain_id);
    setenv("FLEXVLM_DOMAIN_ID", d, 1);
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    /* Own service partition as well: the same test run from another build
     * tree at the same time (same domain) must not meet this one. */
    char svc[64];
    snprintf(svc, sizeof svc, "flexvlm.test.%ld", (long)getpid());
    setenv("FLEXVLM_SERVICE", svc, 1);
    if (!getenv("CYCLONEDDS_URI")) {
        fprintf(stderr, "CYCLONEDDS_URI is not set: refusing to run DDS processes\n");
        exit(1);
    }
}

const char *fvp_server_exe(void) { return FVS_SERVER_EXE; }
const char *fvp_client_exe(void) { return FVS_CLIENT_EXE; }

const char *fvp_example(const char *name, char *buf, int n)
{
    char rel[256];
    snprintf(rel, sizeof rel, "examples/%s", name);
    return fvt_source_path(rel, buf, (size_t)n);
}

void fvp_single_blas_thread(char **argv)
{
    const char *bt = getenv("OPENBLAS_NUM_THREADS");
    if (bt && strcmp(bt, "1") == 0)
        return;
    setenv("OPENBLAS_NUM_THREADS", "1", 1);
    execv("/proc/self/exe", argv);
    perror("re-exec");
    exit(1);
}

char *fvp_load_example(const char *name, fv_case *c, fv_mesh *m)
{
    char path[1024];
    fvp_example(name, path, sizeof path);
    fv_case_init(c);
    memset(m, 0, sizeof *m);
    char *json = fvt_read_file(path);
    if (!json) {
        fprintf(stderr, "%s: cannot read\n", path);
        return NULL;
    }
    fv_error err;
    if (fv_case_parse_json(json, c, &err) || fv_mesh_build(c, m, &err)) {
        fprintf(stderr, "%s: cannot load: %s\n", path, err.msg);
        free(json);
        return NULL;
    }
    return json;
}
