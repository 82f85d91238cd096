/* test_eos_units.c: scenes whose equation of state puts the sound speed far from the linear EOS's sqrt(K rho0) / rho (Tait, polytrope), against dgeev on their own matrices. */
#include <stdio.h>

#include "check.h"
#include "oracle_eig.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * The Tait and polytropic sound speeds are c^2 = (K / rho0) x^(gamma - 1)
 * (times gamma for the polytrope), x = rho / rho0, which is
 * x^(gamma + 1) times the linear EOS's K rho0 / rho^2.  Each scene here
 * has an ordinary sound speed in the caller's units (c dx-units of order
 * 1, K chosen for it) and an x with x^(gamma + 1) up to 1e+-320, so that a
 * scene computing in the linear EOS's units would hold c / dx near 1e160
 * or 1e-160: its s over- or underflows although every answer is
 * representable.  Each must plan, report its own sound speed, and give
 * the growth factor and rate of dgeev on its amplification matrix
 * (tests/oracle_eig.h) at random modes and c dt / dx in [1e-3, 1]:
 *
 *   C_TOL      1e-12  relative, the sound speed (formed here from the
 *                     definitions: a few roundings of pow and sqrt);
 *   FACTOR_TOL 1e-9   tests/oracle_eig.h's (dgeev's error below 1e-11 at
 *                     |k| >= 0.3, |A| < 10; 1e-7 more at a zero mode of S).
 *
 * Before the fix (the time unit from K rho0 / rho^2), 0.2.0 refused the
 * scenes beyond x^(gamma + 1) ~ 1e+-300 with EDOM at planning, and gave
 * factor 1 for |lambda| = 1.00003 (BCC, x = 289) on the general path.
 */

#define C_TOL 1e-12
#define FACTOR_TOL EO_FACTOR_TOL

/* The sound speed of p at the scene's density, from the definitions. */
static double sound(const sphstab_params *p, double rho)
{
  double lx = log(rho / p->rho0);
  double c2 = p->bulk_modulus / p->rho0 * exp((p->gamma - 1.0) * lx);
  return sqrt(p->eos == SPHSTAB_EOS_POLYTROPE ? p->gamma * c2 : c2);
}

/* A random scene of any dimension with a Tait or polytropic EOS at
 * x = rho / rho0 with gamma |log10 x| <= 290 (so that K and the stress
 * are normal doubles) and c = c0; 0 if it could not be set up. */
static int make_scene(unsigned long long *rng, sphstab_params *p, sphstab_scene **out, char *what)
{
  static const double gammas[] = {1.4, 5.0 / 3.0, 7.0, 15.0, 40.0};
  sphstab_scene *sc;
  double gamma = gammas[(size_t)(5 * tc_random(rng)) % 5], lxmax = 290.0 / gamma, lx, rho, c0;
  char inner[160];
  int st;
  if ((sc = eo_scene(rng, tc_random(rng) < 0.2, p, inner)) == NULL)
    return 0;
  if (tc_random(rng) < 0.25) {
    /* The chain (the shells' source). */
    sphstab_scene_free(sc);
    p->dim = 1;
    p->lattice = SPHSTAB_LATTICE_DEFAULT;
    p->as_epsilon = 0.0;
    if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
      return 0;
    snprintf(inner, sizeof inner, "chain, %s", sphstab_kernel_name(p->kernel));
  }
  p->eos = tc_random(rng) < 0.5 ? SPHSTAB_EOS_TAIT : SPHSTAB_EOS_POLYTROPE;
  p->gamma = gamma;
  p->background_pressure = 0.0;
  p->as_epsilon = p->as_epsilon_c = 0.0; /* the switch's sign is the stress's: kept out */
  rho = sphstab_scene_density(sc);
  lx = lxmax * (2.0 * tc_random(rng) - 1.0);
  c0 = pow(10.0, 2.0 * tc_random(rng) - 1.0);
  p->rho0 = rho * pow(10.0, -lx);
  /* c0^2 = (K / rho0) x^(gamma - 1) (times gamma): K = c0^2 rho0 x^(1 - gamma). */
  p->bulk_modulus = c0 * c0 * p->rho0 * pow(10.0, (1.0 - gamma) * lx) /
                    (p->eos == SPHSTAB_EOS_POLYTROPE ? gamma : 1.0);
  snprintf(what, 320, "%s, %s gamma %.4g, log10 x %.4g", inner,
           p->eos == SPHSTAB_EOS_TAIT ? "Tait" : "polytrope", gamma, lx);
  st = sphstab_scene_set_params(sc, p);
  check_int(st, SPHSTAB_OK, "%s: planned", what);
  if (st != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return 0;
  }
  check_rel(sphstab_scene_sound_speed(sc), sound(p, rho), C_TOL, "%s: sound speed", what);
  *out = sc;
  return 1;
}

static void test_random(int n)
{
  unsigned long long rng = 31337;
  int i, done = 0;
  test_begin("Tait and polytrope far from rho0: planned, their own c, factor and rate = dgeev's");
  for (i = 0; i < n; i++) {
    sphstab_params p;
    sphstab_scene *sc;
    char what[320];
    double th[3], f, g;
    if (!make_scene(&rng, &p, &sc, what))
      continue;
    eo_set_cfl(sc, &p, pow(10.0, -3.0 + 3.0 * tc_random(&rng)));
    if (p.dim == 1)
      th[0] = 0.3 + 2.8 * tc_random(&rng);
    else
      eo_direction(&rng, p.dim, 0.3 + 2.2 * tc_random(&rng), th);
    if (!eo_check_factor(sc, &p, th, what, &f, &g)) {
      sphstab_scene_free(sc);
      continue;
    }
    done++;
    sphstab_scene_free(sc);
  }
  check_true(done >= n / 2, "%d of %d scenes held against the oracle", done, n);
  test_end();
}

/* The kind of case: a 2D Tait scene with x = 1e40 (gamma 7):
 * c0 = 1 in the caller's units, the linear EOS's c 1e-160. */
static void test_case(void)
{
  sphstab_params p;
  sphstab_scene *sc;
  double th[2] = {0.9, 0.4}, f, lmax, rho;
  int st;
  test_begin("Tait, gamma 7, rho / rho0 = 1e40, c = 1: planned, factor = dgeev's");
  tc_base(&p, NULL, 2, SPHSTAB_LATTICE_SQUARE, 1.3, 0.5, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  sc = scene_or_exit(&p);
  rho = sphstab_scene_density(sc);
  p.eos = SPHSTAB_EOS_TAIT;
  p.gamma = 7.0;
  p.rho0 = rho * 1e-40;
  p.bulk_modulus = p.rho0 * 1e-240; /* c^2 = (K / rho0) x^6 = 1 */
  p.dt = 0.2 * p.dx;
  st = sphstab_scene_set_params(sc, &p);
  check_int(st, SPHSTAB_OK, "planned");
  if (st == SPHSTAB_OK) {
    check_rel(sphstab_scene_sound_speed(sc), sound(&p, rho), C_TOL, "sound speed");
    check_int(sphstab_growth_factor_k(sc, th, &f), SPHSTAB_OK, "factor");
    check_int(eo_factor(sc, th, &lmax), 0, "oracle");
    check_abs(f, lmax, FACTOR_TOL * lmax, "factor = |lambda|max");
  }
  sphstab_scene_free(sc);
  test_end();
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv);
  test_case();
  test_random(tier == CHECK_FULL ? 2000 : tier == CHECK_QUICK ? 40 : 200);
  return check_summary();
}
