! The Fortran layer of module flexvlm against a real flexvlm-server (started
! by run_with_server.sh on this test's own domain): every wrapper, their
! refusals (each naming the argument), and numbers that could fail --
!  - loads on the undeformed lattice by omission and by passing the nodes
!    are bit for bit the same, and the second is served from the same
!    geometry (path "same_geometry");
!  - the node forces sum to the server's right-wing force;
!  - a flow override with the case's own alpha is the case's flow bit for
!    bit; doubling the speed keeps CL and CDi (Mach 0) and quadruples the
!    lift (dynamic pressure), to round-off;
!  - an open from JSON text and from the file give the same case.
program test_api
  use, intrinsic :: iso_c_binding
  use, intrinsic :: iso_fortran_env, only: error_unit
  use flexvlm
  implicit none
  integer :: failures = 0

  ! The checks run in a subroutine: its allocatables are freed on return
  ! (those of a main program never are, which LeakSanitizer reports).
  call run()
  if (failures > 0) then
     write(error_unit, '(i0,a)') failures, ' check(s) failed'
     stop 1
  end if
  write(*, '(a)') 'test_api: all checks passed'

contains

  subroutine run()
    type(flexvlm_client) :: client, none
    type(flexvlm_case) :: cs, cs2
    type(flexvlm_loads) :: l0, l1, l2, l3
    character(len=:), allocatable :: msg, case_path, text, pname
    real(c_double), allocatable :: x0(:, :), bad(:, :), y(:)
    integer :: rc, u, n
    character(len=4096) :: buf

    call get_command_argument(1, buf)
    case_path = trim(buf)

    ! ---- Refusals before any server ----------------------------------------
    rc = flexvlm_request_loads(none, cs, l0, msg)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'client: not connected') > 0, 'loads without a connection: ' // msg)
    rc = flexvlm_connect(client, msg, name='fortran-api', domain_id=233)
    call check(rc == FV_ERR_INVALID .and. index(msg, '233') > 0, 'domain 233 refused: ' // msg)
    call check(.not. c_associated(client%ptr), 'no handle after a refused connect')

    ! ---- Connect, open ------------------------------------------------------
    rc = flexvlm_connect(client, msg, name='fortran-api', timeout=20.0_c_double)
    if (rc /= FV_OK) then
       write(error_unit, '(a)') 'connect: ' // msg
       stop 1
    end if
    call check(len(flexvlm_server_id(client)) > 0, 'server id ' // flexvlm_server_id(client))
    rc = flexvlm_connect(client, msg)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'already connected') > 0, 'second connect: ' // msg)

    rc = flexvlm_open_case(client, cs, msg, file='/nonexistent/case.json')
    call check(rc == FV_ERR_IO .and. index(msg, '/nonexistent/case.json') > 0, 'missing file: ' // msg)
    rc = flexvlm_open_case(client, cs, msg)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'exactly one of file= and json=') > 0, 'neither file nor json: ' // msg)
    rc = flexvlm_open_case(client, cs, msg, json='{"wing": {"n_chord": 4}')
    call check(rc /= FV_OK .and. len(msg) > 0 .and. .not. cs%is_open, 'malformed JSON refused by the server (' // &
         flexvlm_code_name(rc) // '): ' // msg)

    rc = flexvlm_open_case(client, cs, msg, file=case_path, timeout=30.0_c_double, retries=1)
    if (rc /= FV_OK) then
       write(error_unit, '(a)') 'open: ' // msg
       stop 1
    end if
    rc = flexvlm_open_case(client, cs, msg, file=case_path)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'already open') > 0, 'open twice: ' // msg)
    rc = flexvlm_case_nodes(cs, x0, msg)
    call check(rc == FV_OK .and. size(x0, 1) == 3 .and. size(x0, 2) == (cs%info%nb + 1) * (cs%info%npc + 1) &
         .and. size(x0, 2) == cs%info%n_nodes, 'nodes (3, (nb + 1) (npc + 1))')
    call check(flexvlm_node_index(cs, 0, 0) == 1 .and. flexvlm_node_index(cs, cs%info%nb, cs%info%npc) == cs%info%n_nodes &
         .and. flexvlm_node_index(cs, cs%info%nb + 1, 0) == 0, 'node indices 1..n_nodes, 0 outside')
    ! Spanwise station i runs along +y at the leading edge.
    call check(x0(2, flexvlm_node_index(cs, cs%info%nb, 0)) > x0(2, flexvlm_node_index(cs, 0, 0)), 'station nb outboard of 0')

    ! Same case from JSON text.
    open(newunit=u, file=case_path, access='stream', form='unformatted', action='read')
    inquire(unit=u, size=n)
    allocate(character(len=n) :: text)
    read(u) text
    close(u)
    rc = flexvlm_open_case(client, cs2, msg, json=text)
    call check(rc == FV_OK .and. cs2%info%n_nodes == cs%info%n_nodes .and. cs2%name == cs%name .and. &
         cs2%info%handle /= cs%info%handle, 'open from JSON text: same case, its own handle')

    ! ---- Loads --------------------------------------------------------------
    rc = flexvlm_request_loads(client, cs, l0, msg, increment=0, iteration=0)
    call check(rc == FV_OK, 'undeformed loads ' // msg)
    call check(size(l0%node_force, 1) == 3 .and. size(l0%node_force, 2) == cs%info%n_nodes .and. &
         size(l0%panel_dp) == cs%info%n_panels .and. size(l0%strip_y) == cs%info%nb, 'result array sizes')
    call check(abs(sum(l0%node_force(3, :)) - l0%force(3)) <= 1e-13_c_double * abs(l0%force(3)) .and. &
         abs(sum(l0%node_force(1, :)) - l0%force(1)) <= 1e-13_c_double * abs(l0%force(3)), 'node forces sum to the force')
    call check(l0%CL > 0 .and. l0%lift > 0 .and. l0%CDi > 0, 'CL, lift, CDi positive at positive alpha')
    rc = flexvlm_request_loads(client, cs, l1, msg, nodes=x0, increment=1, iteration=1)
    call check(rc == FV_OK .and. l1%CL == l0%CL .and. all(l1%node_force == l0%node_force) .and. &
         all(l1%panel_dp == l0%panel_dp), 'explicit undeformed nodes = no nodes, bit for bit')
    pname = flexvlm_path_name(l1%path)
    call check(l1%path == FV_PATH_REUSED .and. pname == 'same_geometry', 'second solve path ' // pname)

    rc = flexvlm_request_loads(client, cs, l2, msg, nodes=x0, alpha_deg=cs%info%alpha_deg)
    call check(rc == FV_OK .and. l2%CL == l0%CL .and. l2%lift == l0%lift, 'override with the case''s alpha = the case''s flow')
    rc = flexvlm_request_loads(client, cs, l3, msg, speed=2 * cs%info%speed)
    call check(rc == FV_OK .and. cs%info%mach == 0, 'doubled speed (Mach 0)')
    call check(abs(l3%CL - l0%CL) <= 1e-12_c_double * l0%CL .and. abs(l3%CDi - l0%CDi) <= 1e-12_c_double * l0%CDi, &
         'CL and CDi independent of the speed')
    call check(abs(l3%lift - 4 * l0%lift) <= 1e-12_c_double * l3%lift .and. abs(l3%q - 4 * l0%q) <= 1e-12_c_double * l3%q, &
         'lift and q times 4 at twice the speed')

    allocate(bad(3, cs%info%n_nodes - 1))
    bad = 0
    rc = flexvlm_request_loads(client, cs, l2, msg, nodes=bad)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'nodes: shape') > 0, 'wrong node array shape: ' // msg)

    ! ---- Monitor --------------------------------------------------------------
    rc = flexvlm_publish_iteration(client, cs, msg, increment=0, iteration=0, CL=l0%CL, CDi=l0%CDi, &
         tip_deflection=0.0_c_double, strip_y=l0%strip_y, strip_load=l0%strip_load)
    call check(rc == FV_OK, 'publish ' // msg)
    y = l0%strip_y
    rc = flexvlm_publish_iteration(client, cs, msg, increment=0, iteration=1, CL=l0%CL, CDi=l0%CDi, &
         tip_deflection=0.0_c_double, strip_y=y)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'strip_y, strip_load') > 0, 'strip_y without strip_load: ' // msg)
    rc = flexvlm_publish_iteration(client, cs, msg, increment=0, iteration=1, CL=l0%CL, CDi=l0%CDi, &
         tip_deflection=0.0_c_double, path=99)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'iteration.path') > 0, 'path 99 refused by the C library: ' // msg)

    ! ---- Close, disconnect -----------------------------------------------------
    rc = flexvlm_close_case(client, cs2, msg)
    call check(rc == FV_OK .and. .not. cs2%is_open .and. .not. c_associated(cs2%info%nodes), 'close the JSON-text case')
    rc = flexvlm_close_case(client, cs, msg)
    call check(rc == FV_OK, 'close ' // msg)
    rc = flexvlm_close_case(client, cs, msg)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'not open') > 0, 'close twice: ' // msg)
    rc = flexvlm_request_loads(client, cs, l2, msg)
    call check(rc == FV_ERR_INVALID .and. index(msg, 'case: not open') > 0, 'loads on a closed case: ' // msg)
    call check(flexvlm_code_name(int(FV_ERR_IO)) == 'i/o error', 'code name ' // flexvlm_code_name(int(FV_ERR_IO)))
    call flexvlm_disconnect(client)
    call check(.not. c_associated(client%ptr), 'disconnected')
    call flexvlm_disconnect(client)
  end subroutine run

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (ok) then
       write(*, '(a)') 'ok   ' // what
    else
       write(*, '(a)') 'FAIL ' // what
       failures = failures + 1
    end if
  end subroutine check

end program test_api
