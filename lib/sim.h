/* sim.h: the integrator's private state, shared by sim.c and sim_measure.c (not installed). */
#ifndef SPHSTAB_SIM_INTERNAL_H
#define SPHSTAB_SIM_INTERNAL_H

#include "internal.h"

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
  double *xib;               /* displacements at the last build */
  double *key;               /* sort key: position on the line or ring */
  double *gap0;              /* lattice part of the gap from rank k to rank k + 1 */
  size_t *rank;              /* rank -> particle, by position */
  size_t *gapj;              /* particle at rank k + 1 */
  long *unwrap;              /* ring wraps of each particle at the last build */
  unsigned char *held;
  sphstab__pair *pair;
  double *pgrad;             /* per pair dW/dx_I (continuity density) */
  size_t npair, pcap;
  int invalid;               /* the pair list is incomplete: rebuild */
  size_t steps, rebuilds;
};

/* 2D/3D (sim_nd.c).  setup: box, sites, uniform state and arrays of a
 * simulation whose p, k, n and dim are set (EDOM for a box too small for
 * the reach, ENOMEM, EINVAL); build: the cell list and pair list; stale: 1
 * if the list must be rebuilt; summation: m sum_J W of every particle
 * into rho; density: the estimator's densities (rebuilding if needed);
 * step: one leapfrog step (EBLOWUP: state unchanged); free: the 2D/3D
 * arrays. */
SPHSTAB_HIDDEN int sphstab__sim_nd_setup(sphstab_sim *sim);
SPHSTAB_HIDDEN int sphstab__sim_nd_build(sphstab_sim *sim);
SPHSTAB_HIDDEN int sphstab__sim_nd_stale(const sphstab_sim *sim);
SPHSTAB_HIDDEN void sphstab__sim_nd_summation(const sphstab_sim *sim, double *rho);
SPHSTAB_HIDDEN int sphstab__sim_nd_density(sphstab_sim *sim, double *rho);
SPHSTAB_HIDDEN int sphstab__sim_nd_step(sphstab_sim *sim);
SPHSTAB_HIDDEN void sphstab__sim_nd_free(sphstab_sim *sim);

#endif
