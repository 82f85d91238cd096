/* wave.c: the analysis at a wave vector theta[dim]: the forms valid in every dimension. */
#include <math.h>

#include "internal.h"

/*
 * In 1D a wave vector is theta[0]; the analysis is even and 2 pi periodic
 * in it, so it is reduced to [0, pi] (unchanged when it is there already,
 * so that these forms equal the scalar ones bit for bit) and the scalar
 * functions answer.
 */

/* theta[0] of a 1D scene reduced to [0, pi]; SPHSTAB_EDOM if not finite. */
static int reduce_1d(const double *theta, double *t)
{
  double x = theta[0];
  if (!sphstab__finite(x))
    return SPHSTAB_EDOM;
  if (!(x >= 0.0 && x <= SPHSTAB__PI))
    x = fabs(remainder(x, 2.0 * SPHSTAB__PI));
  *t = x > SPHSTAB__PI ? SPHSTAB__PI : x;
  return SPHSTAB_OK;
}

/* Common entry: scene and theta present, the 1D angle in *t. */
static int enter(const sphstab_scene *s, const double *theta, double *t)
{
  if (s == NULL || theta == NULL)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  return reduce_1d(theta, t);
}

int sphstab_rs_k(const sphstab_scene *s, const double *theta, double *r, double *sv)
{
  double t;
  int st = enter(s, theta, &t);
  return st != SPHSTAB_OK ? st : sphstab_rs(s, t, r, sv);
}

int sphstab_amplification_k(const sphstab_scene *s, const double *theta, double *a, size_t *n)
{
  double t;
  int st = enter(s, theta, &t);
  return st != SPHSTAB_OK ? st : sphstab_amplification(s, t, a, n);
}

int sphstab_eigenvalues_k(const sphstab_scene *s, const double *theta, double *re, double *im,
                          size_t *n)
{
  double t;
  int st = enter(s, theta, &t);
  return st != SPHSTAB_OK ? st : sphstab_eigenvalues(s, t, re, im, n);
}

int sphstab_growth_factor_k(const sphstab_scene *s, const double *theta, double *factor)
{
  double t;
  int st = enter(s, theta, &t);
  return st != SPHSTAB_OK ? st : sphstab_growth_factor(s, t, factor);
}

int sphstab_growth_rate_k(const sphstab_scene *s, const double *theta, double *rate)
{
  double t;
  int st = enter(s, theta, &t);
  return st != SPHSTAB_OK ? st : sphstab_growth_rate(s, t, rate);
}

int sphstab_growth_semidiscrete_k(const sphstab_scene *s, const double *theta, double *rate)
{
  double t;
  int st = enter(s, theta, &t);
  return st != SPHSTAB_OK ? st : sphstab_growth_semidiscrete(s, t, rate);
}

int sphstab_max_growth_k(const sphstab_scene *s, double *theta, double *rate)
{
  if (s == NULL || theta == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  return sphstab_max_growth(s, theta, rate);
}
