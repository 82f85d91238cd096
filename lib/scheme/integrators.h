/* integrators.h: the time integrators of one mode: orders, bases, matrices, roots, dt limits (not installed). */
#ifndef SPHSTAB_INTEGRATORS_H
#define SPHSTAB_INTEGRATORS_H

#include "core/internal.h"

/* The time integrators of one mode (integrators.c).  The order of the state
 * (the amplification matrix) for d dimensions, and the kind of basis entry
 * i: velocity, position, density (-i drho) or acceleration (KDK's a^{n-1}). */
enum {
  SPHSTAB__BASIS_VELOCITY,
  SPHSTAB__BASIS_POSITION,
  SPHSTAB__BASIS_DENSITY,
  SPHSTAB__BASIS_ACCELERATION
};
SPHSTAB_HIDDEN size_t sphstab__scheme_order(sphstab_integrator integ, size_t d, int continuity);
SPHSTAB_HIDDEN int sphstab__scheme_basis(sphstab_integrator integ, size_t d, int continuity,
                                         size_t i);
/* The amplification matrix (row-major, order *n) of the mode with
 * acceleration -R v + Kx x + Nw w (R, Kx d x d row-major; Nw, p d-vectors,
 * used with continuity), drift chi v and density rate p.v, at dt. */
SPHSTAB_HIDDEN void sphstab__scheme_matrix(sphstab_integrator integ, size_t d, int continuity,
                                           const double *R, const double *Kx, const double *Nw,
                                           const double *p, double chi, double dt, double *a,
                                           size_t *n);
/* The scalar scheme of a decoupled mode (r, s): its roots (2, 3 or 4,
 * returned; unsorted) and ln|lambda_max| / dt in *rate (NaN when the roots
 * cannot be formed); the largest stable dt (0 for s > 0, HUGE_VAL when
 * nothing limits it); an indicator that is negative exactly when the mode
 * is unstable at dt with s <= 0 (the leapfrog's s dt^2 - 2 r dt + 4). */
SPHSTAB_HIDDEN size_t sphstab__scheme_roots(sphstab_integrator integ, double r, double sv,
                                            double dt, double *re, double *im, double *rate);
SPHSTAB_HIDDEN double sphstab__scheme_dt_limit(sphstab_integrator integ, double r, double sv);
SPHSTAB_HIDDEN double sphstab__scheme_jury(sphstab_integrator integ, double r, double sv,
                                           double dt);
/* PEC for one root omega = wr + i wi of the semi-discrete system (any
 * matrices: PEC's blocks are polynomials in F): its two roots lambda,
 * their largest ln|lambda| (not divided by dt), omega's dt limit and the
 * indicator of sphstab__scheme_jury. */
SPHSTAB_HIDDEN void sphstab__pec_omega(double wr, double wi, double dt, double *re, double *im,
                                       double *lnmax, double *limit, double *jury);
/* The neutral roots continuity density adds (lambda = 1; PEC also 0). */
SPHSTAB_HIDDEN size_t sphstab__scheme_neutral(sphstab_integrator integ, int continuity, double *re,
                                              double *im);

#endif
