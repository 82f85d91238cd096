#!/usr/bin/python3
"""numpy_map.py: the 400 x 400 growth-rate map of bench/bench_speed.c (h/dx 0.8..3.2 x theta in (0, pi]) vectorised with NumPy, for make bench.

Usage: numpy_map.py VALUES.bin [REPS] > TIMES.tsv
Maps once untimed (numpy's first calls and allocations), then REPS (5)
times timed; writes the map (400 x 400 float64, row-major: row = h/dx,
column = theta) to VALUES.bin so that bench_speed can compare it with the
library, and prints "numpy<TAB>median seconds<TAB>REPS" to stdout.
make bench runs it through bench_speed --numpy with REPS 1, once per
repetition between the library's methods, so that the NumPy median and
theirs are taken in the same span of the machine's load.

The same scene as bench_speed.c: cubic kernel (support 2h, C_1 = 2/3),
paper form, neighbour density, dx = m = K = 1, rho0 = 1.01, alpha = 0.5,
epsilon = 0.01, dt = 0.1.  The formulas are those of docs/theory.md
section 4, vectorised over theta (one array operation per shell), with
1 - cos = 2 sin^2 (no cancellation near theta = 0), and the roots of the
quadratic in the cancellation-free form of lib/analysis/amplify.c (ordinary dt).
"""
import sys
import time

import numpy as np

N = 400
REPS = 5


def cubic(q):
    """f, f', f'' of the M4 cubic (support 2) at q (array), 0 outside."""
    f1 = np.where(q < 1, q * (2.25 * q - 3.0), -0.75 * (2 - q) ** 2)
    f2 = np.where(q < 1, 4.5 * q - 3.0, 1.5 * (2 - q))
    inside = q < 2
    return np.where(inside, f1, 0.0), np.where(inside, f2, 0.0)


def row(hdx, theta):
    dx, m, K, rho0, alpha, eps, dt = 1.0, 1.0, 1.0, 1.01, 0.5, 0.01, 0.1
    h = hdx * dx
    x = 2.0 * hdx
    n = int(np.floor(x * (1 + 4 * 2.220446049250313e-16)))
    j = np.arange(1, n + 1, dtype=float)
    on_edge = np.abs(j - x) <= 4 * 2.220446049250313e-16 * x
    q = np.where(on_edge, 2.0, j * dx / h)
    f1, f2 = cubic(np.where(on_edge, 2.0 - 1e-300, q))  # the inner limit on the edge ...
    f1 = np.where(on_edge, 0.5 * f1, f1)  # ... halved
    f2 = np.where(on_edge, 0.5 * f2, f2)
    c1 = (2.0 / 3.0) / h
    w1 = c1 / h * f1
    w2 = c1 / (h * h) * f2
    u = j * dx
    vis = h * u * w1 / (u * u + eps * h * h)
    rho = m / dx
    T = -K * ((rho - rho0) / rho)
    c = np.sqrt(K * rho0) / rho
    g = -K * rho0 / rho**2 / rho**2
    aK = 2.0 * m * T / rho**2
    aP = -2.0 * g * rho * rho
    aV = 2.0 * m * alpha * c / rho
    half = 0.5 * np.outer(j, theta)  # shells x theta
    sj = np.sin(half)
    cj = np.cos(half)
    vers = 2.0 * sj * sj
    kern = w2 @ vers
    s1 = w1 @ (2.0 * sj * cj)
    visc = -(vis @ vers)
    s = aK * kern + aP * s1 * np.sin(theta)
    r = aV * visc
    rdt = r * dt
    sdt2 = s * dt * dt
    beta = 0.5 * (sdt2 - rdt)
    B = 1.0 + beta
    D = sdt2 + beta * beta
    q = np.sqrt(np.abs(D))
    # |lambda_max| - 1 without cancellation (lib/analysis/amplify.c, B >= 0 here).
    dm = np.where(beta >= 0, beta + q, sdt2 / np.where(q - beta > 0, q - beta, 1.0))
    real = np.log1p(dm) / dt
    cplx = 0.5 * np.log1p(-rdt) / dt
    return np.where(D >= 0, real, cplx)


def numpy_map(hdx, theta):
    out = np.empty((N, N))
    for i in range(N):
        out[i] = row(hdx[i], theta)
    return out


def main():
    argv = sys.argv
    if (len(argv) not in (2, 3) or argv[1].startswith("-")
            or (len(argv) == 3 and not (argv[2].isdigit() and int(argv[2]) > 0))):
        sys.stderr.write("usage: numpy_map.py VALUES.bin [REPS]\n")
        return 2
    reps = int(argv[2]) if len(argv) == 3 else REPS
    hdx = 0.8 + 2.4 * np.arange(N) / (N - 1)
    theta = np.pi * (np.arange(N) + 1) / N
    out = numpy_map(hdx, theta)  # untimed
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        out = numpy_map(hdx, theta)
        times.append(time.perf_counter() - t0)
    out.astype(np.float64).tofile(argv[1])
    print("numpy\t%.9g\t%d" % (float(np.median(times)), reps))
    return 0


if __name__ == "__main__":
    sys.exit(main())
