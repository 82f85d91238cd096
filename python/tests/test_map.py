"""test_map.py: sphstab.strain_map equals sphstab-map --format csv cell for cell (every column, exactly); both are the library's map plan.

Run by tests/test_python.sh as: python3 test_map.py BUILD_DIR.  The CSV
prints each number in its shortest form that reads back
(sphstab-map/render.c), so float() recovers the program's double and
equality is the test: strain_map (python/sphstab/_maps.py) and sphstab-map
both ask sphstab_map_eval for the same plan, so every array must be the
CSV's column, no tolerance.  Also: the same map on 2 threads and with a
progress callback is the same bits; progress=True stays silent off a
terminal; a callback's exception is re-raised; a bad axis names the
argument.
"""
import csv
import io
import subprocess
import sys

import numpy as np

import sphstab
from harness import Test, summary

B = sys.argv[1] if len(sys.argv) > 1 else "build"
MAP = B + "/sphstab-map"


def c_map(args):
    out = subprocess.run([MAP, "--format", "csv"] + args, check=True, capture_output=True, text=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


# (sphstab-map options, strain_map arguments, the grid: hdx lo, hi, n; strain lo, hi, n)
CASES = [
    ([], dict(), (0.8, 3.0, 45), (-0.1, 0.1, 21)),
    (["--kernel", "quartic", "--form", "symmetric", "--density", "summation", "--alpha", "0.5",
      "--epsilon", "0.01", "--cfl", "0.3", "--hdx", "1:2.5", "--cols", "16", "--strain", "-0.05:0.05",
      "--rows", "11", "--theta", "pi"],
     dict(kernel="quartic", form="symmetric", density="summation", alpha=0.5, epsilon=0.01, cfl=0.3,
          theta="pi"), (1.0, 2.5, 16), (-0.05, 0.05, 11)),
    (["--kernel", "wendland-c2", "--density", "neighbour", "--form", "difference", "--hdx", "1.2:3.2",
      "--cols", "21", "--rows", "9", "--cfl", "0.25", "--alpha", "0.1"],
     dict(kernel="wendland-c2", density="neighbour", form="difference", cfl=0.25, alpha=0.1),
     (1.2, 3.2, 21), (-0.1, 0.1, 9)),
    (["--dim", "2", "--lattice", "hexagonal", "--density", "summation", "--form", "symmetric", "--hdx", "1.1:1.5",
      "--cols", "5", "--strain", "-0.02:0.02", "--rows", "3", "--alpha", "0.2"],
     dict(dim=2, lattice="hexagonal", density="summation", form="symmetric", alpha=0.2),
     (1.1, 1.5, 5), (-0.02, 0.02, 3)),
]

for args, kw, (x0, x1, nx), (y0, y1, ny) in CASES:
    name = "sphstab-map --format csv %s" % " ".join(args) if args else "the default map (sphstab-map --format csv)"
    with Test("strain_map = " + name + ", cell for cell") as t:
        rows = c_map(args)
        m = sphstab.strain_map(sphstab.Grid(x0, x1, nx), sphstab.Grid(y0, y1, ny), **kw)
        dim = kw.get("dim", 1)
        t.equal(len(rows), nx * ny, "cells")
        t.equal((m.verdict.shape, m.hdx.shape, m.strain.shape), ((ny, nx), (nx,), (ny,)), "shapes")
        for i, r in enumerate(rows[: nx * ny]):
            ix, iy = i % nx, i // nx  # the CSV's order: row by row, as the plan stores them
            where = "h/dx %s strain %s" % (r["h_over_dx"], r["strain"])
            t.equal(float(r["h_over_dx"]), m.hdx[ix], "%s: h/dx" % where)
            t.equal(float(r["strain"]), m.strain[iy], "%s: strain" % where)
            t.equal(r["verdict"], str(sphstab.CellVerdict(m.verdict[iy, ix])), "%s: verdict" % where)
            t.equal(r["scene_verdict"], str(sphstab.Verdict(m.scene_verdict[iy, ix])), "%s: scene verdict" % where)
            t.equal(float(r["criterion"]), m.criterion[iy, ix], "%s: criterion" % where)
            t.equal(int(r["criterion_sign"]), m.criterion_sign[iy, ix], "%s: criterion sign" % where)
            t.equal(float(r["growth"]), m.growth[iy, ix], "%s: growth" % where)
            t.equal(float(r["dtmax_cfl"]), m.dtmax_cfl[iy, ix], "%s: dtmax_cfl" % where)
            theta = m.theta[iy, ix] if dim == 1 else m.theta[iy, ix, 0]
            t.equal(float(r["theta"]), theta, "%s: theta" % where)
            if dim == 2:
                t.equal(float(r["theta_y"]), m.theta[iy, ix, 1], "%s: theta_y" % where)
            t.equal((r["kernel"], r["form"], r["density"], r["dim"]),
                    (kw.get("kernel", "cubic"), kw.get("form", "paper"), kw.get("density", "neighbour"), str(dim)),
                    "%s: scene" % where)
        words = sorted(set(r["verdict"] for r in rows))
        t.check(len(words) >= 2 or dim > 1, "the map is not uniform (verdicts: %s)" % ", ".join(words))

with Test("strain_map on 2 threads, with a progress callback, and with the grid as arrays: the same bits") as t:
    grid = (sphstab.Grid(0.8, 3.0, 23), sphstab.Grid(-0.1, 0.1, 7))
    one = sphstab.strain_map(*grid, alpha=0.3)
    seen = []
    two = sphstab.strain_map(*grid, alpha=0.3, threads=2, progress=lambda done, total: seen.append((done, total)))
    arrays = sphstab.strain_map(one.hdx, one.strain, alpha=0.3)
    keys = ("verdict", "scene_verdict", "criterion", "criterion_sign", "growth", "rate", "dtmax_cfl", "dt_max",
            "sound_speed", "shells", "theta", "hdx", "strain")
    for k in keys:
        t.check(np.array_equal(getattr(one, k), getattr(two, k)), "%s: 1 thread = 2 threads" % k)
        t.check(np.array_equal(getattr(one, k), getattr(arrays, k)), "%s: Grid = its points as arrays" % k)
    t.equal(len(seen), 23, "progress: once a column (a task)")
    t.check(all(n == 23 * 7 for _, n in seen) and seen[-1][0] == 23 * 7 and
            all(a[0] < b[0] for a, b in zip(seen, seen[1:])), "progress: cells done rising to the total")
    quiet = subprocess.run([sys.executable, "-c", "import sphstab; sphstab.strain_map([1.3], [0.0], progress=True)"],
                           capture_output=True, text=True)
    t.equal((quiet.returncode, quiet.stderr), (0, ""), "progress=True off a terminal writes nothing")

    class Stop(Exception):
        pass

    def stop(done, total):
        raise Stop(done)
    t.raises(Stop, lambda: sphstab.strain_map(*grid, progress=stop), "a progress callback's exception, re-raised",
             lambda e: e.args == (7,))  # its first report: the first column's 7 cells
    t.raises(TypeError, lambda: sphstab.strain_map(*grid, progress=3), "progress=3")
    # progress=True's line, on a terminal after a second (a fake stderr that says it is one).
    from sphstab import _maps

    class Tty(io.StringIO):
        def isatty(self):
            return True
    err, sys.stderr = sys.stderr, Tty()
    try:
        line = _maps._Progress()
        line.start -= 2.0
        line(50, 200)
        line(60, 200)  # within 0.2 s of the last: not shown
        line.close()
        out = sys.stderr.getvalue()
    finally:
        sys.stderr = err
    t.check(out.startswith("\rsphstab:  25% of 200 cells, 2.0 s, ") and "cells/s, about " in out and
            out.count("%") == 1 and out.endswith("\r%79s\r" % ""), "progress=True: sphstab-map's line, then erased: %r" % out)

with Test("a map's bad arguments name the argument (the spec's field as the Python name) or the cell") as t:
    t.raises(sphstab.DomainError, lambda: sphstab.strain_map([1.3, -1.0], [0.0]), "h/dx -1",
             lambda e: e.field == "hdx" and "h/dx must be > 0" in e.reason)
    t.raises(sphstab.DomainError, lambda: sphstab.strain_map([1.3], [0.0, 1.5]), "strain 1.5",
             lambda e: e.field == "strain")
    t.raises(sphstab.DomainError, lambda: sphstab.growth_map([1.3], [0.5, float("nan")]), "a NaN mode",
             lambda e: e.field == "theta")
    t.raises(sphstab.DomainError, lambda: sphstab.growth_map([1.3], [0.5], strain=float("-inf")), "strain -inf",
             lambda e: e.field == "strain")
    t.raises(sphstab.InvalidError, lambda: sphstab.strain_map(sphstab.Grid(1.0, 2.0, 70000), [0.0]),
             "70000 columns", lambda e: e.field == "hdx")
    t.raises(sphstab.DomainError, lambda: sphstab.strain_map([1.3, 5000.0], [0.0]), "h/dx beyond the shell limit",
             lambda e: e.field == "h" and "h/dx = 5000.0" in str(e))
    t.raises(ValueError, lambda: sphstab.strain_map([1.3], [0.0], theta=[1.0, 2.0]), "a 2-component mode in 1D")
    t.raises(ValueError, lambda: sphstab.strain_map([1.3], [0.0], theta="tau"), "theta='tau'")
    t.equal(sphstab.growth_map([1.3, 1.4], []).shape, (0, 2), "no modes: an empty map")
    empty = sphstab.strain_map(sphstab.Grid(1.0, 2.0, 3), [])
    t.check(np.array_equal(empty.hdx, [1.0, 1.5, 2.0]) and empty.verdict.shape == (0, 3),
            "no strains: an empty map with the plan's h/dx points")

sys.exit(summary())
