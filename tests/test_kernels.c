/* test_kernels.c: the kernel table against quadrature, numerical derivatives and published test vectors. */
#include <gsl/gsl_deriv.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>

#include "check.h"
#include "core/internal.h" /* white-box: the table's fd and inl */
#include "kernel/kernel.h"
#include "sphstab.h"

/* A high-entropy smoothing length, so that h-scaling errors cannot hide. */
#define H 1.37

/* The kernels the table tests loop over: the built-in table, then
 * Gaussians of other truncations (sphstab_kernel_gaussian_alloc), made in
 * main. */
static const double gauss_cut[] = {1.0, 4.5, 8.0, 26.0};
#define NGAUSS (sizeof gauss_cut / sizeof gauss_cut[0])
static sphstab_kernel *gauss[NGAUSS];

static size_t nkernels(void) { return sphstab_kernel_count() + NGAUSS; }

static const sphstab_kernel *kernel_at(size_t i)
{
  size_t n = sphstab_kernel_count();
  return i < n ? sphstab_kernel_get(i) : gauss[i - n];
}

typedef struct {
  const sphstab_kernel *k;
  int dim, which; /* which: 0 W, 1 W', 2 W'' */
} kfun;

static double keval(double u, void *data)
{
  const kfun *f = (const kfun *)data;
  double w[3];
  sphstab_kernel_eval(f->k, f->dim, fabs(u), H, &w[0], &w[1], &w[2]);
  if (f->which == 1 && u < 0)
    return -w[1];
  return w[f->which];
}

static double radial(double u, void *data)
{
  const kfun *f = (const kfun *)data;
  double s = f->dim == 1 ? 2.0 : f->dim == 2 ? 2.0 * M_PI * u : 4.0 * M_PI * u * u;
  return s * keval(u, data);
}

/* Normalisation: int W d^d x = 1 to 1e-10 (the kernels are exact piecewise
 * polynomials or a Gaussian; QAGS on each piece converges to ~1e-15, so
 * 1e-10 leaves room only for a wrong constant, which would be O(1e-3) or
 * worse). */
static void test_norm(void)
{
  size_t i;
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
  test_begin("kernel normalisation by GSL quadrature, d = 1, 2, 3, to 1e-10");
  for (i = 0; i < nkernels(); i++) {
    const sphstab_kernel *k = kernel_at(i);
    sphstab_kernel_info info;
    int d;
    sphstab_kernel_get_info(k, &info);
    for (d = 1; d <= 3; d++) {
      kfun f = {k, d, 0};
      gsl_function F = {radial, &f};
      double a = 0, sum = 0, r, e;
      size_t b;
      for (b = 0; b < info.nbreak; b++) {
        gsl_integration_qags(&F, a * H, info.breaks[b] * H, 0, 1e-13, 1000, ws, &r, &e);
        sum += r;
        a = info.breaks[b];
      }
      check_rel(sum, 1.0, 1e-10, "int W of %s in %dD", info.name, d);
    }
  }
  gsl_integration_workspace_free(ws);
  test_end();
}

/* Distance from q to the nearest break or 0. */
static double break_distance(const sphstab_kernel_info *info, double q)
{
  double m = q;
  size_t b;
  for (b = 0; b < info->nbreak; b++)
    m = fmin(m, fabs(q - info->breaks[b]));
  return m;
}

/* Analytic W' and W'' against gsl_deriv_central of W and W'.  Tolerance:
 * 20 times GSL's own error estimate plus 1e-9 of the derivative's maximum
 * (the central-difference round-off floor, ~eps^(2/3) of the scale). */
static void test_derivatives(void)
{
  size_t i;
  test_begin("kernel W', W'' against GSL numerical derivatives");
  for (i = 0; i < nkernels(); i++) {
    const sphstab_kernel *k = kernel_at(i);
    sphstab_kernel_info info;
    int d, j;
    sphstab_kernel_get_info(k, &info);
    for (d = 1; d <= 3; d++) {
      double scale1 = 0, scale2 = 0;
      for (j = 0; j <= 400; j++) {
        double w[3];
        sphstab_kernel_eval(k, d, info.support * H * j / 400.0, H, &w[0], &w[1], &w[2]);
        scale1 = fmax(scale1, fabs(w[1]));
        scale2 = fmax(scale2, fabs(w[2]));
      }
      for (j = 1; j < 200; j++) {
        double q = info.support * (j + 0.37) / 200.0, w[3], num, err;
        kfun f0 = {k, d, 0}, f1 = {k, d, 1};
        gsl_function F0 = {keval, &f0}, F1 = {keval, &f1};
        if (break_distance(&info, q) < 0.02)
          continue;
        sphstab_kernel_eval(k, d, q * H, H, &w[0], &w[1], &w[2]);
        gsl_deriv_central(&F0, q * H, 1e-3, &num, &err);
        check_abs(w[1], num, 20 * err + 1e-9 * scale1, "W' of %s %dD at q=%.4f", info.name, d, q);
        gsl_deriv_central(&F1, q * H, 1e-3, &num, &err);
        check_abs(w[2], num, 20 * err + 1e-9 * scale2, "W'' of %s %dD at q=%.4f", info.name, d, q);
      }
    }
  }
  test_end();
}

/* Which kernels are C2 at the support edge, by construction: all but the
 * Gaussians (truncated) and the quadratic (f'' = 3/8 up to the edge). */
static int c2_at_edge(const char *name)
{
  return strncmp(name, "gaussian", 8) != 0 && strcmp(name, "quadratic") != 0;
}

/* Continuity of f, f', f'' across interior breaks and of f, f' (f'' where
 * C2) across the edge.  Across a jump of size J the one-sided values at
 * b -/+ 1e-9 differ by J; a continuous function changes by 1e-9 times its
 * slope (< 100 for these kernels), so the tolerance 1e-6 separates both. */
static void test_continuity(void)
{
  size_t i;
  test_begin("kernel continuity at piece boundaries and the support edge");
  for (i = 0; i < nkernels(); i++) {
    const sphstab_kernel *k = kernel_at(i);
    sphstab_kernel_info info;
    size_t b;
    int d, m;
    sphstab_kernel_get_info(k, &info);
    for (d = 1; d <= 3; d++) {
      for (b = 0; b < info.nbreak; b++) {
        double q = info.breaks[b], lo[3], hi[3];
        int edge = b + 1 == info.nbreak;
        if (edge && !info.edge_continuous)
          continue;
        sphstab_kernel_eval(k, d, (q - 1e-9) * H, H, &lo[0], &lo[1], &lo[2]);
        sphstab_kernel_eval(k, d, (q + 1e-9) * H, H, &hi[0], &hi[1], &hi[2]);
        for (m = 0; m < 3; m++) {
          if (m == 2 && edge && !c2_at_edge(info.name))
            continue;
          check_abs(lo[m], hi[m], 1e-6, "derivative %d of %s %dD at q=%g", m, info.name, d, q);
        }
      }
    }
  }
  test_end();
}

static void test_outside(void)
{
  size_t i;
  test_begin("kernel is zero on and outside the support");
  for (i = 0; i < nkernels(); i++) {
    const sphstab_kernel *k = kernel_at(i);
    double kap = sphstab_kernel_support(k), f[] = {1.0, 1.0 + 1e-12, 1.3, 10.0, 1e300};
    int d;
    size_t j;
    for (d = 1; d <= 3; d++) {
      for (j = 0; j < sizeof f / sizeof f[0]; j++) {
        double w = 1, dw = 1, d2w = 1;
        double u = f[j] < 1e299 ? f[j] * kap * H : f[j];
        check_int(sphstab_kernel_eval(k, d, u, H, &w, &dw, &d2w), SPHSTAB_OK, "status");
        check_true(w == 0 && dw == 0 && d2w == 0, "%s %dD at u = %g kappa h", sphstab_kernel_name(k),
                   d, f[j]);
      }
    }
  }
  test_end();
}

static double f2_of(double q, void *data)
{
  const kfun *f = (const kfun *)data;
  double w[3];
  sphstab_kernel_eval(f->k, f->dim, q, 1.0, &w[0], &w[1], &w[2]);
  return w[2];
}

/* Inflection points (THEORY.md section 5, support-2h convention, as in
 * PySPH's get_deltap): the root of f'' by GSL Brent near the published
 * value, which must agree to the published digits. */
static void test_inflection(void)
{
  static const struct {
    const char *name;
    int dim;
    double q, tol;
  } v[] = {
      {"cubic", 1, 2.0 / 3.0, 1e-12},       {"cubic", 3, 2.0 / 3.0, 1e-12},
      {"wendland-c2", 1, 2.0 / 3.0, 1e-12}, {"wendland-c2", 2, 0.5, 1e-12},
      {"wendland-c2", 3, 0.5, 1e-12},       {"wendland-c4", 1, 0.55195628, 1e-8},
      {"wendland-c4", 3, 0.47114274, 1e-8}, {"wendland-c6", 1, 0.47996698, 1e-8},
      {"wendland-c6", 2, 0.4305720757, 1e-10}, {"wendland-c6", 3, 0.4305720757, 1e-10},
      {"gaussian", 1, 0.70710678118654752, 1e-12},
  };
  size_t i;
  gsl_root_fsolver *rs = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  test_begin("kernel inflection points (W'' = 0) against their exact values");
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    kfun f = {sphstab_kernel_find(v[i].name), v[i].dim, 2};
    gsl_function F = {f2_of, &f};
    int it;
    gsl_root_fsolver_set(rs, &F, v[i].q - 0.05, v[i].q + 0.05);
    for (it = 0; it < 100; it++) {
      gsl_root_fsolver_iterate(rs);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(rs), gsl_root_fsolver_x_upper(rs), 1e-15,
                                 0) == GSL_SUCCESS)
        break;
    }
    check_abs(gsl_root_fsolver_root(rs), v[i].q, v[i].tol, "inflection of %s %dD", v[i].name,
              v[i].dim);
  }
  gsl_root_fsolver_free(rs);
  test_end();
}

/* Sigma(h/dx) test vectors of THEORY.md section 5 (exact rationals); the
 * sums have at most 3 terms of size <= 40 computed in a few operations, so
 * 32 eps relative to the largest term bounds the round-off. */
static void test_sigma(void)
{
  static const struct {
    const char *name;
    double eta, want, scale;
  } v[] = {
      {"cubic", 1.0, 1.5, 3},       {"cubic", 1.2, 0.75, 3},      {"cubic", 1.3, 6.0 / 13.0, 3},
      {"quartic", 1.0, 12.0, 30},   {"quartic", 1.5, 5.0 / 3.0, 30}, {"quartic", 2.0, 0.0, 30},
      {"quartic", 2.5, -0.6, 30},   {"quartic", 3.0, -4.0 / 3.0, 30}, {"quintic", 1.0, 40.0, 200},
      {"quintic", 1.5, 20.0 / 27.0, 200}, {"wendland-c2", 1.0, 0.75, 3},
      {"wendland-c2", 1.2, 7.0 / 16.0, 3}, {"wendland-c2", 1.5, 0.0, 3},
      {"wendland-c2", 2.5, 0.0, 3},
  };
  size_t i;
  int j;
  const sphstab_kernel *cubic = sphstab_kernel_find("cubic");
  const sphstab_kernel *quartic = sphstab_kernel_find("quartic");
  const sphstab_kernel *quad = sphstab_kernel_find("quadratic");
  const double tol = 32 * DBL_EPSILON;
  test_begin("Sigma(h/dx) test vectors (exact rationals)");
  for (i = 0; i < sizeof v / sizeof v[0]; i++)
    check_abs(sphstab_odd_w2_sum(sphstab_kernel_find(v[i].name), v[i].eta), v[i].want,
              tol * v[i].scale, "Sigma of %s at %g", v[i].name, v[i].eta);
  /* The cubic's piecewise closed form on a fine grid of eta. */
  for (j = 0; j <= 2500; j++) {
    double eta = 0.5 + 2.5 * j / 2500.0, want;
    if (eta <= 1.0)
      want = 3.0 - 1.5 / eta;
    else if (eta <= 1.5)
      want = -3.0 + 4.5 / eta;
    else if (eta <= 2.5)
      want = 0.0; /* exactly: the odd shells sit where W'' cancels */
    else
      want = 3.0 - 7.5 / eta;
    check_abs(sphstab_odd_w2_sum(cubic, eta), want, tol * 6, "cubic Sigma at %.4f", eta);
  }
  /* Quartic: negative on (2, 3.5), i.e. stable in tension, unstable in compression. */
  for (j = 1; j < 300; j++) {
    double eta = 2.0 + 1.5 * j / 300.0;
    check_true(sphstab_odd_w2_sum(quartic, eta) < 0, "quartic Sigma(%.4f) < 0", eta);
  }
  /* Quadratic: f'' = 3/8, Sigma = 3/8 times the number of odd j < 2 eta, plus
   * 3/16 for an odd shell exactly on the edge (half the inner limit). */
  for (j = 1; j < 400; j++) {
    double eta = 0.3 + 5.0 * j / 400.0, want = 0;
    int jj;
    for (jj = 1; jj <= 2.0 * eta; jj += 2)
      want += jj == 2.0 * eta ? 0.1875 : 0.375;
    check_abs(sphstab_odd_w2_sum(quad, eta), want, tol * want, "quadratic Sigma(%.4f)", eta);
  }
  check_rel(sphstab_odd_w2_sum(quad, 0.5), 0.1875, 0, "quadratic: edge shell counts half");
  check_rel(sphstab_odd_w2_sum(quad, 1.5), 0.5625, 1e-15, "quadratic at 1.5: 3/8 + 3/16");
  check_true(isnan(sphstab_odd_w2_sum(NULL, 1.0)), "NULL kernel gives NaN");
  check_true(isnan(sphstab_odd_w2_sum(cubic, -1.0)), "negative h/dx gives NaN");
  check_true(isnan(sphstab_odd_w2_sum(cubic, 0.0)), "zero h/dx gives NaN");
  check_true(isnan(sphstab_odd_w2_sum(cubic, (double)NAN)), "NaN h/dx gives NaN");
  check_true(isnan(sphstab_odd_w2_sum(cubic, (double)INFINITY)), "infinite h/dx gives NaN");
  test_end();
}

static void test_table(void)
{
  size_t i, j;
  test_begin("kernel table: names, lookup, support");
  check_int((int)sphstab_kernel_count(), 8, "table size");
  for (i = 0; i < sphstab_kernel_count(); i++) {
    const sphstab_kernel *k = sphstab_kernel_get(i);
    check_true(sphstab_kernel_find(sphstab_kernel_name(k)) == k, "find(name(k)) == k");
    check_true(sphstab_kernel_support(k) > 0, "support > 0");
    for (j = 0; j < i; j++)
      check_true(strcmp(sphstab_kernel_name(k), sphstab_kernel_name(sphstab_kernel_get(j))) != 0,
                 "names unique");
  }
  check_true(sphstab_kernel_get(sphstab_kernel_count()) == NULL, "get past the end is NULL");
  check_true(sphstab_kernel_find("Cubic") == NULL, "lookup is exact");
  check_true(sphstab_kernel_find("") == NULL, "empty name");
  check_true(sphstab_kernel_find(NULL) == NULL, "NULL name");
  check_true(sphstab_kernel_name(NULL) == NULL, "name of NULL");
  check_true(isnan(sphstab_kernel_support(NULL)), "support of NULL is NaN");
  check_rel(sphstab_kernel_support(sphstab_kernel_find("cubic")), 2.0, 0, "cubic support");
  check_rel(sphstab_kernel_support(sphstab_kernel_find("quartic")), 2.5, 0, "quartic support");
  check_rel(sphstab_kernel_support(sphstab_kernel_find("quintic")), 3.0, 0, "quintic support");
  check_rel(sphstab_kernel_support(sphstab_kernel_find("gaussian")), 3.0, 0, "gaussian support");
  test_end();
}

static void test_eval_errors(void)
{
  const sphstab_kernel *k = sphstab_kernel_find("cubic");
  double w = 7.0;
  test_begin("sphstab_kernel_eval bad input");
  check_int(sphstab_kernel_eval(NULL, 1, 0.5, 1.0, &w, NULL, NULL), SPHSTAB_EINVAL, "NULL kernel");
  check_int(sphstab_kernel_eval(k, 0, 0.5, 1.0, &w, NULL, NULL), SPHSTAB_EINVAL, "dim 0");
  check_int(sphstab_kernel_eval(k, 4, 0.5, 1.0, &w, NULL, NULL), SPHSTAB_EINVAL, "dim 4");
  check_int(sphstab_kernel_eval(k, 1, -0.5, 1.0, &w, NULL, NULL), SPHSTAB_EDOM, "u < 0");
  check_int(sphstab_kernel_eval(k, 1, (double)NAN, 1.0, &w, NULL, NULL), SPHSTAB_EDOM, "u NaN");
  check_int(sphstab_kernel_eval(k, 1, 0.5, 0.0, &w, NULL, NULL), SPHSTAB_EDOM, "h = 0");
  check_int(sphstab_kernel_eval(k, 1, 0.5, -1.0, &w, NULL, NULL), SPHSTAB_EDOM, "h < 0");
  check_int(sphstab_kernel_eval(k, 1, 0.5, (double)INFINITY, &w, NULL, NULL), SPHSTAB_EDOM, "h inf");
  check_int(sphstab_kernel_eval(k, 3, 0.5, 1e-120, &w, NULL, NULL), SPHSTAB_EDOM, "h^-5 overflows");
  check_true(w == 7.0, "no output written on failure");
  check_int(sphstab_kernel_eval(k, 1, 0.5, 1.0, NULL, NULL, NULL), SPHSTAB_OK, "NULL outputs");
  test_end();
}

/* Support-radius to Dehnen & Aly h ratios from exact moments (sympy,
 * tools/derive_kernels.py): H/h_DA = 1/sigma, with sigma^2 = (1/d) int |x|^2 W
 * = 1/3, 31/98, 3/10 for the cubic in 1D, 2D, 3D and 4/15 for Wendland C2
 * in 3D (sqrt 3 = 1.732 is the familiar 1D cubic value). */
static void test_conversions(void)
{
  const sphstab_kernel *k = sphstab_kernel_find("cubic");
  const sphstab_kernel *w2 = sphstab_kernel_find("wendland-c2");
  test_begin("smoothing-length conversions (support radius, Dehnen & Aly)");
  check_rel(2.0 * sphstab_h_from_dehnen_aly(k, 1, 1.0), sqrt(3.0), 1e-12, "cubic 1D");
  check_rel(2.0 * sphstab_h_from_dehnen_aly(k, 2, 1.0), sqrt(98.0 / 31.0), 1e-12, "cubic 2D");
  check_rel(2.0 * sphstab_h_from_dehnen_aly(k, 3, 1.0), sqrt(10.0 / 3.0), 1e-12, "cubic 3D");
  check_rel(2.0 * sphstab_h_from_dehnen_aly(w2, 3, 1.0), sqrt(15.0 / 4.0), 1e-12, "C2 3D");
  check_rel(sphstab_h_from_dehnen_aly(k, 1, 2.385), 2.385 * sphstab_h_from_dehnen_aly(k, 1, 1.0),
            1e-14, "linear in h");
  check_rel(sphstab_h_from_support_radius(k, 2.385), 2.385 / 2.0, 1e-15, "support radius, cubic");
  check_rel(sphstab_h_from_support_radius(sphstab_kernel_find("quintic"), 2.385), 2.385 / 3.0,
            1e-15, "support radius, quintic");
  check_true(isnan(sphstab_h_from_support_radius(NULL, 1.0)), "NULL");
  check_true(isnan(sphstab_h_from_support_radius(k, -1.0)), "negative");
  check_true(isnan(sphstab_h_from_dehnen_aly(k, 0, 1.0)), "dim 0");
  check_true(isnan(sphstab_h_from_dehnen_aly(k, 1, (double)NAN)), "NaN");
  test_end();
}

/* User-defined kernels: Wendland C6 1D (smooth on its support, no interior
 * breaks) given as f alone, and as f with f'.  Tolerances are the accuracy
 * the header states: C_d to 1e-12 relative (CQUAD), f' to 1e-9 and f'' to
 * 1e-6 of their maxima from f alone, f'' to 1e-9 from f'. */
static double c6(double q, void *data)
{
  double t = 1 - q / 2, t2 = t * t;
  (void)data;
  return t2 * t2 * t2 * t * (1 + q * (3.5 + q * (4.75 + 2.625 * q)));
}

static double c6d(double q, void *data)
{
  double t = 1 - q / 2, t2 = t * t;
  (void)data;
  return -0.375 * q * (12 + q * (36 + 35 * q)) * t2 * t2 * t2;
}

static double cubic_f(double q, void *data)
{
  (void)data;
  return q < 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2 - q) * (2 - q) * (2 - q);
}

static double bad_f(double q, void *data)
{
  (void)data;
  (void)q;
  return -1.0;
}

static void test_user(void)
{
  const sphstab_kernel *ref = sphstab_kernel_find("wendland-c6");
  sphstab_kernel_def def;
  sphstab_kernel *k1, *k2, *k3;
  sphstab_kernel_info info;
  int st, j;
  double m1 = 0, m2 = 0;
  test_begin("user-defined kernels: numerical derivatives and normalisation");
  memset(&def, 0, sizeof def);
  def.name = "my-c6";
  def.support = 2.0;
  def.f = c6;
  k1 = sphstab_kernel_alloc(&def, &st);
  check_int(st, SPHSTAB_OK, "alloc f only");
  def.df = c6d;
  k2 = sphstab_kernel_alloc(&def, &st);
  check_int(st, SPHSTAB_OK, "alloc f, f'");
  if (k1 && k2) {
    sphstab_kernel_get_info(k1, &info);
    check_true(info.user && info.numeric_df && info.numeric_d2f, "info flags");
    check_true(strcmp(info.name, "my-c6") == 0, "name copied");
    check_rel(info.norm[0], 55.0 / 64.0, 1e-12, "C_1 by CQUAD");
    check_true(info.norm_abserr[0] < 1e-12, "C_1 error estimate");
    for (j = 0; j <= 200; j++) {
      double w[3];
      sphstab_kernel_eval(ref, 1, 2.0 * j / 200.0, 1.0, &w[0], &w[1], &w[2]);
      m1 = fmax(m1, fabs(w[1]));
      m2 = fmax(m2, fabs(w[2]));
    }
    for (j = 0; j < 200; j++) {
      double u = 2.0 * (j + 0.29) / 200.0, a[3], b[3], c[3];
      sphstab_kernel_eval(ref, 1, u, 1.0, &a[0], &a[1], &a[2]);
      sphstab_kernel_eval(k1, 1, u, 1.0, &b[0], &b[1], &b[2]);
      sphstab_kernel_eval(k2, 1, u, 1.0, &c[0], &c[1], &c[2]);
      check_rel(b[0], a[0], 1e-12, "W at %g", u);
      check_abs(b[1], a[1], 1e-9 * m1, "W' (numerical) at %g", u);
      check_abs(b[2], a[2], 1e-6 * m2, "W'' (numerical from f) at %g", u);
      check_abs(c[2], a[2], 1e-9 * m2, "W'' (numerical from f') at %g", u);
    }
    check_rel(sphstab_odd_w2_sum(k2, 1.3), sphstab_odd_w2_sum(ref, 1.3), 1e-8, "Sigma");
  }
  sphstab_kernel_free(k1);
  sphstab_kernel_free(k2);
  /* The cubic given by f alone: its C_d by CQUAD through the kink at q = 1. */
  memset(&def, 0, sizeof def);
  def.support = 2.0;
  def.f = cubic_f;
  k3 = sphstab_kernel_alloc(&def, &st);
  check_int(st, SPHSTAB_OK, "alloc cubic f");
  if (k3) {
    sphstab_kernel_get_info(k3, &info);
    check_true(strcmp(info.name, "user") == 0, "default name");
    check_rel(info.norm[0], 2.0 / 3.0, 1e-12, "cubic C_1");
    check_rel(info.norm[1], 10.0 / (7.0 * M_PI), 1e-12, "cubic C_2");
    check_rel(info.norm[2], 1.0 / M_PI, 1e-12, "cubic C_3");
  }
  sphstab_kernel_free(k3);
  /* Given normalisations are used as they are. */
  def.norm[0] = 0.5;
  def.norm[1] = 0.25;
  def.norm[2] = 0.125;
  k3 = sphstab_kernel_alloc(&def, &st);
  if (k3) {
    sphstab_kernel_get_info(k3, &info);
    check_true(info.norm[0] == 0.5 && info.norm[2] == 0.125, "given C_d kept");
  }
  sphstab_kernel_free(k3);
  /* Bad definitions. */
  check_true(sphstab_kernel_alloc(NULL, &st) == NULL && st == SPHSTAB_EINVAL, "NULL def");
  memset(&def, 0, sizeof def);
  def.support = 2.0;
  check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EINVAL, "NULL f");
  def.f = cubic_f;
  def.support = -1.0;
  check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EDOM, "negative support");
  def.support = (double)NAN;
  check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EDOM, "NaN support");
  def.support = 2.0;
  def.norm[1] = -1.0;
  check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EDOM, "negative norm");
  def.norm[1] = 0.0;
  def.f = bad_f;
  check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EDOM, "negative integral");
  sphstab_kernel_free(NULL);
  sphstab_kernel_free((sphstab_kernel *)sphstab_kernel_find("cubic")); /* a no-op */
  check_true(sphstab_kernel_find("cubic") != NULL, "table entry survives free");
  test_end();
}

/* White box: the f and f' of the integrator's pair loops (kernel.h's
 * inline B-splines for a kernel with inl, the table's fd otherwise) are
 * fn's to the bit, for every table kernel and dimension, on a grid of q
 * over the support and at its breaks; every table kernel has one of
 * them (the pair loops need no f''). */
static void test_fd(void)
{
  size_t i, b;
  int d, j;
  test_begin("kernels: the pair loops' f and f' (inline or fd) are fn's bit for bit");
  for (i = 0; i < sphstab_kernel_count(); i++) {
    const sphstab_kernel *k = sphstab_kernel_get(i);
    check_true(k->inl != SPHSTAB__INL_NONE || (k->fd[0] && k->fd[1] && k->fd[2]),
               "%s has an inline f, f' or fd in every dimension", k->name);
    for (d = 0; d < 3; d++)
      for (j = 0; j < 1000 + (int)k->nbreak; j++) {
        double q, o[3], g[3] = {0.0, 0.0, 0.0};
        b = (size_t)(j - 1000);
        q = j < 1000 ? k->kappa * ((double)j + 0.385) / 1000.0 : k->breaks[b];
        if (!(q < k->kappa))
          continue;
        k->fn[d](k, q, o);
        if (k->inl == SPHSTAB__INL_CUBIC) {
          sphstab__cubic_fd(q, &g[0], &g[1]);
        } else if (k->inl == SPHSTAB__INL_QUARTIC || k->inl == SPHSTAB__INL_QUINTIC) {
          sphstab__bspline_fd(k->inl == SPHSTAB__INL_QUINTIC, q, &g[0], &g[1], &g[2]);
          check_true(g[2] == o[2], "%s d %d q %.17g: f'' %.17g, fn %.17g", k->name, d + 1, q, g[2],
                     o[2]);
        } else if (k->fd[d]) {
          k->fd[d](k, q, g);
        }
        check_true(g[0] == o[0] && g[1] == o[1],
                   "%s d %d q %.17g: f, f' %.17g %.17g, fn %.17g %.17g", k->name, d + 1, q, g[0],
                   g[1], o[0], o[1]);
      }
  }
  test_end();
}

int main(void)
{
  size_t i;
  gsl_set_error_handler_off();
  for (i = 0; i < NGAUSS; i++)
    if ((gauss[i] = sphstab_kernel_gaussian_alloc(gauss_cut[i], NULL)) == NULL)
      return 1;
  test_table();
  test_norm();
  test_derivatives();
  test_continuity();
  test_outside();
  test_inflection();
  test_sigma();
  test_eval_errors();
  test_conversions();
  test_user();
  test_fd();
  for (i = 0; i < NGAUSS; i++)
    sphstab_kernel_free(gauss[i]);
  return check_summary();
}
