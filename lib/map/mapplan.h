/* mapplan.h: the map plan shared by mapplan.c (spec, grid, points, check), mapeval.c (cells over threads) and mapcost.c (the cost model) (not installed). */
#ifndef SPHSTAB_MAPPLAN_H
#define SPHSTAB_MAPPLAN_H

#include "core/internal.h"

/*
 * Built on the public API (sphstab/analysis.h, kernel.h, map.h), lib/core's
 * helpers and the plan's O(1) state updates (plan/scene.h, for the cells
 * of mapeval.c): the plan is the template, the resolved spec and the
 * grid, and nothing of a scene.  A cell's scene is the template with the
 * fields of sphstab_map_point changed (mapplan.c's cell_params), so that
 * the check, the evaluation and the cost model build the same scene.
 */
struct sphstab_map_plan {
  sphstab_params scene;  /* the template (its kernel resolved: never NULL) */
  sphstab_map_spec spec; /* resolved: nx, ny, unit vectors; x_values, y_values = xs, ys */
  double *xs, *ys;       /* the grid, in the axes' units */
  double *hdx;           /* the library's h/dx of h/dx point i and kernel point k at
                            hdx[i * nker + k] (another h convention), else NULL */
  size_t nker;           /* the points of the kernel axis (1 without one) */
  int cell_tasks;        /* 1: a task is a cell (both axes change the geometry); 0 a column */
};

/* The value of axis a (SPHSTAB_MAP_AXIS_*) at cell (ix, iy), and whether the
 * map has it. */
SPHSTAB_HIDDEN int sphstab__map_value(const sphstab_map_plan *mp, int axis, size_t ix, size_t iy,
                                      double *v);
/* The scene parameters of cell (ix, iy) as the map plans it: the template
 * with the point's kernel, h, as_epsilon, background pressure and, when
 * given, dt (1 when it follows the state); rho0 and K the template's. */
SPHSTAB_HIDDEN sphstab_params sphstab__map_cell_params(const sphstab_map_plan *mp,
                                                       const sphstab_map_point *pt);
/* 1 if the cell's mode is given (a mode axis or one_mode). */
SPHSTAB_HIDDEN int sphstab__map_one_mode(const sphstab_map_plan *mp);
/* Task t's cells: columns ix0..ix1-1 (one) and rows iy0..iy1-1. */
SPHSTAB_HIDDEN void sphstab__map_task(const sphstab_map_plan *mp, size_t t, size_t *ix, size_t *iy0,
                                      size_t *iy1);
/* The cost model (mapcost.c) of one scene of p (checked), in seconds: its
 * plan, and one cell of mask what at the mode theta (NULL: every mode). */
SPHSTAB_HIDDEN int sphstab__map_cost_params(const sphstab_params *p, const double *theta,
                                            unsigned what, double *plan, double *cell);
/* sphstab_cell_cost's unit: 5 ns, a pass of the 1D shell loop on the machine of 0.1.0. */
#define SPHSTAB__MAP_SECONDS_PER_TERM 5e-9
/* sphstab_map_eval, with reuse 0 planning every task's scenes alone (as
 * before the columns shared their geometries: the tests' reference), and
 * the geometries the map planned (scenes with a neighbour table of their
 * own, each planning its zone grid at most once) in *planned (NULL
 * allowed). */
SPHSTAB_HIDDEN int sphstab__map_eval_reuse(const sphstab_map_plan *mp, int threads,
                                           sphstab_map_cell *cells, size_t count,
                                           sphstab_map_error *error,
                                           void (*progress)(void *ctx, size_t done, size_t total),
                                           void *ctx, int reuse, size_t *planned);
/* The number of threads a map of ntask tasks uses for `threads`. */
SPHSTAB_HIDDEN int sphstab__map_threads(int threads, size_t ntask);

#endif
