"""sphstab: will my SPH run blow up?  The von Neumann stability analysis of SPH (Swegle, Hicks & Attaway 1995) from Python.

A thin layer over the C library libsphstab.so.2 (ctypes and numpy):

    import sphstab
    sc = sphstab.Scene(kernel="cubic", h=1.3)   # sphstab_params fields, library defaults
    verdict, dt_max = sc.stability()
    theta, rate = sc.max_growth()
    rates = sc.growth_rate(numpy.linspace(0.1, numpy.pi, 100))   # one batch call

Kernels: kernel(name), kernels(), Kernel.gaussian(cutoff), Kernel.from_function.
Scenes: Params, Scene (per-mode calls on arrays, searches, map cells),
cell_cost, h_over_dx_limit; maps: strain_map, growth_map through the
library's map plan (sphstab-map's grid: Grid; threads, progress).  Integrator: Simulation.  Fits: fit_growth, fit_recurrence.
Errors: Error and its subclasses (InvalidError, DomainError, NoMemoryError,
NotSupportedError, NoConvergenceError, BlowupError), with .status, .message
and, for a bad parameter, .field and .reason.  docs/python.md maps every C
name to its Python form.
"""
import sys as _sys

try:
    import numpy as _numpy  # noqa: F401  (the binding's arrays; say what to do when it is missing)
except ImportError as _e:
    raise ImportError("sphstab needs numpy, which this Python (%s) cannot import (%s). On Debian: apt-get "
                      "install python3-numpy, and run Debian's /usr/bin/python3" % (_sys.executable, _e)) from _e

from . import _lib
from ._enums import (Axis, Boundary, CellVerdict, Density, Eos, Field, Form, Integrator, Lattice, Record,
                    Verdict, Viscosity)
from ._errors import (BlowupError, DomainError, Error, InvalidError, NoConvergenceError, NoMemoryError,
                     NotSupportedError, strerror)
from ._fit import GrowthFit, fit_growth, fit_recurrence
from ._kernel import Kernel, KernelInfo, kernel, kernels
from ._maps import Grid, Map, growth_map, strain_map
from ._params import Params
from ._scene import (CELL_ALL, CELL_CRITERION, CELL_DT_MAX, CELL_GROWTH, CELL_VERDICT, Cell, Scene,
                    cell_cost, h_over_dx_limit, stable_intervals)
from ._sim import Simulation

__version__ = _lib.CONSTANTS["SPHSTAB_VERSION"]
library_path = _lib.path
SphstabError = Error

GAUSSIAN_CUTOFF_MIN = _lib.CONSTANTS["SPHSTAB_GAUSSIAN_CUTOFF_MIN"]
GAUSSIAN_CUTOFF_MAX = _lib.CONSTANTS["SPHSTAB_GAUSSIAN_CUTOFF_MAX"]

__all__ = ["Axis", "Boundary", "CellVerdict", "Density", "Eos", "Field", "Form", "Integrator", "Lattice",
           "Record", "Verdict", "Viscosity", "BlowupError", "DomainError", "Error", "SphstabError",
           "InvalidError", "NoConvergenceError", "NoMemoryError", "NotSupportedError", "strerror",
           "GrowthFit", "fit_growth", "fit_recurrence", "Kernel", "KernelInfo", "kernel", "kernels",
           "Grid", "Map", "growth_map", "strain_map", "Params", "CELL_ALL", "CELL_CRITERION", "CELL_DT_MAX",
           "CELL_GROWTH", "CELL_VERDICT", "Cell", "Scene", "cell_cost", "h_over_dx_limit", "stable_intervals",
           "Simulation", "GAUSSIAN_CUTOFF_MIN", "GAUSSIAN_CUTOFF_MAX"]
