/* general.c: what the integrator rows share: the state's order and basis, the mode's system matrix F, the companion matrices and crossings of the general path, and the members of an integrator that is a polynomial in dt F. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "core/eig.h"
#include "core/num.h"
#include "scheme/integrators.h"

/*
 * The general path (integrators.h) works on a mode whose M and R do not
 * diagonalise together, with the d x d matrices Mc and Rc of the mode
 * (M cleaned by the round-off rule in its eigenbasis, and R in the same
 * basis: core/internal.h).  Method: the semi-discrete roots omega are the
 * eigenvalues of the 2d x 2d companion [[0, I], [Mc, -Rc]] of
 * det(omega^2 I + omega Rc - Mc) = 0, by LAPACK's dgeev on the stack
 * (core/eig.h; the row-major array read as column-major is the transpose,
 * with the same eigenvalues); parts within dgeev's backward error,
 * 8 (2d) eps |companion|_F, are 0.  The leapfrog and KDK lose stability
 * where a root crosses -1, where 4 I - cross dt R + dt^2 M becomes singular
 * (for symmetric R >= 0, M <= 0 the scheme is stable exactly while that
 * matrix is positive semi-definite, by the discrete energy): the dt limit
 * is 1 / mu for the largest real mu of det(4 mu^2 I - cross mu R + M) = 0,
 * again from a companion.
 */

size_t sphstab__scheme_order(const sphstab__integrator_type *it, size_t d, int continuity,
                             size_t ns)
{
  return it->copies * (2 * d + (continuity ? 1 : 0) + ns) + it->accel * d;
}

int sphstab__scheme_basis(const sphstab__integrator_type *it, size_t d, int continuity, size_t ns,
                          size_t i)
{
  size_t c = continuity ? 1 : 0, ny = 2 * d + c + ns;
  if (i >= it->copies * ny)
    return SPHSTAB__BASIS_ACCELERATION;
  i %= ny;
  if (i < d)
    return SPHSTAB__BASIS_VELOCITY;
  if (i < 2 * d)
    return SPHSTAB__BASIS_POSITION;
  return i < 2 * d + c ? SPHSTAB__BASIS_DENSITY : SPHSTAB__BASIS_STRESS;
}

void sphstab__mode_F(const sphstab__mode *md, double *F, size_t *ny)
{
  size_t d = (size_t)md->d, c = md->continuity ? 1 : 0, ns = (size_t)md->ns, n = 2 * d + c + ns;
  size_t i, j;
  const double *Kx = md->continuity ? md->K : md->Ms;
  /* F = [[-R, Kx, N, Ns], [chi I, 0, 0, 0], [p^T, 0, 0, 0], [P, 0, 0, 0]]
   * (n x n). */
  memset(F, 0, n * n * sizeof *F);
  for (i = 0; i < d; i++)
    for (j = 0; j < ns; j++) {
      F[i * n + 2 * d + c + j] = md->Ns[i * ns + j];
      F[(2 * d + c + j) * n + i] = md->P[j * d + i];
    }
  for (i = 0; i < d; i++) {
    for (j = 0; j < d; j++) {
      F[i * n + j] = -md->R[i * d + j];
      F[i * n + d + j] = Kx[i * d + j];
    }
    if (md->continuity) {
      F[i * n + 2 * d] = md->N[i];
      F[2 * d * n + i] = md->p[i];
    }
    F[(d + i) * n + i] = md->chi;
  }
  *ny = n;
}

void sphstab__mode_F2(const sphstab__mode *md, double *F, double *F2, size_t *ny)
{
  size_t n, i, j, k;
  sphstab__mode_F(md, F, &n);
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      double sum = 0.0;
      for (k = 0; k < n; k++)
        sum += F[i * n + k] * F[k * n + j];
      F2[i * n + j] = sum;
    }
  *ny = n;
}

double sphstab__newton_down(void (*fdf)(double kappa, double y, double *f, double *df),
                            double kappa, double y)
{
  int it;
  for (it = 0; it < 200; it++) {
    double f, df, yn;
    fdf(kappa, y, &f, &df);
    if (!(f > 0.0) || !(df > 0.0))
      break;
    yn = y - f / df;
    if (!(yn < y))
      break;
    y = yn;
  }
  return y;
}

double sphstab__roots_rate(const sphstab__integrator_type *it, double r, double sv, double dt)
{
  double re[4], im[4], rate;
  it->roots(it, r, sv, dt, re, im, &rate);
  return rate;
}

void sphstab__companion(int d, const double *A, const double *B, double *c)
{
  int n = 2 * d, i, j;
  memset(c, 0, (size_t)(n * n) * sizeof *c);
  for (i = 0; i < d; i++) {
    c[i * n + d + i] = 1.0;
    for (j = 0; j < d; j++) {
      c[(d + i) * n + j] = A[i * d + j];
      c[(d + i) * n + d + j] = -B[i * d + j];
    }
  }
}

double sphstab__frob(int n, const double *a)
{
  double sum = 0.0;
  int i;
  for (i = 0; i < n * n; i++)
    sum += a[i] * a[i];
  return sqrt(sum);
}

int sphstab__semi_omegas(const sphstab__mode *md, double *wr, double *wi, double *noise)
{
  double c[36];
  int d = md->d, i, st;
  sphstab__companion(d, md->Mc, md->Rc, c);
  *noise = 8.0 * (double)(2 * d) * DBL_EPSILON * sphstab__frob(2 * d, c);
  if ((st = sphstab__geev(2 * d, c, wr, wi)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < 2 * d; i++) {
    if (fabs(wr[i]) <= *noise)
      wr[i] = 0.0;
    if (fabs(wi[i]) <= *noise)
      wi[i] = 0.0;
  }
  return SPHSTAB_OK;
}

int sphstab__cross_limit(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                         double *limit)
{
  double A[9], B[9], c[36], wr[6], wi[6], mu = 0.0;
  int d = md->d, i, st;
  (void)dt;
  for (i = 0; i < d * d; i++) {
    A[i] = -0.25 * md->Mc[i];
    B[i] = -0.25 * it->cross * md->Rc[i];
  }
  sphstab__companion(d, A, B, c);
  if ((st = sphstab__geev(2 * d, c, wr, wi)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < 2 * d; i++)
    if (wi[i] == 0.0 && wr[i] > mu)
      mu = wr[i];
  *limit = mu > 0.0 ? 1.0 / mu : HUGE_VAL;
  return SPHSTAB_OK;
}

double sphstab__cross_jury(const sphstab__integrator_type *it, const sphstab__mode *md, double dt)
{
  double J[9], w[3], Q[9];
  int d = md->d, i, j;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      J[i * d + j] =
          (i == j ? 4.0 : 0.0) - it->cross * dt * md->Rc[i * d + j] + dt * dt * md->Mc[i * d + j];
  if (md->general) {
    /* Not symmetric: the smallest real part of its eigenvalues. */
    double wr[3], wi[3], best = HUGE_VAL;
    if (sphstab__geev(d, J, wr, wi) != SPHSTAB_OK)
      return -HUGE_VAL;
    for (i = 0; i < d; i++)
      best = fmin(best, wr[i]);
    return best;
  }
  sphstab__symeig(d, J, w, Q);
  return w[0];
}
/* The roots omega of omega^2 + r omega - s = 0 without cancellation or
 * overflow (as sphstab__semi). */
static void semi_roots(double r, double sv, double *wr, double *wi)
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

/* ------------------------------------------------------------------------ */
/* The members of an integrator that is a polynomial in dt F (PEC, EPEC):
 * its roots are those of a polynomial in lambda for each root omega of the
 * semi-discrete system (the row's omega gives them, with omega's dt limit
 * and Jury indicator), npair / 2 per omega (PEC two, EPEC one): npair per
 * pair, npair d on the general path. */

/* The roots of the n roots omega into re, im (npair / 2 each) and their largest
 * ln|lambda| / dt; the smallest dt limit (jury 0) or Jury indicator
 * (jury 1) of the same. */
static double omega_roots(const sphstab__integrator_type *it, const double *wr, const double *wi,
                          int n, double dt, double *re, double *im)
{
  double best = -HUGE_VAL, g;
  int i;
  size_t per = it->npair / 2;
  for (i = 0; i < n; i++) {
    it->omega(wr[i], wi[i], dt, re + per * (size_t)i, im + per * (size_t)i, &g, NULL, NULL);
    best = fmax(best, g);
  }
  return best / dt;
}

static double omega_min(const sphstab__integrator_type *it, const double *wr, const double *wi,
                        int n, double dt, int jury)
{
  double best = HUGE_VAL, v;
  int i;
  for (i = 0; i < n; i++) {
    it->omega(wr[i], wi[i], dt, NULL, NULL, NULL, jury ? NULL : &v, jury ? &v : NULL);
    best = fmin(best, v);
  }
  return best;
}

size_t sphstab__fpoly_roots(const sphstab__integrator_type *it, double r, double sv, double dt,
                            double *re, double *im, double *rate)
{
  double wr[2], wi[2];
  semi_roots(r, sv, wr, wi);
  *rate = omega_roots(it, wr, wi, 2, dt, re, im);
  return it->npair;
}

double sphstab__fpoly_limit(const sphstab__integrator_type *it, double r, double sv)
{
  double wr[2], wi[2];
  if (sv > 0.0)
    return 0.0;
  semi_roots(r, sv, wr, wi);
  return omega_min(it, wr, wi, 2, 0.0, 0);
}

double sphstab__fpoly_jury(const sphstab__integrator_type *it, double r, double sv, double dt)
{
  double wr[2], wi[2];
  semi_roots(r, sv, wr, wi);
  return omega_min(it, wr, wi, 2, dt, 1);
}

int sphstab__fpoly_general_roots(const sphstab__integrator_type *it, const sphstab__mode *md,
                                 double dt, double *re, double *im, double *rate)
{
  double wr[6], wi[6], noise;
  int st = sphstab__semi_omegas(md, wr, wi, &noise);
  if (st == SPHSTAB_OK)
    *rate = omega_roots(it, wr, wi, 2 * md->d, dt, re, im);
  return st;
}

int sphstab__fpoly_general_limit(const sphstab__integrator_type *it, const sphstab__mode *md,
                                 double dt, double *limit)
{
  double wr[6], wi[6], noise;
  int st = sphstab__semi_omegas(md, wr, wi, &noise);
  if (st == SPHSTAB_OK)
    *limit = omega_min(it, wr, wi, 2 * md->d, dt, 0);
  return st;
}

double sphstab__fpoly_general_jury(const sphstab__integrator_type *it, const sphstab__mode *md,
                                   double dt)
{
  double wr[6], wi[6], noise;
  if (sphstab__semi_omegas(md, wr, wi, &noise) != SPHSTAB_OK)
    return -HUGE_VAL;
  return omega_min(it, wr, wi, 2 * md->d, dt, 1);
}
