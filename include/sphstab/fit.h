/* sphstab/fit.h: growth fits of recorded series (log-linear and the characteristic-polynomial recurrence). */
#ifndef SPHSTAB_FIT_H
#define SPHSTAB_FIT_H

#include <stddef.h>

#include "sphstab/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Growth fit of a recorded series a[0..n-1] (n >= 8) with time step dt: a
 * GSL least-squares line through y_i = ln of the envelope max|a| over the
 * last max(4, n/20) points (ln|a_i| itself for a growing exponential) over
 * the longest window, at least max(8, n/20) points long, in which y is
 * straight to 1% RMS: the exponential phase, after a start-up transient and
 * before saturation, or the whole series for a clean exponential.
 * SPHSTAB_ENOCONV if no window is that straight (e.g. an oscillating
 * series: use sphstab_fit_recurrence).  SPHSTAB_EDOM for a non-finite
 * sample (a NaN is not read as zero), a series that is zero over the
 * envelope width, or a dt so small that the rate overflows; EINVAL for an
 * n beyond PTRDIFF_MAX / 8 (no array is that long: a negative count
 * converted to size_t), ENOMEM for an n whose work space cannot be
 * addressed.  The work is bounded: O(n) plus at most 201^2 candidate
 * windows, no iteration. */
typedef struct {
  double factor;       /* per-step growth factor exp(slope) */
  double rate;         /* per unit time, slope / dt */
  double rate_stderr;  /* standard error of rate from the fit */
  size_t first, last;  /* the window, inclusive */
  double max_dev;      /* largest |residual| of y in the window */
} sphstab_growth_fit;

int sphstab_fit_growth(const double *a, size_t n, double dt, sphstab_growth_fit *fit);

/* Least-squares fit of a_{i+1} = p a_i - q a_{i-1} over i in [first+1, last-1]
 * (docs/theory.md section 16): in the linear regime p = 2B and q = C of the
 * characteristic polynomial lambda^2 - 2B lambda + C.  Needs
 * last - first >= 4 (checked without wraparound) and a[first..last] finite
 * and not all zero, else SPHSTAB_EDOM; a rank-deficient system (a single
 * real mode) is EDOM too; EINVAL for a first or last beyond PTRDIFF_MAX / 8
 * (no array's index: a negative count converted).  One direct QR solve, no
 * iteration. */
int sphstab_fit_recurrence(const double *a, size_t first, size_t last, double *twoB, double *C);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_FIT_H */
