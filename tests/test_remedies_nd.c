/* test_remedies_nd.c: the 2D/3D analysis of artificial stress, XSPH, the EOS and the integrators against the long-double oracle of tests/oracle_nd_remedies.h. */
#include <stdlib.h>

#include <lapacke.h>

#include "cases.h"
#include "check.h"
#include "oracle_nd_remedies.h"

/*
 * A stratified sample of the product lattice (square, hexagonal, cubic,
 * BCC, FCC) x kernel (cubic, quintic, Wendland C2) x form (asymmetric,
 * symmetric) x density (summation, continuity) x h/dx (1.3, 2.2) x strain
 * (-0.02, +0.02) x viscosity (0, 0.5) x remedy (AS 0.3 per particle, AS
 * 0.3 frozen, XSPH 0.5, AS 0.3 with XSPH 0.5, AS 0.2 + eps_c 0.15 with n
 * 2.5 and dp 0.9 dx) x EOS (linear, Tait) x integrator: every value of
 * each appears.  Per scene four wave vectors: a zone-boundary one and
 * three oblique ones.  --full (make check-deep, through
 * tests/test_remedy_docs.sh --full, which holds the counts against
 * docs/theory.md 10.4) takes every 17th scene of the product; make test
 * the scenes of a covering array of strength 2 of its ten settings
 * (tests/cases.h's tc_pairs: every pair of values of two settings).
 */

#define NLAT 5
static const struct {
  int dim;
  sphstab_lattice l;
} lats[NLAT] = {{2, SPHSTAB_LATTICE_SQUARE},
                {2, SPHSTAB_LATTICE_HEXAGONAL},
                {3, SPHSTAB_LATTICE_CUBIC},
                {3, SPHSTAB_LATTICE_BCC},
                {3, SPHSTAB_LATTICE_FCC}};
static const char *kernels[] = {"cubic", "quintic", "wendland-c2"};
static const double ks[4][3] = {
    {3.14159265358979323846, 0.0, 0.0}, {0.7, 1.3, 0.4}, {2.1, 0.35, 1.9}, {0.21, 0.05, 0.11}};

#define NPROD (NLAT * 3 * 2 * 2 * 2 * 2 * 2 * 5 * 2 * 3)

static void remedy(sphstab_params *p, int kind)
{
  switch (kind) {
  case 0:
    p->as_epsilon = 0.3;
    break;
  case 1:
    p->as_epsilon = 0.3;
    p->as_frozen = 1;
    break;
  case 2:
    p->xsph_epsilon = 0.5;
    break;
  case 3:
    p->as_epsilon = 0.3;
    p->xsph_epsilon = 0.5;
    break;
  default:
    p->as_epsilon = 0.2;
    p->as_epsilon_c = 0.15;
    p->as_n = 2.5;
    p->as_dp = 0.9 * p->dx;
  }
}

/* Scene i of the product. */
static sphstab_params scene(size_t i)
{
  size_t n = i;
  int il = (int)(n % NLAT), ik, f, d, kind, e, ig;
  double hdx, strain, alpha;
  sphstab_params p;
  n /= NLAT;
  ik = (int)(n % 3);
  n /= 3;
  f = n % 2 ? SPHSTAB_FORM_SYMMETRIC : SPHSTAB_FORM_ASYMMETRIC;
  n /= 2;
  d = n % 2 ? SPHSTAB_DENSITY_CONTINUITY : SPHSTAB_DENSITY_SUMMATION;
  n /= 2;
  hdx = n % 2 ? 2.2 : 1.3;
  n /= 2;
  strain = n % 2 ? 0.02 : -0.02;
  n /= 2;
  alpha = n % 2 ? 0.5 : 0.0;
  n /= 2;
  kind = (int)(n % 5);
  n /= 5;
  e = (int)(n % 2);
  n /= 2;
  ig = (int)(n % 3);
  p = tc_params(lats[il].dim, lats[il].l, sphstab_kernel_find(kernels[ik]), hdx, strain, alpha,
                (sphstab_form)f, (sphstab_density)d);
  remedy(&p, kind);
  if (e) {
    p.eos = SPHSTAB_EOS_TAIT;
    p.background_pressure = 0.004 * p.bulk_modulus;
  }
  p.integrator = (sphstab_integrator)ig;
  p.dt = 0.05;
  return p;
}

static double frob_l(const long double *a, int n)
{
  long double s = 0;
  int i;
  for (i = 0; i < n * n; i++)
    s += a[i] * a[i];
  return (double)sqrtl(s);
}

static double spectral_radius(const long double *a, int n)
{
  double m[196], wr[14], wi[14], work[512], best = 0.0;
  int i, j;
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++)
      m[j * n + i] = (double)a[i * n + j];
  if (LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, m, n, wr, wi, NULL, 1, NULL, 1, work, 512) != 0)
    return (double)NAN;
  for (i = 0; i < n; i++)
    best = fmax(best, hypot(wr[i], wi[i]));
  return best;
}

/* make test's scenes: the rows of a covering array of strength 2 of the
 * ten settings of scene(), as indices of the product; their number. */
static size_t plan_suite(size_t *idx, size_t room)
{
  static const char *const names[10] = {"lattice", "kernel", "form",   "density", "h/dx",
                                        "strain",  "alpha",  "remedy", "EOS",     "integrator"};
  static const size_t nv[10] = {NLAT, 3, 2, 2, 2, 2, 2, 5, 2, 3};
  static tc_pairs t;
  size_t row[10], n = 0, f;
  tc_pairs_init(&t, 10, nv);
  while (n < room && tc_pairs_next(&t, row, NULL)) {
    size_t i = 0;
    tc_pairs_add(&t, row);
    for (f = 10; f-- > 0;) /* scene()'s mixed radix, the lattice least significant */
      i = i * nv[f] + row[f];
    idx[n++] = i;
  }
  test_begin("make test's scenes: every pair of values of two settings");
  tc_pairs_check(&t, "scenes", names);
  test_end();
  return n;
}

static void test_modes(int tier)
{
  size_t i, meaningful = 0, idx[128], nscene, is;
  double worst_own = 0.0;
  nscene = tier == CHECK_FULL ? (NPROD + 16) / 17 : plan_suite(idx, sizeof idx / sizeof idx[0]);
  test_begin("2D/3D: S, the amplification matrix of each integrator, its spectral radius and the "
             "rate against the long-double oracle, with artificial stress, XSPH and Tait");
  for (is = 0; is < nscene; is++) {
    sphstab_params p, q;
    i = tier == CHECK_FULL ? 17 * is : idx[is];
    p = scene(i);
    q = p;
    sphstab_scene *sc, *s0;
    ondr_scene o, o0;
    int st, ik, d = p.dim;
    q.as_epsilon = q.as_epsilon_c = q.xsph_epsilon = 0.0;
    sc = sphstab_scene_alloc(&p, &st);
    s0 = sphstab_scene_alloc(&q, &st);
    if (sc == NULL || s0 == NULL || !ondr_init(&o, &p) || !ondr_init(&o0, &q)) {
      check_true(0, "scene %zu: plan (%d)", i, st);
      sphstab_scene_free(sc);
      sphstab_scene_free(s0);
      continue;
    }
    for (ik = 0; ik < 4; ik++) {
      long double th[3] = {(long double)ks[ik][0], (long double)ks[ik][1], (long double)ks[ik][2]};
      ondr_mode md = ondr_mode_at(&o, th), m0 = ondr_mode_at(&o0, th);
      long double A[196];
      double r[9], S[9], r0[9], S0[9], a[196], nrm, snrm = 0.0, rnrm = 0.0, rate, rho;
      size_t n, k;
      int no = ondr_matrix(&o, &md, (long double)p.dt, A);
      check_int(sphstab_rs_k(sc, ks[ik], r, S), SPHSTAB_OK, "rs_k");
      sphstab_rs_k(s0, ks[ik], r0, S0);
      for (k = 0; k < (size_t)(d * d); k++)
        snrm = fmax(snrm, fabs((double)md.Meff[k]) + fabs((double)m0.Meff[k]) +
                              fabs((double)(md.K[k])) + fabs((double)md.Ms[k]));
      for (k = 0; k < (size_t)(d * d); k++)
        rnrm = fmax(rnrm, fabs((double)md.R[k]));
      for (k = 0; k < (size_t)(d * d); k++) {
        /* The library's round-off rule: 8 (n + 4) eps of the magnitudes of
         * the terms for each side (n up to a few hundred neighbours), here
         * 4096 eps of the oracle's magnitudes, and 1e-13 of the largest
         * entry for the rounding of the phases. */
        double dw = (double)(md.Meff[k] - m0.Meff[k]);
        double tol = 4096 * DBL_EPSILON * (double)(md.scale + m0.scale) + 1e-13 * snrm;
        check_abs(S[k], (double)md.Meff[k], tol, "scene %zu k %d: S[%zu]", i, ik, k);
        /* R's entries are sums of terms of R's own scale (not S's: the
         * viscosity and the stress are independent), so 1e-12 of R's
         * largest entry, which covers the phases' rounding (1e-13) with a
         * margin; an off-diagonal entry that vanishes in exact arithmetic
         * is round-off of that scale. */
        check_abs(r[k], (double)md.R[k], 1e-12 * rnrm, "R[%zu]", k);
        /* The remedy's own term, S with it minus S without it. */
        check_abs(S[k] - S0[k], dw, tol, "scene %zu k %d: the remedy's own term S[%zu]", i, ik, k);
        if (fabs(dw) > 1e4 * tol) {
          meaningful++;
          worst_own = fmax(worst_own, fabs(S[k] - S0[k] - dw) / fabs(dw));
        }
      }
      check_int(sphstab_amplification_k(sc, ks[ik], a, &n), SPHSTAB_OK, "amplification_k");
      check_int((int)n, no, "scene %zu: order", i);
      check_int((int)sphstab_scene_order(sc), no, "scene_order");
      if ((int)n != no)
        continue;
      nrm = frob_l(A, no);
      for (k = 0; k < n * n; k++)
        check_abs(a[k], (double)A[k], 1e-12 * nrm, "scene %zu integ %d k %d: A[%zu]", i,
                  (int)p.integrator, ik, k);
      rho = spectral_radius(A, no);
      {
        double re[14], im[14], lib = 0.0;
        size_t ne;
        check_int(sphstab_eigenvalues_k(sc, ks[ik], re, im, &ne), SPHSTAB_OK, "eigenvalues_k");
        check_int((int)ne, no, "eigenvalue count");
        for (k = 0; k < ne; k++)
          lib = fmax(lib, hypot(re[k], im[k]));
        /* dgeev splits a double root (a neutral mode) by sqrt(eps). */
        check_abs(lib, rho, 1e-7, "scene %zu integ %d k %d: spectral radius", i, (int)p.integrator,
                  ik);
      }
      if (sphstab_growth_rate_k(sc, ks[ik], &rate) == SPHSTAB_OK) {
        double want = log(rho) / p.dt;
        if (p.density == SPHSTAB_DENSITY_CONTINUITY && want < 0.0)
          want = 0.0;
        check_abs(rate, want, 1e-7 / p.dt, "scene %zu integ %d k %d: rate", i, (int)p.integrator, ik);
      } else {
        check_true(0, "scene %zu: rate", i);
      }
    }
    ondr_free(&o);
    ondr_free(&o0);
    sphstab_scene_free(sc);
    sphstab_scene_free(s0);
  }
  printf("  remedy's own term: %zu meaningful checks, worst relative error %.3g\n", meaningful,
         worst_own);
  check_true(meaningful > (tier == CHECK_FULL ? 1000u : 2u * nscene),
             "enough meaningful checks of the remedy's own term");
  test_end();
}

/* dt_max against the spectral radius of the oracle's matrix on a grid of
 * the zone's box (2D: 32 x 32; 3D: 10^3), in compression with the
 * viscosity on (the general path): every lattice and integrator, two
 * stable scenes each, the remedy, form, density and EOS rotating.  make
 * test's tier: the first scene of each (FCC's with KDK excepted), and
 * the second ones of an integrator none of whose first scenes is stable
 * (PEC: of its 10 scenes only BCC's second is); the stable scenes checked
 * then still have every lattice, integrator, remedy, form, density and
 * EOS (the planning and the zone search of a scene cost as much as its
 * grid of modes). */
static void test_dt_max(int tier)
{
  size_t nst = 0, stable_of[3] = {0, 0, 0}, checked[3] = {0, 0, 0};
  int il, ig, j;
  test_begin("2D/3D dt_max of the leapfrog, KDK and PEC (viscosity on: the general path): "
             "spectral radius <= 1 at 0.999 dt_max on a grid of modes, > 1 at 1.02 dt_max somewhere");
  for (j = 0; j < 2; j++)
    for (il = 0; il < NLAT; il++)
      for (ig = 0; ig < 3; ig++) {
        /* Kernels and h/dx at which each lattice is stable in 2% compression
         * (the square and simple cubic lattices are unstable for most). */
        static const char *sk[NLAT][2] = {{"cubic", "cubic"},
                                          {"wendland-c2", "quintic"},
                                          {"cubic", "cubic"},
                                          {"wendland-c4", "wendland-c2"},
                                          {"quintic", "wendland-c2"}};
        static const double sh[NLAT][2] = {{1.3, 2.2}, {1.3, 1.7}, {1.3, 1.3}, {1.3, 1.7}, {1.3, 1.7}};
        int rot = il + 3 * ig + 7 * j;
        if (j == 1 && tier != CHECK_FULL && stable_of[ig] > 0)
          continue;
        /* FCC with KDK only in the full tier: its zone search alone is
         * about 9 s of CPU (the pair crossings' QR of order 30 at every
         * mode), most of this test's; make test checks KDK on the other
         * four lattices and FCC with the leapfrog and PEC. */
        if (tier != CHECK_FULL && il == NLAT - 1 && ig == SPHSTAB_INTEGRATOR_KDK)
          continue;
        sphstab_params p = tc_params(lats[il].dim, lats[il].l, sphstab_kernel_find(sk[il][j]),
                                     sh[il][j], 0.02, 0.5,
                                     rot % 2 ? SPHSTAB_FORM_SYMMETRIC : SPHSTAB_FORM_ASYMMETRIC,
                                     (rot / 2) % 2 ? SPHSTAB_DENSITY_CONTINUITY
                                                    : SPHSTAB_DENSITY_SUMMATION);
        sphstab_scene *sc;
        sphstab_verdict v;
        double dtm, lo = 0.0, hi = 0.0;
        ondr_scene o;
        int st, side, a, b, c, n = p.dim == 2 ? 32 : 10;
        remedy(&p, rot % 5);
        p.as_epsilon_c = fmax(p.as_epsilon_c, 0.1); /* the AS acts in compression too */
        if (rot % 4 == 3) {
          p.eos = SPHSTAB_EOS_TAIT;
          p.background_pressure = 0.004 * p.bulk_modulus;
        }
        p.integrator = (sphstab_integrator)ig;
        sc = sphstab_scene_alloc(&p, &st);
        if (sc == NULL || sphstab_stability(sc, &v, &dtm) != SPHSTAB_OK || !ondr_init(&o, &p)) {
          check_true(0, "lattice %d integ %d: plan %d", il, ig, st);
          sphstab_scene_free(sc);
          continue;
        }
        sphstab_scene_free(sc);
        if (v == SPHSTAB_UNSTABLE || !(dtm > 0.0) || !(dtm < HUGE_VAL)) {
          ondr_free(&o);
          continue;
        }
        nst++;
        checked[ig]++;
        if (j == 0)
          stable_of[ig]++;
        for (a = 0; a <= n; a++)
          for (b = 0; b <= n; b++)
            for (c = 0; c <= (p.dim == 3 ? n : 0); c++) {
              long double th[3] = {OND_PI * a / n, OND_PI * b / n, OND_PI * c / n}, A[196];
              ondr_mode md;
              if (a == 0 && b == 0 && c == 0)
                continue;
              md = ondr_mode_at(&o, th); /* one mode for both time steps */
              for (side = 0; side < 2; side++) {
                long double dt = (long double)dtm * (side ? 1.02L : 0.999L);
                double rho = spectral_radius(A, ondr_matrix(&o, &md, dt, A));
                if (side)
                  hi = fmax(hi, rho);
                else
                  lo = fmax(lo, rho);
              }
            }
        /* 1e-9: dgeev on a (near-)double root at |lambda| = 1.  The grid may
         * miss the limiting mode by its spacing; 2% above dt_max the
         * unstable modes fill a region wider than that. */
        check_true(lo <= 1.0 + 1e-9, "lattice %d integ %d: max |lambda| %.17g at 0.999 dt_max %g", il,
                   ig, lo, dtm);
        check_true(hi > 1.0 + 1e-12, "lattice %d integ %d: max |lambda| %.17g at 1.02 dt_max %g", il,
                   ig, hi, dtm);
        ondr_free(&o);
      }
  check_true(nst >= (tier == CHECK_FULL ? 12u : 7u), "enough stable scenes (%zu)", nst);
  /* make test's subset is chosen as it runs: it proves that it has every
   * integrator (the full tier runs every scene). */
  for (ig = 0; ig < 3 && tier != CHECK_FULL; ig++)
    check_true(checked[ig] > 0, "integrator %d: a stable scene checked", ig);
  test_end();
}

int main(int argc, char **argv)
{
  /* --modes or --dt-max: one of the two (for timing); --full: make
   * check-full's tier (both stable scenes of test_dt_max). */
  int i, modes = 1, dt_max = 1, tier = check_quick() ? CHECK_QUICK : CHECK_SUITE;
  for (i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--modes") == 0)
      dt_max = 0;
    else if (strcmp(argv[i], "--dt-max") == 0)
      modes = 0;
    else if (strcmp(argv[i], "--full") == 0)
      tier = CHECK_FULL;
    else {
      fprintf(stderr, "usage: %s [--modes | --dt-max] [--full]\n", argv[0]);
      return 2;
    }
  }
  if (modes)
    test_modes(tier);
  if (dt_max)
    test_dt_max(tier);
  return check_summary();
}
