/* Lifetime of an fv_case: defaults for every optional field, deep copy and
 * release. Kept apart from the JSON reader so that tests and the server can
 * build cases in C with the same defaults the reader documents
 * (docs/CASE_FORMAT.md lists them; change both together). */
#include "flexvlm/case.h"

#include <stdlib.h>
#include <string.h>

void fv_case_init(fv_case *c)
{
    memset(c, 0, sizeof *c);
    strcpy(c->name, "case");
    c->n_chord = 0; /* required: no sensible default */
    c->root_gap = FV_ROOT_GAP_NONE;
    c->flow.beta_deg = 0.0;
    c->flow.cd0 = 0.0;
    c->flow.mach = 0.0;
    c->trim.kind = FV_TRIM_NONE;
    c->trim.alpha_max_deg = 20.0;
    c->trim.tolerance = 1e-9;
    c->trim.max_iterations = 30;
    c->solver.loads = FV_LOADS_TND6142;
    c->solver.tip_correction = 1;
    c->solver.geometry_tolerance = 0.0;
    c->solver.span_spacing = FV_SPACING_UNIFORM;

    c->structure.model = FV_STRUCT_NONE;
    c->structure.elements = 0;              /* the reader sets it to nb */
    c->structure.axis_chord_fraction = 0.5;
    c->structure.gravity = 0.0;
    c->structure.sections = NULL;

    c->coupling.increments = 1;
    c->coupling.min_iterations = 1;
    c->coupling.max_iterations = 50;
    c->coupling.tolerance = 1e-6;
    c->coupling.abs_tolerance = 1e-10;
    c->coupling.relaxation = 0.5;
    c->coupling.acceleration = FV_ACCEL_AITKEN;
    c->coupling.iqn_reuse = 0;
    c->coupling.divergence_factor = 100.0;

    c->flutter.aero = FV_FLUTTER_AERO_STRIP;
    c->flutter.method = 0;
    c->flutter.modes = 8;
}

void fv_section_defaults(fv_section *s)
{
    memset(s, 0, sizeof *s);
    s->nu = 0.3;
}

int fv_case_copy(fv_case *dst, const fv_case *src, fv_error *err)
{
    fv_case tmp = *src;
    tmp.regions = NULL;
    tmp.structure.sections = NULL;
    if (src->n_regions > 0 && src->regions) {
        tmp.regions = malloc((size_t)src->n_regions * sizeof *tmp.regions);
        if (!tmp.regions)
            return fv_fail(err, FV_ERR_NOMEM, "case copy: regions");
        memcpy(tmp.regions, src->regions, (size_t)src->n_regions * sizeof *tmp.regions);
    }
    if (src->n_regions > 0 && src->structure.sections) {
        tmp.structure.sections = malloc((size_t)src->n_regions * sizeof(fv_section));
        if (!tmp.structure.sections) {
            free(tmp.regions);
            return fv_fail(err, FV_ERR_NOMEM, "case copy: structure.sections");
        }
        memcpy(tmp.structure.sections, src->structure.sections,
               (size_t)src->n_regions * sizeof(fv_section));
    }
    *dst = tmp;
    return FV_OK;
}

void fv_case_free(fv_case *c)
{
    if (!c)
        return;
    free(c->regions);
    free(c->structure.sections);
    c->regions = NULL;
    c->structure.sections = NULL;
    c->n_regions = 0;
}
