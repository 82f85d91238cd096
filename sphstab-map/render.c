/* render.c: sphstab-map's outputs, the library's: the CSV row by row (sphstab_map_csv_row), the terminal map and the gnuplot matrix (sphstab_map_text, sphstab_map_matrix; sphstab/report.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

int cli_csv_open(const map *m, cli_csv *c)
{
  int st;
  memset(c, 0, sizeof *c);
  c->m = m;
  if ((c->w = sphstab_map_csv_alloc(m->plan, m->o->with_remedy, &st)) == NULL) {
    fprintf(stderr, PROG ": the CSV: %s\n", sphstab_strerror(st));
    return 1;
  }
  sphstab_map_csv_header(c->w, c->buf, sizeof c->buf, &c->len);
  return 0;
}

/* c's buffer to stdout; 0, or 1 with errno kept in c->err. */
static int flush_csv(cli_csv *c)
{
  size_t n = c->len;
  c->len = 0;
  if (n == 0 || (fwrite(c->buf, 1, n, stdout) == n && !ferror(stdout)))
    return 0;
  c->err = errno;
  return 1;
}

int cli_csv_rows(void *ctx, size_t iy0, size_t iy1)
{
  cli_csv *c = (cli_csv *)ctx;
  const map *m = c->m;
  size_t i, n = iy1 * m->nx, row;
  for (i = iy0 * m->nx; i < n; i++) {
    if (c->len > sizeof c->buf - SPHSTAB_MAP_CSV_ROW_SIZE && flush_csv(c) != 0)
      return 1;
    sphstab_map_csv_row(c->w, i, &m->cells[i], m->cells0 != NULL ? &m->cells0[i] : NULL,
                        c->buf + c->len, sizeof c->buf - c->len, &row);
    c->len += row;
  }
  return flush_csv(c); /* whole rows: a map that fails later ends at a row's end */
}

void cli_csv_close(cli_csv *c)
{
  sphstab_map_csv_free(c->w);
  c->w = NULL;
}

/* The CSV of the computed map, the library's rows written in blocks; 0,
 * or 1 after a message when the writer cannot be had (a failed write:
 * main.c's finish). */
static int print_csv(const map *m)
{
  static cli_csv c;
  if (cli_csv_open(m, &c) != 0)
    return 1;
  (void)cli_csv_rows(&c, 0, m->ny);
  cli_csv_close(&c);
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
