/* The run layer (clients/run/flexvlm_run.h) from C, so that it runs under
 * ASan/UBSan with leak detection (the Python tests cannot: the interpreter
 * keeps its own memory to the end): the solve document equals
 * fv_results_json_mesh of a direct fv_solver solve, a case's second solve
 * (factors reused) gives the same document, the coupled and flutter runs
 * give documents, failures are named and leave nothing allocated. */
#include "fvtest.h"
#include "flexvlm_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char *example_text(const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/examples/%s", getenv("FLEXVLM_SOURCE_DIR") ? getenv("FLEXVLM_SOURCE_DIR") : ".",
             name);
    char *text = NULL;
    fv_error err;
    FVT_CHECK(fv_read_text_file(path, 0, &text, &err) == FV_OK);
    return text;
}

static void solve_document(const char *text)
{
    fv_error err;
    char *a = NULL;
    FVT_CHECK(fv_run_solve_json(text, &a, &err) == FV_OK);

    /* the same solve by hand */
    fv_case c;
    fv_mesh m;
    fv_solver *s = NULL;
    fv_results r;
    memset(&r, 0, sizeof r);
    FVT_CHECK(fv_case_parse_json(text, &c, &err) == FV_OK);
    FVT_CHECK(fv_mesh_build(&c, &m, &err) == FV_OK);
    FVT_CHECK(fv_solver_create(&c, &m, &s, &err) == FV_OK);
    FVT_CHECK(fv_solver_results_alloc(s, &r, &err) == FV_OK);
    FVT_CHECK(fv_solver_solve(s, NULL, NULL, &r, &err) == FV_OK);
    char *b = NULL;
    FVT_CHECK(fv_results_json_mesh(&c, &m, NULL, &r, &b, &err) == FV_OK);
    FVT_CHECK(a && b && !strcmp(a, b));

    /* an open case: two solves (the second reuses the factors), same text;
     * the results JSON of results from elsewhere */
    fv_run_case *rc = NULL;
    FVT_CHECK(fv_run_case_open(text, &rc, &err) == FV_OK);
    fv_run_case_info info;
    fv_run_case_get_info(rc, &info);
    FVT_CHECK(info.n_nodes == m.n_nodes && info.n_panels == m.n_panels && !strcmp(info.name, c.name));
    for (int k = 0; k < 2; k++) {
        fv_results q;
        char *t = NULL;
        FVT_CHECK(fv_run_solve(rc, m.xyz, 3 * m.n_nodes, &q, &t, &err) == FV_OK);
        FVT_CHECK(t && !strcmp(t, b));
        fv_run_free(t);
        fv_results_free(&q);
    }
    char *t = NULL;
    FVT_CHECK(fv_run_results_json(rc, NULL, 0, &r, &t, &err) == FV_OK && !strcmp(t, b));
    fv_run_free(t);
    /* wrong node count, named */
    fv_results q;
    FVT_CHECK(fv_run_solve(rc, m.xyz, 3 * m.n_nodes - 3, &q, NULL, &err) == FV_ERR_INVALID);
    FVT_CHECK(strstr(err.msg, "nodes") != NULL);
    int *conn = malloc(4 * (size_t)m.n_panels * sizeof *conn);
    FVT_CHECK(conn && fv_run_case_connectivity(rc, conn, 4 * m.n_panels, &err) == FV_OK);
    int k[4];
    fv_mesh_panel_corners(&m, m.n_panels - 1, k);
    FVT_CHECK(conn[4 * (m.n_panels - 1)] == k[0] && conn[4 * (m.n_panels - 1) + 1] == k[2] &&
              conn[4 * (m.n_panels - 1) + 2] == k[3] && conn[4 * (m.n_panels - 1) + 3] == k[1]);
    free(conn);
    fv_run_case_close(rc);

    fv_run_free(a);
    free(b);
    fv_results_free(&r);
    fv_solver_destroy(s);
    fv_mesh_free(&m);
    fv_case_free(&c);
}

int main(void)
{
    fv_error err;
    char *text = example_text("ae249_flexible.json");
    solve_document(text);

    char *doc = NULL;
    FVT_CHECK(fv_run_coupled_json(text, &doc, &err) == FV_OK);
    FVT_CHECK(doc && strstr(doc, "\"converged\":\ttrue") != NULL);
    fv_run_free(doc);
    free(text);

    /* the Goland wing with a short sweep */
    text = example_text("goland.json");
    const char *tail = strrchr(text, '}');
    FVT_CHECK(tail != NULL);
    const char *fl = ", \"flutter\": {\"speeds\": {\"min\": 120, \"max\": 150, \"step\": 10}, \"modes\": 4}}";
    size_t n = (size_t)(tail - text);
    char *g = malloc(n + strlen(fl) + 1);
    FVT_CHECK(g != NULL);
    memcpy(g, text, n);
    strcpy(g + n, fl);
    FVT_CHECK(fv_run_flutter_json(g, &doc, &err) == FV_OK);
    FVT_CHECK(doc && strstr(doc, "\"flutter_speed\"") != NULL);
    fv_run_free(doc);
    /* Q(k) in process: a plunge mode's steady force is zero, both producers */
    fv_run_case *gc = NULL;
    FVT_CHECK(fv_run_case_open(g, &gc, &err) == FV_OK);
    fv_run_case_info gi;
    fv_run_case_get_info(gc, &gi);
    fv_modes md;
    fv_gaf gf;
    memset(&md, 0, sizeof md);
    memset(&gf, 0, sizeof gf);
    FVT_CHECK(fv_modes_alloc(&md, 1, gi.n_nodes, &err) == FV_OK);
    for (int i = 0; i < gi.n_nodes; i++)
        md.shape[3 * i + 2] = gi.nodes[3 * i + 1] * gi.nodes[3 * i + 1];
    FVT_CHECK(fv_gaf_alloc(&gf, 1, 2, &err) == FV_OK);
    gf.k[0] = 0.0;
    gf.k[1] = 0.2;
    gf.b_ref = 0.9144;
    for (int a = 0; a < 2; a++) {
        FVT_CHECK(fv_run_gaf(gc, a ? "dlm" : "strip", NULL, 0, &md, &gf, &err) == FV_OK);
        FVT_CHECK(fabs(gf.Q[0]) < 1e-9 && fabs(gf.Q[1]) < 1e-9 && fabs(gf.Q[3]) > 0.0);
    }
    FVT_CHECK(fv_run_gaf(gc, "vlm", NULL, 0, &md, &gf, &err) == FV_ERR_INVALID && strstr(err.msg, "aero"));
    FVT_CHECK(fv_run_gaf(gc, "strip", gi.nodes, 3, &md, &gf, &err) == FV_ERR_INVALID && strstr(err.msg, "nodes"));
    fv_gaf_free(&gf);
    fv_modes_free(&md);
    fv_run_case_close(gc);

    /* no flutter object: named, nothing returned */
    FVT_CHECK(fv_run_flutter_json(text, &doc, &err) == FV_ERR_INVALID && doc == NULL);
    FVT_CHECK(strstr(err.msg, "flutter") != NULL);
    free(g);
    free(text);

    /* load cases are refused by name; bad JSON is a parse error */
    text = example_text("ae249_load_cases.json");
    FVT_CHECK(fv_run_coupled_json(text, &doc, &err) == FV_ERR_INVALID && doc == NULL);
    FVT_CHECK(strstr(err.msg, "load_cases") != NULL);
    FVT_CHECK(fv_run_solve_json(text, &doc, &err) == FV_ERR_INVALID);
    free(text);
    FVT_CHECK(fv_run_solve_json("{\"name\": ", &doc, &err) == FV_ERR_PARSE && doc == NULL);
    fv_run_case *rc = (fv_run_case *)&err;
    FVT_CHECK(fv_run_case_open("[]", &rc, &err) != FV_OK && rc == NULL);
    fv_run_case_close(NULL);
    fv_run_free(NULL);
    return fvt_finish("test_run_layer");
}
