/* Reads nodal displacements from the ccx .dat file. ccx appends one block per
 * converged increment ("displacements (vx,vy,vz) for set NALL and time t"),
 * so the answer is the LAST block. ccx writes Fortran E-format numbers, which
 * drop the 'E' when the exponent has three digits (1.234567-100): the number
 * reader accepts that form, which a plain strtod would split in two. */
#include "fvccx.h"
#include "flexvlm/io.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DISP_HEADER "displacements (vx,vy,vz) for set NALL and time"

int fvccx_read_file(const char *path, char **text, fv_error *err)
{
    fv_error rerr;
    int rc = fv_read_text_file(path, 0, text, &rerr);
    /* A missing output file means ccx failed, not that our disk did. */
    if (rc)
        return fv_fail(err, rc == FV_ERR_IO && strstr(rerr.msg, "cannot open") ? FV_ERR_EXTERNAL : rc,
                       "ccx output %s", rerr.msg);
    if ((*text)[0] == '\0') {
        free(*text);
        *text = NULL;
        return fv_fail(err, FV_ERR_EXTERNAL, "ccx output %s: empty (the analysis did not converge?)", path);
    }
    return FV_OK;
}

/* One Fortran real; *end past it. Returns 0 if there is no number. */
static int read_real(const char *s, const char **end, double *v)
{
    char *e;
    errno = 0;
    double x = strtod(s, &e);
    if (e == s)
        return 0;
    if ((*e == '+' || *e == '-') && isdigit((unsigned char)e[1])) {
        char *e2;
        long ex = strtol(e, &e2, 10);
        x = x * pow(10.0, (double)ex);
        e = e2;
    }
    *v = x;
    *end = e;
    return 1;
}

static const char *next_line(const char *p)
{
    const char *nl = strchr(p, '\n');
    return nl ? nl + 1 : p + strlen(p);
}

static int blank_line(const char *p)
{
    while (*p == ' ' || *p == '\t' || *p == '\r')
        p++;
    return *p == '\n' || *p == '\0';
}

int fvccx_parse_displacements(const char *text, int n_nodes, double *u, fv_error *err)
{
    if (!text || n_nodes < 1 || !u)
        return fv_fail(err, FV_ERR_INVALID, "ccx .dat: text, node count and output are required");
    const char *last = NULL, *p = text;
    while ((p = strstr(p, DISP_HEADER)) != NULL) {
        last = p;
        p += sizeof DISP_HEADER - 1;
    }
    if (!last)
        return fv_fail(err, FV_ERR_PARSE, "ccx .dat: no block \"" DISP_HEADER "\" (no converged increment)");

    char *seen = calloc((size_t)n_nodes, 1);
    if (!seen)
        return fv_fail(err, FV_ERR_NOMEM, "ccx .dat");
    int count = 0, rc = FV_OK, line = 0;
    p = next_line(last);
    while (*p && blank_line(p)) /* the blank line after the header */
        p = next_line(p);
    for (; *p && !blank_line(p); p = next_line(p)) {
        line++;
        const char *q = p;
        char *e;
        long id = strtol(q, &e, 10);
        double v[3];
        q = e;
        int ok = e != p;
        for (int k = 0; ok && k < 3; k++)
            ok = read_real(q, &q, &v[k]);
        if (!ok) {
            rc = fv_fail(err, FV_ERR_PARSE, "ccx .dat: displacement line %d of the last block is malformed", line);
            break;
        }
        if (id < 1 || id > n_nodes) {
            rc = fv_fail(err, FV_ERR_PARSE, "ccx .dat: node %ld out of range 1..%d", id, n_nodes);
            break;
        }
        if (seen[id - 1]) {
            rc = fv_fail(err, FV_ERR_PARSE, "ccx .dat: node %ld listed twice", id);
            break;
        }
        if (!isfinite(v[0]) || !isfinite(v[1]) || !isfinite(v[2])) {
            rc = fv_fail(err, FV_ERR_EXTERNAL, "ccx .dat: node %ld has a non-finite displacement", id);
            break;
        }
        seen[id - 1] = 1;
        count++;
        memcpy(u + 3 * (id - 1), v, sizeof v);
    }
    if (rc == FV_OK && count != n_nodes)
        rc = fv_fail(err, FV_ERR_PARSE, "ccx .dat: %d node displacements in the last block, expected %d", count,
                     n_nodes);
    free(seen);
    return rc;
}
