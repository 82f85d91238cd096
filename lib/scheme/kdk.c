/* kdk.c: kick-drift-kick velocity Verlet as an integrator row: the roots of its cubic in every regime of dt, its dt limit and Jury indicator, and its general path. */
#include <complex.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <string.h>

#include "core/eig.h"
#include "core/num.h"
#include "core/roots.h"
#include "scheme/integrators.h"

/*
 * docs/theory.md, "The time integrators".  KDK predicts the velocity of
 * the viscous term, vt = v + (dt/2) ap, a = a(x, vt, w), then kicks and
 * drifts as the leapfrog (v' = v + dt a, x' = x + dt chi v', w' = w +
 * dt p.v', ap' = a) on the state (v^{n-1/2}, x^n[, w^n], a^{n-1}): the
 * leapfrog's matrix with the stored acceleration (leapfrog.c).  A
 * decoupled pair (r, s) has
 *
 *   lambda^3 - (2 + s dt^2 - 3 r dt / 2) lambda^2 + (1 - 2 r dt) lambda + r dt / 2,
 *
 * stable for s <= 0, r >= 0 while dt <= 2 / (r + sqrt(r^2 - s)): a root
 * crosses the unit circle only at lambda = 1 (s = 0), at -1
 * (s dt^2 - 4 r dt + 4 = 0), or as a complex pair e^{+-i phi} with the
 * third root -r dt / 2, which needs r dt (1 + r dt / 2 - s dt^2 / 2) = 0:
 * never for r > 0 >= s.  Without viscosity KDK is the leapfrog exactly
 * (with an extra root 0).
 *
 * Accuracy: lambda = 1 + mu with mu from the cubic in mu when |s| dt^2 and
 * r dt are at most 1 (mu ~ dt omega keeps its relative accuracy as
 * dt -> 0; below |s| dt^2 = 1e-6 as 1 + dt nu, nothing of order dt^2
 * formed), and ln|lambda| as log1p(2 Re mu + |mu|^2) / 2: a few eps
 * relative to |mu|, except that a nearly neutral oscillation
 * (2 Re mu ~ -|mu|^2) loses a factor 1 / |mu|^2, except that a complex
 * pair at r dt <= 1e-3 has its modulus from the product of the roots
 * (kdk_damped: a few eps of its damping, negative for every r > 0); above 2^900 the cubic is
 * scaled by a power of two (the rate from the logarithms, as the
 * leapfrog's).  The cubic's roots come from the small QR (core/hqr.c) on
 * its companion and up to three Newton steps on the cubic itself.  The general
 * path: the 3d roots nu of the cubic matrix polynomial of general_roots,
 * each refined by the pair of its eigenvector (general.c).
 */

typedef double complex cplx;

#ifndef M_LN2
#define M_LN2 0.69314718055994530942
#endif

/* ln|1 + mu|, accurate when mu is small. */
static double ln1p_abs(cplx mu) { return sphstab__log1p_abs(creal(mu), cimag(mu)); }

/* The roots of the monic cubic z^3 + c2 z^2 + c1 z + c0 (real coefficients)
 * into z[3]: the QR on the companion, then Newton on the cubic (at most
 * three steps, each kept only when it lowers |value|).  0 on success. */
static int cubic_roots(double c2, double c1, double c0, cplx z[3])
{
  double m[9] = {0.0, 1.0, 0.0, 0.0, 0.0, 1.0, -c0, -c1, -c2}, wr[3], wi[3];
  int i, it;
  /* Row-major m read as column-major is its transpose: same eigenvalues. */
  if (sphstab__geev(3, m, wr, wi) != SPHSTAB_OK)
    return -1;
  for (i = 0; i < 3; i++) {
    cplx x = wr[i] + wi[i] * (cplx)I;
    cplx f = ((x + c2) * x + c1) * x + c0;
    for (it = 0; it < 3 && f != 0.0; it++) {
      cplx df = (3.0 * x + 2.0 * c2) * x + c1, xn, fn;
      if (df == 0.0)
        break;
      xn = x - f / df;
      if (wi[i] == 0.0)
        xn = creal(xn); /* a real root stays real */
      fn = ((xn + c2) * xn + c1) * xn + c0;
      if (!(cabs(fn) < cabs(f)))
        break;
      x = xn;
      f = fn;
    }
    z[i] = x;
  }
  return 0;
}

/* KDK at tiny dt (|s| dt^2 <= 1e-6 and r dt <= 1e-3): lambda = 1 + dt nu
 * with dt nu^3 + c2 nu^2 + (r - 2 s dt) nu - s = 0, c2 = 1 - s dt^2 + 3 r dt / 2
 * (the mu-cubic divided by dt^2, so nothing of order dt^2 is lost).  The
 * two roots of order omega start from the quadratic (the cubic term is
 * dt nu^3, relatively dt |omega| smaller) by the stable formula and are
 * polished by Newton on the cubic; the third is -c2 / dt minus the other
 * two (the sum of the roots).  ln|lambda| / dt = g log1p(2 dt g) / (2 dt g)
 * with g = Re nu + dt |nu|^2 / 2. */
static void kdk_tiny(double r, double sv, double dt, double *re, double *im, double *rate,
                     double *ln)
{
  double c2 = 1.0 - sv * dt * dt + 1.5 * r * dt, c1 = r - 2.0 * sv * dt, c0 = -sv;
  double disc = c1 * c1 - 4.0 * c2 * c0, best = -HUGE_VAL;
  cplx nu[2];
  int i, it;
  if (disc >= 0.0) {
    double q = -0.5 * (c1 + (c1 >= 0.0 ? sqrt(disc) : -sqrt(disc)));
    nu[0] = q / c2;
    nu[1] = q != 0.0 ? c0 / q : 0.0;
  } else {
    nu[0] = (-c1 + sqrt(-disc) * (cplx)I) / (2.0 * c2);
    nu[1] = conj(nu[0]);
  }
  for (i = 0; i < 2; i++) {
    cplx x = nu[i], f = ((dt * x + c2) * x + c1) * x + c0;
    for (it = 0; it < 8 && f != 0.0; it++) {
      cplx df = (3.0 * dt * x + 2.0 * c2) * x + c1, xn, fn;
      if (df == 0.0)
        break;
      xn = x - f / df;
      if (disc >= 0.0)
        xn = creal(xn);
      fn = ((dt * xn + c2) * xn + c1) * xn + c0;
      if (!(cabs(fn) < cabs(f)))
        break;
      x = xn;
      f = fn;
    }
    nu[i] = x;
  }
  for (i = 0; i < 2; i++) {
    double g =
        creal(nu[i]) + 0.5 * dt * (creal(nu[i]) * creal(nu[i]) + cimag(nu[i]) * cimag(nu[i]));
    double l = g * sphstab__log1p_ratio(2.0 * dt * g);
    best = fmax(best, l);
    if (ln != NULL)
      ln[i] = l;
    re[i] = 1.0 + dt * creal(nu[i]);
    im[i] = dt * cimag(nu[i]);
  }
  /* The third root, lambda = 1 + dt nu3 = 1 - c2 - dt (nu1 + nu2), near -r dt / 2. */
  re[2] = 1.0 - c2 - dt * creal(nu[0] + nu[1]);
  im[2] = 0.0;
  if (ln != NULL)
    ln[2] = re[2] != 0.0 ? log(fabs(re[2])) / dt : -HUGE_VAL;
  *rate = best;
}

/* KDK at huge dt (|s| dt^2 or r dt above 2^900): lambda = L nu with L a
 * power of two near max(|s| dt^2, r dt), the cubic's coefficients scaled
 * by L, L^2, L^3 without forming s dt^2; ln|lambda| = ln L + ln|nu|.  The
 * roots far below L underflow to 0 (only the largest matters for the
 * rate; the others are reported as L nu, which may be 0). */
static int kdk_huge(double r, double sv, double dt, double *re, double *im, double *rate,
                    double *ln)
{
  int es = sv != 0.0 ? ilogb(sv) + 2 * ilogb(dt) : INT_MIN / 2;
  int er = r != 0.0 ? ilogb(r) + ilogb(dt) : INT_MIN / 2, e = es > er ? es : er;
  double sig = ldexp(sv * ldexp(dt, -ilogb(dt)) * ldexp(dt, -ilogb(dt)), 2 * ilogb(dt) - e);
  double alp = ldexp(r * ldexp(dt, -ilogb(dt)), ilogb(dt) - e), iL = ldexp(1.0, -e);
  double best = -HUGE_VAL;
  cplx z[3];
  size_t i;
  /* lambda^3 - (2 + sigma - 3 alpha / 2) lambda^2 + (1 - 2 alpha) lambda + alpha / 2, over L^3. */
  if (cubic_roots(-(2.0 * iL + sig - 1.5 * alp), (iL - 2.0 * alp) * iL, 0.5 * alp * iL * iL, z) !=
      0)
    return -1;
  for (i = 0; i < 3; i++) {
    double l = z[i] != 0.0 ? ((double)e * M_LN2 + log(cabs(z[i]))) / dt : -HUGE_VAL;
    best = fmax(best, l);
    if (ln != NULL)
      ln[i] = l;
    re[i] = ldexp(creal(z[i]), e);
    im[i] = ldexp(cimag(z[i]), e);
  }
  *rate = best;
  return 0;
}

/* The damped pair at small r dt (alpha = r dt <= 1e-3, |s| dt^2 <= 8):
 * where the roots re, im (3) hold a complex pair and a real root, the
 * pair's ln|lambda| / dt and the real root from the product of the roots,
 * |lambda|^2 rho = -alpha / 2, written without cancellation.  The cubic is
 * lambda q0(lambda) + (alpha / 2)(3 lambda - 1)(lambda - 1), q0 = lambda^2
 * - (2 + sigma) lambda + 1, so its real root rho = -(alpha / 2)(1 + alpha
 * e) with
 *
 *   e = (1 + alpha e)(1 - sigma / 2 - rho) / q0(rho),
 *
 * a fixed point that contracts by about alpha (from e = 1 - sigma / 2,
 * the first order), and |lambda|^2 = 1 / (1 + alpha e): ln|lambda| / dt =
 * -(r e / 2) log1p(alpha e) / (alpha e), negative for every r > 0 however
 * small (from the roots themselves 2 Re mu + |mu|^2 is -alpha (2 - sigma)
 * plus the round-off of mu, a few eps |mu|, which wins below alpha ~
 * 1e-17).  Rewrites re[2] (the real root, moved there), ln (3) and *rate;
 * nothing when there is no complex pair. */
static void kdk_damped(double r, double sv, double dt, double *re, double *im, double *ln,
                       double *rate)
{
  double a = r * dt, sg = sv * dt * dt, e = 1.0 - 0.5 * sg, rho = -0.5 * a, t;
  int i, k = -1, it;
  if (!(a <= 1e-3) || !(fabs(sg) <= 8.0))
    return;
  for (i = 0; i < 3; i++)
    if (im[i] == 0.0)
      k = k < 0 ? i : 3; /* the one real root (3: more than one) */
  if (k < 0 || k > 2)
    return;
  for (it = 0; it < 40; it++) {
    double en;
    rho = -0.5 * a * (1.0 + a * e);
    en = (1.0 + a * e) * (1.0 - 0.5 * sg - rho) / (1.0 - (2.0 + sg) * rho + rho * rho);
    if (en == e)
      break;
    e = en;
  }
  if (k != 2) {
    t = re[k], re[k] = re[2], re[2] = t;
    t = im[k], im[k] = im[2], im[2] = t;
    t = ln[k], ln[k] = ln[2], ln[2] = t;
  }
  re[2] = rho;
  ln[0] = ln[1] = -0.5 * r * e * sphstab__log1p_ratio(a * e);
  ln[2] = rho != 0.0 ? log(-rho) / dt : -HUGE_VAL;
  *rate = fmax(ln[0], ln[2]);
}

/* KDK: the three roots and the rate. */
static size_t roots(const sphstab__integrator_type *it, double r, double sv, double dt, double *re,
                    double *im, double *rate, double *ln)
{
  double alpha = r * dt, sigma = sv * dt * dt, best = -HUGE_VAL, l[3];
  cplx z[3];
  size_t i;
  int mu_form;
  (void)it;
  if (r == 0.0) {
    /* KDK without viscosity is the leapfrog (a^n does not depend on the
     * predicted velocity), with the stored acceleration's root 0. */
    sphstab__roots_ln(r, sv, dt, re, im, rate, ln);
    re[2] = im[2] = 0.0;
    if (ln != NULL)
      ln[2] = -HUGE_VAL;
    return 3;
  }
  if (!sphstab__finite(sigma) || fabs(sigma) > 0x1p900 || !(alpha <= 0x1p900)) {
    if (kdk_huge(r, sv, dt, re, im, rate, ln) != 0) {
      *rate = SPHSTAB__NAN;
      return 0;
    }
    return 3;
  }
  if (alpha <= 1e-3 && fabs(sigma) <= 1e-6) {
    kdk_tiny(r, sv, dt, re, im, rate, l);
    kdk_damped(r, sv, dt, re, im, l, rate);
    if (ln != NULL)
      memcpy(ln, l, sizeof l);
    return 3;
  }
  /* lambda = 1 + mu where |s| dt^2 and r dt are at most 1:
   * mu^3 + (1 - sigma + 3 alpha / 2) mu^2 + (alpha - 2 sigma) mu - sigma;
   * lambda itself beyond. */
  mu_form = alpha <= 1.0 && fabs(sigma) <= 1.0;
  if ((mu_form
           ? cubic_roots(1.0 - sigma + 1.5 * alpha, alpha - 2.0 * sigma, -sigma, z)
           : cubic_roots(-(2.0 + sigma - 1.5 * alpha), 1.0 - 2.0 * alpha, 0.5 * alpha, z)) != 0) {
    *rate = SPHSTAB__NAN;
    return 0;
  }
  for (i = 0; i < 3; i++) {
    l[i] = (mu_form ? ln1p_abs(z[i]) : log(cabs(z[i]))) / dt;
    best = fmax(best, l[i]);
    re[i] = (mu_form ? 1.0 : 0.0) + creal(z[i]);
    im[i] = cimag(z[i]);
  }
  *rate = best;
  kdk_damped(r, sv, dt, re, im, l, rate);
  if (ln != NULL)
    memcpy(ln, l, sizeof l);
  return 3;
}

/* The general path (general.c): lambda = 1 + dt nu with
 * dt nu^3 I + nu^2 (I + 3 dt Rc / 2 - dt^2 Mc) + nu (Rc - 2 dt Mc) - Mc = 0
 * (the characteristic polynomial on the state (v, q, ap), q the
 * acceleration's part from the positions, divided by dt^2: the pair's
 * cubic of kdk_tiny with Rc and Mc), each root refined by its pair;
 * beyond 2^900 the scaled form. */
static int general_roots(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                         double *re, double *im, double *rate_out)
{
  double P[27];
  int d = md->d, i;
  for (i = 0; i < d * d; i++) {
    double id = (i % (d + 1)) == 0 ? 1.0 : 0.0;
    P[i] = -md->Mc[i];
    P[d * d + i] = md->Rc[i] - 2.0 * dt * md->Mc[i];
    P[2 * d * d + i] = id + 1.5 * dt * md->Rc[i] - dt * dt * md->Mc[i];
  }
  return sphstab__general_nu(it, md, dt, 1.5, 3, P, dt, re, im, rate_out);
}

static double limit(const sphstab__integrator_type *it, double r, double sv)
{
  double den;
  (void)it;
  if (sv > 0.0)
    return 0.0;
  den = r + hypot(r, sqrt(-sv));
  return den > 0.0 ? 2.0 / den : HUGE_VAL;
}

/* s dt^2 - 4 r dt + 4: negative exactly where a root lies below -1. */
static double jury(const sphstab__integrator_type *it, double r, double sv, double dt)
{
  (void)it;
  return sv * dt * dt - 4.0 * r * dt + 4.0;
}

/* The row: the leapfrog's state with the stored acceleration, its matrix,
 * the cubic's roots, and the crossing of -1 at cross = 4. */
/* clang-format off */
const sphstab__integrator_type sphstab__kdk = {
    .name = "kdk", .copies = 1, .accel = 1, .nneutral = 1, .neutral = {1.0},
    .matrix = sphstab__kick_drift_matrix, .npair = 3, .roots = roots, .rate = sphstab__roots_rate,
    .dt_limit = limit, .jury = jury, .general_roots = general_roots,
    SPHSTAB__CROSSING_ROW(4.0)};
/* clang-format on */
