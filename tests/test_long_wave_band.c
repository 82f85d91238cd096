/* test_long_wave_band.c: an unstable long-wave band narrower than the search grid gives the fastest-mode search and the map cell a growing mode, as it gives the verdict UNSTABLE. */
#include <stdio.h>

#include "check.h"
#include "oracle_eig.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * Per-particle artificial stress in tension softens the long waves of the
 * FCC and BCC lattices and of the square one: below some eps* (found here
 * by bisection on the oracle's long-wave probe, the largest eigenvalue of
 * S at |k| = 1e-4 over a few directions, from sphstab_rs_k and dgeev) a
 * long wave grows, above it none does, and just below eps* the unstable
 * band is |k| dx < 0.004..0.03, inside the zone grid's first cell.  For
 * each random scene (lattice, kernel, h/dx, strain, estimator, integrator,
 * form, EOS and units; viscosity, and c dt / dx = 0.05) at eps = eps*
 * (1 - delta), delta = 1e-5..1e-3, kept when the oracle's S has no
 * positive eigenvalue on a scan of the zone away from the long waves
 * (scan_other: the paper's and the asymmetric form's tensile instability
 * would otherwise make some other band grow):
 *
 *   - the verdict is UNSTABLE (the long-wave limit of the search);
 *   - the fastest mode (sphstab_max_growth_k) and the map cell
 *     (sphstab_cell_eval, every mode) grow: rate > 0;
 *   - the oracle agrees at that mode: S has an eigenvalue above
 *     GROW_TOL |S| (a mode that grows for every dt and viscosity), or the
 *     amplification matrix one above 1 + STEP_TOL (where this dt, beyond
 *     dt_max of another mode, makes the fastest mode a dt instability).
 *
 * The form is the paper's, the asymmetric or the symmetric one and the
 * EOS linear or Tait (gamma 7): the difference form (a uniform stress
 * drops out) and the polytrope (its pressure is never negative, so the
 * per-particle stress never acts) have no threshold (none in 30 and 27
 * deep-tier draws of each) and are not drawn.  The scan is coarse: 3 of
 * the 24 deep-tier scenes keep their fastest mode at the zone's edge
 * (|k| 3.4 to 6.7, as before these draws), where the oracle sees it grow
 * too.  Units: the scene is built as drawn (L = 1) for the oracle, and
 * the library is asked of its copy in units L = 1, 2^+-300 or 10^+-150
 * (eo_scaled: dx, h, mass, rho0, K and dt), at the same theta; the oracle
 * reads the scene as drawn, not the copy.  The copy's map cell is asked
 * for its verdict and rate only: its criterion, of units L^-(2d+1), is out of range (EDOM,
 * as map.h says) in 2D and 3D at every such L.
 *
 * PROBE_TOL 1e-8: the probe's threshold, relative to |S|, far above dgeev's
 * error (a few eps |S|); GROW_TOL 2e-13 = 1e3 eps, above that error and
 * below the band's best mode's eigenvalue (delta times its |S|); STEP_TOL
 * 1e-6, above dgeev's sqrt(eps) splitting of the long waves' double root.  Before the fix (0.2.0's
 * search: the grid, the refinements, the long-wave limit of the verdict only) every scene below
 * delta ~ 1e-3 had the verdict UNSTABLE and the rate 0.  A search with an
 * absolute floor (a rate below 1e-90 reported as 0) fails in units
 * 2^300, which units L = 1 do not show.
 */

#define PROBE_TOL 1e-8
#define GROW_TOL 2e-13
#define STEP_TOL 1e-6

/* The largest eigenvalue of S over |S| at |k| = t over four directions,
 * by dgeev; NaN if the matrices fail. */
static double probe(const sphstab_scene *sc, int d, double t)
{
  static const double dirs[4][3] = {{1, 0, 0},
                                    {0.70710678118654752, 0.70710678118654752, 0},
                                    {0.57735026918962576, 0.57735026918962576, 0.57735026918962576},
                                    {0.8, 0.36, 0.48}};
  double best = -HUGE_VAL;
  int i, a;
  for (i = 0; i < 4; i++) {
    double th[3] = {0, 0, 0}, R[9], S[9], re[3], im[3], m = -HUGE_VAL, ns = 0.0;
    double n2 = 0.0;
    for (a = 0; a < d; a++)
      n2 += dirs[i][a] * dirs[i][a];
    for (a = 0; a < d; a++)
      th[a] = t * dirs[i][a] / sqrt(n2);
    if (sphstab_rs_k(sc, th, R, S) != SPHSTAB_OK || eo_eig(S, (size_t)d, re, im) != 0)
      return NAN;
    for (a = 0; a < d * d; a++)
      ns = fmax(ns, fabs(S[a]));
    for (a = 0; a < d; a++)
      m = fmax(m, re[a]);
    best = fmax(best, m / ns);
  }
  return best;
}

/* The largest eigenvalue of S over |S| on a scan of the zone's box away
 * from the long waves (m^d modes, |k| >= 0.1: the box [-pi, pi]^d holds
 * no other reciprocal point within 0.1 of it on these lattices), by
 * dgeev; NaN if the matrices fail. */
static double scan_other(const sphstab_scene *sc, int d)
{
  int m = d == 2 ? 24 : 8, tot = d == 2 ? 24 * 24 : 8 * 8 * 8, i, a;
  double best = -HUGE_VAL;
  for (i = 0; i < tot; i++) {
    double th[3] = {0, 0, 0}, R[9], S[9], re[3], im[3], k2 = 0.0, ns = 0.0;
    int c = i;
    for (a = 0; a < d; a++) {
      th[a] = -M_PI + 2.0 * M_PI * ((double)(c % m) + 0.5) / (double)m;
      c /= m;
      k2 += th[a] * th[a];
    }
    if (k2 < 0.01)
      continue;
    if (sphstab_rs_k(sc, th, R, S) != SPHSTAB_OK || eo_eig(S, (size_t)d, re, im) != 0)
      return NAN;
    for (a = 0; a < d * d; a++)
      ns = fmax(ns, fabs(S[a]));
    for (a = 0; a < d; a++)
      best = fmax(best, re[a] / ns);
  }
  return best;
}

/* The oracle at the mode theta: 1 if S has an eigenvalue above
 * GROW_TOL |S| (a mode that grows for every dt) or the amplification
 * matrix one above 1 + STEP_TOL (a mode that this dt makes grow). */
static int grows_at(const sphstab_scene *sc, int d, const double *theta)
{
  double R[9], S[9], re[3], im[3], m = -HUGE_VAL, ns = 0.0, l;
  int a;
  if (sphstab_rs_k(sc, theta, R, S) != SPHSTAB_OK || eo_eig(S, (size_t)d, re, im) != 0)
    return 0;
  for (a = 0; a < d * d; a++)
    ns = fmax(ns, fabs(S[a]));
  for (a = 0; a < d; a++)
    m = fmax(m, re[a]);
  return m > GROW_TOL * ns || (eo_factor(sc, theta, &l) == 0 && l > 1.0 + STEP_TOL);
}

static int run(unsigned long long *rng, int deep)
{
  static const size_t lats[] = {0, 2, 3, 4}; /* tc_lattices: square, cubic, BCC, FCC */
  static const char *const kernels[] = {"cubic", "quintic", "quartic", "wendland-c2"};
  static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                       SPHSTAB_FORM_SYMMETRIC};
  static const double Ls[] = {1.0, 0x1p300, 0x1p-300, 1e150, 1e-150};
  /* make test: FCC (the issue's); deep: the square, cubic and BCC lattices too. */
  const tc_lattice *L = &tc_lattices[lats[deep ? (size_t)(4 * tc_random(rng)) % 4 : 3]];
  const sphstab_kernel *k = sphstab_kernel_find(kernels[(size_t)(4 * tc_random(rng)) % 4]);
  double hdx = deep ? 1.1 + 0.3 * tc_random(rng) : 1.1 + 0.15 * tc_random(rng),
         strain = -pow(10.0, -2.5 + 1.5 * tc_random(rng));
  double delta = pow(10.0, -5.0 + 2.0 * tc_random(rng)), lo = 0.01, hi = 1.0, th[3] = {0, 0, 0};
  double g;
  sphstab_form f = forms[(size_t)(3 * tc_random(rng)) % 3];
  sphstab_eos eos = tc_random(rng) < 0.5 ? SPHSTAB_EOS_LINEAR : SPHSTAB_EOS_TAIT;
  double scale = Ls[(size_t)(5 * tc_random(rng)) % 5];
  sphstab_params p, q;
  sphstab_scene *o, *sc;
  sphstab_cell cell;
  char what[260];
  int it;
  tc_base(&p, k, L->dim, L->l, hdx, 0.5, f,
          tc_random(rng) < 0.5 ? SPHSTAB_DENSITY_SUMMATION : SPHSTAB_DENSITY_CONTINUITY);
  p.integrator = (sphstab_integrator)((int)(3 * tc_random(rng)) % 3);
  p.eos = eos;
  p.gamma = 7.0;
  p.as_epsilon = lo;
  o = scene_or_exit(&p);
  tc_strain(&p, sphstab_scene_density(o), strain);
  sphstab_scene_set_params(o, &p);
  if (!(probe(o, p.dim, 1e-4) > PROBE_TOL)) {
    sphstab_scene_free(o);
    return 0; /* long waves stable at the smallest eps: no threshold here */
  }
  p.as_epsilon = hi;
  sphstab_scene_set_params(o, &p);
  if (!(probe(o, p.dim, 1e-4) <= PROBE_TOL)) {
    sphstab_scene_free(o);
    return 0;
  }
  for (it = 0; it < 50; it++) {
    p.as_epsilon = 0.5 * (lo + hi);
    sphstab_scene_set_params(o, &p);
    if (probe(o, p.dim, 1e-4) > PROBE_TOL)
      lo = p.as_epsilon;
    else
      hi = p.as_epsilon;
  }
  p.as_epsilon = lo * (1.0 - delta);
  p.dt = 0.05 * p.dx / sphstab_scene_sound_speed(o); /* below every other mode's limit */
  sphstab_scene_set_params(o, &p);
  if (!(scan_other(o, p.dim) <= PROBE_TOL)) {
    sphstab_scene_free(o);
    return 0; /* another band grows too (the paper's tensile instability): not this case */
  }
  q = eo_scaled(&p, scale);
  sc = scene_or_exit(&q);
  snprintf(what, sizeof what,
           "%s %s h/dx %.4g strain %.3g alpha %g %s %d form %d eos %d, units L = %g, eps* %.6g, "
           "delta %.2g",
           L->name, sphstab_kernel_name(k), hdx, strain, p.alpha,
           p.density == SPHSTAB_DENSITY_SUMMATION ? "summation" : "continuity", (int)p.integrator,
           (int)f, (int)eos, scale, lo, delta);
  check_int(sphstab_max_growth_k(sc, th, &g), SPHSTAB_OK, "%s: max_growth", what);
  check_true(g > 0.0, "%s: the fastest mode grows (rate %g at |k| %g)", what, g,
             sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]));
  check_true(grows_at(o, p.dim, th), "%s: the oracle: the fastest mode grows", what);
  if (getenv("VERBOSE"))
    printf("  %s: rate %g at |k| %g\n", what, g,
           sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]));
  /* In other units the criterion is out of range (header comment). */
  check_int(sphstab_cell_eval(sc, NULL,
                              scale == 1.0 ? SPHSTAB_CELL_ALL
                                           : SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH,
                              &cell),
            SPHSTAB_OK, "%s: cell", what);
  check_int((int)cell.verdict, SPHSTAB_CELL_UNSTABLE, "%s: the long-wave limit makes it unstable",
            what);
  check_true(cell.rate > 0.0, "%s: the map cell's mode grows (rate %g)", what, cell.rate);
  sphstab_scene_free(sc);
  sphstab_scene_free(o);
  return 1;
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv), want = tier == CHECK_FULL ? 24 : tier == CHECK_QUICK ? 1 : 2;
  int found = 0, i;
  unsigned long long rng = 4242;
  test_begin("an unstable long-wave band inside the grid's first cell: the fastest mode grows");
  for (i = 0; found < want && i < 40 * want; i++)
    found += run(&rng, tier == CHECK_FULL);
  check_true(found == want, "%d of %d scenes with a long-wave threshold (%d drawn)", found, want,
             i);
  test_end();
  return check_summary();
}
