/* kernel_user.c: user-defined kernels, kernel moments by quadrature, and smoothing-length conversions. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_deriv.h>
#include <gsl/gsl_integration.h>

#include "internal.h"

/*
 * Missing derivatives of a user kernel come from gsl_deriv_central (5-point
 * central differences with GSL's step optimisation) applied to the even
 * extension of f (odd extension of f'), so that q = 0 needs no one-sided
 * formula.  f'' without f' is GSL's central derivative of a fixed-step
 * fourth-order difference of f (df_fixed).
 * Missing normalisations come from CQUAD.  The CQUAD workspace is built on
 * memory we allocate ourselves (gsl_integration_cquad_workspace is a public
 * struct): GSL's own allocator calls the error handler, which aborts by
 * default, when memory runs out.  gsl_integration_cquad itself raises errors
 * only for invalid arguments, which we never pass.
 */

#define DERIV_STEP 1e-3     /* initial step, in units of the support */
#define FIXED_STEP 2e-3     /* step of df_fixed, in units of the support */
#define QUAD_EPSREL 1e-12   /* requested relative accuracy of C_d */
#define QUAD_ACCEPT 1e-9    /* accepted estimated relative error */
#define QUAD_INTERVALS 200

typedef struct {
  const sphstab_kernel *k;
  int dim;     /* moment integrand: q^power f(q) */
  double power;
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
    gsl_function F;
    F.function = f_even;
    F.params = data;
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
    gsl_function F;
    double err;
    F.function = k->udf ? df_odd : df_fixed;
    F.params = (void *)k;
    gsl_deriv_central(&F, q, DERIV_STEP * k->kappa, &o[2], &err);
  }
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

static double moment_integrand(double q, void *data)
{
  const moment_data *m = (const moment_data *)data;
  double f[3];
  if (m->k->user) /* f only: do not pay for numerical derivatives */
    f[0] = q < m->k->kappa ? m->k->uf(q, m->k->udata) : 0.0;
  else
    sphstab__kernel_f(m->k, m->dim, q, f);
  return pow(q, m->power) * f[0];
}

/* int_0^kappa q^power f_dim(q) dq, piece by piece over the kernel's breaks. */
static int moment(const sphstab_kernel *k, int dim, double power, double *val, double *abserr)
{
  gsl_integration_cquad_workspace ws;
  gsl_function F;
  moment_data m;
  double a = 0.0, sum = 0.0, err = 0.0;
  size_t i;
  int st = SPHSTAB_OK;
  if (!cquad_ws(&ws))
    return SPHSTAB_ENOMEM;
  m.k = k;
  m.dim = dim;
  m.power = power;
  F.function = moment_integrand;
  F.params = &m;
  for (i = 0; i < k->nbreak && st == SPHSTAB_OK; i++) {
    double r, e;
    size_t nev;
    if (gsl_integration_cquad(&F, a, k->breaks[i], 0.0, QUAD_EPSREL, &ws, &r, &e, &nev) != 0)
      st = SPHSTAB_ENOCONV;
    sum += r;
    err += e;
    a = k->breaks[i];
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

sphstab_kernel *sphstab_kernel_alloc(const sphstab_kernel_def *def, int *status)
{
  sphstab_kernel *k = NULL;
  const char *name;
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
    k->user = 1; /* from here on sphstab_kernel_free releases it */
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
  for (d = 1; d <= 3 && st == SPHSTAB_OK; d++) {
    double v, e;
    if (def->norm[d - 1] > 0.0) {
      k->norm[d - 1] = def->norm[d - 1];
      continue;
    }
    st = moment(k, d, (double)(d - 1), &v, &e);
    if (st == SPHSTAB_OK && !(v > 0.0))
      st = SPHSTAB_EDOM; /* f must have a positive integral */
    if (st == SPHSTAB_OK) {
      k->norm[d - 1] = 1.0 / (surface(d) * v);
      k->norm_abserr[d - 1] = k->norm[d - 1] * e / v;
    }
  }
done:
  if (st != SPHSTAB_OK) {
    sphstab_kernel_free(k);
    k = NULL;
  }
  if (status)
    *status = st;
  return k;
}

void sphstab_kernel_free(sphstab_kernel *k)
{
  /* The built-in table is const and never freed; only user kernels are. */
  if (k == NULL || !k->user)
    return;
  free(k->uname);
  free(k);
}

double sphstab_h_from_support_radius(const sphstab_kernel *k, double support_radius)
{
  if (k == NULL || !sphstab__finite(support_radius) || support_radius <= 0.0)
    return SPHSTAB__NAN;
  return support_radius / k->kappa;
}

double sphstab_h_from_dehnen_aly(const sphstab_kernel *k, int dim, double h_dehnen_aly)
{
  double v, e, sigma2;
  if (k == NULL || dim < 1 || dim > 3 || !sphstab__finite(h_dehnen_aly) || h_dehnen_aly <= 0.0)
    return SPHSTAB__NAN;
  /* sigma^2 = (1/d) int |x|^2 W d^d x for h = 1. */
  if (moment(k, dim, (double)(dim + 1), &v, &e) != SPHSTAB_OK)
    return SPHSTAB__NAN;
  sigma2 = surface(dim) * k->norm[dim - 1] * v / (double)dim;
  if (!(sigma2 > 0.0))
    return SPHSTAB__NAN;
  return h_dehnen_aly / (2.0 * sqrt(sigma2));
}
