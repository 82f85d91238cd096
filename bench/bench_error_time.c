/* bench_error_time.c: run time against error of the fastest-growing mode: closed form, closed-form scans, LAPACKE scans (docs/benchmarks.md). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "oracle_stress.h"
#include "bench.h"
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
 * and a function (scene -> rate).
 *
 * Timing: each method runs over all scenes REPS times; the time per answer
 * is the median over the repetitions of (elapsed / NSCENE).  Error: median
 * and maximum over the scenes of |rate - reference| / reference.
 *
 * The integrator's rows (the same rate measured by simulation,
 * sphstab_sim_* and sphstab_fit_*) are the table `sim_methods` further
 * down; they run on a subset of the scenes (see there).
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
    /* The integrator's rows: sim_methods below. */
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

/*
 * The integrator's rows: the same question answered by simulation.
 *
 * Scenes: the NSIM cubic scenes of the set (paper/neighbour,
 * symmetric/summation, asymmetric/continuity x h/dx 1.37, 2.21; the fastest
 * mode is the 2 dx mode at h/dx 1.37 and interior at 2.21).  A simulated
 * answer costs 1e3 to 1e5 times an analysed one (the growth per step of
 * these scenes is 7e-4 to 4e-3), so the rows run on this subset only, to
 * keep make bench within minutes; max_growth and two scans are repeated on
 * the same subset for comparison.
 *
 * A row is a start, a chain length n and a run length G: the run has
 * ceil(ln G / (g dt)) steps, g the analysis' fastest rate (the time in
 * which the fastest mode grows by G; the analysis sets only the run length,
 * so that all rows run comparable physical times).  Starts:
 *   eigenmode: periodic chain; sphstab_sim_set_eigenmode on the lattice mode
 *              theta_k = 2 pi k / n nearest the analysis' fastest theta
 *              (sphstab_max_growth), position amplitude 1e-10 dx (one row
 *              1e-8 dx); the mode's
 *              position projection is recorded and fitted by
 *              sphstab_fit_growth;
 *   position:  the same k, but a plain position mode 1e-10 dx cos(theta_k i)
 *              through sphstab_sim_set_state (no eigenvector: both roots
 *              are excited, and for continuity density rho starts by
 *              summation); two fits of the same record: sphstab_fit_growth,
 *              and sphstab_fit_recurrence over the whole run, whose
 *              polynomial's larger root gives the rate;
 *   kick:      fixed ends, n odd, a velocity kick of 1e-10 c on the middle
 *              particle (the paper's test), whose velocity is recorded and
 *              fitted by sphstab_fit_growth; no analysis but the run length;
 *              and the same fit plus the Laplace correction
 *              ln(t1/t0) / (2 (t1 - t0)) over the fit's window [t0, t1]
 *              (a kicked particle sums the modes near the fastest one,
 *              v ~ e^(g t) / sqrt(t); t0 >= dt).
 * Time per answer: everything from the scene to the rate (max_growth for k
 * and the run length, sphstab_sim_alloc, the start, the run, the fits),
 * median over REPS_SIM repetitions interleaved over the rows (the fits of
 * one run share its time).  Errors against the same reference and, for the
 * periodic starts, against the analysis' own rate at the lattice mode,
 * sphstab_growth_rate(theta_k): that separates what the measurement gets
 * wrong from the quantisation of theta (the chain only has theta_k).
 */

#define REPS_SIM 3
#define NSIM_MAX 8

typedef enum { START_EIGENMODE, START_POSITION, START_KICK } sim_start;

typedef struct {
  const char *name[2]; /* the fits of one run: [1] NULL if there is one */
  const char *id[2];   /* their ids in the TSV (the figure's lines) */
  sim_start start;
  size_t n;         /* chain length */
  double growth;    /* run length: the fastest mode grows by this factor */
  double amplitude; /* of the start, in units of dx (of c for the kick) */
} sim_method;

#define EIGEN {"eigenmode, fit_growth", NULL}, {"eigen", NULL}, START_EIGENMODE
#define EIGEN8 {"eigenmode (1e-8 dx start), fit_growth", NULL}, {"eigen8", NULL}, START_EIGENMODE
#define POSITION                                                                                   \
  {"position mode, fit_growth", "position mode, fit_recurrence"}, {"pos-growth", "pos-recur"},     \
      START_POSITION
#define KICK                                                                                       \
  {"kick, fit_growth", "kick, fit_growth + Laplace"}, {"kick", "kick-laplace"}, START_KICK

/* The rows: along n at growth 1e2 and along the growth at n = 256 for the
 * eigenmode; along the growth for the position mode; along both for the
 * kick; and one eigenmode row started at 1e-8 dx instead of 1e-10 dx, which
 * shows how much of the error is the round-off floor of the small start.
 * (n = 4096 would cost 12 s a pass over the scenes, 3 passes: more than
 * make bench's budget; the n^-2 trend of the quantisation can be read off
 * the rows up to 2048.) */
static const sim_method sim_methods[] = {
    {EIGEN, 64, 1e2, 1e-10},     {EIGEN, 256, 1e2, 1e-10},    {EIGEN, 1024, 1e2, 1e-10},
    {EIGEN, 2048, 1e2, 1e-10},   {EIGEN, 256, 1e4, 1e-10},    {EIGEN, 256, 1e6, 1e-10},
    {EIGEN8, 256, 1e2, 1e-8},    {POSITION, 256, 1e2, 1e-10}, {POSITION, 256, 1e4, 1e-10},
    {POSITION, 256, 1e6, 1e-10}, {KICK, 65, 1e4, 1e-10},      {KICK, 129, 1e4, 1e-10},
    {KICK, 257, 1e2, 1e-10},     {KICK, 257, 1e4, 1e-10},     {KICK, 257, 1e6, 1e-10},
};
#define NSIM_METHOD (sizeof sim_methods / sizeof sim_methods[0])

/* The lines of the figure: the rows of one fit along n at a fixed growth
 * (n = 0) or along the growth at a fixed n (growth = 0). */
typedef struct {
  const char *id;
  size_t n;
  double growth;
} sim_line;

static const sim_line sim_lines[] = {
    {"eigen", 0, 1e2}, {"eigen", 256, 0},        {"pos-growth", 256, 0}, {"pos-recur", 256, 0},
    {"kick", 257, 0},  {"kick-laplace", 257, 0}, {"kick", 0, 1e4},       {"kick-laplace", 0, 1e4},
};

/* The rate of the larger root of lambda^2 - 2B lambda + C (ln|lambda| / dt,
 * through log1p: |lambda| - 1 is small). */
static double recurrence_rate(double twoB, double C, double dt)
{
  double B = 0.5 * twoB, disc = B * B - C;
  if (disc >= 0)
    return log1p((fabs(B) - 1.0) + sqrt(disc)) / dt;
  return 0.5 * log(C) / dt;
}

/* One simulated answer for scene s (parameters p): the rates of the row's
 * fits into rate[0..1] (NaN where a fit is missing or fails), the steps run
 * and the lattice angle theta_k (0 for the kick).  Returns the status of the
 * first failing call (the rates are then NaN). */
static int sim_answer(const sphstab_scene *s, const sphstab_params *p, const sim_method *md,
                      double rate[2], size_t *steps, double *theta_k)
{
  double th, g, *a = NULL, *xi = NULL;
  size_t n = md->n, k, nsteps, done, i;
  sphstab_growth_fit fit;
  sphstab_sim *sim;
  int st, kick = md->start == START_KICK;
  rate[0] = rate[1] = (double)NAN;
  *steps = 0;
  *theta_k = 0;
  st = sphstab_max_growth(s, &th, &g);
  if (st != SPHSTAB_OK)
    return st;
  nsteps = (size_t)ceil(log(md->growth) / (g * p->dt));
  *steps = nsteps;
  k = (size_t)floor(th / (2 * M_PI) * (double)n + 0.5);
  k = k < 1 ? 1 : k > n / 2 ? n / 2 : k;
  if (!kick)
    *theta_k = 2 * k == n ? M_PI : 2 * M_PI * (double)k / (double)n;
  sim = sphstab_sim_alloc(p, n, kick ? SPHSTAB_FIXED_ENDS : SPHSTAB_PERIODIC, &st);
  a = (double *)malloc((nsteps + 1) * sizeof *a);
  if (md->start == START_POSITION)
    xi = (double *)malloc(n * sizeof *xi);
  if (sim == NULL || a == NULL || (md->start == START_POSITION && xi == NULL)) {
    st = sim == NULL ? st : SPHSTAB_ENOMEM;
    goto done;
  }
  switch (md->start) {
  case START_EIGENMODE:
    st = sphstab_sim_set_eigenmode(sim, s, k, md->amplitude * p->dx);
    break;
  case START_POSITION:
    /* cos(theta_k i) with the argument reduced exactly (k i mod n). */
    for (i = 0; i < n; i++)
      xi[i] = md->amplitude * p->dx * cos(2 * M_PI * (double)((k * i) % n) / (double)n);
    st = sphstab_sim_set_state(sim, xi, NULL);
    break;
  default:
    st = sphstab_sim_kick(sim, n / 2, md->amplitude * sphstab_scene_sound_speed(s));
    break;
  }
  if (st == SPHSTAB_OK)
    st = sphstab_sim_record(sim, nsteps,
                            kick ? SPHSTAB_RECORD_VELOCITY : SPHSTAB_RECORD_MODE_POSITION,
                            kick ? n / 2 : k, a, &done);
  if (st == SPHSTAB_OK)
    st = sphstab_fit_growth(a, nsteps + 1, p->dt, &fit);
  if (st != SPHSTAB_OK)
    goto done;
  rate[0] = fit.rate;
  if (md->start == START_POSITION) {
    double twoB, C;
    if (sphstab_fit_recurrence(a, 0, nsteps, &twoB, &C) == SPHSTAB_OK)
      rate[1] = recurrence_rate(twoB, C, p->dt);
  } else if (kick) {
    double t0 = (double)(fit.first > 0 ? fit.first : 1) * p->dt, t1 = (double)fit.last * p->dt;
    if (t1 > t0)
      rate[1] = fit.rate + log(t1 / t0) / (2 * (t1 - t0));
  }
done:
  free(a);
  free(xi);
  sphstab_sim_free(sim);
  return st;
}

/* Results of one row of the simulation table (one fit of one run). */
typedef struct {
  double time, emed, emedi, emax, elat, elatmax;
  size_t steps, failed;
} sim_result;

static double rel_err(double x, double want)
{
  return x == x ? fmax(fabs(x - want) / want, ERR_FLOOR) : 1.0; /* a failed fit counts as 100% */
}

/* The analysis rows repeated on the subset: "| name | ... |" lines. */
static void subset_analysis(FILE *md, sphstab_scene *const *sc, const sphstab_params *pa,
                            const double *ref, const int *interior, int ns, double *t_mg)
{
  static const int pick[] = {0, 2, 5}; /* max_growth, scan-closed 32, 2048 */
  size_t ip;
  for (ip = 0; ip < sizeof pick / sizeof pick[0]; ip++) {
    const method *m = &methods[pick[ip]];
    double t[REPS], err[NSIM_MAX], erri[NSIM_MAX], emax = 0;
    int rep, i, ni = 0;
    for (rep = 0; rep < REPS; rep++) {
      double t0 = now(), sink = 0;
      for (i = 0; i < ns; i++)
        sink += m->fn(sc[i], &pa[i], m->m);
      t[rep] = (now() - t0) / ns;
      if (sink != sink)
        fprintf(md, "(NaN)\n");
    }
    for (i = 0; i < ns; i++) {
      err[i] = rel_err(m->fn(sc[i], &pa[i], m->m), ref[i]);
      emax = fmax(emax, err[i]);
      if (interior[i])
        erri[ni++] = err[i];
    }
    if (ip == 0)
      *t_mg = median(t, REPS);
    if (m->m)
      fprintf(md, "| analysis: %s %d | - | - | - | %.3g | %.2g | %.2g | %.2g | - |\n", m->family,
              m->m, median(t, REPS), median(err, ns), ni ? median(erri, ni) : 0, emax);
    else
      fprintf(md, "| analysis: %s | - | - | - | %.3g | %.2g | %.2g | %.2g | - |\n", m->family,
              median(t, REPS), median(err, ns), ni ? median(erri, ni) : 0, emax);
  }
}

/* The simulation rows on the ns scenes sc (parameters pa, reference ref,
 * interior flags): the markdown table into md, the figure's lines into tsv
 * (either may be NULL).  0 on success. */
static int sim_rows(sphstab_scene *const *sc, const sphstab_params *pa, const double *ref,
                    const int *interior, int ns, FILE *tsv, FILE *md)
{
  static double rates[NSIM_METHOD][NSIM_MAX][2], theta_k[NSIM_METHOD][NSIM_MAX];
  static size_t steps[NSIM_METHOD][NSIM_MAX];
  static int status[NSIM_METHOD][NSIM_MAX];
  static double t[NSIM_METHOD][REPS_SIM];
  static sim_result res[NSIM_METHOD][2];
  double t_mg = 0;
  size_t im, il;
  int rep, i, v, ninterior = 0;
  if (ns > NSIM_MAX)
    return 1;
  for (i = 0; i < ns; i++)
    ninterior += interior[i];
  /* Repetitions outermost, so that a burst of load from the machine's
   * other users spreads over the rows. */
  for (rep = 0; rep < REPS_SIM; rep++)
    for (im = 0; im < NSIM_METHOD; im++) {
      double t0 = now();
      for (i = 0; i < ns; i++) {
        double r[2], th;
        size_t nst;
        int st = sim_answer(sc[i], &pa[i], &sim_methods[im], r, &nst, &th);
        if (rep == 0) { /* the runs are deterministic: every repetition gives these */
          rates[im][i][0] = r[0];
          rates[im][i][1] = r[1];
          steps[im][i] = nst;
          theta_k[im][i] = th;
          status[im][i] = st;
        }
      }
      t[im][rep] = (now() - t0) / ns;
    }
  for (im = 0; im < NSIM_METHOD; im++)
    for (v = 0; v < 2; v++) {
      const sim_method *m = &sim_methods[im];
      sim_result *r = &res[im][v];
      double err[NSIM_MAX], erri[NSIM_MAX], elat[NSIM_MAX], st[NSIM_MAX];
      int ni = 0;
      if (m->name[v] == NULL)
        continue;
      r->time = median(t[im], REPS_SIM);
      r->emax = 0;
      r->failed = 0;
      for (i = 0; i < ns; i++) {
        double x = rates[im][i][v];
        err[i] = rel_err(x, ref[i]);
        r->emax = fmax(r->emax, err[i]);
        r->failed += !(x == x);
        if (interior[i])
          erri[ni++] = err[i];
        st[i] = (double)steps[im][i];
        if (m->start != START_KICK) {
          double gk;
          sphstab_growth_rate(sc[i], theta_k[im][i], &gk);
          elat[i] = rel_err(x, gk);
        }
      }
      r->emed = median(err, ns);
      r->emedi = ni ? median(erri, ni) : 0;
      r->elat = r->elatmax = (double)NAN;
      if (m->start != START_KICK) {
        r->elatmax = 0;
        for (i = 0; i < ns; i++)
          r->elatmax = fmax(r->elatmax, elat[i]);
        r->elat = median(elat, ns);
      }
      r->steps = (size_t)median(st, ns);
    }
  if (md) {
    fprintf(md,
            "%d cubic scenes of the set (paper/neighbour, symmetric/summation, "
            "asymmetric/continuity x h/dx 1.37, 2.21); in %d of them the fastest mode is "
            "interior.\n\n",
            ns, ninterior);
    fprintf(md, "| method | chain n | run: fastest mode grows by | steps (median) | time per "
                "answer (s) | median rel. error | median rel. error, interior modes | max rel. "
                "error | rel. error against the lattice mode's own rate: median, max |\n");
    fprintf(md, "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    subset_analysis(md, sc, pa, ref, interior, ns, &t_mg);
    for (im = 0; im < NSIM_METHOD; im++)
      for (v = 0; v < 2; v++) {
        const sim_method *m = &sim_methods[im];
        const sim_result *r = &res[im][v];
        char lat[32] = "-";
        if (m->name[v] == NULL)
          continue;
        if (r->elat == r->elat)
          snprintf(lat, sizeof lat, "%.2g, %.2g", r->elat, r->elatmax);
        fprintf(md, "| simulation: %s | %zu%s | %.0e | %zu | %.3g | %.2g | %.2g | %.2g | %s |\n",
                m->name[v], m->n, m->start == START_KICK ? ", fixed ends" : ", periodic", m->growth,
                r->steps, r->time, r->emed, r->emedi, r->emax, lat);
      }
    for (im = 0; im < NSIM_METHOD; im++)
      for (v = 0; v < 2; v++)
        if (sim_methods[im].name[v] != NULL && res[im][v].failed > 0)
          fprintf(md, "\n%s (n = %zu, growth %.0e): %zu of %d fits failed (counted as error 1).\n",
                  sim_methods[im].name[v], sim_methods[im].n, sim_methods[im].growth,
                  res[im][v].failed, ns);
    {
      /* Cost relative to the analysis, measured in this run. */
      double lo = 1e300, hi = 0;
      for (im = 0; im < NSIM_METHOD; im++) {
        lo = fmin(lo, res[im][0].time);
        hi = fmax(hi, res[im][0].time);
      }
      fprintf(md,
              "\nOn these scenes a simulated answer costs %.3g to %.3g times "
              "sphstab_max_growth (%.3g s).",
              lo / t_mg, hi / t_mg, t_mg);
    }
    {
      /* The most accurate row on interior modes, and what it costs. */
      size_t best = 0;
      int bv = 0;
      for (im = 0; im < NSIM_METHOD; im++)
        for (v = 0; v < 2; v++)
          if (sim_methods[im].name[v] != NULL && res[im][v].emedi < res[best][bv].emedi) {
            best = im;
            bv = v;
          }
      fprintf(md,
              "  The smallest median error over the interior modes, %.2g, is that of %s "
              "(n = %zu, growth %.0e), at %.3g s per answer, %.3g times the time of "
              "sphstab_max_growth.\n",
              res[best][bv].emedi, sim_methods[best].name[bv], sim_methods[best].n,
              sim_methods[best].growth, res[best][bv].time, res[best][bv].time / t_mg);
    }
  }
  if (tsv) {
    fprintf(tsv, "# line\tn\tgrowth\ttime_per_answer_s\tmedian_rel_err\tmedian_rel_err_interior\t"
                 "max_rel_err\tmedian_rel_err_vs_lattice_mode\tmax_rel_err_vs_lattice_mode\n");
    for (il = 0; il < sizeof sim_lines / sizeof sim_lines[0]; il++) {
      const sim_line *l = &sim_lines[il];
      for (im = 0; im < NSIM_METHOD; im++)
        for (v = 0; v < 2; v++) {
          const sim_method *m = &sim_methods[im];
          const sim_result *r = &res[im][v];
          if (m->id[v] == NULL || strcmp(m->id[v], l->id) != 0)
            continue;
          if ((l->n == 0 && m->growth != l->growth) || (l->growth == 0 && m->n != l->n))
            continue;
          fprintf(tsv, "%s-%s\t%zu\t%g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n", l->id,
                  l->n == 0 ? "n" : "growth", m->n, m->growth, r->time, r->emed, r->emedi, r->emax,
                  r->elat, r->elatmax);
        }
      fprintf(tsv, "\n");
    }
  }
  for (im = 0; im < NSIM_METHOD; im++)
    for (i = 0; i < ns; i++)
      if (status[im][i] != SPHSTAB_OK && md)
        fprintf(md, "\n%s n = %zu, scene %d: %s\n", sim_methods[im].name[0], sim_methods[im].n, i,
                sphstab_strerror(status[im][i]));
  return 0;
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
  int interior[NSCENE_MAX], ninterior = 0, cubic[NSCENE_MAX];
  FILE *tsv = NULL, *sim_tsv = NULL, *sim_md = NULL;
  size_t k, e, fd, im;
  int ns = 0, i;
  int st = bench_args(argc, argv, 3,
                      "[TSV [SIM_TSV [SIM_MD]]]\nRun time against error of the fastest growth rate, "
                      "analysis and simulation;\nthe analysis table as markdown on standard output, "
                      "the figure's data into TSV\nand SIM_TSV, the simulation table into SIM_MD "
                      "(each skipped when not given).\nRun by make bench (bench/report.sh).\n");
  if (st >= 0)
    return st;
  if ((argc > 1 && (tsv = bench_open(argv[1])) == NULL) ||
      (argc > 2 && (sim_tsv = bench_open(argv[2])) == NULL) ||
      (argc > 3 && (sim_md = bench_open(argv[3])) == NULL))
    return 1;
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
        cubic[ns] = strcmp(sphstab_kernel_name(p.kernel), "cubic") == 0;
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
  {
    /* The simulation rows on the cubic scenes. */
    sphstab_scene *ss[NSIM_MAX];
    sphstab_params sp[NSIM_MAX];
    double sref[NSIM_MAX];
    int sint[NSIM_MAX], nsim = 0;
    for (i = 0; i < ns && nsim < NSIM_MAX; i++)
      if (cubic[i]) {
        ss[nsim] = scenes[i];
        sp[nsim] = params[i];
        sref[nsim] = ref[i];
        sint[nsim++] = interior[i];
      }
    if (nsim == 0 || sim_rows(ss, sp, sref, sint, nsim, sim_tsv, sim_md) != 0)
      return 1;
  }
  if (sim_tsv)
    fclose(sim_tsv);
  if (sim_md)
    fclose(sim_md);
  for (i = 0; i < ns; i++)
    sphstab_scene_free(scenes[i]);
  return 0;
}
