/* roots.h: the cancellation-free roots of the per-mode quadratic, inline for the hot loops (not installed). */
#ifndef SPHSTAB_ROOTS_H
#define SPHSTAB_ROOTS_H

#include <math.h>

#include "core/internal.h"
#include "core/log1p.h"
#include "core/num.h"

/* The quadratic lambda^2 - 2B lambda + C, B = 1 + beta,
 * beta = (s dt^2 - r dt)/2, C = 1 - r dt (core/roots.c has the method and
 * the regimes of dt; these are the pieces of its ordinary regime, shared
 * with the batch loop so that both give the same bits). */

/* sqrt(s dt^2 + beta^2) when that is >= 0, else -sqrt(-(...)); overflow-safe. */
static inline double sphstab__signed_root(double sdt2, double beta)
{
  double ab = fabs(beta), as = sqrt(fabs(sdt2)), m = ab > as ? ab : as; /* fmax of finite values */
  double d, x, y;
  if (m == 0.0)
    return 0.0;
  x = beta / m;
  y = sdt2 / m / m;
  d = x * x + y;
  return d >= 0.0 ? m * sqrt(d) : -m * sqrt(-d);
}

/* |lambda_max| - 1 of a real pair from B, beta = B - 1, q = sqrt(D) >= 0,
 * r dt and s dt^2, without cancellation. */
static inline double sphstab__excess(double B, double beta, double q, double rdt, double sdt2)
{
  if (B >= 0.0)
    return beta >= 0.0 ? beta + q : (q - beta > 0.0 ? sdt2 / (q - beta) : 0.0);
  return 2.0 + beta <= 0.0 ? -(2.0 + beta) + q : (2.0 * rdt - sdt2 - 4.0) / (q + 2.0 + beta);
}

/* The ordinary regime's rate ln|lambda_max| / dt (s dt^2 and r dt
 * representable with full precision or 0: sphstab__rate decides); a
 * complex pair without damping (r dt = 0) skips the log1p, whose value
 * at +-0 is its argument. */
static inline double sphstab__rate_plain(double rdt, double sdt2, double dt)
{
  double beta = 0.5 * (sdt2 - rdt), B = 1.0 + beta, q = sphstab__signed_root(sdt2, beta);
  if (q >= 0.0)
    return sphstab__log1p(sphstab__excess(B, beta, q, rdt, sdt2)) / dt;
  if (rdt == 0.0)
    return 0.5 * -rdt / dt;
  return 0.5 * sphstab__log1p(-rdt) / dt;
}

/* 1 when (r dt, s dt^2) is in the ordinary regime. */
#define SPHSTAB__ROOTS_TINY 0x1p-960
#define SPHSTAB__ROOTS_HUGE 0x1p960
static inline int sphstab__roots_plain_ok(double sv, double rdt, double sdt2)
{
  double a = fabs(sdt2);
  return a <= SPHSTAB__ROOTS_HUGE && rdt <= SPHSTAB__ROOTS_HUGE && a - a == 0.0 && rdt - rdt == 0.0 &&
         !(sv != 0.0 && a < SPHSTAB__ROOTS_TINY);
}

/* Roots of lambda^2 - 2B lambda + C with B = 1 + (s dt^2 - r dt)/2,
 * C = 1 - r dt, by decreasing modulus (the larger may be infinite for a
 * huge dt), and the rate ln|lambda_max| / dt in *rate, accurate for every
 * representable dt (roots.c). */
SPHSTAB_HIDDEN void sphstab__roots(double r, double sv, double dt, double re[2], double im[2],
                                   double *rate);
/* The same, with ln|lambda| / dt of each root in ln (as accurate as the
 * rate: the smaller real root's from lambda_1 lambda_2 = C). */
SPHSTAB_HIDDEN void sphstab__roots_ln(double r, double sv, double dt, double re[2], double im[2],
                                      double *rate, double ln[2]);
/* The semi-discrete rate Re (-r + sqrt(r^2 + 4 s)) / 2 without overflow. */
SPHSTAB_HIDDEN double sphstab__semi(double r, double sv);
/* The two semi-discrete roots omega of omega^2 + r omega - s = 0 (wr + i
 * wi), without cancellation or overflow, the larger modulus first. */
SPHSTAB_HIDDEN void sphstab__semi_roots(double r, double sv, double wr[2], double wi[2]);
/* The dt limit at (r, s): 4 / (r + sqrt(r^2 - 4 s)) for s <= 0; +inf when
 * r = s = 0; 0 for s > 0. */
SPHSTAB_HIDDEN double sphstab__dt_limit(double r, double sv);

#endif
