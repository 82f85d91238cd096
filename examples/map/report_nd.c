/* report_nd.c: stability_map --report in 2D/3D: the fastest mode as a wave vector, and each mode's R, S, matrix and eigenvalues. */
#include <math.h>
#include <stdio.h>

#include "map.h"

/*
 * The 2D/3D forms of report.c's lines, from the _k functions: a mode is a
 * wave vector theta[dim] (theta_a = k_a dx), r and s are the dim x dim
 * matrices R and S of sphstab_rs_k, and the mode's verdict is the
 * library's (sphstab_cell_eval at that mode: the largest eigenvalue of S
 * by the library's round-off rule).  Same "key: value" lines, a vector or
 * a matrix row as numbers separated by spaces.
 */

static const char *mode_text_nd[] = {
    "stable (S(k) negative definite and dt within this mode's limit)",
    ("marginal (the largest eigenvalue of S(k) zero to round-off: neutral; dt within this "
     "mode's limit)"),
    "unstable-dt (unstable at this time step: dt above this mode's limit)",
    "unstable (S(k) has an eigenvalue > 0: this mode grows for every dt and viscosity)"};

/* "key: x y z" with n numbers in their shortest exact form, scaled by f. */
static void numbers(const char *key, const double *x, size_t n, double f, const char *comment)
{
  size_t i;
  printf("%s:", key);
  for (i = 0; i < n; i++) {
    char buf[40];
    map_format_double(buf, sizeof buf, f * x[i]);
    printf(" %s", buf);
  }
  printf("%s%s%s\n", comment ? " (" : "", comment ? comment : "", comment ? ")" : "");
}

/* The rows of an n x n row-major matrix as key_row_1, key_row_2, ... */
static void matrix(const char *key, const double *a, size_t n)
{
  size_t i;
  for (i = 0; i < n; i++) {
    char k[64];
    snprintf(k, sizeof k, "%s_row_%zu", key, i + 1);
    numbers(k, a + i * n, n, 1.0, NULL);
  }
}

void map_report_fastest_nd(const sphstab_scene *sc, const sphstab_cell *cl)
{
  size_t d = sphstab_scene_dim(sc);
  numbers("fastest_theta", cl->theta, d, 1.0, "theta_a = k_a dx of the fastest-growing mode");
  numbers("fastest_theta_over_pi", cl->theta, d, 1.0 / M_PI, NULL);
}

int map_report_mode_nd(const sphstab_scene *sc, const double *theta_pi)
{
  double theta[3] = {0.0, 0.0, 0.0}, r[9], s[9], g, f, sd;
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER];
  char basis[160];
  size_t d = sphstab_scene_dim(sc), n, ne, i;
  sphstab_cell cl;
  int st;
  for (i = 0; i < d; i++)
    theta[i] = theta_pi[i] == 1.0 ? M_PI : M_PI * theta_pi[i];
  if ((st = sphstab_rs_k(sc, theta, r, s)) != SPHSTAB_OK ||
      (st = sphstab_cell_eval(sc, theta, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH, &cl)) !=
          SPHSTAB_OK ||
      (st = sphstab_amplification_k(sc, theta, a, &n)) != SPHSTAB_OK ||
      (st = sphstab_eigenvalues_k(sc, theta, re, im, &ne)) != SPHSTAB_OK ||
      (st = sphstab_growth_factor_k(sc, theta, &f)) != SPHSTAB_OK ||
      (st = sphstab_growth_rate_k(sc, theta, &g)) != SPHSTAB_OK ||
      (st = sphstab_growth_semidiscrete_k(sc, theta, &sd)) != SPHSTAB_OK)
    return st;
  printf("\n");
  numbers("mode_theta_over_pi", theta, d, 1.0 / M_PI, NULL);
  numbers("mode_theta", theta, d, 1.0, "k_a dx");
  matrix("mode_R", r, d);
  matrix("mode_S", s, d);
  printf("mode_verdict: %s\n", mode_text_nd[cl.verdict]);
  {
    char buf[40];
    map_format_double(buf, sizeof buf, cl.dt_max);
    printf("mode_dt_max: %s (this mode's limit)\n", buf);
  }
  printf("mode_amplification: %zu x %zu, row-major, basis %s\n", n, n,
         map_basis_words(sc, basis, sizeof basis));
  matrix("mode_amplification", a, n);
  for (i = 0; i < ne; i++) {
    char key[64], comment[64], mod[40];
    map_format_double(mod, sizeof mod, hypot(re[i], im[i]));
    snprintf(key, sizeof key, "mode_eigenvalue_%zu", i + 1);
    snprintf(comment, sizeof comment, "re im; |lambda| = %s", mod);
    {
      double z[2];
      z[0] = re[i];
      z[1] = im[i];
      numbers(key, z, 2, 1.0, comment);
    }
  }
  numbers("mode_growth_factor", &f, 1, 1.0, "|lambda_max| per step");
  numbers("mode_growth_rate", &g, 1, 1.0, "ln|lambda_max| / dt");
  numbers("mode_growth_semidiscrete", &sd, 1, 1.0, "dt -> 0");
  return SPHSTAB_OK;
}
