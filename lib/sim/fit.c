/* fit.c: growth fits of recorded series: log-linear (GSL) and the characteristic-polynomial recurrence (GSL QR). */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_fit.h>
#include <gsl/gsl_linalg.h>

#include "core/array.h"
#include "core/num.h"

/*
 * sphstab_fit_growth: y_i = ln of the trailing envelope max |a| over the
 * last w = max(4, n/20) points (ln|a_i| itself for a growing exponential;
 * the envelope fills the dips of ln|a| where an oscillating start-up
 * transient passes through zero) is fitted by a straight line
 * (gsl_fit_linear) over the longest window, among starts and ends on a grid
 * of about 200 positions each and at least max(8, n/20) points long, whose
 * RMS residual is at most RMS_TOL: the exponential phase, between the
 * transient and the saturation of an instability, or the whole series for a
 * clean exponential or a decay.  Ties go to the steeper window.  Window
 * RMS values come from prefix sums, so the search costs O(200^2 + n).
 * For an oscillating series (a complex pair) the envelope's slope is only
 * roughly the growth rate: use sphstab_fit_recurrence.
 *
 * gsl_fit_linear and the QR routines are called with consistent sizes only,
 * so they never reach GSL's error handler; their memory is ours.
 *
 * Bounded work: neither fit iterates.  fit_growth visits at most
 * (GRID + 1)^2 windows after O(n) set-up, fit_recurrence is one direct QR
 * of an m x 2 matrix, so neither can fail to converge (no ENOCONV from
 * iteration; fit_growth's ENOCONV means no straight window).  Every sample
 * must be finite (a NaN is not a zero: EDOM), every size goes through a
 * checked multiply (ENOMEM when it cannot be held), and a rate that does
 * not fit a double at the given dt is EDOM, not inf.
 */

#define RMS_TOL 0.01
#define GRID 200

/* Least-squares slope and intercept of y over [i0, i1]; max |residual|. */
static void line(const double *y, const double *x, size_t i0, size_t i1, double *c0, double *c1,
                 double *cov11, double *maxdev)
{
  double cov00, cov01, sumsq, m = 0.0;
  size_t i, n = i1 - i0 + 1;
  gsl_fit_linear(x + i0, 1, y + i0, 1, n, c0, c1, &cov00, &cov01, cov11, &sumsq);
  /* gsl_fit_linear's cov11 is 1/Sxx; scale by the residual variance. */
  *cov11 *= n > 2 ? sumsq / (double)(n - 2) : 0.0;
  for (i = i0; i <= i1; i++)
    m = fmax(m, fabs(y[i] - (*c0 + *c1 * x[i])));
  *maxdev = m;
}

/* RMS residual and slope of the line through y over [i0, i1] from prefix
 * sums P[k] = sum_{i<k} of (1, i, i^2, y, i y, y^2), relative to i0 to
 * keep the sums well conditioned. */
static double window_rms(const double *P, size_t i0, size_t i1, double *slope)
{
  double S[6], n, sx, sy, sxx, sxy, syy, vx, res;
  int c;
  for (c = 0; c < 6; c++)
    S[c] = P[6 * (i1 + 1) + (size_t)c] - P[6 * i0 + (size_t)c];
  n = S[0];
  sx = S[1] / n;
  sy = S[3] / n;
  sxx = S[2] / n - sx * sx;
  sxy = S[4] / n - sx * sy;
  syy = S[5] / n - sy * sy;
  vx = sxx > 0.0 ? sxx : 1e-300;
  *slope = sxy / vx;
  res = syy - sxy * sxy / vx;
  return res > 0.0 ? sqrt(res) : 0.0;
}

/* y_i = ln max |a_j| over j in [i - w + 1, i], by a
 * monotone deque of indices (O(n)); 0 if some window holds no non-zero
 * finite value (no logarithm). */
static int log_envelope(const double *a, size_t n, size_t w, size_t *dq, double *y)
{
  size_t i, head = 0, tail = 0; /* dq[head..tail): indices of decreasing |a| */
  for (i = 0; i < n; i++) {
    double v = fabs(a[i]); /* finite: checked on entry */
    while (tail > head && fabs(a[dq[tail - 1]]) <= v)
      tail--;
    dq[tail++] = i;
    while (dq[head] + w <= i)
      head++;
    v = fabs(a[dq[head]]);
    if (!(v > 0.0))
      return 0;
    y[i] = log(v);
  }
  return 1;
}

/* Prefix sums P[k] = sum_{i<k} of (1, i, i^2, y - y_0, i (y - y_0),
 * (y - y_0)^2) for window_rms. */
static void prefix_sums(const double *y, size_t n, double *P)
{
  size_t i;
  int c;
  for (c = 0; c < 6; c++)
    P[c] = 0.0;
  for (i = 0; i < n; i++) {
    double t = (double)i, v = y[i] - y[0], term[6] = {1.0, t, t * t, v, t * v, v * v};
    for (c = 0; c < 6; c++)
      P[6 * (i + 1) + (size_t)c] = P[6 * i + (size_t)c] + term[c];
  }
}

/* The longest window [*i0, *i1] (ties: the steeper) with starts and ends on
 * a grid of stride points, at least minlen long, straight to RMS_TOL; 0 if
 * there is none. */
static int best_window(const double *P, size_t n, size_t stride, size_t minlen, size_t *i0,
                       size_t *i1)
{
  size_t start, blen = 0;
  double bslope = -HUGE_VAL;
  for (start = 0; start + minlen <= n; start += stride) {
    size_t back;
    /* Ends from the last point down; the first straight one is the longest
     * from this start. */
    for (back = 0; back * stride + start + minlen <= n; back++) {
      size_t end = n - 1 - back * stride, len = end - start + 1;
      double sl, rms = window_rms(P, start, end, &sl);
      if (rms <= RMS_TOL) {
        if (len > blen || (len == blen && sl > bslope)) {
          blen = len;
          bslope = sl;
          *i0 = start;
          *i1 = end;
        }
        break;
      }
    }
  }
  return blen > 0;
}

int sphstab_fit_growth(const double *a, size_t n, double dt, sphstab_growth_fit *fit)
{
  double *y, *x, *P, c0, c1, cov11, dev;
  size_t i, w, i0 = 0, i1 = 0, *dq;
  int ok;
  if (a == NULL || fit == NULL || !sphstab__count_ok(n, sizeof *a))
    return SPHSTAB_EINVAL; /* n: beyond PTRDIFF_MAX / 8 a negative count converted */
  if (n < 8 || !sphstab__finite(dt) || dt <= 0.0)
    return SPHSTAB_EDOM;
  /* 8 n + 6 doubles and n indices, without wrapping (checked before the
   * samples are read: no array can be that long). */
  if (n > ((size_t)-1 / sizeof *y - 6) / 8)
    return SPHSTAB_ENOMEM;
  if (!sphstab__all_within(a, n, DBL_MAX))
    return SPHSTAB_EDOM;
  y = (double *)malloc((8 * n + 6) * sizeof *y);
  dq = (size_t *)malloc(n * sizeof *dq);
  if (y == NULL || dq == NULL) {
    free(y);
    free(dq);
    return SPHSTAB_ENOMEM;
  }
  x = y + n;
  P = y + 2 * n;
  for (i = 0; i < n; i++)
    x[i] = (double)i;
  w = n / 20 > 4 ? n / 20 : 4;
  ok = log_envelope(a, n, w, dq, y);
  free(dq);
  if (!ok) {
    free(y);
    return SPHSTAB_EDOM; /* the series is zero over w points */
  }
  prefix_sums(y, n, P);
  if (!best_window(P, n, n / GRID > 1 ? n / GRID : 1, n / 20 > 8 ? n / 20 : 8, &i0, &i1)) {
    free(y);
    return SPHSTAB_ENOCONV; /* no window is straight to RMS_TOL */
  }
  line(y, x, i0, i1, &c0, &c1, &cov11, &dev);
  free(y);
  /* The per-step slope is of order one at most (|y| <= 745 over at least 8
   * points), but slope / dt overflows for a dt near the denormals. */
  if (!sphstab__finite(c1) || !sphstab__finite(c1 / dt) || !sphstab__finite(sqrt(cov11) / dt))
    return SPHSTAB_EDOM;
  fit->factor = exp(c1);
  fit->rate = c1 / dt;
  fit->rate_stderr = sqrt(cov11) / dt;
  fit->first = i0;
  fit->last = i1;
  fit->max_dev = dev;
  return SPHSTAB_OK;
}

int sphstab_fit_recurrence(const double *a, size_t first, size_t last, double *twoB, double *C)
{
  size_t m, i;
  double *buf, scale = 0.0, p, q;
  gsl_matrix_view A;
  gsl_vector_view tau, b, xs, res;
  if (a == NULL || twoB == NULL || C == NULL || !sphstab__count_ok(last, sizeof *a) ||
      !sphstab__count_ok(first, sizeof *a))
    return SPHSTAB_EINVAL; /* first, last: indices of no array (negative, converted) */
  /* last - first, never first + 4 (which wraps near SIZE_MAX). */
  if (last < first || last - first < 4)
    return SPHSTAB_EDOM;
  m = last - first - 1; /* equations for i = first+1 .. last-1 */
  if (m > ((size_t)-1 / sizeof *buf - 4) / 4)
    return SPHSTAB_ENOMEM; /* the series cannot be that long */
  for (i = 0; i <= m + 1; i++) {
    if (!sphstab__finite(a[first + i]))
      return SPHSTAB_EDOM;
    scale = fmax(scale, fabs(a[first + i]));
  }
  if (scale == 0.0)
    return SPHSTAB_EDOM;
  buf = (double *)malloc((4 * m + 4) * sizeof *buf);
  if (buf == NULL)
    return SPHSTAB_ENOMEM;
  /* a_{i+1} = p a_i - q a_{i-1}: rows [a_i, -a_{i-1}], right side a_{i+1},
   * all scaled by 1/max|a| (the fit is scale-free, the QR better balanced). */
  for (i = 0; i < m; i++) {
    size_t k = first + 1 + i;
    buf[2 * i] = a[k] / scale;
    buf[2 * i + 1] = -a[k - 1] / scale;
    buf[2 * m + i] = a[k + 1] / scale;
  }
  A = gsl_matrix_view_array(buf, m, 2);
  b = gsl_vector_view_array(buf + 2 * m, m);
  res = gsl_vector_view_array(buf + 3 * m, m);
  tau = gsl_vector_view_array(buf + 4 * m, 2);
  xs = gsl_vector_view_array(buf + 4 * m + 2, 2);
  gsl_linalg_QR_decomp(&A.matrix, &tau.vector);
  /* A rank-deficient system (a single mode: a_i and a_{i-1} parallel) has a
   * (near-)zero R_22; report it rather than return noise. */
  if (fabs(gsl_matrix_get(&A.matrix, 1, 1)) <= 1e-12 * fabs(gsl_matrix_get(&A.matrix, 0, 0))) {
    free(buf);
    return SPHSTAB_EDOM;
  }
  gsl_linalg_QR_lssolve(&A.matrix, &tau.vector, &b.vector, &xs.vector, &res.vector);
  p = gsl_vector_get(&xs.vector, 0);
  q = gsl_vector_get(&xs.vector, 1);
  free(buf);
  if (!sphstab__finite(p) || !sphstab__finite(q))
    return SPHSTAB_EDOM;
  *twoB = p;
  *C = q;
  return SPHSTAB_OK;
}
