/* One concentrated load for the section loads: a force and a moment at a
 * point, with its spanwise place in node-line units. A structural solver
 * describes its own loads (weight, point masses, point loads) this way
 * (fv_structure_solver.section_items), the section loads sum them
 * (fv_section_stations, src/core/section_loads.c). */
#ifndef FLEXVLM_SECTION_ITEM_H
#define FLEXVLM_SECTION_ITEM_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double station;   /* where along the span: node line i is i, strip i's middle
                       * i + 0.5; it counts at every station i <= station */
    double point[3];  /* point of application (the shape the loads are on) [m] */
    double force[3];  /* body axes [N] */
    double moment[3]; /* concentrated moment, body axes [N m] (usually 0) */
} fv_section_item;

#ifdef __cplusplus
}
#endif

#endif
