/* text.h: a map's text shared by text.c (the terminal map and the gnuplot matrix) and words.c (their headers, legends and comments) (not installed). */
#ifndef SPHSTAB_MAP_TEXT_H
#define SPHSTAB_MAP_TEXT_H

#include "core/text.h"

/*
 * The text of a map is written from its plan, its records and a view
 * (sphstab/report.h): the plan gives the map's kind (sphstab-map's --map,
 * from its axes), the scene, the grid and the spec's strain, cfl, mode and
 * h convention; the view what the cells show and the prestress as given.
 */

/* sphstab-map's maps, by their axes. */
enum {
  MAP_STRAIN,
  MAP_THETA,
  MAP_KERNEL,
  MAP_ZONE,
  MAP_DIRECTION,
  MAP_AS_EPSILON,
  MAP_BACKGROUND_PRESSURE
};

typedef struct {
  const sphstab_map_plan *mp;
  const sphstab_map_view *v;
  const sphstab_map_cell *cells, *cells0; /* cells0: without the remedy, or NULL */
  sphstab_map_spec s;                     /* the plan's, resolved */
  sphstab_params p;                       /* the template, its density resolved */
  size_t nx, ny;
  int map;      /* MAP_* */
  int theta_pi; /* every cell the mode pi (one_mode in 1D) */
  int plane;    /* the 3D zone map of a plane other than the x, y axes: its axes a and b */
  double hdx;   /* the zone map's h/dx */
  sphstab__text t;
} sphstab__map_text;

/* The map's kind and the rest of m from its plan and view: SPHSTAB_OK, or
 * ENOTSUP for a plan that is none of sphstab-map's maps. */
SPHSTAB_HIDDEN int sphstab__map_text_init(sphstab__map_text *m, const sphstab_map_plan *mp,
                                          const sphstab_map_view *v, const sphstab_map_cell *cells,
                                          const sphstab_map_cell *without, char *buf, size_t size);
/* Whether the y axis is a mode, in units of pi (theta, zone, direction). */
SPHSTAB_HIDDEN int sphstab__map_y_in_pi(const sphstab__map_text *m);
/* The names of the axes. */
SPHSTAB_HIDDEN const char *sphstab__map_x_name(const sphstab__map_text *m);
SPHSTAB_HIDDEN const char *sphstab__map_y_name(const sphstab__map_text *m);
/* The terminal header, the legend below the map (with the growth or dt_max
 * digits' step, the largest value and its digit), the matrix's comments. */
SPHSTAB_HIDDEN void sphstab__map_header(sphstab__map_text *m);
SPHSTAB_HIDDEN void sphstab__map_legend(sphstab__map_text *m, double step, double vmax, int top);
SPHSTAB_HIDDEN void sphstab__map_matrix_comments(sphstab__map_text *m);

#endif
