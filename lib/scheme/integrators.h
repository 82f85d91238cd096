/* integrators.h: the time integrators as a table: the state of a mode, its amplification matrix, roots, rates, dt limits and Jury indicators (not installed). */
#ifndef SPHSTAB_INTEGRATORS_H
#define SPHSTAB_INTEGRATORS_H

#include "core/internal.h"

/*
 * One row per sphstab_integrator value, each defined in the file of its
 * method (leapfrog.c, kdk.c, pec.c) and listed in integrators.c, read by the
 * analysis of a mode in every dimension (and by the integrator's step,
 * lib/scheme/step.h, which joins the row at the merge).  A mode is the
 * semi-discrete system of sphstab__mode (core/internal.h):
 *
 *   dv/dt = -R v + Kx x + N w,   dx/dt = chi v,   dw/dt = p.v,
 *
 * (w = -i drho with continuity density, absent otherwise; Kx = K with
 * continuity, Ms otherwise), whose eigenvalues reduce to those of the pair
 * (R, M), M = chi Kx + N p^T, plus neutral roots for the part of (x, w)
 * that M does not see (integrators.c has the derivation).  Two paths:
 *
 *   - commuting (md->commuting: M and R diagonalise together, always in
 *     1D): the scalar scheme of each modal pair (r_i, s_i = m_i), in
 *     closed form (roots, rate, dt limit, Jury indicator: the row's pair
 *     members);
 *   - general (M and R do not commute, or M is not symmetric): the row's
 *     general members on the d x d matrices Mc, Rc (core/eig.h's solvers).
 *
 * Adding an integrator is one row (a file with its members, and its entry
 * in integrators.c): its state (copies, accel, the neutral roots), its
 * matrix, its pair members and its general members.  An
 * integrator whose amplification matrix is a polynomial in dt F (PEC) has
 * every root from the roots omega of the semi-discrete system: it fills
 * `omega` and takes general.c's polynomial members for the rest (EPEC,
 * epec.c, adds only its omega and its matrix).
 */
typedef struct sphstab__integrator_type sphstab__integrator_type;
struct sphstab__integrator_type {
  const char *name;
  /* The state, as data: `copies` copies of y = (v, x[, w]) (PEC: y^n and
   * y^{n-1/2}), then `accel` copies of the acceleration (KDK: a^{n-1});
   * the order is copies (2 d + c) + accel d. */
  size_t copies, accel;
  /* The roots each component of y beyond (v, x) adds (continuity's w, a
   * solid's Sigma: lambda = 1; PEC also 0). */
  size_t nneutral;
  double neutral[2];
  /* The amplification matrix of the mode md at dt, row-major, of the
   * order above. */
  void (*matrix)(const sphstab__integrator_type *it, const sphstab__mode *md, double dt, double *a);
  /* A decoupled pair (r, s): its npair roots (unsorted),
   * ln|lambda_max| / dt in *rate (NaN when the roots cannot be formed) and,
   * when ln is not NULL, ln|lambda| / dt of each root, as accurate as the
   * rate; the rate alone (the same bits); the largest stable dt (0 for
   * s > 0, HUGE_VAL when nothing limits it); an indicator that is negative
   * exactly when the pair is unstable at dt with s <= 0. */
  size_t npair;
  size_t (*roots)(const sphstab__integrator_type *it, double r, double s, double dt, double *re,
                  double *im, double *rate, double *ln);
  double (*rate)(const sphstab__integrator_type *it, double r, double s, double dt);
  double (*dt_limit)(const sphstab__integrator_type *it, double r, double s);
  double (*jury)(const sphstab__integrator_type *it, double r, double s, double dt);
  /* The general path of a mode: its npair d roots (unsorted) and the
   * largest ln|lambda| / dt; the largest stable dt; the Jury indicator.
   * SPHSTAB_OK or ENOCONV (the eigensolver); the indicator is -HUGE_VAL when it
   * cannot be formed. */
  int (*general_roots)(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                       double *re, double *im, double *rate);
  int (*general_limit)(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                       double *limit);
  double (*general_jury)(const sphstab__integrator_type *it, const sphstab__mode *md, double dt);
  /* Data of the members: leapfrog and KDK cross lambda = -1 where
   * 4 I - cross dt R + dt^2 M is singular (cross 2 and 4); PEC's roots
   * for one semi-discrete root omega = wr + i wi (its two lambda, their
   * largest ln|lambda| and each, not divided by dt, omega's dt limit and
   * Jury indicator). */
  double cross;
  /* 1 if every root of a symmetric viscous mode (M <= 0, R >= 0) is in
   * the unit disc below general_limit's dt (leapfrog and KDK: the discrete
   * energy; analysis/modes.c takes such a mode's rate 0 from a unit root
   * without its roots). */
  int disc_below_limit;
  void (*omega)(double wr, double wi, double dt, double *re, double *im, double *lnmax, double *ln,
                double *limit, double *jury);
  /* [the step of lib/scheme/step.h joins the row here] */
};

/* The row of ig, or NULL for a value out of range. */
SPHSTAB_HIDDEN const sphstab__integrator_type *sphstab__integrator_get(sphstab_integrator ig);

/* The order of the state for d dimensions (ns: the elastic solid's stress
 * components, 0 for a fluid), and the kind of basis entry i (from the
 * row's copies and accel; general.c). */
enum {
  SPHSTAB__BASIS_VELOCITY,
  SPHSTAB__BASIS_POSITION,
  SPHSTAB__BASIS_DENSITY,
  SPHSTAB__BASIS_STRESS,
  SPHSTAB__BASIS_ACCELERATION
};
SPHSTAB_HIDDEN size_t sphstab__scheme_order(const sphstab__integrator_type *it, size_t d,
                                            int continuity, size_t ns);
SPHSTAB_HIDDEN int sphstab__scheme_basis(const sphstab__integrator_type *it, size_t d,
                                         int continuity, size_t ns, size_t i);

/* Of a mode, in every dimension (scene units, dt the scene's): the
 * amplification matrix (*n its order); ln|lambda_max| / dt with the
 * neutral root of continuity; the semi-discrete rate (it does not depend
 * on the integrator); the largest stable dt (HUGE_VAL: no limit; 0: a
 * modal value m_i > 0); the Jury indicator; the eigenvalues, sorted
 * (core/eig.h), neutral roots included (*n = order).  The rate functions
 * return SPHSTAB_OK or ENOCONV. */
SPHSTAB_HIDDEN void sphstab__mode_matrix(const sphstab__integrator_type *it,
                                         const sphstab__mode *md, double dt, double *a, size_t *n);
SPHSTAB_HIDDEN int sphstab__mode_general_rate(const sphstab__integrator_type *it,
                                              const sphstab__mode *md, double dt, double *rate);
static inline int sphstab__mode_rate(const sphstab__integrator_type *it, const sphstab__mode *md,
                                     double dt, double *rate)
{
  double best, g;
  int i;
  if (!md->commuting)
    return sphstab__mode_general_rate(it, md, dt, rate);
  /* Inline: the rate of a commuting mode is the per-mode hot path. */
  best = it->rate(it, md->r[0], md->m[0], dt);
  for (i = 1; i < md->d; i++)
    if ((g = it->rate(it, md->r[i], md->m[i], dt)) > best || g != g)
      best = g;
  if (best != best)
    return SPHSTAB_ENOCONV;
  if ((md->continuity || md->ns > 0) && best < 0.0)
    best = 0.0; /* the neutral root */
  *rate = best;
  return SPHSTAB_OK;
}
SPHSTAB_HIDDEN int sphstab__mode_semi(const sphstab__mode *md, double *rate);
SPHSTAB_HIDDEN int sphstab__mode_dtlimit(const sphstab__integrator_type *it,
                                         const sphstab__mode *md, double dt, double *limit);
SPHSTAB_HIDDEN double sphstab__mode_jury(const sphstab__integrator_type *it,
                                         const sphstab__mode *md, double dt);
SPHSTAB_HIDDEN int sphstab__mode_eigenvalues(const sphstab__integrator_type *it,
                                             const sphstab__mode *md, double dt, double *re,
                                             double *im, size_t *n);

/* A pair's rate from its roots (general.c): the rate member of a row that
 * has no faster way to it. */
SPHSTAB_HIDDEN double sphstab__roots_rate(const sphstab__integrator_type *it, double r, double s,
                                          double dt);

/* The mode's system matrix F = [[-R, Kx, N, Ns], [chi I, 0, 0, 0],
 * [p^T, 0, 0, 0], [P, 0, 0, 0]] (general.c), of order *ny = 2 d (+ 1 with
 * continuity, + ns for a solid; at most SPHSTAB__MAX_NY): dy/dt = F y. */
SPHSTAB_HIDDEN void sphstab__mode_F(const sphstab__mode *md, double *F, size_t *ny);

/* The general path of the leapfrog (deg 2, lead 1, hr 1) and KDK (deg 3,
 * lead dt, hr 3/2) in the nu form, lambda = 1 + dt nu: the deg d roots of
 * P(nu) = lead nu^deg I + sum_k P_k nu^k (P_0 .. P_(deg-1) d x d
 * row-major) by the eigensolvers of core/eig.h, each near the unit
 * circle refined to the row's root of its eigenvector's pair, into re, im
 * (lambda), and the largest
 * ln|lambda| / dt in *rate; where dt^2 |Mc| or dt |Rc| is beyond 2^900
 * (P would overflow) the d largest roots, those of dt^2 Mc - hr dt Rc to
 * relative 2^-900, the others 0.  SPHSTAB_OK, EDOM or ENOCONV. */
SPHSTAB_HIDDEN int sphstab__general_nu(const sphstab__integrator_type *it, const sphstab__mode *md,
                                       double dt, double hr, int deg, const double *P, double lead,
                                       double *re, double *im, double *rate);
/* The semi-discrete roots omega of the mode (the roots of omega^2 +
 * omega Rc - Mc, each refined by its pair). */
SPHSTAB_HIDDEN int sphstab__semi_omegas(const sphstab__mode *md, double *wr, double *wi);
/* For each of those 2 d roots (wr, wi as sphstab__semi_omegas gives them)
 * a bound err of its distance from the root of the mode's exact matrices:
 * M's round-off bound tol and the solver's backward error, through the
 * root's condition (scheme/semierr.c). */
SPHSTAB_HIDDEN void sphstab__semi_errors(const sphstab__mode *md, const double *wr,
                                         const double *wi, double *err);
/* The dt limit of leapfrog and KDK on the general path: the crossing of
 * -1 (the row's cross) and, where Mc is not symmetric, the smallest dt at
 * which a pair of roots meets on the unit circle (crossing.c); the Jury
 * indicator, the smallest eigenvalue of 4 I - cross dt Rc + dt^2 Mc (Mc
 * symmetric) or 4 (1 - dt / limit) (not), negative exactly beyond the
 * limit. */
SPHSTAB_HIDDEN int sphstab__cross_limit(const sphstab__integrator_type *it, const sphstab__mode *md,
                                        double dt, double *limit);
SPHSTAB_HIDDEN double sphstab__cross_jury(const sphstab__integrator_type *it,
                                          const sphstab__mode *md, double dt);
/* The members of a row on that crossing (leapfrog, KDK): its dt limit,
 * its Jury indicator, and every root of a symmetric viscous mode in the
 * unit disc below that limit (the discrete energy: docs/theory.md, "The
 * dt limit on the general path"). */
#define SPHSTAB__CROSSING_ROW(c)                                                                   \
  .general_limit = sphstab__cross_limit, .general_jury = sphstab__cross_jury, .cross = (c),        \
  .disc_below_limit = 1
/* The Jury indicator of a mode whose dt limit is lim: 4 (1 - dt / lim),
 * 4 at dt = 0 as the symmetric indicator, negative exactly beyond lim
 * (-HUGE_VAL for lim 0: unstable at every dt; cross_jury's where Mc is
 * not symmetric; the search's visit forms it from the limit it has). */
static inline double sphstab__limit_jury(double dt, double lim)
{
  if (!(lim > 0.0))
    return -HUGE_VAL;
  return lim < HUGE_VAL ? 4.0 * (1.0 - dt / lim) : 4.0;
}
/* The smallest dt > 0 at which two roots of the amplification matrix of
 * leapfrog or KDK (the row's accel) have lambda_i lambda_j = 1 (HUGE_VAL:
 * none; crossing.c): SPHSTAB_OK, EDOM or ENOCONV. */
SPHSTAB_HIDDEN int sphstab__pair_limit(const sphstab__integrator_type *it, const sphstab__mode *md,
                                       double *limit);

/* The members of a row whose matrix is a polynomial in dt F (general.c;
 * PEC and EPEC): from the roots omega of the semi-discrete system and the
 * row's omega, npair / 2 roots per omega. */
SPHSTAB_HIDDEN size_t sphstab__fpoly_roots(const sphstab__integrator_type *it, double r, double sv,
                                           double dt, double *re, double *im, double *rate,
                                           double *ln);
SPHSTAB_HIDDEN double sphstab__fpoly_limit(const sphstab__integrator_type *it, double r, double sv);
SPHSTAB_HIDDEN double sphstab__fpoly_jury(const sphstab__integrator_type *it, double r, double sv,
                                          double dt);
SPHSTAB_HIDDEN int sphstab__fpoly_general_roots(const sphstab__integrator_type *it,
                                                const sphstab__mode *md, double dt, double *re,
                                                double *im, double *rate);
SPHSTAB_HIDDEN int sphstab__fpoly_general_limit(const sphstab__integrator_type *it,
                                                const sphstab__mode *md, double dt, double *limit);
SPHSTAB_HIDDEN double sphstab__fpoly_general_jury(const sphstab__integrator_type *it,
                                                  const sphstab__mode *md, double dt);
/* The root of an increasing function f(kappa, .) that is convex right of
 * it, by Newton from y right of the root (f(y) > 0): the iterates
 * decrease monotonically; stopped when a step no longer decreases y (full
 * precision) or f, f' stop being positive (general.c; PEC's and EPEC's dt
 * limits). */
SPHSTAB_HIDDEN double sphstab__newton_down(void (*fdf)(double kappa, double y, double *f,
                                                       double *df),
                                           double kappa, double y);
/* F and F^2 of a mode (general.c), each of order *ny: the polynomial
 * rows' matrices. */
SPHSTAB_HIDDEN void sphstab__mode_F2(const sphstab__mode *md, double *F, double *F2, size_t *ny);

/* The leapfrog and KDK matrix (leapfrog.c): the kicks and drifts of the
 * state (the row's accel says whether it carries KDK's a^{n-1}). */
SPHSTAB_HIDDEN void sphstab__kick_drift_matrix(const sphstab__integrator_type *it,
                                               const sphstab__mode *md, double dt, double *a);

/* The rows, one file each (leapfrog.c, kdk.c, pec.c, epec.c). */
SPHSTAB_HIDDEN extern const sphstab__integrator_type sphstab__leapfrog, sphstab__kdk, sphstab__pec,
    sphstab__epec;

#endif
