"""test_api.py: the Python binding against the C library: the C programs' numbers, batch = per-mode to the bit, exceptions for bad input, the integrator's growth, threads and lifetimes.

Run by tests/test_python.sh as: python3 test_api.py BUILD_DIR.  Equality
(not a tolerance) is asserted wherever both sides run the same C code on
the same doubles: a C program's shortest round-trip output (sphstab-map
--report, --format csv) parses back to the exact double, and the batch
calls are documented to equal the per-mode calls to the last bit.
"""
import gc
import math
import os
import subprocess
import sys
import threading
import weakref
from ctypes import byref, c_double, c_size_t

import numpy as np

import sphstab
from sphstab import _lib
from harness import Test, summary

B = sys.argv[1] if len(sys.argv) > 1 else "build"
MAP = os.path.join(B, "sphstab-map")
c = _lib.c


def report(*args):
    """sphstab-map --report as {key: [values...]}; repeated keys (one per
    mode) collect in order."""
    out = subprocess.run([MAP, "--report"] + list(args), check=True, capture_output=True, text=True).stdout
    d = {}
    for line in out.splitlines():
        if ": " not in line:
            continue
        k, v = line.split(": ", 1)
        d.setdefault(k, []).append(v.split(" (")[0].split())
    return d


def num(x):
    return float(x)


# ---------------------------------------------------------------------------

with Test("kernels by name, the table's order and names, info, the Gaussian of a chosen cutoff") as t:
    names = [k.name for k in sphstab.kernels()]
    t.equal(len(names), c.sphstab_kernel_count(), "kernel count")
    for i, n in enumerate(names):
        t.equal(c.sphstab_kernel_name(c.sphstab_kernel_get(i)).decode(), n, "table entry %d" % i)
        t.check(sphstab.kernel(n) is sphstab.kernels()[i], "kernel(%r) is the table's object" % n)
        t.check(sphstab.kernel(n.upper()) == sphstab.kernel(n), "any case: %s" % n.upper())
    t.equal(names[:3], ["cubic", "quartic", "quintic"], "the first three kernels")
    info = sphstab.kernel("quartic").info()
    t.equal((info.name, info.support, info.user), ("quartic", 2.5, False), "quartic info")
    t.equal(info.breaks[-1], info.support, "last break is the support")
    g3, g = sphstab.Kernel.gaussian(3), sphstab.kernel("gaussian")
    t.equal(g3.name, "gaussian-3", "name of the Gaussian cut at 3")
    u = np.linspace(0.0, 3.2, 33) * 0.731
    for dim in (1, 2, 3):
        a, b = g3.eval(u, 0.731, dim), g.eval(u, 0.731, dim)
        t.check(all(np.array_equal(x, y) for x, y in zip(a, b)),
                "gaussian-3 = the built-in gaussian bit for bit (W, W', W'' in %dD)" % dim)
    g8 = sphstab.Kernel.gaussian(8)
    t.equal(g8.name, "gaussian-8", "name of the Gaussian cut at 8")
    t.equal(g8.support, 8.0, "its support")
    # The kernel docs' numbers (kernel.h): Sigma of the 3h Gaussian turns
    # negative at h/dx = 2.148; at 8h it stays positive there.
    t.check(g.odd_w2_sum(2.2) < 0 < g8.odd_w2_sum(2.2), "Sigma(2.2): negative at cutoff 3, positive at 8")
    w, dw, d2w = sphstab.kernel("cubic").eval(0.0, 1.0)
    t.close(w, 2.0 / 3.0, 4 * np.finfo(float).eps, "cubic W(0) in 1D = 2/3 (C_1 = 2/3, f(0) = 1)")


with Test("user kernel from Python functions equals the built-in it copies; a raising f is refused") as t:
    cub = sphstab.kernel("cubic")

    def f(q):
        return 0.25 * (2 - q) ** 3 - (1 - q) ** 3 if q < 1 else 0.25 * (2 - q) ** 3

    k = sphstab.Kernel.from_function("py-cubic", 2.0, f)
    ki = k.info()
    t.check(ki.user and ki.numeric_df and ki.numeric_d2f, "a user kernel with numerical derivatives")
    # C_1 by quadrature to 1e-12 relative (kernel.h) against the exact 2/3.
    t.close(ki.norm[0], 2.0 / 3.0, 1e-12, "C_1 of the copy")
    w1, _, _ = k.eval(0.37, 1.0)
    w2, _, _ = cub.eval(0.37, 1.0)
    t.close(w1, w2, 1e-12, "W(0.37) of the copy (the same f, C_1 to 1e-12)")

    def bad(q):
        raise RuntimeError("boom at %g" % q)

    t.raises(RuntimeError, lambda: sphstab.Kernel.from_function("bad", 2.0, bad),
             "an f that raises: its exception, as itself", lambda e: str(e) == "boom at 0")
    t.raises(sphstab.DomainError, lambda: sphstab.Kernel.from_function("nan", 2.0, lambda q: math.nan),
             "an f that returns NaN: refused with EDOM")


with Test("parameters: the library's defaults, every field round trip through a scene, names of enums") as t:
    p = sphstab.Params()
    want = dict(kernel=None, dim=1, dx=1.0, h=1.0, mass=1.0, rho0=1.01, bulk_modulus=1.0, alpha=0.0,
                epsilon=0.0, dt=0.1, form=sphstab.Form.PAPER, density=sphstab.Density.DEFAULT,
                lattice=sphstab.Lattice.DEFAULT, as_epsilon=0.0, as_epsilon_c=0.0, as_n=4.0, as_dp=0.0,
                as_frozen=0, xsph_epsilon=0.0, eos=sphstab.Eos.LINEAR, gamma=7.0,
                background_pressure=0.0, integrator=sphstab.Integrator.LEAPFROG,
                shear_modulus=0.0, deviatoric_prestress=(0.0,) * 9)
    t.equal(p.as_dict(), want, "Params() = sphstab_params_init (analysis.h's documented defaults)")
    # High-entropy values for every field this version analyses.
    g8 = sphstab.Kernel.gaussian(8)
    q = sphstab.Params(kernel=g8, dx=0.731, h=1.7 * 0.731, mass=1.37, rho0=1.9, bulk_modulus=2.385,
                       alpha=0.3, epsilon=0.013, dt=0.0217, form="difference", density="Summation")
    sc = sphstab.Scene(q)
    got = sc.params
    for name in sphstab._params.FIELDS:
        if name == "lattice":
            t.equal(got.lattice, sphstab.Lattice.CHAIN, "lattice resolved to the chain")
        else:
            t.equal(getattr(got, name), getattr(q, name), "field %s after get_params" % name)
    t.check(got.kernel is g8, "get_params gives back the same Kernel object")
    t.equal(sphstab.Form.parse("SYMMETRIC"), sphstab.Form.SYMMETRIC, "enum names in any case")
    t.equal(sphstab.Boundary.parse("fixed-ends"), sphstab.Boundary.FIXED_ENDS, "'-' for '_'")
    t.raises(ValueError, lambda: sphstab.Params(form="sideways"), "an unknown enum name")
    t.raises(TypeError, lambda: sphstab.Params(hh=1.0), "an unknown field",
             lambda e: "hh" in str(e))
    t.raises(TypeError, lambda: sphstab.Params(h="big"), "a string for a number")
    t.raises(TypeError, lambda: sphstab.Params(dim=2.5), "a float for an int field")


with Test("defaults that follow dim: Scene(dim=2), Scene(dim=3, lattice='fcc') plan with the summation density; "
          "1D keeps the neighbour density") as t:
    for kw, density, lattice in ((dict(dim=2), "summation", "square"), (dict(dim=3, lattice="fcc"), "summation", "fcc"),
                                 (dict(h=1.3), "neighbour", "chain")):
        sc = sphstab.Scene(**kw)
        t.equal(str(sc.params.density), density, "Scene(%s): density" % kw)
        t.equal(str(sc.lattice), lattice, "Scene(%s): lattice" % kw)
        named = sphstab.Scene(**dict(kw, density=density))
        # the same resolved parameters plan the same scene: equal bit for bit
        t.equal(sc.stability(), named.stability(), "Scene(%s): the answers of density=%r" % (kw, density))
    t.equal(int(sphstab.Density.DEFAULT), -1, "Density.DEFAULT is SPHSTAB_DENSITY_DEFAULT (-1)")
    t.raises(sphstab.InvalidError, lambda: sphstab.Scene(dim=2, lattice="fcc"), "fcc in 2D",
             lambda e: e.field == "lattice" and e.reason == "is a 3D lattice; in 2D use square or hexagonal"
             and str(e).startswith("Scene: lattice: is a 3D lattice; in 2D use square or hexagonal (invalid"))


with Test("exceptions: each status code provoked, with the library's message and the offending field") as t:
    def has(status, field=None):
        def ok(e):
            return (e.status == status and e.message == sphstab.strerror(status)
                    and e.message in str(e) and (field is None or e.field == field)
                    and (field is None or (e.reason and e.reason in str(e))))
        return ok
    K = _lib.CONSTANTS
    t.raises(sphstab.DomainError, lambda: sphstab.Scene(h=-1.0), "h < 0", has(K["SPHSTAB_EDOM"], "h"))
    t.raises(sphstab.DomainError, lambda: sphstab.Scene(h=-1.0), "the message leads with the field and the reason",
             lambda e: str(e) == "Scene: h: must be finite and > 0 (%s)" % sphstab.strerror(K["SPHSTAB_EDOM"]))
    t.raises(sphstab.DomainError, lambda: sphstab.Scene(dt=float("nan")), "dt NaN", has(K["SPHSTAB_EDOM"], "dt"))
    t.raises(sphstab.DomainError, lambda: sphstab.Scene(h=5000.0), "beyond the shell limit",
             has(K["SPHSTAB_EDOM"], "h"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Scene(form=99), "an unknown form value",
             has(K["SPHSTAB_EINVAL"], "form"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Scene(lattice="square"), "a 2D lattice in 1D",
             has(K["SPHSTAB_EINVAL"], "lattice"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Scene(kernel="cubical"), "an unknown kernel name",
             lambda e: e.field == "kernel" and "cubic" in e.reason)
    t.raises(sphstab.NotSupportedError, lambda: sphstab.Scene(dim=2, density="neighbour"),
             "neighbour density in 2D", has(K["SPHSTAB_ENOTSUP"], "density"))
    t.raises(sphstab.DomainError, lambda: sphstab.Scene(as_epsilon=-0.2), "a negative as_epsilon",
             has(K["SPHSTAB_EDOM"], "as_epsilon"))
    t.raises(sphstab.DomainError, lambda: sphstab.stable_intervals("dt", 1.0, 0.5), "stable_intervals, lo > hi",
             has(K["SPHSTAB_EDOM"]))
    t.raises(ValueError, lambda: sphstab.stable_intervals("h/dx", 1.0, 2.0), "stable_intervals, an unknown axis")
    t.raises(sphstab.DomainError, lambda: sphstab.Params(h=0.0).check(), "Params.check", has(K["SPHSTAB_EDOM"], "h"))
    sc = sphstab.Scene(h=1.3)
    before = sc.params
    t.raises(sphstab.DomainError, lambda: sc.set_params(mass=-2.0), "set_params with a bad mass",
             has(K["SPHSTAB_EDOM"], "mass"))
    t.equal(sc.params, before, "a failed set_params leaves the scene unchanged")
    with sphstab.Scene(h=1.3) as s3:
        s3.set_params(dim=2, density="summation")
        t.equal((s3.dim, s3.order, s3.lattice), (2, 4, sphstab.Lattice.SQUARE),
                "a default lattice follows a change of dim (the changes apply to the parameters as given)")
    with sphstab.Scene(h=1.3, lattice="chain") as s3:
        t.raises(sphstab.InvalidError, lambda: s3.set_params(dim=2, density="summation"),
                 "an explicit chain does not follow dim", has(K["SPHSTAB_EINVAL"], "lattice"))
    t.raises(sphstab.DomainError, lambda: sc.set_material(float("inf"), 1.0), "set_material(inf)",
             has(K["SPHSTAB_EDOM"]))
    t.raises(sphstab.DomainError, lambda: sc.growth_rate([0.5, float("nan")]), "a NaN mode in a batch",
             has(K["SPHSTAB_EDOM"]))
    t.raises(sphstab.DomainError, lambda: sc.cell(float("inf")), "cell at theta = inf")
    t.raises(sphstab.DomainError, lambda: sc.material_from_stress(0.5, -1.0), "negative sound speed")
    t.raises(sphstab.DomainError, lambda: sphstab.Kernel.gaussian(0.5), "Gaussian cutoff below 1")
    t.raises(sphstab.DomainError, lambda: sphstab.Kernel.gaussian(float("nan")), "Gaussian cutoff NaN")
    t.raises(sphstab.DomainError, lambda: sphstab.kernel("cubic").odd_w2_sum(-1.0), "Sigma(-1)")
    t.raises(sphstab.DomainError, lambda: sphstab.kernel("cubic").eval(-1.0, 1.0), "W(-1)")
    sc2 = sphstab.Scene(h=1.3, dim=2, lattice="hexagonal", density="summation")
    t.raises(sphstab.NotSupportedError, lambda: sc2.s_roundoff(0.5), "a 1D-only call on a 2D scene",
             has(K["SPHSTAB_ENOTSUP"]))
    t.raises(sphstab.NotSupportedError, lambda: sc2.long_wave_speed(), "long_wave_speed in 2D")
    t.raises(ValueError, lambda: sc2.growth_rate([0.1, 0.2, 0.3]), "theta of the wrong width in 2D")
    # ENOCONV: no window of ln|a| is straight to 0.01 RMS (lib/sim/fit.c): ln a =
    # 0.05 i^2 has an RMS residual of 0.05 L^2 / sqrt(180) = 0.24 over every
    # window of the shortest allowed length L = 8.
    t.raises(sphstab.NoConvergenceError, lambda: sphstab.fit_growth(np.exp(0.05 * np.arange(40.0) ** 2), 0.1),
             "fit_growth of a series with no straight window", has(K["SPHSTAB_ENOCONV"]))
    t.raises(sphstab.DomainError, lambda: sphstab.fit_growth(np.zeros(20), 0.1), "fit_growth of zeros")
    t.raises(ValueError, lambda: sphstab.fit_recurrence(np.ones(10), 5, 20), "recurrence window beyond")
    # ENOMEM: a chain the address space cannot hold (api.md: n = SIZE_MAX / 16;
    # SIZE_MAX itself is a negative count converted, EINVAL).
    t.raises(sphstab.NoMemoryError, lambda: sphstab.Simulation(2 ** 60 - 1, "periodic"), "n = SIZE_MAX / 16",
             has(K["SPHSTAB_ENOMEM"]))
    t.raises(sphstab.InvalidError, lambda: sphstab.Simulation(2 ** 64 - 1, "periodic"), "n = SIZE_MAX",
             has(K["SPHSTAB_EINVAL"]))
    t.raises(sphstab.DomainError, lambda: sphstab.Simulation(3, "periodic", h=1.3), "a chain too short",
             has(K["SPHSTAB_EDOM"]))
    t.raises(ValueError, lambda: sphstab.Simulation(16, "sideways"), "an unknown boundary name")
    # The box too small names n and the size sphstab_sim_min_size gives (the
    # cubic at h/dx 1.3 needs 7 particles in 1D, 6 cells per side on the
    # square lattice: docs/api.md, "2D and 3D").
    t.raises(sphstab.DomainError, lambda: sphstab.Simulation(3, "periodic", h=1.3), "a chain too short: n, at least 7",
             lambda e: e.field == "n" and "at least 7" in str(e))
    t.raises(sphstab.DomainError, lambda: sphstab.Simulation(5, dim=2, density="summation", h=1.3),
             "a square box too small: n, at least 6", lambda e: e.field == "n" and "at least 6" in str(e))
    # EBLOWUP: the paper's unstable scene with an absurd step.
    with sphstab.Simulation(64, "periodic", h=1.3, dt=40.0) as sim:
        x = np.zeros(64)
        x[::2] = 1e-3
        sim.set_state(x)
        t.raises(sphstab.BlowupError, lambda: sim.step(100000), "a blow-up",
                 lambda e: e.status == K["SPHSTAB_EBLOWUP"] and 0 < e.done < 100000)
        steps = sim.steps
        xi, v = sim.get_state()
        t.check(np.all(np.isfinite(xi)) and np.all(np.isfinite(v)), "the last finite state is kept")
        sim.set_state(x)
        t.raises(sphstab.BlowupError, lambda: sim.record(100000, "displacement", 0), "a blow-up while recording",
                 lambda e: e.record is not None and e.record.size == e.done + 1 and e.done == steps)
    sc.close()
    sc.close()
    t.raises(ValueError, lambda: sc.criterion(), "a closed scene", lambda e: "closed" in str(e))
    t.equal(sphstab.strerror(0), c.sphstab_strerror(0).decode(), "strerror")


with Test("scenes against sphstab-map --report: searches, verdicts, one-mode values, material from stress") as t:
    cases = [
        (["--hdx", "1.3"], {}),
        (["--hdx", "1.7", "--kernel", "quartic", "--form", "symmetric", "--density", "continuity",
          "--alpha", "0.5", "--epsilon", "0.01", "--at-theta", "0.5,1", "--at-strain", "0.02"],
         dict(kernel="quartic", form="symmetric", density="continuity", alpha=0.5, epsilon=0.01)),
        (["--hdx", "2.21", "--kernel", "wendland-c4", "--density", "summation", "--at-theta", "0.3,0.77",
          "--at-strain", "-0.05"], dict(kernel="wendland-c4", density="summation")),
        (["--hdx", "1.45", "--stress", "0.013", "--sound-speed", "1.37", "--dt", "0.0731",
          "--form", "asymmetric", "--alpha", "0.2"], dict(form="asymmetric", alpha=0.2)),
    ]
    for args, kw in cases:
        r = report(*args)
        one = lambda k: num(r[k][0][0])
        kw = dict(kw, dx=1.0, h=one("h_over_dx"), mass=1.0, rho0=one("rho0"), bulk_modulus=one("bulk_modulus"),
                  dt=one("dt"))
        sc = sphstab.Scene(**kw)
        what = " ".join(args)
        t.equal(sc.density, one("rho"), "%s: density" % what)
        t.equal(sc.stress, one("stress"), "%s: stress" % what)
        t.equal(sc.sound_speed, one("sound_speed"), "%s: sound speed" % what)
        t.equal(sc.shells, int(one("shells")), "%s: shells" % what)
        t.equal(sc.criterion(), one("criterion"), "%s: criterion" % what)
        v, dt_max = sc.stability()
        t.equal(str(v), r["scene_verdict"][0][0], "%s: verdict" % what)
        t.equal(dt_max, one("dt_max"), "%s: dt_max" % what)
        t.equal(sc.dt_max(), one("dt_max"), "%s: dt_max()" % what)
        th, rate = sc.max_growth()
        t.equal((th, rate), (one("fastest_theta"), one("growth_rate")), "%s: fastest mode" % what)
        t.equal(sc.long_wave_speed(), one("long_wave_speed"), "%s: long-wave speed" % what)
        cell = sc.cell()
        t.equal(str(cell.verdict).replace("_", "-"), r["verdict"][0][0], "%s: the cell's verdict" % what)
        for i, mt in enumerate(r["mode_theta"]):
            theta = num(mt[0])
            rr, ss = sc.rs(theta)
            t.equal((rr, ss), (num(r["mode_r"][i][0]), num(r["mode_s"][i][0])), "%s: r, s at %g" % (what, theta))
            t.equal(sc.s_roundoff(theta), num(r["mode_s_roundoff"][i][0]), "%s: s round-off" % what)
            t.equal(sc.growth_factor(theta), num(r["mode_growth_factor"][i][0]), "%s: factor" % what)
            t.equal(sc.growth_rate(theta), num(r["mode_growth_rate"][i][0]), "%s: rate" % what)
            t.equal(sc.growth_semidiscrete(theta), num(r["mode_growth_semidiscrete"][i][0]), "%s: semidiscrete" % what)
            o = sc.order
            a = sc.amplification(theta)
            rows = np.array([[num(x) for x in r["mode_amplification_row_%d" % (j + 1)][i]] for j in range(o)])
            t.check(np.array_equal(a, rows), "%s: amplification at %g" % (what, theta))
            ev = sc.eigenvalues(theta)
            want = np.array([num(r["mode_eigenvalue_%d" % (j + 1)][i][0]) + 1j * num(r["mode_eigenvalue_%d" % (j + 1)][i][1])
                             for j in range(o)])
            t.check(np.array_equal(ev, want), "%s: eigenvalues at %g: %s vs %s" % (what, theta, ev, want))
            mc = sc.cell(theta)
            t.equal(mc.dt_max, num(r["mode_dt_max"][i][0]), "%s: the mode's dt_max" % what)
        if "--stress" in args:
            T = num(args[args.index("--stress") + 1])
            cs = num(args[args.index("--sound-speed") + 1])
            t.equal(sc.material_from_stress(T, cs), (one("rho0"), one("bulk_modulus")),
                    "%s: material_from_stress" % what)


with Test("batch calls through numpy = the per-mode calls to the last bit, 1D and 2D, any shape") as t:
    rng = np.random.default_rng(2385)
    sc1 = sphstab.Scene(kernel="quintic", h=2.37, alpha=0.4, epsilon=0.01, density="continuity")
    th = rng.uniform(0.0, math.pi, size=(7, 13))  # the 1D forms take [0, pi]
    x = c_double()
    rates = sc1.growth_rate(th)
    t.equal(rates.shape, th.shape, "the modes' shape is kept")
    for name in ("growth_rate", "growth_factor", "growth_semidiscrete"):
        got = getattr(sc1, name)(th)
        fn = getattr(c, "sphstab_" + name)
        want = np.empty(th.shape)
        for i in np.ndindex(th.shape):
            fn(sc1._h._ptr, th[i], byref(x))
            want[i] = x.value
        t.check(np.array_equal(got, want), "1D %s: batch = per mode" % name)
    r, s = sc1.rs(th)
    ev = sc1.eigenvalues(th)
    rr, ss = c_double(), c_double()
    re, im, n = np.empty(3), np.empty(3), c_size_t()
    ok_rs = ok_ev = True
    for i in np.ndindex(th.shape):
        c.sphstab_rs(sc1._h._ptr, th[i], byref(rr), byref(ss))
        ok_rs &= (r[i], s[i]) == (rr.value, ss.value)
        c.sphstab_eigenvalues(sc1._h._ptr, th[i], re, im, byref(n))
        ok_ev &= n.value == 3 and np.array_equal(ev[i], re + 1j * im)
    t.check(ok_rs, "1D rs: batch = per mode")
    t.check(ok_ev, "1D eigenvalues: batch = per mode (order 3)")
    amp, buf = sc1.amplification(th), np.empty(9)
    ok_a = amp.shape == th.shape + (3, 3)
    for i in np.ndindex(th.shape):
        c.sphstab_amplification(sc1._h._ptr, th[i], buf, byref(n))
        ok_a &= n.value == 3 and np.array_equal(amp[i].ravel(), buf)
    t.check(ok_a, "1D amplification: one batch call (sphstab_amplification_n) = per mode, shape (..., 3, 3)")
    t.equal(sc1.amplification(0.7).shape, (3, 3), "1D amplification of one mode: one matrix")
    # Strided input: a non-contiguous view is copied, the result the same.
    t.check(np.array_equal(sc1.growth_rate(th[:, ::3]), rates[:, ::3]), "a strided view of the modes")
    t.equal(sc1.growth_rate(np.empty(0)).shape, (0,), "no modes")
    # out=: written in place at its stride (a column of a map), or copied.
    grid = np.full((th.shape[1], 5), -1.0)
    got = sc1.growth_rate(th[2], out=grid[:, 3])
    t.check(got is not None and np.array_equal(grid[:, 3], rates[2]), "out= a strided column")
    t.check(np.all(grid[:, [0, 1, 2, 4]] == -1.0), "out= writes nothing else")
    o2 = np.empty(th.shape)
    sc1.growth_rate(th, out=o2)
    t.check(np.array_equal(o2, rates), "out= of the modes' shape")
    t.raises(ValueError, lambda: sc1.growth_rate(th, out=np.empty(3)), "out= of the wrong shape")
    t.raises(ValueError, lambda: sc1.growth_rate(th[0], out=np.empty(th.shape[1], dtype=np.float32)),
             "out= of the wrong dtype")
    t.check(isinstance(sc1.growth_rate(0.7), float), "one mode gives a float")
    # Stress states in one call.
    rho0 = np.linspace(0.95, 1.05, 11)
    kk = np.linspace(0.8, 1.3, 11)
    got = sc1.growth_rate_materials(2.1, rho0, kk)
    want = []
    p = sc1.params
    for a, b in zip(rho0, kk):
        with sphstab.Scene(p.replace(rho0=a, bulk_modulus=b)) as s2:
            want.append(s2.growth_rate(2.1))
    t.check(np.array_equal(got, np.array(want)), "growth_rate_materials = one scene per state")
    t.check(np.array_equal(sc1.growth_rate_materials(2.1, rho0),
                           [sc1.growth_rate_materials(2.1, a, sc1.params.bulk_modulus) for a in rho0]),
            "growth_rate_materials with K None = the scene's K")
    # 2D: modes of shape (..., 2).
    sc2 = sphstab.Scene(kernel="wendland-c2", dim=2, lattice="hexagonal", h=1.3, alpha=0.3, epsilon=0.01,
                        density="summation", form="symmetric", rho0=1.3)
    th2 = rng.uniform(-3.5, 3.5, size=(5, 4, 2))
    for name in ("growth_rate", "growth_semidiscrete", "growth_factor"):
        got = getattr(sc2, name)(th2)
        fn = getattr(c, "sphstab_%s_k" % name)
        want = np.empty(th2.shape[:-1])
        for i in np.ndindex(want.shape):
            fn(sc2._h._ptr, np.ascontiguousarray(th2[i]), byref(x))
            want[i] = x.value
        t.check(got.shape == want.shape and np.array_equal(got, want), "2D %s: batch = per mode" % name)
    r2, s2m = sc2.rs(th2)
    ev2 = sc2.eigenvalues(th2)
    t.equal((r2.shape, ev2.shape), ((5, 4, 2, 2), (5, 4, 4)), "2D shapes of R, S and the eigenvalues")
    rk, sk = np.empty(4), np.empty(4)
    re4, im4 = np.empty(4), np.empty(4)
    ok = True
    for i in np.ndindex(th2.shape[:-1]):
        m = np.ascontiguousarray(th2[i])
        c.sphstab_rs_k(sc2._h._ptr, m, rk, sk)
        c.sphstab_eigenvalues_k(sc2._h._ptr, m, re4, im4, byref(n))
        ok &= np.array_equal(r2[i].ravel(), rk) and np.array_equal(s2m[i].ravel(), sk)
        ok &= np.array_equal(ev2[i], re4 + 1j * im4)
    t.check(ok, "2D rs and eigenvalues: batch = per mode")
    amp2, buf = sc2.amplification(th2), np.empty(16)
    ok = amp2.shape == (5, 4, 4, 4)
    for i in np.ndindex(th2.shape[:-1]):
        c.sphstab_amplification_k(sc2._h._ptr, np.ascontiguousarray(th2[i]), buf, byref(n))
        ok &= n.value == 4 and np.array_equal(amp2[i].ravel(), buf)
    t.check(ok, "2D amplification: one batch call (sphstab_amplification_kn) = per mode, shape (..., 4, 4)")
    t.equal(sc2.amplification(th2[0, 0]).shape, (4, 4), "2D amplification of one mode (shape (2,)): one matrix")
    th, rate = sc2.max_growth()
    t.equal(th.shape, (2,), "2D fastest mode has two components")
    t.equal(sc2.growth_rate(th), rate, "2D growth at the fastest mode = its rate")


with Test("every buffer sized by the scene's order at the call: amplification, eigenvalues after set_params, dims") as t:
    # The order of each (dim, density, integrator, fluid or solid): n = 2 dim
    # (+ 1 with continuity, + 1, 3, 6 stress components for a solid), n for
    # the leapfrog and EPEC, n + dim for KDK, 2 n for PEC (analysis.h), up
    # to SPHSTAB_MAX_ORDER = 26 in 3D.  Each scene is
    # reached by set_params from a 1D leapfrog scene, so that a cached order
    # would be stale; the binding's matrix and eigenvalues must equal a C
    # call into a buffer of SPHSTAB_MAX_ORDER^2 doubles, to the bit.
    MAXO = _lib.CONSTANTS["SPHSTAB_MAX_ORDER"]
    lat = {1: "chain", 2: "hexagonal", 3: "fcc"}
    th_of = {1: 0.731, 2: np.array([0.731, -1.37]), 3: np.array([0.731, -1.37, 2.385])}
    seen = set()
    with sphstab.Scene(h=1.3) as sc:
        for dim in (1, 2, 3):
            for dens in ("summation", "continuity"):
                for integ, g in [(i, g) for i in ("leapfrog", "kdk", "pec", "epec") for g in (0.0, 0.5)]:
                    sc.set_params(dim=dim, lattice=lat[dim], density=dens, h=1.3, shear_modulus=0.0)
                    sc.set_params(integrator=integ, shear_modulus=g)  # the changes the order follows
                    n = 2 * dim + (dens == "continuity") + ({1: 1, 2: 3, 3: 6}[dim] if g else 0)
                    want_o = {"leapfrog": n, "kdk": n + dim, "pec": 2 * n, "epec": n}[integ]
                    what = "%dD %s %s G %g" % (dim, dens, integ, g)
                    ptr = sc._h._ptr
                    t.equal((sc.dim, sc.order, c.sphstab_scene_order(ptr)), (dim, want_o, want_o), "%s: dim, order" % what)
                    seen.add(want_o)
                    th = th_of[dim]
                    buf, nn = np.full(MAXO * MAXO, np.nan), c_size_t()
                    re, im = np.full(MAXO, np.nan), np.full(MAXO, np.nan)
                    if dim == 1:
                        c.sphstab_amplification(ptr, th, buf, byref(nn))
                        c.sphstab_eigenvalues(ptr, th, re, im, byref(nn))
                    else:
                        c.sphstab_amplification_k(ptr, th, buf, byref(nn))
                        c.sphstab_eigenvalues_k(ptr, th, re, im, byref(nn))
                    o = nn.value
                    a = sc.amplification(th)
                    t.check(a.shape == (o, o) and np.array_equal(a, buf[:o * o].reshape(o, o)),
                            "%s: amplification = the C matrix of order %d (got shape %s)" % (what, o, a.shape))
                    ev = sc.eigenvalues(th)
                    t.check(ev.shape == (o,) and np.array_equal(ev, re[:o] + 1j * im[:o]),
                            "%s: eigenvalues = C's %d (got shape %s)" % (what, o, ev.shape))
                    ev3 = sc.eigenvalues(np.stack([th] * 3))
                    t.check(ev3.shape == (3, o) and all(np.array_equal(e, ev) for e in ev3),
                            "%s: a batch of 3 modes, (3, order)" % what)
                    a2 = sc.amplification(np.stack([th] * 2))
                    t.equal(a2.shape, (2, o, o), "%s: two matrices" % what)
                    th_m, _ = sc.max_growth()
                    t.equal(np.shape(th_m), () if dim == 1 else (dim,), "%s: the fastest mode's components" % what)
                    t.equal(np.shape(sc.rs(th)[0]), () if dim == 1 else (dim, dim), "%s: R's shape" % what)
    t.check(max(seen) == MAXO, "the largest order reached is SPHSTAB_MAX_ORDER = %d (%s)" % (MAXO, sorted(seen)))
    # A whole Params to set_params, and back: the order follows too.
    with sphstab.Scene(h=1.3) as sc:
        sc.set_params(sphstab.Params(dim=3, lattice="bcc", density="continuity", integrator="pec", h=1.3))
        t.equal((sc.order, sc.amplification(th_of[3]).shape), (14, (14, 14)), "set_params(Params): order 14")
        sc.set_params(sphstab.Params(h=1.3))
        t.equal((sc.order, sc.eigenvalues(0.5).shape), (2, (2,)), "and back to the 1D leapfrog: order 2")
    # Threads: readers of the eigenvalues and matrices while a writer
    # switches the integrator (order 2 <-> 4): each result is that of one
    # of the two plans, of its own order (sized under the same hold).
    with sphstab.Scene(h=1.3, alpha=0.2) as sc:
        th = np.linspace(0.1, 3.0, 64)
        ref = {}
        for integ in ("leapfrog", "pec"):
            sc.set_params(integrator=integ)
            ref[sc.order] = (sc.eigenvalues(th), sc.amplification(th[:4]))
        bad, stop = [], threading.Event()

        def reader():
            while not stop.is_set():
                ev, a = sc.eigenvalues(th), sc.amplification(th[:4])
                r = ref.get(ev.shape[-1])
                if r is None or not np.array_equal(ev, r[0]) or a.shape[-1] not in ref:
                    bad.append(ev.shape)

        ts = [threading.Thread(target=reader) for _ in range(3)]
        for x in ts:
            x.start()
        for i in range(40):
            sc.set_params(integrator="pec" if i % 2 else "leapfrog")
        stop.set()
        for x in ts:
            x.join()
        t.equal(len(bad), 0, "readers during 40 changes of integrator: every result of one plan's order")


with Test("integer arguments: never wrapped modulo 2^64 or truncated; TypeError for a non-integer, DomainError naming it out of range") as t:
    K = _lib.CONSTANTS

    def names(field):
        return lambda e: (e.field == field and e.status == K["SPHSTAB_EDOM"] and isinstance(e, ValueError)
                          and field in str(e))
    sc = sphstab.Scene(h=1.3)
    sim = sphstab.Simulation(64, "periodic", h=1.3)
    cub = sphstab.kernel("cubic")
    # (what, call of one integer argument, its name, a valid value, the
    # smallest and largest value the argument takes)
    SIZE_MAX = 2 ** 64 - 1
    calls = [
        ("Simulation(n)", lambda v: sphstab.Simulation(v, "periodic", h=1.3), "n", 16, 0, SIZE_MAX),
        ("sim.step(nsteps)", lambda v: sim.step(v), "nsteps", 1, 0, SIZE_MAX),
        ("sim.record(nsteps)", lambda v: sim.record(v, "displacement", 0), "nsteps", 2, 0, SIZE_MAX - 1),
        ("sim.record(index)", lambda v: sim.record(2, "displacement", v), "index", 3, 0, SIZE_MAX),
        ("sim.add_mode(k)", lambda v: sim.add_mode(v, 1e-9), "k", 3, 0, SIZE_MAX),
        ("sim.kick(i)", lambda v: sim.kick(v, 1e-9), "i", 3, 0, SIZE_MAX),
        ("sim.mode_amplitude(k)", lambda v: sim.mode_amplitude(v), "k", 3, 0, SIZE_MAX),
        ("sim.set_eigenmode(k)", lambda v: sim.set_eigenmode(sc, v, 1e-10), "k", 32, 0, SIZE_MAX),
        ("sc.set_threads(threads)", lambda v: sc.set_threads(v), "threads", 1, 0, 2 ** 31 - 1),
        ("sc.cell(what)", lambda v: sc.cell(None, v), "what", sphstab.CELL_ALL, 0, 2 ** 32 - 1),
        ("cell_cost(what)", lambda v: sphstab.cell_cost(what=v), "what", sphstab.CELL_ALL, 0, 2 ** 32 - 1),
        ("kernel.eval(dim)", lambda v: cub.eval(0.5, 1.0, v), "dim", 2, 1, 3),
        ("kernel.h_from_dehnen_aly(dim)", lambda v: cub.h_from_dehnen_aly(1.0, v), "dim", 2, 1, 3),
        ("fit_recurrence(first)", lambda v: sphstab.fit_recurrence(np.cos(0.3 * np.arange(20.0)), v), "first", 2, 0, 19),
        ("fit_recurrence(last)", lambda v: sphstab.fit_recurrence(np.cos(0.3 * np.arange(20.0)), 0, v), "last", 12, 0, 19),
        ("strerror(status)", lambda v: sphstab.strerror(v), "status", 2, -2 ** 31, 2 ** 31 - 1),
    ]
    for what, call, name, good, lo, hi in calls:
        call(good)
        call(np.int64(good))  # numpy integers are integers
        for bad in (good + 0.9, float(good), "3", None, True, np.float64(good), 1j * good):
            if bad is None and name == "last":
                continue  # fit_recurrence's last=None: the end of the series
            t.raises(TypeError, lambda: call(bad), "%s = %r: a TypeError" % (what, bad), lambda e: name in str(e))
        for bad in (lo - 1, lo - 2 ** 64, hi + 1, hi + 2 ** 64, 2 ** 200, -2 ** 200):
            t.raises(sphstab.DomainError, lambda: call(bad), "%s = %r: out of range" % (what, bad), names(name))
    # Before: Simulation(-1) said out of memory, strerror(2^32) gave
    # success's sentence, eval in dim 2^32 + 2 the 2D values, kick(2.9)
    # kicked particle 2 and step(-1) ran 2^64 - 1 steps.
    sim.set_state()
    sim.kick(2, 1e-6)
    v = sim.get_state()[1]
    t.check(v[2] == 1e-6 and np.count_nonzero(v) == 1, "kick(2) kicks particle 2 only")
    t.raises(TypeError, lambda: sim.kick(2.9, 1e-6), "kick(2.9) is refused, not particle 2")
    t.check(np.array_equal(sim.get_state()[1], v), "and changed nothing")
    with sphstab.Simulation(64, "periodic", h=1.3, dt=40.0) as bl:  # blows up within a few steps
        x = np.zeros(64)
        x[::2] = 1e-3
        bl.set_state(x)
        t.raises(sphstab.DomainError, lambda: bl.step(-1), "step(-1): refused, not 2^64 - 1 steps", names("nsteps"))
        t.equal(bl.steps, 0, "no step taken")
        t.raises(sphstab.DomainError, lambda: bl.record(-1), "record(-1): refused, not nsteps + 1 = 0 values written",
                 names("nsteps"))
        t.equal(bl.steps, 0, "no step taken")
    # A record whose nsteps + 1 values cannot be allocated: NoMemoryError
    # before any step (numpy's own MemoryError or ValueError translated).
    t.raises(sphstab.NoMemoryError, lambda: sim.record(SIZE_MAX - 1), "record(2^64 - 2): no memory for its values")
    t.raises(sphstab.NoMemoryError, lambda: sim.record(2 ** 60), "record(2^60): no memory for its values")
    sim.close()
    sc.close()


with Test("integer fields and enum values: a value beyond a C int is refused naming it, not taken modulo 2^32") as t:
    K = _lib.CONSTANTS
    W = 2 ** 32  # what ctypes used to drop: dim = W + 2 was a 2D scene

    def names(field):
        return lambda e: e.status == K["SPHSTAB_EINVAL"] and e.field == field and field in str(e)
    for field, good in (("dim", 2), ("as_frozen", 1), ("form", 2), ("density", 1), ("lattice", 2), ("eos", 1),
                        ("integrator", 2)):
        for bad in (W + good, -W + good, 2 ** 31, -2 ** 31 - 1, 2 ** 100):
            t.raises(sphstab.InvalidError, lambda: sphstab.Params(**{field: bad}), "Params(%s=%d)" % (field, bad),
                     names(field))
            t.raises(sphstab.InvalidError, lambda: sphstab.Scene(**{field: bad}), "Scene(%s=%d)" % (field, bad),
                     names(field))
        extra = {"as_epsilon": 0.3} if field == "as_frozen" else {}  # as_frozen applies only with it
        t.equal(int(getattr(sphstab.Params(**{field: np.int32(good)}, **extra), field)), good,
                "%s = a numpy int" % field)
    t.raises(TypeError, lambda: sphstab.Params(dim=True), "dim = True: a bool is not a dimension")
    t.raises(TypeError, lambda: sphstab.Params(dim=2.0), "dim = 2.0: a float, even integral")
    t.equal(sphstab.Params(as_frozen=True, as_epsilon=0.3).as_frozen, 1, "as_frozen, a flag, takes a bool")
    with sphstab.Scene(h=1.3) as sc:
        before = sc.params
        t.raises(sphstab.InvalidError, lambda: sc.set_params(dim=W + 2, density="summation"), "set_params(dim=2^32 + 2)",
                 names("dim"))
        t.equal((sc.params, sc.dim), (before, 1), "the scene unchanged (not 2D)")
    with sphstab.Simulation(16, "periodic", h=1.3) as sim:
        for what, call, field in (
                ("Simulation(boundary=2^32 + 1)", lambda: sphstab.Simulation(16, W + 1, h=1.3), "boundary"),
                ("get_field(2^32)", lambda: sim.get_field(W), "field"),
                ("set_field(2^32 + 1)", lambda: sim.set_field(W + 1, np.zeros(16)), "field"),
                ("set_viscosity(2^32 + 1)", lambda: sim.set_viscosity(W + 1), "viscosity"),
                ("record(what=2^32 + 1)", lambda: sim.record(2, W + 1), "record"),
                ("add_mode(field=2^32 + 1)", lambda: sim.add_mode(1, 1e-9, field=W + 1), "field"),
                ("stable_intervals(axis=2^32 + 4)", lambda: sphstab.stable_intervals(W + 4, 0.01, 1.0), "axis")):
            t.raises(sphstab.InvalidError, call, what, names(field))
        t.equal(sim.steps, 0, "no step was taken by a refused record")
    # A plain int inside the C range is still the library's to judge.
    t.raises(sphstab.InvalidError, lambda: sphstab.Scene(form=99), "form = 99: the library's EINVAL",
             lambda e: e.field == "form" and "sphstab_form" in e.reason)


with Test("integer arrays: the wave numbers of add_wave, wave_amplitude and set_eigenmode_k are integers, not rounded") as t:
    K = _lib.CONSTANTS
    with sphstab.Simulation(8, "periodic", dim=2, lattice="square", h=1.3, density="summation") as s2, \
            sphstab.Scene(dim=2, lattice="square", h=1.3, density="summation") as sc2:
        s2.add_wave([1, 2], 1e-4, e=[0.6, 0.8])
        ref = s2.get_state()[0]
        for ok in ((1, 2), np.array([1, 2], dtype=np.int8), np.array([1, 2], dtype=np.uint64), [np.int64(1), 2]):
            s2.set_state()
            s2.add_wave(ok, 1e-4, e=[0.6, 0.8])
            t.check(np.array_equal(s2.get_state()[0], ref), "nwave = %r is (1, 2)" % (ok,))
        calls = (("add_wave", lambda w: s2.add_wave(w, 1e-4, e=[0.6, 0.8])),
                 ("wave_amplitude", lambda w: s2.wave_amplitude(w, e=[0.6, 0.8])),
                 ("set_eigenmode_k", lambda w: s2.set_eigenmode_k(sc2, w, 1e-10)))
        for name, call in calls:
            s2.set_state()
            for bad in ([1.5, 0.7], np.array([1.0, 2.0]), [True, 1], np.array([True, False]), ["1", 2], [None, 1],
                        [1j, 2]):
                t.raises(TypeError, lambda: call(bad), "%s(nwave=%r): a TypeError" % (name, bad),
                         lambda e: "nwave" in str(e))
            for bad in ([2 ** 63, 0], [0, -2 ** 63 - 1], [2 ** 64 + 1, 1]):
                t.raises(sphstab.DomainError, lambda: call(bad), "%s(nwave=%r): out of a long" % (name, bad),
                         lambda e: e.status == K["SPHSTAB_EDOM"] and e.field.startswith("nwave["))
            for bad in ([1], [1, 2, 3], [[1, 2], [3, 4]]):
                t.raises(ValueError, lambda: call(bad), "%s(nwave=%r): not 2 components" % (name, bad))
            t.check(not s2.get_state()[0].any(), "%s: nothing changed by the refusals" % name)
        # The extremes of a long are wave numbers the library reduces exactly.
        s2.add_wave([2 ** 63 - 1, -2 ** 63], 1e-4, e=[0.6, 0.8])
        t.check(np.all(np.isfinite(s2.get_state()[0])), "nwave = (LONG_MAX, LONG_MIN) is accepted")


def unaligned(a):
    """A copy of the float64 array a at an address that is not a multiple
    of 8 (a view into a byte buffer at offset 1): C must never be handed it."""
    a = np.asarray(a, dtype=np.float64)
    buf = bytearray(a.nbytes + 1)
    u = np.frombuffer(buf, dtype=np.float64, offset=1, count=a.size).reshape(a.shape)
    u[...] = a
    assert not u.flags.aligned and u.flags.c_contiguous and u.flags.writeable
    return u


with Test("arrays to C aligned and real, out= checked alike by every method; a Scene where a Scene is wanted") as t:
    # An unaligned array is copied before C reads it (C's doubles must be
    # aligned: UBSan reports "load of misaligned address" otherwise), and
    # an unaligned out= is written through a copy; the results equal
    # those of aligned arrays to the bit.
    sc1 = sphstab.Scene(h=1.3, alpha=0.2)
    sc2 = sphstab.Scene(dim=2, lattice="hexagonal", h=1.3, density="summation", integrator="kdk")
    th1 = np.linspace(0.1, 3.0, 37)
    th2 = np.random.default_rng(5).uniform(-3.0, 3.0, (9, 2))
    for sc, th in ((sc1, th1), (sc2, th2)):
        u = unaligned(th)
        d = sc.dim
        for name in ("growth_rate", "growth_semidiscrete", "growth_factor", "eigenvalues", "amplification"):
            t.check(np.array_equal(getattr(sc, name)(u), getattr(sc, name)(th)), "%dD %s of unaligned modes" % (d, name))
        t.check(all(np.array_equal(a, b) for a, b in zip(sc.rs(u), sc.rs(th))), "%dD rs of unaligned modes" % d)
        one = unaligned(th[1])
        t.equal(sc.cell(one).rate, sc.cell(th[1]).rate, "%dD cell at an unaligned mode" % d)
        rho = unaligned(np.linspace(0.9, 1.1, 7))
        t.check(np.array_equal(sc.growth_rate_materials(one, rho), sc.growth_rate_materials(th[1], rho.copy())),
                "%dD growth_rate_materials of unaligned inputs" % d)
        for name in ("growth_rate", "growth_semidiscrete", "growth_factor"):
            want = getattr(sc, name)(th)
            o = unaligned(np.full(want.shape, -1.0))
            t.check(getattr(sc, name)(th, out=o) is o and np.array_equal(o, want), "%dD %s into an unaligned out=" % (d, name))
            # out= checked the same way by each: the kind, dtype, shape and writability.
            shape = want.shape
            t.raises(TypeError, lambda: getattr(sc, name)(th, out=list(want)), "%dD %s: out= a list" % (d, name))
            t.raises(TypeError, lambda: getattr(sc, name)(th, out=np.matrix(want)), "%dD %s: out= a matrix" % (d, name))
            t.raises(ValueError, lambda: getattr(sc, name)(th, out=np.empty(shape, np.float32)), "%dD %s: out= float32" % (d, name))
            t.raises(ValueError, lambda: getattr(sc, name)(th, out=np.empty(shape, ">f8")), "%dD %s: out= big-endian" % (d, name))
            t.raises(ValueError, lambda: getattr(sc, name)(th, out=np.empty(shape + (1,))), "%dD %s: out= (..., 1)" % (d, name))
            t.raises(ValueError, lambda: getattr(sc, name)(th, out=np.empty(shape[:-1] + (shape[-1] + 1,))),
                     "%dD %s: out= one too long" % (d, name))
            ro = np.empty(shape)
            ro.flags.writeable = False
            t.raises(ValueError, lambda: getattr(sc, name)(th, out=ro), "%dD %s: out= read-only" % (d, name))
        # Complex modes: a TypeError, not their real part with a warning.
        t.raises(TypeError, lambda: sc.growth_rate(th + 0.5j), "%dD complex theta" % d)
    # out= the modes themselves: the modes are copied first (C must not read what it writes).
    th = np.random.default_rng(6).uniform(0.0, 3.0, 40)
    want = sc1.growth_rate(th)
    t.check(np.array_equal(sc1.growth_rate(th, out=th), want), "growth_rate(th, out=th)")
    # The integrator's arrays.
    with sphstab.Simulation(32, "periodic", h=1.3, density="continuity") as sim:
        x = np.random.default_rng(7).uniform(-1e-3, 1e-3, 32)
        sim.set_state(unaligned(x), unaligned(x * 0.5))
        xi, v = sim.get_state()
        t.check(np.array_equal(xi, x) and np.array_equal(v, 0.5 * x), "set_state of unaligned arrays")
        rho = sim.density() * (1 + 1e-4)
        sim.set_density(unaligned(rho))
        t.check(np.array_equal(sim.density(), rho), "set_density of an unaligned array")
        sim.set_field("velocity", unaligned(v * 3))
        t.check(np.array_equal(sim.get_field("velocity"), v * 3), "set_field of an unaligned array")
        t.raises(TypeError, lambda: sim.set_state(x + 1j), "a complex state")
        for bad in (None, "scene", sc2, 3):
            if bad is not None and bad is sc2:
                continue  # a 2D scene is a Scene: the library judges it
            t.raises(TypeError, lambda: sim.set_eigenmode(bad, 1, 1e-10), "set_eigenmode(scene=%r)" % (bad,))
    with sphstab.Simulation(8, "periodic", dim=2, lattice="square", h=1.3, density="summation") as s2:
        s2.add_wave([1, 0], 1e-4, e=unaligned([0.6, 0.8]))
        cw, _ = s2.wave_amplitude([1, 0], e=unaligned([0.6, 0.8]))
        t.close(cw, 1e-4, 1e-12, "add_wave and wave_amplitude with an unaligned e")
        t.raises(TypeError, lambda: s2.set_eigenmode_k("scene", [1, 0], 1e-10), "set_eigenmode_k(scene='scene')")
    a = 3.7e-10 * np.exp(0.0123 * np.arange(200))
    t.equal(sphstab.fit_growth(unaligned(a), 0.1).rate, sphstab.fit_growth(a, 0.1).rate, "fit_growth of an unaligned series")
    ra = [1.0, 0.7]
    for i in range(30):
        ra.append(1.7 * ra[-1] - 0.9 * ra[-2])
    t.equal(sphstab.fit_recurrence(unaligned(ra)), sphstab.fit_recurrence(ra), "fit_recurrence of an unaligned series")
    hdx = np.array([1.2, 1.5])
    t.check(np.array_equal(sphstab.growth_map(hdx, unaligned(th1)), sphstab.growth_map(hdx, th1)),
            "growth_map of unaligned modes")
    sc1.close()
    sc2.close()


with Test("found by python/tests/fuzz_api.py --seed 7: cell_cost's mode of the wrong length is refused (it read beyond it)") as t:
    for dim in (1, 2, 3):
        for bad in ([], np.zeros(dim + 1), np.zeros((dim, 2))):
            t.raises(ValueError, lambda: sphstab.cell_cost(dim=dim, theta=bad),
                     "%dD cell_cost(theta of %d values)" % (dim, np.size(bad)), lambda e: "components" in str(e))
        plan, cell = sphstab.cell_cost(dim=dim, theta=np.full(dim, 0.5))
        t.check(plan > 0 and cell > 0, "%dD cell_cost with a mode of %d components answers" % (dim, dim))


with Test("a Python kernel function's exception is re-raised as itself by every call that evaluated the kernel") as t:
    class Probe(Exception):
        pass

    class Stop(BaseException):  # not an Exception: re-raised all the same
        pass

    state = {"armed": None, "calls": 0}

    def f(q):  # the cubic spline, C_1 = 2/3; raises what state["armed"] holds
        state["calls"] += 1
        if state["armed"] is not None:
            raise state["armed"]
        return 0.25 * (2 - q) ** 3 - (1 - q) ** 3 if q < 1 else 0.25 * (2 - q) ** 3

    for exc in (Probe("at allocation"), Stop("at allocation")):
        state["armed"] = exc
        try:
            sphstab.Kernel.from_function("probe", 2.0, f)
            got = None
        except BaseException as e:
            got = e
        t.check(got is exc, "from_function: %r raised as itself, got %r" % (exc, got))
    state["armed"] = None
    k = sphstab.Kernel.from_function("py-cubic", 2.0, f)
    th = np.linspace(0.1, 3.0, 20)
    sc = sphstab.Scene(kernel=k, h=1.3)
    sc2 = sphstab.Scene(kernel=k, h=1.3, dim=2, density="summation")
    sc2.set_threads(4)  # its plan's sums in the library's threads
    sim = sphstab.Simulation(32, "periodic", kernel=k, h=1.3, integrator="kdk", density="continuity")
    sc_e = sphstab.Scene(kernel=k, h=1.3)
    sim_lf = sphstab.Simulation(32, "periodic", sc_e.params)  # sc_e's scheme, for set_eigenmode
    x = np.random.default_rng(9).uniform(-1e-4, 1e-4, 32)
    calls = [
        ("Scene()", lambda: sphstab.Scene(kernel=k, h=1.31)),
        ("Scene.set_params(h)", lambda: sc.set_params(h=1.45)),
        ("2D Scene.set_params(h) with 4 threads", lambda: sc2.set_params(h=1.45)),
        ("Scene.set_material", lambda: sc.set_material(1.02, 1.1)),
        ("Params.check", lambda: sphstab.Params(kernel=k, h=1.3).check()),
        ("Kernel.eval", lambda: k.eval(0.5, 1.0)),
        ("Kernel.odd_w2_sum", lambda: k.odd_w2_sum(1.3)),
        ("Kernel.h_from_dehnen_aly", lambda: k.h_from_dehnen_aly(1.0, 2)),
        ("Kernel.h_from_support_radius", lambda: k.h_from_support_radius(2.0)),
        ("Kernel.h_over_dx_limit", lambda: k.h_over_dx_limit()),
        ("h_over_dx_limit(k)", lambda: sphstab.h_over_dx_limit(k)),
        ("cell_cost", lambda: sphstab.cell_cost(kernel=k, h=1.3)),
        ("stable_intervals", lambda: sphstab.stable_intervals("h_over_dx", 1.2, 1.4, kernel=k)),
        ("growth_map", lambda: sphstab.growth_map([1.3, 1.4], th, kernel=k)),
        ("strain_map", lambda: sphstab.strain_map([1.3], [0.0], kernel=k)),
        ("Simulation()", lambda: sphstab.Simulation(32, "periodic", kernel=k, h=1.3)),
        ("sim.set_state", lambda: sim.set_state(x)),
        ("sim.step", lambda: sim.step(2)),
        ("sim.record", lambda: sim.record(2, "displacement", 3)),
        ("sim.density", lambda: sim.density()),
        ("sim.restart", lambda: sim.restart()),
        ("sim.synchronous_velocity", lambda: sim.synchronous_velocity()),
        ("sim.set_eigenmode", lambda: sim_lf.set_eigenmode(sc_e, 16, 1e-10)),
    ] + [("Scene.%s" % n, (lambda n=n: getattr(sc, n)(th))) for n in
         ("growth_rate", "growth_factor", "growth_semidiscrete", "eigenvalues", "amplification", "rs")] + [
        ("Scene.stability", lambda: sc.stability()), ("Scene.max_growth", lambda: sc.max_growth()),
        ("Scene.criterion", lambda: sc.criterion()), ("Scene.cell", lambda: sc.cell()),
        ("2D Scene.stability", lambda: sc2.stability()), ("sim.get_state", lambda: sim.get_state())]
    evaluated = 0
    for what, call in calls:
        exc = Probe(what)
        before = sc.params
        state["armed"], state["calls"] = exc, 0
        try:
            call()
            got = None
        except BaseException as e:
            got = e
        state["armed"] = None
        if state["calls"]:
            evaluated += 1
            t.check(got is exc, "%s called f %d times: raises its exception itself, got %r"
                    % (what, state["calls"], got))
            t.equal(sc.params, before, "%s: the scene's parameters as they were" % what)
        else:
            t.check(got is None, "%s did not call f and succeeds: got %r" % (what, got))
    # The plans, the kernel's own functions, the simulation's steps and
    # force passes call f (15 of these calls in this version): the test
    # is not vacuous.
    t.check(evaluated >= 15, "%d of the calls evaluated the kernel" % evaluated)
    # One exception in a whole plan: the library, which sees one NaN among
    # thousands of values, may accept the plan; set_params then returns
    # the scene to its previous plan (transactional, as for a refusal).
    once = {"at": -1, "n": 0}

    def g(q):
        once["n"] += 1
        if once["n"] == once["at"]:
            raise Probe("call %d" % once["n"])
        return f(q)
    kg = sphstab.Kernel.from_function("py-cubic-once", 2.0, g)
    for dim in (1, 2):
        with sphstab.Scene(kernel=kg, h=1.3, dim=dim, density="summation") as s1:
            th1 = th if dim == 1 else np.stack([th, th[::-1]], axis=-1)
            ref, before = s1.growth_rate(th1), s1.params
            once["n"] = 0
            s1.set_params(h=1.45)
            total = once["n"]
            s1.set_params(h=1.3)
            for at in (1, 2, total // 3, total // 2, total - 1, total):
                once["n"], once["at"] = 0, at
                t.raises(Probe, lambda: s1.set_params(h=1.45), "%dD: f raising at its call %d of %d" % (dim, at, total),
                         lambda e: str(e) == "call %d" % at)
                once["at"] = -1
                t.equal(s1.params, before, "%dD: after the exception at call %d the parameters as they were" % (dim, at))
                t.check(np.array_equal(s1.growth_rate(th1), ref), "%dD: and the plan as it was (at %d)" % (dim, at))
    # Afterwards nothing is left over: the same calls, unarmed, succeed,
    # and the scene refused above computes as a fresh one.
    for what, call in calls[:3]:
        call()
    sc.set_params(h=1.3)
    with sphstab.Scene(sc.params) as fresh:
        t.check(np.array_equal(sc.growth_rate(th), fresh.growth_rate(th)), "the scene after the refusals = a fresh one")
    sim.close()
    sim_lf.close()
    sc_e.close()
    sc.close()
    sc2.close()


with Test("found by python/tests/fuzz_api.py: complex values refused by every call that takes reals; no warning from a broadcast") as t:
    import warnings
    cub = sphstab.kernel("cubic")
    z = np.array([1.3 + 0.5j])
    with sphstab.Scene(h=1.3) as sc:
        for what, call in (("Kernel.eval(u)", lambda: cub.eval(z * 0.3, 1.0)), ("Kernel.eval(h)", lambda: cub.eval(0.3, z)),
                           ("odd_w2_sum", lambda: cub.odd_w2_sum(z)), ("h_from_support_radius", lambda: cub.h_from_support_radius(z)),
                           ("material_from_stress", lambda: sc.material_from_stress(z * 0.01, 1.0)),
                           ("strain_map(hdx)", lambda: sphstab.strain_map(z, [0.0])),
                           ("strain_map(strain)", lambda: sphstab.strain_map([1.3], z * 0.01)),
                           ("growth_map(hdx)", lambda: sphstab.growth_map(z, [0.5, 1.0]))):
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # a ComplexWarning (the imaginary part dropped) fails
                t.raises(TypeError, call, "%s of a complex value: a TypeError" % what)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            got = sc.growth_rate_materials(1.1, np.linspace(0.9, 1.1, 3), np.ones((2, 3)))
        t.equal(got.shape, (2, 3), "growth_rate_materials of broadcast shapes (3,) and (2, 3), without a warning")
        t.check(np.array_equal(got[0], got[1]) and np.array_equal(got[0], sc.growth_rate_materials(1.1, np.linspace(0.9, 1.1, 3), 1.0)),
                "and the values of the unbroadcast call")


with Test("remedies, EOS and integrators through keywords; stable_intervals = the verdicts it brackets") as t:
    # Artificial stress in tension (cubic, symmetric form, h = 1.5 dx, 5% stretch).
    base = dict(form="symmetric", density="summation", h=1.5, dt=1e-3, as_n=4.0)
    with sphstab.Scene(**base) as s0:
        rho = s0.density
    for eps in (0.0, 0.3):
        with sphstab.Scene(rho0=rho * 1.05, as_epsilon=eps, **base) as sc:
            v, dtm = sc.stability()
            t.equal(int(v), 2 if eps == 0.0 else 0,
                    "5%% tension, as_epsilon %g: the verdict is %s" % (eps, "unstable" if eps == 0 else "stable"))
    # Tait: the stress and sound speed are the EOS's at the uniform density.
    # 1e-13: the library's expm1/log1p form is good to a few eps times gamma;
    # x**7 - 1 here loses about eps / 0.07 to cancellation (x - 1 is 0.01).
    with sphstab.Scene(eos="tait", gamma=7.0, background_pressure=0.05, rho0=rho * 1.01, **base) as sc:
        x = sc.density / (rho * 1.01)
        t.close(sc.stress, -(1.0 / 7.0) * (x ** 7 - 1.0) - 0.05, 1e-13, "Tait stress = -(K/gamma)(x^gamma - 1) - P_b")
        t.close(sc.sound_speed, math.sqrt(x ** 7 / sc.density), 1e-13, "Tait c^2 = K x^gamma / rho")
    # The dt axis: [lo, min(hi, dt_max)] (the stable steps are [0, dt_max]),
    # the end moved down by a few ulps where the scene at that dt finds a
    # lower dt_max (docs/api.md: dt_max moves by about 1e-16 relative with
    # the dt it is computed at; 1e-14 is the C test's bound), and good.
    with sphstab.Scene(h=1.3) as s0:
        comp = dict(h=1.3, alpha=0.5, rho0=0.99 * s0.density)  # 1% compression
    for integ in ("leapfrog", "kdk", "pec"):
        with sphstab.Scene(integrator=integ, **comp) as sc:
            v, dtm = sc.stability()
        t.check(dtm > 0.01, "1%% compression, %s: dt_max %.6g > 0.01" % (integ, dtm))
        got = sphstab.stable_intervals("dt", 0.01, 10.0, integrator=integ, **comp)
        end = got[0][1] if len(got) == 1 else float("nan")
        t.check(len(got) == 1 and got[0][0] == 0.01 and dtm * (1 - 1e-14) <= end <= dtm,
                "dt axis, %s: [(0.01, dt_max)] with dt_max = %r: got %r" % (integ, dtm, got))
        with sphstab.Scene(integrator=integ, dt=end, **comp) as sc:
            v, dte = sc.stability()
        t.check(end <= dte, "dt axis, %s: the end %r is stable at its own dt (dt_max %r)" % (integ, end, dte))
    # Along as_epsilon every reported end is a good point and just outside it is not.
    p = dict(base, rho0=rho * 1.05)
    got = sphstab.stable_intervals(sphstab.Axis.AS_EPSILON, 0.0, 1.0, **p)
    t.check(len(got) >= 1, "as_epsilon axis at 5%% tension: %d interval(s) %s" % (len(got), got))
    for a, b in got:
        for x, want in ((a, 0), (b, 0)):
            with sphstab.Scene(as_epsilon=x, **p) as sc:
                t.check(int(sc.stability()[0]) != 2, "as_epsilon %.10g (an end) is not unstable" % x)
        if a > 1e-6:
            with sphstab.Scene(as_epsilon=a - 1e-6, **p) as sc:
                t.check(int(sc.stability()[0]) == 2 or sc.stability()[1] < p["dt"],
                        "as_epsilon %.10g (below the lower end) fails" % (a - 1e-6))

with Test("the integrator: state arrays, a simulated eigenmode grows at the predicted rate (1e-6)") as t:
    # tests/test_sim.c's scene, cubic h/dx 1.3, strain -0.05, symmetric form,
    # summation density; 1e-6 is test_sim.c's tolerance for the measured rate
    # of a 1e-10 dx eigenmode start (its round-off floor is a few 1e-9).
    dx, m, K = 0.731, 1.37, 2.385
    base = dict(kernel="cubic", dx=dx, h=1.3 * dx, mass=m, bulk_modulus=K, form="symmetric", density="summation",
                rho0=m / dx, dt=0.3 * dx / math.sqrt(K / (m / dx)))
    with sphstab.Scene(**base) as s0:
        base["rho0"] = s0.density * (1.0 + 0.05)
    n = 512
    sc = sphstab.Scene(**base)
    sim = sphstab.Simulation(n, "periodic", sc.params)
    th, rate = sc.max_growth()
    k = int(math.floor(th / (2 * math.pi) * n + 0.5))
    thk = math.pi if 2 * k == n else 2 * math.pi * k / n
    want = sc.growth_rate(thk)
    nsteps = int(math.log(1e4) / (want * base["dt"])) + 1
    sim.set_eigenmode(sc, k, 1e-10 * dx)
    a = sim.record(nsteps, "mode_position", k)
    fit = sphstab.fit_growth(a, base["dt"])
    t.close(fit.rate, want, 1e-6, "measured rate at k = %d (theta %.4f), %d steps" % (k, thk, nsteps))
    t.equal((fit.first, fit.last), (0, nsteps), "the fit's window is the whole run")
    t.equal(sim.steps, nsteps, "steps")
    t.close(sim.time, nsteps * base["dt"], 1e-12, "time")
    x = np.random.default_rng(7).uniform(-1e-3, 1e-3, n) * dx
    v = np.random.default_rng(8).uniform(-1e-3, 1e-3, n)
    sim.set_state(x, v)
    xi, vv = sim.get_state()
    t.check(np.array_equal(xi, x) and np.array_equal(vv, v), "set_state / get_state round trip")
    t.equal(sim.steps, 0, "set_state resets the steps")
    t.close(sim.momentum(), m * v.sum(), 1e-12, "momentum = m sum v")
    t.check(np.array_equal(sim.sites(), dx * np.arange(n)), "sites i dx")
    t.close(sim.box()[0], n * dx, 1e-15, "box n dx")
    t.equal(sim.density().shape, (n,), "density per particle")
    sim.step(3)
    t.equal(sim.steps, 3, "three steps")
    t.raises(ValueError, lambda: sim.set_state(np.zeros(n + 1)), "a state of the wrong length")
    t.raises(sphstab.NotSupportedError, lambda: sim.set_density(np.ones(n)), "set_density without continuity")
    sim.close()
    with sphstab.Simulation(64, "fixed_ends", h=1.3) as fe:
        held = fe.held()
        t.equal((int(held.sum()), bool(held[2]), bool(held[3]), bool(held[60]), bool(held[61])),
                (6, True, False, False, True),
                "fixed ends hold the particles within one support of each end (i dx < 2.6 dx: 3 at each)")
    # 2D: a plane wave in, its amplitude out (sim.h: c = A cos p, s = -A sin p).
    with sphstab.Simulation(8, "periodic", dim=2, lattice="hexagonal", h=1.3, density="summation") as s2:
        t.equal((s2.size, s2.dim), (8 * 8 * 2, 2), "hexagonal box of 8 cells per side: 128 particles")
        s2.add_wave([1, 2], 1e-4, e=[0.6, 0.8], phase=0.3)
        cw, sw = s2.wave_amplitude([1, 2], e=[0.6, 0.8])
        t.close(cw, 1e-4 * math.cos(0.3), 1e-12, "wave amplitude c")
        t.close(sw, -1e-4 * math.sin(0.3), 1e-12, "wave amplitude s")
        t.equal(s2.get_state()[0].shape, (128, 2), "2D state is count x dim")
        t.equal(s2.sites().shape, (128, 2), "2D sites are count x dim")
        t.equal(s2.momentum().shape, (2,), "2D momentum has two components")


with Test("the integrator's fields: KDK's acceleration and PEC's half state against the C steps") as t:
    # A chain with viscosity (so that KDK's stored acceleration enters the
    # step) from a random state.  KDK's a^{-1} after set_state is
    # a(x^0, v^{-1/2}, rho^0), the acceleration of the leapfrog's first
    # step from the same state: (v^{1/2} - v^{-1/2}) / dt of a leapfrog run,
    # equal up to the rounding of v + dt a and its difference, at most
    # 2 eps (max|v| + dt max|a|) / dt (tol below).  After one KDK step the
    # stored acceleration is the one that step used, (v^{1/2} - v^{-1/2}) /
    # dt of the KDK run, and the synchronous velocity before it was
    # (v^{-1/2} + v^{1/2}) / 2 (docs/api.md, the integrator table).
    dx, m, K, n = 0.731, 1.37, 2.385, 64
    base = dict(kernel="cubic", dx=dx, h=1.3 * dx, mass=m, bulk_modulus=K, form="symmetric", density="summation",
                rho0=m / dx * 1.02, alpha=0.5, epsilon=0.01, dt=0.3 * dx / math.sqrt(K / (m / dx)))
    dt = base["dt"]
    rng = np.random.default_rng(11)
    x = rng.uniform(-1e-3, 1e-3, n) * dx
    v = rng.uniform(-1e-3, 1e-3, n)
    eps = np.finfo(float).eps

    def tol(vel, acc):
        return 2 * eps * (np.abs(vel).max() + dt * np.abs(acc).max()) / dt

    with sphstab.Simulation(n, "periodic", integrator="leapfrog", **base) as lf, \
            sphstab.Simulation(n, "periodic", integrator="kdk", **base) as kdk:
        lf.set_state(x, v)
        lf.step(1)
        a_lf = (lf.get_state()[1] - v) / dt
        kdk.set_state(x, v)
        a0 = kdk.get_field("acceleration")
        t.equal(a0.shape, (n,), "the acceleration field of a chain: one value per particle")
        err = np.abs(a0 - a_lf).max()
        t.check(err <= tol(v, a_lf), "KDK's a^{-1} = the leapfrog's first acceleration: %.3g (tolerance %.3g)"
                % (err, tol(v, a_lf)))
        t.check(np.abs(a0).max() > 1e-4, "the acceleration is not trivially 0 (max %.3g)" % np.abs(a0).max())
        sync = kdk.synchronous_velocity()
        kdk.step(1)
        v1 = kdk.get_state()[1]
        a1 = kdk.get_field("acceleration")
        err = np.abs(a1 - (v1 - v) / dt).max()
        t.check(err <= tol(v, a1), "after a KDK step the stored acceleration is (v1 - v0) / dt: %.3g (tolerance %.3g)"
                % (err, tol(v, a1)))
        t.check(np.abs(a1 - a0).max() > 1e3 * tol(v, a1),
                "the viscosity's predicted velocity makes a^0 differ from a^{-1}: %.3g" % np.abs(a1 - a0).max())
        err = np.abs(sync - (v + v1) / 2).max()
        t.check(err <= 2 * eps * np.abs(v).max() + dt * tol(v, a1),
                "synchronous velocity = (v^{-1/2} + v^{1/2}) / 2: %.3g" % err)
        # set_field / get_field round trip, bit for bit; restart recomputes
        # a(x, v, rho) of the state, the same operations as set_state's.
        junk = rng.uniform(-1.0, 1.0, n)
        kdk.set_field("acceleration", junk)
        t.check(np.array_equal(kdk.get_field("acceleration"), junk), "set_field / get_field round trip")
        t.equal(kdk.steps, 1, "set_field keeps the step count")
        kdk.set_state(x, v)
        kdk.set_field(sphstab.Field.ACCELERATION, np.zeros(n))
        kdk.restart()
        t.check(np.array_equal(kdk.get_field("acceleration"), a0), "restart gives set_state's a^{-1} bit for bit")
        t.check(np.array_equal(kdk.get_field("position"), x) and np.array_equal(kdk.get_field("velocity"), v),
                "the position and velocity fields are get_state's")
        t.raises(ValueError, lambda: kdk.set_field("acceleration", np.zeros(n + 1)), "a field of the wrong length")
        t.raises(sphstab.NotSupportedError, lambda: lf.get_field("acceleration"), "the leapfrog has no acceleration")
        t.raises(sphstab.NotSupportedError, lambda: kdk.get_field("half_position"), "KDK has no half state")
        t.raises(sphstab.NotSupportedError, lambda: kdk.get_field("stress"), "a fluid has no stress field")
        t.raises(ValueError, lambda: kdk.get_field("jerk"), "an unknown field name")
        t.raises(sphstab.DomainError, lambda: kdk.set_field("acceleration", np.full(n, np.nan)),
                 "a non-finite acceleration is EDOM")
        t.check(np.array_equal(kdk.get_field("acceleration"), a0), "EDOM changed nothing")
    # PEC: set_state sets the half state to the state (y^{-1/2} = y^0), in
    # 2D (count x dim) with continuity density (the half density too).
    with sphstab.Simulation(6, "periodic", dim=2, lattice="square", h=1.3, density="continuity",
                            integrator="pec") as pec:
        xs = np.random.default_rng(12).uniform(-1e-3, 1e-3, (pec.size, 2))
        vs = np.random.default_rng(13).uniform(-1e-3, 1e-3, (pec.size, 2))
        pec.set_state(xs, vs)
        t.check(np.array_equal(pec.get_field("half_position"), xs) and
                np.array_equal(pec.get_field("half_velocity"), vs), "PEC's half state after set_state is the state")
        t.check(np.array_equal(pec.get_field("half_density"), pec.get_field("density")),
                "PEC's half density after set_state is the density")
        t.equal(pec.get_field("half_density").shape, (pec.size,), "a density field: one value per particle")
        hp = xs * 0.5
        pec.set_field("half-position", hp)
        t.check(np.array_equal(pec.get_field("half_position"), hp), "PEC half position round trip")
        pec.step(1)
        pec.restart()
        t.check(np.array_equal(pec.get_field("half_position"), pec.get_field("position")),
                "restart: the half state = the state")
        t.check(np.array_equal(pec.synchronous_velocity(), pec.get_state()[1]),
                "PEC's synchronous velocity is the state's")


with Test("a solid's stress field: (size, n_S) arrays, n_S-component waves, PEC's half stress") as t:
    # A solid's stress: (size, n_S) arrays of S itself (S0 at rest), n_S
    # components for a stress wave's direction, the half stress of PEC.
    s0 = [0.01, 0.003, 0, 0.003, -0.004, 0, 0, 0, -0.006]
    with sphstab.Simulation(8, "periodic", dim=2, lattice="square", h=1.3, density="summation", rho0=1.0,
                            shear_modulus=0.3, deviatoric_prestress=s0, integrator="pec") as sol:
        S = sol.get_field("stress")
        t.check(S.shape == (sol.size, 3) and np.array_equal(S[0], [0.01, -0.004, 0.003]),
                "the stress field: (size, 3), xx yy xy of S0 at rest (got %s, %s)" % (S.shape, S[0]))
        t.equal(sol.get_field("half_stress").shape, (sol.size, 3), "PEC's half stress")
        sol.add_wave([1, 0], 1e-4, e=[0, 0, 1], field="stress")
        c_, s_ = sol.wave_amplitude([1, 0], e=[0, 0, 1], field="stress")
        t.check(abs(c_ - 1e-4) < 1e-18 and abs(s_) < 1e-18, "a stress wave's projection: (%r, %r)" % (c_, s_))
        t.raises(ValueError, lambda: sol.add_wave([1, 0], 1e-4, e=[0, 1], field="stress"), "e of dim, not n_S, components")
        t.raises(ValueError, lambda: sol.set_field("stress", np.zeros((sol.size, 2))), "a stress of the wrong shape")


with Test("stiffness_eigenvalues: S_eff's eigenvalues (numpy's of Scene.rs's S) and the flutter flag") as t:
    # The flutter mode of docs/theory.md 11.3 (test_solid.c): hexagonal,
    # uniaxial tension 0.05 K along x, G = 0.3 K; a complex pair with negative real parts there, none at
    # (pi, 0).  numpy's eigvals of rs's S is the oracle (the same matrix:
    # 1e-12 of its norm).
    K = 1.0
    s0 = [0.05 * K * 2 / 3, 0, 0, 0, -0.05 * K / 3, 0, 0, 0, -0.05 * K / 3]
    with sphstab.Scene(dim=2, lattice="hexagonal", h=1.3, density="summation", bulk_modulus=K,
                       shear_modulus=0.3 * K, deviatoric_prestress=s0) as sol:
        sol.set_params(rho0=sol.density * (1 + 0.05 / 3))  # the isotropic part -s/3 by the strain
        th = np.array([[math.pi, 2 * math.pi * 7 / (4 * math.sqrt(3))], [math.pi, 0.0], [0.7, 1.1]])
        mu, fl = sol.stiffness_eigenvalues(th)
        _, S = sol.rs(th)
        t.equal(mu.shape, (3, 2), "shape (..., dim)")
        t.check(fl[0] and mu[0, 0].imag != 0 and mu[0, 0].real < 0 and mu[0, 1].real < 0,
                "the flutter mode: a complex pair with negative real parts (%s)" % mu[0])
        t.check(not fl[1] and np.all(mu[1].imag == 0), "(pi, 0): real (%s)" % mu[1])
        ok = True
        for i in range(3):
            want = np.linalg.eigvals(S[i])
            want = want[np.lexsort((want.imag, want.real))]
            ok &= bool(np.all(np.abs(np.sort_complex(mu[i]) - np.sort_complex(want)) <= 1e-12 * np.linalg.norm(S[i])))
        t.check(ok, "numpy's eigvals of S to 1e-12 of |S|")
        one, f1 = sol.stiffness_eigenvalues(th[0])
        t.check(one.shape == (2,) and f1 is True, "one mode: shape (dim,) and a bool")


with Test("threads: one scene evaluated by 4 threads while a fifth re-plans it; close waits") as t:
    sc = sphstab.Scene(kernel="quartic", h=1.9, alpha=0.2)
    theta = np.linspace(0.01, math.pi, 4000)
    ref = {1.9: sc.growth_rate(theta)}
    sc.set_params(h=2.3)
    ref[2.3] = sc.growth_rate(theta)
    bad = []
    stop = threading.Event()

    def reader():
        while not stop.is_set():
            g = sc.growth_rate(theta)
            if not (np.array_equal(g, ref[1.9]) or np.array_equal(g, ref[2.3])):
                bad.append(g)

    def writer():
        for i in range(40):
            sc.set_params(h=1.9 if i % 2 else 2.3)

    ts = [threading.Thread(target=reader) for _ in range(4)]
    for th in ts:
        th.start()
    w = threading.Thread(target=writer)
    w.start()
    w.join()
    stop.set()
    for th in ts:
        th.join()
    t.equal(len(bad), 0, "every result is that of one of the two plans")
    # close while readers run: they finish their call or see a closed scene.
    errs = []

    def reader2():
        try:
            for _ in range(50):
                sc.growth_rate(theta)
        except ValueError as e:
            errs.append(e)

    ts = [threading.Thread(target=reader2) for _ in range(3)]
    for th in ts:
        th.start()
    sc.close()
    for th in ts:
        th.join()
    t.check(all("closed" in str(e) for e in errs), "readers after close get ValueError('... closed')")


with Test("lifetimes: a library-allocated kernel outlives its scenes; each object frees its handle once") as t:
    g = sphstab.Kernel.gaussian(5.5)
    ref = weakref.ref(g)
    sc = sphstab.Scene(kernel=g, h=1.2)
    want = sc.growth_rate([0.5, 1.5, 3.0])
    sim = sphstab.Simulation(64, "periodic", kernel=g, h=1.2)
    del g
    gc.collect()
    t.check(ref() is not None, "the kernel is alive while a scene uses it")
    t.check(np.array_equal(sc.growth_rate([0.5, 1.5, 3.0]), want), "the scene still evaluates")
    sim.step(2)
    del sc
    gc.collect()
    t.check(ref() is not None, "alive while the simulation uses it")
    del sim
    gc.collect()
    t.check(ref() is None, "freed once nothing uses it")
    # Many scenes freed by the collector, by close and by with.
    for i in range(200):
        s = sphstab.Scene(h=1.0 + i / 100.0)
        if i % 3 == 0:
            s.close()
        elif i % 3 == 1:
            with s:
                pass
    gc.collect()
    t.check(True, "200 scenes freed without a crash")


with Test("fits: fit_growth of an exact exponential and fit_recurrence of an exact recurrence") as t:
    n = np.arange(200)
    fit = sphstab.fit_growth(3.7e-10 * np.exp(0.0123 * n), 0.1)
    # A clean exponential is fitted over the whole series; its slope is exact
    # to round-off (1e-12 allows the least-squares sums of 200 points).
    t.close(fit.rate, 0.123, 1e-12, "rate")
    t.close(fit.factor, math.exp(0.0123), 1e-12, "factor")
    t.equal((fit.first, fit.last), (0, 199), "window")
    a = [1.0, 0.7]
    for i in range(60):
        a.append(1.7 * a[-1] - 0.9 * a[-2])
    two_b, cc = sphstab.fit_recurrence(a)
    t.close(two_b, 1.7, 1e-10, "2B of a_{i+1} = 1.7 a_i - 0.9 a_{i-1}")
    t.close(cc, 0.9, 1e-10, "C")


with Test("an unknown enum name: InvalidError (a ValueError) naming the parameter, as an unknown kernel") as t:
    K = _lib.CONSTANTS

    def names(field, word):
        return lambda e: (e.status == K["SPHSTAB_EINVAL"] and e.field == field and isinstance(e, ValueError)
                          and ("'%s'" % word) in e.reason and field in str(e))
    t.raises(sphstab.InvalidError, lambda: sphstab.Scene(integrator="foo"), "Scene(integrator='foo')",
             names("integrator", "foo"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Params(form="sideways"), "Params(form='sideways')",
             names("form", "sideways"))
    sc = sphstab.Scene(h=1.3)
    before = sc.params
    t.raises(sphstab.InvalidError, lambda: sc.set_params(h=1.7, eos="ideal"), "set_params(eos='ideal')",
             names("eos", "ideal"))
    t.equal(sc.params, before, "a refused enum name changes nothing (h=1.7 given with it is not applied)")
    t.raises(sphstab.InvalidError, lambda: sphstab.stable_intervals("h/dx", 1.0, 2.0), "an unknown axis",
             names("axis", "h/dx"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Simulation(16, "sideways"), "an unknown boundary",
             names("boundary", "sideways"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Scene(kernel="nope"), "an unknown kernel (the model)",
             names("kernel", "nope"))
    t.equal(sphstab.Integrator.parse("KDK"), sphstab.Integrator.KDK, "a known name still parses")
    sc.close()


with Test("the enums' names are the library's: str and parse round-trip every member through sphstab_enum_name and _find; near misses named") as t:
    from sphstab import _enums
    for e in (sphstab.Form, sphstab.Density, sphstab.Lattice, sphstab.Eos, sphstab.Integrator, sphstab.Axis,
              sphstab.Verdict, sphstab.CellVerdict, sphstab.Boundary, sphstab.Viscosity, sphstab.Field, sphstab.Record):
        # (Density.DEFAULT, -1, is named outside the values 0, 1, ... that names() lists.)
        members = [m for m in e if m.name != "COUNT" and int(m) >= 0]
        t.equal([str(m) for m in members], _enums.names(e._kind), "%s: str is the library's name" % e.__name__)
        t.equal(len(members), c.sphstab_enum_values(e._kind), "%s: every value has a member" % e.__name__)
        for m in members:
            t.check(e.parse(str(m)) is m and e.parse(str(m).upper().replace("-", "_")) is m and e.parse(m.name) is m,
                    "%s.%s: its name, upper case with '_', and the member name parse back" % (e.__name__, m.name))
    t.check(str(sphstab.Density.DEFAULT) == "default" and sphstab.Density.parse("default") is sphstab.Density.DEFAULT,
            "Density.DEFAULT is the library's 'default' both ways")
    t.equal((str(sphstab.CellVerdict.UNSTABLE_DT), str(sphstab.Boundary.FIXED_ENDS), str(sphstab.Axis.H_OVER_DX)),
            ("unstable-dt", "fixed-ends", "h-over-dx"), "words joined by '-', as sphstab-map prints them")

    def near(field, words):
        return lambda e: e.field == field and ("did you mean %s?" % " or ".join("'%s'" % w for w in words)) in e.reason
    t.raises(sphstab.InvalidError, lambda: sphstab.Params(density="sumation"), "density='sumation'",
             near("density", ["summation"]))
    t.raises(sphstab.InvalidError, lambda: sphstab.kernel("wendland"), "kernel('wendland')",
             near("kernel", ["wendland-c2", "wendland-c4", "wendland-c6"]))
    t.raises(sphstab.InvalidError, lambda: sphstab.Params(form="paper\0x"), "a name with a NUL in it is refused",
             lambda e: e.field == "form")
    t.equal(sphstab.kernel("Wendland_C2").name, "wendland-c2", "kernel names in any case, '_' for '-'")
    t.equal(sphstab.Params(lattice=" Hexagonal ").lattice, sphstab.Lattice.HEXAGONAL, "surrounding spaces ignored, as before")


with Test("a field the setting ignores, given with a value of its own, is refused naming it, as sphstab-map refuses the option") as t:
    def ignored(field):
        return lambda e: e.field == field and "applies only" in e.reason

    t.raises(sphstab.InvalidError, lambda: sphstab.Scene(gamma=5), "gamma with the linear EOS", ignored("gamma"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Params(as_n=3), "as_n without artificial stress",
             ignored("as_n"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Params(as_dp=0.9), "as_dp without artificial stress",
             ignored("as_dp"))
    t.raises(sphstab.InvalidError, lambda: sphstab.Params(as_frozen=True), "as_frozen without artificial stress",
             ignored("as_frozen"))
    sc = sphstab.Scene(eos="tait", gamma=5, h=1.3)
    before = sc.params
    t.raises(sphstab.InvalidError, lambda: sc.set_params(eos="linear", gamma=6), "set_params: gamma with linear",
             ignored("gamma"))
    t.equal(sc.params, before, "the refused set_params changes nothing")
    t.equal(sphstab.Params(as_epsilon=0.3, as_n=3, as_dp=0.9, as_frozen=1).as_n, 3.0, "with artificial stress: taken")
    t.equal(sphstab.Params(eos="polytrope", gamma=1.4).gamma, 1.4, "gamma with the polytrope: taken")
    t.equal(sphstab.Params(gamma=7, as_n=4).gamma, 7.0, "the default values pass")
    t.equal(sphstab.Params(**sphstab.Params(h=1.3).as_dict()).h, 1.3, "Params(**p.as_dict())")
    sc.close()


with Test("set_params' changes in place: a refused change leaves the parameters as given, repeatedly") as t:
    K = _lib.CONSTANTS
    with sphstab.Scene(h=1.3, alpha=0.5, lattice="default") as sc:
        before = sc.params
        ref = sc.growth_rate(np.linspace(0.1, 3.0, 50))
        for bad in (dict(h=1.9, mass=-2.0), dict(mass=-2.0, h=1.9), dict(kernel="quartic", dx=float("nan"))):
            t.raises(sphstab.DomainError, lambda: sc.set_params(**bad), "set_params(%r)" % (bad,),
                     lambda e: e.status == K["SPHSTAB_EDOM"] and e.field in ("mass", "dx"))
            t.equal(sc.params, before, "after set_params(%r): unchanged" % (bad,))
        t.raises(TypeError, lambda: sc.set_params(h=1.9, mass="heavy"), "a TypeError in the second change")
        t.equal(sc.params, before, "after the TypeError: unchanged")
        t.check(np.array_equal(sc.growth_rate(np.linspace(0.1, 3.0, 50)), ref),
                "the scene still computes as before the refusals")
        # A later accepted change starts from the parameters as given: the
        # refused h = 1.9 and kernel did not stick.
        sc.set_params(alpha=0.25)
        with sphstab.Scene(h=1.3, alpha=0.25) as fresh:
            t.equal(sc.params, fresh.params, "set_params(alpha=0.25) = a fresh scene of h 1.3, alpha 0.25")
            th = np.linspace(0.1, 3.0, 50)
            t.check(np.array_equal(sc.growth_rate(th), fresh.growth_rate(th)), "and computes as it")
        sc.set_params(kernel="quintic", h=1.1)
        t.equal((sc.params.kernel.name, sc.params.h), ("quintic", 1.1), "two changes together")


with Test("growth_map = one Scene.cell(theta, CELL_GROWTH) a cell, to the bit (the library's map plan); its refusals name the argument") as t:
    hdx = np.array([0.8 + 0.1 * i for i in range(23)])
    theta = np.pi * np.arange(1, 31) / 30
    kw = dict(strain=-0.01, kernel="cubic", alpha=0.5, epsilon=0.01, dt=0.1)
    fast = sphstab.growth_map(hdx, theta, **kw)
    # The same map through the public calls, written out.
    want, batch = np.empty((theta.size, hdx.size)), np.empty((theta.size, hdx.size))
    with sphstab.Scene(kernel="cubic", dx=1.0, h=float(hdx[0]), mass=1.0, rho0=1.0, bulk_modulus=1.0,
                       alpha=0.5, epsilon=0.01, dt=0.1) as sc:
        for ix, x in enumerate(hdx):
            sc.set_params(h=float(x))
            sc.set_material(sc.density * (1.0 - kw["strain"]), 1.0)
            want[:, ix] = [sc.cell(th, sphstab.CELL_GROWTH).rate for th in theta]
            batch[:, ix] = sc.growth_rate(theta)
    t.check(np.array_equal(fast, want), "growth_map = set_params, set_material, one cell a mode")
    # The batch call gives the per-mode bits for every theta (sphstab/analysis.h).
    t.check(np.array_equal(fast, batch), "= growth_rate's batch, bit for bit")
    t.check(np.array_equal(sphstab.growth_map(hdx.reshape(-1, 1), theta, **kw), fast),
            "hdx of shape (n, 1): flattened, the same map")
    one = sphstab.growth_map(hdx[:1], theta, **kw)
    t.check(one.shape == (theta.size, 1) and np.array_equal(one[:, 0], fast[:, 0]), "one column")
    t.equal(sphstab.growth_map(hdx, theta[:0], **kw).shape, (0, hdx.size), "no modes: an empty map")
    t.check(np.array_equal(sphstab.growth_map(hdx, theta, threads=2, **kw), fast), "2 threads: the same bits")

    def message(f):
        try:
            f()
        except Exception as e:
            return type(e), getattr(e, "field", None)
        return None
    for what, h, th, args, want_e in (("a negative h/dx", np.array([1.3, -1.0]), theta, kw, (sphstab.DomainError, "hdx")),
                                      ("a NaN mode", hdx[:3], np.array([0.5, np.nan]), kw, (sphstab.DomainError, "theta")),
                                      ("an infinite strain", hdx[:3], theta, dict(kw, strain=-np.inf),
                                       (sphstab.DomainError, "strain")),
                                      ("h/dx beyond the kernel's limit", np.array([1.3, 3000.0]), theta, kw,
                                       (sphstab.DomainError, "h"))):
        t.equal(message(lambda: sphstab.growth_map(h, th, **args)), want_e, what)


sys.exit(summary())
