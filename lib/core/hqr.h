/* hqr.h: what hqr.c and hqr_vectors.c share: the Schur reduction's state (not installed). */
#ifndef SPHSTAB_CORE_HQR_H
#define SPHSTAB_CORE_HQR_H

#include <float.h>

#include "core/eig.h"

#define NMAX SPHSTAB__EIGVEC_MAX
#define EPS DBL_EPSILON

/* The reduction: H (column-major, order n), its transformation Q (NULL
 * for values only), |H|_1 of its Hessenberg part (the deflation test's
 * fallback scale), the block lo..hi the permutation leaves. */
typedef struct {
  int n, lo, hi;
  double *h, *q, norm;
} sphstab__schur;

#define H(i, j) S->h[(i) + (j)*S->n]
#define Q(i, j) S->q[(i) + (j)*S->n]

static inline void sphstab__swap(double *x, double *y)
{
  double t = *x;
  *x = *y;
  *y = t;
}

/* Step 5 (hqr_vectors.c): the eigenvectors of T (S's H after the QR, its Q
 * the reduction's), then V = P D Q X, normalised, into v (column-major). */
SPHSTAB_HIDDEN void sphstab__hqr_back(sphstab__schur *S, const double *wr, const double *wi,
                                      const double *d, const int *perm, double *v);

#endif
