#!/usr/bin/env python3
"""Derive the kernel closed forms used in lib/kernel/kernel.c with sympy.

Run: python3 tools/derive_kernels.py
Prints, for each kernel, f' and f'' factored, the normalisations C_d from
exact integration over the support, the inflection points and sigma^2
(per-dimension variance, for the Dehnen & Aly convention).  Nothing in the
build or the tests runs this script; it is the record of where the
constants in the C code come from.
"""
import sympy as sp

q = sp.symbols('q', nonnegative=True)
t = 1 - q / 2

def norm(fpieces, d):
    """1/integral of C f over R^d, f given as [(expr, a, b), ...]."""
    surf = {1: 2, 2: 2 * sp.pi, 3: 4 * sp.pi}[d]
    tot = sum(sp.integrate(surf * e * q**(d - 1), (q, a, b)) for e, a, b in fpieces)
    return sp.nsimplify(sp.simplify(1 / tot)), tot

def var(fpieces, d, C):
    surf = {1: 2, 2: 2 * sp.pi, 3: 4 * sp.pi}[d]
    return sp.simplify(sum(sp.integrate(C * surf * e * q**(d + 1), (q, a, b)) for e, a, b in fpieces) / d)

def plus(x, n):
    return x**n

kernels = {
    'cubic': [(1 - sp.Rational(3, 2) * q**2 + sp.Rational(3, 4) * q**3, 0, 1),
              (sp.Rational(1, 4) * (2 - q)**3, 1, 2)],
    'quartic': [((sp.Rational(5, 2) - q)**4 - 5 * (sp.Rational(3, 2) - q)**4 + 10 * (sp.Rational(1, 2) - q)**4, 0, sp.Rational(1, 2)),
                ((sp.Rational(5, 2) - q)**4 - 5 * (sp.Rational(3, 2) - q)**4, sp.Rational(1, 2), sp.Rational(3, 2)),
                ((sp.Rational(5, 2) - q)**4, sp.Rational(3, 2), sp.Rational(5, 2))],
    'quintic': [((3 - q)**5 - 6 * (2 - q)**5 + 15 * (1 - q)**5, 0, 1),
                ((3 - q)**5 - 6 * (2 - q)**5, 1, 2),
                ((3 - q)**5, 2, 3)],
    'wendland-c2 (1D)': [(t**3 * (1 + sp.Rational(3, 2) * q), 0, 2)],
    'wendland-c2 (2D/3D)': [(t**4 * (1 + 2 * q), 0, 2)],
    'wendland-c4 (1D)': [(t**5 * (1 + sp.Rational(5, 2) * q + 2 * q**2), 0, 2)],
    'wendland-c4 (2D/3D)': [(t**6 * (1 + 3 * q + sp.Rational(35, 12) * q**2), 0, 2)],
    'wendland-c6 (1D)': [(t**7 * (1 + sp.Rational(7, 2) * q + sp.Rational(19, 4) * q**2 + sp.Rational(21, 8) * q**3), 0, 2)],
    'wendland-c6 (2D/3D)': [(t**8 * (1 + 4 * q + sp.Rational(25, 4) * q**2 + 4 * q**3), 0, 2)],
    'quadratic': [(sp.Rational(3, 16) * q**2 - sp.Rational(3, 4) * q + sp.Rational(3, 4), 0, 2)],
    'gaussian (truncated at 3)': [(sp.exp(-q**2), 0, 3)],
}

for name, pieces in kernels.items():
    print('==', name)
    for e, a, b in pieces:
        d1 = sp.factor(sp.diff(e, q))
        d2 = sp.factor(sp.diff(e, q, 2))
        print('  [%s, %s): f = %s' % (a, b, sp.factor(e)))
        print('      f\'  = %s' % d1)
        print('      f\'\' = %s' % d2)
        roots = [r for r in sp.solve(sp.diff(e, q, 2), q) if r.is_real and a <= r < b]
        for r in roots:
            print('      inflection q = %s = %.12g' % (r, float(r)))
    dims = (1,) if '(1D)' in name else (2, 3) if '(2D/3D)' in name else (1, 2, 3)
    for d in dims:
        C, tot = norm(pieces, d)
        s2 = var(pieces, d, 1 / tot)
        print('  d=%d: C = %s = %.17g   sigma^2 = %.17g  (support/(2 sigma) = %.6g)'
              % (d, C, float(C), float(s2), float(pieces[-1][2] / (2 * sp.sqrt(s2)))))
