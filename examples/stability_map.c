/* stability_map.c: print the stability map of an SPH scene over h/dx and strain. */
#include <stdio.h>
#include <stdlib.h>

#include "sphstab.h"

/* Minimal first version: the paper's scene (cubic, paper form, neighbour
 * density), h/dx from 0.8 to 3.0 across, strain from -0.1 (tension) to
 * +0.1 (compression) down; U unstable for every dt, - marginal, . stable. */
int main(void)
{
  const int nx = 56, ny = 21;
  const double x0 = 0.8, x1 = 3.0, y0 = -0.1, y1 = 0.1;
  sphstab_params p;
  sphstab_scene *s = NULL;
  int i, j, st;

  sphstab_params_init(&p);
  printf("sphstab stability map: kernel cubic, form paper, density neighbour, alpha 0\n");
  printf("U unstable for every dt   - marginal   . stable for dt <= dt_max\n\n");
  printf(" strain  h/dx %.1f%*s%.1f\n", x0, nx - 6, "", x1);
  for (j = 0; j < ny; j++) {
    double strain = y0 + (y1 - y0) * j / (ny - 1);
    printf("%+7.3f  ", strain);
    for (i = 0; i < nx; i++) {
      sphstab_verdict v;
      p.h = p.dx * (x0 + (x1 - x0) * i / (nx - 1));
      p.rho0 = p.mass / p.dx * (1.0 - strain);
      if (s == NULL)
        s = sphstab_scene_alloc(&p, &st);
      else
        st = sphstab_scene_set_params(s, &p);
      if (s == NULL || st != SPHSTAB_OK || sphstab_stability(s, &v, NULL) != SPHSTAB_OK) {
        fprintf(stderr, "stability_map: %s\n", sphstab_strerror(st));
        return 1;
      }
      putchar(v == SPHSTAB_UNSTABLE ? 'U' : v == SPHSTAB_MARGINAL ? '-' : '.');
    }
    putchar('\n');
  }
  sphstab_scene_free(s);
  return 0;
}
