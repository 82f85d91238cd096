/* clump2d.c: a 2D box in tension from a small random perturbation: the dominant wave's measured growth against the analysis, the analysis' fastest wave of the box, and particle snapshots of the clumping. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"
#include "finish.h"

/*
 * Usage: clump2d [OUTDIR]
 *
 * A square lattice of 24 x 24 particles, cubic kernel at h/dx = 1.3, the
 * symmetric form with summation density, 5 % tension (rho0 = 1.05 rho), no
 * viscosity, dt = 0.3 dx / c.  Every displacement component starts as a
 * deterministic pseudo-random number of size 1e-6 dx.  The run:
 *   1. steps until the largest displacement reaches 1e-3 dx (still linear)
 *      and takes the wave (k_a = 2 pi nwave[a] / L_a) with the largest
 *      displacement amplitude: the dominant wave, found by the simulation
 *      itself.  It need not be the fastest: the random start gives each
 *      wave its own amplitude, and near the top of a flat rate surface a
 *      slower wave that started larger can still lead after the linear
 *      phase; so the program also prints the analysis' fastest wave over
 *      the box's waves (sphstab_growth_rate_k at each) and its rate;
 *   2. reruns from the same start, recording the dominant wave's amplitude
 *      each step, fits ln|amplitude| over the linear phase
 *      (sphstab_fit_growth) and prints it against sphstab_growth_rate_k,
 *      the analysis' rate at that wave;
 *   3. runs on until a displacement reaches 0.1 dx (the "during"
 *      snapshot), then a quarter of that time more and until some pair is
 *      closer than dx/4 (clumped), and writes OUTDIR/clump2d_{before,during,after}.dat (x y per particle,
 *      wrapped into the box) and OUTDIR/clump2d_growth.dat (time in dx/c,
 *      amplitude / dx, predicted amplitude / dx).
 */

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define N 24
#define START 1e-6

/* The fixed scene. */
static void scene(sphstab_params *p)
{
  sphstab_params_init(p);
  p->dim = 2;
  p->lattice = SPHSTAB_LATTICE_SQUARE;
  p->dx = 1.0;
  p->h = 1.3;
  p->mass = 1.0;
  p->bulk_modulus = 1.0;
  p->form = SPHSTAB_FORM_SYMMETRIC;
  p->density = SPHSTAB_DENSITY_SUMMATION;
  p->rho0 = 1.0; /* set from the uniform density below */
  p->dt = 0.3;
}

/* A deterministic start: xi in [-START, START] dx per component. */
static void start(double *xi, size_t m, double dx)
{
  unsigned long long s = 88172645463325252ULL;
  size_t i;
  for (i = 0; i < m; i++) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    xi[i] = START * dx * (2.0 * (double)(s >> 11) / 9007199254740992.0 - 1.0);
  }
}

/* The displacement amplitude of wave nw: sqrt of the summed squares of
 * the cos and sin projections of both components. */
static double amplitude(const sphstab_sim *sim, const long *nw)
{
  static const double ex[2] = {1, 0}, ey[2] = {0, 1};
  double c, s, t = 0;
  sphstab_sim_wave_amplitude(sim, nw, ex, SPHSTAB_FIELD_POSITION, &c, &s);
  t += c * c + s * s;
  sphstab_sim_wave_amplitude(sim, nw, ey, SPHSTAB_FIELD_POSITION, &c, &s);
  t += c * c + s * s;
  return sqrt(t);
}

static double max_abs(const double *x, size_t m)
{
  double a = 0;
  size_t i;
  for (i = 0; i < m; i++)
    a = fmax(a, fabs(x[i]));
  return a;
}

/* Smallest pair distance (minimum image), O(count^2): a few hundred
 * particles. */
static double min_pair(const double *X, const double *xi, size_t count, const double *L)
{
  double best = HUGE_VAL;
  size_t i, j, a;
  for (i = 0; i < count; i++)
    for (j = i + 1; j < count; j++) {
      double r2 = 0;
      for (a = 0; a < 2; a++) {
        double d = X[2 * i + a] + xi[2 * i + a] - X[2 * j + a] - xi[2 * j + a];
        d -= L[a] * nearbyint(d / L[a]);
        r2 += d * d;
      }
      best = fmin(best, r2);
    }
  return sqrt(best);
}

static int snapshot(const char *dir, const char *name, const double *X, const double *xi,
                    size_t count, const double *L)
{
  char path[4096];
  FILE *f;
  size_t i, a;
  snprintf(path, sizeof path, "%s/clump2d_%s.dat", dir, name);
  f = fopen(path, "w");
  if (f == NULL) {
    fprintf(stderr, "clump2d: %s: %s\n", path, strerror(errno));
    return 1;
  }
  for (i = 0; i < count; i++) {
    for (a = 0; a < 2; a++) {
      /* Shifted by dx/2 before wrapping, so that particles near their
       * sites do not flicker across the box edge. */
      double x = X[2 * i + a] + xi[2 * i + a] + 0.5;
      fprintf(f, "%s%.9g", a ? " " : "", x - L[a] * floor(x / L[a]));
    }
    fputc('\n', f);
  }
  return finish_file(f, "clump2d", path);
}

int main(int argc, char **argv)
{
  const char *dir = argc > 1 ? argv[1] : ".";
  sphstab_params p;
  sphstab_sim *sim;
  sphstab_scene *sc = NULL;
  size_t count, m, step, nlin = 0, i, done = 0, nmid = 0;
  double *X, *xi, *a, L[2], rho, best = 0, theta[2], want = (double)NAN, d, c, fast = -HUGE_VAL;
  long nw[2] = {0, 0}, nf[2] = {0, 0}, k0, k1;
  sphstab_growth_fit fit;
  int st, have_pred, rc = 1;
  FILE *g;
  char path[4096];

  if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
    printf("usage: clump2d [OUTDIR]\n"
           "A 24 x 24 square lattice in 5%% tension from a 1e-6 dx random start: the dominant\n"
           "wave's measured growth against the analysis, and particle snapshots of the\n"
           "clumping in OUTDIR (default .): clump2d_{before,during,after,growth}.dat.\n");
    return finish_output("clump2d");
  }
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
    fprintf(stderr, "usage: clump2d [OUTDIR]\n");
    return 2;
  }
  scene(&p);
  sim = sphstab_sim_alloc(&p, N, SPHSTAB_PERIODIC, &st);
  if (sim == NULL) {
    fprintf(stderr, "clump2d: %s\n", sphstab_strerror(st));
    return 1;
  }
  count = sphstab_sim_size(sim);
  m = 2 * count;
  X = (double *)malloc(3 * m * sizeof *X);
  a = (double *)malloc(100001 * sizeof *a);
  if (X == NULL || a == NULL)
    goto fail;
  xi = X + m;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  sphstab_sim_get_density(sim, xi);
  rho = xi[0]; /* uniform: every particle's summation density */
  sphstab_sim_free(sim);
  p.rho0 = 1.05 * rho; /* strain 1 - rho0/rho = -0.05: tension (0.95 rho was compression) */
  p.dt = 0.3 * p.dx / (sqrt(p.bulk_modulus * p.rho0) / rho);
  sim = sphstab_sim_alloc(&p, N, SPHSTAB_PERIODIC, &st);
  if (sim == NULL)
    goto fail;

  /* 1. The fastest wave, measured. */
  start(xi, m, p.dx);
  sphstab_sim_set_state(sim, xi, NULL);
  for (step = 0; step < 100000; step++) {
    sphstab_sim_get_state(sim, xi, NULL);
    if (max_abs(xi, m) >= 1e-3 * p.dx)
      break;
    if (sphstab_sim_step(sim, 1) != SPHSTAB_OK)
      break;
  }
  nlin = step;
  for (k0 = 0; k0 < N; k0++)
    for (k1 = -N / 2 + 1; k1 <= N / 2; k1++) {
      long w[2];
      double amp;
      w[0] = k0;
      w[1] = k1;
      if (k0 == 0 && k1 <= 0)
        continue; /* each wave once (k and -k are the same real wave); not k = 0 */
      amp = amplitude(sim, w);
      if (amp > best) {
        best = amp;
        nw[0] = k0;
        nw[1] = k1;
      }
    }
  for (i = 0; i < 2; i++)
    theta[i] = 2 * M_PI * (double)nw[i] * p.dx / L[i];

  /* 2. Its growth, against the analysis; and the analysis' fastest wave
   * of the box (each real wave once, as above). */
  sc = sphstab_scene_alloc(&p, &st);
  have_pred = sc != NULL && sphstab_growth_rate_k(sc, theta, &want) == SPHSTAB_OK;
  c = sc != NULL ? sphstab_scene_sound_speed(sc) : (double)NAN;
  for (k0 = 0; have_pred && k0 < N; k0++)
    for (k1 = -N / 2 + 1; k1 <= N / 2; k1++) {
      double th[2], r;
      if (k0 == 0 && k1 <= 0)
        continue;
      th[0] = 2 * M_PI * (double)k0 * p.dx / L[0];
      th[1] = 2 * M_PI * (double)k1 * p.dx / L[1];
      if (sphstab_growth_rate_k(sc, th, &r) == SPHSTAB_OK && r > fast) {
        fast = r;
        nf[0] = k0;
        nf[1] = k1;
      }
    }
  start(xi, m, p.dx);
  sphstab_sim_set_state(sim, xi, NULL);
  if (snapshot(dir, "before", X, xi, count, L) != 0)
    goto fail;
  snprintf(path, sizeof path, "%s/clump2d_growth.dat", dir);
  g = fopen(path, "w");
  if (g == NULL) {
    fprintf(stderr, "clump2d: %s: %s\n", path, strerror(errno));
    goto fail;
  }
  fprintf(g, "# time in dx/c (c = %.6g), amplitude of wave (%ld, %ld) / dx, predicted / dx (NaN: the analysis failed)\n",
          c, nw[0], nw[1]);
  for (step = 0; step < 100000; step++) {
    a[step] = amplitude(sim, nw);
    sphstab_sim_get_state(sim, xi, NULL);
    d = min_pair(X, xi, count, L);
    if (nmid == 0 && max_abs(xi, m) >= 0.1 * p.dx) {
      nmid = step;
      if (snapshot(dir, "during", X, xi, count, L) != 0) {
        fclose(g);
        goto fail;
      }
    }
    if (nmid > 0 && step >= nmid + nmid / 4 && d < 0.25 * p.dx)
      break;
    if (sphstab_sim_step(sim, 1) != SPHSTAB_OK)
      break;
  }
  done = step;
  /* The prediction is anchored at the end of the linear phase (step nlin),
   * past the start-up transient of the random start. */
  for (i = 0; i < done && i < 100000; i++)
    fprintf(g, "%.9g %.9g %.9g\n", (double)i * p.dt * c / p.dx, a[i] / p.dx,
            have_pred ? a[nlin] / p.dx * exp(want * ((double)i - (double)nlin) * p.dt) : (double)NAN);
  if (finish_file(g, "clump2d", path) != 0 || snapshot(dir, "after", X, xi, count, L) != 0)
    goto fail;
  /* The linear phase: from a quarter of the way to 1e-3 dx (the random
   * start's other modes have faded relative to the fastest) to there. */
  st = sphstab_fit_growth(a + nlin / 4, nlin - nlin / 4 + 1, p.dt, &fit);
  printf("clump2d: square lattice %d x %d, cubic h/dx = %g, symmetric form, summation, 5%% tension\n",
         N, N, p.h / p.dx);
  printf("dominant wave (largest measured amplitude): nwave = (%ld, %ld), theta = (%.4f, %.4f)\n",
         nw[0], nw[1], theta[0], theta[1]);
  if (st == SPHSTAB_OK)
    printf("measured growth rate: %.6g per unit time (fit over steps %zu..%zu)\n", fit.rate,
           nlin / 4 + fit.first, nlin / 4 + fit.last);
  else
    printf("measured growth rate: fit failed (%s)\n", sphstab_strerror(st));
  if (have_pred)
    printf("predicted (sphstab_growth_rate_k): %.6g, relative difference %.2g\n"
           "fastest wave of the box (analysis): nwave = (%ld, %ld), growth rate %.6g per unit time\n",
           want, st == SPHSTAB_OK ? fabs(fit.rate / want - 1) : (double)NAN, nf[0], nf[1], fast);
  else
    printf("predicted: sphstab_growth_rate_k failed\n");
  printf("0.1 dx reached after %zu steps; clumped (a pair closer than dx/4) after %zu steps, t = %.4g; snapshots in %s\n", nmid, done,
         (double)done * p.dt, dir);
  rc = finish_output("clump2d");
fail:
  sphstab_scene_free(sc);
  sphstab_sim_free(sim);
  free(X);
  free(a);
  return rc;
}
