/* sim.c: the thin SPH integrator in every dimension: a simulation's allocation, its state table, its state and the steps of its time integrator. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/array.h"
#include "core/num.h"
#include "kernel/kernel.h"
#include "kernel/lattice.h"
#include "plan/params.h"
#include "plan/solid.h"
#include "sim/sim.h"

/*
 * The integrator runs the analysed schemes term for term (docs/theory.md
 * sections 1, 8, 9 and 10) and never calls the linearisation.  Its parts:
 *
 *   sites.c   the box of every lattice (1D: the chain), its sites and the
 *             uniform state;
 *   chain.c,  the neighbour finders behind one interface (sim.h): the sorted
 *   cells.c   chain of 1D, the cell list of 2D and 3D;
 *   forces.c  the right-hand side: one pair loop for every dimension;
 *   scheme/step.c  the time integrators, as const types over the system
 *             this file assembles from forces.c;
 *   fields.c  perturbations and measurements through the state table.
 *
 * Particle I sits at its site X_I plus its displacement xi_I (1D:
 * x_i = i dx + xi_i); the state is the displacement, so that perturbations
 * of 1e-10 dx survive on long chains and large boxes.  The state table
 * (rows) lists the fields of the scheme's state in the basis order of the
 * analysis: the velocity, the displacement, the density deviation drho =
 * rho - rho_bar (continuity density), then what the time integrator keeps
 * (KDK's a^{n-1}, PEC's y^{n-1/2}); a new field (a stress tensor) is one
 * more row of y.  With every scheme field at its default the scheme is the
 * leapfrog's of version 0.2 (its pair factors from the form table, so the
 * numbers agree to round-off).
 */

/* sphstab_params_check as the integrator needs it: what the analysis
 * refuses for a solid or EPEC because it does not cover it (ENOTSUP: XSPH
 * with a solid; in a library whose analysis lacks them, the solid and
 * EPEC themselves) the integrator runs, so for such a p the remaining
 * checks are those of p with the solid's fields at 0 and the leapfrog (G
 * and S0 have been checked by then: every EINVAL and EDOM of the solid's
 * fields comes before that ENOTSUP).  Otherwise sphstab_params_check's
 * status, whose only other ENOTSUP, the neighbour density in 2D/3D, is
 * also the integrator's. */
static int params_status(const sphstab_params *p)
{
  sphstab_params q;
  int st = sphstab_params_check(p);
  if (st != SPHSTAB_ENOTSUP ||
      (!sphstab__params_solid(p) && p->integrator != SPHSTAB_INTEGRATOR_EPEC))
    return st;
  q = *p;
  q.shear_modulus = 0.0;
  memset(q.deviatoric_prestress, 0, sizeof q.deviatoric_prestress);
  q.integrator = SPHSTAB_INTEGRATOR_LEAPFROG;
  return sphstab_params_check(&q);
}

/* The scheme's own check of the parameters: params_status, the boundary
 * (EINVAL, before that ENOTSUP: structural errors first), then what the
 * integrator does not run in 2D/3D. */
static int check_params(const sphstab_params *p, sphstab_boundary b)
{
  int st = params_status(p);
  if ((st == SPHSTAB_OK || st == SPHSTAB_ENOTSUP) && (int)b != SPHSTAB_PERIODIC &&
      (int)b != SPHSTAB_FIXED_ENDS)
    return SPHSTAB_EINVAL;
  if (st != SPHSTAB_OK)
    return st;
  if (p->dim > 1 && p->density == SPHSTAB_DENSITY_NEIGHBOUR)
    return SPHSTAB_ENOTSUP; /* a 1D construction */
  return SPHSTAB_OK;
}

static const sphstab__finder *finder_of(const sphstab_params *p)
{
  return p->dim > 1 ? &sphstab__cell_finder : &sphstab__chain_finder;
}

static const sphstab_kernel *kernel_of(const sphstab_params *p)
{
  return p->kernel ? p->kernel : sphstab__kernel_default();
}

int sphstab_sim_min_size(const sphstab_params *given, sphstab_boundary b, size_t *n)
{
  const sphstab__finder *f;
  sphstab_params full;
  const sphstab_params *p = &full;
  int st;
  size_t m, lo, hi;
  if (n == NULL || sphstab__params_import(given, &full) != SPHSTAB_OK)
    return SPHSTAB_EINVAL;
  if ((st = check_params(p, b)) != SPHSTAB_OK)
    return st;
  /* kappa h / dx is below 4097 (the shell limit of the check), so the
   * smallest size is below 2 (4097 + 1/4) + 2 particles or cells (no
   * conventional cell edge is below dx): a doubling search and a bisection
   * on the rule itself find it, the 2^20 cap only guarding the loop. */
  f = finder_of(p);
  for (m = 1; !f->fits(p, kernel_of(p), m, b); m *= 2)
    if (m > ((size_t)1 << 20))
      return SPHSTAB_EDOM;
  lo = m / 2; /* lo does not fit (or is 0), hi fits */
  hi = m;
  while (hi - lo > 1) {
    size_t mid = lo + (hi - lo) / 2;
    if (f->fits(p, kernel_of(p), mid, b))
      hi = mid;
    else
      lo = mid;
  }
  *n = hi;
  return SPHSTAB_OK;
}

/* The rows of the state table (sim.h) for the scheme: y's (v, x, the
 * density of continuity, the stress of a solid), then the copies the time
 * integrator keeps (KDK's acceleration has the velocity's row). */
static void make_rows(sphstab_sim *sim)
{
  /* y's candidate rows in order, whether the scheme has each, and the
   * field of each in PEC's kept half state. */
  size_t M = sim->count * sim->dim, i, a, ny = 0, nk;
  sphstab__keeps keeps = sim->step->type->keeps;
  sphstab__row y[4] = {
      {SPHSTAB_FIELD_VELOCITY, 0, sim->dim, 0, {0.0}, DBL_MAX, 0, 0, 0},
      {SPHSTAB_FIELD_POSITION, M, sim->dim, 0, {0.0}, sim->xmax, 0, 0, 0},
      {SPHSTAB_FIELD_DENSITY, 2 * M, 1, 0, {sim->rho_bar}, DBL_MAX, 1, 1, 0},
      {SPHSTAB_FIELD_STRESS, (size_t)(sim->ds - sim->y), sim->ns, 0, {0.0}, DBL_MAX, 0, 1, 0}};
  const int has[4] = {1, 1, sim->p.density == SPHSTAB_DENSITY_CONTINUITY, sim->solid};
  static const sphstab_field half[4] = {SPHSTAB_FIELD_HALF_VELOCITY, SPHSTAB_FIELD_HALF_POSITION,
                                        SPHSTAB_FIELD_HALF_DENSITY, SPHSTAB_FIELD_HALF_STRESS};
  sphstab_field yh[4];
  for (a = 0; a < sim->ns; a++)
    y[3].zero[a] = sim->s0c[a];
  for (i = 0; i < 4; i++)
    if (has[i]) {
      yh[ny] = half[i];
      sim->rows[ny++] = y[i];
    }
  nk = keeps == SPHSTAB__KEEPS_STATE ? ny : keeps == SPHSTAB__KEEPS_RATE ? 1 : 0;
  for (i = 0; i < nk; i++) {
    sphstab__row *r = &sim->rows[ny + i];
    *r = sim->rows[i];
    r->field = keeps == SPHSTAB__KEEPS_RATE ? SPHSTAB_FIELD_ACCELERATION : yh[i];
    /* The kept acceleration is the system's, per the force pass's time unit. */
    r->unit = keeps == SPHSTAB__KEEPS_RATE ? sim->ec : 0;
    r->in_kept = 1;
  }
  sim->nrows = ny + nk;
}

const sphstab__row *sphstab__sim_row(const sphstab_sim *sim, sphstab_field f)
{
  size_t i;
  for (i = 0; i < sim->nrows; i++)
    if (sim->rows[i].field == f)
      return &sim->rows[i];
  return NULL;
}

double *sphstab__sim_values(const sphstab_sim *sim, const sphstab__row *r)
{
  return (r->in_kept ? sim->step->kept : sim->y) + r->offset;
}

size_t sphstab__sim_order(const sphstab_sim *sim)
{
  size_t i, m = 0;
  for (i = 0; i < sim->nrows; i++)
    m += sim->rows[i].comps;
  return m;
}

/* 1 if the state y is representable: every row within its bound. */
static int sys_ok(void *params, const double *y)
{
  const sphstab_sim *sim = (const sphstab_sim *)params;
  size_t i;
  for (i = 0; i < sim->nrows; i++) {
    const sphstab__row *r = &sim->rows[i];
    if (!r->in_kept && !sphstab__all_within(y + r->offset, sim->count * r->comps, r->bound))
      return 0;
  }
  return 1;
}

/* What the schemes (artificial stress, XSPH, EOS, integrator, the solid)
 * need once the uniform state is known: W(dp) and the frozen R0 of the
 * artificial stress (EDOM if W(dp) is not a positive number: dp beyond the
 * support), the sound speed check of the other equations of state (EDOM
 * unless c > 0 at the uniform density), the solid's constants, the time
 * integrator, its system, the entries that held particles keep and the
 * state table (ENOMEM). */
static int scheme_setup(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->p;
  size_t d = sim->dim, M = sim->count * d, N = sim->count, ns = sim->ns, i, a;
  size_t nr = P->density == SPHSTAB_DENSITY_CONTINUITY ? N : 0, off = (size_t)(sim->ds - sim->y);
  int st;
  sim->as_on = P->as_epsilon > 0.0 || P->as_epsilon_c > 0.0;
  sim->xsph_on = P->xsph_epsilon > 0.0;
  if (P->eos != SPHSTAB_EOS_LINEAR && !(sim->c_bar > 0.0))
    return SPHSTAB_EDOM;
  if (sim->as_on) {
    /* W(dp) and R0 in the force pass's units. */
    double f[3], dp = P->as_dp > 0.0 ? P->as_dp : P->dx;
    sphstab__kernel_f(sim->k, (int)d, dp / P->h, f);
    sim->wdp = sim->wnorm * f[0];
    sim->r0 = sphstab__sim_as(P, sphstab__sim_stress(sim, sim->rhos_bar, NULL), sim->rhos_bar);
    if (!sphstab__positive(sim->wdp) || !sphstab__finite(sim->r0))
      return SPHSTAB_EDOM;
  }
  if (sim->solid && (st = sphstab__solid_setup(sim)) != SPHSTAB_OK)
    return st;
  /* The system's rates are per the force pass's time unit 2^ec: the step
   * takes dt in it. */
  sim->dts = sphstab__ldexp(P->dt, -sim->ec);
  if (!sphstab__normal(sim->dts))
    return SPHSTAB_EDOM;
  sim->nq = M + nr + N * ns;
  sim->step = sphstab__step_alloc(sphstab__step_get(P->integrator), M, sim->nq);
  if (sim->step == NULL)
    return SPHSTAB_ENOMEM;
  sim->hold = sim->nhold > 0 ? sim->held + N : NULL; /* M + nq entries */
  for (i = 0; sim->hold && i < N; i++) {
    if (!sim->held[i])
      continue;
    for (a = 0; a < d; a++)
      sim->hold[i * d + a] = sim->hold[M + i * d + a] = 1;
    if (nr > 0)
      sim->hold[2 * M + i] = 1;
    for (a = 0; a < ns; a++)
      sim->hold[off + i * ns + a] = 1;
  }
  sim->sys.nv = M;
  sim->sys.nq = sim->nq;
  sim->sys.hold = sim->hold;
  sim->sys.accel = sphstab__sim_accel;
  sim->sys.rates = sphstab__sim_rates;
  sim->sys.ok = sys_ok;
  sim->sys.params = sim;
  make_rows(sim);
  return SPHSTAB_OK;
}

/* The arrays of a simulation whose count is known, in one block: the state
 * y (velocities, displacements, density deviations of continuity, stress
 * deviations of a solid, contiguous in that order; a summation scheme's
 * unused density deviations after them), the sites, the per-particle
 * arrays of the force pass, the held particles and entries; and the pair
 * list for nneigh neighbours per particle (ENOMEM). */
static int make_arrays(sphstab_sim *sim, double nneigh)
{
  size_t d = sim->dim, N = sim->count, M = N * d, ns = sim->ns, np = (size_t)(0.5 * nneigh + 2.0),
         cap, i;
  double *b, *next;
  double **pass[8] = {&sim->rho, &sim->rhos, &sim->sig, &sim->cs,
                      &sim->ras, &sim->fa,   &sim->fu,  &sim->tmp};
  /* 4M + (9 + ns) N doubles, M size_t, 2 (N + M) + ns N bytes (at most
   * 125 M bytes, 1D): sim_place bounds M below SIZE_MAX / 128. */
  sim->y = b = (double *)calloc(1, (4 * M + (9 + ns) * N) * sizeof *b + M * sizeof *sim->g +
                                       2 * (N + M) + ns * N);
  if (b == NULL || !sphstab__mul_size(N, np, &cap) || cap > (size_t)-1 - 16 ||
      sphstab__sim_pairs(sim, cap + 16) != SPHSTAB_OK)
    return SPHSTAB_ENOMEM;
  sim->v = b;
  sim->xi = b + M;
  if (sim->p.density == SPHSTAB_DENSITY_CONTINUITY) {
    sim->drho = b + 2 * M;
    sim->ds = sim->drho + N;
  } else {
    sim->ds = b + 2 * M;
    sim->drho = sim->ds + ns * N;
  }
  next = b + 2 * M + (1 + ns) * N;
  sim->xib = next;
  sim->X = sim->xib + M;
  for (i = 0; i < 8; i++) /* the force pass's per-particle arrays */
    *pass[i] = sim->X + M + i * N;
  sim->g = (size_t *)(sim->rho + 8 * N);
  sim->held = (unsigned char *)(sim->g + M);
  sphstab__sim_sites(sim);
  return SPHSTAB_OK;
}

sphstab_sim *sphstab_sim_alloc(const sphstab_params *given, size_t n, sphstab_boundary b,
                               int *status)
{
  sphstab_sim *sim = NULL;
  double nneigh = 0.0;
  size_t i;
  sphstab_params full;
  const sphstab_params *p = &full;
  int st = sphstab__params_import(given, &full);
  if (st == SPHSTAB_OK)
    st = check_params(p, b);
  if (st == SPHSTAB_OK && !sphstab__count_ok(n, sizeof(double)))
    st = SPHSTAB_EINVAL; /* n: a negative count converted, not a size */
  if (st == SPHSTAB_OK && !finder_of(p)->fits(p, kernel_of(p), n, b))
    st = SPHSTAB_EDOM;
  if (st == SPHSTAB_OK && (sim = (sphstab_sim *)calloc(1, sizeof *sim)) == NULL)
    st = SPHSTAB_ENOMEM;
  if (st != SPHSTAB_OK)
    goto done;
  sim->p = *p;
  sim->p.kernel = sim->k = kernel_of(p);
  sim->p.lattice = sphstab__lattice_resolve(&sim->p);
  sim->p.density = sphstab__density_resolve(&sim->p);
  sim->nb = finder_of(p);
  sim->n = n;
  sim->dim = (size_t)p->dim;
  sim->periodic = b == SPHSTAB_PERIODIC;
  sim->solid = sphstab__params_solid(p);
  sim->ns = sim->solid ? sphstab__solid_components(sim->dim) : 0;
  sim->kh = sim->k->kappa * p->h;
  sim->skin = SPHSTAB__SKIN * p->dx;
  if ((st = sphstab__sim_place(sim)) != SPHSTAB_OK ||
      (st = sphstab__sim_uniform(sim, &nneigh)) != SPHSTAB_OK ||
      (st = make_arrays(sim, nneigh)) != SPHSTAB_OK || (st = sim->nb->setup(sim)) != SPHSTAB_OK)
    goto done;
  sphstab__sim_hold(sim);
  for (i = 0; i < sim->dim; i++)
    sim->xmax = fmax(sim->xmax, SPHSTAB__XI_MAX_BOXES * sim->box[i]);
  sim->invalid = 1; /* no list yet */
  if ((st = scheme_setup(sim)) == SPHSTAB_OK)
    st = sphstab_sim_set_state(sim, NULL, NULL);
done:
  if (status)
    *status = st;
  if (st == SPHSTAB_OK)
    return sim;
  sphstab_sim_free(sim);
  return NULL;
}

void sphstab_sim_free(sphstab_sim *sim)
{
  if (sim == NULL)
    return;
  if (sim->nb)
    sim->nb->free(sim);
  sphstab__step_free(sim->step);
  free(sim->ten);
  free(sim->y);
  free(sim->pair);
  free(sim);
}

/* The integrator's history from the current state (KDK's a^{-1}, PEC's
 * y^{-1/2}; scheme/step.c). */
static int start_history(sphstab_sim *sim)
{
  return sim->step->type->start(sim->step, &sim->sys, sim->y);
}

/* The state xi, v (NULL: zero; held particles at rest) at time 0, the
 * density uniform and S = S0: needs no evaluation.  The cell list stays
 * where it still holds: the next pass rebuilds it, as after any step, when
 * a particle is more than skin/2 from its place at the build
 * (sphstab__sim_list), and a list that holds gives the sums a new one
 * would, bit for bit (the same pairs in the same (I, J) order with the same
 * images, and beyond the support pairs that add exact zeros).  The chain's
 * pairs follow the ring order of its build's positions, so its list is
 * rebuilt. */
static void put_state(sphstab_sim *sim, const double *xi, const double *v)
{
  size_t i, a, d = sim->dim;
  for (i = 0; i < sim->count; i++) {
    int h = sim->held[i];
    for (a = 0; a < d; a++) {
      sim->xi[i * d + a] = xi && !h ? xi[i * d + a] : 0.0;
      sim->v[i * d + a] = v && !h ? v[i * d + a] : 0.0;
    }
    sim->rho[i] = sim->rho_bar;
    sim->drho[i] = 0.0;
  }
  memset(sim->ds, 0, sim->count * sim->ns * sizeof *sim->ds); /* S = S0 */
  sim->steps = 0;
  if (sim->nb->order_of_build)
    sim->invalid = 1;
}

/* put_state, with its density and history. */
static int load_state(sphstab_sim *sim, const double *xi, const double *v)
{
  size_t i;
  int st;
  put_state(sim, xi, v);
  if (sim->p.density == SPHSTAB_DENSITY_CONTINUITY) {
    /* rho by summation over the new positions; held particles rho_bar. */
    if ((st = sphstab__sim_density(sim, SPHSTAB_DENSITY_SUMMATION, sim->rho)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < sim->count; i++)
      sim->drho[i] = sim->rho[i] - sim->rho_bar;
  } else if ((st = sphstab__sim_list(sim, sim->xi)) != SPHSTAB_OK) {
    return st;
  }
  for (i = 0; i < sim->count; i++)
    if (!sphstab__finite(sim->rho[i]))
      return SPHSTAB_EBLOWUP;
  return start_history(sim);
}

int sphstab_sim_set_state(sphstab_sim *sim, const double *xi, const double *v)
{
  int st;
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  if (!sphstab__all_within(xi, sim->count * sim->dim, sim->xmax) ||
      !sphstab__all_within(v, sim->count * sim->dim, DBL_MAX))
    return SPHSTAB_EDOM;
  if ((st = load_state(sim, xi, v)) == SPHSTAB_OK)
    return SPHSTAB_OK;
  /* A density or history that is not finite (a user kernel that failed):
   * the uniform state at rest, and the status. */
  put_state(sim, NULL, NULL);
  sphstab__step_rest(sim->step, sim->y);
  return st;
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
  if (sim == NULL || rho == NULL)
    return SPHSTAB_EINVAL;
  /* The estimator at the current positions: the neighbour list may need
   * the rebuild that the next step would do anyway.  Held particles:
   * rho_bar. */
  memcpy(rho, sim->rho, sim->count * sizeof *rho);
  return sphstab__sim_density(sim, sim->p.density, rho);
}

int sphstab_sim_set_density(sphstab_sim *sim, const double *rho)
{
  size_t i;
  if (sim == NULL || rho == NULL)
    return SPHSTAB_EINVAL;
  if (sim->p.density != SPHSTAB_DENSITY_CONTINUITY)
    return SPHSTAB_ENOTSUP;
  for (i = 0; i < sim->count; i++)
    if (!sphstab__positive(rho[i]))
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

int sphstab_sim_step(sphstab_sim *sim, size_t nsteps)
{
  size_t s;
  if (sim == NULL || !sphstab__count_ok(nsteps, 1))
    return SPHSTAB_EINVAL; /* nsteps beyond PTRDIFF_MAX: a negative count converted */
  for (s = 0; s < nsteps; s++) {
    int st = sim->step->type->apply(sim->step, &sim->sys, sim->dts, sim->y);
    if (st != SPHSTAB_OK)
      return st;
    sim->steps++;
  }
  return SPHSTAB_OK;
}

int sphstab_sim_restart(sphstab_sim *sim)
{
  return sim == NULL ? SPHSTAB_EINVAL : start_history(sim);
}

int sphstab_sim_synchronous_velocity(sphstab_sim *sim, double *v)
{
  if (sim == NULL || v == NULL)
    return SPHSTAB_EINVAL;
  return sim->step->type->sync(sim->step, &sim->sys, sim->dts, sim->y, v);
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

double sphstab_sim_momentum(const sphstab_sim *sim)
{
  double m;
  if (sim == NULL || sim->dim > 1)
    return SPHSTAB__NAN;
  sphstab_sim_momentum_k(sim, &m);
  return m;
}

int sphstab_sim_sites(const sphstab_sim *sim, double *x)
{
  if (sim == NULL || x == NULL)
    return SPHSTAB_EINVAL;
  memcpy(x, sim->X, sim->count * sim->dim * sizeof *x);
  return SPHSTAB_OK;
}

int sphstab_sim_box(const sphstab_sim *sim, double *length)
{
  if (sim == NULL || length == NULL)
    return SPHSTAB_EINVAL;
  memcpy(length, sim->box, sim->dim * sizeof *length);
  return SPHSTAB_OK;
}
