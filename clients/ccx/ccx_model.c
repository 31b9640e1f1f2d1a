/* CalculiX on the user's own model (structure.input): a .inp that shares no
 * nodes with the lattice. The file is passed to ccx untouched (the job deck
 * *INCLUDEs a link to it); flexvlm reads only the nodes, the element ids and
 * the wetted node set, and couples that set to the lattice through one
 * mapping operator H (flexvlm/mapping.h): lattice displacements = H wetted
 * displacements, wetted forces = H^T lattice node forces, so the forces do
 * the same virtual work on both sides and keep their resultant and moment.
 *
 * The forces applied are the node forces' components along the undeformed
 * lattice's node normals: the in-plane part of the thin-plate lattice's
 * forces (its leading-edge suction, 8 % of the lift on the AE-249 plate at
 * 5 deg) is left out, as the built-in plate's pressures leave it out.
 *
 * On the wetted shell elements (S3, S4, S4R, S6, S8, S8R with every corner
 * in the wetted set) they become follower pressures (*DLOAD P): each
 * corner's mapped force along the element normal over the corner's
 * tributary area, averaged over the corners (exact for a uniform load; the
 * total force is kept for any load on a regular mesh). Wetted nodes of no
 * such element (a solid model, beam nodes) get dead *CLOAD forces.
 * Measured while this was written: dead nodal forces on ccx 2.20's
 * expanded S4 shells under NLGEOM found far-off equilibria (the AE-249
 * plate folded past its root under 0.11 N of spanwise force, twisted to
 * twice its tip deflection after a 1e-10 change of the loads, and a 2x
 * finer plate loaded at every other node did not converge in 30 coupling
 * iterations); the pressures behave as the built-in plate's do. The
 * coupling loop recomputes the forces on the deformed lattice each
 * iteration, so the loads at its fixed point are those of the deformed
 * shape either way. */
#include "ccx_model.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* ccx reads at most 16 entries per data line. */
#define PER_LINE 16

struct fvccx_user {
    char path[FV_CASE_PATH_LEN];   /* absolute */
    fvccx_inp inp;
    fv_mapping *map;
    int n_aero, nb, npc;           /* the lattice's node grid (fv_mesh_node) */
    double *xyz0;                  /* undeformed lattice, 3 n_aero */
    double *f_normal;              /* 3 n_aero scratch */
    double *f_struct;              /* 3 n_wetted scratch */
    /* Shell elements whose corners are all wetted carry the forces as
     * follower pressures; the wetted nodes of no such element as *CLOAD. */
    int n_press;
    int *press_id;                 /* element ids */
    int *press_corner;             /* 4 per element: wetted indices, -1 after a triangle's third */
    double *press_normal;          /* 3 per element: unit normal of the corner order (undeformed) */
    double *trib;                  /* n_wetted: the node's share of the area of its pressure elements */
    double *u_struct;              /* 3 n_wetted scratch */
};

const char *fvccx_user_nset(const fvccx_user *u) { return u->inp.wetted_name; }
const char *fvccx_user_path(const fvccx_user *u) { return u->path; }
int fvccx_user_n_wetted(const fvccx_user *u) { return u->inp.n_wetted; }

void fvccx_user_destroy(fvccx_user *u)
{
    if (!u)
        return;
    fvccx_inp_free(&u->inp);
    fv_mapping_destroy(u->map);
    free(u->f_struct);
    free(u->u_struct);
    free(u->xyz0);
    free(u->f_normal);
    free(u->press_id);
    free(u->press_corner);
    free(u->press_normal);
    free(u->trib);
    free(u);
}

/* structure.input against the case file's folder, made absolute (ccx runs
 * in its job folder). */
static int resolve_path(const fv_case *cs, char *out, size_t n, fv_error *err)
{
    const char *in = cs->structure.input;
    char joined[2 * FV_CASE_PATH_LEN + 2];
    if (in[0] == '/' || !cs->base_dir[0])
        snprintf(joined, sizeof joined, "%s", in);
    else
        snprintf(joined, sizeof joined, "%s/%s", cs->base_dir, in);
    char cwd[FV_CASE_PATH_LEN];
    if (joined[0] != '/' && !getcwd(cwd, sizeof cwd)) {
        int e = errno;
        return fv_fail(err, FV_ERR_IO, "structure.input: no working directory: %s", strerror(e));
    }
    int w = joined[0] == '/' ? snprintf(out, n, "%s", joined) : snprintf(out, n, "%s/%s", cwd, joined);
    if (w < 0 || (size_t)w >= n)
        return fv_fail(err, FV_ERR_LIMIT, "structure.input: path too long: %s", joined);
    if (access(out, R_OK) != 0) {
        int e = errno;
        return fv_fail(err, FV_ERR_INVALID, "structure.input: cannot open %s: %s", out, strerror(e));
    }
    return FV_OK;
}

/* The larger side of the bounding box of n points. */
static double extent(int n, const double *x)
{
    double e = 0.0;
    for (int d = 0; d < 3; d++) {
        double lo = x[d], hi = x[d];
        for (int k = 1; k < n; k++) {
            lo = x[3 * k + d] < lo ? x[3 * k + d] : lo;
            hi = x[3 * k + d] > hi ? x[3 * k + d] : hi;
        }
        e = hi - lo > e ? hi - lo : e;
    }
    return e;
}

static int wetted_index(const fvccx_user *u, int id)
{
    int lo = 0, hi = u->inp.n_wetted - 1;
    while (lo <= hi) {
        int mid = lo + (hi - lo) / 2;
        if (u->inp.wetted[mid] == id)
            return mid;
        if (u->inp.wetted[mid] < id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

/* The wetted shell elements and the nodes' tributary areas (a quarter or
 * a third of each element's area per corner). */
static int build_pressure(fvccx_user *u, fv_error *err)
{
    const fvccx_inp *in = &u->inp;
    u->press_id = malloc((size_t)(in->n_shells > 0 ? in->n_shells : 1) * sizeof *u->press_id);
    u->press_corner = malloc(4 * (size_t)(in->n_shells > 0 ? in->n_shells : 1) * sizeof *u->press_corner);
    u->press_normal = malloc(3 * (size_t)(in->n_shells > 0 ? in->n_shells : 1) * sizeof *u->press_normal);
    u->trib = calloc((size_t)in->n_wetted, sizeof *u->trib);
    if (!u->press_id || !u->press_corner || !u->press_normal || !u->trib)
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    for (int e = 0; e < in->n_shells; e++) {
        int nn = in->shell_nodes[4 * e + 3] > 0 ? 4 : 3, w[4] = {-1, -1, -1, -1}, ok = 1;
        for (int k = 0; k < nn && ok; k++)
            ok = (w[k] = wetted_index(u, in->shell_nodes[4 * e + k])) >= 0;
        if (!ok)
            continue;
        const double *x[4];
        for (int k = 0; k < nn; k++)
            x[k] = in->wetted_xyz + 3 * (size_t)w[k];
        double a[3], d1[3], d2[3];
        for (int d = 0; d < 3; d++) {
            d1[d] = nn == 4 ? x[2][d] - x[0][d] : x[1][d] - x[0][d];
            d2[d] = nn == 4 ? x[3][d] - x[1][d] : x[2][d] - x[0][d];
        }
        a[0] = 0.5 * (d1[1] * d2[2] - d1[2] * d2[1]);
        a[1] = 0.5 * (d1[2] * d2[0] - d1[0] * d2[2]);
        a[2] = 0.5 * (d1[0] * d2[1] - d1[1] * d2[0]);
        double area = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        if (!(area > 0.0))
            return fv_fail(err, FV_ERR_INVALID, "structure.input: shell element %d of %s has no area",
                           in->shell_id[e], u->path);
        int p = u->n_press++;
        u->press_id[p] = in->shell_id[e];
        for (int k = 0; k < 4; k++)
            u->press_corner[4 * p + k] = w[k];
        for (int d = 0; d < 3; d++)
            u->press_normal[3 * p + d] = a[d] / area;
        for (int k = 0; k < nn; k++)
            u->trib[w[k]] += area / nn;
    }
    return FV_OK;
}

static int render_model(const fvccx_user *u, const fv_case *cs, char **model, size_t *len, fv_error *err)
{
    FILE *f = open_memstream(model, len);
    if (!f)
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver: model buffer");
    /* The job folder holds a link "model.inp" to the user's file: ccx's
     * lines are at most 132 characters, an absolute path may not fit. */
    fprintf(f, "** flexvlm CalculiX job on the user's model (%s): %d nodes, wetted set %s of %d nodes\n", cs->name,
            u->inp.n_nodes, u->inp.wetted_name, u->inp.n_wetted);
    fprintf(f, "*INCLUDE, INPUT=model.inp\n");
    if (u->inp.n_elements > 0) {
        /* Every element read, for the gravity load (MASS elements too). */
        fprintf(f, "*ELSET, ELSET=FLEXVLM_EALL\n");
        for (int k = 0; k < u->inp.n_elements; k++)
            fprintf(f, "%d%s", u->inp.element_id[k],
                    (k + 1) % PER_LINE == 0 || k + 1 == u->inp.n_elements ? "\n" : ", ");
    }
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        free(*model);
        *model = NULL;
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver: model buffer");
    }
    return FV_OK;
}

int fvccx_user_create(const fv_case *cs, const fv_mesh *m, fvccx_user **out, char **model, size_t *model_len,
                      fv_error *err)
{
    *out = NULL;
    *model = NULL;
    *model_len = 0;
    if (!cs || !m || !m->xyz || m->n_nodes < 1)
        return fv_fail(err, FV_ERR_INVALID, "calculix: case and mesh are required");
    if (!cs->has_structure || cs->structure.model != FV_STRUCT_CALCULIX || !cs->structure.input[0])
        return fv_fail(err, FV_ERR_INVALID, "structure.input: the user's model needs model \"calculix\"");
    fvccx_user *u = calloc(1, sizeof *u);
    if (!u)
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    u->n_aero = m->n_nodes;
    u->nb = m->nb;
    u->npc = m->npc;
    if (m->nb < 1 || m->npc < 1 || m->n_nodes != (m->nb + 1) * (m->npc + 1)) {
        free(u);
        return fv_fail(err, FV_ERR_INVALID, "mesh: inconsistent sizes (nb %d, npc %d, %d nodes)", m->nb, m->npc,
                       m->n_nodes);
    }
    u->xyz0 = malloc(3 * (size_t)m->n_nodes * sizeof *u->xyz0);
    u->f_normal = malloc(3 * (size_t)m->n_nodes * sizeof *u->f_normal);
    if (!u->xyz0 || !u->f_normal) {
        fvccx_user_destroy(u);
        return fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    }
    memcpy(u->xyz0, m->xyz, 3 * (size_t)m->n_nodes * sizeof *u->xyz0);
    int rc = resolve_path(cs, u->path, sizeof u->path, err);
    if (!rc)
        rc = fvccx_inp_read(u->path, cs->structure.wetted_nset, &u->inp, err);
    if (!rc && cs->structure.gravity > 0.0 && u->inp.n_elements < 1)
        rc = fv_fail(err, FV_ERR_INVALID, "structure.gravity: %s has no *ELEMENT to carry it", u->path);
    if (!rc) {
        u->f_struct = malloc(3 * (size_t)u->inp.n_wetted * sizeof *u->f_struct);
        u->u_struct = malloc(3 * (size_t)u->inp.n_wetted * sizeof *u->u_struct);
        if (!u->f_struct || !u->u_struct)
            rc = fv_fail(err, FV_ERR_NOMEM, "calculix solver");
    }
    /* The lattice is in metres; the model's extent and the distance limit
     * are judged against it (the mapping's own auto limit takes the larger
     * of the two extents, which a model in mm would set). */
    double ea = extent(m->n_nodes, m->xyz), es = rc ? 0.0 : extent(u->inp.n_wetted, u->inp.wetted_xyz);
    if (!rc && cs->structure.mapping.max_distance >= 0.0 && (es > 5.0 * ea || es < 0.2 * ea))
        rc = fv_fail(err, FV_ERR_INVALID,
                     "structure.input: the wetted set %s of %s spans %g, the lattice %g m (ratio %.3g): is the model "
                     "in metres, like the wing? (structure.mapping.max_distance < 0 skips this check)",
                     u->inp.wetted_name, u->path, es, ea, ea > 0.0 ? es / ea : 0.0);
    if (!rc) {
        fv_mapping_options o;
        fv_mapping_options_default(&o);
        o.method = cs->structure.mapping.method;
        o.kernel = cs->structure.mapping.kernel;
        o.support_radius = cs->structure.mapping.support_radius;
        o.max_distance = cs->structure.mapping.max_distance;
        if (o.max_distance == 0.0)
            o.max_distance = 0.1 * ea; /* 10 % of the lattice's extent */
        fv_error merr;
        fv_error_clear(&merr);
        int mrc = fv_mapping_create(&o, u->inp.n_wetted, u->inp.wetted_xyz, m->n_nodes, m->xyz, &u->map, &merr);
        if (mrc == FV_ERR_NOMEM)
            rc = fv_fail(err, mrc, "structure.mapping: %s", merr.msg);
        else if (mrc)
            /* A far lattice is nearly always a model in mm or inches. */
            rc = fv_fail(err, FV_ERR_INVALID,
                         "structure.mapping: %s (wetted set %s of %s, %d nodes; is the model in metres, like the "
                         "wing?)", merr.msg, u->inp.wetted_name, u->path, u->inp.n_wetted);
    }
    if (!rc)
        rc = build_pressure(u, err);
    if (!rc)
        rc = render_model(u, cs, model, model_len, err);
    if (rc) {
        fvccx_user_destroy(u);
        return rc;
    }
    *out = u;
    return FV_OK;
}

int fvccx_user_check_forces(const fvccx_user *u, const double *node_force, fv_error *err)
{
    if (!node_force)
        return fv_fail(err, FV_ERR_INVALID, "loads.node_force: the CalculiX user model needs the node forces");
    for (int k = 0; k < 3 * u->n_aero; k++)
        if (!isfinite(node_force[k]))
            return fv_fail(err, FV_ERR_INVALID, "loads.node_force[%d]: not finite (aero node %d)", k, k / 3);
    return FV_OK;
}

/* fn = each node force's component along the node's normal: the
 * normalised sum of the vector areas of the panels around it on xyz. */
static void normal_part(const fvccx_user *u, const double *xyz, const double *f, double *fn)
{
    memset(fn, 0, 3 * (size_t)u->n_aero * sizeof *fn);
    for (int j = 0; j < u->npc; j++)
        for (int i = 0; i < u->nb; i++) {
            int la = i + j * (u->nb + 1), lb = la + 1, ta = la + u->nb + 1, tb = ta + 1;
            double d1[3], d2[3], a[3];
            for (int k = 0; k < 3; k++) {
                d1[k] = xyz[3 * tb + k] - xyz[3 * la + k];
                d2[k] = xyz[3 * lb + k] - xyz[3 * ta + k];
            }
            a[0] = d1[1] * d2[2] - d1[2] * d2[1];
            a[1] = d1[2] * d2[0] - d1[0] * d2[2];
            a[2] = d1[0] * d2[1] - d1[1] * d2[0];
            const int c4[4] = {la, lb, ta, tb};
            for (int n = 0; n < 4; n++)
                for (int k = 0; k < 3; k++)
                    fn[3 * c4[n] + k] += a[k]; /* the normal sums, for now */
        }
    for (int n = 0; n < u->n_aero; n++) {
        double *v = fn + 3 * n;
        double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        double dot = len > 0.0 ? (f[3 * n] * v[0] + f[3 * n + 1] * v[1] + f[3 * n + 2] * v[2]) / len : 0.0;
        for (int k = 0; k < 3; k++)
            v[k] = len > 0.0 ? dot * v[k] / len : 0.0;
    }
}

int fvccx_user_write_loads(const fvccx_user *u, FILE *f, const double *node_force, double gravity, fv_error *err)
{
    if (!isfinite(gravity) || gravity < 0.0)
        return fv_fail(err, FV_ERR_INVALID, "structure.gravity: must be >= 0 m/s^2 (got %g)", gravity);
    fprintf(f, "** flexvlm loads: aerodynamic node forces (normal part) mapped to set %s (H^T f), dead forces\n",
            u->inp.wetted_name);
    if (node_force) {
        int rc = fvccx_user_check_forces(u, node_force, err);
        if (!rc) {
            /* along the undeformed normals: see the top comment */
            normal_part(u, u->xyz0, node_force, u->f_normal);
            rc = fv_mapping_forces(u->map, u->f_normal, u->f_struct, err);
        }
        if (rc)
            return rc;
        /* Follower pressure on the wetted shells: each corner's force along
         * the element normal over the corner's tributary area, averaged. */
        int any = 0;
        for (int p = 0; p < u->n_press; p++) {
            const int *w = u->press_corner + 4 * p;
            const double *nrm = u->press_normal + 3 * p;
            int nn = w[3] >= 0 ? 4 : 3;
            double sum = 0.0;
            for (int k = 0; k < nn; k++) {
                const double *F = u->f_struct + 3 * (size_t)w[k];
                sum += (F[0] * nrm[0] + F[1] * nrm[1] + F[2] * nrm[2]) / u->trib[w[k]];
            }
            double pr = sum / nn;
            if (!isfinite(pr))
                return fv_fail(err, FV_ERR_INVALID, "mapped pressure on element %d is not finite", u->press_id[p]);
            if (pr == 0.0)
                continue;
            if (!any)
                fprintf(f, "*DLOAD\n");
            any = 1;
            /* ccx P > 0 pushes along the normal of the corner order
             * (fvccx_pressure_from_dp, measured on the plate) */
            fprintf(f, "%d, P, %.15g\n", u->press_id[p], pr);
        }
        any = 0;
        for (int k = 0; k < u->inp.n_wetted; k++)
            for (int d = 0; d < 3; d++) {
                if (u->trib[k] > 0.0)
                    continue; /* carried by the pressures */
                double v = u->f_struct[3 * k + d];
                if (v == 0.0)
                    continue;
                if (!isfinite(v))
                    return fv_fail(err, FV_ERR_INVALID, "mapped force at node %d is not finite", u->inp.wetted[k]);
                if (!any)
                    fprintf(f, "*CLOAD\n");
                any = 1;
                fprintf(f, "%d, %d, %.15g\n", u->inp.wetted[k], d + 1, v);
            }
    }
    if (gravity > 0.0)
        fprintf(f, "*DLOAD\nFLEXVLM_EALL, GRAV, %.15g, 0., 0., -1.\n", gravity);
    if (ferror(f))
        return fv_fail(err, FV_ERR_IO, "calculix loads: write failed");
    return FV_OK;
}

int fvccx_user_displacements(const fvccx_user *u, const char *dat, double *u_aero, fv_error *err)
{
    int rc = fvccx_parse_set_displacements(dat, u->inp.wetted_name, u->inp.n_wetted, u->inp.wetted, u->u_struct,
                                           err);
    return rc ? rc : fv_mapping_displace(u->map, u->u_struct, u_aero, err);
}

int fvccx_user_modes(const fvccx_user *u, const char *dat, int n_modes, fv_modes *out, double *u_static,
                     fv_error *err)
{
    memset(out, 0, sizeof *out);
    fv_modes ws;
    int rc = fvccx_parse_set_modes(dat, u->inp.wetted_name, u->inp.n_wetted, u->inp.wetted, n_modes, &ws,
                                   u->u_struct, err);
    if (rc)
        return rc;
    rc = fv_modes_alloc(out, n_modes, u->n_aero, err);
    for (int k = 0; !rc && k < n_modes; k++) {
        out->omega[k] = ws.omega[k];
        out->gen_mass[k] = ws.gen_mass[k];
        rc = fv_mapping_displace(u->map, ws.shape + 3 * (size_t)k * (size_t)u->inp.n_wetted,
                                 out->shape + 3 * (size_t)k * (size_t)u->n_aero, err);
    }
    if (!rc && u_static)
        rc = fv_mapping_displace(u->map, u->u_struct, u_static, err);
    fv_modes_free(&ws);
    if (rc)
        fv_modes_free(out);
    return rc;
}
