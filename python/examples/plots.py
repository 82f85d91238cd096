#!/usr/bin/python3
"""plots.py: a stability map with matplotlib, and the growth of a simulated mode against the prediction.

Usage: python3 python/examples/plots.py [OUTDIR]
Writes OUTDIR/map.png and OUTDIR/growth.png (OUTDIR: build/python-examples,
created if missing) and prints the measured and predicted growth rates.
With an uninstalled build, run from the top of the tree with PYTHONPATH=python.

map.png: the paper's scene (cubic kernel, paper form, neighbour density,
dx = m = K = 1, c dt / h = 0.1) over h/dx 0.8..3 and strain -0.1..0.1,
sphstab-map's default map, from the library's map plan
(sphstab.strain_map on sphstab-map's grid, sphstab.Grid).

growth.png: a periodic chain of 256 particles at h/dx 1.3 in tension
(strain -0.05), started on the growing eigenvector of the lattice mode
nearest the fastest one (amplitude 1e-10 dx), its mode amplitude recorded
while it grows by 1e4, against exp(rate t) with the analysis' rate of
that mode; the fit's rate is printed beside the prediction.
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend)
import numpy as np  # noqa: E402

import sphstab  # noqa: E402


def verdict_map(path):
    m = sphstab.strain_map(sphstab.Grid(0.8, 3.0, 45), sphstab.Grid(-0.1, 0.1, 21))
    hdx, strain = m.hdx, m.strain
    fig, ax = plt.subplots(figsize=(7, 4))
    colours = matplotlib.colors.ListedColormap(["#2c7bb6", "#abd9e9", "#fdae61", "#d7191c"])
    im = ax.pcolormesh(hdx, strain, m.verdict, cmap=colours, vmin=-0.5, vmax=3.5, shading="nearest")
    bar = fig.colorbar(im, ticks=range(4))
    bar.ax.set_yticklabels(["stable", "marginal", "unstable at dt", "unstable"])
    ax.set_xlabel("h / dx")
    ax.set_ylabel("strain 1 - rho0/rho (< 0: tension)")
    ax.set_title("cubic kernel, paper form, neighbour density, c dt/h = 0.1")
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)
    return m


def growth(path):
    n, hdx, strain = 256, 1.3, -0.05
    sc = sphstab.Scene(h=hdx, rho0=1.0 - strain)  # neighbour density: rho = m/dx = 1
    theta, _ = sc.max_growth()
    k = int(round(theta / (2 * math.pi) * n))
    theta_k = math.pi if 2 * k == n else 2 * math.pi * k / n
    rate = sc.growth_rate(theta_k)
    dt = sc.params.dt
    nsteps = int(math.log(1e4) / (rate * dt)) + 1
    with sphstab.Simulation(n, "periodic", sc.params) as sim:
        sim.set_eigenmode(sc, k, 1e-10)
        a = sim.record(nsteps, "mode_position", k)
    fit = sphstab.fit_growth(a, dt)
    t = dt * np.arange(nsteps + 1)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.semilogy(t, np.abs(a), label="simulated |mode amplitude| (k = %d)" % k)
    ax.semilogy(t, abs(a[0]) * np.exp(rate * t), "--", label="predicted exp(%.6g t)" % rate)
    ax.set_xlabel("t")
    ax.set_ylabel("amplitude / dx")
    ax.set_title("periodic chain of %d, h/dx %g, strain %g" % (n, hdx, strain))
    ax.legend()
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)
    return rate, fit.rate


def save(fig, path):
    """fig as a PNG at path; a failed write names the file."""
    try:
        fig.savefig(path, dpi=100)
    except OSError as e:
        raise OSError(e.errno, e.strerror, path) from e


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        if len(argv) == 2 and argv[1] == "--help":
            print(__doc__.split("\n\n")[1])
            return 0
        sys.stderr.write("usage: plots.py [OUTDIR]\n")
        return 2
    out = argv[1] if len(argv) == 2 else os.path.join("build", "python-examples")
    os.makedirs(out, exist_ok=True)
    m = verdict_map(os.path.join(out, "map.png"))
    print("map: %d cells, %d unstable for every dt -> %s" % (m.verdict.size, int((m.verdict == 3).sum()),
                                                              os.path.join(out, "map.png")))
    want, got = growth(os.path.join(out, "growth.png"))
    print("growth: predicted %.10g, measured %.10g (relative difference %.1e) -> %s"
          % (want, got, abs(got - want) / want, os.path.join(out, "growth.png")))
    return 0


def run(argv):
    """main, with every write checked as the C programs check theirs
    (examples/finish.h): a failed write of a figure or of standard output
    (a full disk, /dev/full, a closed pipe) is one line on stderr naming
    it and exit status 1, not a traceback."""
    try:
        status = main(argv)
        sys.stdout.flush()
    except OSError as e:
        where = e.filename if getattr(e, "filename", None) else "standard output"
        try:
            sys.stderr.write("plots.py: %s: write error: %s\n" % (where, e.strerror or e))
        except OSError:
            pass
        # Nothing more can be written to stdout: point it at /dev/null so
        # that the interpreter's own flush at exit does not fail again.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    return status


if __name__ == "__main__":
    sys.exit(run(sys.argv))
