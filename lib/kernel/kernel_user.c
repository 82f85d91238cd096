/* kernel_user.c: user-defined kernels, kernel moments by quadrature, and smoothing-length conversions. */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_deriv.h>
#include <gsl/gsl_integration.h>

#include "core/num.h"
#include "kernel/kernel.h"

/*
 * Missing derivatives of a user kernel come from gsl_deriv_central (5-point
 * central differences with GSL's step optimisation) applied to the even
 * extension of f (odd extension of f'), so that q = 0 needs no one-sided
 * formula.  f'' without f' is GSL's central derivative of a fixed-step
 * fourth-order difference of f (df_fixed).  gsl_deriv_central does not
 * iterate: it evaluates one 4-point rule and at most one more at a better
 * step, so f' costs at most 8 calls of f and f'' at most 32.
 *
 * Missing normalisations come from CQUAD.  The CQUAD workspace is built on
 * memory we allocate ourselves (gsl_integration_cquad_workspace is a public
 * struct): GSL's own allocator calls the error handler, which aborts by
 * default, when memory runs out.  gsl_integration_cquad itself raises errors
 * only for invalid arguments, which we never pass.
 *
 * Moments are computed in the variable t = q/kappa, on [0, 1], with the
 * integrand scaled by a power of two that brings f to order one, and the
 * factors kappa^(power+1) and the scale are applied analytically: CQUAD
 * squares its interpolation coefficients, so an integrand of size 1e154 or
 * more (q^2 f at q ~ 1e77, or f itself) overflows its error estimate to
 * infinity and it then bisects without end.
 *
 * CQUAD has no bound on its number of evaluations, and GSL offers no way to
 * stop it from outside.  The integrand counts its calls and, past
 * QUAD_MAX_EVALS or at the first non-finite value of f, leaves CQUAD with
 * longjmp back to cquad_run.  That is safe: CQUAD keeps its whole state in
 * our workspace and its own locals, allocates nothing, holds no lock and
 * calls nothing but the integrand; the jump buffer lives in the caller's
 * moment_data, so concurrent quadratures do not share it.
 */

#define DERIV_STEP 1e-3     /* initial step, in units of the support */
#define FIXED_STEP 2e-3     /* step of df_fixed, in units of the support */
#define QUAD_EPSREL 1e-12   /* requested relative accuracy of C_d */
#define QUAD_ACCEPT 1e-9    /* accepted estimated relative error */
#define QUAD_INTERVALS 200
/* Evaluations of the integrand per moment, over all its pieces (public, as
 * part of the bound the header states). */
#define QUAD_MAX_EVALS ((size_t)SPHSTAB_KERNEL_QUAD_MAX_CALLS)
/* f, f' and f'' are checked at q = kappa i / SAMPLES, i = 0 .. SAMPLES - 1;
 * the scene takes its round-off floors at every fourth of these points
 * (kappa j / 256). */
#define SAMPLES SPHSTAB_KERNEL_SAMPLES

typedef struct {
  const sphstab_kernel *k;
  int dim; /* moment integrand: scale t^power f(kappa t) */
  double power;
  double scale; /* a power of two */
  size_t nevals;
  int why; /* the status cquad_run returns after a jump */
  jmp_buf stop;
} moment_data;

/* f extended evenly to q < 0 and by 0 beyond the support. */
static double f_even(double q, void *data)
{
  const sphstab_kernel *k = (const sphstab_kernel *)data;
  double a = fabs(q);
  return a < k->kappa ? k->uf(a, k->udata) : 0.0;
}

/* f' of a user kernel at q (possibly negative: odd extension). */
static double df_odd(double q, void *data)
{
  const sphstab_kernel *k = (const sphstab_kernel *)data;
  double a = fabs(q), d, err;
  if (a >= k->kappa)
    return 0.0;
  if (k->udf) {
    d = k->udf(a, k->udata);
  } else {
    gsl_function F = {.function = f_even, .params = data};
    gsl_deriv_central(&F, a, DERIV_STEP * k->kappa, &d, &err);
  }
  return q < 0.0 ? -d : d;
}

/* A smooth stand-in for f' when f' is not given: the fixed-step fourth-order
 * central difference (f(q-2d) - 8 f(q-d) + 8 f(q+d) - f(q+2d)) / (12 d).
 * Being a fixed linear combination of values of f it is as smooth as f, so
 * differentiating it with GSL's adaptive step gives f'' without the noise of
 * an adaptive step inside an adaptive step (which measured 1e-5 relative). */
static double df_fixed(double q, void *data)
{
  const sphstab_kernel *k = (const sphstab_kernel *)data;
  double d = FIXED_STEP * k->kappa;
  return (f_even(q - 2 * d, data) - 8 * f_even(q - d, data) + 8 * f_even(q + d, data) -
          f_even(q + 2 * d, data)) /
         (12 * d);
}

static void user_fn(const sphstab_kernel *k, double q, double o[3])
{
  o[0] = k->uf(q, k->udata);
  o[1] = df_odd(q, (void *)k);
  if (k->ud2f) {
    o[2] = k->ud2f(q, k->udata);
  } else {
    gsl_function F = {.function = k->udf ? df_odd : df_fixed, .params = (void *)k};
    double err;
    gsl_deriv_central(&F, q, DERIV_STEP * k->kappa, &o[2], &err);
  }
}

/* Check f, f', f'' of a user kernel at the SAMPLES points; EDOM if any is
 * not finite.  *fsize gets max |f| over the points. */
static int sample_check(const sphstab_kernel *k, double *fsize)
{
  size_t i;
  double m = 0.0;
  for (i = 0; i < SAMPLES; i++) {
    double o[3];
    /* i / SAMPLES is exact; kappa i would overflow for a support near
     * DBL_MAX. */
    user_fn(k, k->kappa * ((double)i / SAMPLES), o);
    if (!sphstab__finite(o[0]) || !sphstab__finite(o[1]) || !sphstab__finite(o[2]))
      return SPHSTAB_EDOM;
    m = fmax(m, fabs(o[0]));
  }
  *fsize = m;
  return SPHSTAB_OK;
}

/* The power of two nearest above 1/x for x > 0 finite, 1 otherwise: an
 * exact scale that brings x to [1/2, 1). */
static double pow2_scale(double x)
{
  int e;
  if (!(x > 0.0) || !sphstab__finite(x))
    return 1.0;
  (void)frexp(x, &e);
  return ldexp(1.0, -e);
}

/* A CQUAD workspace on our own memory; 0 on allocation failure. */
static int cquad_ws(gsl_integration_cquad_workspace *ws)
{
  ws->size = QUAD_INTERVALS;
  ws->ivals = (gsl_integration_cquad_ival *)malloc(QUAD_INTERVALS * sizeof *ws->ivals);
  ws->heap = (size_t *)malloc(QUAD_INTERVALS * sizeof *ws->heap);
  if (ws->ivals == NULL || ws->heap == NULL) {
    free(ws->ivals);
    free(ws->heap);
    return 0;
  }
  return 1;
}

/* scale t^power f(kappa t); leaves CQUAD (see above) at a non-finite f
 * (EDOM), a non-finite product or past the budget (ENOCONV). */
static double moment_integrand(double t, void *data)
{
  moment_data *m = (moment_data *)data;
  const sphstab_kernel *k = m->k;
  double q = k->kappa * t, f[3], v;
  if (++m->nevals > QUAD_MAX_EVALS) {
    m->why = SPHSTAB_ENOCONV;
    longjmp(m->stop, 1);
  }
  if (k->user) /* f only: do not pay for numerical derivatives */
    f[0] = q < k->kappa ? k->uf(q, k->udata) : 0.0;
  else
    sphstab__kernel_f(k, m->dim, q, f);
  if (!sphstab__finite(f[0])) {
    m->why = SPHSTAB_EDOM;
    longjmp(m->stop, 1);
  }
  v = m->scale * pow(t, m->power) * f[0];
  if (!sphstab__finite(v)) {
    m->why = SPHSTAB_ENOCONV;
    longjmp(m->stop, 1);
  }
  return v;
}

/* One CQUAD run on [a, b].  Nothing local changes between the setjmp and a
 * jump, so nothing needs to be volatile. */
static int cquad_run(gsl_function *F, moment_data *m, double a, double b,
                     gsl_integration_cquad_workspace *ws, double *r, double *e)
{
  size_t nev;
  if (setjmp(m->stop) != 0)
    return m->why;
  if (gsl_integration_cquad(F, a, b, 0.0, QUAD_EPSREL, ws, r, e, &nev) != 0)
    return SPHSTAB_ENOCONV;
  return SPHSTAB_OK;
}

/* scale int_0^1 t^power f_dim(kappa t) dt = scale kappa^-(power+1) int_0^kappa
 * q^power f_dim(q) dq, piece by piece over the kernel's breaks.  EDOM if f
 * is not finite at a node, ENOCONV if the quadrature does not converge
 * within QUAD_MAX_EVALS evaluations. */
static int moment(const sphstab_kernel *k, int dim, double power, double scale, double *val,
                  double *abserr)
{
  gsl_integration_cquad_workspace ws;
  moment_data m = {.k = k, .dim = dim, .power = power, .scale = scale, .why = SPHSTAB_OK};
  gsl_function F = {.function = moment_integrand, .params = &m};
  double a = 0.0, sum = 0.0, err = 0.0;
  size_t i;
  int st = SPHSTAB_OK;
  if (!cquad_ws(&ws))
    return SPHSTAB_ENOMEM;
  for (i = 0; i < k->nbreak && st == SPHSTAB_OK; i++) {
    double b = i + 1 == k->nbreak ? 1.0 : k->breaks[i] / k->kappa, r = 0.0, e = 0.0;
    st = cquad_run(&F, &m, a, b, &ws, &r, &e);
    sum += r;
    err += e;
    a = b;
  }
  free(ws.ivals);
  free(ws.heap);
  if (st != SPHSTAB_OK)
    return st;
  /* A non-finite value (a divergent integral) or an error estimate above
   * QUAD_ACCEPT: the quadrature did not converge. */
  if (!sphstab__finite(sum) || !sphstab__finite(err) || err > QUAD_ACCEPT * fabs(sum))
    return SPHSTAB_ENOCONV;
  *val = sum;
  *abserr = err;
  return SPHSTAB_OK;
}

/* Surface of the unit sphere in d dimensions (2 for d = 1). */
static double surface(int d) { return d == 1 ? 2.0 : d == 2 ? 2.0 * SPHSTAB__PI : 4.0 * SPHSTAB__PI; }

/* 1 if x is a positive normal double (not 0, subnormal, infinite or NaN). */
static int positive_normal(double x) { return x >= DBL_MIN && x <= DBL_MAX; }

/* C_d = 1 / (surface(d) kappa^d I_d) from the scaled moment v = scale I_d,
 * dividing by kappa one factor at a time so that no intermediate leaves the
 * range of double when the result is in it.  0 if C_d is not a positive
 * normal double. */
static double norm_from_moment(const sphstab_kernel *k, int d, double v, double scale)
{
  double c = scale / (surface(d) * v);
  int i;
  for (i = 0; i < d; i++)
    c /= k->kappa;
  return positive_normal(c) ? c : 0.0;
}

sphstab_kernel *sphstab_kernel_alloc(const sphstab_kernel_def *def, int *status)
{
  sphstab_kernel *k = NULL;
  const char *name;
  double fsize = 0.0, scale;
  int st = SPHSTAB_OK, d;

  if (def == NULL || def->f == NULL) {
    st = SPHSTAB_EINVAL;
    goto done;
  }
  if (!sphstab__finite(def->support) || def->support <= 0.0) {
    st = SPHSTAB_EDOM;
    goto done;
  }
  for (d = 0; d < 3; d++) {
    if (!sphstab__finite(def->norm[d]) || def->norm[d] < 0.0) {
      st = SPHSTAB_EDOM;
      goto done;
    }
  }
  k = (sphstab_kernel *)calloc(1, sizeof *k);
  name = def->name ? def->name : "user";
  if (k != NULL) {
    k->owned = 1; /* from here on sphstab_kernel_free releases it */
    k->uname = (char *)malloc(strlen(name) + 1);
  }
  if (k == NULL || k->uname == NULL) {
    st = SPHSTAB_ENOMEM;
    goto done;
  }
  strcpy(k->uname, name);
  k->name = k->uname;
  k->description = "user-defined kernel";
  k->kappa = def->support;
  k->nbreak = 1;
  k->breaks[0] = def->support;
  k->edge_continuous = 0; /* not known */
  k->fn[0] = k->fn[1] = k->fn[2] = user_fn;
  k->user = 1;
  k->uf = def->f;
  k->udf = def->df;
  k->ud2f = def->d2f;
  k->udata = def->data;
  /* f, f', f'' must be finite wherever the library looks; these points
   * stand for the rest (and include those where the scene takes its
   * round-off floors). */
  st = sample_check(k, &fsize);
  scale = pow2_scale(fsize);
  for (d = 1; d <= 3 && st == SPHSTAB_OK; d++) {
    double v, e;
    if (def->norm[d - 1] > 0.0) {
      k->norm[d - 1] = def->norm[d - 1];
      continue;
    }
    st = moment(k, d, (double)(d - 1), scale, &v, &e);
    if (st == SPHSTAB_OK && !(v > 0.0))
      st = SPHSTAB_EDOM; /* f must have a positive integral */
    if (st == SPHSTAB_OK) {
      k->norm[d - 1] = norm_from_moment(k, d, v, scale);
      if (k->norm[d - 1] == 0.0)
        st = SPHSTAB_EDOM; /* C_d is not representable */
      else
        k->norm_abserr[d - 1] = k->norm[d - 1] * e / v;
    }
  }
done:
  return sphstab__kernel_done(k, st, status);
}

double sphstab_h_from_support_radius(const sphstab_kernel *k, double support_radius)
{
  double h;
  if (k == NULL || !sphstab__finite(support_radius) || support_radius <= 0.0)
    return SPHSTAB__NAN;
  h = support_radius / k->kappa;
  return positive_normal(h) ? h : SPHSTAB__NAN;
}

double sphstab_h_from_dehnen_aly(const sphstab_kernel *k, int dim, double h_dehnen_aly)
{
  double x, scale, v, e, r, h;
  int i;
  if (k == NULL || dim < 1 || dim > 3 || !sphstab__finite(h_dehnen_aly) || h_dehnen_aly <= 0.0)
    return SPHSTAB__NAN;
  /* sigma^2 = (1/d) int |x|^2 W d^d x for h = 1
   *         = kappa^2 surface (C_d kappa^d) J / d, J = int_0^1 t^(d+1) f(kappa t) dt.
   * x = C_d kappa^d is of order 1/max|f| for a normalised kernel; the
   * integrand is scaled by the power of two nearest 1/x. */
  x = k->norm[dim - 1];
  for (i = 0; i < dim; i++)
    x *= k->kappa;
  if (!positive_normal(x))
    return SPHSTAB__NAN;
  scale = pow2_scale(1.0 / x);
  if (moment(k, dim, (double)(dim + 1), scale, &v, &e) != SPHSTAB_OK)
    return SPHSTAB__NAN;
  r = surface(dim) * (x / scale) * v / (double)dim; /* (sigma / kappa)^2 */
  if (!positive_normal(r))
    return SPHSTAB__NAN;
  h = h_dehnen_aly / (2.0 * k->kappa * sqrt(r));
  return positive_normal(h) ? h : SPHSTAB__NAN;
}
