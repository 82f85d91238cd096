/* schemes.c: stability_map's options of artificial stress, XSPH, the EOS and the integrator; the as-epsilon and background-pressure maps. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "map.h"

/*
 * The sphstab_params fields of the schemes (remedies, EOS, integrator), one option each, read into the
 * options and passed to every cell unchanged (map_scheme_params): the
 * library validates them again and map_explain_params names the option
 * behind a field it refuses.  Two map kinds put one of them down the
 * rows, h/dx across, at --at-strain:
 *
 *   --map as-epsilon           as_epsilon, the tension coefficient of the
 *                              artificial stress (--as-epsilon LO:HI);
 *   --map background-pressure  the Tait EOS's background pressure P_b in
 *                              units of K (--background-pressure LO:HI).
 *
 * Options that mean nothing in the chosen setting (--gamma with the linear
 * EOS, --as-n without artificial stress, a range on another map) are
 * refused, as the program's other options are, rather than ignored.
 */

/* Default rows of the schemes' maps: as_epsilon 0..0.5 and P_b 0..0.05 K
 * in 21 rows (steps 0.025 and 0.0025), which hold PySPH's eps = 0.3 and,
 * at the default strain -0.01, the P_b = 0.0096 K where the stress of the
 * Tait EOS (gamma 7) changes sign. */
#define AS_LO 0.0
#define AS_HI 0.5
#define PB_LO 0.0
#define PB_HI 0.05

const char *const map_eos_names[] = {"linear", "tait", "polytrope", NULL};
const char *const map_integrator_names[] = {"leapfrog", "kdk", "pec", NULL};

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

/* "X" (r = X:X, returns 1) or "LO:HI" with LO <= HI (returns 2); 0 if neither. */
static int value_or_range(const char *s, double *r)
{
  char buf[128], *colon;
  if (strlen(s) >= sizeof buf)
    return 0;
  strcpy(buf, s);
  if ((colon = strchr(buf, ':')) == NULL)
    return number(buf, &r[0]) && number(buf, &r[1]) ? 1 : 0;
  *colon = '\0';
  return number(buf, &r[0]) && number(colon + 1, &r[1]) && r[0] <= r[1] ? 2 : 0;
}

/* A number >= lo (strict: > lo) into *x; 0, or 2 after a message. */
static int bounded(const char *opt, const char *arg, double lo, int strict, double *x)
{
  double v;
  if (!number(arg, &v) || (strict ? !(v > lo) : !(v >= lo)))
    return map_fail_option(opt, arg,
                           strict ? "expected a finite number > 0" : "expected a finite number >= 0");
  *x = v;
  return 0;
}

int map_scheme_option(options *o, const char *opt, const char *arg, int *status)
{
  int x = 0, kind;
  *status = 0;
  if (strcmp(opt, "--as-epsilon") == 0) {
    kind = value_or_range(arg, o->as_range);
    if (kind == 0 || o->as_range[0] < 0.0)
      *status = map_fail_option(opt, arg,
                                "expected a finite number >= 0 (or LO:HI with 0 <= LO <= HI "
                                "on --map as-epsilon)");
    o->as_epsilon = o->as_range[0];
    o->sgiven |= SGIVEN_AS_EPSILON | (kind == 2 ? SGIVEN_AS_RANGE : 0U);
  } else if (strcmp(opt, "--background-pressure") == 0) {
    kind = value_or_range(arg, o->pb_range);
    if (kind == 0)
      *status = map_fail_option(opt, arg,
                                "expected a finite number, P_b in units of K (or LO:HI on --map "
                                "background-pressure)");
    o->pb = o->pb_range[0];
    o->sgiven |= SGIVEN_PB | (kind == 2 ? SGIVEN_PB_RANGE : 0U);
  } else if (strcmp(opt, "--as-epsilon-c") == 0) {
    *status = bounded(opt, arg, 0.0, 0, &o->as_epsilon_c);
    o->sgiven |= SGIVEN_AS_EPSILON_C;
  } else if (strcmp(opt, "--as-n") == 0) {
    *status = bounded(opt, arg, 0.0, 1, &o->as_n);
    o->sgiven |= SGIVEN_AS_N;
  } else if (strcmp(opt, "--as-dp") == 0) {
    *status = bounded(opt, arg, 0.0, 0, &o->as_dp);
    o->sgiven |= SGIVEN_AS_DP;
  } else if (strcmp(opt, "--xsph") == 0) {
    *status = bounded(opt, arg, 0.0, 0, &o->xsph);
    o->sgiven |= SGIVEN_XSPH;
  } else if (strcmp(opt, "--gamma") == 0) {
    *status = bounded(opt, arg, 0.0, 1, &o->gamma);
    o->sgiven |= SGIVEN_GAMMA;
  } else if (strcmp(opt, "--eos") == 0) {
    if ((*status = map_name_option(opt, arg, map_eos_names,
                                   "equation of state (linear, tait or polytrope)", &x)) == 0)
      o->eos = (sphstab_eos)x;
    o->sgiven |= SGIVEN_EOS;
  } else if (strcmp(opt, "--integrator") == 0) {
    if ((*status = map_name_option(opt, arg, map_integrator_names,
                                   "integrator (leapfrog, kdk or pec)", &x)) == 0)
      o->integrator = (sphstab_integrator)x;
    o->sgiven |= SGIVEN_INTEGRATOR;
  } else {
    return 0;
  }
  return 1;
}

int map_scheme_flag(options *o, const char *opt, int *status)
{
  static const struct {
    const char *name;
    unsigned bit;
  } flags[] = {{"--as-frozen", SGIVEN_AS_FROZEN}, {"--with-remedy", SGIVEN_WITH_REMEDY}};
  size_t i, len;
  *status = 0;
  for (i = 0; i < sizeof flags / sizeof flags[0]; i++) {
    len = strlen(flags[i].name);
    if (strncmp(opt, flags[i].name, len) != 0 || (opt[len] != '\0' && opt[len] != '='))
      continue;
    if (opt[len] == '=') {
      *status = map_fail_option(flags[i].name, NULL, "takes no value (it is a switch)");
      return 1;
    }
    o->sgiven |= flags[i].bit;
    if (flags[i].bit == SGIVEN_AS_FROZEN)
      o->as_frozen = 1;
    else
      o->with_remedy = 1;
    return 1;
  }
  return 0;
}

int map_rows_are_schemes(const options *o)
{
  return o->map == MAP_AS_EPSILON || o->map == MAP_BACKGROUND_PRESSURE;
}

/* The rows of a schemes' map, its range option refused elsewhere. */
static int scheme_rows(options *o)
{
  int as = o->map == MAP_AS_EPSILON;
  const char *opt = as ? "--as-epsilon" : "--background-pressure";
  char why[160];
  if (o->given & (GIVEN_STRAIN | GIVEN_THETA_RANGE)) {
    snprintf(why, sizeof why, "does not apply to --map %s (use --at-strain and %s LO:HI)",
             map_kind_names[o->map], opt);
    return map_fail_option((o->given & GIVEN_STRAIN) ? "--strain" : "--theta-range", NULL, why);
  }
  if (!as && o->eos != SPHSTAB_EOS_TAIT)
    return map_fail_option("--map background-pressure", NULL,
                           "needs --eos tait (the background pressure belongs to the Tait "
                           "equation of state)");
  if (as) {
    o->y0 = (o->sgiven & SGIVEN_AS_EPSILON) ? o->as_range[0] : AS_LO;
    o->y1 = (o->sgiven & SGIVEN_AS_EPSILON) ? o->as_range[1] : AS_HI;
  } else {
    o->y0 = (o->sgiven & SGIVEN_PB) ? o->pb_range[0] : PB_LO;
    o->y1 = (o->sgiven & SGIVEN_PB) ? o->pb_range[1] : PB_HI;
  }
  if (o->ny > 1 && !(o->y0 < o->y1))
    return map_fail_option(opt, NULL, "LO must be less than HI when --rows > 1");
  return 0;
}

int map_scheme_cross_check(options *o)
{
  unsigned s = o->sgiven;
  int as_map = o->action != ACT_REPORT && o->map == MAP_AS_EPSILON;
  int pb_map = o->action != ACT_REPORT && o->map == MAP_BACKGROUND_PRESSURE;
  if ((s & SGIVEN_AS_RANGE) && !as_map)
    return map_fail_option("--as-epsilon", NULL,
                           "a range LO:HI applies only to --map as-epsilon (elsewhere one value)");
  if ((s & SGIVEN_PB_RANGE) && !pb_map)
    return map_fail_option("--background-pressure", NULL,
                           "a range LO:HI applies only to --map background-pressure "
                           "(elsewhere one value)");
  if ((s & SGIVEN_PB) && o->eos != SPHSTAB_EOS_TAIT)
    return map_fail_option("--background-pressure", NULL,
                           "applies only to --eos tait (P = (K/gamma) ((rho/rho0)^gamma - 1) "
                           "+ P_b)");
  if ((s & SGIVEN_GAMMA) && o->eos == SPHSTAB_EOS_LINEAR)
    return map_fail_option("--gamma", NULL, "applies only to --eos tait or --eos polytrope");
  if ((s & (SGIVEN_AS_N | SGIVEN_AS_DP | SGIVEN_AS_FROZEN)) &&
      !(s & (SGIVEN_AS_EPSILON | SGIVEN_AS_EPSILON_C)) && !as_map)
    return map_fail_option((s & SGIVEN_AS_N)    ? "--as-n"
                           : (s & SGIVEN_AS_DP) ? "--as-dp"
                                                : "--as-frozen",
                           NULL,
                           "applies only with artificial stress (--as-epsilon, --as-epsilon-c "
                           "or --map as-epsilon)");
  if (o->with_remedy) {
    if (o->action == ACT_REPORT)
      return map_fail_option("--with-remedy", NULL, "applies only to the maps, not to --report");
    if (o->map == MAP_AS_EPSILON)
      return map_fail_option("--with-remedy", NULL,
                             "means nothing on --map as-epsilon: its rows are the remedy (the "
                             "row as_epsilon = 0 is the map without it)");
    if (!(o->as_epsilon > 0.0 || o->as_epsilon_c > 0.0 || o->xsph > 0.0))
      return map_fail_option("--with-remedy", NULL,
                             "needs a remedy to compare: --as-epsilon, --as-epsilon-c or --xsph "
                             "> 0");
    if (o->format == FMT_MATRIX)
      return map_fail_option("--with-remedy", NULL,
                             "has a terminal and a CSV view, not --format matrix (the CSV has "
                             "both verdicts)");
    if (o->format == FMT_TERM && o->show != SHOW_VERDICT)
      return map_fail_option("--with-remedy", NULL,
                             "compares verdicts: with --show growth, dtmax or criterion use "
                             "--format csv (it has both cells' numbers)");
  }
  return as_map || pb_map ? scheme_rows(o) : 0;
}

void map_scheme_params(const options *o, long iy, sphstab_params *p)
{
  p->as_epsilon = o->as_epsilon;
  p->as_epsilon_c = o->as_epsilon_c;
  p->as_n = o->as_n;
  p->as_dp = o->as_dp;
  p->as_frozen = o->as_frozen;
  p->xsph_epsilon = o->xsph;
  p->eos = o->eos;
  p->gamma = o->gamma;
  p->background_pressure = o->pb;
  p->integrator = o->integrator;
  if (iy >= 0 && o->map == MAP_AS_EPSILON)
    p->as_epsilon = map_y(o, iy);
  else if (iy >= 0 && o->map == MAP_BACKGROUND_PRESSURE)
    p->background_pressure = map_y(o, iy);
}

const char *map_scheme_option_of(const char *field)
{
  static const struct {
    const char *field, *option;
  } opts[] = {{"as_epsilon", "--as-epsilon"},
              {"as_epsilon_c", "--as-epsilon-c"},
              {"as_n", "--as-n"},
              {"as_dp", "--as-dp"},
              {"as_frozen", "--as-frozen"},
              {"xsph_epsilon", "--xsph"},
              {"eos", "--eos"},
              {"gamma", "--gamma"},
              {"background_pressure", "--background-pressure"},
              {"integrator", "--integrator"}};
  size_t i;
  for (i = 0; field != NULL && i < sizeof opts / sizeof opts[0]; i++)
    if (strcmp(field, opts[i].field) == 0)
      return opts[i].option;
  return NULL;
}

void map_scheme_defaults(options *o)
{
  sphstab_params p;
  sphstab_params_init(&p);
  o->as_epsilon = p.as_epsilon;
  o->as_epsilon_c = p.as_epsilon_c;
  o->as_n = p.as_n;
  o->as_dp = p.as_dp;
  o->as_frozen = p.as_frozen;
  o->xsph = p.xsph_epsilon;
  o->eos = p.eos;
  o->gamma = p.gamma;
  o->pb = p.background_pressure;
  o->integrator = p.integrator;
}

/* By value, so that options given at their defaults change nothing. */
int map_schemes_default(const options *o)
{
  options d;
  map_scheme_defaults(&d);
  return !map_rows_are_schemes(o) && !o->with_remedy && o->as_epsilon == d.as_epsilon &&
         o->as_epsilon_c == d.as_epsilon_c && o->as_n == d.as_n && o->as_dp == d.as_dp &&
         o->as_frozen == d.as_frozen && o->xsph == d.xsph && o->eos == d.eos &&
         o->gamma == d.gamma && o->pb == d.pb && o->integrator == d.integrator;
}
