/* render.c: sphstab-map's CSV and gnuplot matrix, numbers in their shortest exact form; the cell codes. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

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

/* The CSV's rows are built in a buffer and written in blocks; each number is
 * formatted once where it repeats along a row (the previous cell's value
 * of its column of the CSV) or down a column of the map (the cell above's,
 * for maps of at most MEMO_NX columns): the same text, without formatting
 * the same double again. */
#define FIELDS 24
#define MEMO_NX 4096
typedef struct {
  uint64_t bits; /* the double's */
  size_t n;      /* the text's length; 0: none yet */
  char s[32];
} memo;

typedef struct {
  char buf[1 << 16];
  size_t len, ix;          /* bytes in buf; the cell's column of the map */
  size_t f;                /* the next number's field */
  memo last[FIELDS], *col; /* col: FIELDS per column of the map, or NULL */
} csv_out;

static void text(csv_out *w, const char *s)
{
  size_t n = strlen(s);
  memcpy(w->buf + w->len, s, n);
  w->len += n;
}

/* ",x" for each of n numbers, then ",word" unless word is NULL. */
static void csv(csv_out *w, size_t n, const double *x, const char *word)
{
  size_t i;
  for (i = 0; i < n; i++, w->f++) {
    memo *l = &w->last[w->f], *c = w->col != NULL ? &w->col[w->ix * FIELDS + w->f] : l;
    uint64_t b;
    memcpy(&b, &x[i], sizeof b);
    if (l->n == 0 || l->bits != b) {
      if (c->n == 0 || c->bits != b) {
        c->bits = b;
        cli_format_double(c->s, sizeof c->s, x[i]);
        c->n = strlen(c->s);
      }
      *l = *c;
    }
    w->buf[w->len++] = ',';
    memcpy(w->buf + w->len, l->s, sizeof l->s); /* all 32 bytes: buf has room */
    w->len += l->n;
  }
  if (word != NULL) {
    w->buf[w->len++] = ',';
    text(w, word);
  }
}

/* ",x" for each of n numbers, then ",word" unless word is NULL, into s: the
 * fields that are every row's, formatted once. */
static void fixed(char *s, size_t size, size_t n, const double *x, const char *word)
{
  size_t len = strlen(s), i;
  for (i = 0; i < n; i++, len += strlen(s + len)) {
    s[len++] = ',';
    cli_format_double(s + len, size - len, x[i]);
  }
  snprintf(s + len, size - len, "%s%s", word ? "," : "", word ? word : "");
}

static void print_csv(const map *m)
{
  static const char *const signs[] = {"-1", "0", "1"};
  static csv_out out;
  const options *o = m->o;
  const sphstab_params *p = &o->p;
  const sphstab_kernel *k = NULL;
  int dim = p->dim, schemes = !cli_schemes_default(o),
      given = o->h_convention && o->map != MAP_ZONE;
  size_t i, n = m->nx * m->ny, nhead = 0;
  char head[256], mid[160] = "", tail[32], sch[256] = "";
  double a[6] = {p->alpha, p->epsilon, o->cfl, p->as_epsilon_c, p->as_n, p->as_dp};
  csv_out *w = &out;
  memset(w, 0, sizeof *w); /* without the memory of col, the numbers of the row only */
  w->col = m->nx <= MEMO_NX ? (memo *)calloc(m->nx * FIELDS, sizeof(memo)) : NULL;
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
  fixed(mid, sizeof mid, 3, a, NULL);
  snprintf(tail, sizeof tail, ",%d,%s", dim, cli_lattice_name(o));
  fixed(sch, sizeof sch, 3, a + 3, NULL);
  snprintf(sch + strlen(sch), sizeof sch - strlen(sch), ",%d", p->as_frozen);
  fixed(sch, sizeof sch, 1, &p->xsph_epsilon, cli_enum(SPHSTAB_ENUM_EOS, p->eos));
  fixed(sch, sizeof sch, 1, &p->gamma, NULL);
  for (i = 0; i < n; i++) {
    const sphstab_map_cell *c = &m->cells[i], *c0 = o->with_remedy ? &m->cells0[i] : NULL;
    sphstab_map_point pt;
    sphstab_map_plan_point(m->plan, i % m->nx, i / m->nx, &pt);
    if (pt.kernel != k) /* the fields before h/dx: the kernel's own in a kernel map */
      nhead = (size_t)snprintf(head, sizeof head, "%s,%s,%s,%s,%s%s", kind_names[o->map],
                               o->theta_pi       ? "pi"
                               : cli_one_mode(o) ? "fixed"
                                                 : "max",
                               sphstab_kernel_name(k = pt.kernel),
                               cli_enum(SPHSTAB_ENUM_FORM, p->form), cli_density_name(m), mid);
    w->ix = i % m->nx;
    w->f = 0;
    memcpy(w->buf + w->len, head, nhead);
    w->len += nhead;
    a[0] = pt.h_over_dx, a[1] = pt.strain, a[2] = o->theta_pi ? M_PI : c->theta[0];
    csv(w, 3, a, cli_enum(SPHSTAB_ENUM_CELL_VERDICT, (int)c->verdict));
    csv(w, 1, &c->criterion, signs[c->criterion_sign + 1]);
    a[0] = c->growth, a[1] = c->dt_max_cfl;
    csv(w, 2, a, cli_enum(SPHSTAB_ENUM_VERDICT, c->scene_verdict));
    text(w, tail);
    csv(w, (size_t)(dim - 1), c->theta + 1, NULL);
    if (schemes) {
      csv(w, 1, &pt.as_epsilon, NULL);
      text(w, sch);
      csv(w, 1, &pt.background_pressure, cli_enum(SPHSTAB_ENUM_INTEGRATOR, p->integrator));
    }
    if (c0 != NULL) {
      a[0] = c0->growth, a[1] = c0->dt_max_cfl;
      csv(w, 0, a, cli_enum(SPHSTAB_ENUM_CELL_VERDICT, (int)c0->verdict));
      csv(w, 0, a, cli_enum(SPHSTAB_ENUM_VERDICT, c0->scene_verdict));
      csv(w, 2, a, cli_remedy_word(m, i));
    }
    if (given)
      csv(w, 1, &pt.x, NULL);
    w->buf[w->len++] = '\n';
    if (w->len > sizeof w->buf - 4096 || i + 1 == n) {
      fwrite(w->buf, 1, w->len, stdout);
      w->len = 0;
    }
  }
  free(w->col);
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
