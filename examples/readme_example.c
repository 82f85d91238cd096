/* readme_example.c: is the paper's scene stable on the square lattice?  (The program shown in README.md.) */
#include <stdio.h>
#include <sphstab.h>

int main(void)
{
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_verdict v;
  double crit, dt_max, theta[2], rate;
  int st;

  sphstab_params_init(&p); /* the paper's scene: cubic kernel, dx = 1, K = 1, dt = 0.1 */
  p.dim = 2;               /* on the square lattice */
  p.density = SPHSTAB_DENSITY_SUMMATION; /* (the paper's neighbour density is 1D only) */
  p.h = 1.3 * p.dx;
  sc = sphstab_scene_alloc(&p, &st);
  if (sc == NULL) {
    fprintf(stderr, "sphstab: %s\n", sphstab_strerror(st));
    return 1;
  }
  /* rho0 = 1.01 rho: strain -0.01, in tension */
  st = sphstab_scene_set_material(sc, 1.01 * sphstab_scene_density(sc), p.bulk_modulus);
  if (st == SPHSTAB_OK)
    st = sphstab_criterion(sc, &crit);
  if (st == SPHSTAB_OK)
    st = sphstab_stability(sc, &v, &dt_max);
  if (st == SPHSTAB_OK)
    st = sphstab_max_growth_k(sc, theta, &rate); /* the fastest mode over the Brillouin zone */
  sphstab_scene_free(sc);
  if (st != SPHSTAB_OK) {
    fprintf(stderr, "sphstab: %s\n", sphstab_strerror(st));
    return 1;
  }
  printf("criterion:% .6E\n", crit);
  printf("verdict: %s\n", sphstab_enum_name(SPHSTAB_ENUM_VERDICT, (int)v));
  printf("dt_max:% .6E\n", dt_max);
  printf("fastest mode:% .6E% .6E\n", theta[0], theta[1]);
  printf("growth rate:% .6E\n", rate);
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "sphstab: write error on standard output\n");
    return 1;
  }
  return 0;
}
