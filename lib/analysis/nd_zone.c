/* nd_zone.c: the generic searches over the Brillouin zone (verdict, dt_max, fastest mode) and the criterion at the zone-boundary modes. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/nd.h"
#include "core/eig.h"
#include "core/num.h"
#include "core/parallel.h"

/*
 * As in 1D (search.c), the verdict, dt_max and the fastest mode come from
 * one search in which every evaluated mode updates all three records with
 * the same round-off rule:
 *
 *   up, mp: the largest (lambda_max(M) -+ tol) / phi(k) (phi > 0 off the
 *           reciprocal lattice, ~ k^2 as k -> 0): unstable iff up > 0,
 *           marginal iff up <= 0 <= mp;
 *   dtl:    the smallest dt limit;  rate: the largest rate, and its k.
 *
 * The modes: every point of the plan's zone grid (the irreducible wedge of
 * the point group inside the Brillouin zone; nd_plan.c gives its spacing),
 * the half-reciprocal points K of the criterion, and the refinements: for
 * each of four objectives ((lambda_max(M) - tol) / phi, the dt limit, the
 * rate and the Jury indicator) the REFINE best strict local extrema of the
 * grid are refined by a compass search (steps along each axis, halved when
 * none improves, down to STEP_MIN or MAX_EVAL evaluations); where the best
 * point of an indicator shows a band (s > 0, or a root below -1 at this
 * dt), the rate is refined there too.  The long-wave limit k -> 0, where M
 * and phi vanish together, enters the verdict through the limit of
 * M / phi along each direction n, M2(n) / (n^T P n) with the plan's
 * long-wave tensors, maximised over directions by a scan and the same
 * compass search in angle.
 *
 * Cost: a pass over the zone grid (its sums are planned; O(1) small dense
 * algebra per point, plus two dgeev of order 2d on the general path), and
 * at most 4 REFINE + 2 refinements of MAX_EVAL evaluations of O(table)
 * each.  The search allocates its scratch (four doubles per zone point).
 */

#define REFINE 8
#define MAX_EVAL 200
#define STEP_MIN 1e-10
#define NOBJ 4

/* Index of objective obj of zone point z in the scratch. */
static size_t at(size_t z, int obj) { return z * NOBJ + (size_t)obj; }

enum { OBJ_UP, OBJ_DTLIM, OBJ_RATE, OBJ_JURY };

typedef struct {
  const sphstab_scene *s;
  double up, mp, dtl, rate, rk[3];
  int st; /* first failure of an evaluation */
} records;

static double finite_or_max(double x)
{
  if (x > DBL_MAX)
    return DBL_MAX;
  if (x < -DBL_MAX)
    return -DBL_MAX;
  return x;
}

static double norm2(int d, const double *k)
{
  double s = 0.0;
  int a;
  for (a = 0; a < d; a++)
    s += k[a] * k[a];
  return s;
}

/* Every objective of the mode of sums u at k, and the records updated. */
static void visit(records *R, const sphstab__ksums *u, const sphstab__kxsums *x, const double *k,
                  double val[NOBJ])
{
  const sphstab_scene *s = R->s;
  sphstab__mode md;
  double lmax, up, mp, dtl = HUGE_VAL, rate = -HUGE_VAL;
  int d = s->nd->d, st;
  st = sphstab__mode_at(s, u, x, &md);
  if (st == SPHSTAB_OK)
    st = sphstab__mode_limit(s, &md, &dtl);
  if (st == SPHSTAB_OK)
    st = sphstab__mode_rate(s->it, &md, s->q.dt, &rate);
  if (st != SPHSTAB_OK) {
    if (R->st == SPHSTAB_OK)
      R->st = st;
    val[0] = val[1] = val[2] = val[3] = DBL_MAX;
    return;
  }
  lmax = sphstab__mode_lmax(s, &md);
  up = (lmax - md.tol) / u->phi;
  mp = (lmax + md.tol) / u->phi;
  R->up = fmax(R->up, up);
  R->mp = fmax(R->mp, mp);
  R->dtl = fmin(R->dtl, dtl);
  if (rate > R->rate || (rate == R->rate && norm2(d, k) > norm2(d, R->rk))) {
    R->rate = rate;
    memcpy(R->rk, k, (size_t)d * sizeof *k);
  }
  val[OBJ_UP] = -finite_or_max(up);
  val[OBJ_DTLIM] = finite_or_max(dtl);
  val[OBJ_RATE] = -finite_or_max(rate);
  val[OBJ_JURY] = finite_or_max(sphstab__mode_jury(s->it, &md, s->q.dt));
}

static double visit_at(records *R, const double *k, int obj)
{
  sphstab__ksums u;
  sphstab__kxsums x;
  double val[NOBJ];
  sphstab__ksums_eval(R->s, k, &u, &x);
  if (!(u.phi > 0.0))
    return DBL_MAX; /* a reciprocal-lattice point: the uniform state */
  visit(R, &u, &x, k, val);
  return val[obj];
}

/* Zone points per thread at the least (a visit costs a few microseconds,
 * a thread tens to start). */
#define VISIT_PART 64

typedef struct {
  records part[SPHSTAB__MAX_THREADS];
  double *vals;
} pass;

/* Visit zone points [lo, hi) into the records of their part. */
static void visit_range(void *ctx, size_t lo, size_t hi, int p)
{
  pass *P = (pass *)ctx;
  records *R = &P->part[p];
  const sphstab__ndplan *nd = R->s->nd;
  size_t z;
  for (z = lo; z < hi; z++)
    visit(R, &nd->zsums[z], nd->zxsums != NULL ? &nd->zxsums[z] : NULL, nd->zk[z],
          &P->vals[at(z, 0)]);
}

/* The pass over the zone grid, on the scene's threads: each part keeps its
 * own records, merged in part order with visit's rules (maxima, minimum,
 * the rate's tie to the larger |k| and then the earlier point, the first
 * failure), which gives the serial records bit for bit. */
static void zone_pass(records *R, double *vals)
{
  const sphstab__ndplan *nd = R->s->nd;
  int parts, p, d = nd->d;
  pass *P = (pass *)malloc(sizeof *P);
  if (P == NULL) { /* serial, in place */
    size_t z;
    for (z = 0; z < nd->nzone; z++)
      visit(R, &nd->zsums[z], nd->zxsums != NULL ? &nd->zxsums[z] : NULL, nd->zk[z],
            &vals[at(z, 0)]);
    return;
  }
  for (p = 0; p < SPHSTAB__MAX_THREADS; p++)
    P->part[p] = *R;
  P->vals = vals;
  parts = sphstab__parallel(sphstab__threads_resolve(R->s->threads), nd->nzone, VISIT_PART,
                            visit_range, P);
  for (p = 0; p < parts; p++) {
    const records *Q = &P->part[p];
    if (R->st == SPHSTAB_OK)
      R->st = Q->st;
    R->up = fmax(R->up, Q->up);
    R->mp = fmax(R->mp, Q->mp);
    R->dtl = fmin(R->dtl, Q->dtl);
    if (Q->rate > R->rate || (Q->rate == R->rate && norm2(d, Q->rk) > norm2(d, R->rk))) {
      R->rate = Q->rate;
      memcpy(R->rk, Q->rk, (size_t)d * sizeof *R->rk);
    }
  }
  free(P);
}

/* Compass search on objective obj from k (value f), first step h. */
static void refine(records *R, int obj, const double *k0, double f, double h)
{
  double k[3] = {0, 0, 0};
  int d = R->s->nd->d, n = 0, a;
  memcpy(k, k0, (size_t)d * sizeof *k);
  while (h >= STEP_MIN && n < MAX_EVAL) {
    int moved = 0;
    for (a = 0; a < d && !moved && n < MAX_EVAL; a++) {
      int sg;
      for (sg = -1; sg <= 1 && !moved; sg += 2) {
        double kt[3], ft;
        memcpy(kt, k, sizeof kt);
        kt[a] += sg * h;
        ft = visit_at(R, kt, obj);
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
}

/* The REFINE lowest strict local minima of objective obj on the grid. */
static void refine_minima(records *R, const double *vals, int obj)
{
  const sphstab__ndplan *nd = R->s->nd;
  size_t best[REFINE], nb = 0, z;
  int d = nd->d;
  for (z = 0; z < nd->nzone; z++) {
    double v = vals[at(z, obj)];
    size_t cell = 0, stride = 1, i[3];
    int a, is_min = v < DBL_MAX;
    /* The box coordinates of z. */
    for (a = 0; a < 3; a++) {
      i[a] = (size_t)floor(nd->zk[z][a] / nd->hk + 0.5);
      cell += i[a] * stride;
      stride *= nd->box[a];
    }
    stride = 1;
    for (a = 0; a < d && is_min; a++) {
      int sg;
      for (sg = -1; sg <= 1 && is_min; sg += 2) {
        long nz;
        if ((sg < 0 && i[a] == 0) || (sg > 0 && i[a] + 1 >= nd->box[a]))
          continue;
        nz = nd->index[sg < 0 ? cell - stride : cell + stride];
        if (nz >= 0 && !(v < vals[at((size_t)nz, obj)]))
          is_min = 0;
      }
      stride *= nd->box[a];
    }
    if (!is_min)
      continue;
    /* Keep the REFINE lowest (insertion into a short sorted list). */
    if (nb < REFINE) {
      best[nb++] = z;
    } else if (v < vals[at(best[REFINE - 1], obj)]) {
      best[REFINE - 1] = z;
    } else {
      continue;
    }
    {
      size_t j = nb - 1;
      while (j > 0 && vals[at(best[j], obj)] < vals[at(best[j - 1], obj)]) {
        size_t t = best[j];
        best[j] = best[j - 1];
        best[j - 1] = t;
        j--;
      }
    }
  }
  for (z = 0; z < nb; z++)
    refine(R, obj, nd->zk[best[z]], vals[at(best[z], obj)], nd->hk);
}

/* The long-wave limit of (lambda_max(M) -+ tol) / phi along direction n. */
static void long_wave_at(const sphstab_scene *s, const double *n, double *up, double *mp)
{
  const sphstab__ndplan *nd = s->nd;
  double T[9], t[3], delta[3], M[9], w[3], Q[9], kabs = 0.0, tabs = 0.0, phi = 0.0, dscale, tol;
  double TA[9] = {0}, tA[3] = {0}, kabsA = 0.0, tabsA = 0.0;
  int d = nd->d, a, b, c, e;
  size_t j;
  for (a = 0; a < d; a++) {
    t[a] = 0.0;
    for (c = 0; c < d; c++)
      t[a] += nd->B[a][c] * n[c];
    for (b = 0; b < d; b++) {
      double sum = 0.0;
      for (c = 0; c < d; c++)
        for (e = 0; e < d; e++)
          sum += nd->A[sphstab__pk(a, b)][c][e] * n[c] * n[e];
      T[a * d + b] = sum;
    }
    for (c = 0; c < d; c++) {
      kabs += nd->KA[a][c] * n[a] * n[c];
      phi += nd->P[a][c] * n[a] * n[c];
    }
  }
  for (j = 0; j < nd->nnb; j++) {
    double ne = 0.0;
    for (a = 0; a < d; a++)
      ne += n[a] * nd->nb[j].e[a];
    tabs += 2.0 * fabs(ne) * nd->nb[j].gabs;
    if (nd->nba != NULL)
      tabsA += 2.0 * fabs(ne) * nd->nba[j].gabs;
  }
  if (nd->nba != NULL) {
    /* The artificial stress's long-wave T_AS and t_AS (chi -> 1). */
    for (a = 0; a < d; a++) {
      tA[a] = 0.0;
      for (c = 0; c < d; c++)
        tA[a] += nd->BA[a][c] * n[c];
      for (b = 0; b < d; b++) {
        double sum = 0.0;
        for (c = 0; c < d; c++)
          for (e = 0; e < d; e++)
            sum += nd->AA[sphstab__pk(a, b)][c][e] * n[c] * n[e];
        TA[a * d + b] = sum;
      }
      for (c = 0; c < d; c++)
        kabsA += nd->KAA[a][c] * n[a] * n[c];
    }
  }
  if (s->p.density == SPHSTAB_DENSITY_NEIGHBOUR) {
    delta[0] = -(s->rho * s->rho / s->q.mass) * n[0];
    dscale = (s->rho * s->rho / s->q.mass) * fabs(n[0]);
  } else {
    for (a = 0; a < d; a++)
      delta[a] = s->q.mass * t[a];
    dscale = s->q.mass * tabs;
  }
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++)
      M[a * d + b] = 0.5 * (s->aT * T[a * d + b] + s->aT * T[b * d + a]) +
                     0.5 * s->aq * (t[a] * delta[b] + t[b] * delta[a]);
  tol = sphstab__zero_tol(nd->nnb) * (fabs(s->aT) * kabs + fabs(s->aq) * tabs * dscale);
  if (nd->nba != NULL) {
    /* On every lattice t_AS and t are both along the lattice's isotropic
     * long-wave response, so the symmetrised M is M. */
    for (a = 0; a < d; a++)
      for (b = 0; b < d; b++)
        M[a * d + b] += 0.5 * (s->aTA * TA[a * d + b] + s->aTA * TA[b * d + a]) +
                        0.5 * s->aqA * (tA[a] * delta[b] + tA[b] * delta[a]);
    tol += sphstab__zero_tol(nd->nnb) * (fabs(s->aTA) * kabsA + fabs(s->aqA) * tabsA * dscale);
  }
  sphstab__symeig(d, M, w, Q);
  *up = (w[d - 1] - tol) / phi;
  *mp = (w[d - 1] + tol) / phi;
}

/* Direction of angles (a0[, a1]) in the upper half space. */
static void direction(int d, const double *ang, double *n)
{
  if (d == 1) {
    n[0] = 1.0;
  } else if (d == 2) {
    n[0] = cos(ang[0]);
    n[1] = sin(ang[0]);
  } else {
    n[0] = sin(ang[0]) * cos(ang[1]);
    n[1] = sin(ang[0]) * sin(ang[1]);
    n[2] = cos(ang[0]);
  }
}

/* The records' up and mp with the long-wave limit over all directions
 * (n and -n give the same limit, so half the sphere). */
static void long_wave_limit(records *R)
{
  const sphstab_scene *s = R->s;
  int d = s->nd->d, i, j, ni = d == 1 ? 1 : 64, nj = d == 3 ? 64 : 1;
  double best[2] = {0, 0}, bu = -HUGE_VAL, n[3], up, mp;
  for (i = 0; i < ni; i++)
    for (j = 0; j < nj; j++) {
      double ang[2];
      ang[0] = d == 2 ? SPHSTAB__PI * i / ni : SPHSTAB__PI * (i + 0.5) / ni;
      ang[1] = 2.0 * SPHSTAB__PI * j / nj;
      direction(d, ang, n);
      long_wave_at(s, n, &up, &mp);
      R->mp = fmax(R->mp, mp);
      if (up > bu) {
        bu = up;
        best[0] = ang[0];
        best[1] = ang[1];
      }
    }
  R->up = fmax(R->up, bu);
  if (d > 1) {
    /* Compass search in angle on up. */
    double h = SPHSTAB__PI / ni;
    int nev = 0;
    while (h >= STEP_MIN && nev < MAX_EVAL) {
      int moved = 0, a, sg;
      for (a = 0; a < d - 1 && !moved; a++)
        for (sg = -1; sg <= 1 && !moved; sg += 2) {
          double ang[2] = {best[0], best[1]};
          ang[a] += sg * h;
          direction(d, ang, n);
          long_wave_at(s, n, &up, &mp);
          nev++;
          R->mp = fmax(R->mp, mp);
          if (up > bu) {
            bu = up;
            best[0] = ang[0];
            best[1] = ang[1];
            moved = 1;
          }
        }
      if (!moved)
        h *= 0.5;
    }
    R->up = fmax(R->up, bu);
  }
}

int sphstab__zone_search(const sphstab_scene *s, sphstab__zone_result *res)
{
  const sphstab__ndplan *nd = s->nd;
  records R;
  double *vals;
  size_t z;
  int obj, d = nd->d, i;
  if ((i = sphstab__nd_zone(s)) != SPHSTAB_OK)
    return i;
  memset(&R, 0, sizeof R);
  R.s = s;
  R.up = R.mp = -HUGE_VAL;
  R.dtl = HUGE_VAL;
  R.rate = -HUGE_VAL;
  vals = (double *)malloc((nd->nzone > 0 ? nd->nzone : 1) * (size_t)NOBJ * sizeof *vals);
  if (vals == NULL)
    return SPHSTAB_ENOMEM;
  zone_pass(&R, vals);
  for (i = 0; i < (int)nd->nhalf; i++)
    visit_at(&R, nd->half[i], OBJ_UP);
  for (obj = 0; obj < NOBJ; obj++)
    refine_minima(&R, vals, obj);
  /* Bands: refine the rate at the most unstable point of each indicator. */
  for (obj = 0; obj < NOBJ; obj += 3) { /* OBJ_UP and OBJ_JURY */
    size_t zb = 0;
    for (z = 1; z < nd->nzone; z++)
      if (vals[at(z, obj)] < vals[at(zb, obj)])
        zb = z;
    if (nd->nzone > 0 && vals[at(zb, obj)] < 0.0)
      refine(&R, OBJ_RATE, nd->zk[zb], visit_at(&R, nd->zk[zb], OBJ_RATE), 0.5 * nd->hk);
  }
  free(vals);
  long_wave_limit(&R);
  if (R.st != SPHSTAB_OK)
    return R.st;
  res->verdict = R.up > 0.0 ? SPHSTAB_UNSTABLE : R.mp >= 0.0 ? SPHSTAB_MARGINAL : SPHSTAB_STABLE;
  res->dt_max = res->verdict == SPHSTAB_UNSTABLE ? 0.0 : R.dtl;
  memset(res->theta, 0, sizeof res->theta);
  if (R.rate < 0.0) {
    res->rate = 0.0; /* every mode decays: the neutral long-wave limit */
  } else {
    res->rate = R.rate;
    memcpy(res->theta, R.rk, (size_t)d * sizeof *R.rk);
  }
  if (!sphstab__finite(res->rate))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}

int sphstab__nd_criterion(const sphstab_scene *s, double *value, double *bound)
{
  const sphstab__ndplan *nd = s->nd;
  double best = -HUGE_VAL, bbest = 0.0, f = 0.25 * s->cT * s->T;
  size_t i;
  int d = nd->d, a, b;
  for (i = 0; i < nd->nhalf; i++) {
    sphstab__ksums u;
    sphstab__kxsums x;
    double T[9], w[3], Q[9], v;
    sphstab__ksums_eval(s, nd->half[i], &u, &x);
    if (s->remedy) {
      /* With the artificial stress, f T(K) + fA T_AS(K), fA = R0 rho^2 / 2
       * ((rho^2 / 4 m) times aTA), times chi(K): the sign of the mode's
       * kernel eigenvalue.  Eigenvalues of the sum, scaled after. */
      double fA = 0.5 * s->R0 * s->rho * s->rho, chi = 1.0 - s->axn * x.xs;
      for (a = 0; a < d; a++)
        for (b = 0; b < d; b++)
          T[a * d + b] = chi * (f * u.T[sphstab__pk(a, b)] + fA * x.TA[sphstab__pk(a, b)]);
      sphstab__symeig(d, T, w, Q);
      v = w[d - 1];
      if (v > best) {
        best = v;
        bbest = (fabs(chi) + s->axn * x.xs) *
                (fabs(f) * (sphstab__zero_tol(nd->nnb) * u.kabs + 8.0 * u.kerr) +
                 fabs(fA) * (sphstab__zero_tol(nd->nnb) * x.kabsA + 8.0 * x.kerrA));
      }
      continue;
    }
    for (a = 0; a < d; a++)
      for (b = 0; b < d; b++)
        T[a * d + b] = u.T[sphstab__pk(a, b)];
    sphstab__symeig(d, T, w, Q);
    v = f >= 0.0 ? f * w[d - 1] : f * w[0];
    if (v > best) {
      best = v;
      /* The round-off rule of the mode's eigenvalues (nd_linear.c), for the
       * kernel term alone: f T(K) is (rho^2 / 4 m) times m F0 T. */
      bbest = fabs(f) * (sphstab__zero_tol(nd->nnb) * u.kabs + 8.0 * u.kerr);
    }
  }
  *value = best;
  if (bound)
    *bound = bbest;
  return SPHSTAB_OK;
}

double sphstab__mode_lmax(const sphstab_scene *s, const sphstab__mode *md)
{
  double best;
  int i, d = md->d;
  if (!md->general)
    return md->lam[d - 1];
  best = -HUGE_VAL;
  for (i = 0; i < d; i++) {
    if (md->lim[i] == 0.0) {
      best = fmax(best, md->lam[i]);
    } else if (!s->visc_on) {
      best = fmax(best, fabs(md->lim[i]));
    } else {
      double g;
      if (sphstab__mode_semi(md, &g) != SPHSTAB_OK)
        return HUGE_VAL;
      best = fmax(best, g > 0.0 ? g * g : md->lam[i]);
    }
  }
  return best;
}

int sphstab__mode_limit(const sphstab_scene *s, const sphstab__mode *md, double *dt)
{
  int i;
  for (i = 0; i < md->d; i++)
    if (md->m[i] > 0.0) {
      *dt = 0.0; /* a growing mode for every dt */
      return SPHSTAB_OK;
    }
  if (md->general && sphstab__mode_lmax(s, md) > md->tol) {
    *dt = 0.0; /* an eigenvalue pair off the real axis that grows (flutter) */
    return SPHSTAB_OK;
  }
  return sphstab__mode_dtlimit(s->it, md, s->q.dt, dt);
}

int sphstab__mode_verdict(const sphstab_scene *s, const double *theta, sphstab_verdict *v,
                          double *dt)
{
  sphstab__mode md;
  double lim;
  int st, a, d = s->nd->d;
  (void)d;
  for (a = 0; a < d; a++)
    if (!sphstab__finite(theta[a]))
      return SPHSTAB_EDOM;
  double lmax;
  if ((st = sphstab__mode_theta(s, theta, &md)) != SPHSTAB_OK ||
      (st = sphstab__mode_limit(s, &md, &lim)) != SPHSTAB_OK)
    return st;
  lmax = sphstab__mode_lmax(s, &md);
  if (lmax > md.tol)
    *v = SPHSTAB_UNSTABLE;
  else
    *v = lmax >= -md.tol ? SPHSTAB_MARGINAL : SPHSTAB_STABLE;
  *dt = lim;
  return SPHSTAB_OK;
}
