/* semierr.c: how far each semi-discrete root of the general path can be from the root of the mode's exact matrices: what the verdict's round-off rule compares a rate with. */
#include <float.h>
#include <math.h>

#include "core/num.h"
#include "scheme/integrators.h"

/*
 * A root omega of p(omega) = det Q(omega), Q(omega) = omega^2 I +
 * omega Rc - Mc, is computed from matrices that are not exact: M (so Mc)
 * is known to its round-off bound tol (the rounding of the lattice sums:
 * a perturbation of norm tol), and the companion solver is backward
 * stable, 64 n eps (n = 2 d) of its pencil, whose coefficients
 * poly_pass scales to |P_k| sigma^(2 - k) <= 1 with sigma the roots'
 * scale sqrt|Mc| + |Rc| (largest entries): an error of
 * 64 n eps (sqrt d + 2 d) (sigma^2 + sigma |omega| + |omega|^2) in
 * Q(omega), |companion|_F <= sqrt d + 2 d.  So the computed omega is a
 * root of det(Q(omega) + E) with |E|_F <= delta, the sum of the two.
 *
 * Method: a perturbation E changes p(omega) by at most
 *   dp = |adj Q(omega)|_F delta + sum_{k >= 2} C(d, k) |Q|_F^(d-k) delta^k
 * (the first-order term is tr(adj Q E); each of the C(d, k) terms with
 * k columns of E is below |E|_F^k |Q|_F^(d-k), Hadamard), and the root
 * moves to where |p'| x + |p''| x^2 / 2 reaches dp (p's Taylor series to
 * second order, in jets of Q's entries):
 *   err = 2 dp / (|p'| + sqrt(|p'|^2 + 2 |p''| dp)).
 * For a simple root that is the first-order bound |y| |x| delta /
 * |y^H Q'(omega) x| (adj Q = c x y^H, tr(adj Q Q') = p'); at a double
 * root (p' = 0) it is sqrt(2 dp / |p''|), the splitting of a Jordan block.
 * Accuracy: a bound to second order in the displacement, so it holds
 * while err is small against the distance to the roots not counted (a
 * triple root's cube root is not); the inputs are scaled by a power of 2
 * near sigma, so nothing overflows.  Special cases: a zero pencil gives
 * err 0 (its roots are exact zeros); err may be +inf (p' = p'' = 0).
 */

typedef struct {
  double re[3], im[3]; /* c0 + c1 h + c2 h^2 */
} jet;

static jet jmul(const jet *a, const jet *b)
{
  jet c;
  int k, i;
  for (k = 0; k < 3; k++) {
    c.re[k] = c.im[k] = 0.0;
    for (i = 0; i <= k; i++) {
      c.re[k] += a->re[i] * b->re[k - i] - a->im[i] * b->im[k - i];
      c.im[k] += a->re[i] * b->im[k - i] + a->im[i] * b->re[k - i];
    }
  }
  return c;
}

/* a b - c e (truncated jets). */
static jet jdet2(const jet *a, const jet *b, const jet *c, const jet *e)
{
  jet x = jmul(a, b), y = jmul(c, e);
  int k;
  for (k = 0; k < 3; k++) {
    x.re[k] -= y.re[k];
    x.im[k] -= y.im[k];
  }
  return x;
}

/* |c0|^2 of jet a. */
static double abs2(const jet *a) { return a->re[0] * a->re[0] + a->im[0] * a->im[0]; }

/* The error bound of the root (wr, wi) of md's pencil, as above. */
static double root_err(const sphstab__mode *md, double wr, double wi)
{
  jet q[9], det, t;
  double mm = 0.0, rm = 0.0, sig, delta, s, sr, si, qn = 0.0, an = 0.0, dp, p1, p2;
  int d = md->d, i, j, e;
  for (i = 0; i < d * d; i++) {
    mm = sphstab__absmax(mm, md->Mc[i]);
    rm = sphstab__absmax(rm, md->Rc[i]);
  }
  sig = sqrt(mm) + rm;
  if (!(sig > 0.0))
    return 0.0;
  e = sphstab__ilogb(sig);
  s = sphstab__ldexp(1.0, -e); /* the unit: omega s, Rc s and Mc s^2 are of order 1 */
  sr = wr * s;
  si = wi * s;
  sig *= s;
  delta = md->tol * s * s + 64.0 * 2.0 * d * DBL_EPSILON * (sqrt((double)d) + 2.0 * d) *
                                (sig * sig + sig * sqrt(sr * sr + si * si) + sr * sr + si * si);
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++) {
      jet *x = &q[i * d + j];
      double r = md->Rc[i * d + j] * s, m = md->Mc[i * d + j] * s * s, id = i == j ? 1.0 : 0.0;
      x->re[0] = id * (sr * sr - si * si) + sr * r - m;
      x->im[0] = id * 2.0 * sr * si + si * r;
      x->re[1] = 2.0 * id * sr + r;
      x->im[1] = 2.0 * id * si;
      x->re[2] = id;
      x->im[2] = 0.0;
      qn += abs2(x);
    }
  qn = sqrt(qn);
  if (d == 2) {
    det = jdet2(&q[0], &q[3], &q[1], &q[2]);
    an = qn; /* adj of a 2 x 2 has its entries */
    dp = an * delta + delta * delta;
  } else {
    /* Cofactors along the first row, and every 2 x 2 minor for adj. */
    jet c;
    int k;
    for (k = 0; k < 3; k++)
      det.re[k] = det.im[k] = 0.0;
    for (j = 0; j < 3; j++) {
      int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c = jdet2(&q[3 + j1], &q[6 + j2], &q[3 + j2], &q[6 + j1]);
      t = jmul(&q[j], &c);
      for (k = 0; k < 3; k++) {
        det.re[k] += t.re[k];
        det.im[k] += t.im[k];
      }
    }
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) {
        int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        c = jdet2(&q[i1 * 3 + j1], &q[i2 * 3 + j2], &q[i1 * 3 + j2], &q[i2 * 3 + j1]);
        an += abs2(&c);
      }
    an = sqrt(an);
    dp = an * delta + 3.0 * qn * delta * delta + delta * delta * delta;
  }
  /* (Of order 1 or below in these units: no hypot needed.) */
  p1 = sqrt(det.re[1] * det.re[1] + det.im[1] * det.im[1]);
  p2 = 2.0 * sqrt(det.re[2] * det.re[2] + det.im[2] * det.im[2]);
  return sphstab__ldexp(2.0 * dp / (p1 + sqrt(p1 * p1 + 2.0 * p2 * dp)), e);
}

void sphstab__semi_errors(const sphstab__mode *md, const double *wr, const double *wi, double *err)
{
  int i;
  for (i = 0; i < 2 * md->d; i++)
    err[i] = i > 0 && wi[i] < 0.0 && wr[i] == wr[i - 1] && wi[i] == -wi[i - 1]
                 ? err[i - 1] /* a conjugate's bound is its partner's */
                 : root_err(md, wr[i], wi[i]);
}
