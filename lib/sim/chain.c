/* chain.c: the 1D neighbour finder: the particles sorted along the line or ring, the pairs from a walk up the order, the neighbour-volume density from the gaps. */
#include <math.h>
#include <stdlib.h>

#include "core/array.h"
#include "kernel/kernel.h"
#include "sim/sim.h"

/*
 * Particle i sits at i dx + xi_i.  The keys are the positions on the line,
 * or on the ring with the number of wraps of each particle kept apart, and
 * the ranks are sorted by key (insertion sort: the order changes little
 * between builds, so this is O(n) in practice); the pairs closer than the
 * reach come from a walk up the order from each rank.  A pair's lattice
 * part d0 is an integer number of dx (the image shift included), formed
 * exactly from the indices, so perturbations far below the spacing keep
 * their precision on long chains.  Besides the common rule (a particle
 * moved skin/2), the neighbour-volume density needs a rebuild when two
 * rank neighbours have crossed.
 */

/* Lattice separation of particles a and b, a's site minus b's image after
 * w wraps. */
static double lattice(const sphstab_sim *sim, size_t a, size_t b, long w)
{
  return ((double)a - (double)b - (double)w * (double)sim->n) * sim->p.dx;
}

/* Image shift of particle J seen from I when J follows I in ring order
 * after c wraps. */
static long image(const sphstab_sim *sim, size_t I, size_t J, long c)
{
  return sim->periodic ? c - sim->unwrap[J] + sim->unwrap[I] : 0;
}

/* Sort keys at the displacements x, then the ranks by key. */
static void sort_ranks(sphstab_sim *sim, const double *x)
{
  size_t k, n = sim->n;
  for (k = 0; k < n; k++) {
    double pos = (double)k * sim->p.dx + x[k];
    if (sim->periodic) {
      double u = floor(pos / sim->box[0]);
      sim->unwrap[k] = (long)u;
      sim->key[k] = pos - u * sim->box[0];
    } else {
      sim->key[k] = pos;
    }
  }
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

/* Walk up the order from rank k and push the pairs closer than the reach. */
static int walk(sphstab_sim *sim, const double *x, size_t k)
{
  size_t n = sim->n, I = sim->rank[k], t;
  double reach = sim->kh + sim->skin;
  for (t = 1; t < n; t++) {
    size_t kk = k + t, J;
    double d0;
    if (kk >= n && !sim->periodic)
      break;
    J = sim->rank[kk % n];
    d0 = lattice(sim, I, J, image(sim, I, J, (long)(kk / n)));
    if (-(d0 + (x[I] - x[J])) >= reach) /* x_J^image - x_I */
      break;
    if (sphstab__sim_push(sim, I, J, &d0) != SPHSTAB_OK)
      return SPHSTAB_ENOMEM;
  }
  return SPHSTAB_OK;
}

/* The rank order, the gaps between rank neighbours and the pairs. */
static int build(sphstab_sim *sim, const double *x)
{
  size_t n = sim->n, k;
  sort_ranks(sim, x);
  for (k = 0; k < n; k++) {
    /* Gap to the next rank (ring: the last wraps to the first). */
    if (k + 1 < n || sim->periodic) {
      size_t I = sim->rank[k], J = sim->rank[(k + 1) % n];
      sim->gap0[k] = -lattice(sim, I, J, image(sim, I, J, k + 1 < n ? 0 : 1));
      sim->gapj[k] = J;
    }
    if (walk(sim, x, k) != SPHSTAB_OK)
      return SPHSTAB_ENOMEM;
  }
  return SPHSTAB_OK;
}

/* 1 if, for the neighbour-volume density, two rank neighbours crossed. */
static int stale(const sphstab_sim *sim, const double *x)
{
  size_t i, ngap = sim->periodic ? sim->n : sim->n - 1;
  if (sim->p.density != SPHSTAB_DENSITY_NEIGHBOUR)
    return 0;
  for (i = 0; i < ngap; i++) {
    size_t I = sim->rank[i], J = sim->gapj[i];
    if (!(sim->gap0[i] + (x[J] - x[I]) > 0.0))
      return 1;
  }
  return 0;
}

/* The neighbour-volume density 2m / (x_{l+1} - x_{l-1}) of the free
 * particles, by rank; sim->tmp holds the gaps. */
static void volume(const sphstab_sim *sim, const double *x, double *rho)
{
  size_t n = sim->n, i, ngap = sim->periodic ? n : n - 1;
  double m = sim->p.mass, *gap = sim->tmp;
  for (i = 0; i < ngap; i++) {
    size_t I = sim->rank[i], J = sim->gapj[i];
    gap[i] = sim->gap0[i] + (x[J] - x[I]);
  }
  for (i = 0; i < n; i++) {
    size_t I = sim->rank[i];
    if (sim->held[I])
      continue;
    /* A free particle at an end of a fixed-ends chain (it has passed
     * through the held particles, which late in a clumping run happens)
     * has one neighbour: the one-sided volume. */
    if (!sim->periodic && i == 0)
      rho[I] = m / gap[0];
    else if (!sim->periodic && i + 1 == n)
      rho[I] = m / gap[n - 2];
    else
      rho[I] = 2.0 * m / (gap[i] + gap[i > 0 ? i - 1 : n - 1]);
  }
}

/* Periodic: a particle must never meet its own image,
 * L > 2 (kappa h + skin) + dx.  Fixed ends: the nsh + 1 particles within
 * one support of each end are held; at least one free particle and a
 * chain of two supports. */
static int fits(const sphstab_params *p, const sphstab_kernel *k, size_t n, sphstab_boundary b)
{
  size_t nsh;
  if (b == SPHSTAB_PERIODIC)
    return (double)n * p->dx > 2.0 * (k->kappa * p->h + SPHSTAB__SKIN * p->dx) + p->dx;
  nsh = sphstab__shell_count(k->kappa, p->h / p->dx);
  return n > 2 * (nsh + 1) && (double)n * p->dx >= 2.0 * k->kappa * p->h;
}

static int setup(sphstab_sim *sim)
{
  size_t n = sim->n, i;
  sim->key = (double *)malloc(2 * n * sizeof(double));
  sim->rank = (size_t *)malloc(2 * n * sizeof(size_t));
  sim->unwrap = (long *)malloc(n * sizeof(long));
  if (sim->key == NULL || sim->rank == NULL || sim->unwrap == NULL)
    return SPHSTAB_ENOMEM;
  sim->gap0 = sim->key + n;
  sim->gapj = sim->rank + n;
  for (i = 0; i < n; i++)
    sim->rank[i] = i;
  return SPHSTAB_OK;
}

static void release(sphstab_sim *sim)
{
  free(sim->key);
  free(sim->rank);
  free(sim->unwrap);
}

const sphstab__finder sphstab__chain_finder = {.name = "chain",
                                               .fits = fits,
                                               .setup = setup,
                                               .build = build,
                                               .stale = stale,
                                               .volume = volume,
                                               .free = release,
                                               .order_of_build = 1};
