/* Deck writer, input checks and .dat reader of the CalculiX client, without
 * running ccx: ids and connectivity, 16 entries per data line, the clamped
 * root, rejected inputs naming the field, the last displacement block, the
 * Fortran three-digit exponent, missing and non-finite values. */
#include "fvccx.h"
#include "fvtest.h"
#include "plate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static char *render_model(const plate *p, fv_error *err, int *rc)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    *rc = fvccx_write_model(f, &p->c, &p->m, NULL, "loads.inp", err);
    fclose(f);
    return buf;
}

/* Longest number of comma-separated entries on a data line. */
static int max_entries(const char *text)
{
    int best = 0, n = 1;
    for (const char *s = text; *s; s++) {
        if (*s == ',')
            n++;
        if (*s == '\n') {
            best = n > best ? n : best;
            n = 1;
        }
    }
    return best;
}

static void test_model(void)
{
    plate p;
    fv_error err;
    int rc;
    /* 20 chordwise panels: 21 root nodes, more than one data line. */
    FVT_CHECK(plate_build(&p, 20, 3, 0.3) == 0);
    char *deck = render_model(&p, &err, &rc);
    FVT_CHECK(rc == FV_OK);
    FVT_CHECK(strstr(deck, "*ELEMENT, TYPE=S4, ELSET=R1\n") != NULL);
    FVT_CHECK(strstr(deck, "S4R") == NULL);
    /* Panel (0,0) = element 1: LE_A 1, TE_A node(0,1) = nb+2 = 5, TE_B 6, LE_B 2. */
    FVT_CHECK(strstr(deck, "\n1, 1, 5, 6, 2\n") != NULL);
    /* Panel (2,19) = 2 + 19*3 + 1 = 60: LE_A 2+19*4+1 = 79, TE_A 83, TE_B 84, LE_B 80. */
    FVT_CHECK(strstr(deck, "\n60, 79, 83, 84, 80\n") != NULL);
    FVT_CHECK(strstr(deck, "*BOUNDARY\nROOT, 1, 6\n") != NULL);
    FVT_CHECK(strstr(deck, "*NSET, NSET=ROOT\n1, 5, 9, 13,") != NULL);
    FVT_CHECK(strstr(deck, "*STEP, NLGEOM") != NULL);
    FVT_CHECK(strstr(deck, "*CONTROLS, PARAMETERS=FIELD\n") != NULL);
    FVT_CHECK(strstr(deck, "*INCLUDE, INPUT=loads.inp\n") != NULL);
    FVT_CHECK(strstr(deck, "*NODE PRINT, NSET=NALL\nU\n") != NULL);
    FVT_CHECK(strstr(deck, "*SHELL SECTION, ELSET=R1, MATERIAL=M1\n0.0008124\n") != NULL);
    FVT_CHECK(max_entries(deck) <= 16);
    free(deck);

    /* Zero thickness, bad nu: rejected, the message names the field. */
    p.section.thickness = 0.0;
    deck = render_model(&p, &err, &rc);
    free(deck);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "structure.sections[0].thickness") != NULL);
    p.section.thickness = PLATE_T;
    p.section.nu = 0.5;
    fv_structure_solver s;
    rc = fvccx_structure_create(&p.c, &p.m, NULL, &s, &err);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "structure.sections[0].nu") != NULL);
    p.section.nu = 0.3;
    p.c.structure.model = FV_STRUCT_BEAM;
    rc = fvccx_check_model(&p.c, &p.m, &err);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "structure.model") != NULL);
    plate_free(&p);
}

static void test_loads(void)
{
    double dp[20];
    for (int k = 0; k < 20; k++)
        dp[k] = k == 3 ? 0.0 : 10.0 + k;
    char *buf = NULL;
    size_t len = 0;
    fv_error err;
    FILE *f = open_memstream(&buf, &len);
    int rc = fvccx_write_loads(f, 20, dp, 1e6, 9.81, &err);
    fclose(f);
    FVT_CHECK(rc == FV_OK);
    FVT_CHECK(strstr(buf, "\n1, P, 10\n") != NULL);
    FVT_CHECK(strstr(buf, "\n4, P,") == NULL); /* zero pressure left out */
    FVT_CHECK(strstr(buf, "\n20, P, 29\n") != NULL);
    FVT_CHECK(strstr(buf, "EALL, GRAV, 9.81, 0., 0., -1.\n") != NULL);
    /* One line per element: no duplicates for ccx to add up. */
    int lines = 0;
    for (char *s = buf; (s = strstr(s, ", P, ")) != NULL; s++)
        lines++;
    FVT_CHECK(lines == 19);
    free(buf);
    FVT_NEAR(fvccx_pressure_from_dp(5.0), 5.0, 0.0);

    /* Absurd and non-finite loads: rejected before anything runs. */
    dp[7] = 5e7;
    rc = fvccx_write_loads(NULL, 20, dp, 1e6, 0.0, &err);
    FVT_CHECK(rc == FV_ERR_LIMIT && strstr(err.msg, "panel_dp[7]") != NULL);
    dp[7] = NAN;
    rc = fvccx_write_loads(NULL, 20, dp, 1e6, 0.0, &err);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "panel_dp[7]") != NULL);
}

static const char DAT[] =
    "\n                        S T E P       1\n\n"
    " displacements (vx,vy,vz) for set NALL and time  0.5000000E+00\n\n"
    "         1  1.000000E-01  0.000000E+00  0.000000E+00\n"
    "         2  1.000000E-01  0.000000E+00  0.000000E+00\n"
    "         3  1.000000E-01  0.000000E+00  0.000000E+00\n"
    "\n"
    " displacements (vx,vy,vz) for set NALL and time  0.1000000E+01\n\n"
    "         2 -2.500000E-03  1.234567-100  4.000000E+00\n"
    "         1  0.000000E+00  0.000000E+00  0.000000E+00\n"
    "         3  1.500000E-02 -3.000000E-05  7.000000E-03\n";

static void test_dat(void)
{
    double u[9];
    fv_error err;
    FVT_CHECK(fvccx_parse_displacements(DAT, 3, u, &err) == FV_OK);
    FVT_NEAR(u[0], 0.0, 0.0); /* the last block, not the first */
    FVT_NEAR(u[3], -2.5e-3, 1e-18);
    FVT_REL(u[4], 1.234567e-100, 1e-12);
    FVT_NEAR(u[5], 4.0, 0.0);
    FVT_NEAR(u[8], 7e-3, 1e-18);
    /* Wrong node count, no block, NaN, duplicate node. */
    FVT_CHECK(fvccx_parse_displacements(DAT, 4, u, &err) == FV_ERR_PARSE);
    FVT_CHECK(strstr(err.msg, "expected 4") != NULL);
    FVT_CHECK(fvccx_parse_displacements("nothing here\n", 3, u, &err) == FV_ERR_PARSE);
    const char *nan_dat = " displacements (vx,vy,vz) for set NALL and time  0.1E+01\n\n"
                          "  1 NaN 0.0 0.0\n";
    FVT_CHECK(fvccx_parse_displacements(nan_dat, 1, u, &err) == FV_ERR_EXTERNAL);
    const char *dup_dat = " displacements (vx,vy,vz) for set NALL and time  0.1E+01\n\n"
                          "  1 0.0 0.0 0.0\n  1 0.0 0.0 0.0\n";
    FVT_CHECK(fvccx_parse_displacements(dup_dat, 2, u, &err) == FV_ERR_PARSE);
}

static void test_sta(void)
{
    const char *sta = "SUMMARY OF JOB INFORMATION\n"
                      "  STEP      INC     ATT  ITRS     TOT TIME     STEP TIME      INC TIME\n"
                      "     1          1     1U   14  0.000000E+00  0.000000E+00  0.100000E+01\n"
                      "     1          1     2U    6  0.000000E+00  0.000000E+00  0.500000E+00\n"
                      "     1          1     3     8  0.125000E+00  0.125000E+00  0.125000E+00\n"
                      "     1          2     1     9  0.250000E+00  0.250000E+00  0.125000E+00\n"
                      "     1          3     1     7  0.500000E+00  0.500000E+00  0.250000E+00\n";
    fvccx_sta st;
    fv_error err;
    FVT_CHECK(fvccx_parse_sta(sta, &st, &err) == FV_OK);
    FVT_CHECK(st.attempts == 5 && st.failed_attempts == 2 && st.increments == 3);
    FVT_CHECK(st.iterations == 44 && st.max_iterations == 9);
    FVT_NEAR(st.first_increment, 0.125, 0.0);
    FVT_CHECK(fvccx_parse_sta("SUMMARY OF JOB INFORMATION\n", &st, &err) == FV_ERR_PARSE);
}

/* A .dat of a static step + 2-mode frequency step on 2 nodes, as ccx 2.20
 * prints it (layout copied from a real run, numbers shortened). */
static const char *modes_dat(double eig1, int with_mode2_block)
{
    static char buf[4096];
    snprintf(buf, sizeof buf,
             "\n displacements (vx,vy,vz) for set NALL and time  0.1000000E+01\n\n"
             "         1  0.000000E+00  0.000000E+00  0.000000E+00\n"
             "         2  1.0E-03 -2.0E-03  3.5E-02\n\n"
             "     E I G E N V A L U E   O U T P U T\n\n"
             " MODE NO    EIGENVALUE                       FREQUENCY   \n"
             "                                     REAL PART            IMAGINARY PART\n"
             "                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)\n\n"
             "      1   %.7E   %.7E   0.6018306E+01   0.0000000E+00\n"
             "      2   0.5138406E+05   0.2266805E+03   0.3607733E+02   0.0000000E+00\n\n"
             "     P A R T I C I P A T I O N   F A C T O R S\n\n"
             "MODE NO.   X-COMPONENT     Y-COMPONENT     Z-COMPONENT\n\n"
             "      1  -0.3323329E-08   0.1144355E+00  -0.4016700E+00\n\n"
             "                    E I G E N V A L U E    N U M B E R     1\n\n\n"
             " displacements (vx,vy,vz) for set NALL and time  0.2000000E+01\n\n"
             "         1  0.000000E+00  0.000000E+00  0.000000E+00\n"
             "         2 -2.394216E-06  9.050187E-03 -1.757736E-01\n\n"
             "                    E I G E N V A L U E    N U M B E R     2\n\n\n"
             "%s",
             eig1, eig1 > 0 ? sqrt(eig1) : 0.0,
             with_mode2_block ? " displacements (vx,vy,vz) for set NALL and time  0.2000000E+01\n\n"
                                "         2  1.0E+00  2.0E+00  3.0E+00\n"
                                "         1  0.000000E+00  0.000000E+00  0.000000E+00\n"
                              : "");
    return buf;
}

static void test_modes_dat(void)
{
    fv_modes md;
    fv_error err;
    double u[6];
    FVT_CHECK(fvccx_parse_modes(modes_dat(1429.908, 1), 2, 2, &md, u, &err) == FV_OK);
    FVT_NEAR(md.omega[0], sqrt(1429.908), 1e-3);
    FVT_NEAR(md.omega[1], 226.6805, 1e-9);
    FVT_CHECK(md.gen_mass[0] == 1.0 && md.gen_mass[1] == 1.0);
    FVT_NEAR(md.shape[3 * 1 + 2], -0.1757736, 1e-12);            /* mode 1, node 2, z */
    FVT_NEAR(md.shape[3 * (2 + 1) + 1], 2.0, 1e-12);             /* mode 2, node 2, y */
    FVT_NEAR(u[5], 3.5e-2, 1e-15);                               /* static state, node 2, z */
    fv_modes_free(&md);
    /* Fewer modes than asked, an unstable state, a missing shape block, no
     * frequency step at all. */
    FVT_CHECK(fvccx_parse_modes(modes_dat(1429.908, 1), 2, 3, &md, NULL, &err) == FV_ERR_EXTERNAL &&
              strstr(err.msg, "2 eigenvalues found, 3 asked"));
    FVT_CHECK(fvccx_parse_modes(modes_dat(-12.5, 1), 2, 2, &md, NULL, &err) == FV_ERR_EXTERNAL &&
              strstr(err.msg, "unstable"));
    FVT_CHECK(fvccx_parse_modes(modes_dat(1429.908, 0), 2, 2, &md, NULL, &err) == FV_ERR_PARSE &&
              strstr(err.msg, "mode 2"));
    FVT_CHECK(fvccx_parse_modes("\n displacements (vx,vy,vz) for set NALL and time 1\n\n 1 0 0 0\n", 1, 1, &md,
                                NULL, &err) == FV_ERR_PARSE);
    FVT_CHECK(md.omega == NULL && md.shape == NULL);
    /* The frequency step text. */
    char buf[256];
    FILE *f = fmemopen(buf, sizeof buf, "w");
    FVT_CHECK(fvccx_write_frequency_step(f, 8, 1, &err) == FV_OK);
    fclose(f);
    FVT_CHECK(strstr(buf, "*STEP, PERTURBATION\n*FREQUENCY\n8\n*NODE PRINT, NSET=NALL\nU\n*END STEP\n") == buf);
    FVT_CHECK(fvccx_write_frequency_step(stdout, 0, 1, &err) == FV_ERR_INVALID && strstr(err.msg, "modes"));
}

/* Point masses: a MASS element at the nearest node, in EALL (gravity);
 * massless ones left out. Point loads: summed per nearest node, *CLOAD. */
static void test_points(void)
{
    plate p;
    fv_error err;
    int rc;
    FVT_CHECK(plate_build(&p, 2, 3, 0.3) == 0);
    /* nodes: (i, j) -> i + 4 j + 1; the tip TE node (3, 2) is 12. */
    fv_point_mass pm[2] = {{{PLATE_CHORD * 1.02, PLATE_SPAN * 1.01, 0.001}, 0.5, {1e-6, 0, 0}},
                           {{0, 0, 0}, 0.0, {0, 0, 0}}};
    p.c.structure.n_point_masses = 2;
    p.c.structure.point_masses = pm;
    char *deck = render_model(&p, &err, &rc);
    FVT_CHECK(rc == FV_OK);
    FVT_CHECK(strstr(deck, "*ELEMENT, TYPE=MASS, ELSET=PM1\n7, 12\n*MASS, ELSET=PM1\n0.5\n") != NULL);
    FVT_CHECK(strstr(deck, "PM2") == NULL);
    FVT_CHECK(strstr(deck, "*ELSET, ELSET=EALL\n1, 2, 3, 4, 5, 6, 7\n") != NULL);
    free(deck);
    pm[0].mass = NAN;
    deck = render_model(&p, &err, &rc);
    FVT_CHECK(rc == FV_ERR_INVALID && strstr(err.msg, "point_masses[0].mass"));
    free(deck);
    p.c.structure.n_point_masses = 0;

    fv_point_load pl[3] = {{{PLATE_CHORD, PLATE_SPAN, 0}, {0, 0, 1.0}},
                           {{PLATE_CHORD * 0.9, PLATE_SPAN * 0.98, 0}, {0.5, 0, 2.0}},
                           {{0, 0, 0}, {0, 0, 0}}};
    p.c.structure.n_point_loads = 3;
    p.c.structure.point_loads = pl;
    double F[3 * 12];
    FVT_CHECK(fvccx_point_load_forces(&p.c, &p.m, F) == 1);
    FVT_NEAR(F[3 * 11 + 2], 3.0, 0.0);
    FVT_NEAR(F[3 * 11], 0.5, 0.0);
    char buf[512];
    FILE *f = fmemopen(buf, sizeof buf, "w");
    FVT_CHECK(fvccx_write_point_loads(f, p.m.n_nodes, F, 0.5, &err) == FV_OK);
    fclose(f);
    FVT_CHECK(strstr(buf, "*CLOAD\n12, 1, 0.25\n12, 3, 1.5\n") != NULL);
    pl[1].force[1] = INFINITY;
    FVT_CHECK(fvccx_check_model(&p.c, &p.m, &err) == FV_ERR_INVALID && strstr(err.msg, "point_loads[1]"));
    plate_free(&p);
}

int main(void)
{
    test_points();
    test_modes_dat();
    test_sta();
    test_model();
    test_loads();
    test_dat();
    return fvt_finish("test_ccx_deck");
}
