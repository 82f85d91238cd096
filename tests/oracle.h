/* oracle.h: slow, obvious long-double re-implementation of THEORY.md section 4, as an oracle for the library. */
#ifndef SPHSTAB_ORACLE_H
#define SPHSTAB_ORACLE_H

#include <float.h>
#include <math.h>

#include "sphstab.h"

/*
 * Straight from the formulas, with no plan, no recurrence and no
 * cancellation-avoiding rewrites: W'_j and W''_j from sphstab_kernel_eval
 * (double), everything else in long double with cosl/sinl per shell.
 * Only for dim = 1.
 */

typedef struct {
  long double rho, T, c, g, cT;
} oracle_state;

/* The documented edge rule (include/sphstab/analysis.h): shell j is on the
 * support edge when |j - kappa h/dx| <= 4 eps kappa h/dx, with h/dx and
 * kappa h/dx rounded to double as the caller's numbers give them. */
static inline int oracle_on_edge(const sphstab_params *p, int j)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_find("cubic");
  double x = sphstab_kernel_support(k) * (p->h / p->dx);
  return fabs((double)j - x) <= 4 * DBL_EPSILON * x;
}

/* W, W', W'' of shell j; a shell on the support edge takes half the
 * inner limit (the library's convention, see sphstab__shell_f), here from
 * the kernel just inside the edge. */
static inline long double oracle_w(const sphstab_params *p, int which, int j)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_find("cubic");
  double w[3], u = j * p->dx, edge = sphstab_kernel_support(k) * p->h;
  if (oracle_on_edge(p, j)) {
    sphstab_kernel_eval(k, 1, nextafter(edge, 0.0), p->h, &w[0], &w[1], &w[2]);
    return 0.5L * (long double)w[which];
  }
  sphstab_kernel_eval(k, 1, u, p->h, &w[0], &w[1], &w[2]);
  return (long double)w[which];
}

static inline int oracle_shells(const sphstab_params *p)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_find("cubic");
  int j = 1;
  while (j * p->dx <= sphstab_kernel_support(k) * p->h || oracle_on_edge(p, j))
    j++;
  return j - 1;
}

static inline oracle_state oracle_init(const sphstab_params *p)
{
  oracle_state o;
  long double m = (long double)p->mass, K = (long double)p->bulk_modulus;
  long double r0 = (long double)p->rho0, b = 0, dx = (long double)p->dx;
  int j, n = oracle_shells(p);
  if (p->density == SPHSTAB_DENSITY_NEIGHBOUR) {
    o.rho = m / dx;
  } else {
    long double sum = oracle_w(p, 0, 0);
    for (j = 1; j <= n; j++)
      sum += 2 * oracle_w(p, 0, j);
    o.rho = m * sum;
  }
  o.T = -K * (1 - r0 / o.rho);
  o.c = sqrtl(K * r0) / o.rho;
  o.cT = p->form == SPHSTAB_FORM_SYMMETRIC ? 2 : p->form == SPHSTAB_FORM_DIFFERENCE ? 0 : 1;
  if (p->form == SPHSTAB_FORM_ASYMMETRIC)
    b = -o.T / (o.rho * o.rho * o.rho);
  if (p->form == SPHSTAB_FORM_SYMMETRIC)
    b = -2 * o.T / (o.rho * o.rho * o.rho);
  o.g = (-K * r0 / (o.rho * o.rho)) / (o.rho * o.rho) + b;
  return o;
}

/* r(theta) and s(theta), THEORY.md section 4. */
static inline void oracle_rs(const sphstab_params *p, long double theta, long double *r,
                             long double *s)
{
  oracle_state o = oracle_init(p);
  long double m = (long double)p->mass, sK = 0, S1 = 0, rr = 0, ssig;
  long double h = (long double)p->h, alpha = (long double)p->alpha, eps = (long double)p->epsilon;
  int j, n = oracle_shells(p);
  for (j = 1; j <= n; j++) {
    long double u = (long double)j * (long double)p->dx;
    long double nu = alpha * o.rho * o.c * h * u * u / (u * u + eps * h * h);
    sK += oracle_w(p, 2, j) * (1 - cosl(j * theta));
    S1 += oracle_w(p, 1, j) * sinl(j * theta);
    rr += nu * oracle_w(p, 1, j) / u * (cosl(j * theta) - 1);
  }
  sK *= 2 * m * o.cT * o.T / (o.rho * o.rho);
  if (p->density == SPHSTAB_DENSITY_NEIGHBOUR)
    ssig = -2 * o.g * o.rho * o.rho * S1 * sinl(theta);
  else
    ssig = 4 * o.g * m * m * S1 * S1;
  *s = sK + ssig;
  *r = 2 * m / (o.rho * o.rho) * rr;
}

/* ln|lambda_max| of lambda^2 - 2B lambda + C in long double (plain formula). */
static inline long double oracle_lnmax(long double r, long double s, long double dt)
{
  long double B = 1 + (s * dt * dt - r * dt) / 2, C = 1 - r * dt, D = B * B - C;
  if (D >= 0) {
    long double l1 = fabsl(B) + sqrtl(D);
    return logl(l1);
  }
  return 0.5L * logl(C);
}

#endif
