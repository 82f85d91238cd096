/* oracle_solid_step.h: a slow, obvious long-double linearisation of the elastic solid's scheme (deviatoric stress, Jaumann rate, tensor pair factors) and its four integrators, written apart from lib/ on tests/oracle_nd.h's lattice sums. */
#ifndef SPHSTAB_ORACLE_SOLID_STEP_H
#define SPHSTAB_ORACLE_SOLID_STEP_H

#include "oracle_nd.h"

/*
 * What this is.  The integrator's solid (lib/sim/solid.c) linearised by
 * hand about the uniform prestressed state, for the tests only: the
 * independent construction the Jacobian and growth tests hold the
 * integrator against where the library's analysis does not cover the
 * solid (and beside it where it does).  The linear EOS, no artificial
 * stress; every lattice, form, density, viscosity and integrator.
 *
 * The mode: u, v = Re(. e^{ik.X}), drho = Re(i zeta e^{ik.X}), dS =
 * Re(i Sigma e^{ik.X}) (zeta and Sigma 90 degrees from u, as the -sin
 * patterns of the integrator's fields), with tests/oracle_nd.h's sums t,
 * T, V (G_j = W'_j x_j / r_j).  The total prestress sigma0 = sigma I + S0
 * (S0 in 2D: the in-plane block).  Derived here from the scheme:
 *
 *   a   : M u + N zeta + Ns Sigma - R v,   R = (m nu / rho^2) V,
 *         F0 = c_T sigma0 / rho^2,  q = -(c^2 / rho^2) I - (c_b / rho^3) sigma0,
 *         summation   M = m F0 T + m (q t)(m t)^T,  N = 0,
 *         continuity  M = m F0 T,  N = m q t,
 *         Ns Sigma = (m / rho^2) Sigma t   (every form: the sum of grad W is 0);
 *   zeta' = m t.v (continuity);
 *   Sigma' = P v = -(m / rho) [2G (sym(v t^T) - (t.v) I / 3) + A S0 - S0 A],
 *         A = (v t^T - t v^T) / 2   (L = -i (m / rho) v t^T of the mode).
 *
 * F on y = (v, u[, zeta], Sigma) (Sigma's components in the integrator's
 * order: 1D xx; 2D xx, yy, xy; 3D xx, yy, zz, xy, xz, yz), and the
 * integrators' matrices from it, as their steps are written (lib/scheme/
 * step.c): leapfrog v-rows I + dt F_v, the rest I + dt B (the new v);
 * KDK on (y, a^{n-1}) with the a-rows [F_v, -(dt/2) R]; PEC on (y^n,
 * y^{n-1/2}) [[I + dt F, (dt^2/2) F^2], [I, (dt/2) F]]; EPEC
 * I + dt F + (dt^2/2) F^2.
 */

#define OSL_MAX 26

typedef struct {
  ond_scene o;
  long double G, S0[9], sig0[9]; /* d x d */
  int integrator, ns;
} osl_scene;

static inline int osl_ns(int d) { return d == 1 ? 1 : d == 2 ? 3 : 6; }

/* The (a, b) of stress component c in dimension d. */
static inline void osl_comp(int d, int c, int *a, int *b)
{
  static const int ab[3][6][2] = {
      {{0, 0}}, {{0, 0}, {1, 1}, {0, 1}}, {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};
  *a = ab[d - 1][c][0];
  *b = ab[d - 1][c][1];
}

/* The oracle of p (linear EOS, no artificial stress); 0 on failure. */
static inline int osl_init(osl_scene *s, const sphstab_params *p)
{
  int a, b, d;
  if (p->eos != SPHSTAB_EOS_LINEAR || p->as_epsilon > 0.0 || p->as_epsilon_c > 0.0 ||
      p->xsph_epsilon > 0.0 || !ond_init(&s->o, p, OND_NLAT))
    return 0;
  d = s->o.dim;
  s->G = (long double)p->shear_modulus;
  s->integrator = (int)p->integrator;
  s->ns = osl_ns(d);
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      s->S0[a * d + b] = (long double)p->deviatoric_prestress[a * 3 + b];
      s->sig0[a * d + b] = s->S0[a * d + b] + (a == b ? s->o.sigma : 0.0L);
    }
  return 1;
}

static inline void osl_free(osl_scene *s) { ond_free(&s->o); }

/* C = A B (n x n, row-major). */
static inline void osl_mul(int n, const long double *A, const long double *B, long double *C)
{
  int i, j, k;
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      long double s = 0;
      for (k = 0; k < n; k++)
        s += A[i * n + k] * B[k * n + j];
      C[i * n + j] = s;
    }
}

/* F (order n0 = 2d [+1] + ns) at theta; its order. */
static inline int osl_rates(const osl_scene *s, const long double *theta, long double *F)
{
  const ond_scene *o = &s->o;
  long double t[3], T[9], V[9], q[9], qt[3] = {0, 0, 0}, rho = o->rho, m = o->m;
  int d = o->dim, ns = s->ns, cont = o->density == SPHSTAB_DENSITY_CONTINUITY;
  int n = 2 * d + cont + ns, iz = 2 * d, iS = 2 * d + cont, a, b, c, k;
  ond_sums(o, theta, t, T, V);
  for (a = 0; a < n * n; a++)
    F[a] = 0;
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++)
      q[a * d + b] = (a == b ? -o->c * o->c / (rho * rho) : 0.0L) -
                     o->cb / (rho * rho * rho) * s->sig0[a * d + b];
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++)
      qt[a] += q[a * d + b] * t[b];
  for (a = 0; a < d; a++) {
    for (b = 0; b < d; b++) {
      long double MT = 0;
      for (k = 0; k < d; k++)
        MT += o->cT * s->sig0[a * d + k] / (rho * rho) * T[k * d + b];
      F[a * n + b] = -m * o->nu / (rho * rho) * V[a * d + b];
      F[a * n + d + b] = m * MT + (cont ? 0.0L : m * qt[a] * m * t[b]);
    }
    if (cont)
      F[a * n + iz] = m * qt[a];
    for (c = 0; c < ns; c++) { /* Ns: (m/rho^2) E_c t */
      int ca, cb;
      long double e = 0;
      osl_comp(d, c, &ca, &cb);
      if (a == ca)
        e += t[cb];
      if (a == cb && ca != cb)
        e += t[ca];
      F[a * n + iS + c] = m / (rho * rho) * e;
    }
    F[(d + a) * n + a] = 1;
  }
  if (cont)
    for (b = 0; b < d; b++)
      F[iz * n + b] = m * t[b];
  for (b = 0; b < d; b++) { /* P e_b */
    long double X[9], Am[9], tv = t[b];
    for (a = 0; a < d; a++)
      for (k = 0; k < d; k++) {
        long double vt = (a == b ? t[k] : 0.0L),
                    tvT = (k == b ? t[a] : 0.0L); /* (v t^T)_ak, (t v^T)_ak */
        Am[a * d + k] = 0.5L * (vt - tvT);
        X[a * d + k] = 2 * s->G * (0.5L * (vt + tvT) - (a == k ? tv / 3 : 0.0L));
      }
    for (a = 0; a < d; a++)
      for (k = 0; k < d; k++) {
        long double j = 0;
        for (c = 0; c < d; c++)
          j += Am[a * d + c] * s->S0[c * d + k] - s->S0[a * d + c] * Am[c * d + k];
        X[a * d + k] += j;
      }
    for (c = 0; c < ns; c++) {
      int ca, cb;
      osl_comp(d, c, &ca, &cb);
      F[(iS + c) * n + b] = -(m / rho) * X[ca * d + cb];
    }
  }
  return n;
}

/* The integrator's amplification matrix at theta (room for OSL_MAX^2);
 * its order. */
static inline int osl_amplification(const osl_scene *s, const long double *theta, long double *A)
{
  long double F[OSL_MAX * OSL_MAX], F2[OSL_MAX * OSL_MAX], dt = s->o.dt;
  int n = osl_rates(s, theta, F), d = s->o.dim, i, j, k, N;
  if (s->integrator == SPHSTAB_INTEGRATOR_LEAPFROG || s->integrator == SPHSTAB_INTEGRATOR_KDK) {
    int kdk = s->integrator == SPHSTAB_INTEGRATOR_KDK;
    long double av[3 * (OSL_MAX + 3)]; /* the new v's rows over (y[, a]) */
    N = n + (kdk ? d : 0);
    for (i = 0; i < N * N; i++)
      A[i] = 0;
    for (i = 0; i < d; i++)
      for (j = 0; j < N; j++) {
        long double f = j < n ? F[i * n + j] : 0.0L;
        if (kdk && j >= n) /* -(dt/2) R a^{n-1} */
          f = -dt / 2 * (-F[i * n + (j - n)]);
        av[i * N + j] = (i == j ? 1.0L : 0.0L) + dt * f;
        A[i * N + j] = av[i * N + j];
        if (kdk)
          A[(n + i) * N + j] = f;
      }
    for (i = d; i < n; i++)
      for (j = 0; j < N; j++) {
        long double sum = 0;
        for (k = 0; k < d; k++)
          sum += F[i * n + k] * av[k * N + j];
        A[i * N + j] = (i == j ? 1.0L : 0.0L) + dt * sum;
      }
    return N;
  }
  osl_mul(n, F, F, F2);
  if (s->integrator == SPHSTAB_INTEGRATOR_EPEC) {
    for (i = 0; i < n; i++)
      for (j = 0; j < n; j++)
        A[i * n + j] = (i == j ? 1.0L : 0.0L) + dt * F[i * n + j] + dt * dt / 2 * F2[i * n + j];
    return n;
  }
  N = 2 * n; /* PEC */
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      long double id = i == j ? 1.0L : 0.0L;
      A[i * N + j] = id + dt * F[i * n + j];
      A[i * N + n + j] = dt * dt / 2 * F2[i * n + j];
      A[(n + i) * N + j] = id;
      A[(n + i) * N + n + j] = dt / 2 * F[i * n + j];
    }
  return N;
}

#endif
