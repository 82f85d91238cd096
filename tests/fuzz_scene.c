/* fuzz_scene.c: libFuzzer target: scene planning, set_params and the analysis entry points of every dimension on arbitrary parameter bytes. */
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
 * undefined.  The first byte chooses one of two decoders:
 *
 *   - the 1D decoder of 0.1.0 (even first byte): two parameter sets of the
 *     1D-era fields, every double taken by a selector byte as raw bits (NaN,
 *     infinities, subnormals, anything), a power of ten or an edge value,
 *     and the 1D per-theta functions and searches, so that the old coverage
 *     stays;
 *   - the every-dimension decoder (odd first byte): dim (mostly 1 .. 3,
 *     sometimes 0, 4 or a negative number), every lattice (mostly one of
 *     dim, sometimes another dimension's or an unknown value), every kernel,
 *     form, density, equation of state (gamma, background pressure),
 *     integrator, viscosity, artificial stress (per-particle and frozen,
 *     n, dp), XSPH, the shear modulus and a deviatoric prestress (traceless,
 *     not traceless, not symmetric, NaN or huge), dt; each double a moderate
 *     value most of the time and anything the 1D decoder makes otherwise.
 *     Then the one-mode _k calls at a few wave vectors (odd, long-wave,
 *     non-finite), with the amplification and eigenvalue buffers sized
 *     exactly by sphstab_scene_order (so that ASan sees a write past it),
 *     the batch _kn forms against the per-mode calls, the one-mode map
 *     cell, the searches (verdict, dt_max, fastest mode, every-mode map
 *     cell), sphstab_stable_intervals with small budgets, the stress-state
 *     conversions, and a set_params re-plan to a second parameter set.
 *
 * The contract checked (include/sphstab/analysis.h, map.h), with abort() on
 * a violation so that libFuzzer records the input:
 *   - no crash, hang, sanitizer report or GSL abort;
 *   - every status is a documented code, a scene is returned iff OK, and
 *     the planning status is the parameter check's (or a planning EDOM);
 *     sphstab_params_check_field names a field and a reason iff it fails;
 *   - on failure the outputs keep their sentinels; on success they are
 *     finite where documented finite (dt_max may be +inf: no limit),
 *     verdicts in range, eigenvalues sorted as documented, the order as
 *     the documented formula, a non-finite theta EDOM;
 *   - the batch forms equal the per-mode calls bit for bit, and return the
 *     status of the first failing mode;
 *   - the verdict, dt_max and the fastest mode do not contradict each
 *     other (unstable: dt_max = 0 and a growing fastest mode; dt_max and
 *     the every-mode cell equal sphstab_stability's);
 *   - a failed set_params or set_material leaves the scene's parameters as
 *     they were.
 *
 * Work per input is bounded so that every call stays fast (libFuzzer's
 * -timeout is 10 s; an input should take milliseconds):
 *   - planning only where the support radius kappa h/dx is at most 64 in
 *     1D (the 4096-shell limit is tested in test_regress.c and
 *     test_badinput.c; 1D planning is O(n^2)), MAX_R_2D in 2D and MAX_R_3D
 *     in 3D (the neighbour table grows as (kappa h/dx)^dim);
 *   - the every-mode searches of 2D/3D (the zone grid and its
 *     refinements: under ASan 0.02 s for the smallest 2D scene, 0.1 s for
 *     the smallest 3D one, 2 s for 3D FCC with KDK and viscosity at h/dx
 *     1.2, 30 s uninstrumented at h/dx 6) for one input in four, only for
 *     scenes of at most MAX_SEARCH_NEIGHBOURS neighbours whose cost model
 *     (sphstab_cell_cost) puts an every-mode cell below MAX_SEARCH_SECONDS
 *     uninstrumented, and then sphstab_stability and one of the other
 *     three searches (dt_max, the fastest mode, the every-mode cell): in
 *     1D all four, each a few milliseconds;
 *   - sphstab_stable_intervals (up to 65 + 2 x 40 x 64 searches, the h/dx
 *     axis re-planning at each point: up to 0.8 s under ASan in 1D with
 *     PEC) for one input in four, along every axis in 1D for scenes of at
 *     most 16 shells and h/dx ranges of at most 16 shells, and in 2D/3D
 *     along the dt axis only (one search).
 * Inputs beyond these bounds are skipped, not refused: they are valid, just
 * slow (sphstab_cell_cost says how slow).
 *
 * To replay an input: build/fuzz/fuzz_scene FILE (libFuzzer runs the files
 * it is given once each).
 */

#define SENT 12345.678
#define MAX_FUZZ_SHELLS 64.0
#define MAX_R_2D 6.0
#define MAX_R_3D 3.5
#define MAX_SEARCH_NEIGHBOURS 64
#define MAX_SEARCH_SECONDS 0.01
#define MAX_INTERVAL_SHELLS 16.0
#define MAX_BATCH ((size_t)4)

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

/* A value near typical (0.5 to 1.5 times it) most of the time, else anything. */
static double param(reader *r, double typical)
{
  uint8_t b = byte(r);
  if (b < 224)
    return typical * (0.5 + b / 224.0);
  return field(r);
}

/* 0 half of the time, else param(typical). */
static double maybe(reader *r, double typical) { return byte(r) < 128 ? 0.0 : param(r, typical); }

/* The 1D-era decoder of 0.1.0 (kept as it was, for its coverage). */
static void decode_1d(reader *r, sphstab_params *p)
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

/* A lattice: the default, one of dim's, another dimension's, or unknown. */
static sphstab_lattice lattice_of(reader *r, int dim)
{
  static const sphstab_lattice of_dim[3][3] = {
      {SPHSTAB_LATTICE_CHAIN, SPHSTAB_LATTICE_CHAIN, SPHSTAB_LATTICE_CHAIN},
      {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_LATTICE_HEXAGONAL},
      {SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC, SPHSTAB_LATTICE_FCC}};
  uint8_t b = byte(r);
  if (b < 64)
    return SPHSTAB_LATTICE_DEFAULT;
  if (b < 208 && dim >= 1 && dim <= 3)
    return of_dim[dim - 1][b % 3];
  return (sphstab_lattice)((int)(b % (SPHSTAB_LATTICE_COUNT + 2)) - 1); /* -1 .. COUNT */
}

/* A deviatoric prestress: none, traceless and symmetric, not traceless,
 * not symmetric, a non-finite or huge entry, or sphstab_prestress_deviator's. */
static void prestress(reader *r, int dim, double s0[9])
{
  uint8_t kind = byte(r);
  double t = 0.3 * (double)(int8_t)byte(r) / 128.0, axis[3];
  int i, st;
  for (i = 0; i < 9; i++)
    s0[i] = 0.0;
  switch (kind % 8) {
  case 0:
  case 1:
  case 2:
    return;
  case 3: /* of the shape dim reads: traceless, symmetric, small */
    s0[0] = t;
    if (dim == 1)
      return;
    s0[4] = 0.3 * (double)(int8_t)byte(r) / 128.0;
    s0[8] = dim == 2 && (byte(r) & 1) ? 0.0 : -(s0[0] + s0[4]); /* 2D: 0 implies it */
    s0[1] = s0[3] = 0.2 * (double)(int8_t)byte(r) / 128.0;
    if (dim == 3)
      s0[2] = s0[6] = 0.2 * (double)(int8_t)byte(r) / 128.0;
    return;
  case 4: /* anything in each entry the dimension reads, sometimes asymmetric */
    for (i = 0; i < 9; i++)
      s0[i] = byte(r) < 200 ? 0.3 * (double)(int8_t)byte(r) / 128.0 : field(r);
    return;
  case 5: /* traceless but one entry non-finite or huge */
    s0[0] = t;
    s0[8] = -t;
    s0[byte(r) % 9] = field(r);
    return;
  default:
    for (i = 0; i < 3; i++)
      axis[i] = (double)(int8_t)byte(r);
    st = sphstab_prestress_deviator(
        (sphstab_prestress)(int)(byte(r) % (SPHSTAB_PRESTRESS_COUNT + 1)), dim, axis, t, s0);
    (void)st; /* checked in stress_state(); here a failure leaves zeros */
    return;
  }
}

/* The every-dimension decoder: mostly valid values, each field sometimes anything. */
static void decode_nd(reader *r, sphstab_params *p)
{
  size_t nk = sphstab_kernel_count();
  uint8_t k = byte(r), d = byte(r), b;
  sphstab_params_init(p);
  p->kernel = k % (nk + 1) == nk ? NULL : sphstab_kernel_get(k % (nk + 1));
  p->dim = d < 240 ? 1 + d % 3 : (int)(int8_t)byte(r);
  p->lattice = lattice_of(r, p->dim);
  b = byte(r);
  p->form = (sphstab_form)(int)(b < 240 ? b % SPHSTAB_FORM_COUNT : (int)(int8_t)b);
  b = byte(r);
  p->density =
      (sphstab_density)(b < 240 ? (int)(b % (SPHSTAB_DENSITY_COUNT + 1)) - 1 : (int)(int8_t)b);
  b = byte(r);
  p->eos = (sphstab_eos)(int)(b < 240 ? b % SPHSTAB_EOS_COUNT : (int)(int8_t)b);
  if (byte(r) >= 192)
    p->gamma = param(r, 7.0);
  if (byte(r) >= 192)
    p->background_pressure = param(r, 0.1);
  b = byte(r);
  p->integrator =
      (sphstab_integrator)(int)(b < 240 ? b % SPHSTAB_INTEGRATOR_COUNT : (int)(int8_t)b);
  p->dx = param(r, 1.0);
  b = byte(r);
  p->h = b < 240 ? p->dx * (0.5 + (double)b / 80.0) : field(r); /* h/dx 0.5 .. 3.5 */
  p->mass = param(r, 1.0);
  p->rho0 = param(r, 1.0);
  p->bulk_modulus = param(r, 1.0);
  p->alpha = maybe(r, 0.5);
  p->epsilon = maybe(r, 0.01);
  if (byte(r) >= 128) {
    p->as_epsilon = param(r, 0.2);
    p->as_epsilon_c = maybe(r, 0.1);
    if (byte(r) >= 192)
      p->as_n = param(r, 4.0);
    if (byte(r) >= 192)
      p->as_dp = p->dx * param(r, 1.0);
    b = byte(r);
    p->as_frozen = b < 240 ? b & 1 : (int)(int8_t)b;
  }
  p->xsph_epsilon = byte(r) < 192 ? 0.0 : param(r, 0.3);
  p->dt = param(r, 0.1);
  if (byte(r) >= 128) {
    p->shear_modulus = maybe(r, 0.5);
    prestress(r, p->dim, p->deviatoric_prestress);
  }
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

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* The support radius kappa h/dx is beyond what the fuzzer plans in its dimension. */
static int too_big(const sphstab_params *p)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_find("cubic");
  double x = sphstab_kernel_support(k) * (p->h / p->dx);
  double cap = p->dim == 2 ? MAX_R_2D : p->dim == 3 ? MAX_R_3D : MAX_FUZZ_SHELLS;
  return isfinite(x) && x > cap; /* NaN and inf are rejected cheaply: keep them */
}

/* ------------------------------------------------------------------------ */
/* The 1D-era checks                                                        */

/* Every per-theta analysis function of the 1D forms at theta. */
static void per_theta(const sphstab_scene *s, double theta)
{
  double r = SENT, sv = SENT, a[64], re[8], im[8], g;
  size_t n = 77, i;
  int st, valid = isfinite(theta) && theta >= 0.0 && theta <= M_PI;
  int one_d = sphstab_scene_dim(s) == 1;
  for (i = 0; i < 64; i++)
    a[i] = SENT;
  st = sphstab_rs(s, theta, &r, &sv);
  REQUIRE(known_status(st) && (valid || st != SPHSTAB_OK) && (one_d || st != SPHSTAB_OK));
  REQUIRE(st == SPHSTAB_OK ? isfinite(r) && isfinite(sv) : r == SENT && sv == SENT);
  st = sphstab_amplification(s, theta, a, &n);
  REQUIRE(known_status(st) && (valid || st != SPHSTAB_OK) && (one_d || st != SPHSTAB_OK));
  if (st == SPHSTAB_OK) {
    REQUIRE(n == sphstab_scene_order(s) && n >= 2 && n <= 8);
    for (i = 0; i < n * n; i++)
      REQUIRE(isfinite(a[i]));
  } else {
    REQUIRE(n == 77 && a[0] == SENT && a[63] == SENT);
  }
  n = 77;
  re[0] = im[0] = SENT;
  st = sphstab_eigenvalues(s, theta, re, im, &n);
  REQUIRE(known_status(st) && (valid || st != SPHSTAB_OK) && (one_d || st != SPHSTAB_OK));
  if (st == SPHSTAB_OK) {
    REQUIRE(n == sphstab_scene_order(s) && n >= 2 && n <= 8);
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
  g = SENT;
  st = sphstab_s_roundoff(s, theta, &g);
  REQUIRE(known_status(st) && (st == SPHSTAB_OK ? isfinite(g) && g >= 0 : g == SENT));
}

/* The searches and scalars of a 1D-era scene. */
static void searches_1d(const sphstab_scene *s)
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

/* The 0.1.0 path: a 1D-era scene, its searches and per-theta calls, a re-plan. */
static void run_1d(reader *r)
{
  sphstab_params p, q, got;
  sphstab_scene *s;
  int st, st2, i;
  decode_1d(r, &p);
  if (too_big(&p))
    return;
  st = -1;
  s = sphstab_scene_alloc(&p, &st);
  REQUIRE(known_status(st) && (s != NULL) == (st == SPHSTAB_OK));
  REQUIRE(st == sphstab_params_check(&p) || st == SPHSTAB_EDOM); /* planning may add EDOM */
  if (s == NULL)
    return;
  if (sphstab_scene_dim(s) > 1 && sphstab_scene_shells(s) > MAX_SEARCH_NEIGHBOURS) {
    sphstab_scene_free(s);
    return;
  }
  if (sphstab_scene_dim(s) == 1)
    searches_1d(s);
  for (i = 0; i < 4; i++)
    per_theta(s, i < 2 ? field(r) : M_PI * (double)byte(r) / 255.0);
  /* Re-plan to a second parameter set: on failure nothing changes. */
  decode_1d(r, &q);
  if (!too_big(&q)) {
    st2 = sphstab_scene_set_params(s, &q);
    REQUIRE(known_status(st2));
    sphstab_scene_get_params(s, &got);
    if (st2 != SPHSTAB_OK) {
      REQUIRE(memcmp(&got.dx, &p.dx, sizeof p.dx) == 0 && memcmp(&got.h, &p.h, sizeof p.h) == 0 &&
              memcmp(&got.dt, &p.dt, sizeof p.dt) == 0 && got.form == p.form);
    } else if (sphstab_scene_dim(s) == 1) {
      searches_1d(s);
      per_theta(s, M_PI * (double)byte(r) / 255.0);
    }
  }
  sphstab_scene_free(s);
}

/* ------------------------------------------------------------------------ */
/* The every-dimension checks                                               */

/* A wave vector component: mostly in a zone or two, sometimes a long wave,
 * sometimes anything (huge, NaN, infinite). */
static double angle(reader *r)
{
  uint8_t sel = byte(r);
  if (sel < 192)
    return M_PI * (double)(int8_t)byte(r) / 100.0;
  if (sel < 232)
    return (sel & 1 ? -1.0 : 1.0) * pow(10.0, -(double)(byte(r) % 24));
  return field(r);
}

/* The documented order: n = 2 dim (+1 continuity, + n_S for a solid); n
 * for the leapfrog and EPEC, n + dim for KDK, 2 n for PEC. */
static size_t expected_order(const sphstab_params *p)
{
  size_t d = (size_t)p->dim, n = 2 * d, i;
  int solid = p->shear_modulus > 0.0;
  sphstab_density rho = p->density == SPHSTAB_DENSITY_DEFAULT
                            ? (d == 1 ? SPHSTAB_DENSITY_NEIGHBOUR : SPHSTAB_DENSITY_SUMMATION)
                            : p->density;
  for (i = 0; i < 9; i++)
    solid |= p->deviatoric_prestress[i] != 0.0;
  if (rho == SPHSTAB_DENSITY_CONTINUITY)
    n += 1;
  if (solid)
    n += d == 1 ? 1 : d == 2 ? 3 : 6;
  if (p->integrator == SPHSTAB_INTEGRATOR_KDK)
    return n + d;
  if (p->integrator == SPHSTAB_INTEGRATOR_PEC)
    return 2 * n;
  return n;
}

static int finite_theta(const double *theta, size_t dim)
{
  size_t a;
  for (a = 0; a < dim; a++)
    if (!isfinite(theta[a]))
      return 0;
  return 1;
}

static double *alloc_or_die(size_t count)
{
  double *x = (double *)malloc((count > 0 ? count : 1) * sizeof *x);
  size_t i;
  if (x == NULL)
    abort();
  for (i = 0; i < count; i++)
    x[i] = SENT;
  return x;
}

/* Every one-mode _k call at theta[dim], outputs sized exactly. */
static void per_mode_k(const sphstab_scene *sc, const double *theta)
{
  size_t dim = sphstab_scene_dim(sc), order = sphstab_scene_order(sc), n, i;
  double r[9], s[9], re[3], im[3], g, *a, *ere, *eim;
  sphstab_cell cell;
  int st, flutter = 77, fin = finite_theta(theta, dim);
  unsigned what;

  for (i = 0; i < 9; i++)
    r[i] = s[i] = SENT;
  st = sphstab_rs_k(sc, theta, r, s);
  REQUIRE(known_status(st) && (fin || st == SPHSTAB_EDOM));
  for (i = 0; i < dim * dim; i++)
    REQUIRE(st == SPHSTAB_OK ? isfinite(r[i]) && isfinite(s[i]) : r[i] == SENT && s[i] == SENT);
  for (i = dim * dim; i < 9; i++)
    REQUIRE(r[i] == SENT && s[i] == SENT);

  re[0] = re[1] = re[2] = im[0] = im[1] = im[2] = SENT;
  st = sphstab_stiffness_eigenvalues_k(sc, theta, re, im, &flutter);
  REQUIRE(known_status(st) && (fin || st == SPHSTAB_EDOM));
  if (st == SPHSTAB_OK) {
    REQUIRE(flutter == 0 || flutter == 1);
    for (i = 0; i < dim; i++)
      REQUIRE(isfinite(re[i]) && isfinite(im[i]));
    for (i = 1; i < dim; i++)
      REQUIRE(re[i] >= re[i - 1]);
  } else {
    REQUIRE(flutter == 77 && re[0] == SENT && im[0] == SENT);
  }

  a = alloc_or_die(order * order);
  n = 77;
  st = sphstab_amplification_k(sc, theta, a, &n);
  REQUIRE(known_status(st) && (fin || st == SPHSTAB_EDOM));
  if (st == SPHSTAB_OK) {
    REQUIRE(n == order);
    for (i = 0; i < n * n; i++)
      REQUIRE(isfinite(a[i]));
  } else {
    REQUIRE(n == 77 && a[0] == SENT);
  }
  free(a);

  ere = alloc_or_die(order);
  eim = alloc_or_die(order);
  n = 77;
  st = sphstab_eigenvalues_k(sc, theta, ere, eim, &n);
  REQUIRE(known_status(st) && (fin || st == SPHSTAB_EDOM));
  if (st == SPHSTAB_OK) {
    REQUIRE(n == order);
    for (i = 0; i < n; i++)
      REQUIRE(isfinite(ere[i]) && isfinite(eim[i]));
    for (i = 1; i < n; i++)
      REQUIRE(hypot(ere[i], eim[i]) <= hypot(ere[i - 1], eim[i - 1]) * (1 + 4 * DBL_EPSILON));
  } else {
    REQUIRE(n == 77 && ere[0] == SENT && eim[0] == SENT);
  }
  free(ere);
  free(eim);

  g = SENT;
  st = sphstab_growth_factor_k(sc, theta, &g);
  REQUIRE(known_status(st) && (fin || st == SPHSTAB_EDOM));
  REQUIRE(st == SPHSTAB_OK ? isfinite(g) && g >= 0 : g == SENT);
  g = SENT;
  st = sphstab_growth_rate_k(sc, theta, &g);
  REQUIRE(known_status(st) && (fin || st == SPHSTAB_EDOM));
  REQUIRE(st == SPHSTAB_OK ? isfinite(g) : g == SENT);
  g = SENT;
  st = sphstab_growth_semidiscrete_k(sc, theta, &g);
  REQUIRE(known_status(st) && (fin || st == SPHSTAB_EDOM));
  REQUIRE(st == SPHSTAB_OK ? isfinite(g) : g == SENT);

  /* The one-mode map cell: O(n), every part. */
  for (what = 0; what <= SPHSTAB_CELL_ALL; what += 5) {
    memset(&cell, 0x5a, sizeof cell);
    st = sphstab_cell_eval(sc, theta, what, &cell);
    REQUIRE(known_status(st) && (fin || st == SPHSTAB_EDOM));
    if (st != SPHSTAB_OK)
      continue;
    REQUIRE((cell.computed & what) == what && (cell.computed & ~SPHSTAB_CELL_ALL) == 0);
    if (cell.computed & SPHSTAB_CELL_VERDICT)
      REQUIRE((int)cell.verdict >= 0 && (int)cell.verdict < SPHSTAB_CELL_COUNT);
    if (cell.computed & (SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_DT_MAX))
      REQUIRE((int)cell.scene_verdict >= 0 && (int)cell.scene_verdict < SPHSTAB_VERDICT_COUNT &&
              cell.dt_max >= 0 && !isnan(cell.dt_max));
    if (cell.computed & SPHSTAB_CELL_CRITERION)
      REQUIRE(isfinite(cell.criterion) && cell.criterion_sign >= -1 && cell.criterion_sign <= 1);
    if (cell.computed & SPHSTAB_CELL_GROWTH)
      REQUIRE(isfinite(cell.rate));
  }
}

/* The batch _kn forms over count modes equal the per-mode calls bit for bit,
 * and fail with the first failing mode's status. */
static void batch_k(const sphstab_scene *sc, const double *theta, size_t count, size_t tstride)
{
  size_t dim = sphstab_scene_dim(sc), order = sphstab_scene_order(sc), i, j, n;
  size_t astride = order * order, d2 = dim * dim;
  double *out = alloc_or_die(count * astride), *out2 = alloc_or_die(count * astride);
  double *one = alloc_or_die(astride), *one2 = alloc_or_die(astride);
  int st, sti, first;

  /* Growth rates, factors, semi-discrete rates: one value a mode, stride 1. */
  {
    int (*fn[3])(const sphstab_scene *, size_t, const double *, size_t, double *, size_t) = {
        sphstab_growth_rate_kn, sphstab_growth_factor_kn, sphstab_growth_semidiscrete_kn};
    int (*f1[3])(const sphstab_scene *, const double *, double *) = {
        sphstab_growth_rate_k, sphstab_growth_factor_k, sphstab_growth_semidiscrete_k};
    size_t w;
    for (w = 0; w < 3; w++) {
      for (i = 0; i < count; i++)
        out[i] = SENT;
      st = fn[w](sc, count, theta, tstride, out, 1);
      REQUIRE(known_status(st));
      first = SPHSTAB_OK;
      for (i = 0; i < count && first == SPHSTAB_OK; i++) {
        one[0] = SENT;
        sti = f1[w](sc, theta + i * tstride, one);
        if (sti == SPHSTAB_OK)
          REQUIRE(same_bits(one[0], out[i]));
        first = sti;
      }
      REQUIRE(st == first);
    }
  }

  /* Eigenvalues at a stride of the order. */
  st = sphstab_eigenvalues_kn(sc, count, theta, tstride, out, out2, order);
  REQUIRE(known_status(st));
  first = SPHSTAB_OK;
  for (i = 0; i < count && first == SPHSTAB_OK; i++) {
    n = 0;
    sti = sphstab_eigenvalues_k(sc, theta + i * tstride, one, one2, &n);
    if (sti == SPHSTAB_OK)
      for (j = 0; j < order; j++)
        REQUIRE(same_bits(one[j], out[i * order + j]) && same_bits(one2[j], out2[i * order + j]));
    first = sti;
  }
  REQUIRE(st == first);

  /* Amplification matrices at a stride of order^2. */
  st = sphstab_amplification_kn(sc, count, theta, tstride, out, astride);
  REQUIRE(known_status(st));
  first = SPHSTAB_OK;
  for (i = 0; i < count && first == SPHSTAB_OK; i++) {
    n = 0;
    sti = sphstab_amplification_k(sc, theta + i * tstride, one, &n);
    if (sti == SPHSTAB_OK)
      for (j = 0; j < astride; j++)
        REQUIRE(same_bits(one[j], out[i * astride + j]));
    first = sti;
  }
  REQUIRE(st == first);

  /* R and S at a stride of dim^2 (out and out2 hold count x order^2 >= count x dim^2). */
  st = sphstab_rs_kn(sc, count, theta, tstride, out, out2, d2);
  REQUIRE(known_status(st));
  first = SPHSTAB_OK;
  for (i = 0; i < count && first == SPHSTAB_OK; i++) {
    sti = sphstab_rs_k(sc, theta + i * tstride, one, one2);
    if (sti == SPHSTAB_OK)
      for (j = 0; j < d2; j++)
        REQUIRE(same_bits(one[j], out[i * d2 + j]) && same_bits(one2[j], out2[i * d2 + j]));
    first = sti;
  }
  REQUIRE(st == first);

  /* An overlapping stride is refused. */
  if (count > 1 && order > 1)
    REQUIRE(sphstab_eigenvalues_kn(sc, count, theta, tstride, out, out2, order - 1) ==
            SPHSTAB_EINVAL);

  /* The 1D _n forms: ENOTSUP or a documented status, finite on OK. */
  st = sphstab_growth_rate_n(sc, count, theta, tstride, out, 1);
  REQUIRE(known_status(st) && (dim == 1 || st != SPHSTAB_OK || count == 0));
  if (st == SPHSTAB_OK)
    for (i = 0; i < count; i++)
      REQUIRE(isfinite(out[i]));
  free(out);
  free(out2);
  free(one);
  free(one2);
}

/* sphstab_growth_rate_materials over two stress states at theta: each rate
 * that of growth_rate_k after set_material, to the last bit (analysis.h);
 * the scene is then set back to its own material. */
static void materials(reader *r, sphstab_scene *sc, const double *theta)
{
  sphstab_params p;
  double rho0[4], K[4], rate[2] = {SENT, SENT}, one = SENT;
  int st, st1, with_k;
  sphstab_scene_get_params(sc, &p);
  rho0[0] = p.rho0 * param(r, 1.0);
  rho0[2] = byte(r) < 240 ? p.rho0 * param(r, 1.0) : field(r);
  K[0] = p.bulk_modulus * param(r, 1.0);
  K[2] = byte(r) < 240 ? p.bulk_modulus * param(r, 1.0) : field(r);
  rho0[1] = rho0[3] = K[1] = K[3] = SENT; /* the stride is 2 */
  with_k = byte(r) & 1;
  st = sphstab_growth_rate_materials(sc, theta, 2, rho0, with_k ? K : NULL, 2, rate, 1);
  REQUIRE(known_status(st));
  if (st != SPHSTAB_OK) {
    REQUIRE(rate[1] == SENT);
    return;
  }
  REQUIRE(isfinite(rate[0]) && isfinite(rate[1]));
  /* A state the batch accepts is one set_material accepts (EDOM "as
   * set_material gives"). */
  st1 = sphstab_scene_set_material(sc, rho0[0], with_k ? K[0] : p.bulk_modulus);
  REQUIRE(st1 == SPHSTAB_OK);
  REQUIRE(sphstab_growth_rate_k(sc, theta, &one) == SPHSTAB_OK && same_bits(one, rate[0]));
  REQUIRE(sphstab_scene_set_material(sc, p.rho0, p.bulk_modulus) == SPHSTAB_OK);
}

/* The stress-state conversions and the material re-plans they feed. */
static void stress_state(reader *r, sphstab_scene *sc)
{
  sphstab_params before, after, q;
  double sigma[9], dev[9], rho0 = SENT, K = SENT, c;
  size_t i;
  int st;
  for (i = 0; i < 9; i++)
    sigma[i] = 0.0;
  sigma[0] = byte(r) < 200 ? 0.05 * (double)(int8_t)byte(r) / 128.0 : field(r);
  sigma[4] = byte(r) < 200 ? 0.05 * (double)(int8_t)byte(r) / 128.0 : field(r);
  sigma[8] = byte(r) < 200 ? 0.05 * (double)(int8_t)byte(r) / 128.0 : field(r);
  if (byte(r) & 1)
    sigma[1] = sigma[3] = 0.02 * (double)(int8_t)byte(r) / 128.0;
  if (byte(r) & 1)
    sigma[byte(r) % 9] = field(r); /* asymmetric, an entry the dimension does not read, NaN */
  c = param(r, 1.0);
  st = sphstab_material_from_stress(sc, sigma[0], c, &rho0, &K);
  REQUIRE(known_status(st));
  REQUIRE(st == SPHSTAB_OK ? isfinite(rho0) && rho0 > 0 && isfinite(K) && K > 0
                           : rho0 == SENT && K == SENT);
  sphstab_scene_get_params(sc, &before);
  if (st == SPHSTAB_OK) {
    st = sphstab_scene_set_material(sc, rho0, K);
    REQUIRE(known_status(st));
    sphstab_scene_get_params(sc, &after);
    if (st != SPHSTAB_OK)
      REQUIRE(memcmp(&before, &after, sizeof before) == 0);
  }
  for (i = 0; i < 9; i++)
    dev[i] = SENT;
  rho0 = K = SENT;
  st = sphstab_material_from_stress_tensor(sc, sigma, c, &rho0, &K, dev);
  REQUIRE(known_status(st));
  if (st != SPHSTAB_OK) {
    REQUIRE(rho0 == SENT && K == SENT && dev[0] == SENT && dev[8] == SENT);
    return;
  }
  REQUIRE(isfinite(rho0) && rho0 > 0 && isfinite(K) && K > 0);
  for (i = 0; i < 9; i++)
    REQUIRE(isfinite(dev[i]));
  /* Re-plan to that state (a solid if the deviator is not 0). */
  sphstab_scene_get_params(sc, &before);
  q = before;
  q.rho0 = rho0;
  q.bulk_modulus = K;
  memcpy(q.deviatoric_prestress, dev, sizeof dev);
  st = sphstab_scene_set_params(sc, &q);
  REQUIRE(known_status(st));
  sphstab_scene_get_params(sc, &after);
  if (st != SPHSTAB_OK)
    REQUIRE(memcmp(&before, &after, sizeof before) == 0);
}

/* The every-mode searches (bounded by the caller), and their consistency. */
static void searches_k(const sphstab_scene *sc, reader *r)
{
  sphstab_params p;
  size_t dim = sphstab_scene_dim(sc), a;
  double x = SENT, dtm = SENT, dtm2 = SENT, th[3] = {SENT, SENT, SENT}, rate = SENT;
  sphstab_verdict v = (sphstab_verdict)77;
  sphstab_cell cell;
  int st, stv, stg;
  unsigned what = byte(r) & 0x1fU;                     /* 0x10: an unknown bit */
  unsigned pick = dim == 1 ? 7U : 1U << (byte(r) % 3); /* which of the other three searches */
  sphstab_scene_get_params(sc, &p);

  st = sphstab_criterion(sc, &x);
  REQUIRE(known_status(st) && (st == SPHSTAB_OK ? isfinite(x) : x == SENT));
  stv = sphstab_stability(sc, &v, &dtm);
  REQUIRE(known_status(stv));
  if (stv == SPHSTAB_OK)
    REQUIRE((int)v >= 0 && (int)v < SPHSTAB_VERDICT_COUNT && dtm >= 0 && !isnan(dtm));
  else
    REQUIRE(v == (sphstab_verdict)77 && dtm == SENT);
  if (stv == SPHSTAB_OK && v == SPHSTAB_UNSTABLE)
    REQUIRE(dtm == 0.0);
  if (pick & 1U) {
    st = sphstab_dt_max(sc, &dtm2);
    REQUIRE(known_status(st));
    if (stv == SPHSTAB_OK && st == SPHSTAB_OK)
      REQUIRE(same_bits(dtm, dtm2));
  }
  if (pick & 2U) {
    stg = sphstab_max_growth_k(sc, th, &rate);
    REQUIRE(known_status(stg));
    if (stg == SPHSTAB_OK) {
      REQUIRE(isfinite(rate) && rate >= 0);
      for (a = 0; a < dim; a++)
        REQUIRE(isfinite(th[a]));
    } else {
      REQUIRE(th[0] == SENT && rate == SENT);
    }
    /* One search, one round-off rule: an unstable scene has a growing
     * fastest mode (analysis.h, sphstab_dt_max). */
    if (stv == SPHSTAB_OK && stg == SPHSTAB_OK && v == SPHSTAB_UNSTABLE)
      REQUIRE(rate > 0);
    /* ... and otherwise the fastest rate is positive only for dt > dt_max,
     * exactly, under every integrator.  (KDK and PEC once reported a
     * decaying oscillation as growing by a few 1e-18 where r dt was below
     * the round-off of their roots, alpha 1e-300 .. 1e-20: wendland-c2,
     * symmetric form, summation, Tait, dx 1.116, h/dx 2.8875, dt 0.1116 <
     * dt_max 6.04, KDK: STABLE, fastest rate 3.9e-18 at theta 0.547;
     * tests/test_regress.c, test_tiny_viscosity.) */
    if (stv == SPHSTAB_OK && stg == SPHSTAB_OK && v != SPHSTAB_UNSTABLE && p.dt <= dtm)
      REQUIRE(rate == 0);
  }
  st = sphstab_max_growth(sc, th, &rate);
  REQUIRE(known_status(st) && (dim == 1 || st == SPHSTAB_ENOTSUP));
  if (!(pick & 4U))
    return;

  memset(&cell, 0x5a, sizeof cell);
  st = sphstab_cell_eval(sc, NULL, what, &cell);
  REQUIRE(known_status(st) && (what <= SPHSTAB_CELL_ALL || st == SPHSTAB_EINVAL));
  if (st == SPHSTAB_OK) {
    REQUIRE((cell.computed & what) == what);
    if (cell.computed & (SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_DT_MAX)) {
      REQUIRE(cell.dt_max >= 0 && !isnan(cell.dt_max));
      if (stv == SPHSTAB_OK)
        REQUIRE(cell.scene_verdict == v && same_bits(cell.dt_max, dtm));
    }
    if (cell.computed & SPHSTAB_CELL_VERDICT) {
      REQUIRE((int)cell.verdict >= 0 && (int)cell.verdict < SPHSTAB_CELL_COUNT);
      REQUIRE((cell.verdict == SPHSTAB_CELL_UNSTABLE) == (cell.scene_verdict == SPHSTAB_UNSTABLE));
      if (cell.verdict != SPHSTAB_CELL_UNSTABLE)
        REQUIRE((cell.verdict == SPHSTAB_CELL_UNSTABLE_DT) == (p.dt > cell.dt_max));
    }
    if (cell.computed & SPHSTAB_CELL_GROWTH)
      REQUIRE(isfinite(cell.rate) && cell.rate >= 0);
  }
}

/* sphstab_stable_intervals with a small budget of pairs: the bounds buffer
 * sized exactly (cap pairs), the intervals ascending in [lo, hi]. */
static void intervals(reader *r, const sphstab_params *p, size_t dim)
{
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_find("cubic");
  double kappa = sphstab_kernel_support(k), lo, hi, *bounds;
  sphstab_axis axis = (sphstab_axis)(int)(byte(r) % (SPHSTAB_AXIS_COUNT + 1));
  size_t cap = byte(r) % 4, n = 7777, i;
  int st;
  if (dim != 1)
    axis = SPHSTAB_AXIS_DT; /* one search; the other axes scan 65 points */
  switch (axis) {
  case SPHSTAB_AXIS_H_OVER_DX:
    lo = (0.3 + byte(r) / 64.0);
    hi = lo + byte(r) / 64.0;
    if (hi * kappa > MAX_INTERVAL_SHELLS)
      return;
    break;
  case SPHSTAB_AXIS_STRAIN:
    lo = -0.05 * byte(r) / 255.0;
    hi = lo + 0.1 * byte(r) / 255.0;
    break;
  case SPHSTAB_AXIS_DT:
    lo = p->dt * byte(r) / 255.0;
    hi = byte(r) < 240 ? lo + 10.0 * p->dt * byte(r) / 255.0 : field(r);
    break;
  default:
    lo = byte(r) < 240 ? byte(r) / 255.0 : field(r);
    hi = lo + byte(r) / 128.0;
    break;
  }
  bounds = alloc_or_die(2 * cap);
  st = sphstab_stable_intervals(p, axis, lo, hi, cap > 0 ? bounds : NULL, cap, &n);
  REQUIRE(known_status(st) && (axis < SPHSTAB_AXIS_COUNT || st == SPHSTAB_EINVAL));
  if (st == SPHSTAB_OK) {
    REQUIRE(n <= 33);
    for (i = 0; i < 2 * (n < cap ? n : cap); i++) {
      REQUIRE(bounds[i] >= lo && bounds[i] <= hi);
      if (i > 0)
        REQUIRE(bounds[i] >= bounds[i - 1]);
    }
  } else {
    REQUIRE(n == 7777);
  }
  for (i = 2 * (n < cap ? n : cap); i < 2 * cap; i++)
    REQUIRE(bounds[i] == SENT);
  free(bounds);
}

/* One parameter set of the every-dimension decoder on a scene: plan (or
 * re-plan sc), then every call within the work bounds.  Returns the scene
 * (the new one, or sc), NULL when nothing planned. */
static sphstab_scene *exercise(reader *r, sphstab_scene *sc)
{
  sphstab_params p, before, got;
  const char *fname = "x", *reason = "x";
  double theta[MAX_BATCH * 4], cost_plan = SENT, cost_cell = SENT;
  size_t dim, i, count, tstride;
  int st, chk;
  decode_nd(r, &p);
  chk = sphstab_params_check_field(&p, &fname, &reason);
  REQUIRE(known_status(chk) && chk == sphstab_params_check(&p));
  REQUIRE(chk == SPHSTAB_OK ? fname == NULL && reason == NULL : fname != NULL && reason != NULL);
  st = sphstab_cell_cost(&p, NULL, SPHSTAB_CELL_ALL, &cost_plan, &cost_cell);
  REQUIRE(known_status(st));
  if (st == SPHSTAB_OK)
    REQUIRE(isfinite(cost_plan) && cost_plan >= 0 && isfinite(cost_cell) && cost_cell >= 0);
  if (too_big(&p))
    return sc;
  if (sc == NULL) {
    st = -1;
    sc = sphstab_scene_alloc(&p, &st);
    REQUIRE(known_status(st) && (sc != NULL) == (st == SPHSTAB_OK));
    REQUIRE(st == chk || (chk == SPHSTAB_OK && (st == SPHSTAB_EDOM || st == SPHSTAB_ENOMEM)));
    if (sc == NULL)
      return NULL;
  } else {
    sphstab_scene_get_params(sc, &before);
    st = sphstab_scene_set_params(sc, &p);
    REQUIRE(known_status(st));
    REQUIRE(st == chk || (chk == SPHSTAB_OK && (st == SPHSTAB_EDOM || st == SPHSTAB_ENOMEM)));
    sphstab_scene_get_params(sc, &got);
    if (st != SPHSTAB_OK) {
      REQUIRE(memcmp(&before, &got, sizeof got) == 0);
      return sc;
    }
  }
  dim = sphstab_scene_dim(sc);
  REQUIRE(dim == (size_t)p.dim);
  REQUIRE(sphstab_scene_order(sc) == expected_order(&p) &&
          sphstab_scene_order(sc) <= SPHSTAB_MAX_ORDER);
  REQUIRE(sphstab_scene_lattice(sc) != SPHSTAB_LATTICE_DEFAULT &&
          (p.lattice == SPHSTAB_LATTICE_DEFAULT || sphstab_scene_lattice(sc) == p.lattice));

  /* One-mode calls: up to four wave vectors, then the batch over them at a
   * stride of dim or dim + 1 (padding the caller leaves). */
  tstride = dim + (byte(r) & 1);
  count = byte(r) % (MAX_BATCH + 1);
  for (i = 0; i < MAX_BATCH * 4; i++)
    theta[i] = angle(r);
  for (i = 0; i < count; i++)
    per_mode_k(sc, theta + i * tstride);
  batch_k(sc, theta, count, tstride);
  if (dim == 1)
    per_theta(sc, theta[0]);
  if (finite_theta(theta, dim))
    materials(r, sc, theta);

  /* The searches, where they are fast (the bounds above). */
  if (dim == 1) {
    searches_k(sc, r);
    if ((double)sphstab_scene_shells(sc) <= MAX_INTERVAL_SHELLS && (byte(r) & 3) == 0)
      intervals(r, &p, dim); /* tens of milliseconds to 0.8 s under ASan: one input in four */
  } else if ((byte(r) & 3) == 0 && sphstab_scene_shells(sc) <= MAX_SEARCH_NEIGHBOURS &&
             sphstab_cell_cost(&p, NULL, SPHSTAB_CELL_ALL, NULL, &cost_cell) == SPHSTAB_OK &&
             cost_cell * 5e-9 <= MAX_SEARCH_SECONDS) {
    if (byte(r) < 64)
      intervals(r, &p, dim); /* the dt axis: one search and its end's check */
    else
      searches_k(sc, r);
  }
  if (dim == 1) {
    double speed = SENT;
    st = sphstab_long_wave_speed(sc, &speed);
    REQUIRE(known_status(st) && (st == SPHSTAB_OK ? isfinite(speed) && speed >= 0 : speed == SENT));
  }
  stress_state(r, sc);
  return sc;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  reader r;
  sphstab_scene *sc;
  r.p = data;
  r.n = size;
  if ((byte(&r) & 1) == 0) {
    run_1d(&r);
    return 0;
  }
  /* A scene, then a re-plan of it to a second parameter set (often of
   * another dimension, lattice or integrator). */
  sc = exercise(&r, NULL);
  if (sc != NULL)
    sc = exercise(&r, sc);
  sphstab_scene_free(sc);
  return 0;
}
