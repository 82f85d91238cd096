"""scene.py: a planned scene: the analysis per mode on numpy arrays through the batch calls, the searches and the map cells."""
import ctypes
from ctypes import addressof, byref, c_double, c_int, c_size_t, c_void_p, sizeof

import numpy as np

from . import _args, _lib, _enums as enums
from . import _params
from ._handle import Handle
from ._kernel import watch
from ._errors import DomainError, error

_c = _lib.c
_EDOM = _lib.CONSTANTS["SPHSTAB_EDOM"]
CELL_VERDICT = _lib.CONSTANTS["SPHSTAB_CELL_VERDICT"]
CELL_DT_MAX = _lib.CONSTANTS["SPHSTAB_CELL_DT_MAX"]
CELL_CRITERION = _lib.CONSTANTS["SPHSTAB_CELL_CRITERION"]
CELL_GROWTH = _lib.CONSTANTS["SPHSTAB_CELL_GROWTH"]
CELL_ALL = _lib.CONSTANTS["SPHSTAB_CELL_ALL"]

# The calls a map makes once per row, bound once with plain addresses
# (_lib.raw): set_params, set_material, density and sound_speed.
_SET_PARAMS = _lib.raw("sphstab_scene_set_params")
_SET_MATERIAL = _lib.raw("sphstab_scene_set_material")
_DENSITY = _lib.raw("sphstab_scene_density")
_SOUND_SPEED = _lib.raw("sphstab_scene_sound_speed")
# The scene's dim and order, asked at every call that sizes something by
# them (under the same hold as the call, so that a set_params in another
# thread cannot change them in between): never a cached value.
_DIM = _lib.raw("sphstab_scene_dim")
_ORDER = _lib.raw("sphstab_scene_order")


_f64 = _args.f64  # C-contiguous, aligned float64; a scalar stays 0-dimensional


class Cell:
    """sphstab_cell: the parts named in computed are set, the others are None.

    verdict (CellVerdict) and scene_verdict (Verdict), dt_max (inf: no
    limit), criterion and criterion_sign, theta (an array of dim
    components), rate, and boundary_grows (with the criterion: True when
    a zone-boundary mode of the criterion grows for every dt)."""

    __slots__ = ("computed", "verdict", "scene_verdict", "dt_max", "criterion",
                 "criterion_sign", "theta", "rate", "boundary_grows")

    def __init__(self, cc, dim, one_mode):
        m = cc.computed
        self.computed = m
        has_dt = bool(m & (CELL_VERDICT | CELL_DT_MAX))
        self.verdict = enums.CellVerdict.parse(cc.verdict) if m & CELL_VERDICT else None
        self.scene_verdict = enums.Verdict.parse(cc.scene_verdict) if has_dt else None
        self.dt_max = cc.dt_max if has_dt else None
        self.criterion = cc.criterion if m & CELL_CRITERION else None
        self.criterion_sign = cc.criterion_sign if m & CELL_CRITERION else None
        self.theta = np.array(cc.theta[:dim]) if (m & CELL_GROWTH or one_mode) else None
        self.rate = cc.rate if m & CELL_GROWTH else None
        self.boundary_grows = bool(cc.boundary_grows > 0) if m & CELL_CRITERION else None

    def __repr__(self):
        return "Cell(%s)" % ", ".join("%s=%r" % (n, getattr(self, n)) for n in self.__slots__)


class Scene:
    """A planned scene (sphstab_scene): Scene(kernel="cubic", h=1.3) or
    Scene(params, **changes).  Keyword arguments are the fields of
    sphstab_params (see Params), with the library's defaults.

    The per-mode functions take theta as an array: in 1D any shape, one
    mode per element (theta = k dx); in 2D/3D shape (..., dim), one mode
    per row.  They return arrays of the modes' shape (a float for a single
    mode) and go through the library's batch calls (one C call for all
    modes).  Errors raise sphstab.Error subclasses; planning errors name
    the offending field (.field, .reason).

    Thread-safety: evaluations may run in several threads at once (the
    library releases the GIL); set_params, set_material and close wait for
    running evaluations and hold the others back.  close() (or a with
    block) frees the C scene at once; otherwise it is freed with the
    object."""

    def __init__(self, params=None, **kw):
        p = _params.make(params, kw)
        cp = p._to_c()
        st = c_int(0)
        with watch(p.kernel):  # a user kernel's exception, raised as itself
            ptr = _c.sphstab_scene_alloc(byref(cp), byref(st))
            if not ptr:
                _params.raise_for(cp, st.value, "Scene")
            # (freed with the object if a kernel function raised all the same)
            self._h = Handle(ptr.value, _c.sphstab_scene_free, "scene")
        self._kernel = p.kernel  # keeps a library-allocated kernel alive
        self._cp = cp  # the parameters as given (lattice not resolved): set_params' base

    # -- lifetime ------------------------------------------------------------

    def close(self):
        self._h.close()

    @property
    def closed(self):
        return self._h.closed

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _call(self, fn, *args, context=None):
        st = self._h.shared(fn, *args)
        if st:
            raise error(st, context=context)

    # -- parameters ----------------------------------------------------------

    @property
    def params(self):
        """A copy of the scene's parameters (sphstab_scene_get_params)."""
        cp = _lib.CParams()
        self._call(_c.sphstab_scene_get_params_size, byref(cp), sizeof(cp), context="Scene.params")
        return _params.Params._from_c(cp, self._kernel)

    def set_params(self, params=None, **kw):
        """Re-plan for new parameters: a Params, or changes to the current
        ones as keyword arguments.  Transactional: on failure the scene is
        unchanged (and the exception names the field).  The changes apply to
        the parameters as they were given, so a lattice left to its default
        follows a change of dim."""
        if params is not None:
            p = _params.make(params, kw)
            new, kern = p._to_c(), p.kernel
            changes = None
        else:
            # Changes only (a map re-plans once per row): the values are
            # converted first (a TypeError changes nothing), then written
            # into the scene's own struct, field by field, and written back
            # if the library refuses them; no struct is built or copied.
            kern, changes = self._kernel, []
            for name, value in kw.items():
                v = _params.convert(name, value)
                if name == "kernel":
                    kern, v = v, (None if v is None else v._ptr)
                changes.append((name, v))
            _params.refuse_ignored_changes(self._cp, changes)

        refused = []  # the parameters the library refused, for the exception
        w = watch(self._kernel, kern)

        def run(ptr):
            prev = _lib.CParams.from_buffer_copy(self._cp) if w._raised else None
            if changes is None:
                st = _SET_PARAMS(ptr, addressof(new))
                if st == 0:
                    self._cp = new
                else:
                    refused.append(new)
            else:
                cp = self._cp
                old = [(name, getattr(cp, name)) for name, _ in changes]
                for name, v in changes:
                    setattr(cp, name, v)
                st = _SET_PARAMS(ptr, addressof(cp))
                if st:
                    refused.append(_lib.CParams.from_buffer_copy(cp))
                    for name, v in old:
                        setattr(cp, name, v)
            if st == 0 and w._slot:
                # A kernel function raised (the library saw a NaN) and the
                # plan was accepted all the same: back to the previous one,
                # so that a failed set_params leaves the scene as it was.
                _SET_PARAMS(ptr, addressof(prev))
                ctypes.memmove(addressof(self._cp), addressof(prev), ctypes.sizeof(prev))
                return st
            if st == 0:
                self._kernel = kern
            return st
        with w:
            st = self._h.exclusive(run)
            if st:
                _params.raise_for(refused[0], st, "Scene.set_params")

    def set_material(self, rho0, bulk_modulus):
        """New rho0 and K, everything else kept (O(1))."""
        r, k = float(rho0), float(bulk_modulus)

        def run(ptr):
            st = _SET_MATERIAL(ptr, r, k)
            if st == 0:
                self._cp.rho0, self._cp.bulk_modulus = r, k
            return st
        st = self._h.exclusive(run)
        if st:
            raise error(st, context="Scene.set_material(%r, %r)" % (rho0, bulk_modulus))

    def set_threads(self, threads):
        """The threads the 2D/3D searches may use: 1 serial (the default),
        0 every core; the results are the same bit for bit."""
        n = _args.integer(threads, "threads", 0, _args.INT_MAX, "Scene.set_threads")
        st = self._h.exclusive(lambda ptr: _c.sphstab_scene_set_threads(ptr, n))
        if st:
            raise error(st, context="Scene.set_threads(%r)" % (threads,))

    threads = property(lambda self: int(self._real(_c.sphstab_scene_threads)),
                       doc="The threads of the 2D/3D searches (set_threads).")

    def _real(self, fn):
        return self._h.shared(fn)

    density = property(lambda self: self._real(_DENSITY),
                       doc="The uniform density of the scene's estimator.")
    stress = property(lambda self: self._real(_c.sphstab_scene_stress),
                      doc="The stress T, positive in tension.")
    sound_speed = property(lambda self: self._real(_SOUND_SPEED))
    shells = property(lambda self: int(self._real(_c.sphstab_scene_shells)))
    dim = property(lambda self: int(self._real(_DIM)), doc="The dimension (sphstab_scene_dim).")
    order = property(lambda self: int(self._real(_ORDER)),
                     doc="The order of the amplification matrix (sphstab_scene_order), at most SPHSTAB_MAX_ORDER.")
    lattice = property(lambda self: enums.Lattice.parse(self._real(_c.sphstab_scene_lattice)))

    # -- modes -----------------------------------------------------------------
    #
    # Each evaluation runs as one function of the scene's pointer under
    # self._h.shared: it asks the library for the scene's dim and order
    # there, shapes theta and sizes every buffer by those answers, and makes
    # its C calls, so that what C writes always fits (a set_params changing
    # the order, as a change of integrator does, waits for it).

    def _eval(self, run, context):
        """run(ptr) -> (status, result) under a shared hold; raise for a status."""
        st, res = self._h.shared(run)
        if st:
            raise error(st, context=context)
        return res

    @staticmethod
    def _theta(th, dim):
        """(flat contiguous modes, the modes' shape) of the converted theta th
        for a scene of dimension dim."""
        if dim == 1:
            return (th if th.ndim == 1 else th.reshape(-1)), th.shape
        if th.ndim == 0 or th.shape[-1] != dim:
            raise ValueError("sphstab: a %dD scene takes theta of shape (..., %d), not %s" % (dim, dim, th.shape))
        return th.reshape(-1, dim), th.shape[:-1]

    @staticmethod
    def _out(a, shape):
        if len(shape) == 1:
            return a
        a = a.reshape(shape + a.shape[1:])
        return float(a) if a.shape == () else a

    def _rate_like(self, name, theta, out):
        th0 = _f64(theta)

        def run(ptr):
            dim = _DIM(ptr)
            th, shape = self._theta(th0, dim)
            n = th.shape[0]
            fn = self._batch[name] if dim == 1 else self._batch_k[name]
            if out is not None:
                _args.out_array(out, shape)
                step = _args.direct_stride(out, th)
                if step is not None:
                    # Straight into out, at its stride (the batch calls take one).
                    return fn(ptr, n, th, dim, c_void_p(out.ctypes.data), step), out
            res = np.empty(n)
            st = fn(ptr, n, th, dim, res, 1)
            if out is None:
                return st, self._out(res, shape)
            if st == 0:
                out[...] = res.reshape(shape)
            return st, out
        return self._eval(run, "Scene.%s" % name)

    def growth_rate(self, theta, out=None):
        """ln|lambda_max| / dt per mode (sphstab_growth_rate_n / _kn); out: an
        array of the modes' shape to write into (a 1-D view at any stride is
        written in place, e.g. a column of a map)."""
        return self._rate_like("growth_rate", theta, out)

    def growth_semidiscrete(self, theta, out=None):
        """The dt -> 0 rate per mode (sphstab_growth_semidiscrete_n / _kn)."""
        return self._rate_like("growth_semidiscrete", theta, out)

    def growth_factor(self, theta, out=None):
        """|lambda_max| per step (sphstab_growth_factor_n / _kn)."""
        return self._rate_like("growth_factor", theta, out)

    _NAMES = ("growth_rate", "growth_semidiscrete", "growth_factor")
    _batch = {n: getattr(_c, "sphstab_%s_n" % n) for n in _NAMES}
    _batch_k = {n: getattr(_c, "sphstab_%s_kn" % n) for n in _NAMES}

    def rs(self, theta):
        """(r, s) per mode: in 1D two arrays of the modes' shape; in 2D/3D
        the dim x dim matrices R and S, shape (..., dim, dim)."""
        th0 = _f64(theta)

        def run(ptr):
            d = _DIM(ptr)
            th, shape = self._theta(th0, d)
            n = th.shape[0]
            if d == 1:
                r, s = np.empty(n), np.empty(n)
                st = _c.sphstab_rs_n(ptr, n, th, 1, r, s, 1)
                return st, (self._out(r, shape), self._out(s, shape))
            r, s = np.empty((n, d, d)), np.empty((n, d, d))
            st = _c.sphstab_rs_kn(ptr, n, th, d, r, s, d * d)
            return st, (r.reshape(shape + (d, d)), s.reshape(shape + (d, d)))
        return self._eval(run, "Scene.rs")

    def stiffness_eigenvalues(self, theta):
        """(mu, flutter) per mode: the eigenvalues of the mode's S (S_eff
        for an elastic solid), complex, shape (..., dim), by increasing real
        part, and whether the mode flutters (a pair off the real axis beyond
        the round-off rule), bool of the modes' shape
        (sphstab_stiffness_eigenvalues_k, one C call per mode)."""
        th0 = _f64(theta)

        def run(ptr):
            d = _DIM(ptr)
            th, shape = self._theta(th0, d)
            th = np.ascontiguousarray(th.reshape(-1, d))
            n = th.shape[0]
            re, im = np.empty((n, d)), np.empty((n, d))
            fl = np.zeros(n, dtype=bool)
            f = c_int()
            for i in range(n):
                st = _c.sphstab_stiffness_eigenvalues_k(ptr, th[i], re[i], im[i], byref(f))
                if st != 0:
                    return st, None
                fl[i] = f.value != 0
            mu = (re + 1j * im).reshape(shape + (d,))
            return 0, (mu, bool(fl[0]) if shape == () else fl.reshape(shape))
        return self._eval(run, "Scene.stiffness_eigenvalues")

    def eigenvalues(self, theta):
        """The eigenvalues of the amplification matrix per mode, complex,
        shape (..., order), by decreasing modulus."""
        th0 = _f64(theta)

        def run(ptr):
            d, o = _DIM(ptr), _ORDER(ptr)
            th, shape = self._theta(th0, d)
            n = th.shape[0]
            re, im = np.empty((n, o)), np.empty((n, o))
            if d == 1:
                st = _c.sphstab_eigenvalues_n(ptr, n, th, 1, re, im, o)
            else:
                st = _c.sphstab_eigenvalues_kn(ptr, n, th, d, re, im, o)
            return st, (re + 1j * im).reshape(shape + (o,))
        return self._eval(run, "Scene.eigenvalues")

    def amplification(self, theta):
        """The amplification matrix per mode, shape (..., order, order)
        (sphstab_amplification_n / _kn: one C call for all modes)."""
        th0 = _f64(theta)

        def run(ptr):
            d, o = _DIM(ptr), _ORDER(ptr)
            th, shape = self._theta(th0, d)
            out = np.empty((th.shape[0], o, o))
            fn = _c.sphstab_amplification_n if d == 1 else _c.sphstab_amplification_kn
            st = fn(ptr, th.shape[0], th, d, out, o * o)
            return st, out.reshape(shape + (o, o))
        return self._eval(run, "Scene.amplification")

    def s_roundoff(self, theta):
        """The round-off bound of s(theta) (1D only; one C call per mode)."""
        th = _f64(theta)
        th, shape = th.reshape(-1), th.shape
        out = np.empty(th.shape[0])
        x = c_double()
        for i in range(th.shape[0]):
            self._call(_c.sphstab_s_roundoff, float(th[i]), byref(x), context="Scene.s_roundoff")
            out[i] = x.value
        return self._out(out, shape)

    def growth_rate_materials(self, theta, rho0, bulk_modulus=None):
        """The growth rate of the one mode theta over many stress states:
        rho0 and bulk_modulus (None: the scene's K) broadcast together; one
        call (sphstab_growth_rate_materials)."""
        t = _f64(theta).reshape(-1)
        if bulk_modulus is None:
            r0 = _f64(rho0)
            k = None
        else:
            r0, k = _f64(rho0), _f64(bulk_modulus)
            both = np.broadcast_shapes(r0.shape, k.shape)  # (read-only views, copied where strided)
            r0, k = _f64(np.broadcast_to(r0, both)), _f64(np.broadcast_to(k, both))
        shape = r0.shape
        r0 = r0.reshape(-1)
        if k is not None:
            k = k.reshape(-1)

        def run(ptr):
            d = _DIM(ptr)
            if t.size != d:
                raise ValueError("sphstab: growth_rate_materials takes one mode of %d components" % d)
            out = np.empty(r0.size)
            return _c.sphstab_growth_rate_materials(ptr, t, r0.size, r0, k, 1, out, 1), self._out(out, shape)
        return self._eval(run, "Scene.growth_rate_materials")

    # -- searches ------------------------------------------------------------------

    def _scalar(self, fn, what):
        x = c_double()
        self._call(fn, byref(x), context="Scene.%s" % what)
        return x.value

    def criterion(self):
        """The summed-W'' criterion (positive: unstable for every dt)."""
        return self._scalar(_c.sphstab_criterion, "criterion")

    def dt_max(self):
        """The largest stable dt (0: none; inf: no limit)."""
        return self._scalar(_c.sphstab_dt_max, "dt_max")

    def long_wave_speed(self):
        return self._scalar(_c.sphstab_long_wave_speed, "long_wave_speed")

    def stability(self):
        """(Verdict, dt_max) from the one search (sphstab_stability)."""
        v, dt = c_int(), c_double()
        self._call(_c.sphstab_stability, byref(v), byref(dt), context="Scene.stability")
        return enums.Verdict.parse(v.value), dt.value

    def max_growth(self):
        """The fastest-growing mode and its rate: (theta, rate), theta a float
        in 1D (sphstab_max_growth) and an array of dim components in 2D/3D
        (sphstab_max_growth_k)."""
        def run(ptr):
            rate = c_double()
            d = _DIM(ptr)
            if d == 1:
                th = c_double()
                st = _c.sphstab_max_growth(ptr, byref(th), byref(rate))
                return st, (th.value, rate.value)
            th = np.zeros(d)
            st = _c.sphstab_max_growth_k(ptr, th, byref(rate))
            return st, (th, rate.value)
        return self._eval(run, "Scene.max_growth")

    # -- map cells --------------------------------------------------------------------

    def cell(self, theta=None, what=CELL_ALL):
        """sphstab_cell_eval at the scene's dt: every mode (theta None) or the
        one mode theta; what is a mask of CELL_VERDICT, CELL_DT_MAX,
        CELL_CRITERION, CELL_GROWTH (CELL_ALL)."""
        th = None if theta is None else _f64(theta).reshape(-1)
        mask = _args.integer(what, "what", 0, _args.UINT_MAX, "Scene.cell")

        def run(ptr):
            d = _DIM(ptr)
            if th is not None and th.size != d:
                raise ValueError("sphstab: a cell's mode has %d components" % d)
            cc = _lib.CCell()
            st = _c.sphstab_cell_eval(ptr, th, mask, byref(cc))
            return st, (None if st else Cell(cc, d, th is not None))
        return self._eval(run, "Scene.cell")

    def material_from_stress(self, stress, sound_speed):
        """(rho0, K) of the stress state T, c on this scene
        (sphstab_material_from_stress); arrays broadcast, one call per state."""
        t, c = np.broadcast_arrays(_f64(stress), _f64(sound_speed))
        rho0, k = np.empty(t.shape), np.empty(t.shape)
        a, b = c_double(), c_double()
        for i in np.ndindex(t.shape):
            self._call(_c.sphstab_material_from_stress, float(t[i]), float(c[i]), byref(a), byref(b),
                       context="Scene.material_from_stress(%r, %r)" % (float(t[i]), float(c[i])))
            rho0[i], k[i] = a.value, b.value
        if t.shape == ():
            return float(rho0), float(k)
        return rho0, k


def cell_cost(params=None, theta=None, what=CELL_ALL, **kw):
    """(plan, cell): the estimated work of planning a scene of these
    parameters and of one cell on it, in shell terms (sphstab_cell_cost)."""
    p = _params.make(params, kw)
    cp = p._to_c()
    plan, cell = c_double(), c_double()
    th = None if theta is None else _f64(theta).reshape(-1)
    if th is not None and th.size != cp.dim:
        raise ValueError("sphstab: cell_cost's mode has %d components, not %d" % (cp.dim, th.size))
    mask = _args.integer(what, "what", 0, _args.UINT_MAX, "cell_cost")
    with watch(p.kernel):
        st = _c.sphstab_cell_cost(byref(cp), th, mask, byref(plan), byref(cell))
        if st:
            _params.raise_for(cp, st, "cell_cost")
    return plan.value, cell.value


def h_over_dx_limit(kernel=None):
    """The h/dx that a scene of kernel (None: cubic) must stay below."""
    from . import _kernel
    k = None if kernel is None else _kernel.kernel(kernel)
    with watch(k):
        x = _c.sphstab_h_over_dx_limit(None if k is None else k._ptr)
    if x != x:
        raise DomainError(_EDOM, context="h_over_dx_limit")
    return x


def stable_intervals(axis, lo, hi, params=None, **kw):
    """The intervals of [lo, hi] along axis (an Axis or its name: "h_over_dx",
    "strain", "as_epsilon", "background_pressure", "dt") where the scene of
    the parameters (a Params and/or keyword arguments, with that one field
    changed) is stable or marginal for every mode at its dt
    (sphstab_stable_intervals: the ends located by bisection to 1e-10 of
    hi - lo; intervals narrower than (hi - lo) / 64 may be missed).  A list
    of (a, b) pairs, ascending."""
    p = _params.make(params, kw)
    cp = p._to_c()
    ax = enums.Axis.parse(axis, "axis")
    cap = 33  # the most the library reports
    bounds = (c_double * (2 * cap))()
    n = c_size_t()
    with watch(p.kernel):
        st = _c.sphstab_stable_intervals(byref(cp), int(ax), float(lo), float(hi), bounds, cap, byref(n))
        if st:
            _params.raise_for(cp, st, context="stable_intervals")
    return [(bounds[2 * i], bounds[2 * i + 1]) for i in range(min(n.value, cap))]
