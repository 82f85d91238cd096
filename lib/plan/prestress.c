/* prestress.c: a prestress of a kind, an axis and a magnitude as the deviator that sphstab_params.deviatoric_prestress holds (sphstab/map.h). */
#include <math.h>
#include <string.h>

#include "sphstab/map.h"

/*
 * The total stress of each kind, with s the magnitude and n the unit axis:
 * uniaxial s n n^T, biaxial s (I - n n^T) (equal stress in the plane
 * normal to n), pure shear s (n m^T + m n^T) with m n turned by 90
 * degrees about z (about x when n is along z).  Its deviator
 * sigma - tr(sigma) I / 3 is the prestress, in the shape the dimension
 * reads (1D xx; 2D the in-plane block and zz = -(xx + yy), plane strain).
 * Exact up to the roundings of normalising n and of the products (a few
 * eps of |s|).
 */

/* m: the unit n turned by 90 degrees about z, or about x when n is along z. */
static void turned(const double n[3], double m[3])
{
  if (fabs(n[2]) < 1.0) {
    double t = hypot(n[0], n[1]);
    m[0] = -n[1] / t;
    m[1] = n[0] / t;
    m[2] = 0.0;
  } else {
    m[0] = 0.0;
    m[1] = -n[2];
    m[2] = n[1];
  }
}

int sphstab_prestress_deviator(sphstab_prestress kind, int dim, const double *axis,
                               double magnitude, double deviatoric[9])
{
  double n[3] = {0, 0, 0}, m[3], sg[9], len = 0.0, tr;
  int a, b;
  if (axis == NULL || deviatoric == NULL || (unsigned)kind >= (unsigned)SPHSTAB_PRESTRESS_COUNT ||
      dim < 1 || dim > 3)
    return SPHSTAB_EINVAL;
  if (kind == SPHSTAB_PRESTRESS_SHEAR && dim == 1)
    return SPHSTAB_ENOTSUP;
  for (a = 0; a < dim; a++) {
    n[a] = axis[a];
    len += n[a] * n[a];
  }
  if (!(len > 0.0) || !isfinite(len) || !isfinite(magnitude))
    return SPHSTAB_EDOM;
  memset(deviatoric, 0, 9 * sizeof deviatoric[0]);
  if (kind == SPHSTAB_PRESTRESS_NONE)
    return SPHSTAB_OK;
  for (a = 0; a < 3; a++)
    n[a] /= sqrt(len);
  turned(n, m);
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++) {
      double nn = n[a] * n[b];
      sg[3 * a + b] = kind == SPHSTAB_PRESTRESS_UNIAXIAL  ? nn
                      : kind == SPHSTAB_PRESTRESS_BIAXIAL ? (a == b ? 1.0 : 0.0) - nn
                                                          : n[a] * m[b] + m[a] * n[b];
      sg[3 * a + b] *= magnitude;
    }
  tr = (sg[0] + sg[4] + sg[8]) / 3.0;
  for (a = 0; a < 3; a++)
    sg[4 * a] -= tr;
  for (a = 0; a < dim; a++)
    for (b = 0; b < dim; b++)
      deviatoric[3 * a + b] = sg[3 * a + b];
  if (dim == 2)
    deviatoric[8] = -(sg[0] + sg[4]);
  return SPHSTAB_OK;
}
