/* search.c: searches over theta: the criterion, the verdict, dt_max and the fastest-growing mode. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_min.h>

#include "internal.h"

/*
 * Every search scans the plan's grid theta_i = pi i / N, i = 1..N, with
 * N = 32 (n + 1) for n shells (32 points per period of the fastest term in
 * s), then refines the best grid point with GSL's Brent minimiser on
 * [theta_{i-1}, theta_{i+1}].  All the functions involved are even about 0
 * and about pi, so a best point at theta = pi is a stationary point and
 * needs no refinement.
 *
 * The minimiser lives on the stack: gsl_min_fminimizer is a public struct and
 * Brent's state is 6 doubles (the type reports its size, which is checked),
 * so a search allocates nothing and cannot reach GSL's error handler, whose
 * default aborts: the bracket is checked before gsl_min_fminimizer_set, and
 * the objective functions return finite values only.
 */

/* Brent cannot place its iterates closer than sqrt(eps) |theta| apart, so the
 * bracket is refined to 1e-10 + 1e-7 theta: at a smooth extremum the value is
 * then within (1e-7)^2 of the true extremum, far below what the callers
 * need. */
#define BRENT_MAXITER 200
#define BRENT_EPSABS 1e-10
#define BRENT_EPSREL 1e-7

enum { OBJ_SHAT, OBJ_DTLIM, OBJ_RATE, OBJ_JURY };

typedef struct {
  const sphstab_scene *s;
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

/* s(theta) / (1 - cos theta): same sign as s, smooth, finite at theta -> 0. */
static double shat(const sphstab_scene *s, const sphstab__sums *u, double theta, double *scale)
{
  double a = sin(0.5 * theta), vers = 2.0 * a * a, r, sv;
  sphstab__rs_from_sums(s, u, &r, &sv);
  if (scale)
    *scale = sphstab__s_scale(s, u) / vers;
  return sv / vers;
}

/* s with values within round-off of 0 set to 0 (neutral modes). */
static double s_clean(const sphstab_scene *s, const sphstab__sums *u, double *r)
{
  double sv;
  sphstab__rs_from_sums(s, u, r, &sv);
  if (fabs(sv) <= sphstab__zero_tol(s->n) * sphstab__s_scale(s, u))
    sv = 0.0;
  return sv;
}

/* The value to minimise at theta for objective o, from sums u. */
static double value(const objective *o, const sphstab__sums *u, double theta)
{
  double r, sv;
  switch (o->what) {
  case OBJ_SHAT:
    return -shat(o->s, u, theta, NULL);
  case OBJ_DTLIM:
    sv = s_clean(o->s, u, &r);
    return finite_or_max(sphstab__dt_limit(r, sv));
  case OBJ_JURY: {
    /* s dt^2 - 2 r dt + 4: negative exactly where a root lies below -1
     * (or r dt > 2), the time-step instability of docs/theory.md section 4. */
    double dt = o->s->p.dt;
    sphstab__rs_from_sums(o->s, u, &r, &sv);
    return finite_or_max(sv * dt * dt - 2.0 * r * dt + 4.0);
  }
  default:
    sphstab__rs_from_sums(o->s, u, &r, &sv);
    return -finite_or_max(sphstab__rate(o->s, r, sv));
  }
}

static double value_at(double theta, void *params)
{
  const objective *o = (const objective *)params;
  sphstab__sums u;
  sphstab__sums_at(o->s, theta, &u);
  return value(o, &u, theta);
}

/* Theta of grid point i (1..N). */
static double grid_theta(const sphstab_scene *s, size_t i)
{
  return i == s->ngrid ? SPHSTAB__PI : SPHSTAB__PI * (double)i / (double)s->ngrid;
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
  const sphstab_scene *s = o->s;
  size_t i, N = s->ngrid;
  double fprev, fcur, fnext, bt, bf;
  int st;

  /* i = N (theta = pi) is stationary by symmetry: a candidate as it is. */
  fcur = value(o, &s->grid[N - 1], SPHSTAB__PI);
  bt = SPHSTAB__PI;
  bf = fcur;
  if (N == 1) {
    *theta = bt;
    *fmin = bf;
    return SPHSTAB_OK;
  }
  fnext = fcur;
  fcur = value(o, &s->grid[N - 2], grid_theta(s, N - 1));
  for (i = N - 1; i >= 1; i--) {
    double th = grid_theta(s, i), lo, xm, fm;
    if (i > 1) {
      lo = grid_theta(s, i - 1);
      fprev = value(o, &s->grid[i - 2], lo);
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

/* A mode grows where s > 0 or where s dt^2 - 2 r dt + 4 < 0 (docs/theory.md
 * section 4).  A band of either kind narrower than the grid spacing is
 * invisible to the rate scan: between grid points the rate is flat (with
 * little viscosity every decaying mode has |lambda| = 1 exactly) or
 * monotone, so no grid minimum is refined there.  Both indicators are
 * smooth with strict extrema, so each is minimised like the rate (every
 * strict grid minimum refined); where the most unstable point of an
 * indicator shows a band, the rate is refined inside it and kept if it
 * beats (*theta, *best), the result of the rate search.  This doubles the
 * cost of sphstab_max_growth. */
static int band_candidates(const objective *o, double *theta, double *best)
{
  static const int indicator[2] = {OBJ_SHAT, OBJ_JURY};
  double h = SPHSTAB__PI / (double)o->s->ngrid;
  int k, st;
  for (k = 0; k < 2; k++) {
    objective oi;
    double ti, fi, f, lo, hi, flo, fhi, xm, fm;
    oi.s = o->s;
    oi.what = indicator[k];
    if ((st = minimise(&oi, &ti, &fi)) != SPHSTAB_OK)
      return st;
    if (!(fi < 0.0) || ti <= 0.0)
      continue; /* no band of this kind */
    f = value_at(ti, (void *)o);
    xm = ti;
    fm = f;
    if (ti < SPHSTAB__PI) {
      lo = fmax(ti - h, 0.5 * ti);
      hi = fmin(ti + h, SPHSTAB__PI);
      flo = value_at(lo, (void *)o);
      fhi = value_at(hi, (void *)o);
      if (f < flo && f < fhi && (st = refine(o, lo, flo, ti, f, hi, fhi, &xm, &fm)) != SPHSTAB_OK)
        return st;
    }
    if (fm < *best) {
      *best = fm;
      *theta = xm;
    }
  }
  return SPHSTAB_OK;
}

int sphstab_criterion(const sphstab_scene *s, double *value_out)
{
  double v;
  if (s == NULL || value_out == NULL)
    return SPHSTAB_EINVAL;
  /* pi_sums.kern = 2 sum over odd j of W''_j. */
  v = s->cT * s->T * 0.5 * s->pi_sums.kern;
  if (!sphstab__finite(v))
    return SPHSTAB_EDOM;
  *value_out = v;
  return SPHSTAB_OK;
}

/* Verdict from the maximum of s/(1 - cos theta) over [0, pi]. */
static int verdict_of(const sphstab_scene *s, sphstab_verdict *v)
{
  objective o;
  double theta, fmin, top, scale, lw, lwscale;
  sphstab__sums u;
  int st;
  o.s = s;
  o.what = OBJ_SHAT;
  if ((st = minimise(&o, &theta, &fmin)) != SPHSTAB_OK)
    return st;
  top = -fmin;
  sphstab__sums_at(s, theta, &u);
  (void)shat(s, &u, theta, &scale);
  /* The long-wave limit theta -> 0. */
  lw = s->aK * s->lw_kern + s->aP * s->lw_press;
  lwscale = fabs(s->aK) * s->lw_kabs + fabs(s->aP) * s->lw_pabs;
  if (lw > top) {
    top = lw;
    scale = lwscale;
  }
  if (top > sphstab__zero_tol(s->n) * scale)
    *v = SPHSTAB_UNSTABLE;
  else if (top >= -sphstab__zero_tol(s->n) * scale)
    *v = SPHSTAB_MARGINAL;
  else
    *v = SPHSTAB_STABLE;
  return SPHSTAB_OK;
}

static int dt_max_of(const sphstab_scene *s, sphstab_verdict v, double *dt)
{
  objective o;
  double theta, fmin;
  int st;
  if (v == SPHSTAB_UNSTABLE) {
    *dt = 0.0;
    return SPHSTAB_OK;
  }
  o.s = s;
  o.what = OBJ_DTLIM;
  if ((st = minimise(&o, &theta, &fmin)) != SPHSTAB_OK)
    return st;
  *dt = fmin >= DBL_MAX ? HUGE_VAL : fmin;
  return SPHSTAB_OK;
}

int sphstab_stability(const sphstab_scene *s, sphstab_verdict *verdict, double *dt_max)
{
  sphstab_verdict v;
  double dt = 0.0;
  int st;
  if (s == NULL)
    return SPHSTAB_EINVAL;
  if ((st = verdict_of(s, &v)) != SPHSTAB_OK)
    return st;
  if (dt_max && (st = dt_max_of(s, v, &dt)) != SPHSTAB_OK)
    return st;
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
  objective o;
  double th, fmin;
  int st;
  if (s == NULL || theta == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  o.s = s;
  o.what = OBJ_RATE;
  if ((st = minimise(&o, &th, &fmin)) != SPHSTAB_OK)
    return st;
  if ((st = band_candidates(&o, &th, &fmin)) != SPHSTAB_OK)
    return st;
  if (!sphstab__finite(fmin) || fmin <= -DBL_MAX)
    return SPHSTAB_EDOM;
  if (fmin > 0.0) {
    /* Every mode in (0, pi] decays: the supremum is the neutral long-wave
     * limit, ln|lambda| / dt -> 0 as theta -> 0. */
    th = 0.0;
    fmin = 0.0;
  }
  *theta = th;
  *rate = fmin == 0.0 ? 0.0 : -fmin; /* +0, not -0, for the neutral cases */
  return SPHSTAB_OK;
}
