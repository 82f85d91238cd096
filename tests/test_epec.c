/* test_epec.c: the EPEC integrator's analysis (matrix, eigenvalues, rate, dt_max) in 1D, 2D and 3D against its definition stepped by the long-double oracle of tests/oracle_nd_remedies.h. */
#include <stdlib.h>

#include <lapacke.h>

#include "cases.h"
#include "check.h"
#include "oracle_nd_remedies.h"

/*
 * EPEC is yh = y + (dt/2) F(y), y' = y + dt F(yh) on y = (v, x[, w]): the
 * oracle steps each basis vector through those two lines (its own F, in
 * long double), so its matrix is the definition, not the library's
 * polynomial I + dt F + dt^2 F^2 / 2.  Scenes: every lattice, summation
 * and continuity density, without and with viscosity, with per-particle
 * artificial stress (the general path in 2D/3D) and without; four wave
 * vectors each (a zone-boundary one, three oblique).  dt_max: stable
 * scenes (2% compression, viscosity on) in each dimension; the spectral
 * radius of the oracle's matrix on a grid of modes is at most 1 at 0.999
 * dt_max and above 1 at 1.02 dt_max; without viscosity an oscillation
 * grows at every dt (|lambda|^2 = 1 + (omega dt)^4 / 4), so dt_max is 0.
 */

#define NLAT TC_NALL
#define lats tc_all_lattices
static const double ks[4][3] = {
    {3.14159265358979323846, 0.0, 0.0}, {0.7, 1.3, 0.4}, {2.1, 0.35, 1.9}, {0.21, 0.05, 0.11}};

/* The spectral radius of the oracle's long-double matrix. */
static double radius_l(const long double *A, int n)
{
  double a[196];
  int i;
  for (i = 0; i < n * n; i++)
    a[i] = (double)A[i];
  return tc_spectral_radius(a, n);
}

/* Scene i of the 48 (lattice, density, viscosity, artificial stress). */
static sphstab_params scene(int i)
{
  int il = i % NLAT, cont = (i / NLAT) % 2, visc = (i / (2 * NLAT)) % 2, as = i / (4 * NLAT);
  sphstab_params p =
      tc_params(lats[il].dim, lats[il].l, sphstab_kernel_find("cubic"), 1.3, i % 3 ? -0.02 : 0.02,
                visc ? 0.5 : 0.0, i % 5 < 2 ? SPHSTAB_FORM_SYMMETRIC : SPHSTAB_FORM_ASYMMETRIC,
                cont ? SPHSTAB_DENSITY_CONTINUITY : SPHSTAB_DENSITY_SUMMATION);
  if (as)
    p.as_epsilon = 0.3;
  p.integrator = SPHSTAB_INTEGRATOR_EPEC;
  p.dt = 0.05;
  return p;
}

static void test_matrix(void)
{
  int i, ik;
  test_begin("EPEC: amplification matrix, spectral radius and rate against the definition, "
             "stepped by the long-double oracle (1D, 2D, 3D; densities, viscosity, AS)");
  for (i = 0; i < 4 * NLAT; i++) {
    sphstab_params p = scene(i);
    sphstab_scene *sc;
    ondr_scene o;
    int st, ny = 2 * p.dim + (p.density == SPHSTAB_DENSITY_CONTINUITY);
    sc = sphstab_scene_alloc(&p, &st);
    if (sc == NULL || !ondr_init(&o, &p)) {
      check_true(0, "scene %d: plan (%d)", i, st);
      sphstab_scene_free(sc);
      continue;
    }
    check_int((int)sphstab_scene_order(sc), ny, "scene %d: order (one copy of y)", i);
    for (ik = 0; ik < 4; ik++) {
      long double th[3] = {(long double)ks[ik][0], (long double)ks[ik][1], (long double)ks[ik][2]};
      long double A[196], nl = 0;
      ondr_mode md = ondr_mode_at(&o, th);
      int no = ondr_matrix(&o, &md, (long double)p.dt, A);
      double a[196], re[14], im[14], lib = 0.0, rho, rate, want;
      size_t n, k, ne;
      check_int(sphstab_amplification_k(sc, ks[ik], a, &n), SPHSTAB_OK, "amplification_k");
      check_int((int)n, no, "scene %d: order", i);
      if ((int)n != no)
        continue;
      for (k = 0; k < n * n; k++)
        nl += A[k] * A[k];
      /* 1e-12 of the norm: the library's S against the oracle's (the
       * remedies' suites hold S to 4096 eps of its terms' magnitudes and
       * 1e-13 of the largest entry), then two products with dt. */
      for (k = 0; k < n * n; k++)
        check_abs(a[k], (double)A[k], 1e-12 * (double)sqrtl(nl), "scene %d k %d: A[%zu]", i, ik, k);
      if (p.dim == 1) {
        /* The 1D per-mode matrix (the shells source) is the same. */
        double a1[36];
        size_t n1;
        check_int(sphstab_amplification(sc, ks[ik][0], a1, &n1), SPHSTAB_OK, "amplification");
        for (k = 0; k < n1 * n1 && n1 == n; k++)
          check_abs(a1[k], (double)A[k], 1e-12 * (double)sqrtl(nl), "scene %d k %d: 1D A[%zu]", i,
                    ik, k);
      }
      rho = radius_l(A, no);
      check_int(sphstab_eigenvalues_k(sc, ks[ik], re, im, &ne), SPHSTAB_OK, "eigenvalues_k");
      check_int((int)ne, no, "scene %d: eigenvalue count", i);
      for (k = 0; k < ne; k++)
        lib = fmax(lib, hypot(re[k], im[k]));
      /* 1e-7: dgeev splits a double root (a neutral mode) by sqrt(eps). */
      check_abs(lib, rho, 1e-7, "scene %d k %d: spectral radius", i, ik);
      check_int(sphstab_growth_rate_k(sc, ks[ik], &rate), SPHSTAB_OK, "growth_rate_k");
      want = log(rho) / p.dt;
      if (p.density == SPHSTAB_DENSITY_CONTINUITY && want < 0.0)
        want = 0.0; /* the neutral root lambda = 1 */
      check_abs(rate, want, 1e-7 / p.dt, "scene %d k %d: rate", i, ik);
    }
    ondr_free(&o);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* The largest spectral radius of the oracle's EPEC matrix at dt over a
 * grid of n points per axis of [0, pi]^d (the origin left out). */
static double grid_radius(const ondr_scene *o, int d, int n, long double dt)
{
  double best = 0.0;
  int a, b, c;
  for (a = 0; a <= n; a++)
    for (b = 0; b <= (d > 1 ? n : 0); b++)
      for (c = 0; c <= (d > 2 ? n : 0); c++) {
        long double th[3] = {OND_PI * a / n, OND_PI * b / n, OND_PI * c / n}, A[196];
        ondr_mode md;
        if (a == 0 && b == 0 && c == 0)
          continue;
        md = ondr_mode_at(o, th);
        best = fmax(best, radius_l(A, ondr_matrix(o, &md, dt, A)));
      }
  return best;
}

static void test_dt_max(void)
{
  /* Kernels and h/dx at which EPEC finds the lattice stable in 2%
   * compression with viscosity, symmetric form, summation density (a scan
   * of cubic, quintic, Wendland C2 and C4 at h/dx 1.3, 1.7, 2.2; the simple
   * cubic lattice has none, so it is left out here: its matrix is checked
   * above). */
  static const char *kern[NLAT] = {"cubic", "quintic",     "wendland-c2",
                                   NULL,    "wendland-c4", "wendland-c4"};
  static const double hdx[NLAT] = {1.3, 1.3, 1.3, 0.0, 1.3, 2.2};
  static const sphstab_density dens[NLAT] = {SPHSTAB_DENSITY_CONTINUITY, SPHSTAB_DENSITY_SUMMATION,
                                             SPHSTAB_DENSITY_SUMMATION,  SPHSTAB_DENSITY_SUMMATION,
                                             SPHSTAB_DENSITY_SUMMATION,  SPHSTAB_DENSITY_SUMMATION};
  int il, nstable = 0;
  test_begin("EPEC dt_max: spectral radius <= 1 at 0.999 dt_max on a grid of modes and > 1 at "
             "1.02 dt_max; 0 without viscosity");
  for (il = 0; il < NLAT; il++) {
    sphstab_params p;
    sphstab_scene *sc;
    sphstab_verdict v;
    ondr_scene o;
    double dtm, lo, hi;
    int st, n;
    if (kern[il] == NULL)
      continue;
    p = tc_params(lats[il].dim, lats[il].l, sphstab_kernel_find(kern[il]), hdx[il], 0.02, 0.5,
                  il % 2 ? SPHSTAB_FORM_ASYMMETRIC : SPHSTAB_FORM_SYMMETRIC, dens[il]);
    n = p.dim == 1 ? 400 : p.dim == 2 ? 32 : 10;
    p.integrator = SPHSTAB_INTEGRATOR_EPEC;
    sc = sphstab_scene_alloc(&p, &st);
    if (sc == NULL || sphstab_stability(sc, &v, &dtm) != SPHSTAB_OK || !ondr_init(&o, &p)) {
      check_true(0, "lattice %d: plan %d", il, st);
      sphstab_scene_free(sc);
      continue;
    }
    check_true(v == SPHSTAB_STABLE && dtm > 0.0 && dtm < HUGE_VAL, "lattice %d: stable, dt_max %g",
               il, dtm);
    if (v == SPHSTAB_STABLE && dtm > 0.0 && dtm < HUGE_VAL) {
      nstable++;
      lo = grid_radius(&o, p.dim, n, 0.999L * (long double)dtm);
      hi = grid_radius(&o, p.dim, n, 1.02L * (long double)dtm);
      /* 1e-9: dgeev on a (near-)double root at |lambda| = 1.  The grid
       * may miss the limiting mode by its spacing; 2% above dt_max the
       * unstable modes fill a region wider than that. */
      check_true(lo <= 1.0 + 1e-9, "lattice %d: max |lambda| %.17g at 0.999 dt_max %g", il, lo,
                 dtm);
      check_true(hi > 1.0 + 1e-12, "lattice %d: max |lambda| %.17g at 1.02 dt_max %g", il, hi, dtm);
    }
    ondr_free(&o);
    p.alpha = 0.0;
    check_int(sphstab_scene_set_params(sc, &p), SPHSTAB_OK, "set_params");
    check_int(sphstab_dt_max(sc, &dtm), SPHSTAB_OK, "dt_max");
    check_true(dtm == 0.0, "lattice %d: no viscosity, dt_max %g (an undamped oscillation grows)",
               il, dtm);
    sphstab_scene_free(sc);
  }
  check_int(nstable, NLAT - 1, "every lattice but the simple cubic had a stable scene");
  test_end();
}

int main(int argc, char **argv)
{
  (void)check_tier(argc, argv);
  test_matrix();
  test_dt_max();
  return check_summary();
}
