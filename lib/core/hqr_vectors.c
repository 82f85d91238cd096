/* hqr_vectors.c: the eigenvectors of hqr.c's Schur form by back-substitution, complex pairs in complex arithmetic, back through the reduction (hqr.h; hqr.c states the method and its accuracy, step 5). */
#include <complex.h>
#include <float.h>
#include <math.h>

#include "core/hqr.h"
#include "core/num.h"

typedef sphstab__schur schur;

/* (ar + i ai) / (br + i bi) (C99's complex division scales: no overflow
 * of |b|^2). */
static void cdiv(double ar, double ai, double br, double bi, double *cr, double *ci)
{
  double complex c = (ar + ai * (double complex)I) / (br + bi * (double complex)I);
  *cr = creal(c);
  *ci = cimag(c);
}

/* Column en of T over rows i..en divided by t where its entries t would
 * square past 1 / eps (the Handbook's overflow control; c columns). */
static void guard(schur *S, int i, int en, int c)
{
  double t = fabs(H(i, en));
  int j;
  if (c == 2)
    t = fmax(t, fabs(H(i, en - 1)));
  if (!((EPS * t) * t > 1.0))
    return;
  for (j = i; j <= en; j++) {
    H(j, en) /= t;
    if (c == 2)
      H(j, en - 1) /= t;
  }
}

/* The eigenvector of T's real eigenvalue p at en, by back-substitution
 * into column en of T (rows 0..en); a zero pivot is replaced by eps |H|. */
static void real_vector(schur *S, int en, const double *wr, const double *wi)
{
  double p = wr[en], z = 0.0, s = 0.0;
  int l = en, i, j;
  H(en, en) = 1.0;
  for (i = en - 1; i >= 0; i--) {
    double w = H(i, i) - p, r = 0.0;
    for (j = l; j <= en; j++)
      r += H(i, j) * H(j, en);
    if (wi[i] < 0.0) {
      z = w; /* the second row of a 2 x 2 block: solved with the first */
      s = r;
      continue;
    }
    l = i;
    if (wi[i] == 0.0) {
      H(i, en) = -r / (w != 0.0 ? w : EPS * S->norm);
    } else {
      double x = H(i, i + 1), y = H(i + 1, i), t;
      double q = (wr[i] - p) * (wr[i] - p) + wi[i] * wi[i];
      t = (x * s - z * r) / q;
      H(i, en) = t;
      H(i + 1, en) = fabs(x) > fabs(z) ? (-r - w * t) / x : (-s - y * t) / z;
    }
    guard(S, i, en, 1);
  }
}

/* The 2 x 2 block's rows of a complex vector (T's block at i, i + 1, the
 * eigenvalue p + i q, the sums ra, sa of row i and r, s of row i + 1). */
static void complex_block(schur *S, int i, int en, double p, double q, const double *wr,
                          const double *wi, const double rs[4])
{
  double x = H(i, i + 1), y = H(i + 1, i), w = H(i, i) - p, z = H(i + 1, i + 1) - p;
  double vr = (wr[i] - p) * (wr[i] - p) + wi[i] * wi[i] - q * q, vi = 2.0 * (wr[i] - p) * q;
  double ra = rs[0], sa = rs[1], r = rs[2], s = rs[3];
  if (vr == 0.0 && vi == 0.0)
    vr = EPS * S->norm * (fabs(w) + fabs(q) + fabs(x) + fabs(y) + fabs(z));
  cdiv(x * r - z * ra + q * sa, x * s - z * sa - q * ra, vr, vi, &H(i, en - 1), &H(i, en));
  if (fabs(x) > fabs(z) + fabs(q)) {
    H(i + 1, en - 1) = (-ra - w * H(i, en - 1) + q * H(i, en)) / x;
    H(i + 1, en) = (-sa - w * H(i, en) - q * H(i, en - 1)) / x;
  } else {
    cdiv(-r - y * H(i, en - 1), -s - y * H(i, en), z, q, &H(i + 1, en - 1), &H(i + 1, en));
  }
}

/* The complex eigenvector of the pair at en - 1, en (T's eigenvalue
 * p + i q, q < 0, at en): real part into column en - 1 of T, imaginary
 * part into column en, so that v_{en-1} + i v_en belongs to p - i q. */
static void complex_vector(schur *S, int en, const double *wr, const double *wi)
{
  double p = wr[en], q = wi[en], rs[4] = {0, 0, 0, 0};
  int l = en - 1, i, j;
  if (fabs(H(en, en - 1)) > fabs(H(en - 1, en))) {
    H(en - 1, en - 1) = q / H(en, en - 1);
    H(en - 1, en) = -(H(en, en) - p) / H(en, en - 1);
  } else {
    cdiv(0.0, -H(en - 1, en), H(en - 1, en - 1) - p, q, &H(en - 1, en - 1), &H(en - 1, en));
  }
  H(en, en - 1) = 0.0;
  H(en, en) = 1.0;
  for (i = en - 2; i >= 0; i--) {
    double ra = 0.0, sa = 0.0;
    for (j = l; j <= en; j++) {
      ra += H(i, j) * H(j, en - 1);
      sa += H(i, j) * H(j, en);
    }
    if (wi[i] < 0.0) {
      rs[2] = ra; /* the second row of a 2 x 2 block: solved with the first */
      rs[3] = sa;
      continue;
    }
    l = i;
    if (wi[i] == 0.0) {
      cdiv(-ra, -sa, H(i, i) - p, q, &H(i, en - 1), &H(i, en));
    } else {
      rs[0] = ra;
      rs[1] = sa;
      complex_block(S, i, en, p, q, wr, wi, rs);
    }
    guard(S, i, en, 2);
  }
}

/* Column j (and j + 1 for a pair, jointly) of v divided by its Euclidean
 * norm, formed on the column scaled by its largest entry. */
static void normalise(int n, double *v, int j, int c)
{
  double top = 0.0, sum = 0.0;
  int i;
  for (i = 0; i < c * n; i++)
    top = fmax(top, fabs(v[j * n + i]));
  if (!(top > 0.0))
    return;
  for (i = 0; i < c * n; i++) {
    double x = v[j * n + i] / top;
    sum += x * x;
  }
  top *= sqrt(sum);
  for (i = 0; i < c * n; i++)
    v[j * n + i] /= top;
}

/* The exchanges of permute undone on v's rows in reverse order (dgebak):
 * the columns' from lo - 1 down, then the rows' from hi + 1 up. */
static void unpermute(const schur *S, const int *perm, double *v)
{
  int n = S->n, r, j;
  for (r = S->lo - 1; r >= 0; r--)
    for (j = 0; j < n; j++)
      sphstab__swap(&v[r + j * n], &v[perm[r] + j * n]);
  for (r = S->hi + 1; r < n; r++)
    for (j = 0; j < n; j++)
      sphstab__swap(&v[r + j * n], &v[perm[r] + j * n]);
}

/* Step 5: the eigenvectors of T (H after qr), then V = P D Q X (X upper
 * triangular from the back-substitution), normalised.  A zero T (the zero
 * matrix) has X = I. */
void sphstab__hqr_back(schur *S, const double *wr, const double *wi, const double *d,
                       const int *perm, double *v)
{
  int n = S->n, i, j, k;
  for (j = n - 1; j >= 0; j--) {
    if (S->norm == 0.0)
      H(j, j) = 1.0;
    else if (wi[j] == 0.0)
      real_vector(S, j, wr, wi);
    else if (wi[j] < 0.0)
      complex_vector(S, j, wr, wi);
  }
  for (j = 0; j < n; j++)
    for (i = 0; i < n; i++) {
      double z = 0.0;
      for (k = 0; k <= j; k++)
        z += Q(i, k) * H(k, j);
      v[i + j * n] = d[i] * z;
    }
  unpermute(S, perm, v);
  for (j = 0; j < n; j++) {
    int c = wi[j] > 0.0 && j + 1 < n ? 2 : 1;
    normalise(n, v, j, c);
    j += c - 1;
  }
}

