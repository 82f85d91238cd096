/* sim_measure.c: perturbing and observing a simulation: lattice modes, kicks, eigenmodes, recording. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim.h"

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

/* The state array of a field: positions, velocities, or the density
 * perturbation drho = rho - rho_bar of continuity (the only estimator where
 * the density is state; ENOTSUP otherwise). */
static int field_of(const sphstab_sim *sim, sphstab_field field, double **f)
{
  switch (field) {
  case SPHSTAB_FIELD_POSITION:
    *f = sim->xi;
    return SPHSTAB_OK;
  case SPHSTAB_FIELD_VELOCITY:
    *f = sim->v;
    return SPHSTAB_OK;
  case SPHSTAB_FIELD_DENSITY:
    if (sim->p.density != SPHSTAB_DENSITY_CONTINUITY)
      return SPHSTAB_ENOTSUP;
    *f = sim->drho;
    return SPHSTAB_OK;
  default:
    return SPHSTAB_EINVAL;
  }
}

int sphstab_sim_add_mode(sphstab_sim *sim, size_t k, double amplitude, double phase,
                         sphstab_field field)
{
  size_t i;
  double *f, bound;
  int st, pass;
  if (sim == NULL)
    return SPHSTAB_EINVAL;
  if (!sphstab__finite(amplitude) || !sphstab__finite(phase) || k > sim->n / 2)
    return SPHSTAB_EDOM;
  if ((st = field_of(sim, field, &f)) != SPHSTAB_OK)
    return st;
  /* The state must stay representable: check every new value first, so
   * that a refused perturbation changes nothing. */
  bound = field == SPHSTAB_FIELD_POSITION ? SPHSTAB__XI_MAX_BOXES * sim->L : DBL_MAX;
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
  if (field == SPHSTAB_FIELD_DENSITY) {
    for (i = 0; i < sim->n; i++)
      if (!(sim->rho_bar + sim->drho[i] > 0.0))
        return SPHSTAB_EDOM; /* (the state is then the caller's to reset) */
  }
  return SPHSTAB_OK;
}

int sphstab_sim_kick(sphstab_sim *sim, size_t i, double dv)
{
  if (sim == NULL)
    return SPHSTAB_EINVAL;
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
         a->form == b->form && a->density == b->density && a->lattice == b->lattice;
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
  if (!sim->periodic)
    return SPHSTAB_ENOTSUP;
  if (k > sim->n / 2 || k == 0 || !sphstab__finite(amplitude))
    return SPHSTAB_EDOM;
  sphstab_scene_get_params(scene, &sp);
  if (!same_scheme(&sp, &sim->p))
    return SPHSTAB_EINVAL;
  theta = k == sim->n - k ? SPHSTAB__PI : 2.0 * SPHSTAB__PI * (double)k / (double)sim->n;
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
  if (field == SPHSTAB_FIELD_DENSITY && k == 0)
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
