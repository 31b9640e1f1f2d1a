/* Writes the full set of output files of one solve into a folder, named
 * after the case, so the command, the coupled run and the server's debug
 * dumps produce the same set (docs/FILES.md lists it). */
#include "flexvlm/io.h"

#include <stdio.h>
#include <string.h>


static int path_of(char *buf, size_t n, const char *dir, const char *name, const char *suffix, fv_error *err)
{
    int len = snprintf(buf, n, "%s/%s%s", dir && dir[0] ? dir : ".", name, suffix);
    if (len < 0 || (size_t)len >= n)
        return fv_fail(err, FV_ERR_LIMIT, "output path too long: %s/%s%s", dir, name, suffix);
    return FV_OK;
}

int fv_write_all(const char *dir, const fv_case *c, const fv_mesh *m, const double *xyz,
                 const fv_results *r, fv_error *err)
{
    if (!c || !m)
        return fv_fail(err, FV_ERR_INVALID, "write all: NULL case or mesh");
    if (r && (r->n_panels != m->n_panels || r->n_nodes != m->n_nodes))
        return fv_fail(err, FV_ERR_INVALID, "write all: results (%d panels, %d nodes) do not match the mesh (%d, %d)",
                       r->n_panels, r->n_nodes, m->n_panels, m->n_nodes);
    char p[4096];
    int rc;
#define PATH(sfx) if ((rc = path_of(p, sizeof p, dir, c->name, sfx, err))) return rc
    PATH(".nod0");
    if ((rc = fv_write_nodes(p, m->n_nodes, m->xyz, err)))
        return rc;
    PATH(".nod");
    if ((rc = fv_write_nodes(p, m->n_nodes, xyz ? xyz : m->xyz, err)))
        return rc;
    PATH(".conn");
    if ((rc = fv_write_conn(p, m, err)))
        return rc;
    PATH(".bc");
    if ((rc = fv_write_bc(p, m, err)))
        return rc;
    PATH(".bdf");
    if ((rc = fv_write_nastran(p, m, xyz, err)))
        return rc;
    PATH(".vtk");
    if ((rc = fv_write_vtk(p, m, xyz, r, err)))
        return rc;
    if (!r)
        return FV_OK;
    PATH(".paout");
    if ((rc = fv_write_paout(p, r, err)))
        return rc;
    PATH(".faout");
    if ((rc = fv_write_faout(p, r, err)))
        return rc;
    PATH("_span.csv");
    if ((rc = fv_write_span_csv(p, r, err)))
        return rc;
    PATH("_panels.csv");
    if ((rc = fv_write_panels_csv(p, m, r, err)))
        return rc;
    PATH("_nodes.csv");
    if ((rc = fv_write_nodes_csv(p, m, xyz, r, err)))
        return rc;
    PATH("_results.json");
    if ((rc = fv_write_results_json(p, c, r, err)))
        return rc;
#undef PATH
    return FV_OK;
}
