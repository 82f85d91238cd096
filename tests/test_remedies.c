/* test_remedies.c: the 1D analysis of artificial stress, XSPH, the equations of state and the integrators against the long-double oracle of tests/oracle_remedies.h. */
#include <stdlib.h>

#include <lapacke.h>

#include "cases.h"
#include "check.h"
#include "core/internal.h" /* white-box: the remedy plan */
#include "plan/scene.h"
#include "oracle_remedies.h"

/*
 * The scenes: every kernel, form and density estimator, h/dx in {0.93,
 * 1.37, 1.7, 2.61}, strain -0.031 (tension) and +0.023, alpha 0 and 0.43,
 * each EOS (linear; Tait gamma 7 with P_b 0.004 K; polytrope gamma 1.4)
 * and six remedy settings: none, artificial stress eps 0.3 n 4 (per
 * particle and frozen), eps 0.2 with eps_c 0.15, n 2.5 and dp 0.9 dx,
 * XSPH 0.5, and AS 0.3 with XSPH 0.5.  High-entropy numbers elsewhere
 * (dx 0.731, m 1.37, K 2.385).
 *
 * Tiers: --full (make check-deep, through tests/test_remedy_docs.sh --full,
 * which holds its counts against docs/theory.md 10.4) runs r and s on the
 * whole product of those settings (27648 scenes) and each other test on
 * every n-th scene of it (n = 7, 37, 3, 11, 29 as each says); make test
 * runs every test on the scenes of a covering array of strength 2 of the
 * eight settings (tests/cases.h's tc_pairs: every pair of values of two
 * settings), with the "enough scenes" floors scaled to it.
 */

#define NKIND 6
#define NEOS 3

static const double hdxs[] = {0.93, 1.37, 1.7, 2.61};
static const double strains[] = {-0.031, 0.023};
static const double thetas[] = {0.013, 0.3141, 0.9, 1.234567, 1.9, 2.5, 2.9, 3.1, 3.14159265358979323846};

/* theta as the oracle takes it: the double nearest pi is pi (the library
 * reduces theta to [0, pi] and takes that value as the 2 dx mode). */
static long double lth(double theta)
{
  return theta == 3.14159265358979323846 ? OREM_PI : (long double)theta;
}

static void remedy_kind(sphstab_params *p, int kind)
{
  p->as_epsilon = p->as_epsilon_c = p->xsph_epsilon = 0.0;
  p->as_n = 4.0;
  p->as_dp = 0.0;
  p->as_frozen = 0;
  switch (kind) {
  case 1:
    p->as_epsilon = 0.3;
    break;
  case 2:
    p->as_epsilon = 0.3;
    p->as_frozen = 1;
    break;
  case 3:
    p->as_epsilon = 0.2;
    p->as_epsilon_c = 0.15;
    p->as_n = 2.5;
    p->as_dp = 0.9 * p->dx;
    break;
  case 4:
    p->xsph_epsilon = 0.5;
    break;
  case 5:
    p->as_epsilon = 0.3;
    p->xsph_epsilon = 0.5;
    break;
  default:
    break;
  }
}

static void eos_kind(sphstab_params *p, int e)
{
  p->eos = (sphstab_eos)e;
  p->background_pressure = 0.0;
  p->gamma = 7.0;
  if (e == SPHSTAB_EOS_TAIT)
    p->background_pressure = 0.004 * p->bulk_modulus;
  if (e == SPHSTAB_EOS_POLYTROPE)
    p->gamma = 1.4;
}

/* Scene i of the product (see the top); returns 0 past the end. */
static int scene_params(size_t i, sphstab_params *p)
{
  size_t n = i;
  sphstab_params_init(p);
  p->kernel = sphstab_kernel_get(n % sphstab_kernel_count());
  n /= sphstab_kernel_count();
  p->form = (sphstab_form)(n % 4);
  n /= 4;
  p->density = (sphstab_density)(n % 3);
  n /= 3;
  p->dx = 0.731;
  p->h = hdxs[n % 4] * p->dx;
  n /= 4;
  p->mass = 1.37;
  p->bulk_modulus = 2.385;
  p->rho0 = p->mass / p->dx * (1.0 - strains[n % 2]);
  n /= 2;
  p->alpha = n % 2 ? 0.43 : 0.0;
  p->epsilon = n % 2 ? 0.01 : 0.0;
  n /= 2;
  eos_kind(p, (int)(n % NEOS));
  n /= NEOS;
  remedy_kind(p, (int)(n % NKIND));
  n /= NKIND;
  p->dt = 0.05;
  return n == 0;
}

/* The scenes of the tier: --full every stride-th scene of the product
 * (stride 1: all), make test the covering array's (suite, nsuite). */
static int tier;
static size_t suite[128], nsuite;

static void plan_suite(void)
{
  static const char *const names[8] = {"kernel", "form",  "density", "h/dx",
                                       "strain", "alpha", "EOS",     "remedy"};
  static tc_pairs t;
  size_t nv[8] = {0, 4, 3, 4, 2, 2, NEOS, NKIND}, row[8], f;
  nv[0] = sphstab_kernel_count();
  tc_pairs_init(&t, 8, nv);
  while (nsuite < sizeof suite / sizeof suite[0] && tc_pairs_next(&t, row, NULL)) {
    size_t i = 0;
    tc_pairs_add(&t, row);
    for (f = 8; f-- > 0;) /* scene_params' mixed radix, the kernel least significant */
      i = i * nv[f] + row[f];
    suite[nsuite++] = i;
  }
  test_begin("make test's scenes: every pair of values of two settings");
  tc_pairs_check(&t, "scenes", names);
  test_end();
}

/* Scene n of a test that takes every stride-th scene of the product: its
 * index *i and parameters; 0 past the end. */
static int scene_at(size_t n, size_t stride, size_t *i, sphstab_params *p)
{
  if (tier != CHECK_FULL) {
    if (n >= nsuite)
      return 0;
    *i = suite[n];
  } else {
    *i = n * stride;
  }
  return scene_params(*i, p);
}

/* The floor f of an "enough" check of --full, for make test's scenes: a
 * tenth of its share of them, at least 2. */
static size_t enough(size_t f, size_t stride)
{
  size_t m;
  if (tier == CHECK_FULL)
    return f;
  m = f * nsuite * stride / 27648 / 10;
  return m < 2 ? 2 : m;
}

/* r, s and the remedy's own term against the oracle. */
static void test_rs(void)
{
  size_t sn;
  size_t i, t, meaningful = 0;
  double worst_own = 0.0;
  sphstab_params p;
  test_begin("r(theta), s(theta) with artificial stress, XSPH and every EOS against the "
             "long-double oracle (64 eps of the terms' magnitudes)");
  for (sn = 0; scene_at(sn, 1, &i, &p); sn++) {
    sphstab_params q = p;
    sphstab_scene *sc, *s0;
    int st;
    remedy_kind(&q, 0);
    sc = sphstab_scene_alloc(&p, &st);
    s0 = sphstab_scene_alloc(&q, &st);
    if (sc == NULL || s0 == NULL) {
      check_true(0, "scene %zu: alloc status %d", i, st);
      sphstab_scene_free(sc);
      sphstab_scene_free(s0);
      continue;
    }
    for (t = 0; t < sizeof thetas / sizeof thetas[0]; t++) {
      orem_mode o = orem_mode_at(&p, lth(thetas[t]));
      orem_mode o0 = orem_mode_at(&q, lth(thetas[t]));
      double r, s, r0, s0v, tol;
      sphstab_rs(sc, thetas[t], &r, &s);
      sphstab_rs(s0, thetas[t], &r0, &s0v);
      /* The library's s agrees with the terms summed exactly to a few eps
       * of their magnitudes per shell (shells.c); 64 eps covers the
       * oracle's rounding too. */
      tol = 64.0 * DBL_EPSILON * (double)(o.scale + o0.scale);
      check_abs(s, (double)o.s, tol, "scene %zu theta %g: s", i, thetas[t]);
      check_abs(r, (double)o.r, 64.0 * DBL_EPSILON * fabs((double)o.r) + 1e-300, "scene %zu: r", i);
      /* The remedy's own term: s with it minus s without it, against the
       * oracle's difference, to the same tolerance; a difference at least
       * 1e4 times the tolerance counts as a meaningful check (a missing
       * or mis-signed term could not hide under the larger ones). */
      if (p.as_epsilon > 0.0 || p.xsph_epsilon > 0.0) {
        double d = s - s0v, dw = (double)(o.s - o0.s);
        check_abs(d, dw, tol, "scene %zu theta %g: the remedy's own term", i, thetas[t]);
        if (fabs(dw) > 1e4 * tol) {
          meaningful++;
          worst_own = fmax(worst_own, fabs(d - dw) / fabs(dw));
        }
      }
    }
    sphstab_scene_free(sc);
    sphstab_scene_free(s0);
  }
  printf("  remedy's own term: %zu meaningful checks, worst relative error %.3g\n", meaningful,
         worst_own);
  check_true(meaningful > enough(10000, 1), "enough meaningful checks of the remedy's own term");
  test_end();
}

/* Eigenvalues of the n x n long-double matrix (as doubles) by dgeev. */
static int eig_of(const long double *a, int n, double *wr, double *wi)
{
  double m[36], work[256];
  int i, j;
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++)
      m[j * n + i] = (double)a[i * n + j]; /* column-major */
  return (int)LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, m, n, wr, wi, NULL, 1, NULL, 1,
                                 work, 256);
}

static double spectral_radius(const long double *a, int n)
{
  double wr[6], wi[6], best = 0.0;
  int i;
  if (eig_of(a, n, wr, wi) != 0)
    return SPHSTAB__NAN;
  for (i = 0; i < n; i++)
    best = fmax(best, hypot(wr[i], wi[i]));
  return best;
}

/* The amplification matrix, the eigenvalues and the rate of each
 * integrator against the oracle's step-by-step matrix. */
static void test_matrices(void)
{
  size_t sn;
  size_t i, t;
  int ig;
  sphstab_params p;
  test_begin("amplification matrices of the leapfrog, KDK and PEC = the oracle's one-step map "
             "(1e-13 of the norm); eigenvalues and rates = dgeev's of that map");
  for (sn = 0; scene_at(sn, 7, &i, &p); sn++) {
    for (ig = 0; ig < 3; ig++) {
      sphstab_scene *sc;
      int st;
      p.integrator = (sphstab_integrator)ig;
      p.dt = ig == 2 ? 0.02 : 0.3;
      sc = sphstab_scene_alloc(&p, &st);
      if (sc == NULL) {
        check_true(0, "scene %zu: status %d", i, st);
        continue;
      }
      for (t = 0; t < sizeof thetas / sizeof thetas[0]; t++) {
        orem_mode o = orem_mode_at(&p, lth(thetas[t]));
        orem_scheme os = orem_scheme_of(&p, &o);
        long double A[36], nrm = 0;
        double a[36], re[6], im[6], wr[6], wi[6], rate, lmax = 0.0, lib = 0.0;
        size_t n, ne, k;
        int no = orem_matrix(&os, A), j;
        st = sphstab_amplification(sc, thetas[t], a, &n);
        check_int(st, SPHSTAB_OK, "amplification");
        check_int((int)n, no, "scene %zu integrator %d: order", i, ig);
        check_int((int)sphstab_scene_order(sc), no, "scene_order");
        if (st != SPHSTAB_OK || (int)n != no)
          continue;
        for (k = 0; k < n * n; k++)
          nrm += A[k] * A[k];
        nrm = sqrtl(nrm);
        /* The matrix entries are products of r, k_x, k_rho, chi, p (each
         * within 64 eps of the terms' magnitudes) with dt and dt^2. */
        for (k = 0; k < n * n; k++)
          check_abs(a[k], (double)A[k], 1e-13 * (double)nrm, "scene %zu integ %d theta %g entry %zu",
                    i, ig, thetas[t], k);
        sphstab_eigenvalues(sc, thetas[t], re, im, &ne);
        check_int((int)ne, no, "eigenvalue count");
        eig_of(A, no, wr, wi);
        for (j = 0; j < no; j++)
          lmax = fmax(lmax, hypot(wr[j], wi[j]));
        for (k = 0; k < ne; k++)
          lib = fmax(lib, hypot(re[k], im[k]));
        /* A double root (a neutral mode) is found to sqrt(eps) by dgeev. */
        check_abs(lib, lmax, 1e-7, "scene %zu integ %d theta %g: spectral radius", i, ig, thetas[t]);
        if (sphstab_growth_rate(sc, thetas[t], &rate) == SPHSTAB_OK && lmax > 0.0) {
          double want = log(lmax) / p.dt;
          if (p.density == SPHSTAB_DENSITY_CONTINUITY && want < 0.0)
            want = 0.0;
          /* The library's rate takes a neutral s (within round-off) as 0. */
          check_abs(rate, want, 1e-7 / p.dt, "scene %zu integ %d theta %g: rate", i, ig, thetas[t]);
        }
      }
      sphstab_scene_free(sc);
    }
  }
  test_end();
}

/* dt_max of each integrator brackets the spectral radius over theta. */
static void test_dt_max(void)
{
  size_t sn;
  size_t i, t, nst = 0;
  int ig;
  sphstab_params p;
  static orem_mode modes[721];
  test_begin("dt_max of the leapfrog, KDK and PEC: spectral radius of the oracle's map <= 1 at "
             "0.999 dt_max (every theta), > 1 at 1.001 dt_max (some theta)");
  for (sn = 0; scene_at(sn, 37, &i, &p); sn++) {
    int planned = 0;
    if (p.alpha == 0.0)
      continue; /* PEC has no stable dt without viscosity; the others are checked there too */
    for (ig = 0; ig < 3; ig++) {
      sphstab_scene *sc;
      sphstab_verdict v;
      double dtm, worst_lo = 0.0, worst_hi = 0.0;
      int st, side;
      p.integrator = (sphstab_integrator)ig;
      sc = sphstab_scene_alloc(&p, &st);
      if (sc == NULL || sphstab_stability(sc, &v, &dtm) != SPHSTAB_OK) {
        check_true(0, "scene %zu", i);
        sphstab_scene_free(sc);
        continue;
      }
      sphstab_scene_free(sc);
      if (v == SPHSTAB_UNSTABLE || !(dtm > 0.0) || !(dtm < HUGE_VAL))
        continue;
      nst++;
      /* The modes depend on neither dt nor the integrator: once a scene. */
      for (t = 1; t <= 720 && !planned; t++)
        modes[t] = orem_mode_at(&p, OREM_PI * (long double)t / 720.0L);
      planned = 1;
      for (side = 0; side < 2; side++) {
        sphstab_params q = p;
        q.dt = dtm * (side ? 1.001 : 0.999);
        for (t = 1; t <= 720; t++) {
          long double A[36];
          orem_scheme os = orem_scheme_of(&q, &modes[t]);
          int no = orem_matrix(&os, A);
          double rho = spectral_radius(A, no);
          if (side)
            worst_hi = fmax(worst_hi, rho);
          else
            worst_lo = fmax(worst_lo, rho);
        }
      }
      /* 1e-9: dgeev's error on a (near-)double root at |lambda| = 1. */
      check_true(worst_lo <= 1.0 + 1e-9, "scene %zu integ %d: max |lambda| %.17g at 0.999 dt_max %g",
                 i, ig, worst_lo, dtm);
      check_true(worst_hi > 1.0 + 1e-12, "scene %zu integ %d: max |lambda| %.17g at 1.001 dt_max %g",
                 i, ig, worst_hi, dtm);
    }
  }
  check_true(nst > enough(20, 37), "enough stable scenes (%zu)", nst);
  test_end();
}

/* KDK without viscosity is the leapfrog exactly. */
static void test_kdk_is_leapfrog(void)
{
  size_t sn;
  size_t i, t;
  sphstab_params p;
  test_begin("KDK without viscosity = the leapfrog: verdict, dt_max, fastest mode bit for bit; "
             "eigenvalues the leapfrog's and 0");
  for (sn = 0; scene_at(sn, 3, &i, &p); sn++) {
    sphstab_params q;
    sphstab_scene *a, *b;
    sphstab_verdict va, vb;
    double da, db, ta, tb, ga, gb;
    int st;
    if (p.alpha != 0.0)
      continue;
    q = p;
    q.integrator = SPHSTAB_INTEGRATOR_KDK;
    a = sphstab_scene_alloc(&p, &st);
    b = sphstab_scene_alloc(&q, &st);
    if (a == NULL || b == NULL) {
      check_true(0, "scene %zu", i);
      sphstab_scene_free(a);
      sphstab_scene_free(b);
      continue;
    }
    sphstab_stability(a, &va, &da);
    sphstab_stability(b, &vb, &db);
    sphstab_max_growth(a, &ta, &ga);
    sphstab_max_growth(b, &tb, &gb);
    check_true(va == vb && da == db && ta == tb && ga == gb,
               "scene %zu: verdict %d %d, dt_max %.17g %.17g, fastest %.17g %.17g rate %.17g %.17g",
               i, (int)va, (int)vb, da, db, ta, tb, ga, gb);
    for (t = 0; t < sizeof thetas / sizeof thetas[0]; t++) {
      double ra[6], ia[6], rb[6], ib[6];
      size_t na, nb, k, zero = 0;
      sphstab_eigenvalues(a, thetas[t], ra, ia, &na);
      sphstab_eigenvalues(b, thetas[t], rb, ib, &nb);
      check_int((int)nb, (int)na + 1, "count");
      for (k = 0; k < nb; k++) {
        if (rb[k] == 0.0 && ib[k] == 0.0)
          zero++;
      }
      check_true(zero >= 1, "scene %zu: a zero root", i);
      if (p.density != SPHSTAB_DENSITY_CONTINUITY) {
        for (k = 0; k < na; k++)
          check_true(ra[k] == rb[k] && ia[k] == ib[k], "scene %zu theta %g: root %zu", i,
                     thetas[t], k);
      }
    }
    sphstab_scene_free(a);
    sphstab_scene_free(b);
  }
  test_end();
}

/* s > 0 grows at every dt under every integrator. */
static void test_tension_all_integrators(void)
{
  size_t sn;
  static const double dts[] = {1e-6, 1e-3, 0.05, 0.3, 1.0, 10.0, 1e3};
  size_t i, k, nun = 0;
  int ig;
  sphstab_params p;
  test_begin("a mode with s > 0 grows at every dt (1e-6 to 1e3) under the leapfrog, KDK and PEC, "
             "and dt_max is 0");
  for (sn = 0; scene_at(sn, 11, &i, &p); sn++) {
    sphstab_scene *sc;
    double th, g, dtm;
    sphstab_verdict v;
    int st;
    sc = sphstab_scene_alloc(&p, &st);
    if (sc == NULL)
      continue;
    sphstab_stability(sc, &v, &dtm);
    sphstab_max_growth(sc, &th, &g);
    sphstab_scene_free(sc);
    if (v != SPHSTAB_UNSTABLE)
      continue;
    nun++;
    for (ig = 0; ig < 3; ig++)
      for (k = 0; k < sizeof dts / sizeof dts[0]; k++) {
        sphstab_params q = p;
        double rate, semi;
        q.integrator = (sphstab_integrator)ig;
        q.dt = dts[k];
        sc = sphstab_scene_alloc(&q, &st);
        if (sc == NULL) {
          check_true(0, "scene %zu alloc", i);
          continue;
        }
        check_int(sphstab_growth_rate(sc, th, &rate), SPHSTAB_OK, "rate");
        sphstab_growth_semidiscrete(sc, th, &semi);
        sphstab_stability(sc, &v, &dtm);
        check_true(rate > 0.0 && semi > 0.0, "scene %zu integ %d dt %g theta %g: rate %g semi %g", i,
                   ig, dts[k], th, rate, semi);
        check_true(v == SPHSTAB_UNSTABLE && dtm == 0.0, "scene %zu integ %d: verdict %d dt_max %g",
                   i, ig, (int)v, dtm);
        sphstab_scene_free(sc);
      }
  }
  check_true(nun > enough(50, 11), "enough unstable scenes (%zu)", nun);
  test_end();
}

/* As dt -> 0 every integrator's rate tends to the semi-discrete rate, and
 * the roots keep their accuracy there (no s dt^2 lost against 1). */
static void test_small_dt(void)
{
  size_t sn;
  static const double dts[] = {1e-5, 1e-9, 1e-30, 1e-200};
  size_t i, t, k;
  int ig;
  sphstab_params p;
  test_begin("rates of the leapfrog, KDK and PEC tend to the semi-discrete rate as dt -> 0 "
             "(dt 1e-5 to 1e-200: within 1e-12 w + 4 dt w^2, w = |r| + sqrt|s|)");
  for (sn = 0; scene_at(sn, 29, &i, &p); sn++) {
    for (ig = 0; ig < 3; ig++)
      for (k = 0; k < sizeof dts / sizeof dts[0]; k++) {
        sphstab_scene *sc;
        int st;
        p.integrator = (sphstab_integrator)ig;
        p.dt = dts[k];
        sc = sphstab_scene_alloc(&p, &st);
        if (sc == NULL) {
          check_true(0, "scene %zu", i);
          continue;
        }
        for (t = 0; t < sizeof thetas / sizeof thetas[0]; t++) {
          double rate, semi, r, s;
          sphstab_growth_rate(sc, thetas[t], &rate);
          sphstab_growth_semidiscrete(sc, thetas[t], &semi);
          sphstab_rs(sc, thetas[t], &r, &s);
          /* The rate differs from the semi-discrete one by O(dt |omega|^2)
           * (the scheme's error); the scale of omega is |r| + sqrt|s|. */
          {
            double w = fabs(r) + sqrt(fabs(s)), tol = 1e-12 * w + 4.0 * dts[k] * w * w;
            check_abs(rate, semi, tol + 1e-300, "scene %zu integ %d dt %g theta %g", i, ig, dts[k],
                      thetas[t]);
          }
        }
        sphstab_scene_free(sc);
      }
  }
  test_end();
}

/* With every new field at its default the remedy paths are not taken. */
static void test_default_paths(void)
{
  size_t i;
  test_begin("defaults take none of the remedy paths (no AS or XSPH plan, the leapfrog)");
  for (i = 0; i < 3 * sphstab_kernel_count(); i++) {
    sphstab_params p;
    sphstab_scene *sc;
    int st;
    sphstab_params_init(&p);
    p.kernel = sphstab_kernel_get(i % sphstab_kernel_count());
    p.density = (sphstab_density)(i / sphstab_kernel_count());
    p.h = 1.37;
    sc = sphstab_scene_alloc(&p, &st);
    check_true(sc != NULL && !sc->remedy && !sc->as_on && !sc->xsph_on &&
                   sc->p.integrator == SPHSTAB_INTEGRATOR_LEAPFROG && sc->pi_sums.kas == 0.0 &&
                   sc->pi_sums.xs == 0.0 && sc->aKA == 0.0 && sc->ax == 0.0,
               "scene %zu", i);
    /* A re-plan back to the defaults drops the remedy plan. */
    p.as_epsilon = 0.3;
    p.xsph_epsilon = 0.5;
    check_int(sphstab_scene_set_params(sc, &p), SPHSTAB_OK, "set AS and XSPH");
    check_true(sc->remedy && sc->as_on && sc->xsph_on, "remedy planned");
    p.as_epsilon = 0.0;
    p.xsph_epsilon = 0.0;
    check_int(sphstab_scene_set_params(sc, &p), SPHSTAB_OK, "back to defaults");
    check_true(!sc->remedy && !sc->as_on && !sc->xsph_on && sc->pi_sums.kas == 0.0, "dropped");
    sphstab_scene_free(sc);
  }
  /* 2D and 3D: no AS table, no remedy zone sums. */
  for (i = 2; i <= 3; i++) {
    sphstab_params p;
    sphstab_scene *sc;
    sphstab_verdict v;
    double dt;
    int st;
    sphstab_params_init(&p);
    p.dim = (int)i;
    p.density = SPHSTAB_DENSITY_SUMMATION;
    p.h = 1.3;
    sc = sphstab_scene_alloc(&p, &st);
    check_true(sc != NULL, "dim %zu", i);
    if (sc == NULL)
      continue;
    sphstab_stability(sc, &v, &dt);
    check_true(!sc->remedy && sc->nd->nba == NULL && sc->nd->zxsums == NULL, "dim %zu: no remedy plan",
               i);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* Bad values of the new fields get a clear status, naming the field. */
static void test_bad_fields(void)
{
  static const struct {
    const char *what, *field;
    int status;
  } cases[] = {
      {"as_epsilon -0.1", "as_epsilon", SPHSTAB_EDOM},
      {"as_epsilon NaN", "as_epsilon", SPHSTAB_EDOM},
      {"as_epsilon_c inf", "as_epsilon_c", SPHSTAB_EDOM},
      {"as_n 0", "as_n", SPHSTAB_EDOM},
      {"as_dp -1", "as_dp", SPHSTAB_EDOM},
      {"as_dp beyond the support", "as_dp", SPHSTAB_EDOM},
      {"dx beyond the support (dp = dx, h = 0.4 dx)", "as_dp", SPHSTAB_EDOM},
      {"as_frozen 2", "as_frozen", SPHSTAB_EINVAL},
      {"xsph_epsilon -1", "xsph_epsilon", SPHSTAB_EDOM},
      {"eos 7", "eos", SPHSTAB_EINVAL},
      {"gamma 0", "gamma", SPHSTAB_EDOM},
      {"background_pressure with the linear EOS", "background_pressure", SPHSTAB_EINVAL},
      {"background_pressure NaN with Tait", "background_pressure", SPHSTAB_EDOM},
      {"integrator COUNT", "integrator", SPHSTAB_EINVAL},
  };
  size_t i;
  test_begin("bad remedy, EOS and integrator fields: EINVAL or EDOM naming the field; no scene");
  for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    sphstab_params p;
    const char *field = NULL, *reason = NULL;
    int st;
    sphstab_params_init(&p);
    p.h = 1.3;
    switch (i) {
    case 0:
      p.as_epsilon = -0.1;
      break;
    case 1:
      p.as_epsilon = (double)NAN;
      break;
    case 2:
      p.as_epsilon_c = (double)INFINITY;
      break;
    case 3:
      p.as_n = 0.0;
      break;
    case 4:
      p.as_dp = -1.0;
      break;
    case 5:
      p.as_epsilon = 0.3;
      p.as_dp = 2.7;
      break;
    case 6:
      p.as_epsilon = 0.3;
      p.h = 0.4;
      break;
    case 7:
      p.as_frozen = 2;
      break;
    case 8:
      p.xsph_epsilon = -1.0;
      break;
    case 9:
      p.eos = (sphstab_eos)7;
      break;
    case 10:
      p.gamma = 0.0;
      break;
    case 11:
      p.background_pressure = 0.1;
      break;
    case 12:
      p.eos = SPHSTAB_EOS_TAIT;
      p.background_pressure = (double)NAN;
      break;
    default:
      p.integrator = SPHSTAB_INTEGRATOR_COUNT;
    }
    st = sphstab_params_check_field(&p, &field, &reason);
    check_int(st, cases[i].status, "%s: status", cases[i].what);
    check_true(field != NULL && strcmp(field, cases[i].field) == 0 && reason != NULL,
               "%s: field %s", cases[i].what, field ? field : "(null)");
    check_true(sphstab_scene_alloc(&p, &st) == NULL && st == cases[i].status, "%s: alloc",
               cases[i].what);
  }
  /* An EOS state that is not representable: Tait with gamma 1e3 in
   * compression overflows x^gamma. */
  {
    sphstab_params p;
    int st;
    sphstab_params_init(&p);
    p.eos = SPHSTAB_EOS_TAIT;
    p.gamma = 1e4;
    p.rho0 = 0.5;
    check_true(sphstab_scene_alloc(&p, &st) == NULL && st == SPHSTAB_EDOM, "Tait overflow: EDOM");
  }
  test_end();
}

int main(int argc, char **argv)
{
  tier = check_tier(argc, argv);
  if (tier != CHECK_FULL)
    plan_suite();
  test_rs();
  test_matrices();
  test_dt_max();
  test_kdk_is_leapfrog();
  test_tension_all_integrators();
  test_small_dt();
  test_default_paths();
  test_bad_fields();
  return check_summary();
}
