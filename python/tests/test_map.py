"""test_map.py: sphstab.strain_map equals stability_map --format csv cell for cell (every column, exactly).

Run by tests/test_python.sh as: python3 test_map.py BUILD_DIR.  The CSV
prints each number in its shortest form that reads back (examples/map/
render.c), so float() recovers the C program's double and equality is the
test: the Python map must run the same library calls on the same doubles.
"""
import csv
import io
import math
import subprocess
import sys

import sphstab
from sphstab import _maps
from harness import Test, summary

B = sys.argv[1] if len(sys.argv) > 1 else "build"

SCENE_VERDICT = {sphstab.Verdict.STABLE: "stable", sphstab.Verdict.MARGINAL: "marginal",
                 sphstab.Verdict.UNSTABLE: "unstable"}


def c_map(args):
    out = subprocess.run([B + "/sphstab-map", "--format", "csv"] + args, check=True,
                         capture_output=True, text=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


# (stability_map options, strain_map arguments, the grid: hdx lo, hi, n; strain lo, hi, n)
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
]

for args, kw, (x0, x1, nx), (y0, y1, ny) in CASES:
    name = "stability_map --format csv %s" % " ".join(args) if args else "the default stability map (stability_map --format csv)"
    with Test("strain_map = " + name + ", cell for cell") as t:
        rows = c_map(args)
        m = sphstab.strain_map(_maps.grid(x0, x1, nx), _maps.grid(y0, y1, ny), **kw)
        t.equal(len(rows), nx * ny, "cells")
        for r in rows[: nx * ny]:
            ix = int(round((float(r["h_over_dx"]) - x0) / (x1 - x0) * (nx - 1)))
            iy = int(round((float(r["strain"]) - y0) / (y1 - y0) * (ny - 1)))
            where = "h/dx %s strain %s" % (r["h_over_dx"], r["strain"])
            t.equal(float(r["h_over_dx"]), m.hdx[ix], "%s: h/dx" % where)
            t.equal(float(r["strain"]), m.strain[iy], "%s: strain" % where)
            t.equal(r["verdict"], _maps.CELL_WORDS[m.verdict[iy, ix]], "%s: verdict" % where)
            t.equal(r["scene_verdict"], SCENE_VERDICT[m.scene_verdict[iy, ix]], "%s: scene verdict" % where)
            t.equal(float(r["criterion"]), m.criterion[iy, ix], "%s: criterion" % where)
            t.equal(int(r["criterion_sign"]), m.criterion_sign[iy, ix], "%s: criterion sign" % where)
            t.equal(float(r["growth"]), m.growth[iy, ix], "%s: growth" % where)
            t.equal(float(r["dtmax_cfl"]), m.dtmax_cfl[iy, ix], "%s: dtmax_cfl" % where)
            t.equal(float(r["theta"]), m.theta[iy, ix], "%s: theta" % where)
            t.equal((r["kernel"], r["form"], r["density"], r["dim"], r["lattice"]),
                    (kw.get("kernel", "cubic"), kw.get("form", "paper"), kw.get("density", "neighbour"), "1",
                     "chain"), "%s: scene" % where)
        words = sorted(set(r["verdict"] for r in rows))
        t.check(len(words) >= 2, "the map is not uniform (verdicts: %s)" % ", ".join(words))

sys.exit(summary())
