/* eigenmode.c: the one place where the integrator uses the analysis: a start on the growing eigenvector of the scene's amplification matrix (set_eigenmode, set_eigenmode_k). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "core/num.h"
#include "plan/params.h"
#include "plan/solid.h"
#include "sim/sim.h"

/*
 * The analysis chooses the initial state only: the scene's matrix at the
 * wave's theta gives the eigenvector of the eigenvalue of largest modulus,
 * which is written into the simulation's state table row by row in the
 * basis order of the matrix (lib/sim/sim.h: the velocity, the displacement,
 * the density, then what the time integrator keeps) as cos(k.X) patterns,
 * or -sin(k.X) for a row whose basis holds -i times the field (the
 * density).  The integrator's forces never see the analysis.
 *
 * The schemes of version 0.2 (the leapfrog without remedies, the linear
 * EOS) keep their starts bit for bit: in 1D the closed-form eigenvector of
 * the 2x2 matrix on (dv, dx), in 2D/3D dgeev's on the (v, x[, zeta])
 * matrix, both as displacements and velocities only (continuity: the
 * density by summation in set_state; the eigenvectors with lambda != 1
 * have zeta = m t.u, so that is theirs).
 */

/* 1 if p is a scheme of version 0.2, whose eigenmode starts are kept bit
 * for bit. */
static int plain_scheme(const sphstab_params *p)
{
  return !sphstab__params_solid(p) && p->as_epsilon == 0.0 && p->as_epsilon_c == 0.0 &&
         p->xsph_epsilon == 0.0 && p->eos == SPHSTAB_EOS_LINEAR &&
         p->integrator == SPHSTAB_INTEGRATOR_LEAPFROG;
}

/* The eigenvector of the real eigenvalue of largest modulus of the n x n
 * row-major matrix a (LAPACK dgeev on a copy); SPHSTAB_EDOM if that
 * eigenvalue is complex or LAPACK fails. */
static int growing_eigenvector(const double *a, size_t n, double *vec)
{
  double m[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER];
  double vr[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
  size_t i, best = 0;
  lapack_int info;
  memcpy(m, a, n * n * sizeof *m);
  info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', (lapack_int)n, m, (lapack_int)n, re, im, NULL, 1,
                       vr, (lapack_int)n);
  if (info != 0)
    return SPHSTAB_EDOM;
  for (i = 1; i < n; i++)
    if (hypot(re[i], im[i]) > hypot(re[best], im[best]))
      best = i;
  if (im[best] != 0.0)
    return SPHSTAB_EDOM; /* a complex pair: no real growing eigenvector */
  for (i = 0; i < n; i++)
    vec[i] = vr[i * n + best];
  return SPHSTAB_OK;
}

/* set_state on the displacements px[a] cos(k.X) and velocities pv[a] cos(k.X)
 * of the reduced wave w (ENOMEM, or set_state's status). */
static int start_cos(sphstab_sim *sim, const unsigned long long w[3], const double *px,
                     const double *pv)
{
  size_t d = sim->dim, M = sim->count * d, q, a;
  double *xv = (double *)malloc(2 * M * sizeof *xv);
  int st;
  if (xv == NULL)
    return SPHSTAB_ENOMEM;
  for (q = 0; q < sim->count; q++) {
    double c, s;
    int neutral;
    sphstab__sim_trig(sim, w, q, &c, &s, &neutral);
    for (a = 0; a < d; a++) {
      xv[q * d + a] = px[a] * c;
      xv[M + q * d + a] = pv[a] * c;
    }
  }
  st = sphstab_sim_set_state(sim, xv, xv + M);
  free(xv);
  return st;
}

/* Start on the eigenvector vec of the scheme's amplification matrix on the
 * reduced wave w, every row of the state table from it, scaled by sc.  EDOM
 * (nothing changed) if a value is not representable; ENOMEM. */
static int set_from_eigenvector(sphstab_sim *sim, const unsigned long long w[3], const double *vec,
                                double sc)
{
  size_t d = sim->dim, N = sim->count, q, a, i, b;
  double px[3], pv[3];
  int st;
  /* Every value first: a start that cannot be represented changes nothing. */
  for (i = 0, b = 0; i < sim->nrows; b += sim->rows[i++].comps)
    for (a = 0; a < sim->rows[i].comps; a++) {
      const sphstab__row *r = &sim->rows[i];
      double u = sc * vec[b + a];
      if (!sphstab__finite(u) || !(fabs(u) <= r->bound) || (r->positive && !(fabs(u) < r->zero[0])))
        return SPHSTAB_EDOM;
    }
  for (a = 0; a < d; a++) {
    pv[a] = sc * vec[a];
    px[a] = sc * vec[d + a];
  }
  if ((st = start_cos(sim, w, px, pv)) != SPHSTAB_OK)
    return st;
  /* The rows beyond v and x (set_state has set those and reset the rest). */
  for (i = 2, b = 2 * d; i < sim->nrows; b += sim->rows[i++].comps) {
    const sphstab__row *r = &sim->rows[i];
    double *x = sphstab__sim_values(sim, r);
    for (q = 0; q < N; q++) {
      double c, s;
      int neutral;
      sphstab__sim_trig(sim, w, q, &c, &s, &neutral);
      for (a = 0; a < r->comps; a++)
        x[q * r->comps + a] = sphstab__row_store(r, sc * vec[b + a] * (r->quadrature ? -s : c));
    }
  }
  sphstab__step_touch(sim->step);
  return SPHSTAB_OK;
}

/* The start on the growing eigenvector of the scene's amplification
 * matrix at theta (one per axis) on the reduced wave w, its position part
 * scaled to length |amplitude|: with every row of the state table (1D: the
 * position part +|amplitude|), or for a plain scheme as displacements and
 * velocities only.  EINVAL for a matrix of another order than the
 * simulation's state (a plain scheme: not 2 d to 7). */
static int start_eigen(sphstab_sim *sim, const sphstab_scene *scene, const unsigned long long w[3],
                       const double *theta, double amplitude, int plain)
{
  double A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], vec[SPHSTAB_MAX_ORDER], un = 0.0, px[3], pv[3];
  size_t a, d = sim->dim, m = 0;
  int st;
  if (sphstab_scene_order(scene) > SPHSTAB_MAX_ORDER)
    return SPHSTAB_EINVAL;
  if ((st = sphstab_amplification_k(scene, theta, A, &m)) != SPHSTAB_OK)
    return st;
  if (plain ? m < 2 * d || m > 7 : m != sphstab__sim_order(sim))
    return SPHSTAB_EINVAL;
  if ((st = growing_eigenvector(A, m, vec)) != SPHSTAB_OK)
    return st;
  for (a = 0; a < d; a++)
    un += vec[d + a] * vec[d + a];
  un = sqrt(un);
  if (!(un > 0.0))
    return SPHSTAB_EDOM; /* a pure velocity or density mode */
  if (!plain) {
    if (d == 1 && vec[1] < 0.0)
      un = -un;
    return set_from_eigenvector(sim, w, vec, fabs(amplitude) / un);
  }
  for (a = 0; a < d; a++) {
    px[a] = fabs(amplitude) * vec[d + a] / un;
    pv[a] = fabs(amplitude) * vec[a] / un;
  }
  return start_cos(sim, w, px, pv);
}

/* The scene's parameters against the simulation's (EINVAL for another
 * scheme). */
static int scene_ok(const sphstab_sim *sim, const sphstab_scene *scene)
{
  sphstab_params sp;
  sphstab_scene_get_params(scene, &sp);
  return sphstab__params_equal(&sp, &sim->p) ? SPHSTAB_OK : SPHSTAB_EINVAL;
}

int sphstab_sim_set_eigenmode(sphstab_sim *sim, const sphstab_scene *scene, size_t k,
                              double amplitude)
{
  unsigned long long w[3] = {0, 0, 0};
  double r, sv, dt, a00, a01, a10, a11, B, D, lam, u0, u1, px, pv, theta;
  int st;
  if (sim == NULL || scene == NULL)
    return SPHSTAB_EINVAL;
  if (!sim->periodic || sim->dim > 1)
    return SPHSTAB_ENOTSUP; /* 2D/3D: sphstab_sim_set_eigenmode_k */
  if (k > sim->n / 2 || k == 0 || !sphstab__finite(amplitude))
    return SPHSTAB_EDOM;
  if ((st = scene_ok(sim, scene)) != SPHSTAB_OK)
    return st;
  theta = k == sim->n - k ? SPHSTAB__PI : 2.0 * SPHSTAB__PI * (double)k / (double)sim->n;
  w[0] = k;
  if (!plain_scheme(&sim->p))
    return start_eigen(sim, scene, w, &theta, amplitude, 0); /* the scene's dim is 1 */
  if ((st = sphstab_rs(scene, theta, &r, &sv)) != SPHSTAB_OK)
    return st;
  /* The 2x2 matrix on (dv, dx); for continuity density its eigenvectors are
   * those of the summation subspace drho = 2 i m S1 dx, which set_state
   * enters by initialising rho by summation. */
  dt = sim->p.dt;
  a00 = 1.0 - r * dt;
  a01 = sv * dt;
  a10 = dt * (1.0 - r * dt);
  a11 = 1.0 + sv * dt * dt;
  B = 0.5 * (a00 + a11);
  D = sv * dt * dt + 0.25 * (sv * dt * dt - r * dt) * (sv * dt * dt - r * dt);
  if (D < 0.0)
    return SPHSTAB_EDOM; /* complex pair: no real growing eigenvector */
  lam = B >= 0.0 ? B + sqrt(D) : B - sqrt(D);
  /* (A - lam I) u = 0: u = (a01, lam - a00) or (lam - a11, a10), whichever
   * is larger (the better-conditioned row). */
  if (fabs(a01) + fabs(lam - a00) >= fabs(lam - a11) + fabs(a10)) {
    u0 = a01;
    u1 = lam - a00;
  } else {
    u0 = lam - a11;
    u1 = a10;
  }
  if (u1 == 0.0)
    return SPHSTAB_EDOM;
  px = fabs(amplitude);
  pv = fabs(amplitude) * (u0 / u1); /* dv per unit dx */
  return start_cos(sim, w, &px, &pv);
}

int sphstab_sim_set_eigenmode_k(sphstab_sim *sim, const sphstab_scene *scene, const long *nwave,
                                double amplitude)
{
  unsigned long long w[3];
  double theta[3];
  size_t d, a;
  int st, zero = 1;
  if (sim == NULL || scene == NULL || nwave == NULL)
    return SPHSTAB_EINVAL;
  if (!sim->periodic)
    return SPHSTAB_ENOTSUP;
  d = sim->dim;
  if (!sphstab__finite(amplitude))
    return SPHSTAB_EDOM;
  if ((st = scene_ok(sim, scene)) != SPHSTAB_OK)
    return st;
  sphstab__sim_wave(sim, nwave, w);
  for (a = 0; a < d; a++) {
    /* theta_a = k_a dx = 2 pi nwave_a dx / box_a, from the reduced integer
     * (the analysis is periodic over the reciprocal lattice of the box). */
    theta[a] = 2.0 * SPHSTAB__PI * (double)w[a] * sim->p.dx / sim->box[a];
    zero &= w[a] == 0;
  }
  if (zero)
    return SPHSTAB_EDOM; /* k = 0 is a translation, not a mode */
  return start_eigen(sim, scene, w, theta, amplitude, plain_scheme(&sim->p));
}
