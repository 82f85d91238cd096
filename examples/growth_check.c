/* growth_check.c: predicted against measured growth rates for a list of scenes. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"
#include "finish.h"

#define PI 3.14159265358979323846

/*
 * For each scene: the analysis' fastest-growing lattice mode on a periodic
 * chain of n particles, its growth rate ln|lambda_max|/dt, and the rate
 * measured by the integrator started on that mode's eigenvector with a
 * position amplitude of 1e-10 dx and run until the mode has grown by 1e4.
 * Stable scenes are reported with their largest |lambda| (1 or less) and
 * not run.  Rates are in units of c/dx.
 */

typedef struct {
  const char *kernel;
  double h_over_dx, strain, alpha;
  sphstab_form form;
  sphstab_density density;
} scene_row;

static const scene_row rows[] = {
    {"cubic", 1.0, -0.01, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
    {"cubic", 1.0, -0.05, 0.5, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
    {"cubic", 1.0, 0.02, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
    {"cubic", 1.3, -0.03, 0.0, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION},
    {"cubic", 1.3, -0.03, 0.0, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_DENSITY_CONTINUITY},
    {"quartic", 2.7, -0.03, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
    {"quartic", 2.7, 0.03, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
    {"quartic", 2.7, -0.03, 0.0, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_DENSITY_SUMMATION},
    {"quintic", 1.5, -0.04, 0.2, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION},
    {"wendland-c2", 1.3, -0.04, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
    {"wendland-c4", 1.7, -0.04, 0.0, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION},
    {"wendland-c6", 2.2, -0.04, 0.0, SPHSTAB_FORM_DIFFERENCE, SPHSTAB_DENSITY_SUMMATION},
    {"gaussian", 1.3, -0.04, 0.0, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION},
    {"quadratic", 1.2, -0.02, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
};

static const char *form_name[] = {"paper", "asymmetric", "symmetric", "difference"};
static const char *density_name[] = {"neighbour", "summation", "continuity"};

int main(int argc, char **argv)
{
  size_t n = 512, i;
  int worst_ok = 1;
  double worst = 0;
  if (argc > 1) {
    char *end;
    double x = strtod(argv[1], &end);
    if (strcmp(argv[1], "--help") == 0 || *end != '\0' || !(x >= 16 && x <= 1e6)) {
      fprintf(strcmp(argv[1], "--help") == 0 ? stdout : stderr,
              "usage: growth_check [n]   (periodic chain of n particles, default 512, 16..1e6)\n");
      return strcmp(argv[1], "--help") == 0 ? finish_output("growth_check") : 2;
    }
    n = (size_t)x;
  }
  printf("%-12s %5s %7s %5s %-10s %-10s %7s %14s %14s %9s\n", "kernel", "h/dx", "strain", "alpha",
         "form", "density", "theta", "predicted", "measured", "rel.diff");
  for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
    const scene_row *r = &rows[i];
    sphstab_params p;
    sphstab_scene *s;
    sphstab_sim *sim;
    sphstab_verdict v;
    double c, th, rate, thk, want, *a, dtmax;
    size_t k, nsteps, done;
    sphstab_growth_fit fit;
    int st;

    sphstab_params_init(&p);
    p.kernel = sphstab_kernel_find(r->kernel);
    p.h = r->h_over_dx * p.dx;
    p.alpha = r->alpha;
    p.form = r->form;
    p.density = r->density;
    s = sphstab_scene_alloc(&p, &st);
    if (s == NULL) {
      fprintf(stderr, "growth_check: %s\n", sphstab_strerror(st));
      return 1;
    }
    p.rho0 = sphstab_scene_density(s) * (1.0 - r->strain);
    sphstab_scene_set_params(s, &p);
    c = sphstab_scene_sound_speed(s);
    p.dt = 0.2 * p.dx / c;
    sphstab_scene_set_params(s, &p);
    sphstab_stability(s, &v, &dtmax);
    sphstab_max_growth(s, &th, &rate);
    printf("%-12s %5.2f %+7.3f %5.2f %-10s %-10s ", r->kernel, r->h_over_dx, r->strain, r->alpha,
           form_name[r->form], density_name[r->density]);
    if (rate <= 0.0) {
      printf("%7s %14s %14s %9s  %s (dt = %.3g dt_max)\n", "-", "0", "-", "-",
             v == SPHSTAB_MARGINAL ? "marginal" : "stable", p.dt / dtmax);
      sphstab_scene_free(s);
      continue;
    }
    k = (size_t)floor(th / (2 * PI) * (double)n + 0.5);
    if (k == 0)
      k = 1;
    thk = 2 * k == n ? PI : 2 * PI * (double)k / (double)n;
    sphstab_growth_rate(s, thk, &want);
    sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, &st);
    if (sim == NULL) {
      fprintf(stderr, "growth_check: %s\n", sphstab_strerror(st));
      return 1;
    }
    nsteps = (size_t)(log(1e4) / (want * p.dt)) + 1;
    a = malloc((nsteps + 1) * sizeof *a);
    if (a == NULL)
      return 1;
    st = sphstab_sim_set_eigenmode(sim, s, k, 1e-10 * p.dx);
    if (st == SPHSTAB_OK)
      st = sphstab_sim_record(sim, nsteps, SPHSTAB_RECORD_MODE_POSITION, k, a, &done);
    if (st == SPHSTAB_OK)
      st = sphstab_fit_growth(a, nsteps + 1, p.dt, &fit);
    if (st != SPHSTAB_OK) {
      printf("%7.4f %14.8g %14s %9s  %s\n", thk, want * p.dx / c, "-", "-", sphstab_strerror(st));
      worst_ok = 0;
    } else {
      double rel = fabs(fit.rate - want) / want;
      worst = fmax(worst, rel);
      printf("%7.4f %14.8g %14.8g %9.2e\n", thk, want * p.dx / c, fit.rate * p.dx / c, rel);
    }
    free(a);
    sphstab_sim_free(sim);
    sphstab_scene_free(s);
  }
  printf("worst relative difference: %.2e over periodic chains of %zu particles\n", worst, n);
  return finish_output("growth_check") != 0 || !worst_ok ? 1 : 0;
}
