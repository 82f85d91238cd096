/* test_sim.c: the integrator against the analysis: one-step Jacobians, measured growth, the paper's kicked-particle test. */
#include <stdlib.h>

#include "check.h"
#include "scenes.h"
#include "sphstab.h"

static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                     SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
static const sphstab_density densities[] = {SPHSTAB_DENSITY_NEIGHBOUR, SPHSTAB_DENSITY_SUMMATION,
                                            SPHSTAB_DENSITY_CONTINUITY};

/* A scene with high-entropy numbers at volume strain eta = 1 - rho0/rho
 * (negative: tension) of the estimator's own uniform density. */
static sphstab_params params(const sphstab_kernel *k, double h_over_dx, double strain, double alpha,
                             sphstab_form f, sphstab_density d)
{
  sphstab_params p;
  sphstab_scene *s;
  int st;
  sphstab_params_init(&p);
  p.kernel = k;
  p.dx = 0.731;
  p.h = h_over_dx * p.dx;
  p.mass = 1.37;
  p.bulk_modulus = 2.385;
  p.alpha = alpha;
  p.epsilon = alpha > 0 ? 0.01 : 0.0;
  p.form = f;
  p.density = d;
  p.rho0 = p.mass / p.dx;
  /* dt: 0.3 of the sound-crossing time of dx. */
  p.dt = 0.3 * p.dx / sqrt(p.bulk_modulus / p.rho0);
  s = sphstab_scene_alloc(&p, &st);
  p.rho0 = sphstab_scene_density(s) * (1.0 - strain);
  sphstab_scene_free(s);
  return p;
}

/* Components of the state on lattice mode k: dv, dx (cos projections) and,
 * for continuity, w = -i drho (minus the sin projection of rho; at k = n/2,
 * where sin vanishes, the cos projection, see the perturbation below). */
static void project(const sphstab_sim *sim, size_t k, int n3, double u[3])
{
  double c, s;
  sphstab_sim_mode_amplitude(sim, k, SPHSTAB_FIELD_VELOCITY, &c, &s);
  u[0] = c;
  sphstab_sim_mode_amplitude(sim, k, SPHSTAB_FIELD_POSITION, &c, &s);
  u[1] = c;
  if (n3) {
    sphstab_sim_mode_amplitude(sim, k, SPHSTAB_FIELD_DENSITY, &c, &s);
    u[2] = 2 * k == sphstab_sim_size(sim) ? c : -s;
  }
}

/* The one-step Jacobian of the integrator on mode k by central
 * differences of size eps (in units of dx). */
static void jacobian(sphstab_sim *sim, const sphstab_params *p, double rho, size_t m, size_t k,
                     double eps, double *J)
{
  size_t n = sphstab_sim_size(sim), col, i;
  int n3 = m == 3;
  if (m > 3)
    return; /* sphstab_amplification never gives more */
  eps *= p->dx;
  for (col = 0; col < m; col++) {
    double up[3] = {0, 0, 0}, um[3] = {0, 0, 0}, scale = col == 2 ? rho / p->dx : 1.0;
    int sg;
    for (sg = 0; sg < 2; sg++) {
      double a = sg ? -eps : eps;
      sphstab_sim_set_state(sim, NULL, NULL);
      if (col == 0)
        sphstab_sim_add_mode(sim, k, a, 0.0, SPHSTAB_FIELD_VELOCITY);
      else if (col == 1)
        sphstab_sim_add_mode(sim, k, a, 0.0, SPHSTAB_FIELD_POSITION);
      else /* drho = i w: a real -sin mode (cos at pi) of comparable size */
        sphstab_sim_add_mode(sim, k, a * scale, 2 * k == n ? 0 : M_PI / 2, SPHSTAB_FIELD_DENSITY);
      sphstab_sim_step(sim, 1);
      project(sim, k, n3, sg ? um : up);
    }
    for (i = 0; i < m; i++)
      J[i * m + col] = (up[i] - um[i]) / (2 * eps * scale);
  }
}

/* Maximum |J - A| over entries divided by the infinity norm of A.  J is the
 * Richardson combination 2 J(eps) - J(2 eps) with eps = 5e-8 dx: where a
 * neighbour sits exactly on a kink of the third derivative (the cubic's
 * q = 1 at h = dx) or on the support edge, the central difference has an
 * O(eps) error (the quadratic term of the response changes with the sign of
 * the perturbation), which the combination removes; what is left is
 * round-off, about 1e-16 / eps of the background terms, a few 1e-9. */
static double jacobian_error(const sphstab_params *p, size_t n, size_t k)
{
  sphstab_sim *sim = sim_or_exit(p, n, SPHSTAB_PERIODIC);
  sphstab_scene *s = sphstab_scene_alloc(p, NULL);
  double A[9], J1[9] = {0}, J2[9] = {0}, err = 0, norm = 0, th;
  size_t m = 0, i, j;
  th = 2 * k == n ? M_PI : 2 * M_PI * (double)k / (double)n;
  if (sphstab_amplification(s, th, A, &m) != SPHSTAB_OK || m > 3) {
    sphstab_sim_free(sim);
    sphstab_scene_free(s);
    return HUGE_VAL; /* fails the check */
  }
  jacobian(sim, p, sphstab_scene_density(s), m, k, 5e-8, J1);
  jacobian(sim, p, sphstab_scene_density(s), m, k, 1e-7, J2);
  for (i = 0; i < m; i++) {
    double row = 0;
    for (j = 0; j < m; j++) {
      row += fabs(A[i * m + j]);
      err = fmax(err, fabs(2 * J1[i * m + j] - J2[i * m + j] - A[i * m + j]));
    }
    norm = fmax(norm, row);
  }
  sphstab_sim_free(sim);
  sphstab_scene_free(s);
  return err / norm;
}

/* The one-step Jacobian of the integrator equals the analysis' matrix to
 * 1e-8 of its norm, for every kernel, form, estimator, h/dx, stress sign,
 * viscosity and several modes including theta = pi (jacobian_error gives
 * the differencing and its error).  1e-8 still catches any wrong term: a
 * wrong factor in any term of s or r is an O(1e-3) or larger relative
 * error.
 * Excluded: the truncated Gaussian at h/dx = 1, whose shell j = 3 sits
 * exactly on the truncation, where W and W' jump: the pair's response is a
 * step, not linear, and the next test shows it. */
static void test_jacobian(void)
{
  const double etas[] = {1.0, 1.3, 1.7, 2.7}, strains[] = {-0.05, 0.05}, alphas[] = {0.0, 0.5};
  const size_t n = 48, modes[] = {5, 13, 24};
  size_t ik, ie, is, ia, f, d, im;
  double worst = 0;
  test_begin("one-step Jacobian of the integrator = amplification matrix (1e-8 of the norm)");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (ie = 0; ie < 4; ie++)
      for (is = 0; is < 2; is++)
        for (ia = 0; ia < 2; ia++)
          for (f = 0; f < 4; f++)
            for (d = 0; d < 3; d++) {
              const sphstab_kernel *k = sphstab_kernel_get(ik);
              sphstab_params p = params(k, etas[ie], strains[is], alphas[ia], forms[f], densities[d]);
              if (strcmp(sphstab_kernel_name(k), "gaussian") == 0 && etas[ie] == 1.0)
                continue;
              for (im = 0; im < 3; im++) {
                double e = jacobian_error(&p, n, modes[im]);
                worst = fmax(worst, e);
                check_abs(e, 0, 1e-8, "%s h/dx %g strain %g alpha %g form %zu density %zu k %zu",
                          sphstab_kernel_name(k), etas[ie], strains[is], alphas[ia], f, d, modes[im]);
              }
            }
  check_true(worst > 0, "the comparison is not vacuous");
  test_end();
}

/* The excluded case: at h/dx = 1 the Gaussian's third shell sits on the
 * truncation; its finite-difference "Jacobian" grows as eps shrinks (a
 * jump of W' by 6 e^-9 C/h^2 divided by eps), i.e. there is no linear
 * response to compare with. */
static void test_gaussian_edge(void)
{
  sphstab_params p = params(sphstab_kernel_find("gaussian"), 1.0, -0.05, 0.0, SPHSTAB_FORM_PAPER,
                            SPHSTAB_DENSITY_NEIGHBOUR);
  sphstab_sim *sim = sim_or_exit(&p, 48, SPHSTAB_PERIODIC);
  double u1[3], u2[3];
  test_begin("Gaussian at h/dx = 1: no linear response at the truncation (why it is excluded)");
  sphstab_sim_add_mode(sim, 13, 1e-6 * p.dx, 0, SPHSTAB_FIELD_POSITION);
  sphstab_sim_step(sim, 1);
  project(sim, 13, 0, u1);
  sphstab_sim_set_state(sim, NULL, NULL);
  sphstab_sim_add_mode(sim, 13, 1e-8 * p.dx, 0, SPHSTAB_FIELD_POSITION);
  sphstab_sim_step(sim, 1);
  project(sim, 13, 0, u2);
  /* Linear response: u2 = u1 / 100.  Observed: the velocity response does
   * not scale with the amplitude. */
  check_true(fabs(u2[0] * 100 / u1[0] - 1) > 0.1, "velocity response not linear (ratio %g)",
             u2[0] * 100 / u1[0]);
  sphstab_sim_free(sim);
  test_end();
}

/* Unstable scenes: start on the analysis' growing eigenvector with a
 * position amplitude of 1e-10 dx on a periodic chain, run until the mode
 * has grown by 1e4 (amplitude 1e-6 dx, where nonlinear corrections to the
 * rate are below 1e-9, measured), fit ln|a| and compare with
 * ln|lambda_max|/dt at the mode's theta.  Tolerance 1e-6: the measured
 * error comes from round-off in the force sums (the perturbation is 1e-10
 * of the background terms, so each step's force has relative noise ~1e-6;
 * the fit over the whole run averages it). */
static void test_growth_unstable(void)
{
  static const struct {
    const char *kernel;
    double eta, strain, alpha;
    sphstab_form form;
    sphstab_density density;
    size_t n;
  } v[] = {
      {"cubic", 1.0, -0.01, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 2048},
      {"cubic", 1.0, -0.03, 0.4, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 2048},
      {"cubic", 1.3, -0.05, 0.0, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 2048},
      {"quartic", 2.7, 0.05, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 512},
      {"quartic", 2.7, -0.03, 0.0, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 512},
      {"wendland-c4", 1.3, -0.05, 0.2, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_CONTINUITY, 1024},
      {"quadratic", 1.7, -0.02, 0.0, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_DENSITY_NEIGHBOUR, 1024},
      /* Continuity density at an interior mode (found by make bench): with
       * rho stored whole, its increments of ~1e-13 were rounded to rho's
       * last bit every step and the measured rate was off by 3.5e-4; the
       * state is now drho = rho - rho_bar. */
      {"cubic", 2.21, -0.02, 0.3, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_DENSITY_CONTINUITY, 256},
  };
  size_t i;
  test_begin("measured growth of unstable scenes = ln|lambda_max|/dt to 1e-6 (1e-10 start)");
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    sphstab_params p = params(sphstab_kernel_find(v[i].kernel), v[i].eta, v[i].strain, v[i].alpha,
                              v[i].form, v[i].density);
    sphstab_scene *s = sphstab_scene_alloc(&p, NULL);
    sphstab_sim *sim = sim_or_exit(&p, v[i].n, SPHSTAB_PERIODIC);
    double th, rate, thk, want, *a;
    size_t k, nsteps, done;
    sphstab_growth_fit fit;
    sphstab_max_growth(s, &th, &rate);
    k = (size_t)floor(th / (2 * M_PI) * (double)v[i].n + 0.5);
    thk = 2 * k == v[i].n ? M_PI : 2 * M_PI * (double)k / (double)v[i].n;
    sphstab_growth_rate(s, thk, &want);
    nsteps = (size_t)(log(1e4) / (want * p.dt)) + 1;
    a = (double *)malloc((nsteps + 1) * sizeof *a);
    check_int(sphstab_sim_set_eigenmode(sim, s, k, 1e-10 * p.dx), SPHSTAB_OK, "eigenmode");
    check_int(sphstab_sim_record(sim, nsteps, SPHSTAB_RECORD_MODE_POSITION, k, a, &done),
              SPHSTAB_OK, "record");
    check_int(sphstab_fit_growth(a, nsteps + 1, p.dt, &fit), SPHSTAB_OK, "fit");
    check_rel(fit.rate, want, 1e-6, "%s h/dx %g strain %g: rate at k = %zu (theta %.4f), %zu steps",
              v[i].kernel, v[i].eta, v[i].strain, k, thk, nsteps);
    check_true(fit.first == 0 && fit.last == nsteps, "the window is the whole run");
    check_rel(a[nsteps] / a[0], exp(want * p.dt * (double)nsteps), 1e-4, "grew as predicted");
    free(a);
    sphstab_sim_free(sim);
    sphstab_scene_free(s);
  }
  test_end();
}

/* Stable scenes: a position perturbation of 1e-10 dx excites both roots;
 * the recurrence fit a_{n+1} = 2B a_n - C a_{n-1} recovers the
 * characteristic polynomial, whose roots must have |lambda| <= 1 + 1e-9,
 * and (2B, C) must match the analysis to 1e-7.  The fit uses the steps
 * while the amplitude is above 1e-3 of its start: below that a damped mode
 * sinks towards the round-off floor of the force sums (about 1e-6 of a
 * 1e-10 perturbation, see the growth test), which would dominate the fit.
 * Neutral scenes (no viscosity, |lambda| = 1 exactly) are followed for 8000
 * steps, over which that noise averages to |lambda| - 1 of a few 1e-10
 * (printed); over 400 steps it was 1.2e-9. */
static void test_growth_stable(void)
{
  static const struct {
    const char *kernel;
    double eta, strain, alpha;
    sphstab_form form;
    sphstab_density density;
    size_t k;
  } v[] = {
      {"cubic", 1.0, 0.02, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 100},
      {"cubic", 1.0, 0.05, 0.05, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 128},
      {"quartic", 2.7, -0.03, 0.05, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 90},
      {"wendland-c2", 1.3, 0.04, 0.02, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 77},
      {"quintic", 1.3, 0.03, 0.0, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_DENSITY_CONTINUITY, 60},
  };
  const size_t n = 256, nsteps = 8000;
  size_t i, j;
  double xi[256];
  test_begin("stable scenes: |lambda| <= 1 + 1e-9 from the recurrence fit, which matches (2B, C)");
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    sphstab_params p = params(sphstab_kernel_find(v[i].kernel), v[i].eta, v[i].strain, v[i].alpha,
                              v[i].form, v[i].density);
    sphstab_scene *s = sphstab_scene_alloc(&p, NULL);
    sphstab_sim *sim = sim_or_exit(&p, n, SPHSTAB_PERIODIC);
    double a[8001], twoB, C, r, sv, th = 2 * M_PI * (double)v[i].k / (double)n, disc, lmax;
    sphstab_verdict verdict;
    double dtmax;
    size_t done, last;
    sphstab_stability(s, &verdict, &dtmax);
    check_true(verdict == SPHSTAB_STABLE && p.dt < dtmax, "%s is stable at its dt", v[i].kernel);
    /* Through set_state, so that a continuity density starts consistent
     * (by summation) and the neutral root lambda = 1 is not excited. */
    for (j = 0; j < n; j++)
      xi[j] = 1e-10 * p.dx * cos(th * (double)j);
    sphstab_sim_set_state(sim, xi, NULL);
    sphstab_sim_record(sim, nsteps, SPHSTAB_RECORD_MODE_POSITION, v[i].k, a, &done);
    for (last = 2; last < nsteps && fmax(fabs(a[last]), fabs(a[last - 1])) > 1e-3 * fabs(a[0]); last++)
      ;
    check_true(last >= 40, "%s: %zu steps above 1e-3 of the start", v[i].kernel, last);
    check_int(sphstab_fit_recurrence(a, 0, last, &twoB, &C), SPHSTAB_OK, "recurrence fit");
    sphstab_rs(s, th, &r, &sv);
    check_abs(twoB, 2 + sv * p.dt * p.dt - r * p.dt, 1e-7, "2B of %s", v[i].kernel);
    check_abs(C, 1 - r * p.dt, 1e-7, "C of %s", v[i].kernel);
    disc = twoB * twoB / 4 - C;
    lmax = disc < 0 ? sqrt(C) : fabs(twoB) / 2 + sqrt(disc);
    check_true(lmax <= 1 + 1e-9, "%s: measured |lambda| = %.12g", v[i].kernel, lmax);
    printf("  %s: measured |lambda| - 1 = %.3g over %zu steps\n", v[i].kernel, lmax - 1, last);
    sphstab_sim_free(sim);
    sphstab_scene_free(s);
  }
  test_end();
}

/* Minimum over maximum gap between neighbouring particles: 1 for a uniform
 * chain, small once particles clump. */
static double gap_ratio(const sphstab_sim *sim, const sphstab_params *p)
{
  size_t n = sphstab_sim_size(sim), i;
  double *xi = (double *)malloc(n * sizeof *xi), lo = HUGE_VAL, hi = 0;
  sphstab_sim_get_state(sim, xi, NULL);
  for (i = 0; i + 1 < n; i++) {
    double g = p->dx + xi[i + 1] - xi[i];
    lo = fmin(lo, g);
    hi = fmax(hi, g);
  }
  free(xi);
  return lo / hi;
}

/* The paper's test (Fig. 1.3): fixed ends, the paper's scheme, cubic,
 * h = dx, no viscosity, a velocity kick of 1e-10 c on the middle particle.
 * In tension the kicked particle's velocity grows by orders of magnitude at
 * a rate within 5% of the analysis' fastest growth (a kick excites all
 * modes, so the measured rate approaches the maximum from below, by about
 * 1/(2t) as the band of modes near the maximum narrows), then saturates as
 * the particles clump; in compression it does not grow. */
static void test_paper_kick(void)
{
  const double strains[] = {-0.005, -0.01, -0.02, 0.01, 0.02};
  const size_t n = 101;
  size_t i;
  test_begin("paper's test: kicked particle grows in tension (rate within 5%, then clumps), not in compression");
  for (i = 0; i < 5; i++) {
    sphstab_params p = params(NULL, 1.0, strains[i], 0.0, SPHSTAB_FORM_PAPER,
                              SPHSTAB_DENSITY_NEIGHBOUR);
    sphstab_scene *s = sphstab_scene_alloc(&p, NULL);
    sphstab_sim *sim = sim_or_exit(&p, n, SPHSTAB_FIXED_ENDS);
    double th, rate, c = sphstab_scene_sound_speed(s), kick = 1e-10 * c, *v, vmax = 0;
    size_t nsteps, done, j;
    int st;
    sphstab_max_growth(s, &th, &rate);
    /* Tension: long enough to grow by e^30 ~ 1e13 and saturate. */
    nsteps = strains[i] < 0 ? (size_t)(30.0 / (rate * p.dt)) : 4000;
    v = (double *)malloc((nsteps + 1) * sizeof *v);
    sphstab_sim_kick(sim, n / 2, kick);
    st = sphstab_sim_record(sim, nsteps, SPHSTAB_RECORD_VELOCITY, n / 2, v, &done);
    check_int(st, SPHSTAB_OK, "run completes (strain %g)", strains[i]);
    for (j = 0; j <= done; j++)
      vmax = fmax(vmax, fabs(v[j]));
    if (strains[i] < 0) {
      sphstab_growth_fit fit;
      double vend;
      check_int(sphstab_fit_growth(v, done + 1, p.dt, &fit), SPHSTAB_OK, "fit");
      check_rel(fit.rate, rate, 0.05, "tension %g: measured rate vs fastest growth", strains[i]);
      check_true(fit.rate <= rate * (1 + 1e-6), "approaches the maximum from below");
      /* Sharper: the kicked particle sums the modes near the fastest one,
       * v ~ e^(g t) / sqrt(t) (Laplace), whose log-slope over the window
       * [t0, t1] is g - ln(t1/t0) / (2 (t1 - t0)); to 1% of g. */
      {
        double t0 = (double)fit.first * p.dt, t1 = (double)fit.last * p.dt;
        check_rel(fit.rate, rate - log(t1 / t0) / (2 * (t1 - t0)), 0.01,
                  "tension %g: rate = g - 1/(2t) (Laplace) over the window", strains[i]);
      }
      check_true(vmax > 1e6 * kick, "grows by orders of magnitude (%.3g)", vmax / kick);
      /* Saturation: after the exponential window, no further exponential
       * growth: the velocity stays within a factor 10 of its value at the
       * window's end, whereas continued growth would multiply it by
       * e^(rate (t_end - t_window)). */
      vend = 0;
      for (j = fit.last; j <= done; j++)
        vend = fmax(vend, fabs(v[j]));
      check_true(fit.last < done, "the exponential phase ends before the run does");
      check_true(vend < 10 * fabs(v[fit.last]) + 0.05 * c, "saturates");
      check_true(exp(rate * p.dt * (double)(done - fit.last)) > 100, "the saturated phase is long");
      check_true(gap_ratio(sim, &p) < 0.7, "particles clump (min/max gap %.3g)", gap_ratio(sim, &p));
    } else {
      check_true(vmax <= 1.0000001 * kick, "compression %g: no growth (max |v| / kick = %.6g)",
                 strains[i], vmax / kick);
      check_true(gap_ratio(sim, &p) > 0.999999, "compression: no clumping");
    }
    free(v);
    sphstab_sim_free(sim);
    sphstab_scene_free(s);
  }
  test_end();
}

/* Monaghan's approach-only switch: the measured growth lies between the
 * alpha = 0 prediction and the always-on prediction (it damps only the
 * approaching half of the pairs). */
static void test_switched_viscosity(void)
{
  const double alphas[] = {0.5, 2.0};
  const size_t n = 512, k = 256;
  size_t i;
  test_begin("approach-only viscosity: growth between the alpha = 0 and always-on predictions");
  for (i = 0; i < 2; i++) {
    sphstab_params p = params(NULL, 1.0, -0.02, alphas[i], SPHSTAB_FORM_PAPER,
                              SPHSTAB_DENSITY_NEIGHBOUR), q;
    sphstab_scene *s = sphstab_scene_alloc(&p, NULL);
    sphstab_sim *sim = sim_or_exit(&p, n, SPHSTAB_PERIODIC);
    double on, off, *a;
    size_t nsteps, done;
    sphstab_growth_fit fit;
    sphstab_growth_rate(s, M_PI, &on);
    q = p;
    q.alpha = 0;
    q.epsilon = 0;
    sphstab_scene_set_params(s, &q);
    sphstab_growth_rate(s, M_PI, &off);
    nsteps = (size_t)(log(1e4) / (on * p.dt));
    a = (double *)malloc((nsteps + 1) * sizeof *a);
    sphstab_sim_set_viscosity(sim, SPHSTAB_VISC_APPROACH);
    sphstab_sim_add_mode(sim, k, 1e-10 * p.dx, 0, SPHSTAB_FIELD_POSITION);
    sphstab_sim_record(sim, nsteps, SPHSTAB_RECORD_MODE_POSITION, k, a, &done);
    check_int(sphstab_fit_growth(a, done + 1, p.dt, &fit), SPHSTAB_OK, "fit");
    check_true(on < off, "viscosity lowers the predicted rate (%g < %g)", on, off);
    check_true(fit.rate > on * (1 + 1e-3) && fit.rate < off * (1 - 1e-3),
               "alpha %g: always-on %.6g < switched %.6g < inviscid %.6g", alphas[i], on, fit.rate, off);
    free(a);
    sphstab_sim_free(sim);
    sphstab_scene_free(s);
  }
  test_end();
}

/* Deterministic pseudo-random numbers in [-1, 1) (LCG). */
static double noise(unsigned long *state)
{
  *state = *state * 6364136223846793005UL + 1442695040888963407UL;
  return (double)(*state >> 11) / 4503599627370496.0 - 1.0;
}

/* Symmetric form, periodic, no viscosity: sum of m v is conserved to
 * round-off over 1e4 steps.  Bound: each step adds a rounding error of
 * about n eps max|m dt a| to the total, in a random walk over the steps:
 * 1e-13 of m sum |v| covers 1e4 steps of that with a factor 10 of margin
 * (measured drift below 1e-14).  The paper's form, which is not pairwise
 * antisymmetric, drifts by far more: the check can fail. */
static void test_momentum(void)
{
  const size_t n = 200;
  double xi[200], v[200], scale, drift[2];
  unsigned long seed = 12345;
  size_t i, f;
  test_begin("momentum conserved to round-off over 1e4 steps (symmetric form, periodic)");
  for (i = 0; i < n; i++) {
    xi[i] = 0.05 * noise(&seed);
    v[i] = 0.01 * noise(&seed);
  }
  for (f = 0; f < 2; f++) {
    sphstab_params p = params(NULL, 1.3, 0.03, 0.0, f ? SPHSTAB_FORM_PAPER : SPHSTAB_FORM_SYMMETRIC,
                              SPHSTAB_DENSITY_SUMMATION);
    sphstab_sim *sim = sim_or_exit(&p, n, SPHSTAB_PERIODIC);
    double p0;
    sphstab_sim_set_state(sim, xi, v);
    p0 = sphstab_sim_momentum(sim);
    scale = 0;
    for (i = 0; i < n; i++)
      scale += p.mass * fabs(v[i]);
    check_int(sphstab_sim_step(sim, 10000), SPHSTAB_OK, "10^4 steps");
    drift[f] = fabs(sphstab_sim_momentum(sim) - p0) / scale;
    sphstab_sim_free(sim);
  }
  check_abs(drift[0], 0, 1e-13, "symmetric form: relative momentum drift");
  check_true(drift[1] > 1e3 * fmax(drift[0], 1e-16), "paper form drifts (%.3g vs %.3g)", drift[1], drift[0]);
  test_end();
}

/* Neighbour lists: large motions trigger rebuilds, and a step from the
 * incrementally maintained list equals a step from a freshly built one. */
static void test_rebuild(void)
{
  sphstab_params p = params(NULL, 1.0, -0.05, 0.0, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_NEIGHBOUR);
  const size_t n = 64;
  sphstab_sim *a = sim_or_exit(&p, n, SPHSTAB_PERIODIC), *b = sim_or_exit(&p, n, SPHSTAB_PERIODIC);
  double xa[64], va[64], xb[64], vb[64], err = 0;
  size_t i, r0;
  int st;
  test_begin("neighbour list: rebuilt on large motion, and as good as a fresh one");
  sphstab_sim_add_mode(a, 32, 1e-6 * p.dx, 0, SPHSTAB_FIELD_POSITION);
  r0 = sphstab_sim_rebuilds(a);
  /* Tension: the 2 dx mode grows until particles clump (move by ~dx). */
  st = sphstab_sim_step(a, 3000);
  check_int(st, SPHSTAB_OK, "clumping run stays finite");
  check_true(sphstab_sim_rebuilds(a) > r0 + 2, "rebuilt %zu times", sphstab_sim_rebuilds(a) - r0);
  sphstab_sim_get_state(a, xa, va);
  for (i = 0; i < n; i++)
    err = fmax(err, fabs(xa[i]));
  check_true(err > 0.2 * p.dx, "particles moved by %.3g dx", err / p.dx);
  sphstab_sim_set_state(b, xa, va);
  sphstab_sim_step(a, 1);
  sphstab_sim_step(b, 1);
  sphstab_sim_get_state(a, xa, va);
  sphstab_sim_get_state(b, xb, vb);
  err = 0;
  for (i = 0; i < n; i++)
    err = fmax(err, fabs(va[i] - vb[i]) / (fabs(vb[i]) + 1e-3 * sphstab_sim_momentum(b) + 1e-12));
  check_abs(err, 0, 1e-12, "incremental vs fresh list: same step (pair order differs: 1e-12)");
  sphstab_sim_free(a);
  sphstab_sim_free(b);
  test_end();
}

/* Summation density from the neighbour list against a brute-force sum over
 * all pairs and periodic images, after large random displacements and
 * after a violent run (rebuilds); and the neighbour-volume density against
 * 2m / (x_{l+1} - x_{l-1}) of the sorted positions (tolerances: the
 * brute force's own rounding, see below). */
static void test_density_bruteforce(void)
{
  const size_t n = 64;
  double xi[64], v[64], rho[64], x[64], L, xmax, tol;
  unsigned long seed = 987;
  size_t i, j, round;
  int w;
  test_begin("densities from the neighbour list = brute-force sums over all pairs and images");
  for (round = 0; round < 2; round++) {
    sphstab_params p = params(sphstab_kernel_find("quartic"), 1.7, -0.04, 0.0, SPHSTAB_FORM_SYMMETRIC,
                              round ? SPHSTAB_DENSITY_NEIGHBOUR : SPHSTAB_DENSITY_SUMMATION);
    sphstab_sim *sim = sim_or_exit(&p, n, SPHSTAB_PERIODIC);
    int step;
    L = (double)n * p.dx;
    for (i = 0; i < n; i++) {
      xi[i] = 0.45 * p.dx * noise(&seed);
      v[i] = 0.05 * noise(&seed);
    }
    sphstab_sim_set_state(sim, xi, v);
    for (step = 0; step < 3; step++) {
      if (step > 0)
        sphstab_sim_step(sim, 200);
      check_int(sphstab_sim_get_density(sim, rho), SPHSTAB_OK, "get_density");
      sphstab_sim_get_state(sim, xi, NULL);
      /* Positions wrapped onto [0, L) (a violent run may carry particles
       * several L away), so that images -1, 0, 1 cover every pair.  The
       * brute force works with absolute positions of size up to xmax and
       * so carries errors of about eps xmax in every distance, which sets
       * its tolerance below; the library's lattice-plus-displacement sums
       * do not. */
      xmax = 0;
      for (i = 0; i < n; i++) {
        double xa = (double)i * p.dx + xi[i];
        xmax = fmax(xmax, fabs(xa));
        x[i] = fmod(xa, L);
        if (x[i] < 0)
          x[i] += L;
      }
      for (i = 0; i < n; i++) {
        double want = 0;
        tol = 16 * DBL_EPSILON * (1 + 4 * xmax / p.h); /* |W'/W| < 4/h away from the edge */
        if (!round) {
          for (j = 0; j < n; j++)
            for (w = -1; w <= 1; w++) {
              double wv;
              sphstab_kernel_eval(p.kernel, 1, fabs(x[i] - x[j] - w * L), p.h, &wv, NULL, NULL);
              want += p.mass * wv;
            }
        } else {
          /* Nearest particles above and below on the ring. */
          double up = HUGE_VAL, down = HUGE_VAL;
          for (j = 0; j < n; j++)
            for (w = -1; w <= 1; w++) {
              double d = x[j] + w * L - x[i];
              if (j == i && w == 0)
                continue;
              if (d > 0)
                up = fmin(up, d);
              else
                down = fmin(down, -d);
            }
          want = 2 * p.mass / (up + down);
          tol = 16 * DBL_EPSILON * (1 + xmax / (up + down));
        }
        check_rel(rho[i], want, tol, "%s density of particle %zu after %d x 200 steps",
                  round ? "neighbour" : "summation", i, step);
      }
    }
    check_true(sphstab_sim_rebuilds(sim) > 1, "the runs rebuilt the list (%zu)", sphstab_sim_rebuilds(sim));
    sphstab_sim_free(sim);
  }
  test_end();
}

/* A pile-up: half the chain squeezed into a tenth of its spacing needs more
 * pairs than the list's initial room, which must grow (with the per-pair
 * gradients of continuity density); the initial summation density of
 * continuity must still equal the brute-force sum (16 eps: one-signed). */
static void test_pileup(void)
{
  sphstab_params p = params(sphstab_kernel_find("cubic"), 1.5, 0.02, 0.1, SPHSTAB_FORM_SYMMETRIC,
                            SPHSTAB_DENSITY_CONTINUITY);
  const size_t n = 64;
  sphstab_sim *sim = sim_or_exit(&p, n, SPHSTAB_PERIODIC);
  double xi[64], rho[64];
  size_t i, j;
  int w, st;
  test_begin("pile-up: the pair list grows, and the densities stay exact");
  for (i = 0; i < n; i++)
    xi[i] = i < 32 ? -0.9 * (double)i * p.dx : 0.0;
  check_int(sphstab_sim_set_state(sim, xi, NULL), SPHSTAB_OK, "set_state");
  sphstab_sim_get_density(sim, rho);
  for (i = 0; i < n; i++) {
    double want = 0, xi_i = (double)i * p.dx + xi[i];
    for (j = 0; j < n; j++)
      for (w = -1; w <= 1; w++) {
        double wv;
        sphstab_kernel_eval(p.kernel, 1, fabs(xi_i - ((double)j * p.dx + xi[j]) - w * (double)n * p.dx),
                            p.h, &wv, NULL, NULL);
        want += p.mass * wv;
      }
    check_rel(rho[i], want, 16 * DBL_EPSILON * (1 + 4 * (double)n), "summation start of particle %zu", i);
  }
  st = sphstab_sim_step(sim, 20);
  check_true(st == SPHSTAB_OK || st == SPHSTAB_EBLOWUP, "steps run (%s)", sphstab_strerror(st));
  sphstab_sim_free(sim);
  test_end();
}

/* A perturbation of 1e-10 dx on a chain of 4096 particles is kept exactly:
 * displacements, not positions, are the state. */
static void test_precision(void)
{
  sphstab_params p = params(NULL, 1.0, 0.01, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR);
  sphstab_sim *sim = sim_or_exit(&p, 4096, SPHSTAB_PERIODIC);
  double c, s;
  test_begin("1e-10 dx perturbation on 4096 particles survives without round-off loss");
  sphstab_sim_add_mode(sim, 1000, 1e-10 * p.dx, 0, SPHSTAB_FIELD_POSITION);
  sphstab_sim_mode_amplitude(sim, 1000, SPHSTAB_FIELD_POSITION, &c, &s);
  check_rel(c, 1e-10 * p.dx, 1e-13, "projection of the mode");
  check_abs(s, 0, 1e-13 * 1e-10 * p.dx, "no sin part");
  sphstab_sim_free(sim);
  test_end();
}

static void test_bad_input(void)
{
  sphstab_params p = params(NULL, 1.0, -0.01, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR);
  sphstab_sim *sim;
  double xi[64], v[64], before[64], after[64];
  int st;
  size_t i;
  test_begin("integrator bad input: chains too small, NULL, non-finite state, blow-up");
  /* Cubic h = dx: support 2 dx; periodic needs n dx > 2 (2 + 1/4) dx + dx. */
  check_true(sphstab_sim_alloc(&p, 5, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_EDOM,
             "periodic chain of 5: a particle would meet its own image");
  sim = sphstab_sim_alloc(&p, 6, SPHSTAB_PERIODIC, &st);
  check_true(sim != NULL, "periodic chain of 6 is enough");
  sphstab_sim_free(sim);
  check_true(sphstab_sim_alloc(&p, 6, SPHSTAB_FIXED_ENDS, &st) == NULL && st == SPHSTAB_EDOM,
             "fixed ends: 6 particles are all held");
  sim = sphstab_sim_alloc(&p, 7, SPHSTAB_FIXED_ENDS, &st);
  check_true(sim != NULL, "fixed ends: 7 leave one free");
  sphstab_sim_free(sim);
  check_true(sphstab_sim_alloc(NULL, 64, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_EINVAL, "NULL");
  check_true(sphstab_sim_alloc(&p, 64, (sphstab_boundary)7, &st) == NULL && st == SPHSTAB_EINVAL,
             "bad boundary");
  p.dim = 2;
  check_true(sphstab_sim_alloc(&p, 64, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_ENOTSUP, "2D");
  p.dim = 1;
  p.h = -1;
  check_true(sphstab_sim_alloc(&p, 64, SPHSTAB_PERIODIC, &st) == NULL && st == SPHSTAB_EDOM, "h < 0");
  p = params(NULL, 1.0, -0.01, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR);
  sim = sim_or_exit(&p, 64, SPHSTAB_PERIODIC);
  for (i = 0; i < 64; i++)
    xi[i] = v[i] = 0;
  xi[7] = (double)NAN;
  check_int(sphstab_sim_set_state(sim, xi, NULL), SPHSTAB_EDOM, "NaN displacement");
  xi[7] = 0;
  v[3] = (double)INFINITY;
  check_int(sphstab_sim_set_state(sim, xi, v), SPHSTAB_EDOM, "infinite velocity");
  check_int(sphstab_sim_set_state(NULL, xi, v), SPHSTAB_EINVAL, "NULL sim");
  check_int(sphstab_sim_get_state(NULL, xi, v), SPHSTAB_EINVAL, "get NULL sim");
  check_int(sphstab_sim_step(NULL, 1), SPHSTAB_EINVAL, "step NULL");
  check_int(sphstab_sim_kick(sim, 64, 1.0), SPHSTAB_EDOM, "kick out of range");
  check_int(sphstab_sim_kick(sim, 3, (double)NAN), SPHSTAB_EDOM, "kick NaN");
  check_int(sphstab_sim_add_mode(sim, 33, 1.0, 0, SPHSTAB_FIELD_POSITION), SPHSTAB_EDOM, "mode > n/2");
  check_int(sphstab_sim_add_mode(sim, 3, 1.0, 0, SPHSTAB_FIELD_DENSITY), SPHSTAB_ENOTSUP,
            "density mode without continuity");
  check_int(sphstab_sim_set_density(sim, xi), SPHSTAB_ENOTSUP, "set_density without continuity");
  check_int(sphstab_sim_set_viscosity(sim, (sphstab_viscosity)5), SPHSTAB_EINVAL, "bad viscosity");
  check_int(sphstab_sim_record(sim, 3, SPHSTAB_RECORD_VELOCITY, 64, v, NULL), SPHSTAB_EDOM,
            "record index out of range");
  check_int(sphstab_sim_record(sim, 3, SPHSTAB_RECORD_VELOCITY, 1, NULL, NULL), SPHSTAB_EINVAL,
            "record NULL out");
  check_true(isnan(sphstab_sim_time(NULL)) && sphstab_sim_size(NULL) == 0, "queries on NULL");
  check_int(sphstab_fit_growth(NULL, 10, 0.1, NULL), SPHSTAB_EINVAL, "fit NULL");
  check_int(sphstab_fit_recurrence(v, 0, 2, &xi[0], &xi[1]), SPHSTAB_EDOM, "recurrence window too short");
  {
    double flat[20];
    sphstab_growth_fit fit;
    for (i = 0; i < 20; i++)
      flat[i] = 0;
    check_int(sphstab_fit_growth(flat, 20, 0.1, &fit), SPHSTAB_EDOM, "fit of zeros");
    check_int(sphstab_fit_growth(flat, 20, -0.1, &fit), SPHSTAB_EDOM, "fit with dt < 0");
    for (i = 0; i < 20; i++)
      flat[i] = pow(1.1, (double)i);
    check_int(sphstab_fit_recurrence(flat, 0, 19, &xi[0], &xi[1]), SPHSTAB_EDOM,
              "single exponential: the recurrence is not identifiable");
  }
  sphstab_sim_set_state(sim, NULL, NULL);
  sphstab_sim_kick(sim, 10, 1.0);
  sphstab_sim_free(sim);
  /* Blow-up: a huge time step sends a kicked particle to infinity. */
  p.dt = 1e200;
  sim = sim_or_exit(&p, 64, SPHSTAB_PERIODIC);
  sphstab_sim_kick(sim, 10, 1e200);
  sphstab_sim_get_state(sim, before, NULL);
  st = sphstab_sim_step(sim, 5);
  sphstab_sim_get_state(sim, after, NULL);
  check_int(st, SPHSTAB_EBLOWUP, "blow-up reported");
  check_true(sphstab_sim_steps(sim) < 5, "stopped early (%zu steps)", sphstab_sim_steps(sim));
  for (i = 0; i < 64; i++)
    check_true(isfinite(after[i]), "last finite state kept");
  sphstab_sim_free(sim);
  sphstab_sim_free(NULL);
  test_end();
}

int main(void)
{
  test_jacobian();
  test_gaussian_edge();
  test_growth_unstable();
  test_growth_stable();
  test_paper_kick();
  test_switched_viscosity();
  test_momentum();
  test_rebuild();
  test_density_bruteforce();
  test_pileup();
  test_precision();
  test_bad_input();
  return check_summary();
}
