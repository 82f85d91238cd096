/* test_step.c: every time-stepping method of lib/scheme/step.c on a damped oscillator: its one-step matrix against the method's characteristic polynomial, held entries, refused steps, KDK = leapfrog without damping. */
#include <string.h>

#include "check.h"
#include "scheme/step.h"

/*
 * The system (step.h) of one oscillator, y = (v, x): a(x, u) = s x - r u
 * (r > 0 a damping on the velocity the forces see, s < 0 the restoring
 * term), dx/dt = v.  It is linear, so one step is a matrix M on the
 * method's state z = (v, x, what it keeps), built column by column from
 * unit states.  Its characteristic polynomial det(lambda I - M) must be
 * the method's (docs/theory.md section 10, with theta's r and s):
 *   leapfrog  lambda^2 - (2 + s dt^2 - r dt) lambda + (1 - r dt);
 *   KDK       lambda^3 - (2 + s dt^2 - 3 r dt / 2) lambda^2 + (1 - 2 r dt) lambda + r dt / 2;
 *   PEC       prod over the roots z of z^2 + r dt z - s dt^2 of
 *             lambda^2 - (1 + 3 z / 2) lambda + z / 2;
 *   EPEC      prod over the roots u of u^2 + r dt u - s dt^2 of
 *             lambda - (1 + u + u^2 / 2) (the midpoint rule's polynomial),
 * checked at four values of lambda to 64 eps of the terms' size.  The
 * system's ok refuses |x| > bound: a refused step must leave y and the
 * history as they were.
 */

typedef struct {
  double r, s, bound;
  size_t n; /* oscillators (nv = nq = n) */
} osc;

static int osc_accel(void *params, const double *q, const double *u, double *a)
{
  const osc *o = (const osc *)params;
  size_t i;
  for (i = 0; i < o->n; i++)
    a[i] = o->s * q[i] - o->r * u[i];
  return SPHSTAB_OK;
}

static void osc_rates(void *params, const double *v, double *r)
{
  memcpy(r, v, ((const osc *)params)->n * sizeof *r);
}

static int osc_ok(void *params, const double *y)
{
  const osc *o = (const osc *)params;
  size_t i;
  for (i = 0; i < 2 * o->n; i++)
    if (!(fabs(y[i]) <= o->bound))
      return 0;
  return 1;
}

static sphstab__system system_of(osc *o, const unsigned char *hold)
{
  sphstab__system sys;
  sys.nv = sys.nq = o->n;
  sys.hold = hold;
  sys.accel = osc_accel;
  sys.rates = osc_rates;
  sys.ok = osc_ok;
  sys.params = o;
  return sys;
}

/* det of the m x m matrix a (row-major, destroyed) by elimination with
 * partial pivoting. */
static double det(double *a, size_t m)
{
  double d = 1.0;
  size_t i, j, k;
  for (k = 0; k < m; k++) {
    size_t p = k;
    for (i = k + 1; i < m; i++)
      if (fabs(a[i * m + k]) > fabs(a[p * m + k]))
        p = i;
    if (p != k) {
      for (j = 0; j < m; j++) {
        double t = a[k * m + j];
        a[k * m + j] = a[p * m + j];
        a[p * m + j] = t;
      }
      d = -d;
    }
    d *= a[k * m + k];
    for (i = k + 1; i < m && a[k * m + k] != 0.0; i++) {
      double f = a[i * m + k] / a[k * m + k];
      for (j = k; j < m; j++)
        a[i * m + j] -= f * a[k * m + j];
    }
  }
  return d;
}

/* The method's characteristic polynomial at lambda (see the top). */
static double poly(sphstab_integrator it, double r, double s, double dt, double l)
{
  double A = l * l - l, B = 0.5 - 1.5 * l;
  if (it == SPHSTAB_INTEGRATOR_LEAPFROG)
    return l * l - (2.0 + s * dt * dt - r * dt) * l + (1.0 - r * dt);
  if (it == SPHSTAB_INTEGRATOR_KDK)
    return l * l * l - (2.0 + s * dt * dt - 1.5 * r * dt) * l * l + (1.0 - 2.0 * r * dt) * l +
           0.5 * r * dt;
  if (it == SPHSTAB_INTEGRATOR_EPEC) {
    /* (l - P(u1))(l - P(u2)), P(u) = 1 + u + u^2/2 at the roots u of
     * u^2 + r dt u - s dt^2: u1 + u2 = -r dt, u1 u2 = -s dt^2. */
    double sg = -r * dt, pr = -s * dt * dt;
    return l * l - (2.0 + sg + 0.5 * (sg * sg - 2.0 * pr)) * l +
           (1.0 + sg + 0.5 * sg * sg + 0.5 * pr * sg + 0.25 * pr * pr);
  }
  /* (A + z1 B)(A + z2 B), z1 + z2 = -r dt, z1 z2 = -s dt^2. */
  return A * A - r * dt * A * B - s * dt * dt * B * B;
}

static void test_matrices(void)
{
  const double rs[] = {0.0, 0.37, 2.385}, ss[] = {-0.83, -4.1}, dts[] = {0.013, 0.29};
  size_t it, ir, is, id;
  test_begin("every method's one-step matrix has its characteristic polynomial (64 eps)");
  for (it = 0; it < SPHSTAB_INTEGRATOR_COUNT; it++)
    for (ir = 0; ir < 3; ir++)
      for (is = 0; is < 2; is++)
        for (id = 0; id < 2; id++) {
          const sphstab__step_type *t = sphstab__step_get((sphstab_integrator)it);
          osc o = {rs[ir], ss[is], 1e300, 1};
          sphstab__system sys = system_of(&o, NULL);
          sphstab__step *st = sphstab__step_alloc(t, 1, 1);
          size_t nk = sphstab__step_kept(t, 1, 1), m = 2 + nk, j, i;
          double M[16], ls[4] = {-0.71, 0.3, 0.98, 1.9}, dt = dts[id];
          check_true(st != NULL, "alloc %s", t->name);
          if (st == NULL)
            continue;
          for (j = 0; j < m; j++) {
            double y[2] = {0, 0};
            if (j < 2)
              y[j] = 1.0;
            if (nk > 0) /* (the leapfrog keeps nothing: kept is NULL) */
              memset(st->kept, 0, nk * sizeof *st->kept);
            if (j >= 2)
              st->kept[j - 2] = 1.0;
            sphstab__step_touch(st);
            check_int(t->apply(st, &sys, dt, y), SPHSTAB_OK, "%s step", t->name);
            for (i = 0; i < m; i++)
              M[i * m + j] = i < 2 ? y[i] : st->kept[i - 2];
          }
          for (i = 0; i < 4; i++) {
            double a[16], want = poly((sphstab_integrator)it, o.r, o.s, dt, ls[i]);
            double scale = pow(fabs(ls[i]) + 2.0 + fabs(o.s) * dt * dt + o.r * dt, (double)m);
            size_t k;
            for (k = 0; k < m * m; k++)
              a[k] = (k % (m + 1) == 0 ? ls[i] : 0.0) - M[k];
            check_abs(det(a, m), want, 64 * DBL_EPSILON * scale, "%s r %g s %g dt %g lambda %g",
                      t->name, o.r, o.s, dt, ls[i]);
          }
          sphstab__step_free(st);
        }
  test_end();
}

/* Held entries keep their values (and KDK keeps a 0 there); a step that
 * would leave the bound is refused with y and the history unchanged;
 * without damping KDK is the leapfrog bit for bit; sync of the kick-drift
 * methods is v + (dt/2) a, PEC's and EPEC's the state's own v. */
static void test_rules(void)
{
  size_t it;
  test_begin("held entries, refused steps, KDK = leapfrog without damping, sync");
  for (it = 0; it < SPHSTAB_INTEGRATOR_COUNT; it++) {
    const sphstab__step_type *t = sphstab__step_get((sphstab_integrator)it);
    unsigned char hold[4] = {0, 1, 0, 1}; /* oscillator 1 held */
    osc o = {0.0, -1.7, 1e300, 2};
    sphstab__system sys = system_of(&o, hold);
    sphstab__step *st = sphstab__step_alloc(t, 2, 2),
                  *lf = sphstab__step_alloc(sphstab__step_get(SPHSTAB_INTEGRATOR_LEAPFROG), 2, 2);
    double y[4] = {0.31, 0.5, 0.2, -0.4}, z[4], keep[8], v[2];
    size_t k, nk = sphstab__step_kept(t, 2, 2);
    /* PEC and EPEC step the whole state: sync is its v, and they are not
     * the leapfrog. */
    int whole = it == SPHSTAB_INTEGRATOR_PEC || it == SPHSTAB_INTEGRATOR_EPEC;
    if (st == NULL || lf == NULL) {
      check_true(0, "alloc");
      continue;
    }
    check_int(t->start(st, &sys, y), SPHSTAB_OK, "%s start", t->name);
    check_int(t->sync(st, &sys, 0.1, y, v), SPHSTAB_OK, "%s sync", t->name);
    check_true(v[1] == y[1] && (whole ? v[0] == y[0]
                                                             : v[0] == y[0] + 0.05 * (o.s * y[2])),
               "%s sync", t->name);
    memcpy(z, y, sizeof z);
    lf->type->start(lf, &sys, z);
    for (k = 0; k < 50; k++) {
      check_int(t->apply(st, &sys, 0.1, y), SPHSTAB_OK, "%s step %zu", t->name, k);
      lf->type->apply(lf, &sys, 0.1, z);
    }
    check_true(y[1] == 0.5 && y[3] == -0.4, "%s held entries kept", t->name);
    if (it == SPHSTAB_INTEGRATOR_KDK)
      check_true(st->kept[1] == 0.0, "KDK keeps a = 0 on the held entry");
    if (!whole)
      check_true(memcmp(y, z, sizeof y) == 0, "%s = leapfrog bit for bit without damping", t->name);
    o.bound = 0.5 * fabs(y[2]); /* the next step would leave the bound */
    memcpy(z, y, sizeof z);
    if (nk > 0)
      memcpy(keep, st->kept, nk * sizeof *keep);
    check_int(t->apply(st, &sys, 0.1, y), SPHSTAB_EBLOWUP, "%s refused", t->name);
    check_true(memcmp(y, z, sizeof y) == 0 &&
                   (nk == 0 || memcmp(keep, st->kept, nk * sizeof *keep) == 0),
               "%s: a refused step changes nothing", t->name);
    sphstab__step_free(st);
    sphstab__step_free(lf);
  }
  check_true(sphstab__step_get(SPHSTAB_INTEGRATOR_COUNT) == NULL, "out of range: NULL");
  test_end();
}

int main(void)
{
  test_matrices();
  test_rules();
  return check_summary();
}
