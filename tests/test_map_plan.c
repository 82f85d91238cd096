/* test_map_plan.c: the map plan (sphstab_map_plan_alloc, _check, _cost, sphstab_map_eval) against cells built by hand, its errors, threads and the cost model's structure. */
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>

#include "check.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * What is independent of the code under test:
 *   - each record is compared, bit for bit, with sphstab_cell_eval on a
 *     scene built here from the documented recipe (sphstab/map.h: the
 *     template with the axes' fields, rho0 = rho (1 - strain), K the
 *     template's, dt = cfl h / c), by the public calls only;
 *   - the grid against the documented rule, computed here (a point within
 *     4 ulps of its 15-digit decimal is that decimal);
 *   - every error of the spec provoked on purpose, with the field named;
 *   - the cost model only for its structure (monotone in h/dx, dimension,
 *     grid size and threads): its seconds are make bench's (timings never
 *     run in make test).
 */

static sphstab_params base(int dim, sphstab_lattice lat)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.dim = dim;
  p.lattice = lat;
  p.rho0 = p.bulk_modulus = p.mass = p.dx = p.dt = 1.0;
  p.h = 1.3;
  if (dim > 1) {
    p.density = SPHSTAB_DENSITY_SUMMATION;
    p.form = SPHSTAB_FORM_SYMMETRIC;
  }
  return p;
}

static double rule(double lo, double hi, size_t i, size_t n)
{
  char buf[32];
  double t = (double)i / (double)(n - 1), g = lo * (1.0 - t) + hi * t, r;
  if (n == 1)
    return lo;
  snprintf(buf, sizeof buf, "%.15g", g);
  r = strtod(buf, NULL);
  return fabs(r - g) <= 4.0 * DBL_EPSILON * fabs(g) ? r : g;
}

/* Cell (ix, iy) of plan mp by hand: the documented recipe through the
 * public calls; 0, or the status of a call that failed. */
static int by_hand(const sphstab_map_plan *mp, size_t ix, size_t iy, sphstab_cell *out, double *c)
{
  sphstab_params p;
  sphstab_map_spec s;
  sphstab_map_point pt;
  sphstab_scene *sc;
  int st, one;
  sphstab_map_plan_scene(mp, &p);
  sphstab_map_plan_spec(mp, &s);
  sphstab_map_plan_point(mp, ix, iy, &pt);
  p.kernel = pt.kernel;
  if (s.x_axis == SPHSTAB_MAP_AXIS_H_OVER_DX || s.y_axis == SPHSTAB_MAP_AXIS_H_OVER_DX)
    p.h = pt.h_over_dx * p.dx;
  p.as_epsilon = pt.as_epsilon;
  p.background_pressure = pt.background_pressure;
  if (pt.cfl > 0.0)
    p.dt = 1.0;
  else
    p.dt = pt.dt;
  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL)
    return st;
  st =
      sphstab_scene_set_material(sc, sphstab_scene_density(sc) * (1.0 - pt.strain), p.bulk_modulus);
  *c = sphstab_scene_sound_speed(sc);
  if (st == SPHSTAB_OK && pt.cfl > 0.0) {
    sphstab_scene_get_params(sc, &p);
    p.dt = pt.cfl * p.h / *c;
    st = sphstab_scene_set_params(sc, &p);
  }
  one = s.one_mode || pt.theta[0] != 0.0 || pt.theta[1] != 0.0 || pt.theta[2] != 0.0 ||
        s.x_axis >= SPHSTAB_MAP_AXIS_THETA || s.y_axis >= SPHSTAB_MAP_AXIS_THETA;
  if (st == SPHSTAB_OK)
    st = sphstab_cell_eval(sc, one ? pt.theta : NULL, s.what, out);
  sphstab_scene_free(sc);
  return st;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Every cell of a plan against the hand-built cell, and the records of 1,
 * 2, 3 and all threads identical. */
static void check_plan(const char *name, const sphstab_params *p, const sphstab_map_spec *spec)
{
  sphstab_map_error e;
  sphstab_map_plan *mp = sphstab_map_plan_alloc(p, spec, &e);
  sphstab_map_spec s;
  sphstab_map_cell *cells, *other;
  size_t ix, iy, n;
  int t;
  if (mp == NULL) {
    check_true(0, "%s: plan refused: %s (%s)", name, e.reason ? e.reason : "",
               e.field ? e.field : "");
    return;
  }
  sphstab_map_plan_spec(mp, &s);
  n = s.nx * s.ny;
  cells = (sphstab_map_cell *)malloc(n * sizeof *cells);
  other = (sphstab_map_cell *)malloc(n * sizeof *other);
  if (cells == NULL || other == NULL)
    exit(2);
  check_int(sphstab_map_plan_check(mp, &e), SPHSTAB_OK, "%s: check", name);
  check_int(sphstab_map_eval(mp, 1, cells, n, &e, NULL, NULL), SPHSTAB_OK, "%s: eval", name);
  for (iy = 0; iy < s.ny; iy++)
    for (ix = 0; ix < s.nx; ix++) {
      const sphstab_map_cell *r = &cells[iy * s.nx + ix];
      sphstab_map_point pt;
      sphstab_cell want;
      double c = 0.0, h;
      int a, ok;
      check_int(by_hand(mp, ix, iy, &want, &c), SPHSTAB_OK, "%s (%zu, %zu): by hand", name, ix, iy);
      sphstab_map_plan_point(mp, ix, iy, &pt);
      h = (s.x_axis == SPHSTAB_MAP_AXIS_H_OVER_DX || s.y_axis == SPHSTAB_MAP_AXIS_H_OVER_DX)
              ? pt.h_over_dx * p->dx
              : p->h;
      ok = r->computed == want.computed && r->verdict == want.verdict &&
           r->scene_verdict == want.scene_verdict && r->criterion_sign == want.criterion_sign &&
           same_bits(r->criterion, want.criterion) && same_bits(r->dt_max, want.dt_max) &&
           same_bits(r->rate, want.rate) && same_bits(r->sound_speed, c) &&
           same_bits(r->growth, want.rate * p->dx / c) &&
           same_bits(r->dt_max_cfl, want.dt_max * c / h);
      for (a = 0; a < 3; a++)
        ok = ok && same_bits(r->theta[a], want.theta[a]);
      check_true(ok, "%s: cell (%zu, %zu) = sphstab_cell_eval on the scene built by hand", name, ix,
                 iy);
    }
  for (t = 0; t <= 3; t++) {
    memset(other, 0xa5, n * sizeof *other);
    check_int(sphstab_map_eval(mp, t, other, n, &e, NULL, NULL), SPHSTAB_OK, "%s: %d threads", name,
              t);
    for (ix = 0; ix < n; ix++)
      check_true(memcmp(&other[ix].criterion, &cells[ix].criterion,
                        sizeof *cells - offsetof(sphstab_map_cell, criterion)) == 0 &&
                     other[ix].verdict == cells[ix].verdict,
                 "%s: cell %zu the same bits on %d threads (0: every core)", name, ix, t);
  }
  free(cells);
  free(other);
  sphstab_map_plan_free(mp);
}

/* A zone map of lo..hi on both axes, nx by ny, the x and y axes' plane. */
static void zone_spec(sphstab_map_spec *s, double lo, double hi, size_t nx, size_t ny)
{
  sphstab_map_spec_init(s);
  s->x_axis = SPHSTAB_MAP_AXIS_ZONE_U;
  s->y_axis = SPHSTAB_MAP_AXIS_ZONE_V;
  s->x_lo = s->y_lo = lo;
  s->x_hi = s->y_hi = hi;
  s->nx = nx;
  s->ny = ny;
}

static void test_cells(void)
{
  sphstab_params p = base(1, SPHSTAB_LATTICE_DEFAULT);
  sphstab_map_spec s;
  double hdx[4] = {0.9, 1.3, 2.385, 1.7}, th[3] = {0.0, 1.0, 0.37};
  test_begin(
      "map records = sphstab_cell_eval of scenes built by hand; the same bits on any threads");
  sphstab_map_spec_init(&s);
  s.nx = 9;
  s.ny = 5;
  check_plan("1D strain map", &p, &s);
  s.what = SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_CRITERION;
  s.one_mode = 1;
  s.theta[0] = 1.0;
  check_plan("1D strain map at theta = pi", &p, &s);
  sphstab_map_spec_init(&s);
  s.y_axis = SPHSTAB_MAP_AXIS_THETA;
  s.y_lo = 0.0;
  s.y_hi = 1.0;
  s.nx = 5;
  s.ny = 7;
  s.strain = 0.02;
  check_plan("1D theta map", &p, &s);
  s.angle_unit = 1.0;
  s.y_values = th;
  s.ny = 3;
  s.x_values = hdx;
  s.nx = 4;
  s.cfl = 0.0;
  p.dt = 0.0837;
  check_plan("1D theta map in radians, given values, the template's dt", &p, &s);
  p = base(1, SPHSTAB_LATTICE_DEFAULT);
  sphstab_map_spec_init(&s);
  s.y_axis = SPHSTAB_MAP_AXIS_KERNEL;
  s.ny = 0;
  s.nx = 4;
  s.h_convention = SPHSTAB_MAP_H_SUPPORT_RADIUS;
  s.x_lo = 1.7;
  s.x_hi = 5.0;
  check_plan("1D kernel map, h as the support radius", &p, &s);
  s.h_convention = SPHSTAB_MAP_H_DEHNEN_ALY;
  check_plan("1D kernel map, h of Dehnen & Aly", &p, &s);
  sphstab_map_spec_init(&s);
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = SPHSTAB_DENSITY_CONTINUITY;
  s.y_axis = SPHSTAB_MAP_AXIS_AS_EPSILON;
  s.y_lo = 0.0;
  s.y_hi = 0.5;
  s.nx = 4;
  s.ny = 4;
  check_plan("1D as-epsilon map", &p, &s);
  p.eos = SPHSTAB_EOS_TAIT;
  s.y_axis = SPHSTAB_MAP_AXIS_BACKGROUND_PRESSURE;
  s.y_hi = 0.05;
  check_plan("1D background-pressure map", &p, &s);
  p = base(1, SPHSTAB_LATTICE_DEFAULT);
  s.y_axis = SPHSTAB_MAP_AXIS_CFL;
  s.y_lo = 0.1;
  s.y_hi = 3.0;
  check_plan("1D CFL map", &p, &s);
  s.y_axis = SPHSTAB_MAP_AXIS_DT;
  s.x_axis = SPHSTAB_MAP_AXIS_STRAIN;
  s.x_lo = -0.05;
  s.x_hi = 0.05;
  check_plan("1D strain by dt map", &p, &s);
  p = base(2, SPHSTAB_LATTICE_HEXAGONAL);
  zone_spec(&s, -1.5, 1.5, 7, 5);
  check_plan("2D hexagonal zone map", &p, &s);
  sphstab_map_spec_init(&s);
  s.y_axis = SPHSTAB_MAP_AXIS_K;
  s.y_lo = 0.0;
  s.y_hi = 1.0;
  s.direction[0] = s.direction[1] = 2.0;
  s.nx = 3;
  s.ny = 4;
  check_plan("2D direction map", &p, &s);
  sphstab_map_spec_init(&s);
  s.nx = 2;
  s.ny = 2;
  s.x_lo = 0.9;
  s.x_hi = 1.2;
  check_plan("2D hexagonal strain map", &p, &s);
  p = base(3, SPHSTAB_LATTICE_FCC);
  zone_spec(&s, 0.0, 2.0, 5, 3);
  s.plane_u[1] = 1.0;
  s.plane_v[1] = 0.0;
  s.plane_v[2] = 1.0;
  check_plan("3D FCC zone plane (1,1,0) x (0,0,1)", &p, &s);
  test_end();
}

static void test_grid(void)
{
  sphstab_params p = base(1, SPHSTAB_LATTICE_DEFAULT);
  sphstab_map_spec s, r;
  sphstab_map_plan *mp;
  sphstab_map_point pt;
  size_t i;
  test_begin("the grid: end points exact, 15-digit decimals, kernel indices, the resolved spec");
  sphstab_map_spec_init(&s);
  mp = sphstab_map_plan_alloc(&p, &s, NULL);
  check_true(mp != NULL, "the default map plans");
  sphstab_map_plan_spec(mp, &r);
  check_true(r.nx == 45 && r.ny == 21 && r.x_values != NULL && r.y_values != NULL, "45 x 21");
  for (i = 0; i < r.nx; i++)
    check_true(same_bits(r.x_values[i], rule(0.8, 3.0, i, 45)), "h/dx point %zu", i);
  for (i = 0; i < r.ny; i++)
    check_true(same_bits(r.y_values[i], rule(-0.1, 0.1, i, 21)), "strain point %zu", i);
  check_true(r.x_values[10] == 1.3 && r.x_values[44] == 3.0 && r.y_values[10] == 0.0, "1.3, 3, 0");
  sphstab_map_plan_point(mp, 10, 3, &pt);
  check_true(pt.h_over_dx == 1.3 && pt.strain == r.y_values[3] && pt.cfl == 0.1 && pt.dt == 0.0 &&
                 pt.theta[0] == 0.0 && pt.kernel == sphstab_kernel_find("cubic"),
             "the point of (10, 3)");
  check_int(sphstab_map_plan_point(mp, 45, 0, &pt), SPHSTAB_EINVAL, "a cell outside");
  check_true(sphstab_map_plan_tasks(mp) == 45, "one task a column");
  sphstab_map_plan_free(mp);
  s.y_axis = SPHSTAB_MAP_AXIS_KERNEL;
  s.ny = 0;
  mp = sphstab_map_plan_alloc(&p, &s, NULL);
  sphstab_map_plan_spec(mp, &r);
  check_true(r.ny == sphstab_kernel_count() && sphstab_map_plan_tasks(mp) == 45 * r.ny,
             "the kernel axis: the table, a task a cell");
  for (i = 0; i < r.ny; i++) {
    sphstab_map_plan_point(mp, 0, i, &pt);
    check_true(pt.kernel == sphstab_kernel_get(i) && pt.y == (double)i, "kernel %zu", i);
  }
  sphstab_map_plan_free(mp);
  s.y_axis = SPHSTAB_MAP_AXIS_NONE;
  s.ny = 7; /* refused: no axis has one point */
  check_true(sphstab_map_plan_alloc(&p, &s, NULL) == NULL, "NONE with 7 points");
  s.ny = 0;
  mp = sphstab_map_plan_alloc(&p, &s, NULL);
  sphstab_map_plan_spec(mp, &r);
  check_true(r.ny == 1, "NONE: one row");
  sphstab_map_plan_free(mp);
  test_end();
}

/* The spec's field that plan_alloc names for spec s, with the status. */
static void refused(const sphstab_params *p, const sphstab_map_spec *s, int status,
                    const char *field)
{
  sphstab_map_error e;
  sphstab_map_plan *mp = sphstab_map_plan_alloc(p, s, &e);
  check_true(mp == NULL, "refused (%s)", field);
  check_int(e.status, status, "status for %s", field);
  check_true(e.field != NULL && strcmp(e.field, field) == 0 && e.reason != NULL && !e.in_cell,
             "field %s named (got %s: %s)", field, e.field ? e.field : "NULL",
             e.reason ? e.reason : "");
  sphstab_map_plan_free(mp);
}

static void test_errors(void)
{
  sphstab_params p = base(1, SPHSTAB_LATTICE_DEFAULT), p2 = base(2, SPHSTAB_LATTICE_DEFAULT);
  sphstab_map_spec s, d;
  sphstab_map_error e;
  sphstab_map_plan *mp;
  sphstab_map_cell cell;
  double bad[2] = {1.0, 0.0}, idx[2] = {0.0, 1.5};
  test_begin("every error of a map: the spec's field named, the failing cell located");
  sphstab_map_spec_init(&d);
  check_true(sphstab_map_plan_alloc(NULL, &d, &e) == NULL && e.status == SPHSTAB_EINVAL,
             "NULL scene");
  check_true(sphstab_map_plan_alloc(&p, NULL, NULL) == NULL, "NULL spec, NULL error");
#define REFUSE(edit, status, field)                                                                \
  do {                                                                                             \
    s = d;                                                                                         \
    edit;                                                                                          \
    refused(&p, &s, status, field);                                                                \
  } while (0)
  REFUSE(s.x_axis = (sphstab_map_axis)99, SPHSTAB_EINVAL, "x_axis");
  REFUSE(s.y_axis = SPHSTAB_MAP_AXIS_H_OVER_DX, SPHSTAB_EINVAL, "y_axis");
  REFUSE((s.x_axis = SPHSTAB_MAP_AXIS_THETA, s.y_axis = SPHSTAB_MAP_AXIS_K), SPHSTAB_EINVAL,
         "y_axis");
  REFUSE((s.y_axis = SPHSTAB_MAP_AXIS_ZONE_V), SPHSTAB_EINVAL, "y_axis");
  REFUSE(s.nx = 0, SPHSTAB_EINVAL, "nx");
  REFUSE(s.ny = SPHSTAB_MAP_MAX_AXIS + 1, SPHSTAB_EINVAL, "ny");
  REFUSE((s.nx = 4096, s.ny = 4096), SPHSTAB_EINVAL, "nx");
  REFUSE(s.x_lo = 0.0, SPHSTAB_EDOM, "x_lo");
  REFUSE(s.x_hi = NAN, SPHSTAB_EDOM, "x_hi");
  REFUSE(s.x_lo = 4.0, SPHSTAB_EDOM, "x_hi");
  REFUSE(s.y_hi = s.y_lo, SPHSTAB_EDOM, "y_hi");
  REFUSE(s.y_hi = 1.0, SPHSTAB_EDOM, "y_hi");
  REFUSE((s.x_values = bad, s.nx = 2), SPHSTAB_EDOM, "x_values");
  REFUSE((s.y_axis = SPHSTAB_MAP_AXIS_KERNEL, s.y_values = idx, s.ny = 2), SPHSTAB_EINVAL,
         "y_values");
  REFUSE((s.y_axis = SPHSTAB_MAP_AXIS_KERNEL, s.ny = 99), SPHSTAB_EINVAL, "ny");
  REFUSE((s.y_axis = SPHSTAB_MAP_AXIS_THETA, s.y_lo = 0.0, s.y_hi = 2e6), SPHSTAB_EDOM, "y_hi");
  REFUSE(s.strain = 1.0, SPHSTAB_EDOM, "strain");
  REFUSE(s.cfl = -0.1, SPHSTAB_EDOM, "cfl");
  REFUSE(s.one_mode = 2, SPHSTAB_EINVAL, "one_mode");
  REFUSE((s.one_mode = 1, s.y_axis = SPHSTAB_MAP_AXIS_THETA, s.y_lo = 0.0, s.y_hi = 1.0),
         SPHSTAB_EINVAL, "one_mode");
  REFUSE(s.angle_unit = 0.0, SPHSTAB_EDOM, "angle_unit");
  REFUSE(s.theta[1] = 0.5, SPHSTAB_EDOM, "theta");
  REFUSE((s.y_axis = SPHSTAB_MAP_AXIS_K, s.y_lo = 0.0, s.y_hi = 1.0, s.direction[0] = 0.0),
         SPHSTAB_EDOM, "direction");
  REFUSE((s.y_axis = SPHSTAB_MAP_AXIS_K, s.y_lo = 0.0, s.y_hi = 1.0, s.direction[1] = 1.0),
         SPHSTAB_EINVAL, "direction");
  REFUSE(s.h_convention = SPHSTAB_MAP_H_COUNT, SPHSTAB_EINVAL, "h_convention");
  REFUSE(s.what = 0x10U, SPHSTAB_EINVAL, "what");
#undef REFUSE
  zone_spec(&s, -1.0, 1.0, 45, 21); /* the plane in 2D: orthogonal, nothing beyond dim */
  s.plane_v[0] = 1.0;
  refused(&p2, &s, SPHSTAB_EDOM, "plane_v");
  s.plane_v[0] = 0.0;
  s.plane_u[2] = 1.0;
  refused(&p2, &s, SPHSTAB_EINVAL, "plane_u");
  /* A cell the library refuses: the first in task order, on any threads. */
  s = d; /* the criterion only: the two columns before the limit have 4000 shells */
  s.x_lo = 2000.0;
  s.x_hi = 2100.0;
  s.nx = 5;
  s.ny = 3;
  s.what = SPHSTAB_CELL_CRITERION;
  mp = sphstab_map_plan_alloc(&p, &s, &e);
  check_int(sphstab_map_plan_check(mp, &e), SPHSTAB_EDOM, "check: h/dx beyond the limit");
  check_true(e.in_cell && e.ix == 2 && e.iy == 0 && strcmp(e.field, "h") == 0 && e.reason != NULL,
             "check names cell (2, 0) (h/dx 2050) and h (got %zu, %zu, %s)", e.ix, e.iy,
             e.field ? e.field : "");
  {
    sphstab_map_cell cells[15];
    int t;
    for (t = 1; t <= 3; t++) {
      check_int(sphstab_map_eval(mp, t, cells, 15, &e, NULL, NULL), SPHSTAB_EDOM, "eval fails");
      check_true(e.in_cell && e.ix == 2 && e.iy == 0 && strcmp(e.field, "h") == 0,
                 "eval on %d threads names cell (2, 0), h", t);
    }
    check_int(sphstab_map_eval(mp, 1, cells, 14, &e, NULL, NULL), SPHSTAB_EINVAL, "count");
    check_int(sphstab_map_eval(mp, -1, cells, 15, &e, NULL, NULL), SPHSTAB_EDOM, "threads < 0");
  }
  check_int(sphstab_map_eval(NULL, 1, &cell, 1, NULL, NULL, NULL), SPHSTAB_EINVAL, "NULL plan");
  check_int(sphstab_map_plan_check(NULL, NULL), SPHSTAB_EINVAL, "check NULL");
  check_int(sphstab_map_plan_spec(NULL, &s), SPHSTAB_EINVAL, "spec NULL");
  check_int(sphstab_map_plan_scene(mp, NULL), SPHSTAB_EINVAL, "scene NULL");
  check_true(sphstab_map_plan_tasks(NULL) == 0, "tasks NULL");
  sphstab_map_plan_free(mp);
  sphstab_map_plan_free(NULL);
  test_end();
}

/* Progress: serial calls (a flag set inside them, under a lock of the
 * test's own), done growing to the total. */
typedef struct {
  pthread_mutex_t lock;
  int inside, overlap;
  size_t last, calls, total;
} watch;

static void on_progress(void *ctx, size_t done, size_t total)
{
  watch *w = (watch *)ctx;
  pthread_mutex_lock(&w->lock);
  w->overlap += w->inside;
  w->inside = 1;
  pthread_mutex_unlock(&w->lock);
  if (done <= w->last || done > total)
    w->overlap++;
  w->last = done;
  w->total = total;
  w->calls++;
  pthread_mutex_lock(&w->lock);
  w->inside = 0;
  pthread_mutex_unlock(&w->lock);
}

static void test_progress(void)
{
  sphstab_params p = base(1, SPHSTAB_LATTICE_DEFAULT);
  sphstab_map_spec s;
  sphstab_map_plan *mp;
  sphstab_map_cell *cells = (sphstab_map_cell *)malloc(45 * 21 * sizeof *cells);
  watch w;
  int t;
  test_begin("progress: after each task, one call at a time, done growing to the total");
  sphstab_map_spec_init(&s);
  s.what = SPHSTAB_CELL_CRITERION;
  mp = sphstab_map_plan_alloc(&p, &s, NULL);
  for (t = 1; t <= 3; t++) {
    memset(&w, 0, sizeof w);
    pthread_mutex_init(&w.lock, NULL);
    check_int(sphstab_map_eval(mp, t, cells, 45 * 21, NULL, on_progress, &w), SPHSTAB_OK, "eval");
    check_true(w.calls == 45 && w.last == 945 && w.total == 945 && w.overlap == 0,
               "%d threads: %zu calls, last %zu of %zu, %d overlaps", t, w.calls, w.last, w.total,
               w.overlap);
    pthread_mutex_destroy(&w.lock);
  }
  sphstab_map_plan_free(mp);
  free(cells);
  test_end();
}

/* The estimate of a map of dim and lattice at h/dx hdx (one column of ny
 * strains, nx columns, threads). */
static double estimate(int dim, sphstab_lattice lat, double hdx, size_t nx, size_t ny, int threads,
                       unsigned what)
{
  sphstab_params p = base(dim, lat);
  sphstab_map_spec s;
  sphstab_map_plan *mp;
  double sec = -1.0;
  sphstab_map_spec_init(&s);
  s.x_lo = hdx;
  s.x_hi = hdx * 1.001;
  s.nx = nx;
  s.ny = ny;
  s.what = what;
  if ((mp = sphstab_map_plan_alloc(&p, &s, NULL)) != NULL)
    sphstab_map_plan_cost(mp, threads, &sec);
  sphstab_map_plan_free(mp);
  return sec;
}

static void test_cost(void)
{
  static const sphstab_lattice lats[] = {SPHSTAB_LATTICE_CHAIN,     SPHSTAB_LATTICE_SQUARE,
                                         SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_LATTICE_CUBIC,
                                         SPHSTAB_LATTICE_BCC,       SPHSTAB_LATTICE_FCC};
  static const int dims[] = {1, 2, 2, 3, 3, 3};
  unsigned all = SPHSTAB_CELL_ALL, term = SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_CRITERION;
  size_t l;
  double x, prev;
  sphstab_params p = base(1, SPHSTAB_LATTICE_DEFAULT);
  sphstab_map_spec s;
  sphstab_map_plan *mp;
  test_begin("cost model: grows with h/dx, dimension, cells and questions, shrinks with threads");
  for (l = 0; l < sizeof lats / sizeof lats[0]; l++) {
    double first = estimate(dims[l], lats[l], 0.6, 1, 1, 1, term);
    prev = 0.0; /* piecewise constant in the shells (1D): non-decreasing, and growing overall */
    for (x = 0.6; x < (dims[l] == 1 ? 2000.0 : dims[l] == 2 ? 40.0 : 12.0); x *= 1.25) {
      double e = estimate(dims[l], lats[l], x, 1, 1, 1, term);
      check_true(e >= prev && isfinite(e), "lattice %d at h/dx %g: %g after %g", (int)lats[l], x, e,
                 prev);
      prev = e;
    }
    check_true(prev > 100.0 * first, "lattice %d: %g at the top, %g at 0.6", (int)lats[l], prev,
               first);
    check_true(estimate(dims[l], lats[l], 1.3, 4, 5, 1, term) >
                       estimate(dims[l], lats[l], 1.3, 4, 4, 1, term) &&
                   estimate(dims[l], lats[l], 1.3, 5, 4, 1, term) >
                       estimate(dims[l], lats[l], 1.3, 4, 4, 1, term),
               "lattice %d: more rows or columns cost more", (int)lats[l]);
    check_true(estimate(dims[l], lats[l], 1.3, 4, 4, 1, all) >
                   estimate(dims[l], lats[l], 1.3, 4, 4, 1, term),
               "lattice %d: the growth search costs more", (int)lats[l]);
    check_true(estimate(dims[l], lats[l], 1.3, 4, 4, 2, term) <
                   estimate(dims[l], lats[l], 1.3, 4, 4, 1, term),
               "lattice %d: two threads take less", (int)lats[l]);
  }
  for (x = 0.8; x < 4.0; x += 0.4)
    check_true(estimate(1, SPHSTAB_LATTICE_CHAIN, x, 3, 3, 1, term) <
                       estimate(2, SPHSTAB_LATTICE_SQUARE, x, 3, 3, 1, term) &&
                   estimate(2, SPHSTAB_LATTICE_SQUARE, x, 3, 3, 1, term) <
                       estimate(3, SPHSTAB_LATTICE_CUBIC, x, 3, 3, 1, term),
               "h/dx %g: 1D < 2D < 3D", x);
  /* One mode a cell (theta = pi: O(1) in 1D) costs less than every mode. */
  sphstab_map_spec_init(&s);
  s.one_mode = 1;
  s.theta[0] = 1.0;
  mp = sphstab_map_plan_alloc(&p, &s, NULL);
  check_int(sphstab_map_plan_cost(mp, 1, &x), SPHSTAB_OK, "cost");
  check_true(x < estimate(1, SPHSTAB_LATTICE_CHAIN, 3.0, 45, 21, 1, SPHSTAB_CELL_ALL),
             "theta pi < every mode");
  check_int(sphstab_map_plan_cost(mp, -1, &x), SPHSTAB_EDOM, "threads < 0");
  check_int(sphstab_map_plan_cost(NULL, 1, &x), SPHSTAB_EINVAL, "NULL");
  sphstab_map_plan_free(mp);
  /* The estimate of a large 2D and 3D map is not the 1D one: a 2000 x 2000
   * 2D map is refused by a 60 s limit, ten times over, and the default 3D
   * FCC map, which takes about 30 s of one core (docs/benchmarks.md), is
   * estimated within the model's factor of 3 of that: between 10 s and
   * 90 s (the 1D estimate of its cells would be well under a second). */
  check_true(estimate(2, SPHSTAB_LATTICE_SQUARE, 0.8, 2000, 2000, 1, term) > 600.0,
             "2000 x 2000 in 2D: over ten minutes");
  {
    sphstab_params q = base(3, SPHSTAB_LATTICE_FCC);
    double sec;
    sphstab_map_spec_init(&s);
    mp = sphstab_map_plan_alloc(&q, &s, NULL);
    sphstab_map_plan_cost(mp, 1, &sec);
    check_true(sec > 10.0 && sec < 90.0, "the default map in 3D FCC: %g s, 10 s to 90 s", sec);
    sphstab_map_plan_free(mp);
  }
  test_end();
}

int main(void)
{
  test_grid();
  test_errors();
  test_cells();
  test_progress();
  test_cost();
  return check_summary();
}
