/* test_scheme_rings.c: PySPH's rings setting (cubic, symmetric, continuity, artificial stress eps 0.3, n 4, h and dp fixed at 1.5 dx0 and dx0): the analysis' working range, confirmed by simulations on either side. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sphstab.h"

/*
 * PySPH's examples/solid_mech/rings.py runs the cubic kernel with
 * the symmetric momentum equation, continuity density and Monaghan's
 * artificial stress (eps 0.3, n 4, R per particle), with h = 1.5 dx0 and
 * W(dp) = W(dx0) set once at the initial spacing dx0.  When the lattice
 * stretches to dx = dx0 (1 - eta) (eta < 0: tension, with rho0 = m / dx0),
 * h/dx = 1.5 / (1 - eta) falls and f_1 = W(dx)/W(dx0) < 1, and the remedy
 * works only down to a strain THEORY-REMEDIES puts at eta = -0.246 (the
 * 2 dx mode grows again beyond it).
 *
 * 1. The analysis' limit of the working range: the verdict
 *    (sphstab_stability) along eta from -0.0025 in steps of 0.0025 until
 *    the first unstable strain, then bisection of the verdict to 1e-6 in
 *    eta; it must be within 5e-4 of -0.246 (the three digits of
 *    THEORY-REMEDIES; a scratch linearisation of that note gave -0.246427
 *    for summation and continuity, per-particle and frozen R); without the
 *    artificial stress the same setting is unstable at every tension
 *    scanned (THEORY-REMEDIES section 4).
 * 2. Simulations 0.02 on either side (leapfrog and PEC, c dt / dx = 0.3):
 *    beyond the limit the 2 dx eigenmode (sphstab_sim_set_eigenmode at
 *    1e-10 dx) grows at sphstab_growth_rate to 1e-6, and noise of 1e-9 dx
 *    on every particle grows by 1e3 within twice the time the fastest rate
 *    predicts; inside it the 2 dx mode (started as x = a (-1)^i, v = 0,
 *    a = 1e-7 dx: at theta = pi the density decouples, and the mode's
 *    symmetry cancels the quadratic terms, so the amplitude can be large
 *    enough that the stress's rounding, a few eps |sigma| against a
 *    perturbation of about |sigma' rho| a / dx, stays near 1e-9 of it;
 *    at 1e-10 dx the fit's |lambda| - 1 was that rounding, -2.8e-10 or
 *    +1.4e-9 with two equally accurate roundings of the EOS) oscillates: under the leapfrog
 *    with the recurrence fit's |lambda| <= 1 + 1e-9 and within 1e-6 of the
 *    analysis', and the same noise stays within 10 times its initial RMS
 *    over 20000 steps.  Under PEC the same mode grows slowly, as the
 *    analysis says it must: PEC is not neutral for an undamped
 *    oscillation (y' = i w y gives lambda^2 - (1 + 3z/2) lambda + z/2 = 0,
 *    z = i w dt, so |lambda| = 1 + (w dt)^4 / 4 + ...; here w dt = 0.10,
 *    |lambda| - 1 = 2.8e-5 per step, measured by the scratch linearisation
 *    and the integrator alike); the test checks the recurrence fit's
 *    |lambda| from step 20 on (PEC's spurious roots, |lambda| ~ w dt / 2,
 *    have died out by then) against the analysis' to 1e-6, and that it is
 *    above 1: the artificial stress does its part, the integrator does not.
 *
 * SCH_DEFAULTS=1 (or --defaults): nothing to run without the artificial
 * stress (a PASS that says so).
 */

#define DX0 0.731
#define NPART 64

/* The scene at lattice strain eta (dx = dx0 (1 - eta)). */
static sphstab_params rings(double eta, double eps, sphstab_integrator integ)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find("cubic");
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = SPHSTAB_DENSITY_CONTINUITY;
  p.mass = 1.37;
  p.rho0 = p.mass / DX0;
  p.bulk_modulus = 2.385;
  p.dx = DX0 * (1.0 - eta);
  p.h = 1.5 * DX0;
  p.as_epsilon = eps;
  p.as_n = 4.0;
  p.as_dp = DX0;
  p.as_frozen = 0;
  p.integrator = integ;
  p.dt = 0.3 * p.dx / sqrt(p.bulk_modulus / p.rho0);
  return p;
}

/* 1 if the analysis calls the scene unstable; -1 if it cannot say. */
static int unstable(double eta, double eps)
{
  sphstab_params p = rings(eta, eps, SPHSTAB_INTEGRATOR_LEAPFROG);
  sphstab_verdict v;
  int st;
  sphstab_scene *sc = sphstab_scene_alloc(&p, &st);
  if (sc == NULL)
    return -1;
  st = sphstab_stability(sc, &v, NULL);
  sphstab_scene_free(sc);
  return st != SPHSTAB_OK ? -1 : v == SPHSTAB_UNSTABLE;
}

/* RMS of the displacements. */
static double rms(const sphstab_sim *sim)
{
  double x[NPART], s = 0.0;
  size_t i;
  sphstab_sim_get_state(sim, x, NULL);
  for (i = 0; i < NPART; i++)
    s += x[i] * x[i];
  return sqrt(s / NPART);
}

/* Noise of 1e-9 dx on every particle; the largest RMS over nsteps steps
 * relative to the initial one, and the steps until it first exceeded 1e3
 * times it (nsteps if never). */
static double noise_run(const sphstab_params *p, size_t nsteps, size_t *grown)
{
  sphstab_sim *sim = sphstab_sim_alloc(p, NPART, SPHSTAB_PERIODIC, NULL);
  double x[NPART], r0, top = 1.0;
  size_t i;
  unsigned long st = 12345;
  for (i = 0; i < NPART; i++) {
    st = st * 6364136223846793005UL + 1442695040888963407UL;
    x[i] = 1e-9 * p->dx * ((double)(st >> 11) / 9007199254740992.0 - 0.5);
  }
  sphstab_sim_set_state(sim, x, NULL);
  r0 = rms(sim);
  *grown = nsteps;
  for (i = 1; i <= nsteps; i++) {
    double r;
    if (sphstab_sim_step(sim, 1) != SPHSTAB_OK)
      break;
    r = rms(sim) / r0;
    top = fmax(top, r);
    if (r > 1e3) {
      *grown = i;
      break;
    }
  }
  sphstab_sim_free(sim);
  return top;
}

static void unstable_side(double eta, sphstab_integrator integ, const char *name)
{
  sphstab_params p = rings(eta, 0.3, integ);
  sphstab_scene *sc = sphstab_scene_alloc(&p, NULL);
  sphstab_sim *sim = sphstab_sim_alloc(&p, NPART, SPHSTAB_PERIODIC, NULL);
  double want = 0.0, a[2000], c = sqrt(p.bulk_modulus / p.rho0), theta, fast;
  size_t i, n, grown;
  sphstab_growth_fit fit;
  check_true(sc != NULL && sim != NULL, "scene and sim at eta %g", eta);
  if (sc == NULL || sim == NULL) {
    sphstab_scene_free(sc);
    sphstab_sim_free(sim);
    return;
  }
  check_int(sphstab_growth_rate(sc, M_PI, &want), SPHSTAB_OK, "growth_rate");
  check_int(sphstab_max_growth(sc, &theta, &fast), SPHSTAB_OK, "max_growth");
  check_true(want > 0.0 && fabs(theta - M_PI) < 1e-3, "%s eta %g: the 2 dx mode grows fastest (theta %g, rate %g)",
             name, eta, theta, want);
  check_int(sphstab_sim_set_eigenmode(sim, sc, NPART / 2, 1e-10 * p.dx), SPHSTAB_OK, "eigenmode");
  n = (size_t)(log(1e4) / want / p.dt) + 1;
  if (n > 1999)
    n = 1999;
  check_int(sphstab_sim_record(sim, n, SPHSTAB_RECORD_MODE_POSITION, NPART / 2, a, &i), SPHSTAB_OK,
            "record");
  check_int(sphstab_fit_growth(a, n + 1, p.dt, &fit), SPHSTAB_OK, "fit");
  check_rel(fit.rate, want, 1e-6, "%s eta %g: measured 2 dx growth = the analysis'", name, eta);
  printf("  %s eta %.4f: 2 dx mode rate %.10g c/dx0 units, predicted %.10g (rel %.2g)\n", name, eta,
         fit.rate * DX0 / c, want * DX0 / c, fabs(fit.rate / want - 1));
  noise_run(&p, (size_t)(2.0 * log(1e3) / fast / p.dt) + 1, &grown);
  check_true((double)grown * p.dt <= 2.0 * log(1e3) / fast, "%s eta %g: noise grows by 1e3 (after %zu steps)", name,
             eta, grown);
  printf("  %s eta %.4f: noise of 1e-9 dx grew by 1e3 in %zu steps (fastest rate predicts %.0f)\n", name,
         eta, grown, log(1e3) / fast / p.dt);
  sphstab_scene_free(sc);
  sphstab_sim_free(sim);
}

/* The 2 dx mode inside the working range: |lambda| from the recurrence
 * of its projection (from step first on) against the analysis'. */
static double two_dx_lambda(const sphstab_params *p, size_t first, double *want)
{
  sphstab_scene *sc = sphstab_scene_alloc(p, NULL);
  sphstab_sim *sim = sphstab_sim_alloc(p, NPART, SPHSTAB_PERIODIC, NULL);
  double x[NPART], rec[4001], re[6], im[6], twoB = 0.0, C = 0.0;
  size_t i, m = 0;
  *want = HUGE_VAL;
  check_true(sc != NULL && sim != NULL, "scene and sim");
  if (sc == NULL || sim == NULL) {
    sphstab_scene_free(sc);
    sphstab_sim_free(sim);
    return HUGE_VAL;
  }
  check_int(sphstab_eigenvalues(sc, M_PI, re, im, &m), SPHSTAB_OK, "eigenvalues");
  *want = hypot(re[0], im[0]);
  for (i = 0; i < NPART; i++)
    x[i] = (i % 2 ? -1e-7 : 1e-7) * p->dx;
  sphstab_sim_set_state(sim, x, NULL);
  check_int(sphstab_sim_record(sim, 4000, SPHSTAB_RECORD_MODE_POSITION, NPART / 2, rec, &i), SPHSTAB_OK,
            "record");
  check_int(sphstab_fit_recurrence(rec, first, 4000, &twoB, &C), SPHSTAB_OK, "recurrence");
  sphstab_scene_free(sc);
  sphstab_sim_free(sim);
  return twoB * twoB / 4 - C < 0 ? sqrt(C) : fabs(twoB) / 2 + sqrt(twoB * twoB / 4 - C);
}

static void stable_side(double eta)
{
  sphstab_params p = rings(eta, 0.3, SPHSTAB_INTEGRATOR_LEAPFROG);
  double lmod, lmax, top;
  size_t grown;
  lmax = two_dx_lambda(&p, 0, &lmod);
  check_true(lmax <= 1 + 1e-9, "eta %g: the 2 dx mode's measured |lambda| %.12g <= 1 + 1e-9", eta, lmax);
  check_abs(lmax, lmod, 1e-6, "eta %g: |lambda| as the analysis", eta);
  printf("  leapfrog eta %.4f: 2 dx mode measured |lambda| - 1 = %.3g (analysis %.3g)\n", eta, lmax - 1,
         lmod - 1);
  top = noise_run(&p, 20000, &grown);
  check_true(top <= 10.0, "eta %g: noise stays within 10 times its RMS (largest %.3g)", eta, top);
  printf("  leapfrog eta %.4f: noise of 1e-9 dx, largest RMS over 20000 steps %.3g times the first\n",
         eta, top);
  p.integrator = SPHSTAB_INTEGRATOR_PEC;
  lmax = two_dx_lambda(&p, 20, &lmod);
  check_abs(lmax, lmod, 1e-6, "PEC eta %g: the 2 dx mode's |lambda| as the analysis", eta);
  check_true(lmax > 1.0, "PEC eta %g: PEC's own slow growth of an undamped oscillation", eta);
  printf("  PEC eta %.4f: 2 dx mode measured |lambda| - 1 = %.3g (analysis %.3g): PEC's own growth\n",
         eta, lmax - 1, lmod - 1);
}

int main(int argc, char **argv)
{
  const char *env = getenv("SCH_DEFAULTS");
  double eta, lo, hi, lim;
  int u = 0;
  if ((env != NULL && strcmp(env, "1") == 0) || (argc > 1 && strcmp(argv[1], "--defaults") == 0)) {
    test_begin("rings: needs the artificial stress (nothing to run on the defaults)");
    check_true(1, "skipped");
    test_end();
    return check_summary();
  }
  test_begin("PySPH rings: the analysis' working range ends at eta = -0.246 (the reference value, 5e-4)");
  for (eta = -0.0025; eta > -0.6; eta -= 0.0025)
    if ((u = unstable(eta, 0.3)) != 0)
      break;
  check_int(u, 1, "an unstable strain found (verdict %d at eta %g)", u, eta);
  lo = eta;
  hi = eta + 0.0025;
  while (u == 1 && hi - lo > 1e-6) {
    double mid = 0.5 * (lo + hi);
    int v = unstable(mid, 0.3);
    if (v < 0)
      break;
    if (v)
      lo = mid;
    else
      hi = mid;
  }
  lim = 0.5 * (lo + hi);
  check_abs(lim, -0.246, 5e-4, "the limit of the working range");
  printf("  working range [%.6f, 0) (bisection to 1e-6)\n", lim);
  for (eta = -0.05; eta > -0.6; eta -= 0.05)
    check_int(unstable(eta, 0.0), 1, "without the artificial stress: unstable at eta %g", eta);
  test_end();
  test_begin("PySPH rings: simulations 0.02 on either side of the limit (leapfrog, PEC)");
  stable_side(lim + 0.02);
  unstable_side(lim - 0.02, SPHSTAB_INTEGRATOR_LEAPFROG, "leapfrog");
  unstable_side(lim - 0.02, SPHSTAB_INTEGRATOR_PEC, "PEC");
  test_end();
  return check_summary();
}
