"""fit.py: growth fits of recorded series (sphstab_fit_growth, sphstab_fit_recurrence)."""
from ctypes import byref, c_double

from . import _args, _lib
from ._errors import error

_c = _lib.c


class GrowthFit:
    """sphstab_growth_fit: factor (per step), rate (per unit time),
    rate_stderr, the window first..last (inclusive) and max_dev."""

    __slots__ = ("factor", "rate", "rate_stderr", "first", "last", "max_dev")

    def __init__(self, cf):
        for n in self.__slots__:
            setattr(self, n, getattr(cf, n))

    def __repr__(self):
        return "GrowthFit(%s)" % ", ".join("%s=%r" % (n, getattr(self, n)) for n in self.__slots__)


def _series(a):
    s = _args.f64(a)
    if s.ndim != 1:
        raise ValueError("sphstab: a series is one-dimensional, not of shape %s" % (s.shape,))
    return s


def fit_growth(a, dt):
    """The exponential growth of the series a (n >= 8) with time step dt."""
    s = _series(a)
    f = _lib.CGrowthFit()
    st = _c.sphstab_fit_growth(s, s.size, float(dt), byref(f))
    if st:
        raise error(st, context="fit_growth")
    return GrowthFit(f)


def fit_recurrence(a, first=0, last=None):
    """(2B, C) of a_{i+1} = 2B a_i - C a_{i-1} fitted over a[first..last]
    (last None: the end)."""
    s = _series(a)
    # The window lies in the series: first in [0, size - 1], last in
    # [first, size - 1] (the library judges its length).
    first = _args.integer(first, "first", 0, s.size - 1, "fit_recurrence")
    last = s.size - 1 if last is None else _args.integer(last, "last", first, s.size - 1, "fit_recurrence")
    two_b, c = c_double(), c_double()
    st = _c.sphstab_fit_recurrence(s, first, last, byref(two_b), byref(c))
    if st:
        raise error(st, context="fit_recurrence")
    return two_b.value, c.value
