/* solid.c: the elastic solid's tensor coefficients: the pair factors of the four forms with a tensor prestress, and Gray et al.'s artificial stress from the principal stresses. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "core/eig.h"
#include "core/num.h"
#include "plan/solid.h"
#include "scheme/forms.h"

/*
 * docs/theory.md, "The elastic solid".  With the total prestress sigma0 =
 * T I + S0 (d x d; 2D: the in-plane block, plane strain) the pair factor
 * of each form linearises as the scalar one with sigma0 in place of T:
 *
 *   m F0 = m c_T sigma0 / rho^2,   m q = m [(dsig / rho^2) I - c_b sigma0 / rho^3],
 *
 * (c_T, c_b of the form, scheme/forms.h).  Gray, Monaghan & Swift's
 * artificial stress: with sigma0 = Q diag(lambda) Q^T and g(lambda) =
 * kappa(lambda) lambda (kappa = -as_epsilon for lambda > 0, +as_epsilon_c
 * for lambda < 0, 0 at 0), R0 = Q diag(g) Q^T / rho^2; per particle its
 * derivative DG[X] = Q (g1 o (Q^T X Q)) Q^T, g1_ij the divided difference
 * (g_i - g_j) / (lambda_i - lambda_j) (= kappa_i when lambda_i and
 * lambda_j have one sign, since g is linear there: exact also for equal
 * lambda) and Rr = dR/drho = -2 R0 / rho + (dsig / rho^2) DG[I].  Frozen
 * R: DG = Rr = 0.  For S0 = 0 every matrix is the fluid's scalar times I
 * (aT, aq, aTA, aqA of plan/material.h), so the tensor artificial stress
 * reduces to the isotropic one.  Method: the symmetric eigen-decomposition
 * of sigma0 (core/eig.h), a few eps of |sigma0|; the rest products.
 */

int sphstab__params_solid(const sphstab_params *p)
{
  int i;
  if (p->shear_modulus != 0.0)
    return 1;
  for (i = 0; i < 9; i++)
    if (p->deviatoric_prestress[i] != 0.0)
      return 1;
  return 0;
}

/* The largest row sum of |a| (d x d). */
static double rownorm(int d, const double *a)
{
  double best = 0.0;
  int i, j;
  for (i = 0; i < d; i++) {
    double sum = 0.0;
    for (j = 0; j < d; j++)
      sum += fabs(a[i * d + j]);
    best = fmax(best, sum);
  }
  return best;
}

/* The artificial stress of sigma0 (row-major d x d): R0, and per particle
 * Rr and DG[E_c]; 0, or -1 where a principal stress is 0 to round-off. */
static int artificial(const sphstab_params *p, double rho, double dsig, const double *sig,
                      sphstab__solidc *o)
{
  int d = p->dim, ns = sphstab__solid_ns(d), i, j, c;
  double lam[3], Q[9], g[3], kap[3], g1[9], X[9], Y[9], big = 0.0, ir2 = 1.0 / (rho * rho);
  sphstab__symeig(d, sig, lam, Q);
  for (i = 0; i < d; i++) {
    kap[i] = lam[i] > 0.0 ? -p->as_epsilon : lam[i] < 0.0 ? p->as_epsilon_c : 0.0;
    g[i] = kap[i] * lam[i];
    big = fmax(big, fabs(lam[i]));
  }
  memset(X, 0, sizeof X);
  for (i = 0; i < d; i++)
    X[i * d + i] = g[i] * ir2;
  sphstab__rotate(d, Q, X, 1, Y);
  for (i = 0; i < d * d; i++)
    o->aTA[i] = 2.0 * Y[i]; /* 2 m R0 without m: scaled below */
  memset(o->DGE, 0, sizeof o->DGE);
  memset(o->aqA, 0, sizeof o->aqA);
  o->dg = 0;
  if (p->as_frozen)
    return 0;
  for (i = 0; i < d; i++)
    if (!(fabs(lam[i]) > 64.0 * DBL_EPSILON * big))
      return -1;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      g1[i * d + j] = (lam[i] > 0.0) == (lam[j] > 0.0) ? kap[i] : (g[i] - g[j]) / (lam[i] - lam[j]);
  for (c = 0; c < ns; c++) {
    int a, b;
    double E[9] = {0};
    sphstab__solid_pair(d, c, &a, &b);
    E[a * d + b] = 1.0;
    E[b * d + a] = 1.0;
    sphstab__rotate(d, Q, E, 0, X);
    for (i = 0; i < d * d; i++)
      X[i] *= g1[i];
    sphstab__rotate(d, Q, X, 1, o->DGE[c]);
  }
  /* Rr = -2 R0 / rho + (dsig / rho^2) DG[I], DG[I] = Q diag(kappa) Q^T. */
  memset(X, 0, sizeof X);
  for (i = 0; i < d; i++)
    X[i * d + i] = kap[i];
  sphstab__rotate(d, Q, X, 1, Y);
  for (i = 0; i < d * d; i++)
    o->aqA[i] = -o->aTA[i] / rho + dsig * ir2 * Y[i]; /* Rr (scaled by m below) */
  o->dg = 1;
  return 0;
}

int sphstab__solid_coefs(const sphstab_params *p, int as_on, double m, double rho, double T,
                         double dsig, double G, const double *S0, sphstab__solidc *o)
{
  const sphstab__form_type *f = sphstab__form_get(p->form);
  int d = p->dim, a, b, i, c;
  double ir = 1.0 / rho, ir2 = ir * ir, *sig = o->sig;
  memset(o, 0, sizeof *o);
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      o->S0[a * d + b] = S0[3 * a + b];
      sig[a * d + b] = S0[3 * a + b] + (a == b ? T : 0.0);
    }
  for (i = 0; i < d * d; i++) {
    o->aT[i] = m * f->c_T * sig[i] * ir2;
    o->aq[i] = m * ((i % (d + 1) == 0 ? dsig * ir2 : 0.0) - f->c_b * sig[i] * ir2 * ir);
  }
  if (as_on) {
    if (artificial(p, rho, dsig, sig, o) != 0)
      return SPHSTAB_EDOM;
    for (i = 0; i < d * d; i++) {
      o->aTA[i] *= m;
      o->aqA[i] *= m;
    }
  }
  o->ns = m * ir2;
  o->w = m * ir;
  o->G = G;
  o->aTn = rownorm(d, o->aT);
  o->aqn = rownorm(d, o->aq);
  o->aTAn = rownorm(d, o->aTA);
  o->aqAn = rownorm(d, o->aqA);
  o->S0n = rownorm(d, o->S0);
  /* dgn: the largest row sum of |DG| over every component together, so
   * that the row e of Ns's DG part is at most (m / rho^2) dgn |t_AS| (the
   * round-off rule's, analysis/solid.c). */
  for (a = 0; a < d; a++) {
    double sum = 0.0;
    for (c = 0; c < sphstab__solid_ns(d); c++)
      for (b = 0; b < d; b++)
        sum += fabs(o->DGE[c][a * d + b]);
    o->dgn = fmax(o->dgn, sum);
  }
  for (i = 0; i < d * d; i++)
    if (!sphstab__finite(o->aT[i]) || !sphstab__finite(o->aq[i]) || !sphstab__finite(o->aTA[i]) ||
        !sphstab__finite(o->aqA[i]))
      return SPHSTAB_EDOM;
  if (!sphstab__finite(o->ns) || !sphstab__finite(o->w) || !sphstab__finite(o->dgn) ||
      !sphstab__finite(G))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}
