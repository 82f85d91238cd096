"""maps.py: stability maps as stability_map computes them: one scene per h/dx, one map cell per stress state."""
import math
from ctypes import addressof

import numpy as np

from . import _enums as enums
from . import _args, _lib, _params
from ._errors import error
from ._kernel import watch
from ._scene import _DENSITY, _SET_MATERIAL, _SET_PARAMS, CELL_ALL, Scene


def _snap(g):
    """g, or the 15-digit decimal within 4 ulps of it (stability_map's rule)."""
    r = float("%.15g" % g)
    return r if abs(r - g) <= 4.0 * 2.220446049250313e-16 * abs(g) else g


def grid(lo, hi, n):
    """n points from lo to hi as stability_map spaces them (the end points
    exact, a symmetric range with an exact 0 in the middle, a point within
    4 ulps of a 15-digit decimal that decimal)."""
    if n == 1:
        return np.array([float(lo)])
    return np.array([_snap(lo * (1.0 - i / (n - 1)) + hi * (i / (n - 1))) for i in range(n)])


class Map:
    """A computed map: hdx (columns) and strain or theta (rows) and, per cell
    (arrays of shape (rows, columns)), verdict (CellVerdict), scene_verdict
    (Verdict), criterion, criterion_sign, growth (ln|lambda_max|/dt in c/dx),
    dtmax_cfl (c dt_max / h) and theta (the mode)."""

    def __init__(self, **kw):
        self.__dict__.update(kw)


def strain_map(hdx, strain, kernel="cubic", cfl=0.1, theta=None, what=CELL_ALL, **params):
    """The h/dx x strain map of stability_map, cell for cell: dx = m = K = 1,
    rho0 = rho (1 - strain) with rho the estimator's density, dt from the CFL
    number (dt = cfl h / c), each cell one sphstab_cell_eval at every mode
    (theta None), at theta = pi (theta "pi") or at one given theta.
    params: further fields of sphstab_params (form, density, alpha, ...)."""
    hdx, strain = _args.f64(hdx), _args.f64(strain)
    shape = (strain.size, hdx.size)
    out = {k: np.empty(shape) for k in ("criterion", "growth", "dtmax_cfl", "theta")}
    for k in ("verdict", "scene_verdict", "criterion_sign"):
        out[k] = np.empty(shape, dtype=int)
    mode = math.pi if theta == "pi" else theta
    for ix, x in enumerate(hdx):
        with Scene(kernel=kernel, dx=1.0, h=float(x), mass=1.0, rho0=1.0, bulk_modulus=1.0, dt=1.0,
                   **params) as sc:
            rho = sc.density
            for iy, e in enumerate(strain):
                sc.set_material(rho * (1.0 - e), 1.0)
                c = sc.sound_speed
                sc.set_params(dt=cfl * x / c)
                cell = sc.cell(mode, what)
                out["verdict"][iy, ix] = cell.verdict
                out["scene_verdict"][iy, ix] = cell.scene_verdict
                out["criterion"][iy, ix] = cell.criterion
                out["criterion_sign"][iy, ix] = cell.criterion_sign
                out["growth"][iy, ix] = cell.rate / c
                out["dtmax_cfl"][iy, ix] = cell.dt_max * c / x
                out["theta"][iy, ix] = math.pi if theta == "pi" else cell.theta[0]
    return Map(hdx=hdx, strain=strain, **out)


def growth_map(hdx, theta, strain=-0.01, kernel="cubic", **params):
    """The growth rate ln|lambda_max|/dt over h/dx (columns) x theta (rows)
    at one strain, with dx = m = K = 1, rho0 = rho (1 - strain) (rho the
    estimator's density) and the dt of params (default 0.1): one scene,
    re-planned per h/dx, and one batch call per h/dx for every theta.
    Returns an array of shape (theta, hdx)."""
    hdx = _args.f64(hdx)
    theta = _args.f64(theta)  # C-contiguous and aligned: _rows passes its address
    if theta.ndim == 0:
        theta = theta.reshape(1)
    out = np.empty((theta.size, hdx.size))
    with Scene(kernel=kernel, dx=1.0, h=float(hdx[0]), mass=1.0, rho0=1.0, bulk_modulus=1.0,
               **params) as sc:
        if sc.dim == 1 and hdx.ndim == 1 and theta.ndim == 1:
            with watch(sc._kernel):  # each row re-plans: a user kernel's exception, as itself
                sc._h.exclusive(_rows, sc, hdx.tolist(), theta, strain, out)
        else:  # through the public calls, which say what is wrong
            for ix, x in enumerate(hdx):
                sc.set_params(h=float(x))
                sc.set_material(sc.density * (1.0 - strain), 1.0)
                sc.growth_rate(theta, out=out[:, ix])
    return out


_GROWTH_RATE_N = _lib.raw("sphstab_growth_rate_n")


def _rows(ptr, sc, hdx, theta, strain, out):
    """growth_map's rows on the 1D scene sc (ptr, held exclusively): per
    row the calls of sc.set_params(h=x), sc.set_material(sc.density *
    (1 - strain), 1.0) and sc.growth_rate(theta, out=out[:, ix]), with the
    same results and exceptions (python/tests/test_api.py), but the C
    functions bound once (_lib.raw), the scene's own parameter struct
    changed in place (h, then rho0 and K as set_material records them), the
    addresses of theta and of out's columns computed once instead of a view
    made and checked per row, and one lock for the whole map instead of
    four per row (nobody else holds growth_map's scene)."""
    cp = sc._cp
    pcp = addressof(cp)
    n, cols = theta.size, out.shape[1]
    th = theta.ctypes.data
    col = out.ctypes.data
    set_params, set_material, density, rate = _SET_PARAMS, _SET_MATERIAL, _DENSITY, _GROWTH_RATE_N
    for x in hdx:
        cp.h = x
        st = set_params(ptr, pcp)
        if st:  # (growth_map closes the scene as the exception leaves it)
            _params.raise_for(cp, st, "Scene.set_params")
        rho0 = density(ptr) * (1.0 - strain)
        r = float(rho0)
        st = set_material(ptr, r, 1.0)
        if st:
            raise error(st, context="Scene.set_material(%r, %r)" % (rho0, 1.0))
        cp.rho0, cp.bulk_modulus = r, 1.0
        st = rate(ptr, n, th, 1, col, cols)
        if st:
            raise error(st, context="Scene.growth_rate")
        col += 8


CELL_WORDS = {enums.CellVerdict.STABLE: "stable", enums.CellVerdict.MARGINAL: "marginal",
              enums.CellVerdict.UNSTABLE_DT: "unstable-dt", enums.CellVerdict.UNSTABLE: "unstable"}
