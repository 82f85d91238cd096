/* amplify.c: the amplification matrix, its eigenvalues and the growth rates. */
#include <float.h>
#include <math.h>

#include "analysis/amplify.h"
#include "analysis/linear.h"
#include "core/eig.h"
#include "core/num.h"
#include "core/roots.h"
#include "scheme/integrators.h"

double sphstab__rate(const sphstab_scene *s, double r, double sv)
{
  double rate = s->it->rate(s->it, r, sv, s->q.dt);
  /* Continuity density adds the neutral root lambda = 1. */
  if (s->p.density == SPHSTAB_DENSITY_CONTINUITY && rate < 0.0)
    rate = 0.0;
  return rate;
}

/* The matrix at theta from the sums; n = sphstab_scene_order (the
 * leapfrog without a remedy keeps the arithmetic of the earlier versions;
 * every other scheme is built by schemes.c from the mode's inputs). */
static void matrix(const sphstab_scene *s, const sphstab__sums *u, double *a, size_t *n)
{
  double r, sv, dt = s->q.dt, damp;
  if (s->remedy || s->p.integrator != SPHSTAB_INTEGRATOR_LEAPFROG) {
    sphstab__mode1 m;
    sphstab__mode md;
    sphstab__mode1_from_sums(s, u, &m);
    md.d = 1;
    md.continuity = s->p.density == SPHSTAB_DENSITY_CONTINUITY;
    md.R[0] = m.r;
    md.K[0] = md.Ms[0] = m.kx;
    md.N[0] = m.krho;
    md.p[0] = m.p;
    md.chi = m.chi;
    sphstab__mode_matrix(s->it, &md, dt, a, n);
    return;
  }
  sphstab__rs_from_sums(s, u, &r, &sv);
  damp = 1.0 - r * dt;
  if (s->p.density != SPHSTAB_DENSITY_CONTINUITY) {
    a[0] = damp;
    a[1] = sv * dt;
    a[2] = dt * damp;
    a[3] = 1.0 + sv * dt * dt;
    *n = 2;
  } else {
    /* Basis (dv, dx, w = -i drho): drho = 2 i m S1 dx for summation, so the
     * stress force -2 i m g S1 drho becomes p g w with p = 2 m S1, and
     * w^{n+1} = w^n + dt p dv^{n+1/2}. */
    double sk = s->aK * u->kern, p = 2.0 * s->q.mass * u->s1, pg = p * s->g;
    a[0] = damp;
    a[1] = dt * sk;
    a[2] = dt * pg;
    a[3] = dt * damp;
    a[4] = 1.0 + dt * dt * sk;
    a[5] = dt * dt * pg;
    a[6] = dt * p * damp;
    a[7] = dt * dt * p * sk;
    a[8] = 1.0 + dt * dt * p * pg;
    *n = 3;
  }
}

/* The unit exponent of basis entry i of s's scheme. */
static int basis_exponent(const sphstab_scene *s, size_t i)
{
  int kind = sphstab__scheme_basis(s->it, (size_t)s->p.dim,
                                   s->p.density == SPHSTAB_DENSITY_CONTINUITY, i);
  switch (kind) {
  case SPHSTAB__BASIS_VELOCITY:
    return SPHSTAB__E_SPEED(s);
  case SPHSTAB__BASIS_POSITION:
    return s->ea;
  case SPHSTAB__BASIS_DENSITY:
    return SPHSTAB__E_DENSITY(s);
  default:
    return SPHSTAB__E_ACCEL(s);
  }
}

int sphstab__to_user(const sphstab_scene *s, const double *m, size_t n, double *a)
{
  size_t i, j;
  for (i = 0; i < n; i++) {
    for (j = 0; j < n; j++) {
      /* Unit exponents of the basis: dv (length/time), dx, -i drho, a. */
      int ei = basis_exponent(s, i), ej = basis_exponent(s, j);
      if (!sphstab__finite(m[i * n + j]) ||
          sphstab__unscale(m[i * n + j], ei - ej, &a[i * n + j]) != SPHSTAB_OK)
        return SPHSTAB_EDOM;
    }
  }
  return SPHSTAB_OK;
}

int sphstab_amplification(const sphstab_scene *s, double theta, double *a, size_t *n)
{
  sphstab__sums u;
  double m[36], out[36];
  size_t nn, i;
  if (s == NULL || a == NULL || n == NULL)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  if (!sphstab__theta_ok(theta))
    return SPHSTAB_EDOM;
  sphstab__sums_at(s, theta, &u);
  matrix(s, &u, m, &nn);
  if (sphstab__to_user(s, m, nn, out) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  for (i = 0; i < nn * nn; i++)
    a[i] = out[i];
  *n = nn;
  return SPHSTAB_OK;
}

/* Eigenvalues of the 3x3 matrix m (row-major) by LAPACK's dgeev, sorted by
 * decreasing modulus.  The row-major array read as column-major is the
 * transpose, which has the same eigenvalues, so no copy or LAPACKE-side
 * allocation is needed; the workspace is on the stack (3n is dgeev's minimum
 * without eigenvectors). */
static int eig3(double m[9], double re[3], double im[3])
{
  int i, j, st = sphstab__geev(3, m, re, im);
  if (st != SPHSTAB_OK)
    return st;
  for (i = 1; i < 3; i++) {
    for (j = i; j > 0 && hypot(re[j], im[j]) > hypot(re[j - 1], im[j - 1]); j--) {
      double tr = re[j], ti = im[j];
      re[j] = re[j - 1];
      im[j] = im[j - 1];
      re[j - 1] = tr;
      im[j - 1] = ti;
    }
  }
  return SPHSTAB_OK;
}

int sphstab_eigenvalues(const sphstab_scene *s, double theta, double *re, double *im, size_t *n)
{
  sphstab__sums u;
  double m[9], er[6], ei[6], rate;
  size_t nn, i;
  if (s == NULL || re == NULL || im == NULL || n == NULL)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  if (!sphstab__theta_ok(theta))
    return SPHSTAB_EDOM;
  sphstab__sums_at(s, theta, &u);
  if (s->p.integrator != SPHSTAB_INTEGRATOR_LEAPFROG) {
    /* The reduced scalar scheme of (r, s) and the neutral roots of
     * continuity (schemes.c). */
    double r, sv;
    sphstab__rs_from_sums(s, &u, &r, &sv);
    if (!sphstab__finite(r) || !sphstab__finite(sv))
      return SPHSTAB_EDOM;
    nn = s->it->roots(s->it, r, sv, s->q.dt, er, ei, &rate);
    if (s->p.density == SPHSTAB_DENSITY_CONTINUITY)
      for (i = 0; i < s->it->nneutral; i++) {
        er[nn] = s->it->neutral[i];
        ei[nn++] = 0.0;
      }
    if (!sphstab__finite(rate) && !(rate == -HUGE_VAL))
      return SPHSTAB_EDOM;
    sphstab__sort_eig(nn, er, ei);
  } else if (s->p.density != SPHSTAB_DENSITY_CONTINUITY) {
    double r, sv;
    sphstab__rs_from_sums(s, &u, &r, &sv);
    sphstab__roots(r, sv, s->q.dt, er, ei, &rate);
    nn = 2;
  } else {
    double mu[9];
    int st;
    matrix(s, &u, m, &nn);
    for (i = 0; i < 9; i++) {
      if (!sphstab__finite(m[i]))
        return SPHSTAB_EDOM;
    }
    /* The eigenvalues do not depend on the units; the matrix in the
     * caller's units, when it is representable, gives the very numbers
     * that a caller's own dgeev on sphstab_amplification would. */
    if (sphstab__to_user(s, m, nn, mu) == SPHSTAB_OK) {
      for (i = 0; i < 9; i++)
        m[i] = mu[i];
    }
    st = eig3(m, er, ei);
    if (st != SPHSTAB_OK)
      return st;
  }
  for (i = 0; i < nn; i++) {
    if (!sphstab__finite(er[i]) || !sphstab__finite(ei[i]))
      return SPHSTAB_EDOM;
  }
  for (i = 0; i < nn; i++) {
    re[i] = er[i];
    im[i] = ei[i];
  }
  *n = nn;
  return SPHSTAB_OK;
}

/* r and s at theta, validated, with s cleaned by the round-off rule (the
 * growth of a mode whose s is zero to round-off is that of s = 0, as the
 * searches decide it). */
static int rs_at(const sphstab_scene *s, double theta, double *r, double *sv)
{
  sphstab__sums u;
  double sa = 0.0, ca = 1.0;
  int planned;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  if (!sphstab__theta_ok(theta))
    return SPHSTAB_EDOM;
  planned = theta == 0.0 || theta == SPHSTAB__PI;
  if (planned) {
    sphstab__sums_at(s, theta, &u);
  } else {
    /* Without the round-off scales, which s_clean_at forms only when s is
     * small enough to need them (the same result). */
    sa = sin(0.5 * theta);
    ca = cos(0.5 * theta);
    sphstab__sums_eval_sc(s, theta, sa, ca, sphstab__sums_what(s) | SPHSTAB__SUM_NOSCALE, &u);
  }
  sphstab__rs_from_sums(s, &u, r, sv);
  if (!sphstab__finite(*r) || !sphstab__finite(*sv))
    return SPHSTAB_EDOM;
  *sv = planned ? sphstab__s_clean(s, &u, *sv) : sphstab__s_clean_at(s, theta, sa, ca, *sv);
  return SPHSTAB_OK;
}

int sphstab_growth_rate(const sphstab_scene *s, double theta, double *rate)
{
  double r, sv, g;
  int st;
  if (s == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if ((st = rs_at(s, theta, &r, &sv)) != SPHSTAB_OK)
    return st;
  g = sphstab__rate(s, r, sv);
  if (!sphstab__finite(g) || sphstab__unscale_by(g, s->to_rate, SPHSTAB__E_RATE(s), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *rate = g + 0.0; /* + 0.0: no -0 for a neutral mode */
  return SPHSTAB_OK;
}

int sphstab_growth_factor(const sphstab_scene *s, double theta, double *factor)
{
  double r, sv, g;
  int st;
  if (s == NULL || factor == NULL)
    return SPHSTAB_EINVAL;
  if ((st = rs_at(s, theta, &r, &sv)) != SPHSTAB_OK)
    return st;
  g = exp(sphstab__rate(s, r, sv) * s->q.dt);
  if (!sphstab__finite(g))
    return SPHSTAB_EDOM;
  *factor = g;
  return SPHSTAB_OK;
}

int sphstab_growth_semidiscrete(const sphstab_scene *s, double theta, double *rate)
{
  double r, sv, g;
  int st;
  if (s == NULL || rate == NULL)
    return SPHSTAB_EINVAL;
  if ((st = rs_at(s, theta, &r, &sv)) != SPHSTAB_OK)
    return st;
  g = sphstab__semi(r, sv);
  if (s->p.density == SPHSTAB_DENSITY_CONTINUITY && g < 0.0)
    g = 0.0; /* the neutral mode drho - 2 i m S1 dx */
  if (!sphstab__finite(g) || sphstab__unscale(g, SPHSTAB__E_RATE(s), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *rate = g + 0.0;
  return SPHSTAB_OK;
}
