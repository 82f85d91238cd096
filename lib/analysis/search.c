/* search.c: the one search over any source's modes (the verdict, dt_max and the fastest mode from one set of records) and the criterion at the source's zone-boundary modes. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "analysis/source.h"
#include "core/eig.h"

/*
 * The verdict, dt_max and the fastest-growing mode come from one search,
 * so that they cannot contradict each other: every mode the search
 * evaluates updates the same records with the same round-off rule
 * (modes.c), so a mode with lambda_max(M) above its round-off bound makes
 * the verdict unstable, dt_max 0 and the rate positive at once.  The
 * search, written once for every source (source.h):
 *
 *   1. the source's grid: every point visited, and every strict local
 *      minimum of each of the objectives (-(lambda_max - tol) / phi,
 *      the dt limit, -rate, the Jury indicator, and where M is not
 *      symmetric the pair gap of source.h) refined by the source's
 *      local method (1D: Brent on the bracket of grid neighbours; the
 *      zone: a compass search from the 8 best);
 *   2. the bands: a mode grows where lambda_max > 0 or where the Jury
 *      indicator is negative, and flutter where the pair gap is negative
 *      (a growth without viscosity), and a band of any kind narrower than the
 *      grid spacing is invisible to the rate's scan (between grid points
 *      the rate is flat or monotone); the indicators are smooth with
 *      strict extrema, so where the lowest point of one shows a band, the
 *      rate is refined there too (the pair gap's from its refined
 *      minimum: such a band opens between grid points);
 *   3. the criterion's modes (the source's zone-boundary modes);
 *   4. the long-wave limit k -> 0, where M and phi vanish together, from
 *      the plan's limits, and where it is unstable the rate toward it
 *      along its most unstable direction (a band that may end before the
 *      grid's first point).
 *
 * What this guarantees: every grid point, every criterion mode and the
 * long-wave limit are in the records, so the fastest rate is at least the
 * best of the grid and dt_max at most its smallest limit; the refinements
 * only improve on them; an unstable long-wave limit comes with a growing
 * mode.  A band narrower than the grid spacing that falls
 * between grid points, and that does not show in a neighbouring grid
 * point's indicators, can be missed.  Cost: the source's pass over its
 * planned grid and a bounded number of refinement evaluations.
 */

/* Visit the mode at k (the criterion's modes, the long-wave ray): its
 * rate (-DBL_MAX where it failed). */
static double visit_at(sphstab__search *S, const sphstab__source *src, const double *k)
{
  sphstab__wsums u;
  sphstab__mode md;
  double val[SPHSTAB__NOBJ];
  src->sums(S->s, k, 0, &u);
  sphstab__visit(S, src->mode(S->s, &u, SPHSTAB__MODE_SEARCH, &md), &md, k, val);
  return -val[SPHSTAB__OBJ_RATE];
}

#define RAY_STEPS 64
#define RAY_GOLDEN 40

/* The rate at t n, visited. */
static double ray_at(sphstab__search *S, const sphstab__source *src, const double *n, double t)
{
  double k[3] = {t * n[0], t * n[1], t * n[2]};
  return visit_at(S, src, k);
}

/*
 * The long-wave band: where the long-wave limit is unstable, every mode
 * along its most unstable direction n grows as k -> 0 (M ~ |k|^2 M2(n)
 * with M2(n) above its round-off bound), but the band may end before the
 * grid's first point (FCC with per-particle artificial stress in tension:
 * |k| dx < 0.04).  So the rate is visited at t n for t = t0 2^-j, down
 * until it has been positive and falls again (inside the band the rate
 * rises from its edge and falls as t -> 0, like t), and the best is
 * refined by golden section on its bracket.  At most RAY_STEPS +
 * RAY_GOLDEN visits.
 */
static void long_wave_ray(sphstab__search *S, const sphstab__source *src, const double *n,
                          double t0)
{
  const double gr = 0.6180339887498949;
  double best = -HUGE_VAL, tb = 0.0, prev = -HUGE_VAL, lo, hi, a, b, fa, fb;
  int j;
  for (j = 1; j <= RAY_STEPS; j++) {
    double t = ldexp(t0, -j), g = ray_at(S, src, n, t);
    if (g > best) {
      best = g;
      tb = t;
    }
    if (best > 0.0 && g < prev)
      break;
    prev = g;
  }
  if (!(best > 0.0))
    return;
  /* Golden section for the largest rate on [tb / 2, 2 tb] (the records
   * keep the best visited). */
  lo = 0.5 * tb;
  hi = 2.0 * tb;
  a = hi - gr * (hi - lo);
  b = lo + gr * (hi - lo);
  fa = ray_at(S, src, n, a);
  fb = ray_at(S, src, n, b);
  for (j = 0; j < RAY_GOLDEN; j++) {
    if (fa >= fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - gr * (hi - lo);
      fa = ray_at(S, src, n, a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + gr * (hi - lo);
      fb = ray_at(S, src, n, b);
    }
  }
}

int sphstab__search_run(const sphstab_scene *s, sphstab__result *res)
{
  const sphstab__source *src = sphstab__source_of(s);
  sphstab__search S;
  double best[SPHSTAB__NOBJ][3], f[SPHSTAB__NOBJ], k[8][3], dir[3], t0;
  size_t i, n;
  int st;
  sphstab__search_init(&S, s);
  if ((st = src->scan(&S, best, f)) != SPHSTAB_OK)
    return st;
  if ((f[SPHSTAB__OBJ_UP] < 0.0 &&
       (st = src->refine(&S, SPHSTAB__OBJ_RATE, best[SPHSTAB__OBJ_UP])) != SPHSTAB_OK) ||
      (f[SPHSTAB__OBJ_JURY] < 0.0 &&
       (st = src->refine(&S, SPHSTAB__OBJ_RATE, best[SPHSTAB__OBJ_JURY])) != SPHSTAB_OK) ||
      (f[SPHSTAB__OBJ_PAIR] < 0.0 &&
       (st = src->refine(&S, SPHSTAB__OBJ_RATE, best[SPHSTAB__OBJ_PAIR])) != SPHSTAB_OK))
    return st;
  n = src->points(s, k);
  for (i = 0; i < n; i++)
    visit_at(&S, src, k[i]);
  if (src->long_wave(&S, dir, &t0))
    long_wave_ray(&S, src, dir, t0);
  if (S.st != SPHSTAB_OK)
    return S.st;
  res->verdict = S.up > 0.0 ? SPHSTAB_UNSTABLE : S.mp >= 0.0 ? SPHSTAB_MARGINAL : SPHSTAB_STABLE;
  res->dt_max = res->verdict == SPHSTAB_UNSTABLE ? 0.0 : S.dtl;
  memset(res->theta, 0, sizeof res->theta);
  if (S.rate < 0.0) {
    /* Every mode decays (viscosity, dt below dt_max): the supremum is the
     * neutral long-wave limit, ln|lambda| / dt -> 0 as k -> 0. */
    res->rate = 0.0;
  } else {
    res->rate = S.rate;
    memcpy(res->theta, S.rk, sizeof res->theta);
  }
  return sphstab__finite(res->rate) ? SPHSTAB_OK : SPHSTAB_EDOM;
}

/* The largest eigenvalue of chi K, the kernel terms' part of the mode.
 * A solid's K = m F0 T + 2 m R0 T_AS with a deviatoric prestress is not
 * symmetric: then the largest real part of its eigenvalues (the QR of
 * core/hqr.c), or -HUGE_VAL if the QR fails. */
static double kernel_lmax(const sphstab__mode *md)
{
  double K[9], w[3], Q[9];
  int i, d = md->d;
  if (d == 1)
    return md->chi * md->K[0];
  if (md->ns > 0 && md->general) {
    double best = -HUGE_VAL;
    for (i = 0; i < d * d; i++)
      K[i] = md->K[i]; /* (row- or column-major: the same eigenvalues) */
    if (sphstab__geev(d, K, w, Q) != SPHSTAB_OK)
      return -HUGE_VAL;
    for (i = 0; i < d; i++)
      best = fmax(best, w[i]);
    return best;
  }
  for (i = 0; i < d * d; i++)
    K[i] = md->chi * md->K[i];
  sphstab__symeig(d, K, w, Q);
  return w[d - 1];
}

/*
 * The summed-W'' criterion (docs/theory.md sections 7 and 14): at the
 * modes K where every sin(K.x_j) vanishes (theta = pi in 1D, the
 * half-reciprocal points in 2D/3D) the stress terms of M vanish with t,
 * and the mode grows for every dt and viscosity when the kernel terms
 * chi K have a positive eigenvalue.  The value is the largest over those
 * modes, in the criterion's units (rho^2 / (4 m) times the mode's: c_T T
 * sum over odd j of W''_j in 1D), with the round-off bound of the kernel
 * terms at the same mode.
 */
int sphstab__criterion(const sphstab_scene *s, double *value, double *bound)
{
  const sphstab__source *src = sphstab__source_of(s);
  double k[8][3], best = -HUGE_VAL, bbest = 0.0, f = s->rho * s->rho / (4.0 * s->q.mass);
  size_t i, n = src->points(s, k);
  for (i = 0; i < n; i++) {
    sphstab__mode md;
    double v;
    int st = src->mode_at(s, k[i], SPHSTAB__MODE_FULL, &md);
    if (st != SPHSTAB_OK)
      return st;
    v = kernel_lmax(&md);
    if (v > best) {
      best = v;
      bbest = md.ktol;
    }
  }
  *value = f * best;
  *bound = f * bbest;
  return SPHSTAB_OK;
}

int sphstab_criterion(const sphstab_scene *s, double *value_out)
{
  double v, b;
  int st;
  if (s == NULL || value_out == NULL)
    return SPHSTAB_EINVAL;
  if ((st = sphstab__criterion(s, &v, &b)) != SPHSTAB_OK)
    return st;
  if (!sphstab__finite(v) || sphstab__unscale(v, SPHSTAB__E_CRITERION(s), &v) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *value_out = v + 0.0;
  return SPHSTAB_OK;
}

int sphstab__result_dt(const sphstab_scene *s, const sphstab__result *res, double *dt_max)
{
  double dt = res->dt_max;
  if (dt < HUGE_VAL && sphstab__unscale(dt, SPHSTAB__E_TIME(s), &dt) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *dt_max = dt;
  return SPHSTAB_OK;
}

int sphstab__result_rate(const sphstab_scene *s, const sphstab__result *res, double *theta,
                         double *rate)
{
  double g;
  int a;
  if (sphstab__unscale(res->rate, SPHSTAB__E_RATE(s), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  for (a = 0; a < s->p.dim; a++)
    theta[a] = res->theta[a];
  *rate = g + 0.0; /* +0, not -0, for the neutral cases */
  return SPHSTAB_OK;
}

int sphstab_stability(const sphstab_scene *s, sphstab_verdict *verdict, double *dt_max)
{
  sphstab__result res;
  double dt;
  int st;
  if (s == NULL)
    return SPHSTAB_EINVAL;
  if ((st = sphstab__search_run(s, &res)) != SPHSTAB_OK ||
      (st = sphstab__result_dt(s, &res, &dt)) != SPHSTAB_OK)
    return st;
  if (verdict)
    *verdict = res.verdict;
  if (dt_max)
    *dt_max = dt;
  return SPHSTAB_OK;
}

int sphstab_dt_max(const sphstab_scene *s, double *dt)
{
  if (dt == NULL)
    return SPHSTAB_EINVAL;
  return sphstab_stability(s, NULL, dt);
}

int sphstab_max_growth_k(const sphstab_scene *s, double *theta, double *rate)
{
  sphstab__result res;
  int st;
  if (s == NULL || theta == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if ((st = sphstab__search_run(s, &res)) != SPHSTAB_OK)
    return st;
  return sphstab__result_rate(s, &res, theta, rate);
}

int sphstab_max_growth(const sphstab_scene *s, double *theta, double *rate)
{
  if (s == NULL || theta == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  return sphstab_max_growth_k(s, theta, rate);
}
