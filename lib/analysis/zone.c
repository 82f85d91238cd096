/* zone.c: the zone grid of the generic searches: the points of the irreducible wedge inside the Brillouin zone and their lattice sums, planned on first use. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/nd.h"
#include "core/parallel.h"
#include "kernel/lattice.h"

/*
 * The zone grid (planned on the first search, sphstab__nd_zone): the
 * points of the Cartesian grid of spacing hk in
 * [0, Kmax_a] that lie in the lattice's irreducible wedge (lattice.h) and in
 * the Brillouin zone (k.G <= |G|^2 / 2 for the reciprocal vectors
 * G = sum c_i b_i, c_i in {-1, 0, 1}), k = 0 excepted.  hk = pi / (N0 (R + 1))
 * with R = kappa h / dx, the grid the 1D fast path uses when N0 = 32 (32
 * points per period of the fastest term), N0 = 24 in 2D and 12 in 3D; larger
 * when that would exceed SPHSTAB__ND_MAX_ZONE points.  Kmax_a is the zone's
 * extent along axis a, min |G|^2 / (2 G_a) over the G with G_a > 0 (the
 * extreme points of these zones lie on the axes).
 */

#define ZONE_TOL 1e-12

/* The zone's N0 per dimension. */
static double grid_n0(int d) { return d == 1 ? 32.0 : d == 2 ? 24.0 : 12.0; }

/* The reciprocal vectors sum c_i b_i, c_i in {-1, 0, 1}, not all 0, into G
 * (room for 26); their number. */
static int zone_planes(const sphstab__ndplan *nd, double G[26][3])
{
  int c[3], n = 0, d = nd->d, a;
  for (c[0] = -1; c[0] <= 1; c[0]++)
    for (c[1] = d > 1 ? -1 : 0; c[1] <= (d > 1 ? 1 : 0); c[1]++)
      for (c[2] = d > 2 ? -1 : 0; c[2] <= (d > 2 ? 1 : 0); c[2]++) {
        if (c[0] == 0 && c[1] == 0 && c[2] == 0)
          continue;
        for (a = 0; a < 3; a++)
          G[n][a] = c[0] * nd->recip[0][a] + c[1] * nd->recip[1][a] + c[2] * nd->recip[2][a];
        n++;
      }
  return n;
}

/* 1 if k is in the wedge and the zone (boundaries included). */
static int in_zone(const sphstab__lattice *L, double G[26][3], int ng, const double *k)
{
  double kk = 0.0;
  int a, i;
  for (a = 0; a < L->dim; a++)
    kk += k[a] * k[a];
  for (i = 0; i < (int)L->nwedge; i++) {
    double dot = 0.0;
    for (a = 0; a < L->dim; a++)
      dot += L->wedge[i][a] * k[a];
    if (dot < -ZONE_TOL * sqrt(kk))
      return 0;
  }
  for (i = 0; i < ng; i++) {
    double dot = 0.0, gg = 0.0;
    for (a = 0; a < L->dim; a++) {
      dot += k[a] * G[i][a];
      gg += G[i][a] * G[i][a];
    }
    if (dot > 0.5 * gg * (1.0 + ZONE_TOL))
      return 0;
  }
  return 1;
}

/* The zone grid and its sums (s->nd->recip must be set). */
/* Zone points per thread at the least: a point's sums cost O(table), a
 * thread tens of microseconds to start. */
#define ZONE_PART 256

/* The sums of zone points [lo, hi). */
static void zone_sums(void *ctx, size_t lo, size_t hi, int part)
{
  const sphstab_scene *s = (const sphstab_scene *)ctx;
  sphstab__ndplan *nd = s->nd;
  size_t z;
  (void)part;
  for (z = lo; z < hi; z++)
    sphstab__ksums_eval(s, nd->zk[z], &nd->zsums[z], s->remedy ? &nd->zxsums[z] : NULL);
}

static int plan_zone(const sphstab_scene *s, const sphstab__lattice *L, double R)
{
  sphstab__ndplan *nd = s->nd;
  double G[26][3], kmax[3] = {0, 0, 0}, hk;
  int ng = zone_planes(nd, G), d = nd->d, a, i;
  size_t cells, c, nz;
  for (a = 0; a < d; a++) {
    kmax[a] = HUGE_VAL;
    for (i = 0; i < ng; i++) {
      double gg = G[i][0] * G[i][0] + G[i][1] * G[i][1] + G[i][2] * G[i][2];
      if (G[i][a] > ZONE_TOL)
        kmax[a] = fmin(kmax[a], 0.5 * gg / G[i][a]);
    }
  }
  hk = SPHSTAB__PI / (grid_n0(d) * (R + 1.0));
  for (;;) {
    cells = 1;
    for (a = 0; a < 3; a++) {
      nd->box[a] = a < d ? (size_t)floor(kmax[a] / hk * (1.0 + ZONE_TOL)) + 1 : 1;
      cells *= nd->box[a];
    }
    /* Count the zone points of this spacing. */
    nz = 0;
    for (c = 0; c < cells; c++) {
      double k[3];
      size_t rest = c;
      for (a = 0; a < 3; a++) {
        k[a] = (double)(rest % nd->box[a]) * hk;
        rest /= nd->box[a];
      }
      if (c != 0 && in_zone(L, G, ng, k))
        nz++;
    }
    if (nz <= SPHSTAB__ND_MAX_ZONE)
      break;
    hk *= 1.01 * pow((double)nz / SPHSTAB__ND_MAX_ZONE, 1.0 / d);
  }
  nd->hk = hk;
  nd->nzone = nz;
  nd->index = (long *)malloc(cells * sizeof *nd->index);
  nd->zk = (double(*)[3])malloc((nz > 0 ? nz : 1) * sizeof *nd->zk);
  nd->zsums = (sphstab__ksums *)malloc((nz > 0 ? nz : 1) * sizeof *nd->zsums);
  if (s->remedy)
    nd->zxsums = (sphstab__kxsums *)malloc((nz > 0 ? nz : 1) * sizeof *nd->zxsums);
  if (nd->index == NULL || nd->zk == NULL || nd->zsums == NULL ||
      (s->remedy && nd->zxsums == NULL))
    return SPHSTAB_ENOMEM;
  nz = 0;
  for (c = 0; c < cells; c++) {
    double k[3];
    size_t rest = c;
    for (a = 0; a < 3; a++) {
      k[a] = (double)(rest % nd->box[a]) * hk;
      rest /= nd->box[a];
    }
    if (c != 0 && in_zone(L, G, ng, k)) {
      nd->index[c] = (long)nz;
      memcpy(nd->zk[nz], k, sizeof k);
      nz++;
    } else {
      nd->index[c] = -1;
    }
  }
  /* The sums of each point: independent, each into its own slot, so the
   * same bits on any number of threads. */
  sphstab__parallel(sphstab__threads_resolve(s->threads), nz, ZONE_PART, zone_sums, (void *)s);
  return SPHSTAB_OK;
}

int sphstab__nd_zone(const sphstab_scene *s)
{
  /* The plan is logically const: the zone grid is a cache of it, built
   * once under the plan's lock. */
  sphstab__ndplan *nd = s->nd;
  int st;
  pthread_mutex_lock(&nd->lock);
  if (!nd->zone_ready) {
    nd->zone_status = plan_zone(s, sphstab__lattice_get(s->p.lattice), nd->R);
    nd->zone_ready = 1;
  }
  st = nd->zone_status;
  pthread_mutex_unlock(&nd->lock);
  return st;
}
