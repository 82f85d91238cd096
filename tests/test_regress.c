/* test_regress.c: regression tests for library defects found by the stress sweeps and the fuzzer. */
#include <complex.h>
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/* Max of the growth rate over a uniform scan of m points in (0, pi], then
 * over 4001 points within one spacing of the best: a lower bound of the
 * supremum that sphstab_max_growth must reach, and close to it.  *w is the
 * half-width of the band of positive rate around the maximum (from the
 * fine scan, or one coarse spacing if the band is wider). */
static double scan_max(const sphstab_scene *s, int m, double *theta, double *w)
{
  double best = -HUGE_VAL, h = M_PI / m, c, g[4001];
  int j, jb = 0, a, b;
  for (j = 1; j <= m; j++) {
    double th = M_PI * j / m, x;
    sphstab_growth_rate(s, th, &x);
    if (x > best) {
      best = x;
      *theta = th;
    }
  }
  c = *theta;
  for (j = 0; j <= 4000; j++) {
    double th = c + h * (j - 2000) / 2000.0;
    g[j] = -HUGE_VAL;
    if (th <= 0 || th > M_PI)
      continue;
    sphstab_growth_rate(s, th, &g[j]);
    if (g[j] > best) {
      best = g[j];
      *theta = th;
      jb = j;
    }
  }
  for (a = jb; a > 0 && g[a - 1] > 0; a--)
    ;
  for (b = jb; b < 4000 && g[b + 1] > 0; b++)
    ;
  *w = 0.5 * h * (b - a) / 2000.0;
  return best;
}

/*
 * sphstab_max_growth missed unstable bands narrower than its search grid
 * (32 (n + 1) points).  With little or no viscosity every decaying mode has
 * |lambda| = 1 exactly, so the rate is flat between grid points and no grid
 * point was refined; the band was invisible.  Two kinds:
 *   (a) dt just above dt_max: s dt^2 - 2 r dt + 4 < 0 on a narrow band
 *       (cubic, h = dx, compression; at dt = dt_max (1 + 1e-5) the rate was
 *       reported as 0 while modes grow at 4.5e-3 per unit time);
 *   (b) s > 0 on a narrow band near the marginal line, where S1 = 0 lets the
 *       kernel term win (cubic, summation density, h/dx = 2.28, strain
 *       -1e-6: 7.4e-12 reported at theta = pi, 2.0e-4 at theta = 2.17).
 * The reference is a scan of 100000 angles refined locally (scan_max).  The
 * rate has a square-root cap over a band of half-width w (it goes like
 * sqrt(s) or sqrt(-(s dt^2 - 2 r dt + 4))), so a theta off by d costs
 * (d / w)^2 / 2 relative.  The search locates theta to its Brent tolerance
 * d = 1e-10 + 1e-7 theta, the scan to pi / 2e8: the search must be at least
 * the scan's maximum within 2 (d / w)^2, and the two agree to that plus
 * the scan's own (pi / (2e8 w))^2.
 */
static void test_narrow_bands(void)
{
  static const struct {
    const char *what;
    sphstab_density density;
    double eta, strain, alpha, dt_factor; /* dt_factor > 0: dt = dt_max (1 + dt_factor) */
  } v[] = {
      {"dt above dt_max, inviscid", SPHSTAB_DENSITY_NEIGHBOUR, 1.0, 0.02, 0.0, 1e-5},
      {"dt above dt_max, alpha 1e-7", SPHSTAB_DENSITY_NEIGHBOUR, 1.0, 0.02, 1e-7, 1e-5},
      {"dt 1e-8 above dt_max", SPHSTAB_DENSITY_NEIGHBOUR, 1.0, 0.02, 0.0, 1e-8},
      {"s > 0 band, summation, tension 1e-6", SPHSTAB_DENSITY_SUMMATION, 2.28, -1e-6, 0.0, 0.0},
      {"s > 0 band, continuity, tension 1e-8", SPHSTAB_DENSITY_CONTINUITY, 2.28, -1e-8, 0.0, 0.0},
  };
  size_t i;
  test_begin("max_growth finds unstable bands narrower than its grid (dt just above dt_max; s > 0 "
             "near the marginal line)");
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    sphstab_params p;
    sphstab_scene *s;
    double rho, th, rate, sth = 0, best, w, tol;
    int st;
    sphstab_params_init(&p);
    p.density = v[i].density;
    p.h = v[i].eta * p.dx;
    p.alpha = v[i].alpha;
    s = sphstab_scene_alloc(&p, &st);
    if (s == NULL) {
      check_true(0, "%s: scene", v[i].what);
      continue;
    }
    rho = sphstab_scene_density(s);
    p.rho0 = rho * (1 - v[i].strain);
    p.dt = 0.2 * p.dx / (sqrt(p.bulk_modulus * p.rho0) / rho);
    sphstab_scene_set_params(s, &p);
    if (v[i].dt_factor > 0) {
      double dtm;
      sphstab_dt_max(s, &dtm);
      p.dt = dtm * (1 + v[i].dt_factor);
      sphstab_scene_set_params(s, &p);
    }
    check_int(sphstab_max_growth(s, &th, &rate), SPHSTAB_OK, "%s: status", v[i].what);
    best = scan_max(s, 100000, &sth, &w);
    check_true(best > 0 && w > 0, "%s: the scan finds growth (%g at theta %g, band %g)", v[i].what,
               best, sth, w);
    tol = 2 * pow((1e-10 + 1e-7 * sth) / w, 2);
    check_true(rate >= best * (1 - tol), "%s: search %.17g >= scan %.17g (tolerance %.2g)",
               v[i].what, rate, best, tol);
    check_rel(rate, best, tol + 2 * pow(M_PI / 2e8 / w, 2), "%s: search equals the scan's maximum",
              v[i].what);
    check_abs(th, sth, 1e-3, "%s: theta of the band", v[i].what);
    sphstab_scene_free(s);
  }
  test_end();
}

/*
 * The shell limit: at most 4096 shells j dx <= kappa h, i.e. kappa h/dx
 * below 4097 (with the edge shell kept, kappa h/dx = 4097 exactly would be
 * 4097 shells).  Since a shell within 4 eps of the edge counts as on it
 * (the edge rule of include/sphstab/analysis.h), the double just below
 * h/dx = 2048.5 (cubic, kappa 2) puts shell 4097 on the edge and is
 * rejected with 2048.5 itself; 2048.5 (1 - 1e-14) has 4096 shells and is
 * accepted.  (This test was first written for the rule j dx < kappa h,
 * under which 4097 was the largest accepted value, then for the exact
 * edge rule, under which nextafter(2048.5, 0) was accepted.)
 */
static void test_shell_limit(void)
{
  sphstab_params p;
  int st;
  double below = 2048.5 * (1 - 1e-14), ulp_below = nextafter(2048.5, 0.0);
  test_begin("the shell limit: kappa h/dx below 4097 (4096 shells) accepted, 4097 rejected");
  sphstab_params_init(&p);
  p.h = below;
  /* params_check is the gate of scene_alloc and set_params (planning 4096
   * shells costs about 3 s, so it is not done here). */
  check_int(sphstab_params_check(&p), SPHSTAB_OK, "params_check below kappa h/dx = 4097");
  check_true(isfinite(sphstab_odd_w2_sum(sphstab_kernel_find("cubic"), below)), "odd_w2_sum finite");
  p.h = ulp_below;
  check_int(sphstab_params_check(&p), SPHSTAB_EDOM, "params_check one ulp below 4097 (on the edge)");
  check_true(isnan(sphstab_odd_w2_sum(sphstab_kernel_find("cubic"), ulp_below)), "odd_w2_sum NaN");
  p.h = 2048.5;
  check_int(sphstab_params_check(&p), SPHSTAB_EDOM, "params_check at 4097 (4097 shells)");
  check_true(sphstab_scene_alloc(&p, &st) == NULL && st == SPHSTAB_EDOM, "scene_alloc at 4097");
  check_true(isnan(sphstab_odd_w2_sum(sphstab_kernel_find("cubic"), 2048.5)), "odd_w2_sum NaN");
  test_end();
}

/*
 * Found by make fuzz (tests/fuzz_scene.c): valid fields whose derived
 * quantities overflow were planned without complaint, and the evaluations
 * then returned SPHSTAB_OK with infinite or NaN values, or wrong answers:
 *   - the fuzzer's input: every field 4.9e-324 (the smallest subnormal),
 *     quadratic kernel, difference form, dt = 1e300: C_1 / h overflows, so
 *     the shell values are infinite and sphstab_rs returned OK with NaN;
 *   - h = dx = m = 1e-110: W'' ~ h^-3 overflows: s = inf with OK, verdict
 *     MARGINAL, dt_max = inf, max_growth 0;
 *   - the paper's tension scene with dt = 1e160: s dt^2 overflows, and
 *     max_growth reported 0 for an unstable scene.
 * The first fix refused the last two when planning (SPHSTAB_EDOM).  Since
 * the scene computes in units where dx, the mass and c/dx are of order one
 * and the roots handle any dt, both now plan and give the right answers
 * where those are representable (s(pi) = 4e218 and the verdict of the
 * unscaled scene; a positive rate at dt = 1e160), and a status where they
 * are not (the criterion ~ W'' = 1e330 at 1e-110; the growth factor
 * |lambda| ~ s dt^2 = 4e318 at dt = 1e160, while 4e216 at 1e-110 and
 * 1e199 at dt = 1e100 are representable).  The first input is still refused:
 * rho0 = 4.9e-324 is 1e-324 of m/dx, below the range of a double even in
 * scene units.
 */
static void test_overflow_rejected(void)
{
  static const struct {
    const char *what;
    double dx, h, mass, rho0, K, alpha, epsilon, dt;
    const char *kernel;
    sphstab_form form;
    int want, crit_ok, factor_ok;
  } v[] = {
      {"fuzzer: all fields 4.9e-324, dt 1e300", 4.9406564584124654e-324, 4.9406564584124654e-324,
       4.9406564584124654e-324, 4.9406564584124654e-324, 4.9406564584124654e-324,
       4.9406564584124654e-324, 4.9406564584124654e-324, 1e300, "quadratic",
       SPHSTAB_FORM_DIFFERENCE, SPHSTAB_EDOM, 0, 0},
      {"h = dx = m = 1e-110", 1e-110, 1e-110, 1e-110, 1.01, 1.0, 0.0, 0.0, 0.1, "cubic",
       SPHSTAB_FORM_PAPER, SPHSTAB_OK, 0, 1},
      {"dt = 1e160", 1.0, 1.0, 1.0, 1.01, 1.0, 0.0, 0.0, 1e160, "cubic", SPHSTAB_FORM_PAPER,
       SPHSTAB_OK, 1, 0},
      {"K = 1e300, dt = 1e-100 (in range)", 1.0, 1.0, 1.0, 1.01, 1e300, 0.3, 0.0, 1e-100, "cubic",
       SPHSTAB_FORM_PAPER, SPHSTAB_OK, 1, 1},
      {"dt = 1e100 (in range)", 1.0, 1.3, 1.0, 1.01, 1.0, 0.3, 0.01, 1e100, "quintic",
       SPHSTAB_FORM_SYMMETRIC, SPHSTAB_OK, 1, 1},
  };
  size_t i;
  sphstab_params good;
  sphstab_scene *keep;
  int st;
  test_begin("scenes whose unscaled intermediates overflow: right answers or SPHSTAB_EDOM");
  sphstab_params_init(&good);
  keep = sphstab_scene_alloc(&good, &st);
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    sphstab_params p, q;
    sphstab_scene *s;
    sphstab_params_init(&p);
    p.kernel = sphstab_kernel_find(v[i].kernel);
    p.dx = v[i].dx;
    p.h = v[i].h;
    p.mass = v[i].mass;
    p.rho0 = v[i].rho0;
    p.bulk_modulus = v[i].K;
    p.alpha = v[i].alpha;
    p.epsilon = v[i].epsilon;
    p.dt = v[i].dt;
    p.form = v[i].form;
    check_int(sphstab_params_check(&p), SPHSTAB_OK, "%s: the fields are valid", v[i].what);
    st = -1;
    s = sphstab_scene_alloc(&p, &st);
    check_int(st, v[i].want, "%s: scene_alloc", v[i].what);
    check_int(sphstab_scene_set_params(keep, &p), v[i].want, "%s: set_params", v[i].what);
    if (v[i].want != SPHSTAB_OK) {
      sphstab_scene_get_params(keep, &q);
      check_true(q.dt == good.dt && q.h == good.h, "%s: failed set_params left the scene",
                 v[i].what);
    } else {
      double r, sv, th, rate, dtm, crit, f;
      sphstab_verdict verdict;
      int j;
      for (j = 0; j <= 16; j++) {
        double g;
        check_true(sphstab_rs(s, M_PI * j / 16, &r, &sv) == SPHSTAB_OK && isfinite(r) &&
                       isfinite(sv),
                   "%s: r, s finite at theta %d pi/16", v[i].what, j);
        check_true(sphstab_growth_rate(s, M_PI * j / 16, &g) == SPHSTAB_OK && isfinite(g),
                   "%s: rate finite", v[i].what);
      }
      check_true(sphstab_stability(s, &verdict, &dtm) == SPHSTAB_OK && !isnan(dtm), "%s: stability",
                 v[i].what);
      if (v[i].crit_ok)
        check_true(sphstab_criterion(s, &crit) == SPHSTAB_OK && crit > 0,
                   "%s: tension criterion > 0", v[i].what);
      else
        check_int(sphstab_criterion(s, &crit), SPHSTAB_EDOM, "%s: criterion not representable",
                  v[i].what);
      check_int(sphstab_growth_factor(s, M_PI, &f), v[i].factor_ok ? SPHSTAB_OK : SPHSTAB_EDOM,
                "%s: growth factor at pi", v[i].what);
      check_int((int)verdict, SPHSTAB_UNSTABLE, "%s: unstable in tension", v[i].what);
      check_true(sphstab_max_growth(s, &th, &rate) == SPHSTAB_OK && isfinite(rate) && rate > 0,
                 "%s: max_growth %g > 0", v[i].what, rate);
      check_int(sphstab_scene_set_params(keep, &good), SPHSTAB_OK, "back to the default");
    }
    sphstab_scene_free(s);
  }
  sphstab_scene_free(keep);
  test_end();
}

/*
 * The fuzzer (tests/fuzz_scene.c, whose contract predated the policy of
 * include/sphstab/analysis.h): scenes that plan in their own units although
 * rho or T is not a normal double.  The scalars are then NaN (never a
 * subnormal, 0 or inf) while the verdict, computed in the scene's units,
 * stands: both scenes are in tension (rho0 / rho > 1), unstable, dt_max 0.
 */
static void test_unrepresentable_scalars(void)
{
  sphstab_params p;
  sphstab_scene *s;
  sphstab_verdict v;
  double dtm;
  int st;
  test_begin("scenes whose rho or T is not a normal double: NaN scalars, the verdict stands "
             "(two fuzzer inputs)");
  /* T = -K (1 - rho0 / rho) = 5e-324 x 2047.5, about 1e-320: subnormal. */
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find("gaussian");
  p.form = SPHSTAB_FORM_ASYMMETRIC;
  p.dx = p.h = p.mass = p.bulk_modulus = 4.9406564584124654e-324;
  p.rho0 = 2048.5;
  s = sphstab_scene_alloc(&p, &st);
  check_int(st, SPHSTAB_OK, "T subnormal: plans");
  if (s != NULL) {
    check_true(isnan(sphstab_scene_stress(s)), "T subnormal: sphstab_scene_stress is NaN");
    check_true(isfinite(sphstab_scene_density(s)) && sphstab_scene_density(s) > 0,
               "T subnormal: rho %g representable", sphstab_scene_density(s));
    check_true(sphstab_stability(s, &v, &dtm) == SPHSTAB_OK && v == SPHSTAB_UNSTABLE && dtm == 0,
               "T subnormal: unstable, dt_max 0");
    sphstab_scene_free(s);
  }
  /* The same scene with lengths, mass and K in units of 5e-324 (the
   * verdict for every dt does not depend on dt). */
  p.dx = p.h = p.mass = p.bulk_modulus = 1.0;
  s = sphstab_scene_alloc(&p, &st);
  check_true(s != NULL && sphstab_stability(s, &v, &dtm) == SPHSTAB_OK && v == SPHSTAB_UNSTABLE,
             "T subnormal: the same scene in units of 5e-324 is unstable too");
  sphstab_scene_free(s);
  /* Neighbour density rho = m / dx = 5e-324 / 2048.5 underflows. */
  sphstab_params_init(&p);
  p.density = SPHSTAB_DENSITY_NEIGHBOUR;
  p.dx = p.h = p.bulk_modulus = 2048.5;
  p.mass = 4.9406564584124654e-324;
  p.rho0 = 1.74609e-63;
  s = sphstab_scene_alloc(&p, &st);
  check_int(st, SPHSTAB_OK, "rho below DBL_MIN: plans");
  if (s != NULL) {
    check_true(isnan(sphstab_scene_density(s)), "rho below DBL_MIN: sphstab_scene_density is NaN");
    check_true(isfinite(sphstab_scene_stress(s)) && sphstab_scene_stress(s) > 0,
               "rho below DBL_MIN: T %g > 0 representable", sphstab_scene_stress(s));
    check_true(sphstab_stability(s, &v, &dtm) == SPHSTAB_OK && v == SPHSTAB_UNSTABLE && dtm == 0,
               "rho below DBL_MIN: unstable, dt_max 0");
    sphstab_scene_free(s);
  }
  test_end();
}

/*
 * sphstab.h: when every mode decays, max_growth gives theta = 0, rate = 0.
 * It returned rate = -0.0 (the negation of +0), which prints as "-0".
 */
static void test_zero_rate_sign(void)
{
  sphstab_params p;
  sphstab_scene *s;
  double th = -1, rate = -1;
  int st;
  test_begin("max_growth of a decaying scene: theta = 0 and rate = +0");
  sphstab_params_init(&p);
  p.rho0 = 0.98; /* compression: stable */
  p.alpha = 0.3; /* every mode decays */
  s = sphstab_scene_alloc(&p, &st);
  check_int(sphstab_max_growth(s, &th, &rate), SPHSTAB_OK, "status");
  check_true(th == 0.0 && rate == 0.0, "theta %g, rate %g", th, rate);
  check_true(!signbit(rate), "rate is +0, not -0");
  sphstab_scene_free(s);
  test_end();
}

/*
 * Found by make fuzz (tests/fuzz_scene.c, the every-dimension decoder):
 * clang's UBSan reported "index 28 out of bounds for type 'const double[2]'"
 * in half_angle (lib/analysis/phases.c), called by sphstab__phase_first
 * from the criterion's zone-boundary modes, on the fuzzer's input 23 3f 74:
 * 3D cubic lattice, cubic kernel, dx 0.5, h 0.25 (kappa h = dx: the six
 * nearest neighbours on the support edge), mass, rho0 and K 0.5, dt 0.05.
 * The phase factors of a factored plan are offsets in doubles into the flat
 * z array; half_angle indexed the row z[0] by them, formally out of its
 * bounds (sphstab__phase_of already took the flat view).  The value was
 * right; the sanitizer build aborted on every 2D/3D criterion and search.
 * Under a clang UBSan build this test aborts without the fix.
 */
static void test_phase_first_bounds(void)
{
  sphstab_params p;
  sphstab_scene *s;
  sphstab_verdict v;
  double x = -1.0, dt = -1.0;
  int st = -1, dim;
  test_begin("criterion of factored 2D/3D plans: the half-angle phases within bounds (fuzzer)");
  for (dim = 2; dim <= 3; dim++) {
    sphstab_params_init(&p);
    p.dim = dim;
    p.dx = 0.5;
    p.h = 0.25;
    p.mass = p.rho0 = p.bulk_modulus = 0.5;
    p.dt = 0.05;
    s = sphstab_scene_alloc(&p, &st);
    check_int(st, SPHSTAB_OK, "plan, dim %d", dim);
    if (s == NULL)
      continue;
    check_int(sphstab_criterion(s, &x), SPHSTAB_OK, "criterion status, dim %d", dim);
    check_true(isfinite(x), "criterion %g finite, dim %d", x, dim);
    check_int(sphstab_stability(s, &v, &dt), SPHSTAB_OK, "stability status, dim %d", dim);
    sphstab_scene_free(s);
  }
  test_end();
}

/*
 * Found by make fuzz (tests/fuzz_scene.c): sphstab_growth_rate_materials,
 * documented equal to sphstab_growth_rate_k after set_material to the last
 * bit, was 1 ulp off (0.72885097342254823 against ...834) for a 1D quartic
 * Tait scene with the leapfrog (dx 0.5134, h/dx 2.9875, mass 1.0134, rho0
 * 1.0714 -> 0.5357, K 0.6161, dt 0.10536, theta 3.8956) in a clang build on
 * an AVX-512 machine: the AVX-512 lanes of lib/analysis/shells_batch.c
 * (target("avx512f"), which implies FMA) were contracted to fused
 * multiply-adds by clang's default -ffp-contract=on, the per-mode path not.
 * GCC (-std=c99) does not contract, so this passes there either way; under
 * clang on such a machine it failed before the fix.
 */
static void test_materials_bits(void)
{
  static const double theta[] = {3.8955748904513432, 2.387610416728243, 0.7301, 3.14159};
  sphstab_params p;
  sphstab_scene *s;
  double rho0 = 0.5357142857142857, got, want;
  size_t e, t;
  int st = -1;
  test_begin("growth_rate_materials equals set_material + growth_rate_k bit for bit (fuzzer)");
  for (e = 0; e < SPHSTAB_EOS_COUNT; e++)
    for (t = 0; t < sizeof theta / sizeof theta[0]; t++) {
      sphstab_params_init(&p);
      p.kernel = sphstab_kernel_find("quartic");
      p.eos = (sphstab_eos)e;
      p.dx = 0.5133928571428571;
      p.h = 1.5337611607142856;
      p.mass = 1.0133928571428572;
      p.rho0 = 1.0714285714285714;
      p.bulk_modulus = 0.6160714285714286;
      p.dt = 0.10535714285714287;
      s = sphstab_scene_alloc(&p, &st);
      check_int(st, SPHSTAB_OK, "plan, eos %zu", e);
      if (s == NULL)
        continue;
      got = want = -1.0;
      check_int(sphstab_growth_rate_materials(s, &theta[t], 1, &rho0, NULL, 1, &got, 1), SPHSTAB_OK,
                "materials, eos %zu", e);
      check_int(sphstab_scene_set_material(s, rho0, p.bulk_modulus), SPHSTAB_OK, "set_material");
      check_int(sphstab_growth_rate_k(s, &theta[t], &want), SPHSTAB_OK, "growth_rate_k");
      check_true(memcmp(&got, &want, sizeof got) == 0, "eos %zu theta %.17g: %.17g against %.17g",
                 e, theta[t], got, want);
      sphstab_scene_free(s);
    }
  test_end();
}

/*
 * Found by make fuzz (tests/fuzz_scene.c): sphstab_material_from_stress_tensor
 * returned OK with an infinite deviator for a finite stress near DBL_MAX: a
 * 2D scene with sigma_xx = -DBL_MAX (the rest 0) and c = 0.5 gave
 * deviatoric xx = -inf and zz = +inf (the symmetrised 0.5 (a + a)
 * overflowed), where the deviator (-2/3, 1/3, 1/3) DBL_MAX is representable;
 * and a 3D tensor diag(DBL_MAX, -DBL_MAX, -DBL_MAX), whose xx - sigma_iso is
 * 4/3 DBL_MAX, is not representable: EDOM, as the header says of a result
 * that is not finite.
 */
static void test_stress_tensor_overflow(void)
{
  sphstab_params p;
  sphstab_scene *s;
  double sg[9] = {0}, dev[9], r0 = -1.0, K = -1.0;
  int i, st = -1;
  test_begin("material_from_stress_tensor near DBL_MAX: a finite deviator, or EDOM (fuzzer)");
  sphstab_params_init(&p);
  p.dim = 2;
  s = sphstab_scene_alloc(&p, &st);
  check_int(st, SPHSTAB_OK, "plan 2D");
  sg[0] = -DBL_MAX;
  st = sphstab_material_from_stress_tensor(s, sg, 0.5, &r0, &K, dev);
  check_int(st, SPHSTAB_OK, "2D, xx = -DBL_MAX: status");
  if (st == SPHSTAB_OK) {
    for (i = 0; i < 9; i++)
      check_true(isfinite(dev[i]), "2D deviator [%d] = %g finite", i, dev[i]);
    check_rel(dev[0], -2.0 / 3.0 * DBL_MAX, 4.0 * DBL_EPSILON, "2D deviator xx");
    check_rel(dev[8], DBL_MAX / 3.0, 4.0 * DBL_EPSILON, "2D deviator zz");
  }
  sphstab_scene_free(s);
  p.dim = 3;
  s = sphstab_scene_alloc(&p, &st);
  check_int(st, SPHSTAB_OK, "plan 3D");
  sg[0] = DBL_MAX;
  sg[4] = sg[8] = -DBL_MAX;
  dev[0] = 77.0;
  check_int(sphstab_material_from_stress_tensor(s, sg, 0.5, &r0, &K, dev), SPHSTAB_EDOM,
            "3D, diag(DBL_MAX, -DBL_MAX, -DBL_MAX): xx - sigma_iso overflows");
  check_true(dev[0] == 77.0, "nothing written on failure");
  sphstab_scene_free(s);
  test_end();
}

/*
 * Found by make fuzz (tests/fuzz_scene.c): 1D KDK with a viscosity so small
 * that r dt is below the round-off of the cubic's roots (alpha 1e-300 to
 * 1e-20; alpha = 0 was exact) reported a stable scene's decaying
 * oscillations as growing at dt < dt_max: Wendland C2, symmetric form,
 * summation density, Tait, dx 1.116, h/dx 2.8875, dt 0.1116 gave a fastest
 * rate of 4.3e-17 (the fuzzer's scene 3.9e-18) for 0, and a rate > 0 on a
 * third of the modes; PEC the same below its own dt_max (1.1e-116 at alpha
 * 1e-300, dt = dt_max / 2).  |lambda|^2 - 1 came from 2 Re mu + |mu|^2,
 * lambda = 1 + mu, whose round-off (a few eps |mu|^2) beat the damping
 * (of order r dt).  Checked here for KDK (at three dt: the kdk_tiny, mu
 * and lambda forms of kdk.c), PEC and EPEC (at dt_max / 2, which scales
 * as alpha^(1/3)): the verdict STABLE, dt < dt_max, the fastest rate
 * exactly +0 (analysis.h: positive only for dt > dt_max), and the rate at
 * three modes against values derived here in long double, not by the
 * library's forms, from the library's r and s (sphstab_rs: the inputs,
 * not under test):
 *
 *   KDK (the damped pair of lambda^3 - (2 + sigma - 3a/2) lambda^2 +
 *   (1 - 2a) lambda + a/2, a = r dt, sigma = s dt^2): for a <= 1e-9 the
 *   perturbation series about a = 0, where lambda0 = e^{i phi}, cos phi =
 *   1 + sigma / 2, is exactly on the unit circle: ln|lambda| = a Re(l1) +
 *   a^2 Re(l2 - l1^2 / 2) + O(a^3), l1 = lambda1 / lambda0, l2 =
 *   lambda2 / lambda0 from implicit differentiation of the cubic
 *   (truncation a^2 relative, below 1e-18); above, Newton in long double
 *   from that series on the cubic in mu = lambda - 1, ln|lambda| =
 *   log1p(2 Re mu + |mu|^2) / 2 (its round-off, about 1e-19 |mu|^2, is
 *   below 1e-15 of the damping for the a >= 2e-6 used);
 *   PEC (lambda^2 - (1 + 3z/2) lambda + z/2, z = dt omega, omega = -r/2 +
 *   i sqrt(-s - r^2/4)): for |z|^2 <= 1e-6 |lambda|^2 - 1 as the series in
 *   x = Re z, y = Im z to total degree 8 (from lambda's series 1 + z +
 *   z^2/2 - z^3/4 - z^4/8 + 5z^5/16 - 3z^6/32 - 21z^7/64 + 51z^8/128, its
 *   |.|^2 expanded by sympy; the pure-y terms start at y^4 / 2, the
 *   truncation is y^10 or x y^8, below 1e-18 relative here); above, mu in
 *   long double by the stable quadratic formula and 2 Re mu + |mu|^2
 *   (error about 1e-19 |z|^2 against a damping of order r dt);
 *   EPEC (lambda = 1 + z + z^2 / 2): |lambda|^2 - 1 = 2x + 2x^2 + x^3 +
 *   x y^2 + x^2 y^2 + (x^2 - y^2)^2 / 4, exact, in long double.
 *
 * Tolerance 1e-12 relative: the library's rates are a few eps of the
 * damping (kdk.c, pec.c; against 60-digit roots the worst of 9000 random
 * pairs was 9.4e-14, here 9.5e-16); the references are better than 1e-15.
 * Before the fix 58 of these checks failed: a fastest rate > 0 at alpha <=
 * 1e-20 (KDK) and <= 1e-100 (PEC), rates of the wrong sign or size there,
 * PEC's off by 4.9e-3 at 1e-20, and at 1e-12 by up to 1.4e-5 (KDK) and
 * 2.7e-8 (PEC); EPEC and alpha 0.01 passed.  Where |lambda|^2 - 1 is below DBL_MIN / eps (PEC
 * and EPEC at alpha 1e-300: r dt ~ 1e-400) the double result is 0 or a
 * subnormal remnant: only reference <= rate <= 0 is checked.  Alpha 0.01
 * is the moderate case the fix must not move beyond round-off (r dt 1e-3
 * to 2e-3 at dt 0.1116: both sides of kdk.c's 1e-3).
 */
typedef long double complex ld_cplx;

/* KDK's damped-pair rate ln|lambda| / dt at (r, s, dt), by the method
 * above. */
static long double kdk_reference(double rd, double sd, double dtd)
{
  long double r = (long double)rd, s = (long double)sd, dt = (long double)dtd, a = r * dt, sg = s * dt * dt, c = 1 + sg / 2, sn = sqrtl(-sg * (1 + sg / 4));
  ld_cplx l0 = c + sn * (ld_cplx)I, pl, pa, pll, pla, l1, l2, x;
  int i;
  pl = 3 * l0 * l0 - 2 * (2 + sg) * l0 + 1;
  pa = 1.5L * l0 * l0 - 2 * l0 + 0.5L;
  pll = 6 * l0 - 2 * (2 + sg);
  pla = 3 * l0 - 2;
  l1 = -pa / pl;
  l2 = -(0.5L * pll * l1 * l1 + pla * l1) / pl;
  if (a <= 1e-9L)
    return r * (creall(l1 / l0) + a * creall(l2 / l0 - 0.5L * (l1 / l0) * (l1 / l0)));
  /* mu = lambda - 1 from lambda0 - 1 = sigma / 2 + i sin(phi) and the
   * series: Newton on the cubic in mu (lambda = 1 + mu substituted),
   * mu^3 + (1 - sigma + 3a/2) mu^2 + (a - 2 sigma) mu - sigma. */
  x = sg / 2 + sn * (ld_cplx)I + a * l1 + a * a * l2;
  for (i = 0; i < 60; i++) {
    ld_cplx f = ((x + (1 - sg + 1.5L * a)) * x + (a - 2 * sg)) * x - sg;
    ld_cplx df = (3 * x + 2 * (1 - sg + 1.5L * a)) * x + (a - 2 * sg);
    x -= f / df;
  }
  return log1pl(2 * creall(x) + cabsl(x) * cabsl(x)) / (2 * dt);
}

/* |lambda|^2 - 1 of PEC's root near 1 (which = 0) or of EPEC's root
 * (which = 1) at (r, s, dt), by the method above. */
static long double fpoly_reference_q(int which, double rd, double sd, double dtd)
{
  long double r = (long double)rd, s = (long double)sd, dt = (long double)dtd;
  ld_cplx z = dt * (-r / 2 + sqrtl(-s - r * r / 4) * (ld_cplx)I), w, mu;
  long double x = creall(z), y = cimagl(z), x2 = x * x, y2 = y * y;
  if (which == 1)
    return 2 * x + 2 * x2 + x2 * x + x * y2 + x2 * y2 + (x2 - y2) * (x2 - y2) / 4;
  if (x2 + y2 <= 1e-6L) {
    long double y4 = y2 * y2, x3 = x2 * x;
    return 2 * x + 2 * x2 + x3 / 2 - x2 * x2 / 2 + x3 * x2 / 8 + 3 * x3 * x3 / 8 -
           15 * x3 * x2 * x2 / 32 - 3 * x2 * x2 * x2 * x2 / 32 + y4 / 2 + y4 * y2 + 49 * y4 * y4 / 32 +
           x * (2.5L * y2 + 29 * y4 / 8 + 89 * y4 * y2 / 32) + x2 * (2 * y2 - 45 * y4 / 8 - 123 * y4 * y2 / 4) +
           x3 * (-25 * y2 / 4 - 749 * y4 / 32) + x2 * x2 * (-y2 / 4 + 909 * y4 / 16) + x3 * x2 * 491 * y2 / 32 -
           13 * x3 * x3 * y2;
  }
  w = 1 - 1.5L * z;
  mu = 2 * z / (w + csqrtl(w * w + 4 * z));
  return 2 * creall(mu) + cabsl(mu) * cabsl(mu);
}

static void test_tiny_viscosity(void)
{
  static const double alphas[] = {1e-300, 1e-100, 1e-20, 1e-12, 0.01};
  static const double theta[] = {0.547, 1.5, 2.9};
  static const sphstab_integrator ig[] = {SPHSTAB_INTEGRATOR_KDK, SPHSTAB_INTEGRATOR_PEC,
                                          SPHSTAB_INTEGRATOR_EPEC};
  static const char *const name[] = {"kdk", "pec", "epec"};
  sphstab_params p;
  sphstab_scene *s;
  sphstab_verdict v;
  double dtm, dts[3], th, rate, got, r, sv;
  size_t a, g, t, j, nd;
  int st;
  test_begin("a tiny viscosity: a stable scene's fastest rate is 0, KDK, PEC and EPEC (fuzzer)");
  for (g = 0; g < 3; g++)
    for (a = 0; a < sizeof alphas / sizeof alphas[0]; a++) {
      sphstab_params_init(&p);
      p.kernel = sphstab_kernel_find("wendland-c2");
      p.form = SPHSTAB_FORM_SYMMETRIC;
      p.density = SPHSTAB_DENSITY_SUMMATION;
      p.eos = SPHSTAB_EOS_TAIT;
      p.dx = 1.116;
      p.h = 2.8875 * p.dx;
      p.mass = 1.37;
      p.bulk_modulus = 2.385;
      p.rho0 = 1.0;
      p.alpha = alphas[a];
      p.epsilon = 0.01;
      p.integrator = ig[g];
      p.dt = 0.1116;
      s = sphstab_scene_alloc(&p, &st);
      dtm = -1.0;
      st = s != NULL ? sphstab_dt_max(s, &dtm) : st;
      check_true(s != NULL && st == SPHSTAB_OK && dtm > 0, "%s alpha %g: dt_max %g (status %d)",
                 name[g], alphas[a], dtm, st);
      sphstab_scene_free(s);
      if (!(dtm > 0))
        continue;
      nd = 1;
      dts[0] = 0.5 * dtm;
      if (g == 0) {
        dts[1] = 0.1116; /* the fuzzer's: mu form (|s| dt^2 up to 0.1) */
        dts[2] = 1e-4;   /* kdk_tiny (|s| dt^2 below 1e-6); dt_max / 2 is the lambda form */
        nd = 3;
      }
      for (j = 0; j < nd; j++) {
        p.dt = dts[j];
        s = sphstab_scene_alloc(&p, &st);
        if (s == NULL) {
          check_true(0, "%s alpha %g dt %g: plan %d", name[g], alphas[a], p.dt, st);
          continue;
        }
        st = sphstab_stability(s, &v, &dtm);
        check_true(st == SPHSTAB_OK && v == SPHSTAB_STABLE && p.dt < dtm,
                   "%s alpha %g dt %g: stable (%d, status %d), dt < dt_max %g", name[g], alphas[a],
                   p.dt, (int)v, st, dtm);
        th = rate = -1.0;
        st = sphstab_max_growth(s, &th, &rate);
        check_true(st == SPHSTAB_OK && rate == 0.0 && !signbit(rate),
                   "%s alpha %g dt %g: fastest rate %g at theta %g (status %d), want +0", name[g],
                   alphas[a], p.dt, rate, th, st);
        for (t = 0; t < sizeof theta / sizeof theta[0]; t++) {
          long double want, q = 0;
          got = 1.0;
          if (sphstab_rs(s, theta[t], &r, &sv) != SPHSTAB_OK ||
              sphstab_growth_rate(s, theta[t], &got) != SPHSTAB_OK) {
            check_true(0, "%s alpha %g theta %g: status", name[g], alphas[a], theta[t]);
            continue;
          }
          if (g == 0) {
            want = kdk_reference(r, sv, p.dt);
          } else {
            q = fpoly_reference_q(g == 2, r, sv, p.dt);
            want = log1pl(q) / (2 * (long double)p.dt);
          }
          if (g != 0 && fabsl(q) < (long double)(DBL_MIN / DBL_EPSILON))
            check_true(got <= 0.0 && got >= (double)want * (1.0 + 1e-12),
                       "%s alpha %g theta %g: rate %g in [%Lg, 0] (|lambda|^2 - 1 below DBL_MIN / eps)",
                       name[g], alphas[a], theta[t], got, want);
          else
            check_rel(got, (double)want, 1e-12, "%s alpha %g dt %g theta %g: rate", name[g], alphas[a],
                      p.dt, theta[t]);
        }
        sphstab_scene_free(s);
      }
    }
  test_end();
}

int main(void)
{
  test_narrow_bands();
  test_shell_limit();
  test_overflow_rejected();
  test_zero_rate_sign();
  test_unrepresentable_scalars();
  test_phase_first_bounds();
  test_materials_bits();
  test_stress_tensor_overflow();
  test_tiny_viscosity();
  return check_summary();
}
