/* figdata.c: kernel, neighbour-shell and single-scene data for the documentation's figures and checked statements (public API). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"
#include "../examples/finish.h"

/*
 * Usage:
 *   figdata kernel NAME         q = u/h, W, W', W'' at h = 1, dim 1 (801 points on [0, kappa])
 *   figdata effstress NAME      a pair at separation u in [0, kappa h] with zero-stress spacing h:
 *                               u/h, strain 1 - u/h, sigma/K, -sigma W' / max|W'| and its
 *                               slope d/du (-sigma W') / max|W'| (< 0: negative modulus)
 *   figdata shells NAME HDX     the neighbour shells j dx < kappa h at h/dx = HDX:
 *                               j, u/h, W' h^2, W'' h^3, 1 for odd j (these enter the criterion)
 *   figdata sigma NAME          h/dx, Sigma(h/dx) = sum over odd j of f''(j dx/h), and C_1 Sigma
 *                               = h^3 sum over odd j of W''(j dx), on [0.5, 3.5]
 *   figdata kernels             the names of the kernel table, one a line
 *   figdata gaussian CUTOFF [STRAIN [FORM DENSITY]]
 *                               a Gaussian exp(-q^2) truncated at q = CUTOFF (a user kernel,
 *                               sphstab_kernel_alloc, exact f, f', f'', C_d): h/dx, Sigma and
 *                               C_1 Sigma as `sigma` does; with STRAIN, on the maps' grid
 *                               h/dx = 0.80, 0.81, ..., 3.00 instead, with a fourth column:
 *                               the verdict at that strain of the paper's scheme (or of
 *                               FORM and DENSITY), cells made as sphstab-map makes them
 *   figdata amplify NAME HDX STRAIN ALPHA THETA
 *                               the paper's scheme (paper form, neighbour density,
 *                               epsilon 0, c dt/h = 0.1): r dt, s dt^2, the amplification
 *                               matrix A and its eigenvalues at THETA ("pi" allowed)
 *   figdata drift NAME HDX STRAIN ALPHA
 *                               the same scene simulated (periodic chain of 64, the
 *                               integrator) from a 2 dx velocity mode of 1e-10 c: t, the
 *                               2 dx position amplitude from the simulation and from A^n
 *                               (the analysis), both over v0 t (1 for a linear drift)
 *   figdata modes NAME HDX STRAIN ALPHA
 *                               the same scene's modes theta = pi/360 ... pi: theta/pi,
 *                               r dt, s dt^2, the discriminant D = B^2 - C of paper Eq. A.47,
 *                               |lambda_max|; a '#' summary line last
 * Units: h = 1 (W, W', W'' in units of h^-1, h^-2, h^-3), K = 1 (figures);
 * dx = 1, mass 1, K = 1, t in units of dx/c (the scenes).  Output is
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
  /* From u = 0: the compressive branch of negative modulus (u < 0.377 h
   * for the cubic) belongs to the picture as much as the tensile one. */
  for (i = 0; i <= 800; i++) {
    double u = kappa * (double)i / 800.0, strain = 1.0 - u, sigma = -strain;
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

/* The Gaussian exp(-q^2) with exact derivatives, for a user kernel. */
static double gauss_f(double q, void *data)
{
  (void)data;
  return exp(-q * q);
}

static double gauss_df(double q, void *data)
{
  (void)data;
  return -2.0 * q * exp(-q * q);
}

static double gauss_d2f(double q, void *data)
{
  (void)data;
  return (4.0 * q * q - 2.0) * exp(-q * q);
}

/* exp(-q^2) truncated at q = cutoff and normalised over the truncated
 * support in closed form, as the table's Gaussian is at cutoff 3:
 * C_1 = 1/(sqrt(pi) erf K), C_2 = 1/(pi (1 - e^-K^2)),
 * C_3 = 1/(pi^(3/2) erf K - 2 pi K e^-K^2). */
static sphstab_kernel *gaussian_alloc(double cutoff, int *status)
{
  const double pi = 3.14159265358979323846;
  double e = exp(-cutoff * cutoff);
  sphstab_kernel_def def;
  def.name = "gaussian-cutoff";
  def.support = cutoff;
  def.f = gauss_f;
  def.df = gauss_df;
  def.d2f = gauss_d2f;
  def.norm[0] = 1.0 / (sqrt(pi) * erf(cutoff));
  def.norm[1] = 1.0 / (pi * (1.0 - e));
  def.norm[2] = 1.0 / (pi * sqrt(pi) * erf(cutoff) - 2.0 * pi * cutoff * e);
  def.data = NULL;
  return sphstab_kernel_alloc(&def, status);
}

/* A scene of kernel k at h/dx with dx = 1, mass 1, K = 1, the given form
 * and density, epsilon 0, the strain 1 - rho0/rho of the estimator's uniform
 * rho and alpha, and dt = 0.1 h/c (c of the stressed state), as
 * sphstab-map makes its cells.  NULL on failure, with the message
 * printed. */
static sphstab_scene *scheme_scene(const sphstab_kernel *k, double hdx, double strain,
                                   double alpha, sphstab_form form, sphstab_density density,
                                   sphstab_params *out)
{
  sphstab_params p;
  sphstab_scene *sc;
  int st;
  sphstab_params_init(&p);
  p.kernel = k;
  p.h = hdx;
  p.alpha = alpha;
  p.form = form;
  p.density = density;
  p.rho0 = 1.0;
  sc = sphstab_scene_alloc(&p, &st);
  if (sc != NULL) {
    p.rho0 = sphstab_scene_density(sc) * (1.0 - strain);
    if ((st = sphstab_scene_set_params(sc, &p)) == SPHSTAB_OK) {
      p.dt = 0.1 * p.h / sphstab_scene_sound_speed(sc);
      st = sphstab_scene_set_params(sc, &p);
    }
  }
  if (sc == NULL || st != SPHSTAB_OK) {
    die("cannot plan the scene", sphstab_strerror(st));
    sphstab_scene_free(sc);
    return NULL;
  }
  *out = p;
  return sc;
}

/* The paper's scheme: paper form, neighbour density. */
static sphstab_scene *paper_scene(const sphstab_kernel *k, double hdx, double strain,
                                  double alpha, sphstab_params *out)
{
  return scheme_scene(k, hdx, strain, alpha, SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR, out);
}

static const char *const form_names[] = {"paper", "asymmetric", "symmetric", "difference"};
static const char *const density_names[] = {"neighbour", "summation", "continuity"};

/* The index of s in names[0..n-1], -1 if absent. */
static int pick(const char *s, const char *const *names, int n)
{
  int i;
  for (i = 0; i < n; i++)
    if (strcmp(s, names[i]) == 0)
      return i;
  return -1;
}

static const char *verdict_name(sphstab_verdict v)
{
  return v == SPHSTAB_UNSTABLE ? "unstable" : v == SPHSTAB_MARGINAL ? "marginal" : "stable";
}

static int gaussian_cutoff(double cutoff, int with_strain, double strain, sphstab_form form,
                           sphstab_density density)
{
  sphstab_kernel_info info;
  int i, st;
  sphstab_kernel *k = gaussian_alloc(cutoff, &st);
  if (k == NULL)
    return die("sphstab_kernel_alloc failed", sphstab_strerror(st));
  if (sphstab_kernel_get_info(k, &info) != SPHSTAB_OK) {
    sphstab_kernel_free(k);
    return die("sphstab_kernel_get_info failed", NULL);
  }
  if (!with_strain) {
    printf("# gaussian truncated at %g h: h/dx, Sigma(h/dx), C_1 Sigma\n", cutoff);
    for (i = 0; i <= 1200; i++) {
      double eta = 0.5 + 3.0 * (double)i / 1200.0, sig = sphstab_odd_w2_sum(k, eta);
      printf("%.6f %.9g %.9g\n", eta, sig, info.norm[0] * sig);
    }
  } else {
    printf("# gaussian truncated at %g h, form %s, density %s, strain %g: h/dx, Sigma, C_1 Sigma, "
           "verdict\n",
           cutoff, form_names[form], density_names[density], strain);
    for (i = 0; i <= 220; i++) {
      double eta = 0.8 + (double)i / 100.0, sig = sphstab_odd_w2_sum(k, eta);
      sphstab_params p;
      sphstab_verdict v;
      sphstab_scene *sc = scheme_scene(k, eta, strain, 0.0, form, density, &p);
      if (sc == NULL || sphstab_stability(sc, &v, NULL) != SPHSTAB_OK) {
        sphstab_scene_free(sc);
        sphstab_kernel_free(k);
        return 1;
      }
      printf("%.2f %.9g %.9g %s\n", eta, sig, info.norm[0] * sig, verdict_name(v));
      sphstab_scene_free(sc);
    }
  }
  sphstab_kernel_free(k);
  return 0;
}

static int amplify(const sphstab_kernel *k, double hdx, double strain, double alpha, double theta)
{
  sphstab_params p;
  double r, s, a[9], re[3], im[3];
  size_t n, m, i;
  sphstab_verdict v;
  sphstab_scene *sc = paper_scene(k, hdx, strain, alpha, &p);
  if (sc == NULL)
    return 1;
  if (sphstab_rs(sc, theta, &r, &s) != SPHSTAB_OK ||
      sphstab_amplification(sc, theta, a, &n) != SPHSTAB_OK ||
      sphstab_eigenvalues(sc, theta, re, im, &m) != SPHSTAB_OK ||
      sphstab_stability(sc, &v, NULL) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return die("the analysis failed", NULL);
  }
  printf("# %s, h/dx %g, strain %g, alpha %g, paper form, neighbour density, c dt/h = 0.1\n",
         sphstab_kernel_name(k), hdx, strain, alpha);
  printf("verdict %s\ntheta %.17g\ndt %.17g\nr_dt %.6e\ns_dt2 %.6e\n", verdict_name(v), theta,
         p.dt, r * p.dt, s * p.dt * p.dt);
  for (i = 0; i < n; i++)
    printf("A_row%zu %.17g %.17g\n", i + 1, a[i * n], a[i * n + 1]);
  for (i = 0; i < m; i++)
    printf("lambda%zu %.17g %+.3g i\n", i + 1, re[i], im[i]);
  sphstab_scene_free(sc);
  return 0;
}

/* A 2 dx velocity mode on a periodic chain, simulated, against the
 * analysis' A^n applied to the same start: the displacement amplitude of
 * the 2 dx mode over v0 t. */
static int drift(const sphstab_kernel *k, double hdx, double strain, double alpha)
{
  const size_t n = 64, kmode = n / 2, nsteps = 4000, every = 400;
  sphstab_params p;
  double a[9], u[2] = {0.0, 0.0}, v0, c, *x;
  size_t na, step;
  int st;
  sphstab_sim *sim;
  sphstab_scene *sc = paper_scene(k, hdx, strain, alpha, &p);
  if (sc == NULL)
    return 1;
  c = sphstab_scene_sound_speed(sc);
  v0 = 1e-10 * c;
  if (sphstab_amplification(sc, 3.14159265358979323846, a, &na) != SPHSTAB_OK || na != 2) {
    sphstab_scene_free(sc);
    return die("the analysis failed", NULL);
  }
  sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, &st);
  x = malloc((nsteps + 1) * sizeof *x);
  if (sim == NULL || x == NULL ||
      sphstab_sim_add_mode(sim, kmode, v0, 0.0, SPHSTAB_FIELD_VELOCITY) != SPHSTAB_OK ||
      (st = sphstab_sim_record(sim, nsteps, SPHSTAB_RECORD_MODE_POSITION, kmode, x, &step)) !=
          SPHSTAB_OK) {
    die("the simulation failed", sphstab_strerror(st));
    sphstab_sim_free(sim);
    sphstab_scene_free(sc);
    free(x);
    return 1;
  }
  printf("# %s, h/dx %g, strain %g, alpha %g, paper form, neighbour density, c dt/h = 0.1, "
         "periodic chain of %zu, 2 dx velocity mode v0 = 1e-10 c\n"
         "# t [dx/c], 2 dx displacement / (v0 t): simulated, A^n U0 (analysis)\n",
         sphstab_kernel_name(k), hdx, strain, alpha, n);
  u[0] = v0; /* U = (dv^{n-1/2}, dx^n) */
  for (step = 1; step <= nsteps; step++) {
    double t = (double)step * p.dt, v = a[0] * u[0] + a[1] * u[1], y = a[2] * u[0] + a[3] * u[1];
    u[0] = v;
    u[1] = y;
    if (step % every == 0)
      printf("%.6g %.9f %.9f\n", t * c / p.dx, x[step] / (v0 * t), u[1] / (v0 * t));
  }
  sphstab_sim_free(sim);
  sphstab_scene_free(sc);
  free(x);
  return 0;
}

static int modes(const sphstab_kernel *k, double hdx, double strain, double alpha)
{
  sphstab_params p;
  sphstab_verdict v;
  double lmax = 0.0, smax = -HUGE_VAL;
  size_t npos = 0, i, nmode = 360;
  sphstab_scene *sc = paper_scene(k, hdx, strain, alpha, &p);
  if (sc == NULL)
    return 1;
  printf("# %s, h/dx %g, strain %g, alpha %g, paper form, neighbour density, c dt/h = 0.1\n"
         "# theta/pi, r dt, s dt^2, D = s dt^2 + ((s dt^2 - r dt)/2)^2 (paper A.50), |lambda_max|\n",
         sphstab_kernel_name(k), hdx, strain, alpha);
  for (i = 1; i <= nmode; i++) {
    double theta = 3.14159265358979323846 * (double)i / (double)nmode, r, s, g, rdt, sdt2, d;
    if (sphstab_rs(sc, theta, &r, &s) != SPHSTAB_OK ||
        sphstab_growth_factor(sc, theta, &g) != SPHSTAB_OK) {
      sphstab_scene_free(sc);
      return die("the analysis failed", NULL);
    }
    rdt = r * p.dt;
    sdt2 = s * p.dt * p.dt;
    d = sdt2 + 0.25 * (sdt2 - rdt) * (sdt2 - rdt);
    npos += d > 0.0;
    lmax = g > lmax ? g : lmax;
    smax = s > smax ? s : smax;
    printf("%.6f %.6e %.6e %.6e %.17g\n", (double)i / (double)nmode, rdt, sdt2, d, g);
  }
  if (sphstab_stability(sc, &v, NULL) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return die("the analysis failed", NULL);
  }
  printf("# verdict %s; modes %zu, D > 0 at %zu; max s dt^2 %.3e; max |lambda| %.17g\n",
         verdict_name(v), nmode, npos, smax * p.dt * p.dt, lmax);
  sphstab_scene_free(sc);
  return 0;
}

/* A number argument in [lo, hi]; "pi" is accepted when pi_ok. */
static int arg_number(const char *s, double lo, double hi, int pi_ok, double *x)
{
  char *end;
  if (pi_ok && strcmp(s, "pi") == 0) {
    *x = 3.14159265358979323846;
    return 1;
  }
  *x = strtod(s, &end);
  return end != s && *end == '\0' && *x >= lo && *x <= hi;
}

/* The scene arguments NAME HDX STRAIN ALPHA of amplify, drift and modes. */
static int scene_args(char **argv, const sphstab_kernel **k, double *hdx, double *strain,
                      double *alpha)
{
  *k = kernel_or_die(argv[0]);
  if (!arg_number(argv[1], 0.1, 100.0, 0, hdx))
    return die("h/dx must be a number in [0.1, 100]", argv[1]);
  if (!arg_number(argv[2], -0.5, 0.5, 0, strain))
    return die("the strain must be a number in [-0.5, 0.5]", argv[2]);
  if (!arg_number(argv[3], 0.0, 100.0, 0, alpha))
    return die("alpha must be a number in [0, 100]", argv[3]);
  return 0;
}

/* The command named on the command line; its exit status. */
static int run(int argc, char **argv)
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
  if ((argc == 3 || argc == 4 || argc == 6) && strcmp(argv[1], "gaussian") == 0) {
    double cutoff, strain = 0.0;
    int form = 0, density = 0;
    if (!arg_number(argv[2], 0.5, 12.0, 0, &cutoff))
      return die("the cutoff must be a number in [0.5, 12]", argv[2]);
    if (argc >= 4 && !arg_number(argv[3], -0.5, 0.5, 0, &strain))
      return die("the strain must be a number in [-0.5, 0.5]", argv[3]);
    if (argc == 6 && (form = pick(argv[4], form_names, 4)) < 0)
      return die("unknown form (paper, asymmetric, symmetric, difference)", argv[4]);
    if (argc == 6 && (density = pick(argv[5], density_names, 3)) < 0)
      return die("unknown density (neighbour, summation, continuity)", argv[5]);
    return gaussian_cutoff(cutoff, argc >= 4, strain, (sphstab_form)form,
                           (sphstab_density)density);
  }
  if ((argc == 6 || argc == 7) &&
      (strcmp(argv[1], "drift") == 0 || strcmp(argv[1], "modes") == 0 ||
       strcmp(argv[1], "amplify") == 0)) {
    const sphstab_kernel *k;
    double hdx, strain, alpha, theta;
    int amp = strcmp(argv[1], "amplify") == 0;
    if (argc != (amp ? 7 : 6))
      return die("wrong number of arguments for", argv[1]);
    if (scene_args(argv + 2, &k, &hdx, &strain, &alpha) != 0)
      return 1;
    if (amp) {
      if (!arg_number(argv[6], 0.0, 3.14159265358979323846, 1, &theta))
        return die("theta must be a number in [0, pi] or pi", argv[6]);
      return amplify(k, hdx, strain, alpha, theta);
    }
    return strcmp(argv[1], "drift") == 0 ? drift(k, hdx, strain, alpha)
                                         : modes(k, hdx, strain, alpha);
  }
  return die("usage: figdata kernels, figdata kernel|effstress|sigma NAME, figdata shells NAME HDX,"
             " figdata gaussian CUTOFF [STRAIN [FORM DENSITY]], figdata amplify NAME HDX STRAIN ALPHA THETA,"
             " figdata drift|modes NAME HDX STRAIN ALPHA",
             NULL);
}

int main(int argc, char **argv)
{
  int rc = run(argc, argv);
  return finish_output("figdata") != 0 ? 1 : rc;
}
