/* test_edges_analysis.c: the analysis at the edges of the representable range: each case of the reliability review, and one verdict at large h/dx. */
#include <stdlib.h>

#include "check.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * Every case here gave a silent wrong answer or a self-contradiction
 * before the scene computed in its own units (lib/plan/scene.c) and the roots
 * handled every dt (lib/analysis/amplify.c).  Expected values are the unscaled
 * scene's, scaled by hand: the analysis is invariant under a change of
 * units, so the verdict is the same and s scales as 1/time^2.
 */

/* The default scene scaled by L: dx = h = mass = L, dt = 0.1 L (rho = m/dx
 * = 1, c = 1: s scales as 1/L^2, rates as 1/L). */
static void test_scaled_default(void)
{
  static const double Ls[] = {1e110, 1e-120, 1e150, 1e-150, 3.7e77};
  sphstab_params p;
  sphstab_scene *s0, *s;
  sphstab_verdict v0, v;
  double r0, sv0, th0, g0, dt0, r, sv, th, g, dtm;
  size_t i;
  test_begin("the default scene scaled by L = 1e-150..1e150 keeps its verdict and scaled answers");
  sphstab_params_init(&p);
  s0 = scene_or_exit(&p);
  sphstab_stability(s0, &v0, &dt0);
  sphstab_rs(s0, M_PI, &r0, &sv0);
  sphstab_max_growth(s0, &th0, &g0);
  for (i = 0; i < sizeof Ls / sizeof Ls[0]; i++) {
    double L = Ls[i];
    sphstab_params_init(&p);
    p.dx = p.h = p.mass = L;
    p.dt = 0.1 * L;
    s = scene_or_exit(&p);
    check_int(sphstab_stability(s, &v, &dtm), SPHSTAB_OK, "L = %g: stability", L);
    check_int((int)v, (int)v0, "L = %g: verdict", L);
    check_true(dtm == 0.0 && dt0 == 0.0, "L = %g: dt_max 0 (unstable)", L);
    check_int(sphstab_rs(s, M_PI, &r, &sv), SPHSTAB_OK, "L = %g: rs", L);
    /* s(pi) = 4e-222 at L = 1e110: representable, not 0. */
    check_rel(sv * L * L, sv0, 8 * DBL_EPSILON, "L = %g: s(pi) L^2", L);
    check_int(sphstab_max_growth(s, &th, &g), SPHSTAB_OK, "L = %g: max_growth", L);
    check_rel(th, th0, 1e-6, "L = %g: fastest theta", L);
    check_rel(g * L, g0, 1e-9, "L = %g: fastest rate L", L);
    sphstab_scene_free(s);
  }
  sphstab_scene_free(s0);
  test_end();
}

/* Tiny dt: the rate per unit time tends to the semi-discrete one,
 * sqrt(s(pi)) = 0.2 exactly for the default scene (r = 0, s(pi) = 0.04):
 * ln|lambda| / dt = sqrt(s) + s dt / 2 + O(dt^2), so at dt <= 1e-10 the
 * rate is 0.2 to 1e-11 and at dt <= 1e-160 to a few eps.  (Before: 0 at
 * dt <= 1e-170, 0.200048 at 1e-160.) */
static void test_tiny_dt(void)
{
  static const double dts[] = {1e-10, 1e-100, 1e-160, 1e-170, 1e-200, 1e-290, 1e-300};
  sphstab_params p;
  size_t i;
  test_begin("tiny dt: growth rate, max_growth and semi-discrete rate of a growing mode");
  for (i = 0; i < sizeof dts / sizeof dts[0]; i++) {
    sphstab_scene *s;
    double g, th, gm, f, tol = dts[i] > 1e-20 ? 1e-10 : 8 * DBL_EPSILON;
    sphstab_params_init(&p);
    p.dt = dts[i];
    s = scene_or_exit(&p);
    check_int(sphstab_growth_rate(s, M_PI, &g), SPHSTAB_OK, "dt %g: rate", dts[i]);
    check_rel(g, 0.2, tol, "dt %g: rate at pi = sqrt(s)", dts[i]);
    check_int(sphstab_max_growth(s, &th, &gm), SPHSTAB_OK, "dt %g: max_growth", dts[i]);
    check_rel(gm, 0.2, tol, "dt %g: max_growth", dts[i]);
    check_int(sphstab_growth_semidiscrete(s, M_PI, &g), SPHSTAB_OK, "semi");
    check_rel(g, 0.2, 8 * DBL_EPSILON, "dt %g: semi-discrete", dts[i]);
    /* The factor |lambda| = 1 + 0.2 dt rounds to 1 below dt ~ 1e-16. */
    check_int(sphstab_growth_factor(s, M_PI, &f), SPHSTAB_OK, "factor");
    check_rel(f, 1.0 + 0.2 * dts[i], 4 * DBL_EPSILON, "dt %g: growth factor", dts[i]);
    sphstab_scene_free(s);
  }
  test_end();
}

/* Huge dt: |lambda| ~ s dt^2 and the rate ln(s dt^2) / dt to leading
 * order (relative corrections of order 1/(s dt^2)); the growth factor
 * itself overflows at dt = 1e160 (4e318) and is a status. */
static void test_huge_dt(void)
{
  static const double dts[] = {1e80, 1e150, 1e160, 1e250};
  sphstab_params p;
  size_t i;
  test_begin("huge dt: the rate ln|lambda| / dt is computed; an unrepresentable factor is EDOM");
  for (i = 0; i < sizeof dts / sizeof dts[0]; i++) {
    sphstab_scene *s;
    double g, f, want = log(0.04) / dts[i] + 2.0 * log(dts[i]) / dts[i];
    sphstab_params_init(&p);
    p.dt = dts[i];
    s = scene_or_exit(&p);
    check_int(sphstab_growth_rate(s, M_PI, &g), SPHSTAB_OK, "dt %g: rate", dts[i]);
    check_rel(g, want, 1e-12, "dt %g: rate = ln(s dt^2) / dt", dts[i]);
    check_int(sphstab_growth_factor(s, M_PI, &f), 0.04 * dts[i] * dts[i] < DBL_MAX ? SPHSTAB_OK
                                                                                     : SPHSTAB_EDOM,
              "dt %g: factor", dts[i]);
    sphstab_scene_free(s);
  }
  test_end();
}

/* The semi-discrete rate without r^2: K = 1e300, alpha = 1e10,
 * dt = 1e-200 (r = 2e160, r^2 overflows).  Exact: with s(pi) > 0 the rate
 * is 2 s / (r + sqrt(r^2 + 4 s)) = s / r (1 - s / r^2 + ...), here s / r
 * to 1e-300; s and r come from sphstab_rs. */
static void test_semidiscrete_overflow(void)
{
  sphstab_params p;
  sphstab_scene *s;
  double r, sv, g;
  test_begin("semi-discrete rate when r^2 overflows (K = 1e300, alpha = 1e10)");
  sphstab_params_init(&p);
  p.bulk_modulus = 1e300;
  p.alpha = 1e10;
  p.dt = 1e-200;
  s = scene_or_exit(&p);
  check_int(sphstab_rs(s, M_PI, &r, &sv), SPHSTAB_OK, "rs");
  check_true(r > 1e155 && sv > 0, "r = %g, s = %g", r, sv);
  check_int(sphstab_growth_semidiscrete(s, M_PI, &g), SPHSTAB_OK, "semi-discrete");
  check_rel(g, sv / r, 4 * DBL_EPSILON, "semi-discrete = s / r");
  sphstab_scene_free(s);
  test_end();
}

/* One verdict: at large h/dx the round-off bound of s varies with theta,
 * and the verdict once tested only the theta maximising s / (1 - cos):
 * cubic at h/dx = 2048.4 was MARGINAL with dt_max = 0 and a positive
 * max_growth.  Now: unstable iff dt_max = 0 iff a mode has s above its
 * bound; max_growth > 0 when unstable; and when not, positive only above
 * dt_max. */
static void test_one_verdict(int tier)
{
  static const struct {
    const char *kernel;
    double hdx, strain;
  } v[] = {{"cubic", 2048.4, -0.01},      {"quartic", 403.7, -0.002}, {"quintic", 207.9, 0.03},
           {"wendland-c2", 321.1, -0.01}, {"gaussian", 155.3, 0.02},  {"quadratic", 324.37, 0.01},
           {"cubic", 511.3, 0.01}};
  /* The first case, the one of the review, costs about 2 s (4096 shells):
   * --full (make check-deep) runs it, make test and the quick run
   * (valgrind) the smaller ones, the same rule at 162 to 1022 shells. */
  size_t i, n = sizeof v / sizeof v[0], v0 = tier == CHECK_FULL ? 0 : 1;
  test_begin("one verdict at large h/dx: verdict, dt_max and max_growth agree");
  for (i = v0; i < n; i++) {
    sphstab_params p;
    sphstab_scene *s;
    sphstab_verdict vd;
    double dtm, th, g;
    sphstab_params_init(&p);
    p.kernel = sphstab_kernel_find(v[i].kernel);
    p.h = v[i].hdx;
    p.rho0 = 1.0 - v[i].strain; /* rho = m/dx = 1 */
    s = scene_or_exit(&p);
    check_int(sphstab_stability(s, &vd, &dtm), SPHSTAB_OK, "%s %g: stability", v[i].kernel, v[i].hdx);
    check_int(sphstab_max_growth(s, &th, &g), SPHSTAB_OK, "%s %g: max_growth", v[i].kernel, v[i].hdx);
    check_true((vd == SPHSTAB_UNSTABLE) == (dtm == 0.0), "%s %g: unstable (%d) iff dt_max %g = 0",
               v[i].kernel, v[i].hdx, (int)vd, dtm);
    if (vd == SPHSTAB_UNSTABLE) {
      check_true(g > 0, "%s %g: unstable and max_growth %g > 0", v[i].kernel, v[i].hdx, g);
    } else {
      check_true((g > 0) == (p.dt > dtm), "%s %g: growth %g > 0 iff dt %g > dt_max %g", v[i].kernel,
                 v[i].hdx, g, p.dt, dtm);
    }
    if (i == 0)
      check_int((int)vd, SPHSTAB_UNSTABLE, "cubic 2048.4 in tension: unstable");
    sphstab_scene_free(s);
  }
  test_end();
}

/* The edge rule does not depend on how kappa h/dx rounds: quadratic
 * (f'' = 3/8 up to the edge, so the edge shell's half weight shows in s),
 * h = 2.5 dx computed for several dx: kappa h/dx is 5 to within an ulp
 * either way, and s(pi) equals that of dx = 1, h = 2.5 (exactly 5) up to
 * the scaling of the units. */
static void test_edge_rounding(void)
{
  static const double dxs[] = {6.364899088106351, 0.1, 0.3, 7.0 / 3.0, 1.1};
  sphstab_params p;
  sphstab_scene *s;
  double r, sv0, sv;
  size_t i;
  test_begin("edge shell: the quadratic at h = 2.5 dx whatever the rounding of h/dx");
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find("quadratic");
  p.h = 2.5;
  s = scene_or_exit(&p);
  sphstab_rs(s, M_PI, &r, &sv0);
  check_int((int)sphstab_scene_shells(s), 5, "5 shells at h/dx = 2.5");
  sphstab_scene_free(s);
  for (i = 0; i < sizeof dxs / sizeof dxs[0]; i++) {
    double dx = dxs[i];
    sphstab_params_init(&p);
    p.kernel = sphstab_kernel_find("quadratic");
    p.dx = dx;
    p.h = 2.5 * dx;
    p.mass = dx; /* rho = m/dx = 1 as before */
    p.dt = 0.1 * dx;
    s = scene_or_exit(&p);
    check_int((int)sphstab_scene_shells(s), 5, "dx %.17g: 5 shells", dx);
    sphstab_rs(s, M_PI, &r, &sv);
    check_rel(sv * dx * dx, sv0, 16 * DBL_EPSILON, "dx %.17g (kappa h/dx = %.17g): s(pi) dx^2", dx,
              2.0 * (p.h / p.dx));
    check_rel(sphstab_odd_w2_sum(p.kernel, p.h / p.dx), sphstab_odd_w2_sum(p.kernel, 2.5),
              4 * DBL_EPSILON, "odd_w2_sum");
    sphstab_scene_free(s);
  }
  test_end();
}

/* A neutral mode reports a rate of +0, never -0. */
static void test_no_negative_zero(void)
{
  sphstab_params p;
  sphstab_scene *s;
  double g, c;
  size_t ik;
  test_begin("growth rates and criteria of neutral modes are +0");
  for (ik = 0; ik < sphstab_kernel_count(); ik++) {
    sphstab_params_init(&p);
    p.kernel = sphstab_kernel_get(ik);
    p.rho0 = 1.0; /* zero stress: s_K = 0 */
    p.form = SPHSTAB_FORM_DIFFERENCE;
    s = scene_or_exit(&p);
    sphstab_growth_rate(s, M_PI, &g);
    check_true(g == 0 && !signbit(g), "%s: rate(pi) = %g is +0", sphstab_kernel_name(p.kernel), g);
    sphstab_growth_semidiscrete(s, M_PI, &g);
    check_true(!signbit(g), "%s: semi-discrete rate(pi) is not -0", sphstab_kernel_name(p.kernel));
    sphstab_criterion(s, &c);
    check_true(c == 0 && !signbit(c), "%s: criterion is +0", sphstab_kernel_name(p.kernel));
    sphstab_scene_free(s);
  }
  test_end();
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv);
  test_scaled_default();
  test_tiny_dt();
  test_huge_dt();
  test_semidiscrete_overflow();
  test_one_verdict(tier);
  test_edge_rounding();
  test_no_negative_zero();
  return check_summary();
}
