/* oracle.h: the 1D face of the long-double oracle (tests/oracle_nd.h on the chain): shells, W, r(theta), s(theta), the uniform state. */
#ifndef SPHSTAB_ORACLE_H
#define SPHSTAB_ORACLE_H

#include <float.h>
#include <math.h>
#include <string.h>

#include "oracle_nd.h"
#include "sphstab.h"

/*
 * The 1D tests ask the oracle by shell j = 1, 2, ... and by a scalar theta;
 * tests/oracle_nd.h answers for any lattice, the chain included.  This is
 * that oracle planned on the chain (its own long-double kernels, its
 * neighbour list, its sums with 1 - cos as 2 sin^2 of the half angle, no
 * plan of the library's), with the 1D names: r(theta) and s(theta) of
 * THEORY.md section 4 are R and S of THEORY-ND section 3 at d = 1 (1x1),
 * and shell j is the neighbour at +j dx.  Only for dim = 1 and the table's
 * kernels.  test_oracle_nd.c holds the ND oracle on the chain against the
 * library's 1D analysis.
 */

typedef struct {
  long double rho, T, c, g, cT;
} oracle_state;

/* The chain oracle of p, planned once for a run of calls with the same
 * parameters (the tests ask per theta and per shell); NULL if it cannot
 * be planned (a user kernel, no memory).  Not thread-safe: the tests call
 * it from one thread. */
static inline const ond_scene *oracle_chain(const sphstab_params *p)
{
  static ond_scene o;
  static sphstab_params last;
  static int have;
  if (have && memcmp(&last, p, sizeof *p) == 0)
    return &o;
  if (have)
    ond_free(&o);
  have = ond_init(&o, p, OND_CHAIN);
  last = *p;
  return have ? &o : NULL;
}

/* The documented edge rule (include/sphstab/analysis.h): shell j is on the
 * support edge when |j - kappa h/dx| <= 4 eps kappa h/dx, with h/dx and
 * kappa h/dx rounded to double as the caller's numbers give them. */
static inline int oracle_on_edge(const sphstab_params *p, int j)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_find("cubic");
  double x = sphstab_kernel_support(k) * (p->h / p->dx);
  return fabs((double)j - x) <= 4 * DBL_EPSILON * x;
}

/* W (which 0), W' (1) or W'' (2) of shell j, with half the inner limit on
 * the support edge (the library's convention); 0 beyond the support. */
static inline long double oracle_w(const sphstab_params *p, int which, int j)
{
  const ond_scene *o = oracle_chain(p);
  int i;
  if (o == NULL)
    return NAN;
  if (j == 0)
    return which == 0 ? o->w0 : 0;
  for (i = 0; i < o->n; i++)
    if (o->nb[i].m[0] == j)
      return which == 0 ? o->nb[i].w : which == 1 ? o->nb[i].w1 : o->nb[i].w2;
  return 0;
}

/* The number of shells inside the support or on its edge. */
static inline int oracle_shells(const sphstab_params *p)
{
  const ond_scene *o = oracle_chain(p);
  return o ? o->n / 2 : 0;
}

/* The uniform state: rho, the stress T, c, g = sigma'/rho^2 - c_b T/rho^3
 * (the density term's coefficient) and c_T. */
static inline oracle_state oracle_init(const sphstab_params *p)
{
  const ond_scene *o = oracle_chain(p);
  oracle_state s;
  memset(&s, 0, sizeof s);
  if (o != NULL) {
    s.rho = o->rho;
    s.T = o->sigma;
    s.c = o->c;
    s.g = o->q;
    s.cT = o->cT;
  }
  return s;
}

/* r(theta) and s(theta), THEORY.md section 4: the chain's R and S. */
static inline void oracle_rs(const sphstab_params *p, long double theta, long double *r,
                             long double *s)
{
  const ond_scene *o = oracle_chain(p);
  long double th[3] = {theta, 0, 0}, R[9], S[9];
  if (o == NULL) {
    *r = *s = NAN;
    return;
  }
  ond_rs(o, th, R, S, NULL);
  *r = R[0];
  *s = S[0];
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
