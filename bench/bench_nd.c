/* bench_nd.c: the 2D/3D analysis: the cost of one mode against the number of neighbours, and of the zone search with its error against a dense scan (docs/benchmarks.md). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "sphstab.h"

/*
 * Two questions.
 *
 * 1. What does one 2D/3D evaluation cost, against the number of lattice
 *    neighbours within the support?  sphstab_rs_k and sphstab_growth_rate_k
 *    at NMODE pseudo-random oblique wave vectors, cubic kernel, symmetric
 *    form, summation density, strain -0.01, each with alpha = 0 (R = 0: the
 *    commuting path, the eigen-decomposition of S and the 2 x 2 roots per
 *    mode) and alpha = 0.5 (R and S do not commute at an oblique k: the
 *    general path's QR on the 2d x 2d companion); h/dx from 1 to 4 (2D) or
 *    3 (3D).  The time per
 *    call is the median of REPS passes over the modes; ns per neighbour is
 *    that over sphstab_scene_shells (the neighbours x_j != 0 within
 *    kappa h).
 *
 * 2. What does the search over the Brillouin zone cost, and how close is it
 *    to a dense scan?  For each lattice at h/dx 1.3 and 2: the rate scene
 *    (symmetric form, summation, strain -0.02, alpha 0, c dt/h = 0.1: it
 *    grows) and the dt scene (difference form, summation, strain +0.02,
 *    alpha 0.5, epsilon 0.01: no mode grows for small dt, so dt_max is
 *    finite and set by the viscous term).  Timed: sphstab_scene_alloc, the
 *    first search (it plans the zone grid: sphstab_max_growth_k), and
 *    further searches (median of REPS: sphstab_max_growth_k, sphstab_dt_max,
 *    each after search_again, so that it searches rather than answering
 *    from the scene's kept answers).
 *    The dense scan: a Cartesian grid of NSCAN2^2 (2D) or NSCAN3^3 (3D)
 *    points over a box that holds the first zone (|theta_a| <= pi on the
 *    square and simple cubic lattices, 4 pi/3 x 2 pi/sqrt 3 on the
 *    hexagonal, sqrt(2) pi on FCC, sqrt(3) pi on BCC), with the largest
 *    rate (sphstab_growth_rate_kn) and the smallest one-mode dt limit
 *    (sphstab_cell_eval at each mode).  The error of the search against
 *    the scan is (scan - search) / search for the rate (> 0: the scan found
 *    a faster mode than the search) and (search - scan) / scan for dt_max
 *    (> 0: the scan found a smaller limit): both must be <= 0 up to
 *    round-off, and their size says how much the search's refinement adds
 *    to the scan's best grid point.
 *
 * Output: the markdown tables on stdout, a TSV file (argv[1]) if given.
 *
 * For callgrind and CPU-time comparisons across versions (the program
 * builds against any library since 0.2.0):
 *
 *   bench_nd --only rs_k|rate_k|rate_k_visc|search|dt_max|dt_max_sym LATTICE H_OVER_DX
 *   bench_nd --only solid_search LATTICE H_OVER_DX [leapfrog|kdk]   (0.3.0 on)
 *   bench_nd --answers                                              (0.3.0 on)
 *
 * runs one piece of the above once on the scene of table 1 (rs_k, rate_k:
 * alpha 0; rate_k_visc: alpha 0.5; NMODE modes each) or of table 2
 * (search: the first sphstab_max_growth_k of the rate scene, which plans
 * its zone grid; dt_max: a sphstab_dt_max of the viscous dt scene after a
 * first one, untimed, has planned its grid, and search_again: the general
 * path at every grid point; dt_max_sym: the same in the symmetric form,
 * whose modes have no unit root to take their rate 0 from), and prints the CPU time of that part
 * alone (CLOCK_PROCESS_CPUTIME_ID).  solid_search is a viscous elastic solid whose M is not
 * symmetric (the general path with the exact dt limit): the symmetric form, summation density,
 * shear modulus 0.3 K, total stress diag(0.05, 0.01, 0) times the scene's density, alpha 1, dt 0.1
 * h (c = 1), the integrator KDK unless leapfrog is given; timed: sphstab_stability (verdict and
 * dt_max) and sphstab_max_growth_k, the grid planned by the first of them (since 0.3.0 one search:
 * the second call answers from the scene's kept answers).  It prints the verdict, dt_max, the rate
 * and its mode to 17 digits, so that two builds can be compared for the same answers; --answers
 * prints them for 480 viscous scenes (answers(), below), untimed.
 */

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define REPS 5
#define NMODE 2000
#define NSCAN2 601
#define NSCAN3 81

typedef struct {
  const char *name;
  sphstab_lattice l;
  int dim;
  double box[3]; /* half-widths of the scan box / pi */
} lattice;

static const lattice lattices[] = {
    {"square", SPHSTAB_LATTICE_SQUARE, 2, {1, 1, 0}},
    {"hexagonal", SPHSTAB_LATTICE_HEXAGONAL, 2, {4.0 / 3.0, 1.1547005383792515, 0}},
    {"cubic", SPHSTAB_LATTICE_CUBIC, 3, {1, 1, 1}},
    {"bcc", SPHSTAB_LATTICE_BCC, 3, {1.7320508075688772, 1.7320508075688772, 1.7320508075688772}},
    {"fcc", SPHSTAB_LATTICE_FCC, 3, {1.4142135623730951, 1.4142135623730951, 1.4142135623730951}},
};
#define NLAT (sizeof lattices / sizeof lattices[0])

static const double etas2[] = {1.0, 1.3, 2.0, 3.0, 4.0};
static const double etas3[] = {1.0, 1.3, 2.0, 3.0};
static const double search_etas[] = {1.3, 2.0};

/* Uniform in [0, 1) from a 64-bit LCG (deterministic). */
static double uniform(unsigned long long *s)
{
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

/* A scene of lattice L at h/dx eta: dx = m = K = 1, rho0 from the strain at
 * the estimator's density, dt = cfl h / c; NULL on failure (message). */
static sphstab_scene *scene(const lattice *L, double eta, sphstab_form form, double strain,
                            double alpha, double cfl)
{
  sphstab_params p;
  sphstab_scene *sc;
  int st;
  sphstab_params_init(&p);
  p.dim = L->dim;
  p.lattice = L->l;
  p.kernel = sphstab_kernel_find("cubic");
  p.dx = p.mass = p.bulk_modulus = p.rho0 = 1.0;
  p.h = eta;
  p.alpha = alpha;
  p.epsilon = alpha > 0 ? 0.01 : 0.0;
  p.form = form;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL)
    goto fail;
  p.rho0 = sphstab_scene_density(sc) * (1.0 - strain);
  if ((st = sphstab_scene_set_params(sc, &p)) != SPHSTAB_OK)
    goto fail;
  p.dt = cfl * p.h / sphstab_scene_sound_speed(sc);
  if ((st = sphstab_scene_set_params(sc, &p)) != SPHSTAB_OK)
    goto fail;
  return sc;
fail:
  fprintf(stderr, "bench_nd: %s h/dx %g: %s\n", L->name, eta, sphstab_strerror(st));
  sphstab_scene_free(sc);
  return NULL;
}

/* ns per call of f over the modes th (NMODE x 3), median of REPS passes. */
typedef int (*mode_fn)(const sphstab_scene *, const double *, double *);

/* A later search of sc must search: since 0.3.0 a scene keeps its last
 * search's answers for the next call, and a setter (here set_threads with
 * sc's own count, which keeps the zone grid) makes it search again; in
 * 0.2.0, which kept nothing, the call changes nothing. */
static void search_again(sphstab_scene *sc)
{
  sphstab_scene_set_threads(sc, sphstab_scene_threads(sc));
}

static int rs_call(const sphstab_scene *sc, const double *th, double *out)
{
  double r[9];
  return sphstab_rs_k(sc, th, r, out);
}

static int rate_call(const sphstab_scene *sc, const double *th, double *out)
{
  return sphstab_growth_rate_k(sc, th, out);
}

static double time_modes(const sphstab_scene *sc, const double *th, mode_fn f, int *fail)
{
  double t[REPS], sink[9];
  int rep, i;
  for (rep = 0; rep < REPS; rep++) {
    double t0 = now();
    for (i = 0; i < NMODE; i++)
      if (f(sc, th + 3 * i, sink) != SPHSTAB_OK)
        *fail = 1;
    t[rep] = now() - t0;
  }
  return 1e9 * median(t, REPS) / NMODE;
}

/* Table 1. */
static int evaluation_table(FILE *tsv)
{
  static double th[3 * NMODE];
  unsigned long long seed = 2385;
  size_t il;
  int i, fail = 0;
  printf("| lattice | h/dx | neighbours | `rs_k` (ns) | `growth_rate_k`, alpha 0 (ns) | "
         "`growth_rate_k`, alpha 0.5 (ns) | ns per neighbour (alpha 0 / 0.5) |\n");
  printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  if (tsv)
    fprintf(tsv, "# evaluation\tlattice\th_over_dx\tneighbours\trs_k_ns\trate_alpha0_ns\t"
                 "rate_alpha05_ns\n");
  for (i = 0; i < 3 * NMODE; i++)
    th[i] = 3.0 * (2.0 * uniform(&seed) - 1.0); /* oblique: no symmetry line */
  for (il = 0; il < NLAT; il++) {
    const lattice *L = &lattices[il];
    const double *etas = L->dim == 2 ? etas2 : etas3;
    size_t ne = L->dim == 2 ? sizeof etas2 / sizeof *etas2 : sizeof etas3 / sizeof *etas3, ie;
    for (ie = 0; ie < ne; ie++) {
      sphstab_scene *s0 = scene(L, etas[ie], SPHSTAB_FORM_SYMMETRIC, -0.01, 0.0, 0.1);
      sphstab_scene *s1 = scene(L, etas[ie], SPHSTAB_FORM_SYMMETRIC, -0.01, 0.5, 0.1);
      double trs, t0, t1;
      size_t nb;
      if (s0 == NULL || s1 == NULL)
        return 1;
      nb = sphstab_scene_shells(s0);
      trs = time_modes(s0, th, rs_call, &fail);
      t0 = time_modes(s0, th, rate_call, &fail);
      t1 = time_modes(s1, th, rate_call, &fail);
      printf("| %s | %g | %zu | %.3g | %.3g | %.3g | %.3g / %.3g |\n", L->name, etas[ie], nb, trs,
             t0, t1, t0 / (double)nb, t1 / (double)nb);
      if (tsv)
        fprintf(tsv, "evaluation\t%s\t%g\t%zu\t%.6g\t%.6g\t%.6g\n", L->name, etas[ie], nb, trs, t0,
                t1);
      sphstab_scene_free(s0);
      sphstab_scene_free(s1);
    }
  }
  if (fail) {
    fprintf(stderr, "bench_nd: an evaluation failed\n");
    return 1;
  }
  return 0;
}

/* The dense scan of the box of L: the largest rate and the smallest dt
 * limit (either output may be NULL). */
static int scan(const lattice *L, const sphstab_scene *sc, double *rate, double *dtlim)
{
  long n = L->dim == 2 ? NSCAN2 : NSCAN3, total = 1, i, j;
  double *th, *out, best = -HUGE_VAL, lim = HUGE_VAL;
  int a, st = SPHSTAB_OK;
  for (a = 0; a < L->dim; a++)
    total *= n;
  th = (double *)malloc((size_t)total * 3 * sizeof *th);
  out = (double *)malloc((size_t)total * sizeof *out);
  if (th == NULL || out == NULL) {
    free(th);
    free(out);
    return SPHSTAB_ENOMEM;
  }
  for (i = 0; i < total; i++) {
    long r = i;
    for (a = 0; a < 3; a++) {
      th[3 * i + a] = 0.0;
      if (a < L->dim) {
        j = r % n;
        r /= n;
        th[3 * i + a] = M_PI * L->box[a] * (-1.0 + 2.0 * (double)j / (double)(n - 1));
      }
    }
  }
  if (rate != NULL && (st = sphstab_growth_rate_kn(sc, (size_t)total, th, 3, out, 1)) == SPHSTAB_OK)
    for (i = 0; i < total; i++)
      best = fmax(best, out[i]);
  for (i = 0; dtlim != NULL && st == SPHSTAB_OK && i < total; i++) {
    sphstab_cell c;
    if ((st = sphstab_cell_eval(sc, th + 3 * i, SPHSTAB_CELL_DT_MAX, &c)) == SPHSTAB_OK)
      lim = fmin(lim, c.dt_max);
  }
  free(th);
  free(out);
  if (rate)
    *rate = best;
  if (dtlim)
    *dtlim = lim;
  return st;
}

/* Table 2. */
static int search_table(FILE *tsv)
{
  size_t il, ie;
  printf("| lattice | h/dx | neighbours | plan (ms) | first search (ms) | search (ms) | "
         "fastest rate (c/dx) | scan's | (scan - search) / search | dt_max search (ms) | "
         "c dt_max / h | scan's | (search - scan) / scan |\n");
  printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  if (tsv)
    fprintf(tsv, "# search\tlattice\th_over_dx\tneighbours\tplan_ms\tfirst_search_ms\tsearch_ms\t"
                 "rate\tscan_rate\trate_err\tdt_search_ms\tdt_cfl\tscan_dt_cfl\tdt_err\n");
  for (il = 0; il < NLAT; il++)
    for (ie = 0; ie < sizeof search_etas / sizeof *search_etas; ie++) {
      const lattice *L = &lattices[il];
      double eta = search_etas[ie], t0, tplan, tfirst, ts[REPS], td[REPS], theta[3], rate = 0,
             dt = 0, srate, sdt, c0, c1, er, ed;
      sphstab_scene *s0, *s1;
      int rep, st;
      t0 = now();
      s0 = scene(L, eta, SPHSTAB_FORM_SYMMETRIC, -0.02, 0.0, 0.1);
      tplan = now() - t0;
      s1 = scene(L, eta, SPHSTAB_FORM_DIFFERENCE, 0.02, 0.5, 0.1);
      if (s0 == NULL || s1 == NULL)
        return 1;
      t0 = now();
      st = sphstab_max_growth_k(s0, theta, &rate);
      tfirst = now() - t0;
      for (rep = 0; rep < REPS && st == SPHSTAB_OK; rep++) {
        search_again(s0);
        t0 = now();
        st = sphstab_max_growth_k(s0, theta, &rate);
        ts[rep] = now() - t0;
      }
      if (st == SPHSTAB_OK)
        st = sphstab_dt_max(s1, &dt); /* plans s1's zone grid */
      for (rep = 0; rep < REPS && st == SPHSTAB_OK; rep++) {
        search_again(s1);
        t0 = now();
        st = sphstab_dt_max(s1, &dt);
        td[rep] = now() - t0;
      }
      if (st == SPHSTAB_OK)
        st = scan(L, s0, &srate, NULL);
      if (st == SPHSTAB_OK)
        st = scan(L, s1, NULL, &sdt);
      if (st != SPHSTAB_OK) {
        fprintf(stderr, "bench_nd: %s h/dx %g: %s\n", L->name, eta, sphstab_strerror(st));
        return 1;
      }
      c0 = sphstab_scene_sound_speed(s0);
      c1 = sphstab_scene_sound_speed(s1);
      er = (srate - rate) / rate;
      ed = (dt - sdt) / sdt;
      printf("| %s | %g | %zu | %.3g | %.3g | %.3g | %.6g | %.6g | %.1e | %.3g | %.6g | %.6g | "
             "%.1e |\n",
             L->name, eta, sphstab_scene_shells(s0), 1e3 * tplan, 1e3 * tfirst,
             1e3 * median(ts, REPS), rate / c0, srate / c0, er, 1e3 * median(td, REPS),
             dt * c1 / eta, sdt * c1 / eta, ed);
      if (tsv)
        fprintf(tsv,
                "search\t%s\t%g\t%zu\t%.6g\t%.6g\t%.6g\t%.9g\t%.9g\t%.3g\t%.6g\t%.9g\t%.9g\t%.3g\n",
                L->name, eta, sphstab_scene_shells(s0), 1e3 * tplan, 1e3 * tfirst,
                1e3 * median(ts, REPS), rate / c0, srate / c0, er, 1e3 * median(td, REPS),
                dt * c1 / eta, sdt * c1 / eta, ed);
      sphstab_scene_free(s0);
      sphstab_scene_free(s1);
    }
  return 0;
}

/* CPU seconds of this process. */
static double cpu_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

#if SPHSTAB_VERSION_MAJOR > 0 || SPHSTAB_VERSION_MINOR >= 3
/* --only solid_search: the viscous solid above on lattice L at h/dx eta in
 * the units of the tests' scenes (dx 0.731, mass 1.37, epsilon 0.01;
 * tests/cases.h's tc_base), so that the figures compare with theirs. */
static int solid_search(const lattice *L, double eta, int kdk)
{
  const double stress[9] = {0.05, 0, 0, 0, 0.01, 0, 0, 0, 0};
  double sig[9], rho0, K, dtm, rate, t0, t1, theta[3] = {0, 0, 0};
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_verdict v;
  int st, i;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find("cubic");
  p.dim = L->dim;
  p.lattice = L->l;
  p.dx = 0.731;
  p.h = eta * p.dx;
  p.mass = 1.37;
  p.bulk_modulus = 2.385;
  p.alpha = 1.0;
  p.epsilon = 0.01;
  p.rho0 = 1.0;
  p.dt = 0.05;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.integrator = kdk ? SPHSTAB_INTEGRATOR_KDK : SPHSTAB_INTEGRATOR_LEAPFROG;
  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL)
    goto fail;
  for (i = 0; i < 9; i++)
    sig[i] = stress[i] * sphstab_scene_density(sc);
  if ((st = sphstab_material_from_stress_tensor(sc, sig, 1.0, &rho0, &K, p.deviatoric_prestress)) !=
      SPHSTAB_OK)
    goto fail;
  p.rho0 = rho0;
  p.bulk_modulus = K;
  p.shear_modulus = 0.3 * K;
  p.dt = 0.1 * p.h;
  if ((st = sphstab_scene_set_params(sc, &p)) != SPHSTAB_OK)
    goto fail;
  t0 = cpu_now();
  if ((st = sphstab_stability(sc, &v, &dtm)) == SPHSTAB_OK)
    st = sphstab_max_growth_k(sc, theta, &rate);
  t1 = cpu_now();
  if (st != SPHSTAB_OK)
    goto fail;
  sphstab_scene_free(sc);
  printf("solid_search %s h/dx %g %s: %.6f s CPU\nverdict %d dt_max %.17g rate %.17g at "
         "%.17g %.17g %.17g\n",
         L->name, eta, kdk ? "kdk" : "leapfrog", t1 - t0, (int)v, dtm, rate, theta[0], theta[1],
         theta[2]);
  return 0;
fail:
  fprintf(stderr, "bench_nd: solid_search %s h/dx %g: %s\n", L->name, eta, sphstab_strerror(st));
  sphstab_scene_free(sc);
  return 1;
}

/* --answers: the verdict, dt_max, the fastest rate and its mode to 17
 * digits of 480 viscous scenes (alpha 0.5, epsilon 0.01, cubic kernel, dx
 * = m = K = 1): the five lattices (h/dx 1.3, 2, 1.2, 1.2, 1.5), the
 * difference and symmetric forms, summation and continuity density, the
 * leapfrog and KDK, strain +-0.02, c dt/h 0.05, 0.3 and 1.5, a fluid and
 * a solid (G 0.3 K), one line each, so that two builds' answers can be
 * diffed. */
static int answers(void)
{
  static const double eta[NLAT] = {1.3, 2.0, 1.2, 1.2, 1.5}, strains[2] = {0.02, -0.02},
                      cfls[3] = {0.05, 0.3, 1.5};
  static const sphstab_form forms[2] = {SPHSTAB_FORM_DIFFERENCE, SPHSTAB_FORM_SYMMETRIC};
  static const sphstab_density dens[2] = {SPHSTAB_DENSITY_SUMMATION, SPHSTAB_DENSITY_CONTINUITY};
  static const sphstab_integrator its[2] = {SPHSTAB_INTEGRATOR_LEAPFROG, SPHSTAB_INTEGRATOR_KDK};
  size_t i;
  for (i = 0; i < NLAT * 2 * 2 * 2 * 2 * 3 * 2; i++) {
    /* i's digits, the last fastest: lattice, form, density, integrator,
     * strain, dt, solid. */
    size_t sol = i % 2, h = i / 2 % 3, g = i / 6 % 2, e = i / 12 % 2, c = i / 24 % 2,
           b = i / 48 % 2, a = i / 96;
    sphstab_params p;
    sphstab_scene *sc;
    sphstab_verdict v = SPHSTAB_STABLE;
    double dtm = 0.0, th[3] = {0, 0, 0}, rate = 0.0;
    int st;
    sphstab_params_init(&p);
    p.dim = lattices[a].dim;
    p.lattice = lattices[a].l;
    p.kernel = sphstab_kernel_find("cubic");
    p.dx = p.mass = p.bulk_modulus = p.rho0 = 1.0;
    p.h = eta[a];
    p.alpha = 0.5;
    p.epsilon = 0.01;
    p.form = forms[b];
    p.density = dens[c];
    p.integrator = its[e];
    p.shear_modulus = sol ? 0.3 : 0.0;
    if ((sc = sphstab_scene_alloc(&p, &st)) == NULL) {
      printf("%s %zu %zu %zu %zu %zu %zu: scene %d\n", lattices[a].name, b, c, e, g, h, sol, st);
      continue;
    }
    p.rho0 = sphstab_scene_density(sc) * (1.0 - strains[g]);
    if ((st = sphstab_scene_set_params(sc, &p)) == SPHSTAB_OK) {
      p.dt = cfls[h] * p.h / sphstab_scene_sound_speed(sc);
      st = sphstab_scene_set_params(sc, &p);
    }
    if (st == SPHSTAB_OK)
      st = sphstab_stability(sc, &v, &dtm);
    printf("%s %zu %zu %zu %zu %zu %zu: st %d verdict %d dt_max %.17g", lattices[a].name, b, c, e,
           g, h, sol, st, (int)v, dtm);
    st = st == SPHSTAB_OK ? sphstab_max_growth_k(sc, th, &rate) : st;
    printf(" | st %d rate %.17g k %.17g %.17g %.17g\n", st, rate, th[0], th[1], th[2]);
    sphstab_scene_free(sc);
  }
  return 0;
}
#endif

/* --only WHAT LATTICE H_OVER_DX: one piece, its CPU time on stdout. */
static int only(const char *what, const char *lat, const char *eta_s, const char *ig)
{
  static double th[3 * NMODE];
  unsigned long long seed = 2385;
  const lattice *L = NULL;
  sphstab_scene *sc;
  double eta, t0, t1, out[9], theta[3];
  char *end;
  size_t il;
  int i, st = SPHSTAB_OK, search = strcmp(what, "search") == 0,
         sym = strcmp(what, "dt_max_sym") == 0;
  int dtm = sym || strcmp(what, "dt_max") == 0;
  for (il = 0; il < NLAT; il++)
    if (strcmp(lat, lattices[il].name) == 0)
      L = &lattices[il];
  eta = strtod(eta_s, &end);
#if SPHSTAB_VERSION_MAJOR > 0 || SPHSTAB_VERSION_MINOR >= 3
  if (strcmp(what, "solid_search") == 0 && L != NULL && *end == '\0' && eta > 0.0 &&
      (ig == NULL || strcmp(ig, "kdk") == 0 || strcmp(ig, "leapfrog") == 0))
    return solid_search(L, eta, ig == NULL || strcmp(ig, "kdk") == 0);
#endif
  if (ig != NULL || L == NULL || *end != '\0' || !(eta > 0.0) ||
      (!search && !dtm && strcmp(what, "rs_k") != 0 && strcmp(what, "rate_k") != 0 &&
       strcmp(what, "rate_k_visc") != 0)) {
    fprintf(
        stderr,
        "bench_nd: --only rs_k|rate_k|rate_k_visc|search|dt_max|dt_max_sym LATTICE H_OVER_DX, or "
        "solid_search LATTICE H_OVER_DX [leapfrog|kdk]: got '%s %s %s%s%s'\n",
        what, lat, eta_s, ig != NULL ? " " : "", ig != NULL ? ig : "");
    return 2;
  }
  for (i = 0; i < 3 * NMODE; i++)
    th[i] = 3.0 * (2.0 * uniform(&seed) - 1.0); /* table 1's modes */
  if (dtm) /* table 2's dt scene, or it in the symmetric form (no mode with a unit root) */
    sc = scene(L, eta, sym ? SPHSTAB_FORM_SYMMETRIC : SPHSTAB_FORM_DIFFERENCE, 0.02, 0.5, 0.1);
  else
    sc = search ? scene(L, eta, SPHSTAB_FORM_SYMMETRIC, -0.02, 0.0, 0.1)
                : scene(L, eta, SPHSTAB_FORM_SYMMETRIC, -0.01,
                        strcmp(what, "rate_k_visc") == 0 ? 0.5 : 0.0, 0.1);
  if (sc == NULL)
    return 1;
  if (dtm) {
    st = sphstab_dt_max(sc, out); /* plans the grid */
    search_again(sc);
  }
  t0 = cpu_now();
  if (search)
    st = sphstab_max_growth_k(sc, theta, out);
  else if (dtm)
    st = st == SPHSTAB_OK ? sphstab_dt_max(sc, out) : st;
  else
    for (i = 0; i < NMODE && st == SPHSTAB_OK; i++)
      st = strcmp(what, "rs_k") == 0 ? rs_call(sc, th + 3 * i, out)
                                     : rate_call(sc, th + 3 * i, out);
  t1 = cpu_now();
  sphstab_scene_free(sc);
  if (st != SPHSTAB_OK) {
    fprintf(stderr, "bench_nd: %s %s h/dx %g: %s\n", what, L->name, eta, sphstab_strerror(st));
    return 1;
  }
  if (search || dtm)
    printf("%s %s h/dx %g: %.6f s CPU\n", what, L->name, eta, t1 - t0);
  else
    printf("%s %s h/dx %g: %.6f s CPU for %d modes\n", what, L->name, eta, t1 - t0, NMODE);
  return 0;
}

int main(int argc, char **argv)
{
  FILE *tsv = NULL;
  int st;
#if SPHSTAB_VERSION_MAJOR > 0 || SPHSTAB_VERSION_MINOR >= 3
  if (argc == 2 && strcmp(argv[1], "--answers") == 0)
    return answers();
#endif
  if (argc >= 2 && strcmp(argv[1], "--only") == 0) {
    if (argc != 5 && argc != 6) {
      fprintf(stderr,
              "bench_nd: --only takes WHAT LATTICE H_OVER_DX [INTEGRATOR]\nTry '%s --help'.\n",
              argv[0]);
      return 2;
    }
    return only(argv[2], argv[3], argv[4], argc == 6 ? argv[5] : NULL);
  }
  st = bench_args(
      argc, argv, 1,
      "[TSV] | --only rs_k|rate_k|rate_k_visc|search|dt_max|dt_max_sym LATTICE H_OVER_DX\n"
      "  | --only solid_search LATTICE H_OVER_DX [leapfrog|kdk] | --answers\nThe "
      "2D/3D analysis: one mode's cost against the neighbours, the zone "
      "search's\ncost and its error against a dense scan; the markdown tables on "
      "standard output,\nthe TSV into the file TSV (skipped when not given).  Run "
      "by make bench\n(bench/report.sh).\n");
  if (st >= 0)
    return st;
  if (argc > 1 && (tsv = bench_open(argv[1])) == NULL)
    return 1;
  printf("### One mode against the number of neighbours\n\n");
  if (evaluation_table(tsv) != 0)
    return 1;
  printf("\n### The zone search against a dense scan\n\n");
  if (search_table(tsv) != 0)
    return 1;
  if (tsv)
    fclose(tsv);
  return 0;
}
