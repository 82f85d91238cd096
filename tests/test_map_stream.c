/* test_map_stream.c: sphstab_map_eval_rows against sphstab_map_eval: the same records, the rows handed over in order once written, a stop asked by rows, a failing cell. */
#define _POSIX_C_SOURCE 200809L
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sphstab.h"

/*
 * Each map is evaluated by sphstab_map_eval (the reference) and by
 * sphstab_map_eval_rows on 1 to 3 threads; the records must be the same
 * bytes (the library's own arithmetic on the same scenes: no tolerance).
 * The rows callback checks, when it is called, that its range starts
 * where the last ended, that no call overlaps another, and that every
 * cell of the range is final: the test compares the records there and
 * then with the reference.  The maps: a theta map (single modes, blocks
 * of rows with a scene kept per column), a strain map (every mode: one
 * block), an h/dx x kernel map (a task a cell: a row a block) and a 2D
 * zone map.
 */

typedef struct {
  const sphstab_map_cell *ref, *cells;
  size_t nx, ny, next, calls, bad, stop_at;
  int inside, overlap, stop_with;
  pthread_mutex_t lock;
} watch;

static int on_rows(void *ctx, size_t iy0, size_t iy1)
{
  watch *w = (watch *)ctx;
  pthread_mutex_lock(&w->lock);
  w->overlap += w->inside;
  w->inside = 1;
  pthread_mutex_unlock(&w->lock);
  if (iy0 != w->next || iy1 <= iy0 || iy1 > w->ny ||
      memcmp(w->cells + iy0 * w->nx, w->ref + iy0 * w->nx,
             (iy1 - iy0) * w->nx * sizeof *w->cells) != 0)
    w->bad++;
  w->next = iy1;
  w->calls++;
  pthread_mutex_lock(&w->lock);
  w->inside = 0;
  pthread_mutex_unlock(&w->lock);
  return w->calls == w->stop_at ? w->stop_with : 0;
}

/* A watch over the map of ref's nx x ny records, written into cells. */
static void watch_start(watch *w, const sphstab_map_cell *ref, const sphstab_map_cell *cells,
                        size_t nx, size_t ny)
{
  memset(w, 0, sizeof *w);
  pthread_mutex_init(&w->lock, NULL);
  w->ref = ref;
  w->cells = cells;
  w->nx = nx;
  w->ny = ny;
}

/* progress counts its calls; it may run beside rows. */
static void on_progress(void *ctx, size_t done, size_t total)
{
  size_t *n = (size_t *)ctx;
  (void)done;
  (void)total;
  ++*n;
}

static sphstab_map_plan *plan(int dim, sphstab_map_axis x, sphstab_map_axis y, size_t nx, size_t ny)
{
  sphstab_params p;
  sphstab_map_spec s;
  sphstab_params_init(&p);
  p.dim = dim;
  if (dim == 2)
    p.density = SPHSTAB_DENSITY_SUMMATION;
  sphstab_map_spec_init(&s);
  s.x_axis = x;
  s.y_axis = y;
  s.nx = nx;
  s.ny = ny;
  if (x == SPHSTAB_MAP_AXIS_ZONE_U) {
    s.x_lo = 0.05;
    s.x_hi = 0.95;
  }
  if (y == SPHSTAB_MAP_AXIS_THETA || y == SPHSTAB_MAP_AXIS_ZONE_V) {
    s.y_lo = 0.0;
    s.y_hi = 1.0;
  }
  if (x == SPHSTAB_MAP_AXIS_STRAIN) {
    s.x_lo = -0.1;
    s.x_hi = 0.1;
  }
  if (y == SPHSTAB_MAP_AXIS_H_OVER_DX) {
    s.y_lo = 0.8;
    s.y_hi = 3.0;
  }
  if (y == SPHSTAB_MAP_AXIS_KERNEL)
    s.ny = 0; /* the kernel table */
  return sphstab_map_plan_alloc(&p, &s, NULL);
}

static void same_records(const char *name, sphstab_map_plan *mp)
{
  sphstab_map_spec s;
  sphstab_map_cell *ref, *cells;
  size_t n;
  int t;
  sphstab_map_plan_spec(mp, &s);
  n = s.nx * s.ny;
  ref = (sphstab_map_cell *)calloc(n, sizeof *ref);
  cells = (sphstab_map_cell *)calloc(n, sizeof *cells);
  check_int(sphstab_map_eval(mp, 1, ref, n, NULL, NULL, NULL), SPHSTAB_OK, "%s: the reference",
            name);
  for (t = 1; t <= 3; t++) {
    watch w;
    sphstab_map_error e;
    size_t progress = 0;
    memset(cells, 0xa5, n * sizeof *cells); /* not a record: a cell left unwritten shows */
    watch_start(&w, ref, cells, s.nx, s.ny);
    check_int(sphstab_map_eval_rows(mp, t, cells, n, &e, on_progress, &progress, on_rows, &w),
              SPHSTAB_OK, "%s on %d threads", name, t);
    check_true(e.status == SPHSTAB_OK, "%s: no error", name);
    check_true(memcmp(cells, ref, n * sizeof *cells) == 0, "%s on %d threads: the same records",
               name, t);
    check_true(w.bad == 0 && w.overlap == 0 && w.next == s.ny,
               "%s on %d threads: %zu calls of rows, in order, each on final records, never two "
               "at once, up to row %zu of %zu",
               name, t, w.calls, w.next, s.ny);
    check_true(progress > 0, "%s: progress called", name);
    /* Without rows: sphstab_map_eval. */
    memset(cells, 0xa5, n * sizeof *cells);
    check_int(sphstab_map_eval_rows(mp, t, cells, n, NULL, NULL, NULL, NULL, NULL), SPHSTAB_OK,
              "%s without rows", name);
    check_true(memcmp(cells, ref, n * sizeof *cells) == 0, "%s without rows: the same records",
               name);
    pthread_mutex_destroy(&w.lock);
  }
  free(ref);
  free(cells);
}

static void test_records(void)
{
  static const struct {
    int dim;
    sphstab_map_axis x, y;
    size_t nx, ny;
    const char *name;
  } maps[] = {
      {1, SPHSTAB_MAP_AXIS_H_OVER_DX, SPHSTAB_MAP_AXIS_THETA, 37, 301, "h/dx x theta, 37 x 301"},
      {1, SPHSTAB_MAP_AXIS_H_OVER_DX, SPHSTAB_MAP_AXIS_THETA, 5, 1, "h/dx x theta, one row"},
      {1, SPHSTAB_MAP_AXIS_H_OVER_DX, SPHSTAB_MAP_AXIS_STRAIN, 9, 7, "h/dx x strain (every mode)"},
      {1, SPHSTAB_MAP_AXIS_STRAIN, SPHSTAB_MAP_AXIS_H_OVER_DX, 6, 5,
       "strain x h/dx (shared geometries)"},
      {1, SPHSTAB_MAP_AXIS_H_OVER_DX, SPHSTAB_MAP_AXIS_KERNEL, 4, 0,
       "h/dx x kernel (a task a cell)"},
      {2, SPHSTAB_MAP_AXIS_ZONE_U, SPHSTAB_MAP_AXIS_ZONE_V, 9, 70, "2D zone map"},
  };
  size_t i;
  test_begin("sphstab_map_eval_rows: the records of sphstab_map_eval, rows in order");
  for (i = 0; i < sizeof maps / sizeof maps[0]; i++) {
    sphstab_map_plan *mp = plan(maps[i].dim, maps[i].x, maps[i].y, maps[i].nx, maps[i].ny);
    same_records(maps[i].name, mp);
    sphstab_map_plan_free(mp);
  }
  test_end();
}

/* rows' nonzero value stops the map and is returned; a failing cell gives
 * sphstab_map_eval's error, and no rows from its block on. */
static void test_stops(void)
{
  sphstab_map_plan *mp;
  sphstab_map_spec s;
  sphstab_map_cell *ref, *cells;
  sphstab_map_error e, e0;
  sphstab_params p;
  size_t n;
  int t;
  test_begin("sphstab_map_eval_rows: a stop asked by rows, a failing cell");
  mp = plan(1, SPHSTAB_MAP_AXIS_H_OVER_DX, SPHSTAB_MAP_AXIS_THETA, 23, 640);
  sphstab_map_plan_spec(mp, &s);
  n = s.nx * s.ny;
  ref = (sphstab_map_cell *)calloc(n, sizeof *ref);
  cells = (sphstab_map_cell *)calloc(n, sizeof *cells);
  sphstab_map_eval(mp, 1, ref, n, NULL, NULL, NULL);
  for (t = 1; t <= 3; t++) {
    watch w;
    watch_start(&w, ref, cells, s.nx, s.ny);
    w.stop_at = 1;
    w.stop_with = 7;
    check_int(sphstab_map_eval_rows(mp, t, cells, n, &e, NULL, NULL, on_rows, &w), 7,
              "stopped on %d threads: rows' value", t);
    check_true(e.status == 7 && !e.in_cell && e.field == NULL, "error: status 7, no cell");
    check_true(w.calls == 1 && w.bad == 0, "no call after the stop (%zu calls)", w.calls);
    pthread_mutex_destroy(&w.lock);
  }
  sphstab_map_plan_free(mp);
  /* Columns 2 to 4 cannot be planned (h/dx beyond the limit): cell (2, 0)
   * for both, on any threads. */
  sphstab_params_init(&p);
  sphstab_map_spec_init(&s);
  s.x_lo = 2000.0;
  s.x_hi = 2100.0;
  s.nx = 5;
  s.y_axis = SPHSTAB_MAP_AXIS_THETA;
  s.y_lo = 0.0;
  s.y_hi = 1.0;
  s.ny = 130;
  s.what = SPHSTAB_CELL_CRITERION;
  mp = sphstab_map_plan_alloc(&p, &s, NULL);
  n = s.nx * s.ny;
  check_int(sphstab_map_eval(mp, 1, ref, n, &e0, NULL, NULL), SPHSTAB_EDOM, "eval fails");
  for (t = 1; t <= 3; t++) {
    watch w;
    watch_start(&w, ref, cells, s.nx, s.ny);
    check_int(sphstab_map_eval_rows(mp, t, cells, n, &e, NULL, NULL, on_rows, &w), SPHSTAB_EDOM,
              "eval_rows fails on %d threads", t);
    check_true(e.in_cell && e.ix == e0.ix && e.iy == e0.iy && e.field != NULL &&
                   strcmp(e.field, e0.field) == 0,
               "on %d threads: cell (%zu, %zu) as sphstab_map_eval", t, e.ix, e.iy);
    check_true(w.calls == 0, "no rows of a failing block (%zu calls)", w.calls);
    pthread_mutex_destroy(&w.lock);
  }
  check_int(sphstab_map_eval_rows(mp, 1, cells, n - 1, &e, NULL, NULL, on_rows, NULL),
            SPHSTAB_EINVAL, "count");
  check_int(sphstab_map_eval_rows(mp, -1, cells, n, &e, NULL, NULL, on_rows, NULL), SPHSTAB_EDOM,
            "threads < 0");
  check_int(sphstab_map_eval_rows(NULL, 1, cells, n, NULL, NULL, NULL, on_rows, NULL),
            SPHSTAB_EINVAL, "NULL plan");
  sphstab_map_plan_free(mp);
  free(ref);
  free(cells);
  test_end();
}

int main(void)
{
  test_records();
  test_stops();
  return check_summary();
}
