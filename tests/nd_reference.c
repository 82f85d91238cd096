/* nd_reference.c: prints the ND oracle's reference values (S, R, criterion, uniform state) for the lead to check the library against (`make nd-reference`). */
#include <stdio.h>

#include "oracle_nd.h"
#include "sphstab.h"

/*
 * Scene: cubic kernel, dx = 1, h = 1.3, mass 1, K = 1, rho0 = 1.05 rho
 * (strain 1 - rho0/rho = -0.05, tension), alpha 0.5, epsilon 0.01,
 * symmetric form, summation density, on every lattice; S and R (row-major,
 * sphstab_rs_k's convention) at three wave vectors theta = k dx each, to 15
 * significant digits (the oracle's error is ~1e-17 of the norms).
 */
int main(void)
{
  static const sphstab_lattice lats[6] = {SPHSTAB_LATTICE_CHAIN, SPHSTAB_LATTICE_SQUARE,
                                          SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_LATTICE_CUBIC,
                                          SPHSTAB_LATTICE_BCC, SPHSTAB_LATTICE_FCC};
  static const int dims[6] = {1, 2, 2, 3, 3, 3};
  static const long double ths[3][3] = {{0.7L, 0.3L, -0.2L}, {OND_PI, 0, 0}, {1.1L, -2.3L, 0.4L}};
  int il, it, a, b;
  for (il = 0; il < 6; il++) {
    sphstab_params p;
    ond_scene o;
    sphstab_params_init(&p);
    p.dim = dims[il];
    p.lattice = lats[il];
    p.dx = 1.0;
    p.h = 1.3;
    p.mass = 1.0;
    p.bulk_modulus = 1.0;
    p.alpha = 0.5;
    p.epsilon = 0.01;
    p.form = SPHSTAB_FORM_SYMMETRIC;
    p.density = SPHSTAB_DENSITY_SUMMATION;
    if (!ond_init(&o, &p, OND_NLAT))
      return 1;
    ond_set_material(&o, o.rho * 1.05L, o.K);
    printf("%s: rho0 = 1.05 rho = %.17Lg; neighbours %d; rho %.15Le sigma %.15Le c %.15Le criterion %.15Le\n",
           o.L->name, o.rho0, o.n, o.rho, o.sigma, o.c, ond_criterion(&o, NULL));
    for (it = 0; it < 3; it++) {
      long double R[9], S[9];
      ond_rs(&o, ths[it], R, S, NULL);
      printf("  theta (");
      for (a = 0; a < o.dim; a++)
        printf("%s%.17Lg", a ? ", " : "", ths[it][a]);
      printf(")\n");
      for (a = 0; a < o.dim; a++) {
        printf("    S[%d] ", a);
        for (b = 0; b < o.dim; b++)
          printf(" % .15Le", S[a * o.dim + b]);
        printf("    R[%d] ", a);
        for (b = 0; b < o.dim; b++)
          printf(" % .15Le", R[a * o.dim + b]);
        printf("\n");
      }
    }
    ond_free(&o);
  }
  return 0;
}
