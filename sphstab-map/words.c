/* words.c: what sphstab-map's outputs say: the terminal header and legend, the axis names, the matrix comments, in the words of the map kind, the dimension and the schemes. */
#include <math.h>
#include <string.h>

#include "cli.h"

/*
 * Every output names the schemes that are not at their default and says
 * nothing of them when all are, and the 1D outputs keep the paper's words
 * (the 2 dx mode, theta in (0, pi]), so that the outputs of earlier
 * versions (tests/expected/) are unchanged byte for byte.  In 2D/3D the
 * verdict is the maximum over the Brillouin zone and the 2 dx mode becomes
 * the criterion's zone-boundary modes (docs/theory.md).
 */

/* Per map kind: the y axis' name, its matrix label, the modes' words. */
static const struct {
  const char *y, *matrix_y, *modes;
} kinds[MAP_KINDS] = {
    {"strain", "strain (< 0 tension)", NULL},
    {"theta/pi", "theta = k dx (radians)", "theta (rows)"},
    {"kernel", "kernel index", NULL},
    {"theta_y/pi", "theta_y = k_y dx (radians)",
     "one mode a cell, theta over a plane of the zone (rows and columns)"},
    {"|k|dx/pi", "|k| dx (radians)", "one mode a cell, k along a direction, |k| dx (rows)"},
    {"as_epsilon", "as_epsilon", NULL},
    {"P_b/K", "background pressure P_b / K", NULL}};

int cli_one_mode(const options *o) { return cli_y_in_pi(o) || o->theta_pi; }

int cli_y_in_pi(const options *o)
{
  return o->map == MAP_THETA || o->map == MAP_ZONE || o->map == MAP_DIRECTION;
}

static int rows_are_schemes(const options *o) { return o->map >= MAP_AS_EPSILON; }

/* 1 if the 3D zone map's axes are the plane's a and b (--plane). */
static int plane(const options *o) { return o->map == MAP_ZONE && o->p.dim == 3 && o->nplane; }

const char *cli_enum(sphstab_enum_kind kind, int value)
{
  const char *s = sphstab_enum_name(kind, value);
  return s != NULL ? s : "?";
}

const char *cli_lattice_name(const options *o)
{
  if (o->p.lattice != SPHSTAB_LATTICE_DEFAULT)
    return cli_enum(SPHSTAB_ENUM_LATTICE, o->p.lattice);
  return o->p.dim == 2 ? "square" : o->p.dim == 3 ? "cubic" : "chain";
}

const char *cli_density_name(const map *m)
{
  sphstab_params p;
  sphstab_map_plan_scene(m->plan, &p); /* the density default of dim resolved */
  return cli_enum(SPHSTAB_ENUM_DENSITY, p.density);
}

const char *cli_x_name(const options *o)
{
  if (o->map == MAP_ZONE)
    return plane(o) ? "a" : "theta_x/pi";
  return o->h_convention == HCONV_SUPPORT      ? "H/dx (support radius)"
         : o->h_convention == HCONV_DEHNEN_ALY ? "h/dx (Dehnen & Aly)"
                                               : "h/dx";
}

const char *cli_y_name(const options *o) { return plane(o) ? "b" : kinds[o->map].y; }

/* By value, so that options given at their defaults change nothing. */
int cli_schemes_default(const options *o)
{
  return !rows_are_schemes(o) && !o->with_remedy && sphstab_params_schemes_default(&o->p);
}

/* The schemes that are not at their default, in words (empty if none),
 * their parts joined by "; ". */
static void scheme_words(const options *o, char *buf, size_t size)
{
  const sphstab_params *p = &o->p;
  size_t n = 0;
  buf[0] = '\0';
  if (o->map == MAP_AS_EPSILON || p->as_epsilon > 0.0 || p->as_epsilon_c > 0.0) {
    if (o->map == MAP_AS_EPSILON)
      n += (size_t)snprintf(buf + n, size - n, "artificial stress as_epsilon (rows)");
    else
      n += (size_t)snprintf(buf + n, size - n, "artificial stress as_epsilon %g", p->as_epsilon);
    if (p->as_epsilon_c > 0.0)
      n += (size_t)snprintf(buf + n, size - n, ", as_epsilon_c %g", p->as_epsilon_c);
    n += (size_t)snprintf(buf + n, size - n, " (n %g, dp ", p->as_n);
    n += (size_t)(p->as_dp > 0.0 ? snprintf(buf + n, size - n, "%g dx", p->as_dp)
                                 : snprintf(buf + n, size - n, "= dx"));
    n += (size_t)snprintf(buf + n, size - n, ", R %s)", p->as_frozen ? "frozen" : "per particle");
  }
  if (p->xsph_epsilon > 0.0)
    n += (size_t)snprintf(buf + n, size - n, "%sXSPH %g", n ? "; " : "", p->xsph_epsilon);
  if (p->eos == SPHSTAB_EOS_TAIT && o->map == MAP_BACKGROUND_PRESSURE)
    n += (size_t)snprintf(buf + n, size - n, "%sEOS tait (gamma %g, P_b/K (rows))", n ? "; " : "",
                          p->gamma);
  else if (p->eos == SPHSTAB_EOS_TAIT)
    n += (size_t)snprintf(buf + n, size - n, "%sEOS tait (gamma %g, P_b %g K)", n ? "; " : "",
                          p->gamma, p->background_pressure);
  else if (p->eos == SPHSTAB_EOS_POLYTROPE)
    n += (size_t)snprintf(buf + n, size - n, "%sEOS polytrope (gamma %g)", n ? "; " : "", p->gamma);
  if (p->integrator != SPHSTAB_INTEGRATOR_LEAPFROG && n < size)
    snprintf(buf + n, size - n, "%sintegrator %s", n ? "; " : "",
             cli_enum(SPHSTAB_ENUM_INTEGRATOR, p->integrator));
}

/* A unit vector as "(0.7071, 0.7071)" with dim components. */
static const char *vec_text(const double *v, int dim, char *buf, size_t size)
{
  size_t len = (size_t)snprintf(buf, size, "(");
  int a;
  for (a = 0; a < dim && len < size; a++)
    len += (size_t)snprintf(buf + len, size - len, "%s%.4g", a ? ", " : "",
                            fabs(v[a]) < 5e-17 ? 0.0 : v[a]);
  if (len < size)
    snprintf(buf + len, size - len, ")");
  return buf;
}

void cli_header(const map *m)
{
  static const char *const what[] = {"verdict at the chosen time step",
                                     "growth rate ln|lambda_max|/dt in c/dx at the chosen dt",
                                     "largest stable time step, as the CFL number c dt_max / h",
                                     "sign of Swegle's criterion c_T T sum_odd W''(j dx)"};
  const options *o = m->o;
  const char *k = sphstab_kernel_name(o->p.kernel);
  char u[80], v[80], buf[512];
  int nd = o->p.dim > 1 || o->map == MAP_ZONE || o->map == MAP_DIRECTION;
  sphstab_map_spec s;
  sphstab_map_plan_spec(m->plan, &s);
  printf("sphstab stability map: %s\n", o->show == SHOW_CRITERION && o->p.dim > 1
                                            ? "sign of the criterion at the zone-boundary modes"
                                            : what[o->show]);
  if (nd && o->map == MAP_DIRECTION)
    printf("%dD %s lattice: each mode theta = |k| dx n along n = %s\n", o->p.dim,
           cli_lattice_name(o), vec_text(s.direction, o->p.dim, u, sizeof u));
  else if (nd)
    printf("%dD %s lattice: %s\n", o->p.dim, cli_lattice_name(o),
           o->map == MAP_ZONE ? "each mode theta = k dx over a plane of the zone"
                              : "maximum over the Brillouin zone (the library's verdict)");
  else if (o->map == MAP_THETA)
    printf("each mode theta = k dx at strain %g; ", o->at_strain);
  else
    printf("%s", o->theta_pi ? "the 2 dx mode only (theta = pi, Swegle's criterion); "
                             : "maximum over theta in (0, pi] (the library's verdict); ");
  if (o->map == MAP_KERNEL)
    printf("strain %g\n", o->at_strain);
  else if (o->map == MAP_ZONE)
    printf("kernel %s, h/dx %g, strain %g\n", k, o->hdx[0], o->at_strain);
  else if (rows_are_schemes(o) || o->map == MAP_DIRECTION)
    printf("kernel %s, strain %g\n", k, o->at_strain);
  else
    printf("kernel %s\n", k);
  printf("form %s, density %s, alpha %g, epsilon %g, CFL c dt/h = %g",
         cli_enum(SPHSTAB_ENUM_FORM, o->p.form), cli_density_name(m),
         o->p.alpha, o->p.epsilon, o->cfl);
  if (!nd && o->p.lattice != SPHSTAB_LATTICE_DEFAULT)
    printf(", dim %d, lattice %s", o->p.dim, cli_lattice_name(o));
  printf("\n");
  if (o->h_convention != HCONV_SPHSTAB && o->map != MAP_ZONE)
    printf("h/dx across in the %s convention; the library's h is converted per kernel\n",
           o->h_convention == HCONV_SUPPORT ? "support radius (H = kappa h)" : "Dehnen & Aly");
  scheme_words(o, buf, sizeof buf);
  if (!cli_schemes_default(o) && buf[0] != '\0')
    printf("%s\n", buf);
  if (o->p.shear_modulus > 0.0 || o->prestress != SPHSTAB_PRESTRESS_NONE) {
    printf("elastic solid: G/K %g, prestress %s", o->p.shear_modulus,
           cli_enum(SPHSTAB_ENUM_PRESTRESS, o->prestress));
    if (o->prestress != SPHSTAB_PRESTRESS_NONE)
      printf(" s/K %g along %s", o->prestress_mag,
             vec_text(o->prestress_axis, o->p.dim, u, sizeof u));
    printf(" (the deviator; the isotropic part is the strain's)\n");
  }
  if (o->with_remedy)
    printf("each cell: the scene without the remedy (as_epsilon, as_epsilon_c, xsph 0) "
           "against with it\n");
  if (o->map == MAP_ZONE && o->p.dim == 3)
    printf("theta = pi (a u + b v), u = %s across, v = %s down\n",
           vec_text(s.plane_u, 3, u, sizeof u), vec_text(s.plane_v, 3, v, sizeof v));
  printf("\n");
}

static void remedy_legend(const map *m)
{
  size_t i, n = m->nx * m->ny, helps = 0, hurts = 0;
  for (i = 0; i < n; i++) {
    helps += strcmp(cli_remedy_word(m, i), "helps") == 0;
    hurts += strcmp(cli_remedy_word(m, i), "hurts") == 0;
  }
  printf("  +  the remedy helps: its verdict is better than without it (e.g. unstable\n"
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
         m->o->p.dim > 1 ? "criterion's zone-boundary modes" : "2 dx mode", helps, hurts, n);
}

/* The verdict legend: of one mode a cell, or of the maximum over modes. */
static void verdict_legend(const options *o)
{
  int theta = o->map == MAP_THETA, nd = o->p.dim > 1;
  if (cli_y_in_pi(o)) {
    printf("  U  %s: this mode grows for every dt and viscosity\n"
           "  t  unstable at this time step: dt above this mode's limit\n"
           "  -  %s to round-off: neutral\n"
           "  .  %s and dt within this mode's limit: stable\n",
           theta ? "s(theta) > 0" : "S(k) has an eigenvalue > 0",
           theta ? "s(theta) = 0" : "the largest eigenvalue of S(k) is 0",
           theta ? "s(theta) < 0" : "every eigenvalue of S(k) has Re < 0");
    return;
  }
  printf("  U  unstable for every dt: %s\n", nd ? "a zone-boundary mode grows (criterion > 0)"
                                                : "the 2 dx mode grows (T sum_odd W'' > 0)");
  if (!o->theta_pi)
    printf("  u  %s\n", nd ? "unstable for every dt, but not at the criterion's zone-boundary modes"
                           : "unstable for every dt at some theta < pi only");
  printf("  t  unstable at this time step: dt > dt_max (stable for a smaller dt)\n"
         "  -  marginal: a neutral mode (no exponential growth; the displacement can\n"
         "     drift linearly), and dt <= dt_max\n"
         "  .  stable at this time step: dt <= dt_max\n");
}

void cli_legend(const map *m, double step, double vmax, int top)
{
  const options *o = m->o;
  if (o->with_remedy)
    remedy_legend(m);
  else if (o->show == SHOW_GROWTH)
    printf("  .  no exponential growth at this dt (stable or neutral, and dt <= dt_max)\n"
           "  d  growth rate in ((d-1) q, d q] with q = %g c/dx; the largest is %.4g\n"
           "     c/dx (digit %d)\n",
           step, vmax, top);
  else if (o->show == SHOW_DTMAX)
    printf("  U  unstable for every dt (dt_max = 0)\n"
           "  d  c dt_max / h in [d q, (d+1) q) with q = %g; the largest is %.4g (digit %d)\n"
           "  *  no limit: every dt is stable\n"
           "     (in colour: green where c dt/h = %g is within c dt_max / h, else yellow)\n",
           step, vmax, top, o->cfl);
  else if (o->show == SHOW_CRITERION && o->p.dim > 1)
    printf("  +  criterion > 0: a zone-boundary mode K (every sin K.x_j = 0) grows for\n"
           "     every dt and viscosity\n"
           "  0  zero to round-off: the largest such mode is neutral\n"
           "  -  negative: the zone-boundary modes are stable for small enough dt\n"
           "criterion: the largest eigenvalue of (c_T T / 4) T(K) over those K\n");
  else if (o->show == SHOW_CRITERION)
    printf("  +  c_T T sum_odd W'' > 0: the 2 dx mode grows for every dt and viscosity\n"
           "  0  zero to round-off: the 2 dx mode is neutral\n"
           "  -  negative: the 2 dx mode is stable for small enough dt\n");
  else
    verdict_legend(o);
  if (o->map == MAP_STRAIN)
    printf("strain = 1 - rho0/rho: negative is tension, positive compression\n");
  if (o->map == MAP_AS_EPSILON)
    printf("as_epsilon: the artificial stress R = -as_epsilon sigma/rho^2 in tension (0: none)\n");
  else if (o->map == MAP_BACKGROUND_PRESSURE)
    printf("P_b/K: the background pressure of P = (K/gamma) ((rho/rho0)^gamma - 1) + P_b, "
           "sigma = -P\n");
}

void cli_matrix_comments(const map *m)
{
  const options *o = m->o;
  int nd = o->p.dim > 1;
  char u[80], v[80], buf[512];
  sphstab_map_spec s;
  size_t i;
  sphstab_map_plan_spec(m->plan, &s);
  printf("# " PROG ", gnuplot: plot FILE nonuniform matrix using 1:2:3 with image\n# value: ");
  if ((o->map == MAP_ZONE || o->map == MAP_DIRECTION) && o->show == SHOW_VERDICT)
    printf("verdict code of the cell's mode: 0 stable at this dt, 1 marginal, 2 unstable (S(k) has "
           "an eigenvalue > 0), 4 unstable at this time step (dt above the mode's limit)\n");
  else if (o->show == SHOW_VERDICT)
    printf("verdict code: 0 stable at this dt, 1 marginal, 2 unstable (not %s), 3 unstable (%s), 4 "
           "unstable at this time step (dt > dt_max)\n",
           nd ? "at the criterion's zone-boundary modes" : "the 2 dx mode",
           nd ? "a zone-boundary mode grows" : "the 2 dx mode");
  else if (o->show == SHOW_GROWTH)
    printf("growth rate ln|lambda_max|/dt in c/dx (0 where no mode grows at this dt)\n");
  else if (o->show == SHOW_DTMAX)
    printf("c dt_max / h (0: unstable for every dt; inf: no limit)\n");
  else
    printf("sign of %s (0: zero to round-off)\n",
           nd ? "the criterion, the largest (c_T T / 4) T(K) at the zone-boundary modes K"
              : "c_T T sum_odd W''");
  printf("# x: %s; y: %s\n",
         o->map != MAP_ZONE ? cli_x_name(o)
         : plane(o)         ? "pi a (radians)"
                            : "theta_x = k_x dx (radians)",
         plane(o) ? "pi b (radians)" : kinds[o->map].matrix_y);
  if (o->map == MAP_KERNEL) {
    printf("# kernels:");
    for (i = 0; i < m->ny; i++)
      printf(" %zu=%s", i, sphstab_kernel_name(sphstab_kernel_get(i)));
    printf("\n");
  }
  printf("# kernel %s, %s, form %s, density %s, alpha %g, epsilon %g, cfl %g, strain %s\n",
         o->map == MAP_KERNEL ? "(rows)" : sphstab_kernel_name(o->p.kernel),
         kinds[o->map].modes ? kinds[o->map].modes
         : o->theta_pi       ? "theta pi"
         : nd                ? "max over the Brillouin zone"
                             : "max over theta",
         cli_enum(SPHSTAB_ENUM_FORM, o->p.form), cli_density_name(m),
         o->p.alpha, o->p.epsilon, o->cfl, o->map == MAP_STRAIN ? "(rows)" : "fixed");
  if (nd)
    printf("# dim %d, lattice %s\n", o->p.dim, cli_lattice_name(o));
  if (o->map == MAP_ZONE)
    printf("# h/dx %g; theta = x u + y v with u = %s, v = %s\n", o->hdx[0],
           vec_text(s.plane_u, o->p.dim, u, sizeof u), vec_text(s.plane_v, o->p.dim, v, sizeof v));
  else if (o->map == MAP_DIRECTION)
    printf("# theta = y n with n = %s\n", vec_text(s.direction, o->p.dim, u, sizeof u));
  if (cli_schemes_default(o))
    return;
  scheme_words(o, buf, sizeof buf);
  if (rows_are_schemes(o))
    printf("# strain %g\n", o->at_strain);
  if (buf[0] != '\0')
    printf("# %s\n", buf);
}
