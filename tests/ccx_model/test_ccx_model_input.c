/* Offline checks of the user-model pieces (no ccx run): the case keys
 * structure.input / wetted_nset / mapping (values and the errors naming the
 * key), fv_case_load_file's base_dir, the .inp reader (nodes, element ids,
 * *NSET with GENERATE and set members, comments, case-insensitive keywords,
 * *INCLUDE, and the refusals naming file and line or set), and the .dat
 * reader on a named set with arbitrary node ids. */
#include "fvccx.h"
#include "fvtest.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char tmpdir[256];

static const char *tmp_path(const char *name)
{
    static char buf[4][512];
    static int k;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", tmpdir, name);
    return buf[k];
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    FVT_CHECK(f != NULL);
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

#define WING                                                                                                         \
    "{\"wing\": {\"regions\": [{\"root_le\": [0, 0, 0], \"root_te\": [0.04, 0, 0], \"tip_le\": [0, 0.35, 0], "       \
    "\"tip_te\": [0.04, 0.35, 0], \"n_span\": 4}], \"n_chord\": 2}, \"reference\": {\"area\": 0.028, \"chord\": "   \
    "0.04, \"span\": 0.7}, \"flow\": {\"speed\": 20, \"density\": 1.225, \"alpha_deg\": 5}, "

static int parse(const char *structure, fv_case *c, fv_error *e)
{
    char text[2048];
    snprintf(text, sizeof text, WING "\"structure\": %s}", structure);
    return fv_case_parse_json(text, c, e);
}

static void refused_key(const char *structure, const char *key)
{
    fv_case c;
    fv_error e;
    fv_error_clear(&e);
    int rc = parse(structure, &c, &e);
    FVT_CHECK(rc == FV_ERR_INVALID);
    FVT_CHECK(strstr(e.msg, key) != NULL);
    if (rc == FV_OK)
        fv_case_free(&c);
    else
        printf("refused: %s\n", e.msg);
}

static void case_keys(void)
{
    fv_case c;
    fv_error e;
    fv_error_clear(&e);
    FVT_CHECK(parse("{\"model\": \"calculix\", \"input\": \"box.inp\", \"wetted_nset\": \"Skin\", \"gravity\": 9.81, "
                    "\"mapping\": {\"method\": \"rbf\", \"kernel\": \"wendland\", \"support_radius\": 0.2, "
                    "\"max_distance\": 0.05}}",
                    &c, &e) == FV_OK);
    FVT_CHECK(!strcmp(c.structure.input, "box.inp"));
    FVT_CHECK(!strcmp(c.structure.wetted_nset, "Skin"));
    FVT_CHECK(c.structure.mapping.method == FV_MAP_RBF && c.structure.mapping.kernel == FV_RBF_WENDLAND_C2);
    FVT_NEAR(c.structure.mapping.support_radius, 0.2, 0.0);
    FVT_NEAR(c.structure.mapping.max_distance, 0.05, 0.0);
    FVT_NEAR(c.structure.gravity, 9.81, 0.0);
    FVT_CHECK(c.base_dir[0] == '\0'); /* text only: the working directory */
    fv_case copy;
    FVT_CHECK(fv_case_copy(&copy, &c, &e) == FV_OK && !strcmp(copy.structure.input, "box.inp"));
    fv_case_free(&copy);
    fv_case_free(&c);

    /* defaults: rbf, auto, 0, 0 */
    FVT_CHECK(parse("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W\", \"mapping\": "
                    "{\"method\": \"ips\"}}",
                    &c, &e) == FV_OK);
    FVT_CHECK(c.structure.mapping.method == FV_MAP_IPS && c.structure.mapping.kernel == FV_RBF_AUTO);
    FVT_CHECK(c.structure.mapping.support_radius == 0.0 && c.structure.mapping.max_distance == 0.0);
    fv_case_free(&c);
    FVT_CHECK(parse("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W\", \"mapping\": "
                    "{\"method\": \"nearest\", \"max_distance\": -1}}",
                    &c, &e) == FV_OK);
    FVT_CHECK(c.structure.mapping.method == FV_MAP_NEAREST && c.structure.mapping.max_distance == -1.0);
    fv_case_free(&c);

    refused_key("{\"model\": \"calculix\", \"input\": \"a.inp\"}", "structure.wetted_nset");
    refused_key("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W\", \"thickness\": 0.001}",
                "structure.thickness");
    refused_key("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W\", \"point_masses\": []}",
                "structure.point_masses");
    refused_key("{\"model\": \"calculix\", \"thickness\": 0.001, \"E\": 7e10, \"wetted_nset\": \"W\"}",
                "structure.wetted_nset");
    refused_key("{\"model\": \"beam\", \"EA\": 1, \"GJ\": 1, \"EI_flap\": 1, \"EI_chord\": 1, \"input\": \"a.inp\"}",
                "structure.input");
    refused_key("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W\", \"mapping\": "
                "{\"method\": \"spline\"}}",
                "structure.mapping.method");
    refused_key("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W\", \"mapping\": "
                "{\"method\": \"ips\", \"kernel\": \"tps\"}}",
                "structure.mapping.kernel");
    refused_key("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W\", \"mapping\": "
                "{\"radius\": 1}}",
                "radius");
    refused_key("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W\", \"mapping\": "
                "{\"support_radius\": -1}}",
                "structure.mapping.support_radius");
    refused_key("{\"model\": \"calculix\", \"input\": \"a.inp\", \"wetted_nset\": \"W X\"}", "structure.wetted_nset");
    refused_key("{\"model\": \"calculix\", \"input\": \"a,b.inp\", \"wetted_nset\": \"W\"}", "structure.input");

    /* fv_case_load_file: the case file's folder */
    char text[2048];
    snprintf(text, sizeof text, WING "\"structure\": {\"model\": \"calculix\", \"input\": \"m.inp\", "
                                     "\"wetted_nset\": \"W\"}}");
    write_text(tmp_path("case.json"), text);
    FVT_CHECK(fv_case_load_file(tmp_path("case.json"), &c, &e) == FV_OK);
    FVT_CHECK(!strcmp(c.base_dir, tmpdir));
    fv_case_free(&c);
    FVT_CHECK(fv_case_parse_json(text, &c, &e) == FV_OK);
    FVT_CHECK(fv_case_set_base_dir(&c, "case.json", &e) == FV_OK && c.base_dir[0] == '\0');
    FVT_CHECK(fv_case_set_base_dir(&c, "/case.json", &e) == FV_OK && !strcmp(c.base_dir, "/"));
    fv_case_free(&c);
}

static void reader_refuses(const char *name, const char *text, const char *wetted, const char *w1, const char *w2)
{
    write_text(tmp_path(name), text);
    fvccx_inp m;
    fv_error e;
    fv_error_clear(&e);
    int rc = fvccx_inp_read(tmp_path(name), wetted, &m, &e);
    printf("%s: %s\n", name, e.msg);
    FVT_CHECK(rc == FV_ERR_INVALID);
    FVT_CHECK(strstr(e.msg, w1) != NULL);
    FVT_CHECK(!w2 || strstr(e.msg, w2) != NULL);
    if (rc == FV_OK)
        fvccx_inp_free(&m);
}

static void inp_reader(void)
{
    char inc[1024];
    snprintf(inc, sizeof inc,
             "** nodes from an included file\n"
             "*NODE, NSET=more\n"
             "20, 1.0, 2.0, 3.0\n"
             "21, 1.5d0, 2, \n");
    write_text(tmp_path("inc.inp"), inc);
    char main_text[2048];
    snprintf(main_text, sizeof main_text,
             "** a comment\n"
             "*Heading\n"
             " model\n"
             "*node\n"
             "1, 0, 0, 0\n"
             "   2 ,0.5, 0, 0   \r\n"
             "\n"
             "3, 1, 0, 0\n"
             "4, 1, 1, 0\n"
             "*Include, input=%s\n"
             "*ELEMENT, TYPE=S4, ELSET=E1\n"
             "7, 1, 2, 4, 3\n"
             "*element, type=C3D20, elset=E2\n"
             "9, 1, 2, 3, 4, 20, 21, 1, 2, 3, 4, 20, 21, 1, 2, 3,\n"
             "1, 2, 3, 4, 20\n"
             "*NSET, NSET=Skin, GENERATE\n"
             "1, 3, 2\n"
             "*nset, nset=SKIN\n"
             "more, 3,\n"
             "*MATERIAL, NAME=AL\n"
             "*ELASTIC\n"
             "7e10, 0.3\n",
             tmp_path("inc.inp"));
    write_text(tmp_path("main.inp"), main_text);
    fvccx_inp m;
    fv_error e;
    fv_error_clear(&e);
    int rc = fvccx_inp_read(tmp_path("main.inp"), "skin", &m, &e);
    if (rc)
        printf("main.inp: %s\n", e.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc == FV_OK) {
        FVT_CHECK(m.n_nodes == 6 && m.n_elements == 2);
        FVT_CHECK(m.element_id[0] == 7 && m.element_id[1] == 9); /* the continued C3D20 line is one element */
        FVT_CHECK(!strcmp(m.wetted_name, "SKIN"));
        /* GENERATE 1, 3, 2 -> 1, 3; then "more" (20, 21) and 3 again: 1 3 20 21 */
        FVT_CHECK(m.n_wetted == 4);
        if (m.n_wetted == 4) {
            FVT_CHECK(m.wetted[0] == 1 && m.wetted[1] == 3 && m.wetted[2] == 20 && m.wetted[3] == 21);
            FVT_NEAR(m.wetted_xyz[3 * 1 + 0], 1.0, 0.0);
            FVT_NEAR(m.wetted_xyz[3 * 3 + 0], 1.5, 0.0); /* Fortran 1.5d0 */
            FVT_NEAR(m.wetted_xyz[3 * 3 + 2], 0.0, 0.0); /* empty field = 0 */
            FVT_NEAR(m.wetted_xyz[3 * 2 + 2], 3.0, 0.0);
        }
        fvccx_inp_free(&m);
    }

    reader_refuses("step.inp", "*NODE\n1, 0, 0, 0\n*NSET, NSET=W\n1\n** loads\n*Step\n*STATIC\n*END STEP\n", "W",
                   "step.inp:6:", "*STEP");
    reader_refuses("noset.inp", "*NODE, NSET=NALL\n1, 0, 0, 0\n*NSET, NSET=ROOT\n1\n", "SKIN", "\"SKIN\"",
                   "ROOT");
    reader_refuses("undef.inp", "*NODE\n1, 0, 0, 0\n*NSET, NSET=W\n1, 5\n", "W", "node 5", "undef.inp");
    reader_refuses("twice.inp", "*NODE\n1, 0, 0, 0\n1, 1, 0, 0\n*NSET, NSET=W\n1\n", "W", "node 1 twice", NULL);
    reader_refuses("badnode.inp", "*NODE\n1, 0, zero, 0\n", "W", "badnode.inp:2:", "zero");
    reader_refuses("relinc.inp", "*INCLUDE, INPUT=mesh.inp\n", "W", "relinc.inp:1:", "absolute");
    reader_refuses("member.inp", "*NODE\n1, 0, 0, 0\n*NSET, NSET=W\nNOPE\n", "W", "member.inp:4:", "NOPE");
    reader_refuses("gen.inp", "*NODE\n1, 0, 0, 0\n*NSET, NSET=W, GENERATE\n5, 1\n", "W", "gen.inp:4:", "GENERATE");
    reader_refuses("system.inp", "*NODE, SYSTEM=C\n1, 0, 0, 0\n", "W", "system.inp:1:", "SYSTEM");
    fvccx_inp m2;
    FVT_CHECK(fvccx_inp_read(tmp_path("missing.inp"), "W", &m2, &e) == FV_ERR_INVALID &&
              strstr(e.msg, "missing.inp"));
}

static void dat_reader(void)
{
    const char *dat = "\n displacements (vx,vy,vz) for set SKIN and time  0.5000000E+00\n\n"
                      "        20  1.000000E-03  0.000000E+00  2.000000E-03\n"
                      "         3  4.000000E-03  5.000000E-03  6.000000E-03\n\n"
                      " displacements (vx,vy,vz) for set SKIN and time  0.1000000E+01\n\n"
                      "         3  1.000000E-02  2.000000E-02  3.000000E-02\n"
                      "        20  4.000000E-02  5.000000E-02  6.000000E-02\n\n";
    const int ids[2] = {3, 20};
    double u[6];
    fv_error e;
    FVT_CHECK(fvccx_parse_set_displacements(dat, "SKIN", 2, ids, u, &e) == FV_OK);
    FVT_NEAR(u[0], 1e-2, 0.0);
    FVT_NEAR(u[5], 6e-2, 0.0);
    const int other[2] = {3, 21};
    FVT_CHECK(fvccx_parse_set_displacements(dat, "SKIN", 2, other, u, &e) == FV_ERR_PARSE && strstr(e.msg, "20"));
    FVT_CHECK(fvccx_parse_set_displacements(dat, "WET", 2, ids, u, &e) == FV_ERR_PARSE && strstr(e.msg, "WET"));
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "%s/fv-ccx-input-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 1;
    }
    case_keys();
    inp_reader();
    dat_reader();
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", tmpdir);
    return fvt_finish("ccx_model_input");
}
