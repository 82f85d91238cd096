/* sim.c: the thin 1D SPH integrator that runs the analysed schemes term for term. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/num.h"
#include "kernel/kernel.h"
#include "kernel/lattice.h"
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

/* a * b into *out without wrapping; 0 if the product does not fit. */
static int mul_size(size_t a, size_t b, size_t *out)
{
  if (b != 0 && a > (size_t)-1 / b)
    return 0;
  *out = a * b;
  return 1;
}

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

static void swap(double **a, double **b)
{
  double *t = *a;
  *a = *b;
  *b = t;
}

/*
 * Time integrators (docs/api.md, "Schemes").  The
 * state lives at step boundaries and each scheme makes one force pass per
 * step; a(x, v, rho) is the acceleration with v in the viscosity.
 *
 *   LEAPFROG  v^{n+1/2} = v^{n-1/2} + dt a(x^n, v^{n-1/2}, rho^n),
 *             x^{n+1} = x^n + dt [v^{n+1/2} + XSPH(v^{n+1/2})],
 *             rho^{n+1} = rho^n + dt Drho(x^n, v^{n+1/2});
 *             state (v^{n-1/2}, x^n [, rho^n]).
 *   KDK       the same with a^n = a(x^n, v^{n-1/2} + (dt/2) a^{n-1}, rho^n):
 *             the predicted synchronous velocity in the viscosity (GADGET-2,
 *             SWIFT, Phantom); state (v^{n-1/2}, x^n [, rho^n], a^{n-1}),
 *             a^{-1} = a(x^0, v^{-1/2}, rho^0) computed by set_state.
 *   PEC       y = (v, x [, rho]), F(y) = (a(x, v, rho), v + XSPH(v), Drho(x, v)):
 *             y^{n+1/2} = y^n + (dt/2) F(y^{n-1/2}),  y^{n+1} = y^n + dt F(y^{n+1/2})
 *             (PySPH's PECIntegrator with SolidMechStep); state (y^n, y^{n-1/2}),
 *             y^{-1/2} = y^0.  F(y^{n-1/2}) is the previous step's F(y^{n+1/2}),
 *             kept (fa, fx, fr); a change of the half state marks it stale and
 *             the next step recomputes it (one extra force pass).
 *
 * Every new value is formed in scratch arrays and checked before any is
 * committed (EBLOWUP leaves the state as it was).  Committing copies into
 * the state's arrays (xi, v, drho keep their addresses outside a step) and
 * swaps PEC's own arrays (half state, F) within sim->ibuf.
 */

/* 1 if, for every free particle, the new velocities vn are finite, the new
 * displacements xi + dt xs within the representable range and the
 * densities of the pass finite. */
static int new_state_ok(const sphstab_sim *sim, const double *x, const double *vn, const double *xs,
                        double dt)
{
  size_t d = sim->dim, i, a;
  double xmax = 0.0;
  for (a = 0; a < d; a++)
    xmax = fmax(xmax, XI_MAX_BOXES * sim->box[a]);
  for (i = 0; i < sim->count; i++) {
    if (sim->held[i])
      continue;
    if (!sphstab__finite(sim->rho[i]))
      return 0;
    for (a = 0; a < d; a++) {
      double xn = x[i * d + a] + dt * xs[i * d + a];
      if (!sphstab__finite(vn[i * d + a]) || !(fabs(xn) <= xmax))
        return 0;
    }
  }
  return 1;
}

/* 1 if drho + dt rdot is finite for every free particle. */
static int density_ok(const sphstab_sim *sim, const double *drho, double dt)
{
  size_t i;
  for (i = 0; i < sim->count; i++)
    if (!sim->held[i] && !sphstab__finite(drho[i] + dt * sim->rdot[i]))
      return 0;
  return 1;
}

/* One leapfrog or KDK step. */
static int step_kick_drift(sphstab_sim *sim)
{
  size_t d = sim->dim, M = sim->count * d, i;
  double dt = sim->p.dt, *xs;
  int kdk = sim->p.integrator == SPHSTAB_INTEGRATOR_KDK, st;
  int cont = sim->p.density == SPHSTAB_DENSITY_CONTINUITY;
  if (kdk) {
    for (i = 0; i < M; i++)
      sim->vt[i] = sim->v[i] + 0.5 * dt * sim->aprev[i];
    swap(&sim->v, &sim->vt); /* the predicted velocity in the viscosity */
  }
  st = forces(sim);
  if (kdk)
    swap(&sim->v, &sim->vt);
  if (st != SPHSTAB_OK)
    return st;
  for (i = 0; i < M; i++)
    sim->vn[i] = sim->held[i / d] ? sim->v[i] : sim->v[i] + dt * sim->acc[i];
  xs = sim->vn;
  if (sim->xsph_on) {
    rates(sim, sim->vn, sim->xdot, NULL);
    xs = sim->xdot;
  }
  if (!new_state_ok(sim, sim->xi, sim->vn, xs, dt))
    return SPHSTAB_EBLOWUP;
  if (cont) {
    rates(sim, sim->vn, NULL, sim->rdot);
    if (!density_ok(sim, sim->drho, dt))
      return SPHSTAB_EBLOWUP;
    for (i = 0; i < sim->count; i++)
      if (!sim->held[i])
        sim->drho[i] += dt * sim->rdot[i];
  }
  for (i = 0; i < M; i++) {
    if (sim->held[i / d])
      continue;
    sim->v[i] = sim->vn[i];
    sim->xi[i] += dt * xs[i];
  }
  if (kdk)
    for (i = 0; i < M; i++)
      sim->aprev[i] = sim->held[i / d] ? 0.0 : sim->acc[i];
  sim->steps++;
  return SPHSTAB_OK;
}

/* F(y) of PEC at the state (x, v, drho) into sim->acc, xdot and (continuity)
 * rdot; held particles get F = 0. */
static int pec_eval(sphstab_sim *sim, double *x, double *v, double *drho)
{
  size_t d = sim->dim, M = sim->count * d, i;
  double *sx = sim->xi, *sv = sim->v, *sd = sim->drho;
  int st, cont = sim->p.density == SPHSTAB_DENSITY_CONTINUITY;
  sim->xi = x;
  sim->v = v;
  sim->drho = drho;
  st = forces(sim);
  if (st == SPHSTAB_OK)
    rates(sim, v, sim->xsph_on ? sim->xdot : NULL, cont ? sim->rdot : NULL);
  sim->xi = sx;
  sim->v = sv;
  sim->drho = sd;
  if (st != SPHSTAB_OK)
    return st;
  for (i = 0; i < M; i++) {
    if (sim->held[i / d]) {
      sim->acc[i] = 0.0;
      sim->xdot[i] = 0.0;
    } else if (!sim->xsph_on) {
      sim->xdot[i] = v[i];
    }
  }
  return SPHSTAB_OK;
}

/* y + h F for every free particle into (vo, xo, drhoo), F = (fa, fx, fr);
 * held particles copy y. */
static void pec_advance(const sphstab_sim *sim, double h, const double *fa, const double *fx,
                        const double *fr, double *vo, double *xo, double *drhoo)
{
  size_t d = sim->dim, M = sim->count * d, i;
  for (i = 0; i < M; i++) {
    int held = sim->held[i / d];
    vo[i] = held ? sim->v[i] : sim->v[i] + h * fa[i];
    xo[i] = held ? sim->xi[i] : sim->xi[i] + h * fx[i];
  }
  if (sim->p.density == SPHSTAB_DENSITY_CONTINUITY)
    for (i = 0; i < sim->count; i++)
      drhoo[i] = sim->held[i] ? sim->drho[i] : sim->drho[i] + h * fr[i];
}

/* 1 if the n values are all finite. */
static int finite_n(const double *a, size_t n)
{
  size_t i;
  for (i = 0; i < n; i++)
    if (!sphstab__finite(a[i]))
      return 0;
  return 1;
}

/* 1 if the PEC state (vo, xo, drhoo) is finite and in range. */
static int pec_ok(const sphstab_sim *sim, const double *vo, const double *xo, const double *drhoo)
{
  size_t d = sim->dim, i, a;
  double xmax = 0.0;
  for (a = 0; a < d; a++)
    xmax = fmax(xmax, XI_MAX_BOXES * sim->box[a]);
  for (i = 0; i < sim->count * d; i++)
    if (!sphstab__finite(vo[i]) || !(fabs(xo[i]) <= xmax))
      return 0;
  return sim->p.density != SPHSTAB_DENSITY_CONTINUITY || finite_n(drhoo, sim->count);
}

/* One PEC step. */
static int step_pec(sphstab_sim *sim)
{
  double dt = sim->p.dt;
  int st, cont = sim->p.density == SPHSTAB_DENSITY_CONTINUITY;
  if (!sim->fprev_ok) {
    if ((st = pec_eval(sim, sim->xh, sim->vh, sim->drhoh)) != SPHSTAB_OK)
      return st;
    if (!finite_n(sim->acc, sim->count * sim->dim) || !finite_n(sim->xdot, sim->count * sim->dim) ||
        (cont && !finite_n(sim->rdot, sim->count)))
      return SPHSTAB_EBLOWUP;
    swap(&sim->fa, &sim->acc);
    swap(&sim->fx, &sim->xdot);
    if (cont)
      swap(&sim->fr, &sim->rdot);
    sim->fprev_ok = 1;
  }
  pec_advance(sim, 0.5 * dt, sim->fa, sim->fx, sim->fr, sim->vp, sim->xp, sim->drhop);
  if (!pec_ok(sim, sim->vp, sim->xp, sim->drhop))
    return SPHSTAB_EBLOWUP;
  if ((st = pec_eval(sim, sim->xp, sim->vp, sim->drhop)) != SPHSTAB_OK)
    return st;
  pec_advance(sim, dt, sim->acc, sim->xdot, sim->rdot, sim->vn, sim->xn, sim->drhon);
  if (!pec_ok(sim, sim->vn, sim->xn, sim->drhon))
    return SPHSTAB_EBLOWUP;
  /* The state is copied (its arrays keep their addresses outside a step);
   * the half state and F, the scheme's own, are swapped. */
  memcpy(sim->v, sim->vn, sim->count * sim->dim * sizeof *sim->v);
  memcpy(sim->xi, sim->xn, sim->count * sim->dim * sizeof *sim->xi);
  swap(&sim->vh, &sim->vp);
  swap(&sim->xh, &sim->xp);
  swap(&sim->fa, &sim->acc);
  swap(&sim->fx, &sim->xdot);
  if (cont) {
    memcpy(sim->drho, sim->drhon, sim->count * sizeof *sim->drho);
    swap(&sim->drhoh, &sim->drhop);
    swap(&sim->fr, &sim->rdot);
  }
  sim->steps++;
  return SPHSTAB_OK;
}

int sphstab_sim_step(sphstab_sim *sim, size_t nsteps)
{
  size_t s;
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  for (s = 0; s < nsteps; s++) {
    int st = sim->p.integrator == SPHSTAB_INTEGRATOR_PEC ? step_pec(sim) : step_kick_drift(sim);
    if (st != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

/* The integrator's history from the current state: KDK's a^{-1} =
 * a(x, v, rho), PEC's y^{-1/2} = y (its F recomputed at the next step);
 * nothing for the leapfrog.  EBLOWUP (nothing changed) if a is not finite. */
static int start_history(sphstab_sim *sim)
{
  size_t d = sim->dim, M = sim->count * d, N = sim->count, i;
  int st;
  if (sim->p.integrator == SPHSTAB_INTEGRATOR_KDK) {
    if ((st = forces(sim)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < M; i++)
      if (!sim->held[i / d] && !sphstab__finite(sim->acc[i]))
        return SPHSTAB_EBLOWUP;
    for (i = 0; i < M; i++)
      sim->aprev[i] = sim->held[i / d] ? 0.0 : sim->acc[i];
  } else if (sim->p.integrator == SPHSTAB_INTEGRATOR_PEC) {
    memcpy(sim->vh, sim->v, M * sizeof *sim->v);
    memcpy(sim->xh, sim->xi, M * sizeof *sim->xi);
    memcpy(sim->drhoh, sim->drho, N * sizeof *sim->drho);
    sim->fprev_ok = 0;
  }
  return SPHSTAB_OK;
}

int sphstab_sim_restart(sphstab_sim *sim)
{
  return sim == NULL ? SPHSTAB_EINVAL : start_history(sim);
}

int sphstab_sim_synchronous_velocity(sphstab_sim *sim, double *v)
{
  size_t d, M, i;
  double dt;
  int st, kdk;
  if (sim == NULL || v == NULL)
    return SPHSTAB_EINVAL;
  d = sim->dim;
  M = sim->count * d;
  dt = sim->p.dt;
  if (sim->p.integrator == SPHSTAB_INTEGRATOR_PEC) {
    memcpy(v, sim->v, M * sizeof *v);
    return SPHSTAB_OK;
  }
  /* v^n = (v^{n-1/2} + v^{n+1/2}) / 2 = v^{n-1/2} + (dt/2) a^n with the
   * acceleration the next step will use. */
  kdk = sim->p.integrator == SPHSTAB_INTEGRATOR_KDK;
  if (kdk) {
    for (i = 0; i < M; i++)
      sim->vt[i] = sim->v[i] + 0.5 * dt * sim->aprev[i];
    swap(&sim->v, &sim->vt);
  }
  st = forces(sim);
  if (kdk)
    swap(&sim->v, &sim->vt);
  if (st != SPHSTAB_OK)
    return st;
  for (i = 0; i < M; i++)
    if (!sim->held[i / d] && !sphstab__finite(sim->v[i] + 0.5 * dt * sim->acc[i]))
      return SPHSTAB_EBLOWUP;
  for (i = 0; i < M; i++)
    v[i] = sim->held[i / d] ? sim->v[i] : sim->v[i] + 0.5 * dt * sim->acc[i];
  return SPHSTAB_OK;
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
  size_t m = 2 * sim->dim + (sim->p.density == SPHSTAB_DENSITY_CONTINUITY ? 1 : 0);
  if (sim->p.integrator == SPHSTAB_INTEGRATOR_KDK)
    return m + sim->dim;
  return sim->p.integrator == SPHSTAB_INTEGRATOR_PEC ? 2 * m : m;
}

/* What the schemes (artificial stress, XSPH, EOS, integrator) need once
 * the uniform state is known: W(dp) and the frozen R0 of the artificial
 * stress (EDOM if W(dp) is not a positive number: dp beyond the support),
 * the sound speed check of the other equations of state (EDOM unless
 * c > 0 at the uniform density), and the integrator's arrays (one block,
 * ENOMEM). */
static int scheme_setup(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->p;
  size_t d = sim->dim, M = sim->count * d, N = sim->count, nm = 2, nn = 3, bytes, i;
  double *b;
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
  /* vn, xdot (M) and rdot, ras, cs (N); KDK: aprev, vt; PEC: xn, vh, xh,
   * fa, fx, vp, xp (M) and drhon, drhoh, fr, drhop (N). */
  if (P->integrator == SPHSTAB_INTEGRATOR_KDK)
    nm += 2;
  if (P->integrator == SPHSTAB_INTEGRATOR_PEC) {
    nm += 7;
    nn += 4;
  }
  if (!mul_size(M, nm, &bytes) || bytes > (size_t)-1 - nn * N || !mul_size(bytes + nn * N, sizeof(double), &bytes))
    return SPHSTAB_ENOMEM;
  sim->ibuf = b = (double *)calloc(1, bytes);
  if (b == NULL)
    return SPHSTAB_ENOMEM;
  sim->vn = b;
  sim->xdot = b + M;
  b += 2 * M;
  if (P->integrator == SPHSTAB_INTEGRATOR_KDK) {
    sim->aprev = b;
    sim->vt = b + M;
    b += 2 * M;
  }
  if (P->integrator == SPHSTAB_INTEGRATOR_PEC) {
    double **arr[7];
    arr[0] = &sim->xn;
    arr[1] = &sim->vh;
    arr[2] = &sim->xh;
    arr[3] = &sim->fa;
    arr[4] = &sim->fx;
    arr[5] = &sim->vp;
    arr[6] = &sim->xp;
    for (i = 0; i < 7; i++, b += M)
      *arr[i] = b;
    sim->drhon = b;
    sim->drhoh = b + N;
    sim->fr = b + 2 * N;
    sim->drhop = b + 3 * N;
    b += 4 * N;
  }
  sim->rdot = b;
  sim->ras = b + N;
  sim->cs = b + 2 * N;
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
  if (!mul_size(n, 10 * sizeof(double), &bytes) || !mul_size(n, nsh + 3, &sim->pcap) ||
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
  sim->xi = sim->buf;
  sim->v = sim->buf + n;
  sim->rho = sim->buf + 2 * n;
  sim->sig = sim->buf + 3 * n;
  sim->acc = sim->buf + 4 * n;
  sim->tmp = sim->buf + 5 * n;
  sim->xib = sim->buf + 6 * n;
  sim->key = sim->buf + 7 * n;
  sim->gap0 = sim->buf + 8 * n;
  sim->drho = sim->buf + 9 * n;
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
  sphstab__sim_nd_free(sim);
  free(sim);
}

/* 1 if the n values are all finite and at most bound in magnitude (or the
 * array is NULL). */
static int all_finite(const double *a, size_t n, double bound)
{
  size_t i;
  if (a == NULL)
    return 1;
  for (i = 0; i < n; i++)
    if (!(fabs(a[i]) <= bound))
      return 0;
  return 1;
}

int sphstab_sim_set_state(sphstab_sim *sim, const double *xi, const double *v)
{
  size_t i, a, d;
  double bound = 0.0;
  int st;
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  d = sim->dim;
  for (a = 0; a < d; a++)
    bound = fmax(bound, XI_MAX_BOXES * sim->box[a]);
  if (!all_finite(xi, sim->count * d, bound) || !all_finite(v, sim->count * d, DBL_MAX))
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
