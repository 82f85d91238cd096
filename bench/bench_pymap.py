#!/usr/bin/python3
"""bench_pymap.py: the Python binding's cost: a 400 x 400 growth-rate map from Python (sphstab.growth_map) against the same map from C (bench_pymap).

Usage: bench_pymap.py BENCH_PYMAP_PROGRAM [REPS]   (make bench: bench/report.sh)
Runs REPS (21) repetitions, interleaved: the C program (which computes the
map once untimed and once timed, and prints the timed seconds) and the
Python map in this process (after one untimed map).  Prints a markdown
section: the medians, their ratio (target: Python within 1.5x of C) and
whether the two maps agree bit for bit.  Needs PYTHONPATH to reach the
package and SPHSTAB_LIBRARY (or the build tree) the library.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import sphstab

N = 400


def python_map():
    # bench_pymap.c's rows, h/dx = 0.8 (1 - i / 399) + 3.2 i / 399 (not
    # sphstab-map's grid, sphstab.Grid, which rounds a point to a nearby decimal).
    hdx = np.array([0.8 * (1.0 - i / (N - 1.0)) + 3.2 * (i / (N - 1.0)) for i in range(N)])
    theta = np.pi * np.arange(1, N + 1) / N
    return sphstab.growth_map(hdx, theta, strain=-0.01, kernel="cubic", alpha=0.5, epsilon=0.01, dt=0.1)


def main(argv):
    if len(argv) == 2 and argv[1] == "--help":
        print(__doc__.split("\n\n")[1])
        return 0
    if len(argv) not in (2, 3) or argv[1].startswith("-") or (len(argv) == 3 and not argv[2].isdigit()):
        sys.stderr.write("usage: bench_pymap.py BENCH_PYMAP_PROGRAM [REPS]\n")
        return 2
    prog = argv[1]
    # 21: a repetition costs about 30 ms (a process start and two maps of
    # 6 ms in C, one map in Python), and a median of 21 moves less than one
    # of 7 on a shared machine.
    reps = int(argv[2]) if len(argv) == 3 else 21
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "map.bin")
        t_c, t_py = [], []
        python_map()
        for _ in range(reps):
            r = subprocess.run([prog, out], check=True, capture_output=True, text=True)
            t_c.append(float(r.stdout))
            t0 = time.perf_counter()
            m = python_map()
            t_py.append(time.perf_counter() - t0)
        c_map = np.fromfile(out).reshape(N, N)  # rows h/dx, columns theta
    same = np.array_equal(c_map, m.T)
    mc, mp = statistics.median(t_c), statistics.median(t_py)
    ratio = mp / mc
    verdict = "met" if ratio <= 1.5 else "missed"
    print("## The Python binding: a growth-rate map from Python against C\n")
    print("A 400 x 400 map of ln|lambda_max|/dt over h/dx 0.8..3.2 (rows) x theta in (0, pi] (columns): cubic")
    print("kernel, paper form, neighbour density, dx = m = K = 1, alpha 0.5, epsilon 0.01, dt 0.1, strain")
    print("-0.01.  Both sides make the same library calls: one map plan of h/dx by theta, evaluated by")
    print("`sphstab_map_eval` on one thread (per h/dx a scene, then one `sphstab_cell_eval` a mode); C in")
    print("`bench/bench_pymap.c`, Python through the package (`sphstab.growth_map`, `bench/bench_pymap.py`).")
    print("%d repetitions, interleaved, each side warmed by one untimed map; the ratio is of the medians." % reps)
    print("")
    print("| | median (s) | min (s) | max (s) |")
    print("| --- | --- | --- | --- |")
    print("| C | %.4g | %.4g | %.4g |" % (mc, min(t_c), max(t_c)))
    print("| Python | %.4g | %.4g | %.4g |" % (mp, min(t_py), max(t_py)))
    print("")
    print("Python / C: %.2f (target: within 1.5x, %s).  The two maps are %s." %
          (ratio, verdict, "equal bit for bit" if same else "NOT equal"))
    # The difference is the binding's own cost per map (the library calls
    # are the same, the Python side through the shared library, the C side
    # linked statically): growth_map's few ctypes calls (plan, check, spec,
    # eval, free) and the copy of the rates out of the records.
    print("")
    if mp >= mc:
        print("The difference, %.1f us a row of %d modes against C's %.1f us a row, is the binding's own cost "
              "(a few calls through ctypes a map, the rates copied out of the records; the shared library "
              "against C's static link)." % ((mp - mc) / N * 1e6, N, mc / N * 1e6))
    else:
        # The binding cannot be faster than the same calls from C: a median
        # below C's is the noise of this machine (compare the minima).
        print("Python's median is below C's in this run (%.1f us a row against %.1f): the noise of a shared "
              "machine, since both make the same library calls; the minima, %.4g s and %.4g s, are the "
              "better comparison here." % (mp / N * 1e6, mc / N * 1e6, min(t_py), min(t_c)))
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
