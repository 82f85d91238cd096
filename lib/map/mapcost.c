/* mapcost.c: the map's cost model: seconds per scene plan and per cell, by dimension, lattice and scheme, from the support radius; its constants measured by bench/bench_mapcost --fit and --fit-schemes. */
#include <float.h>

#include "analysis/source.h"
#include "map/mapplan.h"

/*
 * The model follows the library's algorithms (docs/api.md, "Map cells";
 * lib/analysis/search.c and nd_zone.c), in the support radius
 * R = kappa h / dx (kappa: sphstab_kernel_support):
 *
 *   1D, n = the shells j dx <= R:  a scene's plan evaluates its sums on the
 *     32 (n + 1)-point search grid, c0 + c1 n + c2 n^2; a search over every
 *     mode scans that grid and refines each strict local extremum with
 *     Brent (tens of O(n) evaluations, and the extrema grow with n),
 *     c0 + c1 n + c2 n^2; the criterion and a single mode O(n), c0 + c1 n
 *     (a mode at theta = 0 or pi is O(1) from the plan: c0);
 *   2D/3D, N = R^d (the neighbours, up to the lattice's density, which the
 *     constants absorb) and Z = min(zone_points (R + 1)^d, 65536) (the
 *     zone grid: 24 (2D) or 12 (3D) points per period of the fastest term
 *     over the irreducible wedge, at most SPHSTAB__ND_MAX_ZONE points):
 *     a plan builds the neighbour table and, on the first search, the
 *     zone grid's sums, c0 + c1 N + c2 Z N; a search passes over the zone
 *     grid (small dense algebra a point) and refines a fixed number of
 *     extrema by O(N) evaluations, c0 + c1 Z + c2 N; the criterion and a
 *     single mode c0 + c1 N (a scene of single modes plans no zone grid:
 *     its plan is the scene's allocation alone, c0 + c1 N, its own row).
 *
 * The scheme adds to each mode's algebra (2D/3D): a viscous mode off the
 * symmetry lines, a solid's non-symmetric S_eff (a deviatoric prestress)
 * and per-particle artificial stress take the general path (QRs of small
 * companions and pencils, KDK's exact pair-crossing limit, PEC's and
 * EPEC's semi-discrete roots), microseconds to a hundred a mode where the
 * base fluid's closed forms take a few hundred ns.  Each visit of a mode
 * (a zone grid point, or a single mode) costs visit_extra more, by
 * dimension, integrator and kind (viscous; non-symmetric; both), and a
 * prestress whose symmetry is lower than the lattice's makes the search
 * pass over n_img images of the wedge (analysis/images.c), each image's
 * modes the algebra again: a search's Z term is (c1 + visit_extra) Z n_img.
 *
 * zone_points is (2 N0)^d rho / |G|: the Brillouin zone's volume
 * (2 pi)^d rho (rho the lattice points per dx^d) over the point group's
 * order |G| (the wedge) over the grid cell (pi / (N0 (R + 1)))^d.  Every
 * other constant is measured, not chosen: bench/bench_mapcost --fit times
 * the library's calls on the cubic kernel (summation density and the
 * symmetric form in 2D/3D) across h/dx and fits each row by weighted least
 * squares on the relative error, printing this table; make bench prints
 * the measured-to-estimated ratios of whole maps (docs/benchmarks.md,
 * "The map's cost model").  Seconds of one core of the machine named
 * there, unloaded.
 */

typedef struct {
  double zone_points;  /* zone grid points per (R + 1)^d */
  double plan[3];      /* a scene's plan, zone grid included */
  double search[3];    /* one search over every mode */
  double criterion[2]; /* the criterion and its sign */
  double mode[2];      /* one single-mode part (verdict or growth) */
  double alloc[2];     /* the plan of a scene of single modes (2D/3D: no zone grid) */
} lattice_cost;

/* Measured by bench/bench_mapcost --fit (see docs/benchmarks.md for the
 * machine and the revision). */
/* clang-format off */
static const lattice_cost costs[SPHSTAB_LATTICE_COUNT] = {
    /* The bases, N and n as above: plan 1, N, Z N (1D 1, n, n^2); search
     * 1, Z, N (1D 1, n, n^2); criterion, mode and alloc 1, N (1D 1, n). */
    [SPHSTAB_LATTICE_CHAIN] = {.zone_points = 32,
        .plan = {5.863e-06, 3.033e-06, 1.244e-07}, .search = {2.341e-06, 1.795e-06, 3.563e-08},
        .criterion = {2.413e-08, 0.000e+00}, .mode = {3.061e-08, 3.427e-09},
        .alloc = {1.289e-06, 1.092e-08}},
    [SPHSTAB_LATTICE_SQUARE] = {.zone_points = 288,
        .plan = {1.636e-04, 1.963e-04, 4.657e-09}, .search = {2.879e-04, 2.049e-07, 0.000e+00},
        .criterion = {4.867e-07, 1.606e-08}, .mode = {2.272e-07, 5.435e-09},
        .alloc = {2.433e-06, 1.595e-07}},
    [SPHSTAB_LATTICE_HEXAGONAL] = {.zone_points = 221.70250336881628,
        .plan = {1.186e-04, 1.056e-04, 6.083e-09}, .search = {1.164e-04, 2.332e-07, 0.000e+00},
        .criterion = {8.343e-07, 2.055e-08}, .mode = {2.447e-07, 7.031e-09},
        .alloc = {2.355e-06, 1.880e-07}},
    [SPHSTAB_LATTICE_CUBIC] = {.zone_points = 288,
        .plan = {1.013e-03, 2.571e-04, 8.729e-09}, .search = {2.163e-03, 4.124e-07, 0.000e+00},
        .criterion = {1.631e-06, 6.873e-08}, .mode = {5.427e-07, 9.193e-09},
        .alloc = {3.568e-06, 3.343e-07}},
    [SPHSTAB_LATTICE_BCC] = {.zone_points = 374.12316927330318,
        .plan = {5.435e-03, 5.024e-04, 1.601e-08}, .search = {2.288e-03, 4.225e-07, 6.348e-06},
        .criterion = {2.669e-06, 1.077e-07}, .mode = {6.005e-07, 1.343e-08},
        .alloc = {3.401e-06, 4.737e-07}},
    [SPHSTAB_LATTICE_FCC] = {.zone_points = 407.29350596782263,
        .plan = {1.567e-03, 5.247e-04, 1.044e-08}, .search = {2.733e-03, 3.749e-07, 1.920e-05},
        .criterion = {2.859e-06, 1.086e-07}, .mode = {5.504e-07, 1.386e-08},
        .alloc = {3.244e-06, 5.128e-07}}};
/* clang-format on */

/* Setting a cell's state (sphstab_scene_set_material, set_params for its
 * dt), and a record's own bookkeeping in sphstab_map_eval (its point, its
 * parameters, the record), both measured by bench_mapcost --fit. */
#define CELL_SECONDS 2.345e-07
#define STATE_SECONDS 1.827e-07

/* The scheme's extra seconds per mode visit (2D, 3D), by kind (viscous;
 * non-symmetric without viscosity; both) and integrator (leapfrog, KDK,
 * PEC, EPEC), over the base fluid's: measured by bench/bench_mapcost
 * --fit-schemes (square lattice at h/dx 1.3, simple cubic at 1.2; a
 * uniaxial prestress along x; 24 Dec 2026, the machine loaded). */
/* clang-format off */
static const double visit_extra[2][3][SPHSTAB_INTEGRATOR_COUNT] = {
    {{1.732e-06, 6.714e-06, 3.271e-06, 2.771e-06},
     {1.018e-06, 1.550e-06, 2.272e-06, 1.518e-06},
     {4.761e-06, 2.136e-05, 2.912e-06, 2.489e-06}},
    {{3.661e-06, 1.186e-05, 5.958e-06, 5.368e-06},
     {2.207e-06, 4.689e-06, 3.198e-06, 2.260e-06},
     {1.432e-05, 1.002e-04, 7.270e-06, 6.822e-06}}};
/* clang-format on */

/* 1 if p has a deviatoric prestress. */
static int prestressed(const sphstab_params *p)
{
  int a;
  for (a = 0; a < 9; a++)
    if (p->deviatoric_prestress[a] != 0.0)
      return 1;
  return 0;
}

/* The kind of p's modes for visit_extra: -1 the base (symmetric, no
 * viscosity: closed forms), 0 viscous, 1 non-symmetric (a deviatoric
 * prestress, per-particle artificial stress), 2 both; 1D is the base.  The
 * rows are fitted on the prestressed solid; bench_mapcost's maps of a fluid
 * with the per-particle artificial stress (2D and 3D, with and without
 * viscosity) take 0.42 to 1.48 of the estimate with them (three runs:
 * docs/benchmarks.md's cost table). */
static int scheme_kind(const sphstab_params *p)
{
  int visc = p->alpha > 0.0, nonsym;
  if (p->dim == 1)
    return -1;
  nonsym = prestressed(p) || ((p->as_epsilon > 0.0 || p->as_epsilon_c > 0.0) && !p->as_frozen);
  return nonsym ? (visc ? 2 : 1) : (visc ? 0 : -1);
}

/* The images of the wedge a search of p visits (1 without a prestress;
 * else from a scene of p, 1 if it cannot be planned).  They depend on the
 * lattice and the prestress's directions alone (g S0 g^T = S0 is linear
 * in S0), not on h, the material or the prestress's size, so no map axis
 * changes them: a map's cost takes them once. */
static int images_of(const sphstab_params *p)
{
  double g[SPHSTAB__MAX_IMAGES][9];
  sphstab_scene *sc;
  int n = 1;
  if (p->dim == 1 || !prestressed(p))
    return 1;
  if ((sc = sphstab_scene_alloc(p, NULL)) != NULL) {
    n = sphstab__scene_images(sc, g);
    sphstab_scene_free(sc);
  }
  return n > 0 ? n : 1;
}

/* The model's parts for one scene geometry. */
typedef struct {
  double plan, search, criterion, mode, mode_fast;
} scene_cost;

/* The lattice of p, the default of its dimension resolved. */
static sphstab_lattice lattice_of(const sphstab_params *p)
{
  if (p->lattice != SPHSTAB_LATTICE_DEFAULT)
    return p->lattice;
  return p->dim == 2   ? SPHSTAB_LATTICE_SQUARE
         : p->dim == 3 ? SPHSTAB_LATTICE_CUBIC
                       : SPHSTAB_LATTICE_CHAIN;
}

/* The parts of a scene of p (checked: a known lattice, a kernel with a
 * support, h/dx within the limit); a scene asked one mode a cell never
 * plans its zone grid (2D/3D: the first search over every mode does). */
static void scene_costs(const sphstab_params *p, int one_mode, int images, scene_cost *c)
{
  const lattice_cost *L = &costs[lattice_of(p)];
  const sphstab_kernel *k = p->kernel != NULL ? p->kernel : sphstab_kernel_find("cubic");
  double R = sphstab_kernel_support(k) * p->h / p->dx, b1, b2, s1, s2, m1, extra = 0.0;
  int kind = scheme_kind(p), it = (int)p->integrator;
  if (kind >= 0 && it >= 0 && it < SPHSTAB_INTEGRATOR_COUNT)
    extra = visit_extra[p->dim - 2][kind][it];
  if (p->dim == 1) {
    double n = floor(R * (1.0 + 4.0 * DBL_EPSILON));
    b1 = s1 = m1 = n;
    b2 = s2 = n * n;
  } else {
    double N = pow(R, (double)p->dim);
    double Z = fmin(L->zone_points * pow(R + 1.0, (double)p->dim), (double)SPHSTAB__ND_MAX_ZONE);
    b1 = m1 = s2 = N;
    b2 = Z * N;
    s1 = Z;
  }
  if (p->dim > 1 && one_mode)
    c->plan = L->alloc[0] + L->alloc[1] * b1;
  else
    c->plan = L->plan[0] + L->plan[1] * b1 + L->plan[2] * b2;
  if (p->dim > 1 && !one_mode)
    s1 *= (double)images;
  c->search = L->search[0] + (L->search[1] + extra) * s1 + L->search[2] * s2;
  c->criterion = L->criterion[0] + L->criterion[1] * m1;
  c->mode = L->mode[0] + extra + L->mode[1] * m1;
  c->mode_fast = p->dim == 1 ? L->mode[0] : c->mode;
}

/* One cell's seconds: fast the share of its modes at theta 0 or pi (1D). */
static double cell_seconds(const scene_cost *c, unsigned what, int one_mode, double fast)
{
  double t = 0.0, parts = ((what & (SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_DT_MAX)) ? 1.0 : 0.0) +
                          ((what & SPHSTAB_CELL_GROWTH) ? 1.0 : 0.0);
  if (one_mode)
    t += parts * (fast * c->mode_fast + (1.0 - fast) * c->mode);
  else
    t += parts * c->search;
  if (what & SPHSTAB_CELL_CRITERION)
    t += c->criterion;
  return t;
}

int sphstab__map_cost_params(const sphstab_params *p, const double *theta, unsigned what,
                             double *plan, double *cell)
{
  scene_cost c;
  double fast = 0.0;
  scene_costs(p, theta != NULL, theta != NULL ? 1 : images_of(p), &c);
  if (theta != NULL && p->dim == 1) {
    double t = fabs(remainder(theta[0], 2.0 * SPHSTAB__PI));
    fast = t == 0.0 || t == SPHSTAB__PI ? 1.0 : 0.0;
  }
  *plan = c.plan;
  *cell = cell_seconds(&c, what, theta != NULL, fast);
  return SPHSTAB_OK;
}

/* The share of the plan's one-mode cells whose mode is 1D theta 0 or pi. */
static double fast_share(const sphstab_map_plan *mp)
{
  const sphstab_map_spec *s = &mp->spec;
  size_t i, n, hits = 0;
  const double *v;
  double u = s->angle_unit;
  if (mp->scene.dim != 1 || !sphstab__map_one_mode(mp))
    return 0.0;
  if (s->one_mode) {
    double t = fabs(remainder(u * s->theta[0], 2.0 * SPHSTAB__PI));
    return t == 0.0 || t == SPHSTAB__PI ? 1.0 : 0.0;
  }
  if (s->x_axis == SPHSTAB_MAP_AXIS_THETA || s->x_axis == SPHSTAB_MAP_AXIS_K) {
    v = mp->xs;
    n = s->nx;
  } else {
    v = mp->ys;
    n = s->ny;
  }
  for (i = 0; i < n; i++) { /* in 1D the direction is +-1 */
    double t = fabs(remainder(u * v[i], 2.0 * SPHSTAB__PI));
    hits += t == 0.0 || t == SPHSTAB__PI;
  }
  return (double)hits / (double)n;
}

/* 1 if cells of one column change the state (strain, scheme or dt axes). */
static int state_per_cell(const sphstab_map_plan *mp)
{
  static const int state_axes[] = {SPHSTAB_MAP_AXIS_STRAIN, SPHSTAB_MAP_AXIS_AS_EPSILON,
                                   SPHSTAB_MAP_AXIS_BACKGROUND_PRESSURE, SPHSTAB_MAP_AXIS_CFL,
                                   SPHSTAB_MAP_AXIS_DT};
  size_t i;
  for (i = 0; i < sizeof state_axes / sizeof state_axes[0]; i++)
    if ((int)mp->spec.y_axis == state_axes[i] || (int)mp->spec.x_axis == state_axes[i])
      return 1;
  return 0;
}

int sphstab_map_plan_cost(const sphstab_map_plan *mp, int threads, double *seconds)
{
  double busy[SPHSTAB__MAX_THREADS], worst = 0.0, fast, state;
  size_t t, nt, ix, iy, iy0, iy1;
  int parts, one, p, images = 0;
  if (mp == NULL || seconds == NULL)
    return SPHSTAB_EINVAL;
  if (threads < 0)
    return SPHSTAB_EDOM;
  nt = sphstab_map_plan_tasks(mp);
  parts = sphstab__map_threads(threads, nt);
  one = sphstab__map_one_mode(mp);
  fast = fast_share(mp);
  state = state_per_cell(mp) ? STATE_SECONDS : 0.0;
  for (p = 0; p < parts; p++)
    busy[p] = 0.0;
  for (t = 0; t < nt; t++) {
    const sphstab_kernel *k = NULL;
    double h = 0.0, cell = 0.0, sum = 0.0;
    sphstab__map_task(mp, t, &ix, &iy0, &iy1);
    for (iy = iy0; iy < iy1; iy++) {
      sphstab_map_point pt;
      sphstab_params q;
      scene_cost c;
      sphstab_map_plan_point(mp, ix, iy, &pt);
      q = sphstab__map_cell_params(mp, &pt);
      if (iy == iy0 || q.kernel != k || q.h != h) { /* a new scene, as sphstab_map_eval plans it */
        if (images == 0)
          images = one ? 1 : images_of(&q);
        scene_costs(&q, one, images, &c);
        cell = cell_seconds(&c, mp->spec.what, one, fast) + state + CELL_SECONDS;
        sum += c.plan;
        k = q.kernel;
        h = q.h;
      } else if (iy == iy0 + 1 && (int)mp->spec.y_axis != SPHSTAB_MAP_AXIS_H_OVER_DX &&
                 (int)mp->spec.y_axis != SPHSTAB_MAP_AXIS_KERNEL) {
        sum += cell * (double)(iy1 - iy); /* the rest of the column: the same geometry */
        break;
      }
      sum += cell;
    }
    busy[t % (size_t)parts] += sum;
  }
  for (p = 0; p < parts; p++)
    worst = busy[p] > worst ? busy[p] : worst;
  *seconds = worst;
  return SPHSTAB_OK;
}
