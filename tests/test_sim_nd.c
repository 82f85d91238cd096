/* test_sim_nd.c: the 2D/3D integrator without the analysis: boxes, validation, waves, uniform state, momentum conservation. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "nd_harness.h"

static const struct {
  sphstab_lattice l;
  int dim;
  size_t nbasis;
  double cell[3]; /* conventional cell edges / dx */
} lats[] = {
    {SPHSTAB_LATTICE_SQUARE, 2, 1, {1.0, 1.0, 0}},
    {SPHSTAB_LATTICE_HEXAGONAL, 2, 2, {1.0, 1.7320508075688772, 0}},
    {SPHSTAB_LATTICE_CUBIC, 3, 1, {1.0, 1.0, 1.0}},
    {SPHSTAB_LATTICE_BCC, 3, 2, {1.1547005383792515, 1.1547005383792515, 1.1547005383792515}},
    {SPHSTAB_LATTICE_FCC, 3, 4, {1.4142135623730951, 1.4142135623730951, 1.4142135623730951}},
};
#define NLAT (sizeof lats / sizeof lats[0])

/* A 2D/3D scene of lattice i (cubic kernel, h/dx = 1.3, summation,
 * symmetric form, high-entropy numbers). */
static sphstab_params scene_h(size_t i, double strain, double h_over_dx)
{
  ndh_case cs;
  if (ndh_setup(&cs, sphstab_kernel_find("cubic"), lats[i].dim, lats[i].l, h_over_dx, strain, 0.0,
                SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 2) != SPHSTAB_OK) {
    printf("FAIL: setup of lattice %zu\n", i);
    exit(1);
  }
  return cs.p;
}

static sphstab_params scene(size_t i, double strain) { return scene_h(i, strain, 1.3); }

/* Boxes: n^dim conventional cells, the particle count, the edges, and every
 * particle's nearest neighbour at dx (the table's convention). */
static void test_boxes(void)
{
  size_t i;
  test_begin("2D/3D boxes: count n^d x basis, edges n x cell, nearest neighbours at dx");
  for (i = 0; i < NLAT; i++) {
    sphstab_params p = scene(i, 0.0);
    size_t n = ndh_cells(&p, 2), N, j, a, d = (size_t)p.dim, want = lats[i].nbasis;
    sphstab_sim *sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, NULL);
    double L[3], *X, nn = HUGE_VAL;
    for (a = 0; a < d; a++)
      want *= n;
    check_true(sim != NULL, "lattice %zu allocates with n = %zu", i, n);
    if (sim == NULL)
      continue;
    N = sphstab_sim_size(sim);
    check_true(N == want && sphstab_sim_dim(sim) == d, "count %zu (want %zu)", N, want);
    sphstab_sim_box(sim, L);
    for (a = 0; a < d; a++)
      check_rel(L[a], (double)n * lats[i].cell[a] * p.dx, 2 * DBL_EPSILON, "edge %zu", a);
    X = (double *)malloc(N * d * sizeof *X);
    sphstab_sim_sites(sim, X);
    for (j = 1; j < N; j++) {
      double r2 = 0;
      for (a = 0; a < d; a++) {
        double x = X[j * d + a] - X[a];
        x -= L[a] * nearbyint(x / L[a]);
        r2 += x * x;
      }
      nn = fmin(nn, sqrt(r2));
    }
    check_rel(nn, p.dx, 8 * DBL_EPSILON, "lattice %zu: nearest neighbour", i);
    free(X);
    sphstab_sim_free(sim);
  }
  test_end();
}

/* What 2D/3D refuses: a box whose half edge does not hold kappa h + dx/4
 * (EDOM), fixed ends and the neighbour density (ENOTSUP: 1D
 * constructions), the 1D-only calls (ENOTSUP). */
static void test_validation(void)
{
  size_t i;
  test_begin("2D/3D validation: box too small EDOM, fixed ends / neighbour density / 1D calls ENOTSUP");
  for (i = 0; i < NLAT; i++) {
    sphstab_params p = scene(i, -0.01);
    size_t n = ndh_cells(&p, 1), nb = 0;
    double out[4], c, s;
    int st = -1;
    sphstab_sim *sim;
    check_true(sphstab_sim_alloc(&p, n - 1, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_EDOM,
               "lattice %zu: n = %zu too small (%s)", i, n - 1, sphstab_strerror(st));
    check_true(sphstab_sim_alloc(&p, 0, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_EDOM, "n = 0");
    check_true(sphstab_sim_alloc(&p, n, SPHSTAB_FIXED_ENDS, &st) == NULL && st == SPHSTAB_ENOTSUP,
               "fixed ends");
    p.density = SPHSTAB_DENSITY_NEIGHBOUR;
    check_true(sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_ENOTSUP,
               "neighbour density");
    p.density = SPHSTAB_DENSITY_SUMMATION;
    p.lattice = lats[i].dim == 2 ? SPHSTAB_LATTICE_CUBIC : SPHSTAB_LATTICE_SQUARE;
    check_true(sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_EINVAL,
               "a lattice of another dimension");
    p.lattice = lats[i].l;
    sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, &st);
    check_int(st, SPHSTAB_OK, "n = %zu fits", n);
    if (sim == NULL)
      continue;
    check_int(sphstab_sim_kick(sim, 0, 1.0), SPHSTAB_ENOTSUP, "kick");
    check_int(sphstab_sim_add_mode(sim, 1, 1.0, 0, SPHSTAB_FIELD_POSITION), SPHSTAB_ENOTSUP, "add_mode");
    check_int(sphstab_sim_mode_amplitude(sim, 1, SPHSTAB_FIELD_POSITION, &c, &s), SPHSTAB_ENOTSUP,
              "mode_amplitude");
    check_int(sphstab_sim_record(sim, 3, SPHSTAB_RECORD_MODE_POSITION, 1, out, &nb), SPHSTAB_ENOTSUP,
              "record");
    check_true(isnan(sphstab_sim_momentum(sim)), "scalar momentum is 1D");
    check_int(sphstab_sim_set_density(sim, out), SPHSTAB_ENOTSUP, "set_density without continuity");
    sphstab_sim_free(sim);
  }
  test_end();
}

/* Waves: add_wave then wave_amplitude returns (A cos p, -A sin p) on every
 * lattice, for an oblique wave with a non-axis e and negative indices;
 * waves of other k project to zero; a self-conjugate wave has s = 0.
 * Tolerances: sums of N products of order 1, a few hundred eps. */
static void test_waves(void)
{
  size_t i;
  test_begin("waves: add_wave / wave_amplitude round trip, orthogonality, self-conjugate waves");
  for (i = 0; i < NLAT; i++) {
    sphstab_params p = scene(i, 0.0);
    size_t n = ndh_cells(&p, 2);
    sphstab_sim *sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, NULL);
    long k1[3] = {1, -2, 3}, k2[3] = {2, 1, -1}, kz[3] = {(long)n, 0, 0};
    double e[3] = {0.36, -0.8, 0.48}, c, s, A = 2.3e-4, ph = 0.977, tol = 512 * DBL_EPSILON * A;
    if (lats[i].l == SPHSTAB_LATTICE_SQUARE || lats[i].l == SPHSTAB_LATTICE_CUBIC)
      kz[0] = (long)n / 2; /* (pi/dx, 0, 0): sin(k.X) = 0 on every site */
    check_int(sphstab_sim_add_wave(sim, k1, e, A, ph, SPHSTAB_FIELD_POSITION), SPHSTAB_OK, "add");
    check_int(sphstab_sim_wave_amplitude(sim, k1, e, SPHSTAB_FIELD_POSITION, &c, &s), SPHSTAB_OK, "proj");
    check_abs(c, A * cos(ph), tol, "lattice %zu: c", i);
    check_abs(s, -A * sin(ph), tol, "lattice %zu: s", i);
    check_int(sphstab_sim_wave_amplitude(sim, k2, e, SPHSTAB_FIELD_POSITION, &c, &s), SPHSTAB_OK, "proj");
    check_abs(c, 0, tol, "other wave: c");
    check_abs(s, 0, tol, "other wave: s");
    check_int(sphstab_sim_wave_amplitude(sim, k1, e, SPHSTAB_FIELD_VELOCITY, &c, &s), SPHSTAB_OK, "proj");
    check_true(c == 0 && s == 0, "velocity untouched");
    check_int(sphstab_sim_set_state(sim, NULL, NULL), SPHSTAB_OK, "reset");
    check_int(sphstab_sim_add_wave(sim, kz, e, A, 0.3, SPHSTAB_FIELD_VELOCITY), SPHSTAB_OK, "add");
    check_int(sphstab_sim_wave_amplitude(sim, kz, e, SPHSTAB_FIELD_VELOCITY, &c, &s), SPHSTAB_OK, "proj");
    check_abs(c, A * cos(0.3), tol, "self-conjugate: c");
    check_true(s == 0.0, "self-conjugate: s = 0 exactly");
    /* Bad input changes nothing. */
    e[1] = (double)NAN;
    check_int(sphstab_sim_add_wave(sim, k1, e, A, 0, SPHSTAB_FIELD_POSITION), SPHSTAB_EDOM, "NaN e");
    e[0] = e[1] = e[2] = 0;
    check_int(sphstab_sim_add_wave(sim, k1, e, A, 0, SPHSTAB_FIELD_POSITION), SPHSTAB_EDOM, "e = 0");
    check_int(sphstab_sim_add_wave(sim, k1, NULL, A, 0, SPHSTAB_FIELD_POSITION), SPHSTAB_EINVAL, "NULL e");
    check_int(sphstab_sim_add_wave(sim, k1, NULL, A, 0, SPHSTAB_FIELD_DENSITY), SPHSTAB_ENOTSUP,
              "density of summation");
    sphstab_sim_free(sim);
  }
  test_end();
}

/* At rest every particle's summation density equals the lattice sum
 * rho_bar = m (W(0) + sum_j W(|x_j|)) that the integrator uses for
 * continuity (their mean is what nd_harness takes for rho), and a step
 * leaves the state at rest exactly (the forces of a uniform lattice cancel
 * to round-off). */
static void test_uniform(void)
{
  size_t i, j;
  test_begin("uniform state: summation density = the lattice sum on every particle; rest stays rest");
  for (i = 0; i < NLAT; i++) {
    sphstab_params p = scene(i, -0.03);
    size_t n = ndh_cells(&p, 2), N, d = (size_t)p.dim;
    sphstab_sim *sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, NULL), *sc;
    double *rho, c, s, *x, vmax = 0;
    long zero[3] = {0, 0, 0};
    N = sphstab_sim_size(sim);
    rho = (double *)malloc(N * sizeof *rho);
    x = (double *)malloc(2 * N * d * sizeof *x);
    sphstab_sim_get_density(sim, rho);
    p.density = SPHSTAB_DENSITY_CONTINUITY;
    sc = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, NULL);
    sphstab_sim_set_density(sc, rho); /* drho = rho - rho_bar */
    sphstab_sim_wave_amplitude(sc, zero, NULL, SPHSTAB_FIELD_DENSITY, &c, &s);
    for (j = 0; j < N; j++)
      check_rel(rho[j], c, 64 * DBL_EPSILON, "lattice %zu particle %zu", i, j);
    sphstab_sim_step(sim, 3);
    sphstab_sim_get_state(sim, x, x + N * d);
    for (j = 0; j < 2 * N * d; j++)
      vmax = fmax(vmax, fabs(x[j]));
    /* A uniform lattice's force sums cancel to round-off: the velocity
     * after 3 steps is O(eps) of m sigma W'/rho^2 dt ~ 1e-17 here. */
    check_abs(vmax, 0, 1e-14, "lattice %zu: rest stays rest", i);
    free(rho);
    free(x);
    sphstab_sim_free(sim);
    sphstab_sim_free(sc);
  }
  test_end();
}

/* Symmetric form, periodic box, no viscosity: every momentum component is
 * conserved to round-off over 10^4 steps.  The pair forces are exactly
 * antisymmetric, so the only change is the rounding of the per-particle
 * sums: per step about eps x (sum over particles of m |a| dt), a random
 * walk over the steps; the bound 10 eps sqrt(steps) sum_i m |v_i|_max is
 * far above it and far below any real force imbalance (a missing pair or
 * a wrong image is O(1e-3) of sum m |v| per step). */
static void test_momentum(void)
{
  static const size_t pick[] = {1, 4}; /* hexagonal (2D), FCC (3D) */
  size_t ip;
  test_begin("momentum: every component conserved to round-off over 10^4 steps in 2D and 3D");
  for (ip = 0; ip < 2; ip++) {
    size_t i = pick[ip];
    sphstab_params p = scene_h(i, 0.02, 1.0); /* the smallest boxes: 72 and 256 particles */
    size_t n = ndh_cells(&p, 1), N, d = (size_t)p.dim, j, a, step;
    sphstab_sim *sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, NULL);
    double *x, P0[3], P[3], vsum = 0, drift = 0;
    N = sphstab_sim_size(sim);
    x = (double *)malloc(2 * N * d * sizeof *x);
    for (j = 0; j < 2 * N * d; j++) /* xi up to 1e-3 dx, v up to 1e-3 c: deterministic noise */
      x[j] = 1e-3 * sin(1.7 * (double)j * (double)j + 0.3) * (j < N * d ? p.dx : 1.0);
    check_int(sphstab_sim_set_state(sim, x, x + N * d), SPHSTAB_OK, "set_state");
    sphstab_sim_momentum_k(sim, P0);
    for (step = 0; step < 100; step++) {
      check_int(sphstab_sim_step(sim, 100), SPHSTAB_OK, "steps");
      sphstab_sim_get_state(sim, x, x + N * d);
      for (j = 0; j < N * d; j++)
        vsum = fmax(vsum, p.mass * fabs(x[N * d + j]) * (double)N);
      sphstab_sim_momentum_k(sim, P);
      for (a = 0; a < d; a++)
        drift = fmax(drift, fabs(P[a] - P0[a]));
    }
    check_abs(drift, 0, 10 * DBL_EPSILON * 100 * vsum, "lattice %zu: momentum drift (scale %g)", i, vsum);
    printf("  %s: |P - P0| max %.3g over 10^4 steps (scale N m |v|max %.3g), %zu rebuilds\n",
           i == 1 ? "hexagonal" : "fcc", drift, vsum, sphstab_sim_rebuilds(sim));
    free(x);
    sphstab_sim_free(sim);
  }
  test_end();
}

int main(void)
{
  test_boxes();
  test_validation();
  test_waves();
  test_uniform();
  test_momentum();
  return check_summary();
}
