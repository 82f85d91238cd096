"""kernel.py: kernels by name, the Gaussian of a chosen cutoff, user kernels from Python functions, and their conversions."""
import math
import threading
from ctypes import byref, c_double, c_int

import numpy as np

from . import _args, _enums, _lib
from ._errors import DomainError, check, error

_c = _lib.c
_EDOM = _lib.CONSTANTS["SPHSTAB_EDOM"]


class KernelInfo:
    """sphstab_kernel_info: name, description, support, norm (C_1, C_2, C_3),
    norm_abserr, breaks (a tuple, the last one the support), edge_continuous,
    user, numeric_df, numeric_d2f."""

    def __init__(self, ci):
        self.name = ci.name.decode() if ci.name else None
        self.description = ci.description.decode() if ci.description else None
        self.support = ci.support
        self.norm = tuple(ci.norm)
        self.norm_abserr = tuple(ci.norm_abserr)
        self.breaks = tuple(ci.breaks[i] for i in range(ci.nbreak))
        self.edge_continuous = bool(ci.edge_continuous)
        self.user = bool(ci.user)
        self.numeric_df = bool(ci.numeric_df)
        self.numeric_d2f = bool(ci.numeric_d2f)

    def __repr__(self):
        return "KernelInfo(%s)" % ", ".join("%s=%r" % kv for kv in vars(self).items())


class _Raised:
    """The exceptions raised by the Python functions of one user kernel.

    The library calls them from inside C calls, possibly from several
    threads at once (the caller's, and its own for the 2D/3D searches); an
    exception cannot unwind through C, so the callback returns NaN to the
    library and hands the exception here.  Each Python call that may
    evaluate the kernel runs under watch(), which holds a slot here for the
    time of its C calls: an exception goes to every slot that is still
    empty, so each call that was running when it was raised re-raises it,
    the same object, once C has returned (and a call that started after
    it does not)."""

    __slots__ = ("_lock", "_slots")

    def __init__(self):
        self._lock = threading.Lock()
        self._slots = []

    def record(self, e):
        with self._lock:
            for s in self._slots:
                if not s:
                    s.append(e)

    def add(self, slot):
        with self._lock:
            self._slots.append(slot)

    def remove(self, slot):
        with self._lock:
            self._slots.remove(slot)


class watch:
    """with watch(kernel, ...): the C calls inside may evaluate these
    kernels (Kernel objects or None); the first exception a Python kernel
    function raised meanwhile is re-raised, as itself, at the end of the
    block (in place of the library's status, which saw only a NaN).  Built-in
    kernels cost nothing."""

    __slots__ = ("_raised", "_slot")

    def __init__(self, *kernels):
        self._raised = [r for r in (k if isinstance(k, _Raised) else getattr(k, "_raised", None) for k in kernels)
                        if r is not None]
        self._slot = []

    def __enter__(self):
        for r in self._raised:
            r.add(self._slot)
        return self

    def __exit__(self, et, ev, tb):
        for r in self._raised:
            r.remove(self._slot)
        if self._slot and ev is not self._slot[0]:
            raise self._slot[0]
        return False


class Kernel:
    """A kernel of the library: a built-in one (kernel("quartic")), a Gaussian
    of a chosen cutoff (Kernel.gaussian(8)) or a user kernel
    (Kernel.from_function).  A kernel the library allocated is freed when
    the last Python reference to it goes; scenes and simulations keep a
    reference to their kernel, so it outlives them.  Kernels are immutable
    and may be used from several threads."""

    __slots__ = ("_ptr", "_owned", "_keep", "_raised", "__weakref__")

    def __init__(self, *args, **kw):
        raise TypeError("sphstab: use sphstab.kernel(name), Kernel.gaussian(cutoff) or Kernel.from_function(...)")

    @classmethod
    def _wrap(cls, ptr, owned, keep=None, raised=None):
        k = object.__new__(cls)
        k._ptr = ptr
        k._owned = owned
        k._keep = keep
        k._raised = raised  # a user kernel's _Raised, None for the library's own
        return k

    def __del__(self):
        # No scene or simulation refers to it any more (they hold references).
        if getattr(self, "_owned", False) and self._ptr:
            ptr, self._ptr = self._ptr, None
            try:
                _c.sphstab_kernel_free(ptr)
            except Exception:  # interpreter shutdown: the library may be gone
                pass

    @classmethod
    def gaussian(cls, cutoff):
        """The Gaussian exp(-q^2) truncated at q = cutoff and renormalised
        (sphstab_kernel_gaussian_alloc); cutoff in [1, 26]."""
        st = c_int(0)
        ptr = _c.sphstab_kernel_gaussian_alloc(float(cutoff), byref(st))
        if not ptr:
            raise error(st.value, context="Kernel.gaussian(%r)" % (cutoff,))
        return cls._wrap(ptr.value, True)

    @classmethod
    def from_function(cls, name, support, f, df=None, d2f=None, norm=(0.0, 0.0, 0.0)):
        """A user kernel (sphstab_kernel_alloc): f(q) on [0, support), and
        optionally f'(q), f''(q) and the normalisations C_1..C_3 (0: computed).
        The functions must be pure; they are called from C, possibly from
        several threads and, for a simulation, at every step (slowly: each
        call goes through the Python interpreter).  An exception raised by
        one of them (or by float() of its value) is re-raised, the same
        object, by the call that made the library evaluate the kernel
        (this one, a Scene, a Simulation step, ...), once the library has
        returned; the library itself sees a NaN.  A NaN returned refuses
        the kernel with DomainError."""
        raised = _Raised()

        def wrap(fn):
            if fn is None:
                return _lib.KERNEL_FN()

            def cb(q, data):
                try:
                    return float(fn(q))
                except BaseException as e:  # never let an exception unwind into C
                    raised.record(e)
                    return math.nan
            return _lib.KERNEL_FN(cb)

        d = _lib.CKernelDef()
        d.name = str(name).encode()
        d.support = float(support)
        fns = (wrap(f), wrap(df), wrap(d2f))
        d.f, d.df, d.d2f = fns
        d.norm[:] = [float(x) for x in norm]
        st = c_int(0)
        k = None
        with watch(raised):
            ptr = _c.sphstab_kernel_alloc(byref(d), byref(st))
            if ptr:  # freed with k if a callback raised all the same
                k = cls._wrap(ptr.value, True, keep=fns, raised=raised)
        if k is None:
            raise error(st.value, context="Kernel.from_function(%r)" % (name,))
        return k

    # -- properties ------------------------------------------------------

    @property
    def name(self):
        return _c.sphstab_kernel_name(self._ptr).decode()

    @property
    def support(self):
        """kappa, in units of h."""
        return _c.sphstab_kernel_support(self._ptr)

    def info(self):
        ci = _lib.CKernelInfo()
        check(_c.sphstab_kernel_get_info(self._ptr, byref(ci)), "Kernel.info")
        return KernelInfo(ci)

    def __repr__(self):
        return "sphstab.kernel(%r)" % self.name if not self._owned else "<sphstab.Kernel %s>" % self.name

    def __eq__(self, other):
        return isinstance(other, Kernel) and other._ptr == self._ptr

    def __hash__(self):
        return hash(self._ptr)

    # -- evaluation (one C call per point: the C API has no batch form) ----

    def eval(self, u, h, dim=1):
        """(W, W', W'') at distances u with smoothing length h (arrays
        broadcast) in dimension dim (sphstab_kernel_eval)."""
        dim = _args.integer(dim, "dim", 1, 3, "Kernel.eval")
        u, h = np.broadcast_arrays(_args.f64(u), _args.f64(h))
        w, dw, d2w = (np.empty(u.shape) for _ in range(3))
        a, b, c2 = c_double(), c_double(), c_double()
        with watch(self):
            self._eval_loop(dim, u, h, w, dw, d2w, a, b, c2)
        if w.shape == ():
            return float(w), float(dw), float(d2w)
        return w, dw, d2w

    def _eval_loop(self, dim, u, h, w, dw, d2w, a, b, c2):
        for i in np.ndindex(u.shape):
            st = _c.sphstab_kernel_eval(self._ptr, dim, float(u[i]), float(h[i]),
                                        byref(a), byref(b), byref(c2))
            if st:
                raise error(st, context="Kernel.eval(u=%r, h=%r)" % (float(u[i]), float(h[i])))
            w[i], dw[i], d2w[i] = a.value, b.value, c2.value

    def _real(self, fn, what, *args):
        with watch(self):
            x = fn(self._ptr, *args)
        if math.isnan(x):
            raise DomainError(_EDOM, context="%s%r of %s" % (what, args, self.name))
        return x

    def odd_w2_sum(self, h_over_dx):
        """Sigma(h/dx): the sum of f'' over the odd shells (sphstab_odd_w2_sum)."""
        return _each(h_over_dx, lambda x: self._real(_c.sphstab_odd_w2_sum, "odd_w2_sum", x))

    def h_from_support_radius(self, radius):
        return _each(radius, lambda x: self._real(_c.sphstab_h_from_support_radius,
                                                  "h_from_support_radius", x))

    def h_from_dehnen_aly(self, h_da, dim=1):
        d = _args.integer(dim, "dim", 1, 3, "Kernel.h_from_dehnen_aly")
        return _each(h_da, lambda x: self._real(_c.sphstab_h_from_dehnen_aly, "h_from_dehnen_aly", d, x))

    def h_over_dx_limit(self):
        """The h/dx that a scene of this kernel must stay below (4096 shells)."""
        return self._real(_c.sphstab_h_over_dx_limit, "h_over_dx_limit")


def _each(x, fn):
    a = _args.f64(x)
    if a.shape == ():
        return fn(float(a))
    out = np.empty(a.shape)
    for i in np.ndindex(a.shape):
        out[i] = fn(float(a[i]))
    return out


_builtin = {}
_builtin_lock = threading.Lock()


def _builtins():
    if _builtin:  # filled once, then only read
        return list(_builtin.values())
    with _builtin_lock:
        if not _builtin:
            for i in range(_c.sphstab_kernel_count()):
                ptr = _c.sphstab_kernel_get(i).value
                _builtin[ptr] = Kernel._wrap(ptr, False)
        return list(_builtin.values())


def kernels():
    """The built-in kernels, in the library's table order."""
    return _builtins()


def kernel(name):
    """A built-in kernel by name ("cubic", "wendland-c2", ...); a Kernel is
    returned as it is."""
    if isinstance(name, Kernel):
        return name
    if not isinstance(name, str):
        raise TypeError("sphstab: a kernel is a name or a Kernel, not %r" % (name,))
    i = _enums.find(_enums.KERNEL, name)  # the library's reading: any case, '_' for '-'
    if i is None:
        raise _enums.unknown(_enums.KERNEL, name, "kernel")
    return _builtins()[i]


def from_pointer(ptr, owner=None):
    """The Kernel of a pointer the library returned: a built-in one, or owner
    (the Kernel a scene was built with) when it is that one."""
    if not ptr:
        return None
    if not _builtin:
        _builtins()
    if ptr in _builtin:
        return _builtin[ptr]
    if owner is not None and owner._ptr == ptr:
        return owner
    raise RuntimeError("sphstab: internal: kernel pointer 0x%x of unknown origin" % ptr)
