/* Inputs the mapping refuses, each with the code and a message that names
 * the cause: options out of range (naming the mapping.* field), too few
 * points, non-finite coordinates, duplicate structural points, a collinear
 * set for the splines (a beam line is fine for beam and nearest), a box's
 * skins that coincide in the plate spline's plane, an aero point far from
 * the structure (naming the point and its distance), a Wendland support that
 * leaves an aero point uncovered; and the method and kernel names. */
#include "fvtest.h"
#include "map_sets.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { PX = 21, PY = 8, NP = PX * PY, NA = 12 };

static double plate[3 * NP], aero[3 * NA];

/* create with o (NULL = defaults) and expect code and every needle */
static void expect(const char *what, const fv_mapping_options *o, int ns, const double *xs, int na, const double *xa,
                   int code, const char *needle1, const char *needle2)
{
    fv_mapping *m = (fv_mapping *)&m; /* any non-NULL: create must clear it */
    fv_error err;
    fv_error_clear(&err);
    int rc = fv_mapping_create(o, ns, xs, na, xa, &m, &err);
    int ok = rc == code && (rc == FV_OK) == (m != NULL) && (!needle1 || strstr(err.msg, needle1)) &&
             (!needle2 || strstr(err.msg, needle2));
    printf("%-40s -> %s: %s\n", what, fv_code_name(rc), err.msg);
    FVT_CHECK(ok);
    if (rc == FV_OK)
        fv_mapping_destroy(m);
}

int main(void)
{
    ms_plate(PX, PY, 4.0, 1.0, 0.0, 0.0, plate);
    for (int j = 0; j < NA; j++) {
        aero[3 * j] = 0.1 + 0.3 * j;
        aero[3 * j + 1] = 0.37;
        aero[3 * j + 2] = 0.0;
    }
    fv_mapping_options o;
    fv_mapping_options_default(&o);
    FVT_CHECK(o.method == FV_MAP_RBF && o.kernel == FV_RBF_AUTO && o.dense_max == 4000 && o.support_radius == 0 &&
              o.max_distance == 0);
    /* a good set first */
    fv_mapping *m = NULL;
    fv_error err;
    FVT_CHECK(fv_mapping_create(NULL, NP, plate, NA, aero, &m, &err) == FV_OK);
    fv_mapping_destroy(m);
    fv_mapping_destroy(NULL);

    fv_mapping_options b = o;
    b.method = (fv_map_method)9;
    expect("method 9", &b, NP, plate, NA, aero, FV_ERR_INVALID, "mapping.method", NULL);
    b = o;
    b.kernel = (fv_rbf_kernel)7;
    expect("kernel 7", &b, NP, plate, NA, aero, FV_ERR_INVALID, "mapping.kernel", NULL);
    b = o;
    b.support_radius = -0.1;
    expect("support radius -0.1", &b, NP, plate, NA, aero, FV_ERR_INVALID, "mapping.support_radius", NULL);
    b.support_radius = NAN;
    expect("support radius nan", &b, NP, plate, NA, aero, FV_ERR_INVALID, "mapping.support_radius", NULL);
    b = o;
    b.dense_max = -1;
    expect("dense_max -1", &b, NP, plate, NA, aero, FV_ERR_INVALID, "mapping.dense_max", NULL);
    b = o;
    b.max_distance = NAN;
    expect("max_distance nan", &b, NP, plate, NA, aero, FV_ERR_INVALID, "mapping.max_distance", NULL);

    /* sizes */
    expect("rbf with 2 points", &o, 2, plate, NA, aero, FV_ERR_INVALID, "2 structural points", "at least 3");
    b = o;
    b.method = FV_MAP_IPS;
    expect("ips with 2 points", &b, 2, plate, NA, aero, FV_ERR_INVALID, "at least 3", NULL);
    b.method = FV_MAP_NEAREST;
    expect("nearest with 0 points", &b, 0, plate, NA, aero, FV_ERR_INVALID, "at least 1", NULL);
    expect("no aero points", &o, NP, plate, 0, aero, FV_ERR_INVALID, "aero points", NULL);
    expect("NULL structural points", &o, NP, NULL, NA, aero, FV_ERR_INVALID, "NULL structural", NULL);

    /* non-finite coordinates */
    double bad[3 * NP];
    memcpy(bad, plate, sizeof bad);
    bad[3 * 5 + 1] = NAN;
    expect("NaN structural coordinate", &o, NP, bad, NA, aero, FV_ERR_INVALID, "structural point 5", "y = nan");
    double bada[3 * NA];
    memcpy(bada, aero, sizeof bada);
    bada[3 * 3 + 2] = INFINITY;
    expect("inf aero coordinate", &o, NP, plate, NA, bada, FV_ERR_INVALID, "aero point 3", "z = inf");

    /* duplicate structural points: every method */
    memcpy(bad, plate, sizeof bad);
    for (int k = 0; k < 3; k++)
        bad[3 * 40 + k] = plate[3 * 12 + k];
    for (int meth = 0; meth < 4; meth++) {
        b = o;
        b.method = (fv_map_method)meth;
        b.max_distance = -1;
        char what[64];
        snprintf(what, sizeof what, "duplicate points, %s", fv_map_method_name(b.method));
        expect(what, &b, NP, bad, NA, aero, FV_ERR_GEOMETRY, "structural points 12 and 40 coincide", NULL);
    }

    /* collinear: refused by the splines, fine for beam and nearest */
    double line[3 * 11];
    for (int k = 0; k < 11; k++) {
        line[3 * k] = 0.4 * k;
        line[3 * k + 1] = 0.3 + 0.01 * k;
        line[3 * k + 2] = 0.02 * k;
    }
    expect("collinear, rbf tps", &o, 11, line, NA, aero, FV_ERR_GEOMETRY, "collinear", NULL);
    b = o;
    b.kernel = FV_RBF_WENDLAND_C2;
    expect("collinear, rbf wendland", &b, 11, line, NA, aero, FV_ERR_GEOMETRY, "collinear", NULL);
    b = o;
    b.method = FV_MAP_IPS;
    expect("collinear, ips", &b, 11, line, NA, aero, FV_ERR_GEOMETRY, "collinear", NULL);
    b.method = FV_MAP_BEAM;
    expect("collinear, beam", &b, 11, line, NA, aero, FV_OK, NULL, NULL);
    b.method = FV_MAP_NEAREST;
    expect("collinear, nearest", &b, 11, line, NA, aero, FV_OK, NULL, NULL);

    /* two points 5e-10 m (1.2e-10 of the diagonal) apart: past the duplicate
     * test, but numerically singular systems */
    memcpy(bad, plate, sizeof bad);
    bad[3 * 40] = plate[3 * 39] + 5e-10;
    bad[3 * 40 + 1] = plate[3 * 39 + 1];
    b = o;
    b.kernel = FV_RBF_TPS;
    expect("nearly coincident points, tps", &b, NP, bad, NA, aero, FV_ERR_SINGULAR, "numerically singular", NULL);
    b.kernel = FV_RBF_WENDLAND_C2;
    b.support_radius = 0.5;
    expect("nearly coincident points, wendland", &b, NP, bad, NA, aero, FV_ERR_SINGULAR, "numerically singular",
           NULL);

    /* a dense spline too large for memory: refused before allocating */
    {
        enum { GX = 160, GY = 100, NG = GX * GY };
        static double big[3 * NG];
        ms_plate(GX, GY, 16.0, 1.0, 0.0, 0.0, big);
        b = o;
        b.kernel = FV_RBF_TPS;
        expect("tps on 16 000 points", &b, NG, big, NA, aero, FV_ERR_LIMIT, "mapping.kernel", "GB (limit 2)");
        b.method = FV_MAP_IPS;
        expect("ips on 16 000 points", &b, NG, big, NA, aero, FV_ERR_LIMIT, "mapping.method",
               "use method rbf with the Wendland");
    }

    /* the plate spline sees a wing box's two skins as one plane */
    int nbox = ms_box(9, 4, 3, 4.0, 1.0, 0.1, NULL);
    double box[3 * 200];
    ms_box(9, 4, 3, 4.0, 1.0, 0.1, box);
    b = o;
    b.method = FV_MAP_IPS;
    expect("ips on a wing box", &b, nbox, box, NA, aero, FV_ERR_GEOMETRY, "coincide in the plane", NULL);
    expect("rbf on the same box", &o, nbox, box, NA, aero, FV_OK, NULL, NULL);

    /* an aero point far off: auto limit 10 % of the larger diagonal, here the
     * aero set's with that point (4.61 m) */
    double far[3 * NA];
    memcpy(far, aero, sizeof far);
    far[3 * 7] = 2.0;
    far[3 * 7 + 1] = 0.0;
    far[3 * 7 + 2] = 3.2;
    expect("aero point 3.2 m off", &o, NP, plate, NA, far, FV_ERR_GEOMETRY, "aero point 7 is 3.2 m", "limit 0.461 m");
    b = o;
    b.max_distance = 5.0;
    expect("... with max_distance 5", &b, NP, plate, NA, far, FV_OK, NULL, NULL);
    b.max_distance = 1.0;
    expect("... with max_distance 1", &b, NP, plate, NA, far, FV_ERR_GEOMETRY, "aero point 7 is 3.2 m", "limit 1 m");
    b.max_distance = -1;
    expect("... with no check", &b, NP, plate, NA, far, FV_OK, NULL, NULL);

    /* a Wendland support smaller than an aero point's distance */
    double lifted[3 * NA];
    memcpy(lifted, aero, sizeof lifted);
    lifted[3 * 4 + 2] = 0.15;
    b = o;
    b.kernel = FV_RBF_WENDLAND_C2;
    b.support_radius = 0.12;
    expect("support radius below an aero distance", &b, NP, plate, NA, lifted, FV_ERR_INVALID,
           "mapping.support_radius: 0.12 m leaves aero point 4", NULL);

    /* names */
    const char *mn[] = {"rbf", "ips", "nearest", "beam"}, *kn[] = {"auto", "tps", "wendland"};
    for (int i = 0; i < 4; i++)
        FVT_CHECK(fv_map_method_from_name(mn[i]) == i && strcmp(fv_map_method_name((fv_map_method)i), mn[i]) == 0);
    for (int i = 0; i < 3; i++)
        FVT_CHECK(fv_rbf_kernel_from_name(kn[i]) == i && strcmp(fv_rbf_kernel_name((fv_rbf_kernel)i), kn[i]) == 0);
    FVT_CHECK(fv_map_method_from_name("spline") == -1 && fv_map_method_from_name(NULL) == -1);
    FVT_CHECK(fv_rbf_kernel_from_name("gauss") == -1);
    /* NULL arguments of the apply functions */
    FVT_CHECK(fv_mapping_create(&o, NP, plate, NA, aero, &m, &err) == FV_OK);
    double u[3 * NP] = {0}, ua[3 * NA];
    FVT_CHECK(fv_mapping_displace(m, NULL, ua, &err) == FV_ERR_INVALID && strstr(err.msg, "u_struct"));
    FVT_CHECK(fv_mapping_forces(m, ua, NULL, &err) == FV_ERR_INVALID && strstr(err.msg, "f_struct"));
    FVT_CHECK(fv_mapping_displace(m, u, ua, &err) == FV_OK);
    fv_mapping_destroy(m);
    return fvt_finish("mapping errors");
}
