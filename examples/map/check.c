/* check.c: stability_map before and after computing: cell parameters, work estimate, failures. */
#include <math.h>
#include <string.h>

#include "map.h"

/* Seconds per shell term of sphstab_cell_cost on the development machine
 * (docs/api.md, "Map cells"). */
#define SECONDS_PER_TERM 5e-9

const char *map_option_of(const options *o, const char *field)
{
  static const struct {
    const char *field, *option;
  } opts[] = {{"h", "--hdx"},     {"alpha", "--alpha"},     {"epsilon", "--epsilon"},
              {"dt", "--cfl"},    {"dim", "--dim"},         {"lattice", "--lattice"},
              {"form", "--form"}, {"density", "--density"}, {"kernel", "--kernel"}};
  size_t i;
  if (field == NULL)
    return NULL;
  if (map_scheme_option_of(field) != NULL)
    return map_scheme_option_of(field);
  if (strcmp(field, "rho0") == 0 || strcmp(field, "bulk_modulus") == 0) {
    if (o->action == ACT_REPORT)
      return (o->given & GIVEN_STRESS) ? "--stress and --sound-speed" : "--at-strain";
    return o->map == MAP_STRAIN ? "--strain" : "--at-strain";
  }
  if (strcmp(field, "dt") == 0 && (o->given & GIVEN_DT))
    return "--dt";
  for (i = 0; i < sizeof opts / sizeof opts[0]; i++) {
    if (strcmp(field, opts[i].field) == 0)
      return opts[i].option;
  }
  return NULL;
}

void map_explain_params(const options *o, const sphstab_params *p, int status, const char *where)
{
  const char *field = NULL, *reason = NULL, *opt;
  sphstab_params q = *p;
  int st;
  q.dt = 1.0; /* the map's dt is derived; its own failures are reported by planning */
  st = sphstab_params_check_field(&q, &field, &reason);
  opt = map_option_of(o, field);
  fprintf(stderr, "stability_map: %s%s%s cannot be analysed: ", opt ? opt : "", opt ? ": " : "",
          where);
  if (st != SPHSTAB_OK) {
    fprintf(stderr, "%s", reason);
    if (strcmp(field, "h") == 0 && p->dim == 1) /* in 2D/3D the reason names the bound */
      fprintf(stderr, "; kernel %s accepts h/dx below %.17g", sphstab_kernel_name(p->kernel),
              sphstab_h_over_dx_limit(p->kernel));
    fprintf(stderr, " [sphstab_params.%s]\n", field);
  } else {
    fprintf(stderr, "%s\n", sphstab_strerror(status));
  }
}

void map_explain_failure(const options *o, const task_result *r)
{
  char where[256], h[40], e[40], t[40];
  const sphstab_kernel *k = map_kernel(o, r->iy);
  double hdx = map_hdx(o, r->ix), strain = map_strain(o, r->iy);
  sphstab_params p = map_params(o, k, hdx, strain, 1.0, r->iy);
  const char *row = o->map == MAP_THETA                 ? ", theta = "
                    : o->map == MAP_AS_EPSILON          ? ", as_epsilon = "
                    : o->map == MAP_BACKGROUND_PRESSURE ? ", background pressure = "
                                                        : "";
  map_format_double(h, sizeof h, hdx);
  map_format_double(e, sizeof e, strain);
  map_format_double(t, sizeof t, map_y(o, r->iy));
  snprintf(where, sizeof where, "the scene of kernel %s at h/dx = %s, strain = %s%s%s",
           sphstab_kernel_name(k), h, e, row, *row ? t : "");
  map_explain_params(o, &p, r->status, where);
}

int map_validate(const options *o, task_result *res)
{
  long t, iy, ntask = map_task_count(o);
  for (t = 0; t < ntask; t++) {
    long ix = o->map == MAP_KERNEL ? t % o->nx : t;
    long iy0 = o->map == MAP_KERNEL ? t / o->nx : 0;
    long iy1 = o->map == MAP_KERNEL ? iy0 + 1 : o->ny;
    for (iy = iy0; iy < iy1; iy++) {
      sphstab_params p =
          map_params(o, map_kernel(o, iy), map_hdx(o, ix), map_strain(o, iy), 1.0, iy);
      int st = sphstab_params_check(&p);
      if (st != SPHSTAB_OK) {
        res->status = st;
        res->ix = ix;
        res->iy = iy;
        return st;
      }
    }
  }
  return SPHSTAB_OK;
}

/* Seconds as "12 s", "3.4 min", "5.6 h" or "7.8 days". */
static void human_time(double s, char *buf, size_t size)
{
  if (s < 120.0)
    snprintf(buf, size, "%.2g s", s);
  else if (s < 7200.0)
    snprintf(buf, size, "%.2g min", s / 60.0);
  else if (s < 172800.0)
    snprintf(buf, size, "%.2g h", s / 3600.0);
  else
    snprintf(buf, size, "%.2g days", s / 86400.0);
}

int map_check_work(const options *o, long threads)
{
  double total = 0.0, pi = M_PI, secs;
  long t, ntask = map_task_count(o);
  double most = 0.0;
  char when[32];
  for (t = 0; t < ntask; t++) {
    long ix = o->map == MAP_KERNEL ? t % o->nx : t, iy = o->map == MAP_KERNEL ? t / o->nx : 0;
    const sphstab_kernel *k = map_kernel(o, iy);
    double hdx = map_hdx(o, ix), plan = 0.0, per_cell = 0.0,
           rows = o->map == MAP_KERNEL ? 1.0 : (double)o->ny;
    /* The last row: on --map as-epsilon the one with artificial stress. */
    sphstab_params p = map_params(o, k, hdx, map_strain(o, iy), 1.0,
                                  o->map == MAP_KERNEL ? iy : o->ny - 1);
    const double *theta = map_one_mode(o) ? &pi : NULL; /* the cost model reads no mode */
    if (sphstab_cell_cost(&p, theta, map_mask(o), &plan, &per_cell) == SPHSTAB_OK)
      total += plan + rows * per_cell;
    most = hdx > most ? hdx : most;
  }
  if (o->with_remedy)
    total *= 2.0; /* the map without the remedy too */
  secs = total * SECONDS_PER_TERM / (double)(threads > 0 ? threads : 1);
  if (secs <= o->max_time)
    return 0;
  human_time(secs, when, sizeof when);
  fprintf(stderr,
          "stability_map: this map would take about %s (%.3g s) by the library's estimate\n"
          "(sphstab_cell_cost: %ld cells, h/dx up to %g, %ld thread%s), more than\n"
          "--max-time %g s.  Pass --max-time %.0f or more to run it anyway, or ask for\n"
          "fewer --cols or --rows or a smaller h/dx.\n",
          when, secs, o->nx * o->ny, most, threads, threads == 1 ? "" : "s", o->max_time,
          ceil(secs));
  return 2;
}

long map_warn_no_neighbours(const options *o, const cell *cells)
{
  long i, n = o->nx * o->ny, lonely = 0;
  double top = 0.0;
  for (i = 0; i < n; i++) {
    if (cells[i].lonely) {
      double hdx = map_hdx(o, i % o->nx);
      lonely++;
      top = hdx > top ? hdx : top;
    }
  }
  if (lonely > 0)
    fprintf(stderr,
            "stability_map: warning: %ld of %ld cells (h/dx up to %g) have no neighbour within\n"
            "the kernel's support (kappa h < dx): their particles do not interact, and what\n"
            "the map shows there says nothing about SPH.\n",
            lonely, n, top);
  return lonely;
}
