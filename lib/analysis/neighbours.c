/* neighbours.c: the neighbour-table source (every dimension): the lattice sums t(k), T(k), V(k) and the fluid's mode S = M and R (an elastic solid's: solid.c); decompose.c finishes both. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/phases.h"
#include "analysis/source.h"
#include "core/cpu.h"
#include "core/eig.h"
#include "core/num.h"

/* No fused multiply-adds (as shells_batch.c): the points in lanes must
 * equal the one-point sums bit for bit, and clang's default contraction
 * could fuse one and not the other where the target has FMA. */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

/*
 * docs/theory.md, the 2D/3D section: with G_j = W'_j x_j / r_j,
 * H_j = W''_j xh xh^T + (W'_j / r_j)(I - xh xh^T) and
 * V_j = (W'_j / r_j) x_j x_j^T / (r_j^2 + epsilon h^2),
 *
 *   t(k) = sum_j sin(k.x_j) G_j,  T(k) = sum_j (1 - cos k.x_j) H_j,
 *   V(k) = sum_j (cos k.x_j - 1) V_j,
 *   M = m F0 T + m q t delta^T,  R = (m nu / rho^2) V,  nu = alpha rho c h,
 *
 * delta the density response (drho = i delta.u): m t for summation and
 * continuity, -(rho^2 / m) sin(theta) for the chain's neighbour volume.
 * Each sum runs over the half table and doubles (every term is even in
 * x_j).  Method: the phases 2 (1 - cos k.x_j) and 2 sin k.x_j of the
 * entries come from phases.c, in blocks, from O(R d) sines and cosines a
 * mode (the products of the factors e^{i n k.a_m / 2}, in half-angle
 * form, so that nothing cancels as k -> 0); the sums add them in the
 * table's order (smallest terms first), with only the d (d + 1) / 2
 * entries of T and V that the dimension has, and V only where the
 * viscosity is on (or a caller keeps the sums for other scalars).
 * Accuracy: a few eps of the sums of magnitudes, and the phases' error,
 * bounded by phases.h: u E_SN P_j on 2 sin k.x_j and u E_VP P_j
 * |2 sin k.x_j| on 2 (1 - cos k.x_j), P_j the entry's rounding scale (it
 * dominates the error of a sine that should vanish), which terr and kerr
 * carry for the round-off rule (the bound of an eigenvalue of M is
 * sphstab__zero_tol(n) (|aT| kabs + |aq| tabs |delta|-scale) plus 8 times
 * the phases' error, the 1D rule with the table in place of the shells).
 */

/* Entries per block of the unfactored path (a long chain): their phases
 * sit in arrays on the stack between the two passes. */
#define BLOCK 64

/* The running sums of the fluid's terms (K: kerr's per axis, without A_m
 * and the constant). */
typedef struct {
  double t[3], T[6], V[6], kabs, tabs, K[3];
} acc;

/* Add entry nb at its phases v = 2 (1 - cos k.x_j), w = 2 sin k.x_j to a
 * (d and visc constant where inlined).  Written out per dimension, so
 * that the compiler pairs the components into vector operations (the
 * same operations, in the same order, on each). */
static SPHSTAB__INLINE void add_entry(const sphstab__nb *nb, double v, double w, int d, int visc,
                                      acc *a)
{
  const double *H = nb->H, *V = nb->V, *G = nb->G, *hn = nb->hn;
  double aw = fabs(w);
  if (d == 3) {
    a->t[0] += w * G[0];
    a->t[1] += w * G[1];
    a->t[2] += w * G[2];
    a->T[0] += v * H[0];
    a->T[1] += v * H[1];
    a->T[2] += v * H[2];
    a->T[3] += v * H[3];
    a->T[4] += v * H[4];
    a->T[5] += v * H[5];
    if (visc) {
      a->V[0] -= v * V[0];
      a->V[1] -= v * V[1];
      a->V[2] -= v * V[2];
      a->V[3] -= v * V[3];
      a->V[4] -= v * V[4];
      a->V[5] -= v * V[5];
    }
    a->K[0] += aw * hn[0];
    a->K[1] += aw * hn[1];
    a->K[2] += aw * hn[2];
  } else if (d == 2) {
    a->t[0] += w * G[0];
    a->t[1] += w * G[1];
    a->T[0] += v * H[0];
    a->T[1] += v * H[1];
    a->T[3] += v * H[3];
    if (visc) {
      a->V[0] -= v * V[0];
      a->V[1] -= v * V[1];
      a->V[3] -= v * V[3];
    }
    a->K[0] += aw * hn[0];
    a->K[1] += aw * hn[1];
  } else {
    a->t[0] += w * G[0];
    a->T[0] += v * H[0];
    if (visc)
      a->V[0] -= v * V[0];
    a->K[0] += aw * hn[0];
  }
  a->kabs += v * nb->habs;
  a->tabs += aw * nb->gabs;
}

/* The remedy sums of entry j at its phases (v, w) into x (kerrA without
 * the constant). */
static SPHSTAB__INLINE void remedy_entry(const sphstab__ndplan *nd, const sphstab__factors *f,
                                         size_t j, double v, double w, sphstab__kxsums *x)
{
  int a, p;
  if (nd->nba != NULL) {
    const sphstab__nbas *na = &nd->nba[j];
    double P = 0.0;
    for (a = 0; a < nd->d; a++) {
      x->tA[a] += w * na->G[a];
      P += nd->nb[j].na[a] * f->A[a];
    }
    for (p = 0; p < 6; p++)
      x->TA[p] += v * na->H[p];
    x->kabsA += v * na->habs;
    x->tabsA += fabs(w) * na->gabs;
    x->kerrA += P * fabs(w) * na->habs;
  }
  x->xs += v * nd->nb[j].w;
}

/* The sums and their errors from the running sums a (phases.h's bound:
 * kerr = u E_VP sum_j P_j |sn_j| habs_j and terr = u E_SN sum_j P_j gabs_j,
 * P_j = sum_m |n_jm| A_m, from the per-axis sums, terr's from the plan). */
static void finish(const sphstab__ndplan *nd, const double *A, const acc *a, sphstab__ksums *out,
                   sphstab__kxsums *x)
{
  double u = 0.5 * DBL_EPSILON;
  int d = nd->d, m;
  memcpy(out->t, a->t, sizeof a->t);
  memcpy(out->T, a->T, sizeof a->T);
  memcpy(out->V, a->V, sizeof a->V);
  out->kabs = a->kabs;
  out->tabs = a->tabs;
  out->kerr = out->terr = 0.0;
  for (m = 0; m < d; m++) {
    out->kerr += u * SPHSTAB__PHASE_EVP(d) * A[m] * a->K[m];
    out->terr += u * SPHSTAB__PHASE_ESN(d) * A[m] * nd->ngabs[m];
  }
  if (x != NULL) {
    x->kerrA *= u * SPHSTAB__PHASE_EVP(d);
    for (m = 0; m < d; m++)
      x->terrA += u * SPHSTAB__PHASE_ESN(d) * A[m] * nd->ngabsA[m];
  }
}

/* The sums of the whole table at the factors f (factored: each entry's
 * phases from its two factors, phases.h) into a and x (d, visc and
 * remedy constant where inlined). */
static SPHSTAB__INLINE void sum_factored(const sphstab__ndplan *nd, const sphstab__factors *f,
                                         int d, int visc, int remedy, acc *a, sphstab__kxsums *x)
{
  const sphstab__nb *nb = nd->nb;
  acc l = *a; /* a local: its sums stay in registers */
  size_t j;
  for (j = 0; j < nd->nnb; j++) {
    double v, w;
    sphstab__phase_of(f, nb[j].oa, nb[j].ob, &v, &w);
    add_entry(&nb[j], v, w, d, visc, &l);
    if (remedy)
      remedy_entry(nd, f, j, v, w, x);
  }
  *a = l;
}

/* The same for a table that is not factored (each entry's phases on its
 * own, phases.c), in blocks. */
static void sum_unfactored(const sphstab__ndplan *nd, const sphstab__factors *f, int visc, acc *a,
                           sphstab__kxsums *x)
{
  double vers[BLOCK], sn[BLOCK];
  size_t lo, j;
  for (lo = 0; lo < nd->nnb; lo += BLOCK) {
    size_t n = nd->nnb - lo < BLOCK ? nd->nnb - lo : BLOCK;
    sphstab__phases(nd, f, lo, lo + n, vers, sn);
    for (j = 0; j < n; j++) {
      add_entry(&nd->nb[lo + j], vers[j], sn[j], nd->d, visc, a);
      if (x != NULL)
        remedy_entry(nd, f, lo + j, vers[j], sn[j], x);
    }
  }
}

/* One sum function per vector path (core/cpu.h: the same operations in
 * the same order on every path), dimension, viscous sum and remedy
 * (constant flags, so that each loop is one straight body). */
typedef void (*sum_fn)(const sphstab__ndplan *nd, const sphstab__factors *f, acc *a,
                       sphstab__kxsums *x);
#define SUM_FN(p, d, v, r, attr)                                                                   \
  attr static void sum_##p##d##v##r(const sphstab__ndplan *nd, const sphstab__factors *f, acc *a, \
                                    sphstab__kxsums *x)                                            \
  {                                                                                                \
    sum_factored(nd, f, d, v, r, a, x);                                                            \
  }
#define SUM_FNS_D(p, d, attr)                                                                      \
  SUM_FN(p, d, 0, 0, attr) SUM_FN(p, d, 0, 1, attr) SUM_FN(p, d, 1, 0, attr) SUM_FN(p, d, 1, 1, attr)
#define SUM_FNS(p, attr) SUM_FNS_D(p, 1, attr) SUM_FNS_D(p, 2, attr) SUM_FNS_D(p, 3, attr)
#define SUM_ROW_D(p, d)                                                                            \
  {                                                                                                \
    {sum_##p##d##00, sum_##p##d##01}, { sum_##p##d##10, sum_##p##d##11 }                           \
  }
#define SUM_ROW(p)                                                                                 \
  {                                                                                                \
    SUM_ROW_D(p, 1), SUM_ROW_D(p, 2), SUM_ROW_D(p, 3)                                              \
  }
SPHSTAB__PATH_FNS_AVX2(SUM_FNS)
static const sum_fn sum_fns[SPHSTAB__LANES_COUNT][3][2][2] = SPHSTAB__PATH_TABLE_AVX2(SUM_ROW);

/* The chain's neighbour-volume density's sin(theta_x) into out. */
static void neighbour_volume(const sphstab_scene *s, const double *theta, sphstab__ksums *out)
{
  if (s->p.density == SPHSTAB_DENSITY_NEIGHBOUR) {
    out->sx = sin(theta[0]);
    out->sxerr = 4.0 * DBL_EPSILON * fabs(theta[0]);
  }
}

/* The sums at theta; V only with visc (else 0). */
static void eval(const sphstab_scene *s, const double *theta, int visc, sphstab__ksums *out,
                 sphstab__kxsums *x)
{
  const sphstab__ndplan *nd = s->nd;
  sphstab__factors f;
  acc a;
  memset(&a, 0, sizeof a);
  memset(out, 0, sizeof *out);
  if (!(s->remedy && x != NULL))
    x = NULL;
  else
    memset(x, 0, sizeof *x);
  sphstab__phase_factors(nd, theta, &f);
  if (nd->factored)
    sum_fns[s->lanes][nd->d - 1][visc != 0][x != NULL](nd, &f, &a, x);
  else
    sum_unfactored(nd, &f, visc, &a, x);
  finish(nd, f.A, &a, out, x);
  out->phi = sphstab__phase_first(nd, &f);
  neighbour_volume(s, theta, out);
}

void sphstab__ksums_eval(const sphstab_scene *s, const double *theta, sphstab__ksums *out,
                         sphstab__kxsums *x)
{
  /* V always: the zone grid keeps these sums while the viscosity, a
   * scalar, may be turned on later. */
  eval(s, theta, 1, out, x);
}

void sphstab__ksums_eval_v(const sphstab_scene *s, const double *theta, int visc,
                           sphstab__ksums *out, sphstab__kxsums *x)
{
  eval(s, theta, visc, out, x);
}

/* ---- Points in vector lanes ----
 * The zone grid's sums (zonegrid.c), PL points at a time, where the compiler
 * has vector types (GCC and clang; elsewhere every point takes eval): each
 * lane does sum_factored's operations for its point in their order, so the
 * sums are eval's bits on every vector path (tests/test_zone_lanes.c runs
 * each path the CPU has).  The points' factor tables are laid out lane by
 * lane, zl[o PL + l] the double at offset o of point l's table: each
 * point's axis factors as eval forms them (sphstab__phase_axes_rows),
 * copied; in 3D the pair products formed there (pair_lanes). */
#if defined(__GNUC__)
#define PL 4
typedef double lanes __attribute__((vector_size(PL * sizeof(double))));
typedef long long lanes_bits __attribute__((vector_size(PL * sizeof(double))));

/* acc of PL points, in lanes. */
typedef struct {
  lanes t[3], T[6], V[6], K[3], kabs, tabs, phi;
} acc_lanes;

/* The PL doubles at p into the lanes v. */
static SPHSTAB__INLINE void load(lanes *v, const double *p) { memcpy(v, p, sizeof *v); }

/* The sums of the whole table at the PL points of zl into a (d and visc
 * constant where inlined): add_entry's operations on every lane. */
static SPHSTAB__INLINE void sum_lanes(const sphstab__ndplan *nd, const double *zl, int d, int visc,
                                      acc_lanes *out)
{
  const sphstab__nb *nb = nd->nb;
  const lanes_bits nosign = {INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};
  acc_lanes a;
  size_t j;
  memset(&a, 0, sizeof a);
  for (j = 0; j < nd->nnb; j++) {
    const double *G = nb[j].G, *H = nb[j].H, *V = nb[j].V, *hn = nb[j].hn;
    lanes xs, xc, ys, yc;
    load(&xs, zl + (size_t)nb[j].oa * PL);
    load(&xc, zl + (size_t)(nb[j].oa + 1) * PL);
    load(&ys, zl + (size_t)nb[j].ob * PL);
    load(&yc, zl + (size_t)(nb[j].ob + 1) * PL);
    lanes sl = xs * yc + xc * ys, cl = xc * yc - xs * ys; /* sphstab__phase_of's */
    lanes v = 4.0 * sl * sl, w = 4.0 * sl * cl, aw = (lanes)((lanes_bits)w & nosign);
    a.t[0] += w * G[0];
    a.T[0] += v * H[0];
    if (visc)
      a.V[0] -= v * V[0];
    a.K[0] += aw * hn[0];
    if (d >= 2) {
      a.t[1] += w * G[1];
      a.T[1] += v * H[1];
      a.T[3] += v * H[3];
      if (visc) {
        a.V[1] -= v * V[1];
        a.V[3] -= v * V[3];
      }
      a.K[1] += aw * hn[1];
    }
    if (d == 3) {
      a.t[2] += w * G[2];
      a.T[2] += v * H[2];
      a.T[4] += v * H[4];
      a.T[5] += v * H[5];
      if (visc) {
        a.V[2] -= v * V[2];
        a.V[4] -= v * V[4];
        a.V[5] -= v * V[5];
      }
      a.K[2] += aw * hn[2];
    }
    a.kabs += v * nb[j].habs;
    a.tabs += aw * nb[j].gabs;
  }
  *out = a;
}

/* The 3D pair products of the PL points of zl, whose axis factors are
 * laid out (sphstab__phase_axes_rows): sphstab__phase_product of axis 0's
 * factor m_0 and axis 1's m_1 on every lane, the pair table's operations
 * (phases.h), at zpair + (nmax_0 + m_0) (2 nmax_1 + 1) + nmax_1 + m_1. */
static SPHSTAB__INLINE void pair_lanes(const sphstab__ndplan *nd, double *zl)
{
  const double *z0 = zl + 2 * (size_t)nd->zbase[0] * PL, *z1 = zl + 2 * (size_t)nd->zbase[1] * PL;
  double *zp = zl + 2 * (size_t)nd->zpair * PL;
  int i, k;
  for (i = 0; i <= 2 * nd->nmax[0]; i++) {
    lanes xs, xc;
    load(&xs, z0 + (size_t)(2 * i) * PL);
    load(&xc, z0 + (size_t)(2 * i + 1) * PL);
    for (k = 0; k <= 2 * nd->nmax[1]; k++, zp += 2 * PL) {
      lanes ys, yc, sl, cl;
      load(&ys, z1 + (size_t)(2 * k) * PL);
      load(&yc, z1 + (size_t)(2 * k + 1) * PL);
      sl = xs * yc + xc * ys;
      cl = xc * yc - xs * ys;
      memcpy(zp, &sl, sizeof sl);
      memcpy(zp + PL, &cl, sizeof cl);
    }
  }
}

/* sphstab__phase_first's operations on every lane of zl, into *out. */
static SPHSTAB__INLINE void first_lanes(const sphstab__ndplan *nd, const double *zl, lanes *out)
{
  lanes phi = {0.0, 0.0, 0.0, 0.0};
  size_t j;
  for (j = 0; j < nd->nfirst; j++) {
    lanes xs, xc, ys, yc, sl;
    load(&xs, zl + (size_t)nd->firsto[j][0] * PL);
    load(&xc, zl + (size_t)(nd->firsto[j][0] + 1) * PL);
    load(&ys, zl + (size_t)nd->firsto[j][1] * PL);
    load(&yc, zl + (size_t)(nd->firsto[j][1] + 1) * PL);
    sl = xs * yc + xc * ys;
    phi += 2.0 * sl * sl;
  }
  *out = phi / (double)(nd->nfirst > 0 ? nd->nfirst : 1);
}

/* One lane function per vector path, dimension and viscous sum, as sum_fns:
 * in 3D the pair products first; the first shell's phi after the sums. */
typedef void (*lane_fn)(const sphstab__ndplan *nd, double *zl, acc_lanes *a);
#define LANE_FN(p, d, v, attr)                                                                     \
  attr static void lanes_##p##d##v(const sphstab__ndplan *nd, double *zl, acc_lanes *a)            \
  {                                                                                                \
    if (d == 3)                                                                                    \
      pair_lanes(nd, zl);                                                                          \
    sum_lanes(nd, zl, d, v, a);                                                                    \
    first_lanes(nd, zl, &a->phi);                                                                  \
  }
#define LANE_FNS(p, attr)                                                                          \
  LANE_FN(p, 1, 0, attr)                                                                           \
  LANE_FN(p, 1, 1, attr)                                                                           \
  LANE_FN(p, 2, 0, attr) LANE_FN(p, 2, 1, attr) LANE_FN(p, 3, 0, attr) LANE_FN(p, 3, 1, attr)
#define LANE_ROW(p)                                                                                \
  {                                                                                                \
    {lanes_##p##10, lanes_##p##11}, {lanes_##p##20, lanes_##p##21},                                \
    {                                                                                              \
      lanes_##p##30, lanes_##p##31                                                                 \
    }                                                                                              \
  }
SPHSTAB__PATH_FNS_AVX2(LANE_FNS)
static const lane_fn lane_fns[SPHSTAB__LANES_COUNT][3][2] = SPHSTAB__PATH_TABLE_AVX2(LANE_ROW);

/* Lane l of *v. */
static double lane(const lanes *v, int l)
{
  double x[PL];
  memcpy(x, v, sizeof x);
  return x[l];
}

/* PL points from theta + i into out + i, their tables' scratch f and zl
 * (2 zlen PL doubles): each point's axis factors laid out by lanes, the 3D
 * pair products formed there (pair_lanes). */
static void eval_lanes(const sphstab_scene *s, const double (*theta)[3], size_t i, int visc,
                       const sphstab__phase_rows *rows, sphstab__factors *f, double *zl,
                       sphstab__ksums *out)
{
  const sphstab__ndplan *nd = s->nd;
  size_t o, zd = 2 * (nd->d == 3 ? (size_t)nd->zpair : nd->zlen);
  double A[PL][3];
  acc_lanes a;
  int l, c;
  for (l = 0; l < PL; l++) {
    const double *z = f->z[0];
    sphstab__phase_axes_rows(nd, theta[i + (size_t)l], rows, f);
    for (o = 0; o < zd; o++)
      zl[o * PL + (size_t)l] = z[o];
    memcpy(A[l], f->A, sizeof A[l]);
  }
  lane_fns[s->lanes][nd->d - 1][visc != 0](nd, zl, &a);
  for (l = 0; l < PL; l++) {
    sphstab__ksums *u = &out[i + (size_t)l];
    acc b;
    memset(&b, 0, sizeof b);
    for (c = 0; c < 3; c++) {
      b.t[c] = lane(&a.t[c], l);
      b.K[c] = lane(&a.K[c], l);
    }
    for (c = 0; c < 6; c++) {
      b.T[c] = lane(&a.T[c], l);
      b.V[c] = lane(&a.V[c], l);
    }
    b.kabs = lane(&a.kabs, l);
    b.tabs = lane(&a.tabs, l);
    memset(u, 0, sizeof *u);
    finish(nd, A[l], &b, u, NULL);
    u->phi = lane(&a.phi, l);
    neighbour_volume(s, theta[i + (size_t)l], u);
  }
}

#endif

/* The lanes' scratch (a factor table and its layout by lanes) is
 * allocated per call: the zone grid's plan calls this once per part of its
 * points, not per mode; without the memory every point takes eval. */
void sphstab__ksums_eval_points(const sphstab_scene *s, const double (*theta)[3], size_t n,
                                int visc, const sphstab__phase_rows *rows, sphstab__ksums *out,
                                sphstab__kxsums *x)
{
  size_t i = 0;
#if defined(PL)
  sphstab__factors *f = NULL;
  double *zl = NULL;
  if (s->nd->factored && !(s->remedy && x != NULL) && n >= PL) {
    f = (sphstab__factors *)calloc(1, sizeof *f);
    zl = (double *)malloc(2 * s->nd->zlen * PL * sizeof *zl);
  }
  if (f != NULL && zl != NULL)
    for (; i + PL <= n; i += PL)
      eval_lanes(s, theta, i, visc, rows, f, zl, out);
  free(f);
  free(zl);
#endif
  for (; i < n; i++) /* the rest, and every point where the lanes do not serve */
    eval(s, theta[i], visc, &out[i], x != NULL ? &x[i] : NULL);
}

/* A fluid's mode from the sums u (and x), finished by mode_finish, or
 * with finish 0 only M and R (and every field formed before the
 * decomposition), EDOM unless they are finite; d the plan's dimension. */
static SPHSTAB__INLINE int fluid_mode_d(const sphstab_scene *s, const sphstab__ksums *u,
                                        const sphstab__kxsums *x, sphstab__mode *md, int finish,
                                        int d)
{
  int a, b;
  double m = s->q.mass, dscale, derr, delta[3];
  int continuity = s->p.density == SPHSTAB_DENSITY_CONTINUITY;
  md->d = d;
  md->continuity = continuity;
  md->chi = 1.0;
  md->general = md->nomega = 0;
  md->ns = 0;
  md->phi = u->phi;
  sphstab__density_response(s, u, delta, &dscale, &derr);
  SPHSTAB__UNROLL(3)
  for (a = 0; a < d; a++) {
    md->t[a] = u->t[a];
    md->p[a] = m * u->t[a];
    md->N[a] = s->aq * u->t[a];
    md->lim[a] = 0.0;
    SPHSTAB__UNROLL(3)
    for (b = 0; b < d; b++) {
      md->K[a * d + b] = s->aT * u->T[sphstab__pk(a, b)];
      md->M[a * d + b] = md->K[a * d + b] + s->aq * u->t[a] * delta[b];
      md->R[a * d + b] = s->visc_on ? s->aR * u->V[sphstab__pk(a, b)] : 0.0;
    }
  }
  /* The round-off rule: sphstab__zero_tol of the magnitudes of the terms
   * (each rounded a few eps from exact data), and 8 times the error the
   * phases' rounding causes, which is not relative to those magnitudes
   * (the product of two sines that should vanish is noise times noise). */
  md->tol =
      sphstab__zero_tol(s->nd->nnb) * (fabs(s->aT) * u->kabs + fabs(s->aq) * u->tabs * dscale) +
      8.0 * (fabs(s->aT) * u->kerr +
             fabs(s->aq) * (u->terr * dscale + u->tabs * derr + u->terr * derr));
  md->ktol = sphstab__zero_tol(s->nd->nnb) * fabs(s->aT) * u->kabs + 8.0 * fabs(s->aT) * u->kerr;
  if (s->remedy) {
    /* The remedies (docs/theory.md): K += aTA T_AS, N += aqA t_AS, the
     * summation scheme's Ms = K + N delta^T; M = chi Ms, or with
     * continuity chi K + N (m t)^T (XSPH does not scale the density
     * terms).  Per-particle AS makes N and delta point along different
     * sums, and M is then not symmetric in 2D/3D. */
    double zt = sphstab__zero_tol(s->nd->nnb), cs = 1.0, kt, nt;
    kt = zt * fabs(s->aT) * u->kabs + 8.0 * fabs(s->aT) * u->kerr;
    nt = zt * fabs(s->aq) * u->tabs * dscale +
         8.0 * fabs(s->aq) * (u->terr * dscale + u->tabs * derr + u->terr * derr);
    if (s->as_on) {
      for (a = 0; a < d; a++) {
        md->N[a] += s->aqA * x->tA[a];
        for (b = 0; b < d; b++)
          md->K[a * d + b] += s->aTA * x->TA[sphstab__pk(a, b)];
      }
      kt += zt * fabs(s->aTA) * x->kabsA + 8.0 * fabs(s->aTA) * x->kerrA;
      nt += zt * fabs(s->aqA) * x->tabsA * dscale +
            8.0 * fabs(s->aqA) * (x->terrA * dscale + x->tabsA * derr + x->terrA * derr);
    }
    if (s->xsph_on) {
      md->chi = 1.0 - s->axn * x->xs;
      cs = fabs(md->chi) + s->axn * x->xs;
    }
    for (a = 0; a < d; a++)
      for (b = 0; b < d; b++) {
        md->Ms[a * d + b] = md->K[a * d + b] + md->N[a] * delta[b];
        md->M[a * d + b] = continuity ? md->chi * md->K[a * d + b] + md->N[a] * delta[b]
                                      : md->chi * md->Ms[a * d + b];
      }
    md->tol = continuity ? cs * kt + nt : cs * (kt + nt);
    md->ktol = cs * kt;
    md->general = d > 1 && s->aqA != 0.0;
  } else {
    memcpy(md->Ms, md->M, sizeof md->Ms);
  }
  if (!finish)
    return sphstab__finite_pair(d * d, md->M, md->R) ? SPHSTAB_OK : SPHSTAB_EDOM;
  return sphstab__mode_finish(s, md);
}

static int fluid_mode(const sphstab_scene *s, const sphstab__ksums *u, const sphstab__kxsums *x,
                      sphstab__mode *md, int finish)
{
  SPHSTAB__RETURN_BY_DIM(s->nd->d, fluid_mode_d, s, u, x, md, finish)
}

int sphstab__table_mode(const sphstab_scene *s, const sphstab__ksums *u, const sphstab__kxsums *x,
                        sphstab__mode *md)
{
  if (s->solid)
    return sphstab__solid_mode(s, u, x, md);
  return fluid_mode(s, u, x, md, 1);
}

void sphstab__table_mode_pair(const sphstab_scene *s, const sphstab__ksums *u0,
                              const sphstab__kxsums *x0, sphstab__mode *m0,
                              const sphstab__ksums *u1, const sphstab__kxsums *x1,
                              sphstab__mode *m1, int st[2])
{
  int f[2];
  if (s->solid) {
    st[0] = sphstab__solid_mode(s, u0, x0, m0);
    st[1] = sphstab__solid_mode(s, u1, x1, m1);
    return;
  }
  /* fluid_mode without its finish, then the finish of both: fluid_mode's
   * own test of M and R is the finish's first, so a mode it refuses gets
   * the same status (EDOM) and is left as the finish would leave it. */
  f[0] = fluid_mode(s, u0, x0, m0, 0);
  f[1] = fluid_mode(s, u1, x1, m1, 0);
  if (f[0] == SPHSTAB_OK && f[1] == SPHSTAB_OK) {
    sphstab__mode_finish_pair(s, m0, m1, st);
    return;
  }
  st[0] = f[0] == SPHSTAB_OK ? sphstab__mode_finish_grid(s, m0) : f[0];
  st[1] = f[1] == SPHSTAB_OK ? sphstab__mode_finish_grid(s, m1) : f[1];
}

int sphstab__table_mode_grid(const sphstab_scene *s, const sphstab__ksums *u,
                             const sphstab__kxsums *x, sphstab__mode *md)
{
  int st;
  if (s->solid)
    return sphstab__solid_mode(s, u, x, md);
  st = fluid_mode(s, u, x, md, 0); /* its test of M and R is the finish's first */
  return st == SPHSTAB_OK ? sphstab__mode_finish_grid(s, md) : st;
}

/* The source's members (source.h): every field of the mode, whatever is
 * asked (V where the viscosity is on, or with all). */
void sphstab__table_sums(const sphstab_scene *s, const double *theta, int all, sphstab__wsums *u)
{
  eval(s, theta, all || s->visc_on, &u->table.k, &u->table.x);
}

int sphstab__table_mode_u(const sphstab_scene *s, const sphstab__wsums *u, unsigned want,
                          sphstab__mode *md)
{
  (void)want;
  return sphstab__table_mode(s, &u->table.k, &u->table.x, md);
}

int sphstab__table_mode_at(const sphstab_scene *s, const double *theta, unsigned want,
                           sphstab__mode *md)
{
  sphstab__wsums u;
  eval(s, theta, s->visc_on, &u.table.k, &u.table.x);
  /* M and R alone: a fluid's skip the decomposition. */
  if (want == SPHSTAB__MODE_MATRICES && !s->solid)
    return fluid_mode(s, &u.table.k, &u.table.x, md, 0);
  return sphstab__table_mode(s, &u.table.k, &u.table.x, md);
}
