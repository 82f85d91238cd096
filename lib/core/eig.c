/* eig.c: small dense eigenproblems: eigenvalue order, the symmetric Jacobi solver, the symmetric 3 x 3 eigenvalues from the characteristic cubic, and the general matrix (hqr.c) and pencil (dggev) calls (eig.h). */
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
    if (jacobi_done(n, a))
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

/* jacobi_pair's rotation (p, q) of a and of b, each while it is on. */
static SPHSTAB__INLINE void rotate_both(int n, double *a, double *b, int on_a, int on_b, int p,
                                        int q)
{
  if (on_a)
    jacobi_rotate(n, a, NULL, p, q);
  if (on_b)
    jacobi_rotate(n, b, NULL, p, q);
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
      rotate_both(3, a, b, on_a, on_b, 0, 1);
      rotate_both(3, a, b, on_a, on_b, 0, 2);
      rotate_both(3, a, b, on_a, on_b, 1, 2);
    } else {
      rotate_both(2, a, b, on_a, on_b, 0, 1);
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

/* The largest root of x^3 - 3 x = 2 r for r in [0, 1] (it lies in
 * [sqrt 3, 2], where the cubic's slope 3 (x^2 - 1) is at least 6): a
 * degree-5 fit of 2 cos(acos(r) / 3) (least squares, off by e0 <= 1.2e-6)
 * and three steps with the slope at the fit (one division): the first is
 * Newton's (to 0.87 e0^2, 1.2e-12), each further one multiplies the error
 * by |1 - f'(x) / f'(x0)| <= 6 x e0 / 6 (2.3e-6: 3e-18, then less), all
 * below the rounding of the cubic's value, a few eps. */
static SPHSTAB__INLINE double cubic_top(double r)
{
  double x = 1.7320519648963821 +
             r * (0.3332451278684757 +
                  r * (-0.095107251581874 +
                       r * (0.043955570613302984 +
                            r * (-0.018108343307837876 + r * 0.003963812960511424))));
  double x2 = x * x, ir = 1.0 / (3.0 * (x2 - 1.0));
  int i;
  for (i = 0; i < 3; i++) {
    x -= ((x2 - 3.0) * x - 2.0 * r) * ir;
    x2 = x * x;
  }
  return x;
}

/* sphstab__symvals3 on a whose largest entry is within 2^+-400 (no
 * square or product below overflows or loses digits to underflow): the
 * eigenvalues in ascending order into w; 0 (w not set) where the
 * eigenvector of the extreme root could not be formed, which rounding
 * cannot cause (the caller then takes Jacobi's). */
static int symvals3(const double *a, double *w)
{
  double a01 = a[1], a02 = a[2], a12 = a[5], q, t, b0, b1, b2, p, ip, c00, c11, c22, c01, c02, c12;
  double r, x1, x2, x3, n00, n11, n22, v[3][3], vv[3], h, al, d00, d11, d22, d01, d02, d12, dl;
  int j;
  if (a01 == 0.0 && a02 == 0.0 && a12 == 0.0) { /* diagonal: exact, as Jacobi's */
    symeig_out(3, a, 0, w, NULL);
    return 1;
  }
  q = (a[0] + a[4] + a[8]) * (1.0 / 3.0);
  b0 = a[0] - q;
  b1 = a[4] - q;
  b2 = a[8] - q;
  /* q's rounding leaves A - qI a trace of up to a few eps |A|, which is
   * not small against A - qI itself where the eigenvalues agree to a few
   * digits: centred again (the cubic below takes tr C = 0), q + t the
   * shift. */
  t = (b0 + b1 + b2) * (1.0 / 3.0);
  b0 -= t;
  b1 -= t;
  b2 -= t;
  /* p^2 = |A - qI|_F^2 / 6 > 0 (an off-diagonal entry is not 0);
   * C = (A - qI) / p has |C|_F^2 = 6 and eigenvalues x in [-2, 2], the
   * roots of x^3 - 3x = det C. */
  p = sqrt((b0 * b0 + b1 * b1 + b2 * b2 + 2.0 * (a01 * a01 + a02 * a02 + a12 * a12)) *
           (1.0 / 6.0));
  ip = 1.0 / p;
  c00 = b0 * ip;
  c11 = b1 * ip;
  c22 = b2 * ip;
  c01 = a01 * ip;
  c02 = a02 * ip;
  c12 = a12 * ip;
  r = 0.5 * (c00 * (c11 * c22 - c12 * c12) - c01 * (c01 * c22 - c12 * c02) +
             c02 * (c01 * c12 - c11 * c02));
  r = r > 1.0 ? 1.0 : r < -1.0 ? -1.0 : r;
  /* The extreme root on det C's side: at least sqrt 3 from both others,
   * so well conditioned whatever the other two do. */
  x1 = r >= 0.0 ? cubic_top(r) : -cubic_top(-r);
  /* Its eigenvector: the longest column of adj(C - x1 I) (each is a cross
   * product of two rows; C - x1 I has rank 2 with both other eigenvalues
   * at least sqrt 3 away, so the longest is at least sqrt 3 long). */
  n00 = c00 - x1;
  n11 = c11 - x1;
  n22 = c22 - x1;
  v[0][0] = n11 * n22 - c12 * c12;
  v[0][1] = c12 * c02 - c01 * n22;
  v[0][2] = c01 * c12 - n11 * c02;
  v[1][0] = v[0][1];
  v[1][1] = n00 * n22 - c02 * c02;
  v[1][2] = c01 * c02 - n00 * c12;
  v[2][0] = v[0][2];
  v[2][1] = v[1][2];
  v[2][2] = n00 * n11 - c01 * c01;
  for (j = 0; j < 3; j++)
    vv[j] = v[j][0] * v[j][0] + v[j][1] * v[j][1] + v[j][2] * v[j][2];
  j = vv[0] >= vv[1] ? (vv[0] >= vv[2] ? 0 : 2) : (vv[1] >= vv[2] ? 1 : 2);
  if (!(vv[j] >= 1.0)) /* at least 3 up to rounding: never, but Jacobi if so */
    return 0;
  /* The other two: their mean h = (tr C - x1) / 2 and half their
   * distance, |D|_F / sqrt 2 for D = C - h I - (x1 - h) v v^T / |v|^2,
   * whose eigenvalues are 0 and +-(x2 - x3) / 2: formed from the entries,
   * so accurate to a few eps of |C| however close the two are (the cubic
   * alone would give their distance to sqrt(eps)). */
  h = 0.5 * (c00 + c11 + c22 - x1);
  al = (x1 - h) / vv[j];
  d00 = c00 - h - al * v[j][0] * v[j][0];
  d11 = c11 - h - al * v[j][1] * v[j][1];
  d22 = c22 - h - al * v[j][2] * v[j][2];
  d01 = c01 - al * v[j][0] * v[j][1];
  d02 = c02 - al * v[j][0] * v[j][2];
  d12 = c12 - al * v[j][1] * v[j][2];
  dl = sqrt(0.5 * (d00 * d00 + d11 * d11 + d22 * d22 + 2.0 * (d01 * d01 + d02 * d02 + d12 * d12)));
  x2 = h + dl;
  x3 = h - dl;
  if (r >= 0.0) {
    w[0] = q + (t + p * x3);
    w[1] = q + (t + p * x2);
    w[2] = q + (t + p * x1);
  } else {
    w[0] = q + (t + p * x1);
    w[1] = q + (t + p * x3);
    w[2] = q + (t + p * x2);
  }
  return 1;
}

void sphstab__symvals3(const double *a0, double *w)
{
  double top = 0.0, a[9];
  int i, e;
  for (i = 0; i < 9; i++)
    top = sphstab__absmax(top, a0[i]);
  if (top >= 0x1p-400 && top <= 0x1p400) {
    if (!symvals3(a0, w))
      sphstab__symeig(3, a0, w, NULL);
    return;
  }
  if (!(top > 0.0 && sphstab__finite(top))) { /* 0, or not finite: Jacobi's answer */
    sphstab__symeig(3, a0, w, NULL);
    return;
  }
  e = sphstab__ilogb(top);
  for (i = 0; i < 9; i++)
    a[i] = sphstab__ldexp(a0[i], -e);
  if (!symvals3(a, w)) {
    sphstab__symeig(3, a0, w, NULL);
    return;
  }
  for (i = 0; i < 3; i++)
    w[i] = sphstab__ldexp(w[i], e);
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
