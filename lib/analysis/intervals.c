/* intervals.c: the intervals of one parameter where a scene is stable at its time step (the full verdict over every mode). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "core/array.h"
#include "core/num.h"
#include "plan/params.h"

/*
 * sphstab_stable_intervals (include/sphstab/analysis.h).  A point x of the
 * axis is "good" when the scene of p with that value is stable or marginal
 * for every mode at p's dt: sphstab_stability gives a verdict other than
 * unstable and dt <= dt_max (the verdict of a map cell,
 * SPHSTAB_CELL_STABLE or SPHSTAB_CELL_MARGINAL).  Method: the verdict at
 * NSAMPLE equispaced points of [lo, hi] (both ends included), then each
 * change between neighbouring samples located by bisection on the same
 * verdict to BISECT_TOL (hi - lo) (the good side of the bracket is
 * reported, so that every reported end is a good point).  Intervals or
 * gaps narrower than the sample spacing (hi - lo) / (NSAMPLE - 1) may be
 * missed; that is the resolution, stated in the header.  Work: at most
 * NSAMPLE + BISECT_STEPS (NSAMPLE - 1) verdicts, each one search over the
 * modes.  On the h/dx axis each verdict is also a re-plan of the geometry
 * (in 3D at h/dx 5, seconds), so there the bisections share a budget of
 * H_BISECTIONS verdicts: the first 8 changes are located to BISECT_TOL,
 * and once the budget is spent a change is reported at its bracket's good
 * side, at the sample spacing or the bisection's last step (still a good
 * point); at most NSAMPLE + H_BISECTIONS re-plans.  The dt
 * axis needs no scan: the verdict for every dt does not depend on dt, and
 * the stable time steps of a scene are [0, dt_max] (each mode's are an
 * interval from 0, docs/theory.md), so one search gives [lo, min(hi,
 * dt_max)], its upper end checked as a good point (dt_end).
 */

#define NSAMPLE 65
#define BISECT_TOL 1e-10
#define BISECT_STEPS 40 /* 2^-40 of a spacing of 1/64 is below 1e-10 of the range */
#define H_BISECTIONS (8 * BISECT_STEPS)

typedef struct {
  sphstab_scene *sc;
  sphstab_params p;
  sphstab_axis axis;
  double rho;   /* the uniform density (strain axis) */
  double s0[9]; /* p's deviatoric prestress per unit of its magnitude (prestress axis) */
  int budget;   /* the bisection verdicts left (the h/dx axis' re-plans) */
} walker;

/* The magnitude of a deviatoric prestress S0 of dimension dim: the von
 * Mises stress sqrt(3/2 S0 : S0) of the 3 x 3 tensor (2D: zz =
 * -(xx + yy), plane strain), so that a uniaxial stress s has magnitude
 * |s| and a pure shear tau sqrt(3) |tau|. */
static double prestress_magnitude(const sphstab_params *p)
{
  double S[9], sum = 0.0;
  int i;
  memcpy(S, p->deviatoric_prestress, sizeof S);
  if (p->dim == 2)
    S[8] = -(S[0] + S[4]);
  if (p->dim == 1)
    S[4] = S[8] = -0.5 * S[0];
  for (i = 0; i < 9; i++)
    sum += S[i] * S[i];
  return sqrt(1.5 * sum);
}

/* The parameters of p with the axis at x. */
static void set_axis(const walker *w, double x, sphstab_params *q)
{
  *q = w->p;
  switch (w->axis) {
  case SPHSTAB_AXIS_H_OVER_DX:
    q->h = x * q->dx;
    break;
  case SPHSTAB_AXIS_STRAIN:
    q->rho0 = w->rho * (1.0 - x);
    break;
  case SPHSTAB_AXIS_AS_EPSILON:
    q->as_epsilon = x;
    break;
  case SPHSTAB_AXIS_BACKGROUND_PRESSURE:
    q->background_pressure = x;
    break;
  case SPHSTAB_AXIS_SHEAR_MODULUS:
    q->shear_modulus = x;
    break;
  case SPHSTAB_AXIS_PRESTRESS: {
    int i;
    for (i = 0; i < 9; i++)
      q->deviatoric_prestress[i] = x * w->s0[i];
    break;
  }
  default:
    q->dt = x;
  }
}

/* Whether x is good, in *good; the status of the re-plan or the search. */
static int good_at(walker *w, double x, int *good)
{
  sphstab_params q;
  sphstab_verdict v;
  double dtm;
  int st;
  set_axis(w, x, &q);
  if ((st = sphstab_scene_set_params(w->sc, &q)) != SPHSTAB_OK ||
      (st = sphstab_stability(w->sc, &v, &dtm)) != SPHSTAB_OK)
    return st;
  *good = v != SPHSTAB_UNSTABLE && q.dt <= dtm;
  return SPHSTAB_OK;
}

/* The axis' domain: h/dx > 0, strain < 1, as_epsilon >= 0, dt > 0 (P_b
 * any finite value, with the Tait EOS). */
static int in_domain(sphstab_axis axis, double x)
{
  switch (axis) {
  case SPHSTAB_AXIS_H_OVER_DX:
  case SPHSTAB_AXIS_DT:
    return x > 0.0;
  case SPHSTAB_AXIS_STRAIN:
    return x < 1.0;
  case SPHSTAB_AXIS_AS_EPSILON:
  case SPHSTAB_AXIS_SHEAR_MODULUS:
  case SPHSTAB_AXIS_PRESTRESS:
    return x >= 0.0;
  default:
    return 1;
  }
}

/* Append [a, b] to the output (only the first cap are written; there are
 * never more than cap = NSAMPLE / 2 + 1). */
static void emit(double *bounds, size_t cap, size_t *n, double a, double b)
{
  if (*n < cap) {
    bounds[2 * *n] = a;
    bounds[2 * *n + 1] = b;
  }
  (*n)++;
}

/* The boundary between x0 (verdict g0) and x1 (the other verdict): the
 * good side after BISECT_STEPS halvings. */
static int locate(walker *w, double x0, int g0, double x1, double *edge)
{
  int i, st, g;
  for (i = 0; i < BISECT_STEPS && w->budget > 0; i++) {
    double m = 0.5 * (x0 + x1);
    if (m == x0 || m == x1)
      break;
    if (w->axis == SPHSTAB_AXIS_H_OVER_DX)
      w->budget--;
    if ((st = good_at(w, m, &g)) != SPHSTAB_OK)
      return st;
    if (g == g0)
      x0 = m;
    else
      x1 = m;
  }
  *edge = g0 ? x0 : x1;
  return SPHSTAB_OK;
}

/* The dt axis' upper end: x = min(hi, dt_max) of the scene at lo, moved
 * down to a good point.  dt_max is the smallest limit over the modes the
 * search evaluates, and which modes it evaluates depends on dt (the rate
 * and Jury refinements), so the scene at dt = x may find a limit a few
 * ulps below x (at most 1e-15 relative over 512 scenes of every
 * integrator, density and form): then x steps down by 1, 2, 4, ... 128
 * ulps, and past that bisects [lo, x] (40 verdicts).  *good is 0 when not
 * even lo is good. */
static int dt_end(walker *w, double lo, double x, double *end, int *good)
{
  int st, k;
  double y = x;
  for (k = 0; k <= 7 && y >= lo; k++) {
    if ((st = good_at(w, y, good)) != SPHSTAB_OK)
      return st;
    if (*good) {
      *end = y;
      return SPHSTAB_OK;
    }
    y = x - ldexp(x * DBL_EPSILON, k);
  }
  if ((st = good_at(w, lo, good)) != SPHSTAB_OK || !*good)
    return st;
  return locate(w, lo, 1, x, end);
}

static int walk(walker *w, double lo, double hi, double *bounds, size_t cap, size_t *n)
{
  double xprev = lo, start = lo;
  int gprev, st, i;
  if ((st = good_at(w, lo, &gprev)) != SPHSTAB_OK)
    return st;
  for (i = 1; i < NSAMPLE && hi > lo; i++) {
    double x = i == NSAMPLE - 1 ? hi : lo + (hi - lo) * ((double)i / (NSAMPLE - 1)), edge;
    int g;
    if ((st = good_at(w, x, &g)) != SPHSTAB_OK)
      return st;
    if (g != gprev) {
      if ((st = locate(w, xprev, gprev, x, &edge)) != SPHSTAB_OK)
        return st;
      if (gprev)
        emit(bounds, cap, n, start, edge);
      else
        start = edge;
    }
    gprev = g;
    xprev = x;
  }
  if (gprev)
    emit(bounds, cap, n, start, hi);
  return SPHSTAB_OK;
}

int sphstab_stable_intervals(const sphstab_params *given, sphstab_axis axis, double lo, double hi,
                             double *bounds, size_t cap, size_t *n)
{
  walker w;
  sphstab_params full, q;
  const sphstab_params *p = &full;
  /* At most one interval per two samples: the outputs are written only on
   * success, from here. */
  double tmp[NSAMPLE + 1];
  size_t count = 0, i;
  int st;
  /* cap pairs: a cap that no array holds is a negative count converted. */
  if (n == NULL || (cap > 0 && bounds == NULL) || !sphstab__count_ok(cap, 2 * sizeof *bounds) ||
      sphstab__params_import(given, &full) != SPHSTAB_OK)
    return SPHSTAB_EINVAL;
  if ((int)axis < 0 || (int)axis >= (int)SPHSTAB_AXIS_COUNT)
    return SPHSTAB_EINVAL;
  if (axis == SPHSTAB_AXIS_BACKGROUND_PRESSURE && p->eos != SPHSTAB_EOS_TAIT)
    return SPHSTAB_EINVAL;
  if (axis == SPHSTAB_AXIS_PRESTRESS && !(prestress_magnitude(p) > 0.0))
    return SPHSTAB_EINVAL; /* no direction to scale */
  if (!sphstab__finite(lo) || !sphstab__finite(hi) || !(lo <= hi) || !in_domain(axis, lo) ||
      !in_domain(axis, hi))
    return SPHSTAB_EDOM;
  memset(&w, 0, sizeof w);
  w.p = *p;
  w.axis = axis;
  if (axis == SPHSTAB_AXIS_PRESTRESS) {
    double mag = prestress_magnitude(p);
    for (i = 0; i < 9; i++)
      w.s0[i] = p->deviatoric_prestress[i] / mag;
  }
  w.budget = H_BISECTIONS;
  /* The scene of p itself (its uniform density is the strain axis' rho:
   * it does not depend on the material), then both ends must be valid
   * parameter sets (the h/dx axis' shell limit). */
  w.sc = sphstab_scene_alloc(p, &st);
  if (w.sc == NULL)
    return st;
  w.rho = sphstab_scene_density(w.sc);
  set_axis(&w, lo, &q);
  if ((st = sphstab_params_check(&q)) == SPHSTAB_OK) {
    set_axis(&w, hi, &q);
    st = sphstab_params_check(&q);
  }
  if (st == SPHSTAB_OK && axis == SPHSTAB_AXIS_DT) {
    set_axis(&w, lo, &q);
    st = sphstab_scene_set_params(w.sc, &q);
  }
  if (st != SPHSTAB_OK) {
    sphstab_scene_free(w.sc);
    return st;
  }
  if (axis == SPHSTAB_AXIS_DT) {
    sphstab_verdict v;
    double dtm, end = lo;
    int good = 0;
    st = sphstab_stability(w.sc, &v, &dtm);
    if (st == SPHSTAB_OK && v != SPHSTAB_UNSTABLE && dtm >= lo &&
        (st = dt_end(&w, lo, fmin(hi, dtm), &end, &good)) == SPHSTAB_OK && good)
      emit(tmp, NSAMPLE / 2 + 1, &count, lo, end);
  } else {
    st = walk(&w, lo, hi, tmp, NSAMPLE / 2 + 1, &count);
  }
  sphstab_scene_free(w.sc);
  if (st != SPHSTAB_OK)
    return st;
  for (i = 0; i < count && i < cap; i++) {
    bounds[2 * i] = tmp[2 * i];
    bounds[2 * i + 1] = tmp[2 * i + 1];
  }
  *n = count;
  return SPHSTAB_OK;
}
