/* bench_mapcost.c: the map's cost model (lib/map/mapcost.c): its constants measured and fitted (--fit), and whole maps timed against sphstab_map_plan_cost (docs/benchmarks.md). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/source.h" /* white-box: sphstab__scene_images */
#include "bench.h"
#include "sphstab.h"

/*
 * Two jobs.
 *
 * --fit: the calibration.  For each lattice, at h/dx from 0.6 up to where
 * one scene costs seconds (1D 128, 2D 12, 3D 4), the cubic kernel (the
 * paper's form and neighbour density in 1D, the symmetric form and
 * summation density in 2D/3D, as the guide's maps), at strains -0.02 and
 * +0.02 with c dt/h = 0.1: the CPU time of sphstab_scene_alloc plus the
 * first search over every mode less a later one (the plan: the search grid
 * in 1D, the neighbour table and the zone grid in 2D/3D), of a later
 * search (sphstab_cell_eval with SPHSTAB_CELL_VERDICT), of the criterion
 * (SPHSTAB_CELL_CRITERION), of one part of an oblique mode (half of
 * VERDICT and GROWTH at theta) and of sphstab_scene_alloc with its state
 * alone (the plan of a scene of single modes),
 * of setting a cell's state (set_material, set_params for its dt) and of
 * a record's own bookkeeping in sphstab_map_eval.
 * Each row of the model (lib/map/mapcost.c's basis: 1D 1, n, n^2; 2D/3D
 * 1, N, Z N for the plan and 1, Z, N for a search) is fitted by least
 * squares on the relative error, a coefficient that comes out negative
 * dropped; the table is printed as mapcost.c's initialisers, with the
 * worst measured-to-fitted ratio of each row.
 *
 * --fit-schemes: the scheme's extra seconds per mode visit (mapcost.c's
 * visit_extra), in 2D (square, h/dx 1.3) and 3D (simple cubic, h/dx 1.2),
 * each integrator, three kinds: a viscous fluid (alpha 0.5), an inviscid
 * solid with a uniaxial prestress along x (G 0.5 K, s 0.01 K: S_eff not
 * symmetric) and that solid with alpha 0.5; a search's CPU time (as for
 * --fit, the mean over the two strains) less the base fluid's (no
 * viscosity, leapfrog), over the model's zone points times the search's
 * images (sphstab__scene_images).  Printed as VISIT_EXTRA_2D and _3D.
 *
 * Without --fit (make bench): whole maps, planned with sphstab_map_plan_
 * alloc and evaluated with sphstab_map_eval on one thread, the CPU time of
 * the evaluation against sphstab_map_plan_cost; markdown rows on stdout,
 * a TSV file (argv[1]) if given.  Times are CPU seconds of the calling
 * thread (CLOCK_THREAD_CPUTIME_ID): the machine is shared, and its wall
 * times under load say more about the load than about the model.
 */

static double cpu(void)
{
  struct timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static sphstab_params scene_of(int dim, sphstab_lattice lat, double hdx)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.dim = dim;
  p.lattice = lat;
  p.h = hdx;
  p.rho0 = p.bulk_modulus = p.mass = p.dx = p.dt = 1.0;
  if (dim > 1) {
    p.density = SPHSTAB_DENSITY_SUMMATION;
    p.form = SPHSTAB_FORM_SYMMETRIC;
  }
  return p;
}

/* ------------------------------------------------------------------ fit */

#define MAXS 24
typedef struct {
  double R, plan, search, criterion, mode, alloc;
} sample;

/* The state of strain with dt = 0.1 h / c. */
static int set_state(sphstab_scene *sc, double strain)
{
  sphstab_params p;
  int st = sphstab_scene_set_material(sc, sphstab_scene_density(sc) * (1.0 - strain), 1.0);
  if (st == SPHSTAB_OK && (st = sphstab_scene_get_params(sc, &p)) == SPHSTAB_OK) {
    p.dt = 0.1 * p.h / sphstab_scene_sound_speed(sc);
    st = sphstab_scene_set_params(sc, &p);
  }
  return st;
}

/* The mean CPU time of sphstab_cell_eval(sc, theta, what): batches of
 * calls doubled until one takes 0.05 s (at least 3 calls), so that the
 * clock's own cost (a system call) does not count. */
static double eval_time(const sphstab_scene *sc, const double *theta, unsigned what)
{
  sphstab_cell c;
  long n = 3, i;
  for (;;) {
    double t0 = cpu(), t;
    for (i = 0; i < n; i++)
      sphstab_cell_eval(sc, theta, what, &c);
    t = cpu() - t0;
    if (t >= 0.05 || n >= 1L << 22)
      return t / (double)n;
    n *= 2;
  }
}

/* The mean CPU time of sphstab_scene_alloc(p) and its state at strain (a
 * scene of single modes: 2D/3D plan no zone grid for it), batches doubled
 * until one takes 0.05 s; a negative time if the scene fails. */
static double alloc_time(const sphstab_params *p, double strain)
{
  long n = 1, i;
  for (;;) {
    double t0 = cpu(), t;
    for (i = 0; i < n; i++) {
      sphstab_scene *sc = sphstab_scene_alloc(p, NULL);
      int st = sc != NULL ? set_state(sc, strain) : SPHSTAB_ENOMEM;
      sphstab_scene_free(sc);
      if (st != SPHSTAB_OK)
        return -1.0;
    }
    t = cpu() - t0;
    if (t >= 0.05 || n >= 1L << 20)
      return t / (double)n;
    n *= 2;
  }
}

/* One sample: the mean over the two strains. */
static int measure(int dim, sphstab_lattice lat, double hdx, sample *s)
{
  static const double strains[] = {-0.02, 0.02};
  static const double theta[3] = {1.1, 0.7, 0.3};
  sphstab_params p = scene_of(dim, lat, hdx);
  size_t i;
  memset(s, 0, sizeof *s);
  s->R = sphstab_kernel_support(sphstab_kernel_find("cubic")) * hdx;
  for (i = 0; i < 2; i++) {
    sphstab_scene *sc;
    sphstab_cell c;
    double t0 = cpu(), t1, later;
    int st;
    if ((sc = sphstab_scene_alloc(&p, &st)) == NULL || set_state(sc, strains[i]) != SPHSTAB_OK) {
      fprintf(stderr, "bench_mapcost: the scene at h/dx %g: %s\n", hdx, sphstab_strerror(st));
      sphstab_scene_free(sc);
      return 1;
    }
    sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_VERDICT, &c);
    t1 = cpu() - t0;
    later = eval_time(sc, NULL, SPHSTAB_CELL_VERDICT);
    s->plan += 0.5 * (t1 - later > 0.0 ? t1 - later : 0.0);
    s->search += 0.5 * later;
    s->criterion += 0.5 * eval_time(sc, NULL, SPHSTAB_CELL_CRITERION);
    s->mode += 0.25 * eval_time(sc, theta, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH); /* a part */
    sphstab_scene_free(sc);
    s->alloc += 0.5 * alloc_time(&p, strains[i]);
  }
  return 0;
}

/* The model's bases (mapcost.c) at R for dimension d: plan, search, one term. */
static void bases(int d, double zone_points, double R, double b[3][3])
{
  double n = floor(R * (1.0 + 1e-15)), N = pow(R, (double)d);
  double Z = fmin(zone_points * pow(R + 1.0, (double)d), 65536.0);
  b[0][0] = b[1][0] = b[2][0] = 1.0;
  if (d == 1) {
    b[0][1] = b[1][1] = b[2][1] = n;
    b[0][2] = b[1][2] = n * n;
  } else {
    b[0][1] = N;
    b[0][2] = Z * N;
    b[1][1] = Z;
    b[1][2] = N;
    b[2][1] = N;
  }
  b[2][2] = 0.0;
}

/* Least squares on the relative error of k coefficients c (bases f[i][j]
 * of sample i, times t[i]), negative ones dropped; the worst ratio of
 * measured to fitted. */
static double fit(int ns, int k, double f[][3], const double *t, double *c)
{
  int use[3] = {1, 1, 1}, i, j, l, again = 1;
  (void)l;
  double worst = 0.0;
  while (again) {
    double A[3][4];
    int m = 0, idx[3];
    for (j = 0; j < k; j++)
      if (use[j])
        idx[m++] = j;
    memset(A, 0, sizeof A);
    for (i = 0; i < ns; i++)
      for (j = 0; j < m; j++) {
        for (l = 0; l < m; l++)
          A[j][l] += f[i][idx[j]] * f[i][idx[l]] / (t[i] * t[i]);
        A[j][3] += f[i][idx[j]] / t[i];
      }
    for (j = 0; j < m; j++) { /* Gauss-Jordan with partial pivoting (m <= 3) */
      int r, q = j;
      double piv;
      for (r = j + 1; r < m; r++)
        q = fabs(A[r][j]) > fabs(A[q][j]) ? r : q;
      for (r = 0; r < 4; r++) {
        double tmp = A[j][r];
        A[j][r] = A[q][r];
        A[q][r] = tmp;
      }
      piv = A[j][j];
      for (r = 0; r < 4; r++)
        A[j][r] /= piv;
      for (q = 0; q < m; q++) {
        double fac = A[q][j];
        if (q == j)
          continue;
        for (r = 0; r < 4; r++)
          A[q][r] -= fac * A[j][r];
      }
    }
    again = 0;
    for (j = 0; j < 3; j++)
      c[j] = 0.0;
    for (j = 0; j < m; j++) {
      c[idx[j]] = A[j][3];
      if (A[j][3] < 0.0 && m > 1) {
        use[idx[j]] = 0;
        again = 1;
      }
    }
  }
  for (i = 0; i < ns; i++) {
    double model = 0.0, r;
    for (j = 0; j < k; j++)
      model += c[j] * f[i][j];
    r = t[i] / model;
    r = r < 1.0 ? 1.0 / r : r;
    worst = r > worst ? r : worst;
  }
  return worst;
}

static int fit_all(void)
{
  static const struct {
    const char *name, *init;
    int dim;
    sphstab_lattice lat;
    double zone_points, hmax;
  } L[] = {{"chain", "SPHSTAB_LATTICE_CHAIN", 1, SPHSTAB_LATTICE_CHAIN, 32.0, 128.0},
           {"square", "SPHSTAB_LATTICE_SQUARE", 2, SPHSTAB_LATTICE_SQUARE, 288.0, 12.0},
           {"hexagonal", "SPHSTAB_LATTICE_HEXAGONAL", 2, SPHSTAB_LATTICE_HEXAGONAL,
            221.70250336881628, 12.0},
           {"cubic", "SPHSTAB_LATTICE_CUBIC", 3, SPHSTAB_LATTICE_CUBIC, 288.0, 4.0},
           {"bcc", "SPHSTAB_LATTICE_BCC", 3, SPHSTAB_LATTICE_BCC, 374.12316927330317, 4.0},
           {"fcc", "SPHSTAB_LATTICE_FCC", 3, SPHSTAB_LATTICE_FCC, 407.29350596782265, 4.0}};
  static const double hs[] = {0.6, 0.8,  1.0,  1.3,  1.7,  2.2,  3.0,  4.0,  6.0,
                              8.0, 12.0, 16.0, 24.0, 32.0, 48.0, 64.0, 96.0, 128.0};
  size_t l, i;
  sample warm;
  measure(1, SPHSTAB_LATTICE_CHAIN, 1.0, &warm); /* the process's first calls, not counted */
  printf("/* bench_mapcost --fit: worst measured / fitted per row in the comment after each */\n");
  for (l = 0; l < sizeof L / sizeof L[0]; l++) {
    sample s[MAXS];
    double f[5][MAXS][3], t[5][MAXS], c[5][3], w[5], b[3][3];
    int ns = 0, q;
    for (i = 0; i < sizeof hs / sizeof hs[0] && hs[i] <= L[l].hmax && ns < MAXS; i++) {
      if (measure(L[l].dim, L[l].lat, hs[i], &s[ns]) != 0)
        return 1;
      bases(L[l].dim, L[l].zone_points, s[ns].R, b);
      for (q = 0; q < 3; q++) {
        f[0][ns][q] = b[0][q];
        f[1][ns][q] = b[1][q];
        f[2][ns][q] = f[3][ns][q] = f[4][ns][q] = b[2][q];
      }
      t[0][ns] = s[ns].plan > 0.0 ? s[ns].plan : 1e-9;
      t[1][ns] = s[ns].search;
      t[2][ns] = s[ns].criterion;
      t[3][ns] = s[ns].mode;
      t[4][ns] = s[ns].alloc > 0.0 ? s[ns].alloc : 1e-9;
      fprintf(
          stderr,
          "bench_mapcost: %s h/dx %g: plan %.3g s, search %.3g s, criterion %.3g s, mode %.3g s, "
          "alloc %.3g s\n",
          L[l].name, hs[i], s[ns].plan, s[ns].search, s[ns].criterion, s[ns].mode, s[ns].alloc);
      ns++;
    }
    for (q = 0; q < 5; q++)
      w[q] = fit(ns, q < 2 ? 3 : 2, f[q], t[q], c[q]);
    printf("    [%s] = {.zone_points = %.17g,\n", L[l].init, L[l].zone_points);
    printf("        .plan = {%.3e, %.3e, %.3e}, .search = {%.3e, %.3e, %.3e},\n", c[0][0], c[0][1],
           c[0][2], c[1][0], c[1][1], c[1][2]);
    printf("        .criterion = {%.3e, %.3e}, .mode = {%.3e, %.3e},\n", c[2][0], c[2][1], c[3][0],
           c[3][1]);
    printf("        .alloc = {%.3e, %.3e}},\n", c[4][0], c[4][1]);
    printf("    /* worst measured / fitted: plan %.2f, search %.2f, criterion %.2f, mode %.2f, "
           "alloc %.2f */\n",
           w[0], w[1], w[2], w[3], w[4]);
    fflush(stdout);
  }
  { /* a cell's state: sphstab_scene_set_material and set_params for its dt */
    sphstab_params p = scene_of(1, SPHSTAB_LATTICE_CHAIN, 1.3);
    sphstab_scene *sc = sphstab_scene_alloc(&p, NULL);
    long n = 1L << 16, k;
    double t0 = cpu();
    for (k = 0; k < n && sc != NULL; k++)
      set_state(sc, -0.02 + 0.04 * (double)(k % 7) / 6.0);
    printf("#define STATE_SECONDS %.3e\n", (cpu() - t0) / (double)n);
    sphstab_scene_free(sc);
  }
  { /* a record's own cost in sphstab_map_eval (its point, parameters, the record and the
     * first touch of its page: a map's records are fresh memory): 16 columns of 65536
     * criterion-only cells (92 MB), less the criterion's */
    sphstab_params p = scene_of(1, SPHSTAB_LATTICE_CHAIN, 1.3);
    sphstab_map_spec s;
    sphstab_map_plan *mp;
    sphstab_map_cell *cells;
    size_t n = 16 * 65536;
    sample c;
    double t0;
    sphstab_map_spec_init(&s);
    s.x_lo = 1.3;
    s.x_hi = 1.4;
    s.nx = 16;
    s.y_axis = SPHSTAB_MAP_AXIS_THETA;
    s.y_lo = 0.0;
    s.y_hi = 1.0;
    s.ny = 65536;
    s.what = SPHSTAB_CELL_CRITERION;
    cells = (sphstab_map_cell *)malloc(n * sizeof *cells);
    if ((mp = sphstab_map_plan_alloc(&p, &s, NULL)) == NULL || cells == NULL) {
      fprintf(stderr, "bench_mapcost: the map of the record's cost cannot be planned\n");
      return 1;
    }
    measure(1, SPHSTAB_LATTICE_CHAIN, 1.3, &c);
    t0 = cpu();
    sphstab_map_eval(mp, 1, cells, n, NULL, NULL, NULL);
    printf("#define CELL_SECONDS %.3e\n", (cpu() - t0) / (double)n - c.criterion);
    sphstab_map_plan_free(mp);
    free(cells);
  }
  return 0;
}

/* The mean search time over the two strains of p (a later search). */
static double search_time(const sphstab_params *p)
{
  static const double strains[] = {-0.02, 0.02};
  double t = 0.0;
  size_t i;
  for (i = 0; i < 2; i++) {
    sphstab_scene *sc;
    sphstab_cell c;
    int st;
    if ((sc = sphstab_scene_alloc(p, &st)) == NULL || set_state(sc, strains[i]) != SPHSTAB_OK) {
      fprintf(stderr, "bench_mapcost: a scheme's scene: %s\n", sphstab_strerror(st));
      sphstab_scene_free(sc);
      return -1.0;
    }
    sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_VERDICT, &c); /* the plan */
    t += 0.5 * eval_time(sc, NULL, SPHSTAB_CELL_VERDICT);
    sphstab_scene_free(sc);
  }
  return t;
}

static int fit_schemes(void)
{
  static const struct {
    int dim;
    sphstab_lattice lat;
    double hdx, zone_points;
  } D[] = {{2, SPHSTAB_LATTICE_SQUARE, 1.3, 288.0}, {3, SPHSTAB_LATTICE_CUBIC, 1.2, 288.0}};
  static const double axis[3] = {1.0, 0.0, 0.0};
  size_t d;
  int kind, it;
  for (d = 0; d < 2; d++) {
    sphstab_params p0 = scene_of(D[d].dim, D[d].lat, D[d].hdx);
    double R = sphstab_kernel_support(sphstab_kernel_find("cubic")) * D[d].hdx, t0;
    double Z = fmin(D[d].zone_points * pow(R + 1.0, (double)D[d].dim), 65536.0);
    if ((t0 = search_time(&p0)) < 0.0)
      return 1;
    printf("#define VISIT_EXTRA_%dD \\\n    {", D[d].dim);
    for (kind = 0; kind < 3; kind++) {
      printf("%s{", kind ? ",\n     " : "");
      for (it = 0; it < SPHSTAB_INTEGRATOR_COUNT; it++) {
        sphstab_params p = p0;
        double g[SPHSTAB__MAX_IMAGES][9], t, x;
        sphstab_scene *sc;
        int nimg = 1;
        p.integrator = (sphstab_integrator)it;
        p.alpha = kind != 1 ? 0.5 : 0.0;
        if (kind >= 1) {
          p.shear_modulus = 0.5 * p.bulk_modulus;
          if (sphstab_prestress_deviator(SPHSTAB_PRESTRESS_UNIAXIAL, p.dim, axis,
                                         0.01 * p.bulk_modulus, p.deviatoric_prestress) != 0)
            return 1;
        }
        if ((sc = sphstab_scene_alloc(&p, NULL)) != NULL) {
          nimg = sphstab__scene_images(sc, g);
          sphstab_scene_free(sc);
        }
        if ((t = search_time(&p)) < 0.0)
          return 1;
        x = (t - t0) / (Z * (double)nimg);
        fprintf(stderr,
                "bench_mapcost: %dD kind %d integrator %d: search %.3g s (base %.3g s), %d "
                "images, %.3e s a visit\n",
                D[d].dim, kind, it, t, t0, nimg, x);
        printf("%s%.3e", it ? ", " : "", x > 0.0 ? x : 0.0);
      }
      printf("}");
    }
    printf("}\n");
    fflush(stdout);
  }
  return 0;
}

/* ----------------------------------------------------------------- maps */

typedef struct {
  const char *args; /* the sphstab-map command of the same map */
  int dim;
  sphstab_lattice lat;
  sphstab_map_axis x, y;
  double x_lo, x_hi, y_lo, y_hi;
  size_t nx, ny;
  int one_mode;
  unsigned what;
} map_case;

#define TERM (SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_CRITERION)
#define H SPHSTAB_MAP_AXIS_H_OVER_DX
#define S SPHSTAB_MAP_AXIS_STRAIN
static const map_case cases[] = {
    {"(the default map)", 1, SPHSTAB_LATTICE_DEFAULT, H, S, 0.8, 3, -0.1, 0.1, 45, 21, 0, TERM},
    {"--format csv", 1, SPHSTAB_LATTICE_DEFAULT, H, S, 0.8, 3, -0.1, 0.1, 45, 21, 0,
     SPHSTAB_CELL_ALL},
    {"--theta pi --cols 1000 --rows 1000", 1, SPHSTAB_LATTICE_DEFAULT, H, S, 0.8, 3, -0.1, 0.1,
     1000, 1000, 1, TERM},
    {"--map theta --show growth --cols 1000 --rows 1000", 1, SPHSTAB_LATTICE_DEFAULT, H,
     SPHSTAB_MAP_AXIS_THETA, 0.8, 3, 0, 1, 1000, 1000, 0, TERM | SPHSTAB_CELL_GROWTH},
    {"--cols 512 --rows 512", 1, SPHSTAB_LATTICE_DEFAULT, H, S, 0.8, 3, -0.1, 0.1, 512, 512, 0,
     TERM},
    {"--hdx 8:10 --cols 100 --rows 100", 1, SPHSTAB_LATTICE_DEFAULT, H, S, 8, 10, -0.1, 0.1, 100,
     100, 0, TERM},
    {"--map kernel --cols 221", 1, SPHSTAB_LATTICE_DEFAULT, H, SPHSTAB_MAP_AXIS_KERNEL, 0.8, 3, 0,
     0, 221, 0, 0, TERM},
    {"--hdx 100:120 --cols 20 --rows 10 --format csv", 1, SPHSTAB_LATTICE_DEFAULT, H, S, 100, 120,
     -0.1, 0.1, 20, 10, 0, SPHSTAB_CELL_ALL},
    {"--dim 2 --cols 12 --rows 5", 2, SPHSTAB_LATTICE_SQUARE, H, S, 0.8, 3, -0.1, 0.1, 12, 5, 0,
     TERM},
    {"--dim 2 --lattice hexagonal --cols 12 --rows 5", 2, SPHSTAB_LATTICE_HEXAGONAL, H, S, 0.8, 3,
     -0.1, 0.1, 12, 5, 0, TERM},
    {"--dim 2 --hdx 4:6 --cols 3 --rows 2", 2, SPHSTAB_LATTICE_SQUARE, H, S, 4, 6, -0.02, 0.02, 3,
     2, 0, TERM},
    {"--dim 2 --map zone --cols 241 --rows 241", 2, SPHSTAB_LATTICE_SQUARE, SPHSTAB_MAP_AXIS_ZONE_U,
     SPHSTAB_MAP_AXIS_ZONE_V, -1.5, 1.5, -1.5, 1.5, 241, 241, 0, TERM},
    {"--dim 3 --hdx 1:1.6 --cols 4 --rows 3", 3, SPHSTAB_LATTICE_CUBIC, H, S, 1, 1.6, -0.02, 0.02,
     4, 3, 0, TERM},
    {"--dim 3 --lattice bcc --hdx 1:1.6 --cols 4 --rows 3", 3, SPHSTAB_LATTICE_BCC, H, S, 1, 1.6,
     -0.02, 0.02, 4, 3, 0, TERM},
    {"--dim 3 --lattice fcc --hdx 1:1.6 --cols 4 --rows 3", 3, SPHSTAB_LATTICE_FCC, H, S, 1, 1.6,
     -0.02, 0.02, 4, 3, 0, TERM},
    {"--dim 2 --lattice hexagonal --hdx 16 --cols 1 --rows 2", 2, SPHSTAB_LATTICE_HEXAGONAL, H, S,
     16, 16, -0.02, 0.02, 1, 2, 0, TERM},
    {"--dim 3 --lattice fcc --hdx 2.5 --cols 1 --rows 2", 3, SPHSTAB_LATTICE_FCC, H, S, 2.5, 2.5,
     -0.02, 0.02, 1, 2, 0, TERM},
    {"--dim 3 --lattice fcc --hdx 5 --cols 1 --rows 1", 3, SPHSTAB_LATTICE_FCC, H, S, 5, 5, -0.02,
     -0.02, 1, 1, 0, TERM}};

/* Maps of the schemes beyond the base fluid (mapcost.c's visit_extra): the
 * map m with alpha, the integrator, the per-particle artificial stress
 * as_epsilon and, for solid, G = 0.5 K and a uniaxial prestress of 0.01 K
 * along x. */
typedef struct {
  map_case m;
  double alpha;
  sphstab_integrator it;
  int solid;
  double as_epsilon;
} scheme_case;
static const scheme_case scheme_cases[] = {
    {{"--dim 2 --hdx 1:1.6 --cols 4 --rows 3 --alpha 0.5 --integrator kdk", 2,
      SPHSTAB_LATTICE_SQUARE, H, S, 1, 1.6, -0.02, 0.02, 4, 3, 0, TERM},
     0.5,
     SPHSTAB_INTEGRATOR_KDK,
     0,
     0.0},
    {{"--dim 2 --lattice hexagonal --hdx 1:1.6 --cols 2 --rows 2 --shear-modulus 0.5 --prestress "
      "uniaxial --alpha 0.5 --integrator kdk",
      2, SPHSTAB_LATTICE_HEXAGONAL, H, S, 1, 1.6, -0.02, 0.02, 2, 2, 0, TERM},
     0.5,
     SPHSTAB_INTEGRATOR_KDK,
     1,
     0.0},
    {{"--dim 3 --hdx 1:1.6 --cols 2 --rows 2 --alpha 0.5 --integrator pec", 3,
      SPHSTAB_LATTICE_CUBIC, H, S, 1, 1.6, -0.02, 0.02, 2, 2, 0, TERM},
     0.5,
     SPHSTAB_INTEGRATOR_PEC,
     0,
     0.0},
    {{"--dim 3 --lattice fcc --hdx 1.2:2 --cols 2 --rows 2 --alpha 0.5", 3, SPHSTAB_LATTICE_FCC, H,
      S, 1.2, 2, -0.02, 0.02, 2, 2, 0, TERM},
     0.5,
     SPHSTAB_INTEGRATOR_LEAPFROG,
     0,
     0.0},
    {{"--dim 3 --hdx 1.2:1.6 --cols 2 --rows 2 --shear-modulus 0.5 --prestress uniaxial", 3,
      SPHSTAB_LATTICE_CUBIC, H, S, 1.2, 1.6, -0.02, 0.02, 2, 2, 0, TERM},
     0.0,
     SPHSTAB_INTEGRATOR_LEAPFROG,
     1,
     0.0},
    {{"--dim 3 --lattice bcc --hdx 1.1 --cols 1 --rows 1 --shear-modulus 0.5 --prestress "
      "uniaxial --alpha 0.5 --integrator kdk",
      3, SPHSTAB_LATTICE_BCC, H, S, 1.1, 1.1, 0.01, 0.01, 1, 1, 0, TERM},
     0.5,
     SPHSTAB_INTEGRATOR_KDK,
     1,
     0.0},
    {{"--dim 2 --hdx 1:1.6 --cols 4 --rows 3 --as-epsilon 0.2", 2, SPHSTAB_LATTICE_SQUARE, H, S, 1,
      1.6, -0.02, 0.02, 4, 3, 0, TERM},
     0.0,
     SPHSTAB_INTEGRATOR_LEAPFROG,
     0,
     0.2},
    {{"--dim 2 --lattice hexagonal --hdx 1:1.6 --cols 2 --rows 2 --as-epsilon 0.2 --alpha 0.5 "
      "--integrator kdk",
      2, SPHSTAB_LATTICE_HEXAGONAL, H, S, 1, 1.6, -0.02, 0.02, 2, 2, 0, TERM},
     0.5,
     SPHSTAB_INTEGRATOR_KDK,
     0,
     0.2},
    {{"--dim 3 --hdx 1.2:1.6 --cols 2 --rows 2 --as-epsilon 0.2", 3, SPHSTAB_LATTICE_CUBIC, H, S,
      1.2, 1.6, -0.02, 0.02, 2, 2, 0, TERM},
     0.0,
     SPHSTAB_INTEGRATOR_LEAPFROG,
     0,
     0.2},
    {{"--dim 3 --lattice fcc --hdx 1.2:2 --cols 2 --rows 2 --as-epsilon 0.2 --alpha 0.5 "
      "--integrator pec",
      3, SPHSTAB_LATTICE_FCC, H, S, 1.2, 2, -0.02, 0.02, 2, 2, 0, TERM},
     0.5,
     SPHSTAB_INTEGRATOR_PEC,
     0,
     0.2}};
#undef H
#undef S

#define NCASES (sizeof cases / sizeof cases[0])

int main(int argc, char **argv)
{
  FILE *tsv = NULL;
  size_t i;
  int st, n = 0, met = 0;
  if (argc == 2 && strcmp(argv[1], "--fit") == 0)
    return fit_all();
  if (argc == 2 && strcmp(argv[1], "--fit-schemes") == 0)
    return fit_schemes();
  if ((st = bench_args(argc, argv, 1, "[--fit | --fit-schemes | OUT.tsv]\n")) >= 0)
    return st;
  if (argc > 1 && (tsv = bench_open(argv[1])) == NULL)
    return 1;
  printf("| `sphstab-map` arguments (2D/3D: summation density, symmetric form) | cells | estimated "
         "s | measured s | measured / estimated |\n");
  printf("| --- | --- | --- | --- | --- |\n");
  for (i = 0; i < NCASES + sizeof scheme_cases / sizeof scheme_cases[0]; i++) {
    const map_case *m = i < NCASES ? &cases[i] : &scheme_cases[i - NCASES].m;
    sphstab_params p = scene_of(m->dim, m->lat, 1.3);
    sphstab_map_spec s;
    sphstab_map_plan *mp;
    sphstab_map_cell *cells;
    sphstab_map_error e;
    double est, t0, t, ratio;
    size_t ncell;
    sphstab_map_spec_init(&s);
    s.x_axis = m->x;
    s.y_axis = m->y;
    s.x_lo = m->x_lo;
    s.x_hi = m->x_hi;
    s.y_lo = m->y_lo;
    s.y_hi = m->y_hi;
    s.nx = m->nx;
    s.ny = m->ny;
    s.one_mode = m->one_mode;
    s.theta[0] = 1.0;
    s.what = m->what;
    if (i >= NCASES) {
      static const double axis[3] = {1.0, 0.0, 0.0};
      const scheme_case *c = &scheme_cases[i - NCASES];
      p.alpha = c->alpha;
      p.integrator = c->it;
      p.as_epsilon = c->as_epsilon;
      if (c->solid) {
        p.shear_modulus = 0.5 * p.bulk_modulus;
        if (sphstab_prestress_deviator(SPHSTAB_PRESTRESS_UNIAXIAL, p.dim, axis,
                                       0.01 * p.bulk_modulus, p.deviatoric_prestress) != 0)
          return 1;
      }
    }
    if ((mp = sphstab_map_plan_alloc(&p, &s, &e)) == NULL) {
      fprintf(stderr, "bench_mapcost: %s: %s (%s)\n", m->args, e.reason ? e.reason : "",
              e.field ? e.field : "");
      return 1;
    }
    sphstab_map_plan_spec(mp, &s);
    ncell = s.nx * s.ny;
    sphstab_map_plan_cost(mp, 1, &est);
    if ((cells = (sphstab_map_cell *)malloc(ncell * sizeof *cells)) == NULL)
      return 1;
    fprintf(stderr, "bench_mapcost: %s (estimated %.3g s) ...\n", m->args, est);
    t0 = cpu();
    st = sphstab_map_eval(mp, 1, cells, ncell, &e, NULL, NULL);
    t = cpu() - t0;
    free(cells);
    sphstab_map_plan_free(mp);
    if (st != SPHSTAB_OK) {
      fprintf(stderr, "bench_mapcost: %s: %s\n", m->args, sphstab_strerror(st));
      return 1;
    }
    ratio = t / est;
    n++;
    met += ratio <= 3.0 && ratio >= 1.0 / 3.0;
    printf("| `%s` | %zu | %.3g | %.3g | %.2f |\n", m->args, ncell, est, t, ratio);
    if (tsv != NULL)
      fprintf(tsv, "%s\t%zu\t%.6g\t%.6g\t%.4f\n", m->args, ncell, est, t, ratio);
    fflush(stdout);
  }
  printf("\nWithin a factor of 3 of the estimate: %d of %d maps.\n", met, n);
  if (tsv != NULL && fclose(tsv) != 0)
    return 1;
  return 0;
}
