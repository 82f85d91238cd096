/* test_analysis.c: r, s, the amplification matrix, eigenvalues and searches against closed forms, LAPACKE and scans. */
#include <lapacke.h>
#include <stdlib.h>

#include "cases.h"
#include "check.h"
#include "analysis/shells.h" /* white-box: sphstab__sums_eval for the evenness test */
#include "oracle.h"
#include "scenes.h"
#include "sphstab.h"

static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                     SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
static const sphstab_density densities[] = {SPHSTAB_DENSITY_NEIGHBOUR, SPHSTAB_DENSITY_SUMMATION,
                                            SPHSTAB_DENSITY_CONTINUITY};

/* A scene with high-entropy numbers; strain < 0 is tension. */
static sphstab_params scene_params(const sphstab_kernel *k, double h_over_dx, double strain,
                                   double alpha, sphstab_form f, sphstab_density d)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = k;
  p.dx = 0.731;
  p.h = h_over_dx * p.dx;
  p.mass = 1.37;
  p.bulk_modulus = 2.385;
  /* rho0 such that 1 - rho0/rho = strain for rho = m/dx; summation density
   * shifts rho slightly, which only changes T a little. */
  p.rho0 = p.mass / p.dx * (1.0 - strain);
  p.alpha = alpha;
  p.epsilon = alpha > 0 ? 0.01 : 0.0;
  p.dt = 0.05;
  p.form = f;
  p.density = d;
  return p;
}

/* The paper's nearest-neighbour closed forms (A.31, A.32, A.52): h = dx,
 * cubic, neighbour density, paper form, alpha = alpha' rho c h. */
static void test_paper_closed_forms(void)
{
  double strains[] = {-0.037, 0.021};
  size_t i;
  int j;
  test_begin("paper closed forms A.31, A.32, A.52 (nearest neighbours)");
  for (i = 0; i < 2; i++) {
    sphstab_params p = scene_params(NULL, 1.0, strains[i], 0.43, SPHSTAB_FORM_PAPER,
                                    SPHSTAB_DENSITY_NEIGHBOUR);
    sphstab_scene *s;
    double W1, W2, rho, T, c, alpha, r, sv;
    p.epsilon = 0.0;
    s = scene_or_exit(&p);
    /* j = 1 inside, j = 2 exactly on the edge, where the cubic's W' and W''
     * vanish: the paper's nearest-neighbour case. */
    check_int((int)sphstab_scene_shells(s), 2, "shells at h = dx");
    sphstab_kernel_eval(sphstab_kernel_find("cubic"), 1, p.dx, p.h, NULL, &W1, &W2);
    rho = p.mass / p.dx;
    T = -p.bulk_modulus * (1 - p.rho0 / rho);
    c = sqrt(p.bulk_modulus * p.rho0) / rho;
    alpha = p.alpha * rho * c * p.h / p.dx; /* the paper's dimensional alpha */
    check_rel(sphstab_scene_density(s), rho, 4 * DBL_EPSILON, "rho = m/dx");
    check_rel(sphstab_scene_stress(s), T, 64 * DBL_EPSILON, "T");
    for (j = 0; j <= 32; j++) {
      double th = M_PI * j / 32.0;
      double r_want = 2 * alpha * p.mass * W1 / (rho * rho) * (cos(th) - 1);
      double s_want = -2 * p.mass / (rho * rho) *
                      (W2 * T * (cos(th) - 1) +
                       p.rho0 * p.bulk_modulus * W1 / (2 * p.mass) * (cos(2 * th) - 1));
      double scale = 2 * p.mass / (rho * rho) *
                     (fabs(W2 * T) * 2 + p.rho0 * p.bulk_modulus * fabs(W1) / p.mass);
      sphstab_rs(s, th, &r, &sv);
      check_abs(r, r_want, 16 * DBL_EPSILON * fabs(4 * alpha * p.mass * W1 / (rho * rho)),
                "r (A.31) at theta %g", th);
      check_abs(sv, s_want, 16 * DBL_EPSILON * scale, "s (A.32) at theta %g", th);
    }
    sphstab_rs(s, M_PI, &r, &sv);
    check_rel(sv, 4 * p.mass * W2 * T / (rho * rho), 16 * DBL_EPSILON, "s(pi) (A.52)");
    sphstab_scene_free(s);
  }
  test_end();
}

/* r and s against the long-double oracle over kernels, forms, estimators,
 * h/dx, stress and viscosity.  Tolerance: 64 eps of the function's scale
 * (its maximum modulus over theta), the accumulated round-off of sums of
 * at most 40 shells. */
static void test_rs_oracle(void)
{
  double etas[] = {0.8, 1.0, 1.3, 1.7, 2.2, 2.7, 4.1}, strains[] = {-0.05, 0.03};
  size_t ik, ie, is, ia, f, d;
  test_begin("r(theta), s(theta) against the long-double oracle (all kernels, forms, densities)");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (ie = 0; ie < 7; ie++)
      for (is = 0; is < 2; is++)
        for (ia = 0; ia < 2; ia++)
          for (f = 0; f < 4; f++)
            for (d = 0; d < 3; d++) {
              sphstab_params p = scene_params(sphstab_kernel_get(ik), etas[ie], strains[is],
                                              0.7 * (double)ia, forms[f], densities[d]);
              sphstab_scene *s = scene_or_exit(&p);
              long double ro[41], so[41], rs_scale = 0, ss_scale = 0;
              int j;
              for (j = 0; j <= 40; j++) {
                oracle_rs(&p, (long double)M_PI * j / 40.0L, &ro[j], &so[j]);
                rs_scale = fmaxl(rs_scale, fabsl(ro[j]));
                ss_scale = fmaxl(ss_scale, fabsl(so[j]));
              }
              for (j = 0; j <= 40; j++) {
                double r, sv;
                sphstab_rs(s, M_PI * j / 40.0, &r, &sv);
                check_abs(r, (double)ro[j], 64 * DBL_EPSILON * (double)rs_scale, "r %s eta %g",
                          sphstab_kernel_name(p.kernel), etas[ie]);
                check_abs(sv, (double)so[j], 64 * DBL_EPSILON * (double)ss_scale,
                          "s %s eta %g form %d density %d theta %d/40",
                          sphstab_kernel_name(p.kernel), etas[ie], (int)f, (int)d, j);
              }
              sphstab_scene_free(s);
            }
  test_end();
}

/* r and s are even in theta (white-box: the sums at -theta) and vanish at
 * theta = 0, approaching it as theta^2. */
static void test_even_and_zero(void)
{
  size_t ik, d;
  test_begin("r and s even in theta and zero at theta = 0");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (d = 0; d < 3; d++) {
      sphstab_params p = scene_params(sphstab_kernel_get(ik), 1.7, -0.02, 0.4,
                                      SPHSTAB_FORM_SYMMETRIC, densities[d]);
      sphstab_scene *s = scene_or_exit(&p);
      double r, sv, r1, s1, r2, s2;
      int j;
      for (j = 1; j < 20; j++) {
        double th = 0.157 * j;
        sphstab__sums a, b;
        sphstab__sums_eval(s, th, SPHSTAB__SUM_ALL, &a);
        sphstab__sums_eval(s, -th, SPHSTAB__SUM_ALL, &b);
        sphstab__rs_from_sums(s, &a, &r1, &s1);
        sphstab__rs_from_sums(s, &b, &r2, &s2);
        check_abs(r2, r1, 4 * DBL_EPSILON * fabs(r1), "r even, %s", sphstab_kernel_name(p.kernel));
        check_abs(s2, s1, 4 * DBL_EPSILON * (fabs(s1) + sphstab__s_scale(s, &a)), "s even");
      }
      sphstab_rs(s, 0.0, &r, &sv);
      check_true(r == 0.0 && sv == 0.0, "r = s = 0 at theta = 0");
      sphstab_rs(s, 1e-4, &r1, &s1);
      sphstab_rs(s, 1e-6, &r2, &s2);
      /* O(theta^2): the ratios to theta^2 agree to O(theta^2) = 1e-8. */
      check_rel(s2 / 1e-12, s1 / 1e-8, 1e-7, "s ~ theta^2");
      check_rel(r2 / 1e-12, r1 / 1e-8, 1e-7, "r ~ theta^2");
      sphstab_scene_free(s);
    }
  test_end();
}

/* Eigenvalues of a real n x n row-major matrix by LAPACKE, by decreasing modulus. */
static void lapacke_eig(const double *a, int n, double *re, double *im)
{
  double m[9];
  int i, j;
  for (i = 0; i < n * n; i++)
    m[i] = a[i];
  LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', n, m, n, re, im, NULL, 1, NULL, 1);
  for (i = 1; i < n; i++)
    for (j = i; j > 0 && hypot(re[j], im[j]) > hypot(re[j - 1], im[j - 1]); j--) {
      double t = re[j];
      re[j] = re[j - 1];
      re[j - 1] = t;
      t = im[j];
      im[j] = im[j - 1];
      im[j - 1] = t;
    }
}

/* Distance from eigenvalue (re, im) to the nearest of a set. */
static double nearest(double re, double im, const double *sr, const double *si, size_t n)
{
  double best = HUGE_VAL;
  size_t i;
  for (i = 0; i < n; i++)
    best = fmin(best, hypot(re - sr[i], im - si[i]));
  return best;
}

/* The 2x2 closed form against LAPACKE.  Away from double roots
 * (|l1 - l2| >= 1e-3 |l1|), 1e-13 of |lambda_max|: LAPACK's backward-stable
 * dgeev is then accurate to a few eps times the eigenvalue condition number,
 * which is bounded by |A| / |l1 - l2| < 1e3 here.  Near double roots the
 * eigenvalues are ill-conditioned (sqrt of the perturbation), so there the
 * closed form is checked by the characteristic-polynomial residual instead. */
static void test_eig_lapacke(void)
{
  double etas[] = {1.0, 1.3, 1.7, 2.7}, strains[] = {-0.08, -0.01, 0.01, 0.08};
  double dts[] = {0.01, 0.2, 0.9, 3.1}, alphas[] = {0.0, 0.5, 4.0};
  size_t ik, ie, is, it, ia, f, d;
  long near = 0, far = 0;
  test_begin("2x2 closed-form eigenvalues against LAPACKE (1e-13 relative away from double roots)");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (ie = 0; ie < 4; ie++)
      for (is = 0; is < 4; is++)
        for (ia = 0; ia < 3; ia++)
          for (f = 0; f < 4; f++)
            for (d = 0; d < 2; d++)
              for (it = 0; it < 4; it++) {
                sphstab_params p = scene_params(sphstab_kernel_get(ik), etas[ie], strains[is],
                                                alphas[ia], forms[f], densities[d]);
                sphstab_scene *s;
                int j;
                p.dt = dts[it] * p.dx / sqrt(p.bulk_modulus / p.rho0);
                s = scene_or_exit(&p);
                for (j = 0; j <= 16; j++) {
                  double th = M_PI * j / 16.0, a[9], re[3], im[3], lr[3], li[3], r, sv;
                  size_t n, k;
                  sphstab_amplification(s, th, a, &n);
                  sphstab_eigenvalues(s, th, re, im, &n);
                  sphstab_rs(s, th, &r, &sv);
                  lapacke_eig(a, 2, lr, li);
                  if (hypot(re[0] - re[1], im[0] - im[1]) >= 1e-3 * hypot(re[0], im[0])) {
                    far++;
                    for (k = 0; k < 2; k++)
                      check_abs(nearest(re[k], im[k], lr, li, 2), 0.0,
                                1e-13 * hypot(lr[0], li[0]), "eig %zu %s th %g", k,
                                sphstab_kernel_name(p.kernel), th);
                  } else {
                    double B = 1 + (sv * p.dt * p.dt - r * p.dt) / 2, C = 1 - r * p.dt;
                    near++;
                    for (k = 0; k < 2; k++) {
                      /* |l^2 - 2B l + C| for complex l = x + iy. */
                      double x = re[k], y = im[k];
                      double pr = x * x - y * y - 2 * B * x + C, pi = 2 * x * y - 2 * B * y;
                      double sc = x * x + y * y + 2 * fabs(B) * hypot(x, y) + fabs(C);
                      check_abs(hypot(pr, pi), 0.0, 16 * DBL_EPSILON * sc, "residual near double root");
                    }
                  }
                }
                sphstab_scene_free(s);
              }
  check_true(far > 10000 && near > 0, "sweep covers both regimes (%ld far, %ld near)", far, near);
  test_end();
}

/* Continuity density: the 3x3 spectrum (the pair's closed-form roots and
 * the neutral root inside the library) is the summation spectrum plus
 * lambda = 1, and it is LAPACKE's dgeev of the library's 3x3 matrix.
 * Checked for theta >= 0.4, where the three roots are separated (the
 * summation roots approach 1 as theta -> 0); tolerance 1e-12 of
 * |lambda_max| (eigenvalue condition numbers < 1e2, dgeev's backward
 * error a few eps of |A| ~ 1). */
static void test_continuity_spectrum(void)
{
  double etas[] = {1.0, 1.3, 2.2}, strains[] = {-0.05, 0.04};
  size_t ik, ie, is, f;
  test_begin("continuity spectrum = summation spectrum plus 1");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (ie = 0; ie < 3; ie++)
      for (is = 0; is < 2; is++)
        for (f = 0; f < 4; f++) {
          sphstab_params p = scene_params(sphstab_kernel_get(ik), etas[ie], strains[is], 0.3,
                                          forms[f], SPHSTAB_DENSITY_SUMMATION);
          sphstab_scene *ss = scene_or_exit(&p), *sc;
          int j;
          p.density = SPHSTAB_DENSITY_CONTINUITY;
          sc = scene_or_exit(&p);
          check_rel(sphstab_scene_density(sc), sphstab_scene_density(ss), 0, "same uniform rho");
          for (j = 0; j <= 12; j++) {
            double th = 0.4 + (M_PI - 0.4) * j / 12.0, re[3], im[3], cr[3], ci[3], a[9], lr[3],
                   li[3];
            size_t n2, n3, k;
            sphstab_eigenvalues(ss, th, re, im, &n2);
            re[2] = 1.0;
            im[2] = 0.0;
            check_int(sphstab_eigenvalues(sc, th, cr, ci, &n3), SPHSTAB_OK, "3x3 status");
            check_int((int)n3, 3, "3 eigenvalues");
            sphstab_amplification(sc, th, a, &n3);
            check_int((int)n3, 3, "3x3 matrix");
            lapacke_eig(a, 3, lr, li);
            for (k = 0; k < 3; k++) {
              check_abs(nearest(cr[k], ci[k], re, im, 3), 0.0, 1e-12 * hypot(cr[0], ci[0]),
                        "%s th %g eig %zu", sphstab_kernel_name(p.kernel), th, k);
              check_abs(nearest(cr[k], ci[k], lr, li, 3), 0.0, 1e-12 * hypot(cr[0], ci[0]),
                        "%s th %g eig %zu against dgeev of the matrix", sphstab_kernel_name(p.kernel),
                        th, k);
            }
          }
          sphstab_scene_free(ss);
          sphstab_scene_free(sc);
        }
  test_end();
}

/* Max over a dense theta scan of |lambda_max| at time step dt. */
static double max_factor(sphstab_scene *s, double dt)
{
  sphstab_params p;
  double best = 0;
  int j;
  sphstab_scene_get_params(s, &p);
  p.dt = dt;
  sphstab_scene_set_params(s, &p);
  for (j = 1; j <= 20000; j++) {
    double f;
    sphstab_growth_factor(s, M_PI * j / 20000.0, &f);
    best = fmax(best, f);
  }
  return best;
}

/* dt_max brackets the stability boundary: max |lambda| <= 1 + 1e-14 at
 * 0.999 dt_max, > 1 at 1.001 dt_max. */
static void test_dt_max(void)
{
  static const struct {
    const char *kernel;
    double eta, strain, alpha;
    sphstab_form form;
    sphstab_density density;
  } v[] = {
      {"cubic", 1.0, 0.02, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
      {"cubic", 1.0, 0.05, 0.8, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
      {"cubic", 1.2, 0.03, 0.3, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION},
      {"quartic", 2.7, -0.03, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR},
      {"quartic", 2.7, -0.03, 1.5, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_DENSITY_NEIGHBOUR},
      {"wendland-c4", 1.3, 0.04, 0.5, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_CONTINUITY},
      {"quintic", 1.0, 0.01, 0.2, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_SUMMATION},
  };
  size_t i;
  test_begin("dt_max: max |lambda| <= 1 at 0.999 dt_max and > 1 at 1.001 dt_max");
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    sphstab_params p = scene_params(sphstab_kernel_find(v[i].kernel), v[i].eta, v[i].strain,
                                    v[i].alpha, v[i].form, v[i].density);
    sphstab_scene *s = scene_or_exit(&p);
    sphstab_verdict verdict;
    double dt;
    check_int(sphstab_stability(s, &verdict, &dt), SPHSTAB_OK, "status");
    check_int((int)verdict, SPHSTAB_STABLE, "%s eta %g strain %g stable", v[i].kernel, v[i].eta,
              v[i].strain);
    check_true(dt > 0 && dt < HUGE_VAL, "finite dt_max");
    check_true(max_factor(s, 0.999 * dt) <= 1 + 1e-14, "%s: stable at 0.999 dt_max", v[i].kernel);
    check_true(max_factor(s, 1.001 * dt) > 1, "%s: unstable at 1.001 dt_max", v[i].kernel);
    sphstab_scene_free(s);
  }
  test_end();
}

/* The fastest-growing mode against a dense scan of 200001 points: the
 * search's rate is >= every scanned rate (to 1e-12 relative) and within
 * the scan's resolution of the scan's maximum. */
/* The search against a scan of 200000 theta on one scene. */
static void max_growth_case(size_t ik, int ie, int is, size_t f, size_t d)
{
  static const double strains[] = {-0.06, 0.05}, etas[] = {1.0, 1.45, 2.3};
  sphstab_params p = scene_params(sphstab_kernel_get(ik), etas[ie], strains[is], 0.3, forms[f],
                                  densities[d]);
  sphstab_scene *s;
  double th, rate, best = -HUGE_VAL, bth = 0;
  int j;
  p.dt = 0.2;
  s = scene_or_exit(&p);
  check_int(sphstab_max_growth(s, &th, &rate), SPHSTAB_OK, "status");
  for (j = 1; j <= 200000; j++) {
    double x = M_PI * j / 200000.0, g;
    sphstab_growth_rate(s, x, &g);
    if (g > best) {
      best = g;
      bth = x;
    }
  }
  check_true(rate >= best - 1e-12 * fabs(best), "search >= scan (%s: %.17g < %.17g)",
             sphstab_kernel_name(p.kernel), rate, best);
  if (th == 0.0) {
    /* Nothing grows: the supremum is the neutral long-wave limit. */
    check_true(rate == 0.0 && best <= 0.0, "decaying scene: rate 0 at theta 0");
    sphstab_scene_free(s);
    return;
  }
  /* The scan is within (pi/2e5)^2 |g''| of the max; 1e-6 relative is ample. */
  check_abs(rate, best, 1e-6 * fabs(best) + 1e-15, "search ~ scan");
  if (best > 1e-6)
    check_abs(th, bth, 1e-2, "theta of the max (%s)", sphstab_kernel_name(p.kernel));
  sphstab_scene_free(s);
}

/* --full: every kernel, h/dx, strain, the paper and symmetric forms and
 * every density (288 scenes, 3 s); make test: the rows of a covering array
 * of strength 2 of those five settings (tests/cases.h's tc_pairs). */
static void test_max_growth(int tier)
{
  static const char *const names[5] = {"kernel", "h/dx", "strain", "form", "density"};
  size_t ik, f, d, nv[5] = {0, 3, 2, 2, 3}, row[5];
  int ie, is;
  static tc_pairs t;
  test_begin("fastest-growing mode against a dense theta scan");
  if (tier == CHECK_FULL) {
    for (ik = 0; ik < sphstab_kernel_count(); ik++)
      for (ie = 0; ie < 3; ie++)
        for (is = 0; is < 2; is++)
          for (f = 0; f < 4; f += 2)
            for (d = 0; d < 3; d++)
              max_growth_case(ik, ie, is, f, d);
  } else {
    nv[0] = sphstab_kernel_count();
    tc_pairs_init(&t, 5, nv);
    while (tc_pairs_next(&t, row, NULL)) {
      tc_pairs_add(&t, row);
      max_growth_case(row[0], (int)row[1], (int)row[2], 2 * row[3], row[4]);
    }
    tc_pairs_check(&t, "the scenes", names);
  }
  test_end();
}

/* The criterion c_T T sum_odd W''(j dx) from kernel_eval, and verdicts that
 * the paper and THEORY.md state. */
static void test_criterion_and_verdicts(void)
{
  static const struct {
    const char *kernel;
    double eta, strain;
    sphstab_form form;
    sphstab_verdict want;
  } v[] = {
      {"cubic", 1.0, -0.01, SPHSTAB_FORM_PAPER, SPHSTAB_UNSTABLE},   /* the paper's tension case */
      {"cubic", 1.0, 0.01, SPHSTAB_FORM_PAPER, SPHSTAB_STABLE},      /* compression */
      {"cubic", 1.3, -0.02, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_UNSTABLE},
      {"quartic", 2.7, -0.02, SPHSTAB_FORM_PAPER, SPHSTAB_STABLE},   /* Sigma < 0: stable in tension */
      {"quartic", 2.7, 0.02, SPHSTAB_FORM_PAPER, SPHSTAB_UNSTABLE},  /* and unstable in compression */
      {"quadratic", 1.7, -0.02, SPHSTAB_FORM_PAPER, SPHSTAB_UNSTABLE}, /* f'' > 0 everywhere */
      {"cubic", 1.0, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_MARGINAL},     /* T = 0: the 2 dx mode is neutral */
      {"cubic", 1.0, -0.01, SPHSTAB_FORM_DIFFERENCE, SPHSTAB_MARGINAL}, /* c_T = 0 */
      /* The cubic at h/dx = 1.5 in tension: the odd shell j = 1 sits on the
       * inflection point (Sigma = 0, the 2 dx mode is neutral) and no other
       * mode grows.  Marginal whatever the compiler's fused multiply-adds
       * make of W'' there (the round-off floor).  (Wendland C2 at 1.5 has
       * Sigma = 0 too, but grows at theta < pi: not a marginal case.) */
      {"cubic", 1.5, -0.01, SPHSTAB_FORM_PAPER, SPHSTAB_MARGINAL},
  };
  size_t i;
  int j;
  test_begin("criterion value and stability verdicts");
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    sphstab_params p = scene_params(sphstab_kernel_find(v[i].kernel), v[i].eta, v[i].strain, 0.0,
                                    v[i].form, SPHSTAB_DENSITY_NEIGHBOUR);
    sphstab_scene *s;
    sphstab_verdict verdict;
    double crit, want = 0, dt, cT = v[i].form == SPHSTAB_FORM_SYMMETRIC   ? 2
                                    : v[i].form == SPHSTAB_FORM_DIFFERENCE ? 0
                                                                          : 1;
    if (v[i].strain == 0.0)
      p.rho0 = p.mass / p.dx;
    s = scene_or_exit(&p);
    double wabs = 0;
    for (j = 1; j * p.dx < sphstab_kernel_support(p.kernel) * p.h; j += 2) {
      double w2;
      sphstab_kernel_eval(p.kernel, 1, j * p.dx, p.h, NULL, NULL, &w2);
      want += w2;
      wabs += fabs(w2);
    }
    want *= cT * sphstab_scene_stress(s);
    wabs *= fabs(cT * sphstab_scene_stress(s));
    check_int(sphstab_criterion(s, &crit), SPHSTAB_OK, "criterion status");
    check_abs(crit, want, 16 * DBL_EPSILON * wabs, "criterion of %s %g", v[i].kernel, v[i].eta);
    check_int(sphstab_stability(s, &verdict, &dt), SPHSTAB_OK, "stability status");
    check_int((int)verdict, (int)v[i].want, "verdict of case %zu (%s eta %g strain %g)", i,
              v[i].kernel, v[i].eta, v[i].strain);
    if (v[i].want == SPHSTAB_UNSTABLE)
      check_true(dt == 0.0, "dt_max = 0 when unstable");
    else
      check_true(dt > 0.0, "dt_max > 0 when not unstable");
    if (crit > 0)
      check_true(verdict == SPHSTAB_UNSTABLE, "positive criterion implies unstable");
    sphstab_scene_free(s);
  }
  /* With r = 0, dt_max = min over theta of 2 / sqrt(-s): against a scan of
   * 200001 points (which can only overestimate the minimum, by O(1e-10)). */
  {
    sphstab_params p = scene_params(NULL, 1.0, 0.02, 0.0, SPHSTAB_FORM_PAPER,
                                    SPHSTAB_DENSITY_NEIGHBOUR);
    sphstab_scene *s = scene_or_exit(&p);
    double dt, r, sv, th, rate, scan = HUGE_VAL;
    sphstab_dt_max(s, &dt);
    for (j = 1; j <= 200000; j++) {
      sphstab_rs(s, M_PI * j / 200000.0, &r, &sv);
      scan = fmin(scan, 2 / sqrt(-sv));
    }
    check_true(dt <= scan * (1 + 1e-14), "dt_max <= scan");
    check_rel(dt, scan, 1e-9, "cubic compression: dt_max = min 2/sqrt(-s)");
    /* The paper's tension scene: the fastest mode is the 2 dx mode. */
    p = scene_params(NULL, 1.0, -0.01, 0.0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR);
    sphstab_scene_set_params(s, &p);
    sphstab_max_growth(s, &th, &rate);
    sphstab_rs(s, M_PI, &r, &sv);
    check_rel(th, M_PI, 0, "tension: fastest mode at theta = pi");
    check_rel(rate, log(1 + sv * p.dt * p.dt / 2 + sqrt(sv * p.dt * p.dt + pow(sv * p.dt * p.dt / 2, 2))) / p.dt,
              1e-13, "tension: rate from the closed form at pi");
    sphstab_scene_free(s);
  }
  test_end();
}

/* Semi-discrete growth is the dt -> 0 limit of ln|lambda_max|/dt:
 * ln|lambda|/dt = g + O(dt), so at dt = 1e-6 (in units of dx/c) they agree
 * to about 1e-6 relative; 1e-5 allows for the O(dt) coefficient. */
static void test_semidiscrete(void)
{
  size_t ik, f;
  int j;
  test_begin("semi-discrete growth = limit of ln|lambda|/dt as dt -> 0");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (f = 0; f < 4; f++) {
      sphstab_params p = scene_params(sphstab_kernel_get(ik), 1.3, -0.04, 0.3, forms[f],
                                      SPHSTAB_DENSITY_SUMMATION);
      sphstab_scene *s;
      p.dt = 1e-6 * p.dx / sqrt(p.bulk_modulus / p.rho0);
      s = scene_or_exit(&p);
      for (j = 1; j <= 16; j++) {
        double th = M_PI * j / 16.0, g, sd, r, sv;
        sphstab_growth_rate(s, th, &g);
        sphstab_growth_semidiscrete(s, th, &sd);
        sphstab_rs(s, th, &r, &sv);
        /* Where the semi-discrete rate is 0 (neutral) compare absolutely,
         * against the scale sqrt|s| + r of the rates. */
        check_abs(g, sd, 1e-5 * (fabs(sd) + 1e-3 * (sqrt(fabs(sv)) + r)), "%s form %zu th %g",
                  sphstab_kernel_name(p.kernel), f, th);
      }
      sphstab_scene_free(s);
    }
  test_end();
}

/* Re-planning gives exactly what a fresh plan gives. */
static void test_replan(void)
{
  sphstab_params p = scene_params(sphstab_kernel_find("quintic"), 1.3, -0.02, 0.4,
                                  SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION), q;
  sphstab_scene *a = scene_or_exit(&p), *b;
  int j, k;
  test_begin("sphstab_scene_set_params equals a fresh plan");
  for (k = 0; k < 3; k++) {
    q = p;
    if (k == 0)
      q.rho0 *= 0.97; /* scalars only */
    if (k == 1)
      q.h *= 1.4; /* geometry: more shells */
    if (k == 2) {
      q.kernel = sphstab_kernel_find("cubic"); /* geometry: fewer shells */
      q.density = SPHSTAB_DENSITY_NEIGHBOUR;
      q.dt = 0.3;
    }
    check_int(sphstab_scene_set_params(a, &q), SPHSTAB_OK, "set_params");
    b = scene_or_exit(&q);
    check_int((int)sphstab_scene_shells(a), (int)sphstab_scene_shells(b), "shells");
    for (j = 0; j <= 20; j++) {
      double th = M_PI * j / 20, r1, s1, r2, s2;
      sphstab_rs(a, th, &r1, &s1);
      sphstab_rs(b, th, &r2, &s2);
      check_true(r1 == r2 && s1 == s2, "identical r, s at %g (case %d)", th, k);
    }
    {
      double d1, d2, t1, t2, g1, g2;
      sphstab_dt_max(a, &d1);
      sphstab_dt_max(b, &d2);
      sphstab_max_growth(a, &t1, &g1);
      sphstab_max_growth(b, &t2, &g2);
      check_true(d1 == d2 && t1 == t2 && g1 == g2, "identical searches (case %d)", k);
    }
    sphstab_scene_free(b);
    p = q;
  }
  /* The fast path for the stress state equals set_params exactly. */
  q = p;
  q.rho0 *= 1.0173;
  q.bulk_modulus *= 0.731;
  b = scene_or_exit(&q);
  check_int(sphstab_scene_set_material(a, q.rho0, q.bulk_modulus), SPHSTAB_OK, "set_material");
  for (j = 0; j <= 20; j++) {
    double th = M_PI * j / 20, r1, s1, r2, s2;
    sphstab_rs(a, th, &r1, &s1);
    sphstab_rs(b, th, &r2, &s2);
    check_true(r1 == r2 && s1 == s2, "set_material: identical r, s at %g", th);
  }
  sphstab_scene_free(b);
  check_int(sphstab_scene_set_material(a, -1.0, 1.0), SPHSTAB_EDOM, "set_material rho0 < 0");
  check_int(sphstab_scene_set_material(a, 1.0, (double)NAN), SPHSTAB_EDOM, "set_material K NaN");
  check_int(sphstab_scene_set_material(NULL, 1.0, 1.0), SPHSTAB_EINVAL, "set_material NULL");
  p = q;
  /* A failed re-plan leaves the scene as it was. */
  q = p;
  q.h = -1;
  check_int(sphstab_scene_set_params(a, &q), SPHSTAB_EDOM, "bad re-plan");
  sphstab_scene_get_params(a, &q);
  check_true(q.h == p.h, "scene unchanged after failed re-plan");
  sphstab_scene_free(a);
  test_end();
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv);
  test_paper_closed_forms();
  test_rs_oracle();
  test_even_and_zero();
  test_eig_lapacke();
  test_continuity_spectrum();
  test_dt_max();
  test_max_growth(tier);
  test_criterion_and_verdicts();
  test_semidiscrete();
  test_replan();
  return check_summary();
}
