/* num.c: the ground floor's numeric helpers that are not inline (num.h). */
#include <math.h>

#include "core/num.h"

double sphstab__zero_tol(size_t n)
{
  /* A sum of n rounded terms, each a few operations from exact data, is off
   * by at most about (n + 4) eps sum |terms|; 8 times that is the margin. */
  return 8.0 * ((double)n + 4.0) * 2.220446049250313e-16;
}

int sphstab__unscale(double x, int e, double *res)
{
  double y;
  if (x == 0.0) {
    *res = x;
    return SPHSTAB_OK;
  }
  y = sphstab__ldexp(x, e);
  if (!sphstab__normal(y))
    return SPHSTAB_EDOM;
  *res = y;
  return SPHSTAB_OK;
}

double sphstab__reduce_theta_far(double x)
{
  x = fabs(remainder(x, 2.0 * SPHSTAB__PI));
  return x > SPHSTAB__PI ? SPHSTAB__PI : x;
}

double sphstab__frob(int n, const double *a)
{
  /* Scaled by the largest entry (a power of two: exact), so that the
   * squares neither overflow nor underflow. */
  double sum = 0.0, top = 0.0;
  int i, e;
  for (i = 0; i < n * n; i++)
    top = sphstab__absmax(top, a[i]);
  if (!(top > 0.0) || !sphstab__finite(top))
    return top;
  e = sphstab__ilogb(top);
  for (i = 0; i < n * n; i++) {
    double x = sphstab__ldexp(a[i], -e);
    sum += x * x;
  }
  return sphstab__ldexp(sqrt(sum), e);
}
