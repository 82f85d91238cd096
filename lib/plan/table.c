/* table.c: the neighbour table's plan: the lattice neighbours within the support, the long-wave tensors and the criterion's modes. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/num.h"
#include "kernel/kernel.h"
#include "kernel/lattice.h"
#include "plan/table.h"

/*
 * Neighbours: every lattice vector x = sum n_i a_i != 0 with |x| <= kappa h
 * (one of each pair +-x: the first nonzero n_i positive), found in the box
 * |n_i| <= |b_i| kappa h / (2 pi) + 1 (n_i = b_i.x / 2 pi).  |x|^2 / dx^2 is
 * the exact rational n^T gram n / gden of the lattice table, so that
 * neighbours at the same distance get the same distance, bit for bit, and
 * the same side of the support edge: the edge rule of the 1D shells (within
 * SPHSTAB__EDGE_TOL of kappa h counts as on it, with half the inner limits)
 * cannot break the lattice's symmetry.  The table is sorted by decreasing
 * distance (ties by n), so that sums over it add the smallest terms first,
 * and in 1D it is the shell list j = n..1.
 */

#define FLOOR_SAMPLES 256

typedef struct {
  long n[3];
  long q; /* n^T gram n */
} lattice_point;

/* Decreasing q, then increasing n: a total order, so the table does not
 * depend on the sort's implementation. */
static int by_distance(const void *a, const void *b)
{
  const lattice_point *x = (const lattice_point *)a, *y = (const lattice_point *)b;
  int i;
  if (x->q != y->q)
    return x->q > y->q ? -1 : 1;
  for (i = 0; i < 3; i++)
    if (x->n[i] != y->n[i])
      return x->n[i] < y->n[i] ? -1 : 1;
  return 0;
}

static long quad(const sphstab__lattice *L, const long *n)
{
  long q = 0;
  int i, j;
  for (i = 0; i < L->dim; i++)
    for (j = 0; j < L->dim; j++)
      q += n[i] * L->gram[i][j] * n[j];
  return q;
}

/* 1 if n is the representative of the pair +-n (first nonzero entry > 0). */
static int first_positive(const long *n, int d)
{
  int i;
  for (i = 0; i < d; i++)
    if (n[i] != 0)
      return n[i] > 0;
  return 0;
}

/* The half-table points with |x| / dx <= R (or on the edge), into pts
 * (when not NULL, room for cap); returns their number, or -1 if more than
 * cap.  With exact = 1, only those with q == qexact. */
static long enumerate(const sphstab__lattice *L, double R, lattice_point *pts, long cap, int exact,
                      long qexact)
{
  double b[3][3];
  long cmax[3] = {0, 0, 0}, n[3], count = 0;
  int d = L->dim, a;
  sphstab__lattice_reciprocal(L, b);
  for (a = 0; a < d; a++) {
    double bn = sqrt(b[a][0] * b[a][0] + b[a][1] * b[a][1] + b[a][2] * b[a][2]);
    cmax[a] = (long)(bn * R * (1.0 + SPHSTAB__EDGE_TOL) / (2.0 * SPHSTAB__PI)) + 1;
  }
  for (n[0] = -cmax[0]; n[0] <= cmax[0]; n[0]++)
    for (n[1] = -cmax[1]; n[1] <= cmax[1]; n[1]++)
      for (n[2] = -cmax[2]; n[2] <= cmax[2]; n[2]++) {
        long q;
        double ra;
        if (!first_positive(n, 3))
          continue;
        q = quad(L, n);
        if (exact) {
          if (q != qexact)
            continue;
        } else {
          ra = sqrt((double)q / (double)L->gden);
          if (!(ra <= R || fabs(ra - R) <= SPHSTAB__EDGE_TOL * R))
            continue;
        }
        if (pts != NULL) {
          if (count >= cap)
            return -1;
          memcpy(pts[count].n, n, sizeof n);
          pts[count].q = q;
        }
        count++;
      }
  return count;
}

/* f, f', f'' of the d-dimensional kernel function at q for a neighbour,
 * half the inner limits on the edge (as sphstab__shell_f in 1D). */
static void neighbour_f(const sphstab_kernel *k, int d, double q, int edge, double f[3])
{
  if (edge && !k->user) {
    int i;
    k->fn[d - 1](k, k->kappa, f);
    for (i = 0; i < 3; i++)
      f[i] *= 0.5;
  } else {
    sphstab__kernel_f(k, d, q, f);
  }
}

/* The coordinates m of the lattice vector sum_i n_i a_i on the lattice's
 * Cartesian grid (x_a = m_a step_a): each a_i's are integers. */
static void cartesian(const sphstab__lattice *L, const long *n, int *m)
{
  int a, i;
  for (a = 0; a < 3; a++) {
    long c = 0;
    for (i = 0; i < L->dim && a < L->dim; i++)
      c += n[i] * lround(L->prim[i][a] / L->step[a]);
    m[a] = (int)c;
  }
}

/* Fill table entry nb for the lattice point pt. */
static void entry(const sphstab__lattice *L, const sphstab_kernel *k, const sphstab_params *q,
                  double cd, double floor1, double floor2, const lattice_point *pt, sphstab__nb *nb)
{
  int d = L->dim, a, b;
  double R = k->kappa * (q->h / q->dx), ra = sqrt((double)pt->q / (double)L->gden), f[3], xh[3];
  int edge = fabs(ra - R) <= SPHSTAB__EDGE_TOL * R;
  double r = ra * q->dx, w1r, den;
  memset(nb, 0, sizeof *nb);
  for (a = 0; a < d; a++) {
    int i;
    for (i = 0; i < d; i++)
      nb->e[a] += (double)pt->n[i] * L->prim[i][a];
  }
  cartesian(L, pt->n, nb->n);
  for (a = 0; a < d; a++)
    nb->na[a] = fabs((double)nb->n[a]);
  nb->r = r;
  neighbour_f(k, d, edge ? k->kappa : r / q->h, edge, f);
  nb->w = cd * f[0];
  nb->w1 = cd / q->h * f[1];
  nb->w2 = cd / (q->h * q->h) * f[2];
  w1r = nb->w1 / r;
  den = r * r + q->epsilon * q->h * q->h;
  for (a = 0; a < d; a++) {
    xh[a] = nb->e[a] / ra;
    nb->G[a] = nb->w1 * xh[a];
  }
  for (a = 0; a < d; a++)
    for (b = a; b < d; b++) {
      double xx = xh[a] * xh[b], ex = nb->e[a] * q->dx * (nb->e[b] * q->dx);
      nb->H[sphstab__pk(a, b)] = nb->w2 * xx + w1r * ((a == b ? 1.0 : 0.0) - xx);
      nb->V[sphstab__pk(a, b)] = w1r * ex / den;
    }
  /* In 1D the transverse part (I - xh xh^T) is 0 and takes no scale. */
  nb->habs = fabs(nb->w2) + floor2 + (d > 1 ? (fabs(nb->w1) + floor1) / r : 0.0);
  nb->gabs = fabs(nb->w1) + floor1;
  for (a = 0; a < d; a++)
    nb->hn[a] = nb->na[a] * nb->habs;
}

/* The AS entry of table entry nb (whose W, W', W'' are half the inner
 * limits on the support edge): f = W / W(dp), W_AS' = f^n W',
 * W_AS'' = f^n W'' + n f^{n-1} W'^2 / W(dp) from the full values, halved
 * again on the edge (as scene.c's 1D shells); none where W = 0. */
static void as_entry(const sphstab__nb *nb, int d, double ra, int edge, double wdp, double an,
                     double floor1, double floor2, sphstab__nbas *e)
{
  double half = edge ? 0.5 : 1.0, w = nb->w / half, w1 = nb->w1 / half, w2 = nb->w2 / half;
  double fr = w / wdp, fn = 0.0, fn1 = 0.0, wa, wb, wbr, xh[3];
  int a, b;
  memset(e, 0, sizeof *e);
  if (fr > 0.0) {
    fn1 = pow(fr, an - 1.0);
    fn = fn1 * fr;
  }
  wa = half * (fn * w2 + an * fn1 * (w1 * w1) / wdp);
  wb = half * (fn * w1);
  wbr = wb / nb->r;
  for (a = 0; a < d; a++) {
    xh[a] = nb->e[a] / ra; /* as entry() forms it */
    e->G[a] = wb * xh[a];
  }
  for (a = 0; a < d; a++)
    for (b = a; b < d; b++) {
      double xx = xh[a] * xh[b];
      e->H[sphstab__pk(a, b)] = wa * xx + wbr * ((a == b ? 1.0 : 0.0) - xx);
    }
  e->habs = half * (fn * (fabs(w2) + floor2) + an * fn1 * (w1 * w1) / wdp) +
            (d > 1 ? half * fn * (fabs(w1) + floor1) / nb->r : 0.0);
  e->gabs = half * fn * (fabs(w1) + floor1);
}

/* One table entry's part of the long-wave tensors (A, B and KA of
 * core/internal.h)
 * from its offset e and its G, H and round-off scale. */
static void long_wave_entry(int d, const double *e, const double *G, const double *H, double habs,
                            double A[6][3][3], double B[3][3], double K[3][3])
{
  int p, c, f;
  for (c = 0; c < d; c++) {
    for (f = 0; f < d; f++) {
      double ee = e[c] * e[f];
      for (p = 0; p < 6; p++)
        A[p][c][f] += ee * H[p];
      K[c][f] += ee * habs;
    }
    for (p = 0; p < d; p++)
      B[p][c] += 2.0 * G[p] * e[c];
  }
}

/* The long-wave tensors of the table, and of its AS entries (AA, BA, KAA)
 * when it has them. */
static void long_wave(sphstab__ndplan *nd)
{
  size_t j;
  int d = nd->d, c, e;
  memset(nd->A, 0, sizeof nd->A);
  memset(nd->B, 0, sizeof nd->B);
  memset(nd->KA, 0, sizeof nd->KA);
  memset(nd->P, 0, sizeof nd->P);
  memset(nd->AA, 0, sizeof nd->AA);
  memset(nd->BA, 0, sizeof nd->BA);
  memset(nd->KAA, 0, sizeof nd->KAA);
  for (j = 0; j < nd->nnb; j++) {
    const sphstab__nb *nb = &nd->nb[j];
    long_wave_entry(d, nb->e, nb->G, nb->H, nb->habs, nd->A, nd->B, nd->KA);
    if (nd->nba != NULL)
      long_wave_entry(d, nb->e, nd->nba[j].G, nd->nba[j].H, nd->nba[j].habs, nd->AA, nd->BA,
                      nd->KAA);
  }
  for (j = 0; j < nd->nfirst; j++)
    for (c = 0; c < d; c++)
      for (e = 0; e < d; e++)
        nd->P[c][e] += nd->first[j][c] * nd->first[j][e] / (2.0 * (double)nd->nfirst);
}

/* The factors (oa, ob) of the lattice vector n in the factor table of
 * nd (analysis/phases.h): in 1D axis 0's and the unit, in 2D axis 0's
 * and axis 1's, in 3D the pair product of axes 0 and 1 and axis 2's; as
 * indices of their sines in the table's doubles (twice the row). */
static void factor_of(const sphstab__ndplan *nd, const int *n, int *oa, int *ob)
{
  int i0 = nd->nmax[0] + n[0], i1 = nd->nmax[1] + n[1];
  if (!nd->factored) {
    *oa = *ob = 0;
  } else if (nd->d == 1) {
    *oa = 2 * (nd->zbase[0] + i0);
    *ob = 2 * nd->zunit;
  } else if (nd->d == 2) {
    *oa = 2 * (nd->zbase[0] + i0);
    *ob = 2 * (nd->zbase[1] + i1);
  } else {
    *oa = 2 * (nd->zpair + i0 * (2 * nd->nmax[1] + 1) + i1);
    *ob = 2 * (nd->zbase[2] + nd->nmax[2] + n[2]);
  }
}

/* The factor table of the phases: nmax_m over the entries and the first
 * shell, the runs' offsets, every entry's factors, and the sums
 * sum_j |n_jm| gabs_j. */
static void plan_factors(sphstab__ndplan *nd, const sphstab__lattice *L)
{
  size_t j;
  int d = nd->d, m, a;
  int exact = 1;
  memset(nd->prim, 0, sizeof nd->prim);
  memset(nd->nmax, 0, sizeof nd->nmax);
  memset(nd->ngabs, 0, sizeof nd->ngabs);
  memset(nd->ngabsA, 0, sizeof nd->ngabsA);
  for (m = 0; m < d; m++) {
    nd->prim[m][m] = L->step[m];
    nd->nmax[m] = 1;
  }
  /* Every offset on the grid: n_a step_a = x_a to the rounding of x_a, a
   * sum of d products n_i a_ia (entry()), within 1e-12 (a wrong grid
   * coordinate is a step off). */
  for (j = 0; j < nd->nnb; j++)
    for (a = 0; a < d; a++)
      if (!(fabs((double)nd->nb[j].n[a] * L->step[a] - nd->nb[j].e[a]) <=
            1e-12 * (fabs(nd->nb[j].e[a]) + 1.0)))
        exact = 0;
  for (j = 0; j < nd->nnb; j++)
    for (m = 0; m < d; m++) {
      int n = nd->nb[j].n[m];
      if (n > nd->nmax[m] || -n > nd->nmax[m])
        nd->nmax[m] = n > 0 ? n : -n;
      nd->ngabs[m] += nd->nb[j].na[m] * nd->nb[j].gabs;
      if (nd->nba != NULL)
        nd->ngabsA[m] += nd->nb[j].na[m] * nd->nba[j].gabs;
    }
  for (j = 0; j < nd->nfirst; j++)
    for (m = 0; m < d; m++) {
      int n = nd->firstn[j][m];
      if (n > nd->nmax[m] || -n > nd->nmax[m])
        nd->nmax[m] = n > 0 ? n : -n;
    }
  nd->zlen = 0;
  for (m = 0; m < d; m++) {
    nd->zbase[m] = (int)nd->zlen;
    nd->zlen += 2 * (size_t)nd->nmax[m] + 1;
  }
  nd->zunit = (int)nd->zlen;
  nd->zlen++;
  nd->zpair = (int)nd->zlen;
  if (d == 3)
    nd->zlen += (2 * (size_t)nd->nmax[0] + 1) * (2 * (size_t)nd->nmax[1] + 1);
  nd->factored = exact && nd->zlen <= SPHSTAB__ND_MAX_Z;
  for (j = 0; j < nd->nnb; j++)
    factor_of(nd, nd->nb[j].n, &nd->nb[j].oa, &nd->nb[j].ob);
  for (j = 0; j < nd->nfirst; j++)
    factor_of(nd, nd->firstn[j], &nd->firsto[j][0], &nd->firsto[j][1]);
}

int sphstab__nd_plan(sphstab_scene *s, const sphstab_params *q)
{
  const sphstab__lattice *L = sphstab__lattice_get(q->lattice);
  const sphstab_kernel *k = s->k;
  sphstab__ndplan *nd;
  lattice_point *pts = NULL, first[6];
  double R = k->kappa * (q->h / q->dx), cd = k->norm[L->dim - 1], f[3], sumw = 0.0;
  long count, i;
  int d = L->dim, a, st = SPHSTAB_OK;
  size_t j;

  nd = (sphstab__ndplan *)calloc(1, sizeof *nd);
  if (nd == NULL)
    return SPHSTAB_ENOMEM;
  if (pthread_mutex_init(&nd->lock, NULL) != 0) {
    free(nd);
    return SPHSTAB_ENOMEM;
  }
  if (pthread_mutex_init(&nd->ref_lock, NULL) != 0) {
    pthread_mutex_destroy(&nd->lock);
    free(nd);
    return SPHSTAB_ENOMEM;
  }
  if (pthread_mutex_init(&nd->kc_lock, NULL) != 0) {
    pthread_mutex_destroy(&nd->ref_lock);
    pthread_mutex_destroy(&nd->lock);
    free(nd);
    return SPHSTAB_ENOMEM;
  }
  nd->refs = 1;
  s->nd = nd;
  nd->d = d;
  nd->R = R;
  for (a = 0; a < d; a++)
    cd /= q->h;
  /* The kernel's largest |W'| and |W''| on the support: the round-off
   * floors of a value that should be 0 (scene.c). */
  for (j = 0; j < FLOOR_SAMPLES; j++) {
    sphstab__kernel_f(k, d, k->kappa * ((double)j / FLOOR_SAMPLES), f);
    nd->floor1 = fmax(nd->floor1, fabs(f[1]));
    nd->floor2 = fmax(nd->floor2, fabs(f[2]));
  }
  nd->floor1 *= cd / q->h;
  nd->floor2 *= cd / (q->h * q->h);
  sphstab__kernel_f(k, d, 0.0, f);
  nd->w0 = cd * f[0];

  count = enumerate(L, R, NULL, 0, 0, 0);
  if (count > SPHSTAB__ND_MAX_NB)
    return SPHSTAB_EDOM;
  pts = (lattice_point *)malloc((size_t)(count > 0 ? count : 1) * sizeof *pts);
  nd->nb = (sphstab__nb *)malloc((size_t)(count > 0 ? count : 1) * sizeof *nd->nb);
  if (pts == NULL || nd->nb == NULL) {
    free(pts);
    return SPHSTAB_ENOMEM;
  }
  enumerate(L, R, pts, count, 0, 0);
  qsort(pts, (size_t)count, sizeof *pts, by_distance);
  nd->nnb = (size_t)count;
  for (i = 0; i < count; i++) {
    entry(L, k, q, cd, nd->floor1, nd->floor2, &pts[i], &nd->nb[i]);
    sumw += nd->nb[i].w;
  }
  if (s->as_on) {
    /* W(dp) of the d-dimensional kernel (params.c has checked it is > 0). */
    double wdp;
    sphstab__kernel_f(k, d, (q->as_dp > 0.0 ? q->as_dp : q->dx) / q->h, f);
    wdp = cd * f[0];
    nd->nba = (sphstab__nbas *)malloc((size_t)(count > 0 ? count : 1) * sizeof *nd->nba);
    if (nd->nba == NULL) {
      free(pts);
      return SPHSTAB_ENOMEM;
    }
    for (i = 0; i < count; i++) {
      double ra = sqrt((double)pts[i].q / (double)L->gden);
      int edge = fabs(ra - R) <= SPHSTAB__EDGE_TOL * R && !k->user;
      as_entry(&nd->nb[i], d, ra, edge, wdp, q->as_n, nd->floor1, nd->floor2, &nd->nba[i]);
    }
  }
  free(pts);
  nd->wsum = nd->w0 + 2.0 * sumw;
  /* The first shell of the lattice (|x| = dx), for the normalisation phi. */
  nd->nfirst = (size_t)enumerate(L, 1.0, first, 6, 1, L->gden);
  for (j = 0; j < nd->nfirst; j++) {
    for (a = 0; a < 3; a++) {
      int ii;
      nd->first[j][a] = 0.0;
      for (ii = 0; ii < d; ii++)
        nd->first[j][a] += (double)first[j].n[ii] * L->prim[ii][a];
    }
    cartesian(L, first[j].n, nd->firstn[j]);
  }
  plan_factors(nd, L);
  sphstab__lattice_reciprocal(L, nd->recip);
  /* K = (1/2) sum u_i b_i, u in {0, 1}^d, u != 0. */
  nd->nhalf = 0;
  for (i = 1; i < (1L << d); i++) {
    for (a = 0; a < 3; a++) {
      int ii;
      nd->half[nd->nhalf][a] = 0.0;
      for (ii = 0; ii < d; ii++)
        if (i & (1L << ii))
          nd->half[nd->nhalf][a] += 0.5 * nd->recip[ii][a];
    }
    nd->nhalf++;
  }
  long_wave(nd);
  if (d > 1) {
    s->wsum = nd->wsum;
    s->w0 = nd->w0;
  }
  return st;
}

sphstab__ndplan *sphstab__nd_ref(sphstab__ndplan *nd)
{
  pthread_mutex_lock(&nd->ref_lock);
  nd->refs++;
  pthread_mutex_unlock(&nd->ref_lock);
  return nd;
}

void sphstab__nd_free(sphstab__ndplan *nd)
{
  int last;
  if (nd == NULL)
    return;
  pthread_mutex_lock(&nd->ref_lock);
  last = --nd->refs == 0;
  pthread_mutex_unlock(&nd->ref_lock);
  if (!last)
    return;
  pthread_mutex_destroy(&nd->kc_lock);
  pthread_mutex_destroy(&nd->ref_lock);
  pthread_mutex_destroy(&nd->lock);
  free(nd->nb);
  free(nd->index);
  free(nd->zk);
  free(nd->znb);
  free(nd->zsums);
  free(nd->zxsums);
  free(nd->lw);
  free(nd->kc);
  free(nd->nba);
  free(nd);
}
