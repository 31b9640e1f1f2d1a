! fv_cantilever: a structural client of flexvlm-server written in Fortran,
! against the installed module flexvlm (sdk/fortran) and libflexvlm-client.
!
! Its structure is its own: a linear cantilever along the case's elastic
! axis (the lattice's elastic-axis node row, else mid-chord), one element
! per aerodynamic strip, clamped at the root station. Each node carries
! the bending deflection w (along z), its slope phi = dw/dy and the twist
! theta about the spanwise axis (nose up positive); the elements are
! Euler-Bernoulli bending (cubic Hermite, EI) and Saint-Venant torsion
! (linear, GJ) along the span coordinate y, assembled into a dense
! stiffness matrix and solved by Gaussian elimination with partial pivoting.
!
! Aerodynamic node (station i, chordwise row j) follows beam node i rigidly
! with small rotations: dz = w_i + phi_i (y - y_i) - theta_i (x - x_ea),
! dx = theta_i (z - z_ea). The beam loads are the adjoint of that map (the
! node forces' z sum, moment about x and torque about the axis), so the
! work of the aerodynamic forces on the node motion is the work of the beam
! loads on the beam motion and the total force is carried over exactly.
!
! The coupling is an under-relaxed fixed point: loads on the current shape,
! beam solution under them, relative change of the beam state as the
! residual, u <- u + omega (u_beam - u), until the residual is below tol.
! Every iteration is published to the live monitors.
!
! Output (stdout, and --out FILE): "key value" lines, then one "station"
! line per beam node: s Fz M_phi T_theta w phi theta, with the final loads
! (those on the converged shape) and the beam state solved under them.
! applied_Fz is the z force on the beam, clamp_Fz the part of the node
! forces on the root station (carried by the clamp); their sum is the
! server's force_z.
program fv_cantilever
  use, intrinsic :: iso_c_binding, only: c_double
  use, intrinsic :: iso_fortran_env, only: error_unit, output_unit
  use flexvlm
  implicit none
  integer, parameter :: dp = c_double
  character(len=:), allocatable :: case_path, out_path, msg, name
  character(len=:), allocatable :: a, v   ! parse_args' current option and value (freed by release)
  real(dp) :: EI = 1.0_dp, GJ = 1.0_dp, omega = 0.8_dp, tol = 1.0e-10_dp
  integer :: max_iter = 100
  type(flexvlm_client) :: client
  type(flexvlm_case) :: cs
  type(flexvlm_loads) :: loads
  real(dp), allocatable :: x0(:, :), x(:, :), ea(:, :), K(:, :), f(:), u(:), us(:)
  real(dp) :: CL_rigid, res, tip_w
  integer :: rc, nb, n, it, iterations, u_out
  logical :: converged

  call parse_args()

  rc = flexvlm_connect(client, msg, name=name)
  if (rc /= FV_OK) call die('connect: ' // msg, 1)
  rc = flexvlm_open_case(client, cs, msg, file=case_path)
  if (rc /= FV_OK) call fail_run('open ' // case_path // ': ' // msg)
  rc = flexvlm_case_nodes(cs, x0, msg)
  if (rc /= FV_OK) call fail_run(msg)
  write(error_unit, '(a,a,a,a,a,i0,a,i0,a)') 'fv_cantilever: case ', cs%name, ' on server ', &
       flexvlm_server_id(client), ' (', cs%info%nb, ' x ', cs%info%npc, ' panels)'

  nb = cs%info%nb
  n = 3 * nb
  call elastic_axis(cs, x0, ea)
  call assemble(ea, EI, GJ, K)

  ! Rigid solve (increment 0): the undeformed lattice.
  rc = flexvlm_request_loads(client, cs, loads, msg, increment=0, iteration=0)
  if (rc /= FV_OK) call fail_run('rigid loads: ' // msg)
  CL_rigid = loads%CL
  rc = flexvlm_publish_iteration(client, cs, msg, increment=0, iteration=0, CL=loads%CL, CDi=loads%CDi, &
       tip_deflection=0.0_dp, n_increments=1, path=loads%path, converged=.true., &
       strip_y=loads%strip_y, strip_load=loads%strip_load)
  if (rc /= FV_OK) call fail_run('publish: ' // msg)

  allocate(u(n), us(n), f(n))
  u = 0
  converged = .false.
  iterations = 0
  do it = 1, max_iter
     call beam_loads(cs, x0, ea, loads%node_force, f)
     us = f
     call gauss_solve(K, us, rc)
     if (rc /= 0) call fail_run('beam stiffness matrix: singular (EI, GJ > 0 and at least one element needed)')
     res = norm2(us - u) / max(norm2(us), tiny(1.0_dp))
     iterations = it
     converged = res < tol
     tip_w = us(n - 2)
     rc = flexvlm_publish_iteration(client, cs, msg, increment=1, iteration=it, CL=loads%CL, CDi=loads%CDi, &
          tip_deflection=tip_w, n_increments=1, residual=res, path=loads%path, &
          krylov_iterations=loads%krylov_iterations, solve_time=loads%t_round_trip, converged=converged, &
          strip_y=loads%strip_y, strip_load=loads%strip_load)
     if (rc /= FV_OK) call fail_run('publish: ' // msg)
     write(error_unit, '(a,i3,a,es10.3,a,f10.7,a,es12.5)') 'iteration ', it, '  residual ', res, &
          '  CL ', loads%CL, '  tip w ', tip_w
     if (converged) exit
     u = u + omega * (us - u)
     call deform(cs, x0, ea, u, x)
     rc = flexvlm_request_loads(client, cs, loads, msg, nodes=x, increment=1, iteration=it)
     if (rc /= FV_OK) call fail_run('loads: ' // msg)
  end do

  call report(output_unit)
  if (allocated(out_path)) then
     open(newunit=u_out, file=out_path, status='replace', action='write', iostat=rc)
     if (rc /= 0) call fail_run('--out: cannot write ' // out_path)
     call report(u_out)
     close(u_out)
  end if

  rc = flexvlm_close_case(client, cs, msg)
  if (rc /= FV_OK) call die('close: ' // msg, 1)
  call flexvlm_disconnect(client)
  call release()
  if (.not. converged) call die('not converged in --max-iter iterations', 1)

contains

  ! A main program's allocatables are never freed by the language (they
  ! live as long as the program): free them, so that a leak checker sees
  ! only real leaks.
  ! Also before a stop, whose exit may check for leaks while the program's
  ! variables live only in registers.
  subroutine release()
    if (allocated(case_path)) deallocate(case_path)
    if (allocated(a)) deallocate(a)
    if (allocated(v)) deallocate(v)
    if (allocated(out_path)) deallocate(out_path)
    if (allocated(name)) deallocate(name)
    if (allocated(msg)) deallocate(msg)
    if (allocated(x0)) deallocate(x0)
    if (allocated(x)) deallocate(x)
    if (allocated(ea)) deallocate(ea)
    if (allocated(K)) deallocate(K)
    if (allocated(f)) deallocate(f)
    if (allocated(u)) deallocate(u)
    if (allocated(us)) deallocate(us)
    loads = flexvlm_loads()
    if (.not. cs%is_open) cs = flexvlm_case()
  end subroutine release

  subroutine usage(unit)
    integer, intent(in) :: unit
    write(unit, '(a)') 'usage: fv_cantilever CASE.json [--EI X] [--GJ X] [--omega W] [--tol T]'
    write(unit, '(a)') '                     [--max-iter N] [--name NAME] [--out FILE]'
    write(unit, '(a)') 'Couples a linear cantilever (EI [N m^2], GJ [N m^2]; default 1 and 1) to a'
    write(unit, '(a)') 'flexvlm-server: under-relaxed fixed point (omega, default 0.8) until the'
    write(unit, '(a)') 'relative change of the beam state is below tol (default 1e-10).'
    write(unit, '(a)') 'DDS: CYCLONEDDS_URI selects the configuration, FLEXVLM_DOMAIN_ID the domain.'
    write(unit, '(a)') 'Exit status: 0 converged, 1 the run failed, 2 bad usage or bad input.'
  end subroutine usage

  subroutine die(text, code)
    character(len=*), intent(in) :: text
    integer, intent(in) :: code
    write(error_unit, '(a)') 'fv_cantilever: ' // text
    call release()
    if (code == 2) stop 2
    stop 1
  end subroutine die

  ! Leaves the server clean (case closed, client gone) before failing.
  subroutine fail_run(text)
    character(len=*), intent(in) :: text
    character(len=:), allocatable :: m2
    integer :: r2
    if (cs%is_open) r2 = flexvlm_close_case(client, cs, m2)
    call flexvlm_disconnect(client)
    call die(text, 1)
  end subroutine fail_run

  function arg(k) result(s)
    integer, intent(in) :: k
    character(len=:), allocatable :: s
    integer :: l
    call get_command_argument(k, length=l)
    allocate(character(len=l) :: s)
    call get_command_argument(k, s)
  end function arg

  function number(opt, text) result(v)
    character(len=*), intent(in) :: opt, text
    real(dp) :: v
    integer :: ios
    read(text, *, iostat=ios) v
    if (ios /= 0 .or. verify(text, '0123456789+-.eEdD') /= 0) call die(opt // ': ''' // text // ''' is not a number', 2)
    if (.not. (v > 0)) call die(opt // ': ''' // text // ''' must be > 0', 2)
  end function number

  subroutine parse_args()
    integer :: k, nargs, ios
    logical :: exists
    name = 'fortran-cantilever'
    nargs = command_argument_count()
    k = 1
    do while (k <= nargs)
       a = arg(k)
       if (a == '--help') then
          call usage(output_unit)
          call release()
          stop
       end if
       if (a(1:min(2, len(a))) == '--') then
          if (k == nargs) call die(a // ': missing value', 2)
          select case (a)
          case ('--EI')
             EI = number('--EI', arg(k + 1))
          case ('--GJ')
             GJ = number('--GJ', arg(k + 1))
          case ('--omega')
             omega = number('--omega', arg(k + 1))
             if (omega > 1) call die('--omega: must be in (0, 1]', 2)
          case ('--tol')
             tol = number('--tol', arg(k + 1))
          case ('--max-iter')
             v = arg(k + 1)
             read(v, *, iostat=ios) max_iter
             if (ios /= 0 .or. verify(v, '0123456789') /= 0 .or. max_iter < 1) &
                  call die('--max-iter: ''' // v // ''' is not a positive integer', 2)
          case ('--name')
             name = arg(k + 1)
          case ('--out')
             out_path = arg(k + 1)
          case default
             call die(a // ': unknown option (--help lists them)', 2)
          end select
          k = k + 2
       else
          if (allocated(case_path)) call die(a // ': only one case file', 2)
          case_path = a
          k = k + 1
       end if
    end do
    if (.not. allocated(case_path)) then
       call usage(error_unit)
       call die('CASE.json: missing', 2)
    end if
    ! Bad input is refused before any DDS traffic.
    inquire(file=case_path, exist=exists)
    if (.not. exists) call die('CASE.json: ''' // case_path // ''' does not exist', 2)
  end subroutine parse_args

  ! Point of the elastic axis at each station i = 0..nb: the lattice node of
  ! the elastic-axis row, or the mid-chord point when the case has none.
  subroutine elastic_axis(cs, x0, ea)
    type(flexvlm_case), intent(in) :: cs
    real(dp), intent(in) :: x0(:, :)
    real(dp), allocatable, intent(out) :: ea(:, :)
    integer :: i
    allocate(ea(3, 0:cs%info%nb))
    do i = 0, cs%info%nb
       if (cs%info%ea_row >= 0 .and. cs%info%ea_row <= cs%info%npc) then
          ea(:, i) = x0(:, flexvlm_node_index(cs, i, cs%info%ea_row))
       else
          ea(:, i) = 0.5_dp * (x0(:, flexvlm_node_index(cs, i, 0)) + x0(:, flexvlm_node_index(cs, i, cs%info%npc)))
       end if
    end do
  end subroutine elastic_axis

  ! Stiffness of the clamped beam: DOFs (w, phi, theta) of nodes 1..nb at
  ! rows 3(i-1)+1..3(i-1)+3; node 0 (the root station) is clamped.
  subroutine assemble(ea, EI, GJ, K)
    real(dp), intent(in) :: ea(:, 0:), EI, GJ
    real(dp), allocatable, intent(out) :: K(:, :)
    real(dp) :: h, kb(4, 4), kt(2, 2)
    integer :: e, nbe, a, b, dofb(4), doft(2)
    nbe = ubound(ea, 2)
    allocate(K(3 * nbe, 3 * nbe))
    K = 0
    do e = 1, nbe
       h = ea(2, e) - ea(2, e - 1)
       if (.not. (h > 0)) call fail_run('elastic axis: stations not increasing in y')
       kb = EI / h**3 * reshape([12.0_dp, 6 * h, -12.0_dp, 6 * h, &
            6 * h, 4 * h * h, -6 * h, 2 * h * h, &
            -12.0_dp, -6 * h, 12.0_dp, -6 * h, &
            6 * h, 2 * h * h, -6 * h, 4 * h * h], [4, 4])
       kt = GJ / h * reshape([1.0_dp, -1.0_dp, -1.0_dp, 1.0_dp], [2, 2])
       ! Global rows of the element's DOFs; 0 = clamped.
       dofb = [dof(e - 1, 1), dof(e - 1, 2), dof(e, 1), dof(e, 2)]
       doft = [dof(e - 1, 3), dof(e, 3)]
       do a = 1, 4
          do b = 1, 4
             if (dofb(a) > 0 .and. dofb(b) > 0) K(dofb(a), dofb(b)) = K(dofb(a), dofb(b)) + kb(a, b)
          end do
       end do
       do a = 1, 2
          do b = 1, 2
             if (doft(a) > 0 .and. doft(b) > 0) K(doft(a), doft(b)) = K(doft(a), doft(b)) + kt(a, b)
          end do
       end do
    end do
  end subroutine assemble

  pure integer function dof(node, comp)
    integer, intent(in) :: node, comp
    if (node == 0) then
       dof = 0
    else
       dof = 3 * (node - 1) + comp
    end if
  end function dof

  ! Beam loads from the aerodynamic node forces (3, n_nodes): the adjoint
  ! of the node motion of deform().
  subroutine beam_loads(cs, x0, ea, nf, f)
    type(flexvlm_case), intent(in) :: cs
    real(dp), intent(in) :: x0(:, :), ea(:, 0:), nf(:, :)
    real(dp), intent(out) :: f(:)
    integer :: i, j, k
    f = 0
    do i = 1, cs%info%nb
       do j = 0, cs%info%npc
          k = flexvlm_node_index(cs, i, j)
          f(dof(i, 1)) = f(dof(i, 1)) + nf(3, k)
          f(dof(i, 2)) = f(dof(i, 2)) + nf(3, k) * (x0(2, k) - ea(2, i))
          f(dof(i, 3)) = f(dof(i, 3)) + nf(1, k) * (x0(3, k) - ea(3, i)) - nf(3, k) * (x0(1, k) - ea(1, i))
       end do
    end do
  end subroutine beam_loads

  ! The z force on the root station's nodes: taken by the clamp, not the beam.
  function clamp_fz(cs, nf) result(fz)
    type(flexvlm_case), intent(in) :: cs
    real(dp), intent(in) :: nf(:, :)
    real(dp) :: fz
    integer :: j
    fz = 0
    do j = 0, cs%info%npc
       fz = fz + nf(3, flexvlm_node_index(cs, 0, j))
    end do
  end function clamp_fz

  ! The deformed lattice for beam state u (root station fixed).
  subroutine deform(cs, x0, ea, u, x)
    type(flexvlm_case), intent(in) :: cs
    real(dp), intent(in) :: x0(:, :), ea(:, 0:), u(:)
    real(dp), allocatable, intent(inout) :: x(:, :)
    integer :: i, j, k
    real(dp) :: w, phi, th
    x = x0
    do i = 1, cs%info%nb
       w = u(dof(i, 1))
       phi = u(dof(i, 2))
       th = u(dof(i, 3))
       do j = 0, cs%info%npc
          k = flexvlm_node_index(cs, i, j)
          x(1, k) = x0(1, k) + th * (x0(3, k) - ea(3, i))
          x(3, k) = x0(3, k) + w + phi * (x0(2, k) - ea(2, i)) - th * (x0(1, k) - ea(1, i))
       end do
    end do
  end subroutine deform

  ! Solves A z = b in place (b <- z) by Gaussian elimination with partial
  ! pivoting on a copy of A; info 1 when a pivot vanishes.
  subroutine gauss_solve(A, b, info)
    real(dp), intent(in) :: A(:, :)
    real(dp), intent(inout) :: b(:)
    integer, intent(out) :: info
    real(dp), allocatable :: M(:, :)
    real(dp) :: t, row(size(A, 2))
    integer :: nn, c, p, r
    nn = size(b)
    allocate(M(size(A, 1), size(A, 2)))
    M = A
    info = 0
    do c = 1, nn
       p = c - 1 + maxloc(abs(M(c:, c)), 1)
       if (.not. (abs(M(p, c)) > 0)) then
          info = 1
          return
       end if
       if (p /= c) then
          row = M(c, :)
          M(c, :) = M(p, :)
          M(p, :) = row
          t = b(c)
          b(c) = b(p)
          b(p) = t
       end if
       do r = c + 1, nn
          t = M(r, c) / M(c, c)
          M(r, c:) = M(r, c:) - t * M(c, c:)
          b(r) = b(r) - t * b(c)
       end do
    end do
    do c = nn, 1, -1
       b(c) = (b(c) - dot_product(M(c, c + 1:), b(c + 1:))) / M(c, c)
    end do
  end subroutine gauss_solve

  subroutine report(unit)
    integer, intent(in) :: unit
    integer :: i
    character(len=*), parameter :: g = '(a,1x,es25.17e3)'
    write(unit, '(a,1x,a)') 'case', cs%name
    write(unit, '(a,1x,i0)') 'converged', merge(1, 0, converged)
    write(unit, '(a,1x,i0)') 'iterations', iterations
    write(unit, g) 'residual', res
    write(unit, g) 'EI', EI
    write(unit, g) 'GJ', GJ
    write(unit, g) 'omega', omega
    write(unit, g) 'CL_rigid', CL_rigid
    write(unit, g) 'CL', loads%CL
    write(unit, g) 'CDi', loads%CDi
    write(unit, g) 'lift', loads%lift
    write(unit, g) 'alpha_deg', loads%alpha_deg
    write(unit, g) 'force_x', loads%force(1)
    write(unit, g) 'force_y', loads%force(2)
    write(unit, g) 'force_z', loads%force(3)
    write(unit, g) 'node_force_z', sum(loads%node_force(3, :))
    write(unit, g) 'applied_Fz', sum(f(1::3))
    write(unit, g) 'clamp_Fz', clamp_fz(cs, loads%node_force)
    write(unit, g) 'tip_w', us(n - 2)
    write(unit, g) 'tip_theta', us(n)
    write(unit, '(a,1x,i0)') 'stations', nb
    do i = 1, nb
       write(unit, '(a,7(1x,es25.17e3))') 'station', ea(2, i) - ea(2, 0), f(dof(i, 1)), f(dof(i, 2)), &
            f(dof(i, 3)), us(dof(i, 1)), us(dof(i, 2)), us(dof(i, 3))
    end do
  end subroutine report

end program fv_cantilever
