/* test_solid.c: the elastic solid's analysis (shear modulus, deviatoric prestress, Jaumann rate, tensor artificial stress) against the fluid, the closed-form oracle of tests/oracle_solid.h and the long-wave speeds. */
#include <stdlib.h>

#include <lapacke.h>

#include "cases.h"
#include "check.h"
#include "oracle_nd_remedies.h"
#include "oracle_solid.h"

/*
 * What it shows (docs/theory.md, "The elastic solid"):
 *   - 1D: the solid is the fluid with c^2 + 4G/(3 rho) (s, r, rates,
 *     verdict, dt_max, criterion; summation and continuity, every form,
 *     viscosity, frozen artificial stress), to round-off (the solid on the
 *     neighbour table, the fluid on the shell recurrence);
 *   - S_eff = sphstab_rs_k's S against the closed form of the oracle on
 *     every lattice, form and density, G/K 0.3 and 1, prestress isotropic,
 *     uniaxial along x and along a diagonal, pure shear; the amplification
 *     matrix of every integrator reduces to the scheme on (v, q) with
 *     (R, S_eff): its spectral radius against that of the reduced scheme
 *     built here, and the library's eigenvalues against dgeev of its
 *     matrix; in 2D the EPEC matrix entry by entry against the theory's
 *     written-out stress blocks Ns and P (oracle_solid.h's osol_F2d);
 *   - a stable solid's dt_max under each integrator;
 *   - the long-wave speeds beta sqrt((rho c^2 + 4G/3)/rho) and beta
 *     sqrt(G/rho) (beta the lattice's first moment, from the oracle's
 *     neighbours), and along a principal axis of S0 the Jaumann shift
 *     G + (sigma_aa - sigma_bb)/2 (the difference form, whose pair factor
 *     has no stress term);
 *   - uniaxial tension is unstable with the growing mode polarised along
 *     the load; an anisotropic prestress makes a hexagonal mode flutter
 *     (complex eigenvalues of S_eff with negative real parts), which the
 *     verdict counts as growth;
 *   - per-particle artificial stress is refused (EDOM) where a principal
 *     stress is 0 (uniaxial stress), frozen R is not; the order of 3D PEC
 *     with continuity density is SPHSTAB_MAX_ORDER.
 */

#define NLAT TC_NALL
#define lats tc_all_lattices
static const double ks[3][3] = {{0.7, 1.3, 0.4}, {2.1, 0.35, 1.9}, {3.14159265358979323846, 0, 0}};

/* Prestress kinds, in units of K: 0 isotropic tension (S0 = 0), 1
 * uniaxial tension s along x, 2 the same along the diagonal (1, 1, 0) /
 * sqrt 2, 3 pure shear in xy; s = 0.05 (the isotropic part through the
 * strain, the deviator into p). */
static void prestress(sphstab_params *p, int kind, double s)
{
  double n[3] = {1, 0, 0}, K = p->bulk_modulus;
  int a, b;
  for (a = 0; a < 9; a++)
    p->deviatoric_prestress[a] = 0.0;
  if (kind == 3 && p->dim > 1) {
    p->deviatoric_prestress[1] = p->deviatoric_prestress[3] = s * K;
    return;
  }
  if (kind == 0)
    return;
  if (kind == 2 && p->dim > 1)
    n[0] = n[1] = sqrt(0.5);
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      p->deviatoric_prestress[3 * a + b] = s * K * (n[a] * n[b] - (a == b ? 1.0 / 3.0 : 0.0));
  if (p->dim == 1)
    for (a = 1; a < 9; a++)
      p->deviatoric_prestress[a] = 0.0;
  if (p->dim == 2)
    for (a = 2; a < 9; a++)
      if (a != 3 && a != 4 && a != 8)
        p->deviatoric_prestress[a] = 0.0;
}

/* ------------------------------------------------------------------------ */

static void test_1d(void)
{
  int f, d, v, as, i;
  test_begin("1D: the solid is the fluid with c^2 + 4G/(3 rho) (s, r, rate, verdict, dt_max, "
             "criterion; forms, densities, viscosity, frozen artificial stress)");
  for (f = 0; f < 4; f++)
    for (d = 1; d <= 2; d++)
      for (v = 0; v < 2; v++)
        for (as = 0; as < 2; as++) {
          sphstab_params p = tc_params(1, SPHSTAB_LATTICE_CHAIN, sphstab_kernel_find("cubic"), 1.3,
                                       f % 2 ? 0.02 : -0.0137, v ? 0.7 : 0.0, (sphstab_form)f,
                                       (sphstab_density)d),
                         q;
          sphstab_scene *sol, *flu;
          double G = (f + 1) * 0.3 * p.bulk_modulus, c, rho, T, r0, K, vs, vf, cs, cf;
          sphstab_verdict ws, wf;
          int st;
          if (as) {
            p.as_epsilon = 0.3;
            p.as_epsilon_c = 0.2;
            p.as_frozen = 1;
          }
          q = p;
          p.shear_modulus = G;
          sol = sphstab_scene_alloc(&p, &st);
          flu = sphstab_scene_alloc(&q, &st);
          if (sol == NULL || flu == NULL) {
            check_true(0, "plan %d", st);
            sphstab_scene_free(sol);
            sphstab_scene_free(flu);
            continue;
          }
          c = sphstab_scene_sound_speed(sol);
          rho = sphstab_scene_density(sol);
          T = sphstab_scene_stress(sol);
          check_int(
              sphstab_material_from_stress(flu, T, sqrt(c * c + 4.0 * G / (3.0 * rho)), &r0, &K),
              SPHSTAB_OK, "material");
          check_int(sphstab_scene_set_material(flu, r0, K), SPHSTAB_OK, "set_material");
          if (v) {
            /* The viscosity takes the EOS's c (nu = alpha rho c h): the
             * fluid's alpha keeps the solid's nu. */
            sphstab_scene_get_params(flu, &q);
            q.alpha = p.alpha * c / sphstab_scene_sound_speed(flu);
            check_int(sphstab_scene_set_params(flu, &q), SPHSTAB_OK, "set_params");
          }
          check_int((int)sphstab_scene_order(sol), (int)sphstab_scene_order(flu) + 1, "order + 1");
          for (i = 0; i < 5; i++) {
            double th = 0.31 + 0.69 * i, rs_, ss, rf, sf, gs, gf, sc;
            if (th > 3.14159265358979323846)
              th = 3.14159265358979323846;
            sphstab_rs(sol, th, &rs_, &ss);
            sphstab_rs(flu, th, &rf, &sf);
            sphstab_s_roundoff(flu, th, &sc);
            /* The two routes (table and shells, G through the stress block
             * or through c^2) round differently: 64 times the fluid's
             * round-off bound, and K's conversion error (a few eps of
             * c^2 rho / K relative). */
            check_abs(ss, sf, 64.0 * sc + 1e-14 * fabs(sf), "f %d d %d v %d as %d th %g: s", f, d,
                      v, as, th);
            check_abs(rs_, rf, 1e-13 * fabs(rf), "r");
            sphstab_growth_rate(sol, th, &gs);
            sphstab_growth_rate(flu, th, &gf);
            /* The solid's Sigma adds a neutral root lambda = 1. */
            check_abs(gs, fmax(gf, 0.0), 1e-9 * (fabs(gf) + 1e-3 * c / p.dx), "rate at %g", th);
          }
          sphstab_stability(sol, &ws, &vs);
          sphstab_stability(flu, &wf, &vf);
          check_int((int)ws, (int)wf, "f %d d %d v %d as %d: verdict", f, d, v, as);
          if (vf > 0.0 && vf < HUGE_VAL)
            check_rel(vs, vf, 1e-9, "dt_max");
          else
            check_true(vs == vf, "dt_max %g %g", vs, vf);
          sphstab_criterion(sol, &cs);
          sphstab_criterion(flu, &cf);
          check_abs(cs, cf, 1e-12 * fabs(cf) + 1e-15, "criterion (G does not enter it)");
          sphstab_scene_free(sol);
          sphstab_scene_free(flu);
        }
  test_end();
}

/* The reduced scheme on (v, q) with (R, S) of integrator ig, order *n. */
static void reduced_matrix(int ig, int d, const double *R, const double *S, double dt, double *A,
                           int *n)
{
  int N = ig == SPHSTAB_INTEGRATOR_KDK ? 3 * d : ig == SPHSTAB_INTEGRATOR_PEC ? 4 * d : 2 * d;
  int j, a, b;
  for (j = 0; j < N; j++) {
    double y[12] = {0}, out[12] = {0}, F[6], Fh[6], yh[6];
    y[j] = 1.0;
    if (ig == SPHSTAB_INTEGRATOR_LEAPFROG || ig == SPHSTAB_INTEGRATOR_KDK) {
      double vt[3], acc[3], vn[3];
      for (a = 0; a < d; a++)
        vt[a] = y[a] + (ig == SPHSTAB_INTEGRATOR_KDK ? 0.5 * dt * y[2 * d + a] : 0.0);
      for (a = 0; a < d; a++) {
        acc[a] = y[d + a];
        for (b = 0; b < d; b++)
          acc[a] -= R[a * d + b] * vt[b];
        vn[a] = y[a] + dt * acc[a];
      }
      for (a = 0; a < d; a++) {
        out[a] = vn[a];
        out[d + a] = y[d + a];
        for (b = 0; b < d; b++)
          out[d + a] += dt * S[a * d + b] * vn[b];
        if (ig == SPHSTAB_INTEGRATOR_KDK)
          out[2 * d + a] = acc[a];
      }
    } else {
      /* F(y) = (-R v + q, S v); PEC from (y, yh), EPEC from y. */
      const double *yo = ig == SPHSTAB_INTEGRATOR_PEC ? y + 2 * d : y;
      for (a = 0; a < d; a++) {
        F[a] = yo[d + a];
        F[d + a] = 0.0;
        for (b = 0; b < d; b++) {
          F[a] -= R[a * d + b] * yo[b];
          F[d + a] += S[a * d + b] * yo[b];
        }
      }
      for (a = 0; a < 2 * d; a++)
        yh[a] = y[a] + 0.5 * dt * F[a];
      for (a = 0; a < d; a++) {
        Fh[a] = yh[d + a];
        Fh[d + a] = 0.0;
        for (b = 0; b < d; b++) {
          Fh[a] -= R[a * d + b] * yh[b];
          Fh[d + a] += S[a * d + b] * yh[b];
        }
      }
      for (a = 0; a < 2 * d; a++) {
        out[a] = y[a] + dt * Fh[a];
        if (ig == SPHSTAB_INTEGRATOR_PEC)
          out[2 * d + a] = yh[a];
      }
    }
    for (a = 0; a < N; a++)
      A[a * N + j] = out[a];
  }
  *n = N;
}

static void test_oracle(void)
{
  int il, kind, cs = 0;
  test_begin("S_eff against the closed-form oracle (every lattice, form, density, G/K 0.3 and 1, "
             "four prestresses); every integrator's matrix reduces to (v, q) with (R, S_eff)");
  for (il = 0; il < NLAT; il++)
    for (kind = 0; kind < 4; kind++)
      for (cs = 0; cs < 4; cs++) {
        int f = (il + kind + cs) % 4, ig = (il + 2 * kind + cs) % 4, dens = 1 + (cs + il) % 2, ik;
        double GK = cs % 2 ? 1.0 : 0.3, s = 0.05;
        sphstab_params p =
            tc_params(lats[il].dim, lats[il].l, sphstab_kernel_find("cubic"), 1.3, -s / 3.0,
                      cs / 2 ? 0.5 : 0.0, (sphstab_form)f, (sphstab_density)dens);
        sphstab_scene *sc;
        ond_scene o;
        int st, d = p.dim;
        prestress(&p, kind, s);
        p.shear_modulus = GK * p.bulk_modulus;
        p.integrator = (sphstab_integrator)ig;
        sc = sphstab_scene_alloc(&p, &st);
        if (sc == NULL || !ond_init(&o, &p, OND_NLAT)) {
          check_true(0, "lattice %d kind %d: plan %d", il, kind, st);
          sphstab_scene_free(sc);
          continue;
        }
        for (ik = 0; ik < 3; ik++) {
          long double th[3] = {ks[ik][0], ks[ik][1], ks[ik][2]}, Sl[9], Rl[9];
          double R[9], S[9], Sd[9], Rd[9], A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], B[144],
              snrm = 0, rnrm = 0;
          double re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER], lib = 0, full, red;
          size_t n, ne, k;
          int nr;
          osol_seff(&o, th, (long double)p.shear_modulus, p.deviatoric_prestress, Sl, Rl);
          check_int(sphstab_rs_k(sc, ks[ik], R, S), SPHSTAB_OK, "rs_k");
          for (k = 0; k < (size_t)(d * d); k++) {
            snrm = fmax(snrm, fabs((double)Sl[k]));
            rnrm = fmax(rnrm, fabs((double)Rl[k]));
          }
          for (k = 0; k < (size_t)(d * d); k++) {
            /* 1e-12 of the largest entry: the library's sums in double
             * (a few hundred neighbours, each a few eps) against long
             * double, and the phases' rounding. */
            check_abs(S[k], (double)Sl[k], 1e-12 * snrm, "lat %d kind %d f %d dens %d k %d: S[%zu]",
                      il, kind, f, dens, ik, k);
            check_abs(R[k], (double)Rl[k], 1e-12 * rnrm, "R[%zu]", k);
            Sd[k] = (double)Sl[k];
            Rd[k] = (double)Rl[k];
          }
          check_int(sphstab_amplification_k(sc, ks[ik], A, &n), SPHSTAB_OK, "amplification_k");
          check_int((int)n, (int)sphstab_scene_order(sc), "order");
          full = tc_spectral_radius(A, (int)n);
          reduced_matrix(ig, d, Rd, Sd, p.dt, B, &nr);
          red = fmax(tc_spectral_radius(B, nr), 1.0); /* the neutral roots of Sigma (and w) */
          /* 1e-7: dgeev on a (near-)double root; the reduced scheme's
           * S_eff from the oracle. */
          check_abs(full, red, 1e-7, "lat %d kind %d ig %d k %d: full radius against reduced", il,
                    kind, ig, ik);
          check_int(sphstab_eigenvalues_k(sc, ks[ik], re, im, &ne), SPHSTAB_OK, "eigenvalues_k");
          check_int((int)ne, (int)n, "eigenvalue count");
          for (k = 0; k < ne; k++)
            lib = fmax(lib, hypot(re[k], im[k]));
          check_abs(lib, full, 1e-7, "lat %d kind %d ig %d k %d: eigenvalues", il, kind, ig, ik);
        }
        ond_free(&o);
        sphstab_scene_free(sc);
      }
  test_end();
}

/* The 2D EPEC matrix, I + dt F + dt^2 F^2 / 2, against the oracle's F of
 * the theory's written-out blocks (oracle_solid.h): each entry of every
 * block, the stress rows and columns included. */
static void test_blocks(void)
{
  int il, kind, f, dens, ik;
  test_begin("2D: the amplification matrix (EPEC: I + dt F + dt^2 F^2 / 2) entry by entry against "
             "F from the written-out Ns and P (square, hexagonal; forms, densities, prestresses)");
  for (il = 1; il <= 2; il++)
    for (kind = 0; kind < 4; kind++)
      for (f = 0; f < 4; f++)
        for (dens = 1; dens <= 2; dens++) {
          sphstab_params p =
              tc_params(2, lats[il].l, sphstab_kernel_find("quintic"), 1.3, -0.05 / 3.0,
                        (f + kind) % 2 ? 0.5 : 0.0, (sphstab_form)f, (sphstab_density)dens);
          sphstab_scene *sc;
          ond_scene o;
          int st;
          prestress(&p, kind, 0.05);
          p.shear_modulus = 0.3 * p.bulk_modulus;
          p.integrator = SPHSTAB_INTEGRATOR_EPEC;
          sc = sphstab_scene_alloc(&p, &st);
          if (sc == NULL || !ond_init(&o, &p, OND_NLAT)) {
            check_true(0, "plan %d", st);
            sphstab_scene_free(sc);
            continue;
          }
          for (ik = 0; ik < 3; ik++) {
            long double th[3] = {ks[ik][0], ks[ik][1], ks[ik][2]}, F[100], A[100], nl = 0;
            double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
            size_t n, k;
            int ny, i, j, l;
            osol_F2d(&o, th, (long double)p.shear_modulus, p.deviatoric_prestress, dens == 2, F,
                     &ny);
            for (i = 0; i < ny; i++)
              for (j = 0; j < ny; j++) {
                long double f2 = 0;
                for (l = 0; l < ny; l++)
                  f2 += F[i * ny + l] * F[l * ny + j];
                A[i * ny + j] = (i == j) + p.dt * F[i * ny + j] + 0.5L * p.dt * p.dt * f2;
                nl += A[i * ny + j] * A[i * ny + j];
              }
            check_int(sphstab_amplification_k(sc, ks[ik], a, &n), SPHSTAB_OK, "amplification_k");
            check_int((int)n, ny, "order");
            /* 1e-12 of the norm, as test_epec.c's fluid matrices. */
            for (k = 0; k < n * n && (int)n == ny; k++)
              check_abs(a[k], (double)A[k], 1e-12 * (double)sqrtl(nl),
                        "lattice %d kind %d form %d dens %d k %d: A[%zu]", il, kind, f, dens, ik,
                        k);
          }
          ond_free(&o);
          sphstab_scene_free(sc);
        }
  test_end();
}

/* The eigenvalues of -S / k^2 along x at theta = 1e-4 (k = theta / dx),
 * real parts sorted ascending. */
static int longwave(const sphstab_scene *sc, int d, double dx, double *ev)
{
  double th[3] = {1e-4, 0, 0}, R[9], S[9], wr[3], wi[3], k2 = (1e-4 / dx) * (1e-4 / dx);
  int i, j;
  if (sphstab_rs_k(sc, th, R, S) != SPHSTAB_OK)
    return 0;
  for (i = 0; i < d * d; i++)
    S[i] = -S[i] / k2;
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', d, S, d, wr, wi, NULL, 1, NULL, 1) != 0)
    return 0;
  for (i = 1; i < d; i++)
    for (j = i; j > 0 && wr[j] < wr[j - 1]; j--) {
      double t = wr[j];
      wr[j] = wr[j - 1];
      wr[j - 1] = t;
    }
  for (i = 0; i < d; i++)
    ev[i] = wr[i];
  return 1;
}

static void test_long_wave(void)
{
  int il, g;
  test_begin("long-wave speeds beta^2 (rho c^2 + 4G/3)/rho and beta^2 G/rho, and the Jaumann "
             "shift G + (sigma_aa - sigma_bb)/2 along a principal axis");
  for (il = 0; il < NLAT; il++)
    for (g = 0; g < 2; g++) {
      double GK = g ? 1.0 : 0.3, ev[3], cL2, cT2, beta2, rho, c;
      sphstab_params p = tc_params(
          lats[il].dim, lats[il].l, sphstab_kernel_find("wendland-c2"), 1.3, 0.0, 0.0,
          g ? SPHSTAB_FORM_SYMMETRIC : SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
      sphstab_scene *sc;
      ond_scene o;
      int st, d = p.dim, a;
      p.shear_modulus = GK * p.bulk_modulus;
      sc = sphstab_scene_alloc(&p, &st);
      if (sc == NULL || !ond_init(&o, &p, OND_NLAT)) {
        check_true(0, "plan");
        sphstab_scene_free(sc);
        continue;
      }
      beta2 = (double)(osol_beta(&o) * osol_beta(&o));
      rho = sphstab_scene_density(sc);
      c = sphstab_scene_sound_speed(sc);
      cL2 = beta2 * (rho * c * c + 4.0 * p.shear_modulus / 3.0) / rho;
      cT2 = beta2 * p.shear_modulus / rho;
      /* 1e-7 relative: the O(theta^2) = 1e-8 (h/dx)^2 dispersion at
       * theta = 1e-4; at zero stress (rho0 = rho) the pair factor has no
       * stress term in any form. */
      if (longwave(sc, d, p.dx, ev)) {
        for (a = 0; a < d - 1; a++)
          check_rel(ev[a], cT2, 1e-7, "lattice %d G/K %g: transverse speed^2", il, GK);
        check_rel(ev[d - 1], cL2, 1e-7, "lattice %d G/K %g: longitudinal speed^2", il, GK);
      } else {
        check_true(0, "long wave");
      }
      sphstab_scene_free(sc);
      if (d > 1) {
        /* A principal prestress S0 = diag(sa, sb[, sc]) (K units) with the
         * difference form: k along x, the y-polarised shear wave has
         * rho c^2 / beta^2 = G + (sa - sb)/2, the longitudinal one
         * rho c^2 + 4G/3 (no shift). */
        double sa = 0.031 * p.bulk_modulus, sb = -0.017 * p.bulk_modulus, want[3];
        p.form = SPHSTAB_FORM_DIFFERENCE;
        p.deviatoric_prestress[0] = sa;
        p.deviatoric_prestress[4] = sb;
        p.deviatoric_prestress[8] = -(sa + sb);
        sc = sphstab_scene_alloc(&p, &st);
        if (sc != NULL && longwave(sc, d, p.dx, ev)) {
          want[0] = beta2 * (p.shear_modulus + 0.5 * (sa - sb)) / rho;
          want[1] = d == 3 ? beta2 * (p.shear_modulus + 0.5 * (sa + sa + sb)) / rho : cL2;
          want[2] = cL2;
          if (d == 3 && want[1] < want[0]) {
            double t = want[0];
            want[0] = want[1];
            want[1] = t;
          }
          for (a = 0; a < d; a++)
            check_rel(ev[a], want[a], 1e-7, "lattice %d G/K %g: Jaumann-shifted speed^2 %d", il, GK,
                      a);
        } else {
          check_true(0, "plan %d", st);
        }
        sphstab_scene_free(sc);
      }
      ond_free(&o);
    }
  test_end();
}

/* The scene of the findings: cubic, h/dx 1.3, symmetric form, summation
 * density, G/K gk, uniaxial tension s K along x (sigma_iso = s/3 through
 * the strain). */
static sphstab_params uniaxial(sphstab_lattice l, double gk, double s)
{
  sphstab_params p = tc_params(2, l, sphstab_kernel_find("cubic"), 1.3, -s / 3.0, 0.0,
                               SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
  prestress(&p, 1, s);
  p.shear_modulus = gk * p.bulk_modulus;
  return p;
}

/* The eigenvector (unit) of the largest real eigenvalue of the d x d S. */
static void top_vector(int d, const double *S, double *e)
{
  double a[9], wr[3], wi[3], vr[9], nrm = 0.0;
  int i, best = 0;
  memcpy(a, S, sizeof a);
  LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', d, a, d, wr, wi, NULL, 1, vr, d);
  for (i = 1; i < d; i++)
    if (wr[i] > wr[best])
      best = i;
  for (i = 0; i < d; i++)
    nrm += vr[i * d + best] * vr[i * d + best];
  for (i = 0; i < d; i++)
    e[i] = vr[i * d + best] / sqrt(nrm);
}

static void test_findings(void)
{
  static const double gks[3] = {0.1, 1.0, 3.0};
  double th[3], rate, c, e[2], R[9], S[9], r2, wr[2], wi[2];
  sphstab_verdict v;
  sphstab_scene *sc;
  sphstab_params p;
  int st, i;
  test_begin("uniaxial tension unstable, polarised along the load, G-independent at the zone "
             "boundary; hexagonal flutter; frozen and per-particle tensor artificial stress");
  /* Square, s = 0.05, G/K 0.3: the fastest mode is the 2 dx mode (pi, 0)
   * with growth 0.2929 c/dx (the theory's 0.2928955; 1e-4: its numbers
   * carry 4-7 digits), polarised along the load. */
  p = uniaxial(SPHSTAB_LATTICE_SQUARE, 0.3, 0.05);
  sc = sphstab_scene_alloc(&p, &st);
  check_int(sphstab_stability(sc, &v, NULL), SPHSTAB_OK, "stability");
  check_int((int)v, SPHSTAB_UNSTABLE, "square uniaxial tension: unstable");
  check_int(sphstab_max_growth_k(sc, th, &rate), SPHSTAB_OK, "max_growth_k");
  c = sphstab_scene_sound_speed(sc);
  check_rel(rate / (c / p.dx), 0.2928955, 1e-4, "square: fastest growth in c/dx");
  check_abs(fabs(th[0]), 3.14159265358979323846, 1e-6, "at theta_x = pi");
  check_abs(th[1], 0.0, 1e-6, "theta_y = 0");
  sphstab_rs_k(sc, th, R, S);
  top_vector(2, S, e);
  check_true(e[0] * e[0] >= 0.99, "polarised along the load: |e.x|^2 = %g", e[0] * e[0]);
  sphstab_scene_free(sc);
  for (i = 0; i < 3; i++) {
    /* At the zone-boundary mode t = 0: G and the Jaumann terms drop out
     * (1e-12: the same sums, other coefficients of 0). */
    double r1;
    sphstab_params q = uniaxial(SPHSTAB_LATTICE_SQUARE, gks[i], 0.05);
    sc = sphstab_scene_alloc(&q, &st);
    sphstab_growth_rate_k(sc, th, &r1);
    check_rel(r1, rate, 1e-12, "G/K %g: the zone-boundary growth does not depend on G", gks[i]);
    sphstab_scene_free(sc);
  }
  /* The hexagonal lattice: every one of its fastest modes is polarised
   * mostly along the load (the theory: |e.x|^2 >= 0.62). */
  p = uniaxial(SPHSTAB_LATTICE_HEXAGONAL, 0.3, 0.05);
  sc = sphstab_scene_alloc(&p, &st);
  sphstab_max_growth_k(sc, th, &rate);
  check_true(rate > 0.0, "hexagonal uniaxial tension grows (%g)", rate);
  sphstab_rs_k(sc, th, R, S);
  top_vector(2, S, e);
  check_true(e[0] * e[0] >= 0.62, "hexagonal: polarised along the load, |e.x|^2 = %g", e[0] * e[0]);
  /* Flutter at k = (pi, 2 pi 7 / (4 sqrt 3)): S_eff's eigenvalues
   * -0.00179 +- 0.00281 i c^2/dx^2 (the theory: -0.00181 +- 0.00284 with
   * its c; 2%), both real parts negative, and the mode grows at 0.0278
   * c/dx (1%). */
  th[0] = 3.14159265358979323846;
  th[1] = 2.0 * 3.14159265358979323846 * 7.0 / (4.0 * sqrt(3.0));
  c = sphstab_scene_sound_speed(sc);
  sphstab_rs_k(sc, th, R, S);
  LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', 2, S, 2, wr, wi, NULL, 1, NULL, 1);
  r2 = c * c / (p.dx * p.dx);
  check_true(wr[0] < 0.0 && wr[1] < 0.0, "flutter: real parts %g %g < 0", wr[0], wr[1]);
  check_rel(fabs(wi[0]) / r2, 0.00284, 0.02, "flutter: |Im mu| in c^2/dx^2");
  check_rel(wr[0] / r2, -0.00181, 0.02, "flutter: Re mu in c^2/dx^2");
  sphstab_growth_rate_k(sc, th, &rate);
  check_rel(rate / (c / p.dx), 0.0278, 0.01, "flutter: growth rate in c/dx");
  sphstab_scene_free(sc);
  /* Frozen R (eps 0.3, n 4) on the square lattice leaves the transverse
   * zone-boundary mode (0, pi) at 0.174 c/dx (the theory's 0.293 ->
   * 0.174; 1%); per particle, uniaxial stress (two principal stresses 0)
   * is refused. */
  p = uniaxial(SPHSTAB_LATTICE_SQUARE, 0.3, 0.05);
  p.as_epsilon = 0.3;
  check_true(sphstab_scene_alloc(&p, &st) == NULL && st == SPHSTAB_EDOM,
             "per-particle R at a zero principal stress: EDOM (%d)", st);
  p.as_frozen = 1;
  sc = sphstab_scene_alloc(&p, &st);
  check_true(sc != NULL, "frozen R: planned (%d)", st);
  sphstab_max_growth_k(sc, th, &rate);
  c = sphstab_scene_sound_speed(sc);
  check_rel(rate / (c / p.dx), 0.174, 0.01, "frozen R: growth in c/dx");
  check_abs(th[0], 0.0, 1e-6, "at theta_x = 0");
  check_abs(fabs(th[1]), 3.14159265358979323846, 1e-6, "theta_y = pi");
  sphstab_scene_free(sc);
  /* A lateral compression of 0.2 s (sigma = diag(s, -0.2 s, -0.2 s):
   * sigma_iso = 0.2 s, deviator 1.2 s (e_x e_x - I/3)) moves the
   * principal stresses off 0: per particle is planned. */
  p = tc_params(2, SPHSTAB_LATTICE_SQUARE, sphstab_kernel_find("cubic"), 1.3, -0.2 * 0.05, 0.0,
                SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
  prestress(&p, 1, 1.2 * 0.05);
  p.shear_modulus = 0.3 * p.bulk_modulus;
  p.as_epsilon = 0.3;
  sc = sphstab_scene_alloc(&p, &st);
  check_true(sc != NULL, "per particle with a lateral stress: planned (%d)", st);
  sphstab_scene_free(sc);
  /* The order of 3D PEC with continuity density: SPHSTAB_MAX_ORDER. */
  p = tc_params(3, SPHSTAB_LATTICE_FCC, sphstab_kernel_find("cubic"), 1.3, 0.0, 0.0,
                SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_CONTINUITY);
  p.shear_modulus = 0.5;
  p.integrator = SPHSTAB_INTEGRATOR_PEC;
  sc = sphstab_scene_alloc(&p, &st);
  check_int((int)sphstab_scene_order(sc), SPHSTAB_MAX_ORDER, "3D PEC continuity solid: order");
  sphstab_scene_free(sc);
  test_end();
}

/* The tensor artificial stress with S0 = 0 is the fluid's: S_eff of the
 * solid minus S of the fluid is the stress block's term alone, in closed
 * form -(m^2 / rho^3) G [(t.u) I + t u^T - (2/3) u t^T] with u = t +
 * kappa t_AS per particle (DG[X] = kappa X) and u = t frozen. */
static void test_as_fluid(void)
{
  int il, fr, ik;
  test_begin("tensor artificial stress with S0 = 0 (frozen and per particle) is the fluid's "
             "isotropic one plus the stress block's closed-form term");
  for (il = 1; il < NLAT; il++)
    for (fr = 0; fr < 2; fr++) {
      sphstab_params p = tc_params(lats[il].dim, lats[il].l, sphstab_kernel_find("wendland-c2"),
                                   1.5, fr ? -0.02 : 0.02, 0.0, SPHSTAB_FORM_SYMMETRIC,
                                   SPHSTAB_DENSITY_SUMMATION),
                     q;
      sphstab_scene *sol, *flu;
      ondr_scene o;
      int st, d = p.dim, a, b;
      p.as_epsilon = 0.3;
      p.as_epsilon_c = 0.2;
      p.as_frozen = fr;
      q = p;
      p.shear_modulus = 0.3 * p.bulk_modulus;
      sol = sphstab_scene_alloc(&p, &st);
      flu = sphstab_scene_alloc(&q, &st);
      if (sol == NULL || flu == NULL || !ondr_init(&o, &q)) {
        check_true(0, "plan %d", st);
        sphstab_scene_free(sol);
        sphstab_scene_free(flu);
        continue;
      }
      for (ik = 0; ik < 3; ik++) {
        long double th[3] = {ks[ik][0], ks[ik][1], ks[ik][2]}, tA[3], TA[9], xs, t[3], T[9], V[9];
        long double kap = fr ? 0 : (o.T > 0 ? -0.3L : 0.2L), w = o.o.m / o.o.rho, u[3], tu = 0;
        double R[9], Ss[9], Sf[9], nrm = 0.0;
        ondr_sums(&o, th, tA, TA, &xs);
        ond_sums(&o.o, th, t, T, V);
        for (a = 0; a < d; a++) {
          u[a] = t[a] + kap * tA[a];
          tu += t[a] * u[a];
        }
        sphstab_rs_k(sol, ks[ik], R, Ss);
        sphstab_rs_k(flu, ks[ik], R, Sf);
        for (a = 0; a < d * d; a++)
          nrm = fmax(nrm, fabs(Ss[a]));
        for (a = 0; a < d; a++)
          for (b = 0; b < d; b++) {
            long double want = -w * w / o.o.rho * (long double)p.shear_modulus *
                               ((a == b ? tu : 0) + t[a] * u[b] - 2.0L / 3.0L * u[a] * t[b]);
            /* 1e-12 of |S|: two double S's (oracle-checked elsewhere) and
             * the oracle's sums. */
            check_abs(Ss[a * d + b] - Sf[a * d + b], (double)want, 1e-12 * nrm,
                      "lattice %d frozen %d k %d: S[%d]", il, fr, ik, a * d + b);
          }
      }
      ondr_free(&o);
      sphstab_scene_free(sol);
      sphstab_scene_free(flu);
    }
  test_end();
}

/* The verdict of p (stable or marginal and dt <= dt_max): 1 good. */
static int good(const sphstab_params *p)
{
  sphstab_verdict v;
  double dtm;
  int st, ok;
  sphstab_scene *sc = sphstab_scene_alloc(p, &st);
  if (sc == NULL)
    return -1;
  ok = sphstab_stability(sc, &v, &dtm) == SPHSTAB_OK && v != SPHSTAB_UNSTABLE && p->dt <= dtm;
  sphstab_scene_free(sc);
  return ok;
}

/* dt_max of a stable solid (5% compression, G/K 0.3, viscosity 0.5, a
 * uniaxial deviator 0.01 K; square Wendland C2 h/dx 1.5 and the chain
 * cubic 1.3) under every integrator: the spectral radius of the library's
 * amplification matrix (whose reduction to (R, S_eff) test_oracle holds)
 * on a grid of modes is at most 1 at 0.999 dt_max and above 1 at 1.02
 * dt_max; where PEC and EPEC have dt_max 0 (an undamped oscillation),
 * above 1 at the scene's dt. */
static void test_dt_max(void)
{
  int dim, ig;
  test_begin("a stable solid's dt_max under each integrator: radius <= 1 at 0.999 dt_max on a "
             "grid of modes, > 1 at 1.02 dt_max");
  for (dim = 1; dim <= 2; dim++)
    for (ig = 0; ig < SPHSTAB_INTEGRATOR_COUNT; ig++) {
      sphstab_params p =
          tc_params(dim, dim == 1 ? SPHSTAB_LATTICE_CHAIN : SPHSTAB_LATTICE_SQUARE,
                    sphstab_kernel_find(dim == 1 ? "cubic" : "wendland-c2"), dim == 1 ? 1.3 : 1.5,
                    0.05, 0.5, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
      sphstab_scene *sc;
      sphstab_verdict v;
      double dtm, lo = 0.0, hi = 0.0;
      int st, a, b, side, pe, n = dim == 1 ? 200 : 24;
      p.shear_modulus = 0.3 * p.bulk_modulus;
      prestress(&p, 1, 0.01);
      p.integrator = (sphstab_integrator)ig;
      sc = sphstab_scene_alloc(&p, &st);
      if (sc == NULL || sphstab_stability(sc, &v, &dtm) != SPHSTAB_OK) {
        check_true(0, "dim %d integ %d: plan %d", dim, ig, st);
        sphstab_scene_free(sc);
        continue;
      }
      check_true(v == SPHSTAB_STABLE && dtm < HUGE_VAL, "dim %d integ %d: stable (%d), dt_max %g",
                 dim, ig, (int)v, dtm);
      /* PEC and EPEC grow on an undamped oscillation at every dt (the 2D
       * viscosity leaves one, growing by (omega dt)^4 / 4 per step, below
       * what dgeev resolves on the grid): dt_max 0, and the fastest mode
       * grows at the scene's dt. */
      pe = dtm == 0.0 && ig >= SPHSTAB_INTEGRATOR_PEC;
      check_true(dtm > 0.0 || pe, "dim %d integ %d: dt_max > 0 (or PEC/EPEC's 0)", dim, ig);
      if (pe) {
        double th[3], rate;
        check_int(sphstab_max_growth_k(sc, th, &rate), SPHSTAB_OK, "max_growth_k");
        check_true(rate > 0.0, "dim %d integ %d: dt_max 0 and a mode grows (%g)", dim, ig, rate);
        sphstab_scene_free(sc);
        continue;
      }
      for (side = 0; side < 2 && dtm > 0.0 && dtm < HUGE_VAL; side++) {
        p.dt = dtm * (side ? 1.02 : 0.999);
        sphstab_scene_set_params(sc, &p);
        for (a = 0; a <= n; a++)
          for (b = 0; b <= (dim > 1 ? n : 0); b++) {
            double th[3] = {3.14159265358979323846 * a / n, 3.14159265358979323846 * b / n, 0},
                   A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], r;
            size_t no;
            if ((a == 0 && b == 0) || sphstab_amplification_k(sc, th, A, &no) != SPHSTAB_OK)
              continue;
            r = tc_spectral_radius(A, (int)no);
            if (side)
              hi = fmax(hi, r);
            else
              lo = fmax(lo, r);
          }
      }
      /* 1e-9: dgeev on a (near-)double root at |lambda| = 1. */
      check_true(lo <= 1.0 + 1e-9, "dim %d integ %d: radius %.17g at 0.999 dt_max", dim, ig, lo);
      check_true(hi > 1.0 + 1e-12, "dim %d integ %d: radius %.17g at 1.02 dt_max", dim, ig, hi);
      sphstab_scene_free(sc);
    }
  test_end();
}

/* p with the shear modulus x (axis 0) or its prestress times x (axis 1). */
static sphstab_params at_axis(const sphstab_params *p, int ax, double x)
{
  sphstab_params q = *p;
  int k;
  if (ax == 0)
    q.shear_modulus = x;
  else
    for (k = 0; k < 9; k++)
      q.deviatoric_prestress[k] = p->deviatoric_prestress[k] * x;
  return q;
}

/* The two new axes of sphstab_stable_intervals: each end is good and a
 * step of 1e-3 of the range outside it (inside the range) is not. */
static void test_axes(void)
{
  sphstab_params p, q;
  double b[8], lo, hi, K;
  size_t n, i;
  int ax;
  test_begin("stable_intervals along the shear modulus and the prestress magnitude: ends good, "
             "1e-3 of the range beyond them unstable");
  for (ax = 0; ax < 2; ax++) {
    if (ax == 0) {
      /* 1D, cubic h/dx 1.5, tension 0.03 K: above the fluid's limit
       * 0.0261 K, below the limit 0.0365 K at G/K 0.3 (docs/theory.md). */
      p = tc_params(1, SPHSTAB_LATTICE_CHAIN, sphstab_kernel_find("cubic"), 1.5, -0.03, 0.0,
                    SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
      p.dt = 0.01;
      K = p.bulk_modulus;
      lo = 0.0;
      hi = K;
    } else {
      /* Square, Wendland C2 h/dx 1.5, 5% compression, G/K 0.3 (stable),
       * then a uniaxial deviator along x of growing magnitude. */
      p = tc_params(2, SPHSTAB_LATTICE_SQUARE, sphstab_kernel_find("wendland-c2"), 1.5, 0.05, 0.0,
                    SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
      p.dt = 0.01;
      K = p.bulk_modulus;
      p.shear_modulus = 0.3 * K;
      prestress(&p, 1, 0.01);
      lo = 0.0;
      hi = 0.2 * K;
    }
    check_int(sphstab_stable_intervals(&p, ax ? SPHSTAB_AXIS_PRESTRESS : SPHSTAB_AXIS_SHEAR_MODULUS,
                                       lo, hi, b, 4, &n),
              SPHSTAB_OK, "axis %d: stable_intervals", ax);
    check_true(n >= 1 && n <= 4, "axis %d: %zu intervals", ax, n);
    printf("  axis %d: %zu intervals, first [%g, %g] K\n", ax, n, n ? b[0] / K : 0.0,
           n ? b[1] / K : 0.0);
    for (i = 0; i < n && i < 4; i++) {
      int e;
      for (e = 0; e < 2; e++) {
        double x = b[2 * i + (size_t)e], out = x + (e ? 1e-3 : -1e-3) * (hi - lo);
        q = at_axis(&p, ax, x / (ax ? 0.01 * K : 1.0));
        check_int(good(&q), 1, "axis %d interval %zu end %d at %g: good", ax, i, e, x);
        if (out < lo || out > hi)
          continue;
        q = at_axis(&p, ax, out / (ax ? 0.01 * K : 1.0));
        check_int(good(&q), 0, "axis %d interval %zu end %d: 1e-3 beyond %g is not good", ax, i, e,
                  x);
      }
    }
  }
  q = p;
  for (i = 0; i < 9; i++)
    q.deviatoric_prestress[i] = 0.0;
  check_int(sphstab_stable_intervals(&q, SPHSTAB_AXIS_PRESTRESS, 0.0, 1.0, b, 4, &n),
            SPHSTAB_EINVAL, "prestress axis without a direction: EINVAL");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_SHEAR_MODULUS, -1.0, 1.0, b, 4, &n),
            SPHSTAB_EDOM, "G < 0: EDOM");
  test_end();
}

/* sphstab_stiffness_eigenvalues_k against LAPACKE's dgeev of sphstab_rs_k's
 * S (the oracle; the library decomposes the same S in scene units, so the
 * two agree to a few eps of |S|: 1e-12 of its Frobenius norm, the pair's
 * condition number being at most about 1e2 here), sorted by real part;
 * the flutter flag against the rule written out (an imaginary part beyond
 * 1e-7 |S|_F), judged only away from the threshold (a factor 2 either
 * side); and the arguments refused. */
static void test_stiffness(void)
{
  int il, kind, ik, fl, nflutter = 0, nreal = 0;
  double th[3], re[3], im[3];
  sphstab_scene *sc;
  sphstab_params p;
  int st;
  test_begin("sphstab_stiffness_eigenvalues_k: dgeev of S_eff sorted by real part, the flutter "
             "flag by the 1e-7 |S| rule (every lattice, four prestresses, three modes); bad "
             "arguments");
  for (il = 0; il < NLAT; il++)
    for (kind = 0; kind < 4; kind++) {
      p = tc_params(lats[il].dim, lats[il].l, sphstab_kernel_find("cubic"), 1.3, -0.05 / 3.0, 0.0,
                    SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
      prestress(&p, kind, 0.05);
      p.shear_modulus = (kind % 2 ? 0.3 : 1.0) * p.bulk_modulus;
      if ((sc = sphstab_scene_alloc(&p, &st)) == NULL) {
        check_true(0, "lattice %d kind %d: plan %d", il, kind, st);
        continue;
      }
      for (ik = 0; ik < 3; ik++) {
        double R[9], S[9], a[9], wr[3], wi[3], nrm = 0.0;
        int d = p.dim, i, j, want = 0, near = 0;
        for (i = 0; i < 3; i++)
          th[i] = ks[ik][i];
        check_int(sphstab_rs_k(sc, th, R, S), SPHSTAB_OK, "rs_k");
        check_int(sphstab_stiffness_eigenvalues_k(sc, th, re, im, &fl), SPHSTAB_OK,
                  "stiffness_eigenvalues_k");
        memcpy(a, S, sizeof a);
        LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', d, a, d, wr, wi, NULL, 1, NULL, 1);
        for (i = 0; i < d * d; i++)
          nrm += S[i] * S[i];
        nrm = sqrt(nrm);
        for (i = 1; i < d; i++) /* by real part, then imaginary part */
          for (j = i; j > 0 && (wr[j] < wr[j - 1] || (wr[j] == wr[j - 1] && wi[j] < wi[j - 1]));
               j--) {
            double t = wr[j];
            wr[j] = wr[j - 1];
            wr[j - 1] = t;
            t = wi[j];
            wi[j] = wi[j - 1];
            wi[j - 1] = t;
          }
        for (i = 0; i < d; i++) {
          want |= fabs(wi[i]) > 1e-7 * nrm;
          near |= fabs(wi[i]) > 0.5e-7 * nrm && fabs(wi[i]) < 2e-7 * nrm;
          check_abs(re[i], wr[i], 1e-12 * nrm, "lattice %d kind %d k %d: Re mu_%d", il, kind, ik,
                    i);
          /* A conjugate pair's order within equal real parts is the
           * sign's: compare |Im| where the library keeps it. */
          if (im[i] != 0.0)
            check_abs(fabs(im[i]), fabs(wi[i]), 1e-12 * nrm, "lattice %d kind %d k %d: |Im mu_%d|",
                      il, kind, ik, i);
          else
            check_true(fabs(wi[i]) <= 2e-7 * nrm, "lattice %d kind %d k %d: Im mu_%d %g cleaned",
                       il, kind, ik, i, wi[i]);
        }
        if (!near)
          check_int(fl, want, "lattice %d kind %d k %d: flutter", il, kind, ik);
        nflutter += fl;
        nreal += !fl;
      }
      sphstab_scene_free(sc);
    }
  /* The guide's flutter mode (hexagonal, uniaxial 0.05 K, G/K 0.3). */
  p = uniaxial(SPHSTAB_LATTICE_HEXAGONAL, 0.3, 0.05);
  sc = sphstab_scene_alloc(&p, &st);
  th[0] = 3.14159265358979323846;
  th[1] = 2.0 * 3.14159265358979323846 * 7.0 / (4.0 * sqrt(3.0));
  check_int(sphstab_stiffness_eigenvalues_k(sc, th, re, im, &fl), SPHSTAB_OK, "hexagonal");
  check_true(fl == 1 && re[0] < 0.0 && re[1] < 0.0 && im[0] == -im[1] && im[0] != 0.0,
             "hexagonal flutter mode: a complex pair with negative real parts (%g %+gi)", re[0],
             im[0]);
  check_int(sphstab_stiffness_eigenvalues_k(NULL, th, re, im, &fl), SPHSTAB_EINVAL, "NULL scene");
  check_int(sphstab_stiffness_eigenvalues_k(sc, NULL, re, im, &fl), SPHSTAB_EINVAL, "NULL theta");
  check_int(sphstab_stiffness_eigenvalues_k(sc, th, NULL, im, &fl), SPHSTAB_EINVAL, "NULL re");
  check_int(sphstab_stiffness_eigenvalues_k(sc, th, re, NULL, &fl), SPHSTAB_EINVAL, "NULL im");
  check_int(sphstab_stiffness_eigenvalues_k(sc, th, re, im, NULL), SPHSTAB_EINVAL, "NULL flag");
  th[1] = NAN;
  check_int(sphstab_stiffness_eigenvalues_k(sc, th, re, im, &fl), SPHSTAB_EDOM, "NaN theta");
  sphstab_scene_free(sc);
  check_true(nflutter > 0 && nreal > 0, "both kinds met: %d fluttering, %d real", nflutter, nreal);
  test_end();
}

int main(int argc, char **argv)
{
  /* The interval scans along the solid's two axes (about 4 s of CPU) run
   * in the deep tier (--full, make check-deep), which CI runs after make
   * test; everything else in every tier. */
  int tier = check_tier(argc, argv);
  test_1d();
  test_long_wave();
  test_oracle();
  test_blocks();
  test_findings();
  test_as_fluid();
  if (tier == CHECK_FULL)
    test_axes();
  test_dt_max();
  test_stiffness();
  return check_summary();
}
