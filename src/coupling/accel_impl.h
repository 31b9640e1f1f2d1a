/* Private to src/coupling: the dispatch table behind fv_accelerator. Each
 * method lives in its own accel_*.c and fills one of these; accel.c only
 * routes calls, so adding a method touches no other method's code. */
#ifndef FLEXVLM_ACCEL_IMPL_H
#define FLEXVLM_ACCEL_IMPL_H

#include "flexvlm/coupling.h"

typedef struct {
    void (*new_increment)(fv_accelerator *a);
    int (*update)(fv_accelerator *a, const double *x, const double *sx,
                  double *x_next, fv_error *err);
    void (*destroy)(fv_accelerator *a);
} fv_accel_ops;

struct fv_accelerator {
    const fv_accel_ops *ops;
    int n;
    double relaxation;   /* configured factor (constant, first step of Aitken/IQN) */
    double omega;        /* factor of the last update, 0 if not a relaxation */
    int iqn_reuse;
    void *state;         /* owned by the method */
};

int fv_accel_constant_init(fv_accelerator *a, fv_error *err);
int fv_accel_aitken_init(fv_accelerator *a, fv_error *err);
int fv_accel_iqn_ils_init(fv_accelerator *a, fv_error *err);

/* Small dense helpers shared by the methods. */
double fv_accel_dot(int n, const double *a, const double *b);

#endif
