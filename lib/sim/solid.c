/* solid.c: the elastic solid's part of the integrator's right-hand side: the deviatoric stress per particle, its tensor pair forces and artificial stress, the SPH velocity gradient and Hooke's law with the Jaumann rate. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/eig.h"
#include "core/num.h"
#include "plan/solid.h"
#include "scheme/forms.h"
#include "sim/sim.h"

/*
 * The scheme (docs/api.md, "The elastic solid and held particles"), in every dimension,
 * with the total stress sigma_I = sigma_iso(rho_I) I + S_I (positive in
 * tension) and grad_I W = W'(r) x_IJ / r:
 *
 *   a_I += sum_J m F^S_IJ grad_I W     the deviatoric part of the form's
 *                                      pair factor (the isotropic part and
 *                                      the viscosity are forces.c's), with
 *                                      each form's own operations
 *                                      (scheme/forms.h) on each component;
 *   a_I += sum_J m (R_I + R_J) f^n grad_I W    Gray, Monaghan & Swift's
 *                                      artificial stress, a tensor: R_I =
 *                                      Q diag(g(lambda)) Q^T / rho_I^2 from
 *                                      the principal stresses lambda of
 *                                      sigma_I (g = -eps lambda in tension,
 *                                      +eps_c lambda in compression), or
 *                                      the frozen R0 of the uniform state;
 *   L_I = sum_J (m / rho_J) (v_J - v_I) (x) grad_I W   (L^ab = dv^a/dx^b),
 *   dS_I/dt = 2G (D - tr(D) I / 3) + Omega S - S Omega,
 *             D = (L + L^T) / 2, Omega = (L - L^T) / 2 (the Jaumann rate:
 *             a rigid rotation turns S with the body).
 *
 * 1D is uniaxial strain (dS_xx/dt = (4G/3) L_xx) and 2D plane strain: the
 * deviator takes tr(D)/3 in every dimension and S_zz, which never feeds
 * back into the in-plane motion, is not carried.  The state holds the
 * deviation dS = S - S0 (as the density's is drho), so that a 1e-10
 * perturbation keeps its digits beside the prestress.  With G = 0 and
 * S0 = 0 nothing here runs (sim->solid is 0): the fluid's scheme is
 * untouched.
 *
 * As forces.c, it computes in the pass's units (sim.h): G, S0 and R0 are
 * held in them, the state's dS (the caller's units) is taken into them by
 * 2^-es, the velocity differences by us, and the stress rates leave per
 * the time unit by 2^es (exact powers of two).
 */

/* The (a, b) of the state's stress component c in dimension d, as the
 * analysis orders its block (plan/solid.h). */
static void component(size_t d, size_t c, size_t *a, size_t *b)
{
  int ia, ib;
  sphstab__solid_pair((int)d, (int)c, &ia, &ib);
  *a = (size_t)ia;
  *b = (size_t)ib;
}

size_t sphstab__solid_components(size_t d) { return (size_t)sphstab__solid_ns((int)d); }

/* The d x d tensor of ns state components u 2^e (symmetric) plus base
 * into t. */
static void tensor_of(size_t d, const double *base, const double *u, int e, double *t)
{
  size_t c, a, b, ns = sphstab__solid_components(d);
  for (a = 0; a < d * d; a++)
    t[a] = base[a];
  for (c = 0; c < ns; c++) {
    component(d, c, &a, &b);
    double x = sphstab__ldexp(u[c], e);
    t[a * d + b] += x;
    if (a != b)
      t[b * d + a] += x;
  }
}

/* The artificial stress tensor of the total stress sig (d x d) at density
 * rho into R: Q diag(kappa(lambda) lambda / rho^2) Q^T (Jacobi, to a few
 * eps of |sig|; an isotropic sig gives the fluid's scalar R times I). */
static void as_tensor(const sphstab_params *P, size_t d, const double *sig, double rho, double *R)
{
  double w[3], Q[9], g[3];
  size_t a, b, i;
  sphstab__symeig((int)d, sig, w, Q);
  for (i = 0; i < d; i++)
    g[i] = sphstab__sim_as(P, w[i], rho);
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      double s = 0.0;
      for (i = 0; i < d; i++)
        s += Q[a * d + i] * g[i] * Q[b * d + i];
      R[a * d + b] = s;
    }
}

int sphstab__solid_setup(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->q;
  size_t d = sim->dim, N = sim->count, a, b, c;
  double sig[9] = {0};
  sim->G = P->shear_modulus;
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++)
      sim->s0[a * d + b] = P->deviatoric_prestress[a * 3 + b];
  for (c = 0; c < sim->ns; c++) {
    component(d, c, &a, &b);
    sim->s0c[c] = sim->p.deviatoric_prestress[a * 3 + b]; /* the caller's units */
  }
  /* The frozen R0 of the total prestress sigma_iso(rho_bar) I + S0. */
  for (a = 0; a < d * d; a++)
    sig[a] = sim->s0[a];
  for (a = 0; a < d; a++)
    sig[a * d + a] += sphstab__sim_stress(sim, sim->rhos_bar, NULL);
  as_tensor(P, d, sig, sim->rhos_bar, sim->r0t);
  for (a = 0; a < d * d; a++)
    if (!sphstab__finite(sim->r0t[a]))
      return SPHSTAB_EDOM;
  sim->ten = (double *)calloc(3 * N * d * d, sizeof *sim->ten);
  if (sim->ten == NULL)
    return SPHSTAB_ENOMEM;
  sim->sfa = sim->ten;
  sim->sras = sim->ten + N * d * d;
  sim->lgrad = sim->ten + 2 * N * d * d;
  return SPHSTAB_OK;
}

void sphstab__solid_material(sphstab_sim *sim, const double *ds)
{
  const sphstab_params *P = &sim->q;
  const sphstab__form_type *form = sphstab__form_get(P->form);
  size_t d = sim->dim, dd = d * d, ns = sim->ns, i, a;
  int per_particle = sim->as_on && !P->as_frozen;
  sim->sq = ds;
  for (i = 0; i < sim->count; i++) {
    double S[9], *fa = sim->sfa + i * dd, rho = sim->rhos[i];
    double w = form->squared ? 1.0 / (rho * rho) : 1.0;
    tensor_of(d, sim->s0, ds + i * ns, -sim->es, S);
    for (a = 0; a < dd; a++)
      fa[a] = form->squared ? S[a] * w : S[a];
    if (per_particle) {
      for (a = 0; a < d; a++)
        S[a * d + a] += sim->sig[i];
      as_tensor(P, d, S, rho, sim->sras + i * dd);
    }
  }
}

void sphstab__solid_forces(const sphstab_sim *sim, double *acc)
{
  const sphstab_params *P = &sim->q;
  const sphstab__form_type *form = sphstab__form_get(P->form);
  size_t d = sim->dim, dd = d * d, p, a, b;
  double m = P->mass, rb2 = 1.0 / (sim->rhos_bar * sim->rhos_bar);
  int as_on = sim->as_on;
  const double *rho = sim->rhos;
  for (p = 0; p < sim->npair; p++) {
    size_t I = sim->pair[p].i, J = sim->pair[p].j;
    const double *g = sim->pg + p * d, *fi = sim->sfa + I * dd, *fj = sim->sfa + J * dd;
    const double *ri = as_on ? (P->as_frozen ? sim->r0t : sim->sras + I * dd) : NULL;
    const double *rj = as_on ? (P->as_frozen ? sim->r0t : sim->sras + J * dd) : NULL;
    double fas = as_on ? sphstab__sim_as_pow(sim->pw[p] / sim->wdp, P->as_n) : 0.0;
    for (a = 0; a < d; a++) {
      double ai = 0.0, aj = 0.0;
      for (b = 0; b < d; b++) {
        double fij, fji;
        /* The squared form's factors hold S / rho^2 already: its pair
         * factor is their sum (densities 1 here). */
        if (form->squared) {
          fij = fji = fi[a * d + b] + fj[a * d + b];
        } else {
          sphstab__form_pair(form, fi[a * d + b], fj[a * d + b], 0.0, rho[I], rho[J], rb2, &fij,
                             &fji);
        }
        if (as_on) {
          double t = (ri[a * d + b] + rj[a * d + b]) * fas;
          fij += t;
          fji += t;
        }
        ai += fij * g[b];
        aj += fji * g[b];
      }
      acc[I * d + a] += m * ai;
      acc[J * d + a] -= m * aj;
    }
  }
}

void sphstab__solid_rates(sphstab_sim *sim, const double *v, double *sdot)
{
  size_t d = sim->dim, dd = d * d, ns = sim->ns, N = sim->count, p, a, b, i, c;
  double m = sim->q.mass, G = sim->G, us = sim->us, *L = sim->lgrad;
  const double *rho = sim->rhos;
  memset(L, 0, N * dd * sizeof *L);
  for (p = 0; p < sim->npair; p++) {
    size_t I = sim->pair[p].i, J = sim->pair[p].j;
    const double *g = sim->pg + p * d;
    double wi = m / rho[J], wj = m / rho[I];
    for (a = 0; a < d; a++) {
      double dv = (v[J * d + a] - v[I * d + a]) * us; /* into the pass's units */
      for (b = 0; b < d; b++) {
        L[I * dd + a * d + b] += wi * dv * g[b];
        L[J * dd + a * d + b] += wj * dv * g[b];
      }
    }
  }
  for (i = 0; i < N; i++) {
    const double *Li = L + i * dd;
    double S[9], tr = 0.0;
    if (sim->held[i]) {
      for (c = 0; c < ns; c++)
        sdot[i * ns + c] = 0.0;
      continue;
    }
    tensor_of(d, sim->s0, sim->sq + i * ns, -sim->es, S);
    for (a = 0; a < d; a++)
      tr += Li[a * d + a];
    for (c = 0; c < ns; c++) {
      double Dab, jau = 0.0;
      size_t k;
      component(d, c, &a, &b);
      Dab = 0.5 * (Li[a * d + b] + Li[b * d + a]);
      /* (Omega S - S Omega)_ab = Omega_ak S_kb - S_ak Omega_kb. */
      for (k = 0; k < d; k++)
        jau += 0.5 * (Li[a * d + k] - Li[k * d + a]) * S[k * d + b] -
               S[a * d + k] * 0.5 * (Li[k * d + b] - Li[b * d + k]);
      sdot[i * ns + c] = 2.0 * G * (a == b ? Dab - tr / 3.0 : Dab) + jau;
    }
  }
  sphstab__sim_to_caller(sdot, N * ns, sim->es); /* per the time unit: dS/dt 2^ec */
}
