/* test_scheme_jacobian.c: the integrator's one-step Jacobian = sphstab_amplification(_k) for every scheme (remedies, EOS, integrators), and each remedy's own term, in 1D and on every lattice. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "jacobian.h"

/*
 * The test: for every kernel, form, density, h/dx
 * {1.3, 1.7, 2.2}, strain +-0.02, alpha {0, 0.5}, artificial stress
 * {off, eps 0.2, eps 0.3} x {per-particle, frozen R} with n = 4, XSPH
 * {0, 0.5}, each EOS and each integrator, the Jacobian of one step of the
 * integrator (tests/jacobian.h) equals sphstab_amplification_k to 1e-8
 * of the matrix norm, on the chain and on every lattice (the waves of
 * tests/cases.h: a zone-boundary point, a second symmetry point, an
 * oblique wave; 1D: theta = pi, 5 and 13 of 48).
 *
 * The settings of a case beyond the list, fixed so that each
 * takes part: per-particle R with eps_c = eps/2 (active in compression),
 * frozen R with eps_c = 0 (the artificial stress then inert in
 * compression: its difference must vanish exactly); the Tait EOS with
 * gamma 7 and P_b = 0.013 K, the polytrope with gamma 1.4 (always in
 * compression: P > 0); dp = dx.
 *
 * The remedy's own term: for a case with the artificial stress (or XSPH),
 * the Jacobian and the matrix without it (the same case, as_epsilon =
 * as_epsilon_c = 0, or xsph_epsilon = 0) are subtracted from those with
 * it; the differences agree to DIFF_TOL of the difference's size.  Why
 * DIFF_TOL = 1e-5: the two Jacobians share the base state and all but the
 * remedy's operations, so most of their round-off cancels in the
 * difference; measured against a test-local linearisation of the spec
 * (not part of the tree) over the stratified subset, the worst error of a
 * difference was 8.8e-9 of its size on the chain (11232 differences) and
 * 8.9e-7 in 2D/3D (FCC, a difference of 9e-5 ||A||; 117 differences), so
 * 1e-5 leaves a factor of ten; a missing, mis-signed or mis-scaled remedy
 * term is an O(1) error of the difference.  Where the matrices do not
 * differ at all (inert artificial stress) the Jacobians must not differ
 * either, to SAME_TOL = 1e-12 of ||A|| (measured: exactly 0; they are
 * computed by the same operations but a term (R_I + R_J) f^n = 0 added to
 * each pair factor).  The analysis builds a scene with a remedy by the
 * general scheme matrix (lib/scheme/integrators.c) and one without it by the
 * leapfrog's own expressions, so an inert artificial stress can leave the
 * matrices different by round-off (measured up to 1.8e-17 of ||A||, 2D/3D
 * with continuity density): a difference of at most SAME_TOL of ||A|| is
 * no remedy term, and is held to the inert rule (the Jacobians' difference
 * within SAME_TOL of ||A||), not divided by its own round-off size.
 *
 * Why the harness's eps is 1e-6 (not the 5e-8 of tests/test_nd_jacobian.c):
 * with the polytrope the background stress is about rho c^2 / gamma, 35 to
 * 50 times that of the linear EOS at 2% strain, and the round-off of the
 * force sums divided by eps reached 6.5e-8 of ||A|| at eps = 5e-8 (KDK,
 * theta = pi, where the kernel sums cancel); at eps = 1e-6 the worst error
 * over the whole 1D product is 2.9e-9 (4e-6: 3.3e-9, the O(eps^2)
 * truncation appearing).  The leak (the response outside the wave) is
 * then second order, about 20 eps relative: LEAK_TOL = 1e-3 still fails a
 * linear response outside the wave, which is O(1).
 *
 * The product of all those settings is too large for make test (the
 * whole 1D product, 103680 cases, is 311040 Jacobians), so the program has
 * tiers, chosen by a flag or SPHSTAB_TEST_QUICK:
 *   (none)        make test: 1D, the 90 scheme settings (5 artificial
 *                 stress x 2 XSPH x 3 EOS x 3 integrators, so every pair of
 *                 remedy, EOS and integrator values), kernel, form,
 *                 density, h/dx, strain, alpha and the wave cycled so that
 *                 every value of each appears; 2D/3D, the 15 rows of a
 *                 covering array of strength 2 of the four scheme factors
 *                 (array_row: every pair of their values), three rows per
 *                 lattice with its three integrators, the rest cycled.
 *                 About 13 s on one core.
 *   SPHSTAB_TEST_QUICK=1 (make test SANITIZE=1): 1D the covering array's
 *                 15 rows, 2D/3D one row per lattice (every lattice and
 *                 every integrator); 2 s (7 s under the sanitizers).
 *   --stratified  make test-simschemes: 1D, every (kernel, form, density)
 *                 cell with every one of the 90 scheme settings (8640
 *                 cases), h/dx, strain, alpha and the wave cycled; 2D/3D,
 *                 each of the 90 scheme settings once, the lattice, kernel,
 *                 form, density, h/dx, strain, alpha and wave cycled so that
 *                 every value of each appears and every lattice meets every
 *                 integrator, EOS, XSPH and artificial-stress setting.
 *                 About 400 s (394 s measured), most of it in 2D/3D.
 *   --full        make test-simschemes-full: 1D the whole product (103680
 *                 cases of three waves); 2D/3D every lattice x form x
 *                 density x the 90 scheme settings (3600 cases), kernel,
 *                 h/dx, strain, alpha and the wave cycled (the whole 2D/3D
 *                 product, 1036800 Jacobians of up to 14 columns on boxes of
 *                 up to 4000 particles, would take days).
 *   --1d, --nd    only that part.
 *   --defaults    the same cases with every new field at its default (the
 *                 harness without the analysis of the new schemes); also
 *                 SCH_DEFAULTS=1 in the environment.
 * coverage() checks what the tier promises: every value of every setting
 * ran (every scheme setting in 1D beyond the quick tier, and in 2D/3D in
 * --stratified and --full), every pair of values of the scheme factors in
 * each part (in 2D/3D of the quick tier: every lattice and integrator).
 * Each part prints its case count and worst errors.
 */

#define JAC_TOL 1e-8
#define DIFF_TOL 1e-5
#define SAME_TOL 1e-12
#define LEAK_TOL 1e-3
#define JAC_EPS 1e-6

static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                     SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
static const double hs[] = {1.3, 1.7, 2.2}, strains[] = {-0.02, 0.02}, alphas[] = {0.0, 0.5};
static const double as_eps[5] = {0.0, 0.2, 0.2, 0.3, 0.3};
static const int as_frz[5] = {0, 0, 1, 0, 1};
static int defaults_only;

/* The scheme setting s = 0..89: artificial stress s % 5, XSPH (s / 5) % 2,
 * EOS (s / 10) % 3, integrator s / 30. */
static tc_scheme scheme_of(size_t s)
{
  tc_scheme sc;
  size_t ias = s % 5, ie = (s / 10) % 3;
  memset(&sc, 0, sizeof sc);
  sc.as_epsilon = as_eps[ias];
  sc.as_frozen = as_frz[ias];
  sc.as_epsilon_c = as_frz[ias] ? 0.0 : 0.5 * as_eps[ias];
  sc.xsph_epsilon = (s / 5) % 2 ? 0.5 : 0.0;
  sc.eos = (sphstab_eos)ie;
  sc.gamma = ie == SPHSTAB_EOS_POLYTROPE ? 1.4 : 7.0;
  sc.background_pressure = ie == SPHSTAB_EOS_TAIT ? 0.013 : 0.0;
  sc.integrator = (sphstab_integrator)(s / 30);
  return sc;
}

/* The reference: the analysis' amplification matrix of the case. */
static int reference_matrix(const tc_case *cs, sphstab_sim *sim, double *A, size_t *m)
{
  double th[3];
  int st;
  sphstab_scene *sc = sphstab_scene_alloc(&cs->p, &st);
  if (sc == NULL)
    return st;
  tc_theta(cs, sim, th);
  st = sphstab_amplification_k(sc, th, A, m);
  sphstab_scene_free(sc);
  return st;
}

typedef struct {
  size_t cases, jacobians, diffs;
  double worst, wleak, wdiff, wsame, smallest;
} tally;

/* How often each value of each setting ran (the stratified subset's
 * promise: every value appears): kernel, form, density, h, strain, alpha,
 * wave, lattice (chain = 5), scheme. */
static size_t seen[9][90];

/* How often each pair of values of two scheme factors ran, per part (0 the
 * chain, 1 the lattices): the factors artificial stress (5 values), XSPH
 * (2), EOS (3), integrator (3), as scheme_of numbers them. */
static size_t pair_seen[2][4][4][5][5];

static void factors_of(size_t s, size_t *v)
{
  v[0] = s % 5;
  v[1] = (s / 5) % 2;
  v[2] = (s / 10) % 3;
  v[3] = s / 30;
}

/* The Jacobian and the matrix of a case at one wave (*ok 0 on failure). */
static int measure(const tc_case *cs, sphstab_sim *sim, double *J, double *A, size_t *m, int *mask,
                   double *leak)
{
  size_t ma = 0;
  int st = reference_matrix(cs, sim, A, &ma);
  if (st != SPHSTAB_OK) {
    check_int(st, SPHSTAB_OK, "the analysis of the case (%s)", sphstab_strerror(st));
    return 0;
  }
  st = jac_jacobian(sim, cs, JAC_EPS, J, m, mask, leak);
  check_int(st, SPHSTAB_OK, "the Jacobian");
  check_true(st != SPHSTAB_OK || ma == *m, "the matrix's order %zu is the scheme's %zu", ma, *m);
  return st == SPHSTAB_OK && ma == *m;
}

/* One case: kernel ik, form f, density d (1, 2: summation, continuity;
 * 0 neighbour, 1D), h, strain, alpha, scheme s, the waves iw0 .. iw1 - 1,
 * on lattice il (or the chain for il < 0). */
static void run_case(int il, size_t ik, size_t f, size_t d, size_t ih, size_t is, size_t ia,
                     size_t s, size_t iw0, size_t iw1, tally *t)
{
  const tc_lattice *L = il >= 0 ? &tc_lattices[il] : NULL;
  const sphstab_kernel *k = sphstab_kernel_get(ik);
  tc_scheme sc, s0;
  tc_case cs, c0;
  sphstab_sim *sim, *sim0 = NULL;
  size_t iw, m, m0, r;
  int st, mask[SPHSTAB_MAX_ORDER];
  char what[200];
  if (defaults_only)
    s = 0; /* the same cases with the scheme of version 0.2 */
  sc = scheme_of(s);
  st = tc_setup(&cs, k, L ? L->dim : 1, L ? L->l : SPHSTAB_LATTICE_CHAIN, hs[ih], strains[is],
                alphas[ia], forms[f], (sphstab_density)d, L ? L->mult : 48, &sc);
  check_int(st, SPHSTAB_OK, "setup");
  if (st != SPHSTAB_OK)
    return;
  if (L == NULL && cs.n < 48)
    cs.n = 48;
  sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, &st);
  check_true(sim != NULL, "sim (%s)", sphstab_strerror(st));
  if (sim == NULL)
    return;
  t->cases++;
  seen[0][ik]++;
  seen[1][f]++;
  seen[2][d]++;
  seen[3][ih]++;
  seen[4][is]++;
  seen[5][ia]++;
  seen[7][il >= 0 ? (size_t)il : 5]++;
  seen[8][s]++;
  {
    size_t v[4], a, b;
    factors_of(s, v);
    for (a = 0; a < 4; a++)
      for (b = 0; b < 4; b++)
        pair_seen[L != NULL][a][b][v[a]][v[b]]++;
  }
  for (iw = iw0; iw < iw1; iw++)
    seen[6][iw]++;
  for (iw = iw0; iw < iw1; iw++) {
    double J[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER],
        J0[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], A0[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], leak, e, l0;
    int rem;
    if (L)
      tc_wave((size_t)il, iw, cs.n, cs.nw);
    else {
      static const long w1[3] = {24, 5, 13};
      cs.nw[0] = w1[iw];
      cs.nw[1] = cs.nw[2] = 0;
    }
    snprintf(what, sizeof what, "%s %s form %zu density %zu h/dx %g strain %g alpha %g AS %g%s XSPH %g EOS %d %s wave %zu",
             L ? L->name : "chain", sphstab_kernel_name(k), f, d, hs[ih], strains[is], alphas[ia],
             sc.as_epsilon, sc.as_frozen ? " frozen" : "", sc.xsph_epsilon, (int)sc.eos,
             sc.integrator == SPHSTAB_INTEGRATOR_LEAPFROG ? "leapfrog" : sc.integrator == SPHSTAB_INTEGRATOR_KDK ? "KDK" : "PEC", iw);
    if (!measure(&cs, sim, J, A, &m, mask, &leak))
      continue;
    e = jac_error(J, A, m, mask);
    t->jacobians++;
    t->worst = fmax(t->worst, e);
    check_abs(e, 0, JAC_TOL, "%s", what);
    if (!tc_on_edge(sim, &cs)) {
      t->wleak = fmax(t->wleak, leak);
      check_abs(leak, 0, LEAK_TOL, "leak %s", what);
    }
    /* Each remedy's own term: 0 the artificial stress, 1 XSPH. */
    for (rem = 0; rem < 2; rem++) {
      double size, de;
      if (rem == 0 ? sc.as_epsilon == 0.0 : sc.xsph_epsilon == 0.0)
        continue;
      s0 = sc;
      if (rem == 0)
        s0.as_epsilon = s0.as_epsilon_c = 0.0;
      else
        s0.xsph_epsilon = 0.0;
      c0 = cs;
      tc_setup(&c0, k, L ? L->dim : 1, L ? L->l : SPHSTAB_LATTICE_CHAIN, hs[ih], strains[is],
               alphas[ia], forms[f], (sphstab_density)d, L ? L->mult : 48, &s0);
      c0.n = cs.n;
      memcpy(c0.nw, cs.nw, sizeof c0.nw);
      sim0 = sphstab_sim_alloc(&c0.p, c0.n, SPHSTAB_PERIODIC, &st);
      if (sim0 == NULL || !measure(&c0, sim0, J0, A0, &m0, mask, &l0) || m0 != m) {
        check_true(0, "the case without the remedy: %s", what);
        sphstab_sim_free(sim0);
        continue;
      }
      de = jac_diff_error(J, J0, A, A0, m, mask, SAME_TOL, &size);
      t->diffs++;
      if (size > SAME_TOL) {
        t->wdiff = fmax(t->wdiff, de);
        t->smallest = t->smallest == 0.0 ? size : fmin(t->smallest, size);
        check_abs(de, 0, DIFF_TOL, "%s term (size %.3g of ||A||): %s", rem ? "XSPH" : "artificial stress", size, what);
      } else {
        t->wsame = fmax(t->wsame, de);
        check_abs(de, 0, SAME_TOL, "inert %s: %s", rem ? "XSPH" : "artificial stress", what);
      }
      for (r = 0; r < m * m; r++)
        J0[r] = A0[r] = 0.0;
      sphstab_sim_free(sim0);
      sim0 = NULL;
    }
  }
  sphstab_sim_free(sim);
}

static void report(const char *name, const tally *t)
{
  printf("  %s: %zu cases, %zu Jacobians, worst %.3g of the norm (tolerance %g), worst leak %.3g;\n"
         "    %zu remedy differences, worst %.3g of their size (tolerance %g; smallest size %.3g of "
         "||A||), inert ones within %.3g of ||A||\n",
         name, t->cases, t->jacobians, t->worst, JAC_TOL, t->wleak, t->diffs, t->wdiff, DIFF_TOL,
         t->smallest, t->wsame);
  check_true(t->jacobians > 0, "%s: not vacuous", name);
}

/* The tiers: what make test runs (SUITE; QUICK under SPHSTAB_TEST_QUICK=1,
 * the sanitizer run), --stratified (make test-simschemes) and --full. */
enum { TIER_QUICK, TIER_SUITE, TIER_STRATIFIED, TIER_FULL };
static const char *tier_name[] = {"quick", "make test", "stratified", "the whole product"};

/* The scheme setting of a factor tuple (scheme_of's numbering). */
static size_t scheme_index(size_t as, size_t xsph, size_t eos, size_t integ)
{
  return as + 5 * xsph + 10 * eos + 30 * integ;
}

/* Row r = 0..14 of the covering array of strength 2 of the scheme factors:
 * artificial stress a = r / 3, EOS e = r % 3, XSPH (a + e) % 2, integrator
 * i = (a + e) % 3.  Every pair of values of two factors is in some row:
 * (a, e) by construction; for a fixed a (or e) a + e runs over three (or
 * five) consecutive integers, so x and i take every value; (x, i) is
 * (a + e) mod 6, and a + e runs over 0..6.  coverage() checks it.  The
 * lattice of row r is (a + 3 i) % 5: each lattice gets three rows with
 * the three integrators, one with the artificial stress and one with XSPH
 * (and the quick tier takes, per lattice l, its row with integrator
 * 2 l % 3: rows 0, 2, 9, 11, 12, every lattice, integrators 0, 2, 0, 2, 1). */
static size_t array_row(size_t r, size_t *lattice)
{
  size_t a = r / 3, e = r % 3, i = (a + e) % 3;
  *lattice = (a + 3 * i) % 5;
  return scheme_index(a, (a + e) % 2, e, i);
}

/* 1D: the 90 scheme settings (make test), the 15 rows of the covering
 * array (quick), the stratified subset or the whole product. */
static void chain(int tier)
{
  size_t ik, f, d, ih, is, ia, s, cell = 0, n, il;
  char name[160];
  tally t;
  memset(&t, 0, sizeof t);
  snprintf(name, sizeof name, "1D Jacobian = sphstab_amplification, every scheme, %s (1e-8)",
           tier_name[tier]);
  test_begin(name);
  if (tier <= TIER_SUITE) {
    /* Case n: the scheme setting n (every one of the 90, so every pair of
     * artificial stress, XSPH, EOS and integrator; quick: the covering
     * array's 15 rows), the kernel, form, density, h/dx, strain, alpha
     * and wave cycled with periods 8, 4, 3, 3, 2, 2 and 3 (offsets keep
     * them from moving in step), so that each value of each appears. */
    size_t cases = tier == TIER_QUICK ? 15 : 90;
    for (n = 0; n < cases; n++) {
      s = tier == TIER_QUICK ? array_row(n, &il) : n;
      run_case(-1, (3 * n + n / 8) % 8, (n + n / 4) % 4, (n + n / 3) % 3, n % 3, (n / 3) % 2,
               (n + n / 2) % 2, s, (n + n / 3 + 1) % 3, (n + n / 3 + 1) % 3 + 1, &t);
    }
  } else {
    for (ik = 0; ik < sphstab_kernel_count(); ik++)
      for (f = 0; f < 4; f++)
        for (d = 0; d < 3; d++)
          for (s = 0; s < 90; s++, cell++) {
            if (tier == TIER_FULL) {
              for (ih = 0; ih < 3; ih++)
                for (is = 0; is < 2; is++)
                  for (ia = 0; ia < 2; ia++)
                    run_case(-1, ik, f, d, ih, is, ia, s, 0, 3, &t);
            } else {
              /* h, strain, alpha and the wave cycle with periods 3, 2, 2
               * (offset) and 3 (offset) over the cells. */
              run_case(-1, ik, f, d, cell % 3, (cell / 3) % 2, (cell + cell / 2) % 2, s,
                       (cell + cell / 3) % 3, (cell + cell / 3) % 3 + 1, &t);
            }
          }
  }
  report("chain", &t);
  test_end();
}

/* 2D/3D: the covering array (make test; quick: one row per lattice), the
 * stratified subset or the product over lattice, form, density and
 * scheme. */
static void lattices(int tier)
{
  size_t s, il, f, d, n = 0, r;
  char name[200];
  tally t[TC_NLAT];
  memset(t, 0, sizeof t);
  snprintf(name, sizeof name, "2D/3D Jacobian = sphstab_amplification_k, every scheme, %s (1e-8)",
           tier == TIER_FULL ? "lattice x form x density x scheme" : tier_name[tier]);
  test_begin(name);
  if (tier == TIER_FULL) {
    for (il = 0; il < TC_NLAT; il++)
      for (f = 0; f < 4; f++)
        for (d = 1; d < 3; d++)
          for (s = 0; s < 90; s++, n++)
            run_case((int)il, (n * 3 + n / 7) % 8, f, d, n % 3, (n / 3) % 2, (n + n / 2) % 2, s,
                     (n + n / 3) % 3, (n + n / 3) % 3 + 1, &t[il]);
  } else if (tier == TIER_STRATIFIED) {
    /* Case s: the integrator s % 3 and j = s / 3 = 0..29 the artificial
     * stress j % 5, XSPH (j / 5) % 2, EOS j / 10 (scheme_of's order), so
     * every scheme setting runs once; the lattice (j / 5 + 2 (s % 3)) % 5
     * then meets every integrator, EOS, XSPH and artificial-stress value
     * (j = a + 5 t: the lattice (t + 2 i) % 5 runs over all five as t does);
     * the rest cycle with periods prime to those. */
    for (s = 0; s < 90; s++) {
      size_t j = s / 3, sch = (s % 3) * 30 + j, il2 = (j / 5 + 2 * (s % 3)) % TC_NLAT;
      run_case((int)il2, (s * 3 + s / 8) % 8, (s + s / 4) % 4, 1 + (s / 2) % 2, s % 3, (s / 6) % 2,
               (s / 5) % 2, sch, (s + s / 3) % 3, (s + s / 3) % 3 + 1, &t[il2]);
    }
  } else {
    /* The 15 rows of array_row (quick: per lattice l the row with
     * integrator 2 l % 3, so every lattice and every integrator), the
     * form, density, strain, alpha and wave cycled over the rows and the
     * kernel and h/dx from a table, so that each value appears.  The table
     * is chosen for time: the box holds every neighbour of its particles
     * (tests/cases.h), so a wide kernel at a large h/dx on FCC needs 10
     * cells per side (4000 particles; one such case took 61 s of the 74 s
     * of a first choice, and the quadratic at 2.2 on FCC 6.9 s of the
     * 12.6 s of the cycles used before this table).  The supports of 3 h
     * and 2.5 h (quintic, Gaussian, quartic) and h/dx 2.2 go to the 2D
     * rows (0, 2, 5, 8, 10, 13: square and hexagonal), the 3D rows take
     * the kernels of support 2 h at 1.3, or at 1.7 on the simple cubic
     * lattice; the 15 rows take about 3 s. */
    static const size_t row_kernel[15] = {2, 0, 6, 3, 4, 1, 7, 0, 1, 5, 2, 7, 3, 5, 0};
    static const size_t row_h[15] = {2, 0, 2, 0, 1, 1, 0, 1, 2, 0, 1, 0, 1, 0, 0};
    for (r = 0; r < 15; r++) {
      s = array_row(r, &il);
      if (tier == TIER_QUICK && s / 30 != (2 * il) % 3)
        continue;
      run_case((int)il, row_kernel[r], (r + r / 4) % 4, 1 + (r / 2 + 1) % 2, row_h[r], (r / 2) % 2,
               (r / 4) % 2, s, (r + r / 3) % 3, (r + r / 3) % 3 + 1, &t[il]);
    }
  }
  for (il = 0; il < TC_NLAT; il++)
    report(tc_lattices[il].name, &t[il]);
  test_end();
}

/* Every value of every setting ran (the densities of 2D/3D are 1 and 2;
 * the chain adds 0), and every pair of values of the scheme factors
 * (artificial stress, XSPH, EOS, integrator) in each part that promises
 * it: the chain always, the lattices beyond the quick tier (there: every
 * lattice and every integrator). */
static void coverage(int one, int nd, int tier)
{
  static const size_t count[9] = {8, 4, 3, 3, 2, 2, 3, 6, 90};
  static const char *name[9] = {"kernel", "form", "density", "h/dx", "strain", "alpha", "wave",
                                "lattice", "scheme setting"};
  static const size_t fcount[4] = {5, 2, 3, 3};
  static const char *fname[4] = {"artificial stress", "XSPH", "EOS", "integrator"};
  size_t a, v, part, b, va, vb;
  test_begin("coverage: every value of every setting ran, every pair of scheme factors");
  for (a = 0; a < 9; a++)
    for (v = 0; v < count[a]; v++) {
      if ((a == 2 && v == 0 && !one) || (a == 7 && ((v == 5 && !one) || (v < 5 && !nd))))
        continue;
      if (a == 8 && (defaults_only ? v > 0 : tier == TIER_QUICK || (!one && tier == TIER_SUITE)))
        continue; /* every setting: the 1D part of make test and beyond */
      check_true(seen[a][v] > 0, "%s value %zu ran (%zu times)", name[a], v, seen[a][v]);
    }
  for (part = 0; part < 2 && !defaults_only; part++) {
    if (part == 0 ? !one : !nd)
      continue;
    if (part == 1 && tier == TIER_QUICK) {
      for (v = 0; v < 3; v++) /* the diagonal counts the integrator's value */
        check_true(pair_seen[1][3][3][v][v] > 0, "2D/3D: integrator %zu ran (%zu times)", v,
                   pair_seen[1][3][3][v][v]);
      continue;
    }
    for (a = 0; a < 4; a++)
      for (b = a + 1; b < 4; b++)
        for (va = 0; va < fcount[a]; va++)
          for (vb = 0; vb < fcount[b]; vb++)
            check_true(pair_seen[part][a][b][va][vb] > 0, "%s: %s %zu with %s %zu ran (%zu times)",
                       part ? "2D/3D" : "chain", fname[a], va, fname[b], vb,
                       pair_seen[part][a][b][va][vb]);
  }
  test_end();
}

int main(int argc, char **argv)
{
  int tier = TIER_SUITE, one = 1, nd = 1, i;
  const char *env = getenv("SCH_DEFAULTS"), *quick = getenv("SPHSTAB_TEST_QUICK");
  defaults_only = env != NULL && strcmp(env, "1") == 0;
  if (quick != NULL && strcmp(quick, "1") == 0)
    tier = TIER_QUICK;
  for (i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--full") == 0)
      tier = TIER_FULL;
    else if (strcmp(argv[i], "--stratified") == 0)
      tier = TIER_STRATIFIED;
    else if (strcmp(argv[i], "--1d") == 0)
      nd = 0;
    else if (strcmp(argv[i], "--nd") == 0)
      one = 0;
    else if (strcmp(argv[i], "--defaults") == 0)
      defaults_only = 1;
    else {
      fprintf(stderr, "usage: %s [--stratified | --full] [--1d | --nd] [--defaults]\n", argv[0]);
      return 2;
    }
  }
  if (one)
    chain(tier);
  if (nd)
    lattices(tier);
  coverage(one, nd, tier);
  return check_summary();
}
