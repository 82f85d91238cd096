/* nd.c: stability_map's one-mode maps of 2D/3D (a plane of the Brillouin zone, a direction): their options, checks and modes. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "map.h"

/*
 * Two map kinds with one mode per cell, and what the other maps say in
 * 2D/3D:
 *
 *   --map zone       theta = pi (a u + b v) over a plane of the zone: a
 *                    across (--zone-x), b down (--zone-y), at one h/dx and
 *                    strain; u, v the x and y axes, or in 3D the
 *                    orthogonal directions of --plane U:V;
 *   --map direction  theta = |k| dx n along the direction n of
 *                    --direction, h/dx across, |k| dx / pi down (--k-range),
 *                    as Dehnen & Aly (2012) plot their modes.
 *
 * Each cell is sphstab_cell_eval at its mode: the library's verdict of the
 * mode (the largest eigenvalue of S(k) by its round-off rule), its dt
 * limit and its growth rate at the cell's dt.  In 2D/3D the strain and
 * kernel maps take the maximum over the Brillouin zone (the library's
 * search); their "2 dx mode" becomes the criterion's zone-boundary modes
 * (docs/theory.md), and --map theta and --theta pi, which are about the
 * chain's one angle, are refused with the map to use instead.  What the
 * outputs say in those maps is in nd_words.c.
 */

/* Default grids: the zone map's step 0.05 across and 0.1 down (terminal
 * cells are about twice as tall as wide), over -1.5..1.5 (the first zone of
 * the square and hexagonal lattices, with a margin); the direction map's
 * |k| dx from 0 to pi in 21 rows, h/dx as the strain map. */
#define ZONE_COLS 61
#define ZONE_ROWS 31
#define ZONE_HDX 1.3
#define ZONE_LO (-1.5)
#define ZONE_HI 1.5

/* A finite number taking the whole of s. */
static int number(const char *s, double *x)
{
  char *end;
  double v;
  errno = 0;
  v = strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !isfinite(v))
    return 0;
  *x = v;
  return 1;
}

/* "A,B[,C]" (1 to 3 finite numbers, not all 0) into v; the count, or 0. */
static int vector(const char *s, double *v)
{
  char buf[128], *tok, *save = NULL;
  int n = 0;
  double big = 0.0;
  if (strlen(s) >= sizeof buf)
    return 0;
  strcpy(buf, s);
  for (tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save)) {
    if (n == 3 || !number(tok, &v[n]))
      return 0;
    big = fmax(big, fabs(v[n]));
    n++;
  }
  return big > 0.0 ? n : 0;
}

/* The ranges of theta are bounded so that pi times them is an angle whose
 * cosine still means something (beyond 1e6 pi a double angle has lost 10
 * of its digits to the reduction). */
#define RANGE_MAX 1e6

/* "LO:HI" with LO <= HI, both finite and within RANGE_MAX. */
static int range(const char *s, double *r)
{
  char buf[128], *colon;
  if (strlen(s) >= sizeof buf)
    return 0;
  strcpy(buf, s);
  if ((colon = strchr(buf, ':')) == NULL)
    return 0;
  *colon = '\0';
  return number(buf, &r[0]) && number(colon + 1, &r[1]) && r[0] <= r[1] &&
         fabs(r[0]) <= RANGE_MAX && fabs(r[1]) <= RANGE_MAX;
}

int map_nd_option(options *o, const char *opt, const char *arg, int *status)
{
  *status = 0;
  if (strcmp(opt, "--direction") == 0) {
    if ((o->axis_n[0] = vector(arg, o->axis[0])) == 0)
      *status = map_fail_option(opt, arg,
                                "expected X[,Y[,Z]], one component per dimension, "
                                "not all 0");
    o->given |= GIVEN_DIRECTION;
  } else if (strcmp(opt, "--plane") == 0) {
    char buf[256], *colon = NULL;
    int ok = strlen(arg) < sizeof buf;
    if (ok) {
      strcpy(buf, arg);
      colon = strchr(buf, ':');
      ok = colon != NULL;
    }
    if (ok) {
      *colon = '\0';
      ok = vector(buf, o->axis[0]) == 3 && vector(colon + 1, o->axis[1]) == 3;
    }
    if (!ok)
      *status = map_fail_option(opt, arg, "expected UX,UY,UZ:VX,VY,VZ, two directions of 3D");
    o->axis_n[0] = o->axis_n[1] = 3;
    o->given |= GIVEN_PLANE;
  } else if (strcmp(opt, "--zone-x") == 0 || strcmp(opt, "--zone-y") == 0) {
    int y = opt[7] == 'y';
    if (!range(arg, y ? o->zone_y : o->zone_x))
      *status = map_fail_option(opt, arg, "expected LO:HI in units of pi, -1e6 <= LO <= HI <= 1e6");
    o->given |= y ? GIVEN_ZONE_Y : GIVEN_ZONE_X;
  } else if (strcmp(opt, "--k-range") == 0) {
    if (!range(arg, o->k_range) || o->k_range[0] < 0.0)
      *status = map_fail_option(opt, arg, "expected LO:HI, |k| dx / pi with 0 <= LO <= HI <= 1e6");
    o->given |= GIVEN_K_RANGE;
  } else {
    return 0;
  }
  return 1;
}

/* Normalise v (n components, not all 0; the rest set to 0), scaled by its
 * largest component first so that no square over- or underflows. */
static void unit(double *v, int n)
{
  double big = 0.0, norm = 0.0;
  int a;
  for (a = 0; a < 3; a++) {
    if (a >= n)
      v[a] = 0.0;
    big = fmax(big, fabs(v[a]));
  }
  for (a = 0; a < n; a++) {
    v[a] /= big;
    norm += v[a] * v[a];
  }
  norm = sqrt(norm);
  for (a = 0; a < n; a++)
    v[a] /= norm;
}

static const char *const nd_option_names[] = {"--direction", "--plane", "--zone-x", "--zone-y",
                                              "--k-range"};

/* The first of the given bits of mask among the options of this file. */
static const char *nd_given(unsigned given, unsigned mask)
{
  static const unsigned bits[] = {GIVEN_DIRECTION, GIVEN_PLANE, GIVEN_ZONE_X, GIVEN_ZONE_Y,
                                  GIVEN_K_RANGE};
  size_t i;
  for (i = 0; i < sizeof bits / sizeof bits[0]; i++)
    if (given & mask & bits[i])
      return nd_option_names[i];
  return "?";
}

/* The grid checks shared by the two kinds: ordered ranges, the cell limit. */
static int grid_checks(const options *o, const char *xopt, const char *yopt)
{
  if (o->nx > 1 && !(o->x0 < o->x1))
    return map_fail_option(xopt, NULL, "LO must be less than HI when --cols > 1");
  if (o->ny > 1 && !(o->y0 < o->y1))
    return map_fail_option(yopt, NULL, "LO must be less than HI when --rows > 1");
  if (o->nx * o->ny > MAX_CELLS) {
    fprintf(stderr, "stability_map: --cols %ld --rows %ld: %ld cells, more than the limit of %ld\n",
            o->nx, o->ny, o->nx * o->ny, MAX_CELLS);
    return 2;
  }
  return 0;
}

/* The checks of --map zone and --map direction. */
static int one_mode_checks(options *o)
{
  unsigned g = o->given, bad;
  const char *name = o->map == MAP_ZONE ? "--map zone" : "--map direction";
  char why[160];
  bad = g & (GIVEN_STRESS | GIVEN_SOUND_SPEED | GIVEN_AT_THETA | GIVEN_DT);
  if (bad)
    return map_fail_option(bad & GIVEN_STRESS        ? "--stress"
                           : bad & GIVEN_SOUND_SPEED ? "--sound-speed"
                           : bad & GIVEN_AT_THETA    ? "--at-theta"
                                                     : "--dt",
                           NULL, "applies only to --report");
  bad = g & (GIVEN_STRAIN | GIVEN_THETA_RANGE | GIVEN_THETA);
  if (bad) {
    snprintf(why, sizeof why, "does not apply to %s (one mode a cell, at --at-strain)", name);
    return map_fail_option(bad & GIVEN_STRAIN  ? "--strain"
                           : bad & GIVEN_THETA ? "--theta"
                                               : "--theta-range",
                           NULL, why);
  }
  if (o->show == SHOW_CRITERION) {
    snprintf(why, sizeof why,
             "means nothing on %s: the criterion is a property of the scene, the same in "
             "every cell of one mode; use --map strain or --map kernel",
             name);
    return map_fail_option("--show criterion", NULL, why);
  }
  if (o->map == MAP_ZONE) {
    bad = g & (GIVEN_DIRECTION | GIVEN_K_RANGE);
    if (bad)
      return map_fail_option(nd_given(g, bad), NULL, "applies only to --map direction");
    if (o->dim < 2)
      return map_fail_option("--map zone", NULL,
                             "needs --dim 2 or 3 (the 1D zone is a line: use --map theta)");
    if ((g & GIVEN_PLANE) && o->dim != 3)
      return map_fail_option("--plane", NULL,
                             "applies only to --dim 3 (in 2D the zone is "
                             "the plane of theta_x and theta_y)");
    if (!(g & GIVEN_HDX))
      o->x0 = o->x1 = ZONE_HDX;
    if (o->x0 != o->x1)
      return map_fail_option("--hdx", NULL,
                             "--map zone needs one value H: its columns are "
                             "theta, not h/dx");
    o->zone_hdx = o->x0;
    if (!(g & GIVEN_PLANE)) {
      memset(o->axis, 0, sizeof o->axis);
      o->axis[0][0] = o->axis[1][1] = 1.0;
    } else {
      double dot = 0.0;
      int a;
      unit(o->axis[0], 3);
      unit(o->axis[1], 3);
      for (a = 0; a < 3; a++)
        dot += o->axis[0][a] * o->axis[1][a];
      if (fabs(dot) > 1e-12)
        return map_fail_option("--plane", NULL,
                               "the two directions must be orthogonal "
                               "(the map's axes are at right angles)");
    }
    o->x0 = (g & GIVEN_ZONE_X) ? o->zone_x[0] : ZONE_LO;
    o->x1 = (g & GIVEN_ZONE_X) ? o->zone_x[1] : ZONE_HI;
    o->y0 = (g & GIVEN_ZONE_Y) ? o->zone_y[0] : ZONE_LO;
    o->y1 = (g & GIVEN_ZONE_Y) ? o->zone_y[1] : ZONE_HI;
    if (!(g & GIVEN_COLS))
      o->nx = ZONE_COLS;
    if (!(g & GIVEN_ROWS))
      o->ny = ZONE_ROWS;
    return grid_checks(o, "--zone-x", "--zone-y");
  }
  bad = g & (GIVEN_PLANE | GIVEN_ZONE_X | GIVEN_ZONE_Y);
  if (bad)
    return map_fail_option(nd_given(g, bad), NULL, "applies only to --map zone");
  if (!(g & GIVEN_DIRECTION)) {
    memset(o->axis[0], 0, sizeof o->axis[0]);
    o->axis[0][0] = 1.0;
  } else if (o->axis_n[0] != o->dim) {
    snprintf(why, sizeof why, "expected %d component%s (--dim %d), got %d", o->dim,
             o->dim == 1 ? "" : "s", o->dim, o->axis_n[0]);
    return map_fail_option("--direction", NULL, why);
  } else {
    unit(o->axis[0], o->dim);
  }
  o->y0 = (g & GIVEN_K_RANGE) ? o->k_range[0] : 0.0;
  o->y1 = (g & GIVEN_K_RANGE) ? o->k_range[1] : 1.0;
  return grid_checks(o, "--hdx", "--k-range");
}

int map_nd_cross_check(options *o, int *done)
{
  unsigned g = o->given,
           mine = GIVEN_DIRECTION | GIVEN_PLANE | GIVEN_ZONE_X | GIVEN_ZONE_Y | GIVEN_K_RANGE;
  *done = 0;
  if (o->action == ACT_REPORT || (o->map != MAP_ZONE && o->map != MAP_DIRECTION)) {
    if (g & mine)
      return map_fail_option(nd_given(g, mine), NULL,
                             (g & mine & (GIVEN_DIRECTION | GIVEN_K_RANGE))
                                 ? "applies only to --map direction"
                                 : "applies only to --map zone");
    if (o->action == ACT_REPORT) {
      if (o->dim > 1 && o->ntheta % (size_t)o->dim != 0) {
        char why[120];
        snprintf(why, sizeof why,
                 "in %dD a mode is %d numbers theta_a/pi, so a multiple of %d (got %zu)", o->dim,
                 o->dim, o->dim, o->ntheta);
        return map_fail_option("--at-theta", NULL, why);
      }
      return 0;
    }
    if (o->dim > 1 && o->map == MAP_THETA)
      return map_fail_option("--map theta", NULL,
                             "is the chain's one angle theta = k dx; in 2D/3D use --map "
                             "direction (modes along a direction) or --map zone (a plane of "
                             "the Brillouin zone)");
    if (o->dim > 1 && o->theta_pi)
      return map_fail_option("--theta pi", NULL,
                             "is the chain's 2 dx mode; in 2D/3D the criterion's modes are "
                             "the zone-boundary modes of --show criterion, and --map zone "
                             "shows any mode");
    return 0;
  }
  *done = 1;
  return one_mode_checks(o);
}

int map_one_mode(const options *o)
{
  return o->map == MAP_THETA || o->map == MAP_ZONE || o->map == MAP_DIRECTION || o->theta_pi;
}

int map_y_in_pi(const options *o)
{
  return o->map == MAP_THETA || o->map == MAP_ZONE || o->map == MAP_DIRECTION;
}

void map_mode(const options *o, long ix, long iy, double *theta)
{
  int a;
  theta[0] = theta[1] = theta[2] = 0.0;
  if (o->map == MAP_ZONE) {
    /* pi a and pi b are exact multiples of pi at grid points such as 1. */
    double pa = M_PI * map_x(o, ix), pb = map_y(o, iy);
    for (a = 0; a < 3; a++)
      theta[a] = pa * o->axis[0][a] + pb * o->axis[1][a] + 0.0; /* + 0: no -0 */
  } else if (o->map == MAP_DIRECTION) {
    double k = map_y(o, iy);
    for (a = 0; a < 3; a++)
      theta[a] = k * o->axis[0][a] + 0.0;
  } else if (o->map == MAP_THETA) {
    theta[0] = map_y(o, iy);
  } else {
    theta[0] = M_PI; /* --theta pi */
  }
}
