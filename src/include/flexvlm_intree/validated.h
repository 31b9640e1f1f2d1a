/* Entry points for in-tree callers that hold a case which has just passed
 * fv_case_validate: the server's OpenCase (after fv_case_parse_json) and the
 * programs that load a case file. The public fv_mesh_build and
 * fv_solver_create validate their argument because an SDK user may hand
 * them a case built in code; a caller that has validated already calls
 * these, so that one case is validated once per boundary it crosses. This
 * header is not installed (only src/include/flexvlm/ is): the precondition
 * is a promise between files of this tree, not an API. */
#ifndef FLEXVLM_INTREE_VALIDATED_H
#define FLEXVLM_INTREE_VALIDATED_H

#include "flexvlm/case.h"
#include "flexvlm/mesh.h"
#include "flexvlm/solver.h"

/* fv_mesh_build without the validation. Precondition: c has passed
 * fv_case_validate and is unchanged since; then only memory can fail. */
int fv_mesh_build_validated(const fv_case *c, fv_mesh *out, fv_error *err);
/* fv_solver_create without the validation of c (m is still checked against
 * itself). Precondition: c has passed fv_case_validate and is unchanged
 * since, and m was built from it. */
int fv_solver_create_validated(const fv_case *c, const fv_mesh *m, fv_solver **out, fv_error *err);

#endif
