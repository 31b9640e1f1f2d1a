/* Robustness of the case reader on damaged input: every example case is
 * mutated many times (bytes flipped, deleted, duplicated, JSON tokens such as
 * 1e999 or brackets inserted) with a fixed seed. Each parse must either fail
 * with a known code and a non-empty message, or succeed with a case that
 * meshes (fv_case_validate promises fv_mesh_build cannot then fail) into
 * finite nodes and panels of positive area. Under ASan this also checks
 * that no path reads out of bounds or leaks. */
#include "fvtest.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rng = 0x9e3779b97f4a7c15ull;

static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (uint32_t)(rng >> 11);
}

static const char *TOKENS[] = { "1e999", "-", "\"", "[", "]", "{", "}", ",", ":", "0", "-1", "null", "true",
                                "\"x\"", "[0,0,0]", "1e9", "0.5", "\"n_span\": 3", "," };

/* One random edit of text (n bytes) into out (capacity cap). */
static size_t mutate(const char *text, size_t n, char *out, size_t cap)
{
    size_t at = n ? next() % n : 0;
    switch (next() % 4) {
    case 0: /* change one byte to a digit, sign or punctuation */
        memcpy(out, text, n);
        out[at] = "0123456789-.,:[]{}\"e "[next() % 21];
        return n;
    case 1: { /* delete a short run */
        size_t len = 1 + next() % 8;
        if (at + len > n)
            len = n - at;
        memcpy(out, text, at);
        memcpy(out + at, text + at + len, n - at - len);
        return n - len;
    }
    case 2: { /* insert a token */
        const char *t = TOKENS[next() % (sizeof TOKENS / sizeof *TOKENS)];
        size_t l = strlen(t);
        if (n + l >= cap)
            break;
        memcpy(out, text, at);
        memcpy(out + at, t, l);
        memcpy(out + at + l, text + at, n - at);
        return n + l;
    }
    default: { /* duplicate a short run */
        size_t len = 1 + next() % 16;
        if (at + len > n)
            len = n - at;
        if (n + len >= cap)
            break;
        memcpy(out, text, at + len);
        memcpy(out + at + len, text + at, n - at);
        return n + len;
    }
    }
    memcpy(out, text, n);
    return n;
}

static double quad_area(const double *a, const double *b, const double *c, const double *d)
{
    double d1[3], d2[3];
    for (int k = 0; k < 3; k++) {
        d1[k] = d[k] - a[k];
        d2[k] = c[k] - b[k];
    }
    double x = d1[1] * d2[2] - d1[2] * d2[1], y = d1[2] * d2[0] - d1[0] * d2[2], z = d1[0] * d2[1] - d1[1] * d2[0];
    return 0.5 * sqrt(x * x + y * y + z * z);
}

static int accepted = 0, rejected = 0;

static void check_one(const char *text)
{
    fv_case c;
    fv_error e;
    fv_error_clear(&e);
    int rc = fv_case_parse_json(text, &c, &e);
    if (rc != FV_OK) {
        rejected++;
        if (!(rc == FV_ERR_INVALID || rc == FV_ERR_PARSE || rc == FV_ERR_GEOMETRY || rc == FV_ERR_LIMIT) ||
            !e.msg[0]) {
            fvt_check_(0, __FILE__, __LINE__, "rejection with a known code and a message");
            fprintf(stderr, "  rc %d msg \"%s\"\n", rc, e.msg);
        }
        return;
    }
    accepted++;
    fv_mesh m;
    rc = fv_mesh_build(&c, &m, &e);
    if (rc != FV_OK) {
        fvt_check_(0, __FILE__, __LINE__, "a validated case meshes");
        fprintf(stderr, "  %s\n", e.msg);
        fv_case_free(&c);
        return;
    }
    int bad = 0;
    for (int k = 0; k < 3 * m.n_nodes; k++)
        bad |= !isfinite(m.xyz[k]);
    for (int p = 0; p < m.n_panels && !bad; p++) {
        int q[4];
        fv_mesh_panel_corners(&m, p, q);
        bad |= !(quad_area(m.xyz + 3 * q[0], m.xyz + 3 * q[1], m.xyz + 3 * q[2], m.xyz + 3 * q[3]) > 0.0);
    }
    if (bad) {
        fvt_check_(0, __FILE__, __LINE__, "finite nodes and panels of positive area");
        fprintf(stderr, "  case:\n%s\n", text);
    }
    fv_mesh_free(&m);
    fv_case_free(&c);
}

int main(void)
{
    static const char *names[] = { "garner", "saunders_30", "ae249_4x10", "cranked" };
    enum { ROUNDS = 5000 };
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        char rel[128], path[1024];
        snprintf(rel, sizeof rel, "examples/%s.json", names[k]);
        char *orig = fvt_read_file(fvt_source_path(rel, path, sizeof path));
        FVT_CHECK(orig != NULL);
        if (!orig)
            continue;
        size_t n0 = strlen(orig), cap = n0 + 4096;
        char *a = malloc(cap), *b = malloc(cap);
        for (int r = 0; r < ROUNDS; r++) {
            /* 1 to 3 edits on the original. */
            size_t n = n0;
            memcpy(a, orig, n0);
            int edits = 1 + (int)(next() % 3);
            for (int j = 0; j < edits; j++) {
                n = mutate(a, n, b, cap);
                memcpy(a, b, n);
            }
            a[n] = '\0';
            check_one(a);
        }
        free(a);
        free(b);
        free(orig);
    }
    printf("mutations: %d accepted, %d rejected\n", accepted, rejected);
    /* Both outcomes must occur, or the mutations test nothing. */
    FVT_CHECK(accepted > 50 && rejected > 1000);
    return fvt_finish("test_case_mutations");
}
