/* kick.c: the paper's kicked-particle test run past saturation: when particles first cross, and the kinetic energy (public API). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"
#include "../examples/finish.h"

/*
 * The scene of examples/fig13 (cubic, h = dx = 1, mass 1, K = 1, no
 * viscosity, c dt/dx = 0.1, a chain of N particles with the particles within
 * one support of each end held in place, a velocity kick of 1e-10 c on the
 * middle particle), with a chosen momentum form, density estimator and
 * strain, run with the library's integrator (sphstab_sim_*).  After every
 * step it looks at the order of the particles: a pair of neighbours with
 * x_{i+1} <= x_i has passed through each other.  It prints every EVERY time
 * units a line
 *     t  KE  min_gap  max|v|
 * (t in dx/c, c the sound speed of the stressed state; KE = sum m v^2 / 2 of
 * all particles in units of m c^2, from the leapfrog velocity at t - dt/2;
 * min_gap = min over i of x_{i+1} - x_i in dx, negative once two particles
 * have crossed), then a summary line
 *     first_crossing T   (or "none")  ke_max KE  t_ke_max T
 * A run that blows up (a non-finite state) says so and stops there.
 */

static void usage(FILE *f)
{
  fprintf(f,
          "usage: kick [--form paper|asymmetric|symmetric|difference]\n"
          "            [--density neighbour|summation|continuity] [--strain S] [--n N]\n"
          "            [--time T] [--every T]\n"
          "  the paper's kicked-particle test (examples/fig13's scene) run with the integrator;\n"
          "  prints t, kinetic energy, smallest gap, largest |v| every T time units (dx/c)\n"
          "  and the time at which two particles first pass through each other\n"
          "  defaults: paper, neighbour, strain -0.04, n 101, time 400, every 10\n");
}

/* Parse a finite number; 0 on failure. */
static int number(const char *s, double *x)
{
  char *end;
  *x = strtod(s, &end);
  return end != s && *end == '\0' && isfinite(*x);
}

static int pick(const char *s, const char *const *names, int n)
{
  int i;
  for (i = 0; i < n; i++)
    if (strcmp(s, names[i]) == 0)
      return i;
  return -1;
}

static const char *const form_names[] = {"paper", "asymmetric", "symmetric", "difference"};
static const char *const density_names[] = {"neighbour", "summation", "continuity"};

/* Kinetic energy, smallest gap and largest |v| of a state (xi, v) of n
 * particles at spacing dx with mass m. */
static void measure(const double *xi, const double *v, size_t n, double dx, double m, double *ke,
                    double *gap, double *vmax)
{
  size_t i;
  *ke = 0.0;
  *vmax = 0.0;
  *gap = HUGE_VAL;
  for (i = 0; i < n; i++) {
    *ke += 0.5 * m * v[i] * v[i];
    *vmax = fabs(v[i]) > *vmax ? fabs(v[i]) : *vmax;
    if (i + 1 < n && dx + xi[i + 1] - xi[i] < *gap)
      *gap = dx + xi[i + 1] - xi[i];
  }
}

int main(int argc, char **argv)
{
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_sim *sim;
  double strain = -0.04, duration = 400.0, every = 10.0, c, crossing = -1.0, kemax = 0.0,
         tkemax = 0.0, *xi, *v;
  int form = 0, density = 0, st, i;
  size_t n = 101, nsteps, k, print_every;

  for (i = 1; i < argc; i += 2) {
    double x;
    const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage(stdout);
      return finish_output("kick");
    }
    if (val != NULL && strcmp(a, "--form") == 0 && (form = pick(val, form_names, 4)) >= 0) {
    } else if (val != NULL && strcmp(a, "--density") == 0 &&
               (density = pick(val, density_names, 3)) >= 0) {
    } else if (val != NULL && strcmp(a, "--strain") == 0 && number(val, &x) && x > -1 && x < 1) {
      strain = x;
    } else if (val != NULL && strcmp(a, "--n") == 0 && number(val, &x) && x >= 7 && x <= 1e6) {
      n = (size_t)x;
    } else if (val != NULL && strcmp(a, "--time") == 0 && number(val, &x) && x > 0 && x <= 1e6) {
      duration = x;
    } else if (val != NULL && strcmp(a, "--every") == 0 && number(val, &x) && x > 0 && x <= 1e6) {
      every = x;
    } else {
      fprintf(stderr, "kick: invalid option or value: '%s'%s%s\n", a, val ? " " : "",
              val ? val : "");
      usage(stderr);
      return 2;
    }
  }

  sphstab_params_init(&p); /* cubic, h = dx = 1, mass 1, K = 1, alpha = 0 */
  p.form = (sphstab_form)form;
  p.density = (sphstab_density)density;
  p.rho0 = p.mass / p.dx * (1.0 - strain);
  /* c belongs to the stressed state of the chosen estimator: plan a scene
   * to get it, as examples/fig13 does. */
  sc = sphstab_scene_alloc(&p, &st);
  if (sc == NULL) {
    fprintf(stderr, "kick: %s\n", sphstab_strerror(st));
    return 1;
  }
  c = sphstab_scene_sound_speed(sc);
  sphstab_scene_free(sc);
  p.dt = 0.1 * p.dx / c;
  sim = sphstab_sim_alloc(&p, n, SPHSTAB_FIXED_ENDS, &st);
  xi = malloc(n * sizeof *xi);
  v = malloc(n * sizeof *v);
  if (sim == NULL || xi == NULL || v == NULL) {
    fprintf(stderr, "kick: %s\n", sim == NULL ? sphstab_strerror(st) : "out of memory");
    sphstab_sim_free(sim);
    free(xi);
    free(v);
    return 1;
  }
  nsteps = (size_t)(duration * p.dx / c / p.dt + 0.5);
  print_every = (size_t)(every * p.dx / c / p.dt + 0.5);
  if (print_every == 0)
    print_every = 1;
  sphstab_sim_kick(sim, n / 2, 1e-10 * c);

  printf("# kick: form %s, density %s, strain %g, n %zu, cubic h = dx, c dt/dx = 0.1, "
         "kick 1e-10 c\n# t [dx/c]  KE [m c^2]  min_gap [dx]  max|v| [c]\n",
         form_names[form], density_names[density], strain, n);
  for (k = 0; k <= nsteps; k++) {
    double ke, gap, vmax, t = (double)k * p.dt * c / p.dx;
    if (k > 0 && (st = sphstab_sim_step(sim, 1)) != SPHSTAB_OK) {
      printf("# stopped at t = %.4g: %s\n", t, sphstab_strerror(st));
      break;
    }
    sphstab_sim_get_state(sim, xi, v);
    measure(xi, v, n, p.dx, p.mass, &ke, &gap, &vmax);
    ke /= p.mass * c * c;
    if (crossing < 0 && gap <= 0)
      crossing = t;
    if (ke > kemax) {
      kemax = ke;
      tkemax = t;
    }
    if (k % print_every == 0)
      printf("%.6g %.6e %.6f %.6e\n", t, ke, gap / p.dx, vmax / c);
  }
  if (crossing >= 0)
    printf("first_crossing %.4g", crossing);
  else
    printf("first_crossing none");
  printf(" ke_max %.4e t_ke_max %.4g\n", kemax, tkemax);
  sphstab_sim_free(sim);
  free(xi);
  free(v);
  return finish_output("kick");
}
