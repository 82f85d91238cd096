/* bench_pymap.c: the C side of make bench's Python comparison: a 400 x 400 growth-rate map through the batch calls, timed. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"
#include "sphstab.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * The map of bench/bench_pymap.py, which runs this program and the same
 * map through the Python package (sphstab.growth_map) in turn: rows h/dx
 * = 0.8 + 2.4 i / 399, columns theta = pi (j + 1) / 400; cubic kernel,
 * paper form, neighbour density, dx = m = K = 1, alpha 0.5, epsilon 0.01,
 * dt 0.1, strain -0.01 of the estimator's density.  One scene: per row
 * sphstab_scene_set_params with the row's h (a geometry re-plan),
 * sphstab_scene_set_material with rho0 = rho (1 - strain), and one
 * sphstab_growth_rate_n over the row's 400 modes.  The map is computed
 * once untimed (first touches of memory and caches), then once timed; the
 * time goes to stdout, the map (rows of 400 doubles, native byte order)
 * to the file named by the argument, for the Python side to compare bit
 * for bit.
 */

#define N 400
#define CELLS ((size_t)N * N)
#define STRAIN (-0.01)

static int map(double *out)
{
  sphstab_params p;
  sphstab_scene *sc;
  double theta[N];
  int i, st = SPHSTAB_OK;
  for (i = 0; i < N; i++)
    theta[i] = M_PI * (i + 1) / N;
  sphstab_params_init(&p);
  p.alpha = 0.5;
  p.epsilon = 0.01;
  p.dt = 0.1;
  p.rho0 = 1.0;
  p.h = 0.8;
  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL)
    return st;
  for (i = 0; i < N && st == SPHSTAB_OK; i++) {
    p.h = 0.8 * (1.0 - i / (N - 1.0)) + 3.2 * (i / (N - 1.0));
    if ((st = sphstab_scene_set_params(sc, &p)) == SPHSTAB_OK &&
        (st = sphstab_scene_set_material(sc, sphstab_scene_density(sc) * (1.0 - STRAIN), 1.0)) ==
            SPHSTAB_OK)
      st = sphstab_growth_rate_n(sc, N, theta, 1, out + (size_t)i * N, 1);
  }
  sphstab_scene_free(sc);
  return st;
}

int main(int argc, char **argv)
{
  static double out[CELLS];
  double t0, t1;
  FILE *f;
  int st = bench_args(argc, argv, 1,
                      "MAP.bin\nA 400 x 400 growth-rate map through the batch calls; "
                      "prints its time in seconds, writes the map to MAP.bin.\n");
  if (st >= 0)
    return st;
  if (argc != 2) {
    fprintf(stderr, "%s: give the map's output file\n", argv[0]);
    return 2;
  }
  if ((st = map(out)) != SPHSTAB_OK) {
    fprintf(stderr, "bench_pymap: %s\n", sphstab_strerror(st));
    return 1;
  }
  t0 = now();
  st = map(out);
  t1 = now();
  if (st != SPHSTAB_OK) {
    fprintf(stderr, "bench_pymap: %s\n", sphstab_strerror(st));
    return 1;
  }
  if ((f = bench_open(argv[1])) == NULL)
    return 1;
  if (fwrite(out, sizeof out[0], CELLS, f) != CELLS || fclose(f) != 0) {
    perror(argv[1]);
    return 1;
  }
  printf("%.9g\n", t1 - t0);
  return 0;
}
