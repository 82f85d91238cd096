/* report.c: a scene's report as text, a cell's lines and a mode's, every number the library's (sphstab/report.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "analysis/source.h"
#include "core/text.h"
#include "map/enumword.h"
#include "sphstab/names.h"
#include "sphstab/report.h"

/*
 * Every number is the public API's: the verdicts, dt_max, criterion and
 * fastest mode of one sphstab_cell_eval, the long-wave speed of
 * sphstab_long_wave_speed, and per mode r and s (R and S in 2D/3D), the
 * amplification matrix, its eigenvalues and the rates of the _k
 * functions.  The text is built as snprintf builds it, so that a caller's
 * buffer that is too small is told the length it needs.
 */

/* Whether sc is an elastic solid: a shear modulus or a prestress. */
static int solid(const sphstab_params *p)
{
  int k, yes = p->shear_modulus > 0.0;
  for (k = 0; k < 9; k++)
    yes |= p->deviatoric_prestress[k] != 0.0;
  return yes;
}

int sphstab_report_scene(const sphstab_scene *sc, double strain, const double *stress, char *buf,
                         size_t size, size_t *length)
{
  static const char *const K_words[SPHSTAB_EOS_COUNT] = {
      "K in sigma = -K (1 - rho0/rho)", "K in P = (K/gamma) ((rho/rho0)^gamma - 1) + P_b",
      "K in P = K (rho/rho0)^gamma"};
  sphstab__text t = {buf, size, 0};
  sphstab_params p;
  double c, T, hdx, kappa;
  size_t shells;
  if (sc == NULL || length == NULL || (buf == NULL && size > 0))
    return SPHSTAB_EINVAL;
  sphstab_scene_get_params(sc, &p);
  c = sphstab_scene_sound_speed(sc);
  T = sphstab_scene_stress(sc);
  hdx = p.h / p.dx;
  kappa = sphstab_kernel_support(p.kernel);
  shells = sphstab_scene_shells(sc);
  sphstab__put(&t, "sphstab report: one scene (units: dx = 1, mass = 1)\n");
  sphstab__put(&t, "kernel: %s (support %g h)\n", sphstab_kernel_name(p.kernel), kappa);
  sphstab__put(&t, "form: %s\ndensity: %s\ndim: %d\nlattice: %s\n",
               SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_FORM, p.form),
               SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_DENSITY, p.density), p.dim,
               SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_LATTICE, sphstab_scene_lattice(sc)));
  sphstab__put_number(&t, "h_over_dx", hdx, NULL);
  sphstab__put_number(&t, "h_support_radius_over_dx", kappa * hdx,
                      "H = kappa h: GADGET's h, SWIFT's H");
  sphstab__put_number(&t, "h_dehnen_aly_over_dx",
                      hdx / sphstab_h_from_dehnen_aly(p.kernel, p.dim, 1.0),
                      "Dehnen & Aly's h: twice the standard deviation");
  sphstab__put(&t, "shells: %zu%s\n", shells,
               shells == 0 ? " (warning: no neighbour within the support)" : "");
  if (stress != NULL) {
    sphstab__put_number(&t, "given_stress", stress[0], "T, positive in tension");
    sphstab__put_number(&t, "given_sound_speed", stress[1],
                        "c: K = c^2 rho - T, rho0 = c^2 rho^2 / K");
  } else {
    sphstab__put_number(&t, "strain", strain, "1 - rho0/rho, negative in tension; K = 1");
  }
  sphstab__put_number(&t, "rho0", p.rho0, NULL);
  sphstab__put_number(&t, "bulk_modulus", p.bulk_modulus, K_words[p.eos]);
  sphstab__put_number(&t, "rho", sphstab_scene_density(sc), "the estimator's uniform density");
  sphstab__put_number(&t, "stress", T,
                      T > 0.0   ? "tension"
                      : T < 0.0 ? "compression"
                                : "unstressed");
  sphstab__put_number(&t, "sound_speed", c,
                      p.eos == SPHSTAB_EOS_LINEAR ? "c^2 = K rho0 / rho^2"
                                                  : "c^2 = -d sigma / d rho");
  sphstab__put_number(&t, "alpha", p.alpha, NULL);
  sphstab__put_number(&t, "epsilon", p.epsilon, NULL);
  if (!sphstab_params_schemes_default(&p)) { /* the schemes, unless all at their default */
    sphstab__put_number(&t, "as_epsilon", p.as_epsilon,
                        "artificial stress R = -as_epsilon sigma/rho^2 in tension");
    sphstab__put_number(&t, "as_epsilon_c", p.as_epsilon_c,
                        "R = +as_epsilon_c sigma/rho^2 in compression");
    sphstab__put_number(&t, "as_n", p.as_n, "the exponent of f = W(r)/W(dp)");
    sphstab__put_number(&t, "as_dp", p.as_dp, p.as_dp > 0.0 ? "dp" : "0: dp = dx");
    sphstab__put(&t, "as_frozen: %d (%s)\n", p.as_frozen,
                 p.as_frozen ? "R frozen at the uniform state" : "R per particle, as PySPH");
    sphstab__put_number(&t, "xsph_epsilon", p.xsph_epsilon, "XSPH velocity smoothing");
    sphstab__put(&t, "eos: %s\n", SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_EOS, p.eos));
    sphstab__put_number(&t, "gamma", p.gamma, NULL);
    sphstab__put_number(&t, "background_pressure", p.background_pressure, "P_b of the Tait EOS");
    sphstab__put(&t, "integrator: %s\n", SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_INTEGRATOR, p.integrator));
  }
  if (solid(&p)) {
    sphstab__put_number(&t, "shear_modulus", p.shear_modulus, "G of the elastic solid");
    sphstab__put_matrix(&t, "deviatoric_prestress", p.deviatoric_prestress, 3);
  }
  sphstab__put_number(&t, "dt", p.dt, NULL);
  sphstab__put_number(&t, "cfl", c * p.dt / p.h, "c dt / h");
  return sphstab__text_end(&t, length);
}

int sphstab_report_cell(const sphstab_scene *sc, const sphstab_cell *cell, char *buf, size_t size,
                        size_t *length)
{
  static const char *const verdicts[] = {
      "stable (at this time step: dt <= dt_max)",
      "marginal (a neutral mode, no exponential growth; dt <= dt_max)",
      "unstable-dt (unstable at this time step: dt > dt_max; stable for dt <= dt_max)",
      "unstable (for every dt and viscosity: s > 0 for some mode)",
      "unstable (for every dt and viscosity: S(k) has an eigenvalue > 0 at some mode)",
      "unstable (for every dt: S(k) has an eigenvalue of positive real part, or a complex pair, "
      "at some mode; S(k) is not symmetric, so viscosity could damp it)",
      "unstable (at this viscosity some mode grows however small dt is; S(k) is not symmetric, "
      "so its eigenvalues alone do not decide)"};
  static const char *const signs[3][3] = {
      {"the 2 dx mode is stable for small enough dt", "zero to round-off: the 2 dx mode is neutral",
       "the 2 dx mode grows for every dt and viscosity"},
      {"the zone-boundary modes are stable for small enough dt",
       "zero to round-off: the zone-boundary modes are neutral",
       "a zone-boundary mode grows for every dt and viscosity"},
      {"every eigenvalue of S(k) at the zone-boundary modes has a negative real part (S(k) is "
       "not symmetric: the verdict decides stability)",
       "zero to round-off: the largest real part of S(k)'s eigenvalues there is 0",
       "a zone-boundary mode's S(k) has an eigenvalue of positive real part: it grows for every "
       "dt without viscosity (S(k) is not symmetric: with viscosity the verdict decides)"}};
  sphstab__text t = {buf, size, 0};
  sphstab_params p;
  double c, lw;
  int st, nd, general;
  if (sc == NULL || cell == NULL || length == NULL || (buf == NULL && size > 0) ||
      (cell->computed & SPHSTAB_CELL_ALL) != SPHSTAB_CELL_ALL ||
      (unsigned)cell->verdict >= (unsigned)SPHSTAB_CELL_COUNT || cell->criterion_sign < -1 ||
      cell->criterion_sign > 1)
    return SPHSTAB_EINVAL;
  sphstab_scene_get_params(sc, &p);
  c = sphstab_scene_sound_speed(sc);
  nd = p.dim > 1;
  /* The words of a non-symmetric S(k) (docs/theory.md 11.2): without
   * viscosity every mode with an eigenvalue of positive real part or a
   * complex pair grows for every dt, with viscosity its damped roots
   * decide. */
  general = nd && !sphstab__s_symmetric(sc);
  sphstab__put(&t, "verdict: %s\n",
               verdicts[cell->verdict + (cell->verdict != SPHSTAB_CELL_UNSTABLE ? 0
                                         : !nd                                ? 0
                                         : !general                           ? 1
                                         : p.alpha > 0.0                      ? 3
                                                                              : 2)]);
  sphstab__put(&t, "scene_verdict: %s (for every dt)\n",
               SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_VERDICT, cell->scene_verdict));
  sphstab__put_number(&t, "dt_max", cell->dt_max, isinf(cell->dt_max) ? "no mode limits dt" : NULL);
  sphstab__put_number(&t, "dt_max_cfl", cell->dt_max * c / p.h, "c dt_max / h");
  sphstab__put_number(&t, "criterion", cell->criterion,
                      nd ? "the largest (c_T T / 4) T(K) at the zone-boundary modes K"
                         : "c_T T sum_odd W''(j dx)");
  sphstab__put(&t, "criterion_sign: %d (%s)\n", cell->criterion_sign,
               signs[nd + general][cell->criterion_sign + 1]);
  /* Only where the sign does not decide (the cell's boundary_grows is
   * criterion_sign > 0 elsewhere), so that the other reports keep their
   * lines. */
  if (general && p.alpha > 0.0)
    sphstab__put(&t, "boundary_mode_grows: %s\n",
                 cell->boundary_grows > 0
                     ? "yes (a zone-boundary mode of the criterion grows for every dt at this "
                       "viscosity: its own verdict)"
                     : "no (every zone-boundary mode of the criterion is stable or marginal for "
                       "small enough dt at this viscosity: their own verdicts)");
  sphstab__put_numbers(&t, "fastest_theta", cell->theta, (size_t)p.dim, 1.0,
                       nd ? "theta_a = k_a dx of the fastest-growing mode"
                          : "theta = k dx of the fastest-growing mode");
  if (nd)
    sphstab__put_numbers(&t, "fastest_theta_over_pi", cell->theta, (size_t)p.dim, 1.0 / SPHSTAB__PI,
                         NULL);
  else /* theta / pi, as the 1D report has always divided */
    sphstab__put_number(&t, "fastest_theta_over_pi", cell->theta[0] / SPHSTAB__PI, NULL);
  sphstab__put_number(&t, "growth_rate", cell->rate, "ln|lambda_max| / dt, per unit time");
  sphstab__put_number(&t, "growth_rate_c_dx", cell->rate / c, "in units of c/dx");
  if (nd) {
    sphstab__put(&t, "long_wave_speed: none (1D only: in 2D/3D it depends on the direction)\n");
  } else if ((st = sphstab_long_wave_speed(sc, &lw)) == SPHSTAB_OK) {
    sphstab__put_number(&t, "long_wave_speed", lw, "the discrete scheme's, theta -> 0");
    sphstab__put_number(&t, "long_wave_speed_over_c", lw / c, NULL);
  } else {
    sphstab__put(&t, "long_wave_speed: none (%s)\n",
                 st == SPHSTAB_EDOM ? "long waves grow: s > 0 as theta -> 0"
                                    : sphstab_strerror(st));
  }
  return sphstab__text_end(&t, length);
}

/* An elastic solid's effective stiffness S_eff at theta: its eigenvalues
 * and whether they flutter, both the library's (the verdict's round-off
 * rule); without viscosity the verdict counts flutter as growth.  Returns
 * 1 for flutter; *remax the largest real part (-inf if not formed). */
static int stiffness(sphstab__text *t, const sphstab_scene *sc, const double *theta, size_t d,
                     double *remax)
{
  double wr[3], wi[3];
  size_t i;
  int flutter = 0;
  char key[64];
  *remax = -HUGE_VAL;
  if (sphstab_stiffness_eigenvalues_k(sc, theta, wr, wi, &flutter) != SPHSTAB_OK)
    return 0;
  for (i = 0; i < d; i++)
    *remax = fmax(*remax, wr[i]);
  for (i = 0; i < d; i++) {
    double z[2] = {wr[i], wi[i]};
    snprintf(key, sizeof key, "mode_S_eff_eigenvalue_%zu", i + 1);
    sphstab__put_numbers(t, key, z, 2, 1.0, "re im");
  }
  sphstab__put(t, "mode_flutter: %s\n",
               flutter ? "yes (S_eff has complex eigenvalues: grows without viscosity)" : "no");
  return flutter;
}

/* The quantities of a mode, computed before any of them is written. */
typedef struct {
  double r[9], s[9], bound, g, f, sd;
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER];
  size_t n, ne;
  sphstab_cell cl;
} mode;

static int compute(const sphstab_scene *sc, const double *theta, size_t d, mode *m,
                   const char **failed)
{
  int st;
  m->bound = 0.0;
  if ((*failed = "r and s", st = sphstab_rs_k(sc, theta, m->r, m->s)) != SPHSTAB_OK ||
      (d == 1 &&
       (st = sphstab_s_roundoff(sc, fabs(remainder(theta[0], 2.0 * SPHSTAB__PI)), &m->bound))) ||
      (*failed = "its verdict",
       st = sphstab_cell_eval(sc, theta, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH, &m->cl)) ||
      (*failed = "the amplification matrix",
       st = sphstab_amplification_k(sc, theta, m->a, &m->n)) ||
      (*failed = "its eigenvalues", st = sphstab_eigenvalues_k(sc, theta, m->re, m->im, &m->ne)) ||
      (*failed = "its growth factor", st = sphstab_growth_factor_k(sc, theta, &m->f)) ||
      (*failed = "its growth rate", st = sphstab_growth_rate_k(sc, theta, &m->g)) ||
      (*failed = "its semi-discrete rate", st = sphstab_growth_semidiscrete_k(sc, theta, &m->sd)))
    return st;
  return SPHSTAB_OK;
}

/* The one-mode verdict's words: words[] (indexed by the cell verdict)
 * where S(k) is symmetric at every mode, else what holds for a
 * non-symmetric S_eff with the largest real part remax of its
 * eigenvalues: a flutter, or with viscosity an eigenvalue of positive
 * real part, can be damped (the mode stable), and with viscosity an
 * unstable mode is known to grow only however small dt is. */
static const char *mode_words(const sphstab_scene *sc, const sphstab_params *p, const mode *m,
                              int flutter, double remax, const char *const *words)
{
  int visc = p->alpha > 0.0, v = (int)m->cl.verdict;
  if (p->dim == 1 || sphstab__s_symmetric(sc))
    return words[v];
  if (v == SPHSTAB_CELL_UNSTABLE)
    return visc ? "unstable (at this viscosity this mode grows however small dt is; S(k) is not "
                  "symmetric, so its eigenvalues alone do not decide)"
           : flutter ? "unstable (S_eff has complex eigenvalues: this mode flutters and grows for "
                       "every dt)"
                     : "unstable (S(k) has an eigenvalue > 0: without viscosity this mode grows "
                       "for every dt)";
  if (v != SPHSTAB_CELL_STABLE || !(remax >= 0.0))
    return flutter && v == SPHSTAB_CELL_STABLE
               ? "stable (S_eff has complex eigenvalues with negative real parts: a flutter that "
                 "the viscosity damps; dt within this mode's limit)"
               : words[v];
  return flutter ? "stable (S_eff has complex eigenvalues of positive real part, a pair that the "
                   "viscosity damps; dt within this mode's limit)"
                 : "stable (S_eff has an eigenvalue > 0 but is not symmetric, and the viscosity "
                   "damps every root of the mode; dt within this mode's limit)";
}

int sphstab_report_mode(const sphstab_scene *sc, const double *theta, char *buf, size_t size,
                        size_t *length, const char **failed)
{
  static const char *const verdicts[2][4] = {
      {"stable (s < 0 and dt within this mode's limit)",
       "marginal (s zero to round-off: neutral; dt within this mode's limit)",
       "unstable-dt (unstable at this time step: dt above this mode's limit)",
       "unstable (s > 0: this mode grows for every dt and viscosity)"},
      {"stable (the eigenvalues of S(k) have negative real parts and dt within this mode's "
       "limit)",
       "marginal (the largest eigenvalue of S(k) zero to round-off: neutral; dt within this mode's "
       "limit)",
       "unstable-dt (unstable at this time step: dt above this mode's limit)",
       "unstable (S(k) has an eigenvalue > 0: this mode grows for every dt and viscosity)"}};
  sphstab__text t = {buf, size, 0};
  mode m;
  size_t d, i, blen;
  char basis[160], key[64], comment[64], mod[SPHSTAB_NUMBER_TEXT];
  const char *what;
  sphstab_params p;
  double remax = -HUGE_VAL;
  int st, flutter = 0;
  if (sc == NULL || theta == NULL || length == NULL || (buf == NULL && size > 0))
    return SPHSTAB_EINVAL;
  d = sphstab_scene_dim(sc);
  if ((st = compute(sc, theta, d, &m, &what)) != SPHSTAB_OK) {
    if (failed != NULL)
      *failed = what;
    return st;
  }
  sphstab_scene_get_params(sc, &p);
  sphstab__put(&t, "\n");
  if (d == 1) {
    sphstab__put_number(&t, "mode_theta_over_pi", theta[0] / SPHSTAB__PI, NULL);
    sphstab__put_number(&t, "mode_theta", theta[0], "k dx");
    sphstab__put_number(&t, "mode_r", m.r[0], "viscous damping");
    sphstab__put_number(&t, "mode_s", m.s[0],
                        m.s[0] > m.bound    ? "grows for every dt"
                        : m.s[0] < -m.bound ? "restoring"
                                            : "zero to round-off");
    sphstab__put_number(&t, "mode_s_roundoff", m.bound,
                        "|s| at or below it is 0 to double precision");
  } else {
    sphstab__put_numbers(&t, "mode_theta_over_pi", theta, d, 1.0 / SPHSTAB__PI, NULL);
    sphstab__put_numbers(&t, "mode_theta", theta, d, 1.0, "k_a dx");
    sphstab__put_matrix(&t, "mode_R", m.r, d);
    sphstab__put_matrix(&t, "mode_S", m.s, d);
  }
  if (solid(&p))
    flutter = stiffness(&t, sc, theta, d, &remax);
  sphstab__put(&t, "mode_verdict: %s\n", mode_words(sc, &p, &m, flutter, remax, verdicts[d > 1]));
  sphstab__put_number(&t, "mode_dt_max", m.cl.dt_max, "this mode's limit");
  sphstab_report_basis(sc, basis, sizeof basis, &blen);
  sphstab__put(&t, "mode_amplification: %zu x %zu, row-major, basis %s\n", m.n, m.n, basis);
  sphstab__put_matrix(&t, "mode_amplification", m.a, m.n);
  for (i = 0; i < m.ne; i++) {
    double z[2] = {m.re[i], m.im[i]};
    sphstab_format_double(hypot(m.re[i], m.im[i]), mod, sizeof mod);
    snprintf(key, sizeof key, "mode_eigenvalue_%zu", i + 1);
    snprintf(comment, sizeof comment, "re im; |lambda| = %s", mod);
    sphstab__put_numbers(&t, key, z, 2, 1.0, comment);
  }
  sphstab__put_number(&t, "mode_growth_factor", m.f, "|lambda_max| per step");
  sphstab__put_number(&t, "mode_growth_rate", m.g, "ln|lambda_max| / dt");
  sphstab__put_number(&t, "mode_growth_semidiscrete", m.sd, "dt -> 0");
  return sphstab__text_end(&t, length);
}

int sphstab_report_basis(const sphstab_scene *sc, char *buf, size_t size, size_t *length)
{
  sphstab__text t = {buf, size, 0};
  sphstab_params p;
  char dv[16] = "", ds[24] = "";
  const char *rho;
  int d, kdk;
  if (sc == NULL || length == NULL || (buf == NULL && size > 0))
    return SPHSTAB_EINVAL;
  sphstab_scene_get_params(sc, &p);
  d = (int)sphstab_scene_dim(sc);
  kdk = p.integrator == SPHSTAB_INTEGRATOR_KDK;
  rho = p.density == SPHSTAB_DENSITY_CONTINUITY ? ", -i drho^n" : "";
  if (d > 1) /* the 2D/3D report names the dim components of each vector */
    snprintf(dv, sizeof dv, " (%d)", d);
  if (solid(&p)) /* the solid's stress block: xx; xx, yy, xy; xx, yy, zz, xy, xz, yz */
    snprintf(ds, sizeof ds, ", -i dS (%d)", d == 1 ? 1 : d == 2 ? 3 : 6);
  if (p.integrator == SPHSTAB_INTEGRATOR_PEC)
    sphstab__put(&t, "dv^n%s, dx^n%s%s%s, then the same at the half step n-1/2", dv, dv, rho, ds);
  else if (p.integrator == SPHSTAB_INTEGRATOR_EPEC)
    sphstab__put(&t, "dv^n%s, dx^n%s%s%s", dv, dv, rho, ds);
  else
    sphstab__put(&t, "dv^{n-1/2}%s, dx^n%s%s%s%s%s", dv, dv, rho, ds, kdk ? ", da^{n-1}" : "",
                 kdk ? dv : "");
  return sphstab__text_end(&t, length);
}
