/* nd_modes.c: the generic amplification matrix, its eigenvalues, growth rates, dt limit and Jury indicator of a mode. */
#include <float.h>
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "nd.h"

/*
 * Leapfrog on the wave, U = (v^{n-1/2}, u^n[, zeta^n]) (docs/theory.md):
 *
 *   summation:  [[L, dt M], [dt L, I + dt^2 M]],  L = I - dt R;
 *   continuity: rows [L, dt K, dt N], [dt L, I + dt^2 K, dt^2 N],
 *               [dt m t^T L, dt^2 m t^T K, 1 + dt^2 m t.N],
 *               K = m F0 T, N = m q t (the stress term moves to zeta).
 *
 * The continuity matrix has the eigenvalues of the summation one (with
 * M = K + m^2 q t t^T) and lambda = 1, the conserved mismatch
 * zeta - m t.u; every rate and limit below uses that.
 *
 * Two paths (the mode says which):
 *   - commuting (R = 0, or R diagonal in M's eigenbasis: the symmetry lines):
 *     each mode i is the 1D quadratic with s = m_i, r = r_i, and takes the 1D
 *     code's cancellation-free roots (amplify.c) and its closed-form dt
 *     limit 4 / (r + sqrt(r^2 - 4 s)).  A zero mode (m = r = 0) has the
 *     double root 1 exactly, not split by O(sqrt(eps)).
 *   - general (oblique k with viscosity): lambda = 1 + dt omega, where omega
 *     solves det(omega^2 I + omega (R - dt M) - M) = 0 (the characteristic
 *     polynomial divided by dt^2: no cancellation near lambda = 1 at small
 *     dt), from LAPACK's dgeev on its 2d x 2d companion; ln|lambda| / dt =
 *     g log1p(2 dt g) / (2 dt g), g = Re omega + dt |omega|^2 / 2.  A rate
 *     within dgeev's backward error (8 (2d) eps |companion|_F) is 0.  The dt
 *     limit is where 4 I - 2 dt R + dt^2 M first becomes singular (the root
 *     crossing -1; stability of the scheme for symmetric R >= 0, M <= 0 is
 *     exactly this matrix being positive semi-definite, by the discrete
 *     energy), i.e. 1 / mu for the largest real mu of
 *     det(4 mu^2 I - 2 mu R + M) = 0, again by dgeev on a companion.
 * dgeev runs on the stack (the row-major array read as column-major is the
 * transpose, with the same eigenvalues; 64 doubles of work are more than
 * its minimum 3n).
 */

/* Eigenvalues of the n x n matrix a (row-major, overwritten), n <= 7. */
static int geev(int n, double *a, double *wr, double *wi)
{
  double work[64];
  lapack_int info;
  int i;
  for (i = 0; i < n * n; i++)
    if (!sphstab__finite(a[i]))
      return SPHSTAB_EDOM;
  info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, a, n, wr, wi, NULL, 1, NULL, 1, work,
                            (lapack_int)(sizeof work / sizeof work[0]));
  return info == 0 ? SPHSTAB_OK : SPHSTAB_ENOCONV;
}

static double frob(int n, const double *a)
{
  double sum = 0.0;
  int i;
  for (i = 0; i < n * n; i++)
    sum += a[i] * a[i];
  return sqrt(sum);
}

/* The 2d x 2d companion [[0, I], [A, -B]] of omega^2 + omega B - A. */
static void companion(int d, const double *A, const double *B, double *c)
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

/* log1p(x) / x, 1 at x = 0. */
static double log1p_ratio(double x) { return x == 0.0 ? 1.0 : log1p(x) / x; }

/* ln|1 + dt omega| / dt, 0 within noise of the unit circle. */
static double omega_rate(double wr, double wi, double dt, double noise)
{
  double g, am = hypot(wr, wi);
  if (dt * am > 1e100)
    return (log(dt) + log(hypot(wr + 1.0 / dt, wi))) / dt;
  g = wr + 0.5 * dt * am * am;
  if (fabs(g) <= noise)
    return 0.0;
  return g * log1p_ratio(2.0 * dt * g);
}

/* The general path's omega (2d of them) for the matrices M (the stress
 * and kernel terms) and R at time step dt. */
static int omegas(const sphstab__mode *md, const double *M, double dt, double *wr, double *wi,
                  double *noise)
{
  double B[9], c[36];
  int d = md->d, i;
  for (i = 0; i < d * d; i++)
    B[i] = md->R[i] - dt * M[i];
  companion(d, M, B, c);
  *noise = 8.0 * (double)(2 * d) * DBL_EPSILON * frob(2 * d, c);
  return geev(2 * d, c, wr, wi);
}

static int continuity(const sphstab_scene *s) { return s->p.density == SPHSTAB_DENSITY_CONTINUITY; }

int sphstab__mode_rate(const sphstab_scene *s, const sphstab__mode *md, double *rate)
{
  double best = -HUGE_VAL, dt = s->q.dt;
  int i, d = md->d, st;
  if (md->commuting) {
    for (i = 0; i < d; i++) {
      double re[2], im[2], g;
      sphstab__roots(md->r[i], md->m[i], dt, re, im, &g);
      best = fmax(best, g);
    }
  } else {
    double wr[6], wi[6], noise;
    if ((st = omegas(md, md->Mc, dt, wr, wi, &noise)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++)
      best = fmax(best, omega_rate(wr[i], wi[i], dt, noise));
  }
  if (continuity(s) && best < 0.0)
    best = 0.0; /* the neutral root */
  *rate = best;
  return SPHSTAB_OK;
}

int sphstab__mode_semi(const sphstab_scene *s, const sphstab__mode *md, double *rate)
{
  double best = -HUGE_VAL;
  int i, d = md->d, st;
  if (md->commuting) {
    for (i = 0; i < d; i++)
      best = fmax(best, sphstab__semi(md->r[i], md->m[i]));
  } else {
    double c[36], wr[6], wi[6], noise;
    companion(d, md->Mc, md->R, c);
    noise = 8.0 * (double)(2 * d) * DBL_EPSILON * frob(2 * d, c);
    if ((st = geev(2 * d, c, wr, wi)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++)
      best = fmax(best, fabs(wr[i]) <= noise ? 0.0 : wr[i]);
  }
  if (continuity(s) && best < 0.0)
    best = 0.0;
  *rate = best;
  return SPHSTAB_OK;
}

int sphstab__mode_dtlimit(const sphstab_scene *s, const sphstab__mode *md, double *dt)
{
  double best = HUGE_VAL;
  int i, d = md->d, st;
  (void)s;
  for (i = 0; i < d; i++) {
    if (md->m[i] > 0.0) {
      *dt = 0.0; /* a growing mode for every dt */
      return SPHSTAB_OK;
    }
  }
  if (md->commuting) {
    for (i = 0; i < d; i++)
      best = fmin(best, sphstab__dt_limit(md->r[i], md->m[i]));
  } else {
    double A[9], B[9], c[36], wr[6], wi[6], mu = 0.0;
    for (i = 0; i < d * d; i++) {
      A[i] = -0.25 * md->Mc[i];
      B[i] = -0.5 * md->R[i];
    }
    companion(d, A, B, c);
    if ((st = geev(2 * d, c, wr, wi)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++)
      if (wi[i] == 0.0 && wr[i] > mu)
        mu = wr[i];
    best = mu > 0.0 ? 1.0 / mu : HUGE_VAL;
  }
  *dt = best;
  return SPHSTAB_OK;
}

double sphstab__mode_jury(const sphstab_scene *s, const sphstab__mode *md)
{
  double J[9], w[3], Q[9], dt = s->q.dt;
  int d = md->d, i, j;
  if (md->commuting) {
    double best = HUGE_VAL;
    for (i = 0; i < d; i++)
      best = fmin(best, md->m[i] * dt * dt - 2.0 * md->r[i] * dt + 4.0);
    return best;
  }
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      J[i * d + j] = (i == j ? 4.0 : 0.0) - 2.0 * dt * md->R[i * d + j] + dt * dt * md->Mc[i * d + j];
  sphstab__symeig(d, J, w, Q);
  return w[0];
}

/* Order: decreasing modulus, then real part, then imaginary part. */
static void sort_eig(size_t n, double *re, double *im)
{
  size_t i, j;
  for (i = 1; i < n; i++)
    for (j = i; j > 0; j--) {
      double a = hypot(re[j], im[j]), b = hypot(re[j - 1], im[j - 1]), t;
      if (!(a > b || (a == b && (re[j] > re[j - 1] || (re[j] == re[j - 1] && im[j] > im[j - 1])))))
        break;
      t = re[j];
      re[j] = re[j - 1];
      re[j - 1] = t;
      t = im[j];
      im[j] = im[j - 1];
      im[j - 1] = t;
    }
}

int sphstab__mode_eigenvalues(const sphstab_scene *s, const sphstab__mode *md, double *re,
                              double *im, size_t *n)
{
  double dt = s->q.dt;
  int d = md->d, i, st;
  size_t k = 0;
  if (md->commuting) {
    for (i = 0; i < d; i++) {
      double r2[2], i2[2], g;
      sphstab__roots(md->r[i], md->m[i], dt, r2, i2, &g);
      re[k] = r2[0];
      im[k++] = i2[0];
      re[k] = r2[1];
      im[k++] = i2[1];
    }
  } else {
    double wr[6], wi[6], noise;
    if ((st = omegas(md, md->Mc, dt, wr, wi, &noise)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++) {
      re[k] = 1.0 + dt * wr[i];
      im[k++] = dt * wi[i];
    }
  }
  if (continuity(s)) {
    re[k] = 1.0;
    im[k++] = 0.0;
  }
  sort_eig(k, re, im);
  *n = k;
  return SPHSTAB_OK;
}

void sphstab__mode_matrix(const sphstab_scene *s, const sphstab__mode *md, double *a, size_t *n)
{
  int d = md->d, i, j, l, N = 2 * d + (continuity(s) ? 1 : 0);
  double dt = s->q.dt, L[9];
  const double *M = continuity(s) ? md->K : md->M;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      L[i * d + j] = (i == j ? 1.0 : 0.0) - dt * md->R[i * d + j];
  memset(a, 0, (size_t)(N * N) * sizeof *a);
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++) {
      a[i * N + j] = L[i * d + j];
      a[i * N + d + j] = dt * M[i * d + j];
      a[(d + i) * N + j] = dt * L[i * d + j];
      a[(d + i) * N + d + j] = (i == j ? 1.0 : 0.0) + dt * dt * M[i * d + j];
    }
  if (N > 2 * d) {
    double m = s->q.mass, tN = 0.0;
    int z = 2 * d;
    for (i = 0; i < d; i++) {
      double Ni = s->aq * md->t[i];
      a[i * N + z] = dt * Ni;
      a[(d + i) * N + z] = dt * dt * Ni;
      tN += md->t[i] * Ni;
    }
    for (j = 0; j < d; j++) {
      double tl = 0.0, tk = 0.0;
      for (l = 0; l < d; l++) {
        tl += md->t[l] * L[l * d + j];
        tk += md->t[l] * M[l * d + j];
      }
      a[z * N + j] = dt * m * tl;
      a[z * N + d + j] = dt * dt * m * tk;
    }
    a[z * N + z] = 1.0 + dt * dt * m * tN;
  }
  *n = (size_t)N;
}
