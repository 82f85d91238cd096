/* bench_map.c: what the plan buys: map throughput of planned scenes against naive per-cell evaluation (docs/benchmarks.md). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "sphstab.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * Two maps, each N x N cells, N = 100 and 1000:
 *   strain: rows h/dx in [0.8, 3.0], columns strain in [-0.1, 0.1]; the cell
 *           is the growth rate of the 2 dx mode, theta = pi;
 *   theta:  rows h/dx in [0.8, 3.0], columns theta in (0, pi] at strain
 *           -0.01 (tension); the cell is the growth rate at theta;
 * and the same two with h/dx in [0.8, 20] (1 to 39 shells instead of 1 to
 * 5), to show how the ratios grow with the number of shells.
 * Scene: cubic kernel, paper form, neighbour density, dx = 1, m = 1, K = 1,
 * alpha = 0.5, epsilon = 0.01, dt = 0.1 (viscosity on, so that r is
 * computed as well as s).  Methods:
 *   planned: one scene per row (sphstab_scene_set_params with the row's h:
 *            a geometry re-plan); per cell, for the strain map,
 *            sphstab_scene_set_material with the cell's rho0 (the O(1)
 *            update of the stress state alone) and sphstab_growth_rate(s, pi)
 *            (the plan's odd-shell sums, O(1)); for the theta map,
 *            sphstab_growth_rate(s, theta) (one O(n) pass over the shells);
 *   alloc:   sphstab_scene_alloc, sphstab_growth_rate, sphstab_scene_free per
 *            cell (rebuilds the plan, including its search grid, every time);
 *   direct:  the formulas of docs/theory.md sections 4 and 12 per cell with nothing kept:
 *            W' and W'' from sphstab_kernel_eval for every shell, cos and sin
 *            of j theta for every shell and every term, the roots of the
 *            quadratic (what an implementation without a plan does).
 * The naive methods run on every k-th row and column of the larger maps
 * (k in the table: the same mix of h/dx, fewer cells); cells per second is
 * what is compared.  Each method runs REPS times, interleaved, and the
 * medians are reported; the ratio is the median of the per-repetition
 * ratios (same run).  The values of the three methods are compared
 * (max |difference| / max |value| over the evaluated cells) as a sanity
 * check.  The parts of a planned cell are timed too: set_params with a new
 * rho0, and growth_rate at pi and at theta.
 *
 * Output: a TSV file (argv[1]) that bench/report.sh turns into the
 * benchmark report (docs/benchmarks.md); a summary on stdout.
 */

#define REPS 5
#define X0 0.8

static void base_params(sphstab_params *p)
{
  sphstab_params_init(p);
  p->alpha = 0.5;
  p->epsilon = 0.01;
  p->dt = 0.1;
}

typedef struct {
  int theta_map; /* 0: h/dx x strain at theta = pi; 1: h/dx x theta */
  int n;         /* cells per side of the map */
  int stride;    /* evaluate rows and columns 0, stride, 2 stride, ... */
  double x1;     /* h/dx from X0 to x1 */
} map;

static double row_eta(const map *m, int i) { return X0 + (m->x1 - X0) * i / (m->n - 1); }
static double col_strain(const map *m, int j) { return -0.1 + 0.2 * j / (m->n - 1); }
static double col_theta(const map *m, int j) { return M_PI * (j + 1) / m->n; }

/* The cell's parameters and angle. */
static void cell(const map *m, int i, int j, sphstab_params *p, double *theta)
{
  double strain = m->theta_map ? -0.01 : col_strain(m, j);
  base_params(p);
  p->h = row_eta(m, i) * p->dx;
  p->rho0 = p->mass / p->dx * (1.0 - strain);
  *theta = m->theta_map ? col_theta(m, j) : M_PI;
}

/* Naive direct sums for the paper form and neighbour density. */
static double direct_rate(const sphstab_params *p, double theta)
{
  const sphstab_kernel *k = sphstab_kernel_find("cubic");
  double kappa = sphstab_kernel_support(k), rho = p->mass / p->dx;
  double T = -p->bulk_modulus * (1.0 - p->rho0 / rho), c = sqrt(p->bulk_modulus * p->rho0) / rho;
  double g = -p->bulk_modulus * p->rho0 / (rho * rho) / (rho * rho);
  double sK = 0, S1 = 0, rr = 0, s, r, B, C, D, lm;
  int j;
  for (j = 1; j * p->dx < kappa * p->h; j++) {
    double u = j * p->dx, w1, w2, nu;
    sphstab_kernel_eval(k, 1, u, p->h, NULL, &w1, &w2);
    nu = p->alpha * rho * c * p->h * u * u / (u * u + p->epsilon * p->h * p->h);
    sK += w2 * (1.0 - cos(j * theta));
    S1 += w1 * sin(j * theta);
    rr += nu * w1 / u * (cos(j * theta) - 1.0);
  }
  s = 2.0 * p->mass * T / (rho * rho) * sK - 2.0 * g * rho * rho * S1 * sin(theta);
  r = 2.0 * p->mass / (rho * rho) * rr;
  B = 1.0 + (s * p->dt * p->dt - r * p->dt) / 2.0;
  C = 1.0 - r * p->dt;
  D = B * B - C;
  lm = D >= 0 ? log(fabs(B) + sqrt(D)) : 0.5 * log(C);
  return lm / p->dt;
}

/* One pass of a method over the map; returns the number of cells and
 * stores the values in out (indexed by evaluated cell). */
static long run_planned(const map *m, double *out)
{
  sphstab_params p;
  sphstab_scene *s = NULL;
  long nc = 0;
  int i, j, st;
  for (i = 0; i < m->n; i += m->stride) {
    double theta;
    cell(m, i, 0, &p, &theta);
    if (s == NULL)
      s = sphstab_scene_alloc(&p, &st);
    else
      sphstab_scene_set_params(s, &p); /* new h: the row's geometry */
    for (j = 0; j < m->n; j += m->stride) {
      if (!m->theta_map) {
        cell(m, i, j, &p, &theta);
        sphstab_scene_set_material(s, p.rho0, p.bulk_modulus); /* new rho0: O(1) */
      } else {
        theta = col_theta(m, j);
      }
      sphstab_growth_rate(s, theta, &out[nc++]);
    }
  }
  sphstab_scene_free(s);
  return nc;
}

static long run_alloc(const map *m, double *out)
{
  long nc = 0;
  int i, j, st;
  for (i = 0; i < m->n; i += m->stride)
    for (j = 0; j < m->n; j += m->stride) {
      sphstab_params p;
      double theta;
      sphstab_scene *s;
      cell(m, i, j, &p, &theta);
      s = sphstab_scene_alloc(&p, &st);
      sphstab_growth_rate(s, theta, &out[nc++]);
      sphstab_scene_free(s);
    }
  return nc;
}

static long run_direct(const map *m, double *out)
{
  long nc = 0;
  int i, j;
  for (i = 0; i < m->n; i += m->stride)
    for (j = 0; j < m->n; j += m->stride) {
      sphstab_params p;
      double theta;
      cell(m, i, j, &p, &theta);
      out[nc++] = direct_rate(&p, theta);
    }
  return nc;
}

/* max |a - b| / max |b| over n values (normwise: cells on the neutral line
 * are 0 up to round-off in every method). */
static double max_reldiff(const double *a, const double *b, long n)
{
  double big = 0, worst = 0;
  long i;
  for (i = 0; i < n; i++) {
    big = fmax(big, fabs(b[i]));
    worst = fmax(worst, fabs(a[i] - b[i]));
  }
  return big > 0 ? worst / big : worst;
}

/* The loops of parts(): N calls of kind k on the scene s of p (0
 * set_params with a new rho0, 1 set_material with the same change by
 * the O(1) path, 2 growth_rate at pi, 3 at an interior theta), the rates'
 * sum out (so that no call is dropped). */
enum { PART_N = 200000 };
static double part_loop(int k, sphstab_scene *s, sphstab_params *p)
{
  double g, sink = 0.0;
  int i;
  switch (k) {
  case 0:
    for (i = 0; i < PART_N; i++) {
      p->rho0 = 1.0 + 1e-7 * i;
      sphstab_scene_set_params(s, p);
    }
    break;
  case 1:
    for (i = 0; i < PART_N; i++)
      sphstab_scene_set_material(s, 1.0 + 1e-7 * i, p->bulk_modulus);
    break;
  case 2:
    for (i = 0; i < PART_N; i++) {
      sphstab_growth_rate(s, M_PI, &g);
      sink += g;
    }
    break;
  default:
    for (i = 0; i < PART_N; i++) {
      sphstab_growth_rate(s, 1.0 + 1e-7 * i, &g);
      sink += g;
    }
  }
  return sink;
}

/* Median time in ns of each of part_loop's calls on the scene of h/dx =
 * eta, into t[4]. */
static void parts(double eta, double *t)
{
  double tk[4][REPS], sink = 0;
  sphstab_params p;
  sphstab_scene *s;
  int rep, k, st;
  base_params(&p);
  p.h = eta * p.dx;
  s = sphstab_scene_alloc(&p, &st);
  for (rep = 0; rep < REPS; rep++)
    for (k = 0; k < 4; k++) {
      double t0 = now();
      sink += part_loop(k, s, &p);
      tk[k][rep] = (now() - t0) / PART_N * 1e9;
    }
  if (sink != sink)
    printf("(NaN)\n");
  sphstab_scene_free(s);
  for (k = 0; k < 4; k++)
    t[k] = median(tk[k], REPS);
}

/* bench_map --only part KIND ETA (KIND set, mat, pi or theta: one of
 * part_loop's loops, once, at h/dx ETA) or --only planned ROW (one planned
 * pass over row ROW of the table): one figure alone, for callgrind.
 * Returns the exit status, or -1 for other arguments. */
static int only(int argc, char **argv, const map *rows, int nrows)
{
  static const char *const kinds[4] = {"set", "mat", "pi", "theta"};
  int k;
  if (argc < 2 || strcmp(argv[1], "--only") != 0)
    return -1;
  if (argc == 5 && strcmp(argv[2], "part") == 0) {
    sphstab_params p;
    sphstab_scene *s;
    int st;
    for (k = 0; k < 4 && strcmp(argv[3], kinds[k]) != 0; k++)
      ;
    base_params(&p);
    p.h = atof(argv[4]) * p.dx;
    if (k == 4 || (s = sphstab_scene_alloc(&p, &st)) == NULL) {
      fprintf(stderr, "%s: --only part: set, mat, pi or theta, and an h/dx\n", argv[0]);
      return 2;
    }
    printf("%.17g\n", part_loop(k, s, &p));
    sphstab_scene_free(s);
    return 0;
  }
  if (argc == 4 && strcmp(argv[2], "planned") == 0 && (k = atoi(argv[3])) >= 0 && k < nrows) {
    double *v = (double *)malloc((size_t)rows[k].n * (size_t)rows[k].n * sizeof *v), sum = 0.0;
    long n, i;
    if (v == NULL)
      return 1;
    n = run_planned(&rows[k], v);
    for (i = 0; i < n; i++)
      sum += v[i];
    printf("%ld cells, sum %.17g\n", n, sum);
    free(v);
    return 0;
  }
  fprintf(stderr, "%s: --only part KIND ETA or --only planned ROW (0 to %d)\n", argv[0], nrows - 1);
  return 2;
}

int main(int argc, char **argv)
{
  static const struct {
    int theta_map, n, stride_direct, stride_alloc;
    double x1;
  } rows[] = {
      {0, 100, 1, 1, 3.0},    {0, 1000, 10, 10, 3.0},   {1, 100, 1, 1, 3.0},
      {1, 1000, 10, 10, 3.0}, {0, 100, 1, 10, 20.0},    {0, 1000, 10, 100, 20.0},
      {1, 100, 1, 10, 20.0},  {1, 1000, 10, 100, 20.0},
  };
  FILE *tsv = stdout;
  map planned[sizeof rows / sizeof rows[0]];
  size_t r;
  int st;
  for (r = 0; r < sizeof rows / sizeof rows[0]; r++) {
    planned[r].theta_map = rows[r].theta_map;
    planned[r].n = rows[r].n;
    planned[r].stride = 1;
    planned[r].x1 = rows[r].x1;
  }
  if ((st = only(argc, argv, planned, (int)(sizeof rows / sizeof rows[0]))) >= 0)
    return st;
  st = bench_args(argc, argv, 1,
                  "[TSV] | --only part set|mat|pi|theta ETA | --only planned ROW\n"
                  "Map throughput of planned scenes against naive per-cell evaluation;\n"
                  "the table as TSV into the file TSV (default: standard output), a summary\n"
                  "on standard output.  Run by make bench (bench/report.sh).  --only: one\n"
                  "figure alone, for callgrind: 200000 calls of a part at h/dx ETA\n"
                  "(set_params with a new rho0, set_material, growth_rate at pi or inside),\n"
                  "or one planned pass over row ROW (0-7) of the table.\n");
  if (st >= 0)
    return st;
  if (argc > 1 && (tsv = bench_open(argv[1])) == NULL)
    return 1;
  fprintf(tsv, "# map\thdx_max\tn\tstride_direct\tstride_alloc\tplanned_cps\talloc_cps\tdirect_cps"
               "\tratio_alloc\tratio_direct\tdiff_alloc\tdiff_direct\n");
  for (r = 0; r < sizeof rows / sizeof rows[0]; r++) {
    map full, sa, sd;
    double tp[REPS], ta[REPS], td[REPS], ra[REPS], rd[REPS], da, dd;
    double *vp, *vs, *va, *vd;
    long np, ns;
    int rep;
    full = planned[r];
    sa = sd = full;
    sa.stride = rows[r].stride_alloc;
    sd.stride = rows[r].stride_direct;
    vp = (double *)malloc((size_t)full.n * (size_t)full.n * sizeof *vp);
    vs = (double *)malloc((size_t)full.n * (size_t)full.n * sizeof *vs);
    va = (double *)malloc((size_t)full.n * (size_t)full.n * sizeof *va);
    vd = (double *)malloc((size_t)full.n * (size_t)full.n * sizeof *vd);
    if (!vp || !vs || !va || !vd) {
      free(vp);
      free(vs);
      free(va);
      free(vd);
      return 1;
    }
    for (rep = 0; rep < REPS; rep++) {
      double t0 = now();
      np = run_planned(&full, vp);
      tp[rep] = (double)np / (now() - t0);
      t0 = now();
      ns = run_alloc(&sa, va);
      ta[rep] = (double)ns / (now() - t0);
      t0 = now();
      ns = run_direct(&sd, vd);
      td[rep] = (double)ns / (now() - t0);
      ra[rep] = tp[rep] / ta[rep];
      rd[rep] = tp[rep] / td[rep];
    }
    /* The planned values at the naive methods' cells, for the sanity check. */
    ns = run_planned(&sa, vs);
    da = max_reldiff(va, vs, ns);
    ns = run_planned(&sd, vs);
    dd = max_reldiff(vd, vs, ns);
    fprintf(tsv, "%s\t%g\t%d\t%d\t%d\t%.4g\t%.4g\t%.4g\t%.3g\t%.3g\t%.2g\t%.2g\n",
            full.theta_map ? "theta" : "strain", full.x1, full.n, sd.stride, sa.stride,
            median(tp, REPS), median(ta, REPS), median(td, REPS), median(ra, REPS),
            median(rd, REPS), da, dd);
    fflush(tsv);
    free(vp);
    free(vs);
    free(va);
    free(vd);
  }
  {
    static const double etas[2] = {1.7, 15.3};
    static const char *const shells[2] = {"3", "30"};
    double t[4];
    int e;
    for (e = 0; e < 2; e++) {
      parts(etas[e], t);
      fprintf(tsv,
              "# parts h/dx %g (%s shells): set_params %.0f ns, set_material %.0f ns, "
              "growth_rate(pi) %.0f ns, growth_rate(theta) %.0f ns\n",
              etas[e], shells[e], t[0], t[1], t[2], t[3]);
    }
  }
  if (tsv != stdout)
    fclose(tsv);
  return 0;
}
