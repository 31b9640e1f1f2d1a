/* Mesher: Appendix A numbering, panel corners, the elastic-axis node row on
 * the axis, shared junction chords, root nodes, and the panel areas summing
 * to the planform area of trapezoidal regions. */
#include "fvtest.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void set3(double *p, double x, double y, double z) { p[0] = x; p[1] = y; p[2] = z; }

/* Two trapezoidal regions with a crank at y = 1, swept, with an elastic axis
 * at 40 % chord of root and tip of each region. */
static void cranked_case(fv_case *c, int with_ea)
{
    fv_case_init(c);
    c->n_regions = 2;
    c->regions = calloc(2, sizeof *c->regions);
    fv_region *a = &c->regions[0], *b = &c->regions[1];
    set3(a->root_le, 0.0, 0.2, 0.0); set3(a->root_te, 1.5, 0.2, 0.0);
    set3(a->tip_le, 0.3, 1.0, 0.0);  set3(a->tip_te, 1.3, 1.0, 0.0);
    a->n_span = 4;
    set3(b->root_le, 0.3, 1.0, 0.0); set3(b->root_te, 1.3, 1.0, 0.0);
    set3(b->tip_le, 0.8, 3.0, 0.0);  set3(b->tip_te, 1.4, 3.0, 0.0);
    b->n_span = 6;
    if (with_ea) {
        fv_region *g[2] = { a, b };
        for (int r = 0; r < 2; r++) {
            a = g[r];
            a->has_elastic_axis = 1;
            for (int k = 0; k < 3; k++) {
                a->ea_root[k] = a->root_le[k] + 0.4 * (a->root_te[k] - a->root_le[k]);
                a->ea_tip[k] = a->tip_le[k] + 0.4 * (a->tip_te[k] - a->tip_le[k]);
            }
        }
        /* The junction points must agree exactly between regions. */
        memcpy(g[1]->ea_root, g[0]->ea_tip, sizeof g[1]->ea_root);
    }
    c->n_chord = 6;
    c->s_ref = 2.0; c->c_ref = 1.0; c->b_ref = 6.0;
    c->flow.speed = 10.0; c->flow.density = 1.225; c->flow.alpha_deg = 2.0;
}

static double quad_area(const double *p0, const double *p1, const double *p2, const double *p3)
{
    /* Half the cross product of the diagonals: exact for planar quads. */
    double d1[3], d2[3], n[3];
    for (int k = 0; k < 3; k++) { d1[k] = p3[k] - p0[k]; d2[k] = p2[k] - p1[k]; }
    n[0] = d1[1] * d2[2] - d1[2] * d2[1];
    n[1] = d1[2] * d2[0] - d1[0] * d2[2];
    n[2] = d1[0] * d2[1] - d1[1] * d2[0];
    return 0.5 * sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

static double trapezoid_area(const fv_region *g)
{
    double cr = g->root_te[0] - g->root_le[0], ct = g->tip_te[0] - g->tip_le[0];
    return 0.5 * (cr + ct) * (g->tip_le[1] - g->root_le[1]);
}

static void test_numbering(void)
{
    fv_case c;
    cranked_case(&c, 0);
    fv_mesh m;
    fv_error e;
    FVT_CHECK(fv_mesh_build(&c, &m, &e) == FV_OK);
    FVT_CHECK(m.nb == 10 && m.npc == 6);
    FVT_CHECK(m.n_nodes == 11 * 7 && m.n_panels == 60);
    FVT_CHECK(m.ea_row == -1);
    FVT_CHECK(fv_mesh_node(&m, 3, 2) == 3 + 2 * 11);
    /* Panel (i, j) = i + j nb; corners LE_A, LE_B, TE_A, TE_B. */
    int cr[4];
    fv_mesh_panel_corners(&m, 7 + 3 * 10, cr);
    FVT_CHECK(cr[0] == 7 + 3 * 11 && cr[1] == 8 + 3 * 11 && cr[2] == 7 + 4 * 11 && cr[3] == 8 + 4 * 11);
    fv_mesh_panel_corners(&m, 0, cr);
    FVT_CHECK(cr[0] == 0 && cr[1] == 1 && cr[2] == 11 && cr[3] == 12);
    /* Row 0 is the leading edge, row npc the trailing edge, from root to tip. */
    FVT_CHECK(memcmp(m.xyz, c.regions[0].root_le, 3 * sizeof(double)) == 0);
    FVT_CHECK(memcmp(m.xyz + 3 * fv_mesh_node(&m, 10, 0), c.regions[1].tip_le, 3 * sizeof(double)) == 0);
    FVT_CHECK(memcmp(m.xyz + 3 * fv_mesh_node(&m, 0, 6), c.regions[0].root_te, 3 * sizeof(double)) == 0);
    FVT_CHECK(memcmp(m.xyz + 3 * fv_mesh_node(&m, 10, 6), c.regions[1].tip_te, 3 * sizeof(double)) == 0);
    /* The junction chord (i = 4) is shared: region 1's root points exactly. */
    FVT_CHECK(memcmp(m.xyz + 3 * fv_mesh_node(&m, 4, 0), c.regions[1].root_le, 3 * sizeof(double)) == 0);
    FVT_CHECK(memcmp(m.xyz + 3 * fv_mesh_node(&m, 4, 6), c.regions[1].root_te, 3 * sizeof(double)) == 0);
    /* Spanwise uniform: strip 5 (region 1, k = 1) at y = 1 + 2/6. */
    FVT_NEAR(m.xyz[3 * fv_mesh_node(&m, 5, 3) + 1], 1.0 + 2.0 / 6.0, 1e-15);
    /* Chordwise uniform on the root: node (0, 2) at x = 1.5 * 2/6. */
    FVT_NEAR(m.xyz[3 * fv_mesh_node(&m, 0, 2)], 0.5, 1e-15);
    for (int i = 0; i < 10; i++)
        FVT_CHECK(m.strip_region[i] == (i < 4 ? 0 : 1));
    FVT_CHECK(m.n_root == 7);
    for (int j = 0; j < m.n_root; j++) {
        FVT_CHECK(m.root_nodes[j] == j * 11);
        FVT_NEAR(m.xyz[3 * m.root_nodes[j] + 1], 0.2, 0.0);
    }
    /* Panel areas sum to the planform area. */
    double area = 0.0;
    for (int p = 0; p < m.n_panels; p++) {
        fv_mesh_panel_corners(&m, p, cr);
        area += quad_area(m.xyz + 3 * cr[0], m.xyz + 3 * cr[1], m.xyz + 3 * cr[2], m.xyz + 3 * cr[3]);
    }
    FVT_REL(area, trapezoid_area(&c.regions[0]) + trapezoid_area(&c.regions[1]), 1e-12);

    fv_mesh m2;
    FVT_CHECK(fv_mesh_copy(&m2, &m, &e) == FV_OK);
    FVT_CHECK(m2.n_nodes == m.n_nodes && memcmp(m2.xyz, m.xyz, 3 * sizeof(double) * m.n_nodes) == 0);
    FVT_CHECK(memcmp(m2.strip_region, m.strip_region, sizeof(int) * m.nb) == 0);
    fv_mesh_free(&m2);
    fv_mesh_free(&m);
    fv_case_free(&c);
}

static double dist_to_line(const double *p, const double *a, const double *b)
{
    double d[3], u[3], t, o = 0.0, uu = 0.0;
    for (int k = 0; k < 3; k++) { d[k] = p[k] - a[k]; u[k] = b[k] - a[k]; uu += u[k] * u[k]; }
    t = (d[0] * u[0] + d[1] * u[1] + d[2] * u[2]) / uu;
    for (int k = 0; k < 3; k++) o += (d[k] - t * u[k]) * (d[k] - t * u[k]);
    return sqrt(o);
}

static void test_elastic_axis(void)
{
    fv_case c;
    cranked_case(&c, 1);
    fv_mesh m;
    fv_error e;
    FVT_CHECK(fv_mesh_build(&c, &m, &e) == FV_OK);
    FVT_CHECK(m.ea_row == 3);
    /* Root and tip EA points are nodes, bit for bit. */
    FVT_CHECK(memcmp(m.xyz + 3 * fv_mesh_node(&m, 0, 3), c.regions[0].ea_root, 3 * sizeof(double)) == 0);
    FVT_CHECK(memcmp(m.xyz + 3 * fv_mesh_node(&m, 4, 3), c.regions[0].ea_tip, 3 * sizeof(double)) == 0);
    FVT_CHECK(memcmp(m.xyz + 3 * fv_mesh_node(&m, 10, 3), c.regions[1].ea_tip, 3 * sizeof(double)) == 0);
    /* Every node of the row lies on its region's axis line. */
    for (int i = 0; i <= m.nb; i++) {
        const fv_region *g = &c.regions[i <= 4 ? 0 : 1];
        FVT_NEAR(dist_to_line(m.xyz + 3 * fv_mesh_node(&m, i, 3), g->ea_root, g->ea_tip), 0.0, 1e-15);
    }
    /* Ahead of the axis: uniform in 3 parts of 0.4 c; behind: 3 parts of 0.6 c. */
    FVT_NEAR(m.xyz[3 * fv_mesh_node(&m, 0, 1)], 1.5 * 0.4 / 3.0, 1e-15);
    FVT_NEAR(m.xyz[3 * fv_mesh_node(&m, 0, 4)], 1.5 * (0.4 + 0.6 / 3.0), 1e-15);
    fv_mesh_free(&m);

    c.n_chord = 5; /* odd with an elastic axis */
    FVT_CHECK(fv_mesh_build(&c, &m, &e) == FV_ERR_INVALID && strstr(e.msg, "wing.n_chord"));
    fv_case_free(&c);
}

static void test_cosine_and_dihedral(void)
{
    fv_case c;
    fv_case_init(&c);
    c.n_regions = 1;
    c.regions = calloc(1, sizeof *c.regions);
    double d = 30.0 * 3.14159265358979323846 / 180.0;
    set3(c.regions[0].root_le, 0, 0, 0); set3(c.regions[0].root_te, 1, 0, 0);
    set3(c.regions[0].tip_le, 0, 2 * cos(d), 2 * sin(d)); set3(c.regions[0].tip_te, 1, 2 * cos(d), 2 * sin(d));
    c.regions[0].n_span = 8;
    c.n_chord = 4;
    c.s_ref = 4; c.c_ref = 1; c.b_ref = 4;
    c.flow.speed = 10; c.flow.density = 1.225; c.flow.alpha_deg = 1;
    c.solver.span_spacing = FV_SPACING_COSINE;
    fv_mesh m;
    fv_error e;
    FVT_CHECK(fv_mesh_build(&c, &m, &e) == FV_OK);
    /* Cosine spacing: node k at s = (1 - cos(pi k / n)) / 2 along the 2 m edge. */
    for (int k = 0; k <= 8; k++) {
        const double *p = m.xyz + 3 * fv_mesh_node(&m, k, 2);
        double s = 0.5 * (1.0 - cos(3.14159265358979323846 * k / 8.0));
        FVT_NEAR(sqrt(p[1] * p[1] + p[2] * p[2]), 2.0 * s, 1e-14);
        FVT_NEAR(p[0], 0.5, 1e-15);
    }
    /* Area along the dihedral is c times the true semi-span, 2 m^2. */
    double area = 0.0;
    int cr[4];
    for (int p = 0; p < m.n_panels; p++) {
        fv_mesh_panel_corners(&m, p, cr);
        area += quad_area(m.xyz + 3 * cr[0], m.xyz + 3 * cr[1], m.xyz + 3 * cr[2], m.xyz + 3 * cr[3]);
    }
    FVT_REL(area, 2.0, 1e-12);
    fv_mesh_free(&m);
    fv_case_free(&c);
}

int main(void)
{
    test_numbering();
    test_elastic_axis();
    test_cosine_and_dihedral();
    return fvt_finish("test_mesher");
}
