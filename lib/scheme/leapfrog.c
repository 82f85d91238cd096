/* leapfrog.c: the paper's leapfrog as an integrator row: its kick-drift matrix (shared with KDK), the cancellation-free roots of a pair and the general path of a mode. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "core/eig.h"
#include "core/num.h"
#include "core/roots.h"
#include "scheme/integrators.h"

/*
 * docs/theory.md sections 5, 6 and 12.2.  With the velocity of the viscous
 * term lagged, v' = v + dt a(x, v, w), x' = x + dt chi v', w' = w + dt p.v'
 * on the state (v^{n-1/2}, x^n[, w^n]).  A decoupled pair (r, s) has
 * lambda^2 - (2 + s dt^2 - r dt) lambda + (1 - r dt) = 0, whose roots,
 * rate and Jury limit dt <= 4 / (r + sqrt(r^2 - 4 s)) are core/roots.h's,
 * cancellation-free at every dt.  On the general path lambda = 1 + dt
 * nu, where nu solves det(nu^2 I + nu (Rc - dt Mc) - Mc) = 0 (the
 * characteristic polynomial divided by dt^2: nothing cancels near
 * lambda = 1 at small dt or long waves), each root refined by the pair of
 * its eigenvector (general.c).
 */

void sphstab__kick_drift_matrix(const sphstab__integrator_type *it, const sphstab__mode *md,
                                double dt, double *a)
{
  size_t d = (size_t)md->d, ns = (size_t)md->ns, c = md->continuity ? 1 : 0, ny, na, i, j, k;
  size_t N = sphstab__scheme_order(it, d, md->continuity, ns);
  double F[SPHSTAB__MAX_NY * SPHSTAB__MAX_NY], av[3 * SPHSTAB__MAX_ORDER];
  sphstab__mode_F(md, F, &ny);
  memset(a, 0, N * N * sizeof *a);
  /* The velocity rows: v' = v + dt a, with a's row over the state
   * (leapfrog: a = F_v y; KDK: a = F_v y - (dt/2) R a^{n-1}). */
  na = it->accel ? N : ny;
  memset(av, 0, sizeof av);
  for (i = 0; i < d; i++) {
    for (j = 0; j < ny; j++)
      av[i * na + j] = F[i * ny + j];
    if (it->accel)
      for (j = 0; j < d; j++)
        av[i * na + ny + j] = -0.5 * dt * md->R[i * d + j];
  }
  for (i = 0; i < d; i++)
    for (j = 0; j < na; j++)
      a[i * N + j] = (i == j ? 1.0 : 0.0) + dt * av[i * na + j];
  /* x' = x + dt chi v', w' = w + dt p.v', Sigma' = Sigma + dt P v'. */
  for (i = 0; i < d; i++)
    for (j = 0; j < na; j++)
      a[(d + i) * N + j] = (d + i == j ? 1.0 : 0.0) + md->chi * dt * a[i * N + j];
  if (md->continuity)
    for (j = 0; j < na; j++) {
      double sum = 0.0;
      for (k = 0; k < d; k++)
        sum += md->p[k] * a[k * N + j];
      a[2 * d * N + j] = (2 * d == j ? 1.0 : 0.0) + dt * sum;
    }
  for (i = 0; i < ns; i++)
    for (j = 0; j < na; j++) {
      double sum = 0.0;
      for (k = 0; k < d; k++)
        sum += md->P[i * d + k] * a[k * N + j];
      a[(2 * d + c + i) * N + j] = (2 * d + c + i == j ? 1.0 : 0.0) + dt * sum;
    }
  /* KDK's stored acceleration a^n. */
  if (it->accel)
    for (i = 0; i < d; i++)
      for (j = 0; j < na; j++)
        a[(ny + i) * N + j] = av[i * na + j];
}

static size_t roots(const sphstab__integrator_type *it, double r, double sv, double dt, double *re,
                    double *im, double *rate, double *ln)
{
  (void)it;
  sphstab__roots_ln(r, sv, dt, re, im, rate, ln);
  return 2;
}

static double rate(const sphstab__integrator_type *it, double r, double sv, double dt)
{
  double rdt = r * dt, sdt2 = sv * dt * dt, g, re[2], im[2];
  (void)it;
  /* roots_plain's rate alone (the same operations, so the same bits):
   * the maps and searches need no eigenvalues. */
  if (sphstab__roots_plain_ok(sv, rdt, sdt2))
    return sphstab__rate_plain(rdt, sdt2, dt);
  sphstab__roots(r, sv, dt, re, im, &g);
  return g;
}

static double limit(const sphstab__integrator_type *it, double r, double sv)
{
  (void)it;
  return sphstab__dt_limit(r, sv);
}

/* s dt^2 - 2 r dt + 4: negative exactly where a root lies below -1 (or
 * r dt > 2), the time-step instability of docs/theory.md section 12.2. */
static double jury(const sphstab__integrator_type *it, double r, double sv, double dt)
{
  (void)it;
  return sv * dt * dt - 2.0 * r * dt + 4.0;
}

/* The general path (general.c): lambda = 1 + dt nu with
 * nu^2 I + nu (Rc - dt Mc) - Mc = 0 (the characteristic polynomial divided
 * by dt^2), each root refined by its pair; beyond 2^900 the scaled form. */
static int general_roots(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                         double *re, double *im, double *rate_out)
{
  double P[18];
  int d = md->d, i;
  for (i = 0; i < d * d; i++) {
    P[i] = -md->Mc[i];
    P[d * d + i] = md->Rc[i] - dt * md->Mc[i];
  }
  return sphstab__general_nu(it, md, dt, 1.0, 2, P, 1.0, re, im, rate_out);
}

/* The row: (v, x[, w]) once, core/roots.h's pair, the omega companion of
 * the general path and the crossing of -1 at cross = 2. */
/* clang-format off */
const sphstab__integrator_type sphstab__leapfrog = {
    .name = "leapfrog", .copies = 1, .accel = 0, .nneutral = 1, .neutral = {1.0},
    .matrix = sphstab__kick_drift_matrix, .npair = 2, .roots = roots, .rate = rate,
    .dt_limit = limit, .jury = jury, .general_roots = general_roots,
    SPHSTAB__CROSSING_ROW(2.0)};
/* clang-format on */
