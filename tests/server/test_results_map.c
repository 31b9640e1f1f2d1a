/* The results <-> LoadsReply mapping (idl/flexvlm_results_map.c) that the
 * server and the client library share: every value of a solved case makes
 * the round trip fv_results -> reply -> fv_results bit for bit (checked
 * against a list written here, independent of the map's own tables), and a
 * reply whose sequence has the wrong length is refused naming the field. */
#include "flexvlm_results_map.h"
#include "fvtest.h"

#include <stdlib.h>
#include <string.h>

static int same(const double *a, const double *b, size_t n) { return !n || !memcmp(a, b, n * sizeof *a); }

int main(void)
{
    char path[1024];
    char *json = fvt_read_file(fvt_source_path("examples/ae249_4x10.json", path, sizeof path));
    fvt_local_case lc;
    fv_error err;
    FVT_CHECK(json && fvt_local_open(json, &lc, &err) == FV_OK);
    FVT_CHECK(fv_solver_solve(lc.solver, NULL, NULL, &lc.res, &err) == FV_OK);
    const fv_results *a = &lc.res;
    FVT_CHECK(a->CL > 0.5 && a->n_panels == 40);

    flexvlm_LoadsReply *rep = flexvlm_LoadsReply__alloc();
    FVT_CHECK(fvw_results_to_reply(a, rep, &err) == FV_OK);
    fv_results b;
    memset(&b, 0, sizeof b);
    FVT_CHECK(fvw_reply_to_results(rep, &b, &err) == FV_OK);
    FVT_CHECK(b.n_panels == a->n_panels && b.n_strips == a->n_strips && b.n_nodes == a->n_nodes);
    FVT_CHECK(b.refactorised == a->refactorised);
    const double sa[] = {a->CL, a->CL_alpha, a->CL_spanwise, a->CL_chordwise, a->CDi, a->CDi_CL2,
                         a->CDi_tip_corrected, a->lift, a->induced_drag, a->nz, a->q};
    const double sb[] = {b.CL, b.CL_alpha, b.CL_spanwise, b.CL_chordwise, b.CDi, b.CDi_CL2,
                         b.CDi_tip_corrected, b.lift, b.induced_drag, b.nz, b.q};
    FVT_CHECK(same(sa, sb, sizeof sa / sizeof *sa));
    FVT_CHECK(same(a->force, b.force, 3) && same(a->moment, b.moment, 3));
    size_t p = (size_t)a->n_panels, s = (size_t)a->n_strips, n = (size_t)a->n_nodes;
#define A(f, k) fvt_check_(same(a->f, b.f, k), __FILE__, __LINE__, #f);
    A(gamma, p) A(strip_y, s) A(strip_chord, s) A(strip_cl, s) A(strip_cl_span, s) A(strip_cl_chord, s)
    A(strip_load, s) A(strip_cdi, s) A(strip_alpha_i_deg, s) A(strip_alpha_eff_deg, s)
    A(panel_dp, p) A(panel_dcp, p) A(panel_force, 3 * p) A(panel_point, 3 * p) A(panel_normal, 3 * p)
    A(node_force, 3 * n)
#undef A

    /* One value short in one sequence: refused, the field named. */
    rep->strip_cl._length--;
    fv_results c;
    memset(&c, 0, sizeof c);
    FVT_CHECK(fvw_reply_to_results(rep, &c, &err) == FV_ERR_INVALID);
    printf("short sequence: %s\n", err.msg);
    FVT_CHECK(strstr(err.msg, "LoadsReply.strip_cl: 9 values, expected 10") != NULL);
    rep->strip_cl._length++;

    flexvlm_LoadsReply_free(rep, DDS_FREE_ALL);
    fv_results_free(&b);
    fv_results_free(&c);
    fvt_local_free(&lc);
    free(json);
    return fvt_finish("results_map");
}
