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
 *   3. the criterion's modes (the source's zone-boundary modes), and in
 *      2D/3D, where one of them is marginal, the wedge that may open from
 *      it along its least stable direction (half_ray);
 *   4. the long-wave limit k -> 0, where M and phi vanish together, from
 *      the plan's limits, and where it is unstable the rate toward it
 *      along its most unstable direction (a band that may end before the
 *      grid's first point).
 *
 * What this guarantees: every grid point, every criterion mode and the
 * long-wave limit are in the records, so the fastest rate is at least the
 * best of the grid and dt_max at most its smallest limit; the refinements
 * only improve on them; an unstable long-wave limit comes with a growing
 * mode, and so does a wedge whose quadratic form at a marginal criterion
 * mode is indefinite.  A band narrower than the grid spacing that falls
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
#define HALF_STEPS 16
#define CREST_ROUNDS 3

/* The rate at K + t n, visited. */
static double ray_at(sphstab__search *S, const sphstab__source *src, const double *K,
                     const double *n, double t)
{
  double k[3] = {t * n[0], t * n[1], t * n[2]};
  int a;
  for (a = 0; a < 3 && K != NULL; a++)
    k[a] += K[a];
  return visit_at(S, src, k);
}

/* Golden section for the largest rate along K + t n on [tb / 2, 2 tb]
 * (the records keep the best visited); the bracket's middle. */
static double ray_golden(sphstab__search *S, const sphstab__source *src, const double *K,
                         const double *n, double tb)
{
  const double gr = 0.6180339887498949;
  double lo = 0.5 * tb, hi = 2.0 * tb, a, b, fa, fb;
  int j;
  a = hi - gr * (hi - lo);
  b = lo + gr * (hi - lo);
  fa = ray_at(S, src, K, n, a);
  fb = ray_at(S, src, K, n, b);
  for (j = 0; j < RAY_GOLDEN; j++) {
    if (fa >= fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - gr * (hi - lo);
      fa = ray_at(S, src, K, n, a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + gr * (hi - lo);
      fb = ray_at(S, src, K, n, b);
    }
  }
  return 0.5 * (lo + hi);
}

/*
 * A band that opens from a mode K, along direction n: the long-wave band
 * (K = 0: where the long-wave limit is unstable, every mode along its most
 * unstable direction n grows as k -> 0, M ~ |k|^2 M2(n) with M2(n) above
 * its round-off bound, but the band may end before the grid's first
 * point: FCC with per-particle artificial stress in tension, |k| dx <
 * 0.04), or the wedge of a marginal half-reciprocal point (half_ray
 * below).  The rate is visited at K + t n for t = t0 2^-j, down until it
 * has been positive and falls again (inside the band the rate rises from
 * its edge and falls as t -> 0, like t), and the best is refined by
 * golden section on its bracket (ray_golden); that t, or 0 where no rate
 * was positive.  At most steps + RAY_GOLDEN visits.
 */
static double mode_ray(sphstab__search *S, const sphstab__source *src, const double *K,
                       const double *n, double t0, int steps)
{
  double best = -HUGE_VAL, tb = 0.0, prev = -HUGE_VAL;
  int j;
  for (j = 1; j <= steps; j++) {
    double t = ldexp(t0, -j), g = ray_at(S, src, K, n, t);
    if (g > best) {
      best = g;
      tb = t;
    }
    if (best > 0.0 && g < prev)
      break;
    prev = g;
  }
  if (!(best > 0.0))
    return 0.0;
  return ray_golden(S, src, K, n, tb);
}

/* The largest real part of M's eigenvalues at k into *top; 0 where it is
 * real and its mode is 0 by the round-off rule (with zero 1) or is
 * finite (zero 0), -1 otherwise or where the mode failed. */
static int top_at(const sphstab__search *S, const sphstab__source *src, const double *k, int zero,
                  double *top)
{
  sphstab__wsums u;
  sphstab__mode md;
  int i, at = 0;
  src->sums(S->s, k, 0, &u);
  if (src->mode(S->s, &u, SPHSTAB__MODE_SEARCH, &md) != SPHSTAB_OK || !(md.phi > 0.0))
    return -1;
  for (i = 1; i < md.d; i++)
    if (md.lam[i] > md.lam[at])
      at = i;
  *top = md.lam[at];
  if (md.lim[at] != 0.0 || !sphstab__finite(*top) || (zero && !(fabs(*top) <= md.tol)))
    return -1;
  return 0;
}

/* The quadratic form of the largest eigenvalue about K along the unit
 * vector n, (16 f(t) - f(2 t)) / (12 t^2) with f(t) = top(K + t n) -
 * top(K) (Richardson: the t^4 terms of the even f cancel). */
static int form_at(const sphstab__search *S, const sphstab__source *src, const double *K,
                   const double *n, double t, double top0, double *q)
{
  double f[2];
  int j, a;
  for (j = 0; j < 2; j++) {
    double k[3];
    for (a = 0; a < 3; a++)
      k[a] = K[a] + (j + 1) * t * n[a];
    if (top_at(S, src, k, 0, &f[j]) != 0)
      return -1;
  }
  *q = (16.0 * (f[0] - top0) - (f[1] - top0)) / (12.0 * t * t);
  return 0;
}

/*
 * One step toward the crest of a wedge from K whose best mode along the
 * unit vector n is at t: across n (the other columns of Q, made
 * orthogonal to n) the largest eigenvalue at K + t n + s e is a parabola
 * over a width of about t times the wedge's angle (3e-3), whose vertex
 * three modes s = 0, +-t 2^-12 give; n is turned toward the vertices and
 * the rate refined along the new line (ray_golden).  The new t, or 0 where
 * a mode failed.
 */
static double crest(sphstab__search *S, const sphstab__source *src, const double *K,
                    const double *Q, double *n, double t)
{
  double k[3] = {0, 0, 0}, e[3], f0, fp, fm, den, dot, len, del = ldexp(t, -12);
  int d = S->s->p.dim, a, c;
  for (a = 0; a < d; a++)
    k[a] = K[a] + t * n[a];
  for (c = 0; c < d - 1; c++) {
    double kp[3] = {0, 0, 0}, km[3] = {0, 0, 0};
    for (a = 0, dot = 0.0; a < d; a++)
      dot += Q[a * d + c] * n[a];
    for (a = 0, len = 0.0; a < d; a++) {
      e[a] = Q[a * d + c] - dot * n[a];
      len += e[a] * e[a];
    }
    len = sqrt(len);
    if (!(len > 0.0))
      continue;
    for (a = 0; a < d; a++) {
      e[a] /= len;
      kp[a] = k[a] + del * e[a];
      km[a] = k[a] - del * e[a];
    }
    if (top_at(S, src, k, 0, &f0) != 0 || top_at(S, src, kp, 0, &fp) != 0 ||
        top_at(S, src, km, 0, &fm) != 0)
      return 0.0;
    den = 2.0 * f0 - fp - fm;
    if (!(den > 0.0))
      continue; /* not concave across: no vertex to go to */
    for (a = 0; a < d; a++)
      k[a] += 0.5 * del * (fp - fm) / den * e[a];
  }
  for (a = 0, len = 0.0; a < d; a++) {
    n[a] = k[a] - K[a];
    len += n[a] * n[a];
  }
  len = sqrt(len);
  if (!(len > 0.0))
    return 0.0;
  for (a = 0; a < d; a++)
    n[a] /= len;
  return ray_golden(S, src, K, n, len);
}

/*
 * The wedge of a half-reciprocal point K (K = -K modulo the reciprocal
 * lattice, so that every sin(K.x_j) vanishes and M(K + q) = M(K - q)).
 * Where the largest eigenvalue of M(K) is 0 by the round-off rule (a
 * marginal mode: on the square lattice the density terms vanish at K and
 * a prestress leaves M(K) of rank one), it is a critical point of that
 * eigenvalue, q^T H q + O(|q|^4) near K with H symmetric.  Its modes can
 * grow in a wedge about the least stable direction, H's eigenvector of
 * the largest eigenvalue, far narrower in angle than the grid's spacing
 * (square, h/dx 1.5, frozen artificial stress, a load of 0.03 rho c^2
 * along (1, 1): H's eigenvalues 4e-8 and -2e-2, a wedge 3e-3 wide,
 * growth 3e-5 c/dx), so that no grid point or compass step lands in it;
 * where H's largest eigenvalue is slightly negative, the terms of fourth
 * order open the wedge a little away from K (the same load of 0.01).  H
 * comes from the form along e_a and (e_a + e_b) / sqrt 2 (form_at: d (d +
 * 1) modes at t = |K| 2^-6; its error is O(t^4), 2^-24 = 6e-8 relative
 * where the terms of sixth order are of H's size at |K|), and the rate is
 * visited along that direction (the ray above, from |K| / 4, HALF_STEPS
 * halvings), and where it grows the wedge's crest is followed for
 * CREST_ROUNDS steps (crest).  The visits are ordinary: the records take only what the
 * visited modes show.  In 1D a band at theta = pi is an interval that the
 * theta grid and its refinement see.
 */
static void half_ray(sphstab__search *S, const sphstab__source *src, const double *K)
{
  double H[9], w[3], Q[9], n[3], top0, t, tb, c, kabs = 0.0;
  int d = S->s->p.dim, a, b, r;
  for (a = 0; a < d; a++)
    kabs += K[a] * K[a];
  kabs = sqrt(kabs);
  if (d < 2 || !(kabs > 0.0) || top_at(S, src, K, 1, &top0) != 0)
    return;
  t = ldexp(kabs, -6);
  for (a = 0; a < d; a++)
    for (b = a; b < d; b++) {
      memset(n, 0, sizeof n);
      n[a] = n[b] = a == b ? 1.0 : 0.7071067811865476;
      if (form_at(S, src, K, n, t, top0, &H[a * d + b]) != 0)
        return;
      H[b * d + a] = H[a * d + b];
    }
  for (a = 0; a < d; a++)
    for (b = a + 1; b < d; b++)
      H[a * d + b] = H[b * d + a] = H[a * d + b] - 0.5 * (H[a * d + a] + H[b * d + b]);
  sphstab__symeig(d, H, w, Q);
  /* Toward the zone's centre, so that the ray's modes are the zone's own
   * (K - q is the same mode family as K + q). */
  memset(n, 0, sizeof n);
  for (a = 0, c = 0.0; a < d; a++) {
    n[a] = Q[a * d + d - 1];
    c += n[a] * K[a];
  }
  for (a = 0; a < d && c > 0.0; a++)
    n[a] = -n[a];
  tb = mode_ray(S, src, K, n, 0.25 * kabs, HALF_STEPS);
  for (r = 0; r < CREST_ROUNDS && tb > 0.0; r++)
    tb = crest(S, src, K, Q, n, tb);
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
  for (i = 0; i < n; i++) {
    visit_at(&S, src, k[i]);
    half_ray(&S, src, k[i]);
  }
  if (src->long_wave(&S, dir, &t0))
    mode_ray(&S, src, NULL, dir, t0, RAY_STEPS);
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

/* The one search of s, or its answers kept from the last call on s (the
 * scene's setters forget them): sphstab_stability and then
 * sphstab_max_growth_k, the usual pair, search once.  A failed search is
 * not kept.  Two threads that both find nothing kept both search, and
 * keep the same answers (the search's are the same on any number of
 * threads). */
int sphstab__search_kept(const sphstab_scene *s, sphstab__result *res)
{
  sphstab__grid *g = s->grid;
  int st;
  pthread_mutex_lock(&g->lock);
  if (g->have_res) {
    *res = g->res;
    pthread_mutex_unlock(&g->lock);
    return SPHSTAB_OK;
  }
  pthread_mutex_unlock(&g->lock);
  if ((st = sphstab__search_run(s, res)) != SPHSTAB_OK)
    return st;
  pthread_mutex_lock(&g->lock);
  g->res = *res;
  g->have_res = 1;
  pthread_mutex_unlock(&g->lock);
  return SPHSTAB_OK;
}

int sphstab_stability(const sphstab_scene *s, sphstab_verdict *verdict, double *dt_max)
{
  sphstab__result res;
  double dt;
  int st;
  if (s == NULL)
    return SPHSTAB_EINVAL;
  if ((st = sphstab__search_kept(s, &res)) != SPHSTAB_OK ||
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
  if ((st = sphstab__search_kept(s, &res)) != SPHSTAB_OK)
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
