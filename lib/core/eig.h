/* eig.h: small dense eigenproblems: the library's order of eigenvalues, symmetric 3 x 3 by Jacobi (the eigenvalues alone also from the characteristic cubic), general ones by our QR (hqr.c) and pencils by LAPACK (not installed). */
#ifndef SPHSTAB_EIG_H
#define SPHSTAB_EIG_H

#include "core/internal.h"

/* Eigenvalues in the library's order: decreasing modulus, then real part,
 * then imaginary part (insertion sort: n is at most SPHSTAB__MAX_ORDER). */
SPHSTAB_HIDDEN void sphstab__sort_eig(size_t n, double *re, double *im);

/* Eigenvalues (ascending) and eigenvectors (columns of Q) of the symmetric
 * n x n matrix a (row-major, n <= 3) by cyclic Jacobi rotations; Q NULL:
 * the eigenvalues alone (the same bits, a third less work). */
SPHSTAB_HIDDEN void sphstab__symeig(int n, const double *a, double *w, double *Q);
/* The eigenvalues of two symmetric n x n matrices (no vectors): each
 * sphstab__symeig(n, ., ., NULL)'s bits, the two solves interleaved (for
 * n = 2 and 3) so that their latencies overlap. */
SPHSTAB_HIDDEN void sphstab__symeig_pair(int n, const double *a, double *wa, const double *b,
                                         double *wb);

/* The eigenvalues (ascending) of the symmetric 3 x 3 matrix a (row-major,
 * its upper triangle read), without vectors, from the characteristic
 * cubic (eig.c): its extreme root by a fit and three steps on one slope,
 * the other two from the deflated matrix; no iteration to convergence,
 * three divisions and two square roots, against cyclic Jacobi's dozen or
 * so rotations of three and two.  Accuracy: within 2.5 eps |a|_F of the exact
 * eigenvalues, separated, close or equal, on 1.6M matrices against
 * long-double Jacobi (random, close pairs and triples, doubles, graded,
 * near 0, rank one plus random, scales 2^+-1000), where sphstab__symeig
 * reaches 93 eps |a|_F on close pairs; tests/test_small_eig.c holds it to
 * 16 eps |a|_F of LAPACK's dsyev.  A diagonal a gives its diagonal
 * exactly, sorted; non-finite entries or a = 0 give sphstab__symeig's. */
SPHSTAB_HIDDEN void sphstab__symvals3(const double *a, double *w);

/* Q^T X Q (mode 0) or Q X Q^T (mode 1) of n x n row-major matrices
 * (n <= 3): a matrix into or out of the basis of Q's columns; the sum over
 * k, l in that order. */
SPHSTAB_HIDDEN void sphstab__rotate(int n, const double *Q, const double *X, int mode, double *out);

/* y = A x for the n x n row-major A (y not x). */
static SPHSTAB__INLINE void sphstab__matvec(int n, const double *A, const double *x, double *y)
{
  int a, b;
  for (a = 0; a < n; a++) {
    y[a] = 0.0;
    for (b = 0; b < n; b++)
      y[a] += A[a * n + b] * x[b];
  }
}

/* Eigenvalues of the n x n matrix a read column-major (a row-major array
 * read so is its transpose, which has the same eigenvalues), n <=
 * SPHSTAB__EIGVEC_MAX, by
 * sphstab__hqr; a is overwritten.  SPHSTAB_EDOM when an entry is not
 * finite, ENOCONV when the QR iteration does not converge. */
SPHSTAB_HIDDEN int sphstab__geev(int n, double *a, double *wr, double *wi);

/* The largest order of the library's own QR (sphstab__hqr and what uses
 * it); the largest it is asked is 39, the pair crossings of KDK in 3D
 * (scheme/crossing.c).  The work arrays are on the stack: 40 x 40 is
 * 12.8 kB. */
#define SPHSTAB__EIGVEC_MAX 40

/* Eigenvalues and, when v is not NULL, right eigenvectors of the n x n
 * matrix a (column-major, overwritten; 1 <= n <= SPHSTAB__EIGVEC_MAX) by
 * balancing, Hessenberg reduction and Francis double-shift QR (hqr.c):
 * dgeev's conventions (below, sphstab__eigvec) and backward stability,
 * each vector of unit Euclidean norm, no allocation and no machine-constant
 * queries.  SPHSTAB_EDOM when an entry is not finite, ENOCONV past the
 * iteration cap, EINVAL for an order out of range. */
SPHSTAB_HIDDEN int sphstab__hqr(int n, double *a, double *wr, double *wi, double *v);

/* sphstab__hqr in two steps, for a caller that decides from the
 * eigenvalues whether it needs the vectors: the eigenvalues of a (as
 * sphstab__hqr's, the same bits with or without vectors) with the Schur
 * form and its transformation kept in w and a (a must outlive w's use),
 * then, if wanted, the vectors (as sphstab__hqr's with v) from them.  The
 * QR updates the whole Schur form either way, so the first step costs a
 * little more than sphstab__hqr without vectors, and the two together
 * the same as sphstab__hqr with them. */
typedef struct {
  int n, lo, hi, e, perm[SPHSTAB__EIGVEC_MAX];
  double norm, *h;
  double q[SPHSTAB__EIGVEC_MAX * SPHSTAB__EIGVEC_MAX], d[SPHSTAB__EIGVEC_MAX];
  double wr[SPHSTAB__EIGVEC_MAX], wi[SPHSTAB__EIGVEC_MAX]; /* scaled by 2^-e */
} sphstab__hqr_work;
SPHSTAB_HIDDEN int sphstab__hqr_schur(sphstab__hqr_work *w, int n, double *a, double *wr,
                                      double *wi);
SPHSTAB_HIDDEN void sphstab__hqr_vectors(sphstab__hqr_work *w, double *v);

/* Eigenvalues and right eigenvectors of the n x n pencil (a, b), or of the
 * matrix a when b is NULL (n <= SPHSTAB__EIGVEC_MAX, both column-major,
 * overwritten), by LAPACK's dggev with its workspace on the stack
 * (sphstab__hqr for a matrix):
 * eigenvalue j is (wr[j] + i wi[j]) / be[j] (be[j] = 1 for a matrix;
 * be[j] >= 0, 0 for an infinite one), its vector column j of v (n x n,
 * column-major) when wi[j] = 0, and v_j +- i v_{j+1} for the pair j, j + 1
 * when wi[j] > 0 (LAPACK's convention).  SPHSTAB_EDOM when an entry is not
 * finite, ENOCONV when dggev or the QR fails. */
SPHSTAB_HIDDEN int sphstab__eigvec(int n, double *a, double *b, double *wr, double *wi, double *be,
                                   double *v);
/* The same without the vectors. */
SPHSTAB_HIDDEN int sphstab__eigval(int n, double *a, double *b, double *wr, double *wi, double *be);

#endif
