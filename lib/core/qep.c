/* qep.c: the largest eigenvalue of a small hyperbolic quadratic eigenproblem mu^2 I + mu B + C (B, C symmetric, C <= 0), by Laguerre's iteration on det Q(mu) from above. */
#include <float.h>
#include <math.h>

#include "core/num.h"
#include "core/qep.h"

/*
 * docs/theory.md, "The dt limit on the general path".  For every unit x,
 * x^T Q(mu) x = mu^2 + b(x) mu + c(x) with b = x^T B x and c = x^T C x <=
 * 0 has two real roots p-(x) <= 0 <= p+(x): Q is hyperbolic, its 2d
 * eigenvalues are real, the largest is the maximum of p+ over x, and
 * Q(mu) is positive definite above it.  So f(mu) = det Q(mu), a
 * polynomial of degree n = 2d with real roots only, is positive right of
 * the largest, and Laguerre's iteration started there,
 *
 *   mu' = mu - n / (G + sqrt((n - 1) (n H - G^2))),
 *   G = f'/f = tr(Q^-1 Q'),  H = G^2 - f''/f = tr((Q^-1 Q')^2) - 2 tr(Q^-1)
 *
 * (Q' = 2 mu I + B, Q'' = 2 I), decreases to it without passing it,
 * cubically near a simple root.  Q^-1 comes from Q's cofactors over its
 * determinant, and Q's leading minors, all positive, are the test that mu
 * is still above every eigenvalue.  It stops at a step below
 * 4 eps mu.  A step that crosses the root (Q(mu') not positive definite)
 * can do so only by rounding (crossed, below): a step below 1024 eps mu
 * brackets the root, taken at the secant point of f in [mu', mu]; a
 * longer one is taken back by its own rounding error (64 eps of mu and
 * of the step times Q(mu)'s condition number) and the iteration goes on
 * from there; where even that point is below the root, mu is taken if
 * Q(mu) is singular to working precision (|Q|_F |Q^-1|_F above 1 / (1024
 * eps): its smallest eigenvalue is within round-off of 0, as close as the
 * data decide), else the caller's companion QR decides.  d = 1 takes no
 * iteration: the start below is the scalar quadratic's root.
 *
 * The start: p+(x) grows with -b(x) and -c(x), so u = p+ of beta and
 * gamma, the largest ends of Gershgorin's discs of -B and -C, bounds every
 * root (tight where B and C are nearly diagonal, as the modes' are), and
 * the iteration starts at u (1 + 2^-10).  Scaling: mu = 2^e nu with 2^e
 * the larger of |B| and sqrt|C| (exact), so that u is of order 1 at most.
 * A root below 2^-40 u (a spectrum whose largest eigenvalue is far below
 * its scale: slow steps on a nearly zero root) is left to the caller, as
 * is one that needs more than 64 steps.
 */

/* Q's inverse (d x d, d = 2 or 3, row-major, symmetric; d a constant
 * where inlined) into Qi; -1 if Q is not positive definite as computed
 * (its leading minors, Sylvester's test); the inverse its cofactors over
 * the determinant. */
static SPHSTAB__INLINE int spd_inverse(int d, const double *Q, double *Qi)
{
  if (d == 2) {
    double det = Q[0] * Q[3] - Q[1] * Q[2];
    if (!(Q[0] > 0.0) || !(det > 0.0))
      return -1;
    Qi[0] = Q[3] / det;
    Qi[3] = Q[0] / det;
    Qi[1] = Qi[2] = -Q[1] / det;
    return 0;
  }
  {
    /* d = 3: the cofactors of the symmetric Q. */
    double c00 = Q[4] * Q[8] - Q[5] * Q[5], c01 = Q[2] * Q[5] - Q[1] * Q[8];
    double c02 = Q[1] * Q[5] - Q[2] * Q[4], c11 = Q[0] * Q[8] - Q[2] * Q[2];
    double c12 = Q[1] * Q[2] - Q[0] * Q[5], c22 = Q[0] * Q[4] - Q[1] * Q[1];
    double det = Q[0] * c00 + Q[1] * c01 + Q[2] * c02, r;
    if (!(Q[0] > 0.0) || !(c22 > 0.0) || !(det > 0.0))
      return -1;
    r = 1.0 / det;
    Qi[0] = c00 * r;
    Qi[4] = c11 * r;
    Qi[8] = c22 * r;
    Qi[1] = Qi[3] = c01 * r;
    Qi[2] = Qi[6] = c02 * r;
    Qi[5] = Qi[7] = c12 * r;
    return 0;
  }
}

/* Q(mu) = mu^2 I + mu b + c, then its inverse: -1 unless positive definite. */
static SPHSTAB__INLINE int q_inverse(int d, const double *b, const double *c, double mu, double *Q,
                                     double *Qi)
{
  int i;
  for (i = 0; i < d * d; i++)
    Q[i] = mu * b[i] + c[i];
  for (i = 0; i < d; i++)
    Q[i * d + i] += mu * mu;
  return spd_inverse(d, Q, Qi);
}

/* The determinant of the d x d Q (d = 2 or 3, row-major; d a constant
 * where inlined). */
static SPHSTAB__INLINE double determinant(int d, const double *Q)
{
  return d == 2 ? Q[0] * Q[3] - Q[1] * Q[2] : sphstab__det3(Q);
}

/* Laguerre's step at x from Q(x)'s inverse Qi (d a constant where
 * inlined): n / (G + sqrt((n - 1) (n H - G^2))); not positive or not
 * finite where rounding has broken the iteration. */
static SPHSTAB__INLINE double laguerre_step(int d, const double *b, double x, const double *Qi)
{
  double A[9], G = 0.0, T2 = 0.0, ti = 0.0, disc;
  int n = 2 * d, i, j, k;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++) {
      double s = 2.0 * x * Qi[i * d + j];
      for (k = 0; k < d; k++)
        s += Qi[i * d + k] * b[k * d + j];
      A[i * d + j] = s; /* Q^-1 Q' */
    }
  for (i = 0; i < d; i++) {
    G += A[i * d + i];
    ti += Qi[i * d + i];
    for (j = 0; j < d; j++)
      T2 += A[i * d + j] * A[j * d + i];
  }
  disc = (double)(n - 1) * ((double)n * (T2 - 2.0 * ti) - G * G);
  return (double)n / (G + sqrt(disc > 0.0 ? disc : 0.0));
}

/* |a|_F of n entries, unscaled: the scaled problem's Q is of order 1,
 * and Q^-1 grows to about 1 / eps of that near a root, far from where the
 * squares overflow, so that sphstab__frob's scaling is not needed on this
 * hot path. */
static double frob(int n, const double *a)
{
  double s = 0.0;
  int i;
  for (i = 0; i < n; i++)
    s += a[i] * a[i];
  return sqrt(s);
}

/* A step from x to x - step that crossed the root (Q(x - step) = Qn not
 * positive definite; Q = Q(x), Qi its inverse): 0 with *root, 1 with *xb
 * the point just above the landing one to go on from (Qn, Qin its Q and
 * inverse), -1 to leave it to the caller (above). */
static SPHSTAB__INLINE int crossed(int d, const double *b, const double *c, double x, double step,
                                   const double *Q, const double *Qi, double *Qn, double *Qin,
                                   double *xb, double *root)
{
  double f0 = determinant(d, Q), f1 = determinant(d, Qn), cond = frob(d * d, Q) * frob(d * d, Qi);
  if (step <= 1024.0 * DBL_EPSILON * x) {
    /* The root within [x - step, x]: the secant's point there. */
    *root = x - (f0 > 0.0 && f1 < 0.0 ? f0 / (f0 - f1) : 1.0) * step;
    return 0;
  }
  /* The step's rounding: a few eps of x, and of the step times Q(x)'s
   * condition number (G and H are that accurate). */
  *xb = x - step + 64.0 * DBL_EPSILON * (x + cond * step);
  if (*xb < x && q_inverse(d, b, c, *xb, Qn, Qin) == 0)
    return 1;
  if (cond * 1024.0 * DBL_EPSILON >= 1.0) {
    *root = x; /* Q(x) singular to working precision */
    return 0;
  }
  return -1;
}

/* Laguerre's iteration on the scaled b, c from x (Q(x) = Q, Qi its
 * inverse, positive definite) down to the largest root; d a constant
 * where inlined.  0 with *root, -1 to leave it to the caller. */
static SPHSTAB__INLINE int laguerre(int d, const double *b, const double *c, double x, double u,
                                    double *Q, double *Qi, double *root)
{
  int i, it;
  for (it = 0; it < 64; it++) {
    double Qn[9], Qin[9], step = laguerre_step(d, b, x, Qi), xn = x - step;
    if (!(step > 0.0) || !sphstab__finite(step))
      return -1;
    if (step <= 4.0 * DBL_EPSILON * x) {
      *root = xn;
      return 0;
    }
    if (q_inverse(d, b, c, xn, Qn, Qin) != 0) {
      int st = crossed(d, b, c, x, step, Q, Qi, Qn, Qin, &xn, root);
      if (st <= 0)
        return st;
    }
    x = xn;
    for (i = 0; i < d * d; i++) {
      Q[i] = Qn[i];
      Qi[i] = Qin[i];
    }
    if (x < 0x1p-40 * u)
      return -1;
  }
  return -1;
}

/* b, c: the symmetric parts of B and C over 2^e and 2^2e, 2^e the larger
 * of |B| and sqrt|C| entrywise.  -1 (a non-finite entry), 1 (B = C = 0)
 * or 0. */
static int scaled(int d, const double *B, const double *C, double *b, double *c, int *e)
{
  double top = 0.0;
  int i, j;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++) {
      b[i * d + j] = 0.5 * (B[i * d + j] + B[j * d + i]);
      c[i * d + j] = 0.5 * (C[i * d + j] + C[j * d + i]);
      if (!sphstab__finite(b[i * d + j]) || !sphstab__finite(c[i * d + j]))
        return -1;
      if (fabs(b[i * d + j]) > top)
        top = fabs(b[i * d + j]);
      if (sqrt(fabs(c[i * d + j])) > top)
        top = sqrt(fabs(c[i * d + j]));
    }
  if (top == 0.0)
    return 1;
  *e = sphstab__ilogb(top);
  for (i = 0; i < d * d; i++) {
    b[i] = sphstab__ldexp(b[i], -*e);
    c[i] = sphstab__ldexp(c[i], -2 * *e);
  }
  return 0;
}

/* The bound u >= p+(x) for every x: p+ of beta and gamma, the largest
 * ends of Gershgorin's discs of -b and -c (p+ grows with -b(x) and
 * -c(x)), formed without cancellation. */
static double upper_bound(int d, const double *b, const double *c)
{
  double beta = -HUGE_VAL, gamma = -HUGE_VAL, sq;
  int i, j;
  for (i = 0; i < d; i++) {
    double rb = -b[i * d + i], rc = -c[i * d + i];
    for (j = 0; j < d; j++)
      if (j != i) {
        rb += fabs(b[i * d + j]);
        rc += fabs(c[i * d + j]);
      }
    beta = rb > beta ? rb : beta;
    gamma = rc > gamma ? rc : gamma;
  }
  gamma = gamma > 0.0 ? gamma : 0.0;
  sq = sqrt(beta * beta + 4.0 * gamma);
  return beta >= 0.0 ? 0.5 * (beta + sq) : 2.0 * gamma / (sq - beta);
}

int sphstab__qep_hyperbolic_max(int d, const double *B, const double *C, double *mu)
{
  double b[9], c[9], Q[9], Qi[9], u, root;
  int e = 0, st;
  if (d < 1 || d > 3 || (st = scaled(d, B, C, b, c, &e)) < 0 || (d == 1 && c[0] > 0.0))
    return -1;
  u = st == 1 ? 0.0 : upper_bound(d, b, c);
  if (u == 0.0) {
    *mu = 0.0; /* p+ >= 0 (c <= 0), and at most 0 */
    return 0;
  }
  root = u; /* d = 1: the scalar quadratic's larger root */
  if (d > 1) {
    double x = u * (1.0 + 0x1p-10);
    if (q_inverse(d, b, c, x, Q, Qi) != 0)
      return -1;
    st = d == 2 ? laguerre(2, b, c, x, u, Q, Qi, &root) : laguerre(3, b, c, x, u, Q, Qi, &root);
    if (st != 0)
      return -1;
  }
  *mu = sphstab__ldexp(root, e);
  return 0;
}
