/* nd.h: the generic path of the analysis, for every dimension: neighbour table, lattice sums, modes, zone search (not installed). */
#ifndef SPHSTAB_ND_H
#define SPHSTAB_ND_H

#include "core/internal.h"
#include "scheme/integrators.h"

/*
 * The generic path serves every scene of dim 2 and 3 (and a 1D scene when
 * asked, so that tests can hold it against the 1D fast path).  Data flow:
 *
 *   plan/table.c  the neighbour table: half of the lattice vectors x_j within
 *                 the support (one of each pair +-x_j) with W, W', W'', the
 *                 gradient G_j, the Hessian H_j and the viscous factor V_j;
 *                 the uniform density, the long-wave tensors and the
 *                 half-reciprocal points of the criterion;
 *   zone.c        the zone grid with its lattice sums, on first use;
 *   nd_linear.c   the lattice sums t(k), T(k), V(k) at a wave vector, and
 *                 from them S = M and R of a mode (with the eigen-decomposition
 *                 of M and the test of whether R commutes with it);
 *   scheme/       from a mode: the amplification matrix, its eigenvalues, the
 *                 growth rates, the dt limit and the Jury indicator;
 *   nd_zone.c     the searches over the Brillouin zone (verdict, dt_max, the
 *                 fastest mode) and the criterion.
 *
 * Everything is in the scene's units (scene.c) with theta = k dx; packed
 * symmetric 3x3 matrices store xx, xy, xz, yy, yz, zz (fewer dimensions use
 * the leading entries of the same layout).
 */

/* The zone grid of s, planned on the first call (thread-safe); its status. */
SPHSTAB_HIDDEN int sphstab__nd_zone(const sphstab_scene *s);

/* Lattice sums at theta (d components), with the remedy sums in *x when
 * the scene plans a remedy (x may be NULL otherwise). */
SPHSTAB_HIDDEN void sphstab__ksums_eval(const sphstab_scene *s, const double *theta,
                                        sphstab__ksums *out, sphstab__kxsums *x);
/* The mode of sums u (and x: the remedy sums, ignored without a remedy);
 * SPHSTAB_EDOM if M or R is not finite. */
SPHSTAB_HIDDEN int sphstab__mode_at(const sphstab_scene *s, const sphstab__ksums *u,
                                    const sphstab__kxsums *x, sphstab__mode *md);
/* The same at theta. */
SPHSTAB_HIDDEN int sphstab__mode_theta(const sphstab_scene *s, const double *theta,
                                       sphstab__mode *md);

/* The largest stable dt of a mode (scene units): the integrator's
 * (scheme/integrators.h), and 0 for a flutter on the general path (an
 * eigenvalue pair of M off the real axis that grows: sphstab__mode_lmax
 * above the round-off bound). */
SPHSTAB_HIDDEN int sphstab__mode_limit(const sphstab_scene *s, const sphstab__mode *md, double *dt);

/* The searches and the criterion of the generic path. */
typedef struct {
  sphstab_verdict verdict;
  double dt_max;     /* scene units; HUGE_VAL: no limit */
  double theta[3];   /* fastest mode */
  double rate;       /* its rate (scene units) */
} sphstab__zone_result;
SPHSTAB_HIDDEN int sphstab__zone_search(const sphstab_scene *s, sphstab__zone_result *res);
/* The criterion (scene units) and the round-off bound of its value (NULL:
 * not wanted). */
SPHSTAB_HIDDEN int sphstab__nd_criterion(const sphstab_scene *s, double *value, double *bound);
/* The largest eigenvalue of the mode's M as the verdict reads it: M's
 * largest real eigenvalue; on the general path (M not symmetric) an
 * eigenvalue pair off the real axis (beyond the round-off bound) is an
 * oscillation that grows without viscosity, and counts as |Im mu| > 0
 * without viscosity, and as the square of the mode's semi-discrete rate
 * with it when that rate is positive (the flutter of per-particle
 * artificial stress, docs/theory.md). */
SPHSTAB_HIDDEN double sphstab__mode_lmax(const sphstab_scene *s, const sphstab__mode *md);
/* The verdict of the one mode theta by the round-off rule, and its dt limit
 * (scene units). */
SPHSTAB_HIDDEN int sphstab__mode_verdict(const sphstab_scene *s, const double *theta,
                                         sphstab_verdict *v, double *dt);

#endif
