/* epec.c: PySPH's EPEC (the explicit midpoint rule) as an integrator row: y' = (I + dt F + dt^2 F^2 / 2) y, every root, limit and indicator from the roots omega of the semi-discrete system. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "core/num.h"
#include "scheme/integrators.h"

/*
 * docs/theory.md, "The time integrators".  EPEC: yh = y + (dt/2) F y,
 * y' = y + dt F yh on the state y = (v, x[, w]) alone, so one step is
 * P(dt F) y with P(z) = 1 + z + z^2 / 2, and each root omega of the
 * semi-discrete system gives the one root lambda = P(z), z = dt omega.
 *
 * Stability per omega: with omega = -a + i b', a = r / 2 >= 0, |omega|^2 =
 * b, |P(z)|^2 - 1 = dt sqrt(b) g(Y) with Y = dt sqrt(b), kappa =
 * a / sqrt(b) and
 *
 *   g(Y) = Y^3 / 4 - kappa Y^2 + 2 kappa^2 Y - 2 kappa,
 *
 * so the root is stable iff g(Y) <= 0.  g' = 3 Y^2 / 4 - 2 kappa Y +
 * 2 kappa^2 > 0 (its discriminant is -2 kappa^2), so g has one positive
 * root Y*, and dt <= Y* / sqrt(b).  A real omega < 0 (kappa = 1, g =
 * (Y - 2)(Y^2 - 2 Y + 4) / 4) gives dt <= 2 / |omega|; an undamped
 * oscillation (kappa = 0) grows at every dt, |lambda|^2 = 1 + (omega
 * dt)^4 / 4.  Y* is found by Newton from Y0 = 4 kappa + 2 cbrt(kappa),
 * where g >= 0 (Y0^2 (Y0 / 4 - kappa) >= 2 kappa); g is convex right of
 * 4 kappa / 3 < Y* (g(4 kappa / 3) = 40 kappa^3 / 27 - 2 kappa < 0), so
 * the iterates decrease monotonically to Y*; stopped when a step no
 * longer decreases Y (full precision).  Accuracy of the root: mu =
 * lambda - 1 = z (1 + z / 2) has no cancellation, and for |mu| <= 1
 * ln|lambda| = log1p(q) / 2 with q = |lambda|^2 - 1 = dt sqrt(b) g(Y)
 * formed from omega (2 Re mu + |mu|^2 would cancel its z and z^2 / 2
 * terms: an undamped oscillation's q = Y^4 / 4 would be lost below Y ~
 * 1e-8): a few eps of the terms of g, so exact in sign for a = 0.
 */

typedef double complex cplx;

/* g(Y) of the header comment. */
static double epec_g(double kappa, double y)
{
  return ((0.25 * y - kappa) * y + 2.0 * kappa * kappa) * y - 2.0 * kappa;
}

/* g and its derivative. */
static void epec_gdg(double kappa, double y, double *f, double *df)
{
  *f = epec_g(kappa, y);
  *df = (0.75 * y - 2.0 * kappa) * y + 2.0 * kappa * kappa;
}

/* The positive root Y* of g (0 < kappa <= 1), from Y0 = 4 kappa +
 * 2 cbrt(kappa) (header comment). */
static double epec_root(double kappa)
{
  return sphstab__newton_down(epec_gdg, kappa, 4.0 * kappa + 2.0 * cbrt(kappa));
}

/* EPEC's dt limit of one semi-discrete root omega. */
static double epec_limit(cplx w)
{
  double b;
  if (cimag(w) == 0.0) {
    if (creal(w) > 0.0)
      return 0.0;
    return creal(w) < 0.0 ? 2.0 / fabs(creal(w)) : HUGE_VAL;
  }
  if (!(creal(w) < 0.0))
    return 0.0; /* an undamped (or growing) oscillation */
  b = cabs(w);
  return epec_root(-creal(w) / b) / b;
}

/* The row's omega: the root lambda = P(dt omega), its ln|lambda| (in
 * *lnmax, and in ln[0] when ln is not NULL), omega's dt limit and its Jury indicator (-g(dt |omega|), negative beyond the
 * limit; for a real omega 2 + dt omega, and -1 for omega > 0); each
 * output may be NULL. */
static void omega(double wr, double wi, double dt, double *re, double *im, double *lnmax,
                  double *ln, double *limit, double *jury)
{
  cplx w = wr + wi * (cplx)I, z = dt * w, mu = z * (1.0 + 0.5 * z), l = 1.0 + mu;
  if (lnmax != NULL) {
    re[0] = creal(l);
    im[0] = cimag(l);
    /* |lambda|^2 - 1 = dt (-2a + 2 a^2 dt - a b dt^2 + b^2 dt^3 / 4), a =
     * -Re omega, b = |omega|^2: the z and z^2 / 2 terms of mu cancel in
     * 2 Re mu + |mu|^2 (an undamped oscillation: -Y^2 + Y^2 + Y^4 / 4), so
     * it is formed from omega. */
    double a = -wr, b = wr * wr + wi * wi;
    double q = dt * (-2.0 * a + dt * (2.0 * a * a + dt * b * (0.25 * b * dt - a)));
    if (cabs(mu) <= 1.0)
      *lnmax = 0.5 * log1p(q);
    else if (cabs(z) <= 0x1p500)
      *lnmax = log(cabs(l));
    else /* lambda = z^2 (1/2 + (1 + 1/z) / z) overflows from |z| ~ 1e154; its log does not */
      *lnmax = 2.0 * log(cabs(z)) + log(cabs(0.5 + (1.0 + 1.0 / z) / z));
    if (ln != NULL)
      ln[0] = *lnmax;
  }
  if (limit != NULL)
    *limit = epec_limit(w);
  if (jury != NULL) {
    if (wi == 0.0) {
      *jury = wr > 0.0 ? -1.0 : 2.0 + dt * wr;
    } else {
      double b = cabs(w);
      *jury = -epec_g(-wr / b, dt * b);
    }
  }
}

/* I + dt F + (dt^2 / 2) F^2 on y^n. */
static void matrix(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                   double *a)
{
  size_t ny, i, j;
  double F[SPHSTAB__MAX_NY * SPHSTAB__MAX_NY], F2[SPHSTAB__MAX_NY * SPHSTAB__MAX_NY];
  (void)it;
  sphstab__mode_F2(md, F, F2, &ny);
  for (i = 0; i < ny; i++)
    for (j = 0; j < ny; j++)
      a[i * ny + j] = (i == j ? 1.0 : 0.0) + dt * F[i * ny + j] + 0.5 * dt * dt * F2[i * ny + j];
}

/* The row: one copy of y, every member from omega; continuity's neutral
 * root is lambda = P(0) = 1. */
/* clang-format off */
const sphstab__integrator_type sphstab__epec = {
    .name = "epec", .copies = 1, .accel = 0, .nneutral = 1, .neutral = {1.0}, .matrix = matrix,
    .npair = 2, .roots = sphstab__fpoly_roots, .rate = sphstab__roots_rate,
    .dt_limit = sphstab__fpoly_limit, .jury = sphstab__fpoly_jury,
    .general_roots = sphstab__fpoly_general_roots, .general_limit = sphstab__fpoly_general_limit,
    .general_jury = sphstab__fpoly_general_jury, .omega = omega};
/* clang-format on */
