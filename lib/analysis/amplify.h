/* amplify.h: the 1D amplification: the rate of a mode and the matrix in the caller's units (not installed). */
#ifndef SPHSTAB_AMPLIFY_H
#define SPHSTAB_AMPLIFY_H

#include "core/internal.h"

/* ln|lambda_max| / dt of the scheme at (r, s), including the neutral root of
 * continuity density. */
SPHSTAB_HIDDEN double sphstab__rate(const sphstab_scene *s, double r, double sv);

/* An amplification matrix of order n in scene units, m, in the caller's
 * units in a: entry (i, j) carries 2^(e_i - e_j) with e the unit exponents
 * of the basis (dv: length/time, dx: length, -i drho: density).
 * SPHSTAB_EDOM if an entry is not finite or not representable. */
SPHSTAB_HIDDEN int sphstab__to_user(const sphstab_scene *s, const double *m, size_t n, double *a);

#endif
