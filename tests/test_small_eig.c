/* test_small_eig.c: the small dense eigensolver (lib/core/hqr.c) against LAPACK's dgeev as the oracle: eigenvalues to the backward-error bound, eigenvector residuals, dgeev's conventions, every order 1..40 (SPHSTAB__EIGVEC_MAX) and the matrices the general path builds. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "check.h"
#include "core/eig.h" /* white-box: sphstab__hqr and the routed calls */
#include "sphstab.h"

/*
 * Each matrix A (column-major, order n <= SPHSTAB__EIGVEC_MAX) goes to
 * sphstab__hqr with and without vectors and to LAPACKE_dgeev with left and
 * right vectors, and the test holds
 *
 *   - the conventions: a complex pair at j, j + 1 with wi[j] > 0 first and
 *     the conjugate after it (wr equal, wi opposite), and the eigenvalues
 *     without vectors the same bits as with them (the QR window gets the
 *     same operations: hqr.c);
 *   - each eigenvalue against dgeev's nearest unmatched one, to
 *     EIG_TOL n eps |A|_F cond, cond = 1 / |y^H x| from dgeev's unit left
 *     and right vectors: both solvers are backward stable (an error of
 *     E with |E| a small multiple of n eps |A|), so each is within
 *     cond |E| of the exact eigenvalue (the first-order bound, Golub & Van
 *     Loan 7.2.2) and the two within twice that; EIG_TOL = 16 is that 2
 *     times a backward-error constant of 8, which covers the reduction's
 *     and the sweeps' (a few n eps each).  Normal matrices (the symmetric
 *     families: repeated and close eigenvalues) have cond = 1 whatever
 *     dgeev's basis of a repeated eigenspace; a Jordan block of order m has
 *     no first-order bound, and the perturbation (n eps |A|)^(1/m) of its
 *     eigenvalue (with the factor JORDAN_TOL = 4) is the tolerance;
 *   - the residual |A v - lambda v| / (|A|_F |v|) of every vector (complex
 *     ones in complex arithmetic) to RES_TOL n eps G, RES_TOL = 8: the
 *     vectors x of the balanced B = D^-1 A D come from the Schur form of
 *     B + E, whose residual is |E| |x| plus the back-substitution's
 *     rounding, both a few n eps |B| |x|; but v = D x, so relative to
 *     |A| |v| the bound grows by up to G = |D| |D^-1| |B| / |A|, formed
 *     here from dgebal's D (the same rules as hqr.c's: dgeev balances by
 *     default, and its own residuals grow alike, 1.6e-12 against our
 *     6e-13 on the cubic nu^3 + 0.8 nu^2 + 6e-5 nu + 7e-9 of a long
 *     wave, where G is 1e4); G = 1 for a matrix balancing leaves alone.
 *
 * The families: random entries in [-1, 1) at every order 1..40; the
 * companion matrices of general.c's pencil() (blocks of d = 1..3, degree
 * 2..4, order <= 12) with symmetric blocks of the viscous modes' signs
 * (M <= 0, R >= 0, at the scales of a long wave and of an ordinary one);
 * symmetric matrices with repeated and with close (1e-10 apart)
 * eigenvalues; Jordan blocks; zero matrices; graded and triangular ones;
 * random matrices scaled by 1e+150 and 1e-150; matrices with a row or a
 * column that is 0 off the diagonal, whose diagonal entry must come out
 * exactly (the permutation isolates it, as dgebal's does).  Non-finite input gives
 * SPHSTAB_EDOM (through each routed entry point), an order beyond 12
 * EINVAL.  Two fast paths are held to the bits of the plain calls: the
 * QR in two steps (sphstab__hqr_schur, then sphstab__hqr_vectors: general.c
 * takes the vectors only for near roots) against sphstab__hqr with and
 * without vectors, and the symmetric Jacobi on two matrices at once
 * (sphstab__symeig_pair, the zone pass's) against two sphstab__symeig
 * calls.  The make test tier runs NQUICK matrices per order and family
 * (well under a second); --full runs NFULL up to order 12 and fewer above
 * (at_order; make check-deep).
 */

#define NMAX SPHSTAB__EIGVEC_MAX
#define EIG_TOL 16.0
#define RES_TOL 8.0
#define JORDAN_TOL 4.0
#define NQUICK 24
#define NFULL 4000

/* How many matrices of order n a family draws: count up to order 12 (the
 * general path's companions and pencils), above it count (12 / n)^2, but
 * never fewer than NQUICK (the larger orders are the pair crossings'
 * matrices, lib/scheme/crossing.c, up to 30).  A matrix costs O(n^3):
 * with count at every order the deep tier spent most of its time on
 * orders 13..40.  make test's tier (count = NQUICK) draws what it drew. */
static int at_order(int count, int n)
{
  int k = n <= 12 ? count : count * 144 / (n * n);
  return k > NQUICK ? k : (count < NQUICK ? count : NQUICK);
}

/* Uniform in [-1, 1) from a 64-bit LCG (deterministic). */
static double urand(unsigned long long *s)
{
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return 2.0 * (double)(*s >> 11) * (1.0 / 9007199254740992.0) - 1.0;
}

static double frob(int n, const double *a)
{
  double top = 0.0, sum = 0.0;
  int i;
  for (i = 0; i < n * n; i++)
    top = fmax(top, fabs(a[i]));
  if (top == 0.0)
    return 0.0;
  for (i = 0; i < n * n; i++)
    sum += (a[i] / top) * (a[i] / top);
  return top * sqrt(sum);
}

/* |A v - lambda v| / (|A|_F |v|) of the vector j of v (v_j +- i v_{j+1}:
 * dgeev's convention). */
static double residual(int n, const double *a, double na, const double *v, const double *wr,
                       const double *wi, int j)
{
  const double *xr, *xi = NULL;
  double lr = wr[j], li = wi[j], num = 0.0, den = 0.0, sgn = 1.0;
  int i, k;
  if (wi[j] < 0.0) {
    j--;
    sgn = -1.0; /* the conjugate's vector is v_{j} - i v_{j+1} */
  }
  xr = v + j * n;
  if (wi[j] != 0.0)
    xi = v + (j + 1) * n;
  for (i = 0; i < n; i++) {
    double ar = 0.0, ai = 0.0, xii = xi != NULL ? sgn * xi[i] : 0.0;
    for (k = 0; k < n; k++) {
      ar += a[i + k * n] * xr[k];
      ai += xi != NULL ? a[i + k * n] * sgn * xi[k] : 0.0;
    }
    ar -= lr * xr[i] - li * xii;
    ai -= lr * xii + li * xr[i];
    num += ar * ar + ai * ai;
    den += xr[i] * xr[i] + xii * xii;
  }
  return na > 0.0 ? sqrt(num) / (na * sqrt(den)) : sqrt(num);
}

/* What balancing does to a residual relative to |A|: dgebal's
 * B = D^-1 P^T A P D, then |D| |D^-1| |B|_F / |A|_F (at least 1). */
static double balancing_growth(int n, const double *a0)
{
  double b[NMAX * NMAX], d[NMAX], lo = HUGE_VAL, hi = 0.0, na = frob(n, a0);
  lapack_int ilo, ihi;
  int i;
  memcpy(b, a0, (size_t)(n * n) * sizeof *b);
  if (na == 0.0 || LAPACKE_dgebal(LAPACK_COL_MAJOR, 'B', n, b, n, &ilo, &ihi, d) != 0)
    return 1.0;
  for (i = (int)ilo - 1; i < (int)ihi; i++) {
    lo = fmin(lo, d[i]);
    hi = fmax(hi, d[i]);
  }
  return ilo < ihi ? fmax(1.0, hi / lo * frob(n, b) / na) : 1.0;
}

/* dgeev's eigenvalues and the condition number of each (1 / |y^H x|). */
static int oracle(int n, const double *a0, double *wr, double *wi, double *cond)
{
  double a[NMAX * NMAX], vl[NMAX * NMAX], vr[NMAX * NMAX];
  int j, i;
  memcpy(a, a0, (size_t)(n * n) * sizeof *a);
  if (LAPACKE_dgeev(LAPACK_COL_MAJOR, 'V', 'V', n, a, n, wr, wi, vl, n, vr, n) != 0)
    return -1;
  for (j = 0; j < n; j++) {
    const double *yr = vl + j * n, *xr = vr + j * n, *yi = yr, *xi = xr;
    double re = 0.0, im = 0.0;
    int pair = wi[j] != 0.0;
    if (pair) {
      int k = wi[j] > 0.0 ? j : j - 1;
      yr = vl + k * n;
      yi = vl + (k + 1) * n;
      xr = vr + k * n;
      xi = vr + (k + 1) * n;
    }
    for (i = 0; i < n; i++) {
      re += yr[i] * xr[i] + (pair ? yi[i] * xi[i] : 0.0);
      im += pair ? yr[i] * xi[i] - yi[i] * xr[i] : 0.0;
    }
    cond[j] = 1.0 / hypot(re, im);
  }
  return 0;
}

/* The checks on one matrix (column-major a, order n): kind says how its
 * eigenvalue tolerance is formed (0: cond from dgeev, 1: normal, m > 1: a
 * Jordan block of order m). */
static void hold(int n, const double *a, int kind, const char *family)
{
  double h[NMAX * NMAX], v[NMAX * NMAX], wr[NMAX], wi[NMAX], wr2[NMAX], wi2[NMAX];
  double lr[NMAX], li[NMAX], cond[NMAX], grow = balancing_growth(n, a), na = frob(n, a),
                                         unit = (double)n * DBL_EPSILON * na;
  int used[NMAX] = {0}, i, j;
  memcpy(h, a, (size_t)(n * n) * sizeof *h);
  check_int(sphstab__hqr(n, h, wr, wi, v), SPHSTAB_OK, "%s n %d: status with vectors", family, n);
  memcpy(h, a, (size_t)(n * n) * sizeof *h);
  check_int(sphstab__hqr(n, h, wr2, wi2, NULL), SPHSTAB_OK, "%s n %d: status", family, n);
  if (oracle(n, a, lr, li, cond) != 0) {
    check_true(0, "%s n %d: dgeev failed", family, n);
    return;
  }
  for (j = 0; j < n; j++) {
    double best = HUGE_VAL, tol;
    int pick = 0;
    check_true(wr[j] == wr2[j] && wi[j] == wi2[j], "%s n %d: the same bits without vectors", family,
               n);
    if (wi[j] > 0.0)
      check_true(j + 1 < n && wr[j + 1] == wr[j] && wi[j + 1] == -wi[j],
                 "%s n %d: pair %d then its conjugate", family, n, j);
    if (wi[j] < 0.0)
      check_true(j > 0 && wi[j - 1] == -wi[j], "%s n %d: conjugate %d after its pair", family, n,
                 j);
    for (i = 0; i < n; i++)
      if (!used[i] && hypot(wr[j] - lr[i], wi[j] - li[i]) <= best) {
        best = hypot(wr[j] - lr[i], wi[j] - li[i]);
        pick = i;
      }
    used[pick] = 1;
    tol = kind == 0   ? EIG_TOL * unit * cond[pick]
          : kind == 1 ? EIG_TOL * unit
                      : JORDAN_TOL * pow(unit, 1.0 / kind);
    check_abs(best, 0.0, tol, "%s n %d: eigenvalue %d (%g%+gi) against dgeev's", family, n, j,
              wr[j], wi[j]);
    check_abs(residual(n, a, na, v, wr, wi, j), 0.0, RES_TOL * (double)n * DBL_EPSILON * grow,
              "%s n %d: residual of vector %d", family, n, j);
  }
}

/* A random orthogonal Q (Gram-Schmidt of random columns, twice). */
static void orthogonal(int n, unsigned long long *seed, double *q)
{
  int i, j, k, pass;
  for (i = 0; i < n * n; i++)
    q[i] = urand(seed);
  for (j = 0; j < n; j++)
    for (pass = 0; pass < 2; pass++) {
      double nn = 0.0;
      for (k = 0; k < j; k++) {
        double dot = 0.0;
        for (i = 0; i < n; i++)
          dot += q[i + k * n] * q[i + j * n];
        for (i = 0; i < n; i++)
          q[i + j * n] -= dot * q[i + k * n];
      }
      for (i = 0; i < n; i++)
        nn += q[i + j * n] * q[i + j * n];
      for (i = 0; i < n; i++)
        q[i + j * n] /= sqrt(nn);
    }
}

/* Q diag(w) Q^T (symmetric: the same column- or row-major). */
static void symmetric(int n, unsigned long long *seed, const double *w, double *a)
{
  double q[NMAX * NMAX];
  int i, j, k;
  orthogonal(n, seed, q);
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      double sum = 0.0;
      for (k = 0; k < n; k++)
        sum += q[i + k * n] * w[k] * q[j + k * n];
      a[i + j * n] = sum;
    }
}

static void test_random(int count)
{
  unsigned long long seed = 2385;
  double a[NMAX * NMAX];
  int n, c, i;
  test_begin("small eig: random matrices of every order against dgeev");
  for (n = 1; n <= NMAX; n++)
    for (c = 0; c < at_order(count, n); c++) {
      for (i = 0; i < n * n; i++)
        a[i] = urand(&seed);
      hold(n, a, 0, "random");
    }
  test_end();
  test_begin("small eig: random matrices at 1e+150 and 1e-150");
  for (n = 1; n <= NMAX; n++)
    for (c = 0; c < at_order(count, n); c++) {
      double s = c % 2 ? 1e150 : 1e-150;
      for (i = 0; i < n * n; i++)
        a[i] = s * urand(&seed);
      hold(n, a, 0, c % 2 ? "1e+150" : "1e-150");
    }
  test_end();
}

/* A random symmetric d x d block with eigenvalues of sign sg and size
 * scale (row-major = column-major). */
static void block(int d, unsigned long long *seed, double sg, double scale, double *b)
{
  double w[3];
  int i;
  for (i = 0; i < d; i++)
    w[i] = sg * scale * (0.5 + 0.5 * fabs(urand(seed)));
  symmetric(d, seed, w, b);
}

/* The companion of P(nu) = nu^deg I + sum_k nu^k P_k, the shape of
 * general.c's pencil(): entry (i, j) is 1 on the block superdiagonal and
 * -P_k's entry in the last block row (block column k). */
static void companion(int d, int deg, const double *P, double *a)
{
  int n = deg * d, i, j;
  for (j = 0; j < n; j++)
    for (i = 0; i < n; i++)
      a[i + j * n] =
          i < n - d ? (j == i + d ? 1.0 : 0.0) : -P[(j / d) * d * d + (i - (n - d)) * d + j % d];
}

static void test_companions(int count)
{
  /* P_0 = -M (M <= 0), P_1 = R (R >= 0), higher P_k random symmetric; the
   * scales of an ordinary mode (1) and of a long wave (M ~ 1e-8, R ~ 1e-4:
   * |k| ~ 1e-4 in the pencil's units). */
  static const double ms[2] = {1.0, 1e-8}, rs[2] = {0.5, 1e-4};
  unsigned long long seed = 1931;
  double P[4 * 9], a[NMAX * NMAX];
  int d, deg, c, k;
  test_begin("small eig: companions of symmetric d x d blocks against dgeev");
  for (d = 1; d <= 3; d++)
    for (deg = 2; deg <= 4 && deg * d <= NMAX; deg++)
      for (c = 0; c < count; c++) {
        block(d, &seed, 1.0, ms[c % 2], P);
        block(d, &seed, 1.0, rs[c % 2], P + d * d);
        for (k = 2; k < deg; k++)
          block(d, &seed, c % 3 ? 1.0 : -1.0, 1.0, P + k * d * d);
        companion(d, deg, P, a);
        hold(deg * d, a, 0, "companion");
      }
  test_end();
}

static void test_structured(int count)
{
  unsigned long long seed = 4177;
  double a[NMAX * NMAX], w[NMAX];
  int n, c, i, j;
  test_begin("small eig: repeated and close eigenvalues (symmetric), Jordan blocks");
  for (n = 1; n <= NMAX; n++)
    for (c = 0; c < at_order(count, n); c++) {
      for (i = 0; i < n; i++)
        w[i] = c % 2 ? 2.385 * (double)(i % 3) : 1.25 + 1e-10 * (double)i;
      symmetric(n, &seed, w, a);
      hold(n, a, 1, c % 2 ? "repeated" : "close");
    }
  for (n = 2; n <= 4; n++) {
    memset(a, 0, sizeof a);
    for (i = 0; i < n; i++) {
      a[i + i * n] = 1.5;
      if (i + 1 < n)
        a[i + (i + 1) * n] = 1.0;
    }
    hold(n, a, n, "Jordan");
  }
  test_end();
  test_begin("small eig: zero, triangular and graded matrices");
  for (n = 1; n <= NMAX; n++) {
    double h[NMAX * NMAX], v[NMAX * NMAX], wr[NMAX], wi[NMAX];
    int st;
    memset(a, 0, sizeof a);
    hold(n, a, 1, "zero");
    memcpy(h, a, sizeof h);
    st = sphstab__hqr(n, h, wr, wi, v);
    for (i = 0; i < n && st == SPHSTAB_OK; i++)
      check_true(wr[i] == 0.0 && wi[i] == 0.0, "zero n %d: eigenvalue %d exactly 0", n, i);
    for (j = 0; j < n; j++)
      for (i = 0; i < n; i++)
        a[i + j * n] = i <= j ? urand(&seed) : 0.0;
    hold(n, a, 0, "triangular");
    for (j = 0; j < n; j++)
      for (i = 0; i < n; i++)
        a[i + j * n] = urand(&seed) * pow(1e3, (double)(i - j));
    hold(n, a, 0, "graded");
  }
  test_end();
}

/* Rows and columns that are 0 off the diagonal: the permutation isolates
 * their eigenvalues, which must then be the diagonal entries exactly (a
 * mode's cleaned M in its eigenbasis has such a column, whose root 0 the
 * general path must see as 0, not as +-1e-13: the companion below is a
 * 2D fluid at rest's, x = (v, q) with M's zero eigenvalue cleaned). */
static void test_isolated(int count)
{
  static const double rest[16] = {0,
                                  0,
                                  -7.7187194564809617e-16,
                                  0,
                                  0,
                                  0,
                                  0,
                                  0,
                                  1,
                                  0,
                                  -0.81619835399263918,
                                  -0.45021583499047235,
                                  0,
                                  1,
                                  -0.45021583499047219,
                                  -0.87230180446013927};
  unsigned long long seed = 5081;
  double a[NMAX * NMAX], h[NMAX * NMAX], wr[NMAX], wi[NMAX];
  int n, c, i, j, zero = 0;
  test_begin("small eig: eigenvalues isolated by zero rows and columns, exactly");
  for (n = 2; n <= NMAX; n++)
    for (c = 0; c < at_order(count, n); c++) {
      int z = (int)((urand(&seed) + 1.0) * 0.5 * n), col = c % 2;
      for (i = 0; i < n * n; i++)
        a[i] = urand(&seed);
      for (i = 0; i < n; i++)
        if (i != z)
          a[col ? i + z * n : z + i * n] = 0.0;
      hold(n, a, 0, col ? "zero column" : "zero row");
      memcpy(h, a, sizeof h);
      check_int(sphstab__hqr(n, h, wr, wi, NULL), SPHSTAB_OK, "isolated n %d: status", n);
      for (j = 0, i = 0; j < n; j++)
        i |= wr[j] == a[z + z * n] && wi[j] == 0.0;
      check_true(i, "isolated n %d: the diagonal entry %g is an eigenvalue exactly", n,
                 a[z + z * n]);
    }
  hold(4, rest, 0, "fluid at rest");
  memcpy(h, rest, sizeof rest);
  check_int(sphstab__hqr(4, h, wr, wi, NULL), SPHSTAB_OK, "fluid at rest: status");
  for (j = 0; j < 4; j++)
    zero |= wr[j] == 0.0 && wi[j] == 0.0;
  check_true(zero, "fluid at rest: the root 0 exactly");
  test_end();
}

/* Non-finite input: EDOM from the solver and every routed entry point;
 * EINVAL for an order out of range. */
static void test_errors(void)
{
  static const double bad[3] = {HUGE_VAL, -HUGE_VAL, 0.0};
  unsigned long long seed = 99;
  double a[NMAX * NMAX] = {0}, b[NMAX * NMAX], v[NMAX * NMAX], wr[NMAX], wi[NMAX], be[NMAX];
  int n, k, i, where;
  test_begin("small eig: non-finite input gives EDOM, a bad order EINVAL");
  for (n = 1; n <= NMAX; n++)
    for (k = 0; k < 3; k++) {
      double x = k < 2 ? bad[k] : nan("");
      where = (int)((urand(&seed) + 1.0) * 0.5 * n * n) % (n * n);
      for (i = 0; i < n * n; i++)
        a[i] = i == where ? x : urand(&seed);
      memcpy(b, a, sizeof b);
      check_int(sphstab__hqr(n, b, wr, wi, v), SPHSTAB_EDOM, "hqr n %d entry %d = %g", n, where, x);
      memcpy(b, a, sizeof b);
      check_int(sphstab__hqr(n, b, wr, wi, NULL), SPHSTAB_EDOM, "hqr values n %d", n);
      memcpy(b, a, sizeof b);
      check_int(sphstab__eigvec(n, b, NULL, wr, wi, be, v), SPHSTAB_EDOM, "eigvec n %d", n);
      memcpy(b, a, sizeof b);
      check_int(sphstab__eigval(n, b, NULL, wr, wi, be), SPHSTAB_EDOM, "eigval n %d", n);
      memcpy(b, a, sizeof b);
      check_int(sphstab__geev(n, b, wr, wi), SPHSTAB_EDOM, "geev n %d", n);
    }
  check_int(sphstab__hqr(0, a, wr, wi, NULL), SPHSTAB_EINVAL, "order 0");
  check_int(sphstab__hqr(NMAX + 1, a, wr, wi, NULL), SPHSTAB_EINVAL, "order %d", NMAX + 1);
  test_end();
}

static int same_bits(const double *a, const double *b, int n)
{
  return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

/* The two-step QR (sphstab__hqr_schur, then sphstab__hqr_vectors, as
 * general.c's companions take it) against sphstab__hqr with and without
 * vectors: the same eigenvalues and vectors bit for bit, on random
 * matrices of every order and companions with a zero block. */
static void test_split(int count)
{
  unsigned long long seed = 4711;
  int n, c, i;
  test_begin("small eig: the two-step QR gives sphstab__hqr's bits");
  for (n = 1; n <= NMAX; n++)
    for (c = 0; c < 4 * at_order(count, n); c++) {
      double a[NMAX * NMAX], b[NMAX * NMAX], v[NMAX * NMAX], v2[NMAX * NMAX];
      double wr[NMAX], wi[NMAX], wr2[NMAX], wi2[NMAX], wr3[NMAX], wi3[NMAX];
      double scale = ldexp(1.0, (int)(40.0 * urand(&seed)));
      sphstab__hqr_work w;
      int st, st2, st3;
      for (i = 0; i < n * n; i++)
        a[i] = (c % 4 == 3 && i % n < n / 2 ? 0.0 : urand(&seed)) * scale;
      memcpy(b, a, sizeof a);
      st = sphstab__hqr(n, b, wr, wi, v);
      memcpy(b, a, sizeof a);
      st2 = sphstab__hqr(n, b, wr3, wi3, NULL);
      memcpy(b, a, sizeof a);
      st3 = sphstab__hqr_schur(&w, n, b, wr2, wi2);
      if (st3 == SPHSTAB_OK)
        sphstab__hqr_vectors(&w, v2);
      check_true(st == SPHSTAB_OK && st2 == SPHSTAB_OK && st3 == SPHSTAB_OK &&
                     same_bits(wr, wr2, n) && same_bits(wi, wi2, n) && same_bits(wr, wr3, n) &&
                     same_bits(wi, wi3, n) && same_bits(v, v2, n * n),
                 "n %d case %d: the same bits in two steps", n, c);
    }
  test_end();
}

/* sphstab__symeig_pair against two sphstab__symeig calls without vectors:
 * the same eigenvalues bit for bit, on random symmetric matrices of orders
 * 2 and 3 at scales 2^-1000..2^1000, with zero entries (rotations
 * skipped), diagonal matrices (no sweep) beside full ones (several), and
 * repeated eigenvalues. */
static void test_symeig_pair(int count)
{
  unsigned long long seed = 2385;
  int n, c, i, j;
  test_begin("symmetric eig: two at once give each one's bits");
  for (n = 2; n <= 3; n++)
    for (c = 0; c < 40 * count; c++) {
      double a[9], b[9], wa[3], wb[3], pa[3], pb[3];
      double sa = ldexp(1.0, (int)(1000.0 * urand(&seed)));
      double sb = ldexp(1.0, (int)(1000.0 * urand(&seed)));
      for (i = 0; i < n; i++)
        for (j = i; j < n; j++) {
          double x = urand(&seed), y = urand(&seed);
          if (c % 5 == 1 && i != j)
            x = 0.0; /* a diagonal a */
          if (c % 5 == 2 && (i + j) % 2 == 1)
            y = 0.0; /* zeros in b */
          if (c % 5 == 3)
            x = i == j ? 1.0 : 0.0; /* a = I: repeated, no sweep */
          a[i * n + j] = a[j * n + i] = x * sa;
          b[i * n + j] = b[j * n + i] = y * sb;
        }
      sphstab__symeig(n, a, wa, NULL);
      sphstab__symeig(n, b, wb, NULL);
      sphstab__symeig_pair(n, a, pa, b, pb);
      check_true(same_bits(wa, pa, n) && same_bits(wb, pb, n), "n %d case %d: the same bits", n,
                 c);
    }
  test_end();
}

/* A random orthogonal 3 x 3 (row-major): Gram-Schmidt of random columns. */
static void random_orthogonal(unsigned long long *seed, double *Q)
{
  int i, j, k;
  for (j = 0; j < 3; j++) {
    double nn = 0.0;
    for (i = 0; i < 3; i++)
      Q[i * 3 + j] = urand(seed);
    for (k = 0; k < j; k++) {
      double dot = 0.0;
      for (i = 0; i < 3; i++)
        dot += Q[i * 3 + k] * Q[i * 3 + j];
      for (i = 0; i < 3; i++)
        Q[i * 3 + j] -= dot * Q[i * 3 + k];
    }
    for (i = 0; i < 3; i++)
      nn += Q[i * 3 + j] * Q[i * 3 + j];
    for (i = 0; i < 3; i++)
      Q[i * 3 + j] /= sqrt(nn);
  }
}

/* A symmetric 3 x 3 of family f (case c): random entries; Q diag(l) Q^T
 * with a close pair (1e-16..1 apart), a close triple, an exact double
 * eigenvalue, one eigenvalue near 0, graded ones (1e3, 1, 1e-3), a double
 * 0; a random matrix plus a scaled rank one (the fluid's M = aT T +
 * b t t^T), with zeros among its entries; a diagonal one. */
static void sym3_case(unsigned long long *seed, int f, int c, double *a)
{
  double Q[9], l[3], g = pow(10.0, -16.0 * fabs(urand(seed)));
  int i, j, k;
  if (f == 0 || f >= 7) {
    double t[3], be = pow(10.0, 8.0 * urand(seed));
    for (i = 0; i < 3; i++)
      t[i] = urand(seed);
    for (i = 0; i < 3; i++)
      for (j = i; j < 3; j++) {
        double x = urand(seed);
        if (f == 7)
          x = (i + j) % 3 == c % 3 ? 0.0 : x + be * t[i] * t[j];
        if (f == 8 && i != j)
          x = 0.0;
        a[i * 3 + j] = a[j * 3 + i] = x;
      }
    return;
  }
  random_orthogonal(seed, Q);
  for (i = 0; i < 3; i++)
    l[i] = urand(seed);
  if (f == 1)
    l[1] = l[0] + g * urand(seed);
  else if (f == 2)
    l[1] = l[0] * (1.0 + g * urand(seed)), l[2] = l[0] * (1.0 + g * urand(seed));
  else if (f == 3)
    l[0] = l[1] = 1.0;
  else if (f == 4)
    l[2] = g * urand(seed);
  else if (f == 5)
    l[0] *= 1e3, l[2] *= 1e-3;
  else
    l[0] = l[2] = 0.0;
  for (i = 0; i < 3; i++)
    for (j = i; j < 3; j++) {
      double sum = 0.0;
      for (k = 0; k < 3; k++)
        sum += Q[i * 3 + k] * l[k] * Q[j * 3 + k];
      a[i * 3 + j] = a[j * 3 + i] = sum;
    }
}

/* sphstab__symvals3 (the zone search's eigenvalues without vectors)
 * against LAPACK's dsyev and against sphstab__symeig (Jacobi), on the
 * families of sym3_case at scales 2^-960..2^960 (the rank-one family is up
 * to 1e8 larger): ascending, and each
 * eigenvalue within SYM3_TOL eps |A|_F of dsyev's, SYM3_TOL = 16.  Why 16:
 * dsyev is backward stable, within a few eps |A| of the exact eigenvalues
 * (Weyl: a symmetric perturbation E moves each by at most |E|_2), and the
 * cubic's route is within 2.5 eps |A|_F of exact on 1.6M such matrices
 * against long-double Jacobi (its errors: C = (A - qI) / p's rounding,
 * a few eps, through the extreme root's slope 1/3 and the deflated pair's
 * |D|_F, formed from the entries, so not through the pair's gap); 16 is
 * the sum with margin.  Against Jacobi the tolerance is 128 eps |A|_F:
 * cyclic Jacobi's own error reaches 93 eps |A|_F on close pairs (the same
 * survey).  A diagonal A gives its diagonal sorted, bit for bit; 0, or an
 * entry not finite, Jacobi's answer. */
#define SYM3_TOL 16.0
static void test_symvals3(int count)
{
  unsigned long long seed = 4711;
  double worst = 0.0, worstj = 0.0;
  int f, c, i;
  test_begin("symmetric 3 x 3 eigenvalues from the cubic against dsyev and Jacobi");
  for (f = 0; f <= 8; f++)
    for (c = 0; c < 200 * count; c++) {
      double a[9], b[9], w[3], wj[3], wl[3], s = ldexp(1.0, (int)(960.0 * urand(&seed)));
      double na, top = 0.0, err = 0.0, errj = 0.0;
      lapack_int info;
      sym3_case(&seed, f, c, a);
      for (i = 0; i < 9; i++) {
        a[i] = c % 3 == 0 ? a[i] * s : a[i];
        top = fmax(top, fabs(a[i]));
      }
      memcpy(b, a, sizeof b);
      info = LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'U', 3, b, 3, wl);
      sphstab__symvals3(a, w);
      sphstab__symeig(3, a, wj, NULL);
      na = 0.0;
      for (i = 0; i < 9 && top > 0.0; i++)
        na += (a[i] / top) * (a[i] / top);
      na = top * sqrt(na);
      for (i = 0; i < 3; i++) {
        err = fmax(err, fabs(w[i] - wl[i]) / (DBL_EPSILON * na));
        errj = fmax(errj, fabs(w[i] - wj[i]) / (DBL_EPSILON * na));
      }
      worst = fmax(worst, err);
      worstj = fmax(worstj, errj);
      check_true(info == 0 && w[0] <= w[1] && w[1] <= w[2] && err <= SYM3_TOL &&
                     errj <= 8.0 * SYM3_TOL,
                 "family %d case %d: ascending, %.3g eps |A| from dsyev, %.3g from Jacobi %.17g %.17g %.17g %d", f, c,
                 err, errj, w[0], w[1], w[2], info);
      if (f == 8)
        check_true(same_bits(w, wj, 3), "family 8 case %d: a diagonal A's diagonal", c);
    }
  {
    double z[9] = {0}, w[3], wj[3], nf[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    sphstab__symvals3(z, w);
    check_true(w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0, "A = 0: eigenvalues 0");
    nf[1] = nf[3] = HUGE_VAL;
    sphstab__symvals3(nf, w);
    sphstab__symeig(3, nf, wj, NULL);
    check_true(memcmp(w, wj, sizeof w) == 0, "an infinite entry: Jacobi's answer");
  }
  printf("  worst %.3g eps |A|_F from dsyev (tolerance %g), %.3g from Jacobi\n", worst, SYM3_TOL,
         worstj);
  test_end();
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv), count = tier == CHECK_FULL ? NFULL : NQUICK;
  test_random(count);
  test_companions(count);
  test_structured(count);
  test_isolated(count);
  test_errors();
  test_split(count);
  test_symeig_pair(count);
  test_symvals3(count);
  return check_summary();
}
