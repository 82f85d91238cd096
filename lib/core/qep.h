/* qep.h: the largest eigenvalue of a small hyperbolic quadratic eigenproblem mu^2 I + mu B + C (B, C symmetric, C <= 0), by Laguerre's iteration on det Q(mu) from above. */
#ifndef SPHSTAB_QEP_H
#define SPHSTAB_QEP_H

#include "core/internal.h"

/* The largest eigenvalue mu of Q(mu) = mu^2 I + mu B + C, B and C d x d
 * (d <= 3, row-major, their symmetric parts read), C negative
 * semidefinite (the caller knows it: the problem is then hyperbolic, and
 * every eigenvalue real).  0 with *mu set; -1 where the iteration cannot
 * vouch for its answer (a non-finite entry, Q not positive definite at
 * the bound above every eigenvalue, no convergence, a root far below that
 * bound or crossed by more than round-off): the caller solves the
 * companion instead.  Accuracy: the root of the computed determinant's
 * sign change, within a few eps |Q| / (its slope) of the exact root, as
 * a backward-stable eigensolver's (core/qep.c). */
SPHSTAB_HIDDEN int sphstab__qep_hyperbolic_max(int d, const double *B, const double *C, double *mu);

#endif
