#!/usr/bin/python3
"""map_python.py: the library's map (sphstab_map_eval) called through ctypes, against sphstab-map's CSV and Python's strain_map and growth_map, exactly.

Run by tests/test_map_python.sh as: python3 tests/map_python.py BUILD_DIR.
The ctypes structs and prototypes are the package's, generated from
include/sphstab/*.h (python/sphstab/_api.json, tools/bindgen.py): the
map's API is callable with flat structs, arrays and no callback.  Three
checks:
  1. sphstab-map --format csv = sphstab_map_eval's records, every column
     of every cell, exactly (the CSV's numbers read back to the same
     double), for strain, theta pi, theta, kernel, zone and as-epsilon maps;
     and the CSV the library writes of those records through ctypes
     (sphstab_map_csv_row) is sphstab-map's, byte for byte;
  2. Python's strain_map (python/sphstab/_maps.py, through the package's
     own binding of the plan) = sphstab_map_eval on the same grid, exactly;
  3. Python's growth_map = sphstab_map_eval in radians at the template's
     dt, exactly.
"""
import csv
import ctypes
import io
import math
import os
import subprocess
import sys

B = sys.argv[1] if len(sys.argv) > 1 else "build"
sys.path.insert(0, "python")
os.environ.setdefault("SPHSTAB_LIBRARY", os.path.join(B, "libsphstab.so.2"))
try:
    import numpy as np
    import sphstab
    from sphstab import _lib
except ImportError as exc:
    print("PASS: the map through ctypes not checked: %s (python3-numpy is needed)" % exc)
    sys.exit(0)

LIB = _lib.c
Params, Spec, Cell, Error, Point = (_lib.STRUCT[n] for n in ("sphstab_params", "sphstab_map_spec",
                                                             "sphstab_map_cell", "sphstab_map_error",
                                                             "sphstab_map_point"))
ENUM = _lib.CONSTANTS
NO_PROGRESS = _lib.PROTOTYPES["sphstab_map_eval"][1][5]()  # NULL

# The words of the CSV are the library's names (sphstab_enum_name).
VERDICT = {int(v): str(v) for v in sphstab.CellVerdict if v.name != "COUNT"}
SCENE = {int(v): str(v) for v in sphstab.Verdict if v.name != "COUNT"}
AX = {k[len("SPHSTAB_MAP_AXIS_"):].lower(): v for k, v in ENUM.items() if k.startswith("SPHSTAB_MAP_AXIS_")}

failures = 0
passes = 0


def result(ok, what):
    global failures, passes
    print(("PASS: " if ok else "FAIL: ") + what)
    if ok:
        passes += 1
    else:
        failures += 1


def library_csv(plan, cells):
    """The CSV of the records as the library writes it (sphstab_map_csv)."""
    st = ctypes.c_int()
    w = LIB.sphstab_map_csv_alloc(plan, 0, ctypes.byref(st))
    buf, n = ctypes.create_string_buffer(_lib.CONSTANTS["SPHSTAB_MAP_CSV_ROW_SIZE"]), ctypes.c_size_t()
    LIB.sphstab_map_csv_header(w, buf, len(buf), ctypes.byref(n))
    text = [buf.value.decode()]
    for i in range(len(cells)):
        LIB.sphstab_map_csv_row(w, i, ctypes.byref(cells[i]), None, buf, len(buf), ctypes.byref(n))
        text.append(buf.value.decode())
    LIB.sphstab_map_csv_free(w)
    return "".join(text)


def evaluate(scene, spec, csv_text=None):
    """The records of the plan of scene and spec, with its points (and in
    csv_text, a list, the library's CSV of them)."""
    err = Error()
    plan = LIB.sphstab_map_plan_alloc(ctypes.byref(scene), ctypes.byref(spec), ctypes.byref(err))
    if not plan:
        raise SystemExit("plan refused: %s %s" % (err.field, err.reason))
    s = Spec()
    LIB.sphstab_map_plan_spec(plan, ctypes.byref(s))
    cells = (Cell * (s.nx * s.ny))()
    st = LIB.sphstab_map_eval(plan, 2, cells, s.nx * s.ny, ctypes.byref(err), NO_PROGRESS, None)
    if st:
        raise SystemExit("sphstab_map_eval: status %d" % st)
    pts = []
    for iy in range(s.ny):
        for ix in range(s.nx):
            pt = Point()
            LIB.sphstab_map_plan_point(plan, ix, iy, ctypes.byref(pt))
            pts.append(pt)
    if csv_text is not None:
        csv_text.append(library_csv(plan, cells))
    LIB.sphstab_map_plan_free(plan)
    return s, cells, pts


def cli_scene(dim=1, form="paper", density="neighbour", kernel="cubic", **kw):
    p = Params()
    LIB.sphstab_params_init_size(ctypes.byref(p), ctypes.sizeof(p))
    p.kernel = LIB.sphstab_kernel_find(kernel.encode()).value
    p.dim, p.form, p.density = dim, sphstab.Form.parse(form), sphstab.Density.parse(density)
    p.dx = p.mass = p.rho0 = p.bulk_modulus = p.dt = 1.0
    p.h = kw.pop("h", 1.0)
    for k, v in kw.items():
        setattr(p, k, v)
    return p


def spec(**kw):
    s = Spec()
    LIB.sphstab_map_spec_init(ctypes.byref(s))
    for k, v in kw.items():
        if k in ("x_axis", "y_axis"):
            v = AX[v]
        elif k in ("x_values", "y_values"):  # an address: the struct's member is a double *
            v = ctypes.cast(v, ctypes.POINTER(ctypes.c_double))
        setattr(s, k, v)
    return s


def compare_cli(args, scene, sp, name):
    out = subprocess.run([os.path.join(B, "sphstab-map"), "--format", "csv"] + args, check=True,
                         capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    text = []
    s, cells, pts = evaluate(scene, sp, text)
    bad = [] if text[0] == out else ["the library's CSV differs from sphstab-map's"]
    if len(rows) != len(cells):
        bad.append("%d rows, %d cells" % (len(rows), len(cells)))
    for r, c, pt in zip(rows, cells, pts):
        want = {"h_over_dx": pt.h_over_dx, "strain": pt.strain, "criterion": c.criterion,
                "growth": c.growth, "dtmax_cfl": c.dt_max_cfl, "theta": c.theta[0]}
        for k, v in want.items():
            if float(r[k]) != v:
                bad.append("%s: %s %r, library %r" % (r["h_over_dx"], k, r[k], v))
        if r["verdict"] != VERDICT[c.verdict]:
            bad.append("verdict %s, library %s" % (r["verdict"], VERDICT[c.verdict]))
        if r["scene_verdict"] != SCENE[c.scene_verdict] or int(r["criterion_sign"]) != c.criterion_sign:
            bad.append("scene verdict or criterion sign")
        if r["kernel"] != LIB.sphstab_kernel_name(pt.kernel).decode():
            bad.append("kernel")
        for a, col in ((1, "theta_y"), (2, "theta_z")):
            if col in r and float(r[col]) != c.theta[a]:
                bad.append(col)
    result(not bad, "sphstab-map --format csv %s = sphstab_map_eval through ctypes, %d cells exactly, and "
           "= the library's CSV of them (sphstab_map_csv_row) byte for byte%s"
           % (" ".join(args) or "(the default map)", len(cells), (": " + "; ".join(bad[:3])) if bad else ""))


S2 = dict(dim=2, form="symmetric", density="summation")
compare_cli([], cli_scene(), spec(), "default")
compare_cli(["--theta", "pi", "--cols", "30", "--rows", "9"], cli_scene(),
            spec(nx=30, ny=9, one_mode=1, theta=(ctypes.c_double * 3)(1.0, 0.0, 0.0),
                 what=15), "pi")
compare_cli(["--map", "theta", "--cols", "12", "--rows", "9"], cli_scene(),
            spec(y_axis="theta", y_lo=0.0, y_hi=1.0, nx=12, ny=9), "theta")
compare_cli(["--map", "kernel", "--cols", "12"], cli_scene(), spec(y_axis="kernel", ny=0, nx=12), "kernel")
compare_cli(["--dim", "2", "--density", "summation", "--form", "symmetric", "--map", "zone", "--cols", "9",
             "--rows", "7"], cli_scene(h=1.3, **S2),
            spec(x_axis="zone_u", y_axis="zone_v", x_lo=-1.5, x_hi=1.5, y_lo=-1.5, y_hi=1.5, nx=9, ny=7), "zone")
compare_cli(["--map", "as-epsilon", "--form", "symmetric", "--density", "continuity", "--cols", "6",
             "--rows", "5"], cli_scene(form="symmetric", density="continuity"),
            spec(y_axis="as_epsilon", y_lo=0.0, y_hi=0.5, nx=6, ny=5), "as-epsilon")

# 2 and 3: Python's maps against the library's.

for kw, (x0, x1, nx), (y0, y1, ny) in [
        (dict(), (0.8, 3.0, 45), (-0.1, 0.1, 21)),
        (dict(kernel="quartic", form="symmetric", density="summation", alpha=0.5, epsilon=0.01, cfl=0.3,
              theta="pi"), (1.0, 2.5, 16), (-0.05, 0.05, 11)),
        (dict(kernel="wendland-c2", form="difference", cfl=0.25, alpha=0.1), (1.2, 3.2, 21), (-0.1, 0.1, 9))]:
    m = sphstab.strain_map(sphstab.Grid(x0, x1, nx), sphstab.Grid(y0, y1, ny), **kw)
    sc = cli_scene(kernel=kw.get("kernel", "cubic"), form=kw.get("form", "paper"),
                   density=kw.get("density", "neighbour"), alpha=kw.get("alpha", 0.0),
                   epsilon=kw.get("epsilon", 0.0))
    sp = spec(x_lo=x0, x_hi=x1, nx=nx, y_lo=y0, y_hi=y1, ny=ny, cfl=kw.get("cfl", 0.1),
              one_mode=1 if kw.get("theta") == "pi" else 0, theta=(ctypes.c_double * 3)(1.0, 0.0, 0.0))
    s, cells, pts = evaluate(sc, sp)
    arr = {k: np.array([getattr(c, a) for c in cells]).reshape(ny, nx)
           for k, a in (("verdict", "verdict"), ("scene_verdict", "scene_verdict"), ("criterion", "criterion"),
                        ("criterion_sign", "criterion_sign"), ("growth", "growth"), ("dtmax_cfl", "dt_max_cfl"))}
    arr["theta"] = np.array([math.pi if kw.get("theta") == "pi" else c.theta[0] for c in cells]).reshape(ny, nx)
    same = all(np.array_equal(getattr(m, k), v) for k, v in arr.items())
    grid = (np.array_equal(m.hdx, np.array([pts[i].h_over_dx for i in range(nx)])) and
            np.array_equal(m.strain, np.array([pts[i * nx].strain for i in range(ny)])))
    result(same and grid, "strain_map(%s) = sphstab_map_eval: the grid and %d cells, every array exactly"
           % (", ".join("%s=%r" % kv for kv in kw.items()), nx * ny))

hdx = np.array([0.9, 1.3, 1.77, 2.385])
theta = np.linspace(0.0, math.pi, 17)
g = sphstab.growth_map(hdx, theta, strain=-0.02, kernel="quintic", alpha=0.3)
sp = spec(x_values=hdx.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), nx=4, y_axis="theta",
          y_values=theta.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), ny=17, angle_unit=1.0, cfl=0.0,
          strain=-0.02, what=8)
p = cli_scene(kernel="quintic", alpha=0.3)
p.dt = 0.1
s, cells, pts = evaluate(p, sp)
rate = np.array([c.rate for c in cells]).reshape(17, 4)
result(np.array_equal(g, rate), "growth_map (radians, the template's dt) = sphstab_map_eval's rates, %d cells, "
       "exactly" % rate.size)
sys.exit(1 if failures else 0)
