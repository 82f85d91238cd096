/* bench_error_time.c: run time against error of the fastest-growing mode: closed form, closed-form scans, LAPACKE scans (docs/benchmarks.md). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "oracle_stress.h"
#include "sphstab.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * The question: how fast, and how accurately, does each method give the
 * growth rate of the fastest-growing mode, max over theta in (0, pi] of
 * ln|lambda_max| / dt, of a set of unstable scenes?
 *
 * Scenes (NSCENE): every kernel x {paper/neighbour, symmetric/summation,
 * asymmetric/continuity} x h/dx in {1.37, 2.21}, strain -0.02 (tension),
 * dx 0.731, m 1.37, K 2.385, alpha 0.3, epsilon 0.01, dt 0.2 dx/c.
 *
 * Reference: the long-double oracle (tests/oracle_stress.h: direct sums
 * with cancellation-free versines, roots of the shifted polynomial), scanned
 * on 20000 angles and refined by golden section around every local maximum
 * of the scan to 1e-14 in theta.  Its own error (the oracle's long-double
 * round-off and the refinement) is below 1e-16 relative, so relative errors
 * down to about 1e-15 are resolved; smaller ones are reported as that
 * floor (1e-16).
 *
 * Methods (rows of the table, one line of the figure per family):
 *   max_growth     sphstab_max_growth (grid scan + Brent; closed-form roots);
 *   scan-closed M  max over theta_i = pi i / M of sphstab_growth_rate;
 *   scan-LAPACKE M max over theta_i of ln(max |lambda|) / dt, lambda from
 *                  LAPACKE_dgeev on the matrix of sphstab_amplification.
 * A method is an entry of the table `methods` below: a name, a parameter
 * and a function (scene -> rate).  The integrator's rows (the rate measured
 * by simulation, sphstab_sim_* and sphstab_fit_*) are to be added there
 * when that part of the library exists.
 *
 * Timing: each method runs over all scenes REPS times; the time per answer
 * is the median over the repetitions of (elapsed / NSCENE).  Error: median
 * and maximum over the scenes of |rate - reference| / reference.
 */

#define REPS 5
#define NETA 2
#define NFD 3
#define NSCENE_MAX 64
#define ERR_FLOOR 1e-16

typedef double (*rate_fn)(const sphstab_scene *s, const sphstab_params *p, int m);

typedef struct {
  const char *family; /* one line of the figure per family */
  int m;              /* parameter: scan points (0: none) */
  rate_fn fn;
} method;

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double rate_max_growth(const sphstab_scene *s, const sphstab_params *p, int m)
{
  double th, rate;
  (void)p;
  (void)m;
  sphstab_max_growth(s, &th, &rate);
  return rate;
}

static double rate_scan_closed(const sphstab_scene *s, const sphstab_params *p, int m)
{
  double best = 0;
  int i;
  (void)p;
  for (i = 1; i <= m; i++) {
    double g;
    sphstab_growth_rate(s, i == m ? M_PI : M_PI * i / m, &g);
    if (g > best)
      best = g;
  }
  return best;
}

static double rate_scan_lapacke(const sphstab_scene *s, const sphstab_params *p, int m)
{
  double best = 0;
  int i;
  for (i = 1; i <= m; i++) {
    double a[9], re[3], im[3], lm = 0;
    size_t n, k;
    sphstab_amplification(s, i == m ? M_PI : M_PI * i / m, a, &n);
    LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int)n, a, (lapack_int)n, re, im, NULL, 1,
                  NULL, 1);
    for (k = 0; k < n; k++)
      lm = fmax(lm, hypot(re[k], im[k]));
    if (log(lm) / p->dt > best)
      best = log(lm) / p->dt;
  }
  return best;
}

static const method methods[] = {
    {"max_growth", 0, rate_max_growth},        {"scan-closed", 8, rate_scan_closed},
    {"scan-closed", 32, rate_scan_closed},     {"scan-closed", 128, rate_scan_closed},
    {"scan-closed", 512, rate_scan_closed},    {"scan-closed", 2048, rate_scan_closed},
    {"scan-closed", 8192, rate_scan_closed},   {"scan-LAPACKE", 8, rate_scan_lapacke},
    {"scan-LAPACKE", 32, rate_scan_lapacke},   {"scan-LAPACKE", 128, rate_scan_lapacke},
    {"scan-LAPACKE", 512, rate_scan_lapacke},  {"scan-LAPACKE", 2048, rate_scan_lapacke},
    {"scan-LAPACKE", 8192, rate_scan_lapacke},
    /* The integrator's measurement rows go here, e.g.
     * {"simulation", nsteps, rate_simulated}, once sphstab_sim_* exist. */
};
#define NMETHOD (sizeof methods / sizeof methods[0])

/* The reference rate of the oracle at theta (with the neutral root of
 * continuity density). */
static long double ref_at(const ox_scene *o, long double theta)
{
  long double r, s, dr, ds, ln;
  ox_rs(o, theta, &r, &s, &dr, &ds, NULL);
  ln = ox_lnmax(r, s, o->dt);
  if (o->density == SPHSTAB_DENSITY_CONTINUITY && ln < 0)
    ln = 0;
  return ln / o->dt;
}

static long double reference(const ox_scene *o, long double *theta)
{
  enum { M = 20000 };
  static long double v[M + 1];
  long double best = 0, gr = 0.6180339887498948482L;
  int i;
  *theta = 0;
  for (i = 1; i <= M; i++)
    v[i] = ref_at(o, i == M ? OX_PI : OX_PI * i / M);
  for (i = 1; i <= M; i++) {
    long double a, b, x1, x2, f1, f2;
    int it;
    if (v[i] > best) {
      best = v[i];
      *theta = i == M ? OX_PI : OX_PI * i / M;
    }
    if (!(i < M && v[i] >= v[i - 1 > 0 ? i - 1 : 1] && v[i] >= v[i + 1]))
      continue;
    a = OX_PI * (i - 1) / M;
    b = OX_PI * (i + 1) / M;
    x1 = b - gr * (b - a);
    x2 = a + gr * (b - a);
    f1 = ref_at(o, x1);
    f2 = ref_at(o, x2);
    for (it = 0; it < 100 && b - a > 1e-14L; it++) {
      if (f1 > f2) {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - gr * (b - a);
        f1 = ref_at(o, x1);
      } else {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + gr * (b - a);
        f2 = ref_at(o, x2);
      }
    }
    if (f1 > best) {
      best = f1;
      *theta = x1;
    }
    if (f2 > best) {
      best = f2;
      *theta = x2;
    }
  }
  return best;
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int main(int argc, char **argv)
{
  static const sphstab_form forms[NFD] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_SYMMETRIC,
                                          SPHSTAB_FORM_ASYMMETRIC};
  static const sphstab_density dens[NFD] = {SPHSTAB_DENSITY_NEIGHBOUR, SPHSTAB_DENSITY_SUMMATION,
                                            SPHSTAB_DENSITY_CONTINUITY};
  static const double etas[NETA] = {1.37, 2.21};
  sphstab_scene *scenes[NSCENE_MAX];
  sphstab_params params[NSCENE_MAX];
  double ref[NSCENE_MAX];
  int interior[NSCENE_MAX], ninterior = 0;
  FILE *tsv = argc > 1 ? fopen(argv[1], "w") : NULL;
  size_t k, e, fd, im;
  int ns = 0, i, st;
  for (k = 0; k < sphstab_kernel_count(); k++)
    for (fd = 0; fd < NFD; fd++)
      for (e = 0; e < NETA; e++) {
        sphstab_params p;
        ox_scene *o;
        double rho, c;
        sphstab_params_init(&p);
        p.kernel = sphstab_kernel_get(k);
        p.form = forms[fd];
        p.density = dens[fd];
        p.dx = 0.731;
        p.h = etas[e] * p.dx;
        p.mass = 1.37;
        p.bulk_modulus = 2.385;
        p.alpha = 0.3;
        p.epsilon = 0.01;
        scenes[ns] = sphstab_scene_alloc(&p, &st);
        rho = sphstab_scene_density(scenes[ns]);
        p.rho0 = rho * 1.02;
        c = sqrt(p.bulk_modulus * p.rho0) / rho;
        p.dt = 0.2 * p.dx / c;
        sphstab_scene_set_params(scenes[ns], &p);
        o = (ox_scene *)malloc(sizeof *o);
        if (o == NULL || !ox_init(o, &p, (int)sphstab_scene_shells(scenes[ns]))) {
          free(o);
          return 1;
        }
        {
          long double th;
          ref[ns] = (double)reference(o, &th);
          interior[ns] = th < OX_PI - 1e-6L; /* the fastest mode is not the 2 dx mode */
        }
        free(o);
        params[ns] = p;
        if (!(ref[ns] > 0)) { /* only growing scenes: a relative error needs a rate */
          sphstab_scene_free(scenes[ns]);
          continue;
        }
        ninterior += interior[ns];
        ns++;
      }
  if (ns == 0)
    return 1;
  printf(
      "%d growing scenes (every kernel x paper/neighbour, symmetric/summation, "
      "asymmetric/continuity x h/dx 1.37, 2.21; tension 0.02); in %d of them the fastest mode "
      "is interior (theta < pi), in the others it is the 2 dx mode, which every scan contains.\n\n",
      ns, ninterior);
  printf("| method | scan points | time per answer (s) | median rel. error | median rel. error, "
         "interior modes | max rel. error |\n");
  printf("| --- | --- | --- | --- | --- | --- |\n");
  if (tsv)
    fprintf(tsv, "# family\tm\ttime_per_answer_s\tmedian_rel_err\tmedian_rel_err_interior\t"
                 "max_rel_err\n");
  for (im = 0; im < NMETHOD; im++) {
    const method *md = &methods[im];
    double t[REPS], err[NSCENE_MAX] = {0}, erri[NSCENE_MAX] = {0}, emax = 0, emed, emedi, tpa;
    int ni = 0;
    int rep;
    for (rep = 0; rep < REPS; rep++) {
      double t0 = now(), sink = 0;
      for (i = 0; i < ns; i++)
        sink += md->fn(scenes[i], &params[i], md->m);
      t[rep] = (now() - t0) / ns;
      if (sink != sink)
        printf("(NaN)\n");
    }
    for (i = 0; i < ns; i++) {
      err[i] = fmax(fabs(md->fn(scenes[i], &params[i], md->m) - ref[i]) / ref[i], ERR_FLOOR);
      emax = fmax(emax, err[i]);
      if (interior[i])
        erri[ni++] = err[i];
    }
    tpa = median(t, REPS);
    emed = median(err, ns);
    emedi = ni > 0 ? median(erri, ni) : 0;
    if (md->m)
      printf("| %s | %d | %.3g | %.2g | %.2g | %.2g |\n", md->family, md->m, tpa, emed, emedi,
             emax);
    else
      printf("| %s | grid 32 (n + 1) + Brent | %.3g | %.2g | %.2g | %.2g |\n", md->family, tpa,
             emed, emedi, emax);
    if (tsv)
      fprintf(tsv, "%s\t%d\t%.6g\t%.6g\t%.6g\t%.6g\n", md->family, md->m, tpa, emed, emedi, emax);
    fflush(stdout);
  }
  if (tsv)
    fclose(tsv);
  for (i = 0; i < ns; i++)
    sphstab_scene_free(scenes[i]);
  return 0;
}
