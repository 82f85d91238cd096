/* num.h: the ground floor's numeric helpers: finiteness, exact powers of two, the units' exponents, the round-off rule, the way out of the scene's units, theta's domain (not installed). */
#ifndef SPHSTAB_NUM_H
#define SPHSTAB_NUM_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "core/internal.h"
#include "core/log1p.h"

/* 1 if x is finite (x - x is NaN for NaN and infinities). */
static inline int sphstab__finite(double x) { return x - x == 0.0; }
/* 1 if x is finite and > 0 (a NaN fails both comparisons). */
static inline int sphstab__positive(double x) { return x > 0.0 && x <= DBL_MAX; }
/* 1 if the n entries of a and the n of b are all finite: x - x is 0 for a
 * finite x and NaN for any other, and a NaN stays in the sum (one test,
 * without a branch per entry). */
static inline int sphstab__finite_pair(int n, const double *a, const double *b)
{
  double z = 0.0;
  int i;
  SPHSTAB__UNROLL(9)
  for (i = 0; i < n; i++)
    z += (a[i] - a[i]) + (b[i] - b[i]);
  return z == 0.0;
}
/* 1 if x is a normal double (not 0, subnormal, infinite or NaN). */
static inline int sphstab__normal(double x)
{
  return x - x == 0.0 && fabs(x) >= 2.2250738585072014e-308;
}

/* fmax(top, |x|) for a top that is not NaN (a running maximum of
 * magnitudes from 0): the same value for every x, a NaN x included (fmax
 * ignores it, the comparison is false), without fmax's library call. */
static inline double sphstab__absmax(double top, double x)
{
  double a = fabs(x);
  return a > top ? a : top;
}

/* log1p(x) / x, 1 at x = 0: ln|lambda| / dt = g L(dt g) when |lambda| - 1 = dt g. */
static inline double sphstab__log1p_ratio(double x)
{
  return x == 0.0 ? 1.0 : sphstab__log1p(x) / x;
}

/* ln|1 + mu| for mu = x + i y, accurate when mu is small. */
static inline double sphstab__log1p_abs(double x, double y)
{
  return 0.5 * sphstab__log1p(2.0 * x + (x * x + y * y));
}

/* The double 2^e built from its bits, for -1022 <= e <= 1023. */
static inline double sphstab__pow2(long long e)
{
  uint64_t b = (uint64_t)(e + 1023) << 52;
  double p;
  memcpy(&p, &b, sizeof p);
  return p;
}

/* ldexp(x, e) and ilogb(x) without the library calls on the common path:
 * x times sphstab__pow2(e) when -1022 <= e <= 1023 (one correctly rounded
 * multiplication by an exact power of two, which is ldexp's result,
 * subnormal and overflowing results included); the exponent field of a
 * normal x.  The libm calls elsewhere. */
static inline double sphstab__ldexp(double x, int e)
{
  if (e >= -1022 && e <= 1023)
    return x * sphstab__pow2(e);
  return ldexp(x, e);
}

static inline int sphstab__ilogb(double x)
{
  uint64_t b;
  int f;
  memcpy(&b, &x, sizeof b);
  f = (int)((b >> 52) & 0x7ff);
  return f != 0 && f != 0x7ff ? f - 1023 : ilogb(x);
}

/* The time unit's exponent ec of a scene with length and mass exponents
 * ea, eb (scene.c): c^2 = 2^excess K rho0 / rho^2 with rho about m / dx^d
 * (excess the EOS's, an integer that does not depend on the units: 0 for
 * the linear EOS), so lc2 is about 2 log2 c in the length and mass units,
 * and ec = ea - floor(lc2 / 2), so that scaling the inputs by powers of
 * two shifts ec by exactly the time unit's power. */
static inline int sphstab__unit_ec(int ea, int eb, int d, double rho0, double bulk_modulus,
                                   int excess)
{
  int lc2 = sphstab__ilogb(bulk_modulus) + sphstab__ilogb(rho0) - 2 * (eb - d * ea) + excess;
  return ea - (lc2 >= 0 ? lc2 / 2 : -((1 - lc2) / 2));
}

/* Tolerance factor for deciding that a sum of n terms is zero to round-off:
 * |sum| <= sphstab__zero_tol(n) * sum |terms|. */
SPHSTAB_HIDDEN double sphstab__zero_tol(size_t n);

/* The determinant of the 3 x 3 row-major a, by its first row's
 * cofactors. */
static inline double sphstab__det3(const double *a)
{
  return a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
         a[2] * (a[3] * a[7] - a[4] * a[6]);
}

/* The Frobenius norm of the n x n matrix a, scaled by its largest entry
 * (a power of two: exact) so that the squares neither overflow nor
 * underflow; a non-finite or zero largest entry is returned as it is. */
SPHSTAB_HIDDEN double sphstab__frob(int n, const double *a);

/* The answer x, in scene units, times 2^e (the power of the unit it
 * carries): SPHSTAB_OK with the result in *out when it is 0 or a normal
 * double, SPHSTAB_EDOM when it over- or underflows (not representable). */
SPHSTAB_HIDDEN int sphstab__unscale(double x, int e, double *out);

/* sphstab__unscale by a precomputed power of two scale = 2^e (exact: the
 * product is correctly rounded, so it equals ldexp(x, e) wherever that is
 * a normal double); scale 0 falls back to sphstab__unscale(x, e). */
static inline int sphstab__unscale_by(double x, double scale, int e, double *out)
{
  double y;
  if (scale == 0.0)
    return sphstab__unscale(x, e, out);
  if (x == 0.0) {
    *out = x;
    return SPHSTAB_OK;
  }
  y = x * scale;
  if (!(fabs(y) >= 2.2250738585072014e-308 && y - y == 0.0))
    return SPHSTAB_EDOM;
  *out = y;
  return SPHSTAB_OK;
}

/* theta of a 1D mode reduced to [0, pi] (the analysis is even and 2 pi
 * periodic), unchanged when it is there already; theta must be finite. */
SPHSTAB_HIDDEN double sphstab__reduce_theta_far(double theta);
static inline double sphstab__reduce_theta(double theta)
{
  return theta >= 0.0 && theta <= SPHSTAB__PI ? theta : sphstab__reduce_theta_far(theta);
}

/* 1 if theta is finite and in [0, pi]. */
static inline int sphstab__theta_ok(double theta) { return theta >= 0.0 && theta <= SPHSTAB__PI; }

/* Index of (a, b) in a packed symmetric 3x3 matrix. */
static inline int sphstab__pk(int a, int b)
{
  static const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
  return idx[a][b];
}

#endif
