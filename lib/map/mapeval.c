/* mapeval.c: a map's cells over threads: one scene per task, the state set only where it changes, one sphstab_cell_eval a cell; finished rows handed over in order while the rest compute. */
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
 *
 * With rows (sphstab_map_eval_rows) the map is also split in blocks of
 * rows (plan_blocks), each part walking its tasks block by block, and one
 * more part, the hand-over, calls rows on each run of finished blocks in
 * order while the rest compute.  A part's tasks keep their scenes between
 * their blocks, so that each cell is computed on the scene it would have
 * had (the same bits); the first failure is the lowest failing task, as
 * without blocks, since a part meets its tasks' failures in any order
 * and keeps the lowest.  The hand-over is the last part, so that a part
 * whose thread cannot be created (sphstab__parallel runs it on the
 * caller's thread, after the caller's own part) never waits for it: the
 * computing parts never wait for the hand-over, only the hand-over for
 * them.
 */

/* A task's scene and the values it was last set to. */
typedef struct {
  sphstab_scene *sc;
  const sphstab_kernel *kernel;
  double h, as_epsilon, pb, rho, c;
  double strain, cfl, dt; /* the point's state and time step; valid when state is 1 */
  int state;
} task_scene;

typedef struct {
  const sphstab_map_plan *mp;
  sphstab_map_cell *cells;
  size_t ntask, total;
  int parts;
  pthread_mutex_t lock; /* guards done, stop, left, cancel, running and the progress call */
  pthread_cond_t ready; /* a block of rows finished, or a part stopped */
  size_t done, stop;    /* cells done; the lowest failing task (SIZE_MAX: none) */
  void (*progress)(void *ctx, size_t done, size_t total);
  void *ctx;
  int (*rows)(void *rows_ctx, size_t iy0, size_t iy1); /* NULL: no rows handed over */
  void *rows_ctx;
  size_t rows_per, nb; /* rows per block of rows (the last may be shorter) and blocks */
  size_t *left;        /* per block: its cells not yet written, or NULL without rows */
  task_scene *kept;    /* per task: its scene between blocks, or NULL (one scene at a time) */
  int cancel, running; /* rows' nonzero status (0: none); compute parts not yet done */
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

/* Rows iy0..iy1-1 of column ix on the task's scene *ts (left as it is, for
 * the next rows of the column); 0 or a status in *e. */
static int run_rows(run *r, task_scene *ts, size_t ix, size_t iy0, size_t iy1, sphstab_map_error *e)
{
  const sphstab_map_plan *mp = r->mp;
  size_t iy;
  int one = sphstab__map_one_mode(mp), st = SPHSTAB_OK;
  for (iy = iy0; iy < iy1; iy++) {
    sphstab_map_point pt;
    sphstab_params p;
    sphstab_cell lc;
    sphstab_map_cell rec, *out = &rec;
    sphstab_map_plan_point(mp, ix, iy, &pt);
    p = sphstab__map_cell_params(mp, &pt);
    if ((st = set_cell(r, ts, &pt, &p, ix, iy, e)) != SPHSTAB_OK)
      break;
    if ((st = sphstab_cell_eval(ts->sc, one ? pt.theta : NULL, mp->spec.what, &lc)) != SPHSTAB_OK) {
      cell_fail(e, st, NULL, ix, iy);
      break;
    }
    /* The record built whole, its padding (after boundary_grows) zeroed,
     * then copied: the same bytes for any number of threads. */
    memset(&rec, 0, sizeof rec);
    out->computed = lc.computed;
    out->verdict = lc.verdict;
    out->scene_verdict = lc.scene_verdict;
    out->criterion_sign = lc.criterion_sign;
    out->criterion = lc.criterion;
    out->dt_max = lc.dt_max;
    memcpy(out->theta, lc.theta, sizeof out->theta);
    out->rate = lc.rate;
    out->growth = lc.rate * mp->scene.dx / ts->c;
    out->dt_max_cfl = lc.dt_max * ts->c / ts->h;
    out->sound_speed = ts->c;
    out->shells = sphstab_scene_shells(ts->sc);
    out->boundary_grows = lc.boundary_grows;
    memcpy(&r->cells[iy * mp->spec.nx + ix], &rec, sizeof rec);
  }
  return st;
}

/* Rows iy0..iy1-1 written (under the lock): the blocks they complete
 * signalled to the hand-over. */
static void rows_written(run *r, size_t iy0, size_t iy1)
{
  size_t y = iy0, b, end;
  for (; r->left != NULL && y < iy1; y = end) {
    b = y / r->rows_per;
    end = (b + 1) * r->rows_per < iy1 ? (b + 1) * r->rows_per : iy1;
    if ((r->left[b] -= end - y) == 0)
      pthread_cond_broadcast(&r->ready);
  }
}

/* The hand-over part: r->rows on each run of finished blocks of rows, in
 * order, until every row is handed over, a cell failed or rows asked to
 * stop (its status in r->cancel). */
static void hand_over(run *r)
{
  size_t b = 0, e, ny = r->mp->spec.ny;
  int st;
  pthread_mutex_lock(&r->lock);
  while (b < r->nb && r->cancel == 0 && r->stop == SIZE_MAX) {
    for (e = b; e < r->nb && r->left[e] == 0; e++)
      ;
    if (e == b) {
      if (r->running == 0)
        break; /* not reached: the parts write every cell unless one fails */
      pthread_cond_wait(&r->ready, &r->lock);
      continue;
    }
    pthread_mutex_unlock(&r->lock);
    st = r->rows(r->rows_ctx, b * r->rows_per, e * r->rows_per < ny ? e * r->rows_per : ny);
    pthread_mutex_lock(&r->lock);
    if (st != 0)
      r->cancel = st;
    b = e;
  }
  pthread_mutex_unlock(&r->lock);
}

/* Part `part` of the threads: tasks part, part + parts, ..., block by
 * block of rows when the tasks keep their scenes (r->kept), else each
 * task whole; skips the tasks after the first failure known (a task's
 * later blocks after its own) and stops when rows asked to.  Part
 * r->parts, when rows are handed over, is the hand-over. */
static void run_part(void *arg, size_t lo, size_t hi, int part)
{
  run *r = (run *)arg;
  size_t pass, npass = r->kept != NULL ? r->nb : 1, t, stop = SIZE_MAX;
  int cancel = 0;
  (void)lo;
  (void)hi;
  if (part == r->parts) {
    hand_over(r);
    return;
  }
  r->failed[part] = SIZE_MAX;
  for (pass = 0; pass < npass && cancel == 0; pass++) {
    for (t = (size_t)part; t < r->ntask && t <= stop && cancel == 0; t += (size_t)r->parts) {
      task_scene one, *ts = r->kept != NULL ? &r->kept[t] : &one;
      sphstab_map_error e;
      size_t ix, iy0, iy1;
      int st;
      if (t == r->failed[part])
        continue;
      sphstab__map_task(r->mp, t, &ix, &iy0, &iy1);
      if (r->kept != NULL) {
        iy0 = pass * r->rows_per > iy0 ? pass * r->rows_per : iy0;
        iy1 = (pass + 1) * r->rows_per < iy1 ? (pass + 1) * r->rows_per : iy1;
      } else {
        memset(&one, 0, sizeof one);
      }
      st = run_rows(r, ts, ix, iy0, iy1, &e);
      if (r->kept == NULL || st != SPHSTAB_OK || iy1 == r->mp->spec.ny) {
        sphstab_scene_free(ts->sc); /* the task's last rows */
        ts->sc = NULL;
      }
      pthread_mutex_lock(&r->lock);
      if (st != SPHSTAB_OK) {
        if (t < r->failed[part]) { /* a part meets its tasks' failures in any order */
          r->failed[part] = t;
          r->err[part] = e;
        }
        r->stop = t < r->stop ? t : r->stop;
        pthread_cond_broadcast(&r->ready);
      } else {
        r->done += iy1 - iy0;
        rows_written(r, iy0, iy1);
        if (r->progress != NULL)
          r->progress(r->ctx, r->done, r->total);
      }
      stop = r->stop;
      cancel = r->cancel;
      pthread_mutex_unlock(&r->lock);
    }
  }
  pthread_mutex_lock(&r->lock);
  r->running--;
  pthread_cond_broadcast(&r->ready);
  pthread_mutex_unlock(&r->lock);
}

/* 1 if the columns of mp repeat each other's geometries: an x axis that
 * does not change it, and more than one column. */
static int columns_repeat(const sphstab_map_plan *mp)
{
  int x = (int)mp->spec.x_axis;
  return !mp->cell_tasks && x != SPHSTAB_MAP_AXIS_H_OVER_DX && x != SPHSTAB_MAP_AXIS_KERNEL &&
         mp->spec.nx > 1;
}

/* The blocks of rows that r hands over: a row a block when a task is a
 * cell (the tasks go row by row); ROW_BLOCKS blocks when the columns'
 * cells are single modes, each task keeping its scene between its blocks
 * (such a scene plans no search grid, so a scene per column costs little
 * memory); one block (the whole map) when every cell searches, since a
 * column's scene then holds its search grid and a cell's search costs far
 * more than its output.  Without rows: one block, no scene kept.  0, or
 * ENOMEM. */
#define ROW_BLOCKS 64
static int plan_blocks(run *r)
{
  const sphstab_map_plan *mp = r->mp;
  size_t ny = mp->spec.ny, b;
  r->rows_per = ny;
  if (r->rows != NULL && mp->cell_tasks)
    r->rows_per = 1;
  else if (r->rows != NULL && sphstab__map_one_mode(mp) && ny > 1)
    r->rows_per = (ny + ROW_BLOCKS - 1) / ROW_BLOCKS;
  r->nb = (ny + r->rows_per - 1) / r->rows_per;
  if (r->rows == NULL)
    return SPHSTAB_OK;
  if ((r->left = (size_t *)malloc(r->nb * sizeof *r->left)) == NULL)
    return SPHSTAB_ENOMEM;
  for (b = 0; b < r->nb; b++)
    r->left[b] = mp->spec.nx * ((b + 1) * r->rows_per < ny ? r->rows_per : ny - b * r->rows_per);
  if (!mp->cell_tasks && r->nb > 1 &&
      (r->kept = (task_scene *)calloc(r->ntask, sizeof *r->kept)) == NULL)
    return SPHSTAB_ENOMEM;
  return SPHSTAB_OK;
}

/* The map of sphstab_map_eval_rows (rows NULL: of sphstab_map_eval), with
 * reuse as sphstab__map_eval_reuse. */
static int evaluate(const sphstab_map_plan *mp, int threads, sphstab_map_cell *cells, size_t count,
                    sphstab_map_error *error,
                    void (*progress)(void *ctx, size_t done, size_t total), void *ctx,
                    int (*rows)(void *rows_ctx, size_t iy0, size_t iy1), void *rows_ctx, int reuse,
                    size_t *planned)
{
  run r;
  size_t iy, t;
  int p, best = -1, st;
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
  if (rows != NULL && r.parts == SPHSTAB__MAX_THREADS)
    r.parts--; /* room for the hand-over's thread */
  r.running = r.parts;
  r.stop = SIZE_MAX;
  r.progress = progress;
  r.ctx = ctx;
  r.rows = rows;
  r.rows_ctx = rows_ctx;
  st = plan_blocks(&r);
  if (st == SPHSTAB_OK && reuse && columns_repeat(mp) &&
      (r.models = (sphstab_scene **)calloc(mp->spec.ny, sizeof *r.models)) == NULL)
    st = SPHSTAB_ENOMEM;
  if (st != SPHSTAB_OK) {
    free(r.left);
    free(r.kept);
    if (error != NULL)
      error->status = st;
    return st;
  }
  pthread_mutex_init(&r.lock, NULL);
  pthread_cond_init(&r.ready, NULL);
  /* One item per part: run_part deals the tasks itself. */
  p = r.parts + (rows != NULL);
  sphstab__parallel(p, (size_t)p, 1, run_part, &r);
  pthread_cond_destroy(&r.ready);
  pthread_mutex_destroy(&r.lock);
  for (t = 0; r.kept != NULL && t < r.ntask; t++)
    sphstab_scene_free(r.kept[t].sc); /* the tasks stopped before their last block */
  for (iy = 0; r.models != NULL && iy < mp->spec.ny; iy++)
    sphstab_scene_free(r.models[iy]);
  free(r.models);
  free(r.kept);
  free(r.left);
  if (planned != NULL)
    *planned = r.planned;
  if (r.cancel != 0) {
    if (error != NULL)
      error->status = r.cancel;
    return r.cancel;
  }
  for (p = 0; p < r.parts; p++)
    if (r.failed[p] != SIZE_MAX && (best < 0 || r.failed[p] < r.failed[best]))
      best = p;
  if (best < 0)
    return SPHSTAB_OK;
  if (error != NULL)
    *error = r.err[best];
  return r.err[best].status;
}

int sphstab_map_eval(const sphstab_map_plan *mp, int threads, sphstab_map_cell *cells, size_t count,
                     sphstab_map_error *error,
                     void (*progress)(void *ctx, size_t done, size_t total), void *ctx)
{
  return evaluate(mp, threads, cells, count, error, progress, ctx, NULL, NULL, 1, NULL);
}

int sphstab_map_eval_rows(const sphstab_map_plan *mp, int threads, sphstab_map_cell *cells,
                          size_t count, sphstab_map_error *error,
                          void (*progress)(void *ctx, size_t done, size_t total), void *ctx,
                          int (*rows)(void *rows_ctx, size_t iy0, size_t iy1), void *rows_ctx)
{
  return evaluate(mp, threads, cells, count, error, progress, ctx, rows, rows_ctx, 1, NULL);
}

int sphstab__map_eval_reuse(const sphstab_map_plan *mp, int threads, sphstab_map_cell *cells,
                            size_t count, sphstab_map_error *error,
                            void (*progress)(void *ctx, size_t done, size_t total), void *ctx,
                            int reuse, size_t *planned)
{
  return evaluate(mp, threads, cells, count, error, progress, ctx, NULL, NULL, reuse, planned);
}
