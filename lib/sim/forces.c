/* forces.c: the integrator's right-hand side in every dimension: one pair loop over the half list for the kernel values, the densities, the accelerations of the four forms and the drift and continuity rates. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/array.h"
#include "core/num.h"
#include "kernel/kernel.h"
#include "sim/sim.h"

/*
 * The scheme (docs/theory.md section 1; paper Eqs. 3.7, 3.10-3.18),
 * with x_IJ = x_I - x_J (so that grad_I W = W'(r) x_IJ / r):
 *
 *   a_I = sum_J m F_IJ grad_I W,
 *   Q_IJ = alpha rho_IJ c_IJ h (u_I - u_J).x_IJ / (r^2 + eps h^2)
 *          (pair means of rho and c; the paper's form freezes rho c at the
 *          uniform state), u the velocity the viscosity sees,
 *   summation: rho_I = m sum_J W(r_IJ), J = I included,
 *   continuity: d rho_I / dt = sum_J m (v_I - v_J).grad_I W,
 *   the artificial stress: F_IJ gains (R_I + R_J) f_IJ^n, f = W(r)/W(dp),
 *   R_I = kappa_I sigma_I / rho_I^2 or the frozen R0,
 *   XSPH: the drift v_I + eps_x sum_J (m / rho_bar_IJ) (v_J - v_I) W_IJ.
 *
 * A pass at the displacements x makes the list serve x, then runs over
 * the pairs once for W and grad_I W (kept per pair: the density, the force
 * and the rates read them), once per particle for the density, stress,
 * sound speed and the form's factors, and once over the pairs for the
 * accelerations.  It computes in the simulation's units (sim.h): each
 * pair vector times xs and each velocity difference times us on the way
 * in, the densities by 2^(d ea - eb), and its rates per the time unit
 * 2^ec on the way out (the accelerations times 2^(ea - ec), the drift
 * times 2^ec, the density rates times 2^(eb - (d + 1) ea + ec)), so that
 * nothing of order h^-(d+1) or m / dx^d is formed in the caller's units
 * (powers of two: the same bits at any scale).  Each pair loop is written once for dim components
 * and compiled for d = 1, 2, 3 (the table passes[]), so that the dimension is a constant inside it.
 *
 * The forms (a table until the analysis' form table is shared): with the
 * per-particle A_I = sigma_I / rho_I^a and U_I = 1 / rho_I, and the pair's
 * uu = U_I U_J (the paper's form: 1 / rho_bar^2, frozen),
 *
 *   F_IJ = (A_J + cross A_I) uu + Q_IJ uu   (scaled: paper, asymmetric, difference)
 *   F_IJ = (A_J + cross A_I) + Q_IJ uu      (the symmetric form, a = 2),
 *
 * cross 0 (paper, asymmetric), 1 (symmetric), -1 (difference): sigma/rho^2
 * once per particle, no division and no switch per pair, and the
 * difference form's sigma_J - sigma_I formed before it is scaled.  F_JI
 * swaps I and J; the symmetric form's F_IJ = F_JI to the bit, so it
 * conserves momentum to round-off.  (A stress tensor makes A_I a matrix and
 * F_IJ a d x d factor: Q_IJ times the identity.)
 */

static const struct {
  int a;        /* the power of 1/rho in A: 0 or 2 */
  double cross; /* the weight of A_I in F_IJ */
  int scaled;   /* the stress part is multiplied by uu */
  int frozen;   /* rho_bar in uu and in the viscosity's rho c */
} forms[] = {
    [SPHSTAB_FORM_PAPER] = {.a = 0, .cross = 0.0, .scaled = 1, .frozen = 1},
    [SPHSTAB_FORM_ASYMMETRIC] = {.a = 0, .cross = 0.0, .scaled = 1, .frozen = 0},
    [SPHSTAB_FORM_SYMMETRIC] = {.a = 2, .cross = 1.0, .scaled = 0, .frozen = 0},
    [SPHSTAB_FORM_DIFFERENCE] = {.a = 0, .cross = -1.0, .scaled = 1, .frozen = 0},
};

/* Inlined into each dimension's copy of a pair loop (the compiler may not
 * inline a large static function three times otherwise). */
#if defined(__GNUC__)
#define PAIR_LOOP static inline __attribute__((always_inline))
#else
#define PAIR_LOOP static inline
#endif

/* ------------------------------------------------------------------------ */
/* The pair list                                                             */

int sphstab__sim_pairs(sphstab_sim *sim, size_t cap)
{
  size_t d = sim->dim, np = sim->npair, per = sizeof *sim->pair + (2 * d + 1) * sizeof(double);
  sphstab__pair *pair = cap <= (size_t)-1 / per ? (sphstab__pair *)malloc(cap * per) : NULL;
  double *d0, *g, *w;
  if (pair == NULL)
    return SPHSTAB_ENOMEM;
  d0 = (double *)(pair + cap);
  g = d0 + cap * d;
  w = g + cap * d;
  if (sim->pair != NULL) {
    memcpy(pair, sim->pair, np * sizeof *pair);
    memcpy(d0, sim->pd0, np * d * sizeof *d0);
    memcpy(g, sim->pg, np * d * sizeof *g);
    memcpy(w, sim->pw, np * sizeof *w);
    free(sim->pair);
  }
  sim->pair = pair;
  sim->pd0 = d0;
  sim->pg = g;
  sim->pw = w;
  sim->pcap = cap;
  return SPHSTAB_OK;
}

int sphstab__sim_push(sphstab_sim *sim, size_t i, size_t j, const double *d0)
{
  size_t d = sim->dim, np = sim->npair, a;
  /* On failure the list is incomplete: the next pass must rebuild it. */
  if (np >= sim->pcap && (sim->pcap > ((size_t)-1 - 16) / 2 ||
                          sphstab__sim_pairs(sim, 2 * sim->pcap + 16) != SPHSTAB_OK)) {
    sim->invalid = 1;
    return SPHSTAB_ENOMEM;
  }
  sim->pair[np].i = i;
  sim->pair[np].j = j;
  for (a = 0; a < d; a++)
    sim->pd0[np * d + a] = d0[a];
  sim->npair = np + 1;
  return SPHSTAB_OK;
}

/* ------------------------------------------------------------------------ */
/* The pair loops, once for d components                                     */

/* What a pair loop reads of the list and the kernel, in locals: the loop's
 * stores (any double) would otherwise make the compiler reload them for
 * every pair. */
typedef struct {
  const sphstab__pair *pair;
  const double *d0;
  double *pg, *pw;
  const sphstab_kernel *k;
  kernel_fn fn; /* the kernel's f, f' (and f'' unless it has fd) in the simulation's dimension */
  double kappa, hi; /* the support, 1/h */
  double wn, gn;    /* C_d / h^d and C_d / h^(d+1) */
  double xs;        /* lengths into the pass's units */
  size_t np;
} pair_view;

PAIR_LOOP pair_view view_of(const sphstab_sim *sim)
{
  pair_view L = {
      sim->pair,     sim->pd0,
      sim->pg,       sim->pw,
      sim->k,        sim->k->fd[sim->dim - 1] ? sim->k->fd[sim->dim - 1] : sim->k->fn[sim->dim - 1],
      sim->k->kappa, 1.0 / sim->q.h,
      sim->wnorm,    sim->gnorm,
      sim->xs,       sim->npair};
  return L;
}

/* The pair vector x_I - x_J of pair p at x (the caller's units) into r, in
 * the pass's; its length. */
PAIR_LOOP double pair_vec(const pair_view *L, const double *x, size_t p, size_t I, size_t J,
                          double *r, size_t d)
{
  size_t a;
  double r2 = 0.0;
  for (a = 0; a < d; a++) {
    r[a] = (L->d0[p * d + a] + (x[I * d + a] - x[J * d + a])) * L->xs;
    r2 += r[a] * r[a];
  }
  return d == 1 ? fabs(r[0]) : sqrt(r2);
}

/* W and grad_I W = W'(r) x_IJ / r of pair p (I, J) at x into pw and pg (the
 * kernel zero outside its support, as sphstab__kernel_f); the pair's vector
 * into r, its length returned. */
PAIR_LOOP double pair_kernel(const pair_view *L, const double *x, size_t p, size_t I, size_t J,
                             double *r, size_t d, int inl)
{
  size_t a;
  double f[3] = {0.0, 0.0, 0.0}, rr = pair_vec(L, x, p, I, J, r, d), q = rr * L->hi;
  double *g = L->pg + p * d;
  if (q < L->kappa) {
    /* f and f' inline for the kernels kernel.h has them for (inl, a
     * constant in each copy of the loops: the same bits as fn), else
     * through the table's fd (f and f' only) or, for a kernel without
     * one (user kernels), fn. */
    if (inl == SPHSTAB__INL_CUBIC)
      sphstab__cubic_fd(q, &f[0], &f[1]);
    else if (inl == SPHSTAB__INL_QUARTIC || inl == SPHSTAB__INL_QUINTIC)
      sphstab__bspline_fd(inl == SPHSTAB__INL_QUINTIC, q, &f[0], &f[1], NULL);
    else
      L->fn(L->k, q, f);
  }
  L->pw[p] = L->wn * f[0];
  if (d == 1) { /* sign(x_IJ) W', exactly */
    g[0] = r[0] > 0.0 ? L->gn * f[1] : r[0] < 0.0 ? -L->gn * f[1] : 0.0;
  } else {
    double gs = rr > 0.0 ? L->gn * f[1] / rr : 0.0;
    for (a = 0; a < d; a++)
      g[a] = gs * r[a];
  }
  return rr;
}

/* The pair values of every pair at x, and the sums W(0) + sum_J W_IJ of a
 * summation density into sim->tmp. */
PAIR_LOOP void kernel_loop(sphstab_sim *sim, const double *x, size_t d, int inl)
{
  pair_view L = view_of(sim);
  size_t p, i;
  double *s = sim->tmp;
  for (i = 0; i < sim->count; i++)
    s[i] = sim->w0;
  for (p = 0; p < L.np; p++) {
    double r[3];
    size_t I = L.pair[p].i, J = L.pair[p].j;
    pair_kernel(&L, x, p, I, J, r, d, inl);
    s[I] += L.pw[p]; /* the summation's sum_J W, J = I included */
    s[J] += L.pw[p];
  }
}

/* 1 if some particle has moved more than skin/2 from its position at the
 * build. */
PAIR_LOOP int moved_loop(const sphstab_sim *sim, const double *x, size_t d)
{
  size_t i, a, N = sim->count;
  const double *xb = sim->xib;
  double sk = sim->skin * sim->xs, half2 = 0.25 * sk * sk; /* in the pass's units: no overflow */
  for (i = 0; i < N; i++) {
    double m2 = 0.0;
    for (a = 0; a < d; a++) {
      double u = (x[i * d + a] - xb[i * d + a]) * sim->xs;
      m2 += u * u;
    }
    if (!(m2 <= half2))
      return 1;
  }
  return 0;
}

/* The accelerations at x with u in the viscosity into acc (the pass's
 * units), from the per-particle values of material() and the pair values:
 * kernel_loop's, or (fused) computed and kept here. */
PAIR_LOOP void force_loop(sphstab_sim *sim, const double *x, const double *u, double *acc, size_t d,
                          int fused, sphstab_form form, int inl)
{
  const sphstab_params *P = &sim->q;
  pair_view L = view_of(sim);
  size_t p, a;
  double m = P->mass, ah = P->alpha * P->h, eh2 = P->epsilon * P->h * P->h, us = sim->us;
  double cross = forms[form].cross, rcb = sim->rhos_bar * sim->cs_bar;
  double rb2 = 1.0 / (sim->rhos_bar * sim->rhos_bar), wdp = sim->wdp, asn = P->as_n;
  /* A solid's artificial stress is a tensor: solid.c adds all of it. */
  int visc = P->alpha > 0.0, approach = sim->visc == SPHSTAB_VISC_APPROACH,
      as_on = sim->as_on && !sim->solid;
  int frozen = forms[form].frozen, scaled = forms[form].scaled;
  const double *A = sim->fa, *U = sim->fu, *rho = sim->rhos, *cs = sim->cs, *ras = sim->ras;
  memset(acc, 0, sim->count * d * sizeof *acc);
  for (p = 0; p < L.np; p++) {
    size_t I = L.pair[p].i, J = L.pair[p].j;
    const double *g = L.pg + p * d;
    double uu, fij, fji, Q = 0.0, r[3], rr = fused ? pair_kernel(&L, x, p, I, J, r, d, inl) : 0.0;
    if (L.pw[p] == 0.0) { /* outside the support (the list has a skin)? */
      int zero = 1;
      for (a = 0; a < d; a++)
        zero &= g[a] == 0.0;
      if (zero)
        continue;
    }
    uu = frozen ? rb2 : U[I] * U[J];
    if (visc) {
      double vx = 0.0; /* (u_I - u_J).x_IJ */
      if (!fused)
        rr = pair_vec(&L, x, p, I, J, r, d);
      for (a = 0; a < d; a++)
        vx += (u[I * d + a] - u[J * d + a]) * r[a];
      vx *= us; /* the velocities into the pass's units */
      if (!approach || vx < 0.0) {
        double rc = frozen ? rcb : 0.5 * (rho[I] + rho[J]) * 0.5 * (cs[I] + cs[J]);
        Q = ah * rc * vx / (rr * rr + eh2);
      }
    }
    fij = cross != 0.0 ? A[J] + cross * A[I] : A[J];
    fji = cross != 0.0 ? A[I] + cross * A[J] : A[I];
    if (scaled) {
      fij = (fij + Q) * uu;
      fji = (fji + Q) * uu;
    } else {
      fij += Q * uu;
      fji += Q * uu;
    }
    if (as_on) { /* (R_I + R_J) f^n, in every form */
      double t = (ras[I] + ras[J]) * sphstab__sim_as_pow(L.pw[p] / wdp, asn);
      fij += t;
      fji += t;
    }
    for (a = 0; a < d; a++) {
      acc[I * d + a] += m * fij * g[a];
      acc[J * d + a] -= m * fji * g[a];
    }
  }
}

/* The drift rate v + XSPH(v) into xdot and the continuity rate
 * sum_J m (v_I - v_J).grad_I W into rdot (NULL: not wanted), from the pair
 * values and densities of the last pass. */
PAIR_LOOP void rate_loop(const sphstab_sim *sim, const double *v, double *xdot, double *rdot,
                         size_t d)
{
  pair_view L = view_of(sim);
  size_t p, a;
  double m = sim->q.mass, ex = sim->p.xsph_epsilon;
  const double *rho = sim->rhos;
  if (xdot) {
    memcpy(xdot, v, sim->count * d * sizeof *xdot); /* times 2^ec below */
    for (p = 0; p < (sim->xsph_on ? L.np : 0); p++) {
      size_t I = L.pair[p].i, J = L.pair[p].j;
      double c;
      if (L.pw[p] == 0.0)
        continue;
      c = ex * m * L.pw[p] / (0.5 * (rho[I] + rho[J]));
      for (a = 0; a < d; a++) {
        double dv = v[J * d + a] - v[I * d + a];
        xdot[I * d + a] += c * dv;
        xdot[J * d + a] -= c * dv;
      }
    }
    sphstab__sim_to_caller(xdot, sim->count * d, sim->ec); /* per the time unit */
  }
  if (rdot) {
    memset(rdot, 0, sim->count * sizeof *rdot);
    for (p = 0; p < L.np; p++) {
      size_t I = L.pair[p].i, J = L.pair[p].j;
      double s = 0.0;
      for (a = 0; a < d; a++)
        s += (v[I * d + a] - v[J * d + a]) * L.pg[p * d + a];
      rdot[I] += m * s;
      rdot[J] += m * s;
    }
    /* m grad W in the pass's units, the velocities the caller's; per the
     * time unit. */
    sphstab__sim_to_caller(rdot, sim->count, sim->eb - ((int)d + 1) * sim->ea + sim->ec);
  }
}

/* Each dimension's copy of the loops, and of the force loop one per form
 * and kind of pass (the kernel values fused into it unless a summation
 * density needed them first), and of the loops that evaluate the kernel
 * one per inline kernel (INL, kernel.h; 0 through the table's fn): the
 * dimension, the form and the kernel are constants inside each.
 * passes[dim] holds them, kernels by inl, forces by form, by fused and
 * (fused) by inl. */
typedef void (*force_fn)(sphstab_sim *sim, const double *x, const double *u, double *acc);
typedef void (*kernels_fn)(sphstab_sim *sim, const double *x);
#define NINL 4 /* SPHSTAB__INL_NONE ... SPHSTAB__INL_QUINTIC */
#define FORCES(D, F, FU, K)                                                                        \
  static void forces_##D##_##F##_##FU##_##K(sphstab_sim *sim, const double *x, const double *u,    \
                                            double *acc)                                           \
  {                                                                                                \
    force_loop(sim, x, u, acc, D, FU, SPHSTAB_FORM_##F, K);                                        \
  }
#define FUSED(D, F)                                                                                \
  FORCES(D, F, 0, 0) FORCES(D, F, 1, 0) FORCES(D, F, 1, 1) FORCES(D, F, 1, 2) FORCES(D, F, 1, 3)
#define KERNELS(D, K)                                                                              \
  static void kernels_##D##_##K(sphstab_sim *sim, const double *x) { kernel_loop(sim, x, D, K); }
#define ALL_KERNELS(D) KERNELS(D, 0) KERNELS(D, 1) KERNELS(D, 2) KERNELS(D, 3)
#define DIMENSION(D)                                                                               \
  ALL_KERNELS(D)                                                                                   \
  static int moved_##D(const sphstab_sim *sim, const double *x) { return moved_loop(sim, x, D); }  \
  static void rates_##D(const sphstab_sim *sim, const double *v, double *xdot, double *rdot)       \
  {                                                                                                \
    rate_loop(sim, v, xdot, rdot, D);                                                              \
  }                                                                                                \
  FUSED(D, PAPER) FUSED(D, ASYMMETRIC) FUSED(D, SYMMETRIC) FUSED(D, DIFFERENCE)
DIMENSION(1)
DIMENSION(2)
DIMENSION(3)
/* clang-format off */
#define FORM(D, F) {{forces_##D##_##F##_0_0, forces_##D##_##F##_0_0,                                  \
                     forces_##D##_##F##_0_0, forces_##D##_##F##_0_0},                                 \
                    {forces_##D##_##F##_1_0, forces_##D##_##F##_1_1,                                  \
                     forces_##D##_##F##_1_2, forces_##D##_##F##_1_3}}
#define PASS(D) {{kernels_##D##_0, kernels_##D##_1, kernels_##D##_2, kernels_##D##_3},                 \
                 moved_##D, rates_##D,                                                               \
                 {FORM(D, PAPER), FORM(D, ASYMMETRIC), FORM(D, SYMMETRIC), FORM(D, DIFFERENCE)}}
/* clang-format on */

static const struct {
  kernels_fn kernels[NINL];
  int (*moved)(const sphstab_sim *sim, const double *x);
  void (*rates)(const sphstab_sim *sim, const double *v, double *xdot, double *rdot);
  force_fn forces[4][2][NINL];
} passes[4] = {{{0}, 0, 0, {{{0}}}}, PASS(1), PASS(2), PASS(3)}; /* indexed by dim */

/* The inline kernel of sim's pass (0: through fn). */
static int inl_of(const sphstab_sim *sim)
{
  return sim->k->inl > 0 && sim->k->inl < NINL ? sim->k->inl : SPHSTAB__INL_NONE;
}

int sphstab__sim_list(sphstab_sim *sim, const double *x)
{
  if (!sim->invalid && !passes[sim->dim].moved(sim, x) &&
      !(sim->nb->stale && sim->nb->stale(sim, x)))
    return SPHSTAB_OK;
  sim->npair = 0;
  if (sim->nb->build(sim, x) != SPHSTAB_OK)
    return SPHSTAB_ENOMEM;
  sim->invalid = 0;
  memcpy(sim->xib, x, sim->count * sim->dim * sizeof *x);
  sim->rebuilds++;
  return SPHSTAB_OK;
}

/* ------------------------------------------------------------------------ */
/* Per particle                                                              */

/* The densities of the free particles at (x, drho) for the estimator into
 * rho, from the pair values of the pass (summation). */
static void densities(sphstab_sim *sim, sphstab_density estimator, const double *x,
                      const double *drho, double *rho)
{
  size_t i;
  if (estimator == SPHSTAB_DENSITY_NEIGHBOUR) {
    sim->nb->volume(sim, x, rho);
  } else if (estimator == SPHSTAB_DENSITY_SUMMATION) {
    /* m sum_J W(r_IJ), J = I included, from kernel_loop's sums (the
     * pass's units, then the caller's). */
    int e = sim->eb - (int)sim->dim * sim->ea;
    for (i = 0; i < sim->count; i++)
      if (!sim->held[i])
        rho[i] = sphstab__ldexp(sim->q.mass * sim->tmp[i], e);
  } else {
    /* Continuity: the state is the deviation drho, kept apart from the
     * uniform value so that increments far below rho_bar's last bit add up
     * (as displacements do for the positions). */
    for (i = 0; i < sim->count; i++)
      if (!sim->held[i])
        rho[i] = sim->rho_bar + drho[i];
  }
}

/* The per-particle values of a force pass from sim->rho: sigma_I, c_I (the
 * viscosity needs it), the artificial stress R_I (the frozen R0 or
 * kappa(sigma_I) sigma_I / rho_I^2) and the form's A_I and U_I; EBLOWUP if
 * the density of a free particle is not finite. */
static int material(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->q;
  const sphstab__eos_type *eos = sphstab__eos_get(P->eos);
  int sq = forms[P->form].a == 2, frozen = forms[P->form].frozen;
  int e = (int)sim->dim * sim->ea - sim->eb, linear = P->eos == SPHSTAB_EOS_LINEAR;
  /* The linear EOS's sound speed sqrt(K rho0) / rho, its constant once
   * (eos.c's linear row forms it the same way: the same bits). */
  double ck = linear ? sqrt(P->bulk_modulus * P->rho0) : 0.0;
  size_t i;
  for (i = 0; i < sim->count; i++) {
    double rho, ir, c, sig, dsig;
    if (!sim->held[i] && !sphstab__finite(sim->rho[i]))
      return SPHSTAB_EBLOWUP;
    /* The density in the pass's units (exact), and everything from it. */
    rho = sim->held[i] ? sim->rhos_bar : sphstab__ldexp(sim->rho[i], e);
    ir = 1.0 / rho;
    if (linear) { /* the table's linear row inline (no sigma' here) */
      sig = sphstab__eos_linear_sigma(rho, ir, P->rho0, P->bulk_modulus);
      c = ck * ir;
    } else {
      eos->state(rho, ir, P->rho0, P->bulk_modulus, P->gamma, P->background_pressure, &sig, &c,
                 &dsig);
    }
    sim->rhos[i] = rho;
    sim->sig[i] = sig;
    sim->cs[i] = c > 0.0 ? c : 0.0;
    if (sim->as_on)
      sim->ras[i] = P->as_frozen ? sim->r0 : sphstab__sim_as(P, sig, rho);
    sim->fa[i] = sq ? sig / (rho * rho) : sig;
    if (!frozen)
      sim->fu[i] = ir;
  }
  return SPHSTAB_OK;
}

int sphstab__sim_density(sphstab_sim *sim, sphstab_density estimator, double *rho)
{
  int st;
  if (estimator != SPHSTAB_DENSITY_CONTINUITY &&
      (st = sphstab__sim_list(sim, sim->xi)) != SPHSTAB_OK)
    return st;
  if (estimator == SPHSTAB_DENSITY_SUMMATION)
    passes[sim->dim].kernels[inl_of(sim)](sim, sim->xi);
  densities(sim, estimator, sim->xi, sim->drho, rho);
  return SPHSTAB_OK;
}

/* ------------------------------------------------------------------------ */
/* The system of the time integrators (scheme/step.h)                       */

int sphstab__sim_accel(void *params, const double *q, const double *u, double *acc)
{
  sphstab_sim *sim = (sphstab_sim *)params;
  size_t M = sim->count * sim->dim;
  int st = sphstab__sim_list(sim, q);
  if (st != SPHSTAB_OK)
    return st;
  if (sim->p.density == SPHSTAB_DENSITY_SUMMATION)
    passes[sim->dim].kernels[inl_of(sim)](sim, q);
  densities(sim, sim->p.density, q, q + M, sim->rho);
  if ((st = material(sim)) != SPHSTAB_OK)
    return st;
  if (sim->solid)
    sphstab__solid_material(sim, q + (sim->ds - sim->xi));
  passes[sim->dim].forces[sim->p.form][sim->p.density != SPHSTAB_DENSITY_SUMMATION][inl_of(sim)](
      sim, q, u, acc);
  if (sim->solid)
    sphstab__solid_forces(sim, acc);
  sphstab__sim_to_caller(acc, M, sim->ea - sim->ec); /* per the time unit: a 2^ec */
  return SPHSTAB_OK;
}

void sphstab__sim_rates(void *params, const double *v, double *r)
{
  sphstab_sim *sim = (sphstab_sim *)params;
  size_t M = sim->count * sim->dim;
  int cont = sim->p.density == SPHSTAB_DENSITY_CONTINUITY;
  passes[sim->dim].rates(sim, v, r, cont ? r + M : NULL);
  if (sim->solid)
    sphstab__solid_rates(sim, v, r + (sim->ds - sim->xi));
}
