/* search.c: searches over theta: the criterion, and the verdict, dt_max and fastest mode from one set of modes. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_min.h>

#include "analysis/amplify.h"
#include "analysis/linear.h"
#include "analysis/nd.h"
#include "core/num.h"
#include "scheme/integrators.h"

/*
 * The verdict, dt_max and the fastest-growing mode come from one search,
 * so that they cannot contradict each other: every mode the search
 * evaluates, on the grid or in a refinement, updates three records with the
 * same round-off rule (a value of s within sphstab__zero_tol times the
 * magnitude of its terms is 0, a neutral mode):
 *
 *   up, mp: the largest (s - tol) / (1 - cos theta) and (s + tol) / (1 - cos
 *           theta): unstable iff up > 0, marginal iff up <= 0 <= mp;
 *   dtl:    the smallest dt limit 4 / (r + sqrt(r^2 - 4 s)) of s cleaned;
 *   rate:   the largest ln|lambda_max| / dt of s cleaned, and its theta.
 *
 * A mode with s above its round-off bound therefore makes the verdict
 * unstable, dt_max 0 and the rate positive at once.  The search scans the
 * plan's grid theta_i = pi i / N, i = 1..N, with N = 32 (n + 1) for n
 * shells (32 points per period of the fastest term in s), for four
 * objectives ((s - tol) / (1 - cos), the dt limit, the rate and the Jury
 * indicator s dt^2 - 2 r dt + 4), and refines every strict local extremum
 * of each with GSL's Brent minimiser on [theta_{i-1}, theta_{i+1}].  All
 * the functions involved are even about 0 and about pi, so a best point at
 * theta = pi is a stationary point and needs no refinement.  The long-wave
 * limit theta -> 0 enters the verdict through the plan's limits of
 * s / (1 - cos theta) and its round-off scale.
 *
 * The minimiser lives on the stack: gsl_min_fminimizer is a public struct and
 * Brent's state is 6 doubles (the type reports its size, which is checked),
 * so a search allocates nothing and cannot reach GSL's error handler, whose
 * default aborts: the bracket is checked before gsl_min_fminimizer_set, and
 * the objective functions return finite values only.
 *
 * Cost: 4 passes over the N grid points (O(1) each: the grid's sums are
 * planned) and O(n) per refinement evaluation, with at most BRENT_MAXITER
 * evaluations per refined extremum.
 */

/* Brent cannot place its iterates closer than sqrt(eps) |theta| apart, so the
 * bracket is refined to 1e-10 + 1e-7 theta: at a smooth extremum the value is
 * then within (1e-7)^2 of the true extremum, far below what the callers
 * need. */
#define BRENT_MAXITER 200
#define BRENT_EPSABS 1e-10
#define BRENT_EPSREL 1e-7

enum { OBJ_UP, OBJ_DTLIM, OBJ_RATE, OBJ_JURY };

/* The records of one search over the modes of a scene (scene units). */
typedef struct {
  const sphstab_scene *s;
  const sphstab__sums *grid; /* the scene's search grid */
  double up, mp;      /* max (s -+ tol) / (1 - cos theta) */
  double dtl;         /* min dt limit */
  double rate, rtheta; /* max rate and its theta (ties: the larger theta) */
} records;

typedef struct {
  records *rec;
  int what;
} objective;

static double finite_or_max(double x)
{
  if (x > DBL_MAX)
    return DBL_MAX;
  if (x < -DBL_MAX)
    return -DBL_MAX;
  return x;
}

/* Every quantity of the mode at theta (in (0, pi]) from its sums, and the
 * records updated with it. */
typedef struct {
  double r, sv, tol, vers, dtl, rate, jury;
} mode;

static void visit(records *R, const sphstab__sums *u, double theta, mode *md)
{
  const sphstab_scene *s = R->s;
  double a = sin(0.5 * theta), dt = s->q.dt, sc, up, mp;
  sphstab__rs_from_sums(s, u, &md->r, &md->sv);
  md->vers = 2.0 * a * a;
  md->tol = sphstab__zero_tol(s->n) * sphstab__s_scale(s, u);
  sc = sphstab__s_clean(s, u, md->sv); /* the round-off rule */
  md->dtl = s->it->dt_limit(s->it, md->r, sc);
  md->rate = sphstab__rate(s, md->r, sc);
  /* Leapfrog: s dt^2 - 2 r dt + 4, negative exactly where a root lies
   * below -1 (or r dt > 2), the time-step instability of docs/theory.md
   * section 4; the other integrators' indicators are their rows'. */
  md->jury = s->it->jury(s->it, md->r, sc, dt);
  up = (md->sv - md->tol) / md->vers;
  mp = (md->sv + md->tol) / md->vers;
  if (up > R->up)
    R->up = up;
  if (mp > R->mp)
    R->mp = mp;
  if (md->dtl < R->dtl)
    R->dtl = md->dtl;
  if (md->rate > R->rate || (md->rate == R->rate && theta > R->rtheta)) {
    R->rate = md->rate;
    R->rtheta = theta;
  }
}

/* The value to minimise for objective o at a visited mode. */
static double value(const objective *o, const mode *md)
{
  switch (o->what) {
  case OBJ_UP:
    return -finite_or_max((md->sv - md->tol) / md->vers);
  case OBJ_DTLIM:
    return finite_or_max(md->dtl);
  case OBJ_JURY:
    return finite_or_max(md->jury);
  default:
    return -finite_or_max(md->rate);
  }
}

static double value_at(double theta, void *params)
{
  const objective *o = (const objective *)params;
  sphstab__sums u;
  mode md;
  sphstab__sums_at(o->rec->s, theta, &u);
  visit(o->rec, &u, theta, &md);
  return value(o, &md);
}

/* Theta of grid point i (1..N). */
static double grid_theta(const sphstab_scene *s, size_t i)
{
  return i == s->ngrid ? SPHSTAB__PI : SPHSTAB__PI * (double)i / (double)s->ngrid;
}

/* The objective at grid point i (its sums are planned). */
static double grid_value(const objective *o, size_t i)
{
  mode md;
  visit(o->rec, &o->rec->grid[i - 1], grid_theta(o->rec->s, i), &md);
  return value(o, &md);
}

/* Brent on [lo, hi] from the bracket lo < x < hi with fx < flo, fx < fhi.
 * On success *xm, *fm hold the refined minimum (never worse than fx). */
static int refine(const objective *o, double lo, double flo, double x, double fx, double hi,
                  double fhi, double *xm, double *fm)
{
  gsl_min_fminimizer m;
  gsl_function F;
  double state[16];
  int it;
  *xm = x;
  *fm = fx;
  if (gsl_min_fminimizer_brent->size > sizeof state)
    return SPHSTAB_ENOMEM;
  F.function = value_at;
  F.params = (void *)o;
  m.type = gsl_min_fminimizer_brent;
  m.state = state;
  if (gsl_min_fminimizer_set_with_values(&m, &F, x, fx, lo, flo, hi, fhi) != 0)
    return SPHSTAB_ENOCONV;
  for (it = 0; it < BRENT_MAXITER; it++) {
    if (gsl_min_fminimizer_iterate(&m) != 0)
      return SPHSTAB_ENOCONV;
    if (gsl_min_test_interval(m.x_lower, m.x_upper, BRENT_EPSABS, BRENT_EPSREL) == 0)
      break;
  }
  if (it == BRENT_MAXITER)
    return SPHSTAB_ENOCONV;
  if (m.f_minimum < fx) {
    *xm = m.x_minimum;
    *fm = m.f_minimum;
  }
  return SPHSTAB_OK;
}

/* Minimise objective o over theta in (0, pi]: a grid scan, then Brent from
 * every strict local minimum of the grid (two nearly equal peaks far apart
 * are common, and the grid cannot tell which is higher).  The long-wave
 * limit theta -> 0 is not part of the scan (callers handle it).  Ties go to
 * the larger theta. */
static int minimise(const objective *o, double *theta, double *fmin)
{
  const sphstab_scene *s = o->rec->s;
  size_t i, N = s->ngrid;
  double fprev, fcur, fnext, bt, bf;
  int st;

  /* i = N (theta = pi) is stationary by symmetry: a candidate as it is. */
  fcur = grid_value(o, N);
  bt = SPHSTAB__PI;
  bf = fcur;
  if (N == 1) {
    *theta = bt;
    *fmin = bf;
    return SPHSTAB_OK;
  }
  fnext = fcur;
  fcur = grid_value(o, N - 1);
  for (i = N - 1; i >= 1; i--) {
    double th = grid_theta(s, i), lo, xm, fm;
    if (i > 1) {
      lo = grid_theta(s, i - 1);
      fprev = grid_value(o, i - 1);
    } else {
      /* Below the first grid point: the function near theta = 0 (not at
       * 0, where the normalised objectives are limits). */
      lo = 0.25 * th;
      fprev = fcur < fnext ? value_at(lo, (void *)o) : DBL_MAX;
    }
    if (fcur < fprev && fcur < fnext) {
      st = refine(o, lo, fprev, th, fcur, grid_theta(s, i + 1), fnext, &xm, &fm);
      if (st != SPHSTAB_OK)
        return st;
      if (fm < bf) {
        bf = fm;
        bt = xm;
      }
    } else if (fcur < bf) {
      bf = fcur; /* flat or monotone: the grid value stands */
      bt = th;
    }
    fnext = fcur;
    fcur = fprev;
  }
  *theta = bt;
  *fmin = bf;
  return SPHSTAB_OK;
}

/* A mode grows where s > 0 or where s dt^2 - 2 r dt + 4 < 0.  A band of
 * either kind narrower than the grid spacing is invisible to the rate
 * scan: between grid points the rate is flat (with little viscosity every
 * decaying mode has |lambda| = 1 exactly) or monotone, so no grid minimum
 * is refined there.  Both indicators are smooth with strict extrema, so
 * each is minimised like the rate (every strict grid minimum refined);
 * where the most unstable point of an indicator shows a band, the rate is
 * refined inside it (the records keep the best). */
static int band(records *R, int indicator)
{
  double h = SPHSTAB__PI / (double)R->s->ngrid, ti, fi, f, lo, hi, flo, fhi, xm, fm;
  objective oi, orate;
  int st;
  oi.rec = orate.rec = R;
  oi.what = indicator;
  orate.what = OBJ_RATE;
  if ((st = minimise(&oi, &ti, &fi)) != SPHSTAB_OK)
    return st;
  if (!(fi < 0.0) || ti <= 0.0 || ti >= SPHSTAB__PI)
    return SPHSTAB_OK; /* no band of this kind, or at pi (visited as it is) */
  f = value_at(ti, &orate);
  lo = fmax(ti - h, 0.5 * ti);
  hi = fmin(ti + h, SPHSTAB__PI);
  flo = value_at(lo, &orate);
  fhi = value_at(hi, &orate);
  if (f < flo && f < fhi)
    return refine(&orate, lo, flo, ti, f, hi, fhi, &xm, &fm);
  return SPHSTAB_OK;
}

/* The one search of the header comment. */
static int search(const sphstab_scene *s, records *R)
{
  objective o;
  double th, f, lw, lwtol;
  int st;
  R->s = s;
  R->grid = sphstab__grid_sums(s);
  R->up = R->mp = -HUGE_VAL;
  R->dtl = HUGE_VAL;
  R->rate = -HUGE_VAL;
  R->rtheta = 0.0;
  o.rec = R;
  o.what = OBJ_UP;
  if ((st = minimise(&o, &th, &f)) != SPHSTAB_OK)
    return st;
  o.what = OBJ_DTLIM;
  if ((st = minimise(&o, &th, &f)) != SPHSTAB_OK)
    return st;
  o.what = OBJ_RATE;
  if ((st = minimise(&o, &th, &f)) != SPHSTAB_OK)
    return st;
  if ((st = band(R, OBJ_UP)) != SPHSTAB_OK || (st = band(R, OBJ_JURY)) != SPHSTAB_OK)
    return st;
  /* The long-wave limit theta -> 0: s / (1 - cos theta) and its scale. */
  lw = s->aK * s->lw_kern + s->aP * s->lw_press;
  lwtol = sphstab__zero_tol(s->n) * (fabs(s->aK) * s->lw_kabs + fabs(s->aP) * s->lw_pabs);
  if (s->as_on) {
    /* chi -> 1 as theta -> 0: only the AS terms add. */
    lw += s->aKA * s->lw_kas + s->aPA * s->lw_pas;
    lwtol += sphstab__zero_tol(s->n) * (fabs(s->aKA) * s->lw_kasabs + fabs(s->aPA) * s->lw_pasabs);
  }
  R->up = fmax(R->up, lw - lwtol);
  R->mp = fmax(R->mp, lw + lwtol);
  if (!sphstab__finite(R->rate))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}

int sphstab_criterion(const sphstab_scene *s, double *value_out)
{
  double v;
  if (s == NULL || value_out == NULL)
    return SPHSTAB_EINVAL;
  if (s->generic) {
    int st = sphstab__nd_criterion(s, &v, NULL);
    if (st != SPHSTAB_OK)
      return st;
  } else {
    /* pi_sums.kern = 2 sum over odd j of W''_j: s(pi) = (4 m / rho^2) v. */
    v = s->cT * s->T * 0.5 * s->pi_sums.kern;
    if (s->remedy) {
      /* The artificial stress adds (rho^2 / 4 m) s_ASK(pi) = R0 rho^2 kas(pi)
       * and XSPH scales both by chi(pi), so that v keeps the sign of s(pi). */
      v += s->R0 * s->rho * s->rho * s->pi_sums.kas;
      v *= 1.0 - s->ax * s->pi_sums.xs;
    }
  }
  if (!sphstab__finite(v) || sphstab__unscale(v, SPHSTAB__E_CRITERION(s), &v) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *value_out = v + 0.0;
  return SPHSTAB_OK;
}

/* The verdict of a search's records. */
static sphstab_verdict verdict_of(const records *R)
{
  if (R->up > 0.0)
    return SPHSTAB_UNSTABLE;
  return R->mp >= 0.0 ? SPHSTAB_MARGINAL : SPHSTAB_STABLE;
}

int sphstab_stability(const sphstab_scene *s, sphstab_verdict *verdict, double *dt_max)
{
  records R;
  sphstab_verdict v;
  double dt;
  int st;
  if (s == NULL)
    return SPHSTAB_EINVAL;
  if (s->generic) {
    sphstab__zone_result zr;
    if ((st = sphstab__zone_search(s, &zr)) != SPHSTAB_OK)
      return st;
    v = zr.verdict;
    dt = zr.dt_max;
  } else {
    if ((st = search(s, &R)) != SPHSTAB_OK)
      return st;
    v = verdict_of(&R);
    dt = v == SPHSTAB_UNSTABLE ? 0.0 : R.dtl;
  }
  if (dt < HUGE_VAL && sphstab__unscale(dt, SPHSTAB__E_TIME(s), &dt) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  if (verdict)
    *verdict = v;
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

int sphstab_max_growth(const sphstab_scene *s, double *theta, double *rate)
{
  records R;
  double th, g;
  int st;
  if (s == NULL || theta == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  if ((st = search(s, &R)) != SPHSTAB_OK)
    return st;
  th = R.rtheta;
  g = R.rate;
  if (g < 0.0) {
    /* Every mode in (0, pi] decays: the supremum is the neutral long-wave
     * limit, ln|lambda| / dt -> 0 as theta -> 0. */
    th = 0.0;
    g = 0.0;
  }
  if (sphstab__unscale(g, SPHSTAB__E_RATE(s), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *theta = th;
  *rate = g + 0.0; /* +0, not -0, for the neutral cases */
  return SPHSTAB_OK;
}
