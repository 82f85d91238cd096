/* hqr.c: the small dense nonsymmetric eigensolver: balancing, Householder reduction to Hessenberg form, Francis double-shift QR, and the eigenvectors by back-substitution through hqr_vectors.c (eig.h). */
#include <float.h>
#include <math.h>

#include "core/hqr.h"
#include "core/num.h"

/*
 * Method: the EISPACK family (balanc, orthes/ortran, hqr/hqr2, balbak) as
 * Wilkinson and Reinsch give it (Handbook for Automatic Computation II,
 * contributions II/11, II/13 and II/15), in the form of the public-domain
 * JAMA EigenvalueDecomposition, for orders n <= SPHSTAB__EIGVEC_MAX:
 *
 *  1. the matrix is scaled by a power of two to a largest entry in [1, 2)
 *     (exact), so that no sum of squares below overflows or underflows;
 *  2. balancing as LAPACK's dgebal does by default (dgeev's): a
 *     permutation that isolates the eigenvalues of rows and columns that
 *     are 0 off the diagonal (exactly: a mode's cleaned M gives such
 *     columns, whose root 0 must stay 0), then D^-1 A D over the rest with
 *     D a diagonal of powers of two (exact) that makes each row's and
 *     column's norms comparable;
 *  3. Householder reduction to Hessenberg form H = Q^T A Q (Q kept for
 *     the vectors);
 *  4. Francis double-shift QR on H with deflation where a subdiagonal
 *     entry falls below DBL_EPSILON of its diagonal neighbours, the two
 *     exceptional shifts of EISPACK and MATLAB after 10 and 30 iterations
 *     without deflation (repeated every 40), and a cap of 30 max(10, n)
 *     iterations per eigenvalue, as LAPACK's dlahqr: beyond it ENOCONV.
 *     Without vectors only the active window is updated (hqr), with them
 *     the Schur form T and Q (hqr2); the window gets the same operations
 *     either way: the same eigenvalues, bit for bit;
 *  5. the eigenvectors of T by back-substitution (complex pairs in complex
 *     arithmetic, scaled down where they would overflow), times Q, D and
 *     the permutation, of unit norm (a pair jointly; its phase free).
 *
 * Conventions are LAPACK's dgeev's: eigenvalue j is wr[j] + i wi[j], in
 * the order of T's diagonal, a complex pair at j, j + 1 with wi[j] > 0
 * first, its vector v_j + i v_{j+1} (columns of v, column-major).
 *
 * Accuracy: the Householder reduction and the QR sweeps are backward
 * stable (Golub & Van Loan, sections 7.4 and 7.5): the computed
 * eigenvalues are exact for A + E with |E| of a small multiple of
 * n eps |A| (of the balanced A), so an eigenvalue of condition number c
 * is off by about c n eps |A|, and the vectors have residuals
 * |A v - lambda v| of the same order relative to |A| |v|, times what the
 * balancing's D does to them (|D| |D^-1|): what dgeev gives
 * (tests/test_small_eig.c holds the two side by side).
 *
 * Special cases: a non-finite entry is SPHSTAB_EDOM; the zero matrix has
 * the eigenvalues 0 and the unit vectors.  Constants are compile-time
 * (DBL_EPSILON), the workspace on the stack.
 */

typedef sphstab__schur schur;

/* Swaps index j with m (EISPACK's exchange): the columns over rows
 * 0..hi and the rows over columns lo..n-1 (the other entries are 0). */
static void exchange(schur *S, int j, int m)
{
  int i;
  for (i = 0; i <= S->hi && j != m; i++)
    sphstab__swap(&H(i, j), &H(i, m));
  for (i = S->lo; i < S->n && j != m; i++)
    sphstab__swap(&H(j, i), &H(m, i));
}

/* 1 when row j (col 0) or column j (col 1) of H is 0 off the diagonal
 * over the indices from..hi. */
static int isolated(const schur *S, int j, int from, int col)
{
  int i;
  for (i = from; i <= S->hi; i++)
    if (i != j && (col ? H(i, j) : H(j, i)) != 0.0)
      return 0;
  return 1;
}

/* Step 2a (dgebal's permutation): rows that are 0 off the diagonal go to
 * the bottom and columns that are 0 off it to the top, each exchange
 * recorded in perm, until H is upper triangular outside lo..hi; the
 * diagonal entries outside are eigenvalues, exactly (the zero columns
 * of a mode's cleaned M in its eigenbasis give the root 0 so). */
static void permute(schur *S, int *perm)
{
  int j;
  S->lo = 0;
  S->hi = S->n - 1;
  while (S->hi > 0) {
    for (j = S->hi; j >= 0 && !isolated(S, j, 0, 0); j--)
      ;
    if (j < 0)
      break;
    perm[S->hi] = j;
    exchange(S, j, S->hi);
    S->hi--;
  }
  while (S->lo < S->hi) {
    for (j = S->lo; j <= S->hi && !isolated(S, j, S->lo, 1); j++)
      ;
    if (j > S->hi)
      break;
    perm[S->lo] = j;
    exchange(S, j, S->lo);
    S->lo++;
  }
}

/* The power of two f that brings c f and r / f within a factor 2 of
 * each other, as dgebal's two loops: the smallest f >= 1 with
 * 2 c f^2 >= r, else the largest f <= 1 with c f^2 < 2 r (products by
 * powers of two: exact, c and r being norms of the scaled matrix). */
static double balance_factor(double c, double r)
{
  double f = 1.0, cf = 2.0 * c, rf = 2.0 * r; /* 2 c f^2 and 2 r / f^2 */
  while (cf < r) {
    f *= 2.0;
    cf *= 4.0;
  }
  while (f <= 1.0 && c >= rf) {
    f *= 0.5;
    rf *= 4.0;
  }
  return f;
}

/* Step 2b (dgebal's scaling): D^-1 H D in place over lo..hi, D's
 * diagonal into d (1 outside).  A sweep scales index i by the power of
 * two f that makes the Euclidean norms c of its column and r of its row
 * (within lo..hi) comparable, where that lowers c + r by 5% (so that the
 * sweeps stop), until a sweep changes nothing. */
static void balance(schur *S, double *d)
{
  int n = S->n, i, j, pass, changed = 1;
  for (i = 0; i < n; i++)
    d[i] = 1.0;
  for (pass = 0; pass < 64 && changed; pass++) {
    changed = 0;
    for (i = S->lo; i <= S->hi; i++) {
      double c = 0.0, r = 0.0, f;
      for (j = S->lo; j <= S->hi; j++) {
        c += H(j, i) * H(j, i);
        r += H(i, j) * H(i, j);
      }
      c = sqrt(c);
      r = sqrt(r);
      if (c == 0.0 || r == 0.0)
        continue;
      f = balance_factor(c, r);
      if (!(c * f + r / f < 0.95 * (c + r)))
        continue;
      changed = 1;
      d[i] *= f;
      for (j = 0; j < n; j++) {
        H(i, j) /= f;
        H(j, i) *= f;
      }
    }
  }
}

/* The reflection I - u u^T / h (u's entries m..hi) on count vectors
 * b = base + t along, their entries b[i across]. */
static void householder(double *base, int along, int across, int count, const double *u, int m,
                        int hi, double h)
{
  int t, i;
  for (t = 0; t < count; t++) {
    double *b = base + t * along, f = 0.0;
    for (i = hi; i >= m; i--)
      f += u[i] * b[i * across];
    f /= h;
    for (i = m; i <= hi; i++)
      b[i * across] -= f * u[i];
  }
}

/* Step 3: H = Q^T A Q by Householder reflections over lo..hi (orthes), Q
 * into S->q when not NULL (ortran), and the entries below the subdiagonal
 * zeroed. */
static void hessenberg(schur *S)
{
  double u[NMAX];
  int n = S->n, lo = S->lo, hi = S->hi, m, i, j;
  for (i = 0; i < n * n && S->q != NULL; i++)
    S->q[i] = i % (n + 1) == 0 ? 1.0 : 0.0;
  for (m = 0; m < n; m++)
    u[m] = 0.0; /* no reflection at m unless set below */
  for (m = lo + 1; m < hi; m++) {
    double scale = 0.0, h = 0.0, g;
    for (i = m; i <= hi; i++)
      scale += fabs(H(i, m - 1));
    if (scale == 0.0)
      continue;
    for (i = hi; i >= m; i--) {
      u[i] = H(i, m - 1) / scale;
      h += u[i] * u[i];
    }
    g = u[m] > 0.0 ? -sqrt(h) : sqrt(h);
    h -= u[m] * g;
    u[m] -= g;
    /* H = (I - u u^T / h) H (I - u u^T / h): columns m.., then rows ..hi. */
    householder(&H(0, m), n, 1, n - m, u, m, hi, h);
    householder(&H(0, 0), 1, n, hi + 1, u, m, hi, h);
    /* Below the subdiagonal column m - 1 keeps scale u, the reflection's
     * tail for the accumulation; u[m] is scaled to match. */
    H(m, m - 1) = scale * g;
    u[m] *= scale;
  }
  /* Q = P_1 P_2 ... from the last reflection back (Golub & Van Loan,
   * algorithm 5.1.2). */
  for (m = hi - 1; m > lo && S->q != NULL; m--) {
    if (H(m, m - 1) == 0.0 || u[m] == 0.0)
      continue;
    for (i = m + 1; i <= hi; i++)
      u[i] = H(i, m - 1);
    for (j = m; j <= hi; j++) {
      double g = 0.0;
      for (i = m; i <= hi; i++)
        g += u[i] * Q(i, j);
      g = (g / u[m]) / H(m, m - 1); /* two divisions: no underflow of the product */
      for (i = m; i <= hi; i++)
        Q(i, j) += g * u[i];
    }
  }
  for (j = 0; j < n; j++)
    for (i = j + 2; i < n; i++)
      H(i, j) = 0.0;
}

/* The start of the window that holds row en: the largest l <= en whose
 * subdiagonal H(l, l - 1) is negligible against its diagonal neighbours
 * (then set to 0), or lo. */
static int window(schur *S, int en)
{
  int l;
  for (l = en; l > S->lo; l--) {
    double s = fabs(H(l - 1, l - 1)) + fabs(H(l, l));
    if (s == 0.0)
      s = S->norm;
    if (fabs(H(l, l - 1)) <= EPS * s) {
      H(l, l - 1) = 0.0;
      break;
    }
  }
  return l;
}

/* The rotation (u0, u1) -> (q u0 + p u1, q u1 - p u0) on count pairs
 * u = (b[0], b[across]), b = base + t along. */
static void plane(double *base, int along, int across, int count, double p, double q)
{
  int t;
  for (t = 0; t < count; t++) {
    double *u = base + t * along, z = u[0];
    u[0] = q * z + p * u[across];
    u[across] = q * u[across] - p * z;
  }
}

/* That rotation on rows and columns a, a + 1 of T (rows from column a,
 * columns down to row a + 1) and on Q's columns (hqr2). */
static void rotate(schur *S, int a, double p, double q)
{
  int n = S->n;
  plane(&H(a, a), n, 1, n - a, p, q);
  plane(&H(0, a), 1, n, a + 2, p, q);
  plane(&Q(0, a), 1, n, n, p, q);
}

/* The 2 x 2 block at rows en - 1, en deflated: its two eigenvalues into
 * wr, wi (a complex pair with the positive imaginary part first); a real
 * pair is rotated to upper triangular form when T is kept (hqr2). */
static void deflate_pair(schur *S, int en, double exshift, double *wr, double *wi)
{
  double w = H(en, en - 1) * H(en - 1, en), p = 0.5 * (H(en - 1, en - 1) - H(en, en));
  double q = p * p + w, z = sqrt(fabs(q)), x, s, r;
  H(en, en) += exshift;
  H(en - 1, en - 1) += exshift;
  x = H(en, en);
  if (q < 0.0) {
    wr[en - 1] = wr[en] = x + p;
    wi[en - 1] = z;
    wi[en] = -z;
    return;
  }
  z = p >= 0.0 ? p + z : p - z;
  wr[en - 1] = x + z;
  wr[en] = z != 0.0 ? x - w / z : x + z;
  wi[en - 1] = wi[en] = 0.0;
  if (S->q == NULL)
    return;
  x = H(en, en - 1);
  s = fabs(x) + fabs(z);
  p = x / s;
  q = z / s;
  r = sqrt(p * p + q * q);
  rotate(S, en - 1, p / r, q / r);
}

/* The shifts of a sweep on the window ..en: x, y, w of its trailing 2 x 2
 * block, or the exceptional ones after 10 and 30 iterations without
 * deflation (the diagonal's shift added to exshift). */
static void shifts(schur *S, int en, int iter, double *exshift, double *x, double *y, double *w)
{
  int i;
  *x = H(en, en);
  *y = H(en - 1, en - 1);
  *w = H(en, en - 1) * H(en - 1, en);
  if (iter % 40 == 10) {
    /* Wilkinson's ad hoc shift (EISPACK). */
    double s = fabs(H(en, en - 1)) + fabs(H(en - 1, en - 2));
    *exshift += *x;
    for (i = S->lo; i <= en; i++)
      H(i, i) -= *x;
    *x = *y = 0.75 * s;
    *w = -0.4375 * s * s;
  } else if (iter % 40 == 30) {
    /* MATLAB's ad hoc shift (JAMA). */
    double s = 0.5 * (*y - *x);
    s = s * s + *w;
    if (s > 0.0) {
      s = sqrt(s);
      if (*y < *x)
        s = -s;
      s = *x - *w / (0.5 * (*y - *x) + s);
      for (i = S->lo; i <= en; i++)
        H(i, i) -= s;
      *exshift += s;
      *x = *y = *w = 0.964;
    }
  }
}

/* The first column (p, q, r) of (H - s1)(H - s2) at row m, scaled, for the
 * largest m in l..en - 2 where the sweep may start (two consecutive small
 * subdiagonal entries make the rows above negligible); m is returned. */
static int sweep_start(schur *S, int l, int en, double x, double y, double w, double pqr[3])
{
  int m;
  for (m = en - 2;; m--) {
    double z = H(m, m), r = x - z, s = y - z, p, q;
    p = (r * s - w) / H(m + 1, m) + H(m, m + 1);
    q = H(m + 1, m + 1) - z - r - s;
    r = H(m + 2, m + 1);
    s = fabs(p) + fabs(q) + fabs(r);
    pqr[0] = p / s;
    pqr[1] = q / s;
    pqr[2] = r / s;
    if (m == l)
      break;
    if (fabs(H(m, m - 1)) * (fabs(pqr[1]) + fabs(pqr[2])) <
        EPS * fabs(pqr[0]) * (fabs(H(m - 1, m - 1)) + fabs(z) + fabs(H(m + 1, m + 1))))
      break;
  }
  return m;
}

/* The reflection I - w c^T of a sweep on count pairs or triples
 * (three) u = (b[0], b[across][, b[2 across]]), b = base + t along:
 * p = c . u, then u -= p w. */
static void reflect(double *base, int along, int across, int count, const double c[3],
                    const double w[3], int three)
{
  int t;
  for (t = 0; t < count; t++) {
    double *u = base + t * along, p = c[0] * u[0] + c[1] * u[across];
    if (three) {
      p += c[2] * u[2 * across];
      u[2 * across] -= p * w[2];
    }
    u[0] -= p * w[0];
    u[across] -= p * w[1];
  }
}

/* One Francis double-shift sweep on rows and columns m..en (window l..en):
 * a 3 x 3 reflection per k chases the bulge down; the rows right of en
 * and the columns above l are updated only when T is kept. */
static void sweep(schur *S, int l, int m, int en, double p, double q, double r)
{
  int n = S->n, k, i;
  int jhi = S->q != NULL ? n - 1 : en, ilo = S->q != NULL ? 0 : l;
  for (i = m + 2; i <= en; i++) {
    H(i, i - 2) = 0.0;
    if (i > m + 2)
      H(i, i - 3) = 0.0;
  }
  for (k = m; k < en; k++) {
    int notlast = k != en - 1;
    double x = 0.0, s, y, z;
    if (k != m) {
      p = H(k, k - 1);
      q = H(k + 1, k - 1);
      r = notlast ? H(k + 2, k - 1) : 0.0;
      x = fabs(p) + fabs(q) + fabs(r);
      if (x == 0.0)
        continue;
      p /= x;
      q /= x;
      r /= x;
    }
    s = sqrt(p * p + q * q + r * r);
    if (p < 0.0)
      s = -s;
    if (s == 0.0)
      continue;
    if (k != m)
      H(k, k - 1) = -s * x;
    else if (l != m)
      H(k, k - 1) = -H(k, k - 1);
    p += s;
    x = p / s;
    y = q / s;
    z = r / s;
    q /= p;
    r /= p;
    {
      /* Rows k..k+2 from p = u0 + q u1 + r u2, columns from x u0 + y u1 + z u2. */
      const double xyz[3] = {x, y, z}, oqr[3] = {1.0, q, r};
      int ihi = en < k + 3 ? en : k + 3;
      reflect(&H(k, k), n, 1, jhi - k + 1, oqr, xyz, notlast);
      reflect(&H(ilo, k), 1, n, ihi - ilo + 1, xyz, oqr, notlast);
      if (S->q != NULL)
        reflect(&Q(0, k), 1, n, n, xyz, oqr, notlast);
    }
  }
}

/* Step 4: the eigenvalues of H into wr, wi (T and Q kept when S->q is not
 * NULL).  SPHSTAB_ENOCONV after 30 max(10, n) sweeps without a deflation. */
static int qr(schur *S, double *wr, double *wi)
{
  int n = S->n, en = S->hi, iter = 0, i, j, cap = 30 * (n > 10 ? n : 10);
  double exshift = 0.0;
  S->norm = 0.0;
  for (j = 0; j < n; j++)
    for (i = 0; i <= (j + 1 < n ? j + 1 : n - 1); i++)
      S->norm += fabs(H(i, j));
  for (i = 0; i < n; i++)
    if (i < S->lo || i > S->hi) {
      wr[i] = H(i, i); /* isolated by the permutation: exact */
      wi[i] = 0.0;
    }
  while (en >= S->lo) {
    int l = window(S, en);
    double x, y, w, pqr[3];
    if (l == en) {
      wr[en] = H(en, en) += exshift;
      wi[en--] = 0.0;
      iter = 0;
    } else if (l == en - 1) {
      deflate_pair(S, en, exshift, wr, wi);
      en -= 2;
      iter = 0;
    } else {
      if (++iter > cap)
        return SPHSTAB_ENOCONV;
      shifts(S, en, iter, &exshift, &x, &y, &w);
      i = sweep_start(S, l, en, x, y, w, pqr);
      sweep(S, l, i, en, pqr[0], pqr[1], pqr[2]);
    }
  }
  return SPHSTAB_OK;
}

/* Step 1 (exact): the n x n a (1 <= n <= NMAX, else EINVAL; finite,
 * else EDOM) scaled by a power of two so that its largest entry is in
 * [1, 2); the exponent into *e (0 for a zero matrix). */
static int scale_input(int n, double *a, int *e)
{
  double top = 0.0;
  int i;
  if (n < 1 || n > NMAX)
    return SPHSTAB_EINVAL;
  for (i = 0; i < n * n; i++) {
    if (!sphstab__finite(a[i]))
      return SPHSTAB_EDOM;
    if (fabs(a[i]) > top)
      top = fabs(a[i]);
  }
  *e = 0;
  if (top > 0.0) {
    *e = sphstab__ilogb(top);
    for (i = 0; i < n * n; i++)
      a[i] = sphstab__ldexp(a[i], -*e);
  }
  return SPHSTAB_OK;
}

/* Steps 2 to 4 on S (its n, h and q set): the permutation into perm, the
 * balancing into d, the Hessenberg form and the QR iteration's
 * eigenvalues into wr, wi (ENOCONV as qr). */
static int reduce(schur *S, int *perm, double *d, double *wr, double *wi)
{
  int i;
  for (i = 0; i < S->n; i++)
    perm[i] = i;
  permute(S, perm);
  balance(S, d);
  hessenberg(S);
  return qr(S, wr, wi);
}

int sphstab__hqr_schur(sphstab__hqr_work *w, int n, double *a, double *wr, double *wi)
{
  schur S;
  int i, st;
  if ((st = scale_input(n, a, &w->e)) != SPHSTAB_OK)
    return st;
  S.n = n;
  S.h = a;
  S.q = w->q;
  if ((st = reduce(&S, w->perm, w->d, w->wr, w->wi)) != SPHSTAB_OK)
    return st;
  w->n = n;
  w->lo = S.lo;
  w->hi = S.hi;
  w->norm = S.norm;
  w->h = a;
  for (i = 0; i < n; i++) {
    wr[i] = sphstab__ldexp(w->wr[i], w->e);
    wi[i] = sphstab__ldexp(w->wi[i], w->e);
  }
  return SPHSTAB_OK;
}

void sphstab__hqr_vectors(sphstab__hqr_work *w, double *v)
{
  schur S;
  S.n = w->n;
  S.lo = w->lo;
  S.hi = w->hi;
  S.norm = w->norm;
  S.h = w->h;
  S.q = w->q;
  sphstab__hqr_back(&S, w->wr, w->wi, w->d, w->perm, v);
}

int sphstab__hqr(int n, double *a, double *wr, double *wi, double *v)
{
  double d[NMAX];
  schur S;
  int perm[NMAX], i, e, st;
  if (v != NULL) {
    sphstab__hqr_work w;
    if ((st = sphstab__hqr_schur(&w, n, a, wr, wi)) == SPHSTAB_OK)
      sphstab__hqr_vectors(&w, v);
    return st;
  }
  if ((st = scale_input(n, a, &e)) != SPHSTAB_OK)
    return st;
  S.n = n;
  S.h = a;
  S.q = NULL;
  if ((st = reduce(&S, perm, d, wr, wi)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < n; i++) {
    wr[i] = sphstab__ldexp(wr[i], e);
    wi[i] = sphstab__ldexp(wi[i], e);
  }
  return SPHSTAB_OK;
}
