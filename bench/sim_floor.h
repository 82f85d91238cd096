/* sim_floor.h: bench_sim's hand-written floor of one integrator step (cubic kernel, symmetric form, summation density, viscosity, leapfrog) and the library-against-floor table (bench_sim --floor, --only). */
#ifndef SPHSTAB_BENCH_SIM_FLOOR_H
#define SPHSTAB_BENCH_SIM_FLOOR_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "sphstab.h"

/*
 * The floor: the scheme bench_sim times, written as plain C loops over a
 * pair list built once (outside the timing) with no library call in the
 * step: per step
 *
 *   pairs:     r = d0 + (xi_I - xi_J), q = |r| / h, the cubic's f and f'
 *              inline, W = C_d h^-d f, grad_I W = C_d h^-(d+1) f' r / |r|
 *              kept per pair, and the sums W(0) + sum_J W of the density;
 *   particles: rho = m sum, sigma = -K (rho - rho0) / rho,
 *              c = sqrt(K rho0) / rho, A = sigma / rho^2, 1 / rho;
 *   pairs:     Q = alpha h rho_IJ c_IJ (v_I - v_J).r / (r^2 + eps h^2)
 *              (pair means), F = A_I + A_J + Q / (rho_I rho_J),
 *              a_I += m F grad_I W, a_J -= m F grad_I W;
 *   particles: the leapfrog's v += dt a, xi += dt v.
 *
 * The pair list is the library's rule (the pairs closer than
 * kappa h + dx/4 at the sites, minimum image, each pair once), so that the
 * floor does the same pair work as the library; pairs outside the support
 * are skipped in the force loop as the library skips them.  The floor
 * computes in the caller's units, the library in its own (exact powers of
 * two): the answers differ by the order of operations only, which
 * floor_check measures.  The dimension is a constant in each of the three
 * copies of the step (FLOOR_LOOP inlines it), as in the library.
 */

#if defined(__GNUC__)
#define FLOOR_LOOP static inline __attribute__((always_inline))
#define FLOOR_NOINLINE __attribute__((noinline))
#else
#define FLOOR_LOOP static inline
#define FLOOR_NOINLINE
#endif

typedef struct {
  size_t d, n, np;
  size_t *pi, *pj;
  double *d0, *pw, *pg;         /* per pair: lattice part, W, grad_I W */
  double *rho, *ir, *A, *c, *s; /* per particle */
  double *x, *v, *a;            /* displacements, velocities, accelerations */
  double m, h, hi, wn, gn, K, rho0, ah, eh2, dt;
} floor_sim;

/* The floor of sim's scene (p its parameters) at sim's state; 0 on
 * failure (out of memory). */
static int floor_alloc(floor_sim *F, const sphstab_sim *sim, const sphstab_params *p)
{
  size_t N = sphstab_sim_size(sim), d = sphstab_sim_dim(sim), i, j, a, cap = 64;
  double L[3], *X = (double *)malloc(N * d * sizeof *X), reach = 2.0 * p->h + 0.25 * p->dx;
  static const double norm[3] = {2.0 / 3.0, 10.0 / (7.0 * 3.14159265358979323846),
                                 1.0 / 3.14159265358979323846};
  memset(F, 0, sizeof *F);
  F->d = d;
  F->n = N;
  F->pi = (size_t *)malloc(2 * cap * sizeof *F->pi);
  F->d0 = (double *)malloc(cap * d * sizeof *F->d0);
  if (X == NULL || F->pi == NULL || F->d0 == NULL)
    return 0;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (i = 0; i < N; i++)
    for (j = i + 1; j < N; j++) {
      double r[3], r2 = 0.0;
      for (a = 0; a < d; a++) {
        r[a] = X[i * d + a] - X[j * d + a];
        r[a] -= L[a] * nearbyint(r[a] / L[a]);
        r2 += r[a] * r[a];
      }
      if (!(r2 < reach * reach))
        continue;
      if (d == 1) /* the chain's lattice part: a whole number of dx, as the library forms it */
        r[0] = nearbyint(r[0] / p->dx) * p->dx;
      if (F->np == cap) {
        size_t *np_ = (size_t *)realloc(F->pi, 4 * cap * sizeof *F->pi);
        double *nd = (double *)realloc(F->d0, 2 * cap * d * sizeof *F->d0);
        if (np_ != NULL)
          F->pi = np_;
        if (nd != NULL)
          F->d0 = nd;
        if (np_ == NULL || nd == NULL)
          return 0;
        cap *= 2;
      }
      F->pi[2 * F->np] = i;
      F->pi[2 * F->np + 1] = j;
      for (a = 0; a < d; a++)
        F->d0[F->np * d + a] = r[a];
      F->np++;
    }
  free(X);
  /* Split the (i, j) pairs into two arrays. */
  F->pj = (size_t *)malloc(F->np * sizeof *F->pj);
  F->pw = (double *)malloc(F->np * (d + 1) * sizeof *F->pw);
  F->rho = (double *)malloc(N * (5 + 3 * d) * sizeof *F->rho);
  if (F->pj == NULL || F->pw == NULL || F->rho == NULL)
    return 0;
  for (i = 0; i < F->np; i++) {
    F->pj[i] = F->pi[2 * i + 1];
    F->pi[i] = F->pi[2 * i];
  }
  F->pg = F->pw + F->np;
  F->ir = F->rho + N;
  F->A = F->ir + N;
  F->c = F->A + N;
  F->s = F->c + N;
  F->x = F->s + N;
  F->v = F->x + N * d;
  F->a = F->v + N * d;
  sphstab_sim_get_state(sim, F->x, F->v);
  F->m = p->mass;
  F->h = p->h;
  F->hi = 1.0 / p->h;
  F->wn = norm[d - 1] / pow(p->h, (double)d);
  F->gn = F->wn / p->h;
  F->K = p->bulk_modulus;
  F->rho0 = p->rho0;
  F->ah = p->alpha * p->h;
  F->eh2 = p->epsilon * p->h * p->h;
  F->dt = p->dt;
  return 1;
}

static void floor_free(floor_sim *F)
{
  free(F->pi);
  free(F->pj);
  free(F->d0);
  free(F->pw);
  free(F->rho);
}

/* The accelerations at (x, v) into a. */
FLOOR_LOOP void floor_accel(floor_sim *F, size_t d)
{
  const size_t *pi = F->pi, *pj = F->pj, np = F->np, N = F->n;
  const double *d0 = F->d0, *x = F->x, *v = F->v;
  double *pw = F->pw, *pg = F->pg, *s = F->s, *a = F->a;
  double hi = F->hi, wn = F->wn, gn = F->gn, m = F->m, ah = F->ah, eh2 = F->eh2;
  double K = F->K, rho0 = F->rho0, ck = sqrt(F->K * F->rho0);
  size_t p, i, k;
  for (i = 0; i < N; i++)
    s[i] = wn; /* W(0) = C_d h^-d f(0), f(0) = 1 */
  for (p = 0; p < np; p++) {
    size_t I = pi[p], J = pj[p];
    double r[3], r2 = 0.0, rr, q, f = 0.0, df = 0.0, gs;
    for (k = 0; k < d; k++) {
      r[k] = d0[p * d + k] + (x[I * d + k] - x[J * d + k]);
      r2 += r[k] * r[k];
    }
    rr = sqrt(r2);
    q = rr * hi;
    if (q < 1.0) {
      f = 1.0 - q * q * (1.5 - 0.75 * q);
      df = q * (2.25 * q - 3.0);
    } else if (q < 2.0) {
      double t = 2.0 - q;
      f = 0.25 * t * t * t;
      df = -0.75 * t * t;
    }
    pw[p] = wn * f;
    gs = rr > 0.0 ? gn * df / rr : 0.0;
    for (k = 0; k < d; k++)
      pg[p * d + k] = gs * r[k];
    s[I] += pw[p];
    s[J] += pw[p];
  }
  for (i = 0; i < N; i++) {
    double rho = m * s[i], ir = 1.0 / rho, sig = -K * ((rho - rho0) * ir);
    F->rho[i] = rho;
    F->ir[i] = ir;
    F->c[i] = ck * ir;
    F->A[i] = sig * (ir * ir);
  }
  memset(a, 0, N * d * sizeof *a);
  for (p = 0; p < np; p++) {
    size_t I = pi[p], J = pj[p];
    const double *g = pg + p * d;
    double r[3], r2 = 0.0, vx = 0.0, Q, fij;
    if (pw[p] == 0.0)
      continue; /* outside the support */
    for (k = 0; k < d; k++) {
      r[k] = d0[p * d + k] + (x[I * d + k] - x[J * d + k]);
      r2 += r[k] * r[k];
      vx += (v[I * d + k] - v[J * d + k]) * r[k];
    }
    Q = ah * (0.5 * (F->rho[I] + F->rho[J])) * (0.5 * (F->c[I] + F->c[J])) * vx / (r2 + eh2);
    fij = m * (F->A[I] + F->A[J] + Q * (F->ir[I] * F->ir[J]));
    for (k = 0; k < d; k++) {
      a[I * d + k] += fij * g[k];
      a[J * d + k] -= fij * g[k];
    }
  }
}

/* nsteps leapfrog steps: v += dt a(x, v), x += dt v. */
FLOOR_LOOP void floor_steps(floor_sim *F, size_t nsteps, size_t d)
{
  size_t s, i, M = F->n * d;
  for (s = 0; s < nsteps; s++) {
    floor_accel(F, d);
    for (i = 0; i < M; i++) {
      F->v[i] += F->dt * F->a[i];
      F->x[i] += F->dt * F->v[i];
    }
  }
}

static FLOOR_NOINLINE void floor_run(floor_sim *F, size_t nsteps)
{
  if (F->d == 1)
    floor_steps(F, nsteps, 1);
  else if (F->d == 2)
    floor_steps(F, nsteps, 2);
  else
    floor_steps(F, nsteps, 3);
}

static FLOOR_NOINLINE int lib_run(sphstab_sim *sim, size_t nsteps)
{
  return sphstab_sim_step(sim, nsteps);
}

/* ------------------------------------------------------------------------ */
/* The table                                                                 */

typedef struct {
  const char *name;
  int dim;
  sphstab_lattice l;
  double eta;
  size_t n;
} floor_case;

#define FLOOR_NCASE 8
#define FLOOR_REPS 7
#define FLOOR_WORK 2.0e6

static const floor_case floor_cases[FLOOR_NCASE] = {
    {"chain", 1, SPHSTAB_LATTICE_SQUARE, 1.3, 1024},
    {"chain", 1, SPHSTAB_LATTICE_SQUARE, 2.0, 1024},
    {"square", 2, SPHSTAB_LATTICE_SQUARE, 1.3, 48},
    {"square", 2, SPHSTAB_LATTICE_SQUARE, 2.0, 48},
    {"hexagonal", 2, SPHSTAB_LATTICE_HEXAGONAL, 2.0, 24},
    {"cubic", 3, SPHSTAB_LATTICE_CUBIC, 1.3, 12},
    {"fcc", 3, SPHSTAB_LATTICE_FCC, 1.3, 10},
    {"fcc", 3, SPHSTAB_LATTICE_FCC, 2.0, 8},
};

/* CPU time of the process in seconds. */
static double cpu_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The scene of case c (bench_sim's 2D/3D scene: cubic kernel, symmetric
 * form, summation density, strain +0.01, alpha 0.3, eps 0.01, dt 0.2 dx/c),
 * its simulation and the start (displacements 1e-3 dx, velocities vs
 * times noise) into sim and xi, v; the steps of about FLOOR_WORK pairs.  0
 * on failure. */
static int floor_scene(const floor_case *c, sphstab_params *p, sphstab_sim **sim, double **xv,
                       double vs, size_t *steps)
{
  unsigned long seed = 2385;
  size_t i, M;
  double rho, cs;
  int st;
  sphstab_params_init(p);
  p->dim = c->dim;
  if (c->dim > 1)
    p->lattice = c->l;
  p->form = SPHSTAB_FORM_SYMMETRIC;
  p->density = SPHSTAB_DENSITY_SUMMATION;
  p->dx = 0.731;
  p->h = c->eta * p->dx;
  p->mass = 1.37;
  p->bulk_modulus = 2.385;
  p->alpha = 0.3;
  p->epsilon = 0.01;
  if ((*sim = sphstab_sim_alloc(p, c->n, SPHSTAB_PERIODIC, &st)) == NULL)
    return 0;
  M = sphstab_sim_size(*sim) * (size_t)c->dim;
  if ((*xv = (double *)malloc(2 * M * sizeof **xv)) == NULL)
    return 0;
  sphstab_sim_get_density(*sim, *xv);
  rho = (*xv)[0];
  sphstab_sim_free(*sim);
  p->rho0 = rho * (1.0 - 0.01);
  cs = sqrt(p->bulk_modulus * p->rho0) / rho;
  p->dt = 0.2 * p->dx / cs;
  if ((*sim = sphstab_sim_alloc(p, c->n, SPHSTAB_PERIODIC, &st)) == NULL)
    return 0;
  for (i = 0; i < M; i++)
    (*xv)[i] = 1e-3 * p->dx * noise(&seed);
  for (i = 0; i < M; i++)
    (*xv)[M + i] = vs * cs * noise(&seed);
  *steps = 1;
  return sphstab_sim_set_state(*sim, *xv, *xv + M) == SPHSTAB_OK;
}

/* The largest difference of the library's state after one step from the
 * floor's, at velocities of 1e-3 c (so that the viscous term is a visible
 * part of the force), relative to the size of the terms that the step sums:
 * the velocities' to dt S, the displacements' to dt^2 S, with S the largest
 * sum over a particle's pairs of |m (A_I + A_J) grad_I W| (a component).
 * The net force of a lattice displaced by 1e-3 dx is about 1e-3 of S, so a
 * difference relative to the change itself would show the cancellation of
 * the sum, not the floor's agreement.  -1 on failure. */
static double floor_check(const floor_case *c, double *dx_rel)
{
  sphstab_params p;
  sphstab_sim *sim = NULL;
  floor_sim F;
  double *xv = NULL, *lx, *lv, ev = 0, ex = 0, S = 0;
  size_t steps, M, i, q, k;
  if (!floor_scene(c, &p, &sim, &xv, 1e-3, &steps) || !floor_alloc(&F, sim, &p))
    return -1;
  M = F.n * F.d;
  lx = (double *)malloc(2 * M * sizeof *lx);
  if (lx == NULL || sphstab_sim_step(sim, 1) != SPHSTAB_OK)
    return -1;
  lv = lx + M;
  sphstab_sim_get_state(sim, lx, lv);
  floor_run(&F, 1);
  /* The terms' sizes, from the pass floor_run just made (kept in F). */
  memset(F.a, 0, M * sizeof *F.a);
  for (q = 0; q < F.np; q++)
    for (k = 0; k < F.d; k++) {
      double t = fabs(F.m * (F.A[F.pi[q]] + F.A[F.pj[q]]) * F.pg[q * F.d + k]);
      F.a[F.pi[q] * F.d + k] += t;
      F.a[F.pj[q] * F.d + k] += t;
    }
  for (i = 0; i < M; i++) {
    S = fmax(S, F.a[i]);
    ev = fmax(ev, fabs(lv[i] - F.v[i]));
    ex = fmax(ex, fabs(lx[i] - F.x[i]));
  }
  *dx_rel = ex / (F.dt * F.dt * S);
  ev /= F.dt * S;
  floor_free(&F);
  free(lx);
  free(xv);
  sphstab_sim_free(sim);
  return ev;
}

/* The table of --floor: per case the library's and the floor's CPU time
 * per step (medians of FLOOR_REPS runs, interleaved over the cases and the
 * two), their ratio and the agreement of one step. */
static int floor_table(void)
{
  static double tl[FLOOR_NCASE][FLOOR_REPS], tf[FLOOR_NCASE][FLOOR_REPS];
  static sphstab_sim *sims[FLOOR_NCASE];
  static floor_sim fl[FLOOR_NCASE];
  static double *xv[FLOOR_NCASE];
  size_t steps[FLOOR_NCASE], ic;
  int rep;
  for (ic = 0; ic < FLOOR_NCASE; ic++) {
    sphstab_params p;
    size_t one;
    if (!floor_scene(&floor_cases[ic], &p, &sims[ic], &xv[ic], 0.0, &one) ||
        !floor_alloc(&fl[ic], sims[ic], &p))
      return 1;
    steps[ic] = (size_t)(FLOOR_WORK / (double)(fl[ic].np + fl[ic].n));
    if (steps[ic] < 4)
      steps[ic] = 4;
  }
  for (rep = 0; rep < FLOOR_REPS; rep++)
    for (ic = 0; ic < FLOOR_NCASE; ic++) {
      size_t M = fl[ic].n * fl[ic].d;
      double t0;
      sphstab_sim_set_state(sims[ic], xv[ic], NULL);
      t0 = cpu_now();
      if (lib_run(sims[ic], steps[ic]) != SPHSTAB_OK)
        return 1;
      tl[ic][rep] = cpu_now() - t0;
      memcpy(fl[ic].x, xv[ic], M * sizeof *fl[ic].x);
      memset(fl[ic].v, 0, M * sizeof *fl[ic].v);
      t0 = cpu_now();
      floor_run(&fl[ic], steps[ic]);
      tf[ic][rep] = cpu_now() - t0;
    }
  printf("| lattice | h/dx | N | list pairs | steps | library s/step | floor s/step | library / "
         "floor | one step: max diff. v / (dt S), xi / (dt^2 S) |\n| --- | --- | --- | --- | --- | "
         "--- | --- | --- "
         "| --- |\n");
  for (ic = 0; ic < FLOOR_NCASE; ic++) {
    const floor_case *c = &floor_cases[ic];
    double ml = median(tl[ic], FLOOR_REPS), mf = median(tf[ic], FLOOR_REPS), exr = -1.0, evr;
    evr = floor_check(c, &exr);
    printf("| %s | %g | %zu | %zu | %zu | %.4g | %.4g | %.3f | %.2g, %.2g |\n", c->name, c->eta,
           fl[ic].n, fl[ic].np, steps[ic], ml / (double)steps[ic], mf / (double)steps[ic], ml / mf,
           evr, exr);
    if (!(evr >= 0.0 && evr <= 1e-12 && exr <= 1e-12)) {
      fprintf(stderr, "bench_sim: the floor disagrees with the library on %s h/dx %g\n", c->name,
              c->eta);
      return 1;
    }
    floor_free(&fl[ic]);
    free(xv[ic]);
    sphstab_sim_free(sims[ic]);
  }
  printf("\nCPU time (CLOCK_PROCESS_CPUTIME_ID), medians of %d runs interleaved over the cases "
         "and the two.\nThe agreement: one step from displacements 1e-3 dx and velocities 1e-3 c, "
         "the largest\ndifference relative to the sizes of the summed terms (S: the largest sum "
         "over a particle's\npairs of |m (A_I + A_J) grad_I W|); the bench fails above 1e-12.\n",
         FLOOR_REPS);
  return 0;
}

/* --only lib|floor CASE: case CASE's timed steps once (for
 * valgrind --tool=callgrind --toggle-collect=lib_run or floor_run). */
static int floor_only(const char *which, const char *name)
{
  sphstab_params p;
  sphstab_sim *sim;
  floor_sim F;
  double *xv;
  size_t ic = (size_t)strtoul(name, NULL, 10), one, steps;
  int st = 0;
  if (ic >= FLOOR_NCASE || (strcmp(which, "lib") != 0 && strcmp(which, "floor") != 0)) {
    fprintf(stderr, "bench_sim: --only lib|floor CASE (0 to %d)\n", FLOOR_NCASE - 1);
    return 2;
  }
  if (!floor_scene(&floor_cases[ic], &p, &sim, &xv, 0.0, &one) || !floor_alloc(&F, sim, &p))
    return 1;
  steps = (size_t)(FLOOR_WORK / (double)(F.np + F.n));
  if (steps < 4)
    steps = 4;
  if (strcmp(which, "lib") == 0)
    st = lib_run(sim, steps) != SPHSTAB_OK;
  else
    floor_run(&F, steps);
  printf("%s %s h/dx %g: %zu steps of N %zu, %zu list pairs\n", which, floor_cases[ic].name,
         floor_cases[ic].eta, steps, F.n, F.np);
  floor_free(&F);
  free(xv);
  sphstab_sim_free(sim);
  return st;
}

#endif
