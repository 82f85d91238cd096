/* jacobian.h: the integrator's one-step Jacobian on a plane wave, for every scheme and dimension, over a table of the state's fields. */
#ifndef SPHSTAB_JACOBIAN_H
#define SPHSTAB_JACOBIAN_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "sphstab.h"

/*
 * THEORY-ND section 5, as docs/theory.md states it, for the state of every
 * integrator.  The state is a list of fields (jac_fields, in the basis
 * order of sphstab_amplification(_k), docs/api.md "Schemes"):
 *   LEAPFROG  v, x [, w] [, S];   KDK  v, x [, w] [, S], a;
 *   PEC  v, x [, w] [, S], vh, xh [, wh] [, Sh];   EPEC  v, x [, w] [, S]
 * (v, x, a with dim components; w = -i drho, one; S = -i dS of a solid,
 * n_S = 1, 3, 6 in the order of SPHSTAB_FIELD_STRESS).  Each column perturbs
 * one component of one field by eps cos(k.X) in the field's scale
 * (velocities eps c e_a, positions eps dx e_a, KDK's stored acceleration
 * eps c^2/dx e_a) or a density by -eps rho sin(k.X) (w = eps rho), a
 * stress component by -eps rho c^2 sin(k.X), takes
 * one step from the uniform state (set_state: KDK's a^{-1} and PEC's half
 * state are then the uniform state's), projects every field of the new
 * state back on the wave (sphstab_sim_wave_amplitude; densities on -sin)
 * and differences centrally.  The column is the Richardson combination
 * 2 J(eps) - J(2 eps): where a neighbour sits on a kink of f''' or on the
 * support edge the central difference has an O(eps) error that it
 * removes; what is left is round-off, about 1e-16 / eps of the background
 * terms.  The caller chooses eps (5e-8 for the plain scheme, 1e-6 for the
 * stiffer EOS of the schemes: tests/test_scheme_jacobian.c says why).
 *
 * Where the wave is self-conjugate (sin(k.X) = 0 on every site) the density
 * fields cannot be excited or seen: their columns are not measured (mask 0,
 * left 0) and their rows are 0 in the projection, as they are in the
 * analysis (t = 0).  The leak is the largest part of the response of a
 * non-density field that is not the projected wave (any sin part, any
 * other wave), relative to the field's scale and the perturbation.
 *
 * A new field of the state (a deviatoric stress of 1, 3 or 6 components)
 * is one row of jac_fields: its field, components per dimension, scale,
 * phase and the schemes that carry it.
 */

/* The largest order the harness measures: the header's (3D PEC with
 * continuity density of a solid, 2 (3 + 3 + 1 + 6) = 26). */
#define JAC_MAX_ORDER SPHSTAB_MAX_ORDER

/* When a field is part of the state: every condition set must hold. */
enum { JAC_ALWAYS = 0, JAC_CONTINUITY = 1, JAC_KDK = 2, JAC_PEC = 4, JAC_SOLID = 8 };

typedef struct {
  sphstab_field f;
  unsigned char ncomp[4]; /* components in 1, 2, 3 dimensions (index 0 unused) */
  /* The scale of a perturbation: c^cpow dx^dxpow rho^rhopow. */
  int cpow, dxpow, rhopow;
  int sin;       /* excited and projected as -sin(k.X) (the densities), else cos */
  unsigned when; /* JAC_* conditions */
} jac_field;

static const jac_field jac_fields[] = {
    {.f = SPHSTAB_FIELD_VELOCITY, .ncomp = {0, 1, 2, 3}, .cpow = 1, .when = JAC_ALWAYS},
    {.f = SPHSTAB_FIELD_POSITION, .ncomp = {0, 1, 2, 3}, .dxpow = 1, .when = JAC_ALWAYS},
    {.f = SPHSTAB_FIELD_DENSITY,
     .ncomp = {0, 1, 1, 1},
     .rhopow = 1,
     .sin = 1,
     .when = JAC_CONTINUITY},
    {.f = SPHSTAB_FIELD_STRESS,
     .ncomp = {0, 1, 3, 6},
     .cpow = 2,
     .rhopow = 1,
     .sin = 1,
     .when = JAC_SOLID},
    {.f = SPHSTAB_FIELD_ACCELERATION,
     .ncomp = {0, 1, 2, 3},
     .cpow = 2,
     .dxpow = -1,
     .when = JAC_KDK},
    {.f = SPHSTAB_FIELD_HALF_VELOCITY, .ncomp = {0, 1, 2, 3}, .cpow = 1, .when = JAC_PEC},
    {.f = SPHSTAB_FIELD_HALF_POSITION, .ncomp = {0, 1, 2, 3}, .dxpow = 1, .when = JAC_PEC},
    {.f = SPHSTAB_FIELD_HALF_DENSITY,
     .ncomp = {0, 1, 1, 1},
     .rhopow = 1,
     .sin = 1,
     .when = JAC_PEC | JAC_CONTINUITY},
    {.f = SPHSTAB_FIELD_HALF_STRESS,
     .ncomp = {0, 1, 3, 6},
     .cpow = 2,
     .rhopow = 1,
     .sin = 1,
     .when = JAC_PEC | JAC_SOLID},
};
#define JAC_NFIELDS (sizeof jac_fields / sizeof jac_fields[0])

/* One column or row of the basis: a field (its row of jac_fields), a
 * component and the scale of its perturbation. */
typedef struct {
  const jac_field *fd;
  size_t a;
  double scale;
} jac_slot;

/* The conditions p satisfies. */
static inline unsigned jac_conditions(const sphstab_params *p)
{
  int i, solid = p->shear_modulus != 0.0;
  for (i = 0; i < 9; i++)
    solid |= p->deviatoric_prestress[i] != 0.0;
  return (p->density == SPHSTAB_DENSITY_CONTINUITY ? JAC_CONTINUITY : 0u) |
         (solid ? JAC_SOLID : 0u) |
         (p->integrator == SPHSTAB_INTEGRATOR_KDK ? JAC_KDK : 0u) |
         (p->integrator == SPHSTAB_INTEGRATOR_PEC ? JAC_PEC : 0u);
}

/* c^cp dx^dp rho^rp, by products and quotients in that order (so that
 * c^2/dx is (c c)/dx). */
static inline double jac_scale(const tc_case *cs, const jac_field *fd)
{
  double s = 1.0;
  int i;
  for (i = 0; i < fd->cpow; i++)
    s *= cs->c;
  for (i = 0; i < fd->rhopow; i++)
    s *= cs->rho;
  for (i = 0; i < fd->dxpow; i++)
    s *= cs->p.dx;
  for (i = 0; i > fd->dxpow; i--)
    s /= cs->p.dx;
  return s;
}

/* The basis of the case's scheme into b (room for JAC_MAX_ORDER);
 * returns its order. */
static inline size_t jac_basis(const tc_case *cs, jac_slot *b)
{
  unsigned have = jac_conditions(&cs->p);
  size_t i, a, m = 0, d = (size_t)cs->p.dim;
  for (i = 0; i < JAC_NFIELDS; i++) {
    const jac_field *fd = &jac_fields[i];
    if ((fd->when & have) != fd->when)
      continue;
    for (a = 0; a < fd->ncomp[d] && m < JAC_MAX_ORDER; a++, m++) {
      b[m].fd = fd;
      b[m].a = a;
      b[m].scale = jac_scale(cs, fd);
    }
  }
  return m;
}

/* 1 if sin(k.X) vanishes on every site (checked through the projection of
 * a pure sin wave, which is then zero). */
static inline int jac_self_conjugate(sphstab_sim *sim, const tc_case *cs)
{
  double e[3] = {1, 0, 0}, c, s, w[3] = {1, 0, 0};
  sphstab_sim_set_state(sim, NULL, NULL);
  sphstab_sim_add_wave(sim, cs->nw, e, 1.0, -M_PI / 2, SPHSTAB_FIELD_POSITION);
  sphstab_sim_wave_amplitude(sim, cs->nw, w, SPHSTAB_FIELD_POSITION, &c, &s);
  sphstab_sim_set_state(sim, NULL, NULL);
  return s == 0.0;
}

/* Scratch of a case's sim: the sites, cos(k.X) per site and one field. */
typedef struct {
  double *X, *cosph, *f;
} jac_work;

static inline int jac_work_alloc(jac_work *w, const sphstab_sim *sim, const tc_case *cs)
{
  size_t N = sphstab_sim_size(sim), d = (size_t)cs->p.dim, i, a, maxc = 1;
  double L[3], kk[3];
  for (i = 0; i < JAC_NFIELDS; i++)
    if (jac_fields[i].ncomp[d] > maxc)
      maxc = jac_fields[i].ncomp[d];
  w->X = (double *)malloc(N * d * sizeof *w->X);
  w->cosph = (double *)malloc(N * sizeof *w->cosph);
  w->f = (double *)malloc(N * maxc * sizeof *w->f);
  if (w->X == NULL || w->cosph == NULL || w->f == NULL)
    return SPHSTAB_ENOMEM;
  sphstab_sim_sites(sim, w->X);
  sphstab_sim_box(sim, L);
  for (a = 0; a < d; a++)
    kk[a] = 2.0 * M_PI * (double)cs->nw[a] / L[a];
  for (i = 0; i < N; i++) {
    double ph = 0.0;
    for (a = 0; a < d; a++)
      ph += kk[a] * w->X[i * d + a];
    w->cosph[i] = cos(ph);
  }
  return SPHSTAB_OK;
}

static inline void jac_work_free(jac_work *w)
{
  free(w->X);
  free(w->cosph);
  free(w->f);
}

/* The response of one step to a perturbation a of slot col: out[0..m) in
 * the basis; *leak the largest residual of the non-density fields after
 * their projected wave, relative to the field's scale. */
static inline int jac_response(sphstab_sim *sim, const tc_case *cs, const jac_slot *b, size_t m,
                               size_t col, double a, double *out, double *leak, jac_work *w)
{
  size_t N = sphstab_sim_size(sim), i, r, r1;
  double e[JAC_MAX_ORDER] = {0}, c, s;
  const jac_field *fc = b[col].fd;
  int st = sphstab_sim_set_state(sim, NULL, NULL);
  if (st != SPHSTAB_OK)
    return st;
  e[b[col].a] = 1.0;
  st = sphstab_sim_add_wave(sim, cs->nw, e, a * b[col].scale,
                            fc->sin ? M_PI / 2 : 0.0, fc->f);
  if (st != SPHSTAB_OK)
    return st;
  if ((st = sphstab_sim_step(sim, 1)) != SPHSTAB_OK)
    return st;
  for (r = 0; r < m; r++) {
    double eb[JAC_MAX_ORDER] = {0};
    eb[b[r].a] = 1.0;
    st = sphstab_sim_wave_amplitude(sim, cs->nw, eb, b[r].fd->f, &c, &s);
    if (st != SPHSTAB_OK)
      return st;
    out[r] = b[r].fd->sin ? -s : c;
  }
  /* The leak: each component of each non-density field minus its projected
   * cos(k.X) part; the slots of a field are consecutive. */
  *leak = 0.0;
  for (r = 0; r < m; r = r1) {
    size_t nc = b[r].fd->ncomp[cs->p.dim];
    for (r1 = r; r1 < m && b[r1].fd == b[r].fd; r1++)
      ;
    if (b[r].fd->sin)
      continue;
    sphstab_sim_get_field(sim, b[r].fd->f, w->f);
    for (i = 0; i < N; i++) {
      size_t q;
      for (q = r; q < r1; q++)
        *leak = fmax(*leak, fabs(w->f[i * nc + b[q].a] - out[q] * w->cosph[i]) / b[q].scale);
    }
  }
  return SPHSTAB_OK;
}

/* The Jacobian (m x m, row-major) at eps; mask[col] = 0 for a density
 * column of a self-conjugate wave (not measured: left 0). */
static inline int jac_jacobian_eps(sphstab_sim *sim, const tc_case *cs, const jac_slot *b, size_t m,
                                   const int *mask, double eps, double *J, double *leak,
                                   jac_work *w)
{
  size_t col, i;
  double up[JAC_MAX_ORDER], um[JAC_MAX_ORDER], lp, lm;
  int st;
  *leak = 0.0;
  for (col = 0; col < m; col++) {
    if (!mask[col]) {
      for (i = 0; i < m; i++)
        J[i * m + col] = 0.0;
      continue;
    }
    if ((st = jac_response(sim, cs, b, m, col, eps, up, &lp, w)) != SPHSTAB_OK ||
        (st = jac_response(sim, cs, b, m, col, -eps, um, &lm, w)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < m; i++)
      J[i * m + col] = (up[i] - um[i]) / (2.0 * eps * b[col].scale);
    *leak = fmax(*leak, fmax(lp, lm) / eps);
  }
  return SPHSTAB_OK;
}

/* The Richardson Jacobian 2 J(eps) - J(2 eps) of the case's scheme on its
 * wave (J: room for JAC_MAX_ORDER^2); *m its order, mask as above,
 * *leak the leak at eps. */
static inline int jac_jacobian(sphstab_sim *sim, const tc_case *cs, double eps, double *J,
                               size_t *m, int *mask, double *leak)
{
  jac_slot b[JAC_MAX_ORDER];
  double J2[JAC_MAX_ORDER * JAC_MAX_ORDER], l2;
  jac_work w;
  size_t i;
  int st, sc;
  *m = jac_basis(cs, b);
  sc = jac_self_conjugate(sim, cs);
  for (i = 0; i < *m; i++)
    mask[i] = !(sc && b[i].fd->sin);
  st = jac_work_alloc(&w, sim, cs);
  if (st == SPHSTAB_OK)
    st = jac_jacobian_eps(sim, cs, b, *m, mask, eps, J, leak, &w);
  if (st == SPHSTAB_OK)
    st = jac_jacobian_eps(sim, cs, b, *m, mask, 2.0 * eps, J2, &l2, &w);
  for (i = 0; st == SPHSTAB_OK && i < *m * *m; i++)
    J[i] = 2.0 * J[i] - J2[i];
  jac_work_free(&w);
  return st;
}

/* max |J - A| over the measured columns (mask NULL: all) / ||A||_inf. */
static inline double jac_error(const double *J, const double *A, size_t m, const int *mask)
{
  size_t i, j;
  double err = 0.0, norm = 0.0;
  for (i = 0; i < m; i++) {
    double row = 0.0;
    for (j = 0; j < m; j++) {
      row += fabs(A[i * m + j]);
      if (mask == NULL || mask[j])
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
static inline double jac_diff_error(const double *J1, const double *J0, const double *A1,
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
