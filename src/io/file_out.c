/* Output files (see flexvlm/io.h, "Output files"). Every file is written to
 * a temporary name beside its final one and renamed over it only when all
 * writes, the flush and the close succeeded, so a failed or interrupted run
 * never leaves a half-written file under the name a user or a script reads.
 * The temporary name carries the process id: two processes writing the same
 * output do not share a temporary. A path that exists and is not a regular
 * file (/dev/stdout, a pipe, a device) is written directly: renaming over it
 * would replace the device. */
#define _XOPEN_SOURCE 700 /* realpath */
#include "file_out.h"
#include "flexvlm/io.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int temp_name(const char *path, char *buf, size_t n, fv_error *err)
{
    if (!path || !*path)
        return fv_fail(err, FV_ERR_INVALID, "output file: empty path");
    if (snprintf(buf, n, "%s.tmp%ld", path, (long)getpid()) >= (int)n)
        return fv_fail(err, FV_ERR_LIMIT, "%.64s...: output path too long", path);
    return FV_OK;
}

static int is_special(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && !S_ISREG(st.st_mode);
}

int fv_output_open(const char *path, FILE **f, fv_error *err)
{
    char tmp[4200];
    int rc = temp_name(path, tmp, sizeof tmp, err);
    if (rc)
        return rc;
    *f = fopen(is_special(path) ? path : tmp, "w");
    if (!*f)
        return fv_fail(err, FV_ERR_IO, "%s: cannot create: %s", path, strerror(errno));
    return FV_OK;
}

int fv_output_close(FILE *f, const char *path, fv_error *err)
{
    char tmp[4200];
    int rc = temp_name(path, tmp, sizeof tmp, err);
    int bad = ferror(f) || fflush(f) != 0;
    int e = errno;
    if (fclose(f) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    if (rc)
        return rc;
    int direct = is_special(path);
    if (!bad && !direct && rename(tmp, path) != 0) {
        bad = 1;
        e = errno;
    }
    if (bad) {
        if (!direct)
            unlink(tmp);
        return fv_fail(err, FV_ERR_IO, "%s: write failed: %s%s", path, strerror(e ? e : EIO),
                       direct ? "" : " (nothing written)");
    }
    return FV_OK;
}

int fv_output_text(const char *path, const char *text, fv_error *err)
{
    if (path && !strcmp(path, "-")) {
        errno = 0;
        int bad = fputs(text, stdout) < 0 || fputc('\n', stdout) == EOF;
        bad = fflush(stdout) != 0 || ferror(stdout) || bad;
        return bad ? fv_fail(err, FV_ERR_IO, "standard output: write failed: %s", strerror(errno ? errno : EIO))
                   : FV_OK;
    }
    FILE *f;
    int rc = fv_output_open(path, &f, err);
    if (rc)
        return rc;
    fputs(text, f);
    fputc('\n', f);
    return fv_output_close(f, path, err);
}

static int same_file(const struct stat *a, const char *path)
{
    struct stat b;
    return path && stat(path, &b) == 0 && a->st_dev == b.st_dev && a->st_ino == b.st_ino;
}

/* Creates (and removes) the temporary the real write would create. */
static int probe_folder(const char *what, const char *path, fv_error *err)
{
    char tmp[4200];
    int rc = temp_name(path, tmp, sizeof tmp, err);
    if (rc)
        return rc;
    int fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0)
        return fv_fail(err, FV_ERR_IO, "%s %s: cannot be written: %s", what, path, strerror(errno));
    close(fd);
    unlink(tmp);
    return FV_OK;
}

/* fv_make_dirs with the option named. */
static int make_dirs(const char *what, const char *dir, fv_error *err)
{
    int rc = fv_make_dirs(dir, err);
    if (rc) {
        char msg[FV_ERROR_MSG_LEN];
        snprintf(msg, sizeof msg, "%s", err->msg);
        fv_fail(err, rc, "%s: %s", what, msg);
    }
    return rc;
}

int fv_output_check(const char *what, const char *path, const char *const *inputs, fv_error *err)
{
    if (!what)
        what = "output";
    if (!path || !*path)
        return fv_fail(err, FV_ERR_INVALID, "%s: empty path", what);
    if (!strcmp(path, "-"))
        return FV_OK;
    struct stat st;
    if (stat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode))
            return fv_fail(err, FV_ERR_INVALID, "%s %s: is a folder, not a file", what, path);
        for (int k = 0; inputs && inputs[k]; k++)
            if (same_file(&st, inputs[k]))
                return fv_fail(err, FV_ERR_INVALID, "%s %s: is the input %s (refusing to overwrite an input)", what,
                               path, inputs[k]);
        if (!S_ISREG(st.st_mode)) {
            if (access(path, W_OK) != 0)
                return fv_fail(err, FV_ERR_IO, "%s %s: cannot be written: %s", what, path, strerror(errno));
            return FV_OK;
        }
    }
    char dir[4096];
    if (snprintf(dir, sizeof dir, "%s", path) >= (int)sizeof dir)
        return fv_fail(err, FV_ERR_LIMIT, "%s %.64s...: path too long", what, path);
    char *slash = strrchr(dir, '/');
    if (slash && slash != dir) {
        *slash = '\0';
        int rc = make_dirs(what, dir, err);
        if (rc)
            return rc;
    }
    return probe_folder(what, path, err);
}

int fv_output_check_dir(const char *what, const char *dir, fv_error *err)
{
    int rc = make_dirs(what, dir, err);
    if (rc)
        return rc;
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return fv_fail(err, FV_ERR_INVALID, "%s %s: not a folder", what, dir);
    char probe[4200];
    snprintf(probe, sizeof probe, "%s/.flexvlm-probe", dir);
    return probe_folder(what, probe, err);
}

/* Caught, not ignored: a write beyond the limit then fails with EFBIG (the
 * kernel sends the signal and fails the write either way) and the caller's
 * error path removes its temporary; unlike SIG_IGN, a caught signal is reset
 * by exec, so a child program (ccx) keeps the default behaviour. */
static void on_file_size_limit(int sig) { (void)sig; }

int fv_output_catch_file_size_limit(fv_error *err)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_file_size_limit;
    sa.sa_flags = SA_RESTART;
    sigemptyset(&sa.sa_mask);
    if (sigaction(SIGXFSZ, &sa, NULL) != 0)
        return fv_fail(err, FV_ERR_IO, "SIGXFSZ: cannot set a handler: %s", strerror(errno));
    return FV_OK;
}

int fv_stdout_close(fv_error *err)
{
    /* fflush sees a full disk or /dev/full; fclose the error of the last
     * write of an unbuffered or pipe stream. Nothing may print to standard
     * output after this. */
    errno = 0;
    int bad = fflush(stdout) != 0;
    int e = errno;
    bad = ferror(stdout) || bad;
    if (!e)
        e = errno;
    /* EBADF from the close alone: standard output was closed and nothing
     * was written to it (a daemon started with >&-): nothing was lost. */
    if (fclose(stdout) != 0 && !bad && errno != EBADF) {
        bad = 1;
        e = errno;
    }
    if (bad)
        return fv_fail(err, FV_ERR_IO, "standard output: write failed: %s (the output is incomplete)",
                       strerror(e ? e : EIO));
    return FV_OK;
}

/* ---- The outputs of one run together (fv_output_plan) ------------------- */

void fv_output_plan_init(fv_output_plan *p) { memset(p, 0, sizeof *p); }

void fv_output_plan_free(fv_output_plan *p)
{
    for (int k = 0; k < p->n; k++) {
        free(p->items[k].what);
        free(p->items[k].path);
        free(p->items[k].suffix);
    }
    free(p->items);
    memset(p, 0, sizeof *p);
}

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static int plan_push(fv_output_plan *p, int kind, const char *what, const char *path, const char *suffix,
                     fv_error *err)
{
    if (!path)
        return FV_OK;
    if (p->n == p->cap) {
        int cap = p->cap ? 2 * p->cap : 16;
        fv_output_item *it = realloc(p->items, (size_t)cap * sizeof *it);
        if (!it)
            return fv_fail(err, FV_ERR_NOMEM, "outputs: %d files", cap);
        p->items = it;
        p->cap = cap;
    }
    fv_output_item *it = &p->items[p->n];
    it->kind = kind;
    it->what = dup_str(what ? what : "output");
    it->path = dup_str(path);
    it->suffix = suffix ? dup_str(suffix) : NULL;
    p->n++;
    if (!it->what || !it->path || (suffix && !it->suffix))
        return fv_fail(err, FV_ERR_NOMEM, "outputs: %s", path);
    return FV_OK;
}

int fv_output_plan_add(fv_output_plan *p, const char *what, const char *path, fv_error *err)
{
    return plan_push(p, 0, what, path, NULL, err);
}

int fv_output_plan_add_dir(fv_output_plan *p, const char *what, const char *dir, fv_error *err)
{
    return plan_push(p, 1, what, dir, NULL, err);
}

static int join3(char *buf, size_t n, const char *dir, const char *name, const char *suffix, fv_error *err)
{
    int len = snprintf(buf, n, "%s/%s%s", dir && dir[0] ? dir : ".", name, suffix);
    if (len < 0 || (size_t)len >= n)
        return fv_fail(err, FV_ERR_LIMIT, "output path too long: %s/%s%s", dir && dir[0] ? dir : ".", name,
                       suffix);
    return FV_OK;
}

int fv_output_plan_add_files(fv_output_plan *p, const char *what, const char *dir, const char *name,
                             const char *const *suffixes, fv_error *err)
{
    char path[4200];
    int rc = FV_OK;
    for (int k = 0; !rc && suffixes[k]; k++)
        if (!(rc = join3(path, sizeof path, dir, name, suffixes[k], err)))
            rc = plan_push(p, 0, what, path, NULL, err);
    return rc;
}

int fv_output_plan_add_series(fv_output_plan *p, const char *what, const char *dir, const char *prefix,
                              const char *suffix, fv_error *err)
{
    char path[4200];
    int rc = join3(path, sizeof path, dir, prefix, "", err);
    return rc ? rc : plan_push(p, 2, what, path, suffix, err);
}

/* One output as compared: its path with the folder resolved (the folders
 * exist once the outputs are checked) and its inode if it is a regular
 * file. Standard output ("-") is its own key. */
typedef struct {
    char *key;
    int has_inode;
    dev_t dev;
    ino_t ino;
} out_key;

static char *concat(const char *a, const char *b, const char *c)
{
    size_t n = strlen(a) + strlen(b) + strlen(c) + 1;
    char *s = malloc(n);
    if (s)
        snprintf(s, n, "%s%s%s", a, b, c);
    return s;
}

static int make_key(const fv_output_item *it, out_key *k)
{
    memset(k, 0, sizeof *k);
    if (!strcmp(it->path, "-"))
        return (k->key = concat("-", "", "")) != NULL;
    char *dir = concat(it->path, "", "");
    if (!dir)
        return 0;
    size_t len = strlen(dir);
    while (len > 1 && dir[len - 1] == '/') /* "out/" names the folder out */
        dir[--len] = '\0';
    char *slash = strrchr(dir, '/');
    const char *base = slash ? slash + 1 : dir;
    char *real;
    if (!strcmp(base, ".") || !strcmp(base, "..")) {
        /* "dir/." or "dir/..": the folder itself, resolved whole */
        real = realpath(dir, NULL);
        k->key = concat(real ? real : dir, "", "");
    } else {
        if (slash == dir)
            real = concat("", "", ""); /* a file in the root folder */
        else if (slash) {
            *slash = '\0';
            real = realpath(dir, NULL);
            *slash = '/';
        } else {
            real = realpath(".", NULL);
        }
        /* real NULL: the folder does not exist (not yet checked): as given */
        k->key = real ? concat(real, "/", base) : concat(it->path, "", "");
    }
    free(real);
    free(dir);
    struct stat st;
    if (it->kind != 2 && stat(it->path, &st) == 0 && (S_ISREG(st.st_mode) || S_ISDIR(st.st_mode))) {
        k->has_inode = 1;
        k->dev = st.st_dev;
        k->ino = st.st_ino;
    }
    return k->key != NULL;
}

/* Does file key f belong to the series DIR/PREFIX<n>SUFFIX, n digits and
 * '_' (a numbered series of numbered series: mode1_0003.vtp)? */
static int in_series(const char *f, const char *prefix, const char *suffix)
{
    size_t np = strlen(prefix), ns = strlen(suffix), nf = strlen(f);
    if (nf <= np + ns || strncmp(f, prefix, np) || strcmp(f + nf - ns, suffix))
        return 0;
    for (size_t k = np; k < nf - ns; k++)
        if ((f[k] < '0' || f[k] > '9') && f[k] != '_')
            return 0;
    return 1;
}

static int same_output(const fv_output_item *a, const out_key *ka, const fv_output_item *b, const out_key *kb)
{
    if (a->kind == 1 && b->kind == 1) /* two outputs may share a folder */
        return 0;
    if (a->kind == 2 && b->kind == 2)
        return !strcmp(ka->key, kb->key) && !strcmp(a->suffix, b->suffix);
    if (a->kind == 2)
        return in_series(kb->key, ka->key, a->suffix);
    if (b->kind == 2)
        return in_series(ka->key, kb->key, b->suffix);
    if (!strcmp(ka->key, kb->key))
        return 1;
    return ka->has_inode && kb->has_inode && ka->dev == kb->dev && ka->ino == kb->ino;
}

/* A device, FIFO or socket is written in place: two outputs may share one
 * (both to /dev/null). Standard output may not: the texts would mix. */
static int shared_ok(const fv_output_item *it)
{
    struct stat st;
    return it->kind == 0 && strcmp(it->path, "-") && stat(it->path, &st) == 0 && !S_ISREG(st.st_mode) &&
           !S_ISDIR(st.st_mode);
}

static const char *shown(const fv_output_item *it, char *buf, size_t n)
{
    if (it->kind == 2)
        snprintf(buf, n, "%s<n>%s", it->path, it->suffix);
    else
        snprintf(buf, n, "%s", it->path);
    return buf;
}

int fv_output_plan_check(const fv_output_plan *p, const char *const *inputs, fv_error *err)
{
    int rc = FV_OK;
    for (int k = 0; !rc && k < p->n; k++)
        if (p->items[k].kind == 1)
            rc = fv_output_check_dir(p->items[k].what, p->items[k].path, err);
    for (int k = 0; !rc && k < p->n; k++)
        if (p->items[k].kind == 0)
            rc = fv_output_check(p->items[k].what, p->items[k].path, inputs, err);
    if (rc || p->n < 2)
        return rc;
    out_key *keys = calloc((size_t)p->n, sizeof *keys);
    int made = 0;
    while (keys && made < p->n && make_key(&p->items[made], &keys[made]))
        made++;
    if (made < p->n)
        rc = fv_fail(err, FV_ERR_NOMEM, "outputs: %d files", p->n);
    for (int i = 0; !rc && i < p->n; i++) {
        if (shared_ok(&p->items[i]))
            continue;
        for (int j = 0; !rc && j < i; j++) {
            if (!same_output(&p->items[j], &keys[j], &p->items[i], &keys[i]))
                continue;
            char a[4200], b[4200];
            rc = fv_fail(err, FV_ERR_INVALID, "%s %s and %s %s: the same file (two outputs of one run; one would "
                         "replace the other)", p->items[j].what, shown(&p->items[j], a, sizeof a), p->items[i].what,
                         shown(&p->items[i], b, sizeof b));
        }
    }
    for (int k = 0; keys && k < p->n; k++)
        free(keys[k].key);
    free(keys);
    return rc;
}
