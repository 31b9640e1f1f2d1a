/* The CalculiX client's structural items for the section loads carry the
 * weight its deck carries: case gravity times calculix.gravity_scale (the
 * flexvlm-ccx --gravity-scale option). Before, the section loads took the
 * case's weight whatever the scale. On examples/ae249_flexible_ccx.json
 * (shell weight and a tip mass, no point loads): the summed z force is the
 * case's weight (-(rho t S g + m g)) x scale. Needs the ccx program (found at create), runs
 * no analysis. */
#include "fvccx.h"
#include "fvtest.h"

#include <math.h>
#include <stdlib.h>

static double items_fz(const fv_case *c, const fv_mesh *m, double scale, int *count)
{
    fvccx_options o;
    fvccx_options_init(&o);
    o.gravity_scale = scale;
    fv_structure_solver st;
    fv_error e = {0, ""};
    double fz = NAN;
    if (fvccx_structure_create(c, m, &o, &st, &e) != FV_OK) {
        printf("create: %s\n", e.msg);
        FVT_CHECK(0);
        return fz;
    }
    FVT_CHECK(st.section_items != NULL);
    int n = 0;
    FVT_CHECK(st.section_items(st.ctx, c, m, NULL, 1.0, NULL, 0, &n, &e) == FV_OK && n > 0);
    fv_section_item *it = calloc((size_t)n, sizeof *it);
    FVT_CHECK(st.section_items(st.ctx, c, m, NULL, 1.0, it, n, &n, &e) == FV_OK);
    fz = 0.0;
    for (int k = 0; k < n; k++)
        fz += it[k].force[2];
    *count = n;
    free(it);
    st.destroy(st.ctx);
    return fz;
}

int main(void)
{
    fv_case c;
    fv_mesh m;
    fv_error e = {0, ""};
    FVT_CHECK(fvt_case_mesh("examples/ae249_flexible_ccx.json", &c, &m) == 0);
    FVT_CHECK(c.structure.n_point_loads == 0 && c.structure.n_point_masses == 1);
    /* the case's weight as the default items give it (its value against
     * rho t S g + m g: test_section_loads_coupled) */
    int n0 = 0;
    FVT_CHECK(fv_section_structure_items(&c, &m, NULL, 1.0, 1.0, NULL, 0, &n0, &e) == FV_OK);
    fv_section_item *it0 = calloc((size_t)n0, sizeof *it0);
    FVT_CHECK(fv_section_structure_items(&c, &m, NULL, 1.0, 1.0, it0, n0, &n0, &e) == FV_OK);
    double w = 0.0;
    for (int k = 0; k < n0; k++)
        w -= it0[k].force[2];
    free(it0);
    FVT_CHECK(w > 0.0);
    const double scale[] = {1.0, 0.25, 0.0};
    for (int k = 0; k < 3; k++) {
        int n = 0;
        double fz = items_fz(&c, &m, scale[k], &n);
        printf("gravity_scale %.2f: %d items, sum Fz %.12g N (expected %.12g)\n", scale[k], n, fz, -w * scale[k]);
        FVT_CHECK(n == m.n_panels + 1);
        FVT_NEAR(fz, -w * scale[k], 1e-12 * w);
    }
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("test_ccx_section_items");
}
