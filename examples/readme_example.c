/* readme_example.c: is the paper's scene stable?  (The program shown in README.md.) */
#include <stdio.h>
#include <sphstab.h>

int main(void)
{
  sphstab_params p;
  sphstab_scene *s;
  sphstab_verdict v;
  double crit, dt_max, theta, rate;
  int status;

  sphstab_params_init(&p); /* cubic kernel, h = dx, strain -0.01 (tension) */
  p.kernel = sphstab_kernel_find("cubic");
  p.h = 1.3 * p.dx;
  s = sphstab_scene_alloc(&p, &status);
  if (s == NULL) {
    fprintf(stderr, "sphstab: %s\n", sphstab_strerror(status));
    return 1;
  }
  sphstab_criterion(s, &crit);
  sphstab_stability(s, &v, &dt_max);
  sphstab_max_growth(s, &theta, &rate);
  printf("criterion T*sum W''(odd) = %.6g\n", crit);
  printf("verdict: %s\n", v == SPHSTAB_UNSTABLE ? "unstable for every dt"
                          : v == SPHSTAB_MARGINAL ? "marginal" : "stable");
  printf("dt_max = %.6g, fastest mode theta = %.6f with growth rate %.6g per unit time\n",
         dt_max, theta, rate);
  sphstab_scene_free(s);
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "sphstab: write error on standard output\n");
    return 1;
  }
  return 0;
}
