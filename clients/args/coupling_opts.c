/* See coupling_opts.h. The ranges are those the case validation enforces
 * (fv_case_validate), named after the option; a relative tolerance above 1
 * would accept any iterate and is refused as a typo. The command line is a
 * boundary of its own: after the overrides the whole case is validated
 * again, since a command may have changed more than the coupling before
 * applying them (cmd_coupled sets solver.resolve) and the coupling rules
 * refer to each other (min_iterations <= max_iterations). */
#include "coupling_opts.h"

#include "flexvlm/coupling.h"

#include <math.h>

static const char *const ACCELERATIONS[] = {"constant", "aitken", "iqn-ils", NULL};

void fva_coupling_init(fva_coupling *k)
{
    k->acceleration = -1;
    k->relaxation = NAN;
    k->tolerance = NAN;
    k->increments = -1;
    k->max_iterations = -1;
}

void fva_coupling_table(fva_coupling *k, fva_option out[FVA_COUPLING_TABLE_LEN])
{
    out[0] = (fva_option){.name = "--acceleration", .kind = FVA_CHOICE, .target = &k->acceleration,
                          .choices = ACCELERATIONS, .help = "override coupling.acceleration"};
    out[1] = (fva_option){.name = "--relaxation", .kind = FVA_DOUBLE, .target = &k->relaxation, .metavar = "W",
                          .lo = 0.0, .hi = 2.0, .flags = FVA_LO_OPEN,
                          .help = "override coupling.relaxation, in (0, 2]"};
    out[2] = (fva_option){.name = "--tolerance", .kind = FVA_DOUBLE, .target = &k->tolerance, .metavar = "T",
                          .lo = 0.0, .hi = 1.0, .help = "override coupling.tolerance (relative), in [0, 1]"};
    out[3] = (fva_option){.name = "--increments", .kind = FVA_INT, .target = &k->increments, .metavar = "N",
                          .lo = 1, .hi = 100000, .help = "override coupling.increments, 1..100000"};
    out[4] = (fva_option){.name = "--max-iterations", .kind = FVA_INT, .target = &k->max_iterations,
                          .metavar = "N", .lo = 1, .hi = 100000,
                          .help = "override coupling.max_iterations, 1..100000"};
    out[5] = (fva_option){.kind = FVA_END};
}

int fva_coupling_apply(const fva_coupling *k, fv_case *c, fv_error *err)
{
    fv_coupling *cp = &c->coupling;
    if (k->acceleration >= 0)
        cp->acceleration = (fv_accel)k->acceleration;
    if (!isnan(k->relaxation))
        cp->relaxation = k->relaxation;
    if (!isnan(k->tolerance))
        cp->tolerance = k->tolerance;
    if (k->increments > 0)
        cp->increments = k->increments;
    if (k->max_iterations > 0) {
        cp->max_iterations = k->max_iterations;
        if (cp->min_iterations > cp->max_iterations)
            cp->min_iterations = cp->max_iterations;
    }
    return fv_case_validate(c, err);
}
