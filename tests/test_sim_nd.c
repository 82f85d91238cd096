/* test_sim_nd.c: the 2D/3D integrator without the analysis: boxes, validation, waves, uniform state, a body in vacuum with its held layer, momentum conservation. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cases.h"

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
static sphstab_params scene_kh(size_t i, const char *kernel, double strain, double h_over_dx)
{
  tc_case cs;
  if (tc_setup(&cs, sphstab_kernel_find(kernel), lats[i].dim, lats[i].l, h_over_dx, strain, 0.0,
               SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 2, NULL) != SPHSTAB_OK) {
    printf("FAIL: setup of lattice %zu\n", i);
    exit(1);
  }
  return cs.p;
}

static sphstab_params scene_h(size_t i, double strain, double h_over_dx)
{
  return scene_kh(i, "cubic", strain, h_over_dx);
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
    size_t n = tc_cells(&p, 2), N, j, a, d = (size_t)p.dim, want = lats[i].nbasis;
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
 * (EDOM), a body without a free particle (EDOM), the neighbour density
 * (ENOTSUP: a 1D construction), the 1D-only calls (ENOTSUP). */
static void test_validation(void)
{
  size_t i;
  test_begin("2D/3D validation: box or body too small EDOM, neighbour density / 1D calls ENOTSUP");
  for (i = 0; i < NLAT; i++) {
    sphstab_params p = scene(i, -0.01);
    size_t n = tc_cells(&p, 1), nb = 0;
    double out[4], c, s;
    int st = -1;
    sphstab_sim *sim;
    check_true(sphstab_sim_alloc(&p, n - 1, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_EDOM,
               "lattice %zu: n = %zu too small (%s)", i, n - 1, sphstab_strerror(st));
    check_true(sphstab_sim_alloc(&p, 0, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_EDOM, "n = 0");
    {
      /* A body in vacuum: its minimum size runs, one cell less does not. */
      size_t nb0 = 0;
      check_int(sphstab_sim_min_size(&p, SPHSTAB_FIXED_ENDS, &nb0), SPHSTAB_OK, "body size");
      check_true(sphstab_sim_alloc(&p, nb0 - 1, SPHSTAB_FIXED_ENDS, &st) == NULL &&
                     st == SPHSTAB_EDOM,
                 "body of %zu cells: EDOM", nb0 - 1);
      sim = sphstab_sim_alloc(&p, nb0, SPHSTAB_FIXED_ENDS, &st);
      check_true(sim != NULL, "body of %zu cells (%s)", nb0, sphstab_strerror(st));
      sphstab_sim_free(sim);
    }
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
    size_t n = tc_cells(&p, 2);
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
 * continuity (their mean is what tests/cases.h takes for rho), and a step
 * leaves the state at rest exactly (the forces of a uniform lattice cancel
 * to round-off). */
static void test_uniform(void)
{
  size_t i, j;
  test_begin("uniform state: summation density = the lattice sum on every particle; rest stays rest");
  for (i = 0; i < NLAT; i++) {
    sphstab_params p = scene(i, -0.03);
    size_t n = tc_cells(&p, 2), N, d = (size_t)p.dim;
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

static void body_lists(sphstab_sim *sim, const sphstab_params *p, const double *X, double *xi,
                       size_t il);

/* A body in vacuum (SPHSTAB_FIXED_ENDS): the held layer is every site
 * within kappa h of a face of the sites' bounding box (counted here by
 * brute force), every free particle's summation density is the uniform
 * one (its support lies inside the body) to 64 eps, the body at rest stays
 * at rest (fluid and solid, with a deviatoric prestress), after a kick
 * the held particles keep their positions, densities and stresses while
 * the free ones move, and the body's cell list finds every pair
 * (body_lists: against brute force, some particles outside the box). */
static void test_body(void)
{
  size_t i, j, a;
  test_begin("a body in vacuum: its held layer, the uniform state inside, rest stays rest, held particles kept");
  for (i = 0; i < NLAT; i++) {
    int solid;
    for (solid = 0; solid < 2; solid++) {
      sphstab_params p = scene(i, -0.03);
      size_t n = 0, N, d = (size_t)p.dim, held = 0, want = 0, ns = d == 2 ? 3 : 6;
      sphstab_sim *sim;
      double *X, *rho, *x, *S, lo[3], hi[3], kh, rb = 0.0, vmax = 0.0, moved = 0.0, smax = 0.0;
      if (solid) {
        p.shear_modulus = 0.3 * p.bulk_modulus;
        p.deviatoric_prestress[0] = 0.01;
        p.deviatoric_prestress[4] = -0.004;
        p.deviatoric_prestress[1] = p.deviatoric_prestress[3] = 0.003;
        p.deviatoric_prestress[8] = -0.006;
      }
      check_int(sphstab_sim_min_size(&p, SPHSTAB_FIXED_ENDS, &n), SPHSTAB_OK, "min size");
      n += 2;
      sim = sphstab_sim_alloc(&p, n, SPHSTAB_FIXED_ENDS, NULL);
      check_true(sim != NULL, "lattice %zu: a body of %zu cells", i, n);
      if (sim == NULL)
        continue;
      N = sphstab_sim_size(sim);
      X = (double *)malloc(N * (3 * d + 1 + 2 * ns) * sizeof *X);
      rho = X + N * d;
      x = rho + N;
      S = x + 2 * N * d;
      sphstab_sim_sites(sim, X);
      kh = 2.0 * p.h;
      for (a = 0; a < d; a++) {
        lo[a] = HUGE_VAL;
        hi[a] = -HUGE_VAL;
        for (j = 0; j < N; j++) {
          lo[a] = fmin(lo[a], X[j * d + a]);
          hi[a] = fmax(hi[a], X[j * d + a]);
        }
      }
      for (j = 0; j < N; j++) {
        int h = 0;
        for (a = 0; a < d; a++)
          h |= X[j * d + a] - lo[a] <= kh * (1 + 1e-12) || hi[a] - X[j * d + a] <= kh * (1 + 1e-12);
        want += (size_t)h;
        held += (size_t)sphstab_sim_is_held(sim, j);
        check_true(h == sphstab_sim_is_held(sim, j), "lattice %zu: particle %zu held %d", i, j, h);
      }
      check_true(held == want && held < N, "lattice %zu: %zu held of %zu (want %zu)", i, held, N, want);
      sphstab_sim_get_density(sim, rho);
      for (j = 0; j < N; j++)
        if (sphstab_sim_is_held(sim, j))
          rb = rho[j]; /* held: the uniform density */
      for (j = 0; j < N; j++)
        check_rel(rho[j], rb, 64 * DBL_EPSILON, "lattice %zu: particle %zu's density", i, j);
      sphstab_sim_step(sim, 3);
      sphstab_sim_get_state(sim, x, x + N * d);
      for (j = 0; j < 2 * N * d; j++)
        vmax = fmax(vmax, fabs(x[j]));
      check_abs(vmax, 0, 1e-14, "lattice %zu solid %d: rest stays rest", i, solid);
      /* A kick of the first free particle: 20 steps. */
      for (j = 0; j < N && sphstab_sim_is_held(sim, j); j++)
        ;
      sphstab_sim_get_field(sim, SPHSTAB_FIELD_VELOCITY, x + N * d);
      x[N * d + j * d] += 1e-3;
      check_int(sphstab_sim_set_field(sim, SPHSTAB_FIELD_VELOCITY, x + N * d), SPHSTAB_OK, "kick");
      if (solid)
        sphstab_sim_get_field(sim, SPHSTAB_FIELD_STRESS, S + N * ns);
      sphstab_sim_step(sim, 20);
      sphstab_sim_get_state(sim, x, NULL);
      sphstab_sim_get_density(sim, rho);
      if (solid)
        sphstab_sim_get_field(sim, SPHSTAB_FIELD_STRESS, S);
      for (j = 0; j < N; j++) {
        double u = 0.0;
        for (a = 0; a < d; a++)
          u = fmax(u, fabs(x[j * d + a]));
        if (!sphstab_sim_is_held(sim, j)) {
          moved = fmax(moved, u);
          for (a = 0; solid && a < ns; a++)
            smax = fmax(smax, fabs(S[j * ns + a] - S[N * ns + j * ns + a]));
          continue;
        }
        check_true(u == 0.0 && rho[j] == rb, "lattice %zu: held particle %zu kept", i, j);
        for (a = 0; solid && a < ns; a++)
          check_true(S[j * ns + a] == S[N * ns + j * ns + a], "lattice %zu: held stress kept", i);
      }
      check_true(moved > 1e-5, "lattice %zu: the free particles moved (%g)", i, moved);
      check_true(!solid || smax > 0.0, "lattice %zu: the free stresses changed", i);
      if (!solid)
        body_lists(sim, &p, X, x, i);
      free(X);
      sphstab_sim_free(sim);
    }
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
    size_t n = tc_cells(&p, 1), N, d = (size_t)p.dim, j, a, step;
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

/* The summation density of every particle against an O(N^2) minimum-image
 * sum over all pairs, computed here from sphstab_sim_sites, the
 * displacement and sphstab_kernel_eval (the kernel itself is test_kernels'
 * subject; this checks which pairs the cell list finds and with which
 * image).  The library forms a pair's vector as d0 + (xi_I - xi_J) with d0
 * the minimum image at the list build; the test wraps X + xi directly, so
 * the two distances differ by rounding of the coordinates: |dr| <= 8 eps
 * xmax with xmax = the largest edge plus the largest |xi|.  Each term then
 * differs by at most m |W'| dr plus the kernel's own few eps of W, and the
 * sums' rounding is at most (n + 1) eps sum m W for n terms: the bound
 * tol_i = eps ((n_i + 8) sum m W + 8 xmax sum m |W'|) per particle.  A
 * missing or doubled neighbour, or a wrong image, moves rho_i by m W(r) of
 * that pair, above tol_i for every pair not within ~1e-4 h of the
 * support edge (where W vanishes as (kappa - q)^3).  Returns the worst
 * |rho - brute| / rho; *ratio the worst error / tol_i. */
static double brute_density_b(sphstab_sim *sim, const sphstab_params *p, int periodic,
                              double *ratio);
static double brute_density(sphstab_sim *sim, const sphstab_params *p, double *ratio)
{
  return brute_density_b(sim, p, 1, ratio);
}

/* The same for a periodic box or (periodic 0) a body: no images, and its
 * held particles, at the uniform density by construction, not compared. */
static double brute_density_b(sphstab_sim *sim, const sphstab_params *p, int periodic,
                              double *ratio)
{
  size_t N = sphstab_sim_size(sim), d = sphstab_sim_dim(sim), i, j, a;
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_get(0);
  double *X = (double *)malloc(3 * N * d * sizeof *X), *xi = X + N * d, *rho = X + 2 * N * d;
  double L[3], kh = sphstab_kernel_support(k) * p->h, xmax = 0, worst = 0;
  *ratio = 0;
  if (X == NULL)
    return HUGE_VAL;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  sphstab_sim_get_state(sim, xi, NULL);
  if (sphstab_sim_get_density(sim, rho) != SPHSTAB_OK) {
    free(X);
    return HUGE_VAL;
  }
  {
    double lmax = 0, ximax = 0;
    for (a = 0; a < d; a++)
      lmax = fmax(lmax, L[a]);
    for (i = 0; i < N * d; i++)
      ximax = fmax(ximax, fabs(xi[i]));
    xmax = lmax + ximax;
  }
  for (i = 0; i < N; i++) {
    double s = 0, sw = 0, sdw = 0, e;
    size_t nt = 0;
    for (j = 0; j < N; j++) {
      double r2 = 0, r, w = 0, dw = 0;
      for (a = 0; a < d; a++) {
        double x = (X[i * d + a] + xi[i * d + a]) - (X[j * d + a] + xi[j * d + a]);
        if (periodic)
          x -= L[a] * nearbyint(x / L[a]);
        r2 += x * x;
      }
      r = sqrt(r2);
      if (!(r < kh))
        continue;
      sphstab_kernel_eval(k, p->dim, r, p->h, &w, &dw, NULL);
      s += p->mass * w;
      sw += p->mass * fabs(w);
      sdw += p->mass * fabs(dw);
      nt++;
    }
    if (!periodic && sphstab_sim_is_held(sim, i))
      continue;
    e = fabs(rho[i] - s);
    worst = fmax(worst, e / s);
    *ratio = fmax(*ratio, e / (DBL_EPSILON * ((double)(nt + 8) * sw + 8 * xmax * sdw)));
  }
  free(X);
  return worst;
}

/* Smallest pair distance, minimum image, O(N^2). */
static double min_pair(sphstab_sim *sim)
{
  size_t N = sphstab_sim_size(sim), d = sphstab_sim_dim(sim), i, j, a;
  double *X = (double *)malloc(2 * N * d * sizeof *X), *xi = X + N * d, L[3], best = HUGE_VAL;
  if (X == NULL)
    return 0;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  sphstab_sim_get_state(sim, xi, NULL);
  for (i = 0; i < N; i++)
    for (j = i + 1; j < N; j++) {
      double r2 = 0;
      for (a = 0; a < d; a++) {
        double x = (X[i * d + a] + xi[i * d + a]) - (X[j * d + a] + xi[j * d + a]);
        x -= L[a] * nearbyint(x / L[a]);
        r2 += x * x;
      }
      best = fmin(best, r2);
    }
  free(X);
  return sqrt(best);
}

/* A uniform deviate in [-1, 1) (xorshift64: deterministic on every
 * platform). */
static double uniform_pm1(unsigned long long *s)
{
  *s ^= *s << 13;
  *s ^= *s >> 7;
  *s ^= *s << 17;
  return 2.0 * (double)(*s >> 11) / 9007199254740992.0 - 1.0;
}

/* The body's cell list against brute force (no images): the free
 * particles displaced by up to 0.45 dx per component, and every 7th one
 * moved out of the box, 0.7 dx beyond the face at 0 of its first axis
 * (into the edge cell by clamping); the summation density of every free
 * particle to brute_density's bound. */
static void body_lists(sphstab_sim *sim, const sphstab_params *p, const double *X, double *xi,
                       size_t il)
{
  size_t N = sphstab_sim_size(sim), d = (size_t)p->dim, j, a, nf = 0;
  unsigned long long seed = 0x9e3779b97f4a7c15ULL + il;
  double ratio = 0.0, worst;
  for (j = 0; j < N; j++)
    for (a = 0; a < d; a++)
      xi[j * d + a] = sphstab_sim_is_held(sim, j) ? 0.0 : 0.45 * p->dx * uniform_pm1(&seed);
  for (j = 0; j < N; j++)
    if (!sphstab_sim_is_held(sim, j) && nf++ % 7 == 0)
      xi[j * d] = -X[j * d] - 0.7 * p->dx;
  check_int(sphstab_sim_set_state(sim, xi, NULL), SPHSTAB_OK, "body: displaced");
  worst = brute_density_b(sim, p, 0, &ratio);
  check_abs(ratio, 0, 1.0, "lattice %zu: the body's densities = brute force (worst %.3g relative)", il,
            worst);
}

/* Neighbour lists against brute force on every lattice, in two boxes: the
 * smallest the reach allows (2 cells per axis, where the -1 and +1
 * neighbour cells are one cell) and one of at least 3 cells per axis
 * (h/dx = 1: reach kappa h + dx/4 = 2.25 dx, the cells at least that
 * wide).  (a) Every displacement component uniform in +-0.45 dx plus a
 * random whole number of box edges in [-3, 3] (the wrap), set once: the
 * list built from scratch with particles far from their sites and in
 * other cells.  (b) A clumping run in 5 % tension (no viscosity, dt = 0.3
 * dx/c) from a 1e-2 dx random start, checked every 10 steps until a pair
 * is closer than dx/2: rebuilds after particles crossed cells during the
 * motion.  SPHSTAB_TEST_QUICK=1 (the sanitizer build, about 30 times
 * slower) runs (b) on the small boxes only. */
static void test_neighbours(void)
{
  const char *qe = getenv("SPHSTAB_TEST_QUICK");
  int quick = qe != NULL && strcmp(qe, "1") == 0;
  size_t i, ib;
  double worst = 0, wratio = 0;
  test_begin("neighbour lists: summation density = O(N^2) minimum-image sum after 0.45 dx random "
             "displacements with box wraps and through a clumping run, every lattice, 2 and >= 3 "
             "cells per axis");
  for (i = 0; i < NLAT; i++)
    for (ib = 0; ib < 2; ib++) {
      sphstab_params p = scene_h(i, -0.05, ib ? 1.0 : 1.3);
      size_t n = tc_cells(&p, 1), N, d = (size_t)p.dim, j, steps = 0, nchk = 0, nb0;
      double L[3], *xi, err, ratio, reach = sphstab_kernel_support(p.kernel) * p.h + 0.25 * p.dx;
      unsigned long long seed = 0x9E3779B97F4A7C15ULL + 977 * i + ib;
      sphstab_sim *sim;
      int st = SPHSTAB_OK, clumped = 0;
      if (ib)
        while ((double)n * fmin(lats[i].cell[0], lats[i].cell[lats[i].dim - 1]) * p.dx < 3 * reach)
          n++;
      sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, NULL);
      check_true(sim != NULL, "lattice %zu n %zu", i, n);
      if (sim == NULL)
        continue;
      N = sphstab_sim_size(sim);
      sphstab_sim_box(sim, L);
      xi = (double *)malloc(N * d * sizeof *xi);
      for (j = 0; j < N * d; j++)
        xi[j] = 0.45 * p.dx * uniform_pm1(&seed) + L[j % d] * nearbyint(3.49 * uniform_pm1(&seed));
      check_int(sphstab_sim_set_state(sim, xi, NULL), SPHSTAB_OK, "set_state");
      err = brute_density(sim, &p, &ratio);
      check_true(ratio <= 1, "lattice %zu, %zu particles: random 0.45 dx + wraps: |rho - brute| / rho "
                 "= %.3g, %.3g of the bound", i, N, err, ratio);
      worst = fmax(worst, err);
      wratio = fmax(wratio, ratio);
      if (quick && ib) {
        free(xi);
        sphstab_sim_free(sim);
        continue;
      }
      for (j = 0; j < N * d; j++)
        xi[j] = 1e-2 * p.dx * uniform_pm1(&seed);
      sphstab_sim_set_state(sim, xi, NULL);
      nb0 = sphstab_sim_rebuilds(sim);
      while (st == SPHSTAB_OK && steps < 4000 && !(clumped && steps >= 200)) {
        st = sphstab_sim_step(sim, 10);
        steps += 10;
        err = brute_density(sim, &p, &ratio);
        nchk++;
        check_true(ratio <= 1, "lattice %zu, %zu particles: clumping, step %zu: |rho - brute| / rho "
                   "= %.3g, %.3g of the bound", i, N, steps, err, ratio);
        worst = fmax(worst, err);
        wratio = fmax(wratio, ratio);
        clumped |= min_pair(sim) < 0.5 * p.dx;
      }
      check_int(st, SPHSTAB_OK, "lattice %zu: steps", i);
      /* The run must have moved particles across cells (a clump) and
       * rebuilt the list, or it tested nothing beyond (a). */
      check_true(clumped && sphstab_sim_rebuilds(sim) >= nb0 + 3, "lattice %zu: clumped after %zu "
                 "steps, %zu rebuilds", i, steps, sphstab_sim_rebuilds(sim) - nb0);
      {
        double umax = 0;
        sphstab_sim_get_state(sim, xi, NULL);
        for (j = 0; j < N * d; j++)
          umax = fmax(umax, fabs(xi[j]));
        printf("  lattice %zu n %zu (%zu particles): %zu steps, %zu checks, %zu rebuilds, max |xi| "
               "%.2f dx\n", i, n, N, steps, nchk, sphstab_sim_rebuilds(sim) - nb0, umax / p.dx);
      }
      free(xi);
      sphstab_sim_free(sim);
    }
  test_end();
  printf("  (worst |rho - brute| / rho %.3g, %.3g of the rounding bound)\n", worst, wratio);
}

/* sphstab_sim_set_eigenmode_k's refusals (docs/api.md): EDOM for k = 0
 * (also as 2n box wavenumbers, which is k = 0 on every site of every
 * lattice: 2 pi (2n) (c cell + b) / (n cell) is a multiple of 2 pi for the
 * basis offsets b of 0 or half an edge), for a complex eigenvalue of
 * largest modulus (5 % compression without viscosity at the longest x
 * wave, cubic kernel on square and cubic, Wendland C6 on the others, where
 * their transverse long waves are stable: every root is on the unit circle
 * in a complex pair, checked here with sphstab_eigenvalues_k)
 * and for a non-finite amplitude; EINVAL for NULL arguments and for a
 * scene of another scheme (h or dt differing).  A refused call leaves the
 * state as it was, bit for bit.  The control: in tension the fastest
 * real-root mode is accepted and sets a cos pattern of position amplitude
 * |A| (the projections on the axes, to 512 eps A as in test_waves). */
static void test_eigenmode_errors(void)
{
  size_t i;
  test_begin("set_eigenmode_k: EDOM for k = 0 (and 2n wavenumbers), a complex eigenvalue, a NaN "
             "amplitude; EINVAL for NULL and another scheme; refusals change nothing");
  for (i = 0; i < NLAT; i++) {
    sphstab_params pt = scene(i, -0.05), q;
    sphstab_params pc = scene_kh(i, i == 0 || i == 2 ? "cubic" : "wendland-c6", 0.05, 1.3);
    size_t n = tc_cells(&pc, 2), N, d = (size_t)pt.dim, j, a, ne;
    sphstab_sim *st_sim = sphstab_sim_alloc(&pt, n, SPHSTAB_PERIODIC, NULL);
    sphstab_sim *sc_sim = sphstab_sim_alloc(&pc, n, SPHSTAB_PERIODIC, NULL);
    sphstab_scene *ts = sphstab_scene_alloc(&pt, NULL), *cs = sphstab_scene_alloc(&pc, NULL), *other;
    long k0[3] = {0, 0, 0}, k2n[3] = {0, 0, 0}, k1[3] = {1, 0, 0}, kt[3] = {1, 0, 0};
    double L[3], th[3] = {0, 0, 0}, re[7], im[7], *x0, *x1, A = 3.1e-5, amp2 = 0, c, s, e[3];
    int allc = 1;
    if (st_sim == NULL || sc_sim == NULL || ts == NULL || cs == NULL) {
      check_true(0, "lattice %zu: allocation", i);
      sphstab_sim_free(st_sim);
      sphstab_sim_free(sc_sim);
      sphstab_scene_free(ts);
      sphstab_scene_free(cs);
      continue;
    }
    N = sphstab_sim_size(sc_sim);
    x0 = (double *)malloc(4 * N * d * sizeof *x0);
    x1 = x0 + 2 * N * d;
    for (j = 0; j < 2 * N * d; j++) /* a state to keep: deterministic noise */
      x0[j] = 1e-4 * sin(0.37 * (double)j * (double)j + 1.1) * pt.dx;
    sphstab_sim_set_state(sc_sim, x0, x0 + N * d);
    sphstab_sim_get_state(sc_sim, x0, x0 + N * d);
    /* Compression, wave (1, 0, 0): every root complex (|im| > 1e-6). */
    sphstab_sim_box(sc_sim, L);
    th[0] = 2 * M_PI * pc.dx / L[0];
    check_int(sphstab_eigenvalues_k(cs, th, re, im, &ne), SPHSTAB_OK, "eigenvalues");
    for (j = 0; j < ne; j++)
      allc &= fabs(im[j]) > 1e-6;
    check_true(allc, "lattice %zu: compression, k = (1, 0, 0): every root complex", i);
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, cs, k1, A), SPHSTAB_EDOM, "complex eigenvalue");
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, cs, k0, A), SPHSTAB_EDOM, "k = 0");
    for (a = 0; a < d; a++) {
      k2n[a] = (a % 2 ? -2 : 2) * (long)n;
      check_int(sphstab_sim_set_eigenmode_k(sc_sim, cs, k2n, A), SPHSTAB_EDOM, "k = (%ld, %ld, %ld)",
                k2n[0], k2n[1], k2n[2]);
    }
    check_int(sphstab_sim_set_eigenmode_k(NULL, cs, k1, A), SPHSTAB_EINVAL, "NULL sim");
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, NULL, k1, A), SPHSTAB_EINVAL, "NULL scene");
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, cs, NULL, A), SPHSTAB_EINVAL, "NULL nwave");
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, ts, k1, A), SPHSTAB_EINVAL, "the tension scene");
    q = pc;
    q.h *= 1.01;
    other = sphstab_scene_alloc(&q, NULL);
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, other, k1, A), SPHSTAB_EINVAL, "another h");
    sphstab_scene_free(other);
    q = pc;
    q.dt *= 0.5;
    other = sphstab_scene_alloc(&q, NULL);
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, other, k1, A), SPHSTAB_EINVAL, "another dt");
    sphstab_scene_free(other);
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, cs, k1, (double)NAN), SPHSTAB_EDOM, "NaN amplitude");
    check_int(sphstab_sim_set_eigenmode_k(sc_sim, cs, k1, HUGE_VAL), SPHSTAB_EDOM, "inf amplitude");
    sphstab_sim_get_state(sc_sim, x1, x1 + N * d);
    check_true(memcmp(x0, x1, 2 * N * d * sizeof *x0) == 0, "lattice %zu: refusals left the state", i);
    /* Tension: a wave whose root of largest modulus is real and > 1. */
    for (kt[0] = 1; kt[0] <= (long)n; kt[0]++) {
      th[0] = 2 * M_PI * (double)kt[0] * pt.dx / L[0];
      if (sphstab_eigenvalues_k(ts, th, re, im, &ne) == SPHSTAB_OK && im[0] == 0 && re[0] > 1 + 1e-6 &&
          hypot(re[1], im[1]) < re[0] * (1 - 1e-6))
        break;
    }
    check_true(kt[0] <= (long)n, "lattice %zu: tension has a real growing root on the x axis", i);
    check_int(sphstab_sim_set_eigenmode_k(st_sim, ts, kt, -A), SPHSTAB_OK, "tension, k = (%ld, 0, 0)",
              kt[0]);
    for (a = 0; a < d; a++) {
      e[0] = e[1] = e[2] = 0;
      e[a] = 1;
      sphstab_sim_wave_amplitude(st_sim, kt, e, SPHSTAB_FIELD_POSITION, &c, &s);
      check_abs(s, 0, 512 * DBL_EPSILON * A, "lattice %zu: a cos pattern", i);
      amp2 += c * c;
    }
    check_rel(sqrt(amp2), A, 512 * DBL_EPSILON, "lattice %zu: position amplitude |A|", i);
    free(x0);
    sphstab_sim_free(st_sim);
    sphstab_sim_free(sc_sim);
    sphstab_scene_free(ts);
    sphstab_scene_free(cs);
  }
  test_end();
}

int main(void)
{
  test_boxes();
  test_validation();
  test_waves();
  test_uniform();
  test_body();
  test_momentum();
  test_neighbours();
  test_eigenmode_errors();
  return check_summary();
}
