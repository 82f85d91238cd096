"""maps.py: stability maps through the library's map plan (sphstab_map_plan_alloc, _check, sphstab_map_eval): sphstab-map's grid, cells and threads, with progress."""
import sys
import time
from collections import namedtuple
from ctypes import POINTER, byref, c_double

import numpy as np

from . import _args, _lib, _params
from ._errors import error
from ._kernel import watch
from ._scene import CELL_ALL, CELL_GROWTH

_c = _lib.c
_K = _lib.CONSTANTS
_Spec = _lib.STRUCT["sphstab_map_spec"]
_Cell = _lib.STRUCT["sphstab_map_cell"]
_Error = _lib.STRUCT["sphstab_map_error"]
_Point = _lib.STRUCT["sphstab_map_point"]
# The progress callback's ctypes type, as sphstab_map_eval declares it.
_PROGRESS = _lib.PROTOTYPES["sphstab_map_eval"][1][5]
_CELL_DTYPE = np.dtype(_Cell)


class Grid(namedtuple("Grid", "lo hi n")):
    """n points from lo to hi as the library's map plan spaces them, which
    is sphstab-map's grid (the end points exact, a point within 4 ulps of a
    15-digit decimal that decimal: Grid(0.8, 3.0, 45) has 1.3, not
    1.2999999999999998).  Give it to strain_map or growth_map for an axis
    instead of an array of values; the map's arrays then hold the plan's
    points."""
    __slots__ = ()


class Map:
    """A computed map: hdx (columns) and strain (rows), the plan's points,
    and per cell (arrays of shape (rows, columns)) verdict (CellVerdict
    values), scene_verdict (Verdict values), criterion, criterion_sign,
    growth (ln|lambda_max|/dt in c/dx), rate (per unit time), dtmax_cfl
    (c dt_max / h), dt_max, sound_speed, shells and theta (the mode: in 1D
    theta = k dx, in 2D/3D shape (rows, columns, dim))."""

    def __init__(self, **kw):
        self.__dict__.update(kw)


def _axis(spec, side, values, name):
    """Axis side ("x" or "y") of spec from values (a Grid, or values used as
    they are); the array that must outlive the plan, or None."""
    if isinstance(values, Grid):
        setattr(spec, side + "_lo", float(values.lo))
        setattr(spec, side + "_hi", float(values.hi))
        setattr(spec, "n" + side, _args.size(values.n, name + ".n"))
        return None
    a = _args.f64(values).reshape(-1)  # C-contiguous: its address is the plan's input
    setattr(spec, "n" + side, a.size)
    setattr(spec, side + "_values", a.ctypes.data_as(POINTER(c_double)))
    return a


class _Progress:
    """progress=True: sphstab-map's progress line on a terminal's stderr,
    once the map has taken a second, at most five updates a second."""

    def __init__(self):
        self.start = time.monotonic()
        self.last = 0.0
        self.shown = False
        self.tty = sys.stderr.isatty()

    def __call__(self, done, total):
        t = time.monotonic()
        el = t - self.start
        if not self.tty or el < 1.0 or (self.shown and t - self.last < 0.2) or done == 0:
            return
        rate = done / el
        sys.stderr.write("\rsphstab: %3.0f%% of %d cells, %.1f s, %.3g cells/s, about %.0f s left  "
                         % (100.0 * done / total, total, el, rate, (total - done) / rate))
        sys.stderr.flush()
        self.last, self.shown = t, True

    def close(self):
        if self.shown:
            sys.stderr.write("\r%79s\r" % "")
            sys.stderr.flush()


def _raise(e, where, args, plan=None):
    """The exception of a map's failure e (sphstab_map_error): a field of the
    spec named as the Python argument it came from, a cell's as the field of
    sphstab_params with the cell's point in the context."""
    field = e.field.decode() if e.field else None
    reason = e.reason.decode() if e.reason else None
    if not e.in_cell:
        if field and field[:2] in ("x_", "y_") or field in ("nx", "ny"):
            field = args[field[-1] if field in ("nx", "ny") else field[0]]
        raise error(e.status, field, reason, where)
    pt = _Point()
    _c.sphstab_map_plan_point(plan, e.ix, e.iy, byref(pt))
    raise error(e.status, field, reason,
                "%s: the cell at h/dx = %r, strain = %r" % (where, pt.h_over_dx, pt.strain))


def _evaluate(template, spec, args, where, threads, progress):
    """The records of the map of template (Params) and spec (its arrays kept
    alive by the caller) as a numpy structured array of shape (ny, nx), and
    the plan's x and y points; threads and progress as sphstab_map_eval."""
    cp = template._to_c()
    err = _Error()
    n = _args.integer(threads, "threads", 0, 64, where)
    report = _Progress() if progress is True else progress
    if report is not None and not callable(report):
        raise TypeError("sphstab: progress must be None, True or a callable (done, total), not %r" % (progress,))
    raised = []

    def tick(ctx, done, total):  # from one of the library's threads, with the GIL
        if not raised:
            try:
                report(done, total)
            except BaseException as exc:  # noqa: B902 (re-raised after the map)
                raised.append(exc)
    with watch(template.kernel):  # a user kernel's exception, as itself
        plan = _c.sphstab_map_plan_alloc(byref(cp), byref(spec), byref(err))
        if not plan:
            _raise(err, where, args)
        try:
            if _c.sphstab_map_plan_check(plan, byref(err)):
                _raise(err, where, args, plan)
            got = _Spec()
            _c.sphstab_map_plan_spec(plan, byref(got))
            nx, ny = got.nx, got.ny
            xs = np.ctypeslib.as_array(got.x_values, (nx,)).copy()
            ys = np.ctypeslib.as_array(got.y_values, (ny,)).copy()
            cells = np.empty(nx * ny, dtype=_CELL_DTYPE)  # (every record is written, or the call fails)
            cb = _PROGRESS(tick) if report is not None else _PROGRESS()
            try:
                st = _c.sphstab_map_eval(plan, n, cells.ctypes.data_as(POINTER(_Cell)), nx * ny, byref(err), cb,
                                         None)
            finally:
                if isinstance(report, _Progress):
                    report.close()
            if raised:
                raise raised[0]
            if st:
                _raise(err, where, args, plan)
        finally:
            _c.sphstab_map_plan_free(plan)
    return cells.reshape(ny, nx), xs, ys


def _template(kernel, params, **fixed):
    """The map's template scene: sphstab-map's units (dx = m = K = 1) and the
    fields given (a field given twice is a TypeError, as before)."""
    return _params.Params(kernel=kernel, dx=1.0, mass=1.0, rho0=1.0, bulk_modulus=1.0, **fixed, **params)


def _mode(theta, dim, where):
    """spec.theta (radians) of a one-mode map: "pi" is (pi, 0, 0)."""
    if isinstance(theta, str):
        if theta != "pi":
            raise ValueError("sphstab: %s: theta is None, \"pi\" or a mode, not %r" % (where, theta))
        return [np.pi, 0.0, 0.0]
    t = _args.f64(theta).reshape(-1)
    if t.size != dim:
        raise ValueError("sphstab: a cell's mode has %d components" % dim)
    return list(t) + [0.0] * (3 - dim)


def strain_map(hdx, strain, kernel="cubic", cfl=0.1, theta=None, what=CELL_ALL, progress=None, threads=1,
               **params):
    """The h/dx x strain map of sphstab-map, through the library's map plan
    (sphstab_map_eval): dx = m = K = 1, rho0 = rho (1 - strain) with rho the
    estimator's density, dt = cfl h / c per cell, each cell one
    sphstab_cell_eval at every mode (theta None), at theta = pi (theta
    "pi") or at one given mode (theta = k dx, dim components).  hdx and
    strain: arrays of values, or a Grid(lo, hi, n) (sphstab-map's grid).
    progress: None, True (sphstab-map's progress line on a terminal) or a
    callable(done, total), called from the library's threads (an exception
    it raises is re-raised once the map is done); threads: 1 serial, 0
    every core, up to 64 (the cells are the same bits for any number).
    params: further fields of sphstab_params (form, density, alpha, ...)."""
    where = "strain_map"
    p = _template(kernel, params, h=1.0, dt=1.0)
    mask = _args.integer(what, "what", 0, _args.UINT_MAX, where)
    spec = _Spec()
    _c.sphstab_map_spec_init(byref(spec))
    keep = [_axis(spec, "x", hdx, "hdx"), _axis(spec, "y", strain, "strain")]
    spec.cfl = float(cfl)
    spec.what = mask
    spec.angle_unit = 1.0
    if theta is not None:
        spec.one_mode = 1
        spec.theta[:] = _mode(theta, p.dim, where)
    if spec.nx == 0 or spec.ny == 0:  # no cell: the points alone (the plan refuses n = 0)
        cells = np.zeros((spec.ny, spec.nx), dtype=_CELL_DTYPE)
        xs, ys = (_points(p, spec, side, a, where) for side, a in zip("xy", keep))
    else:
        cells, xs, ys = _evaluate(p, spec, {"x": "hdx", "y": "strain"}, where, threads, progress)
    del keep
    th = cells["theta"][..., :p.dim]
    return Map(hdx=xs, strain=ys, verdict=cells["verdict"].astype(int),
               scene_verdict=cells["scene_verdict"].astype(int), criterion=cells["criterion"].copy(),
               criterion_sign=cells["criterion_sign"].astype(int), growth=cells["growth"].copy(),
               rate=cells["rate"].copy(), dtmax_cfl=cells["dt_max_cfl"].copy(), dt_max=cells["dt_max"].copy(),
               sound_speed=cells["sound_speed"].copy(), shells=cells["shells"].astype(int),
               theta=th[..., 0].copy() if p.dim == 1 else th.copy())


def _points(template, spec, side, values, where):
    """The points of axis side of spec: its values, or the plan's grid of a
    Grid (planned with the other axis left out)."""
    if values is not None or getattr(spec, "n" + side) == 0:
        return values if values is not None else np.empty(0)
    one = _Spec.from_buffer_copy(spec)
    other = "y" if side == "x" else "x"
    setattr(one, other + "_axis", _K["SPHSTAB_MAP_AXIS_NONE"])
    setattr(one, "n" + other, 1)
    setattr(one, other + "_values", None)
    err = _Error()
    cp = template._to_c()
    plan = _c.sphstab_map_plan_alloc(byref(cp), byref(one), byref(err))
    if not plan:
        _raise(err, where, {side: "hdx" if side == "x" else "strain"})
    got = _Spec()
    _c.sphstab_map_plan_spec(plan, byref(got))
    n = getattr(got, "n" + side)
    pts = np.ctypeslib.as_array(getattr(got, side + "_values"), (n,)).copy()
    _c.sphstab_map_plan_free(plan)
    return pts


def growth_map(hdx, theta, strain=-0.01, kernel="cubic", progress=None, threads=1, **params):
    """The growth rate ln|lambda_max|/dt over h/dx (columns) x theta (rows:
    theta = k dx, along the x axis in 2D/3D) at one strain, through the
    library's map plan (its h/dx x theta map, one sphstab_cell_eval a cell,
    as sphstab-map --map theta --show growth): dx = m = K = 1, rho0 = rho
    (1 - strain) (rho the estimator's density) and the dt of params
    (default 0.1).  hdx and theta: arrays (any shape, flattened) or Grids;
    progress and threads as strain_map's.  Returns an array of shape
    (theta, hdx)."""
    where = "growth_map"
    p = _template(kernel, params, h=1.0)
    spec = _Spec()
    _c.sphstab_map_spec_init(byref(spec))
    keep = [_axis(spec, "x", hdx, "hdx"), _axis(spec, "y", theta, "theta")]
    spec.y_axis = _K["SPHSTAB_MAP_AXIS_THETA"]
    spec.angle_unit = 1.0
    spec.cfl = 0.0  # the template's dt
    spec.strain = float(strain)
    spec.what = CELL_GROWTH
    if spec.nx == 0 or spec.ny == 0:
        return np.empty((spec.ny, spec.nx))
    cells, _, _ = _evaluate(p, spec, {"x": "hdx", "y": "theta"}, where, threads, progress)
    del keep
    return cells["rate"].copy()
