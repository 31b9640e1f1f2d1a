/* Child process helpers of the security tests (see secproc.h). */
#include "secproc.h"
#include "flexvlm/clock.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static void sleep_ms(int ms)
{
    struct timespec ts = { ms / 1000, (long)(ms % 1000) * 1000000L };
    nanosleep(&ts, NULL);
}

pid_t sp_spawn_env(const char *config, const char *out_path, char *const argv[], char *const extra_env[])
{
    fflush(NULL);
    pid_t pid = fork();
    if (pid != 0)
        return pid;
    int fd = open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
    }
    if (config) {
        char uri[4096];
        snprintf(uri, sizeof uri, "file://%s", config);
        setenv("CYCLONEDDS_URI", uri, 1);
    }
    for (int i = 0; extra_env && extra_env[i]; i++) {
        char kv[4096];
        snprintf(kv, sizeof kv, "%s", extra_env[i]);
        char *eq = strchr(kv, '=');
        if (eq) {
            *eq = '\0';
            setenv(kv, eq + 1, 1);
        }
    }
    execv(argv[0], argv);
    fprintf(stderr, "exec %s: %s\n", argv[0], strerror(errno));
    _exit(127);
}

pid_t sp_spawn(const char *config, const char *out_path, char *const argv[])
{
    return sp_spawn_env(config, out_path, argv, NULL);
}

int sp_wait(pid_t pid, double timeout_s)
{
    if (pid <= 0)
        return -1;
    double t0 = fv_monotonic_seconds();
    for (;;) {
        int st;
        pid_t r = waitpid(pid, &st, WNOHANG);
        if (r == pid)
            return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        if (r < 0)
            return -1;
        if (fv_monotonic_seconds() - t0 > timeout_s) {
            kill(pid, SIGKILL);
            waitpid(pid, &st, 0);
            return -2;
        }
        sleep_ms(10);
    }
}

int sp_stop(pid_t pid, double timeout_s)
{
    if (pid <= 0)
        return -1;
    kill(pid, SIGTERM);
    return sp_wait(pid, timeout_s);
}

int sp_run(const char *config, const char *out_path, char *const argv[], double timeout_s)
{
    return sp_wait(sp_spawn(config, out_path, argv), timeout_s);
}

static int find_line(const char *path, const char *key, char *rest, size_t n)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char line[1024];
    size_t k = strlen(key);
    int found = 0;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, key, k) == 0 && (line[k] == ' ' || line[k] == '\n' || line[k] == '\0')) {
            const char *p = line + k;
            while (*p == ' ')
                p++;
            snprintf(rest, n, "%s", p);
            rest[strcspn(rest, "\n")] = '\0';
            found = 1;
            break;
        }
    }
    fclose(f);
    return found;
}

double sp_value(const char *path, const char *key)
{
    char rest[1024];
    if (!find_line(path, key, rest, sizeof rest))
        return NAN;
    char *end;
    double v = strtod(rest, &end);
    return end == rest ? NAN : v;
}

const char *sp_word(const char *path, const char *key, char *buf, size_t n)
{
    char rest[1024];
    if (!find_line(path, key, rest, sizeof rest))
        return NULL;
    rest[strcspn(rest, " ")] = '\0';
    snprintf(buf, n, "%s", rest);
    return buf;
}

int sp_wait_for_line(const char *path, const char *key, double timeout_s)
{
    double t0 = fv_monotonic_seconds();
    char rest[1024];
    while (fv_monotonic_seconds() - t0 < timeout_s) {
        if (find_line(path, key, rest, sizeof rest))
            return 1;
        sleep_ms(20);
    }
    return 0;
}

int sp_read_file(const char *path, char *buf, size_t n)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    size_t r = fread(buf, 1, n - 1, f);
    fclose(f);
    buf[r] = '\0';
    while (r > 0 && (buf[r - 1] == '\n' || buf[r - 1] == '\r'))
        buf[--r] = '\0';
    return 0;
}

const char *sp_source_dir(void)
{
    const char *src = getenv("FLEXVLM_SOURCE_DIR");
#ifdef FV_SOURCE_DIR
    if (!src || !*src)
        src = FV_SOURCE_DIR;
#endif
    return src && *src ? src : ".";
}

int sp_make_pki(const char *dir, char *const clients[])
{
    const char *src = sp_source_dir();
    char script[4096], log[4096];
    snprintf(script, sizeof script, "%s/deploy/security/make-test-pki.sh", src);
    snprintf(log, sizeof log, "%s.log", dir);
    char *argv[16] = { "/bin/bash", script, (char *)dir };
    int argc = 3;
    for (int i = 0; clients && clients[i] && argc < 15; i++)
        argv[argc++] = clients[i];
    argv[argc] = NULL;
    int rc = sp_run(NULL, log, argv, 60.0);
    if (rc == 3) {
        char msg[1024];
        if (sp_read_file(log, msg, sizeof msg) == 0)
            fprintf(stderr, "%s\n", msg);
        return 77;
    }
    if (rc != 0) {
        char msg[2048];
        fprintf(stderr, "make-test-pki.sh failed (%d)\n", rc);
        if (sp_read_file(log, msg, sizeof msg) == 0)
            fprintf(stderr, "%s\n", msg);
    }
    return rc;
}

int sp_mkdirs(const char *dir)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char *p = buf + 1; *p; p++) {
        if (*p == '/') {
            *p = '\0';
            mkdir(buf, 0755);
            *p = '/';
        }
    }
    return mkdir(buf, 0755) == 0 || errno == EEXIST ? 0 : -1;
}

int sp_wait_for_text(const char *path, const char *needle, double timeout_s)
{
    double t0 = fv_monotonic_seconds();
    do {
        FILE *f = fopen(path, "r");
        if (f) {
            char line[4096];
            int found = 0;
            while (!found && fgets(line, sizeof line, f))
                found = strstr(line, needle) != NULL;
            fclose(f);
            if (found)
                return 1;
        }
        sleep_ms(20);
    } while (fv_monotonic_seconds() - t0 < timeout_s);
    return 0;
}

void sp_dump_dir(const char *dir, const char *suffix)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    size_t ls = strlen(suffix);
    while ((e = readdir(d)) != NULL) {
        size_t ln = strlen(e->d_name);
        if (ln < ls || strcmp(e->d_name + ln - ls, suffix) != 0)
            continue;
        char p[4096], line[2048];
        snprintf(p, sizeof p, "%.2000s/%.1000s", dir, e->d_name);
        FILE *f = fopen(p, "r");
        if (!f)
            continue;
        fprintf(stderr, "---- %s\n", e->d_name);
        while (fgets(line, sizeof line, f))
            if (!strstr(line, "fsm:") && !strstr(line, "(code:") && !strstr(line, "dq.builtin"))
                fputs(line, stderr);
        fclose(f);
    }
    closedir(d);
}
