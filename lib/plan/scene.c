/* scene.c: planning a scene: validation, neighbour shells, search grid and scalar coefficients. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/cpu.h"
#include "core/num.h"
#include "kernel/kernel.h"
#include "kernel/lattice.h"
#include "plan/material.h"
#include "plan/params.h"
#include "plan/scene.h"
#include "plan/table.h"
#include "scheme/integrators.h"

/*
 * A scene is planned in two layers.  The geometry layer (kernel, dim, dx, h,
 * epsilon, density estimator) holds the shells j dx <= kappa h with W_j,
 * W'_j, W''_j, the viscous shell factors, the sums at theta = pi and at the
 * long-wave limit, in O(n); the kernel sums on the search grid, O(n ngrid) =
 * O(n^2), only the searches need, so the first search fills them.  The scalar layer (mass, rho0, K,
 * alpha, dt, form) turns those sums into r and s with three coefficients and costs O(1), so a map
 * that varies the stress state re-plans only the scalars.
 *
 * Units.  The analysis is invariant under a change of units, so a scene
 * computes in units of length 2^ea, mass 2^eb and time 2^ec: ea and eb put
 * dx and the mass in [1, 2), ec puts c/dx within a factor of about 4 of 1,
 * c the scheme's own sound speed (the Tait and polytropic c^2 is
 * x^(gamma + 1) times the linear EOS's K rho0 / rho^2, x = rho / rho0:
 * plan/material.h).
 * Powers of two make the change exact: every product, quotient, sum and
 * square root of the scaled data is the scaled result bit for bit (the
 * square roots take K rho0, whose unit exponent is even), so a scene in
 * ordinary units gets the answers it always got, and a scene at 1e110 or
 * 1e-120 gets the same verdict and scaled answers where the unscaled
 * intermediates (W'' ~ h^-3, s dt^2, ...) would over- or underflow.  An
 * answer is converted back on the way out and is SPHSTAB_EDOM (or NaN)
 * only when it is itself not representable.
 */

/* Search grid size: 32 points per period of the fastest term, cos(2 n theta). */
static size_t grid_size(size_t n) { return 32 * (n + 1); }

/* Allocate the arrays for n shells and the (empty) search grid of a fresh
 * scene; 0 on failure (what was allocated is released by release()). */
static int reserve(sphstab_scene *s, size_t n, int remedy)
{
  /* Four shell arrays, eight when a remedy needs the AS shells. */
  size_t ng = grid_size(n), cap = n > 0 ? n : 1, na = remedy ? 8 : 4;
  s->w = (double *)malloc(na * cap * sizeof *s->w);
  if (s->w == NULL)
    return 0;
  s->w1 = s->w + cap;
  s->w2 = s->w + 2 * cap;
  s->vis = s->w + 3 * cap;
  if (remedy) {
    s->wa = s->w + 4 * cap;
    s->wb = s->w + 5 * cap;
    s->waabs = s->w + 6 * cap;
    s->wbabs = s->w + 7 * cap;
  }
  s->cap = cap;
  s->grid = (sphstab__grid *)malloc(sizeof *s->grid + ng * sizeof(sphstab__sums));
  if (s->grid == NULL)
    return 0;
  if (pthread_mutex_init(&s->grid->lock, NULL) != 0) {
    free(s->grid);
    s->grid = NULL;
    return 0;
  }
  s->grid->ready = 0;
  s->grid->have_res = 0;
  s->gcap = ng;
  return 1;
}

/* s changed: its last search's answers are no longer its own. */
static void forget_search(sphstab_scene *s)
{
  if (s->grid != NULL)
    s->grid->have_res = 0;
}

/* The AS shells of the geometry of p (scene units): with f = W / W(dp),
 * W_AS = W^{n+1} / ((n + 1) W(dp)^n) has W_AS' = f^n W' (wb) and
 * W_AS'' = f^n W'' + n f^{n-1} W'^2 / W(dp) (wa), formed so, without the
 * 0/0 of W'^2 / W at the support edge (docs/theory.md); a shell
 * on the edge takes half the inner limits of W_AS's derivatives, as the
 * shells of W do (sphstab__shell_f), and a shell with W = 0 none.  Then
 * the remedy parts of the pi sums and of the long-wave limits (s1p, s1pa:
 * sum j W'_j and its scale). */
static void plan_remedy(sphstab_scene *s, const sphstab_params *p, double s1p, double s1pa)
{
  const sphstab_kernel *k = s->k;
  double eta = p->h / p->dx, c1 = k->norm[0] / p->h, f[3], wdp = 1.0, an = p->as_n;
  double lwk = 0, lwka = 0, s1ap = 0, s1apa = 0;
  int neighbour = p->density == SPHSTAB_DENSITY_NEIGHBOUR;
  size_t j;
  if (s->as_on) {
    sphstab__kernel_f(k, 1, (p->as_dp > 0.0 ? p->as_dp : p->dx) / p->h, f);
    wdp = c1 * f[0];
  }
  for (j = 1; j <= s->n; j++) {
    double q = sphstab__shell_q(k->kappa, eta, j, (double)j * p->dx / p->h);
    double half = q == k->kappa && !k->user ? 0.5 : 1.0, jj = (double)j * (double)j;
    double w = s->w[j - 1] / half, w1 = s->w1[j - 1] / half, w2 = s->w2[j - 1] / half;
    double fr = w / wdp, fn = 0.0, fn1 = 0.0;
    if (s->as_on && fr > 0.0) {
      fn1 = pow(fr, an - 1.0);
      fn = fn1 * fr;
    }
    s->wa[j - 1] = half * (fn * w2 + an * fn1 * (w1 * w1) / wdp);
    s->wb[j - 1] = half * (fn * w1);
    s->waabs[j - 1] = half * (fn * (fabs(w2) + s->w2floor) + an * fn1 * (w1 * w1) / wdp);
    s->wbabs[j - 1] = half * (fn * (fabs(w1) + s->w1floor));
    if (j % 2 == 1) {
      s->pi_sums.kas += 2.0 * s->wa[j - 1];
      s->pi_sums.kasabs += 2.0 * s->waabs[j - 1];
      s->pi_sums.xs += 2.0 * s->w[j - 1];
    }
    lwk += jj * s->wa[j - 1];
    lwka += jj * s->waabs[j - 1];
    s1ap += (double)j * s->wb[j - 1];
    s1apa += (double)j * s->wbabs[j - 1];
  }
  s->lw_kas = lwk;
  s->lw_kasabs = lwka;
  s->lw_pas = neighbour ? 2.0 * s1ap : 2.0 * s1p * s1ap;
  s->lw_pasabs = neighbour ? 2.0 * s1apa : 2.0 * s1pa * s1apa;
}

/* Shells, pi sums, long-wave limits and the grid for the geometry of p.
 * The arrays must have room (reserve). */
static void plan_geometry(sphstab_scene *s, const sphstab_params *p)
{
  const sphstab_kernel *k = s->k;
  double eta = p->h / p->dx, c1 = k->norm[0] / p->h, f[3];
  double lwk = 0, lwka = 0, s1p = 0, s1pa = 0, vabs = 0, kmax = 0, smax = 0;
  int neighbour = p->density == SPHSTAB_DENSITY_NEIGHBOUR;
  size_t j;

  s->n = sphstab__shell_count(k->kappa, eta);
  s->ztol = sphstab__zero_tol(s->n);
  /* Round-off floors of the shell values: a W'_j or W''_j that should be 0
   * (a shell on an inflection point) comes out as a few eps of the
   * function's largest value on the support, not of its own, which depends
   * on the compiler's contraction of a*b+c into fused multiply-adds: the
   * largest |f'| and |f''| over kernel/kernel.h's floor samples (of a
   * built-in kernel, from the two samples where they are). */
  {
    double m[2];
    sphstab__kernel_floors(k, 0, m);
    s->w1floor = m[0];
    s->w2floor = m[1];
  }
  s->w1floor *= c1 / p->h;
  s->w2floor *= c1 / (p->h * p->h);
  sphstab__kernel_f(k, 1, 0.0, f);
  s->w0 = c1 * f[0];
  memset(&s->pi_sums, 0, sizeof s->pi_sums);
  s->pi_sums.phi = 2.0; /* 1 - cos pi */
  for (j = 1; j <= s->n; j++) {
    double u = (double)j * p->dx, jj = (double)j * (double)j;
    sphstab__shell_f(k, sphstab__shell_q(k->kappa, eta, j, u / p->h), f);
    s->w[j - 1] = c1 * f[0];
    s->w1[j - 1] = c1 / p->h * f[1];
    s->w2[j - 1] = c1 / (p->h * p->h) * f[2];
    s->vis[j - 1] = p->h * u * s->w1[j - 1] / (u * u + p->epsilon * p->h * p->h);
    vabs += fabs(s->vis[j - 1]);
    kmax += 2.0 * (fabs(s->w2[j - 1]) + s->w2floor);
    smax += fabs(s->w1[j - 1]) + s->w1floor;
    if (j % 2 == 1) {
      /* 1 - cos(j pi) = 2 and cos(j pi) - 1 = -2 for odd j, 0 for even j. */
      s->pi_sums.kern += 2.0 * s->w2[j - 1];
      s->pi_sums.kabs += 2.0 * (fabs(s->w2[j - 1]) + s->w2floor);
      s->pi_sums.visc -= 2.0 * s->vis[j - 1];
    }
    /* (1 - cos j theta)/(1 - cos theta) -> j^2 and sin(j theta)/theta -> j. */
    lwk += jj * s->w2[j - 1];
    lwka += jj * (fabs(s->w2[j - 1]) + s->w2floor);
    s1p += (double)j * s->w1[j - 1];
    s1pa += (double)j * (fabs(s->w1[j - 1]) + s->w1floor);
  }
  {
    /* W(0) + 2 sum_j W_j, smallest terms first, for the summation density. */
    double sumw = 0.0;
    for (j = s->n; j > 0; j--)
      sumw += s->w[j - 1];
    s->wsum = s->w0 + 2.0 * sumw;
  }
  s->lw_kern = lwk;
  s->lw_kabs = lwka;
  s->vabs = vabs;
  s->kabs_max = kmax;
  s->s1abs_max = smax;
  /* P/(1 - cos theta): S1 sin(theta) ~ s1p theta^2, S1^2 ~ s1p^2 theta^2. */
  s->lw_press = neighbour ? 2.0 * s1p : 2.0 * s1p * s1p;
  s->lw_pabs = neighbour ? 2.0 * s1pa : 2.0 * s1pa * s1pa;

  if (s->as_on || s->xsph_on)
    plan_remedy(s, p, s1p, s1pa);
  /* The search grid's sums are filled on first use (sphstab__grid_sums). */
  s->ngrid = grid_size(s->n);
}

#define RHO_MIN 1e-75
#define RHO_MAX 1e75

/* The scalar layer: the unit exponents eb and ec (ea is the geometry's),
 * the parameters in scene units, and the coefficients.  Returns
 * SPHSTAB_EDOM if a derived quantity is not finite (parameters outside the
 * representable range even in scene units: a uniform density more than
 * 1e75 from m / dx^d, or c dt / dx below 1e-308); s is written only when
 * every check has passed. */
static int plan_scalars(sphstab_scene *s, const sphstab_params *p, double rho0, double bulk_modulus)
{
  sphstab__coefs co;
  double rho, m, dx, h, qr, qK, qdt;
  int ea = s->ea, eb = sphstab__ilogb(p->mass), ec, st;

  dx = sphstab__ldexp(p->dx, -ea);
  h = sphstab__ldexp(p->h, -ea);
  m = sphstab__ldexp(p->mass, -eb);
  if (p->density == SPHSTAB_DENSITY_NEIGHBOUR) {
    rho = m / dx;
  } else {
    /* Summation: rho = m (W(0) + sum over the lattice of W_j); continuity
     * starts from it. */
    rho = m * s->wsum;
  }
  /* rho^4 enters g: outside RHO_MIN..RHO_MAX (in scene units, where m/dx
   * is about 1) it would overflow or underflow and the coefficients would
   * be silently wrong. */
  if (!(rho > RHO_MIN && rho < RHO_MAX))
    return SPHSTAB_EDOM;
  st = sphstab__material_plan(s, p, eb, m, h, rho, rho0, bulk_modulus, &ec, &qr, &qK, &qdt, &co);
  if (st != SPHSTAB_OK)
    return st;
  s->q = *p;
  s->q.as_dp = sphstab__ldexp(p->as_dp, -ea);
  s->q.dx = dx;
  s->q.h = h;
  s->q.mass = m;
  s->eb = eb;
  s->rho = rho;
  s->visc_on = p->alpha > 0.0;
  s->it = sphstab__integrator_get(p->integrator);
  sphstab__material_store(s, ec, qr, qK, qdt, &co);
  return SPHSTAB_OK;
}

static int same_geometry(const sphstab_params *a, const sphstab_params *b)
{
  /* A solid's state and mode source differ from a fluid's. */
  if (sphstab__params_solid(a) != sphstab__params_solid(b))
    return 0;
  /* The remedies are geometry only as far as their shells are: whether
   * they are on, and the AS kernel's n and dp. */
  int as_a = a->as_epsilon > 0.0 || a->as_epsilon_c > 0.0;
  int as_b = b->as_epsilon > 0.0 || b->as_epsilon_c > 0.0;
  return a->kernel == b->kernel && a->dim == b->dim && a->dx == b->dx && a->h == b->h &&
         a->epsilon == b->epsilon && a->density == b->density && a->lattice == b->lattice &&
         as_a == as_b && (!as_a || (a->as_n == b->as_n && a->as_dp == b->as_dp)) &&
         (a->xsph_epsilon > 0.0) == (b->xsph_epsilon > 0.0);
}

/* Release what a plan owns. */
static void release(sphstab_scene *s)
{
  free(s->w);
  if (s->grid != NULL) {
    pthread_mutex_destroy(&s->grid->lock);
    free(s->grid);
  }
  sphstab__nd_free(s->nd);
}

/* The mode sources (analysis/source.h) by the dimensions they apply to
 * (bit d), in order of preference: the first that applies serves the
 * scene, chosen here once.  The 1D shell recurrence is the chain's fast
 * path; the neighbour table serves every lattice. */
static const unsigned source_dims[SPHSTAB__SOURCE_COUNT] = {
    [SPHSTAB__SOURCE_SHELLS] = 1u << 1,
    [SPHSTAB__SOURCE_TABLE] = (1u << 1) | (1u << 2) | (1u << 3),
};

static int source_for(const sphstab_params *q, int force_table)
{
  /* The elastic solid is the neighbour table's (its tensor stress block);
   * the shells' recurrence serves the fluid chain. */
  int i = force_table || sphstab__params_solid(q) ? SPHSTAB__SOURCE_TABLE : 0;
  while (i < SPHSTAB__SOURCE_COUNT - 1 && !(source_dims[i] & (1u << q->dim)))
    i++;
  return i;
}

/* The neighbour table of tmp (its q planned): share's when share has one
 * of the same geometry (read-only, the zone grid with it, planned once
 * whichever of the two searches first), else a table of its own. */
static int plan_table(sphstab_scene *tmp, const sphstab_scene *share)
{
  if (share == NULL || share->nd == NULL || share->source != tmp->source ||
      !same_geometry(&tmp->p, &share->p))
    return sphstab__nd_plan(tmp, &tmp->q);
  /* What sphstab__nd_plan writes into the scene beside its table. */
  tmp->nd = sphstab__nd_ref(share->nd);
  if (tmp->p.dim > 1) {
    tmp->wsum = tmp->nd->wsum;
    tmp->w0 = tmp->nd->w0;
  }
  return SPHSTAB_OK;
}

/* s re-planned for the state (rho0, K) and p's dt, p's other fields
 * those of s->p: sphstab_params_check's rules for the three (no other
 * rule reads them), then the material layer alone (the lengths, the mass
 * and the uniform density stand), the operations plan_scalars does on the
 * same geometry, so the same bits.  s is written only once every check
 * has passed. */
static int set_state(sphstab_scene *s, const sphstab_params *p, double rho0, double bulk_modulus)
{
  sphstab__coefs co;
  double qr, qK, qdt;
  int ec, st;
  if (!sphstab__positive(rho0) || !sphstab__positive(bulk_modulus) || !sphstab__positive(p->dt))
    return SPHSTAB_EDOM;
  st = sphstab__material_plan(s, p, s->eb, s->q.mass, s->q.h, s->rho, rho0, bulk_modulus, &ec, &qr,
                              &qK, &qdt, &co);
  if (st != SPHSTAB_OK)
    return st;
  sphstab__material_store(s, ec, qr, qK, qdt, &co);
  s->p.rho0 = rho0;
  s->p.bulk_modulus = bulk_modulus;
  s->p.dt = p->dt;
  forget_search(s);
  return SPHSTAB_OK;
}

/* Plan s for p (fresh: s is not yet a scene, its bytes are not read, and
 * p was checked by alloc).  On failure s keeps its previous plan when it
 * had one.
 * Every 1D scene plans its shells (the scalar layer's range checks read
 * their sums) and the theta grid, filled on first use; the neighbour
 * table's source plans the table (plan/table.c), and its zone grid on
 * first use, or shares share's (NULL: none) when it has the geometry. */
static int plan(sphstab_scene *s, const sphstab_params *p, int fresh, int force_table,
                const sphstab_scene *share)
{
  sphstab_params q;
  sphstab_scene tmp;
  int st = sphstab__params_import(p, &q); /* (fresh: checked, it succeeds) */
  if (st == SPHSTAB_OK) {
    if (q.kernel == NULL)
      q.kernel = sphstab__kernel_default();
    q.lattice = sphstab__lattice_resolve(&q);
    q.density = sphstab__density_resolve(&q);
  }
  if (!fresh) {
    /* A new state or dt alone (a strain map's cell, a dt scan): the
     * material layer, and no field but those three checked again. */
    if (st == SPHSTAB_OK && sphstab__params_state_only(&q, &s->p))
      return set_state(s, &q, q.rho0, q.bulk_modulus);
    if ((st = sphstab_params_check(p)) != SPHSTAB_OK)
      return st;
  }
  if (!fresh && same_geometry(&q, &s->p)) {
    /* plan_scalars writes the scene only once every check has passed. */
    st = plan_scalars(s, &q, q.rho0, q.bulk_modulus);
    if (st == SPHSTAB_OK) {
      s->p = q;
      forget_search(s);
    }
    return st;
  }
  /* New geometry: plan into a scratch scene so that a failure leaves s as
   * it was; the scratch shares nothing with s. */
  memset(&tmp, 0, sizeof tmp);
  tmp.threads = fresh ? 1 : s->threads;
  tmp.lanes = fresh ? sphstab__cpu_lanes() : s->lanes;
  tmp.k = q.kernel;
  tmp.force_table = force_table;
  tmp.source = source_for(&q, force_table);
  tmp.solid = sphstab__params_solid(&q);
  tmp.ns = tmp.solid ? sphstab__solid_ns(q.dim) : 0;
  tmp.as_on = q.as_epsilon > 0.0 || q.as_epsilon_c > 0.0;
  tmp.xsph_on = q.xsph_epsilon > 0.0;
  tmp.remedy = tmp.as_on || tmp.xsph_on;
  if (!reserve(&tmp, q.dim == 1 ? sphstab__shell_count(tmp.k->kappa, q.h / q.dx) : 0, tmp.remedy)) {
    release(&tmp);
    return SPHSTAB_ENOMEM;
  }
  tmp.p = q;
  /* Lengths in units of 2^ea, dx in [1, 2). */
  tmp.ea = ilogb(q.dx);
  tmp.q = q;
  tmp.q.dx = ldexp(q.dx, -tmp.ea);
  tmp.q.h = ldexp(q.h, -tmp.ea);
  tmp.q.as_dp = ldexp(q.as_dp, -tmp.ea);
  if (q.dim == 1)
    plan_geometry(&tmp, &tmp.q);
  if (tmp.source == SPHSTAB__SOURCE_TABLE && (st = plan_table(&tmp, share)) != SPHSTAB_OK) {
    release(&tmp);
    return st;
  }
  st = plan_scalars(&tmp, &q, q.rho0, q.bulk_modulus);
  if (st != SPHSTAB_OK) {
    release(&tmp);
    return st;
  }
  if (!fresh)
    release(s);
  *s = tmp;
  return SPHSTAB_OK;
}

static sphstab_scene *alloc(const sphstab_params *p, int *status, int force_table,
                            const sphstab_scene *share)
{
  sphstab_scene *s;
  int st = sphstab_params_check(p);
  if (st == SPHSTAB_OK) {
    /* (Not cleared: a fresh plan writes the whole scene, or nothing.) */
    s = (sphstab_scene *)malloc(sizeof *s);
    if (s == NULL) {
      st = SPHSTAB_ENOMEM;
    } else {
      st = plan(s, p, 1, force_table, share);
      if (st != SPHSTAB_OK) {
        free(s);
        s = NULL;
      }
    }
  } else {
    s = NULL;
  }
  if (status)
    *status = st;
  return s;
}

sphstab_scene *sphstab_scene_alloc(const sphstab_params *p, int *status)
{
  return alloc(p, status, 0, NULL);
}

sphstab_scene *sphstab__scene_alloc_generic(const sphstab_params *p, int *status)
{
  return alloc(p, status, 1, NULL);
}

sphstab_scene *sphstab__scene_alloc_shared(const sphstab_params *p, const sphstab_scene *geometry,
                                           int *status)
{
  return alloc(p, status, geometry != NULL ? geometry->force_table : 0, geometry);
}

int sphstab__scene_shares(const sphstab_scene *a, const sphstab_scene *b)
{
  return a->nd != NULL && a->nd == b->nd;
}

void sphstab_scene_free(sphstab_scene *s)
{
  if (s == NULL)
    return;
  release(s);
  free(s);
}

int sphstab_scene_set_params(sphstab_scene *s, const sphstab_params *p)
{
  if (s == NULL || p == NULL)
    return SPHSTAB_EINVAL;
  return plan(s, p, 0, s->force_table, NULL);
}

int sphstab_scene_set_threads(sphstab_scene *s, int threads)
{
  if (s == NULL)
    return SPHSTAB_EINVAL;
  if (threads < 0)
    return SPHSTAB_EDOM;
  s->threads = threads;
  forget_search(s); /* (the same answers on any number of threads, but searched again) */
  return SPHSTAB_OK;
}

int sphstab_scene_threads(const sphstab_scene *s) { return s ? s->threads : -1; }

int sphstab__scene_set_lanes(sphstab_scene *s, int lanes)
{
  if (lanes < 0 || lanes >= SPHSTAB__LANES_COUNT)
    return SPHSTAB_EINVAL;
  if (lanes > sphstab__cpu_lanes())
    return SPHSTAB_ENOTSUP;
  s->lanes = lanes;
  forget_search(s);
  return SPHSTAB_OK;
}

int sphstab_scene_set_material(sphstab_scene *s, double rho0, double bulk_modulus)
{
  if (s == NULL)
    return SPHSTAB_EINVAL;
  return sphstab__set_material(s, rho0, bulk_modulus);
}

int sphstab__set_material(sphstab_scene *s, double rho0, double bulk_modulus)
{
  return set_state(s, &s->p, rho0, bulk_modulus);
}

int sphstab__set_dt(sphstab_scene *s, double dt)
{
  /* sphstab_params_check's rule for dt, then the scalar plan's own
   * (sphstab__material_plan: dt in scene units a normal double); the
   * coefficients do not depend on dt, so this is what a set_params with
   * only dt changed would store, bit for bit. */
  double qdt;
  if (!sphstab__positive(dt))
    return SPHSTAB_EDOM;
  qdt = sphstab__ldexp(dt, -s->ec);
  if (!sphstab__normal(qdt))
    return SPHSTAB_EDOM;
  s->p.dt = dt;
  s->q.dt = qdt;
  forget_search(s);
  return SPHSTAB_OK;
}

int sphstab_scene_get_params_size(const sphstab_scene *s, sphstab_params *p, size_t size)
{
  if (s == NULL)
    return SPHSTAB_EINVAL;
  return sphstab__params_export(&s->p, p, size);
}

/* The function behind the header's macro, for bindings. */
int(sphstab_scene_get_params)(const sphstab_scene *s, sphstab_params *p)
{
  return sphstab_scene_get_params_size(s, p, sizeof *p);
}

/* A scene quantity x with unit exponent e in the caller's units, or NaN
 * when it is not representable. */
static double out(double x, int e)
{
  double y;
  return sphstab__unscale(x, e, &y) == SPHSTAB_OK ? y : SPHSTAB__NAN;
}

double sphstab_scene_density(const sphstab_scene *s)
{
  return s ? out(s->rho, SPHSTAB__E_DENSITY(s)) : SPHSTAB__NAN;
}

double sphstab_scene_stress(const sphstab_scene *s)
{
  return s ? out(s->T, SPHSTAB__E_STRESS(s)) : SPHSTAB__NAN;
}

double sphstab_scene_sound_speed(const sphstab_scene *s)
{
  return s ? out(s->c, SPHSTAB__E_SPEED(s)) : SPHSTAB__NAN;
}

size_t sphstab_scene_shells(const sphstab_scene *s)
{
  if (s == NULL)
    return 0;
  return s->p.dim == 1 ? s->n : 2 * s->nd->nnb;
}

size_t sphstab_scene_dim(const sphstab_scene *s) { return s ? (size_t)s->p.dim : 0; }

size_t sphstab_scene_order(const sphstab_scene *s)
{
  if (s == NULL)
    return 0;
  return sphstab__scheme_order(s->it, (size_t)s->p.dim, s->p.density == SPHSTAB_DENSITY_CONTINUITY,
                               (size_t)s->ns);
}

sphstab_lattice sphstab_scene_lattice(const sphstab_scene *s)
{
  return s ? s->p.lattice : SPHSTAB_LATTICE_DEFAULT;
}
