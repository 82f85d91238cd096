/* test_nd_dehnen_aly.c: Dehnen & Aly (2012)'s pairing instability on the FCC lattice, library against the ND oracle. */
#include <float.h>
#include <stdlib.h>

#include "check.h"
#include "dehnen_aly.h"
#include "oracle_nd.h"
#include "sphstab.h"

/*
 * Dehnen & Aly (2012, MNRAS 425, 1068), section 5: their gas on the FCC
 * lattice (dehnen_aly.h: summation density, symmetric form, fixed h,
 * P/(rho c^2) = 3/5), the linear analysis seeing only sigma and c.
 *
 * Their kernel width h_DA is twice the standard deviation of the kernel
 * (sphstab_h_from_dehnen_aly converts, checked here against the oracle's own
 * second moment by quadrature), their neighbour number
 * N_H = (4 pi/3) sqrt(2) (H/d_nn)^3 with H = kappa h the support radius
 * and d_nn = dx the nearest-neighbour distance.
 *
 * The scan: h_DA/d_nn from 0.9 to 3 in steps of 0.025; along (111), (110)
 * and (100), where k is an eigenvector of S and the longitudinal
 * omega^2 = -khat.S.khat, |k| d_nn from 0.1 to where the line ends (L at
 * 3.85, X at 2 pi through K, X at 4.44: dehnen_aly.h) on a log grid of 64
 * points that includes the end.  A point is unstable where
 * omega_L^2 < -1e-10 c^2 k^2 (C4's minimum is +1e-6, and S is exact to
 * about 1e-12 of its norm, so no point within 1e-10 of 0 is judged).
 *
 * What is tested (exact statements of the linear analysis, which do not
 * depend on how coarse the scan is): Wendland C4 and C6 stable at every
 * scanned point; the cubic, quartic and quintic B-splines unstable at large
 * h (at h_DA/d_nn = 3); the library's omega_L^2 equal to the oracle's (1e-9
 * of c^2 k^2) with the same sign wherever it is not within 1e-10 of 0, and
 * the same onsets; the library's and the oracle's unstable sets equal to
 * the reference scan (the oracle's --full scan of this grid, recorded
 * below), point for point.
 *
 * Then the boundaries of each unstable range in h_DA are found to 2e-6 by
 * bisection between the grid points that enclose them, on the library's
 * smallest omega_L^2 over the three lines (each line's grid minimum
 * refined by golden section between its neighbours, so that the boundary
 * is the analysis', not the grid's), and the oracle is asked on both sides
 * of each boundary (at 1e-3 in h_DA: the side must agree; 1e-3 is far
 * above the bisection's 2e-6, so the oracle's long-double S, equal to the
 * library's to 1e-12, cannot judge it otherwise, and far below the
 * narrowest range, the quintic's island of 0.06).  The table of
 * ranges with N_H beside Dehnen & Aly's numbers is what docs/theory.md 17.3
 * shows (tests/test_dehnen_aly_docs.sh reruns it).
 *
 * Tiers: --full (make check-deep) evaluates the oracle at every point of
 * the scan (nearly all its time in its long-double sums over up to 1700
 * neighbours); make test evaluates the library at every point and the
 * oracle on every eighth h_DA (and the last), so that the library's
 * unstable set, onsets and extremes are held against the reference scan
 * everywhere and against the oracle on an eighth of the scan.
 */

#define NH 85
#define NK 64
#define NKER 6
#define UNSTABLE (-1e-10)

static const char *kernels[NKER] = {"cubic", "quartic", "quintic",
                                    "wendland-c2", "wendland-c4", "wendland-c6"};
/* The reference: the oracle's --full scan of this grid, as index ranges
 * [a, b] of the h_DA grid 0.9 + 0.025 i (-1: none), up to two per kernel. */
static const int ref_idx[NKER][4] = {{1, 2, 12, 84}, {8, 20, 36, 84}, {10, 11, 25, 84},
                                     {1, 3, -1, -1},  {-1, -1, -1, -1}, {-1, -1, -1, -1}};
/* What Dehnen & Aly report (their section 5, from simulations). */
static const char *da_text[NKER] = {"pairing beyond N_H ~ 55", "beyond N_H ~ 67", "beyond N_H ~ 190",
                                    "a small island near N_H 40", "stable", "stable"};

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

/* omega_L^2/(c^2 k^2) at |k| d_nn = kk along line dd: oracle */
static long double oracle_ratio(const ond_scene *o, int dd, double kk)
{
  long double th[3], R[9], S[9], sl = 0;
  int a, b;
  for (a = 0; a < 3; a++)
    th[a] = (long double)kk * (long double)da_dirs[dd][a];
  ond_rs(o, th, R, S, NULL);
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      sl += (long double)da_dirs[dd][a] * S[a * 3 + b] * (long double)da_dirs[dd][b];
  return -sl / (o->c * o->c * (long double)(kk * kk) / (o->dx * o->dx));
}

/* the same from the library's S (dx = 1); 0 and *ok = 0 on failure */
static double library_ratio(const sphstab_scene *sc, int dd, double kk, int *ok)
{
  double th[3], r[9], s[9], sl = 0, c = sphstab_scene_sound_speed(sc);
  int a, b;
  for (a = 0; a < 3; a++)
    th[a] = kk * da_dirs[dd][a];
  if (sphstab_rs_k(sc, th, r, s) != SPHSTAB_OK) {
    *ok = 0;
    return 0;
  }
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      sl += da_dirs[dd][a] * s[a * 3 + b] * da_dirs[dd][b];
  return -sl / (c * c * kk * kk);
}

/* The oracle of the gas at h_DA (the library's rho0 = rho/1.6 as well);
 * 0 when it cannot be built. */
static int oracle_at(const sphstab_kernel *k, double hda, ond_scene *o)
{
  sphstab_params p = da_params(k, hda);
  if (!ond_init(o, &p, OND_NLAT))
    return 0;
  ond_set_material(o, o->rho / 1.6L, o->K); /* P/(rho c^2) = 3/5 */
  return 1;
}

/* The smallest library omega_L^2/(c^2 k^2) over the three lines: each
 * line's grid minimum, refined by golden section on the interval between
 * its grid neighbours (the function is smooth there; 60 steps shrink it by
 * 0.618^60 = 3e-13); kmin[dd] is where each line's minimum is.  *ok = 0
 * when the library fails. */
static double library_min(const sphstab_scene *sc, double kmin[DA_NDIR], int *ok)
{
  const double g = 0.5 * (sqrt(5.0) - 1.0);
  double best = HUGE_VAL;
  int dd, j, it;
  for (dd = 0; dd < DA_NDIR; dd++) {
    double lo, hi, x1, x2, f1, f2, m = HUGE_VAL;
    int jm = 0;
    for (j = 0; j < NK; j++) {
      double r = library_ratio(sc, dd, da_k(dd, j, NK), ok);
      if (r < m) {
        m = r;
        jm = j;
      }
    }
    kmin[dd] = da_k(dd, jm, NK);
    lo = da_k(dd, jm > 0 ? jm - 1 : 0, NK);
    hi = da_k(dd, jm < NK - 1 ? jm + 1 : NK - 1, NK);
    x1 = hi - g * (hi - lo);
    x2 = lo + g * (hi - lo);
    f1 = library_ratio(sc, dd, x1, ok);
    f2 = library_ratio(sc, dd, x2, ok);
    for (it = 0; it < 60; it++) {
      if (f1 < f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - g * (hi - lo);
        f1 = library_ratio(sc, dd, x1, ok);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + g * (hi - lo);
        f2 = library_ratio(sc, dd, x2, ok);
      }
    }
    if (f1 < m || f2 < m) {
      m = f1 < f2 ? f1 : f2;
      kmin[dd] = f1 < f2 ? x1 : x2;
    }
    best = m < best ? m : best;
  }
  return best;
}

/* Whether the library's gas at h_DA is unstable (its refined minimum below
 * UNSTABLE), with each line's minimising k; -1 when the library fails. */
static int library_unstable(const sphstab_kernel *k, double hda, double kmin[DA_NDIR])
{
  int st, ok = 1;
  sphstab_scene *sc = da_scene(k, hda, &st);
  double m;
  if (sc == NULL)
    return -1;
  m = library_min(sc, kmin, &ok);
  sphstab_scene_free(sc);
  return ok ? m < UNSTABLE : -1;
}

/* Whether the oracle's gas at h_DA is unstable at the grid points and at
 * the library's minimising k of each line (so that the oracle judges the
 * same refined modes); -1 when either cannot be built. */
static int oracle_unstable(const sphstab_kernel *k, double hda)
{
  ond_scene o;
  double kmin[DA_NDIR];
  int dd, j, u = 0;
  if (library_unstable(k, hda, kmin) < 0 || !oracle_at(k, hda, &o))
    return -1;
  for (dd = 0; dd < DA_NDIR && !u; dd++) {
    u = oracle_ratio(&o, dd, kmin[dd]) < (long double)UNSTABLE;
    for (j = 0; j < NK && !u; j++)
      u = oracle_ratio(&o, dd, da_k(dd, j, NK)) < (long double)UNSTABLE;
  }
  ond_free(&o);
  return u;
}

/* The boundary between grid points a (state ua) and a + 0.025, by
 * bisection on library_unstable to 0.025 / 2^14 = 1.5e-6 in h_DA. */
static double boundary(const sphstab_kernel *k, double a, int ua, int *ok)
{
  double lo = a, hi = a + 0.025;
  int it;
  for (it = 0; it < 14; it++) {
    double mid = 0.5 * (lo + hi);
    double kmin[DA_NDIR];
    int u = library_unstable(k, mid, kmin);
    if (u < 0)
      *ok = 0;
    if (u == ua)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

/* Where a range below the scan's end is unstable in k: at h_DA, the line of the smallest
 * refined omega_L^2 and the |k| d_nn of its first and last unstable point
 * on 4000 equal steps to the line's end (1.6e-3 apart at most), written to
 * buf; 0 when the library fails. */
static int island_band(const sphstab_kernel *k, double hda, char *buf, size_t size)
{
  double kmin[DA_NDIR], lo = 0, hi = 0, m = HUGE_VAL;
  int st, ok = 1, dd, best = 0, j;
  sphstab_scene *sc = da_scene(k, hda, &st);
  if (sc == NULL)
    return 0;
  library_min(sc, kmin, &ok);
  for (dd = 0; dd < DA_NDIR; dd++) {
    double r = library_ratio(sc, dd, kmin[dd], &ok);
    if (r < m) {
      m = r;
      best = dd;
    }
  }
  for (j = 0; j <= 4000; j++) {
    double kk = 0.1 + (da_k_end(best) - 0.1) * j / 4000.0;
    if (library_ratio(sc, best, kk, &ok) < UNSTABLE) {
      lo = lo == 0 ? kk : lo;
      hi = kk;
    }
  }
  sphstab_scene_free(sc);
  snprintf(buf, size, "at h_DA %.4f (its middle) unstable along (%s) for |k| d_nn %.2f-%.2f (the line ends at %.2f)",
           hda, da_dir_names[best], lo, hi, da_k_end(best));
  return ok;
}

int main(int argc, char **argv)
{
  double onset_o[NKER], onset_l[NKER], minratio_o[NKER], top_o[NKER], minratio_l[NKER], top_l[NKER];
  int unst_o[NKER][NH], unst_l[NKER][NH], with_o[NH];
  char table[NKER][300], bands[NKER][2][200];
  int nbands[NKER];
  int ik, full = check_tier(argc, argv) == CHECK_FULL;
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
      double hda = 0.9 + 0.025 * ih;
      sphstab_scene *sc;
      ond_scene o;
      int st, dd, j, uo = 0, ul = 0, have_o = with_o[ih] && oracle_at(k, hda, &o);
      double ptop = HUGE_VAL, ptop_l = HUGE_VAL;
      if (with_o[ih] && !have_o)
        ok_lib = 0;
      sc = da_scene(k, hda, &st);
      if (sc == NULL)
        ok_lib = 0;
      for (dd = 0; dd < DA_NDIR; dd++)
        for (j = 0; j < NK; j++) {
          double kk = da_k(dd, j, NK);
          long double ro = have_o ? oracle_ratio(&o, dd, kk) : 0;
          if (have_o) {
            if ((double)ro < minratio_o[ik])
              minratio_o[ik] = (double)ro;
            if (ro < (long double)UNSTABLE)
              uo = 1;
            if (ih == NH - 1 && (double)ro < ptop)
              ptop = (double)ro;
          }
          if (sc) {
            int okk = 1;
            double rl = library_ratio(sc, dd, kk, &okk);
            if (!okk) {
              ok_lib = 0;
              continue;
            }
            if (rl < minratio_l[ik])
              minratio_l[ik] = rl;
            if (ih == NH - 1 && rl < ptop_l)
              ptop_l = rl;
            if (rl < UNSTABLE)
              ul = 1;
            if (!have_o)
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
      if (have_o && (ih == 0 || ih == NH - 1)) /* P/(rho c^2) of the oracle's state */
        if (fabsl(-o.sigma / (o.rho * o.c * o.c) - 0.6L) > 1e-15L)
          printf("  P/(rho c^2) = %.17Lg\n", -o.sigma / (o.rho * o.c * o.c));
      if (sc) {
        double P = -sphstab_scene_stress(sc), rho = sphstab_scene_density(sc);
        double c = sphstab_scene_sound_speed(sc);
        if (fabs(P / (rho * c * c) - 0.6) > 1e-13)
          nbad_sign += 1000;
      }
      sphstab_scene_free(sc);
      if (have_o)
        ond_free(&o);
    }
    test_begin(kernels[ik]);
    {
      /* What is reported and judged on its own: the oracle's scan (--full)
       * or the library's (make test, where the oracle has an eighth). */
      const char *who = full ? "oracle" : "library";
      const double onset = full ? onset_o[ik] : onset_l[ik];
      const double minratio = full ? minratio_o[ik] : minratio_l[ik];
      const double top = full ? top_o[ik] : top_l[ik];
      int a = 0, same = 1, same_l = 1, ok_b = 1, side_bad = 0, nb = 0;
      size_t len = 0;
      printf("  %-12s first unstable h_DA/d_nn on the grid: %s %.3f", kernels[ik], who, onset);
      if (full)
        printf(", library %.3f", onset_l[ik]);
      printf("; min omega_L^2/(c^2 k^2) over the scan %.3g; at h_DA 3: %.3g\n", minratio, top);
      for (a = 0; a < NH; a++)
        if (with_o[a] && unst_o[ik][a] != unst_l[ik][a])
          same = 0;
      check_true(same, "library unstable set = oracle's");
      if (full) { /* the reference's form, to record a new grid's scan */
        printf("  %-12s oracle's unstable grid indices:", kernels[ik]);
        for (a = 0; a < NH; a++)
          if (unst_o[ik][a] && (a == 0 || !unst_o[ik][a - 1]))
            printf(" %d", a);
          else if (unst_o[ik][a] && (a == NH - 1 || !unst_o[ik][a + 1]))
            printf("-%d", a);
        printf("\n");
      }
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
      /* The unstable ranges, their boundaries refined; the oracle on each side. */
      len = (size_t)snprintf(table[ik], sizeof table[ik], "%-12s", kernels[ik]);
      nbands[ik] = 0;
      a = 0;
      while (a < NH) {
        int b;
        double lo, hi;
        if (!unst_l[ik][a]) {
          a++;
          continue;
        }
        for (b = a; b + 1 < NH && unst_l[ik][b + 1]; b++)
          ;
        lo = a == 0 ? 0.9 : boundary(k, 0.9 + 0.025 * (a - 1), 0, &ok_b);
        hi = b == NH - 1 ? 3.0 : boundary(k, 0.9 + 0.025 * b, 1, &ok_b);
        if (a > 0)
          side_bad += oracle_unstable(k, lo - 1e-3) != 0 || oracle_unstable(k, lo + 1e-3) != 1;
        if (b < NH - 1)
          side_bad += oracle_unstable(k, hi - 1e-3) != 1 || oracle_unstable(k, hi + 1e-3) != 0;
        len += (size_t)snprintf(table[ik] + len, sizeof table[ik] - len, "%s%.4f-", nb ? ", " : " ",
                                lo);
        if (b < NH - 1)
          len += (size_t)snprintf(table[ik] + len, sizeof table[ik] - len, "%.4f", hi);
        else /* still unstable at the scan's end */
          len += (size_t)snprintf(table[ik] + len, sizeof table[ik] - len, "3");
        len += (size_t)snprintf(table[ik] + len, sizeof table[ik] - len, " (N_H %.0f-%.0f)",
                                da_n_h(k, lo), da_n_h(k, hi));
        if (b < NH - 1 && nbands[ik] < 2 &&
            !island_band(k, 0.5 * (lo + hi), bands[ik][nbands[ik]++], sizeof bands[ik][0]))
          ok_b = 0;
        nb++;
        a = b + 1;
      }
      if (nb == 0)
        len += (size_t)snprintf(table[ik] + len, sizeof table[ik] - len,
                                " none (min omega_L^2/(c^2 k^2) %+.2e)", minratio_l[ik]);
      snprintf(table[ik] + len, sizeof table[ik] - len, "; D&A: %s", da_text[ik]);
      check_true(ok_b, "the library at every bisection point");
      check_int(side_bad, 0, "the oracle on both sides of each refined boundary (1e-3 in h_DA)");
    }
    test_end();
  }
  printf("  Dehnen & Aly's gas (FCC, P/(rho c^2) = 3/5): unstable h_DA/d_nn (N_H), boundaries to 2e-6\n");
  for (ik = 0; ik < NKER; ik++)
    printf("  DA %s\n", table[ik]);
  for (ik = 0; ik < NKER; ik++) {
    int i;
    for (i = 0; i < nbands[ik]; i++)
      printf("  DA %-12s range %d %s\n", kernels[ik], i + 1, bands[ik][i]);
  }
  return check_summary();
}
