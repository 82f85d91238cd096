/* kernel.h: the library's own use of kernels: f, f', f'' in any dimension, the 1D neighbour shells and their edge rule (not installed). */
#ifndef SPHSTAB_KERNEL_INTERNAL_H
#define SPHSTAB_KERNEL_INTERNAL_H

#include "core/internal.h"

/* Evaluate f, f', f'' of k in dimension dim (1..3) at q >= 0; zero outside. */
SPHSTAB_HIDDEN void sphstab__kernel_f(const sphstab_kernel *k, int dim, double q, double out[3]);

/* f, f', f'' of the 1D function for a neighbour shell at q: as
 * sphstab__kernel_f, except exactly on the support edge (q == kappa), where
 * it is the average of the inner limit and 0. */
SPHSTAB_HIDDEN void sphstab__shell_f(const sphstab_kernel *k, double q, double out[3]);

/* The cubic kernel (the default of sphstab_params). */
SPHSTAB_HIDDEN const sphstab_kernel *sphstab__kernel_default(void);

SPHSTAB_HIDDEN size_t sphstab__shell_count(double kappa, double h_over_dx);

/* The q of shell j, given as q: exactly kappa instead when the shell is on
 * the edge, i.e. j within SPHSTAB__EDGE_TOL of kappa h/dx. */
SPHSTAB_HIDDEN double sphstab__shell_q(double kappa, double h_over_dx, size_t j, double q);

#endif
