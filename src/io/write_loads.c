/* Load files: .paout and .faout in the dissertation's layouts (what the
 * Abaqus coupler read: DLOAD pressures per element, *CLOAD lines per node and
 * dof), and CSV tables of panels, nodes and span loads for plotting, which
 * carry everything the two exchange files leave out. */
#include "flexvlm/io.h"
#include "file_out.h"

int fv_write_paout(const char *path, const fv_results *r, fv_error *err)
{
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    for (int p = 0; p < r->n_panels; p++)
        fprintf(f, "%5d, %+.16e\n", p + 1, r->panel_dp[p]);
    return fvio_close(f, path, err);
}

int fv_write_faout(const char *path, const fv_results *r, fv_error *err)
{
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    for (int d = 0; d < 3; d++)
        for (int n = 0; n < r->n_nodes; n++)
            fprintf(f, "%5d, %d, %+.16e\n", n + 1, d + 1, r->node_force[3 * n + d]);
    return fvio_close(f, path, err);
}

int fv_write_panels_csv(const char *path, const fv_mesh *m, const fv_results *r, fv_error *err)
{
    if (m->n_panels != r->n_panels)
        return fv_fail(err, FV_ERR_INVALID, "%s: results have %d panels, the mesh %d", path, r->n_panels, m->n_panels);
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    fprintf(f, "panel,i,j,dp,dcp,fx,fy,fz,px,py,pz,nx,ny,nz\n");
    for (int p = 0; p < r->n_panels; p++) {
        const double *F = r->panel_force + 3 * p, *P = r->panel_point + 3 * p, *N = r->panel_normal + 3 * p;
        fprintf(f, "%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p + 1,
                p % m->nb + 1, p / m->nb + 1, r->panel_dp[p], r->panel_dcp[p], F[0], F[1], F[2], P[0], P[1], P[2],
                N[0], N[1], N[2]);
    }
    return fvio_close(f, path, err);
}

int fv_write_nodes_csv(const char *path, const fv_mesh *m, const double *xyz, const fv_results *r, fv_error *err)
{
    if (m->n_nodes != r->n_nodes)
        return fv_fail(err, FV_ERR_INVALID, "%s: results have %d nodes, the mesh %d", path, r->n_nodes, m->n_nodes);
    if (!xyz)
        xyz = m->xyz;
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    fprintf(f, "node,x,y,z,fx,fy,fz\n");
    for (int n = 0; n < m->n_nodes; n++) {
        const double *X = xyz + 3 * n, *F = r->node_force + 3 * n;
        fprintf(f, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", n + 1, X[0], X[1], X[2], F[0], F[1], F[2]);
    }
    return fvio_close(f, path, err);
}

int fv_write_span_csv(const char *path, const fv_results *r, fv_error *err)
{
    FILE *f;
    int rc = fvio_open(path, &f, err);
    if (rc)
        return rc;
    fprintf(f, "y,chord,cl,cl_span,cl_chord,load,cdi,alpha_i_deg,alpha_eff_deg\n");
    for (int i = 0; i < r->n_strips; i++)
        fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r->strip_y[i], r->strip_chord[i],
                r->strip_cl[i], r->strip_cl_span[i], r->strip_cl_chord[i], r->strip_load[i], r->strip_cdi[i],
                r->strip_alpha_i_deg[i], r->strip_alpha_eff_deg[i]);
    return fvio_close(f, path, err);
}
