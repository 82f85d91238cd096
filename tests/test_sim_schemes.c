/* test_sim_schemes.c: the integrator's artificial stress, XSPH, equations of state and time integrators against a brute-force oracle of their definitions; their API. */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sphstab.h"

/*
 * What needs no analysis.  The oracle below is the spec's
 * nonlinear scheme written out plainly: every pair by minimum image over
 * all particles (O(N^2)), the kernel through the public
 * sphstab_kernel_eval, sigma and c from the EOS formulas, F_IJ of the four
 * forms plus (R_I + R_J) f_IJ^n, Q_IJ, XSPH and the continuity rate; then
 * one step of each integrator composed from those pieces.  The integrator
 * must agree with it to round-off: each component within
 * TOL_EPS DBL_EPSILON times the sum of the magnitudes of the terms that
 * form it (the two sum the same terms in other orders, with kernel values
 * that differ by a few ulps), which a wrong or missing term of any size
 * that matters (the smallest here, the artificial stress of a far pair,
 * is > 1e-6 of that sum) exceeds by orders of magnitude.
 */

#define TOL_EPS 1000.0

/* SPHSTAB_TEST_QUICK in the environment (make valgrind): in the oracle
 * test, one integrator and remedy per (form, density, EOS) cell in every
 * dimension, as 3D always does: the same code paths, fewer repetitions. */
static int quick;
#define SPHSTAB_NAN_TEST (0.0 / 0.0)

typedef struct {
  sphstab_params p;
  size_t n; /* cells per side */
} scase;

/* The scene of a case: dx 0.731, mass 1.37 (per dx^dim), K 2.385, rho0 from
 * the strain of the lattice sum (negative: tension). */
static void make_case(scase *c, int dim, sphstab_lattice lat, const char *kernel, double hdx,
                      double strain, sphstab_form form, sphstab_density dens, size_t n)
{
  sphstab_params *p = &c->p;
  sphstab_params_init(p);
  p->kernel = sphstab_kernel_find(kernel);
  p->dim = dim;
  p->lattice = lat;
  p->dx = 0.731;
  p->h = hdx * p->dx;
  p->mass = 1.37 * pow(p->dx, (double)dim - 1.0);
  p->bulk_modulus = 2.385;
  p->form = form;
  p->density = dens;
  p->rho0 = (p->mass / pow(p->dx, (double)dim)) * (1.0 - strain);
  p->dt = 0.2 * p->dx / sqrt(p->bulk_modulus / p->rho0);
  c->n = n;
}

/* ------------------------------------------------------------------------ */
/* The oracle                                                               */

typedef struct {
  const sphstab_params *p;
  size_t N, d;
  const double *X; /* sites */
  double L[3], rho_bar, c_bar, wdp;
} oracle;

static double o_stress(const sphstab_params *p, double rho)
{
  if (p->eos == SPHSTAB_EOS_TAIT)
    return -(p->bulk_modulus / p->gamma * (pow(rho / p->rho0, p->gamma) - 1.0) +
             p->background_pressure);
  if (p->eos == SPHSTAB_EOS_POLYTROPE)
    return -p->bulk_modulus * pow(rho / p->rho0, p->gamma);
  return -p->bulk_modulus * (1.0 - p->rho0 / rho);
}

static double o_sound(const sphstab_params *p, double rho)
{
  if (p->eos == SPHSTAB_EOS_TAIT)
    return sqrt(p->bulk_modulus / p->rho0 * pow(rho / p->rho0, p->gamma - 1.0));
  if (p->eos == SPHSTAB_EOS_POLYTROPE)
    return sqrt(p->gamma * p->bulk_modulus / p->rho0 * pow(rho / p->rho0, p->gamma - 1.0));
  return sqrt(p->bulk_modulus * p->rho0) / rho;
}

/* The pair vector x_I - x_J (minimum image) and its length. */
static double o_pair(const oracle *o, const double *x, size_t I, size_t J, double r[3])
{
  size_t a;
  double r2 = 0.0;
  for (a = 0; a < o->d; a++) {
    r[a] = (o->X[I * o->d + a] + x[I * o->d + a]) - (o->X[J * o->d + a] + x[J * o->d + a]);
    r[a] -= o->L[a] * nearbyint(r[a] / o->L[a]);
    r2 += r[a] * r[a];
  }
  return sqrt(r2);
}

static double o_w(const oracle *o, double r, double *dw)
{
  double w = 0.0, g = 0.0;
  sphstab_kernel_eval(o->p->kernel, (int)o->d, r, o->p->h, &w, &g, NULL);
  if (dw)
    *dw = g;
  return w;
}

/* The estimator's densities at x (continuity: the given state rho). */
static void o_density(const oracle *o, const double *x, const double *state, double *rho)
{
  size_t I, J;
  const sphstab_params *p = o->p;
  if (p->density == SPHSTAB_DENSITY_CONTINUITY) {
    memcpy(rho, state, o->N * sizeof *rho);
    return;
  }
  if (p->density == SPHSTAB_DENSITY_NEIGHBOUR) { /* 1D, order kept: rank = index */
    for (I = 0; I < o->N; I++) {
      double r[3], up = o_pair(o, x, (I + 1) % o->N, I, r), dn = o_pair(o, x, I, (I + o->N - 1) % o->N, r);
      rho[I] = 2.0 * p->mass / (up + dn);
    }
    return;
  }
  for (I = 0; I < o->N; I++) {
    double s = o_w(o, 0.0, NULL), r[3];
    for (J = 0; J < o->N; J++)
      if (J != I)
        s += o_w(o, o_pair(o, x, I, J, r), NULL);
    rho[I] = p->mass * s;
  }
}

/* a(x, v, rho) into acc and the magnitude of its terms into mag. */
static void o_accel(const oracle *o, const double *x, const double *v, const double *rho,
                    double *acc, double *mag)
{
  const sphstab_params *p = o->p;
  size_t I, J, a, d = o->d;
  for (I = 0; I < o->N * d; I++)
    acc[I] = mag[I] = 0.0;
  for (I = 0; I < o->N; I++)
    for (J = 0; J < o->N; J++) {
      double r[3], rr, W, W1, sI, sJ, ri = rho[I], rj = rho[J], F, Q = 0.0, vx = 0.0, RI, RJ;
      if (J == I)
        continue;
      rr = o_pair(o, x, I, J, r);
      W = o_w(o, rr, &W1);
      if (W == 0.0 && W1 == 0.0)
        continue;
      sI = o_stress(p, ri);
      sJ = o_stress(p, rj);
      if (p->alpha > 0.0) {
        double rc = p->form == SPHSTAB_FORM_PAPER ? o->rho_bar * o->c_bar
                                                  : 0.5 * (ri + rj) * 0.5 * (o_sound(p, ri) + o_sound(p, rj));
        for (a = 0; a < d; a++)
          vx += (v[I * d + a] - v[J * d + a]) * r[a];
        Q = p->alpha * p->h * rc * vx / (rr * rr + p->epsilon * p->h * p->h);
      }
      switch (p->form) {
      case SPHSTAB_FORM_PAPER:
        F = (sJ + Q) / (o->rho_bar * o->rho_bar);
        break;
      case SPHSTAB_FORM_ASYMMETRIC:
        F = (sJ + Q) / (ri * rj);
        break;
      case SPHSTAB_FORM_SYMMETRIC:
        F = sI / (ri * ri) + sJ / (rj * rj) + Q / (ri * rj);
        break;
      default:
        F = (sJ - sI + Q) / (ri * rj);
      }
      if (p->as_epsilon > 0.0 || p->as_epsilon_c > 0.0) {
        double sb = o_stress(p, o->rho_bar);
        if (p->as_frozen) {
          RI = RJ = (sb > 0 ? -p->as_epsilon : sb < 0 ? p->as_epsilon_c : 0.0) * sb / (o->rho_bar * o->rho_bar);
        } else {
          RI = (sI > 0 ? -p->as_epsilon : sI < 0 ? p->as_epsilon_c : 0.0) * sI / (ri * ri);
          RJ = (sJ > 0 ? -p->as_epsilon : sJ < 0 ? p->as_epsilon_c : 0.0) * sJ / (rj * rj);
        }
        F += (RI + RJ) * pow(W / o->wdp, p->as_n);
      }
      for (a = 0; a < d; a++) {
        double gr = rr > 0 ? W1 * r[a] / rr : 0.0; /* grad_I W */
        acc[I * d + a] += p->mass * F * gr;
        mag[I * d + a] += p->mass * fabs(gr) * (fabs(sI / (ri * ri)) + fabs(sJ / (rj * rj)) + fabs(F));
      }
    }
}

/* The drift rate v + XSPH(v) at x, rho. */
static void o_drift(const oracle *o, const double *x, const double *v, const double *rho, double *xd)
{
  size_t I, J, a, d = o->d;
  for (I = 0; I < o->N * d; I++)
    xd[I] = v[I];
  for (I = 0; I < o->N; I++)
    for (J = 0; J < o->N; J++) {
      double r[3], W;
      if (J == I)
        continue;
      W = o_w(o, o_pair(o, x, I, J, r), NULL);
      for (a = 0; a < d; a++)
        xd[I * d + a] += o->p->xsph_epsilon * o->p->mass / (0.5 * (rho[I] + rho[J])) *
                         (v[J * d + a] - v[I * d + a]) * W;
    }
}

/* The continuity rate at x with v. */
static void o_drho(const oracle *o, const double *x, const double *v, double *rd)
{
  size_t I, J, a, d = o->d;
  for (I = 0; I < o->N; I++) {
    rd[I] = 0.0;
    for (J = 0; J < o->N; J++) {
      double r[3], rr, W1;
      if (J == I)
        continue;
      rr = o_pair(o, x, I, J, r);
      o_w(o, rr, &W1);
      for (a = 0; a < d; a++)
        rd[I] += o->p->mass * (v[I * d + a] - v[J * d + a]) * (rr > 0 ? W1 * r[a] / rr : 0.0);
    }
  }
}

static void o_init(oracle *o, const sphstab_params *p, sphstab_sim *sim, double *X)
{
  size_t J;
  double zero[3] = {0, 0, 0}, r[3];
  o->p = p;
  o->N = sphstab_sim_size(sim);
  o->d = (size_t)p->dim;
  o->X = X;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, o->L);
  if (p->density == SPHSTAB_DENSITY_NEIGHBOUR) {
    o->rho_bar = p->mass / p->dx;
  } else { /* the lattice sum, from site 0 (every site is equivalent) */
    double *x0 = (double *)calloc(o->N * o->d, sizeof *x0), s = o_w(o, 0.0, NULL);
    for (J = 1; J < o->N; J++)
      s += o_w(o, o_pair(o, x0, 0, J, r), NULL);
    o->rho_bar = p->mass * s;
    free(x0);
  }
  (void)zero;
  o->c_bar = o_sound(p, o->rho_bar);
  o->wdp = 0.0;
  sphstab_kernel_eval(p->kernel, p->dim, p->as_dp > 0 ? p->as_dp : p->dx, p->h, &o->wdp, NULL, NULL);
}

/* A smooth but irregular state: displacements up to 3% dx, velocities up
 * to 3% c (the pair terms then vary by several per cent, so that a
 * nonlinear term entered wrongly would show). */
static void noisy_state(const scase *c, size_t N, double *x, double *v)
{
  size_t i, d = (size_t)c->p.dim;
  double cs = sqrt(c->p.bulk_modulus / c->p.rho0);
  for (i = 0; i < N * d; i++) {
    x[i] = 0.03 * c->p.dx * sin(1.7 * (double)i + 0.3) * cos(0.37 * (double)i);
    v[i] = 0.03 * cs * cos(2.3 * (double)i + 0.1);
  }
}

/* max over i of |got - want| / (TOL_EPS eps scale_i): <= 1 passes. */
static double worst(const double *got, const double *want, const double *scale, size_t n)
{
  size_t i;
  double w = 0.0;
  for (i = 0; i < n; i++)
    w = fmax(w, fabs(got[i] - want[i]) / (TOL_EPS * DBL_EPSILON * scale[i]));
  return w;
}

/* One case of the step check: the state after one (and, for PEC, two)
 * steps against the oracle's composition of the integrator.  Returns the
 * worst ratio to the tolerance. */
static double step_case(const scase *c)
{
  const sphstab_params *p = &c->p;
  sphstab_sim *sim = sphstab_sim_alloc(p, c->n, SPHSTAB_PERIODIC, NULL);
  size_t N, d = (size_t)p->dim, M, i, nsteps, s;
  int cont = p->density == SPHSTAB_DENSITY_CONTINUITY;
  double *w, *X, *x, *v, *rho, *a, *mag, *xd, *rd, *vt, *x1, *v1, *r1, *got, *sc, dt = p->dt, res = 0.0;
  double *xh, *vh, *rh, *fa, *fx, *fr, *ap, *sx, *rhoh;
  oracle o;
  check_true(sim != NULL, "alloc");
  if (sim == NULL)
    return HUGE_VAL;
  N = sphstab_sim_size(sim);
  M = N * d;
  w = (double *)calloc(17 * M + 6 * N, sizeof *w);
  X = w;
  x = X + M; v = x + M; a = v + M; mag = a + M; xd = mag + M; vt = xd + M; x1 = vt + M; v1 = x1 + M;
  got = v1 + M; sc = got + M; xh = sc + M; vh = xh + M; fa = vh + M; fx = fa + M; ap = fx + M;
  sx = ap + M; rho = sx + M; rd = rho + N; r1 = rd + N; rh = r1 + N; fr = rh + N; rhoh = fr + N;
  o_init(&o, p, sim, X);
  noisy_state(c, N, x, v);
  check_int(sphstab_sim_set_state(sim, x, v), SPHSTAB_OK, "set_state");
  if (cont) {
    /* The density state as set_state makes it: summation at x. */
    sphstab_params q = *p;
    oracle os = o;
    q.density = SPHSTAB_DENSITY_SUMMATION;
    os.p = &q;
    o_density(&os, x, NULL, rho);
    sphstab_sim_get_field(sim, SPHSTAB_FIELD_DENSITY, got);
    for (i = 0; i < N; i++)
      check_rel(got[i], rho[i], 1e-13, "continuity's initial density by summation");
  } else {
    o_density(&o, x, NULL, rho);
  }
  nsteps = p->integrator == SPHSTAB_INTEGRATOR_PEC ? 2 : 1;
  if (p->integrator == SPHSTAB_INTEGRATOR_KDK) {
    /* a^{-1} = a(x^0, v^{-1/2}, rho^0), computed by set_state. */
    o_accel(&o, x, v, rho, ap, mag);
    check_int(sphstab_sim_get_field(sim, SPHSTAB_FIELD_ACCELERATION, got), SPHSTAB_OK, "field a");
    res = fmax(res, worst(got, ap, mag, M));
  }
  /* The half state of PEC starts as the state. */
  memcpy(xh, x, M * sizeof *x);
  memcpy(vh, v, M * sizeof *v);
  memcpy(rh, rho, N * sizeof *rho);
  for (s = 0; s < nsteps; s++) {
    check_int(sphstab_sim_step(sim, 1), SPHSTAB_OK, "step");
    if (p->integrator == SPHSTAB_INTEGRATOR_PEC) {
      /* F(y^{n-1/2}), the predictor y^{n+1/2}, F(y^{n+1/2}), the corrector. */
      o_density(&o, xh, rh, rhoh);
      o_accel(&o, xh, vh, rhoh, fa, mag);
      if (p->xsph_epsilon > 0.0)
        o_drift(&o, xh, vh, rhoh, fx);
      else
        memcpy(fx, vh, M * sizeof *fx);
      if (cont)
        o_drho(&o, xh, vh, fr);
      for (i = 0; i < M; i++) {
        vh[i] = v[i] + 0.5 * dt * fa[i];
        xh[i] = x[i] + 0.5 * dt * fx[i];
      }
      for (i = 0; cont && i < N; i++)
        rh[i] = rho[i] + 0.5 * dt * fr[i];
      o_density(&o, xh, rh, rhoh);
      o_accel(&o, xh, vh, rhoh, a, mag);
      if (p->xsph_epsilon > 0.0)
        o_drift(&o, xh, vh, rhoh, xd);
      else
        memcpy(xd, vh, M * sizeof *xd);
      if (cont)
        o_drho(&o, xh, vh, rd);
      for (i = 0; i < M; i++) {
        v1[i] = v[i] + dt * a[i];
        x1[i] = x[i] + dt * xd[i];
        sc[i] = fabs(v[i]) + dt * mag[i];
      }
      for (i = 0; cont && i < N; i++)
        r1[i] = rho[i] + dt * rd[i];
    } else {
      const double *vv = v;
      if (p->integrator == SPHSTAB_INTEGRATOR_KDK) {
        for (i = 0; i < M; i++)
          vt[i] = v[i] + 0.5 * dt * ap[i];
        vv = vt;
      }
      o_accel(&o, x, vv, rho, a, mag);
      for (i = 0; i < M; i++) {
        v1[i] = v[i] + dt * a[i];
        sc[i] = fabs(v[i]) + dt * mag[i];
      }
      if (p->xsph_epsilon > 0.0)
        o_drift(&o, x, v1, rho, xd);
      else
        memcpy(xd, v1, M * sizeof *xd);
      for (i = 0; i < M; i++)
        x1[i] = x[i] + dt * xd[i];
      if (cont) {
        o_drho(&o, x, v1, rd);
        for (i = 0; i < N; i++)
          r1[i] = rho[i] + dt * rd[i];
      }
      memcpy(ap, a, M * sizeof *a);
    }
    /* The new state against the oracle's: each value within TOL_EPS eps of
     * the magnitudes that form it (v: |v| + dt sum |terms of a|; x: |x| +
     * dt (|drift| + that of v); rho: rho). */
    for (i = 0; i < M; i++)
      sx[i] = fabs(x[i]) + dt * (fabs(xd[i]) + sc[i]);
    sphstab_sim_get_state(sim, got, NULL);
    res = fmax(res, worst(got, x1, sx, M));
    sphstab_sim_get_state(sim, NULL, got);
    res = fmax(res, worst(got, v1, sc, M));
    if (cont) {
      sphstab_sim_get_field(sim, SPHSTAB_FIELD_DENSITY, got);
      res = fmax(res, worst(got, r1, rho, N));
    }
    if (p->integrator == SPHSTAB_INTEGRATOR_PEC) {
      sphstab_sim_get_field(sim, SPHSTAB_FIELD_HALF_VELOCITY, got);
      res = fmax(res, worst(got, vh, sc, M));
    }
    memcpy(x, x1, M * sizeof *x);
    memcpy(v, v1, M * sizeof *v);
    if (cont)
      memcpy(rho, r1, N * sizeof *rho);
    else
      o_density(&o, x, NULL, rho);
  }
  free(w);
  sphstab_sim_free(sim);
  return res;
}

/* Every form, density, EOS, integrator, remedy, on the chain and on a 2D
 * and a 3D lattice. */
static void test_oracle(void)
{
  static const struct {
    int dim;
    sphstab_lattice lat;
    const char *kernel;
    double hdx;
    size_t n;
  } geo[] = {
      {1, SPHSTAB_LATTICE_CHAIN, "cubic", 1.3, 24},
      {1, SPHSTAB_LATTICE_CHAIN, "quintic", 1.7, 24},
      {2, SPHSTAB_LATTICE_HEXAGONAL, "wendland-c2", 1.3, 6},
      {3, SPHSTAB_LATTICE_FCC, "cubic", 1.3, 5},
  };
  size_t ig, f, dn, ie, ii, ir, cases = 0;
  double w = 0.0;
  test_begin("one step of every scheme = the oracle of its definition (forms, densities, EOS, integrators, AS, XSPH; 1D, 2D, 3D)");
  for (ig = 0; ig < sizeof geo / sizeof geo[0]; ig++)
    for (f = 0; f < 4; f++)
      for (dn = geo[ig].dim > 1 ? 1 : 0; dn < 3; dn++)
        for (ie = 0; ie < 3; ie++)
          for (ii = 0; ii < 3; ii++)
            for (ir = 0; ir < 2; ir++) {
              scase c;
              double e;
              /* 3D: one integrator and remedy per (form, density, EOS) cell. */
              if ((geo[ig].dim == 3 || quick) && (ii != (f + dn + ie) % 3 || ir != (f + ie) % 2))
                continue;
              make_case(&c, geo[ig].dim, geo[ig].lat, geo[ig].kernel, geo[ig].hdx,
                        ie == 2 ? 0.0 : (ir ? -0.04 : 0.03), (sphstab_form)f, (sphstab_density)dn,
                        geo[ig].n);
              c.p.alpha = 0.7;
              c.p.epsilon = 0.01;
              c.p.eos = (sphstab_eos)ie;
              c.p.gamma = ie == 2 ? 1.4 : 7.0;
              c.p.background_pressure = ie == 1 ? 0.013 * c.p.bulk_modulus : 0.0;
              c.p.integrator = (sphstab_integrator)ii;
              /* Remedies: per-particle R with both signs of kappa (eps_c:
               * the noisy state has particles on both sides of T = 0 where
               * T is small), XSPH; or frozen R, dp = 1.1 dx, n = 3.5. */
              c.p.as_epsilon = 0.3;
              c.p.as_epsilon_c = ir ? 0.1 : 0.0;
              c.p.as_frozen = ir ? 0 : 1;
              c.p.as_n = ir ? 4.0 : 3.5;
              c.p.as_dp = ir ? 0.0 : 1.1 * c.p.dx;
              c.p.xsph_epsilon = ir ? 0.5 : 0.0;
              e = step_case(&c);
              w = fmax(w, e);
              cases++;
              check_true(e <= 1.0, "dim %d form %zu density %zu eos %zu integrator %zu remedy %zu: %.3g of the tolerance",
                         geo[ig].dim, f, dn, ie, ii, ir, e);
            }
  printf("  %zu cases, worst %.3g of the tolerance (%g eps of the terms)\n", cases, w, TOL_EPS);
  check_true(cases > 0 && w > 0.0, "not vacuous");
  test_end();
}

/* 1 if the two simulations hold the same state, bit for bit. */
static int same_state(const sphstab_sim *a, const sphstab_sim *b)
{
  size_t M = sphstab_sim_size(a) * sphstab_sim_dim(a);
  double *x = (double *)malloc(4 * M * sizeof *x);
  int same;
  sphstab_sim_get_state(a, x, x + M);
  sphstab_sim_get_state(b, x + 2 * M, x + 3 * M);
  same = memcmp(x, x + 2 * M, 2 * M * sizeof *x) == 0;
  free(x);
  return same;
}

/* KDK's predicted velocity enters only the viscosity: without it KDK is the
 * leapfrog exactly (the spec; same eigenvalues and dt_max in the analysis),
 * bit for bit over 300 steps of a noisy state; with it they differ. */
static void test_kdk_leapfrog(void)
{
  static const int dims[] = {1, 2};
  size_t id, ia, dn;
  test_begin("KDK = leapfrog bit for bit without viscosity (1D, 2D), not with it");
  for (id = 0; id < 2; id++)
    for (dn = 1; dn < 3; dn++)
      for (ia = 0; ia < 2; ia++) {
        scase c;
        sphstab_sim *s1, *s2;
        double *x, *v;
        size_t N;
        make_case(&c, dims[id], SPHSTAB_LATTICE_DEFAULT, "quartic", 1.7, -0.03, SPHSTAB_FORM_SYMMETRIC,
                  (sphstab_density)dn, dims[id] == 1 ? 32 : 10);
        c.p.alpha = ia ? 0.5 : 0.0;
        c.p.xsph_epsilon = 0.4;
        c.p.as_epsilon = 0.2;
        s1 = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
        c.p.integrator = SPHSTAB_INTEGRATOR_KDK;
        s2 = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
        N = sphstab_sim_size(s1);
        x = (double *)malloc(2 * N * (size_t)dims[id] * sizeof *x);
        v = x + N * (size_t)dims[id];
        noisy_state(&c, N, x, v);
        sphstab_sim_set_state(s1, x, v);
        sphstab_sim_set_state(s2, x, v);
        check_int(sphstab_sim_step(s1, 300), SPHSTAB_OK, "leapfrog");
        check_int(sphstab_sim_step(s2, 300), SPHSTAB_OK, "KDK");
        check_true(same_state(s1, s2) == !ia, "dim %d density %zu alpha %zu: %s", dims[id], dn, ia,
                   ia ? "differ" : "identical");
        free(x);
        sphstab_sim_free(s1);
        sphstab_sim_free(s2);
      }
  test_end();
}

/* Symmetric form with per-particle artificial stress (pairwise
 * antisymmetric) and XSPH (it moves positions, not momentum): m sum v is
 * conserved to round-off by every integrator. */
static void test_momentum(void)
{
  size_t ii, id;
  test_begin("momentum m sum v conserved to round-off with AS and XSPH, every integrator (1D, 2D; 1000 steps)");
  for (id = 1; id <= 2; id++)
    for (ii = 0; ii < 3; ii++) {
      scase c;
      sphstab_sim *sim;
      double *x, *v, p0[3], p1[3], ref;
      size_t N, a;
      make_case(&c, (int)id, SPHSTAB_LATTICE_DEFAULT, "cubic", 1.3, 0.03, SPHSTAB_FORM_SYMMETRIC,
                SPHSTAB_DENSITY_SUMMATION, id == 1 ? 32 : 8);
      c.p.integrator = (sphstab_integrator)ii;
      c.p.as_epsilon = 0.3;
      c.p.as_epsilon_c = 0.1;
      c.p.xsph_epsilon = 0.5;
      c.p.alpha = 0.3;
      c.p.eos = SPHSTAB_EOS_TAIT;
      c.p.background_pressure = 0.01;
      sim = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
      N = sphstab_sim_size(sim);
      x = (double *)malloc(2 * N * id * sizeof *x);
      v = x + N * id;
      noisy_state(&c, N, x, v);
      for (a = 0; a < N * id; a++)
        v[a] += 0.01; /* a nonzero total */
      sphstab_sim_set_state(sim, x, v);
      sphstab_sim_momentum_k(sim, p0);
      check_int(sphstab_sim_step(sim, 1000), SPHSTAB_OK, "steps");
      sphstab_sim_momentum_k(sim, p1);
      ref = c.p.mass * 0.01 * (double)N;
      for (a = 0; a < id; a++)
        check_abs(p1[a], p0[a], 64 * DBL_EPSILON * ref, "dim %zu integrator %zu axis %zu", id, ii, a);
      free(x);
      sphstab_sim_free(sim);
    }
  test_end();
}

/* The fields of each integrator: round trips, what each scheme has, the
 * errors, and that a refused value changes nothing. */
static void test_fields(void)
{
  size_t ii, dn, fi, i;
  test_begin("fields: get/set round trip, ENOTSUP per scheme, EINVAL, EDOM changes nothing");
  for (ii = 0; ii < 3; ii++)
    for (dn = 1; dn < 3; dn++) {
      scase c;
      sphstab_sim *sim;
      double in[64], out[64], keep[64], cc, ss;
      int cont = dn == SPHSTAB_DENSITY_CONTINUITY;
      make_case(&c, 1, SPHSTAB_LATTICE_CHAIN, "cubic", 1.3, -0.02, SPHSTAB_FORM_SYMMETRIC,
                (sphstab_density)dn, 16);
      c.p.integrator = (sphstab_integrator)ii;
      sim = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
      for (fi = 0; fi < SPHSTAB_FIELD_COUNT; fi++) {
        sphstab_field f = (sphstab_field)fi;
        int dens = f == SPHSTAB_FIELD_DENSITY || f == SPHSTAB_FIELD_HALF_DENSITY;
        int has = f <= SPHSTAB_FIELD_VELOCITY || (f == SPHSTAB_FIELD_DENSITY && cont) ||
                  (f == SPHSTAB_FIELD_ACCELERATION && ii == SPHSTAB_INTEGRATOR_KDK) ||
                  ((f == SPHSTAB_FIELD_HALF_POSITION || f == SPHSTAB_FIELD_HALF_VELOCITY) &&
                   ii == SPHSTAB_INTEGRATOR_PEC) ||
                  (f == SPHSTAB_FIELD_HALF_DENSITY && cont && ii == SPHSTAB_INTEGRATOR_PEC);
        int want = has ? SPHSTAB_OK : SPHSTAB_ENOTSUP;
        for (i = 0; i < 16; i++)
          in[i] = dens ? 1.83 + 0.01 * (double)i : 0.01 * sin((double)i + 0.5);
        check_int(sphstab_sim_set_field(sim, f, in), want, "set field %zu integrator %zu density %zu", fi, ii, dn);
        check_int(sphstab_sim_get_field(sim, f, out), want, "get field %zu", fi);
        check_int(sphstab_sim_add_mode(sim, 3, 1e-3, 0.2, f), want, "add_mode field %zu", fi);
        check_int(sphstab_sim_mode_amplitude(sim, 3, f, &cc, &ss), want, "mode_amplitude field %zu", fi);
        if (!has)
          continue;
        /* Round trip: set, then add a mode and take it away again. */
        sphstab_sim_set_field(sim, f, in);
        sphstab_sim_get_field(sim, f, out);
        for (i = 0; i < 16; i++)
          check_rel(out[i], in[i], 4 * DBL_EPSILON, "round trip field %zu", fi);
        /* Refused values change nothing. */
        memcpy(keep, out, sizeof keep);
        in[5] = dens ? -1.0 : SPHSTAB_NAN_TEST;
        check_int(sphstab_sim_set_field(sim, f, in), SPHSTAB_EDOM, "set field %zu: bad value", fi);
        sphstab_sim_get_field(sim, f, out);
        check_true(memcmp(out, keep, 16 * sizeof *out) == 0, "field %zu unchanged after EDOM", fi);
      }
      check_int(sphstab_sim_get_field(sim, SPHSTAB_FIELD_COUNT, out), SPHSTAB_EINVAL, "unknown field");
      check_int(sphstab_sim_set_field(sim, SPHSTAB_FIELD_COUNT, in), SPHSTAB_EINVAL, "unknown field");
      check_int(sphstab_sim_get_field(NULL, SPHSTAB_FIELD_POSITION, out), SPHSTAB_EINVAL, "NULL sim");
      check_int(sphstab_sim_get_field(sim, SPHSTAB_FIELD_POSITION, NULL), SPHSTAB_EINVAL, "NULL out");
      check_int(sphstab_sim_set_field(sim, SPHSTAB_FIELD_POSITION, NULL), SPHSTAB_EINVAL, "NULL in");
      in[0] = 1e300;
      check_int(sphstab_sim_set_field(sim, SPHSTAB_FIELD_POSITION, in), SPHSTAB_EDOM,
                "a displacement beyond 2^20 box lengths");
      sphstab_sim_free(sim);
    }
  test_end();
}

/* PEC keeps F(y^{n-1/2}); a change of the half state must be seen: setting
 * it to other values changes the step, setting it back gives the
 * untouched run bit for bit (F recomputed from the same values). */
static void test_pec_half(void)
{
  scase c;
  sphstab_sim *s1, *s2;
  double x[2 * 24], h[24], h2[24];
  size_t i;
  test_begin("PEC: a change of the half state is seen by the next step (F recomputed)");
  make_case(&c, 1, SPHSTAB_LATTICE_CHAIN, "quintic", 1.7, -0.02, SPHSTAB_FORM_ASYMMETRIC,
            SPHSTAB_DENSITY_CONTINUITY, 24);
  c.p.integrator = SPHSTAB_INTEGRATOR_PEC;
  c.p.alpha = 0.4;
  s1 = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
  s2 = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
  noisy_state(&c, 24, x, x + 24);
  sphstab_sim_set_state(s1, x, x + 24);
  sphstab_sim_set_state(s2, x, x + 24);
  sphstab_sim_step(s1, 5);
  sphstab_sim_step(s2, 5);
  sphstab_sim_get_field(s2, SPHSTAB_FIELD_HALF_VELOCITY, h);
  for (i = 0; i < 24; i++)
    h2[i] = h[i] * 1.01;
  sphstab_sim_set_field(s2, SPHSTAB_FIELD_HALF_VELOCITY, h2);
  sphstab_sim_step(s1, 1);
  sphstab_sim_step(s2, 1);
  check_true(!same_state(s1, s2), "another half state, another step");
  sphstab_sim_set_state(s1, x, x + 24);
  sphstab_sim_set_state(s2, x, x + 24);
  sphstab_sim_step(s1, 5);
  sphstab_sim_step(s2, 5);
  sphstab_sim_set_field(s2, SPHSTAB_FIELD_HALF_VELOCITY, h2);
  sphstab_sim_set_field(s2, SPHSTAB_FIELD_HALF_VELOCITY, h);
  sphstab_sim_step(s1, 7);
  sphstab_sim_step(s2, 7);
  check_true(same_state(s1, s2), "the same half state set back: the same run, bit for bit");
  sphstab_sim_free(s1);
  sphstab_sim_free(s2);
  test_end();
}

/* restart and the synchronous velocity. */
static void test_restart_sync(void)
{
  size_t ii, i;
  test_begin("restart = the first-step rule on the current state; synchronous v^n = (v^{n-1/2} + v^{n+1/2})/2");
  for (ii = 0; ii < 3; ii++) {
    scase c;
    sphstab_sim *s1, *s2;
    double x[2 * 24], x2[24], a1[24], a2[24], vs[24], vo[24], vn[24];
    make_case(&c, 1, SPHSTAB_LATTICE_CHAIN, "cubic", 1.3, 0.02, SPHSTAB_FORM_SYMMETRIC,
              SPHSTAB_DENSITY_SUMMATION, 24);
    c.p.integrator = (sphstab_integrator)ii;
    c.p.alpha = 0.5;
    c.p.xsph_epsilon = 0.3;
    s1 = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
    s2 = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
    noisy_state(&c, 24, x, x + 24);
    for (i = 0; i < 24; i++)
      x2[i] = 0.5 * x[i];
    sphstab_sim_set_state(s1, x, x + 24);
    sphstab_sim_step(s1, 3);
    sphstab_sim_set_field(s1, SPHSTAB_FIELD_POSITION, x2);
    sphstab_sim_set_field(s1, SPHSTAB_FIELD_VELOCITY, x + 24);
    check_int(sphstab_sim_restart(s1), SPHSTAB_OK, "restart");
    check_int((int)sphstab_sim_steps(s1), 3, "restart keeps the step count");
    sphstab_sim_set_state(s2, x2, x + 24);
    if (ii == SPHSTAB_INTEGRATOR_KDK) {
      sphstab_sim_get_field(s1, SPHSTAB_FIELD_ACCELERATION, a1);
      sphstab_sim_get_field(s2, SPHSTAB_FIELD_ACCELERATION, a2);
      check_true(memcmp(a1, a2, sizeof a1) == 0, "KDK: restart's a = set_state's a, bit for bit");
    }
    if (ii == SPHSTAB_INTEGRATOR_PEC) {
      sphstab_sim_get_field(s1, SPHSTAB_FIELD_HALF_POSITION, a1);
      check_true(memcmp(a1, x2, sizeof a1) == 0, "PEC: restart's half state = the state");
    }
    sphstab_sim_step(s1, 4);
    sphstab_sim_step(s2, 4);
    check_true(same_state(s1, s2), "integrator %zu: restarted run = a fresh run", ii);
    /* The synchronous velocity. */
    check_int(sphstab_sim_synchronous_velocity(s1, vs), SPHSTAB_OK, "synchronous velocity");
    sphstab_sim_get_state(s1, NULL, vo);
    sphstab_sim_step(s1, 1);
    sphstab_sim_get_state(s1, NULL, vn);
    for (i = 0; i < 24; i++) {
      double want = ii == SPHSTAB_INTEGRATOR_PEC ? vo[i] : 0.5 * (vo[i] + vn[i]);
      check_abs(vs[i], want, 8 * DBL_EPSILON * (fabs(vo[i]) + fabs(vn[i])), "integrator %zu: v^n of particle %zu", ii, i);
    }
    check_int(sphstab_sim_restart(NULL), SPHSTAB_EINVAL, "restart NULL");
    check_int(sphstab_sim_synchronous_velocity(NULL, vs), SPHSTAB_EINVAL, "NULL sim");
    check_int(sphstab_sim_synchronous_velocity(s1, NULL), SPHSTAB_EINVAL, "NULL out");
    sphstab_sim_free(s1);
    sphstab_sim_free(s2);
  }
  test_end();
}

/* Parameters the integrator refuses: W(dp) = 0 (dp beyond the support)
 * with the artificial stress on (not with it off), an EOS whose sound
 * speed at the uniform density is 0 or not finite. */
static void test_refused(void)
{
  scase c;
  sphstab_sim *sim;
  int st;
  test_begin("refused: W(dp) = 0 with the artificial stress (EDOM), a sound speed 0 or infinite (EDOM)");
  make_case(&c, 1, SPHSTAB_LATTICE_CHAIN, "cubic", 1.3, -0.02, SPHSTAB_FORM_SYMMETRIC,
            SPHSTAB_DENSITY_SUMMATION, 24);
  c.p.as_dp = 2.0 * c.p.h; /* the cubic's support edge: W = 0 */
  sim = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, &st);
  check_true(sim != NULL && st == SPHSTAB_OK, "dp unused without the artificial stress");
  sphstab_sim_free(sim);
  c.p.as_epsilon = 0.3;
  sim = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, &st);
  check_true(sim == NULL && st == SPHSTAB_EDOM, "W(dp) = 0: EDOM (got %d)", st);
  c.p.as_epsilon = 0.0;
  c.p.as_epsilon_c = 0.3;
  sim = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, &st);
  check_true(sim == NULL && st == SPHSTAB_EDOM, "W(dp) = 0 with as_epsilon_c: EDOM (got %d)", st);
  c.p.as_epsilon_c = 0.0;
  c.p.as_dp = 0.0;
  c.p.eos = SPHSTAB_EOS_POLYTROPE;
  c.p.gamma = 1e5; /* (rho/rho0)^(gamma-1) overflows in compression... */
  c.p.rho0 = 0.95 * c.p.mass / c.p.dx;
  sim = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, &st);
  check_true(sim == NULL && st == SPHSTAB_EDOM, "infinite sound speed: EDOM (got %d)", st);
  c.p.rho0 = 1.05 * c.p.mass / c.p.dx; /* ...and underflows in tension */
  sim = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, &st);
  check_true(sim == NULL && st == SPHSTAB_EDOM, "zero sound speed: EDOM (got %d)", st);
  test_end();
}

/* A step that would blow up ends with EBLOWUP and leaves every field of the
 * state as it was, for each integrator. */
static void test_blowup(void)
{
  size_t ii, fi;
  test_begin("EBLOWUP leaves every field of every integrator's state unchanged");
  for (ii = 0; ii < 3; ii++) {
    scase c;
    sphstab_sim *sim;
    double x[2 * 24], before[SPHSTAB_FIELD_COUNT][24], after[24];
    make_case(&c, 1, SPHSTAB_LATTICE_CHAIN, "cubic", 1.3, -0.02, SPHSTAB_FORM_SYMMETRIC,
              SPHSTAB_DENSITY_CONTINUITY, 24);
    c.p.integrator = (sphstab_integrator)ii;
    c.p.xsph_epsilon = 0.5;
    c.p.as_epsilon = 0.3;
    c.p.dt = 1e100;
    sim = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
    noisy_state(&c, 24, x, x + 24);
    sphstab_sim_set_state(sim, x, x + 24);
    for (fi = 0; fi < SPHSTAB_FIELD_COUNT; fi++)
      sphstab_sim_get_field(sim, (sphstab_field)fi, before[fi]);
    check_int(sphstab_sim_step(sim, 3), SPHSTAB_EBLOWUP, "integrator %zu: blow-up", ii);
    check_int((int)sphstab_sim_steps(sim), 0, "no step counted");
    for (fi = 0; fi < SPHSTAB_FIELD_COUNT; fi++)
      if (sphstab_sim_get_field(sim, (sphstab_field)fi, after) == SPHSTAB_OK)
        check_true(memcmp(after, before[fi], sizeof after) == 0, "integrator %zu field %zu kept", ii, fi);
    sphstab_sim_free(sim);
  }
  test_end();
}

/* sphstab_sim_record against stepping and reading the state, for every
 * integrator (PEC commits a step by swapping the state's arrays: a record
 * that kept the old ones would repeat values every other step). */
static void test_record(void)
{
  size_t ii, w, s;
  test_begin("record = step and get_state, every integrator and quantity");
  for (ii = 0; ii < 3; ii++)
    for (w = 0; w < 4; w++) {
      scase c;
      sphstab_sim *s1, *s2;
      double x[2 * 24], out[13], got[24], gv[24], cc, sn;
      size_t done = 0;
      make_case(&c, 1, SPHSTAB_LATTICE_CHAIN, "cubic", 1.3, -0.02, SPHSTAB_FORM_SYMMETRIC,
                SPHSTAB_DENSITY_SUMMATION, 24);
      c.p.integrator = (sphstab_integrator)ii;
      s1 = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
      s2 = sphstab_sim_alloc(&c.p, c.n, SPHSTAB_PERIODIC, NULL);
      noisy_state(&c, 24, x, x + 24);
      sphstab_sim_set_state(s1, x, x + 24);
      sphstab_sim_set_state(s2, x, x + 24);
      check_int(sphstab_sim_record(s1, 12, (sphstab_record)w, 5, out, &done), SPHSTAB_OK, "record");
      check_int((int)done, 12, "12 steps recorded");
      for (s = 0; s <= 12; s++) {
        double want;
        if (s > 0)
          sphstab_sim_step(s2, 1);
        sphstab_sim_get_state(s2, got, gv);
        if (w == SPHSTAB_RECORD_VELOCITY)
          want = gv[5];
        else if (w == SPHSTAB_RECORD_DISPLACEMENT)
          want = got[5];
        else {
          sphstab_sim_mode_amplitude(s2, 5, w == SPHSTAB_RECORD_MODE_POSITION ? SPHSTAB_FIELD_POSITION : SPHSTAB_FIELD_VELOCITY, &cc, &sn);
          want = cc;
        }
        check_rel(out[s], want, 16 * DBL_EPSILON, "integrator %zu quantity %zu step %zu", ii, w, s);
      }
      sphstab_sim_free(s1);
      sphstab_sim_free(s2);
    }
  test_end();
}

int main(void)
{
  quick = check_quick();
  test_oracle();
  test_kdk_leapfrog();
  test_momentum();
  test_fields();
  test_pec_half();
  test_restart_sync();
  test_refused();
  test_blowup();
  test_record();
  return check_summary();
}
