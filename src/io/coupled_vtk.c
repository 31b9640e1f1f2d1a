/* The VTK time series of a coupled run: one ASCII XML PolyData file per
 * increment and a ParaView collection (.pvd) listing them with the load ramp
 * as time. XML PolyData, because ParaView reads it without plugins and
 * point/cell arrays carry names; ASCII, because the meshes are small and the
 * files then diff and grep. The .pvd is rewritten after every file so that
 * an interrupted run still leaves a consistent series. */
#include "flexvlm/coupling.h"
#include "flexvlm/io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct fv_vtk_series {
    char dir[768];
    char base[128];
    int n, cap;
    double *times;
};

int fv_vtk_series_create(const char *dir, const char *base, fv_vtk_series **out, fv_error *err)
{
    if (!dir || !base || !out)
        return fv_fail(err, FV_ERR_INVALID, "fv_vtk_series_create: NULL argument");
    *out = NULL;
    if (strlen(dir) >= sizeof((fv_vtk_series *)0)->dir || strlen(base) >= sizeof((fv_vtk_series *)0)->base)
        return fv_fail(err, FV_ERR_INVALID, "vtk series: directory or base name too long");
    if (!base[0] || strchr(base, '/'))
        return fv_fail(err, FV_ERR_INVALID, "vtk series: base name \"%s\" must be a plain file name", base);
    fv_vtk_series *s = calloc(1, sizeof *s);
    if (!s)
        return fv_fail(err, FV_ERR_NOMEM, "vtk series");
    strcpy(s->dir, dir);
    strcpy(s->base, base);
    *out = s;
    return FV_OK;
}

void fv_vtk_series_destroy(fv_vtk_series *s)
{
    if (!s)
        return;
    free(s->times);
    free(s);
}

int fv_vtk_series_count(const fv_vtk_series *s)
{
    return s ? s->n : 0;
}

static void data_array(FILE *f, const char *name, int ncomp, const double *v, int n)
{
    fprintf(f, "        <DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"ascii\">\n",
            name, ncomp);
    for (int i = 0; i < n; i++) {
        fputs("         ", f);
        for (int c = 0; c < ncomp; c++)
            fprintf(f, " %.9g", v[(size_t)i * ncomp + c]);
        fputc('\n', f);
    }
    fputs("        </DataArray>\n", f);
}

static void write_piece(FILE *f, const fv_increment_info *inc)
{
    const fv_mesh *m = inc->mesh;
    const fv_results *r = inc->res;
    int nn = m->n_nodes, np = m->n_panels;
    fprintf(f, "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
               "  <PolyData>\n"
               "    <Piece NumberOfPoints=\"%d\" NumberOfVerts=\"0\" NumberOfLines=\"0\""
               " NumberOfStrips=\"0\" NumberOfPolys=\"%d\">\n", nn, np);
    fputs("      <PointData Vectors=\"displacement\">\n", f);
    fputs("        <DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" format=\"ascii\">\n", f);
    for (int k = 0; k < nn; k++)
        fprintf(f, "          %.9g %.9g %.9g\n", inc->xyz[3 * k] - m->xyz[3 * k],
                inc->xyz[3 * k + 1] - m->xyz[3 * k + 1], inc->xyz[3 * k + 2] - m->xyz[3 * k + 2]);
    fputs("        </DataArray>\n", f);
    if (r->node_force)
        data_array(f, "node_force", 3, r->node_force, nn);
    fputs("      </PointData>\n      <CellData Scalars=\"dp\">\n", f);
    if (r->panel_dp)
        data_array(f, "dp", 1, r->panel_dp, np);
    if (r->panel_dcp)
        data_array(f, "dCp", 1, r->panel_dcp, np);
    if (r->panel_force)
        data_array(f, "panel_force", 3, r->panel_force, np);
    fputs("      </CellData>\n      <Points>\n", f);
    data_array(f, "points", 3, inc->xyz, nn);
    fputs("      </Points>\n      <Polys>\n"
          "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n", f);
    for (int p = 0; p < np; p++) {
        int i = p % m->nb, j = p / m->nb;
        /* LE_A, LE_B, TE_B, TE_A: a non-crossing quad */
        fprintf(f, "          %d %d %d %d\n", fv_mesh_node(m, i, j), fv_mesh_node(m, i + 1, j),
                fv_mesh_node(m, i + 1, j + 1), fv_mesh_node(m, i, j + 1));
    }
    fputs("        </DataArray>\n"
          "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n", f);
    for (int p = 0; p < np; p++)
        fprintf(f, "          %d\n", 4 * (p + 1));
    fputs("        </DataArray>\n      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n", f);
}

static int write_pvd(const fv_vtk_series *s, fv_error *err)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s.pvd", s->dir, s->base);
    FILE *f;
    int rc = fv_output_open(path, &f, err);
    if (rc)
        return rc;
    fputs("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "  <Collection>\n", f);
    for (int i = 0; i < s->n; i++)
        fprintf(f, "    <DataSet timestep=\"%.9g\" group=\"\" part=\"0\" file=\"%s_%04d.vtp\"/>\n",
                s->times[i], s->base, i);
    fputs("  </Collection>\n</VTKFile>\n", f);
    return fv_output_close(f, path, err);
}

int fv_vtk_series_hook(void *ctx, const fv_increment_info *inc, fv_error *err)
{
    fv_vtk_series *s = ctx;
    if (!s || !inc || !inc->mesh || !inc->xyz || !inc->res)
        return fv_fail(err, FV_ERR_INVALID, "fv_vtk_series_hook: NULL argument");
    if (s->n == s->cap) {
        int cap = s->cap ? 2 * s->cap : 16;
        double *t = realloc(s->times, (size_t)cap * sizeof *t);
        if (!t)
            return fv_fail(err, FV_ERR_NOMEM, "vtk series: time list");
        s->times = t;
        s->cap = cap;
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/%s_%04d.vtp", s->dir, s->base, s->n);
    FILE *f;
    int rc = fv_output_open(path, &f, err);
    if (rc)
        return rc;
    write_piece(f, inc);
    rc = fv_output_close(f, path, err);
    if (rc != FV_OK)
        return rc;
    s->times[s->n++] = inc->increment == 0 ? 0.0 : inc->ramp;
    return write_pvd(s, err);
}
