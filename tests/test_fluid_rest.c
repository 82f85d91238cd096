/* test_fluid_rest.c: a 2D fluid at rest is marginal (no shear stiffness: a zero eigenvalue of S at every mode), and a background pressure, a compression, makes it unstable at h/dx 1.3 through the transverse 2 dx mode (docs/guide.md, question 6). */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "sphstab.h"

/*
 * Weakly compressible SPH as guide.md question 6 sets it up: Wendland C2,
 * the Tait EOS (gamma 7), continuity density, alpha 0.1, epsilon 0.01, the
 * square lattice, rho0 at the summation density (zero strain), c dt / h =
 * 0.1.
 *
 * 1. At rest (P_b = 0, sigma = 0) the verdict is marginal at h/dx 1.3 and
 *    2: with sigma = 0 the kernel term c_T sigma T(k) vanishes and
 *    S = m q t (m t)^T has rank one, so the eigenvalue of S across t is 0
 *    exactly; the test asks S at three oblique modes and checks that its
 *    smaller eigenvalue (in magnitude) is within 1e-13 of its norm (the
 *    round-off of the 2 x 2 eigenvalue of a matrix whose entries carry a
 *    few eps of |S|), while the larger is negative (the sound wave).
 * 2. With P_b = 0.05 K (sigma = -0.05 K, compression) at h/dx 1.3 the
 *    verdict is unstable and the fastest mode is theta = (pi, 0) with
 *    S_xx < 0 < S_yy: the transverse 2 dx mode; at h/dx 2 the same scene is
 *    stable.
 */

static sphstab_scene *wcsph(double hdx, double pb)
{
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_params_init(&p);
  p.dim = 2;
  p.lattice = SPHSTAB_LATTICE_SQUARE;
  p.kernel = sphstab_kernel_find("wendland-c2");
  p.h = hdx;
  p.eos = SPHSTAB_EOS_TAIT;
  p.background_pressure = pb;
  p.alpha = 0.1;
  p.epsilon = 0.01;
  p.density = SPHSTAB_DENSITY_CONTINUITY;
  sc = sphstab_scene_alloc(&p, NULL);
  if (sc == NULL)
    return NULL;
  p.rho0 = sphstab_scene_density(sc);
  if (sphstab_scene_set_params(sc, &p) == SPHSTAB_OK) {
    p.dt = 0.1 * p.h / sphstab_scene_sound_speed(sc);
    if (sphstab_scene_set_params(sc, &p) == SPHSTAB_OK)
      return sc;
  }
  sphstab_scene_free(sc);
  return NULL;
}

static void at_rest(void)
{
  static const double hdx[2] = {1.3, 2.0};
  static const double modes[3][2] = {{0.731, 0.2}, {1.9, -2.385}, {3.0, 1.1}};
  int i, k;
  test_begin("a 2D fluid at rest is marginal: S has a zero eigenvalue at every mode");
  for (i = 0; i < 2; i++) {
    sphstab_scene *sc = wcsph(hdx[i], 0.0);
    sphstab_verdict v;
    double dt;
    check_true(sc != NULL, "scene at h/dx %g", hdx[i]);
    if (sc == NULL)
      continue;
    check_int(sphstab_stability(sc, &v, &dt), SPHSTAB_OK, "stability");
    check_int((int)v, SPHSTAB_MARGINAL, "h/dx %g: marginal", hdx[i]);
    check_abs(sphstab_scene_stress(sc), 0.0, 0.0, "zero stress");
    for (k = 0; k < 3; k++) {
      double r[4], s[4], tr, det, disc, l1, l2, nrm;
      check_int(sphstab_rs_k(sc, modes[k], r, s), SPHSTAB_OK, "rs_k");
      tr = s[0] + s[3];
      det = s[0] * s[3] - s[1] * s[2];
      disc = sqrt(fmax(0.25 * tr * tr - det, 0.0));
      l1 = 0.5 * tr - disc;
      l2 = 0.5 * tr + disc;
      nrm = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
      check_abs(fabs(l1) < fabs(l2) ? l1 : l2, 0.0, 1e-13 * nrm,
                "h/dx %g mode %d: the transverse eigenvalue is 0", hdx[i], k);
      check_true((fabs(l1) < fabs(l2) ? l2 : l1) < 0.0, "h/dx %g mode %d: the sound wave", hdx[i], k);
    }
    sphstab_scene_free(sc);
  }
  test_end();
}

static void background_pressure(void)
{
  sphstab_scene *sc = wcsph(1.3, 0.05);
  sphstab_verdict v;
  double th[2], rate, r[4], s[4], dt;
  test_begin("a 5% background pressure makes the 2D fluid unstable at h/dx 1.3 through the transverse 2 dx mode");
  check_true(sc != NULL, "scene");
  if (sc != NULL) {
    check_int(sphstab_stability(sc, &v, &dt), SPHSTAB_OK, "stability");
    check_int((int)v, SPHSTAB_UNSTABLE, "unstable");
    check_true(sphstab_scene_stress(sc) < 0.0, "compression");
    check_int(sphstab_max_growth_k(sc, th, &rate), SPHSTAB_OK, "fastest mode");
    check_abs(fabs(th[0]), M_PI, 1e-6, "theta_x = pi");
    check_abs(th[1], 0.0, 1e-6, "theta_y = 0");
    check_int(sphstab_rs_k(sc, th, r, s), SPHSTAB_OK, "rs_k");
    check_true(s[0] < 0.0 && s[3] > 0.0, "S_xx %.3g < 0 < S_yy %.3g", s[0], s[3]);
    /* The figures guide.md quotes, each to the half unit of its last
     * digit: S_yy = +0.0015, S_xx = -0.070, growth 0.0215 per unit time. */
    check_abs(s[3], 0.0015, 0.5e-4, "S_yy as the guide quotes it");
    check_abs(s[0], -0.070, 0.5e-3, "S_xx as the guide quotes it");
    check_abs(rate, 0.0215, 0.5e-4, "the growth rate as the guide quotes it");
    printf("  square, wendland-c2, h/dx 1.3, P_b 0.05 K: fastest (pi, 0), S_xx %.3g, S_yy %.3g, rate %.3g\n",
           s[0], s[3], rate);
  }
  sphstab_scene_free(sc);
  sc = wcsph(2.0, 0.05);
  check_true(sc != NULL, "scene at h/dx 2");
  if (sc != NULL) {
    check_int(sphstab_stability(sc, &v, &dt), SPHSTAB_OK, "stability");
    check_int((int)v, SPHSTAB_STABLE, "h/dx 2: stable");
  }
  sphstab_scene_free(sc);
  test_end();
}

int main(void)
{
  at_rest();
  background_pressure();
  return check_summary();
}
