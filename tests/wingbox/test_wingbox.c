/* The CalculiX wing box of examples/wingbox/wingbox_inp.py (written at test
 * time into a job directory, then real ccx runs of decks that *INCLUDE it)
 * against the flexvlm beam of the same section properties and the closed
 * forms: static tip force and tip torque (linear steps), first bending and
 * first torsion frequencies. Two boxes: the Goland one (nu = 0.33, mass
 * centre at 43 % chord, 10 % aft of the elastic axis: bending and torsion
 * coupled) and the same box with nu = 0 and the mass centre on the axis,
 * whose uncoupled modes the closed forms describe. */
#include "fvccx.h"
#include "fvtest.h"

#include <cjson/cJSON.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define TWO_PI 6.283185307179586
#define PI 3.141592653589793
#define N_MODES 6

typedef struct {
    char dir[1024];
    cJSON *props;
    int n;            /* nodes */
    double *xyz;      /* 3 n, from the .inp */
    int ns;           /* span elements: stations 0..ns */
    double L, x_ea;
} box;

static double prop(const box *b, const char *key)
{
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(b->props, key);
    if (!cJSON_IsNumber(v)) {
        printf("props: no number '%s'\n", key);
        fvt_check_(0, __FILE__, __LINE__, key);
        return NAN;
    }
    return v->valuedouble;
}

/* The *NODE block of the generated model. */
static int read_nodes(box *b, const char *path)
{
    char *text = fvt_read_file(path);
    if (!text)
        return -1;
    const char *p = strstr(text, "*NODE, NSET=NALL\n");
    int cap = 0;
    b->n = 0;
    if (p)
        p = strchr(p, '\n') + 1;
    while (p && *p && *p != '*') {
        int id;
        double x, y, z;
        if (sscanf(p, "%d, %lf, %lf, %lf", &id, &x, &y, &z) != 4 || id != b->n + 1)
            break;
        if (b->n == cap) {
            cap = cap ? 2 * cap : 256;
            b->xyz = realloc(b->xyz, sizeof(double) * 3 * (size_t)cap);
        }
        b->xyz[3 * b->n] = x;
        b->xyz[3 * b->n + 1] = y;
        b->xyz[3 * b->n + 2] = z;
        b->n++;
        p = strchr(p, '\n');
        p = p ? p + 1 : NULL;
    }
    free(text);
    return b->n > 0 ? 0 : -1;
}

static int box_open(box *b, const char *options)
{
    char script[1024], cmd[4096], path[1100];
    fv_error err = {0, ""};
    memset(b, 0, sizeof *b);
    const char *tmp = getenv("TMPDIR");
    if (fvccx_job_create(tmp && *tmp ? tmp : "/tmp", b->dir, sizeof b->dir, &err) != FV_OK) {
        printf("job dir: %s\n", err.msg);
        return -1;
    }
    fvt_source_path("examples/wingbox/wingbox_inp.py", script, sizeof script);
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 '%s' -o '%s/box.inp' --props '%s/box.json' %s", script, b->dir,
             b->dir, options);
    printf("%s\n", cmd);
    fflush(stdout);
    if (system(cmd) != 0) {
        printf("generator failed\n");
        return -1;
    }
    snprintf(path, sizeof path, "%s/box.json", b->dir);
    b->props = fvt_load_json(path);
    snprintf(path, sizeof path, "%s/box.inp", b->dir);
    if (!b->props || read_nodes(b, path) != 0) {
        printf("cannot read the generated model in %s\n", b->dir);
        return -1;
    }
    b->ns = (int)prop(b, "n_span");
    b->L = prop(b, "span");
    b->x_ea = prop(b, "x_elastic_axis");
    return prop(b, "n_nodes") == b->n ? 0 : -1;
}

static void box_close(box *b)
{
    fv_error err = {0, ""};
    cJSON_Delete(b->props);
    free(b->xyz);
    if (b->dir[0] && fvccx_job_remove(b->dir, &err) != FV_OK)
        printf("%s\n", err.msg);
}

/* Writes dir/job.inp (the model included, then step) and runs ccx; the .dat
 * text in *dat (free it). */
static int run_ccx(const box *b, const char *job, const char *step, char **dat)
{
    char path[1200];
    fv_error err = {0, ""};
    snprintf(path, sizeof path, "%s/%s.inp", b->dir, job);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fprintf(f, "*INCLUDE, INPUT=box.inp\n%s", step);
    fclose(f);
    fvccx_run_info info;
    if (fvccx_run("ccx", b->dir, job, 120.0, 1, &info, &err) != FV_OK) {
        printf("ccx %s: %s\n", job, err.msg);
        return -1;
    }
    printf("ccx %s: %.2f s\n", job, info.seconds);
    snprintf(path, sizeof path, "%s/%s.dat", b->dir, job);
    if (fvccx_read_file(path, dat, &err) != FV_OK) {
        printf("%s\n", err.msg);
        return -1;
    }
    return 0;
}

/* Bending w (mean uz, i.e. at the box centre, which is the elastic axis)
 * and twist (nose up +, minus the least-squares slope of uz over x) of the
 * nodes of station j, from displacements u (3 n). */
static void station_motion3(const box *b, const double *u, int j, double *w, double *theta, double *lateral)
{
    double y = b->L * j / b->ns, sx = 0, sw = 0, sxx = 0, sxw = 0, su = 0;
    int c = 0;
    for (int k = 0; k < b->n; k++) {
        if (fabs(b->xyz[3 * k + 1] - y) > 1e-9 * b->L)
            continue;
        double x = b->xyz[3 * k] - b->x_ea, wz = u[3 * k + 2];
        sx += x;
        sw += wz;
        sxx += x * x;
        sxw += x * wz;
        su += u[3 * k];
        c++;
    }
    *w = sw / c;
    *theta = -(sxw - sx * sw / c) / (sxx - sx * sx / c);
    if (lateral)
        *lateral = su / c;
}

static void station_motion(const box *b, const double *u, int j, double *w, double *theta)
{
    station_motion3(b, u, j, w, theta, NULL);
}

/* The static step: a force P [N] up spread equally over the tip nodes (the
 * tip section is symmetric about the box centre, the shear centre), plus a
 * torque T [N m] nose up as vertical forces linear in x over the tip nodes. */
static int static_run(const box *b, double P, double T, double *u)
{
    size_t cap = 64 * (size_t)b->n + 256;
    char *step = malloc(cap), *dat = NULL;
    size_t len = (size_t)snprintf(step, cap, "*STEP\n*STATIC\n*CLOAD\n");
    double sxx = 0;
    int nt = 0;
    for (int k = 0; k < b->n; k++)
        if (fabs(b->xyz[3 * k + 1] - b->L) < 1e-9 * b->L) {
            double x = b->xyz[3 * k] - b->x_ea;
            sxx += x * x;
            nt++;
        }
    for (int k = 0; k < b->n; k++)
        if (fabs(b->xyz[3 * k + 1] - b->L) < 1e-9 * b->L) {
            double x = b->xyz[3 * k] - b->x_ea;
            len += (size_t)snprintf(step + len, cap - len, "%d, 3, %.12e\n", k + 1, P / nt - T * x / sxx);
        }
    snprintf(step + len, cap - len, "*NODE PRINT, NSET=NALL\nU\n*END STEP\n");
    fv_error err = {0, ""};
    int rc = run_ccx(b, P != 0 ? "force" : "torque", step, &dat);
    if (rc == 0 && fvccx_parse_displacements(dat, b->n, u, &err) != FV_OK) {
        printf("%s\n", err.msg);
        rc = -1;
    }
    free(step);
    free(dat);
    return rc;
}

/* The flexvlm beam of the box's section properties: ne elements on the
 * elastic axis, chord along +x (aft). */
static fv_beam *beam_of(const box *b, int ne)
{
    fv_section s;
    memset(&s, 0, sizeof s);
    s.EA = prop(b, "EA");
    s.GJ = prop(b, "GJ");
    s.EI_flap = prop(b, "EI_flap");
    s.EI_chord = prop(b, "EI_chord");
    s.mass_per_length = prop(b, "mass_per_length");
    s.mass_offset = prop(b, "mass_offset");
    s.torsional_inertia = prop(b, "torsional_inertia");
    s.flap_rotary_inertia = prop(b, "flap_rotary_inertia");
    s.chord_rotary_inertia = prop(b, "chord_rotary_inertia");
    double *xyz = calloc(3 * (size_t)(ne + 1), sizeof(double));
    double *chord = calloc(3 * (size_t)ne, sizeof(double));
    for (int k = 0; k <= ne; k++) {
        xyz[3 * k] = b->x_ea;
        xyz[3 * k + 1] = b->L * k / ne;
    }
    for (int e = 0; e < ne; e++)
        chord[3 * e] = 1.0;
    fv_beam_def d;
    memset(&d, 0, sizeof d);
    d.n_nodes = ne + 1;
    d.xyz = xyz;
    d.chord_ref = chord;
    d.sections = &s;
    d.n_sections = 1;
    fv_beam *beam = NULL;
    fv_error err = {0, ""};
    if (fv_beam_create(&d, NULL, &beam, &err) != FV_OK)
        printf("beam: %s\n", err.msg);
    free(xyz);
    free(chord);
    return beam;
}

/* Tip deflection and twist of the beam under a tip force P and torque T. */
static int beam_static(fv_beam *beam, double P, double T, double *w, double *theta)
{
    int n = fv_beam_n_nodes(beam);
    double *f = calloc(3 * (size_t)n, sizeof(double)), *mo = calloc(3 * (size_t)n, sizeof(double));
    f[3 * (n - 1) + 2] = P;
    mo[3 * (n - 1) + 1] = T;
    fv_beam_loads ld;
    memset(&ld, 0, sizeof ld);
    ld.node_force = f;
    ld.node_moment = mo;
    fv_error err = {0, ""};
    fv_beam_reset(beam);
    int rc = fv_beam_solve(beam, &ld, &err);
    if (rc != FV_OK)
        printf("beam solve: %s\n", err.msg);
    double u[3], r[3];
    fv_beam_node_displacement(beam, n - 1, u);
    fv_beam_node_rotation(beam, n - 1, r);
    *w = u[2];
    *theta = r[1];
    fv_beam_reset(beam);
    free(f);
    free(mo);
    return rc;
}

/* Modal vectors on the stations 1..ns: (w, r theta) per station. */
static void mac_vectors(int ns, const double *w, const double *th, double r, double *v)
{
    for (int j = 0; j < ns; j++) {
        v[2 * j] = w[j];
        v[2 * j + 1] = r * th[j];
    }
}

static double mac(int n, const double *a, const double *b)
{
    double ab = 0, aa = 0, bb = 0;
    for (int i = 0; i < n; i++) {
        ab += a[i] * b[i];
        aa += a[i] * a[i];
        bb += b[i] * b[i];
    }
    return ab * ab / (aa * bb);
}

/* Torsion share of a modal vector: sum (r theta)^2 / sum (w^2 + (r theta)^2). */
static double torsion_share(int ns, const double *v)
{
    double t = 0, all = 0;
    for (int j = 0; j < ns; j++) {
        t += v[2 * j + 1] * v[2 * j + 1];
        all += v[2 * j] * v[2 * j] + v[2 * j + 1] * v[2 * j + 1];
    }
    return t / all;
}

typedef struct {
    double f_box[2], f_beam[2], f_closed[2], mac[2];
} freq_result;

/* First bending (0) and first torsion (1) frequencies [Hz] of box and beam,
 * the box modes paired with the beam's by MAC over the stations. */
static int frequencies(const box *b, freq_result *fr)
{
    char *dat = NULL;
    char step[256];
    snprintf(step, sizeof step, "*STEP\n*FREQUENCY\n%d\n*NODE PRINT, NSET=NALL\nU\n*END STEP\n", N_MODES);
    if (run_ccx(b, "modes", step, &dat) != 0)
        return -1;
    fv_modes md;
    memset(&md, 0, sizeof md);
    fv_error err = {0, ""};
    int rc = fvccx_parse_modes(dat, b->n, N_MODES, &md, NULL, &err);
    free(dat);
    if (rc != FV_OK) {
        printf("%s\n", err.msg);
        return -1;
    }
    int ns = b->ns, nv = 2 * ns;
    double r = 0.5 * prop(b, "chord");
    double *vbox = calloc((size_t)N_MODES * nv, sizeof(double)), *vbeam = calloc((size_t)N_MODES * nv, sizeof(double));
    double *w = calloc((size_t)ns, sizeof(double)), *th = calloc((size_t)ns, sizeof(double));
    /* in-plane (chordwise) modes have neither w nor theta: told apart by
     * their lateral motion, share = sum ux^2 / sum (ux^2 + w^2 + (r theta)^2) */
    double lat_box[N_MODES], lat_beam[N_MODES];
    for (int m = 0; m < N_MODES; m++) {
        double ul, sl = 0, sv = 0;
        for (int j = 1; j <= ns; j++) {
            station_motion3(b, md.shape + 3 * (size_t)m * b->n, j, &w[j - 1], &th[j - 1], &ul);
            sl += ul * ul;
            sv += w[j - 1] * w[j - 1] + r * r * th[j - 1] * th[j - 1];
        }
        lat_box[m] = sl / (sl + sv);
        mac_vectors(ns, w, th, r, vbox + (size_t)m * nv);
    }
    /* the beam with one element per box station, so nodes and stations coincide */
    fv_beam *beam = beam_of(b, ns);
    double om[N_MODES];
    double *phi = calloc((size_t)N_MODES * 6 * (ns + 1), sizeof(double));
    rc = beam ? fv_beam_modes(beam, N_MODES, om, phi, &err) : FV_ERR_INVALID;
    if (rc != FV_OK)
        printf("beam modes: %s\n", err.msg);
    for (int m = 0; rc == FV_OK && m < N_MODES; m++) {
        double sl = 0, sv = 0;
        for (int j = 1; j <= ns; j++) {
            const double *pj = phi + (size_t)m * 6 * (ns + 1) + 6 * j;
            w[j - 1] = pj[2];
            th[j - 1] = pj[4];
            sl += pj[0] * pj[0];
            sv += pj[2] * pj[2] + r * r * pj[4] * pj[4];
        }
        lat_beam[m] = sl / (sl + sv);
        mac_vectors(ns, w, th, r, vbeam + (size_t)m * nv);
    }
    printf("mode  box Hz    torsion  lateral | beam Hz   torsion  lateral (shares)\n");
    for (int m = 0; rc == FV_OK && m < N_MODES; m++)
        printf("%4d  %8.4f  %6.3f   %6.3f  | %8.4f  %6.3f   %6.3f\n", m + 1, md.omega[m] / TWO_PI,
               torsion_share(ns, vbox + (size_t)m * nv), lat_box[m], om[m] / TWO_PI,
               torsion_share(ns, vbeam + (size_t)m * nv), lat_beam[m]);
    /* the beam's first out-of-plane mode of each kind (torsion share below /
     * above 1/2) */
    int pick[2] = {-1, -1};
    for (int m = 0; rc == FV_OK && m < N_MODES; m++) {
        if (lat_beam[m] > 0.5)
            continue;
        int kind = torsion_share(ns, vbeam + (size_t)m * nv) > 0.5;
        if (pick[kind] < 0)
            pick[kind] = m;
    }
    double EI = prop(b, "EI_flap"), GJ = prop(b, "GJ"), mu = prop(b, "mass_per_length"),
           I = prop(b, "torsional_inertia"), L = b->L;
    fr->f_closed[0] = 1.8751040687 * 1.8751040687 * sqrt(EI / (mu * L * L * L * L)) / TWO_PI;
    fr->f_closed[1] = 0.5 * PI * sqrt(GJ / (I * L * L)) / TWO_PI;
    for (int kind = 0; kind < 2; kind++) {
        if (pick[kind] < 0) {
            rc = -1;
            break;
        }
        int best = 0;
        double bm = -1;
        for (int m = 0; m < N_MODES; m++) {
            double v = lat_box[m] > 0.5 ? 0.0 : mac(nv, vbox + (size_t)m * nv, vbeam + (size_t)pick[kind] * nv);
            if (v > bm) {
                bm = v;
                best = m;
            }
        }
        fr->f_box[kind] = md.omega[best] / TWO_PI;
        fr->f_beam[kind] = om[pick[kind]] / TWO_PI;
        fr->mac[kind] = bm;
    }
    fv_beam_destroy(beam);
    fv_modes_free(&md);
    free(vbox);
    free(vbeam);
    free(w);
    free(th);
    free(phi);
    return rc == FV_OK ? 0 : -1;
}

/* First torsion frequency [rad/s] of a uniform cantilever with the root's
 * warping held (Vlasov: GJ theta" - EG theta"" = -I omega^2 theta, EG =
 * E Gamma / mu as in the static case; theta = theta' = 0 at the root, no
 * bimoment and no torque at the tip). With s^2 = alpha^2 and -beta^2 the
 * roots of EG s^4 - GJ s^2 - I omega^2 = 0, the 2 x 2 determinant of the
 * tip conditions (divided by 1 / cosh(alpha L)) is found by a scan and
 * bisection; EG -> 0 gives pi/2 sqrt(GJ / I) / L. */
static double vlasov_det(double om, double GJ, double EG, double I, double L)
{
    double q = sqrt(GJ * GJ + 4 * EG * I * om * om);
    double al = sqrt((q + GJ) / (2 * EG)), be = sqrt((q - GJ) / (2 * EG));
    double th = tanh(al * L), sc = 1.0 / cosh(al * L), sn = sin(be * L), cs = cos(be * L);
    /* rows theta"(L) = 0 and the tip torque GJ theta' - EG theta"' = 0 in
     * (A, D): a11 = al^2 th + al be sn sc, a12 = -al^2 - be^2 cs sc,
     * a21 = -1/al - al cs sc / be^2, a22 = th / al - sn sc / be. Their
     * determinant is sc times the expression below; written out so that
     * the O(al) terms, which cancel (th^2 - 1 = -sc^2), are not subtracted */
    return -2.0 * al * sc + th * sn * (be - al * al / be) - cs * (al * al * al / (be * be) + be * be / al);
}

static double vlasov_torsion_omega(double GJ, double EG, double I, double L)
{
    double w0 = 0.5 * PI / L * sqrt(GJ / I), lo = 0.5 * w0, flo = vlasov_det(lo, GJ, EG, I, L);
    for (int i = 1; i <= 4000; i++) {
        double hi = 0.5 * w0 + 2.5 * w0 * i / 4000, fhi = vlasov_det(hi, GJ, EG, I, L);
        if ((flo > 0) != (fhi > 0)) {
            for (int it = 0; it < 100; it++) {
                double mid = 0.5 * (lo + hi), fm = vlasov_det(mid, GJ, EG, I, L);
                if ((fm > 0) == (flo > 0)) {
                    lo = mid;
                    flo = fm;
                } else
                    hi = mid;
            }
            return 0.5 * (lo + hi);
        }
        lo = hi;
        flo = fhi;
    }
    return NAN;
}

static void row(const char *q, double box_, double beam_, double closed)
{
    printf("| %-44s | %12.6g | %12.6g | %12.6g | %+7.2f | %+7.2f |\n", q, box_, beam_, closed,
           100.0 * (box_ / beam_ - 1.0), 100.0 * (box_ / closed - 1.0));
}

int main(void)
{
    const double P = 1000.0, T = 1000.0;
    box g, u0, gi;
    memset(&u0, 0, sizeof u0);
    memset(&gi, 0, sizeof gi);
    if (box_open(&g, "") != 0 || box_open(&u0, "--nu 0 --cg 0.33") != 0 || box_open(&gi, "--inertia 8.6429") != 0) {
        FVT_CHECK(!"generated the boxes");
        box_close(&g);
        box_close(&u0);
        box_close(&gi);
        return fvt_finish("wingbox");
    }

    /* the default box is sized for examples/goland.json's beam */
    char path[1024];
    cJSON *gc = fvt_load_json(fvt_source_path("examples/goland.json", path, sizeof path));
    const cJSON *st = cJSON_GetObjectItemCaseSensitive(gc, "structure");
    const char *keys[] = {"EI_flap", "GJ", "mass_per_length", "mass_offset"};
    for (int i = 0; i < 4; i++) {
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(st, keys[i]);
        FVT_CHECK(cJSON_IsNumber(v));
        if (cJSON_IsNumber(v))
            FVT_REL(prop(&g, keys[i]), v->valuedouble, 1e-9);
    }
    /* --inertia widens the box until the web masses give the Goland beam's
     * torsional inertia; EI, GJ, m and the mass centre stay */
    FVT_REL(prop(&gi, "torsional_inertia"), 8.6429, 1e-9);
    for (int i = 0; i < 4; i++) {
        const cJSON *v = cJSON_GetObjectItemCaseSensitive(st, keys[i]);
        if (cJSON_IsNumber(v))
            FVT_REL(prop(&gi, keys[i]), v->valuedouble, 1e-9);
    }
    cJSON_Delete(gc);

    double EI = prop(&g, "EI_flap"), GJ = prop(&g, "GJ"), L = g.L;
    double *u = calloc(3 * (size_t)(g.n > u0.n ? g.n : u0.n), sizeof(double));

    /* closed forms: Euler-Bernoulli + web shear; Saint-Venant, and Vlasov
     * with the root's warping held (Benscoter's mu = 1 - J / Ip for the
     * closed cell): theta = T / GJ (L - tanh(k L) / k), k^2 = mu GJ / E Gamma */
    double w_eb = P * L * L * L / (3 * EI), w_sh = P * L / prop(&g, "web_shear_stiffness");
    double th_sv = T * L / GJ;
    double J = GJ / prop(&g, "G"), muB = 1.0 - J / prop(&g, "polar_Ip");
    double k = sqrt(muB * GJ / (prop(&g, "E") * prop(&g, "warping_constant")));
    double th_v = T / GJ * (L - tanh(k * L) / k);

    double w_force = NAN, th_force = NAN, w_force0 = NAN, th_tip = NAN, rate = NAN, w_torque = NAN;
    /* the beam: tip deflection under the force, tip twist under the torque */
    double wb = NAN, thbt = NAN, dummy = NAN;
    fv_beam *beam = beam_of(&g, 48);
    FVT_CHECK(beam != NULL);
    FVT_CHECK(beam && beam_static(beam, P, 0, &wb, &dummy) == FV_OK);
    FVT_CHECK(beam && beam_static(beam, 0, T, &dummy, &thbt) == FV_OK);
    fv_beam_destroy(beam);

    if (static_run(&g, P, 0, u) == 0)
        station_motion(&g, u, g.ns, &w_force, &th_force);
    if (static_run(&u0, P, 0, u) == 0)
        station_motion(&u0, u, u0.ns, &w_force0, &dummy);
    if (static_run(&g, 0, T, u) == 0) {
        double th_a, th_b, w_a;
        station_motion(&g, u, g.ns, &w_torque, &th_tip);
        for (int j = 1; j <= g.ns; j++) {
            double t1, t0, ww;
            station_motion(&g, u, j, &ww, &t1);
            station_motion(&g, u, j - 1, &ww, &t0);
            if (j % 2 == 0)
                printf("station %2d (y = %.3f m): twist %.6e rad, local rate / (T/GJ) %.4f\n", j, j * L / g.ns, t1,
                       (t1 - t0) / (L / g.ns) / (T / GJ));
        }
        int ja = (int)lround(0.7 * g.ns), jb = (int)lround(0.8 * g.ns);
        station_motion(&g, u, ja, &w_a, &th_a);
        station_motion(&g, u, jb, &w_a, &th_b);
        rate = (th_b - th_a) / ((jb - ja) * L / g.ns);
    }
    freq_result fg, f0;
    memset(&fg, 0, sizeof fg);
    memset(&f0, 0, sizeof f0);
    freq_result fi;
    memset(&fi, 0, sizeof fi);
    int okg = frequencies(&g, &fg) == 0, ok0 = frequencies(&u0, &f0) == 0, oki = frequencies(&gi, &fi) == 0;
    FVT_CHECK(okg && ok0 && oki);

    printf("\n| quantity | box (ccx) | beam (flexvlm) | closed form | box/beam - 1 [%%] | box/closed - 1 [%%] |\n");
    printf("|---|---|---|---|---|---|\n");
    row("tip deflection, 1 kN tip force [m]", w_force, wb, w_eb);
    row("same, nu = 0 [m] (closed: EB + web shear)", w_force0, wb, w_eb + w_sh);
    row("tip twist, 1 kN m tip torque [rad]", th_tip, thbt, th_sv);
    printf("|   (Vlasov, root warping held: %.6g rad, box/Vlasov - 1 = %+.2f %%) |\n", th_v, 100 * (th_tip / th_v - 1));
    row("twist rate 70-80 % span [rad/m] (closed T/GJ)", rate, thbt / L, T / GJ);
    row("1st bending, coupled box [Hz]", fg.f_box[0], fg.f_beam[0], fg.f_closed[0]);
    row("1st torsion, coupled box [Hz]", fg.f_box[1], fg.f_beam[1], fg.f_closed[1]);
    row("1st bending, Goland inertia (--inertia) [Hz]", fi.f_box[0], fi.f_beam[0], fi.f_closed[0]);
    row("1st torsion, Goland inertia (--inertia) [Hz]", fi.f_box[1], fi.f_beam[1], fi.f_closed[1]);
    row("1st bending, nu = 0, cg on axis [Hz]", f0.f_box[0], f0.f_beam[0], f0.f_closed[0]);
    row("1st torsion, nu = 0, cg on axis [Hz]", f0.f_box[1], f0.f_beam[1], f0.f_closed[1]);
    double EG = prop(&u0, "E") * prop(&u0, "warping_constant") /
                (1.0 - prop(&u0, "GJ") / prop(&u0, "G") / prop(&u0, "polar_Ip"));
    double f_vl = vlasov_torsion_omega(prop(&u0, "GJ"), EG, prop(&u0, "torsional_inertia"), u0.L) / TWO_PI;
    double f_vl0 = vlasov_torsion_omega(prop(&u0, "GJ"), 1e-3 * EG, prop(&u0, "torsional_inertia"), u0.L) / TWO_PI;
    printf("|   (Vlasov, root warping held: %.6g Hz, box/Vlasov - 1 = %+.2f %%; with 1e-3 of the warping "
           "stiffness: %.6g Hz) |\n",
           f_vl, 100 * (f0.f_box[1] / f_vl - 1), f_vl0);
    printf("MAC box-beam: Goland inertia %.4f %.4f\n", fi.mac[0], fi.mac[1]);
    printf("MAC box-beam: coupled %.4f %.4f, uncoupled %.4f %.4f; tip twist under the force %.3g rad, "
           "tip deflection under the torque %.3g m\n",
           fg.mac[0], fg.mac[1], f0.mac[0], f0.mac[1], th_force, w_torque);

    /* Tolerances. Bending: the spars carry it, their shear flexibility is
     * 0.05 % of the deflection; with nu = 0.33 the clamped root holds the
     * spars' Poisson contraction and stiffens the box (measured 0.7 %). */
    FVT_REL(wb, w_eb, 1e-4);
    FVT_REL(w_force0, w_eb + w_sh, 5e-3);
    FVT_CHECK(w_force < w_eb && w_force > 0.98 * w_eb);
    FVT_CHECK(fabs(th_force) < 1e-3 * th_tip);      /* the load acts at the shear centre */
    FVT_CHECK(fabs(w_torque) < 1e-3 * w_force);     /* and a pure torque does not bend */
    /* Torsion: away from both ends the twist rate is Saint-Venant's T/GJ
     * (GJ = Bredt + the walls' own torsion); the clamped root holds the
     * warping, so the tip twist is Vlasov's, 11.7 % below T L / GJ here. */
    FVT_REL(thbt, th_sv, 1e-4);
    FVT_REL(rate, T / GJ, 0.02);
    FVT_REL(th_tip, th_v, 0.02);
    FVT_CHECK(th_tip < 0.95 * th_sv);
    /* Modes: paired by MAC; bending against the beam and Euler-Bernoulli,
     * torsion of the uncoupled box against Vlasov with the root's warping
     * held (the beam, with none, is 13 % lower: not asserted as agreement) */
    FVT_CHECK(fg.mac[0] > 0.99 && fg.mac[1] > 0.98 && f0.mac[0] > 0.99 && f0.mac[1] > 0.98);
    FVT_REL(f0.f_box[0], f0.f_closed[0], 0.01);
    FVT_REL(f0.f_beam[0], f0.f_closed[0], 0.005);
    FVT_REL(fg.f_box[0], fg.f_beam[0], 0.02);
    FVT_REL(f0.f_beam[1], f0.f_closed[1], 0.005);
    FVT_REL(f_vl0, f0.f_closed[1], 6e-3);   /* a 2.3 cm warping boundary layer: +0.4 % */
    FVT_REL(f0.f_box[1], f_vl, 0.02);
    FVT_CHECK(fg.f_box[1] > 1.05 * fg.f_beam[1] && fg.f_box[1] < 1.25 * fg.f_beam[1]);
    /* the box wide enough for the Goland inertia (spars at 7 and 59 %) has
     * four times the warping constant: bending 1.7 % above the beam (the
     * stiffer torsion, coupled by the mass offset), torsion 33 % */
    FVT_CHECK(fi.mac[0] > 0.97 && fi.mac[1] > 0.95);
    FVT_REL(fi.f_box[0], fi.f_beam[0], 0.03);
    FVT_CHECK(fi.f_box[1] > 1.2 * fi.f_beam[1] && fi.f_box[1] < 1.5 * fi.f_beam[1]);

    free(u);
    box_close(&g);
    box_close(&u0);
    box_close(&gi);
    return fvt_finish("wingbox");
}
