/* report.c: sphstab-map --report: everything the library knows about one scene, in 1D, 2D and 3D. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

/*
 * Every number comes from the library: the state from the scene (a stress
 * and sound speed through sphstab_material_from_stress), the verdicts,
 * dt_max, criterion and fastest mode from one sphstab_cell_eval, the
 * long-wave speed from sphstab_long_wave_speed, and per mode r and s (R
 * and S in 2D/3D), the amplification matrix, its eigenvalues and the rates
 * from the _k functions.  Lines are "key: value", the value a number
 * (shortest exact form), a vector or a word, maybe a comment in
 * parentheses, so that a script reads them with awk -F': '.
 */

/* "key: x y z" with n numbers in their shortest exact form, times f, and a comment. */
static void numbers(const char *key, const double *x, size_t n, double f, const char *comment)
{
  size_t i;
  printf("%s:", key);
  for (i = 0; i < n; i++) {
    char buf[40];
    cli_format_double(buf, sizeof buf, f * x[i]);
    printf(" %s", buf);
  }
  printf("%s%s%s\n", comment ? " (" : "", comment ? comment : "", comment ? ")" : "");
}

static void num(const char *key, double x, const char *comment)
{
  numbers(key, &x, 1, 1.0, comment);
}

/* The rows of an n x n row-major matrix as key_row_1, key_row_2, ... */
static void matrix(const char *key, const double *a, size_t n)
{
  size_t i;
  char k[64];
  for (i = 0; i < n; i++) {
    snprintf(k, sizeof k, "%s_row_%zu", key, i + 1);
    numbers(k, a + i * n, n, 1.0, NULL);
  }
}

/* The scene of the options: geometry first (its density fixes rho0 for a
 * strain, and K and rho0 for a stress), then the material, then dt. */
static sphstab_scene *report_scene(const options *o, sphstab_params *p, int *st)
{
  sphstab_scene *sc;
  double rho0, K = 1.0;
  *p = o->p;
  p->dx = p->mass = p->rho0 = p->bulk_modulus = p->dt = 1.0;
  p->h = cli_h(o, p->kernel, o->hdx[0]);
  if ((*st = sphstab_params_check(p)) != SPHSTAB_OK || (sc = sphstab_scene_alloc(p, st)) == NULL)
    return NULL;
  rho0 = sphstab_scene_density(sc) * (1.0 - o->at_strain);
  if (o->given[O_STRESS])
    *st = sphstab_material_from_stress(sc, o->stress, o->sound_speed, &rho0, &K);
  if (*st == SPHSTAB_OK && (*st = sphstab_scene_set_material(sc, rho0, K)) == SPHSTAB_OK) {
    sphstab_scene_get_params(sc, p);
    p->dt = o->given[O_DT] ? o->dt : o->cfl * p->h / sphstab_scene_sound_speed(sc);
    *st = sphstab_scene_set_params(sc, p);
  }
  if (*st == SPHSTAB_OK)
    return sc;
  sphstab_scene_free(sc);
  return NULL;
}

static void print_scene(const options *o, const sphstab_scene *sc, const sphstab_params *p)
{
  static const char *const K_words[] = {"K in sigma = -K (1 - rho0/rho)",
                                        "K in P = (K/gamma) ((rho/rho0)^gamma - 1) + P_b",
                                        "K in P = K (rho/rho0)^gamma"};
  double c = sphstab_scene_sound_speed(sc), T = sphstab_scene_stress(sc), hdx = p->h / p->dx;
  printf("sphstab report: one scene (units: dx = 1, mass = 1)\n");
  printf("kernel: %s (support %g h)\n", sphstab_kernel_name(p->kernel),
         sphstab_kernel_support(p->kernel));
  printf("form: %s\ndensity: %s\ndim: %d\nlattice: %s\n", cli_enum(SPHSTAB_ENUM_FORM, p->form),
         cli_enum(SPHSTAB_ENUM_DENSITY, p->density), p->dim,
         cli_enum(SPHSTAB_ENUM_LATTICE, sphstab_scene_lattice(sc)));
  num("h_over_dx", hdx, NULL);
  num("h_support_radius_over_dx", sphstab_kernel_support(p->kernel) * hdx,
      "H = kappa h: GADGET's h, SWIFT's H");
  num("h_dehnen_aly_over_dx", hdx / sphstab_h_from_dehnen_aly(p->kernel, p->dim, 1.0),
      "Dehnen & Aly's h: twice the standard deviation");
  printf("shells: %zu%s\n", sphstab_scene_shells(sc),
         sphstab_scene_shells(sc) == 0 ? " (warning: no neighbour within the support)" : "");
  if (o->given[O_STRESS]) {
    num("given_stress", o->stress, "T, positive in tension");
    num("given_sound_speed", o->sound_speed, "c: K = c^2 rho - T, rho0 = c^2 rho^2 / K");
  } else {
    num("strain", o->at_strain, "1 - rho0/rho, negative in tension; K = 1");
  }
  num("rho0", p->rho0, NULL);
  num("bulk_modulus", p->bulk_modulus, K_words[p->eos]);
  num("rho", sphstab_scene_density(sc), "the estimator's uniform density");
  num("stress", T, T > 0.0 ? "tension" : T < 0.0 ? "compression" : "unstressed");
  num("sound_speed", c,
      p->eos == SPHSTAB_EOS_LINEAR ? "c^2 = K rho0 / rho^2" : "c^2 = -d sigma / d rho");
  num("alpha", p->alpha, NULL);
  num("epsilon", p->epsilon, NULL);
  if (!cli_schemes_default(o)) { /* the schemes, unless all at their default */
    num("as_epsilon", p->as_epsilon, "artificial stress R = -as_epsilon sigma/rho^2 in tension");
    num("as_epsilon_c", p->as_epsilon_c, "R = +as_epsilon_c sigma/rho^2 in compression");
    num("as_n", p->as_n, "the exponent of f = W(r)/W(dp)");
    num("as_dp", p->as_dp, p->as_dp > 0.0 ? "dp" : "0: dp = dx");
    printf("as_frozen: %d (%s)\n", p->as_frozen,
           p->as_frozen ? "R frozen at the uniform state" : "R per particle, as PySPH");
    num("xsph_epsilon", p->xsph_epsilon, "XSPH velocity smoothing");
    printf("eos: %s\n", cli_enum(SPHSTAB_ENUM_EOS, p->eos));
    num("gamma", p->gamma, NULL);
    num("background_pressure", p->background_pressure, "P_b of the Tait EOS");
    printf("integrator: %s\n", cli_enum(SPHSTAB_ENUM_INTEGRATOR, p->integrator));
  }
  if (o->given[O_SHEAR_MODULUS] || o->prestress != PRESTRESS_NONE) {
    num("shear_modulus", p->shear_modulus, "G of the elastic solid");
    matrix("deviatoric_prestress", p->deviatoric_prestress, 3);
  }
  num("dt", p->dt, NULL);
  num("cfl", c * p->dt / p->h, "c dt / h");
}

static void print_cell(const sphstab_scene *sc, const sphstab_params *p, const sphstab_cell *cl)
{
  static const char *const verdicts[] = {
      "stable (at this time step: dt <= dt_max)",
      "marginal (a neutral mode, no exponential growth; dt <= dt_max)",
      "unstable-dt (unstable at this time step: dt > dt_max; stable for dt <= dt_max)",
      "unstable (for every dt and viscosity: s > 0 for some mode)",
      "unstable (for every dt and viscosity: S(k) has an eigenvalue > 0 at some mode)"};
  static const char *const signs[2][3] = {
      {"the 2 dx mode is stable for small enough dt", "zero to round-off: the 2 dx mode is neutral",
       "the 2 dx mode grows for every dt and viscosity"},
      {"the zone-boundary modes are stable for small enough dt",
       "zero to round-off: the zone-boundary modes are neutral",
       "a zone-boundary mode grows for every dt and viscosity"}};
  double c = sphstab_scene_sound_speed(sc), lw;
  int st, nd = p->dim > 1;
  printf("verdict: %s\n", verdicts[cl->verdict + (nd && cl->verdict == SPHSTAB_CELL_UNSTABLE)]);
  printf("scene_verdict: %s (for every dt)\n", cli_enum(SPHSTAB_ENUM_VERDICT, cl->scene_verdict));
  num("dt_max", cl->dt_max, isinf(cl->dt_max) ? "no mode limits dt" : NULL);
  num("dt_max_cfl", cl->dt_max * c / p->h, "c dt_max / h");
  num("criterion", cl->criterion,
      nd ? "the largest (c_T T / 4) T(K) at the zone-boundary modes K" : "c_T T sum_odd W''(j dx)");
  printf("criterion_sign: %d (%s)\n", cl->criterion_sign, signs[nd][cl->criterion_sign + 1]);
  numbers("fastest_theta", cl->theta, (size_t)p->dim, 1.0,
          nd ? "theta_a = k_a dx of the fastest-growing mode"
             : "theta = k dx of the fastest-growing mode");
  if (nd)
    numbers("fastest_theta_over_pi", cl->theta, (size_t)p->dim, 1.0 / M_PI, NULL);
  else /* theta / pi, as the 1D report has always divided */
    num("fastest_theta_over_pi", cl->theta[0] / M_PI, NULL);
  num("growth_rate", cl->rate, "ln|lambda_max| / dt, per unit time");
  num("growth_rate_c_dx", cl->rate / c, "in units of c/dx");
  if (nd) {
    printf("long_wave_speed: none (1D only: in 2D/3D it depends on the direction)\n");
  } else if ((st = sphstab_long_wave_speed(sc, &lw)) == SPHSTAB_OK) {
    num("long_wave_speed", lw, "the discrete scheme's, theta -> 0");
    num("long_wave_speed_over_c", lw / c, NULL);
  } else {
    printf("long_wave_speed: none (%s)\n",
           st == SPHSTAB_EDOM ? "long waves grow: s > 0 as theta -> 0" : sphstab_strerror(st));
  }
}

/* The mode theta (radians; over_pi: theta/pi in 1D): r, s (R, S), the
 * verdict, the matrix, eigenvalues and rates.  0, or a status with
 * *failed the quantity that could not be computed. */
/* An elastic solid's effective stiffness S_eff at theta: its eigenvalues
 * and whether they flutter, both the library's (the verdict's round-off
 * rule); without viscosity the verdict counts flutter as growth.  Returns
 * 1 for flutter. */
static int print_stiffness(const sphstab_scene *sc, const double *theta, size_t d)
{
  double wr[3], wi[3];
  size_t i;
  int flutter = 0;
  char key[64];
  if (sphstab_stiffness_eigenvalues_k(sc, theta, wr, wi, &flutter) != SPHSTAB_OK)
    return 0;
  for (i = 0; i < d; i++) {
    double z[2] = {wr[i], wi[i]};
    snprintf(key, sizeof key, "mode_S_eff_eigenvalue_%zu", i + 1);
    numbers(key, z, 2, 1.0, "re im");
  }
  printf("mode_flutter: %s\n",
         flutter ? "yes (S_eff has complex eigenvalues: grows without viscosity)" : "no");
  return flutter;
}

static int print_mode(const sphstab_scene *sc, const double *theta, double over_pi,
                      const char **failed)
{
  static const char *const verdicts[2][4] = {
      {"stable (s < 0 and dt within this mode's limit)",
       "marginal (s zero to round-off: neutral; dt within this mode's limit)",
       "unstable-dt (unstable at this time step: dt above this mode's limit)",
       "unstable (s > 0: this mode grows for every dt and viscosity)"},
      {"stable (S(k) negative definite and dt within this mode's limit)",
       "marginal (the largest eigenvalue of S(k) zero to round-off: neutral; dt within this mode's "
       "limit)",
       "unstable-dt (unstable at this time step: dt above this mode's limit)",
       "unstable (S(k) has an eigenvalue > 0: this mode grows for every dt and viscosity)"}};
  double r[9], s[9], bound = 0.0, g, f, sd, z[2];
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER];
  size_t d = sphstab_scene_dim(sc), n, ne, i;
  char basis[160], key[64], comment[64], mod[40];
  sphstab_cell cl;
  sphstab_params p;
  int st, solid, k, flutter = 0;
  sphstab_scene_get_params(sc, &p);
  solid = p.shear_modulus > 0.0;
  for (k = 0; k < 9; k++)
    solid |= p.deviatoric_prestress[k] != 0.0;
  if ((*failed = "r and s", st = sphstab_rs_k(sc, theta, r, s)) != SPHSTAB_OK ||
      (d == 1 && (st = sphstab_s_roundoff(sc, fabs(remainder(theta[0], 2.0 * M_PI)), &bound))) ||
      (*failed = "its verdict",
       st = sphstab_cell_eval(sc, theta, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH, &cl)) ||
      (*failed = "the amplification matrix", st = sphstab_amplification_k(sc, theta, a, &n)) ||
      (*failed = "its eigenvalues", st = sphstab_eigenvalues_k(sc, theta, re, im, &ne)) ||
      (*failed = "its growth factor", st = sphstab_growth_factor_k(sc, theta, &f)) ||
      (*failed = "its growth rate", st = sphstab_growth_rate_k(sc, theta, &g)) ||
      (*failed = "its semi-discrete rate", st = sphstab_growth_semidiscrete_k(sc, theta, &sd)))
    return st;
  printf("\n");
  if (d == 1) { /* theta / pi as given (the nD report multiplies by 1 / pi) */
    num("mode_theta_over_pi", over_pi, NULL);
    num("mode_theta", theta[0], "k dx");
    num("mode_r", r[0], "viscous damping");
    num("mode_s", s[0],
        s[0] > bound    ? "grows for every dt"
        : s[0] < -bound ? "restoring"
                        : "zero to round-off");
    num("mode_s_roundoff", bound, "|s| at or below it is 0 to double precision");
  } else {
    numbers("mode_theta_over_pi", theta, d, 1.0 / M_PI, NULL);
    numbers("mode_theta", theta, d, 1.0, "k_a dx");
    matrix("mode_R", r, d);
    matrix("mode_S", s, d);
  }
  if (solid)
    flutter = print_stiffness(sc, theta, d);
  printf("mode_verdict: %s\n",
         flutter && cl.verdict == SPHSTAB_CELL_UNSTABLE
             ? "unstable (S_eff has complex eigenvalues: this mode flutters and grows for every dt)"
             : verdicts[d > 1][cl.verdict]);
  num("mode_dt_max", cl.dt_max, "this mode's limit");
  printf("mode_amplification: %zu x %zu, row-major, basis %s\n", n, n,
         cli_basis_words(sc, basis, sizeof basis));
  matrix("mode_amplification", a, n);
  for (i = 0; i < ne; i++) {
    z[0] = re[i];
    z[1] = im[i];
    cli_format_double(mod, sizeof mod, hypot(re[i], im[i]));
    snprintf(key, sizeof key, "mode_eigenvalue_%zu", i + 1);
    snprintf(comment, sizeof comment, "re im; |lambda| = %s", mod);
    numbers(key, z, 2, 1.0, comment);
  }
  num("mode_growth_factor", f, "|lambda_max| per step");
  num("mode_growth_rate", g, "ln|lambda_max| / dt");
  num("mode_growth_semidiscrete", sd, "dt -> 0");
  return SPHSTAB_OK;
}

/* Mode theta (radians); 0, or 1 after a message naming what is behind the
 * failure: the time step for what depends on it, else the mode. */
static int report_mode(const options *o, const sphstab_scene *sc, const double *theta)
{
  const char *failed, *opt;
  char msg[200];
  int st = print_mode(sc, theta, theta[0] / M_PI, &failed);
  if (st == SPHSTAB_OK)
    return 0;
  opt = strcmp(failed, "r and s") != 0 && strcmp(failed, "its verdict") != 0
            ? (o->given[O_DT] ? "--dt" : "--cfl")
        : o->given[O_AT_THETA] ? "--at-theta"
                               : "--report";
  snprintf(msg, sizeof msg, "%s of the mode theta/pi = %.17g%s cannot be computed%s: %s", failed,
           theta[0] / M_PI, sphstab_scene_dim(sc) > 1 ? ", ..." : "",
           opt[2] == 'd' || opt[2] == 'c' ? " at this time step" : "", sphstab_strerror(st));
  cli_fail(opt, NULL, msg);
  return 1;
}

/* Mode t: dim values theta/pi, 1 meaning pi exactly. */
static int report_mode_pi(const options *o, const sphstab_scene *sc, const double *t)
{
  double th[3] = {0.0, 0.0, 0.0};
  size_t i;
  for (i = 0; i < sphstab_scene_dim(sc); i++)
    th[i] = t[i] == 1.0 ? M_PI : M_PI * t[i];
  return report_mode(o, sc, th);
}

int cli_report(const options *o)
{
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_cell cl;
  size_t i, d = (size_t)o->p.dim;
  double fast[3], pi1 = 1.0;
  int st;
  if ((sc = report_scene(o, &p, &st)) == NULL ||
      (st = sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &cl))) {
    const char *field = NULL, *reason = NULL, *opt;
    p.dt = 1.0; /* dt follows the state: its own failures are the scene's */
    sphstab_params_check_field(&p, &field, &reason);
    if (field == NULL && st == SPHSTAB_EDOM && !p.as_frozen &&
        (p.as_epsilon > 0.0 || p.as_epsilon_c > 0.0) &&
        (p.shear_modulus > 0.0 || o->prestress != PRESTRESS_NONE)) {
      /* The one EDOM of planning that the parameter check cannot see
       * (analysis.h, sphstab_scene_alloc). */
      field = "as_frozen";
      reason = "per-particle artificial stress has no derivative where a principal stress is 0 "
               "(uniaxial stress): use --as-frozen, or add a small lateral stress";
    }
    opt = cli_option_of(o, field != NULL ? field : sc == NULL && !o->given[O_STRESS] ? "dt" : NULL);
    if (sc == NULL && field == NULL && o->given[O_STRESS])
      fprintf(stderr,
              PROG ": --stress %g --sound-speed %g: no material has this state (%s), or it is "
                   "out of range\n",
              o->stress, o->sound_speed,
              p.eos == SPHSTAB_EOS_TAIT
                  ? "with --eos tait K = c^2 rho + gamma (T + P_b) must be > 0"
              : p.eos == SPHSTAB_EOS_POLYTROPE
                  ? "a polytrope's stress fixes its sound speed: T < 0 and c^2 rho = -gamma T"
                  : "K = c^2 rho - T must be > 0");
    else
      fprintf(stderr, PROG ": %s%s%s%s%s (the scene of kernel %s at h/dx = %.17g cannot be analysed)\n",
              opt ? opt : "", opt ? ": " : "", field ? field : "", field ? ": " : "",
              reason ? reason : sphstab_strerror(st), sphstab_kernel_name(p.kernel), p.h);
    sphstab_scene_free(sc);
    return 1;
  }
  if (sphstab_scene_shells(sc) == 0)
    fprintf(stderr, PROG ": warning: no neighbour lies within the kernel's support "
                         "(kappa h < dx): the particles do not interact\n");
  print_scene(o, sc, &p);
  printf("\n");
  print_cell(sc, &p, &cl);
  /* The modes asked for, or the fastest mode (when one grows; in 1D when
   * strictly inside (0, pi)) and, in 1D, pi. */
  for (i = 0; i < d; i++)
    fast[i] = cl.theta[i] / M_PI;
  for (i = 0, st = 0; i + d <= o->ntheta && st == 0; i += d)
    st = report_mode_pi(o, sc, &o->theta[i]);
  if (o->ntheta == 0 && d > 1 && cl.rate > 0.0)
    st = report_mode_pi(o, sc, fast);
  if (o->ntheta == 0 && d == 1 && cl.theta[0] > 0.0 && cl.theta[0] < M_PI)
    st = report_mode(o, sc, cl.theta);
  if (o->ntheta == 0 && d == 1 && st == 0)
    st = report_mode_pi(o, sc, &pi1);
  sphstab_scene_free(sc);
  return st != 0;
}

const char *cli_basis_words(const sphstab_scene *sc, char *buf, size_t size)
{
  sphstab_params p;
  char dv[16] = "", ds[24] = "";
  int d = (int)sphstab_scene_dim(sc), kdk, k, solid;
  sphstab_scene_get_params(sc, &p);
  kdk = p.integrator == SPHSTAB_INTEGRATOR_KDK;
  solid = p.shear_modulus > 0.0;
  for (k = 0; k < 9; k++)
    solid |= p.deviatoric_prestress[k] != 0.0;
  if (d > 1) /* the 2D/3D report names the dim components of each vector */
    snprintf(dv, sizeof dv, " (%d)", d);
  if (solid) /* the solid's stress block: xx; xx, yy, xy; xx, yy, zz, xy, xz, yz */
    snprintf(ds, sizeof ds, ", -i dS (%d)", d == 1 ? 1 : d == 2 ? 3 : 6);
  if (p.integrator == SPHSTAB_INTEGRATOR_PEC)
    snprintf(buf, size, "dv^n%s, dx^n%s%s%s, then the same at the half step n-1/2", dv, dv,
             p.density == SPHSTAB_DENSITY_CONTINUITY ? ", -i drho^n" : "", ds);
  else if (p.integrator == SPHSTAB_INTEGRATOR_EPEC)
    snprintf(buf, size, "dv^n%s, dx^n%s%s%s", dv, dv,
             p.density == SPHSTAB_DENSITY_CONTINUITY ? ", -i drho^n" : "", ds);
  else
    snprintf(buf, size, "dv^{n-1/2}%s, dx^n%s%s%s%s%s", dv, dv,
             p.density == SPHSTAB_DENSITY_CONTINUITY ? ", -i drho^n" : "", ds,
             kdk ? ", da^{n-1}" : "", kdk ? dv : "");
  return buf;
}
