/* term.c: sphstab-map's terminal map: glyphs, colours, axes of grid values. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"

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

/* The character and colour of cell i. */
static char glyph(const map *m, double step, size_t i, const char **color)
{
  const sphstab_map_cell *c = &m->cells[i];
  int code = cli_code(m, c), one = cli_one_mode(m->o), d;
  double g = cli_shown_growth(m, c);
  const char *w = m->o->with_remedy ? cli_remedy_word(m, i) : "same";
  *color = colors[code];
  if (w[0] == 'h') { /* a cell pair the remedy changes: helps or hurts */
    *color = w[1] == 'e' ? "\033[1;32m" : "\033[1;35m";
    return w[1] == 'e' ? '+' : '!';
  }
  if (code == SPHSTAB_MAP_CODE_UNSTABLE && (one || m->o->with_remedy))
    *color = C_RED; /* a map of one mode a cell: unstable is U, wherever */
  switch (m->o->with_remedy ? SHOW_VERDICT : m->o->show) {
  case SHOW_GROWTH:
    *color = !(g > 0.0) ? C_GREEN : digit(1, g, step) <= 3 ? C_YELLOW : C_RED;
    return !(g > 0.0) ? '.' : "0123456789"[digit(1, g, step)];
  case SHOW_DTMAX:
    d = digit(0, c->dt_max_cfl, step);
    *color = code == SPHSTAB_MAP_CODE_UNSTABLE || code == SPHSTAB_MAP_CODE_2DX ? C_RED
             : !isfinite(c->dt_max_cfl)                                        ? "\033[36m"
             : code == SPHSTAB_MAP_CODE_UNSTABLE_DT                            ? C_YELLOW
                                                    : C_GREEN; /* within the chosen CFL number */
    return code == SPHSTAB_MAP_CODE_UNSTABLE || code == SPHSTAB_MAP_CODE_2DX ? 'U'
           : !isfinite(c->dt_max_cfl)                                        ? '*'
                                                                             : "0123456789"[d];
  case SHOW_CRITERION:
    *color = c->criterion_sign > 0 ? C_RED : c->criterion_sign == 0 ? C_YELLOW : C_GREEN;
    return "-0+"[c->criterion_sign + 1];
  default:
    return code == SPHSTAB_MAP_CODE_UNSTABLE && one ? 'U' : ".-uUt"[code];
  }
}

/* The row's value as the program has always computed it (radians for the
 * modes, divided by pi again for the label). */
static double y_value(const map *m, size_t iy)
{
  sphstab_map_point pt;
  sphstab_map_plan_point(m->plan, 0, iy, &pt);
  return cli_y_in_pi(m->o) ? M_PI * pt.y : pt.y;
}

/* Row labels: fixed decimals, as few as tell the rows apart and print each
 * value exactly to 1e-9 of a row step (0.025 is "0.025", not "0.03"). */
static int row_decimals(const map *m, double step, double lo)
{
  double q = m->ny > 1 ? step : fabs(lo), tol = 1e-9 * (q > 0.0 ? q : 1.0);
  int d = q > 0.0 ? (int)ceil(-log10(q) - 1e-9) : 2;
  size_t iy;
  for (d = d < 1 ? 1 : d; d < 12; d++) {
    char buf[64];
    for (iy = 0; iy < m->ny; iy++) {
      double v = cli_y_in_pi(m->o) ? y_value(m, iy) / M_PI : y_value(m, iy);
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
static void row_label(const map *m, double step, size_t iy, int d, char *buf, size_t size)
{
  double v = y_value(m, iy);
  if (m->o->map == MAP_KERNEL)
    snprintf(buf, size, "%s", sphstab_kernel_name(sphstab_kernel_get(iy)));
  else if (cli_y_in_pi(m->o))
    snprintf(buf, size, "%.*f", d, fabs(v) <= 1e-9 * step * M_PI ? 0.0 : v / M_PI);
  else if (fabs(v) <= 1e-9 * step)
    snprintf(buf, size, " %.*f", d, 0.0);
  else
    snprintf(buf, size, m->o->map >= MAP_AS_EPSILON ? "%.*f" : "%+.*f", d, v);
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
static void print_x_axis(const map *m, const sphstab_map_spec *s, int lw)
{
  static char rule[SPHSTAB_MAP_MAX_AXIS + 2], labels[SPHSTAB_MAP_MAX_AXIS + 64];
  static const double tries[] = {5.0, 10.0, 4.0, 3.0, 2.0};
  long n = (long)s->nx, end = -1;
  const char *name = cli_x_name(m->o);
  size_t i;
  int placed = 0;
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
  printf("%*s +%s\n", lw, "", rule);
  /* The axis name after the labels, or below their end past 80 columns. */
  if (lw + 2 + (long)strlen(labels) + 2 + (long)strlen(name) <= 80)
    printf("%*s  %s  %s\n", lw, "", labels, name);
  else
    printf("%*s  %s\n%*s\n", lw, "", labels, (int)(lw + 2 + n), name);
}

void cli_print_term(const map *m)
{
  const options *o = m->o;
  sphstab_map_spec s;
  size_t ix, iy, k, n = m->nx * m->ny;
  int lw = (int)strlen(cli_y_name(o)), d, top, growth = o->show == SHOW_GROWTH;
  int color = o->color < 0 ? isatty(STDOUT_FILENO) && getenv("NO_COLOR") == NULL : o->color;
  double vmax = 0.0, step, ystep;
  char label[64];
  sphstab_map_plan_spec(m->plan, &s);
  ystep = m->ny > 1 ? (s.y_hi - s.y_lo) / (double)(m->ny - 1) : 1.0;
  d = row_decimals(m, ystep, s.y_lo);
  for (k = 0; k < n; k++) {
    double v = growth ? cli_shown_growth(m, &m->cells[k]) : m->cells[k].dt_max_cfl;
    vmax = isfinite(v) && v > vmax ? v : vmax;
  }
  step = nice_step(vmax / (growth ? 9.0 : 10.0));
  top = digit(growth, vmax, step);
  for (iy = 0; iy < m->ny; iy++) {
    row_label(m, ystep, iy, d, label, sizeof label);
    lw = (int)strlen(label) > lw ? (int)strlen(label) : lw;
  }
  cli_header(m);
  printf("%s\n", cli_y_name(o));
  for (k = 0; k < m->ny; k++) { /* the kernel map in table order, the others y upwards */
    const char *cur = NULL;
    iy = o->map == MAP_KERNEL ? k : m->ny - 1 - k;
    row_label(m, ystep, iy, d, label, sizeof label);
    printf("%*s |", lw, label);
    for (ix = 0; ix < m->nx; ix++) {
      const char *col;
      char ch = glyph(m, step, iy * m->nx + ix, &col);
      if (color && col != cur)
        fputs(cur = col, stdout);
      putchar(ch);
    }
    printf("%s\n", color ? C_RESET : "");
  }
  print_x_axis(m, &s, lw);
  putchar('\n');
  cli_legend(m, step, vmax, top);
}
