/* bench_sim.c: integrator throughput: particle-steps per second against chain length or box size and h/dx, 1D to 3D (docs/benchmarks.md). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "sphstab.h"

/*
 * The question: what does one step of the integrator cost, per particle and
 * per pair of its neighbour list, as the chain grows and as h/dx grows?
 *
 * Scenes (NSCHEME x NETA x NSIZE cells): cubic and quartic kernels, each in
 * the paper's form with neighbour density and in the symmetric form with
 * summation density; h/dx in {1, 1.3, 2, 4, 8}; periodic chains of
 * n = 64 ... 16384 particles.  dx 0.731, m 1.37, K 2.385, strain +0.01
 * (compression: stable, so nothing grows during the run), alpha 0.3,
 * epsilon 0.01 (the viscous term is computed for every pair), dt 0.2 dx/c.
 * Start: displacements of 1e-3 dx (deterministic pseudo-random), zero
 * velocity: far below the list's rebuild threshold (dx/8), so the timed
 * steps never rebuild (checked: the count of builds is reported).
 *
 * Measurement: sphstab_sim_step(sim, steps) with steps chosen so that each
 * measurement is about WORK list pairs times steps (at least MIN_STEPS
 * steps); REPS repetitions, interleaved over all cells (so a burst of load
 * from the other users of the machine spreads over the cells rather than
 * spoiling one); the median time of a cell gives particle-steps per second.
 *
 * Pairs per particle: the half list holds the pairs closer than
 * kappa h + dx/4 (docs/api.md, lib/sim/chain.c), so on a uniform chain with these
 * small displacements each particle has floor(kappa h/dx + 1/4) of them
 * (no support edge is within 1e-3 dx of kappa h + dx/4 here); the API does
 * not expose the list, so the count is derived from that rule, and
 * sphstab_scene_shells gives the shells inside the support.  Every list
 * pair costs one kernel evaluation in the force pass; summation density
 * costs a second one in the density pass.  ns per pair-step =
 * 1e9 / (particle-steps per second x list pairs per particle).
 *
 * Output: a TSV file (argv[1]); the markdown table on stdout.
 *
 * bench_sim --floor: the 2D/3D rows' scheme (and the same scheme on
 * chains) against the hand-written floor of sim_floor.h, CPU time, with
 * the agreement of one step; bench_sim --only lib|floor CASE: one case's
 * timed steps, for callgrind's instruction counts (sim_floor.h).
 */

#define REPS 3
#define NSCHEME 4
#define NETA 5
#define NSIZE 5
#define WORK 1.0e6
#define MIN_STEPS 4

typedef struct {
  const char *kernel;
  sphstab_form form;
  sphstab_density density;
  const char *label;
} scheme;

static const scheme schemes[NSCHEME] = {
    {"cubic", SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, "paper / neighbour"},
    {"cubic", SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, "symmetric / summation"},
    {"quartic", SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, "paper / neighbour"},
    {"quartic", SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, "symmetric / summation"},
};
static const double etas[NETA] = {1.0, 1.3, 2.0, 4.0, 8.0};
static const size_t sizes[NSIZE] = {64, 256, 1024, 4096, 16384};

typedef struct {
  sphstab_sim *sim;
  double *xi;
  size_t steps, pairs, shells, builds;
  double t[REPS];
} cell;

/* Deterministic pseudo-random numbers in [-1, 1) (LCG). */
static double noise(unsigned long *state)
{
  *state = *state * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*state >> 11) / 4503599627370496.0 - 1.0;
}

#include "sim_floor.h" /* the hand-written floor (--floor, --only) */

/* The scene of a cell: the scheme at h/dx eta, strain +0.01 of the
 * estimator's own uniform density, dt 0.2 dx/c.  0 on failure. */
static int cell_params(const scheme *sc, double eta, sphstab_params *p, size_t *shells)
{
  sphstab_scene *s;
  double rho, c;
  int st;
  sphstab_params_init(p);
  p->kernel = sphstab_kernel_find(sc->kernel);
  p->form = sc->form;
  p->density = sc->density;
  p->dx = 0.731;
  p->h = eta * p->dx;
  p->mass = 1.37;
  p->bulk_modulus = 2.385;
  p->alpha = 0.3;
  p->epsilon = 0.01;
  s = sphstab_scene_alloc(p, &st);
  if (s == NULL)
    return 0;
  rho = sphstab_scene_density(s);
  p->rho0 = rho * (1.0 - 0.01);
  c = sqrt(p->bulk_modulus * p->rho0) / rho;
  p->dt = 0.2 * p->dx / c;
  *shells = sphstab_scene_shells(s);
  sphstab_scene_free(s);
  return 1;
}

/* ------------------------------------------------------------------------ */
/* 2D and 3D: the cell-list integrator (lib/sim/cells.c)                         */

/*
 * The same question in 2D and 3D: square and hexagonal, simple cubic and
 * FCC boxes of n conventional cells per side, cubic kernel, symmetric form,
 * summation density, h/dx in {1, 1.3, 2}, the same material, strain +0.01
 * (compression), alpha 0.3, eps 0.01, dt 0.2 dx/c, displacements 1e-3 dx.
 * List pairs per particle: half the sites within kappa h + dx/4 of a site
 * (counted on the sites, minimum image).  The cell list makes a step O(N):
 * particle-steps per second should not fall with n (the N-scaling column
 * is the rate at the largest n over the rate at the smallest).
 */

#define ND_NLAT 4
#define ND_NETA 3
#define ND_NSIZE 4

typedef struct {
  const char *name;
  sphstab_lattice l;
  int dim;
  size_t n[ND_NSIZE];
} nd_lattice;

static const nd_lattice nd_lattices[ND_NLAT] = {
    {"square", SPHSTAB_LATTICE_SQUARE, 2, {12, 24, 48, 96}},
    {"hexagonal", SPHSTAB_LATTICE_HEXAGONAL, 2, {12, 24, 48, 96}},
    {"cubic", SPHSTAB_LATTICE_CUBIC, 3, {10, 12, 16, 24}},
    {"fcc", SPHSTAB_LATTICE_FCC, 3, {8, 10, 12, 16}},
};
static const double nd_etas[ND_NETA] = {1.0, 1.3, 2.0};

/* Half the sites within the list's reach of site 0. */
static size_t nd_pairs(const sphstab_sim *sim, double reach)
{
  size_t N = sphstab_sim_size(sim), d = sphstab_sim_dim(sim), i, a, cnt = 0;
  double L[3], *X = (double *)malloc(N * d * sizeof *X);
  if (X == NULL)
    return 0;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (i = 1; i < N; i++) {
    double r2 = 0;
    for (a = 0; a < d; a++) {
      double x = X[i * d + a] - X[a];
      x -= L[a] * nearbyint(x / L[a]);
      r2 += x * x;
    }
    cnt += r2 < reach * reach;
  }
  free(X);
  return cnt / 2;
}

/* The 2D/3D rows: markdown on stdout, TSV lines on tsv (may be NULL).  0
 * on success. */
static int nd_rows(FILE *tsv)
{
  static double t[ND_NLAT][ND_NETA][ND_NSIZE][REPS];
  static size_t steps[ND_NLAT][ND_NETA][ND_NSIZE], count[ND_NLAT][ND_NETA][ND_NSIZE],
      pairs[ND_NLAT][ND_NETA][ND_NSIZE];
  unsigned long seed = 2385;
  size_t il, ie, in, i;
  int rep, st;
  printf("\n| lattice | h/dx | list pairs per particle |");
  for (in = 0; in < ND_NSIZE; in++)
    printf(" n%zu |", in + 1);
  printf(" N-scaling | ns per pair-step (largest n) |\n| --- | --- | --- |");
  for (in = 0; in < ND_NSIZE + 2; in++)
    printf(" --- |");
  printf("\n");
  for (il = 0; il < ND_NLAT; il++)
    for (ie = 0; ie < ND_NETA; ie++)
      for (in = 0; in < ND_NSIZE; in++) {
        sphstab_params p;
        sphstab_sim *sim;
        double *xi, rho, c, reach;
        size_t M;
        sphstab_params_init(&p);
        p.dim = nd_lattices[il].dim;
        p.lattice = nd_lattices[il].l;
        p.form = SPHSTAB_FORM_SYMMETRIC;
        p.density = SPHSTAB_DENSITY_SUMMATION;
        p.dx = 0.731;
        p.h = nd_etas[ie] * p.dx;
        p.mass = 1.37;
        p.bulk_modulus = 2.385;
        p.alpha = 0.3;
        p.epsilon = 0.01;
        sim = sphstab_sim_alloc(&p, nd_lattices[il].n[in], SPHSTAB_PERIODIC, &st);
        if (sim == NULL) {
          fprintf(stderr, "bench_sim: %s n %zu: %s\n", nd_lattices[il].name, nd_lattices[il].n[in],
                  sphstab_strerror(st));
          return 1;
        }
        M = sphstab_sim_size(sim) * (size_t)p.dim;
        xi = (double *)malloc(M * sizeof *xi);
        if (xi == NULL)
          return 1;
        sphstab_sim_get_density(sim, xi);
        rho = xi[0];
        sphstab_sim_free(sim);
        p.rho0 = rho * (1.0 - 0.01);
        c = sqrt(p.bulk_modulus * p.rho0) / rho;
        p.dt = 0.2 * p.dx / c;
        sim = sphstab_sim_alloc(&p, nd_lattices[il].n[in], SPHSTAB_PERIODIC, &st);
        count[il][ie][in] = sphstab_sim_size(sim);
        reach = sphstab_kernel_support(sphstab_kernel_find("cubic")) * p.h + 0.25 * p.dx;
        pairs[il][ie][in] = nd_pairs(sim, reach);
        steps[il][ie][in] =
            (size_t)(WORK / ((double)count[il][ie][in] * (double)(pairs[il][ie][in] + 1)));
        if (steps[il][ie][in] < MIN_STEPS)
          steps[il][ie][in] = MIN_STEPS;
        for (i = 0; i < M; i++)
          xi[i] = 1e-3 * p.dx * noise(&seed);
        for (rep = 0; rep < REPS; rep++) {
          double t0;
          sphstab_sim_set_state(sim, xi, NULL);
          t0 = now();
          st = sphstab_sim_step(sim, steps[il][ie][in]);
          t[il][ie][in][rep] = now() - t0;
          if (st != SPHSTAB_OK)
            return 1;
        }
        free(xi);
        sphstab_sim_free(sim);
      }
  for (il = 0; il < ND_NLAT; il++)
    for (ie = 0; ie < ND_NETA; ie++) {
      double r0 = 0, r1 = 0;
      printf("| %s | %g | %zu |", nd_lattices[il].name, nd_etas[ie], pairs[il][ie][0]);
      for (in = 0; in < ND_NSIZE; in++) {
        double tm = median(t[il][ie][in], REPS);
        double rate = (double)count[il][ie][in] * (double)steps[il][ie][in] / tm;
        if (in == 0)
          r0 = rate;
        r1 = rate;
        printf(" %.3g (N %zu) |", rate, count[il][ie][in]);
        if (tsv)
          fprintf(tsv, "%s\tsymmetric / summation\t%g\t%zu\t%zu\t0\t%zu\t%.6g\t%.6g\t%.6g\t0\n",
                  nd_lattices[il].name, nd_etas[ie], count[il][ie][in], pairs[il][ie][in],
                  steps[il][ie][in], tm, rate, 1e9 / (rate * (double)pairs[il][ie][in]));
      }
      printf(" %.2f | %.3g |\n", r1 / r0, 1e9 / (r1 * (double)pairs[il][ie][ND_NSIZE - 1]));
    }
  return 0;
}

int main(int argc, char **argv)
{
  static cell cells[NSCHEME][NETA][NSIZE];
  FILE *tsv = NULL;
  unsigned long seed = 2385;
  size_t isc, ie, in, i;
  int rep, st;
  if (argc == 2 && strcmp(argv[1], "--floor") == 0)
    return floor_table();
  if (argc == 4 && strcmp(argv[1], "--only") == 0)
    return floor_only(argv[2], argv[3]);
  st = bench_args(argc, argv, 1,
                  "[TSV] | --floor | --only lib|floor CASE\nIntegrator throughput against chain "
                  "length and h/dx; the markdown table on\nstandard output, the TSV into the file "
                  "TSV (skipped when not given).\nRun by make bench (bench/report.sh).  --floor: "
                  "the library against the hand-written\nfloor of bench/sim_floor.h (CPU time, "
                  "interleaved medians); --only: case CASE's\ntimed steps once, for valgrind "
                  "--tool=callgrind --toggle-collect=lib_run (or floor_run).\n");
  if (st >= 0)
    return st;
  if (argc > 1 && (tsv = bench_open(argv[1])) == NULL)
    return 1;
  for (isc = 0; isc < NSCHEME; isc++)
    for (ie = 0; ie < NETA; ie++)
      for (in = 0; in < NSIZE; in++) {
        cell *c = &cells[isc][ie][in];
        sphstab_params p;
        size_t n = sizes[in];
        double kappa;
        if (!cell_params(&schemes[isc], etas[ie], &p, &c->shells))
          return 1;
        kappa = sphstab_kernel_support(p.kernel);
        c->pairs = (size_t)floor(kappa * etas[ie] + 0.25);
        c->steps = (size_t)(WORK / ((double)n * (double)(c->pairs + 1)));
        if (c->steps < MIN_STEPS)
          c->steps = MIN_STEPS;
        c->sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, &st);
        c->xi = (double *)malloc(n * sizeof *c->xi);
        if (c->sim == NULL || c->xi == NULL) {
          fprintf(stderr, "bench_sim: %s\n", c->sim ? "out of memory" : sphstab_strerror(st));
          return 1;
        }
        for (i = 0; i < n; i++)
          c->xi[i] = 1e-3 * p.dx * noise(&seed);
      }
  for (rep = 0; rep < REPS; rep++)
    for (isc = 0; isc < NSCHEME; isc++)
      for (ie = 0; ie < NETA; ie++)
        for (in = 0; in < NSIZE; in++) {
          cell *c = &cells[isc][ie][in];
          size_t b0;
          double t0;
          sphstab_sim_set_state(c->sim, c->xi, NULL);
          b0 = sphstab_sim_rebuilds(c->sim);
          t0 = now();
          st = sphstab_sim_step(c->sim, c->steps);
          c->t[rep] = now() - t0;
          c->builds += sphstab_sim_rebuilds(c->sim) - b0;
          if (st != SPHSTAB_OK) {
            fprintf(stderr, "bench_sim: step: %s\n", sphstab_strerror(st));
            return 1;
          }
        }
  if (tsv)
    fprintf(tsv, "# kernel\tscheme\th_over_dx\tn\tlist_pairs_per_particle\tshells\tsteps\t"
                 "median_s\tparticle_steps_per_s\tns_per_pair_step\trebuilds_in_timed_steps\n");
  printf("| kernel | form / density | h/dx | list pairs per particle (shells) |");
  for (in = 0; in < NSIZE; in++)
    printf(" n = %zu |", sizes[in]);
  printf(" ns per pair-step, n = %zu |\n", sizes[NSIZE - 2]);
  printf("| --- | --- | --- | --- |");
  for (in = 0; in <= NSIZE; in++)
    printf(" --- |");
  printf("\n");
  for (isc = 0; isc < NSCHEME; isc++)
    for (ie = 0; ie < NETA; ie++) {
      const cell *row = cells[isc][ie];
      double ns_pair = 0;
      printf("| %s | %s | %g | %zu (%zu) |", schemes[isc].kernel, schemes[isc].label, etas[ie],
             row[0].pairs, row[0].shells);
      for (in = 0; in < NSIZE; in++) {
        const cell *c = &row[in];
        double tm = median(c->t, REPS);
        double rate = (double)sizes[in] * (double)c->steps / tm;
        double nsp = 1e9 / (rate * (double)c->pairs);
        if (in == NSIZE - 2)
          ns_pair = nsp;
        printf(" %.3g |", rate);
        if (tsv)
          fprintf(tsv, "%s\t%s\t%g\t%zu\t%zu\t%zu\t%zu\t%.6g\t%.6g\t%.6g\t%zu\n",
                  schemes[isc].kernel, schemes[isc].label, etas[ie], sizes[in], c->pairs, c->shells,
                  c->steps, tm, rate, nsp, c->builds);
      }
      printf(" %.3g |\n", ns_pair);
    }
  for (isc = 0; isc < NSCHEME; isc++) {
    /* ns per list pair-step: median over h/dx >= 2 and all n (fewer pairs
     * leave the per-particle costs visible). */
    double v[NETA * NSIZE];
    int nv = 0;
    for (ie = 0; ie < NETA; ie++)
      for (in = 0; in < NSIZE && etas[ie] >= 2.0; in++) {
        const cell *c = &cells[isc][ie][in];
        v[nv++] =
            1e9 * median(c->t, REPS) / ((double)sizes[in] * (double)c->steps * (double)c->pairs);
      }
    qsort(v, (size_t)nv, sizeof *v, cmp_double);
    printf("%s%s %s: %.3g ns",
           isc ? ", " : "\nns per list pair-step (median over h/dx >= 2 and all n): ",
           schemes[isc].kernel, schemes[isc].label,
           nv % 2 ? v[nv / 2] : 0.5 * (v[nv / 2 - 1] + v[nv / 2]));
  }
  printf(".\n");
  {
    size_t builds = 0;
    for (isc = 0; isc < NSCHEME; isc++)
      for (ie = 0; ie < NETA; ie++)
        for (in = 0; in < NSIZE; in++)
          builds += cells[isc][ie][in].builds;
    printf("\nNeighbour-list builds during the timed steps: %zu (expected 0).\n", builds);
  }
  for (isc = 0; isc < NSCHEME; isc++)
    for (ie = 0; ie < NETA; ie++)
      for (in = 0; in < NSIZE; in++) {
        sphstab_sim_free(cells[isc][ie][in].sim);
        free(cells[isc][ie][in].xi);
      }
  if (nd_rows(tsv) != 0)
    return 1;
  if (tsv)
    fclose(tsv);
  return 0;
}
