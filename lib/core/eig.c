/* eig.c: small dense eigenproblems: eigenvalue order, the symmetric Jacobi solver, and the general matrix (hqr.c) and pencil (dggev) calls (eig.h). */
#include <float.h>
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "core/eig.h"
#include "core/num.h"

void sphstab__sort_eig(size_t n, double *re, double *im)
{
  size_t i, j;
  for (i = 1; i < n; i++)
    for (j = i; j > 0; j--) {
      double a = hypot(re[j], im[j]), b = hypot(re[j - 1], im[j - 1]), t;
      if (!(a > b || (a == b && (re[j] > re[j - 1] || (re[j] == re[j - 1] && im[j] > im[j - 1])))))
        break;
      t = re[j];
      re[j] = re[j - 1];
      re[j - 1] = t;
      t = im[j];
      im[j] = im[j - 1];
      im[j - 1] = t;
    }
}

/* Cyclic Jacobi on the n x n a (scaled, row-major), accumulating the
 * rotations in Q unless Q is NULL: each rotation zeroes a_pq; convergence
 * is quadratic and the result orthogonal to a few eps (Golub & Van Loan,
 * section 8.5).  Inlined with n and whether Q is NULL constant for n = 2
 * and 3, the loops the compiler unrolls; the operations on a, and so the
 * eigenvalues' bits, are the same for any n and with or without Q. */
/* One rotation of the cyclic Jacobi (below) in the plane (p, q): zero
 * a_pq, accumulating the rotation in Q unless Q is NULL. */
static SPHSTAB__INLINE void jacobi_rotate(int n, double *a, double *Q, int p, int q)
{
  double apq = a[p * n + q], th, t, c, sn;
  int k;
  if (apq == 0.0)
    return;
  th = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
  t = (th >= 0.0 ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1.0));
  if (!(fabs(th) < 1e150))
    t = 0.5 / th; /* th^2 would overflow: t = 1 / (2 th) */
  c = 1.0 / sqrt(t * t + 1.0);
  sn = t * c;
  /* The columns p, q, then the rows p, q, then Q's columns, each k in
   * turn (written out for n = 2 and 3: the compiler does not unroll
   * them). */
#define JACOBI_COL(k)                                                                              \
  do {                                                                                             \
    double akp = a[(k)*n + p], akq = a[(k)*n + q];                                                 \
    a[(k)*n + p] = c * akp - sn * akq;                                                             \
    a[(k)*n + q] = sn * akp + c * akq;                                                             \
  } while (0)
#define JACOBI_ROW(k)                                                                              \
  do {                                                                                             \
    double apk = a[p * n + (k)], aqk = a[q * n + (k)];                                             \
    a[p * n + (k)] = c * apk - sn * aqk;                                                           \
    a[q * n + (k)] = sn * apk + c * aqk;                                                           \
  } while (0)
  if (n == 3) {
    JACOBI_COL(0);
    JACOBI_COL(1);
    JACOBI_COL(2);
    JACOBI_ROW(0);
    JACOBI_ROW(1);
    JACOBI_ROW(2);
  } else if (n == 2) {
    JACOBI_COL(0);
    JACOBI_COL(1);
    JACOBI_ROW(0);
    JACOBI_ROW(1);
  } else {
    for (k = 0; k < n; k++)
      JACOBI_COL(k);
    for (k = 0; k < n; k++)
      JACOBI_ROW(k);
  }
#undef JACOBI_COL
#undef JACOBI_ROW
  for (k = 0; k < n && Q != NULL; k++) {
    double qkp = Q[k * n + p], qkq = Q[k * n + q];
    Q[k * n + p] = c * qkp - sn * qkq;
    Q[k * n + q] = sn * qkp + c * qkq;
  }
}

/* Cyclic Jacobi on the n x n a (scaled, row-major), accumulating the
 * rotations in Q unless Q is NULL: each rotation zeroes a_pq; convergence
 * is quadratic and the result orthogonal to a few eps (Golub & Van Loan,
 * section 8.5).  Inlined with n and whether Q is NULL constant for n = 2
 * and 3, the sweep's rotations written out for them (constant planes: the
 * compiler unrolls each rotation's loops); the operations on a, and so
 * the eigenvalues' bits, are the same for any n and with or without Q. */
static SPHSTAB__INLINE void jacobi(int n, double *a, double *Q)
{
  int p, q, sweep;
  for (sweep = 0; sweep < 64; sweep++) {
    double off = 0.0, diag = 0.0;
    for (p = 0; p < n; p++) {
      diag += a[p * n + p] * a[p * n + p];
      for (q = p + 1; q < n; q++)
        off += a[p * n + q] * a[p * n + q];
    }
    if (off == 0.0 || off <= DBL_EPSILON * DBL_EPSILON * 1e-4 * diag)
      break;
    if (n == 3) {
      jacobi_rotate(3, a, Q, 0, 1);
      jacobi_rotate(3, a, Q, 0, 2);
      jacobi_rotate(3, a, Q, 1, 2);
    } else if (n == 2) {
      jacobi_rotate(2, a, Q, 0, 1);
    } else {
      for (p = 0; p < n; p++)
        for (q = p + 1; q < n; q++)
          jacobi_rotate(n, a, Q, p, q);
    }
  }
}

/* The convergence test of a sweep: 1 when a's off-diagonal part is 0 or
 * negligible. */
static SPHSTAB__INLINE int jacobi_done(int n, const double *a)
{
  double off = 0.0, diag = 0.0;
  int p, q;
  for (p = 0; p < n; p++) {
    diag += a[p * n + p] * a[p * n + p];
    for (q = p + 1; q < n; q++)
      off += a[p * n + q] * a[p * n + q];
  }
  return off == 0.0 || off <= DBL_EPSILON * DBL_EPSILON * 1e-4 * diag;
}

/* jacobi (above) on two matrices at once, without vectors, for n = 2 or
 * 3: each sweep's test and rotations of a and of b in turn, the two
 * dependency chains side by side (a rotation waits on divisions and square
 * roots: the processor overlaps the other matrix's).  Each matrix gets
 * exactly its own jacobi's operations (the same tests, the same sweeps, at
 * most 64), so the same bits. */
static SPHSTAB__INLINE void jacobi_pair(int n, double *a, double *b)
{
  int sweep, on_a = 1, on_b = 1;
  for (sweep = 0; sweep < 64 && (on_a || on_b); sweep++) {
    if (on_a && jacobi_done(n, a))
      on_a = 0;
    if (on_b && jacobi_done(n, b))
      on_b = 0;
    if (n == 3) {
      if (on_a)
        jacobi_rotate(3, a, NULL, 0, 1);
      if (on_b)
        jacobi_rotate(3, b, NULL, 0, 1);
      if (on_a)
        jacobi_rotate(3, a, NULL, 0, 2);
      if (on_b)
        jacobi_rotate(3, b, NULL, 0, 2);
      if (on_a)
        jacobi_rotate(3, a, NULL, 1, 2);
      if (on_b)
        jacobi_rotate(3, b, NULL, 1, 2);
    } else {
      if (on_a)
        jacobi_rotate(2, a, NULL, 0, 1);
      if (on_b)
        jacobi_rotate(2, b, NULL, 0, 1);
    }
  }
}

/* symeig's scaling of a0 into a, by 2^-e. */
static void symeig_scale(int n, const double *a0, double *a, int *e)
{
  double top = 0.0;
  int i;
  *e = 0;
  /* cppcheck-suppress uninitvar ; every caller fills n x n entries in a loop cppcheck does not follow */
  memcpy(a, a0, (size_t)(n * n) * sizeof *a);
  /* Scaled by a power of two near the largest entry (exact), so that the
   * sums of squares of the convergence test neither overflow nor
   * underflow (entries beyond 1e154 stopped it before any rotation);
   * num.h's inline ldexp, a product where the power is a normal number. */
  for (i = 0; i < n * n; i++)
    top = sphstab__absmax(top, a[i]);
  if (top > 0.0 && sphstab__finite(top))
    *e = sphstab__ilogb(top);
  for (i = 0; i < n * n; i++)
    a[i] = sphstab__ldexp(a[i], -*e);
}

/* symeig's eigenvalues from the diagonal of the rotated a, scaled back
 * by 2^e, in ascending order, the eigenvectors along. */
static void symeig_out(int n, const double *a, int e, double *w, double *Q)
{
  int i, j;
  for (i = 0; i < n; i++)
    w[i] = sphstab__ldexp(a[i * n + i], e);
  for (i = 1; i < n; i++)
    for (j = i; j > 0 && w[j] < w[j - 1]; j--) {
      double tw = w[j];
      int k;
      w[j] = w[j - 1];
      w[j - 1] = tw;
      for (k = 0; k < n && Q != NULL; k++) {
        double tq = Q[k * n + j];
        Q[k * n + j] = Q[k * n + j - 1];
        Q[k * n + j - 1] = tq;
      }
    }
}

void sphstab__symeig(int n, const double *a0, double *w, double *Q)
{
  double a[9];
  int i, e;
  symeig_scale(n, a0, a, &e);
  for (i = 0; i < n * n && Q != NULL; i++)
    Q[i] = i % (n + 1) == 0 ? 1.0 : 0.0;
  if (n == 3 && Q != NULL)
    jacobi(3, a, Q);
  else if (n == 3)
    jacobi(3, a, NULL);
  else if (n == 2)
    jacobi(2, a, Q);
  else
    jacobi(n, a, Q);
  symeig_out(n, a, e, w, Q);
}

void sphstab__symeig_pair(int n, const double *a0, double *wa, const double *b0, double *wb)
{
  double a[9], b[9];
  int ea, eb;
  if (n != 2 && n != 3) {
    sphstab__symeig(n, a0, wa, NULL);
    sphstab__symeig(n, b0, wb, NULL);
    return;
  }
  symeig_scale(n, a0, a, &ea);
  symeig_scale(n, b0, b, &eb);
  if (n == 3)
    jacobi_pair(3, a, b);
  else
    jacobi_pair(2, a, b);
  symeig_out(n, a, ea, wa, NULL);
  symeig_out(n, b, eb, wb, NULL);
}

int sphstab__geev(int n, double *a, double *wr, double *wi)
{
  return sphstab__hqr(n, a, wr, wi, NULL);
}

/* sphstab__rotate's loops, inlined with n and mode constant for the
 * orders 2 and 3 (unrolled by the compiler: the same operations in the
 * same order, so the same bits). */
static SPHSTAB__INLINE void rotate(int n, const double *Q, const double *X, int mode, double *out)
{
  int i, j, k, l;
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      double sum = 0.0;
      for (k = 0; k < n; k++)
        for (l = 0; l < n; l++)
          sum += mode ? Q[i * n + k] * X[k * n + l] * Q[j * n + l]
                      : Q[k * n + i] * X[k * n + l] * Q[l * n + j];
      out[i * n + j] = sum;
    }
}

void sphstab__rotate(int n, const double *Q, const double *X, int mode, double *out)
{
  if (n == 3 && mode)
    rotate(3, Q, X, 1, out);
  else if (n == 3)
    rotate(3, Q, X, 0, out);
  else if (n == 2 && mode)
    rotate(2, Q, X, 1, out);
  else if (n == 2)
    rotate(2, Q, X, 0, out);
  else
    rotate(n, Q, X, mode, out);
}

/* Our QR (a matrix) or dggev (a pencil), with or without right vectors
 * (v NULL).  The pencil stays with LAPACK: it is KDK's, whose leading
 * coefficient (dt over the roots' scale) is far below 1 wherever dt is
 * stable, so that dividing by it (the reduction to a matrix) would put
 * entries of order 1 / (dt |nu|) into the companion and scale the absolute
 * error of every root by as much; dggev's error is relative to the
 * pencil's own entries, of order 1, and a leading coefficient below its
 * resolution gives an infinite root (beta 0), which general.c reads as
 * lambda = 0. */
static int eig_pencil(int n, double *a, double *b, double *wr, double *wi, double *be, double *v)
{
  /* dggev needs 8n doubles of work; 16n and 64 more are more than it asks
   * at these orders, so LAPACKE allocates nothing. */
  double work[16 * SPHSTAB__EIGVEC_MAX + 64];
  lapack_int info, lw = (lapack_int)(sizeof work / sizeof work[0]);
  int i, st;
  if (b == NULL) {
    st = sphstab__hqr(n, a, wr, wi, v);
    for (i = 0; i < n; i++)
      be[i] = 1.0;
    return st;
  }
  for (i = 0; i < n * n; i++)
    if (!sphstab__finite(a[i]) || !sphstab__finite(b[i]))
      return SPHSTAB_EDOM;
  info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', v != NULL ? 'V' : 'N', n, a, n, b, n, wr, wi, be,
                            NULL, 1, v, n, work, lw);
  return info == 0 ? SPHSTAB_OK : SPHSTAB_ENOCONV;
}

int sphstab__eigvec(int n, double *a, double *b, double *wr, double *wi, double *be, double *v)
{
  return eig_pencil(n, a, b, wr, wi, be, v);
}

int sphstab__eigval(int n, double *a, double *b, double *wr, double *wi, double *be)
{
  return eig_pencil(n, a, b, wr, wi, be, NULL);
}
