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

size_t sphstab__scheme_order(const sphstab__integrator_type *it, size_t d, int continuity)
{
  return it->copies * (2 * d + (continuity ? 1 : 0)) + it->accel * d;
}

int sphstab__scheme_basis(const sphstab__integrator_type *it, size_t d, int continuity, size_t i)
{
  size_t ny = 2 * d + (continuity ? 1 : 0);
  if (i >= it->copies * ny)
    return SPHSTAB__BASIS_ACCELERATION;
  i %= ny;
  if (i < d)
    return SPHSTAB__BASIS_VELOCITY;
  return i < 2 * d ? SPHSTAB__BASIS_POSITION : SPHSTAB__BASIS_DENSITY;
}

void sphstab__mode_F(const sphstab__mode *md, double *F, size_t *ny)
{
  size_t d = (size_t)md->d, n = 2 * d + (md->continuity ? 1 : 0), i, j;
  const double *Kx = md->continuity ? md->K : md->Ms;
  /* F = [[-R, Kx, N], [chi I, 0, 0], [p^T, 0, 0]] (n x n). */
  memset(F, 0, n * n * sizeof *F);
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
