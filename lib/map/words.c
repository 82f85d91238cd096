/* words.c: what a map's text says: the terminal header and legend, the axis names, the matrix comments, in the words of the map kind, the dimension and the schemes (map/text.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "map/text.h"
#include "map/enumword.h"
#include "sphstab/names.h"
#include "sphstab/report.h"

/*
 * Every output names the schemes that are not at their default and says
 * nothing of them when all are, and the 1D outputs keep the paper's words
 * (the 2 dx mode, theta in (0, pi]), so that the outputs of earlier
 * versions (tests/expected/) are unchanged byte for byte.  In 2D/3D the
 * verdict is the maximum over the Brillouin zone and the 2 dx mode becomes
 * the criterion's zone-boundary modes (docs/theory.md).
 */

/* Per map kind: its y axis, the axis' name, its matrix label, the modes' words. */
static const struct {
  sphstab_map_axis axis;
  const char *y, *matrix_y, *modes;
} kinds[] = {
    [MAP_STRAIN] = {SPHSTAB_MAP_AXIS_STRAIN, "strain", "strain (< 0 tension)", NULL},
    [MAP_THETA] = {SPHSTAB_MAP_AXIS_THETA, "theta/pi", "theta = k dx (radians)", "theta (rows)"},
    [MAP_KERNEL] = {SPHSTAB_MAP_AXIS_KERNEL, "kernel", "kernel index", NULL},
    [MAP_ZONE] = {SPHSTAB_MAP_AXIS_ZONE_V, "theta_y/pi", "theta_y = k_y dx (radians)",
                  "one mode a cell, theta over a plane of the zone (rows and columns)"},
    [MAP_DIRECTION] = {SPHSTAB_MAP_AXIS_K, "|k|dx/pi", "|k| dx (radians)",
                       "one mode a cell, k along a direction, |k| dx (rows)"},
    [MAP_AS_EPSILON] = {SPHSTAB_MAP_AXIS_AS_EPSILON, "as_epsilon", "as_epsilon", NULL},
    [MAP_BACKGROUND_PRESSURE] = {SPHSTAB_MAP_AXIS_BACKGROUND_PRESSURE, "P_b/K",
                                 "background pressure P_b / K", NULL}};

/* Whether map kind k's y axis is a mode (theta, zone, direction). */
static int mode_kind(int k) { return k == MAP_THETA || k == MAP_ZONE || k == MAP_DIRECTION; }

int sphstab__map_text_init(sphstab__map_text *m, const sphstab_map_plan *mp,
                           const sphstab_map_view *v, const sphstab_map_cell *cells,
                           const sphstab_map_cell *without, char *buf, size_t size)
{
  static const double u[3] = {1.0, 0.0, 0.0}, w[3] = {0.0, 1.0, 0.0};
  sphstab_map_point pt;
  size_t k = 0, i;
  memset(m, 0, sizeof *m);
  sphstab_map_plan_spec(mp, &m->s);
  sphstab_map_plan_scene(mp, &m->p);
  sphstab_map_plan_point(mp, 0, 0, &pt);
  while (k < sizeof kinds / sizeof kinds[0] && kinds[k].axis != m->s.y_axis)
    k++;
  if (k == sizeof kinds / sizeof kinds[0] ||
      m->s.x_axis != (k == MAP_ZONE ? SPHSTAB_MAP_AXIS_ZONE_U : SPHSTAB_MAP_AXIS_H_OVER_DX) ||
      (mode_kind((int)k) && m->s.angle_unit != SPHSTAB__PI) || !(m->s.cfl > 0.0))
    return SPHSTAB_ENOTSUP;
  m->mp = mp;
  m->v = v;
  m->cells = cells;
  m->cells0 = without;
  m->nx = m->s.nx;
  m->ny = m->s.ny;
  m->map = (int)k;
  m->theta_pi = m->s.one_mode && m->s.theta[0] * m->s.angle_unit == SPHSTAB__PI && m->p.dim == 1;
  if (m->s.one_mode && !m->theta_pi)
    return SPHSTAB_ENOTSUP;
  for (i = 0; i < 3; i++)
    m->plane |=
        k == MAP_ZONE && m->p.dim == 3 && (m->s.plane_u[i] != u[i] || m->s.plane_v[i] != w[i]);
  m->hdx = pt.h_over_dx;
  m->t.buf = buf;
  m->t.size = size;
  return SPHSTAB_OK;
}

int sphstab__map_y_in_pi(const sphstab__map_text *m) { return mode_kind(m->map); }

static int rows_are_schemes(const sphstab__map_text *m) { return m->map >= MAP_AS_EPSILON; }

static const char *lattice_name(const sphstab__map_text *m)
{
  if (m->p.lattice != SPHSTAB_LATTICE_DEFAULT)
    return SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_LATTICE, m->p.lattice);
  return m->p.dim == 2 ? "square" : m->p.dim == 3 ? "cubic" : "chain";
}

const char *sphstab__map_x_name(const sphstab__map_text *m)
{
  if (m->map == MAP_ZONE)
    return m->plane ? "a" : "theta_x/pi";
  return m->s.h_convention == SPHSTAB_MAP_H_SUPPORT_RADIUS ? "H/dx (support radius)"
         : m->s.h_convention == SPHSTAB_MAP_H_DEHNEN_ALY   ? "h/dx (Dehnen & Aly)"
                                                           : "h/dx";
}

const char *sphstab__map_y_name(const sphstab__map_text *m)
{
  return m->plane ? "b" : kinds[m->map].y;
}

/* By value, so that options given at their defaults change nothing. */
static int schemes_default(const sphstab__map_text *m)
{
  return !rows_are_schemes(m) && m->cells0 == NULL && sphstab_params_schemes_default(&m->p);
}

/* The schemes that are not at their default, in words (empty if none),
 * their parts joined by "; ". */
static void scheme_words(const sphstab__map_text *m, char *buf, size_t size)
{
  const sphstab_params *p = &m->p;
  sphstab__text w = {buf, size, 0};
  const char *sep = "";
  buf[0] = '\0';
  if (m->map == MAP_AS_EPSILON || p->as_epsilon > 0.0 || p->as_epsilon_c > 0.0) {
    if (m->map == MAP_AS_EPSILON)
      sphstab__put(&w, "artificial stress as_epsilon (rows)");
    else
      sphstab__put(&w, "artificial stress as_epsilon %g", p->as_epsilon);
    if (p->as_epsilon_c > 0.0)
      sphstab__put(&w, ", as_epsilon_c %g", p->as_epsilon_c);
    sphstab__put(&w, " (n %g, dp ", p->as_n);
    if (p->as_dp > 0.0)
      sphstab__put(&w, "%g dx", p->as_dp);
    else
      sphstab__put(&w, "= dx");
    sphstab__put(&w, ", R %s)", p->as_frozen ? "frozen" : "per particle");
    sep = "; ";
  }
  if (p->xsph_epsilon > 0.0)
    sphstab__put(&w, "%sXSPH %g", sep, p->xsph_epsilon), sep = "; ";
  if (p->eos == SPHSTAB_EOS_TAIT && m->map == MAP_BACKGROUND_PRESSURE)
    sphstab__put(&w, "%sEOS tait (gamma %g, P_b/K (rows))", sep, p->gamma), sep = "; ";
  else if (p->eos == SPHSTAB_EOS_TAIT)
    sphstab__put(&w, "%sEOS tait (gamma %g, P_b %g K)", sep, p->gamma, p->background_pressure),
        sep = "; ";
  else if (p->eos == SPHSTAB_EOS_POLYTROPE)
    sphstab__put(&w, "%sEOS polytrope (gamma %g)", sep, p->gamma), sep = "; ";
  if (p->integrator != SPHSTAB_INTEGRATOR_LEAPFROG)
    sphstab__put(&w, "%sintegrator %s", sep,
                 SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_INTEGRATOR, p->integrator));
}

/* A unit vector as "(0.7071, 0.7071)" with dim components. */
static const char *vec_text(const double *v, int dim, char *buf, size_t size)
{
  sphstab__text w = {buf, size, 0};
  int a;
  for (a = 0; a < dim; a++)
    sphstab__put(&w, "%s%.4g", a ? ", " : "(", fabs(v[a]) < 5e-17 ? 0.0 : v[a]);
  sphstab__put(&w, ")");
  return buf;
}

void sphstab__map_header(sphstab__map_text *m)
{
  static const char *const what[] = {"verdict at the chosen time step",
                                     "growth rate ln|lambda_max|/dt in c/dx at the chosen dt",
                                     "largest stable time step, as the CFL number c dt_max / h",
                                     "sign of Swegle's criterion c_T T sum_odd W''(j dx)"};
  const char *k = sphstab_kernel_name(m->p.kernel);
  char u[80], v[80], buf[512];
  int nd = m->p.dim > 1 || m->map == MAP_ZONE || m->map == MAP_DIRECTION;
  sphstab__put(&m->t, "sphstab stability map: %s\n",
               m->v->show == SPHSTAB_MAP_SHOW_CRITERION && m->p.dim > 1
                   ? "sign of the criterion at the zone-boundary modes"
                   : what[m->v->show]);
  if (nd && m->map == MAP_DIRECTION)
    sphstab__put(&m->t, "%dD %s lattice: each mode theta = |k| dx n along n = %s\n", m->p.dim,
                 lattice_name(m), vec_text(m->s.direction, m->p.dim, u, sizeof u));
  else if (nd)
    sphstab__put(&m->t, "%dD %s lattice: %s\n", m->p.dim, lattice_name(m),
                 m->map == MAP_ZONE ? "each mode theta = k dx over a plane of the zone"
                                    : "maximum over the Brillouin zone (the library's verdict)");
  else if (m->map == MAP_THETA)
    sphstab__put(&m->t, "each mode theta = k dx at strain %g; ", m->s.strain);
  else
    sphstab__put(&m->t, "%s",
                 m->theta_pi ? "the 2 dx mode only (theta = pi, Swegle's criterion); "
                             : "maximum over theta in (0, pi] (the library's verdict); ");
  if (m->map == MAP_KERNEL)
    sphstab__put(&m->t, "strain %g\n", m->s.strain);
  else if (m->map == MAP_ZONE)
    sphstab__put(&m->t, "kernel %s, h/dx %g, strain %g\n", k, m->hdx, m->s.strain);
  else if (rows_are_schemes(m) || m->map == MAP_DIRECTION)
    sphstab__put(&m->t, "kernel %s, strain %g\n", k, m->s.strain);
  else
    sphstab__put(&m->t, "kernel %s\n", k);
  sphstab__put(&m->t, "form %s, density %s, alpha %g, epsilon %g, CFL c dt/h = %g",
               SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_FORM, m->p.form),
               SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_DENSITY, m->p.density), m->p.alpha, m->p.epsilon,
               m->s.cfl);
  if (!nd && m->p.lattice != SPHSTAB_LATTICE_DEFAULT)
    sphstab__put(&m->t, ", dim %d, lattice %s", m->p.dim, lattice_name(m));
  sphstab__put(&m->t, "\n");
  if (m->s.h_convention != SPHSTAB_MAP_H_SPHSTAB && m->map != MAP_ZONE)
    sphstab__put(&m->t,
                 "h/dx across in the %s convention; the library's h is converted per kernel\n",
                 m->s.h_convention == SPHSTAB_MAP_H_SUPPORT_RADIUS ? "support radius (H = kappa h)"
                                                                   : "Dehnen & Aly");
  scheme_words(m, buf, sizeof buf);
  if (!schemes_default(m) && buf[0] != '\0')
    sphstab__put(&m->t, "%s\n", buf);
  if (m->p.shear_modulus > 0.0 || m->v->prestress != SPHSTAB_PRESTRESS_NONE) {
    sphstab__put(&m->t, "elastic solid: G/K %g, prestress %s", m->p.shear_modulus,
                 SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_PRESTRESS, m->v->prestress));
    if (m->v->prestress != SPHSTAB_PRESTRESS_NONE)
      sphstab__put(&m->t, " s/K %g along %s", m->v->prestress_magnitude,
                   vec_text(m->v->prestress_axis, m->p.dim, u, sizeof u));
    sphstab__put(&m->t, " (the deviator; the isotropic part is the strain's)\n");
  }
  if (m->cells0 != NULL)
    sphstab__put(&m->t,
                 "each cell: the scene without the remedy (as_epsilon, as_epsilon_c, xsph 0) "
                 "against with it\n");
  if (m->map == MAP_ZONE && m->p.dim == 3)
    sphstab__put(&m->t, "theta = pi (a u + b v), u = %s across, v = %s down\n",
                 vec_text(m->s.plane_u, 3, u, sizeof u), vec_text(m->s.plane_v, 3, v, sizeof v));
  sphstab__put(&m->t, "\n");
}

static void remedy_legend(sphstab__map_text *m)
{
  size_t i, n = m->nx * m->ny, helps = 0, hurts = 0;
  for (i = 0; i < n; i++) {
    helps += strcmp(sphstab_map_remedy_effect(m->mp, &m->cells[i], &m->cells0[i]), "helps") == 0;
    hurts += strcmp(sphstab_map_remedy_effect(m->mp, &m->cells[i], &m->cells0[i]), "hurts") == 0;
  }
  sphstab__put(&m->t,
               "  +  the remedy helps: its verdict is better than without it (e.g. unstable\n"
               "     without, stable with)\n"
               "  !  the remedy hurts: its verdict is worse than without it (e.g. stable\n"
               "     without, unstable with)\n"
               "  .  stable at this time step, with the remedy and without it\n"
               "  -  marginal (a neutral mode: no exponential growth, the displacement can\n"
               "     drift linearly), with and without\n"
               "  t  unstable at this time step (dt > dt_max), with and without\n"
               "  U  unstable for every dt, with and without (u: with the remedy not through\n"
               "     the %s)\n"
               "verdicts from best to worst: stable, marginal, unstable at this time step,\n"
               "unstable for every dt; --format csv has both of every cell\n"
               "the remedy helps in %zu and hurts in %zu of the %zu cells\n",
               m->p.dim > 1 ? "criterion's zone-boundary modes" : "2 dx mode", helps, hurts, n);
}

/* 1 when the template's S(k) may be non-symmetric (2D/3D with a
 * deviatoric prestress, or per-particle artificial stress, the map's
 * as_epsilon axis included): a positive real part then grows for every
 * dt only without viscosity, and with it the mode's damped roots decide. */
static int nonsymmetric(const sphstab__map_text *m)
{
  int k, yes = 0;
  if (m->p.dim == 1)
    return 0;
  for (k = 0; k < 9; k++)
    yes |= m->p.deviatoric_prestress[k] != 0.0;
  return yes || (!m->p.as_frozen && (m->p.as_epsilon > 0.0 || m->p.as_epsilon_c > 0.0 ||
                                     m->map == MAP_AS_EPSILON));
}

/* The verdict legend: of one mode a cell, or of the maximum over modes. */
static void verdict_legend(sphstab__map_text *m)
{
  int theta = m->map == MAP_THETA, nd = m->p.dim > 1, gen = nonsymmetric(m);
  if (sphstab__map_y_in_pi(m)) {
    sphstab__put(&m->t,
                 "  U  %s\n"
                 "  t  unstable at this time step: dt above this mode's limit\n"
                 "  -  %s to round-off: neutral\n"
                 "  .  %s and dt within this mode's limit: stable\n",
                 theta  ? "s(theta) > 0: this mode grows for every dt and viscosity"
                 : !gen ? "S(k) has an eigenvalue > 0: this mode grows for every dt and viscosity"
                 : m->p.alpha > 0.0
                     ? "this mode grows however small dt is (S(k) is not symmetric: at this\n"
                       "     viscosity its damped roots decide, not its eigenvalues alone)"
                     : "S(k) has an eigenvalue of positive real part or a complex pair: this\n"
                       "     mode grows for every dt",
                 theta  ? "s(theta) = 0"
                 : gen  ? "the mode's largest root is 0"
                        : "the largest eigenvalue of S(k) is 0",
                 theta  ? "s(theta) < 0"
                 : !gen ? "every eigenvalue of S(k) has Re < 0"
                        : "every root of the mode decays");
    return;
  }
  sphstab__put(&m->t, "  U  unstable for every dt: %s\n",
               !nd                       ? "the 2 dx mode grows (T sum_odd W'' > 0)"
               : gen && m->p.alpha > 0.0 ? "a zone-boundary mode of the criterion grows (its\n"
                                           "     own verdict: with viscosity and S(k) not "
                                           "symmetric the criterion's sign\n"
                                           "     does not decide)"
                                         : "a zone-boundary mode grows (criterion > 0)");
  if (!m->theta_pi)
    sphstab__put(&m->t, "  u  %s\n",
                 nd ? "unstable for every dt, but not at the criterion's zone-boundary modes"
                    : "unstable for every dt at some theta < pi only");
  sphstab__put(&m->t, "  t  unstable at this time step: dt > dt_max (stable for a smaller dt)\n"
                      "  -  marginal: a neutral mode (no exponential growth; the displacement can\n"
                      "     drift linearly), and dt <= dt_max\n"
                      "  .  stable at this time step: dt <= dt_max\n");
}

void sphstab__map_legend(sphstab__map_text *m, double step, double vmax, int top)
{
  if (m->cells0 != NULL)
    remedy_legend(m);
  else if (m->v->show == SPHSTAB_MAP_SHOW_GROWTH)
    sphstab__put(&m->t,
                 "  .  no exponential growth at this dt (stable or neutral, and dt <= dt_max)\n"
                 "  d  growth rate in ((d-1) q, d q] with q = %g c/dx; the largest is %.4g\n"
                 "     c/dx (digit %d)\n",
                 step, vmax, top);
  else if (m->v->show == SPHSTAB_MAP_SHOW_DTMAX)
    sphstab__put(&m->t,
                 "  U  unstable for every dt (dt_max = 0)\n"
                 "  d  c dt_max / h in [d q, (d+1) q) with q = %g; the largest is %.4g (digit %d)\n"
                 "  *  no limit: every dt is stable\n"
                 "     (in colour: green where c dt/h = %g is within c dt_max / h, else yellow)\n",
                 step, vmax, top, m->s.cfl);
  else if (m->v->show == SPHSTAB_MAP_SHOW_CRITERION && m->p.dim > 1)
    sphstab__put(&m->t,
                 "  +  criterion > 0: a zone-boundary mode K (every sin K.x_j = 0) grows for\n"
                 "     %s\n"
                 "  0  zero to round-off: the largest such mode is neutral\n"
                 "  -  negative: the zone-boundary modes are stable for small enough dt\n"
                 "criterion: the largest eigenvalue of (c_T T / 4) T(K) over those K\n",
                 nonsymmetric(m) ? "every dt without viscosity (S(k) is not symmetric: with\n"
                                   "     viscosity the verdict decides)"
                                 : "every dt and viscosity");
  else if (m->v->show == SPHSTAB_MAP_SHOW_CRITERION)
    sphstab__put(&m->t,
                 "  +  c_T T sum_odd W'' > 0: the 2 dx mode grows for every dt and viscosity\n"
                 "  0  zero to round-off: the 2 dx mode is neutral\n"
                 "  -  negative: the 2 dx mode is stable for small enough dt\n");
  else
    verdict_legend(m);
  if (m->map == MAP_STRAIN)
    sphstab__put(&m->t, "strain = 1 - rho0/rho: negative is tension, positive compression\n");
  if (m->map == MAP_AS_EPSILON)
    sphstab__put(
        &m->t,
        "as_epsilon: the artificial stress R = -as_epsilon sigma/rho^2 in tension (0: none)\n");
  else if (m->map == MAP_BACKGROUND_PRESSURE)
    sphstab__put(&m->t,
                 "P_b/K: the background pressure of P = (K/gamma) ((rho/rho0)^gamma - 1) + P_b, "
                 "sigma = -P\n");
}

void sphstab__map_matrix_comments(sphstab__map_text *m)
{
  int nd = m->p.dim > 1;
  char u[80], v[80], buf[512];
  size_t i;
  sphstab__put(
      &m->t,
      "# sphstab-map, gnuplot: plot FILE nonuniform matrix using 1:2:3 with image\n# value: ");
  if ((m->map == MAP_ZONE || m->map == MAP_DIRECTION) && m->v->show == SPHSTAB_MAP_SHOW_VERDICT)
    sphstab__put(
        &m->t,
        "verdict code of the cell's mode: 0 stable at this dt, 1 marginal, 2 unstable (%s), 4 "
        "unstable at this time step (dt above the mode's limit)\n",
        nonsymmetric(m) ? "the mode grows however small dt is" : "S(k) has an eigenvalue > 0");
  else if (m->v->show == SPHSTAB_MAP_SHOW_VERDICT)
    sphstab__put(
        &m->t,
        "verdict code: 0 stable at this dt, 1 marginal, 2 unstable (not %s), 3 unstable (%s), 4 "
        "unstable at this time step (dt > dt_max)\n",
        nd ? "at the criterion's zone-boundary modes" : "the 2 dx mode",
        nd ? "a zone-boundary mode grows" : "the 2 dx mode");
  else if (m->v->show == SPHSTAB_MAP_SHOW_GROWTH)
    sphstab__put(&m->t,
                 "growth rate ln|lambda_max|/dt in c/dx (0 where no mode grows at this dt)\n");
  else if (m->v->show == SPHSTAB_MAP_SHOW_DTMAX)
    sphstab__put(&m->t, "c dt_max / h (0: unstable for every dt; inf: no limit)\n");
  else
    sphstab__put(&m->t, "sign of %s (0: zero to round-off)\n",
                 nd ? "the criterion, the largest (c_T T / 4) T(K) at the zone-boundary modes K"
                    : "c_T T sum_odd W''");
  sphstab__put(&m->t, "# x: %s; y: %s\n",
               m->map != MAP_ZONE ? sphstab__map_x_name(m)
               : m->plane         ? "pi a (radians)"
                                  : "theta_x = k_x dx (radians)",
               m->plane ? "pi b (radians)" : kinds[m->map].matrix_y);
  if (m->map == MAP_KERNEL) {
    sphstab__put(&m->t, "# kernels:");
    for (i = 0; i < m->ny; i++)
      sphstab__put(&m->t, " %zu=%s", i, sphstab_kernel_name(sphstab_kernel_get(i)));
    sphstab__put(&m->t, "\n");
  }
  sphstab__put(&m->t,
               "# kernel %s, %s, form %s, density %s, alpha %g, epsilon %g, cfl %g, strain %s\n",
               m->map == MAP_KERNEL ? "(rows)" : sphstab_kernel_name(m->p.kernel),
               kinds[m->map].modes ? kinds[m->map].modes
               : m->theta_pi       ? "theta pi"
               : nd                ? "max over the Brillouin zone"
                                   : "max over theta",
               SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_FORM, m->p.form),
               SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_DENSITY, m->p.density), m->p.alpha, m->p.epsilon,
               m->s.cfl, m->map == MAP_STRAIN ? "(rows)" : "fixed");
  if (nd)
    sphstab__put(&m->t, "# dim %d, lattice %s\n", m->p.dim, lattice_name(m));
  if (m->map == MAP_ZONE)
    sphstab__put(&m->t, "# h/dx %g; theta = x u + y v with u = %s, v = %s\n", m->hdx,
                 vec_text(m->s.plane_u, m->p.dim, u, sizeof u),
                 vec_text(m->s.plane_v, m->p.dim, v, sizeof v));
  else if (m->map == MAP_DIRECTION)
    sphstab__put(&m->t, "# theta = y n with n = %s\n",
                 vec_text(m->s.direction, m->p.dim, u, sizeof u));
  if (schemes_default(m))
    return;
  scheme_words(m, buf, sizeof buf);
  if (rows_are_schemes(m))
    sphstab__put(&m->t, "# strain %g\n", m->s.strain);
  if (buf[0] != '\0')
    sphstab__put(&m->t, "# %s\n", buf);
}
