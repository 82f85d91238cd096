"""sim.py: the SPH integrator with its state as numpy arrays (count, or count x dim), perturbations and measurements."""
from ctypes import byref, c_double, c_int, c_size_t

import numpy as np

from . import _args, _lib, _enums as enums
from . import _params
from ._handle import Handle
from ._errors import BlowupError, error
from ._kernel import watch
from ._scene import Scene

_c = _lib.c
_EBLOWUP = _lib.CONSTANTS["SPHSTAB_EBLOWUP"]
_EDOM = _lib.CONSTANTS["SPHSTAB_EDOM"]


_f64 = _args.f64  # C-contiguous, aligned float64; a scalar stays 0-dimensional


def _scene(scene):
    """scene, the Scene of set_eigenmode(_k), or a TypeError."""
    if not isinstance(scene, Scene):
        raise TypeError("sphstab: scene must be a sphstab.Scene, not %r" % (scene,))
    return scene


class Simulation:
    """The library's integrator (sphstab_sim): Simulation(n, boundary, params,
    **kw) with the fields of sphstab_params as keyword arguments.

    In 1D n is the number of particles; in 2D/3D the number of conventional
    cells per side (size is then the particle count).  State arrays have
    shape (size,) in 1D and (size, dim) in 2D/3D, particle-major.  A
    simulation is used by one thread at a time (each call takes it
    exclusively); close() or a with block frees it at once."""

    def __init__(self, n, boundary="periodic", params=None, **kw):
        n = _args.size(n, "n", "Simulation")
        p = _params.make(params, kw)
        cp = p._to_c()
        st = c_int(0)
        b = enums.Boundary.parse(boundary, "boundary")
        with watch(p.kernel):  # a user kernel's exception, raised as itself
            self._alloc(p, cp, n, b, st)
        self._kernel = p.kernel  # keeps a library-allocated kernel alive
        self.params = p.copy()
        self._n = int(_c.sphstab_sim_size(self._h._ptr))
        self._dim = int(_c.sphstab_sim_dim(self._h._ptr))

    def _alloc(self, p, cp, n, b, st):
        ptr = _c.sphstab_sim_alloc(byref(cp), n, int(b), byref(st))
        if not ptr:
            nmin = c_size_t(0)
            if (st.value == _EDOM and _c.sphstab_params_check(byref(cp)) == 0 and
                    _c.sphstab_sim_min_size(byref(cp), int(b), byref(nmin)) == 0 and n < nmin.value):
                raise error(st.value, "n", "%d %s too small for the support: at least %d (sphstab_sim_min_size)"
                            % (n, "particles are" if p.dim == 1 else "cells per side are", nmin.value),
                            "Simulation")
            _params.raise_for(cp, st.value, "Simulation")
        # (freed with the object if a kernel function raised all the same)
        self._h = Handle(ptr.value, _c.sphstab_sim_free, "simulation")

    def close(self):
        self._h.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _x(self, fn, *args):
        """fn(ptr, *args) alone, a user kernel's exception raised as itself
        (every call on a simulation may evaluate its kernel)."""
        with watch(self._kernel):
            return self._h.exclusive(fn, *args)

    def _call(self, fn, *args, context=None):
        st = self._x(fn, *args)
        if st:
            raise error(st, context="Simulation.%s" % context)
        return st

    def _shape(self):
        return (self._n,) if self._dim == 1 else (self._n, self._dim)

    def _state_in(self, x, what):
        if x is None:
            return None
        a = _f64(x)
        if a.shape != self._shape():
            raise ValueError("sphstab: %s has shape %s, the simulation's state %s" % (what, a.shape, self._shape()))
        return a

    size = property(lambda self: self._n, doc="The particle count.")
    dim = property(lambda self: self._dim)
    time = property(lambda self: self._x(_c.sphstab_sim_time))
    steps = property(lambda self: int(self._x(_c.sphstab_sim_steps)),
                     doc="Steps taken since set_state.")
    rebuilds = property(lambda self: int(self._x(_c.sphstab_sim_rebuilds)))

    # -- state -------------------------------------------------------------

    def set_state(self, xi=None, v=None):
        """Displacements xi from the sites and velocities v at t - dt/2 (None:
        zero); resets the time to 0."""
        self._call(_c.sphstab_sim_set_state, self._state_in(xi, "xi"), self._state_in(v, "v"),
                   context="set_state")

    def get_state(self):
        """(xi, v) as new arrays."""
        xi, v = np.empty(self._shape()), np.empty(self._shape())
        self._call(_c.sphstab_sim_get_state, xi, v, context="get_state")
        return xi, v

    def step(self, nsteps=1):
        """Advance nsteps steps.  BlowupError (with .done, the steps completed)
        when a step would make the state non-finite; the state is then the
        last finite one."""
        nsteps = _args.size(nsteps, "nsteps", "Simulation.step")
        before = int(self._x(_c.sphstab_sim_steps))
        st = self._x(_c.sphstab_sim_step, nsteps)
        if st:
            e = error(st, context="Simulation.step(%d)" % nsteps)
            if st == _EBLOWUP:
                e.done = int(self._x(_c.sphstab_sim_steps)) - before
            raise e

    def density(self):
        rho = np.empty(self._n)
        self._call(_c.sphstab_sim_get_density, rho, context="density")
        return rho

    def set_density(self, rho):
        """The density state (continuity density only)."""
        r = _f64(rho)
        if r.shape != (self._n,):
            raise ValueError("sphstab: rho has shape %s, want (%d,)" % (r.shape, self._n))
        self._call(_c.sphstab_sim_set_density, r, context="set_density")

    def set_viscosity(self, mode):
        """Viscosity.ALWAYS (the analysed form) or Viscosity.APPROACH."""
        self._call(_c.sphstab_sim_set_viscosity, int(enums.Viscosity.parse(mode, "viscosity")),
                   context="set_viscosity")

    def restart(self):
        """The first-step rule on the current state (sphstab_sim_restart):
        KDK's stored acceleration = a(x, v, rho), PEC's half state = the
        state; nothing for the leapfrog."""
        self._call(_c.sphstab_sim_restart, context="restart")

    def synchronous_velocity(self):
        """v^n at the current time, the state's shape (the state unchanged)."""
        v = np.empty(self._shape())
        self._call(_c.sphstab_sim_synchronous_velocity, v, context="synchronous_velocity")
        return v

    def _field_shape(self, f):
        dens = f in (enums.Field.DENSITY, enums.Field.HALF_DENSITY)
        if f in (enums.Field.STRESS, enums.Field.HALF_STRESS):  # n_S = 1, 3, 6 components
            return (self._n, (1, 3, 6)[self._dim - 1])
        return (self._n,) if dens else self._shape()

    def get_field(self, field):
        """The values of a field (Field or its name: "position", "velocity",
        "density", "acceleration" (KDK), "half_position", "half_velocity",
        "half_density" (PEC), "stress", "half_stress" (a solid; PEC)) as a
        new array: the state's shape, (size,) for a density (rho itself),
        (size, n_S) for a stress (S itself, n_S = 1, 3, 6).  NotSupportedError for a field the
        scheme does not have."""
        f = enums.Field.parse(field, "field")
        out = np.empty(self._field_shape(f))
        self._call(_c.sphstab_sim_get_field, int(f), out, context="get_field")
        return out

    def set_field(self, field, values):
        """Set that field only (sphstab_sim_set_field: the step count kept;
        held particles keep their values)."""
        f = enums.Field.parse(field, "field")
        a = _f64(values)
        if a.shape != self._field_shape(f):
            raise ValueError("sphstab: the %s field has shape %s, want %s" % (f, a.shape, self._field_shape(f)))
        self._call(_c.sphstab_sim_set_field, int(f), a, context="set_field")

    def momentum(self):
        """m sum v: a float in 1D, dim components in 2D/3D."""
        p = np.empty(self._dim)
        self._call(_c.sphstab_sim_momentum_k, p, context="momentum")
        return float(p[0]) if self._dim == 1 else p

    def sites(self):
        x = np.empty(self._shape())
        self._call(_c.sphstab_sim_sites, x, context="sites")
        return x

    def box(self):
        b = np.empty(self._dim)
        self._call(_c.sphstab_sim_box, b, context="box")
        return b

    def held(self):
        """A bool array: the particles held in place (fixed ends)."""
        return np.array([bool(self._x(_c.sphstab_sim_is_held, i)) for i in range(self._n)])

    # -- perturbations and measurement ---------------------------------------

    def add_mode(self, k, amplitude, phase=0.0, field="position"):
        """amplitude cos(theta i + phase), theta = 2 pi k / n (1D)."""
        self._call(_c.sphstab_sim_add_mode, _args.size(k, "k", "Simulation.add_mode"), float(amplitude), float(phase),
                   int(enums.Field.parse(field, "field")), context="add_mode")

    def kick(self, i, dv):
        self._call(_c.sphstab_sim_kick, _args.size(i, "i", "Simulation.kick"), float(dv), context="kick")

    def set_eigenmode(self, scene, k, amplitude):
        """The growing eigenvector of scene's amplification matrix at
        theta = 2 pi k / n (1D, periodic)."""
        scene = _scene(scene)
        k, amp = _args.size(k, "k", "Simulation.set_eigenmode"), float(amplitude)

        def run(ptr):
            return scene._h.shared(lambda sp: _c.sphstab_sim_set_eigenmode(ptr, sp, k, amp))
        st = self._x(run)
        if st:
            raise error(st, context="Simulation.set_eigenmode")

    def mode_amplitude(self, k, field="position"):
        """(c, s): the projection of a field on lattice mode k (1D)."""
        a, b = c_double(), c_double()
        self._call(_c.sphstab_sim_mode_amplitude, _args.size(k, "k", "Simulation.mode_amplitude"),
                   int(enums.Field.parse(field, "field")),
                   byref(a), byref(b), context="mode_amplitude")
        return a.value, b.value

    def _nwave(self, nwave, context):
        """The dim wave numbers as C longs, each an integer (not rounded: [1.5,
        0.7] is a TypeError, not (1, 0)) within a long."""
        return _args.integers(nwave, "nwave", self._dim, _lib.LongArray.dtype, _args.LONG_MIN, _args.LONG_MAX,
                              context)

    def _e(self, e, field=None):
        if e is None:
            return None
        a = _f64(e).reshape(-1)
        want = self._dim
        if field in (enums.Field.STRESS, enums.Field.HALF_STRESS):
            want = (1, 3, 6)[self._dim - 1]
        if a.size != want:
            raise ValueError("sphstab: e has %d components, want %d" % (a.size, want))
        return a

    def add_wave(self, nwave, amplitude, e=None, phase=0.0, field="position"):
        """amplitude e cos(k.X + phase), k_a = 2 pi nwave[a] / box_a; e (dim
        components) is the direction (None for the density only)."""
        f = enums.Field.parse(field, "field")
        self._call(_c.sphstab_sim_add_wave, self._nwave(nwave, "Simulation.add_wave"), self._e(e, f), float(amplitude),
                   float(phase), int(f), context="add_wave")

    def wave_amplitude(self, nwave, e=None, field="position"):
        """(c, s): the least-squares projection of a field on the wave."""
        a, b = c_double(), c_double()
        f = enums.Field.parse(field, "field")
        self._call(_c.sphstab_sim_wave_amplitude, self._nwave(nwave, "Simulation.wave_amplitude"), self._e(e, f),
                   int(f), byref(a), byref(b), context="wave_amplitude")
        return a.value, b.value

    def set_eigenmode_k(self, scene, nwave, amplitude):
        scene = _scene(scene)
        w = self._nwave(nwave, "Simulation.set_eigenmode_k")
        amp = float(amplitude)

        def run(ptr):
            return scene._h.shared(lambda sp: _c.sphstab_sim_set_eigenmode_k(ptr, sp, w, amp))
        st = self._x(run)
        if st:
            raise error(st, context="Simulation.set_eigenmode_k")

    def record(self, nsteps, what="mode_position", index=0):
        """Run nsteps steps recording a quantity before the first and after
        each (nsteps + 1 values, sphstab_sim_record; 1D).  On a blow-up the
        BlowupError carries .done and .record (the values up to then)."""
        # nsteps + 1 values must be addressable, so nsteps < SIZE_MAX.
        nsteps = _args.size(nsteps, "nsteps", "Simulation.record", hi=_args.SIZE_MAX - 1)
        index = _args.size(index, "index", "Simulation.record")
        rec = int(enums.Record.parse(what, "record"))
        out = _args.empty(nsteps + 1, "Simulation.record")
        done = c_size_t()
        st = self._x(_c.sphstab_sim_record, nsteps, rec, index, out, byref(done))
        if st:
            e = error(st, context="Simulation.record")
            if isinstance(e, BlowupError):
                e.done = done.value
                e.record = out[:done.value + 1].copy()
            raise e
        return out
