/* The one table of the C layouts the bindings mirror: sizeof and the
 * offset and size of every field of each C struct that the Python package
 * (ctypes, sdk/python/flexvlm/_lib.py) or the Fortran module (bind(C),
 * sdk/fortran/flexvlm.f90) mirrors, as JSON:
 * {"struct": {"size": N, "fields": {"name": [offset, size], ...}}, ...}.
 * The field lists are written out here from the C headers; the Python
 * test (tests/python/test_layout.py) and the Fortran one
 * (tests/fortran/compare_layout.py) check their mirrors against it. */
#include "flexvlm_client.h"
#include "flexvlm_run.h"
#include "flexvlm/mapping.h"

#include <stddef.h>
#include <stdio.h>

#define F(s, f, last) \
    printf("      \"%s\": [%zu, %zu]%s\n", #f, offsetof(s, f), sizeof(((s *)0)->f), (last) ? "" : ",")
#define S(s) printf("  \"%s\": {\"size\": %zu, \"fields\": {\n", #s, sizeof(s))
#define E(last) printf("  }}%s\n", (last) ? "" : ",")

int main(void)
{
    printf("{\n");
    S(fv_modes);
    F(fv_modes, n_modes, 0);
    F(fv_modes, n_nodes, 0);
    F(fv_modes, omega, 0);
    F(fv_modes, gen_mass, 0);
    F(fv_modes, shape, 1);
    E(0);
    S(fv_gaf);
    F(fv_gaf, n_modes, 0);
    F(fv_gaf, n_k, 0);
    F(fv_gaf, b_ref, 0);
    F(fv_gaf, mach, 0);
    F(fv_gaf, k, 0);
    F(fv_gaf, Q, 1);
    E(0);
    S(fvc_gaf_info);
    F(fvc_gaf_info, seq, 0);
    F(fvc_gaf_info, status, 0);
    F(fvc_gaf_info, from_cache, 0);
    F(fvc_gaf_info, attempts, 0);
    F(fvc_gaf_info, t_queue, 0);
    F(fvc_gaf_info, t_gaf, 0);
    F(fvc_gaf_info, t_server, 0);
    F(fvc_gaf_info, t_round_trip, 1);
    E(0);
    S(fv_error);
    F(fv_error, code, 0);
    F(fv_error, msg, 1);
    E(0);
    S(fv_results);
    F(fv_results, n_panels, 0);
    F(fv_results, n_strips, 0);
    F(fv_results, n_nodes, 0);
    F(fv_results, path, 0);
    F(fv_results, refactorised, 0);
    F(fv_results, krylov, 0);
    F(fv_results, krylov_iterations, 0);
    F(fv_results, CL, 0);
    F(fv_results, CL_alpha, 0);
    F(fv_results, CL_spanwise, 0);
    F(fv_results, CL_chordwise, 0);
    F(fv_results, CDi, 0);
    F(fv_results, CDi_CL2, 0);
    F(fv_results, CDi_tip_corrected, 0);
    F(fv_results, lift, 0);
    F(fv_results, induced_drag, 0);
    F(fv_results, nz, 0);
    F(fv_results, q, 0);
    F(fv_results, alpha_deg, 0);
    F(fv_results, mach, 0);
    F(fv_results, force, 0);
    F(fv_results, moment, 0);
    F(fv_results, gamma, 0);
    F(fv_results, strip_y, 0);
    F(fv_results, strip_chord, 0);
    F(fv_results, strip_cl, 0);
    F(fv_results, strip_cl_span, 0);
    F(fv_results, strip_cl_chord, 0);
    F(fv_results, strip_load, 0);
    F(fv_results, strip_cdi, 0);
    F(fv_results, strip_alpha_i_deg, 0);
    F(fv_results, strip_alpha_eff_deg, 0);
    F(fv_results, panel_dp, 0);
    F(fv_results, panel_dcp, 0);
    F(fv_results, panel_force, 0);
    F(fv_results, panel_point, 0);
    F(fv_results, panel_normal, 0);
    F(fv_results, node_force, 1);
    E(0);
    S(fv_run_case_info);
    F(fv_run_case_info, name, 0);
    F(fv_run_case_info, nb, 0);
    F(fv_run_case_info, npc, 0);
    F(fv_run_case_info, n_nodes, 0);
    F(fv_run_case_info, n_panels, 0);
    F(fv_run_case_info, n_strips, 0);
    F(fv_run_case_info, n_root, 0);
    F(fv_run_case_info, ea_row, 0);
    F(fv_run_case_info, nodes, 0);
    F(fv_run_case_info, root_nodes, 0);
    F(fv_run_case_info, s_ref, 0);
    F(fv_run_case_info, c_ref, 0);
    F(fv_run_case_info, b_ref, 0);
    F(fv_run_case_info, speed, 0);
    F(fv_run_case_info, density, 0);
    F(fv_run_case_info, alpha_deg, 0);
    F(fv_run_case_info, mach, 0);
    F(fv_run_case_info, has_structure, 0);
    F(fv_run_case_info, has_flutter, 0);
    F(fv_run_case_info, n_load_cases, 1);
    E(0);
    S(fvc_options);
    F(fvc_options, name, 0);
    F(fvc_options, domain_id, 0);
    F(fvc_options, connect_timeout, 0);
    F(fvc_options, protocol_version, 0);
    F(fvc_options, server, 0);
    F(fvc_options, legacy_hello, 1);
    E(0);
    S(fvc_case_info);
    F(fvc_case_info, handle, 0);
    F(fvc_case_info, name, 0);
    F(fvc_case_info, nb, 0);
    F(fvc_case_info, npc, 0);
    F(fvc_case_info, n_nodes, 0);
    F(fvc_case_info, n_panels, 0);
    F(fvc_case_info, n_root, 0);
    F(fvc_case_info, ea_row, 0);
    F(fvc_case_info, nodes, 0);
    F(fvc_case_info, connectivity, 0);
    F(fvc_case_info, root_nodes, 0);
    F(fvc_case_info, s_ref, 0);
    F(fvc_case_info, c_ref, 0);
    F(fvc_case_info, b_ref, 0);
    F(fvc_case_info, speed, 0);
    F(fvc_case_info, density, 0);
    F(fvc_case_info, alpha_deg, 0);
    F(fvc_case_info, mach, 1);
    E(0);
    S(fvc_call);
    F(fvc_call, timeout, 0);
    F(fvc_call, retries, 1);
    E(0);
    S(fvc_flow);
    F(fvc_flow, alpha_deg, 0);
    F(fvc_flow, speed, 0);
    F(fvc_flow, density, 0);
    F(fvc_flow, mach, 1);
    E(0);
    S(fvc_loads_info);
    F(fvc_loads_info, seq, 0);
    F(fvc_loads_info, status, 0);
    F(fvc_loads_info, path, 0);
    F(fvc_loads_info, refactorised, 0);
    F(fvc_loads_info, from_cache, 0);
    F(fvc_loads_info, krylov_iterations, 0);
    F(fvc_loads_info, attempts, 0);
    F(fvc_loads_info, n_geometry, 0);
    F(fvc_loads_info, n_assemble, 0);
    F(fvc_loads_info, n_factorise, 0);
    F(fvc_loads_info, n_solve, 0);
    F(fvc_loads_info, n_krylov, 0);
    F(fvc_loads_info, krylov_steps, 0);
    F(fvc_loads_info, t_queue, 0);
    F(fvc_loads_info, t_solve, 0);
    F(fvc_loads_info, t_assemble, 0);
    F(fvc_loads_info, t_factorise, 0);
    F(fvc_loads_info, t_server, 0);
    F(fvc_loads_info, t_round_trip, 1);
    E(0);
    S(fvc_iteration);
    F(fvc_iteration, case_handle, 0);
    F(fvc_iteration, case_name, 0);
    F(fvc_iteration, increment, 0);
    F(fvc_iteration, n_increments, 0);
    F(fvc_iteration, iteration, 0);
    F(fvc_iteration, residual, 0);
    F(fvc_iteration, CL, 0);
    F(fvc_iteration, CDi, 0);
    F(fvc_iteration, tip_deflection, 0);
    F(fvc_iteration, solve_time, 0);
    F(fvc_iteration, path, 0);
    F(fvc_iteration, krylov_iterations, 0);
    F(fvc_iteration, converged, 0);
    F(fvc_iteration, n_strips, 0);
    F(fvc_iteration, strip_y, 0);
    F(fvc_iteration, strip_load, 1);
    E(0);
    S(fv_mapping_options);
    F(fv_mapping_options, method, 0);
    F(fv_mapping_options, kernel, 0);
    F(fv_mapping_options, support_radius, 0);
    F(fv_mapping_options, dense_max, 0);
    F(fv_mapping_options, max_distance, 1);
    E(0);
    S(fv_mapping_info);
    F(fv_mapping_info, method, 0);
    F(fv_mapping_info, kernel, 0);
    F(fv_mapping_info, support_radius, 0);
    F(fv_mapping_info, condition, 0);
    F(fv_mapping_info, nnz, 0);
    F(fv_mapping_info, max_distance, 0);
    F(fv_mapping_info, t_build, 1);
    E(1);
    printf("}\n");
    return 0;
}
