/* zone.c: the neighbour-table source's part of the one search: the pass over the zone grid (zonegrid.c), the compass refinements and the criterion's modes (the long-wave limit over directions: longwave.c). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/source.h"
#include "core/parallel.h"
#include "core/eig.h"
#include "core/num.h"
#include "kernel/lattice.h"

/*
 * The zone grid (zonegrid.c, planned on the first search): the points of
 * a Cartesian grid of spacing hk in the lattice's irreducible wedge and
 * the Brillouin zone.
 *
 * The search's part (source.h; search.c has the contract): one pass over
 * the zone grid (its sums are planned; O(1) small dense algebra per point,
 * plus two eigen-solves of order 2d on the general path) on the scene's threads,
 * every point visited into the records; for each of the five objectives
 * (the fifth, the pair gap, only where M is not symmetric) the REFINE
 * best strict local minima of the grid are refined by a compass
 * search (steps along each axis, halved when none improves, down to
 * STEP_MIN or MAX_EVAL evaluations).  The long-wave limit k -> 0, where M
 * and phi vanish together, enters the verdict through the limit of
 * M / phi along each direction n, M2(n) / (n^T P n) with the plan's
 * long-wave tensors, maximised over directions by a scan and the same
 * compass search in angle.  The criterion's modes are the half-reciprocal
 * points K (2K in the reciprocal lattice), where every sin(K.x_j)
 * vanishes.  Cost: the pass, and at most 5 REFINE + 3 refinements of
 * MAX_EVAL evaluations of O(table) each, per image; the pass allocates
 * its scratch (five doubles per zone point).
 */

#define REFINE 8
#define MAX_EVAL SPHSTAB__COMPASS_MAX_EVAL
#define STEP_MIN SPHSTAB__COMPASS_STEP_MIN

#define NOBJ SPHSTAB__NOBJ

/* Index of objective obj of zone point z in the scratch. */
static size_t at(size_t z, int obj) { return z * NOBJ + (size_t)obj; }

/* Visit zone point z (its sums are planned), or with g its image g k
 * (images.c: the planned sums turned), its mode the grid's
 * (sphstab__table_mode_grid, as the pairs of visit_range). */
static void visit_point(sphstab__search *S, size_t z, const double *g, double *val)
{
  const sphstab__ndplan *nd = S->s->nd;
  const sphstab__kxsums *x = nd->zxsums != NULL ? &nd->zxsums[z] : NULL;
  sphstab__ksums gu;
  sphstab__kxsums gx;
  sphstab__mode md;
  double gk[3];
  int st;
  if (g == NULL) {
    st = sphstab__table_mode_grid(S->s, &nd->zsums[z], x, &md);
    sphstab__visit(S, st, &md, nd->zk[z], val);
    return;
  }
  sphstab__ksums_image(nd->d, g, nd->zk[z], &nd->zsums[z], x, gk, &gu, &gx);
  st = sphstab__table_mode_grid(S->s, &gu, x != NULL ? &gx : NULL, &md);
  sphstab__visit(S, st, &md, gk, val);
}

/* The mode at k visited, its values into val, from the sums the scene's
 * scalars need (sphstab__zone_cached_sums), unlike the grid's, which keep V for the
 * other scenes of the geometry. */
static void visit_k(sphstab__search *S, const double *k, double val[SPHSTAB__NOBJ])
{
  sphstab__wsums u;
  sphstab__mode md;
  sphstab__zone_cached_sums(S->s, k, &u);
  sphstab__visit(S, sphstab__table_mode(S->s, &u.table.k, &u.table.x, &md), &md, k, val);
}

/* Objective obj of the mode at k, visited. */
static double visit_at(sphstab__search *S, const double *k, int obj)
{
  double val[SPHSTAB__NOBJ];
  visit_k(S, k, val);
  return val[obj];
}

/* Zone points per thread at the least (a visit costs a few microseconds,
 * a thread tens to start). */
#define VISIT_PART 64

typedef struct {
  sphstab__search part[SPHSTAB__MAX_THREADS];
  double *vals;
  const double *g; /* the image (NULL: the wedge) */
} pass;

/* Visit zone points [lo, hi) into the records of their part: two at a
 * time, their modes formed together (sphstab__table_mode_pair: the same
 * modes) and visited in order. */
static void visit_range(void *ctx, size_t lo, size_t hi, int p)
{
  pass *P = (pass *)ctx;
  sphstab__search *S = &P->part[p];
  const sphstab__ndplan *nd = S->s->nd;
  size_t z;
  if (P->g != NULL) { /* an image: its points one at a time, their sums turned */
    for (z = lo; z < hi; z++)
      visit_point(S, z, P->g, &P->vals[at(z, 0)]);
    return;
  }
  for (z = lo; z + 1 < hi; z += 2) {
    sphstab__mode md[2];
    int st[2];
    sphstab__table_mode_pair(S->s, &nd->zsums[z], nd->zxsums != NULL ? &nd->zxsums[z] : NULL,
                             &md[0], &nd->zsums[z + 1],
                             nd->zxsums != NULL ? &nd->zxsums[z + 1] : NULL, &md[1], st);
    sphstab__visit(S, st[0], &md[0], nd->zk[z], &P->vals[at(z, 0)]);
    sphstab__visit(S, st[1], &md[1], nd->zk[z + 1], &P->vals[at(z + 1, 0)]);
  }
  if (z < hi)
    visit_point(S, z, NULL, &P->vals[at(z, 0)]);
}

/* The pass over the zone grid, on the scene's threads: each part keeps its
 * own records, merged in part order with the visit's rules (maxima,
 * minimum, the rate's tie to the larger |k| and then the earlier point,
 * the first failure), which gives the serial records bit for bit. */
static void zone_pass(sphstab__search *S, const double *g, double *vals)
{
  const sphstab__ndplan *nd = S->s->nd;
  int parts, p;
  pass *P = (pass *)malloc(sizeof *P);
  if (P == NULL) { /* serial, in place */
    size_t z;
    for (z = 0; z < nd->nzone; z++)
      visit_point(S, z, g, &vals[at(z, 0)]);
    return;
  }
  for (p = 0; p < SPHSTAB__MAX_THREADS; p++)
    P->part[p] = *S;
  P->vals = vals;
  P->g = g;
  parts = sphstab__parallel(sphstab__threads_resolve(S->s->threads), nd->nzone, VISIT_PART,
                            visit_range, P);
  for (p = 0; p < parts; p++)
    sphstab__search_merge(S, &P->part[p]);
  free(P);
}

/* The points a scan's compass searches have evaluated, with their
 * values: a search that steps back to a point (k + h - h is k in most
 * bits), or that another objective's search has visited, reads them
 * instead of visiting again.  Exact: a visit is a function of the bits of
 * k, and visiting a point twice leaves the records as once (maxima,
 * minimum, the rate's tie to the larger |k|, the first failure), so only
 * bit-for-bit equal wave vectors match.  The grid's own points (a first
 * step from a grid point often lands on its neighbour's bits) are read
 * from the pass's values.  Open addressing on a hash of the bits, kept
 * over the passes (one per image), filled to half its 16384 slots at most
 * (so a miss ends in a few probes; beyond, a visit is not kept). */
#define MEMO_SLOTS 16384

typedef struct {
  const double *vals; /* the wedge pass's values of its zone points (NULL: in an image's pass) */
  size_t n;
  unsigned char used[MEMO_SLOTS];
  double k[MEMO_SLOTS][3];
  double val[MEMO_SLOTS][NOBJ];
} memo;

/* The slot of k in m: its own if k is there, else the empty one where it
 * goes (none: MEMO_SLOTS, never at half filling). */
static size_t memo_slot(const memo *m, int d, const double *k)
{
  size_t i = sphstab__k_hash(d, k) & (MEMO_SLOTS - 1), n;
  for (n = 0; n < MEMO_SLOTS; n++, i = (i + 1) & (MEMO_SLOTS - 1))
    if (!m->used[i] || memcmp(m->k[i], k, (size_t)d * sizeof *k) == 0)
      return i;
  return MEMO_SLOTS;
}

/* The zone point whose wave vector has k's bits, or -1. */
static long grid_point(const sphstab__ndplan *nd, const double *k)
{
  size_t cell = 0, stride = 1;
  long z;
  int a;
  for (a = 0; a < nd->d; a++) {
    double i = floor(k[a] / nd->hk + 0.5);
    if (!(i >= 0.0 && i < (double)nd->box[a]))
      return -1;
    cell += (size_t)i * stride;
    stride *= nd->box[a];
  }
  z = nd->index[cell];
  if (z < 0 || memcmp(nd->zk[z], k, (size_t)nd->d * sizeof *k) != 0)
    return -1;
  return z;
}

/* Objective obj at k, from the memo m when it has k (m may be NULL). */
static double memo_at(sphstab__search *S, memo *m, const double *k, int obj)
{
  const sphstab__ndplan *nd = S->s->nd;
  double val[SPHSTAB__NOBJ];
  size_t i;
  long z;
  int d = nd->d;
  if (m == NULL)
    return visit_at(S, k, obj);
  if (m->vals != NULL && (z = grid_point(nd, k)) >= 0)
    return m->vals[at((size_t)z, obj)];
  i = memo_slot(m, d, k);
  if (i < MEMO_SLOTS && m->used[i])
    return m->val[i][obj];
  visit_k(S, k, val);
  if (i < MEMO_SLOTS && m->n < MEMO_SLOTS / 2) {
    m->used[i] = 1;
    memset(m->k[i], 0, sizeof m->k[i]);
    memcpy(m->k[i], k, (size_t)d * sizeof *k);
    memcpy(m->val[i], val, sizeof val);
    m->n++;
  }
  return val[obj];
}

/* Compass search on objective obj from k (value f), first step h; the
 * evaluations through the memo m (NULL: none); the lowest value, at kout
 * (NULL: not wanted). */
static double compass(sphstab__search *S, memo *m, int obj, const double *k0, double f, double h,
                      double *kout)
{
  double k[3] = {0, 0, 0};
  int d = S->s->nd->d, n = 0, a;
  memcpy(k, k0, (size_t)d * sizeof *k);
  while (h >= STEP_MIN && n < MAX_EVAL) {
    int moved = 0;
    for (a = 0; a < d && !moved && n < MAX_EVAL; a++) {
      int sg;
      for (sg = -1; sg <= 1 && !moved; sg += 2) {
        double kt[3], ft;
        memcpy(kt, k, sizeof kt);
        kt[a] += sg * h;
        ft = memo_at(S, m, kt, obj);
        n++;
        if (ft < f) {
          f = ft;
          memcpy(k, kt, sizeof k);
          moved = 1;
        }
      }
    }
    if (!moved)
      h *= 0.5;
  }
  if (kout != NULL)
    memcpy(kout, k, 3 * sizeof *k);
  return f;
}

/* 1 if zone point z is a strict local minimum of objective obj among its
 * grid neighbours (planned: nd->znb). */
static int strict_min(const sphstab__ndplan *nd, const double *vals, size_t z, int obj)
{
  double v = vals[at(z, obj)];
  const int32_t *nb = nd->znb + z * 6;
  int j;
  if (!(v < DBL_MAX))
    return 0;
  for (j = 0; j < 2 * nd->d; j++)
    if (nb[j] >= 0 && !(v < vals[at((size_t)nb[j], obj)]))
      return 0;
  return 1;
}

/* The wave vector of zone point z, or with g its image g k. */
static void point_k(const sphstab__ndplan *nd, size_t z, const double *g, double k[3])
{
  sphstab__ksums gu;
  sphstab__kxsums gx;
  if (g == NULL)
    memcpy(k, nd->zk[z], 3 * sizeof *k);
  else
    sphstab__ksums_image(nd->d, g, nd->zk[z], &nd->zsums[z], NULL, k, &gu, &gx);
}

/* Each objective's REFINE lowest strict local minima on the grid into
 * best (lowest first; their number into nb) and its lowest grid point
 * (the first of equals) into low: one sweep of the values for all of
 * them, so that each point's neighbours are read once. */
static void grid_minima(const sphstab__ndplan *nd, const double *vals, size_t best[NOBJ][REFINE],
                        size_t nb[NOBJ], size_t low[NOBJ])
{
  size_t z, j;
  int obj;
  for (obj = 0; obj < NOBJ; obj++)
    nb[obj] = low[obj] = 0;
  for (z = 0; z < nd->nzone; z++)
    for (obj = 0; obj < NOBJ; obj++) {
      size_t *b = best[obj];
      double v = vals[at(z, obj)];
      if (v < vals[at(low[obj], obj)])
        low[obj] = z;
      if (!strict_min(nd, vals, z, obj))
        continue;
      /* Keep the REFINE lowest (insertion into a short sorted list). */
      if (nb[obj] < REFINE)
        b[nb[obj]++] = z;
      else if (v < vals[at(b[REFINE - 1], obj)])
        b[REFINE - 1] = z;
      else
        continue;
      for (j = nb[obj] - 1; j > 0 && vals[at(b[j], obj)] < vals[at(b[j - 1], obj)]; j--) {
        size_t t = b[j];
        b[j] = b[j - 1];
        b[j - 1] = t;
      }
    }
}

/* The minima zs[0..n) of objective obj on the grid of image g (NULL: the
 * wedge) refined, the compass's evaluations through the memo m; the
 * lowest refined value into *fb and its k into kb where it is below
 * *fb. */
static void refine_minima(sphstab__search *S, memo *m, const double *vals, int obj, const double *g,
                          const size_t *zs, size_t n, double *fb, double *kb)
{
  const sphstab__ndplan *nd = S->s->nd;
  size_t z;
  for (z = 0; z < n; z++) {
    double k[3], kr[3], f;
    point_k(nd, zs[z], g, k);
    f = compass(S, m, obj, k, vals[at(zs[z], obj)], nd->hk, kr);
    if (f < *fb) {
      *fb = f;
      memcpy(kb, kr, sizeof kr);
    }
  }
}

/* The pass over the grid and the refinements of its minima, on the wedge
 * and then on each of its images that the scene needs (images.c: a scene
 * with less symmetry than its lattice; none otherwise), so that the
 * wedge's search is done as without images and the images only add to
 * the records; each objective's lowest grid point over all of them (the
 * first of equals). */
static int scan(sphstab__search *S, double best[SPHSTAB__NOBJ][3], double fbest[SPHSTAB__NOBJ])
{
  const sphstab__ndplan *nd = S->s->nd;
  double *vals, g[SPHSTAB__MAX_IMAGES][9], fr[SPHSTAB__NOBJ], kr[SPHSTAB__NOBJ][3];
  memo *m;
  size_t mins[NOBJ][REFINE], nmin[NOBJ], low[NOBJ];
  int obj, st, i, ni;
  if ((st = sphstab__nd_zone(S->s)) != SPHSTAB_OK)
    return st;
  vals = (double *)malloc((nd->nzone > 0 ? nd->nzone : 1) * (size_t)NOBJ * sizeof *vals);
  if (vals == NULL)
    return SPHSTAB_ENOMEM;
  /* Without room for the memo the compass visits every point. */
  if ((m = (memo *)malloc(sizeof *m)) != NULL) {
    m->n = 0;
    memset(m->used, 0, sizeof m->used);
  }
  ni = sphstab__scene_images(S->s, g);
  for (obj = 0; obj < NOBJ; obj++) {
    memset(best[obj], 0, sizeof best[obj]);
    memset(kr[obj], 0, sizeof kr[obj]);
    fbest[obj] = fr[obj] = DBL_MAX;
  }
  for (i = 0; i < ni; i++) {
    const double *gi = i == 0 ? NULL : g[i]; /* the identity first */
    zone_pass(S, gi, vals);
    /* The memo's values at k are the mode's at k in every pass, but the
     * pass's values are those of the wedge's points only in its own. */
    if (m != NULL)
      m->vals = gi == NULL ? vals : NULL;
    grid_minima(nd, vals, mins, nmin, low);
    for (obj = 0; obj < NOBJ; obj++)
      refine_minima(S, m, vals, obj, gi, mins[obj], nmin[obj], &fr[obj], kr[obj]);
    for (obj = 0; obj < NOBJ && nd->nzone > 0; obj++)
      if (i == 0 || vals[at(low[obj], obj)] < fbest[obj]) {
        point_k(nd, low[obj], gi, best[obj]);
        fbest[obj] = vals[at(low[obj], obj)];
      }
  }
  /* The pair gap's lowest point is a refined one (a flutter band opens
   * between grid points where two eigenvalues collide). */
  if (fr[SPHSTAB__OBJ_PAIR] < fbest[SPHSTAB__OBJ_PAIR]) {
    fbest[SPHSTAB__OBJ_PAIR] = fr[SPHSTAB__OBJ_PAIR];
    memcpy(best[SPHSTAB__OBJ_PAIR], kr[SPHSTAB__OBJ_PAIR], sizeof kr[0]);
  }
  free(m);
  free(vals);
  return SPHSTAB_OK;
}

/* A band's refinement: the compass from k with half a grid step. */
static int refine(sphstab__search *S, int obj, const double *k)
{
  compass(S, NULL, obj, k, visit_at(S, k, obj), 0.5 * S->s->nd->hk, NULL);
  return SPHSTAB_OK;
}

static size_t points(const sphstab_scene *s, double k[][3])
{
  size_t i;
  for (i = 0; i < s->nd->nhalf; i++)
    memcpy(k[i], s->nd->half[i], sizeof k[i]);
  return s->nd->nhalf;
}

/* clang-format off */
const sphstab__source sphstab__table = {
    .name = "table", .sums = sphstab__table_sums, .mode = sphstab__table_mode_u,
    .mode_at = sphstab__table_mode_at, .scan = scan, .refine = refine, .long_wave = sphstab__table_long_wave,
    .points = points, .rate = NULL, .batch = NULL};
/* clang-format on */
