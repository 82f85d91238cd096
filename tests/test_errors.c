/* test_errors.c: every status code provoked on purpose; bad input writes nothing and returns NaN where a double is returned. */
#include <gsl/gsl_errno.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sphstab.h"

#define SENTINEL 12345.678

static double divergent(double q, void *data)
{
  (void)data;
  /* int_0 dq/q diverges: CQUAD cannot converge.  f(0) is finite, since a
   * non-finite value at a sampled point gives EDOM instead. */
  return q > 0.0 ? 1.0 / q : 1.0;
}

static void test_strerror(void)
{
  int codes[] = {SPHSTAB_OK, SPHSTAB_EINVAL, SPHSTAB_EDOM, SPHSTAB_ENOMEM, SPHSTAB_ENOTSUP,
                 SPHSTAB_ENOCONV, SPHSTAB_EBLOWUP};
  size_t i, j;
  test_begin("sphstab_strerror: distinct text for every code, and for unknown codes");
  for (i = 0; i < 7; i++) {
    check_true(sphstab_strerror(codes[i]) != NULL && strlen(sphstab_strerror(codes[i])) > 5,
               "text for %d", codes[i]);
    for (j = 0; j < i; j++)
      check_true(strcmp(sphstab_strerror(codes[i]), sphstab_strerror(codes[j])) != 0, "distinct");
  }
  check_true(strstr(sphstab_strerror(-1), "unknown") != NULL, "unknown code -1");
  check_true(strstr(sphstab_strerror(99), "unknown") != NULL, "unknown code 99");
  test_end();
}

/* scene_alloc on one bad field at a time. */
static void test_scene_params(void)
{
  static const struct {
    const char *what;
    int field;
    double value;
    int want;
  } v[] = {
      {"dx NaN", 0, (double)NAN, SPHSTAB_EDOM},        {"dx = 0", 0, 0.0, SPHSTAB_EDOM},
      {"dx < 0", 0, -1.0, SPHSTAB_EDOM},       {"dx inf", 0, (double)INFINITY, SPHSTAB_EDOM},
      {"h NaN", 1, (double)NAN, SPHSTAB_EDOM},         {"h < 0", 1, -0.5, SPHSTAB_EDOM},
      {"h -inf", 1, -(double)INFINITY, SPHSTAB_EDOM},  {"mass = 0", 2, 0.0, SPHSTAB_EDOM},
      {"mass NaN", 2, (double)NAN, SPHSTAB_EDOM},      {"rho0 < 0", 3, -1.0, SPHSTAB_EDOM},
      {"rho0 inf", 3, (double)INFINITY, SPHSTAB_EDOM}, {"K = 0", 4, 0.0, SPHSTAB_EDOM},
      {"K < 0", 4, -2.0, SPHSTAB_EDOM},        {"alpha < 0", 5, -0.1, SPHSTAB_EDOM},
      {"alpha NaN", 5, (double)NAN, SPHSTAB_EDOM},     {"epsilon < 0", 6, -1e-3, SPHSTAB_EDOM},
      {"epsilon inf", 6, (double)INFINITY, SPHSTAB_EDOM}, {"dt = 0", 7, 0.0, SPHSTAB_EDOM},
      {"dt < 0", 7, -0.1, SPHSTAB_EDOM},       {"dt NaN", 7, (double)NAN, SPHSTAB_EDOM},
      {"h/dx beyond the shell limit", 1, 1e5, SPHSTAB_EDOM},
      {"h/dx overflows", 0, 1e-300, SPHSTAB_EDOM},
      {"dim 0", 8, 0, SPHSTAB_EINVAL},         {"dim 4", 8, 4, SPHSTAB_EINVAL},
      {"dim 2", 8, 2, SPHSTAB_ENOTSUP},        {"dim 3", 8, 3, SPHSTAB_ENOTSUP},
      {"form -1", 9, -1, SPHSTAB_EINVAL},      {"form 4", 9, 4, SPHSTAB_EINVAL},
      {"density -2", 10, -2, SPHSTAB_EINVAL},  {"density 3", 10, 3, SPHSTAB_EINVAL},
  };
  size_t i;
  int st;
  test_begin("sphstab_scene_alloc rejects every bad parameter with its status");
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    sphstab_params p;
    sphstab_scene *s;
    sphstab_params_init(&p);
    p.density = SPHSTAB_DENSITY_NEIGHBOUR; /* named: dim 2 and 3 are then ENOTSUP */
    switch (v[i].field) {
    case 0: p.dx = v[i].value; break;
    case 1: p.h = v[i].value; break;
    case 2: p.mass = v[i].value; break;
    case 3: p.rho0 = v[i].value; break;
    case 4: p.bulk_modulus = v[i].value; break;
    case 5: p.alpha = v[i].value; break;
    case 6: p.epsilon = v[i].value; break;
    case 7: p.dt = v[i].value; break;
    case 8: p.dim = (int)v[i].value; break;
    case 9: p.form = (sphstab_form)(int)v[i].value; break;
    default: p.density = (sphstab_density)(int)v[i].value; break;
    }
    st = -1;
    s = sphstab_scene_alloc(&p, &st);
    check_true(s == NULL, "%s: no scene", v[i].what);
    check_int(st, v[i].want, "%s", v[i].what);
    check_int(sphstab_params_check(&p), v[i].want, "params_check: %s", v[i].what);
    sphstab_scene_free(s);
  }
  /* Valid fields whose derived density is outside the range the scene
   * computes in (its units put m / dx near 1; the summation density
   * m W(0) of a kernel far narrower than dx is 1e80 times that, and rho^4
   * enters the coefficients): found when planning. */
  {
    sphstab_params p;
    sphstab_scene *s;
    sphstab_params_init(&p);
    p.density = SPHSTAB_DENSITY_SUMMATION;
    p.h = 1e-80;
    check_int(sphstab_params_check(&p), SPHSTAB_OK, "fields valid");
    check_true(sphstab_scene_alloc(&p, &st) == NULL && st == SPHSTAB_EDOM,
               "summation rho = 1e80 m/dx: EDOM");
    p.density = SPHSTAB_DENSITY_NEIGHBOUR;
    check_true((s = sphstab_scene_alloc(&p, &st)) != NULL, "the same with rho = m/dx plans");
    sphstab_scene_free(s);
  }
  check_true(sphstab_scene_alloc(NULL, &st) == NULL && st == SPHSTAB_EINVAL, "NULL params");
  check_true(sphstab_scene_alloc(NULL, NULL) == NULL, "NULL status pointer allowed");
  check_int(sphstab_params_check(NULL), SPHSTAB_EINVAL, "params_check(NULL)");
  sphstab_params_init(NULL); /* a no-op */
  sphstab_scene_free(NULL);
  test_end();
}

/* Every analysis function on NULL, and on theta outside [0, pi]; outputs
 * keep their sentinel values. */
static void test_analysis_args(void)
{
  sphstab_params p;
  sphstab_scene *s;
  double a[9], re[3], im[3], x = SENTINEL, y = SENTINEL, bad[] = {-1e-9, 3.1416, (double)NAN, (double)INFINITY,
                                                                   -(double)INFINITY};
  size_t n = 77, i;
  sphstab_verdict v = (sphstab_verdict)77;
  int st;
  test_begin("analysis functions: NULL pointers and theta outside [0, pi]");
  sphstab_params_init(&p);
  s = sphstab_scene_alloc(&p, &st);
  for (i = 0; i < 9; i++)
    a[i] = SENTINEL;
  re[0] = im[0] = SENTINEL;
  check_int(sphstab_rs(NULL, 1.0, &x, &y), SPHSTAB_EINVAL, "rs NULL scene");
  check_int(sphstab_rs(s, 1.0, NULL, &y), SPHSTAB_EINVAL, "rs NULL r");
  check_int(sphstab_rs(s, 1.0, &x, NULL), SPHSTAB_EINVAL, "rs NULL s");
  check_int(sphstab_amplification(NULL, 1.0, a, &n), SPHSTAB_EINVAL, "amplification NULL");
  check_int(sphstab_amplification(s, 1.0, NULL, &n), SPHSTAB_EINVAL, "amplification NULL a");
  check_int(sphstab_amplification(s, 1.0, a, NULL), SPHSTAB_EINVAL, "amplification NULL n");
  check_int(sphstab_eigenvalues(NULL, 1.0, re, im, &n), SPHSTAB_EINVAL, "eigenvalues NULL");
  check_int(sphstab_eigenvalues(s, 1.0, NULL, im, &n), SPHSTAB_EINVAL, "eigenvalues NULL re");
  check_int(sphstab_eigenvalues(s, 1.0, re, NULL, &n), SPHSTAB_EINVAL, "eigenvalues NULL im");
  check_int(sphstab_eigenvalues(s, 1.0, re, im, NULL), SPHSTAB_EINVAL, "eigenvalues NULL n");
  check_int(sphstab_growth_rate(NULL, 1.0, &x), SPHSTAB_EINVAL, "growth_rate NULL");
  check_int(sphstab_growth_rate(s, 1.0, NULL), SPHSTAB_EINVAL, "growth_rate NULL out");
  check_int(sphstab_growth_factor(NULL, 1.0, &x), SPHSTAB_EINVAL, "growth_factor NULL");
  check_int(sphstab_growth_semidiscrete(NULL, 1.0, &x), SPHSTAB_EINVAL, "semidiscrete NULL");
  check_int(sphstab_criterion(NULL, &x), SPHSTAB_EINVAL, "criterion NULL");
  check_int(sphstab_criterion(s, NULL), SPHSTAB_EINVAL, "criterion NULL out");
  check_int(sphstab_dt_max(NULL, &x), SPHSTAB_EINVAL, "dt_max NULL");
  check_int(sphstab_dt_max(s, NULL), SPHSTAB_EINVAL, "dt_max NULL out");
  check_int(sphstab_max_growth(NULL, &x, &y), SPHSTAB_EINVAL, "max_growth NULL");
  check_int(sphstab_max_growth(s, NULL, &y), SPHSTAB_EINVAL, "max_growth NULL theta");
  check_int(sphstab_max_growth(s, &x, NULL), SPHSTAB_EINVAL, "max_growth NULL rate");
  check_int(sphstab_stability(NULL, &v, &x), SPHSTAB_EINVAL, "stability NULL");
  check_int(sphstab_scene_set_params(NULL, &p), SPHSTAB_EINVAL, "set_params NULL scene");
  check_int(sphstab_scene_set_params(s, NULL), SPHSTAB_EINVAL, "set_params NULL params");
  check_int(sphstab_scene_get_params(NULL, &p), SPHSTAB_EINVAL, "get_params NULL scene");
  check_int(sphstab_scene_get_params(s, NULL), SPHSTAB_EINVAL, "get_params NULL params");
  for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    check_int(sphstab_rs(s, bad[i], &x, &y), SPHSTAB_EDOM, "rs theta %g", bad[i]);
    check_int(sphstab_amplification(s, bad[i], a, &n), SPHSTAB_EDOM, "amplification theta %g", bad[i]);
    check_int(sphstab_eigenvalues(s, bad[i], re, im, &n), SPHSTAB_EDOM, "eigenvalues theta %g", bad[i]);
    check_int(sphstab_growth_rate(s, bad[i], &x), SPHSTAB_EDOM, "growth_rate theta %g", bad[i]);
    check_int(sphstab_growth_factor(s, bad[i], &x), SPHSTAB_EDOM, "growth_factor theta %g", bad[i]);
    check_int(sphstab_growth_semidiscrete(s, bad[i], &x), SPHSTAB_EDOM, "semidiscrete theta %g", bad[i]);
  }
  check_true(x == SENTINEL && y == SENTINEL && n == 77 && v == (sphstab_verdict)77, "outputs untouched");
  check_true(a[0] == SENTINEL && a[8] == SENTINEL && re[0] == SENTINEL && im[0] == SENTINEL,
             "arrays untouched");
  check_true(isnan(sphstab_scene_density(NULL)), "density(NULL) is NaN");
  check_true(isnan(sphstab_scene_stress(NULL)), "stress(NULL) is NaN");
  check_true(isnan(sphstab_scene_sound_speed(NULL)), "sound_speed(NULL) is NaN");
  check_int((int)sphstab_scene_shells(NULL), 0, "shells(NULL)");
  check_int(sphstab_kernel_get_info(NULL, NULL), SPHSTAB_EINVAL, "kernel_get_info NULL");
  /* theta at the ends of the domain is valid. */
  check_int(sphstab_rs(s, 0.0, &x, &y), SPHSTAB_OK, "theta = 0");
  check_int(sphstab_rs(s, M_PI, &x, &y), SPHSTAB_OK, "theta = pi");
  sphstab_scene_free(s);
  test_end();
}

static void test_enoconv(void)
{
  sphstab_kernel_def def;
  int st = -1;
  test_begin("ENOCONV: a user kernel whose normalisation integral diverges");
  memset(&def, 0, sizeof def);
  def.name = "divergent";
  def.support = 1.0;
  def.f = divergent;
  check_true(sphstab_kernel_alloc(&def, &st) == NULL, "no kernel");
  check_int(st, SPHSTAB_ENOCONV, "status");
  test_end();
}

static int gsl_calls = 0;

static void counting_handler(const char *reason, const char *file, int line, int gsl_errno)
{
  (void)reason;
  (void)file;
  (void)line;
  (void)gsl_errno;
  gsl_calls++;
}

/* The library must never reach GSL's error handler (whose default aborts):
 * with a counting handler installed, run the calls that use GSL, including
 * failing quadratures and flat or degenerate searches. */
static void test_gsl_handler(void)
{
  sphstab_kernel_def def;
  sphstab_params p;
  sphstab_scene *s;
  double x, y, buf[64];
  int st;
  size_t i, k;
  gsl_error_handler_t *old = gsl_set_error_handler(counting_handler);
  test_begin("GSL's error handler is never called (quadrature failures, flat searches)");
  memset(&def, 0, sizeof def);
  def.support = 1.0;
  def.f = divergent;
  sphstab_kernel_alloc(&def, &st);
  for (k = 0; k < sphstab_kernel_count(); k++) {
    sphstab_h_from_dehnen_aly(sphstab_kernel_get(k), 3, 1.0);
    for (i = 0; i < 3; i++) {
      sphstab_params_init(&p);
      p.kernel = sphstab_kernel_get(k);
      p.h = 0.4 + 1.1 * (double)i; /* including h/dx with no shell at all */
      p.rho0 = i == 1 ? p.mass / p.dx : 1.01; /* T = 0: flat objectives */
      p.density = (sphstab_density)i;
      s = sphstab_scene_alloc(&p, &st);
      sphstab_stability(s, NULL, &x);
      sphstab_max_growth(s, &x, &y);
      sphstab_eigenvalues(s, 1.0, buf, buf + 3, &i);
      sphstab_scene_free(s);
    }
  }
  for (i = 0; i < 64; i++)
    buf[i] = 1.0; /* flat series */
  sphstab_fit_recurrence(buf, 0, 63, &x, &y);
  {
    sphstab_growth_fit fit;
    sphstab_fit_growth(buf, 64, 0.1, &fit);
  }
  check_int(gsl_calls, 0, "calls of the GSL error handler");
  gsl_set_error_handler(old);
  test_end();
}

/* The three calls that write a struct of the caller's size: a size no
 * struct has (above 64 KiB: SIZE_MAX, which Fortran's -1 becomes, or
 * PTRDIFF_MAX + 1) or below 0.3.0's is EINVAL with nothing written (the
 * library would clear size - sizeof bytes past the struct otherwise); the
 * caller's own size and 64 KiB (a struct a later header could have, in a
 * buffer that large) are written with p->size = size. */
static void test_struct_sizes(void)
{
  static const size_t bad[] = {(size_t)-1, (size_t)-2, (size_t)PTRDIFF_MAX + 1u, 65537u, 8u, 0u};
  static unsigned char big[65536 + 64];
  sphstab_params p, q;
  sphstab_scene *sc;
  sphstab_map_plan *mp;
  sphstab_map_spec spec;
  sphstab_map_error err;
  size_t i, j;
  int st;
  test_begin(
      "the _size calls refuse a size no struct has (SIZE_MAX, PTRDIFF_MAX + 1, above 64 KiB, "
      "below 0.3.0's) and write nothing");
  sphstab_params_init(&p);
  sc = sphstab_scene_alloc(&p, &st);
  sphstab_map_spec_init(&spec);
  spec.nx = spec.ny = 2;
  mp = sphstab_map_plan_alloc(&p, &spec, &err);
  check_true(sc != NULL && mp != NULL, "scene and map plan (%d)", st);
  for (i = 0; i < sizeof bad / sizeof bad[0] && sc != NULL && mp != NULL; i++) {
    for (j = 0; j < 3; j++) {
      memset(&q, 0xA5, sizeof q);
      st = j == 0   ? sphstab_params_init_size(&q, bad[i])
           : j == 1 ? sphstab_scene_get_params_size(sc, &q, bad[i])
                    : sphstab_map_plan_scene_size(mp, &q, bad[i]);
      check_int(st, SPHSTAB_EINVAL, "call %zu, size %zu", j, bad[i]);
      for (st = 0; st < (int)sizeof q; st++)
        if (((unsigned char *)&q)[st] != 0xA5)
          break;
      check_true(st == (int)sizeof q, "call %zu, size %zu: nothing written (byte %d)", j, bad[i],
                 st);
    }
  }
  for (j = 0; j < 3 && sc != NULL && mp != NULL; j++) {
    sphstab_params *b = (sphstab_params *)(void *)big;
    memset(big, 0xA5, sizeof big);
    st = j == 0   ? sphstab_params_init_size(b, 65536u)
         : j == 1 ? sphstab_scene_get_params_size(sc, b, 65536u)
                  : sphstab_map_plan_scene_size(mp, b, 65536u);
    check_int(st, SPHSTAB_OK, "call %zu, size 64 KiB", j);
    check_true(b->size == 65536u && b->h == p.h && big[sizeof p] == 0 && big[65535] == 0 &&
                   big[65536] == 0xA5,
               "call %zu, size 64 KiB: the fields, the tail zero up to 64 KiB and not beyond", j);
  }
  sphstab_map_plan_free(mp);
  sphstab_scene_free(sc);
  test_end();
}

int main(void)
{
  test_strerror();
  test_gsl_handler();
  test_scene_params();
  test_analysis_args();
  test_enoconv();
  test_struct_sizes();
  return check_summary();
}
