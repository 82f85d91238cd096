/* sincos.h: the library's own sine and cosine of theta/2 on [0, pi/2], branch-free and inline, so that the per-mode path and the batch loop's vector lanes take the same bits (not installed). */
#ifndef SPHSTAB_SINCOS_H
#define SPHSTAB_SINCOS_H

#include <math.h>

/*
 * sin a and cos a for a in [0, pi/2] (a = theta/2 of a 1D mode, theta in
 * [0, pi]), the method of musl's and FreeBSD's __sin.c and __cos.c
 * (fdlibm's kernels):
 *
 *   a <= pi/4:  x = a, y = 0;
 *   a >  pi/4:  x + y = pi/2 - a to about 2^-106, with pio2_hi - a exact
 *               (Sterbenz: a is within a factor 2 of pio2_hi), then
 *               pio2_lo added by Fast2Sum (pio2_hi - a is 0 or at least
 *               2^-53 > pio2_lo), and sin a = cos(x + y), cos a = sin(x + y);
 *   sin(x + y) = x - ((z (y/2 - v r) - y) - v S1), z = x^2, v = z x,
 *               r = S2 + z S3 + ... (degree 13 odd polynomial, Remez on
 *               [-pi/4, pi/4], error below 2^-58);
 *   cos(x + y) = w + (((1 - w) - z/2) + (z R - x y)), w = 1 - z/2,
 *               R = C1 + z C2 + ... (degree 14 even polynomial, error
 *               below 2^-58), the compensated form of musl's __cos.c.
 *
 * Both kernels are evaluated on every input and the results selected (no
 * branch), so that a loop over lanes vectorises with the same operations
 * on every lane; IEEE operations only (no contraction into fused
 * multiply-adds under -std=c99), so the bits are the same on every machine
 * and in every vector width.
 *
 * The sine is odd and the cosine even in a exactly (both are formed at |a|
 * and the sine takes a's sign), so [-pi/2, pi/2] is served: the shell sums
 * at -theta are those at theta with S1 negated, bit for bit, as with
 * glibc's sin and cos.  Special cases: a = +-0 gives sin a = a and cos 1;
 * a = pio2_hi (theta = pi rounded) gives cos a = 6.123e-17, the correctly
 * rounded value.  Beyond pi/2 the results are not sin and cos (the callers
 * reduce theta to [0, pi] first).
 *
 * Accuracy: tests/test_sincos.c measures the largest error of each against
 * long double sinl and cosl on a dense sample of [0, pi/2] (every binade
 * of a from 2^-1074 up, uniform samples, the neighbourhoods of 0, pi/4
 * and pi/2) and holds it under SPHSTAB_SINCOS_ULPS (1 ulp; about 0.8 ulp
 * measured).  This replaces glibc's sin and cos of theta/2 on the 1D
 * paths: results move by at most that, in the last bit of sin and cos of
 * theta/2.
 */

static inline void sphstab__sincos_half(double a, double *sa, double *ca)
{
  const double pio2_hi = 1.57079632679489655800e+00, pio2_lo = 6.12323399573676603587e-17,
               pio4 = 0.785398163397448309616;
  const double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
               S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
               S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
               C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
               C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  double aa = fabs(a), d = pio2_hi - aa, hi = d + pio2_lo, lo = pio2_lo - (hi - d);
  int low = aa <= pio4;
  double x = low ? aa : hi, y = low ? 0.0 : lo;
  double z = x * x, w = z * z, v = z * x, r, R, hz, u, sn, cs;
  r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  sn = x - ((z * (0.5 * y - v * r) - y) - v * S1);
  R = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  hz = 0.5 * z;
  u = 1.0 - hz;
  cs = u + (((1.0 - u) - hz) + (z * R - x * y));
  *sa = copysign(low ? sn : cs, a);
  *ca = low ? cs : sn;
}

#endif
