/* pec.c: PySPH's predictor-corrector as an integrator row: a polynomial in dt F, so every root, limit and indicator from the roots omega of the semi-discrete system. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "core/num.h"
#include "core/eig.h"
#include "core/roots.h"
#include "scheme/integrators.h"

/*
 * docs/theory.md, "The time integrators".  PEC: yh' = y + (dt/2) F yh,
 * y' = y + dt F yh' on the state (y^n, y^{n-1/2}), y = (v, x[, w]); its
 * blocks are polynomials in F, so for each root omega of the
 * semi-discrete system (omega^2 + r omega - s = 0 for a pair, the
 * companion's eigenvalues on the general path) the two roots solve
 *
 *   lambda^2 - (1 + 3 z / 2) lambda + z / 2 = 0,   z = dt omega.
 *
 * Stability per omega: real omega < 0: dt <= 1 / |omega|; complex
 * omega = -a +- i sqrt(b - a^2) (a = r / 2, b = -s): by the Schur-Cohn
 * conditions on the complex quadratic, stable iff b^2 dt^3 + 3 a b dt^2 -
 * 4 a < 0, i.e. dt < Y / sqrt(b) with Y the one positive root of
 * Y^3 + 3 kappa Y^2 - 4 kappa, kappa = a / sqrt(b) < 1; so without
 * viscosity (a = 0) every oscillating mode grows at every dt, |lambda|^2 =
 * 1 + (omega dt)^4 / 2 + O((omega dt)^6).  Accuracy: lambda = 1 + mu with
 * mu from the quadratic in mu (no cancellation) and ln|lambda| as
 * log1p(2 Re mu + |mu|^2) / 2: a few eps relative to |mu|, except for a
 * nearly neutral oscillation, where 1 / |mu|^2 of that is lost; so for a
 * complex z with |z| <= 1/4 |lambda|^2 - 1 is formed term by term instead
 * (pec_ln_near: a few eps of the damping and of the growth |z|^4 / 2,
 * exact in sign).
 */

typedef double complex cplx;

static double ln1p_abs(cplx mu) { return sphstab__log1p_abs(creal(mu), cimag(mu)); }

/* ln|lambda| of PEC's root near 1 for a complex z = dt omega with |z| <=
 * 1/4, where 2 Re mu + |mu|^2 loses its terms' size (|z|^2) to round-off
 * and what remains, the damping 2 Re z against the growth |z|^4 / 2, is
 * smaller: lambda = P + tau with P = 1 + z + z^2 / 2 (EPEC's root) and
 * tau the small root of tau^2 + B tau + c, B = 1 + z / 2 + z^2, c = z^3 (1
 * + z) / 4 (lambda's quadratic in tau), tau = -c / D, D = B + tau, written
 * tau = -(z^3 / 4) t, t = 1 + t1, t1 = (z / 2 - z^2 - tau) / D.  Then
 *
 *   |lambda|^2 - 1 = (|P|^2 - 1) + 2 Re(conj(P) tau) + |tau|^2,
 *   |P|^2 - 1 = 2x + 2x^2 + x |z|^2 + |z|^4 / 4,
 *   2 Re(conj(P) tau) = -(Re A (1 + Re t1) - Im A Im t1) / 2,
 *   A = conj(P) z^3 = z^3 + |z|^2 z^2 + |z|^4 z / 2,
 *
 * x = Re z, every real and imaginary part written out in x and y = Im z,
 * so that the terms without x (which cancel to y^4 / 2) are formed exactly
 * as such and the damping keeps its own terms: a few eps of |x| + |z|^4,
 * exact in sign.  A and t1 are of order |z|^3 and |z|, tau of |z|^3. */
static double pec_ln_near(cplx z)
{
  double x = creal(z), y = cimag(z), n2 = x * x + y * y;
  cplx B = 1.0 + 0.5 * z + z * z, c = 0.25 * z * z * z * (1.0 + z), tau, t1;
  double qp = 2.0 * x + 2.0 * x * x + x * n2 + 0.25 * n2 * n2, ra, ia, q;
  tau = -2.0 * c / (B + csqrt(B * B - 4.0 * c));
  t1 = (0.5 * z - z * z - tau) / (B + tau);
  ra = x * (x * x - 3.0 * y * y) + n2 * (x * x - y * y) + 0.5 * n2 * n2 * x;
  ia = y * (3.0 * x * x - y * y) + 2.0 * x * y * n2 + 0.5 * n2 * n2 * y;
  q = qp - 0.5 * (ra * (1.0 + creal(t1)) - ia * cimag(t1)) +
      0.0625 * n2 * n2 * n2 * ((1.0 + creal(t1)) * (1.0 + creal(t1)) + cimag(t1) * cimag(t1));
  return 0.5 * sphstab__log1p(q);
}

/* PEC: the two roots of lambda^2 - (1 + 3 z / 2) lambda + z / 2 for
 * z = dt omega, their ln|lambda| in ln[2] (ln may be NULL) and the
 * largest. */
static double pec_pair(cplx z, double *re, double *im, double *ln)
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
    if (ln != NULL) {
      ln[0] = 0.0;
      ln[1] = -HUGE_VAL;
    }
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
  if (cimag(z) != 0.0 && cabs(z) <= 0.25)
    g1 = pec_ln_near(z);
  else
    g1 = cabs(mu) <= 1.0 ? ln1p_abs(mu) : log(cabs(l1));
  g2 = l2 != 0.0 ? log(cabs(l2)) : -HUGE_VAL;
  if (ln != NULL) {
    ln[0] = g1;
    ln[1] = g2;
  }
  return fmax(g1, g2);
}

/* The cubic Y^3 + 3 kappa Y^2 - 4 kappa and its derivative. */
static void pec_cubic(double kappa, double y, double *f, double *df)
{
  *f = (y + 3.0 * kappa) * y * y - 4.0 * kappa;
  *df = (3.0 * y + 6.0 * kappa) * y;
}

/* The positive root of Y^3 + 3 kappa Y^2 - 4 kappa (0 < kappa < 1): the
 * cubic is increasing and convex for Y > 0, so Newton from a point right
 * of the root, min(1, (4 kappa)^(1/3)), decreases monotonically to it
 * (sphstab__newton_down). */
static double pec_root(double kappa)
{
  return sphstab__newton_down(pec_cubic, kappa, fmin(1.0, cbrt(4.0 * kappa)));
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

/* The row's omega: the two roots of omega = wr + i wi at dt, their
 * largest ln|lambda| (and each in ln, which may be NULL), omega's dt limit and its Jury indicator
 * (-(Y^3 + 3 kappa Y^2 - 4 kappa) at Y = dt |omega|, negative beyond the limit; for a real omega 1
 * - dt |omega|); each output may be NULL. */
static void omega(double wr, double wi, double dt, double *re, double *im, double *lnmax,
                  double *ln, double *limit, double *jury)
{
  cplx w = wr + wi * (cplx)I;
  if (lnmax != NULL)
    *lnmax = pec_pair(dt * w, re, im, ln);
  if (limit != NULL)
    *limit = pec_limit(w);
  if (jury != NULL) {
    if (wi == 0.0) {
      *jury = wr > 0.0 ? -1.0 : 1.0 + dt * wr;
    } else {
      double b = cabs(w), kappa = -wr / b, y = dt * b;
      *jury = 4.0 * kappa - (y + 3.0 * kappa) * y * y;
    }
  }
}

/* [[I + dt F, dt^2/2 F^2], [I, dt/2 F]] on (y^n, y^{n-1/2}). */
static void matrix(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                   double *a)
{
  size_t ny, N, i, j;
  double F[SPHSTAB__MAX_NY * SPHSTAB__MAX_NY], F2[SPHSTAB__MAX_NY * SPHSTAB__MAX_NY];
  sphstab__mode_F2(md, F, F2, &ny);
  N = sphstab__scheme_order(it, (size_t)md->d, md->continuity, (size_t)md->ns);
  memset(a, 0, N * N * sizeof *a);
  for (i = 0; i < ny; i++)
    for (j = 0; j < ny; j++) {
      a[i * N + j] = (i == j ? 1.0 : 0.0) + dt * F[i * ny + j];
      a[i * N + ny + j] = 0.5 * dt * dt * F2[i * ny + j];
      a[(ny + i) * N + j] = i == j ? 1.0 : 0.0;
      a[(ny + i) * N + ny + j] = 0.5 * dt * F[i * ny + j];
    }
}

/* The row: two copies of y, every member from omega. */
/* clang-format off */
const sphstab__integrator_type sphstab__pec = {
    .name = "pec", .copies = 2, .accel = 0, .nneutral = 2, .neutral = {1.0, 0.0}, .matrix = matrix,
    .npair = 4, .roots = sphstab__fpoly_roots, .rate = sphstab__roots_rate,
    .dt_limit = sphstab__fpoly_limit, .jury = sphstab__fpoly_jury,
    .general_roots = sphstab__fpoly_general_roots, .general_limit = sphstab__fpoly_general_limit,
    .general_jury = sphstab__fpoly_general_jury, .omega = omega};
/* clang-format on */
