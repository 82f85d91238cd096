/* bench_speed.c: the speed of the map paths: per-mode and batch calls against a hand-written floor loop and NumPy, the stress-state batch, planning cost, threads (docs/benchmarks.md). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "analysis/shells.h" /* sphstab__grid_sums: the planning cost before and after laziness */
#include "sphstab.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * 1. The 400 x 400 growth-rate map of the issue: rows h/dx in [0.8, 3.2],
 *    columns theta_j = pi (j + 1) / 400, the rate ln|lambda_max| / dt; cubic,
 *    paper form, neighbour density, dx = m = K = 1, rho0 = 1.01, alpha = 0.5,
 *    epsilon = 0.01, dt = 0.1.  Methods, REPS repetitions interleaved:
 *      per-mode: a scene per row (sphstab_scene_alloc), sphstab_growth_rate
 *                per cell;
 *      batch:    a scene per row, sphstab_growth_rate_n over the row;
 *      floor:    a hand-written loop of the same accuracy: per row the shell
 *                values once (sphstab_kernel_eval), per cell sin and cos of
 *                theta/2 by a rotation recurrence across the row (restarted
 *                every 16 cells), the shells by the rotation recurrence across
 *                j (restarted every 16 shells), r, s and the cancellation-free
 *                root of lib/core/roots.h inline; checked against the library;
 *      NumPy:    bench/numpy_map.py, run (--numpy) once per repetition
 *                after the library's methods: one untimed map, one timed,
 *                whose time it prints; the median of those times is taken
 *                over the same span of the machine's load as the library's
 *                (a shared machine's load moves between runs), and its map
 *                is checked against the library's here.
 * 2. The h/dx x strain map at theta = pi, 400 x 400 (strain in [-0.1, 0.1]):
 *      materials: a scene per row, sphstab_growth_rate_materials over the row;
 *      direct:    per cell the formulas with nothing kept (shell values from
 *                 sphstab_kernel_eval, cos and sin per shell, the roots);
 *    over the rows h/dx 0.8..3.2 (1 to 6 shells) and 1..1.99 (2 and 3
 *    shells, where the target is set: materials-23, direct-23).
 * 3. Planning cost against the number of shells: sphstab_scene_alloc alone
 *    (the grid is filled on first use) and alloc + the grid (what every
 *    scene cost before, when the grid was planned eagerly).
 * 4. A 3D zone search on 1 and 2 threads (sphstab_scene_set_threads).
 * Output: markdown on stdout (bench/report.sh appends it to the report).
 * Usage: bench_speed [--numpy 'PYTHON bench/numpy_map.py' NUMPY_VALUES.bin]
 *        bench_speed --only per-mode|batch|floor|materials|direct|materials-23|direct-23
 * (--numpy: the command runs as COMMAND 'NUMPY_VALUES.bin' 1 through the
 * shell, REPS times; make bench: bench/report.sh)
 * (--only runs one method once, for valgrind --tool=callgrind: instruction
 * counts repeat from run to run where timings do not).
 */

#define N 400
#define REPS 5

static void base(sphstab_params *p, double hdx)
{
  sphstab_params_init(p);
  p->alpha = 0.5;
  p->epsilon = 0.01;
  p->dt = 0.1;
  p->h = hdx * p->dx;
}

static double row_hdx(int i) { return 0.8 + 2.4 * i / (N - 1); }
/* The rows of the strain map with 2 and 3 shells (cubic: n = floor(2 h/dx)). */
static double row_hdx23(int i) { return 1.0 + 0.99 * i / (N - 1); }
static double col_theta(int j) { return M_PI * (j + 1) / N; }
static double col_strain(int j) { return -0.1 + 0.2 * j / (N - 1); }

static void per_mode(double *out)
{
  int i, j;
  for (i = 0; i < N; i++) {
    sphstab_params p;
    sphstab_scene *s;
    base(&p, row_hdx(i));
    s = sphstab_scene_alloc(&p, NULL);
    for (j = 0; j < N; j++)
      sphstab_growth_rate(s, col_theta(j), &out[i * N + j]);
    sphstab_scene_free(s);
  }
}

static void batch(double *out)
{
  double th[N];
  int i, j;
  for (j = 0; j < N; j++)
    th[j] = col_theta(j);
  for (i = 0; i < N; i++) {
    sphstab_params p;
    sphstab_scene *s;
    base(&p, row_hdx(i));
    s = sphstab_scene_alloc(&p, NULL);
    sphstab_growth_rate_n(s, N, th, 1, &out[i * N], 1);
    sphstab_scene_free(s);
  }
}

/* The hand-written floor (see the top). */
static void floor_loop(double *out)
{
  const sphstab_kernel *k = sphstab_kernel_find("cubic");
  double w1[64], w2[64], vis[64];
  int i, j, l;
  for (i = 0; i < N; i++) {
    double hdx = row_hdx(i), h = hdx, m = 1.0, K = 1.0, rho0 = 1.01, alpha = 0.5, dt = 0.1;
    double rho = 1.0, T = -K * ((rho - rho0) / rho), c = sqrt(K * rho0) / rho;
    double g = -K * rho0 / (rho * rho) / (rho * rho), aK = 2.0 * m * T / (rho * rho);
    double aP = -2.0 * g * rho * rho, aV = 2.0 * m * alpha * c / rho;
    double x = 2.0 * hdx, d = 0.5 * M_PI / N, sd = sin(d), cd = cos(d), sa = 0, ca = 1;
    int n = (int)floor(x * (1.0 + 4.0 * 2.220446049250313e-16));
    for (l = 1; l <= n; l++) {
      double u = l, w;
      sphstab_kernel_eval(k, 1, u, h, &w, &w1[l], &w2[l]);
      vis[l] = h * u * w1[l] / (u * u + 0.01 * h * h);
    }
    for (j = 0; j < N; j++) {
      double theta = col_theta(j), sj, cj, kern = 0, s1 = 0, visc = 0, sv, r, rdt, sdt2, beta, q,
             D, dm, st;
      /* sin and cos of theta/2: rotate by pi/(2N) from the previous cell. */
      if (j % 16 == 0) {
        sa = sin(0.5 * theta);
        ca = cos(0.5 * theta);
      } else {
        double t = sa * cd + ca * sd;
        ca = ca * cd - sa * sd;
        sa = t;
      }
      sj = sa;
      cj = ca;
      for (l = 1; l <= n; l++) {
        double vers;
        if (l > 1) {
          double t = sj * ca + cj * sa;
          cj = cj * ca - sj * sa;
          sj = t;
        }
        vers = 2.0 * sj * sj;
        kern += w2[l] * vers;
        s1 += w1[l] * 2.0 * sj * cj;
        visc -= vis[l] * vers;
      }
      st = 2.0 * sa * ca;
      sv = aK * kern + aP * s1 * st;
      r = aV * visc;
      rdt = r * dt;
      sdt2 = sv * dt * dt;
      beta = 0.5 * (sdt2 - rdt);
      D = sdt2 + beta * beta;
      q = sqrt(fabs(D));
      if (D >= 0) {
        dm = beta >= 0 ? beta + q : (q - beta > 0 ? sdt2 / (q - beta) : 0.0);
        out[i * N + j] = log1p(dm) / dt;
      } else {
        out[i * N + j] = 0.5 * log1p(-rdt) / dt;
      }
    }
  }
}

static void materials_rows(double *out, double (*row)(int))
{
  double rho0[N], t[1] = {M_PI};
  int i, j;
  for (j = 0; j < N; j++)
    rho0[j] = 1.0 - col_strain(j); /* rho = m / dx = 1 */
  for (i = 0; i < N; i++) {
    sphstab_params p;
    sphstab_scene *s;
    base(&p, row(i));
    s = sphstab_scene_alloc(&p, NULL);
    sphstab_growth_rate_materials(s, t, N, rho0, NULL, 1, &out[i * N], 1);
    sphstab_scene_free(s);
  }
}

static void materials(double *out) { materials_rows(out, row_hdx); }
static void materials23(double *out) { materials_rows(out, row_hdx23); }

/* Per cell, the formulas with nothing kept (bench_map.c's direct method). */
static void direct_rows(double *out, double (*row)(int))
{
  const sphstab_kernel *k = sphstab_kernel_find("cubic");
  int i, j, l;
  for (i = 0; i < N; i++)
    for (j = 0; j < N; j++) {
      double hdx = row(i), h = hdx, rho = 1.0, rho0 = 1.0 - col_strain(j), K = 1.0, m = 1.0;
      double T = -K * ((rho - rho0) / rho), c = sqrt(K * rho0) / rho, dt = 0.1, theta = M_PI;
      double g = -K * rho0 / (rho * rho) / (rho * rho), kern = 0, s1 = 0, visc = 0, sv, r, rdt,
             sdt2, beta, D, q, dm;
      int n = (int)floor(2.0 * hdx * (1.0 + 4.0 * 2.220446049250313e-16));
      for (l = 1; l <= n; l++) {
        double u = l, w, w1, w2, vers = 1.0 - cos(l * theta);
        sphstab_kernel_eval(k, 1, u, h, &w, &w1, &w2);
        kern += w2 * vers;
        s1 += w1 * sin(l * theta);
        visc += h * u * w1 / (u * u + 0.01 * h * h) * (cos(l * theta) - 1.0);
      }
      sv = 2.0 * m * T / (rho * rho) * kern - 2.0 * g * rho * rho * s1 * sin(theta);
      r = 2.0 * m * 0.5 * c / rho * visc;
      rdt = r * dt;
      sdt2 = sv * dt * dt;
      beta = 0.5 * (sdt2 - rdt);
      D = sdt2 + beta * beta;
      q = sqrt(fabs(D));
      dm = D >= 0 ? (beta >= 0 ? beta + q : (q - beta > 0 ? sdt2 / (q - beta) : 0.0)) : 0.0;
      out[i * N + j] = D >= 0 ? log1p(dm) / dt : 0.5 * log1p(-rdt) / dt;
    }
}

static void direct(double *out) { direct_rows(out, row_hdx); }
static void direct23(double *out) { direct_rows(out, row_hdx23); }

/* max |a - b| / max |b| over the map. */
static double rel_diff(const double *a, const double *b)
{
  double dmax = 0, vmax = 0;
  int i;
  for (i = 0; i < N * N; i++) {
    dmax = fmax(dmax, fabs(a[i] - b[i]));
    vmax = fmax(vmax, fabs(b[i]));
  }
  return vmax > 0 ? dmax / vmax : dmax;
}

typedef void (*method)(double *);

/* NumPy's time for one map: the shell command cmd (numpy_map.py with one
 * timed repetition) prints "numpy<TAB>seconds<TAB>1".  NAN if it cannot be
 * run, fails or prints something else. */
static double numpy_once(const char *cmd)
{
  FILE *p = popen(cmd, "r");
  char name[32];
  double t = (double)NAN;
  int reps;
  if (p == NULL)
    return t;
  if (fscanf(p, "%31s %lg %d", name, &t, &reps) != 3 || strcmp(name, "numpy") != 0 || reps != 1)
    t = (double)NAN;
  if (pclose(p) != 0)
    t = (double)NAN;
  return t;
}

/* Medians of REPS interleaved repetitions of the methods; with np_cmd, each
 * repetition also runs NumPy's map once (numpy_once), its median in
 * *np_med (NAN if any run failed). */
static void time_methods(const method *m, int nm, double **outs, double *med, const char *np_cmd,
                         double *np_med)
{
  double t[8][REPS], tn[REPS];
  int r, k, np_ok = np_cmd != NULL;
  for (r = 0; r < REPS; r++) {
    for (k = 0; k < nm; k++) {
      double t0 = now();
      m[k](outs[k]);
      t[k][r] = now() - t0;
    }
    if (np_ok) {
      tn[r] = numpy_once(np_cmd);
      np_ok = tn[r] == tn[r];
    }
  }
  for (k = 0; k < nm; k++)
    med[k] = median(t[k], REPS);
  if (np_med != NULL)
    *np_med = np_ok ? median(tn, REPS) : (double)NAN;
}

/* A 3D zone search (fcc, summation, h/dx 1.5: an unstable scene, about
 * 0.5 s serial) on a fresh scene, grid included, on 1 and 2 threads; the
 * answers must agree to the bit. */
static void zone_threads(void)
{
  double t[2][REPS], v[2][2];
  int r, k;
  for (r = 0; r < REPS; r++)
    for (k = 0; k < 2; k++) {
      sphstab_params p;
      sphstab_scene *s;
      sphstab_verdict vd;
      double t0 = now(), th[3];
      sphstab_params_init(&p);
      p.dim = 3;
      p.lattice = SPHSTAB_LATTICE_FCC;
      p.density = SPHSTAB_DENSITY_SUMMATION;
      p.h = 1.5;
      p.alpha = 0.2;
      s = sphstab_scene_alloc(&p, NULL);
      sphstab_scene_set_threads(s, k + 1);
      sphstab_stability(s, &vd, &v[k][0]);
      sphstab_max_growth_k(s, th, &v[k][1]);
      t[k][r] = now() - t0;
      sphstab_scene_free(s);
    }
  printf("A 3D search (fcc, summation density, h/dx 1.5, alpha 0.2: sphstab_stability and "
         "sphstab_max_growth_k on a fresh scene, the zone grid included), "
         "sphstab_scene_set_threads 1 and 2: %.3g s and %.3g s (medians of %d, interleaved), "
         "%.2fx; dt_max and rate %s.\n\n",
         median(t[0], REPS), median(t[1], REPS), REPS, median(t[0], REPS) / median(t[1], REPS),
         memcmp(v[0], v[1], sizeof v[0]) == 0 ? "bit for bit the same" : "DIFFERENT (a defect)");
}

static void planning(void)
{
  static const double hdx[] = {1.0, 4.0, 16.0, 64.0, 256.0, 1024.0};
  size_t i;
  printf("| shells | scene_alloc (us) | alloc + search grid (us, the eager plan before) |\n");
  printf("| --- | --- | --- |\n");
  for (i = 0; i < sizeof hdx / sizeof hdx[0]; i++) {
    double ta[REPS], tg[REPS];
    int r, reps = hdx[i] > 300 ? 1 : REPS;
    size_t n = 0;
    for (r = 0; r < reps; r++) {
      sphstab_params p;
      sphstab_scene *s;
      double t0, t1;
      base(&p, hdx[i]);
      t0 = now();
      s = sphstab_scene_alloc(&p, NULL);
      t1 = now();
      sphstab__grid_sums(s);
      tg[r] = now() - t0;
      ta[r] = t1 - t0;
      n = sphstab_scene_shells(s);
      sphstab_scene_free(s);
    }
    printf("| %zu | %.3g | %.3g |\n", n, 1e6 * median(ta, reps), 1e6 * median(tg, reps));
  }
}

int main(int argc, char **argv)
{
  double *v[5], med[5], np_time = (double)NAN;
  char np_cmd[4096];
  int k, np_run = argc == 4 && strcmp(argv[1], "--numpy") == 0;
  const char *usage = "[--numpy 'PYTHON bench/numpy_map.py' NUMPY_VALUES.bin] | "
                      "--only per-mode|batch|floor|materials|direct|materials-23|direct-23\n";
  if (argc == 2 && strcmp(argv[1], "--help") == 0) {
    printf("Usage: %s %s", argv[0], usage);
    return 0;
  }
  if (argc == 3 && strcmp(argv[1], "--only") == 0) {
    static const char *names[] = {"per-mode",  "batch",  "floor",       "materials",
                                  "direct",    "materials-23", "direct-23"};
    static const method ms[] = {per_mode, batch, floor_loop, materials, direct, materials23, direct23};
    double *o = (double *)malloc(N * N * sizeof *o);
    for (k = 0; k < 7 && o != NULL; k++)
      if (strcmp(argv[2], names[k]) == 0) {
        ms[k](o);
        free(o);
        return 0;
      }
    free(o);
    fprintf(stderr, "%s: unknown method '%s'\n", argv[0], argv[2]);
    return 2;
  }
  if (argc != 1 && !np_run) {
    fprintf(stderr, "Usage: %s %s", argv[0], usage);
    return 2;
  }
  if (np_run) {
    /* The values file is quoted for the shell; a quote in it is refused
     * rather than escaped. */
    int len = snprintf(np_cmd, sizeof np_cmd, "%s '%s' 1", argv[2], argv[3]);
    if (strchr(argv[3], '\'') != NULL || len < 0 || (size_t)len >= sizeof np_cmd) {
      fprintf(stderr, "%s: --numpy: the values file name has a quote or the command is too long\n",
              argv[0]);
      return 2;
    }
  }
  for (k = 0; k < 5; k++) {
    v[k] = (double *)malloc(N * N * sizeof *v[k]);
    if (v[k] == NULL)
      return 1;
  }
  {
    method m[3] = {per_mode, batch, floor_loop};
    time_methods(m, 3, v, med, np_run ? np_cmd : NULL, &np_time);
  }
  if (np_run) {
    FILE *g = fopen(argv[3], "rb");
    if (g == NULL || fread(v[3], sizeof(double), N * N, g) != (size_t)(N * N))
      np_time = (double)NAN;
    if (g)
      fclose(g);
    if (np_time != np_time)
      fprintf(stderr, "%s: the NumPy map (%s) failed; its row is left out\n", argv[0], np_cmd);
  }
  printf("## Speed of the map paths\n\n");
  printf("`%s` (bench/bench_speed.c, medians of %d interleaved repetitions in one run; NumPy:\n"
         "bench/numpy_map.py with Debian's /usr/bin/python3, run once in each repetition after the\n"
         "library's methods, one untimed map and one timed, so that all the medians are of the same\n"
         "span).\n\n",
         argv[0], REPS);
  printf("The 400 x 400 growth-rate map (h/dx 0.8..3.2 x theta, cubic, paper form, neighbour "
         "density, alpha 0.5, c dt/dx 0.1):\n\n");
  printf("| method | time (ms) | cells per second | max difference from per-mode (relative) |\n");
  printf("| --- | --- | --- | --- |\n");
  printf("| per-mode calls | %.3g | %.3g | 0 |\n", 1e3 * med[0], N * N / med[0]);
  printf("| batch calls (sphstab_growth_rate_n) | %.3g | %.3g | %.2g |\n", 1e3 * med[1],
         N * N / med[1], rel_diff(v[1], v[0]));
  printf("| floor loop | %.3g | %.3g | %.2g |\n", 1e3 * med[2], N * N / med[2],
         rel_diff(v[2], v[0]));
  if (np_time == np_time)
    printf("| NumPy | %.3g | %.3g | %.2g |\n", 1e3 * np_time, N * N / np_time, rel_diff(v[3], v[0]));
  else
    printf("| NumPy | not run (%s) | | |\n", np_run ? "numpy_map.py failed" : "python3-numpy missing");
  printf("\nRatios (of the medians): per-mode / NumPy %.2fx (target >= 4: %s), batch / NumPy %.2fx "
         "(target >= 10: %s), batch / floor %.2f (target <= 1.3, the batch calls within 1.3x of "
         "the floor: %s).\n\n",
         np_time / med[0], np_time / med[0] >= 4.0 ? "met" : "missed", np_time / med[1],
         np_time / med[1] >= 10.0 ? "met" : "missed", med[1] / med[2],
         med[1] / med[2] <= 1.3 ? "met" : "missed");
  {
    method m[4] = {materials, direct, materials23, direct23};
    double *o[4] = {v[3], v[4], v[0], v[1]}, mm[4];
    time_methods(m, 4, o, mm, NULL, NULL);
    printf("The 400 x 400 h/dx x strain map at theta = pi: sphstab_growth_rate_materials %.3g ms, "
           "direct per-cell evaluation %.3g ms: %.1fx (h/dx 0.8..3.2, 1 to 6 shells); max "
           "difference %.2g relative.  At 2 and 3 shells (h/dx 1..1.99): %.3g ms and %.3g ms, "
           "%.1fx (target >= 10: %s); max difference %.2g relative.\n\n",
           1e3 * mm[0], 1e3 * mm[1], mm[1] / mm[0], rel_diff(o[0], o[1]), 1e3 * mm[2],
           1e3 * mm[3], mm[3] / mm[2], mm[3] / mm[2] >= 10.0 ? "met" : "missed",
           rel_diff(o[2], o[3]));
  }
  printf("Planning cost against the number of shells (the search grid is now filled by the "
         "first search; a scene used only for per-mode calls pays the first column):\n\n");
  planning();
  printf("\n");
  zone_threads();
  for (k = 0; k < 5; k++)
    free(v[k]);
  return 0;
}
