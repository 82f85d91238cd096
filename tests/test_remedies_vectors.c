/* test_remedies_vectors.c: published numbers of the remedies (the PySPH rings working range, the kernel-design table, dt_max, c_eff, XSPH) reproduced, and sphstab_stable_intervals against a dense scan. */
#include <stdlib.h>

#include "check.h"
#include "analysis/shells.h" /* white-box: the XSPH factor chi of a mode */
#include "oracle_remedies.h"

/*
 * The vectors are those of the notes behind the remedies (the same
 * numbers are quoted in docs/guide.md and docs/theory.md).  Their
 * reference defined the strain as eta = 1 - rho0 dx / m and started
 * continuity density at m / dx; in this project the uniform density of
 * continuity is the summation density.  So:
 *   - numbers that depend only on the kernel (the 2 dx mode: the rings
 *     limit, the kernel-design table) are reproduced exactly, and the
 *     rings limit is also derived here from the long-double oracle;
 *   - with summation density, eta = 1 - rho0 dx / m is set as they set it
 *     and the numbers agree to their last digit;
 *   - with continuity density (T = -K eta at the project's density), the
 *     numbers agree to 1% (dt_max c / dx scales with rho, which differs
 *     by 0.4% at h = 1.5 dx, and T and c by O(eta) more), and scans in
 *     steps of 0.0025 agree to one step.
 */

static sphstab_params base(const char *kernel, double hdx, sphstab_density d)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find(kernel);
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = d;
  p.h = hdx;
  p.dt = 1e-3;
  return p;
}

/* A scene at strain eta: relative to m / dx (the reference's eta) or to
 * the estimator's own density (T = -K eta). */
static sphstab_scene *at_strain(sphstab_params *p, double eta, int own)
{
  sphstab_scene *sc;
  int st;
  p->rho0 = p->mass / p->dx * (1.0 - eta);
  sc = sphstab_scene_alloc(p, &st);
  if (sc != NULL && own) {
    p->rho0 = sphstab_scene_density(sc) * (1.0 - eta);
    st = sphstab_scene_set_params(sc, p);
  }
  if (st != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  return sc;
}

static sphstab_verdict verdict_of(sphstab_params *p, double eta, int own)
{
  sphstab_scene *sc = at_strain(p, eta, own);
  sphstab_verdict v = SPHSTAB_UNSTABLE;
  double dt;
  if (sc == NULL || sphstab_stability(sc, &v, &dt) != SPHSTAB_OK)
    check_true(0, "scene at eta %g", eta);
  sphstab_scene_free(sc);
  return v;
}

/* The rings setting: cubic, symmetric, continuity, n 4, h = 1.5 dx0 and
 * dp = dx0 fixed while the lattice stretches, dx = dx0 (1 - eta). */
static sphstab_params rings(double eta, double eps, int frozen)
{
  sphstab_params p = base("cubic", 1.5, SPHSTAB_DENSITY_CONTINUITY);
  p.as_epsilon = eps;
  p.as_frozen = frozen;
  p.as_dp = 1.0;
  p.dx = 1.0 - eta;
  p.rho0 = 1.0;
  return p;
}

static int rings_unstable(double eta, double eps, int frozen, int oracle)
{
  sphstab_params p = rings(eta, eps, frozen);
  sphstab_scene *sc;
  sphstab_verdict v;
  double dt;
  int st;
  if (oracle)
    return orem_mode_at(&p, OREM_PI).s > 0; /* the 2 dx mode decides (below) */
  sc = sphstab_scene_alloc(&p, &st);
  if (sc == NULL || sphstab_stability(sc, &v, &dt) != SPHSTAB_OK)
    check_true(0, "rings scene");
  sphstab_scene_free(sc);
  return v == SPHSTAB_UNSTABLE;
}

/* The most negative eta such that [eta, 0) is stable, by bisection between
 * -0.1 (stable) and -0.5 (unstable). */
static double rings_limit(double eps, int frozen, int oracle)
{
  double lo = -0.1, hi = -0.5;
  int i;
  check_true(!rings_unstable(lo, eps, frozen, oracle) && rings_unstable(hi, eps, frozen, oracle),
             "rings bracket eps %g", eps);
  for (i = 0; i < 50; i++) {
    double m = 0.5 * (lo + hi);
    if (rings_unstable(m, eps, frozen, oracle))
      hi = m;
    else
      lo = m;
  }
  return lo;
}

static void test_rings(void)
{
  static const double eps[3] = {0.2, 0.3, 0.5}, notes[3] = {-0.204, -0.246, -0.300};
  int i, f;
  test_begin("PySPH rings setting: the working range ends at eta = -0.2050, -0.2464, -0.3003 "
             "(eps 0.2, 0.3, 0.5; per-particle and frozen R; the 2 dx mode), as the oracle's "
             "s(pi) = 0 to 1e-9; the reference's -0.204, -0.246, -0.300 are these truncated");
  for (i = 0; i < 3; i++) {
    double o = rings_limit(eps[i], 0, 1);
    for (f = 0; f < 2; f++) {
      double lib = rings_limit(eps[i], f, 0);
      /* The bisection's resolution is 0.4 * 2^-50; the oracle's and the
       * library's s(pi) differ by round-off, which moves the root by less
       * than 1e-12 of its scale. */
      check_abs(lib, o, 1e-9, "eps %g frozen %d: library %.10f, oracle %.10f", eps[i], f, lib, o);
      check_true(lib < notes[i] && lib > notes[i] - 0.001, "eps %g: %.6f truncates to %.3f", eps[i],
                 lib, notes[i]);
      /* Beyond the limit the 2 dx mode is the one that grows. */
      {
        sphstab_params p = rings(lib - 0.01, eps[i], f);
        sphstab_scene *sc;
        double th, g;
        int st;
        sc = sphstab_scene_alloc(&p, &st);
        sphstab_max_growth(sc, &th, &g);
        check_true(g > 0.0 && th == SPHSTAB__PI, "eps %g: fastest mode %g beyond the limit", eps[i],
                   th);
        sphstab_scene_free(sc);
      }
    }
  }
  test_end();
}

/* The kernel-design table: where the AS-modified 2 dx criterion is
 * negative in tension, h/dx in [0.6, 4] at steps of 0.001, dp = dx. */
static void test_kernel_design(void)
{
  static const struct {
    const char *kernel;
    int nend;
    double ends[4]; /* intervals [a, b] where the sign is -1 (stable 2 dx mode) */
  } table[] = {{"cubic", 4, {0.6, 2.896, 3.217, 4.0}},
               {"quartic", 2, {0.6, 3.852}},
               {"quintic", 2, {0.6, 4.0}},
               {"wendland-c2", 2, {0.6, 3.74}},
               {"wendland-c4", 2, {0.6, 4.0}},
               {"wendland-c6", 2, {0.6, 4.0}},
               {"gaussian", 2, {0.6, 4.0}},
               {"quadratic", 2, {0.6, 2.5}}};
  size_t t;
  test_begin("kernel design with artificial stress eps 0.3 (the reference table): the 2 dx mode is stable "
             "in tension on cubic [0.6, 2.896] u [3.217, 4], quartic [0.6, 3.852], Wendland C2 "
             "[0.6, 3.74], quadratic [0.6, 2.5], the others everywhere (steps of 0.001)");
  for (t = 0; t < sizeof table / sizeof table[0]; t++) {
    int i;
    for (i = 600; i <= 4000; i++) {
      double x = i / 1000.0, crit;
      int want = 0, e;
      sphstab_params p = base(table[t].kernel, x, SPHSTAB_DENSITY_CONTINUITY);
      sphstab_scene *sc;
      sphstab_cell c;
      p.as_epsilon = 0.3;
      sc = at_strain(&p, -0.02, 1);
      if (sc == NULL) {
        check_true(0, "%s at %g", table[t].kernel, x);
        continue;
      }
      sphstab_criterion(sc, &crit);
      sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_CRITERION, &c);
      for (e = 0; e < table[t].nend; e += 2)
        if (x >= table[t].ends[e] - 1e-9 && x <= table[t].ends[e + 1] + 1e-9)
          want = 1;
      check_true(want ? c.criterion_sign < 0 : c.criterion_sign > 0, "%s h/dx %.3f: sign %d",
                 table[t].kernel, x, c.criterion_sign);
      sphstab_scene_free(sc);
    }
  }
  test_end();
}

/* The working range in tension (continuity, steps of 0.0025 down to
 * -0.6), per-particle and frozen R. */
static double working_limit(double hdx, double eps, int frozen)
{
  int k;
  for (k = 1; k <= 240; k++) {
    sphstab_params p = base("cubic", hdx, SPHSTAB_DENSITY_CONTINUITY);
    p.as_epsilon = eps;
    p.as_frozen = frozen;
    if (verdict_of(&p, -0.0025 * k, 1) == SPHSTAB_UNSTABLE)
      return k == 1 ? 1.0 : -0.0025 * (k - 1); /* 1: none */
  }
  return -1.0; /* <= -0.6 */
}

static void test_working_range(void)
{
  /* h/dx 1.75, 2, 2.5, 3 x eps 0.2, 0.3, 0.5 x (particle, frozen); 1 is
   * "none", -1 is "<= -0.6". */
  static const double hdx[4] = {1.75, 2.0, 2.5, 3.0}, eps[3] = {0.2, 0.3, 0.5};
  static const double notes[4][3][2] = {{{-0.31, -0.595}, {-1, -1}, {1, -1}},
                                        {{1, -0.06}, {1, -0.1375}, {1, -1}},
                                        {{1, -0.0875}, {1, -0.1475}, {1, -0.375}},
                                        {{1, 1}, {1, 1}, {1, -0.10}}};
  int i, j, f;
  test_begin("working range in tension (the reference table, continuity, scan step 0.0025): every entry "
             "within one step; per-particle R fails at small tension for h/dx >= 1.75 where "
             "frozen R works");
  for (i = 0; i < 4; i++)
    for (j = 0; j < 3; j++)
      for (f = 0; f < 2; f++) {
        double got = working_limit(hdx[i], eps[j], f), want = notes[i][j][f];
        if (want == 1.0 || want == -1.0)
          check_true(got == want, "h/dx %g eps %g frozen %d: %g, want %g", hdx[i], eps[j], f, got,
                     want);
        else
          check_abs(got, want, 0.0025 + 1e-12, "h/dx %g eps %g frozen %d", hdx[i], eps[j], f);
      }
  /* h = 2 dx, eps 0.3, per particle: unstable at eta = -0.0025 with
   * max s = +7.5e-4 c^2/dx^2 (theta about 2 pi / 3), stable at -0.01 to
   * -0.04: a band, not [eta_lim, 0). */
  {
    sphstab_params p = base("cubic", 2.0, SPHSTAB_DENSITY_CONTINUITY);
    sphstab_scene *sc;
    double best = -HUGE_VAL, c;
    int t;
    p.as_epsilon = 0.3;
    sc = at_strain(&p, -0.0025, 1);
    c = sphstab_scene_sound_speed(sc);
    for (t = 1; t <= 3600; t++) {
      double r, s;
      sphstab_rs(sc, SPHSTAB__PI * t / 3600.0, &r, &s);
      best = fmax(best, s / (c * c));
    }
    /* The notes' two digits, and the continuity convention (1%). */
    check_rel(best, 7.5e-4, 0.01, "h = 2 dx, eta -0.0025: max s");
    sphstab_scene_free(sc);
    for (t = 4; t <= 16; t += 4)
      check_true(verdict_of(&p, -0.0025 * t, 1) != SPHSTAB_UNSTABLE, "h = 2 dx stable at eta %g",
                 -0.0025 * t);
  }
  test_end();
}

static void test_numbers(void)
{
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_verdict v;
  double x, y, c, th, g;
  int k;
  test_begin("the reference numbers: dt_max c/dx 3.31 -> 1.875, c_eff^2/c^2 0.879 0.908 0.576 1.087 "
             "(1% with continuity); XSPH growth 0.222 -> 0.162, dt_max 2.415 -> 2.680 (summation, "
             "their last digit), continuity 2.412 -> 2.449 (1%); eps_c flips the quartic; chi");
  /* dt_max c/dx (rings setting at fixed h = 1.5 dx, dp = dx, particle R). */
  {
    static const double eta[2] = {-0.001, -0.5}, want[2] = {3.31, 1.875};
    for (k = 0; k < 2; k++) {
      p = base("cubic", 1.5, SPHSTAB_DENSITY_CONTINUITY);
      p.as_epsilon = 0.3;
      sc = at_strain(&p, eta[k], 1);
      sphstab_stability(sc, &v, &x);
      check_rel(x * sphstab_scene_sound_speed(sc), want[k], 0.01, "dt_max at eta %g", eta[k]);
      sphstab_scene_free(sc);
    }
  }
  /* c_eff^2 / c^2 at eta = -0.1 (sphstab_long_wave_speed). */
  {
    static const struct {
      double hdx, eps;
      int frozen;
      double want;
    } ce[4] = {{1.5, 0.3, 0, 0.879}, {2.0, 0.3, 0, 0.908}, {1.5, 1.0, 0, 0.576}, {1.5, 0.3, 1, 1.087}};
    for (k = 0; k < 4; k++) {
      p = base("cubic", ce[k].hdx, SPHSTAB_DENSITY_CONTINUITY);
      p.as_epsilon = ce[k].eps;
      p.as_frozen = ce[k].frozen;
      sc = at_strain(&p, -0.1, 1);
      check_int(sphstab_long_wave_speed(sc, &x), SPHSTAB_OK, "long-wave speed");
      c = sphstab_scene_sound_speed(sc);
      check_rel(x * x / (c * c), ce[k].want, 0.01, "c_eff^2/c^2 h/dx %g eps %g frozen %d", ce[k].hdx,
                ce[k].eps, ce[k].frozen);
      sphstab_scene_free(sc);
    }
  }
  /* XSPH, cubic at h = 1.3 dx: the tension growth rate (eta -0.05,
   * summation, semi-discrete: dt 1e-6) and dt_max in compression. */
  {
    static const double grow[2] = {0.222, 0.162}, dts[2] = {2.415, 2.680}, dtc[2] = {2.412, 2.449};
    for (k = 0; k < 2; k++) {
      p = base("cubic", 1.3, SPHSTAB_DENSITY_SUMMATION);
      p.xsph_epsilon = k ? 0.5 : 0.0;
      p.dt = 1e-6;
      sc = at_strain(&p, -0.05, 0);
      sphstab_max_growth(sc, &th, &g);
      /* The notes' third digit (0.16288 is quoted as 0.162). */
      check_abs(g / sphstab_scene_sound_speed(sc), grow[k], 0.001, "XSPH %g: growth", p.xsph_epsilon);
      sphstab_scene_free(sc);
      sc = at_strain(&p, 0.05, 0);
      sphstab_stability(sc, &v, &x);
      check_abs(x * sphstab_scene_sound_speed(sc), dts[k], 0.0005, "XSPH %g: dt_max (summation)",
                p.xsph_epsilon);
      sphstab_scene_free(sc);
      p.density = SPHSTAB_DENSITY_CONTINUITY;
      sc = at_strain(&p, 0.05, 1);
      sphstab_stability(sc, &v, &x);
      check_rel(x * sphstab_scene_sound_speed(sc), dtc[k], 0.01, "XSPH %g: dt_max (continuity)",
                p.xsph_epsilon);
      sphstab_scene_free(sc);
    }
  }
  /* Compression: the quartic at h = 2.6 dx, eta = +0.05 grows at the 2 dx
   * mode without eps_c (s(pi) > 0); eps_c = 0.3 makes s(pi) negative, by
   * the notes' factor -5.46e-3 / 1.19e-3 = -4.59 (their s itself is 1.49
   * times the one here, in both cases: a normalisation of their quartic). */
  {
    double s0 = 0.0, s1 = 0.0, r;
    for (k = 0; k < 2; k++) {
      p = base("quartic", 2.6, SPHSTAB_DENSITY_CONTINUITY);
      p.as_epsilon = 0.3;
      p.as_epsilon_c = k ? 0.3 : 0.0;
      sc = at_strain(&p, 0.05, 1);
      sphstab_rs(sc, SPHSTAB__PI, &r, k ? &s1 : &s0);
      sphstab_scene_free(sc);
    }
    check_true(s0 > 0.0 && s1 < 0.0, "eps_c flips s(pi): %g -> %g", s0, s1);
    check_rel(s1 / s0, -5.46e-3 / 1.19e-3, 0.01, "ratio s(pi) with / without eps_c");
  }
  /* chi: min over theta for eps_x 0.5 is in [0.50, 0.67], and >= 0 for
   * eps_x = 1, about 0 at h/dx >= 2 (below 0.01). */
  {
    static const double hdx[] = {1.0, 1.3, 1.5, 1.7, 2.0, 2.5, 3.0};
    size_t i;
    for (i = 0; i < sizeof hdx / sizeof hdx[0]; i++)
      for (k = 1; k <= 2; k++) {
        double cmin = HUGE_VAL;
        int t;
        p = base("cubic", hdx[i], SPHSTAB_DENSITY_SUMMATION);
        p.xsph_epsilon = 0.5 * k;
        sc = at_strain(&p, 0.0, 1);
        for (t = 1; t < 720; t++) {
          sphstab__sums u;
          sphstab__mode m;
          sphstab__sums_eval(sc, SPHSTAB__PI * t / 720.0, SPHSTAB__SUM_ALL, &u);
          sphstab__shells_mode(sc, &u, SPHSTAB__MODE_FULL, &m);
          cmin = fmin(cmin, m.chi);
        }
        {
          sphstab__mode m;
          sphstab__shells_mode(sc, &sc->pi_sums, SPHSTAB__MODE_FULL, &m);
          cmin = fmin(cmin, m.chi);
        }
        if (k == 1)
          check_true(cmin >= 0.50 - 0.005 && cmin <= 0.67 + 0.005, "h/dx %g: min chi %g (eps_x 0.5)",
                     hdx[i], cmin);
        else
          check_true(cmin >= -1e-12 && (hdx[i] < 2.0 || cmin < 0.01), "h/dx %g: min chi %g (eps_x 1)",
                     hdx[i], cmin);
        sphstab_scene_free(sc);
      }
  }
  (void)y;
  test_end();
}

/* sphstab_stable_intervals against a dense scan of the same verdict. */
static int good(const sphstab_params *p0, sphstab_axis axis, double x)
{
  sphstab_params p = *p0;
  sphstab_scene *sc;
  sphstab_verdict v;
  double dtm;
  int st;
  if (axis == SPHSTAB_AXIS_STRAIN) {
    sc = sphstab_scene_alloc(&p, &st);
    p.rho0 = sphstab_scene_density(sc) * (1.0 - x);
    sphstab_scene_free(sc);
  } else if (axis == SPHSTAB_AXIS_H_OVER_DX) {
    p.h = x * p.dx;
  } else if (axis == SPHSTAB_AXIS_AS_EPSILON) {
    p.as_epsilon = x;
  } else if (axis == SPHSTAB_AXIS_BACKGROUND_PRESSURE) {
    p.background_pressure = x;
  } else {
    p.dt = x;
  }
  sc = sphstab_scene_alloc(&p, &st);
  if (sc == NULL || sphstab_stability(sc, &v, &dtm) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return -1;
  }
  sphstab_scene_free(sc);
  return v != SPHSTAB_UNSTABLE && p.dt <= dtm;
}

static void check_intervals(const sphstab_params *p, sphstab_axis axis, double lo, double hi,
                            const char *what)
{
  double b[66];
  size_t n, i, k;
  int st = sphstab_stable_intervals(p, axis, lo, hi, b, 33, &n);
  check_int(st, SPHSTAB_OK, "%s: status", what);
  if (st != SPHSTAB_OK)
    return;
  /* Every end is a good point; interiors good; the dense scan (8 points
   * per sample spacing) agrees away from the ends (by more than the
   * located tolerance 1e-10 (hi - lo), here 1e-9). */
  for (i = 0; i < n && i < 33; i++) {
    check_true(b[2 * i] <= b[2 * i + 1] && (i == 0 || b[2 * i] > b[2 * i - 1]), "%s: order", what);
    check_true(good(p, axis, b[2 * i]) == 1 && good(p, axis, b[2 * i + 1]) == 1,
               "%s: ends %.12g %.12g are good", what, b[2 * i], b[2 * i + 1]);
  }
  for (k = 0; k <= 512; k++) {
    double x = lo + (hi - lo) * (double)k / 512.0, tol = 1e-9 * (hi - lo);
    int in = 0, near = 0;
    for (i = 0; i < n && i < 33; i++) {
      if (x >= b[2 * i] && x <= b[2 * i + 1])
        in = 1;
      if (fabs(x - b[2 * i]) <= tol || fabs(x - b[2 * i + 1]) <= tol)
        near = 1;
    }
    if (!near)
      check_true(good(p, axis, x) == in, "%s: x %.12g %s", what, x, in ? "inside" : "outside");
  }
  printf("  %s:", what);
  for (i = 0; i < n; i++)
    printf(" [%.6g, %.6g]", b[2 * i], b[2 * i + 1]);
  printf("\n");
}

static void test_intervals(void)
{
  sphstab_params p;
  double b[4];
  size_t n;
  test_begin("sphstab_stable_intervals: every end good, a dense scan agrees away from the ends "
             "(strain, h/dx, as_epsilon, background pressure, dt); bad arguments");
  p = base("cubic", 2.0, SPHSTAB_DENSITY_CONTINUITY);
  p.as_epsilon = 0.3;
  p.rho0 = 1.0;
  check_intervals(&p, SPHSTAB_AXIS_STRAIN, -0.1, -0.001, "strain, h = 2 dx, eps 0.3");
  p = base("cubic", 1.5, SPHSTAB_DENSITY_CONTINUITY);
  p.rho0 = 1.0;
  check_intervals(&p, SPHSTAB_AXIS_STRAIN, -0.1, 0.1, "strain, h = 1.5 dx, no AS");
  sphstab_params_init(&p);
  p.rho0 = 0.99; /* compression */
  check_intervals(&p, SPHSTAB_AXIS_H_OVER_DX, 0.8, 3.0, "h/dx, the paper's scheme in compression");
  p = base("cubic", 2.5, SPHSTAB_DENSITY_CONTINUITY);
  p.rho0 = 1.05;
  check_intervals(&p, SPHSTAB_AXIS_AS_EPSILON, 0.0, 1.0, "as_epsilon, h = 2.5 dx, tension");
  p = base("cubic", 1.3, SPHSTAB_DENSITY_SUMMATION);
  p.eos = SPHSTAB_EOS_TAIT;
  p.rho0 = 1.01;
  check_intervals(&p, SPHSTAB_AXIS_BACKGROUND_PRESSURE, 0.0, 0.05, "background pressure, Tait");
  p = base("cubic", 1.3, SPHSTAB_DENSITY_SUMMATION);
  p.rho0 = 0.98;
  p.alpha = 0.5;
  p.integrator = SPHSTAB_INTEGRATOR_PEC;
  check_intervals(&p, SPHSTAB_AXIS_DT, 0.01, 3.0, "dt, PEC with viscosity");
  /* The dt axis' end is dt_max of the scene at lo, and the scene at dt =
   * that end may find a dt_max a few ulps lower (its search evaluates
   * other modes): the end must be a good point all the same.  Every
   * integrator, density and form at three h/dx; the first is the case that
   * found it (PEC, summation, the paper's form, h 1.3 dx, strain -0.02,
   * alpha 0.5: an end 1 ulp above the scene's own dt_max before the fix). */
  {
    int ig, d, f, ih, bad = 0, runs = 0, moved = 0, st;
    double worst = 0.0;
    for (ig = 2; ig >= 0; ig--)
      for (d = 0; d < 3; d++)
        for (f = 0; f < 4; f++)
          for (ih = 0; ih < 3; ih++) {
            sphstab_params q;
            double e[4];
            size_t m;
            sphstab_params_init(&q);
            q.integrator = (sphstab_integrator)ig;
            q.density = (sphstab_density)d;
            q.form = (sphstab_form)f;
            q.h = 1.3 + 0.37 * ih;
            q.rho0 = 0.98;
            q.alpha = 0.5;
            if (sphstab_stable_intervals(&q, SPHSTAB_AXIS_DT, 0.01, 3.0, e, 2, &m) != SPHSTAB_OK) {
              bad++;
              continue;
            }
            runs++;
            if (m == 1 && good(&q, SPHSTAB_AXIS_DT, e[1]) != 1)
              bad++;
            /* How far dt_max moves with the dt it is computed at: the scene
             * at 0.1 against the scene at its dt_max. */
            {
              sphstab_scene *sc = sphstab_scene_alloc(&q, &st);
              sphstab_verdict v;
              double d0 = 0, d1 = 0;
              if (sc != NULL && sphstab_stability(sc, &v, &d0) == SPHSTAB_OK && d0 > 0 &&
                  d0 < HUGE_VAL) {
                q.dt = d0;
                if (sphstab_scene_set_params(sc, &q) == SPHSTAB_OK &&
                    sphstab_stability(sc, &v, &d1) == SPHSTAB_OK) {
                  moved += d1 < d0;
                  worst = fmax(worst, fabs(d1 - d0) / d0);
                }
              }
              sphstab_scene_free(sc);
            }
          }
    check_true(bad == 0 && runs == 108,
               "dt axis: the end is good in every one of 108 scenes (%d bad of %d run)", bad, runs);
    /* 1e-14: ten times the largest change seen (9.95e-16 over 512 scenes);
     * dt_max is the smallest closed-form limit over modes refined to 1e-7
     * in theta, whose value error is second order, (1e-7)^2 of the limit's
     * curvature. */
    check_true(worst <= 1e-14, "dt_max moves by %.3g relative with dt (bound 1e-14)", worst);
    printf("  dt axis, 108 scenes: dt_max(dt = dt_max) below dt_max(dt = 0.1) in %d, by at most "
           "%.3g relative\n",
           moved, worst);
  }
  /* Bad arguments; nothing written. */
  b[0] = 42.0;
  check_int(sphstab_stable_intervals(NULL, SPHSTAB_AXIS_DT, 0.1, 1, b, 2, &n), SPHSTAB_EINVAL, "NULL");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_DT, 0.1, 1, NULL, 2, &n), SPHSTAB_EINVAL,
            "NULL bounds");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_COUNT, 0.1, 1, b, 2, &n), SPHSTAB_EINVAL,
            "axis");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_DT, 1, 0.1, b, 2, &n), SPHSTAB_EDOM, "lo > hi");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_DT, 0, 1, b, 2, &n), SPHSTAB_EDOM, "dt 0");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_STRAIN, 0, 1, b, 2, &n), SPHSTAB_EDOM,
            "strain 1");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_AS_EPSILON, -1, 1, b, 2, &n), SPHSTAB_EDOM,
            "eps < 0");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_DT, 0.1, (double)NAN, b, 2, &n), SPHSTAB_EDOM,
            "NaN");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_BACKGROUND_PRESSURE, 0, 1, b, 2, &n),
            SPHSTAB_EINVAL, "P_b without Tait");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_H_OVER_DX, 1, 5000, b, 2, &n), SPHSTAB_EDOM,
            "h/dx beyond the shell limit");
  check_true(b[0] == 42.0, "nothing written on failure");
  /* More intervals than room: *n counts them all, cap are written. */
  {
    sphstab_params q;
    size_t n1, n0;
    sphstab_params_init(&q);
    q.rho0 = 0.99;
    check_int(sphstab_stable_intervals(&q, SPHSTAB_AXIS_H_OVER_DX, 0.8, 3.0, NULL, 0, &n0),
              SPHSTAB_OK, "cap 0");
    check_int(sphstab_stable_intervals(&q, SPHSTAB_AXIS_H_OVER_DX, 0.8, 3.0, b, 1, &n1), SPHSTAB_OK,
              "cap 1");
    check_true(n0 == n1 && n0 >= 2, "count %zu without room", n0);
  }
  test_end();
}

/* One tier: --full (tests/test_remedy_docs.sh --full, make check-full)
 * runs the same tests. */
int main(int argc, char **argv)
{
  (void)check_tier(argc, argv);
  test_rings();
  test_kernel_design();
  test_working_range();
  test_numbers();
  test_intervals();
  return check_summary();
}
