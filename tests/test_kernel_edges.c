/* test_kernel_edges.c: kernels at the edges: extreme supports and sizes, bounded work, non-finite values, conversions. */
#define _POSIX_C_SOURCE 200809L
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "sphstab.h"

/*
 * Each test here failed (or hung) before the fix it guards; `test_kernel_edges
 * NAME` runs only the tests whose name contains NAME.  A watchdog alarm turns
 * a hang into a failure of the whole program (run.sh reports its exit
 * status): every test together takes well under a second.
 *
 * Expected values are closed forms.  The test kernel is f(q) = A (1 -
 * q/kappa)^3 on [0, kappa), whose moments are Beta functions:
 *   int_0^kappa q^(d-1) f dq = A kappa^d B(d, 4),  B(1,4) = 1/4, B(2,4) = 1/20,
 *   B(3,4) = 1/60, so C_1 = 2/(A kappa), C_2 = 10/(pi A kappa^2),
 *   C_3 = 15/(pi A kappa^3); and sigma^2 = kappa^2 B(d+2,4)/(d B(d,4)) =
 *   kappa^2/15, kappa^2/14, kappa^2/14 for d = 1, 2, 3.
 * Tolerance NORM_TOL = 1e-12 relative: the accuracy the header states for
 * C_d by quadrature (CQUAD integrates this cubic polynomial to a few eps;
 * the closed forms are a few roundings).
 */

#define NORM_TOL 1e-12
#define WATCHDOG_SECONDS 60

typedef struct {
  double kappa, amp;
  long calls;            /* calls of f, f' and f'' */
  double nan_lo, nan_hi; /* the callbacks in nan_in are NaN for nan_lo <= q/kappa < nan_hi */
  unsigned nan_in;       /* 1 f, 2 f', 4 f'' */
  long outside;          /* calls at a q outside [0, kappa) */
} cubic_data;

/* 1 if callback `which` of c returns NaN at q. */
static int is_nan_at(cubic_data *c, unsigned which, double q)
{
  double r = q / c->kappa;
  if (!(q >= 0.0 && q < c->kappa))
    c->outside++;
  return (c->nan_in & which) && r >= c->nan_lo && r < c->nan_hi;
}

static double cub_f(double q, void *data)
{
  cubic_data *c = (cubic_data *)data;
  double t = 1.0 - q / c->kappa;
  c->calls++;
  if (is_nan_at(c, 1u, q))
    return (double)NAN;
  return c->amp * t * t * t;
}

static double cub_df(double q, void *data)
{
  cubic_data *c = (cubic_data *)data;
  double t = 1.0 - q / c->kappa;
  c->calls++;
  if (is_nan_at(c, 2u, q))
    return (double)NAN;
  return -3.0 * c->amp * t * t / c->kappa;
}

static double cub_d2f(double q, void *data)
{
  cubic_data *c = (cubic_data *)data;
  double t = 1.0 - q / c->kappa;
  c->calls++;
  if (is_nan_at(c, 4u, q))
    return (double)NAN;
  return 6.0 * c->amp * t / c->kappa / c->kappa;
}

static void cubic_def(sphstab_kernel_def *def, cubic_data *c, double kappa, double amp)
{
  memset(c, 0, sizeof *c);
  c->kappa = kappa;
  c->amp = amp;
  c->nan_lo = c->nan_hi = 2.0; /* never */
  memset(def, 0, sizeof *def);
  def->name = "edge-cubic";
  def->support = kappa;
  def->f = cub_f;
  def->data = c;
}

/* C_d of the test kernel, dividing one factor at a time (no overflow). */
static double cubic_norm(int d, double kappa, double amp)
{
  double c = (d == 1 ? 2.0 : d == 2 ? 10.0 / M_PI : 15.0 / M_PI) / amp;
  int i;
  for (i = 0; i < d; i++)
    c /= kappa;
  return c;
}

static const double sigma2_over_kappa2[3] = {1.0 / 15.0, 1.0 / 14.0, 1.0 / 14.0};

static const char *only = NULL;
static int wanted(const char *name) { return only == NULL || strstr(name, only) != NULL; }

/* Supports from 1e-100 to 1e102 (every C_d representable): the
 * normalisations and the Dehnen & Aly conversion are scale-free.  Before the
 * fix, alloc or h_from_dehnen_aly never returned from CQUAD for supports
 * from about 1e50 (q^4 f overflows CQUAD's squared coefficients). */
static void test_extreme_support(void)
{
  static const double kap[] = {1e-100, 1e-30, 2.385, 1e30, 1e50, 1e77, 1e90, 1e95, 1e100, 1e101,
                               1e102};
  size_t i;
  if (!wanted("extreme_support"))
    return;
  test_begin("user kernel of support 1e-100 .. 1e102: exact C_d and Dehnen & Aly h");
  for (i = 0; i < sizeof kap / sizeof kap[0]; i++) {
    sphstab_kernel_def def;
    cubic_data c;
    sphstab_kernel *k;
    sphstab_kernel_info info;
    int st = -1, d;
    cubic_def(&def, &c, kap[i], 1.0);
    k = sphstab_kernel_alloc(&def, &st);
    check_int(st, SPHSTAB_OK, "alloc, support %g", kap[i]);
    if (k == NULL)
      continue;
    sphstab_kernel_get_info(k, &info);
    check_true(c.outside == 0, "support %g: %ld calls outside [0, kappa)", kap[i], c.outside);
    for (d = 1; d <= 3; d++) {
      double want = 1.37 / (2.0 * sqrt(sigma2_over_kappa2[d - 1]));
      check_rel(info.norm[d - 1], cubic_norm(d, kap[i], 1.0), NORM_TOL, "C_%d, support %g", d,
                kap[i]);
      /* h_DA = 1.37 kappa gives h = 1.37 / (2 sqrt(sigma^2 / kappa^2)). */
      check_rel(sphstab_h_from_dehnen_aly(k, d, 1.37 * kap[i]), want, NORM_TOL,
                "h from Dehnen & Aly, %dD, support %g", d, kap[i]);
    }
    sphstab_kernel_free(k);
  }
  test_end();
}

/* Supports whose C_3 (or C_1) is not a normal double are refused with EDOM,
 * never accepted with C_d = 0 or infinity.  Before the fix: ENOCONV for a
 * kernel that converges, or a hang. */
static void test_unrepresentable_norm(void)
{
  static const double kap[] = {1e-110, 1e-104, 1e104, 1e120, 1e200, 1e300, DBL_MAX};
  size_t i;
  if (!wanted("unrepresentable_norm"))
    return;
  test_begin("user kernel whose C_d is not representable: EDOM");
  for (i = 0; i < sizeof kap / sizeof kap[0]; i++) {
    sphstab_kernel_def def;
    cubic_data c;
    sphstab_kernel *k;
    int st = -1;
    cubic_def(&def, &c, kap[i], 1.0);
    check_true(sphstab_kernel_alloc(&def, &st) == NULL, "no kernel, support %g", kap[i]);
    check_int(st, SPHSTAB_EDOM, "status, support %g", kap[i]);
    /* With the norms given, every support is accepted, and f is still
     * called only inside it (kappa i would overflow at DBL_MAX). */
    def.norm[0] = def.norm[1] = def.norm[2] = 1.0;
    c.outside = 0;
    k = sphstab_kernel_alloc(&def, &st);
    check_int(st, SPHSTAB_OK, "norms given, support %g", kap[i]);
    check_true(c.outside == 0, "support %g: %ld calls outside [0, kappa)", kap[i], c.outside);
    sphstab_kernel_free(k);
  }
  test_end();
}

/* An f of size 1e300 or 1e-300: the integrand is scaled to order one.
 * Before the fix CQUAD's squared coefficients overflowed (1e300) or the
 * error test lost every digit (1e-300). */
static void test_extreme_amplitude(void)
{
  static const double amp[] = {1e-300, 1e-150, 1e150, 1e300};
  size_t i;
  if (!wanted("extreme_amplitude"))
    return;
  test_begin("user kernel with f of size 1e-300 .. 1e300: exact C_d");
  for (i = 0; i < sizeof amp / sizeof amp[0]; i++) {
    sphstab_kernel_def def;
    cubic_data c;
    sphstab_kernel *k;
    sphstab_kernel_info info;
    int st = -1, d;
    cubic_def(&def, &c, 2.385, amp[i]);
    k = sphstab_kernel_alloc(&def, &st);
    check_int(st, SPHSTAB_OK, "alloc, f of size %g", amp[i]);
    if (k == NULL)
      continue;
    sphstab_kernel_get_info(k, &info);
    for (d = 1; d <= 3; d++)
      check_rel(info.norm[d - 1], cubic_norm(d, 2.385, amp[i]), NORM_TOL, "C_%d, f of size %g",
                d, amp[i]);
    sphstab_kernel_free(k);
  }
  test_end();
}

/* Deterministic noise in [0, 1) from the bits of q (splitmix64). */
static double noise(double q)
{
  uint64_t z;
  memcpy(&z, &q, sizeof z);
  z += 0x9e3779b97f4a7c15u;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  z ^= z >> 31;
  return (double)(z >> 11) * 0x1.0p-53;
}

static long noise_calls;

static double noisy_f(double q, void *data)
{
  noise_calls++;
  return *(const double *)data * (1.0 + 0.5 * noise(q));
}

/* Bounded work: an f that no quadrature can integrate to 1e-12 (noise of
 * relative size 1/3 at every point), of size 1 and of size 1e300, ends with
 * ENOCONV after at most the number of calls the header states.  Before the
 * fix CQUAD made 141800 calls for the first (it stops only when its
 * intervals reach the width of an ulp) and never returned for the second
 * (its squared coefficients overflow, so its error estimate is infinite). */
static void test_bounded_work(void)
{
  static const double amp[] = {1.0, 1e300};
  size_t i;
  if (!wanted("bounded_work"))
    return;
  test_begin("a user kernel CQUAD cannot integrate: ENOCONV within the stated number of calls");
  for (i = 0; i < sizeof amp / sizeof amp[0]; i++) {
    sphstab_kernel_def def;
    int st = -1;
    memset(&def, 0, sizeof def);
    def.support = 2.385;
    def.f = noisy_f;
    def.data = (void *)&amp[i];
    noise_calls = 0;
    check_true(sphstab_kernel_alloc(&def, &st) == NULL, "no kernel, noise of size %g", amp[i]);
    check_int(st, SPHSTAB_ENOCONV, "status, noise of size %g", amp[i]);
    check_true(noise_calls <= SPHSTAB_KERNEL_ALLOC_MAX_CALLS, "%ld calls of f, at most %ld",
               noise_calls, (long)SPHSTAB_KERNEL_ALLOC_MAX_CALLS);
    printf("  noise of size %g: %ld calls of f\n", amp[i], noise_calls);
  }
  test_end();
}

/* The calls ordinary kernels need stay far below the bounds (so that the
 * bounds never refuse a good kernel): the test kernel given as f alone and
 * as f with f', at support 2.385, and the cubic spline given as f alone (a
 * kink at q = 1).  The calls of the sampling are counted with the norms
 * given; the quadratures' calls are the rest.  A tenth of the bound per
 * quadrature is the margin asked for. */
static double cubic_spline(double q, void *data)
{
  long *calls = (long *)data;
  (*calls)++;
  return q < 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2 - q) * (2 - q) * (2 - q);
}

static void count_calls(sphstab_kernel_def *def, long *calls, const char *what)
{
  sphstab_kernel *k;
  long sampling, quad;
  int st = -1;
  def->norm[0] = def->norm[1] = def->norm[2] = 1.0;
  *calls = 0;
  k = sphstab_kernel_alloc(def, &st);
  sampling = *calls;
  sphstab_kernel_free(k);
  check_int(st, SPHSTAB_OK, "%s, norms given", what);
  def->norm[0] = def->norm[1] = def->norm[2] = 0.0;
  *calls = 0;
  k = sphstab_kernel_alloc(def, &st);
  quad = *calls - sampling;
  sphstab_kernel_free(k);
  check_int(st, SPHSTAB_OK, "%s, norms computed", what);
  check_true(sampling <= 41L * SPHSTAB_KERNEL_SAMPLES, "%s: %ld calls to sample", what, sampling);
  check_true(quad <= 3L * SPHSTAB_KERNEL_QUAD_MAX_CALLS / 10, "%s: %ld calls for 3 quadratures",
             what, quad);
  printf("  %s: %ld calls to sample, %ld for the 3 quadratures\n", what, sampling, quad);
}

static void test_ordinary_work(void)
{
  sphstab_kernel_def def;
  cubic_data c;
  long calls = 0;
  if (!wanted("ordinary_work"))
    return;
  test_begin("ordinary user kernels: calls of the callbacks far below the bounds");
  cubic_def(&def, &c, 2.385, 1.0);
  count_calls(&def, &c.calls, "polynomial, f alone");
  def.df = cub_df;
  count_calls(&def, &c.calls, "polynomial, f and f'");
  memset(&def, 0, sizeof def);
  def.support = 2.0;
  def.f = cubic_spline;
  def.data = &calls;
  count_calls(&def, &calls, "cubic spline, f alone");
  test_end();
}

/* Non-finite values at the points the header names are refused (EDOM),
 * whether C_d is computed or given, and whichever callback returns them.
 * Before the fix CQUAD dropped the NaN points and the kernel was accepted
 * with a wrong normalisation. */
static void test_nonfinite(void)
{
  static const struct {
    double lo, hi;
    const char *what;
  } part[] = {
      {0.3, 0.35, "NaN on [0.3, 0.35) kappa"},
      {0.0, 1e-300, "NaN at q = 0 only"},
      {0.5, 0.5 + 1e-15, "NaN at q = kappa/2 only (a sample point)"},
      {1022.5 / 1024.0, 1.0, "NaN on [1022.5/1024, 1) kappa (the last sample point)"},
  };
  static const char *const who[] = {"f (f', f'' numerical)", "f' (f'' given)", "f'' (f' given)",
                                     "f' (f'' numerical)"};
  size_t i;
  int given, cb;
  if (!wanted("nonfinite"))
    return;
  test_begin("user kernel with a non-finite f, f' or f'' at a sampled point: EDOM");
  for (i = 0; i < sizeof part / sizeof part[0]; i++) {
    for (given = 0; given < 2; given++) {
      for (cb = 0; cb < 4; cb++) {
        sphstab_kernel_def def;
        cubic_data c;
        int st = -1;
        cubic_def(&def, &c, 2.385, 1.0);
        c.nan_lo = part[i].lo;
        c.nan_hi = part[i].hi;
        c.nan_in = cb == 0 ? 1u : cb == 1 || cb == 3 ? 2u : 4u;
        if (cb > 0)
          def.df = cub_df;
        if (cb == 1 || cb == 2)
          def.d2f = cub_d2f;
        if (given)
          def.norm[0] = def.norm[1] = def.norm[2] = 1.0;
        check_true(sphstab_kernel_alloc(&def, &st) == NULL, "%s in %s, norms %s: no kernel",
                   part[i].what, who[cb], given ? "given" : "computed");
        check_int(st, SPHSTAB_EDOM, "%s in %s, norms %s: status", part[i].what, who[cb],
                  given ? "given" : "computed");
      }
    }
  }
  {
    /* An infinite f at q = 0, with a divergent integral: EDOM (the
     * value), not ENOCONV. */
    sphstab_kernel_def def;
    cubic_data c;
    int st = -1;
    cubic_def(&def, &c, 2.385, (double)INFINITY);
    check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EDOM, "f = inf: EDOM");
  }
  test_end();
}

/* A NaN between the sample points is not seen at allocation; evaluating
 * the kernel there reports EDOM instead of returning NaN.  Before the fix
 * sphstab_kernel_eval returned OK with W = NaN. */
static void test_eval_nonfinite(void)
{
  sphstab_kernel_def def;
  cubic_data c;
  sphstab_kernel *k;
  int st = -1, d;
  if (!wanted("eval_nonfinite"))
    return;
  test_begin("kernel_eval of a user kernel that is NaN between sample points: EDOM");
  cubic_def(&def, &c, 2.385, 1.0);
  def.df = cub_df;
  def.d2f = cub_d2f;
  def.norm[0] = def.norm[1] = def.norm[2] = 1.0; /* no quadrature */
  c.nan_lo = 512.25 / 1024.0;
  c.nan_hi = 512.5 / 1024.0;
  c.nan_in = 7u;
  k = sphstab_kernel_alloc(&def, &st);
  check_int(st, SPHSTAB_OK, "alloc: the NaN lies between sample points");
  for (d = 1; d <= 3 && k; d++) {
    double w = 7.0, dw = 7.0, d2w = 7.0;
    check_int(sphstab_kernel_eval(k, d, 2.385 * 512.4 / 1024.0, 1.0, &w, &dw, &d2w),
              SPHSTAB_EDOM, "eval in the NaN range, %dD", d);
    check_true(w == 7.0 && dw == 7.0 && d2w == 7.0, "outputs untouched");
    check_int(sphstab_kernel_eval(k, d, 2.385 * 0.25, 1.0, &w, &dw, &d2w), SPHSTAB_OK,
              "eval elsewhere, %dD", d);
  }
  sphstab_kernel_free(k);
  test_end();
}

/* Conversions return NaN, never 0 or a subnormal, when the result is not
 * representable or cannot be computed.  Before the fix h_from_dehnen_aly
 * returned 0 when the moment overflowed (given norms, support 1e200) and
 * both conversions returned 0 when the result underflowed. */
static void test_conversions_nan(void)
{
  sphstab_kernel_def def;
  cubic_data c;
  sphstab_kernel *k;
  const sphstab_kernel *cubic = sphstab_kernel_find("cubic");
  int st = -1, d;
  if (!wanted("conversions_nan"))
    return;
  test_begin("conversions return NaN when they cannot compute");
  /* Support 1e200 with given norms: C_d kappa^d overflows. */
  cubic_def(&def, &c, 1e200, 1.0);
  def.norm[0] = def.norm[1] = def.norm[2] = 1.0;
  k = sphstab_kernel_alloc(&def, &st);
  check_int(st, SPHSTAB_OK, "alloc with given norms");
  for (d = 1; d <= 3 && k; d++)
    check_true(isnan(sphstab_h_from_dehnen_aly(k, d, 1.0)), "Dehnen & Aly, %dD, moment overflows",
               d);
  sphstab_kernel_free(k);
  /* Support 1e100 (valid): results below DBL_MIN are NaN, not 0. */
  cubic_def(&def, &c, 1e100, 1.0);
  k = sphstab_kernel_alloc(&def, &st);
  check_int(st, SPHSTAB_OK, "alloc, support 1e100");
  if (k) {
    check_true(isnan(sphstab_h_from_support_radius(k, 1e-250)), "support radius: underflow");
    check_true(isnan(sphstab_h_from_dehnen_aly(k, 1, 1e-250)), "Dehnen & Aly: underflow");
    check_rel(sphstab_h_from_support_radius(k, 2.385e100), 2.385, 1e-15, "support radius");
  }
  sphstab_kernel_free(k);
  /* Support 1e-100: results above DBL_MAX are NaN, not infinity. */
  cubic_def(&def, &c, 1e-100, 1.0);
  k = sphstab_kernel_alloc(&def, &st);
  check_int(st, SPHSTAB_OK, "alloc, support 1e-100");
  if (k) {
    check_true(isnan(sphstab_h_from_support_radius(k, 1e250)), "support radius: overflow");
    check_true(isnan(sphstab_h_from_dehnen_aly(k, 3, 1e250)), "Dehnen & Aly: overflow");
  }
  sphstab_kernel_free(k);
  /* Built-in kernels: the smallest and largest lengths. */
  check_true(isnan(sphstab_h_from_support_radius(cubic, DBL_MIN)), "support radius DBL_MIN");
  check_true(isnan(sphstab_h_from_dehnen_aly(cubic, 1, nextafter(0.0, 1.0))), "Dehnen & Aly 5e-324");
  check_rel(sphstab_h_from_dehnen_aly(cubic, 1, DBL_MAX), DBL_MAX * (sqrt(3.0) / 2.0), 1e-12,
            "Dehnen & Aly DBL_MAX, cubic 1D (h = sqrt(3)/2 h_DA)");
  check_rel(sphstab_h_from_dehnen_aly(cubic, 1, 1e300), 1e300 * sqrt(3.0) / 2.0, 1e-12,
            "Dehnen & Aly 1e300, cubic 1D");
  test_end();
}

int main(int argc, char **argv)
{
  if (argc > 1)
    only = argv[1];
  alarm(WATCHDOG_SECONDS);
  test_extreme_support();
  test_unrepresentable_norm();
  test_extreme_amplitude();
  test_bounded_work();
  test_ordinary_work();
  test_nonfinite();
  test_eval_nonfinite();
  test_conversions_nan();
  return check_summary();
}
