/* seed2d.c: the seed paper's Figs. 1.1-1.2: a 2D elastic body under a uniform tension and, apart, compression, its boundary layer held, one central particle kicked; the kicked particle's velocity against the analysis' fastest growth, and the particles after the growth. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"
#include "finish.h"

/*
 * Usage: seed2d [OUTDIR]
 *
 * Swegle, Hicks & Attaway's first experiment, in dimensionless units (dx,
 * the bulk modulus K and the particle mass are 1, so the density and the
 * sound speed c are about 1; velocities in c, times in dx/c): a square
 * body of 40 x 40 particles of an elastic solid (G = 0.3 K), cubic kernel
 * at h = 1.2 dx, the symmetric form with summation density, no viscosity,
 * the leapfrog at dt = 0.25 dx/c_L (c_L^2 = (K + 4G/3)/rho); the layer of
 * particles within one support of its edges (3 rows) held at the uniform
 * state, the body in vacuum beyond them.  The stress is a uniform volume
 * strain of 5 %: tension (rho0 = 1.05 rho) and, in a second run,
 * compression (rho0 = 0.95 rho).  The central particle is kicked along x
 * with v = 1e-10 c.
 *
 * The prediction is the analysis' fastest growth over the lattice's modes
 * (sphstab_max_growth_k of the same scheme; the example may use the
 * analysis, the integrator never does).  In tension it lies at the zone
 * boundary X = (pi, 0)/dx, where the kernel's odd sums vanish and the
 * shear modulus drops out; in compression at h = 1.2 dx the analysis finds
 * no growing mode (at h = 1.0 dx and 1.3 dx the square lattice does grow in
 * compression, through a zone-boundary and a transverse mode that G does
 * not cure), so the compressed body stays still: the seed's observation
 * holds for this lattice and h only.
 *
 * The measurement: the kick is a point source, which excites every mode
 * at once, so near a quadratic maximum of the growth over the 2D zone its
 * velocity is a Laplace integral, v(t) ~ exp(gamma t) / t: ln |v| rises
 * with slope gamma - 1/t (6 % below gamma over this run).  The fit
 * (sphstab_fit_growth, its straightest window before |v| = 1e-4 c) is of
 * ln(t |v|), which removes that factor; the plain ln |v| fit is printed
 * too.  What remains is the finite body's: its modes are the lattice's
 * standing waves between the held layers, none exactly at X.
 *
 * Writes OUTDIR/seed2d_{initial,tension,compression}.dat (x y held per
 * particle: the start, the tension body clumped, the compressed body after
 * as many steps) and OUTDIR/seed2d_velocity.dat (time, |v| of the kicked
 * particle in tension and in compression, the predicted exponential).
 */

#define N 40        /* particles per side */
#define KICK 1e-10  /* the kick, in c */
#define LINEAR 1e-4 /* the end of the linear phase, in c */
#define MAXSTEP 4000
#define GK 0.3 /* G / K */

typedef struct {
  double *X, *xi, *v, *vk; /* sites, displacements, velocities, kicked particle's |v| per step */
  size_t count, kicked, steps;
} run;

/* The scene at volume strain eta = 1 - rho0/rho (negative: tension), with
 * G = 0.3 K. */
static void scene(sphstab_params *p, double rho, double eta)
{
  sphstab_params_init(p);
  p->dim = 2;
  p->lattice = SPHSTAB_LATTICE_SQUARE;
  p->dx = 1.0;
  p->h = 1.2;
  p->mass = 1.0;
  p->bulk_modulus = 1.0;
  p->shear_modulus = GK * p->bulk_modulus;
  p->form = SPHSTAB_FORM_SYMMETRIC;
  p->density = SPHSTAB_DENSITY_SUMMATION;
  p->rho0 = rho * (1.0 - eta);
  p->dt = 0.25 / sqrt((p->bulk_modulus * p->rho0 / rho + 4.0 * GK / 3.0) / rho);
}

static FILE *open_file(const char *dir, const char *name, char *path, size_t size)
{
  FILE *f;
  snprintf(path, size, "%s/seed2d_%s.dat", dir, name);
  if ((f = fopen(path, "w")) == NULL)
    fprintf(stderr, "seed2d: %s: %s\n", path, strerror(errno));
  return f;
}

/* The particles x y held of a run into OUTDIR/seed2d_NAME.dat. */
static int particles(const char *dir, const char *name, const run *r, const sphstab_sim *sim)
{
  char path[4096];
  FILE *f = open_file(dir, name, path, sizeof path);
  size_t i;
  if (f == NULL)
    return 1;
  fprintf(f, "# x y held (in dx)\n");
  for (i = 0; i < r->count; i++)
    fprintf(f, "%.9g %.9g %d\n", r->X[2 * i] + r->xi[2 * i], r->X[2 * i + 1] + r->xi[2 * i + 1],
            sphstab_sim_is_held(sim, i));
  return finish_file(f, "seed2d", path);
}

/* The smallest distance between two particles, O(count^2). */
static double min_pair(const run *r)
{
  double best = HUGE_VAL;
  size_t i, j;
  for (i = 0; i < r->count; i++)
    for (j = i + 1; j < r->count; j++) {
      double dx = r->X[2 * i] + r->xi[2 * i] - r->X[2 * j] - r->xi[2 * j];
      double dy = r->X[2 * i + 1] + r->xi[2 * i + 1] - r->X[2 * j + 1] - r->xi[2 * j + 1];
      best = fmin(best, dx * dx + dy * dy);
    }
  return sqrt(best);
}

/* Run the body at strain eta from the kick: until a pair is closer than
 * dx/2 (clumped) when nsteps is 0, else nsteps steps; |v| of the kicked
 * particle per step into r->vk.  The status of the library. */
static int body(const sphstab_params *p, size_t nsteps, run *r, sphstab_sim **out)
{
  sphstab_sim *sim;
  size_t i, s;
  double best = HUGE_VAL;
  int st;
  if ((sim = sphstab_sim_alloc(p, N, SPHSTAB_FIXED_ENDS, &st)) == NULL)
    return st;
  r->count = sphstab_sim_size(sim);
  sphstab_sim_sites(sim, r->X);
  for (i = 0; i < r->count; i++) { /* the particle nearest the centre */
    double dx = r->X[2 * i] - 0.5 * (N - 1), dy = r->X[2 * i + 1] - 0.5 * (N - 1);
    if (dx * dx + dy * dy < best) {
      best = dx * dx + dy * dy;
      r->kicked = i;
    }
  }
  sphstab_sim_get_field(sim, SPHSTAB_FIELD_VELOCITY, r->v);
  r->v[2 * r->kicked] += KICK;
  if ((st = sphstab_sim_set_field(sim, SPHSTAB_FIELD_VELOCITY, r->v)) != SPHSTAB_OK)
    goto done;
  for (s = 0; s <= MAXSTEP; s++) {
    sphstab_sim_get_state(sim, r->xi, r->v);
    r->vk[s] = hypot(r->v[2 * r->kicked], r->v[2 * r->kicked + 1]);
    r->steps = s;
    if (nsteps ? s == nsteps : (r->vk[s] > LINEAR && s % 4 == 0 && min_pair(r) < 0.5 * p->dx))
      break;
    if ((st = sphstab_sim_step(sim, 1)) != SPHSTAB_OK)
      break;
  }
done:
  *out = sim;
  return st;
}

/* The analysis' fastest mode of p: its theta and rate, and dt_max. */
static int predict(const sphstab_params *p, double *theta, double *rate, double *dtmax)
{
  sphstab_scene *sc;
  int st;
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
    return st;
  if ((st = sphstab_max_growth_k(sc, theta, rate)) == SPHSTAB_OK)
    st = sphstab_dt_max(sc, dtmax);
  sphstab_scene_free(sc);
  return st;
}

int main(int argc, char **argv)
{
  const char *dir = argc > 1 ? argv[1] : ".";
  sphstab_params p, pt, pc;
  sphstab_scene *sc;
  sphstab_sim *st_sim = NULL, *sc_sim = NULL;
  run rt, rc;
  sphstab_growth_fit fit, plain;
  double rho, th_t[2], th_c[2], gt, gc, dtt, dtc, vmax = 0.0, *buf;
  size_t i, nlin;
  int st, status = 1;
  char path[4096];
  FILE *f;

  if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
    printf(
        "usage: seed2d [OUTDIR]\n"
        "The seed paper's Figs. 1.1-1.2: a 40 x 40 elastic body (square lattice, cubic kernel,\n"
        "h = 1.2 dx, G = 0.3 K) in 5%% tension and in 5%% compression, its boundary layer held,\n"
        "the central particle kicked by 1e-10 c: its velocity against the analysis' fastest\n"
        "growth, and the particles after the growth, in OUTDIR (default .):\n"
        "seed2d_{initial,tension,compression,velocity}.dat.\n");
    return finish_output("seed2d");
  }
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
    fprintf(stderr, "usage: seed2d [OUTDIR]\n");
    return 2;
  }
  /* The uniform density of the lattice (the scene's at any strain). */
  scene(&p, 1.0, 0.0);
  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL) {
    fprintf(stderr, "seed2d: %s\n", sphstab_strerror(st));
    return 1;
  }
  rho = sphstab_scene_density(sc);
  sphstab_scene_free(sc);
  scene(&pt, rho, -0.05);
  scene(&pc, rho, 0.05);
  buf = (double *)malloc((2 * 3 * 2 * N * N + 2 * (MAXSTEP + 1)) * sizeof *buf);
  if (buf == NULL)
    return 1;
  rt.X = buf;
  rt.xi = rt.X + 2 * N * N;
  rt.v = rt.xi + 2 * N * N;
  rc.X = rt.v + 2 * N * N;
  rc.xi = rc.X + 2 * N * N;
  rc.v = rc.xi + 2 * N * N;
  rt.vk = rc.v + 2 * N * N;
  rc.vk = rt.vk + MAXSTEP + 1;
  if ((st = predict(&pt, th_t, &gt, &dtt)) != SPHSTAB_OK ||
      (st = predict(&pc, th_c, &gc, &dtc)) != SPHSTAB_OK ||
      (st = body(&pt, 0, &rt, &st_sim)) != SPHSTAB_OK ||
      (st = body(&pc, rt.steps, &rc, &sc_sim)) != SPHSTAB_OK) {
    fprintf(stderr, "seed2d: %s\n", sphstab_strerror(st));
    goto fail;
  }
  for (nlin = 0; nlin < rt.steps && rt.vk[nlin] < LINEAR; nlin++)
    rt.v[nlin] = (double)nlin * pt.dt * rt.vk[nlin]; /* t |v| (rt.v: scratch now) */
  for (i = 0; i <= rc.steps; i++)
    vmax = fmax(vmax, rc.vk[i]);
  if (sphstab_fit_growth(rt.vk, nlin, pt.dt, &plain) != SPHSTAB_OK)
    plain.rate = (double)NAN;
  st = sphstab_fit_growth(rt.v + 1, nlin - 1, pt.dt, &fit);
  fit.first++;
  fit.last++;

  printf("seed2d: square body %d x %d, cubic kernel h = %.2g dx, G = %.2g K, symmetric form, "
         "summation\n"
         "density, no viscosity, leapfrog dt = %.4g dx/c; held layer %s; kick 1e-10 c along x\n",
         N, N, pt.h, pt.shear_modulus, pt.dt, "3 rows");
  printf("tension (strain -0.05): predicted fastest growth %.6g per unit time at theta = (%.4f, "
         "%.4f)\n",
         gt, th_t[0], th_t[1]);
  if (st == SPHSTAB_OK)
    printf("tension: measured growth of the kicked particle's t |v| %.6g (steps %zu..%zu), "
           "relative difference %.3g (of |v| alone: %.6g, %.3g)\n",
           fit.rate, fit.first, fit.last, fit.rate / gt - 1.0, plain.rate, plain.rate / gt - 1.0);
  else
    printf("tension: fit failed (%s)\n", sphstab_strerror(st));
  printf("tension: clumped (a pair closer than dx/2) after %zu steps, t = %.4g dx/c\n", rt.steps,
         (double)rt.steps * pt.dt);
  printf("compression (strain +0.05): predicted fastest growth %.6g, dt_max %.4g\n", gc, dtc);
  printf("compression: largest |v| of the kicked particle over %zu steps %.4g of the kick\n",
         rc.steps, vmax / KICK);

  /* The kicked particle's velocities and the prediction, exp(gamma t) / t,
   * anchored at the fit's last point. */
  if ((f = open_file(dir, "velocity", path, sizeof path)) == NULL)
    goto fail;
  fprintf(f, "# t (dx/c), |v| tension, |v| compression, predicted (c)\n");
  for (i = 0; i <= rt.steps; i++)
    fprintf(f, "%.9g %.9g %.9g %.9g\n", (double)i * pt.dt, rt.vk[i], rc.vk[i],
            st == SPHSTAB_OK && i > 0
                ? rt.vk[fit.last] * exp(gt * pt.dt * ((double)i - (double)fit.last)) *
                      (double)fit.last / (double)i
                : (double)NAN);
  if (finish_file(f, "seed2d", path) != 0)
    goto fail;
  memset(rc.xi, 0, 2 * rc.count * sizeof *rc.xi);
  if (particles(dir, "initial", &(run){rc.X, rc.xi, NULL, NULL, rc.count, 0, 0}, sc_sim) != 0)
    goto fail;
  sphstab_sim_get_state(sc_sim, rc.xi, NULL);
  if (particles(dir, "tension", &rt, st_sim) != 0 ||
      particles(dir, "compression", &rc, sc_sim) != 0)
    goto fail;
  status = finish_output("seed2d");
fail:
  sphstab_sim_free(st_sim);
  sphstab_sim_free(sc_sim);
  free(buf);
  return status;
}
