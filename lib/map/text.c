/* text.c: a map as text: sphstab-map's terminal map (glyphs, colours, axes of grid values) and its gnuplot matrix (sphstab/report.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "map/text.h"
#include "sphstab/report.h"

#define C_RED "\033[1;31m"
#define C_YELLOW "\033[33m"
#define C_GREEN "\033[32m"
#define C_RESET "\033[0m"
/* The colours of the codes (SPHSTAB_MAP_CODE_*): green, yellow, magenta, red, bright yellow. */
static const char *const colors[] = {C_GREEN, C_YELLOW, "\033[35m", C_RED, "\033[1;33m"};

/* The smallest of 1, 2, 2.5, 5 times a power of ten that is >= x (x > 0). */
static double nice_step(double x)
{
  static const double mult[] = {1.0, 2.0, 2.5, 5.0, 10.0};
  double p;
  size_t i;
  if (x <= 0.0 || !isfinite(x))
    return 1.0;
  /* cppcheck-suppress invalidFunctionArg ; x > 0 here */
  p = pow(10.0, floor(log10(x)));
  for (i = 0; i < 4 && mult[i] * p < x * (1.0 - 1e-12); i++)
    ;
  return mult[i] * p;
}

/* The digit of v in bins of step (growth: ((d-1) q, d q]; dt_max: [d q, (d+1) q)), 0..9. */
static int digit(int growth, double v, double step)
{
  int d = growth ? (int)ceil(v / step) : (int)floor(v / step);
  return d < growth ? growth : d > 9 ? 9 : d;
}

/* The growth rate a cell shows: 0 where no mode grows at its dt. */
static double shown_growth(const sphstab__map_text *m, const sphstab_map_cell *c)
{
  return sphstab_map_cell_code(m->mp, c) <= SPHSTAB_MAP_CODE_MARGINAL ? 0.0 : c->growth;
}

/* The character and colour of cell i. */
static char glyph(sphstab__map_text *m, double step, size_t i, const char **color)
{
  const sphstab_map_cell *c = &m->cells[i];
  int code = sphstab_map_cell_code(m->mp, c), one = (sphstab__map_y_in_pi(m) || m->theta_pi), d;
  double g = shown_growth(m, c);
  const char *w = (m->cells0 != NULL) ? sphstab_map_remedy_effect(m->mp, c, &m->cells0[i]) : "same";
  *color = colors[code];
  if (w[0] == 'h') { /* a cell pair the remedy changes: helps or hurts */
    *color = w[1] == 'e' ? "\033[1;32m" : "\033[1;35m";
    return w[1] == 'e' ? '+' : '!';
  }
  if (code == SPHSTAB_MAP_CODE_UNSTABLE && (one || (m->cells0 != NULL)))
    *color = C_RED; /* a map of one mode a cell: unstable is U, wherever */
  switch ((m->cells0 != NULL) ? SPHSTAB_MAP_SHOW_VERDICT : m->v->show) {
  case SPHSTAB_MAP_SHOW_GROWTH:
    *color = !(g > 0.0) ? C_GREEN : digit(1, g, step) <= 3 ? C_YELLOW : C_RED;
    return !(g > 0.0) ? '.' : "0123456789"[digit(1, g, step)];
  case SPHSTAB_MAP_SHOW_DTMAX:
    d = digit(0, c->dt_max_cfl, step);
    *color = code == SPHSTAB_MAP_CODE_UNSTABLE || code == SPHSTAB_MAP_CODE_2DX ? C_RED
             : !isfinite(c->dt_max_cfl)                                        ? "\033[36m"
             : code == SPHSTAB_MAP_CODE_UNSTABLE_DT                            ? C_YELLOW
                                                    : C_GREEN; /* within the chosen CFL number */
    return code == SPHSTAB_MAP_CODE_UNSTABLE || code == SPHSTAB_MAP_CODE_2DX ? 'U'
           : !isfinite(c->dt_max_cfl)                                        ? '*'
                                                                             : "0123456789"[d];
  case SPHSTAB_MAP_SHOW_CRITERION:
    *color = c->criterion_sign > 0 ? C_RED : c->criterion_sign == 0 ? C_YELLOW : C_GREEN;
    return "-0+"[c->criterion_sign + 1];
  default:
    return code == SPHSTAB_MAP_CODE_UNSTABLE && one ? 'U' : ".-uUt"[code];
  }
}

/* The row's value as the program has always computed it (radians for the
 * modes, divided by pi again for the label). */
static double y_value(sphstab__map_text *m, size_t iy)
{
  sphstab_map_point pt;
  sphstab_map_plan_point(m->mp, 0, iy, &pt);
  return sphstab__map_y_in_pi(m) ? SPHSTAB__PI * pt.y : pt.y;
}

/* Row labels: fixed decimals, as few as tell the rows apart and print each
 * value exactly to 1e-9 of a row step (0.025 is "0.025", not "0.03"). */
static int row_decimals(sphstab__map_text *m, double step, double lo)
{
  double q = m->ny > 1 ? step : fabs(lo), tol = 1e-9 * (q > 0.0 ? q : 1.0);
  int d = q > 0.0 ? (int)ceil(-log10(q) - 1e-9) : 2;
  size_t iy;
  for (d = d < 1 ? 1 : d; d < 12; d++) {
    char buf[64];
    for (iy = 0; iy < m->ny; iy++) {
      double v = sphstab__map_y_in_pi(m) ? y_value(m, iy) / SPHSTAB__PI : y_value(m, iy);
      snprintf(buf, sizeof buf, "%.*f", d, v);
      if (fabs(strtod(buf, NULL) - v) > tol)
        break;
    }
    if (iy == m->ny)
      break;
  }
  return d;
}

/* A row's label; a zero strain has no sign, nor has a scheme's value. */
static void row_label(sphstab__map_text *m, double step, size_t iy, int d, char *buf, size_t size)
{
  double v = y_value(m, iy);
  if (m->map == MAP_KERNEL)
    snprintf(buf, size, "%s", sphstab_kernel_name(sphstab_kernel_get(iy)));
  else if (sphstab__map_y_in_pi(m))
    snprintf(buf, size, "%.*f", d, fabs(v) <= 1e-9 * step * SPHSTAB__PI ? 0.0 : v / SPHSTAB__PI);
  else if (fabs(v) <= 1e-9 * step)
    snprintf(buf, size, " %.*f", d, 0.0);
  else
    snprintf(buf, size, m->map >= MAP_AS_EPSILON ? "%.*f" : "%+.*f", d, v);
}

/* Ticks at the multiples of step that are columns (to 1e-9 of the column
 * spacing), labels centred below, none touching the previous one; returns
 * the number of ticks placed. */
static int place_ticks(const sphstab_map_spec *s, double step, char *rule, char *labels, long *end)
{
  double gap = (s->x_hi - s->x_lo) / (double)(s->nx - 1), m0 = ceil(s->x_lo / step - 1e-9), v;
  long im, col, start;
  int ticks = 0, len;
  for (im = 0; (v = (m0 + (double)im) * step) <= s->x_hi + 1e-9 * step; im++) {
    char t[32];
    col = lround((v - s->x_lo) / gap);
    if (col < 0 || col >= (long)s->nx || fabs(s->x_values[col] - v) > 1e-9 * gap)
      continue; /* not on a column: a label there would misname it */
    len = snprintf(t, sizeof t, "%g", fabs(v) < 1e-12 * step ? 0.0 : v);
    if ((start = col - len / 2 < 0 ? 0 : col - len / 2) <= *end)
      continue;
    rule[col] = '+';
    memcpy(labels + start, t, (size_t)len);
    *end = start + len;
    ticks++;
  }
  return ticks;
}

/* The x axis: a rule with a '+' at each tick and the values below, at nice
 * values that are grid columns; failing those, the first and last columns. */
static int print_x_axis(sphstab__map_text *m, const sphstab_map_spec *s, int lw)
{
  static const double tries[] = {5.0, 10.0, 4.0, 3.0, 2.0};
  char *rule = (char *)malloc(2 * s->nx + 66), *labels = rule + s->nx + 2;
  long n = (long)s->nx, end = -1;
  const char *name = sphstab__map_x_name(m);
  size_t i;
  int placed = 0;
  if (rule == NULL)
    return SPHSTAB_ENOMEM;
  for (i = 0; n > 1 && s->x_hi > s->x_lo && i < 5 && placed < 2; i++) {
    memset(rule, '-', (size_t)n);
    memset(labels, ' ', (size_t)n + 63);
    end = -1;
    placed = place_ticks(s, nice_step((s->x_hi - s->x_lo) / tries[i]), rule, labels, &end);
  }
  if (placed < 2) { /* the ends, with their own values */
    char t[32];
    int len = snprintf(t, sizeof t, "%g", s->x_lo);
    memset(rule, '-', (size_t)n);
    memset(labels, ' ', (size_t)n + 63);
    rule[0] = '+';
    memcpy(labels, t, (size_t)len);
    end = len;
    if (n > 1) {
      len = snprintf(t, sizeof t, "%g", s->x_hi);
      rule[n - 1] = '+';
      end = n - 1 - len / 2 > end ? n - 1 - len / 2 : end + 1;
      memcpy(labels + end, t, (size_t)len);
      end += len;
    }
  }
  rule[n] = '\0';
  labels[end > n ? end : n] = '\0';
  sphstab__put(&m->t, "%*s +%s\n", lw, "", rule);
  /* The axis name after the labels, or below their end past 80 columns. */
  if (lw + 2 + (long)strlen(labels) + 2 + (long)strlen(name) <= 80)
    sphstab__put(&m->t, "%*s  %s  %s\n", lw, "", labels, name);
  else
    sphstab__put(&m->t, "%*s  %s\n%*s\n", lw, "", labels, (int)(lw + 2 + n), name);
  free(rule);
  return SPHSTAB_OK;
}

/* The terminal map: the header, the rows (y upwards, the kernels in table
 * order), the x axis and the legend. */
static int print_term(sphstab__map_text *m)
{
  const sphstab_map_spec s = m->s;
  size_t ix, iy, k, n = m->nx * m->ny;
  int lw = (int)strlen(sphstab__map_y_name(m)), d, top,
      growth = m->v->show == SPHSTAB_MAP_SHOW_GROWTH;
  int color = m->v->color, st;
  double vmax = 0.0, step, ystep;
  char label[64];
  ystep = m->ny > 1 ? (s.y_hi - s.y_lo) / (double)(m->ny - 1) : 1.0;
  d = row_decimals(m, ystep, s.y_lo);
  for (k = 0; k < n; k++) {
    double v = growth ? shown_growth(m, &m->cells[k]) : m->cells[k].dt_max_cfl;
    vmax = isfinite(v) && v > vmax ? v : vmax;
  }
  step = nice_step(vmax / (growth ? 9.0 : 10.0));
  top = digit(growth, vmax, step);
  for (iy = 0; iy < m->ny; iy++) {
    row_label(m, ystep, iy, d, label, sizeof label);
    lw = (int)strlen(label) > lw ? (int)strlen(label) : lw;
  }
  sphstab__map_header(m);
  sphstab__put(&m->t, "%s\n", sphstab__map_y_name(m));
  for (k = 0; k < m->ny; k++) { /* the kernel map in table order, the others y upwards */
    const char *cur = NULL;
    iy = m->map == MAP_KERNEL ? k : m->ny - 1 - k;
    row_label(m, ystep, iy, d, label, sizeof label);
    sphstab__put(&m->t, "%*s |", lw, label);
    for (ix = 0; ix < m->nx; ix++) {
      const char *col;
      char ch = glyph(m, step, iy * m->nx + ix, &col);
      if (color && col != cur)
        sphstab__put(&m->t, "%s", cur = col);
      sphstab__put(&m->t, "%c", ch);
    }
    sphstab__put(&m->t, "%s\n", color ? C_RESET : "");
  }
  if ((st = print_x_axis(m, &s, lw)) != SPHSTAB_OK)
    return st;
  sphstab__put(&m->t, "\n");
  sphstab__map_legend(m, step, vmax, top);
  return SPHSTAB_OK;
}

/* The value of a cell in the matrix output. */
static double matrix_value(const sphstab__map_text *m, const sphstab_map_cell *c)
{
  switch (m->v->show) {
  case SPHSTAB_MAP_SHOW_GROWTH:
    return shown_growth(m, c);
  case SPHSTAB_MAP_SHOW_DTMAX:
    return c->dt_max_cfl;
  case SPHSTAB_MAP_SHOW_CRITERION:
    return (double)c->criterion_sign;
  default:
    return (double)sphstab_map_cell_code(m->mp, c);
  }
}

/* gnuplot's nonuniform matrix: its comments, nx and the x values, then per
 * row its y value and the cells' (the modes in radians). */
static int print_matrix(sphstab__map_text *m)
{
  size_t ix, iy;
  sphstab_map_point pt;
  sphstab__map_matrix_comments(m);
  sphstab__put(&m->t, "%zu", m->nx);
  for (ix = 0; ix < m->nx; ix++) {
    sphstab_map_plan_point(m->mp, ix, 0, &pt);
    sphstab__put(&m->t, " %.10g", m->map == MAP_ZONE ? SPHSTAB__PI * pt.x : pt.x);
  }
  for (iy = 0; iy < m->ny; iy++) {
    sphstab_map_plan_point(m->mp, 0, iy, &pt);
    sphstab__put(&m->t, "\n%.10g", sphstab__map_y_in_pi(m) ? SPHSTAB__PI * pt.y : pt.y);
    for (ix = 0; ix < m->nx; ix++)
      sphstab__put(&m->t, " %.10g", matrix_value(m, &m->cells[iy * m->nx + ix]));
  }
  sphstab__put(&m->t, "\n");
  return SPHSTAB_OK;
}

/* The checks and the writer common to both texts. */
static int write_text(int (*print)(sphstab__map_text *), const sphstab_map_plan *mp,
                      const sphstab_map_view *view, const sphstab_map_cell *cells,
                      const sphstab_map_cell *without, char *buf, size_t size, size_t *length)
{
  sphstab__map_text m;
  int st;
  if (mp == NULL || view == NULL || cells == NULL || length == NULL || (buf == NULL && size > 0) ||
      (unsigned)view->show >= (unsigned)SPHSTAB_MAP_SHOW_COUNT ||
      (unsigned)view->prestress >= (unsigned)SPHSTAB_PRESTRESS_COUNT)
    return SPHSTAB_EINVAL;
  if ((st = sphstab__map_text_init(&m, mp, view, cells, without, buf, size)) != SPHSTAB_OK ||
      (st = print(&m)) != SPHSTAB_OK)
    return st;
  return sphstab__text_end(&m.t, length);
}

int sphstab_map_text(const sphstab_map_plan *mp, const sphstab_map_view *view,
                     const sphstab_map_cell *cells, const sphstab_map_cell *without, char *buf,
                     size_t size, size_t *length)
{
  return write_text(print_term, mp, view, cells, without, buf, size, length);
}

int sphstab_map_matrix(const sphstab_map_plan *mp, const sphstab_map_view *view,
                       const sphstab_map_cell *cells, char *buf, size_t size, size_t *length)
{
  return write_text(print_matrix, mp, view, cells, NULL, buf, size, length);
}

void sphstab_map_view_init(sphstab_map_view *view)
{
  static const sphstab_map_view d = {.show = SPHSTAB_MAP_SHOW_VERDICT,
                                     .prestress = SPHSTAB_PRESTRESS_NONE,
                                     .prestress_axis = {1.0, 0.0, 0.0}};
  if (view != NULL)
    *view = d;
}
