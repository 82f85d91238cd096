/* render.c: sphstab-map's outputs, the library's: the CSV row by row (sphstab_map_csv_row), the terminal map and the gnuplot matrix (sphstab_map_text, sphstab_map_matrix; sphstab/report.h). */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

/* The CSV, the library's rows written in blocks; 0, or 1 after a message
 * when the writer cannot be had. */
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

/* The terminal map or the matrix (the library's text, its length asked
 * first); 0, or 1 after a message. */
static int print_text(const map *m, const sphstab_map_view *v, char *buf, size_t size,
                      size_t *len)
{
  return m->o->format == FMT_MATRIX ? sphstab_map_matrix(m->plan, v, m->cells, buf, size, len)
                                    : sphstab_map_text(m->plan, v, m->cells, m->cells0, buf, size,
                                                       len);
}

int cli_print(const map *m)
{
  const options *o = m->o;
  sphstab_map_view v;
  size_t len = 0;
  char *buf = NULL;
  int st;
  if (o->format == FMT_CSV)
    return print_csv(m);
  sphstab_map_view_init(&v);
  v.show = (sphstab_map_show)o->show;
  v.color = o->color < 0 ? isatty(STDOUT_FILENO) && getenv("NO_COLOR") == NULL : o->color;
  v.prestress = (sphstab_prestress)o->prestress;
  memcpy(v.prestress_axis, o->prestress_axis, sizeof v.prestress_axis);
  v.prestress_magnitude = o->prestress_mag;
  if ((st = print_text(m, &v, NULL, 0, &len)) == SPHSTAB_OK &&
      (buf = (char *)malloc(len + 1)) == NULL)
    st = SPHSTAB_ENOMEM;
  if (st == SPHSTAB_OK && (st = print_text(m, &v, buf, len + 1, &len)) == SPHSTAB_OK)
    fwrite(buf, 1, len, stdout);
  free(buf);
  if (st == SPHSTAB_OK)
    return 0;
  fprintf(stderr, PROG ": the map's text: %s\n", sphstab_strerror(st));
  return 1;
}
