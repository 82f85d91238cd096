/* step.c: the time-stepping methods (leapfrog, KDK, PEC, EPEC) as const type objects over a system: the steps, their histories and their synchronous velocities. */
#include <stdlib.h>
#include <string.h>

#include "core/array.h"
#include "core/num.h"
#include "scheme/step.h"

/*
 * The methods (docs/theory.md section 10), each with one evaluation of the
 * acceleration per step, on a system y = (v, q), dv/dt = a(q, u),
 * dq/dt = r(v) (step.h):
 *
 *   LEAPFROG  v' = v + dt a(q, v),  q' = q + dt r(v');  keeps nothing
 *             (v is v^{n-1/2}, q is q^n).
 *   KDK       the same with a(q, v + (dt/2) a^{n-1}): the predicted
 *             synchronous velocity in the velocity-dependent forces only
 *             (GADGET-2, SWIFT, Phantom); keeps a^{n-1}, a^{-1} = a(q^0, v^0).
 *   PEC       y^{n+1/2} = y^n + (dt/2) F(y^{n-1/2}),  y^{n+1} = y^n + dt F(y^{n+1/2})
 *             (PySPH's PECIntegrator); keeps y^{n-1/2} (y^{-1/2} = y^0) and,
 *             while fresh, F(y^{n-1/2}): the previous step's F(y^{n+1/2}).
 *   EPEC      y^{n+1/2} = y^n + (dt/2) F(y^n),  y^{n+1} = y^n + dt F(y^{n+1/2})
 *             (PySPH's EPECIntegrator, the explicit midpoint rule); keeps
 *             nothing, two evaluations of F per step.
 *
 * Each step forms its new values in scratch, asks the system whether the
 * new state is representable and only then copies it over y, so that a
 * failed step (EBLOWUP, or the system's ENOMEM) leaves y and the history as
 * they were.  Held entries are copied, never advanced.  Without
 * velocity-dependent forces KDK is the leapfrog bit for bit: the same
 * operations on the same values.
 */

/* out = y + h f on the entries that move (out may be f); held entries,
 * hold[0..n-1] != 0, copy y. */
static void advance(const unsigned char *hold, size_t n, const double *y, double h, const double *f,
                    double *out)
{
  size_t i;
  if (hold == NULL) {
    for (i = 0; i < n; i++)
      out[i] = y[i] + h * f[i];
    return;
  }
  for (i = 0; i < n; i++)
    out[i] = hold[i] ? y[i] : y[i] + h * f[i];
}

/* 1 if x is finite on every entry that moves. */
static int moving_finite(const unsigned char *hold, size_t n, const double *x)
{
  size_t i;
  for (i = 0; i < n; i++)
    if ((hold == NULL || !hold[i]) && !sphstab__finite(x[i]))
      return 0;
  return 1;
}

/* The kick and drift of the leapfrog and KDK with u in the
 * velocity-dependent forces: v' = v + dt a(q, u), q' = q + dt r(v'). */
static int kick_drift(sphstab__step *s, const sphstab__system *sys, double dt, double *y,
                      const double *u)
{
  size_t nv = sys->nv, nq = sys->nq;
  const unsigned char *hq = sys->hold ? sys->hold + nv : NULL;
  double *yn = s->yn;
  int st = sys->accel(sys->params, y + nv, u, s->a);
  if (st != SPHSTAB_OK)
    return st;
  advance(sys->hold, nv, y, dt, s->a, yn);
  sys->rates(sys->params, yn, yn + nv);
  advance(hq, nq, y + nv, dt, yn + nv, yn + nv);
  if (!sys->ok(sys->params, yn))
    return SPHSTAB_EBLOWUP;
  memcpy(y, yn, (nv + nq) * sizeof *y);
  return SPHSTAB_OK;
}

/* The synchronous velocity of the kick-drift methods, v + (dt/2) a(q, u),
 * into out (the entries that move; held ones copy v). */
static int kick_sync(sphstab__step *s, const sphstab__system *sys, double dt, const double *y,
                     const double *u, double *out)
{
  int st = sys->accel(sys->params, y + sys->nv, u, s->a);
  if (st != SPHSTAB_OK)
    return st;
  advance(sys->hold, sys->nv, y, 0.5 * dt, s->a, s->yn);
  if (!moving_finite(sys->hold, sys->nv, s->yn))
    return SPHSTAB_EBLOWUP;
  memcpy(out, s->yn, sys->nv * sizeof *out);
  return SPHSTAB_OK;
}

static int no_start(sphstab__step *s, const sphstab__system *sys, const double *y)
{
  (void)s;
  (void)sys;
  (void)y;
  return SPHSTAB_OK;
}

static int leapfrog_apply(sphstab__step *s, const sphstab__system *sys, double dt, double *y)
{
  return kick_drift(s, sys, dt, y, y);
}

static int leapfrog_sync(sphstab__step *s, const sphstab__system *sys, double dt, const double *y,
                         double *v)
{
  return kick_sync(s, sys, dt, y, y, v);
}

/* KDK's predicted velocity v + (dt/2) a^{n-1} into s->u. */
static const double *kdk_predict(sphstab__step *s, double dt, const double *y)
{
  size_t i;
  for (i = 0; i < s->nv; i++)
    s->u[i] = y[i] + 0.5 * dt * s->kept[i];
  return s->u;
}

/* a^{n-1} from a: 0 on the held entries. */
static void kdk_keep(sphstab__step *s, const sphstab__system *sys)
{
  size_t i;
  for (i = 0; i < s->nv; i++)
    s->kept[i] = sys->hold && sys->hold[i] ? 0.0 : s->a[i];
}

static int kdk_start(sphstab__step *s, const sphstab__system *sys, const double *y)
{
  int st = sys->accel(sys->params, y + sys->nv, y, s->a);
  if (st != SPHSTAB_OK)
    return st;
  if (!moving_finite(sys->hold, sys->nv, s->a))
    return SPHSTAB_EBLOWUP;
  kdk_keep(s, sys);
  return SPHSTAB_OK;
}

static int kdk_apply(sphstab__step *s, const sphstab__system *sys, double dt, double *y)
{
  int st = kick_drift(s, sys, dt, y, kdk_predict(s, dt, y));
  if (st == SPHSTAB_OK)
    kdk_keep(s, sys);
  return st;
}

static int kdk_sync(sphstab__step *s, const sphstab__system *sys, double dt, const double *y,
                    double *v)
{
  return kick_sync(s, sys, dt, y, kdk_predict(s, dt, y), v);
}

/* F(y) = (a(q, v), r(v)) into f. */
static int eval(const sphstab__system *sys, const double *y, double *f)
{
  int st = sys->accel(sys->params, y + sys->nv, y, f);
  if (st == SPHSTAB_OK)
    sys->rates(sys->params, y, f + sys->nv);
  return st;
}

static void swap(double **a, double **b)
{
  double *t = *a;
  *a = *b;
  *b = t;
}

static int pec_start(sphstab__step *s, const sphstab__system *sys, const double *y)
{
  memcpy(s->kept, y, (sys->nv + sys->nq) * sizeof *y);
  s->fresh = 0;
  return SPHSTAB_OK;
}

static int pec_apply(sphstab__step *s, const sphstab__system *sys, double dt, double *y)
{
  size_t n = sys->nv + sys->nq;
  int st;
  if (!s->fresh) {
    if ((st = eval(sys, s->kept, s->fk)) != SPHSTAB_OK)
      return st;
    s->fresh = 1;
  }
  advance(sys->hold, n, y, 0.5 * dt, s->fk, s->yp);
  if (!sys->ok(sys->params, s->yp))
    return SPHSTAB_EBLOWUP;
  if ((st = eval(sys, s->yp, s->f)) != SPHSTAB_OK)
    return st;
  advance(sys->hold, n, y, dt, s->f, s->yn);
  if (!sys->ok(sys->params, s->yn))
    return SPHSTAB_EBLOWUP;
  /* y is copied (it keeps its address); the kept state and its F are the
   * method's own, swapped. */
  memcpy(y, s->yn, n * sizeof *y);
  swap(&s->kept, &s->yp);
  swap(&s->fk, &s->f);
  return SPHSTAB_OK;
}

static int pec_sync(sphstab__step *s, const sphstab__system *sys, double dt, const double *y,
                    double *v)
{
  (void)s;
  (void)dt;
  memcpy(v, y, sys->nv * sizeof *v);
  return SPHSTAB_OK;
}

static int epec_apply(sphstab__step *s, const sphstab__system *sys, double dt, double *y)
{
  size_t n = sys->nv + sys->nq;
  int st;
  if ((st = eval(sys, y, s->f)) != SPHSTAB_OK)
    return st;
  advance(sys->hold, n, y, 0.5 * dt, s->f, s->yp);
  if (!sys->ok(sys->params, s->yp))
    return SPHSTAB_EBLOWUP;
  if ((st = eval(sys, s->yp, s->f)) != SPHSTAB_OK)
    return st;
  advance(sys->hold, n, y, dt, s->f, s->yn);
  if (!sys->ok(sys->params, s->yn))
    return SPHSTAB_EBLOWUP;
  memcpy(y, s->yn, n * sizeof *y);
  return SPHSTAB_OK;
}

/* Indexed by sphstab_integrator. */
/* clang-format off */
static const sphstab__step_type table[SPHSTAB_INTEGRATOR_COUNT] = {
    [SPHSTAB_INTEGRATOR_LEAPFROG] = {.name = "leapfrog", .keeps = SPHSTAB__KEEPS_NOTHING, .nvel = 1,
                                     .nstate = 1, .start = no_start, .apply = leapfrog_apply,
                                     .sync = leapfrog_sync},
    [SPHSTAB_INTEGRATOR_KDK] = {.name = "kdk", .keeps = SPHSTAB__KEEPS_RATE, .nvel = 3, .nstate = 1,
                                .start = kdk_start, .apply = kdk_apply, .sync = kdk_sync},
    [SPHSTAB_INTEGRATOR_PEC] = {.name = "pec", .keeps = SPHSTAB__KEEPS_STATE, .nvel = 1, .nstate = 5,
                                .start = pec_start, .apply = pec_apply, .sync = pec_sync},
    [SPHSTAB_INTEGRATOR_EPEC] = {.name = "epec", .keeps = SPHSTAB__KEEPS_NOTHING, .nvel = 0,
                                 .nstate = 3, .start = no_start, .apply = epec_apply,
                                 .sync = pec_sync},
};
/* clang-format on */

const sphstab__step_type *sphstab__step_get(sphstab_integrator i)
{
  return (int)i >= 0 && (int)i < SPHSTAB_INTEGRATOR_COUNT ? &table[i] : NULL;
}

sphstab__step *sphstab__step_alloc(const sphstab__step_type *t, size_t nv, size_t nq)
{
  /* t->nvel velocity-sized arrays, in the order a, u, kept (KEEPS_RATE), and
   * t->nstate state-sized ones, yn, yp, f, kept (KEEPS_STATE), fk; at most
   * 8 n entries in all, after the struct (whose size keeps them aligned). */
  size_t n = nv + nq, bytes, i;
  double *b, **vel[3], **state[5];
  sphstab__step *s;
  if (n < nv || t->nvel > 3 || t->nstate > 5 || !sphstab__mul_size(n, 8 * sizeof *b, &bytes) ||
      bytes > (size_t)-1 - sizeof *s)
    return NULL;
  s = (sphstab__step *)calloc(1, sizeof *s + (t->nvel * nv + t->nstate * n) * sizeof *b);
  if (s == NULL)
    return NULL;
  s->type = t;
  s->nv = nv;
  s->nq = nq;
  vel[0] = &s->a;
  vel[1] = &s->u;
  vel[2] = &s->kept;
  state[0] = &s->yn;
  state[1] = &s->yp;
  state[2] = &s->f;
  state[3] = &s->kept;
  state[4] = &s->fk;
  b = (double *)(s + 1);
  for (i = 0; i < t->nvel; i++, b += nv)
    *vel[i] = b;
  for (i = 0; i < t->nstate; i++, b += n)
    *state[i] = b;
  return s;
}

void sphstab__step_free(sphstab__step *s) { free(s); }
