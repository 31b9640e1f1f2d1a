/* The one flow rule and the one flow mapping: fv_flow_check names each
 * field under the caller's path and judges the fields in its documented
 * order; idl/flexvlm_flow_map.c carries alpha, speed, density and Mach
 * between fv_flow and the LoadsRequest bit for bit (checked
 * against field names written here, not the map's table) and leaves
 * sideslip and cd0 the case's; the in-tree _validated entries build the
 * mesh and solver the public ones build from a validated case, to the bit. */
#include "flexvlm_flow_map.h"
#include "flexvlm_intree/validated.h"
#include "fvtest.h"

#include <math.h>
#include <string.h>

static void refused(const fv_flow *f, const char *path, const char *key)
{
    fv_error e;
    fv_error_clear(&e);
    FVT_CHECK(fv_flow_check(f, path, &e) == FV_ERR_INVALID && strstr(e.msg, key) == e.msg);
    if (strstr(e.msg, key) != e.msg)
        fprintf(stderr, "  want \"%s...\", got \"%s\"\n", key, e.msg);
}

static void check_rule(void)
{
    const fv_flow ok = {.speed = 50, .density = 1.2, .alpha_deg = 4, .beta_deg = 0, .cd0 = 0.01, .mach = 0.3};
    fv_error e;
    FVT_CHECK(fv_flow_check(&ok, "flow", &e) == FV_OK);
    fv_flow f = ok;
    f.speed = -1;
    refused(&f, "flow", "flow.speed:");
    f = ok;
    f.density = NAN;
    refused(&f, "req", "req.density:");
    f = ok;
    f.alpha_deg = 90;
    refused(&f, "flow", "flow.alpha_deg: must lie in (-90, 90)");
    f.alpha_deg = NAN;
    refused(&f, "flow", "flow.alpha_deg:");
    f = ok;
    f.beta_deg = 1;
    refused(&f, "flow", "flow.beta_deg:");
    f = ok;
    f.mach = 1;
    refused(&f, "flow", "flow.mach: 1 is not subsonic");
    f = ok;
    f.cd0 = -0.1;
    refused(&f, "flow", "flow.cd0: must be a finite number >= 0");
    /* the order: dynamic pressure, alpha, sideslip, Mach, cd0 */
    f = (fv_flow){.speed = 0, .density = 1, .alpha_deg = 99, .beta_deg = 1, .cd0 = -1, .mach = 2};
    refused(&f, "flow", "flow.speed:");
    f.speed = 10;
    refused(&f, "flow", "flow.alpha_deg:");
    f.alpha_deg = 0;
    refused(&f, "flow", "flow.beta_deg:");
    f.beta_deg = 0;
    refused(&f, "flow", "flow.mach:");
    f.mach = 0;
    refused(&f, "flow", "flow.cd0:");
}

static void check_map(void)
{
    const fv_flow sent = {.speed = 0.1 + 0.2, .density = 1.0 / 3.0, .alpha_deg = -0.0, .beta_deg = 7, .cd0 = 9,
                          .mach = nextafter(1.0, 0.0)};
    flexvlm_LoadsRequest req;
    memset(&req, 0xab, sizeof req);
    fvw_flow_to_request(&sent, &req);
    FVT_CHECK(req.flow_override && !memcmp(&req.alpha_deg, &sent.alpha_deg, sizeof(double)) &&
              !memcmp(&req.speed, &sent.speed, sizeof(double)) && !memcmp(&req.density, &sent.density, sizeof(double)) &&
              !memcmp(&req.mach, &sent.mach, sizeof(double)));
    const fv_flow case_flow = {.speed = 1, .density = 2, .alpha_deg = 3, .beta_deg = 0, .cd0 = 0.02, .mach = 0.5};
    fv_flow got;
    fvw_flow_from_request(&req, &case_flow, &got);
    FVT_CHECK(!memcmp(&got.alpha_deg, &sent.alpha_deg, sizeof(double)) && got.speed == sent.speed &&
              got.density == sent.density && got.mach == sent.mach && got.beta_deg == 0 && got.cd0 == 0.02);
    fvw_flow_to_request(NULL, &req);
    FVT_CHECK(!req.flow_override && req.alpha_deg == 0 && req.speed == 0 && req.density == 0 && req.mach == 0);
    fvw_flow_from_request(&req, &case_flow, &got);
    FVT_CHECK(!memcmp(&got, &case_flow, sizeof got));
}

static void check_validated_entries(void)
{
    fv_case c;
    fv_mesh a, b;
    FVT_CHECK(fvt_case_mesh("examples/ae249_4x10.json", &c, &a) == 0);
    fv_error e;
    FVT_CHECK(fv_mesh_build_validated(&c, &b, &e) == FV_OK);
    FVT_CHECK(a.n_nodes == b.n_nodes && !memcmp(a.xyz, b.xyz, sizeof(double) * 3 * (size_t)a.n_nodes));
    fv_solver *sa = NULL, *sb = NULL;
    fv_results ra, rb;
    memset(&ra, 0, sizeof ra);
    memset(&rb, 0, sizeof rb);
    FVT_CHECK(fv_solver_create(&c, &a, &sa, &e) == FV_OK && fv_solver_create_validated(&c, &b, &sb, &e) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(sa, &ra, &e) == FV_OK && fv_solver_results_alloc(sb, &rb, &e) == FV_OK);
    FVT_CHECK(fv_solver_solve(sa, NULL, NULL, &ra, &e) == FV_OK && fv_solver_solve(sb, NULL, NULL, &rb, &e) == FV_OK);
    FVT_CHECK(!memcmp(ra.gamma, rb.gamma, sizeof(double) * (size_t)ra.n_panels) && !memcmp(&ra.CL, &rb.CL, sizeof ra.CL));
    /* the public entries still refuse a case built in code */
    fv_case bad;
    FVT_CHECK(fv_case_copy(&bad, &c, &e) == FV_OK);
    bad.flow.mach = 1.5;
    fv_mesh m;
    FVT_CHECK(fv_mesh_build(&bad, &m, &e) == FV_ERR_INVALID && strstr(e.msg, "flow.mach"));
    fv_solver *s = NULL;
    FVT_CHECK(fv_solver_create(&bad, &a, &s, &e) == FV_ERR_INVALID && strstr(e.msg, "flow.mach") && !s);
    fv_case_free(&bad);
    fv_results_free(&ra);
    fv_results_free(&rb);
    fv_solver_destroy(sa);
    fv_solver_destroy(sb);
    fv_mesh_free(&a);
    fv_mesh_free(&b);
    fv_case_free(&c);
}

int main(void)
{
    check_rule();
    check_map();
    check_validated_entries();
    return fvt_finish("flow_map");
}
