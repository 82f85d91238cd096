/* render.c: stability_map's CSV and gnuplot matrix, numbers in their shortest exact form. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "map.h"

void map_format_double(char *buf, size_t size, double x)
{
  int prec;
  for (prec = 15; prec < 17; prec++) {
    snprintf(buf, size, "%.*g", prec, x);
    if (strtod(buf, NULL) == x)
      return;
  }
  snprintf(buf, size, "%.17g", x); /* always reads back (or NaN) */
}

const char *map_verdict_word(int code)
{
  static const char *const words[] = {"stable", "marginal", "unstable", "unstable", "unstable-dt"};
  return code >= 0 && code <= CODE_DT ? words[code] : "?";
}

static const char *scene_word(int v)
{
  return v == SPHSTAB_UNSTABLE ? "unstable" : v == SPHSTAB_MARGINAL ? "marginal" : "stable";
}

double map_shown_growth(const cell *c) { return c->code <= CODE_MARGINAL ? 0.0 : c->growth; }

/* Numbers of one CSV row, each in its shortest exact form. */
static void csv_numbers(int n, const double *x)
{
  char buf[40];
  int i;
  for (i = 0; i < n; i++) {
    map_format_double(buf, sizeof buf, x[i]);
    printf(",%s", buf);
  }
}

static void print_csv(const options *o, const cell *cells)
{
  const char *mode = o->map == MAP_THETA || o->map == MAP_ZONE || o->map == MAP_DIRECTION ? "fixed"
                     : o->theta_pi                                                        ? "pi"
                                                                                          : "max";
  long ix, iy;
  /* In 2D/3D theta is the mode's x component and the others follow at the
   * end, so that the 1D columns keep their places. */
  printf("map,theta_mode,kernel,form,density,alpha,epsilon,cfl,h_over_dx,strain,theta,verdict,"
         "criterion,criterion_sign,growth,dtmax_cfl,scene_verdict,dim,lattice%s",
         o->dim == 3   ? ",theta_y,theta_z"
         : o->dim == 2 ? ",theta_y"
                       : "");
  map_csv_scheme_header(o); /* nothing when every scheme is at its default */
  printf("\n");
  for (iy = 0; iy < o->ny; iy++) {
    for (ix = 0; ix < o->nx; ix++) {
      const cell *c = &cells[iy * o->nx + ix];
      double a[6];
      a[0] = o->alpha;
      a[1] = o->epsilon;
      a[2] = o->cfl;
      a[3] = map_hdx(o, ix);
      a[4] = map_strain(o, iy);
      a[5] = c->theta;
      printf("%s,%s,%s,%s,%s", map_kind_names[o->map], mode, sphstab_kernel_name(map_kernel(o, iy)),
             map_form_names[o->form], map_density_names[o->density]);
      csv_numbers(6, a);
      printf(",%s", map_verdict_word(c->code));
      csv_numbers(1, &c->crit);
      printf(",%d", (int)c->sign);
      a[0] = c->growth;
      a[1] = c->dtmax;
      csv_numbers(2, a);
      printf(",%s,%d,%s", scene_word(c->scene), o->dim, map_lattice_names[c->lattice]);
      if (o->dim > 1)
        csv_numbers(o->dim - 1, c->thetav + 1);
      map_csv_scheme_row(o, iy, c);
      printf("\n");
    }
  }
}

/* The value of a cell in the matrix output. */
static double matrix_value(const options *o, const cell *c)
{
  switch (o->show) {
  case SHOW_GROWTH:
    return map_shown_growth(c);
  case SHOW_DTMAX:
    return c->dtmax;
  case SHOW_CRITERION:
    return (double)c->sign;
  default:
    return (double)c->code;
  }
}

static void print_matrix(const options *o, const cell *cells)
{
  static const char *const what[] = {
      ("verdict code: 0 stable at this dt, 1 marginal, 2 unstable (not the 2 dx mode), "
       "3 unstable (the 2 dx mode), 4 unstable at this time step (dt > dt_max)"),
      "growth rate ln|lambda_max|/dt in c/dx (0 where no mode grows at this dt)",
      "c dt_max / h (0: unstable for every dt; inf: no limit)",
      "sign of c_T T sum_odd W'' (0: zero to round-off)"};
  /* The same words in 2D/3D and for the maps of one mode a cell. */
  static const char *const verdict_nd =
      ("verdict code: 0 stable at this dt, 1 marginal, 2 unstable (not at the criterion's "
       "zone-boundary modes), 3 unstable (a zone-boundary mode grows), 4 unstable at this "
       "time step (dt > dt_max)");
  static const char *const verdict_mode =
      ("verdict code of the cell's mode: 0 stable at this dt, 1 marginal, 2 unstable "
       "(S(k) has an eigenvalue > 0), 4 unstable at this time step (dt above the mode's limit)");
  static const char *const criterion_nd =
      "sign of the criterion, the largest (c_T T / 4) T(K) at the zone-boundary modes K "
      "(0: zero to round-off)";
  const char *value = what[o->show];
  long ix, iy;
  if (o->map == MAP_ZONE || o->map == MAP_DIRECTION)
    value = o->show == SHOW_VERDICT ? verdict_mode : value;
  else if (o->dim > 1)
    value = o->show == SHOW_VERDICT ? verdict_nd : o->show == SHOW_CRITERION ? criterion_nd : value;
  printf("# sphstab stability_map, gnuplot: plot FILE nonuniform matrix using 1:2:3 with image\n");
  printf("# value: %s\n", value);
  printf("# x: %s; y: %s\n",
         o->map == MAP_ZONE
             ? (o->dim == 3 && (o->given & GIVEN_PLANE) ? "pi a (radians)"
                                                        : "theta_x = k_x dx (radians)")
             : "h/dx",
         o->map == MAP_STRAIN                ? "strain (< 0 tension)"
         : o->map == MAP_THETA               ? "theta = k dx (radians)"
         : o->map == MAP_AS_EPSILON          ? "as_epsilon"
         : o->map == MAP_BACKGROUND_PRESSURE ? "background pressure P_b / K"
         : o->map == MAP_ZONE
             ? (o->dim == 3 && (o->given & GIVEN_PLANE) ? "pi b (radians)"
                                                        : "theta_y = k_y dx (radians)")
         : o->map == MAP_DIRECTION ? "|k| dx (radians)"
                                   : "kernel index");
  if (o->map == MAP_KERNEL) {
    printf("# kernels:");
    for (iy = 0; iy < o->ny; iy++)
      printf(" %ld=%s", iy, sphstab_kernel_name(sphstab_kernel_get((size_t)iy)));
    printf("\n");
  }
  printf("# kernel %s, %s, form %s, density %s, alpha %g, epsilon %g, cfl %g, strain %s\n",
         o->map == MAP_KERNEL ? "(rows)" : sphstab_kernel_name(map_chosen_kernel(o)),
         map_mode_words(o), map_form_names[o->form], map_density_names[o->density], o->alpha,
         o->epsilon, o->cfl, o->map == MAP_STRAIN ? "(rows)" : "fixed");
  if (o->dim > 1)
    printf("# dim %d, lattice %s\n", o->dim, map_lattice_name(o));
  map_nd_matrix_comment(o);
  map_scheme_matrix_comment(o);
  printf("%ld", o->nx);
  for (ix = 0; ix < o->nx; ix++)
    printf(" %.10g", o->map == MAP_ZONE ? M_PI * map_x(o, ix) : map_hdx(o, ix));
  printf("\n");
  for (iy = 0; iy < o->ny; iy++) {
    printf("%.10g", o->map == MAP_KERNEL ? (double)iy : map_y(o, iy));
    for (ix = 0; ix < o->nx; ix++)
      printf(" %.10g", matrix_value(o, &cells[iy * o->nx + ix]));
    printf("\n");
  }
}

void map_print(const options *o, const cell *cells)
{
  if (o->format == FMT_CSV)
    print_csv(o, cells);
  else if (o->format == FMT_MATRIX)
    print_matrix(o, cells);
  else
    map_print_term(o, cells);
}
