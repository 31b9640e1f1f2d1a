/* See flexvlm_results_map.h. Two tables, scalars and arrays, each entry the
 * field's name and its offset in both structures; the copies in both
 * directions are loops over them. Element for element: the client sees bit
 * for bit what the server's solve produced. */
#include "flexvlm_results_map.h"

#include <stddef.h>
#include <string.h>

/* Whole-wing values: `count` doubles at the same place in both. */
typedef struct {
    const char *name;
    size_t res, wire;
    int count;
} scalar_field;

#define SCALAR(f, n) {#f, offsetof(fv_results, f), offsetof(flexvlm_LoadsReply, f), n}
static const scalar_field SCALARS[] = {
    SCALAR(CL, 1), SCALAR(CL_alpha, 1), SCALAR(CL_spanwise, 1), SCALAR(CL_chordwise, 1),
    SCALAR(CDi, 1), SCALAR(CDi_CL2, 1), SCALAR(CDi_tip_corrected, 1), SCALAR(lift, 1),
    SCALAR(induced_drag, 1), SCALAR(nz, 1), SCALAR(q, 1), SCALAR(force, 3), SCALAR(moment, 3),
};
#undef SCALAR

/* Per-panel, per-strip and per-node arrays: a double * in fv_results, a
 * sequence<double> on the wire, `per` values per item. */
typedef enum { PER_PANEL, PER_STRIP, PER_NODE } item;
typedef struct {
    const char *name;
    size_t res, wire;
    item of;
    int per;
} array_field;

#define ARRAY(f, of, per) {#f, offsetof(fv_results, f), offsetof(flexvlm_LoadsReply, f), of, per}
static const array_field ARRAYS[] = {
    ARRAY(gamma, PER_PANEL, 1),
    ARRAY(strip_y, PER_STRIP, 1), ARRAY(strip_chord, PER_STRIP, 1), ARRAY(strip_cl, PER_STRIP, 1),
    ARRAY(strip_cl_span, PER_STRIP, 1), ARRAY(strip_cl_chord, PER_STRIP, 1), ARRAY(strip_load, PER_STRIP, 1),
    ARRAY(strip_cdi, PER_STRIP, 1), ARRAY(strip_alpha_i_deg, PER_STRIP, 1), ARRAY(strip_alpha_eff_deg, PER_STRIP, 1),
    ARRAY(panel_dp, PER_PANEL, 1), ARRAY(panel_dcp, PER_PANEL, 1), ARRAY(panel_force, PER_PANEL, 3),
    ARRAY(panel_point, PER_PANEL, 3), ARRAY(panel_normal, PER_PANEL, 3),
    ARRAY(node_force, PER_NODE, 3),
};
#undef ARRAY

enum { N_SCALARS = sizeof SCALARS / sizeof *SCALARS, N_ARRAYS = sizeof ARRAYS / sizeof *ARRAYS };

static size_t length(const array_field *a, int np, int ns, int nn)
{
    int n = a->of == PER_PANEL ? np : a->of == PER_STRIP ? ns : nn;
    return (size_t)a->per * (size_t)n;
}

#define AT(base, off, type) ((type)((char *)(base) + (off)))
#define AT_CONST(base, off, type) ((type)((const char *)(base) + (off)))

int fvw_results_to_reply(const fv_results *r, flexvlm_LoadsReply *rep, fv_error *err)
{
    rep->refactorised = r->refactorised != 0;
    for (int k = 0; k < N_SCALARS; k++)
        memcpy(AT(rep, SCALARS[k].wire, double *), AT_CONST(r, SCALARS[k].res, const double *),
               (size_t)SCALARS[k].count * sizeof(double));
    for (int k = 0; k < N_ARRAYS; k++) {
        const array_field *a = &ARRAYS[k];
        size_t n = length(a, r->n_panels, r->n_strips, r->n_nodes);
        dds_sequence_double *seq = AT(rep, a->wire, dds_sequence_double *);
        seq->_buffer = n ? dds_alloc(n * sizeof(double)) : NULL;
        if (n && !seq->_buffer)
            return fv_fail(err, FV_ERR_NOMEM, "LoadsReply.%s: out of memory", a->name);
        if (n)
            memcpy(seq->_buffer, *AT_CONST(r, a->res, double *const *), n * sizeof(double));
        seq->_length = seq->_maximum = (uint32_t)n;
        seq->_release = true;
    }
    return FV_OK;
}

int fvw_reply_to_results(const flexvlm_LoadsReply *rep, fv_results *res, fv_error *err)
{
    int np = (int)rep->panel_dp._length, ns = (int)rep->strip_y._length, nn = (int)(rep->node_force._length / 3);
    if (!res->gamma) {
        int rc = fv_results_alloc(res, np, ns, nn, err);
        if (rc)
            return rc;
    }
    if (res->n_panels != np || res->n_strips != ns || res->n_nodes != nn)
        return fv_fail(err, FV_ERR_INVALID,
                       "loads reply: %d panels, %d strips, %d nodes but results are sized %d, %d, %d", np, ns, nn,
                       res->n_panels, res->n_strips, res->n_nodes);
    res->refactorised = rep->refactorised;
    for (int k = 0; k < N_SCALARS; k++)
        memcpy(AT(res, SCALARS[k].res, double *), AT_CONST(rep, SCALARS[k].wire, const double *),
               (size_t)SCALARS[k].count * sizeof(double));
    for (int k = 0; k < N_ARRAYS; k++) {
        const array_field *a = &ARRAYS[k];
        const dds_sequence_double *seq = AT_CONST(rep, a->wire, const dds_sequence_double *);
        size_t want = length(a, np, ns, nn);
        if (seq->_length != want)
            return fv_fail(err, FV_ERR_INVALID, "LoadsReply.%s: %u values, expected %zu", a->name, seq->_length, want);
        if (want)
            memcpy(*AT(res, a->res, double **), seq->_buffer, want * sizeof(double));
    }
    return FV_OK;
}
