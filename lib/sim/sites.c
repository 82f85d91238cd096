/* sites.c: the integrator's box in every dimension: the lattice sites, their exact half-cell coordinates and the uniform state of the estimator. */
#include <math.h>
#include <stdlib.h>

#include "core/array.h"
#include "core/num.h"
#include "kernel/kernel.h"
#include "kernel/lattice.h"
#include "sim/sim.h"

/*
 * The box is n conventional cells of the lattice per side (lib/kernel/
 * lattice.h: edges and basis in units of dx; the chain's cell is one dx
 * with one particle), the particle I of cell c and basis b at the site
 * X_I = (c_a cell_a + basis_ba) dx.  Every basis position is 0 or half an
 * edge, so X_Ia / box_a = g_Ia / (2n) with the integer g: the wave phases
 * of fields.c are exact in integers.
 *
 * The uniform state: rho_bar = m/dx for the neighbour density (1D), else
 * m (W(0) + sum over the infinite lattice of W(|x_j|)), a neighbour on the
 * support edge counted with half its inner limit (the analysis' rule); on
 * the chain from the same shell sums as the analysis' scene, outermost
 * first, so that the two agree to the last bit.  Both are formed in the
 * force pass's units (sim.h): lengths 2^ea and masses 2^eb with dx and the
 * mass in [1, 2), times 2^ec with c / dx near 1 (the scene's rule,
 * core/num.h, with the EOS's excess: scheme/eos.h), and converted.
 */

/* Lattice neighbours per particle (within the reach) beyond which the
 * integrator refuses a scene: about h/dx = 40 in 3D, far beyond any use and
 * far below a list that would not fit in memory. */
#define MAX_NEIGHBOURS 1048576.0

int sphstab__sim_place(sphstab_sim *sim)
{
  const sphstab__lattice *L = sphstab__lattice_get(sim->p.lattice);
  size_t d = sim->dim, ncell = 1, b, a, M;
  if (L == NULL || (size_t)L->dim != d)
    return SPHSTAB_EINVAL;
  for (a = 0; a < d; a++) {
    sim->box[a] = (double)sim->n * L->cell[a] * sim->p.dx;
    if (!sphstab__mul_size(ncell, sim->n, &ncell))
      return SPHSTAB_ENOMEM;
  }
  if (!sphstab__mul_size(ncell, L->nbasis, &sim->count) || !sphstab__mul_size(sim->count, d, &M) ||
      M > (size_t)-1 / (16 * sizeof(double)))
    return SPHSTAB_ENOMEM;
  for (b = 0; b < L->nbasis; b++)
    for (a = 0; a < d; a++) {
      double t = 2.0 * L->basis[b][a] / L->cell[a];
      if (fabs(t - (t < 0.5 ? 0.0 : 1.0)) > 1e-12)
        return SPHSTAB_ENOTSUP;
    }
  return SPHSTAB_OK;
}

void sphstab__sim_sites(sphstab_sim *sim)
{
  const sphstab__lattice *L = sphstab__lattice_get(sim->p.lattice);
  size_t d = sim->dim, n = sim->n, c, b, a;
  for (c = 0; c < sim->count / L->nbasis; c++) {
    size_t rest = c, ci[3] = {0, 0, 0};
    for (a = 0; a < d; a++) {
      ci[a] = rest % n;
      rest /= n;
    }
    for (b = 0; b < L->nbasis; b++) {
      size_t I = c * L->nbasis + b;
      for (a = 0; a < d; a++) {
        sim->X[I * d + a] = ((double)ci[a] * L->cell[a] + L->basis[b][a]) * sim->p.dx;
        sim->g[I * d + a] = 2 * ci[a] + (2.0 * L->basis[b][a] / L->cell[a] < 0.5 ? 0 : 1);
      }
    }
  }
}

/* The held particles of a body that is not periodic: in 1D the nsh + 1
 * particles within one support of each end (nsh shells j dx <= kappa h);
 * in 2D/3D the layer of every site within one support of a face of the
 * body's bounding box (X_a - min_a or max_a - X_a at most kappa h, to
 * SPHSTAB__EDGE_TOL), so that every free particle has its whole support
 * inside the body and the body at rest is the uniform state. */
void sphstab__sim_hold(sphstab_sim *sim)
{
  size_t i, a, d = sim->dim, N = sim->count;
  double lo[3], hi[3], kh = sim->kh * (1.0 + SPHSTAB__EDGE_TOL);
  sim->nhold = 0;
  if (sim->periodic)
    return;
  if (d == 1) {
    size_t nsh = sphstab__shell_count(sim->k->kappa, sim->p.h / sim->p.dx) + 1;
    for (i = 0; i < N; i++)
      sim->held[i] = i < nsh || i + nsh >= N;
    sim->nhold = 2 * nsh;
    return;
  }
  for (a = 0; a < d; a++) {
    lo[a] = HUGE_VAL;
    hi[a] = -HUGE_VAL;
    for (i = 0; i < N; i++) {
      lo[a] = fmin(lo[a], sim->X[i * d + a]);
      hi[a] = fmax(hi[a], sim->X[i * d + a]);
    }
  }
  for (i = 0; i < N; i++) {
    int h = 0;
    for (a = 0; a < d; a++)
      h |= sim->X[i * d + a] - lo[a] <= kh || hi[a] - sim->X[i * d + a] <= kh;
    sim->held[i] = (unsigned char)h;
    sim->nhold += (size_t)h;
  }
}

/* W at distance r in the simulation's dimension, a neighbour on the support
 * edge (q within SPHSTAB__EDGE_TOL of kappa, the analysis' rule) with half
 * its inner limit, as the 1D shells (it matters only for the truncated
 * Gaussian and, through f'', the quadratic). */
static double w_lattice(const sphstab_sim *sim, double r)
{
  double f[3], q = r / sim->q.h;
  int d = (int)sim->dim;
  if (fabs(q - sim->k->kappa) <= SPHSTAB__EDGE_TOL * sim->k->kappa && !sim->k->user) {
    sim->k->fn[d - 1](sim->k, sim->k->kappa, f);
    return 0.5 * sim->wnorm * f[0];
  }
  sphstab__kernel_f(sim->k, d, q, f);
  return sim->wnorm * f[0];
}

/* The lattice sum of W over x_j != 0 in 2D/3D, from one pass in coefficient
 * order (every term of one sign and at most MAX_NEIGHBOURS of them, so the
 * relative rounding stays below 1e-12 whatever the order): the coefficient
 * range |c_i| <= |b_i| reach / (2 pi) + 1 holds every lattice vector within
 * the reach (c_i = b_i.x / 2 pi).  The vectors within the reach (in dx)
 * are counted into *nneigh; EDOM when their volume estimate is absurd. */
static int lattice_sum(const sphstab_sim *sim, const sphstab__lattice *L, double reach, double *sum,
                       double *nneigh)
{
  double b[3][3], est = 1.0;
  long cmax[3] = {0, 0, 0}, c[3];
  size_t d = sim->dim, a, cnt = 0;
  sphstab__lattice_reciprocal(L, b);
  for (a = 0; a < d; a++) {
    double bn = sqrt(b[a][0] * b[a][0] + b[a][1] * b[a][1] + b[a][2] * b[a][2]);
    cmax[a] = (long)(bn * reach / (2.0 * SPHSTAB__PI)) + 1;
    est *= 2.0 * reach;
  }
  if (!(est / L->vcell <= MAX_NEIGHBOURS))
    return SPHSTAB_EDOM;
  *sum = 0.0;
  for (c[0] = -cmax[0]; c[0] <= cmax[0]; c[0]++)
    for (c[1] = -cmax[1]; c[1] <= cmax[1]; c[1]++)
      for (c[2] = -cmax[2]; c[2] <= cmax[2]; c[2]++) {
        double x[3] = {0, 0, 0}, r2 = 0.0, r;
        size_t i;
        if (c[0] == 0 && c[1] == 0 && c[2] == 0)
          continue;
        for (i = 0; i < d; i++)
          for (a = 0; a < d; a++)
            x[a] += (double)c[i] * L->prim[i][a];
        for (a = 0; a < d; a++)
          r2 += x[a] * x[a];
        r = sqrt(r2);
        if (r < reach)
          cnt++;
        *sum += w_lattice(sim, r * sim->q.dx);
      }
  *nneigh = (double)cnt;
  return SPHSTAB_OK;
}

/* The chain's shell sum 2 sum_j W(j dx), outermost first (the scene's). */
static double shell_sum(const sphstab_sim *sim, double *nneigh)
{
  const sphstab_params *P = &sim->q;
  double f[3], sumw = 0.0;
  size_t j, nsh = sphstab__shell_count(sim->k->kappa, P->h / P->dx);
  for (j = nsh; j > 0; j--) {
    sphstab__shell_f(sim->k,
                     sphstab__shell_q(sim->k->kappa, P->h / P->dx, j, (double)j * P->dx / P->h), f);
    sumw += sim->wnorm * f[0];
  }
  *nneigh = 2.0 * (double)(nsh + 1); /* the reach adds at most a shell */
  return 2.0 * sumw;
}

/* The pass's units of p (sim.h), the ones that do not need the uniform
 * density: ea, eb and p's lengths and mass in them. */
static void units_of_length_mass(sphstab_sim *sim)
{
  const sphstab_params *p = &sim->p;
  sim->ea = ilogb(p->dx);
  sim->eb = ilogb(p->mass);
  sim->q = *p;
  sim->q.dx = ldexp(p->dx, -sim->ea);
  sim->q.h = ldexp(p->h, -sim->ea);
  sim->q.as_dp = ldexp(p->as_dp, -sim->ea);
  sim->q.mass = ldexp(p->mass, -sim->eb);
}

/* The time unit from the uniform density rhos (the pass's units), and the
 * material in the units: EDOM when a scaled input is not a normal double
 * (the background pressure: when it overflows; below the unit it stays
 * the subnormal it becomes, as in a scene) or a unit's factor is not. */
static int units_of_time(sphstab_sim *sim, double rhos)
{
  const sphstab_params *p = &sim->p;
  int d = (int)sim->dim, ea = sim->ea, eb = sim->eb, es, i, solid_ok = 1;
  double rho0 = sphstab__ldexp(p->rho0, d * ea - eb);
  sim->ec = sphstab__unit_ec(ea, eb, d, p->rho0, p->bulk_modulus,
                             sphstab__normal(rho0) ? sphstab__eos_unit_excess(p, rhos, rho0) : 0);
  es = eb + (2 - d) * ea - 2 * sim->ec; /* a stress */
  sim->q.rho0 = rho0;
  sim->q.bulk_modulus = sphstab__ldexp(p->bulk_modulus, -es);
  sim->q.background_pressure = sphstab__ldexp(p->background_pressure, -es);
  /* The solid's moduli and prestress are stresses, too (subnormal below
   * the unit, as the background pressure). */
  sim->es = es;
  sim->q.shear_modulus = sphstab__ldexp(p->shear_modulus, -es);
  for (i = 0; i < 9; i++) {
    sim->q.deviatoric_prestress[i] = sphstab__ldexp(p->deviatoric_prestress[i], -es);
    solid_ok &= sphstab__finite(sim->q.deviatoric_prestress[i]);
  }
  sim->xs = sphstab__ldexp(1.0, -ea);
  sim->us = sphstab__ldexp(1.0, sim->ec - ea);
  if (!sphstab__normal(sim->q.rho0) || !sphstab__normal(sim->q.bulk_modulus) ||
      !sphstab__finite(sim->q.background_pressure) || !sphstab__finite(sim->q.shear_modulus) ||
      !solid_ok || !sphstab__normal(sim->xs) ||
      !sphstab__normal(sim->us))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}

int sphstab__sim_uniform(sphstab_sim *sim, double *nneigh)
{
  const sphstab__lattice *L = sphstab__lattice_get(sim->p.lattice);
  double f[3], sum = 0.0, reach = (sim->kh + sim->skin) / sim->p.dx;
  int d = (int)sim->dim, st;
  units_of_length_mass(sim);
  sim->wnorm = sim->k->norm[d - 1] / pow(sim->q.h, (double)d);
  sim->gnorm = sim->wnorm / sim->q.h;
  if (!sphstab__positive(sim->wnorm))
    return SPHSTAB_EDOM;
  if (d == 1)
    sum = shell_sum(sim, nneigh);
  else if ((st = lattice_sum(sim, L, reach, &sum, nneigh)) != SPHSTAB_OK)
    return st;
  sphstab__kernel_f(sim->k, d, 0.0, f);
  sim->w0 = sim->wnorm * f[0];
  sim->rhos_bar = sim->p.density == SPHSTAB_DENSITY_NEIGHBOUR ? sim->q.mass / sim->q.dx
                                                              : sim->q.mass * (sim->w0 + sum);
  if (!sphstab__positive(sim->rhos_bar) || (st = units_of_time(sim, sim->rhos_bar)) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  sphstab__sim_stress(sim, sim->rhos_bar, &sim->cs_bar);
  sim->rho_bar = sphstab__ldexp(sim->rhos_bar, sim->eb - d * sim->ea);
  sim->c_bar = sphstab__ldexp(sim->cs_bar, sim->ea - sim->ec);
  if (!sphstab__finite(sim->cs_bar) || !sphstab__normal(sim->rho_bar) ||
      !sphstab__finite(sim->c_bar))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}
