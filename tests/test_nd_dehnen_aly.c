/* test_nd_dehnen_aly.c: Dehnen & Aly (2012)'s pairing instability on the FCC lattice, library against the ND oracle. */
#include <float.h>
#include <stdlib.h>

#include "check.h"
#include "oracle_nd.h"
#include "sphstab.h"

/*
 * Dehnen & Aly (2012, MNRAS 425, 1068), section 5: a gas on the FCC
 * lattice, summation density, symmetric form, fixed h, P/(rho c^2) = 3/5
 * (P = rho^(5/3)).  With the project's sigma = -K (1 - rho0/rho) and
 * c^2 = K rho0/rho^2, P/(rho c^2) = -sigma/(rho c^2) = rho/rho0 - 1, so
 * rho0 = rho/1.6 gives the same sigma/(rho c^2), and the linear analysis
 * sees only sigma and c (THEORY-ND section 3, "gas check").
 *
 * Their kernel width h_DA is twice the standard deviation of the kernel
 * (sphstab_h_from_dehnen_aly converts, checked here against the oracle's own
 * second moment by quadrature), their neighbour number
 * N_H = (4 pi/3) sqrt(2) (H/d_nn)^3 with H = kappa h the support radius
 * and d_nn = dx the nearest-neighbour distance.
 *
 * The scan (THEORY-ND section 7): h_DA/d_nn from 0.9 to 3 in steps of
 * 0.025, |k| d_nn from 0.1 to 6 on a log grid (64 points), along (111),
 * (110), (100), where k is an eigenvector of S (symmetry lines) and the
 * longitudinal omega^2 = -khat.S.khat.  The onset is the smallest h_DA at
 * which some omega_L^2 < 0 (below -1e-10 c^2 k^2: C4's minimum is +1e-6).
 *
 * What is tested (exact statements of the linear analysis, which do not
 * depend on how coarse the scan is): Wendland C4 and C6 stable at every
 * scanned point; the cubic, quartic and quintic B-splines unstable at large
 * h (at h_DA/d_nn = 3); the library's omega_L^2 equal to the oracle's (1e-9
 * of c^2 k^2) with the same sign wherever it is not within 1e-10 of 0, and
 * the same onsets; the library's and the oracle's unstable sets equal to
 * the reference scan's (THEORY-ND section 7), point for point.  The onsets
 * are printed beside Dehnen & Aly's numbers.
 *
 * Tiers: --full (make check-deep) evaluates the oracle at every point of
 * the scan (16 s, nearly all in its long-double sums over up to 1700
 * neighbours); make test evaluates the library at every point and the
 * oracle on every eighth h_DA (and the last), so that the library's
 * unstable set, onsets and extremes are held against the reference scan
 * everywhere and against the oracle on an eighth of the scan.
 */

#define NH 85
#define NK 64
#define NKER 6

static const char *kernels[NKER] = {"cubic", "quartic", "quintic",
                                    "wendland-c2", "wendland-c4", "wendland-c6"};
/* THEORY-ND section 7: the reference onsets (h_DA/d_nn, N_H) and D&A's
 * text; 0 where there is none. */
static const double ref_onset[NKER] = {1.2, 1.125, 1.525, 0.925, 0, 0};
/* the same as index ranges of the h_DA grid 0.9 + 0.025 i (-1: none) */
static const int ref_idx[NKER][4] = {{1, 2, 12, 84}, {9, 20, 36, 84}, {25, 84, -1, -1},
                                     {1, 3, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}};
static const char *ref_ranges[NKER] = {"[1.2, 3], island 0.925-0.95", "[1.125, 1.4], [1.8, 3]",
                                       "from 1.525", "0.925-0.975 only", "none", "none"};
static const char *da_text[NKER] = {"pairs beyond N_H ~ 55 (main onset 1.20, island 0.925-0.95)",
                                    "~67", "~190", "small island near N_H 40", "stable",
                                    "stable"};

/* sigma^2 = (1/3) int |x|^2 W d^3x of the oracle's 3D kernel at h = 1, by
 * 10-point Gauss-Legendre on 300 panels ending on the knots: exact for the
 * polynomial pieces, to long-double round-off. */
static long double oracle_sigma2(const ond_kernel *k)
{
  static const long double x5[5] = {0.1488743389816312108848260011297200L,
                                    0.4333953941292471907992659431657842L,
                                    0.6794095682990244062343273651148736L,
                                    0.8650633666889845107320966884234930L,
                                    0.9739065285171717200779640120844521L};
  static const long double w5[5] = {0.2955242247147528701738929946513383L,
                                    0.2692667193099963550912269215694694L,
                                    0.2190863625159820439955349342281632L,
                                    0.1494513491505805931457763396576973L,
                                    0.0666713443086881375935688098933318L};
  long double sum = 0, hp = k->kappa / 300;
  int i, j, sg;
  for (i = 0; i < 300; i++)
    for (j = 0; j < 5; j++)
      for (sg = -1; sg <= 1; sg += 2) {
        long double q = hp * ((long double)i + 0.5L + 0.5L * (long double)sg * x5[j]), f[3];
        ond_f(k, 3, q, f);
        sum += 0.5L * hp * w5[j] * f[0] * q * q * q * q;
      }
  return 4 * OND_PI * ond_norm(k, 3) * sum / 3;
}

static const double dirs[3][3] = {{0.57735026918962576, 0.57735026918962576, 0.57735026918962576},
                                  {0.70710678118654752, 0.70710678118654752, 0},
                                  {1, 0, 0}};

/* omega_L^2/(c^2 k^2) at |k| d_nn = kk along direction dd: oracle */
static long double oracle_ratio(const ond_scene *o, int dd, double kk)
{
  long double th[3], R[9], S[9], sl = 0;
  int a, b;
  for (a = 0; a < 3; a++)
    th[a] = (long double)kk * (long double)dirs[dd][a];
  ond_rs(o, th, R, S, NULL);
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      sl += (long double)dirs[dd][a] * S[a * 3 + b] * (long double)dirs[dd][b];
  return -sl / (o->c * o->c * (long double)(kk * kk) / (o->dx * o->dx));
}

/* the same from the library's S; 0 and *ok = 0 on failure */
static double library_ratio(const sphstab_scene *sc, double dx, int dd, double kk, int *ok)
{
  double th[3], r[9], s[9], sl = 0, c = sphstab_scene_sound_speed(sc);
  int a, b;
  for (a = 0; a < 3; a++)
    th[a] = kk * dirs[dd][a];
  if (sphstab_rs_k(sc, th, r, s) != SPHSTAB_OK) {
    *ok = 0;
    return 0;
  }
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      sl += dirs[dd][a] * s[a * 3 + b] * dirs[dd][b];
  return -sl / (c * c * kk * kk / (dx * dx));
}

static double n_h(double kappa, double h_over_dnn)
{
  double H = kappa * h_over_dnn;
  return 4.0 * M_PI / 3.0 * sqrt(2.0) * H * H * H;
}

int main(int argc, char **argv)
{
  double onset_o[NKER], onset_l[NKER], minratio_o[NKER], top_o[NKER], minratio_l[NKER], top_l[NKER];
  int unst_o[NKER][NH], unst_l[NKER][NH], with_o[NH];
  int lib_ok_all = 1, ik, full = check_tier(argc, argv) == CHECK_FULL;
  for (ik = 0; ik < NH; ik++)
    with_o[ik] = full || ik % 8 == 0 || ik == NH - 1;

  test_begin("Dehnen & Aly: sphstab_h_from_dehnen_aly(dim 3) = the oracle's 2 sigma_W (1e-10), the reference ratios");
  {
    static const double ref[NKER] = {1.0954, 1.2383, 1.3663, 1.0328, 0.9058, 0.8165};
    for (ik = 0; ik < NKER; ik++) {
      const sphstab_kernel *k = sphstab_kernel_find(kernels[ik]);
      const ond_kernel *ok = ond_kernel_of(k);
      double h = sphstab_h_from_dehnen_aly(k, 3, 1.0); /* our h for h_DA = 1 */
      long double ratio = 2 * sqrtl(oracle_sigma2(ok)); /* h_DA/h */
      /* the library integrates by quadrature to ~1e-12: tolerance 1e-10 */
      check_rel(1.0 / h, (double)ratio, 1e-10, "%s h_DA/h", kernels[ik]);
      check_abs((double)ratio, ref[ik], 0.6e-4, "%s: the reference's 4 digits", kernels[ik]);
    }
  }
  test_end();

  for (ik = 0; ik < NKER; ik++) {
    const sphstab_kernel *k = sphstab_kernel_find(kernels[ik]);
    int ih, ok_lib = 1, nbad_sign = 0;
    double worst = 0;
    onset_o[ik] = onset_l[ik] = 0;
    minratio_o[ik] = minratio_l[ik] = HUGE_VAL;
    top_o[ik] = top_l[ik] = 0;
    for (ih = 0; ih < NH; ih++) {
      double hda = 0.9 + 0.025 * ih, h = sphstab_h_from_dehnen_aly(k, 3, hda);
      sphstab_params p;
      sphstab_scene *sc;
      ond_scene o;
      int st, dd, ik2, uo = 0, ul = 0;
      double ptop = HUGE_VAL, ptop_l = HUGE_VAL;
      sphstab_params_init(&p);
      p.dim = 3;
      p.lattice = SPHSTAB_LATTICE_FCC;
      p.kernel = k;
      p.dx = 1.0;
      p.h = h;
      p.mass = 1.0;
      p.bulk_modulus = 1.0;
      p.rho0 = 1.0;
      p.alpha = 0.0;
      p.form = SPHSTAB_FORM_SYMMETRIC;
      p.density = SPHSTAB_DENSITY_SUMMATION;
      if (!ond_init(&o, &p, OND_NLAT))
        continue;
      ond_set_material(&o, o.rho / 1.6L, o.K); /* P/(rho c^2) = 3/5 */
      p.rho0 = (double)o.rho0;
      ond_set_material(&o, (long double)p.rho0, o.K);
      sc = sphstab_scene_alloc(&p, &st);
      if (sc == NULL)
        ok_lib = 0;
      for (dd = 0; dd < 3; dd++)
        for (ik2 = 0; ik2 < NK; ik2++) {
          double kk = 0.1 * pow(60.0, ik2 / (double)(NK - 1)); /* 0.1 .. 6 */
          long double ro = with_o[ih] ? oracle_ratio(&o, dd, kk) : 0;
          if (with_o[ih]) {
            if ((double)ro < minratio_o[ik])
              minratio_o[ik] = (double)ro;
            if (ro < -1e-10L)
              uo = 1;
            if (ih == NH - 1 && (double)ro < ptop)
              ptop = (double)ro;
          }
          if (sc) {
            int okk = 1;
            double rl = library_ratio(sc, p.dx, dd, kk, &okk);
            if (!okk) {
              ok_lib = 0;
              continue;
            }
            if (rl < minratio_l[ik])
              minratio_l[ik] = rl;
            if (ih == NH - 1 && rl < ptop_l)
              ptop_l = rl;
            if (rl < -1e-10)
              ul = 1;
            if (!with_o[ih])
              continue;
            if (fabs(rl - (double)ro) > worst)
              worst = fabs(rl - (double)ro);
            if (fabsl(ro) > 1e-10L && (rl < 0) != (ro < 0))
              nbad_sign++;
          }
        }
      unst_o[ik][ih] = uo;
      unst_l[ik][ih] = ul;
      if (uo && onset_o[ik] == 0)
        onset_o[ik] = hda;
      if (ul && onset_l[ik] == 0)
        onset_l[ik] = hda;
      if (ih == NH - 1) {
        top_o[ik] = ptop;
        top_l[ik] = ptop_l;
      }
      if (ih == 0 || ih == NH - 1) /* P/(rho c^2) of the oracle's state */
        if (fabsl(-o.sigma / (o.rho * o.c * o.c) - 0.6L) > 1e-15L)
          printf("  P/(rho c^2) = %.17Lg\n", -o.sigma / (o.rho * o.c * o.c));
      if (sc) {
        double P = -sphstab_scene_stress(sc), rho = sphstab_scene_density(sc);
        double c = sphstab_scene_sound_speed(sc);
        if (fabs(P / (rho * c * c) - 0.6) > 1e-13)
          nbad_sign += 1000;
      }
      sphstab_scene_free(sc);
      ond_free(&o);
    }
    if (!ok_lib)
      lib_ok_all = 0;
    test_begin(kernels[ik]);
    {
      /* What is reported and judged on its own: the oracle's scan (--full)
       * or the library's (make test, where the oracle has a quarter). */
      const char *who = full ? "oracle" : "library";
      const double onset = full ? onset_o[ik] : onset_l[ik];
      const double minratio = full ? minratio_o[ik] : minratio_l[ik];
      const double top = full ? top_o[ik] : top_l[ik];
      const int *unst = full ? unst_o[ik] : unst_l[ik];
      int a = 0, same = 1, same_l = 1;
      char buf[400];
      size_t len = 0;
      printf("  %-12s first unstable h_DA/d_nn: %s %.3f (N_H %.0f)", kernels[ik], who, onset,
             onset > 0 ? n_h(sphstab_kernel_support(k), sphstab_h_from_dehnen_aly(k, 3, onset)) : 0.0);
      if (full)
        printf(", library %.3f", onset_l[ik]);
      printf("; reference onset %.3f; D&A: %s\n", ref_onset[ik], da_text[ik]);
      printf("  %-12s min omega_L^2/(c^2 k^2) over the scan %.3g (%s); at h_DA 3: %.3g\n", kernels[ik],
             minratio, who, top);
      /* the unstable ranges of h_DA/d_nn */
      buf[0] = 0;
      while (a < NH) {
        int b;
        if (!unst[a]) {
          a++;
          continue;
        }
        for (b = a; b + 1 < NH && unst[b + 1]; b++)
          ;
        len += (size_t)snprintf(buf + len, sizeof buf - len, " [%.3f, %.3f] (N_H %.0f-%.0f)",
                                0.9 + 0.025 * a, 0.9 + 0.025 * b,
                                n_h(sphstab_kernel_support(k), sphstab_h_from_dehnen_aly(k, 3, 0.9 + 0.025 * a)),
                                n_h(sphstab_kernel_support(k), sphstab_h_from_dehnen_aly(k, 3, 0.9 + 0.025 * b)));
        if (len >= sizeof buf)
          break;
        a = b + 1;
      }
      printf("  %-12s unstable h_DA/d_nn (%s):%s; reference: %s\n", kernels[ik], who,
             len ? buf : " none", ref_ranges[ik]);
      for (a = 0; a < NH; a++)
        if (with_o[a] && unst_o[ik][a] != unst_l[ik][a])
          same = 0;
      check_true(same, "library unstable set = oracle's");
      /* the oracle and the library against THEORY-ND's independent
       * reference scan (same grid): the same unstable set, point for point */
      same = 1;
      for (a = 0; a < NH; a++) {
        int want = (ref_idx[ik][0] >= 0 && a >= ref_idx[ik][0] && a <= ref_idx[ik][1]) ||
                   (ref_idx[ik][2] >= 0 && a >= ref_idx[ik][2] && a <= ref_idx[ik][3]);
        if (with_o[a] && want != unst_o[ik][a])
          same = 0;
        if (want != unst_l[ik][a])
          same_l = 0;
      }
      check_true(same, "oracle unstable set = the reference scan");
      check_true(same_l, "library unstable set = the reference scan");
      check_true(ok_lib, "library 3D FCC scene and sphstab_rs_k");
      check_abs(worst, 0, 1e-9, "library omega_L^2/(c^2 k^2) = oracle (1e-9: S to 1e-12 of its norm over (k dx)^2 >= 0.01)");
      check_int(nbad_sign, 0, "same sign (and the library's P/(rho c^2) = 3/5)");
      if (full)
        check_rel(onset_l[ik], onset_o[ik], 0, "library onset = oracle onset");
      if (ik >= 4) { /* C4, C6 */
        check_true(onset == 0, "%s: %s stable at every scanned h", who, kernels[ik]);
        check_true(minratio > 0, "%s: min omega_L^2 > 0 (%g)", who, minratio);
      } else if (ik < 3) { /* B-splines: unstable above an onset */
        check_true(onset > 0, "%s: %s has an onset", who, kernels[ik]);
        check_true(top < 0, "%s: %s unstable at h_DA/d_nn = 3 (%g)", who, kernels[ik], top);
      }
    }
    test_end();
  }
  (void)lib_ok_all;
  return check_summary();
}
