/* oracle_solid.h: the elastic solid's effective stiffness S_eff in long double, written from the closed form of the linear theory over tests/oracle_nd.h's lattice sums, apart from lib/. */
#ifndef SPHSTAB_ORACLE_SOLID_H
#define SPHSTAB_ORACLE_SOLID_H

#include "oracle_nd.h"

/*
 * With the total prestress sigma0 = sigma I + S0 (d x d), the shear
 * modulus G and ond's uniform state (rho, sigma, c, c_T, c_b), the
 * effective stiffness of a mode is, in closed form (docs/theory.md, "The
 * elastic solid"; the library builds it instead as M + Ns P from the
 * stress block's rows, lib/analysis/solid.c):
 *
 *   S_eff = m c_T (sigma0 / rho^2) T + m [(-c^2 / rho^2) I - c_b sigma0 / rho^3] t g^T
 *           - (m^2 / rho^3) [G (|t|^2 I + t t^T / 3) + J(t)],
 *   J(t)  = (1/2) [(t.S0 t) I - t t^T S0 - |t|^2 S0 + S0 t t^T],
 *
 * g the density response of ond_density_response (m t, or the chain's
 * neighbour volume); R = (m nu / rho^2) V as ond_rs.  No artificial
 * stress (its tensor form is checked against the fluid's elsewhere).
 */

static inline void osol_seff(const ond_scene *o, const long double *theta, long double G,
                             const double *S0 /* 3 x 3 row-major */, long double *S, long double *R)
{
  long double t[3], T[9], V[9], g[3], sig[9], s0[9], tt = 0, tst = 0, w = o->m / o->rho;
  int a, b, c, d = o->dim;
  ond_sums(o, theta, t, T, V);
  ond_density_response(o, theta, t, g);
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      s0[a * d + b] = (long double)S0[3 * a + b];
      sig[a * d + b] = s0[a * d + b] + (a == b ? o->sigma : 0);
    }
  for (a = 0; a < d; a++) {
    tt += t[a] * t[a];
    for (b = 0; b < d; b++)
      tst += t[a] * s0[a * d + b] * t[b];
  }
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      long double F = 0, q = 0, J, st = 0, ts = 0;
      for (c = 0; c < d; c++) {
        F += sig[a * d + c] * T[c * d + b];
        q += ((a == c ? -o->c * o->c / (o->rho * o->rho) : 0) -
              o->cb * sig[a * d + c] / (o->rho * o->rho * o->rho)) *
             t[c];
        ts += t[c] * s0[c * d + b]; /* (t^T S0)_b */
        st += s0[a * d + c] * t[c]; /* (S0 t)_a */
      }
      J = 0.5L * ((a == b ? tst : 0) - t[a] * ts - tt * s0[a * d + b] + st * t[b]);
      S[a * d + b] = o->m * o->cT * F / (o->rho * o->rho) + o->m * q * g[b] -
                     w * w / o->rho * (G * ((a == b ? tt : 0) + t[a] * t[b] / 3) + J);
      R[a * d + b] = o->m * o->nu / (o->rho * o->rho) * V[a * d + b];
    }
}

/* The lattice's discrete first moment beta = -(m / rho) sum_j W'_j r_j / d
 * (the long-wave t is -(rho / m) beta k). */
static inline long double osol_beta(const ond_scene *o)
{
  long double sum = 0;
  int j;
  for (j = 0; j < o->n; j++)
    sum += o->nb[j].w1 * o->nb[j].r;
  return -(o->m / o->rho) * sum / o->dim;
}

#endif
