/* kernel.h: the library's own use of kernels: f, f', f'' in any dimension, the 1D neighbour shells and their edge rule (not installed). */
#ifndef SPHSTAB_KERNEL_INTERNAL_H
#define SPHSTAB_KERNEL_INTERNAL_H

#include "core/internal.h"

/* Evaluate f, f', f'' of k in dimension dim (1..3) at q >= 0; zero outside. */
SPHSTAB_HIDDEN void sphstab__kernel_f(const sphstab_kernel *k, int dim, double q, double out[3]);

/* The round-off floors' samples of the 1D function: q = kappa j / N,
 * j = 0 .. N - 1. */
#define SPHSTAB__FLOOR_SAMPLES 256

/* The largest |f'| and |f''| of the 1D function over the floors' samples
 * into m (0 when none is above 0; a NaN sample is skipped): with all, or
 * where k->floor_at is not known, from every sample, else from the two it
 * names: the same values (tests/test_kernel_edges.c checks every kernel
 * of the table and the Gaussian of any cutoff). */
SPHSTAB_HIDDEN void sphstab__kernel_floors(const sphstab_kernel *k, int all, double m[2]);

/* f, f', f'' of the 1D function for a neighbour shell at q: as
 * sphstab__kernel_f, except exactly on the support edge (q == kappa), where
 * it is the average of the inner limit and 0. */
SPHSTAB_HIDDEN void sphstab__shell_f(const sphstab_kernel *k, double q, double out[3]);

/* The kernels whose f and f' the integrator's pair loops evaluate inline
 * (sphstab_kernel.inl; 0: through fn), in any dimension: the B-splines,
 * the same function in every dimension.  Each kernel.c function calls the
 * same inline code, so that the pair loops and the table give the same bits. */
enum { SPHSTAB__INL_NONE = 0, SPHSTAB__INL_CUBIC, SPHSTAB__INL_QUARTIC, SPHSTAB__INL_QUINTIC };

/* f and f' of the M4 cubic B-spline at 0 <= q < 2 (the table's "cubic"). */
static inline void sphstab__cubic_fd(double q, double *f, double *df)
{
  if (q < 1.0) {
    *f = 1.0 - q * q * (1.5 - 0.75 * q);
    *df = q * (2.25 * q - 3.0);
  } else {
    double t = 2.0 - q;
    *f = 0.25 * t * t * t;
    *df = -0.75 * t * t;
  }
}

/* f and f' of the M5 quartic (knots 2.5, 1.5, 0.5; nt = 3) or M6 quintic
 * (3, 2, 1; nt = 5) B-spline at 0 <= q < the first knot, as the sum of
 * the truncated powers coef_i (knot_i - q)^(nt + 1); f'' into d2f when it
 * is not NULL. */
static inline void sphstab__bspline_fd(int quintic, double q, double *f, double *df, double *d2f)
{
  static const double knot[2][3] = {{2.5, 1.5, 0.5}, {3.0, 2.0, 1.0}},
                      coef[2][3] = {{1.0, -5.0, 10.0}, {1.0, -6.0, 15.0}};
  int i;
  double o0 = 0.0, o1 = 0.0, o2 = 0.0;
  for (i = 0; i < 3 && q < knot[quintic][i]; i++) {
    double t = knot[quintic][i] - q, t2 = t * t, c = coef[quintic][i];
    if (quintic) {
      o0 += c * t2 * t2 * t;
      o1 -= 5.0 * c * t2 * t2;
      o2 += 20.0 * c * t2 * t;
    } else {
      o0 += c * t2 * t2;
      o1 -= 4.0 * c * t2 * t;
      o2 += 12.0 * c * t2;
    }
  }
  *f = o0;
  *df = o1;
  if (d2f)
    *d2f = o2;
}

/* A kernel constructor's last step: k when st is SPHSTAB_OK, else NULL
 * with k released (sphstab_kernel_free); st into *status unless status is
 * NULL. */
SPHSTAB_HIDDEN sphstab_kernel *sphstab__kernel_done(sphstab_kernel *k, int st, int *status);

/* The cubic kernel (the default of sphstab_params). */
SPHSTAB_HIDDEN const sphstab_kernel *sphstab__kernel_default(void);

SPHSTAB_HIDDEN size_t sphstab__shell_count(double kappa, double h_over_dx);

/* The q of shell j, given as q: exactly kappa instead when the shell is on
 * the edge, i.e. j within SPHSTAB__EDGE_TOL of kappa h/dx. */
SPHSTAB_HIDDEN double sphstab__shell_q(double kappa, double h_over_dx, size_t j, double q);

#endif
