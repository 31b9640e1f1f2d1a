/* examples/wingbox/goland_wingbox.json (the CalculiX wing box, coupled to
 * the lattice through the mapping of its WETTED set) against
 * examples/goland.json (the flexvlm beam of the same EI and GJ) on the same
 * lattice and flow: `flexvlm coupled` on both, tip deflection, twist and
 * CL; then the box's normal modes through the CalculiX client (mapped to
 * the aerodynamic nodes) against the beam's and against ccx run directly
 * on the same .inp. */
#include "clirun.h"
#include "fvccx.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586
#define N_MODES 6

typedef struct {
    int converged;
    double CL, CL_rigid, dz, twist_deg;
} coupled_result;

static double num(const cJSON *o, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);
    return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

/* `flexvlm coupled case --json out`, then the summary; the tip twist (nose
 * up +) from the final tip LE and TE nodes of mesh m. */
static int run_coupled(const char *flexvlm, const char *case_path, const char *out, const fv_mesh *m,
                       coupled_result *r)
{
    char args[3000];
    memset(r, 0, sizeof *r);
    snprintf(args, sizeof args, "coupled '%s' --json '%s'", case_path, out);
    clirun_result cr = clirun(flexvlm, args);
    printf("flexvlm coupled %s: exit %d\n%s", case_path, cr.rc, cr.rc ? cr.err : "");
    int rc = cr.rc;
    clirun_free(&cr);
    cJSON *j = rc == 0 ? fvt_load_json(out) : NULL;
    if (!j)
        return -1;
    r->converged = cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(j, "converged"));
    r->CL = num(j, "CL");
    r->CL_rigid = num(j, "CL_rigid");
    const cJSON *tip = cJSON_GetObjectItemCaseSensitive(j, "tip_displacement");
    r->dz = cJSON_GetArraySize(tip) == 3 ? cJSON_GetArrayItem(tip, 2)->valuedouble : NAN;
    const cJSON *nodes = cJSON_GetObjectItemCaseSensitive(j, "nodes");
    const cJSON *le = cJSON_GetArrayItem(nodes, fv_mesh_node(m, m->nb, 0));
    const cJSON *te = cJSON_GetArrayItem(nodes, fv_mesh_node(m, m->nb, m->npc));
    r->twist_deg = NAN;
    if (cJSON_GetArraySize(nodes) == m->n_nodes && le && te) {
        double dx = cJSON_GetArrayItem(te, 0)->valuedouble - cJSON_GetArrayItem(le, 0)->valuedouble;
        double dzc = cJSON_GetArrayItem(te, 2)->valuedouble - cJSON_GetArrayItem(le, 2)->valuedouble;
        r->twist_deg = atan2(-dzc, dx) * 360.0 / TWO_PI;
    }
    printf("  converged %d, CL %.6f (rigid %.6f), tip dz %.6e m, tip twist %.4f deg\n", r->converged, r->CL,
           r->CL_rigid, r->dz, r->twist_deg);
    cJSON_Delete(j);
    return 0;
}

/* Shares of a mode on the lattice: torsion = sum (w_TE - w_LE)^2 over
 * sum (w_TE - w_LE)^2 + (w_TE + w_LE)^2 over the stations; lateral =
 * sum ux^2 / sum (ux^2 + uz^2) over all nodes. */
static void shares(const fv_mesh *m, const fv_modes *md, int k, double *tors, double *lat)
{
    const double *s = md->shape + 3 * (size_t)k * md->n_nodes;
    double t = 0, b = 0, ux = 0, uz = 0;
    for (int i = 1; i <= m->nb; i++) {
        double wl = s[3 * fv_mesh_node(m, i, 0) + 2], wt = s[3 * fv_mesh_node(m, i, m->npc) + 2];
        t += (wt - wl) * (wt - wl);
        b += (wt + wl) * (wt + wl);
    }
    for (int n = 0; n < md->n_nodes; n++) {
        ux += s[3 * n] * s[3 * n];
        uz += s[3 * n + 2] * s[3 * n + 2];
    }
    *tors = t / (t + b);
    *lat = ux / (ux + uz);
}

static double mac_z(const fv_modes *a, int i, const fv_modes *b, int j)
{
    const double *x = a->shape + 3 * (size_t)i * a->n_nodes, *y = b->shape + 3 * (size_t)j * b->n_nodes;
    double xy = 0, xx = 0, yy = 0;
    for (int n = 0; n < a->n_nodes; n++) {
        xy += x[3 * n + 2] * y[3 * n + 2];
        xx += x[3 * n + 2] * x[3 * n + 2];
        yy += y[3 * n + 2] * y[3 * n + 2];
    }
    return xy * xy / (xx * yy);
}

int main(void)
{
    char src[1024], buf[1024], dir[1024], path[1200], flexvlm[1024], box_case[1024], beam_case[1024];
    fv_error err = {0, ""};
    if (clirun_init() != 0)
        return 1;
    clirun_program("clients/cli/flexvlm", flexvlm, sizeof flexvlm);
    fvt_source_path("examples/wingbox/goland_wingbox.json", box_case, sizeof box_case);
    fvt_source_path("examples/goland.json", beam_case, sizeof beam_case);
    const char *tmp = getenv("TMPDIR");
    if (fvccx_job_create(tmp && *tmp ? tmp : "/tmp", dir, sizeof dir, &err) != FV_OK) {
        printf("%s\n", err.msg);
        return 1;
    }

    /* the example's .inp is the generator's default output, and its properties */
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 '%s' -o '%s/box.inp' --props '%s/box.json'",
             fvt_source_path("examples/wingbox/wingbox_inp.py", src, sizeof src), dir, dir);
    FVT_CHECK(system(cmd) == 0);
    snprintf(path, sizeof path, "%s/box.inp", dir);
    FVT_CHECK(fvt_same_file(path, fvt_source_path("examples/wingbox/goland_wingbox.inp", buf, sizeof buf)));
    snprintf(path, sizeof path, "%s/box.json", dir);
    cJSON *props = fvt_load_json(path);
    FVT_CHECK(props != NULL);

    fv_case bc, cc;
    fv_mesh bm, cm;
    if (fvt_case_mesh("examples/goland.json", &bc, &bm) != 0 ||
        fvt_case_mesh("examples/wingbox/goland_wingbox.json", &cc, &cm) != 0) {
        FVT_CHECK(!"cases read");
        return fvt_finish("wingbox_coupled");
    }
    FVT_CHECK(bm.n_nodes == cm.n_nodes && bm.nb == cm.nb && bm.npc == cm.npc);

    /* Vlasov, uniform torque t, root warping held: tip twist / Saint-Venant's
     * = 1 + 2 / (kL)^2 (1 - sech kL - kL tanh kL), k^2 = mu GJ / (E Gamma) */
    double GJ = num(props, "GJ"), L = num(props, "span");
    double mu = 1.0 - GJ / num(props, "G") / num(props, "polar_Ip");
    double kL = L * sqrt(mu * GJ / (num(props, "E") * num(props, "warping_constant")));
    double ratio = 1.0 + 2.0 / (kL * kL) * (1.0 - 1.0 / cosh(kL) - kL * tanh(kL));
    printf("uniform torque: Vlasov tip twist = %.4f of Saint-Venant's (kL = %.3f)\n", ratio, kL);
    /* the beam case with GJ / ratio: the same tip twist under a uniform torque */
    cJSON *ge = fvt_load_json(beam_case);
    cJSON *gst = cJSON_GetObjectItemCaseSensitive(ge, "structure");
    cJSON_SetNumberValue(cJSON_GetObjectItemCaseSensitive(gst, "GJ"), GJ / ratio);
    char eff_case[1200];
    snprintf(eff_case, sizeof eff_case, "%s/goland_gj_eff.json", dir);
    char *text = cJSON_Print(ge);
    FILE *f = fopen(eff_case, "w");
    FVT_CHECK(f && text);
    if (f && text)
        fputs(text, f);
    if (f)
        fclose(f);
    free(text);
    cJSON_Delete(ge);

    coupled_result rb, rx, re;
    char out[1200];
    snprintf(out, sizeof out, "%s/box_out.json", dir);
    FVT_CHECK(run_coupled(flexvlm, box_case, out, &cm, &rx) == 0);
    snprintf(out, sizeof out, "%s/beam_out.json", dir);
    FVT_CHECK(run_coupled(flexvlm, beam_case, out, &bm, &rb) == 0);
    snprintf(out, sizeof out, "%s/beam_eff_out.json", dir);
    FVT_CHECK(run_coupled(flexvlm, eff_case, out, &bm, &re) == 0);

    printf("\n| coupled, 100 m/s, 2 deg | box (ccx) | beam | beam, GJ / %.4f | box/beam - 1 | box/beam(GJ eff) - 1 |\n",
           ratio);
    printf("|---|---|---|---|---|---|\n");
    printf("| tip deflection [m] | %.6g | %.6g | %.6g | %+.2f %% | %+.2f %% |\n", rx.dz, rb.dz, re.dz,
           100 * (rx.dz / rb.dz - 1), 100 * (rx.dz / re.dz - 1));
    printf("| tip twist [deg] | %.4f | %.4f | %.4f | %+.1f %% | %+.1f %% |\n", rx.twist_deg, rb.twist_deg,
           re.twist_deg, 100 * (rx.twist_deg / rb.twist_deg - 1), 100 * (rx.twist_deg / re.twist_deg - 1));
    printf("| CL / CL_rigid - 1 | %.4f %% | %.4f %% | %.4f %% | | |\n\n", 100 * (rx.CL / rx.CL_rigid - 1),
           100 * (rb.CL / rb.CL_rigid - 1), 100 * (re.CL / re.CL_rigid - 1));
    FVT_CHECK(rx.converged && rb.converged && re.converged);
    FVT_REL(rx.CL_rigid, rb.CL_rigid, 1e-12);   /* the same lattice and flow */
    /* Bending is the beam's (test_wingbox: 0.7 %); the box twists less,
     * its clamped root holding the warping (21 % under a uniform torque),
     * and so carries less of the lift the twist adds. Stated bands: */
    FVT_CHECK(rx.dz < rb.dz && rx.dz > 0.90 * rb.dz);
    FVT_CHECK(rx.twist_deg < 0.8 * rb.twist_deg && rx.twist_deg > 0.5 * rb.twist_deg);
    FVT_CHECK(rx.CL > rx.CL_rigid && rx.CL < rb.CL);
    /* the beam stiffened by the uniform-torque factor is nearer, within 4 % */
    FVT_CHECK(fabs(rx.dz / re.dz - 1) < fabs(rx.dz / rb.dz - 1));
    FVT_REL(rx.dz, re.dz, 0.04);

    /* Modes: through the client (the user's model, mapped to the lattice)... */
    fvccx_options o;
    fvccx_options_init(&o);
    o.work_base = dir;
    fv_structure_solver cs;
    memset(&cs, 0, sizeof cs);
    fv_modes mx, mb, md;
    memset(&mx, 0, sizeof mx);
    memset(&mb, 0, sizeof mb);
    memset(&md, 0, sizeof md);
    int rc = fvccx_structure_create(&cc, &cm, &o, &cs, &err);
    if (rc == FV_OK)
        rc = fvccx_structure_modes(&cs, NULL, N_MODES, &mx, NULL, &err);
    if (rc != FV_OK)
        printf("box modes: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    /* ... ccx on the same .inp directly ... */
    snprintf(path, sizeof path, "%s/direct.inp", dir);
    f = fopen(path, "w");
    if (f) {
        fprintf(f, "*INCLUDE, INPUT=%s\n*STEP\n*FREQUENCY\n%d\n*NODE PRINT, NSET=NALL\nU\n*END STEP\n",
                fvt_source_path("examples/wingbox/goland_wingbox.inp", buf, sizeof buf), N_MODES);
        fclose(f);
    }
    char *dat = NULL;
    int rd = fvccx_run("ccx", dir, "direct", 120.0, 1, NULL, &err);
    snprintf(path, sizeof path, "%s/direct.dat", dir);
    if (rd == FV_OK)
        rd = fvccx_read_file(path, &dat, &err);
    if (rd == FV_OK)
        rd = fvccx_parse_modes(dat, (int)num(props, "n_nodes"), N_MODES, &md, NULL, &err);
    if (rd != FV_OK)
        printf("direct modes: %s\n", err.msg);
    FVT_CHECK(rd == FV_OK);
    free(dat);
    /* ... and the beam of the same section, the box's inertias */
    bc.structure.sections[0].torsional_inertia = num(props, "torsional_inertia");
    bc.structure.sections[0].flap_rotary_inertia = num(props, "flap_rotary_inertia");
    bc.structure.sections[0].chord_rotary_inertia = num(props, "chord_rotary_inertia");
    fv_structure_solver bs;
    memset(&bs, 0, sizeof bs);
    int rb_ = fv_beam_structure_create(&bc, &bm, NULL, &bs, &err);
    if (rb_ == FV_OK)
        rb_ = fv_beam_structure_modes(&bs, N_MODES, &mb, &err);
    if (rb_ != FV_OK)
        printf("beam modes: %s\n", err.msg);
    FVT_CHECK(rb_ == FV_OK);

    if (rc == FV_OK && rd == FV_OK && rb_ == FV_OK) {
        printf("mode | box via client [Hz] | ccx direct [Hz] | torsion, lateral share | beam [Hz] | torsion, lateral share\n");
        for (int k = 0; k < N_MODES; k++) {
            double tx, lx, tb, lb;
            shares(&cm, &mx, k, &tx, &lx);
            shares(&bm, &mb, k, &tb, &lb);
            printf("%4d | %10.5f | %10.5f | %.3f %.3f | %10.5f | %.3f %.3f\n", k + 1, mx.omega[k] / TWO_PI,
                   md.omega[k] / TWO_PI, tx, lx, mb.omega[k] / TWO_PI, tb, lb);
            FVT_REL(mx.omega[k], md.omega[k], 1e-6);   /* the same model, the same eigenvalues */
        }
        /* the beam's first out-of-plane bending and torsion modes, the box's by MAC (z at the aero nodes) */
        int pick[2] = {-1, -1};
        for (int k = 0; k < N_MODES; k++) {
            double t, l;
            shares(&bm, &mb, k, &t, &l);
            if (l < 0.5 && pick[t > 0.5] < 0)
                pick[t > 0.5] = k;
        }
        FVT_CHECK(pick[0] >= 0 && pick[1] >= 0);
        for (int kind = 0; kind < 2 && pick[0] >= 0 && pick[1] >= 0; kind++) {
            int best = 0;
            double bmac = -1;
            for (int k = 0; k < N_MODES; k++) {
                double t, l;
                shares(&cm, &mx, k, &t, &l);
                double v = l < 0.5 ? mac_z(&mx, k, &mb, pick[kind]) : 0.0;
                if (v > bmac) {
                    bmac = v;
                    best = k;
                }
            }
            double fx = mx.omega[best] / TWO_PI, fb = mb.omega[pick[kind]] / TWO_PI;
            printf("1st %s at the aero nodes: box %.5f Hz (mode %d), beam %.5f Hz (mode %d), MAC %.4f, "
                   "box/beam - 1 = %+.2f %%\n",
                   kind ? "torsion" : "bending", fx, best + 1, fb, pick[kind] + 1, bmac, 100 * (fx / fb - 1));
            FVT_CHECK(bmac > 0.95);
            if (kind == 0)
                FVT_REL(fx, fb, 0.02);
            else   /* the root's warping restraint: +15 % in test_wingbox */
                FVT_CHECK(fx > 1.05 * fb && fx < 1.25 * fb);
        }
    }
    fv_modes_free(&mx);
    fv_modes_free(&mb);
    fv_modes_free(&md);
    if (cs.destroy)
        cs.destroy(cs.ctx);
    if (bs.destroy)
        bs.destroy(bs.ctx);
    fv_mesh_free(&bm);
    fv_mesh_free(&cm);
    fv_case_free(&bc);
    fv_case_free(&cc);
    cJSON_Delete(props);
    if (fvccx_job_remove(dir, &err) != FV_OK)
        printf("%s\n", err.msg);
    return fvt_finish("wingbox_coupled");
}
