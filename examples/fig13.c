/* fig13.c: the paper's Fig. 1.3: velocity history of a kicked particle for several initial strains. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"
#include "finish.h"

/*
 * Swegle, Hicks & Attaway's 1D test: a uniform chain under initial stress,
 * the particles within one support of each end held in place, no
 * viscosity, the cubic kernel with h = dx, the paper's scheme, and a
 * velocity perturbation of 1e-10 (in units of the sound speed) on the
 * middle particle.  In tension the velocity grows exponentially by many
 * orders of magnitude and then levels off for a while; the particles do
 * not clump: with this scheme (paper form, neighbour density) they pass
 * through each other soon after (first at t = 66.6 dx/c at strain -0.04)
 * and the kinetic energy keeps growing (docs/theory.md section 16,
 * tools/kick).  In compression the velocity does not grow.
 *
 * Output (CSV, one block per strain, blocks separated by two blank lines
 * for gnuplot's `index`): time,strain,velocity.  examples/fig13.gp plots it.
 * A summary per strain goes to stderr with the analysis' fastest growth
 * rate and the measured one.
 */

static void usage(FILE *f)
{
  fprintf(f, "usage: fig13 [--n N] [--time T] [--every K] [--strains s1,s2,...]\n"
             "  the paper's kicked-particle test; CSV time,strain,velocity on stdout\n"
             "  --n N         particles (default 101)\n"
             "  --time T      duration in units of dx/c (default 400)\n"
             "  --every K     print every K-th step (default 10)\n"
             "  --strains L   volume strains 1 - rho0/rho, negative = tension\n"
             "                (default -0.04,-0.02,-0.01,-0.005,0.005,0.01,0.02,0.04)\n");
}

/* Parse a positive number; 0 on failure. */
static int number(const char *s, double *x)
{
  char *end;
  *x = strtod(s, &end);
  return end != s && *end == '\0' && isfinite(*x);
}

int main(int argc, char **argv)
{
  double strains[32] = {-0.04, -0.02, -0.01, -0.005, 0.005, 0.01, 0.02, 0.04};
  size_t nstrain = 8, n = 101, every = 10, is;
  double duration = 400.0;
  int i;

  for (i = 1; i < argc; i++) {
    double x;
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return finish_output("fig13");
    }
    if (i + 1 < argc && strcmp(argv[i], "--n") == 0 && number(argv[i + 1], &x) && x >= 7 &&
               x <= 1e6) {
      n = (size_t)x;
      i++;
    } else if (i + 1 < argc && strcmp(argv[i], "--time") == 0 && number(argv[i + 1], &x) && x > 0 &&
               x <= 1e6) {
      duration = x;
      i++;
    } else if (i + 1 < argc && strcmp(argv[i], "--every") == 0 && number(argv[i + 1], &x) &&
               x >= 1 && x <= 1e9) {
      every = (size_t)x;
      i++;
    } else if (i + 1 < argc && strcmp(argv[i], "--strains") == 0) {
      char *copy = malloc(strlen(argv[i + 1]) + 1), *tok;
      if (copy == NULL)
        return 1;
      strcpy(copy, argv[i + 1]);
      nstrain = 0;
      for (tok = strtok(copy, ","); tok; tok = strtok(NULL, ",")) {
        if (nstrain == 32 || !number(tok, &x) || x <= -1 || x >= 1) {
          fprintf(stderr, "fig13: --strains: '%s' is not a list of up to 32 strains in (-1, 1)\n",
                  argv[i + 1]);
          free(copy);
          return 2;
        }
        strains[nstrain++] = x;
      }
      free(copy);
      if (nstrain == 0) {
        fprintf(stderr, "fig13: --strains: empty list\n");
        return 2;
      }
      i++;
    } else {
      fprintf(stderr, "fig13: invalid option or value: '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    }
  }

  printf("time,strain,velocity\n");
  for (is = 0; is < nstrain; is++) {
    sphstab_params p;
    sphstab_scene *s;
    sphstab_sim *sim;
    sphstab_growth_fit fit;
    double c, theta, rate, *v;
    size_t nsteps, done, k;
    int st;

    sphstab_params_init(&p); /* cubic, h = dx = 1, paper form, neighbour density */
    p.rho0 = p.mass / p.dx * (1.0 - strains[is]);
    s = sphstab_scene_alloc(&p, &st);
    if (s == NULL) {
      fprintf(stderr, "fig13: %s\n", sphstab_strerror(st));
      return 1;
    }
    c = sphstab_scene_sound_speed(s);
    p.dt = 0.1 * p.dx / c;
    sphstab_scene_set_params(s, &p);
    sphstab_max_growth(s, &theta, &rate);
    sim = sphstab_sim_alloc(&p, n, SPHSTAB_FIXED_ENDS, &st);
    if (sim == NULL) {
      fprintf(stderr, "fig13: %s\n", sphstab_strerror(st));
      sphstab_scene_free(s);
      return 1;
    }
    nsteps = (size_t)(duration * p.dx / c / p.dt);
    v = malloc((nsteps + 1) * sizeof *v);
    if (v == NULL)
      return 1;
    sphstab_sim_kick(sim, n / 2, 1e-10 * c);
    st = sphstab_sim_record(sim, nsteps, SPHSTAB_RECORD_VELOCITY, n / 2, v, &done);
    if (st != SPHSTAB_OK)
      fprintf(stderr, "fig13: strain %g: stopped after %zu steps: %s\n", strains[is], done,
              sphstab_strerror(st));
    if (is > 0)
      printf("\n\n");
    for (k = 0; k <= done; k += every)
      printf("%.6g,%g,%.6e\n", (double)k * p.dt * c / p.dx, strains[is], v[k] / c);
    if (strains[is] < 0 && sphstab_fit_growth(v, done + 1, p.dt, &fit) == SPHSTAB_OK)
      fprintf(stderr, "strain %+g: fastest growth %.5g c/dx, measured %.5g c/dx over t = %.4g..%.4g\n",
              strains[is], rate * p.dx / c, fit.rate * p.dx / c, (double)fit.first * p.dt * c / p.dx,
              (double)fit.last * p.dt * c / p.dx);
    else
      fprintf(stderr, "strain %+g: fastest growth %.5g c/dx (no growth expected)\n", strains[is],
              rate * p.dx / c);
    free(v);
    sphstab_sim_free(sim);
    sphstab_scene_free(s);
  }
  return finish_output("fig13");
}
