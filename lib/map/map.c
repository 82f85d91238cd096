/* map.c: map cells: the verdict at the scene's dt, criterion sign, growth, dt_max in one call. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "analysis/source.h"
#include "core/num.h"
#include "kernel/kernel.h"
#include "scheme/eos.h"
#include "map/mapplan.h"
#include "plan/params.h"
#include "sphstab/map.h"

/*
 * Built on the public analysis (sphstab_stability, sphstab_max_growth_k,
 * sphstab_growth_rate_k) and the analysis' own search (one for the
 * verdict, dt_max and the fastest mode of a cell), criterion, verdict
 * of one mode and their round-off bounds (analysis/source.h), in
 * every dimension, so that a map states no rule of its own: the round-off
 * rule, the dt limit and the verdict are the library's.
 */

/* The criterion (sphstab_criterion's value) and its sign by the round-off
 * rule: within the round-off bound of the kernel terms at the criterion's
 * mode (or where the value is 0) the sign is 0. */
static int criterion(const sphstab_scene *sc, double *value, int *sign)
{
  double v, bound, c;
  int st = sphstab__criterion(sc, &v, &bound);
  if (st != SPHSTAB_OK)
    return st;
  if (!sphstab__finite(v) || sphstab__unscale(v, SPHSTAB__E_CRITERION(sc), &c) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *value = c + 0.0;
  *sign = fabs(v) <= bound || c == 0.0 ? 0 : c > 0.0 ? 1 : -1;
  return SPHSTAB_OK;
}

/* Whether one of the criterion's zone-boundary modes (the source's points:
 * theta = pi in 1D) grows for every dt: 1 or 0, into *grows, from sign,
 * the criterion's.  Where S is symmetric or without viscosity the sign
 * decides (docs/theory.md sections 7 and 14: a positive eigenvalue, or
 * real part, of the kernel terms there grows for every dt).  With
 * viscosity and S not symmetric it does not: the damping can stabilise a
 * mode whose kernel terms have an eigenvalue of positive real part, and
 * destabilise one whose eigenvalues all have negative real parts
 * (docs/theory.md 11.2), so there each mode's own verdict decides
 * (sphstab__mode_verdict: UNSTABLE), at the cost of one mode and its
 * semi-discrete roots per point, and only in such scenes, so that the
 * rest keep the sign's answer. */
static int boundary_grows(const sphstab_scene *sc, int sign, int *grows)
{
  const sphstab__source *src = sphstab__source_of(sc);
  double k[8][3];
  size_t i, n;
  sphstab_verdict v;
  int st;
  *grows = sign > 0;
  if (!sc->visc_on || sphstab__s_symmetric(sc))
    return SPHSTAB_OK;
  n = src->points(sc, k);
  *grows = 0;
  for (i = 0; i < n && !*grows; i++) {
    if ((st = sphstab__mode_verdict(sc, k[i], &v, NULL)) != SPHSTAB_OK)
      return st;
    *grows = v == SPHSTAB_UNSTABLE;
  }
  return SPHSTAB_OK;
}

/* The verdict for every dt and the dt limit of the one mode theta: the
 * sign of its largest eigenvalue of S by the round-off rule, and its limit
 * with the neutral modes' S taken as 0. */
static int mode_stability(const sphstab_scene *sc, const double *theta, sphstab_verdict *v,
                          double *dt_max)
{
  double dt;
  int st = sphstab__mode_verdict(sc, theta, v, &dt);
  if (st != SPHSTAB_OK)
    return st;
  if (dt < HUGE_VAL && sphstab__unscale(dt, SPHSTAB__E_TIME(sc), &dt) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *dt_max = dt;
  return SPHSTAB_OK;
}

/* The cell verdict from the verdict for every dt, dt_max and the scene's dt. */
static sphstab_cell_verdict cell_verdict(sphstab_verdict v, double dt_max, double dt)
{
  if (v == SPHSTAB_UNSTABLE)
    return SPHSTAB_CELL_UNSTABLE;
  if (dt > dt_max)
    return SPHSTAB_CELL_UNSTABLE_DT;
  return v == SPHSTAB_MARGINAL ? SPHSTAB_CELL_MARGINAL : SPHSTAB_CELL_STABLE;
}

int sphstab_cell_eval(const sphstab_scene *sc, const double *theta, unsigned what,
                      sphstab_cell *cell)
{
  sphstab_cell c;
  sphstab_params p;
  sphstab__result res;
  size_t dim, a;
  int st, searched = 0;

  if (sc == NULL || cell == NULL || (what & ~SPHSTAB_CELL_ALL) != 0)
    return SPHSTAB_EINVAL;
  if ((st = sphstab_scene_get_params(sc, &p)) != SPHSTAB_OK)
    return st;
  dim = sphstab_scene_dim(sc);
  memset(&c, 0, sizeof c);
  if (theta != NULL) {
    for (a = 0; a < dim && a < 3; a++) {
      if (!sphstab__finite(theta[a]))
        return SPHSTAB_EDOM;
      c.theta[a] = theta[a];
    }
  }
  if (what & (SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_DT_MAX)) {
    /* Every mode: the one search (sphstab_stability's, or its answers
     * kept by the scene), whose result the growth below reads as
     * sphstab_max_growth_k would, so that each grid point is visited once
     * per state. */
    if (theta == NULL) {
      if ((st = sphstab__search_kept(sc, &res)) == SPHSTAB_OK &&
          (st = sphstab__result_dt(sc, &res, &c.dt_max)) == SPHSTAB_OK)
        c.scene_verdict = res.verdict;
      searched = 1;
    } else {
      st = mode_stability(sc, theta, &c.scene_verdict, &c.dt_max);
    }
    if (st != SPHSTAB_OK)
      return st;
    c.computed |= SPHSTAB_CELL_DT_MAX;
    if (what & SPHSTAB_CELL_VERDICT) {
      c.verdict = cell_verdict(c.scene_verdict, c.dt_max, p.dt);
      c.computed |= SPHSTAB_CELL_VERDICT;
    }
  }
  if (what & SPHSTAB_CELL_CRITERION) {
    if ((st = criterion(sc, &c.criterion, &c.criterion_sign)) != SPHSTAB_OK ||
        (st = boundary_grows(sc, c.criterion_sign, &c.boundary_grows)) != SPHSTAB_OK)
      return st;
    c.computed |= SPHSTAB_CELL_CRITERION;
  } else {
    c.boundary_grows = -1;
  }
  if (what & SPHSTAB_CELL_GROWTH) {
    st = theta != NULL ? sphstab_growth_rate_k(sc, theta, &c.rate)
         : searched    ? sphstab__result_rate(sc, &res, c.theta, &c.rate)
                       : sphstab_max_growth_k(sc, c.theta, &c.rate);
    if (st != SPHSTAB_OK)
      return st;
    c.computed |= SPHSTAB_CELL_GROWTH;
  }
  *cell = c;
  return SPHSTAB_OK;
}

int sphstab_material_from_stress(const sphstab_scene *sc, double stress, double sound_speed,
                                 double *rho0, double *bulk_modulus)
{
  sphstab_params p;
  double rho, c2rho, K, r0;
  int st;
  if (sc == NULL || rho0 == NULL || bulk_modulus == NULL)
    return SPHSTAB_EINVAL;
  rho = sphstab_scene_density(sc);
  if (!sphstab__finite(stress) || !sphstab__positive(sound_speed))
    return SPHSTAB_EDOM;
  sphstab_scene_get_params(sc, &p);
  c2rho = sound_speed * sound_speed * rho;
  st = sphstab__eos_get(p.eos)->from_stress(rho, stress, c2rho, p.gamma, p.background_pressure, &r0,
                                            &K);
  if (st != SPHSTAB_OK)
    return st;
  if (!sphstab__positive(r0))
    return SPHSTAB_EDOM;
  *rho0 = r0;
  *bulk_modulus = K;
  return SPHSTAB_OK;
}

/* The shape of a stress tensor that dim reads (the helper below): finite,
 * symmetric to 64 eps of its largest entry, and 0 where dim does not
 * read it. */
static int stress_tensor_ok(const double *sg, size_t dim)
{
  double big = 0.0, tol;
  int i;
  for (i = 0; i < 9; i++) {
    if (!sphstab__finite(sg[i]))
      return 0;
    big = fmax(big, fabs(sg[i]));
  }
  tol = 64.0 * DBL_EPSILON * big;
  if (fabs(sg[1] - sg[3]) > tol || fabs(sg[2] - sg[6]) > tol || fabs(sg[5] - sg[7]) > tol)
    return 0;
  if (dim == 1)
    return sg[1] == 0.0 && sg[2] == 0.0 && sg[3] == 0.0 && sg[5] == 0.0 && sg[6] == 0.0 &&
           sg[7] == 0.0;
  return dim == 3 || (sg[2] == 0.0 && sg[5] == 0.0 && sg[6] == 0.0 && sg[7] == 0.0);
}

int sphstab_material_from_stress_tensor(const sphstab_scene *sc, const double sigma[9],
                                        double sound_speed, double *rho0, double *bulk_modulus,
                                        double deviatoric[9])
{
  double iso, dev[9], r0, K;
  size_t dim;
  int i, st;
  if (sc == NULL || sigma == NULL || rho0 == NULL || bulk_modulus == NULL || deviatoric == NULL)
    return SPHSTAB_EINVAL;
  dim = sphstab_scene_dim(sc);
  if (!stress_tensor_ok(sigma, dim))
    return SPHSTAB_EDOM;
  iso = (sigma[0] + sigma[4] + sigma[8]) / 3.0;
  if ((st = sphstab_material_from_stress(sc, iso, sound_speed, &r0, &K)) != SPHSTAB_OK)
    return st;
  /* The deviator, symmetrised (the two triangles agree to 64 eps) as the
   * midpoint a + (b - a) / 2, which does not overflow where a + b would
   * (a diagonal entry near DBL_MAX), and only what dim reads.  A deviator
   * that is not representable (sigma_xx - sigma_iso, or 2D's
   * -(xx + yy), beyond DBL_MAX) is EDOM, not an infinity with OK. */
  for (i = 0; i < 9; i++) {
    double a = sigma[i], b = sigma[3 * (i % 3) + i / 3];
    dev[i] = a + 0.5 * (b - a) - (i % 4 == 0 ? iso : 0.0);
  }
  if (dim == 1)
    for (i = 1; i < 9; i++)
      dev[i] = 0.0;
  if (dim == 2)
    dev[8] = -(dev[0] + dev[4]);
  for (i = 0; i < 9; i++)
    if (!sphstab__finite(dev[i]))
      return SPHSTAB_EDOM;
  *rho0 = r0;
  *bulk_modulus = K;
  memcpy(deviatoric, dev, sizeof dev);
  return SPHSTAB_OK;
}

double sphstab_h_over_dx_limit(const sphstab_kernel *k)
{
  double kappa = sphstab_kernel_support(k != NULL ? k : sphstab__kernel_default());
  if (!sphstab__positive(kappa))
    return SPHSTAB__NAN;
  /* sphstab__shell_count accepts kappa h/dx < SPHSTAB__MAX_SHELLS + 1. */
  return ((double)SPHSTAB__MAX_SHELLS + 1.0) / kappa;
}

/* The cost model is the map plan's (mapcost.c), here in units of
 * SPHSTAB__MAP_SECONDS_PER_TERM. */
int sphstab_cell_cost(const sphstab_params *p, const double *theta, unsigned what, double *plan,
                      double *cell)
{
  sphstab_params q;
  double pl, ce;
  int st;
  if ((what & ~SPHSTAB_CELL_ALL) != 0 || sphstab__params_import(p, &q) != SPHSTAB_OK)
    return SPHSTAB_EINVAL;
  q.dt = 1.0; /* not part of the cost */
  if ((st = sphstab_params_check(&q)) != SPHSTAB_OK ||
      (st = sphstab__map_cost_params(&q, theta, what, &pl, &ce)) != SPHSTAB_OK)
    return st;
  if (plan)
    *plan = pl / SPHSTAB__MAP_SECONDS_PER_TERM;
  if (cell)
    *cell = ce / SPHSTAB__MAP_SECONDS_PER_TERM;
  return SPHSTAB_OK;
}

/* s(theta) / (1 - cos theta) of a 1D scene, and the round-off bound of the
 * same ratio; 1 - cos theta = 2 sin^2(theta / 2) without cancellation. */
static int shat(const sphstab_scene *sc, double theta, double *f, double *bound)
{
  double r, s, b, a = sin(0.5 * theta), vers = 2.0 * a * a;
  int st;
  if ((st = sphstab_rs(sc, theta, &r, &s)) != SPHSTAB_OK ||
      (st = sphstab_s_roundoff(sc, theta, &b)) != SPHSTAB_OK)
    return st;
  *f = s / vers;
  *bound = b / vers;
  return SPHSTAB_OK;
}

int sphstab_long_wave_speed(const sphstab_scene *sc, double *speed)
{
  sphstab_params p;
  double t, f1, f2, b1, b2, lim, bound, v;
  int st;
  if (sc == NULL || speed == NULL)
    return SPHSTAB_EINVAL;
  if (sphstab_scene_dim(sc) != 1)
    return SPHSTAB_ENOTSUP;
  if ((st = sphstab_scene_get_params(sc, &p)) != SPHSTAB_OK)
    return st;
  /* f(theta) = L + a theta^2 + b theta^4 + ..., with a and b of order n^2 L
   * and n^4 L: at n theta <= 1e-3 the extrapolation (4 f(t/2) - f(t)) / 3
   * cancels the theta^2 term and leaves (n theta)^4 ~ 1e-12 relative. */
  t = 1e-3 / ((double)sphstab_scene_shells(sc) + 1.0);
  if ((st = shat(sc, t, &f1, &b1)) != SPHSTAB_OK ||
      (st = shat(sc, 0.5 * t, &f2, &b2)) != SPHSTAB_OK)
    return st;
  lim = (4.0 * f2 - f1) / 3.0;
  bound = (4.0 * b2 + b1) / 3.0;
  if (lim > bound)
    return SPHSTAB_EDOM;
  v = lim < -bound ? p.dx * sqrt(-0.5 * lim) : 0.0; /* 0: zero to round-off */
  if (!sphstab__finite(v))
    return SPHSTAB_EDOM;
  *speed = v;
  return SPHSTAB_OK;
}
