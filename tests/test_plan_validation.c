/* test_plan_validation.c: one validation in every dimension at planning time: what sphstab_params_check_field accepts plans, what it refuses names its field. */
#include <stdio.h>
#include <string.h>

#include "cases.h"
#include "check.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * 1. The artificial stress's factor f^n, f = W(dx) / W(dp) at the nearest
 *    neighbour (the largest on every lattice), over random dimensions,
 *    kernels, h/dx, exponents as_n and spacings as_dp up to the support's
 *    edge: the oracle forms log2(n f^n) here from sphstab_kernel_eval.
 *    Beyond LIMIT_HI the check refuses (EDOM, field as_n) and so does
 *    sphstab_scene_alloc; below LIMIT_LO both accept, and the scene
 *    answers (a mode's rate, and in 1D and 2D the search) without EDOM.
 *    LIMIT 900: the library's bound on log2(n f^n) (plan/params.c), chosen
 *    so that the factor times a scene's sums (at most about 2^120 of them)
 *    cannot overflow; the test keeps 8 bits either side of it (LIMIT_LO
 *    892, LIMIT_HI 908) for the rounding of f.
 * 2. A subnormal background pressure (Tait) is accepted by the check and
 *    plans in every dimension, with the answers of P_b = 0 to 1e-12 (its
 *    weight in the stress is below 1e-300).
 * 3. A NaN or infinite background pressure with the linear EOS is refused
 *    as not finite (EDOM, field background_pressure), not as Tait-only.
 * 4. A 1D one-mode map cell in units far from 1 (dx, h, the mass, dt
 *    times 1e+-200, where s ~ c^2 / dx^2 is not representable in the
 *    caller's units) answers as the cell of the same scene in ordinary
 *    units, scaled (dt_max and the rate to 1e-12, the verdict exactly).
 *
 * Before the fix (integrate2 0aaf7a2): 2D and 3D scenes beyond the bound
 * planned and their searches failed with EDOM naming no field, the 1D ones
 * were refused by the plan while the check accepted them (no field); a
 * subnormal P_b planned in no dimension (EDOM, no field); a NaN P_b with
 * the linear EOS was "applies to the Tait equation of state only".  Part 4
 * passes since the one pipeline (the cell in scene units); 0.2.0 gave EDOM.
 */

#define LIMIT_LO 892.0
#define LIMIT_HI 908.0

/* log2(n f^n) of p's artificial stress at the nearest neighbour; NaN if
 * the kernel cannot be evaluated. */
static double as_factor(const sphstab_params *p)
{
  double w1, wdp, dp = p->as_dp > 0.0 ? p->as_dp : p->dx;
  if (sphstab_kernel_eval(p->kernel, p->dim, p->dx, p->h, &w1, NULL, NULL) != SPHSTAB_OK ||
      sphstab_kernel_eval(p->kernel, p->dim, dp, p->h, &wdp, NULL, NULL) != SPHSTAB_OK ||
      !(w1 > 0.0) || !(wdp > 0.0))
    return NAN;
  return log2(p->as_n) + p->as_n * (log2(w1) - log2(wdp));
}

static void test_as_factor(int n)
{
  unsigned long long rng = 515;
  int i, below = 0, above = 0;
  test_begin(
      "the artificial stress's factor: refused beyond the bound naming as_n, in every dimension");
  for (i = 0; i < n; i++) {
    sphstab_params p;
    sphstab_scene *sc;
    const char *field = NULL, *reason = NULL;
    size_t il = (size_t)(6 * tc_random(&rng)) % 6;
    int dim = il == 5 ? 1 : tc_lattices[il].dim, st, st2;
    double lf, g, th[3] = {0.7, 0.4, 0.3};
    const sphstab_kernel *k =
        sphstab_kernel_get((size_t)(tc_random(&rng) * (double)sphstab_kernel_count()));
    tc_base(&p, k, dim, il == 5 ? SPHSTAB_LATTICE_DEFAULT : tc_lattices[il].l,
            dim == 3 ? 1.0 + 0.3 * tc_random(&rng) : 1.0 + 0.8 * tc_random(&rng), 0.0,
            SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    p.as_epsilon = 0.3;
    p.as_n = pow(10.0, 0.5 + 2.5 * tc_random(&rng));
    /* dp from dx to the support's edge, denser near the edge */
    p.as_dp = p.dx + (sphstab_kernel_support(k) * p.h - p.dx) * (1.0 - pow(tc_random(&rng), 4.0));
    lf = as_factor(&p);
    if (!(lf == lf) || (lf > LIMIT_LO && lf < LIMIT_HI))
      continue;
    st = sphstab_params_check_field(&p, &field, &reason);
    sc = sphstab_scene_alloc(&p, &st2);
    if (lf >= LIMIT_HI) {
      above++;
      check_int(st, SPHSTAB_EDOM, "%dD %s n %.4g dp/h %.6g (log2 n f^n %.0f): check", dim,
                sphstab_kernel_name(k), p.as_n, p.as_dp / p.h, lf);
      check_true(field != NULL && strcmp(field, "as_n") == 0, "%dD: names as_n (got %s)", dim,
                 field ? field : "none");
      check_int(st2, SPHSTAB_EDOM, "%dD %s n %.4g: alloc refuses", dim, sphstab_kernel_name(k),
                p.as_n);
    } else {
      below++;
      check_int(st, SPHSTAB_OK, "%dD %s n %.4g dp/h %.6g (log2 n f^n %.0f): check", dim,
                sphstab_kernel_name(k), p.as_n, p.as_dp / p.h, lf);
      check_int(st2, SPHSTAB_OK, "%dD %s n %.4g dp/h %.6g (log2 n f^n %.0f): alloc", dim,
                sphstab_kernel_name(k), p.as_n, p.as_dp / p.h, lf);
      if (sc != NULL) {
        sphstab_verdict v;
        double dtm;
        check_int(sphstab_growth_rate_k(sc, th, &g), SPHSTAB_OK, "%dD %s n %.4g: a mode's rate",
                  dim, sphstab_kernel_name(k), p.as_n);
        if (dim < 3)
          check_int(sphstab_stability(sc, &v, &dtm), SPHSTAB_OK, "%dD %s n %.4g: the search", dim,
                    sphstab_kernel_name(k), p.as_n);
      }
    }
    sphstab_scene_free(sc);
  }
  check_true(below >= n / 8 && above >= n / 8, "%d below and %d above the bound", below, above);
  test_end();
}

static void test_background_pressure(void)
{
  static const double pbs[] = {4.9e-324, 1e-310, -2.2e-309};
  int dim;
  size_t i;
  test_begin(
      "background pressure: subnormal values plan in every dimension, non-finite ones are named");
  for (dim = 1; dim <= 3; dim++) {
    sphstab_params p;
    sphstab_scene *s0, *s;
    double th[3] = {0.9, 0.5, 0.2}, g0, g, d0, d;
    sphstab_verdict v0, v;
    const char *field = NULL, *reason = NULL;
    tc_base(&p, NULL, dim, SPHSTAB_LATTICE_DEFAULT, 1.2, 0.5, SPHSTAB_FORM_SYMMETRIC,
            SPHSTAB_DENSITY_SUMMATION);
    p.eos = SPHSTAB_EOS_TAIT;
    p.rho0 = 0.97;
    s0 = scene_or_exit(&p);
    sphstab_growth_rate_k(s0, th, &g0);
    if (dim < 3)
      sphstab_stability(s0, &v0, &d0);
    for (i = 0; i < sizeof pbs / sizeof pbs[0]; i++) {
      int st;
      p.background_pressure = pbs[i];
      check_int(sphstab_params_check(&p), SPHSTAB_OK, "%dD: P_b %g checks", dim, pbs[i]);
      s = sphstab_scene_alloc(&p, &st);
      check_int(st, SPHSTAB_OK, "%dD: P_b %g plans", dim, pbs[i]);
      if (s == NULL)
        continue;
      check_int(sphstab_growth_rate_k(s, th, &g), SPHSTAB_OK, "%dD: rate", dim);
      check_rel(g, g0, 1e-12, "%dD: P_b %g: the rate of P_b = 0", dim, pbs[i]);
      if (dim < 3) {
        check_int(sphstab_stability(s, &v, &d), SPHSTAB_OK, "%dD: stability", dim);
        check_int((int)v, (int)v0, "%dD: P_b %g: the verdict of P_b = 0", dim, pbs[i]);
      }
      sphstab_scene_free(s);
    }
    sphstab_scene_free(s0);
    /* Non-finite with the linear EOS: the number is wrong before the pair. */
    p.eos = SPHSTAB_EOS_LINEAR;
    for (i = 0; i < 3; i++) {
      p.background_pressure = i == 0 ? (double)NAN : i == 1 ? HUGE_VAL : -HUGE_VAL;
      check_int(sphstab_params_check_field(&p, &field, &reason), SPHSTAB_EDOM,
                "%dD: P_b %g with the linear EOS", dim, p.background_pressure);
      check_true(field != NULL && strcmp(field, "background_pressure") == 0 && reason != NULL &&
                     strstr(reason, "finite") != NULL,
                 "%dD: P_b %g: named as not finite (got %s: %s)", dim, p.background_pressure,
                 field ? field : "none", reason ? reason : "none");
    }
  }
  test_end();
}

static void test_one_mode_cell(void)
{
  static const double Ls[] = {1e-200, 1e200, 0x1p-700, 0x1p700};
  static const double thetas[] = {0.3, 1.7, 3.1};
  size_t i, j;
  test_begin("a 1D one-mode map cell in units of 1e+-200: the ordinary cell, scaled");
  for (i = 0; i < sizeof Ls / sizeof Ls[0]; i++)
    for (j = 0; j < sizeof thetas / sizeof thetas[0]; j++) {
      sphstab_params p, q;
      sphstab_scene *s0, *s;
      sphstab_cell c0, c;
      double L = Ls[i], th = thetas[j];
      int st;
      tc_base(&p, NULL, 1, SPHSTAB_LATTICE_DEFAULT, 1.3, 1.0, SPHSTAB_FORM_SYMMETRIC,
              SPHSTAB_DENSITY_SUMMATION);
      p.rho0 = 0.99;
      q = p;
      q.dx *= L;
      q.h *= L;
      q.mass *= L;
      q.dt *= L; /* 1D: densities and stresses unchanged */
      s0 = scene_or_exit(&p);
      s = scene_or_exit(&q);
      check_int(sphstab_cell_eval(s0, &th, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH, &c0),
                SPHSTAB_OK, "ordinary cell");
      st = sphstab_cell_eval(s, &th, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH, &c);
      check_int(st, SPHSTAB_OK, "L = %g, theta %g: the cell", L, th);
      if (st == SPHSTAB_OK) {
        check_int((int)c.verdict, (int)c0.verdict, "L = %g, theta %g: verdict", L, th);
        check_rel(c.dt_max / L, c0.dt_max, 1e-12, "L = %g, theta %g: dt_max / L", L, th);
        check_rel(c.rate * L, c0.rate, 1e-12, "L = %g, theta %g: rate L", L, th);
      }
      sphstab_scene_free(s0);
      sphstab_scene_free(s);
    }
  test_end();
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv);
  test_as_factor(tier == CHECK_FULL ? 2000 : tier == CHECK_QUICK ? 40 : 160);
  test_background_pressure();
  test_one_mode_cell();
  return check_summary();
}
