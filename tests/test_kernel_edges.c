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
#include "kernel/kernel.h" /* sphstab__kernel_floors */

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
  static const double kap[] = {1e-100, 1e-30, 2.385, 1e30,  1e50, 1e77,
                               1e90,   1e95,  1e100, 1e101, 1e102};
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
      check_rel(info.norm[d - 1], cubic_norm(d, 2.385, amp[i]), NORM_TOL, "C_%d, f of size %g", d,
                amp[i]);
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
    check_int(sphstab_kernel_eval(k, d, 2.385 * 512.4 / 1024.0, 1.0, &w, &dw, &d2w), SPHSTAB_EDOM,
              "eval in the NaN range, %dD", d);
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
  check_true(isnan(sphstab_h_from_dehnen_aly(cubic, 1, nextafter(0.0, 1.0))),
             "Dehnen & Aly 5e-324");
  check_rel(sphstab_h_from_dehnen_aly(cubic, 1, DBL_MAX), DBL_MAX * (sqrt(3.0) / 2.0), 1e-12,
            "Dehnen & Aly DBL_MAX, cubic 1D (h = sqrt(3)/2 h_DA)");
  check_rel(sphstab_h_from_dehnen_aly(cubic, 1, 1e300), 1e300 * sqrt(3.0) / 2.0, 1e-12,
            "Dehnen & Aly 1e300, cubic 1D");
  test_end();
}

/* ------------------------------------------------------------------------ */
/* The Gaussian with a chosen truncation                                     */

/* 1 if a and b are the same double, bit for bit. */
static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

#define NOUT 64 /* room for the outputs of scene_outputs */

/* Every output of a scene of kernel k, into out[] (statuses as doubles);
 * returns how many.  out[0] is the status of the scene, out[5] the verdict. */
static size_t scene_outputs(const sphstab_kernel *k, double eta, double rho0, sphstab_form form,
                            sphstab_density density, double alpha, double *out)
{
  static const double theta[] = {0.0, 0.3, 1.1, 2.385, 3.0, M_PI};
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_verdict v = SPHSTAB_STABLE;
  size_t n = 0, i, m = 0;
  int st = -1;
  memset(out, 0, NOUT * sizeof *out);
  sphstab_params_init(&p);
  p.kernel = k;
  p.h = eta * p.dx;
  p.rho0 = rho0;
  p.form = form;
  p.density = density;
  p.alpha = alpha;
  sc = sphstab_scene_alloc(&p, &st);
  out[0] = st;
  if (sc == NULL)
    return 1;
  out[1] = sphstab_criterion(sc, &out[2]);
  out[3] = sphstab_stability(sc, &v, &out[4]);
  out[5] = v;
  out[6] = sphstab_max_growth(sc, &out[7], &out[8]);
  out[9] = (double)sphstab_scene_shells(sc);
  n = 10;
  for (i = 0; i < sizeof theta / sizeof theta[0]; i++) {
    double re[3] = {0, 0, 0}, im[3] = {0, 0, 0};
    out[n] = sphstab_rs(sc, theta[i], &out[n + 1], &out[n + 2]);
    out[n + 3] = sphstab_eigenvalues(sc, theta[i], re, im, &m);
    out[n + 4] = re[0];
    out[n + 5] = im[0];
    out[n + 6] = re[1];
    n += 7;
  }
  sphstab_scene_free(sc);
  return n;
}

/* gaussian_alloc(3) against the built-in "gaussian": the kernel's data,
 * W, W', W'' in 1D, 2D, 3D on a fine grid (including the edge and beyond),
 * Sigma(h/dx) on a grid with shells on the edge (h/dx = 1, 2: j = 3, 6 at
 * q = 3), every output of scenes over forms, densities, strains and
 * viscosity, and a simulation: all identical bit for bit. */
static void test_gaussian_same(void)
{
  static const double etas[] = {0.37, 1.0, 1.3, 1.5, 2.0, 2.15, 2.385, 3.0, 4.7};
  const sphstab_kernel *ref = sphstab_kernel_find("gaussian");
  sphstab_kernel *g;
  sphstab_kernel_info a, b;
  int st = -1, d, j, f, e;
  size_t i;
  long differ = 0, nscene = 0;
  if (!wanted("gaussian_same"))
    return;
  test_begin("gaussian_alloc(3) is the built-in gaussian, bit for bit");
  g = sphstab_kernel_gaussian_alloc(3.0, &st);
  check_int(st, SPHSTAB_OK, "alloc");
  if (g == NULL) {
    test_end();
    return;
  }
  sphstab_kernel_get_info(ref, &a);
  sphstab_kernel_get_info(g, &b);
  check_true(strcmp(b.name, "gaussian-3") == 0, "name %s", b.name);
  check_true(strcmp(a.description, b.description) == 0, "description: %s", b.description);
  check_true(same(a.support, b.support) && a.nbreak == b.nbreak && same(a.breaks[0], b.breaks[0]),
             "support and breaks");
  for (d = 0; d < 3; d++)
    check_true(same(a.norm[d], b.norm[d]) && b.norm_abserr[d] == 0.0, "C_%d: %.17g, table %.17g",
               d + 1, b.norm[d], a.norm[d]);
  check_true(a.edge_continuous == b.edge_continuous && b.user == 0 && b.numeric_df == 0 &&
                 b.numeric_d2f == 0,
             "flags");
  for (d = 1; d <= 3; d++)
    for (j = 0; j <= 4000; j++) {
      double u = 3.5 * 1.37 * j / 4000.0, x[3], y[3];
      int s1 = sphstab_kernel_eval(ref, d, u, 1.37, &x[0], &x[1], &x[2]);
      int s2 = sphstab_kernel_eval(g, d, u, 1.37, &y[0], &y[1], &y[2]);
      differ += s1 != s2 || !same(x[0], y[0]) || !same(x[1], y[1]) || !same(x[2], y[2]);
    }
  for (d = 1; d <= 3; d++) {
    double x[3], y[3];
    sphstab_kernel_eval(ref, d, 3.0, 1.0, &x[0], &x[1], &x[2]); /* exactly on the edge */
    sphstab_kernel_eval(g, d, 3.0, 1.0, &y[0], &y[1], &y[2]);
    differ += !same(x[0], y[0]) || !same(x[1], y[1]) || !same(x[2], y[2]);
  }
  check_true(differ == 0, "W, W', W'': %ld points differ", differ);
  differ = 0;
  for (j = 0; j <= 3000; j++) {
    double eta = 0.3 + j / 1000.0;
    differ += !same(sphstab_odd_w2_sum(ref, eta), sphstab_odd_w2_sum(g, eta));
  }
  check_true(differ == 0, "Sigma: %ld of 3001 h/dx differ", differ);
  differ = 0;
  for (f = 0; f < 4; f++)
    for (e = 0; e < 3; e++)
      for (j = 0; j < (int)(sizeof etas / sizeof etas[0]); j++)
        for (i = 0; i < 3; i++) {
          double x[NOUT], y[NOUT];
          double rho0 = i == 0 ? 0.96 : i == 1 ? 1.04 : 1.0, alpha = i == 2 ? 0.7 : 0.0;
          size_t nx, ny, m;
          nx = scene_outputs(ref, etas[j], rho0, (sphstab_form)f, (sphstab_density)e, alpha, x);
          ny = scene_outputs(g, etas[j], rho0, (sphstab_form)f, (sphstab_density)e, alpha, y);
          differ += nx != ny;
          for (m = 0; m < nx && m < ny; m++)
            differ += !same(x[m], y[m]);
          nscene += x[0] == SPHSTAB_OK;
        }
  check_true(differ == 0, "scenes: %ld values differ", differ);
  check_true(nscene == 4 * 3 * 9 * 3, "%ld of %d scenes planned", nscene, 4 * 3 * 9 * 3);
  {
    /* A periodic chain at h/dx = 1.5, a kicked particle, in compression. */
    double xa[64], xb[64], va[64], vb[64];
    sphstab_params p;
    sphstab_sim *sa, *sb;
    int s1 = -1, s2 = -1;
    sphstab_params_init(&p);
    p.h = 1.5;
    p.rho0 = 0.96;
    p.kernel = ref;
    sa = sphstab_sim_alloc(&p, 64, SPHSTAB_PERIODIC, &s1);
    p.kernel = g;
    sb = sphstab_sim_alloc(&p, 64, SPHSTAB_PERIODIC, &s2);
    check_true(sa && sb, "sims: %d %d", s1, s2);
    if (sa && sb) {
      sphstab_sim_kick(sa, 20, 1e-3);
      sphstab_sim_kick(sb, 20, 1e-3);
      s1 = sphstab_sim_step(sa, 500);
      s2 = sphstab_sim_step(sb, 500);
      sphstab_sim_get_state(sa, xa, va);
      sphstab_sim_get_state(sb, xb, vb);
      check_true(s1 == s2 && memcmp(xa, xb, sizeof xa) == 0 && memcmp(va, vb, sizeof va) == 0,
                 "simulation state after 500 steps");
    }
    sphstab_sim_free(sa);
    sphstab_sim_free(sb);
  }
  sphstab_kernel_free(g);
  test_end();
}

/* C_d against a long-double evaluation of the closed forms (oracle 1) and
 * int W d^d x = 1 by composite Simpson in long double (oracle 2, which uses
 * no erf).  Tolerances: 16 eps for oracle 1 (the closed forms cost a few
 * roundings, erf and exp about 1 ulp each, and C_3's cancellation at cutoff
 * 1 doubles them); 1e-13 for oracle 2 (Simpson on 2^16 panels of a smooth
 * integrand: error ~ (c / 2^16)^4 max |fourth derivative| < 1e-16, plus
 * long-double round-off and the conversion of C_d to double, 1.1e-16). */
/* The Simpson sum of q^(d-1) e^-q^2 over panels [lo, hi) of the 2^16 on
 * [0, c], summed pairwise so that round-off grows as log n, not n (it
 * matters under valgrind, whose long double is a double). */
static long double simpson_part(long double h, int d, int lo, int hi, int n)
{
  if (hi - lo == 1) {
    long double q = h * lo, w = lo == 0 || lo == n ? 1.0L : lo % 2 ? 4.0L : 2.0L;
    long double qp = d == 1 ? 1.0L : d == 2 ? q : q * q;
    return w * qp * expl(-q * q);
  }
  return simpson_part(h, d, lo, lo + (hi - lo) / 2, n) +
         simpson_part(h, d, lo + (hi - lo) / 2, hi, n);
}

static long double simpson_moment(double c, int d)
{
  const int n = 1 << 16;
  long double h = (long double)c / n;
  return simpson_part(h, d, 0, n + 1, n) * h / 3.0L;
}

static void test_gaussian_norms(void)
{
  static const double cut[] = {1.0, 1.5, 2.0, 2.385, 3.0, 4.5, 6.0, 8.0, 13.7, 26.0};
  const long double pi = 3.141592653589793238462643383279502884L;
  size_t i;
  if (!wanted("gaussian_norms"))
    return;
  test_begin("gaussian_alloc: C_d against long-double closed forms and quadrature");
  for (i = 0; i < sizeof cut / sizeof cut[0]; i++) {
    long double c = (long double)cut[i], e = expl(-c * c), er = erfl(c);
    long double want[3];
    sphstab_kernel *g;
    sphstab_kernel_info info;
    int st = -1, d;
    want[0] = 1.0L / (sqrtl(pi) * er);
    want[1] = 1.0L / (pi * -expm1l(-c * c));
    want[2] = 1.0L / (pi * sqrtl(pi) * er - 2.0L * pi * c * e);
    g = sphstab_kernel_gaussian_alloc(cut[i], &st);
    check_int(st, SPHSTAB_OK, "alloc %g", cut[i]);
    if (g == NULL)
      continue;
    sphstab_kernel_get_info(g, &info);
    check_rel(info.support, cut[i], 0, "support %g", cut[i]);
    for (d = 1; d <= 3; d++) {
      long double surf = d == 1 ? 2.0L : d == 2 ? 2.0L * pi : 4.0L * pi;
      check_rel(info.norm[d - 1], (double)want[d - 1], 16 * DBL_EPSILON, "C_%d at cutoff %g", d,
                cut[i]);
      check_rel((double)((long double)info.norm[d - 1] * surf * simpson_moment(cut[i], d)), 1.0,
                1e-13, "int W d^%dx at cutoff %g", d, cut[i]);
      /* Untruncated, exp(-q^2) has variance 1/2 per axis: sigma^2 = 1/2,
       * h = h_DA / sqrt(2); the truncation changes it by at most about
       * c^(d+1) e^-c^2 relative (3e-13 at c = 6 in 3D, less beyond);
       * 1e-12 is CQUAD's accuracy. */
      if (cut[i] >= 6.0)
        check_rel(sphstab_h_from_dehnen_aly(g, d, 2.385), 2.385 / sqrt(2.0), 1e-12,
                  "Dehnen & Aly h, %dD, cutoff %g", d, cut[i]);
    }
    sphstab_kernel_free(g);
  }
  test_end();
}

/* Names, descriptions, the range of the cutoff and bad input. */
static void test_gaussian_input(void)
{
  static const struct {
    double c;
    const char *name;
  } ok[] = {{1.0, "gaussian-1"},
            {26.0, "gaussian-26"},
            {8.0, "gaussian-8"},
            {4.5, "gaussian-4.5"},
            {2.385, "gaussian-2.385"},
            {0.1 + 3.0, "gaussian-3.1"},
            {1.0 + DBL_EPSILON, "gaussian-1.0000000000000002"}};
  double bad[10];
  size_t i;
  if (!wanted("gaussian_input"))
    return;
  bad[0] = (double)NAN;
  bad[1] = (double)INFINITY;
  bad[2] = -(double)INFINITY;
  bad[3] = 0.0;
  bad[4] = -0.0;
  bad[5] = -3.0;
  bad[6] = nextafter(1.0, 0.0);
  bad[7] = nextafter(26.0, 27.0);
  bad[8] = 1e300;
  bad[9] = DBL_MIN;
  test_begin("gaussian_alloc: names, cutoff range and bad input");
  for (i = 0; i < sizeof ok / sizeof ok[0]; i++) {
    int st = -1;
    sphstab_kernel *g = sphstab_kernel_gaussian_alloc(ok[i].c, &st);
    sphstab_kernel_info info;
    char want[160];
    check_int(st, SPHSTAB_OK, "cutoff %.17g", ok[i].c);
    if (g == NULL)
      continue;
    sphstab_kernel_get_info(g, &info);
    check_true(strcmp(sphstab_kernel_name(g), ok[i].name) == 0, "name %s, want %s",
               sphstab_kernel_name(g), ok[i].name);
    snprintf(want, sizeof want,
             "Gaussian exp(-q^2) truncated at %sh, renormalised over the truncated support",
             ok[i].name + strlen("gaussian-"));
    check_true(strcmp(info.description, want) == 0, "description %s", info.description);
    check_true(sphstab_kernel_find(sphstab_kernel_name(g)) == NULL, "not in the table");
    check_rel(sphstab_kernel_support(g), ok[i].c, 0, "support");
    sphstab_kernel_free(g);
  }
  for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    int st = -1;
    check_true(sphstab_kernel_gaussian_alloc(bad[i], &st) == NULL, "cutoff %.17g: NULL", bad[i]);
    check_int(st, SPHSTAB_EDOM, "cutoff %.17g: status", bad[i]);
  }
  check_true(sphstab_kernel_gaussian_alloc((double)NAN, NULL) == NULL, "NULL status");
  {
    sphstab_kernel *g = sphstab_kernel_gaussian_alloc(8.0, NULL);
    check_true(g != NULL, "NULL status, good cutoff");
    sphstab_kernel_free(g);
  }
  test_end();
}

/* Sigma(h/dx) of the untruncated Gaussian by Poisson summation: the sum
 * over odd j >= 1 of g(j/eta), g = f'' = (4q^2 - 2) e^-q^2, is
 * (eta/4) sum over k in Z of (-1)^k ghat(pi k eta), ghat(w) = -w^2 sqrt(pi)
 * e^(-w^2/4), i.e. the sum over k >= 1 of (-1)^(k+1) (eta/2) sqrt(pi)
 * (pi k eta)^2 e^(-(pi k eta)^2/4). */
static double sigma_untruncated(double eta)
{
  double sum = 0.0;
  int k;
  for (k = 1; k <= 4; k++) {
    double w = M_PI * k * eta;
    sum += (k % 2 ? 1.0 : -1.0) * 0.5 * eta * sqrt(M_PI) * w * w * exp(-w * w / 4.0);
  }
  return sum;
}

/* The verdict of the default chain (paper form, neighbour density) with
 * kernel k at rho0 for h/dx = 1 + i/1000, i = 0 .. 3000, into v[3001];
 * prints where it changes ("S", "M", "U" from h/dx ...). */
static void verdict_scan(const sphstab_kernel *k, double rho0, int *v)
{
  static const char *const name[] = {"S", "M", "U"};
  int i;
  printf("  %s, rho0 %g:", sphstab_kernel_name(k), rho0);
  for (i = 0; i <= 3000; i++) {
    double x[NOUT];
    scene_outputs(k, 1.0 + i / 1000.0, rho0, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, 0.0, x);
    v[i] = x[0] == SPHSTAB_OK ? (int)x[5] : -1;
    if (i == 0 || v[i] != v[i - 1])
      printf(" %s from %.3f", v[i] >= 0 ? name[v[i]] : "error", 1.0 + i / 1000.0);
  }
  printf("\n");
}

/* 1 if v[i] == want for every i in [a, b] (h/dx = 1 + i/1000). */
static int all_are(const int *v, int a, int b, int want)
{
  int i;
  for (i = a; i <= b; i++)
    if (v[i] != want)
      return 0;
  return 1;
}

/* The truncation artefact.  Truncated at 8, Sigma(h/dx) is the
 * untruncated Gaussian's (Poisson summation) to round-off and positive on
 * [1, 4].  Verdicts of the default chain at strain -0.04 (compression) and
 * +0.04 (tension), h/dx from 1 to 4 by 0.001, printed by
 * `build/tests/test_kernel_edges gaussian_truncation` (NEWS.md quotes
 * them): truncated at 3 (the built-in) the chain is unstable in compression
 * on [2.148, 2.333] and [2.431, 4], where Sigma < 0, and has stable windows
 * in tension; truncated at 8 it is never unstable in compression and never
 * stable in tension.  Only verdicts decided by the sign of Sigma, at least
 * 6e-7 from 0 on this grid, are asserted (the marginal band beyond h/dx 3.6 depends on
 * the round-off rule, and is only printed).  Tolerance of the Poisson
 * comparison: 64 eps times sum |terms| (at most 16 terms, each a few
 * roundings), plus the dropped tail: |g| < 4 q^2 e^-q^2 < 1e-25 beyond
 * q = 8, and the Poisson terms k >= 5 are below e^-(5 pi)^2/4 < 1e-26. */
static void test_gaussian_truncation(void)
{
  const sphstab_kernel *g3 = sphstab_kernel_find("gaussian");
  sphstab_kernel *g8;
  static int v[3001];
  int st = -1, j;
  if (!wanted("gaussian_truncation"))
    return;
  test_begin("Gaussian: the compressive instability above h/dx 2.15 is the truncation at 3h");
  g8 = sphstab_kernel_gaussian_alloc(8.0, &st);
  check_int(st, SPHSTAB_OK, "alloc 8");
  if (g8 == NULL) {
    test_end();
    return;
  }
  for (j = 0; j <= 300; j++) {
    double eta = 1.0 + j / 100.0, abs = 0.0, want = sigma_untruncated(eta), got;
    int jj;
    for (jj = 1; jj <= 8.0 * eta; jj += 2) {
      double q = jj / eta;
      abs += fabs((4 * q * q - 2) * exp(-q * q));
    }
    got = sphstab_odd_w2_sum(g8, eta);
    check_abs(got, want, 64 * DBL_EPSILON * abs + 1e-25, "Sigma of gaussian-8 at %.2f", eta);
    check_true(got > 0.0, "Sigma of gaussian-8 at %.2f = %.3g > 0", eta, got);
  }
  for (j = 0; j <= 3000; j++) {
    double eta = 1.0 + j / 1000.0, got = sphstab_odd_w2_sum(g3, eta);
    int neg = (j >= 1148 && j <= 1333) || j >= 1431;
    check_true(neg ? got < 0.0 : got > 0.0, "Sigma of gaussian (3) at %.3f = %.3g", eta, got);
  }
  verdict_scan(g3, 0.96, v);
  check_true(all_are(v, 0, 1147, SPHSTAB_STABLE), "gaussian, compression: stable up to 2.147");
  check_true(all_are(v, 1148, 1333, SPHSTAB_UNSTABLE) && all_are(v, 1431, 3000, SPHSTAB_UNSTABLE),
             "gaussian, compression: unstable on [2.148, 2.333] and [2.431, 4]");
  check_true(all_are(v, 1334, 1430, SPHSTAB_STABLE), "gaussian, compression: stable window");
  verdict_scan(g8, 0.96, v);
  check_true(all_are(v, 0, 2600, SPHSTAB_STABLE), "gaussian-8, compression: stable up to 3.6");
  for (j = 0; j <= 3000; j++)
    check_true(v[j] != SPHSTAB_UNSTABLE, "gaussian-8, compression at %.3f: not unstable",
               1.0 + j / 1000.0);
  verdict_scan(g3, 1.04, v);
  check_true(all_are(v, 1149, 1227, SPHSTAB_STABLE) && all_are(v, 1431, 1551, SPHSTAB_STABLE),
             "gaussian, tension: stable windows [2.149, 2.227] and [2.431, 2.551]");
  verdict_scan(g8, 1.04, v);
  check_true(all_are(v, 0, 2600, SPHSTAB_UNSTABLE), "gaussian-8, tension: unstable up to 3.6");
  for (j = 0; j <= 3000; j++)
    check_true(v[j] != SPHSTAB_STABLE, "gaussian-8, tension at %.3f: not stable", 1.0 + j / 1000.0);
  sphstab_kernel_free(g8);
  test_end();
}

/* Wide truncations against the scene's shell limit (kappa h/dx <= 4096),
 * and in a simulation. */
static void test_gaussian_wide(void)
{
  sphstab_kernel *g;
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_sim *sim;
  const char *field = NULL, *reason = NULL;
  int st = -1;
  if (!wanted("gaussian_wide"))
    return;
  test_begin("gaussian-26: scenes up to the shell limit, and a simulation");
  g = sphstab_kernel_gaussian_alloc(26.0, &st);
  check_int(st, SPHSTAB_OK, "alloc 26");
  sphstab_params_init(&p);
  p.kernel = g;
  /* Planning 4082 shells takes seconds; the check is the same rule. */
  p.h = 157.0;
  check_int(sphstab_params_check(&p), SPHSTAB_OK, "h/dx 157 (4082 shells)");
  p.h = 20.0;
  sc = sphstab_scene_alloc(&p, &st);
  check_int(st, SPHSTAB_OK, "h/dx 20");
  check_int((int)sphstab_scene_shells(sc), 520, "shells");
  sphstab_scene_free(sc);
  p.h = 158.0;
  sc = sphstab_scene_alloc(&p, &st);
  check_true(sc == NULL && st == SPHSTAB_EDOM, "h/dx 158 (4108 shells): EDOM");
  check_int(sphstab_params_check_field(&p, &field, &reason), SPHSTAB_EDOM, "check_field");
  check_true(field != NULL && strcmp(field, "h") == 0, "the field is h (%s)", field ? field : "-");
  p.h = 1.3;
  p.rho0 = 0.96;
  sim = sphstab_sim_alloc(&p, 128, SPHSTAB_PERIODIC, &st);
  check_int(st, SPHSTAB_OK, "sim with support 26h");
  if (sim) {
    sphstab_sim_kick(sim, 7, 1e-4);
    check_int(sphstab_sim_step(sim, 100), SPHSTAB_OK, "100 steps");
  }
  sphstab_sim_free(sim);
  sphstab_kernel_free(g);
  test_end();
}

/* The round-off floors a scene takes from the two samples its kernel
 * names (kernel.c's floor_at) are those of every sample, bit for bit:
 * every kernel of the table, and the Gaussian of cutoffs across the range
 * (whose samples are found at allocation). */
static void test_floor_samples(void)
{
  static const double cutoffs[] = {SPHSTAB_GAUSSIAN_CUTOFF_MIN, 1.7, 3.0, 4.5, 9.25,
                                   SPHSTAB_GAUSSIAN_CUTOFF_MAX};
  size_t i, n = sphstab_kernel_count();
  if (!wanted("floor_samples"))
    return;
  test_begin("the round-off floors from the named samples equal those of every sample");
  for (i = 0; i < n + sizeof cutoffs / sizeof cutoffs[0]; i++) {
    sphstab_kernel *g = NULL;
    const sphstab_kernel *k = sphstab_kernel_get(i);
    double m[2], all[2];
    int st = -1;
    if (i >= n) {
      k = g = sphstab_kernel_gaussian_alloc(cutoffs[i - n], &st);
      check_int(st, SPHSTAB_OK, "gaussian_alloc(%g)", cutoffs[i - n]);
      if (g == NULL)
        continue;
    }
    sphstab__kernel_floors(k, 0, m);
    sphstab__kernel_floors(k, 1, all);
    check_true(same(m[0], all[0]) && same(m[1], all[1]) && all[0] > 0.0 && all[1] > 0.0,
               "%s: floors %.17g %.17g, from every sample %.17g %.17g", sphstab_kernel_name(k),
               m[0], m[1], all[0], all[1]);
    sphstab_kernel_free(g);
  }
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
  test_gaussian_same();
  test_gaussian_norms();
  test_gaussian_input();
  test_gaussian_truncation();
  test_gaussian_wide();
  test_floor_samples();
  return check_summary();
}
