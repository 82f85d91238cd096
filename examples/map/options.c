/* options.c: stability_map's command line: numbers, ranges, names, the checks between options. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "map.h"

/* A finite number taking the whole of s. */
static int parse_double(const char *s, double *x)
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

static int parse_long(const char *s, long lo, long hi, long *x)
{
  char *end;
  long v;
  errno = 0;
  v = strtol(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE || v < lo || v > hi)
    return 0;
  *x = v;
  return 1;
}

/* "LO:HI" with LO <= HI, or (single) one value X meaning X:X. */
static int parse_range(const char *s, double *lo, double *hi, int single)
{
  char buf[128], *colon;
  if (strlen(s) >= sizeof buf)
    return 0;
  strcpy(buf, s);
  colon = strchr(buf, ':');
  if (colon == NULL)
    return single && parse_double(buf, lo) && parse_double(buf, hi);
  *colon = '\0';
  return parse_double(buf, lo) && parse_double(colon + 1, hi) && *lo <= *hi;
}

/* "A,B,..." into at most max numbers. */
static int parse_list(const char *s, double *x, size_t max, size_t *n)
{
  char buf[512], *tok, *save = NULL;
  size_t k = 0;
  if (strlen(s) >= sizeof buf)
    return 0;
  strcpy(buf, s);
  for (tok = strtok_r(buf, ",", &save); tok != NULL; tok = strtok_r(NULL, ",", &save)) {
    if (k == max || !parse_double(tok, &x[k]))
      return 0;
    k++;
  }
  *n = k;
  return k > 0;
}

static void default_options(options *o)
{
  memset(o, 0, sizeof *o);
  o->action = ACT_MAP;
  o->map = MAP_STRAIN;
  o->show = SHOW_VERDICT;
  o->format = FMT_TERM;
  o->color = -1;
  o->kernel = 0; /* cubic, first in the table */
  o->form = SPHSTAB_FORM_PAPER;
  o->density = SPHSTAB_DENSITY_NEIGHBOUR;
  o->dim = 1;
  o->lattice = SPHSTAB_LATTICE_DEFAULT;
  o->cfl = 0.1; /* the paper scene's dt = 0.1 at h = dx and c = 1 */
  o->x0 = 0.8;
  o->x1 = 3.0;
  o->nx = 45; /* steps of 0.05: 1.5 and 2.5 are grid points */
  o->y0 = -0.1;
  o->y1 = 0.1;
  o->ny = 21;
  o->at_strain = -0.01; /* the strain of sphstab_params_init */
  o->progress_after = 1.0;
  o->max_time = 60.0;
  map_scheme_defaults(o);
}

#define BAD(why) return map_fail_option(opt, arg, why)

/* One option with its value; 0, or 2 after a message. */
static int option(options *o, const char *opt, const char *arg)
{
  int x = 0;
  long l;
  if (strcmp(opt, "--map") == 0) {
    if (map_name_option(opt, arg, map_kind_names,
                        "map (strain, theta, kernel, zone, direction, as-epsilon or "
                        "background-pressure)",
                        &o->map))
      return 2;
    o->given |= GIVEN_MAP;
  } else if (strcmp(opt, "--theta") == 0) {
    if (map_same_name(arg, "max") || map_same_name(arg, "pi"))
      o->theta_pi = map_same_name(arg, "pi");
    else
      BAD("expected max or pi");
    o->given |= GIVEN_THETA;
  } else if (strcmp(opt, "--show") == 0) {
    if (map_name_option(opt, arg, map_show_names, "quantity (verdict, growth, dtmax or criterion)",
                        &o->show))
      return 2;
    o->given |= GIVEN_SHOW;
  } else if (strcmp(opt, "--format") == 0) {
    if (map_name_option(opt, arg, map_format_names, "format (term, csv or matrix)", &o->format))
      return 2;
    o->given |= GIVEN_FORMAT;
  } else if (strcmp(opt, "--color") == 0 || strcmp(opt, "--colour") == 0) {
    if (map_name_option(opt, arg, map_color_names, "colour mode (auto, always or never)", &x))
      return 2;
    o->color = x == 2 ? -1 : x;
    o->given |= GIVEN_GRID_OUT;
  } else if (strcmp(opt, "--kernel") == 0) {
    sphstab_kernel_free(o->gaussian); /* the last --kernel counts */
    if (map_kernel_option(opt, arg, &o->kernel, &o->gaussian))
      return 2;
    o->given |= GIVEN_KERNEL;
  } else if (strcmp(opt, "--form") == 0) {
    if (map_name_option(opt, arg, map_form_names, "form", &x))
      return 2;
    o->form = (sphstab_form)x;
  } else if (strcmp(opt, "--density") == 0) {
    if (map_name_option(opt, arg, map_density_names, "density estimator", &x))
      return 2;
    o->density = (sphstab_density)x;
  } else if (strcmp(opt, "--lattice") == 0) {
    if (map_name_option(opt, arg, map_lattice_names, "lattice", &x))
      return 2;
    o->lattice = (sphstab_lattice)x;
  } else if (strcmp(opt, "--dim") == 0) {
    if (!parse_long(arg, 1, 3, &l))
      BAD("expected 1, 2 or 3");
    o->dim = (int)l;
  } else if (strcmp(opt, "--alpha") == 0) {
    if (!parse_double(arg, &o->alpha) || o->alpha < 0.0)
      BAD("expected a finite number >= 0");
  } else if (strcmp(opt, "--epsilon") == 0) {
    if (!parse_double(arg, &o->epsilon) || o->epsilon < 0.0)
      BAD("expected a finite number >= 0");
  } else if (strcmp(opt, "--cfl") == 0) {
    if (!parse_double(arg, &o->cfl) || o->cfl <= 0.0)
      BAD("expected a finite number > 0");
    o->given |= GIVEN_CFL;
  } else if (strcmp(opt, "--dt") == 0) {
    if (!parse_double(arg, &o->dt) || o->dt <= 0.0)
      BAD("expected a finite number > 0");
    o->given |= GIVEN_DT;
  } else if (strcmp(opt, "--hdx") == 0) {
    if (!parse_range(arg, &o->x0, &o->x1, 1) || o->x0 <= 0.0)
      BAD(o->action == ACT_REPORT ? "expected H or H:H with H > 0"
                                  : "expected LO:HI with 0 < LO <= HI, or one value H");
    o->given |= GIVEN_HDX;
  } else if (strcmp(opt, "--cols") == 0) {
    if (!parse_long(arg, 1, MAX_AXIS, &o->nx))
      BAD("expected an integer from 1 to 65536");
    o->given |= GIVEN_COLS;
  } else if (strcmp(opt, "--strain") == 0) {
    if (!parse_range(arg, &o->y0, &o->y1, 0) || !(o->y1 < 1.0))
      BAD("expected LO:HI with LO <= HI < 1 (rho0 = rho (1 - strain) > 0)");
    o->given |= GIVEN_STRAIN;
  } else if (strcmp(opt, "--theta-range") == 0) {
    if (!parse_range(arg, &o->y0, &o->y1, 0) || o->y0 < 0.0 || o->y1 > 1.0)
      BAD("expected LO:HI in units of pi, 0 <= LO <= HI <= 1");
    o->given |= GIVEN_THETA_RANGE;
  } else if (strcmp(opt, "--rows") == 0) {
    if (!parse_long(arg, 1, MAX_AXIS, &o->ny))
      BAD("expected an integer from 1 to 65536");
    o->given |= GIVEN_ROWS;
  } else if (strcmp(opt, "--at-strain") == 0) {
    if (!parse_double(arg, &o->at_strain) || !(o->at_strain < 1.0))
      BAD("expected a number < 1 (rho0 = rho (1 - strain) > 0)");
    o->given |= GIVEN_AT_STRAIN;
  } else if (strcmp(opt, "--stress") == 0) {
    if (!parse_double(arg, &o->stress))
      BAD("expected a finite number (positive in tension)");
    o->given |= GIVEN_STRESS;
  } else if (strcmp(opt, "--sound-speed") == 0) {
    if (!parse_double(arg, &o->sound_speed) || o->sound_speed <= 0.0)
      BAD("expected a finite number > 0");
    o->given |= GIVEN_SOUND_SPEED;
  } else if (strcmp(opt, "--at-theta") == 0) {
    if (!parse_list(arg, o->theta, MAX_REPORT_THETA, &o->ntheta))
      BAD("expected up to 16 finite numbers theta/pi, comma-separated");
    o->given |= GIVEN_AT_THETA;
  } else if (strcmp(opt, "--progress-after") == 0) {
    if (!parse_double(arg, &o->progress_after) || o->progress_after < 0.0)
      BAD("expected a number of seconds >= 0");
    o->given |= GIVEN_GRID_OUT;
  } else if (strcmp(opt, "--max-time") == 0) {
    if (!parse_double(arg, &o->max_time) || o->max_time <= 0.0)
      BAD("expected a number of seconds > 0");
    o->given |= GIVEN_GRID_OUT;
  } else if (strcmp(opt, "--threads") == 0) {
    if (!parse_long(arg, 1, MAX_THREADS, &o->threads))
      BAD("expected an integer from 1 to 64");
    o->given |= GIVEN_GRID_OUT;
  } else if (map_scheme_option(o, opt, arg, &x)) {
    return x;
  } else if (map_nd_option(o, opt, arg, &x)) {
    return x;
  } else {
    return map_fail_option(opt, NULL, "unknown option (see --help)");
  }
  return 0;
}

/* The first option of mask that was given, by name. */
static const char *given_name(unsigned given, unsigned mask)
{
  static const struct {
    unsigned bit;
    const char *name;
  } names[] = {{GIVEN_KERNEL, "--kernel"},
               {GIVEN_STRAIN, "--strain"},
               {GIVEN_AT_STRAIN, "--at-strain"},
               {GIVEN_THETA_RANGE, "--theta-range"},
               {GIVEN_ROWS, "--rows"},
               {GIVEN_THETA, "--theta"},
               {GIVEN_SHOW, "--show"},
               {GIVEN_STRESS, "--stress"},
               {GIVEN_SOUND_SPEED, "--sound-speed"},
               {GIVEN_AT_THETA, "--at-theta"},
               {GIVEN_DT, "--dt"},
               {GIVEN_CFL, "--cfl"},
               {GIVEN_COLS, "--cols"},
               {GIVEN_MAP, "--map"},
               {GIVEN_FORMAT, "--format"},
               {GIVEN_GRID_OUT, "--color, --threads, --max-time or --progress-after"}};
  size_t i;
  for (i = 0; i < sizeof names / sizeof names[0]; i++) {
    if (given & mask & names[i].bit)
      return names[i].name;
  }
  return "?";
}

/* Options that the chosen action or map does not use are errors, not
 * silently ignored; so are combinations that mean nothing. */
static int cross_check(options *o)
{
  unsigned g = o->given, bad;
  int done;
  if (map_scheme_cross_check(o) != 0 || map_nd_cross_check(o, &done) != 0)
    return 2;
  if (done)
    return 0;
  if (o->action == ACT_REPORT) {
    bad = g & (GIVEN_STRAIN | GIVEN_THETA_RANGE | GIVEN_ROWS | GIVEN_THETA | GIVEN_SHOW |
               GIVEN_COLS | GIVEN_MAP | GIVEN_FORMAT | GIVEN_GRID_OUT);
    if (bad)
      return map_fail_option(given_name(g, bad), NULL,
                             "does not apply to --report (one scene: --hdx H, --at-strain or "
                             "--stress with --sound-speed, --cfl or --dt, --at-theta)");
    if ((g & GIVEN_STRESS) != 0 && (g & GIVEN_AT_STRAIN) != 0)
      return map_fail_option("--stress", NULL,
                             "give the state as --at-strain or as --stress "
                             "with --sound-speed, not both");
    if (((g & GIVEN_STRESS) != 0) != ((g & GIVEN_SOUND_SPEED) != 0))
      return map_fail_option((g & GIVEN_STRESS) ? "--stress" : "--sound-speed", NULL,
                             "--stress and --sound-speed go together");
    if ((g & GIVEN_DT) != 0 && (g & GIVEN_CFL) != 0)
      return map_fail_option("--dt", NULL, "give the time step as --cfl or as --dt, not both");
    if (!(g & GIVEN_HDX))
      o->x0 = o->x1 = 1.0; /* the paper's scene, h = dx */
    if (o->x0 != o->x1)
      return map_fail_option("--hdx", NULL, "--report needs one value H (or H:H)");
    return 0;
  }
  bad = g & (GIVEN_STRESS | GIVEN_SOUND_SPEED | GIVEN_AT_THETA | GIVEN_DT);
  if (bad)
    return map_fail_option(given_name(g, bad), NULL, "applies only to --report");
  if (o->map == MAP_STRAIN && (g & (GIVEN_AT_STRAIN | GIVEN_THETA_RANGE)))
    return map_fail_option(given_name(g, GIVEN_AT_STRAIN | GIVEN_THETA_RANGE), NULL,
                           "does not apply to --map strain (use --strain LO:HI)");
  if (o->map == MAP_THETA && (g & (GIVEN_STRAIN | GIVEN_THETA)))
    return map_fail_option(given_name(g, GIVEN_STRAIN | GIVEN_THETA), NULL,
                           "does not apply to --map theta (use --at-strain and --theta-range)");
  if (o->map == MAP_KERNEL && (g & (GIVEN_STRAIN | GIVEN_THETA_RANGE | GIVEN_ROWS | GIVEN_KERNEL)))
    return map_fail_option(
        given_name(g, GIVEN_KERNEL | GIVEN_ROWS | GIVEN_STRAIN | GIVEN_THETA_RANGE), NULL,
        "does not apply to --map kernel (rows are the kernel table)");
  if (o->map == MAP_THETA && o->show == SHOW_CRITERION)
    return map_fail_option("--show criterion", NULL,
                           "means nothing on --map theta: the criterion is a property of the "
                           "scene (its 2 dx mode), the same on every theta row; use --map "
                           "strain or --map kernel");
  if (o->map == MAP_THETA && !(g & GIVEN_THETA_RANGE)) {
    o->y0 = 0.0;
    o->y1 = 1.0;
  }
  if (o->map == MAP_KERNEL)
    o->ny = (long)sphstab_kernel_count();
  if (o->nx > 1 && !(o->x0 < o->x1))
    return map_fail_option("--hdx", NULL, "LO must be less than HI when --cols > 1");
  if (o->map != MAP_KERNEL && o->ny > 1 && !(o->y0 < o->y1))
    return map_fail_option(o->map == MAP_STRAIN ? "--strain" : "--theta-range", NULL,
                           "LO must be less than HI when --rows > 1");
  if (o->nx * o->ny > MAX_CELLS) {
    fprintf(stderr, "stability_map: --cols %ld --rows %ld: %ld cells, more than the limit of %ld\n",
            o->nx, o->ny, o->nx * o->ny, MAX_CELLS);
    return 2;
  }
  return 0;
}

static int parse(int argc, char **argv, options *o)
{
  int i, st;
  default_options(o);
  /* The action first, so that the options can be read in its terms. */
  for (i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--report") == 0)
      o->action = ACT_REPORT;
  }
  for (i = 1; i < argc; i++) {
    char optbuf[64];
    const char *opt = argv[i], *arg = NULL, *eq;
    if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
      o->action = ACT_HELP;
      return 0;
    }
    if (strcmp(opt, "--list-kernels") == 0) {
      o->action = ACT_LIST_KERNELS;
      return 0;
    }
    if (strcmp(opt, "--report") == 0)
      continue;
    if (strcmp(opt, "--timing") == 0) {
      o->timing = 1;
      o->given |= GIVEN_GRID_OUT;
      continue;
    }
    if (strncmp(opt, "--", 2) != 0)
      return map_fail_option(opt, NULL, "not an option (options start with --)");
    if (map_scheme_flag(o, opt, &st)) { /* --as-frozen, --with-remedy */
      if (st != 0)
        return st;
      continue;
    }
    eq = strchr(opt, '=');
    if (eq != NULL) {
      size_t len = (size_t)(eq - opt);
      if (len >= sizeof optbuf)
        return map_fail_option(opt, NULL, "unknown option");
      memcpy(optbuf, opt, len);
      optbuf[len] = '\0';
      opt = optbuf;
      arg = eq + 1;
    } else if (i + 1 < argc) {
      arg = argv[++i];
    } else {
      return map_fail_option(opt, NULL, "needs a value (see --help)");
    }
    if (option(o, opt, arg) != 0)
      return 2;
  }
  return cross_check(o);
}

int map_parse_options(int argc, char **argv, options *o)
{
  int st = parse(argc, argv, o);
  if (st != 0)
    map_free_options(o);
  return st;
}

void map_free_options(options *o)
{
  sphstab_kernel_free(o->gaussian);
  o->gaussian = NULL;
  free(o->xs);
  free(o->ys);
  o->xs = o->ys = NULL;
}
