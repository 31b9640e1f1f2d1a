"""Loading of the shared libraries and the ctypes mirrors of their structs.

Every struct below mirrors one C struct field for field, in order, with the
same C types: tests/python/test_layout.py compares ctypes.sizeof and every
field offset with the values a C program compiled against the headers
prints, so a header change that is not carried here fails the tests.
"""

import ctypes
import os

_c_int = ctypes.c_int
_c_double = ctypes.c_double
_c_char_p = ctypes.c_char_p
_c_void_p = ctypes.c_void_p
_P_double = ctypes.POINTER(ctypes.c_double)
_P_int = ctypes.POINTER(ctypes.c_int)
_uint64 = ctypes.c_uint64

FV_ERROR_MSG_LEN = 512


class fv_error(ctypes.Structure):
    """flexvlm/error.h fv_error."""
    _fields_ = [("code", _c_int), ("msg", ctypes.c_char * FV_ERROR_MSG_LEN)]


class fv_results(ctypes.Structure):
    """flexvlm/results.h fv_results (arrays owned by the library)."""
    _fields_ = [
        ("n_panels", _c_int), ("n_strips", _c_int), ("n_nodes", _c_int),
        ("path", _c_int), ("refactorised", _c_int), ("krylov", _c_int), ("krylov_iterations", _c_int),
        ("CL", _c_double), ("CL_alpha", _c_double),
        ("CL_spanwise", _c_double), ("CL_chordwise", _c_double),
        ("CDi", _c_double), ("CDi_CL2", _c_double), ("CDi_tip_corrected", _c_double),
        ("lift", _c_double), ("induced_drag", _c_double), ("nz", _c_double), ("q", _c_double),
        ("alpha_deg", _c_double), ("mach", _c_double),
        ("force", _c_double * 3), ("moment", _c_double * 3),
        ("gamma", _P_double),
        ("strip_y", _P_double), ("strip_chord", _P_double), ("strip_cl", _P_double),
        ("strip_cl_span", _P_double), ("strip_cl_chord", _P_double), ("strip_load", _P_double),
        ("strip_cdi", _P_double), ("strip_alpha_i_deg", _P_double), ("strip_alpha_eff_deg", _P_double),
        ("panel_dp", _P_double), ("panel_dcp", _P_double), ("panel_force", _P_double),
        ("panel_point", _P_double), ("panel_normal", _P_double),
        ("node_force", _P_double),
    ]


class fv_run_case_info(ctypes.Structure):
    """clients/run/flexvlm_run.h fv_run_case_info (pointers borrowed)."""
    _fields_ = [
        ("name", _c_char_p),
        ("nb", _c_int), ("npc", _c_int), ("n_nodes", _c_int), ("n_panels", _c_int),
        ("n_strips", _c_int), ("n_root", _c_int), ("ea_row", _c_int),
        ("nodes", _P_double), ("root_nodes", _P_int),
        ("s_ref", _c_double), ("c_ref", _c_double), ("b_ref", _c_double),
        ("speed", _c_double), ("density", _c_double), ("alpha_deg", _c_double), ("mach", _c_double),
        ("has_structure", _c_int), ("has_flutter", _c_int), ("n_load_cases", _c_int),
    ]


class fvc_options(ctypes.Structure):
    """flexvlm_client.h fvc_options."""
    _fields_ = [
        ("name", _c_char_p), ("domain_id", _c_int), ("connect_timeout", _c_double),
        ("protocol_version", ctypes.c_uint), ("server", _c_char_p), ("legacy_hello", _c_int),
    ]


class fvc_case_info(ctypes.Structure):
    """flexvlm_client.h fvc_case_info (arrays owned, fvc_case_info_free)."""
    _fields_ = [
        ("handle", _uint64), ("name", ctypes.c_char * 128),
        ("nb", _c_int), ("npc", _c_int), ("n_nodes", _c_int), ("n_panels", _c_int),
        ("n_root", _c_int), ("ea_row", _c_int),
        ("nodes", _P_double), ("connectivity", _P_int), ("root_nodes", _P_int),
        ("s_ref", _c_double), ("c_ref", _c_double), ("b_ref", _c_double),
        ("speed", _c_double), ("density", _c_double), ("alpha_deg", _c_double), ("mach", _c_double),
    ]


class fvc_call(ctypes.Structure):
    """flexvlm_client.h fvc_call."""
    _fields_ = [("timeout", _c_double), ("retries", _c_int)]


class fvc_flow(ctypes.Structure):
    """flexvlm_client.h fvc_flow."""
    _fields_ = [("alpha_deg", _c_double), ("speed", _c_double), ("density", _c_double), ("mach", _c_double)]


class fvc_loads_info(ctypes.Structure):
    """flexvlm_client.h fvc_loads_info."""
    _fields_ = [
        ("seq", _uint64), ("status", _c_int), ("path", _c_int),
        ("refactorised", _c_int), ("from_cache", _c_int), ("krylov_iterations", _c_int), ("attempts", _c_int),
        ("n_geometry", ctypes.c_long), ("n_assemble", ctypes.c_long), ("n_factorise", ctypes.c_long),
        ("n_solve", ctypes.c_long), ("n_krylov", ctypes.c_long), ("krylov_steps", ctypes.c_long),
        ("t_queue", _c_double), ("t_solve", _c_double), ("t_assemble", _c_double),
        ("t_factorise", _c_double), ("t_server", _c_double), ("t_round_trip", _c_double),
    ]


class fvc_iteration(ctypes.Structure):
    """flexvlm_client.h fvc_iteration (strings and arrays borrowed for the call)."""
    _fields_ = [
        ("case_handle", _uint64), ("case_name", _c_char_p),
        ("increment", _c_int), ("n_increments", _c_int), ("iteration", _c_int),
        ("residual", _c_double), ("CL", _c_double), ("CDi", _c_double),
        ("tip_deflection", _c_double), ("solve_time", _c_double),
        ("path", _c_int), ("krylov_iterations", _c_int), ("converged", _c_int),
        ("n_strips", _c_int), ("strip_y", _P_double), ("strip_load", _P_double),
    ]


class fv_modes(ctypes.Structure):
    """flexvlm/dynamics.h fv_modes."""
    _fields_ = [("n_modes", _c_int), ("n_nodes", _c_int), ("omega", _P_double), ("gen_mass", _P_double),
                ("shape", _P_double)]


class fv_gaf(ctypes.Structure):
    """flexvlm/dynamics.h fv_gaf."""
    _fields_ = [("n_modes", _c_int), ("n_k", _c_int), ("b_ref", _c_double), ("mach", _c_double),
                ("k", _P_double), ("Q", _P_double)]


class fvc_gaf_info(ctypes.Structure):
    """flexvlm_client.h fvc_gaf_info."""
    _fields_ = [("seq", _uint64), ("status", _c_int), ("from_cache", _c_int), ("attempts", _c_int),
                ("t_queue", _c_double), ("t_gaf", _c_double), ("t_server", _c_double), ("t_round_trip", _c_double)]


# Every mirrored struct with its C name (for the layout test).
class fv_mapping_options(ctypes.Structure):
    """flexvlm/mapping.h fv_mapping_options."""
    _fields_ = [("method", _c_int), ("kernel", _c_int), ("support_radius", _c_double), ("dense_max", _c_int),
                ("max_distance", _c_double)]


class fv_mapping_info(ctypes.Structure):
    """flexvlm/mapping.h fv_mapping_info."""
    _fields_ = [("method", _c_int), ("kernel", _c_int), ("support_radius", _c_double), ("condition", _c_double),
                ("nnz", ctypes.c_long), ("max_distance", _c_double), ("t_build", _c_double)]


STRUCTS = {
    "fv_modes": fv_modes, "fv_gaf": fv_gaf, "fvc_gaf_info": fvc_gaf_info,
    "fv_error": fv_error, "fv_results": fv_results, "fv_run_case_info": fv_run_case_info,
    "fvc_options": fvc_options, "fvc_case_info": fvc_case_info, "fvc_call": fvc_call,
    "fvc_flow": fvc_flow, "fvc_loads_info": fvc_loads_info, "fvc_iteration": fvc_iteration,
    "fv_mapping_options": fv_mapping_options, "fv_mapping_info": fv_mapping_info,
}

CORE_SONAME = "libflexvlm.so.0"
CLIENT_SONAME = "libflexvlm-client.so.0"


def _installed_libdir():
    try:
        from . import _config
    except ImportError:  # a source tree: no install-time configuration
        return None
    return getattr(_config, "LIBDIR", None)


def _open(soname):
    """The library by the documented order: FLEXVLM_LIBRARY_PATH (a folder;
    nothing else is tried when it is set), the libdir written into the
    package at install time, then the plain soname (the loader's search)."""
    folder = os.environ.get("FLEXVLM_LIBRARY_PATH")
    if folder:
        path = os.path.join(folder, soname)
        if not os.path.exists(path):
            raise OSError("FLEXVLM_LIBRARY_PATH=%s: no %s there" % (folder, soname))
        return ctypes.CDLL(path)
    libdir = _installed_libdir()
    if libdir:
        path = os.path.join(libdir, soname)
        if os.path.exists(path):
            return ctypes.CDLL(path)
    return ctypes.CDLL(soname)


def _proto(lib, name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


_P_err = ctypes.POINTER(fv_error)
_P_res = ctypes.POINTER(fv_results)
_P_char_p = ctypes.POINTER(ctypes.c_void_p)  # char ** read back as an address, freed by fv_run_free


class _Core:
    """libflexvlm.so with the prototypes the package calls."""

    def __init__(self):
        lib = _open(CORE_SONAME)
        self.lib = lib
        self.path = getattr(lib, "_name", CORE_SONAME)
        self.version = None
        if hasattr(lib, "fv_version"):
            _proto(lib, "fv_version", _c_char_p)
            self.version = lib.fv_version().decode()
        _proto(lib, "fv_code_name", _c_char_p, _c_int)
        _proto(lib, "fv_results_free", None, _P_res)
        _proto(lib, "fv_run_case_open", _c_int, _c_char_p, ctypes.POINTER(_c_void_p), _P_err)
        _proto(lib, "fv_run_case_close", None, _c_void_p)
        _proto(lib, "fv_run_case_get_info", None, _c_void_p, ctypes.POINTER(fv_run_case_info))
        _proto(lib, "fv_run_case_connectivity", _c_int, _c_void_p, _P_int, _c_int, _P_err)
        _proto(lib, "fv_run_solve", _c_int, _c_void_p, _P_double, _c_int, _P_res, _P_char_p, _P_err)
        _proto(lib, "fv_run_results_json", _c_int, _c_void_p, _P_double, _c_int, _P_res, _P_char_p, _P_err)
        for n in ("fv_run_solve_json", "fv_run_coupled_json", "fv_run_flutter_json"):
            _proto(lib, n, _c_int, _c_char_p, _P_char_p, _P_err)
        _proto(lib, "fv_run_free", None, _c_void_p)
        _proto(lib, "fv_mapping_options_default", None, ctypes.POINTER(fv_mapping_options))
        _proto(lib, "fv_map_method_from_name", _c_int, _c_char_p)
        _proto(lib, "fv_map_method_name", _c_char_p, _c_int)
        _proto(lib, "fv_rbf_kernel_from_name", _c_int, _c_char_p)
        _proto(lib, "fv_rbf_kernel_name", _c_char_p, _c_int)
        _proto(lib, "fv_mapping_create", _c_int, ctypes.POINTER(fv_mapping_options), _c_int, _P_double, _c_int,
               _P_double, ctypes.POINTER(_c_void_p), _P_err)
        _proto(lib, "fv_mapping_destroy", None, _c_void_p)
        _proto(lib, "fv_mapping_struct_dof", _c_int, _c_void_p)
        _proto(lib, "fv_mapping_n_struct", _c_int, _c_void_p)
        _proto(lib, "fv_mapping_n_aero", _c_int, _c_void_p)
        _proto(lib, "fv_mapping_displace", _c_int, _c_void_p, _P_double, _P_double, _P_err)
        _proto(lib, "fv_mapping_forces", _c_int, _c_void_p, _P_double, _P_double, _P_err)
        _proto(lib, "fv_mapping_get_info", None, _c_void_p, ctypes.POINTER(fv_mapping_info))
        _proto(lib, "fv_run_gaf", _c_int, _c_void_p, _c_char_p, _P_double, _c_int, ctypes.POINTER(fv_modes),
               ctypes.POINTER(fv_gaf), _P_err)


class _Client:
    """libflexvlm-client.so with the prototypes the package calls."""

    def __init__(self, core):
        lib = _open(CLIENT_SONAME)
        self.lib = lib
        P_client = ctypes.POINTER(_c_void_p)
        _proto(lib, "fvc_options_init", None, ctypes.POINTER(fvc_options))
        _proto(lib, "fvc_connect", _c_int, ctypes.POINTER(fvc_options), P_client, _P_err)
        _proto(lib, "fvc_disconnect", None, _c_void_p)
        _proto(lib, "fvc_client_id_hex", _c_char_p, _c_void_p)
        _proto(lib, "fvc_server_id", _c_char_p, _c_void_p)
        _proto(lib, "fvc_server_alive", _c_int, _c_void_p)
        _proto(lib, "fvc_open_case", _c_int, _c_void_p, _c_char_p, ctypes.POINTER(fvc_call),
               ctypes.POINTER(fvc_case_info), _P_err)
        _proto(lib, "fvc_case_info_free", None, ctypes.POINTER(fvc_case_info))
        _proto(lib, "fvc_close_case", _c_int, _c_void_p, _uint64, ctypes.POINTER(fvc_call), _P_err)
        _proto(lib, "fvc_request_loads", _c_int, _c_void_p, _uint64, _c_int, _c_int, _P_double, _c_int,
               ctypes.POINTER(fvc_flow), ctypes.POINTER(fvc_call), _P_res, ctypes.POINTER(fvc_loads_info), _P_err)
        _proto(lib, "fvc_publish_iteration", _c_int, _c_void_p, ctypes.POINTER(fvc_iteration), _P_err)
        _proto(lib, "fvc_send_loads", _c_int, _c_void_p, _uint64, _c_int, _c_int, _P_double, _c_int,
               ctypes.POINTER(fvc_flow), ctypes.POINTER(_uint64), _P_err)
        _proto(lib, "fvc_receive_loads", _c_int, _c_void_p, _uint64, _c_double, _P_res,
               ctypes.POINTER(fvc_loads_info), _P_err)
        _proto(lib, "fvc_loads_outstanding", _c_int, _c_void_p)
        _proto(lib, "fvc_request_gaf", _c_int, _c_void_p, _uint64, _c_char_p, _P_double, _c_int,
               ctypes.POINTER(fv_modes), ctypes.POINTER(fv_gaf), ctypes.POINTER(fvc_call),
               ctypes.POINTER(fvc_gaf_info), _P_err)


_core = None
_client = None


def core():
    """The loaded libflexvlm (loaded on first use)."""
    global _core
    if _core is None:
        _core = _Core()
    return _core


def client():
    """The loaded libflexvlm-client (loaded on first use, after libflexvlm so
    that its dependency resolves to the same copy)."""
    global _client
    if _client is None:
        _client = _Client(core())
    return _client
