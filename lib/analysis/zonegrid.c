/* zonegrid.c: the neighbour table's zone grid (planned on a search's first use, for every scene of the geometry) and the plan's cache of the sums at the compass steps' off-grid wave vectors. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/phases.h"
#include "analysis/source.h"
#include "core/parallel.h"
#include "core/num.h"
#include "kernel/lattice.h"

/*
 * The zone grid (planned on the first search, sphstab__nd_zone): the
 * points of the Cartesian grid of spacing hk in
 * [0, Kmax_a] that lie in the lattice's irreducible wedge (lattice.h) and in
 * the Brillouin zone (k.G <= |G|^2 / 2 for the reciprocal vectors
 * G = sum c_i b_i, c_i in {-1, 0, 1}), k = 0 excepted.  hk = pi / (N0 (R + 1))
 * with R = kappa h / dx, the grid the 1D shells use when N0 = 32 (32
 * points per period of the fastest term), N0 = 24 in 2D and 12 in 3D; larger
 * when that would exceed SPHSTAB__ND_MAX_ZONE points.  Kmax_a is the zone's
 * extent along axis a, min |G|^2 / (2 G_a) over the G with G_a > 0 (the
 * extreme points of these zones lie on the axes).  The box's cells are
 * marked with the dimension a constant of each case (mark_d).
 */

#define ZONE_TOL 1e-12

/* The plan's cache of sums (internal.h): KC_SETS sets of KC_WAYS
 * entries; a new entry takes an empty way of its set, else the way the
 * plan's count of insertions names, so that the cache keeps recent steps
 * (a map's next strain row repeats many of its neighbour's).  Exact: the
 * sums are a function of the bits of k (and of the geometry, which the
 * cache's plan is), so an entry gives what the evaluation would; V
 * counts only where it was formed (state 2). */
#define KC_WAYS 4
#define KC_SETS 4096

/* The zone's N0 per dimension. */
static double grid_n0(int d) { return d == 1 ? 32.0 : d == 2 ? 24.0 : 12.0; }

/* The zone's bounding planes: the reciprocal vectors G = sum c_i b_i,
 * c_i in {-1, 0, 1}, not all 0 (at most 26), and the bound of k.G,
 * |G|^2 (1 + ZONE_TOL) / 2 (formed once, as in_zone formed it per point). */
typedef struct {
  double G[26][3], lim[26];
  int ng;
} zone_planes_t;

static void planes_init(const sphstab__ndplan *nd, zone_planes_t *Z)
{
  int c[3], d = nd->d, a, n = 0;
  for (c[0] = -1; c[0] <= 1; c[0]++)
    for (c[1] = d > 1 ? -1 : 0; c[1] <= (d > 1 ? 1 : 0); c[1]++)
      for (c[2] = d > 2 ? -1 : 0; c[2] <= (d > 2 ? 1 : 0); c[2]++) {
        double gg = 0.0;
        if (c[0] == 0 && c[1] == 0 && c[2] == 0)
          continue;
        for (a = 0; a < 3; a++)
          Z->G[n][a] = c[0] * nd->recip[0][a] + c[1] * nd->recip[1][a] + c[2] * nd->recip[2][a];
        for (a = 0; a < d; a++)
          gg += Z->G[n][a] * Z->G[n][a];
        Z->lim[n++] = 0.5 * gg * (1.0 + ZONE_TOL);
      }
  Z->ng = n;
}

/* 1 if k is in the wedge and the zone (boundaries included); d the
 * lattice's dimension. */
static SPHSTAB__INLINE int in_zone(const sphstab__lattice *L, const zone_planes_t *Z,
                                   const double *k, int d)
{
  double kk = 0.0;
  int a, i;
  for (a = 0; a < d; a++)
    kk += k[a] * k[a];
  for (i = 0; i < (int)L->nwedge; i++) {
    double dot = 0.0;
    for (a = 0; a < d; a++)
      dot += L->wedge[i][a] * k[a];
    if (dot < 0.0 && dot < -ZONE_TOL * sqrt(kk)) /* (the square root only when dot < 0) */
      return 0;
  }
  for (i = 0; i < Z->ng; i++) {
    double dot = 0.0;
    for (a = 0; a < d; a++)
      dot += k[a] * Z->G[i][a];
    if (dot > Z->lim[i])
      return 0;
  }
  return 1;
}

/* Narrow [*lo, *hi], the range of i0 on the row (k1, k2) of spacing hk,
 * by the plane n.k <= lim (side 1: a zone plane) or n.k >= 0 (side -1:
 * a wedge plane), where n's first component is not small against n: two
 * cells beyond the crossing, n.k passes the test's limit by 2 hk |n_0|
 * >= 2e-6 hk |n|, far beyond the rounding of the test's sum and the
 * bound's (some 1e-12 hk |n| at the grid's sizes) and the wedge test's
 * tolerance, so that no cell the test accepts is left out. */
static SPHSTAB__INLINE void narrow(const double *n, double lim, int side, double k1, double k2,
                                   double hk, int d, double *lo, double *hi)
{
  double len = fabs(n[0]) + (d > 1 ? fabs(n[1]) : 0.0) + (d > 2 ? fabs(n[2]) : 0.0), b;
  if (!(fabs(n[0]) >= 1e-6 * len))
    return;
  b = (lim - (d > 1 ? n[1] * k1 : 0.0) - (d > 2 ? n[2] * k2 : 0.0)) / (hk * n[0]);
  if ((n[0] > 0.0) == (side > 0))
    *hi = fmin(*hi, floor(b) + 2.0); /* the plane holds below b */
  else
    *lo = fmax(*lo, ceil(b) - 2.0);
}

/* The zone points of the box at spacing hk marked in index (their
 * numbers, in cell_k's order, each k as cell_k forms it; -1 outside),
 * and counted; d a constant (mark).  Each row takes in_zone only
 * between the bounds its planes give (narrow): the same points. */
static SPHSTAB__INLINE size_t mark_d(const sphstab__lattice *L, const zone_planes_t *Z,
                                     const size_t box[3], double hk, long *index, int d)
{
  size_t nz = 0, c = 0, i0, i1, i2;
  int i;
  for (i2 = 0; i2 < box[2]; i2++)
    for (i1 = 0; i1 < box[1]; i1++) {
      double k1 = (double)i1 * hk, k2 = (double)i2 * hk, lo = 0.0, hi = (double)box[0];
      for (i = 0; i < (int)L->nwedge; i++)
        narrow(L->wedge[i], 0.0, -1, k1, k2, hk, d, &lo, &hi);
      for (i = 0; i < Z->ng; i++)
        narrow(Z->G[i], Z->lim[i], 1, k1, k2, hk, d, &lo, &hi);
      for (i0 = 0; i0 < box[0]; i0++, c++) {
        double k[3] = {(double)i0 * hk, k1, k2};
        index[c] =
            (double)i0 >= lo && (double)i0 <= hi && c != 0 && in_zone(L, Z, k, d) ? (long)nz++ : -1;
      }
    }
  return nz;
}

static size_t mark(const sphstab__lattice *L, const zone_planes_t *Z, const size_t box[3],
                   double hk, long *index)
{
  SPHSTAB__RETURN_BY_DIM(L->dim, mark_d, L, Z, box, hk, index)
}

/* Zone points per thread at the least: a point's sums cost O(table), a
 * thread tens of microseconds to start. */
#define ZONE_PART 256

/* The planning scene and its grid's factor rows (phases.h). */
typedef struct {
  const sphstab_scene *s;
  const sphstab__phase_rows *rows;
} zone_ctx;

/* The sums of zone points [lo, hi), V only when the planning scene's
 * viscosity is on (zone_v adds it for the first viscous scene). */
static void zone_sums(void *ctx, size_t lo, size_t hi, int part)
{
  const zone_ctx *zc = (const zone_ctx *)ctx;
  const sphstab_scene *s = zc->s;
  sphstab__ndplan *nd = s->nd;
  (void)part;
  sphstab__ksums_eval_points(s, (const double(*)[3])(nd->zk + lo), hi - lo, s->visc_on, zc->rows,
                             nd->zsums + lo, s->remedy ? nd->zxsums + lo : NULL);
}

/* V of zone points [lo, hi) into their sums (the others' bits do not
 * change: only V is written, which no inviscid scene reads). */
static void zone_v(void *ctx, size_t lo, size_t hi, int part)
{
  const sphstab_scene *s = (const sphstab_scene *)ctx;
  sphstab__ndplan *nd = s->nd;
  size_t z;
  (void)part;
  for (z = lo; z < hi; z++) {
    sphstab__ksums u;
    sphstab__ksums_eval_v(s, nd->zk[z], 1, &u, NULL);
    memcpy(nd->zsums[z].V, u.V, sizeof u.V);
  }
}

/* The wave vector of box cell c at spacing hk. */
static void cell_k(const sphstab__ndplan *nd, size_t c, double hk, double k[3])
{
  int a;
  for (a = 0; a < 3; a++) {
    k[a] = (double)(c % nd->box[a]) * hk;
    c /= nd->box[a];
  }
}

/* The zone points next to zone point z along each axis (-a, +a, for the
 * d axes; -1: none, outside the box or the zone) into nb: the box
 * coordinates of z from its wave vector, rounded. */
static void zone_neighbours(const sphstab__ndplan *nd, size_t z, int32_t nb[6])
{
  size_t cell = 0, stride = 1, i[3];
  int a, sg;
  for (a = 0; a < 3; a++) {
    i[a] = (size_t)floor(nd->zk[z][a] / nd->hk + 0.5);
    cell += i[a] * stride;
    stride *= nd->box[a];
  }
  stride = 1;
  for (a = 0; a < 3; a++) {
    for (sg = -1; sg <= 1; sg += 2) {
      int32_t *o = &nb[2 * a + (sg > 0)];
      *o = -1;
      if (a >= nd->d || (sg < 0 && i[a] == 0) || (sg > 0 && i[a] + 1 >= nd->box[a]))
        continue;
      *o = (int32_t)nd->index[sg < 0 ? cell - stride : cell + stride];
    }
    stride *= nd->box[a];
  }
}

static int plan_zone(const sphstab_scene *s, const sphstab__lattice *L, double R)
{
  sphstab__ndplan *nd = s->nd;
  double kmax[3] = {0, 0, 0}, hk;
  zone_planes_t Z;
  int d = nd->d, a, i;
  size_t cells, c, nz;
  planes_init(nd, &Z);
  for (a = 0; a < d; a++) {
    kmax[a] = HUGE_VAL;
    for (i = 0; i < Z.ng; i++) {
      double gg = Z.G[i][0] * Z.G[i][0] + Z.G[i][1] * Z.G[i][1] + Z.G[i][2] * Z.G[i][2];
      if (Z.G[i][a] > ZONE_TOL)
        kmax[a] = fmin(kmax[a], 0.5 * gg / Z.G[i][a]);
    }
  }
  hk = SPHSTAB__PI / (grid_n0(d) * (R + 1.0));
  for (;;) {
    cells = 1;
    for (a = 0; a < 3; a++) {
      nd->box[a] = a < d ? (size_t)floor(kmax[a] / hk * (1.0 + ZONE_TOL)) + 1 : 1;
      cells *= nd->box[a];
    }
    /* Mark and count the zone points of this spacing. */
    free(nd->index);
    if ((nd->index = (long *)malloc(cells * sizeof *nd->index)) == NULL)
      return SPHSTAB_ENOMEM;
    nz = mark(L, &Z, nd->box, hk, nd->index);
    if (nz <= SPHSTAB__ND_MAX_ZONE)
      break;
    hk *= 1.01 * pow((double)nz / SPHSTAB__ND_MAX_ZONE, 1.0 / d);
  }
  nd->hk = hk;
  nd->nzone = nz;
  nd->zk = (double(*)[3])malloc((nz > 0 ? nz : 1) * sizeof *nd->zk);
  nd->zsums = (sphstab__ksums *)malloc((nz > 0 ? nz : 1) * sizeof *nd->zsums);
  if (s->remedy)
    nd->zxsums = (sphstab__kxsums *)malloc((nz > 0 ? nz : 1) * sizeof *nd->zxsums);
  if (nd->zk == NULL || nd->zsums == NULL || (s->remedy && nd->zxsums == NULL))
    return SPHSTAB_ENOMEM;
  for (c = 0; c < cells; c++)
    if (nd->index[c] >= 0)
      cell_k(nd, c, hk, nd->zk[nd->index[c]]);
  if ((nd->znb = (int32_t *)malloc((nz > 0 ? nz : 1) * 6 * sizeof *nd->znb)) == NULL)
    return SPHSTAB_ENOMEM;
  for (c = 0; c < nz; c++)
    zone_neighbours(nd, c, nd->znb + c * 6);
  /* The sums of each point: independent, each into its own slot, so the
   * same bits on any number of threads; the factors' sines and cosines
   * once per grid index and axis (without room for them, per point). */
  {
    sphstab__phase_rows rows;
    zone_ctx zc;
    zc.s = s;
    zc.rows = sphstab__phase_rows_plan(nd, hk, nd->box, &rows) == SPHSTAB_OK ? &rows : NULL;
    sphstab__parallel(sphstab__threads_resolve(s->threads), nz, ZONE_PART, zone_sums, &zc);
    sphstab__phase_rows_free(&rows);
  }
  return SPHSTAB_OK;
}

int sphstab__nd_zone(const sphstab_scene *s)
{
  /* The plan is logically const: the zone grid is a cache of it, built
   * once under the plan's lock, by whichever of the scenes that share the
   * plan searches first (its threads; the same bits on any number). */
  sphstab__ndplan *nd = s->nd;
  int st;
  pthread_mutex_lock(&nd->lock);
  if (!nd->zone_ready) {
    nd->zone_status = plan_zone(s, sphstab__lattice_get(s->p.lattice), nd->R);
    if (nd->zone_status == SPHSTAB_OK) {
      sphstab__plan_long_wave(nd);
      /* The cache of sums (without room, none: every step evaluates). */
      nd->kc = (sphstab__kcentry *)calloc(KC_SETS * KC_WAYS, sizeof *nd->kc);
      nd->kc_n = 0;
    }
    nd->zone_ready = 1;
    nd->zone_visc = s->visc_on;
    nd->zone_plans++;
  } else if (s->visc_on && !nd->zone_visc && nd->zone_status == SPHSTAB_OK) {
    sphstab__parallel(sphstab__threads_resolve(s->threads), nd->nzone, ZONE_PART, zone_v,
                      (void *)s);
    nd->zone_visc = 1;
  }
  st = nd->zone_status;
  pthread_mutex_unlock(&nd->lock);
  return st;
}

int sphstab__nd_zone_plans(const sphstab_scene *s)
{
  sphstab__ndplan *nd = s->nd;
  int n;
  if (nd == NULL)
    return 0;
  pthread_mutex_lock(&nd->lock);
  n = nd->zone_plans;
  pthread_mutex_unlock(&nd->lock);
  return n;
}

/* The entry of k in nd's cache: its own if k is there, else the one a
 * new entry takes (*found 0).  Under kc_lock. */
static sphstab__kcentry *kc_entry(const sphstab__ndplan *nd, const double *k, int *found)
{
  sphstab__kcentry *e = nd->kc + (sphstab__k_hash(nd->d, k) & (KC_SETS - 1)) * KC_WAYS,
                   *empty = NULL;
  int w;
  for (w = 0; w < KC_WAYS; w++) {
    if (e[w].state == 0)
      empty = empty != NULL ? empty : &e[w];
    else if (memcmp(e[w].k, k, (size_t)nd->d * sizeof *k) == 0) {
      *found = 1;
      return &e[w];
    }
  }
  *found = 0;
  return empty != NULL ? empty : &e[nd->kc_n % KC_WAYS];
}

void sphstab__zone_cached_sums(const sphstab_scene *s, const double *k, sphstab__wsums *u)
{
  sphstab__ndplan *nd = s->nd;
  sphstab__kcentry *e;
  int want = s->visc_on ? 2 : 1, found;
  if (nd->kc == NULL) {
    sphstab__table_sums(s, k, 0, u);
    return;
  }
  pthread_mutex_lock(&nd->kc_lock);
  e = kc_entry(nd, k, &found);
  if (found && e->state >= want) {
    u->table.k = e->u;
    u->table.x = e->x;
    pthread_mutex_unlock(&nd->kc_lock);
    return;
  }
  pthread_mutex_unlock(&nd->kc_lock);
  sphstab__table_sums(s, k, 0, u);
  pthread_mutex_lock(&nd->kc_lock);
  e = kc_entry(nd, k, &found); /* another thread may have changed the set */
  if (!found || e->state < want) {
    if (!found)
      nd->kc_n++;
    memset(e->k, 0, sizeof e->k);
    memcpy(e->k, k, (size_t)nd->d * sizeof *k);
    e->u = u->table.k;
    e->x = u->table.x;
    e->state = want;
  }
  pthread_mutex_unlock(&nd->kc_lock);
}
