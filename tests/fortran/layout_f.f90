! The Fortran side of the layout check: c_sizeof and the offset of every
! component of each bind(C) mirror of module flexvlm, one "name value"
! line each (compare_layout.py checks them against tests/common/abi_layout.c). An offset is the distance of c_loc(x%m) from
! c_loc(x), which is what the C compiler's offsetof means.
program layout_f
  use, intrinsic :: iso_c_binding
  use flexvlm
  implicit none
  type(fv_error), target :: e
  type(fvc_options), target :: o
  type(fvc_call), target :: cl
  type(fvc_flow), target :: fl
  type(fvc_case_info), target :: ci
  type(fvc_loads_info), target :: li
  type(fv_results), target :: r
  type(fvc_iteration), target :: it

  call size_line('fv_error', c_sizeof(e))
  call off('fv_error.code', c_loc(e), c_loc(e%code))
  call off('fv_error.msg', c_loc(e), c_loc(e%msg))

  call size_line('fvc_options', c_sizeof(o))
  call off('fvc_options.name', c_loc(o), c_loc(o%name))
  call off('fvc_options.domain_id', c_loc(o), c_loc(o%domain_id))
  call off('fvc_options.connect_timeout', c_loc(o), c_loc(o%connect_timeout))
  call off('fvc_options.protocol_version', c_loc(o), c_loc(o%protocol_version))
  call off('fvc_options.server', c_loc(o), c_loc(o%server))
  call off('fvc_options.legacy_hello', c_loc(o), c_loc(o%legacy_hello))

  call size_line('fvc_call', c_sizeof(cl))
  call off('fvc_call.timeout', c_loc(cl), c_loc(cl%timeout))
  call off('fvc_call.retries', c_loc(cl), c_loc(cl%retries))

  call size_line('fvc_flow', c_sizeof(fl))
  call off('fvc_flow.alpha_deg', c_loc(fl), c_loc(fl%alpha_deg))
  call off('fvc_flow.speed', c_loc(fl), c_loc(fl%speed))
  call off('fvc_flow.density', c_loc(fl), c_loc(fl%density))
  call off('fvc_flow.mach', c_loc(fl), c_loc(fl%mach))

  call size_line('fvc_case_info', c_sizeof(ci))
  call off('fvc_case_info.handle', c_loc(ci), c_loc(ci%handle))
  call off('fvc_case_info.name', c_loc(ci), c_loc(ci%name))
  call off('fvc_case_info.nb', c_loc(ci), c_loc(ci%nb))
  call off('fvc_case_info.npc', c_loc(ci), c_loc(ci%npc))
  call off('fvc_case_info.n_nodes', c_loc(ci), c_loc(ci%n_nodes))
  call off('fvc_case_info.n_panels', c_loc(ci), c_loc(ci%n_panels))
  call off('fvc_case_info.n_root', c_loc(ci), c_loc(ci%n_root))
  call off('fvc_case_info.ea_row', c_loc(ci), c_loc(ci%ea_row))
  call off('fvc_case_info.nodes', c_loc(ci), c_loc(ci%nodes))
  call off('fvc_case_info.connectivity', c_loc(ci), c_loc(ci%connectivity))
  call off('fvc_case_info.root_nodes', c_loc(ci), c_loc(ci%root_nodes))
  call off('fvc_case_info.s_ref', c_loc(ci), c_loc(ci%s_ref))
  call off('fvc_case_info.c_ref', c_loc(ci), c_loc(ci%c_ref))
  call off('fvc_case_info.b_ref', c_loc(ci), c_loc(ci%b_ref))
  call off('fvc_case_info.speed', c_loc(ci), c_loc(ci%speed))
  call off('fvc_case_info.density', c_loc(ci), c_loc(ci%density))
  call off('fvc_case_info.alpha_deg', c_loc(ci), c_loc(ci%alpha_deg))
  call off('fvc_case_info.mach', c_loc(ci), c_loc(ci%mach))

  call size_line('fvc_loads_info', c_sizeof(li))
  call off('fvc_loads_info.seq', c_loc(li), c_loc(li%seq))
  call off('fvc_loads_info.status', c_loc(li), c_loc(li%status))
  call off('fvc_loads_info.path', c_loc(li), c_loc(li%path))
  call off('fvc_loads_info.refactorised', c_loc(li), c_loc(li%refactorised))
  call off('fvc_loads_info.from_cache', c_loc(li), c_loc(li%from_cache))
  call off('fvc_loads_info.krylov_iterations', c_loc(li), c_loc(li%krylov_iterations))
  call off('fvc_loads_info.attempts', c_loc(li), c_loc(li%attempts))
  call off('fvc_loads_info.n_geometry', c_loc(li), c_loc(li%n_geometry))
  call off('fvc_loads_info.n_assemble', c_loc(li), c_loc(li%n_assemble))
  call off('fvc_loads_info.n_factorise', c_loc(li), c_loc(li%n_factorise))
  call off('fvc_loads_info.n_solve', c_loc(li), c_loc(li%n_solve))
  call off('fvc_loads_info.n_krylov', c_loc(li), c_loc(li%n_krylov))
  call off('fvc_loads_info.krylov_steps', c_loc(li), c_loc(li%krylov_steps))
  call off('fvc_loads_info.t_queue', c_loc(li), c_loc(li%t_queue))
  call off('fvc_loads_info.t_solve', c_loc(li), c_loc(li%t_solve))
  call off('fvc_loads_info.t_assemble', c_loc(li), c_loc(li%t_assemble))
  call off('fvc_loads_info.t_factorise', c_loc(li), c_loc(li%t_factorise))
  call off('fvc_loads_info.t_server', c_loc(li), c_loc(li%t_server))
  call off('fvc_loads_info.t_round_trip', c_loc(li), c_loc(li%t_round_trip))

  call size_line('fv_results', c_sizeof(r))
  call off('fv_results.n_panels', c_loc(r), c_loc(r%n_panels))
  call off('fv_results.n_strips', c_loc(r), c_loc(r%n_strips))
  call off('fv_results.n_nodes', c_loc(r), c_loc(r%n_nodes))
  call off('fv_results.path', c_loc(r), c_loc(r%path))
  call off('fv_results.refactorised', c_loc(r), c_loc(r%refactorised))
  call off('fv_results.krylov', c_loc(r), c_loc(r%krylov))
  call off('fv_results.krylov_iterations', c_loc(r), c_loc(r%krylov_iterations))
  call off('fv_results.CL', c_loc(r), c_loc(r%CL))
  call off('fv_results.CL_alpha', c_loc(r), c_loc(r%CL_alpha))
  call off('fv_results.CL_spanwise', c_loc(r), c_loc(r%CL_spanwise))
  call off('fv_results.CL_chordwise', c_loc(r), c_loc(r%CL_chordwise))
  call off('fv_results.CDi', c_loc(r), c_loc(r%CDi))
  call off('fv_results.CDi_CL2', c_loc(r), c_loc(r%CDi_CL2))
  call off('fv_results.CDi_tip_corrected', c_loc(r), c_loc(r%CDi_tip_corrected))
  call off('fv_results.lift', c_loc(r), c_loc(r%lift))
  call off('fv_results.induced_drag', c_loc(r), c_loc(r%induced_drag))
  call off('fv_results.nz', c_loc(r), c_loc(r%nz))
  call off('fv_results.q', c_loc(r), c_loc(r%q))
  call off('fv_results.alpha_deg', c_loc(r), c_loc(r%alpha_deg))
  call off('fv_results.mach', c_loc(r), c_loc(r%mach))
  call off('fv_results.force', c_loc(r), c_loc(r%force))
  call off('fv_results.moment', c_loc(r), c_loc(r%moment))
  call off('fv_results.gamma', c_loc(r), c_loc(r%gamma))
  call off('fv_results.strip_y', c_loc(r), c_loc(r%strip_y))
  call off('fv_results.strip_chord', c_loc(r), c_loc(r%strip_chord))
  call off('fv_results.strip_cl', c_loc(r), c_loc(r%strip_cl))
  call off('fv_results.strip_cl_span', c_loc(r), c_loc(r%strip_cl_span))
  call off('fv_results.strip_cl_chord', c_loc(r), c_loc(r%strip_cl_chord))
  call off('fv_results.strip_load', c_loc(r), c_loc(r%strip_load))
  call off('fv_results.strip_cdi', c_loc(r), c_loc(r%strip_cdi))
  call off('fv_results.strip_alpha_i_deg', c_loc(r), c_loc(r%strip_alpha_i_deg))
  call off('fv_results.strip_alpha_eff_deg', c_loc(r), c_loc(r%strip_alpha_eff_deg))
  call off('fv_results.panel_dp', c_loc(r), c_loc(r%panel_dp))
  call off('fv_results.panel_dcp', c_loc(r), c_loc(r%panel_dcp))
  call off('fv_results.panel_force', c_loc(r), c_loc(r%panel_force))
  call off('fv_results.panel_point', c_loc(r), c_loc(r%panel_point))
  call off('fv_results.panel_normal', c_loc(r), c_loc(r%panel_normal))
  call off('fv_results.node_force', c_loc(r), c_loc(r%node_force))

  call size_line('fvc_iteration', c_sizeof(it))
  call off('fvc_iteration.case_handle', c_loc(it), c_loc(it%case_handle))
  call off('fvc_iteration.case_name', c_loc(it), c_loc(it%case_name))
  call off('fvc_iteration.increment', c_loc(it), c_loc(it%increment))
  call off('fvc_iteration.n_increments', c_loc(it), c_loc(it%n_increments))
  call off('fvc_iteration.iteration', c_loc(it), c_loc(it%iteration))
  call off('fvc_iteration.residual', c_loc(it), c_loc(it%residual))
  call off('fvc_iteration.CL', c_loc(it), c_loc(it%CL))
  call off('fvc_iteration.CDi', c_loc(it), c_loc(it%CDi))
  call off('fvc_iteration.tip_deflection', c_loc(it), c_loc(it%tip_deflection))
  call off('fvc_iteration.solve_time', c_loc(it), c_loc(it%solve_time))
  call off('fvc_iteration.path', c_loc(it), c_loc(it%path))
  call off('fvc_iteration.krylov_iterations', c_loc(it), c_loc(it%krylov_iterations))
  call off('fvc_iteration.converged', c_loc(it), c_loc(it%converged))
  call off('fvc_iteration.n_strips', c_loc(it), c_loc(it%n_strips))
  call off('fvc_iteration.strip_y', c_loc(it), c_loc(it%strip_y))
  call off('fvc_iteration.strip_load', c_loc(it), c_loc(it%strip_load))

contains

  subroutine size_line(name, n)
    character(len=*), intent(in) :: name
    integer(c_size_t), intent(in) :: n
    write(*, '(a,1x,i0)') name, n
  end subroutine size_line

  subroutine off(name, base, member)
    character(len=*), intent(in) :: name
    type(c_ptr), intent(in) :: base, member
    integer(c_intptr_t) :: b, m
    b = transfer(base, b)
    m = transfer(member, m)
    write(*, '(a,1x,i0)') name, m - b
  end subroutine off

end program layout_f
