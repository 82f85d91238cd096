/* test_viscous_flutter.c: the one-mode verdict of viscous elastic solids whose S_eff is not symmetric against dgeevx on the semi-discrete companion: unstable iff a root grows beyond the oracle's error, marginal only at a zero root, including flutter that grows or decays at 1e-7 to 4e-6 c/dx. */
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cases.h"
#include "check.h"
#include "oracle_eig.h"

/*
 * Scenes: the five lattices of cases.h, a kernel of the table, h/dx 1 ..
 * 1.8 (2D) or 1 .. 1.35 (3D), a form of four, summation density, a
 * volume strain of +- 10^(-3 .. -1.3), G = (0.1 .. 1) K and a deviatoric
 * prestress (uniaxial, biaxial or pure shear along a random direction, of
 * +- 10^(-2.5 .. -1.3) rho c^2; on the square and cubic lattices, three
 * draws in ten, the whole stress uniaxial along x instead), alpha =
 * 10^(-2 .. 0), the leapfrog, KDK, PEC or EPEC.  The verdict of one mode
 * is that of a map cell at theta (sphstab_cell_eval's scene_verdict: the
 * sign of the mode's growth for every dt, the semi-discrete system's
 * whatever the integrator).
 *
 * The oracle reads only sphstab_rs_k's R and S and solves the companion
 * C = [[0, I], [S, -R]] here with LAPACKE_dgeevx, which returns each
 * eigenvalue's reciprocal condition number rcond_i (|y^H x| / |x| |y|):
 * a perturbation E of C moves the root omega_i by at most about
 * |E| / rcond_i.  Its error bound, per root,
 *
 *   tol_i = (S_TOL |S|_scene + 64 n eps |C|_F) / rcond_i,
 *
 * has two parts: dgeevx's backward error (64 n eps |C|, n = 2 dim, the
 * library's own solver margin), and the rounding of the lattice sums S
 * is made of, which moves the roots the verdict may call 0.  That
 * rounding scales with the sums' terms, not with S at this mode (near the
 * zone corner they cancel to 1e-5 of them), so it is taken of |S|_scene,
 * the largest |S|_F over the scene's drawn modes and (pi, .., pi):
 * S_TOL 1e-8, which covers the library's round-off bound of S on these
 * scenes except for its phase terms near the zone corner (below).  A root
 * with Re omega > tol_i grows; one with |omega| <= tol_i is a zero root
 * (the neutral double root lambda = 1 of a marginal mode).  The checks:
 *
 *   - growth beyond its tolerance somewhere => UNSTABLE;
 *   - UNSTABLE => the largest Re omega_i + tol_i > 0;
 *   - MARGINAL => a zero root, or an eigenvalue of S within M_TOL of
 *     |S|_scene of 0: the verdict's other rule, an eigenvalue of M within
 *     its round-off bound is 0, whose bound (lib/analysis/solid.c)
 *     reaches 2.3e-9 of |S|_scene at some modes near the zone corner
 *     (measured over the --full sweep; 2.3e-6 before the products of two
 *     sums were bounded through |t|); M_TOL 1e-8 is four times that (it
 *     was 1e-5: the old bound called two decaying modes of the sweep
 *     marginal, difference form near a zone corner, a cubic Gaussian and
 *     a BCC quintic solid decaying at 2.7e-8 and 1.75e-8 c/dx, whose S_eff
 *     tests/oracle_solid.h's long double gives to 4e-21 of the library's);
 *   - a zero root within 1e-3 tol_i and within 1e-2 of the same bound
 *     taken of this mode's |S| instead of |S|_scene (the oracle's
 *     arithmetic alone) where nothing grows => MARGINAL, and so at the
 *     modes (pi, 0, 0), (0, pi, 0) and (pi, pi, 0) of a rank-one stress
 *     (t = 0 there, so S_eff has an exact 0 eigenvalue).  The second
 *     condition: where S itself is 1e-11 of |S|_scene (near a zone corner
 *     with a form of c_T = 0 or zero stress, S_eff = O(|t|^2)) its
 *     eigenvalues are not the rounding of the scene's sums (a BCC mode of
 *     the --full sweep, eigenvalues -2.3e-12 .. -9.0e-12 with |S|_scene
 *     0.69: tests/oracle_solid.h's long-double S_eff is within 2e-23 of
 *     the library's, and the mode decays); the zone-boundary zero roots
 *     are within 3.3e-3 of it.
 *
 * Random modes alone rarely come near a growth rate of 0 (17 slow
 * flutters in 300000 random solid modes), so each scene also takes the
 * flutter modes (a pair of S's eigenvalues off the real axis beyond 1e-6
 * |S|, by dgeev) whose oracle rate changes sign between alpha 0.01 and 1,
 * and bisects alpha (in its logarithm, on the oracle's rate alone) to a
 * slow flutter, growing at SLOW_LO .. SLOW_HI c/dx, and to a slowly
 * damped one, decaying at those rates: the window of the defect (such
 * growth called marginal: the verdict compared the square of the rate
 * with M's round-off bound).  The checks above apply to both; a case
 * where the oracle decides (growth beyond tol_i, or a decay with no zero
 * root) is counted, and at least 10 of each must be found.
 *
 * Tiers: make test draws 500 scenes (4000 random modes, about 0.3 s),
 * --full 40000 (320000 modes, about 25 s; make check-deep), the quick
 * tier 40.
 */

#define S_TOL 1e-8
#define M_TOL 1e-8
#define SLOW_LO 1e-7
#define SLOW_HI 4e-6

static int tier;

typedef struct {
  double g;    /* the largest Re omega */
  double gtol; /* the largest Re omega_i - tol_i (> 0: growth beyond the error) */
  double gup;  /* the largest Re omega_i + tol_i */
  int zero;    /* a root with |omega_i| <= tol_i */
  int exact;   /* a root within 1e-3 tol_i and 1e-2 of it at this mode's |S|: 0 but for the
                  oracle's own arithmetic */
  int flutter; /* S has a pair off the real axis beyond 1e-6 |S| */
  int szero;   /* S has an eigenvalue within M_TOL of the scene's |S| of 0 */
} oracle;

static int oracle_semi(const sphstab_scene *sc, const double *theta, double sscale, oracle *o)
{
  double R[9], S[9], c[36], wr[6], wi[6], vl[36], vr[36], scl[6], rce[6], rcv[6], abnrm;
  double sr[3], si[3], s2, r2, c2 = 0.0, ns, nc;
  lapack_int ilo, ihi;
  int d = (int)sphstab_scene_dim(sc), n, i;
  if (eo_companion(sc, theta, c, &n, S, R, &s2, &r2) != 0)
    return -1;
  for (i = 0; i < n * n; i++)
    c2 += c[i] * c[i];
  ns = sqrt(s2);
  nc = sqrt(c2);
  if (LAPACKE_dgeevx(LAPACK_ROW_MAJOR, 'N', 'V', 'V', 'E', n, c, n, wr, wi, vl, n, vr, n, &ilo,
                     &ihi, scl, &abnrm, rce, rcv) != 0)
    return -1;
  o->g = o->gtol = o->gup = -HUGE_VAL;
  o->zero = o->exact = 0;
  for (i = 0; i < n; i++) {
    double tol = (S_TOL * fmax(ns, sscale) + 64.0 * n * DBL_EPSILON * nc) / rce[i];
    o->g = fmax(o->g, wr[i]);
    o->gtol = fmax(o->gtol, wr[i] - tol);
    o->gup = fmax(o->gup, wr[i] + tol);
    o->zero |= hypot(wr[i], wi[i]) <= tol;
    o->exact |= hypot(wr[i], wi[i]) <= 1e-3 * tol &&
                hypot(wr[i], wi[i]) <= 1e-2 * (S_TOL * ns + 64.0 * n * DBL_EPSILON * nc) / rce[i];
  }
  memcpy(c, S, sizeof S);
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', d, c, d, sr, si, NULL, 1, NULL, 1) != 0)
    return -1;
  o->flutter = o->szero = 0;
  for (i = 0; i < d; i++) {
    o->flutter |= fabs(si[i]) > 1e-6 * ns;
    o->szero |= hypot(sr[i], si[i]) <= M_TOL * fmax(ns, sscale);
  }
  return 0;
}

static const char *verdict_name(sphstab_verdict v)
{
  return v == SPHSTAB_UNSTABLE ? "unstable" : v == SPHSTAB_MARGINAL ? "marginal" : "stable";
}

/* The one-mode verdict at theta (SPHSTAB_VERDICT_COUNT on failure). */
static sphstab_verdict cell_verdict_of(const sphstab_scene *sc, const double *theta)
{
  sphstab_cell cell;
  if (sphstab_cell_eval(sc, theta, SPHSTAB_CELL_VERDICT, &cell) != SPHSTAB_OK)
    return SPHSTAB_VERDICT_COUNT;
  return cell.scene_verdict;
}

/* The checks above on the mode theta of sc (parameters p); the oracle in *o (0), or -1
 * when a call failed (a failed check). */
static int check_mode(const sphstab_scene *sc, const sphstab_params *p, const double *theta,
                      double sscale, const char *what, oracle *o)
{
  sphstab_cell cell;
  double u = sphstab_scene_sound_speed(sc) / p->dx;
  int st;
  if (oracle_semi(sc, theta, sscale, o) != 0) {
    check_true(0, "%s: the oracle", what);
    return -1;
  }
  st = sphstab_cell_eval(sc, theta, SPHSTAB_CELL_VERDICT, &cell);
  check_int(st, SPHSTAB_OK, "%s: sphstab_cell_eval", what);
  if (st != SPHSTAB_OK)
    return -1;
  if (o->gtol > 0.0)
    check_true(cell.scene_verdict == SPHSTAB_UNSTABLE,
               "%s: grows at %.3g c/dx beyond the oracle's error, verdict %s", what, o->g / u,
               verdict_name(cell.scene_verdict));
  if (cell.scene_verdict == SPHSTAB_UNSTABLE)
    check_true(o->gup > 0.0, "%s: unstable, the oracle's rate %.3g c/dx", what, o->g / u);
  if (cell.scene_verdict == SPHSTAB_MARGINAL)
    check_true(o->zero || o->szero, "%s: marginal without a zero root (rate %.3g c/dx)", what,
               o->g / u);
  if (o->exact && !(o->gtol > 0.0))
    check_true(cell.scene_verdict == SPHSTAB_MARGINAL, "%s: a zero root, verdict %s", what,
               verdict_name(cell.scene_verdict));
  return 0;
}

/* A random viscous solid of the kinds above into *p (what: its
 * description, room for 240); NULL when it cannot be planned. */
static sphstab_scene *draw(unsigned long long *rng, sphstab_params *p, char *what, int *total)
{
  static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                       SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
  static const sphstab_prestress kinds[] = {SPHSTAB_PRESTRESS_UNIAXIAL, SPHSTAB_PRESTRESS_BIAXIAL,
                                            SPHSTAB_PRESTRESS_SHEAR};
  static const char *ig_names[] = {"leapfrog", "kdk", "pec", "epec"};
  const tc_lattice *L = &tc_lattices[(size_t)(tc_random(rng) * (double)TC_NLAT) % TC_NLAT];
  const sphstab_kernel *k =
      sphstab_kernel_get((size_t)(tc_random(rng) * (double)sphstab_kernel_count()));
  double hdx = L->dim == 3 ? 1.0 + 0.35 * tc_random(rng) : 1.0 + 0.8 * tc_random(rng);
  double strain = (tc_random(rng) < 0.5 ? -1.0 : 1.0) * pow(10.0, -3.0 + 1.7 * tc_random(rng));
  double alpha = pow(10.0, -2.0 + 2.0 * tc_random(rng)), n[3] = {0, 0, 0}, n2, s, rc2;
  sphstab_form f = forms[(size_t)(4 * tc_random(rng)) % 4];
  int kind = (int)(3 * tc_random(rng)) % 3, ig = (int)(4 * tc_random(rng)) % 4, a, st;
  *total =
      (L->l == SPHSTAB_LATTICE_SQUARE || L->l == SPHSTAB_LATTICE_CUBIC) && tc_random(rng) < 0.3;
  sphstab_scene *sc;
  tc_base(p, k, L->dim, L->l, hdx, alpha, f, SPHSTAB_DENSITY_SUMMATION);
  p->integrator = (sphstab_integrator)ig;
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
    return NULL;
  tc_strain(p, sphstab_scene_density(sc), strain);
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK)
    goto fail;
  do {
    n2 = 0.0;
    for (a = 0; a < L->dim; a++) {
      n[a] = 2.0 * tc_random(rng) - 1.0;
      n2 += n[a] * n[a];
    }
  } while (n2 < 0.05 || n2 > 1.0);
  for (a = 0; a < L->dim; a++)
    n[a] /= sqrt(n2);
  rc2 = sphstab_scene_density(sc) * pow(sphstab_scene_sound_speed(sc), 2);
  s = (tc_random(rng) < 0.5 ? -1.0 : 1.0) * pow(10.0, -2.5 + 1.2 * tc_random(rng));
  if (sphstab_prestress_deviator(kinds[kind], L->dim, n, s * rc2, p->deviatoric_prestress) !=
      SPHSTAB_OK)
    goto fail;
  if (*total) {
    /* The whole stress s e_x e_x: rank one, so that S_eff has an exact 0
     * eigenvalue at the modes where t = 0 (a zero root, marginal). */
    double sig[9] = {0}, rho0, K;
    sig[0] = s * rc2;
    if (sphstab_material_from_stress_tensor(sc, sig, sphstab_scene_sound_speed(sc), &rho0, &K,
                                            p->deviatoric_prestress) != SPHSTAB_OK)
      goto fail;
    p->rho0 = rho0;
    p->bulk_modulus = K;
  }
  p->shear_modulus = (0.1 + 0.9 * tc_random(rng)) * p->bulk_modulus;
  p->dt = (0.05 + 0.4 * tc_random(rng)) * p->dx / sphstab_scene_sound_speed(sc);
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK)
    goto fail;
  snprintf(what, 240,
           "%s %s h/dx %.4g form %d strain %.3g G/K %.3g %s %.3g n (%.3f %.3f %.3f) "
           "alpha %.4g %s",
           L->name, sphstab_kernel_name(k), hdx, (int)f, strain, p->shear_modulus / p->bulk_modulus,
           *total      ? "total uniaxial x"
           : kind == 0 ? "uniaxial"
           : kind == 1 ? "biaxial"
                       : "shear",
           s, n[0], n[1], n[2], alpha, ig_names[ig]);
  return sc;
fail:
  sphstab_scene_free(sc);
  return NULL;
}

/* The oracle's largest Re omega at theta with alpha (set on sc and p);
 * NAN when a call fails. */
static double rate_at(sphstab_scene *sc, sphstab_params *p, const double *theta, double alpha)
{
  oracle o;
  p->alpha = alpha;
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK || oracle_semi(sc, theta, 0.0, &o) != 0)
    return NAN;
  return o.g;
}

/* Bisect ln alpha in [lo, hi] (the oracle's rate positive at lo, negative
 * at hi) to a rate of sign sg (+-1) in SLOW_LO .. SLOW_HI c/dx (u: c/dx)
 * and check the verdict there; 1 when found. */
static int slow_case(sphstab_scene *sc, sphstab_params *p, const double *theta, double lo,
                     double hi, int sg, double u, double sscale, const char *what, long *found)
{
  char buf[400];
  oracle o;
  int it;
  for (it = 0; it < 200; it++) {
    double mid = sqrt(lo * hi), g = rate_at(sc, p, theta, mid) / u;
    if (!(g == g))
      return 0;
    if (sg * g >= SLOW_LO && sg * g <= SLOW_HI) {
      snprintf(buf, sizeof buf, "%s alpha %.17g theta (%.17g %.17g %.17g) slow %s", what, mid,
               theta[0], theta[1], p->dim == 3 ? theta[2] : 0.0, sg > 0 ? "growth" : "decay");
      /* A case where the oracle decides (a rate beyond its error, or a
       * decay without a zero root) counts as found. */
      if (check_mode(sc, p, theta, sscale, buf, &o) == 0 &&
          (sg > 0 ? o.gtol > 0.0 : !o.zero && o.gup < 0.0))
        (*found)++;
      return 1;
    }
    if (g > 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return 0;
}

static void test_random(void)
{
  unsigned long long rng = 0x5f1a77e2c0ffee11ULL;
  long nscene = tier == CHECK_FULL ? 40000 : tier == CHECK_QUICK ? 40 : 500, ns, im;
  const long nmode = 8;
  long found[2] = {0, 0}, modes = 0, nzero = 0;
  test_begin("viscous solids: one-mode verdicts against dgeevx, slow flutter included");
  for (ns = 0; ns < nscene; ns++) {
    sphstab_params p;
    char what[240], buf[400];
    int total;
    sphstab_scene *sc = draw(&rng, &p, what, &total);
    double alpha0, u, sscale, thetas[9][3];
    if (sc == NULL)
      continue;
    alpha0 = p.alpha;
    u = sphstab_scene_sound_speed(sc) / p.dx;
    sscale = 0.0;
    for (im = 0; im <= nmode; im++) {
      double R[9], S[9], s2 = 0.0;
      int a;
      for (a = 0; a < 3; a++)
        thetas[im][a] = a >= p.dim    ? 0.0
                        : im == nmode ? M_PI
                                      : M_PI * (2.0 * tc_random(&rng) - 1.0);
      if (sphstab_rs_k(sc, thetas[im], R, S) == SPHSTAB_OK)
        for (a = 0; a < p.dim * p.dim; a++)
          s2 += S[a] * S[a];
      sscale = fmax(sscale, sqrt(s2));
    }
    for (im = 0; im < nmode; im++) {
      const double *theta = thetas[im];
      oracle o;
      p.alpha = alpha0;
      if (sphstab_scene_set_params(sc, &p) != SPHSTAB_OK)
        break;
      snprintf(buf, sizeof buf, "%s theta (%.17g %.17g %.17g)", what, theta[0], theta[1], theta[2]);
      if (check_mode(sc, &p, theta, sscale, buf, &o) != 0)
        continue;
      modes++;
      if (o.flutter) {
        double glo = rate_at(sc, &p, theta, 0.01), ghi = rate_at(sc, &p, theta, 1.0);
        if (glo > 0.0 && ghi < 0.0) {
          slow_case(sc, &p, theta, 0.01, 1.0, 1, u, sscale, what, &found[0]);
          slow_case(sc, &p, theta, 0.01, 1.0, -1, u, sscale, what, &found[1]);
        }
      }
    }
    for (im = 0; total && im < 3; im++) {
      /* (pi, 0, 0), (0, pi, 0), (pi, pi, 0): t = 0 on the square and cubic lattices. */
      double theta[3] = {im != 1 ? M_PI : 0.0, im != 0 ? M_PI : 0.0, 0.0};
      oracle o;
      p.alpha = alpha0;
      if (sphstab_scene_set_params(sc, &p) != SPHSTAB_OK)
        break;
      snprintf(buf, sizeof buf, "%s zone boundary %ld", what, im);
      if (check_mode(sc, &p, theta, sscale, buf, &o) == 0) {
        check_true(o.zero, "%s: the oracle's zero root", buf);
        if (!(o.gtol > 0.0)) /* (where nothing else grows: tension can) */
          check_true(cell_verdict_of(sc, theta) == SPHSTAB_MARGINAL, "%s: marginal, not %s", buf,
                     verdict_name(cell_verdict_of(sc, theta)));
        nzero++;
      }
    }
    sphstab_scene_free(sc);
  }
  printf("# %ld zone-boundary modes of a rank-one stress\n", nzero);
  printf("# %ld random modes, %ld slow growing and %ld slow decaying flutters\n", modes, found[0],
         found[1]);
  check_true(found[0] >= (tier == CHECK_QUICK ? 1 : 10) &&
                 found[1] >= (tier == CHECK_QUICK ? 1 : 10),
             "slow flutters found (%ld growing, %ld decaying)", found[0], found[1]);
  test_end();
}

int main(int argc, char **argv)
{
  tier = check_tier(argc, argv);
  test_random();
  return check_summary();
}
