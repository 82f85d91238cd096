/* test_map_cell.c: the map cells of sphstab/map.h against long-double oracles and closed forms. */
#include <pthread.h>
#include <stdlib.h>

#include "check.h"
#include "oracle.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * What is independent of the code under test:
 *   - "stable at this dt" and "unstable at this time step" are checked by
 *     the long-double oracle of tests/oracle.h (r, s straight from the
 *     formulas, plain roots): no mode grows on a 512-point theta grid
 *     (ln|lambda| <= STABLE_TOL, or MARGINAL_TOL where a mode is neutral to
 *     round-off: |lambda| - 1 ~ sqrt(|s|) dt with s ~ 1e-17 from the
 *     rounding of the shell values), or the cell's fastest mode grows
 *     (ln|lambda| > GROWS_TOL);
 *   - a single mode's dt limit by the oracle's |lambda| at 1 -/+ 1e-6 of it;
 *   - the criterion's sign by the paper's closed form for the cubic
 *     (Sigma(h/dx), section 14 of docs/theory.md), which is 0 on
 *     1.5 <= h/dx <= 2.5, and by the long-double odd-shell sum elsewhere
 *     (where it is clearly away from 0: 1e-9 of its absolute sum);
 *   - the stress conversion by its round trip through a planned scene
 *     (sphstab_scene_stress and _sound_speed must give T and c back);
 *   - the long-wave speed by the closed form c sqrt(-2 sum_j j W'(j dx))
 *     (dx = m = 1, neighbour density, zero stress; the continuum value of
 *     the sum is -1/2, so the speed is c for a consistent scheme).
 * What wraps a search is compared with the search itself: bit for bit
 * (the same path).
 */

#define STABLE_TOL 1e-12
#define MARGINAL_TOL 1e-7
#define GROWS_TOL 1e-12
#define NGRID 512

static const double hdxs[] = {0.9, 1.2, 1.3, 1.7, 2.2, 2.6};
static const double strains[] = {0.03, 0.02, -0.01, 0.0, 0.05, -0.04};

static sphstab_params base(size_t k, int form, int density, double alpha, double hdx)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_get(k);
  p.h = hdx;
  p.form = (sphstab_form)form;
  p.density = (sphstab_density)density;
  p.alpha = alpha;
  p.epsilon = 0.01;
  return p;
}

/* A scene of p at strain with time step cfl h / c; *rho, *c. */
static sphstab_scene *stressed(sphstab_params p, double strain, double cfl, double *c)
{
  sphstab_scene *sc = scene_or_exit(&p);
  p.rho0 = sphstab_scene_density(sc) * (1.0 - strain);
  sphstab_scene_free(sc);
  sc = scene_or_exit(&p);
  *c = sphstab_scene_sound_speed(sc);
  p.dt = cfl * p.h / *c;
  check_int(sphstab_scene_set_params(sc, &p), SPHSTAB_OK, "set dt");
  return sc;
}

/* The oracle's ln|lambda_max| at theta (continuity adds the root 1). */
static double oracle_ln(const sphstab_params *p, double theta)
{
  long double r, s, l;
  oracle_rs(p, (long double)theta, &r, &s);
  l = oracle_lnmax(r, s, (long double)p->dt);
  if (p->density == SPHSTAB_DENSITY_CONTINUITY && l < 0)
    l = 0;
  return (double)l;
}

static double oracle_ln_max(const sphstab_params *p)
{
  double m = -1e300;
  int i;
  for (i = 1; i <= NGRID; i++) {
    double l = oracle_ln(p, M_PI * (double)i / NGRID);
    m = l > m ? l : m;
  }
  return m;
}

/* Every mode: the verdict at dt against the oracle, and the wrapped searches bit for bit. */
static void check_every_mode(const sphstab_params *p0, double strain, double cfl)
{
  sphstab_params p;
  sphstab_cell c;
  sphstab_verdict v;
  double dt, th, rate, crit, cs;
  sphstab_cell again;
  sphstab_scene *sc = stressed(*p0, strain, cfl, &cs), *fresh = stressed(*p0, strain, cfl, &cs);
  sphstab_scene_get_params(sc, &p);
  check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &c), SPHSTAB_OK, "cell_eval");
  /* The searches of a scene of its own (sc keeps the cell's answers). */
  check_int(sphstab_stability(fresh, &v, &dt), SPHSTAB_OK, "stability");
  check_int(sphstab_max_growth(fresh, &th, &rate), SPHSTAB_OK, "max_growth");
  check_int(sphstab_criterion(fresh, &crit), SPHSTAB_OK, "criterion");
  check_true(c.computed == SPHSTAB_CELL_ALL, "computed %u", c.computed);
  check_true(c.scene_verdict == v && c.dt_max == dt && c.rate == rate && c.theta[0] == th &&
                 c.criterion == crit && c.theta[1] == 0.0 && c.theta[2] == 0.0,
             "h/dx %g strain %g: the cell differs from the searches", p.h, strain);
  /* Asked again, from the answers the scene kept: the same cell. */
  check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &again), SPHSTAB_OK, "cell_eval again");
  check_true(again.computed == c.computed && again.verdict == c.verdict &&
                 again.scene_verdict == c.scene_verdict &&
                 memcmp(&again.dt_max, &c.dt_max, sizeof c.dt_max) == 0 &&
                 memcmp(&again.criterion, &c.criterion, sizeof c.criterion) == 0 &&
                 again.criterion_sign == c.criterion_sign &&
                 memcmp(again.theta, c.theta, sizeof c.theta) == 0 &&
                 memcmp(&again.rate, &c.rate, sizeof c.rate) == 0 &&
                 again.boundary_grows == c.boundary_grows,
             "h/dx %g strain %g: the same cell asked again", p.h, strain);
  sphstab_scene_free(fresh);
  if (v == SPHSTAB_UNSTABLE) {
    check_int((int)c.verdict, SPHSTAB_CELL_UNSTABLE, "h/dx %g strain %g: unstable", p.h, strain);
    check_true(oracle_ln(&p, c.theta[0]) > GROWS_TOL,
               "h/dx %g strain %g: the fastest mode "
               "%.17g does not grow in the oracle",
               p.h, strain, c.theta[0]);
  } else if (p.dt > dt) {
    check_int((int)c.verdict, SPHSTAB_CELL_UNSTABLE_DT, "h/dx %g strain %g cfl %g: dt > dt_max",
              p.h, strain, cfl);
    check_true(c.rate > 0.0 && oracle_ln(&p, c.theta[0]) > GROWS_TOL,
               "h/dx %g strain %g cfl %g: unstable at this dt, but the oracle's mode %.17g does "
               "not grow",
               p.h, strain, cfl, c.theta[0]);
  } else {
    double tol = v == SPHSTAB_MARGINAL ? MARGINAL_TOL : STABLE_TOL;
    check_int((int)c.verdict, v == SPHSTAB_MARGINAL ? SPHSTAB_CELL_MARGINAL : SPHSTAB_CELL_STABLE,
              "h/dx %g strain %g cfl %g: dt <= dt_max", p.h, strain, cfl);
    check_true(oracle_ln_max(&p) <= tol * p.dt,
               "h/dx %g strain %g cfl %g: stable at this dt, "
               "but a mode grows in the oracle",
               p.h, strain, cfl);
  }
  sphstab_scene_free(sc);
}

static void test_every_mode(void)
{
  size_t k, i;
  int form, density, a;
  test_begin("cell_eval, every mode: the verdict at dt against the oracle (every kernel, form, "
             "estimator)");
  for (k = 0; k < sphstab_kernel_count(); k++)
    for (form = 0; form < 4; form++)
      for (density = 0; density < 3; density++)
        for (a = 0; a < 2; a++)
          for (i = 0; i < sizeof hdxs / sizeof hdxs[0]; i++) {
            sphstab_params p = base(k, form, density, 0.4 * a, hdxs[i]);
            /* A small dt, then one above most limits (c dt/h = 5). */
            check_every_mode(&p, strains[i], 0.1);
            check_every_mode(&p, strains[i], 5.0);
          }
  test_end();
}

/* The regression of the map's --cfl 5: the paper's scheme in compression
 * (cubic, h = 1.2 dx, strain +0.02) has c dt_max / h below 5, so at
 * c dt/h = 5 the verdict is "unstable at this time step". */
static void test_cfl5(void)
{
  sphstab_params p = base(0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 0.0, 1.2);
  sphstab_cell c;
  double cs;
  sphstab_scene *sc;
  test_begin("cell_eval: c dt/h = 5 above dt_max is unstable at this time step, not stable");
  sc = stressed(p, 0.02, 5.0, &cs);
  check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_VERDICT, &c), SPHSTAB_OK, "cell_eval");
  check_true(c.scene_verdict == SPHSTAB_STABLE && c.dt_max * cs / 1.2 < 5.0,
             "the scene is stable with c dt_max / h = %g < 5", c.dt_max * cs / 1.2);
  check_int((int)c.verdict, SPHSTAB_CELL_UNSTABLE_DT, "verdict at c dt/h = 5");
  check_true(c.computed == (SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_DT_MAX), "computed %u", c.computed);
  sphstab_scene_free(sc);
  sc = stressed(p, 0.02, 0.1, &cs);
  check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_VERDICT, &c), SPHSTAB_OK, "cell_eval");
  check_int((int)c.verdict, SPHSTAB_CELL_STABLE, "verdict at c dt/h = 0.1");
  sphstab_scene_free(sc);
  test_end();
}

/* Sigma(eta) of the cubic (docs/theory.md section 14): sum over odd j < 2 eta of f''(j/eta). */
static double cubic_sigma(double eta)
{
  if (eta <= 1.0)
    return 3.0 - 1.5 / eta;
  if (eta <= 1.5)
    return -3.0 + 4.5 / eta;
  if (eta <= 2.5)
    return 0.0;
  return 3.0 - 7.5 / eta;
}

static void test_criterion_sign(void)
{
  size_t k;
  int i, form;
  test_begin("cell_eval: the criterion's sign against the cubic's closed form and the "
             "long-double odd-shell sum");
  for (k = 0; k < sphstab_kernel_count(); k++)
    for (form = 0; form < 3; form++)
      for (i = 0; i <= 60; i++) {
        double hdx = 0.8 + 0.04 * i, strain = i % 2 ? -0.013 : 0.021, cs;
        sphstab_params p = base(k, form, SPHSTAB_DENSITY_NEIGHBOUR, 0.0, hdx);
        sphstab_scene *sc = stressed(p, strain, 0.1, &cs);
        sphstab_cell c;
        long double sum = 0, abs = 0;
        int j, n = oracle_shells(&p), want;
        check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_CRITERION, &c), SPHSTAB_OK, "eval");
        check_true(c.computed == SPHSTAB_CELL_CRITERION, "computed %u", c.computed);
        for (j = 1; j <= n; j += 2) {
          long double w2 = oracle_w(&p, 2, j);
          sum += w2;
          abs += fabsl(w2);
        }
        /* T = -K strain > 0 in tension; c_T = 1, 2 for paper, asymmetric and symmetric. */
        if (k == 0 && hdx >= 1.5 - 1e-12 && hdx <= 2.5 + 1e-12) {
          check_int(c.criterion_sign, 0, "cubic h/dx %g: the band of Sigma = 0", hdx);
        } else if (k == 0) {
          want = (-strain * cubic_sigma(hdx) > 0) - (-strain * cubic_sigma(hdx) < 0);
          check_int(c.criterion_sign, want, "cubic h/dx %g strain %g", hdx, strain);
        } else if (fabsl(sum) > 1e-9L * abs) {
          long double t = -(long double)strain * sum;
          want = (t > 0) - (t < 0);
          check_int(c.criterion_sign, want, "%s h/dx %g strain %g: sum %Lg",
                    sphstab_kernel_name(p.kernel), hdx, strain, sum);
        }
        sphstab_scene_free(sc);
      }
  test_end();
}

/* One mode: verdict by the oracle's s, dt limit by the oracle's |lambda| on either side. */
static void test_one_mode(void)
{
  size_t k;
  int density, i, a;
  test_begin("cell_eval, one mode: sign of s, dt limit against the oracle; the 1D theta "
             "reduction");
  for (k = 0; k < sphstab_kernel_count(); k++)
    for (density = 0; density < 3; density++)
      for (a = 0; a < 2; a++)
        for (i = 1; i <= 12; i++) {
          double theta = M_PI * (double)i / 12.0, cs, alt[3];
          sphstab_params p = base(k, SPHSTAB_FORM_PAPER, density, 0.3 * a, 1.35);
          sphstab_scene *sc = stressed(p, i % 2 ? -0.02 : 0.03, 0.1, &cs);
          sphstab_cell c, c2, c3;
          long double r, s;
          double lo, hi;
          sphstab_scene_get_params(sc, &p);
          check_int(sphstab_cell_eval(sc, &theta, SPHSTAB_CELL_ALL, &c), SPHSTAB_OK, "eval");
          oracle_rs(&p, (long double)theta, &r, &s);
          if (fabsl(s) > 1e-9L) {
            check_int((int)c.scene_verdict, s > 0 ? SPHSTAB_UNSTABLE : SPHSTAB_STABLE,
                      "%s theta %g: the oracle's s = %Lg", sphstab_kernel_name(p.kernel), theta, s);
          }
          if (c.scene_verdict == SPHSTAB_STABLE && isfinite(c.dt_max)) {
            p.dt = c.dt_max * (1.0 - 1e-6);
            lo = oracle_ln(&p, theta);
            p.dt = c.dt_max * (1.0 + 1e-6);
            hi = oracle_ln(&p, theta);
            check_true(lo <= STABLE_TOL && hi > GROWS_TOL,
                       "%s theta %g: ln|lambda| %g below and %g above the mode's dt_max",
                       sphstab_kernel_name(p.kernel), theta, lo, hi);
          }
          check_true(c.theta[0] == theta, "the cell's mode is the one asked for");
          /* -theta and theta + 2 pi are the same mode. */
          alt[0] = -theta;
          check_int(sphstab_cell_eval(sc, alt, SPHSTAB_CELL_ALL, &c2), SPHSTAB_OK, "eval -theta");
          alt[0] = theta + 2.0 * M_PI;
          check_int(sphstab_cell_eval(sc, alt, SPHSTAB_CELL_ALL, &c3), SPHSTAB_OK, "eval +2pi");
          check_true(c2.verdict == c.verdict && c2.dt_max == c.dt_max && c2.rate == c.rate,
                     "theta %g and -theta differ", theta);
          check_true(c3.verdict == c.verdict &&
                         fabs(c3.rate - c.rate) <= 1e-9 * fabs(c.rate) + 1e-15,
                     "theta %g and theta + 2 pi differ: rate %.17g, %.17g", theta, c.rate, c3.rate);
          sphstab_scene_free(sc);
        }
  test_end();
}

/* At theta = pi the cubic's s is zero in theory on 1.5 <= h/dx <= 2.5 (Sigma = 0), and
 * round-off as computed: the mode is marginal by the round-off rule, whatever the strain. */
static void test_pi_band(void)
{
  int i, neutral = 0;
  test_begin("cell_eval at theta = pi: the cubic's band 1.5 <= h/dx <= 2.5 is marginal (s zero "
             "to round-off)");
  for (i = 0; i <= 100; i++) {
    double hdx = 1.5 + 0.01 * i, pi = M_PI, cs, r, s;
    sphstab_params p = base(0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 0.0, hdx);
    sphstab_scene *sc = stressed(p, i % 2 ? -0.07 : 0.09, 0.1, &cs);
    sphstab_cell c;
    check_int(sphstab_cell_eval(sc, &pi, SPHSTAB_CELL_ALL, &c), SPHSTAB_OK, "eval");
    check_int((int)c.scene_verdict, SPHSTAB_MARGINAL, "h/dx %g", hdx);
    check_int((int)c.verdict, SPHSTAB_CELL_MARGINAL, "h/dx %g at c dt/h = 0.1", hdx);
    check_int(c.criterion_sign, 0, "h/dx %g: criterion sign", hdx);
    check_true(isinf(c.dt_max), "h/dx %g: a neutral mode without viscosity has no dt limit", hdx);
    sphstab_rs(sc, M_PI, &r, &s);
    neutral += s != 0.0;
    sphstab_scene_free(sc);
  }
  /* The test means something only if round-off makes some s(pi) nonzero. */
  check_true(neutral > 10, "only %d of 101 cells have s(pi) != 0 as computed", neutral);
  test_end();
}

static void test_mask_and_errors(void)
{
  sphstab_params p = base(0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 0.0, 1.2);
  sphstab_scene *sc = scene_or_exit(&p);
  sphstab_cell c, all, keep;
  double bad[3] = {(double)NAN, 0.0, 0.0}, inf[3] = {(double)INFINITY, 0.0, 0.0};
  unsigned m;
  test_begin("cell_eval: each mask computes its parts only, equal to the full call; bad input");
  check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &all), SPHSTAB_OK, "all");
  for (m = 0; m <= SPHSTAB_CELL_ALL; m++) {
    unsigned want = m | ((m & SPHSTAB_CELL_VERDICT) ? SPHSTAB_CELL_DT_MAX : 0U);
    check_int(sphstab_cell_eval(sc, NULL, m, &c), SPHSTAB_OK, "mask %u", m);
    check_true(c.computed == want, "mask %u: computed %u", m, c.computed);
    if (m & SPHSTAB_CELL_VERDICT)
      check_true(c.verdict == all.verdict, "mask %u: verdict", m);
    if (m & (SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_DT_MAX))
      check_true(c.dt_max == all.dt_max && c.scene_verdict == all.scene_verdict, "mask %u: dt_max",
                 m);
    else
      check_true(c.dt_max == 0.0, "mask %u: dt_max not computed is 0", m);
    if (m & SPHSTAB_CELL_GROWTH)
      check_true(c.rate == all.rate && c.theta[0] == all.theta[0], "mask %u: growth", m);
    if (m & SPHSTAB_CELL_CRITERION)
      check_true(c.criterion == all.criterion && c.criterion_sign == all.criterion_sign,
                 "mask %u: criterion", m);
  }
  memset(&keep, 0x5a, sizeof keep);
  c = keep;
  check_int(sphstab_cell_eval(NULL, NULL, SPHSTAB_CELL_ALL, &c), SPHSTAB_EINVAL, "NULL scene");
  check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, NULL), SPHSTAB_EINVAL, "NULL cell");
  check_int(sphstab_cell_eval(sc, NULL, 0x10U, &c), SPHSTAB_EINVAL, "unknown mask bit");
  check_int(sphstab_cell_eval(sc, bad, SPHSTAB_CELL_ALL, &c), SPHSTAB_EDOM, "NaN theta");
  check_int(sphstab_cell_eval(sc, inf, SPHSTAB_CELL_GROWTH, &c), SPHSTAB_EDOM, "infinite theta");
  check_true(memcmp(&c, &keep, sizeof c) == 0, "the cell is unchanged on failure");
  sphstab_scene_free(sc);
  test_end();
}

static void test_material_from_stress(void)
{
  static const double Ts[] = {0.0137, -0.42, 0.0, 2.5e-3, -7.3e4};
  static const double cs[] = {1.0, 0.317, 2.9, 1e-3, 611.0};
  size_t k, i, j;
  int density;
  test_begin("material_from_stress: the state T, c comes back from the planned scene; EDOM "
             "where no material has it");
  for (k = 0; k < sphstab_kernel_count(); k++)
    for (density = 0; density < 3; density++)
      for (i = 0; i < 5; i++)
        for (j = 0; j < 5; j++) {
          sphstab_params p = base(k, SPHSTAB_FORM_PAPER, density, 0.0, 1.37);
          sphstab_scene *sc = scene_or_exit(&p);
          double rho = sphstab_scene_density(sc), rho0, K, T = Ts[i] * cs[j] * cs[j], cond;
          int st = sphstab_material_from_stress(sc, T, cs[j], &rho0, &K);
          check_int(st, SPHSTAB_OK, "T %g c %g", T, cs[j]);
          check_int(sphstab_scene_set_material(sc, rho0, K), SPHSTAB_OK, "set_material");
          /* K = c^2 rho - T loses (c^2 rho + |T|) / K digits. */
          cond = (cs[j] * cs[j] * rho + fabs(T)) / K;
          check_abs(sphstab_scene_stress(sc), T,
                    16.0 * DBL_EPSILON * cond * (fabs(T) + cs[j] * cs[j] * rho),
                    "stress back (T %g, c %g)", T, cs[j]);
          check_rel(sphstab_scene_sound_speed(sc), cs[j], 16.0 * DBL_EPSILON * cond,
                    "sound speed back (T %g, c %g)", T, cs[j]);
          /* T = c^2 rho and beyond: K <= 0. */
          check_int(sphstab_material_from_stress(sc, cs[j] * cs[j] * rho, cs[j], &rho0, &K),
                    SPHSTAB_EDOM, "T = c^2 rho");
          check_int(sphstab_material_from_stress(sc, 2.0 * cs[j] * cs[j] * rho, cs[j], &rho0, &K),
                    SPHSTAB_EDOM, "T = 2 c^2 rho");
          sphstab_scene_free(sc);
        }
  {
    sphstab_params p = base(0, 0, 0, 0.0, 1.0);
    sphstab_scene *sc = scene_or_exit(&p);
    double rho0 = -1.0, K = -1.0;
    check_int(sphstab_material_from_stress(sc, 0.1, 0.0, &rho0, &K), SPHSTAB_EDOM, "c = 0");
    check_int(sphstab_material_from_stress(sc, 0.1, -1.0, &rho0, &K), SPHSTAB_EDOM, "c < 0");
    check_int(sphstab_material_from_stress(sc, (double)NAN, 1.0, &rho0, &K), SPHSTAB_EDOM, "T NaN");
    check_int(sphstab_material_from_stress(sc, 0.1, (double)INFINITY, &rho0, &K), SPHSTAB_EDOM,
              "c inf");
    check_int(sphstab_material_from_stress(sc, -1e300, 1e300, &rho0, &K), SPHSTAB_EDOM, "overflow");
    check_int(sphstab_material_from_stress(NULL, 0.1, 1.0, &rho0, &K), SPHSTAB_EINVAL,
              "NULL scene");
    check_int(sphstab_material_from_stress(sc, 0.1, 1.0, NULL, &K), SPHSTAB_EINVAL, "NULL rho0");
    check_true(rho0 == -1.0 && K == -1.0, "outputs unchanged on failure");
    sphstab_scene_free(sc);
  }
  test_end();
}

static void test_limits_and_cost(void)
{
  size_t k;
  double x, prev = 0.0;
  int i;
  test_begin("h_over_dx_limit is the largest h/dx a scene accepts; cell_cost grows with h/dx");
  for (k = 0; k < sphstab_kernel_count(); k++) {
    const sphstab_kernel *ker = sphstab_kernel_get(k);
    sphstab_params p = base(k, 0, 0, 0.0, 1.0);
    const char *field = NULL;
    x = sphstab_h_over_dx_limit(ker);
    check_rel(x * sphstab_kernel_support(ker), 4097.0, 2 * DBL_EPSILON, "%s: kappa x limit",
              sphstab_kernel_name(ker));
    p.h = x * (1.0 - 1e-9);
    check_int(sphstab_params_check(&p), SPHSTAB_OK, "%s: just below the limit",
              sphstab_kernel_name(ker));
    p.h = x * (1.0 + 1e-9);
    check_int(sphstab_params_check_field(&p, &field, NULL), SPHSTAB_EDOM, "just above");
    check_true(field != NULL && strcmp(field, "h") == 0, "the field is h");
  }
  check_true(sphstab_h_over_dx_limit(NULL) == 2048.5, "NULL is the cubic: 4097 / 2");
  for (i = 0; i < 40; i++) {
    sphstab_params p = base(0, 0, 0, 0.0, 0.6 + 50.0 * i);
    double plan, cell, plan1, cell1, th = 1.0;
    check_int(sphstab_cell_cost(&p, NULL, SPHSTAB_CELL_ALL, &plan, &cell), SPHSTAB_OK, "cost");
    check_int(sphstab_cell_cost(&p, &th, SPHSTAB_CELL_ALL, &plan1, &cell1), SPHSTAB_OK, "cost 1");
    check_true(plan > 0.0 && cell > prev && cell1 < cell && plan1 == plan,
               "h/dx %g: plan %g, cell %g (one mode %g)", p.h, plan, cell, cell1);
    prev = cell;
  }
  {
    sphstab_params p = base(0, 0, 0, 0.0, 1.0);
    double plan;
    p.dt = 0.0;
    check_int(sphstab_cell_cost(&p, NULL, SPHSTAB_CELL_ALL, &plan, NULL), SPHSTAB_OK,
              "dt = 0 is ignored");
    p.h = 3000.0;
    check_int(sphstab_cell_cost(&p, NULL, SPHSTAB_CELL_ALL, &plan, NULL), SPHSTAB_EDOM,
              "h/dx too large");
    check_int(sphstab_cell_cost(NULL, NULL, SPHSTAB_CELL_ALL, &plan, NULL), SPHSTAB_EINVAL, "NULL");
    check_int(sphstab_cell_cost(&p, NULL, 0x20U, &plan, NULL), SPHSTAB_EINVAL, "mask");
  }
  /* The scheme's share (2D/3D): viscosity, KDK's exact limit and a
   * prestress (its images of the wedge) each cost more than the base
   * fluid's cell, in 1D nothing; the one-mode cell pays one visit's. */
  for (i = 1; i <= 3; i++) {
    static const double axis[3] = {1.0, 0.0, 0.0};
    sphstab_params p = base(0, 2, 1, 0.0, 1.3), q;
    double c0, c1, cv, ck, cs, csv, th[3] = {1.1, 0.7, 0.3}, plan;
    p.dim = i;
    sphstab_cell_cost(&p, NULL, SPHSTAB_CELL_VERDICT, &plan, &c0);
    sphstab_cell_cost(&p, th, SPHSTAB_CELL_VERDICT, &plan, &c1);
    q = p;
    q.alpha = 0.5;
    sphstab_cell_cost(&q, NULL, SPHSTAB_CELL_VERDICT, &plan, &cv);
    q.integrator = SPHSTAB_INTEGRATOR_KDK;
    sphstab_cell_cost(&q, NULL, SPHSTAB_CELL_VERDICT, &plan, &ck);
    q = p;
    q.shear_modulus = 0.5 * q.bulk_modulus;
    check_int(sphstab_prestress_deviator(SPHSTAB_PRESTRESS_UNIAXIAL, i, axis, 0.01 * q.bulk_modulus,
                                         q.deviatoric_prestress),
              SPHSTAB_OK, "%dD: a uniaxial prestress", i);
    sphstab_cell_cost(&q, NULL, SPHSTAB_CELL_VERDICT, &plan, &cs);
    q.alpha = 0.5;
    sphstab_cell_cost(&q, th, SPHSTAB_CELL_VERDICT, &plan, &csv);
    if (i == 1)
      check_true(cv == c0 && ck == c0 && cs == c0,
                 "1D: the scheme does not change the estimate (%g, %g, %g, %g)", c0, cv, ck, cs);
    else
      check_true(cv > 2.0 * c0 && ck > cv && cs > c0 && csv > c1,
                 "%dD: viscous %g, with KDK %g, prestressed %g > base %g; a viscous prestressed "
                 "mode %g > %g",
                 i, cv, ck, cs, c0, csv, c1);
  }
  test_end();
}

static void test_long_wave(void)
{
  size_t k;
  int i;
  test_begin("long_wave_speed: c sqrt(-2 sum_j j W'(j dx)) at zero stress (neighbour density)");
  for (k = 0; k < sphstab_kernel_count(); k++)
    for (i = 0; i < 12; i++) {
      sphstab_params p = base(k, 0, SPHSTAB_DENSITY_NEIGHBOUR, 0.0, 0.9 + 0.27 * i);
      sphstab_scene *sc;
      long double sum = 0;
      double c, lw;
      int j, n = oracle_shells(&p);
      p.rho0 = 1.0; /* rho = m / dx = 1: zero stress */
      sc = scene_or_exit(&p);
      c = sphstab_scene_sound_speed(sc);
      for (j = 1; j <= n; j++)
        sum += (long double)j * oracle_w(&p, 1, j);
      check_int(sphstab_long_wave_speed(sc, &lw), SPHSTAB_OK, "long_wave_speed");
      /* The extrapolation leaves (n theta)^4 = 1e-12; round-off of s. */
      check_rel(lw, c * (double)sqrtl(-2.0L * sum), 1e-10, "%s h/dx %g",
                sphstab_kernel_name(p.kernel), p.h);
      sphstab_scene_free(sc);
    }
  check_int(sphstab_long_wave_speed(NULL, NULL), SPHSTAB_EINVAL, "NULL");
  test_end();
}

/* Threads sharing one const scene get the serial cells bit for bit. */
typedef struct {
  const sphstab_scene *sc;
  sphstab_cell out[16];
  int st;
} job;

static void *run(void *arg)
{
  job *jb = (job *)arg;
  int i;
  jb->st = SPHSTAB_OK;
  for (i = 0; i < 16 && jb->st == SPHSTAB_OK; i++) {
    double th = M_PI * (double)i / 15.0;
    jb->st = sphstab_cell_eval(jb->sc, i % 4 ? &th : NULL, SPHSTAB_CELL_ALL, &jb->out[i]);
  }
  return NULL;
}

static void test_threads(void)
{
  sphstab_params p = base(2, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 0.5, 2.1);
  sphstab_scene *sc;
  job serial, jobs[3];
  pthread_t t[3];
  int i, started[3];
  double cs;
  test_begin("cell_eval on one const scene from 3 threads equals the serial cells bit for bit");
  sc = stressed(p, -0.02, 0.2, &cs);
  /* Zeroed first, so that memcmp compares the cells and not stack garbage in padding. */
  memset(&serial, 0, sizeof serial);
  memset(jobs, 0, sizeof jobs);
  serial.sc = sc;
  run(&serial);
  check_int(serial.st, SPHSTAB_OK, "serial");
  for (i = 0; i < 3; i++) {
    jobs[i].sc = sc;
    started[i] = pthread_create(&t[i], NULL, run, &jobs[i]) == 0;
    if (!started[i])
      run(&jobs[i]);
  }
  for (i = 0; i < 3; i++) {
    if (started[i])
      pthread_join(t[i], NULL);
    check_int(jobs[i].st, SPHSTAB_OK, "thread %d", i);
    check_true(memcmp(jobs[i].out, serial.out, sizeof serial.out) == 0, "thread %d differs", i);
  }
  sphstab_scene_free(sc);
  test_end();
}

int main(void)
{
  test_every_mode();
  test_cfl5();
  test_criterion_sign();
  test_one_mode();
  test_pi_band();
  test_mask_and_errors();
  test_material_from_stress();
  test_limits_and_cost();
  test_long_wave();
  test_threads();
  return check_summary();
}
