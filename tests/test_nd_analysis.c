/* test_nd_analysis.c: the 2D/3D analysis of the library against the long-double ND oracle, LAPACKE and zone scans. */
#include <float.h>
#include <lapacke.h>
#include <stdlib.h>

#include "cases.h"
#include "check.h"
#include "oracle_nd.h"
#include "sphstab.h"

/*
 * What the ND analysis must show, against
 * tests/oracle_nd.h (proved right by test_oracle_nd.c: on its own and
 * against the library's 1D results):
 *   1. S and R to 1e-12 of their norms: every lattice, kernel, form and
 *      estimator at random k (and with neighbours exactly on the edge);
 *   2. S and R symmetric, even, periodic over the reciprocal lattice,
 *      invariant under the point group (1e-12 of the norms);
 *   3. the continuum limit of the longitudinal omega^2;
 *   4. the commuting-path eigenvalues against LAPACKE (dgeev on the matrix of
 *      sphstab_amplification_k) and the oracle, to 1e-12;
 *   5. the continuity spectrum = the summation spectrum plus lambda = 1;
 *   6. max |lambda| <= 1 at 0.999 dt_max; growth found at dt_max (1 + 1e-3,
 *      1e-5, 1e-8), the narrow bands just above dt_max, on every lattice;
 *   7. sphstab_max_growth_k against a dense zone scan;
 *   8. the ND criterion;
 *   9. THEORY-ND section 8 items 3 and 4 as vectors;
 *  10. growth_factor_k against dgeev and the oracle's radius,
 *      growth_semidiscrete_k against the oracle's S and companion;
 *  11. the exact double root 1 of the zero modes at zero stress.
 * A failing status makes the check fail, never a crash.
 *
 * Why 1e-12 of the norm: the library sums at most a few thousand terms in
 * double, each with relative error of a few eps, so its error is at most
 * ~ n eps of the sum of magnitudes, 1e-13 for n = 1000; the sums of
 * magnitudes exceed the norm only where the terms cancel, which at random
 * k they do by a factor of a few.  The oracle's own error is 1e-16.
 */

#define NKERN 8
#define NLAT 5

static const sphstab_lattice lats[NLAT] = {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL,
                                           SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC,
                                           SPHSTAB_LATTICE_FCC};
static const int lat_dim[NLAT] = {2, 2, 3, 3, 3};
static const sphstab_form forms[4] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                      SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
static const char *form_names[4] = {"paper", "asym", "sym", "diff"};

/* A scene or NULL, with the failure counted. */
static sphstab_scene *scene(const sphstab_params *p)
{
  int st;
  sphstab_scene *sc = sphstab_scene_alloc(p, &st);
  check_int(st, SPHSTAB_OK, "scene_alloc dim %d lattice %d", p->dim, (int)p->lattice);
  return sc;
}

static double fro_d(int n, const double *a)
{
  double s = 0;
  int i;
  for (i = 0; i < n * n; i++)
    s += a[i] * a[i];
  return sqrt(s);
}

static long double fro_ld(int n, const long double *a)
{
  long double s = 0;
  int i;
  for (i = 0; i < n * n; i++)
    s += a[i] * a[i];
  return sqrtl(s);
}

/* Compare a library d x d matrix with the oracle's, to tol of the oracle's
 * norm plus an absolute floor (the error no double evaluation can avoid:
 * phase_floors). */
static void check_mat(int d, const double *got, const long double *want, double tol, double floor,
                      const char *what, const char *ctx)
{
  double nrm = (double)fro_ld(d, want);
  int i;
  for (i = 0; i < d * d; i++)
    check_abs(got[i], (double)want[i], tol * nrm + floor, "%s[%d] %s", what, i, ctx);
}

/* The error of S and R that a double evaluation cannot avoid: the phase
 * k.x_j = theta.e_j is rounded to about 4 eps sum |theta_a e_a| (theta and
 * the Cartesian offsets are doubles), which moves 2 (1 - cos) and 2 sin by
 * twice that, and each sin, cos and product adds a few eps.  Where S or R
 * cancels to far below the magnitude of its terms (the difference form's
 * S = m^2 q t t^T at a near-zero of t, a k near a reciprocal vector) this
 * dominates 1e-12 of the norm.  Returned as absolute bounds, 4 times the
 * first-order estimate:
 *   dS <= |m F0| sum dv_j |H_j| + |m q| (2 |t| + dt) dt m,  dt = sum ds_j |G_j|,
 *   dR <= |m nu / rho^2| sum dv_j |V_j|,
 * dv_j = ds_j = 2 dphi_j + 16 eps. */
static void phase_floors(const ond_scene *o, const long double *theta, double *fS, double *fR)
{
  long double t[3] = {0, 0, 0}, sT = 0, sV = 0, st = 0, tn = 0, eps = (long double)DBL_EPSILON;
  int j, a, b, d = o->dim;
  for (j = 0; j < o->n; j++) {
    const ond_nb *e = &o->nb[j];
    long double dph = 0, dv, rr = e->r, wr = e->w1 / rr, xh[3], ph = ond_phase(o, e, theta), sph,
                cph;
    for (a = 0; a < d; a++) {
      dph += fabsl(theta[a] * e->x[a]);
      xh[a] = e->x[a] * o->dx / rr;
    }
    dv = 2 * 4 * eps * dph + 16 * eps;
    ond_sincosl(ph, &sph, &cph);
    for (a = 0; a < d; a++) {
      t[a] += sph * e->w1 * xh[a];
      st += dv * fabsl(e->w1 * xh[a]);
      for (b = 0; b < d; b++) {
        long double H = e->w2 * xh[a] * xh[b] + wr * ((a == b ? 1.0L : 0.0L) - xh[a] * xh[b]);
        sT += dv * fabsl(H);
        sV += dv * fabsl(wr * (rr * xh[a]) * (rr * xh[b]) / (rr * rr + o->eps * o->h * o->h));
      }
    }
  }
  for (a = 0; a < d; a++)
    tn += t[a] * t[a];
  tn = sqrtl(tn);
  *fS = (double)(4 * (fabsl(o->m * o->F0) * sT + fabsl(o->m * o->q) * (2 * tn + st) * st * o->m));
  *fR = (double)(4 * fabsl(o->m * o->nu / (o->rho * o->rho)) * sV);
}

/* 1. S and R against the oracle. */
static void test_rs_oracle(void)
{
  static const double strains[2] = {-0.043, 0.029};
  unsigned long long seed = 1013904223ULL;
  int il, ik, f, d, is, rep;
  test_begin("S and R = oracle to 1e-12 of their norms: every lattice, kernel, form, estimator, random k");
  for (il = 0; il < NLAT; il++)
    for (ik = 0; ik < NKERN; ik++)
      for (f = 0; f < 4; f++)
        for (d = 1; d < 3; d++)
          for (is = 0; is < 2; is++) {
            double hod = 0.9 + 1.3 * tc_random(&seed);
            sphstab_params p = tc_params(lat_dim[il], lats[il], sphstab_kernel_get((size_t)ik), hod,
                                         strains[is], 0.37, forms[f], (sphstab_density)d);
            sphstab_scene *sc = scene(&p);
            ond_scene o;
            char ctx[160];
            if (sc == NULL)
              continue;
            if (!ond_init(&o, &p, OND_NLAT)) {
              sphstab_scene_free(sc);
              continue;
            }
            snprintf(ctx, sizeof ctx, "%s %s %s %s h/dx %.4f strain %g", o.L->name, o.k->name,
                     form_names[f], d == 1 ? "summation" : "continuity", hod, strains[is]);
            check_int((int)sphstab_scene_dim(sc), lat_dim[il], "dim %s", ctx);
            check_int((int)sphstab_scene_order(sc), 2 * lat_dim[il] + (d == 2), "order %s", ctx);
            check_int((int)sphstab_scene_lattice(sc), (int)lats[il], "lattice %s", ctx);
            check_int((int)sphstab_scene_shells(sc), o.n, "neighbours %s", ctx);
            check_rel(sphstab_scene_density(sc), (double)o.rho, 1e-13, "rho %s", ctx);
            check_rel(sphstab_scene_sound_speed(sc), (double)o.c, 1e-13, "c %s", ctx);
            check_abs(sphstab_scene_stress(sc), (double)o.sigma, 1e-13 * (double)o.K, "T %s", ctx);
            for (rep = 0; rep < 4; rep++) {
              double th[3], r[9], s[9];
              long double thl[3], R[9], S[9];
              int a;
              for (a = 0; a < lat_dim[il]; a++) {
                th[a] = 8.0 * tc_random(&seed) - 4.0;
                thl[a] = (long double)th[a];
              }
              {
                int st = sphstab_rs_k(sc, th, r, s);
                check_int(st, SPHSTAB_OK, "rs_k %s", ctx);
                if (st != SPHSTAB_OK)
                  continue;
              }
              ond_rs(&o, thl, R, S, NULL);
              {
                double fS, fR;
                phase_floors(&o, thl, &fS, &fR);
                check_mat(lat_dim[il], s, S, 1e-12, fS, "S", ctx);
                check_mat(lat_dim[il], r, R, 1e-12, fR, "R", ctx);
              }
            }
            ond_free(&o);
            sphstab_scene_free(sc);
          }
  test_end();

  test_begin("S and R = oracle with neighbours exactly on the support edge (h = dx = 1: quadratic, Gaussian)");
  for (il = 0; il < NLAT; il++)
    for (ik = 6; ik < 8; ik++) {
      sphstab_params p = tc_params(lat_dim[il], lats[il], sphstab_kernel_get((size_t)ik), 1.0,
                                   -0.043, 0.37, SPHSTAB_FORM_SYMMETRIC,
                                   SPHSTAB_DENSITY_SUMMATION);
      sphstab_scene *sc;
      ond_scene o;
      p.dx = p.h = 1.0; /* kappa h/dx = 2 or 3 exactly: edge neighbours at integer distances */
      if (!ond_init(&o, &p, OND_NLAT))
        continue;
      ond_set_material(&o, o.rho * (1 + 0.043L), o.K); /* strain -0.043 again */
      p.rho0 = (double)o.rho0;
      o.rho0 = (long double)p.rho0;
      ond_set_material(&o, o.rho0, o.K);
      sc = scene(&p);
      check_true(o.on_edge > 0, "%s %s: the oracle has %d edge neighbours", o.L->name, o.k->name,
                 o.on_edge);
      if (sc) {
        int k6;
        check_int((int)sphstab_scene_shells(sc), o.n, "%s %s neighbours (edge included)",
                  o.L->name, o.k->name);
        check_rel(sphstab_scene_density(sc), (double)o.rho, 1e-13, "%s %s rho (edge halved)",
                  o.L->name, o.k->name);
        for (k6 = 0; k6 < 6; k6++) {
          double th[3] = {0.3 + k6, -1.1 + 0.7 * k6, 2.9 - k6}, r[9], s[9];
          long double thl[3] = {(long double)th[0], (long double)th[1], (long double)th[2]};
          long double R[9], S[9];
          if (sphstab_rs_k(sc, th, r, s) != SPHSTAB_OK) {
            check_true(0, "rs_k");
            continue;
          }
          ond_rs(&o, thl, R, S, NULL);
          check_mat(o.dim, s, S, 1e-12, 0, "S (edge)", o.L->name);
          check_mat(o.dim, r, R, 1e-12, 0, "R (edge)", o.L->name);
        }
        sphstab_scene_free(sc);
      }
      ond_free(&o);
    }
  test_end();

  test_begin("2D/3D: NEIGHBOUR density is ENOTSUP; the scalar-theta forms are ENOTSUP");
  for (il = 0; il < NLAT; il++) {
    sphstab_params p = tc_params(lat_dim[il], lats[il], NULL, 1.3, -0.01, 0.0,
                                 SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_NEIGHBOUR);
    int st;
    sphstab_scene *sc = sphstab_scene_alloc(&p, &st);
    double r, s, a[9], re[3], im[3], g;
    size_t n;
    check_int(st, SPHSTAB_ENOTSUP, "neighbour density on %d", (int)lats[il]);
    check_true(sc == NULL, "no scene");
    sphstab_scene_free(sc);
    p.density = SPHSTAB_DENSITY_SUMMATION;
    sc = scene(&p);
    if (sc == NULL)
      continue;
    check_int(sphstab_rs(sc, 1.0, &r, &s), SPHSTAB_ENOTSUP, "sphstab_rs");
    check_int(sphstab_amplification(sc, 1.0, a, &n), SPHSTAB_ENOTSUP, "sphstab_amplification");
    check_int(sphstab_eigenvalues(sc, 1.0, re, im, &n), SPHSTAB_ENOTSUP, "sphstab_eigenvalues");
    check_int(sphstab_growth_rate(sc, 1.0, &g), SPHSTAB_ENOTSUP, "sphstab_growth_rate");
    check_int(sphstab_max_growth(sc, &r, &g), SPHSTAB_ENOTSUP, "sphstab_max_growth");
    sphstab_scene_free(sc);
  }
  test_end();
}

/* 2. Structure of the library's S and R. */
static void test_rs_structure(void)
{
  unsigned long long seed = 88172645463325252ULL;
  int il, ik, f;
  test_begin("library S, R: symmetric, even, periodic over the reciprocal lattice, point-group invariant (1e-12)");
  for (il = 0; il < NLAT; il++)
    for (ik = 0; ik < NKERN; ik += 3)
      for (f = 0; f < 4; f++) {
        int dim = lat_dim[il], rep;
        sphstab_params p = tc_params(dim, lats[il], sphstab_kernel_get((size_t)ik),
                                     1.05 + tc_random(&seed), -0.021, 0.41, forms[f],
                                     SPHSTAB_DENSITY_SUMMATION);
        sphstab_scene *sc = scene(&p);
        ond_scene o;
        long double b[3][3], g[OND_MAXG][3][3];
        int nb, ng;
        if (sc == NULL)
          continue;
        if (!ond_init(&o, &p, OND_NLAT)) {
          sphstab_scene_free(sc);
          continue;
        }
        nb = ond_reciprocal(o.L, b);
        ng = ond_point_group(o.L, g);
        for (rep = 0; rep < 2; rep++) {
          double th[3], t2[3], r[9], s[9], r2[9], s2[9], ns, nr;
          int a, c, e, ig;
          for (a = 0; a < dim; a++)
            th[a] = 6.4 * tc_random(&seed) - 3.2;
          if (sphstab_rs_k(sc, th, r, s) != SPHSTAB_OK) {
            check_true(0, "rs_k %s", o.L->name);
            continue;
          }
          ns = fro_d(dim, s) + 1e-300;
          nr = fro_d(dim, r) + 1e-300;
          for (a = 0; a < dim; a++)
            for (c = 0; c < dim; c++) {
              check_abs(s[a * dim + c] - s[c * dim + a], 0, 1e-12 * ns, "S symmetric %s", o.L->name);
              check_abs(r[a * dim + c] - r[c * dim + a], 0, 1e-12 * nr, "R symmetric %s", o.L->name);
            }
          for (a = 0; a < dim; a++)
            t2[a] = -th[a];
          sphstab_rs_k(sc, t2, r2, s2);
          for (a = 0; a < dim * dim; a++) {
            check_abs(s2[a], s[a], 1e-12 * ns, "S even %s", o.L->name);
            check_abs(r2[a], r[a], 1e-12 * nr, "R even %s", o.L->name);
          }
          for (e = 0; e < nb; e++) {
            long double tl[3] = {0, 0, 0};
            double fS, fR, fS0, fR0;
            for (a = 0; a < dim; a++) {
              t2[a] = th[a] + (double)b[e][a] * (rep ? -2.0 : 1.0);
              tl[a] = (long double)t2[a];
            }
            /* Both evaluations carry the phase rounding of their own k. */
            phase_floors(&o, tl, &fS, &fR);
            for (a = 0; a < dim; a++)
              tl[a] = (long double)th[a];
            phase_floors(&o, tl, &fS0, &fR0);
            sphstab_rs_k(sc, t2, r2, s2);
            for (a = 0; a < dim * dim; a++) {
              check_abs(s2[a], s[a], 1e-12 * ns + fS + fS0, "S periodic %s b%d", o.L->name, e);
              check_abs(r2[a], r[a], 1e-12 * nr + fR + fR0, "R periodic %s b%d", o.L->name, e);
            }
          }
          for (ig = 0; ig < ng; ig++) {
            double gs[9], gr[9];
            int l, m;
            for (a = 0; a < dim; a++) {
              t2[a] = 0;
              for (c = 0; c < dim; c++)
                t2[a] += (double)g[ig][a][c] * th[c];
            }
            sphstab_rs_k(sc, t2, r2, s2);
            for (a = 0; a < dim; a++)
              for (c = 0; c < dim; c++) {
                gs[a * dim + c] = gr[a * dim + c] = 0;
                for (l = 0; l < dim; l++)
                  for (m = 0; m < dim; m++) {
                    gs[a * dim + c] += (double)g[ig][a][l] * s[l * dim + m] * (double)g[ig][c][m];
                    gr[a * dim + c] += (double)g[ig][a][l] * r[l * dim + m] * (double)g[ig][c][m];
                  }
              }
            for (a = 0; a < dim * dim; a++) {
              check_abs(s2[a], gs[a], 1e-12 * ns, "S(gk) = g S g^T %s g%d", o.L->name, ig);
              check_abs(r2[a], gr[a], 1e-12 * nr, "R(gk) = g R g^T %s g%d", o.L->name, ig);
            }
          }
        }
        ond_free(&o);
        sphstab_scene_free(sc);
      }
  test_end();
}

/* 3. Continuum limit: the library's longitudinal omega^2/(c^2 k^2) at
 * |k| dx = 1e-3 equals the oracle's to 1e-8 (S is O(k^2) there: a library
 * that forms 1 - cos directly loses (k dx)^-2 eps = 2e-10 of it; 1e-8 is
 * that with margin) and is 1 (sym, asym, diff) or 1 - sigma/(rho c^2)
 * (paper) to 2e-4 for the quintic at h/dx 2 (test_oracle_nd.c measured the
 * lattice's summation error at <= 1.2e-4 there). */
static void test_continuum(void)
{
  int il, f;
  test_begin("continuum limit: longitudinal omega^2 -> c^2 k^2 (quintic h/dx 2; paper: 1 - sigma/(rho c^2))");
  for (il = 0; il < NLAT; il++)
    for (f = 0; f < 4; f++) {
      int dim = lat_dim[il], a;
      sphstab_params p = tc_params(dim, lats[il], sphstab_kernel_find("quintic"), 2.0, -0.05, 0.0,
                                   forms[f], SPHSTAB_DENSITY_SUMMATION);
      sphstab_scene *sc = scene(&p);
      ond_scene o;
      double th[3] = {0.6123e-3, 0.5234e-3, 0.3456e-3}, r[9], s[9], ev[3], k2 = 0, c, ratio;
      long double thl[3] = {0.6123e-3L, 0.5234e-3L, 0.3456e-3L}, R[9], S[9], evl[3], Q[9];
      long double want;
      if (sc == NULL)
        continue;
      if (!ond_init(&o, &p, OND_NLAT) || sphstab_rs_k(sc, th, r, s) != SPHSTAB_OK) {
        check_true(0, "rs_k");
        sphstab_scene_free(sc);
        continue;
      }
      {
        long double sl[9], Ql[9];
        for (a = 0; a < dim * dim; a++)
          sl[a] = (long double)s[a];
        ond_symeig(dim, sl, evl, Ql);
        for (a = 0; a < dim; a++)
          ev[a] = (double)evl[a];
      }
      c = sphstab_scene_sound_speed(sc);
      for (a = 0; a < dim; a++)
        k2 += th[a] * th[a] / (p.dx * p.dx);
      ratio = -ev[0] / (c * c * k2);
      ond_rs(&o, thl, R, S, NULL);
      ond_symeig(dim, S, evl, Q);
      check_rel(ratio, (double)(-evl[0] / (o.c * o.c * (long double)k2)), 1e-8,
                "%s %s: library = oracle", o.L->name, form_names[f]);
      want = forms[f] == SPHSTAB_FORM_PAPER ? 1 - o.sigma / (o.rho * o.c * o.c) : 1;
      check_abs(ratio, (double)want, 2e-4, "%s %s: continuum", o.L->name, form_names[f]);
      ond_free(&o);
      sphstab_scene_free(sc);
    }
  test_end();
}

/* Eigenvalues of an n x n row-major double matrix by LAPACKE dgeev. */
static int lapack_eig(int n, const double *a, double *re, double *im)
{
  double w[49];
  /* cppcheck-suppress uninitvar ; the caller fills n x n entries in a loop */
  memcpy(w, a, (size_t)(n * n) * sizeof(double));
  return (int)LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', n, w, n, re, im, NULL, 1, NULL, 1);
}

/* Match two eigenvalue sets greedily (nearest unused) and return the
 * largest distance, skipping the reference eigenvalues closer than sep to
 * another one (a near-double root, where dgeev's error grows to
 * sqrt(eps)); *nskip counts them. */
static double eig_match(int n, const double *re1, const double *im1, const double *re2,
                        const double *im2, double sep, int *nskip)
{
  int used[8] = {0}, i, j;
  double worst = 0;
  for (i = 0; i < n; i++) {
    double best = HUGE_VAL, dmin = HUGE_VAL;
    int bj = -1;
    for (j = 0; j < n; j++)
      if (j != i) {
        double dd = hypot(re1[i] - re1[j], im1[i] - im1[j]);
        if (dd < dmin)
          dmin = dd;
      }
    for (j = 0; j < n; j++)
      if (!used[j]) {
        double dd = hypot(re1[i] - re2[j], im1[i] - im2[j]);
        if (dd < best) {
          best = dd;
          bj = j;
        }
      }
    if (bj >= 0)
      used[bj] = 1;
    if (dmin < sep) {
      (*nskip)++;
      continue;
    }
    if (best > worst)
      worst = best;
  }
  return worst;
}

/* Directions of symmetry lines (k along them: S and R commute). */
static int symmetry_dirs(int il, double dirs[4][3])
{
  static const double sq[3][3] = {{1, 0, 0}, {0.70710678118654752, 0.70710678118654752, 0}, {0, 1, 0}};
  static const double hx[3][3] = {{1, 0, 0}, {0.5, 0.86602540378443865, 0}, {0, 1, 0}};
  static const double cu[4][3] = {{1, 0, 0},
                                  {0.70710678118654752, 0.70710678118654752, 0},
                                  {0.57735026918962576, 0.57735026918962576, 0.57735026918962576},
                                  {0, 0, 1}};
  int i, a;
  if (il == 0 || il == 1) {
    for (i = 0; i < 3; i++)
      for (a = 0; a < 3; a++)
        dirs[i][a] = il == 0 ? sq[i][a] : hx[i][a];
    return 3;
  }
  for (i = 0; i < 4; i++)
    for (a = 0; a < 3; a++)
      dirs[i][a] = cu[i][a];
  return 4;
}

/* The eigenvalues' order of analysis.h: decreasing modulus, then real
 * part, then imaginary part (ties to 1e-14 of the modulus). */
static int sorted(size_t n, const double *re, const double *im)
{
  size_t i;
  for (i = 0; i + 1 < n; i++) {
    double m0 = hypot(re[i], im[i]), m1 = hypot(re[i + 1], im[i + 1]);
    if (m1 > m0 * (1 + 1e-14))
      return 0;
    if (fabs(m1 - m0) <= 1e-14 * m0 && re[i + 1] > re[i] + 1e-14 * m0)
      return 0;
  }
  return 1;
}

/* 4 and 5. Eigenvalues. */
static void test_eigenvalues(void)
{
  unsigned long long seed = 362436069ULL;
  int il, ik, f, worst_skip = 0;
  double worst_l = 0, worst_o = 0, worst_c = 0;
  test_begin("commuting-path eigenvalues = LAPACKE dgeev on sphstab_amplification_k and = oracle, 1e-12");
  for (il = 0; il < NLAT; il++)
    for (ik = 0; ik < NKERN; ik++)
      for (f = 0; f < 4; f++) {
        int dim = lat_dim[il], rep, nd, alpha;
        double dirs[4][3];
        nd = symmetry_dirs(il, dirs);
        for (alpha = 0; alpha < 2; alpha++) {
          sphstab_params p = tc_params(dim, lats[il], sphstab_kernel_get((size_t)ik),
                                       1.1 + 0.8 * tc_random(&seed), alpha ? 0.033 : -0.033,
                                       alpha ? 0.6 : 0.0, forms[f], SPHSTAB_DENSITY_SUMMATION);
          sphstab_scene *sc = scene(&p);
          ond_scene o;
          if (sc == NULL)
            continue;
          if (!ond_init(&o, &p, OND_NLAT)) {
            sphstab_scene_free(sc);
            continue;
          }
          for (rep = 0; rep < 4; rep++) {
            double th[3] = {0, 0, 0}, a[49], re[7], im[7], lre[7], lim[7], ore[7], oim[7];
            long double thl[3], lre_l[7], lim_l[7];
            size_t n, ne;
            int c, ns = 0, on;
            if (alpha == 0) { /* R = 0: any k commutes */
              for (c = 0; c < dim; c++)
                th[c] = 6.0 * tc_random(&seed) - 3.0;
            } else { /* a symmetry line */
              double kk = 0.2 + 2.8 * tc_random(&seed);
              for (c = 0; c < dim; c++)
                th[c] = kk * dirs[rep % nd][c];
            }
            for (c = 0; c < 3; c++)
              thl[c] = (long double)th[c];
            if (sphstab_amplification_k(sc, th, a, &n) != SPHSTAB_OK ||
                sphstab_eigenvalues_k(sc, th, re, im, &ne) != SPHSTAB_OK) {
              check_true(0, "amplification_k / eigenvalues_k %s", o.L->name);
              continue;
            }
            check_int((int)ne, 2 * dim, "number of eigenvalues");
            check_true(sorted(ne, re, im), "order of the eigenvalues %s", o.L->name);
            check_int(lapack_eig((int)n, a, lre, lim), 0, "dgeev");
            {
              /* 1e-12: dgeev's error is a few eps times |A| / separation;
               * near-double roots (closer than 1e-5: zero modes of diff,
               * degenerate pairs) are skipped, where it is sqrt(eps). */
              double e1 = eig_match((int)ne, re, im, lre, lim, 1e-5, &ns);
              check_abs(e1, 0, 1e-12, "%s %s %s alpha %d: library vs dgeev", o.L->name, o.k->name,
                        form_names[f], alpha);
              if (e1 > worst_l)
                worst_l = e1;
            }
            on = ond_eig_commuting(&o, thl, lre_l, lim_l, NULL);
            for (c = 0; c < on; c++) {
              ore[c] = (double)lre_l[c];
              oim[c] = (double)lim_l[c];
            }
            {
              /* The oracle's closed-form roots have no such splitting:
               * 1e-12, plus what the library's S cannot avoid (its phase
               * rounding dS, phase_floors), which moves a root of the
               * per-mode quadratic by at most dt sqrt(dS) (the square root
               * near s = 0, where the roots split as dt sqrt|s|). */
              int dummy = 0;
              double e2 = eig_match(on, ore, oim, re, im, -1, &dummy), fS, fR;
              phase_floors(&o, thl, &fS, &fR);
              check_abs(e2, 0, 1e-12 + p.dt * sqrt(fS), "%s %s %s alpha %d: library vs oracle",
                        o.L->name, o.k->name, form_names[f], alpha);
              if (e2 > worst_o)
                worst_o = e2;
            }
            if (ns > worst_skip)
              worst_skip = ns;
          }
          /* 5. The continuity spectrum: the same scene with CONTINUITY. */
          {
            sphstab_params pc = p;
            sphstab_scene *scc;
            double th[3], re[7], im[7], rc[7], ic[7], rs2[8], is2[8];
            size_t n1, n2;
            int c, ns = 0;
            pc.density = SPHSTAB_DENSITY_CONTINUITY;
            scc = scene(&pc);
            for (c = 0; c < dim; c++)
              th[c] = 5.0 * tc_random(&seed) - 2.5;
            if (scc && sphstab_eigenvalues_k(sc, th, re, im, &n1) == SPHSTAB_OK &&
                sphstab_eigenvalues_k(scc, th, rc, ic, &n2) == SPHSTAB_OK) {
              check_int((int)n2, (int)n1 + 1, "continuity order");
              for (c = 0; c < (int)n1; c++) {
                rs2[c] = re[c];
                is2[c] = im[c];
              }
              rs2[n1] = 1;
              is2[n1] = 0;
              {
                double e = eig_match((int)n2, rs2, is2, rc, ic, 1e-5, &ns);
                check_abs(e, 0, 1e-12, "%s %s %s: continuity = summation + {1}", o.L->name,
                          o.k->name, form_names[f]);
                if (e > worst_c)
                  worst_c = e;
              }
            } else {
              check_true(0, "continuity eigenvalues %s", o.L->name);
            }
            sphstab_scene_free(scc);
          }
          ond_free(&o);
          sphstab_scene_free(sc);
        }
      }
  test_end();
  printf("  (worst: library-dgeev %.3g, library-oracle %.3g, continuity %.3g; up to %d near-double roots skipped per k)\n",
         worst_l, worst_o, worst_c, worst_skip);
}

/* Spectral radius by the oracle: closed-form roots where R = 0, else
 * LAPACKE dgeev on the oracle's matrix (rounded to double). */
static long double oracle_radius(const ond_scene *o, const long double *th)
{
  long double best = 0;
  int i, n;
  if (o->alpha == 0) {
    long double re[7], im[7];
    n = ond_eig_commuting(o, th, re, im, NULL);
    for (i = 0; i < n; i++) {
      long double m = sqrtl(re[i] * re[i] + im[i] * im[i]);
      if (m > best)
        best = m;
    }
  } else {
    long double A[49];
    double a[49], re[7], im[7];
    n = ond_amplification(o, th, A);
    for (i = 0; i < n * n; i++)
      a[i] = (double)A[i];
    lapack_eig(n, a, re, im);
    for (i = 0; i < n; i++)
      if ((long double)hypot(re[i], im[i]) > best)
        best = (long double)hypot(re[i], im[i]);
  }
  return best;
}

/* theta of grid point c of an n^d grid over the reciprocal cell, offset by
 * half a step so that k = 0 is not on it. */
static void grid_theta(const ond_scene *o, int n, int c, long double *th)
{
  long double b[3][3];
  int nb = ond_reciprocal(o->L, b), a, e;
  for (a = 0; a < 3; a++)
    th[a] = 0;
  for (e = 0; e < nb; e++) {
    long double u = ((long double)(c % n) + 0.5L) / (long double)n - 0.5L;
    c /= n;
    for (a = 0; a < o->dim; a++)
      th[a] += b[e][a] * u;
  }
}

typedef struct {
  sphstab_lattice l;
  const char *kernel;
  double hod, strain, alpha;
  sphstab_form f;
} nd_case;

static const nd_case dt_cases[] = {
    {SPHSTAB_LATTICE_HEXAGONAL, "wendland-c6", 1.3, 0.05, 0.0, SPHSTAB_FORM_SYMMETRIC},
    {SPHSTAB_LATTICE_HEXAGONAL, "wendland-c6", 1.3, 0.05, 0.5, SPHSTAB_FORM_SYMMETRIC},
    {SPHSTAB_LATTICE_FCC, "cubic", 1.2, -0.05, 0.4, SPHSTAB_FORM_DIFFERENCE},
    {SPHSTAB_LATTICE_SQUARE, "cubic", 1.3, 0.0, 0.0, SPHSTAB_FORM_ASYMMETRIC},
    {SPHSTAB_LATTICE_BCC, "quintic", 1.1, 0.0, 0.3, SPHSTAB_FORM_PAPER},
    {SPHSTAB_LATTICE_CUBIC, "quartic", 1.6, 0.05, 0.0, SPHSTAB_FORM_SYMMETRIC},
};

static const nd_case growth_cases[] = {
      {SPHSTAB_LATTICE_SQUARE, "cubic", 1.3, -0.05, 0.0, SPHSTAB_FORM_SYMMETRIC},
      {SPHSTAB_LATTICE_HEXAGONAL, "quartic", 1.7, -0.05, 0.4, SPHSTAB_FORM_PAPER},
      {SPHSTAB_LATTICE_CUBIC, "cubic", 1.3, 0.05, 0.3, SPHSTAB_FORM_SYMMETRIC},
      {SPHSTAB_LATTICE_BCC, "cubic", 1.2, -0.02, 0.0, SPHSTAB_FORM_ASYMMETRIC},
      {SPHSTAB_LATTICE_FCC, "cubic", 1.6, 0.05, 0.0, SPHSTAB_FORM_SYMMETRIC},
      {SPHSTAB_LATTICE_FCC, "gaussian", 1.5, -0.05, 0.5, SPHSTAB_FORM_SYMMETRIC},
};

/* The largest oracle |lambda| over the dense zone grid of growth case i
 * (o planned for it), computed once: test_oracle_scenes and
 * test_max_growth both need it. */
static long double growth_scan(size_t i, const ond_scene *o)
{
  static long double rmax[sizeof growth_cases / sizeof growth_cases[0]];
  int n = o->dim == 2 ? 48 : 14, tot = o->dim == 2 ? n * n : n * n * n, c;
  if (rmax[i] > 0)
    return rmax[i];
  for (c = 0; c < tot; c++) {
    long double t[3], rr;
    grid_theta(o, n, c, t);
    rr = oracle_radius(o, t);
    if (rr > rmax[i])
      rmax[i] = rr;
  }
  return rmax[i];
}

/* 6. dt_max: stable scenes (hexagonal Wendland C6 in compression, THEORY-ND
 * section 8 item 5; the difference form in tension with viscosity; zero
 * strain, square, cubic kernel). */
static void test_dt_max(void)
{
  size_t i;
  static const double above[3] = {1e-3, 1e-5, 1e-8};
  size_t j;
  test_begin("max |lambda| <= 1 at 0.999 dt_max; max_growth_k finds growth at dt_max (1 + 1e-3, "
             "1e-5, 1e-8), the oracle |lambda| > 1 there; every lattice");
  for (i = 0; i < sizeof dt_cases / sizeof dt_cases[0]; i++) {
    int dim = dt_cases[i].l == SPHSTAB_LATTICE_SQUARE || dt_cases[i].l == SPHSTAB_LATTICE_HEXAGONAL ? 2 : 3;
    sphstab_params p = tc_params(dim, dt_cases[i].l, sphstab_kernel_find(dt_cases[i].kernel),
                                 dt_cases[i].hod, dt_cases[i].strain, dt_cases[i].alpha, dt_cases[i].f,
                                 SPHSTAB_DENSITY_SUMMATION);
    sphstab_scene *sc = scene(&p);
    ond_scene o;
    sphstab_verdict v;
    double dtm, th[3], rate;
    int n = dim == 2 ? 48 : 14, tot = dim == 2 ? n * n : n * n * n, c;
    long double worst = 0, thl[3], smax = 0;
    if (sc == NULL)
      continue;
    if (!ond_init(&o, &p, OND_NLAT)) {
      sphstab_scene_free(sc);
      continue;
    }
    if (dt_cases[i].strain == 0) {
      /* Zero stress exactly on both sides: rho0 = rho of the library's own
       * density (a rho0 one ulp away is a real stress of K eps, which the
       * library rightly finds unstable at (pi, pi) in compression), and of
       * the oracle's. */
      p.rho0 = sphstab_scene_density(sc);
      check_int(sphstab_scene_set_material(sc, p.rho0, p.bulk_modulus), SPHSTAB_OK, "zero stress");
      check_true(sphstab_scene_stress(sc) == 0.0, "library T = 0 exactly");
      ond_set_material(&o, o.rho, o.K);
    }
    {
      int st = sphstab_stability(sc, &v, &dtm);
      check_int(st, SPHSTAB_OK, "stability %zu", i);
      if (st != SPHSTAB_OK) {
        ond_free(&o);
        sphstab_scene_free(sc);
        continue;
      }
    }
    /* STABLE; MARGINAL allowed where the oracle has zero modes (max eig S
     * = 0: diff form and zero strain) */
    if (dt_cases[i].f == SPHSTAB_FORM_DIFFERENCE || dt_cases[i].strain == 0)
      check_true(v == SPHSTAB_STABLE || v == SPHSTAB_MARGINAL, "case %zu stable or marginal", i);
    else
      check_int((int)v, SPHSTAB_STABLE, "case %zu stable", i);
    check_true(dtm > 0, "dt_max %g > 0", dtm);
    /* 0.999 dt_max: every grid mode |lambda| <= 1 + 1e-12 (dgeev rounding,
     * a few eps of |A| ~ 1, for the viscous cases; exact roots otherwise). */
    o.dt = 0.999L * (long double)dtm;
    for (c = 0; c < tot; c++) {
      long double t[3], rr, R[9], S[9];
      grid_theta(&o, n, c, t);
      rr = oracle_radius(&o, t);
      if (rr > worst)
        worst = rr;
      ond_rs(&o, t, R, S, NULL);
      if (fro_ld(dim, S) > smax)
        smax = fro_ld(dim, S);
    }
    /* A zero mode (the transverse modes at zero stress, the difference
     * form) has the double root 1; the oracle's own long-double rounding of
     * its eigenvalue 0, 64 LDBL_EPSILON |S|, splits it by dt sqrt of that. */
    check_true(worst <= 1 + 1e-12L + o.dt * sqrtl(64 * LDBL_EPSILON * smax),
               "case %zu: max |lambda| at 0.999 dt_max = 1 + %Lg", i, worst - 1);
    /* Just above dt_max: the library's fastest mode grows, and the oracle
     * confirms it at that mode.  1e-5 and 1e-8 above, the unstable band is
     * narrow (its width goes like sqrt(dt - dt_max) for the inviscid
     * scenes: rates about 4e-3 and 1.2e-4 c/dx) and far narrower than the
     * search grid; the search must still find it (sphstab_max_growth's
     * narrow-band refinement, test_regress's 1D cases).  The oracle's
     * |lambda| - 1 there is at least dt times those rates, above its
     * rounding (1e-18 closed form, 1e-15 dgeev) by orders of magnitude. */
    for (j = 0; j < 3; j++) {
      p.dt = dtm * (1 + above[j]);
      if (sphstab_scene_set_params(sc, &p) == SPHSTAB_OK &&
          sphstab_max_growth_k(sc, th, &rate) == SPHSTAB_OK) {
        int a;
        long double rr;
        check_true(rate > 0, "case %zu: growth at dt_max (1 + %g) (%g)", i, above[j], rate);
        for (a = 0; a < 3; a++)
          thl[a] = a < dim ? (long double)th[a] : 0;
        o.dt = (long double)p.dt;
        rr = oracle_radius(&o, thl);
        check_true(rr > 1, "case %zu, dt_max (1 + %g): the oracle has |lambda| = 1 + %Lg > 1 there",
                   i, above[j], rr - 1);
        if (j == 2)
          printf("  case %zu (%s %s): dt_max %.10g dx/c; rate at dt_max (1 + 1e-8) %.3g c/dx\n", i,
                 o.L->name, o.k->name, dtm * (double)(o.c / o.dx), rate / (double)(o.c / o.dx));
      } else {
        check_true(0, "max_growth_k at dt_max (1 + %g)", above[j]);
      }
    }
    ond_free(&o);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* The oracle alone (runs before the library's 2D/3D analysis exists): the
 * scenes of the dt_max test are stable (every eig S <= 0 on a dense grid,
 * criterion <= 0), those of the max-growth test unstable, and the oracle's
 * dt_max of the inviscid stable ones, min over the grid of 2/sqrt(-s_i),
 * for the report.  A check of the tests' own scenes, which change only
 * with this file: --full (make check-deep) runs it. */
static void test_oracle_scenes(void)
{
  size_t i;
  test_begin("oracle: the dt_max scenes are stable, the max-growth scenes unstable (dense zone grids)");
  for (i = 0; i < sizeof dt_cases / sizeof dt_cases[0] + sizeof growth_cases / sizeof growth_cases[0]; i++) {
    size_t ndt = sizeof dt_cases / sizeof dt_cases[0];
    const nd_case *cs = i < ndt ? &dt_cases[i] : &growth_cases[i - ndt];
    int dim = cs->l == SPHSTAB_LATTICE_SQUARE || cs->l == SPHSTAB_LATTICE_HEXAGONAL ? 2 : 3;
    sphstab_params p = tc_params(dim, cs->l, sphstab_kernel_find(cs->kernel), cs->hod, cs->strain,
                                 cs->alpha, cs->f, SPHSTAB_DENSITY_SUMMATION);
    ond_scene o;
    int n = dim == 2 ? 48 : 14, tot = dim == 2 ? n * n : n * n * n, c;
    long double smax = -HUGE_VALL, dtmin = HUGE_VALL, scale, rmax = 0;
    if (!ond_init(&o, &p, OND_NLAT))
      continue;
    scale = o.c * o.c / (o.dx * o.dx);
    for (c = 0; c < tot; c++) {
      long double t[3], R[9], S[9], sv[3], rv[3], Q[9], lim;
      grid_theta(&o, n, c, t);
      ond_rs(&o, t, R, S, NULL);
      ond_symeig(dim, S, sv, Q);
      if (sv[dim - 1] > smax)
        smax = sv[dim - 1];
      if (o.alpha == 0) {
        ond_joint_modes(dim, S, R, sv, rv, Q); /* R = 0: the modes of S */
        lim = ond_dt_limit_commuting(dim, sv, rv, 1e-12L * scale);
        if (lim < dtmin)
          dtmin = lim;
      }
    }
    if (i >= ndt)
      rmax = growth_scan(i - ndt, &o);
    if (i < ndt) {
      /* stable: max eig S <= 1e-14 c^2/dx^2 (zero modes of diff and of zero
       * strain are 0 to long-double round-off) */
      check_true(smax <= 1e-14L * scale, "dt case %zu (%s %s): max eig S = %Lg c^2/dx^2", i,
                 o.L->name, o.k->name, smax / scale);
      check_true(ond_criterion(&o, NULL) <= 1e-14L * scale, "dt case %zu: criterion <= 0", i);
      if (o.alpha == 0)
        printf("  dt case %zu (%s %s h/dx %g strain %g %s): oracle grid dt_max %.12Lg dx/c\n", i,
               o.L->name, o.k->name, cs->hod, cs->strain, form_names[cs->f], dtmin * o.c / o.dx);
    } else {
      check_true(smax > 1e-6L * scale, "growth case %zu (%s %s): max eig S = %Lg c^2/dx^2 > 0",
                 i - ndt, o.L->name, o.k->name, smax / scale);
      check_true(rmax > 1, "growth case %zu: max |lambda| = %Lg > 1", i - ndt, rmax);
    }
    ond_free(&o);
  }
  test_end();
}

/* 7. Max growth against a dense zone scan of the oracle. */
static void test_max_growth(void)
{
  size_t i;
  test_begin("sphstab_max_growth_k >= the best of a dense oracle zone scan, and = the oracle at its mode");
  for (i = 0; i < sizeof growth_cases / sizeof growth_cases[0]; i++) {
    int dim = growth_cases[i].l == SPHSTAB_LATTICE_SQUARE || growth_cases[i].l == SPHSTAB_LATTICE_HEXAGONAL ? 2 : 3;
    sphstab_params p = tc_params(dim, growth_cases[i].l, sphstab_kernel_find(growth_cases[i].kernel),
                                 growth_cases[i].hod, growth_cases[i].strain, growth_cases[i].alpha, growth_cases[i].f,
                                 SPHSTAB_DENSITY_SUMMATION);
    sphstab_scene *sc = scene(&p);
    ond_scene o;
    double th[3], rate;
    int a;
    long double best, thl[3], at;
    if (sc == NULL)
      continue;
    if (!ond_init(&o, &p, OND_NLAT)) {
      sphstab_scene_free(sc);
      continue;
    }
    best = logl(growth_scan(i, &o)) / o.dt;
    if (sphstab_max_growth_k(sc, th, &rate) != SPHSTAB_OK) {
      check_true(0, "max_growth_k case %zu", i);
    } else {
      /* The search must not lose to the scan: rate >= best - 1e-9 of the
       * rate scale c/dx (the scan's points are exact to 1e-13). */
      double scale = (double)(o.c / o.dx);
      check_true(rate >= (double)best - 1e-9 * scale, "case %zu: rate %.12g >= scan %.12Lg", i,
                 rate, best);
      for (a = 0; a < 3; a++)
        thl[a] = a < dim ? (long double)th[a] : 0;
      at = logl(oracle_radius(&o, thl)) / o.dt;
      check_abs(rate, (double)at, 1e-10 * scale, "case %zu: rate = oracle at theta", i);
      printf("  case %zu (%s %s): max growth %.10g c/dx, scan %.10Lg\n", i, o.L->name, o.k->name,
             rate / scale, best / (long double)scale);
    }
    ond_free(&o);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* 8. The criterion; where it is positive, the verdict is unstable.  The
 * verdict is a zone search (0.08 s a scene), so make test asks it of an
 * eighth of the scenes, (il + ik + f + is) % 8 == 0: still every lattice,
 * kernel and form, and every form on every lattice; --full of all. */
static void test_criterion(int tier)
{
  int il, ik, f, is, verdicts[NLAT] = {0};
  test_begin("sphstab_criterion = oracle (max eig (c_T sigma/4) T(K) over the zone-boundary K), 1e-12");
  for (il = 0; il < NLAT; il++)
    for (ik = 0; ik < NKERN; ik++)
      for (f = 0; f < 4; f++)
        for (is = 0; is < 2; is++) {
          sphstab_params p = tc_params(lat_dim[il], lats[il], sphstab_kernel_get((size_t)ik),
                                       1.05 + 0.37 * ik / 7.0 + 0.1 * f, is ? 0.04 : -0.04, 0.0,
                                       forms[f], SPHSTAB_DENSITY_SUMMATION);
          sphstab_scene *sc = scene(&p);
          ond_scene o;
          double crit;
          long double want, scale = 0;
          int j;
          sphstab_verdict v;
          if (sc == NULL)
            continue;
          if (!ond_init(&o, &p, OND_NLAT)) {
            sphstab_scene_free(sc);
            continue;
          }
          want = ond_criterion(&o, NULL);
          for (j = 0; j < o.n; j++)
            scale += fabsl(o.nb[j].w2) + fabsl(o.nb[j].w1) / o.nb[j].r;
          scale *= fabsl(o.cT * o.sigma) / 2;
          if (sphstab_criterion(sc, &crit) != SPHSTAB_OK) {
            check_true(0, "criterion");
          } else {
            check_abs(crit, (double)want, 1e-12 * (double)scale + 1e-300, "%s %s %s strain %s",
                      o.L->name, o.k->name, form_names[f], is ? "+" : "-");
            /* positive criterion: unstable for every dt and viscosity */
            if (want > 1e-9L * scale && (tier == CHECK_FULL || (il + ik + f + is) % 8 == 0) &&
                sphstab_stability(sc, &v, NULL) == SPHSTAB_OK) {
              check_int((int)v, SPHSTAB_UNSTABLE, "%s criterion > 0 -> unstable", o.L->name);
              verdicts[il]++;
            }
          }
          ond_free(&o);
          sphstab_scene_free(sc);
        }
  for (il = 0; il < NLAT; il++)
    check_true(verdicts[il] > 0, "lattice %d: a positive criterion's verdict asked", il);
  test_end();
}

/* 9. THEORY-ND section 8 items 3 and 4. */
static void test_findings(void)
{
  test_begin("theory.md 17.2: cubic h/dx 1.6, eta -0.005, sym: marginal in 1D, unstable in 2D/3D, D_xx(pi, 0)");
  {
    sphstab_params p = tc_params(1, SPHSTAB_LATTICE_CHAIN, NULL, 1.6, -0.005, 0.0,
                                 SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    sphstab_scene *sc = scene(&p);
    sphstab_verdict v;
    size_t i;
    if (sc) {
      check_int(sphstab_stability(sc, &v, NULL), SPHSTAB_OK, "1D stability");
      /* Marginal, not stable: the chain's 2 dx mode has s(pi) = (4 m c_T
       * T / rho^2) sum_odd W'' and the odd shells dx and 3 dx sit at q =
       * 5/8 and 15/8, where the cubic's f'' = -3 + 9q/2 and 3 (2 - q)/2
       * are -3/16 and +3/16: the sum is 0 exactly (docs/theory.md 17.2),
       * so s(pi) is zero to round-off and every other s < 0. */
      check_int((int)v, SPHSTAB_MARGINAL, "1D: marginal");
      sphstab_scene_free(sc);
    }
    for (i = 0; i < NLAT; i++) {
      ond_scene o;
      p = tc_params(lat_dim[i], lats[i], NULL, 1.6, -0.005, 0.0, SPHSTAB_FORM_SYMMETRIC,
                    SPHSTAB_DENSITY_SUMMATION);
      sc = scene(&p);
      if (sc == NULL)
        continue;
      check_int(sphstab_stability(sc, &v, NULL), SPHSTAB_OK, "stability");
      check_int((int)v, SPHSTAB_UNSTABLE, "%d: unstable", (int)lats[i]);
      if (lats[i] == SPHSTAB_LATTICE_SQUARE && ond_init(&o, &p, OND_NLAT)) {
        double th[2] = {3.14159265358979323846, 0}, r[4], s[4], c = sphstab_scene_sound_speed(sc);
        long double thl[3] = {OND_PI, 0, 0}, R[9], S[9];
        ond_rs(&o, thl, R, S, NULL);
        if (sphstab_rs_k(sc, th, r, s) == SPHSTAB_OK) {
          /* D_xx = -S_xx = -2.37743491464339e-4 c^2/dx^2 (the oracle's,
           * THEORY-ND's "about -2.4e-4"); 1e-10 relative: S_xx is a
           * difference of kernel terms of order 1e-2 c^2/dx^2. */
          check_rel(-s[0] * p.dx * p.dx / (c * c), (double)(-S[0] * o.dx * o.dx / (o.c * o.c)),
                    1e-10, "D_xx at (pi, 0)");
          check_true(s[0] > 0, "S_xx(pi, 0) > 0: grows");
        } else {
          check_true(0, "rs_k");
        }
        ond_free(&o);
      }
      sphstab_scene_free(sc);
    }
    /* quartic at h/dx 2.2: stable in 1D, unstable on hex */
    p = tc_params(1, SPHSTAB_LATTICE_CHAIN, sphstab_kernel_find("quartic"), 2.2, -0.005, 0.0,
                  SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    sc = scene(&p);
    if (sc) {
      sphstab_stability(sc, &v, NULL);
      check_true(v != SPHSTAB_UNSTABLE, "quartic 2.2 1D not unstable");
      sphstab_scene_free(sc);
    }
    p = tc_params(2, SPHSTAB_LATTICE_HEXAGONAL, sphstab_kernel_find("quartic"), 2.2, -0.005, 0.0,
                  SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    sc = scene(&p);
    if (sc) {
      check_int(sphstab_stability(sc, &v, NULL), SPHSTAB_OK, "stability");
      check_int((int)v, SPHSTAB_UNSTABLE, "quartic 2.2 hex unstable");
      sphstab_scene_free(sc);
    }
  }
  test_end();

  test_begin("theory.md 17.1: long-wave transverse (m/rho) T_perp/k^2 per lattice and its sign in tension/compression");
  {
    size_t i;
    int is;
    for (i = 0; i < NLAT; i++)
      for (is = 0; is < 2; is++) {
        double strain = is ? 0.05 : -0.05;
        sphstab_params p = tc_params(lat_dim[i], lats[i], NULL, 1.3, strain, 0.0,
                                     SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
        sphstab_scene *sc = scene(&p);
        ond_scene o;
        double th[3] = {1e-3, 0, 0}, r[9], s[9];
        long double thl[3] = {1e-3L, 0, 0}, t[3], T[9], V[9], want;
        int d = lat_dim[i];
        if (sc == NULL)
          continue;
        if (!ond_init(&o, &p, OND_NLAT) || sphstab_rs_k(sc, th, r, s) != SPHSTAB_OK) {
          check_true(0, "rs_k");
          sphstab_scene_free(sc);
          continue;
        }
        ond_sums(&o, thl, t, T, V);
        want = o.m / o.rho * T[d + 1] / (thl[0] * thl[0] / (o.dx * o.dx));
        {
          /* S_yy = m F0 T_yy on the axis (t_y = 0): (m/rho) T_yy/k^2 =
           * S_yy/(rho F0 k^2); 1e-8: S_yy is O(k^2) = 1e-6 of its terms. */
          double rho = sphstab_scene_density(sc), sig = sphstab_scene_stress(sc);
          double F0 = 2 * sig / (rho * rho), k2 = th[0] * th[0] / (p.dx * p.dx);
          double got = s[d + 1] / (rho * F0 * k2);
          check_rel(got, (double)want, 1e-8, "%s (m/rho) T_perp/k^2", o.L->name);
          /* the sign: S_yy > 0 (transverse growth) iff sigma T_perp > 0 */
          check_true((s[d + 1] > 0) == (sig * (double)want > 0), "%s strain %g: transverse sign",
                     o.L->name, strain);
        }
        ond_free(&o);
        sphstab_scene_free(sc);
      }
  }
  test_end();
}

/* 10. sphstab_growth_factor_k and sphstab_growth_semidiscrete_k, every
 * lattice, two kernels, summation and continuity, tension and compression,
 * inviscid and viscous, 12 k each in random directions.  The factor
 * against (a) LAPACKE dgeev on the library's own sphstab_amplification_k
 * (the same matrix, a different eigen-solver from the library's commuting
 * roots) and (b) the oracle's spectral radius (oracle_radius: closed-form
 * long-double roots inviscid, dgeev on the oracle's matrix viscous).  The
 * semi-discrete rate against the oracle: inviscid sqrt(max(0, max eig S))
 * by its long-double Jacobi eigenvalues (the companion's roots are +-sqrt
 * of the eigenvalues of S), viscous the largest real part of dgeev on the
 * oracle's companion [[0, I], [S, -R]] (rounded to double); for continuity
 * at least 0 (the neutral density root).  Tolerances: the factor 1e-12 of
 * itself plus dt sqrt(fS) against the oracle (test_eigenvalues': the
 * library's phase rounding fS of S moves a root by at most dt sqrt(fS)
 * near a double root), 1e-12 against dgeev where the largest root is
 * 1e-5 from every other (dgeev's error eps |A| / separation), else
 * 16 sqrt(eps) (its sqrt(eps |A|) at a near-double root); the rate to
 * 1e-12 c/dx plus what fS does to a root of separation sep from the
 * others, min(sqrt(fS), fS / sep) (sep = 2 sqrt|s| inviscid, from dgeev
 * viscous), plus, viscous, 16 sqrt(eps) c/dx where the top root of the
 * companion is within 1e-5 c/dx of another (dgeev's near-double-root
 * error; elsewhere its error is inside the 1e-12 c/dx). */
static void test_growth_functions(void)
{
  static const char *kern[2] = {"cubic", "wendland-c4"};
  unsigned long long seed = 88172645463325252ULL;
  int il, ik, dens, is, ia, t;
  double wf_l = 0, wf_o = 0, ws = 0;
  long nskip = 0;
  test_begin("growth_factor_k = dgeev on amplification_k and = oracle radius; growth_semidiscrete_k "
             "= oracle (sqrt max eig S, or dgeev on its companion); every lattice, 1e-12");
  for (il = 0; il < NLAT; il++)
    for (ik = 0; ik < 2; ik++)
      for (dens = 0; dens < 2; dens++)
        for (is = 0; is < 2; is++)
          for (ia = 0; ia < 2; ia++) {
            int dim = lat_dim[il];
            sphstab_params p = tc_params(dim, lats[il], sphstab_kernel_find(kern[ik]),
                                         1.2 + 0.5 * tc_random(&seed), is ? 0.03 : -0.03,
                                         ia ? 0.5 : 0.0, SPHSTAB_FORM_SYMMETRIC,
                                         dens ? SPHSTAB_DENSITY_CONTINUITY : SPHSTAB_DENSITY_SUMMATION);
            sphstab_scene *sc = scene(&p);
            ond_scene o;
            double cdx;
            if (sc == NULL)
              continue;
            if (!ond_init(&o, &p, OND_NLAT)) {
              sphstab_scene_free(sc);
              continue;
            }
            cdx = (double)(o.c / o.dx);
            for (t = 0; t < 12; t++) {
              double th[3] = {0, 0, 0}, a[49], re[7], im[7], f, semi, fS, fR, want, sep = HUGE_VAL;
              long double thl[3] = {0, 0, 0}, rad;
              size_t n;
              int c, top = 0;
              for (c = 0; c < dim; c++) {
                th[c] = 6.0 * tc_random(&seed) - 3.0;
                thl[c] = (long double)th[c];
              }
              if (sphstab_growth_factor_k(sc, th, &f) != SPHSTAB_OK ||
                  sphstab_growth_semidiscrete_k(sc, th, &semi) != SPHSTAB_OK ||
                  sphstab_amplification_k(sc, th, a, &n) != SPHSTAB_OK || lapack_eig((int)n, a, re, im) != 0) {
                check_true(0, "%s: growth_factor_k / semidiscrete_k / amplification_k", o.L->name);
                continue;
              }
              phase_floors(&o, thl, &fS, &fR);
              /* (a) dgeev on the library's matrix. */
              for (c = 1; c < (int)n; c++)
                if (hypot(re[c], im[c]) > hypot(re[top], im[top]))
                  top = c;
              for (c = 0; c < (int)n; c++)
                if (c != top)
                  sep = fmin(sep, hypot(re[c] - re[top], im[c] - im[top]));
              want = hypot(re[top], im[top]);
              if (sep < 1e-5)
                nskip++;
              check_abs(f, want, sep >= 1e-5 ? 1e-12 * want : 16 * sqrt(DBL_EPSILON) * want,
                        "%s %s dens %d strain %s alpha %d: factor vs dgeev", o.L->name, o.k->name, dens,
                        is ? "+" : "-", ia);
              if (sep >= 1e-5)
                wf_l = fmax(wf_l, fabs(f - want) / want);
              /* (b) the oracle's radius. */
              rad = oracle_radius(&o, thl);
              check_abs(f, (double)rad, 1e-12 * (double)rad + p.dt * sqrt(fS),
                        "%s %s dens %d strain %s alpha %d: factor vs oracle", o.L->name, o.k->name, dens,
                        is ? "+" : "-", ia);
              wf_o = fmax(wf_o, fabs(f - (double)rad) / (double)rad);
              /* The semi-discrete rate. */
              {
                long double R[9], S[9], sv[3], Q[9];
                double tol = 1e-12 * cdx;
                ond_rs(&o, thl, R, S, NULL);
                if (ia == 0) {
                  ond_symeig(dim, S, sv, Q);
                  want = sv[dim - 1] > 0 ? (double)sqrtl(sv[dim - 1]) : 0.0;
                  tol += fmin(sqrt(fS), fS / (2 * sqrt(fabs((double)sv[dim - 1]))));
                } else {
                  long double C[36];
                  double cm[36], cre[6], cim[6], csep = HUGE_VAL;
                  int m = ond_companion(&o, thl, C), b;
                  for (c = 0; c < m * m; c++)
                    cm[c] = (double)C[c];
                  lapack_eig(m, cm, cre, cim);
                  top = 0;
                  for (c = 1; c < m; c++)
                    if (cre[c] > cre[top])
                      top = c;
                  for (b = 0; b < m; b++)
                    if (b != top)
                      csep = fmin(csep, hypot(cre[b] - cre[top], cim[b] - cim[top]));
                  want = cre[top];
                  tol += fmin(sqrt(fS), fS / csep);
                  tol += csep >= 1e-5 * cdx ? 0.0 : 16 * sqrt(DBL_EPSILON) * cdx;
                }
                if (dens == 1 && want < 0)
                  want = 0; /* the neutral density root */
                check_abs(semi, want, tol, "%s %s dens %d strain %s alpha %d: semi-discrete %.17g vs %.17g",
                          o.L->name, o.k->name, dens, is ? "+" : "-", ia, semi, want);
                ws = fmax(ws, fabs(semi - want) / cdx);
              }
            }
            ond_free(&o);
            sphstab_scene_free(sc);
          }
  test_end();
  printf("  (worst: factor vs dgeev %.3g (%ld near-double tops at the looser bound), vs oracle %.3g "
         "relative; semi-discrete %.3g c/dx)\n",
         wf_l, nskip, wf_o, ws);
}

/* 11. Zero stress, no viscosity: M = m^2 q t t^T has rank 1 (F0 = 0), so
 * every k has dim - 1 zero modes, each the double root lambda = 1
 * (docs/api.md: exactly, on the commuting path, which R = 0 makes every
 * k); the longitudinal mode is on the unit circle.  So: at least
 * 2 (dim - 1) roots exactly 1 + 0i (one more for continuity density, the
 * density root), the factor 1 to 4 eps (the longitudinal pair's modulus
 * is 1 to its rounding), the rate |rate| <= 4 eps / dt, and the
 * semi-discrete rate exactly +0 (every s <= 0: the zero modes' s is 0 by
 * the round-off rule, the longitudinal's roots are imaginary). */
static void test_zero_modes(void)
{
  static const char *kern[2] = {"cubic", "quintic"};
  unsigned long long seed = 521288629ULL;
  int il, ik, dens, t;
  test_begin("zero stress, inviscid: d - 1 double roots exactly 1 at every k, factor 1, rate 0, "
             "semi-discrete +0; every lattice, summation and continuity");
  for (il = 0; il < NLAT; il++)
    for (ik = 0; ik < 2; ik++)
      for (dens = 0; dens < 2; dens++) {
        int dim = lat_dim[il];
        sphstab_params p = tc_params(dim, lats[il], sphstab_kernel_find(kern[ik]), 1.3, 0.0, 0.0,
                                     SPHSTAB_FORM_SYMMETRIC,
                                     dens ? SPHSTAB_DENSITY_CONTINUITY : SPHSTAB_DENSITY_SUMMATION);
        sphstab_scene *sc = scene(&p);
        if (sc == NULL)
          continue;
        /* Zero stress exactly: rho0 = the library's own density (as in
         * test_dt_max). */
        p.rho0 = sphstab_scene_density(sc);
        check_int(sphstab_scene_set_material(sc, p.rho0, p.bulk_modulus), SPHSTAB_OK, "zero stress");
        check_true(sphstab_scene_stress(sc) == 0.0, "lattice %d: T = 0 exactly", il);
        for (t = 0; t < 8; t++) {
          double th[3] = {0, 0, 0}, re[7], im[7], f, r, semi;
          size_t n, j, ones = 0;
          int c;
          for (c = 0; c < dim; c++)
            th[c] = t == 0 ? (c == 0 ? 0.7 : 0.0) : 6.0 * tc_random(&seed) - 3.0;
          if (sphstab_eigenvalues_k(sc, th, re, im, &n) != SPHSTAB_OK ||
              sphstab_growth_factor_k(sc, th, &f) != SPHSTAB_OK ||
              sphstab_growth_rate_k(sc, th, &r) != SPHSTAB_OK ||
              sphstab_growth_semidiscrete_k(sc, th, &semi) != SPHSTAB_OK) {
            check_true(0, "lattice %d: eigenvalues / growth", il);
            continue;
          }
          for (j = 0; j < n; j++)
            ones += re[j] == 1.0 && im[j] == 0.0;
          check_true(ones >= (size_t)(2 * (dim - 1) + dens), "lattice %d %s dens %d theta (%.3f, %.3f, "
                     "%.3f): %zu roots exactly 1 (want %d)", il, kern[ik], dens, th[0], th[1], th[2],
                     ones, 2 * (dim - 1) + dens);
          check_abs(f, 1.0, 4 * DBL_EPSILON, "lattice %d: factor", il);
          check_abs(r, 0.0, 4 * DBL_EPSILON / p.dt, "lattice %d: rate", il);
          check_true(semi == 0.0 && !signbit(semi), "lattice %d: semi-discrete %g is +0", il, semi);
        }
        sphstab_scene_free(sc);
      }
  test_end();
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv);
  if (tier == CHECK_FULL)
    test_oracle_scenes();
  test_rs_oracle();
  test_rs_structure();
  test_continuum();
  test_eigenvalues();
  test_dt_max();
  test_max_growth();
  test_criterion(tier);
  test_findings();
  test_growth_functions();
  test_zero_modes();
  return check_summary();
}
