/* mapeval.c: a map's cells over threads: one scene per task, the state set only where it changes, one sphstab_cell_eval a cell. */
#include <stdint.h>
#include <stdlib.h>

#include "core/array.h"
#include "core/parallel.h"
#include "map/mapplan.h"
#include "plan/scene.h"

/*
 * A task (a column, or a cell of an h/dx by kernel map) plans its scene
 * once and walks its rows; between rows it re-plans only what changed:
 * the scheme's fields (sphstab_scene_set_params), the state and dt (the
 * plan's O(1) updates, plan/scene.h); a new h or kernel plans a
 * new scene.  Every number of a record comes from the cell's
 * sphstab_cell_eval, so the map states no rule of its own.  The tasks are
 * dealt round-robin (neighbouring columns cost about the same, and cost
 * grows along h/dx), each thread writing only its own tasks' cells: the
 * records do not depend on the number of threads.
 *
 * When the columns repeat each other's geometries (an x axis that does
 * not change it: strain, as_epsilon, background pressure, time step), a
 * scene's geometry is a function of its row, so the first task to plan
 * the geometry of a row keeps it as that row's model, and every other
 * task's scene of that row refers to the model's neighbour table and zone
 * grid (read-only, plan/scene.h's sphstab__scene_alloc_shared) instead of
 * planning them again: one plan per geometry, as the same table gives the
 * same bits.  The models live until the map is done.
 */

typedef struct {
  const sphstab_map_plan *mp;
  sphstab_map_cell *cells;
  size_t ntask, total;
  int parts;
  pthread_mutex_t lock; /* guards done, stop and the progress call */
  size_t done, stop;    /* cells done; the lowest failing task (SIZE_MAX: none) */
  void (*progress)(void *ctx, size_t done, size_t total);
  void *ctx;
  size_t failed[SPHSTAB__MAX_THREADS]; /* per part: its first failing task, or SIZE_MAX */
  sphstab_map_error err[SPHSTAB__MAX_THREADS];
  sphstab_scene **models; /* per row: the planned geometry the columns share (under lock), or NULL
                             when the columns do not repeat their geometries */
  size_t planned;         /* geometries planned (scenes with a table of their own; under lock) */
} run;

/* The failure of cell (ix, iy) at a step that sets field; returns status. */
static int cell_fail(sphstab_map_error *e, int status, const char *field, size_t ix, size_t iy)
{
  e->status = status;
  e->field = field;
  e->reason = NULL;
  e->in_cell = 1;
  e->ix = ix;
  e->iy = iy;
  return status;
}

/* The scene of p failed to plan: the check's field and reason, or h. */
static int plan_fail(sphstab_map_error *e, int status, const sphstab_params *p, size_t ix,
                     size_t iy)
{
  const char *field = NULL, *reason = NULL;
  cell_fail(e, status, "h", ix, iy);
  if (sphstab_params_check_field(p, &field, &reason) != SPHSTAB_OK) {
    e->field = field;
    e->reason = reason;
  }
  return status;
}

/* A task's scene and the values it was last set to. */
typedef struct {
  sphstab_scene *sc;
  const sphstab_kernel *kernel;
  double h, as_epsilon, pb, rho, c;
  double strain, cfl, dt; /* the point's state and time step; valid when state is 1 */
  int state;
} task_scene;

/* 1 if sc has a neighbour table (its own or shared). */
static int has_table(const sphstab_scene *sc) { return sphstab__scene_shares(sc, sc); }

/* A scene of p for row iy: on row iy's model's geometry when r keeps
 * models (planning the model when it is the row's first), else planned
 * alone; NULL and the status in *st on failure. */
static sphstab_scene *scene_for(run *r, const sphstab_params *p, size_t iy, int *st)
{
  sphstab_scene *sc;
  if (r->models == NULL) {
    sc = sphstab_scene_alloc(p, st);
    pthread_mutex_lock(&r->lock);
    r->planned += (size_t)(sc != NULL && has_table(sc));
    pthread_mutex_unlock(&r->lock);
    return sc;
  }
  /* Under the lock, so that two threads never plan one row's geometry
   * twice: the table's plan is milliseconds (the zone grid, the dear
   * part, is planned outside it, by the first search). */
  pthread_mutex_lock(&r->lock);
  if (r->models[iy] == NULL && (r->models[iy] = sphstab_scene_alloc(p, st)) != NULL)
    r->planned += (size_t)has_table(r->models[iy]);
  sc = r->models[iy] != NULL ? sphstab__scene_alloc_shared(p, r->models[iy], st) : NULL;
  if (sc != NULL && has_table(sc) && !sphstab__scene_shares(sc, r->models[iy]))
    r->planned++; /* another geometry than the model's (an x axis of as_epsilon from 0) */
  pthread_mutex_unlock(&r->lock);
  return sc;
}

/* Bring ts to the scene of point pt (parameters p); 0 or a status in *e. */
static int set_cell(run *r, task_scene *ts, const sphstab_map_point *pt, const sphstab_params *p,
                    size_t ix, size_t iy, sphstab_map_error *e)
{
  const sphstab_map_plan *mp = r->mp;
  sphstab_params q;
  int st;
  if (ts->sc == NULL || p->kernel != ts->kernel || p->h != ts->h) {
    sphstab_scene_free(ts->sc);
    if ((ts->sc = scene_for(r, p, iy, &st)) == NULL)
      return plan_fail(e, st, p, ix, iy);
    ts->kernel = p->kernel;
    ts->h = p->h;
    ts->as_epsilon = p->as_epsilon;
    ts->pb = p->background_pressure;
    ts->rho = sphstab_scene_density(ts->sc);
    ts->state = 0;
  } else if (p->as_epsilon != ts->as_epsilon || p->background_pressure != ts->pb) {
    sphstab_scene_get_params(ts->sc, &q);
    q.as_epsilon = p->as_epsilon;
    q.background_pressure = p->background_pressure;
    if ((st = sphstab_scene_set_params(ts->sc, &q)) != SPHSTAB_OK)
      return cell_fail(
          e, st, p->as_epsilon != ts->as_epsilon ? "as_epsilon" : "background_pressure", ix, iy);
    ts->as_epsilon = p->as_epsilon;
    ts->pb = p->background_pressure;
    ts->state = 0;
  }
  if (ts->state && pt->strain == ts->strain && pt->cfl == ts->cfl && pt->dt == ts->dt)
    return SPHSTAB_OK;
  /* The state and dt alone, O(1) each: no re-validation of the other
   * fields, no copy of the parameters (the scene a set_params with the
   * new rho0 and dt would give, bit for bit). */
  st = sphstab__set_material(ts->sc, ts->rho * (1.0 - pt->strain), mp->scene.bulk_modulus);
  if (st != SPHSTAB_OK)
    return cell_fail(e, st, "rho0", ix, iy);
  ts->c = sphstab_scene_sound_speed(ts->sc);
  if (pt->cfl > 0.0 || ts->sc->p.dt != pt->dt) {
    double dt = pt->cfl > 0.0 ? pt->cfl * p->h / ts->c : pt->dt;
    if ((st = sphstab__set_dt(ts->sc, dt)) != SPHSTAB_OK)
      return cell_fail(e, st, "dt", ix, iy);
  }
  ts->strain = pt->strain;
  ts->cfl = pt->cfl;
  ts->dt = pt->dt;
  ts->state = 1;
  return SPHSTAB_OK;
}

/* The cells of task t; 0 or a status in *e. */
static int run_task(run *r, size_t t, sphstab_map_error *e)
{
  const sphstab_map_plan *mp = r->mp;
  sphstab_map_cell *cells = r->cells;
  task_scene ts;
  size_t ix, iy, iy0, iy1;
  int one = sphstab__map_one_mode(mp), st = SPHSTAB_OK;
  memset(&ts, 0, sizeof ts);
  sphstab__map_task(mp, t, &ix, &iy0, &iy1);
  for (iy = iy0; iy < iy1; iy++) {
    sphstab_map_point pt;
    sphstab_params p;
    sphstab_cell lc;
    sphstab_map_cell *out = &cells[iy * mp->spec.nx + ix];
    sphstab_map_plan_point(mp, ix, iy, &pt);
    p = sphstab__map_cell_params(mp, &pt);
    if ((st = set_cell(r, &ts, &pt, &p, ix, iy, e)) != SPHSTAB_OK)
      break;
    if ((st = sphstab_cell_eval(ts.sc, one ? pt.theta : NULL, mp->spec.what, &lc)) != SPHSTAB_OK) {
      cell_fail(e, st, NULL, ix, iy);
      break;
    }
    out->computed = lc.computed;
    out->verdict = lc.verdict;
    out->scene_verdict = lc.scene_verdict;
    out->criterion_sign = lc.criterion_sign;
    out->criterion = lc.criterion;
    out->dt_max = lc.dt_max;
    memcpy(out->theta, lc.theta, sizeof out->theta);
    out->rate = lc.rate;
    out->growth = lc.rate * mp->scene.dx / ts.c;
    out->dt_max_cfl = lc.dt_max * ts.c / ts.h;
    out->sound_speed = ts.c;
    out->shells = sphstab_scene_shells(ts.sc);
  }
  sphstab_scene_free(ts.sc);
  return st;
}

/* Part `part` of the threads: tasks part, part + parts, ...; stops at its
 * first failure, or once another part failed at an earlier task. */
static void run_part(void *arg, size_t lo, size_t hi, int part)
{
  run *r = (run *)arg;
  size_t t, iy0, iy1, ix;
  (void)lo;
  (void)hi;
  r->failed[part] = SIZE_MAX;
  for (t = (size_t)part; t < r->ntask; t += (size_t)r->parts) {
    int later;
    pthread_mutex_lock(&r->lock);
    later = t > r->stop;
    pthread_mutex_unlock(&r->lock);
    if (later)
      return;
    if (run_task(r, t, &r->err[part]) != SPHSTAB_OK) {
      r->failed[part] = t;
      pthread_mutex_lock(&r->lock);
      r->stop = t < r->stop ? t : r->stop;
      pthread_mutex_unlock(&r->lock);
      return;
    }
    sphstab__map_task(r->mp, t, &ix, &iy0, &iy1);
    pthread_mutex_lock(&r->lock);
    r->done += iy1 - iy0;
    if (r->progress != NULL)
      r->progress(r->ctx, r->done, r->total);
    pthread_mutex_unlock(&r->lock);
  }
}

int sphstab_map_eval(const sphstab_map_plan *mp, int threads, sphstab_map_cell *cells, size_t count,
                     sphstab_map_error *error,
                     void (*progress)(void *ctx, size_t done, size_t total), void *ctx)
{
  return sphstab__map_eval_reuse(mp, threads, cells, count, error, progress, ctx, 1, NULL);
}

/* 1 if the columns of mp repeat each other's geometries: an x axis that
 * does not change it, and more than one column. */
static int columns_repeat(const sphstab_map_plan *mp)
{
  int x = (int)mp->spec.x_axis;
  return !mp->cell_tasks && x != SPHSTAB_MAP_AXIS_H_OVER_DX && x != SPHSTAB_MAP_AXIS_KERNEL &&
         mp->spec.nx > 1;
}

int sphstab__map_eval_reuse(const sphstab_map_plan *mp, int threads, sphstab_map_cell *cells,
                            size_t count, sphstab_map_error *error,
                            void (*progress)(void *ctx, size_t done, size_t total), void *ctx,
                            int reuse, size_t *planned)
{
  run r;
  size_t iy;
  int p, best = -1;
  if (error != NULL) {
    memset(error, 0, sizeof *error);
    error->status = SPHSTAB_OK;
  }
  if (mp == NULL || cells == NULL || !sphstab__count_ok(count, sizeof *cells) ||
      count < mp->spec.nx * mp->spec.ny) {
    if (error != NULL)
      error->status = SPHSTAB_EINVAL;
    return SPHSTAB_EINVAL;
  }
  if (threads < 0) {
    if (error != NULL)
      error->status = SPHSTAB_EDOM;
    return SPHSTAB_EDOM;
  }
  memset(&r, 0, sizeof r);
  r.mp = mp;
  r.cells = cells;
  r.ntask = sphstab_map_plan_tasks(mp);
  r.total = mp->spec.nx * mp->spec.ny;
  r.parts = sphstab__map_threads(threads, r.ntask);
  r.stop = SIZE_MAX;
  r.progress = progress;
  r.ctx = ctx;
  if (reuse && columns_repeat(mp) &&
      (r.models = (sphstab_scene **)calloc(mp->spec.ny, sizeof *r.models)) == NULL) {
    if (error != NULL)
      error->status = SPHSTAB_ENOMEM;
    return SPHSTAB_ENOMEM;
  }
  pthread_mutex_init(&r.lock, NULL);
  /* One item per part: run_part deals the tasks itself. */
  sphstab__parallel(r.parts, (size_t)r.parts, 1, run_part, &r);
  pthread_mutex_destroy(&r.lock);
  for (iy = 0; r.models != NULL && iy < mp->spec.ny; iy++)
    sphstab_scene_free(r.models[iy]);
  free(r.models);
  if (planned != NULL)
    *planned = r.planned;
  for (p = 0; p < r.parts; p++)
    if (r.failed[p] != SIZE_MAX && (best < 0 || r.failed[p] < r.failed[best]))
      best = p;
  if (best < 0)
    return SPHSTAB_OK;
  if (error != NULL)
    *error = r.err[best];
  return r.err[best].status;
}
