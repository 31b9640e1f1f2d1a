/* Where the coupled run measures "the tip displacement": the elastic-axis
 * node of the tip chord when the mesh has a node row on the axis, else the
 * mean of the tip chord nodes (which equals the displacement of the chord's
 * mid point for a rigid chord motion, the usual choice without an axis). */
#include "flexvlm/coupling.h"

void fv_coupled_tip_displacement(const fv_mesh *m, const double *xyz0,
                                 const double *xyz, double tip[3])
{
    tip[0] = tip[1] = tip[2] = 0.0;
    if (!m || !xyz0 || !xyz || m->nb < 1)
        return;
    if (m->ea_row >= 0 && m->ea_row <= m->npc) {
        int k = fv_mesh_node(m, m->nb, m->ea_row);
        for (int d = 0; d < 3; d++)
            tip[d] = xyz[3 * k + d] - xyz0[3 * k + d];
        return;
    }
    for (int j = 0; j <= m->npc; j++) {
        int k = fv_mesh_node(m, m->nb, j);
        for (int d = 0; d < 3; d++)
            tip[d] += xyz[3 * k + d] - xyz0[3 * k + d];
    }
    for (int d = 0; d < 3; d++)
        tip[d] /= (double)(m->npc + 1);
}
