/* figdata.c: kernel and neighbour-shell data for the documentation's figures (public API). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"

/*
 * Usage:
 *   figdata kernel NAME         q = u/h, W, W', W'' at h = 1, dim 1 (801 points on [0, kappa])
 *   figdata effstress NAME      a pair at separation u with zero-stress spacing h:
 *                               u/h, strain 1 - u/h, sigma/K, -sigma W' / max|W'| and its
 *                               slope d/du (-sigma W') / max|W'| (< 0: negative modulus)
 *   figdata shells NAME HDX     the neighbour shells j dx < kappa h at h/dx = HDX:
 *                               j, u/h, W' h^2, W'' h^3, 1 for odd j (these enter the criterion)
 *   figdata sigma NAME          h/dx, Sigma(h/dx) = sum over odd j of f''(j dx/h), and C_1 Sigma
 *                               = h^3 sum over odd j of W''(j dx), on [0.5, 3.5]
 *   figdata kernels             the names of the kernel table, one a line
 * Units: h = 1 (W, W', W'' in units of h^-1, h^-2, h^-3), K = 1.  Output is
 * whitespace-separated columns under a '#' header, for gnuplot.
 */

static int die(const char *msg, const char *arg)
{
  fprintf(stderr, "figdata: %s%s%s\n", msg, arg ? ": " : "", arg ? arg : "");
  return 1;
}

static const sphstab_kernel *kernel_or_die(const char *name)
{
  const sphstab_kernel *k = sphstab_kernel_find(name);
  if (k == NULL) {
    die("unknown kernel", name);
    exit(1);
  }
  return k;
}

/* W, W', W'' at distance u for h = 1 in 1D. */
static void eval(const sphstab_kernel *k, double u, double *w, double *dw, double *d2w)
{
  if (sphstab_kernel_eval(k, 1, u, 1.0, w, dw, d2w) != SPHSTAB_OK) {
    die("sphstab_kernel_eval failed", NULL);
    exit(1);
  }
}

static int kernel_curve(const sphstab_kernel *k)
{
  double kappa = sphstab_kernel_support(k), w, dw, d2w;
  int i;
  printf("# %s: q = u/h, W, W', W'' (h = 1, dim 1)\n", sphstab_kernel_name(k));
  for (i = 0; i <= 800; i++) {
    double q = kappa * (double)i / 800.0;
    eval(k, q, &w, &dw, &d2w);
    printf("%.6f %.9g %.9g %.9g\n", q, w, dw, d2w);
  }
  return 0;
}

/* The paper's Fig. 4.1: the effective stress -sigma W' of a pair of
 * particles whose zero-stress spacing is h, as the pair is pulled apart
 * (1D: rho proportional to 1/u, so the strain 1 - rho0/rho is 1 - u/h). */
static int effective_stress(const sphstab_kernel *k)
{
  double kappa = sphstab_kernel_support(k), wmax = 0.0, w, dw, d2w;
  int i;
  for (i = 0; i <= 800; i++) {
    eval(k, kappa * (double)i / 800.0, &w, &dw, &d2w);
    wmax = fabs(dw) > wmax ? fabs(dw) : wmax;
  }
  printf("# %s: u/h, strain 1 - u/h, sigma/K, -sigma W'/max|W'|, its slope in u "
         "(zero-stress spacing h)\n",
         sphstab_kernel_name(k));
  for (i = 0; i <= 600; i++) {
    double u = 0.4 + (kappa - 0.4) * (double)i / 600.0, strain = 1.0 - u, sigma = -strain;
    eval(k, u, &w, &dw, &d2w);
    /* d sigma / du = K / h = 1 here, so d(-sigma W')/du = -W' - sigma W''. */
    printf("%.6f %.6f %.9g %.9g %.9g\n", u, strain, sigma, -sigma * dw / wmax,
           (-dw - sigma * d2w) / wmax);
  }
  return 0;
}

static int shells(const sphstab_kernel *k, double hdx)
{
  double kappa = sphstab_kernel_support(k), w, dw, d2w;
  long j;
  printf("# %s at h/dx = %g: j, u/h, W' h^2, W'' h^3, odd\n", sphstab_kernel_name(k), hdx);
  for (j = 1; (double)j < kappa * hdx; j++) {
    double q = (double)j / hdx;
    eval(k, q, &w, &dw, &d2w);
    printf("%ld %.9g %.9g %.9g %d\n", j, q, dw, d2w, (int)(j % 2));
  }
  return 0;
}

static int sigma_curve(const sphstab_kernel *k)
{
  sphstab_kernel_info info;
  int i;
  if (sphstab_kernel_get_info(k, &info) != SPHSTAB_OK)
    return die("sphstab_kernel_get_info failed", NULL);
  printf("# %s: h/dx, Sigma(h/dx) = sum over odd j of f''(j dx/h), C_1 Sigma\n",
         sphstab_kernel_name(k));
  for (i = 0; i <= 1200; i++) {
    double eta = 0.5 + 3.0 * (double)i / 1200.0, sig = sphstab_odd_w2_sum(k, eta);
    printf("%.6f %.9g %.9g\n", eta, sig, info.norm[0] * sig);
  }
  return 0;
}

int main(int argc, char **argv)
{
  if (argc == 2 && strcmp(argv[1], "kernels") == 0) {
    size_t i;
    for (i = 0; i < sphstab_kernel_count(); i++)
      printf("%s\n", sphstab_kernel_name(sphstab_kernel_get(i)));
    return 0;
  }
  if (argc == 3 && strcmp(argv[1], "kernel") == 0)
    return kernel_curve(kernel_or_die(argv[2]));
  if (argc == 3 && strcmp(argv[1], "effstress") == 0)
    return effective_stress(kernel_or_die(argv[2]));
  if (argc == 3 && strcmp(argv[1], "sigma") == 0)
    return sigma_curve(kernel_or_die(argv[2]));
  if (argc == 4 && strcmp(argv[1], "shells") == 0) {
    char *end;
    double hdx = strtod(argv[3], &end);
    if (*end != '\0' || !(hdx > 0.0) || hdx > 100.0)
      return die("h/dx must be a number in (0, 100]", argv[3]);
    return shells(kernel_or_die(argv[2]), hdx);
  }
  return die("usage: figdata kernels, figdata kernel|effstress|sigma NAME, figdata shells NAME HDX",
             NULL);
}
