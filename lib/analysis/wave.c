/* wave.c: the analysis at one wave vector, in every dimension, from the scene's mode source; the scalar 1D forms are wrappers of it. */
#include <math.h>

#include "analysis/source.h"

/*
 * Each function takes the mode at theta (dim components, any finite
 * values: the 1D shells reduce theta to [0, pi] by symmetry, the neighbour
 * table is periodic over the reciprocal lattice) from the scene's source
 * (source.h), then the integrator's row (scheme/integrators.h) and the
 * scene's units (sphstab__unscale).  The scalar 1D forms check dim and
 * theta in [0, pi] and call the wave-vector form at &theta, so that the two
 * are equal bit for bit.
 */

/* The unit exponent of basis entry i of s's integrator state. */
static int basis_exponent(const sphstab_scene *s, size_t i)
{
  switch (sphstab__scheme_basis(s->it, (size_t)s->p.dim, s->p.density == SPHSTAB_DENSITY_CONTINUITY,
                                (size_t)s->ns, i)) {
  case SPHSTAB__BASIS_VELOCITY:
    return SPHSTAB__E_SPEED(s);
  case SPHSTAB__BASIS_POSITION:
    return s->ea;
  case SPHSTAB__BASIS_DENSITY:
    return SPHSTAB__E_DENSITY(s);
  case SPHSTAB__BASIS_STRESS:
    return SPHSTAB__E_STRESS(s);
  default:
    return SPHSTAB__E_ACCEL(s);
  }
}

/* A d x d matrix in scene units times 2^e into out (no -0): EDOM unless
 * every entry is finite and the largest in magnitude is 0 (in scene
 * units) or a normal double once scaled.  The smaller entries may round
 * into the subnormal range or to 0 (the round-off parts of R and S next
 * to their leading entries, at 1e150 and beyond): an absolute error of at
 * most 2^-1075, within the unit roundoff of the largest entry (2^-1022 at
 * the least), so the matrix is accurate normwise as a normal one is; a
 * matrix whose every entry is subnormal, underflows to 0 or overflows is
 * not representable.  A 1 x 1 matrix so has sphstab__unscale's rule, the
 * 1D batch's (analysis/shells_batch.c). */
static int unscale_matrix(const double *m, int d, int e, double *out)
{
  double big = 0.0;
  int i;
  for (i = 0; i < d * d; i++) {
    if (!sphstab__finite(m[i]))
      return SPHSTAB_EDOM;
    big = fmax(big, fabs(m[i]));
  }
  if (big != 0.0 && !sphstab__normal(sphstab__ldexp(big, e)))
    return SPHSTAB_EDOM;
  for (i = 0; i < d * d; i++)
    out[i] = sphstab__ldexp(m[i], e) + 0.0;
  return SPHSTAB_OK;
}

int sphstab_rs_k(const sphstab_scene *s, const double *theta, double *r, double *sv)
{
  sphstab__mode md;
  double rt[9], st9[9];
  int st;
  if (s == NULL || theta == NULL || r == NULL || sv == NULL)
    return SPHSTAB_EINVAL;
  if ((st = sphstab__mode_at(s, theta, SPHSTAB__MODE_MATRICES, &md)) != SPHSTAB_OK)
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

int sphstab_stiffness_eigenvalues_k(const sphstab_scene *s, const double *theta, double *re,
                                    double *im, int *flutter)
{
  sphstab__mode md;
  double lr[3], li[3];
  int st, i, e, fl = 0;
  if (s == NULL || theta == NULL || re == NULL || im == NULL || flutter == NULL)
    return SPHSTAB_EINVAL;
  e = SPHSTAB__E_S(s);
  if ((st = sphstab__mode_at(s, theta, SPHSTAB__MODE_FULL, &md)) != SPHSTAB_OK)
    return st;
  /* mode_finish: lam the eigenvalues (the real parts on the general path,
   * ascending), lim the imaginary parts cleaned by the rule. */
  for (i = 0; i < md.d; i++) {
    double y = md.general ? md.lim[i] : 0.0;
    if (!sphstab__finite(md.lam[i]) || sphstab__unscale(md.lam[i], e, &lr[i]) != SPHSTAB_OK ||
        sphstab__unscale(y, e, &li[i]) != SPHSTAB_OK)
      return SPHSTAB_EDOM;
    fl |= y != 0.0;
  }
  for (i = 0; i < md.d; i++) {
    re[i] = lr[i] + 0.0;
    im[i] = li[i] + 0.0;
  }
  *flutter = fl;
  return SPHSTAB_OK;
}

int sphstab_amplification_k(const sphstab_scene *s, const double *theta, double *a, size_t *n)
{
  sphstab__mode md;
  double m[SPHSTAB__MAX_ORDER * SPHSTAB__MAX_ORDER], out[SPHSTAB__MAX_ORDER * SPHSTAB__MAX_ORDER];
  size_t nn, i, j;
  int st;
  if (s == NULL || theta == NULL || a == NULL || n == NULL)
    return SPHSTAB_EINVAL;
  if ((st = sphstab__mode_at(s, theta, SPHSTAB__MODE_FULL, &md)) != SPHSTAB_OK)
    return st;
  sphstab__mode_matrix(s->it, &md, s->q.dt, m, &nn);
  /* Entry (i, j) carries 2^(e_i - e_j), e the unit exponents of the basis
   * (dv: length/time, dx: length, -i drho: density, a: acceleration). */
  for (i = 0; i < nn; i++)
    for (j = 0; j < nn; j++)
      if (!sphstab__finite(m[i * nn + j]) ||
          sphstab__unscale(m[i * nn + j], basis_exponent(s, i) - basis_exponent(s, j),
                           &out[i * nn + j]) != SPHSTAB_OK)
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
  double er[SPHSTAB__MAX_ORDER], ei[SPHSTAB__MAX_ORDER];
  size_t nn, i;
  int st;
  if (s == NULL || theta == NULL || re == NULL || im == NULL || n == NULL)
    return SPHSTAB_EINVAL;
  if ((st = sphstab__mode_at(s, theta, SPHSTAB__MODE_RATE, &md)) != SPHSTAB_OK ||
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

/* The mode's path of growth (below): the mode at theta, the integrator
 * row's rate (or the semi-discrete rate) and the caller's units.  Out of
 * line, so that its mode record's frame is not set up on the growth
 * member's path. */
static int growth_mode(const sphstab_scene *s, const double *theta, int what, double *out)
{
  sphstab__mode md;
  double g;
  int st;
  if ((st = sphstab__mode_at(s, theta, SPHSTAB__MODE_RATE, &md)) != SPHSTAB_OK ||
      (st = what == SPHSTAB__OUT_SEMI ? sphstab__mode_semi(&md, &g)
                                      : sphstab__mode_rate(s->it, &md, s->q.dt, &g)) != SPHSTAB_OK)
    return st;
  return sphstab__growth_out(s, what, g, out);
}

/* The growth of the mode at theta: what is SPHSTAB__OUT_RATE (per unit
 * time, ln|lambda_max| / dt), OUT_FACTOR (per step, |lambda_max|) or
 * OUT_SEMI (semi-discrete).  A source with a growth member serves the
 * mode itself where it can (the 1D shells: r and s, the rate and the
 * units without the mode record and the integrator row's indirect
 * call, the bits and statuses of the path below). */
static SPHSTAB__INLINE int growth(const sphstab_scene *s, const double *theta, int what,
                                  double *out)
{
  const sphstab__source *src;
  int st;
  if (s == NULL || theta == NULL || out == NULL)
    return SPHSTAB_EINVAL;
  src = sphstab__source_of(s);
  if (src->growth != NULL && src->growth(s, theta, what, out, &st))
    return st;
  return growth_mode(s, theta, what, out);
}

int sphstab_growth_factor_k(const sphstab_scene *s, const double *theta, double *factor)
{
  return growth(s, theta, SPHSTAB__OUT_FACTOR, factor);
}

int sphstab_growth_rate_k(const sphstab_scene *s, const double *theta, double *rate)
{
  return growth(s, theta, SPHSTAB__OUT_RATE, rate);
}

int sphstab_growth_semidiscrete_k(const sphstab_scene *s, const double *theta, double *rate)
{
  return growth(s, theta, SPHSTAB__OUT_SEMI, rate);
}

int sphstab__mode_verdict(const sphstab_scene *s, const double *theta, sphstab_verdict *v,
                          double *dt)
{
  sphstab__mode md;
  double lmax, lim = 0.0;
  int st;
  if ((st = sphstab__mode_at(s, theta, SPHSTAB__MODE_FULL, &md)) != SPHSTAB_OK ||
      (dt != NULL && (st = sphstab__mode_limit(s, &md, &lim)) != SPHSTAB_OK))
    return st;
  lmax = sphstab__mode_lmax(s, &md);
  if (lmax > md.tol)
    *v = SPHSTAB_UNSTABLE;
  else
    *v = lmax >= -md.tol ? SPHSTAB_MARGINAL : SPHSTAB_STABLE;
  if (dt != NULL)
    *dt = lim;
  return SPHSTAB_OK;
}

/* ------------------------------------------------------------------------ */
/* The scalar 1D forms                                                      */

/* The scalar forms' checks: the outputs given, dim 1, theta in [0, pi]. */
static int scalar(const sphstab_scene *s, int outputs, double theta)
{
  if (s == NULL || !outputs)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  return sphstab__theta_ok(theta) ? SPHSTAB_OK : SPHSTAB_EDOM;
}

int sphstab_rs(const sphstab_scene *s, double theta, double *r, double *s_out)
{
  int st = scalar(s, r != NULL && s_out != NULL, theta);
  return st != SPHSTAB_OK ? st : sphstab_rs_k(s, &theta, r, s_out);
}

int sphstab_amplification(const sphstab_scene *s, double theta, double *a, size_t *n)
{
  int st = scalar(s, a != NULL && n != NULL, theta);
  return st != SPHSTAB_OK ? st : sphstab_amplification_k(s, &theta, a, n);
}

int sphstab_eigenvalues(const sphstab_scene *s, double theta, double *re, double *im, size_t *n)
{
  int st = scalar(s, re != NULL && im != NULL && n != NULL, theta);
  return st != SPHSTAB_OK ? st : sphstab_eigenvalues_k(s, &theta, re, im, n);
}

int sphstab_growth_factor(const sphstab_scene *s, double theta, double *factor)
{
  int st = scalar(s, factor != NULL, theta);
  return st != SPHSTAB_OK ? st : growth(s, &theta, SPHSTAB__OUT_FACTOR, factor); /* sphstab_growth_factor_k's */
}

int sphstab_growth_rate(const sphstab_scene *s, double theta, double *rate)
{
  int st = scalar(s, rate != NULL, theta);
  return st != SPHSTAB_OK ? st : growth(s, &theta, SPHSTAB__OUT_RATE, rate); /* sphstab_growth_rate_k's */
}

int sphstab_growth_semidiscrete(const sphstab_scene *s, double theta, double *rate)
{
  int st = scalar(s, rate != NULL, theta);
  return st != SPHSTAB_OK ? st : growth(s, &theta, SPHSTAB__OUT_SEMI, rate); /* sphstab_growth_semidiscrete_k's */
}

/* The round-off bound of s (sphstab_rs): the mode's bound of M's
 * eigenvalue, which in 1D is s itself. */
int sphstab_s_roundoff(const sphstab_scene *s, double theta, double *bound)
{
  sphstab__mode md;
  double b;
  int st = scalar(s, bound != NULL, theta);
  if (st != SPHSTAB_OK || (st = sphstab__mode_at(s, &theta, SPHSTAB__MODE_FULL, &md)) != SPHSTAB_OK)
    return st;
  b = md.tol;
  if (!sphstab__finite(b) || sphstab__unscale(b, SPHSTAB__E_S(s), &b) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *bound = b;
  return SPHSTAB_OK;
}
