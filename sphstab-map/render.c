/* render.c: sphstab-map's CSV and gnuplot matrix, numbers in their shortest exact form; the cell codes. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

void cli_format_double(char *buf, size_t size, double x)
{
  int prec;
  for (prec = 15; prec < 17; prec++) {
    snprintf(buf, size, "%.*g", prec, x);
    if (strtod(buf, NULL) == x)
      return;
  }
  snprintf(buf, size, "%.17g", x); /* always reads back (or NaN) */
}

int cli_code(const map *m, const sphstab_map_cell *c)
{
  const options *o = m->o;
  /* Which unstable: the 2 dx mode (in 2D/3D the criterion's zone-boundary
   * modes), or another; the zone and direction maps say only that their
   * mode grows. */
  int two_dx = o->map == MAP_ZONE || o->map == MAP_DIRECTION ? 0
               : o->map == MAP_THETA                         ? c->theta[0] == M_PI
                                                             : o->theta_pi || c->criterion_sign > 0;
  return c->verdict == SPHSTAB_CELL_UNSTABLE      ? (two_dx ? CODE_2DX : CODE_OTHER)
         : c->verdict == SPHSTAB_CELL_UNSTABLE_DT ? CODE_DT
         : c->verdict == SPHSTAB_CELL_MARGINAL    ? CODE_MARGINAL
                                                  : CODE_STABLE;
}

double cli_shown_growth(const map *m, const sphstab_map_cell *c)
{
  return cli_code(m, c) <= CODE_MARGINAL ? 0.0 : c->growth;
}

/* The danger of a code: 0 stable, 1 marginal, 2 unstable at this dt, 3 for every dt. */
static int danger(int code) { return code == CODE_DT ? 2 : code >= CODE_OTHER ? 3 : code; }

const char *cli_remedy_word(const map *m, size_t i)
{
  int d0 = danger(cli_code(m, &m->cells0[i])), d1 = danger(cli_code(m, &m->cells[i]));
  return d1 < d0 ? "helps" : d1 > d0 ? "hurts" : "same";
}

/* ",x" for each of n numbers, then ",word" unless word is NULL. */
static void csv(size_t n, const double *x, const char *word)
{
  char buf[40];
  size_t i;
  for (i = 0; i < n; i++) {
    cli_format_double(buf, sizeof buf, x[i]);
    printf(",%s", buf);
  }
  if (word != NULL)
    printf(",%s", word);
}

static void print_csv(const map *m)
{
  static const char *const verdicts[] = {"stable", "marginal", "unstable", "unstable",
                                         "unstable-dt"};
  const options *o = m->o;
  const sphstab_params *p = &o->p;
  int dim = p->dim, schemes = !cli_schemes_default(o),
      given = o->h_convention && o->map != MAP_ZONE;
  size_t i;
  /* In 2D/3D theta is the mode's x component and the others follow at the
   * end, so that the 1D columns keep their places. */
  printf("map,theta_mode,kernel,form,density,alpha,epsilon,cfl,h_over_dx,strain,theta,verdict,"
         "criterion,criterion_sign,growth,dtmax_cfl,scene_verdict,dim,lattice%s%s%s%s\n",
         dim == 3   ? ",theta_y,theta_z"
         : dim == 2 ? ",theta_y"
                    : "",
         schemes ? ",as_epsilon,as_epsilon_c,as_n,as_dp,as_frozen,xsph_epsilon,eos,gamma,"
                   "background_pressure,integrator"
                 : "",
         o->with_remedy ? ",verdict_without,scene_verdict_without,growth_without,"
                          "dtmax_cfl_without,remedy"
                        : "",
         given ? ",hdx_given" : "");
  for (i = 0; i < m->nx * m->ny; i++) {
    const sphstab_map_cell *c = &m->cells[i], *c0 = o->with_remedy ? &m->cells0[i] : NULL;
    sphstab_map_point pt;
    double a[6];
    sphstab_map_plan_point(m->plan, i % m->nx, i / m->nx, &pt);
    printf("%s,%s,%s,%s,%s", kind_names[o->map],
           o->theta_pi       ? "pi"
           : cli_one_mode(o) ? "fixed"
                             : "max",
           sphstab_kernel_name(pt.kernel), cli_enum(SPHSTAB_ENUM_FORM, p->form),
           cli_density_name(m));
    a[0] = p->alpha, a[1] = p->epsilon, a[2] = o->cfl, a[3] = pt.h_over_dx, a[4] = pt.strain;
    a[5] = o->theta_pi ? M_PI : c->theta[0];
    csv(6, a, verdicts[cli_code(m, c)]);
    csv(1, &c->criterion, NULL);
    printf(",%d", c->criterion_sign);
    a[0] = c->growth, a[1] = c->dt_max_cfl;
    csv(2, a, cli_enum(SPHSTAB_ENUM_VERDICT, c->scene_verdict));
    printf(",%d,%s", dim, cli_lattice_name(o));
    csv((size_t)(dim - 1), c->theta + 1, NULL);
    if (schemes) {
      a[0] = pt.as_epsilon, a[1] = p->as_epsilon_c, a[2] = p->as_n, a[3] = p->as_dp;
      csv(4, a, NULL);
      printf(",%d", p->as_frozen);
      csv(1, &p->xsph_epsilon, cli_enum(SPHSTAB_ENUM_EOS, p->eos));
      a[0] = p->gamma, a[1] = pt.background_pressure;
      csv(2, a, cli_enum(SPHSTAB_ENUM_INTEGRATOR, p->integrator));
    }
    if (c0 != NULL) {
      printf(",%s,%s", verdicts[cli_code(m, c0)],
             cli_enum(SPHSTAB_ENUM_VERDICT, c0->scene_verdict));
      a[0] = c0->growth, a[1] = c0->dt_max_cfl;
      csv(2, a, cli_remedy_word(m, i));
    }
    if (given)
      csv(1, &pt.x, NULL);
    printf("\n");
  }
}

/* The value of a cell in the matrix output. */
static double matrix_value(const map *m, const sphstab_map_cell *c)
{
  switch (m->o->show) {
  case SHOW_GROWTH:
    return cli_shown_growth(m, c);
  case SHOW_DTMAX:
    return c->dt_max_cfl;
  case SHOW_CRITERION:
    return (double)c->criterion_sign;
  default:
    return (double)cli_code(m, c);
  }
}

static void print_matrix(const map *m)
{
  size_t ix, iy;
  sphstab_map_point pt;
  cli_matrix_comments(m);
  printf("%zu", m->nx);
  for (ix = 0; ix < m->nx; ix++) {
    sphstab_map_plan_point(m->plan, ix, 0, &pt);
    printf(" %.10g", m->o->map == MAP_ZONE ? M_PI * pt.x : pt.x);
  }
  for (iy = 0; iy < m->ny; iy++) {
    sphstab_map_plan_point(m->plan, 0, iy, &pt);
    printf("\n%.10g", cli_y_in_pi(m->o) ? M_PI * pt.y : pt.y);
    for (ix = 0; ix < m->nx; ix++)
      printf(" %.10g", matrix_value(m, &m->cells[iy * m->nx + ix]));
  }
  printf("\n");
}

void cli_print(const map *m)
{
  if (m->o->format == FMT_CSV)
    print_csv(m);
  else if (m->o->format == FMT_MATRIX)
    print_matrix(m);
  else
    cli_print_term(m);
}
