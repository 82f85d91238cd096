/* nd_modes.c: the generic amplification matrix, its eigenvalues, growth rates, dt limit and Jury indicator of a mode. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "analysis/nd.h"
#include "core/eig.h"
#include "core/num.h"
#include "core/roots.h"
#include "scheme/integrators.h"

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

/* ln|1 + dt omega| / dt, 0 within noise of the unit circle. */
static double omega_rate(double wr, double wi, double dt, double noise)
{
  double g, am = hypot(wr, wi);
  if (dt * am > 1e100)
    return (log(dt) + log(hypot(wr + 1.0 / dt, wi))) / dt;
  g = wr + 0.5 * dt * am * am;
  if (fabs(g) <= noise)
    return 0.0;
  return g * sphstab__log1p_ratio(2.0 * dt * g);
}

/* The general path's omega (2d of them) for the matrices M (the stress
 * and kernel terms) and R at time step dt. */
static int omegas(const sphstab__mode *md, const double *M, double dt, double *wr, double *wi,
                  double *noise)
{
  double B[9], c[36];
  int d = md->d, i;
  for (i = 0; i < d * d; i++)
    B[i] = md->Rc[i] - dt * M[i];
  companion(d, M, B, c);
  *noise = 8.0 * (double)(2 * d) * DBL_EPSILON * frob(2 * d, c);
  return sphstab__geev(2 * d, c, wr, wi);
}

static int continuity(const sphstab_scene *s) { return s->p.density == SPHSTAB_DENSITY_CONTINUITY; }

/* The general path's semi-discrete roots omega (2d of them), the
 * eigenvalues of [[-R, I], [M, 0]], by dgeev on the companion; parts
 * within dgeev's backward error (the noise) are 0. */
static int semi_omegas(const sphstab__mode *md, double *wr, double *wi, double *noise)
{
  double c[36];
  int d = md->d, i, st;
  companion(d, md->Mc, md->Rc, c);
  *noise = 8.0 * (double)(2 * d) * DBL_EPSILON * frob(2 * d, c);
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

/* KDK's matrix on the reduced state (v, q, ap), q = the acceleration's
 * part from the positions (schemes.c): a = -R (v + dt ap / 2) + q,
 * v' = v + dt a, q' = q + dt M v', ap' = a.  Order 3d, row-major. */
static void kdk_reduced(const sphstab__mode *md, double dt, double *A)
{
  int d = md->d, n = 3 * d, i, j, k;
  double arow[27];
  memset(A, 0, (size_t)(n * n) * sizeof *A);
  memset(arow, 0, sizeof arow);
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++) {
      arow[i * n + j] = -md->Rc[i * d + j];
      arow[i * n + d + j] = i == j ? 1.0 : 0.0;
      arow[i * n + 2 * d + j] = -0.5 * dt * md->Rc[i * d + j];
    }
  for (i = 0; i < d; i++)
    for (j = 0; j < n; j++) {
      A[i * n + j] = (i == j ? 1.0 : 0.0) + dt * arow[i * n + j];
      A[(2 * d + i) * n + j] = arow[i * n + j];
    }
  for (i = 0; i < d; i++)
    for (j = 0; j < n; j++) {
      double sum = 0.0;
      for (k = 0; k < d; k++)
        sum += md->Mc[i * d + k] * A[k * n + j];
      A[(d + i) * n + j] = (d + i == j ? 1.0 : 0.0) + dt * sum;
    }
}

/* KDK on the general path: the 3d roots of the reduced matrix and the
 * largest ln|lambda| / dt, 0 within the noise of dgeev's backward error. */
static int kdk_general(const sphstab__mode *md, double dt, double *re, double *im, double *rate)
{
  double A[81];
  int n = 3 * md->d, i, st;
  double noise, best = -HUGE_VAL;
  kdk_reduced(md, dt, A);
  noise = 8.0 * (double)n * DBL_EPSILON * frob(n, A);
  if ((st = sphstab__geev(n, A, re, im)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < n; i++) {
    double m = hypot(re[i], im[i]);
    double g = fabs(m - 1.0) <= noise ? 0.0 : log(m) / dt;
    best = fmax(best, g);
  }
  *rate = best;
  return SPHSTAB_OK;
}

int sphstab__mode_rate(const sphstab_scene *s, const sphstab__mode *md, double *rate)
{
  double best = -HUGE_VAL, dt = s->q.dt;
  sphstab_integrator ig = s->p.integrator;
  int i, d = md->d, st;
  if (md->commuting) {
    for (i = 0; i < d; i++) {
      double re[4], im[4], g;
      sphstab__scheme_roots(ig, md->r[i], md->m[i], dt, re, im, &g);
      best = fmax(best, g);
      if (g != g)
        return SPHSTAB_ENOCONV;
    }
  } else if (ig == SPHSTAB_INTEGRATOR_PEC) {
    double wr[6], wi[6], noise;
    if ((st = semi_omegas(md, wr, wi, &noise)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++) {
      double re[2], im[2], g, lim, jur;
      sphstab__pec_omega(wr[i], wi[i], dt, re, im, &g, &lim, &jur);
      best = fmax(best, g / dt);
    }
  } else if (ig == SPHSTAB_INTEGRATOR_KDK) {
    double re[9], im[9];
    if ((st = kdk_general(md, dt, re, im, &best)) != SPHSTAB_OK)
      return st;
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
    companion(d, md->Mc, md->Rc, c);
    noise = 8.0 * (double)(2 * d) * DBL_EPSILON * frob(2 * d, c);
    if ((st = sphstab__geev(2 * d, c, wr, wi)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++)
      best = fmax(best, fabs(wr[i]) <= noise ? 0.0 : wr[i]);
  }
  if (continuity(s) && best < 0.0)
    best = 0.0;
  *rate = best;
  return SPHSTAB_OK;
}

double sphstab__mode_lmax(const sphstab_scene *s, const sphstab__mode *md)
{
  double best;
  int i, d = md->d;
  if (!md->general)
    return md->lam[d - 1];
  best = -HUGE_VAL;
  for (i = 0; i < d; i++) {
    if (md->lim[i] == 0.0) {
      best = fmax(best, md->lam[i]);
    } else if (!s->visc_on) {
      best = fmax(best, fabs(md->lim[i]));
    } else {
      double g;
      if (sphstab__mode_semi(s, md, &g) != SPHSTAB_OK)
        return HUGE_VAL;
      best = fmax(best, g > 0.0 ? g * g : md->lam[i]);
    }
  }
  return best;
}

/* The largest real mu of det(c2 mu^2 I - cr mu R + M) = 0 (leapfrog:
 * c2 = 4, cr = 2; KDK: 4, 4), whose 1 / mu is where a root crosses -1. */
static int crossing(const sphstab__mode *md, double cr, double *mu)
{
  double A[9], B[9], c[36], wr[6], wi[6];
  int d = md->d, i, st;
  for (i = 0; i < d * d; i++) {
    A[i] = -0.25 * md->Mc[i];
    B[i] = -0.25 * cr * md->Rc[i];
  }
  companion(d, A, B, c);
  if ((st = sphstab__geev(2 * d, c, wr, wi)) != SPHSTAB_OK)
    return st;
  *mu = 0.0;
  for (i = 0; i < 2 * d; i++)
    if (wi[i] == 0.0 && wr[i] > *mu)
      *mu = wr[i];
  return SPHSTAB_OK;
}

int sphstab__mode_dtlimit(const sphstab_scene *s, const sphstab__mode *md, double *dt)
{
  double best = HUGE_VAL;
  sphstab_integrator ig = s->p.integrator;
  int i, d = md->d, st;
  for (i = 0; i < d; i++) {
    if (md->m[i] > 0.0) {
      *dt = 0.0; /* a growing mode for every dt */
      return SPHSTAB_OK;
    }
  }
  if (md->general && sphstab__mode_lmax(s, md) > md->tol) {
    *dt = 0.0; /* an eigenvalue pair off the real axis that grows (flutter) */
    return SPHSTAB_OK;
  }
  if (md->commuting) {
    for (i = 0; i < d; i++)
      best = fmin(best, sphstab__scheme_dt_limit(ig, md->r[i], md->m[i]));
  } else if (ig == SPHSTAB_INTEGRATOR_PEC) {
    double wr[6], wi[6], noise;
    if ((st = semi_omegas(md, wr, wi, &noise)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++) {
      double re[2], im[2], g, lim, jur;
      sphstab__pec_omega(wr[i], wi[i], s->q.dt, re, im, &g, &lim, &jur);
      best = fmin(best, lim);
    }
  } else {
    double mu;
    if ((st = crossing(md, ig == SPHSTAB_INTEGRATOR_KDK ? 4.0 : 2.0, &mu)) != SPHSTAB_OK)
      return st;
    best = mu > 0.0 ? 1.0 / mu : HUGE_VAL;
  }
  *dt = best;
  return SPHSTAB_OK;
}

double sphstab__mode_jury(const sphstab_scene *s, const sphstab__mode *md)
{
  double J[9], w[3], Q[9], dt = s->q.dt, cr;
  sphstab_integrator ig = s->p.integrator;
  int d = md->d, i, j;
  if (md->commuting) {
    double best = HUGE_VAL;
    for (i = 0; i < d; i++)
      best = fmin(best, sphstab__scheme_jury(ig, md->r[i], md->m[i], dt));
    return best;
  }
  if (ig == SPHSTAB_INTEGRATOR_PEC) {
    double wr[6], wi[6], noise, best = HUGE_VAL;
    if (semi_omegas(md, wr, wi, &noise) != SPHSTAB_OK)
      return -HUGE_VAL;
    for (i = 0; i < 2 * d; i++) {
      double re[2], im[2], g, lim, jur;
      sphstab__pec_omega(wr[i], wi[i], dt, re, im, &g, &lim, &jur);
      best = fmin(best, jur);
    }
    return best;
  }
  cr = ig == SPHSTAB_INTEGRATOR_KDK ? 4.0 : 2.0;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      J[i * d + j] = (i == j ? 4.0 : 0.0) - cr * dt * md->Rc[i * d + j] + dt * dt * md->Mc[i * d + j];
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


int sphstab__mode_eigenvalues(const sphstab_scene *s, const sphstab__mode *md, double *re,
                              double *im, size_t *n)
{
  double dt = s->q.dt;
  sphstab_integrator ig = s->p.integrator;
  int d = md->d, i, st;
  size_t k = 0;
  if (md->commuting) {
    for (i = 0; i < d; i++) {
      double r4[4], i4[4], g;
      size_t m = sphstab__scheme_roots(ig, md->r[i], md->m[i], dt, r4, i4, &g), j;
      if (g != g)
        return SPHSTAB_ENOCONV;
      for (j = 0; j < m; j++) {
        re[k] = r4[j];
        im[k++] = i4[j];
      }
    }
  } else if (ig == SPHSTAB_INTEGRATOR_PEC) {
    double wr[6], wi[6], noise;
    if ((st = semi_omegas(md, wr, wi, &noise)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++) {
      double g, lim, jur;
      sphstab__pec_omega(wr[i], wi[i], dt, re + k, im + k, &g, &lim, &jur);
      k += 2;
    }
  } else if (ig == SPHSTAB_INTEGRATOR_KDK) {
    double g;
    if ((st = kdk_general(md, dt, re, im, &g)) != SPHSTAB_OK)
      return st;
    k = (size_t)(3 * d);
  } else {
    double wr[6], wi[6], noise;
    if ((st = omegas(md, md->Mc, dt, wr, wi, &noise)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * d; i++) {
      re[k] = 1.0 + dt * wr[i];
      im[k++] = dt * wi[i];
    }
  }
  k += sphstab__scheme_neutral(ig, continuity(s), re + k, im + k);
  sphstab__sort_eig(k, re, im);
  *n = k;
  return SPHSTAB_OK;
}

void sphstab__mode_matrix(const sphstab_scene *s, const sphstab__mode *md, double *a, size_t *n)
{
  int d = md->d, i, j, l, N = 2 * d + (continuity(s) ? 1 : 0);
  double dt = s->q.dt, L[9];
  const double *M = continuity(s) ? md->K : md->M;
  if (s->remedy || s->p.integrator != SPHSTAB_INTEGRATOR_LEAPFROG) {
    /* The integrator's state, built by schemes.c from the mode's inputs
     * (the leapfrog without a remedy keeps the arithmetic below). */
    double p[3];
    for (i = 0; i < d; i++)
      p[i] = s->q.mass * md->t[i];
    sphstab__scheme_matrix(s->p.integrator, (size_t)d, continuity(s), md->R,
                           continuity(s) ? md->K : md->Ms, md->N, p, md->chi, dt, a, n);
    return;
  }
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
