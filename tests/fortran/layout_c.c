/* The C side of the Fortran layout check: sizeof and the offset of every
 * member of each struct module flexvlm mirrors (sdk/fortran/flexvlm.f90),
 * one "name value" line each, in the order layout_f.f90 prints them. The
 * test compares the two outputs line by line. */
#include <stddef.h>
#include <stdio.h>

#include "flexvlm/error.h"
#include "flexvlm/results.h"
#include "flexvlm_client.h"

#define SIZE(T) printf("%s %zu\n", #T, sizeof(T))
#define OFF(T, m) printf("%s.%s %zu\n", #T, #m, offsetof(T, m))

int main(void)
{
    SIZE(fv_error);
    OFF(fv_error, code); OFF(fv_error, msg);

    SIZE(fvc_options);
    OFF(fvc_options, name); OFF(fvc_options, domain_id); OFF(fvc_options, connect_timeout);
    OFF(fvc_options, protocol_version); OFF(fvc_options, server); OFF(fvc_options, legacy_hello);

    SIZE(fvc_call);
    OFF(fvc_call, timeout); OFF(fvc_call, retries);

    SIZE(fvc_flow);
    OFF(fvc_flow, alpha_deg); OFF(fvc_flow, speed); OFF(fvc_flow, density); OFF(fvc_flow, mach);

    SIZE(fvc_case_info);
    OFF(fvc_case_info, handle); OFF(fvc_case_info, name); OFF(fvc_case_info, nb); OFF(fvc_case_info, npc);
    OFF(fvc_case_info, n_nodes); OFF(fvc_case_info, n_panels); OFF(fvc_case_info, n_root);
    OFF(fvc_case_info, ea_row); OFF(fvc_case_info, nodes); OFF(fvc_case_info, connectivity);
    OFF(fvc_case_info, root_nodes); OFF(fvc_case_info, s_ref); OFF(fvc_case_info, c_ref);
    OFF(fvc_case_info, b_ref); OFF(fvc_case_info, speed); OFF(fvc_case_info, density);
    OFF(fvc_case_info, alpha_deg); OFF(fvc_case_info, mach);

    SIZE(fvc_loads_info);
    OFF(fvc_loads_info, seq); OFF(fvc_loads_info, status); OFF(fvc_loads_info, path);
    OFF(fvc_loads_info, refactorised); OFF(fvc_loads_info, from_cache); OFF(fvc_loads_info, krylov_iterations);
    OFF(fvc_loads_info, attempts); OFF(fvc_loads_info, n_geometry); OFF(fvc_loads_info, n_assemble);
    OFF(fvc_loads_info, n_factorise); OFF(fvc_loads_info, n_solve); OFF(fvc_loads_info, n_krylov);
    OFF(fvc_loads_info, krylov_steps); OFF(fvc_loads_info, t_queue); OFF(fvc_loads_info, t_solve);
    OFF(fvc_loads_info, t_assemble); OFF(fvc_loads_info, t_factorise); OFF(fvc_loads_info, t_server);
    OFF(fvc_loads_info, t_round_trip);

    SIZE(fv_results);
    OFF(fv_results, n_panels); OFF(fv_results, n_strips); OFF(fv_results, n_nodes); OFF(fv_results, path);
    OFF(fv_results, refactorised); OFF(fv_results, krylov); OFF(fv_results, krylov_iterations);
    OFF(fv_results, CL); OFF(fv_results, CL_alpha); OFF(fv_results, CL_spanwise); OFF(fv_results, CL_chordwise);
    OFF(fv_results, CDi); OFF(fv_results, CDi_CL2); OFF(fv_results, CDi_tip_corrected); OFF(fv_results, lift);
    OFF(fv_results, induced_drag); OFF(fv_results, nz); OFF(fv_results, q); OFF(fv_results, alpha_deg);
    OFF(fv_results, mach); OFF(fv_results, force); OFF(fv_results, moment); OFF(fv_results, gamma);
    OFF(fv_results, strip_y); OFF(fv_results, strip_chord); OFF(fv_results, strip_cl);
    OFF(fv_results, strip_cl_span); OFF(fv_results, strip_cl_chord); OFF(fv_results, strip_load);
    OFF(fv_results, strip_cdi); OFF(fv_results, strip_alpha_i_deg); OFF(fv_results, strip_alpha_eff_deg);
    OFF(fv_results, panel_dp); OFF(fv_results, panel_dcp); OFF(fv_results, panel_force);
    OFF(fv_results, panel_point); OFF(fv_results, panel_normal); OFF(fv_results, node_force);

    SIZE(fvc_iteration);
    OFF(fvc_iteration, case_handle); OFF(fvc_iteration, case_name); OFF(fvc_iteration, increment);
    OFF(fvc_iteration, n_increments); OFF(fvc_iteration, iteration); OFF(fvc_iteration, residual);
    OFF(fvc_iteration, CL); OFF(fvc_iteration, CDi); OFF(fvc_iteration, tip_deflection);
    OFF(fvc_iteration, solve_time); OFF(fvc_iteration, path); OFF(fvc_iteration, krylov_iterations);
    OFF(fvc_iteration, converged); OFF(fvc_iteration, n_strips); OFF(fvc_iteration, strip_y);
    OFF(fvc_iteration, strip_load);
    return 0;
}
