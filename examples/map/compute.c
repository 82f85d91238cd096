/* compute.c: stability_map's cells: the grid, one sphstab_cell_eval a cell, threads, progress. */
#define _POSIX_C_SOURCE 200809L
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "map.h"

/*
 * Each h/dx column plans one scene (its shells) and then varies only the
 * stress state (sphstab_scene_set_material and the dt of the CFL number,
 * both O(1)); the kernel map plans one scene per cell.  Every number a cell
 * holds comes from one sphstab_cell_eval call, with a mask of what the
 * chosen output shows.  Every cell is computed before anything is printed,
 * so that a failure never leaves a partial map; large maps are split over
 * threads by column, each thread with its own scenes, and the output is
 * the same whatever the number of threads.
 */

/* Maps with at least this many cells use every core by default. */
#define PARALLEL_CELLS 1000000L

/* Point i of n from lo to hi, with the end points exact and a symmetric
 * range's middle an exact 0; a point within 4 ulps of a 15-digit decimal
 * is that decimal (0.8 + 0.5 is 1.3, not 1.2999999999999998, in the CSV
 * and in the cell: the grid a user asks for in decimals), so that only
 * grids finer than 1e-15 relative keep the interpolated value.  The Python
 * binding's grid (python/sphstab/_maps.py) is the same. */
static double grid_point(double lo, double hi, long i, long n)
{
  char buf[32];
  double t, g, r;
  if (n == 1)
    return lo;
  t = (double)i / (double)(n - 1);
  g = lo * (1.0 - t) + hi * t;
  snprintf(buf, sizeof buf, "%.15g", g);
  r = strtod(buf, NULL);
  return fabs(r - g) <= 4.0 * DBL_EPSILON * fabs(g) ? r : g;
}

int map_plan_grid(options *o)
{
  long i;
  free(o->xs);
  free(o->ys);
  o->xs = (double *)malloc((size_t)o->nx * sizeof *o->xs);
  o->ys = (double *)malloc((size_t)o->ny * sizeof *o->ys);
  if (o->xs == NULL || o->ys == NULL) {
    free(o->xs);
    free(o->ys);
    o->xs = o->ys = NULL;
    return -1;
  }
  for (i = 0; i < o->nx; i++)
    o->xs[i] = grid_point(o->x0, o->x1, i, o->nx);
  for (i = 0; i < o->ny; i++)
    o->ys[i] = grid_point(o->y0, o->y1, i, o->ny);
  return 0;
}

double map_x(const options *o, long ix)
{
  return o->xs != NULL ? o->xs[ix] : grid_point(o->x0, o->x1, ix, o->nx);
}

double map_hdx(const options *o, long ix)
{
  return o->map == MAP_ZONE ? o->zone_hdx : map_x(o, ix);
}

double map_y(const options *o, long iy)
{
  double y = o->ys != NULL ? o->ys[iy] : grid_point(o->y0, o->y1, iy, o->ny);
  return map_y_in_pi(o) ? M_PI * y : y; /* theta/pi = 1 gives M_PI exactly */
}

const sphstab_kernel *map_chosen_kernel(const options *o)
{
  return o->gaussian != NULL ? o->gaussian : sphstab_kernel_get(o->kernel);
}

const sphstab_kernel *map_kernel(const options *o, long iy)
{
  return o->map == MAP_KERNEL ? sphstab_kernel_get((size_t)iy) : map_chosen_kernel(o);
}

double map_strain(const options *o, long iy)
{
  return o->map == MAP_STRAIN ? map_y(o, iy) : o->at_strain;
}

sphstab_params map_params(const options *o, const sphstab_kernel *k, double hdx, double strain,
                          double rho, long iy)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = k;
  p.dim = o->dim;
  p.lattice = o->lattice;
  p.dx = 1.0;
  p.h = hdx;
  p.mass = 1.0;
  p.rho0 = rho * (1.0 - strain);
  p.bulk_modulus = 1.0;
  p.alpha = o->alpha;
  p.epsilon = o->epsilon;
  p.dt = 1.0;
  p.form = o->form;
  p.density = o->density;
  map_scheme_params(o, iy, &p);
  return p;
}

/* What the chosen output needs of sphstab_cell_eval. */
unsigned map_mask(const options *o)
{
  if (o->format == FMT_CSV)
    return SPHSTAB_CELL_ALL;
  return SPHSTAB_CELL_CRITERION | (o->show != SHOW_CRITERION ? SPHSTAB_CELL_VERDICT : 0U) |
         (o->show == SHOW_GROWTH ? SPHSTAB_CELL_GROWTH : 0U);
}

/* The stress state of strain on sc (K = 1) with dt from the CFL number
 * (which needs the state's sound speed first); *c is that sound speed.  On
 * the schemes' maps the row's as_epsilon or background pressure first. */
static int set_state(const options *o, sphstab_scene *sc, double hdx, double strain, double rho,
                     long iy, double *c)
{
  sphstab_params p;
  int st;
  if (map_rows_are_schemes(o)) {
    if ((st = sphstab_scene_get_params(sc, &p)) != SPHSTAB_OK)
      return st;
    map_scheme_params(o, iy, &p);
    if ((st = sphstab_scene_set_params(sc, &p)) != SPHSTAB_OK)
      return st;
  }
  st = sphstab_scene_set_material(sc, rho * (1.0 - strain), 1.0);
  if (st != SPHSTAB_OK || (st = sphstab_scene_get_params(sc, &p)) != SPHSTAB_OK)
    return st;
  *c = sphstab_scene_sound_speed(sc);
  p.dt = o->cfl * hdx / *c;
  return sphstab_scene_set_params(sc, &p);
}

/* One cell from the library's, in the map's units (dx = 1). */
static void convert(const options *o, const sphstab_cell *lc, double hdx, double c,
                    const sphstab_scene *sc, cell *out)
{
  int two_dx;
  out->sign = (signed char)lc->criterion_sign;
  out->crit = lc->criterion;
  out->scene = (signed char)lc->scene_verdict;
  out->growth = lc->rate / c;
  out->dtmax = lc->dt_max * c / hdx;
  out->theta = o->theta_pi ? M_PI : lc->theta[0];
  memcpy(out->thetav, lc->theta, sizeof out->thetav);
  if (o->theta_pi)
    out->thetav[0] = M_PI;
  out->lonely = (signed char)(sphstab_scene_shells(sc) == 0 ? 1 : 0);
  out->lattice = (signed char)sphstab_scene_lattice(sc);
  /* Which unstable: the 2 dx mode (s(pi) > 0 beyond round-off; in 2D/3D the
   * criterion's zone-boundary modes), or another.  The zone and direction
   * maps say only that their mode grows. */
  if (o->map == MAP_ZONE || o->map == MAP_DIRECTION)
    two_dx = 0;
  else
    two_dx = o->map == MAP_THETA ? out->theta == M_PI : o->theta_pi || lc->criterion_sign > 0;
  switch (lc->verdict) {
  case SPHSTAB_CELL_UNSTABLE:
    out->code = (signed char)(two_dx ? CODE_2DX : CODE_OTHER);
    break;
  case SPHSTAB_CELL_UNSTABLE_DT:
    out->code = CODE_DT;
    break;
  case SPHSTAB_CELL_MARGINAL:
    out->code = CODE_MARGINAL;
    break;
  default:
    out->code = CODE_STABLE;
  }
}

/* 1 if the rows of a column share one stress state (the rows are modes). */
static int rows_are_modes(const options *o)
{
  return o->map == MAP_THETA || o->map == MAP_ZONE || o->map == MAP_DIRECTION;
}

/* A task is a strain or theta column (all rows of one h/dx; a zone map's
 * columns share its one h/dx) or, for the kernel map, one cell.  Task t
 * writes only its own cells. */
long map_task_count(const options *o) { return o->map == MAP_KERNEL ? o->nx * o->ny : o->nx; }

/* Rows iy0..iy1-1 of column ix of the map of o, into the cells or, for the
 * half without the remedy of --with-remedy, into their fields of it. */
static int run_half(const options *o, long ix, long iy0, long iy1, int without, cell *cells,
                    task_result *res)
{
  double hdx = map_hdx(o, ix), rho, c = 0.0;
  sphstab_params p = map_params(o, map_kernel(o, iy0), hdx, 0.0, 1.0, iy0);
  unsigned what = map_mask(o);
  sphstab_scene *sc;
  int st = SPHSTAB_OK, one = map_one_mode(o);
  long iy;

  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL)
    return res->status = st;
  rho = sphstab_scene_density(sc);
  if (rows_are_modes(o))
    st = set_state(o, sc, hdx, o->at_strain, rho, iy0, &c);
  for (iy = iy0; iy < iy1 && st == SPHSTAB_OK; iy++) {
    sphstab_cell lc;
    double theta[3];
    res->iy = iy;
    if (!rows_are_modes(o) &&
        (st = set_state(o, sc, hdx, map_strain(o, iy), rho, iy, &c)) != SPHSTAB_OK)
      break;
    if (one)
      map_mode(o, ix, iy, theta);
    st = sphstab_cell_eval(sc, one ? theta : NULL, what, &lc);
    if (st == SPHSTAB_OK && without) {
      cell tmp, *out = &cells[iy * o->nx + ix];
      convert(o, &lc, hdx, c, sc, &tmp);
      out->code0 = tmp.code;
      out->scene0 = tmp.scene;
      out->growth0 = tmp.growth;
      out->dtmax0 = tmp.dtmax;
    } else if (st == SPHSTAB_OK) {
      convert(o, &lc, hdx, c, sc, &cells[iy * o->nx + ix]);
    }
  }
  sphstab_scene_free(sc);
  return res->status = st;
}

static int run_task(const options *o, long t, cell *cells, task_result *res)
{
  long ix = o->map == MAP_KERNEL ? t % o->nx : t;
  long iy0 = o->map == MAP_KERNEL ? t / o->nx : 0;
  long iy1 = o->map == MAP_KERNEL ? iy0 + 1 : o->ny;
  res->ix = ix;
  res->iy = iy0;
  if (o->with_remedy) {
    /* The same cells without the remedy first, by the same calls. */
    options o0 = map_without_remedy(o);
    if (run_half(&o0, ix, iy0, iy1, 1, cells, res) != SPHSTAB_OK)
      return res->status;
  }
  return run_half(o, ix, iy0, iy1, 0, cells, res);
}

double map_now(void)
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
  t = map_now();
  if (t - pg->start >= pg->after && (!pg->shown || t - pg->last > 0.2)) {
    fprintf(stderr, "\rstability_map: %3.0f%% of %ld cells",
            100.0 * (double)done / (double)pg->total, pg->total);
    pg->last = t;
    pg->shown = 1;
  }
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
  long t, n = map_task_count(w->o);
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

/* The threads a map will use: --threads, or every core for large maps;
 * never more than there are tasks. */
long map_threads(const options *o)
{
  long n = sysconf(_SC_NPROCESSORS_ONLN), ntask = map_task_count(o), nthr;
  n = n < 1 ? 1 : n > MAX_THREADS ? MAX_THREADS : n;
  nthr = o->threads > 0 ? o->threads : (o->nx * o->ny >= PARALLEL_CELLS ? n : 1);
  return nthr > ntask ? ntask : nthr;
}

/* Run the workers; tasks are dealt round-robin (neighbouring columns cost
 * about the same); workers that could not be started run here, serially. */
static void run_workers(worker *w, long nthr, progress *pg)
{
  pthread_t tid[MAX_THREADS];
  long i, started = 0, done, finished = 0;
  if (nthr == 1) {
    long t, n = map_task_count(w[0].o);
    for (t = 0; t < n; t++) {
      if (run_task(w[0].o, t, w[0].cells, &w[0].res) != SPHSTAB_OK)
        break;
      progress_report(pg, (t + 1) * w[0].cells_per_task);
    }
    return;
  }
  for (i = 0; i < nthr; i++) {
    if (pthread_create(&tid[i], NULL, work, &w[i]) != 0)
      break;
    started++;
  }
  for (i = started; i < nthr; i++)
    work(&w[i]);
  while (pg->tty && finished < started) {
    struct timespec ts = {0, 100000000L};
    nanosleep(&ts, NULL);
    pthread_mutex_lock(&pg->lock);
    done = pg->done;
    finished = pg->finished;
    pthread_mutex_unlock(&pg->lock);
    progress_report(pg, done);
  }
  for (i = 0; i < started; i++)
    pthread_join(tid[i], NULL);
}

int map_compute(const options *o, cell *cells, task_result *res, long *threads_used)
{
  long nthr = map_threads(o), i;
  worker w[MAX_THREADS];
  progress pg;

  *threads_used = nthr;
  pthread_mutex_init(&pg.lock, NULL);
  pg.done = pg.finished = 0;
  pg.total = o->nx * o->ny;
  pg.start = pg.last = map_now();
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
  run_workers(w, nthr, &pg);
  if (pg.shown)
    fprintf(stderr, "\r%*s\r", 40, "");
  pthread_mutex_destroy(&pg.lock);
  /* The lowest failing task is reported, so that the message does not
   * depend on the thread count either. */
  res->status = SPHSTAB_OK;
  for (i = 0; i < nthr; i++) {
    long ti, tr;
    if (w[i].res.status == SPHSTAB_OK)
      continue;
    ti = o->map == MAP_KERNEL ? w[i].res.iy * o->nx + w[i].res.ix : w[i].res.ix;
    tr = o->map == MAP_KERNEL ? res->iy * o->nx + res->ix : res->ix;
    if (res->status == SPHSTAB_OK || ti < tr)
      *res = w[i].res;
  }
  return res->status;
}
