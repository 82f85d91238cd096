/* solid.h: the elastic solid's part of a plan: whether parameters describe a solid, its stress block, and its tensor coefficients (not installed). */
#ifndef SPHSTAB_PLAN_SOLID_H
#define SPHSTAB_PLAN_SOLID_H

#include "core/internal.h"

/* 1 when p is an elastic solid: G > 0 or a deviatoric prestress S0 != 0
 * (only then does the state carry the stress block; a fluid's orders,
 * matrices and answers are those of the scalar stress). */
SPHSTAB_HIDDEN int sphstab__params_solid(const sphstab_params *p);

/* The components of the stress block in dim dimensions (1, 3, 6), and the
 * tensor index pair (a, b) of component c: diagonal first (1D xx; 2D xx,
 * yy, xy; 3D xx, yy, zz, xy, xz, yz). */
static inline int sphstab__solid_ns(int dim) { return dim == 1 ? 1 : dim == 2 ? 3 : 6; }
static inline void sphstab__solid_pair(int dim, int c, int *a, int *b)
{
  static const int pa[6] = {0, 1, 2, 0, 0, 1}, pb[6] = {0, 1, 2, 1, 2, 2};
  if (dim == 2 && c == 2) {
    *a = 0;
    *b = 1;
    return;
  }
  *a = pa[c];
  *b = pb[c];
}

/* The solid's coefficients (core/internal.h's sphstab__solidc) in scene
 * units for the parameters p (form, remedies, dim), the artificial stress
 * planned (as_on), the mass m, uniform density rho, the isotropic stress T
 * and its derivative dsig = d sigma_iso / d rho of the EOS, the shear
 * modulus G and the deviatoric prestress S0 (row-major 3 x 3, only the
 * entries dim reads) in scene units.  SPHSTAB_EDOM when a coefficient is
 * not finite, or with per-particle artificial stress (as_frozen 0) when a
 * principal stress of sigma0 = T I + S0 is 0 to round-off (64 eps of the
 * largest in magnitude, or all of them 0): the principal-stress map
 * g(lambda) = kappa(lambda) lambda is not differentiable there. */
SPHSTAB_HIDDEN int sphstab__solid_coefs(const sphstab_params *p, int as_on, double m, double rho,
                                        double T, double dsig, double G, const double *S0,
                                        sphstab__solidc *o);

#endif
