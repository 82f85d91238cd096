/* roots.c: the cancellation-free roots of the per-mode quadratic of the leapfrog in every regime of dt, the semi-discrete rate and the dt limit. */
#include <math.h>

#include "core/num.h"
#include "core/roots.h"

/*
 * Leapfrog with the velocity of the viscous term lagged (docs/theory.md
 * sections 1 and 4, paper Eqs. A.29-A.42):
 *
 *   A = [[1 - r dt, s dt], [dt (1 - r dt), 1 + s dt^2]],
 *   lambda^2 - 2B lambda + C = 0,  B = 1 + beta,  beta = (s dt^2 - r dt)/2,
 *   C = 1 - r dt,  D = B^2 - C = s dt^2 + beta^2 (paper Eq. A.50).
 *
 * D is formed as s dt^2 + beta^2, not B^2 - C, so that it keeps its relative
 * accuracy when dt is small and B and C are both close to 1.  The root of
 * larger modulus is B + sign(B) sqrt(D), the other C divided by it (no
 * cancellation).  ln|lambda_max| is formed from |lambda_max| - 1, itself
 * rewritten without cancellation:
 *
 *   B > 0:  lambda - 1 = beta + sqrt(D) = s dt^2 / (sqrt(D) - beta) if beta < 0,
 *   B < 0:  |lambda| - 1 = -(2 + beta) + sqrt(D)
 *                        = (2 r dt - s dt^2 - 4) / (sqrt(D) + 2 + beta) if 2 + beta > 0,
 *   D < 0:  |lambda|^2 = C, ln|lambda| = log1p(-r dt) / 2,
 *
 * so ln|lambda_max| has a relative error of a few eps even when |lambda_max|
 * is within 1e-12 of 1.  sqrt(D) is computed as M sqrt((beta/M)^2 + ...)
 * with M = max(|beta|, sqrt|s| dt) so that beta^2 cannot overflow.
 */

/* Of real roots, ln|lambda| / dt of each: the larger's is the rate g, the
 * smaller's ln|C| / dt - g (lambda_1 lambda_2 = C = 1 - r dt exactly, so
 * nothing cancels near |lambda_2| = 1); -HUGE_VAL for a root 0. */
static void second_ln(double rdt, double dt, double g, double ln[2])
{
  ln[0] = g;
  ln[1] = rdt == 1.0 ? -HUGE_VAL : (rdt < 1.0 ? sphstab__log1p(-rdt) : log(rdt - 1.0)) / dt - g;
}

/* The regime of ordinary time steps: s dt^2 and r dt representable with
 * full precision (or exactly 0).  This is the formulation of the comment
 * at the top; the other two regimes factor dt out. */
static void roots_plain(double r, double sv, double dt, double re[2], double im[2], double *rate,
                        double ln[2])
{
  double rdt = r * dt, sdt2 = sv * dt * dt;
  double beta = 0.5 * (sdt2 - rdt), B = 1.0 + beta, C = 1.0 - rdt;
  double q = sphstab__signed_root(sdt2, beta);
  if (q >= 0.0) {
    double l1 = B >= 0.0 ? B + q : B - q;
    re[0] = l1;
    re[1] = l1 != 0.0 ? C / l1 : 0.0;
    im[0] = im[1] = 0.0;
    *rate = sphstab__log1p(sphstab__excess(B, beta, q, rdt, sdt2)) / dt;
    if (ln != NULL)
      second_ln(rdt, dt, *rate, ln);
  } else {
    re[0] = re[1] = B;
    im[0] = -q;
    im[1] = q;
    *rate = 0.5 * sphstab__log1p(-rdt) / dt;
    if (ln != NULL)
      ln[0] = ln[1] = *rate;
  }
}

/* Tiny dt (|s| dt^2 below 2^-960, where s dt^2 would lose its bits):
 * beta = dt b1 and sqrt(D) = dt q1 with b1 = (s dt - r)/2 and
 * q1 = sqrt(s + b1^2), so nothing of order dt^2 is formed; when
 * |lambda_max| - 1 = dt g, ln|lambda_max| / dt = g log1p(dt g) / (dt g).
 * As dt -> 0 the rate tends to the semi-discrete one, to a few eps. */
static void roots_tiny(double r, double sv, double dt, double re[2], double im[2], double *rate,
                       double ln[2])
{
  double b1 = 0.5 * (sv * dt - r), q1 = sphstab__signed_root(sv, b1), rdt = r * dt;
  double B = 1.0 + dt * b1, C = 1.0 - rdt;
  if (q1 >= 0.0) {
    double q = dt * q1, l1 = B >= 0.0 ? B + q : B - q, g;
    re[0] = l1;
    re[1] = l1 != 0.0 ? C / l1 : 0.0;
    im[0] = im[1] = 0.0;
    if (B >= 0.0) {
      g = b1 >= 0.0 ? b1 + q1 : (q1 - b1 > 0.0 ? sv / (q1 - b1) : 0.0);
      *rate = g * sphstab__log1p_ratio(dt * g);
    } else {
      /* r dt > 2: a root below -1 (damping overshoot), of order r dt. */
      *rate = sphstab__log1p(sphstab__excess(B, dt * b1, q, rdt, dt * (sv * dt))) / dt;
    }
    if (ln != NULL) {
      /* ln|C| / dt = -r log1p(-r dt) / (-r dt): no 1 / dt of a rounded 1. */
      ln[0] = *rate;
      ln[1] = rdt == 1.0
                  ? -HUGE_VAL
                  : (rdt < 1.0 ? -r * sphstab__log1p_ratio(-rdt) : log(rdt - 1.0) / dt) - *rate;
    }
  } else {
    re[0] = re[1] = B;
    im[0] = -dt * q1;
    im[1] = dt * q1;
    *rate = -0.5 * r * sphstab__log1p_ratio(-rdt);
    if (ln != NULL)
      ln[0] = ln[1] = *rate;
  }
}

/* Huge dt (|s| dt^2 or r dt above 2^960): lambda = dt^2 mu with
 * mu^2 - p mu + q e^2 = 0, e = 1/dt, p = s - r e + 2 e^2, q = e^2 - r e;
 * ln|lambda_max| = 2 ln dt + ln|mu_1|.  The larger root itself may not be
 * representable (re[0] is then infinite and the callers say so); its
 * logarithm, and so the rate, is. */
static void roots_huge(double r, double sv, double dt, double re[2], double im[2], double *rate,
                       double ln[2])
{
  double e = 1.0 / dt, pt = sv - r * e + 2.0 * e * e, qt = e * e - r * e;
  double half = 0.5 * pt, disc = sphstab__signed_root(-qt * e * e, half);
  if (disc >= 0.0) {
    double mu1 = half >= 0.0 ? half + disc : half - disc;
    re[0] = dt * dt * mu1;
    re[1] = mu1 != 0.0 ? qt / mu1 : 0.0;
    im[0] = im[1] = 0.0;
    *rate = (2.0 * log(dt) + log(fabs(mu1))) / dt;
    if (ln != NULL) {
      ln[0] = *rate;
      ln[1] = re[1] != 0.0 ? log(fabs(re[1])) / dt : -HUGE_VAL; /* qt / mu1: not near 1 */
    }
  } else {
    /* A complex pair: |lambda|^2 = C = 1 - r dt (then r dt < 1). */
    re[0] = re[1] = dt * dt * half;
    im[0] = -dt * dt * disc;
    im[1] = dt * dt * disc;
    *rate = 0.5 * sphstab__log1p(-r * dt) / dt;
    if (ln != NULL)
      ln[0] = ln[1] = *rate;
  }
}

void sphstab__roots_ln(double r, double sv, double dt, double re[2], double im[2], double *rate,
                       double ln[2])
{
  double rdt = r * dt, sdt2 = fabs(sv * dt * dt);
  if (sdt2 > SPHSTAB__ROOTS_HUGE || rdt > SPHSTAB__ROOTS_HUGE || !sphstab__finite(sdt2) || !sphstab__finite(rdt))
    roots_huge(r, sv, dt, re, im, rate, ln);
  else if (sv != 0.0 && sdt2 < SPHSTAB__ROOTS_TINY)
    roots_tiny(r, sv, dt, re, im, rate, ln);
  else
    roots_plain(r, sv, dt, re, im, rate, ln);
}

void sphstab__roots(double r, double sv, double dt, double re[2], double im[2], double *rate)
{
  sphstab__roots_ln(r, sv, dt, re, im, rate, NULL);
}

double sphstab__semi(double r, double sv)
{
  /* Re (-r + sqrt(r^2 + 4 s))/2 = 2 s / (r + sqrt(r^2 + 4 s)) when real;
   * where r^2 or 4 s would overflow, the root is formed as
   * M sqrt((r/M)^2 + 4 s/M^2) with M = max(r, 2 sqrt|s|). */
  double d;
  if (r <= 0x1p500 && fabs(sv) <= 0x1p1000) {
    d = r * r + 4.0 * sv;
    if (d >= 0.0) {
      double den = r + sqrt(d);
      return den > 0.0 ? 2.0 * sv / den : 0.0;
    }
    return -0.5 * r;
  } else {
    double M = fmax(r, 2.0 * sqrt(fabs(sv))), x = r / M;
    d = x * x + 4.0 * (sv / M) / M;
    return d >= 0.0 ? 2.0 * sv / (r + M * sqrt(d)) : -0.5 * r;
  }
}

void sphstab__semi_roots(double r, double sv, double wr[2], double wi[2])
{
  double M = fmax(r, 2.0 * sqrt(fabs(sv))), x, d;
  wr[0] = wr[1] = wi[0] = wi[1] = 0.0;
  if (M == 0.0)
    return;
  x = r / M;
  d = x * x + 4.0 * (sv / M) / M; /* (r^2 + 4 s) / M^2 */
  if (d >= 0.0) {
    double q = -0.5 * (r + M * sqrt(d)); /* the root of larger modulus, <= 0 */
    wr[0] = q;
    wr[1] = q != 0.0 ? -sv / q : 0.0;
  } else {
    double b = 0.5 * M * sqrt(-d);
    wr[0] = wr[1] = -0.5 * r;
    wi[0] = b;
    wi[1] = -b;
  }
}

double sphstab__dt_limit(double r, double sv)
{
  /* Jury conditions: |lambda| <= 1 iff s <= 0, 0 <= r dt <= 2 and
   * s dt^2 - 2 r dt + 4 >= 0, i.e. dt <= 4 / (r + sqrt(r^2 - 4 s)). */
  double d;
  if (sv > 0.0)
    return 0.0;
  d = r + hypot(r, 2.0 * sqrt(-sv));
  return d > 0.0 ? 4.0 / d : HUGE_VAL;
}
