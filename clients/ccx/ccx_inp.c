/* Reads what flexvlm needs from the user's CalculiX input: node ids and
 * coordinates, element ids (for the all-elements set gravity acts on) with
 * the corner nodes of shells (for the pressure loads), and node sets.
 * Everything else (materials, sections, boundary conditions, *MASS, ...) is
 * ccx's business: the job deck *INCLUDEs the file as it is, so this reader
 * never has to understand it, only to skip it.
 *
 * The subset of the Abaqus/ccx syntax understood: keywords case-insensitive,
 * "**" comments, blank lines, *NODE (NSET=), *ELEMENT (TYPE= for shells,
 * ELSET= ignored; data lines continued by a trailing comma), *NSET
 * (repeatable, GENERATE, members that are other node sets), *INCLUDE
 * (absolute paths; a relative one is refused, because ccx opens it relative
 * to its job folder, not to the including file). *STEP is refused: the
 * client writes the steps. */
#include "fvccx.h"
#include "flexvlm/io.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define INP_MAX_BYTES ((size_t)1 << 30)
#define INP_MAX_DEPTH 8
#define INP_MAX_SETS 100000

typedef struct {
    char name[FV_CASE_NSET_LEN]; /* upper case, as ccx stores it */
    int n, cap;
    int *ids;
} inp_set;

typedef struct {
    fvccx_inp *m;
    int cap_nodes, cap_elements, cap_shells;
    inp_set *sets;
    int n_sets, cap_sets;
} reader;

static int grow(void **p, int *cap, int need, size_t size)
{
    if (need <= *cap)
        return 0;
    int n = *cap ? *cap : 64;
    while (n < need) {
        if (n > INT_MAX / 2)
            return -1;
        n *= 2;
    }
    void *q = realloc(*p, (size_t)n * size);
    if (!q)
        return -1;
    *p = q;
    *cap = n;
    return 0;
}

static void upper_copy(char *dst, size_t n, const char *src, size_t len)
{
    if (len >= n)
        len = n - 1;
    for (size_t k = 0; k < len; k++)
        dst[k] = (char)toupper((unsigned char)src[k]);
    dst[len] = '\0';
}

static inp_set *find_set(reader *r, const char *upper_name)
{
    for (int k = 0; k < r->n_sets; k++)
        if (!strcmp(r->sets[k].name, upper_name))
            return &r->sets[k];
    return NULL;
}

static inp_set *get_set(reader *r, const char *upper_name)
{
    inp_set *s = find_set(r, upper_name);
    if (s || r->n_sets >= INP_MAX_SETS)
        return s;
    if (grow((void **)&r->sets, &r->cap_sets, r->n_sets + 1, sizeof *r->sets))
        return NULL;
    s = &r->sets[r->n_sets++];
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", upper_name);
    return s;
}

static int set_add(inp_set *s, int id)
{
    if (grow((void **)&s->ids, &s->cap, s->n + 1, sizeof *s->ids))
        return -1;
    s->ids[s->n++] = id;
    return 0;
}

/* ---- lines and keyword parameters ---- */

typedef struct {
    const char *file;  /* as named to the user */
    int line;
} where;

/* One line [p, *next) without its end-of-line characters: its length. */
static size_t line_len(const char *p, const char **next)
{
    const char *e = strchr(p, '\n');
    if (!e)
        e = p + strlen(p);
    *next = *e ? e + 1 : e;
    size_t n = (size_t)(e - p);
    while (n > 0 && (p[n - 1] == '\r' || p[n - 1] == ' ' || p[n - 1] == '\t'))
        n--;
    return n;
}

static int is_comment(const char *p, size_t n) { return n >= 2 && p[0] == '*' && p[1] == '*'; }

static int is_blank(const char *p, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if (p[k] != ' ' && p[k] != '\t')
            return 0;
    return 1;
}

/* Value of parameter key (upper case) in the keyword text kw (a copy of
 * the keyword line without the leading '*'), into val; 1 if found
 * (val "" for a parameter without '='). */
static int param(const char *kw, const char *key, char *val, size_t n)
{
    const char *p = strchr(kw, ',');
    while (p) {
        p++;
        while (*p == ' ' || *p == '\t')
            p++;
        const char *e = p;
        while (*e && *e != '=' && *e != ',')
            e++;
        size_t kl = (size_t)(e - p);
        while (kl > 0 && (p[kl - 1] == ' ' || p[kl - 1] == '\t'))
            kl--;
        char name[64];
        upper_copy(name, sizeof name, p, kl);
        if (!strcmp(name, key)) {
            val[0] = '\0';
            if (*e == '=') {
                const char *v = e + 1;
                while (*v == ' ' || *v == '\t')
                    v++;
                const char *ve = v;
                while (*ve && *ve != ',')
                    ve++;
                size_t vl = (size_t)(ve - v);
                while (vl > 0 && (v[vl - 1] == ' ' || v[vl - 1] == '\t'))
                    vl--;
                if (vl >= n)
                    vl = n - 1;
                memcpy(val, v, vl);
                val[vl] = '\0';
            }
            return 1;
        }
        p = strchr(e, ',');
    }
    return 0;
}

/* The keyword's name (upper case, spaces removed: "*NODE PRINT" is NODEPRINT). */
static void keyword_name(const char *kw, char *name, size_t n)
{
    size_t k = 0;
    for (const char *p = kw; *p && *p != ',' && k + 1 < n; p++)
        if (*p != ' ' && *p != '\t')
            name[k++] = (char)toupper((unsigned char)*p);
    name[k] = '\0';
}

/* A set name parameter (up to 80 characters, upper-cased) into upper;
 * *found 0 if the keyword does not have it. */
static int set_param(const char *kw, const char *key, char *upper, int *found, const where *w, fv_error *err)
{
    char v[256];
    *found = param(kw, key, v, sizeof v);
    if (!*found)
        return FV_OK;
    if (!v[0] || strlen(v) >= FV_CASE_NSET_LEN)
        return fv_fail(err, FV_ERR_INVALID, "%s:%d: %s= needs a name of 1..%d characters", w->file, w->line, key,
                       FV_CASE_NSET_LEN - 1);
    upper_copy(upper, FV_CASE_NSET_LEN, v, strlen(v));
    return FV_OK;
}

/* ---- data lines ---- */

/* Comma-separated fields of a data line (at most cap). */
static int split(char *s, char **fields, int cap)
{
    int n = 0;
    char *p = s;
    while (n < cap) {
        while (*p == ' ' || *p == '\t')
            p++;
        fields[n++] = p;
        char *c = strchr(p, ',');
        if (!c)
            break;
        *c = '\0';
        p = c + 1;
    }
    for (int k = 0; k < n; k++) {
        size_t l = strlen(fields[k]);
        while (l > 0 && (fields[k][l - 1] == ' ' || fields[k][l - 1] == '\t'))
            fields[k][--l] = '\0';
    }
    return n;
}

/* An id field: 1..INT_MAX. 0 if it is not an integer (maybe a set name). */
static int id_field(const char *s, long *out)
{
    char *e;
    errno = 0;
    long v = strtol(s, &e, 10);
    if (e == s || *e || errno)
        return 0;
    *out = v;
    return 1;
}

static int real_field(const char *s, double *out)
{
    char *e;
    if (!*s) {
        *out = 0.0; /* ccx reads an empty coordinate as 0 */
        return 1;
    }
    double v = strtod(s, &e);
    /* Fortran-style 1.5d3 exponents */
    if (*e == 'd' || *e == 'D') {
        char tmp[64];
        snprintf(tmp, sizeof tmp, "%s", s);
        tmp[e - s] = 'e';
        v = strtod(tmp, &e);
        e = (char *)s + (e - tmp);
    }
    if (e == s || *e || !isfinite(v))
        return 0;
    *out = v;
    return 1;
}

typedef enum { K_SKIP = 0, K_NODE, K_ELEMENT, K_NSET } kmode;

static int add_node(reader *r, long id, const double x[3], inp_set *set, const where *w, fv_error *err)
{
    fvccx_inp *m = r->m;
    if (id < 1 || id > INT_MAX)
        return fv_fail(err, FV_ERR_INVALID, "%s:%d: node id %ld must be in 1..%d", w->file, w->line, id, INT_MAX);
    if (grow((void **)&m->node_id, &r->cap_nodes, m->n_nodes + 1, sizeof *m->node_id))
        return fv_fail(err, FV_ERR_NOMEM, "%s: nodes", w->file);
    void *xyz = realloc(m->xyz, 3 * (size_t)r->cap_nodes * sizeof *m->xyz);
    if (!xyz)
        return fv_fail(err, FV_ERR_NOMEM, "%s: nodes", w->file);
    m->xyz = xyz;
    m->node_id[m->n_nodes] = (int)id;
    memcpy(m->xyz + 3 * (size_t)m->n_nodes, x, 3 * sizeof *x);
    m->n_nodes++;
    if (set && set_add(set, (int)id))
        return fv_fail(err, FV_ERR_NOMEM, "%s: sets", w->file);
    return FV_OK;
}

static int node_line(reader *r, char *line, inp_set *set, const where *w, fv_error *err)
{
    char *f[8];
    int n = split(line, f, 8);
    long id;
    double x[3] = {0.0, 0.0, 0.0};
    if (n < 2 || n > 4 || !id_field(f[0], &id))
        return fv_fail(err, FV_ERR_INVALID, "%s:%d: *NODE line must be \"id, x, y, z\"", w->file, w->line);
    for (int k = 1; k < n; k++)
        if (!real_field(f[k], &x[k - 1]))
            return fv_fail(err, FV_ERR_INVALID, "%s:%d: *NODE coordinate \"%s\" is not a finite number", w->file,
                           w->line, f[k]);
    return add_node(r, id, x, set, w, err);
}

static int nset_line(reader *r, char *line, inp_set *set, int generate, const where *w, fv_error *err)
{
    char *f[64];
    int n = split(line, f, 64);
    if (generate) {
        long a, b, inc = 1;
        if (n < 2 || n > 3 || !id_field(f[0], &a) || !id_field(f[1], &b) || (n == 3 && !id_field(f[2], &inc)) ||
            a < 1 || b < a || inc < 1 || b > INT_MAX)
            return fv_fail(err, FV_ERR_INVALID, "%s:%d: *NSET, GENERATE line must be \"first, last[, increment]\" "
                                                "with 1 <= first <= last, increment >= 1", w->file, w->line);
        if ((b - a) / inc > 10000000L)
            return fv_fail(err, FV_ERR_LIMIT, "%s:%d: *NSET, GENERATE of more than 1e7 nodes", w->file, w->line);
        for (long id = a; id <= b; id += inc)
            if (set_add(set, (int)id))
                return fv_fail(err, FV_ERR_NOMEM, "%s: sets", w->file);
        return FV_OK;
    }
    for (int k = 0; k < n; k++) {
        long id;
        if (!f[k][0])
            continue; /* trailing comma */
        if (id_field(f[k], &id)) {
            if (id < 1 || id > INT_MAX)
                return fv_fail(err, FV_ERR_INVALID, "%s:%d: node id %ld must be >= 1", w->file, w->line, id);
            if (set_add(set, (int)id))
                return fv_fail(err, FV_ERR_NOMEM, "%s: sets", w->file);
            continue;
        }
        /* A member that is a set defined before: its nodes. */
        char up[FV_CASE_NSET_LEN];
        upper_copy(up, sizeof up, f[k], strlen(f[k]));
        const inp_set *other = find_set(r, up);
        if (!other || other == set)
            return fv_fail(err, FV_ERR_INVALID, "%s:%d: *NSET member \"%s\" is neither a node id nor a node set "
                                                "defined before", w->file, w->line, f[k]);
        for (int j = 0; j < other->n; j++)
            if (set_add(set, other->ids[j]))
                return fv_fail(err, FV_ERR_NOMEM, "%s: sets", w->file);
    }
    return FV_OK;
}

static int read_file(reader *r, const char *path, int depth, const where *from, fv_error *err);

/* What the last keyword line set up for the data lines after it. */
typedef struct {
    kmode mode;
    inp_set *set;     /* the NSET= of *NODE or *NSET, NULL if none */
    int generate;     /* *NSET, GENERATE */
    int elem_cont;    /* the last *ELEMENT line ended in a comma */
    int corners;      /* corner nodes of the *ELEMENT's shells, 0 if not shells */
} section;

/* A keyword line (kw: its text after the '*') at kw_line: the section it
 * opens in *st, or the *INCLUDE it reads. */
static int keyword_line(reader *r, section *st, const char *kw, const char *path, int kw_line, int depth,
                        fv_error *err)
{
    /* No continuation of keyword lines: ccx 2.20 reads the next
     * line as data (the check run would refuse it anyway). */
    where at = {path, kw_line};
    char name[32];
    keyword_name(kw, name, sizeof name);
    st->mode = K_SKIP;
    st->set = NULL;
    st->elem_cont = 0;
    char up[FV_CASE_NSET_LEN];
    int rc = FV_OK;
    if (!strcmp(name, "STEP")) {
        rc = fv_fail(err, FV_ERR_INVALID,
                     "%s:%d: *STEP: the model file must hold no steps (the client writes the static and "
                     "frequency steps and their loads)", path, kw_line);
    } else if (!strcmp(name, "NODE") || !strcmp(name, "NSET")) {
        int has = 0, node = !strcmp(name, "NODE");
        rc = set_param(kw, "NSET", up, &has, &at, err);
        if (!rc && !has && !node)
            rc = fv_fail(err, FV_ERR_INVALID, "%s:%d: *NSET needs NSET=name", path, kw_line);
        if (!rc && has && !(st->set = get_set(r, up)))
            rc = fv_fail(err, FV_ERR_NOMEM, "%s: sets (at most %d)", path, INP_MAX_SETS);
        if (!rc && node) {
            char v[256];
            if (param(kw, "SYSTEM", v, sizeof v))
                rc = fv_fail(err, FV_ERR_INVALID, "%s:%d: *NODE, SYSTEM=: only Cartesian coordinates "
                                                  "are read", path, kw_line);
            st->mode = K_NODE;
        } else if (!rc) {
            char v[8];
            st->generate = param(kw, "GENERATE", v, sizeof v);
            st->mode = K_NSET;
        }
    } else if (!strcmp(name, "ELEMENT")) {
        st->mode = K_ELEMENT;
        /* shells: their corner nodes, for the pressure loads */
        char type[32] = "";
        param(kw, "TYPE", type, sizeof type);
        upper_copy(type, sizeof type, type, strlen(type));
        st->corners = !strcmp(type, "S3") || !strcmp(type, "S6")                          ? 3
                      : !strcmp(type, "S4") || !strcmp(type, "S4R") || !strcmp(type, "S8") ||
                                !strcmp(type, "S8R")
                          ? 4
                          : 0;
    } else if (!strcmp(name, "INCLUDE")) {
        char file[FV_CASE_PATH_LEN];
        if (!param(kw, "INPUT", file, sizeof file) || !file[0])
            rc = fv_fail(err, FV_ERR_INVALID, "%s:%d: *INCLUDE needs INPUT=file", path, kw_line);
        else if (file[0] != '/')
            rc = fv_fail(err, FV_ERR_INVALID,
                         "%s:%d: *INCLUDE, INPUT=%s: give an absolute path (ccx runs in its own job "
                         "folder and opens relative names there)", path, kw_line, file);
        else if (depth + 1 > INP_MAX_DEPTH)
            rc = fv_fail(err, FV_ERR_LIMIT, "%s:%d: *INCLUDE nested more than %d deep", path, kw_line,
                         INP_MAX_DEPTH);
        else
            rc = read_file(r, file, depth + 1, &at, err);
    }
    return rc;
}

/* The first line of an element (its id, and the corner nodes of a shell). */
static int element_line(reader *r, char *buf, int corners, const where *w, fv_error *err)
{
    fvccx_inp *m = r->m;
    const char *path = w->file;
    char *f[32];
    int nf = split(buf, f, 32);
    long id;
    if (!id_field(f[0], &id) || id < 1 || id > INT_MAX)
        return fv_fail(err, FV_ERR_INVALID, "%s:%d: *ELEMENT line must start with the element id (>= 1)", path,
                       w->line);
    int rc = FV_OK;
    if (grow((void **)&m->element_id, &r->cap_elements, m->n_elements + 1, sizeof *m->element_id))
        rc = fv_fail(err, FV_ERR_NOMEM, "%s: elements", path);
    else
        m->element_id[m->n_elements++] = (int)id;
    if (!rc && corners > 0) {
        long nd[4] = {0, 0, 0, 0};
        for (int k = 0; k < corners; k++)
            if (k + 1 >= nf || !id_field(f[k + 1], &nd[k]) || nd[k] < 1 || nd[k] > INT_MAX) {
                rc = fv_fail(err, FV_ERR_INVALID, "%s:%d: shell element %ld: corner node %d is not a node id", path,
                             w->line, id, k + 1);
                break;
            }
        if (!rc && grow((void **)&m->shell_id, &r->cap_shells, m->n_shells + 1, sizeof *m->shell_id))
            rc = fv_fail(err, FV_ERR_NOMEM, "%s: elements", path);
        if (!rc) {
            int *q = realloc(m->shell_nodes, 4 * (size_t)r->cap_shells * sizeof *q);
            if (!q)
                return fv_fail(err, FV_ERR_NOMEM, "%s: elements", path);
            m->shell_nodes = q;
            m->shell_id[m->n_shells] = (int)id;
            for (int k = 0; k < 4; k++)
                q[4 * m->n_shells + k] = k < corners ? (int)nd[k] : 0;
            m->n_shells++;
        }
    }
    return rc;
}

static int process(reader *r, const char *path, const char *text, int depth, fv_error *err)
{
    section st = {K_SKIP, NULL, 0, 0, 0};
    where w = {path, 0};
    const char *p = text;
    char *buf = NULL;
    size_t buf_cap = 0;
    int rc = FV_OK;
    while (*p && rc == FV_OK) {
        const char *next;
        size_t n = line_len(p, &next);
        w.line++;
        const char *line = p;
        p = next;
        if (is_comment(line, n) || is_blank(line, n))
            continue;
        if (n + 1 > buf_cap) {
            size_t c = n + 256;
            char *b = realloc(buf, c);
            if (!b) {
                rc = fv_fail(err, FV_ERR_NOMEM, "%s", path);
                break;
            }
            buf = b;
            buf_cap = c;
        }
        memcpy(buf, line, n);
        buf[n] = '\0';
        if (line[0] == '*') {
            rc = keyword_line(r, &st, buf + 1, path, w.line, depth, err);
            continue;
        }
        switch (st.mode) {
        case K_NODE:
            rc = node_line(r, buf, st.set, &w, err);
            break;
        case K_ELEMENT: {
            int cont = st.elem_cont;
            st.elem_cont = n > 0 && buf[n - 1] == ',';
            if (!cont) /* else more nodes of the element before */
                rc = element_line(r, buf, st.corners, &w, err);
            break;
        }
        case K_NSET:
            rc = nset_line(r, buf, st.set, st.generate, &w, err);
            break;
        default:
            break;
        }
    }
    free(buf);
    return rc;
}

static int read_file(reader *r, const char *path, int depth, const where *from, fv_error *err)
{
    char *text = NULL;
    fv_error rerr;
    int rc = fv_read_text_file(path, INP_MAX_BYTES, &text, &rerr);
    if (rc) {
        if (from)
            return fv_fail(err, FV_ERR_INVALID, "%s:%d: *INCLUDE: %s", from->file, from->line, rerr.msg);
        return fv_fail(err, rc == FV_ERR_IO ? FV_ERR_INVALID : rc, "structure.input: %s", rerr.msg);
    }
    rc = process(r, path, text, depth, err);
    free(text);
    return rc;
}

static int cmp_int(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return (x > y) - (x < y);
}

void fvccx_inp_free(fvccx_inp *m)
{
    if (!m)
        return;
    free(m->node_id);
    free(m->xyz);
    free(m->element_id);
    free(m->wetted);
    free(m->wetted_xyz);
    free(m->shell_id);
    free(m->shell_nodes);
    memset(m, 0, sizeof *m);
}

typedef struct {
    int id, index;
} id_index;

static int cmp_id_index(const void *a, const void *b)
{
    const id_index *x = a, *y = b;
    return (x->id > y->id) - (x->id < y->id);
}

/* The wetted set: its nodes (ascending, duplicates merged), each defined. */
static int finish(reader *r, const char *path, const char *wetted, fv_error *err)
{
    fvccx_inp *m = r->m;
    if (m->n_nodes < 1)
        return fv_fail(err, FV_ERR_INVALID, "structure.input: %s has no *NODE", path);
    id_index *by_id = malloc((size_t)m->n_nodes * sizeof *by_id);
    if (!by_id)
        return fv_fail(err, FV_ERR_NOMEM, "%s: nodes", path);
    for (int k = 0; k < m->n_nodes; k++)
        by_id[k] = (id_index){m->node_id[k], k};
    qsort(by_id, (size_t)m->n_nodes, sizeof *by_id, cmp_id_index);
    int rc = FV_OK;
    for (int k = 1; k < m->n_nodes && !rc; k++)
        if (by_id[k].id == by_id[k - 1].id)
            rc = fv_fail(err, FV_ERR_INVALID, "structure.input: %s defines node %d twice", path, by_id[k].id);
    char up[FV_CASE_NSET_LEN];
    upper_copy(up, sizeof up, wetted, strlen(wetted));
    const inp_set *ws = rc ? NULL : find_set(r, up);
    if (!rc && (!ws || ws->n == 0)) {
        /* name the sets there are: the usual slip is a typo */
        char list[512] = "";
        size_t used = 0;
        for (int k = 0; k < r->n_sets && used + 90 < sizeof list; k++)
            used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", k ? ", " : "", r->sets[k].name);
        rc = fv_fail(err, FV_ERR_INVALID, "structure.wetted_nset: %s \"%s\" in %s (node sets there: %s)",
                     ws ? "empty node set" : "no node set", wetted, path, r->n_sets ? list : "none");
    }
    if (!rc) {
        m->wetted = malloc((size_t)ws->n * sizeof *m->wetted);
        if (!m->wetted)
            rc = fv_fail(err, FV_ERR_NOMEM, "%s: sets", path);
    }
    if (!rc) {
        memcpy(m->wetted, ws->ids, (size_t)ws->n * sizeof *m->wetted);
        qsort(m->wetted, (size_t)ws->n, sizeof *m->wetted, cmp_int);
        int n = 0;
        for (int k = 0; k < ws->n; k++)
            if (n == 0 || m->wetted[k] != m->wetted[n - 1])
                m->wetted[n++] = m->wetted[k];
        m->n_wetted = n;
        m->wetted_xyz = malloc(3 * (size_t)n * sizeof *m->wetted_xyz);
        if (!m->wetted_xyz)
            rc = fv_fail(err, FV_ERR_NOMEM, "%s: sets", path);
        for (int k = 0; !rc && k < n; k++) {
            id_index key = {m->wetted[k], 0};
            const id_index *hit = bsearch(&key, by_id, (size_t)m->n_nodes, sizeof *by_id, cmp_id_index);
            if (!hit)
                rc = fv_fail(err, FV_ERR_INVALID, "structure.wetted_nset: node %d of set \"%s\" is not defined "
                                                  "in %s", m->wetted[k], wetted, path);
            else
                memcpy(m->wetted_xyz + 3 * (size_t)k, m->xyz + 3 * (size_t)hit->index, 3 * sizeof(double));
        }
    }
    if (!rc)
        snprintf(m->wetted_name, sizeof m->wetted_name, "%s", up);
    free(by_id);
    return rc;
}

int fvccx_inp_read(const char *path, const char *wetted_nset, fvccx_inp *out, fv_error *err)
{
    if (!out)
        return fv_fail(err, FV_ERR_INVALID, "calculix input: output is required");
    memset(out, 0, sizeof *out);
    if (!path || !*path)
        return fv_fail(err, FV_ERR_INVALID, "structure.input: a file name is required");
    if (!wetted_nset || !*wetted_nset || strlen(wetted_nset) >= FV_CASE_NSET_LEN)
        return fv_fail(err, FV_ERR_INVALID, "structure.wetted_nset: a set name of 1..%d characters is required",
                       FV_CASE_NSET_LEN - 1);
    reader r = {.m = out};
    int rc = read_file(&r, path, 0, NULL, err);
    if (!rc)
        rc = finish(&r, path, wetted_nset, err);
    for (int k = 0; k < r.n_sets; k++)
        free(r.sets[k].ids);
    free(r.sets);
    if (rc)
        fvccx_inp_free(out);
    return rc;
}
