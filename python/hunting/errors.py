"""Library errors as Python exceptions: one HuntingError subclass per status.

Every failing library call raises the subclass of its status, carrying the
status code, the C function's name and the library's own message
(hunting_last_error(), e.g. "hunting_vehicle_set: m = -1 must be > 0").
Where the library returns a partial result together with the failure (a
cycle branch that stopped at the minimum step, a Hopf curve computed up to a
failure), the exception's ``result`` attribute holds it (else None).
"""

from . import _lib


class HuntingError(Exception):
    """A libhunting call failed.

    Attributes: ``status`` (the int status), ``status_name`` (e.g.
    "HUNTING_ERANGE"), ``function`` (the C function), ``detail`` (the
    library's message), ``result`` (a partial result, or None).
    """

    status = None

    def __init__(self, status, function, detail, result=None):
        self.status = status
        self.status_name = _lib.STATUS.get(status, f"status {status}")
        self.function = function
        self.detail = detail
        self.result = result
        text = _lib.strerror(status)
        msg = f"{function}: {self.status_name}: {text}"
        if detail:
            msg += f" ({detail})"
        super().__init__(msg)


class NullError(HuntingError):
    """HUNTING_ENULL: a required pointer or handle is NULL (a freed object?)."""


class HuntingMemoryError(HuntingError, MemoryError):
    """HUNTING_ENOMEM."""


class NonFiniteError(HuntingError, ValueError):
    """HUNTING_ENONFINITE: a value is NaN or infinite."""


class HuntingRangeError(HuntingError, ValueError):
    """HUNTING_ERANGE: a finite value outside its allowed range."""


class InvalidError(HuntingError, ValueError):
    """HUNTING_EINVAL: an invalid argument (enum, index, combination)."""


class UnknownNameError(HuntingError, ValueError):
    """HUNTING_EUNKNOWN: an unknown name (parameter, preset, law)."""


class EmptyError(HuntingError, ValueError):
    """HUNTING_EEMPTY."""


class UnsortedError(HuntingError, ValueError):
    """HUNTING_EUNSORTED: table abscissae not strictly increasing."""


class HuntingIOError(HuntingError):
    """HUNTING_EIO: a file could not be opened or read."""


class ParseError(HuntingError):
    """HUNTING_EPARSE: a file is malformed."""


class ConvergenceError(HuntingError):
    """HUNTING_ECONVERGE: an iteration did not converge."""


class SingularError(HuntingError):
    """HUNTING_ESINGULAR."""


class LapackError(HuntingError):
    """HUNTING_ELAPACK."""


class CallbackError(HuntingError):
    """HUNTING_ECALLBACK: a user callback failed (a Python callback's own
    exception is re-raised instead, see System.from_python)."""


class NotHopfError(HuntingError):
    """HUNTING_ENOTHOPF: the point given is not a Hopf point."""


class DimensionError(HuntingError, ValueError):
    """HUNTING_EDIM."""


class BudgetError(HuntingError):
    """HUNTING_EBUDGET: a step or evaluation budget ran out."""


class CancelledError(HuntingError):
    """HUNTING_ECANCELLED (1.0): a progress callback stopped the analysis."""


_BY_STATUS = {
    -1: NullError, -2: HuntingMemoryError, -3: NonFiniteError, -4: HuntingRangeError,
    -5: InvalidError, -6: UnknownNameError, -7: EmptyError, -8: UnsortedError,
    -9: HuntingIOError, -10: ParseError, -11: ConvergenceError, -12: SingularError,
    -13: LapackError, -14: CallbackError, -15: NotHopfError, -16: DimensionError,
    -17: BudgetError, -18: CancelledError,
}


def error_class(status):
    """The HuntingError subclass of a status code."""
    return _BY_STATUS.get(status, HuntingError)


def make_error(status, function, result=None):
    """The exception for a failed call (reads hunting_last_error now; a
    CallbackError or CancelledError also carries hunting_last_callback_status
    as ``callback_status``)."""
    err = error_class(status)(status, function, _lib.last_error(), result)
    if status in (-14, -18):
        err.callback_status = _lib.lib.hunting_last_callback_status()
    return err


def check(status, function):
    """Raise the status's exception unless status is HUNTING_OK."""
    if status != 0:
        raise make_error(status, function)
