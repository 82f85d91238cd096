/* test_general_roots.c: the general eigen path (viscosity off the symmetry lines, KDK, PEC, per-particle artificial stress) against oracles that do not use its code, over random scenes, scales and dt from 1e-300 to 1e300 */
#include <stdio.h>

#include "check.h"
#include "oracle_eig.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * Each part draws random scenes of the general path (tests/oracle_eig.h:
 * 2D and 3D lattices, every kernel, form, estimator, EOS, tension and
 * compression, viscosity or per-particle artificial stress, the four
 * integrators) and holds the library's per-mode answers against dgeev on
 * its own matrices, and its searches against the same oracle on a dense
 * scan.  Tolerances (the oracle is dgeev: an eigenvalue off by about
 * eps |A| kappa, kappa its condition number, below 1e4 at |k| >= 0.3):
 *
 *   FACTOR_TOL 1e-9   of max(1, |lambda|max) at c dt / dx in [1e-6, 1e15]
 *                     (|A| < 10 up to 1.5; beyond, |A| and |lambda|max
 *                     grow together, as (c dt / dx)^2), 1e-7 more at a
 *                     zero mode of S (tests/oracle_eig.h);
 *   SEMI_TOL   1e-9   of the scale sqrt|S| + |R| of the semi-discrete roots,
 *                     and sqrt(1e3 eps |S|) more at a zero mode of S (the
 *                     companion's double root 0, split so by dgeev);
 *   the rate at tiny dt: ln|lambda| / dt = Re nu + O(dt |nu|^2), so within
 *              SEMI_TOL scale + 2 dt scale^2 of the semi-discrete rate;
 *   HUGE_TOL   1e-9   relative, of ln|lambda|max at c dt / dx >= 1e15
 *              (the dominant root has kappa ~ 1 there);
 *   SCALE_TOL  1e-9   of the rate's scale between a scene and its copy in
 *              other units (2^+-300, 10^+-150: the inputs' rounding moves
 *              the answers by a few eps, a near-marginal one by more);
 *   STEP_TOL   1e-8   on |lambda| <= 1 at 0.999 dt_max (the scan keeps
 *              |k| >= 0.1, where no root is within 1e-4 of another).
 *
 * Before the fix (0.2.0's general path, absolute noise bounds, KDK on its
 * lambda matrix): the tiny-dt rates of KDK (0 below c dt / dx = 1e-13,
 * digits lost from 1e-7), the huge-dt factors of KDK (1 where |lambda| is
 * 1e198), the stable scenes' fastest rate (4e-8 > 0, FCC KDK) and their
 * dt_max (0 for viscous PEC scenes, with and without artificial stress)
 * failed.
 */

#define FACTOR_TOL EO_FACTOR_TOL
#define SEMI_TOL 1e-9
#define HUGE_TOL 1e-9
#define SCALE_TOL 1e-9
#define STEP_TOL 1e-8

static int tier;

/* A random scene of the general path, or the next one when planning fails. */
static sphstab_scene *draw(unsigned long long *rng, int three_d, sphstab_params *p, char *what)
{
  sphstab_scene *sc;
  while ((sc = eo_scene(rng, three_d, p, what)) == NULL)
    ;
  return sc;
}

/* R and S of the scene sc and of its copy s2 in units of L (R in 1/T, S
 * in 1/T^2: times L and L^2 back in sc's units) at th: equal to RS_TOL of
 * the largest entry of each, the normwise accuracy of a matrix in the
 * caller's units (its smaller entries may be subnormal there: at
 * L = 1e150 in 3D the round-off parts of S, 1e-18 of it, are). */
#define RS_TOL 1e-12
static void rs_scaled(const sphstab_scene *sc, const sphstab_scene *s2, int d, const double *th,
                      double L, const char *what)
{
  double R[9], S[9], R2[9], S2[9], rm = 0.0, sm = 0.0, re = 0.0, se = 0.0;
  int i;
  check_int(sphstab_rs_k(sc, th, R, S), SPHSTAB_OK, "%s: rs_k", what);
  check_int(sphstab_rs_k(s2, th, R2, S2), SPHSTAB_OK, "%s: rs_k, L = %g", what, L);
  for (i = 0; i < d * d; i++) {
    rm = fmax(rm, fabs(R[i]));
    sm = fmax(sm, fabs(S[i]));
    re = fmax(re, fabs(R2[i] * L - R[i]));
    se = fmax(se, fabs(S2[i] * L * L - S[i]));
  }
  check_true(re <= RS_TOL * rm && se <= RS_TOL * sm,
             "%s: R and S in units of L = %g: differences %.3g and %.3g of their largest entries",
             what, L, rm > 0.0 ? re / rm : re, sm > 0.0 ? se / sm : se);
}

/* The factor and rate of random modes against dgeev on the amplification
 * matrix, and in other units, at c dt / dx drawn by turns from three
 * bands of log10: the ordinary [-3, 0.2] and the two that the tiny-dt and
 * huge-dt parts leave out, [-6, -3] and [0.2, 15]. */
static void test_factor_rate(void)
{
  static const double Ls[] = {0x1p300, 0x1p-300, 1e150, 1e-150};
  static const double band[3][2] = {{-3.0, 0.2}, {-6.0, -3.0}, {0.2, 15.0}};
  unsigned long long rng = 20211;
  int i, n = tier == CHECK_FULL ? 600 : tier == CHECK_QUICK ? 12 : 48;
  test_begin("growth factor and rate at c dt/dx in [1e-6, 1e15] against dgeev, and in other units");
  for (i = 0; i < n; i++) {
    sphstab_params p, q;
    char what[160];
    sphstab_scene *sc = draw(&rng, i % 4 == 3, &p, what), *s2;
    double th[3], f, g, f2, g2, L = Ls[i % 4];
    const double *b = band[i % 3];
    eo_set_cfl(sc, &p, pow(10.0, b[0] + (b[1] - b[0]) * tc_random(&rng)));
    eo_direction(&rng, p.dim, 0.3 + 2.2 * tc_random(&rng), th);
    if (!eo_check_factor(sc, &p, th, what, &f, &g)) {
      sphstab_scene_free(sc);
      continue;
    }
    q = eo_scaled(&p, L);
    s2 = scene_or_exit(&q);
    check_int(sphstab_growth_factor_k(s2, th, &f2), SPHSTAB_OK, "%s: factor, L = %g", what, L);
    check_int(sphstab_growth_rate_k(s2, th, &g2), SPHSTAB_OK, "%s: rate, L = %g", what, L);
    check_abs(f2, f, SCALE_TOL * f, "%s: factor in units of L = %g", what, L);
    check_abs(g2 * L, g, SCALE_TOL * (fabs(g) + 1.0 / p.dt), "%s: rate L, L = %g", what, L);
    rs_scaled(sc, s2, p.dim, th, L, what);
    sphstab_scene_free(s2);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* Tiny dt: the rate tends to the semi-discrete rate of the companion. */
static void test_tiny_dt(void)
{
  unsigned long long rng = 777;
  int i, n = tier == CHECK_FULL ? 400 : tier == CHECK_QUICK ? 8 : 32;
  test_begin("tiny dt (c dt/dx 1e-300..1e-6): the rate tends to dgeev's semi-discrete rate");
  for (i = 0; i < n; i++) {
    sphstab_params p;
    char what[160];
    sphstab_scene *sc = draw(&rng, i % 4 == 3, &p, what);
    double th[3], g, gs, gor, scale, zero, cfl = pow(10.0, -6.0 - 294.0 * tc_random(&rng));
    eo_set_cfl(sc, &p, cfl);
    eo_direction(&rng, p.dim, 0.3 + 2.2 * tc_random(&rng), th);
    if (eo_semi(sc, th, &gor, &scale, &zero) != 0) {
      check_true(0, "%s: the oracle's companion", what);
      sphstab_scene_free(sc);
      continue;
    }
    if (p.density == SPHSTAB_DENSITY_CONTINUITY)
      gor = fmax(gor, 0.0); /* the neutral root */
    check_int(sphstab_growth_rate_k(sc, th, &g), SPHSTAB_OK, "%s: rate", what);
    check_int(sphstab_growth_semidiscrete_k(sc, th, &gs), SPHSTAB_OK, "%s: semi", what);
    check_abs(gs, gor, SEMI_TOL * scale + zero, "%s: semi-discrete rate", what);
    check_abs(g, gor, SEMI_TOL * scale + zero + 2.0 * p.dt * scale * scale,
              "%s: rate at c dt/dx = %g -> semi-discrete rate", what, cfl);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* The leading root at huge dt, from the oracle's semi-discrete matrices:
 * the leapfrog's and KDK's largest roots are dt^2 times those of
 * S - hr R / dt (hr 1 and 3/2), PEC's 3/2 dt omega, EPEC's
 * P(dt omega) = 1 + dt omega + (dt omega)^2 / 2, so (dt |omega|)^2 / 2
 * for the largest |omega| (the relative corrections are below about
 * 2 / (c dt / dx) < 1e-14 here). */
static int huge_oracle(const sphstab_scene *sc, const sphstab_params *p, const double *th,
                       double *ln)
{
  double R[9], S[9], c[36], re[6], im[6], m = 0.0;
  int d = p->dim, i, j;
  if (sphstab_rs_k(sc, th, R, S) != SPHSTAB_OK)
    return -1;
  if (p->integrator == SPHSTAB_INTEGRATOR_PEC || p->integrator == SPHSTAB_INTEGRATOR_EPEC) {
    memset(c, 0, sizeof c);
    for (i = 0; i < d; i++) {
      c[i * 2 * d + d + i] = 1.0;
      for (j = 0; j < d; j++) {
        c[(d + i) * 2 * d + j] = S[i * d + j];
        c[(d + i) * 2 * d + d + j] = -R[i * d + j];
      }
    }
    if (eo_eig(c, (size_t)(2 * d), re, im) != 0)
      return -1;
    for (i = 0; i < 2 * d; i++)
      m = fmax(m, hypot(re[i], im[i]));
    *ln = p->integrator == SPHSTAB_INTEGRATOR_PEC ? log(1.5 * p->dt) + log(m)
                                                  : 2.0 * (log(p->dt) + log(m)) - log(2.0);
    return 0;
  }
  for (i = 0; i < d * d; i++)
    c[i] = S[i] - (p->integrator == SPHSTAB_INTEGRATOR_KDK ? 1.5 : 1.0) * R[i] / p->dt;
  if (eo_eig(c, (size_t)d, re, im) != 0)
    return -1;
  for (i = 0; i < d; i++)
    m = fmax(m, hypot(re[i], im[i]));
  *ln = 2.0 * log(p->dt) + log(m);
  return 0;
}

/* Huge dt: the factor against dgeev where the matrix is representable,
 * the rate against the leading root everywhere (EPEC's too beyond
 * c dt / dx 10^154.5, where its lambda ~ (dt omega)^2 / 2 overflows and
 * ln|lambda| does not). */
static void test_huge_dt(void)
{
  unsigned long long rng = 4242;
  int i, n = tier == CHECK_FULL ? 400 : tier == CHECK_QUICK ? 8 : 32;
  test_begin(
      "huge dt (c dt/dx 1e15..1e300): the factor against dgeev, the rate against the leading root");
  for (i = 0; i < n; i++) {
    sphstab_params p;
    char what[160];
    sphstab_scene *sc = draw(&rng, i % 4 == 3, &p, what);
    double top = i % 2 ? 85.0 : 285.0;
    double th[3], g, f, lmax, ln, cfl = pow(10.0, 15.0 + top * tc_random(&rng));
    eo_set_cfl(sc, &p, cfl);
    eo_direction(&rng, p.dim, 0.3 + 2.2 * tc_random(&rng), th);
    check_int(sphstab_growth_rate_k(sc, th, &g), SPHSTAB_OK, "%s: rate", what);
    if (cfl <= 1e100 && eo_factor(sc, th, &lmax) == 0) {
      check_int(sphstab_growth_factor_k(sc, th, &f), SPHSTAB_OK, "%s: factor", what);
      check_rel(f, lmax, HUGE_TOL * fabs(log(lmax)), "%s: factor at c dt/dx = %g", what, cfl);
    }
    if (huge_oracle(sc, &p, th, &ln) == 0)
      check_rel(g * p.dt, ln, HUGE_TOL, "%s: rate dt = ln|lambda|max at c dt/dx = %g", what, cfl);
    else
      check_true(0, "%s: the oracle", what);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* The largest |lambda| over a dense scan of the zone's box (|k| >= 0.1 from
 * the origin; the box [-pi, pi]^d holds no other reciprocal point within
 * 0.1 of it on these lattices) and at the extra mode kx (NULL: none). */
static double scan_max(const sphstab_scene *sc, int d, int m, const double *kx)
{
  double best = 0.0, th[3] = {0, 0, 0}, l;
  int i[3], a, tot = 1;
  for (a = 0; a < d; a++)
    tot *= m;
  for (i[0] = 0; i[0] < tot; i[0]++) {
    int c = i[0], n2 = 0;
    double k2 = 0.0;
    for (a = 0; a < d; a++) {
      th[a] = -M_PI + 2.0 * M_PI * ((double)(c % m) + 0.5) / (double)m;
      c /= m;
      k2 += th[a] * th[a];
    }
    (void)n2;
    if (k2 < 0.01)
      continue;
    if (eo_factor(sc, th, &l) == 0)
      best = fmax(best, l);
  }
  if (kx != NULL && eo_factor(sc, kx, &l) == 0)
    best = fmax(best, l);
  return best;
}

/* A stable scene: its fastest rate below dt_max is not positive, a viscous
 * scene has dt_max > 0, and dt_max brackets the oracle's |lambda| = 1. */
static void check_stable(sphstab_scene *sc, sphstab_params *p, const char *what, double u)
{
  sphstab_verdict v;
  double dtm, dtm2, th[3], g, l;
  int m = p->dim == 2 ? 24 : 8;
  if (sphstab_stability(sc, &v, &dtm) != SPHSTAB_OK || v != SPHSTAB_STABLE)
    return;
  if (p->alpha > 0.0)
    check_true(dtm > 0.0, "%s: a stable viscous scene has dt_max > 0 (got %g)", what, dtm);
  if (!(dtm > 0.0 && dtm < HUGE_VAL))
    return;
  p->dt = u * dtm;
  sphstab_scene_set_params(sc, p);
  check_int(sphstab_max_growth_k(sc, th, &g), SPHSTAB_OK, "%s: max_growth", what);
  check_true(g <= 0.0, "%s: stable at dt = %g dt_max: fastest rate %g <= 0", what, u, g);
  check_int(sphstab_stability(sc, &v, &dtm2), SPHSTAB_OK, "%s: stability", what);
  check_rel(dtm2, dtm, 1e-9, "%s: dt_max does not depend on dt", what);
  p->dt = 0.999 * dtm;
  sphstab_scene_set_params(sc, p);
  l = scan_max(sc, p->dim, m, NULL);
  check_true(l <= 1.0 + STEP_TOL, "%s: |lambda| <= 1 at 0.999 dt_max (max %.17g)", what, l);
  p->dt = 1.001 * dtm;
  sphstab_scene_set_params(sc, p);
  if (sphstab_max_growth_k(sc, th, &g) == SPHSTAB_OK) {
    l = scan_max(sc, p->dim, m, th);
    check_true(l > 1.0, "%s: |lambda| > 1 somewhere at 1.001 dt_max (max %.17g)", what, l);
  }
}

/* Random stable scenes (compression mostly) of the general path; 3D ones
 * in the deep tier (their searches take seconds). */
static void test_stable(void)
{
  unsigned long long rng = 99;
  int i, found = 0, want = tier == CHECK_FULL ? 60 : tier == CHECK_QUICK ? 2 : 5;
  test_begin(
      "stable scenes: fastest rate <= 0 below dt_max, dt_max > 0 and bracketing |lambda| = 1");
  for (i = 0; found < want && i < 50 * want; i++) {
    sphstab_params p;
    char what[160];
    sphstab_scene *sc = draw(&rng, tier == CHECK_FULL && i % 5 == 4, &p, what);
    sphstab_verdict v;
    double dtm;
    if (sphstab_stability(sc, &v, &dtm) == SPHSTAB_OK && v == SPHSTAB_STABLE) {
      found++;
      check_stable(sc, &p, what, 0.1 + 0.85 * tc_random(&rng));
    }
    sphstab_scene_free(sc);
  }
  check_true(found == want, "found %d of %d stable scenes (%d drawn)", found, want, i);
  test_end();
}

/* Random elastic solids (oracle_eig.h's eo_solid: a deviatoric prestress
 * on the general path, or a rank-one uniaxial stress whose zone-boundary
 * modes are neutral; viscosity on and off): the factor and rate of random
 * modes against dgeev, and the one search's answers against each other:
 * unstable has dt_max 0 and a growing fastest mode; marginal at dt <=
 * dt_max a fastest rate of exactly 0 (the neutral double root is exact:
 * 0.3.0 before its fix gave 1e-16 to 3e-7 here); stable at dt <= dt_max a
 * fastest rate <= 0 and dgeev's |lambda| <= 1 + FACTOR_TOL + EO_ZERO_TOL
 * at that mode.  3D solids in the deep tier (their searches take a
 * second). */
static void test_solids(void)
{
  unsigned long long rng = 31337;
  int i, n = tier == CHECK_FULL ? 60 : tier == CHECK_QUICK ? 3 : 12, count[3] = {0, 0, 0};
  test_begin("random solids: factor and rate against dgeev; verdict, dt_max and the fastest rate "
             "agree (marginal: exactly 0)");
  for (i = 0; i < n; i++) {
    sphstab_params p;
    char what[240];
    sphstab_scene *sc = draw(&rng, tier == CHECK_FULL && i % 5 == 4, &p, what);
    sphstab_verdict v;
    double th[3], f, g, dtm, l;
    int k;
    if (eo_solid(&rng, sc, &p, what) != 0) {
      sphstab_scene_free(sc);
      continue;
    }
    eo_set_cfl(sc, &p, 0.05 + 0.45 * tc_random(&rng));
    for (k = 0; k < 2; k++) {
      eo_direction(&rng, p.dim, 0.3 + 2.2 * tc_random(&rng), th);
      eo_check_factor(sc, &p, th, what, &f, &g);
    }
    if (sphstab_stability(sc, &v, &dtm) != SPHSTAB_OK ||
        sphstab_max_growth_k(sc, th, &g) != SPHSTAB_OK) {
      check_true(0, "%s: the searches", what);
      sphstab_scene_free(sc);
      continue;
    }
    count[v]++;
    if (v == SPHSTAB_UNSTABLE) {
      check_true(dtm == 0.0 && g > 0.0, "%s: unstable, dt_max %g = 0, rate %g > 0", what, dtm, g);
    } else if (p.dt <= dtm) {
      if (v == SPHSTAB_MARGINAL)
        check_true(g == 0.0, "%s: marginal at dt <= dt_max: fastest rate %g == 0", what, g);
      else
        check_true(g <= 0.0, "%s: stable at dt <= dt_max: fastest rate %g <= 0", what, g);
      if (eo_factor(sc, th, &l) == 0)
        check_true(l <= 1.0 + FACTOR_TOL + EO_ZERO_TOL, "%s: dgeev |lambda| %.17g <= 1 there",
                   what, l);
    }
    sphstab_scene_free(sc);
  }
  /* The draws of make test and the deep tier meet a marginal solid (the
   * case this test is for); the quick tier's three (the sanitizer run)
   * need not. */
  if (tier != CHECK_QUICK)
    check_true(count[SPHSTAB_MARGINAL] > 0, "verdicts met: %d stable, %d marginal, %d unstable",
               count[0], count[1], count[2]);
  test_end();
}

/* Random unstable fluids: eo_scene's draws (2D and 3D lattices, kernel,
 * h/dx, form, estimator, EOS, the four integrators, viscosity or
 * per-particle artificial stress) put in tension (the polytrope, whose
 * pressure is never negative, as drawn), viscosity off in half of them,
 * c dt / dx 0.05..0.5.  Where the verdict is UNSTABLE (a mode with s > 0,
 * which grows for every dt under every integrator), dt_max is 0 and the
 * fastest mode at this dt grows: its rate is > 0 and dgeev's max |lambda|
 * of the amplification matrix there is > 1 + FACTOR_TOL, a growth told
 * from dgeev's round-off (below 1e-11 at these modes, |k| >= 0.11; the
 * smallest growth met, |lambda| - 1 = 1.3e-5 in the deep tier, is 1e4
 * times FACTOR_TOL, and a neutral mode can pass 1 by an ulp); away
 * from the long waves (|k| >= 0.3) also the fastest rate dt = dgeev's
 * ln|lambda|max at that mode, to FACTOR_TOL (and EO_ZERO_TOL at a zero
 * mode of S), as eo_check_factor holds the per-mode rate. */
static void test_unstable(void)
{
  unsigned long long rng = 27182;
  int i, found = 0, want = tier == CHECK_FULL ? 120 : tier == CHECK_QUICK ? 2 : 12;
  test_begin("random unstable fluids: dt_max = 0, the fastest mode grows (rate > 0, dgeev's "
             "|lambda| > 1 + 1e-9 there)");
  for (i = 0; found < want && i < 20 * want; i++) {
    sphstab_params p;
    char what[200];
    sphstab_scene *sc = draw(&rng, i % 4 == 3, &p, what);
    sphstab_verdict v;
    double rho = sphstab_scene_density(sc), eta = 1.0 - p.rho0 / rho, th[3] = {0, 0, 0};
    double g, dtm, l, gs, scale, zero;
    size_t len = strlen(what);
    if (p.eos != SPHSTAB_EOS_POLYTROPE && eta > 0.0)
      tc_strain(&p, rho, -eta);
    if (tc_random(&rng) < 0.5)
      p.alpha = 0.0;
    snprintf(what + len, sizeof what - len, ", strain now %.3g, alpha now %g", 1.0 - p.rho0 / rho,
             p.alpha);
    if (sphstab_scene_set_params(sc, &p) != SPHSTAB_OK ||
        eo_set_cfl(sc, &p, 0.05 + 0.45 * tc_random(&rng)) != SPHSTAB_OK ||
        sphstab_stability(sc, &v, &dtm) != SPHSTAB_OK || v != SPHSTAB_UNSTABLE) {
      sphstab_scene_free(sc);
      continue;
    }
    found++;
    check_int(sphstab_max_growth_k(sc, th, &g), SPHSTAB_OK, "%s: max_growth", what);
    check_true(dtm == 0.0, "%s: unstable: dt_max %g = 0", what, dtm);
    check_true(g > 0.0, "%s: unstable: the fastest rate %g > 0", what, g);
    check_int(eo_factor(sc, th, &l), 0, "%s: the oracle", what);
    check_true(l > 1.0 + FACTOR_TOL,
               "%s: dgeev's |lambda|max %.17g > 1 + FACTOR_TOL at the fastest mode", what, l);
    if (th[0] * th[0] + th[1] * th[1] + th[2] * th[2] >= 0.09 &&
        eo_semi(sc, th, &gs, &scale, &zero) == 0)
      check_abs(g * p.dt, log(l), (FACTOR_TOL * l + (zero > 0.0 ? EO_ZERO_TOL : 0.0)) / l,
                "%s: the fastest rate dt = dgeev's ln|lambda|max there", what);
    if (getenv("VERBOSE"))
      printf("  %s: rate dt %.3g, dgeev |lambda| - 1 %.3g at |k| %.3g\n", what, g * p.dt, l - 1.0,
             sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]));
    sphstab_scene_free(sc);
  }
  check_true(found == want, "found %d of %d unstable scenes (%d drawn)", found, want, i);
  test_end();
}

/* The cases as they were first found wrong, each as found. */
static void test_cases(void)
{
  sphstab_params p;
  sphstab_scene *sc;
  double th[2] = {0.7, 0.3}, g, gor, scale, f, lmax = 0.0;
  static const double cfls[] = {1e-7, 1e-9, 1e-11, 1e-13, 1e-20};
  static const double huge[] = {1e15, 1e50, 1e100};
  size_t i;
  test_begin("the cases first found wrong: KDK at tiny and huge dt, a stable PEC scene's dt_max, "
             "R and S of a 3D scene in units of 1e150");
  /* A growing viscous mode off the symmetry lines (square, cubic, h 1.3 dx,
   * symmetric form, summation, tension, alpha 1): 0.2.0's KDK lost digits
   * from c dt/dx = 1e-7 and said 0 from 1e-13, and factor 1 at 1e15. */
  tc_base(&p, NULL, 2, SPHSTAB_LATTICE_SQUARE, 1.3, 1.0, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  p.integrator = SPHSTAB_INTEGRATOR_KDK;
  sc = scene_or_exit(&p);
  tc_strain(&p, sphstab_scene_density(sc), -0.01);
  sphstab_scene_set_params(sc, &p);
  eo_semi(sc, th, &gor, &scale, NULL);
  for (i = 0; i < sizeof cfls / sizeof cfls[0]; i++) {
    eo_set_cfl(sc, &p, cfls[i]);
    check_int(sphstab_growth_rate_k(sc, th, &g), SPHSTAB_OK, "rate");
    check_abs(g, gor, SEMI_TOL * scale + 2.0 * p.dt * scale * scale,
              "KDK, c dt/dx = %g: rate %g -> semi-discrete %g", cfls[i], g, gor);
  }
  for (i = 0; i < sizeof huge / sizeof huge[0]; i++) {
    eo_set_cfl(sc, &p, huge[i]);
    check_int(sphstab_growth_factor_k(sc, th, &f), SPHSTAB_OK, "factor");
    check_int(eo_factor(sc, th, &lmax), 0, "oracle");
    check_rel(f, lmax, HUGE_TOL * log(lmax), "KDK, c dt/dx = %g: factor", huge[i]);
  }
  sphstab_scene_free(sc);
  /* A stable viscous PEC scene (square, Wendland C2, h 0.9 dx, symmetric
   * form, compression, with and without per-particle artificial stress):
   * 0.2.0 gave dt_max = 0, the long-wave damping cleaned to 0 as noise. */
  for (i = 0; i < 2; i++) {
    char what[64];
    tc_base(&p, sphstab_kernel_find("wendland-c2"), 2, SPHSTAB_LATTICE_SQUARE, 0.9, 1.0,
            SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    p.integrator = SPHSTAB_INTEGRATOR_PEC;
    p.as_epsilon = i ? 0.3 : 0.0;
    sc = scene_or_exit(&p);
    tc_strain(&p, sphstab_scene_density(sc), i ? -0.02 : 0.02);
    sphstab_scene_set_params(sc, &p);
    snprintf(what, sizeof what, "PEC, Wendland C2, %s",
             i ? "artificial stress, tension" : "compression");
    check_stable(sc, &p, what, 0.5);
    sphstab_scene_free(sc);
  }
  /* R and S of a 3D scene in units of L = 1e150 (FCC, quartic, h 1.127
   * dx, per-particle artificial stress, compression): the round-off parts
   * of S, 1e-18 of it, are subnormal there, and sphstab_rs_k refused every
   * mode (EDOM) where the rate and the verdict answered. */
  {
    sphstab_params q;
    sphstab_scene *s2;
    double k3[3] = {2.0, 0.0, 0.0};
    tc_base(&p, sphstab_kernel_find("quartic"), 3, SPHSTAB_LATTICE_FCC, 1.127, 0.0,
            SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    p.as_epsilon = 0.01;
    sc = scene_or_exit(&p);
    tc_strain(&p, sphstab_scene_density(sc), -0.0176);
    sphstab_scene_set_params(sc, &p);
    eo_set_cfl(sc, &p, 0.05);
    q = eo_scaled(&p, 1e150);
    s2 = scene_or_exit(&q);
    rs_scaled(sc, s2, 3, k3, 1e150, "FCC quartic, per-particle artificial stress");
    sphstab_scene_free(s2);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* 3D FCC, Wendland C4, h 1.1 dx, KDK, compression: stable, and 0.2.0's
 * fastest rate at 0.5 dt_max was 2.8e-8 at |k| ~ 1e-7 (the long-wave double
 * root split by sqrt(eps)).  The deep tier only: an FCC search. */
static void test_fcc_case(void)
{
  sphstab_params p;
  sphstab_scene *sc;
  test_begin("the case first found wrong: a stable FCC KDK scene's fastest rate is not positive");
  tc_base(&p, sphstab_kernel_find("wendland-c4"), 3, SPHSTAB_LATTICE_FCC, 1.1, 1.0,
          SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
  p.integrator = SPHSTAB_INTEGRATOR_KDK;
  sc = scene_or_exit(&p);
  tc_strain(&p, sphstab_scene_density(sc), 0.02);
  sphstab_scene_set_params(sc, &p);
  check_stable(sc, &p, "FCC Wendland C4 KDK", 0.5);
  sphstab_scene_free(sc);
  test_end();
}

int main(int argc, char **argv)
{
  tier = check_tier(argc, argv);
  test_cases();
  test_factor_rate();
  test_tiny_dt();
  test_huge_dt();
  test_stable();
  test_solids();
  test_unstable();
  if (tier == CHECK_FULL)
    test_fcc_case();
  return check_summary();
}
