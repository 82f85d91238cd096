/* oracle_nd_remedies.h: the 2D/3D long-double oracle of tests/oracle_nd.h extended to artificial stress, XSPH, the EOS and the three integrators, from the scheme definitions. */
#ifndef SPHSTAB_ORACLE_ND_REMEDIES_H
#define SPHSTAB_ORACLE_ND_REMEDIES_H

#include "oracle_nd.h"

/*
 * On oracle_nd.h's own lattices, neighbour lists and kernels (nothing from
 * lib/), the linearised mode of docs/theory.md's remedies:
 *
 *   acceleration  -R v + K u + N w  (w = -i drho, continuity)  or  -R v + Ms u,
 *   K  = m F0 T + 2 m R0 T_AS,   N = m q t + m Rp t_AS,   Ms = K + N g^T,
 *   drift chi v,  chi = 1 - eps_x (m / rho) sum_j W_j (1 - cos k.x_j),
 *   density rate (m t).v,
 *
 * with T_AS, t_AS the lattice sums of the AS kernel W_AS (W_AS' = f^n W',
 * W_AS'' = f^n (W'' + n W'^2 / W), the notes' form), f = W / W(dp), R0 and
 * Rp of kappa(T) and the EOS's sigma, sigma' by powl.  The amplification
 * matrix of each integrator is built by applying one step of its
 * definition to every unit vector of its state (no block formula).
 */

typedef struct {
  ond_scene o;
  long double T, dsig, c, F0, q, nu, R0, Rp, wdp, epsx, an;
  int cont, integ;
  long double *wa, *wb; /* per neighbour: W_AS'', W_AS' (edge-halved) */
} ondr_scene;

static inline void ondr_free(ondr_scene *r)
{
  free(r->wa);
  free(r->wb);
  r->wa = r->wb = NULL;
  ond_free(&r->o);
}

/* Plan the oracle for p on its own lattice; 0 on failure. */
static inline int ondr_init(ondr_scene *r, const sphstab_params *p)
{
  ond_scene *o = &r->o;
  long double x, gam = (long double)p->gamma, kap = 0, rho, cd, hh, f[3];
  long double X, X6;
  double dp = p->as_dp > 0.0 ? p->as_dp : p->dx;
  int j;
  memset(r, 0, sizeof *r);
  if (!ond_init(o, p, OND_NLAT))
    return 0;
  rho = o->rho;
  x = rho / o->rho0;
  switch (p->eos) {
  case SPHSTAB_EOS_TAIT:
    r->T = -(o->K / gam) * (powl(x, gam) - 1) - (long double)p->background_pressure;
    r->dsig = -o->K * powl(x, gam - 1) / o->rho0;
    break;
  case SPHSTAB_EOS_POLYTROPE:
    r->T = -o->K * powl(x, gam);
    r->dsig = -o->K * gam * powl(x, gam - 1) / o->rho0;
    break;
  default:
    r->T = -o->K * (1 - o->rho0 / rho);
    r->dsig = -o->K * o->rho0 / (rho * rho);
  }
  r->c = sqrtl(-r->dsig);
  r->F0 = o->cT * r->T / (rho * rho);
  r->q = r->dsig / (rho * rho) - o->cb * r->T / (rho * rho * rho);
  r->nu = o->alpha * rho * r->c * o->h;
  if (p->as_epsilon > 0.0 || p->as_epsilon_c > 0.0) {
    if (r->T > 0)
      kap = -(long double)p->as_epsilon;
    else if (r->T < 0)
      kap = (long double)p->as_epsilon_c;
  }
  r->R0 = kap * r->T / (rho * rho);
  r->Rp = p->as_frozen ? 0 : kap * (r->dsig / (rho * rho) - 2 * r->T / (rho * rho * rho));
  r->epsx = (long double)p->xsph_epsilon;
  r->an = (long double)p->as_n;
  r->cont = p->density == SPHSTAB_DENSITY_CONTINUITY;
  r->integ = (int)p->integrator;
  cd = ond_norm(o->k, o->L->kdim);
  hh = ond_ipow(o->h, o->L->kdim);
  ond_f(o->k, o->L->kdim, (long double)dp / o->h, f);
  r->wdp = cd * f[0] / hh;
  r->wa = (long double *)calloc((size_t)(o->n > 0 ? o->n : 1), sizeof *r->wa);
  r->wb = (long double *)calloc((size_t)(o->n > 0 ? o->n : 1), sizeof *r->wb);
  if (r->wa == NULL || r->wb == NULL) {
    ondr_free(r);
    return 0;
  }
  X = o->k->kappa * (o->h / o->dx);
  X6 = 6 * X * X;
  for (j = 0; j < o->n && kap != 0; j++) {
    const ond_nb *e = &o->nb[j];
    int g6 = 0, a, b;
    long double half, w, w1, w2, fn;
    for (a = 0; a < 3; a++)
      for (b = 0; b < 3; b++)
        g6 += e->m[a] * o->L->gram6[a][b] * e->m[b];
    half = (long double)g6 == X6 ? 0.5L : 1.0L;
    w = e->w / half;
    w1 = e->w1 / half;
    w2 = e->w2 / half;
    if (!(w > 0))
      continue;
    fn = powl(w / r->wdp, r->an);
    r->wa[j] = half * fn * (w2 + r->an * w1 * w1 / w);
    r->wb[j] = half * fn * w1;
  }
  return 1;
}

/* The AS sums and the XSPH sum at theta. */
static inline void ondr_sums(const ondr_scene *r, const long double *theta, long double tA[3],
                             long double TA[9], long double *xs)
{
  const ond_scene *o = &r->o;
  int j, a, b, d = o->dim;
  for (a = 0; a < 3; a++)
    tA[a] = 0;
  for (a = 0; a < 9; a++)
    TA[a] = 0;
  *xs = 0;
  for (j = 0; j < o->n; j++) {
    const ond_nb *e = &o->nb[j];
    long double ph = ond_phase(o, e, theta), vers, sn, xh[3], rr = e->r, wr = r->wb[j] / rr;
    ond_phases(ph, &vers, &sn);
    for (a = 0; a < d; a++)
      xh[a] = e->x[a] * o->dx / rr;
    for (a = 0; a < d; a++) {
      tA[a] += sn * r->wb[j] * xh[a];
      for (b = 0; b < d; b++)
        TA[a * d + b] +=
            vers * (r->wa[j] * xh[a] * xh[b] + wr * ((a == b ? 1.0L : 0.0L) - xh[a] * xh[b]));
    }
    *xs += vers * e->w;
  }
}

/* The mode's operators at theta. */
typedef struct {
  int d;
  long double R[9], K[9], Ms[9], Meff[9], N[3], p[3], chi;
  long double scale; /* the sum of the magnitudes of the terms of an entry of Meff */
} ondr_mode;

/* The magnitudes of the terms of the lattice sums at theta: sum (1 - cos)
 * (|W''| + |W'| / r), the same for W_AS, sum |sin| |W'|, sum |sin| |W_AS'|. */
static inline void ondr_scales(const ondr_scene *r, const long double *theta, long double *kab,
                               long double *kaba, long double *tab, long double *taba)
{
  const ond_scene *o = &r->o;
  int j;
  *kab = *kaba = *tab = *taba = 0;
  for (j = 0; j < o->n; j++) {
    const ond_nb *e = &o->nb[j];
    long double ph = ond_phase(o, e, theta), vers, sn;
    ond_phases(ph, &vers, &sn);
    sn = fabsl(sn);
    *kab += vers * (fabsl(e->w2) + fabsl(e->w1) / e->r);
    *kaba += vers * (fabsl(r->wa[j]) + fabsl(r->wb[j]) / e->r);
    *tab += sn * fabsl(e->w1);
    *taba += sn * fabsl(r->wb[j]);
  }
}

static inline ondr_mode ondr_mode_at(const ondr_scene *r, const long double *theta)
{
  const ond_scene *o = &r->o;
  ondr_mode md;
  long double t[3], T[9], V[9], tA[3], TA[9], xs, g[3];
  int a, b, d = o->dim;
  memset(&md, 0, sizeof md);
  md.d = d;
  ond_sums(o, theta, t, T, V);
  ondr_sums(r, theta, tA, TA, &xs);
  ond_density_response(o, theta, t, g);
  md.chi = 1 - r->epsx * (o->m / o->rho) * xs;
  for (a = 0; a < d; a++) {
    md.N[a] = o->m * r->q * t[a] + o->m * r->Rp * tA[a];
    md.p[a] = o->m * t[a];
  }
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      md.K[a * d + b] = o->m * r->F0 * T[a * d + b] + 2 * o->m * r->R0 * TA[a * d + b];
      md.Ms[a * d + b] = md.K[a * d + b] + md.N[a] * g[b];
      md.Meff[a * d + b] =
          r->cont ? md.chi * md.K[a * d + b] + md.N[a] * md.p[b] : md.chi * md.Ms[a * d + b];
      md.R[a * d + b] = o->m * r->nu / (o->rho * o->rho) * V[a * d + b];
    }
  {
    long double kab, kaba, tab, taba, cs = fabsl(md.chi) + r->epsx * (o->m / o->rho) * xs, ks, ns;
    ondr_scales(r, theta, &kab, &kaba, &tab, &taba);
    ks = o->m * fabsl(r->F0) * kab + 2 * o->m * fabsl(r->R0) * kaba;
    ns = o->m * (fabsl(r->q) * tab + fabsl(r->Rp) * taba) *
         (o->density == SPHSTAB_DENSITY_NEIGHBOUR ? o->rho * o->rho / o->m : o->m * tab);
    md.scale = r->cont ? cs * ks + ns : cs * (ks + ns);
  }
  return md;
}

static inline int ondr_order(const ondr_scene *r)
{
  int d = r->o.dim, ny = 2 * d + r->cont;
  return r->integ == SPHSTAB_INTEGRATOR_KDK   ? ny + d
         : r->integ == SPHSTAB_INTEGRATOR_PEC ? 2 * ny
                                              : ny;
}

/* a = -R v + K u + N w (continuity) or -R v + Ms u. */
static inline void ondr_acc(const ondr_scene *r, const ondr_mode *md, const long double *v,
                            const long double *u, long double w, long double *acc)
{
  int a, b, d = md->d;
  for (a = 0; a < d; a++) {
    long double s = r->cont ? md->N[a] * w : 0;
    for (b = 0; b < d; b++)
      s += -md->R[a * d + b] * v[b] + (r->cont ? md->K[a * d + b] : md->Ms[a * d + b]) * u[b];
    acc[a] = s;
  }
}

/* F(y) = (a(u, v, w), chi v, (m t).v) of the semi-discrete system. */
static inline void ondr_rhs(const ondr_scene *r, const ondr_mode *md, const long double *y,
                            long double *F)
{
  int d = md->d, c = r->cont, a;
  ondr_acc(r, md, y, y + d, c ? y[2 * d] : 0, F);
  for (a = 0; a < d; a++)
    F[d + a] = md->chi * y[a];
  if (c) {
    F[2 * d] = 0;
    for (a = 0; a < d; a++)
      F[2 * d] += md->p[a] * y[a];
  }
}

/* One step of the integrator on y: (v, u[, w]) [, ap] or (y, yh). */
static inline void ondr_step(const ondr_scene *r, const ondr_mode *md, long double dt,
                             const long double *y, long double *out)
{
  int d = md->d, c = r->cont, ny = 2 * d + c, a;
  if (r->integ == SPHSTAB_INTEGRATOR_EPEC) {
    /* yh = y + dt/2 F(y), y' = y + dt F(yh). */
    long double F[7] = {0, 0, 0, 0, 0, 0, 0}, yh[7] = {0, 0, 0, 0, 0, 0, 0};
    ondr_rhs(r, md, y, F);
    for (a = 0; a < ny; a++)
      yh[a] = y[a] + 0.5L * dt * F[a];
    ondr_rhs(r, md, yh, F);
    for (a = 0; a < ny; a++)
      out[a] = y[a] + dt * F[a];
  } else if (r->integ == SPHSTAB_INTEGRATOR_PEC) {
    /* yh' = y + dt/2 F(yh), y' = y + dt F(yh'), F = (a(u, v, w), chi v, (m t).v). */
    long double F[7], Fh[7], yh[7] = {0, 0, 0, 0, 0, 0, 0};
    const long double *yo = y + ny;
    ondr_acc(r, md, yo, yo + d, c ? yo[2 * d] : 0, F);
    for (a = 0; a < d; a++)
      F[d + a] = md->chi * yo[a];
    F[2 * d] = 0;
    for (a = 0; a < d; a++)
      F[2 * d] += md->p[a] * yo[a];
    for (a = 0; a < ny; a++)
      yh[a] = y[a] + 0.5L * dt * F[a];
    ondr_acc(r, md, yh, yh + d, c ? yh[2 * d] : 0, Fh);
    for (a = 0; a < d; a++)
      Fh[d + a] = md->chi * yh[a];
    Fh[2 * d] = 0;
    for (a = 0; a < d; a++)
      Fh[2 * d] += md->p[a] * yh[a];
    for (a = 0; a < ny; a++) {
      out[a] = y[a] + dt * Fh[a];
      out[ny + a] = yh[a];
    }
  } else {
    long double vt[3], acc[3], vn[3];
    for (a = 0; a < d; a++)
      vt[a] = r->integ == SPHSTAB_INTEGRATOR_KDK ? y[a] + 0.5L * dt * y[ny + a] : y[a];
    /* Leapfrog: a(x^n, v^{n-1/2}); KDK: a(x^n, v^{n-1/2} + dt/2 a^{n-1}). */
    ondr_acc(r, md, vt, y + d, c ? y[2 * d] : 0, acc);
    for (a = 0; a < d; a++) {
      vn[a] = y[a] + dt * acc[a];
      out[a] = vn[a];
      out[d + a] = y[d + a] + dt * md->chi * vn[a];
    }
    if (c) {
      long double s = 0;
      for (a = 0; a < d; a++)
        s += md->p[a] * vn[a];
      out[2 * d] = y[2 * d] + dt * s;
    }
    if (r->integ == SPHSTAB_INTEGRATOR_KDK)
      for (a = 0; a < d; a++)
        out[ny + a] = acc[a];
  }
}

/* The amplification matrix, column by column; returns the order. */
static inline int ondr_matrix(const ondr_scene *r, const ondr_mode *md, long double dt,
                              long double *A)
{
  int n = ondr_order(r), i, j;
  for (j = 0; j < n; j++) {
    long double e[14], col[14];
    memset(e, 0, sizeof e);
    e[j] = 1;
    ondr_step(r, md, dt, e, col);
    for (i = 0; i < n; i++)
      A[i * n + j] = col[i];
  }
  return n;
}

#endif
