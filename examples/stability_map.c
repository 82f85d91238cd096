/* stability_map.c: maps of the stability analysis over h/dx against strain, theta or kernel. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "sphstab.h"

/*
 * Built on the public header only.  Every map is a grid of cells; the x axis
 * is always h/dx, the y axis the strain eta = 1 - rho0/rho (negative in
 * tension), the wavenumber theta, or the kernel.  Units: dx = 1, m = 1, K = 1,
 * so lengths are in dx, growth rates in c/dx and time steps as CFL numbers
 * c dt / h, which makes the maps independent of those choices.
 *
 * Cost: each h/dx column plans one scene (its shells, O(n^2) with n shells)
 * and then varies only the stress state with sphstab_scene_set_params, which
 * is O(1).  At theta = pi every quantity comes from the plan (the criterion,
 * sphstab_rs and sphstab_growth_rate at pi), so such a map costs O(1) per
 * cell; the maximum over theta is a search over the scene's grid, O(n) per
 * cell.  Every cell is computed before anything is printed, so that a
 * failure never leaves a partial map; large maps are split over threads by
 * column, each thread with its own scenes, and the output is the same
 * whatever the number of threads.
 */

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { MAP_STRAIN, MAP_THETA, MAP_KERNEL };
enum { SHOW_VERDICT, SHOW_GROWTH, SHOW_DTMAX, SHOW_CRITERION };
enum { FMT_TERM, FMT_CSV, FMT_MATRIX };

/* Cell verdict codes, by increasing danger (also the matrix values). */
enum {
  CODE_STABLE = 0,   /* stable for dt <= dt_max */
  CODE_MARGINAL = 1, /* a neutral mode, no growth */
  CODE_OTHER = 2,    /* unstable for every dt, but not through the 2 dx mode */
  CODE_2DX = 3       /* unstable for every dt, the 2 dx mode grows */
};

/* Limits that keep a run bounded in memory (40 bytes a cell) and time. */
#define MAX_AXIS 65536L
#define MAX_CELLS 4194304L
/* Maps with at least this many cells use every core by default. */
#define PARALLEL_CELLS 1000000L
#define MAX_THREADS 64L

/* Options that apply only to some maps, to reject the others. */
enum {
  GIVEN_KERNEL = 1U << 0,
  GIVEN_STRAIN = 1U << 1,
  GIVEN_AT_STRAIN = 1U << 2,
  GIVEN_THETA_RANGE = 1U << 3,
  GIVEN_ROWS = 1U << 4,
  GIVEN_THETA = 1U << 5
};

typedef struct {
  int map, theta_pi, show, format, color; /* color: -1 auto, 0 never, 1 always */
  size_t kernel;                          /* index in the table */
  sphstab_form form;
  sphstab_density density;
  double alpha, epsilon, cfl;
  double x0, x1; /* h/dx range */
  long nx;
  double y0, y1; /* strain range, or theta/pi range */
  long ny;
  double at_strain;      /* the strain of theta and kernel maps */
  long threads;          /* 0: automatic */
  int timing;            /* report the compute time on stderr */
  double progress_after; /* seconds before progress is shown (on a terminal) */
  unsigned given;
} options;

typedef struct {
  signed char code; /* CODE_* */
  signed char sign; /* sign of the criterion, 0 when zero to round-off */
  double crit;      /* c_T T sum over odd j of W''(j dx) */
  double growth;    /* ln|lambda_max| / dt in units of c/dx, as the library returns it */
  double dtmax;     /* c dt_max / h (HUGE_VAL: no limit) */
  double theta;     /* where evaluated: pi, the row's theta, or the fastest mode */
} cell;

static const char *const form_names[] = {"paper", "asymmetric", "symmetric", "difference"};
static const char *const density_names[] = {"neighbour", "summation", "continuity"};
static const char *const map_names[] = {"strain", "theta", "kernel"};
static const char *const show_names[] = {"verdict", "growth", "dtmax", "criterion"};
static const char *const format_names[] = {"term", "csv", "matrix"};

/* ------------------------------------------------------------------------ */
/* Options                                                                   */

static void usage(FILE *f)
{
  size_t i, col;
  fputs("Usage: stability_map [OPTION]...\n"
        "Map the von Neumann stability analysis of 1D SPH (Swegle, Hicks & Attaway 1995)\n"
        "over h/dx (across) against strain, theta or kernel (down); dx = m = K = 1.\n"
        "\n"
        "What to map:\n"
        "  --map strain|theta|kernel  y axis: strain eta = 1 - rho0/rho (< 0 tension),\n"
        "                             wavenumber theta = k dx, or the kernels (strain)\n"
        "  --theta max|pi             strain and kernel maps: the maximum over theta in\n"
        "                             (0, pi] (the library's verdict) or the 2 dx mode\n"
        "                             only (Swegle's criterion) (max)\n"
        "  --show verdict|growth|dtmax|criterion\n"
        "                             verdict; growth rate ln|lambda|/dt in c/dx at the\n"
        "                             chosen dt; dt_max as c dt_max / h; the sign of\n"
        "                             T sum W''(odd) (verdict)\n"
        "Scene:\n"
        "  --kernel NAME              kernel (cubic); not with --map kernel\n"
        "  --form paper|asymmetric|symmetric|difference   momentum equation (paper)\n"
        "  --density neighbour|summation|continuity       density estimator (neighbour)\n"
        "  --alpha A                  viscosity Q = A rho c h v x / (x^2 + E h^2) (0)\n"
        "  --epsilon E                (0)\n"
        "  --cfl C                    time step dt = C h / c of each cell's state (0.1)\n"
        "Grid:\n"
        "  --hdx LO:HI                h/dx range (0.8:3)\n"
        "  --cols N                   h/dx values (45)\n"
        "  --strain LO:HI             strain range of --map strain (-0.1:0.1)\n"
        "  --theta-range LO:HI        theta/pi range of --map theta (0:1)\n"
        "  --rows N                   strain or theta values (21)\n"
        "  --at-strain E              strain of --map theta and --map kernel (-0.01)\n"
        "Output:\n"
        "  --format term|csv|matrix   terminal map, one CSV row per cell, or a gnuplot\n"
        "                             'nonuniform matrix' (term)\n"
        "  --color auto|always|never  ANSI colour in the terminal map (auto: when stdout\n"
        "                             is a terminal and NO_COLOR is unset)\n"
        "  --threads N                threads (default: all cores for maps of 1e6 cells\n"
        "                             or more, else 1); the output does not depend on it\n"
        "  --progress-after S         show progress on stderr (if a terminal) once the\n"
        "                             computation has taken S seconds (1)\n"
        "  --timing                   print the compute time and threads on stderr\n"
        "  --help                     this text\n"
        "\n"
        "Kernels:",
        f);
  for (i = 0, col = 8; i < sphstab_kernel_count(); i++) {
    const char *name = sphstab_kernel_name(sphstab_kernel_get(i));
    size_t len = strlen(name);
    if (col + 1 + len > 79) { /* wrap the list within 80 columns */
      fputs("\n        ", f);
      col = 8;
    }
    fprintf(f, " %s", name);
    col += 1 + len;
  }
  fputs("\nWith no options: the paper's scene (cubic, paper form, neighbour density),\n"
        "h/dx 0.8..3 against strain -0.1..0.1, the library's verdict.\n",
        f);
}

static int fail_option(const char *opt, const char *arg, const char *why)
{
  if (arg)
    fprintf(stderr, "stability_map: %s '%s': %s\n", opt, arg, why);
  else
    fprintf(stderr, "stability_map: %s: %s\n", opt, why);
  fputs("Try 'stability_map --help'.\n", stderr);
  return 2;
}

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

/* "LO:HI" with LO <= HI. */
static int parse_range(const char *s, double *lo, double *hi)
{
  char buf[128], *colon;
  if (strlen(s) >= sizeof buf)
    return 0;
  strcpy(buf, s);
  colon = strchr(buf, ':');
  if (colon == NULL)
    return 0;
  *colon = '\0';
  return parse_double(buf, lo) && parse_double(colon + 1, hi) && *lo <= *hi;
}

static int parse_name(const char *s, const char *const *names, size_t n, int *x)
{
  size_t i;
  for (i = 0; i < n; i++) {
    if (strcmp(s, names[i]) == 0) {
      *x = (int)i;
      return 1;
    }
  }
  return 0;
}

static void default_options(options *o)
{
  o->map = MAP_STRAIN;
  o->theta_pi = 0;
  o->show = SHOW_VERDICT;
  o->format = FMT_TERM;
  o->color = -1;
  o->kernel = 0; /* cubic, first in the table */
  o->form = SPHSTAB_FORM_PAPER;
  o->density = SPHSTAB_DENSITY_NEIGHBOUR;
  o->alpha = 0.0;
  o->epsilon = 0.0;
  o->cfl = 0.1; /* the paper scene's dt = 0.1 at h = dx and c = 1 */
  o->x0 = 0.8;
  o->x1 = 3.0;
  o->nx = 45; /* steps of 0.05: 1.5 and 2.5 are grid points */
  o->y0 = -0.1;
  o->y1 = 0.1;
  o->ny = 21;
  o->at_strain = -0.01; /* the strain of sphstab_params_init */
  o->threads = 0;
  o->timing = 0;
  o->progress_after = 1.0;
  o->given = 0;
}

/* Parse argv into o; 0 on success, 1 after --help, 2 (with a message) on error. */
static int parse_options(int argc, char **argv, options *o)
{
  int i;
  default_options(o);
  for (i = 1; i < argc; i++) {
    char optbuf[64];
    const char *opt = argv[i], *arg = NULL, *eq;
    int x;
    if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
      usage(stdout);
      return 1;
    }
    if (strcmp(opt, "--timing") == 0) {
      o->timing = 1;
      continue;
    }
    if (strncmp(opt, "--", 2) != 0)
      return fail_option(opt, NULL, "not an option (options start with --)");
    eq = strchr(opt, '=');
    if (eq != NULL) {
      size_t len = (size_t)(eq - opt);
      if (len >= sizeof optbuf)
        return fail_option(opt, NULL, "unknown option");
      memcpy(optbuf, opt, len);
      optbuf[len] = '\0';
      opt = optbuf;
      arg = eq + 1;
    } else if (i + 1 < argc) {
      arg = argv[++i];
    } else {
      return fail_option(opt, NULL, "needs a value (see --help)");
    }
    if (strcmp(opt, "--map") == 0) {
      if (!parse_name(arg, map_names, 3, &o->map))
        return fail_option(opt, arg, "expected strain, theta or kernel");
    } else if (strcmp(opt, "--theta") == 0) {
      if (strcmp(arg, "max") == 0)
        o->theta_pi = 0;
      else if (strcmp(arg, "pi") == 0)
        o->theta_pi = 1;
      else
        return fail_option(opt, arg, "expected max or pi");
      o->given |= GIVEN_THETA;
    } else if (strcmp(opt, "--show") == 0) {
      if (!parse_name(arg, show_names, 4, &o->show))
        return fail_option(opt, arg, "expected verdict, growth, dtmax or criterion");
    } else if (strcmp(opt, "--format") == 0) {
      if (!parse_name(arg, format_names, 3, &o->format))
        return fail_option(opt, arg, "expected term, csv or matrix");
    } else if (strcmp(opt, "--color") == 0 || strcmp(opt, "--colour") == 0) {
      static const char *const modes[] = {"never", "always", "auto"};
      if (!parse_name(arg, modes, 3, &x))
        return fail_option(opt, arg, "expected auto, always or never");
      o->color = x == 2 ? -1 : x;
    } else if (strcmp(opt, "--kernel") == 0) {
      size_t k;
      for (k = 0; k < sphstab_kernel_count(); k++) {
        if (strcmp(arg, sphstab_kernel_name(sphstab_kernel_get(k))) == 0)
          break;
      }
      if (k == sphstab_kernel_count())
        return fail_option(opt, arg, "unknown kernel (see --help for the list)");
      o->kernel = k;
      o->given |= GIVEN_KERNEL;
    } else if (strcmp(opt, "--form") == 0) {
      if (!parse_name(arg, form_names, 4, &x))
        return fail_option(opt, arg, "expected paper, asymmetric, symmetric or difference");
      o->form = (sphstab_form)x;
    } else if (strcmp(opt, "--density") == 0) {
      if (!parse_name(arg, density_names, 3, &x))
        return fail_option(opt, arg, "expected neighbour, summation or continuity");
      o->density = (sphstab_density)x;
    } else if (strcmp(opt, "--alpha") == 0) {
      if (!parse_double(arg, &o->alpha) || o->alpha < 0.0)
        return fail_option(opt, arg, "expected a finite number >= 0");
    } else if (strcmp(opt, "--epsilon") == 0) {
      if (!parse_double(arg, &o->epsilon) || o->epsilon < 0.0)
        return fail_option(opt, arg, "expected a finite number >= 0");
    } else if (strcmp(opt, "--cfl") == 0) {
      if (!parse_double(arg, &o->cfl) || o->cfl <= 0.0)
        return fail_option(opt, arg, "expected a finite number > 0");
    } else if (strcmp(opt, "--hdx") == 0) {
      if (!parse_range(arg, &o->x0, &o->x1) || o->x0 <= 0.0)
        return fail_option(opt, arg, "expected LO:HI with 0 < LO <= HI");
    } else if (strcmp(opt, "--cols") == 0) {
      if (!parse_long(arg, 1, MAX_AXIS, &o->nx))
        return fail_option(opt, arg, "expected an integer from 1 to 65536");
    } else if (strcmp(opt, "--strain") == 0) {
      if (!parse_range(arg, &o->y0, &o->y1) || !(o->y1 < 1.0))
        return fail_option(opt, arg,
                           "expected LO:HI with LO <= HI < 1 (rho0 = rho (1 - strain) > 0)");
      o->given |= GIVEN_STRAIN;
    } else if (strcmp(opt, "--theta-range") == 0) {
      if (!parse_range(arg, &o->y0, &o->y1) || o->y0 < 0.0 || o->y1 > 1.0)
        return fail_option(opt, arg, "expected LO:HI in units of pi, 0 <= LO <= HI <= 1");
      o->given |= GIVEN_THETA_RANGE;
    } else if (strcmp(opt, "--rows") == 0) {
      if (!parse_long(arg, 1, MAX_AXIS, &o->ny))
        return fail_option(opt, arg, "expected an integer from 1 to 65536");
      o->given |= GIVEN_ROWS;
    } else if (strcmp(opt, "--at-strain") == 0) {
      if (!parse_double(arg, &o->at_strain) || !(o->at_strain < 1.0))
        return fail_option(opt, arg, "expected a number < 1 (rho0 = rho (1 - strain) > 0)");
      o->given |= GIVEN_AT_STRAIN;
    } else if (strcmp(opt, "--progress-after") == 0) {
      if (!parse_double(arg, &o->progress_after) || o->progress_after < 0.0)
        return fail_option(opt, arg, "expected a number of seconds >= 0");
    } else if (strcmp(opt, "--threads") == 0) {
      if (!parse_long(arg, 1, MAX_THREADS, &o->threads))
        return fail_option(opt, arg, "expected an integer from 1 to 64");
    } else {
      return fail_option(opt, NULL, "unknown option (see --help)");
    }
  }
  /* Options that the chosen map does not use are errors, not silently ignored. */
  if (o->map == MAP_STRAIN && (o->given & (GIVEN_AT_STRAIN | GIVEN_THETA_RANGE)))
    return fail_option(o->given & GIVEN_AT_STRAIN ? "--at-strain" : "--theta-range", NULL,
                       "does not apply to --map strain (use --strain LO:HI)");
  if (o->map == MAP_THETA && (o->given & (GIVEN_STRAIN | GIVEN_THETA)))
    return fail_option(o->given & GIVEN_STRAIN ? "--strain" : "--theta", NULL,
                       "does not apply to --map theta (use --at-strain and --theta-range)");
  if (o->map == MAP_KERNEL &&
      (o->given & (GIVEN_STRAIN | GIVEN_THETA_RANGE | GIVEN_ROWS | GIVEN_KERNEL)))
    return fail_option(o->given & GIVEN_KERNEL   ? "--kernel"
                       : o->given & GIVEN_ROWS   ? "--rows"
                       : o->given & GIVEN_STRAIN ? "--strain"
                                                 : "--theta-range",
                       NULL, "does not apply to --map kernel (rows are the kernel table)");
  if (o->map == MAP_THETA && !(o->given & GIVEN_THETA_RANGE)) {
    o->y0 = 0.0;
    o->y1 = 1.0;
  }
  if (o->map == MAP_KERNEL)
    o->ny = (long)sphstab_kernel_count();
  if (o->nx > 1 && !(o->x0 < o->x1))
    return fail_option("--hdx", NULL, "LO must be less than HI when --cols > 1");
  if (o->map != MAP_KERNEL && o->ny > 1 && !(o->y0 < o->y1))
    return fail_option(o->map == MAP_STRAIN ? "--strain" : "--theta-range", NULL,
                       "LO must be less than HI when --rows > 1");
  if (o->nx * o->ny > MAX_CELLS) {
    fprintf(stderr, "stability_map: --cols %ld --rows %ld: %ld cells, more than the limit of %ld\n",
            o->nx, o->ny, o->nx * o->ny, MAX_CELLS);
    return 2;
  }
  return 0;
}

/* ------------------------------------------------------------------------ */
/* The grid                                                                  */

/* Point i of n from lo to hi, with the end points exact and a symmetric
 * range giving an exact 0 in the middle. */
static double grid_point(double lo, double hi, long i, long n)
{
  double t;
  if (n == 1)
    return lo;
  t = (double)i / (double)(n - 1);
  return lo * (1.0 - t) + hi * t;
}

static double hdx_of(const options *o, long ix) { return grid_point(o->x0, o->x1, ix, o->nx); }

/* The strain or theta of row iy (theta in radians; theta/pi = 1 gives M_PI exactly). */
static double y_of(const options *o, long iy)
{
  double y = grid_point(o->y0, o->y1, iy, o->ny);
  return o->map == MAP_THETA ? M_PI * y : y;
}

static const sphstab_kernel *kernel_of(const options *o, long iy)
{
  return sphstab_kernel_get(o->map == MAP_KERNEL ? (size_t)iy : o->kernel);
}

static double strain_of(const options *o, long iy)
{
  return o->map == MAP_STRAIN ? y_of(o, iy) : o->at_strain;
}

/* ------------------------------------------------------------------------ */
/* Cells                                                                     */

/* Tolerance for "zero to round-off" of a sum of n terms each a few roundings
 * from exact data: |sum| <= 8 (n + 4) eps times the sum's round-off scale
 * (the factor the library uses for its verdict). */
static double zero_tol(size_t n) { return 8.0 * ((double)n + 4.0) * DBL_EPSILON; }

/* Sum over the odd shells j dx < kappa h of W''(j dx) (dx = 1), and its
 * round-off scale: sum |W''_j| plus, per shell, the largest |W''| on the
 * support.  The second part matters where a shell sits on an inflection
 * point (the cubic at h/dx = 1.5: W''(dx) = 0): there W'' is computed as a
 * difference of terms of order max |W''| (4.5 q - 3 for the cubic), so its
 * error is a few eps max |W''|, not a few eps |W''(dx)|.  max |W''| is taken
 * over 256 samples of the support: a scale, not a value. */
static int odd_w2(const sphstab_kernel *k, double h, double *sum, double *scale)
{
  double kappa = sphstab_kernel_support(k), s = 0.0, a = 0.0, big = 0.0, d2;
  long j, nodd = 0;
  int st;
  for (j = 0; j < 256; j++) {
    if ((st = sphstab_kernel_eval(k, 1, kappa * h * (double)j / 256.0, h, NULL, NULL, &d2)) !=
        SPHSTAB_OK)
      return st;
    big = fabs(d2) > big ? fabs(d2) : big;
  }
  for (j = 1; (double)j < kappa * h; j += 2) {
    if ((st = sphstab_kernel_eval(k, 1, (double)j, h, NULL, NULL, &d2)) != SPHSTAB_OK)
      return st;
    s += d2;
    a += fabs(d2);
    nodd++;
  }
  *sum = s;
  *scale = a + (double)nodd * big;
  return SPHSTAB_OK;
}

/* The largest dt with |lambda| <= 1 for a mode with damping r and
 * restoring coefficient s (Jury conditions, THEORY.md section 4):
 * 4 / (r + sqrt(r^2 - 4 s)) for s <= 0, 0 for s > 0, +inf for r = s = 0. */
static double dt_limit(double r, double s)
{
  double d;
  if (s > 0.0)
    return 0.0;
  d = r + sqrt(r * r - 4.0 * s);
  return d > 0.0 ? 4.0 / d : HUGE_VAL;
}

/* What a cell needs computed beyond the verdict and criterion. */
typedef struct {
  int dt;     /* dt_max */
  int growth; /* growth rate */
} needs;

static needs needs_of(const options *o)
{
  needs n;
  n.dt = o->format == FMT_CSV || o->show == SHOW_DTMAX || o->show == SHOW_GROWTH;
  n.growth = o->format == FMT_CSV || o->show == SHOW_GROWTH;
  return n;
}

/* The parameters of a cell of kernel k at h/dx and strain (dx = m = K = 1);
 * rho is the estimator's uniform density (sphstab_scene_density) and dt is
 * left for the caller. */
static sphstab_params cell_params(const options *o, const sphstab_kernel *k, double hdx,
                                  double strain, double rho)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = k;
  p.dim = 1;
  p.dx = 1.0;
  p.h = hdx;
  p.mass = 1.0;
  p.rho0 = rho * (1.0 - strain);
  p.bulk_modulus = 1.0;
  p.alpha = o->alpha;
  p.epsilon = o->epsilon;
  p.form = o->form;
  p.density = o->density;
  return p;
}

/* A scene for kernel k at h/dx (its rho0 and dt set later); *rho is the
 * uniform density of the estimator. */
static sphstab_scene *column_scene(const options *o, const sphstab_kernel *k, double hdx,
                                   double *rho, int *status)
{
  sphstab_params p = cell_params(o, k, hdx, 0.0, 1.0);
  sphstab_scene *s = sphstab_scene_alloc(&p, status);
  if (s != NULL)
    *rho = sphstab_scene_density(s);
  return s;
}

/* Set the stress state of strain (and dt from the CFL number when asked)
 * on s; *c is the state's sound speed. */
static int set_state(const options *o, sphstab_scene *s, const sphstab_kernel *k, double hdx,
                     double strain, double rho, int with_dt, double *c)
{
  sphstab_params p = cell_params(o, k, hdx, strain, rho);
  int st;
  /* dt does not enter the verdict or dt_max: only the growth rate needs
   * the CFL number's dt, which needs the new state's sound speed first. */
  p.dt = 1.0;
  if ((st = sphstab_scene_set_params(s, &p)) != SPHSTAB_OK)
    return st;
  *c = sphstab_scene_sound_speed(s);
  if (with_dt) {
    p.dt = o->cfl * p.h / *c;
    st = sphstab_scene_set_params(s, &p);
  }
  return st;
}

/* Criterion and its sign on s. */
static int criterion_of(sphstab_scene *s, double sw2, double sw2scale, cell *out)
{
  int st = sphstab_criterion(s, &out->crit);
  if (st != SPHSTAB_OK)
    return st;
  if (out->crit == 0.0 || fabs(sw2) <= zero_tol(sphstab_scene_shells(s)) * sw2scale)
    out->sign = 0;
  else
    out->sign = (signed char)(out->crit > 0.0 ? 1 : -1);
  return SPHSTAB_OK;
}

/* One cell of a strain or kernel map on s, whose state is already set. */
static int strain_cell(const options *o, sphstab_scene *s, double hdx, double c, double sw2,
                       double sw2scale, needs nd, cell *out)
{
  int st;
  double rate;
  if ((st = criterion_of(s, sw2, sw2scale, out)) != SPHSTAB_OK)
    return st;
  out->growth = 0.0;
  if (o->theta_pi) {
    double r, sv;
    if ((st = sphstab_rs(s, M_PI, &r, &sv)) != SPHSTAB_OK)
      return st;
    /* s(pi) = (4 m c_T T / rho^2) sum_odd W'' has the criterion's sign. */
    out->code = (signed char)(out->sign > 0    ? CODE_2DX
                              : out->sign == 0 ? CODE_MARGINAL
                                               : CODE_STABLE);
    out->dtmax = dt_limit(r, out->sign == 0 ? 0.0 : sv) * c / hdx;
    out->theta = M_PI;
    if (nd.growth) {
      if ((st = sphstab_growth_rate(s, M_PI, &rate)) != SPHSTAB_OK)
        return st;
      out->growth = rate / c;
    }
  } else {
    sphstab_verdict v;
    double dt = 0.0, theta = 0.0;
    if ((st = sphstab_stability(s, &v, nd.dt ? &dt : NULL)) != SPHSTAB_OK)
      return st;
    out->code = (signed char)(v == SPHSTAB_UNSTABLE   ? (out->sign > 0 ? CODE_2DX : CODE_OTHER)
                              : v == SPHSTAB_MARGINAL ? CODE_MARGINAL
                                                      : CODE_STABLE);
    out->dtmax = dt * c / hdx;
    if (nd.growth) {
      if ((st = sphstab_max_growth(s, &theta, &rate)) != SPHSTAB_OK)
        return st;
      out->growth = rate / c;
    }
    out->theta = theta;
  }
  return SPHSTAB_OK;
}

/* One cell of a theta map: the mode theta of s (state set). */
static int theta_cell(sphstab_scene *s, double hdx, double theta, double c, double sw2,
                      double sw2scale, needs nd, cell *out)
{
  double r, sv, rate;
  int st, sign;
  if ((st = criterion_of(s, sw2, sw2scale, out)) != SPHSTAB_OK)
    return st;
  if ((st = sphstab_rs(s, theta, &r, &sv)) != SPHSTAB_OK)
    return st;
  /* The verdict of one mode is the sign of s(theta).  At theta = pi it is
   * the criterion's sign, with its round-off tolerance; s(0) = 0 exactly
   * (translation); elsewhere a zero of s is a single point, not a band, and
   * the sign is taken as computed. */
  if (theta == M_PI)
    sign = out->sign > 0 ? 1 : out->sign < 0 ? -1 : 0;
  else
    sign = sv > 0.0 ? 1 : sv < 0.0 ? -1 : 0;
  out->code = (signed char)(sign > 0    ? (theta == M_PI ? CODE_2DX : CODE_OTHER)
                            : sign == 0 ? CODE_MARGINAL
                                        : CODE_STABLE);
  out->dtmax = dt_limit(r, sign == 0 ? 0.0 : sv) * c / hdx;
  out->theta = theta;
  out->growth = 0.0;
  if (nd.growth) {
    if ((st = sphstab_growth_rate(s, theta, &rate)) != SPHSTAB_OK)
      return st;
    out->growth = rate / c;
  }
  return SPHSTAB_OK;
}

/* The growth rate the terminal and matrix outputs show: 0 where the verdict
 * and dt_max say that no mode grows at the chosen dt (the library's rate is
 * then round-off of a neutral mode), the library's value elsewhere. */
static double shown_growth(const options *o, const cell *c)
{
  if (c->code <= CODE_MARGINAL && o->cfl <= c->dtmax)
    return 0.0;
  return c->growth;
}

/* ------------------------------------------------------------------------ */
/* Tasks and threads                                                          */

/* A task is a strain or theta column (all rows of one h/dx) or, for the
 * kernel map, one cell.  Task t writes only its own cells. */
static long task_count(const options *o) { return o->map == MAP_KERNEL ? o->nx * o->ny : o->nx; }

typedef struct {
  int status;
  long ix, iy; /* where it failed */
} task_result;

static int run_task(const options *o, long t, cell *cells, task_result *res)
{
  long ix = o->map == MAP_KERNEL ? t % o->nx : t;
  long iy0 = o->map == MAP_KERNEL ? t / o->nx : 0;
  long iy1 = o->map == MAP_KERNEL ? iy0 + 1 : o->ny, iy;
  const sphstab_kernel *k = kernel_of(o, iy0);
  double hdx = hdx_of(o, ix), rho = 0.0, sw2 = 0.0, sw2scale = 0.0, c = 0.0;
  needs nd = needs_of(o);
  sphstab_scene *s;
  int st;

  res->ix = ix;
  res->iy = iy0;
  s = column_scene(o, k, hdx, &rho, &st);
  if (s == NULL)
    return res->status = st;
  st = odd_w2(k, hdx, &sw2, &sw2scale);
  if (st == SPHSTAB_OK && o->map == MAP_THETA)
    st = set_state(o, s, k, hdx, o->at_strain, rho, nd.growth, &c);
  for (iy = iy0; iy < iy1 && st == SPHSTAB_OK; iy++) {
    cell *out = &cells[iy * o->nx + ix];
    res->iy = iy;
    if (o->map == MAP_THETA) {
      st = theta_cell(s, hdx, y_of(o, iy), c, sw2, sw2scale, nd, out);
    } else {
      st = set_state(o, s, k, hdx, strain_of(o, iy), rho, nd.growth, &c);
      if (st == SPHSTAB_OK)
        st = strain_cell(o, s, hdx, c, sw2, sw2scale, nd, out);
    }
  }
  sphstab_scene_free(s);
  return res->status = st;
}

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Progress on stderr: only when stderr is a terminal, and only once the
 * map has taken --progress-after seconds (1 by default), at most five
 * updates a second. */
typedef struct {
  pthread_mutex_t lock;
  long done, total, finished; /* cells done; workers returned */
  double start, last, after;
  int tty, shown;
} progress;

static void progress_report(progress *pg, long done)
{
  double t;
  if (!pg->tty)
    return;
  t = now();
  if (t - pg->start >= pg->after && (!pg->shown || t - pg->last > 0.2)) {
    fprintf(stderr, "\rstability_map: %3.0f%% of %ld cells",
            100.0 * (double)done / (double)pg->total, pg->total);
    pg->last = t;
    pg->shown = 1;
  }
}

static void progress_end(progress *pg)
{
  if (pg->shown)
    fprintf(stderr, "\r%*s\r", 40, "");
}

typedef struct {
  const options *o;
  cell *cells;
  long first, step; /* tasks first, first + step, ... */
  task_result res;  /* the first failure of this worker */
  progress *pg;
  long cells_per_task;
} worker;

static void *work(void *arg)
{
  worker *w = (worker *)arg;
  long t, n = task_count(w->o);
  w->res.status = SPHSTAB_OK;
  for (t = w->first; t < n; t += w->step) {
    if (run_task(w->o, t, w->cells, &w->res) != SPHSTAB_OK)
      break;
    pthread_mutex_lock(&w->pg->lock);
    w->pg->done += w->cells_per_task;
    pthread_mutex_unlock(&w->pg->lock);
  }
  pthread_mutex_lock(&w->pg->lock);
  w->pg->finished++;
  pthread_mutex_unlock(&w->pg->lock);
  return NULL;
}

static long cpu_count(void)
{
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n < 1 ? 1 : n > MAX_THREADS ? MAX_THREADS : n;
}

/* Compute every cell.  Tasks are dealt round-robin (neighbouring columns
 * cost about the same); each worker plans its own scenes.  On failure the
 * result of the lowest failing task is reported, so that the message does
 * not depend on the thread count either. */
static int compute(const options *o, cell *cells, task_result *res, long *threads_used)
{
  long ntask = task_count(o), cells_total = o->nx * o->ny, nthr, i;
  worker w[MAX_THREADS];
  pthread_t tid[MAX_THREADS];
  progress pg;

  nthr = o->threads > 0 ? o->threads : (cells_total >= PARALLEL_CELLS ? cpu_count() : 1);
  if (nthr > ntask)
    nthr = ntask;
  *threads_used = nthr;
  pthread_mutex_init(&pg.lock, NULL);
  pg.done = 0;
  pg.finished = 0;
  pg.total = cells_total;
  pg.start = pg.last = now();
  pg.tty = isatty(STDERR_FILENO);
  pg.after = o->progress_after;
  pg.shown = 0;
  for (i = 0; i < nthr; i++) {
    w[i].o = o;
    w[i].cells = cells;
    w[i].first = i;
    w[i].step = nthr;
    w[i].pg = &pg;
    w[i].cells_per_task = o->map == MAP_KERNEL ? 1 : o->ny;
    w[i].res.status = SPHSTAB_OK;
  }
  if (nthr == 1) {
    long t;
    for (t = 0; t < ntask; t++) {
      if (run_task(o, t, cells, &w[0].res) != SPHSTAB_OK)
        break;
      progress_report(&pg, (t + 1) * w[0].cells_per_task);
    }
  } else {
    long started = 0, done, finished = 0;
    for (i = 0; i < nthr; i++) {
      if (pthread_create(&tid[i], NULL, work, &w[i]) != 0)
        break;
      started++;
    }
    /* Workers that could not be started run here, serially. */
    for (i = started; i < nthr; i++)
      work(&w[i]);
    while (pg.tty && finished < started) {
      struct timespec ts = {0, 100000000L};
      nanosleep(&ts, NULL);
      pthread_mutex_lock(&pg.lock);
      done = pg.done;
      finished = pg.finished;
      pthread_mutex_unlock(&pg.lock);
      progress_report(&pg, done);
    }
    for (i = 0; i < started; i++)
      pthread_join(tid[i], NULL);
  }
  progress_end(&pg);
  pthread_mutex_destroy(&pg.lock);
  res->status = SPHSTAB_OK;
  for (i = 0; i < nthr; i++) {
    long ti;
    if (w[i].res.status == SPHSTAB_OK)
      continue;
    ti = o->map == MAP_KERNEL ? w[i].res.iy * o->nx + w[i].res.ix : w[i].res.ix;
    if (res->status == SPHSTAB_OK ||
        ti < (o->map == MAP_KERNEL ? res->iy * o->nx + res->ix : res->ix))
      *res = w[i].res;
  }
  return res->status;
}

/* Name the option behind a failed cell and print why; the failing cell is
 * the lowest failing task's, so the message is deterministic. */
static void explain_failure(const options *o, const task_result *r)
{
  const sphstab_kernel *k = kernel_of(o, r->iy);
  double hdx = hdx_of(o, r->ix), strain = strain_of(o, r->iy);
  sphstab_params p = cell_params(o, k, hdx, strain, 1.0), q;
  const char *opt = "";
  p.dt = 1.0;
  /* The field whose replacement by a harmless value makes the parameters
   * valid is the one the user's option set. */
  if (sphstab_params_check(&p) != SPHSTAB_OK) {
    q = p;
    q.h = 1.0;
    if (sphstab_params_check(&q) == SPHSTAB_OK)
      opt = "--hdx: ";
    q = p;
    q.rho0 = 1.0;
    if (*opt == '\0' && sphstab_params_check(&q) == SPHSTAB_OK)
      opt = o->map == MAP_STRAIN ? "--strain: " : "--at-strain: ";
  }
  fprintf(stderr, "stability_map: %sthe scene of kernel %s at h/dx = %.17g, strain = %.17g", opt,
          sphstab_kernel_name(k), hdx, strain);
  if (o->map == MAP_THETA)
    fprintf(stderr, ", theta = %.17g", y_of(o, r->iy));
  fprintf(stderr, " cannot be analysed: %s\n", sphstab_strerror(r->status));
}

/* Check the parameters of every cell with sphstab_params_check before
 * anything is computed (cheap: no planning), so that a bad range is reported
 * at once, naming its option, rather than after the columns before it. */
static int validate(const options *o, task_result *res)
{
  long t, iy, ntask = task_count(o);
  for (t = 0; t < ntask; t++) {
    long ix = o->map == MAP_KERNEL ? t % o->nx : t;
    long iy0 = o->map == MAP_KERNEL ? t / o->nx : 0;
    long iy1 = o->map == MAP_KERNEL ? iy0 + 1 : o->ny;
    for (iy = iy0; iy < iy1; iy++) {
      sphstab_params p = cell_params(o, kernel_of(o, iy), hdx_of(o, ix), strain_of(o, iy), 1.0);
      int st;
      p.dt = 1.0;
      if ((st = sphstab_params_check(&p)) != SPHSTAB_OK) {
        res->status = st;
        res->ix = ix;
        res->iy = iy;
        return st;
      }
    }
  }
  return SPHSTAB_OK;
}

/* ------------------------------------------------------------------------ */
/* Output                                                                    */

/* The smallest of 1, 2, 2.5, 5 times a power of ten that is >= x (x > 0). */
static double nice_step(double x)
{
  static const double m[] = {1.0, 2.0, 2.5, 5.0, 10.0};
  double p;
  size_t i;
  if (!(x > 0.0) || !isfinite(x))
    return 1.0;
  p = pow(10.0, floor(log10(x)));
  for (i = 0; i < 4; i++) {
    if (m[i] * p >= x * (1.0 - 1e-12))
      return m[i] * p;
  }
  return m[4] * p;
}

/* Decimals that tell grid steps of size step apart (1 to 6). */
static int decimals_for(double step)
{
  int d = step > 0.0 ? (int)ceil(-log10(step) - 1e-9) : 2;
  return d < 1 ? 1 : d > 6 ? 6 : d;
}

typedef struct {
  double step; /* bin width of the numeric quantities */
  int color;
} render;

#define C_RED "\033[1;31m"
#define C_MAGENTA "\033[35m"
#define C_YELLOW "\033[33m"
#define C_GREEN "\033[32m"
#define C_CYAN "\033[36m"
#define C_RESET "\033[0m"

/* The character and colour of a cell in the terminal map. */
static char glyph(const options *o, const render *rd, const cell *c, const char **color)
{
  double g;
  int d;
  switch (o->show) {
  case SHOW_GROWTH:
    g = shown_growth(o, c);
    if (!(g > 0.0)) {
      *color = C_GREEN;
      return '.';
    }
    d = (int)ceil(g / rd->step);
    d = d < 1 ? 1 : d > 9 ? 9 : d;
    *color = d <= 3 ? C_YELLOW : C_RED;
    return "0123456789"[d];
  case SHOW_DTMAX:
    if (c->code >= CODE_OTHER) {
      *color = C_RED;
      return 'U';
    }
    if (!isfinite(c->dtmax)) {
      *color = C_CYAN;
      return '*';
    }
    d = (int)floor(c->dtmax / rd->step);
    d = d < 0 ? 0 : d > 9 ? 9 : d;
    /* Green when the chosen CFL number is within the limit. */
    *color = o->cfl <= c->dtmax ? C_GREEN : C_YELLOW;
    return "0123456789"[d];
  case SHOW_CRITERION:
    *color = c->sign > 0 ? C_RED : c->sign == 0 ? C_YELLOW : C_GREEN;
    return "-0+"[c->sign > 0 ? 2 : c->sign == 0 ? 1 : 0];
  default:
    switch (c->code) {
    case CODE_2DX:
      *color = C_RED;
      return 'U';
    case CODE_OTHER:
      *color = o->map == MAP_THETA ? C_RED : C_MAGENTA;
      return o->map == MAP_THETA ? 'U' : 'u';
    case CODE_MARGINAL:
      *color = C_YELLOW;
      return '-';
    default:
      *color = C_GREEN;
      return '.';
    }
  }
}

static void print_header(const options *o)
{
  static const char *const what[] = {"verdict",
                                     "growth rate ln|lambda_max|/dt in c/dx at the chosen dt",
                                     "largest stable time step, as the CFL number c dt_max / h",
                                     "sign of Swegle's criterion c_T T sum_odd W''(j dx)"};
  printf("sphstab stability map: %s\n", what[o->show]);
  if (o->map == MAP_THETA)
    printf("each mode theta = k dx at strain %g; ", o->at_strain);
  else if (o->theta_pi)
    printf("the 2 dx mode only (theta = pi, Swegle's criterion); ");
  else
    printf("maximum over theta in (0, pi] (the library's verdict); ");
  if (o->map == MAP_KERNEL)
    printf("strain %g\n", o->at_strain);
  else
    printf("kernel %s\n", sphstab_kernel_name(sphstab_kernel_get(o->kernel)));
  printf("form %s, density %s, alpha %g, epsilon %g, CFL c dt/h = %g\n\n", form_names[o->form],
         density_names[o->density], o->alpha, o->epsilon, o->cfl);
}

/* The label of row iy. */
static void row_label(const options *o, long iy, char *buf, size_t size)
{
  double step = o->ny > 1 ? (o->y1 - o->y0) / (double)(o->ny - 1) : fabs(o->y0);
  int d = decimals_for(step);
  if (o->map == MAP_KERNEL)
    snprintf(buf, size, "%s", sphstab_kernel_name(sphstab_kernel_get((size_t)iy)));
  else if (o->map == MAP_THETA)
    snprintf(buf, size, "%.*f", d, grid_point(o->y0, o->y1, iy, o->ny));
  else
    snprintf(buf, size, "%+.*f", d, grid_point(o->y0, o->y1, iy, o->ny));
}

/* The x axis: a rule with a '+' at each tick and the tick values centred
 * below, ticks at multiples of a nice step, placed at the nearest column. */
static void print_x_axis(const options *o, int lw)
{
  char rule[MAX_AXIS + 2], labels[MAX_AXIS + 64];
  double span = o->x1 - o->x0, step = nice_step(span / 5.0), v;
  long ix, n = o->nx, end = -1;
  for (ix = 0; ix < n; ix++)
    rule[ix] = '-';
  rule[n] = '\0';
  memset(labels, ' ', (size_t)n + 63);
  labels[n + 63] = '\0';
  if (n == 1 || !(span > 0.0)) {
    int len = snprintf(labels, sizeof labels, "%g", o->x0);
    labels[len] = ' ';
    rule[0] = '+';
    end = len;
  } else {
    double m0 = ceil(o->x0 / step - 1e-9);
    long im;
    for (im = 0; (v = (m0 + (double)im) * step) <= o->x1 + 1e-9 * step; im++) {
      char t[32];
      long col = lround((v - o->x0) / span * (double)(n - 1)), start;
      int len = snprintf(t, sizeof t, "%g", fabs(v) < 1e-12 * step ? 0.0 : v);
      if (col < 0 || col >= n)
        continue;
      start = col - len / 2;
      if (start < 0)
        start = 0;
      if (start <= end)
        continue; /* would touch the previous label */
      rule[col] = '+';
      memcpy(labels + start, t, (size_t)len);
      end = start + len;
    }
  }
  printf("%*s +%s\n", lw, "", rule);
  labels[end > n ? end : n] = '\0';
  printf("%*s  %s  h/dx\n", lw, "", labels);
}

static void print_legend(const options *o, const render *rd, double vmax)
{
  switch (o->show) {
  case SHOW_GROWTH:
    printf("  .  no growth at this dt (stable or neutral, and dt <= dt_max)\n");
    printf("  d  growth rate in ((d-1) q, d q] with q = %g c/dx; largest %.4g c/dx\n", rd->step,
           vmax);
    break;
  case SHOW_DTMAX:
    printf("  U  unstable for every dt (dt_max = 0)\n");
    printf("  d  c dt_max / h in [d q, (d+1) q) with q = %g (9: up to %.4g)\n", rd->step, vmax);
    printf("  *  no limit: every dt is stable\n");
    break;
  case SHOW_CRITERION:
    printf("  +  c_T T sum_odd W'' > 0: the 2 dx mode grows for every dt and viscosity\n");
    printf("  0  zero to round-off: the 2 dx mode is neutral\n");
    printf("  -  negative: the 2 dx mode is stable for small enough dt\n");
    break;
  default:
    if (o->map == MAP_THETA) {
      printf("  U  s(theta) > 0: this mode grows for every dt and viscosity\n");
      printf("  -  s(theta) = 0: neutral (at theta = pi: zero to round-off)\n");
      printf("  .  s(theta) < 0: stable for dt below this mode's limit\n");
    } else {
      printf("  U  unstable for every dt: the 2 dx mode grows (T sum_odd W'' > 0)\n");
      if (!o->theta_pi)
        printf("  u  unstable for every dt at some theta < pi only\n");
      printf("  -  marginal: a neutral mode, no growth\n");
      printf("  .  stable for dt <= dt_max\n");
    }
  }
  if (o->map == MAP_STRAIN)
    printf("strain = 1 - rho0/rho: negative is tension, positive compression\n");
}

static void print_term(const options *o, const cell *cells)
{
  render rd;
  double vmax = 0.0;
  long ix, iy, n = o->nx * o->ny, i;
  int lw = 0, k;
  char label[64];

  rd.color = o->color;
  if (rd.color < 0)
    rd.color = isatty(STDOUT_FILENO) && getenv("NO_COLOR") == NULL;
  for (i = 0; i < n; i++) {
    double v = o->show == SHOW_GROWTH ? shown_growth(o, &cells[i]) : cells[i].dtmax;
    if (isfinite(v) && v > vmax)
      vmax = v;
  }
  rd.step = o->show == SHOW_GROWTH ? nice_step(vmax / 9.0) : nice_step(vmax / 10.0);
  for (iy = 0; iy < o->ny; iy++) {
    row_label(o, iy, label, sizeof label);
    k = (int)strlen(label);
    lw = k > lw ? k : lw;
  }
  k = (int)strlen(o->map == MAP_STRAIN ? "strain" : o->map == MAP_THETA ? "theta/pi" : "kernel");
  lw = k > lw ? k : lw;
  print_header(o);
  printf("%s\n", o->map == MAP_STRAIN ? "strain" : o->map == MAP_THETA ? "theta/pi" : "kernel");
  for (k = 0; k < o->ny; k++) {
    /* The kernel map reads in table order; the others have y growing upwards. */
    const char *cur = NULL;
    iy = o->map == MAP_KERNEL ? k : o->ny - 1 - k;
    row_label(o, iy, label, sizeof label);
    printf("%*s |", lw, label);
    for (ix = 0; ix < o->nx; ix++) {
      const char *col;
      char ch = glyph(o, &rd, &cells[iy * o->nx + ix], &col);
      if (rd.color && col != cur) {
        fputs(col, stdout);
        cur = col;
      }
      putchar(ch);
    }
    if (rd.color)
      fputs(C_RESET, stdout);
    putchar('\n');
  }
  print_x_axis(o, lw);
  putchar('\n');
  print_legend(o, &rd, vmax);
}

static const char *verdict_word(int code)
{
  return code >= CODE_OTHER ? "unstable" : code == CODE_MARGINAL ? "marginal" : "stable";
}

static void print_csv(const options *o, const cell *cells)
{
  long ix, iy;
  const char *mode = o->map == MAP_THETA ? "fixed" : o->theta_pi ? "pi" : "max";
  printf("map,theta_mode,kernel,form,density,alpha,epsilon,cfl,h_over_dx,strain,theta,verdict,"
         "criterion,criterion_sign,growth,dtmax_cfl\n");
  for (iy = 0; iy < o->ny; iy++) {
    for (ix = 0; ix < o->nx; ix++) {
      const cell *c = &cells[iy * o->nx + ix];
      printf("%s,%s,%s,%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%.17g,%d,%.17g,%.17g\n",
             map_names[o->map], mode, sphstab_kernel_name(kernel_of(o, iy)), form_names[o->form],
             density_names[o->density], o->alpha, o->epsilon, o->cfl, hdx_of(o, ix),
             strain_of(o, iy), c->theta, verdict_word(c->code), c->crit, (int)c->sign, c->growth,
             c->dtmax);
    }
  }
}

/* The value of a cell in the matrix output. */
static double matrix_value(const options *o, const cell *c)
{
  switch (o->show) {
  case SHOW_GROWTH:
    return shown_growth(o, c);
  case SHOW_DTMAX:
    return c->dtmax;
  case SHOW_CRITERION:
    return (double)c->sign;
  default:
    return (double)c->code;
  }
}

static void print_matrix(const options *o, const cell *cells)
{
  static const char *const what[] = {
      ("verdict code: 0 stable for dt <= dt_max, 1 marginal, 2 unstable (not the 2 dx mode), "
       "3 unstable (the 2 dx mode)"),
      "growth rate ln|lambda_max|/dt in c/dx (0 where no mode grows at this dt)",
      "c dt_max / h (0: unstable for every dt; inf: no limit)",
      "sign of c_T T sum_odd W'' (0: zero to round-off)"};
  long ix, iy;
  printf("# sphstab stability_map, gnuplot: plot FILE nonuniform matrix using 1:2:3 with image\n");
  printf("# value: %s\n", what[o->show]);
  printf("# x: h/dx; y: %s\n", o->map == MAP_STRAIN  ? "strain (< 0 tension)"
                               : o->map == MAP_THETA ? "theta = k dx (radians)"
                                                     : "kernel index");
  if (o->map == MAP_KERNEL) {
    printf("# kernels:");
    for (iy = 0; iy < o->ny; iy++)
      printf(" %ld=%s", iy, sphstab_kernel_name(sphstab_kernel_get((size_t)iy)));
    printf("\n");
  }
  printf("# kernel %s, %s, form %s, density %s, alpha %g, epsilon %g, cfl %g, strain %s\n",
         o->map == MAP_KERNEL ? "(rows)" : sphstab_kernel_name(sphstab_kernel_get(o->kernel)),
         o->map == MAP_THETA ? "theta (rows)"
         : o->theta_pi       ? "theta pi"
                             : "max over theta",
         form_names[o->form], density_names[o->density], o->alpha, o->epsilon, o->cfl,
         o->map == MAP_STRAIN ? "(rows)" : "fixed");
  printf("%ld", o->nx);
  for (ix = 0; ix < o->nx; ix++)
    printf(" %.10g", hdx_of(o, ix));
  printf("\n");
  for (iy = 0; iy < o->ny; iy++) {
    printf("%.10g", o->map == MAP_KERNEL ? (double)iy : y_of(o, iy));
    for (ix = 0; ix < o->nx; ix++)
      printf(" %.10g", matrix_value(o, &cells[iy * o->nx + ix]));
    printf("\n");
  }
}

/* The computed map in the chosen format. */
static void print_map(const options *o, const cell *cells)
{
  if (o->format == FMT_CSV)
    print_csv(o, cells);
  else if (o->format == FMT_MATRIX)
    print_matrix(o, cells);
  else
    print_term(o, cells);
}

int main(int argc, char **argv)
{
  options o;
  cell *cells;
  task_result res;
  long nthr = 1;
  double t0;
  int st = parse_options(argc, argv, &o);
  if (st == 1)
    return 0;
  if (st != 0)
    return st;
  cells = (cell *)calloc((size_t)(o.nx * o.ny), sizeof *cells);
  if (cells == NULL) {
    fprintf(stderr, "stability_map: out of memory for %ld cells\n", o.nx * o.ny);
    return 1;
  }
  t0 = now();
  if (validate(&o, &res) != SPHSTAB_OK || compute(&o, cells, &res, &nthr) != SPHSTAB_OK) {
    explain_failure(&o, &res);
    free(cells);
    return 1;
  }
  if (o.timing) {
    double t = now() - t0;
    fprintf(stderr, "stability_map: %ld cells in %.3f s (%.3g us a cell) with %ld thread%s\n",
            o.nx * o.ny, t, 1e6 * t / (double)(o.nx * o.ny), nthr, nthr == 1 ? "" : "s");
  }
  print_map(&o, cells);
  free(cells);
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "stability_map: write error: %s\n", strerror(errno));
    return 1;
  }
  return 0;
}
