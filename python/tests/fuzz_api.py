"""fuzz_api.py: every public function and method of the Python binding, called at random with wrong types, counts and out= arrays, on stale scenes.

Usage: fuzz_api.py [--seed N] [--calls N] [--verbose]

Some of the time each argument is wrong: a non-integral, negative or huge
count or index, a bad real, an array spoiled in value, layout, dtype or
shape, a wrong out= array, an unknown enum; between calls the scenes are
re-planned by set_params (their order changes) and objects are closed.
Each call either answers or raises sphstab.Error, TypeError, ValueError,
IndexError or OverflowError (or Probe, the exception of the driver's own
kernel function, re-raised as itself); anything else (an AttributeError, a
ZeroDivisionError, numpy's own MemoryError, a warning, a result not of the
scene's order) is a failure, printed with its arguments and traceback.
Memory errors in the library are the sanitizers' part:
tests/test_python_fuzz.sh runs this under AddressSanitizer and UBSan when
the library is built with them (make test SANITIZE=1, make
test-python-asan), where a report aborts the run.  The tables MODULE and
CLASSES name every public callable; the first test checks them against
sphstab.__all__ and dir() of the classes.  Every entry is called once,
then at random; deterministic for a seed (default 2385); what a call may
run (steps, map sizes, h/dx) is kept small, so that 2000 calls take a few
seconds.  It prints one PASS or FAIL line per test.
"""
import argparse
import math
import random
import sys
import time
import traceback
import warnings

import numpy as np

import sphstab
from sphstab import _lib

class Probe(Exception):
    """Raised by the driver's own kernel functions: the binding must raise it
    as itself (the same class) from the call that evaluated the kernel."""


def raising(q):
    raise Probe("raised by a kernel function at q = %r" % q)


ALLOWED = (sphstab.Error, TypeError, ValueError, IndexError, OverflowError, Probe)
SIZE_MAX = 2 ** 64 - 1

# ---------------------------------------------------------------------------
# Values.  Each generator takes the random source r and returns a value:
# a good one with probability GOOD, otherwise an adversarial one.

GOOD = 0.7
NOT_INTEGERS = [2.5, 2.0, np.float64(3.0), -0.5, float("nan"), float("inf"), "2", b"2", None, True, False,
                np.bool_(True), 1j, [1], (), object()]
BAD_INTS = [-1, -2, -2 ** 31, -2 ** 31 - 1, 2 ** 31, 2 ** 32, 2 ** 32 + 2, -2 ** 63, -2 ** 64, 2 ** 64,
            2 ** 64 + 1, 2 ** 100, -2 ** 100, np.int64(-1), np.int8(-3)]
# Wrong counts of work: negative or beyond a size_t (2^32 steps is a valid
# count, and runs for ever).
BAD_COUNTS = [v for v in BAD_INTS if v < 0 or v > SIZE_MAX]
HUGE_SIZES = [2 ** 63, 2 ** 64 - 1, np.uint64(2 ** 64 - 1), 2 ** 62 + 1, 2 ** 40]
NOT_REALS = [float("nan"), float("inf"), -float("inf"), 0.0, -1.0, -0.0, 1e308, -1e308, 5e-324, 1e-300, "1.5",
             None, 1j, 2 ** 2000, [1.0], np.float32(1.5), np.array([1.0, 2.0]), True]


def good(r):
    return r.random() < GOOD


def count(lo, hi):
    """A count of work (steps, particles): good in [lo, hi]; never a huge
    valid value, which would run for ever."""
    def gen(r):
        if good(r):
            v = r.randint(lo, hi)
            return np.int64(v) if r.random() < 0.2 else v
        return r.choice(BAD_COUNTS + NOT_INTEGERS)
    return gen


def index(lo, hi):
    """An index or mask: good in [lo, hi], or a huge size_t the library must refuse."""
    def gen(r):
        x = r.random()
        if x < GOOD:
            return r.randint(lo, hi)
        if x < GOOD + 0.1:
            return r.choice(HUGE_SIZES)
        return r.choice(BAD_INTS + NOT_INTEGERS)
    return gen


def real(lo, hi):
    def gen(r):
        return r.uniform(lo, hi) if good(r) else r.choice(NOT_REALS)
    return gen


def choice(goods, bads):
    def gen(r):
        return r.choice(goods) if good(r) else r.choice(bads)
    return gen


def enum_value(enum):
    names = [m.name.lower() for m in enum if m.name != "COUNT"]
    bads = ["nope", "", "COUNT", 99, -1, 2 ** 32, 2 ** 32 + 1, -2 ** 40, 1.0, None, True, b"x", [0]]
    return choice(names + list(enum) + [int(m) for m in enum if m.name != "COUNT"], bads)


def unaligned(a):
    a = np.asarray(a, dtype=np.float64)
    buf = bytearray(a.nbytes + 1)
    u = np.frombuffer(buf, dtype=np.float64, offset=1, count=a.size).reshape(a.shape)
    u[...] = a
    return u


def spoil(r, a):
    """An adversarial variant of the float array a: its values, its layout
    (unaligned, strided, reversed, Fortran order, read-only), its dtype or
    its kind."""
    a = np.asarray(a, dtype=np.float64)
    k = r.randrange(16)
    if k == 0:
        return unaligned(a)
    if k == 1:
        big = np.repeat(a.reshape(-1), 3).reshape(a.shape + (3,)) if a.ndim else np.array([a, a, a])
        return big[..., 1] if a.ndim else big[1:2].reshape(())
    if k == 2:
        return a[::-1] if a.ndim else a
    if k == 3:
        return np.asfortranarray(a) if a.ndim > 1 else a.reshape(-1)[:0]
    if k == 4:
        b = a.copy()
        b.flags.writeable = False
        return b
    if k == 5:
        return a.astype(np.float32)
    if k == 6:
        return a.astype(np.complex128) + 0.5j
    if k == 7:
        return a.astype(">f8")
    if k == 8:
        return a.tolist()
    if k == 9:
        return np.full(a.shape, r.choice([np.nan, np.inf, -np.inf, 1e308, -0.0]))
    if k == 10:
        return a.reshape(a.shape + (1,))
    if k == 11:
        return np.zeros((0,) + a.shape[1:])
    if k == 12:
        return a.astype(object)
    if k == 13:
        return np.array("abc")
    if k == 14:
        return a.astype(np.int64)
    return a.reshape(-1)[:max(0, a.size - 1)]


def modes(r, dim, n=None):
    """Good modes of a dim-dimensional scene: shape (n,), (n, m) or () in 1D,
    (..., dim) in 2D/3D; random values in [-4, 4] (theta outside [0, pi]
    is the library's to refuse in 1D)."""
    shape = r.choice([(), (n or r.randint(0, 9),), (2, 3)])
    lo = 0.0 if r.random() < 0.8 else -4.0
    vals = np.array([r.uniform(lo, 4.0) for _ in range(int(np.prod(shape)) * dim)])
    if dim == 1:
        return vals.reshape(shape)
    return vals.reshape(shape + (dim,))


def one_mode(r, dim):
    """A good single mode: a float in 1D, dim components otherwise."""
    v = [r.uniform(0.0, 3.0) for _ in range(dim)]
    return v[0] if dim == 1 else np.array(v)


def theta_for(r, obj):
    dim = r.choice([1, 2, 3]) if r.random() < 0.2 else obj_dim(obj)
    th = modes(r, dim)
    return th if good(r) else spoil(r, th)


def obj_dim(obj):
    try:
        return obj.dim
    except ALLOWED:  # closed
        return 1


def out_for(r, obj, th):
    """None, an out= of the modes' shape, or a wrong one."""
    if r.random() < 0.4:
        return None
    dim = obj_dim(obj)
    a = np.asarray(th) if not isinstance(th, (list, str)) else np.zeros(3)
    shape = a.shape if dim == 1 or a.ndim == 0 else a.shape[:-1]
    o = np.full(shape, -7.0)
    return o if good(r) else spoil(r, o)


# ---------------------------------------------------------------------------
# The objects the calls act on.  A pool of scenes of every dimension and
# scheme (re-planned by set_params between calls, so that what a scene was
# when a previous call sized something is stale), simulations, kernels.

LATTICES = {1: ["chain"], 2: ["square", "hexagonal"], 3: ["cubic", "bcc", "fcc"]}


def scene_fields(r):
    dim = r.choice([1, 1, 2, 3])
    kw = dict(dim=dim, lattice=r.choice(LATTICES[dim] + ["default"]), h=r.uniform(1.0, 1.6),
              density=r.choice(["summation", "continuity"] + (["neighbour"] if dim == 1 else [])),
              integrator=r.choice(["leapfrog", "kdk", "pec"]), form=r.choice([f for f in sphstab.Form if f.name != "COUNT"]),
              alpha=r.choice([0.0, 0.3]), epsilon=r.choice([0.0, 0.01]),
              kernel=r.choice(["cubic", "quartic", "wendland-c2"]))
    if r.random() < 0.2:
        kw.update(as_epsilon=0.2, as_n=4.0)
    if r.random() < 0.2:
        kw.update(eos="tait", background_pressure=0.01)
    return kw


def param_changes(r):
    """Keyword changes for set_params / Params: mostly good, the rest of
    every kind of wrong value."""
    kw = {}
    for _ in range(r.randint(0, 3)):
        name = r.choice(sphstab._params.FIELDS + ("nonsense",))
        if name in ("dim",):
            v = index(1, 3)(r)
        elif name == "as_frozen":
            v = choice([0, 1, True, False], BAD_INTS + NOT_INTEGERS)(r)
        elif name in ("form", "density", "lattice", "eos", "integrator"):
            v = enum_value(getattr(sphstab, {"form": "Form", "density": "Density", "lattice": "Lattice",
                                             "eos": "Eos", "integrator": "Integrator"}[name]))(r)
        elif name == "kernel":
            v = choice(["cubic", "QUARTIC", None, sphstab.kernel("quintic")], ["cubical", 3, b"cubic", 1.5])(r)
        elif name == "h":
            v = real(0.9, 1.8)(r)
        elif name in ("dt",):
            v = real(0.001, 0.3)(r)
        else:
            v = real(0.0, 1.0)(r) if r.random() < 0.5 else real(0.9, 1.1)(r)
        kw[name] = v
    return kw


class World:
    def __init__(self, r):
        self.r = r
        self.kernels = [sphstab.kernel("cubic"), sphstab.Kernel.gaussian(4.5)]
        self.kernels.append(sphstab.Kernel.from_function(
            "py-cubic", 2.0, lambda q: 0.25 * (2 - q) ** 3 - (1 - q) ** 3 if q < 1 else 0.25 * (2 - q) ** 3))
        self.scenes = [sphstab.Scene(**scene_fields(r)) for _ in range(6)]
        self.scenes.append(sphstab.Scene(h=1.3, kernel=self.kernels[2]))
        self.sims = [self.new_sim() for _ in range(3)]

    def new_sim(self):
        r = self.r
        for _ in range(20):
            kw = scene_fields(r)
            dim = kw["dim"]
            n = {1: r.randint(8, 40), 2: r.randint(6, 8), 3: r.randint(5, 6)}[dim]
            try:
                return sphstab.Simulation(n, "periodic", **kw)
            except sphstab.Error:
                continue
        return sphstab.Simulation(16, "periodic", h=1.3)

    def scene(self):
        return self.r.choice(self.scenes)

    def sim(self):
        return self.r.choice(self.sims)

    def stir(self):
        """Between calls: re-plan a scene (changing its dim, density or
        integrator, so that its order changes), replace a closed object."""
        r = self.r
        i = r.randrange(len(self.scenes))
        sc = self.scenes[i]
        if sc.closed:
            self.scenes[i] = sphstab.Scene(**scene_fields(r))
        elif r.random() < 0.5:
            kw = scene_fields(r)
            try:
                sc.set_params(**{k: kw[k] for k in r.sample(sorted(kw), r.randint(1, 4))})
            except sphstab.Error:
                pass
        j = r.randrange(len(self.sims))
        if self.sims[j]._h.closed:
            self.sims[j] = self.new_sim()


# ---------------------------------------------------------------------------
# The table: (name, object to call it on, argument generator).  An
# argument generator returns (args, kwargs) for the object.

def A(*args, **kw):
    return args, kw


def scene_calls():
    per_mode = {}
    for name in ("growth_rate", "growth_semidiscrete", "growth_factor"):
        def gen(r, w, sc, name=name):
            th = theta_for(r, sc)
            out = out_for(r, sc, th)
            return A(th) if out is None else A(th, out=out)
        per_mode[name] = gen
    for name in ("eigenvalues", "amplification", "rs", "s_roundoff", "stiffness_eigenvalues"):
        per_mode[name] = lambda r, w, sc: A(theta_for(r, sc))
    per_mode.update({
        "growth_rate_materials": lambda r, w, sc: A(
            theta_for(r, sc) if not good(r) else one_mode(r, obj_dim(sc)),
            real(0.8, 1.2)(r) if r.random() < 0.5 else np.linspace(0.9, 1.1, r.randint(0, 5)),
            *([] if r.random() < 0.5 else [real(0.5, 2.0)(r)])),
        "cell": lambda r, w, sc: A(None if r.random() < 0.4 else theta_for(r, sc),
                                   index(0, sphstab.CELL_ALL)(r) if r.random() < 0.7 else sphstab.CELL_ALL),
        "material_from_stress": lambda r, w, sc: A(real(-0.05, 0.05)(r), real(0.5, 2.0)(r)),
        "set_material": lambda r, w, sc: A(real(0.9, 1.1)(r), real(0.5, 2.0)(r)),
        "set_params": lambda r, w, sc: A(**param_changes(r)) if r.random() < 0.8 else A(
            r.choice([sphstab.Params(**scene_fields(r)), None, "params", 3, {}])),
        "set_threads": lambda r, w, sc: A(index(0, 4)(r)),
        "close": lambda r, w, sc: A(),  # World.stir replaces closed objects
    })
    for name in ("criterion", "dt_max", "stability", "max_growth", "long_wave_speed"):
        per_mode[name] = lambda r, w, sc: A()
    for name in ("closed", "density", "dim", "lattice", "order", "params", "shells", "sound_speed", "stress",
                 "threads"):
        per_mode[name] = "property"
    return per_mode


def sim_calls():
    def state(r, sim, what="state"):
        shape = (sim.size,) if sim.dim == 1 or what == "density" else (sim.size, sim.dim)
        a = np.array([r.uniform(-1e-4, 1e-4) for _ in range(int(np.prod(shape)))]).reshape(shape)
        if what == "density":
            a = a + 1.0
        return a if good(r) else spoil(r, a)

    def nwave(r, sim):
        if good(r):
            return [r.randint(-3, 3) for _ in range(sim.dim)]
        return r.choice([[1.5, 0.7][:sim.dim], [2 ** 63] * sim.dim, [True] * sim.dim, [1] * (sim.dim + 1), "12",
                         np.array([1.0] * sim.dim), [-2 ** 63] * sim.dim, None, [[1]], [2 ** 63 - 1] * sim.dim])

    def e(r, sim):
        if r.random() < 0.2:
            return None
        v = np.array([r.uniform(-1.0, 1.0) for _ in range(sim.dim)])
        return v if good(r) else spoil(r, v)

    field = enum_value(sphstab.Field)
    calls = {
        "set_state": lambda r, w, s: A(state(r, s) if r.random() < 0.8 else None, state(r, s) if r.random() < 0.5 else None),
        "get_state": lambda r, w, s: A(),
        "step": lambda r, w, s: A(count(0, 3)(r)),
        "set_density": lambda r, w, s: A(state(r, s, "density")),
        "set_viscosity": lambda r, w, s: A(enum_value(sphstab.Viscosity)(r)),
        "get_field": lambda r, w, s: A(field(r)),
        "set_field": lambda r, w, s: A(field(r), state(r, s, r.choice(["state", "density"]))),
        "add_mode": lambda r, w, s: A(index(0, s.size // 2)(r), real(-1e-4, 1e-4)(r), real(0.0, 6.0)(r), field=field(r)),
        "kick": lambda r, w, s: A(index(0, s.size - 1)(r), real(-1e-4, 1e-4)(r)),
        "set_eigenmode": lambda r, w, s: A(r.choice(w.scenes) if good(r) else r.choice([None, "sc", 3, w.sims[0]]),
                                           index(0, s.size // 2)(r), real(1e-10, 1e-8)(r)),
        "set_eigenmode_k": lambda r, w, s: A(r.choice(w.scenes) if good(r) else r.choice([None, "sc", 3]),
                                             nwave(r, s), real(1e-10, 1e-8)(r)),
        "mode_amplitude": lambda r, w, s: A(index(0, s.size // 2)(r), field=field(r)),
        "add_wave": lambda r, w, s: A(nwave(r, s), real(-1e-4, 1e-4)(r), e=e(r, s), phase=real(0.0, 6.0)(r), field=field(r)),
        "wave_amplitude": lambda r, w, s: A(nwave(r, s), e=e(r, s), field=field(r)),
        "record": lambda r, w, s: A(count(0, 3)(r), enum_value(sphstab.Record)(r), index(0, s.size - 1)(r)),
        "close": lambda r, w, s: A(),
    }
    for name in ("box", "density", "held", "momentum", "restart", "sites", "synchronous_velocity"):
        calls[name] = lambda r, w, s: A()
    for name in ("dim", "rebuilds", "size", "steps", "time"):
        calls[name] = "property"
    return calls


def kernel_calls():
    return {
        "eval": lambda r, w, k: A(real(0.0, 3.0)(r) if r.random() < 0.7 else np.linspace(0.0, 3.0, r.randint(0, 5)),
                                  real(0.5, 2.0)(r), index(1, 3)(r)),
        "odd_w2_sum": lambda r, w, k: A(real(0.8, 2.5)(r)),
        "h_from_support_radius": lambda r, w, k: A(real(0.5, 5.0)(r)),
        "h_from_dehnen_aly": lambda r, w, k: A(real(0.5, 5.0)(r), index(1, 3)(r)),
        "h_over_dx_limit": lambda r, w, k: A(),
        "info": lambda r, w, k: A(),
        "gaussian": lambda r, w, k: A(real(1.0, 26.0)(r)),
        "from_function": lambda r, w, k: A(
            choice(["user"], [None, 3, b"x", "nul\0name"])(r), real(1.0, 3.0)(r),
            choice([lambda q: math.exp(-q * q)], [None, 3, lambda q: "x", raising, lambda q: math.nan,
                                                  lambda: 1.0, lambda q: [q]])(r),
            norm=choice([(0.0, 0.0, 0.0)], [(1.0,), (-1.0, 0.0, 0.0), "abc", (float("nan"),) * 3, None])(r)),
        "name": "property", "support": "property",
    }


def params_calls():
    return {
        "check": lambda r, w, p: A(),
        "copy": lambda r, w, p: A(),
        "as_dict": lambda r, w, p: A(),
        "replace": lambda r, w, p: A(**param_changes(r)),
        "update": lambda r, w, p: A(**param_changes(r)),
    }


def maps_grid(r, lo=1.0, hi=1.6):
    """An axis of a map: its values, or a Grid (the plan's grid), each
    sometimes spoiled (a Grid with a bad range or count)."""
    if r.random() < 0.3:
        return sphstab.Grid(*grid_args(r, lo, hi))
    if good(r):
        return np.linspace(lo, hi, r.randint(1, 3))
    return spoil(r, np.linspace(lo, hi, 2))


def grid_args(r, lo=1.0, hi=1.6):
    if good(r):
        return lo, hi, r.randint(1, 3)
    return r.choice([(hi, lo, 2), (lo, lo, 2), (lo, float("nan"), 2), (lo, hi, 70000), (lo, hi, -1), (lo, hi, 2.5),
                     ("a", hi, 2), (lo, hi, None)])


MODULE = {
    "Scene": lambda r, w: A(**param_changes(r)) if r.random() < 0.7 else A(**scene_fields(r)),
    "Simulation": lambda r, w: A(index(8, 24)(r) if r.random() < 0.9 else r.choice(HUGE_SIZES),
                                 enum_value(sphstab.Boundary)(r), **param_changes(r)),
    "Params": lambda r, w: A(**param_changes(r)),
    "kernel": lambda r, w: A(choice(["cubic", "Wendland-C4", sphstab.kernel("quartic")],
                                    ["cubical", None, 3, b"cubic", ""])(r)),
    "kernels": lambda r, w: A(),
    "strerror": lambda r, w: A(index(-3, 9)(r)),
    "fit_growth": lambda r, w: A(np.exp(0.1 * np.arange(r.randint(0, 30))) if good(r)
                                 else spoil(r, np.exp(0.1 * np.arange(20.0))), real(0.01, 1.0)(r)),
    "fit_recurrence": lambda r, w: A(np.cos(0.3 * np.arange(r.randint(0, 30))) if good(r)
                                     else spoil(r, np.cos(0.3 * np.arange(20.0))),
                                     index(0, 10)(r), *([] if r.random() < 0.3 else [index(5, 29)(r)])),
    "cell_cost": lambda r, w: A(theta=None if r.random() < 0.5 else theta_for(r, w.scene()),
                                what=index(0, sphstab.CELL_ALL)(r), **param_changes(r)),
    "h_over_dx_limit": lambda r, w: A(choice([None, "cubic", w.kernels[1]], [3, "nope", b"cubic"])(r)),
    "stable_intervals": lambda r, w: A(enum_value(sphstab.Axis)(r), real(0.9, 1.2)(r), real(1.2, 1.5)(r),
                                       **{k: v for k, v in param_changes(r).items() if k not in ("dim",)}),
    "strain_map": lambda r, w: A(maps_grid(r), maps_grid(r, -0.05, 0.05),
                                 r.choice(["cubic", "quartic"]) if good(r) else 3,
                                 cfl=real(0.05, 0.3)(r), theta=choice([None, "pi", 1.1], ["tau", [1.0, 2.0], 1j])(r),
                                 what=index(0, sphstab.CELL_ALL)(r),
                                 progress=choice([None, lambda d, n: None], [3, "yes", lambda: None])(r)),
    "growth_map": lambda r, w: A(maps_grid(r), np.linspace(0.1, 3.0, r.randint(0, 5)) if good(r)
                                 else spoil(r, np.linspace(0.1, 3.0, 4)),
                                 real(-0.05, 0.05)(r), r.choice(["cubic", w.kernels[2]]) if good(r) else None,
                                 threads=choice([1, 2, 0], [-1, 65, 1.5, "2"])(r)),
    "Grid": lambda r, w: A(*grid_args(r)),
}
for _e in ("Axis", "Boundary", "CellVerdict", "Density", "Eos", "Field", "Form", "Integrator", "Lattice", "Record",
           "Verdict", "Viscosity"):
    MODULE[_e + ".parse"] = (lambda e: lambda r, w: A(enum_value(getattr(sphstab, e))(r),
                                                      choice([None, "what"], [3])(r)))(_e)

# The names of sphstab.__all__ that are not called, and why.
NOT_CALLED = {
    "CELL_ALL": "a constant", "CELL_CRITERION": "a constant", "CELL_DT_MAX": "a constant",
    "CELL_GROWTH": "a constant", "CELL_VERDICT": "a constant", "GAUSSIAN_CUTOFF_MAX": "a constant",
    "GAUSSIAN_CUTOFF_MIN": "a constant",
    "Error": "an exception class", "SphstabError": "an exception class", "BlowupError": "an exception class",
    "DomainError": "an exception class", "InvalidError": "an exception class", "NoConvergenceError": "an exception class",
    "NoMemoryError": "an exception class", "NotSupportedError": "an exception class",
    "Cell": "a result (made by Scene.cell)", "GrowthFit": "a result (made by fit_growth)",
    "KernelInfo": "a result (made by Kernel.info)", "Map": "a result (made by strain_map)",
    "Kernel": "its constructor refuses (TypeError) by design: the table's Kernel part calls its methods",
}

CLASSES = {"Scene": (sphstab.Scene, scene_calls()), "Simulation": (sphstab.Simulation, sim_calls()),
           "Kernel": (sphstab.Kernel, kernel_calls()), "Params": (sphstab.Params, params_calls())}


def completeness():
    """Names that the table misses (or lists but do not exist)."""
    problems = []
    for cname, (cls, table) in CLASSES.items():
        public = {n for n in dir(cls) if not n.startswith("_")}
        if cls is sphstab.Params:
            public -= set(sphstab._params.FIELDS)  # fields: set through Params(), replace, update
        for n in sorted(public - set(table)):
            problems.append("%s.%s is not in the table" % (cname, n))
        for n in sorted(set(table) - public):
            problems.append("%s.%s is in the table but not public" % (cname, n))
    enums = {n.split(".")[0] for n in MODULE if n.endswith(".parse")}
    for n in sorted(set(sphstab.__all__) - set(MODULE) - set(NOT_CALLED) - enums):
        problems.append("sphstab.%s is neither called nor listed in NOT_CALLED" % n)
    for n in sorted((set(MODULE) - enums) | set(NOT_CALLED)):
        base = n.split(".")[0]
        if base not in sphstab.__all__:
            problems.append("sphstab.%s is in the table but not in sphstab.__all__" % n)
    return problems


# ---------------------------------------------------------------------------

def describe(args, kw):
    def short(v):
        s = repr(v)
        return s if len(s) < 60 else s[:57] + "..."
    return ", ".join([short(a) for a in args] + ["%s=%s" % (k, short(v)) for k, v in kw.items()])


def check_result(name, obj, res, args):
    """The shapes the library's own answers imply, where they are easy to
    state: an eigenvalue per order, a square matrix of the order."""
    if not isinstance(obj, sphstab.Scene) or obj.closed:
        return None
    order = int(_lib.c.sphstab_scene_order(obj._h._ptr))
    if name == "eigenvalues" and np.shape(res)[-1:] != (order,):
        return "eigenvalues of shape %s from a scene of order %d" % (np.shape(res), order)
    if name == "amplification" and np.shape(res)[-2:] != (order, order):
        return "amplification of shape %s from a scene of order %d" % (np.shape(res), order)
    if name == "stiffness_eigenvalues":
        dim = obj_dim(obj)
        mu, fl = res
        if np.shape(mu)[-1:] != (dim,) or np.shape(fl) != np.shape(mu)[:-1]:
            return "stiffness_eigenvalues of shapes %s, %s in %dD" % (np.shape(mu), np.shape(fl), dim)
    return None


def main(argv):
    ap = argparse.ArgumentParser(prog="fuzz_api.py", description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=2385)
    ap.add_argument("--calls", type=int, default=2000)
    ap.add_argument("--verbose", action="store_true")
    opt = ap.parse_args(argv)
    ok = True

    problems = completeness()
    # The check's own negative test: a method taken out of the table, and a
    # name listed that does not exist, must each be reported.
    table = CLASSES["Scene"][1]
    gone = table.pop("eigenvalues")
    NOT_CALLED["no_such_name"] = "a probe"
    probe = completeness()
    table["eigenvalues"] = gone
    del NOT_CALLED["no_such_name"]
    if not any("Scene.eigenvalues" in p for p in probe) or not any("no_such_name" in p for p in probe):
        problems.append("the completeness check missed a removed entry or a listed name that does not exist: %s" % probe)
    if problems:
        print("FAIL: python fuzz: the call table is not complete: %s" % "; ".join(problems))
        ok = False
    else:
        n = sum(len(t) for _, t in CLASSES.values()) + len(MODULE)
        print("PASS: python fuzz: the call table covers every public name (%d entries; %d names of "
              "sphstab.__all__ not callable, each with its reason; a missing entry and a stray name are "
              "reported)" % (n, len(NOT_CALLED)))
    sys.stdout.flush()

    r = random.Random(opt.seed)
    np.seterr(all="ignore")
    # A warning is a failure: it is how numpy says it dropped something (a
    # ComplexWarning for an imaginary part, a FutureWarning, ...).
    warnings.simplefilter("error")
    w = World(r)
    names = [("module", n) for n in MODULE] + [(c, n) for c, (_, t) in CLASSES.items() for n in t]
    order = names[:]
    r.shuffle(order)
    failures, counts, raised = [], {}, {}
    slow = [(0.0, "")] * 8
    for i in range(opt.calls):
        # Every entry once (in a shuffled order), then at random.
        where, name = order[i] if i < len(order) else r.choice(names)
        if where == "module":
            gen = MODULE[name]
            obj = None
            if "." in name:
                target = getattr(getattr(sphstab, name.split(".")[0]), "parse")
            else:
                target = getattr(sphstab, name)
            args = gen(r, w)
        else:
            table = CLASSES[where][1]
            obj = {"Scene": w.scene, "Simulation": w.sim, "Kernel": lambda: r.choice(w.kernels),
                   "Params": lambda: sphstab.Params(**scene_fields(r))}[where]()
            gen = table[name]
            if gen == "property":
                target, args = (lambda o=obj, n=name: getattr(o, n)), ((), {})
            else:
                args = gen(r, w, obj)
                target = getattr(obj, name)
        a, kw = args
        what = "%s.%s(%s)" % (where, name, describe(a, kw))
        if opt.verbose:
            print(what)
            sys.stdout.flush()
        counts[where, name] = counts.get((where, name), 0) + 1
        t0 = time.perf_counter()
        try:
            res = target(*a, **kw)
            bad = check_result(name, obj, res, a)
            if bad:
                failures.append("%s: %s" % (what, bad))
        except ALLOWED as e:
            raised[type(e).__name__] = raised.get(type(e).__name__, 0) + 1
        except BaseException as e:  # anything else is a defect of the binding
            failures.append("%s raised %s\n%s" % (what, type(e).__name__, traceback.format_exc().rstrip()))
        dt = time.perf_counter() - t0
        if dt > slow[0][0]:
            slow[0] = (dt, what)
            slow.sort()
        if i % 7 == 0:
            w.stir()

    if opt.verbose:
        for dt, what in slow[::-1]:
            print("slowest: %.3f s %s" % (dt, what))
    never = sorted("%s.%s" % wn for wn in set(names) - set(counts))
    if never:
        failures.append("never called (raise --calls): %s" % ", ".join(never))
    if failures:
        ok = False
        print("FAIL: python fuzz: %d of %d calls (seed %d) failed:" % (len(failures), opt.calls, opt.seed))
        for f in failures[:10]:
            print("  " + f.replace("\n", "\n  "))
    else:
        print("PASS: python fuzz: %d calls of the %d entries (seed %d) each answered or raised an allowed exception "
              "(%s)" % (opt.calls, len(names), opt.seed, ", ".join("%s %d" % kv for kv in sorted(raised.items()))))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
