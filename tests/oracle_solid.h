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

/* The 2D system matrix F of the mode on y = (v, u[, zeta], Sigma_xx,
 * Sigma_yy, Sigma_xy), with the stress block's rows transcribed from the
 * theory's written-out 2D blocks (w = m / rho, S0 = [[a, c], [c, b]]):
 *
 *   Ns = (m / rho^2) [[t_x, 0, t_y], [0, t_y, t_x]],
 *   P  = -w [[ (4G/3) t_x + c t_y,    -(2G/3) t_y - c t_x     ],
 *            [-(2G/3) t_x - c t_y,     (4G/3) t_y + c t_x     ],
 *            [ G t_y + (b - a) t_y/2,   G t_x + (a - b) t_x/2 ]],
 *
 * and the pair factors m F0 T and m q t of 8.2 with the tensor prestress;
 * continuity density has the rows of N = m q t and zeta' = m t.v.  Its
 * order into *n. */
static inline void osol_F2d(const ond_scene *o, const long double *theta, long double G,
                            const double *S0, int cont, long double *F, int *n)
{
  long double t[3], T[9], V[9], g[3], sig[4], K[4], N[2], Ns[6], P[6], R[4];
  long double w = o->m / o->rho, a = (long double)S0[0], b = (long double)S0[4],
              c = (long double)S0[1];
  int i, j, k, ny = 4 + cont + 3, d = 2;
  ond_sums(o, theta, t, T, V);
  ond_density_response(o, theta, t, g);
  sig[0] = a + o->sigma;
  sig[1] = sig[2] = c;
  sig[3] = b + o->sigma;
  for (i = 0; i < d; i++) {
    long double q = 0;
    for (j = 0; j < d; j++) {
      long double f = 0;
      for (k = 0; k < d; k++)
        f += sig[i * d + k] * T[k * d + j];
      K[i * d + j] = o->m * o->cT * f / (o->rho * o->rho);
      R[i * d + j] = o->m * o->nu / (o->rho * o->rho) * V[i * d + j];
      q += ((i == j ? -o->c * o->c / (o->rho * o->rho) : 0) -
            o->cb * sig[i * d + j] / (o->rho * o->rho * o->rho)) *
           t[j];
    }
    N[i] = o->m * q;
  }
  Ns[0] = t[0], Ns[1] = 0, Ns[2] = t[1], Ns[3] = 0, Ns[4] = t[1], Ns[5] = t[0];
  for (i = 0; i < 6; i++)
    Ns[i] *= o->m / (o->rho * o->rho);
  P[0] = 4 * G / 3 * t[0] + c * t[1], P[1] = -2 * G / 3 * t[1] - c * t[0];
  P[2] = -2 * G / 3 * t[0] - c * t[1], P[3] = 4 * G / 3 * t[1] + c * t[0];
  P[4] = G * t[1] + (b - a) * t[1] / 2, P[5] = G * t[0] + (a - b) * t[0] / 2;
  for (i = 0; i < 6; i++)
    P[i] *= -w;
  for (i = 0; i < ny * ny; i++)
    F[i] = 0;
  for (i = 0; i < d; i++) {
    for (j = 0; j < d; j++) {
      F[i * ny + j] = -R[i * d + j];
      F[i * ny + d + j] = K[i * d + j] + (cont ? 0 : N[i] * g[j]);
    }
    if (cont) {
      F[i * ny + 2 * d] = N[i];
      F[2 * d * ny + i] = o->m * t[i];
    }
    F[(d + i) * ny + i] = 1;
    for (j = 0; j < 3; j++) {
      F[i * ny + 2 * d + cont + j] = Ns[i * 3 + j];
      F[(2 * d + cont + j) * ny + i] = P[j * d + i];
    }
  }
  *n = ny;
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
