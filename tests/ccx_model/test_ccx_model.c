/* CalculiX on the user's own model (structure.input): the AE-249/B plate of
 * tests/ccx/ae249_ccx_4x10.json (4 x 10 lattice, 20 m/s, 5 deg, own weight)
 * written as a user .inp of S4 shells on meshes that do not match the
 * lattice (2x and 4x finer, a non-nested 1.5x, coarser), coupled with the
 * real vortex-lattice solver and real ccx through the mapping; CL and tip
 * deflection against the built-in plate (the lattice itself as the shell
 * mesh, follower pressures). Then the bad inputs, each refused before the
 * coupled run with the file, line or set named: through the library
 * (FV_ERR_INVALID) and through `flexvlm coupled` (exit status 2).
 *
 * `test_ccx_model --write-inp FILE NC NS` writes one plate .inp (the
 * generator of examples/ae249_ccx_model_8x20.inp). */
#include "fvccx.h"
#include "fvtest.h"
#include "flexvlm/flexvlm.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define SPAN 0.35
#define CHORD 0.04

typedef struct {
    double scale;        /* coordinates times this (1000: a model in mm) */
    double E;            /* Young's modulus [Pa] (0: 69 GPa) */
    int with_step;       /* append a *STEP (refused) */
    int bad_material;    /* section names a material that is not there (ccx rejects) */
    const char *wetted;  /* name of the wetted set */
} plate_opts;

/* The plate as a user would write it: nc chordwise x ns spanwise S4
 * elements, node (i span, j chord) = 1 + j + i (nc + 1); keywords in mixed
 * case, comments, the wetted set by GENERATE. */
static int write_plate(const char *path, int nc, int ns, const plate_opts *o)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    double s = o->scale;
    fprintf(f, "** AE-249/B flat plate, %d x %d S4 shells (flexvlm test generator)\n", nc, ns);
    fprintf(f, "*Heading\nae249 plate %d x %d\n", nc, ns);
    fprintf(f, "*node, nset=Nplate\n");
    for (int i = 0; i <= ns; i++)
        for (int j = 0; j <= nc; j++)
            fprintf(f, "%d, %.15g, %.15g, 0.\n", 1 + j + i * (nc + 1), s * CHORD * j / nc, s * SPAN * i / ns);
    fprintf(f, "*ELEMENT, TYPE=S4, ELSET=EPLATE\n");
    for (int i = 0; i < ns; i++)
        for (int j = 0; j < nc; j++) {
            int la = 1 + j + i * (nc + 1), ta = la + 1, lb = la + nc + 1, tb = lb + 1;
            /* LE_A, TE_A, TE_B, LE_B: counter-clockwise seen from +z */
            fprintf(f, "%d, %d, %d, %d, %d\n", 1 + j + i * nc, la, ta, tb, lb);
        }
    fprintf(f, "** the wetted surface: every node of the plate\n");
    fprintf(f, "*NSET, NSET=%s, GENERATE\n1, %d, 1\n", o->wetted, (ns + 1) * (nc + 1));
    fprintf(f, "*Nset, nset=ROOT\n");
    for (int j = 0; j <= nc; j++) /* ccx: at most 16 entries a line */
        fprintf(f, "%d%s", 1 + j, j == nc || j % 16 == 15 ? "\n" : ", ");
    fprintf(f, "*BOUNDARY\nROOT, 1, 6\n");
    fprintf(f, "*MATERIAL, NAME=AL2024\n*ELASTIC\n%.15g, 0.33\n*DENSITY\n2800.\n", o->E > 0.0 ? o->E : 69e9);
    fprintf(f, "*SHELL SECTION, ELSET=EPLATE, MATERIAL=%s\n%.15g\n", o->bad_material ? "NOSUCH" : "AL2024",
            s * 8.124e-4);
    if (o->with_step)
        fprintf(f, "*STEP\n*STATIC\n*END STEP\n");
    return fclose(f);
}

static const plate_opts GOOD = {1.0, 0.0, 0, 0, "WETTED"};

static char tmpdir[256];

static void path_in_tmp(char *buf, size_t n, const char *name) { snprintf(buf, n, "%s/%s", tmpdir, name); }

/* The test case with structure.input = inp (or the built-in plate for NULL). */
static int make_case(const fv_case *base, const char *inp, const char *wetted, fv_case *c)
{
    fv_error e;
    if (fv_case_copy(c, base, &e) != FV_OK)
        return -1;
    /* ccx prints 7 digits and its Newton stops at 1e-7 of the residual:
     * 1e-5 stagnated at 3e-5 m on the 16 x 40 model; CL and tip are
     * compared to 1e-2 */
    c->coupling.tolerance = 1e-4;
    if (inp) {
        snprintf(c->structure.input, sizeof c->structure.input, "%s", inp);
        snprintf(c->structure.wetted_nset, sizeof c->structure.wetted_nset, "%s", wetted);
    }
    return 0;
}

typedef struct {
    int rc;
    double CL, tip_z, seconds;
    int runs;
    char msg[FV_ERROR_MSG_LEN];
} run_out;

static run_out couple(const fv_case *c, const fv_mesh *m)
{
    run_out o;
    memset(&o, 0, sizeof o);
    o.CL = o.tip_z = NAN;
    fv_error e;
    fv_error_clear(&e);
    fv_solver *s = NULL;
    fv_structure_solver st;
    memset(&st, 0, sizeof st);
    fv_coupled_result r;
    memset(&r, 0, sizeof r);
    int rc = fv_solver_create(c, m, &s, &e);
    if (!rc)
        rc = fvccx_structure_create(c, m, NULL, &st, &e);
    if (!rc) {
        rc = fv_coupled_run(c, m, fv_aero_solver_fn, s, &st, NULL, &r, &e);
        o.CL = r.CL;
        o.tip_z = r.tip_displacement[2];
        fvccx_stats stats;
        fv_error ig;
        if (fvccx_structure_stats(&st, &stats, &ig) == FV_OK) {
            o.seconds = stats.total_seconds;
            o.runs = stats.runs;
        }
        fv_coupled_result_free(&r);
    }
    o.rc = rc;
    snprintf(o.msg, sizeof o.msg, "%s", rc ? e.msg : "");
    if (st.destroy)
        st.destroy(st.ctx);
    if (s)
        fv_solver_destroy(s);
    return o;
}

/* Largest z displacement of the plate .inp under a uniform 100 Pa, linear:
 * the shell mesh's own bending flexibility. */
static double uniform_tip(const char *inp, int n_nodes)
{
    char dir[512], path[1024];
    fv_error e;
    if (fvccx_job_create(tmpdir, dir, sizeof dir, &e) != FV_OK)
        return NAN;
    snprintf(path, sizeof path, "%s/job.inp", dir);
    FILE *f = fopen(path, "w");
    double w = NAN;
    if (f) {
        fprintf(f, "*INCLUDE, INPUT=%s\n*STEP\n*STATIC\n*DLOAD\nEPLATE, P, 100.\n*NODE PRINT, NSET=WETTED\nU\n"
                   "*END STEP\n", inp);
        fclose(f);
        double *u = malloc(3 * (size_t)n_nodes * sizeof *u);
        char *dat = NULL;
        snprintf(path, sizeof path, "%s/job.dat", dir);
        if (u && fvccx_run("ccx", dir, "job", 120.0, 1, NULL, &e) == FV_OK && fvccx_read_file(path, &dat, &e) == FV_OK &&
            fvccx_parse_set_displacements(dat, "WETTED", n_nodes, NULL, u, &e) == FV_OK) {
            w = 0.0;
            for (int k = 0; k < n_nodes; k++)
                w = u[3 * k + 2] > w ? u[3 * k + 2] : w;
        }
        free(dat);
        free(u);
    }
    fvccx_job_remove(dir, &e);
    return w;
}

static void validation(const fv_case *base, const fv_mesh *m)
{
    fv_case c;
    FVT_CHECK(make_case(base, NULL, NULL, &c) == 0);
    run_out ref = couple(&c, m);
    fv_case_free(&c);
    if (ref.rc)
        fprintf(stderr, "built-in plate: %s\n", ref.msg);
    FVT_CHECK(ref.rc == FV_OK);
    if (ref.rc)
        return;

    /* chordwise x spanwise elements; the lattice is 4 x 10 */
    static const struct {
        int nc, ns;
        const char *what;
    } meshes[] = {
        {4, 10, "same grid"}, {8, 20, "2x finer"}, {16, 40, "4x finer"}, {6, 15, "1.5x, not nested"}, {2, 5, "2x coarser"},
    };
    enum { NM = sizeof meshes / sizeof meshes[0] };
    printf("\nCalculiX user model vs built-in plate (lattice 4 x 10, 20 m/s, 5 deg, own weight; RBF mapping)\n");
    printf("%-24s %10s %10s %9s %9s %12s %7s %5s\n", "structural mesh", "CL", "tip [mm]", "dCL [%]", "dtip [%]",
           "w_unif [%]", "ccx [s]", "runs");
    printf("%-24s %10.6f %10.4f %9s %9s %12s %7.2f %5d\n", "built-in 4 x 10", ref.CL, 1e3 * ref.tip_z, "-", "-", "-",
           ref.seconds, ref.runs);
    double dcl[NM], dz[NM], wu[NM];
    for (int k = 0; k < NM; k++) {
        char inp[512], name[64];
        snprintf(name, sizeof name, "plate_%dx%d.inp", meshes[k].nc, meshes[k].ns);
        path_in_tmp(inp, sizeof inp, name);
        FVT_CHECK(write_plate(inp, meshes[k].nc, meshes[k].ns, &GOOD) == 0);
        /* the shell mesh's own convergence: its tip under a uniform load */
        wu[k] = uniform_tip(inp, (meshes[k].nc + 1) * (meshes[k].ns + 1));
        FVT_CHECK(wu[k] > 0.0);
        FVT_CHECK(make_case(base, inp, "wetted", &c) == 0); /* set names are case-insensitive */
        /* the default limit (10 % of the lattice) is a units guard; a coarse
         * model's nodes lie farther from the lattice's: say so */
        if (meshes[k].ns < 10)
            c.structure.mapping.max_distance = 0.1;
        run_out u = couple(&c, m);
        fv_case_free(&c);
        if (u.rc)
            fprintf(stderr, "%s: %s\n", name, u.msg);
        FVT_CHECK(u.rc == FV_OK);
        dcl[k] = 100.0 * (u.CL - ref.CL) / ref.CL;
        dz[k] = 100.0 * (u.tip_z - ref.tip_z) / ref.tip_z;
        char label[64];
        snprintf(label, sizeof label, "%d x %d (%s)", meshes[k].nc, meshes[k].ns, meshes[k].what);
        printf("%-24s %10.6f %10.4f %+9.3f %+9.3f %+12.3f %7.2f %5d\n", label, u.CL, 1e3 * u.tip_z, dcl[k], dz[k],
               100.0 * (wu[k] / wu[0] - 1.0), u.seconds, u.runs);
    }
    printf("(w_unif: the mesh's tip under a uniform pressure, linear, against the 4 x 10 mesh's)\n\n");
    /* The same grid (the mapping is the identity there): the built-in
     * plate's answer; what is left is the load within a panel (the lattice
     * node forces sit at the quarter chord, the plate's pressure on the
     * whole panel). */
    FVT_CHECK(fabs(dcl[0]) < 1.0);
    FVT_CHECK(fabs(dz[0]) < 1.5);
    /* Refining the structure converges: the 4x step changes less than the
     * 2x step, for CL and tip, and the shell's own uniform-load tip moves
     * the same way (the spread is the S4 mesh's, not the mapping's). */
    FVT_CHECK(fabs(dcl[2] - dcl[1]) < fabs(dcl[1] - dcl[0]));
    FVT_CHECK(fabs(dz[2] - dz[1]) < fabs(dz[1] - dz[0]));
    FVT_CHECK(fabs(wu[2] - wu[1]) < fabs(wu[1] - wu[0]));
    /* the not-nested 1.5x mesh lies between the 1x and 2x ones */
    FVT_CHECK((dz[3] - dz[0]) * (dz[1] - dz[3]) > 0.0);
    FVT_CHECK((dcl[3] - dcl[0]) * (dcl[1] - dcl[3]) > 0.0);
    /* and the coarse one on the other side of the same grid */
    FVT_CHECK(dz[4] < dz[0] && dcl[4] < dcl[0]);
}

/* The linear modes of the same-grid user model, mapped to the lattice,
 * against the built-in plate's (the mapping is the identity there, so
 * frequencies and shapes must agree to ccx's print precision). */
static void modes(const fv_case *base, const fv_mesh *m)
{
    char inp[512];
    path_in_tmp(inp, sizeof inp, "modes_4x10.inp");
    FVT_CHECK(write_plate(inp, 4, 10, &GOOD) == 0);
    fv_case cb, cu;
    FVT_CHECK(make_case(base, NULL, NULL, &cb) == 0);
    FVT_CHECK(make_case(base, inp, "WETTED", &cu) == 0);
    fv_structure_solver sb, su;
    fv_error e;
    fv_modes mb, mu;
    memset(&mb, 0, sizeof mb);
    memset(&mu, 0, sizeof mu);
    int rc = fvccx_structure_create(&cb, m, NULL, &sb, &e);
    if (!rc)
        rc = fvccx_structure_modes(&sb, NULL, 4, &mb, NULL, &e);
    int ru = fvccx_structure_create(&cu, m, NULL, &su, &e);
    if (!ru)
        ru = fvccx_structure_modes(&su, NULL, 4, &mu, NULL, &e);
    if (rc || ru)
        fprintf(stderr, "modes: %s\n", e.msg);
    FVT_CHECK(rc == FV_OK && ru == FV_OK);
    if (!rc && !ru) {
        FVT_CHECK(mu.n_nodes == m->n_nodes && mb.n_nodes == m->n_nodes);
        printf("linear modes, lattice nodes: built-in plate vs user model (same grid)\n");
        for (int k = 0; k < 4; k++) {
            double ab = 0.0, aa = 0.0, bb = 0.0;
            for (int i = 0; i < 3 * m->n_nodes; i++) {
                double a = mu.shape[3 * (size_t)k * (size_t)m->n_nodes + (size_t)i];
                double b = mb.shape[3 * (size_t)k * (size_t)m->n_nodes + (size_t)i];
                ab += a * b;
                aa += a * a;
                bb += b * b;
            }
            double mac = ab * ab / (aa * bb);
            printf("  mode %d: %.4f Hz vs %.4f Hz, MAC %.8f, |phi| ratio %.6f\n", k + 1, mu.omega[k] / (2 * M_PI),
                   mb.omega[k] / (2 * M_PI), mac, sqrt(aa / bb));
            FVT_NEAR(mu.omega[k] / mb.omega[k], 1.0, 1e-5);
            FVT_CHECK(mac > 1.0 - 1e-6);
            FVT_NEAR(sqrt(aa / bb), 1.0, 1e-4); /* mass-normalised both */
        }
    }
    fv_modes_free(&mb);
    fv_modes_free(&mu);
    if (!rc)
        sb.destroy(sb.ctx);
    if (!ru)
        su.destroy(su.ctx);
    fv_case_free(&cb);
    fv_case_free(&cu);
}

/* One bad input: FV_ERR_INVALID from the library with every word of want
 * in the message. */
static void refused(const fv_case *base, const fv_mesh *m, const char *inp, const char *wetted, const char *w1,
                    const char *w2)
{
    fv_case c;
    FVT_CHECK(make_case(base, inp, wetted, &c) == 0);
    fv_structure_solver st;
    fv_error e;
    fv_error_clear(&e);
    int rc = fvccx_structure_create(&c, m, NULL, &st, &e);
    printf("refused (rc %d): %s\n", rc, e.msg);
    FVT_CHECK(rc == FV_ERR_INVALID);
    FVT_CHECK(strstr(e.msg, w1) != NULL);
    FVT_CHECK(!w2 || strstr(e.msg, w2) != NULL);
    if (rc == FV_OK)
        st.destroy(st.ctx);
    fv_case_free(&c);
}

/* The case file of the source tree with structure.input and wetted_nset
 * (and the plate's keys removed) as text. */
static char *case_text(const char *inp, const char *wetted)
{
    char src[1024];
    fvt_source_path("tests/ccx/ae249_ccx_4x10.json", src, sizeof src);
    char *t = fvt_read_file(src);
    if (!t)
        return NULL;
    const char *at = strstr(t, "\"structure\"");
    const char *end = at ? strchr(at, '}') : NULL;
    if (!end)
        return free(t), NULL;
    size_t n = strlen(t) + strlen(inp) + 512;
    char *out = malloc(n);
    snprintf(out, n, "%.*s\"structure\": {\"model\": \"calculix\", \"input\": \"%s\", \"wetted_nset\": \"%s\", "
                     "\"gravity\": 9.81, \"mapping\": {\"method\": \"rbf\"}%s",
             (int)(at - t), t, inp, wetted, end);
    free(t);
    return out;
}

/* `flexvlm coupled` on a case naming inp: its exit status, stderr in log. */
static int cli_status(const char *inp, const char *wetted, const char *name, char *log, size_t n)
{
    char json[512], errp[512], cmd[2048];
    snprintf(json, sizeof json, "%s/%s.json", tmpdir, name);
    snprintf(errp, sizeof errp, "%s/%s.err", tmpdir, name);
    char *t = case_text(inp, wetted);
    if (!t)
        return -1;
    FILE *f = fopen(json, "w");
    if (!f)
        return free(t), -1;
    fputs(t, f);
    fclose(f);
    free(t);
    snprintf(cmd, sizeof cmd, "'%s' coupled '%s' --quiet >/dev/null 2>'%s'", FLEXVLM_CLI_EXE, json, errp);
    int st = system(cmd);
    char *e = fvt_read_file(errp);
    snprintf(log, n, "%s", e ? e : "");
    free(e);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void errors(const fv_case *base, const fv_mesh *m)
{
    char good[512], step[512], mm[512], bad[512];
    path_in_tmp(good, sizeof good, "good.inp");
    path_in_tmp(step, sizeof step, "with_step.inp");
    path_in_tmp(mm, sizeof mm, "in_mm.inp");
    path_in_tmp(bad, sizeof bad, "bad_material.inp");
    plate_opts o = GOOD;
    FVT_CHECK(write_plate(good, 4, 10, &o) == 0);
    o.with_step = 1;
    FVT_CHECK(write_plate(step, 4, 10, &o) == 0);
    o = GOOD;
    o.scale = 1000.0;
    FVT_CHECK(write_plate(mm, 4, 10, &o) == 0);
    o = GOOD;
    o.bad_material = 1;
    FVT_CHECK(write_plate(bad, 4, 10, &o) == 0);

    refused(base, m, good, "SKIN", "\"SKIN\"", "good.inp");       /* no such set: named, and the file */
    refused(base, m, step, "WETTED", "with_step.inp:", "*STEP");  /* file:line and the keyword */
    refused(base, m, mm, "WETTED", "metres", "in_mm.inp");        /* far from the lattice: units */
    refused(base, m, bad, "WETTED", "ccx rejects", "bad_material.inp");
    char missing[512];
    path_in_tmp(missing, sizeof missing, "missing.inp");
    refused(base, m, missing, "WETTED", "structure.input", "missing.inp");

    /* the same through the command line: exit status 2, the name on stderr */
    char log[4096];
    static const struct {
        const char *which, *wetted, *name, *word;
    } cli[] = {
        {"good", "SKIN", "cli_set", "SKIN"},
        {"step", "WETTED", "cli_step", "*STEP"},
        {"mm", "WETTED", "cli_mm", "metres"},
        {"bad", "WETTED", "cli_bad", "ccx rejects"},
    };
    for (size_t k = 0; k < sizeof cli / sizeof cli[0]; k++) {
        const char *inp = !strcmp(cli[k].which, "good") ? good
                          : !strcmp(cli[k].which, "step") ? step
                          : !strcmp(cli[k].which, "mm") ? mm
                                                         : bad;
        /* relative to the case file's folder (both are in tmpdir) */
        const char *rel = strrchr(inp, '/') + 1;
        int st = cli_status(rel, cli[k].wetted, cli[k].name, log, sizeof log);
        printf("flexvlm coupled (%s): exit %d: %s", cli[k].name, st, log);
        FVT_CHECK(st == 2);
        FVT_CHECK(strstr(log, cli[k].word) != NULL);
    }
}

int main(int argc, char **argv)
{
    setvbuf(stdout, NULL, _IOLBF, 0); /* the table between the FAIL lines */
    if (argc == 5 && !strcmp(argv[1], "--write-inp"))
        return write_plate(argv[2], atoi(argv[3]), atoi(argv[4]), &GOOD) == 0 ? 0 : 1;
    snprintf(tmpdir, sizeof tmpdir, "%s/fv-ccx-model-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(tmpdir)) {
        perror("mkdtemp");
        return 1;
    }
    fv_case base;
    fv_mesh m;
    if (fvt_case_mesh("tests/ccx/ae249_ccx_4x10.json", &base, &m) != 0)
        return 1;
    errors(&base, &m);
    modes(&base, &m);
    validation(&base, &m);
    fv_mesh_free(&m);
    fv_case_free(&base);
    char cmd[512];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", tmpdir);
    return fvt_finish("ccx_model");
}
