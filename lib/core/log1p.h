/* log1p.h: the library's own log1p, branch-free and inline, so that the per-mode path and the batch loop's vector lanes take the same bits (not installed). */
#ifndef SPHSTAB_LOG1P_H
#define SPHSTAB_LOG1P_H

#include <math.h>
#include <stdint.h>
#include <string.h>

/*
 * ln(1 + x), the method of FreeBSD's and musl's s_log1p.c (fdlibm):
 *
 *   u = 1 + x rounded, u = 2^k m with m in [sqrt(2)/2, sqrt(2)), f = m - 1
 *   (exact), and c = (x - (u - 1)) / u (or (1 - (u - x)) / u for k >= 2)
 *   the first-order correction for the rounding of u (0 for k >= 54);
 *   for -0.2929 < x < 0.4142 (k = 0) f = x and c = 0 directly;
 *   ln(1 + f) = f - hfsq + s (hfsq + R(z)), s = f / (2 + f), z = s^2,
 *   hfsq = f^2 / 2, R the degree-14 even polynomial of fdlibm (Lg1..Lg7,
 *   Remez on [0, 0.1716], error below 2^-58.45);
 *   log1p(x) = k ln2_hi + (f - hfsq + s (hfsq + R) + (k ln2_lo + c)),
 *   ln2_hi with its low 32 bits zero, so that k ln2_hi is exact.
 *
 * One branch, k = 0 or not, which scalar code takes and a loop over
 * lanes if-converts (every operation is safe to compute on either side:
 * the library is built with -fno-trapping-math), so such a loop
 * vectorises with the same operations on each lane's side; the exponent is split off with 64-bit
 * integer operations only (no int64 -> double conversion, which AVX2
 * lacks: k is rebuilt as a double from its bits).
 *
 * Special cases: x = -1 gives -inf, x < -1 and NaN give NaN, +inf gives
 * +inf, -0 gives -0, and a tiny or subnormal x gives x.
 *
 * Accuracy: below 1 ulp (fdlibm's bound); tests/test_log1p.c measures the
 * largest error against long double log1pl on a dense sample of
 * (-1, 2^1023] and holds it under SPHSTAB_LOG1P_ULPS.  This replaces
 * glibc's log1p on the rate path: results move by at most that, and are
 * the same on every machine and in every vector width (IEEE operations
 * only, no contraction into fused multiply-adds under -std=c99).
 */

static inline double sphstab__log1p(double x)
{
  const double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  const double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01,
               Lg3 = 2.857142874366239149e-01, Lg4 = 2.222219843214978396e-01,
               Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
               Lg7 = 1.479819860511658591e-01;
  double u = 1.0 + x, m, dk = 0.0, f = x, c = 0.0, hfsq, s, z, w, R, y, kd;
  uint64_t iu, ih, im, ik;
  if (!((x < 0.41421356237309503) & (x > -0.2928932188134524))) {
    memcpy(&iu, &u, sizeof iu);
    /* u = 2^k m, m in [sqrt(2)/2, sqrt(2)): ih's exponent field is k + 1023. */
    ih = iu + (UINT64_C(0x3ff0000000000000) - UINT64_C(0x3fe6a09e00000000));
    im = iu - (ih & UINT64_C(0xfff0000000000000)) + UINT64_C(0x3ff0000000000000);
    memcpy(&m, &im, sizeof m);
    ik = (ih >> 52) | UINT64_C(0x4330000000000000); /* 2^52 + k + 1023 */
    memcpy(&kd, &ik, sizeof kd);
    dk = kd - (4503599627370496.0 + 1023.0);
    c = dk >= 2.0 ? 1.0 - (u - x) : x - (u - 1.0);
    c = c / u; /* (u = 0 only at x = -1, selected below) */
    c = dk < 54.0 ? c : 0.0;
    f = m - 1.0;
  }
  hfsq = 0.5 * f * f;
  s = f / (2.0 + f);
  z = s * s;
  w = z * z;
  R = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7))) + w * (Lg2 + w * (Lg4 + w * Lg6));
  y = s * (hfsq + R) + (dk * ln2_lo + c) - hfsq + f + dk * ln2_hi;
  /* -1, below -1 and NaN, +inf (u's bits are no number there). */
  y = x == -1.0 ? -HUGE_VAL : y;
  y = ((x < -1.0) | (x != x)) ? (double)NAN : y;
  return ((x == HUGE_VAL) | (x == 0.0)) ? x : y; /* +inf, and -0 keeps its sign */
}

#endif
