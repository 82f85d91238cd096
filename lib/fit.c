/* fit.c: growth fits of recorded series: log-linear (GSL) and the characteristic-polynomial recurrence (GSL QR). */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_fit.h>
#include <gsl/gsl_linalg.h>

#include "internal.h"

/*
 * sphstab_fit_growth: y_i = ln|a_i| is fitted by a straight line
 * (gsl_fit_linear) over a window chosen from the local slopes: the slope of
 * y on sub-windows of width w = max(4, n/50) is computed along the series,
 * and the window is the longest contiguous run around the steepest
 * sub-window in which the local slope stays within SLOPE_BAND of the
 * steepest one.  That excludes the start-up transient of a kick (slope still
 * rising as sub-dominant modes fade) and the saturation of the instability
 * (slope falling), and is the whole series for a pure exponential.  For a
 * series that does not grow, the window is the whole series.  Zeros of a
 * (which have no logarithm) end a window.  ln|a| of an oscillating series
 * (a complex pair) is not a line: use sphstab_fit_recurrence for those.
 *
 * gsl_fit_linear and the QR routines are called with consistent sizes only,
 * so they never reach GSL's error handler; their memory is ours.
 */

#define SLOPE_BAND 0.02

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

int sphstab_fit_growth(const double *a, size_t n, double dt, sphstab_growth_fit *fit)
{
  double *y, *x, best = -HUGE_VAL, c0, c1, cov11, dev;
  size_t i, w, ib = 0, i0, i1, nw;
  if (a == NULL || fit == NULL)
    return SPHSTAB_EINVAL;
  if (n < 8 || !sphstab__finite(dt) || dt <= 0.0)
    return SPHSTAB_EDOM;
  y = (double *)malloc(2 * n * sizeof *y);
  if (y == NULL)
    return SPHSTAB_ENOMEM;
  x = y + n;
  for (i = 0; i < n; i++) {
    x[i] = (double)i;
    y[i] = a[i] != 0.0 && sphstab__finite(a[i]) ? log(fabs(a[i])) : SPHSTAB__NAN;
  }
  w = n / 50 > 4 ? n / 50 : 4;
  nw = n - w;
  /* Local slopes s_i on [i, i + w]; NaN where a window holds a zero. */
  for (i = 0; i < nw; i++) {
    double s = (y[i + w] - y[i]) / (double)w;
    if (s == s && s > best) {
      best = s;
      ib = i;
    }
  }
  if (!(best > -HUGE_VAL)) {
    free(y);
    return SPHSTAB_EDOM; /* no two non-zero values w apart */
  }
  if (best > 0.0) {
    double lo = best * (1.0 - SLOPE_BAND);
    i0 = ib;
    i1 = ib + w;
    while (i0 > 0) {
      double s = (y[i0 - 1 + w] - y[i0 - 1]) / (double)w;
      if (!(s >= lo))
        break;
      i0--;
    }
    while (i1 + 1 < n) {
      double s = (y[i1 + 1] - y[i1 + 1 - w]) / (double)w;
      if (!(s >= lo))
        break;
      i1++;
    }
  } else {
    /* Not growing: the whole series (trimmed of any non-finite logs). */
    i0 = 0;
    i1 = n - 1;
    for (i = 0; i < n; i++)
      if (y[i] != y[i]) {
        free(y);
        return SPHSTAB_EDOM;
      }
  }
  line(y, x, i0, i1, &c0, &c1, &cov11, &dev);
  free(y);
  if (!sphstab__finite(c1))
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
  if (a == NULL || twoB == NULL || C == NULL)
    return SPHSTAB_EINVAL;
  if (last < first + 4)
    return SPHSTAB_EDOM;
  m = last - first - 1; /* equations for i = first+1 .. last-1 */
  for (i = first; i <= last; i++) {
    if (!sphstab__finite(a[i]))
      return SPHSTAB_EDOM;
    scale = fmax(scale, fabs(a[i]));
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
