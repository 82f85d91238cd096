/* nd_words.c: what stability_map's outputs say in 2D/3D and on the one-mode maps: headers, axis names, legends, matrix comments. */
#include <math.h>
#include <stdio.h>

#include "map.h"

/*
 * The words of the zone and direction maps (nd.c) and of every map in
 * 2D/3D, where the verdict is the maximum over the Brillouin zone and the
 * paper's 2 dx mode becomes the criterion's zone-boundary modes
 * (docs/theory.md section 8).  term.c and render.c call these only for
 * those maps, so the 1D outputs keep their words.
 */

const char *map_lattice_name(const options *o)
{
  if (o->lattice != SPHSTAB_LATTICE_DEFAULT)
    return map_lattice_names[o->lattice];
  return o->dim == 2 ? "square" : o->dim == 3 ? "cubic" : "chain";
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

void map_nd_header(const options *o)
{
  char u[80], v[80];
  const char *kernel = sphstab_kernel_name(map_chosen_kernel(o));
  printf("%dD %s lattice: ", o->dim, map_lattice_name(o));
  switch (o->map) {
  case MAP_ZONE:
    printf("each mode theta = k dx over a plane of the zone\n");
    printf("kernel %s, h/dx %g, strain %g\n", kernel, o->zone_hdx, o->at_strain);
    break;
  case MAP_DIRECTION:
    printf("each mode theta = |k| dx n along n = %s\n", vec_text(o->axis[0], o->dim, u, sizeof u));
    printf("kernel %s, strain %g\n", kernel, o->at_strain);
    break;
  case MAP_KERNEL:
    printf("maximum over the Brillouin zone (the library's verdict)\n");
    printf("strain %g\n", o->at_strain);
    break;
  default:
    printf("maximum over the Brillouin zone (the library's verdict)\n");
    if (map_rows_are_schemes(o))
      printf("kernel %s, strain %g\n", kernel, o->at_strain);
    else
      printf("kernel %s\n", kernel);
  }
  printf("form %s, density %s, alpha %g, epsilon %g, CFL c dt/h = %g\n", map_form_names[o->form],
         map_density_names[o->density], o->alpha, o->epsilon, o->cfl);
  map_scheme_header(o);
  if (o->map == MAP_ZONE && o->dim == 3)
    printf("theta = pi (a u + b v), u = %s across, v = %s down\n",
           vec_text(o->axis[0], 3, u, sizeof u), vec_text(o->axis[1], 3, v, sizeof v));
  printf("\n");
}

const char *map_x_name(const options *o)
{
  if (o->map != MAP_ZONE)
    return "h/dx";
  return o->dim == 3 && (o->given & GIVEN_PLANE) ? "a" : "theta_x/pi";
}

const char *map_y_name(const options *o)
{
  switch (o->map) {
  case MAP_STRAIN:
    return "strain";
  case MAP_THETA:
    return "theta/pi";
  case MAP_KERNEL:
    return "kernel";
  case MAP_ZONE:
    return o->dim == 3 && (o->given & GIVEN_PLANE) ? "b" : "theta_y/pi";
  case MAP_AS_EPSILON:
    return "as_epsilon";
  case MAP_BACKGROUND_PRESSURE:
    return "P_b/K";
  default:
    return "|k|dx/pi";
  }
}

const char *map_mode_words(const options *o)
{
  if (o->map == MAP_THETA)
    return "theta (rows)";
  if (o->map == MAP_ZONE)
    return "one mode a cell, theta over a plane of the zone (rows and columns)";
  if (o->map == MAP_DIRECTION)
    return "one mode a cell, k along a direction, |k| dx (rows)";
  if (o->theta_pi)
    return "theta pi";
  return o->dim > 1 ? "max over the Brillouin zone" : "max over theta";
}

void map_nd_matrix_comment(const options *o)
{
  char u[80], v[80];
  if (o->map == MAP_ZONE)
    printf("# h/dx %g; theta = x u + y v with u = %s, v = %s\n", o->zone_hdx,
           vec_text(o->axis[0], o->dim, u, sizeof u), vec_text(o->axis[1], o->dim, v, sizeof v));
  else if (o->map == MAP_DIRECTION)
    printf("# theta = y n with n = %s\n", vec_text(o->axis[0], o->dim, u, sizeof u));
}

int map_nd_legend(const options *o)
{
  if (o->show == SHOW_CRITERION) {
    if (o->dim == 1)
      return 0;
    printf("  +  criterion > 0: a zone-boundary mode K (every sin K.x_j = 0) grows for\n"
           "     every dt and viscosity\n");
    printf("  0  zero to round-off: the largest such mode is neutral\n");
    printf("  -  negative: the zone-boundary modes are stable for small enough dt\n");
    printf("criterion: the largest eigenvalue of (c_T T / 4) T(K) over those K\n");
    return 1;
  }
  if (o->show != SHOW_VERDICT)
    return 0;
  if (o->map == MAP_ZONE || o->map == MAP_DIRECTION) {
    printf("  U  S(k) has an eigenvalue > 0: this mode grows for every dt and viscosity\n");
    printf("  t  unstable at this time step: dt above this mode's limit\n");
    printf("  -  the largest eigenvalue of S(k) is 0 to round-off: neutral\n");
    printf("  .  S(k) negative definite and dt within this mode's limit: stable\n");
    return 1;
  }
  if (o->dim == 1)
    return 0;
  printf("  U  unstable for every dt: a zone-boundary mode grows (criterion > 0)\n");
  printf("  u  unstable for every dt, but not at the criterion's zone-boundary modes\n");
  printf("  t  unstable at this time step: dt > dt_max (stable for a smaller dt)\n");
  printf("  -  marginal: a neutral mode (no exponential growth; the displacement can\n"
         "     drift linearly), and dt <= dt_max\n");
  printf("  .  stable at this time step: dt <= dt_max\n");
  return 1;
}
