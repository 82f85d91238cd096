"""_lib.py: the shared library, loaded once, and the ctypes prototypes of every public C function.

Where the library is looked for, in order:
  1. the file named by the environment variable SPHSTAB_LIBRARY;
  2. the library that `make install` recorded in _config.py (LIBRARY);
  3. the build tree this package sits in: ../../build/libsphstab.so.1 from
     this file (PYTHONPATH=python in a built clone);
  4. libsphstab.so.1 through the dynamic loader's own search path.
The first that exists is loaded; a failure names every place tried.

The structs mirror include/sphstab/*.h; tests/test_python.sh compares their
sizes and offsets, the constants and every prototype's argument kinds with
what the C headers say (tools/bind_api.py), so that a header change the
binding misses fails a test instead of corrupting memory.
"""
import ctypes
import os
from ctypes import POINTER, c_char_p, c_double, c_int, c_long, c_size_t, c_uint, c_void_p

from numpy import dtype as _np_dtype
from numpy import ndarray as _ndarray

from . import _config

SONAME = "libsphstab.so.1"


def _candidates():
    env = os.environ.get("SPHSTAB_LIBRARY")
    if env:
        return [env]  # an explicit choice is never second-guessed
    here = os.path.dirname(os.path.abspath(__file__))
    out = []
    if _config.LIBRARY:
        out.append(_config.LIBRARY)
    out.append(os.path.join(here, os.pardir, os.pardir, "build", SONAME))
    out.append(SONAME)
    return out


def _load():
    tried = []
    for path in _candidates():
        if os.sep in path and not os.path.exists(path):
            tried.append("%s (no such file)" % path)
            continue
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            tried.append("%s (%s)" % (path, e))
    raise ImportError("sphstab: cannot load the C library; tried: %s.  Set SPHSTAB_LIBRARY to the "
                      "path of libsphstab.so.1 (or PYTHONPATH=python in a built clone)" % "; ".join(tried))


lib, path = _load()


# ---------------------------------------------------------------------------
# Argument types.  Each carries the signature kind that tools/bind_api.py
# gives the C type, so that the prototypes below can be checked.

class Kernel_p(c_void_p):
    kind = "H:sphstab_kernel"


class Scene_p(c_void_p):
    kind = "H:sphstab_scene"


class Sim_p(c_void_p):
    kind = "H:sphstab_sim"


class _Array:
    """A pointer to doubles (or longs) from a C-contiguous numpy array of the
    right dtype, None (NULL), or a ctypes byref/pointer."""
    dtype = None
    kind = None

    @classmethod
    def from_param(cls, obj):
        if obj is None:
            return None
        if isinstance(obj, _ndarray):
            flags = obj.flags
            if obj.dtype is not cls.dtype_object or not flags.c_contiguous:
                raise TypeError("sphstab: internal: array of %s, want C-contiguous %s"
                                % (obj.dtype, cls.dtype))
            if flags.writeable and obj.size:
                # The cheapest address of a writable buffer (a few times
                # faster than obj.ctypes.data, which a batch call pays per
                # array).
                return ctypes.byref(ctypes.c_char.from_buffer(obj))
            return c_void_p(obj.ctypes.data)
        return obj  # byref(c_double()) and friends


class DoubleArray(_Array):
    dtype = "float64"
    dtype_object = _np_dtype(dtype)
    kind = "D*"


class LongArray(_Array):
    dtype = "int64" if ctypes.sizeof(c_long) == 8 else "int32"
    dtype_object = _np_dtype(dtype)
    kind = "L*"


# ---------------------------------------------------------------------------
# The public structs.

class CParams(ctypes.Structure):
    _fields_ = [
        ("kernel", c_void_p),
        ("dim", c_int),
        ("dx", c_double), ("h", c_double), ("mass", c_double), ("rho0", c_double),
        ("bulk_modulus", c_double),
        ("alpha", c_double), ("epsilon", c_double),
        ("dt", c_double),
        ("form", c_int),
        ("density", c_int),
        ("lattice", c_int),
        ("as_epsilon", c_double), ("as_epsilon_c", c_double),
        ("as_n", c_double),
        ("as_dp", c_double),
        ("as_frozen", c_int),
        ("xsph_epsilon", c_double),
        ("eos", c_int),
        ("gamma", c_double),
        ("background_pressure", c_double),
        ("integrator", c_int),
    ]
    c_name = "sphstab_params"


class CCell(ctypes.Structure):
    _fields_ = [
        ("computed", c_uint),
        ("verdict", c_int),
        ("scene_verdict", c_int),
        ("dt_max", c_double),
        ("criterion", c_double),
        ("criterion_sign", c_int),
        ("theta", c_double * 3),
        ("rate", c_double),
    ]
    c_name = "sphstab_cell"


class CGrowthFit(ctypes.Structure):
    _fields_ = [
        ("factor", c_double),
        ("rate", c_double),
        ("rate_stderr", c_double),
        ("first", c_size_t), ("last", c_size_t),
        ("max_dev", c_double),
    ]
    c_name = "sphstab_growth_fit"


class CKernelInfo(ctypes.Structure):
    _fields_ = [
        ("name", c_char_p),
        ("description", c_char_p),
        ("support", c_double),
        ("norm", c_double * 3),
        ("norm_abserr", c_double * 3),
        ("nbreak", c_size_t),
        ("breaks", POINTER(c_double)),
        ("edge_continuous", c_int),
        ("user", c_int),
        ("numeric_df", c_int),
        ("numeric_d2f", c_int),
    ]
    c_name = "sphstab_kernel_info"


KERNEL_FN = ctypes.CFUNCTYPE(c_double, c_double, c_void_p)


class CKernelDef(ctypes.Structure):
    _fields_ = [
        ("name", c_char_p),
        ("support", c_double),
        ("f", KERNEL_FN),
        ("df", KERNEL_FN),
        ("d2f", KERNEL_FN),
        ("norm", c_double * 3),
        ("data", c_void_p),
    ]
    c_name = "sphstab_kernel_def"


STRUCTS = [CParams, CCell, CGrowthFit, CKernelInfo, CKernelDef]


# ---------------------------------------------------------------------------
# The constants of the headers (tests/test_python.sh compares every value).

CONSTANTS = {
    "SPHSTAB_VERSION": "0.2.0",
    "SPHSTAB_VERSION_MAJOR": 0, "SPHSTAB_VERSION_MINOR": 2, "SPHSTAB_VERSION_PATCH": 0,
    "SPHSTAB_OK": 0, "SPHSTAB_EINVAL": 1, "SPHSTAB_EDOM": 2, "SPHSTAB_ENOMEM": 3,
    "SPHSTAB_ENOTSUP": 4, "SPHSTAB_ENOCONV": 5, "SPHSTAB_EBLOWUP": 6,
    "SPHSTAB_KERNEL_SAMPLES": 1024,
    "SPHSTAB_KERNEL_QUAD_MAX_CALLS": 10000,
    "SPHSTAB_KERNEL_ALLOC_MAX_CALLS": 41 * 1024 + 3 * 10000,
    "SPHSTAB_GAUSSIAN_CUTOFF_MIN": 1.0, "SPHSTAB_GAUSSIAN_CUTOFF_MAX": 26.0,
    "SPHSTAB_CELL_VERDICT": 0x1, "SPHSTAB_CELL_DT_MAX": 0x2, "SPHSTAB_CELL_CRITERION": 0x4,
    "SPHSTAB_CELL_GROWTH": 0x8, "SPHSTAB_CELL_ALL": 0xf,
    "SPHSTAB_MAX_ORDER": 14,
}
# The enumerators: (C prefix, names in order from 0) of each C enum; the
# Python enums of enums.py are made from this table.
ENUMS = {
    "Form": ("SPHSTAB_FORM_", ["PAPER", "ASYMMETRIC", "SYMMETRIC", "DIFFERENCE"]),
    "Density": ("SPHSTAB_DENSITY_", ["NEIGHBOUR", "SUMMATION", "CONTINUITY"]),
    "Lattice": ("SPHSTAB_LATTICE_", ["DEFAULT", "CHAIN", "SQUARE", "HEXAGONAL", "CUBIC", "BCC",
                                     "FCC", "COUNT"]),
    "Eos": ("SPHSTAB_EOS_", ["LINEAR", "TAIT", "POLYTROPE", "COUNT"]),
    "Integrator": ("SPHSTAB_INTEGRATOR_", ["LEAPFROG", "KDK", "PEC", "COUNT"]),
    "Axis": ("SPHSTAB_AXIS_", ["H_OVER_DX", "STRAIN", "AS_EPSILON", "BACKGROUND_PRESSURE", "DT",
                               "COUNT"]),
    "Verdict": ("SPHSTAB_", ["STABLE", "MARGINAL", "UNSTABLE"]),
    "CellVerdict": ("SPHSTAB_CELL_", ["STABLE", "MARGINAL", "UNSTABLE_DT", "UNSTABLE", "COUNT"]),
    "Boundary": ("SPHSTAB_", ["PERIODIC", "FIXED_ENDS"]),
    "Viscosity": ("SPHSTAB_VISC_", ["ALWAYS", "APPROACH"]),
    "Field": ("SPHSTAB_FIELD_", ["POSITION", "VELOCITY", "DENSITY", "ACCELERATION", "HALF_POSITION",
                                 "HALF_VELOCITY", "HALF_DENSITY", "COUNT"]),
    "Record": ("SPHSTAB_RECORD_", ["VELOCITY", "DISPLACEMENT", "MODE_POSITION", "MODE_VELOCITY"]),
}
for _prefix, _names in ENUMS.values():
    for _i, _n in enumerate(_names):
        CONSTANTS[_prefix + _n] = _i


# ---------------------------------------------------------------------------
# The prototypes: name -> (restype, argtypes).

D, I, U, Z, L = c_double, c_int, c_uint, c_size_t, c_long
DP, IP, ZP = POINTER(c_double), POINTER(c_int), POINTER(c_size_t)
K, S, M = Kernel_p, Scene_p, Sim_p
A, LA = DoubleArray, LongArray
PP, CP, FP = POINTER(CParams), POINTER(CCell), POINTER(CGrowthFit)

PROTOTYPES = {
    # status.h
    "sphstab_strerror": (c_char_p, [I]),
    # kernel.h
    "sphstab_kernel_count": (Z, []),
    "sphstab_kernel_get": (K, [Z]),
    "sphstab_kernel_find": (K, [c_char_p]),
    "sphstab_kernel_name": (c_char_p, [K]),
    "sphstab_kernel_support": (D, [K]),
    "sphstab_kernel_get_info": (I, [K, POINTER(CKernelInfo)]),
    "sphstab_kernel_eval": (I, [K, I, D, D, DP, DP, DP]),
    "sphstab_odd_w2_sum": (D, [K, D]),
    "sphstab_kernel_alloc": (K, [POINTER(CKernelDef), IP]),
    "sphstab_kernel_free": (None, [K]),
    "sphstab_kernel_gaussian_alloc": (K, [D, IP]),
    "sphstab_h_from_support_radius": (D, [K, D]),
    "sphstab_h_from_dehnen_aly": (D, [K, I, D]),
    # analysis.h
    "sphstab_params_init": (None, [PP]),
    "sphstab_params_check": (I, [PP]),
    "sphstab_params_check_field": (I, [PP, POINTER(c_char_p), POINTER(c_char_p)]),
    "sphstab_scene_alloc": (S, [PP, IP]),
    "sphstab_scene_free": (None, [S]),
    "sphstab_scene_set_params": (I, [S, PP]),
    "sphstab_scene_get_params": (I, [S, PP]),
    "sphstab_scene_set_material": (I, [S, D, D]),
    "sphstab_scene_set_threads": (I, [S, I]),
    "sphstab_scene_threads": (I, [S]),
    "sphstab_scene_density": (D, [S]),
    "sphstab_scene_stress": (D, [S]),
    "sphstab_scene_sound_speed": (D, [S]),
    "sphstab_scene_shells": (Z, [S]),
    "sphstab_scene_dim": (Z, [S]),
    "sphstab_scene_order": (Z, [S]),
    "sphstab_scene_lattice": (I, [S]),
    "sphstab_rs": (I, [S, D, DP, DP]),
    "sphstab_s_roundoff": (I, [S, D, DP]),
    "sphstab_amplification": (I, [S, D, A, ZP]),
    "sphstab_eigenvalues": (I, [S, D, A, A, ZP]),
    "sphstab_growth_factor": (I, [S, D, DP]),
    "sphstab_growth_rate": (I, [S, D, DP]),
    "sphstab_growth_semidiscrete": (I, [S, D, DP]),
    "sphstab_rs_k": (I, [S, A, A, A]),
    "sphstab_amplification_k": (I, [S, A, A, ZP]),
    "sphstab_eigenvalues_k": (I, [S, A, A, A, ZP]),
    "sphstab_growth_factor_k": (I, [S, A, DP]),
    "sphstab_growth_rate_k": (I, [S, A, DP]),
    "sphstab_growth_semidiscrete_k": (I, [S, A, DP]),
    "sphstab_rs_n": (I, [S, Z, A, Z, A, A, Z]),
    "sphstab_growth_rate_n": (I, [S, Z, A, Z, A, Z]),
    "sphstab_growth_factor_n": (I, [S, Z, A, Z, A, Z]),
    "sphstab_growth_semidiscrete_n": (I, [S, Z, A, Z, A, Z]),
    "sphstab_eigenvalues_n": (I, [S, Z, A, Z, A, A, Z]),
    "sphstab_rs_kn": (I, [S, Z, A, Z, A, A, Z]),
    "sphstab_growth_rate_kn": (I, [S, Z, A, Z, A, Z]),
    "sphstab_growth_semidiscrete_kn": (I, [S, Z, A, Z, A, Z]),
    "sphstab_eigenvalues_kn": (I, [S, Z, A, Z, A, A, Z]),
    "sphstab_growth_rate_materials": (I, [S, A, Z, A, A, Z, A, Z]),
    "sphstab_criterion": (I, [S, DP]),
    "sphstab_dt_max": (I, [S, DP]),
    "sphstab_max_growth": (I, [S, DP, DP]),
    "sphstab_max_growth_k": (I, [S, A, DP]),
    "sphstab_stability": (I, [S, IP, DP]),
    "sphstab_stable_intervals": (I, [PP, I, D, D, DP, Z, ZP]),
    # sim.h
    "sphstab_sim_alloc": (M, [PP, Z, I, IP]),
    "sphstab_sim_free": (None, [M]),
    "sphstab_sim_min_size": (I, [PP, I, ZP]),
    "sphstab_sim_set_state": (I, [M, A, A]),
    "sphstab_sim_get_state": (I, [M, A, A]),
    "sphstab_sim_step": (I, [M, Z]),
    "sphstab_sim_time": (D, [M]),
    "sphstab_sim_size": (Z, [M]),
    "sphstab_sim_dim": (Z, [M]),
    "sphstab_sim_steps": (Z, [M]),
    "sphstab_sim_rebuilds": (Z, [M]),
    "sphstab_sim_is_held": (I, [M, Z]),
    "sphstab_sim_get_density": (I, [M, A]),
    "sphstab_sim_set_density": (I, [M, A]),
    "sphstab_sim_set_viscosity": (I, [M, I]),
    "sphstab_sim_restart": (I, [M]),
    "sphstab_sim_synchronous_velocity": (I, [M, A]),
    "sphstab_sim_momentum": (D, [M]),
    "sphstab_sim_momentum_k": (I, [M, A]),
    "sphstab_sim_sites": (I, [M, A]),
    "sphstab_sim_box": (I, [M, A]),
    "sphstab_sim_get_field": (I, [M, I, A]),
    "sphstab_sim_set_field": (I, [M, I, A]),
    "sphstab_sim_add_mode": (I, [M, Z, D, D, I]),
    "sphstab_sim_kick": (I, [M, Z, D]),
    "sphstab_sim_set_eigenmode": (I, [M, S, Z, D]),
    "sphstab_sim_mode_amplitude": (I, [M, Z, I, DP, DP]),
    "sphstab_sim_add_wave": (I, [M, LA, A, D, D, I]),
    "sphstab_sim_wave_amplitude": (I, [M, LA, A, I, DP, DP]),
    "sphstab_sim_set_eigenmode_k": (I, [M, S, LA, D]),
    "sphstab_sim_record": (I, [M, Z, I, Z, A, ZP]),
    # fit.h
    "sphstab_fit_growth": (I, [A, Z, D, FP]),
    "sphstab_fit_recurrence": (I, [A, Z, Z, DP, DP]),
    # map.h
    "sphstab_cell_eval": (I, [S, A, U, CP]),
    "sphstab_material_from_stress": (I, [S, D, D, DP, DP]),
    "sphstab_long_wave_speed": (I, [S, DP]),
    "sphstab_h_over_dx_limit": (D, [K]),
    "sphstab_cell_cost": (I, [PP, A, U, DP, DP]),
}


class _Functions:
    """The C functions as attributes, prototyped (c.sphstab_scene_alloc)."""


c = _Functions()
_missing = []
for _name, (_res, _args) in PROTOTYPES.items():
    try:
        _f = getattr(lib, _name)
    except AttributeError:
        _missing.append(_name)
        continue
    _f.restype = _res
    _f.argtypes = _args
    setattr(c, _name, _f)
if _missing:
    raise ImportError("sphstab: the library %s lacks %s: it is older than this package (%s)"
                      % (path, ", ".join(_missing), CONSTANTS["SPHSTAB_VERSION"]))


_SCALARS = (c_int, c_uint, c_double, c_size_t, c_long)


def raw(name):
    """A second binding of the C function name, for loops that call it once
    per map row: the prototype of PROTOTYPES (the one the headers are
    checked against) with every pointer argument (handles, arrays, structs)
    taken as a plain address, an int the caller computed once.  It skips
    the per-call conversions of the checked argument types (about 1 us a
    call of sphstab_growth_rate_n); the caller must pass valid addresses of
    the right types, which is why only the package's own loops use it."""
    res, args = PROTOTYPES[name]
    f = lib[name]  # a new function object: c's prototypes stay as they are
    f.restype = res
    f.argtypes = [t if t in _SCALARS else c_void_p for t in args]
    return f


def kind(t):
    """The signature kind of a ctypes type (tools/bind_api.py's kinds)."""
    if t is None:
        return "V"
    if hasattr(t, "kind"):
        return t.kind
    scalar = {c_int: "I", c_uint: "I", c_double: "D", c_size_t: "Z", c_long: "L"}
    if t in scalar:
        return scalar[t]
    if t is c_char_p:
        return "C*"
    if t is c_void_p:
        return "*"
    if hasattr(t, "_type_"):
        inner = t._type_
        if inner is c_char_p:
            return "P"
        if inner in scalar:
            return scalar[inner] + "*"
        if hasattr(inner, "c_name"):
            return "S:%s*" % inner.c_name
    raise TypeError("no kind for %r" % (t,))
