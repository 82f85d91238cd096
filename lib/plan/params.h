/* params.h: the defaults of sphstab_params that follow dim, resolved (not installed). */
#ifndef SPHSTAB_PARAMS_INTERNAL_H
#define SPHSTAB_PARAMS_INTERNAL_H

#include "core/internal.h"

/* The density estimator of p: its own, or for SPHSTAB_DENSITY_DEFAULT the
 * default of p->dim (the paper's neighbour density in 1D, where it exists,
 * summation in 2D and 3D), as sphstab__lattice_resolve resolves the
 * lattice.  The scene and the integrator keep the resolved value, so
 * nothing after planning sees SPHSTAB_DENSITY_DEFAULT. */
SPHSTAB_HIDDEN sphstab_density sphstab__density_resolve(const sphstab_params *p);

#endif
