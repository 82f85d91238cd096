/* test_generic1d.c: the generic neighbour-table path equals the 1D fast path to round-off on the chain, over every kernel, form and density. */
#include "generic1d.h"

/*
 * A 1D scene planned for the neighbour table's mode source against the
 * same scene on the 1D shells (tests/generic1d.h, with its tolerances),
 * over every kernel, form and density, three h/dx and two strains.  The
 * fast path's 3x3 continuity spectrum comes from dgeev, which splits the
 * double root 1 of a zero mode by O(sqrt(eps)): 4 sqrt(eps) there.
 */

int main(void)
{
  static const double hdx[] = {0.93, 1.5, 2.37};
  static const double strain[] = {-0.031, 0.023};
  size_t ik, f, d, ih, is;
  char what[128];
  test_begin("generic path = 1D fast path on the chain (every kernel, form, density; h/dx, strain, "
             "viscosity)");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (f = 0; f < 4; f++)
      for (d = 0; d < 3; d++)
        for (ih = 0; ih < 3; ih++)
          for (is = 0; is < 2; is++) {
            sphstab_params p;
            sphstab_params_init(&p);
            p.kernel = sphstab_kernel_get(ik);
            p.form = (sphstab_form)f;
            p.density = (sphstab_density)d;
            p.dx = 0.731;
            p.h = hdx[ih] * p.dx;
            p.mass = 1.37;
            p.bulk_modulus = 2.385;
            p.rho0 = p.mass / p.dx * (1 - strain[is]);
            p.alpha = (ih + is) % 2 ? 0.43 : 0.0;
            p.epsilon = p.alpha > 0 ? 0.01 : 0.0;
            p.dt = 0.05;
            snprintf(what, sizeof what, "%s form %zu density %zu h/dx %g strain %g alpha %g",
                     sphstab_kernel_name(p.kernel), f, d, hdx[ih], strain[is], p.alpha);
            generic_compare(
                &p, p.density == SPHSTAB_DENSITY_CONTINUITY ? 4 * sqrt(DBL_EPSILON) : 0.0, what);
          }
  test_end();
  return check_summary();
}
