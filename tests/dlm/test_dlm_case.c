/* The case keys of the doublet lattice: flutter.mach in [0, 1), refused with
 * strip theory; the dummy root strip refused with "dlm"; errors name the
 * key. And the library's own input checks (Mach, k, mode sizes). */
#include "fvtest.h"

#include <stdio.h>
#include <string.h>

static const char *base =
    "{\"wing\": {\"regions\": [{\"root_le\": [0,%s,0], \"root_te\": [1,%s,0], \"tip_le\": [0,4,0], "
    "\"tip_te\": [1,4,0], \"n_span\": 8}], \"n_chord\": 4%s},"
    " \"reference\": {\"area\": 8, \"chord\": 1, \"span\": 8},"
    " \"flow\": {\"speed\": 10, \"density\": 1.2, \"alpha_deg\": 2},"
    " \"structure\": {\"model\": \"beam\", \"EA\": 1e9, \"GJ\": 1e5, \"EI_flap\": 1e6, \"EI_chord\": 1e8,"
    " \"mass_per_length\": 10, \"torsional_inertia\": 1},"
    " \"flutter\": {\"speeds\": {\"min\": 10, \"max\": 50, \"step\": 5}%s}}";

static int parse(const char *wing_extra, const char *flutter_extra, fv_error *err)
{
    char text[2048];
    const char *y = *wing_extra ? "0.5" : "0";
    snprintf(text, sizeof text, base, y, y, wing_extra, flutter_extra);
    fv_case c;
    int rc = fv_case_parse_json(text, &c, err);
    if (rc == FV_OK) {
        rc = fv_case_validate(&c, err);
        fv_case_free(&c);
    }
    return rc;
}

int main(void)
{
    fv_error err = {0, ""};
    FVT_CHECK(parse("", ", \"aero\": \"dlm\", \"mach\": 0.7", &err) == FV_OK);
    FVT_CHECK(parse("", ", \"aero\": \"dlm\", \"mach\": 1.0", &err) != FV_OK && strstr(err.msg, "flutter.mach"));
    FVT_CHECK(parse("", ", \"aero\": \"dlm\", \"mach\": -0.1", &err) != FV_OK && strstr(err.msg, "flutter.mach"));
    FVT_CHECK(parse("", ", \"aero\": \"strip\", \"mach\": 0.3", &err) != FV_OK && strstr(err.msg, "flutter.mach"));
    FVT_CHECK(parse("", ", \"aero\": \"dlm\", \"mach\": \"fast\"", &err) != FV_OK && strstr(err.msg, "mach"));
    FVT_CHECK(parse(", \"root_gap\": \"dummy\"", ", \"aero\": \"dlm\"", &err) != FV_OK &&
              strstr(err.msg, "flutter.aero"));
    printf("last case error: %s\n", err.msg);

    /* library checks */
    fv_case c;
    FVT_CHECK(parse("", ", \"aero\": \"dlm\"", &err) == FV_OK);
    char text[2048];
    snprintf(text, sizeof text, base, "0", "0", "", "");
    FVT_CHECK(fv_case_parse_json(text, &c, &err) == FV_OK);
    fv_mesh m;
    FVT_CHECK(fv_mesh_build(&c, &m, &err) == FV_OK);
    fv_dlm *d = NULL;
    FVT_CHECK(fv_dlm_create(NULL, &d, &err) == FV_OK);
    double w[2 * 32] = {0}, cp[2 * 32];
    FVT_CHECK(fv_dlm_pressures(d, &m, NULL, 1.0, 0.5, 0.5, 1, w, cp, &err) != FV_OK && strstr(err.msg, "mach"));
    FVT_CHECK(fv_dlm_pressures(d, &m, NULL, 0.5, -1.0, 0.5, 1, w, cp, &err) != FV_OK &&
              strstr(err.msg, "reduced frequency"));
    w[7] = 0.0 / 0.0;
    FVT_CHECK(fv_dlm_pressures(d, &m, NULL, 0.5, 0.5, 0.5, 1, w, cp, &err) != FV_OK && strstr(err.msg, "panel 3"));
    fv_modes md;
    fv_gaf g;
    FVT_CHECK(fv_modes_alloc(&md, 2, m.n_nodes - 1, &err) == FV_OK);
    FVT_CHECK(fv_gaf_alloc(&g, 2, 1, &err) == FV_OK);
    g.b_ref = 0.5;
    FVT_CHECK(fv_dlm_gaf(d, &m, NULL, &md, &g, &err) != FV_OK && strstr(err.msg, "nodes"));
    printf("last library error: %s\n", err.msg);
    fv_gaf_free(&g);
    fv_modes_free(&md);
    fv_dlm_destroy(d);
    fv_mesh_free(&m);
    fv_case_free(&c);
    return fvt_finish("dlm_case");
}
