/* sim.h: the integrator's private state, shared by sim.c and sim_measure.c (not installed). */
#ifndef SPHSTAB_SIM_INTERNAL_H
#define SPHSTAB_SIM_INTERNAL_H

#include "core/internal.h"
#include "scheme/eos.h"
#include "scheme/step.h"

/* The largest displacement the integrator represents, in box lengths (the
 * chain length n dx): set_state and the perturbations refuse a larger one
 * (EDOM) and a step that would make one ends with SPHSTAB_EBLOWUP.  Below
 * it the ring wrap count floor(x / L) fits a long (even a 32-bit one) and
 * every wrap difference is far from overflow; beyond it the state has lost
 * all meaning anyway (the particle has crossed the box a million times). */
#define SPHSTAB__XI_MAX_BOXES 1048576.0

/* A pair of the half neighbour list: x_I - x_J(image) = d0 + xi_I - xi_J. */
typedef struct {
  size_t i, j;
  double d0; /* lattice part, an integer number of dx */
} sphstab__pair;

/* A pair of the 2D/3D half list: x_I - x_J(image) = d0 + xi_I - xi_J, d0
 * the minimum image of the sites' difference (fixed between builds). */
typedef struct {
  size_t i, j;
  double d0[3];
} sphstab__pair_nd;

struct sphstab_sim {
  sphstab_params p; /* kernel and lattice resolved */
  const sphstab_kernel *k;
  size_t n;       /* 1D: particles; 2D/3D: conventional cells per side */
  size_t dim;     /* 1, 2 or 3 */
  size_t count;   /* particles (n in 1D) */
  double box[3];  /* box lengths (1D: L) */
  double *X;      /* reference sites, count x dim (2D/3D only; 1D: i dx) */
  size_t *g;      /* site coordinates in half conventional cells, count x dim:
                     X_a / box_a = g_a / (2 n) exactly (1D: g = 2 i) */
  /* 2D/3D neighbour search: a cell list of nc[a] cells per axis, cells at
   * least kh + skin wide, rebuilt in O(count + cells). */
  size_t nc[3], ncells;
  size_t *cstart, *cidx, *cof; /* ncells + 1 starts, count members, count cells */
  sphstab__pair_nd *pnd;
  double *gnd;                 /* per pair grad_I W (dim values; continuity density) */
  double wnorm;                /* C_dim / h^dim */
  int periodic;
  sphstab_viscosity visc;
  double kh, skin, L;
  double rho_bar, c_bar, w0; /* uniform state of the estimator, W(0) */
  size_t nhold;              /* held particles at each end */
  double *buf;               /* one block for the per-particle arrays below */
  double *xi, *v, *rho, *sig, *acc, *tmp;
  double *drho;              /* continuity: the state rho - rho_bar (rho = rho_bar + drho) */
  /* The schemes: remedies, EOS, integrators.  Per particle (sim->ibuf):
   * the artificial stress R_I and the sound speed c_I of the last force
   * pass.  The state y = (v, xi [, drho]) (its nv = count x dim velocities
   * first, then nq entries) is stepped by a method of scheme/step.h on the
   * system sys; hold marks the entries of held particles (NULL: none). */
  double *ibuf;
  double *ras, *cs;          /* R_I, c_I */
  double *y;                 /* the state: v, xi, drho point into it */
  size_t nq;
  double xmax;               /* the largest displacement: 2^20 box lengths */
  unsigned char *hold;
  sphstab__step *step;
  sphstab__system sys;
  double wdp;                /* W(dp) of the artificial stress */
  double r0;                 /* its frozen R0 = kappa(T) T / rho_bar^2 */
  int as_on, xsph_on;        /* artificial stress, XSPH in use */
  double *xib;               /* displacements at the last build */
  double *key;               /* sort key: position on the line or ring */
  double *gap0;              /* lattice part of the gap from rank k to rank k + 1 */
  size_t *rank;              /* rank -> particle, by position */
  size_t *gapj;              /* particle at rank k + 1 */
  long *unwrap;              /* ring wraps of each particle at the last build */
  unsigned char *held;
  sphstab__pair *pair;
  double *pgrad;             /* per pair dW/dx_I (continuity density) */
  double *pw;                /* per pair W (XSPH; 2D/3D too) */
  size_t npair, pcap;
  int invalid;               /* the pair list is incomplete: rebuild */
  size_t steps, rebuilds;
};

/* The stress sigma(rho) (positive in tension) and the sound speed
 * c(rho) = sqrt(-sigma'(rho)) of p's equation of state, in the caller's
 * units: the table the analysis uses (scheme/eos.h). */
static inline double sphstab__sim_stress(const sphstab_params *p, double rho)
{
  double sig, c, dsig;
  sphstab__eos_state(p, rho, 1.0 / rho, p->rho0, p->bulk_modulus, p->background_pressure, &sig,
                     &c, &dsig);
  return sig;
}

static inline double sphstab__sim_sound(const sphstab_params *p, double rho)
{
  double sig, c, dsig;
  sphstab__eos_state(p, rho, 1.0 / rho, p->rho0, p->bulk_modulus, p->background_pressure, &sig,
                     &c, &dsig);
  return c > 0.0 ? c : 0.0;
}

/* kappa(sigma) sigma / rho^2 of the artificial stress. */
static inline double sphstab__sim_as(const sphstab_params *p, double sigma, double rho)
{
  double kappa = sigma > 0.0 ? -p->as_epsilon : sigma < 0.0 ? p->as_epsilon_c : 0.0;
  return kappa * sigma / (rho * rho);
}

/* The per-particle material of a force pass from sim->rho: sigma_I, c_I
 * (want_c: the viscosity needs it) and the artificial stress R_I (the
 * frozen R0 or kappa(sigma_I) sigma_I / rho_I^2). */
static inline void sphstab__sim_material(sphstab_sim *sim, int want_c)
{
  const sphstab_params *P = &sim->p;
  size_t i;
  for (i = 0; i < sim->count; i++) {
    double rho = sim->rho[i], sig, c, dsig;
    sphstab__eos_state(P, rho, 1.0 / rho, P->rho0, P->bulk_modulus, P->background_pressure, &sig,
                       &c, &dsig);
    sim->sig[i] = sig;
    if (want_c)
      sim->cs[i] = c > 0.0 ? c : 0.0;
    if (sim->as_on)
      sim->ras[i] = P->as_frozen ? sim->r0 : sphstab__sim_as(P, sig, rho);
  }
}

/* The order of the scheme's state on one wave (sim.c): 2 dim, + 1 with
 * continuity density; KDK + dim; PEC twice that.  The basis is the spec's
 * order: v, x[, rho], then KDK's a or PEC's v, x[, rho] of the half state. */
SPHSTAB_HIDDEN size_t sphstab__sim_order(const sphstab_sim *sim);

/* 2D/3D (sim_nd.c).  setup: box, sites, uniform state and arrays of a
 * simulation whose p, k, n and dim are set (EDOM for a box too small for
 * the reach, ENOMEM, EINVAL); build: the cell list and pair list; stale: 1
 * if the list must be rebuilt; summation: m sum_J W of every particle
 * into rho; density: the estimator's densities (rebuilding if needed);
 * forces: rebuild if needed, then the densities, stresses and
 * accelerations at sim->xi, sim->drho, with sim->v in the viscosity (the
 * pair data that rates needs is kept); rates: at the positions of the last
 * forces pass, the drift rate v + XSPH(v) into xdot and the continuity
 * rate into rdot (either may be NULL); free: the 2D/3D arrays. */
/* 1 if a box of n cells per side of p's lattice holds the pair list's
 * reach kappa h + dx/4 in less than half of every edge (the 2D/3D size rule
 * of sphstab_sim_alloc and sphstab_sim_min_size). */
SPHSTAB_HIDDEN int sphstab__sim_nd_fits(const sphstab_params *p, const sphstab_kernel *k, size_t n);
SPHSTAB_HIDDEN int sphstab__sim_nd_setup(sphstab_sim *sim);
SPHSTAB_HIDDEN int sphstab__sim_nd_build(sphstab_sim *sim);
SPHSTAB_HIDDEN int sphstab__sim_nd_stale(const sphstab_sim *sim);
SPHSTAB_HIDDEN void sphstab__sim_nd_summation(const sphstab_sim *sim, double *rho);
SPHSTAB_HIDDEN int sphstab__sim_nd_density(sphstab_sim *sim, double *rho);
SPHSTAB_HIDDEN int sphstab__sim_nd_forces(sphstab_sim *sim);
SPHSTAB_HIDDEN void sphstab__sim_nd_rates(const sphstab_sim *sim, const double *v, double *xdot,
                                          double *rdot);
SPHSTAB_HIDDEN void sphstab__sim_nd_free(sphstab_sim *sim);

#endif
