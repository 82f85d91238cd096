/* test_solid_marginal.c: a marginal elastic solid reports no growth, a slowly growing one its rate, the 2D/3D tensor criterion against an independent evaluation, and a damped flutter mode is stable. */
#include <lapacke.h>
#include <stdio.h>
#include <string.h>

#include "cases.h"
#include "check.h"
#include "oracle_solid.h"

/*
 * Scenes: cubic kernel, symmetric form, summation density, G = 0.3 K, the
 * total stress sigma0 = s e_x e_x (uniaxial, s = +-0.05 K) through
 * sphstab_material_from_stress_tensor, c = 1, the leapfrog at c dt/h 0.1.
 * A uniaxial stress is rank one, so at a zone-boundary mode K (t(K) = 0:
 * G, Jaumann and density terms vanish) S_eff = m F0 T(K) (+ 2 m R0 T_AS
 * with frozen artificial stress, also rank one) has an exact zero
 * eigenvalue: a neutral mode, and the scene is marginal where nothing
 * else grows.
 *
 *   - marginal: the verdict MARGINAL and the fastest rate exactly 0 (the
 *     neutral double root lambda = 1 is exact, not split; exact, no
 *     tolerance), with and without viscosity, leapfrog and KDK, on the
 *     hexagonal lattice (h/dx 1.0 in compression; 1.2 and 1.3 with frozen
 *     artificial stress), BCC and FCC (h/dx 1.2, frozen artificial
 *     stress); before the fix they reported 8e-10 to 2.2e-7 c/dx (1e-16
 *     with alpha 1; the numbers are in test_marginal).  That the
 *     hexagonal mode is neutral in fact: the long-double S_eff of
 *     tests/oracle_solid.h (written apart from lib/) has an eigenvalue
 *     within ORACLE_ZERO of 0 at the M point the old search reported.
 *   - slow growth: the hexagonal scene with a lateral stress d e_y e_y
 *     added (sigma0 = diag(s, d)) grows at the M point at |lambda| - 1 of
 *     about 1e-6 per step; the rate, the semi-discrete rate and the
 *     factor equal the leapfrog root of the scalar scheme of the oracle's
 *     long-double eigenvalue mu of S_eff (lambda^2 - (2 + mu dt^2)
 *     lambda + 1 = 0), to SLOW_TOL; the verdict is UNSTABLE and the
 *     fastest rate at least that mode's.
 *   - the tensor criterion: sphstab_criterion = the largest real part of
 *     the eigenvalues of (c_T sigma0 / 4) T(K) over the zone-boundary K,
 *     T(K) from the oracle's neighbours in long double and the
 *     eigenvalues by dgeev, to CRIT_TOL, on five lattices, four forms and
 *     five prestresses.
 *   - damped flutter: the hexagonal flutter mode (uniaxial tension 0.05
 *     K, h/dx 1.3, k = (pi, 2 pi 7 / (4 sqrt 3))) is unstable at alpha 0
 *     and stable at alpha 1 (its one-mode verdict, and dgeev on the
 *     amplification matrix and on the semi-discrete companion [[0, I],
 *     [S, -R]] of sphstab_rs_k's matrices).
 *   - damped positive stiffness: two square-lattice modes under a sheared
 *     biaxial tension where S_eff has two real positive eigenvalues, or a
 *     pair with Re mu > 0, and the viscosity damps every root: stable,
 *     dt_max bracketed, under every integrator (test_damped_positive).
 */

/* |mu| of the oracle's zero eigenvalue, of |S|: the inputs are doubles,
 * so the lateral stress sigma_iso + S0_yy of the uniaxial state is 0 only
 * to a few eps of K, which is a few eps of |S| on mu (measured 5e-15 |S|);
 * 1e-13, twenty times that, still 20 times below the library's round-off
 * bound of that mode (2e-12 |S|) and 1e12 times below the other
 * eigenvalue. */
#define ORACLE_ZERO 1e-13
/* mu ~ 6e-11 against |S| ~ 3e-2: the library's S_eff and the oracle's
 * differ by a few eps |S| (the sums' rounding), 1e-7 of mu, half of it in
 * the rate; 1e-6 is ten times that. */
#define SLOW_TOL 1e-6
/* The criterion: the same sums in another order and precision, 1e-12 of
 * the largest |(c_T sigma0 / 4) T(K)| entry. */
#define CRIT_TOL 1e-12

/* The scene of lattice l at h/dx (tc_base's dx, mass) with the total
 * stress [[sx, sxy], [sxy, sy]] (zz 0) rho c^2 (c = 1) and G = 0.3 K,
 * frozen artificial stress eps 0.3 when as, viscosity alpha, integrator
 * ig; NULL on failure (a failed check). */
static sphstab_scene *scene_xy(sphstab_lattice l, int dim, double hdx, double sx, double sy,
                               double sxy, int as, double alpha, sphstab_integrator ig,
                               sphstab_params *p)
{
  double sig[9] = {0}, rho0, K;
  sphstab_scene *sc;
  int st;
  tc_base(p, sphstab_kernel_find("cubic"), dim, l, hdx, alpha, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  p->integrator = ig;
  if (as) {
    p->as_epsilon = p->as_epsilon_c = 0.3;
    p->as_frozen = 1;
  }
  if ((sc = sphstab_scene_alloc(p, &st)) != NULL) {
    /* Stresses in units of rho c^2 (about K). */
    sig[0] = sx * sphstab_scene_density(sc);
    sig[4] = sy * sphstab_scene_density(sc);
    sig[1] = sig[3] = sxy * sphstab_scene_density(sc);
  }
  if (sc == NULL ||
      sphstab_material_from_stress_tensor(sc, sig, 1.0, &rho0, &K, p->deviatoric_prestress) !=
          SPHSTAB_OK) {
    sphstab_scene_free(sc);
    check_true(0, "plan the scene (%d)", st);
    return NULL;
  }
  p->rho0 = rho0;
  p->bulk_modulus = K;
  p->shear_modulus = 0.3 * K;
  p->dt = 0.1 * p->h; /* c = 1 */
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    check_true(0, "set the material");
    return NULL;
  }
  return sc;
}

/* scene_xy without the shear stress. */
static sphstab_scene *scene(sphstab_lattice l, int dim, double hdx, double sx, double sy, int as,
                            double alpha, sphstab_integrator ig, sphstab_params *p)
{
  return scene_xy(l, dim, hdx, sx, sy, 0.0, as, alpha, ig, p);
}

static void test_marginal(void)
{
  /* Before the fix the fastest rates of these scenes were, in c/dx
   * (leapfrog; alpha 1; KDK): 1.41e-8, 2.4e-16, 1.42e-8; 8.7e-8; 2.2e-7,
   * 6.5e-17; 8.1e-10, 1.5e-16 (BCC); 1.18e-7 (FCC). */
  static const struct {
    sphstab_lattice l;
    int dim;
    double hdx, s;
    int as;
  } cs[] = {
      {SPHSTAB_LATTICE_HEXAGONAL, 2, 1.0, -0.05, 0}, {SPHSTAB_LATTICE_HEXAGONAL, 2, 1.3, 0.05, 1},
      {SPHSTAB_LATTICE_HEXAGONAL, 2, 1.2, -0.05, 1}, {SPHSTAB_LATTICE_BCC, 3, 1.2, -0.05, 1},
      {SPHSTAB_LATTICE_FCC, 3, 1.2, 0.05, 1},
  };
  size_t i, v;
  test_begin("marginal solids (uniaxial stress, hexagonal, BCC, FCC): verdict MARGINAL and the "
             "fastest rate exactly 0, with and without viscosity, leapfrog and KDK");
  for (i = 0; i < sizeof cs / sizeof cs[0]; i++)
    for (v = 0; v < 3; v++) {
      /* v: 0 leapfrog, 1 leapfrog with alpha 1, 2 KDK (2D only: the
       * 3D searches take about a second each). */
      sphstab_params p;
      sphstab_verdict vd;
      double dtm, th[3], g;
      sphstab_scene *sc;
      if (v == 2 && cs[i].dim == 3)
        continue;
      sc = scene(cs[i].l, cs[i].dim, cs[i].hdx, cs[i].s, 0.0, cs[i].as, v == 1 ? 1.0 : 0.0,
                 v == 2 ? SPHSTAB_INTEGRATOR_KDK : SPHSTAB_INTEGRATOR_LEAPFROG, &p);
      if (sc == NULL)
        continue;
      check_int(sphstab_stability(sc, &vd, &dtm), SPHSTAB_OK, "stability");
      check_int((int)vd, SPHSTAB_MARGINAL, "case %zu/%zu: MARGINAL", i, v);
      check_true(dtm > p.dt, "case %zu/%zu: dt below dt_max (%g)", i, v, dtm);
      check_int(sphstab_max_growth_k(sc, th, &g), SPHSTAB_OK, "max_growth_k");
      check_true(g == 0.0, "case %zu/%zu: fastest rate %g == 0", i, v, g);
      sphstab_scene_free(sc);
    }
  {
    /* The mode the old search reported for the first case, the M point
     * (0, 2 pi / sqrt 3): rate, semi-discrete rate and factor - 1 were
     * 2.37e-8, 2.37e-8 and 2.4e-9; the oracle's S_eff has an exact zero
     * there. */
    sphstab_params p;
    sphstab_scene *sc = scene(SPHSTAB_LATTICE_HEXAGONAL, 2, 1.0, -0.05, 0.0, 0, 0.0,
                              SPHSTAB_INTEGRATOR_LEAPFROG, &p);
    double th[2] = {0.0, 2.0 * M_PI / sqrt(3.0)}, g, gs, f;
    long double tl[2] = {0.0L, 2.0L * 3.14159265358979323846264338327950288L / sqrtl(3.0L)};
    long double S[9], R[9], tr, det, disc, mu0, nrm;
    ond_scene o;
    if (sc != NULL) {
      check_int(sphstab_growth_rate_k(sc, th, &g), SPHSTAB_OK, "rate");
      check_int(sphstab_growth_semidiscrete_k(sc, th, &gs), SPHSTAB_OK, "semi");
      check_int(sphstab_growth_factor_k(sc, th, &f), SPHSTAB_OK, "factor");
      check_true(g == 0.0 && gs == 0.0 && f == 1.0,
                 "M point: rate %g, semi-discrete %g, factor - 1 %g, all 0", g, gs, f - 1.0);
      sphstab_scene_free(sc);
    }
    if (sc == NULL || !ond_init(&o, &p, OND_NLAT)) {
      check_true(0, "the oracle's scene");
    } else {
      osol_seff(&o, tl, (long double)p.shear_modulus, p.deviatoric_prestress, S, R);
      tr = S[0] + S[3];
      det = S[0] * S[3] - S[1] * S[2];
      disc = sqrtl(fabsl(tr * tr - 4 * det));
      /* The smaller root by the product with the larger (no cancellation). */
      mu0 = det / (0.5L * (tr + (tr > 0 ? disc : -disc)));
      nrm = sqrtl(S[0] * S[0] + S[1] * S[1] + S[2] * S[2] + S[3] * S[3]);
      check_true(fabsl(mu0) <= ORACLE_ZERO * nrm,
                 "the oracle's S_eff at the M point has a zero eigenvalue (%Lg of |S|)",
                 fabsl(mu0) / nrm);
      ond_free(&o);
    }
  }
  test_end();
}

/* The largest eigenvalue mu of the oracle's 2 x 2 S_eff at theta (real
 * eigenvalues: the caller's mode), and the leapfrog's |lambda| - 1 and
 * rate for mu and dt, in long double: lambda^2 - (2 + mu dt^2) lambda + 1
 * = 0, lambda - 1 = x + sqrt(x (x + 2)), x = mu dt^2 / 2. */
static long double oracle_mu(const sphstab_params *p, const long double *tl)
{
  ond_scene o;
  long double S[9], R[9], tr, det, disc;
  if (!ond_init(&o, p, OND_NLAT))
    return NAN;
  osol_seff(&o, tl, (long double)p->shear_modulus, p->deviatoric_prestress, S, R);
  ond_free(&o);
  tr = S[0] + S[3];
  det = S[0] * S[3] - S[1] * S[2];
  disc = sqrtl(tr * tr - 4 * det);
  /* The larger root without cancellation: tr < 0 here, so by the product. */
  return tr < 0 ? 2 * det / (tr - disc) : 0.5L * (tr + disc);
}

static void test_slow_growth(void)
{
  sphstab_params p;
  sphstab_scene *sc;
  double th[2] = {0.0, 2.0 * M_PI / sqrt(3.0)}, g, gs, f, gmax, thm[2];
  long double tl[2] = {0.0L, 2.0L * 3.14159265358979323846264338327950288L / sqrtl(3.0L)};
  long double mu, x, lm1, dt;
  sphstab_verdict v;
  test_begin("a slowly growing solid (|lambda| - 1 ~ 1e-6 per step) reports its rate: the "
             "leapfrog root of the long-double oracle's S_eff eigenvalue");
  /* The marginal hexagonal scene with a lateral tension of 1e-10 K. */
  sc = scene(SPHSTAB_LATTICE_HEXAGONAL, 2, 1.0, -0.05, 1e-10, 0, 0.0,
             SPHSTAB_INTEGRATOR_LEAPFROG, &p);
  if (sc == NULL) {
    test_end();
    return;
  }
  mu = oracle_mu(&p, tl);
  dt = (long double)p.dt;
  x = mu * dt * dt / 2;
  lm1 = x + sqrtl(x * (x + 2));
  check_true(mu > 0 && lm1 > 1e-7L && lm1 < 1e-5L, "the oracle's mode grows slowly: mu %Lg, "
             "|lambda| - 1 = %Lg", mu, lm1);
  check_int(sphstab_growth_rate_k(sc, th, &g), SPHSTAB_OK, "rate");
  check_int(sphstab_growth_semidiscrete_k(sc, th, &gs), SPHSTAB_OK, "semi");
  check_int(sphstab_growth_factor_k(sc, th, &f), SPHSTAB_OK, "factor");
  check_rel(g, (double)(log1pl(lm1) / dt), SLOW_TOL, "rate = ln(lambda) / dt of the oracle");
  check_rel(gs, (double)sqrtl(mu), SLOW_TOL, "semi-discrete rate = sqrt(mu)");
  check_rel(f - 1.0, (double)lm1, SLOW_TOL, "factor - 1 = lambda - 1");
  check_int(sphstab_stability(sc, &v, NULL), SPHSTAB_OK, "stability");
  check_int((int)v, SPHSTAB_UNSTABLE, "verdict UNSTABLE");
  check_int(sphstab_max_growth_k(sc, thm, &gmax), SPHSTAB_OK, "max_growth_k");
  check_true(gmax >= g * (1.0 - 1e-12), "the fastest rate %g >= the mode's %g", gmax, g);
  sphstab_scene_free(sc);
  test_end();
}

/* The criterion's oracle: the largest real part of the eigenvalues of
 * (c_T sigma0 / 4) T(K) over K = sum_i n_i b_i / 2 (n_i in {0, 1}, not
 * all 0), sigma0 = sigma I + S0; T(K) = 2 sum over the neighbours with
 * K.x_j an odd multiple of pi of H_j, in long double (as ond_criterion),
 * the eigenvalues by dgeev on its rounding; *scale the largest entry. */
static double tensor_criterion(const ond_scene *o, const double *S0, double *scale)
{
  long double b[3][3];
  double best = -HUGE_VAL;
  int nk = ond_reciprocal(o->L, b), mask, d = o->dim;
  *scale = 0.0;
  for (mask = 1; mask < (1 << nk); mask++) {
    long double T[9] = {0}, sig[9];
    double A[9], wr[3], wi[3];
    int j, a, c, e, i;
    for (j = 0; j < o->n; j++) {
      const ond_nb *nb = &o->nb[j];
      int par = 0;
      long double xh[3];
      for (i = 0; i < nk; i++)
        if ((mask >> i) & 1)
          par += nb->m[i];
      if ((par % 2 + 2) % 2 == 0)
        continue;
      for (a = 0; a < d; a++)
        xh[a] = nb->x[a] * o->dx / nb->r;
      for (a = 0; a < d; a++)
        for (c = 0; c < d; c++)
          T[a * d + c] += 2 * (nb->w2 * xh[a] * xh[c] +
                               nb->w1 / nb->r * ((a == c ? 1.0L : 0.0L) - xh[a] * xh[c]));
    }
    for (a = 0; a < d; a++)
      for (c = 0; c < d; c++)
        sig[a * d + c] = (long double)S0[3 * a + c] + (a == c ? o->sigma : 0);
    for (a = 0; a < d; a++)
      for (c = 0; c < d; c++) {
        long double sum = 0;
        for (e = 0; e < d; e++)
          sum += sig[a * d + e] * T[e * d + c];
        A[a * d + c] = (double)(o->cT * sum / 4);
        *scale = fmax(*scale, fabs(A[a * d + c]));
      }
    if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', d, A, d, wr, wi, NULL, 1, NULL, 1) != 0)
      return NAN;
    for (a = 0; a < d; a++)
      best = fmax(best, wr[a]);
  }
  return best;
}

static void test_criterion(void)
{
  static const sphstab_lattice lat[5] = {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL,
                                         SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC,
                                         SPHSTAB_LATTICE_FCC};
  /* Prestress: uniaxial tension along x and along (1, 2, 3), uniaxial
   * compression along (1, 1, 0), pure shear, biaxial tension normal to z
   * (in 2D normal to x); magnitudes in K. */
  static const struct {
    sphstab_prestress kind;
    double axis[3], s;
  } ps[5] = {{SPHSTAB_PRESTRESS_UNIAXIAL, {1, 0, 0}, 0.05},
             {SPHSTAB_PRESTRESS_UNIAXIAL, {1, 2, 3}, 0.031},
             {SPHSTAB_PRESTRESS_UNIAXIAL, {1, 1, 0}, -0.043},
             {SPHSTAB_PRESTRESS_SHEAR, {1, 0, 0}, 0.027},
             {SPHSTAB_PRESTRESS_BIAXIAL, {0, 0, 1}, 0.019}};
  int il, f, k, n = 0;
  test_begin("the 2D/3D tensor criterion = max Re eig (c_T sigma0 / 4) T(K) over the "
             "zone-boundary modes, T(K) in long double (5 lattices, 4 forms, 5 prestresses)");
  for (il = 0; il < 5; il++)
    for (f = 0; f < 4; f++)
      for (k = 0; k < 5; k++) {
        int dim = il < 2 ? 2 : 3, st;
        double ax[3] = {ps[k].axis[0], ps[k].axis[1], ps[k].axis[2]}, crit, want, scale;
        sphstab_params p = tc_params(dim, lat[il], sphstab_kernel_find("cubic"), 1.3,
                                     (k % 2 ? 0.013 : -0.007), 0.0, (sphstab_form)f,
                                     SPHSTAB_DENSITY_SUMMATION);
        sphstab_scene *sc;
        ond_scene o;
        if (dim == 2 && ps[k].kind == SPHSTAB_PRESTRESS_BIAXIAL)
          ax[0] = 1, ax[2] = 0;
        if (dim == 2)
          ax[2] = 0;
        p.shear_modulus = 0.3;
        if (sphstab_prestress_deviator(ps[k].kind, dim, ax, ps[k].s * p.bulk_modulus,
                                       p.deviatoric_prestress) != SPHSTAB_OK ||
            (sc = sphstab_scene_alloc(&p, &st)) == NULL) {
          check_true(0, "lattice %d form %d prestress %d: plan", il, f, k);
          continue;
        }
        check_int(sphstab_criterion(sc, &crit), SPHSTAB_OK, "criterion");
        if (!ond_init(&o, &p, OND_NLAT)) {
          check_true(0, "oracle");
        } else {
          want = tensor_criterion(&o, p.deviatoric_prestress, &scale);
          check_abs(crit, want, CRIT_TOL * scale, "lattice %d form %d prestress %d: criterion",
                    il, f, k);
          n += crit > 0.0;
          ond_free(&o);
        }
        sphstab_scene_free(sc);
      }
  check_true(n > 0 && n < 100, "both signs met (%d of 100 positive)", n);
  test_end();
}

/* max |lambda| of the amplification matrix and the largest real part of
 * the semi-discrete companion [[0, I], [S, -R]] at theta, by dgeev on the
 * library's matrices. */
static int oracle_roots(const sphstab_scene *sc, const double *th, double *lmax, double *wmax)
{
  double A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER];
  double R[4], S[4], C[16] = {0};
  size_t n, i, j;
  if (sphstab_amplification_k(sc, th, A, &n) != SPHSTAB_OK ||
      LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int)n, A, (lapack_int)n, re, im, NULL, 1,
                    NULL, 1) != 0 ||
      sphstab_rs_k(sc, th, R, S) != SPHSTAB_OK)
    return 0;
  *lmax = 0.0;
  for (i = 0; i < n; i++)
    *lmax = fmax(*lmax, hypot(re[i], im[i]));
  for (i = 0; i < 2; i++) {
    C[i * 4 + 2 + i] = 1.0;
    for (j = 0; j < 2; j++) {
      C[(2 + i) * 4 + j] = S[i * 2 + j];
      C[(2 + i) * 4 + 2 + j] = -R[i * 2 + j];
    }
  }
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', 4, C, 4, re, im, NULL, 1, NULL, 1) != 0)
    return 0;
  *wmax = -HUGE_VAL;
  for (i = 0; i < 4; i++)
    *wmax = fmax(*wmax, re[i]);
  return 1;
}

static void test_damped_flutter(void)
{
  double th[2] = {M_PI, 2.0 * M_PI * 7.0 / (4.0 * sqrt(3.0))}, x[3] = {1, 0, 0};
  int a;
  test_begin("damped flutter: the hexagonal flutter mode is unstable at alpha 0, stable at "
             "alpha 1 (verdict, rate; dgeev on its matrices), and the report says so");
  for (a = 0; a < 2; a++) {
    sphstab_params p = tc_params(2, SPHSTAB_LATTICE_HEXAGONAL, sphstab_kernel_find("cubic"), 1.3,
                                 -0.05 / 3.0, a ? 1.0 : 0.0, SPHSTAB_FORM_SYMMETRIC,
                                 SPHSTAB_DENSITY_SUMMATION);
    sphstab_scene *sc;
    sphstab_cell cell;
    double re[2], im[2], lmax, wmax, g;
    int fl, st;
    char buf[8192];
    size_t len;
    const char *failed;
    p.shear_modulus = 0.3 * p.bulk_modulus;
    sphstab_prestress_deviator(SPHSTAB_PRESTRESS_UNIAXIAL, 2, x, 0.05 * p.bulk_modulus,
                               p.deviatoric_prestress);
    if ((sc = sphstab_scene_alloc(&p, &st)) == NULL) {
      check_true(0, "plan %d", st);
      continue;
    }
    check_int(sphstab_stiffness_eigenvalues_k(sc, th, re, im, &fl), SPHSTAB_OK, "S_eff");
    check_true(fl == 1 && re[0] < 0.0 && re[1] < 0.0, "alpha %d: S_eff flutters (%g %+gi)", a,
               re[0], im[0]);
    check_int(sphstab_cell_eval(sc, th, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH, &cell),
              SPHSTAB_OK, "cell");
    check_int(sphstab_growth_rate_k(sc, th, &g), SPHSTAB_OK, "rate");
    if (!oracle_roots(sc, th, &lmax, &wmax)) {
      check_true(0, "dgeev");
    } else if (a == 0) {
      check_int((int)cell.verdict, SPHSTAB_CELL_UNSTABLE, "alpha 0: the mode is unstable");
      check_true(g > 0.02, "alpha 0: it grows (%g)", g);
      /* The flutter pair grows at 0.026 c/dx: |lambda| - 1 = 3.6e-3. */
      check_true(lmax > 1.001 && wmax > 0.02, "alpha 0: dgeev |lambda| %g > 1, Re omega %g > 0",
                 lmax, wmax);
    } else {
      check_int((int)cell.verdict, SPHSTAB_CELL_STABLE, "alpha 1: the mode is stable");
      check_true(cell.dt_max > p.dt, "alpha 1: dt %g within its limit %g", p.dt, cell.dt_max);
      check_true(g <= 0.0, "alpha 1: rate %g <= 0", g);
      /* 1e-7: the stress block's neutral roots 1, which dgeev may split
       * by sqrt(eps); the damped pair itself is at Re omega < 0. */
      check_true(lmax <= 1.0 + 1e-7 && wmax < 0.0,
                 "alpha 1: dgeev |lambda| %.17g <= 1, Re omega %g < 0", lmax, wmax);
      check_int(sphstab_report_mode(sc, th, buf, sizeof buf, &len, &failed), SPHSTAB_OK,
                "report");
      check_true(strstr(buf, "a flutter that the viscosity damps") != NULL &&
                     strstr(buf, "negative definite") == NULL,
                 "alpha 1: the report says the flutter is damped, not 'negative definite'");
    }
    sphstab_scene_free(sc);
  }
  test_end();
}

/* The damped positive stiffness: two modes of the square lattice (h/dx
 * 1.0 and 1.5) under a total stress with a shear part, where S_eff has
 * an eigenvalue with a positive real part (two real positive ones; a
 * complex pair with Re mu > 0) and the viscosity (alpha 1; 0.3) damps
 * the mode: the semi-discrete companion of the oracle's long-double S_eff
 * and R, by dgeev, has every real part below -MARGIN.  Found by a random
 * search over 900000 modes of 3000 2D solids (uniaxial to biaxial,
 * sheared, alpha 0.1 to 20), 15 such real-positive modes and 482 complex
 * ones; before the fix their one-mode verdict was UNSTABLE with dt_max
 * 0 while their rate was 0. */
static void test_damped_positive(void)
{
  /* Both margins: the oracle's values are 0.047, 0.05 and 0.008, 3e-4
   * (of |S| ~ 0.1); the library's matrices differ from it by a few eps
   * |S|, and MARGIN is 1e-5 of the nearest. */
  static const struct {
    double hdx, alpha, sx, sy, sxy, th[2];
    int pair;
  } cs[] = {{1.0, 1.0, 0.056, 0.036, -0.034, {-0.215, 2.8}, 0},
            {1.5, 0.3, 0.032, 0.052, -0.041, {0.77, 2.79}, 1}};
  const double MARGIN = 1e-5;
  size_t i, ig;
  test_begin("damped positive stiffness: S_eff with an eigenvalue of positive real part that "
             "the viscosity damps is stable (verdict, dt_max, rate; dgeev), every integrator");
  for (i = 0; i < sizeof cs / sizeof cs[0]; i++)
    for (ig = 0; ig < SPHSTAB_INTEGRATOR_COUNT; ig++) {
      sphstab_params p;
      sphstab_scene *sc = scene_xy(SPHSTAB_LATTICE_SQUARE, 2, cs[i].hdx, cs[i].sx, cs[i].sy,
                                   cs[i].sxy, 0, cs[i].alpha, (sphstab_integrator)ig, &p);
      long double tl[2] = {(long double)cs[i].th[0], (long double)cs[i].th[1]}, S[9], R[9], tr,
                  det, disc;
      double C[16] = {0}, re[4], im[4], w = -HUGE_VAL, A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER],
             rad, dtm, g;
      sphstab_cell cell;
      size_t n, a, b;
      ond_scene o;
      if (sc == NULL)
        continue;
      if (ig == 0) {
        /* The oracle: S_eff's eigenvalues in closed form, the companion
         * [[0, I], [S, -R]] by dgeev. */
        if (!ond_init(&o, &p, OND_NLAT)) {
          check_true(0, "the oracle's scene");
        } else {
          osol_seff(&o, tl, (long double)p.shear_modulus, p.deviatoric_prestress, S, R);
          ond_free(&o);
          tr = S[0] + S[3];
          det = S[0] * S[3] - S[1] * S[2];
          disc = tr * tr - 4 * det;
          if (cs[i].pair)
            check_true(disc < 0 && tr / 2 > MARGIN,
                       "case %zu: S_eff has a pair with Re mu %Lg > 0 (disc %Lg)", i, tr / 2, disc);
          else
            check_true(disc > 0 && tr > 0 && det > 0 && (tr - sqrtl(disc)) / 2 > MARGIN,
                       "case %zu: S_eff has two real positive eigenvalues (%Lg, %Lg)", i,
                       (tr - sqrtl(disc)) / 2, (tr + sqrtl(disc)) / 2);
          for (a = 0; a < 2; a++) {
            C[a * 4 + 2 + a] = 1.0;
            for (b = 0; b < 2; b++) {
              C[(2 + a) * 4 + b] = (double)S[a * 2 + b];
              C[(2 + a) * 4 + 2 + b] = -(double)R[a * 2 + b];
            }
          }
          if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', 4, C, 4, re, im, NULL, 1, NULL, 1) != 0)
            check_true(0, "dgeev");
          for (a = 0; a < 4; a++)
            w = fmax(w, re[a]);
          check_true(w < -MARGIN, "case %zu: the oracle's companion decays (Re omega %g)", i, w);
        }
      }
      check_int(sphstab_cell_eval(sc, cs[i].th, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH, &cell),
                SPHSTAB_OK, "cell");
      check_int(sphstab_growth_rate_k(sc, cs[i].th, &g), SPHSTAB_OK, "rate");
      check_true(cell.scene_verdict == SPHSTAB_STABLE && cell.verdict == SPHSTAB_CELL_STABLE &&
                     cell.dt_max > p.dt && g <= 0.0,
                 "case %zu, integrator %zu: verdict %d/%d (stable), dt_max %g > dt %g, rate %g <= 0",
                 i, ig, (int)cell.scene_verdict, (int)cell.verdict, cell.dt_max, p.dt, g);
      if (ig == 0) {
        char buf[8192];
        size_t len;
        const char *failed;
        check_int(sphstab_report_mode(sc, cs[i].th, buf, sizeof buf, &len, &failed), SPHSTAB_OK,
                  "report");
        check_true(strstr(buf, "mode_verdict: stable") != NULL &&
                       strstr(buf, "viscosity damps") != NULL &&
                       strstr(buf, "negative real parts") == NULL,
                   "case %zu: the report says stable, damped, not 'negative real parts'", i);
      }
      /* dt_max: bounded at 0.999 of it, growing at 1.02 (1e-7: the
       * stress block's neutral roots 1, which dgeev may split by
       * sqrt(eps); measured growth at 1.02 dt_max 0.026 to 0.04). */
      dtm = cell.dt_max;
      for (a = 0; a < 2 && dtm > 0.0 && dtm < HUGE_VAL; a++) {
        p.dt = (a == 0 ? 0.999 : 1.02) * dtm;
        if (sphstab_scene_set_params(sc, &p) != SPHSTAB_OK ||
            sphstab_amplification_k(sc, cs[i].th, A, &n) != SPHSTAB_OK) {
          check_true(0, "the amplification matrix at %g dt_max", p.dt / dtm);
          continue;
        }
        rad = tc_spectral_radius(A, (int)n);
        check_true(a == 0 ? rad <= 1.0 + 1e-7 : rad > 1.0 + 1e-3,
                   "case %zu, integrator %zu: |lambda| %.12g at %g dt_max", i, ig, rad,
                   p.dt / dtm);
      }
      sphstab_scene_free(sc);
    }
  test_end();
}

int main(int argc, char **argv)
{
  (void)check_tier(argc, argv);
  test_marginal();
  test_slow_growth();
  test_criterion();
  test_damped_flutter();
  test_damped_positive();
  return check_summary();
}
