/* IQN-ILS: interface quasi-Newton with an inverse Jacobian from least
 * squares (Degroote, Bathe and Vierendeels 2009), the method preCICE offers.
 * With r = S(x) - x and x~ = S(x), the differences of successive iterations
 * V = [dr_i], W = [dx~_i] give the update
 *     c = argmin |V c + r_k|,   x_{k+1} = x~_k + W c,
 * and the first step of an increment without columns is a relaxation.
 * The least squares problem is solved by our own modified Gram-Schmidt QR
 * (orthogonalised twice), newest column first; a column whose part
 * orthogonal to the newer ones is below FILTER_REL of its norm is dropped
 * for good (the QR2 filter of Haelterman et al. 2016), since nearly
 * dependent columns make the update blow up. Columns of up to iqn_reuse
 * previous increments are kept: the Jacobian changes slowly with the load
 * level, so they still pay. On an affine map of dimension n the update is
 * exact once n independent columns are known, i.e. x_{n+1} = x*. */
#include "accel_impl.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef FILTER_REL
#define FILTER_REL 1e-2
#endif
#define MAX_COLUMNS 100

typedef struct {
    int cap, ncols;
    double *V, *W;        /* n x cap, column-major, newest column first */
    int *tag;             /* increment each column was made in */
    double *r_prev, *sx_prev;
    int has_prev, inc;
    double *Q, *R, *c, *qtr; /* QR work: n x cap, cap x cap, cap, cap */
    int *keep;
} iqn_state;

static void drop_column(iqn_state *s, int n, int j)
{
    int tail = s->ncols - j - 1;
    if (tail > 0) {
        memmove(s->V + (size_t)j * n, s->V + (size_t)(j + 1) * n, sizeof(double) * (size_t)tail * n);
        memmove(s->W + (size_t)j * n, s->W + (size_t)(j + 1) * n, sizeof(double) * (size_t)tail * n);
        memmove(s->tag + j, s->tag + j + 1, sizeof(int) * (size_t)tail);
    }
    s->ncols--;
}

static void iqn_new_increment(fv_accelerator *a)
{
    iqn_state *s = a->state;
    s->has_prev = 0;
    s->inc++;
    for (int j = s->ncols - 1; j >= 0; j--)
        if (s->tag[j] < s->inc - a->iqn_reuse)
            drop_column(s, a->n, j);
}

static void push_column(iqn_state *s, int n, const double *v, const double *w)
{
    if (s->ncols == s->cap)
        s->ncols--;  /* forget the oldest */
    if (s->ncols > 0) {
        memmove(s->V + n, s->V, sizeof(double) * (size_t)s->ncols * n);
        memmove(s->W + n, s->W, sizeof(double) * (size_t)s->ncols * n);
        memmove(s->tag + 1, s->tag, sizeof(int) * (size_t)s->ncols);
    }
    memcpy(s->V, v, sizeof(double) * (size_t)n);
    memcpy(s->W, w, sizeof(double) * (size_t)n);
    s->tag[0] = s->inc;
    s->ncols++;
}

/* QR of the columns of V with filtering; returns the number kept (m) with
 * Q (n x m) and R (m x m, column-major, leading dimension cap). */
static int factor_filtered(iqn_state *s, int n)
{
    int m = 0;
    for (int j = 0; j < s->ncols; j++) {
        const double *v = s->V + (size_t)j * n;
        double *q = s->Q + (size_t)m * n;
        double *rcol = s->R + (size_t)m * s->cap;
        double vnorm = sqrt(fv_accel_dot(n, v, v));
        memcpy(q, v, sizeof(double) * (size_t)n);
        for (int i = 0; i < m; i++)
            rcol[i] = 0.0;
        for (int pass = 0; pass < 2; pass++)
            for (int i = 0; i < m; i++) {
                const double *qi = s->Q + (size_t)i * n;
                double h = fv_accel_dot(n, qi, q);
                for (int k = 0; k < n; k++)
                    q[k] -= h * qi[k];
                rcol[i] += h;
            }
        double qnorm = sqrt(fv_accel_dot(n, q, q));
        if (!(vnorm > 0.0) || qnorm < FILTER_REL * vnorm) {
            s->keep[j] = 0;
            continue;
        }
        for (int k = 0; k < n; k++)
            q[k] /= qnorm;
        rcol[m] = qnorm;
        s->keep[j] = 1;
        m++;
    }
    return m;
}

static int iqn_update(fv_accelerator *a, const double *x, const double *sx,
                      double *x_next, fv_error *err)
{
    iqn_state *s = a->state;
    int n = a->n;
    /* x_next doubles as scratch for the new difference columns. */
    if (s->has_prev) {
        double *dr = x_next;
        for (int k = 0; k < n; k++)
            dr[k] = (sx[k] - x[k]) - s->r_prev[k];
        /* W column: sx - sx_prev, formed in place in sx_prev. */
        for (int k = 0; k < n; k++)
            s->sx_prev[k] = sx[k] - s->sx_prev[k];
        push_column(s, n, dr, s->sx_prev);
    }
    for (int k = 0; k < n; k++) {
        s->r_prev[k] = sx[k] - x[k];
        s->sx_prev[k] = sx[k];
    }
    s->has_prev = 1;

    int m = s->ncols > 0 ? factor_filtered(s, n) : 0;
    if (m < s->ncols)
        for (int j = s->ncols - 1; j >= 0; j--)
            if (!s->keep[j])
                drop_column(s, n, j);
    if (m == 0) {
        double w = a->relaxation;
        for (int k = 0; k < n; k++)
            x_next[k] = x[k] + w * s->r_prev[k];
        a->omega = w;
        return FV_OK;
    }
    /* c = -R^-1 Q^T r by back substitution. */
    for (int i = 0; i < m; i++)
        s->qtr[i] = -fv_accel_dot(n, s->Q + (size_t)i * n, s->r_prev);
    for (int i = m - 1; i >= 0; i--) {
        double v = s->qtr[i];
        for (int j = i + 1; j < m; j++)
            v -= s->R[(size_t)j * s->cap + i] * s->c[j];
        s->c[i] = v / s->R[(size_t)i * s->cap + i];
        if (!isfinite(s->c[i]))
            return fv_fail(err, FV_ERR_CONVERGENCE, "iqn-ils: non-finite least-squares coefficient");
    }
    for (int k = 0; k < n; k++)
        x_next[k] = sx[k];
    for (int j = 0; j < m; j++) {
        const double *w = s->W + (size_t)j * n;
        for (int k = 0; k < n; k++)
            x_next[k] += s->c[j] * w[k];
    }
    a->omega = 0.0;
    return FV_OK;
}

static void iqn_destroy(fv_accelerator *a)
{
    iqn_state *s = a->state;
    if (s) {
        free(s->V);
        free(s->W);
        free(s->tag);
        free(s->r_prev);
        free(s->sx_prev);
        free(s->Q);
        free(s->R);
        free(s->c);
        free(s->qtr);
        free(s->keep);
        free(s);
    }
    a->state = NULL;
}

static const fv_accel_ops iqn_ops = { iqn_new_increment, iqn_update, iqn_destroy };

int fv_accel_iqn_ils_init(fv_accelerator *a, fv_error *err)
{
    iqn_state *s = calloc(1, sizeof *s);
    if (!s)
        return fv_fail(err, FV_ERR_NOMEM, "iqn-ils: state");
    size_t n = (size_t)a->n;
    s->cap = a->n < MAX_COLUMNS ? a->n : MAX_COLUMNS;
    size_t cap = (size_t)s->cap;
    s->V = malloc(sizeof(double) * n * cap);
    s->W = malloc(sizeof(double) * n * cap);
    s->Q = malloc(sizeof(double) * n * cap);
    s->R = malloc(sizeof(double) * cap * cap);
    s->tag = malloc(sizeof(int) * cap);
    s->keep = malloc(sizeof(int) * cap);
    s->c = malloc(sizeof(double) * cap);
    s->qtr = malloc(sizeof(double) * cap);
    s->r_prev = malloc(sizeof(double) * n);
    s->sx_prev = malloc(sizeof(double) * n);
    a->state = s;
    if (!s->V || !s->W || !s->Q || !s->R || !s->tag || !s->keep || !s->c || !s->qtr
        || !s->r_prev || !s->sx_prev) {
        iqn_destroy(a);
        return fv_fail(err, FV_ERR_NOMEM, "iqn-ils: %zu columns of %zu entries", cap, n);
    }
    a->ops = &iqn_ops;
    return FV_OK;
}
