/* plan.c: sphstab-map's map: the options as the library's template and spec, the plan checked and estimated, the cells over threads with progress, failures named by option. */
#define _DEFAULT_SOURCE /* MADV_HUGEPAGE */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"

double cli_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The library's spec of the options' map (its y axis by kind). */
static sphstab_map_spec spec_of(const options *o)
{
  static const sphstab_map_axis y[] = {SPHSTAB_MAP_AXIS_STRAIN,
                                       SPHSTAB_MAP_AXIS_THETA,
                                       SPHSTAB_MAP_AXIS_KERNEL,
                                       SPHSTAB_MAP_AXIS_ZONE_V,
                                       SPHSTAB_MAP_AXIS_K,
                                       SPHSTAB_MAP_AXIS_AS_EPSILON,
                                       SPHSTAB_MAP_AXIS_BACKGROUND_PRESSURE};
  const double *ys[] = {o->strain,  o->theta_range, o->strain,  o->zone_y,
                        o->k_range, o->as_range,    o->pb_range};
  sphstab_map_spec s;
  sphstab_map_spec_init(&s);
  s.x_axis = o->map == MAP_ZONE ? SPHSTAB_MAP_AXIS_ZONE_U : SPHSTAB_MAP_AXIS_H_OVER_DX;
  s.x_lo = o->map == MAP_ZONE ? o->zone_x[0] : o->hdx[0];
  s.x_hi = o->map == MAP_ZONE ? o->zone_x[1] : o->hdx[1];
  s.y_axis = y[o->map];
  s.y_lo = ys[o->map][0];
  s.y_hi = ys[o->map][1];
  s.nx = (size_t)o->cols;
  s.ny = o->map == MAP_KERNEL ? 0 : (size_t)o->rows; /* the kernel table */
  if (o->nplane == 6) {
    memcpy(s.plane_u, o->plane, sizeof s.plane_u);
    memcpy(s.plane_v, o->plane + 3, sizeof s.plane_v);
  }
  if (o->ndir > 0) {
    memset(s.direction, 0, sizeof s.direction);
    memcpy(s.direction, o->direction, o->ndir * sizeof o->direction[0]);
  }
  s.strain = o->at_strain;
  s.cfl = o->cfl;
  s.one_mode = o->theta_pi;
  s.theta[0] = o->theta_pi ? 1.0 : 0.0; /* pi, in units of pi */
  s.h_convention = (sphstab_map_h_convention)(o->map == MAP_ZONE ? HCONV_SPHSTAB : o->h_convention);
  s.what = o->format == FMT_CSV
               ? SPHSTAB_CELL_ALL
               : SPHSTAB_CELL_CRITERION | (o->show != SPHSTAB_MAP_SHOW_CRITERION ? SPHSTAB_CELL_VERDICT : 0U) |
                     (o->show == SPHSTAB_MAP_SHOW_GROWTH ? SPHSTAB_CELL_GROWTH : 0U);
  return s;
}

void cli_explain(const options *o, const sphstab_map_plan *mp, const sphstab_map_error *e)
{
  char h[40], s[40], y[40];
  const char *opt = cli_option_of(o, e->field);
  const char *row = o->map == MAP_THETA                 ? ", theta = "
                    : o->map == MAP_AS_EPSILON          ? ", as_epsilon = "
                    : o->map == MAP_BACKGROUND_PRESSURE ? ", background pressure = "
                                                        : "";
  sphstab_map_point pt;
  if (!e->in_cell && e->field != NULL && strcmp(e->field, "nx") == 0 && e->status == SPHSTAB_EINVAL)
    fprintf(stderr, PROG ": --cols %ld --rows %ld: %ld cells, more than the limit of %d\n", o->cols,
            o->rows, o->cols * o->rows, SPHSTAB_MAP_MAX_CELLS);
  else if (!e->in_cell && opt != NULL && strcmp(opt, "--map") == 0)
    fprintf(stderr, PROG ": --map %s: %s\n", kind_names[o->map], e->reason);
  else if (!e->in_cell)
    cli_fail(opt ? opt : "the map", NULL, e->reason ? e->reason : sphstab_strerror(e->status));
  if (!e->in_cell)
    return;
  sphstab_map_plan_point(mp, e->ix, e->iy, &pt);
  sphstab_format_double(pt.h_over_dx, h, sizeof h);
  sphstab_format_double(pt.strain, s, sizeof s);
  sphstab_format_double(o->map == MAP_THETA ? pt.theta[0] : pt.y, y, sizeof y);
  /* The field and its reason first (as the bindings print the library's
   * messages), then which scene it is. */
  fprintf(stderr, PROG ": %s%s", opt ? opt : "", opt ? ": " : "");
  if (e->reason == NULL)
    fprintf(stderr, "%s", sphstab_strerror(e->status));
  else if (strcmp(e->field, "h") == 0 && o->p.dim == 1) /* in 2D/3D the reason names the bound */
    fprintf(stderr, "h: %s; kernel %s accepts h/dx below %.17g", e->reason,
            sphstab_kernel_name(pt.kernel), sphstab_h_over_dx_limit(pt.kernel));
  else
    fprintf(stderr, "%s: %s", e->field, e->reason);
  fprintf(stderr, " (the scene of kernel %s at h/dx = %s, strain = %s%s%s cannot be analysed)\n",
          sphstab_kernel_name(pt.kernel), h, s, row, *row ? y : "");
}

/* Progress on a terminal's stderr once the map has taken --progress-after
 * seconds, at most five updates a second: done, elapsed, rate, time left. */
typedef struct {
  double start, last, after, finished; /* finished: when the last cell was written */
  size_t offset, total;                /* cells of the plans before this one; of every plan */
  int tty, shown;
} progress;

static void show_progress(void *ctx, size_t done, size_t total)
{
  progress *pg = (progress *)ctx;
  double t, el, rate;
  (void)total;
  if ((done += pg->offset) == pg->total)
    pg->finished = cli_now();
  if (!pg->tty)
    return;
  t = cli_now();
  el = t - pg->start;
  rate = (double)done / el;
  if (el < pg->after || (pg->shown && t - pg->last < 0.2) || done == 0)
    return;
  fprintf(stderr, "\r" PROG ": %3.0f%% of %zu cells, %.1f s, %.3g cells/s, about %.0f s left  ",
          100.0 * (double)done / (double)pg->total, pg->total, el, rate,
          (double)(pg->total - done) / rate);
  pg->last = t;
  pg->shown = 1;
}

/* Plan and check one of the map's plans (without the remedy: as_epsilon,
 * as_epsilon_c and xsph 0); 0, or 1 or 2 after a message. */
static int plan_one(const options *o, int without, sphstab_map_plan **mp)
{
  sphstab_params p = o->p;
  sphstab_map_spec s = spec_of(o);
  sphstab_map_error e;
  p.dx = p.mass = p.rho0 = p.bulk_modulus = p.dt = 1.0; /* the plan sets h, rho0, dt per cell */
  p.h = o->map == MAP_ZONE ? cli_h(o, p.kernel, o->hdx[0]) : 1.0;
  if (without)
    p.as_epsilon = p.as_epsilon_c = p.xsph_epsilon = 0.0;
  if ((*mp = sphstab_map_plan_alloc(&p, &s, &e)) == NULL) {
    cli_explain(o, NULL, &e);
    return e.status == SPHSTAB_ENOMEM ? 1 : 2;
  }
  if (sphstab_map_plan_check(*mp, &e) == SPHSTAB_OK)
    return 0;
  cli_explain(o, *mp, &e);
  return 1;
}

/* A warning naming the cells whose particles have no neighbour within the support. */
static void no_neighbours(const map *m)
{
  size_t i, n = m->nx * m->ny, lonely = 0;
  double top = 0.0;
  for (i = 0; i < n; i++) {
    sphstab_map_point pt;
    if (m->cells[i].shells != 0)
      continue;
    sphstab_map_plan_point(m->plan, i % m->nx, i / m->nx, &pt);
    lonely++;
    top = pt.h_over_dx > top ? pt.h_over_dx : top;
  }
  if (lonely > 0)
    fprintf(stderr,
            PROG ": warning: %zu of %zu cells (h/dx up to %g) have no neighbour within\n"
                 "the kernel's support (kappa h < dx): their particles do not interact, and what\n"
                 "the map shows there says nothing about SPH.\n",
            lonely, n, top);
}

/* Room for n records; with transparent huge pages in 2 MiB pages, since a
 * 10^6-cell map's 96 MB would otherwise take 24,000 page faults (about
 * 0.1 s) as its cells are written. */
static sphstab_map_cell *records(size_t n)
{
  size_t bytes = n * sizeof(sphstab_map_cell);
#ifdef MADV_HUGEPAGE
  size_t huge = (size_t)2 << 20, whole = (bytes + huge - 1) / huge * huge;
  void *p = NULL;
  if (bytes >= huge && posix_memalign(&p, huge, whole) == 0) {
    (void)madvise(p, whole, MADV_HUGEPAGE); /* a hint: without it, small pages */
    return (sphstab_map_cell *)p;
  }
#endif
  return (sphstab_map_cell *)malloc(bytes);
}

int cli_map(const options *o, map *m)
{
  sphstab_map_error e;
  sphstab_map_spec s;
  progress pg = {0.0, 0.0, 0.0, 0.0, 0, 0, 0, 0};
  static cli_csv csv; /* 64 KiB: not on the stack */
  int stream = o->format == FMT_CSV && !o->no_overlap;
  double est = 0.0, est0 = 0.0, t0 = cli_now(), t1, t2;
  long nthr = sysconf(_SC_NPROCESSORS_ONLN);
  int st = SPHSTAB_OK;
  memset(m, 0, sizeof *m);
  m->o = o;
  if ((o->with_remedy && (st = plan_one(o, 1, &m->plan0)) != 0) ||
      (st = plan_one(o, 0, &m->plan)) != 0)
    return st;
  sphstab_map_plan_spec(m->plan, &s);
  m->nx = s.nx;
  m->ny = s.ny;
  /* --threads, or every core (up to 64) for maps of 10^6 cells and more
   * and for maps the library estimates at more than a second on one
   * thread, else one; at most the tasks. */
  if (o->threads > 0) {
    nthr = o->threads;
  } else {
    double one = 0.0, one0 = 0.0;
    sphstab_map_plan_cost(m->plan, 1, &one);
    if (m->plan0 != NULL)
      sphstab_map_plan_cost(m->plan0, 1, &one0);
    nthr = m->nx * m->ny >= 1000000 || one + one0 > 1.0 ? (nthr < 1    ? 1
                                                           : nthr > 64 ? 64
                                                                       : nthr)
                                                        : 1;
  }
  nthr =
      (size_t)nthr > sphstab_map_plan_tasks(m->plan) ? (long)sphstab_map_plan_tasks(m->plan) : nthr;
  sphstab_map_plan_cost(m->plan, (int)nthr, &est);
  if (m->plan0 != NULL)
    sphstab_map_plan_cost(m->plan0, (int)nthr, &est0);
  if ((est += est0) > o->max_time) {
    char when[32];
    snprintf(when, sizeof when,
             est < 120.0      ? "%.2g s"
             : est < 7200.0   ? "%.2g min"
             : est < 172800.0 ? "%.2g h"
                              : "%.2g days",
             est < 120.0      ? est
             : est < 7200.0   ? est / 60.0
             : est < 172800.0 ? est / 3600.0
                              : est / 86400.0);
    fprintf(stderr,
            PROG ": this map would take about %s (%.3g s) by the library's estimate\n"
                 "(sphstab_map_plan_cost: %zu cells, h/dx up to %g, %ld thread%s), more than\n"
                 "--max-time %g s.  Pass --max-time %.0f or more to run it anyway, or ask for\n"
                 "fewer --cols or --rows or a smaller h/dx.\n",
            when, est, m->nx * m->ny, o->map == MAP_ZONE ? o->hdx[0] : o->hdx[1], nthr,
            nthr == 1 ? "" : "s", o->max_time, ceil(est));
    return 2;
  }
  m->cells = records(m->nx * m->ny);
  m->cells0 = m->plan0 != NULL ? records(m->nx * m->ny) : NULL;
  if (m->cells == NULL || (m->plan0 != NULL && m->cells0 == NULL)) {
    fprintf(stderr, PROG ": out of memory for %zu cells\n", m->nx * m->ny);
    return 1;
  }
  t1 = pg.start = cli_now();
  pg.after = o->progress_after;
  pg.tty = isatty(STDERR_FILENO);
  pg.total = m->nx * m->ny * (m->plan0 != NULL ? 2U : 1U);
  if (m->plan0 != NULL) { /* the same cells without the remedy first, by the same calls */
    st = sphstab_map_eval(m->plan0, (int)nthr, m->cells0, m->nx * m->ny, &e, show_progress, &pg);
    pg.offset = m->nx * m->ny;
  }
  /* The CSV's rows are formatted and written by the library's hand-over
   * thread as they are computed (cli_csv_rows), the rest after the map. */
  if (st == SPHSTAB_OK && stream && cli_csv_open(m, &csv) != 0)
    return 1;
  errno = 0; /* see main.c's finish */
  if (st == SPHSTAB_OK)
    st = sphstab_map_eval_rows(m->plan, (int)nthr, m->cells, m->nx * m->ny, &e, show_progress, &pg,
                               stream ? cli_csv_rows : NULL, &csv);
  if (stream)
    cli_csv_close(&csv);
  if (pg.shown)
    fprintf(stderr, "\r%79s\r", "");
  if (stream && st == 1 && csv.err != 0 && e.status == 1) {
    errno = csv.err; /* the writer's (a thread of its own): main.c's finish says it */
    return 0;
  }
  if (st != SPHSTAB_OK) {
    cli_explain(o, m->plan, &e);
    return 1;
  }
  t2 = stream ? pg.finished : cli_now();
  no_neighbours(m);
  if (!stream && cli_print(m) != 0)
    return 1;
  if (o->timing) {
    (void)fflush(stdout); /* the whole run: the output written (a failure: main.c's finish) */
    fprintf(stderr,
            PROG ": %zu cells in %.3f s with %ld thread%s (plan, check and estimate %.3f s, cells "
                 "%.3f s = %.3g us a cell, output %.3f s; estimated %.3g s)\n",
            m->nx * m->ny, cli_now() - o->start, nthr, nthr == 1 ? "" : "s", t1 - t0, t2 - t1,
            1e6 * (t2 - t1) / (double)(m->nx * m->ny), cli_now() - t2, est);
  }
  return 0;
}

void cli_map_free(map *m)
{
  sphstab_map_plan_free(m->plan);
  sphstab_map_plan_free(m->plan0);
  free(m->cells);
  free(m->cells0);
  memset(m, 0, sizeof *m);
}
