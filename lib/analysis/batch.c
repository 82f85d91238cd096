/* batch.c: many modes per call: the per-mode functions over arrays of theta, and one mode over many stress states. */
#include <math.h>

#include "analysis/source.h"
#include "core/array.h"
#include "plan/material.h"

/*
 * Each batch function gives its per-mode twin's outputs.  The _n forms
 * (1D: theta in [0, pi]) and the _kn forms (every dimension) are one loop,
 * which the scene's source may serve itself (source.h's batch: the 1D
 * shells hoist the validation, the sums selection and the unit scale out
 * of the loop, bit for bit the per-mode results, and over equispaced
 * theta take sin and cos of theta/2 from a recurrence, to round-off);
 * otherwise each mode calls its twin (always for the amplification
 * matrix, whose per-mode work is the matrix itself).
 */

/* Mode i of what at theta (scalar: the 1D forms). */
static int one(const sphstab_scene *sc, const double *theta, int what, int scalar, double *o1,
               double *o2)
{
  size_t n;
  switch (what) {
  case SPHSTAB__OUT_RS:
    return scalar ? sphstab_rs(sc, *theta, o1, o2) : sphstab_rs_k(sc, theta, o1, o2);
  case SPHSTAB__OUT_RATE:
    return scalar ? sphstab_growth_rate(sc, *theta, o1) : sphstab_growth_rate_k(sc, theta, o1);
  case SPHSTAB__OUT_FACTOR:
    return scalar ? sphstab_growth_factor(sc, *theta, o1) : sphstab_growth_factor_k(sc, theta, o1);
  case SPHSTAB__OUT_SEMI:
    return scalar ? sphstab_growth_semidiscrete(sc, *theta, o1)
                  : sphstab_growth_semidiscrete_k(sc, theta, o1);
  case SPHSTAB__OUT_AMP:
    return scalar ? sphstab_amplification(sc, *theta, o1, &n)
                  : sphstab_amplification_k(sc, theta, o1, &n);
  default:
    return scalar ? sphstab_eigenvalues(sc, *theta, o1, o2, &n)
                  : sphstab_eigenvalues_k(sc, theta, o1, o2, &n);
  }
}

/* The doubles one mode of what writes to each output array (scalar: the
 * 1D forms, whose r and s are single values). */
static size_t width(const sphstab_scene *sc, int what, int scalar)
{
  size_t d = (size_t)sc->p.dim, n = sphstab_scene_order(sc);
  switch (what) {
  case SPHSTAB__OUT_RS:
    return scalar ? 1 : d * d;
  case SPHSTAB__OUT_EIG:
    return n;
  case SPHSTAB__OUT_AMP:
    return n * n;
  default:
    return 1;
  }
}

/* 1 if count blocks of w doubles at a stride of stride doubles have
 * indices that a size_t holds in bytes (the last block's end is
 * (count - 1) stride + w doubles from the start). */
static int fits(size_t count, size_t stride, size_t w)
{
  size_t last;
  return count == 0 ||
         (sphstab__mul_size(count - 1, stride, &last) && last <= (size_t)-1 / sizeof(double) - w);
}

/* count modes of what: theta at a stride ts, outputs at os; o2 the second
 * output (r and s, the eigenvalues' imaginary parts), or NULL.  EINVAL
 * for NULL arrays, for arrays that no address range holds, and for a
 * stride that would overlap one mode's several outputs with the next's. */
static int batch(const sphstab_scene *sc, size_t count, const double *theta, size_t ts, int what,
                 int scalar, double *o1, double *o2, size_t os)
{
  const sphstab__source *src;
  size_t i, w;
  int st;
  int two = what == SPHSTAB__OUT_RS || what == SPHSTAB__OUT_EIG;
  if (sc == NULL || (count > 0 && (theta == NULL || o1 == NULL || (two && o2 == NULL))))
    return SPHSTAB_EINVAL;
  w = width(sc, what, scalar);
  /* A count that no array of modes could hold is a negative count
   * converted (-1 from Fortran or ctypes), even at strides 0, where the
   * arrays would fit: 2^64 - 1 modes would run for ever. */
  if (!sphstab__count_ok(count, sizeof(double)) ||
      !fits(count, ts, scalar ? 1 : (size_t)sc->p.dim) || !fits(count, os, w) ||
      (count > 1 && w > 1 && os < w))
    return SPHSTAB_EINVAL;
  src = sphstab__source_of(sc);
  if (what != SPHSTAB__OUT_AMP && (!scalar || sc->p.dim == 1) && src->batch != NULL &&
      src->batch(sc, count, theta, ts, what, scalar, o1, o2, os, &st))
    return st;
  for (i = 0; i < count; i++)
    if ((st = one(sc, &theta[i * ts], what, scalar, &o1[i * os], two ? &o2[i * os] : NULL)) !=
        SPHSTAB_OK)
      return st;
  return SPHSTAB_OK;
}

/* Each question's two batch forms: _n over scalar theta (1D), _kn over
 * theta[dim] (the prototypes are the header's): sphstab_rs_n, _kn,
 * sphstab_eigenvalues_n, _kn (two outputs), sphstab_growth_rate_n, _kn,
 * sphstab_growth_factor_n, _kn, sphstab_growth_semidiscrete_n, _kn,
 * sphstab_amplification_n, _kn (one). */
#define BATCH_ONE(q, what)                                                                         \
  int sphstab_##q##_n(const sphstab_scene *sc, size_t count, const double *theta,                  \
                      size_t theta_stride, double *out, size_t out_stride)                         \
  {                                                                                                \
    return batch(sc, count, theta, theta_stride, what, 1, out, NULL, out_stride);                  \
  }                                                                                                \
  int sphstab_##q##_kn(const sphstab_scene *sc, size_t count, const double *theta,                 \
                       size_t theta_stride, double *out, size_t out_stride)                        \
  {                                                                                                \
    return batch(sc, count, theta, theta_stride, what, 0, out, NULL, out_stride);                  \
  }
#define BATCH_TWO(q, what)                                                                         \
  int sphstab_##q##_n(const sphstab_scene *sc, size_t count, const double *theta,                  \
                      size_t theta_stride, double *o1, double *o2, size_t out_stride)              \
  {                                                                                                \
    return batch(sc, count, theta, theta_stride, what, 1, o1, o2, out_stride);                     \
  }                                                                                                \
  int sphstab_##q##_kn(const sphstab_scene *sc, size_t count, const double *theta,                 \
                       size_t theta_stride, double *o1, double *o2, size_t out_stride)             \
  {                                                                                                \
    return batch(sc, count, theta, theta_stride, what, 0, o1, o2, out_stride);                     \
  }
BATCH_TWO(rs, SPHSTAB__OUT_RS)
BATCH_TWO(eigenvalues, SPHSTAB__OUT_EIG)
BATCH_ONE(growth_rate, SPHSTAB__OUT_RATE)
BATCH_ONE(growth_factor, SPHSTAB__OUT_FACTOR)
BATCH_ONE(growth_semidiscrete, SPHSTAB__OUT_SEMI)
BATCH_ONE(amplification, SPHSTAB__OUT_AMP)

/*
 * One mode over many stress states: the sums of the mode once (every
 * term: the coefficients change with the state), then the source's own
 * loop over the states when it has one (the 1D shells: the material plans
 * into locals and the rates in vector lanes, shells_batch.c), else per state
 * the material layer of a shallow copy of the scene re-planned (the plan's
 * sphstab__material_plan and sphstab__material_store, as
 * sphstab_scene_set_material does; the copy shares the caller's geometry,
 * read only, and owns nothing), the mode from the sums and its rate: the
 * operations of sphstab_growth_rate_k after sphstab_scene_set_material.
 */
int sphstab_growth_rate_materials(const sphstab_scene *sc, const double *theta, size_t count,
                                  const double *rho0, const double *K, size_t stride, double *rate,
                                  size_t rate_stride)
{
  const sphstab__source *src;
  sphstab_scene tmp;
  sphstab__wsums u;
  size_t i;
  int a, st;
  /* A count or stride whose last element no address holds (a negative
   * count converted, as -1 from Fortran) is refused before any is read. */
  if (sc == NULL || theta == NULL || (count > 0 && (rho0 == NULL || rate == NULL)) ||
      !sphstab__count_ok(count, sizeof(double)) || !fits(count, stride, 1) ||
      !fits(count, rate_stride, 1))
    return SPHSTAB_EINVAL;
  for (a = 0; a < sc->p.dim; a++)
    if (!sphstab__finite(theta[a]))
      return SPHSTAB_EDOM;
  src = sphstab__source_of(sc);
  src->sums(sc, theta, 1, &u);
  if (src->materials != NULL &&
      src->materials(sc, &u, count, rho0, K, stride, rate, rate_stride, &st))
    return st;
  tmp = *sc;
  for (i = 0; i < count; i++) {
    double k = K != NULL ? K[i * stride] : sc->p.bulk_modulus, r0 = rho0[i * stride], g, qr, qK,
           qdt;
    sphstab__coefs co;
    sphstab__mode md;
    int ec;
    if (!sphstab__positive(r0) || !sphstab__positive(k))
      return SPHSTAB_EDOM;
    if ((st = sphstab__material_plan(sc, &sc->p, sc->eb, sc->q.mass, sc->q.h, sc->rho, r0, k, &ec,
                                     &qr, &qK, &qdt, &co)) != SPHSTAB_OK)
      return st;
    sphstab__material_store(&tmp, ec, qr, qK, qdt, &co);
    if (src->rate != NULL)
      st = src->rate(&tmp, &u, &g);
    else if ((st = src->mode(&tmp, &u, SPHSTAB__MODE_RATE, &md)) == SPHSTAB_OK)
      st = sphstab__mode_rate(tmp.it, &md, tmp.q.dt, &g);
    if (st != SPHSTAB_OK)
      return st;
    if (!sphstab__finite(g) ||
        sphstab__unscale_by(g, tmp.to_rate, SPHSTAB__E_RATE(&tmp), &g) != SPHSTAB_OK)
      return SPHSTAB_EDOM;
    rate[i * rate_stride] = g + 0.0;
  }
  return SPHSTAB_OK;
}
