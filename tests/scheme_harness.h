/* scheme_harness.h: the one-step Jacobian of the integrator on a plane wave for every scheme (artificial stress, XSPH, EOS, integrators), any dim. */
#ifndef SPHSTAB_SCHEME_HARNESS_H
#define SPHSTAB_SCHEME_HARNESS_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nd_harness.h"
#include "sphstab.h"

/*
 * tests/nd_harness.h (THEORY-ND section 5) extended to the state of every
 * integrator, in the basis order of the spec (docs/api.md, "Schemes"):
 *   LEAPFROG  v, x [, w];   KDK  v, x [, w], a;   PEC  v, x [, w], vh, xh [, wh]
 * (v, x, a with dim components; w = -i drho, one).  Each column perturbs
 * one component of one field by eps cos(k.X) (velocities by eps c e_a,
 * positions by eps dx e_a, KDK's stored acceleration by eps c^2/dx e_a) or
 * a density by -eps rho sin(k.X) (w = eps rho), takes one step from the
 * uniform state (set_state: KDK's a^{-1} and PEC's half state are then
 * the uniform state's), projects every field of the new state back on the
 * wave (sphstab_sim_wave_amplitude; densities on -sin) and differences
 * centrally; the column is the Richardson combination 2 J(eps) - J(2 eps)
 * with eps = 5e-8, as in 1D.  What is left is round-off, about 1e-16 / eps
 * of the background terms.
 *
 * Where the wave is self-conjugate (sin(k.X) = 0 on every site) the density
 * fields cannot be excited or seen: their columns are not compared (mask),
 * their rows are 0 in the projection as they are in the analysis (t = 0).
 */

/* The scheme fields that a case sets, beyond ndh_case's. */
typedef struct {
  double as_epsilon, as_epsilon_c, as_dp;
  int as_frozen;
  double xsph_epsilon;
  sphstab_eos eos;
  double gamma, background_pressure; /* background_pressure in units of K */
  sphstab_integrator integrator;
} schh_scheme;

/* The sound speed c = sqrt(-sigma'(rho)) of the EOS, formed here from the
 * definitions (docs/api.md), not by the library. */
static inline double schh_sound(const sphstab_params *p, double rho)
{
  double c2;
  switch (p->eos) {
  case SPHSTAB_EOS_TAIT:
    c2 = p->bulk_modulus / p->rho0 * pow(rho / p->rho0, p->gamma - 1.0);
    break;
  case SPHSTAB_EOS_POLYTROPE:
    c2 = p->gamma * p->bulk_modulus / p->rho0 * pow(rho / p->rho0, p->gamma - 1.0);
    break;
  default:
    c2 = p->bulk_modulus * p->rho0 / (rho * rho);
  }
  return sqrt(c2);
}

/* ndh_setup's case (rho0 = rho (1 - strain) with rho the integrator's own
 * uniform density) with the scheme's fields; dt = 0.3 dx / c with the c of
 * the EOS at rho, and cs->c that c. */
static inline int schh_setup(ndh_case *cs, const sphstab_kernel *k, int dim, sphstab_lattice lat,
                             double h_over_dx, double strain, double alpha, sphstab_form f,
                             sphstab_density d, size_t mult, const schh_scheme *s)
{
  sphstab_params *p = &cs->p;
  int st = ndh_setup(cs, k, dim, lat, h_over_dx, strain, alpha, f, d, mult);
  if (st != SPHSTAB_OK)
    return st;
  p->as_epsilon = s->as_epsilon;
  p->as_epsilon_c = s->as_epsilon_c;
  p->as_n = 4.0;
  p->as_dp = s->as_dp * p->dx;
  p->as_frozen = s->as_frozen;
  p->xsph_epsilon = s->xsph_epsilon;
  p->eos = s->eos;
  p->gamma = s->gamma;
  p->background_pressure = s->background_pressure * p->bulk_modulus;
  p->integrator = s->integrator;
  cs->c = schh_sound(p, cs->rho);
  p->dt = 0.3 * p->dx / cs->c;
  return SPHSTAB_OK;
}

/* One column or row of the basis: a field and a component. */
typedef struct {
  sphstab_field f;
  size_t a;
} schh_slot;

/* The basis of the case's scheme into slots (room for 14); its order. */
static inline size_t schh_basis(const sphstab_params *p, schh_slot *b)
{
  size_t d = (size_t)p->dim, m = 0, a, half;
  int cont = p->density == SPHSTAB_DENSITY_CONTINUITY;
  static const sphstab_field y[2][3] = {
      {SPHSTAB_FIELD_VELOCITY, SPHSTAB_FIELD_POSITION, SPHSTAB_FIELD_DENSITY},
      {SPHSTAB_FIELD_HALF_VELOCITY, SPHSTAB_FIELD_HALF_POSITION, SPHSTAB_FIELD_HALF_DENSITY}};
  for (half = 0; half < (p->integrator == SPHSTAB_INTEGRATOR_PEC ? 2u : 1u); half++) {
    for (a = 0; a < d; a++, m++) {
      b[m].f = y[half][0];
      b[m].a = a;
    }
    for (a = 0; a < d; a++, m++) {
      b[m].f = y[half][1];
      b[m].a = a;
    }
    if (cont) {
      b[m].f = y[half][2];
      b[m].a = 0;
      m++;
    }
    if (half == 0 && p->integrator == SPHSTAB_INTEGRATOR_KDK)
      for (a = 0; a < d; a++, m++) {
        b[m].f = SPHSTAB_FIELD_ACCELERATION;
        b[m].a = a;
      }
  }
  return m;
}

static inline int schh_is_density(sphstab_field f)
{
  return f == SPHSTAB_FIELD_DENSITY || f == SPHSTAB_FIELD_HALF_DENSITY;
}

/* The scale of a slot's field: c, dx, rho or c^2/dx. */
static inline double schh_scale(const ndh_case *cs, sphstab_field f)
{
  switch (f) {
  case SPHSTAB_FIELD_VELOCITY:
  case SPHSTAB_FIELD_HALF_VELOCITY:
    return cs->c;
  case SPHSTAB_FIELD_POSITION:
  case SPHSTAB_FIELD_HALF_POSITION:
    return cs->p.dx;
  case SPHSTAB_FIELD_ACCELERATION:
    return cs->c * cs->c / cs->p.dx;
  default:
    return cs->rho;
  }
}

/* The response of one step to a perturbation a of slot col: out[0..m) in
 * the basis; *leak the largest residual of the non-density fields after
 * their projected wave, relative to the field's scale. */
static inline int schh_response(sphstab_sim *sim, const ndh_case *cs, const schh_slot *b, size_t m,
                                size_t col, double a, double *out, double *leak, double *work)
{
  size_t d = (size_t)cs->p.dim, N = sphstab_sim_size(sim), i, r, c2;
  double e[3] = {0, 0, 0}, c, s, *X = work, *f = work + N * d, L[3], kk[3];
  int st = sphstab_sim_set_state(sim, NULL, NULL);
  if (st != SPHSTAB_OK)
    return st;
  if (schh_is_density(b[col].f)) {
    st = sphstab_sim_add_wave(sim, cs->nw, NULL, a * cs->rho, M_PI / 2, b[col].f);
  } else {
    e[b[col].a] = 1.0;
    st = sphstab_sim_add_wave(sim, cs->nw, e, a * schh_scale(cs, b[col].f), 0.0, b[col].f);
  }
  if (st != SPHSTAB_OK)
    return st;
  if ((st = sphstab_sim_step(sim, 1)) != SPHSTAB_OK)
    return st;
  for (r = 0; r < m; r++) {
    double eb[3] = {0, 0, 0};
    eb[b[r].a] = 1.0;
    st = sphstab_sim_wave_amplitude(sim, cs->nw, schh_is_density(b[r].f) ? NULL : eb, b[r].f, &c,
                                    &s);
    if (st != SPHSTAB_OK)
      return st;
    out[r] = schh_is_density(b[r].f) ? -s : c;
  }
  /* The leak: each component of each non-density field minus its
   * projected cos(k.X) part. */
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (r = 0; r < d; r++)
    kk[r] = 2.0 * M_PI * (double)cs->nw[r] / L[r];
  *leak = 0.0;
  for (r = 0; r < m; r++) {
    double sc = schh_scale(cs, b[r].f);
    if (schh_is_density(b[r].f))
      continue;
    sphstab_sim_get_field(sim, b[r].f, f);
    for (i = 0; i < N; i++) {
      double ph = 0.0;
      for (c2 = 0; c2 < d; c2++)
        ph += kk[c2] * X[i * d + c2];
      *leak = fmax(*leak, fabs(f[i * d + b[r].a] - out[r] * cos(ph)) / sc);
    }
  }
  return SPHSTAB_OK;
}

/* The Jacobian (m x m, row-major) at eps; mask[col] = 0 for a density
 * column of a self-conjugate wave (not measured: left 0). */
static inline int schh_jacobian_eps(sphstab_sim *sim, const ndh_case *cs, const schh_slot *b,
                                    size_t m, const int *mask, double eps, double *J, double *leak,
                                    double *work)
{
  size_t col, i;
  double up[14], um[14], lp, lm;
  int st;
  *leak = 0.0;
  for (col = 0; col < m; col++) {
    double scale = schh_scale(cs, b[col].f);
    if (!mask[col]) {
      for (i = 0; i < m; i++)
        J[i * m + col] = 0.0;
      continue;
    }
    if ((st = schh_response(sim, cs, b, m, col, eps, up, &lp, work)) != SPHSTAB_OK ||
        (st = schh_response(sim, cs, b, m, col, -eps, um, &lm, work)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < m; i++)
      J[i * m + col] = (up[i] - um[i]) / (2.0 * eps * scale);
    *leak = fmax(*leak, fmax(lp, lm) / eps);
  }
  return SPHSTAB_OK;
}

#ifndef SCHH_EPS
#define SCHH_EPS 1e-6
#endif

/* The Richardson Jacobian 2 J(eps) - J(2 eps), eps = SCHH_EPS, of the
 * case's scheme; *m its order, mask as above. */
static inline int schh_jacobian(sphstab_sim *sim, const ndh_case *cs, double *J, size_t *m,
                                int *mask, double *leak)
{
  size_t N = sphstab_sim_size(sim), d = (size_t)cs->p.dim, i;
  schh_slot b[14];
  double J2[196], l2, *work = (double *)malloc(2 * N * d * sizeof *work);
  int st, sc;
  if (work == NULL)
    return SPHSTAB_ENOMEM;
  *m = schh_basis(&cs->p, b);
  sc = ndh_self_conjugate(sim, cs);
  for (i = 0; i < *m; i++)
    mask[i] = !(sc && schh_is_density(b[i].f));
  st = schh_jacobian_eps(sim, cs, b, *m, mask, SCHH_EPS, J, leak, work);
  if (st == SPHSTAB_OK)
    st = schh_jacobian_eps(sim, cs, b, *m, mask, 2.0 * SCHH_EPS, J2, &l2, work);
  for (i = 0; st == SPHSTAB_OK && i < *m * *m; i++)
    J[i] = 2.0 * J[i] - J2[i];
  free(work);
  return st;
}

/* max |J - A| over the measured columns / ||A||_inf. */
static inline double schh_error(const double *J, const double *A, size_t m, const int *mask)
{
  size_t i, j;
  double err = 0.0, norm = 0.0;
  for (i = 0; i < m; i++) {
    double row = 0.0;
    for (j = 0; j < m; j++) {
      row += fabs(A[i * m + j]);
      if (mask[j])
        err = fmax(err, fabs(J[i * m + j] - A[i * m + j]));
    }
    norm = fmax(norm, row);
  }
  return err / norm;
}

/* The remedy's own term: max |(J1 - J0) - (A1 - A0)| / max |A1 - A0| over
 * the measured columns (*size: max |A1 - A0| / ||A1||_inf; when
 * max |A1 - A0| is at most inert ||A1||_inf, a difference of round-off
 * that is no remedy term, the error is max |(J1 - J0) - (A1 - A0)| /
 * ||A1||_inf). */
static inline double schh_diff_error(const double *J1, const double *J0, const double *A1,
                                     const double *A0, size_t m, const int *mask, double inert,
                                     double *size)
{
  size_t i, j;
  double err = 0.0, dA = 0.0, norm = 0.0;
  for (i = 0; i < m; i++) {
    double row = 0.0;
    for (j = 0; j < m; j++) {
      row += fabs(A1[i * m + j]);
      if (!mask[j])
        continue;
      dA = fmax(dA, fabs(A1[i * m + j] - A0[i * m + j]));
      err = fmax(err, fabs((J1[i * m + j] - J0[i * m + j]) - (A1[i * m + j] - A0[i * m + j])));
    }
    norm = fmax(norm, row);
  }
  *size = dA / norm;
  return dA > inert * norm ? err / dA : err / norm;
}

#endif
