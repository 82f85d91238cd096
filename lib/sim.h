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

struct sphstab_sim {
  sphstab_params p; /* kernel resolved */
  const sphstab_kernel *k;
  size_t n;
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

#endif
