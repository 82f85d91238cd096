/* test_qep.c: the largest root of the hyperbolic quadratic eigenproblem (lib/core/qep.c) against two oracles that do not use it: where Q(mu) stops being positive definite in long double, and LAPACK's dgeev on the companion. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "cases.h" /* tc_random */
#include "check.h"
#include "core/num.h" /* white-box: sphstab__frob */
#include "core/qep.h" /* white-box: sphstab__qep_hyperbolic_max */

/*
 * Q(mu) = mu^2 I + mu B + C, B symmetric, C symmetric negative
 * semidefinite, d = 1..3: the problem the dt limit's crossing of -1 poses
 * (lib/scheme/general.c: B = -(c/4) Rc, C = Mc / 4).  For each problem
 * with an answer mu the test holds
 *
 *   - the bracket: Q((1 + delta) mu) positive definite and Q((1 - delta) mu)
 *     not, both by Cholesky in long double, with delta = TOL n eps kappa:
 *     kappa = (mu^2 + |mu| |B|_F + |C|_F) / (|mu| s) is the root's relative
 *     condition number, s = x^T Q'(mu) x = 2 mu + x^T B x the slope of the
 *     eigenvalue of Q through 0 along its unit null vector x (formed in
 *     long double from Q(mu)'s cofactors), and TOL = 64 the backward-error
 *     constant the library gives its QR (64 n eps, general.c's poly_pass):
 *     the solver is to be as accurate as a backward-stable one;
 *   - LAPACKE_dgeev's largest real eigenvalue of the companion [[0, I],
 *     [-C, -B]] within delta mu plus dgeev's own first-order bound there
 *     (lapack_max: the companion can be far worse conditioned than the
 *     QEP, as where |B| >> |mu|: dgeev is then the less accurate);
 *   - a root within TOL n eps of the problem's scale of 0 taken as 0
 *     (check_answer);
 *   - where the problem is scaled exactly (B by 2^k, C by 2^2k, k = +-300),
 *     the answer scaled by 2^k, bit for bit (the solver scales by powers
 *     of two).
 *
 * The families: generic (B uniform in [-1, 1] times 10^-3..10^3, C = -G
 * G^T); C of rank d - 1 with a zero row and column (a transverse wave of
 * a pressure-free fluid); the library's shape, B = -(c/4) R with R = V^T V
 * nearly diagonal (coupling 10^-10..10^-4) and C diagonal with a zero;
 * nearly double roots (B and C within 10^-6 of multiples of I).  The
 * solver may decline (-1: the caller's QR then decides) but on the first
 * three families it must not: that is the path the dt limit takes.
 * make test: 4000 problems per family and d; --full (make check-deep)
 * 40000. */

#define TOL 64.0
#define NPROB 4000

/* 1 if the long-double Q(mu) = mu^2 I + mu B + C is positive definite. */
static int pd_at(int d, const double *B, const double *C, long double mu)
{
  long double Q[9], L[9] = {0};
  int i, j, k;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      Q[i * d + j] =
          mu * (long double)B[i * d + j] + (long double)C[i * d + j] + (i == j ? mu * mu : 0.0L);
  for (j = 0; j < d; j++) {
    long double s = Q[j * d + j];
    for (k = 0; k < j; k++)
      s -= L[j * 3 + k] * L[j * 3 + k];
    if (!(s > 0.0L))
      return 0;
    L[j * 3 + j] = sqrtl(s);
    for (i = j + 1; i < d; i++) {
      long double t = Q[i * d + j];
      for (k = 0; k < j; k++)
        t -= L[i * 3 + k] * L[j * 3 + k];
      L[i * 3 + j] = t / L[j * 3 + j];
    }
  }
  return 1;
}

/* The unit null vector of the long-double Q(mu): the largest row of its
 * cofactor matrix (d = 3), or the largest of the two rotated rows (d = 2). */
static void null_vector(int d, const double *B, const double *C, long double mu, long double *x)
{
  long double Q[9], n = 0.0L;
  int i, j;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      Q[i * d + j] =
          mu * (long double)B[i * d + j] + (long double)C[i * d + j] + (i == j ? mu * mu : 0.0L);
  if (d == 1) {
    x[0] = 1.0L;
    return;
  }
  if (d == 2) {
    long double a[2] = {-Q[1], Q[0]}, b[2] = {Q[3], -Q[2]};
    int pick = a[0] * a[0] + a[1] * a[1] >= b[0] * b[0] + b[1] * b[1];
    x[0] = pick ? a[0] : b[0];
    x[1] = pick ? a[1] : b[1];
  } else {
    long double best = -1.0L;
    int r, s;
    for (r = 0; r < 3; r++)
      for (s = r + 1; s < 3; s++) {
        const long double *u = Q + 3 * r, *v = Q + 3 * s;
        long double w[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                            u[0] * v[1] - u[1] * v[0]};
        long double m = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        if (m > best) {
          best = m;
          memcpy(x, w, sizeof w);
        }
      }
  }
  for (i = 0; i < d; i++)
    n += x[i] * x[i];
  n = sqrtl(n);
  for (i = 0; i < d; i++)
    x[i] = n > 0.0L ? x[i] / n : (i == 0 ? 1.0L : 0.0L);
}

/* dgeev's largest real eigenvalue of the companion and its error bound
 * there, TOL n eps |A|_F cond (cond = 1 / |y^T x| from dgeev's unit left
 * and right vectors: the first-order bound of a backward-stable solver
 * on the companion, whose conditioning is not the QEP's). */
static double lapack_max(int d, const double *B, const double *C, double *err)
{
  double A[36], wr[6], wi[6], vl[36], vr[36], best = -HUGE_VAL, yx = 0.0;
  int n = 2 * d, i, j, at = 0;
  memset(A, 0, sizeof A);
  for (i = 0; i < d; i++) {
    A[i * n + d + i] = 1.0;
    for (j = 0; j < d; j++) {
      A[(d + i) * n + j] = -C[i * d + j];
      A[(d + i) * n + d + j] = -B[i * d + j];
    }
  }
  *err = TOL * n * DBL_EPSILON * sphstab__frob(n, A);
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'V', 'V', n, A, n, wr, wi, vl, n, vr, n) != 0)
    return NAN;
  for (i = 0; i < n; i++)
    if (wi[i] == 0.0 && wr[i] > best) {
      best = wr[i];
      at = i;
    }
  for (i = 0; i < n; i++)
    yx += vl[i * n + at] * vr[i * n + at];
  *err /= fabs(yx);
  return best;
}

/* The largest |mu - dgeev's| / |mu| of a family's roots away from 0
 * (printed: how far the companion's solver is from the root that the
 * long-double bracket holds). */
static double dgeev_worst;

/* The checks of one problem with answer mu ("what" names it).  A root
 * within TOL n eps of the scale |B|_F + sqrt|C|_F of 0 (an exact zero
 * root, as where C has a zero row and column that B does not couple) has
 * no relative accuracy: Q positive definite above it by that much. */
static void check_answer(int d, const double *B, const double *C, double mu, const char *what,
                         int k)
{
  long double x[3], xb = 0.0L, s, kappa, delta;
  double err, ref = lapack_max(d, B, C, &err);
  double zero = TOL * 2 * d * DBL_EPSILON * (sphstab__frob(d, B) + sqrt(sphstab__frob(d, C)));
  int i, j;
  if (fabs(mu) <= zero) {
    check_true(pd_at(d, B, C, (long double)mu + zero),
               "%s %d: Q positive definite above the zero root %.3g", what, k, mu);
    check_abs(mu, ref, zero + err, "%s %d: a zero root against dgeev", what, k);
    return;
  }
  null_vector(d, B, C, mu, x);
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      xb += x[i] * (long double)B[i * d + j] * x[j];
  s = 2.0L * mu + xb;
  kappa = ((long double)mu * mu + fabsl(mu) * sphstab__frob(d, B) + sphstab__frob(d, C)) /
          (fabsl(mu) * s);
  delta = TOL * 2 * d * DBL_EPSILON * kappa;
  check_true(s > 0.0L, "%s %d: the slope at the largest root is positive", what, k);
  check_true(pd_at(d, B, C, mu * (1.0L + delta)), "%s %d: Q positive definite above mu = %.17g",
             what, k, mu);
  check_true(!pd_at(d, B, C, mu * (1.0L - delta)),
             "%s %d: Q not positive definite below mu = %.17g (delta %.3Lg)", what, k, mu, delta);
  check_abs(mu, ref, (double)(delta * fabsl(mu)) + err, "%s %d: against dgeev", what, k);
  if (fabs(mu - ref) > dgeev_worst * fabs(mu))
    dgeev_worst = fabs(mu - ref) / fabs(mu);
}

/* One random problem of family fam (0 generic, 1 C of rank d - 1, 2 the
 * library's shape, 3 nearly double roots). */
static void problem(int fam, int d, unsigned long long *st, double *B, double *C)
{
  double G[9], sb = pow(10.0, 6.0 * tc_random(st) - 3.0);
  int i, j, k;
  for (i = 0; i < 9; i++)
    G[i] = 2.0 * tc_random(st) - 1.0;
  if (fam == 1)
    for (j = 0; j < d; j++)
      G[(d - 1) * d + j] = 0.0; /* row d - 1 of G zero: C's last row and column */
  for (i = 0; i < d; i++)
    for (j = 0; j <= i; j++) {
      double c = 0.0, b = sb * (2.0 * tc_random(st) - 1.0);
      for (k = 0; k < d; k++)
        c += G[i * d + k] * G[j * d + k];
      B[i * d + j] = B[j * d + i] = b;
      C[i * d + j] = C[j * d + i] = -c;
    }
  if (fam == 2) {
    double cpl = pow(10.0, -10.0 + 6.0 * tc_random(st));
    for (i = 0; i < d; i++)
      for (j = 0; j < d; j++) {
        B[i * d + j] = i == j ? -0.5 * sb * (0.1 + tc_random(st)) : -0.5 * sb * cpl * tc_random(st);
        C[i * d + j] = i == j && i < d - 1 ? -(0.1 + tc_random(st)) : 0.0;
      }
    for (i = 0; i < d; i++)
      for (j = 0; j < i; j++)
        B[j * d + i] = B[i * d + j];
  }
  if (fam == 3) {
    double b0 = -sb * (0.1 + tc_random(st)), c0 = -(0.1 + tc_random(st));
    for (i = 0; i < d; i++)
      for (j = 0; j <= i; j++) {
        B[i * d + j] = B[j * d + i] = (i == j ? b0 : 0.0) + 1e-6 * b0 * (2.0 * tc_random(st) - 1.0);
        C[i * d + j] = C[j * d + i] = (i == j ? c0 : 0.0) - 1e-6 * c0 * tc_random(st) * (i == j);
      }
  }
}

int main(int argc, char **argv)
{
  static const char *fams[4] = {"generic", "C of rank d - 1", "the library's shape",
                                "nearly double roots"};
  unsigned long long st = 12345;
  int fam, d, k, nprob = check_tier(argc, argv) == CHECK_FULL ? 10 * NPROB : NPROB;
  for (fam = 0; fam < 4; fam++) {
    char name[160];
    int declined = 0;
    snprintf(name, sizeof name,
             "hyperbolic QEP, %s: the largest root bracketed in long double and against dgeev",
             fams[fam]);
    test_begin(name);
    dgeev_worst = 0.0;
    for (d = 1; d <= 3; d++)
      for (k = 0; k < nprob; k++) {
        double B[9], C[9], mu;
        problem(fam, d, &st, B, C);
        if (sphstab__qep_hyperbolic_max(d, B, C, &mu) != 0) {
          declined++;
          continue;
        }
        check_answer(d, B, C, mu, fams[fam], k);
      }
    if (fam < 3)
      check_int(declined, 0, "%s: problems declined", fams[fam]);
    snprintf(name, sizeof name,
             "hyperbolic QEP, %s: the largest root bracketed in long double and against dgeev "
             "(%d of %d declined; dgeev off by up to %.2g relative)",
             fams[fam], declined, 3 * nprob, dgeev_worst);
    test_end();
  }

  test_begin("hyperbolic QEP: exact scaling by 2^+-300, zero and non-finite input, d out of range");
  for (d = 1; d <= 3; d++)
    for (k = 0; k < 200; k++) {
      double B[9], C[9], Bs[9], Cs[9], mu, ms;
      int e, i;
      problem(k % 3, d, &st, B, C);
      if (sphstab__qep_hyperbolic_max(d, B, C, &mu) != 0)
        continue;
      for (e = -300; e <= 300; e += 600) {
        for (i = 0; i < d * d; i++) {
          Bs[i] = ldexp(B[i], e);
          Cs[i] = ldexp(C[i], 2 * e);
        }
        check_true(sphstab__qep_hyperbolic_max(d, Bs, Cs, &ms) == 0 && ms == ldexp(mu, e),
                   "d %d problem %d scaled by 2^%d: %.17g against %.17g", d, k, e, ms,
                   ldexp(mu, e));
      }
    }
  {
    double Z[9] = {0}, N[9] = {0}, mu = 1.0;
    check_true(sphstab__qep_hyperbolic_max(3, Z, Z, &mu) == 0 && mu == 0.0, "B = C = 0: mu 0");
    N[4] = NAN;
    check_int(sphstab__qep_hyperbolic_max(3, N, Z, &mu), -1, "a NaN in B");
    N[4] = -INFINITY;
    check_int(sphstab__qep_hyperbolic_max(3, Z, N, &mu), -1, "an infinity in C");
    check_int(sphstab__qep_hyperbolic_max(0, Z, Z, &mu), -1, "d 0");
    check_int(sphstab__qep_hyperbolic_max(4, Z, Z, &mu), -1, "d 4");
  }
  test_end();
  return check_summary();
}
