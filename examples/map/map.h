/* map.h: what the parts of stability_map share: options, cells and their entry points. */
#ifndef STABILITY_MAP_H
#define STABILITY_MAP_H

#include <stddef.h>
#include <stdio.h>

#include "sphstab.h"

/*
 * stability_map is a thin program over the library: options.c turns argv
 * into an options struct, compute.c evaluates every cell with
 * sphstab_cell_eval (threads, progress, the work estimate), render.c prints
 * the terminal map, the CSV or the gnuplot matrix, and report.c prints
 * everything the library knows about one scene (--report).  Units: dx = 1,
 * m = 1 and, for a strain, K = 1, so lengths are in dx, growth rates in
 * c/dx and time steps as CFL numbers c dt / h.
 */

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* MAP_ZONE and MAP_DIRECTION (nd.c) map one mode per cell over a plane of
 * the Brillouin zone and along a direction; MAP_AS_EPSILON and
 * MAP_BACKGROUND_PRESSURE (schemes.c) have as_epsilon or the Tait EOS's
 * background pressure down, at one strain. */
enum { MAP_STRAIN, MAP_THETA, MAP_KERNEL, MAP_ZONE, MAP_DIRECTION, MAP_AS_EPSILON,
       MAP_BACKGROUND_PRESSURE };
enum { SHOW_VERDICT, SHOW_GROWTH, SHOW_DTMAX, SHOW_CRITERION };
enum { FMT_TERM, FMT_CSV, FMT_MATRIX };
enum { ACT_MAP, ACT_HELP, ACT_LIST_KERNELS, ACT_REPORT };

/* Cell codes of the matrix output and the terminal glyphs.  0-3 are those
 * of earlier versions (figures depend on them); 4 is the verdict at the
 * chosen time step. */
enum {
  CODE_STABLE = 0,   /* stable at this dt */
  CODE_MARGINAL = 1, /* a neutral mode (no exponential growth), at this dt */
  CODE_OTHER = 2,    /* unstable for every dt, not through the 2 dx mode */
  CODE_2DX = 3,      /* unstable for every dt, the 2 dx mode grows */
  CODE_DT = 4        /* unstable at this time step: dt > dt_max */
};

/* Limits that keep a run bounded in memory (80 bytes a cell) and time. */
#define MAX_AXIS 65536L
#define MAX_CELLS 4194304L
#define MAX_THREADS 64L
#define MAX_REPORT_THETA 16

/* Options that apply only to some maps or to the report, to reject the others. */
enum {
  GIVEN_KERNEL = 1U << 0,
  GIVEN_STRAIN = 1U << 1,
  GIVEN_AT_STRAIN = 1U << 2,
  GIVEN_THETA_RANGE = 1U << 3,
  GIVEN_ROWS = 1U << 4,
  GIVEN_THETA = 1U << 5,
  GIVEN_SHOW = 1U << 6,
  GIVEN_STRESS = 1U << 7,
  GIVEN_SOUND_SPEED = 1U << 8,
  GIVEN_AT_THETA = 1U << 9,
  GIVEN_DT = 1U << 10,
  GIVEN_CFL = 1U << 11,
  GIVEN_COLS = 1U << 12,
  GIVEN_MAP = 1U << 13,
  GIVEN_FORMAT = 1U << 14,
  GIVEN_GRID_OUT = 1U << 15, /* --color, --threads, --progress-after, --timing, --max-time */
  GIVEN_HDX = 1U << 16,
  /* The options of the zone and direction maps (nd.c). */
  GIVEN_DIRECTION = 1U << 24,
  GIVEN_PLANE = 1U << 25,
  GIVEN_ZONE_X = 1U << 26,
  GIVEN_ZONE_Y = 1U << 27,
  GIVEN_K_RANGE = 1U << 28
};

/* The options of the schemes (schemes.c), in options.sgiven. */
enum {
  SGIVEN_AS_EPSILON = 1U << 0,
  SGIVEN_AS_EPSILON_C = 1U << 1,
  SGIVEN_AS_N = 1U << 2,
  SGIVEN_AS_DP = 1U << 3,
  SGIVEN_AS_FROZEN = 1U << 4,
  SGIVEN_XSPH = 1U << 5,
  SGIVEN_EOS = 1U << 6,
  SGIVEN_GAMMA = 1U << 7,
  SGIVEN_PB = 1U << 8,
  SGIVEN_INTEGRATOR = 1U << 9,
  SGIVEN_WITH_REMEDY = 1U << 10,
  SGIVEN_AS_RANGE = 1U << 11, /* --as-epsilon LO:HI */
  SGIVEN_PB_RANGE = 1U << 12  /* --background-pressure LO:HI */
};

typedef struct {
  int action;                             /* ACT_* */
  int map, theta_pi, show, format, color; /* color: -1 auto, 0 never, 1 always */
  size_t kernel;                          /* index in the table */
  sphstab_kernel *gaussian;               /* --kernel gaussian-C (owned; else NULL) */
  sphstab_form form;
  sphstab_density density;
  int dim;
  sphstab_lattice lattice;
  double alpha, epsilon, cfl;
  double x0, x1; /* h/dx range */
  long nx;
  double y0, y1; /* strain range, or theta/pi range */
  long ny;
  double *xs, *ys;  /* the grid's points, once (map_plan_grid; owned; NULL: per call) */
  double at_strain;      /* the strain of theta and kernel maps and of the report */
  long threads;          /* 0: automatic */
  int timing;            /* report the compute time on stderr */
  double progress_after; /* seconds before progress is shown (on a terminal) */
  double max_time;       /* refuse maps estimated to take longer (seconds) */
  /* --report only */
  double stress, sound_speed; /* the state as T and c (GIVEN_STRESS) */
  double dt;                  /* the time step (GIVEN_DT), else from --cfl */
  size_t ntheta;
  double theta[MAX_REPORT_THETA]; /* in units of pi (dim components a mode in 2D/3D) */
  /* --map zone and --map direction (nd.c) */
  double zone_hdx;                         /* the h/dx of a zone map (its columns are theta) */
  double axis[2][3];                       /* unit vectors: the zone map's across and down axes, or
                                              axis[0] the direction of --map direction */
  int axis_n[2];                           /* components given for them (0: the defaults) */
  double zone_x[2], zone_y[2], k_range[2]; /* their ranges, in units of pi */
  /* The schemes (schemes.c): the sphstab_params fields of the same names
   * (xsph: xsph_epsilon, pb: background_pressure, in units of K = 1). */
  double as_epsilon, as_epsilon_c, as_n, as_dp, xsph, gamma, pb;
  int as_frozen;
  sphstab_eos eos;
  sphstab_integrator integrator;
  double as_range[2], pb_range[2]; /* --as-epsilon and --background-pressure as ranges */
  int with_remedy;                 /* each cell without and with the remedy (remedy.c) */
  unsigned given, sgiven;
} options;

/* One computed cell, in the map's units. */
typedef struct {
  signed char code;    /* CODE_* */
  signed char sign;    /* sign of the criterion, 0 when zero to round-off */
  signed char scene;   /* sphstab_verdict: the verdict for every dt */
  signed char lonely;  /* 1: no neighbour within the support (no shells) */
  signed char lattice; /* sphstab_lattice, resolved */
  double crit;         /* c_T T sum over odd j of W''(j dx) */
  double growth;       /* ln|lambda_max| / dt in c/dx, as the library returns it */
  double dtmax;        /* c dt_max / h (HUGE_VAL: no limit) */
  double theta;        /* the mode: pi, the row's theta, or the fastest mode */
  double thetav[3];    /* the same mode's wave vector theta_a = k_a dx (dim components) */
  /* --with-remedy: the same cell without the remedy (remedy.c) */
  signed char code0, scene0;
  double growth0, dtmax0;
} cell;

/* Where the map failed: the task's cell and the library's status. */
typedef struct {
  int status;
  long ix, iy;
} task_result;

extern const char *const map_form_names[];
extern const char *const map_density_names[];
extern const char *const map_lattice_names[];
extern const char *const map_kind_names[];
extern const char *const map_show_names[];
extern const char *const map_format_names[];
extern const char *const map_color_names[];
extern const char *const map_eos_names[];
extern const char *const map_integrator_names[];

/* names.c: names in any case, a near miss named in the error */
/* 1 if a and b are equal ignoring ASCII case. */
int map_same_name(const char *a, const char *b);
/* names (NULL-terminated) index of arg into *x; 0, or 2 after a message
 * naming opt, with the names within two edits or starting with arg. */
int map_name_option(const char *opt, const char *arg, const char *const *names, const char *what,
                    int *x);
/* The same over the kernel table, and "gaussian-C" (any case): the Gaussian
 * truncated at C h, allocated into *gaussian (NULL for a table kernel; the
 * caller frees it with sphstab_kernel_free). */
int map_kernel_option(const char *opt, const char *arg, size_t *k, sphstab_kernel **gaussian);

/* options.c and usage.c */
/* Parse argv into o; 0 on success (o->action says what to do), 2 (with a
 * message on stderr) on error. */
int map_parse_options(int argc, char **argv, options *o);
/* Free what the options own (a gaussian-C kernel, the planned grid);
 * after a failed parse there is nothing left to free. */
void map_free_options(options *o);
/* The --help text; 0, or -1 on a write error. */
int map_usage(FILE *f);
/* Name an option on stderr with a reason (and the --help hint); returns 2. */
int map_fail_option(const char *opt, const char *arg, const char *why);

/* compute.c (the grid) */
/* The grid's points of o, computed once into o->xs and o->ys, so that a
 * cell reads its h/dx and strain instead of rounding them again; 0, or -1
 * (out of memory; the grid is then computed per call). */
int map_plan_grid(options *o);
double map_hdx(const options *o, long ix);
double map_x(const options *o, long ix); /* the column's value: h/dx, or theta/pi of a zone map */
double map_y(const options *o, long iy); /* strain, or theta in radians */
double map_strain(const options *o, long iy);
const sphstab_kernel *map_kernel(const options *o, long iy);
/* The kernel of --kernel: the table's, or the gaussian-C of the options. */
const sphstab_kernel *map_chosen_kernel(const options *o);
/* The parameters of a cell (dx = m = K = 1) of row iy (its as_epsilon or
 * background pressure on those maps; iy < 0: the options' values); rho is
 * the estimator's uniform density, dt is 1 (set per cell from the CFL
 * number). */
sphstab_params map_params(const options *o, const sphstab_kernel *k, double hdx, double strain,
                          double rho, long iy);
/* Compute every cell (threads as the options say); *threads_used. */
int map_compute(const options *o, cell *cells, task_result *res, long *threads_used);
/* What the chosen output needs of sphstab_cell_eval. */
unsigned map_mask(const options *o);
/* The task count: columns, or cells for the kernel map. */
long map_task_count(const options *o);
double map_now(void);

/* check.c: before and after the computation */
/* Check every cell's parameters (cheap: no planning); on failure *res says
 * where. */
int map_validate(const options *o, task_result *res);
/* Refuse maps estimated to take longer than --max-time; 0 or 2 (message). */
int map_check_work(const options *o, long threads);
/* Print why the cell of res failed, naming the option behind it. */
void map_explain_failure(const options *o, const task_result *res);
/* Print why scene p (described by where) failed with status, naming the
 * option behind the offending field (sphstab_params_check_field). */
void map_explain_params(const options *o, const sphstab_params *p, int status, const char *where);
/* The option that sets a field of sphstab_params, or NULL. */
const char *map_option_of(const options *o, const char *field);
/* Warn on stderr about cells whose particles have no neighbour within the
 * support; returns the number of such cells. */
long map_warn_no_neighbours(const options *o, const cell *cells);
/* The threads a map will use. */
long map_threads(const options *o);

/* render.c */
/* The map in the chosen format on stdout. */
void map_print(const options *o, const cell *cells);
/* x in the shortest of %.15g, %.16g, %.17g that strtod reads back exactly. */
void map_format_double(char *buf, size_t size, double x);
/* The CSV word of a cell code. */
const char *map_verdict_word(int code);
/* The growth rate the terminal and matrix outputs show: 0 where the verdict
 * at this dt is stable or marginal (the library's rate there is round-off
 * of a neutral mode), the library's value elsewhere. */
double map_shown_growth(const cell *c);

/* nd.c and nd_words.c: the zone and direction maps, and the dimension's words */
/* Options of the zone and direction maps: 1 if opt is one (0 after it was
 * read, or *status 2 after a message), 0 if not. */
int map_nd_option(options *o, const char *opt, const char *arg, int *status);
/* The checks of the zone and direction maps and of 2D/3D, before the
 * others: 0, or 2 after a message; *done is 1 when the map is a zone or
 * direction map, whose checks are then complete. */
int map_nd_cross_check(options *o, int *done);
/* 1 if every cell of the map is one mode (theta, zone, direction, --theta pi). */
int map_one_mode(const options *o);
/* The mode of cell (ix, iy) of a one-mode map into theta[3]. */
void map_mode(const options *o, long ix, long iy, double *theta);
/* 1 if the map's y axis is in units of pi (theta, zone, direction). */
int map_y_in_pi(const options *o);
/* Words of the outputs that depend on the map kind and the dimension: the
 * terminal header after its first line (with the plane or direction of a
 * one-mode map, and the blank line), the axis names, the modes of a cell
 * for the matrix output, and a
 * "# " line with the plane or direction (nothing for other maps). */
void map_nd_header(const options *o);
const char *map_x_name(const options *o);
const char *map_y_name(const options *o);
const char *map_mode_words(const options *o);
void map_nd_matrix_comment(const options *o);
/* The resolved name of the map's lattice (the default of its dimension). */
const char *map_lattice_name(const options *o);
/* The legend of a one-mode map (theta, zone, direction) or of a 2D/3D map;
 * 1 if printed. */
int map_nd_legend(const options *o);

/* schemes.c: the options of artificial stress, XSPH, the EOS and the
 * integrator, the as-epsilon and background-pressure maps, their words */
/* Options with a value: 1 if opt is one (0 after it was read, or *status 2
 * after a message), 0 if not. */
int map_scheme_option(options *o, const char *opt, const char *arg, int *status);
/* Flags (--as-frozen, --with-remedy; opt may carry "=VALUE"): 1 if opt is
 * one (*status 0, or 2 after a message), 0 if not. */
int map_scheme_flag(options *o, const char *opt, int *status);
/* Their checks, before the others: 0, or 2 after a message. */
int map_scheme_cross_check(options *o);
/* The defaults of the scheme fields: sphstab_params_init's. */
void map_scheme_defaults(options *o);
/* Set the scheme fields of p, and the row's as_epsilon or background
 * pressure on those maps (iy >= 0). */
void map_scheme_params(const options *o, long iy, sphstab_params *p);
/* 1 if the rows of the map are as_epsilon or the background pressure. */
int map_rows_are_schemes(const options *o);
/* The option that sets a scheme field of sphstab_params, or NULL. */
const char *map_scheme_option_of(const char *field);
/* 1 if every scheme field is at its default. */
int map_schemes_default(const options *o);
/* A line naming the schemes that are not at their default (nothing when
 * all are), for the terminal header; the matrix's "# " line. */
void map_scheme_header(const options *o);
void map_scheme_matrix_comment(const options *o);
/* The legend line of the y axis of the schemes' maps (nothing otherwise). */
void map_scheme_axis_note(const options *o);
/* report.c's lines of the schemes that are not at their default. */
void map_report_schemes(const sphstab_params *p);
/* The basis of the amplification matrix of sc's integrator, in words
 * (sphstab_amplification_k), into buf; returns buf. */
const char *map_basis_words(const sphstab_scene *sc, char *buf, size_t size);
/* CSV: the header's and a row's columns of the schemes, appended when a
 * scheme is not at its default, the map is one of the schemes' or
 * --with-remedy is given (then also the cell without the remedy). */
void map_csv_scheme_header(const options *o);
void map_csv_scheme_row(const options *o, long iy, const cell *c);

/* remedy.c: --with-remedy */
/* The options of the same map without the remedy (as_epsilon, as_epsilon_c
 * and xsph at 0). */
options map_without_remedy(const options *o);
/* The terminal glyph of a cell pair and its colour (an ANSI sequence). */
char map_remedy_glyph(const cell *c, const char **color);
/* The legend of the comparison, with the count of cells where the remedy
 * helps and where it hurts. */
void map_remedy_legend(const options *o, const cell *cells);
/* The CSV word of the comparison: helps, hurts or same. */
const char *map_remedy_word(const cell *c);

/* term.c: the terminal map. */
void map_print_term(const options *o, const cell *cells);

/* report.c: --report; 0 on success, 1 on failure (with a message). */
int map_report(const options *o);
/* report_nd.c: its 2D/3D lines: the fastest mode's wave vector; one mode
 * (theta_pi: dim components theta_a / pi), 0 or a status. */
void map_report_fastest_nd(const sphstab_scene *sc, const sphstab_cell *cl);
int map_report_mode_nd(const sphstab_scene *sc, const double *theta_pi);

#endif
