/* Bring your own structural solver: a complete structural client of
 * flexvlm-server written against the installed SDK only (libflexvlm-client,
 * <flexvlm/flexvlm_client.h>). Copy it and replace the structural model.
 *
 * The model: a linear cantilever of Euler-Bernoulli elements along the
 * wing's elastic axis, each node with three degrees of freedom (vertical
 * displacement w, bending slope dw/ds and torsion phi about the axis),
 * clamped at the root. The aerodynamic node forces are lumped to the
 * nearest beam node with the moment of their arm; the aerodynamic nodes
 * follow their beam node as if rigidly linked to it. Force and motion use
 * the same arms, so the work the aerodynamic forces do on the lattice is
 * the work the lumped loads do on the beam (the transfer conserves force,
 * moment and energy). No weight: the model has no mass.
 *
 * The coupling: an under-relaxed fixed point. Loads on the current shape,
 * beam solve, shape += relaxation (new - current), until the change of the
 * beam's displacements is below a tolerance relative to their size.
 *
 * Usage: linear_beam_client CASE.json [EI GJ [ELEMENTS]]
 *   CASE.json  a flexvlm case with wing.regions[].elastic_axis (the same JSON
 *              as `flexvlm solve`; its structure block, if any, is unused)
 *   EI GJ      bending and torsion stiffness [N m^2]; default: the AE-249/B
 *              aluminium plate of examples/ae249_flexible.json
 *   ELEMENTS   beam elements (default 10; at most one per strip)
 * The server is found as every flexvlm client finds it: CYCLONEDDS_URI,
 * FLEXVLM_DOMAIN_ID (docs/INSTALL.md). Prints one line per iteration and a
 * final "result" line of key=value pairs. Exit 0 converged, 1 failed, 2 bad
 * usage or input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <flexvlm/flexvlm_client.h>

#define NDOF_NODE 3          /* w, dw/ds, phi */
#define MAX_ITERATIONS 200
#define TOLERANCE 1e-8       /* relative change of the beam displacements */
#define RELAXATION 0.7
#define DEG_PER_RAD 57.29577951308232

typedef struct {
    int n_elem, n_node;      /* beam elements and nodes (node 0 clamped) */
    double *pos;             /* 3 n_node: beam node positions on the elastic axis */
    double e[3];             /* unit vector along the axis, root to tip */
    double z[3];             /* bending direction (vertical, orthogonalised) */
    double b[3];             /* bending rotation axis, e x z */
    double EI, GJ;
    int *owner;              /* n_aero: beam node each aerodynamic node follows */
    double *K;               /* n x n stiffness of the free dofs, n = 3 (n_node - 1) */
    int n;
} beam;

static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = NULL;
    long n = -1;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0) {
        buf = malloc((size_t)n + 1);
        if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
            free(buf);
            buf = NULL;
        }
        if (buf)
            buf[n] = '\0';
    }
    fclose(f);
    return buf;
}

/* Adds element a, between beam nodes a - 1 and a (length L), to K. Free
 * dofs are numbered 3 (node - 1) + {0: w, 1: slope, 2: phi}; node 0 is
 * clamped, so its rows and columns (negative numbers here) are left out. */
static void add_element(beam *bm, int a, double L)
{
    const double k = bm->EI / (L * L * L);
    /* Hermite cubic bending element (w1, t1, w2, t2). */
    const double kb[4][4] = {{12 * k, 6 * L * k, -12 * k, 6 * L * k},
                             {6 * L * k, 4 * L * L * k, -6 * L * k, 2 * L * L * k},
                             {-12 * k, -6 * L * k, 12 * k, -6 * L * k},
                             {6 * L * k, 2 * L * L * k, -6 * L * k, 4 * L * L * k}};
    const int bd[4] = {3 * (a - 2) + 0, 3 * (a - 2) + 1, 3 * (a - 1) + 0, 3 * (a - 1) + 1};
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++)
            if (bd[r] >= 0 && bd[c] >= 0)
                bm->K[bd[r] * bm->n + bd[c]] += kb[r][c];
    /* Linear torsion element (phi1, phi2). */
    const double kt = bm->GJ / L;
    const int td[2] = {3 * (a - 2) + 2, 3 * (a - 1) + 2};
    for (int r = 0; r < 2; r++)
        for (int c = 0; c < 2; c++)
            if (td[r] >= 0 && td[c] >= 0)
                bm->K[td[r] * bm->n + td[c]] += (r == c ? kt : -kt);
}

/* Solves K u = f for u (K symmetric positive definite: Cholesky, K kept). */
static int solve_spd(const double *K, int n, const double *f, double *u)
{
    double *L = malloc(sizeof(double) * (size_t)n * (size_t)n);
    if (!L)
        return -1;
    memcpy(L, K, sizeof(double) * (size_t)n * (size_t)n);
    for (int j = 0; j < n; j++) {
        double d = L[j * n + j];
        for (int k = 0; k < j; k++)
            d -= L[j * n + k] * L[j * n + k];
        if (!(d > 0)) {
            free(L);
            return -1;
        }
        L[j * n + j] = sqrt(d);
        for (int i = j + 1; i < n; i++) {
            double s = L[i * n + j];
            for (int k = 0; k < j; k++)
                s -= L[i * n + k] * L[j * n + k];
            L[i * n + j] = s / L[j * n + j];
        }
    }
    for (int i = 0; i < n; i++) {          /* L y = f */
        double s = f[i];
        for (int k = 0; k < i; k++)
            s -= L[i * n + k] * u[k];
        u[i] = s / L[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) {     /* L^T u = y */
        double s = u[i];
        for (int k = i + 1; k < n; k++)
            s -= L[k * n + i] * u[k];
        u[i] = s / L[i * n + i];
    }
    free(L);
    return 0;
}

/* Beam nodes at n_elem + 1 stations of the elastic-axis node row of the
 * lattice (so the root beam node is the clamped root), aerodynamic nodes
 * owned by the nearest beam node, stiffness assembled. */
static int beam_build(beam *bm, const fvc_case_info *ci, int n_elem, double EI, double GJ)
{
    memset(bm, 0, sizeof *bm);
    if (ci->ea_row < 0) {
        fprintf(stderr, "case %s: no node row on the elastic axis (wing.regions[].elastic_axis)\n", ci->name);
        return -1;
    }
    if (n_elem > ci->nb)
        n_elem = ci->nb;
    bm->n_elem = n_elem;
    bm->n_node = n_elem + 1;
    bm->EI = EI;
    bm->GJ = GJ;
    bm->n = NDOF_NODE * n_elem;
    bm->pos = malloc(sizeof(double) * 3 * (size_t)bm->n_node);
    bm->owner = malloc(sizeof(int) * (size_t)ci->n_nodes);
    bm->K = calloc((size_t)bm->n * (size_t)bm->n, sizeof(double));
    if (!bm->pos || !bm->owner || !bm->K)
        return -1;
    for (int k = 0; k <= n_elem; k++) {
        /* Lattice node i of row j is i + j (nb + 1) (flexvlm_client.h). */
        int i = (int)lround((double)k * ci->nb / n_elem);
        memcpy(bm->pos + 3 * k, ci->nodes + 3 * (i + ci->ea_row * (ci->nb + 1)), sizeof(double) * 3);
    }
    double d[3], len = 0;
    for (int c = 0; c < 3; c++) {
        d[c] = bm->pos[3 * n_elem + c] - bm->pos[c];
        len += d[c] * d[c];
    }
    len = sqrt(len);
    for (int c = 0; c < 3; c++)
        bm->e[c] = d[c] / len;
    /* Bending is out of the wing's plane: vertical, made normal to the axis. */
    const double up[3] = {0, 0, 1};
    double ez = dot(up, bm->e), zn = 0;
    for (int c = 0; c < 3; c++) {
        bm->z[c] = up[c] - ez * bm->e[c];
        zn += bm->z[c] * bm->z[c];
    }
    for (int c = 0; c < 3; c++)
        bm->z[c] /= sqrt(zn);
    cross(bm->e, bm->z, bm->b);   /* rotating e towards z is a rotation about e x z */
    for (int a = 1; a <= n_elem; a++) {
        double l2 = 0;
        for (int c = 0; c < 3; c++) {
            double t = bm->pos[3 * a + c] - bm->pos[3 * (a - 1) + c];
            l2 += t * t;
        }
        add_element(bm, a, sqrt(l2));
    }
    for (int p = 0; p < ci->n_nodes; p++) {
        double best = INFINITY;
        for (int k = 0; k < bm->n_node; k++) {
            double r2 = 0;
            for (int c = 0; c < 3; c++) {
                double t = ci->nodes[3 * p + c] - bm->pos[3 * k + c];
                r2 += t * t;
            }
            if (r2 < best) {
                best = r2;
                bm->owner[p] = k;
            }
        }
    }
    return 0;
}

static void beam_free(beam *bm)
{
    free(bm->pos);
    free(bm->owner);
    free(bm->K);
}

/* Aerodynamic node forces to beam loads: each force F at node p acts on its
 * beam node k as F and the moment r x F (r = p - beam node); the beam takes
 * the component of F along z, of the moment about b (bending) and about e
 * (torsion). Forces on the clamped root node go into the support. */
static void lump_loads(const beam *bm, const fvc_case_info *ci, const double *node_force, double *f)
{
    memset(f, 0, sizeof(double) * (size_t)bm->n);
    for (int p = 0; p < ci->n_nodes; p++) {
        int k = bm->owner[p];
        if (k == 0)
            continue;
        const double *F = node_force + 3 * p;
        double r[3], M[3];
        for (int c = 0; c < 3; c++)
            r[c] = ci->nodes[3 * p + c] - bm->pos[3 * k + c];
        cross(r, F, M);
        f[3 * (k - 1) + 0] += dot(F, bm->z);
        f[3 * (k - 1) + 1] += dot(M, bm->b);
        f[3 * (k - 1) + 2] += dot(M, bm->e);
    }
}

/* Beam displacements to deformed aerodynamic nodes: the rigid link's
 * (linearised) motion, x = x0 + w z + theta x r with theta = slope b + phi e,
 * the adjoint of lump_loads. */
static void deform_nodes(const beam *bm, const fvc_case_info *ci, const double *u, double *xyz)
{
    for (int p = 0; p < ci->n_nodes; p++) {
        int k = bm->owner[p];
        double w = 0, th[3] = {0, 0, 0}, r[3], tr[3];
        if (k > 0) {
            const double *uk = u + 3 * (k - 1);
            w = uk[0];
            for (int c = 0; c < 3; c++)
                th[c] = uk[1] * bm->b[c] + uk[2] * bm->e[c];
        }
        for (int c = 0; c < 3; c++)
            r[c] = ci->nodes[3 * p + c] - bm->pos[3 * k + c];
        cross(th, r, tr);
        for (int c = 0; c < 3; c++)
            xyz[3 * p + c] = ci->nodes[3 * p + c] + w * bm->z[c] + tr[c];
    }
}

int main(int argc, char **argv)
{
    if (argc < 2 || argc == 3 || argc > 5 || !strcmp(argv[1], "--help")) {
        fprintf(argc < 2 || strcmp(argv[1], "--help") ? stderr : stdout,
                "usage: %s CASE.json [EI GJ [ELEMENTS]]\n", argv[0]);
        return argc >= 2 && !strcmp(argv[1], "--help") ? 0 : 2;
    }
    /* AE-249/B plate (examples/ae249_flexible.json): EI_flap, GJ. */
    double EI = 0.123321154, GJ = 0.1831364;
    int n_elem = 10;
    if (argc >= 4) {
        char *end1, *end2;
        EI = strtod(argv[2], &end1);
        GJ = strtod(argv[3], &end2);
        if (*end1 || !(EI > 0) || !isfinite(EI) || *end2 || !(GJ > 0) || !isfinite(GJ)) {
            fprintf(stderr, "EI and GJ: positive numbers expected, got '%s' '%s'\n", argv[2], argv[3]);
            return 2;
        }
    }
    if (argc == 5) {
        char *end;
        long n = strtol(argv[4], &end, 10);
        if (*end || n < 1 || n > 1000) {
            fprintf(stderr, "ELEMENTS: an integer from 1 to 1000 expected, got '%s'\n", argv[4]);
            return 2;
        }
        n_elem = (int)n;
    }
    char *json = read_text(argv[1]);
    if (!json) {
        fprintf(stderr, "%s: cannot read the case file\n", argv[1]);
        return 2;
    }

    /* Compile-time and run-time versions should agree (same SDK). */
    printf("flexvlm %s (headers %s), protocol %u\n", fv_version(), FLEXVLM_VERSION_STRING, fvc_protocol_version());

    /* 1. Connect: finds a server of the pool and does the version handshake. */
    fvc_options opts;
    fvc_options_init(&opts);
    opts.name = "linear-beam-example";
    fvc_client *client = NULL;
    fv_error err;
    fv_error_clear(&err);
    if (fvc_connect(&opts, &client, &err) != FV_OK) {
        fprintf(stderr, "connect: %s\n", err.msg);
        free(json);
        return 1;
    }
    printf("connected to server %s\n", fvc_server_id(client));

    /* 2. Open the case: the server meshes it and returns the lattice. */
    fvc_case_info ci;
    memset(&ci, 0, sizeof ci);
    int rc = fvc_open_case(client, json, NULL, &ci, &err);
    free(json);
    if (rc != FV_OK) {
        fprintf(stderr, "open case: %s\n", err.msg);
        fvc_disconnect(client);
        return rc == FV_ERR_INVALID || rc == FV_ERR_PARSE ? 2 : 1;
    }
    printf("case %s: %d x %d panels, %d nodes\n", ci.name, ci.npc, ci.nb, ci.n_nodes);

    beam bm;
    if (beam_build(&bm, &ci, n_elem, EI, GJ) != 0) {
        beam_free(&bm);
        fvc_close_case(client, ci.handle, NULL, &err);
        fvc_case_info_free(&ci);
        fvc_disconnect(client);
        return 2;
    }
    double *u = calloc((size_t)bm.n, sizeof(double));      /* current beam state */
    double *u_new = calloc((size_t)bm.n, sizeof(double));
    double *f = calloc((size_t)bm.n, sizeof(double));
    double *xyz = malloc(sizeof(double) * 3 * (size_t)ci.n_nodes);
    fv_results res;
    memset(&res, 0, sizeof res);   /* zeroed: allocated by the first reply */
    int converged = 0, it = 0, status = 1;
    double residual = NAN, CL_rigid = NAN;
    if (!u || !u_new || !f || !xyz)
        goto done;

    /* 3. The coupled loop. */
    for (it = 1; it <= MAX_ITERATIONS; it++) {
        deform_nodes(&bm, &ci, u, xyz);
        fvc_loads_info info;
        rc = fvc_request_loads(client, ci.handle, 1, it, xyz, 3 * ci.n_nodes, NULL, NULL, &res, &info, &err);
        if (rc != FV_OK) {
            fprintf(stderr, "loads, iteration %d: %s\n", it, err.msg);
            goto done;
        }
        if (it == 1)
            CL_rigid = res.CL;   /* u = 0: the undeformed wing */
        lump_loads(&bm, &ci, res.node_force, f);
        if (solve_spd(bm.K, bm.n, f, u_new) != 0) {
            fprintf(stderr, "beam: stiffness matrix not positive definite\n");
            goto done;
        }
        double du = 0, un = 0;
        for (int i = 0; i < bm.n; i++) {
            du += (u_new[i] - u[i]) * (u_new[i] - u[i]);
            un += u_new[i] * u_new[i];
        }
        residual = un > 0 ? sqrt(du / un) : 0;
        converged = residual < TOLERANCE;
        double tip = u_new[bm.n - 3];
        printf("iteration %3d  CL %.8f  tip %.6e m  twist %.6e deg  residual %.3e  path %s\n", it, res.CL, tip,
               u_new[bm.n - 1] * DEG_PER_RAD, residual, fv_solve_path_name(info.path));

        /* Live view for flexvlm-monitor (optional). */
        fvc_iteration rec;
        memset(&rec, 0, sizeof rec);
        rec.case_handle = ci.handle;
        rec.case_name = ci.name;
        rec.increment = 1;
        rec.n_increments = 1;
        rec.iteration = it;
        rec.residual = residual;
        rec.CL = res.CL;
        rec.CDi = res.CDi;
        rec.tip_deflection = tip;
        rec.solve_time = info.t_solve;
        rec.path = info.path;
        rec.krylov_iterations = info.krylov_iterations;
        rec.converged = converged;
        if (fvc_publish_iteration(client, &rec, &err) != FV_OK)
            fprintf(stderr, "monitor: %s\n", err.msg);

        if (converged) {
            /* Keep the state the last loads were computed on (u), so the
             * results printed below are of one consistent solve. */
            break;
        }
        for (int i = 0; i < bm.n; i++)   /* under-relaxed update */
            u[i] += RELAXATION * (u_new[i] - u[i]);
    }
    if (!converged) {
        fprintf(stderr, "not converged in %d iterations (residual %.3e)\n", MAX_ITERATIONS, residual);
        goto done;
    }

    /* Conservation: the loads the beam took (plus those on the root, into the
     * support) sum to the server's force on the semi-wing. */
    double Fsum[3] = {0, 0, 0};
    for (int p = 0; p < ci.n_nodes; p++)
        for (int c = 0; c < 3; c++)
            Fsum[c] += res.node_force[3 * p + c];
    double Fbeam = 0;
    for (int k = 1; k < bm.n_node; k++)
        Fbeam += f[3 * (k - 1)];
    double Froot = 0;
    for (int p = 0; p < ci.n_nodes; p++)
        if (bm.owner[p] == 0)
            Froot += dot(res.node_force + 3 * p, bm.z);
    printf("result converged=1 iterations=%d CL=%.17g CL_rigid=%.17g lift=%.17g tip_w=%.17g tip_twist_deg=%.17g "
           "sum_Fz=%.17g beam_Fz=%.17g root_Fz=%.17g server_Fz=%.17g sum_Fx=%.17g server_Fx=%.17g alpha_deg=%.17g\n",
           it, res.CL, CL_rigid, res.lift, u[bm.n - 3], u[bm.n - 1] * DEG_PER_RAD, Fsum[2], Fbeam, Froot,
           res.force[2], Fsum[0], res.force[0], res.alpha_deg);
    status = 0;

done:
    /* 4. Close the case and disconnect (the server frees what was ours). */
    if (fvc_close_case(client, ci.handle, NULL, &err) != FV_OK)
        fprintf(stderr, "close case: %s\n", err.msg);
    fv_results_free(&res);
    fvc_case_info_free(&ci);
    fvc_disconnect(client);
    beam_free(&bm);
    free(u);
    free(u_new);
    free(f);
    free(xyz);
    return status;
}
