"""_args.py: the checks of what the binding hands to C: integers (never wrapped, rounded or truncated), arrays in, out= arrays.

ctypes converts a Python int to a C integer modulo 2^bits without a word
(-1 becomes SIZE_MAX, 2^32 + 2 becomes the int 2), and int() truncates a
float (2.9 becomes 2); numpy passes an unaligned array's address as it is.
Every integer the package passes to C therefore goes through integer() (or
integers() for an array of them), every array of doubles through f64() and
every out= array through out_array(): one rule each, stated here once
(docs/python.md, "Conventions").
"""
import ctypes
import operator

import numpy as np

from . import _lib
from ._errors import DomainError, InvalidError, NoMemoryError

_EDOM = _lib.CONSTANTS["SPHSTAB_EDOM"]
_EINVAL = _lib.CONSTANTS["SPHSTAB_EINVAL"]
_ENOMEM = _lib.CONSTANTS["SPHSTAB_ENOMEM"]


def _bits(t):
    return 8 * ctypes.sizeof(t)


INT_MIN, INT_MAX = -(1 << (_bits(ctypes.c_int) - 1)), (1 << (_bits(ctypes.c_int) - 1)) - 1
UINT_MAX = (1 << _bits(ctypes.c_uint)) - 1
LONG_MIN, LONG_MAX = -(1 << (_bits(ctypes.c_long) - 1)), (1 << (_bits(ctypes.c_long) - 1)) - 1
SIZE_MAX = (1 << _bits(ctypes.c_size_t)) - 1
F64 = np.dtype(np.float64)


def integer(value, name, lo, hi, context=None, invalid=False):
    """value as a Python int for the integer argument name of a C call.

    Accepted: a Python int or a numpy integer (what operator.index takes),
    not a bool and not a float, even an integral one (2.0): TypeError.  A
    value outside [lo, hi] (the C type's range, or the argument's own) is
    a DomainError (a ValueError) with .field = name and the range in
    .reason; InvalidError (also a ValueError) with invalid=True, for the
    fields of sphstab_params, which the library judges with EINVAL."""
    if isinstance(value, (bool, np.bool_)):
        raise TypeError("sphstab: %s must be an integer, not the bool %r" % (name, value))
    try:
        i = operator.index(value)
    except TypeError:
        raise TypeError("sphstab: %s must be an integer, not %r" % (name, value)) from None
    if not lo <= i <= hi:
        exc, st = (InvalidError, _EINVAL) if invalid else (DomainError, _EDOM)
        raise exc(st, field=name, reason="%d is outside [%d, %d]" % (i, lo, hi), context=context)
    return i


def size(value, name, context=None, hi=SIZE_MAX):
    """integer() for a size_t: a count, an index or a stride, in [0, hi]."""
    return integer(value, name, 0, hi, context)


def integers(values, name, count, dtype, lo, hi, context=None):
    """values (a sequence or array of count integers) as a C-contiguous
    array of dtype, each element checked as integer() checks one: an array
    of floats or bools is a TypeError, not rounded."""
    flat = np.asarray(values, dtype=object).reshape(-1)
    if flat.size != count:
        raise ValueError("sphstab: %s has %d components, want %d" % (name, flat.size, count))
    return np.array([integer(v, "%s[%d]" % (name, i), lo, hi, context) for i, v in enumerate(flat)],
                    dtype=dtype)


def f64(x):
    """x as a C-contiguous, aligned float64 array, copied only when it must
    be (a scalar stays 0-dimensional).  A complex value is a TypeError (its
    imaginary part would be dropped)."""
    if type(x) is np.ndarray and x.dtype is F64:
        a = x
    else:
        a = np.asarray(x)
        if a.dtype.kind == "c":
            raise TypeError("sphstab: a complex array where real numbers are expected")
        a = np.asarray(a, dtype=np.float64)
    flags = a.flags
    if flags.c_contiguous and flags.aligned:
        return a
    return np.array(a, dtype=np.float64, order="C")  # a new array is aligned


def empty(shape, context=None):
    """np.empty(shape), with numpy's refusal of a size it cannot allocate
    (MemoryError, or ValueError past the address space) as NoMemoryError."""
    try:
        return np.empty(shape)
    except (MemoryError, ValueError):
        raise NoMemoryError(_ENOMEM, context=context) from None


def out_array(out, shape, name="out"):
    """Check an out= array for results of shape: TypeError unless it is a
    numpy ndarray; ValueError unless its dtype is float64, its shape is
    shape and it is writable.  Any strides and alignment are allowed (the
    caller writes through direct_stride() or a copy)."""
    if type(out) is not np.ndarray:
        raise TypeError("sphstab: %s must be a numpy array, not %s" % (name, type(out).__name__))
    if out.dtype is not F64:
        raise ValueError("sphstab: %s must be a float64 array, not %s" % (name, out.dtype))
    if out.shape != shape:
        raise ValueError("sphstab: %s must have the modes' shape %s, not %s" % (name, shape, out.shape))
    if not out.flags.writeable:
        raise ValueError("sphstab: %s is read-only" % name)
    return out


def direct_stride(out, *inputs):
    """The stride in doubles at which C may write the 1-D array out in
    place, or None when it must not: another dimension, a stride that is
    not a positive multiple of a double, an unaligned address, or memory
    shared with one of inputs (C would read what it has written)."""
    if out.ndim != 1 or not out.flags.aligned:
        return None
    step = out.strides[0]
    if step <= 0 or step % 8:
        return None
    for a in inputs:
        if a is not None and np.may_share_memory(out, a):
            return None
    return step // 8
