/* crossing.c: the dt at which two roots of the leapfrog's or KDK's amplification matrix meet on the unit circle (lambda_i lambda_j = 1) on the general path: the real eigenvalues of a pencil on the pairs of the state. */
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "core/eig.h"
#include "core/num.h"
#include "scheme/integrators.h"

/*
 * docs/theory.md, "The dt limit on the general path".  Where M is not
 * symmetric a complex pair of roots can leave the unit circle away from
 * -1, where no matrix of the mode becomes singular; this file finds the
 * dt of every such event as an eigenvalue.
 *
 * The step.  On the reduced state y = (v, q[, b]) (q = Kx x + N w the
 * acceleration's part from the positions, KDK's b = dt a^{n-1}) one step
 * is E y' = K y with E = I + dt E1 and K = K0 + dt K1, all of order n = 2 d
 * (leapfrog) or 3 d (KDK):
 *
 *   leapfrog: E1 = [[0, 0], [-M, 0]],  K0 = I,  K1 = [[-R, I], [0, 0]];
 *   KDK:      E1 = [[0, 0, 0], [-M, 0, 0], [0, 0, 0]],  K0 = diag(I, I, 0),
 *             K1 = [[-R, I, -R/2], [0, 0, 0], [-R, I, -R/2]]
 *
 * (v' = v + b', q' = q + dt M v', b' = dt (-R (v + b/2) + q) for KDK), so
 * the amplification matrix is A = E^-1 K and its roots are those of the
 * general path (det(lambda E - K) is the characteristic polynomial of
 * leapfrog.c's and kdk.c's general_roots, times dt^(2d)).
 *
 * Pairs.  The second compound C2(X) (its 2 x 2 minors: C2(X) u^w = X u ^ X
 * w on the n(n-1)/2 pairs of the basis) has the eigenvalues lambda_i
 * lambda_j, i < j, of X's, and C2(XY) = C2(X) C2(Y); det E = 1.  So
 *
 *   T(dt) = C2(K) - C2(E) = C2(E) (C2(A) - I),  det T = prod_{i<j} (lambda_i lambda_j - 1),
 *
 * and T is a quadratic matrix polynomial in dt: C2(X0 + dt X1) = C2(X0) +
 * dt B(X0, X1) + dt^2 C2(X1), B the mixed minors.  A complex pair
 * e^{+-i phi} on the circle is such a pair, so the dt of every crossing
 * off -1 is a real eigenvalue of T.  Its other real eigenvalues are a
 * double root at -1, a real pair lambda, 1 / lambda or a complex one
 * lambda, 1 / lambda with |lambda| != 1, each with a root outside the
 * circle: at such a dt the mode is unstable already.  Below the dt limit
 * every root is inside, so the smallest positive real eigenvalue of T, if
 * below the crossing of -1, is the limit (or a pair that touches the
 * circle and turns back: not a crossing, but not generic).
 *
 * Deflation.  At dt = 0 the roots are 1 (2 d, the waves) and 0 (KDK's d),
 * so T(0) = C2(K0) - I is diagonal: 0 on the pairs of the waves, -1 on
 * the others.  Those rows of T are divided by dt (T = dt T^ there), which
 * removes the eigenvalue dt = 0 of multiplicity d(2d - 1); the rest of
 * T^(0) is the additive compound of F = [[-R, I], [M, 0]] with eigenvalues
 * omega_i + omega_j, nonzero for a mode that decays without the time
 * step.  T^(dt) = T^0 + dt T^1 + dt^2 T^2 is solved in units where R and
 * M are of order 1 at most (dt = 2^-e tau, R -> 2^-e R, M -> 2^-2e M,
 * q -> 2^-e q: the same roots, exactly):
 *
 *   - leapfrog: T^ = T1 + dt T2, and T2 is 0 but on the pairs of two
 *     velocities and of two q (C2(K1) and C2(E1)), r = d(d - 1) rows;
 *   - KDK: T^ stays quadratic, but its leading coefficient is C2(K1) on
 *     the pairs with a b and K1's rows of b repeat its rows of v, so it is
 *     U Vt of rank s = d(d - 1)/2 (Cauchy-Binet); with w = dt Vt x the
 *     problem is linear, and its dt-dependent part is 0 on the d^2 pairs
 *     of a velocity and a q;
 *
 *   so in both the nonzero 1 / dt are the eigenvalues of a matrix of the
 *   order of those rows plus s (reduced(): 2 and 6 for the leapfrog in 2D
 *   and 3D, 12 and 30 for KDK), formed by elimination on T^'s constant
 *   part and solved in closed form (2 x 2) or by our QR; where a pivot
 *   vanishes, the pencil by dggev.  Only the leapfrog's and KDK's
 *   non-symmetric viscous modes pay it.
 *
 * Accuracy: the solvers are backward stable (the elimination with partial
 * pivoting in practice), so a simple crossing comes with a relative error
 * of its condition number times eps; an eigenvalue counts as real within
 * 1e-6 of its modulus (as the crossing of -1 does in general.c: two
 * crossings closer than that, a band of about 1e-6
 * relative width, are taken at their mean).  Special cases: a pencil that
 * is singular (a pair on the circle for every dt: R = 0 along it) gives
 * 0 / 0 eigenvalues, which are skipped; non-finite input is EDOM.
 */

/* The largest orders: n = 9 (KDK in 3D), 36 pairs, 39 with KDK's w. */
#define NMAX 9
#define PMAX (NMAX * (NMAX - 1) / 2)
#define QMAX (PMAX + 3)

/* Of the n x n row-major Y on the pairs (i < j) (np x np, row-major),
 * with the diagonal x of a diagonal X: B(X, Y), the mixed minors X_ik Y_jl
 * + Y_ik X_jl - X_il Y_jk - Y_il X_jk, is x_i Y_jl [i = k] + x_j Y_ik
 * [j = l] - x_i Y_jk [i = l] - x_j Y_il [j = k]; added to out times sign. */
static void mixed_diag(int n, const double *x, const double *Y, double sign, double *out)
{
  int i, j, k, l, p = 0, np = n * (n - 1) / 2;
  for (i = 0; i < n; i++)
    for (j = i + 1; j < n; j++, p++) {
      int q = 0;
      for (k = 0; k < n; k++)
        for (l = k + 1; l < n; l++, q++) {
          double v = 0.0;
          if (i == k)
            v += x[i] * Y[j * n + l];
          if (j == l)
            v += x[j] * Y[i * n + k];
          if (i == l)
            v -= x[i] * Y[j * n + k];
          if (j == k)
            v -= x[j] * Y[i * n + l];
          out[p * np + q] += sign * v;
        }
    }
}

/* The second compound C2(Y), the 2 x 2 minors Y_ik Y_jl - Y_il Y_jk, added
 * to out times sign (rows of a pair with a zero row of Y skipped: 0). */
static void compound(int n, const double *Y, double sign, double *out)
{
  int i, j, k, l, p = 0, np = n * (n - 1) / 2, zero[NMAX];
  for (i = 0; i < n; i++) {
    zero[i] = 1;
    for (k = 0; k < n; k++)
      zero[i] &= Y[i * n + k] == 0.0;
  }
  for (i = 0; i < n; i++)
    for (j = i + 1; j < n; j++, p++) {
      int q = 0;
      if (zero[i] || zero[j])
        continue;
      for (k = 0; k < n; k++)
        for (l = k + 1; l < n; l++, q++)
          out[p * np + q] += sign * (Y[i * n + k] * Y[j * n + l] - Y[i * n + l] * Y[j * n + k]);
    }
}

/* E1, K0 and K1 of the row (above) for the scaled Rs, Ms (d x d); the
 * order n. */
static int step_matrices(const sphstab__integrator_type *it, int d, const double *Rs,
                         const double *Ms, double *E1, double *K0, double *K1)
{
  int n = (it->accel ? 3 : 2) * d, i, j;
  memset(E1, 0, (size_t)(n * n) * sizeof *E1);
  memset(K0, 0, (size_t)(n * n) * sizeof *K0);
  memset(K1, 0, (size_t)(n * n) * sizeof *K1);
  for (i = 0; i < 2 * d; i++)
    K0[i * n + i] = 1.0;
  for (i = 0; i < d; i++) {
    for (j = 0; j < d; j++) {
      E1[(d + i) * n + j] = -Ms[i * d + j];
      K1[i * n + j] = -Rs[i * d + j];
      if (it->accel) {
        K1[i * n + 2 * d + j] = -0.5 * Rs[i * d + j];
        K1[(2 * d + i) * n + j] = -Rs[i * d + j];
        K1[(2 * d + i) * n + 2 * d + j] = -0.5 * Rs[i * d + j];
      }
    }
    K1[i * n + d + i] = 1.0;
    if (it->accel)
      K1[(2 * d + i) * n + d + i] = 1.0;
  }
  return n;
}

/* X = A^-1 X for the np x np row-major A (copied) and the np x nc
 * row-major X, by Gaussian elimination with partial pivoting; 0 where a
 * pivot is at most 64 np eps of A's largest entry (A singular to
 * round-off: a semi-discrete pair omega_i + omega_j = 0), else 1. */
static int solve(int np, const double *A, int nc, double *X)
{
  double L[PMAX * PMAX], top = 0.0;
  int i, j, k, piv, fin[PMAX];
  for (i = 0; i < np * np; i++)
    top = sphstab__absmax(top, A[i]);
  memcpy(L, A, (size_t)(np * np) * sizeof *L);
  for (k = 0; k < np; k++) {
    piv = k;
    for (i = k + 1; i < np; i++)
      if (fabs(L[i * np + k]) > fabs(L[piv * np + k]))
        piv = i;
    if (!(fabs(L[piv * np + k]) > 64.0 * (double)np * DBL_EPSILON * top))
      return 0;
    if (piv != k) {
      for (j = 0; j < np; j++) {
        double t = L[k * np + j];
        L[k * np + j] = L[piv * np + j];
        L[piv * np + j] = t;
      }
      for (j = 0; j < nc; j++) {
        double t = X[k * nc + j];
        X[k * nc + j] = X[piv * nc + j];
        X[piv * nc + j] = t;
      }
    }
    for (i = k + 1; i < np; i++) {
      double f = L[i * np + k] / L[k * np + k];
      if (f == 0.0)
        continue;
      for (j = k; j < np; j++)
        L[i * np + j] -= f * L[k * np + j];
      for (j = 0; j < nc; j++)
        X[i * nc + j] -= f * X[k * nc + j];
    }
  }
  /* Back-substitution row by row: each X_kj less L_ki X_ij over i in
   * order.  A zero L_ki subtracts +-0 from a value that is never -0 (the
   * elimination above only subtracts, from unit columns), which leaves it
   * as it is where row i of X is finite (fin[i]), and is skipped there. */
  for (k = np - 1; k >= 0; k--) {
    double *xk = X + k * nc, z = 0.0;
    for (i = k + 1; i < np; i++) {
      double lki = L[k * np + i];
      if (lki == 0.0 && fin[i])
        continue;
      for (j = 0; j < nc; j++)
        xk[j] -= lki * X[i * nc + j];
    }
    for (j = 0; j < nc; j++) {
      xk[j] /= L[k * np + k];
      z += xk[j] - xk[j];
    }
    fin[k] = z == 0.0;
  }
  return 1;
}

/* The smallest dt = 1 / tau over the real positive eigenvalues tau of the
 * m x m matrix G (column-major, overwritten): 2 x 2 in closed form, else
 * by our QR (m <= QMAX <= SPHSTAB__EIGVEC_MAX); HUGE_VAL for none.  1, or
 * 0 where the solver fails. */
typedef char qmax_fits_the_qr[QMAX <= SPHSTAB__EIGVEC_MAX ? 1 : -1];
static int tau_min(int m, double *G, double *dt)
{
  double wr[QMAX], wi[QMAX], best = HUGE_VAL;
  int i;
  if (m == 2) {
    /* tr / 2 +- sqrt(h^2 + G01 G10), h = (G00 - G11) / 2. */
    double h = 0.5 * (G[0] - G[3]), disc = h * h + G[1] * G[2], c = 0.5 * (G[0] + G[3]);
    double sq = sqrt(fabs(disc));
    wr[0] = c + (disc >= 0.0 ? sq : 0.0);
    wr[1] = c - (disc >= 0.0 ? sq : 0.0);
    wi[0] = disc >= 0.0 ? 0.0 : sq;
    wi[1] = -wi[0];
  } else if (sphstab__geev(m, G, wr, wi) != SPHSTAB_OK) {
    return 0;
  }
  for (i = 0; i < m; i++)
    if (wr[i] > 0.0 && fabs(wi[i]) <= 1e-6 * hypot(wr[i], wi[i]))
      best = fmin(best, 1.0 / wr[i]);
  *dt = best;
  return 1;
}

/* The pencil Q0 + dt (Q1 + dt U Vt) (np x np, row-major; U np x s, Vt
 * s x np; s = 0: the leapfrog's T1 + dt T2) through the r rows S where
 * [Q1, U] is not 0, [Q1, U] = P^T [Z1, Z2] (P the rows S of I): with
 * w = dt Vt x and tau = 1 / dt, tau x = -Q0^-1 P^T (Z1 x + Z2 w) and
 * tau w = Vt x, and with y = Z1 x + Z2 w, Y = Q0^-1 P^T (np x r), the
 * nonzero tau are the eigenvalues of
 *
 *   [[-Z1 Y, Z2], [-Vt Y, 0]]     (order r + s: F H's as H F's),
 *
 * r = d(d - 1) for the leapfrog (the pairs of two velocities and of two
 * q: 2 in 2D, 6 in 3D), for KDK np less the d^2 pairs of a velocity and a
 * q (11 + 1 in 2D, 27 + 3 in 3D, where the full matrix had 16 and 39).
 * 1 and *dt (HUGE_VAL: none) where it applies, 0 where Q0 is singular to
 * round-off or the QR fails (for the pencil's solver). */
static int reduced(int np, const double *Q0, const double *Q1, int s, const double *U,
                   const double *Vt, double *dt)
{
  double Y[PMAX * PMAX], G[QMAX * QMAX];
  int S[PMAX], r = 0, m, i, j, k, yfinite = 1;
  for (i = 0; i < np; i++) {
    int nz = 0;
    for (j = 0; j < np; j++)
      nz |= Q1[i * np + j] != 0.0;
    for (j = 0; j < s; j++)
      nz |= U[i * s + j] != 0.0;
    if (nz)
      S[r++] = i;
  }
  *dt = HUGE_VAL;
  if (r == 0)
    return 1;
  m = r + s;
  /* Y = Q0^-1 P^T: the columns S of Q0's inverse (np x r, row-major). */
  memset(Y, 0, (size_t)(np * r) * sizeof *Y);
  for (j = 0; j < r; j++)
    Y[S[j] * r + j] = 1.0;
  if (!solve(np, Q0, r, Y))
    return 0;
  /* The matrix row-major, read column-major: its transpose, the same
   * eigenvalues. */
  memset(G, 0, (size_t)(m * m) * sizeof *G);
  for (i = 0; i < np * r; i++)
    yfinite &= Y[i] - Y[i] == 0.0;
  for (i = 0; i < m; i++) {
    /* Each G_ij = -sum_k row_k Y_kj over k in order, row by row; a row's
     * zeros (the compounds of the sparse step matrices have many) add
     * +-0 to a sum that starts at +0 and so is never -0, which leaves it
     * as it is when Y is finite, and are skipped then. */
    const double *row = i < r ? Q1 + S[i] * np : Vt + (i - r) * np;
    double sum[PMAX];
    for (j = 0; j < r; j++)
      sum[j] = 0.0;
    for (k = 0; k < np; k++) {
      double rk = row[k];
      if (rk == 0.0 && yfinite)
        continue;
      for (j = 0; j < r; j++)
        sum[j] += rk * Y[k * r + j];
    }
    for (j = 0; j < r; j++)
      G[i * m + j] = -sum[j];
  }
  for (i = 0; i < r; i++)
    for (j = 0; j < s; j++)
      G[i * m + r + j] = U[S[i] * s + j];
  return tau_min(m, G, dt);
}

/* The 2 x 2 minors of the r x c row-major X on the pairs of its rows and
 * of its columns (C(r, 2) x C(c, 2), row-major). */
static void minors(int r, int c, const double *X, double *out)
{
  int i, j, k, l, p = 0, nc = c * (c - 1) / 2;
  for (i = 0; i < r; i++)
    for (j = i + 1; j < r; j++, p++) {
      int q = 0;
      for (k = 0; k < c; k++)
        for (l = k + 1; l < c; l++, q++)
          out[p * nc + q] = X[i * c + k] * X[j * c + l] - X[i * c + l] * X[j * c + k];
    }
}

/* The same polynomial (s = 0: the leapfrog's Q0 + dt Q1) as the pencil
 * [[Q0, 0], [0, I]] z = -dt [[Q1, U], [-Vt, 0]] z of order np + s by LAPACK's
 * dggev, where the elimination of reduced() fails; 0 / 0 eigenvalues
 * (a singular pencil) skipped.  SPHSTAB_OK, EDOM or ENOCONV. */
static int pencil_min(int np, const double *Q0, const double *Q1, int s, const double *U,
                      const double *Vt, double *dt)
{
  double a[QMAX * QMAX], b[QMAX * QMAX], wr[QMAX], wi[QMAX], be[QMAX], work[16 * QMAX + 64];
  double an = 0.0, bn = 0.0, best = HUGE_VAL;
  lapack_int info;
  int m = np + s, i, j;
  memset(a, 0, (size_t)(m * m) * sizeof *a);
  memset(b, 0, (size_t)(m * m) * sizeof *b);
  for (i = 0; i < np; i++) {
    for (j = 0; j < np; j++) {
      a[i + j * m] = Q0[i * np + j];
      b[i + j * m] = -Q1[i * np + j];
    }
    for (j = 0; j < s; j++) {
      b[i + (np + j) * m] = -U[i * s + j];
      b[(np + j) + i * m] = Vt[j * np + i];
    }
  }
  for (j = 0; j < s; j++)
    a[(np + j) + (np + j) * m] = 1.0;
  for (i = 0; i < m * m; i++) {
    if (!sphstab__finite(a[i]) || !sphstab__finite(b[i]))
      return SPHSTAB_EDOM;
    an = sphstab__absmax(an, a[i]);
    bn = sphstab__absmax(bn, b[i]);
  }
  info = LAPACKE_dggev_work(LAPACK_COL_MAJOR, 'N', 'N', m, a, m, b, m, wr, wi, be, NULL, 1, NULL, 1,
                            work, (lapack_int)(sizeof work / sizeof work[0]));
  if (info != 0)
    return SPHSTAB_ENOCONV;
  for (i = 0; i < m; i++) {
    double mod = hypot(wr[i], wi[i]), eps = 64.0 * (double)m * DBL_EPSILON;
    if (!(be[i] > eps * bn) && !(mod > eps * an))
      continue;
    if (be[i] > 0.0 && wr[i] > 0.0 && fabs(wi[i]) <= 1e-6 * mod)
      best = fmin(best, wr[i] / be[i]);
  }
  *dt = best;
  return SPHSTAB_OK;
}

int sphstab__pair_limit(const sphstab__integrator_type *it, const sphstab__mode *md, double *limit)
{
  double Rs[9], Ms[9], E1[NMAX * NMAX], K0[NMAX * NMAX], K1[NMAX * NMAX];
  double k0[NMAX] = {0}, one[NMAX] = {0};
  double T[3][PMAX * PMAX];
  double mm = 0.0, rm = 0.0, best;
  int d = md->d, n, np, i, j, p, e, st, low[PMAX];
  for (i = 0; i < d * d; i++) {
    mm = sphstab__absmax(mm, md->Mc[i]);
    rm = sphstab__absmax(rm, md->Rc[i]);
  }
  *limit = HUGE_VAL;
  if (!sphstab__finite(mm) || !sphstab__finite(rm))
    return SPHSTAB_EDOM;
  if (!(rm > 0.0))
    return SPHSTAB_OK; /* no viscosity: the pairs of the waves stay on the circle */
  /* dt = 2^-e tau, 2^e above sqrt|Mc| + |Rc|: an exact scaling. */
  e = sphstab__ilogb(sqrt(mm) + rm) + 1;
  for (i = 0; i < d * d; i++) {
    Rs[i] = sphstab__ldexp(md->Rc[i], -e);
    Ms[i] = sphstab__ldexp(md->Mc[i], -2 * e);
  }
  n = step_matrices(it, d, Rs, Ms, E1, K0, K1);
  np = n * (n - 1) / 2;
  /* T0 = C2(K0) - I (diagonal), T1 = B(K0, K1) - B(I, E1), T2 = C2(K1) - C2(E1). */
  for (i = 0; i < n; i++) {
    k0[i] = K0[i * n + i];
    one[i] = 1.0;
  }
  for (i = 0; i < 3; i++)
    memset(T[i], 0, (size_t)(np * np) * sizeof T[i][0]);
  mixed_diag(n, k0, K1, 1.0, T[1]);
  mixed_diag(n, one, E1, -1.0, T[1]);
  compound(n, K1, 1.0, T[2]);
  compound(n, E1, -1.0, T[2]);
  for (i = 0, p = 0; i < n; i++)
    for (j = i + 1; j < n; j++, p++)
      T[0][p * np + p] = k0[i] * k0[j] - 1.0;
  if (!it->accel) {
    /* Every pair is one of the waves: T^ = T1 + dt T2. */
    if (!reduced(np, T[1], T[2], 0, NULL, NULL, &best) &&
        (st = pencil_min(np, T[1], T[2], 0, NULL, NULL, &best)) != SPHSTAB_OK)
      return st;
  } else {
    /* Q2 = T2 on the pairs with a b, where it is C2(K1) (E1's rows of b
     * are 0), and K1 = P rho (rho its rows of v, which its rows of b
     * repeat): C2(K1) = C2(P) C2(rho) (Cauchy-Binet), of rank d(d - 1)/2. */
    double P[NMAX * 3], U[PMAX * 3], Vt[3 * PMAX];
    int s = d * (d - 1) / 2;
    /* T^ = Q0 + dt Q1 + dt^2 Q2 in place: on a pair of the waves (T0's
     * row 0) T's rows divided by dt, (T1, T2, 0); the others keep theirs. */
    for (p = 0; p < np; p++) {
      low[p] = T[0][p * np + p] == 0.0;
      if (!low[p])
        continue;
      memcpy(T[0] + p * np, T[1] + p * np, (size_t)np * sizeof T[0][0]);
      memcpy(T[1] + p * np, T[2] + p * np, (size_t)np * sizeof T[0][0]);
      memset(T[2] + p * np, 0, (size_t)np * sizeof T[0][0]);
    }
    memset(P, 0, sizeof P);
    for (i = 0; i < d; i++)
      P[i * d + i] = P[(2 * d + i) * d + i] = 1.0;
    minors(n, d, P, U);
    minors(d, n, K1, Vt);
    for (p = 0; p < np; p++)
      for (j = 0; j < s && low[p]; j++)
        U[p * s + j] = 0.0;
    if (!reduced(np, T[0], T[1], s, U, Vt, &best) &&
        (st = pencil_min(np, T[0], T[1], s, U, Vt, &best)) != SPHSTAB_OK)
      return st;
  }
  *limit = best < HUGE_VAL ? sphstab__ldexp(best, -e) : HUGE_VAL;
  return SPHSTAB_OK;
}
