/* mapplan.c: the map plan: the spec's checks, the grid rounded once, each cell's point and parameters, the check of every cell. */
#include <float.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/num.h"
#include "core/parallel.h"
#include "map/mapplan.h"
#include "plan/params.h"

/*
 * The spec is checked field by field, in the order of the struct, so that
 * the first wrong field is the one named (sphstab_map_error.field); every
 * check of a map lives here, and the program sphstab-map names its option
 * from the field.  The grid is computed once (the rounding below takes a
 * snprintf and a strtod a point, too dear per cell).
 */

/* The domain of a mode axis: beyond 1e6 pi a double angle has lost 10 of
 * its digits to the reduction, and its cosine means little. */
#define MODE_MAX (1e6 * SPHSTAB__PI)
/* Orthogonality of the plane's unit vectors. */
#define ORTHO_TOL 1e-12

void sphstab_map_spec_init(sphstab_map_spec *spec)
{
  if (spec == NULL)
    return;
  memset(spec, 0, sizeof *spec);
  spec->x_axis = SPHSTAB_MAP_AXIS_H_OVER_DX;
  spec->x_lo = 0.8;
  spec->x_hi = 3.0;
  spec->nx = 45; /* steps of 0.05: 1.5 and 2.5 are points */
  spec->y_axis = SPHSTAB_MAP_AXIS_STRAIN;
  spec->y_lo = -0.1;
  spec->y_hi = 0.1;
  spec->ny = 21;
  spec->strain = -0.01; /* sphstab_params_init's */
  spec->cfl = 0.1;      /* the paper scene's dt = 0.1 at h = dx and c = 1 */
  spec->angle_unit = SPHSTAB__PI;
  spec->plane_u[0] = spec->plane_v[1] = spec->direction[0] = 1.0;
  spec->h_convention = SPHSTAB_MAP_H_SPHSTAB;
  spec->what = SPHSTAB_CELL_ALL;
}

/* Point i of n from lo to hi, with the end points exact and a symmetric
 * range's middle an exact 0; a point within 4 ulps of a 15-digit decimal
 * is that decimal (0.8 + 0.5 is 1.3, not 1.2999999999999998), so that
 * only grids finer than 1e-15 relative keep the interpolated value.
 * Python asks the plan for it (sphstab.Grid). */
static double grid_point(double lo, double hi, size_t i, size_t n)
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

static int is_mode_axis(int a)
{
  return a == SPHSTAB_MAP_AXIS_THETA || a == SPHSTAB_MAP_AXIS_ZONE_U ||
         a == SPHSTAB_MAP_AXIS_ZONE_V || a == SPHSTAB_MAP_AXIS_K;
}

static int is_zone(int a) { return a == SPHSTAB_MAP_AXIS_ZONE_U || a == SPHSTAB_MAP_AXIS_ZONE_V; }

/* Record a failure of field with a reason; returns status. */
static int fail(sphstab_map_error *e, int status, const char *field, const char *reason)
{
  e->status = status;
  e->field = field;
  e->reason = reason;
  e->in_cell = 0;
  e->ix = e->iy = 0;
  return status;
}

/* The domain of a value of axis a (after the unit of the mode axes):
 * NULL when v is in it, else the reason. */
static const char *domain(int a, double v, double unit)
{
  if (!sphstab__finite(v))
    return "not a finite number";
  switch (a) {
  case SPHSTAB_MAP_AXIS_H_OVER_DX:
    return v > 0.0 ? NULL : "h/dx must be > 0";
  case SPHSTAB_MAP_AXIS_KERNEL:
    return v >= 0.0 && v < (double)sphstab_kernel_count() && v == floor(v)
               ? NULL
               : "not the index of a kernel of the table";
  case SPHSTAB_MAP_AXIS_STRAIN:
    return v < 1.0 ? NULL : "the strain must be < 1 (rho0 = rho (1 - strain) > 0)";
  case SPHSTAB_MAP_AXIS_AS_EPSILON:
    return v >= 0.0 ? NULL : "as_epsilon must be >= 0";
  case SPHSTAB_MAP_AXIS_CFL:
  case SPHSTAB_MAP_AXIS_DT:
    return v > 0.0 ? NULL : "the time step must be > 0";
  default:
    return is_mode_axis(a) && !(fabs(v * unit) <= MODE_MAX) ? "a mode beyond 1e6 pi" : NULL;
  }
}

/* One axis: its kind, range, count and values (names: the spec's fields
 * of that axis).  The kernel axis' n 0 is the whole table. */
static int check_axis(sphstab_map_error *e, const sphstab_map_spec *s, int y, int dim)
{
  int a = y ? (int)s->y_axis : (int)s->x_axis;
  double lo = y ? s->y_lo : s->x_lo, hi = y ? s->y_hi : s->x_hi;
  size_t n = y ? s->ny : s->nx, i;
  const double *v = y ? s->y_values : s->x_values;
  const char *why;
  if (a < 0 || a >= SPHSTAB_MAP_AXIS_COUNT)
    return fail(e, SPHSTAB_EINVAL, y ? "y_axis" : "x_axis", "not an axis of sphstab_map_axis");
  if (is_zone(a) && dim < 2)
    return fail(e, SPHSTAB_EINVAL, y ? "y_axis" : "x_axis",
                "a plane of the zone needs dim 2 or 3 (the 1D zone is the theta axis)");
  if (a == SPHSTAB_MAP_AXIS_NONE)
    return n <= 1 ? SPHSTAB_OK : fail(e, SPHSTAB_EINVAL, y ? "ny" : "nx", "no axis has 1 point");
  if (a == SPHSTAB_MAP_AXIS_KERNEL && n == 0 && v == NULL)
    return SPHSTAB_OK;
  if (n < 1 || n > SPHSTAB_MAP_MAX_AXIS)
    return fail(e, SPHSTAB_EINVAL, y ? "ny" : "nx", "expected 1 to 65536 points");
  if (a == SPHSTAB_MAP_AXIS_KERNEL && v == NULL && n > sphstab_kernel_count())
    return fail(e, SPHSTAB_EINVAL, y ? "ny" : "nx", "more points than kernels in the table");
  if (v != NULL) {
    for (i = 0; i < n; i++)
      if ((why = domain(a, v[i], s->angle_unit)) != NULL)
        return fail(e, a == SPHSTAB_MAP_AXIS_KERNEL ? SPHSTAB_EINVAL : SPHSTAB_EDOM,
                    y ? "y_values" : "x_values", why);
    return SPHSTAB_OK;
  }
  if (a == SPHSTAB_MAP_AXIS_KERNEL)
    return SPHSTAB_OK;
  if ((why = domain(a, lo, s->angle_unit)) != NULL)
    return fail(e, SPHSTAB_EDOM, y ? "y_lo" : "x_lo", why);
  if ((why = domain(a, hi, s->angle_unit)) != NULL)
    return fail(e, SPHSTAB_EDOM, y ? "y_hi" : "x_hi", why);
  if (!(lo <= hi) || (n > 1 && !(lo < hi)))
    return fail(e, SPHSTAB_EDOM, y ? "y_hi" : "x_hi",
                n > 1 ? "LO must be less than HI when there is more than one point"
                      : "LO must not exceed HI");
  return SPHSTAB_OK;
}

/* Normalise v (components beyond dim must be 0), scaled by its largest
 * component first so that no square over- or underflows; field names it. */
static int unit_vector(sphstab_map_error *e, double *v, int dim, const char *field)
{
  double big = 0.0, norm = 0.0;
  int a;
  for (a = 0; a < 3; a++) {
    if (!sphstab__finite(v[a]))
      return fail(e, SPHSTAB_EDOM, field, "a component is not a finite number");
    if (a >= dim && v[a] != 0.0)
      return fail(e, SPHSTAB_EINVAL, field, "a component beyond the scene's dimension");
    big = fmax(big, fabs(v[a]));
  }
  if (!(big > 0.0))
    return fail(e, SPHSTAB_EDOM, field, "the zero vector has no direction");
  for (a = 0; a < dim; a++) {
    v[a] /= big;
    norm += v[a] * v[a];
  }
  norm = sqrt(norm);
  for (a = 0; a < dim; a++)
    v[a] /= norm;
  return SPHSTAB_OK;
}

/* The fields beyond the axes, and the axes together. */
static int check_spec(sphstab_map_error *e, sphstab_map_spec *s, int dim)
{
  int x = (int)s->x_axis, y = (int)s->y_axis, st, a, zone, k;
  double dot = 0.0;
  if (x >= 0 && x < SPHSTAB_MAP_AXIS_COUNT && x != SPHSTAB_MAP_AXIS_NONE && x == y)
    return fail(e, SPHSTAB_EINVAL, "y_axis", "the same axis twice");
  if (is_mode_axis(x) && is_mode_axis(y) && !(is_zone(x) && is_zone(y)))
    return fail(e, SPHSTAB_EINVAL, "y_axis",
                "two mode axes that do not go together (theta, k and the zone are three kinds)");
  if ((st = check_axis(e, s, 0, dim)) != SPHSTAB_OK ||
      (st = check_axis(e, s, 1, dim)) != SPHSTAB_OK)
    return st;
  zone = is_zone(x) || is_zone(y);
  k = x == SPHSTAB_MAP_AXIS_K || y == SPHSTAB_MAP_AXIS_K;
  if (!(s->strain < 1.0) || !sphstab__finite(s->strain))
    return fail(e, SPHSTAB_EDOM, "strain", "the strain must be a finite number < 1");
  if (!(s->cfl >= 0.0) || !sphstab__finite(s->cfl))
    return fail(e, SPHSTAB_EDOM, "cfl", "the CFL number must be finite and >= 0");
  if (s->one_mode != 0 && s->one_mode != 1)
    return fail(e, SPHSTAB_EINVAL, "one_mode", "expected 0 (every mode) or 1");
  if (s->one_mode && (is_mode_axis(x) || is_mode_axis(y)))
    return fail(e, SPHSTAB_EINVAL, "one_mode", "a mode axis already gives each cell its mode");
  if (!sphstab__positive(s->angle_unit))
    return fail(e, SPHSTAB_EDOM, "angle_unit", "expected a finite number > 0 (pi or 1)");
  for (a = 0; a < 3; a++)
    if (!(fabs(s->theta[a] * s->angle_unit) <= MODE_MAX) || (a >= dim && s->theta[a] != 0.0))
      return fail(e, SPHSTAB_EDOM, "theta", "a component beyond 1e6 pi or beyond dim");
  if (zone && ((st = unit_vector(e, s->plane_u, dim, "plane_u")) != SPHSTAB_OK ||
               (st = unit_vector(e, s->plane_v, dim, "plane_v")) != SPHSTAB_OK))
    return st;
  for (a = 0; zone && a < 3; a++)
    dot += s->plane_u[a] * s->plane_v[a];
  if (fabs(dot) > ORTHO_TOL)
    return fail(e, SPHSTAB_EDOM, "plane_v", "the two directions must be orthogonal");
  if (k && (st = unit_vector(e, s->direction, dim, "direction")) != SPHSTAB_OK)
    return st;
  if ((int)s->h_convention < 0 || s->h_convention >= SPHSTAB_MAP_H_COUNT)
    return fail(e, SPHSTAB_EINVAL, "h_convention", "not a convention of sphstab_map_h_convention");
  if ((s->what & ~SPHSTAB_CELL_ALL) != 0)
    return fail(e, SPHSTAB_EINVAL, "what", "unknown bits (SPHSTAB_CELL_*)");
  return SPHSTAB_OK;
}

static int has_axis(const sphstab_map_plan *mp, int axis)
{
  return (int)mp->spec.x_axis == axis || (int)mp->spec.y_axis == axis;
}

int sphstab__map_value(const sphstab_map_plan *mp, int axis, size_t ix, size_t iy, double *v)
{
  if ((int)mp->spec.x_axis == axis) {
    *v = mp->xs[ix];
    return 1;
  }
  if ((int)mp->spec.y_axis == axis) {
    *v = mp->ys[iy];
    return 1;
  }
  return 0;
}

/* The grid of one axis into *out (n values). */
static int plan_axis(const sphstab_map_spec *s, int y, double **out)
{
  int a = y ? (int)s->y_axis : (int)s->x_axis;
  size_t n = y ? s->ny : s->nx, i;
  const double *v = y ? s->y_values : s->x_values;
  double *g = (double *)malloc(n * sizeof *g);
  if (g == NULL)
    return SPHSTAB_ENOMEM;
  for (i = 0; i < n; i++)
    g[i] = v != NULL                      ? v[i]
           : a == SPHSTAB_MAP_AXIS_KERNEL ? (double)i
           : a == SPHSTAB_MAP_AXIS_NONE
               ? 0.0
               : grid_point(y ? s->y_lo : s->x_lo, y ? s->y_hi : s->x_hi, i, n);
  *out = g;
  return SPHSTAB_OK;
}

/* The library's h/dx of every h/dx point and kernel point, from another
 * convention (the kernel.h conversions); field names the axis' values. */
static int plan_h(sphstab_map_plan *mp, sphstab_map_error *e)
{
  const sphstab_map_spec *s = &mp->spec;
  int hy = s->y_axis == SPHSTAB_MAP_AXIS_H_OVER_DX, ky = s->y_axis == SPHSTAB_MAP_AXIS_KERNEL;
  const double *h = hy ? mp->ys : mp->xs, *kv = ky ? mp->ys : mp->xs;
  size_t nh = hy ? s->ny : s->nx, i, k;
  int kernel_axis = s->x_axis == SPHSTAB_MAP_AXIS_KERNEL || ky;
  mp->hdx = (double *)malloc(nh * mp->nker * sizeof *mp->hdx);
  if (mp->hdx == NULL)
    return fail(e, SPHSTAB_ENOMEM, NULL, NULL);
  for (k = 0; k < mp->nker; k++) {
    const sphstab_kernel *ker = kernel_axis ? sphstab_kernel_get((size_t)kv[k]) : mp->scene.kernel;
    for (i = 0; i < nh; i++) {
      double v = s->h_convention == SPHSTAB_MAP_H_SUPPORT_RADIUS
                     ? sphstab_h_from_support_radius(ker, h[i])
                     : sphstab_h_from_dehnen_aly(ker, mp->scene.dim, h[i]);
      if (!sphstab__finite(v))
        return fail(e, SPHSTAB_EDOM, hy ? "y_values" : "x_values",
                    "h cannot be converted from this convention for this kernel");
      mp->hdx[i * mp->nker + k] = v;
    }
  }
  return SPHSTAB_OK;
}

sphstab_map_plan *sphstab_map_plan_alloc(const sphstab_params *scene, const sphstab_map_spec *spec,
                                         sphstab_map_error *error)
{
  sphstab_map_error dummy = {SPHSTAB_OK, NULL, NULL, 0, 0, 0};
  sphstab_map_error *e = error != NULL ? error : &dummy;
  sphstab_map_plan *mp;
  sphstab_map_spec s;
  sphstab_params tmpl;
  int geo_x, geo_y;
  fail(e, SPHSTAB_OK, NULL, NULL);
  if (scene == NULL || spec == NULL) {
    fail(e, SPHSTAB_EINVAL, NULL, "NULL scene or spec");
    return NULL;
  }
  if (sphstab__params_import(scene, &tmpl) != SPHSTAB_OK) {
    fail(e, SPHSTAB_EINVAL, "size",
         "the scene's size must be sizeof(sphstab_params) (set by sphstab_params_init)");
    return NULL;
  }
  s = *spec;
  if (check_spec(e, &s, tmpl.dim) != SPHSTAB_OK)
    return NULL;
  s.nx = s.x_axis == SPHSTAB_MAP_AXIS_NONE                  ? 1
         : s.x_axis == SPHSTAB_MAP_AXIS_KERNEL && s.nx == 0 ? sphstab_kernel_count()
                                                            : s.nx;
  s.ny = s.y_axis == SPHSTAB_MAP_AXIS_NONE                  ? 1
         : s.y_axis == SPHSTAB_MAP_AXIS_KERNEL && s.ny == 0 ? sphstab_kernel_count()
                                                            : s.ny;
  if (s.nx * s.ny > SPHSTAB_MAP_MAX_CELLS) {
    fail(e, SPHSTAB_EINVAL, "nx", "nx ny is more than SPHSTAB_MAP_MAX_CELLS (4194304) cells");
    return NULL;
  }
  if ((mp = (sphstab_map_plan *)calloc(1, sizeof *mp)) == NULL) {
    fail(e, SPHSTAB_ENOMEM, NULL, NULL);
    return NULL;
  }
  mp->scene = tmpl;
  if (mp->scene.kernel == NULL)
    mp->scene.kernel = sphstab_kernel_find("cubic");
  mp->scene.density = sphstab__density_resolve(&mp->scene); /* every cell has the template's dim */
  mp->spec = s;
  if (plan_axis(&s, 0, &mp->xs) != SPHSTAB_OK || plan_axis(&s, 1, &mp->ys) != SPHSTAB_OK) {
    fail(e, SPHSTAB_ENOMEM, NULL, NULL);
    sphstab_map_plan_free(mp);
    return NULL;
  }
  mp->spec.x_values = mp->xs;
  mp->spec.y_values = mp->ys;
  mp->nker = s.x_axis == SPHSTAB_MAP_AXIS_KERNEL   ? s.nx
             : s.y_axis == SPHSTAB_MAP_AXIS_KERNEL ? s.ny
                                                   : 1;
  if ((s.x_axis == SPHSTAB_MAP_AXIS_H_OVER_DX || s.y_axis == SPHSTAB_MAP_AXIS_H_OVER_DX) &&
      s.h_convention != SPHSTAB_MAP_H_SPHSTAB && plan_h(mp, e) != SPHSTAB_OK) {
    sphstab_map_plan_free(mp);
    return NULL;
  }
  geo_x = s.x_axis == SPHSTAB_MAP_AXIS_H_OVER_DX || s.x_axis == SPHSTAB_MAP_AXIS_KERNEL;
  geo_y = s.y_axis == SPHSTAB_MAP_AXIS_H_OVER_DX || s.y_axis == SPHSTAB_MAP_AXIS_KERNEL;
  mp->cell_tasks = geo_x && geo_y;
  return mp;
}

void sphstab_map_plan_free(sphstab_map_plan *mp)
{
  if (mp == NULL)
    return;
  free(mp->xs);
  free(mp->ys);
  free(mp->hdx);
  free(mp);
}

int sphstab_map_plan_spec(const sphstab_map_plan *mp, sphstab_map_spec *spec)
{
  if (mp == NULL || spec == NULL)
    return SPHSTAB_EINVAL;
  *spec = mp->spec;
  return SPHSTAB_OK;
}

int sphstab_map_plan_scene_size(const sphstab_map_plan *mp, sphstab_params *scene, size_t size)
{
  if (mp == NULL)
    return SPHSTAB_EINVAL;
  return sphstab__params_export(&mp->scene, scene, size);
}

/* The function behind the header's macro, for bindings. */
int(sphstab_map_plan_scene)(const sphstab_map_plan *mp, sphstab_params *scene)
{
  return sphstab_map_plan_scene_size(mp, scene, sizeof *scene);
}

size_t sphstab_map_plan_tasks(const sphstab_map_plan *mp)
{
  if (mp == NULL)
    return 0;
  return mp->cell_tasks ? mp->spec.nx * mp->spec.ny : mp->spec.nx;
}

void sphstab__map_task(const sphstab_map_plan *mp, size_t t, size_t *ix, size_t *iy0, size_t *iy1)
{
  *ix = mp->cell_tasks ? t % mp->spec.nx : t;
  *iy0 = mp->cell_tasks ? t / mp->spec.nx : 0;
  *iy1 = mp->cell_tasks ? *iy0 + 1 : mp->spec.ny;
}

int sphstab__map_one_mode(const sphstab_map_plan *mp)
{
  return mp->spec.one_mode || is_mode_axis((int)mp->spec.x_axis) ||
         is_mode_axis((int)mp->spec.y_axis);
}

/* The mode of cell (ix, iy) in radians: pi a and pi b are exact multiples
 * of pi at grid points such as 1; "+ 0.0" turns -0 into 0. */
static void cell_mode(const sphstab_map_plan *mp, size_t ix, size_t iy, double *theta)
{
  const sphstab_map_spec *s = &mp->spec;
  double u = s->angle_unit, a = 0.0, b = 0.0, k;
  int i;
  theta[0] = theta[1] = theta[2] = 0.0;
  if (sphstab__map_value(mp, SPHSTAB_MAP_AXIS_THETA, ix, iy, &k)) {
    theta[0] = u * k;
  } else if (sphstab__map_value(mp, SPHSTAB_MAP_AXIS_K, ix, iy, &k)) {
    for (i = 0; i < 3; i++)
      theta[i] = u * k * s->direction[i] + 0.0;
  } else if (is_zone((int)s->x_axis) || is_zone((int)s->y_axis)) {
    double pa, pb;
    (void)sphstab__map_value(mp, SPHSTAB_MAP_AXIS_ZONE_U, ix, iy, &a);
    (void)sphstab__map_value(mp, SPHSTAB_MAP_AXIS_ZONE_V, ix, iy, &b);
    pa = u * a;
    pb = u * b;
    for (i = 0; i < 3; i++)
      theta[i] = pa * s->plane_u[i] + pb * s->plane_v[i] + 0.0;
  } else if (s->one_mode) {
    for (i = 0; i < 3; i++)
      theta[i] = u * s->theta[i];
  }
}

int sphstab_map_plan_point(const sphstab_map_plan *mp, size_t ix, size_t iy, sphstab_map_point *pt)
{
  const sphstab_map_spec *s;
  double v;
  if (mp == NULL || pt == NULL || ix >= mp->spec.nx || iy >= mp->spec.ny)
    return SPHSTAB_EINVAL;
  s = &mp->spec;
  memset(pt, 0, sizeof *pt);
  pt->x = mp->xs[ix];
  pt->y = mp->ys[iy];
  pt->kernel = sphstab__map_value(mp, SPHSTAB_MAP_AXIS_KERNEL, ix, iy, &v)
                   ? sphstab_kernel_get((size_t)v)
                   : mp->scene.kernel;
  if (sphstab__map_value(mp, SPHSTAB_MAP_AXIS_H_OVER_DX, ix, iy, &v)) {
    size_t ih = s->x_axis == SPHSTAB_MAP_AXIS_H_OVER_DX ? ix : iy;
    size_t ik = s->x_axis == SPHSTAB_MAP_AXIS_KERNEL   ? ix
                : s->y_axis == SPHSTAB_MAP_AXIS_KERNEL ? iy
                                                       : 0;
    pt->h_over_dx = mp->hdx != NULL ? mp->hdx[ih * mp->nker + ik] : v;
  } else {
    pt->h_over_dx = mp->scene.h / mp->scene.dx;
  }
  if (!sphstab__map_value(mp, SPHSTAB_MAP_AXIS_STRAIN, ix, iy, &pt->strain))
    pt->strain = s->strain;
  if (!sphstab__map_value(mp, SPHSTAB_MAP_AXIS_AS_EPSILON, ix, iy, &pt->as_epsilon))
    pt->as_epsilon = mp->scene.as_epsilon;
  if (!sphstab__map_value(mp, SPHSTAB_MAP_AXIS_BACKGROUND_PRESSURE, ix, iy,
                          &pt->background_pressure))
    pt->background_pressure = mp->scene.background_pressure;
  if (!sphstab__map_value(mp, SPHSTAB_MAP_AXIS_CFL, ix, iy, &pt->cfl) &&
      !sphstab__map_value(mp, SPHSTAB_MAP_AXIS_DT, ix, iy, &pt->dt)) {
    pt->cfl = s->cfl;
    pt->dt = s->cfl > 0.0 ? 0.0 : mp->scene.dt;
  }
  cell_mode(mp, ix, iy, pt->theta);
  return SPHSTAB_OK;
}

sphstab_params sphstab__map_cell_params(const sphstab_map_plan *mp, const sphstab_map_point *pt)
{
  sphstab_params p = mp->scene;
  p.kernel = pt->kernel;
  /* h as the template has it unless an axis sets it: (h/dx) dx would round. */
  if (has_axis(mp, SPHSTAB_MAP_AXIS_H_OVER_DX))
    p.h = pt->h_over_dx * p.dx;
  p.as_epsilon = pt->as_epsilon;
  p.background_pressure = pt->background_pressure;
  p.dt = pt->cfl > 0.0 ? 1.0 : pt->dt;
  return p;
}

/* 1 if axis a changes the cells' parameters (the check's concern). */
static int sets_params(int a)
{
  return a != SPHSTAB_MAP_AXIS_NONE && a != SPHSTAB_MAP_AXIS_CFL && !is_mode_axis(a);
}

int sphstab_map_plan_check(const sphstab_map_plan *mp, sphstab_map_error *error)
{
  sphstab_map_error dummy = {SPHSTAB_OK, NULL, NULL, 0, 0, 0};
  sphstab_map_error *e = error != NULL ? error : &dummy;
  size_t t, nt, ix, iy, iy0, iy1;
  int px, py;
  fail(e, SPHSTAB_OK, NULL, NULL);
  if (mp == NULL)
    return fail(e, SPHSTAB_EINVAL, NULL, "NULL plan");
  px = sets_params((int)mp->spec.x_axis);
  py = sets_params((int)mp->spec.y_axis);
  nt = sphstab_map_plan_tasks(mp);
  for (t = 0; t < nt; t++) {
    sphstab__map_task(mp, t, &ix, &iy0, &iy1);
    if (!px && ix > 0)
      break; /* every column has the parameters of the first */
    for (iy = iy0; iy < iy1 && (py || iy == 0); iy++) {
      sphstab_map_point pt;
      sphstab_params p;
      const char *field = NULL, *reason = NULL;
      int st;
      sphstab_map_plan_point(mp, ix, iy, &pt);
      p = sphstab__map_cell_params(mp, &pt);
      p.rho0 = mp->scene.rho0 * (1.0 - pt.strain);
      if ((st = sphstab_params_check_field(&p, &field, &reason)) != SPHSTAB_OK) {
        fail(e, st, field, reason);
        e->in_cell = 1;
        e->ix = ix;
        e->iy = iy;
        return st;
      }
    }
  }
  return SPHSTAB_OK;
}

int sphstab__map_threads(int threads, size_t ntask)
{
  int n = threads == 0 ? sphstab__threads_resolve(0) : threads;
  n = n > SPHSTAB__MAX_THREADS ? SPHSTAB__MAX_THREADS : n;
  return (size_t)n > ntask ? (ntask > 0 ? (int)ntask : 1) : n;
}
