/* sim_measure.c: perturbing and observing a simulation: lattice modes, kicks, eigenmodes, recording. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "core/num.h"
#include "sim/sim.h"

/* cos and sin of 2 pi k i / n with the argument reduced exactly first
 * (k i mod n), so that long chains lose no accuracy. */
static void mode_trig(size_t k, size_t i, size_t n, double *c, double *s)
{
  size_t idx = (size_t)(((unsigned long long)k * (unsigned long long)i) % n);
  double a;
  if (idx == n - idx) { /* exactly pi (no 2 idx: it could wrap) */
    *c = -1.0;
    *s = 0.0;
    return;
  }
  if (idx == 0) {
    *c = 1.0;
    *s = 0.0;
    return;
  }
  a = 2.0 * SPHSTAB__PI * (double)idx / (double)n;
  *c = cos(a);
  *s = sin(a);
}

/* The state array of a field: positions, velocities, the density
 * perturbation drho = rho - rho_bar of continuity (the only estimator where
 * the density is state), KDK's stored acceleration, PEC's half state;
 * ENOTSUP for a field the scheme does not have. */
static int field_of(const sphstab_sim *sim, sphstab_field field, double **f)
{
  int cont = sim->p.density == SPHSTAB_DENSITY_CONTINUITY;
  int kdk = sim->step->type->keeps == SPHSTAB__KEEPS_RATE;
  int pec = sim->step->type->keeps == SPHSTAB__KEEPS_STATE;
  size_t M = sim->count * sim->dim;
  switch (field) {
  case SPHSTAB_FIELD_POSITION:
    *f = sim->xi;
    return SPHSTAB_OK;
  case SPHSTAB_FIELD_VELOCITY:
    *f = sim->v;
    return SPHSTAB_OK;
  case SPHSTAB_FIELD_DENSITY:
    *f = sim->drho;
    return cont ? SPHSTAB_OK : SPHSTAB_ENOTSUP;
  case SPHSTAB_FIELD_ACCELERATION:
    *f = sim->step->kept;
    return kdk ? SPHSTAB_OK : SPHSTAB_ENOTSUP;
  case SPHSTAB_FIELD_HALF_POSITION:
    *f = sim->step->kept + M;
    return pec ? SPHSTAB_OK : SPHSTAB_ENOTSUP;
  case SPHSTAB_FIELD_HALF_VELOCITY:
    *f = sim->step->kept;
    return pec ? SPHSTAB_OK : SPHSTAB_ENOTSUP;
  case SPHSTAB_FIELD_HALF_DENSITY:
    *f = sim->step->kept + 2 * M;
    return pec && cont ? SPHSTAB_OK : SPHSTAB_ENOTSUP;
  default:
    return SPHSTAB_EINVAL;
  }
}

static int is_density(sphstab_field f)
{
  return f == SPHSTAB_FIELD_DENSITY || f == SPHSTAB_FIELD_HALF_DENSITY;
}

static int is_position(sphstab_field f)
{
  return f == SPHSTAB_FIELD_POSITION || f == SPHSTAB_FIELD_HALF_POSITION;
}

/* A change of PEC's half state makes its F(y^{n-1/2}) stale. */
static void touched(sphstab_sim *sim, sphstab_field f)
{
  if (f == SPHSTAB_FIELD_HALF_POSITION || f == SPHSTAB_FIELD_HALF_VELOCITY ||
      f == SPHSTAB_FIELD_HALF_DENSITY)
    sphstab__step_touch(sim->step);
}

/* The largest displacement a position field may hold. */
static double position_bound(const sphstab_sim *sim)
{
  size_t a;
  double bound = 0.0;
  for (a = 0; a < sim->dim; a++)
    bound = fmax(bound, SPHSTAB__XI_MAX_BOXES * sim->box[a]);
  return bound;
}

int sphstab_sim_get_field(const sphstab_sim *sim, sphstab_field f, double *out)
{
  double *x;
  size_t i, nc;
  int st;
  if (sim == NULL || out == NULL)
    return SPHSTAB_EINVAL;
  if ((st = field_of(sim, f, &x)) != SPHSTAB_OK)
    return st;
  if (is_density(f)) {
    for (i = 0; i < sim->count; i++)
      out[i] = sim->rho_bar + x[i];
    return SPHSTAB_OK;
  }
  nc = sim->dim;
  memcpy(out, x, sim->count * nc * sizeof *out);
  return SPHSTAB_OK;
}

int sphstab_sim_set_field(sphstab_sim *sim, sphstab_field f, const double *in)
{
  double *x, bound;
  size_t i, a, nc;
  int st;
  if (sim == NULL || in == NULL)
    return SPHSTAB_EINVAL;
  if ((st = field_of(sim, f, &x)) != SPHSTAB_OK)
    return st;
  nc = is_density(f) ? 1 : sim->dim;
  bound = is_position(f) ? position_bound(sim) : DBL_MAX;
  for (i = 0; i < sim->count; i++)
    for (a = 0; a < nc; a++) {
      double y = in[i * nc + a];
      if (sim->held[i])
        continue;
      if (!(fabs(y) <= bound) || (is_density(f) && !(y > 0.0)))
        return SPHSTAB_EDOM;
    }
  for (i = 0; i < sim->count; i++)
    for (a = 0; a < nc; a++)
      if (!sim->held[i])
        x[i * nc + a] = is_density(f) ? in[i] - sim->rho_bar : in[i * nc + a];
  touched(sim, f);
  return SPHSTAB_OK;
}

int sphstab_sim_add_mode(sphstab_sim *sim, size_t k, double amplitude, double phase,
                         sphstab_field field)
{
  size_t i;
  double *f, bound;
  int st, pass;
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  if (sim->dim > 1)
    return SPHSTAB_ENOTSUP; /* 2D/3D: sphstab_sim_add_wave */
  if (!sphstab__finite(amplitude) || !sphstab__finite(phase) || k > sim->n / 2)
    return SPHSTAB_EDOM;
  if ((st = field_of(sim, field, &f)) != SPHSTAB_OK)
    return st;
  /* The state must stay representable: check every new value first, so
   * that a refused perturbation changes nothing. */
  bound = is_position(field) ? sim->xmax : DBL_MAX;
  for (pass = 0; pass < 2; pass++) {
    for (i = 0; i < sim->n; i++) {
      double c, s, x;
      if (sim->held[i])
        continue;
      mode_trig(k, i, sim->n, &c, &s);
      /* cos(theta i + phase) = cos(theta i) cos(phase) - sin(theta i) sin(phase). */
      x = f[i] + amplitude * (c * cos(phase) - s * sin(phase));
      if (pass == 0 && !(fabs(x) <= bound))
        return SPHSTAB_EDOM;
      if (pass == 1)
        f[i] = x;
    }
  }
  touched(sim, field);
  if (is_density(field)) {
    for (i = 0; i < sim->n; i++)
      if (!(sim->rho_bar + f[i] > 0.0))
        return SPHSTAB_EDOM; /* (the state is then the caller's to reset) */
  }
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

/* 1 if scene and simulation describe the same scheme. */
static int same_scheme(const sphstab_params *a, const sphstab_params *b)
{
  return a->kernel == b->kernel && a->dim == b->dim && a->dx == b->dx && a->h == b->h &&
         a->mass == b->mass && a->rho0 == b->rho0 && a->bulk_modulus == b->bulk_modulus &&
         a->alpha == b->alpha && a->epsilon == b->epsilon && a->dt == b->dt &&
         a->form == b->form && a->density == b->density && a->lattice == b->lattice &&
         a->as_epsilon == b->as_epsilon && a->as_epsilon_c == b->as_epsilon_c &&
         a->as_n == b->as_n && a->as_dp == b->as_dp && a->as_frozen == b->as_frozen &&
         a->xsph_epsilon == b->xsph_epsilon && a->eos == b->eos && a->gamma == b->gamma &&
         a->background_pressure == b->background_pressure && a->integrator == b->integrator;
}

/* 1 if p is a scheme of version 0.2 (the leapfrog without remedies, the
 * linear EOS), whose eigenmode starts are kept bit for bit. */
static int plain_scheme(const sphstab_params *p)
{
  return p->as_epsilon == 0.0 && p->as_epsilon_c == 0.0 && p->xsph_epsilon == 0.0 &&
         p->eos == SPHSTAB_EOS_LINEAR && p->integrator == SPHSTAB_INTEGRATOR_LEAPFROG;
}

static void wave_reduce(const sphstab_sim *sim, const long *nwave, unsigned long long w[3]);
static void wave_trig(const sphstab_sim *sim, const unsigned long long w[3], size_t q, double *c,
                      double *s, int *neutral);
static int growing_eigenvector(const double *a, size_t n, double *vec);

/* The largest order of a scheme's state: PEC with continuity in 3D. */
#define MAX_ORDER 14

/* Start on the eigenvector vec of the scheme's amplification matrix on the
 * wave w (reduced), every component of the state scaled by sc: the
 * positions, velocities and accelerations as cos(k.X) patterns, the
 * densities (basis -i drho) as -vec sin(k.X).  EDOM (nothing changed) if a
 * value is not representable; ENOMEM. */
static int set_from_eigenvector(sphstab_sim *sim, const unsigned long long w[3], const double *vec,
                                double sc)
{
  size_t d = sim->dim, M = sim->count * d, N = sim->count, q, a, i, next;
  int cont = sim->p.density == SPHSTAB_DENSITY_CONTINUITY, st;
  double *buf, *cq, *sq, bound = position_bound(sim);
  buf = (double *)malloc((2 * M + 2 * N) * sizeof *buf);
  if (buf == NULL)
    return SPHSTAB_ENOMEM;
  cq = buf + 2 * M;
  sq = cq + N;
  for (q = 0; q < N; q++) {
    int neutral;
    wave_trig(sim, w, q, &cq[q], &sq[q], &neutral);
  }
  /* Every value first: a start that cannot be represented changes nothing.
   * Index i of the basis: b = i mod (2d [+1]) within its half (PEC has two:
   * y^n, y^{n-1/2}); d <= b < 2d a position, b = 2d a density. */
  next = 2 * d + (cont ? 1 : 0);
  for (i = 0; i < sphstab__sim_order(sim); i++) {
    double top = fabs(sc * vec[i]);
    size_t b = i % next;
    int kdk_a = sim->p.integrator == SPHSTAB_INTEGRATOR_KDK && i >= next;
    if (!sphstab__finite(sc * vec[i]) || (!kdk_a && cont && b == 2 * d && !(top < sim->rho_bar)) ||
        (!kdk_a && b >= d && b < 2 * d && !(top <= bound))) {
      free(buf);
      return SPHSTAB_EDOM;
    }
  }
  for (q = 0; q < N; q++)
    for (a = 0; a < d; a++) {
      buf[q * d + a] = sc * vec[d + a] * cq[q];
      buf[M + q * d + a] = sc * vec[a] * cq[q];
    }
  st = sphstab_sim_set_state(sim, buf, buf + M);
  for (q = 0; st == SPHSTAB_OK && q < N; q++) {
    if (cont)
      sim->drho[q] = -sc * vec[2 * d] * sq[q];
    for (a = 0; a < d; a++) {
      if (sim->p.integrator == SPHSTAB_INTEGRATOR_KDK)
        sim->step->kept[q * d + a] = sc * vec[next + a] * cq[q];
      if (sim->p.integrator == SPHSTAB_INTEGRATOR_PEC) {
        sim->step->kept[q * d + a] = sc * vec[next + a] * cq[q];
        sim->step->kept[M + q * d + a] = sc * vec[next + d + a] * cq[q];
      }
    }
    if (cont && sim->p.integrator == SPHSTAB_INTEGRATOR_PEC)
      sim->step->kept[2 * M + q] = -sc * vec[next + 2 * d] * sq[q];
  }
  sphstab__step_touch(sim->step);
  free(buf);
  return st;
}

/* The general start of set_eigenmode(_k): the growing eigenvector of the
 * scene's matrix A (order m) at the reduced wave w; its position part
 * scaled to length |amplitude| (1D: to +|amplitude|). */
static int start_general(sphstab_sim *sim, const unsigned long long w[3], const double *A, size_t m,
                         double amplitude)
{
  double vec[MAX_ORDER], un = 0.0;
  size_t a, d = sim->dim;
  int st;
  if (m != sphstab__sim_order(sim))
    return SPHSTAB_EINVAL;
  if ((st = growing_eigenvector(A, m, vec)) != SPHSTAB_OK)
    return st;
  for (a = 0; a < d; a++)
    un += vec[d + a] * vec[d + a];
  un = sqrt(un);
  if (!(un > 0.0))
    return SPHSTAB_EDOM; /* a pure velocity or density mode */
  if (d == 1 && vec[1] < 0.0)
    un = -un;
  return set_from_eigenvector(sim, w, vec, fabs(amplitude) / un);
}

int sphstab_sim_set_eigenmode(sphstab_sim *sim, const sphstab_scene *scene, size_t k,
                              double amplitude)
{
  sphstab_params sp;
  double r, sv, dt, a00, a01, a10, a11, B, D, lam, u0, u1, ratio, theta, *xi, *v;
  size_t i, n;
  int st;
  if (sim == NULL || scene == NULL)
    return SPHSTAB_EINVAL;
  if (!sim->periodic || sim->dim > 1)
    return SPHSTAB_ENOTSUP; /* 2D/3D: sphstab_sim_set_eigenmode_k */
  if (k > sim->n / 2 || k == 0 || !sphstab__finite(amplitude))
    return SPHSTAB_EDOM;
  sphstab_scene_get_params(scene, &sp);
  if (!same_scheme(&sp, &sim->p))
    return SPHSTAB_EINVAL;
  theta = k == sim->n - k ? SPHSTAB__PI : 2.0 * SPHSTAB__PI * (double)k / (double)sim->n;
  if (!plain_scheme(&sim->p)) {
    double A[MAX_ORDER * MAX_ORDER];
    unsigned long long w[3] = {0, 0, 0};
    size_t m = 0;
    long nw = (long)k;
    if (sphstab_scene_order(scene) > MAX_ORDER)
      return SPHSTAB_EINVAL;
    if ((st = sphstab_amplification(scene, theta, A, &m)) != SPHSTAB_OK)
      return st;
    wave_reduce(sim, &nw, w);
    return start_general(sim, w, A, m, amplitude);
  }
  st = sphstab_rs(scene, theta, &r, &sv);
  if (st != SPHSTAB_OK)
    return st;
  /* The 2x2 matrix on (dv, dx); for continuity density its eigenvectors are
   * those of the summation subspace drho = 2 i m S1 dx, which set_state
   * enters by initialising rho by summation. */
  dt = sim->p.dt;
  a00 = 1.0 - r * dt;
  a01 = sv * dt;
  a10 = dt * (1.0 - r * dt);
  a11 = 1.0 + sv * dt * dt;
  B = 0.5 * (a00 + a11);
  D = sv * dt * dt + 0.25 * (sv * dt * dt - r * dt) * (sv * dt * dt - r * dt);
  if (D < 0.0)
    return SPHSTAB_EDOM; /* complex pair: no real growing eigenvector */
  lam = B >= 0.0 ? B + sqrt(D) : B - sqrt(D);
  /* (A - lam I) u = 0: u = (a01, lam - a00) or (lam - a11, a10), whichever
   * is larger (the better-conditioned row). */
  if (fabs(a01) + fabs(lam - a00) >= fabs(lam - a11) + fabs(a10)) {
    u0 = a01;
    u1 = lam - a00;
  } else {
    u0 = lam - a11;
    u1 = a10;
  }
  if (u1 == 0.0)
    return SPHSTAB_EDOM;
  ratio = u0 / u1; /* dv per unit dx */
  n = sim->n;
  xi = (double *)malloc(2 * n * sizeof *xi);
  if (xi == NULL)
    return SPHSTAB_ENOMEM;
  v = xi + n;
  for (i = 0; i < n; i++) {
    double c, s;
    mode_trig(k, i, n, &c, &s);
    xi[i] = fabs(amplitude) * c;
    v[i] = fabs(amplitude) * ratio * c;
  }
  st = sphstab_sim_set_state(sim, xi, v);
  free(xi);
  return st;
}

int sphstab_sim_mode_amplitude(const sphstab_sim *sim, size_t k, sphstab_field field, double *c,
                               double *s)
{
  double *f, sc = 0.0, ss = 0.0, w;
  size_t i, n;
  int st;
  if (sim == NULL || c == NULL || s == NULL)
    return SPHSTAB_EINVAL;
  if (sim->dim > 1)
    return SPHSTAB_ENOTSUP; /* 2D/3D: sphstab_sim_wave_amplitude */
  n = sim->n;
  if (k > n / 2)
    return SPHSTAB_EDOM;
  if ((st = field_of(sim, field, &f)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < n; i++) {
    double cc, si;
    mode_trig(k, i, n, &cc, &si);
    sc += f[i] * cc;
    ss += f[i] * si;
  }
  w = (k == 0 || k == n - k) ? 1.0 / (double)n : 2.0 / (double)n;
  *c = w * sc;
  *s = w * ss;
  if (is_density(field) && k == 0)
    *c += sim->rho_bar; /* the mean of rho = rho_bar + drho */
  return SPHSTAB_OK;
}

int sphstab_sim_record(sphstab_sim *sim, size_t nsteps, sphstab_record what, size_t index,
                       double *out, size_t *done)
{
  size_t s, i, n;
  double *cosk = NULL, w;
  const double *f;
  int st = SPHSTAB_OK, mode;
  if (sim == NULL || out == NULL)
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
    cosk = (double *)malloc(n * sizeof *cosk);
    if (cosk == NULL)
      return SPHSTAB_ENOMEM;
    for (i = 0; i < n; i++) {
      double sn;
      mode_trig(index, i, n, &cosk[i], &sn);
    }
  }
  w = (index == 0 || index == n - index) ? 1.0 / (double)n : 2.0 / (double)n;
  if (done)
    *done = 0;
  for (s = 0; s <= nsteps; s++) {
    if (s > 0 && (st = sphstab_sim_step(sim, 1)) != SPHSTAB_OK)
      break;
    /* The state's arrays after the step (PEC commits by swapping them). */
    f = (what == SPHSTAB_RECORD_VELOCITY || what == SPHSTAB_RECORD_MODE_VELOCITY) ? sim->v : sim->xi;
    if (mode) {
      double sum = 0.0;
      for (i = 0; i < n; i++)
        sum += f[i] * cosk[i];
      out[s] = w * sum;
    } else {
      out[s] = f[index];
    }
    if (done)
      *done = s;
  }
  free(cosk);
  return st;
}

/* ------------------------------------------------------------------------ */
/* Plane waves in every dimension                                           */

/*
 * A wave k_a = 2 pi nwave[a] / box_a has the phase k.X_I = pi P_I / n at
 * site q, with the integer P_I = sum_a nwave[a] g_Ia mod 2n (g the site's
 * coordinates in half conventional cells, X_Ia / box_a = g_Ia / (2n)
 * exactly): the argument is reduced in integers, so a phase is exact
 * whatever the box size, and the self-conjugate waves (every P_I a multiple
 * of n: sin(k.X) = 0 on every site) are known exactly.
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

/* nwave reduced mod 2n into w[0..dim-1]. */
static void wave_reduce(const sphstab_sim *sim, const long *nwave, unsigned long long w[3])
{
  unsigned long long m = 2ULL * (unsigned long long)sim->n;
  size_t a;
  for (a = 0; a < sim->dim; a++) {
    /* |nwave| mod m, then negated mod m: no overflow even for LONG_MIN. */
    unsigned long long mag = nwave[a] < 0 ? 0ULL - (unsigned long long)nwave[a] : (unsigned long long)nwave[a];
    mag %= m;
    w[a] = nwave[a] < 0 && mag != 0 ? m - mag : mag;
  }
}

/* cos and sin of k.X_I; *neutral = 1 when sin(k.X_I) is exactly 0. */
static void wave_trig(const sphstab_sim *sim, const unsigned long long w[3], size_t q, double *c,
                      double *s, int *neutral)
{
  unsigned long long m = 2ULL * (unsigned long long)sim->n, P = 0;
  size_t a, d = sim->dim;
  for (a = 0; a < d; a++) {
    unsigned long long g = d > 1 ? (unsigned long long)sim->g[q * d + a] : 2ULL * (unsigned long long)q;
    P = (P + mulmod(w[a], g % m, m)) % m;
  }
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

/* The state array of a field and its number of components per particle. */
static int field_nd(const sphstab_sim *sim, sphstab_field field, double **f, size_t *nc)
{
  int st = field_of(sim, field, f);
  *nc = is_density(field) ? 1 : sim->dim;
  return st;
}

/* 1 if the dim components of e are finite and not all zero; |e|^2 in *e2. */
static int direction_ok(const double *e, size_t d, double *e2)
{
  size_t a;
  double s = 0.0;
  for (a = 0; a < d; a++) {
    if (!sphstab__finite(e[a]))
      return 0;
    s += e[a] * e[a];
  }
  *e2 = s;
  return sphstab__finite(s) && s > 0.0;
}

int sphstab_sim_add_wave(sphstab_sim *sim, const long *nwave, const double *e, double amplitude,
                         double phase, sphstab_field f)
{
  unsigned long long w[3];
  double *x, bound = 0.0, e2, cp, sp, one = 1.0;
  const double *dir;
  size_t nc, q, a, d;
  int st, pass;
  if (sim == NULL || nwave == NULL || (e == NULL && !is_density(f)))
    return SPHSTAB_EINVAL;
  if ((st = field_nd(sim, f, &x, &nc)) != SPHSTAB_OK)
    return st;
  d = sim->dim;
  dir = is_density(f) ? &one : e;
  if (!sphstab__finite(amplitude) || !sphstab__finite(phase) || !direction_ok(dir, nc, &e2))
    return SPHSTAB_EDOM;
  for (a = 0; a < d; a++)
    bound = fmax(bound, SPHSTAB__XI_MAX_BOXES * sim->box[a]);
  if (!is_position(f))
    bound = DBL_MAX;
  wave_reduce(sim, nwave, w);
  cp = cos(phase);
  sp = sin(phase);
  /* Every new value is checked before any is written: a refused wave
   * changes nothing. */
  for (pass = 0; pass < 2; pass++) {
    for (q = 0; q < sim->count; q++) {
      double c, s, pat;
      int neutral;
      if (sim->held[q])
        continue;
      wave_trig(sim, w, q, &c, &s, &neutral);
      pat = amplitude * (c * cp - s * sp); /* cos(k.X + phase) */
      for (a = 0; a < nc; a++) {
        double y = x[q * nc + a] + pat * dir[a];
        if (pass == 0 && (!(fabs(y) <= bound) || (is_density(f) && !(sim->rho_bar + y > 0.0))))
          return SPHSTAB_EDOM;
        if (pass == 1)
          x[q * nc + a] = y;
      }
    }
  }
  touched(sim, f);
  return SPHSTAB_OK;
}

int sphstab_sim_wave_amplitude(const sphstab_sim *sim, const long *nwave, const double *e,
                               sphstab_field f, double *c, double *s)
{
  unsigned long long w[3];
  double *x, e2, one = 1.0, scc = 0.0, sss = 0.0, scs = 0.0, sfc = 0.0, sfs = 0.0, det;
  const double *dir;
  size_t nc, q, a;
  int st, all_neutral = 1;
  if (sim == NULL || nwave == NULL || c == NULL || s == NULL || (e == NULL && !is_density(f)))
    return SPHSTAB_EINVAL;
  if ((st = field_nd(sim, f, &x, &nc)) != SPHSTAB_OK)
    return st;
  dir = is_density(f) ? &one : e;
  if (!direction_ok(dir, nc, &e2))
    return SPHSTAB_EDOM;
  wave_reduce(sim, nwave, w);
  for (q = 0; q < sim->count; q++) {
    double cc, ss, proj = 0.0;
    int neutral;
    wave_trig(sim, w, q, &cc, &ss, &neutral);
    all_neutral &= neutral;
    for (a = 0; a < nc; a++)
      proj += dir[a] * x[q * nc + a];
    scc += cc * cc;
    sss += ss * ss;
    scs += cc * ss;
    sfc += proj * cc;
    sfs += proj * ss;
  }
  /* The least-squares fit f = e (c cos + s sin) + rest: the normal
   * equations of the (cos, sin) pair, which are orthogonal with equal norms
   * N/2 except for waves whose double 2k lies in the box's reciprocal
   * lattice; for a self-conjugate wave sin vanishes and s = 0. */
  if (all_neutral) {
    *c = sfc / (e2 * scc);
    *s = 0.0;
  } else {
    det = scc * sss - scs * scs;
    if (!(det > 1e-12 * scc * sss))
      return SPHSTAB_EDOM; /* cos and sin patterns parallel on the sites */
    *c = (sss * sfc - scs * sfs) / (e2 * det);
    *s = (scc * sfs - scs * sfc) / (e2 * det);
  }
  if (is_density(f)) {
    int zero = 1;
    for (a = 0; a < sim->dim; a++)
      zero &= w[a] == 0;
    if (zero)
      *c += sim->rho_bar; /* the mean of rho = rho_bar + drho */
  }
  if (!sphstab__finite(*c) || !sphstab__finite(*s))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}

/* The eigenvector of the real eigenvalue of largest modulus of the n x n
 * row-major matrix a (LAPACK dgeev on a copy); SPHSTAB_EDOM if that
 * eigenvalue is complex or LAPACK fails. */
static int growing_eigenvector(const double *a, size_t n, double *vec)
{
  double m[MAX_ORDER * MAX_ORDER], re[MAX_ORDER], im[MAX_ORDER], vr[MAX_ORDER * MAX_ORDER];
  size_t i, best = 0;
  lapack_int info;
  memcpy(m, a, n * n * sizeof *m);
  info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', (lapack_int)n, m, (lapack_int)n, re, im, NULL,
                       1, vr, (lapack_int)n);
  if (info != 0)
    return SPHSTAB_EDOM;
  for (i = 1; i < n; i++)
    if (hypot(re[i], im[i]) > hypot(re[best], im[best]))
      best = i;
  if (im[best] != 0.0)
    return SPHSTAB_EDOM; /* a complex pair: no real growing eigenvector */
  for (i = 0; i < n; i++)
    vec[i] = vr[i * n + best];
  return SPHSTAB_OK;
}

int sphstab_sim_set_eigenmode_k(sphstab_sim *sim, const sphstab_scene *scene, const long *nwave,
                                double amplitude)
{
  sphstab_params sp;
  unsigned long long w[3];
  double theta[3], A[MAX_ORDER * MAX_ORDER], vec[MAX_ORDER], un = 0.0, *xv;
  size_t d, m = 0, a, q, M;
  int st, zero = 1;
  if (sim == NULL || scene == NULL || nwave == NULL)
    return SPHSTAB_EINVAL;
  if (!sim->periodic)
    return SPHSTAB_ENOTSUP;
  d = sim->dim;
  if (!sphstab__finite(amplitude))
    return SPHSTAB_EDOM;
  sphstab_scene_get_params(scene, &sp);
  if (!same_scheme(&sp, &sim->p))
    return SPHSTAB_EINVAL;
  wave_reduce(sim, nwave, w);
  for (a = 0; a < d; a++) {
    /* theta_a = k_a dx = 2 pi nwave_a dx / box_a, from the reduced integer
     * (the analysis is periodic over the reciprocal lattice of the box). */
    theta[a] = 2.0 * SPHSTAB__PI * (double)w[a] * sim->p.dx / sim->box[a];
    zero &= w[a] == 0;
  }
  if (zero)
    return SPHSTAB_EDOM; /* k = 0 is a translation, not a mode */
  if (sphstab_scene_order(scene) > MAX_ORDER)
    return SPHSTAB_EINVAL;
  st = sphstab_amplification_k(scene, theta, A, &m);
  if (st != SPHSTAB_OK)
    return st;
  if (!plain_scheme(&sim->p))
    return start_general(sim, w, A, m, amplitude);
  if (m < 2 * d || m > 7)
    return SPHSTAB_EINVAL;
  if ((st = growing_eigenvector(A, m, vec)) != SPHSTAB_OK)
    return st;
  /* Basis (dv[d], du[d] [, zeta]): scale so that |du| = |amplitude|.  For
   * continuity density the density is set by summation in set_state: the
   * eigenvectors with lambda != 1 have zeta = m t.u (the mismatch
   * zeta - m t.u is conserved, so it vanishes on them). */
  for (a = 0; a < d; a++)
    un += vec[d + a] * vec[d + a];
  un = sqrt(un);
  if (!(un > 0.0))
    return SPHSTAB_EDOM; /* a pure velocity or density mode */
  M = sim->count * d;
  xv = (double *)malloc(2 * M * sizeof *xv);
  if (xv == NULL)
    return SPHSTAB_ENOMEM;
  for (q = 0; q < sim->count; q++) {
    double c, s;
    int neutral;
    wave_trig(sim, w, q, &c, &s, &neutral);
    for (a = 0; a < d; a++) {
      xv[q * d + a] = fabs(amplitude) * vec[d + a] / un * c;
      xv[M + q * d + a] = fabs(amplitude) * vec[a] / un * c;
    }
  }
  st = sphstab_sim_set_state(sim, xv, xv + M);
  free(xv);
  return st;
}
