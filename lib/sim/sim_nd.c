/* sim_nd.c: the integrator in 2D and 3D: periodic lattice boxes, a cell list with skin, the scheme of docs/theory.md term for term. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/array.h"
#include "core/num.h"
#include "kernel/kernel.h"
#include "kernel/lattice.h"
#include "sim/sim.h"

/*
 * The scheme (docs/theory.md section 8), with x_IJ = x_I - x_J here (so that
 * grad_I W = W'(r) x_IJ / r):
 *
 *   a_I = sum_J m F_IJ grad_I W,  F_IJ of the form as in 1D,
 *   Q_IJ = alpha rho_IJ c_IJ h (v_I - v_J).x_IJ / (r^2 + eps h^2)
 *          (pair means of rho and c; the paper form freezes rho c),
 *   summation: rho_I = m sum_J W(r_IJ), J = I included,
 *   continuity: d rho_I / dt = sum_J m (v_I - v_J).grad_I W, stored as the
 *   deviation drho = rho - rho_bar,
 *   leapfrog v^{n+1/2} = v^{n-1/2} + dt a^n, x^{n+1} = x^n + dt v^{n+1/2};
 * and the schemes as in 1D (sim.c): the artificial stress
 * (R_I + R_J) f_IJ^n in F_IJ with f = W(r)/W(dp) of the d-dimensional
 * kernel, XSPH in the drift, the equations of state, KDK and PEC (the time
 * integrators are sim.c's, for every dimension; this file gives them the
 * force pass and the rates).
 *
 * Box: n conventional cells of the lattice per side (lib/kernel/lattice.h: edges
 * and basis in units of dx), periodic.  Particle I sits at its site X_I
 * plus its displacement xi_I; a pair's vector is d0 + (xi_I - xi_J), where
 * d0 is the minimum image of X_I - X_J chosen at the list build from the
 * full positions and kept until the next build, so that 1e-10 dx
 * perturbations keep their digits.  The box must hold the reach
 * kappa h + skin less than half of every edge: then each pair within the
 * reach has exactly one image, and a particle never meets its own.
 *
 * Neighbours: particles are binned by wrapped position into nc[a] >=
 * 2 cells per axis, each at least kappa h + skin wide; the pairs closer
 * than the reach come from the 3^dim (fewer when nc[a] = 2) neighbouring
 * cells; the list stays exact until a particle has moved skin/2 from its
 * position at the build.  Building and stepping are O(count) for fixed
 * h/dx.
 */

#define SKIN 0.25 /* in units of dx, as in 1D */
/* Lattice neighbours per particle (within the reach) beyond which the
 * integrator refuses a scene: about h/dx = 40 in 3D, far beyond any use and
 * far below a list that would not fit in memory. */
#define MAX_NEIGHBOURS 1048576.0

static size_t dimof(const sphstab_sim *sim) { return sim->dim; }

/* The private entry points are declared in sim.h. */

/* W of the d-dimensional kernel at distance r, counting a neighbour on the
 * support edge (q within SPHSTAB__EDGE_TOL of kappa, the analysis' rule)
 * with half its inner limit, as the 1D shells do (it matters only for the
 * truncated Gaussian). */
static double w_lattice(const sphstab_sim *sim, double r)
{
  double f[3], q = r / sim->p.h;
  int d = (int)sim->dim;
  if (fabs(q - sim->k->kappa) <= SPHSTAB__EDGE_TOL * sim->k->kappa && !sim->k->user) {
    sim->k->fn[d - 1](sim->k, sim->k->kappa, f);
    return 0.5 * sim->wnorm * f[0];
  }
  sphstab__kernel_f(sim->k, d, q, f);
  return sim->wnorm * f[0];
}

/* The uniform state: rho_bar = m (W(0) + sum over the infinite lattice of
 * W(|x_j|)), x_j = sum_i c_i a_i != 0, summed from the outermost
 * neighbours in (smallest terms first); c_bar = sqrt(K rho0) / rho_bar.
 * The coefficient range |c_i| <= |b_i| kappa h / (2 pi) + 1 holds every
 * lattice vector within the support (c_i = b_i.x / 2 pi).  *nneigh is the
 * number of lattice vectors within the reach, for the pair list's size. */
static int uniform_state(sphstab_sim *sim, const sphstab__lattice *L, double *nneigh)
{
  double b[3][3], reach = (sim->k->kappa * sim->p.h + SKIN * sim->p.dx) / sim->p.dx, sum = 0.0;
  double f[3], est = 1.0;
  long cmax[3] = {0, 0, 0}, c[3];
  size_t d = dimof(sim), a, cnt = 0;
  sphstab__lattice_reciprocal(L, b);
  for (a = 0; a < 3; a++) {
    if (a < d) {
      double bn = sqrt(b[a][0] * b[a][0] + b[a][1] * b[a][1] + b[a][2] * b[a][2]);
      cmax[a] = (long)(bn * reach / (2.0 * SPHSTAB__PI)) + 1;
    }
  }
  /* The volume estimate first: a scene whose neighbour count would be
   * absurd is refused before any enumeration. */
  for (a = 0; a < d; a++)
    est *= 2.0 * reach;
  if (!(est / L->vcell <= MAX_NEIGHBOURS))
    return SPHSTAB_EDOM;
  /* One pass in coefficient order: the terms are of one sign (W >= 0 on
   * every table kernel) and at most MAX_NEIGHBOURS, so the relative
   * rounding of the sum stays below 1e-12 whatever the order. */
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
        sum += w_lattice(sim, r * sim->p.dx);
      }
  sphstab__kernel_f(sim->k, (int)d, 0.0, f);
  sim->w0 = sim->wnorm * f[0];
  sim->rho_bar = sim->p.mass * (sim->w0 + sum);
  sim->c_bar = sphstab__sim_sound(&sim->p, sim->rho_bar);
  *nneigh = (double)cnt;
  return SPHSTAB_OK;
}

/* Sites X (count x dim) and their half-cell coordinates g: cell c, basis b
 * at (c_a cell_a + basis_ba) dx; the basis positions are 0 or half an edge
 * on every lattice of the table (checked: ENOTSUP otherwise, so that the
 * exact wave phases of sim_measure.c hold). */
static int make_sites(sphstab_sim *sim, const sphstab__lattice *L)
{
  size_t d = dimof(sim), n = sim->n, ncell = sim->count / L->nbasis, c, b, a;
  long half[4][3];
  for (b = 0; b < L->nbasis; b++)
    for (a = 0; a < d; a++) {
      double t = 2.0 * L->basis[b][a] / L->cell[a];
      half[b][a] = t < 0.5 ? 0 : 1;
      if (fabs(t - (double)half[b][a]) > 1e-12)
        return SPHSTAB_ENOTSUP;
    }
  for (c = 0; c < ncell; c++) {
    size_t rest = c, ci[3] = {0, 0, 0};
    for (a = 0; a < d; a++) {
      ci[a] = rest % n;
      rest /= n;
    }
    for (b = 0; b < L->nbasis; b++) {
      size_t I = c * L->nbasis + b;
      for (a = 0; a < d; a++) {
        sim->X[I * d + a] = ((double)ci[a] * L->cell[a] + L->basis[b][a]) * sim->p.dx;
        sim->g[I * d + a] = 2 * ci[a] + (size_t)half[b][a];
      }
    }
  }
  return SPHSTAB_OK;
}

/* Grow the pair list (and its gradients and kernel values) to hold pair
 * np; ENOMEM (list marked invalid) if it cannot. */
static int pair_room(sphstab_sim *sim, size_t np)
{
  size_t cap, d = dimof(sim);
  sphstab__pair_nd *q;
  double *gr;
  if (np < sim->pcap)
    return SPHSTAB_OK;
  if (sim->pcap > ((size_t)-1 / (sizeof *q + (d + 1) * sizeof *gr) - 16) / 2) {
    sim->invalid = 1;
    return SPHSTAB_ENOMEM;
  }
  cap = 2 * sim->pcap + 16;
  q = (sphstab__pair_nd *)realloc(sim->pnd, cap * sizeof *q);
  if (q != NULL)
    sim->pnd = q;
  gr = q ? (double *)realloc(sim->gnd, cap * d * sizeof *gr) : NULL;
  if (gr != NULL)
    sim->gnd = gr;
  gr = gr ? (double *)realloc(sim->pw, cap * sizeof *gr) : NULL;
  if (gr == NULL) {
    sim->invalid = 1;
    return SPHSTAB_ENOMEM;
  }
  sim->pw = gr;
  sim->pcap = cap;
  return SPHSTAB_OK;
}

/* The cell of particle I by its wrapped position. */
static size_t cell_of(const sphstab_sim *sim, size_t I)
{
  size_t d = dimof(sim), a, cell = 0, stride = 1;
  for (a = 0; a < d; a++) {
    double x = sim->X[I * d + a] + sim->xi[I * d + a], Lb = sim->box[a], w, t;
    size_t ia;
    w = x - Lb * floor(x / Lb); /* in [0, Lb] (Lb itself by rounding) */
    t = w / Lb * (double)sim->nc[a];
    ia = t >= (double)sim->nc[a] ? sim->nc[a] - 1 : t > 0.0 ? (size_t)t : 0;
    cell += ia * stride;
    stride *= sim->nc[a];
  }
  return cell;
}

/* The pairs (I, J > I) between particle I and the members of cell c. */
static int pairs_with_cell(sphstab_sim *sim, size_t I, size_t c, size_t *np)
{
  size_t d = dimof(sim), k, a;
  double reach = sim->k->kappa * sim->p.h + sim->skin, reach2 = reach * reach;
  for (k = sim->cstart[c]; k < sim->cstart[c + 1]; k++) {
    size_t J = sim->cidx[k];
    double d0[3] = {0, 0, 0}, r2 = 0.0;
    if (J <= I)
      continue;
    for (a = 0; a < d; a++) {
      double s = sim->X[I * d + a] - sim->X[J * d + a];
      double full = s + (sim->xi[I * d + a] - sim->xi[J * d + a]);
      d0[a] = s - sim->box[a] * nearbyint(full / sim->box[a]);
      full = d0[a] + (sim->xi[I * d + a] - sim->xi[J * d + a]);
      r2 += full * full;
    }
    if (!(r2 < reach2))
      continue;
    if (pair_room(sim, *np) != SPHSTAB_OK)
      return SPHSTAB_ENOMEM;
    sim->pnd[*np].i = I;
    sim->pnd[*np].j = J;
    for (a = 0; a < 3; a++)
      sim->pnd[*np].d0[a] = d0[a];
    (*np)++;
  }
  return SPHSTAB_OK;
}

/* Offsets of the neighbouring cells along one axis: -1, 0, 1, or 0, 1
 * when there are only 2 cells (where -1 and 1 are the same cell). */
static size_t axis_offsets(size_t nc, long off[3])
{
  if (nc == 2) {
    off[0] = 0;
    off[1] = 1;
    return 2;
  }
  off[0] = -1;
  off[1] = 0;
  off[2] = 1;
  return 3;
}

int sphstab__sim_nd_build(sphstab_sim *sim)
{
  size_t d = dimof(sim), I, c, np = 0, a, N = sim->count;
  long off[3][3];
  size_t noff[3] = {1, 1, 1};
  /* Counting sort of the particles by cell. */
  for (c = 0; c <= sim->ncells; c++)
    sim->cstart[c] = 0;
  for (I = 0; I < N; I++) {
    sim->cof[I] = cell_of(sim, I);
    sim->cstart[sim->cof[I] + 1]++;
  }
  for (c = 0; c < sim->ncells; c++)
    sim->cstart[c + 1] += sim->cstart[c];
  for (I = 0; I < N; I++)
    sim->cidx[sim->cstart[sim->cof[I]]++] = I;
  for (c = sim->ncells; c > 0; c--)
    sim->cstart[c] = sim->cstart[c - 1];
  sim->cstart[0] = 0;
  for (a = 0; a < 3; a++) {
    off[a][0] = 0;
    if (a < d)
      noff[a] = axis_offsets(sim->nc[a], off[a]);
  }
  for (I = 0; I < N; I++) {
    size_t ci[3] = {0, 0, 0}, rest = sim->cof[I], o0, o1, o2;
    for (a = 0; a < d; a++) {
      ci[a] = rest % sim->nc[a];
      rest /= sim->nc[a];
    }
    for (o0 = 0; o0 < noff[0]; o0++)
      for (o1 = 0; o1 < noff[1]; o1++)
        for (o2 = 0; o2 < noff[2]; o2++) {
          long o[3];
          size_t cell = 0, stride = 1;
          o[0] = off[0][o0];
          o[1] = off[1][o1];
          o[2] = off[2][o2];
          for (a = 0; a < d; a++) {
            size_t nca = sim->nc[a];
            size_t ca = o[a] < 0 ? (ci[a] + nca - 1) % nca : (ci[a] + (size_t)o[a]) % nca;
            cell += ca * stride;
            stride *= nca;
          }
          if (pairs_with_cell(sim, I, cell, &np) != SPHSTAB_OK)
            return SPHSTAB_ENOMEM;
        }
  }
  sim->npair = np;
  sim->invalid = 0;
  memcpy(sim->xib, sim->xi, N * d * sizeof *sim->xi);
  sim->rebuilds++;
  return SPHSTAB_OK;
}

int sphstab__sim_nd_stale(const sphstab_sim *sim)
{
  size_t d = dimof(sim), i, a;
  double half2 = 0.25 * sim->skin * sim->skin;
  if (sim->invalid)
    return 1;
  for (i = 0; i < sim->count; i++) {
    double m2 = 0.0;
    for (a = 0; a < d; a++) {
      double u = sim->xi[i * d + a] - sim->xib[i * d + a];
      m2 += u * u;
    }
    if (!(m2 <= half2))
      return 1;
  }
  return 0;
}

/* The pair vector x_I - x_J of pair p in r[], its length returned. */
static double pair_vec(const sphstab_sim *sim, const sphstab__pair_nd *q, double r[3])
{
  size_t d = dimof(sim), a;
  double r2 = 0.0;
  for (a = 0; a < d; a++) {
    r[a] = q->d0[a] + (sim->xi[q->i * d + a] - sim->xi[q->j * d + a]);
    r2 += r[a] * r[a];
  }
  return sqrt(r2);
}

void sphstab__sim_nd_summation(const sphstab_sim *sim, double *rho)
{
  size_t i, p;
  for (i = 0; i < sim->count; i++)
    rho[i] = sim->w0;
  for (p = 0; p < sim->npair; p++) {
    const sphstab__pair_nd *q = &sim->pnd[p];
    double r[3], f[3], rr = pair_vec(sim, q, r);
    sphstab__kernel_f(sim->k, (int)sim->dim, rr / sim->p.h, f);
    rho[q->i] += sim->wnorm * f[0];
    rho[q->j] += sim->wnorm * f[0];
  }
  for (i = 0; i < sim->count; i++)
    rho[i] *= sim->p.mass;
}

/* f^n of the artificial stress: n = 4 (the default) by two squarings. */
static double as_pow(double f, double n)
{
  double f2 = f * f;
  return n == 4.0 ? f2 * f2 : pow(f, n);
}

/* Accelerations a^n into acc (count x dim) from rho, xi and the velocity
 * sim->v in the viscosity; for continuity density each pair's grad_I W is
 * kept, for XSPH its W. */
static void accelerations(sphstab_sim *sim)
{
  const sphstab_params *P = &sim->p;
  size_t d = dimof(sim), N = sim->count, i, p, a;
  double m = P->mass, hi = 1.0 / P->h, c1 = sim->wnorm * hi;
  double rb2 = 1.0 / (sim->rho_bar * sim->rho_bar), ah = P->alpha * P->h;
  double eh2 = P->epsilon * P->h * P->h;
  int visc = P->alpha > 0.0, approach = sim->visc == SPHSTAB_VISC_APPROACH;
  int cont = P->density == SPHSTAB_DENSITY_CONTINUITY;
  sphstab__sim_material(sim, visc);
  for (i = 0; i < N * d; i++)
    sim->acc[i] = 0.0;
  for (p = 0; p < sim->npair; p++) {
    const sphstab__pair_nd *q = &sim->pnd[p];
    size_t I = q->i, J = q->j;
    double r[3], f[3], g[3] = {0, 0, 0}, rr = pair_vec(sim, q, r), fij, fji, Q = 0.0, ri, rj;
    sphstab__kernel_f(sim->k, (int)d, rr * hi, f);
    if (rr > 0.0)
      for (a = 0; a < d; a++)
        g[a] = c1 * f[1] * r[a] / rr; /* grad_I W = W'(r) x_IJ / r */
    if (cont)
      for (a = 0; a < d; a++)
        sim->gnd[p * d + a] = g[a];
    if (sim->xsph_on)
      sim->pw[p] = sim->wnorm * f[0];
    if (f[1] == 0.0 && f[0] == 0.0)
      continue; /* outside the support (the list has a skin) */
    ri = sim->rho[I];
    rj = sim->rho[J];
    if (visc) {
      double vx = 0.0; /* (v_J - v_I).(x_J - x_I) = (v_I - v_J).x_IJ */
      for (a = 0; a < d; a++)
        vx += (sim->v[I * d + a] - sim->v[J * d + a]) * r[a];
      if (!approach || vx < 0.0) {
        double rc;
        if (P->form == SPHSTAB_FORM_PAPER)
          rc = sim->rho_bar * sim->c_bar;
        else
          rc = 0.5 * (ri + rj) * 0.5 * (sim->cs[I] + sim->cs[J]);
        Q = ah * rc * vx / (rr * rr + eh2);
      }
    }
    switch (P->form) {
    case SPHSTAB_FORM_ASYMMETRIC:
      fij = (sim->sig[J] + Q) / (ri * rj);
      fji = (sim->sig[I] + Q) / (ri * rj);
      break;
    case SPHSTAB_FORM_SYMMETRIC:
      fij = fji = sim->sig[I] / (ri * ri) + sim->sig[J] / (rj * rj) + Q / (ri * rj);
      break;
    case SPHSTAB_FORM_DIFFERENCE:
      fij = (sim->sig[J] - sim->sig[I] + Q) / (ri * rj);
      fji = (sim->sig[I] - sim->sig[J] + Q) / (ri * rj);
      break;
    default:
      fij = (sim->sig[J] + Q) * rb2;
      fji = (sim->sig[I] + Q) * rb2;
      break;
    }
    if (sim->as_on) { /* (R_I + R_J) f^n, in every form */
      double t = (sim->ras[I] + sim->ras[J]) * as_pow(sim->wnorm * f[0] / sim->wdp, P->as_n);
      fij += t;
      fji += t;
    }
    for (a = 0; a < d; a++) {
      sim->acc[I * d + a] += m * fij * g[a];
      sim->acc[J * d + a] -= m * fji * g[a];
    }
  }
}

void sphstab__sim_nd_rates(const sphstab_sim *sim, const double *v, double *xdot, double *rdot)
{
  size_t d = dimof(sim), N = sim->count, i, p, a;
  double m = sim->p.mass, ex = sim->p.xsph_epsilon;
  if (xdot) {
    /* XSPH: v_I + eps_x sum_J (m / rho_bar_IJ) (v_J - v_I) W_IJ. */
    memcpy(xdot, v, N * d * sizeof *xdot);
    for (p = 0; p < sim->npair; p++) {
      const sphstab__pair_nd *q = &sim->pnd[p];
      double c;
      if (sim->pw[p] == 0.0)
        continue;
      c = ex * m * sim->pw[p] / (0.5 * (sim->rho[q->i] + sim->rho[q->j]));
      for (a = 0; a < d; a++) {
        double dv = v[q->j * d + a] - v[q->i * d + a];
        xdot[q->i * d + a] += c * dv;
        xdot[q->j * d + a] -= c * dv;
      }
    }
  }
  if (rdot) {
    /* Continuity: sum_J m (v_I - v_J).grad_I W at the pass's positions. */
    for (i = 0; i < N; i++)
      rdot[i] = 0.0;
    for (p = 0; p < sim->npair; p++) {
      const sphstab__pair_nd *q = &sim->pnd[p];
      double s = 0.0;
      for (a = 0; a < d; a++)
        s += (v[q->i * d + a] - v[q->j * d + a]) * sim->gnd[p * d + a];
      rdot[q->i] += m * s;
      rdot[q->j] += m * s;
    }
  }
}

/* The densities of the estimator into rho. */
static void densities(sphstab_sim *sim)
{
  size_t i;
  if (sim->p.density == SPHSTAB_DENSITY_CONTINUITY) {
    for (i = 0; i < sim->count; i++)
      sim->rho[i] = sim->rho_bar + sim->drho[i];
  } else {
    sphstab__sim_nd_summation(sim, sim->rho);
  }
}

int sphstab__sim_nd_density(sphstab_sim *sim, double *rho)
{
  int st;
  if (sphstab__sim_nd_stale(sim) && (st = sphstab__sim_nd_build(sim)) != SPHSTAB_OK)
    return st;
  densities(sim);
  memcpy(rho, sim->rho, sim->count * sizeof *rho);
  return SPHSTAB_OK;
}

int sphstab__sim_nd_forces(sphstab_sim *sim)
{
  int st;
  if (sphstab__sim_nd_stale(sim) && (st = sphstab__sim_nd_build(sim)) != SPHSTAB_OK)
    return st;
  densities(sim);
  accelerations(sim);
  return SPHSTAB_OK;
}

int sphstab__sim_nd_fits(const sphstab_params *p, const sphstab_kernel *k, size_t n)
{
  const sphstab__lattice *L = sphstab__lattice_get(sphstab__lattice_resolve(p));
  double reach = k->kappa * p->h + SKIN * p->dx;
  int a;
  if (L == NULL || L->dim != p->dim)
    return 0;
  for (a = 0; a < L->dim; a++)
    if (!(2.0 * reach < (double)n * L->cell[a] * p->dx))
      return 0;
  return 1;
}

int sphstab__sim_nd_setup(sphstab_sim *sim)
{
  const sphstab__lattice *L = sphstab__lattice_get(sim->p.lattice);
  size_t d = dimof(sim), n = sim->n, a, N = L ? L->nbasis : 0, M, bytes, np;
  double reach, nneigh = 0.0;
  int st;
  if (L == NULL || (size_t)L->dim != d)
    return SPHSTAB_EINVAL;
  sim->wnorm = sim->k->norm[d - 1] / pow(sim->p.h, (double)d);
  reach = sim->k->kappa * sim->p.h + SKIN * sim->p.dx;
  sim->kh = sim->k->kappa * sim->p.h;
  sim->skin = SKIN * sim->p.dx;
  /* The box: n cells per side; the reach must be below half of each edge. */
  if (!sphstab__sim_nd_fits(&sim->p, sim->k, n))
    return SPHSTAB_EDOM;
  for (a = 0; a < d; a++) {
    sim->box[a] = (double)n * L->cell[a] * sim->p.dx;
    if (!sphstab__mul_size(N, n, &N))
      return SPHSTAB_ENOMEM;
  }
  sim->count = N;
  sim->L = sim->box[0];
  if (!sphstab__finite(sim->wnorm) || !(sim->wnorm > 0.0))
    return SPHSTAB_EDOM;
  if ((st = uniform_state(sim, L, &nneigh)) != SPHSTAB_OK)
    return st;
  if (!sphstab__finite(sim->rho_bar) || !(sim->rho_bar > 0.0) || !sphstab__finite(sim->c_bar))
    return SPHSTAB_EDOM;
  /* Cells per axis: as many as fit with edges >= the reach (at least 2). */
  sim->ncells = 1;
  for (a = 0; a < d; a++) {
    double t = floor(sim->box[a] / reach);
    sim->nc[a] = (size_t)t; /* t <= box / (dx/4): bounded by 8 n */
    if (sim->nc[a] < 2)
      sim->nc[a] = 2;
    if (!sphstab__mul_size(sim->ncells, sim->nc[a], &sim->ncells))
      return SPHSTAB_ENOMEM;
  }
  /* Arrays: xi, v, acc, xib (count x dim), rho, sig, tmp, drho (count);
   * every size through a checked multiply. */
  if (!sphstab__mul_size(N, d, &M) || !sphstab__mul_size(M, 4 * sizeof(double), &bytes) ||
      bytes > (size_t)-1 - 4 * N * sizeof(double) || sim->ncells == (size_t)-1 ||
      !sphstab__mul_size(M, sizeof(double) + sizeof(size_t), &np))
    return SPHSTAB_ENOMEM;
  bytes += 4 * N * sizeof(double);
  sim->buf = (double *)malloc(bytes);
  sim->X = (double *)malloc(M * sizeof(double));
  sim->g = (size_t *)malloc(M * sizeof(size_t));
  sim->cstart = (size_t *)malloc((sim->ncells + 1) * sizeof(size_t));
  sim->cidx = (size_t *)malloc(2 * N * sizeof(size_t));
  sim->held = (unsigned char *)calloc(N, 1);
  /* Half of the neighbours per particle, plus room for some clumping. */
  np = (size_t)(0.5 * nneigh + 2.0);
  if (!sphstab__mul_size(N, np, &sim->pcap) || sim->pcap > (size_t)-1 / (sizeof *sim->pnd + (d + 1) * sizeof(double)))
    return SPHSTAB_ENOMEM;
  sim->pnd = (sphstab__pair_nd *)malloc(sim->pcap * sizeof *sim->pnd);
  sim->gnd = (double *)malloc(sim->pcap * d * sizeof(double));
  sim->pw = (double *)malloc(sim->pcap * sizeof(double));
  if (!sim->buf || !sim->X || !sim->g || !sim->cstart || !sim->cidx || !sim->held || !sim->pnd ||
      !sim->gnd || !sim->pw)
    return SPHSTAB_ENOMEM;
  sim->cof = sim->cidx + N;
  sim->y = sim->v = sim->buf; /* the state y = (v, xi [, drho]) */
  sim->xi = sim->buf + M;
  sim->drho = sim->buf + 2 * M;
  sim->acc = sim->drho + N;
  sim->xib = sim->acc + M;
  sim->rho = sim->xib + M;
  sim->sig = sim->rho + N;
  sim->tmp = sim->rho + 2 * N;
  return make_sites(sim, L);
}

void sphstab__sim_nd_free(sphstab_sim *sim)
{
  free(sim->X);
  free(sim->g);
  free(sim->cstart);
  free(sim->cidx);
  free(sim->pnd);
  free(sim->gnd);
}
