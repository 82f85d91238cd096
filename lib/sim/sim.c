/* sim.c: the thin 1D SPH integrator that runs the analysed schemes term for term. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/array.h"
#include "core/num.h"
#include "kernel/kernel.h"
#include "kernel/lattice.h"
#include "scheme/step.h"
#include "sim/sim.h"

/*
 * The scheme (docs/theory.md sections 1 and 4; paper Eqs. 3.7, 3.10-3.18):
 *
 *   a_I = sum_J m F_IJ dW(x_I - x_J)/dx_I,
 *   v^{n+1/2} = v^{n-1/2} + dt a(x^n, v^{n-1/2}),  x^{n+1} = x^n + dt v^{n+1/2},
 *
 * with F_IJ of the chosen form, sigma = -K (rho - rho0)/rho of the chosen
 * density estimator, and Q_IJ = alpha rho c h v_JI x_JI / (x_JI^2 + eps h^2)
 * with the lagged velocity v^{n-1/2}.  Continuity density:
 * rho^{n+1} = rho^n + dt sum_J m (v_I - v_J)^{n+1/2} dW(x_I^n - x_J^n)/dx_I.
 *
 * The schemes (the shared definitions of the analysis and the
 * integrator; docs/api.md, "Schemes"), each run term for term:
 *   - artificial stress: F_IJ of every form gains (R_I + R_J) f_IJ^n with
 *     f_IJ = W(r_IJ)/W(dp), R_I = kappa_I sigma_I / rho_I^2, kappa_I = -eps
 *     in tension (sigma_I > 0), +eps_c in compression, 0 at sigma_I = 0;
 *     or the frozen R0 of the uniform state;
 *   - XSPH: the drift x^{new} = x + dt [v_I + eps_x sum_J (m / rho_bar_IJ)
 *     (v_J - v_I) W_IJ] at the positions and densities before the drift;
 *   - the Tait and polytropic equations of state in sigma_I and c_I;
 *   - the integrators KDK and PEC ("Time integrators" below).
 * With every new field at its default, each operation is the one above in
 * the same order, so results are bit-identical to the leapfrog alone.
 *
 * Particle i sits at i dx + xi_i; a pair's separation is formed as the
 * lattice part (an integer number of dx, including the periodic image
 * shift) plus the difference of displacements, so perturbations far below
 * the lattice spacing keep their precision on long chains.
 *
 * Neighbours: a half pair list of all pairs closer than kappa h + skin, built
 * from the 1D order (particles sorted by position on the line or ring, then
 * a walk up the order).  It stays exact until some particle has moved by
 * skin/2 since the build; the step checks that (and, for the neighbour-volume
 * density, that no two neighbours have crossed) and rebuilds when needed.
 */

#define SKIN 0.25 /* in units of dx */

#define XI_MAX_BOXES SPHSTAB__XI_MAX_BOXES

/* Lattice separation of particles a and b, a's site minus b's image. */
static double lattice(const sphstab_sim *sim, size_t a, size_t b, long w)
{
  return ((double)a - (double)b - (double)w * (double)sim->n) * sim->p.dx;
}

/* Sort the ranks by position key (insertion sort: the order changes
 * little between builds, so this is O(n) in practice). */
static void sort_ranks(sphstab_sim *sim)
{
  size_t k, n = sim->n;
  for (k = 1; k < n; k++) {
    size_t r = sim->rank[k], j = k;
    double key = sim->key[r];
    while (j > 0 && sim->key[sim->rank[j - 1]] > key) {
      sim->rank[j] = sim->rank[j - 1];
      j--;
    }
    sim->rank[j] = r;
  }
}

/* Image shift of particle J seen from I when J follows I in ring order
 * after c wraps (see the comment at the top). */
static long image(const sphstab_sim *sim, size_t I, size_t J, long c)
{
  return sim->periodic ? c - sim->unwrap[J] + sim->unwrap[I] : 0;
}

/* Sort keys: each particle's position on the line, or on the ring with its
 * number of wraps. */
static void position_keys(sphstab_sim *sim)
{
  size_t k;
  for (k = 0; k < sim->n; k++) {
    double x = (double)k * sim->p.dx + sim->xi[k];
    if (sim->periodic) {
      double u = floor(x / sim->L);
      sim->unwrap[k] = (long)u;
      sim->key[k] = x - u * sim->L;
    } else {
      sim->key[k] = x;
    }
  }
}

/* Make room for pair np: grow the pair list and its per-pair gradients
 * and kernel values together.  On failure the list is incomplete, so the next step must
 * rebuild it. */
static int pair_room(sphstab_sim *sim, size_t np)
{
  size_t cap;
  sphstab__pair *q;
  double *g;
  if (np < sim->pcap)
    return SPHSTAB_OK;
  if (sim->pcap > ((size_t)-1 / sizeof *q - 16) / 2) {
    sim->invalid = 1;
    return SPHSTAB_ENOMEM;
  }
  cap = 2 * sim->pcap + 16;
  q = (sphstab__pair *)realloc(sim->pair, cap * sizeof *q);
  if (q != NULL)
    sim->pair = q;
  g = q ? (double *)realloc(sim->pgrad, cap * sizeof *g) : NULL;
  if (g != NULL)
    sim->pgrad = g;
  g = g ? (double *)realloc(sim->pw, cap * sizeof *g) : NULL;
  if (g == NULL) {
    sim->invalid = 1;
    return SPHSTAB_ENOMEM;
  }
  sim->pw = g;
  sim->pcap = cap;
  return SPHSTAB_OK;
}

/* Walk up the order from rank k and append the pairs closer than the
 * list's reach to the pair list at *np. */
static int walk(sphstab_sim *sim, size_t k, size_t *np)
{
  size_t n = sim->n, I = sim->rank[k], t;
  double reach = sim->kh + sim->skin;
  for (t = 1; t < n; t++) {
    size_t kk = k + t, J;
    long w;
    double d0;
    if (kk >= n && !sim->periodic)
      break;
    J = sim->rank[kk % n];
    w = image(sim, I, J, (long)(kk / n));
    d0 = lattice(sim, I, J, w);
    if (-(d0 + (sim->xi[I] - sim->xi[J])) >= reach) /* x_J^image - x_I */
      break;
    if (pair_room(sim, *np) != SPHSTAB_OK)
      return SPHSTAB_ENOMEM;
    sim->pair[*np].i = I;
    sim->pair[*np].j = J;
    sim->pair[*np].d0 = d0;
    (*np)++;
  }
  return SPHSTAB_OK;
}

/* Build the rank order, the gaps between rank neighbours and the pair list;
 * SPHSTAB_ENOMEM if the pair list cannot grow (then marked invalid). */
static int build(sphstab_sim *sim)
{
  size_t n = sim->n, k, np = 0;
  position_keys(sim);
  sort_ranks(sim);
  for (k = 0; k < n; k++) {
    /* Gap to the next rank (ring: the last wraps to the first). */
    if (k + 1 < n || sim->periodic) {
      size_t I = sim->rank[k], J = sim->rank[(k + 1) % n];
      sim->gap0[k] = -lattice(sim, I, J, image(sim, I, J, k + 1 < n ? 0 : 1));
      sim->gapj[k] = J;
    }
    if (walk(sim, k, &np) != SPHSTAB_OK)
      return SPHSTAB_ENOMEM;
  }
  sim->npair = np;
  sim->invalid = 0;
  memcpy(sim->xib, sim->xi, n * sizeof *sim->xi);
  sim->rebuilds++;
  return SPHSTAB_OK;
}

/* 1 if the pair list may have become incomplete (a particle moved by more
 * than skin/2 since the build) or, for the neighbour-volume density, two
 * rank neighbours crossed. */
static int stale(const sphstab_sim *sim)
{
  size_t i, n = sim->n;
  double half = 0.5 * sim->skin;
  if (sim->invalid)
    return 1;
  for (i = 0; i < n; i++)
    if (fabs(sim->xi[i] - sim->xib[i]) > half)
      return 1;
  if (sim->p.density == SPHSTAB_DENSITY_NEIGHBOUR) {
    size_t ngap = sim->periodic ? n : n - 1;
    for (i = 0; i < ngap; i++) {
      size_t I = sim->rank[i], J = sim->gapj[i];
      if (!(sim->gap0[i] + (sim->xi[J] - sim->xi[I]) > 0.0))
        return 1;
    }
  }
  return 0;
}

/* The neighbour-volume density 2m / (x_{l+1} - x_{l-1}) of the free
 * particles, by rank; scratch holds the gaps. */
static void neighbour_volume(const sphstab_sim *sim, double *rho, double *scratch)
{
  size_t n = sim->n, i, ngap = sim->periodic ? n : n - 1;
  double m = sim->p.mass;
  for (i = 0; i < ngap; i++) {
    size_t I = sim->rank[i], J = sim->gapj[i];
    scratch[i] = sim->gap0[i] + (sim->xi[J] - sim->xi[I]);
  }
  for (i = 0; i < n; i++) {
    size_t I = sim->rank[i];
    if (sim->held[I])
      continue;
    /* A free particle at an end of a fixed-ends chain (it has passed
     * through the held particles, which late in a clumping run happens)
     * has one neighbour: the one-sided volume. */
    if (!sim->periodic && i == 0)
      rho[I] = m / scratch[0];
    else if (!sim->periodic && i + 1 == n)
      rho[I] = m / scratch[n - 2];
    else
      rho[I] = 2.0 * m / (scratch[i] + scratch[i > 0 ? i - 1 : n - 1]);
  }
}

/* The summation density m sum_J W(|x_I - x_J|) (J = I included) of the free
 * particles; scratch holds the sums. */
static void summation(const sphstab_sim *sim, double *rho, double *scratch)
{
  size_t n = sim->n, i, p;
  double c1 = sim->k->norm[0] / sim->p.h, hi = 1.0 / sim->p.h;
  for (i = 0; i < n; i++)
    scratch[i] = sim->w0;
  for (p = 0; p < sim->npair; p++) {
    const sphstab__pair *q = &sim->pair[p];
    double r = q->d0 + (sim->xi[q->i] - sim->xi[q->j]), f[3];
    sphstab__kernel_f(sim->k, 1, fabs(r) * hi, f);
    scratch[q->i] += c1 * f[0];
    scratch[q->j] += c1 * f[0];
  }
  for (i = 0; i < n; i++)
    if (!sim->held[i])
      rho[i] = sim->p.mass * scratch[i];
}

/* Densities of the free particles into rho from the current positions, for
 * the chosen estimator (continuity: from its state drho); held particles
 * are not written.  scratch has room for n values. */
static void densities(const sphstab_sim *sim, sphstab_density estimator, double *rho,
                      double *scratch)
{
  size_t i;
  if (estimator == SPHSTAB_DENSITY_NEIGHBOUR) {
    neighbour_volume(sim, rho, scratch);
  } else if (estimator == SPHSTAB_DENSITY_SUMMATION) {
    summation(sim, rho, scratch);
  } else {
    /* Continuity: the state is the perturbation drho, kept apart from the
     * uniform value so that increments far below rho_bar's last bit add up
     * (as displacements do for the positions). */
    for (i = 0; i < sim->n; i++)
      if (!sim->held[i])
        rho[i] = sim->rho_bar + sim->drho[i];
  }
}

/* f^n of the artificial stress: n = 4 (the default) by two squarings. */
static double as_pow(double f, double n)
{
  double f2 = f * f;
  return n == 4.0 ? f2 * f2 : pow(f, n);
}

/* Accelerations a^n of all particles (held ones are ignored later), with
 * sim->v in the viscosity; for continuity density also stores each pair's
 * kernel gradient, for XSPH its kernel value. */
static void accelerations(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->p;
  size_t n = sim->n, i, p;
  double m = P->mass, hi = 1.0 / P->h, c2 = sim->k->norm[0] * hi * hi, c1 = sim->k->norm[0] / P->h;
  double rb2 = 1.0 / (sim->rho_bar * sim->rho_bar), ah = P->alpha * P->h, eh2 = P->epsilon * P->h * P->h;
  int visc = P->alpha > 0.0, approach = sim->visc == SPHSTAB_VISC_APPROACH;
  int cont = P->density == SPHSTAB_DENSITY_CONTINUITY;

  sphstab__sim_material(sim, visc);
  for (i = 0; i < n; i++)
    sim->acc[i] = 0.0;
  for (p = 0; p < sim->npair; p++) {
    const sphstab__pair *q = &sim->pair[p];
    size_t I = q->i, J = q->j;
    double r = q->d0 + (sim->xi[I] - sim->xi[J]), f[3], g, fij, fji, Q = 0.0;
    double ri, rj;
    sphstab__kernel_f(sim->k, 1, fabs(r) * hi, f);
    g = r > 0.0 ? c2 * f[1] : r < 0.0 ? -c2 * f[1] : 0.0; /* dW(x_I - x_J)/dx_I */
    if (cont)
      sim->pgrad[p] = g;
    if (sim->xsph_on)
      sim->pw[p] = c1 * f[0];
    if (f[1] == 0.0 && f[0] == 0.0)
      continue; /* outside the support (the list has a skin) */
    ri = sim->rho[I];
    rj = sim->rho[J];
    if (visc) {
      double vx = (sim->v[J] - sim->v[I]) * (-r); /* v_JI x_JI */
      if (!approach || vx < 0.0) {
        double rc;
        if (P->form == SPHSTAB_FORM_PAPER)
          rc = sim->rho_bar * sim->c_bar; /* frozen, as the paper's Q = alpha' rho c dv */
        else
          rc = 0.5 * (ri + rj) * 0.5 * (sim->cs[I] + sim->cs[J]);
        Q = ah * rc * vx / (r * r + eh2);
      }
    }
    switch (P->form) {
    case SPHSTAB_FORM_ASYMMETRIC:
      fij = (sim->sig[J] + Q) / (ri * rj);
      fji = (sim->sig[I] + Q) / (ri * rj);
      break;
    case SPHSTAB_FORM_SYMMETRIC:
      fij = fji = sim->sig[I] / (ri * ri) + sim->sig[J] / (rj * rj) + Q / (ri * rj);
      break;
    case SPHSTAB_FORM_DIFFERENCE:
      fij = (sim->sig[J] - sim->sig[I] + Q) / (ri * rj);
      fji = (sim->sig[I] - sim->sig[J] + Q) / (ri * rj);
      break;
    default: /* paper: denominators frozen at the uniform density */
      fij = (sim->sig[J] + Q) * rb2;
      fji = (sim->sig[I] + Q) * rb2;
      break;
    }
    if (sim->as_on) { /* (R_I + R_J) f^n, in every form */
      double a = (sim->ras[I] + sim->ras[J]) * as_pow(c1 * f[0] / sim->wdp, P->as_n);
      fij += a;
      fji += a;
    }
    sim->acc[I] += m * fij * g;
    sim->acc[J] -= m * fji * g;
  }
}

/* The drift rate v + XSPH(v) into xdot and the continuity rate
 * sum_J m (v_I - v_J) dW(x_I - x_J)/dx_I into rdot (either may be NULL),
 * at the positions and densities of the last force pass (its per-pair W
 * and gradients); held particles get 0 drift. */
static void rates_1d(const sphstab_sim *sim, const double *v, double *xdot, double *rdot)
{
  size_t n = sim->n, i, p;
  double m = sim->p.mass, ex = sim->p.xsph_epsilon;
  if (xdot) {
    for (i = 0; i < n; i++)
      xdot[i] = sim->held[i] ? 0.0 : v[i];
    for (p = 0; p < sim->npair; p++) {
      const sphstab__pair *q = &sim->pair[p];
      double c, dv;
      if (sim->pw[p] == 0.0)
        continue;
      c = ex * m * sim->pw[p] / (0.5 * (sim->rho[q->i] + sim->rho[q->j]));
      dv = v[q->j] - v[q->i];
      if (!sim->held[q->i])
        xdot[q->i] += c * dv;
      if (!sim->held[q->j])
        xdot[q->j] -= c * dv;
    }
  }
  if (rdot) {
    for (i = 0; i < n; i++)
      rdot[i] = 0.0;
    for (p = 0; p < sim->npair; p++) {
      const sphstab__pair *q = &sim->pair[p];
      double d = m * (v[q->i] - v[q->j]) * sim->pgrad[p];
      rdot[q->i] += d;
      rdot[q->j] += d;
    }
  }
}

/* One force pass at the state the pointers sim->xi, sim->drho show, with
 * sim->v in the viscosity: rebuild the list if needed, then densities,
 * stresses and accelerations (ENOMEM if the list cannot grow). */
static int forces(sphstab_sim *sim)
{
  int st;
  if (sim->dim > 1)
    return sphstab__sim_nd_forces(sim);
  if (stale(sim) && (st = build(sim)) != SPHSTAB_OK)
    return st;
  densities(sim, sim->p.density, sim->rho, sim->tmp);
  accelerations(sim);
  return SPHSTAB_OK;
}

static void rates(const sphstab_sim *sim, const double *v, double *xdot, double *rdot)
{
  if (sim->dim > 1)
    sphstab__sim_nd_rates(sim, v, xdot, rdot);
  else
    rates_1d(sim, v, xdot, rdot);
}

/*
 * The system the time integrators step (scheme/step.h): the state
 * y = (v, xi [, drho]), count x dim velocities, then the displacements and,
 * for continuity density, the density deviations; a(q, u) is one force
 * pass at q = (xi [, drho]) with u in the viscosity, r(v) the drift rate
 * v + XSPH(v) and the continuity rate at that pass's positions.  The
 * methods themselves (leapfrog, KDK, PEC) are scheme/step.c's.
 */

/* a(q, u) into a: one force pass (ENOMEM if the list cannot grow,
 * EBLOWUP if a density of a free particle is not finite). */
static int sys_accel(void *params, const double *q, const double *u, double *a)
{
  sphstab_sim *sim = (sphstab_sim *)params;
  double *sx = sim->xi, *sv = sim->v, *sd = sim->drho, *sa = sim->acc;
  size_t i;
  int st;
  sim->xi = (double *)q;
  sim->drho = (double *)q + sim->count * sim->dim;
  sim->v = (double *)u;
  sim->acc = a;
  st = forces(sim);
  sim->xi = sx;
  sim->v = sv;
  sim->drho = sd;
  sim->acc = sa;
  for (i = 0; st == SPHSTAB_OK && i < sim->count; i++)
    if (!sim->held[i] && !sphstab__finite(sim->rho[i]))
      st = SPHSTAB_EBLOWUP;
  return st;
}

/* r(v) into r: the drift rate, then (continuity) the density rate. */
static void sys_rates(void *params, const double *v, double *r)
{
  const sphstab_sim *sim = (const sphstab_sim *)params;
  size_t M = sim->count * sim->dim;
  int cont = sim->p.density == SPHSTAB_DENSITY_CONTINUITY;
  if (sim->xsph_on)
    rates(sim, v, r, cont ? r + M : NULL);
  else {
    memcpy(r, v, M * sizeof *r);
    if (cont)
      rates(sim, v, NULL, r + M);
  }
}

/* 1 if the state y is representable: finite, displacements within 2^20
 * box lengths. */
static int sys_ok(void *params, const double *y)
{
  const sphstab_sim *sim = (const sphstab_sim *)params;
  size_t M = sim->count * sim->dim;
  return sphstab__all_within(y, M, DBL_MAX) && sphstab__all_within(y + M, M, sim->xmax) &&
         sphstab__all_within(y + 2 * M, sim->nq - M, DBL_MAX);
}

int sphstab_sim_step(sphstab_sim *sim, size_t nsteps)
{
  size_t s;
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  for (s = 0; s < nsteps; s++) {
    int st = sim->step->type->apply(sim->step, &sim->sys, sim->p.dt, sim->y);
    if (st != SPHSTAB_OK)
      return st;
    sim->steps++;
  }
  return SPHSTAB_OK;
}

/* The integrator's history from the current state (KDK's a^{-1}, PEC's
 * y^{-1/2}; scheme/step.c). */
static int start_history(sphstab_sim *sim)
{
  return sim->step->type->start(sim->step, &sim->sys, sim->y);
}

int sphstab_sim_restart(sphstab_sim *sim)
{
  return sim == NULL ? SPHSTAB_EINVAL : start_history(sim);
}

int sphstab_sim_synchronous_velocity(sphstab_sim *sim, double *v)
{
  if (sim == NULL || v == NULL)
    return SPHSTAB_EINVAL;
  return sim->step->type->sync(sim->step, &sim->sys, sim->p.dt, sim->y, v);
}

/* The uniform state of the estimator, from the same shell sums as the
 * analysis' scene (rho = m/dx, or m (W(0) + 2 sum W_j)). */
static void uniform_state(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->p;
  double f[3], c1 = sim->k->norm[0] / P->h, sumw = 0.0;
  size_t j, nsh = sphstab__shell_count(sim->k->kappa, P->h / P->dx);
  sphstab__kernel_f(sim->k, 1, 0.0, f);
  sim->w0 = c1 * f[0];
  for (j = nsh; j > 0; j--) {
    sphstab__shell_f(sim->k,
                     sphstab__shell_q(sim->k->kappa, P->h / P->dx, j, (double)j * P->dx / P->h), f);
    sumw += c1 * f[0];
  }
  sim->rho_bar = P->density == SPHSTAB_DENSITY_NEIGHBOUR ? P->mass / P->dx
                                                          : P->mass * (sim->w0 + 2.0 * sumw);
  sim->c_bar = sphstab__sim_sound(P, sim->rho_bar);
}

size_t sphstab__sim_order(const sphstab_sim *sim)
{
  size_t ny = 2 * sim->dim + (sim->p.density == SPHSTAB_DENSITY_CONTINUITY ? 1 : 0);
  return ny + sphstab__step_kept(sim->step->type, sim->dim, ny - sim->dim);
}

/* What the schemes (artificial stress, XSPH, EOS, integrator) need once
 * the uniform state is known: W(dp) and the frozen R0 of the artificial
 * stress (EDOM if W(dp) is not a positive number: dp beyond the support),
 * the sound speed check of the other equations of state (EDOM unless
 * c > 0 at the uniform density), the per-particle R_I and c_I, the
 * entries that held particles keep, and the time integrator's work space
 * and its system (ENOMEM). */
static int scheme_setup(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->p;
  size_t d = sim->dim, M = sim->count * d, N = sim->count, i, a;
  sim->as_on = P->as_epsilon > 0.0 || P->as_epsilon_c > 0.0;
  sim->xsph_on = P->xsph_epsilon > 0.0;
  if (P->eos != SPHSTAB_EOS_LINEAR && !(sim->c_bar > 0.0))
    return SPHSTAB_EDOM;
  if (sim->as_on) {
    double f[3], dp = P->as_dp > 0.0 ? P->as_dp : P->dx;
    double wn = d > 1 ? sim->wnorm : sim->k->norm[0] / P->h;
    sphstab__kernel_f(sim->k, (int)d, dp / P->h, f);
    sim->wdp = wn * f[0];
    sim->r0 = sphstab__sim_as(P, sphstab__sim_stress(P, sim->rho_bar), sim->rho_bar);
    if (!sphstab__finite(sim->wdp) || !(sim->wdp > 0.0) || !sphstab__finite(sim->r0))
      return SPHSTAB_EDOM;
  }
  for (a = 0; a < d; a++)
    sim->xmax = fmax(sim->xmax, XI_MAX_BOXES * sim->box[a]);
  sim->nq = M + (P->density == SPHSTAB_DENSITY_CONTINUITY ? N : 0);
  sim->ibuf = (double *)calloc(2 * N, sizeof(double));
  sim->hold = sim->nhold > 0 ? (unsigned char *)calloc(M + sim->nq, 1) : NULL;
  sim->step = sphstab__step_alloc(sphstab__step_get(P->integrator), M, sim->nq);
  if (sim->ibuf == NULL || (sim->nhold > 0 && sim->hold == NULL) || sim->step == NULL)
    return SPHSTAB_ENOMEM;
  sim->ras = sim->ibuf;
  sim->cs = sim->ibuf + N;
  for (i = 0; sim->hold && i < N; i++)
    for (a = 0; a < d && sim->held[i]; a++) {
      sim->hold[i * d + a] = 1;
      sim->hold[M + i * d + a] = 1;
      if (sim->nq > M)
        sim->hold[2 * M + i] = 1;
    }
  sim->sys.nv = M;
  sim->sys.nq = sim->nq;
  sim->sys.hold = sim->hold;
  sim->sys.accel = sys_accel;
  sim->sys.rates = sys_rates;
  sim->sys.ok = sys_ok;
  sim->sys.params = sim;
  return SPHSTAB_OK;
}

/* Summation density of every particle from the current positions (for
 * continuity's initial state); held particles get rho_bar. */
static int summation_now(sphstab_sim *sim)
{
  size_t i;
  int st = sim->dim > 1 ? sphstab__sim_nd_build(sim) : build(sim);
  if (st != SPHSTAB_OK)
    return st;
  if (sim->dim > 1)
    sphstab__sim_nd_summation(sim, sim->rho);
  else
    densities(sim, SPHSTAB_DENSITY_SUMMATION, sim->rho, sim->tmp);
  for (i = 0; i < sim->count; i++) {
    if (sim->held[i])
      sim->rho[i] = sim->rho_bar;
    sim->drho[i] = sim->rho[i] - sim->rho_bar;
  }
  return SPHSTAB_OK;
}

/* The scheme fields (remedies, EOS, integrator) at their defaults (for the check below). */
/* The parameter check of the integrator: sphstab_params_check (whose only
 * ENOTSUP, the neighbour density in 2D/3D, is also the integrator's), the
 * boundary (EINVAL, before that ENOTSUP as before: structural errors
 * first), then what the integrator itself does not run in 2D/3D. */
static int check_params(const sphstab_params *p, sphstab_boundary b)
{
  int st = sphstab_params_check(p);
  if ((st == SPHSTAB_OK || st == SPHSTAB_ENOTSUP) && (int)b != SPHSTAB_PERIODIC &&
      (int)b != SPHSTAB_FIXED_ENDS)
    return SPHSTAB_EINVAL;
  if (st != SPHSTAB_OK)
    return st;
  if (p->dim > 1 && (b == SPHSTAB_FIXED_ENDS || p->density == SPHSTAB_DENSITY_NEIGHBOUR))
    return SPHSTAB_ENOTSUP; /* both are 1D constructions */
  return SPHSTAB_OK;
}

/* A 2D/3D simulation: n cells per side of p's lattice, periodic. */
static sphstab_sim *alloc_nd(const sphstab_params *p, size_t n, int *status)
{
  sphstab_sim *sim = (sphstab_sim *)calloc(1, sizeof *sim);
  int st;
  if (sim == NULL) {
    *status = SPHSTAB_ENOMEM;
    return NULL;
  }
  sim->p = *p;
  if (sim->p.kernel == NULL)
    sim->p.kernel = sphstab__kernel_default();
  sim->p.lattice = sphstab__lattice_resolve(&sim->p);
  sim->k = sim->p.kernel;
  sim->n = n;
  sim->dim = (size_t)p->dim;
  sim->periodic = 1;
  st = sphstab__sim_nd_setup(sim);
  if (st == SPHSTAB_OK)
    st = scheme_setup(sim);
  if (st == SPHSTAB_OK)
    st = sphstab_sim_set_state(sim, NULL, NULL);
  if (st != SPHSTAB_OK) {
    sphstab_sim_free(sim);
    sim = NULL;
  }
  *status = st;
  return sim;
}

/* 1 if n particles (1D) or n cells per side (2D/3D) are enough for p and
 * b (p and b checked): the size rule of sphstab_sim_alloc. */
static int size_fits(const sphstab_params *p, size_t n, sphstab_boundary b)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab__kernel_default();
  size_t nsh;
  if (p->dim > 1)
    return sphstab__sim_nd_fits(p, k, n);
  /* Periodic: a particle must never meet its own image,
   * L > 2 (kappa h + skin) + dx.  Fixed ends: the nsh + 1 particles within
   * one support of each end are held; at least one free particle and a
   * chain of two supports. */
  if (b == SPHSTAB_PERIODIC)
    return (double)n * p->dx > 2.0 * (k->kappa * p->h + SKIN * p->dx) + p->dx;
  nsh = sphstab__shell_count(k->kappa, p->h / p->dx);
  return n > 2 * (nsh + 1) && (double)n * p->dx >= 2.0 * k->kappa * p->h;
}

int sphstab_sim_min_size(const sphstab_params *p, sphstab_boundary b, size_t *n)
{
  int st;
  size_t m;
  if (p == NULL || n == NULL)
    return SPHSTAB_EINVAL;
  if ((st = check_params(p, b)) != SPHSTAB_OK)
    return st;
  /* kappa h / dx is below 4097 (the shell limit of the check), so the
   * smallest size is below 2 (4097 + 1/4) + 2 particles or cells (no
   * conventional cell edge is below dx): a doubling search and a bisection
   * on the rule itself find it, the 2^20 cap only guarding the loop. */
  for (m = 1; !size_fits(p, m, b); m *= 2)
    if (m > ((size_t)1 << 20))
      return SPHSTAB_EDOM;
  {
    size_t lo = m / 2, hi = m; /* lo does not fit (or is 0), hi fits */
    while (hi - lo > 1) {
      size_t mid = lo + (hi - lo) / 2;
      if (size_fits(p, mid, b))
        hi = mid;
      else
        lo = mid;
    }
    *n = hi;
  }
  return SPHSTAB_OK;
}

sphstab_sim *sphstab_sim_alloc(const sphstab_params *p, size_t n, sphstab_boundary b, int *status)
{
  sphstab_sim *sim = NULL;
  int st = check_params(p, b);
  size_t nsh, i, bytes;
  double kappa;
  if (st != SPHSTAB_OK)
    goto done;
  if (p->dim > 1) {
    sim = alloc_nd(p, n, &st);
    goto done;
  }
  kappa = (p->kernel ? p->kernel : sphstab__kernel_default())->kappa;
  nsh = sphstab__shell_count(kappa, p->h / p->dx);
  if (!size_fits(p, n, b))
    st = SPHSTAB_EDOM;
  if (st != SPHSTAB_OK)
    goto done;
  sim = (sphstab_sim *)calloc(1, sizeof *sim);
  if (sim == NULL) {
    st = SPHSTAB_ENOMEM;
    goto done;
  }
  sim->p = *p;
  if (sim->p.kernel == NULL)
    sim->p.kernel = sphstab__kernel_default();
  sim->p.lattice = sphstab__lattice_resolve(&sim->p);
  sim->k = sim->p.kernel;
  sim->n = n;
  sim->dim = 1;
  sim->count = n;
  sim->periodic = b == SPHSTAB_PERIODIC;
  sim->kh = kappa * p->h;
  sim->skin = SKIN * p->dx;
  sim->L = (double)n * p->dx;
  sim->box[0] = sim->L;
  sim->nhold = sim->periodic ? 0 : nsh + 1;
  /* Every size through a checked multiply: a count the address space cannot
   * hold is ENOMEM, never a wrapped (small) allocation. */
  if (!sphstab__mul_size(n, 10 * sizeof(double), &bytes) || !sphstab__mul_size(n, nsh + 3, &sim->pcap) ||
      sim->pcap > (size_t)-1 / sizeof *sim->pair - 16 || n > (size_t)-1 / (2 * sizeof(size_t))) {
    st = SPHSTAB_ENOMEM;
    goto done;
  }
  sim->pcap += 16;
  sim->buf = (double *)malloc(bytes);
  sim->rank = (size_t *)malloc(2 * n * sizeof(size_t));
  sim->unwrap = (long *)malloc(n * sizeof(long));
  sim->held = (unsigned char *)calloc(n, 1);
  sim->pair = (sphstab__pair *)malloc(sim->pcap * sizeof *sim->pair);
  sim->pgrad = (double *)malloc(sim->pcap * sizeof(double));
  sim->pw = (double *)malloc(sim->pcap * sizeof(double));
  if (!sim->buf || !sim->rank || !sim->unwrap || !sim->held || !sim->pair || !sim->pgrad ||
      !sim->pw) {
    st = SPHSTAB_ENOMEM;
    goto done;
  }
  sim->y = sim->v = sim->buf; /* the state y = (v, xi [, drho]) */
  sim->xi = sim->buf + n;
  sim->drho = sim->buf + 2 * n;
  sim->rho = sim->buf + 3 * n;
  sim->sig = sim->buf + 4 * n;
  sim->acc = sim->buf + 5 * n;
  sim->tmp = sim->buf + 6 * n;
  sim->xib = sim->buf + 7 * n;
  sim->key = sim->buf + 8 * n;
  sim->gap0 = sim->buf + 9 * n;
  sim->gapj = sim->rank + n;
  for (i = 0; i < n; i++) {
    sim->rank[i] = i;
    sim->held[i] = i < sim->nhold || i + sim->nhold >= n;
  }
  uniform_state(sim);
  if (!sphstab__finite(sim->rho_bar) || !(sim->rho_bar > 0.0) || !sphstab__finite(sim->c_bar)) {
    st = SPHSTAB_EDOM;
    goto done;
  }
  if ((st = scheme_setup(sim)) != SPHSTAB_OK)
    goto done;
  st = sphstab_sim_set_state(sim, NULL, NULL);
done:
  if (st != SPHSTAB_OK) {
    sphstab_sim_free(sim);
    sim = NULL;
  }
  if (status)
    *status = st;
  return sim;
}

void sphstab_sim_free(sphstab_sim *sim)
{
  if (sim == NULL)
    return;
  free(sim->buf);
  free(sim->rank);
  free(sim->unwrap);
  free(sim->held);
  free(sim->pair);
  free(sim->pgrad);
  free(sim->pw);
  free(sim->ibuf);
  free(sim->hold);
  sphstab__step_free(sim->step);
  sphstab__sim_nd_free(sim);
  free(sim);
}

int sphstab_sim_set_state(sphstab_sim *sim, const double *xi, const double *v)
{
  size_t i, a, d;
  int st;
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  d = sim->dim;
  if (!sphstab__all_within(xi, sim->count * d, sim->xmax) || !sphstab__all_within(v, sim->count * d, DBL_MAX))
    return SPHSTAB_EDOM;
  for (i = 0; i < sim->count; i++) {
    int h = sim->held[i];
    for (a = 0; a < d; a++) {
      sim->xi[i * d + a] = xi && !h ? xi[i * d + a] : 0.0;
      sim->v[i * d + a] = v && !h ? v[i * d + a] : 0.0;
    }
    sim->rho[i] = sim->rho_bar;
    sim->drho[i] = 0.0;
  }
  sim->steps = 0;
  if (sim->p.density == SPHSTAB_DENSITY_CONTINUITY)
    st = summation_now(sim);
  else
    st = d > 1 ? sphstab__sim_nd_build(sim) : build(sim);
  return st == SPHSTAB_OK ? start_history(sim) : st;
}

int sphstab_sim_get_state(const sphstab_sim *sim, double *xi, double *v)
{
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  if (xi)
    memcpy(xi, sim->xi, sim->count * sim->dim * sizeof *xi);
  if (v)
    memcpy(v, sim->v, sim->count * sim->dim * sizeof *v);
  return SPHSTAB_OK;
}

int sphstab_sim_get_density(sphstab_sim *sim, double *rho)
{
  size_t i;
  int st;
  if (sim == NULL || rho == NULL)
    return SPHSTAB_EINVAL;
  if (sim->dim > 1)
    return sphstab__sim_nd_density(sim, rho);
  if (sim->p.density != SPHSTAB_DENSITY_CONTINUITY) {
    /* The estimator at the current positions: the neighbour list may need
     * the rebuild that the next step would do anyway. */
    if (stale(sim) && (st = build(sim)) != SPHSTAB_OK)
      return st;
    memcpy(rho, sim->rho, sim->n * sizeof *rho); /* held particles: rho_bar */
    densities(sim, sim->p.density, rho, sim->tmp);
    return SPHSTAB_OK;
  }
  for (i = 0; i < sim->n; i++)
    rho[i] = sim->rho_bar + sim->drho[i];
  return SPHSTAB_OK;
}

int sphstab_sim_set_density(sphstab_sim *sim, const double *rho)
{
  size_t i;
  if (sim == NULL || rho == NULL)
    return SPHSTAB_EINVAL;
  if (sim->p.density != SPHSTAB_DENSITY_CONTINUITY)
    return SPHSTAB_ENOTSUP;
  for (i = 0; i < sim->count; i++)
    if (!sphstab__finite(rho[i]) || !(rho[i] > 0.0))
      return SPHSTAB_EDOM;
  for (i = 0; i < sim->count; i++) {
    sim->rho[i] = sim->held[i] ? sim->rho_bar : rho[i];
    sim->drho[i] = sim->rho[i] - sim->rho_bar;
  }
  return SPHSTAB_OK;
}

int sphstab_sim_set_viscosity(sphstab_sim *sim, sphstab_viscosity mode)
{
  if (sim == NULL || ((int)mode != SPHSTAB_VISC_ALWAYS && (int)mode != SPHSTAB_VISC_APPROACH))
    return SPHSTAB_EINVAL;
  sim->visc = mode;
  return SPHSTAB_OK;
}

double sphstab_sim_time(const sphstab_sim *sim)
{
  return sim ? (double)sim->steps * sim->p.dt : SPHSTAB__NAN;
}

size_t sphstab_sim_size(const sphstab_sim *sim) { return sim ? sim->count : 0; }

size_t sphstab_sim_dim(const sphstab_sim *sim) { return sim ? sim->dim : 0; }

size_t sphstab_sim_steps(const sphstab_sim *sim) { return sim ? sim->steps : 0; }

size_t sphstab_sim_rebuilds(const sphstab_sim *sim) { return sim ? sim->rebuilds : 0; }

int sphstab_sim_is_held(const sphstab_sim *sim, size_t i)
{
  return sim && i < sim->count ? sim->held[i] : 0;
}

int sphstab_sim_momentum_k(const sphstab_sim *sim, double *p)
{
  size_t i, a, d;
  if (sim == NULL || p == NULL)
    return SPHSTAB_EINVAL;
  d = sim->dim;
  for (a = 0; a < d; a++) {
    double sum = 0.0;
    for (i = 0; i < sim->count; i++)
      sum += sim->v[i * d + a];
    p[a] = sim->p.mass * sum;
  }
  return SPHSTAB_OK;
}

int sphstab_sim_sites(const sphstab_sim *sim, double *x)
{
  size_t i;
  if (sim == NULL || x == NULL)
    return SPHSTAB_EINVAL;
  if (sim->dim > 1)
    memcpy(x, sim->X, sim->count * sim->dim * sizeof *x);
  else
    for (i = 0; i < sim->n; i++)
      x[i] = (double)i * sim->p.dx;
  return SPHSTAB_OK;
}

int sphstab_sim_box(const sphstab_sim *sim, double *length)
{
  size_t a;
  if (sim == NULL || length == NULL)
    return SPHSTAB_EINVAL;
  for (a = 0; a < sim->dim; a++)
    length[a] = sim->box[a];
  return SPHSTAB_OK;
}

double sphstab_sim_momentum(const sphstab_sim *sim)
{
  double sum = 0.0;
  size_t i;
  if (sim == NULL || sim->dim > 1)
    return SPHSTAB__NAN;
  for (i = 0; i < sim->n; i++)
    sum += sim->v[i];
  return sim->p.mass * sum;
}
