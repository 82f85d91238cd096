/* test_as_lattices.c: how much artificial stress a fluid needs depends on the lattice: the as_epsilon intervals of the chain, the hexagonal and the square lattice, and the square lattice's transverse 2 dx mode, which the remedy drives, confirmed by the integrator. */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "sphstab.h"

/*
 * The setting of docs/guide.md, question 5 (per lattice): the cubic kernel
 * at h/dx 1.2, the symmetric form, summation density, no viscosity, the
 * leapfrog at c dt / h = 0.1, 1% tension (strain 1 - rho0/rho = -0.01),
 * Monaghan's artificial stress with n = 4, dp = dx and R per particle.
 *
 * 1. sphstab_stable_intervals along as_epsilon in [0, 2] on the chain, the
 *    hexagonal and the square lattice: one interval on the first two, none
 *    on the square lattice.  (The interval ends are the library's own
 *    numbers, printed for the guide, which quotes them; what is checked is
 *    their number and the verdict at a point inside and outside, and part 3
 *    holds the square lattice's answer against the integrator.)
 * 2. Why the square lattice fails: at the 2 dx mode theta = (pi, 0) the
 *    restoring matrix S is diagonal (the mode is longitudinal along x or
 *    transverse, k along x and the particles moving along y); without the
 *    remedy S_xx > 0 (the longitudinal mode grows), with eps = 0.3
 *    S_xx < 0 (the remedy stops it) and S_yy > 0 grows larger than it was:
 *    the remedy drives the transverse mode.
 * 3. The integrator, which never calls the analysis, on a periodic 16 x 16
 *    box: started on that mode's growing eigenvector
 *    (sphstab_sim_set_eigenmode_k at 1e-10 dx, nwave (8, 0)), the
 *    transverse projection grows at sphstab_growth_rate_k((pi, 0)) to
 *    1e-7 relative (the one-step Jacobian agrees with the amplification
 *    matrix to about 1e-8 of its norm, and 1100 steps from 1e-10 dx to
 *    1e-6 dx stay linear: the fit lands within 4e-9 on this machine), and
 *    the longitudinal projection stays below 1e-6 of it (the eigenvector
 *    is transverse).
 * 4. PySPH's rings setting (h and dp fixed at 1.5 dx0 and dx0, continuity
 *    density, rho0 = m / dx0^2) on the square lattice, which guide.md's
 *    `remedy_figdata rings --lattice square` finds unstable at every
 *    stretch: at eta = -0.001 the summation density is still above rho0
 *    (compression, where eps does nothing) and an oblique mode grows; at
 *    eta = -0.05 (tension) the fastest mode is the transverse (pi, 0).
 */

#define HDX 1.2
#define STRAIN -0.01
#define EPS 0.3
#define NBOX 16

static sphstab_params scene_params(sphstab_lattice lattice, double eps)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find("cubic");
  p.dim = lattice == SPHSTAB_LATTICE_CHAIN ? 1 : 2;
  p.lattice = lattice;
  p.h = HDX * p.dx;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.as_epsilon = eps;
  return p;
}

/* The scene of p at the strain with c dt / h = 0.1 (rho0 from the
 * estimator's density, dt from the sound speed at that state). */
static sphstab_scene *scene_at(sphstab_params *p)
{
  sphstab_scene *sc = sphstab_scene_alloc(p, NULL);
  if (sc == NULL)
    return NULL;
  p->rho0 = sphstab_scene_density(sc) * (1.0 - STRAIN);
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  p->dt = 0.1 * p->h / sphstab_scene_sound_speed(sc);
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  return sc;
}

static sphstab_verdict verdict_at(sphstab_lattice lattice, double eps)
{
  sphstab_params p = scene_params(lattice, eps);
  sphstab_scene *sc = scene_at(&p);
  sphstab_verdict v = SPHSTAB_UNSTABLE;
  double dt;
  if (sc == NULL || sphstab_stability(sc, &v, &dt) != SPHSTAB_OK)
    check_true(0, "verdict of lattice %d at eps %g", (int)lattice, eps);
  else if (v != SPHSTAB_UNSTABLE && p.dt > dt)
    v = SPHSTAB_UNSTABLE; /* the intervals' rule: dt <= dt_max as well */
  sphstab_scene_free(sc);
  return v;
}

static void intervals(void)
{
  static const struct {
    sphstab_lattice lattice;
    const char *name;
    size_t want;
  } cases[] = {{SPHSTAB_LATTICE_CHAIN, "chain", 1},
               {SPHSTAB_LATTICE_HEXAGONAL, "hexagonal", 1},
               {SPHSTAB_LATTICE_SQUARE, "square", 0}};
  size_t c;
  test_begin("artificial stress per lattice: the as_epsilon intervals at h/dx 1.2, 1% tension");
  for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    sphstab_params p = scene_params(cases[c].lattice, 0.0);
    sphstab_scene *sc = scene_at(&p);
    double b[8];
    size_t n = 0, i;
    check_true(sc != NULL, "%s scene", cases[c].name);
    sphstab_scene_free(sc);
    check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_AS_EPSILON, 0.0, 2.0, b, 4, &n), SPHSTAB_OK,
              "%s intervals", cases[c].name);
    check_true(n == cases[c].want, "%s: %zu intervals, want %zu", cases[c].name, n,
               cases[c].want);
    printf("  %s: as_epsilon stable on", cases[c].name);
    for (i = 0; i < n && i < 4; i++)
      printf(" [%.3g, %.3g]", b[2 * i], b[2 * i + 1]);
    printf("%s\n", n == 0 ? " no interval of [0, 2]" : "");
    if (n == 1) {
      /* Inside and outside the interval, by the verdict itself. */
      check_true(verdict_at(cases[c].lattice, 0.5 * (b[0] + b[1])) != SPHSTAB_UNSTABLE,
                 "%s stable inside", cases[c].name);
      check_true(verdict_at(cases[c].lattice, 0.5 * b[0]) == SPHSTAB_UNSTABLE,
                 "%s unstable below", cases[c].name);
    } else {
      check_true(verdict_at(cases[c].lattice, EPS) == SPHSTAB_UNSTABLE, "%s unstable at eps %g",
                 cases[c].name, EPS);
    }
  }
  test_end();
}

/* S_xx and S_yy of the square lattice's (pi, 0) mode at eps. */
static void s_pi0(double eps, double *sxx, double *syy, double *rate)
{
  sphstab_params p = scene_params(SPHSTAB_LATTICE_SQUARE, eps);
  sphstab_scene *sc = scene_at(&p);
  double th[2] = {M_PI, 0.0}, r[4], s[4];
  *sxx = *syy = *rate = NAN;
  if (sc == NULL)
    return;
  if (sphstab_rs_k(sc, th, r, s) == SPHSTAB_OK && sphstab_growth_rate_k(sc, th, rate) == SPHSTAB_OK) {
    *sxx = s[0];
    *syy = s[3];
    check_abs(s[1], 0.0, 1e-15 * fabs(s[0]), "S(pi, 0) is diagonal");
  }
  sphstab_scene_free(sc);
}

static void transverse(void)
{
  double sxx0, syy0, r0, sxx, syy, rate;
  test_begin("artificial stress on the square lattice: the (pi, 0) mode's longitudinal part damped, its transverse part driven");
  s_pi0(0.0, &sxx0, &syy0, &r0);
  s_pi0(EPS, &sxx, &syy, &rate);
  check_true(sxx0 > 0.0, "eps 0: S_xx %.4g > 0 (the longitudinal 2 dx mode grows)", sxx0);
  check_true(sxx < 0.0, "eps %g: S_xx %.4g < 0 (the remedy stops it)", EPS, sxx);
  check_true(syy > 0.0 && syy > 10.0 * syy0, "eps %g: S_yy %.4g > 10 x %.4g (it drives the transverse mode)",
             EPS, syy, syy0);
  printf("  square (pi, 0), (units dx = m = K = 1): eps 0: S_xx %.4g, S_yy %.3g (rate %.4g); "
         "eps %g: S_xx %.4g, S_yy %.4g (rate %.4g)\n",
         sxx0, syy0, r0, EPS, sxx, syy, rate);
  test_end();
}

static void confirmed(void)
{
  sphstab_params p = scene_params(SPHSTAB_LATTICE_SQUARE, EPS);
  sphstab_scene *sc = scene_at(&p);
  sphstab_sim *sim = NULL;
  static const long nw[2] = {NBOX / 2, 0};
  static const double ex[2] = {1.0, 0.0}, ey[2] = {0.0, 1.0};
  static double amp[1201];
  double th[2] = {M_PI, 0.0}, want = NAN, c, s, cx, sx, lmax = 0.0;
  sphstab_growth_fit fit;
  size_t i, nsteps = 1100;
  int st = SPHSTAB_OK;
  test_begin("artificial stress on the square lattice: the integrator grows the transverse (pi, 0) mode at the analysis' rate");
  check_true(sc != NULL, "scene");
  if (sc != NULL) {
    check_int(sphstab_growth_rate_k(sc, th, &want), SPHSTAB_OK, "the analysis' rate");
    sim = sphstab_sim_alloc(&p, NBOX, SPHSTAB_PERIODIC, &st);
    check_int(st, SPHSTAB_OK, "sim");
  }
  if (sim != NULL) {
    check_int(sphstab_sim_set_eigenmode_k(sim, sc, nw, 1e-10 * p.dx), SPHSTAB_OK, "eigenmode");
    for (i = 0; i <= nsteps && st == SPHSTAB_OK; i++) {
      if (i > 0)
        st = sphstab_sim_step(sim, 1);
      sphstab_sim_wave_amplitude(sim, nw, ey, SPHSTAB_FIELD_POSITION, &c, &s);
      sphstab_sim_wave_amplitude(sim, nw, ex, SPHSTAB_FIELD_POSITION, &cx, &sx);
      amp[i] = hypot(c, s);
      lmax = fmax(lmax, hypot(cx, sx) / amp[i]);
    }
    check_int(st, SPHSTAB_OK, "steps");
    check_int(sphstab_fit_growth(amp, nsteps + 1, p.dt, &fit), SPHSTAB_OK, "fit");
    check_rel(fit.rate, want, 1e-7, "measured rate %.7g against the analysis' %.7g", fit.rate, want);
    check_true(lmax < 1e-6, "the longitudinal part stays below 1e-6 of the transverse (%.2g)", lmax);
    check_true(amp[nsteps] > 1e3 * amp[0], "the mode grew by %.3g", amp[nsteps] / amp[0]);
    printf("  square, eps %g, 16 x 16 box, (pi, 0) transverse: measured %.7g, predicted %.7g per unit time\n",
           EPS, fit.rate, want);
  }
  sphstab_sim_free(sim);
  sphstab_scene_free(sc);
  test_end();
}

/* PySPH's rings setting (continuity density, h = 1.5 dx0, dp = dx0, eps
 * 0.3, R per particle, rho0 = m / dx0^2) on the square lattice stretched to
 * dx = dx0 (1 - eta): the fastest mode and the stress. */
static void rings_square(double eta, double *theta, double *rate, double *s, double *stress)
{
  sphstab_params p;
  sphstab_scene *sc;
  double r[4];
  sphstab_params_init(&p);
  p.dim = 2;
  p.lattice = SPHSTAB_LATTICE_SQUARE;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = SPHSTAB_DENSITY_CONTINUITY;
  p.dx = 1.0 - eta;
  p.h = 1.5;
  p.as_dp = 1.0;
  p.rho0 = 1.0;
  p.as_epsilon = EPS;
  p.dt = 1e-3;
  sc = sphstab_scene_alloc(&p, NULL);
  *rate = *stress = NAN;
  if (sc == NULL || sphstab_max_growth_k(sc, theta, rate) != SPHSTAB_OK ||
      sphstab_rs_k(sc, theta, r, s) != SPHSTAB_OK)
    check_true(0, "rings scene at eta %g", eta);
  else
    *stress = sphstab_scene_stress(sc);
  sphstab_scene_free(sc);
}

static void rings(void)
{
  double th[2], rate, s[4], stress;
  test_begin("PySPH's rings on the square lattice: compression at 0.1% stretch, the transverse 2 dx mode beyond");
  rings_square(-0.001, th, &rate, s, &stress);
  check_true(stress < 0.0, "eta -0.001: the summation density is above rho0 (stress %.3g < 0)", stress);
  check_true(rate > 0.0 && th[0] > 0.1 && th[0] < 0.9 * M_PI && fabs(th[1]) > 0.1,
             "eta -0.001: an oblique mode grows (theta/pi %.3g %.3g, rate %.3g)", th[0] / M_PI,
             th[1] / M_PI, rate);
  printf("  rings, square, eta -0.001: stress %.3g (compression), fastest theta/pi (%.3f, %.3f), rate %.3g\n",
         stress, th[0] / M_PI, th[1] / M_PI, rate);
  rings_square(-0.05, th, &rate, s, &stress);
  check_true(stress > 0.0 && rate > 0.0, "eta -0.05: tension (%.3g), growing (%.3g)", stress, rate);
  check_abs(fabs(th[0]), M_PI, 1e-6, "eta -0.05: the fastest mode at theta_x = pi");
  check_abs(th[1], 0.0, 1e-6, "eta -0.05: theta_y = 0");
  check_true(s[0] < 0.0 && s[3] > 0.0, "eta -0.05: S_xx %.3g < 0 < S_yy %.3g (transverse)", s[0], s[3]);
  printf("  rings, square, eta -0.05: stress %.3g, fastest (pi, 0) transverse: S_xx %.3g, S_yy %.3g, rate %.3g\n",
         stress, s[0], s[3], rate);
  test_end();
}

int main(int argc, char **argv)
{
  /* The interval scans (part 1, about 8 s of CPU) in make test and --full;
   * the quick tier (SPHSTAB_TEST_QUICK=1: the sanitizers' runs, and
   * test_remedy_docs.sh, which reads the other parts' numbers) leaves
   * them out. */
  if (check_tier(argc, argv) != CHECK_QUICK)
    intervals();
  transverse();
  confirmed();
  rings();
  return check_summary();
}
