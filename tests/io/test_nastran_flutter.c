/* The Nastran SOL 145 deck read back field by field with a small
 * fixed-field parser of our own (8- and 16-column fields, '+' and '*'
 * continuations, reals with the short exponent form): the GRIDs are the
 * beam and lattice nodes, every CAERO1 corner and chordwise division is the
 * lattice's (exactly for planar strips, within the twist for twisted ones),
 * total mass and c.g. of the CONM2s are those given, and the flutter request
 * (speeds, density, Mach, k list, modes) is the one asked. Also the real
 * formatter: never wider than its field, a decimal point, the closest
 * value. */
#include "flexvlm/beam.h"
#include "flexvlm/nastran.h"
#include "fvtest.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the reader ---- */

typedef struct {
    char name[9];
    int n;
    char f[200][17];
} card;

typedef struct {
    int n;
    card *c;
    int bad_width; /* a line longer than 80 columns */
    int in_bulk, saw_enddata;
    char exec[512];
} deck;

static void trim(char *s)
{
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    size_t k = 0;
    while (s[k] == ' ')
        k++;
    memmove(s, s + k, strlen(s + k) + 1);
}

static void add_fields(card *c, const char *line, int large)
{
    int w = large ? 16 : 8, per = large ? 4 : 8;
    size_t len = strlen(line);
    for (int i = 0; i < per; i++) {
        size_t at = 8 + (size_t)(i * w);
        char fld[17] = "";
        if (at < len) {
            size_t k = len - at < (size_t)w ? len - at : (size_t)w;
            memcpy(fld, line + at, k);
            fld[k] = '\0';
        }
        trim(fld);
        if (c->n < 200)
            strcpy(c->f[c->n++], fld);
    }
}

static void parse(const char *text, deck *d)
{
    memset(d, 0, sizeof *d);
    d->c = calloc(20000, sizeof *d->c);
    int large = 0;
    for (const char *p = text; *p;) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        char line[256];
        if (len > 80)
            d->bad_width = 1;
        if (len >= sizeof line)
            len = sizeof line - 1;
        memcpy(line, p, len);
        line[len] = '\0';
        p = nl ? nl + 1 : p + len;
        if (line[0] == '$')
            continue;
        if (!d->in_bulk) {
            if (!strncmp(line, "BEGIN BULK", 10))
                d->in_bulk = 1;
            else if (strlen(d->exec) + strlen(line) + 2 < sizeof d->exec) {
                strcat(d->exec, line);
                strcat(d->exec, "\n");
            }
            continue;
        }
        if (!strncmp(line, "ENDDATA", 7)) {
            d->saw_enddata = 1;
            break;
        }
        if (line[0] == '+' || line[0] == '*') {
            if (d->n > 0)
                add_fields(&d->c[d->n - 1], line, large);
            continue;
        }
        card *c = &d->c[d->n++];
        char name[9] = "";
        memcpy(name, line, len < 8 ? len : 8);
        trim(name);
        large = name[0] && name[strlen(name) - 1] == '*';
        if (large)
            name[strlen(name) - 1] = '\0';
        strcpy(c->name, name);
        add_fields(c, line, large);
    }
}

static double real_of(const char *s)
{
    char buf[40];
    size_t n = 0;
    for (size_t i = 0; s[i] && n + 2 < sizeof buf; i++) {
        if (i > 0 && (s[i] == '+' || s[i] == '-') && toupper((unsigned char)s[i - 1]) != 'E')
            buf[n++] = 'E';
        buf[n++] = s[i];
    }
    buf[n] = '\0';
    return strtod(buf, NULL);
}

static long int_of(const char *s) { return strtol(s, NULL, 10); }

static const card *find(const deck *d, const char *name, long id, int nth)
{
    for (int k = 0; k < d->n; k++)
        if (!strcmp(d->c[k].name, name) && (id < 0 || int_of(d->c[k].f[0]) == id) && nth-- == 0)
            return &d->c[k];
    return NULL;
}

static int count(const deck *d, const char *name)
{
    int n = 0;
    for (int k = 0; k < d->n; k++)
        n += !strcmp(d->c[k].name, name);
    return n;
}

/* ---- a deformed wing ---- */

#define NB 6
#define NPC 4
#define SPAN 0.35

typedef struct {
    fv_mesh m;
    double xyz[3 * (NB + 1) * (NPC + 1)];
    double beam[3 * (NB + 1)], chord[3 * NB];
    int station[NB + 1], region[NB];
    double twist[NB + 1];
    fv_section sec;
    fv_nastran_mass mass[NB + 2];
} wing;

/* Swept, tapered, chordwise divisions frac; bent w = a y^2 and twisted by
 * b y about the axis at 40 % chord (nose up). */
static void build(wing *w, const double *frac, double a, double b)
{
    memset(w, 0, sizeof *w);
    fv_mesh *m = &w->m;
    m->nb = NB;
    m->npc = NPC;
    m->n_nodes = (NB + 1) * (NPC + 1);
    m->n_panels = NB * NPC;
    m->xyz = w->xyz;
    m->strip_region = w->region;
    m->ea_row = -1;
    for (int i = 0; i <= NB; i++) {
        double y = SPAN * i / NB, le = 0.1 * y, c = 0.05 - 0.02 * y / SPAN, xa = le + 0.4 * c;
        double th = b * y, wz = a * y * y;
        w->twist[i] = th;
        for (int j = 0; j <= NPC; j++) {
            double x = le + frac[j] * c;
            double *p = w->xyz + 3 * fv_mesh_node(m, i, j);
            p[0] = xa + (x - xa) * cos(th);
            p[1] = y;
            p[2] = wz - (x - xa) * sin(th);
        }
        w->beam[3 * i] = xa;
        w->beam[3 * i + 1] = y;
        w->beam[3 * i + 2] = wz;
        w->station[i] = i;
    }
    for (int e = 0; e < NB; e++) {
        double th = 0.5 * (w->twist[e] + w->twist[e + 1]);
        w->chord[3 * e] = cos(th);
        w->chord[3 * e + 2] = -sin(th);
    }
    w->sec.EA = 1e6;
    w->sec.GJ = 0.5;
    w->sec.EI_flap = 0.12;
    w->sec.EI_chord = 180.0;
    for (int k = 0; k <= NB; k++) {
        fv_nastran_mass *q = &w->mass[k];
        q->node = k;
        q->mass = (k == 0 || k == NB ? 0.5 : 1.0) * 0.0318 / NB;
        q->offset[0] = 0.002;
        q->inertia[0] = 1e-7;
        q->inertia[2] = 2e-8;
        q->inertia[5] = 1e-7;
    }
    /* A tip ballast off the axis with a product of inertia. */
    fv_nastran_mass *t = &w->mass[NB + 1];
    t->node = NB;
    t->mass = 0.03458;
    t->offset[0] = 0.005;
    t->offset[2] = 0.002;
    t->inertia[0] = 2e-6;
    t->inertia[1] = -3e-7;
    t->inertia[2] = 4e-6;
    t->inertia[5] = 1.858e-5;
}

static void describe(wing *w, fv_nastran_flutter *d, const double *speeds, int ns, const double *k, int nk)
{
    memset(d, 0, sizeof *d);
    d->title = "test wing";
    d->mesh = &w->m;
    d->ref_chord = 0.04;
    d->n_beam_nodes = NB + 1;
    d->beam_xyz = w->beam;
    d->element_chord = w->chord;
    d->sections = &w->sec;
    d->n_sections = 1;
    d->station_node = w->station;
    d->n_masses = NB + 2;
    d->masses = w->mass;
    d->n_modes = 8;
    d->density = 1.225;
    d->mach = 0.13;
    d->n_speeds = ns;
    d->speeds = speeds;
    d->n_k = nk;
    d->k = k;
}

static char *render(const fv_nastran_flutter *d, int *rc)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    fv_error err;
    *rc = fv_nastran_flutter_write(f, d, &err);
    if (*rc)
        fprintf(stderr, "write: %s\n", err.msg);
    fclose(f);
    return buf;
}

/* Basic coordinates of a point given in the CORD2R cid of the deck. */
static void to_basic(const deck *dk, long cid, const double *loc, double *out)
{
    const card *c = find(dk, "CORD2R", cid, 0);
    double A[3], B[3], C[3], ez[3], ex[3], ey[3];
    for (int q = 0; q < 3; q++) {
        A[q] = real_of(c->f[2 + q]);
        B[q] = real_of(c->f[5 + q]);
        C[q] = real_of(c->f[8 + q]);
        ez[q] = B[q] - A[q];
    }
    double n = sqrt(ez[0] * ez[0] + ez[1] * ez[1] + ez[2] * ez[2]);
    for (int q = 0; q < 3; q++)
        ez[q] /= n;
    double t[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
    ey[0] = ez[1] * t[2] - ez[2] * t[1];
    ey[1] = ez[2] * t[0] - ez[0] * t[2];
    ey[2] = ez[0] * t[1] - ez[1] * t[0];
    n = sqrt(ey[0] * ey[0] + ey[1] * ey[1] + ey[2] * ey[2]);
    for (int q = 0; q < 3; q++)
        ey[q] /= n;
    ex[0] = ey[1] * ez[2] - ey[2] * ez[1];
    ex[1] = ey[2] * ez[0] - ey[0] * ez[2];
    ex[2] = ey[0] * ez[1] - ey[1] * ez[0];
    for (int q = 0; q < 3; q++)
        out[q] = A[q] + loc[0] * ex[q] + loc[1] * ey[q] + loc[2] * ez[q];
}

static double dist(const double *a, const double *b)
{
    return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* The geometry: GRIDs, CAERO1 corners and divisions, RBE2, SPLINE1/SET1. */
static void check_geometry(const deck *dk, const wing *w, int base, double corner_tol, int uniform)
{
    const fv_mesh *m = &w->m;
    double gmax = 0.0;
    for (int n = 0; n < m->n_nodes; n++) {
        const card *g = find(dk, "GRID", base + n + 1, 0);
        FVT_CHECK(g != NULL);
        if (!g)
            return;
        for (int q = 0; q < 3; q++)
            gmax = fmax(gmax, fabs(real_of(g->f[2 + q]) - w->xyz[3 * n + q]));
    }
    for (int k = 0; k <= NB; k++) {
        const card *g = find(dk, "GRID", k + 1, 0);
        FVT_CHECK(g != NULL);
        for (int q = 0; g && q < 3; q++)
            gmax = fmax(gmax, fabs(real_of(g->f[2 + q]) - w->beam[3 * k + q]));
    }
    printf("GRID coordinates: max |error| %.2e m\n", gmax);
    FVT_NEAR(gmax, 0.0, 1e-10);
    FVT_CHECK(count(dk, "GRID") == m->n_nodes + NB + 1);
    FVT_CHECK(count(dk, "CBAR") == NB && count(dk, "CAERO1") == NB && count(dk, "SPLINE1") == NB);

    double c14 = 0.0, c23 = 0.0, cdiv = 0.0;
    for (int i = 0; i < NB; i++) {
        const card *ca = find(dk, "CAERO1", 3 * base + i * NPC + 1, 0);
        FVT_CHECK(ca != NULL);
        if (!ca)
            return;
        long cp = int_of(ca->f[2]);
        FVT_CHECK(int_of(ca->f[3]) == 1 && int_of(ca->f[7]) == 1);
        double frac[NPC + 1];
        if (uniform) {
            FVT_CHECK(int_of(ca->f[4]) == NPC);
            for (int j = 0; j <= NPC; j++)
                frac[j] = (double)j / NPC;
        } else {
            const card *af = find(dk, "AEFACT", int_of(ca->f[6]), 0);
            FVT_CHECK(af != NULL && af->n >= NPC + 2);
            for (int j = 0; af && j <= NPC; j++)
                frac[j] = real_of(af->f[1 + j]);
        }
        double p1[3] = {real_of(ca->f[8]), real_of(ca->f[9]), real_of(ca->f[10])}, x12 = real_of(ca->f[11]);
        double p4[3] = {real_of(ca->f[12]), real_of(ca->f[13]), real_of(ca->f[14])}, x43 = real_of(ca->f[15]);
        double b1[3], b4[3], b2[3], b3[3];
        to_basic(dk, cp, p1, b1);
        to_basic(dk, cp, p4, b4);
        c14 = fmax(c14, fmax(dist(b1, w->xyz + 3 * fv_mesh_node(m, i, 0)),
                             dist(b4, w->xyz + 3 * fv_mesh_node(m, i + 1, 0))));
        /* Points along the chords: corners 2, 3 and every division. */
        for (int j = 1; j <= NPC; j++) {
            double q1[3] = {p1[0] + frac[j] * x12, p1[1], p1[2]}, q4[3] = {p4[0] + frac[j] * x43, p4[1], p4[2]};
            to_basic(dk, cp, q1, b2);
            to_basic(dk, cp, q4, b3);
            double e = fmax(dist(b2, w->xyz + 3 * fv_mesh_node(m, i, j)),
                            dist(b3, w->xyz + 3 * fv_mesh_node(m, i + 1, j)));
            if (j == NPC)
                c23 = fmax(c23, e);
            else
                cdiv = fmax(cdiv, e);
        }
        /* The spline of strip i uses the aerodynamic GRIDs of its two stations. */
        const card *sp = find(dk, "SPLINE1", 5 * base + i + 1, 0);
        FVT_CHECK(sp && int_of(sp->f[1]) == 3 * base + i * NPC + 1 && int_of(sp->f[2]) == int_of(sp->f[1]) &&
                  int_of(sp->f[3]) == int_of(sp->f[1]) + NPC - 1);
        const card *set = sp ? find(dk, "SET1", int_of(sp->f[4]), 0) : NULL;
        int ok = set != NULL;
        for (int side = 0; ok && side < 2; side++)
            for (int j = 0; j <= NPC; j++)
                ok = ok && int_of(set->f[1 + side * (NPC + 1) + j]) == base + fv_mesh_node(m, i + side, j) + 1;
        FVT_CHECK(ok);
    }
    printf("CAERO1: LE corners max |error| %.2e m, TE corners %.2e m, divisions %.2e m (tolerance %.2e)\n", c14,
           c23, cdiv, corner_tol);
    FVT_NEAR(c14, 0.0, 1e-9);
    FVT_NEAR(c23, 0.0, corner_tol);
    FVT_NEAR(cdiv, 0.0, corner_tol);
    /* Every aero node tied to its station's beam node. */
    for (int i = 0; i <= NB; i++) {
        const card *r = find(dk, "RBE2", 2 * base + i + 1, 0);
        FVT_CHECK(r && int_of(r->f[1]) == i + 1 && int_of(r->f[2]) == 123456 &&
                  int_of(r->f[3]) == base + fv_mesh_node(m, i, 0) + 1 &&
                  int_of(r->f[3 + NPC]) == base + fv_mesh_node(m, i, NPC) + 1);
    }
    const card *spc = find(dk, "SPC1", 1, 0);
    FVT_CHECK(spc && int_of(spc->f[1]) == 123456 && int_of(spc->f[2]) == 1);
}

static void check_masses(const deck *dk, const wing *w, int base)
{
    double M = 0.0, cg[3] = {0, 0, 0}, Mw = 0.0, cgw[3] = {0, 0, 0};
    for (int q = 0; q < NB + 2; q++) {
        const card *c = find(dk, "CONM2", base + q + 1, 0);
        FVT_CHECK(c != NULL);
        if (!c)
            return;
        const card *g = find(dk, "GRID", int_of(c->f[1]), 0);
        FVT_CHECK(g != NULL && int_of(c->f[2]) == 0);
        double m = real_of(c->f[3]);
        M += m;
        for (int d = 0; d < 3; d++)
            cg[d] += m * (real_of(g->f[2 + d]) + real_of(c->f[4 + d]));
        const fv_nastran_mass *p = &w->mass[q];
        Mw += p->mass;
        for (int d = 0; d < 3; d++)
            cgw[d] += p->mass * (w->beam[3 * p->node + d] + p->offset[d]);
        if (q == NB + 1) { /* the ballast's inertia, I21 included */
            FVT_REL(real_of(c->f[8]), 2e-6, 1e-9);
            FVT_REL(real_of(c->f[9]), -3e-7, 1e-9);
            FVT_REL(real_of(c->f[13]), 1.858e-5, 1e-9);
        }
    }
    printf("CONM2: total mass %.9g kg (given %.9g), c.g. (%.6g, %.6g, %.6g) (given (%.6g, %.6g, %.6g))\n", M, Mw,
           cg[0] / M, cg[1] / M, cg[2] / M, cgw[0] / Mw, cgw[1] / Mw, cgw[2] / Mw);
    FVT_REL(M, Mw, 1e-9);
    for (int d = 0; d < 3; d++)
        FVT_NEAR(cg[d] / M, cgw[d] / Mw, 1e-10);
    FVT_CHECK(count(dk, "CONM2") == NB + 2);
    /* Stiffness: PBAR x MAT1 are the section's stiffnesses. */
    const card *mat = find(dk, "MAT1", 1, 0), *pb = find(dk, "PBAR", 1, 0);
    FVT_CHECK(mat && pb);
    if (mat && pb) {
        double E = real_of(mat->f[1]), G = real_of(mat->f[2]);
        FVT_REL(E * real_of(pb->f[2]), w->sec.EA, 1e-9);
        FVT_REL(E * real_of(pb->f[3]), w->sec.EI_chord, 1e-9);
        FVT_REL(E * real_of(pb->f[4]), w->sec.EI_flap, 1e-9);
        FVT_REL(G * real_of(pb->f[5]), w->sec.GJ, 1e-9);
    }
    /* CBAR orientation: the element's chord. */
    const card *cb = find(dk, "CBAR", 3, 0);
    FVT_CHECK(cb && int_of(cb->f[2]) == 3 && int_of(cb->f[3]) == 4);
    if (cb)
        for (int d = 0; d < 3; d++)
            FVT_NEAR(real_of(cb->f[4 + d]), w->chord[3 * 2 + d], 1e-10);
}

static void check_request(const deck *dk, const double *speeds, int ns, const double *k, int nk)
{
    const card *fl = find(dk, "FLUTTER", 30, 0);
    FVT_CHECK(fl && !strcmp(fl->f[1], "PK") && !strcmp(fl->f[5], "L") && int_of(fl->f[6]) == 8);
    if (!fl)
        return;
    const card *dens = find(dk, "FLFACT", int_of(fl->f[2]), 0), *mach = find(dk, "FLFACT", int_of(fl->f[3]), 0),
               *vel = find(dk, "FLFACT", int_of(fl->f[4]), 0), *aero = find(dk, "AERO", -1, 0);
    FVT_CHECK(dens && mach && vel && aero);
    if (!dens || !mach || !vel || !aero)
        return;
    printf("request: rho %.6g x %.6g, Mach %.6g, REFC %.6g, %d velocities\n", real_of(aero->f[3]),
           real_of(dens->f[1]), real_of(mach->f[1]), real_of(aero->f[2]), vel->n - 1);
    FVT_REL(real_of(aero->f[3]) * real_of(dens->f[1]), 1.225, 1e-12);
    FVT_REL(real_of(mach->f[1]), 0.13, 1e-12);
    FVT_REL(real_of(aero->f[2]), 0.04, 1e-12);
    FVT_CHECK(int_of(aero->f[4]) == 1);
    int nv = 0;
    for (int q = 1; q < vel->n; q++)
        if (vel->f[q][0]) {
            FVT_REL(real_of(vel->f[q]), speeds[nv], 1e-6);
            nv++;
        }
    FVT_CHECK(nv == ns);
    /* k over the MKAERO1 cards (8 per card, after 8 Mach fields). */
    int got = 0;
    for (int c = 0; c < count(dk, "MKAERO1"); c++) {
        const card *mk = find(dk, "MKAERO1", -1, c);
        FVT_REL(real_of(mk->f[0]), 0.13, 1e-12);
        for (int q = 8; q < mk->n; q++)
            if (mk->f[q][0] && got < nk) {
                double want = k[got] > 0.0 ? k[got] : 1e-4;
                FVT_REL(real_of(mk->f[q]), want, 2e-4);
                got++;
            }
    }
    FVT_CHECK(got == nk);
    const card *eig = find(dk, "EIGRL", 10, 0);
    FVT_CHECK(eig && int_of(eig->f[3]) == 8);
    FVT_CHECK(strstr(dk->exec, "SOL 145\n") && strstr(dk->exec, "FMETHOD = 30") && strstr(dk->exec, "METHOD = 10"));
}

static void test_reals(void)
{
    const double v[] = {1.0, -1.0, 3.141592653589793, 1.0 / 3.0, -1.234567e-5, 1e-300, -2.5e-308, 6.02214076e23,
                        123456789.0, -98765.4321, 0.1, 1e10, 7.0e-4, 99999999.9, -0.5};
    double worst8 = 0.0;
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        for (int w = 8; w <= 16; w += 8) {
            char s[17];
            FVT_CHECK(fv_nastran_real(v[i], w, s) == 0);
            FVT_CHECK((int)strlen(s) <= w && strchr(s, '.') != NULL);
            double r = fabs(real_of(s) - v[i]) / fabs(v[i]);
            if (w == 8)
                worst8 = fmax(worst8, r);
            FVT_CHECK(r < (w == 8 ? 5e-4 : 5e-10));
        }
    printf("8-column reals: worst relative rounding %.1e\n", worst8);
    char s[17];
    FVT_CHECK(fv_nastran_real(0.0, 8, s) == 0 && !strcmp(s, "0."));
    FVT_CHECK(fv_nastran_real(NAN, 8, s) == -1 && fv_nastran_real(INFINITY, 16, s) == -1);
    FVT_CHECK(fv_nastran_real(-1.234567e-5, 8, s) == 0 && !strcmp(s, "-1.235-5"));
}

/* From a beam structure solver: the deck's beam GRIDs are the beam's nodes
 * as analysed (deformed after a solve), its CONM2s add up to the section
 * masses plus the point mass with the c.g. of the mass model. */
static void test_beam_description(void)
{
    const double uni[NPC + 1] = {0, 0.25, 0.5, 0.75, 1};
    wing w;
    build(&w, uni, 0.0, 0.0);
    fv_case c;
    fv_case_init(&c);
    snprintf(c.name, sizeof c.name, "beam deck");
    fv_region reg;
    memset(&reg, 0, sizeof reg);
    c.n_regions = 1;
    c.regions = &reg;
    c.n_chord = NPC;
    c.c_ref = 0.04;
    c.flow.density = 1.225;
    c.has_structure = 1;
    c.structure.model = FV_STRUCT_BEAM;
    c.structure.axis_chord_fraction = 0.4;
    fv_section sec = w.sec;
    sec.mass_per_length = 0.091;
    sec.mass_offset = 0.003;
    sec.torsional_inertia = 0.091 * 0.003 * 0.003 + 1.2e-5;
    c.structure.sections = &sec;
    fv_point_mass pm = {{0.05, SPAN, 0.0}, 0.03458, {1e-6, 2e-6, 1.858e-5}};
    c.structure.n_point_masses = 1;
    c.structure.point_masses = &pm;
    fv_structure_solver s;
    fv_error err;
    int rc = fv_beam_structure_create(&c, &w.m, NULL, &s, &err);
    if (rc)
        fprintf(stderr, "beam: %s\n", err.msg);
    FVT_CHECK(rc == FV_OK);
    if (rc)
        return;
    const double speeds[] = {20, 30, 40}, ks[] = {0.05, 0.1, 0.3};
    for (int pass = 0; pass < 2; pass++) {
        double *xyz = malloc(3 * (size_t)w.m.n_nodes * sizeof *xyz);
        memcpy(xyz, w.xyz, 3 * (size_t)w.m.n_nodes * sizeof *xyz);
        if (pass == 1) { /* bend it: 0.05 N up at every trailing-edge node */
            double *F = calloc(3 * (size_t)w.m.n_nodes, sizeof *F);
            for (int i = 1; i <= NB; i++)
                F[3 * fv_mesh_node(&w.m, i, NPC) + 2] = 0.05;
            fv_struct_loads L = {w.m.n_nodes, w.m.n_panels, w.m.xyz, F, NULL, 1.0};
            FVT_CHECK(s.solve(s.ctx, &L, xyz, &err) == FV_OK);
            free(F);
        }
        fv_nastran_beam_deck bd;
        rc = fv_nastran_describe_beam(&c, &w.m, &s, xyz, &bd, &err);
        FVT_CHECK(rc == FV_OK);
        if (rc) {
            free(xyz);
            break;
        }
        bd.deck.n_modes = 6;
        bd.deck.n_speeds = 3;
        bd.deck.speeds = speeds;
        bd.deck.n_k = 3;
        bd.deck.k = ks;
        int wrc;
        char *text = render(&bd.deck, &wrc);
        FVT_CHECK(wrc == FV_OK);
        deck dk;
        parse(text, &dk);
        int base = fv_nastran_id_base(&bd.deck);
        fv_beam *b = fv_beam_structure_beam(&s);
        double gmax = 0.0, tip_z = 0.0;
        for (int k = 0; k < fv_beam_n_nodes(b); k++) {
            double p[3], u[3];
            fv_beam_node_position(b, k, p);
            fv_beam_node_displacement(b, k, u);
            const card *g = find(&dk, "GRID", k + 1, 0);
            FVT_CHECK(g != NULL);
            for (int d = 0; g && d < 3; d++)
                gmax = fmax(gmax, fabs(real_of(g->f[2 + d]) - (p[d] + u[d])));
            tip_z = u[2];
        }
        double M = 0.0, cg[3] = {0, 0, 0};
        for (int q = 0; q < count(&dk, "CONM2"); q++) {
            const card *cm = find(&dk, "CONM2", base + q + 1, 0);
            const card *g = cm ? find(&dk, "GRID", int_of(cm->f[1]), 0) : NULL;
            FVT_CHECK(g != NULL);
            if (!g)
                break;
            double m = real_of(cm->f[3]);
            M += m;
            for (int d = 0; d < 3; d++)
                cg[d] += m * (real_of(g->f[2 + d]) + real_of(cm->f[4 + d]));
        }
        /* Undeformed: axis at 40 % chord (x = 0.1 y + 0.4 c(y): straight,
         * slope 0.1 - 0.4 * 0.02 / SPAN), mass per length along it, c.g.
         * 3 mm aft of it. */
        double slope = 0.1 - 0.4 * 0.02 / SPAN, ds = sqrt(1.0 + slope * slope);
        /* the offset is along the chord made normal to the axis (the beam's
         * convention): (1, -slope, 0) / ds */
        double ox = 0.003 / ds, oy = -0.003 * slope / ds;
        double Mw = sec.mass_per_length * SPAN * ds + pm.mass, cgx = 0.0, cgy = 0.0;
        for (int i = 0; i < 400; i++) { /* midpoint rule */
            double y = SPAN * (i + 0.5) / 400, ch = 0.05 - 0.02 * y / SPAN;
            cgx += sec.mass_per_length * ds * SPAN / 400 * (0.1 * y + 0.4 * ch + ox);
            cgy += sec.mass_per_length * ds * SPAN / 400 * (y + oy);
        }
        cgx = (cgx + pm.mass * pm.position[0]) / Mw;
        cgy = (cgy + pm.mass * pm.position[1]) / Mw;
        printf("beam deck (%s, tip dz %.4f m): beam GRID max |error| %.1e m; mass %.7g kg (model %.7g), c.g. x %.6g "
               "y %.6g (model %.6g, %.6g)\n",
               pass ? "deformed" : "undeformed", tip_z, gmax, M, Mw, cg[0] / M, cg[1] / M, cgx, cgy);
        FVT_NEAR(gmax, 0.0, 1e-12);
        FVT_REL(M, Mw, pass ? 1e-4 : 1e-12);
        if (pass == 0) {
            /* The axis is straight and the mass uniform along each element:
             * the lumped halves keep the c.g. exactly. */
            FVT_NEAR(cg[0] / M, cgx, 1e-9);
            FVT_NEAR(cg[1] / M, cgy, 1e-9);
        } else
            FVT_CHECK(tip_z > 0.01);
        FVT_CHECK(count(&dk, "CONM2") == 2 * NB + 1);
        free(dk.c);
        free(text);
        free(xyz);
        fv_nastran_beam_deck_free(&bd);
    }
    s.destroy(s.ctx);
}

int main(void)
{
    test_beam_description();
    test_reals();
    const double speeds[] = {10, 12.5, 15, 17.5, 20, 22.5, 25, 27.5, 30, 32.5, 35, 37.5, 40, 42.5, 45, 47.5, 50};
    const double ks[] = {0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8, 1.2, 2.0};
    const double uni[NPC + 1] = {0, 0.25, 0.5, 0.75, 1}, non[NPC + 1] = {0, 0.2, 0.45, 0.75, 1};
    wing w;
    fv_nastran_flutter d;
    deck dk;
    int rc;

    /* Bent but not twisted: planar strips, every corner exact. */
    build(&w, uni, 0.8, 0.0);
    describe(&w, &d, speeds, 17, ks, 10);
    char *text = render(&d, &rc);
    if (getenv("FVT_DUMP_DECK") && text)
        fputs(text, stdout);
    FVT_CHECK(rc == FV_OK);
    parse(text, &dk);
    FVT_CHECK(dk.in_bulk && dk.saw_enddata && !dk.bad_width);
    int base = fv_nastran_id_base(&d);
    FVT_CHECK(base == 1000);
    check_geometry(&dk, &w, base, 1e-9, 1);
    check_masses(&dk, &w, base);
    check_request(&dk, speeds, 17, ks, 10);
    FVT_CHECK(strstr(text, "TABDMP1") == NULL);
    free(dk.c);
    free(text);

    /* Bent and twisted (0.3 rad at the tip), non-uniform divisions (AEFACT):
     * a strip is planar in its mean chord, so its chord points are off by
     * at most half the twist change over the strip times the chord. */
    build(&w, non, 0.8, 0.3 / SPAN);
    describe(&w, &d, speeds, 17, ks, 10);
    d.structural_damping = 0.02;
    text = render(&d, &rc);
    FVT_CHECK(rc == FV_OK);
    parse(text, &dk);
    double dth = 0.3 / NB;
    check_geometry(&dk, &w, base, 0.5 * dth * 0.05 * 1.01, 0);
    check_masses(&dk, &w, base);
    const card *tab = find(&dk, "TABDMP1", 40, 0);
    FVT_CHECK(tab && !strcmp(tab->f[1], "G") && fabs(real_of(tab->f[9]) - 0.02) < 1e-12);
    FVT_CHECK(strstr(dk.exec, "SDAMP = 40") != NULL);
    free(dk.c);
    free(text);

    /* A symmetry plane off y = 0: the aerodynamic frame sits on it. */
    build(&w, uni, 0.0, 0.0);
    describe(&w, &d, speeds, 17, ks, 10);
    d.y_symmetry = 0.02;
    text = render(&d, &rc);
    FVT_CHECK(rc == FV_OK);
    parse(text, &dk);
    const card *aero = find(&dk, "AERO", -1, 0), *acs = find(&dk, "CORD2R", NB + 1, 0);
    FVT_CHECK(aero && int_of(aero->f[0]) == NB + 1 && acs);
    if (acs) {
        double o[3] = {0, 0, 0}, b[3];
        to_basic(&dk, NB + 1, o, b);
        FVT_NEAR(b[1], 0.02, 1e-15);
        double x[3] = {1, 0, 0}, bx[3];
        to_basic(&dk, NB + 1, x, bx);
        FVT_NEAR(bx[0] - b[0], 1.0, 1e-15); /* axes parallel to the basic ones */
    }
    free(dk.c);
    free(text);

    /* Bad descriptions name the field, and no file is left behind. */
    fv_error err;
    const char *path = "test_nastran_flutter_bad.bdf";
    describe(&w, &d, speeds, 17, ks, 10);
    d.mach = 1.0;
    FVT_CHECK(fv_nastran_flutter_write_file(path, &d, &err) == FV_ERR_INVALID && strstr(err.msg, "flutter.mach"));
    FILE *f = fopen(path, "r");
    FVT_CHECK(f == NULL);
    if (f)
        fclose(f);
    describe(&w, &d, speeds, 17, ks, 10);
    const double kbad[] = {0.1, 0.05};
    d.k = kbad;
    d.n_k = 2;
    FVT_CHECK(fv_nastran_flutter_write_file(path, &d, &err) == FV_ERR_INVALID &&
              strstr(err.msg, "reduced_frequencies[1]"));
    describe(&w, &d, speeds, 17, ks, 10);
    w.mass[2].mass = -1.0;
    FVT_CHECK(fv_nastran_flutter_write_file(path, &d, &err) == FV_ERR_INVALID && strstr(err.msg, "masses[2].mass"));
    w.mass[2].mass = 1.0;
    w.sec.GJ = 0.0;
    FVT_CHECK(fv_nastran_flutter_write_file(path, &d, &err) == FV_ERR_INVALID && strstr(err.msg, "sections[0]"));
    w.sec.GJ = 0.5;
    w.chord[0] = 0.0;
    w.chord[2] = 0.0;
    FVT_CHECK(fv_nastran_flutter_write_file(path, &d, &err) == FV_ERR_GEOMETRY &&
              strstr(err.msg, "element_chord[0]"));
    return fvt_finish("test_nastran_flutter");
}
