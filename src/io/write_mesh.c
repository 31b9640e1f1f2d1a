/* Mesh files of Appendix A: .nod0/.nod (nodes), .conn (Abaqus-order
 * connectivity), .bc (clamped root nodes) and the Nastran bulk data that
 * VLM4FW wrote as .nod0nast/.connnast/.bcnast, here one includable file.
 * Column layouts follow the dissertation's fprintf formats; coordinates get
 * 17 significant digits instead of its 9 so a file read back is bit-exact. */
#include "flexvlm/io.h"
#include "file_out.h"

#include <math.h>

int fv_write_nodes(const char *path, int n_nodes, const double *xyz, fv_error *err)
{
    if (!xyz || n_nodes < 1)
        return fv_fail(err, FV_ERR_INVALID, "%s: no nodes to write", path ? path : "nodes");
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    for (int n = 0; n < n_nodes; n++)
        fprintf(f, "%5d, %+.16e, %+.16e, %+.16e\n", n + 1, xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2]);
    return fvio_close(f, path, err);
}

int fv_write_conn(const char *path, const fv_mesh *m, fv_error *err)
{
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    for (int p = 0; p < m->n_panels; p++) {
        int c[4];
        fv_mesh_panel_corners(m, p, c);
        fprintf(f, "%5d, %5d, %5d, %5d, %5d\n", p + 1, c[0] + 1, c[2] + 1, c[3] + 1, c[1] + 1);
    }
    return fvio_close(f, path, err);
}

int fv_write_bc(const char *path, const fv_mesh *m, fv_error *err)
{
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    for (int k = 0; k < m->n_root; k++)
        fprintf(f, "%5d, %1d,%1d, %+12.8e\n", m->root_nodes[k] + 1, 1, 6, 0.0);
    return fvio_close(f, path, err);
}

/* A coordinate in a 16-column field: magnitudes below 1e-99 would need a
 * three-digit exponent and overflow the field; they are zero for a mesh. */
static double field16(double v)
{
    return fabs(v) < 1e-99 ? 0.0 : v;
}

/* Large-field GRID* keeps 10 significant digits in 16 columns; the small
 * field (8 columns) that VLM4FW used keeps only 4 decimals. */
int fv_write_nastran(const char *path, const fv_mesh *m, const double *xyz, fv_error *err)
{
    if (!xyz)
        xyz = m->xyz;
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    fprintf(f, "$ flexvlm aerodynamic mesh: %d GRID, %d CQUAD4 (PID 1), SPC1 123456 on %d root nodes (SID 1)\n",
            m->n_nodes, m->n_panels, m->n_root);
    fprintf(f, "$ connectivity LE_A, TE_A, TE_B, LE_B: normals point to +z\n");
    for (int n = 0; n < m->n_nodes; n++)
        fprintf(f, "GRID*   %16d%16s%16.9E%16.9E\n*       %16.9E\n", n + 1, "", field16(xyz[3 * n]),
                field16(xyz[3 * n + 1]), field16(xyz[3 * n + 2]));
    for (int p = 0; p < m->n_panels; p++) {
        int c[4];
        fv_mesh_panel_corners(m, p, c);
        fprintf(f, "CQUAD4  %8d%8d%8d%8d%8d%8d\n", p + 1, 1, c[0] + 1, c[2] + 1, c[3] + 1, c[1] + 1);
    }
    for (int k = 0; k < m->n_root; k++)
        fprintf(f, "SPC1    %8d%8d%8d\n", 1, 123456, m->root_nodes[k] + 1);
    return fvio_close(f, path, err);
}
