/* oracle_remedies.h: a slow, obvious long-double oracle of the remedies (artificial stress, XSPH), the EOS and the three time integrators in 1D, from the scheme definitions, apart from lib/. */
#ifndef SPHSTAB_ORACLE_REMEDIES_H
#define SPHSTAB_ORACLE_REMEDIES_H

#include <float.h>
#include <math.h>
#include <string.h>

#include "oracle.h"
#include "sphstab.h"

/*
 * What this is: the linearisation of the 1D schemes written straight from
 * their definitions (docs/theory.md, "The remedies" and "The time
 * integrators"), in long double, with no plan and no rewriting:
 *
 *   - the uniform state of the estimator and W, W', W'' of each shell
 *     from the long-double oracle on the chain (oracle.h, oracle_nd.h:
 *     its kernels, shells and edge rule; W(dp) from its kernel too),
 *     T = sigma(rho) and sigma'(rho) of each EOS by powl;
 *   - per shell, f_j = W_j / W(dp), the AS kernel's second derivative in
 *     the form f_j^n (W''_j + n W'_j^2 / W_j) (not the library's
 *     f^n W'' + n f^(n-1) W'^2 / W(dp)), S1 and S1A by sinl, 1 - cos by cosl;
 *   - the terms s_K, s_sigma, s_ASK, s_ASR, chi, r, k_x, k_rho separately,
 *     so that a test can hold the remedy's own term against the library;
 *   - the amplification matrix of each integrator by applying one step of
 *     the scheme, as the definitions state it, to each unit vector of its
 *     state (a column at a time): no block formula.
 *
 * A shell on the support edge takes half the inner limits of W, W', W''
 * (oracle.h) and of the AS kernel's derivatives (computed from the full
 * inner limits, then halved).  Only dim = 1.
 */

#define OREM_PI 3.141592653589793238462643383279502884L

typedef struct {
  long double rho, T, dsig, c, g, cT;
  long double R0, Rp; /* artificial stress: R of the uniform state and dR/drho (0 frozen) */
  long double wdp;    /* W(dp, h) */
  long double kap;    /* kappa(T) */
} orem_state;

typedef struct {
  long double sK, ssig, sASK, sASR; /* the terms (s_sigma, s_ASR as in the two-variable scheme) */
  long double S1, S1A, chi, r;
  long double kx, krho, p; /* the scheme's acceleration per dx and per w, p = 2 m S1 */
  long double s;           /* s_eff */
  long double scale;       /* sum of magnitudes of the terms (for tolerances) */
} orem_mode;

static inline orem_state orem_init(const sphstab_params *p)
{
  orem_state o;
  const ond_kernel *ok = ond_kernel_of(p->kernel);
  long double K = (long double)p->bulk_modulus;
  long double r0 = (long double)p->rho0, gam = (long double)p->gamma;
  long double b = 0, x, w[3], h = (long double)p->h;
  long double dp = (long double)(p->as_dp > 0.0 ? p->as_dp : p->dx);
  o.rho = oracle_init(p).rho;
  x = o.rho / r0;
  switch (p->eos) {
  case SPHSTAB_EOS_TAIT:
    o.T = -(K / gam) * (powl(x, gam) - 1) - (long double)p->background_pressure;
    o.dsig = -(K / gam) * gam * powl(x, gam - 1) / r0;
    break;
  case SPHSTAB_EOS_POLYTROPE:
    o.T = -K * powl(x, gam);
    o.dsig = -K * gam * powl(x, gam - 1) / r0;
    break;
  default:
    o.T = -K * (1 - r0 / o.rho);
    o.dsig = -K * r0 / (o.rho * o.rho);
  }
  o.c = sqrtl(-o.dsig);
  o.cT = p->form == SPHSTAB_FORM_SYMMETRIC ? 2 : p->form == SPHSTAB_FORM_DIFFERENCE ? 0 : 1;
  if (p->form == SPHSTAB_FORM_ASYMMETRIC)
    b = -o.T / (o.rho * o.rho * o.rho);
  if (p->form == SPHSTAB_FORM_SYMMETRIC)
    b = -2 * o.T / (o.rho * o.rho * o.rho);
  o.g = o.dsig / (o.rho * o.rho) + b;
  /* W(dp, h) = C_1 f(dp/h)/h; f is 0 beyond the support. */
  if (ok != NULL)
    ond_f(ok, 1, dp / h, w);
  o.wdp = ok != NULL ? ond_norm(ok, 1) * w[0] / h : NAN;
  o.kap = 0;
  if (p->as_epsilon > 0.0 || p->as_epsilon_c > 0.0) {
    if (o.T > 0)
      o.kap = -(long double)p->as_epsilon;
    else if (o.T < 0)
      o.kap = (long double)p->as_epsilon_c;
  }
  o.R0 = o.kap * o.T / (o.rho * o.rho);
  o.Rp = p->as_frozen ? 0 : o.kap * (o.dsig / (o.rho * o.rho) - 2 * o.T / (o.rho * o.rho * o.rho));
  return o;
}

/* The AS kernel of shell j: a = f^n (W'' + n W'^2 / W), b = f^n W', from
 * the full inner limits on the edge, halved. */
static inline void orem_as_shell(const sphstab_params *p, const orem_state *o, int j,
                                 long double *a, long double *b)
{
  long double half = oracle_on_edge(p, j) ? 0.5L : 1.0L;
  long double w = oracle_w(p, 0, j) / half, w1 = oracle_w(p, 1, j) / half;
  long double w2 = oracle_w(p, 2, j) / half, n = (long double)p->as_n, fn;
  if (!(w > 0)) {
    *a = *b = 0;
    return;
  }
  fn = powl(w / o->wdp, n);
  *a = half * fn * (w2 + n * w1 * w1 / w);
  *b = half * fn * w1;
}

/* Every term of the mode theta. */
static inline orem_mode orem_mode_at(const sphstab_params *p, long double theta)
{
  orem_state o = orem_init(p);
  orem_mode md;
  long double m = (long double)p->mass, h = (long double)p->h, alpha = (long double)p->alpha;
  long double eps = (long double)p->epsilon, kern = 0, kas = 0, xs = 0, rr = 0, D2, st;
  long double abs_k = 0, abs_a = 0, abs_s1 = 0, abs_s1a = 0;
  int j, n = oracle_shells(p), cont = ond_density_of(p) == SPHSTAB_DENSITY_CONTINUITY;
  memset(&md, 0, sizeof md);
  for (j = 1; j <= n; j++) {
    long double u = (long double)j * (long double)p->dx, vers = 1 - cosl(j * theta);
    long double sn = theta == OREM_PI ? 0 : sinl(j * theta), a, b;
    long double nu = alpha * o.rho * o.c * h * u * u / (u * u + eps * h * h);
    orem_as_shell(p, &o, j, &a, &b);
    kern += oracle_w(p, 2, j) * vers;
    abs_k += fabsl(oracle_w(p, 2, j)) * vers;
    kas += a * vers;
    abs_a += fabsl(a) * vers;
    md.S1 += oracle_w(p, 1, j) * sn;
    abs_s1 += fabsl(oracle_w(p, 1, j) * sn);
    md.S1A += b * sn;
    abs_s1a += fabsl(b * sn);
    xs += oracle_w(p, 0, j) * vers;
    rr += nu * oracle_w(p, 1, j) / u * (cosl(j * theta) - 1);
  }
  md.r = 2 * m / (o.rho * o.rho) * rr;
  md.sK = 2 * m * o.cT * o.T / (o.rho * o.rho) * kern;
  md.sASK = 4 * m * o.R0 * kas;
  /* D = drho/dx: neighbour -i rho^2 sin(theta) / m, summation 2 i m S1;
   * s_sigma = -2 i m S1 g D and s_ASR = -2 i m S1A Rp D. */
  st = theta == OREM_PI ? 0 : sinl(theta);
  if (ond_density_of(p) == SPHSTAB_DENSITY_NEIGHBOUR) {
    md.ssig = -2 * o.g * o.rho * o.rho * md.S1 * st;
    md.sASR = -2 * o.Rp * o.rho * o.rho * md.S1A * st;
    D2 = o.rho * o.rho * fabsl(st) * (fabsl(o.g) * abs_s1 + fabsl(o.Rp) * abs_s1a) * 2;
  } else {
    md.ssig = 4 * o.g * m * m * md.S1 * md.S1;
    md.sASR = 4 * m * m * o.Rp * md.S1 * md.S1A;
    D2 = 4 * m * m * abs_s1 * (fabsl(o.g) * abs_s1 + fabsl(o.Rp) * abs_s1a);
  }
  md.chi = 1 - (long double)p->xsph_epsilon * (2 * m / o.rho) * xs;
  md.p = 2 * m * md.S1;
  if (cont) {
    md.kx = md.sK + md.sASK;
    md.krho = 2 * m * (o.g * md.S1 + o.Rp * md.S1A);
    md.s = md.chi * md.kx + md.p * md.krho;
  } else {
    md.kx = md.sK + md.sASK + md.ssig + md.sASR;
    md.krho = 0;
    md.s = md.chi * md.kx;
  }
  md.scale = (fabsl(md.chi) + 1) *
             (2 * m * fabsl(o.cT * o.T) / (o.rho * o.rho) * abs_k + 4 * m * fabsl(o.R0) * abs_a) + D2;
  return md;
}

/* The state of each scheme, and one step of it on a state vector y (the
 * definitions, term for term, with the linear mode's a, drift and Drho):
 *   a(x, v, w) = -r v + kx x + krho w,  drift chi v,  Drho(v) = p v. */
typedef struct {
  long double r, kx, krho, chi, p, dt;
  int cont, integ;
} orem_scheme;

static inline int orem_order(const orem_scheme *sc)
{
  int ny = 2 + sc->cont;
  return sc->integ == SPHSTAB_INTEGRATOR_KDK ? ny + 1 : sc->integ == SPHSTAB_INTEGRATOR_PEC ? 2 * ny : ny;
}

static inline long double orem_acc(const orem_scheme *sc, long double x, long double v,
                                   long double w)
{
  return -sc->r * v + sc->kx * x + sc->krho * w;
}

/* y = (v, x[, w]) [, ap] or (y, yh); out the state after one step. */
static inline void orem_step(const orem_scheme *sc, const long double *y, long double *out)
{
  long double dt = sc->dt;
  int c = sc->cont;
  if (sc->integ == SPHSTAB_INTEGRATOR_LEAPFROG) {
    /* v^{n+1/2} = v^{n-1/2} + dt a(x^n, v^{n-1/2}, rho^n); x^{n+1} = x^n + dt chi v^{n+1/2};
     * rho^{n+1} = rho^n + dt Drho(v^{n+1/2}). */
    long double v = y[0], x = y[1], w = c ? y[2] : 0;
    long double vn = v + dt * orem_acc(sc, x, v, w);
    out[0] = vn;
    out[1] = x + dt * sc->chi * vn;
    if (c)
      out[2] = w + dt * sc->p * vn;
  } else if (sc->integ == SPHSTAB_INTEGRATOR_KDK) {
    /* vt = v^{n-1/2} + dt/2 a^{n-1}; a^n = a(x^n, vt, rho^n); v^{n+1/2} = v^{n-1/2} + dt a^n;
     * x^{n+1} = x^n + dt chi v^{n+1/2}; rho^{n+1} = rho^n + dt Drho(v^{n+1/2}); store a^n. */
    long double v = y[0], x = y[1], w = c ? y[2] : 0, ap = y[2 + c];
    long double vt = v + 0.5L * dt * ap, an = orem_acc(sc, x, vt, w), vn = v + dt * an;
    out[0] = vn;
    out[1] = x + dt * sc->chi * vn;
    if (c)
      out[2] = w + dt * sc->p * vn;
    out[2 + c] = an;
  } else {
    /* y^{n+1/2} = y^n + dt/2 F(y^{n-1/2}); y^{n+1} = y^n + dt F(y^{n+1/2});
     * F(v, x, w) = (a(x, v, w), chi v, Drho(v)). */
    int ny = 2 + c, i;
    long double F[3], Fh[3], yh[3];
    const long double *yn = y, *yo = y + ny;
    F[0] = orem_acc(sc, yo[1], yo[0], c ? yo[2] : 0);
    F[1] = sc->chi * yo[0];
    F[2] = sc->p * yo[0];
    for (i = 0; i < ny; i++)
      yh[i] = yn[i] + 0.5L * dt * F[i];
    Fh[0] = orem_acc(sc, yh[1], yh[0], c ? yh[2] : 0);
    Fh[1] = sc->chi * yh[0];
    Fh[2] = sc->p * yh[0];
    for (i = 0; i < ny; i++) {
      out[i] = yn[i] + dt * Fh[i];
      out[ny + i] = yh[i];
    }
  }
}

/* The amplification matrix (row-major, order orem_order) column by column. */
static inline int orem_matrix(const orem_scheme *sc, long double *a)
{
  int n = orem_order(sc), i, j;
  for (j = 0; j < n; j++) {
    long double e[6] = {0, 0, 0, 0, 0, 0}, col[6];
    e[j] = 1;
    orem_step(sc, e, col);
    for (i = 0; i < n; i++)
      a[i * n + j] = col[i];
  }
  return n;
}

static inline orem_scheme orem_scheme_of(const sphstab_params *p, const orem_mode *md)
{
  orem_scheme sc;
  sc.r = md->r;
  sc.kx = md->kx;
  sc.krho = md->krho;
  sc.chi = md->chi;
  sc.p = md->p;
  sc.dt = (long double)p->dt;
  sc.cont = ond_density_of(p) == SPHSTAB_DENSITY_CONTINUITY;
  sc.integ = (int)p->integrator;
  return sc;
}

#endif
