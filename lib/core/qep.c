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
 * can do so only by rounding: mu' is taken where it is within 8 eps mu of
 * the secant root of f between mu and mu' (the last step lands on the root
 * to within its rounding: f(mu') is round-off beside f(mu)), mu where
 * Q(mu) is singular to working precision (|Q|_F |Q^-1|_F above 1 / (1024
 * eps): its smallest eigenvalue is within round-off of 0, as close as the
 * data decide); otherwise the caller's companion QR decides.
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

/* Q's inverse (d x d, row-major, symmetric; d a constant where inlined)
 * into Qi; -1 if Q is not positive definite as computed (its leading
 * minors, Sylvester's test); the inverse its cofactors over the
 * determinant. */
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
  if (d == 3) {
    /* The cofactors of the symmetric Q; positive definite by its leading
     * minors. */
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
  if (!(Q[0] > 0.0)) /* d = 1 */
    return -1;
  Qi[0] = 1.0 / Q[0];
  return 0;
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

/* The determinant of the d x d Q (row-major; d a constant where inlined). */
static SPHSTAB__INLINE double det(int d, const double *Q)
{
  if (d == 1)
    return Q[0];
  if (d == 2)
    return Q[0] * Q[3] - Q[1] * Q[2];
  return Q[0] * (Q[4] * Q[8] - Q[5] * Q[7]) - Q[1] * (Q[3] * Q[8] - Q[5] * Q[6]) +
         Q[2] * (Q[3] * Q[7] - Q[4] * Q[6]);
}

static double frob(int n, const double *a)
{
  double s = 0.0;
  int i;
  for (i = 0; i < n; i++)
    s += a[i] * a[i];
  return sqrt(s);
}

/* Laguerre's iteration on the scaled b, c from x (Q(x) = Q, Qi its
 * inverse, positive definite); d a constant where inlined.  0 with *root,
 * -1 to leave it to the caller. */
static SPHSTAB__INLINE int laguerre(int d, const double *b, const double *c, double x, double u,
                                    double *Q, double *Qi, double *root)
{
  int n = 2 * d, i, j, k, it;
  for (it = 0; it < 64; it++) {
    double A[9], Qn[9], Qin[9], G = 0.0, T2 = 0.0, ti = 0.0, disc, step, xb;
    for (i = 0; i < d; i++)
      for (j = 0; j < d; j++) {
        double s = 2.0 * x * Qi[i * d + j];
        for (k = 0; k < d; k++)
          s += Qi[i * d + k] * b[k * d + j];
        A[i * d + j] = s;
      }
    for (i = 0; i < d; i++) {
      G += A[i * d + i];
      ti += Qi[i * d + i];
      for (j = 0; j < d; j++)
        T2 += A[i * d + j] * A[j * d + i];
    }
    disc = (double)(n - 1) * ((double)n * (T2 - 2.0 * ti) - G * G);
    step = (double)n / (G + sqrt(fmax(disc, 0.0)));
    if (!(step > 0.0) || !sphstab__finite(step))
      return -1;
    if (step <= 4.0 * DBL_EPSILON * x) {
      *root = x - step;
      return 0;
    }
    if (q_inverse(d, b, c, x - step, Qn, Qin) != 0) {
      /* Crossed by rounding (above): f(x) > 0, f(x - step) <= 0 but for
       * noise. */
      double f0 = det(d, Q), f1 = det(d, Qn);
      if (step <= 1024.0 * DBL_EPSILON * x) {
        double t = f0 > 0.0 && f1 < 0.0 ? f0 / (f0 - f1) : 1.0;
        *root = x - t * step;
        return 0;
      }
      /* Else on from just above the landing point, by the step's
       * rounding (a few eps of x, and of the step times Q(x)'s condition
       * number: G and H are that accurate), where Q is positive definite
       * again. */
      xb = x - step + 64.0 * DBL_EPSILON * (x + frob(d * d, Q) * frob(d * d, Qi) * step);
      if (xb < x && q_inverse(d, b, c, xb, Qn, Qin) == 0) {
        x = xb;
        for (i = 0; i < d * d; i++) {
          Q[i] = Qn[i];
          Qi[i] = Qin[i];
        }
        continue;
      }
      if (frob(d * d, Q) * frob(d * d, Qi) * 1024.0 * DBL_EPSILON >= 1.0) {
        *root = x;
        return 0;
      }
      return -1;
    }
    x -= step;
    for (i = 0; i < d * d; i++) {
      Q[i] = Qn[i];
      Qi[i] = Qin[i];
    }
    if (x < 0x1p-40 * u)
      return -1;
  }
  return -1;
}

int sphstab__qep_hyperbolic_max(int d, const double *B, const double *C, double *mu)
{
  double b[9], c[9], Q[9], Qi[9], top = 0.0, beta, gamma, sq, u, x, root;
  int i, j, e;
  if (d < 1 || d > 3)
    return -1;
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
  if (top == 0.0) {
    *mu = 0.0;
    return 0;
  }
  e = sphstab__ilogb(top);
  for (i = 0; i < d * d; i++) {
    b[i] = sphstab__ldexp(b[i], -e);
    c[i] = sphstab__ldexp(c[i], -2 * e);
  }
  if (d == 1 && c[0] > 0.0)
    return -1;
  /* p+ grows with -b(x) and -c(x), which Gershgorin's discs bound. */
  beta = gamma = -HUGE_VAL;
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
  u = beta >= 0.0 ? 0.5 * (beta + sq) : 2.0 * gamma / (sq - beta);
  if (u == 0.0) {
    *mu = 0.0; /* p+ >= 0 (c <= 0), and at most 0 */
    return 0;
  }
  x = u * (1.0 + 0x1p-10);
  if (d == 1) {
    root = u; /* the scalar quadratic's larger root, without cancellation */
  } else if (q_inverse(d, b, c, x, Q, Qi) != 0) {
    return -1;
  } else if ((d == 2 ? laguerre(2, b, c, x, u, Q, Qi, &root)
                     : laguerre(3, b, c, x, u, Q, Qi, &root)) != 0) {
    return -1;
  }
  *mu = sphstab__ldexp(root, e);
  return 0;
}
