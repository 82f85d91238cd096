/* fuzz_sim.c: libFuzzer target: the integrator of every dimension (state, fields, waves, eigenmodes, held particles, steps) and the fits on arbitrary bytes. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"

/*
 * Built by make fuzz (mk/quality.mk) with clang -fsanitize=fuzzer,address,
 * undefined.  The bytes choose a scheme (kernel, form, density, dimension
 * 1 .. 3 and a lattice, sometimes of another dimension or unknown; the
 * boundary, periodic or SPHSTAB_FIXED_ENDS (held particles), sometimes
 * unknown; h/dx, dt, viscosity, the equation of state, the integrator,
 * artificial stress per particle or frozen, XSPH, an elastic solid with a
 * deviatoric prestress: mostly valid, each double sometimes raw bits or an
 * edge value), a size (mostly sphstab_sim_min_size's plus 0 .. 2, else
 * anything small), then up to 24 operations on the simulation: set_state
 * and set_density with arbitrary doubles, kicks, modes, plane waves with
 * odd directions (1e-200, 1e200, zero, non-finite), projections,
 * get_field and set_field of every field with buffers sized exactly as
 * the field documents, set_eigenmode and set_eigenmode_k from a scene
 * planned with the same parameters (sometimes another scheme's),
 * restarts, the synchronous velocity, the viscosity switch, records and
 * steps, the momentum and the neighbour-list count after each; then both
 * fits on arbitrary series.  The contract checked, with abort() on a
 * violation so that libFuzzer records the input:
 *   - no crash, hang, sanitizer report or GSL abort;
 *   - every status is a documented code, and a simulation is returned iff
 *     OK, of the size and dimension asked for;
 *   - after any call the state is finite, within the documented range of
 *     2^20 box lengths, and held particles are at rest on their sites;
 *   - a field read on OK is finite; a plane wave along a finite nonzero
 *     direction of any scale, of a moderate amplitude, is accepted;
 *   - after any call sphstab_sim_momentum is sphstab_sim_momentum_k's
 *     sum to the bit in 1D and NaN in 2D/3D, and sphstab_sim_rebuilds
 *     never decreases (at least 1 after a step); for NULL they are NaN
 *     and 0;
 *   - a fit that returns OK returns finite numbers.
 * Work per input is bounded: at most 64 particles in 1D and
 * MAX_PARTICLES_ND in 2D/3D (the size rule of the support, h/dx at most
 * 1.6 in 2D and 1.3 in 3D, keeps the boxes small), at most MAX_STEPS steps
 * a call and MAX_TOTAL_STEPS (1D) or MAX_TOTAL_STEPS_ND steps an input.
 *
 * To replay an input: build/fuzz/fuzz_sim FILE.
 */

#define MAX_OPS 24
#define MAX_STEPS 16
#define MAX_N 64
#define MAX_PARTICLES_ND 1100
#define MAX_TOTAL_STEPS 96
#define MAX_TOTAL_STEPS_ND 8
#define MAX_NS 6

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

/* A double: raw bits, a signed power of ten with a mantissa, or an edge value. */
static double number(reader *r)
{
  /* clang-format off */
  static const double edge[] = {0.0, -0.0, 1.0, -1.0, 0.5, 1e-10, 1e-300, 1e300,
                                DBL_MIN, DBL_MAX, -DBL_MAX, 4.9406564584124654e-324,
                                (double)INFINITY, -(double)INFINITY, (double)NAN, 1e100};
  /* clang-format on */
  uint8_t sel = byte(r);
  switch (sel % 4) {
  case 0:
    return raw_double(r);
  case 1:
  case 2: {
    int e = (int)byte(r) - 128;
    double m = 1.0 + byte(r) / 256.0;
    return (sel & 4 ? -1.0 : 1.0) * m * pow(10.0, (double)e / (sel % 4 == 1 ? 1.0 : 10.0));
  }
  default:
    return edge[byte(r) % (sizeof edge / sizeof edge[0])];
  }
}

/* A positive parameter: usually a moderate value, sometimes anything. */
static double param(reader *r, double typical)
{
  uint8_t b = byte(r);
  if (b < 200)
    return typical * (0.5 + b / 200.0);
  return number(r);
}

#define REQUIRE(cond)                                                                              \
  do {                                                                                             \
    if (!(cond)) {                                                                                 \
      fprintf(stderr, "fuzz_sim: contract violated at line %d: %s\n", __LINE__, #cond);            \
      abort();                                                                                     \
    }                                                                                              \
  } while (0)

static int known_status(int st)
{
  return st == SPHSTAB_OK || st == SPHSTAB_EINVAL || st == SPHSTAB_EDOM || st == SPHSTAB_ENOMEM ||
         st == SPHSTAB_ENOTSUP || st == SPHSTAB_ENOCONV || st == SPHSTAB_EBLOWUP;
}

/* A lattice: the default, one of dim's, another dimension's, or unknown. */
static sphstab_lattice lattice_of(reader *r, int dim)
{
  static const sphstab_lattice of_dim[3][3] = {
      {SPHSTAB_LATTICE_CHAIN, SPHSTAB_LATTICE_CHAIN, SPHSTAB_LATTICE_DEFAULT},
      {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_LATTICE_DEFAULT},
      {SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC, SPHSTAB_LATTICE_FCC}};
  uint8_t b = byte(r);
  if (b < 232)
    return of_dim[dim - 1][b % 3];
  return (sphstab_lattice)((int)(b % (SPHSTAB_LATTICE_COUNT + 2)) - 1); /* -1 .. COUNT */
}

/* A deviatoric prestress of the shape dim reads (traceless, symmetric),
 * sometimes not (asymmetric, an entry dim does not read, non-finite). */
static void prestress(reader *r, int dim, double s0[9])
{
  uint8_t kind = byte(r);
  int i;
  for (i = 0; i < 9; i++)
    s0[i] = 0.0;
  if (kind % 4 == 0)
    return;
  s0[0] = 0.2 * (double)(int8_t)byte(r) / 128.0;
  if (dim > 1) {
    s0[4] = 0.2 * (double)(int8_t)byte(r) / 128.0;
    s0[1] = s0[3] = 0.1 * (double)(int8_t)byte(r) / 128.0;
    s0[8] = -(s0[0] + s0[4]);
  }
  if (dim == 3)
    s0[5] = s0[7] = 0.1 * (double)(int8_t)byte(r) / 128.0;
  if (kind >= 240)
    s0[byte(r) % 9] = number(r);
}

static void decode(reader *r, sphstab_params *p, size_t *n, sphstab_boundary *b)
{
  static const double hdx_span[3] = {3.1, 1.0, 0.7}; /* h/dx from 0.6 (0.8 in 1D) */
  uint8_t k = byte(r), d = byte(r), x;
  sphstab_params_init(p);
  p->kernel = sphstab_kernel_get(k % sphstab_kernel_count());
  p->form = (sphstab_form)(int)(byte(r) % 5);             /* 4 is invalid */
  p->density = (sphstab_density)((int)(byte(r) % 5) - 1); /* DEFAULT .. COUNT (invalid) */
  p->dim = 1 + d % 3;
  p->lattice = lattice_of(r, p->dim);
  p->dx = param(r, 1.0);
  p->h = p->dx * ((p->dim == 1 ? 0.8 : 0.6) + hdx_span[p->dim - 1] * (byte(r) % 32) / 31.0);
  if (byte(r) == 255)
    p->h = number(r);
  p->mass = param(r, 1.0);
  p->rho0 = param(r, 1.0);
  p->bulk_modulus = param(r, 1.0);
  p->alpha = byte(r) < 128 ? 0.0 : param(r, 0.5);
  p->epsilon = byte(r) < 128 ? 0.0 : param(r, 0.01);
  p->dt = param(r, 0.1);
  x = byte(r);
  p->eos = (sphstab_eos)(int)(x < 240 ? x % SPHSTAB_EOS_COUNT : x % (SPHSTAB_EOS_COUNT + 2));
  if (byte(r) >= 192)
    p->gamma = param(r, 7.0);
  if (p->eos == SPHSTAB_EOS_TAIT && byte(r) >= 128)
    p->background_pressure = param(r, 0.5);
  x = byte(r);
  p->integrator = (sphstab_integrator)(int)(x < 240 ? x % SPHSTAB_INTEGRATOR_COUNT
                                                    : x % (SPHSTAB_INTEGRATOR_COUNT + 2));
  if (byte(r) >= 160) {
    p->as_epsilon = param(r, 0.2);
    p->as_epsilon_c = byte(r) < 128 ? 0.0 : param(r, 0.1);
    if (byte(r) >= 192)
      p->as_n = param(r, 4.0);
    if (byte(r) >= 192)
      p->as_dp = p->dx * param(r, 1.0);
    p->as_frozen = byte(r) & 1;
  }
  p->xsph_epsilon = byte(r) < 192 ? 0.0 : param(r, 0.3);
  if (byte(r) >= 160) {
    p->xsph_epsilon = 0.0; /* not with a solid (ENOTSUP): keep the solid */
    p->shear_modulus = byte(r) < 64 ? 0.0 : param(r, 0.5);
    prestress(r, p->dim, p->deviatoric_prestress);
  }
  x = byte(r);
  *b = (sphstab_boundary)(int)(x < 240 ? x % 2 : 2); /* 2 is invalid */
  if (sphstab_sim_min_size(p, *b, n) == SPHSTAB_OK && byte(r) < 224)
    *n += byte(r) % 3;
  else
    *n = p->dim == 1 ? byte(r) % (MAX_N + 1) : byte(r) % 5;
}

/* The number of doubles of a field a particle (0: the scheme has none). */
static size_t field_comps(const sphstab_params *p, size_t dim, sphstab_field f)
{
  size_t i, ns = dim == 1 ? 1 : dim == 2 ? 3 : 6;
  int solid = p->shear_modulus > 0.0, cont = p->density == SPHSTAB_DENSITY_CONTINUITY;
  int pec = p->integrator == SPHSTAB_INTEGRATOR_PEC;
  for (i = 0; i < 9; i++)
    solid |= p->deviatoric_prestress[i] != 0.0;
  switch (f) {
  case SPHSTAB_FIELD_POSITION:
  case SPHSTAB_FIELD_VELOCITY:
    return dim;
  case SPHSTAB_FIELD_DENSITY:
    return cont ? 1 : 0;
  case SPHSTAB_FIELD_ACCELERATION:
    return p->integrator == SPHSTAB_INTEGRATOR_KDK ? dim : 0;
  case SPHSTAB_FIELD_HALF_POSITION:
  case SPHSTAB_FIELD_HALF_VELOCITY:
    return pec ? dim : 0;
  case SPHSTAB_FIELD_HALF_DENSITY:
    return pec && cont ? 1 : 0;
  case SPHSTAB_FIELD_STRESS:
    return solid ? ns : 0;
  case SPHSTAB_FIELD_HALF_STRESS:
    return pec && solid ? ns : 0;
  default:
    return 0;
  }
}

/* The particles of a box of n conventional cells a side (sim.h: square
 * and cubic 1 a cell, hexagonal 2, BCC 2, FCC 4); 1D: n.  0 for a lattice
 * the dimension does not have (the simulation is refused). */
static size_t box_count(const sphstab_params *p, size_t n)
{
  size_t per, nd = p->dim == 1 ? n : p->dim == 2 ? n * n : n * n * n;
  switch (p->lattice) {
  case SPHSTAB_LATTICE_DEFAULT:
  case SPHSTAB_LATTICE_CHAIN:
  case SPHSTAB_LATTICE_SQUARE:
  case SPHSTAB_LATTICE_CUBIC:
    per = 1;
    break;
  case SPHSTAB_LATTICE_HEXAGONAL:
  case SPHSTAB_LATTICE_BCC:
    per = 2;
    break;
  case SPHSTAB_LATTICE_FCC:
    per = 4;
    break;
  default:
    per = 0;
  }
  return nd * per;
}

/* Finite state within the documented range; held particles at rest on their sites. */
static void check_state(const sphstab_sim *sim, size_t count, size_t dim, double *xi, double *v)
{
  size_t i, a;
  double L[3] = {0, 0, 0}, lmax = 0;
  REQUIRE(sphstab_sim_get_state(sim, xi, v) == SPHSTAB_OK);
  REQUIRE(sphstab_sim_box(sim, L) == SPHSTAB_OK);
  for (i = 0; i < dim; i++)
    lmax = fmax(lmax, L[i]);
  for (i = 0; i < count * dim; i++) {
    REQUIRE(isfinite(xi[i]) && isfinite(v[i]));
    REQUIRE(fabs(xi[i]) <= 1048576.0 * lmax);
  }
  for (i = 0; i < count; i++)
    if (sphstab_sim_is_held(sim, i))
      for (a = 0; a < dim; a++)
        REQUIRE(xi[i * dim + a] == 0.0 && v[i * dim + a] == 0.0);
}

/* The momentum in both forms (sphstab_sim_momentum is the 1D one: the
 * same sum as sphstab_sim_momentum_k's, to the bit, and NaN in 2D/3D)
 * and the neighbour-list builds, which never decrease: *rebuilds is the
 * count seen last, updated. */
static void check_counters(const sphstab_sim *sim, size_t dim, size_t *rebuilds)
{
  double mom[3], m = sphstab_sim_momentum(sim);
  size_t rb = sphstab_sim_rebuilds(sim);
  REQUIRE(sphstab_sim_momentum_k(sim, mom) == SPHSTAB_OK);
  if (dim == 1)
    REQUIRE(m == mom[0] || (isnan(m) && isnan(mom[0])));
  else
    REQUIRE(isnan(m));
  REQUIRE(rb >= *rebuilds);
  *rebuilds = rb;
}

/* A direction of ncomp components: moderate, of a tiny or huge scale (any
 * finite nonzero direction must be accepted), zero, or arbitrary.  Returns
 * its scale when it is a scaled moderate one, -1 when it is zero, else 0. */
static double direction(reader *r, double *e, size_t ncomp)
{
  uint8_t sel = byte(r);
  double scale = sel % 6 == 1 ? 1e-200 : sel % 6 == 2 ? 1e200 : 1.0;
  size_t i;
  for (i = 0; i < ncomp; i++)
    e[i] = 0.0;
  switch (sel % 6) {
  case 0:
  case 1:
  case 2:
    for (i = 0; i < ncomp; i++)
      e[i] = scale * (double)(int8_t)byte(r) / 64.0;
    e[byte(r) % (ncomp > 0 ? ncomp : 1)] = scale; /* never all zero */
    return scale;
  case 3:
    return -1.0; /* zero: EDOM */
  default:
    for (i = 0; i < ncomp; i++)
      e[i] = byte(r) < 128 ? (double)(int8_t)byte(r) : number(r);
    return 0.0;
  }
}

/* A scene for set_eigenmode(_k): the simulation's parameters, or another
 * scheme's (then EINVAL). */
static sphstab_scene *eigen_scene(reader *r, const sphstab_params *p, int *other)
{
  sphstab_params q = *p;
  uint8_t b = byte(r);
  *other = 0;
  if (b >= 224) {
    q.integrator = (sphstab_integrator)(((int)q.integrator + 1) % SPHSTAB_INTEGRATOR_COUNT);
    *other = 1;
  } else if (b >= 208) {
    q.alpha += 0.25;
    *other = 1;
  }
  return sphstab_scene_alloc(&q, NULL);
}

static void fuzz_fits(reader *r)
{
  double a[64], x = 0, y = 0;
  size_t n = byte(r) % 65, i, first, last;
  sphstab_growth_fit fit;
  int st;
  for (i = 0; i < n; i++) {
    uint8_t sel = byte(r);
    a[i] = sel < 192
               ? 1e-3 * exp(0.01 * (double)(sel % 64) * (double)i) * cos((double)sel * (double)i)
               : number(r);
  }
  st = sphstab_fit_growth(a, n, number(r), &fit);
  REQUIRE(known_status(st));
  if (st == SPHSTAB_OK)
    REQUIRE(isfinite(fit.rate) && isfinite(fit.factor) && fit.first <= fit.last && fit.last < n);
  first = byte(r);
  last = byte(r);
  if (byte(r) & 1) {
    /* Indices near SIZE_MAX with a window shorter than 5 points or
     * reversed: no array's indices (a negative count converted), refused
     * with EINVAL before the length check (include/sphstab/fit.h), without
     * wrapping.  (The check of 0.2.0 wanted EDOM, the length check's.) */
    first = SIZE_MAX - first;
    last = (last & 1) ? first - (last % 7) : first + (last % 4 < SIZE_MAX - first ? last % 4 : 0);
    st = sphstab_fit_recurrence(a, first, last, &x, &y);
    REQUIRE(st == SPHSTAB_EINVAL);
    return;
  }
  if (last >= n || first >= n)
    return; /* an honest caller's window lies in its array */
  st = sphstab_fit_recurrence(a, first, last, &x, &y);
  REQUIRE(known_status(st));
  REQUIRE(st != SPHSTAB_OK || (isfinite(x) && isfinite(y)));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  reader r = {data, size};
  sphstab_params p;
  sphstab_boundary b;
  sphstab_sim *sim;
  size_t n, count, dim, op, nops, steps_left, rebuilds = 0;
  int st = -1;
  double *xi, *v, *buf, *fbuf;
  decode(&r, &p, &n, &b);
  if (p.dim > 1 && box_count(&p, n) > MAX_PARTICLES_ND)
    return 0; /* valid, just slow to plan and step under ASan */
  sim = sphstab_sim_alloc(&p, n, b, &st);
  REQUIRE(known_status(st));
  REQUIRE((sim != NULL) == (st == SPHSTAB_OK));
  REQUIRE(sphstab_sim_rebuilds(NULL) == 0 && isnan(sphstab_sim_momentum(NULL)));
  if (sim == NULL) {
    fuzz_fits(&r);
    return 0;
  }
  count = sphstab_sim_size(sim);
  dim = (size_t)p.dim;
  REQUIRE(sphstab_sim_dim(sim) == dim && count > 0);
  REQUIRE(count == box_count(&p, n));
  steps_left = dim == 1 ? MAX_TOTAL_STEPS : MAX_TOTAL_STEPS_ND;
  buf = (double *)malloc(4 * count * dim * sizeof *buf + (MAX_STEPS + 1) * sizeof *buf);
  if (buf == NULL)
    abort();
  xi = buf;
  v = buf + count * dim;
  nops = byte(&r) % (MAX_OPS + 1);
  for (op = 0; op < nops; op++) {
    uint8_t what = byte(&r);
    size_t i, idx = byte(&r), ns;
    long nw[3];
    double e[MAX_NS], c, s, scale;
    sphstab_field f;
    nw[0] = (long)(int8_t)byte(&r);
    nw[1] = (long)(int8_t)byte(&r);
    nw[2] = byte(&r) == 255 ? (long)(((unsigned long)-1) >> 1) : (long)(int8_t)byte(&r);
    for (i = 0; i < 3; i++)
      e[i] = byte(&r) < 200 ? 1.0 - (double)i * 0.25 : number(&r);
    e[3] = e[4] = e[5] = 0.5;
    f = (sphstab_field)(int)(byte(&r) % (SPHSTAB_FIELD_COUNT + 1)); /* COUNT is unknown */
    ns = field_comps(&p, dim, f);
    switch (what % 18) {
    case 0: /* an arbitrary state, mostly small */
      for (i = 0; i < 2 * count * dim; i++)
        buf[i] = byte(&r) < 220 ? 1e-3 * (double)(int8_t)byte(&r) * p.dx : number(&r);
      st = sphstab_sim_set_state(sim, byte(&r) & 1 ? xi : NULL, byte(&r) & 1 ? v : NULL);
      break;
    case 1:
      st = sphstab_sim_kick(sim, idx % (count + 1), number(&r));
      break;
    case 2:
      st = sphstab_sim_add_mode(sim, byte(&r) & 1 ? SIZE_MAX - idx : idx, number(&r), number(&r),
                                (sphstab_field)(int)(byte(&r) % 4));
      break;
    case 3:
      st = sphstab_sim_mode_amplitude(sim, idx, (sphstab_field)(int)(byte(&r) % 4), &c, &s);
      REQUIRE(st != SPHSTAB_OK || (isfinite(c) && isfinite(s)));
      break;
    case 4: {
      size_t done = 0, k = byte(&r) % (MAX_STEPS + 1);
      if (k > steps_left)
        k = steps_left;
      steps_left -= k;
      st = sphstab_sim_record(sim, k, (sphstab_record)(int)(byte(&r) % 5),
                              byte(&r) & 1 ? (size_t)1 << (sizeof(size_t) * 8 - 1) : idx,
                              buf + 2 * count * dim, &done);
      REQUIRE(done <= k);
      break;
    }
    case 5: {
      size_t k = byte(&r) % (MAX_STEPS + 1), before = sphstab_sim_steps(sim);
      if (k > steps_left)
        k = steps_left;
      steps_left -= k;
      st = sphstab_sim_step(sim, k);
      REQUIRE(st != SPHSTAB_OK || sphstab_sim_steps(sim) == before + k);
      REQUIRE(st != SPHSTAB_OK || k == 0 || sphstab_sim_rebuilds(sim) >= 1); /* a list was built */
      break;
    }
    case 6:
      for (i = 0; i < count; i++)
        buf[i] = byte(&r) < 220 ? 1.0 + 1e-3 * (double)(int8_t)byte(&r) : number(&r);
      st = sphstab_sim_set_density(sim, buf);
      break;
    case 7: /* a plane wave along an odd direction of the field's components */
      scale = direction(&r, e, ns > 0 ? ns : dim);
      c = p.dx * 1e-3 / (scale > 0 ? scale : 1.0);
      st = sphstab_sim_add_wave(sim, nw, e, byte(&r) < 200 ? c : number(&r), 0.3, f);
      if (scale < 0.0 && f != SPHSTAB_FIELD_DENSITY && f != SPHSTAB_FIELD_HALF_DENSITY)
        REQUIRE(st != SPHSTAB_OK); /* e = 0 (a density ignores e) */
      break;
    case 8:
      scale = direction(&r, e, ns > 0 ? ns : dim);
      st = sphstab_sim_wave_amplitude(sim, nw, e, f, &c, &s);
      REQUIRE(st != SPHSTAB_OK || (isfinite(c) && isfinite(s)));
      if (scale < 0.0 && f != SPHSTAB_FIELD_DENSITY && f != SPHSTAB_FIELD_HALF_DENSITY)
        REQUIRE(st != SPHSTAB_OK); /* e = 0 */
      break;
    case 9:
      st = sphstab_sim_get_density(sim, buf);
      REQUIRE(st != SPHSTAB_OK || isfinite(buf[0]));
      break;
    case 10: /* get a field into a buffer of exactly its size, perturb, set it back */
      fbuf = (double *)malloc((count * (ns > 0 ? ns : 1)) * sizeof *fbuf);
      if (fbuf == NULL)
        abort();
      st = sphstab_sim_get_field(sim, f, fbuf);
      REQUIRE(known_status(st));
      REQUIRE((int)f < SPHSTAB_FIELD_COUNT || st == SPHSTAB_EINVAL);
      REQUIRE((ns > 0) == (st == SPHSTAB_OK) || (int)f >= SPHSTAB_FIELD_COUNT);
      if (st == SPHSTAB_OK) {
        for (i = 0; i < count * ns; i++)
          REQUIRE(isfinite(fbuf[i]));
        for (i = 0; i < count * ns; i++) {
          uint8_t sel = byte(&r);
          if (sel < 128)
            fbuf[i] +=
                1e-4 * (double)(int8_t)byte(&r) *
                (f == SPHSTAB_FIELD_DENSITY || f == SPHSTAB_FIELD_HALF_DENSITY ? fbuf[i] : p.dx);
          else if (sel >= 252)
            fbuf[i] = number(&r);
        }
        st = sphstab_sim_set_field(sim, f, fbuf);
      }
      free(fbuf);
      break;
    case 11: { /* set_eigenmode_k from a planned scene */
      int other = 0;
      sphstab_scene *sc = eigen_scene(&r, &p, &other);
      if (sc == NULL) {
        st = SPHSTAB_OK;
        break;
      }
      if (byte(&r) < 32)
        nw[0] = nw[1] = nw[2] = 0; /* k = 0: EDOM */
      st = sphstab_sim_set_eigenmode_k(sim, sc, nw, byte(&r) < 224 ? p.dx * 1e-3 : number(&r));
      if (nw[0] == 0 && nw[1] == 0 && nw[2] == 0 && !other)
        REQUIRE(st != SPHSTAB_OK);
      if (other)
        REQUIRE(st != SPHSTAB_OK);
      sphstab_scene_free(sc);
      break;
    }
    case 12: { /* the 1D set_eigenmode */
      int other = 0;
      sphstab_scene *sc = eigen_scene(&r, &p, &other);
      if (sc == NULL) {
        st = SPHSTAB_OK;
        break;
      }
      st = sphstab_sim_set_eigenmode(sim, sc, idx % (count + 2),
                                     byte(&r) < 224 ? 1e-3 * p.dx : number(&r));
      if (other)
        REQUIRE(st != SPHSTAB_OK);
      sphstab_scene_free(sc);
      break;
    }
    case 13:
      fbuf = (double *)malloc(count * dim * sizeof *fbuf);
      if (fbuf == NULL)
        abort();
      st = sphstab_sim_synchronous_velocity(sim, fbuf);
      if (st == SPHSTAB_OK)
        for (i = 0; i < count * dim; i++)
          REQUIRE(isfinite(fbuf[i]));
      free(fbuf);
      break;
    case 14:
      st = sphstab_sim_restart(sim);
      break;
    case 15:
      st = sphstab_sim_set_viscosity(sim,
                                     (sphstab_viscosity)(int)(byte(&r) % (SPHSTAB_VISC_COUNT + 1)));
      break;
    case 16: /* a plane wave along a scaled moderate direction of a moderate amplitude: accepted */
      if (ns == 0 || (f != SPHSTAB_FIELD_POSITION && f != SPHSTAB_FIELD_VELOCITY)) {
        st = SPHSTAB_OK;
        break;
      }
      scale = direction(&r, e, ns);
      if (!(scale > 0.0)) {
        st = SPHSTAB_OK;
        break;
      }
      nw[2] = (long)(int8_t)byte(&r);
      {
        double en = 0.0;
        for (i = 0; i < ns; i++)
          en = fmax(en, fabs(e[i]));
        st = sphstab_sim_add_wave(sim, nw, e, p.dx * 1e-6 / en, 0.3, f);
      }
      REQUIRE(st == SPHSTAB_OK);
      st = sphstab_sim_wave_amplitude(sim, nw, e, f, &c, &s);
      REQUIRE(known_status(st) && (st != SPHSTAB_OK || (isfinite(c) && isfinite(s))));
      break;
    default: {
      double L[3], mom[3];
      fbuf = (double *)malloc(count * dim * sizeof *fbuf);
      if (fbuf == NULL)
        abort();
      REQUIRE(sphstab_sim_sites(sim, fbuf) == SPHSTAB_OK && sphstab_sim_box(sim, L) == SPHSTAB_OK);
      for (i = 0; i < count * dim; i++)
        REQUIRE(isfinite(fbuf[i]) && fbuf[i] >= -1e-9 * L[i % dim] && fbuf[i] <= L[i % dim]);
      free(fbuf);
      st = sphstab_sim_momentum_k(sim, mom);
      break;
    }
    }
    REQUIRE(known_status(st));
    check_state(sim, count, dim, xi, v);
    check_counters(sim, dim, &rebuilds);
    REQUIRE(isfinite(sphstab_sim_time(sim)));
  }
  REQUIRE(sphstab_sim_momentum_k(sim, buf) == SPHSTAB_OK);
  free(buf);
  sphstab_sim_free(sim);
  fuzz_fits(&r);
  return 0;
}
