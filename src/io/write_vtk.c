/* Legacy ASCII VTK (version 3.0) unstructured grid of the wing's quads, the
 * simplest format ParaView and VisIt open without plugins. Cells are written
 * in the Abaqus order LE_A, TE_A, TE_B, LE_B so that VTK's normals point to
 * +z like the panel normals. */
#include "flexvlm/io.h"
#include "file_out.h"

static void scalars(FILE *f, const char *name, const double *v, int n)
{
    fprintf(f, "SCALARS %s double 1\nLOOKUP_TABLE default\n", name);
    for (int k = 0; k < n; k++)
        fprintf(f, "%.17g\n", v[k]);
}

static void vectors(FILE *f, const char *name, const double *v, int n)
{
    fprintf(f, "VECTORS %s double\n", name);
    for (int k = 0; k < n; k++)
        fprintf(f, "%.17g %.17g %.17g\n", v[3 * k], v[3 * k + 1], v[3 * k + 2]);
}

int fv_write_vtk(const char *path, const fv_mesh *m, const double *xyz, const fv_results *r, fv_error *err)
{
    if (r && (r->n_panels != m->n_panels || r->n_nodes != m->n_nodes))
        return fv_fail(err, FV_ERR_INVALID, "%s: results (%d panels, %d nodes) do not match the mesh (%d, %d)", path,
                       r->n_panels, r->n_nodes, m->n_panels, m->n_nodes);
    if (!xyz)
        xyz = m->xyz;
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    fprintf(f, "# vtk DataFile Version 3.0\nflexvlm wing mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n");
    fprintf(f, "POINTS %d double\n", m->n_nodes);
    for (int n = 0; n < m->n_nodes; n++)
        fprintf(f, "%.17g %.17g %.17g\n", xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2]);
    fprintf(f, "CELLS %d %d\n", m->n_panels, 5 * m->n_panels);
    for (int p = 0; p < m->n_panels; p++) {
        int c[4];
        fv_mesh_panel_corners(m, p, c);
        fprintf(f, "4 %d %d %d %d\n", c[0], c[2], c[3], c[1]);
    }
    fprintf(f, "CELL_TYPES %d\n", m->n_panels);
    for (int p = 0; p < m->n_panels; p++)
        fprintf(f, "9\n");
    if (r) {
        fprintf(f, "CELL_DATA %d\n", m->n_panels);
        scalars(f, "dp", r->panel_dp, m->n_panels);
        scalars(f, "dcp", r->panel_dcp, m->n_panels);
        vectors(f, "force", r->panel_force, m->n_panels);
        fprintf(f, "POINT_DATA %d\n", m->n_nodes);
        vectors(f, "node_force", r->node_force, m->n_nodes);
    }
    return fvio_close(f, path, err);
}
