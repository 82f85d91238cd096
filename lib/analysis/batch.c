/* batch.c: many modes per call: the per-mode functions over arrays of theta, and one mode over many stress states. */
#include <math.h>

#include "analysis/amplify.h"
#include "analysis/linear.h"
#include "analysis/nd.h"
#include "analysis/shells.h"
#include "core/num.h"
#include "core/roots.h"
#include "plan/material.h"
#include "plan/scene.h"

/*
 * Each batch function gives its per-mode twin's outputs, computed without
 * what the twin repeats per call: on the 1D fast path one loop over the
 * modes with the scene's validation, sums selection and unit scale hoisted
 * (bit for bit the twin's), and, when theta is equispaced (every theta_i
 * within 8 eps of theta_0 + i (theta_1 - theta_0)), sin and cos of
 * theta_i / 2 from a rotation recurrence restarted every RESTART modes
 * instead of a sin and a cos per mode: equal to the twin's to round-off
 * (the recurrence's relative error stays below RESTART eps, which the
 * shell sums carry into r and s as a few eps of their terms' magnitudes).
 * Elsewhere each mode calls the twin.
 */

enum { OUT_RS, OUT_RATE, OUT_FACTOR, OUT_SEMI };

/* 1 if theta[i * stride] is equispaced to 8 eps. */
static int equispaced(const double *theta, size_t count, size_t stride)
{
  double t0, d;
  size_t i;
  if (count < 3)
    return 0;
  t0 = theta[0];
  d = theta[stride] - t0;
  for (i = 2; i < count; i++) {
    double want = t0 + (double)i * d, got = theta[i * stride];
    if (!(fabs(got - want) <= 8.0 * 2.220446049250313e-16 * fabs(got)))
      return 0;
  }
  return 1;
}

/* One mode of the 1D fast path, with sin and cos of theta/2 given: the
 * per-mode twin's operations (rs_at, sphstab__s_clean_at, sphstab__rate,
 * the unit scale), inline, for the constant flags of the sums wanted.
 * The result in *o1 (and r, s in *o1, *o2 for OUT_RS). */
static inline int mode_1d(const sphstab_scene *sc, double t, double sa, double ca, int want_k,
                          int want_v, int what, double ubk, double ubp, double *o1, double *o2)
{
  sphstab__sums u;
  double r, sv, g, dt = sc->q.dt;
  int planned = t == 0.0 || t == SPHSTAB__PI;
  if (planned)
    sphstab__sums_at(sc, t, &u); /* from the plan, as the twin */
  else
    sphstab__shell_loop(sc, 0.5 * t, sa, ca, want_k, 1, want_v, 0, &u);
  sphstab__rs_from_sums(sc, &u, &r, &sv);
  if (!sphstab__finite(r) || !sphstab__finite(sv))
    return SPHSTAB_EDOM;
  if (what == OUT_RS)
    return sphstab__unscale_by(r, sc->to_rate, SPHSTAB__E_RATE(sc), o1) != SPHSTAB_OK ||
                   sphstab__unscale_by(sv, sc->to_s, SPHSTAB__E_S(sc), o2) != SPHSTAB_OK
               ? SPHSTAB_EDOM
               : SPHSTAB_OK;
  if (planned) {
    sv = sphstab__s_clean(sc, &u, sv);
  } else {
    /* sphstab__s_clean_at's first test inline: above the bound of the
     * scales' largest values, s stands. */
    double pmax = sc->p.density == SPHSTAB_DENSITY_NEIGHBOUR ? ubp * fabs(2.0 * sa * ca) : ubp;
    if (!(fabs(sv) > ubk + pmax))
      sv = sphstab__s_clean_at(sc, t, sa, ca, sv);
  }
  if (what == OUT_SEMI) {
    g = sphstab__semi(r, sv);
    if (sc->p.density == SPHSTAB_DENSITY_CONTINUITY && g < 0.0)
      g = 0.0;
  } else {
    double rdt = r * dt, sdt2 = sv * dt * dt;
    if (sphstab__roots_plain_ok(sv, rdt, sdt2)) {
      g = sphstab__rate_plain(rdt, sdt2, dt);
      if (sc->p.density == SPHSTAB_DENSITY_CONTINUITY && g < 0.0)
        g = 0.0;
    } else {
      g = sphstab__rate(sc, r, sv);
    }
  }
  if (what == OUT_FACTOR) {
    g = exp(g * dt);
    if (!sphstab__finite(g))
      return SPHSTAB_EDOM;
    *o1 = g;
    return SPHSTAB_OK;
  }
  if (!sphstab__finite(g) || sphstab__unscale_by(g, sc->to_rate, SPHSTAB__E_RATE(sc), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *o1 = g + 0.0;
  return SPHSTAB_OK;
}

/* The loop over the modes for constant flags. */
static inline int loop_1d(const sphstab_scene *sc, size_t count, const double *theta, size_t ts,
                          int what, double *out, double *out2, size_t os, int want_k, int want_v)
{
  double sd = 0.0, cd = 1.0, sa = 0.0, ca = 1.0, ubk, ubp;
  int eq = equispaced(theta, count, ts);
  size_t i;
  /* The bounds of sphstab__s_clean_at, once. */
  ubk = 1.02 * sc->ztol * fabs(sc->aK) * sc->kabs_max;
  ubp = 1.02 * sc->ztol * fabs(sc->aP) *
        (sc->p.density == SPHSTAB_DENSITY_NEIGHBOUR ? sc->s1abs_max
                                                    : sc->s1abs_max * sc->s1abs_max);
  if (eq) {
    double half = 0.5 * (theta[ts] - theta[0]);
    sd = sin(half);
    cd = cos(half);
  }
  for (i = 0; i < count; i++) {
    double t = theta[i * ts];
    int st;
    if (!sphstab__theta_ok(t))
      return SPHSTAB_EDOM;
    if (eq && i % RESTART != 0) {
      double x = sa * cd + ca * sd;
      ca = ca * cd - sa * sd;
      sa = x;
    } else {
      sa = sin(0.5 * t);
      ca = cos(0.5 * t);
    }
    st = mode_1d(sc, t, sa, ca, want_k, want_v, what, ubk, ubp, &out[i * os],
                 out2 != NULL ? &out2[i * os] : NULL);
    if (st != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

/* 1 if the 1D fast path serves output `what` of sc: the leapfrog without a
 * remedy (r and s, and the semi-discrete rate, do not depend on the
 * integrator); the other schemes take the per-mode calls. */
static int fast_1d(const sphstab_scene *sc, int what)
{
  if (sc->p.dim != 1 || sc->remedy)
    return 0;
  return what == OUT_RS || what == OUT_SEMI || sc->p.integrator == SPHSTAB_INTEGRATOR_LEAPFROG;
}

/* The 1D fast path over count modes: what selects the output. */
static int batch_1d(const sphstab_scene *sc, size_t count, const double *theta, size_t ts,
                    int what, double *out, double *out2, size_t os)
{
  unsigned sums = sphstab__sums_what(sc);
  int k = (sums & SPHSTAB__SUM_KERN) != 0, v = (sums & SPHSTAB__SUM_VISC) != 0;
  if (k && v)
    return loop_1d(sc, count, theta, ts, what, out, out2, os, 1, 1);
  if (k)
    return loop_1d(sc, count, theta, ts, what, out, out2, os, 1, 0);
  if (v)
    return loop_1d(sc, count, theta, ts, what, out, out2, os, 0, 1);
  return loop_1d(sc, count, theta, ts, what, out, out2, os, 0, 0);
}

int sphstab_rs_n(const sphstab_scene *sc, size_t count, const double *theta, size_t theta_stride,
                 double *r, double *s, size_t out_stride)
{
  size_t i;
  if (sc == NULL || (count > 0 && (theta == NULL || r == NULL || s == NULL)))
    return SPHSTAB_EINVAL;
  if (fast_1d(sc, OUT_RS))
    return batch_1d(sc, count, theta, theta_stride, OUT_RS, r, s, out_stride);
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
  if (sc != NULL && fast_1d(sc, OUT_RATE) && (count == 0 || (theta != NULL && rate != NULL)))
    return batch_1d(sc, count, theta, theta_stride, OUT_RATE, rate, NULL, rate_stride);
  return scalar_n(sphstab_growth_rate, sc, count, theta, theta_stride, rate, rate_stride);
}

int sphstab_growth_factor_n(const sphstab_scene *sc, size_t count, const double *theta,
                            size_t theta_stride, double *factor, size_t factor_stride)
{
  if (sc != NULL && fast_1d(sc, OUT_FACTOR) && (count == 0 || (theta != NULL && factor != NULL)))
    return batch_1d(sc, count, theta, theta_stride, OUT_FACTOR, factor, NULL, factor_stride);
  return scalar_n(sphstab_growth_factor, sc, count, theta, theta_stride, factor, factor_stride);
}

int sphstab_growth_semidiscrete_n(const sphstab_scene *sc, size_t count, const double *theta,
                                  size_t theta_stride, double *rate, size_t rate_stride)
{
  if (sc != NULL && fast_1d(sc, OUT_SEMI) && (count == 0 || (theta != NULL && rate != NULL)))
    return batch_1d(sc, count, theta, theta_stride, OUT_SEMI, rate, NULL, rate_stride);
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

/*
 * A 1D state (rho0, K) at the mode of the sums u: what
 * sphstab__set_material and the per-mode rate do, without writing the
 * scene: the scalar plan's material layer (sphstab__material_plan, the same
 * operations as plan_scalars), r and s from the sums, the round-off rule,
 * the rate and the unit scale.  tmp is a shallow copy of sc whose
 * coefficients and dt are overwritten.
 */
static int material_1d(const sphstab_scene *sc, sphstab_scene *tmp, const sphstab__sums *u,
                       double rho0, double K, double *out)
{
  sphstab__coefs co;
  double qr, qK, r, sv, g, dt;
  int ec, st = sphstab__material_plan(sc, &sc->p, sc->eb, sc->q.mass, sc->q.h, sc->rho, rho0, K,
                                      &ec, &qr, &qK, &dt, &co);
  if (st != SPHSTAB_OK)
    return st;
  sphstab__coefs_store(tmp, &co);
  tmp->q.dt = dt;
  sphstab__rs_from_sums(tmp, u, &r, &sv);
  if (!sphstab__finite(r) || !sphstab__finite(sv))
    return SPHSTAB_EDOM;
  sv = sphstab__s_clean(tmp, u, sv);
  {
    /* sphstab__rate's plain regime inline (roots.h): the same operations. */
    double rdt = r * dt, sdt2 = sv * dt * dt;
    if (sc->p.integrator == SPHSTAB_INTEGRATOR_LEAPFROG && sphstab__roots_plain_ok(sv, rdt, sdt2)) {
      g = sphstab__rate_plain(rdt, sdt2, dt);
      if (sc->p.density == SPHSTAB_DENSITY_CONTINUITY && g < 0.0)
        g = 0.0;
    } else {
      g = sphstab__rate(tmp, r, sv);
    }
  }
  if (!sphstab__finite(g) ||
      sphstab__unscale_by(g, ec > -1000 && ec < 1000 ? sphstab__ldexp(1.0, -ec) : 0.0, -ec, &g) !=
          SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *out = g + 0.0;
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
   * the caller's geometry (read only) and owns nothing.  In 1D only its
   * coefficients and dt change (material_1d); in 2D/3D
   * sphstab__set_material re-plans it. */
  tmp = *sc;
  for (i = 0; i < count; i++) {
    double k = K != NULL ? K[i * stride] : sc->p.bulk_modulus, g, r0 = rho0[i * stride];
    sphstab__mode md;
    int st;
    if (!sphstab__finite(r0) || !(r0 > 0.0) || !sphstab__finite(k) || !(k > 0.0))
      return SPHSTAB_EDOM;
    if (!sc->generic) {
      if ((st = material_1d(sc, &tmp, &u, r0, k, &rate[i * rate_stride])) != SPHSTAB_OK)
        return st;
      continue;
    }
    if ((st = sphstab__set_material(&tmp, r0, k)) != SPHSTAB_OK ||
        (st = sphstab__mode_at(&tmp, &ku, &kx, &md)) != SPHSTAB_OK ||
        (st = sphstab__mode_rate(tmp.it, &md, tmp.q.dt, &g)) != SPHSTAB_OK)
      return st;
    if (!sphstab__finite(g) || sphstab__unscale(g, SPHSTAB__E_RATE(&tmp), &g) != SPHSTAB_OK)
      return SPHSTAB_EDOM;
    rate[i * rate_stride] = g + 0.0;
  }
  return SPHSTAB_OK;
}
