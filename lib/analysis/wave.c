/* wave.c: the analysis at a wave vector theta[dim]: the forms valid in every dimension, served by the 1D fast path or the generic path. */
#include <math.h>

#include "analysis/amplify.h"
#include "analysis/linear.h"
#include "analysis/nd.h"
#include "core/num.h"

/*
 * A 1D scene on the fast path answers with the scalar functions at
 * theta[0] reduced to [0, pi] (the analysis is even and 2 pi periodic;
 * inside [0, pi] theta is used as it is, so that these forms equal the
 * scalar ones bit for bit).  Every other scene (2D, 3D, or a 1D scene
 * planned for the generic path) answers from the neighbour table
 * (nd_linear.c, nd_modes.c), for any finite theta.
 */


/* theta[0] of a 1D scene reduced to [0, pi]; SPHSTAB_EDOM if not finite. */
static int reduce_1d(const double *theta, double *t)
{
  if (!sphstab__finite(theta[0]))
    return SPHSTAB_EDOM;
  *t = sphstab__reduce_theta(theta[0]);
  return SPHSTAB_OK;
}

/* Common entry of the fast path: the 1D angle in *t. */
static int enter(const sphstab_scene *s, const double *theta, double *t)
{
  if (s == NULL || theta == NULL)
    return SPHSTAB_EINVAL;
  return reduce_1d(theta, t);
}

/* The generic path's mode at theta, validated. */
static int mode(const sphstab_scene *s, const double *theta, sphstab__mode *md)
{
  int a;
  for (a = 0; a < s->p.dim; a++)
    if (!sphstab__finite(theta[a]))
      return SPHSTAB_EDOM;
  return sphstab__mode_theta(s, theta, md);
}

/* A d x d matrix in scene units times 2^e into out. */
static int unscale_matrix(const double *m, int d, int e, double *out)
{
  double tmp[9];
  int i;
  for (i = 0; i < d * d; i++)
    if (!sphstab__finite(m[i]) || sphstab__unscale(m[i], e, &tmp[i]) != SPHSTAB_OK)
      return SPHSTAB_EDOM;
  for (i = 0; i < d * d; i++)
    out[i] = tmp[i] + 0.0;
  return SPHSTAB_OK;
}

int sphstab_rs_k(const sphstab_scene *s, const double *theta, double *r, double *sv)
{
  sphstab__mode md;
  double t, rt[9], st9[9];
  int st;
  if (s == NULL || theta == NULL || r == NULL || sv == NULL)
    return SPHSTAB_EINVAL;
  if (!s->generic)
    return (st = enter(s, theta, &t)) != SPHSTAB_OK ? st : sphstab_rs(s, t, r, sv);
  if ((st = mode(s, theta, &md)) != SPHSTAB_OK)
    return st;
  if (unscale_matrix(md.R, md.d, SPHSTAB__E_RATE(s), rt) != SPHSTAB_OK ||
      unscale_matrix(md.M, md.d, SPHSTAB__E_S(s), st9) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  for (st = 0; st < md.d * md.d; st++) {
    r[st] = rt[st];
    sv[st] = st9[st];
  }
  return SPHSTAB_OK;
}

int sphstab_amplification_k(const sphstab_scene *s, const double *theta, double *a, size_t *n)
{
  sphstab__mode md;
  double t, m[SPHSTAB__MAX_ORDER * SPHSTAB__MAX_ORDER], out[SPHSTAB__MAX_ORDER * SPHSTAB__MAX_ORDER];
  size_t nn, i;
  int st;
  if (s == NULL || theta == NULL || a == NULL || n == NULL)
    return SPHSTAB_EINVAL;
  if (!s->generic)
    return (st = enter(s, theta, &t)) != SPHSTAB_OK ? st : sphstab_amplification(s, t, a, n);
  if ((st = mode(s, theta, &md)) != SPHSTAB_OK)
    return st;
  sphstab__mode_matrix(s->it, &md, s->q.dt, m, &nn);
  if (sphstab__to_user(s, m, nn, out) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  for (i = 0; i < nn * nn; i++)
    a[i] = out[i];
  *n = nn;
  return SPHSTAB_OK;
}

int sphstab_eigenvalues_k(const sphstab_scene *s, const double *theta, double *re, double *im,
                          size_t *n)
{
  sphstab__mode md;
  double t, er[SPHSTAB__MAX_ORDER], ei[SPHSTAB__MAX_ORDER];
  size_t nn, i;
  int st;
  if (s == NULL || theta == NULL || re == NULL || im == NULL || n == NULL)
    return SPHSTAB_EINVAL;
  if (!s->generic)
    return (st = enter(s, theta, &t)) != SPHSTAB_OK ? st : sphstab_eigenvalues(s, t, re, im, n);
  if ((st = mode(s, theta, &md)) != SPHSTAB_OK ||
      (st = sphstab__mode_eigenvalues(s->it, &md, s->q.dt, er, ei, &nn)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < nn; i++)
    if (!sphstab__finite(er[i]) || !sphstab__finite(ei[i]))
      return SPHSTAB_EDOM;
  for (i = 0; i < nn; i++) {
    re[i] = er[i];
    im[i] = ei[i];
  }
  *n = nn;
  return SPHSTAB_OK;
}

/* The generic rate of the mode at theta (scene units). */
static int rate_of(const sphstab_scene *s, const double *theta, double *g)
{
  sphstab__mode md;
  int st = mode(s, theta, &md);
  if (st != SPHSTAB_OK)
    return st;
  return sphstab__mode_rate(s->it, &md, s->q.dt, g);
}

int sphstab_growth_factor_k(const sphstab_scene *s, const double *theta, double *factor)
{
  double t, g;
  int st;
  if (s == NULL || theta == NULL || factor == NULL)
    return SPHSTAB_EINVAL;
  if (!s->generic)
    return (st = enter(s, theta, &t)) != SPHSTAB_OK ? st : sphstab_growth_factor(s, t, factor);
  if ((st = rate_of(s, theta, &g)) != SPHSTAB_OK)
    return st;
  g = exp(g * s->q.dt);
  if (!sphstab__finite(g))
    return SPHSTAB_EDOM;
  *factor = g;
  return SPHSTAB_OK;
}

int sphstab_growth_rate_k(const sphstab_scene *s, const double *theta, double *rate)
{
  double t, g;
  int st;
  if (s == NULL || theta == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if (!s->generic)
    return (st = enter(s, theta, &t)) != SPHSTAB_OK ? st : sphstab_growth_rate(s, t, rate);
  if ((st = rate_of(s, theta, &g)) != SPHSTAB_OK)
    return st;
  if (!sphstab__finite(g) || sphstab__unscale(g, SPHSTAB__E_RATE(s), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *rate = g + 0.0;
  return SPHSTAB_OK;
}

int sphstab_growth_semidiscrete_k(const sphstab_scene *s, const double *theta, double *rate)
{
  sphstab__mode md;
  double t, g;
  int st;
  if (s == NULL || theta == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if (!s->generic)
    return (st = enter(s, theta, &t)) != SPHSTAB_OK ? st
                                                    : sphstab_growth_semidiscrete(s, t, rate);
  if ((st = mode(s, theta, &md)) != SPHSTAB_OK || (st = sphstab__mode_semi(&md, &g)) != SPHSTAB_OK)
    return st;
  if (!sphstab__finite(g) || sphstab__unscale(g, SPHSTAB__E_RATE(s), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *rate = g + 0.0;
  return SPHSTAB_OK;
}

int sphstab_max_growth_k(const sphstab_scene *s, double *theta, double *rate)
{
  sphstab__zone_result zr;
  double g;
  int st, a;
  if (s == NULL || theta == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if (!s->generic)
    return sphstab_max_growth(s, theta, rate);
  if ((st = sphstab__zone_search(s, &zr)) != SPHSTAB_OK)
    return st;
  if (sphstab__unscale(zr.rate, SPHSTAB__E_RATE(s), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  for (a = 0; a < s->p.dim; a++)
    theta[a] = zr.theta[a];
  *rate = g + 0.0;
  return SPHSTAB_OK;
}
