/* cells.c: the 2D/3D neighbour finder: a cell list over the periodic box (the pairs by minimum image from the neighbouring cells) or over a body in vacuum. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/array.h"
#include "kernel/lattice.h"
#include "sim/sim.h"

/*
 * Particles are binned by wrapped position into nc[a] >= 2 cells per
 * axis, each at least the reach kappa h + skin wide (a counting sort,
 * O(count + cells)); the pairs closer than the reach come from the 3^dim
 * neighbouring cells (2 per axis when an axis has only 2 cells, where -1
 * and +1 are the same cell).  A pair's vector is d0 + (xi_I - xi_J), d0 the
 * minimum image of X_I - X_J chosen at the build from the full positions
 * and kept until the next build, so that 1e-10 dx perturbations keep their
 * digits.  The box must hold the reach in less than half of every edge:
 * then each pair within the reach has exactly one image, and a particle
 * never meets its own.
 */

/* The cell of particle I at the displacements x, by its wrapped position. */
static size_t cell_of(const sphstab_sim *sim, const double *x, size_t I)
{
  size_t d = sim->dim, a, cell = 0, stride = 1;
  for (a = 0; a < d; a++) {
    double pos = sim->X[I * d + a] + x[I * d + a], Lb = sim->box[a], w, t;
    size_t ia;
    /* Periodic: wrapped into [0, Lb] (Lb itself by rounding); a body: a
     * particle outside the box is in the edge cell (every neighbour it has
     * within the reach is there or in the next cell, a cell being at
     * least the reach wide). */
    w = sim->periodic ? pos - Lb * floor(pos / Lb) : pos;
    t = w / Lb * (double)sim->nc[a];
    ia = t >= (double)sim->nc[a] ? sim->nc[a] - 1 : t > 0.0 ? (size_t)t : 0;
    cell += ia * stride;
    stride *= sim->nc[a];
  }
  return cell;
}

/* The pairs (I, J > I) between particle I and the members of cell c. */
static int pairs_with_cell(sphstab_sim *sim, const double *x, size_t I, size_t c)
{
  size_t d = sim->dim, k, a;
  /* Squares in the force pass's units (sim.h): no overflow at any scale. */
  double reach = (sim->kh + sim->skin) * sim->xs, reach2 = reach * reach;
  for (k = sim->cstart[c]; k < sim->cstart[c + 1]; k++) {
    size_t J = sim->cidx[k];
    double d0[3] = {0, 0, 0}, r2 = 0.0;
    if (J <= I)
      continue;
    for (a = 0; a < d; a++) {
      double s = sim->X[I * d + a] - sim->X[J * d + a];
      double full = s + (x[I * d + a] - x[J * d + a]);
      d0[a] = sim->periodic ? s - sim->box[a] * nearbyint(full / sim->box[a]) : s;
      full = (d0[a] + (x[I * d + a] - x[J * d + a])) * sim->xs;
      r2 += full * full;
    }
    if (r2 < reach2 && sphstab__sim_push(sim, I, J, d0) != SPHSTAB_OK)
      return SPHSTAB_ENOMEM;
  }
  return SPHSTAB_OK;
}

/* The cells around cell c (itself included) into out, in the order of the
 * offsets -1, 0, 1 per axis (0, 1 on an axis of 2 cells, where -1 and 1 are
 * the same cell), axis 0 outermost; their number. */
static size_t neighbour_cells(const sphstab_sim *sim, size_t c, size_t out[27])
{
  long off[3][3] = {{0}, {0}, {0}};
  size_t noff[3] = {1, 1, 1}, ci[3] = {0, 0, 0}, o[3], a, m = 0;
  int wrap = sim->periodic;
  for (a = 0; a < sim->dim; a++) {
    ci[a] = c % sim->nc[a];
    c /= sim->nc[a];
    noff[a] = wrap && sim->nc[a] == 2 ? 2 : 3;
    off[a][0] = wrap && sim->nc[a] == 2 ? 0 : -1;
    off[a][1] = off[a][0] + 1;
    off[a][2] = 1;
  }
  for (o[0] = 0; o[0] < noff[0]; o[0]++)
    for (o[1] = 0; o[1] < noff[1]; o[1]++)
      for (o[2] = 0; o[2] < noff[2]; o[2]++) {
        size_t cell = 0, stride = 1;
        int inside = 1;
        for (a = 0; a < sim->dim; a++) {
          size_t nca = sim->nc[a];
          long oa = off[a][o[a]];
          /* A body's edge cells have no neighbour beyond the edge. */
          if (!wrap && ((oa < 0 && ci[a] == 0) || (oa > 0 && ci[a] + 1 == nca)))
            inside = 0;
          cell += (oa < 0 ? (ci[a] + nca - 1) % nca : (ci[a] + (size_t)oa) % nca) * stride;
          stride *= nca;
        }
        if (inside)
          out[m++] = cell;
      }
  return m;
}

/* The end of each key's run in a counting sort of the np pairs by I
 * (by_i) or by J into end[N]: end[k] = the pairs whose key is at most k.
 * The sort then fills each run from its end, the pairs taken last first,
 * so that the pairs of one key keep their order (a stable sort). */
static void run_ends(size_t *end, size_t N, const sphstab__pair *pair, size_t np, int by_i)
{
  size_t p, k;
  memset(end, 0, N * sizeof *end);
  for (p = 0; p < np; p++)
    end[by_i ? pair[p].i : pair[p].j]++;
  for (k = 1; k < N; k++)
    end[k] += end[k - 1];
}

/* The pairs of the list and their d0 put in the order of (I, J), J
 * ascending within each I (the build leaves them by I, J in the order of
 * the cells): the force pass then walks the particles' arrays in order,
 * which on a lattice repeats the same pattern of support branches for
 * every I (measured: the FCC box of bench_sim --floor at h/dx 1.3 took
 * 2.3 times the floor's CPU time in the cells' order, 1.15 times in this
 * one).  Method: two stable counting sorts, by J then by I, O(pairs
 * + count); scratch: cof (free after the binning), pw (one size_t per
 * pair) and pg (dim doubles per pair, room for a pair when dim >= 2): the
 * pass recomputes both before anything reads them.  Skipped (the cells'
 * order kept) where the types do not fit. */
static void sort_pairs(sphstab_sim *sim)
{
  size_t np = sim->npair, N = sim->count, d = sim->dim, p, q, a;
  size_t *end = sim->cof, *order = (size_t *)(void *)sim->pg, *dest = (size_t *)(void *)sim->pw;
  sphstab__pair *tp = (sphstab__pair *)(void *)sim->pg;
  double *td = sim->pg;
  if (sizeof(size_t) > sizeof(double) || sizeof *tp > d * sizeof(double))
    return;
  run_ends(end, N, sim->pair, np, 0);
  for (p = np; p-- > 0;)
    order[--end[sim->pair[p].j]] = p; /* the pairs by J */
  run_ends(end, N, sim->pair, np, 1);
  for (q = np; q-- > 0;) {
    p = order[q];
    dest[p] = --end[sim->pair[p].i]; /* by I, stably: by (I, J) */
  }
  for (p = 0; p < np; p++)
    tp[dest[p]] = sim->pair[p];
  memcpy(sim->pair, tp, np * sizeof *tp);
  for (p = 0; p < np; p++)
    for (a = 0; a < d; a++)
      td[dest[p] * d + a] = sim->pd0[p * d + a];
  memcpy(sim->pd0, td, np * d * sizeof *td);
}

static int build(sphstab_sim *sim, const double *x)
{
  size_t I, c, N = sim->count;
  /* Counting sort of the particles by cell, as sort_pairs' (each run
   * filled from its end): cstart[c] ends as the start of cell c's run and
   * cstart[ncells] as N. */
  memset(sim->cstart, 0, (sim->ncells + 1) * sizeof *sim->cstart);
  for (I = 0; I < N; I++) {
    sim->cof[I] = cell_of(sim, x, I);
    sim->cstart[sim->cof[I]]++;
  }
  for (c = 1; c <= sim->ncells; c++)
    sim->cstart[c] += sim->cstart[c - 1];
  for (I = N; I-- > 0;)
    sim->cidx[--sim->cstart[sim->cof[I]]] = I;
  for (I = 0; I < N; I++) {
    size_t cells[27], m = neighbour_cells(sim, sim->cof[I], cells), k;
    for (k = 0; k < m; k++)
      if (pairs_with_cell(sim, x, I, cells[k]) != SPHSTAB_OK)
        return SPHSTAB_ENOMEM;
  }
  sort_pairs(sim);
  return SPHSTAB_OK;
}

/* Periodic: the box of n cells per side holds the reach kappa h + dx/4 in
 * less than half of every edge.  A body (SPHSTAB_FIXED_ENDS): it has a
 * free particle, the first basis site of cell j in every axis, j the first
 * cell whose corner lies beyond one support (sites.c's held layer) from
 * both faces: n >= 2 j + 2. */
static int fits(const sphstab_params *p, const sphstab_kernel *k, size_t n, sphstab_boundary b)
{
  const sphstab__lattice *L = sphstab__lattice_get(sphstab__lattice_resolve(p));
  double reach = k->kappa * p->h + SPHSTAB__SKIN * p->dx;
  double kh = k->kappa * p->h * (1.0 + SPHSTAB__EDGE_TOL);
  int a;
  if (L == NULL || L->dim != p->dim)
    return 0;
  for (a = 0; a < L->dim; a++) {
    double j = floor(kh / (L->cell[a] * p->dx)) + 1.0;
    if (b == SPHSTAB_PERIODIC ? !(2.0 * reach < (double)n * L->cell[a] * p->dx)
                              : !((double)n >= 2.0 * j + 2.0))
      return 0;
  }
  return 1;
}

/* Cells per axis: as many as fit with edges >= the reach (at least 2). */
static int setup(sphstab_sim *sim)
{
  size_t a, N = sim->count;
  double reach = sim->kh + sim->skin;
  sim->ncells = 1;
  for (a = 0; a < sim->dim; a++) {
    double t = floor(sim->box[a] / reach);
    sim->nc[a] = t < 2.0 ? 2 : (size_t)t; /* t <= box / (dx/4): bounded by 8 n */
    if (!sphstab__mul_size(sim->ncells, sim->nc[a], &sim->ncells))
      return SPHSTAB_ENOMEM;
  }
  if (sim->ncells == (size_t)-1)
    return SPHSTAB_ENOMEM;
  sim->cstart = (size_t *)malloc((sim->ncells + 1) * sizeof(size_t));
  sim->cidx = (size_t *)malloc(2 * N * sizeof(size_t));
  if (sim->cstart == NULL || sim->cidx == NULL)
    return SPHSTAB_ENOMEM;
  sim->cof = sim->cidx + N;
  return SPHSTAB_OK;
}

static void release(sphstab_sim *sim)
{
  free(sim->cstart);
  free(sim->cidx);
}

const sphstab__finder sphstab__cell_finder = {
    .name = "cells", .fits = fits, .setup = setup, .build = build, .free = release};
