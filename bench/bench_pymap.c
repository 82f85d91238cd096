/* bench_pymap.c: the C side of make bench's Python comparison: a 400 x 400 growth-rate map through the library's map plan, timed. */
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
 * dt 0.1, strain -0.01 of the estimator's density.  One map plan of h/dx
 * (across) by theta (down, in radians) at the template's dt, what
 * SPHSTAB_CELL_GROWTH, evaluated on one thread (sphstab_map_eval: per
 * h/dx one scene, then one sphstab_cell_eval a mode): the calls that
 * growth_map makes.  The map is computed once untimed (first touches of
 * memory and caches), then once timed; the time goes to stdout, the map
 * (rows of 400 doubles, one h/dx a row, native byte order) to the file
 * named by the argument, for the Python side to compare bit for bit.
 */

#define N 400
#define CELLS ((size_t)N * N)
#define STRAIN (-0.01)

static int map(double *out)
{
  static sphstab_map_cell cells[CELLS];
  sphstab_params p;
  sphstab_map_spec s;
  sphstab_map_plan *mp;
  double hdx[N], theta[N];
  size_t i, j;
  int st;
  for (i = 0; i < N; i++) {
    hdx[i] = 0.8 * (1.0 - (double)i / (N - 1.0)) + 3.2 * ((double)i / (N - 1.0));
    theta[i] = M_PI * (double)(i + 1) / N;
  }
  sphstab_params_init(&p);
  p.alpha = 0.5;
  p.epsilon = 0.01;
  p.dt = 0.1;
  p.dx = p.mass = p.rho0 = p.bulk_modulus = p.h = 1.0;
  sphstab_map_spec_init(&s);
  s.x_values = hdx;
  s.nx = N;
  s.y_axis = SPHSTAB_MAP_AXIS_THETA;
  s.y_values = theta;
  s.ny = N;
  s.angle_unit = 1.0;
  s.cfl = 0.0; /* the template's dt */
  s.strain = STRAIN;
  s.what = SPHSTAB_CELL_GROWTH;
  if ((mp = sphstab_map_plan_alloc(&p, &s, NULL)) == NULL)
    return SPHSTAB_EINVAL;
  st = sphstab_map_eval(mp, 1, cells, CELLS, NULL, NULL, NULL);
  sphstab_map_plan_free(mp);
  for (i = 0; i < N && st == SPHSTAB_OK; i++)
    for (j = 0; j < N; j++)
      out[i * N + j] = cells[j * N + i].rate; /* h/dx i, theta j */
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
