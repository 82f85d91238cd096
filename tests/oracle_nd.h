/* oracle_nd.h: a slow, obvious long-double oracle of the 2D/3D analysis (THEORY-ND sections 1-4), written apart from lib/. */
#ifndef SPHSTAB_ORACLE_ND_H
#define SPHSTAB_ORACLE_ND_H

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"

/*
 * What this is.  An independent re-implementation, for the tests only, of
 * the linear analysis of a uniform SPH lattice in 1, 2 or 3 dimensions:
 *
 *   - its own lattice table (primitive vectors of THEORY-ND section 1, the
 *     orientation of include/sphstab/analysis.h), its own neighbour list by
 *     brute force over an index box n_1 a_1 + n_2 a_2 + n_3 a_3, and its own
 *     point groups and reciprocal bases; nothing from lib/kernel/lattice.c;
 *   - its own kernels in long double from closed forms written here (the
 *     B-splines as sums of truncated powers, the Wendland functions as
 *     (1 - q/2)^a P(q) differentiated by the product rule, the Gaussian
 *     renormalised over its truncated support as lib/kernel/kernel.c's table is),
 *     with the normalisations C_d as exact expressions; test_oracle_nd.c
 *     checks them by quadrature and finite differences;
 *   - the uniform density, stress, sound speed, F0, q, nu, the lattice sums
 *     t(k), T(k), V(k), the matrices M (= S) and R, the amplification
 *     matrices of order 2d and 2d + 1, the semi-discrete companion, the
 *     eigenvalues of S by Jacobi rotations and the ND criterion, all in long
 *     double straight from the formulas (1 - cos as 2 sin^2 of the half
 *     angle, no recurrences).
 *
 * Conventions: the project's (docs/theory.md, analysis.h): stress positive
 * in tension, sigma = -K (1 - rho0/rho), c^2 = K rho0/rho^2, nu = alpha rho
 * c h, Q with epsilon h^2; dx the nearest-neighbour distance, mass the
 * particle mass; theta[a] = k_a dx, Cartesian.  A neighbour on the
 * support edge counts with half the inner limits of W, W', W'' (the
 * library's rule; it matters for the quadratic and the Gaussian).  "On the
 * edge" is analysis.h's documented rule: |x_j|/dx within 4 eps relative of
 * kappa h/dx, with h/dx and kappa h/dx rounded to double as the caller's
 * numbers give them (so that h = 2.5 dx is on the edge whichever way h/dx
 * rounds); |x_j|^2 / dx^2 = n^T G n / 6 is exact, with 6 G the integer Gram
 * matrix of the primitive vectors.
 *
 * Accuracy: long double (64-bit significand on x86-64, 1.1e-19), a few
 * hundred roundings per sum, so 1e-16 relative to the sums of magnitudes;
 * the double inputs (h, dx, ...) are taken as exact.
 */

#define OND_PI 3.141592653589793238462643383279502884L
#define OND_SQRT2 1.414213562373095048801688724209698079L
#define OND_SQRT3 1.732050807568877293527446341505872367L
#define OND_MAXG 48

/* ------------------------------------------------------------------------ */
/* Lattices                                                                 */

typedef enum {
  OND_CHAIN,  /* 1D */
  OND_SQUARE, /* 2D */
  OND_HEX,    /* 2D triangular */
  OND_SC,     /* 3D simple cubic */
  OND_BCC,
  OND_FCC,
  OND_CHAIN2, /* the chain embedded in 2D: 1D kernel (C_1, 1D function) */
  OND_CHAIN3, /* the chain embedded in 3D */
  OND_NLAT
} ond_lattice_id;

typedef struct {
  const char *name;
  int dim;              /* space dimension */
  int kdim;             /* dimension of the kernel's normalisation and function */
  int nprim;            /* primitive vectors (1 for the embedded chains) */
  long double a[3][3];  /* primitive vectors / dx, one per row */
  int gram6[3][3];      /* 6 a_i.a_j, exact integers */
  long double vcell;    /* volume (area, length) per particle / dx^dim */
  int z;                /* nearest neighbours */
  int cubic_group;      /* point group: signed permutations (else hexagonal or chain) */
} ond_lattice;

static const ond_lattice ond_lattices[OND_NLAT] = {
    [OND_CHAIN] = {.name = "chain", .dim = 1, .kdim = 1, .nprim = 1, .a = {{1}},
                   .gram6 = {{6}}, .vcell = 1, .z = 2, .cubic_group = 0},
    [OND_SQUARE] = {.name = "square", .dim = 2, .kdim = 2, .nprim = 2, .a = {{1, 0}, {0, 1}},
                    .gram6 = {{6, 0}, {0, 6}}, .vcell = 1, .z = 4, .cubic_group = 1},
    [OND_HEX] = {.name = "hexagonal", .dim = 2, .kdim = 2, .nprim = 2,
                 .a = {{1, 0}, {0.5L, OND_SQRT3 / 2}}, .gram6 = {{6, 3}, {3, 6}},
                 .vcell = OND_SQRT3 / 2, .z = 6, .cubic_group = 0},
    [OND_SC] = {.name = "cubic", .dim = 3, .kdim = 3, .nprim = 3,
                .a = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, .gram6 = {{6, 0, 0}, {0, 6, 0}, {0, 0, 6}},
                .vcell = 1, .z = 6, .cubic_group = 1},
    [OND_BCC] = {.name = "bcc", .dim = 3, .kdim = 3, .nprim = 3,
                 .a = {{-1 / OND_SQRT3, 1 / OND_SQRT3, 1 / OND_SQRT3},
                       {1 / OND_SQRT3, -1 / OND_SQRT3, 1 / OND_SQRT3},
                       {1 / OND_SQRT3, 1 / OND_SQRT3, -1 / OND_SQRT3}},
                 .gram6 = {{6, -2, -2}, {-2, 6, -2}, {-2, -2, 6}},
                 .vcell = 4 / (3 * OND_SQRT3), .z = 8, .cubic_group = 1},
    [OND_FCC] = {.name = "fcc", .dim = 3, .kdim = 3, .nprim = 3,
                 .a = {{0, 1 / OND_SQRT2, 1 / OND_SQRT2},
                       {1 / OND_SQRT2, 0, 1 / OND_SQRT2},
                       {1 / OND_SQRT2, 1 / OND_SQRT2, 0}},
                 .gram6 = {{6, 3, 3}, {3, 6, 3}, {3, 3, 6}}, .vcell = 1 / OND_SQRT2, .z = 12,
                 .cubic_group = 1},
    [OND_CHAIN2] = {.name = "chain2d", .dim = 2, .kdim = 1, .nprim = 1, .a = {{1, 0}},
                    .gram6 = {{6}}, .vcell = 1, .z = 2, .cubic_group = 0},
    [OND_CHAIN3] = {.name = "chain3d", .dim = 3, .kdim = 1, .nprim = 1, .a = {{1, 0, 0}},
                    .gram6 = {{6}}, .vcell = 1, .z = 2, .cubic_group = 0},
};

/* The oracle's lattice for a library lattice (DEFAULT resolved by dim). */
static inline ond_lattice_id ond_lattice_of(int dim, sphstab_lattice l)
{
  switch (l) {
  case SPHSTAB_LATTICE_CHAIN: return OND_CHAIN;
  case SPHSTAB_LATTICE_SQUARE: return OND_SQUARE;
  case SPHSTAB_LATTICE_HEXAGONAL: return OND_HEX;
  case SPHSTAB_LATTICE_CUBIC: return OND_SC;
  case SPHSTAB_LATTICE_BCC: return OND_BCC;
  case SPHSTAB_LATTICE_FCC: return OND_FCC;
  default: return dim == 1 ? OND_CHAIN : dim == 2 ? OND_SQUARE : OND_SC;
  }
}

/* The density estimator of p, SPHSTAB_DENSITY_DEFAULT resolved by dim as
 * analysis.h documents it (neighbour in 1D, summation in 2D/3D). */
static inline int ond_density_of(const sphstab_params *p)
{
  if (p->density != SPHSTAB_DENSITY_DEFAULT)
    return (int)p->density;
  return p->dim == 1 ? SPHSTAB_DENSITY_NEIGHBOUR : SPHSTAB_DENSITY_SUMMATION;
}

/* Inverse of the dim x dim matrix a (rows), padded to 3 x 3 with the
 * identity, by cofactors; returns the determinant of the padded matrix. */
static inline long double ond_inverse3(const long double a[3][3], int dim, long double inv[3][3])
{
  long double m[3][3], det;
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      m[i][j] = (i < dim && j < dim) ? a[i][j] : (i == j ? 1.0L : 0.0L);
  det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
        m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
        m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) {
      /* inv[i][j] = cofactor(j, i) / det */
      int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      inv[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
    }
  return det;
}

/* The reciprocal basis in theta units: b[i] . a[j] = 2 pi delta_ij, so
 * theta + b[i] is the same mode as theta.  For the embedded chains only
 * b[0] = (2 pi, 0, 0) (the transverse directions are not periodic);
 * returns the number of vectors. */
static inline int ond_reciprocal(const ond_lattice *L, long double b[3][3])
{
  long double inv[3][3];
  int i, j;
  memset(b, 0, 9 * sizeof(long double));
  if (L->nprim < L->dim) {
    b[0][0] = 2 * OND_PI;
    return 1;
  }
  ond_inverse3(L->a, L->dim, inv);
  /* A inv = I with A's rows a_i: a_i . (column j of inv) = delta_ij. */
  for (i = 0; i < L->dim; i++)
    for (j = 0; j < L->dim; j++)
      b[i][j] = 2 * OND_PI * inv[j][i];
  return L->dim;
}

/* The point group of the lattice as orthogonal dim x dim matrices (row-major
 * in g[i][0..8], stride 3); returns their number: the 2^d d! signed
 * permutations for square, sc, bcc and fcc (all on the cubic axes), the 12
 * elements of C6v for the hexagonal lattice (rotations by multiples of 60
 * degrees, with and without y -> -y), {+1, -1} for the chain and, for the
 * embedded chains, x -> +-x with the signed permutations of the transverse
 * axes.  test_oracle_nd.c checks that each maps the neighbour list onto
 * itself. */
static inline int ond_point_group(const ond_lattice *L, long double g[OND_MAXG][3][3])
{
  static const int perm3[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  int n = 0, p, s, i, d = L->dim;
  memset(g, 0, OND_MAXG * 9 * sizeof(long double));
  if (L->cubic_group) {
    int np = d == 2 ? 2 : 6;
    for (p = 0; p < np; p++)
      for (s = 0; s < (1 << d); s++) {
        for (i = 0; i < d; i++) {
          int col = d == 2 ? (p == 0 ? i : 1 - i) : perm3[p][i];
          g[n][i][col] = (s >> i) & 1 ? -1.0L : 1.0L;
        }
        n++;
      }
    return n;
  }
  if (L->nprim == 2 && d == 2) { /* hexagonal */
    for (p = 0; p < 6; p++)
      for (s = 0; s < 2; s++) {
        long double c = cosl(p * OND_PI / 3), sn = sinl(p * OND_PI / 3), f = s ? -1.0L : 1.0L;
        /* rotation by p 60 degrees after the reflection diag(1, f) */
        g[n][0][0] = c;
        g[n][0][1] = -sn * f;
        g[n][1][0] = sn;
        g[n][1][1] = c * f;
        n++;
      }
    return n;
  }
  if (d == 1) {
    g[0][0][0] = 1;
    g[1][0][0] = -1;
    return 2;
  }
  /* embedded chain: x -> +-x, and the signed permutations of the rest */
  for (s = 0; s < 2; s++) {
    int dt = d - 1, np = dt == 1 ? 1 : 2, q, sg;
    for (q = 0; q < np; q++)
      for (sg = 0; sg < (1 << dt); sg++) {
        g[n][0][0] = s ? -1.0L : 1.0L;
        for (i = 0; i < dt; i++) {
          int col = 1 + (q == 0 ? i : 1 - i);
          g[n][1 + i][col] = (sg >> i) & 1 ? -1.0L : 1.0L;
        }
        n++;
      }
  }
  return n;
}

/* ------------------------------------------------------------------------ */
/* Kernels in long double                                                   */

typedef enum { OND_TP, OND_WENDLAND, OND_GAUSS } ond_ktype;

typedef struct {
  const char *name;
  ond_ktype type;
  long double kappa;
  /* truncated powers: f = sum_i c_i (k_i - q)_+^p */
  int p, nt;
  long double knot[3], coef[3];
  /* Wendland: f = (1 - q/2)^a P(q), for the 1D function [0] and the
   * 2D/3D function [1]; P has degree np - 1 */
  int wa[2], np;
  long double wp[2][4];
} ond_kernel;

enum { OND_NKERNEL = 8 };

static const ond_kernel ond_kernels[OND_NKERNEL] = {
    {.name = "cubic", .type = OND_TP, .kappa = 2, .p = 3, .nt = 2, .knot = {2, 1},
     .coef = {0.25L, -1}},
    {.name = "quartic", .type = OND_TP, .kappa = 2.5L, .p = 4, .nt = 3, .knot = {2.5L, 1.5L, 0.5L},
     .coef = {1, -5, 10}},
    {.name = "quintic", .type = OND_TP, .kappa = 3, .p = 5, .nt = 3, .knot = {3, 2, 1},
     .coef = {1, -6, 15}},
    {.name = "wendland-c2", .type = OND_WENDLAND, .kappa = 2, .wa = {3, 4}, .np = 2,
     .wp = {{1, 1.5L}, {1, 2}}},
    {.name = "wendland-c4", .type = OND_WENDLAND, .kappa = 2, .wa = {5, 6}, .np = 3,
     .wp = {{1, 2.5L, 2}, {1, 3, 35.0L / 12}}},
    {.name = "wendland-c6", .type = OND_WENDLAND, .kappa = 2, .wa = {7, 8}, .np = 4,
     .wp = {{1, 3.5L, 4.75L, 2.625L}, {1, 4, 6.25L, 4}}},
    {.name = "gaussian", .type = OND_GAUSS, .kappa = 3},
    {.name = "quadratic", .type = OND_TP, .kappa = 2, .p = 2, .nt = 1, .knot = {2},
     .coef = {0.1875L}},
};

/* The oracle's kernel of a library kernel (by name; NULL means cubic), or
 * NULL for a user kernel. */
static inline const ond_kernel *ond_kernel_of(const sphstab_kernel *k)
{
  const char *name = k ? sphstab_kernel_name(k) : "cubic";
  int i;
  for (i = 0; i < OND_NKERNEL; i++)
    if (name && strcmp(name, ond_kernels[i].name) == 0)
      return &ond_kernels[i];
  return NULL;
}

/* C_d, the normalisation of W = C_d h^-d f(u/h), d = 1, 2, 3: exact
 * expressions (the B-splines' and Wendland's are rationals times powers of
 * pi; the Gaussian's makes the truncated kernel integrate to 1:
 * int_0^3 e^-q^2 over R^d is sqrt(pi) erf 3, pi (1 - e^-9),
 * pi^(3/2) erf 3 - 6 pi e^-9). */
static inline long double ond_norm(const ond_kernel *k, int d)
{
  static const long double c[6][3] = {
      {2.0L / 3, 10.0L / 7, 1},     {1.0L / 24, 96.0L / 1199, 1.0L / 20},
      {1.0L / 120, 7.0L / 478, 1.0L / 120}, {5.0L / 8, 7.0L / 4, 21.0L / 16},
      {3.0L / 4, 9.0L / 4, 495.0L / 256},   {55.0L / 64, 39.0L / 14, 1365.0L / 512}};
  int i = (int)(k - ond_kernels);
  if (i < 6)
    return d == 1 ? c[i][0] : c[i][d - 1] / OND_PI;
  if (i == 6) {
    long double e9 = expl(-9.0L), e3 = erfl(3.0L);
    if (d == 1)
      return 1 / (sqrtl(OND_PI) * e3);
    if (d == 2)
      return 1 / (OND_PI * (1 - e9));
    return 1 / (OND_PI * sqrtl(OND_PI) * e3 - 6 * OND_PI * e9);
  }
  return d == 1 ? 1.0L : d == 2 ? 2 / OND_PI : 5 / (4 * OND_PI);
}

static inline long double ond_ipow(long double x, int n)
{
  long double r = 1;
  while (n-- > 0)
    r *= x;
  return r;
}

/* f, f', f'' of the kernel's dim-d function at q, as if q were inside the
 * support (the inner formula, also at q = kappa: the edge rule halves it);
 * zeros for q > kappa. */
static inline void ond_f(const ond_kernel *k, int d, long double q, long double o[3])
{
  int i;
  o[0] = o[1] = o[2] = 0;
  if (q > k->kappa)
    return;
  if (k->type == OND_TP) {
    for (i = 0; i < k->nt; i++) {
      long double t = k->knot[i] - q;
      if (t < 0)
        continue;
      o[0] += k->coef[i] * ond_ipow(t, k->p);
      o[1] -= k->coef[i] * k->p * ond_ipow(t, k->p - 1);
      o[2] += k->coef[i] * k->p * (k->p - 1) * ond_ipow(t, k->p - 2);
    }
  } else if (k->type == OND_WENDLAND) {
    int w = d == 1 ? 0 : 1, a = k->wa[w];
    long double t = 1 - q / 2, P = 0, P1 = 0, P2 = 0;
    for (i = k->np - 1; i >= 0; i--) { /* Horner for P, P', P'' */
      P2 = P2 * q + 2 * P1;
      P1 = P1 * q + P;
      P = P * q + k->wp[w][i];
    }
    /* f = t^a P with t' = -1/2 */
    o[0] = ond_ipow(t, a) * P;
    o[1] = -0.5L * a * ond_ipow(t, a - 1) * P + ond_ipow(t, a) * P1;
    o[2] = 0.25L * a * (a - 1) * ond_ipow(t, a - 2) * P - a * ond_ipow(t, a - 1) * P1 +
           ond_ipow(t, a) * P2;
  } else {
    long double e = expl(-q * q);
    o[0] = e;
    o[1] = -2 * q * e;
    o[2] = (4 * q * q - 2) * e;
  }
}

/* ------------------------------------------------------------------------ */
/* The planned oracle scene                                                 */

typedef struct {
  int m[3];            /* integer coordinates on the primitive vectors */
  long double x[3];    /* offset / dx */
  long double r;       /* |x_j| (physical) */
  long double w, w1, w2; /* W, W', W'' (edge-halved) */
} ond_nb;

typedef struct {
  const ond_lattice *L;
  const ond_kernel *k;
  int dim, n, form, density;
  ond_nb *nb;
  long double m, dx, h, rho0, K, alpha, eps, dt;
  long double w0, rho, sigma, c, cT, cb, F0, q, nu;
  int on_edge; /* neighbours exactly on the support edge */
} ond_scene;

/* Plan the oracle for p on lattice lid (OND_NLAT: p's own lattice): the
 * neighbours within kappa h (brute force over |n_i| <= N_i, with N_i from
 * |n_i| = |b_i . x|/(2 pi) <= |b_i| kappa h/(2 pi dx), plus one), their
 * kernel values, the uniform state.  0 on failure (user kernel, no memory). */
static inline int ond_init(ond_scene *o, const sphstab_params *p, ond_lattice_id lid)
{
  long double b[3][3], X, f[3], cd;
  double xe; /* kappa h/dx in double: the edge */
  int N[3] = {0, 0, 0}, i, a, i0, i1, i2, cap;
  memset(o, 0, sizeof *o);
  o->L = &ond_lattices[lid == OND_NLAT ? ond_lattice_of(p->dim, p->lattice) : lid];
  o->k = ond_kernel_of(p->kernel);
  if (o->k == NULL)
    return 0;
  o->dim = o->L->dim;
  o->m = (long double)p->mass;
  o->dx = (long double)p->dx;
  o->h = (long double)p->h;
  o->rho0 = (long double)p->rho0;
  o->K = (long double)p->bulk_modulus;
  o->alpha = (long double)p->alpha;
  o->eps = (long double)p->epsilon;
  o->dt = (long double)p->dt;
  o->form = (int)p->form;
  o->density = ond_density_of(p);
  X = o->k->kappa * (o->h / o->dx); /* support radius / dx */
  xe = (double)o->k->kappa * (p->h / p->dx);
  if (o->L->nprim == o->L->dim) {
    ond_reciprocal(o->L, b);
  } else {
    memset(b, 0, sizeof b);
    b[0][0] = 2 * OND_PI;
  }
  for (i = 0; i < o->L->nprim; i++) {
    long double bn = sqrtl(b[i][0] * b[i][0] + b[i][1] * b[i][1] + b[i][2] * b[i][2]);
    N[i] = (int)(bn * X / (2 * OND_PI)) + 1;
  }
  cap = (2 * N[0] + 1) * (2 * N[1] + 1) * (2 * N[2] + 1);
  o->nb = (ond_nb *)malloc((size_t)cap * sizeof *o->nb);
  if (o->nb == NULL)
    return 0;
  cd = ond_norm(o->k, o->L->kdim);
  ond_f(o->k, o->L->kdim, 0, f);
  o->w0 = cd * f[0] / ond_ipow(o->h, o->L->kdim);
  for (i0 = -N[0]; i0 <= N[0]; i0++)
    for (i1 = -N[1]; i1 <= N[1]; i1++)
      for (i2 = -N[2]; i2 <= N[2]; i2++) {
        int mm[3] = {i0, i1, i2}, g6 = 0, j, l, edge;
        ond_nb *e = &o->nb[o->n];
        long double wt = 1, hh, ra;
        if (i0 == 0 && i1 == 0 && i2 == 0)
          continue;
        for (j = 0; j < 3; j++)
          for (l = 0; l < 3; l++)
            g6 += mm[j] * o->L->gram6[j][l] * mm[l];
        ra = sqrtl((long double)g6 / 6);
        edge = fabsl(ra - (long double)xe) <= 4 * (long double)DBL_EPSILON * (long double)xe;
        if (ra > (long double)xe && !edge)
          continue;
        if (edge) {
          wt = 0.5L;
          o->on_edge++;
        }
        for (a = 0; a < 3; a++) {
          e->m[a] = mm[a];
          e->x[a] = 0;
        }
        for (j = 0; j < o->L->nprim; j++)
          for (a = 0; a < o->dim; a++)
            e->x[a] += (long double)mm[j] * o->L->a[j][a];
        e->r = ra * o->dx;
        ond_f(o->k, o->L->kdim, edge ? o->k->kappa : e->r / o->h, f);
        hh = ond_ipow(o->h, o->L->kdim);
        e->w = wt * cd * f[0] / hh;
        e->w1 = wt * cd * f[1] / (hh * o->h);
        e->w2 = wt * cd * f[2] / (hh * o->h * o->h);
        o->n++;
      }
  /* Uniform state (THEORY-ND section 1). */
  if (o->density == SPHSTAB_DENSITY_NEIGHBOUR) {
    o->rho = o->m / o->dx; /* 1D only */
  } else {
    long double sum = o->w0;
    for (i = 0; i < o->n; i++)
      sum += o->nb[i].w;
    o->rho = o->m * sum;
  }
  o->sigma = -o->K * (1 - o->rho0 / o->rho);
  o->c = sqrtl(o->K * o->rho0) / o->rho;
  o->cT = o->form == SPHSTAB_FORM_SYMMETRIC ? 2 : o->form == SPHSTAB_FORM_DIFFERENCE ? 0 : 1;
  o->cb = o->form == SPHSTAB_FORM_SYMMETRIC ? 2 : o->form == SPHSTAB_FORM_ASYMMETRIC ? 1 : 0;
  o->F0 = o->cT * o->sigma / (o->rho * o->rho);
  /* q = sigma'/rho^2 - cb sigma/rho^3, sigma' = -K rho0/rho^2 = -c^2 */
  o->q = -o->c * o->c / (o->rho * o->rho) - o->cb * o->sigma / (o->rho * o->rho * o->rho);
  o->nu = o->alpha * o->rho * o->c * o->h;
  return 1;
}

static inline void ond_free(ond_scene *o)
{
  free(o->nb);
  o->nb = NULL;
}

/* New material (rho0, K) without re-planning the neighbours. */
static inline void ond_set_material(ond_scene *o, long double rho0, long double K)
{
  o->rho0 = rho0;
  o->K = K;
  o->sigma = -o->K * (1 - o->rho0 / o->rho);
  o->c = sqrtl(o->K * o->rho0) / o->rho;
  o->F0 = o->cT * o->sigma / (o->rho * o->rho);
  o->q = -o->c * o->c / (o->rho * o->rho) - o->cb * o->sigma / (o->rho * o->rho * o->rho);
  o->nu = o->alpha * o->rho * o->c * o->h;
}

/* sin and cos of x in long double, |x| < 2^31 pi / 2: x reduced to
 * r = x - n pi/2, |r| <= pi/4, by pi/2 in three 33-bit parts and a tail
 * (the parts of fdlibm's __ieee754_rem_pio2: n times each is exact in
 * long double's 64 bits, so r's error is a few ulp of r plus n 2^-150),
 * then sinl and cosl of r, which glibc evaluates on |r| <= pi/4 without
 * its slow argument reduction (__kernel_rem_pio2 for any |x| > pi/4 in
 * long double, a quarter of some oracle tests' time), and the quadrant's
 * signs.  Held against sinl and cosl by test_oracle_nd (within 4
 * LDBL_EPSILON absolute on |x| <= 1e4). */
static inline void ond_sincosl(long double x, long double *s, long double *c)
{
  /* (double literals: each part its 33 bits exactly, the tail 53) */
  const long double p1 = 1.57079632673412561417e+00, p2 = 6.07710050630396597660e-11,
                    p3 = 2.02226624871116645580e-21, p3t = 8.47842766036889956997e-32;
  long double n = rintl(x * 0.636619772367581343075535053490057448L), r, sr, cr;
  long q;
  if (!(fabsl(x) < 3.3e9L)) { /* (outside the reduction's range: the C library's own) */
    *s = sinl(x);
    *c = cosl(x);
    return;
  }
  r = ((x - n * p1) - n * p2) - n * p3;
  r -= n * p3t;
  sr = sinl(r);
  cr = cosl(r);
  q = (long)n & 3;
  *s = q == 0 ? sr : q == 1 ? cr : q == 2 ? -sr : -cr;
  *c = q == 0 ? cr : q == 1 ? -sr : q == 2 ? -cr : sr;
}

/* vers = 1 - cos ph = 2 sin^2(ph/2) and sn = sin ph = 2 sin(ph/2)
 * cos(ph/2), from one sine and cosine of ph/2 (no 1 - cos is formed). */
static inline void ond_phases(long double ph, long double *vers, long double *sn)
{
  long double s2, c2;
  ond_sincosl(ph / 2, &s2, &c2);
  *vers = 2 * s2 * s2;
  *sn = 2 * s2 * c2;
}

/* The phase k.x_j = theta . x_j/dx. */
static inline long double ond_phase(const ond_scene *o, const ond_nb *e, const long double *theta)
{
  long double ph = 0;
  int a;
  for (a = 0; a < o->dim; a++)
    ph += theta[a] * e->x[a];
  return ph;
}

/* The lattice sums of THEORY-ND section 3 at theta (row-major d x d):
 *   t = sum sin(k.x_j) G_j,  G_j = W'_j x_j/r_j
 *   T = sum (1 - cos k.x_j) H_j,  H_j = W''_j xh xh^T + (W'_j/r_j)(I - xh xh^T)
 *   V = sum (cos k.x_j - 1) (W'_j/r_j) x_j x_j^T/(r_j^2 + eps h^2)
 * with 1 - cos as 2 sin^2(k.x_j/2). */
static inline void ond_sums(const ond_scene *o, const long double *theta, long double t[3],
                            long double T[9], long double V[9])
{
  int j, a, b, d = o->dim;
  for (a = 0; a < 3; a++)
    t[a] = 0;
  for (a = 0; a < 9; a++)
    T[a] = V[a] = 0;
  for (j = 0; j < o->n; j++) {
    const ond_nb *e = &o->nb[j];
    long double ph = ond_phase(o, e, theta), vers, sn, xh[3], rr = e->r, wr = e->w1 / rr;
    ond_phases(ph, &vers, &sn);
    for (a = 0; a < d; a++)
      xh[a] = e->x[a] * o->dx / rr;
    for (a = 0; a < d; a++) {
      t[a] += sn * e->w1 * xh[a];
      for (b = 0; b < d; b++) {
        long double H = e->w2 * xh[a] * xh[b] + wr * ((a == b ? 1.0L : 0.0L) - xh[a] * xh[b]);
        T[a * d + b] += vers * H;
        V[a * d + b] -= vers * wr * (rr * xh[a]) * (rr * xh[b]) / (rr * rr + o->eps * o->h * o->h);
      }
    }
  }
}

/* The density response: zeta = g . u for the uniform state's estimator
 * (drho = Re(i zeta e^{ikX})): summation g = m t; neighbour (1D)
 * g = -(rho^2/m) sin(theta), from rho_l = 2m/(x_{l+1} - x_{l-1}). */
static inline void ond_density_response(const ond_scene *o, const long double *theta,
                                        const long double t[3], long double g[3])
{
  int a;
  for (a = 0; a < 3; a++)
    g[a] = o->m * t[a];
  if (o->density == SPHSTAB_DENSITY_NEIGHBOUR)
    g[0] = -(o->rho * o->rho / o->m) * sinl(theta[0]);
}

/* S (= M of the equivalent summation scheme, also for continuity) and R,
 * d x d row-major, at theta: S = m F0 T + m q t g^T (g = m t unless
 * neighbour density), R = (m nu / rho^2) V.  Also t if wanted. */
static inline void ond_rs(const ond_scene *o, const long double *theta, long double R[9],
                          long double S[9], long double tout[3])
{
  long double t[3], T[9], V[9], g[3];
  int a, b, d = o->dim;
  ond_sums(o, theta, t, T, V);
  ond_density_response(o, theta, t, g);
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      S[a * d + b] = o->m * o->F0 * T[a * d + b] + o->m * o->q * t[a] * g[b];
      R[a * d + b] = o->m * o->nu / (o->rho * o->rho) * V[a * d + b];
    }
  if (tout)
    for (a = 0; a < 3; a++)
      tout[a] = t[a];
}

/* The amplification matrix (THEORY-ND section 4), row-major, order
 * 2d (+1 with continuity), basis dv^{n-1/2}, dx^n, then zeta = -i drho^n:
 *   [ L       dt M        (dt N)         ]
 *   [ dt L    I + dt^2 M  (dt^2 N)       ]
 *   [ dt mt L dt^2 mt M   1 + dt^2 mt.N  ]
 * L = I - dt R; M = S for summation and neighbour density, M = m F0 T and
 * N = m q t for continuity.  Returns the order. */
static inline int ond_amplification(const ond_scene *o, const long double *theta, long double *A)
{
  long double R[9], S[9], t[3], T[9], V[9], M[9], L[9], N[3], mt[3], dt = o->dt;
  int d = o->dim, n = 2 * d, a, b, c;
  int cont = o->density == SPHSTAB_DENSITY_CONTINUITY;
  ond_rs(o, theta, R, S, t);
  if (cont) {
    ond_sums(o, theta, t, T, V);
    n++;
    for (a = 0; a < d * d; a++)
      M[a] = o->m * o->F0 * T[a];
    for (a = 0; a < d; a++) {
      N[a] = o->m * o->q * t[a];
      mt[a] = o->m * t[a];
    }
  } else {
    for (a = 0; a < d * d; a++)
      M[a] = S[a];
  }
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++)
      L[a * d + b] = (a == b ? 1.0L : 0.0L) - dt * R[a * d + b];
  for (a = 0; a < n * n; a++)
    A[a] = 0;
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      A[a * n + b] = L[a * d + b];
      A[a * n + d + b] = dt * M[a * d + b];
      A[(d + a) * n + b] = dt * L[a * d + b];
      A[(d + a) * n + d + b] = (a == b ? 1.0L : 0.0L) + dt * dt * M[a * d + b];
    }
  if (cont) {
    long double tN = 0;
    for (a = 0; a < d; a++) {
      A[a * n + 2 * d] = dt * N[a];
      A[(d + a) * n + 2 * d] = dt * dt * N[a];
      tN += mt[a] * N[a];
    }
    for (b = 0; b < d; b++) {
      long double sl = 0, sm = 0;
      for (c = 0; c < d; c++) {
        sl += mt[c] * L[c * d + b];
        sm += mt[c] * M[c * d + b];
      }
      A[2 * d * n + b] = dt * sl;
      A[2 * d * n + d + b] = dt * dt * sm;
    }
    A[2 * d * n + 2 * d] = 1 + dt * dt * tN;
  }
  return n;
}

/* The semi-discrete companion [[0, I], [S, -R]] (2d x 2d) of u'' = S u - R u'
 * in the basis (u, v); its largest real part of an eigenvalue is the
 * semi-discrete growth rate. */
static inline int ond_companion(const ond_scene *o, const long double *theta, long double *C)
{
  long double R[9], S[9];
  int d = o->dim, n = 2 * d, a, b;
  ond_rs(o, theta, R, S, NULL);
  for (a = 0; a < n * n; a++)
    C[a] = 0;
  for (a = 0; a < d; a++) {
    C[a * n + d + a] = 1;
    for (b = 0; b < d; b++) {
      C[(d + a) * n + b] = S[a * d + b];
      C[(d + a) * n + d + b] = -R[a * d + b];
    }
  }
  return n;
}

/* Eigen-decomposition of a symmetric n x n (n <= 3) matrix by cyclic Jacobi
 * rotations in long double: ev ascending, columns of Q the eigenvectors
 * (Q row-major, Q[i*n + k] component i of vector k).  Converges
 * quadratically; 50 sweeps are far more than a 3 x 3 needs. */
static inline void ond_symeig(int n, const long double *A, long double *ev, long double *Q)
{
  long double a[9];
  int i, j, k, sweep;
  /* cppcheck-suppress uninitvar ; the callers fill n x n entries in loops */
  memcpy(a, A, (size_t)(n * n) * sizeof(long double));
  for (i = 0; i < n * n; i++)
    Q[i] = (i % (n + 1) == 0) ? 1.0L : 0.0L;
  for (sweep = 0; sweep < 50; sweep++) {
    long double off = 0;
    for (i = 0; i < n; i++)
      for (j = i + 1; j < n; j++)
        off += a[i * n + j] * a[i * n + j];
    if (off == 0)
      break;
    for (i = 0; i < n; i++)
      for (j = i + 1; j < n; j++) {
        long double apq = a[i * n + j], th, tt, c, s;
        if (apq == 0)
          continue;
        th = (a[j * n + j] - a[i * n + i]) / (2 * apq);
        tt = (th >= 0 ? 1.0L : -1.0L) / (fabsl(th) + sqrtl(th * th + 1));
        c = 1 / sqrtl(tt * tt + 1);
        s = tt * c;
        for (k = 0; k < n; k++) { /* columns i, j */
          long double aki = a[k * n + i], akj = a[k * n + j];
          a[k * n + i] = c * aki - s * akj;
          a[k * n + j] = s * aki + c * akj;
        }
        for (k = 0; k < n; k++) { /* rows i, j */
          long double aik = a[i * n + k], ajk = a[j * n + k];
          a[i * n + k] = c * aik - s * ajk;
          a[j * n + k] = s * aik + c * ajk;
        }
        for (k = 0; k < n; k++) {
          long double qki = Q[k * n + i], qkj = Q[k * n + j];
          Q[k * n + i] = c * qki - s * qkj;
          Q[k * n + j] = s * qki + c * qkj;
        }
      }
  }
  for (i = 0; i < n; i++)
    ev[i] = a[i * n + i];
  /* sort ascending, with the vectors */
  for (i = 0; i < n; i++)
    for (j = i + 1; j < n; j++)
      if (ev[j] < ev[i]) {
        long double t = ev[i];
        ev[i] = ev[j];
        ev[j] = t;
        for (k = 0; k < n; k++) {
          t = Q[k * n + i];
          Q[k * n + i] = Q[k * n + j];
          Q[k * n + j] = t;
        }
      }
}

/* The ND criterion (THEORY-ND section 8 item 2, analysis.h): the largest
 * eigenvalue of (c_T sigma/4) T(K) over the zone-boundary modes K != 0 with
 * 2K in the reciprocal lattice, K = sum_i n_i b_i/2, n_i in {0, 1}.  There
 * k.x_j = pi (n . m_j) exactly, so 1 - cos is 0 or 2 by parity, in
 * integers.  In 1D: c_T sigma sum over odd j > 0 of W''_j.  The K that
 * attains it is returned in theta units if Kout is not NULL. */
static inline long double ond_criterion(const ond_scene *o, long double *Kout)
{
  long double b[3][3], best = -HUGE_VALL;
  int nk = ond_reciprocal(o->L, b), mask, d = o->dim;
  for (mask = 1; mask < (1 << nk); mask++) {
    long double T[9], ev[3], Q[9], K[3] = {0, 0, 0};
    int j, a, c, i;
    for (a = 0; a < 9; a++)
      T[a] = 0;
    for (i = 0; i < nk; i++)
      if ((mask >> i) & 1)
        for (a = 0; a < d; a++)
          K[a] += b[i][a] / 2;
    for (j = 0; j < o->n; j++) {
      const ond_nb *e = &o->nb[j];
      int par = 0;
      long double xh[3];
      for (i = 0; i < nk; i++)
        if ((mask >> i) & 1)
          par += e->m[i];
      if ((par % 2 + 2) % 2 == 0)
        continue;
      for (a = 0; a < d; a++)
        xh[a] = e->x[a] * o->dx / e->r;
      for (a = 0; a < d; a++)
        for (c = 0; c < d; c++)
          T[a * d + c] += 2 * (e->w2 * xh[a] * xh[c] +
                               e->w1 / e->r * ((a == c ? 1.0L : 0.0L) - xh[a] * xh[c]));
    }
    for (a = 0; a < d * d; a++)
      T[a] *= o->cT * o->sigma / 4;
    ond_symeig(d, T, ev, Q);
    if (ev[d - 1] > best) {
      best = ev[d - 1];
      if (Kout)
        for (a = 0; a < d; a++)
          Kout[a] = K[a];
    }
  }
  return best;
}

/* Roots of lambda^2 - 2B lambda + C for one mode (s, r), s = restoring
 * eigenvalue, by the cancellation-free rewrite mu = lambda - 1,
 * mu^2 - 2 beta mu - s dt^2 = 0, beta = (s dt^2 - r dt)/2 (paper A.50):
 * re, im of both roots, the larger modulus first. */
static inline void ond_mode_roots(long double s, long double r, long double dt, long double re[2],
                                  long double im[2])
{
  long double sdt2 = s * dt * dt, beta = 0.5L * (sdt2 - r * dt), D = beta * beta + sdt2;
  if (D >= 0) {
    long double q = sqrtl(D), big = beta >= 0 ? beta + q : beta - q;
    long double small = big != 0 ? -sdt2 / big : 0;
    re[0] = 1 + big;
    re[1] = 1 + small;
    im[0] = im[1] = 0;
    if (fabsl(re[1]) > fabsl(re[0])) {
      long double t = re[0];
      re[0] = re[1];
      re[1] = t;
    }
  } else {
    re[0] = re[1] = 1 + beta;
    im[0] = sqrtl(-D);
    im[1] = -sqrtl(-D);
  }
}

/* Joint eigen-decomposition of commuting S and R (symmetric): the
 * eigenvectors of S + gamma R with an irrational gamma scaled to the norms
 * (so degenerate eigenvalues of S are split by R where R splits them), and
 * the Rayleigh quotients s_i, r_i.  Returns the largest off-diagonal
 * residual |e_i.S.e_k|, |e_i.R.e_k| (i != k) relative to the norms, which is
 * round-off exactly when S and R commute. */
static inline long double ond_joint_modes(int d, const long double *S, const long double *R,
                                          long double *s, long double *r, long double *Q)
{
  long double C[9], ev[3], ns = 0, nr = 0, gam, res = 0;
  int a, b, i, k;
  for (a = 0; a < d * d; a++) {
    ns += S[a] * S[a];
    nr += R[a] * R[a];
  }
  ns = sqrtl(ns);
  nr = sqrtl(nr);
  gam = nr > 0 ? 0.7548776662466927L * ns / nr : 0;
  if (ns == 0)
    gam = 1;
  for (a = 0; a < d * d; a++)
    C[a] = S[a] + gam * R[a];
  ond_symeig(d, C, ev, Q);
  for (i = 0; i < d; i++)
    for (k = 0; k < d; k++) {
      long double vs = 0, vr = 0;
      for (a = 0; a < d; a++)
        for (b = 0; b < d; b++) {
          vs += Q[a * d + i] * S[a * d + b] * Q[b * d + k];
          vr += Q[a * d + i] * R[a * d + b] * Q[b * d + k];
        }
      if (i == k) {
        s[i] = vs;
        r[i] = vr;
      } else {
        long double e1 = ns > 0 ? fabsl(vs) / ns : 0, e2 = nr > 0 ? fabsl(vr) / nr : 0;
        if (e1 > res)
          res = e1;
        if (e2 > res)
          res = e2;
      }
    }
  return res;
}

/* Eigenvalues of the amplification matrix where S and R commute (R = 0, or
 * a symmetry line; the caller checks the residual of ond_joint_modes): the
 * roots of each mode's quadratic, plus lambda = 1 for continuity, sorted by
 * decreasing modulus, then real part, then imaginary part (analysis.h's
 * order).  Returns their number. */
static inline int ond_eig_commuting(const ond_scene *o, const long double *theta, long double *re,
                                    long double *im, long double *resid)
{
  long double R[9] = {0}, S[9] = {0}, s[3], r[3], Q[9], res;
  int d = o->dim, n = 0, i, j;
  ond_rs(o, theta, R, S, NULL);
  res = ond_joint_modes(d, S, R, s, r, Q);
  if (resid)
    *resid = res;
  for (i = 0; i < d; i++) {
    ond_mode_roots(s[i], r[i], o->dt, &re[n], &im[n]);
    n += 2;
  }
  if (o->density == SPHSTAB_DENSITY_CONTINUITY) {
    re[n] = 1;
    im[n] = 0;
    n++;
  }
  for (i = 0; i < n; i++)
    for (j = i + 1; j < n; j++) {
      long double mi = re[i] * re[i] + im[i] * im[i], mj = re[j] * re[j] + im[j] * im[j];
      int swap = mj > mi || (mj == mi && (re[j] > re[i] || (re[j] == re[i] && im[j] > im[i])));
      if (swap) {
        long double t = re[i];
        re[i] = re[j];
        re[j] = t;
        t = im[i];
        im[i] = im[j];
        im[j] = t;
      }
    }
  return n;
}

/* The per-mode dt limit where S and R commute: min over modes of
 * 4/(r_i + sqrt(r_i^2 - 4 s_i)) (Jury), 0 if some s_i > zero (unstable for
 * every dt), no limit (HUGE_VALL) from a mode with |s_i| <= zero and
 * r_i = 0 (a zero mode); s_i in (0, zero] counts as 0.  zero is the
 * round-off threshold, e.g. 1e-12 max(|S|, c^2/dx^2) (THEORY-ND section 4). */
static inline long double ond_dt_limit_commuting(int d, const long double *s, const long double *r,
                                                 long double zero)
{
  long double best = HUGE_VALL;
  int i;
  for (i = 0; i < d; i++) {
    long double lim, si = s[i] > 0 ? 0 : s[i];
    if (s[i] > zero)
      return 0;
    if (fabsl(s[i]) <= zero && r[i] == 0)
      continue;
    lim = 4 / (r[i] + sqrtl(r[i] * r[i] - 4 * si));
    if (lim < best)
      best = lim;
  }
  return best;
}

/* Longitudinal and transverse omega^2 at theta along a direction where k is
 * an eigenvector of S (a symmetry line): omega_L^2 = -khat.S.khat, and the
 * eigenvalues -s of S in the plane perpendicular to k (ascending omega^2;
 * wT[0] the smaller).  Returns the residual |S khat - (khat.S.khat) khat| /
 * |S|, zero to round-off exactly on a symmetry line. */
static inline long double ond_omega2(const ond_scene *o, const long double *theta, long double *wL,
                                     long double wT[2])
{
  long double R[9], S[9], kh[3] = {0, 0, 0}, nk = 0, sl = 0, Sk[3], res = 0, ns = 0;
  long double ev[3], Q[9];
  int d = o->dim, a, b, i, best = 0;
  ond_rs(o, theta, R, S, NULL);
  for (a = 0; a < d; a++)
    nk += theta[a] * theta[a];
  nk = sqrtl(nk);
  for (a = 0; a < d; a++)
    kh[a] = theta[a] / nk;
  for (a = 0; a < d; a++) {
    Sk[a] = 0;
    for (b = 0; b < d; b++) {
      Sk[a] += S[a * d + b] * kh[b];
      ns += S[a * d + b] * S[a * d + b];
    }
    sl += kh[a] * Sk[a];
  }
  for (a = 0; a < d; a++)
    res += (Sk[a] - sl * kh[a]) * (Sk[a] - sl * kh[a]);
  *wL = -sl;
  /* The transverse ones: the eigenvectors of S other than the one most
   * aligned with k. */
  ond_symeig(d, S, ev, Q);
  {
    long double bestdot = -1;
    for (i = 0; i < d; i++) {
      long double dot = 0;
      for (a = 0; a < d; a++)
        dot += Q[a * d + i] * kh[a];
      if (fabsl(dot) > bestdot) {
        bestdot = fabsl(dot);
        best = i;
      }
    }
  }
  {
    int nt = 0;
    wT[0] = wT[1] = 0;
    for (i = d - 1; i >= 0; i--) /* ev ascending: -ev descending, so go down */
      if (i != best && nt < 2)
        wT[nt++] = -ev[i];
  }
  return ns > 0 ? sqrtl(res / ns) : 0;
}

#endif
