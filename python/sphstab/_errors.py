"""errors.py: the library's status codes as exceptions, with its message and the offending parameter."""
from . import _lib


class Error(Exception):
    """A sphstab status other than SPHSTAB_OK.

    status   the C status code (SPHSTAB_EINVAL, ...)
    message  the library's sentence for it (sphstab_strerror)
    field    the member of sphstab_params that is wrong, when the library
             names one (sphstab_params_check_field), else None
    reason   the library's sentence saying why that field is wrong, or None
    """

    def __init__(self, status, field=None, reason=None, context=None):
        self.status = status
        self.message = strerror(status)
        self.field = field
        self.reason = reason
        self.context = context
        # The field and its reason first, the status's sentence after them
        # (as sphstab-map prints the library's messages).
        text = self.message
        if field is not None:
            text = "%s: %s (%s)" % (field, reason, self.message)
        if context:
            text = "%s: %s" % (context, text)
        super().__init__(text)


class InvalidError(Error, ValueError):
    """SPHSTAB_EINVAL: a NULL pointer, an unknown name or enum value."""


class DomainError(Error, ValueError):
    """SPHSTAB_EDOM: a number outside its domain, or a result out of range."""


class NoMemoryError(Error, MemoryError):
    """SPHSTAB_ENOMEM: an allocation failed."""


class NotSupportedError(Error, NotImplementedError):
    """SPHSTAB_ENOTSUP: a valid request this version does not support."""


class NoConvergenceError(Error, ArithmeticError):
    """SPHSTAB_ENOCONV: an iterative search or quadrature did not converge."""


class BlowupError(Error, FloatingPointError):
    """SPHSTAB_EBLOWUP: a simulation step produced a non-finite state.

    done    the steps completed before it (the state is the last finite one)
    record  for Simulation.record, the samples recorded up to then
    """
    done = None
    record = None


_BY_STATUS = {
    _lib.CONSTANTS["SPHSTAB_EINVAL"]: InvalidError,
    _lib.CONSTANTS["SPHSTAB_EDOM"]: DomainError,
    _lib.CONSTANTS["SPHSTAB_ENOMEM"]: NoMemoryError,
    _lib.CONSTANTS["SPHSTAB_ENOTSUP"]: NotSupportedError,
    _lib.CONSTANTS["SPHSTAB_ENOCONV"]: NoConvergenceError,
    _lib.CONSTANTS["SPHSTAB_EBLOWUP"]: BlowupError,
}


def strerror(status):
    """The library's sentence for a status code (an int)."""
    from . import _args  # (_args raises the exceptions of this module)
    return _lib.c.sphstab_strerror(_args.integer(status, "status", _args.INT_MIN, _args.INT_MAX, "strerror")).decode()


def error(status, field=None, reason=None, context=None):
    """The exception of a status (Error itself for a code this version does not know)."""
    return _BY_STATUS.get(status, Error)(status, field, reason, context)


def check(status, context=None):
    """Raise the exception of a failing status."""
    if status != 0:
        raise error(status, context=context)
