/* nd_harness.h: the integrator's one-step Jacobian on a plane wave, generic over dim (1D, 2D, 3D), for tests/nd_*.c and tests/test_sim_nd1d.c. */
#ifndef SPHSTAB_ND_HARNESS_H
#define SPHSTAB_ND_HARNESS_H

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * THEORY-ND section 5, as docs/theory.md states it: perturb one state
 * component at a time by eps cos(k.X) (u by eps dx e_a, v by eps c e_a) or
 * the density by -eps rho sin(k.X) (zeta = eps rho), take one step, project
 * the new u and v on e_b cos(k.X) and the new density on -sin(k.X)
 * (sphstab_sim_wave_amplitude), and difference centrally.  The column is
 * the Richardson combination 2 J(eps) - J(2 eps) with eps = 5e-8, as the
 * 1D test does: where a neighbour sits on a kink of f''' or on the support
 * edge the central difference has an O(eps) error that it removes; what is
 * left is round-off, about 1e-16 / eps of the background terms.  Where the
 * wave is self-conjugate (sin(k.X) = 0 on every site) the density column
 * cannot be excited (t = 0 there) and is the identity, as the analysis has
 * it.  The leak is the largest part of the response that is not the
 * projected wave (any sin part of u, v, any cos part of rho, any other
 * wave), relative to the perturbation.
 */

typedef struct {
  sphstab_params p;
  size_t n;     /* cells per side (particles in 1D) */
  long nw[3];   /* the wave, k_a = 2 pi nw[a] / box_a */
  double c;     /* sound speed of the uniform state */
  double rho;   /* uniform density (the summation value) */
} ndh_case;

/* The smallest even n (a multiple of `mult`) whose box holds the reach
 * kappa h + dx/4 in less than half of every edge (lib/kernel/lattice.h's cells:
 * square 1 x 1, hexagonal 1 x sqrt 3, cubic 1, BCC 2/sqrt 3, FCC sqrt 2). */
static inline size_t ndh_cells(const sphstab_params *p, size_t mult)
{
  static const double minedge[SPHSTAB_LATTICE_COUNT] = {
      [SPHSTAB_LATTICE_CHAIN] = 1.0,  [SPHSTAB_LATTICE_SQUARE] = 1.0,
      [SPHSTAB_LATTICE_HEXAGONAL] = 1.0, [SPHSTAB_LATTICE_CUBIC] = 1.0,
      [SPHSTAB_LATTICE_BCC] = 1.1547005383792515, [SPHSTAB_LATTICE_FCC] = 1.4142135623730951};
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_get(0);
  sphstab_lattice l = p->lattice != SPHSTAB_LATTICE_DEFAULT ? p->lattice
                      : p->dim == 1                          ? SPHSTAB_LATTICE_CHAIN
                      : p->dim == 2                          ? SPHSTAB_LATTICE_SQUARE
                                                             : SPHSTAB_LATTICE_CUBIC;
  double reach = sphstab_kernel_support(k) * p->h + 0.25 * p->dx;
  size_t n = mult;
  /* 1D: sphstab_sim_alloc's chain rule L > 2 (kappa h + dx/4) + dx. */
  double extra = l == SPHSTAB_LATTICE_CHAIN ? p->dx : 0.0;
  while (!(2.0 * reach + extra < (double)n * minedge[l] * p->dx))
    n += mult;
  return n;
}

/* A scene with high-entropy numbers (dx 0.731, mass 1.37, K 2.385) at
 * volume strain eta = 1 - rho0/rho of the integrator's own uniform density
 * (negative: tension); dt = 0.3 dx / c0. */
static inline int ndh_setup(ndh_case *cs, const sphstab_kernel *k, int dim, sphstab_lattice lat,
                            double h_over_dx, double strain, double alpha, sphstab_form f,
                            sphstab_density d, size_t mult)
{
  sphstab_params *p = &cs->p;
  sphstab_sim *sim;
  long zero[3] = {0, 0, 0};
  double c, s;
  int st;
  sphstab_params_init(p);
  p->kernel = k;
  p->dim = dim;
  p->lattice = lat;
  p->dx = 0.731;
  p->h = h_over_dx * p->dx;
  p->mass = 1.37;
  p->bulk_modulus = 2.385;
  p->alpha = alpha;
  p->epsilon = alpha > 0 ? 0.01 : 0.0;
  p->form = f;
  p->density = d;
  p->rho0 = 1.0;
  p->dt = 1.0;
  cs->n = ndh_cells(p, mult);
  sim = sphstab_sim_alloc(p, cs->n, SPHSTAB_PERIODIC, &st);
  if (sim == NULL)
    return st;
  /* The uniform density: the mean of the summation density at rest. */
  if (d == SPHSTAB_DENSITY_CONTINUITY) {
    st = sphstab_sim_wave_amplitude(sim, zero, NULL, SPHSTAB_FIELD_DENSITY, &c, &s);
  } else {
    double *rho = (double *)malloc(sphstab_sim_size(sim) * sizeof *rho);
    size_t i;
    st = rho ? sphstab_sim_get_density(sim, rho) : SPHSTAB_ENOMEM;
    c = 0.0;
    for (i = 0; rho && i < sphstab_sim_size(sim); i++)
      c += rho[i];
    c /= (double)sphstab_sim_size(sim);
    free(rho);
  }
  sphstab_sim_free(sim);
  if (st != SPHSTAB_OK)
    return st;
  cs->rho = c;
  p->rho0 = c * (1.0 - strain);
  cs->c = sqrt(p->bulk_modulus * p->rho0) / c;
  p->dt = 0.3 * p->dx / sqrt(p->bulk_modulus / p->rho0);
  return SPHSTAB_OK;
}

/* theta_a = k_a dx of the case's wave. */
static inline void ndh_theta(const ndh_case *cs, const sphstab_sim *sim, double *theta)
{
  double L[3];
  size_t a;
  sphstab_sim_box(sim, L);
  for (a = 0; a < (size_t)cs->p.dim; a++)
    theta[a] = 2.0 * M_PI * (double)cs->nw[a] * cs->p.dx / L[a];
}

/* 1 if sin(k.X) vanishes on every site (checked through the projection of
 * a pure sin wave, which is then zero). */
static inline int ndh_self_conjugate(sphstab_sim *sim, const ndh_case *cs)
{
  double e[3] = {1, 0, 0}, c, s, w[3] = {1, 0, 0};
  sphstab_sim_set_state(sim, NULL, NULL);
  sphstab_sim_add_wave(sim, cs->nw, e, 1.0, -M_PI / 2, SPHSTAB_FIELD_POSITION);
  sphstab_sim_wave_amplitude(sim, cs->nw, w, SPHSTAB_FIELD_POSITION, &c, &s);
  sphstab_sim_set_state(sim, NULL, NULL);
  return s == 0.0;
}

/* The response of one step to a perturbation of component col by a:
 * out[0..m) in the basis (v[dim], u[dim], zeta); leak: the largest
 * residual of the fields after the projected wave, absolute. */
static inline int ndh_response(sphstab_sim *sim, const ndh_case *cs, size_t m, size_t col, double a,
                               double *out, double *leak, double *work)
{
  size_t d = (size_t)cs->p.dim, N = sphstab_sim_size(sim), i, b;
  double e[3] = {0, 0, 0}, c, s, *x = work, *v = work + N * d, *X = work + 2 * N * d;
  double L[3], kk[3];
  int st = sphstab_sim_set_state(sim, NULL, NULL);
  if (st != SPHSTAB_OK)
    return st;
  if (col < 2 * d) {
    e[col % d] = 1.0;
    st = sphstab_sim_add_wave(sim, cs->nw, e, col < d ? a * cs->c : a * cs->p.dx, 0.0,
                              col < d ? SPHSTAB_FIELD_VELOCITY : SPHSTAB_FIELD_POSITION);
  } else {
    st = sphstab_sim_add_wave(sim, cs->nw, NULL, a * cs->rho, M_PI / 2, SPHSTAB_FIELD_DENSITY);
  }
  if (st != SPHSTAB_OK)
    return st;
  if ((st = sphstab_sim_step(sim, 1)) != SPHSTAB_OK)
    return st;
  for (b = 0; b < m; b++) {
    double eb[3] = {0, 0, 0};
    if (b < 2 * d) {
      eb[b % d] = 1.0;
      st = sphstab_sim_wave_amplitude(sim, cs->nw, eb,
                                      b < d ? SPHSTAB_FIELD_VELOCITY : SPHSTAB_FIELD_POSITION, &c, &s);
      out[b] = c;
    } else {
      st = sphstab_sim_wave_amplitude(sim, cs->nw, NULL, SPHSTAB_FIELD_DENSITY, &c, &s);
      out[b] = -s;
    }
    if (st != SPHSTAB_OK)
      return st;
  }
  /* The leak: u and v minus their cos(k.X) parts. */
  sphstab_sim_get_state(sim, x, v);
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (b = 0; b < d; b++)
    kk[b] = 2.0 * M_PI * (double)cs->nw[b] / L[b];
  *leak = 0.0;
  for (i = 0; i < N; i++) {
    double ph = 0.0;
    for (b = 0; b < d; b++)
      ph += kk[b] * X[i * d + b];
    for (b = 0; b < d; b++) {
      *leak = fmax(*leak, fabs(v[i * d + b] - out[b] * cos(ph)) / cs->c);
      *leak = fmax(*leak, fabs(x[i * d + b] - out[d + b] * cos(ph)) / cs->p.dx);
    }
  }
  return SPHSTAB_OK;
}

/* The one-step Jacobian J (m x m, row-major) at eps; *leak the largest
 * leak relative to eps. */
static inline int ndh_jacobian_eps(sphstab_sim *sim, const ndh_case *cs, size_t m, int selfconj,
                                   double eps, double *J, double *leak, double *work)
{
  size_t col, i, d = (size_t)cs->p.dim;
  double up[7], um[7], lp, lm;
  int st;
  *leak = 0.0;
  for (col = 0; col < m; col++) {
    double scale = col < d ? cs->c : col < 2 * d ? cs->p.dx : cs->rho;
    if (col == 2 * d && selfconj) {
      for (i = 0; i < m; i++)
        J[i * m + col] = i == col ? 1.0 : 0.0;
      continue;
    }
    if ((st = ndh_response(sim, cs, m, col, eps, up, &lp, work)) != SPHSTAB_OK ||
        (st = ndh_response(sim, cs, m, col, -eps, um, &lm, work)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < m; i++)
      J[i * m + col] = (up[i] - um[i]) / (2.0 * eps * scale);
    *leak = fmax(*leak, fmax(lp, lm) / eps);
  }
  return SPHSTAB_OK;
}

/* The Richardson Jacobian 2 J(eps) - J(2 eps) with eps = 5e-8. */
static inline int ndh_jacobian(sphstab_sim *sim, const ndh_case *cs, size_t m, double *J,
                               double *leak)
{
  size_t N = sphstab_sim_size(sim), d = (size_t)cs->p.dim, i;
  double J2[49], l2, *work = (double *)malloc(3 * N * d * sizeof *work);
  int st, sc;
  if (work == NULL)
    return SPHSTAB_ENOMEM;
  sc = ndh_self_conjugate(sim, cs);
  st = ndh_jacobian_eps(sim, cs, m, sc, 5e-8, J, leak, work);
  if (st == SPHSTAB_OK)
    st = ndh_jacobian_eps(sim, cs, m, sc, 1e-7, J2, &l2, work);
  for (i = 0; st == SPHSTAB_OK && i < m * m; i++)
    J[i] = 2.0 * J[i] - J2[i];
  free(work);
  return st;
}

/* 1 if some site sits exactly (to 1e-12) on the support edge kappa h as
 * seen from site 0 (minimum image): there the response of that pair is not
 * linear (W, W' or W'' jump; the projection averages the two sides, as the
 * analysis does, but the rest of the response leaks into other waves). */
static inline int ndh_on_edge(const sphstab_sim *sim, const ndh_case *cs)
{
  size_t d = (size_t)cs->p.dim, N = sphstab_sim_size(sim), i, a;
  double L[3], kh = sphstab_kernel_support(cs->p.kernel) * cs->p.h, *X;
  int edge = 0;
  X = (double *)malloc(N * d * sizeof *X);
  if (X == NULL)
    return 1;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (i = 1; i < N && !edge; i++) {
    double r2 = 0.0;
    for (a = 0; a < d; a++) {
      double x = X[i * d + a] - X[a];
      x -= L[a] * nearbyint(x / L[a]);
      r2 += x * x;
    }
    edge = fabs(sqrt(r2) - kh) <= 1e-12 * kh;
  }
  free(X);
  return edge;
}

/* max |J - A| / ||A||_inf. */
static inline double ndh_error(const double *J, const double *A, size_t m)
{
  size_t i, j;
  double err = 0.0, norm = 0.0;
  for (i = 0; i < m; i++) {
    double row = 0.0;
    for (j = 0; j < m; j++) {
      row += fabs(A[i * m + j]);
      err = fmax(err, fabs(J[i * m + j] - A[i * m + j]));
    }
    norm = fmax(norm, row);
  }
  return err / norm;
}

/* The eigenvalue of largest modulus of A (m x m, m <= SPHSTAB_MAX_ORDER)
 * and its eigenvector (real and imaginary parts), by LAPACKE's dgeev; 0 if
 * it fails.  For the growth tests' starting states. */
static inline int ndh_leading(const double *A, size_t m, double *lre, double *lim, double *vre,
                              double *vim)
{
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER],
      vr[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
  size_t i, b = 0;
  if (m > SPHSTAB_MAX_ORDER)
    return 0;
  memcpy(a, A, m * m * sizeof *a);
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', (lapack_int)m, a, (lapack_int)m, re, im, NULL, 1,
                    vr, (lapack_int)m) != 0)
    return 0;
  for (i = 1; i < m; i++)
    if (hypot(re[i], im[i]) > hypot(re[b], im[b]) * (1 + 1e-12))
      b = i;
  if (im[b] < 0 && b > 0)
    b--; /* the pair's first member holds (Re, Im) in columns b, b + 1 */
  *lre = re[b];
  *lim = im[b];
  for (i = 0; i < m; i++) {
    vre[i] = vr[i * m + b];
    vim[i] = im[b] != 0 ? vr[i * m + b + 1] : 0.0;
  }
  return 1;
}

/* The fastest growth rate of sc over every wave of cs's box: k = 2 pi n /
 * L with |n_a| up to the box's sites per axis in 2D/3D (the whole zone),
 * n = 0..N/2 on a chain of N (the rest are the same modes by symmetry);
 * HUGE_VAL if the box cannot be built. */
static inline double ndh_box_max_rate(const ndh_case *cs, sphstab_scene *sc)
{
  sphstab_sim *sim = sphstab_sim_alloc(&cs->p, cs->n, SPHSTAB_PERIODIC, NULL);
  double L[3] = {1, 1, 1}, best = 0.0;
  long nmax[3] = {0, 0, 0}, n[3];
  int a, d = cs->p.dim;
  if (sim == NULL)
    return HUGE_VAL;
  sphstab_sim_box(sim, L);
  sphstab_sim_free(sim);
  for (a = 0; a < d; a++)
    nmax[a] = d == 1 ? (long)cs->n / 2 : (long)(L[a] / cs->p.dx) + 1;
  for (n[0] = d == 1 ? 0 : -nmax[0]; n[0] <= nmax[0]; n[0]++)
    for (n[1] = -nmax[1]; n[1] <= nmax[1]; n[1]++)
      for (n[2] = -nmax[2]; n[2] <= nmax[2]; n[2]++) {
        double th[3], g;
        for (a = 0; a < d; a++)
          th[a] = 2.0 * M_PI * (double)n[a] * cs->p.dx / L[a];
        if (sphstab_growth_rate_k(sc, th, &g) == SPHSTAB_OK && g > best)
          best = g;
      }
  return best;
}

#endif
