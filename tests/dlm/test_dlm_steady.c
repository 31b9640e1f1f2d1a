/* The doublet lattice at k -> 0 against the steady vortex-lattice solver of
 * the same lattice (planar and 30 deg dihedral), the continuity of the
 * incremental kernel as k -> 0, and the symmetric half-model (mirror image)
 * against the explicit full-span lattice at k > 0 with dihedral (which
 * exercises the nonplanar terms between the two semi-wings). */
#include "fvtest.h"
#include "wing_cases.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEG (3.14159265358979323846 / 180.0)

/* Rigid pitch about the y axis, per radian: phi = (z, 0, -x). */
static void pitch_mode(const fv_mesh *m, fv_modes *md)
{
    fv_error err;
    fv_modes_alloc(md, 1, m->n_nodes, &err);
    md->omega[0] = md->gen_mass[0] = 1.0;
    for (int k = 0; k < m->n_nodes; k++) {
        md->shape[3 * k] = m->xyz[3 * k + 2];
        md->shape[3 * k + 2] = -m->xyz[3 * k];
    }
}

static int dlm_dcp(fv_dlm *d, const fv_mesh *m, const fv_modes *md, double mach, double k,
                   double b, double *dcp)
{
    fv_error err = {0, ""};
    double *w = malloc(sizeof(double) * 2 * m->n_panels);
    int rc = fv_dlm_mode_downwash(m, NULL, md, k, b, w, &err);
    if (!rc)
        rc = fv_dlm_pressures(d, m, NULL, mach, k, b, 1, w, dcp, &err);
    if (rc)
        printf("error: %s\n", err.msg);
    free(w);
    return rc;
}

/* k = 0 equals the steady solver (dCp = 2 Gamma / (V c) per unit sin alpha),
 * and k = 1e-6 is within 1e-5 of it. */
static void steady_case(const char *name, fv_case *c)
{
    fv_results r;
    FVT_CHECK(wc_solve(c, &r) == FV_OK);
    fv_mesh m;
    fv_error err;
    FVT_CHECK(fv_mesh_build(c, &m, &err) == FV_OK);
    fv_modes md;
    pitch_mode(&m, &md);
    fv_dlm *d = NULL;
    FVT_CHECK(fv_dlm_create(NULL, &d, &err) == FV_OK);
    int n = m.n_panels;
    double *d0 = malloc(sizeof(double) * 2 * n), *d1 = malloc(sizeof(double) * 2 * n);
    FVT_CHECK(dlm_dcp(d, &m, &md, 0.0, 0.0, 1.0, d0) == FV_OK);
    FVT_CHECK(dlm_dcp(d, &m, &md, 0.0, 1e-6, 1.0, d1) == FV_OK);
    double sa = sin(c->flow.alpha_deg * DEG), V = c->flow.speed;
    double worst0 = 0.0, worst1 = 0.0, scale = 0.0;
    for (int p = 0; p < n; p++)
        scale = fmax(scale, fabs(d0[2 * p]));
    for (int p = 0; p < n; p++) {
        double cm = (c->regions[0].root_te[0] - c->regions[0].root_le[0]) / c->n_chord;
        double vlm = 2.0 * r.gamma[p] / (V * cm * sa);
        worst0 = fmax(worst0, fabs(d0[2 * p] - vlm) / scale + fabs(d0[2 * p + 1]) / scale);
        worst1 = fmax(worst1, hypot(d1[2 * p] - d0[2 * p], d1[2 * p + 1] - d0[2 * p + 1]) / scale);
    }
    printf("%s: k = 0 vs steady VLM: max |diff| / max |dCp| = %.2e; k = 1e-6 vs k = 0: %.2e\n", name,
           worst0, worst1);
    FVT_CHECK(worst0 < 1e-10);
    FVT_CHECK(worst1 < 1e-5);
    free(d0);
    free(d1);
    fv_dlm_destroy(d);
    fv_modes_free(&md);
    fv_mesh_free(&m);
    fv_results_free(&r);
}

/* Symmetric half-model with the mirror image vs the full-span lattice. */
static void mirror_vs_full(double dihedral_deg, double mach, double k)
{
    const double chord = 1.0, semi = 2.0;
    const int npc = 4, ns = 6;
    fv_case half;
    wc_rect(&half, chord, semi, dihedral_deg, npc, ns, 2.0, 4.0, 1.0, 4.0);
    fv_mesh mh, mf;
    fv_error err = {0, ""};
    FVT_CHECK(fv_mesh_build(&half, &mh, &err) == FV_OK);
    /* full span: the half mesh and its mirror image as one lattice */
    memset(&mf, 0, sizeof mf);
    mf.nb = 2 * ns;
    mf.npc = npc;
    mf.n_nodes = (mf.nb + 1) * (npc + 1);
    mf.n_panels = mf.nb * npc;
    mf.ea_row = -1;
    mf.xyz = malloc(sizeof(double) * 3 * mf.n_nodes);
    for (int j = 0; j <= npc; j++)
        for (int i = 0; i <= mf.nb; i++) {
            int src = i >= ns ? fv_mesh_node(&mh, i - ns, j) : fv_mesh_node(&mh, ns - i, j);
            double *o = mf.xyz + 3 * fv_mesh_node(&mf, i, j);
            o[0] = mh.xyz[3 * src];
            o[1] = i >= ns ? mh.xyz[3 * src + 1] : -mh.xyz[3 * src + 1];
            o[2] = mh.xyz[3 * src + 2];
        }
    fv_modes a, b;
    pitch_mode(&mh, &a);
    pitch_mode(&mf, &b);
    fv_dlm_options o;
    fv_dlm_options_default(&o);
    fv_dlm *dh = NULL, *df = NULL;
    FVT_CHECK(fv_dlm_create(&o, &dh, &err) == FV_OK);
    o.mirror = 0;
    FVT_CHECK(fv_dlm_create(&o, &df, &err) == FV_OK);
    double *ch = malloc(sizeof(double) * 2 * mh.n_panels), *cf = malloc(sizeof(double) * 2 * mf.n_panels);
    FVT_CHECK(dlm_dcp(dh, &mh, &a, mach, k, 0.5, ch) == FV_OK);
    FVT_CHECK(dlm_dcp(df, &mf, &b, mach, k, 0.5, cf) == FV_OK);
    double worst = 0.0, scale = 0.0;
    for (int j = 0; j < npc; j++)
        for (int i = 0; i < ns; i++) {
            int ph = i + j * ns, pf = (ns + i) + j * (2 * ns), pl = (ns - 1 - i) + j * (2 * ns);
            double complex vh = ch[2 * ph] + I * ch[2 * ph + 1];
            double complex vr = cf[2 * pf] + I * cf[2 * pf + 1];
            double complex vl = cf[2 * pl] + I * cf[2 * pl + 1];
            scale = fmax(scale, cabs(vh));
            worst = fmax(worst, fmax(cabs(vh - vr), cabs(vh - vl)));
        }
    printf("mirror vs full span (dihedral %g deg, M %g, k %g): max |diff| / max |dCp| = %.2e\n",
           dihedral_deg, mach, k, worst / scale);
    FVT_CHECK(worst / scale < 1e-9);
    free(ch);
    free(cf);
    fv_dlm_destroy(dh);
    fv_dlm_destroy(df);
    fv_modes_free(&a);
    fv_modes_free(&b);
    fv_mesh_free(&mh);
    free(mf.xyz);
    fv_case_free(&half);
}

int main(void)
{
    fv_case c;
    wc_garner(&c);
    steady_case("Garner AR 2, 10 x 20", &c);
    fv_case_free(&c);
    wc_saunders(&c, 30.0);
    steady_case("Saunders AR 4, dihedral 30 deg, 10 x 20", &c);
    fv_case_free(&c);
    mirror_vs_full(0.0, 0.0, 0.5);
    mirror_vs_full(30.0, 0.0, 0.5);
    mirror_vs_full(30.0, 0.6, 1.0);
    return fvt_finish("dlm_steady");
}
