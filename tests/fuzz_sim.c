/* fuzz_sim.c: libFuzzer target: the integrator (state, kicks, modes, records, steps) and the fits on arbitrary bytes. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"

/*
 * Built by make fuzz (mk/quality.mk) with clang -fsanitize=fuzzer,address,
 * undefined.  The bytes choose a scene (kernel, form, density, dimension,
 * boundary, h/dx, dt, viscosity: mostly valid, each double sometimes raw
 * bits or an edge value), a particle count, then up to 24 operations on the
 * simulation (set_state and set_density with arbitrary doubles, kicks,
 * modes and waves with arbitrary numbers, projections, records and steps),
 * then both fits on arbitrary series.  The contract checked, with abort()
 * on a violation so that libFuzzer records the input:
 *   - no crash, hang, sanitizer report or GSL abort;
 *   - every status is a documented code, and a simulation is returned iff OK;
 *   - after any call the state is finite, and within the documented range
 *     of 2^20 box lengths;
 *   - a fit that returns OK returns finite numbers.
 * Work per input is bounded: at most 64 particles in 1D and 4 cells per side
 * in 2D/3D, h/dx at most 4, at most 24 x 16 steps.
 *
 * To replay an input: build/fuzz/fuzz_sim FILE.
 */

#define MAX_OPS 24
#define MAX_STEPS 16
#define MAX_N 64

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

static void decode(reader *r, sphstab_params *p, size_t *n, sphstab_boundary *b)
{
  uint8_t k = byte(r), d = byte(r);
  sphstab_params_init(p);
  p->kernel = sphstab_kernel_get(k % sphstab_kernel_count());
  p->form = (sphstab_form)(int)(byte(r) % 5);       /* 4 is invalid */
  p->density = (sphstab_density)(int)(byte(r) % 4); /* 3 is invalid */
  p->dim = 1 + d % 3;
  p->lattice = (sphstab_lattice)(int)((d / 3) % (SPHSTAB_LATTICE_COUNT + 1));
  p->dx = param(r, 1.0);
  p->h = p->dx * (0.8 + (byte(r) % 32) / 10.0); /* h/dx in [0.8, 3.9] */
  if (byte(r) == 255)
    p->h = number(r);
  p->mass = param(r, 1.0);
  p->rho0 = param(r, 1.0);
  p->bulk_modulus = param(r, 1.0);
  p->alpha = byte(r) < 128 ? 0.0 : param(r, 0.5);
  p->epsilon = byte(r) < 128 ? 0.0 : param(r, 0.01);
  p->dt = param(r, 0.1);
  *b = (sphstab_boundary)(int)(byte(r) % 3); /* 2 is invalid */
  *n = p->dim == 1 ? byte(r) % (MAX_N + 1) : byte(r) % 5;
}

/* Finite state within the documented range. */
static void check_state(const sphstab_sim *sim, size_t count, size_t dim, double *xi, double *v)
{
  size_t i;
  double L[3] = {0, 0, 0}, lmax = 0;
  REQUIRE(sphstab_sim_get_state(sim, xi, v) == SPHSTAB_OK);
  REQUIRE(sphstab_sim_box(sim, L) == SPHSTAB_OK);
  for (i = 0; i < dim; i++)
    lmax = fmax(lmax, L[i]);
  for (i = 0; i < count * dim; i++) {
    REQUIRE(isfinite(xi[i]) && isfinite(v[i]));
    REQUIRE(fabs(xi[i]) <= 1048576.0 * lmax);
  }
}

static void fuzz_fits(reader *r)
{
  double a[64], x = 0, y = 0;
  size_t n = byte(r) % 65, i, first, last;
  sphstab_growth_fit fit;
  int st;
  for (i = 0; i < n; i++) {
    uint8_t sel = byte(r);
    a[i] = sel < 192 ? 1e-3 * exp(0.01 * (double)(sel % 64) * (double)i) * cos((double)sel * (double)i)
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
     * reversed: the length check must refuse them without wrapping (a
     * longer window there would lie outside any array: no honest call). */
    first = SIZE_MAX - first;
    last = (last & 1) ? first - (last % 7) : first + (last % 4 < SIZE_MAX - first ? last % 4 : 0);
    st = sphstab_fit_recurrence(a, first, last, &x, &y);
    REQUIRE(st == SPHSTAB_EDOM);
    return;
  } else if (last >= n || first >= n) {
    return; /* an honest caller's window lies in its array */
  }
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
  size_t n, count, dim, op, nops;
  int st = -1;
  double *xi, *v, *buf;
  decode(&r, &p, &n, &b);
  sim = sphstab_sim_alloc(&p, n, b, &st);
  REQUIRE(known_status(st));
  REQUIRE((sim != NULL) == (st == SPHSTAB_OK));
  if (sim == NULL) {
    fuzz_fits(&r);
    return 0;
  }
  count = sphstab_sim_size(sim);
  dim = (size_t)p.dim;
  REQUIRE(count > 0 && count <= 4096);
  buf = (double *)malloc(4 * count * dim * sizeof *buf + (MAX_STEPS + 1) * sizeof *buf);
  if (buf == NULL)
    abort();
  xi = buf;
  v = buf + count * dim;
  nops = byte(&r) % (MAX_OPS + 1);
  for (op = 0; op < nops; op++) {
    uint8_t what = byte(&r);
    size_t i, idx = byte(&r);
    long nw[3];
    double e[3], c, s;
    nw[0] = (long)(int8_t)byte(&r);
    nw[1] = (long)(int8_t)byte(&r);
    nw[2] = byte(&r) == 255 ? (long)(((unsigned long)-1) >> 1) : (long)(int8_t)byte(&r);
    for (i = 0; i < 3; i++)
      e[i] = byte(&r) < 200 ? 1.0 - (double)i * 0.25 : number(&r);
    switch (what % 10) {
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
      size_t done = 0;
      st = sphstab_sim_record(sim, byte(&r) % (MAX_STEPS + 1), (sphstab_record)(int)(byte(&r) % 5),
                              byte(&r) & 1 ? (size_t)1 << (sizeof(size_t) * 8 - 1) : idx,
                              buf + 2 * count * dim, &done);
      break;
    }
    case 5:
      st = sphstab_sim_step(sim, byte(&r) % (MAX_STEPS + 1));
      break;
    case 6:
      for (i = 0; i < count; i++)
        buf[i] = byte(&r) < 220 ? 1.0 + 1e-3 * (double)(int8_t)byte(&r) : number(&r);
      st = sphstab_sim_set_density(sim, buf);
      break;
    case 7:
      st = sphstab_sim_add_wave(sim, nw, e, number(&r), number(&r), (sphstab_field)(int)(byte(&r) % 4));
      break;
    case 8:
      st = sphstab_sim_wave_amplitude(sim, nw, e, (sphstab_field)(int)(byte(&r) % 4), &c, &s);
      REQUIRE(st != SPHSTAB_OK || (isfinite(c) && isfinite(s)));
      break;
    default:
      st = sphstab_sim_get_density(sim, buf);
      REQUIRE(st != SPHSTAB_OK || isfinite(buf[0]));
      break;
    }
    REQUIRE(known_status(st));
    check_state(sim, count, dim, xi, v);
  }
  REQUIRE(sphstab_sim_momentum_k(sim, buf) == SPHSTAB_OK);
  free(buf);
  sphstab_sim_free(sim);
  fuzz_fits(&r);
  return 0;
}
