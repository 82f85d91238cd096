/* report.c: stability_map --report: everything the library knows about one scene. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "map.h"

/*
 * Every number comes from the library: the state from the scene
 * (sphstab_scene_density, _stress, _sound_speed; a stress T and sound speed
 * c through sphstab_material_from_stress), the verdicts, dt_max, criterion
 * and fastest mode from one sphstab_cell_eval, the long-wave speed from
 * sphstab_long_wave_speed, and per mode r, s, the round-off bound of s, the
 * amplification matrix, its eigenvalues and the growth rates from the _k
 * functions.  Lines are "key: value", the value a number or a word,
 * sometimes followed by a comment in parentheses, so that a script can read
 * them with awk -F': '.  Numbers are in their shortest exact form.
 */

static const char *verdict_text[] = {
    "stable (at this time step: dt <= dt_max)",
    "marginal (a neutral mode, no exponential growth; dt <= dt_max)",
    "unstable-dt (unstable at this time step: dt > dt_max; stable for dt <= dt_max)",
    "unstable (for every dt and viscosity: s > 0 for some mode)"};

static const char *mode_text[] = {
    "stable (s < 0 and dt within this mode's limit)",
    "marginal (s zero to round-off: neutral; dt within this mode's limit)",
    "unstable-dt (unstable at this time step: dt above this mode's limit)",
    "unstable (s > 0: this mode grows for every dt and viscosity)"};

static const char *scene_text(sphstab_verdict v)
{
  return v == SPHSTAB_UNSTABLE ? "unstable" : v == SPHSTAB_MARGINAL ? "marginal" : "stable";
}

/* "key: value" with value in its shortest exact form and an optional comment. */
static void num(const char *key, double x, const char *comment)
{
  char buf[40];
  map_format_double(buf, sizeof buf, x);
  printf("%s: %s%s%s%s\n", key, buf, comment ? " (" : "", comment ? comment : "",
         comment ? ")" : "");
}

/* The scene of the options: geometry first (its density fixes rho0 for a
 * strain, and K and rho0 for a stress), then the material, then dt. */
static sphstab_scene *report_scene(const options *o, sphstab_params *p, int *status)
{
  const sphstab_kernel *k = map_chosen_kernel(o);
  sphstab_scene *sc;
  double rho0, K;
  int st;
  *p = map_params(o, k, o->x0, 0.0, 1.0, -1);
  if ((st = sphstab_params_check(p)) != SPHSTAB_OK || (sc = sphstab_scene_alloc(p, &st)) == NULL) {
    *status = st;
    return NULL;
  }
  if (o->given & GIVEN_STRESS) {
    st = sphstab_material_from_stress(sc, o->stress, o->sound_speed, &rho0, &K);
  } else {
    rho0 = sphstab_scene_density(sc) * (1.0 - o->at_strain);
    K = 1.0;
  }
  if (st == SPHSTAB_OK && (st = sphstab_scene_set_material(sc, rho0, K)) == SPHSTAB_OK &&
      (st = sphstab_scene_get_params(sc, p)) == SPHSTAB_OK) {
    p->dt = (o->given & GIVEN_DT) ? o->dt : o->cfl * p->h / sphstab_scene_sound_speed(sc);
    st = sphstab_scene_set_params(sc, p);
  }
  if (st != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    sc = NULL;
  }
  *status = st;
  return sc;
}

static void print_scene(const options *o, const sphstab_scene *sc, const sphstab_params *p)
{
  double c = sphstab_scene_sound_speed(sc), T = sphstab_scene_stress(sc);
  printf("sphstab report: one scene (units: dx = 1, mass = 1)\n");
  printf("kernel: %s (support %g h)\n", sphstab_kernel_name(p->kernel),
         sphstab_kernel_support(p->kernel));
  printf("form: %s\ndensity: %s\ndim: %d\n", map_form_names[p->form], map_density_names[p->density],
         p->dim);
  printf("lattice: %s\n", map_lattice_names[sphstab_scene_lattice(sc)]);
  num("h_over_dx", p->h / p->dx, NULL);
  printf("shells: %zu%s\n", sphstab_scene_shells(sc),
         sphstab_scene_shells(sc) == 0 ? " (warning: no neighbour within the support)" : "");
  if (o->given & GIVEN_STRESS) {
    num("given_stress", o->stress, "T, positive in tension");
    num("given_sound_speed", o->sound_speed, "c: K = c^2 rho - T, rho0 = c^2 rho^2 / K");
  } else {
    num("strain", o->at_strain, "1 - rho0/rho, negative in tension; K = 1");
  }
  num("rho0", p->rho0, NULL);
  num("bulk_modulus", p->bulk_modulus,
      p->eos == SPHSTAB_EOS_TAIT        ? "K in P = (K/gamma) ((rho/rho0)^gamma - 1) + P_b"
      : p->eos == SPHSTAB_EOS_POLYTROPE ? "K in P = K (rho/rho0)^gamma"
                                        : "K in sigma = -K (1 - rho0/rho)");
  num("rho", sphstab_scene_density(sc), "the estimator's uniform density");
  num("stress", T, T > 0.0 ? "tension" : T < 0.0 ? "compression" : "unstressed");
  num("sound_speed", c,
      p->eos == SPHSTAB_EOS_LINEAR ? "c^2 = K rho0 / rho^2" : "c^2 = -d sigma / d rho");
  num("alpha", p->alpha, NULL);
  num("epsilon", p->epsilon, NULL);
  map_report_schemes(p);
  num("dt", p->dt, NULL);
  num("cfl", c * p->dt / p->h, "c dt / h");
}

static void print_cell(const sphstab_scene *sc, const sphstab_params *p, const sphstab_cell *cl)
{
  double c = sphstab_scene_sound_speed(sc), lw;
  int st;
  if (p->dim > 1 && cl->verdict == SPHSTAB_CELL_UNSTABLE)
    printf("verdict: unstable (for every dt and viscosity: S(k) has an eigenvalue > 0 at some "
           "mode)\n");
  else
    printf("verdict: %s\n", verdict_text[cl->verdict]);
  printf("scene_verdict: %s (for every dt)\n", scene_text(cl->scene_verdict));
  num("dt_max", cl->dt_max, isinf(cl->dt_max) ? "no mode limits dt" : NULL);
  num("dt_max_cfl", cl->dt_max * c / p->h, "c dt_max / h");
  if (p->dim > 1) {
    num("criterion", cl->criterion, "the largest (c_T T / 4) T(K) at the zone-boundary modes K");
    printf("criterion_sign: %d (%s)\n", cl->criterion_sign,
           cl->criterion_sign > 0    ? "a zone-boundary mode grows for every dt and viscosity"
           : cl->criterion_sign == 0 ? "zero to round-off: the zone-boundary modes are neutral"
                                     : "the zone-boundary modes are stable for small enough dt");
    map_report_fastest_nd(sc, cl);
  } else {
    num("criterion", cl->criterion, "c_T T sum_odd W''(j dx)");
    printf("criterion_sign: %d (%s)\n", cl->criterion_sign,
           cl->criterion_sign > 0    ? "the 2 dx mode grows for every dt and viscosity"
           : cl->criterion_sign == 0 ? "zero to round-off: the 2 dx mode is neutral"
                                     : "the 2 dx mode is stable for small enough dt");
    num("fastest_theta", cl->theta[0], "theta = k dx of the fastest-growing mode");
    num("fastest_theta_over_pi", cl->theta[0] / M_PI, NULL);
  }
  num("growth_rate", cl->rate, "ln|lambda_max| / dt, per unit time");
  num("growth_rate_c_dx", cl->rate / c, "in units of c/dx");
  if (p->dim > 1) {
    printf("long_wave_speed: none (1D only: in 2D/3D it depends on the direction)\n");
  } else if ((st = sphstab_long_wave_speed(sc, &lw)) == SPHSTAB_OK) {
    num("long_wave_speed", lw, "the discrete scheme's, theta -> 0");
    num("long_wave_speed_over_c", lw / c, NULL);
  } else {
    printf("long_wave_speed: none (%s)\n",
           st == SPHSTAB_EDOM ? "long waves grow: s > 0 as theta -> 0" : sphstab_strerror(st));
  }
}

/* The mode theta0 (radians): r, s and their verdict, the matrix, eigenvalues
 * and rates; 0 or a status. */
static int print_mode(const sphstab_scene *sc, double theta0)
{
  double theta[3] = {0.0, 0.0, 0.0}, r[9], s[9], bound, g, f, sd;
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER];
  char basis[160];
  size_t n, ne, i, j;
  sphstab_cell cl;
  int st;
  char key[64];
  theta[0] = theta0;
  if ((st = sphstab_rs_k(sc, theta, r, s)) != SPHSTAB_OK ||
      (st = sphstab_s_roundoff(sc, fabs(remainder(theta[0], 2.0 * M_PI)), &bound)) != SPHSTAB_OK ||
      (st = sphstab_cell_eval(sc, theta, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH, &cl)) !=
          SPHSTAB_OK ||
      (st = sphstab_amplification_k(sc, theta, a, &n)) != SPHSTAB_OK ||
      (st = sphstab_eigenvalues_k(sc, theta, re, im, &ne)) != SPHSTAB_OK ||
      (st = sphstab_growth_factor_k(sc, theta, &f)) != SPHSTAB_OK ||
      (st = sphstab_growth_rate_k(sc, theta, &g)) != SPHSTAB_OK ||
      (st = sphstab_growth_semidiscrete_k(sc, theta, &sd)) != SPHSTAB_OK)
    return st;
  printf("\n");
  num("mode_theta_over_pi", theta0 / M_PI, NULL);
  num("mode_theta", theta[0], "k dx");
  num("mode_r", r[0], "viscous damping");
  num("mode_s", s[0],
      s[0] > bound    ? "grows for every dt"
      : s[0] < -bound ? "restoring"
                      : "zero to round-off");
  num("mode_s_roundoff", bound, "|s| at or below it is 0 to double precision");
  printf("mode_verdict: %s\n", mode_text[cl.verdict]);
  num("mode_dt_max", cl.dt_max, "this mode's limit");
  printf("mode_amplification: %zu x %zu, row-major, basis %s\n", n, n,
         map_basis_words(sc, basis, sizeof basis));
  for (i = 0; i < n; i++) {
    printf("mode_amplification_row_%zu:", i + 1);
    for (j = 0; j < n; j++) {
      char buf[40];
      map_format_double(buf, sizeof buf, a[i * n + j]);
      printf(" %s", buf);
    }
    printf("\n");
  }
  for (i = 0; i < ne; i++) {
    char buf[40], bim[40], mod[40];
    map_format_double(buf, sizeof buf, re[i]);
    map_format_double(bim, sizeof bim, im[i]);
    map_format_double(mod, sizeof mod, hypot(re[i], im[i]));
    snprintf(key, sizeof key, "mode_eigenvalue_%zu", i + 1);
    printf("%s: %s %s (re im; |lambda| = %s)\n", key, buf, bim, mod);
  }
  num("mode_growth_factor", f, "|lambda_max| per step");
  num("mode_growth_rate", g, "ln|lambda_max| / dt");
  num("mode_growth_semidiscrete", sd, "dt -> 0");
  return SPHSTAB_OK;
}

int map_report(const options *o)
{
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_cell cl;
  size_t i;
  int st;
  char where[160];
  snprintf(where, sizeof where, "the scene of kernel %s at h/dx = %.17g",
           sphstab_kernel_name(map_chosen_kernel(o)), o->x0);
  if ((sc = report_scene(o, &p, &st)) == NULL) {
    if (st == SPHSTAB_EDOM && (o->given & GIVEN_STRESS))
      fprintf(stderr,
              "stability_map: --stress %g --sound-speed %g: no material has this state "
              "(%s), or the state is out of range\n",
              o->stress, o->sound_speed,
              o->eos == SPHSTAB_EOS_TAIT ? "with --eos tait K = c^2 rho + gamma (T + P_b) must be > 0"
              : o->eos == SPHSTAB_EOS_POLYTROPE
                  ? "a polytrope's stress fixes its sound speed: T < 0 and c^2 rho = -gamma T"
                  : "K = c^2 rho - T must be > 0");
    else
      map_explain_params(o, &p, st, where);
    return 1;
  }
  if ((st = sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &cl)) != SPHSTAB_OK) {
    map_explain_params(o, &p, st, where);
    sphstab_scene_free(sc);
    return 1;
  }
  if (sphstab_scene_shells(sc) == 0)
    fprintf(stderr, "stability_map: warning: no neighbour lies within the kernel's support "
                    "(kappa h < dx): the particles do not interact\n");
  print_scene(o, sc, &p);
  printf("\n");
  print_cell(sc, &p, &cl);
  /* The modes asked for, or the fastest mode (when one grows) and pi; in
   * 2D/3D dim numbers a mode, and by default the fastest mode alone. */
  if (p.dim > 1) {
    size_t d = (size_t)p.dim;
    double fast[3];
    for (i = 0; i < d; i++)
      fast[i] = cl.theta[i] / M_PI;
    for (i = 0; i + d <= o->ntheta && st == SPHSTAB_OK; i += d)
      st = map_report_mode_nd(sc, &o->theta[i]);
    if (o->ntheta == 0 && cl.rate > 0.0)
      st = map_report_mode_nd(sc, fast);
  } else if (o->ntheta > 0) {
    for (i = 0; i < o->ntheta && st == SPHSTAB_OK; i++)
      st = print_mode(sc, o->theta[i] == 1.0 ? M_PI : M_PI * o->theta[i]);
  } else {
    if (cl.theta[0] > 0.0 && cl.theta[0] < M_PI)
      st = print_mode(sc, cl.theta[0]);
    if (st == SPHSTAB_OK)
      st = print_mode(sc, M_PI);
  }
  sphstab_scene_free(sc);
  if (st != SPHSTAB_OK) {
    fprintf(stderr, "stability_map: --at-theta: a mode cannot be analysed: %s\n",
            sphstab_strerror(st));
    return 1;
  }
  return 0;
}
