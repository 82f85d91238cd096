/* test_solid_jacobian.c: the integrator's elastic solid: the prestressed lattice at rest is its equilibrium, and its one-step Jacobian (S included) equals the amplification matrix on every lattice, form, density, prestress and integrator. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "jacobian.h"
#include "oracle_solid_step.h"

/*
 * The cases: the chain and the five lattices, the four forms, summation
 * and continuity density, G/K in {0.3, 1}, four prestresses of magnitude
 * s = 0.02 K (the total stress sigma0; S0 its deviator, sigma_iso = tr/3
 * set by the volume strain of the linear EOS):
 *   isotropic tension      sigma0 = s I;
 *   uniaxial along x       sigma0 = s e_x e_x;
 *   uniaxial along a diagonal  s n n^T, n = (1, 1)/sqrt 2, (1, 1, 1)/sqrt 3
 *                          (1D: uniaxial compression -s);
 *   pure shear             sigma0 = s (e_x e_y + e_y e_x) + 0.3 s I
 *                          (1D: isotropic compression -s);
 * viscosity alpha {0, 0.5}, Gray et al.'s artificial stress {off, frozen,
 * per particle} (eps 0.3, eps_c 0.15, n 4; per particle not with a
 * uniaxial stress, whose zero principal stresses are kinks of R), the
 * four integrators; the cubic and Wendland C2 kernels, h/dx 1.3 and 1.7
 * cycled (in 3D 1.7 only in --stratified and --full: its boxes of up to 4000 particles
 * and 26 columns would double make test's time).  dt = 0.3 dx / c_L, c_L^2 = c^2 + 4G/(3 rho).
 *
 * The reference: the library's sphstab_amplification_k where the analysis
 * covers the solid; where it refuses it (ENOTSUP: a library whose
 * analysis has no solid yet), the independent linearisation of
 * tests/oracle_solid_step.h (no artificial stress: those cases are then
 * counted as not referenced, and the count is printed).  The tolerance
 * is the schemes' (tests/test_scheme_jacobian.c): JAC_TOL = 1e-8 of the
 * matrix norm, the finite difference at JAC_EPS = 1e-6 with the
 * Richardson step (its round-off about 1e-16 / eps of the background
 * terms, measured below 3e-9); a missing or mis-signed term of S (a
 * Jaumann term, the 4G/3, a pair factor) is an O(G/K) or O(s/K) error of
 * the norm, 1e-2 or more.  LEAK_TOL as there.
 *
 * Tiers: make test runs the rows of a greedy covering array of strength 2
 * (tests/cases.h: every pair of values of the eight factors; the
 * uniaxial x per-particle pairs excluded), one wave per row (the three of
 * tests/cases.h cycled); --full (make check-full) the whole product, the
 * wave cycled; SPHSTAB_TEST_QUICK=1 the first 12 rows.
 *
 * The equilibrium: at rest in the prestressed uniform state every form,
 * with and without the artificial stress, gives accelerations below
 * REST_TOL = 1e-13 c_L^2 / dx (a sum of O(100) terms of size rho c^2 /
 * (rho dx) cancelling by the lattice's inversion symmetry: round-off of
 * a few eps times the terms), and the stress stays S0 after a step to
 * REST_TOL rho c_L^2 (L = 0 exactly at rest; the step's velocities are
 * dt times that round-off acceleration).
 */

#define JAC_TOL 1e-8
enum { TIER_STRATIFIED = CHECK_FULL + 1 };
#define LEAK_TOL 1e-3
#define JAC_EPS 1e-6
#define REST_TOL 1e-13
/* The analysis against the test's oracle: the same matrix from sums in
 * double and in long double, O(100) terms each: a few hundred eps of the
 * norm at most, 1e-12 with room; a wrong term is O(G/K) or O(s/K). */
#define ORACLE_TOL 1e-12
static double oracle_worst;

enum { F_LAT, F_FORM, F_DENS, F_G, F_PRE, F_VISC, F_AS, F_INT, NF };
static const size_t nv[NF] = {6, 4, 2, 2, 4, 2, 3, 4};
static const char *const fname[NF] = {"lattice",   "form",      "density",           "G/K",
                                      "prestress", "viscosity", "artificial stress", "integrator"};
static const double gks[2] = {0.3, 1.0};
static const size_t kernels[2] = {0, 3}; /* cubic, Wendland C2 */
static const double hs[2] = {1.3, 1.7};
static int
    full_tier; /* --full, --stratified: h/dx 1.7 in 3D too (make test: 1.3 there, for time) */
#define S_MAG 0.02

/* The total prestress of kind ip in dimension d (3 x 3, row-major). */
static void prestress(int ip, int d, double s, double sig[9])
{
  memset(sig, 0, 9 * sizeof *sig);
  if (d == 1) {
    static const double v[4] = {1, 1, -1, -1};
    sig[0] = v[ip] * s;
    if (ip == 0 || ip == 3)
      sig[4] = sig[8] = sig[0]; /* isotropic */
    return;
  }
  if (ip == 0) {
    sig[0] = sig[4] = sig[8] = s;
  } else if (ip == 1) {
    sig[0] = s;
  } else if (ip == 2) {
    int a, b;
    double w = d == 2 ? 0.5 : 1.0 / 3.0;
    for (a = 0; a < d; a++)
      for (b = 0; b < d; b++)
        sig[a * 3 + b] = s * w;
  } else {
    sig[1] = sig[3] = s;
    sig[0] = sig[4] = sig[8] = 0.3 * s;
  }
}

typedef struct {
  size_t cases, jacobians, oracle, unreferenced;
  double worst, wleak;
} tally;

/* The case of a row: its scene and box (0 if it cannot be set up). */
static int make_case(const size_t *row, size_t cyc, tc_case *cs)
{
  const tc_lattice *L = row[F_LAT] > 0 ? &tc_lattices[row[F_LAT] - 1] : NULL;
  int d = L ? L->dim : 1, a, b;
  double sig[9], iso, K, c2, GK = gks[row[F_G]];
  tc_scheme sc;
  sphstab_params *p = &cs->p;
  memset(&sc, 0, sizeof sc);
  sc.eos = SPHSTAB_EOS_LINEAR;
  sc.gamma = 7.0;
  sc.integrator = (sphstab_integrator)row[F_INT];
  if (row[F_AS] > 0) {
    sc.as_epsilon = 0.3;
    sc.as_epsilon_c = 0.15;
    sc.as_frozen = row[F_AS] == 1;
  }
  prestress((int)row[F_PRE], d, S_MAG * 2.385, sig);
  iso = (sig[0] + sig[4] + sig[8]) / 3.0;
  /* sigma_iso = -K (1 - rho0/rho): the strain 1 - rho0/rho = -iso / K. */
  if (tc_setup(cs, sphstab_kernel_get(kernels[cyc % 2]), d, L ? L->l : SPHSTAB_LATTICE_CHAIN,
               d == 3 && !full_tier ? hs[0] : hs[(cyc / 2) % 2], -iso / 2.385,
               row[F_VISC] ? 0.5 : 0.0, (sphstab_form)row[F_FORM],
               (sphstab_density)(1 + row[F_DENS]), L ? L->mult : 48, &sc) != SPHSTAB_OK)
    return 0;
  if (L == NULL && cs->n < 48)
    cs->n = 48;
  K = p->bulk_modulus;
  p->shear_modulus = GK * K;
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      p->deviatoric_prestress[a * 3 + b] = (a < d && b < d) || (d == 2 && a == 2 && b == 2)
                                               ? sig[a * 3 + b] - (a == b ? iso : 0.0)
                                               : 0.0;
  if (d == 1)
    memset(p->deviatoric_prestress + 1, 0, 8 * sizeof(double));
  c2 = cs->c * cs->c + 4.0 * p->shear_modulus / (3.0 * cs->rho);
  p->dt = 0.3 * p->dx / sqrt(c2);
  if (L)
    tc_wave(row[F_LAT] - 1, cyc % 3, cs->n, cs->nw);
  else {
    static const long w1[3] = {24, 5, 13};
    cs->nw[0] = w1[cyc % 3];
    cs->nw[1] = cs->nw[2] = 0;
  }
  return 1;
}

/* The reference matrix of the case: the analysis', else the oracle's (no
 * artificial stress); 0 = analysis, 1 = oracle, -1 none. */
static int reference(const tc_case *cs, const sphstab_sim *sim, double *A, size_t *m)
{
  double th[3];
  int st, i;
  sphstab_scene *sc = sphstab_scene_alloc(&cs->p, &st);
  tc_theta(cs, sim, th);
  if (sc != NULL) {
    osl_scene o;
    st = sphstab_amplification_k(sc, th, A, m);
    sphstab_scene_free(sc);
    check_int(st, SPHSTAB_OK, "the analysis of the case");
    if (st == SPHSTAB_OK && cs->p.shear_modulus > 0.0 && osl_init(&o, &cs->p)) {
      /* Both references: the analysis against the oracle, which were
       * written apart (double against long double sums: round-off). */
      long double tl[3], Al[OSL_MAX * OSL_MAX];
      double Ad[OSL_MAX * OSL_MAX];
      size_t mo;
      for (i = 0; i < cs->p.dim; i++)
        tl[i] = (long double)th[i];
      mo = (size_t)osl_amplification(&o, tl, Al);
      for (i = 0; i < (int)(mo * mo); i++)
        Ad[i] = (double)Al[i];
      osl_free(&o);
      check_true(mo == *m, "the oracle's order %zu is the analysis' %zu", mo, *m);
      if (mo == *m) {
        double e = jac_error(Ad, A, mo, NULL);
        oracle_worst = fmax(oracle_worst, e);
        check_abs(e, 0, ORACLE_TOL, "the analysis against tests/oracle_solid_step.h");
      }
    }
    return st == SPHSTAB_OK ? 0 : -1;
  }
  check_int(st, SPHSTAB_ENOTSUP, "the scene: the analysis either runs or does not cover the solid");
  {
    osl_scene o;
    long double tl[3], Al[OSL_MAX * OSL_MAX];
    if (!osl_init(&o, &cs->p))
      return -1;
    for (i = 0; i < cs->p.dim; i++)
      tl[i] = (long double)th[i];
    *m = (size_t)osl_amplification(&o, tl, Al);
    for (i = 0; i < (int)(*m * *m); i++)
      A[i] = (double)Al[i];
    osl_free(&o);
  }
  return 1;
}

static void run_row(const size_t *row, size_t cyc, tally *t)
{
  tc_case cs;
  sphstab_sim *sim;
  double J[JAC_MAX_ORDER * JAC_MAX_ORDER], A[JAC_MAX_ORDER * JAC_MAX_ORDER], leak = 0.0, e;
  size_t m = 0, ma = 0;
  int st, mask[JAC_MAX_ORDER], ref;
  char what[256];
  if (!make_case(row, cyc, &cs)) {
    check_true(0, "setup of row %zu %zu %zu %zu %zu %zu %zu %zu", row[0], row[1], row[2], row[3],
               row[4], row[5], row[6], row[7]);
    return;
  }
  snprintf(what, sizeof what,
           "%s %s form %zu %s G/K %g prestress %zu alpha %g AS %zu integrator %zu h/dx %g wave "
           "(%ld %ld %ld)",
           row[F_LAT] ? tc_lattices[row[F_LAT] - 1].name : "chain",
           sphstab_kernel_name(cs.p.kernel), row[F_FORM], row[F_DENS] ? "continuity" : "summation",
           gks[row[F_G]], row[F_PRE], cs.p.alpha, row[F_AS], row[F_INT], cs.p.h / cs.p.dx, cs.nw[0],
           cs.nw[1], cs.nw[2]);
  sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, &st);
  check_true(sim != NULL, "sim (%s): %s", sphstab_strerror(st), what);
  if (sim == NULL)
    return;
  t->cases++;
  ref = reference(&cs, sim, A, &ma);
  if (ref < 0) {
    t->unreferenced++;
    sphstab_sim_free(sim);
    return;
  }
  t->oracle += ref == 1;
  st = jac_jacobian(sim, &cs, JAC_EPS, J, &m, mask, &leak);
  check_int(st, SPHSTAB_OK, "the Jacobian: %s", what);
  check_true(st != SPHSTAB_OK || m == ma, "order %zu = the reference's %zu: %s", m, ma, what);
  if (st == SPHSTAB_OK && m == ma) {
    e = jac_error(J, A, m, mask);
    t->jacobians++;
    t->worst = fmax(t->worst, e);
    check_abs(e, 0, JAC_TOL, "%s (%s)", what, ref ? "oracle" : "analysis");
    if (!tc_on_edge(sim, &cs)) {
      t->wleak = fmax(t->wleak, leak);
      check_abs(leak, 0, LEAK_TOL, "leak %s", what);
    }
  }
  sphstab_sim_free(sim);
}

/* The Jacobian over the tier's rows. */
static void test_jacobian(int tier)
{
  tc_pairs tp;
  size_t row[NF], r = 0, f;
  tally t;
  memset(&t, 0, sizeof t);
  test_begin(
      "the solid's one-step Jacobian (S included) = the amplification matrix to 1e-8 of its norm");
  tc_pairs_init(&tp, NF, nv);
  tc_pairs_exclude(&tp, F_PRE, 1, F_AS, 2);
  tc_pairs_exclude(&tp, F_PRE, 2, F_AS, 2);
  if (tier == TIER_STRATIFIED) {
    /* Every (lattice, form, density, integrator) cell once, G/K, the
     * prestress, the viscosity and the artificial stress cycled with
     * coprime periods (a per-particle R with a uniaxial stress moved to the
     * frozen one). */
    size_t idx;
    for (idx = 0; idx < 6 * 4 * 2 * 4; idx++) {
      row[F_LAT] = idx % 6;
      row[F_FORM] = (idx / 6) % 4;
      row[F_DENS] = (idx / 24) % 2;
      row[F_INT] = idx / 48;
      row[F_G] = idx % 2;
      row[F_PRE] = (idx / 3) % 4;
      row[F_VISC] = (idx / 5) % 2;
      row[F_AS] = (idx / 7) % 3;
      if ((row[F_PRE] == 1 || row[F_PRE] == 2) && row[F_AS] == 2)
        row[F_AS] = 1;
      run_row(row, idx, &t);
      tc_pairs_add(&tp, row);
    }
  } else if (tier == CHECK_FULL) {
    size_t idx, total = 1;
    for (f = 0; f < NF; f++)
      total *= nv[f];
    for (idx = 0; idx < total; idx++) {
      size_t rest = idx;
      for (f = 0; f < NF; f++) {
        row[f] = rest % nv[f];
        rest /= nv[f];
      }
      if ((row[F_PRE] == 1 || row[F_PRE] == 2) && row[F_AS] == 2)
        continue;
      run_row(row, idx, &t);
      tc_pairs_add(&tp, row);
    }
  } else {
    while (tc_pairs_next(&tp, row, NULL) && (tier != CHECK_QUICK || r < 12)) {
      run_row(row, r++, &t);
      tc_pairs_add(&tp, row);
    }
  }
  if (tier == CHECK_SUITE || tier == CHECK_FULL)
    tc_pairs_check(&tp, "solid", fname);
  printf("  %zu cases, %zu Jacobians (%zu against tests/oracle_solid_step.h, the rest against the "
         "analysis), %zu without a reference (artificial stress, the analysis refusing the solid); "
         "worst %.3g of the norm (tolerance %g), worst leak %.3g; the analysis against the oracle "
         "(no artificial stress) within %.3g of the norm\n",
         t.cases, t.jacobians, t.oracle, t.unreferenced, t.worst, JAC_TOL, t.wleak, oracle_worst);
  check_true(t.jacobians > 0, "not vacuous");
  /* The analysis covers every case of the table (or, refusing a solid,
   * the oracle does): a case without a reference is a gap, not a skip. */
  check_true(t.unreferenced == 0, "%zu cases without a reference", t.unreferenced);
  test_end();
}

/* EPEC on the fluid (G = 0, S0 = 0), which the analysis covers: the
 * integrator's Jacobian against sphstab_amplification_k on the chain and
 * every lattice, both densities, alpha 0 and 0.5 (the artificial stress
 * off, frozen and per particle, the forms and the waves cycled); the same
 * tolerances (the round-off of the differences is the same). */
static void test_epec_fluid(void)
{
  size_t il, id, iv, k = 0;
  double worst = 0.0;
  test_begin("EPEC on the fluid: the integrator's Jacobian = sphstab_amplification_k to 1e-8");
  for (il = 0; il < 6; il++)
    for (id = 0; id < 2; id++)
      for (iv = 0; iv < 2; iv++, k++) {
        size_t row[NF] = {il, k % 4, id, 0, 0, iv, (k + il) % 3, SPHSTAB_INTEGRATOR_EPEC}, m = 0,
               ma = 0;
        tc_case cs;
        sphstab_sim *sim;
        double J[JAC_MAX_ORDER * JAC_MAX_ORDER], A[JAC_MAX_ORDER * JAC_MAX_ORDER], leak = 0.0;
        int mask[JAC_MAX_ORDER], st;
        if (!make_case(row, k, &cs))
          continue;
        cs.p.shear_modulus = 0.0;
        memset(cs.p.deviatoric_prestress, 0, sizeof cs.p.deviatoric_prestress);
        sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, &st);
        check_true(sim != NULL, "sim");
        if (sim == NULL)
          continue;
        if (reference(&cs, sim, A, &ma) != 0) {
          check_true(0, "the analysis covers EPEC on the fluid");
          sphstab_sim_free(sim);
          continue;
        }
        st = jac_jacobian(sim, &cs, JAC_EPS, J, &m, mask, &leak);
        check_true(st == SPHSTAB_OK && m == ma, "the Jacobian (order %zu, the matrix's %zu)", m,
                   ma);
        if (st == SPHSTAB_OK && m == ma) {
          double e = jac_error(J, A, m, mask);
          worst = fmax(worst, e);
          check_abs(e, 0, JAC_TOL, "EPEC fluid lattice %zu density %zu alpha %zu AS %zu", il, id,
                    iv, row[F_AS]);
        }
        sphstab_sim_free(sim);
      }
  printf("  worst %.3g of the norm (tolerance %g)\n", worst, JAC_TOL);
  test_end();
}

/* At rest in the prestressed state: the acceleration (2/dt of the leapfrog's
 * synchronous velocity v + dt/2 a) vanishes to round-off and S stays S0. */
static void test_rest(void)
{
  size_t il, f, ip, ias;
  double worst = 0.0;
  test_begin("the prestressed lattice at rest is the scheme's equilibrium (every lattice, form, "
             "prestress, artificial stress)");
  for (il = 0; il < 6; il++)
    for (f = 0; f < 4; f++)
      for (ip = 0; ip < 4; ip++)
        for (ias = 0; ias < 3; ias++) {
          size_t row[NF] = {il, f, 0, 0, ip, 0, ias, 0}, N, i, ns;
          tc_case cs;
          sphstab_sim *sim;
          double *v, *S, cl2, amax = 0.0, dmax = 0.0;
          int st;
          if ((ip == 1 || ip == 2) && ias == 2)
            continue;
          if (!make_case(row, (il + f + ip) % 2, &cs)) /* h/dx 1.3, the kernel cycled */
            continue;
          sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, &st);
          check_true(sim != NULL, "sim (%s)", sphstab_strerror(st));
          if (sim == NULL)
            continue;
          N = sphstab_sim_size(sim);
          ns = cs.p.dim == 1 ? 1 : cs.p.dim == 2 ? 3 : 6;
          v = (double *)malloc(N * (3 + 2 * ns) * sizeof *v);
          S = v + 3 * N;
          cl2 = cs.c * cs.c + 4.0 * cs.p.shear_modulus / (3.0 * cs.rho);
          sphstab_sim_synchronous_velocity(sim, v);
          for (i = 0; i < N * (size_t)cs.p.dim; i++)
            amax = fmax(amax, fabs(2.0 * v[i] / cs.p.dt) / (cl2 / cs.p.dx));
          sphstab_sim_get_field(sim, SPHSTAB_FIELD_STRESS, S + N * ns);
          sphstab_sim_step(sim, 1);
          sphstab_sim_get_field(sim, SPHSTAB_FIELD_STRESS, S);
          for (i = 0; i < N * ns; i++)
            dmax = fmax(dmax, fabs(S[i] - S[N * ns + i]));
          for (i = 0; i < ns; i++) {
            static const size_t at[3][6] = {{0}, {0, 4, 1}, {0, 4, 8, 1, 2, 5}};
            check_true(S[N * ns + i] == cs.p.deviatoric_prestress[at[cs.p.dim - 1][i]],
                       "lattice %zu: the stress field's component %zu is S0's", il, i);
          }
          worst = fmax(worst, amax);
          check_abs(amax, 0, REST_TOL, "lattice %zu form %zu prestress %zu AS %zu: |a| dx / c_L^2",
                    il, f, ip, ias);
          check_abs(dmax / (cs.rho * cl2), 0, REST_TOL,
                    "lattice %zu form %zu prestress %zu AS %zu: S stays S0 (in rho c_L^2)", il, f,
                    ip, ias);
          free(v);
          sphstab_sim_free(sim);
        }
  printf("  worst |a| %.3g c_L^2/dx (tolerance %g)\n", worst, REST_TOL);
  test_end();
}

int main(int argc, char **argv)
{
  int tier =
      argc == 2 && strcmp(argv[1], "--stratified") == 0 ? TIER_STRATIFIED : check_tier(argc, argv);
  full_tier = tier == CHECK_FULL || tier == TIER_STRATIFIED;
  test_rest();
  test_epec_fluid();
  test_jacobian(tier);
  return check_summary();
}
