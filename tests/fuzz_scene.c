/* fuzz_scene.c: libFuzzer target: sphstab_scene_alloc, set_params and every analysis function on arbitrary parameter bytes. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * Built by make fuzz (mk/quality.mk) with clang -fsanitize=fuzzer,address,
 * undefined.  The input bytes are decoded into two parameter sets and a few
 * angles; each double field is taken, by a selector byte, as raw bits (NaN,
 * infinities, subnormals, anything), as a power of ten, or from a table of
 * edge values, so that both the rejections and the valid corners are
 * reached.  The contract checked (sphstab.h), with abort() on a violation so
 * that libFuzzer records the input:
 *   - no crash, hang, sanitizer report or GSL abort;
 *   - every status is a documented code, and a scene is returned iff OK;
 *   - on failure the outputs keep their sentinels; on success they are
 *     finite (dt_max may be +inf: no limit), theta in [0, pi], rate >= 0,
 *     the verdict in range, |lambda| sorted by decreasing modulus;
 *   - a failed set_params leaves the scene's parameters as they were.
 * To keep each input fast the target skips scenes of more than 64 shells
 * (the 4096-shell limit itself is tested in test_regress.c and
 * test_badinput.c; planning is O(n^2)).
 *
 * To replay an input: build/fuzz/fuzz_scene FILE (libFuzzer runs the files
 * it is given once each).
 */

#define SENT 12345.678
#define MAX_FUZZ_SHELLS 64.0

typedef struct {
  const uint8_t *p;
  size_t n;
} reader;

static uint8_t byte(reader *r)
{
  uint8_t b = 0;
  if (r->n > 0) {
    b = *r->p++;
    r->n--;
  }
  return b;
}

static double raw_double(reader *r)
{
  uint8_t b[8];
  double d;
  size_t i;
  for (i = 0; i < 8; i++)
    b[i] = byte(r);
  memcpy(&d, b, sizeof d);
  return d;
}

/* A double field: raw bits, a power of ten with a mantissa, or an edge value. */
static double field(reader *r)
{
  /* clang-format off */
  static const double edge[] = {0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-300, 1e300,
                                DBL_MIN, DBL_MAX, -DBL_MAX, 4.9406564584124654e-324,
                                (double)INFINITY, -(double)INFINITY, (double)NAN, 2048.5};
  /* clang-format on */
  uint8_t sel = byte(r);
  switch (sel % 4) {
  case 0:
    return raw_double(r);
  case 1:
  case 2: {
    int e = (int)byte(r) - 128; /* 10^-128 .. 10^127, mantissa 1..2 */
    double m = 1.0 + byte(r) / 256.0;
    return (sel & 4 ? -1.0 : 1.0) * m * pow(10.0, (double)e / (sel % 4 == 1 ? 1.0 : 10.0));
  }
  default:
    return edge[byte(r) % (sizeof edge / sizeof edge[0])];
  }
}

static void decode(reader *r, sphstab_params *p)
{
  uint8_t k = byte(r);
  sphstab_params_init(p);
  p->kernel = k % 9 == 8 ? NULL : sphstab_kernel_get(k % 9);
  p->form = (sphstab_form)(int)(int8_t)byte(r); /* mostly in range, sometimes not */
  p->density = (sphstab_density)(int)(int8_t)byte(r);
  p->dim = (int)(int8_t)byte(r) % 5;
  if (byte(r) & 1) { /* keep the structural fields valid half of the time */
    p->form = (sphstab_form)((unsigned)p->form % 4U);
    p->density = (sphstab_density)((unsigned)p->density % 3U);
    p->dim = 1;
  }
  p->dx = field(r);
  p->h = field(r);
  p->mass = field(r);
  p->rho0 = field(r);
  p->bulk_modulus = field(r);
  p->alpha = field(r);
  p->epsilon = field(r);
  p->dt = field(r);
}

#define REQUIRE(cond)                                                                              \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "fuzz_scene: contract violated at line %d: %s\n", __LINE__, #cond);          \
      abort();                                                                                     \
    }                                                                                              \
  } while (0)

static int known_status(int st)
{
  return st == SPHSTAB_OK || st == SPHSTAB_EINVAL || st == SPHSTAB_EDOM || st == SPHSTAB_ENOMEM ||
         st == SPHSTAB_ENOTSUP || st == SPHSTAB_ENOCONV;
}

static int too_big(const sphstab_params *p)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_find("cubic");
  double x = sphstab_kernel_support(k) * (p->h / p->dx);
  return isfinite(x) && x > MAX_FUZZ_SHELLS; /* NaN and inf are rejected cheaply: keep them */
}

/* Every per-theta analysis function at theta. */
static void per_theta(const sphstab_scene *s, double theta)
{
  double r = SENT, sv = SENT, a[9], re[3], im[3], g;
  size_t n = 77, i;
  int st, valid = isfinite(theta) && theta >= 0.0 && theta <= M_PI;
  for (i = 0; i < 9; i++)
    a[i] = SENT;
  st = sphstab_rs(s, theta, &r, &sv);
  REQUIRE(known_status(st) && (valid || st == SPHSTAB_EDOM));
  REQUIRE(st == SPHSTAB_OK ? isfinite(r) && isfinite(sv) : r == SENT && sv == SENT);
  st = sphstab_amplification(s, theta, a, &n);
  REQUIRE(known_status(st) && (valid || st == SPHSTAB_EDOM));
  if (st == SPHSTAB_OK) {
    REQUIRE(n == 2 || n == 3);
    for (i = 0; i < n * n; i++)
      REQUIRE(isfinite(a[i]));
  } else {
    REQUIRE(n == 77 && a[0] == SENT && a[8] == SENT);
  }
  n = 77;
  re[0] = im[0] = SENT;
  st = sphstab_eigenvalues(s, theta, re, im, &n);
  REQUIRE(known_status(st) && (valid || st == SPHSTAB_EDOM));
  if (st == SPHSTAB_OK) {
    REQUIRE(n == 2 || n == 3);
    for (i = 0; i < n; i++)
      REQUIRE(isfinite(re[i]) && isfinite(im[i]));
    for (i = 1; i < n; i++)
      REQUIRE(hypot(re[i], im[i]) <= hypot(re[i - 1], im[i - 1]) * (1 + 4 * DBL_EPSILON));
  } else {
    REQUIRE(n == 77 && re[0] == SENT && im[0] == SENT);
  }
  g = SENT;
  st = sphstab_growth_factor(s, theta, &g);
  REQUIRE(known_status(st) && (st == SPHSTAB_OK ? isfinite(g) && g >= 0 : g == SENT));
  g = SENT;
  st = sphstab_growth_rate(s, theta, &g);
  REQUIRE(known_status(st) && (st == SPHSTAB_OK ? isfinite(g) : g == SENT));
  g = SENT;
  st = sphstab_growth_semidiscrete(s, theta, &g);
  REQUIRE(known_status(st) && (st == SPHSTAB_OK ? isfinite(g) : g == SENT));
}

/* The searches and scalars of a planned scene. */
static void searches(const sphstab_scene *s)
{
  double x = SENT, th = SENT, rate = SENT;
  sphstab_verdict v = (sphstab_verdict)77;
  int st;
  /* rho, T and c are NaN when they are not normal doubles (a scene at
   * 1e-320 plans in its own units; include/sphstab/analysis.h), never inf
   * or subnormal. */
  REQUIRE(isnan(sphstab_scene_density(s)) ||
          (sphstab_scene_density(s) >= DBL_MIN && isfinite(sphstab_scene_density(s))));
  REQUIRE(!isinf(sphstab_scene_stress(s)) && !isinf(sphstab_scene_sound_speed(s)));
  REQUIRE(isnan(sphstab_scene_stress(s)) || fabs(sphstab_scene_stress(s)) == 0 ||
          fabs(sphstab_scene_stress(s)) >= DBL_MIN);
  REQUIRE(isnan(sphstab_scene_sound_speed(s)) || sphstab_scene_sound_speed(s) == 0 ||
          sphstab_scene_sound_speed(s) >= DBL_MIN);
  st = sphstab_criterion(s, &x);
  REQUIRE(known_status(st) && (st == SPHSTAB_OK ? isfinite(x) : x == SENT));
  x = SENT;
  st = sphstab_stability(s, &v, &x);
  REQUIRE(known_status(st));
  if (st == SPHSTAB_OK)
    REQUIRE((int)v >= 0 && (int)v <= 2 && x >= 0 && !isnan(x));
  else
    REQUIRE(v == (sphstab_verdict)77 && x == SENT);
  st = sphstab_max_growth(s, &th, &rate);
  REQUIRE(known_status(st));
  if (st == SPHSTAB_OK)
    REQUIRE(isfinite(th) && th >= 0 && th <= M_PI && isfinite(rate) && rate >= 0);
  else
    REQUIRE(th == SENT && rate == SENT);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  reader r;
  sphstab_params p, q, got;
  sphstab_scene *s;
  int st, st2, i;
  r.p = data;
  r.n = size;
  decode(&r, &p);
  if (too_big(&p))
    return 0;
  st = -1;
  s = sphstab_scene_alloc(&p, &st);
  REQUIRE(known_status(st) && (s != NULL) == (st == SPHSTAB_OK));
  REQUIRE(st == sphstab_params_check(&p) || st == SPHSTAB_EDOM); /* planning may add EDOM */
  if (s == NULL)
    return 0;
  searches(s);
  for (i = 0; i < 4; i++)
    per_theta(s, i < 2 ? field(&r) : M_PI * (double)byte(&r) / 255.0);
  /* Re-plan to a second parameter set: on failure nothing changes. */
  decode(&r, &q);
  if (!too_big(&q)) {
    st2 = sphstab_scene_set_params(s, &q);
    REQUIRE(known_status(st2));
    sphstab_scene_get_params(s, &got);
    if (st2 != SPHSTAB_OK) {
      REQUIRE(memcmp(&got.dx, &p.dx, sizeof p.dx) == 0 && memcmp(&got.h, &p.h, sizeof p.h) == 0 &&
              memcmp(&got.dt, &p.dt, sizeof p.dt) == 0 && got.form == p.form);
    } else {
      searches(s);
      per_theta(s, M_PI * (double)byte(&r) / 255.0);
    }
  }
  sphstab_scene_free(s);
  return 0;
}
