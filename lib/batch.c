/* batch.c: many modes per call: the per-mode functions over arrays of theta, and one mode over many stress states. */
#include <math.h>

#include "nd.h"

/*
 * Each batch function applies its per-mode twin to every mode, so that its
 * outputs are the twin's bit for bit; it skips only what the twin repeats
 * per call.  (The equispaced fast path and the shared lattice sums live in
 * the functions below, which the twins call too.)
 */

int sphstab_rs_n(const sphstab_scene *sc, size_t count, const double *theta, size_t theta_stride,
                 double *r, double *s, size_t out_stride)
{
  size_t i;
  if (sc == NULL || (count > 0 && (theta == NULL || r == NULL || s == NULL)))
    return SPHSTAB_EINVAL;
  for (i = 0; i < count; i++) {
    int st = sphstab_rs(sc, theta[i * theta_stride], &r[i * out_stride], &s[i * out_stride]);
    if (st != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

/* The per-mode function f over count modes (1D forms). */
static int scalar_n(int (*f)(const sphstab_scene *, double, double *), const sphstab_scene *sc,
                    size_t count, const double *theta, size_t theta_stride, double *out,
                    size_t out_stride)
{
  size_t i;
  if (sc == NULL || (count > 0 && (theta == NULL || out == NULL)))
    return SPHSTAB_EINVAL;
  for (i = 0; i < count; i++) {
    int st = f(sc, theta[i * theta_stride], &out[i * out_stride]);
    if (st != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

int sphstab_growth_rate_n(const sphstab_scene *sc, size_t count, const double *theta,
                          size_t theta_stride, double *rate, size_t rate_stride)
{
  return scalar_n(sphstab_growth_rate, sc, count, theta, theta_stride, rate, rate_stride);
}

int sphstab_growth_factor_n(const sphstab_scene *sc, size_t count, const double *theta,
                            size_t theta_stride, double *factor, size_t factor_stride)
{
  return scalar_n(sphstab_growth_factor, sc, count, theta, theta_stride, factor, factor_stride);
}

int sphstab_growth_semidiscrete_n(const sphstab_scene *sc, size_t count, const double *theta,
                                  size_t theta_stride, double *rate, size_t rate_stride)
{
  return scalar_n(sphstab_growth_semidiscrete, sc, count, theta, theta_stride, rate, rate_stride);
}

int sphstab_eigenvalues_n(const sphstab_scene *sc, size_t count, const double *theta,
                          size_t theta_stride, double *re, double *im, size_t out_stride)
{
  size_t i, n;
  if (sc == NULL || (count > 0 && (theta == NULL || re == NULL || im == NULL)))
    return SPHSTAB_EINVAL;
  for (i = 0; i < count; i++) {
    int st = sphstab_eigenvalues(sc, theta[i * theta_stride], &re[i * out_stride],
                                 &im[i * out_stride], &n);
    if (st != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

int sphstab_rs_kn(const sphstab_scene *sc, size_t count, const double *theta, size_t theta_stride,
                  double *r, double *s, size_t out_stride)
{
  size_t i;
  if (sc == NULL || (count > 0 && (theta == NULL || r == NULL || s == NULL)))
    return SPHSTAB_EINVAL;
  for (i = 0; i < count; i++) {
    int st = sphstab_rs_k(sc, &theta[i * theta_stride], &r[i * out_stride], &s[i * out_stride]);
    if (st != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

/* The per-mode function f over count wave vectors. */
static int vector_n(int (*f)(const sphstab_scene *, const double *, double *),
                    const sphstab_scene *sc, size_t count, const double *theta,
                    size_t theta_stride, double *out, size_t out_stride)
{
  size_t i;
  if (sc == NULL || (count > 0 && (theta == NULL || out == NULL)))
    return SPHSTAB_EINVAL;
  for (i = 0; i < count; i++) {
    int st = f(sc, &theta[i * theta_stride], &out[i * out_stride]);
    if (st != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

int sphstab_growth_rate_kn(const sphstab_scene *sc, size_t count, const double *theta,
                           size_t theta_stride, double *rate, size_t rate_stride)
{
  return vector_n(sphstab_growth_rate_k, sc, count, theta, theta_stride, rate, rate_stride);
}

int sphstab_growth_semidiscrete_kn(const sphstab_scene *sc, size_t count, const double *theta,
                                   size_t theta_stride, double *rate, size_t rate_stride)
{
  return vector_n(sphstab_growth_semidiscrete_k, sc, count, theta, theta_stride, rate,
                  rate_stride);
}

int sphstab_eigenvalues_kn(const sphstab_scene *sc, size_t count, const double *theta,
                           size_t theta_stride, double *re, double *im, size_t out_stride)
{
  size_t i, n;
  if (sc == NULL || (count > 0 && (theta == NULL || re == NULL || im == NULL)))
    return SPHSTAB_EINVAL;
  for (i = 0; i < count; i++) {
    int st = sphstab_eigenvalues_k(sc, &theta[i * theta_stride], &re[i * out_stride],
                                   &im[i * out_stride], &n);
    if (st != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

int sphstab_growth_rate_materials(const sphstab_scene *sc, const double *theta, size_t count,
                                  const double *rho0, const double *K, size_t stride, double *rate,
                                  size_t rate_stride)
{
  sphstab_scene tmp;
  sphstab__sums u;
  sphstab__ksums ku;
  sphstab__kxsums kx;
  double t = 0.0;
  size_t i;
  int a;
  if (sc == NULL || theta == NULL || (count > 0 && (rho0 == NULL || rate == NULL)))
    return SPHSTAB_EINVAL;
  for (a = 0; a < sc->p.dim; a++)
    if (!sphstab__finite(theta[a]))
      return SPHSTAB_EDOM;
  /* The mode's sums once, every term (sphstab__sums_at skips the kernel or
   * viscous sums only where their coefficient is 0, which gives the same
   * r and s). */
  if (sc->generic) {
    sphstab__ksums_eval(sc, theta, &ku, &kx);
  } else {
    t = sphstab__reduce_theta(theta[0]);
    if (t > 0.0 && t < SPHSTAB__PI)
      sphstab__sums_eval(sc, t, SPHSTAB__SUM_ALL, &u);
    else
      sphstab__sums_at(sc, t, &u);
  }
  /* A shallow copy whose scalar layer is re-planned per state: it shares
   * the caller's geometry (read only) and owns nothing. */
  tmp = *sc;
  for (i = 0; i < count; i++) {
    double k = K != NULL ? K[i * stride] : sc->p.bulk_modulus, g, r, sv;
    int st = sphstab__set_material(&tmp, rho0[i * stride], k);
    if (st != SPHSTAB_OK)
      return st;
    if (sc->generic) {
      sphstab__mode md;
      if ((st = sphstab__mode_at(&tmp, &ku, &kx, &md)) != SPHSTAB_OK ||
          (st = sphstab__mode_rate(&tmp, &md, &g)) != SPHSTAB_OK)
        return st;
    } else {
      sphstab__rs_from_sums(&tmp, &u, &r, &sv);
      if (!sphstab__finite(r) || !sphstab__finite(sv))
        return SPHSTAB_EDOM;
      g = sphstab__rate(&tmp, r, sphstab__s_clean(&tmp, &u, sv));
    }
    if (!sphstab__finite(g) || sphstab__unscale(g, SPHSTAB__E_RATE(&tmp), &g) != SPHSTAB_OK)
      return SPHSTAB_EDOM;
    rate[i * rate_stride] = g + 0.0;
  }
  return SPHSTAB_OK;
}
