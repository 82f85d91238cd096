/* zone.c: the neighbour-table source's part of the one search: the zone grid (planned on first use), its pass, the compass refinements and the criterion's modes (the long-wave limit over directions: longwave.c). */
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
 * The zone grid (planned on the first search, sphstab__nd_zone): the
 * points of the Cartesian grid of spacing hk in
 * [0, Kmax_a] that lie in the lattice's irreducible wedge (lattice.h) and in
 * the Brillouin zone (k.G <= |G|^2 / 2 for the reciprocal vectors
 * G = sum c_i b_i, c_i in {-1, 0, 1}), k = 0 excepted.  hk = pi / (N0 (R + 1))
 * with R = kappa h / dx, the grid the 1D shells use when N0 = 32 (32
 * points per period of the fastest term), N0 = 24 in 2D and 12 in 3D; larger
 * when that would exceed SPHSTAB__ND_MAX_ZONE points.  Kmax_a is the zone's
 * extent along axis a, min |G|^2 / (2 G_a) over the G with G_a > 0 (the
 * extreme points of these zones lie on the axes).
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
#define ZONE_TOL 1e-12

/* The plan's cache of sums (internal.h): KC_SLOTS slots, filled up to
 * half.  Exact: the sums are a function of the bits of k (and of the
 * geometry, which the cache's plan is), so an entry gives what the
 * evaluation would; V counts only where it was formed (state 2). */
#define KC_SLOTS 8192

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

/* 1 if k is in the wedge and the zone (boundaries included). */
static int in_zone(const sphstab__lattice *L, const zone_planes_t *Z, const double *k)
{
  double kk = 0.0;
  int a, i;
  for (a = 0; a < L->dim; a++)
    kk += k[a] * k[a];
  for (i = 0; i < (int)L->nwedge; i++) {
    double dot = 0.0;
    for (a = 0; a < L->dim; a++)
      dot += L->wedge[i][a] * k[a];
    if (dot < 0.0 && dot < -ZONE_TOL * sqrt(kk)) /* (the square root only when dot < 0) */
      return 0;
  }
  for (i = 0; i < Z->ng; i++) {
    double dot = 0.0;
    for (a = 0; a < L->dim; a++)
      dot += k[a] * Z->G[i][a];
    if (dot > Z->lim[i])
      return 0;
  }
  return 1;
}

/* Zone points per thread at the least: a point's sums cost O(table), a
 * thread tens of microseconds to start. */
#define ZONE_PART 256

/* The sums of zone points [lo, hi), V only when the planning scene's
 * viscosity is on (zone_v adds it for the first viscous scene). */
static void zone_sums(void *ctx, size_t lo, size_t hi, int part)
{
  const sphstab_scene *s = (const sphstab_scene *)ctx;
  sphstab__ndplan *nd = s->nd;
  (void)part;
  sphstab__ksums_eval_points(s, (const double(*)[3])(nd->zk + lo), hi - lo, s->visc_on,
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
  size_t cells, c, nz, i0, i1, i2;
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
    nz = c = 0; /* (c in cell_k's order, each k as cell_k forms it) */
    for (i2 = 0; i2 < nd->box[2]; i2++)
      for (i1 = 0; i1 < nd->box[1]; i1++)
        for (i0 = 0; i0 < nd->box[0]; i0++, c++) {
          double k[3] = {(double)i0 * hk, (double)i1 * hk, (double)i2 * hk};
          nd->index[c] = c != 0 && in_zone(L, &Z, k) ? (long)nz++ : -1;
        }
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
   * same bits on any number of threads. */
  sphstab__parallel(sphstab__threads_resolve(s->threads), nz, ZONE_PART, zone_sums, (void *)s);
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
      nd->kc = (sphstab__kcentry *)calloc(KC_SLOTS, sizeof *nd->kc);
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

/* ------------------------------------------------------------------------ */
/* The search's pass over the grid and its refinements                      */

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

/* A hash of the bits of k's d components. */
static size_t k_hash(int d, const double *k)
{
  uint64_t h = 0x9e3779b97f4a7c15u, b;
  int a;
  for (a = 0; a < d; a++) {
    memcpy(&b, &k[a], sizeof b);
    h = (h ^ b) * 0xff51afd7ed558ccdu;
    h ^= h >> 32;
  }
  return (size_t)h;
}

/* The slot of k in nd's cache: its own if k is there, else the empty
 * one where it goes (none: KC_SLOTS).  Under kc_lock. */
static size_t kc_slot(const sphstab__ndplan *nd, const double *k)
{
  size_t i = k_hash(nd->d, k) & (KC_SLOTS - 1), n;
  for (n = 0; n < KC_SLOTS; n++, i = (i + 1) & (KC_SLOTS - 1))
    if (nd->kc[i].state == 0 || memcmp(nd->kc[i].k, k, (size_t)nd->d * sizeof *k) == 0)
      return i;
  return KC_SLOTS;
}

/* The sums at k the scene s needs (V only with the viscosity: the others
 * are the same bits either way, neighbours.c), from the plan's cache
 * when it has them, else evaluated and, while there is room, kept. */
static void cached_sums(const sphstab_scene *s, const double *k, sphstab__wsums *u)
{
  sphstab__ndplan *nd = s->nd;
  int want = s->visc_on ? 2 : 1;
  size_t i;
  if (nd->kc == NULL) {
    sphstab__table_sums(s, k, 0, u);
    return;
  }
  pthread_mutex_lock(&nd->kc_lock);
  i = kc_slot(nd, k);
  if (i < KC_SLOTS && nd->kc[i].state >= want) {
    u->table.k = nd->kc[i].u;
    u->table.x = nd->kc[i].x;
    pthread_mutex_unlock(&nd->kc_lock);
    return;
  }
  pthread_mutex_unlock(&nd->kc_lock);
  sphstab__table_sums(s, k, 0, u);
  pthread_mutex_lock(&nd->kc_lock);
  i = kc_slot(nd, k); /* another thread may have added entries */
  if (i < KC_SLOTS && (nd->kc[i].state != 0 || nd->kc_n < KC_SLOTS / 2) &&
      nd->kc[i].state < want) {
    if (nd->kc[i].state == 0)
      nd->kc_n++;
    memset(nd->kc[i].k, 0, sizeof nd->kc[i].k);
    memcpy(nd->kc[i].k, k, (size_t)nd->d * sizeof *k);
    nd->kc[i].u = u->table.k;
    nd->kc[i].x = u->table.x;
    nd->kc[i].state = want;
  }
  pthread_mutex_unlock(&nd->kc_lock);
}

/* The mode at k visited, its values into val, from the sums the scene's
 * scalars need (cached_sums), unlike the grid's, which keep V for the
 * other scenes of the geometry. */
static void visit_k(sphstab__search *S, const double *k, double val[SPHSTAB__NOBJ])
{
  sphstab__wsums u;
  sphstab__mode md;
  cached_sums(S->s, k, &u);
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
  size_t i = k_hash(d, k) & (MEMO_SLOTS - 1), n;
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

/* The REFINE lowest strict local minima of objective obj on the grid of
 * image g (NULL: the wedge), refined, the compass's evaluations through
 * the memo m; the lowest refined value into *fb and its k into kb where
 * it is below *fb. */
static void refine_minima(sphstab__search *S, memo *m, const double *vals, int obj,
                          const double *g, double *fb, double *kb)
{
  const sphstab__ndplan *nd = S->s->nd;
  size_t best[REFINE], nb = 0, z, j;
  for (z = 0; z < nd->nzone; z++) {
    if (!strict_min(nd, vals, z, obj))
      continue;
    /* Keep the REFINE lowest (insertion into a short sorted list). */
    if (nb < REFINE)
      best[nb++] = z;
    else if (vals[at(z, obj)] < vals[at(best[REFINE - 1], obj)])
      best[REFINE - 1] = z;
    else
      continue;
    for (j = nb - 1; j > 0 && vals[at(best[j], obj)] < vals[at(best[j - 1], obj)]; j--) {
      size_t t = best[j];
      best[j] = best[j - 1];
      best[j - 1] = t;
    }
  }
  for (z = 0; z < nb; z++) {
    double k[3], kr[3], f;
    point_k(nd, best[z], g, k);
    f = compass(S, m, obj, k, vals[at(best[z], obj)], nd->hk, kr);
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
  size_t z, zb;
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
    for (obj = 0; obj < NOBJ; obj++)
      refine_minima(S, m, vals, obj, gi, &fr[obj], kr[obj]);
    for (obj = 0; obj < NOBJ && nd->nzone > 0; obj++) {
      for (zb = 0, z = 1; z < nd->nzone; z++)
        if (vals[at(z, obj)] < vals[at(zb, obj)])
          zb = z;
      if (i == 0 || vals[at(zb, obj)] < fbest[obj]) {
        point_k(nd, zb, gi, best[obj]);
        fbest[obj] = vals[at(zb, obj)];
      }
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
