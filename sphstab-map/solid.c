/* solid.c: sphstab-map's elastic solid: --prestress KIND along --prestress-axis with --prestress-magnitude as the library's deviatoric_prestress. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "table.h"

/*
 * The total stress of each kind, with s the magnitude (in units of K, as
 * the map's stresses) and n the unit axis: uniaxial s n n^T, biaxial
 * s (I - n n^T) (equal stress in the plane normal to n), pure shear
 * s (n m^T + m n^T) with m n turned by 90 degrees about z (about x when n
 * is along z).  Its deviator sigma - tr(sigma) I / 3 is the prestress, in
 * the shape the dimension reads (1D xx; 2D the in-plane block and zz =
 * -(xx + yy), plane strain); the isotropic part is the state's own
 * (--at-strain, --stress).
 */

int cli_prestress(options *o)
{
  double n[3] = {0, 0, 0}, m[3], sg[9], len = 0.0, tr;
  int a, b, d = o->p.dim;
  char why[120];
  if (o->prestress == PRESTRESS_NONE) {
    if (o->given[O_PRESTRESS_AXIS] || o->given[O_PRESTRESS_MAGNITUDE])
      return cli_fail(o->given[O_PRESTRESS_AXIS] ? "--prestress-axis" : "--prestress-magnitude",
                      NULL, "applies only with --prestress uniaxial, biaxial or shear");
    return 0;
  }
  if (o->given[O_PRESTRESS_AXIS] && o->naxis != (size_t)d) {
    snprintf(why, sizeof why, "expected %d components (--dim %d), got %zu", d, d, o->naxis);
    return cli_fail("--prestress-axis", NULL, why);
  }
  if (o->prestress == PRESTRESS_SHEAR && d == 1)
    return cli_fail("--prestress shear", NULL, "needs two dimensions (--dim 2 or 3)");
  for (a = 0; a < d; a++) {
    n[a] = o->prestress_axis[a];
    len += n[a] * n[a];
  }
  if (!(len > 0.0) || !isfinite(len))
    return cli_fail("--prestress-axis", NULL, "must be a nonzero finite direction");
  for (a = 0; a < 3; a++)
    n[a] /= sqrt(len);
  if (fabs(n[2]) < 1.0) { /* m: n turned about z */
    double t = hypot(n[0], n[1]);
    m[0] = -n[1] / t;
    m[1] = n[0] / t;
    m[2] = 0.0;
  } else { /* about x */
    m[0] = 0.0;
    m[1] = -n[2];
    m[2] = n[1];
  }
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++) {
      double nn = n[a] * n[b];
      sg[3 * a + b] = o->prestress == PRESTRESS_UNIAXIAL  ? nn
                      : o->prestress == PRESTRESS_BIAXIAL ? (a == b ? 1.0 : 0.0) - nn
                                                          : n[a] * m[b] + m[a] * n[b];
      sg[3 * a + b] *= o->prestress_mag; /* K = 1 */
    }
  tr = (sg[0] + sg[4] + sg[8]) / 3.0;
  for (a = 0; a < 3; a++)
    sg[4 * a] -= tr;
  memset(o->p.deviatoric_prestress, 0, sizeof o->p.deviatoric_prestress);
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++)
      o->p.deviatoric_prestress[3 * a + b] = sg[3 * a + b];
  if (d == 2)
    o->p.deviatoric_prestress[8] = -(sg[0] + sg[4]);
  return 0;
}
