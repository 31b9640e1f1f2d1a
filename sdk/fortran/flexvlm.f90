! flexvlm: the Fortran 2008 binding of the flexvlm client library
! (libflexvlm-client.so.0, clients/common/flexvlm_client.h).
!
! Two layers, both in this one module:
!
!  1. The C API itself: bind(C) derived types that mirror the C structs
!     field for field (fv_error, fvc_options, fvc_call, fvc_flow,
!     fvc_case_info, fvc_loads_info, fv_results, fvc_iteration) and bind(C)
!     interfaces to the C functions, so nothing but Fortran sits between a
!     Fortran program and the C library. Their layout is checked against the
!     C compiler's by tests/fortran (sizeof and every offsetof).
!
!  2. Fortran-friendly wrappers (flexvlm_connect, flexvlm_open_case,
!     flexvlm_case_nodes, flexvlm_request_loads, flexvlm_publish_iteration,
!     flexvlm_close_case, flexvlm_disconnect): allocatable arrays in and out,
!     optional arguments for everything that has a default, an integer
!     return code (FV_OK or an fv_code) and the C library's message as a
!     character(len=:), allocatable errmsg.
!
! Node arrays are (3, n): Fortran is column-major, so nodes(:, k) -- the x,
! y, z of node k -- is contiguous and the whole array has the memory layout
! of the C library's "3 n doubles, xyz per node". The wrappers hand such
! arrays to C without a copy or a transpose.
!
! Node indices are 1-based in Fortran: node (i, j) of the lattice (spanwise
! station i = 0..nb, chordwise row j = 0..npc) is flexvlm_node_index(cs, i, j)
! = 1 + i + j (nb + 1), the C library's 0-based index plus one.
module flexvlm
  use, intrinsic :: iso_c_binding
  implicit none
  private

  ! ---- Codes (flexvlm/error.h, flexvlm/results.h) -----------------------
  integer(c_int), parameter, public :: FV_OK = 0, FV_ERR_INVALID = 1, FV_ERR_NOMEM = 2, &
       FV_ERR_GEOMETRY = 3, FV_ERR_SINGULAR = 4, FV_ERR_IO = 5, FV_ERR_PARSE = 6, &
       FV_ERR_CONVERGENCE = 7, FV_ERR_LIMIT = 8, FV_ERR_EXTERNAL = 9
  integer, parameter, public :: FV_ERROR_MSG_LEN = 512
  integer(c_int), parameter, public :: FV_PATH_REUSED = 0, FV_PATH_FLOW_ONLY = 1, &
       FV_PATH_REFACTORISED = 2, FV_PATH_KRYLOV = 3, FV_PATH_KRYLOV_REFACTORISED = 4

  ! ---- Mirrors of the C structs ------------------------------------------
  ! C unsigned and enum members are c_int (same size and alignment on every
  ! ABI gcc supports); uint64_t is c_int64_t (same bits, Fortran has no
  ! unsigned integers); pointers are c_ptr.

  type, bind(C), public :: fv_error
     integer(c_int) :: code = 0
     character(kind=c_char) :: msg(FV_ERROR_MSG_LEN) = c_null_char
  end type fv_error

  type, bind(C), public :: fvc_options
     type(c_ptr) :: name = c_null_ptr             ! const char *
     integer(c_int) :: domain_id = -1
     real(c_double) :: connect_timeout = 10
     integer(c_int) :: protocol_version = 0       ! unsigned
     type(c_ptr) :: server = c_null_ptr           ! const char *
     integer(c_int) :: legacy_hello = 0
  end type fvc_options

  type, bind(C), public :: fvc_call
     real(c_double) :: timeout = 30
     integer(c_int) :: retries = 2
  end type fvc_call

  type, bind(C), public :: fvc_flow
     real(c_double) :: alpha_deg = 0, speed = 0, density = 0, mach = 0
  end type fvc_flow

  type, bind(C), public :: fvc_case_info
     integer(c_int64_t) :: handle = 0             ! uint64_t
     character(kind=c_char) :: name(128) = c_null_char
     integer(c_int) :: nb = 0, npc = 0, n_nodes = 0, n_panels = 0, n_root = 0, ea_row = -1
     type(c_ptr) :: nodes = c_null_ptr            ! double[3 n_nodes], owned by C
     type(c_ptr) :: connectivity = c_null_ptr     ! int[4 n_panels]
     type(c_ptr) :: root_nodes = c_null_ptr       ! int[n_root]
     real(c_double) :: s_ref = 0, c_ref = 0, b_ref = 0
     real(c_double) :: speed = 0, density = 0, alpha_deg = 0, mach = 0
  end type fvc_case_info

  type, bind(C), public :: fvc_loads_info
     integer(c_int64_t) :: seq = 0
     integer(c_int) :: status = 0
     integer(c_int) :: path = 0                   ! fv_solve_path
     integer(c_int) :: refactorised = 0, from_cache = 0
     integer(c_int) :: krylov_iterations = 0
     integer(c_int) :: attempts = 0
     integer(c_long) :: n_geometry = 0, n_assemble = 0, n_factorise = 0, n_solve = 0
     integer(c_long) :: n_krylov = 0, krylov_steps = 0
     real(c_double) :: t_queue = 0, t_solve = 0, t_assemble = 0, t_factorise = 0, t_server = 0
     real(c_double) :: t_round_trip = 0
  end type fvc_loads_info

  ! Zero-initialised as the C library wants it (it then allocates the
  ! arrays to the reply's sizes; fv_results_free releases them).
  type, bind(C), public :: fv_results
     integer(c_int) :: n_panels = 0, n_strips = 0, n_nodes = 0
     integer(c_int) :: path = 0                   ! fv_solve_path
     integer(c_int) :: refactorised = 0, krylov = 0, krylov_iterations = 0
     real(c_double) :: CL = 0, CL_alpha = 0, CL_spanwise = 0, CL_chordwise = 0
     real(c_double) :: CDi = 0, CDi_CL2 = 0, CDi_tip_corrected = 0
     real(c_double) :: lift = 0, induced_drag = 0, nz = 0, q = 0, alpha_deg = 0, mach = 0
     real(c_double) :: force(3) = 0, moment(3) = 0
     type(c_ptr) :: gamma = c_null_ptr
     type(c_ptr) :: strip_y = c_null_ptr, strip_chord = c_null_ptr, strip_cl = c_null_ptr
     type(c_ptr) :: strip_cl_span = c_null_ptr, strip_cl_chord = c_null_ptr, strip_load = c_null_ptr
     type(c_ptr) :: strip_cdi = c_null_ptr, strip_alpha_i_deg = c_null_ptr, strip_alpha_eff_deg = c_null_ptr
     type(c_ptr) :: panel_dp = c_null_ptr, panel_dcp = c_null_ptr, panel_force = c_null_ptr
     type(c_ptr) :: panel_point = c_null_ptr, panel_normal = c_null_ptr
     type(c_ptr) :: node_force = c_null_ptr
  end type fv_results

  type, bind(C), public :: fvc_iteration
     integer(c_int64_t) :: case_handle = 0        ! uint64_t
     type(c_ptr) :: case_name = c_null_ptr        ! const char *
     integer(c_int) :: increment = 0, n_increments = 0, iteration = 0
     real(c_double) :: residual = 0, CL = 0, CDi = 0, tip_deflection = 0, solve_time = 0
     integer(c_int) :: path = 0                   ! fv_solve_path
     integer(c_int) :: krylov_iterations = 0
     integer(c_int) :: converged = 0
     integer(c_int) :: n_strips = 0
     type(c_ptr) :: strip_y = c_null_ptr, strip_load = c_null_ptr
  end type fvc_iteration

  ! ---- The C functions ----------------------------------------------------
  ! Arguments C accepts as NULL are type(c_ptr), value: pass c_null_ptr or
  ! c_loc of a TARGET variable.
  public :: fvc_options_init, fvc_connect, fvc_disconnect, fvc_client_id_hex, fvc_server_id, &
       fvc_open_case, fvc_close_case, fvc_case_info_free, fvc_request_loads, fvc_publish_iteration, &
       fv_results_free, fv_code_name, fv_solve_path_name

  interface
     subroutine fvc_options_init(o) bind(C, name='fvc_options_init')
       import :: fvc_options
       type(fvc_options), intent(inout) :: o
     end subroutine fvc_options_init

     function fvc_connect(opts, out, err) bind(C, name='fvc_connect') result(rc)
       import :: c_int, c_ptr, fvc_options, fv_error
       type(fvc_options), intent(in) :: opts
       type(c_ptr), intent(out) :: out          ! fvc_client **
       type(fv_error), intent(inout) :: err
       integer(c_int) :: rc
     end function fvc_connect

     subroutine fvc_disconnect(c) bind(C, name='fvc_disconnect')
       import :: c_ptr
       type(c_ptr), value :: c
     end subroutine fvc_disconnect

     function fvc_client_id_hex(c) bind(C, name='fvc_client_id_hex') result(p)
       import :: c_ptr
       type(c_ptr), value :: c
       type(c_ptr) :: p
     end function fvc_client_id_hex

     function fvc_server_id(c) bind(C, name='fvc_server_id') result(p)
       import :: c_ptr
       type(c_ptr), value :: c
       type(c_ptr) :: p
     end function fvc_server_id

     function fvc_open_case(c, case_json, call, out, err) bind(C, name='fvc_open_case') result(rc)
       import :: c_int, c_ptr, c_char, fvc_case_info, fv_error
       type(c_ptr), value :: c
       character(kind=c_char), intent(in) :: case_json(*)   ! NUL-terminated
       type(c_ptr), value :: call                        ! const fvc_call * or NULL
       type(fvc_case_info), intent(inout) :: out
       type(fv_error), intent(inout) :: err
       integer(c_int) :: rc
     end function fvc_open_case

     function fvc_close_case(c, handle, call, err) bind(C, name='fvc_close_case') result(rc)
       import :: c_int, c_int64_t, c_ptr, fv_error
       type(c_ptr), value :: c
       integer(c_int64_t), value :: handle
       type(c_ptr), value :: call
       type(fv_error), intent(inout) :: err
       integer(c_int) :: rc
     end function fvc_close_case

     subroutine fvc_case_info_free(ci) bind(C, name='fvc_case_info_free')
       import :: fvc_case_info
       type(fvc_case_info), intent(inout) :: ci
     end subroutine fvc_case_info_free

     function fvc_request_loads(c, handle, increment, iteration, xyz, n_values, flow, call, res, info, err) &
          bind(C, name='fvc_request_loads') result(rc)
       import :: c_int, c_int64_t, c_ptr, fv_results, fv_error
       type(c_ptr), value :: c
       integer(c_int64_t), value :: handle
       integer(c_int), value :: increment, iteration
       type(c_ptr), value :: xyz                         ! const double * or NULL (undeformed)
       integer(c_int), value :: n_values
       type(c_ptr), value :: flow                        ! const fvc_flow * or NULL
       type(c_ptr), value :: call                        ! const fvc_call * or NULL
       type(fv_results), intent(inout) :: res
       type(c_ptr), value :: info                        ! fvc_loads_info * or NULL
       type(fv_error), intent(inout) :: err
       integer(c_int) :: rc
     end function fvc_request_loads

     function fvc_publish_iteration(c, it, err) bind(C, name='fvc_publish_iteration') result(rc)
       import :: c_int, c_ptr, fvc_iteration, fv_error
       type(c_ptr), value :: c
       type(fvc_iteration), intent(in) :: it
       type(fv_error), intent(inout) :: err
       integer(c_int) :: rc
     end function fvc_publish_iteration

     subroutine fv_results_free(r) bind(C, name='fv_results_free')
       import :: fv_results
       type(fv_results), intent(inout) :: r
     end subroutine fv_results_free

     function fv_code_name(code) bind(C, name='fv_code_name') result(p)
       import :: c_int, c_ptr
       integer(c_int), value :: code
       type(c_ptr) :: p
     end function fv_code_name

     function fv_solve_path_name(path) bind(C, name='fv_solve_path_name') result(p)
       import :: c_int, c_ptr
       integer(c_int), value :: path
       type(c_ptr) :: p
     end function fv_solve_path_name

     function c_strlen(s) bind(C, name='strlen') result(n)
       import :: c_ptr, c_size_t
       type(c_ptr), value :: s
       integer(c_size_t) :: n
     end function c_strlen
  end interface

  ! ---- The Fortran layer --------------------------------------------------

  ! A connection to one server (fvc_client *). Not thread-safe, as in C.
  type, public :: flexvlm_client
     type(c_ptr) :: ptr = c_null_ptr
  end type flexvlm_client

  ! An open case: the C library's fvc_case_info (sizes, reference values,
  ! flow; its arrays stay owned by C until flexvlm_close_case) and its name.
  type, public :: flexvlm_case
     type(fvc_case_info) :: info
     character(len=:), allocatable :: name
     logical :: is_open = .false.
  end type flexvlm_case

  ! What one loads request returns, copied out of the C results into
  ! Fortran arrays (allocated to the reply's sizes).
  type, public :: flexvlm_loads
     integer :: n_nodes = 0, n_panels = 0, n_strips = 0
     real(c_double) :: CL = 0, CDi = 0, lift = 0, induced_drag = 0   ! whole wing, wind axes
     real(c_double) :: q = 0, alpha_deg = 0, mach = 0
     real(c_double) :: force(3) = 0, moment(3) = 0                  ! right semi-wing, body axes
     real(c_double), allocatable :: node_force(:, :)               ! (3, n_nodes) [N]
     real(c_double), allocatable :: panel_dp(:), panel_dcp(:)      ! (n_panels) [Pa], dp / q
     real(c_double), allocatable :: strip_y(:), strip_cl(:), strip_load(:)   ! (n_strips)
     integer :: path = 0, refactorised = 0, krylov_iterations = 0
     real(c_double) :: t_round_trip = 0                            ! [s]
  end type flexvlm_loads

  public :: flexvlm_connect, flexvlm_disconnect, flexvlm_server_id, flexvlm_open_case, &
       flexvlm_close_case, flexvlm_case_nodes, flexvlm_node_index, flexvlm_request_loads, &
       flexvlm_publish_iteration, flexvlm_code_name, flexvlm_path_name, flexvlm_c_string

contains

  ! ---- Strings --------------------------------------------------------------

  ! The Fortran string of a NUL-terminated C string (empty for NULL).
  function flexvlm_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: a(:)
    integer :: n, k
    if (.not. c_associated(p)) then
       s = ''
       return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, a, [n])
    allocate(character(len=n) :: s)
    do k = 1, n
       s(k:k) = a(k)
    end do
  end function flexvlm_c_string

  ! A C char array up to its first NUL.
  function chars_to_string(a) result(s)
    character(kind=c_char), intent(in) :: a(:)
    character(len=:), allocatable :: s
    integer :: n, k
    n = 0
    do while (n < size(a))
       if (a(n + 1) == c_null_char) exit
       n = n + 1
    end do
    allocate(character(len=n) :: s)
    do k = 1, n
       s(k:k) = a(k)
    end do
  end function chars_to_string

  ! s as a NUL-terminated char array that C may keep a pointer to while the
  ! array lives.
  subroutine string_to_chars(s, a)
    character(len=*), intent(in) :: s
    character(kind=c_char), allocatable, intent(out) :: a(:)
    integer :: k
    allocate(a(len(s) + 1))
    do k = 1, len(s)
       a(k) = s(k:k)
    end do
    a(len(s) + 1) = c_null_char
  end subroutine string_to_chars

  ! Sets m and returns code: rc = fail(m, code, '...').
  !
  ! The wrappers keep their message in a local m and copy it to their
  ! optional errmsg once, at the end: gfortran 12 loses the new length of
  ! an optional deferred-length dummy that is passed on to another
  ! procedure (the caller sees the old length), so errmsg is never passed
  ! on.
  function fail(m, code, msg) result(rc)
    character(len=:), allocatable, intent(inout) :: m
    integer(c_int), intent(in) :: code
    character(len=*), intent(in) :: msg
    integer :: rc
    m = msg
    rc = int(code)
  end function fail

  ! The C library's return code and message into the Fortran ones.
  function from_c(m, rc_c, err) result(rc)
    character(len=:), allocatable, intent(inout) :: m
    integer(c_int), intent(in) :: rc_c
    type(fv_error), intent(in) :: err
    integer :: rc
    rc = int(rc_c)
    if (rc_c == FV_OK) then
       m = ''
    else
       m = chars_to_string(err%msg)
    end if
  end function from_c

  function flexvlm_code_name(code) result(s)
    integer, intent(in) :: code
    character(len=:), allocatable :: s
    s = flexvlm_c_string(fv_code_name(int(code, c_int)))
  end function flexvlm_code_name

  ! "same_geometry", "flow_only", "refactorised", "krylov", "krylov_refactorised".
  function flexvlm_path_name(path) result(s)
    integer, intent(in) :: path
    character(len=:), allocatable :: s
    s = flexvlm_c_string(fv_solve_path_name(int(path, c_int)))
  end function flexvlm_path_name

  ! A per-call timing when either is given (else NULL: 30 s, 2 retries).
  subroutine call_options(timeout, retries, call, use)
    real(c_double), intent(in), optional :: timeout
    integer, intent(in), optional :: retries
    type(fvc_call), intent(out) :: call
    logical, intent(out) :: use
    use = present(timeout) .or. present(retries)
    if (present(timeout)) call%timeout = timeout
    if (present(retries)) call%retries = int(retries, c_int)
  end subroutine call_options

  ! ---- Connection -------------------------------------------------------------

  ! Finds a server (the named one, FLEXVLM_SERVER, or the least loaded) and
  ! does the handshake. name: shown in server logs and the monitor;
  ! domain_id: -1 (default) = FLEXVLM_DOMAIN_ID or the DDS default;
  ! timeout: s to find a server (default 10).
  function flexvlm_connect(client, errmsg, name, domain_id, timeout, server) result(rc)
    type(flexvlm_client), intent(inout) :: client
    character(len=:), allocatable, intent(inout), optional :: errmsg
    character(len=*), intent(in), optional :: name, server
    integer, intent(in), optional :: domain_id
    real(c_double), intent(in), optional :: timeout
    integer :: rc
    type(fvc_options) :: o
    type(fv_error) :: err
    character(kind=c_char), allocatable, target :: cname(:), cserver(:)
    character(len=:), allocatable :: m
    allocate(character(len=0) :: m)
    body: block
       if (c_associated(client%ptr)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_connect: client: already connected')
          exit body
       end if
       call fvc_options_init(o)
       if (present(name)) then
          call string_to_chars(name, cname)
          o%name = c_loc(cname)
       end if
       if (present(server)) then
          call string_to_chars(server, cserver)
          o%server = c_loc(cserver)
       end if
       if (present(domain_id)) o%domain_id = int(domain_id, c_int)
       if (present(timeout)) o%connect_timeout = timeout
       rc = from_c(m, fvc_connect(o, client%ptr, err), err)
       if (rc /= FV_OK) client%ptr = c_null_ptr
    end block body
    if (present(errmsg)) errmsg = m
  end function flexvlm_connect

  ! Tells the server to free this client's cases and deletes everything.
  ! A client that is not connected is fine.
  subroutine flexvlm_disconnect(client)
    type(flexvlm_client), intent(inout) :: client
    call fvc_disconnect(client%ptr)
    client%ptr = c_null_ptr
  end subroutine flexvlm_disconnect

  function flexvlm_server_id(client) result(s)
    type(flexvlm_client), intent(in) :: client
    character(len=:), allocatable :: s
    if (c_associated(client%ptr)) then
       s = flexvlm_c_string(fvc_server_id(client%ptr))
    else
       s = ''
    end if
  end function flexvlm_server_id

  ! ---- Cases -----------------------------------------------------------------

  ! Reads a whole file into a NUL-terminated char array; FV_ERR_IO naming
  ! the path.
  function read_text_file(path, text, m) result(rc)
    character(len=*), intent(in) :: path
    character(kind=c_char), allocatable, intent(out) :: text(:)
    character(len=:), allocatable, intent(inout) :: m
    integer :: rc, u, ios, n
    character(len=256) :: msg
    open(newunit=u, file=path, access='stream', form='unformatted', action='read', status='old', &
         iostat=ios, iomsg=msg)
    if (ios /= 0) then
       rc = fail(m, FV_ERR_IO, 'file: cannot open ''' // path // ''': ' // trim(msg))
       return
    end if
    inquire(unit=u, size=n)
    if (n < 0) then
       close(u)
       rc = fail(m, FV_ERR_IO, 'file: cannot tell the size of ''' // path // '''')
       return
    end if
    allocate(text(n + 1))
    text(n + 1) = c_null_char
    if (n > 0) then
       read(u, iostat=ios, iomsg=msg) text(1:n)
       if (ios /= 0) then
          close(u)
          rc = fail(m, FV_ERR_IO, 'file: cannot read ''' // path // ''': ' // trim(msg))
          return
       end if
    end if
    close(u)
    rc = FV_OK
  end function read_text_file

  ! Opens a case on the server from a case file (file=) or its JSON text
  ! (json=), exactly one of them: the same JSON as `flexvlm solve`.
  function flexvlm_open_case(client, cs, errmsg, file, json, timeout, retries) result(rc)
    type(flexvlm_client), intent(in) :: client
    type(flexvlm_case), intent(inout) :: cs
    character(len=:), allocatable, intent(inout), optional :: errmsg
    character(len=*), intent(in), optional :: file, json
    real(c_double), intent(in), optional :: timeout
    integer, intent(in), optional :: retries
    integer :: rc
    character(kind=c_char), allocatable :: text(:)
    type(fvc_call), target :: call
    logical :: use_call
    type(c_ptr) :: pcall
    type(fv_error) :: err
    character(len=:), allocatable :: m
    allocate(character(len=0) :: m)
    body: block
       if (.not. c_associated(client%ptr)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_open_case: client: not connected')
          exit body
       end if
       if (cs%is_open) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_open_case: case: already open (close it first)')
          exit body
       end if
       if (present(file) .eqv. present(json)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_open_case: give exactly one of file= and json=')
          exit body
       end if
       if (present(file)) then
          rc = read_text_file(file, text, m)
          if (rc /= FV_OK) exit body
       else
          call string_to_chars(json, text)
       end if
       if (any(text(1:size(text) - 1) == c_null_char)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_open_case: case JSON: contains a NUL character')
          exit body
       end if
       call call_options(timeout, retries, call, use_call)
       pcall = c_null_ptr
       if (use_call) pcall = c_loc(call)
       rc = from_c(m, fvc_open_case(client%ptr, text, pcall, cs%info, err), err)
       if (rc /= FV_OK) exit body
       cs%name = chars_to_string(cs%info%name)
       cs%is_open = .true.
    end block body
    if (present(errmsg)) errmsg = m
  end function flexvlm_open_case

  ! Closes the case on the server and frees what the C library held for it
  ! (also when the server's answer is an error: the case is gone from this
  ! side either way).
  function flexvlm_close_case(client, cs, errmsg, timeout, retries) result(rc)
    type(flexvlm_client), intent(in) :: client
    type(flexvlm_case), intent(inout) :: cs
    character(len=:), allocatable, intent(inout), optional :: errmsg
    real(c_double), intent(in), optional :: timeout
    integer, intent(in), optional :: retries
    integer :: rc
    type(fvc_call), target :: call
    logical :: use_call
    type(c_ptr) :: pcall
    type(fv_error) :: err
    character(len=:), allocatable :: m
    allocate(character(len=0) :: m)
    body: block
       if (.not. cs%is_open) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_close_case: case: not open')
          exit body
       end if
       if (.not. c_associated(client%ptr)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_close_case: client: not connected')
       else
          call call_options(timeout, retries, call, use_call)
          pcall = c_null_ptr
          if (use_call) pcall = c_loc(call)
          rc = from_c(m, fvc_close_case(client%ptr, cs%info%handle, pcall, err), err)
       end if
       call fvc_case_info_free(cs%info)
       cs%is_open = .false.
    end block body
    if (present(errmsg)) errmsg = m
  end function flexvlm_close_case

  ! The undeformed nodes of an open case, nodes(3, n_nodes).
  function flexvlm_case_nodes(cs, nodes, errmsg) result(rc)
    type(flexvlm_case), intent(in) :: cs
    real(c_double), allocatable, intent(out) :: nodes(:, :)
    character(len=:), allocatable, intent(inout), optional :: errmsg
    integer :: rc
    real(c_double), pointer :: p(:, :)
    character(len=:), allocatable :: m
    allocate(character(len=0) :: m)
    body: block
       if (.not. cs%is_open .or. .not. c_associated(cs%info%nodes)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_case_nodes: case: not open')
          exit body
       end if
       call c_f_pointer(cs%info%nodes, p, [3, int(cs%info%n_nodes)])
       allocate(nodes(3, cs%info%n_nodes))
       nodes = p
       rc = FV_OK
    end block body
    if (present(errmsg)) errmsg = m
  end function flexvlm_case_nodes

  ! 1-based index of lattice node (i, j): spanwise station i = 0..nb,
  ! chordwise row j = 0..npc (0 = leading edge); 0 when out of range.
  pure function flexvlm_node_index(cs, i, j) result(k)
    type(flexvlm_case), intent(in) :: cs
    integer, intent(in) :: i, j
    integer :: k
    if (i < 0 .or. i > cs%info%nb .or. j < 0 .or. j > cs%info%npc) then
       k = 0
    else
       k = 1 + i + j * (cs%info%nb + 1)
    end if
  end function flexvlm_node_index

  ! ---- Loads -----------------------------------------------------------------

  ! Loads on the case's lattice with the given nodes (3, n_nodes) or, without
  ! nodes, the undeformed ones. increment / iteration label the request (the
  ! server logs them; default 0). A flow override: any of alpha_deg, speed,
  ! density, mach replaces that value of the case's flow (the others keep
  ! the case's). timeout / retries: per-call timing (default 30 s, 2).
  function flexvlm_request_loads(client, cs, loads, errmsg, nodes, increment, iteration, &
       alpha_deg, speed, density, mach, timeout, retries) result(rc)
    type(flexvlm_client), intent(in) :: client
    type(flexvlm_case), intent(in) :: cs
    type(flexvlm_loads), intent(inout) :: loads
    character(len=:), allocatable, intent(inout), optional :: errmsg
    real(c_double), intent(in), optional, target, contiguous :: nodes(:, :)
    integer, intent(in), optional :: increment, iteration
    real(c_double), intent(in), optional :: alpha_deg, speed, density, mach
    real(c_double), intent(in), optional :: timeout
    integer, intent(in), optional :: retries
    integer :: rc
    type(fvc_call), target :: call
    type(fvc_flow), target :: flow
    type(fvc_loads_info), target :: info
    type(fv_results) :: res
    type(fv_error) :: err
    logical :: use_call
    type(c_ptr) :: pcall, pflow, pxyz
    integer(c_int) :: inc, it, nval
    character(len=64) :: shape_txt
    character(len=:), allocatable :: m
    allocate(character(len=0) :: m)
    body: block
       if (.not. c_associated(client%ptr)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_request_loads: client: not connected')
          exit body
       end if
       if (.not. cs%is_open) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_request_loads: case: not open')
          exit body
       end if
       pxyz = c_null_ptr
       nval = 0
       if (present(nodes)) then
          if (size(nodes, 1) /= 3 .or. size(nodes, 2) /= cs%info%n_nodes) then
             write(shape_txt, '(a,i0,a,i0,a,i0,a)') '(', size(nodes, 1), ', ', size(nodes, 2), &
                  ') for (3, ', cs%info%n_nodes, ')'
             rc = fail(m, FV_ERR_INVALID, 'flexvlm_request_loads: nodes: shape ' // trim(shape_txt))
             exit body
          end if
          pxyz = c_loc(nodes)
          nval = int(3 * cs%info%n_nodes, c_int)
       end if
       pflow = c_null_ptr
       if (present(alpha_deg) .or. present(speed) .or. present(density) .or. present(mach)) then
          flow = fvc_flow(cs%info%alpha_deg, cs%info%speed, cs%info%density, cs%info%mach)
          if (present(alpha_deg)) flow%alpha_deg = alpha_deg
          if (present(speed)) flow%speed = speed
          if (present(density)) flow%density = density
          if (present(mach)) flow%mach = mach
          pflow = c_loc(flow)
       end if
       call call_options(timeout, retries, call, use_call)
       pcall = c_null_ptr
       if (use_call) pcall = c_loc(call)
       inc = 0
       it = 0
       if (present(increment)) inc = int(increment, c_int)
       if (present(iteration)) it = int(iteration, c_int)
       rc = from_c(m, fvc_request_loads(client%ptr, cs%info%handle, inc, it, pxyz, nval, pflow, pcall, &
            res, c_loc(info), err), err)
       if (rc == FV_OK) call copy_results(res, info, loads)
       call fv_results_free(res)
    end block body
    if (present(errmsg)) errmsg = m
  end function flexvlm_request_loads

  subroutine copy_results(res, info, loads)
    type(fv_results), intent(in) :: res
    type(fvc_loads_info), intent(in) :: info
    type(flexvlm_loads), intent(inout) :: loads
    loads%n_nodes = res%n_nodes
    loads%n_panels = res%n_panels
    loads%n_strips = res%n_strips
    loads%CL = res%CL
    loads%CDi = res%CDi
    loads%lift = res%lift
    loads%induced_drag = res%induced_drag
    loads%q = res%q
    loads%alpha_deg = res%alpha_deg
    loads%mach = res%mach
    loads%force = res%force
    loads%moment = res%moment
    loads%path = res%path
    loads%refactorised = res%refactorised
    loads%krylov_iterations = res%krylov_iterations
    loads%t_round_trip = info%t_round_trip
    call copy_matrix(res%node_force, 3, int(res%n_nodes), loads%node_force)
    call copy_vector(res%panel_dp, int(res%n_panels), loads%panel_dp)
    call copy_vector(res%panel_dcp, int(res%n_panels), loads%panel_dcp)
    call copy_vector(res%strip_y, int(res%n_strips), loads%strip_y)
    call copy_vector(res%strip_cl, int(res%n_strips), loads%strip_cl)
    call copy_vector(res%strip_load, int(res%n_strips), loads%strip_load)
  end subroutine copy_results

  subroutine copy_vector(p, n, v)
    type(c_ptr), intent(in) :: p
    integer, intent(in) :: n
    real(c_double), allocatable, intent(inout) :: v(:)
    real(c_double), pointer :: a(:)
    if (allocated(v)) deallocate(v)
    allocate(v(n))
    if (n > 0 .and. c_associated(p)) then
       call c_f_pointer(p, a, [n])
       v = a
    else
       v = 0
    end if
  end subroutine copy_vector

  subroutine copy_matrix(p, m, n, v)
    type(c_ptr), intent(in) :: p
    integer, intent(in) :: m, n
    real(c_double), allocatable, intent(inout) :: v(:, :)
    real(c_double), pointer :: a(:, :)
    if (allocated(v)) deallocate(v)
    allocate(v(m, n))
    if (n > 0 .and. c_associated(p)) then
       call c_f_pointer(p, a, [m, n])
       v = a
    else
       v = 0
    end if
  end subroutine copy_matrix

  ! ---- Monitor ---------------------------------------------------------------

  ! Publishes one coupling iteration to the live monitors (IterationStatus).
  ! residual: NaN (the default) if none; path: of the iteration's aero solve
  ! (default FV_PATH_REFACTORISED); strip_y / strip_load: the span loading
  ! (both or neither, of the same size).
  function flexvlm_publish_iteration(client, cs, errmsg, increment, iteration, CL, CDi, &
       tip_deflection, converged, n_increments, residual, solve_time, path, krylov_iterations, &
       strip_y, strip_load) result(rc)
    use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
    type(flexvlm_client), intent(in) :: client
    type(flexvlm_case), intent(in) :: cs
    character(len=:), allocatable, intent(inout), optional :: errmsg
    integer, intent(in) :: increment, iteration
    real(c_double), intent(in) :: CL, CDi, tip_deflection
    logical, intent(in), optional :: converged
    integer, intent(in), optional :: n_increments, path, krylov_iterations
    real(c_double), intent(in), optional :: residual, solve_time
    real(c_double), intent(in), optional, target, contiguous :: strip_y(:), strip_load(:)
    integer :: rc
    type(fvc_iteration) :: it
    type(fv_error) :: err
    character(kind=c_char), allocatable, target :: cname(:)
    character(len=:), allocatable :: m
    allocate(character(len=0) :: m)
    body: block
       if (.not. c_associated(client%ptr)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_publish_iteration: client: not connected')
          exit body
       end if
       if (.not. cs%is_open) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_publish_iteration: case: not open')
          exit body
       end if
       if (present(strip_y) .neqv. present(strip_load)) then
          rc = fail(m, FV_ERR_INVALID, 'flexvlm_publish_iteration: strip_y, strip_load: give both or neither')
          exit body
       end if
       it%case_handle = cs%info%handle
       call string_to_chars(cs%name, cname)
       it%case_name = c_loc(cname)
       it%increment = int(increment, c_int)
       it%iteration = int(iteration, c_int)
       it%n_increments = 1
       if (present(n_increments)) it%n_increments = int(n_increments, c_int)
       it%residual = ieee_value(1.0_c_double, ieee_quiet_nan)
       if (present(residual)) it%residual = residual
       it%CL = CL
       it%CDi = CDi
       it%tip_deflection = tip_deflection
       if (present(solve_time)) it%solve_time = solve_time
       it%path = FV_PATH_REFACTORISED
       if (present(path)) it%path = int(path, c_int)
       if (present(krylov_iterations)) it%krylov_iterations = int(krylov_iterations, c_int)
       it%converged = 0
       if (present(converged)) then
          if (converged) it%converged = 1
       end if
       if (present(strip_y)) then
          if (size(strip_y) /= size(strip_load)) then
             rc = fail(m, FV_ERR_INVALID, 'flexvlm_publish_iteration: strip_load: not the size of strip_y')
             exit body
          end if
          if (size(strip_y) > 0) then
             it%n_strips = int(size(strip_y), c_int)
             it%strip_y = c_loc(strip_y)
             it%strip_load = c_loc(strip_load)
          end if
       end if
       rc = from_c(m, fvc_publish_iteration(client%ptr, it, err), err)
    end block body
    if (present(errmsg)) errmsg = m
  end function flexvlm_publish_iteration

end module flexvlm
