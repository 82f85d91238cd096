/* fields.c: perturbing and observing a simulation through its state table: the fields, plane waves in every dimension, the 1D modes and kicks as their special case, recording. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/array.h"
#include "core/num.h"
#include "sim/sim.h"

/*
 * Every call here goes through the state table (sim.h): a field is a row,
 * count x comps values at an address that the time integrator may move
 * (PEC's kept state), stored as deviations (the density as drho = rho -
 * rho_bar).  A change that would leave a value beyond its row's bound (or a
 * density <= 0) is refused before anything is written, and a change of
 * what the integrator keeps makes it recompute what depends on it.
 *
 * Waves: k_a = 2 pi nwave[a] / box_a has the phase k.X_q = pi P_q / n at
 * site q, with the integer P_q = sum_a nwave[a] g_qa mod 2n (g the site's
 * coordinates in half conventional cells, X_qa / box_a = g_qa / (2n)
 * exactly): the argument is reduced in integers, so a phase is exact
 * whatever the box size, and the self-conjugate waves (every P_q a multiple
 * of n: sin(k.X) = 0 on every site) are known exactly.  The 1D lattice
 * mode k (theta = 2 pi k / n) is the wave nwave = k, e = 1.
 */

/* a b mod m without overflow for a, b < m. */
static unsigned long long mulmod(unsigned long long a, unsigned long long b, unsigned long long m)
{
  unsigned long long r = 0;
  if (m <= 4294967296ULL)
    return (a * b) % m;
  a %= m;
  while (b > 0) { /* shift-and-add: every partial sum stays below 2m */
    if (b & 1)
      r = r >= m - a ? r - (m - a) : r + a;
    a = a >= m - a ? a - (m - a) : a + a;
    b >>= 1;
  }
  return r;
}

void sphstab__sim_wave(const sphstab_sim *sim, const long *nwave, unsigned long long w[3])
{
  unsigned long long m = 2ULL * (unsigned long long)sim->n;
  size_t a;
  for (a = 0; a < sim->dim; a++) {
    /* |nwave| mod m, then negated mod m: no overflow even for LONG_MIN. */
    unsigned long long mag =
        nwave[a] < 0 ? 0ULL - (unsigned long long)nwave[a] : (unsigned long long)nwave[a];
    mag %= m;
    w[a] = nwave[a] < 0 && mag != 0 ? m - mag : mag;
  }
}

void sphstab__sim_trig(const sphstab_sim *sim, const unsigned long long w[3], size_t q, double *c,
                       double *s, int *neutral)
{
  unsigned long long m = 2ULL * (unsigned long long)sim->n, P = 0;
  size_t a, d = sim->dim;
  for (a = 0; a < d; a++)
    P = (P + mulmod(w[a], (unsigned long long)sim->g[q * d + a] % m, m)) % m;
  *neutral = P == 0 || 2 * P == m;
  if (P == 0) {
    *c = 1.0;
    *s = 0.0;
  } else if (2 * P == m) {
    *c = -1.0;
    *s = 0.0;
  } else {
    double t = SPHSTAB__PI * (double)P / (double)sim->n;
    *c = cos(t);
    *s = sin(t);
  }
}

/* The row of field f: EINVAL for an unknown field, ENOTSUP for one the
 * scheme does not have. */
static int row_of(const sphstab_sim *sim, sphstab_field f, const sphstab__row **r)
{
  if ((int)f < 0 || (int)f >= SPHSTAB_FIELD_COUNT)
    return SPHSTAB_EINVAL;
  *r = sphstab__sim_row(sim, f);
  return *r ? SPHSTAB_OK : SPHSTAB_ENOTSUP;
}

/* 1 if u may be stored in row r: within its bound, and a positive field
 * stays positive. */
static int storable(const sphstab__row *r, double u)
{
  return fabs(u) <= r->bound && (!r->positive || r->zero[0] + u > 0.0);
}

/* 1 if field f has one value per particle (the densities): a wave's
 * direction e is not used. */
static int scalar(sphstab_field f)
{
  return f == SPHSTAB_FIELD_DENSITY || f == SPHSTAB_FIELD_HALF_DENSITY;
}

/* After a change of row r: what the integrator keeps was changed. */
static void touched(sphstab_sim *sim, const sphstab__row *r)
{
  if (r->in_kept)
    sphstab__step_touch(sim->step);
}

int sphstab_sim_get_field(const sphstab_sim *sim, sphstab_field f, double *out)
{
  const sphstab__row *r;
  const double *x;
  size_t i, n;
  int st;
  if (sim == NULL || out == NULL)
    return SPHSTAB_EINVAL;
  if ((st = row_of(sim, f, &r)) != SPHSTAB_OK)
    return st;
  x = sphstab__sim_values(sim, r);
  n = sim->count * r->comps;
  for (i = 0; i < n; i++)
    out[i] = r->zero[i % r->comps] + sphstab__row_value(r, x[i]);
  return SPHSTAB_OK;
}

/* A wave to add: amplitude dir cos(k.X + phase) at the reduced wave w, with
 * cp, sp = cos, sin of the phase. */
typedef struct {
  const unsigned long long *w;
  const double *dir;
  double amplitude, cp, sp;
} wave;

/* The new values of row r for the free particles, all checked before any is
 * written (EDOM, nothing changed): in - zero (in given), or the present
 * values plus the wave wv. */
static int put(sphstab_sim *sim, const sphstab__row *r, const double *in, const wave *wv)
{
  double *x = sphstab__sim_values(sim, r);
  size_t q, a, nc = r->comps;
  int pass;
  for (pass = 0; pass < 2; pass++)
    for (q = 0; q < sim->count; q++) {
      double c, s, pat = 0.0;
      int neutral;
      if (sim->held[q])
        continue;
      if (wv) {
        sphstab__sim_trig(sim, wv->w, q, &c, &s, &neutral);
        pat = wv->amplitude * (c * wv->cp - s * wv->sp); /* cos(k.X + phase) */
      }
      for (a = 0; a < nc; a++) {
        double u = in ? sphstab__row_store(r, in[q * nc + a] - r->zero[a])
                      : x[q * nc + a] + sphstab__row_store(r, pat * wv->dir[a]);
        if (pass == 0 && !storable(r, u))
          return SPHSTAB_EDOM;
        if (pass == 1)
          x[q * nc + a] = u;
      }
    }
  touched(sim, r);
  return SPHSTAB_OK;
}

int sphstab_sim_set_field(sphstab_sim *sim, sphstab_field f, const double *in)
{
  const sphstab__row *r;
  int st;
  if (sim == NULL || in == NULL)
    return SPHSTAB_EINVAL;
  if ((st = row_of(sim, f, &r)) != SPHSTAB_OK)
    return st;
  return put(sim, r, in, NULL);
}

/* 1 if the d components of e are finite and not all zero; the unit vector
 * e / |e| into u (d <= SPHSTAB__MAX_NS: a 3D stress has 6) and |e| into
 * *norm, both formed scaled by the largest component (a power of two), so
 * that no square over- or underflows: (1e-200, 0) and (1e200, 1e200) are
 * directions. */
static int direction_ok(const double *e, size_t d, double *u, double *norm)
{
  size_t a;
  double s = 0.0, top = 0.0;
  int k;
  for (a = 0; a < d; a++) {
    if (!sphstab__finite(e[a]))
      return 0;
    top = fmax(top, fabs(e[a]));
  }
  if (!(top > 0.0))
    return 0;
  k = ilogb(top);
  for (a = 0; a < d; a++) {
    u[a] = ldexp(e[a], -k);
    s += u[a] * u[a];
  }
  s = sqrt(s);
  for (a = 0; a < d; a++)
    u[a] /= s;
  *norm = ldexp(s, k);
  return 1;
}

/* add_wave on the reduced wave w, the arguments checked but for e. */
static int add_reduced(sphstab_sim *sim, const unsigned long long w[3], const double *e,
                       double amplitude, double phase, sphstab_field f)
{
  const sphstab__row *r;
  double unit[SPHSTAB__MAX_NS], norm, one = 1.0;
  wave wv;
  int st;
  if ((st = row_of(sim, f, &r)) != SPHSTAB_OK)
    return st;
  wv.w = w;
  wv.dir = scalar(f) ? &one : e;
  wv.amplitude = amplitude;
  if (!sphstab__finite(amplitude) || !sphstab__finite(phase) ||
      !direction_ok(wv.dir, r->comps, unit, &norm))
    return SPHSTAB_EDOM;
  wv.cp = cos(phase);
  wv.sp = sin(phase);
  return put(sim, r, NULL, &wv);
}

int sphstab_sim_add_wave(sphstab_sim *sim, const long *nwave, const double *e, double amplitude,
                         double phase, sphstab_field f)
{
  unsigned long long w[3];
  if (sim == NULL || nwave == NULL || (e == NULL && !scalar(f)))
    return SPHSTAB_EINVAL;
  sphstab__sim_wave(sim, nwave, w);
  return add_reduced(sim, w, e, amplitude, phase, f);
}

int sphstab_sim_add_mode(sphstab_sim *sim, size_t k, double amplitude, double phase,
                         sphstab_field field)
{
  unsigned long long w[3] = {0, 0, 0};
  double one = 1.0;
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  if (sim->dim > 1)
    return SPHSTAB_ENOTSUP; /* 2D/3D: sphstab_sim_add_wave */
  if (!sphstab__finite(amplitude) || !sphstab__finite(phase) || k > sim->n / 2)
    return SPHSTAB_EDOM;
  w[0] = k;
  return add_reduced(sim, w, &one, amplitude, phase, field);
}

/* The sums of the projection of row r's values on the reduced wave w along
 * dir: s[0..4] = sum cos^2, sin^2, cos sin, f cos, f sin (f = dir.x); 1 if
 * sin vanishes on every site (a self-conjugate wave). */
static int project(const sphstab_sim *sim, const sphstab__row *r, const unsigned long long w[3],
                   const double *dir, double s[5])
{
  const double *x = sphstab__sim_values(sim, r);
  size_t q, a, nc = r->comps;
  int all_neutral = 1;
  memset(s, 0, 5 * sizeof *s);
  for (q = 0; q < sim->count; q++) {
    double cc, ss, proj = 0.0;
    int neutral;
    sphstab__sim_trig(sim, w, q, &cc, &ss, &neutral);
    all_neutral &= neutral;
    for (a = 0; a < nc; a++)
      proj += dir[a] * sphstab__row_value(r, x[q * nc + a]);
    s[0] += cc * cc;
    s[1] += ss * ss;
    s[2] += cc * ss;
    s[3] += proj * cc;
    s[4] += proj * ss;
  }
  return all_neutral;
}

/* The mean of the field along e = norm u (u a unit vector) at k = 0 is
 * its zero's projection plus the mean deviation's. */
static void add_mean(const sphstab__row *r, const unsigned long long w[3], size_t d,
                     const double *u, double norm, double *c)
{
  size_t a;
  double z = 0.0;
  for (a = 0; a < d; a++)
    if (w[a] != 0)
      return;
  for (a = 0; a < r->comps; a++)
    z += u[a] * r->zero[a];
  if (z != 0.0)
    *c += z / norm;
}

int sphstab_sim_wave_amplitude(const sphstab_sim *sim, const long *nwave, const double *e,
                               sphstab_field f, double *c, double *s)
{
  const sphstab__row *r;
  unsigned long long w[3];
  double unit[SPHSTAB__MAX_NS], norm, one = 1.0, S[5], det;
  int st;
  if (sim == NULL || nwave == NULL || c == NULL || s == NULL || (e == NULL && !scalar(f)))
    return SPHSTAB_EINVAL;
  if ((st = row_of(sim, f, &r)) != SPHSTAB_OK)
    return st;
  if (!direction_ok(scalar(f) ? &one : e, r->comps, unit, &norm))
    return SPHSTAB_EDOM;
  sphstab__sim_wave(sim, nwave, w);
  /* The least-squares fit f = e (c cos + s sin) + rest: the normal
   * equations of the (cos, sin) pair, which are orthogonal with equal norms
   * N/2 except for waves whose double 2k lies in the box's reciprocal
   * lattice; for a self-conjugate wave sin vanishes and s = 0. */
  /* Along the unit vector, then over |e| (f = e c cos = (e / |e|) |e| c cos). */
  if (project(sim, r, w, unit, S)) {
    *c = S[3] / S[0] / norm;
    *s = 0.0;
  } else {
    det = S[0] * S[1] - S[2] * S[2];
    if (!(det > 1e-12 * S[0] * S[1]))
      return SPHSTAB_EDOM; /* cos and sin patterns parallel on the sites */
    *c = (S[1] * S[3] - S[2] * S[4]) / det / norm;
    *s = (S[0] * S[4] - S[2] * S[3]) / det / norm;
  }
  add_mean(r, w, sim->dim, unit, norm, c);
  if (!sphstab__finite(*c) || !sphstab__finite(*s))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}

int sphstab_sim_mode_amplitude(const sphstab_sim *sim, size_t k, sphstab_field field, double *c,
                               double *s)
{
  const sphstab__row *r;
  unsigned long long w[3] = {0, 0, 0};
  double S[5], one = 1.0, wt;
  size_t n;
  int st;
  if (sim == NULL || c == NULL || s == NULL)
    return SPHSTAB_EINVAL;
  if (sim->dim > 1)
    return SPHSTAB_ENOTSUP; /* 2D/3D: sphstab_sim_wave_amplitude */
  n = sim->n;
  if (k > n / 2)
    return SPHSTAB_EDOM;
  if ((st = row_of(sim, field, &r)) != SPHSTAB_OK)
    return st;
  /* The projection of the wave's sums: (2/n) sum f cos, (2/n) sum f sin
   * (1/n at k = 0 and k = n/2, where sin vanishes). */
  w[0] = k;
  project(sim, r, w, &one, S);
  wt = (k == 0 || k == n - k) ? 1.0 / (double)n : 2.0 / (double)n;
  *c = wt * S[3];
  *s = wt * S[4];
  add_mean(r, w, 1, &one, 1.0, c);
  return SPHSTAB_OK;
}

int sphstab_sim_kick(sphstab_sim *sim, size_t i, double dv)
{
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  if (sim->dim > 1)
    return SPHSTAB_ENOTSUP; /* one velocity component per particle is 1D */
  if (i >= sim->n || sim->held[i] || !sphstab__finite(dv) || !sphstab__finite(sim->v[i] + dv))
    return SPHSTAB_EDOM;
  sim->v[i] += dv;
  return SPHSTAB_OK;
}

int sphstab_sim_record(sphstab_sim *sim, size_t nsteps, sphstab_record what, size_t index,
                       double *out, size_t *done)
{
  size_t s, i, n;
  double *cosk = NULL, wt;
  const double *f;
  int st = SPHSTAB_OK, mode;
  /* out holds nsteps + 1 doubles: an nsteps that no array could hold is a
   * negative count converted (EINVAL; the index is a particle or mode
   * number, EDOM beyond the simulation's below). */
  if (sim == NULL || out == NULL || nsteps >= (size_t)PTRDIFF_MAX / sizeof *out)
    return SPHSTAB_EINVAL;
  if ((int)what < (int)SPHSTAB_RECORD_VELOCITY || (int)what > (int)SPHSTAB_RECORD_MODE_VELOCITY)
    return SPHSTAB_EINVAL;
  if (sim->dim > 1)
    return SPHSTAB_ENOTSUP; /* 2D/3D: step and sphstab_sim_wave_amplitude */
  n = sim->n;
  mode = what >= SPHSTAB_RECORD_MODE_POSITION;
  if ((!mode && index >= n) || (mode && index > n / 2))
    return SPHSTAB_EDOM;
  if (mode) {
    /* The mode's cosines once, not n cos() calls per step. */
    unsigned long long w[3] = {0, 0, 0};
    cosk = (double *)malloc(n * sizeof *cosk);
    if (cosk == NULL)
      return SPHSTAB_ENOMEM;
    w[0] = index;
    for (i = 0; i < n; i++) {
      double sn;
      int neutral;
      sphstab__sim_trig(sim, w, i, &cosk[i], &sn, &neutral);
    }
  }
  wt = (index == 0 || index == n - index) ? 1.0 / (double)n : 2.0 / (double)n;
  f = (what == SPHSTAB_RECORD_VELOCITY || what == SPHSTAB_RECORD_MODE_VELOCITY) ? sim->v : sim->xi;
  if (done)
    *done = 0;
  for (s = 0; s <= nsteps; s++) {
    if (s > 0 && (st = sphstab_sim_step(sim, 1)) != SPHSTAB_OK)
      break;
    if (mode) {
      double sum = 0.0;
      for (i = 0; i < n; i++)
        sum += f[i] * cosk[i];
      out[s] = wt * sum;
    } else {
      out[s] = f[index];
    }
    if (done)
      *done = s;
  }
  free(cosk);
  return st;
}
