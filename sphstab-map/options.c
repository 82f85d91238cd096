/* options.c: sphstab-map's command line: one number parser, names read and near misses named by the library (sphstab/names.h), each option read by its row of the table, the checks between options. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "table.h"

int cli_fail(const char *opt, const char *arg, const char *why)
{
  if (arg)
    fprintf(stderr, PROG ": %s '%s': %s\n", opt, arg, why);
  else
    fprintf(stderr, PROG ": %s: %s\n", opt, why);
  fputs("Try '" PROG " --help'.\n", stderr);
  return 2;
}

/* The one number parser: a finite double taking the whole of s, without
 * leading space, overflow or underflow; 1 if so. */
static int number(const char *s, double *x)
{
  char *end;
  double v;
  if (*s == '\0' || strchr(" \t\n\v\f\r", *s) != NULL)
    return 0;
  v = strtod(s, &end);
  if (*end != '\0' || !(v - v == 0.0) || (v != 0.0 && fabs(v) < 2.2250738585072014e-308))
    return 0;
  *x = v;
  return 1;
}

/* Up to max numbers of s separated by sep; the count, or 0. */
static size_t numbers(const char *s, char sep, double *x, size_t max)
{
  char buf[512], *p = buf, *q;
  size_t n = 0;
  if (strlen(s) >= sizeof buf)
    return 0;
  strcpy(buf, s);
  for (;; p = q + 1) {
    if ((q = strchr(p, sep)) != NULL)
      *q = '\0';
    if (n == max || !number(p, &x[n++]))
      return 0;
    if (q == NULL)
      return n;
  }
}

/* The message for an unknown s (of option opt, or itself an option's
 * name): "unknown WHAT", with the library's near misses of it among the
 * names of src ("; did you mean 'a' or 'b'?"); -1. */
static int unknown(const char *opt, const char *s, const cli_names *src, const char *what)
{
  char msg[512];
  const char *c;
  size_t i, len = (size_t)snprintf(msg, sizeof msg, "unknown %s", what);
  for (i = 0; len < sizeof msg - 64 &&
              (c = src->kind >= 0 ? sphstab_enum_suggest((sphstab_enum_kind)src->kind, s, i)
                                  : sphstab_name_suggest(&src->list, s, i)) != NULL;
       i++)
    len +=
        (size_t)snprintf(msg + len, sizeof msg - len, "%s'%s'", i ? " or " : "; did you mean ", c);
  snprintf(msg + len, sizeof msg - len, "%s", i ? "?" : "");
  cli_fail(opt != NULL ? opt : s, opt != NULL ? s : NULL, msg);
  return -1;
}

/* s among the names of src, read by the library (any case, '_' for '-'):
 * its value, or -1 after unknown()'s message. */
static int lookup(const char *opt, const char *s, const cli_names *src, const char *what)
{
  size_t i;
  int v;
  if (src->kind >= 0 && sphstab_enum_find((sphstab_enum_kind)src->kind, s, &v) == SPHSTAB_OK)
    return v;
  if (src->kind < 0 && sphstab_name_find(&src->list, s, &i) == SPHSTAB_OK)
    return (int)i;
  return unknown(opt, s, src, what);
}

/* --kernel NAME: the table's, or gaussian-C (any case; C judged by the
 * library, sphstab_kernel_gaussian_alloc), a near miss of it named. */
static int kernel_option(options *o, const char *arg)
{
  static const char *const word[] = {"gaussian"};
  static const cli_names gaussian = {-1, {word, 1}}, table = {SPHSTAB_ENUM_KERNEL, {NULL, 0}};
  const char *dash = strrchr(arg, '-');
  char why[160], head[32] = "";
  size_t n = dash != NULL ? (size_t)(dash - arg) : 0, i;
  double c = 0.0;
  int st = SPHSTAB_EDOM, k;
  sphstab_kernel_free(o->gaussian); /* the last --kernel counts */
  o->gaussian = NULL;
  if (n > 0 && n < sizeof head)
    memcpy(head, arg, n);
  if (n > 0 && sphstab_name_find(&gaussian.list, head, &i) == SPHSTAB_OK) {
    if (number(dash + 1, &c))
      o->gaussian = sphstab_kernel_gaussian_alloc(c, &st);
    if ((o->p.kernel = o->gaussian) != NULL)
      return 0;
    snprintf(why, sizeof why,
             "gaussian-C, the Gaussian truncated at C h, needs a finite number C in [%g, %g]",
             SPHSTAB_GAUSSIAN_CUTOFF_MIN, SPHSTAB_GAUSSIAN_CUTOFF_MAX);
    return cli_fail("--kernel", arg, st != SPHSTAB_EDOM ? sphstab_strerror(st) : why);
  }
  if (n > 0 && dash[1] != '\0' && strchr("0123456789.", dash[1]) &&
      sphstab_name_suggest(&gaussian.list, head, 0) != NULL) {
    snprintf(why, sizeof why, "unknown kernel; did you mean 'gaussian%.40s'?", dash);
    return cli_fail("--kernel", arg, why);
  }
  if ((k = lookup("--kernel", arg, &table, "kernel (--list-kernels lists them)")) < 0)
    return 2;
  o->p.kernel = sphstab_kernel_get((size_t)k);
  return 0;
}

/* Whether x is within the option's bounds; else a message saying them. */
static int bounded(const option_def *t, const char *arg, const double *x, size_t n)
{
  char why[160];
  size_t i, len;
  for (i = 0; i < n; i++)
    if ((t->bounds & B_LO && !(x[i] >= t->lo)) || (t->bounds & B_LO_OPEN && !(x[i] > t->lo)) ||
        (t->bounds & B_HI && !(x[i] <= t->hi)) || (t->bounds & B_HI_OPEN && !(x[i] < t->hi)) ||
        (t->kind == K_INT && x[i] != floor(x[i])) || (n == 2 && !(x[0] <= x[1])))
      break;
  if (i == n)
    return 0;
  len = (size_t)snprintf(why, sizeof why, "expected %s",
                         t->kind == K_INT ? "an integer" : "a finite number");
  if (t->bounds & (B_LO | B_LO_OPEN))
    len += (size_t)snprintf(why + len, sizeof why - len, " %s %g", t->bounds & B_LO ? ">=" : ">",
                            t->lo);
  if (t->bounds & (B_HI | B_HI_OPEN))
    len += (size_t)snprintf(why + len, sizeof why - len, "%s %s %g",
                            t->bounds & (B_LO | B_LO_OPEN) ? " and" : "",
                            t->bounds & B_HI ? "<=" : "<", t->hi);
  if (t->kind == K_RANGE)
    snprintf(why + len, sizeof why - len, ", as LO:HI with LO <= HI%s",
             t->bounds & B_ONE ? " or one value" : "");
  return cli_fail(t->name, arg, why);
}

/* Option i with its value arg; 0, or 2 after a message. */
static int set_option(options *o, int i, const char *arg)
{
  const option_def *t = &cli_table[i];
  char *field = (char *)o + t->off, u[256];
  const char *colon = arg != NULL ? strchr(arg, ':') : NULL;
  double x[MAX_REPORT_THETA];
  size_t n;
  int k;
  o->given[i] = 1;
  switch (t->kind) {
  case K_NAME: {
    cli_names src = cli_names_of(i);
    if ((k = lookup(t->name, arg, &src, t->name + 2)) < 0)
      return 2;
    k = i == O_COLOR && k == 2 ? -1 : k; /* auto */
    memcpy(field, &k, sizeof k);
    return 0;
  }
  case K_KERNEL:
    return kernel_option(o, arg);
  case K_NUM:
  case K_INT:
    if (!number(arg, &x[0]))
      return cli_fail(t->name, arg, "expected a finite number");
    if (bounded(t, arg, x, 1))
      return 2;
    if (t->kind == K_NUM)
      memcpy(field, &x[0], sizeof x[0]);
    else if (i == O_DIM)
      o->p.dim = (int)x[0];
    else
      *(long *)(void *)field = (long)x[0];
    return 0;
  case K_RANGE:
    if ((n = numbers(arg, ':', x, 2)) == 1 && (t->bounds & B_ONE))
      x[n++] = x[0];
    else if (n == 2)
      o->given[i] = 2; /* given as a range */
    if (n != 2)
      return cli_fail(t->name, arg,
                      "expected LO:HI, two finite numbers (or one where a value is taken)");
    if (bounded(t, arg, x, 2))
      return 2;
    memcpy(field, x, 2 * sizeof x[0]);
    return 0;
  case K_LIST:
    if ((n = numbers(arg, ',', x, (size_t)t->hi)) == 0)
      return cli_fail(t->name, arg,
                      i == O_AT_THETA ? "expected up to 16 numbers theta/pi, comma-separated"
                                      : "expected X[,Y[,Z]], one component per dimension");
    memcpy(field, x, n * sizeof x[0]);
    *(i == O_AT_THETA ? &o->ntheta : i == O_PRESTRESS_AXIS ? &o->naxis : &o->ndir) = n;
    return 0;
  case K_PLANE:
    if (colon == NULL || (size_t)(colon - arg) >= sizeof u)
      return cli_fail(t->name, arg, "expected UX,UY,UZ:VX,VY,VZ, two directions of 3D");
    memcpy(u, arg, (size_t)(colon - arg));
    u[colon - arg] = '\0';
    if (numbers(u, ',', o->plane, 3) != 3 || numbers(colon + 1, ',', o->plane + 3, 3) != 3)
      return cli_fail(t->name, arg, "expected UX,UY,UZ:VX,VY,VZ, two directions of 3D");
    o->nplane = 6;
    return 0;
  default: /* K_FLAG */
    *(int *)(void *)field = 1;
    return 0;
  }
}

/* The defaults: the paper's scene (sphstab_params_init) on the grid of
 * sphstab_map_spec_init, and each map's own ranges. */
static void defaults(options *o)
{
  static const options d = {.color = -1,
                            .hdx = {0.8, 3.0},
                            .cols = 45,
                            .rows = 21,
                            .strain = {-0.1, 0.1},
                            .theta_range = {0.0, 1.0},
                            .zone_x = {-1.5, 1.5},
                            .zone_y = {-1.5, 1.5}, /* the first zones, */
                            .k_range = {0.0, 1.0},
                            .as_range = {0.0, 0.5},  /* PySPH's 0.3 in it */
                            .pb_range = {0.0, 0.05}, /* the Tait stress changes sign at 0.0096 */
                            .at_strain = -0.01,
                            .prestress_axis = {1.0, 0.0, 0.0},
                            .naxis = 1,
                            .prestress_mag = 0.01,
                            .cfl = 0.1,
                            .progress_after = 1.0,
                            .max_time = 60.0};
  *o = d;
  o->start = cli_now();
  sphstab_params_init(&o->p);
  o->p.kernel = sphstab_kernel_find("cubic");
}

/* --prestress KIND along --prestress-axis with --prestress-magnitude as
 * p's deviatoric_prestress (the library's, K = 1: the magnitude is s/K);
 * 0, or 2 after a message. */
static int prestress(options *o)
{
  char why[120];
  int st, d = o->p.dim;
  if (o->prestress == SPHSTAB_PRESTRESS_NONE) {
    if (o->given[O_PRESTRESS_AXIS] || o->given[O_PRESTRESS_MAGNITUDE])
      return cli_fail(o->given[O_PRESTRESS_AXIS] ? "--prestress-axis" : "--prestress-magnitude",
                      NULL, "applies only with --prestress uniaxial, biaxial or shear");
    return 0;
  }
  if (o->given[O_PRESTRESS_AXIS] && o->naxis != (size_t)d) {
    snprintf(why, sizeof why, "expected %d components (--dim %d), got %zu", d, d, o->naxis);
    return cli_fail("--prestress-axis", NULL, why);
  }
  st = sphstab_prestress_deviator((sphstab_prestress)o->prestress, d, o->prestress_axis,
                                  o->prestress_mag, o->p.deviatoric_prestress);
  if (st == SPHSTAB_ENOTSUP)
    return cli_fail("--prestress shear", NULL, "needs two dimensions (--dim 2 or 3)");
  if (st != SPHSTAB_OK)
    return cli_fail("--prestress-axis", NULL, "must be a nonzero finite direction");
  return 0;
}

/* Options that the chosen map or --report does not use are errors, never
 * silently ignored; so are combinations that mean nothing. */
static int cross_check(options *o)
{
  unsigned ctx = o->action == ACT_REPORT ? A_REPORT : A_MAP(o->map);
  char why[200];
  int i, report = o->action == ACT_REPORT, as_map = !report && o->map == MAP_AS_EPSILON;
  const char *kind = report ? "--report" : kind_names[o->map], *field = NULL, *reason = NULL;
  /* A lattice of another dimension: the library's reason, which says what
   * the lattice is and which lattices fit. */
  if (sphstab_params_check_field(&o->p, &field, &reason) == SPHSTAB_EINVAL && field != NULL &&
      strcmp(field, "lattice") == 0) {
    snprintf(why, sizeof why, "--lattice %s with --dim %d%s", sphstab_enum_name(SPHSTAB_ENUM_LATTICE, o->p.lattice),
             o->p.dim, o->given[O_DIM] ? "" : " (the default)");
    return cli_fail(why, NULL, reason);
  }
  for (i = 0; i < O_COUNT; i++) {
    unsigned a = cli_table[i].applies;
    int k = 0;
    if (!o->given[i] || (a & ctx) || cli_table[i].kind == K_ACTION)
      continue;
    while ((a & (a - 1U)) == 0U && a > (1U << k)) /* applies to one map only: which */
      k++;
    snprintf(why, sizeof why, "%s %s%s", (a & (a - 1U)) ? "does not apply to" : "applies only to",
             (a & (a - 1U))  ? (report ? "" : "--map ")
             : a == A_REPORT ? ""
                             : "--map ",
             (a & (a - 1U))  ? kind
             : a == A_REPORT ? "--report"
                             : kind_names[k]);
    return cli_fail(cli_table[i].name, NULL, why);
  }
  if (o->given[O_AS_EPSILON] == 2 && !as_map)
    return cli_fail("--as-epsilon", NULL, "a range LO:HI applies only to --map as-epsilon");
  if (o->given[O_PB] == 2 && (report || o->map != MAP_BACKGROUND_PRESSURE))
    return cli_fail("--background-pressure", NULL,
                    "a range LO:HI applies only to --map background-pressure");
  if ((o->given[O_PB] || (!report && o->map == MAP_BACKGROUND_PRESSURE)) &&
      o->p.eos != SPHSTAB_EOS_TAIT)
    return cli_fail(o->given[O_PB] ? "--background-pressure" : "--map background-pressure", NULL,
                    "needs --eos tait (P = (K/gamma) ((rho/rho0)^gamma - 1) + P_b)");
  if (o->given[O_GAMMA] && o->p.eos == SPHSTAB_EOS_LINEAR)
    return cli_fail("--gamma", NULL, "applies only to --eos tait or --eos polytrope");
  for (i = O_AS_N; i <= O_AS_FROZEN; i++)
    if (o->given[i] && !o->given[O_AS_EPSILON] && !o->given[O_AS_EPSILON_C] && !as_map)
      return cli_fail(cli_table[i].name, NULL,
                      "applies only with artificial stress (--as-epsilon, "
                      "--as-epsilon-c or --map as-epsilon)");
  o->p.as_epsilon = as_map ? 0.0 : o->as_range[0];
  o->p.background_pressure = o->given[O_PB] == 1 ? o->pb_range[0] : 0.0;
  if (o->with_remedy &&
      !(o->p.as_epsilon > 0.0 || o->p.as_epsilon_c > 0.0 || o->p.xsph_epsilon > 0.0))
    return cli_fail("--with-remedy", NULL,
                    "needs a remedy to compare: --as-epsilon, --as-epsilon-c or --xsph > 0");
  if (o->with_remedy && o->format == FMT_MATRIX)
    return cli_fail("--with-remedy", NULL, "has a terminal and a CSV view, not --format matrix");
  if (o->with_remedy && o->format == FMT_TERM && o->show != SPHSTAB_MAP_SHOW_VERDICT)
    return cli_fail("--with-remedy", NULL,
                    "compares verdicts: with --show growth, dtmax or criterion use --format csv");
  if (o->given[O_STRESS] && o->given[O_AT_STRAIN])
    return cli_fail("--stress", NULL, "give the state as --at-strain or as --stress, not both");
  if (o->given[O_STRESS] != o->given[O_SOUND_SPEED])
    return cli_fail(o->given[O_STRESS] ? "--stress" : "--sound-speed", NULL,
                    "--stress and --sound-speed go together");
  if (o->given[O_DT] && o->given[O_CFL])
    return cli_fail("--dt", NULL, "give the time step as --cfl or as --dt, not both");
  if (report && o->p.dim > 1 && o->ntheta % (size_t)o->p.dim != 0) {
    snprintf(why, sizeof why, "in %dD a mode is %d numbers theta_a/pi (got %zu)", o->p.dim,
             o->p.dim, o->ntheta);
    return cli_fail("--at-theta", NULL, why);
  }
  if ((report || o->map == MAP_ZONE) && o->hdx[0] != o->hdx[1] && o->given[O_HDX])
    return cli_fail("--hdx", NULL,
                    "needs one value H with --report and --map zone (its columns are theta)");
  if (prestress(o) != 0)
    return 2;
  if (!o->given[O_HDX] && (report || o->map == MAP_ZONE))
    o->hdx[0] = o->hdx[1] = report ? 1.0 : 1.3;
  if (report)
    return 0;
  if (o->show == SPHSTAB_MAP_SHOW_CRITERION &&
      (o->map == MAP_THETA || o->map == MAP_ZONE || o->map == MAP_DIRECTION)) {
    snprintf(why, sizeof why,
             "means nothing on --map %s: the criterion is a property of the scene, the "
             "same in every cell of one mode; use --map strain or --map kernel",
             kind);
    return cli_fail("--show criterion", NULL, why);
  }
  if (o->p.dim > 1 && (o->map == MAP_THETA || o->theta_pi))
    return cli_fail(o->theta_pi ? "--theta pi" : "--map theta", NULL,
                    "is the chain's theta = k dx; in 2D/3D use --map direction (modes along a "
                    "direction) or --map zone (a plane of the Brillouin zone)");
  if (o->given[O_PLANE] && o->p.dim != 3)
    return cli_fail("--plane", NULL,
                    "applies only to --dim 3 (in 2D the zone is the plane of theta_x and theta_y)");
  if (o->given[O_DIRECTION] && o->ndir != (size_t)o->p.dim) {
    snprintf(why, sizeof why, "expected %d components (--dim %d), got %zu", o->p.dim, o->p.dim,
             o->ndir);
    return cli_fail("--direction", NULL, why);
  }
  o->cols = o->map == MAP_ZONE && !o->given[O_COLS] ? 61 : o->cols; /* steps of 0.05 and 0.1 */
  o->rows = o->map == MAP_ZONE && !o->given[O_ROWS] ? 31 : o->rows;
  return 0;
}

static int parse(int argc, char **argv, options *o)
{
  const char *names[O_COUNT];
  cli_names all = {-1, {names, O_COUNT}};
  int i, k;
  defaults(o);
  for (i = 1; i < argc; i++) /* the action first, so that options read in its terms */
    if (strcmp(argv[i], "--report") == 0)
      o->action = ACT_REPORT;
  for (k = 0; k < O_COUNT; k++)
    names[k] = cli_table[k].name;
  for (i = 1; i < argc; i++) {
    char name[64];
    const char *eq = strchr(argv[i], '='), *arg;
    size_t len = eq != NULL ? (size_t)(eq - argv[i]) : strlen(argv[i]);
    if (strncmp(argv[i], "--", 2) != 0 && strcmp(argv[i], "-h") != 0)
      return cli_fail(argv[i], NULL, "not an option (options start with --)");
    snprintf(name, sizeof name, "%.*s", (int)(len < 63 ? len : 63), argv[i]);
    for (k = 0; k < O_COUNT && strcmp(name, names[k]) != 0; k++)
      ;
    k = strcmp(name, "--colour") == 0 ? O_COLOR : strcmp(name, "-h") == 0 ? O_HELP : k;
    if (k == O_COUNT) /* the name first: an unknown option given last has no value to need */
      return unknown(NULL, name, &all, "option (see --help)") + 3;
    if (cli_table[k].arg == NULL && eq != NULL)
      return cli_fail(name, NULL, "takes no value (it is a switch)");
    if (cli_table[k].kind == K_ACTION && k != O_REPORT) {
      o->action = (int)cli_table[k].off;
      return 0;
    }
    arg = eq != NULL ? eq + 1 : cli_table[k].arg != NULL && i + 1 < argc ? argv[++i] : NULL;
    if (cli_table[k].arg != NULL && arg == NULL)
      return cli_fail(name, NULL, "needs a value (see --help)");
    if (set_option(o, k, arg) != 0)
      return 2;
  }
  return cross_check(o);
}

int cli_parse(int argc, char **argv, options *o)
{
  int st = parse(argc, argv, o);
  if (st != 0)
    cli_free(o);
  return st;
}

void cli_free(options *o)
{
  sphstab_kernel_free(o->gaussian);
  o->gaussian = NULL;
}

double cli_h(const options *o, const sphstab_kernel *k, double x)
{
  return o->h_convention == HCONV_SUPPORT      ? sphstab_h_from_support_radius(k, x)
         : o->h_convention == HCONV_DEHNEN_ALY ? sphstab_h_from_dehnen_aly(k, o->p.dim, x)
                                               : x;
}
