/* longwave.c: the neighbour-table source's long-wave limit k -> 0 over directions: each direction's limit of M / phi from the plan's long-wave tensors, a scan of directions and a compass search in angle. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/source.h"
#include "core/eig.h"
#include "core/num.h"

/*
 * Where M and phi vanish together (k -> 0) the verdict takes the limit of
 * M / phi along each direction n, M2(n) / (n^T P n) with the plan's
 * long-wave tensors (zonegrid.c plans the scan's directions with its grid),
 * maximised over directions by a scan and the same compass search in
 * angle as zone.c's refinements.
 */

/* The long-wave T(n) = A n n, t(n) = B n and the scale n^T K n of one set
 * of the plan's tensors (the kernel's, or the artificial stress's). */
static void contract(int d, const double A[6][3][3], const double B[3][3], const double K[3][3],
                     const double *n, double *T, double *t, double *kabs)
{
  int a, b, c, e;
  *kabs = 0.0;
  for (a = 0; a < d; a++) {
    t[a] = 0.0;
    for (c = 0; c < d; c++)
      t[a] += B[a][c] * n[c];
    for (b = 0; b < d; b++) {
      double sum = 0.0;
      for (c = 0; c < d; c++)
        for (e = 0; e < d; e++)
          sum += A[sphstab__pk(a, b)][c][e] * n[c] * n[e];
      T[a * d + b] = sum;
    }
    for (c = 0; c < d; c++)
      *kabs += K[a][c] * n[a] * n[c];
  }
}

/* The elastic solid's long-wave limit: its mode (solid.c) from the
 * long-wave sums per theta^2 (T, t, TA, tA full d x d and d; their scales;
 * sx: the chain's sin(theta) per theta), without viscosity, as the
 * fluid's below. */
static void solid_long_wave(const sphstab_scene *s, const double *T, const double *t, double kabs,
                            double tabs, const double *TA, const double *tA, double kabsA,
                            double tabsA, double sx, double phi, double *up, double *mp)
{
  sphstab__ksums u;
  sphstab__kxsums x;
  sphstab__mode md;
  int d = s->nd->d, a, b;
  double lmax;
  memset(&u, 0, sizeof u);
  memset(&x, 0, sizeof x);
  for (a = 0; a < d; a++) {
    u.t[a] = t[a];
    x.tA[a] = tA[a];
    for (b = a; b < d; b++) {
      u.T[sphstab__pk(a, b)] = 0.5 * (T[a * d + b] + T[b * d + a]);
      x.TA[sphstab__pk(a, b)] = 0.5 * (TA[a * d + b] + TA[b * d + a]);
    }
  }
  u.kabs = kabs;
  u.tabs = tabs;
  u.phi = phi;
  u.sx = sx;
  x.kabsA = kabsA;
  x.tabsA = tabsA;
  if (sphstab__solid_mode(s, &u, &x, &md) != SPHSTAB_OK) {
    *up = *mp = HUGE_VAL; /* not representable: the search's records say so */
    return;
  }
  lmax = sphstab__mode_lmax(s, &md);
  *up = (lmax - md.tol) / phi;
  *mp = (lmax + md.tol) / phi;
}

/* What the long-wave limit along direction n takes from the geometry
 * alone, into g. */
static void long_wave_geometry(const sphstab__ndplan *nd, const double *n, sphstab__lwdir *g)
{
  int d = nd->d, a, c;
  size_t j;
  memset(g, 0, sizeof *g);
  memcpy(g->n, n, (size_t)d * sizeof *n);
  contract(d, nd->A, nd->B, nd->KA, n, g->T, g->t, &g->kabs);
  for (a = 0; a < d; a++)
    for (c = 0; c < d; c++)
      g->phi += nd->P[a][c] * n[a] * n[c];
  for (j = 0; j < nd->nnb; j++) {
    double ne = 0.0;
    for (a = 0; a < d; a++)
      ne += n[a] * nd->nb[j].e[a];
    g->tabs += 2.0 * fabs(ne) * nd->nb[j].gabs;
    if (nd->nba != NULL)
      g->tabsA += 2.0 * fabs(ne) * nd->nba[j].gabs;
  }
  if (nd->nba != NULL) /* the artificial stress's long-wave T_AS and t_AS (chi -> 1) */
    contract(d, nd->AA, nd->BA, nd->KAA, n, g->TA, g->tA, &g->kabsA);
}

/* The long-wave limit of (lambda_max(M) -+ tol) / phi along the direction
 * of g (its geometry planned). */
static void long_wave_of(const sphstab_scene *s, const sphstab__lwdir *g, double *up, double *mp)
{
  const sphstab__ndplan *nd = s->nd;
  const double *T = g->T, *t = g->t, *TA = g->TA, *tA = g->tA, *n = g->n;
  double delta[3], M[9], w[3], kabs = g->kabs, tabs = g->tabs, phi = g->phi, dscale, tol;
  double kabsA = g->kabsA, tabsA = g->tabsA;
  int d = nd->d, a, b;
  if (s->solid) {
    solid_long_wave(s, T, t, kabs, tabs, TA, tA, kabsA, tabsA, n[0], phi, up, mp);
    return;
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
  sphstab__symeig(d, M, w, NULL); /* the eigenvalues alone: the same bits */
  *up = (w[d - 1] - tol) / phi;
  *mp = (w[d - 1] + tol) / phi;
}

/* The long-wave limit of (lambda_max(M) -+ tol) / phi along direction n. */
static void long_wave_at(const sphstab_scene *s, const double *n, double *up, double *mp)
{
  sphstab__lwdir g;
  long_wave_geometry(s->nd, n, &g);
  long_wave_of(s, &g, up, mp);
}

/* The long-wave scan's grid of directions: ni polar angles by nj
 * azimuths (1 by 1 in 1D, 64 by 1 in 2D, 64 by 64 in 3D), and the angles
 * of its point (i, j). */
static int scan_ni(int d) { return d == 1 ? 1 : 64; }
static int scan_nj(int d) { return d == 3 ? 64 : 1; }
static void scan_angles(int d, int i, int j, double ang[2])
{
  int ni = scan_ni(d), nj = scan_nj(d);
  ang[0] = d == 2 ? SPHSTAB__PI * i / ni : SPHSTAB__PI * (i + 0.5) / ni;
  ang[1] = 2.0 * SPHSTAB__PI * j / nj;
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

/* The geometry of the long-wave scan's directions into nd->lw (left NULL
 * without room: the scan then forms each direction's on its own, the
 * same bits).  Planned with the zone grid, under its lock. */
void sphstab__plan_long_wave(sphstab__ndplan *nd)
{
  int d = nd->d, i, j, ni = scan_ni(d), nj = scan_nj(d);
  nd->lw = (sphstab__lwdir *)malloc((size_t)(ni * nj) * sizeof *nd->lw);
  if (nd->lw == NULL)
    return;
  nd->nlw = (size_t)(ni * nj);
  for (i = 0; i < ni; i++)
    for (j = 0; j < nj; j++) {
      double ang[2], n[3];
      scan_angles(d, i, j, ang);
      direction(d, ang, n);
      long_wave_geometry(nd, n, &nd->lw[i * nj + j]);
    }
}

/* The records' up and mp with the limit (up, mp) at the direction of
 * angles ang; 1 if it raised the best up bu (then best holds ang). */
static int direction_record(sphstab__search *S, const double *ang, double up, double mp,
                            double *bu, double best[2])
{
  S->mp = fmax(S->mp, mp);
  if (!(up > *bu))
    return 0;
  *bu = up;
  best[0] = ang[0];
  best[1] = ang[1];
  return 1;
}

/* The records' up and mp at the direction of angles ang; 1 if it raised
 * the best up bu (then best holds ang). */
static int direction_at(sphstab__search *S, const double *ang, double *bu, double best[2])
{
  double n[3], up, mp;
  direction(S->s->nd->d, ang, n);
  long_wave_at(S->s, n, &up, &mp);
  return direction_record(S, ang, up, mp, bu, best);
}

/* The records' up and mp with the long-wave limit over all directions
 * (n and -n give the same limit, so half the sphere): a scan, then a
 * compass search in angle on up; the most unstable direction where the
 * limit is unstable (source.h). */
int sphstab__table_long_wave(sphstab__search *S, double nbest[3], double *t0)
{
  const sphstab__ndplan *nd = S->s->nd;
  int d = nd->d, i, j, ni = scan_ni(d), nj = scan_nj(d), nev = 0;
  double best[2] = {0, 0}, bu = -HUGE_VAL, h = SPHSTAB__PI / ni;
  for (i = 0; i < ni; i++)
    for (j = 0; j < nj; j++) {
      double ang[2], up, mp;
      scan_angles(d, i, j, ang);
      if (nd->lw != NULL) { /* the geometry planned with the zone grid */
        long_wave_of(S->s, &nd->lw[i * nj + j], &up, &mp);
        direction_record(S, ang, up, mp, &bu, best);
      } else {
        direction_at(S, ang, &bu, best);
      }
    }
  S->up = fmax(S->up, bu);
  while (d > 1 && h >= SPHSTAB__COMPASS_STEP_MIN && nev < SPHSTAB__COMPASS_MAX_EVAL) {
    int moved = 0, a, sg;
    for (a = 0; a < d - 1 && !moved; a++)
      for (sg = -1; sg <= 1 && !moved; sg += 2) {
        double ang[2] = {best[0], best[1]};
        ang[a] += sg * h;
        nev++;
        moved = direction_at(S, ang, &bu, best);
      }
    if (!moved)
      h *= 0.5;
  }
  S->up = fmax(S->up, bu);
  nbest[0] = nbest[1] = nbest[2] = 0.0;
  direction(d, best, nbest);
  *t0 = S->s->nd->hk;
  return bu > 0.0;
}

