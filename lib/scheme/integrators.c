/* schemes.c: the time integrators (leapfrog, KDK, PEC) of one mode: amplification matrices, roots, rates, dt limits. */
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
 * docs/theory.md, "The time integrators".  A mode of the linearised scheme
 * is the semi-discrete system
 *
 *   dv/dt = a = -R v + Kx x + Nw w,   dx/dt = chi v,   dw/dt = p.v,
 *
 * (w = -i drho for continuity density, absent otherwise; chi the XSPH
 * factor), y = (v, x[, w]) with dy/dt = F y.  The three integrators, with
 * one force evaluation per step (the viscosity at the velocity given):
 *
 *   LEAPFROG  v' = v + dt a(x, v, w),  x' = x + dt chi v',  w' = w + dt p.v';
 *             state (v^{n-1/2}, x^n[, w^n]);
 *   KDK       vt = v + (dt/2) ap,  a = a(x, vt, w),  v' = v + dt a,
 *             x' = x + dt chi v',  w' = w + dt p.v',  ap' = a;
 *             state (v^{n-1/2}, x^n[, w^n], a^{n-1});
 *   PEC       yh' = y + (dt/2) F yh,  y' = y + dt F yh';
 *             state (y^n, y^{n-1/2}).
 *
 * Every scheme reduces to the pair (v, q) with q = Kx x + Nw w, because the
 * acceleration sees x and w only through q and dq/dt = S v with
 * S = chi Kx + Nw p^T (summation: chi M): the eigenvalues are those of the
 * scheme on (v, q) with (R, S) plus neutral ones for the part of (x, w)
 * that q does not see (continuity: lambda = 1 for the leapfrog and KDK,
 * 1 and 0 for PEC).  A decoupled mode (1D, or a direction along which R
 * and S diagonalise together) is then the scalar scheme of (r, s):
 *
 *   LEAPFROG  lambda^2 - (2 + s dt^2 - r dt) lambda + (1 - r dt)          (amplify.c)
 *   KDK       lambda^3 - (2 + s dt^2 - 3 r dt / 2) lambda^2 + (1 - 2 r dt) lambda + r dt / 2
 *   PEC       lambda^2 - (1 + 3 z / 2) lambda + z / 2 for each root z = dt omega of
 *             omega^2 + r omega - s = 0 (PEC's blocks are polynomials in F)
 *
 * Stability, for s <= 0 and r >= 0 (s > 0 grows for every dt under every
 * integrator: the root near 1 is 1 + dt omega with omega > 0 the growing
 * root of the semi-discrete system):
 *
 *   LEAPFROG  dt <= 4 / (r + sqrt(r^2 - 4 s))  (the Jury conditions);
 *   KDK       dt <= 2 / (r + sqrt(r^2 - s)): a root crosses the unit circle
 *             only at lambda = 1 (s = 0), at -1 (s dt^2 - 4 r dt + 4 = 0), or
 *             as a complex pair e^{+-i phi} with the third root -r dt / 2,
 *             which needs r dt (1 + r dt / 2 - s dt^2 / 2) = 0: never for
 *             r > 0 >= s; without viscosity KDK is the leapfrog exactly
 *             (with an extra root 0);
 *   PEC       per omega: real omega < 0: dt <= 1 / |omega|; complex
 *             omega = -a +- i sqrt(b - a^2) (a = r / 2, b = -s): by the
 *             Schur-Cohn conditions on the complex quadratic, stable iff
 *             b^2 dt^3 + 3 a b dt^2 - 4 a < 0, i.e. dt < Y / sqrt(b) with
 *             Y the one positive root of Y^3 + 3 kappa Y^2 - 4 kappa,
 *             kappa = a / sqrt(b) < 1; so without viscosity (a = 0) every
 *             oscillating mode grows at every dt, |lambda|^2 =
 *             1 + (omega dt)^4 / 2 + O((omega dt)^6).
 *
 * Accuracy: the leapfrog's roots are amplify.c's (cancellation-free at
 * every dt).  KDK's and PEC's roots are formed as lambda = 1 + mu with mu
 * from a polynomial in mu when |s| dt^2 and r dt are at most 1 (mu ~ dt
 * omega keeps its relative accuracy as dt -> 0; KDK below |s| dt^2 = 1e-6
 * as 1 + dt nu, nothing of order dt^2 formed), and ln|lambda| as
 * log1p(2 Re mu + |mu|^2) / 2: a few eps relative to |mu|, except that a
 * nearly neutral oscillation (2 Re mu ~ -|mu|^2) loses a factor
 * 1 / |mu|^2; above 2^900 KDK's cubic is scaled by a power of two (the
 * rate from the logarithms, as the leapfrog's).  The cubic's roots come
 * from LAPACK's dgeev on its companion and up to three Newton steps on the
 * cubic itself.
 */

typedef double complex cplx;

#ifndef M_LN2
#define M_LN2 0.69314718055994530942
#endif

/* ------------------------------------------------------------------------ */
/* Orders and bases                                                          */

size_t sphstab__scheme_order(sphstab_integrator integ, size_t d, int continuity)
{
  size_t ny = 2 * d + (continuity ? 1 : 0);
  if (integ == SPHSTAB_INTEGRATOR_KDK)
    return ny + d;
  if (integ == SPHSTAB_INTEGRATOR_PEC)
    return 2 * ny;
  return ny;
}

int sphstab__scheme_basis(sphstab_integrator integ, size_t d, int continuity, size_t i)
{
  size_t ny = 2 * d + (continuity ? 1 : 0);
  if (integ == SPHSTAB_INTEGRATOR_PEC && i >= ny)
    i -= ny; /* the half-step copy of y */
  if (i < d)
    return SPHSTAB__BASIS_VELOCITY;
  if (i < 2 * d)
    return SPHSTAB__BASIS_POSITION;
  if (i < ny)
    return SPHSTAB__BASIS_DENSITY;
  return SPHSTAB__BASIS_ACCELERATION;
}

/* ------------------------------------------------------------------------ */
/* The dense amplification matrix                                            */

void sphstab__scheme_matrix(sphstab_integrator integ, size_t d, int continuity, const double *R,
                            const double *Kx, const double *Nw, const double *p, double chi,
                            double dt, double *a, size_t *n)
{
  size_t ny = 2 * d + (continuity ? 1 : 0), N = sphstab__scheme_order(integ, d, continuity);
  size_t i, j, k;
  double F[49];
  /* F = [[-R, Kx, Nw], [chi I, 0, 0], [p^T, 0, 0]] (ny x ny). */
  memset(F, 0, sizeof F);
  for (i = 0; i < d; i++) {
    for (j = 0; j < d; j++) {
      F[i * ny + j] = -R[i * d + j];
      F[i * ny + d + j] = Kx[i * d + j];
    }
    if (continuity) {
      F[i * ny + 2 * d] = Nw[i];
      F[2 * d * ny + i] = p[i];
    }
    F[(d + i) * ny + i] = chi;
  }
  memset(a, 0, N * N * sizeof *a);
  if (integ == SPHSTAB_INTEGRATOR_PEC) {
    /* [[I + dt F, dt^2/2 F^2], [I, dt/2 F]]. */
    for (i = 0; i < ny; i++)
      for (j = 0; j < ny; j++) {
        double f2 = 0.0;
        for (k = 0; k < ny; k++)
          f2 += F[i * ny + k] * F[k * ny + j];
        a[i * N + j] = (i == j ? 1.0 : 0.0) + dt * F[i * ny + j];
        a[i * N + ny + j] = 0.5 * dt * dt * f2;
        a[(ny + i) * N + j] = i == j ? 1.0 : 0.0;
        a[(ny + i) * N + ny + j] = 0.5 * dt * F[i * ny + j];
      }
  } else {
    /* The velocity rows: v' = v + dt a, with a's row over the state
     * (leapfrog: a = F_v y; KDK: a = F_v y - (dt/2) R ap). */
    size_t na = integ == SPHSTAB_INTEGRATOR_KDK ? N : ny;
    double av[3 * 49];
    memset(av, 0, sizeof av);
    for (i = 0; i < d; i++) {
      for (j = 0; j < ny; j++)
        av[i * na + j] = F[i * ny + j];
      if (integ == SPHSTAB_INTEGRATOR_KDK)
        for (j = 0; j < d; j++)
          av[i * na + ny + j] = -0.5 * dt * R[i * d + j];
    }
    for (i = 0; i < d; i++)
      for (j = 0; j < na; j++)
        a[i * N + j] = (i == j ? 1.0 : 0.0) + dt * av[i * na + j];
    /* x' = x + dt chi v', w' = w + dt p.v'. */
    for (i = 0; i < d; i++)
      for (j = 0; j < na; j++)
        a[(d + i) * N + j] = (d + i == j ? 1.0 : 0.0) + chi * dt * a[i * N + j];
    if (continuity)
      for (j = 0; j < na; j++) {
        double sum = 0.0;
        for (k = 0; k < d; k++)
          sum += p[k] * a[k * N + j];
        a[2 * d * N + j] = (2 * d == j ? 1.0 : 0.0) + dt * sum;
      }
    if (integ == SPHSTAB_INTEGRATOR_KDK)
      for (i = 0; i < d; i++)
        for (j = 0; j < na; j++)
          a[(ny + i) * N + j] = av[i * na + j];
  }
  *n = N;
}

/* ------------------------------------------------------------------------ */
/* Scalar schemes                                                            */

/* ln|1 + mu|, accurate when mu is small. */
static double ln1p_abs(cplx mu)
{
  double x = creal(mu), y = cimag(mu);
  return 0.5 * log1p(2.0 * x + (x * x + y * y));
}

/* The roots of the monic cubic z^3 + c2 z^2 + c1 z + c0 (real coefficients)
 * into z[3]: dgeev on the companion, then Newton on the cubic (at most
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
static void kdk_tiny(double r, double sv, double dt, double *re, double *im, double *rate)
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
    double g = creal(nu[i]) + 0.5 * dt * (creal(nu[i]) * creal(nu[i]) + cimag(nu[i]) * cimag(nu[i]));
    best = fmax(best, g * sphstab__log1p_ratio(2.0 * dt * g));
    re[i] = 1.0 + dt * creal(nu[i]);
    im[i] = dt * cimag(nu[i]);
  }
  /* The third root, lambda = 1 + dt nu3 = 1 - c2 - dt (nu1 + nu2), near -r dt / 2. */
  re[2] = 1.0 - c2 - dt * creal(nu[0] + nu[1]);
  im[2] = 0.0;
  *rate = best;
}

/* KDK at huge dt (|s| dt^2 or r dt above 2^900): lambda = L nu with L a
 * power of two near max(|s| dt^2, r dt), the cubic's coefficients scaled
 * by L, L^2, L^3 without forming s dt^2; ln|lambda| = ln L + ln|nu|.  The
 * roots far below L underflow to 0 (only the largest matters for the
 * rate; the others are reported as L nu, which may be 0). */
static int kdk_huge(double r, double sv, double dt, double *re, double *im, double *rate)
{
  int es = sv != 0.0 ? ilogb(sv) + 2 * ilogb(dt) : INT_MIN / 2;
  int er = r != 0.0 ? ilogb(r) + ilogb(dt) : INT_MIN / 2, e = es > er ? es : er;
  double sig = ldexp(sv * ldexp(dt, -ilogb(dt)) * ldexp(dt, -ilogb(dt)), 2 * ilogb(dt) - e);
  double alp = ldexp(r * ldexp(dt, -ilogb(dt)), ilogb(dt) - e), iL = ldexp(1.0, -e);
  double best = -HUGE_VAL;
  cplx z[3];
  size_t i;
  /* lambda^3 - (2 + sigma - 3 alpha / 2) lambda^2 + (1 - 2 alpha) lambda + alpha / 2, over L^3. */
  if (cubic_roots(-(2.0 * iL + sig - 1.5 * alp), (iL - 2.0 * alp) * iL, 0.5 * alp * iL * iL, z) != 0)
    return -1;
  for (i = 0; i < 3; i++) {
    if (z[i] != 0.0)
      best = fmax(best, ((double)e * M_LN2 + log(cabs(z[i]))) / dt);
    re[i] = ldexp(creal(z[i]), e);
    im[i] = ldexp(cimag(z[i]), e);
  }
  *rate = best;
  return 0;
}

/* KDK: the three roots and the rate. */
static size_t kdk_roots(double r, double sv, double dt, double *re, double *im, double *rate)
{
  double alpha = r * dt, sigma = sv * dt * dt, best = -HUGE_VAL;
  cplx z[3];
  size_t i;
  if (r == 0.0) {
    /* KDK without viscosity is the leapfrog (a^n does not depend on the
     * predicted velocity), with the stored acceleration's root 0. */
    sphstab__roots(r, sv, dt, re, im, rate);
    re[2] = im[2] = 0.0;
    return 3;
  }
  if (!sphstab__finite(sigma) || fabs(sigma) > 0x1p900 || !(alpha <= 0x1p900)) {
    if (kdk_huge(r, sv, dt, re, im, rate) != 0) {
      *rate = SPHSTAB__NAN;
      return 0;
    }
    return 3;
  }
  if (alpha <= 1e-3 && fabs(sigma) <= 1e-6) {
    kdk_tiny(r, sv, dt, re, im, rate);
    return 3;
  }
  if (alpha <= 1.0 && fabs(sigma) <= 1.0) {
    /* lambda = 1 + mu: mu^3 + (1 - sigma + 3 alpha / 2) mu^2 + (alpha - 2 sigma) mu - sigma. */
    if (cubic_roots(1.0 - sigma + 1.5 * alpha, alpha - 2.0 * sigma, -sigma, z) != 0) {
      *rate = SPHSTAB__NAN;
      return 0;
    }
    for (i = 0; i < 3; i++) {
      best = fmax(best, ln1p_abs(z[i]) / dt);
      re[i] = 1.0 + creal(z[i]);
      im[i] = cimag(z[i]);
    }
  } else {
    if (cubic_roots(-(2.0 + sigma - 1.5 * alpha), 1.0 - 2.0 * alpha, 0.5 * alpha, z) != 0) {
      *rate = SPHSTAB__NAN;
      return 0;
    }
    for (i = 0; i < 3; i++) {
      best = fmax(best, log(cabs(z[i])) / dt);
      re[i] = creal(z[i]);
      im[i] = cimag(z[i]);
    }
  }
  *rate = best;
  return 3;
}

/* The roots omega of omega^2 + r omega - s = 0 without cancellation or
 * overflow (as sphstab__semi). */
static void semi_roots(double r, double sv, cplx w[2])
{
  double M = fmax(r, 2.0 * sqrt(fabs(sv))), x, d;
  if (M == 0.0) {
    w[0] = w[1] = 0.0;
    return;
  }
  x = r / M;
  d = x * x + 4.0 * (sv / M) / M; /* (r^2 + 4 s) / M^2 */
  if (d >= 0.0) {
    double q = -0.5 * (r + M * sqrt(d)); /* the root of larger modulus, <= 0 */
    w[0] = q;
    w[1] = q != 0.0 ? -sv / q : 0.0;
  } else {
    double b = 0.5 * M * sqrt(-d);
    w[0] = -0.5 * r + b * (cplx)I;
    w[1] = -0.5 * r - b * (cplx)I;
  }
}

/* PEC: the two roots of lambda^2 - (1 + 3 z / 2) lambda + z / 2 for
 * z = dt omega, and their largest ln|lambda|. */
static double pec_pair(cplx z, double *re, double *im)
{
  /* lambda = 1 + mu: mu^2 + (1 - 3 z / 2) mu - z = 0; mu1 = 2 z / (w + sqrt(w^2 + 4 z))
   * with w = 1 - 3 z / 2 and the root's sign that avoids cancellation; the
   * other lambda from lambda1 lambda2 = z / 2. */
  cplx w = 1.0 - 1.5 * z, d, den, mu, l1, l2;
  double M = fmax(cabs(w), 2.0 * sqrt(cabs(z)));
  double g1, g2;
  if (z == 0.0) {
    re[0] = 1.0;
    im[0] = 0.0;
    re[1] = im[1] = 0.0;
    return 0.0;
  }
  d = M * csqrt((w / M) * (w / M) + 4.0 * (z / M) / M);
  den = creal(conj(w) * d) >= 0.0 ? w + d : w - d;
  mu = 2.0 * z / den;
  l1 = 1.0 + mu;
  l2 = l1 != 0.0 ? 0.5 * z / l1 : 0.0;
  re[0] = creal(l1);
  im[0] = cimag(l1);
  re[1] = creal(l2);
  im[1] = cimag(l2);
  g1 = cabs(mu) <= 1.0 ? ln1p_abs(mu) : log(cabs(l1));
  g2 = l2 != 0.0 ? log(cabs(l2)) : -HUGE_VAL;
  return fmax(g1, g2);
}

static size_t pec_roots(double r, double sv, double dt, double *re, double *im, double *rate)
{
  cplx w[2];
  double g0, g1;
  semi_roots(r, sv, w);
  g0 = pec_pair(dt * w[0], re, im);
  g1 = pec_pair(dt * w[1], re + 2, im + 2);
  *rate = fmax(g0, g1) / dt;
  return 4;
}

size_t sphstab__scheme_roots(sphstab_integrator integ, double r, double sv, double dt, double *re,
                             double *im, double *rate)
{
  if (integ == SPHSTAB_INTEGRATOR_KDK)
    return kdk_roots(r, sv, dt, re, im, rate);
  if (integ == SPHSTAB_INTEGRATOR_PEC)
    return pec_roots(r, sv, dt, re, im, rate);
  sphstab__roots(r, sv, dt, re, im, rate);
  return 2;
}

/* The positive root of Y^3 + 3 kappa Y^2 - 4 kappa (0 < kappa < 1): the
 * cubic is increasing and convex for Y > 0, so Newton from a point right
 * of the root, min(1, (4 kappa)^(1/3)), decreases monotonically to it;
 * stopped when a step no longer decreases Y (full precision). */
static double pec_root(double kappa)
{
  double y = fmin(1.0, cbrt(4.0 * kappa));
  int it;
  for (it = 0; it < 100; it++) {
    double f = (y + 3.0 * kappa) * y * y - 4.0 * kappa, df = (3.0 * y + 6.0 * kappa) * y, yn;
    if (!(f > 0.0) || !(df > 0.0))
      break;
    yn = y - f / df;
    if (!(yn < y))
      break;
    y = yn;
  }
  return y;
}

/* PEC's dt limit of one semi-discrete root omega. */
static double pec_limit(cplx w)
{
  double a = -creal(w), b;
  if (cimag(w) == 0.0) {
    if (creal(w) > 0.0)
      return 0.0;
    return creal(w) < 0.0 ? 1.0 / fabs(creal(w)) : HUGE_VAL;
  }
  if (!(a > 0.0))
    return 0.0; /* an undamped (or growing) oscillation */
  b = cabs(w);
  return pec_root(a / b) / b;
}

double sphstab__scheme_dt_limit(sphstab_integrator integ, double r, double sv)
{
  if (integ == SPHSTAB_INTEGRATOR_KDK) {
    double den;
    if (sv > 0.0)
      return 0.0;
    den = r + hypot(r, sqrt(-sv));
    return den > 0.0 ? 2.0 / den : HUGE_VAL;
  }
  if (integ == SPHSTAB_INTEGRATOR_PEC) {
    cplx w[2];
    if (sv > 0.0)
      return 0.0;
    semi_roots(r, sv, w);
    return fmin(pec_limit(w[0]), pec_limit(w[1]));
  }
  return sphstab__dt_limit(r, sv);
}

double sphstab__scheme_jury(sphstab_integrator integ, double r, double sv, double dt)
{
  if (integ == SPHSTAB_INTEGRATOR_KDK)
    return sv * dt * dt - 4.0 * r * dt + 4.0;
  if (integ == SPHSTAB_INTEGRATOR_PEC) {
    cplx w[2];
    double best = HUGE_VAL;
    int i;
    semi_roots(r, sv, w);
    for (i = 0; i < 2; i++) {
      double v;
      if (cimag(w[i]) == 0.0) {
        v = creal(w[i]) > 0.0 ? -1.0 : 1.0 + dt * creal(w[i]); /* 1 - dt |omega| */
      } else {
        /* -(Y^3 + 3 kappa Y^2 - 4 kappa) at Y = dt |omega|: negative beyond the limit. */
        double b = cabs(w[i]), kappa = -creal(w[i]) / b, y = dt * b;
        v = 4.0 * kappa - (y + 3.0 * kappa) * y * y;
      }
      best = fmin(best, v);
    }
    return best;
  }
  return sv * dt * dt - 2.0 * r * dt + 4.0;
}

void sphstab__pec_omega(double wr, double wi, double dt, double *re, double *im, double *lnmax,
                        double *limit, double *jury)
{
  cplx w = wr + wi * (cplx)I;
  *lnmax = pec_pair(dt * w, re, im);
  *limit = pec_limit(w);
  if (wi == 0.0) {
    *jury = wr > 0.0 ? -1.0 : 1.0 + dt * wr;
  } else {
    double b = cabs(w), kappa = -wr / b, y = dt * b;
    *jury = 4.0 * kappa - (y + 3.0 * kappa) * y * y;
  }
}

size_t sphstab__scheme_neutral(sphstab_integrator integ, int continuity, double *re, double *im)
{
  if (!continuity)
    return 0;
  re[0] = 1.0;
  im[0] = 0.0;
  if (integ != SPHSTAB_INTEGRATOR_PEC)
    return 1;
  re[1] = im[1] = 0.0;
  return 2;
}
