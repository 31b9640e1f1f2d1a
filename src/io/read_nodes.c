/* Reader of .nod/.nod0 files (flexvlm solve --nodes): the deformed node set a
 * structural solver hands back. It is strict because a shifted or truncated
 * file would otherwise give plausible but wrong loads: ids must run 1..n in
 * order, every value must be finite, the count must match the mesh. */
#include "flexvlm/io.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Next number of a line, skipping blanks and one optional comma. */
static int next_number(const char **s, double *v)
{
    const char *p = *s;
    while (*p == ' ' || *p == '\t')
        p++;
    if (*p == ',')
        p++;
    char *end;
    errno = 0;
    *v = strtod(p, &end);
    if (end == p)
        return 0;
    *s = end;
    return 1;
}

static int parse_line(const char *line, double v[4])
{
    const char *p = line;
    for (int k = 0; k < 4; k++)
        if (!next_number(&p, &v[k]))
            return 0;
    while (*p == ' ' || *p == '\t' || *p == ',' || *p == '\r' || *p == '\n')
        p++;
    return *p == '\0';
}

int fv_read_nodes(const char *path, int n_nodes, double *xyz, fv_error *err)
{
    if (!path || !xyz || n_nodes < 1)
        return fv_fail(err, FV_ERR_INVALID, "node file: bad arguments");
    FILE *f = fopen(path, "r");
    if (!f)
        return fv_fail(err, FV_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    char line[1024];
    int lineno = 0, n = 0, rc = FV_OK;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        size_t len = strlen(line);
        if (len == sizeof line - 1 && line[len - 1] != '\n') {
            rc = fv_fail(err, FV_ERR_PARSE, "%s:%d: line too long", path, lineno);
            break;
        }
        const char *p = line + strspn(line, " \t\r\n");
        if (*p == '\0' || *p == '#')
            continue;
        double v[4];
        if (!parse_line(p, v)) {
            rc = fv_fail(err, FV_ERR_PARSE, "%s:%d: expected \"id, x, y, z\"", path, lineno);
            break;
        }
        if (n >= n_nodes) {
            rc = fv_fail(err, FV_ERR_INVALID, "%s:%d: more than %d nodes (the mesh has %d)", path, lineno, n_nodes,
                         n_nodes);
            break;
        }
        if (v[0] != (double)(n + 1)) {
            rc = fv_fail(err, FV_ERR_INVALID, "%s:%d: node id %g, expected %d (ids must run 1..%d in order)", path,
                         lineno, v[0], n + 1, n_nodes);
            break;
        }
        if (!isfinite(v[1]) || !isfinite(v[2]) || !isfinite(v[3])) {
            rc = fv_fail(err, FV_ERR_INVALID, "%s:%d: node %d: coordinates must be finite", path, lineno, n + 1);
            break;
        }
        memcpy(xyz + 3 * n, v + 1, 3 * sizeof(double));
        n++;
    }
    if (!rc && ferror(f))
        rc = fv_fail(err, FV_ERR_IO, "%s: read error", path);
    fclose(f);
    if (!rc && n != n_nodes)
        rc = fv_fail(err, FV_ERR_INVALID, "%s: %d nodes, the mesh has %d", path, n, n_nodes);
    return rc;
}
