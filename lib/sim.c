/* sim.c: the thin 1D SPH integrator that runs the analysed schemes term for term. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lattice.h"
#include "sim.h"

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
 * together.  On failure the list is incomplete, so the next step must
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
  if (g == NULL) {
    sim->invalid = 1;
    return SPHSTAB_ENOMEM;
  }
  sim->pgrad = g;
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

/* Accelerations a^n of all particles (held ones are ignored later); for
 * continuity density also stores each pair's kernel gradient. */
static void accelerations(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->p;
  size_t n = sim->n, i, p;
  double m = P->mass, K = P->bulk_modulus, hi = 1.0 / P->h, c2 = sim->k->norm[0] * hi * hi;
  double rb2 = 1.0 / (sim->rho_bar * sim->rho_bar), ah = P->alpha * P->h, eh2 = P->epsilon * P->h * P->h;
  double sq = sqrt(K * P->rho0);
  int visc = P->alpha > 0.0, approach = sim->visc == SPHSTAB_VISC_APPROACH;
  int cont = P->density == SPHSTAB_DENSITY_CONTINUITY;

  for (i = 0; i < n; i++) {
    sim->sig[i] = -K * ((sim->rho[i] - P->rho0) / sim->rho[i]);
    sim->acc[i] = 0.0;
  }
  for (p = 0; p < sim->npair; p++) {
    const sphstab__pair *q = &sim->pair[p];
    size_t I = q->i, J = q->j;
    double r = q->d0 + (sim->xi[I] - sim->xi[J]), f[3], g, fij, fji, Q = 0.0;
    double ri, rj;
    sphstab__kernel_f(sim->k, 1, fabs(r) * hi, f);
    g = r > 0.0 ? c2 * f[1] : r < 0.0 ? -c2 * f[1] : 0.0; /* dW(x_I - x_J)/dx_I */
    if (cont)
      sim->pgrad[p] = g;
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
          rc = 0.5 * (ri + rj) * 0.5 * (sq / ri + sq / rj);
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
    sim->acc[I] += m * fij * g;
    sim->acc[J] -= m * fji * g;
  }
}

/* 1 if the velocity and position updates of the free particles are all
 * finite, the new displacements within the representable range
 * (XI_MAX_BOXES) and the densities finite. */
static int update_finite(const sphstab_sim *sim)
{
  size_t i;
  double dt = sim->p.dt, xmax = XI_MAX_BOXES * sim->L;
  for (i = 0; i < sim->n; i++) {
    double vn, xn;
    if (sim->held[i])
      continue;
    vn = sim->v[i] + dt * sim->acc[i];
    xn = sim->xi[i] + dt * vn;
    if (!sphstab__finite(vn) || !(fabs(xn) <= xmax) || !sphstab__finite(sim->rho[i]))
      return 0;
  }
  return 1;
}

/* Continuity density: rho^{n+1} = rho^n + dt sum_J m (v_I - v_J)^{n+1/2}
 * dW(x_I^n - x_J^n)/dx_I with the gradients of the force pass;
 * SPHSTAB_EBLOWUP (nothing written) if a new density is not finite. */
static int continuity_update(sphstab_sim *sim)
{
  size_t n = sim->n, i, p;
  double dt = sim->p.dt, m = sim->p.mass;
  for (i = 0; i < n; i++)
    sim->tmp[i] = 0.0;
  for (p = 0; p < sim->npair; p++) {
    const sphstab__pair *q = &sim->pair[p];
    double vi = sim->v[q->i] + (sim->held[q->i] ? 0.0 : dt * sim->acc[q->i]);
    double vj = sim->v[q->j] + (sim->held[q->j] ? 0.0 : dt * sim->acc[q->j]);
    double d = m * (vi - vj) * sim->pgrad[p];
    sim->tmp[q->i] += d;
    sim->tmp[q->j] += d;
  }
  for (i = 0; i < n; i++)
    if (!sim->held[i] && !sphstab__finite(sim->drho[i] + dt * sim->tmp[i]))
      return SPHSTAB_EBLOWUP;
  for (i = 0; i < n; i++)
    if (!sim->held[i])
      sim->drho[i] += dt * sim->tmp[i];
  return SPHSTAB_OK;
}

/* One step; SPHSTAB_EBLOWUP (state unchanged) if it would produce a
 * non-finite value: the whole update is checked before any of it is
 * committed. */
static int step_once(sphstab_sim *sim)
{
  size_t i;
  double dt = sim->p.dt;
  int st;
  if (stale(sim) && (st = build(sim)) != SPHSTAB_OK)
    return st;
  densities(sim, sim->p.density, sim->rho, sim->tmp);
  accelerations(sim);
  if (!update_finite(sim))
    return SPHSTAB_EBLOWUP;
  if (sim->p.density == SPHSTAB_DENSITY_CONTINUITY && (st = continuity_update(sim)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < sim->n; i++) {
    if (sim->held[i])
      continue;
    sim->v[i] += dt * sim->acc[i];
    sim->xi[i] += dt * sim->v[i];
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
    int st = sim->dim > 1 ? sphstab__sim_nd_step(sim) : step_once(sim);
    if (st != SPHSTAB_OK)
      return st;
  }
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
  sim->c_bar = sqrt(P->bulk_modulus * P->rho0) / sim->rho_bar;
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

/* The parameter check of the integrator: sphstab_params_check, except that
 * a 2D/3D set that the analysis of this version does not cover (ENOTSUP
 * for dim > 1, all other fields valid) is accepted when its 1D projection
 * is; then what the integrator itself does not run in 2D/3D is ENOTSUP. */
static int check_params(const sphstab_params *p, sphstab_boundary b)
{
  int st = sphstab_params_check(p);
  if (st == SPHSTAB_OK && (int)b != SPHSTAB_PERIODIC && (int)b != SPHSTAB_FIXED_ENDS)
    return SPHSTAB_EINVAL;
  if (st == SPHSTAB_ENOTSUP && p->dim > 1) {
    sphstab_params q = *p;
    q.dim = 1;
    q.lattice = SPHSTAB_LATTICE_CHAIN;
    st = sphstab_params_check(&q);
  }
  if (st != SPHSTAB_OK)
    return st;
  if ((int)b != SPHSTAB_PERIODIC && (int)b != SPHSTAB_FIXED_ENDS)
    return SPHSTAB_EINVAL;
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
    st = sphstab_sim_set_state(sim, NULL, NULL);
  if (st != SPHSTAB_OK) {
    sphstab_sim_free(sim);
    sim = NULL;
  }
  *status = st;
  return sim;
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
  if (b == SPHSTAB_PERIODIC) {
    /* A particle must never meet its own image: L > 2 (kappa h + skin) + dx. */
    if (!((double)n * p->dx > 2.0 * (kappa * p->h + SKIN * p->dx) + p->dx))
      st = SPHSTAB_EDOM;
  } else {
    /* Held: the nsh + 1 particles within one support of each end; at least
     * one free particle and a chain of two supports. */
    if (!(n > 2 * (nsh + 1) && (double)n * p->dx >= 2.0 * kappa * p->h))
      st = SPHSTAB_EDOM;
  }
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
  if (!sim->buf || !sim->rank || !sim->unwrap || !sim->held || !sim->pair || !sim->pgrad) {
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
    return summation_now(sim);
  return d > 1 ? sphstab__sim_nd_build(sim) : build(sim);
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
