/* oracle_stress.h: a planned long-double oracle of THEORY.md section 4 with error bounds, for the stress sweeps. */
#ifndef SPHSTAB_ORACLE_STRESS_H
#define SPHSTAB_ORACLE_STRESS_H

#include <complex.h>
#include <float.h>
#include <math.h>

#include "sphstab.h"

/*
 * tests/oracle.h recomputes everything per call and forms 1 - cos(j theta)
 * directly, which loses all digits as theta -> 0.  This oracle stores the
 * shells once and works in long double (64-bit significand on x86-64) with:
 *
 *   - W_j, W'_j, W''_j = C_1 f(q_j) / h^(1,2,3) with q_j = (j dx) / h formed
 *     in double exactly as the library forms it (so that both agree on which
 *     shells are inside the support, which matters for the Gaussian and the
 *     quadratic, whose f'' does not vanish at the edge), f from
 *     sphstab_kernel_eval at h = 1 (the kernel table is tested on its own in
 *     test_kernels.c); the powers of h are applied in long double;
 *   - 1 - cos(j theta) as 2 sin^2(j theta / 2) and sin(j theta) by sinl, per
 *     shell, with no recurrence;
 *   - the roots of lambda^2 - 2B lambda + C from the shifted polynomial
 *     mu^2 - 2 beta mu - s dt^2 (mu = lambda - 1, an exact rewrite) by the
 *     stable quadratic formula, D = s dt^2 + beta^2 (paper Eq. A.50).
 *
 * It also carries an error model of the library's double-precision results,
 * used by the stress tests to bound the comparisons (each bound is derived
 * where it is defined).
 */

#define OX_EPS ((long double)DBL_EPSILON)
#define OX_MAXN 256
#define OX_PI 3.141592653589793238462643383279502884L
#define OX_I ((long double complex)I) /* I is a float complex */

typedef struct {
  int n;
  long double w[OX_MAXN + 1], w1[OX_MAXN + 1], w2[OX_MAXN + 1]; /* index j, w[0] = W(0) */
  long double m, dx, h, rho0, K, alpha, eps, dt;
  long double rho, T, c, g, cT, cb, aK, aP, aV;
  long double erho; /* relative error bound of the library's uniform density */
  long double dT;   /* absolute error bound of the library's T */
  int density;
} ox_scene;

/* Plan the oracle for p (dim 1) with the shells j = 1..nmax (at most
 * OX_MAXN); 0 if it cannot.  A shell with q_j > kappa contributes zeros,
 * one on the edge (j within 4 eps of kappa h/dx) half its inner limits
 * (the library's edge convention).  (The library counts shells as floor(kappa h/dx) with h/dx
 * rounded, which can differ from j dx <= kappa h by a shell within an ulp
 * of the support edge; the stress test checks that this is the only way the count
 * differs, and passes the library's count here so that both sum the same
 * shells.) */
static inline int ox_init(ox_scene *o, const sphstab_params *p, int nmax)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_find("cubic");
  long double b = 0;
  double f[3];
  int j;
  o->m = (long double)p->mass;
  o->dx = (long double)p->dx;
  o->h = (long double)p->h;
  o->rho0 = (long double)p->rho0;
  o->K = (long double)p->bulk_modulus;
  o->alpha = (long double)p->alpha;
  o->eps = (long double)p->epsilon;
  o->dt = (long double)p->dt;
  /* SPHSTAB_DENSITY_DEFAULT as analysis.h resolves it (the sweeps are 1D) */
  o->density = p->density == SPHSTAB_DENSITY_DEFAULT ? SPHSTAB_DENSITY_NEIGHBOUR : (int)p->density;
  sphstab_kernel_eval(k, 1, 0.0, 1.0, &f[0], &f[1], &f[2]);
  o->w[0] = (long double)f[0] / o->h;
  o->n = 0;
  if (nmax > OX_MAXN)
    return 0;
  for (j = 1; j <= nmax; j++) {
    double q = ((double)j * p->dx) / p->h, x = sphstab_kernel_support(k) * (p->h / p->dx);
    long double wt = 1;
    if (fabs((double)j - x) <= 4 * DBL_EPSILON * x) {
      /* On the edge (the documented rule: j within 4 eps of kappa h/dx):
       * half the inner limit, from the kernel just inside. */
      q = nextafter(sphstab_kernel_support(k), 0.0);
      wt = 0.5L;
    }
    sphstab_kernel_eval(k, 1, q, 1.0, &f[0], &f[1], &f[2]);
    o->w[j] = wt * (long double)f[0] / o->h;
    o->w1[j] = wt * (long double)f[1] / (o->h * o->h);
    o->w2[j] = wt * (long double)f[2] / (o->h * o->h * o->h);
    o->n = j;
  }
  if (o->density == SPHSTAB_DENSITY_NEIGHBOUR) {
    o->rho = o->m / o->dx;
    o->erho = 2 * OX_EPS;
  } else {
    long double sum = o->w[0];
    for (j = 1; j <= o->n; j++)
      sum += 2 * o->w[j];
    o->rho = o->m * sum;
    /* n + 2 rounded additions of positive terms, and the kernel values. */
    o->erho = (long double)(o->n + 8) * OX_EPS;
  }
  o->T = -o->K * (1 - o->rho0 / o->rho);
  o->c = sqrtl(o->K * o->rho0) / o->rho;
  o->cT = p->form == SPHSTAB_FORM_SYMMETRIC ? 2 : p->form == SPHSTAB_FORM_DIFFERENCE ? 0 : 1;
  o->cb = p->form == SPHSTAB_FORM_ASYMMETRIC ? 1 : p->form == SPHSTAB_FORM_SYMMETRIC ? 2 : 0;
  b = -o->cb * o->T / (o->rho * o->rho * o->rho);
  o->g = (-o->K * o->rho0 / (o->rho * o->rho)) / (o->rho * o->rho) + b;
  o->aK = 2 * o->m * o->cT * o->T / (o->rho * o->rho);
  o->aP = o->density == SPHSTAB_DENSITY_NEIGHBOUR ? -2 * o->g * o->rho * o->rho
                                                  : 4 * o->g * o->m * o->m;
  o->aV = 2 * o->m * o->alpha * o->c / o->rho;
  /* T = -K (rho - rho0)/rho: dT/drho = -K rho0/rho^2, so an error erho rho
   * in rho gives K (rho0/rho) erho; plus a few roundings of T itself.  This
   * term matters near zero strain, where T is small and all of it is
   * round-off. */
  o->dT = o->K * (o->rho0 / o->rho) * o->erho + 4 * OX_EPS * fabsl(o->T);
  return 1;
}

/* r(theta), s(theta) with their error bounds dr, ds for the library's
 * double-precision values, and the sum S1 = sum W'_j sin(j theta).
 *
 * Error model.  The library forms s = aK K + aP P from sums of n terms
 * (rotation recurrence restarted every 16 shells, relative error about
 * (16 + 4) eps of the sum of absolute values, see lib/analysis/linear.c) and
 * coefficients aK, aP with relative error a few eps plus 4 erho (rho^2 and
 * rho^4 enter them); T enters aK and, through b, aP with absolute error dT.
 * So, with kabs = sum |W''_j| (1 - cos j theta) and pabs the same for P,
 *   ds = 4 (5n + 32) eps (|aK| kabs + |aP| pabs) + 4 erho (...)
 *        + dT (|daK/dT| kabs + |daP/dT| pabs),
 * the factor 4 being the margin for the constants of the estimate.  The same
 * for r = aV V with vabs = sum |vis_j| (1 - cos j theta). */
static inline void ox_rs(const ox_scene *o, long double theta, long double *r, long double *s,
                         long double *dr, long double *ds, long double *s1_out)
{
  long double kern = 0, kabs = 0, S1 = 0, S1abs = 0, visc = 0, vabs = 0, P, pabs, st;
  long double daK, daP, sc;
  int j;
  int at_pi = theta == OX_PI; /* sin(j pi) = 0 exactly, which sinl(j OX_PI) is not */
  for (j = 1; j <= o->n; j++) {
    long double u = (long double)j * o->dx, a = sinl(0.5L * (long double)j * theta);
    long double vers = at_pi ? (long double)(2 * (j % 2)) : 2 * a * a;
    long double sn = at_pi ? 0 : sinl((long double)j * theta);
    long double vis = o->h * u * o->w1[j] / (u * u + o->eps * o->h * o->h);
    kern += o->w2[j] * vers;
    kabs += fabsl(o->w2[j]) * vers;
    S1 += o->w1[j] * sn;
    S1abs += fabsl(o->w1[j] * sn);
    visc -= vis * vers;
    vabs += fabsl(vis) * vers;
  }
  st = at_pi ? 0 : sinl(theta);
  if (o->density == SPHSTAB_DENSITY_NEIGHBOUR) {
    P = S1 * st;
    pabs = S1abs * fabsl(st);
    daP = 2 * o->cb / o->rho; /* aP = -2 rho^2 g, dg/dT = -cb/rho^3 */
  } else {
    P = S1 * S1;
    pabs = S1abs * S1abs;
    daP = 4 * o->m * o->m * o->cb / (o->rho * o->rho * o->rho);
  }
  daK = 2 * o->m * o->cT / (o->rho * o->rho);
  *s = o->aK * kern + o->aP * P;
  *r = o->aV * visc;
  sc = fabsl(o->aK) * kabs + fabsl(o->aP) * pabs;
  *ds = 4 * ((5 * (long double)o->n + 32) * OX_EPS + 4 * o->erho) * sc +
        o->dT * (daK * kabs + daP * pabs);
  *dr = 4 * ((2 * (long double)o->n + 32) * OX_EPS + 2 * o->erho) * o->aV * vabs;
  if (s1_out)
    *s1_out = S1;
}

/* Roots lambda = 1 + mu of the leapfrog polynomial at (r, s, dt), by
 * decreasing modulus.  mu solves mu^2 - 2 beta mu - s dt^2 = 0 with
 * beta = (s dt^2 - r dt)/2 and discriminant D = beta^2 + s dt^2 (A.50): the
 * larger mu is beta + sign(beta) sqrt(D), the other -s dt^2 divided by it;
 * for D < 0, mu = beta +- i sqrt(-D).  Returns D. */
static inline long double ox_roots(long double r, long double s, long double dt,
                                   long double complex lam[2], long double complex mu[2])
{
  long double sdt2 = s * dt * dt, beta = 0.5L * (sdt2 - r * dt), D = beta * beta + sdt2;
  if (D >= 0) {
    long double q = sqrtl(D), big = beta >= 0 ? beta + q : beta - q;
    long double small = big != 0 ? -sdt2 / big : 0;
    mu[0] = big;
    mu[1] = small;
  } else {
    mu[0] = beta + OX_I * sqrtl(-D);
    mu[1] = beta - OX_I * sqrtl(-D);
  }
  lam[0] = 1 + mu[0];
  lam[1] = 1 + mu[1];
  if (cabsl(lam[1]) > cabsl(lam[0])) {
    long double complex t = lam[0];
    lam[0] = lam[1];
    lam[1] = t;
    t = mu[0];
    mu[0] = mu[1];
    mu[1] = t;
  }
  return D;
}

/* ln |lambda_max| of the quadratic at (r, s, dt), with |lambda| - 1 formed
 * without cancellation: for real roots from mu directly when 1 + mu > 0
 * (log1pl(mu)); when lambda < 0, |lambda| - 1 = -(2 + mu), and for
 * mu = beta - sqrt(D), 2 + beta - sqrt(D) = (4 - 2 r dt + s dt^2) /
 * (2 + beta + sqrt(D)); for complex roots |lambda|^2 = C = 1 - r dt. */
static inline long double ox_lnmax(long double r, long double s, long double dt)
{
  long double sdt2 = s * dt * dt, beta = 0.5L * (sdt2 - r * dt), D = beta * beta + sdt2;
  long double best = -HUGE_VALL;
  int k;
  if (D < 0)
    return 0.5L * log1pl(-r * dt);
  for (k = 0; k < 2; k++) {
    long double q = sqrtl(D), mu, l;
    mu = k == 0 ? (beta >= 0 ? beta + q : beta - q) : 0;
    if (k == 1) {
      long double big = beta >= 0 ? beta + q : beta - q;
      mu = big != 0 ? -sdt2 / big : 0;
    }
    if (1 + mu >= 0) {
      l = log1pl(mu);
    } else if (mu == beta - q && 2 + beta > 0) {
      l = log1pl(-(4 - 2 * r * dt + sdt2) / (2 + beta + q));
    } else {
      l = log1pl(-(2 + mu));
    }
    if (l > best)
      best = l;
  }
  return best;
}

/* Semi-discrete rate Re (-r + sqrt(r^2 + 4 s))/2. */
static inline long double ox_semidiscrete(long double r, long double s)
{
  long double d = r * r + 4 * s;
  if (d >= 0) {
    long double den = r + sqrtl(d);
    return den > 0 ? 2 * s / den : 0;
  }
  return -0.5L * r;
}

/* The dt limit 4 / (r + sqrt(r^2 - 4 s)) (Jury conditions); 0 for s > 0. */
static inline long double ox_dt_limit(long double r, long double s)
{
  if (s > 0)
    return 0;
  if (r == 0 && s == 0)
    return HUGE_VALL;
  return 4 / (r + sqrtl(r * r - 4 * s));
}

/* Bound on the change of a root of a monic quadratic whose two roots are
 * 2 sqrt|D| apart, when its coefficients move by at most dq (in the sense
 * |p~(z) - p(z)| <= dq near the root): first order dq / (2 sqrt|D|), and
 * never more than 2 sqrt(dq), the bound at a double root. */
static inline long double ox_root_shift(long double dq, long double D)
{
  long double first = 0.5L * dq / sqrtl(fabsl(D)), second = 2 * sqrtl(dq);
  return first < second ? first : second;
}

/* Error bound for the library's closed-form roots, as lambda (absolute), at
 * the oracle's (r, s) with the library's input errors dr, ds:
 *   - input errors move the mu-polynomial q = mu^2 - 2 beta mu - s dt^2 at
 *     the root by dq = dt^2 ds |lambda| + dt dr |mu| (dq/ds = -dt^2 (1 + mu),
 *     dq/dr = dt mu), and the roots by ox_root_shift(dq, D);
 *   - the library's own rounding: D = s dt^2 + beta^2 to 4 eps of
 *     X = |s| dt^2 + beta^2 (shift ox_root_shift(4 eps X, D)), and the last
 *     roundings of B +- sqrt(D) or C / lambda: 8 eps (|lambda| + |B|).
 * The rounding of lambda itself (eps |lambda|) is part of the last term. */
static inline long double ox_root_err(long double r, long double s, long double dt, long double dr,
                                      long double ds, long double complex lam)
{
  long double sdt2 = s * dt * dt, beta = 0.5L * (sdt2 - r * dt), D = beta * beta + sdt2;
  long double X = fabsl(sdt2) + beta * beta, mu = cabsl(lam - 1);
  long double dq = dt * dt * ds * cabsl(lam) + dt * dr * mu;
  return ox_root_shift(dq, D) + ox_root_shift(4 * OX_EPS * X, D) +
         8 * OX_EPS * (cabsl(lam) + fabsl(1 + beta));
}

/* The largest (in 1-norm) cross product of two of the three vectors of the
 * 3x3 matrix m, vector k having components m[k stride_v + j stride_c]:
 * the rows (3, 1) or the columns (1, 3).  It is orthogonal to both vectors,
 * i.e. a null vector of m's transpose or of m when m is singular. */
static inline void ox_best_cross(const long double complex *m, size_t stride_v, size_t stride_c,
                                 long double complex out[3])
{
  static const size_t pr[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  long double best = -1;
  size_t i, j;
  for (i = 0; i < 3; i++) {
    long double complex u[3], v[3], c[3];
    long double nc;
    for (j = 0; j < 3; j++) {
      u[j] = m[pr[i][0] * stride_v + j * stride_c];
      v[j] = m[pr[i][1] * stride_v + j * stride_c];
    }
    c[0] = u[1] * v[2] - u[2] * v[1];
    c[1] = u[2] * v[0] - u[0] * v[2];
    c[2] = u[0] * v[1] - u[1] * v[0];
    nc = cabsl(c[0]) + cabsl(c[1]) + cabsl(c[2]);
    if (nc > best) {
      best = nc;
      for (j = 0; j < 3; j++)
        out[j] = c[j];
    }
  }
}

/* Condition number of the eigenvalue lam of the n x n (n = 2, 3) row-major
 * matrix a: kappa = |x| |y| / |y^T x| with x, y the right and left null
 * vectors of A - lam I (for a 3x3, the largest cross product of two rows,
 * or of two columns; for a 2x2 the adjugate).  +inf at a defective
 * eigenvalue.  lam need not be exact: near a double root the estimate is
 * large, which is the point. */
static inline long double ox_kappa(const long double *a, int n, long double complex lam)
{
  long double complex m[9], x[3], y[3], dot = 0;
  long double nx = 0, ny = 0;
  int i;
  for (i = 0; i < n * n; i++)
    m[i] = a[i];
  for (i = 0; i < n; i++)
    m[i * n + i] -= lam;
  if (n == 2) {
    /* Right: rows (m0 m1) . x = 0 -> x = (m1, -m0) or (m3, -m2) (the larger). */
    if (cabsl(m[0]) + cabsl(m[1]) >= cabsl(m[2]) + cabsl(m[3])) {
      x[0] = m[1];
      x[1] = -m[0];
    } else {
      x[0] = m[3];
      x[1] = -m[2];
    }
    if (cabsl(m[0]) + cabsl(m[2]) >= cabsl(m[1]) + cabsl(m[3])) {
      y[0] = m[2];
      y[1] = -m[0];
    } else {
      y[0] = m[3];
      y[1] = -m[1];
    }
  } else {
    ox_best_cross(m, 3, 1, x); /* rows: the right null vector */
    ox_best_cross(m, 1, 3, y); /* columns: the left null vector */
  }
  for (i = 0; i < n; i++) {
    nx += cabsl(x[i]) * cabsl(x[i]);
    ny += cabsl(y[i]) * cabsl(y[i]);
    dot += y[i] * x[i];
  }
  if (cabsl(dot) == 0)
    return HUGE_VALL;
  return sqrtl(nx) * sqrtl(ny) / cabsl(dot);
}

#endif
