/* shells_search.c: the 1D shell source's part of the one search: the theta grid scanned for the four objectives at once, Brent's refinement of every strict local minimum, the long-wave limit and the criterion's mode. */
#include <float.h>
#include <math.h>

#include <gsl/gsl_min.h>

#include "analysis/shells.h"

/*
 * The grid is the plan's theta_i = pi i / N, i = 1..N, with N = 32 (n + 1)
 * for n shells (32 points per period of the fastest term in s), its sums
 * planned on the first search (sphstab__grid_sums).  One pass from theta =
 * pi down visits every grid point once (search.c's records) and keeps the
 * four objectives of the last three points; each strict local minimum of an
 * objective is refined at once with GSL's Brent minimiser on
 * [theta_{i-1}, theta_{i+1}] (two nearly equal peaks far apart are common,
 * and the grid cannot tell which is higher).  All the functions involved
 * are even about 0 and about pi, so a best point at theta = pi is a
 * stationary point and needs no refinement; below the first grid point the
 * bracket reaches theta_1 / 4 (not 0, where the normalised objectives are
 * limits).  The long-wave limit theta -> 0 enters the verdict through the
 * plan's limits of s / (1 - cos theta) and its round-off scale.
 *
 * The minimiser lives on the stack: gsl_min_fminimizer is a public struct
 * and Brent's state is 6 doubles (the type reports its size, which is
 * checked), so a search allocates nothing and cannot reach GSL's error
 * handler, whose default aborts: the bracket is checked before
 * gsl_min_fminimizer_set, and the objective functions return finite values
 * only.
 *
 * Cost: one pass over the N grid points (O(1) each: the grid's sums are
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

typedef struct {
  sphstab__search *S;
  int obj;
} objective;

/* The objective o at theta, visited (Brent's function). */
static double value_at(double theta, void *params)
{
  const objective *o = (const objective *)params;
  sphstab__sums u;
  sphstab__mode md;
  double val[SPHSTAB__NOBJ];
  sphstab__sums_at(o->S->s, theta, &u);
  sphstab__visit(o->S, sphstab__shells_mode(o->S->s, &u, SPHSTAB__MODE_SEARCH, &md), &md, &theta,
                 val);
  return val[o->obj];
}

/* Theta of grid point i (1..N). */
static double grid_theta(const sphstab_scene *s, size_t i)
{
  return i == s->ngrid ? SPHSTAB__PI : SPHSTAB__PI * (double)i / (double)s->ngrid;
}

/* Every objective at grid point i (its sums are planned), visited. */
static void grid_values(sphstab__search *S, const sphstab__sums *grid, size_t i,
                        double val[SPHSTAB__NOBJ])
{
  sphstab__mode md;
  double t = grid_theta(S->s, i);
  sphstab__visit(S, sphstab__shells_mode(S->s, &grid[i - 1], SPHSTAB__MODE_SEARCH, &md), &md, &t,
                 val);
}

/* Brent on [lo, hi] from the bracket lo < x < hi with fx < flo, fx < fhi.
 * On success *xm, *fm hold the refined minimum (never worse than fx). */
static int brent(objective *o, double lo, double flo, double x, double fx, double hi, double fhi,
                 double *xm, double *fm)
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
  F.params = o;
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

static int scan(sphstab__search *S, double best[SPHSTAB__NOBJ][3], double fbest[SPHSTAB__NOBJ])
{
  const sphstab_scene *s = S->s;
  const sphstab__sums *grid = sphstab__grid_sums(s);
  size_t i, N = s->ngrid;
  double fprev[SPHSTAB__NOBJ], fcur[SPHSTAB__NOBJ], fnext[SPHSTAB__NOBJ];
  int o, st;

  /* i = N (theta = pi) is stationary by symmetry: a candidate as it is.
   * Ties go to the larger theta. */
  grid_values(S, grid, N, fcur);
  for (o = 0; o < SPHSTAB__NOBJ; o++) {
    best[o][0] = SPHSTAB__PI;
    fbest[o] = fcur[o];
  }
  if (N == 1)
    return SPHSTAB_OK;
  for (o = 0; o < SPHSTAB__NOBJ; o++)
    fnext[o] = fcur[o];
  grid_values(S, grid, N - 1, fcur);
  for (i = N - 1; i >= 1; i--) {
    double th = grid_theta(s, i), lo;
    if (i > 1) {
      lo = grid_theta(s, i - 1);
      grid_values(S, grid, i - 1, fprev);
    } else {
      /* Below the first grid point: the function near theta = 0, taken
       * only by the objectives that fall towards it. */
      double low[SPHSTAB__NOBJ];
      int need = 0;
      lo = 0.25 * th;
      for (o = 0; o < SPHSTAB__NOBJ; o++)
        need |= fcur[o] < fnext[o];
      if (need) {
        sphstab__mode md;
        sphstab__wsums u;
        sphstab__shells_sums(s, &lo, 0, &u);
        sphstab__visit(S, sphstab__shells_mode(s, &u.shells, SPHSTAB__MODE_SEARCH, &md), &md, &lo,
                       low);
      }
      for (o = 0; o < SPHSTAB__NOBJ; o++)
        fprev[o] = fcur[o] < fnext[o] ? low[o] : DBL_MAX;
    }
    for (o = 0; o < SPHSTAB__NOBJ; o++) {
      if (fcur[o] < fprev[o] && fcur[o] < fnext[o]) {
        objective ob;
        double xm, fm;
        ob.S = S;
        ob.obj = o;
        st = brent(&ob, lo, fprev[o], th, fcur[o], grid_theta(s, i + 1), fnext[o], &xm, &fm);
        if (st != SPHSTAB_OK)
          return st;
        if (fm < fbest[o]) {
          fbest[o] = fm;
          best[o][0] = xm;
        }
      } else if (fcur[o] < fbest[o]) {
        fbest[o] = fcur[o]; /* flat or monotone: the grid value stands */
        best[o][0] = th;
      }
      fnext[o] = fcur[o];
      fcur[o] = fprev[o];
    }
  }
  return SPHSTAB_OK;
}

/* A band of growth (s > 0, or a root below -1) narrower than the grid
 * spacing is invisible to the rate's scan: between grid points the rate is
 * flat (with little viscosity every decaying mode has |lambda| = 1
 * exactly) or monotone.  Where an indicator's most unstable point shows a
 * band, the objective is refined inside it from that point, within one
 * grid spacing (a band at pi is visited as it is). */
static int refine(sphstab__search *S, int obj, const double *k)
{
  double ti = k[0], h = SPHSTAB__PI / (double)S->s->ngrid, f, lo, hi, flo, fhi, xm, fm;
  objective o;
  if (ti <= 0.0 || ti >= SPHSTAB__PI)
    return SPHSTAB_OK;
  o.S = S;
  o.obj = obj;
  f = value_at(ti, &o);
  lo = fmax(ti - h, 0.5 * ti);
  hi = fmin(ti + h, SPHSTAB__PI);
  flo = value_at(lo, &o);
  fhi = value_at(hi, &o);
  if (f < flo && f < fhi)
    return brent(&o, lo, flo, ti, f, hi, fhi, &xm, &fm);
  return SPHSTAB_OK;
}

/* The long-wave limit theta -> 0: s / (1 - cos theta) and its scale. */
static int long_wave(sphstab__search *S, double n[3], double *t0)
{
  const sphstab_scene *s = S->s;
  double lw = s->aK * s->lw_kern + s->aP * s->lw_press;
  double lwtol = s->ztol * (fabs(s->aK) * s->lw_kabs + fabs(s->aP) * s->lw_pabs);
  if (s->as_on) {
    /* chi -> 1 as theta -> 0: only the AS terms add. */
    lw += s->aKA * s->lw_kas + s->aPA * s->lw_pas;
    lwtol += s->ztol * (fabs(s->aKA) * s->lw_kasabs + fabs(s->aPA) * s->lw_pasabs);
  }
  S->up = fmax(S->up, lw - lwtol);
  S->mp = fmax(S->mp, lw + lwtol);
  n[0] = 1.0;
  n[1] = n[2] = 0.0;
  *t0 = SPHSTAB__PI / (double)s->ngrid; /* the grid's first point */
  return lw - lwtol > 0.0;
}

/* The criterion's mode: theta = pi, where every sin j theta vanishes. */
static size_t points(const sphstab_scene *s, double k[][3])
{
  (void)s;
  k[0][0] = SPHSTAB__PI;
  return 1;
}

/* clang-format off */
const sphstab__source sphstab__shells = {
    .name = "shells", .sums = sphstab__shells_sums, .mode = sphstab__shells_mode_u,
    .mode_at = sphstab__shells_mode_at, .scan = scan, .refine = refine, .long_wave = long_wave,
    .points = points, .rate = sphstab__shells_rate_u, .batch = sphstab__shells_batch,
    .growth = sphstab__shells_growth, .materials = sphstab__shells_materials};
/* clang-format on */
