/* cli.h: what the parts of sphstab-map share: the options, the map's records and the outputs. */
#ifndef SPHSTAB_MAP_CLI_H
#define SPHSTAB_MAP_CLI_H

#include <stddef.h>
#include <stdio.h>

#include "sphstab.h"

/*
 * sphstab-map is options, rendering and the report over the library's map
 * plan (sphstab_map_plan_alloc, _check, _cost, sphstab_map_eval):
 * options.c turns argv into the options (a table of every option, one
 * number parser, names with near misses), plan.c turns them into the
 * library's template and spec and runs the map, render.c prints it in the
 * library's words (sphstab_map_csv_row, sphstab_map_text,
 * sphstab_map_matrix) and report.c prints one scene.  Units:
 * dx = 1, m = 1 and, for a strain, K = 1, so lengths are in dx, growth
 * rates in c/dx and time steps as CFL numbers c dt / h.
 */

#define PROG "sphstab-map"
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* clang-format off */
/* The map kinds, and with --report the eighth context of an option. */
enum { MAP_STRAIN, MAP_THETA, MAP_KERNEL, MAP_ZONE, MAP_DIRECTION, MAP_AS_EPSILON,
       MAP_BACKGROUND_PRESSURE, MAP_KINDS };
enum { FMT_TERM, FMT_CSV, FMT_MATRIX };
enum { ACT_MAP, ACT_HELP, ACT_VERSION, ACT_LIST_KERNELS, ACT_REPORT };
enum { HCONV_SPHSTAB, HCONV_SUPPORT, HCONV_DEHNEN_ALY };

/* The options, in the order of the table of options.c (o->given[O_x]). */
enum {
  O_MAP, O_THETA, O_SHOW, O_KERNEL, O_FORM, O_DENSITY, O_DIM, O_LATTICE, O_ALPHA, O_EPSILON,
  O_CFL, O_H_CONVENTION, O_AS_EPSILON, O_AS_EPSILON_C, O_AS_N, O_AS_DP, O_AS_FROZEN, O_XSPH,
  O_EOS, O_GAMMA, O_PB, O_INTEGRATOR, O_SHEAR_MODULUS, O_PRESTRESS, O_PRESTRESS_AXIS,
  O_PRESTRESS_MAGNITUDE, O_WITH_REMEDY, O_HDX, O_COLS, O_STRAIN, O_THETA_RANGE,
  O_ROWS, O_AT_STRAIN, O_ZONE_X, O_ZONE_Y, O_PLANE, O_DIRECTION, O_K_RANGE, O_FORMAT, O_COLOR,
  O_THREADS, O_MAX_TIME, O_PROGRESS_AFTER, O_TIMING, O_NO_OVERLAP, O_REPORT, O_STRESS, O_SOUND_SPEED, O_DT,
  O_AT_THETA, O_LIST_KERNELS, O_HELP, O_VERSION, O_COUNT
};

/* clang-format on */
#define MAX_REPORT_THETA 16

typedef struct {
  int action, map, theta_pi, format, color; /* color: -1 auto, 0 never, 1 always */
  int show;                                 /* a sphstab_map_show */
  sphstab_params p;         /* the scene options, as the library's fields (kernel included) */
  sphstab_kernel *gaussian; /* --kernel gaussian-C (owned; p.kernel then points to it) */
  int h_convention;         /* HCONV_*: of --hdx */
  double hdx[2], strain[2], theta_range[2], zone_x[2], zone_y[2], k_range[2];
  double as_range[2], pb_range[2]; /* --as-epsilon and --background-pressure as ranges */
  long cols, rows, threads;
  double at_strain, cfl, dt, stress, sound_speed;
  double plane[6], direction[3]; /* --plane u:v, --direction (components given: nplane, ndir) */
  size_t nplane, ndir, ntheta;
  int prestress;                          /* --prestress: a sphstab_prestress */
  double prestress_axis[3], prestress_mag; /* its direction (components: naxis) and s/K */
  size_t naxis;
  double theta[MAX_REPORT_THETA]; /* --at-theta, in units of pi */
  double progress_after, max_time, start;
  int timing, no_overlap, with_remedy;
  unsigned char given[O_COUNT];
} options;

/* A map as computed: its plan (for the grid's points) and records; with
 * --with-remedy also the plan and records without the remedy. */
typedef struct {
  const options *o;
  sphstab_map_plan *plan, *plan0;
  sphstab_map_cell *cells, *cells0;
  size_t nx, ny;
} map;

/* options.c */
int cli_parse(int argc, char **argv, options *o); /* 0, or 2 after a message */
void cli_free(options *o);
int cli_fail(const char *opt, const char *arg, const char *why); /* a message; returns 2 */
int cli_usage(FILE *f);
extern const char *const kind_names[MAP_KINDS]; /* --map's words */
/* The option of a field of sphstab_params or of sphstab_map_spec, or NULL. */
const char *cli_option_of(const options *o, const char *field);
/* h/dx of the library from a value of --hdx in its convention, for kernel k; NaN if none. */
double cli_h(const options *o, const sphstab_kernel *k, double x);

/* plan.c */
int cli_map(const options *o,
            map *m); /* plan, check, estimate, evaluate: 0, or 1, 2 after a message */
void cli_map_free(map *m);
void cli_explain(const options *o, const sphstab_map_plan *mp, const sphstab_map_error *e);
double cli_now(void);

/* render.c: the map in its --format; 0, or 1 after a message. */
int cli_print(const map *m);
/* The CSV as the rows of m's cells are computed (sphstab_map_eval_rows):
 * open (the header into the buffer; 0, or 1 after a message), the rows
 * [iy0, iy1) (sphstab_map_eval_rows' rows: 0, or 1 on a failed write, its
 * errno in err), close. */
typedef struct {
  const map *m;
  sphstab_map_csv *w;
  size_t len; /* of buf */
  int err;    /* errno of a failed write, or 0 */
  char buf[1 << 16];
} cli_csv;
int cli_csv_open(const map *m, cli_csv *c);
int cli_csv_rows(void *ctx, size_t iy0, size_t iy1);
void cli_csv_close(cli_csv *c);

/* report.c: --report; 0, or 1 after a message. */
int cli_report(const options *o);

#endif
