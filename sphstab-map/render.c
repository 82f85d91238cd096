/* render.c: sphstab-map's CSV and gnuplot matrix, the rows, numbers and cell codes the library's (sphstab/report.h). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>

#include "cli.h"

int cli_code(const map *m, const sphstab_map_cell *c) { return sphstab_map_cell_code(m->plan, c); }

double cli_shown_growth(const map *m, const sphstab_map_cell *c)
{
  return cli_code(m, c) <= SPHSTAB_MAP_CODE_MARGINAL ? 0.0 : c->growth;
}

const char *cli_remedy_word(const map *m, size_t i)
{
  return sphstab_map_remedy_effect(m->plan, &m->cells[i], &m->cells0[i]);
}

/* The CSV, the library's rows (sphstab_map_csv_row) written in blocks; 0,
 * or 1 after a message when the writer cannot be had. */
static int print_csv(const map *m)
{
  static char buf[1 << 16];
  size_t i, n = m->nx * m->ny, len = 0, row;
  int st;
  sphstab_map_csv *w = sphstab_map_csv_alloc(m->plan, m->o->with_remedy, &st);
  if (w == NULL) {
    fprintf(stderr, PROG ": the CSV: %s\n", sphstab_strerror(st));
    return 1;
  }
  sphstab_map_csv_header(w, buf, sizeof buf, &len);
  for (i = 0; i < n; i++) {
    sphstab_map_csv_row(w, i, &m->cells[i], m->cells0 != NULL ? &m->cells0[i] : NULL, buf + len,
                        sizeof buf - len, &row);
    len += row;
    if (len > sizeof buf - SPHSTAB_MAP_CSV_ROW_SIZE || i + 1 == n) {
      fwrite(buf, 1, len, stdout);
      len = 0;
    }
  }
  sphstab_map_csv_free(w);
  return 0;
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

int cli_print(const map *m)
{
  if (m->o->format == FMT_CSV)
    return print_csv(m);
  if (m->o->format == FMT_MATRIX)
    print_matrix(m);
  else
    cli_print_term(m);
  return 0;
}
