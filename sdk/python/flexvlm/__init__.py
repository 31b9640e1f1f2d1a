"""flexvlm: the vortex-lattice aeroelastic solver from Python.

Two ways to get loads on a wing:

* in process, through libflexvlm (no server)::

      import flexvlm
      case = flexvlm.Case.from_file("examples/ae249_flexible.json")
      r = flexvlm.solve(case)               # one aerodynamic solve
      print(r.CL, r.CDi, r.node_force.shape)
      doc = flexvlm.coupled(case)           # static aeroelastic run (built-in beam)
      fl = flexvlm.flutter("case.json")     # flutter / divergence

  ``r.to_dict()``, ``coupled()`` and ``flutter()`` give the very documents
  ``flexvlm solve|coupled|flutter --json`` write.

* through flexvlm-server, bringing your own structural solver::

      with flexvlm.Client(name="my-beam") as c:
          h = c.open_case(case)
          r = h.loads(h.nodes)              # deformed nodes in, loads out

A structural mesh that is not the lattice: :class:`Mapping` carries
displacements to the aero nodes and forces back by its exact transpose.

Errors raise :class:`Error` (:class:`BadInput` for a bad case, node array
or value, naming the field; :class:`Unavailable` without a live server;
:class:`Timeout`; :class:`ConvergenceError`). The shared libraries are found
in FLEXVLM_LIBRARY_PATH (a folder) when set, else in the libdir written at
install time, else by their soname. See docs/PYTHON.md.
"""

from ._errors import BadInput, ConvergenceError, Error, Timeout, Unavailable
from ._core import Case, Results, coupled, flutter, gaf, library_path, library_version, solve
from ._client import CaseHandle, Client
from ._mapping import Mapping

# help() shows them where users meet them
for _c in (BadInput, ConvergenceError, Error, Timeout, Unavailable, Case, Results, CaseHandle, Client, Mapping):
    _c.__module__ = __name__
del _c

try:
    from ._config import VERSION as __version__
except ImportError:  # a source tree (not installed): the library's version
    __version__ = None


def _check_version():
    lib = library_version()
    global __version__
    if __version__ is None:
        __version__ = lib
    elif lib is not None and lib != __version__:
        raise ImportError("flexvlm %s (this package) found libflexvlm %s at %s: versions differ"
                          % (__version__, lib, library_path()))


_check_version()

__all__ = ["Case", "Results", "solve", "coupled", "flutter", "gaf", "Client", "CaseHandle", "Mapping", "Error", "BadInput",
           "Unavailable", "Timeout", "ConvergenceError", "library_version", "library_path", "__version__"]
