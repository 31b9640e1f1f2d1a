"""The exceptions of the package, one per kind of failure of the library."""

# fv_code values of flexvlm/error.h.
FV_OK = 0
FV_ERR_INVALID = 1
FV_ERR_NOMEM = 2
FV_ERR_GEOMETRY = 3
FV_ERR_SINGULAR = 4
FV_ERR_IO = 5
FV_ERR_PARSE = 6
FV_ERR_CONVERGENCE = 7
FV_ERR_LIMIT = 8
FV_ERR_EXTERNAL = 9

_CODE_NAMES = {
    0: "ok", 1: "invalid", 2: "nomem", 3: "geometry", 4: "singular", 5: "io",
    6: "parse", 7: "convergence", 8: "limit", 9: "external",
}


class Error(Exception):
    """A failure reported by libflexvlm or the flexvlm service.

    Attributes: ``code`` (the library's fv_code, an int; errors the package
    finds itself before calling the library carry ``FV_ERR_INVALID``),
    ``code_name`` ("invalid", "io", ...) and ``message`` (the library's
    message, naming the field or step at fault).
    """

    def __init__(self, message, code=FV_ERR_INVALID):
        super().__init__(message)
        self.message = message
        self.code = code
        self.code_name = _CODE_NAMES.get(code, "?")


class BadInput(Error):
    """The input is wrong: a case key, a node array, a value out of range
    (FV_ERR_INVALID, FV_ERR_PARSE, FV_ERR_GEOMETRY, FV_ERR_LIMIT). The
    message names the field (e.g. ``wing.n_chord`` or ``nodes``)."""


class ConvergenceError(Error):
    """An iteration did not converge or diverged (FV_ERR_CONVERGENCE);
    ``partial`` holds the run's partial results document (a dict) when the
    run produced one, else None."""

    partial = None


class Unavailable(Error):
    """No flexvlm-server answered, or the server went away (its liveliness
    lapsed) during a call (FV_ERR_IO)."""


class Timeout(Error):
    """A server did not reply within the call's timeout and retries
    (FV_ERR_IO)."""


_BAD = (FV_ERR_INVALID, FV_ERR_PARSE, FV_ERR_GEOMETRY, FV_ERR_LIMIT)
# FV_ERR_IO messages of the client library that mean "no server / dead
# server"; the other FV_ERR_IO messages of a call are timeouts.
_GONE = ("no flexvlm-server", "is gone", "liveliness", "not in the pool", "did not match")


def error_for(code, message):
    """The exception for an fv_code and the library's message."""
    if code in _BAD:
        return BadInput(message, code)
    if code == FV_ERR_CONVERGENCE:
        return ConvergenceError(message, code)
    if code == FV_ERR_IO:
        low = message.lower()
        if any(g in low for g in _GONE):
            return Unavailable(message, code)
        if "no reply" in low or "within" in low or "timeout" in low:
            return Timeout(message, code)
    return Error(message, code)
