"""maps.py: stability maps as stability_map computes them: one scene per h/dx, one map cell per stress state."""
import math

import numpy as np

from . import _enums as enums
from ._scene import CELL_ALL, Scene


def grid(lo, hi, n):
    """n points from lo to hi as stability_map spaces them (the end points
    exact, a symmetric range with an exact 0 in the middle)."""
    if n == 1:
        return np.array([float(lo)])
    return np.array([lo * (1.0 - i / (n - 1)) + hi * (i / (n - 1)) for i in range(n)])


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
    hdx = np.asarray(hdx, dtype=float)
    strain = np.asarray(strain, dtype=float)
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
    hdx = np.asarray(hdx, dtype=float)
    theta = np.ascontiguousarray(theta, dtype=float)
    out = np.empty((theta.size, hdx.size))
    with Scene(kernel=kernel, dx=1.0, h=float(hdx[0]), mass=1.0, rho0=1.0, bulk_modulus=1.0,
               **params) as sc:
        for ix, x in enumerate(hdx):
            sc.set_params(h=float(x))
            sc.set_material(sc.density * (1.0 - strain), 1.0)
            sc.growth_rate(theta, out=out[:, ix])
    return out


CELL_WORDS = {enums.CellVerdict.STABLE: "stable", enums.CellVerdict.MARGINAL: "marginal",
              enums.CellVerdict.UNSTABLE_DT: "unstable-dt", enums.CellVerdict.UNSTABLE: "unstable"}
