/* term.c: stability_map's terminal map: glyphs, colours, axes of grid values, the legend. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "map.h"

#define C_RED "\033[1;31m"
#define C_MAGENTA "\033[35m"
#define C_YELLOW "\033[33m"
#define C_BYELLOW "\033[1;33m"
#define C_GREEN "\033[32m"
#define C_CYAN "\033[36m"
#define C_RESET "\033[0m"

/* The smallest of 1, 2, 2.5, 5 times a power of ten that is >= x (x > 0). */
static double nice_step(double x)
{
  static const double m[] = {1.0, 2.0, 2.5, 5.0, 10.0};
  double p;
  size_t i;
  if (!(x > 0.0) || !isfinite(x))
    return 1.0;
  p = pow(10.0, floor(log10(x)));
  for (i = 0; i < 4; i++) {
    if (m[i] * p >= x * (1.0 - 1e-12))
      return m[i] * p;
  }
  return m[4] * p;
}

typedef struct {
  double step; /* bin width of the numeric quantities */
  double vmax; /* their largest finite value */
  int top;     /* the digit of vmax */
  int color;
} render;

/* The digit of value v in bins of step (growth: ((d-1) q, d q]; dt_max:
 * [d q, (d+1) q)), clamped to 0..9. */
static int digit(const options *o, double v, double step)
{
  int lo = o->show == SHOW_GROWTH ? 1 : 0;
  int d = lo ? (int)ceil(v / step) : (int)floor(v / step);
  return d < lo ? lo : d > 9 ? 9 : d;
}

/* The character and colour of a cell in the terminal map. */
static char glyph(const options *o, const render *rd, const cell *c, const char **color)
{
  static const char glyphs[] = {'.', '-', 'u', 'U', 't'};
  static const char *const colors[] = {C_GREEN, C_YELLOW, C_MAGENTA, C_RED, C_BYELLOW};
  double g;
  if (o->with_remedy) { /* a cell pair: without and with the remedy */
    char ch = map_remedy_glyph(c, color);
    return ch == 'u' && map_one_mode(o) ? 'U' : ch; /* as below */
  }
  switch (o->show) {
  case SHOW_GROWTH:
    g = map_shown_growth(c);
    if (!(g > 0.0)) {
      *color = C_GREEN;
      return '.';
    }
    *color = digit(o, g, rd->step) <= 3 ? C_YELLOW : C_RED;
    return "0123456789"[digit(o, g, rd->step)];
  case SHOW_DTMAX:
    if (c->code == CODE_OTHER || c->code == CODE_2DX) {
      *color = C_RED;
      return 'U';
    }
    if (!isfinite(c->dtmax)) {
      *color = C_CYAN;
      return '*';
    }
    /* Green when the chosen CFL number is within the limit. */
    *color = c->code == CODE_DT ? C_YELLOW : C_GREEN;
    return "0123456789"[digit(o, c->dtmax, rd->step)];
  case SHOW_CRITERION:
    *color = c->sign > 0 ? C_RED : c->sign == 0 ? C_YELLOW : C_GREEN;
    return "-0+"[c->sign + 1];
  default:
    /* A map of one mode a cell: unstable is U wherever it is. */
    if (map_one_mode(o) && c->code == CODE_OTHER) {
      *color = C_RED;
      return 'U';
    }
    *color = colors[c->code];
    return glyphs[c->code];
  }
}

static void print_header(const options *o)
{
  static const char *const what[] = {"verdict at the chosen time step",
                                     "growth rate ln|lambda_max|/dt in c/dx at the chosen dt",
                                     "largest stable time step, as the CFL number c dt_max / h",
                                     "sign of Swegle's criterion c_T T sum_odd W''(j dx)"};
  printf("sphstab stability map: %s\n", o->show == SHOW_CRITERION && o->dim > 1
                                            ? "sign of the criterion at the zone-boundary modes"
                                            : what[o->show]);
  if (o->dim > 1 || o->map == MAP_ZONE || o->map == MAP_DIRECTION) {
    map_nd_header(o); /* the rest, in the dimension's words */
    return;
  }
  if (o->map == MAP_THETA)
    printf("each mode theta = k dx at strain %g; ", o->at_strain);
  else if (o->theta_pi)
    printf("the 2 dx mode only (theta = pi, Swegle's criterion); ");
  else
    printf("maximum over theta in (0, pi] (the library's verdict); ");
  if (o->map == MAP_KERNEL)
    printf("strain %g\n", o->at_strain);
  else if (map_rows_are_schemes(o))
    printf("kernel %s, strain %g\n", sphstab_kernel_name(map_chosen_kernel(o)), o->at_strain);
  else
    printf("kernel %s\n", sphstab_kernel_name(map_chosen_kernel(o)));
  printf("form %s, density %s, alpha %g, epsilon %g, CFL c dt/h = %g", map_form_names[o->form],
         map_density_names[o->density], o->alpha, o->epsilon, o->cfl);
  if (o->lattice != SPHSTAB_LATTICE_DEFAULT)
    printf(", dim %d, lattice %s", o->dim, map_lattice_name(o));
  printf("\n");
  map_scheme_header(o); /* nothing when every scheme is at its default */
  printf("\n");
}

/* Row labels: fixed decimals, as few as tell the rows apart and print each
 * value exactly to 1e-9 of a row step (0.025 is "0.025", not "0.03"); a
 * zero strain has no sign. */
static int row_decimals(const options *o)
{
  double step = o->ny > 1 ? (o->y1 - o->y0) / (double)(o->ny - 1) : fabs(o->y0);
  int d = step > 0.0 ? (int)ceil(-log10(step) - 1e-9) : 2;
  long iy;
  d = d < 1 ? 1 : d;
  for (; d < 12; d++) {
    char buf[64];
    for (iy = 0; iy < o->ny; iy++) {
      double v = map_y_in_pi(o) ? map_y(o, iy) / M_PI : map_y(o, iy);
      snprintf(buf, sizeof buf, "%.*f", d, v);
      if (fabs(strtod(buf, NULL) - v) > 1e-9 * (step > 0.0 ? step : 1.0))
        break;
    }
    if (iy == o->ny)
      break;
  }
  return d;
}

static void row_label(const options *o, long iy, int d, char *buf, size_t size)
{
  double step = o->ny > 1 ? (o->y1 - o->y0) / (double)(o->ny - 1) : 1.0, v = map_y(o, iy);
  if (o->map == MAP_KERNEL)
    snprintf(buf, size, "%s", sphstab_kernel_name(sphstab_kernel_get((size_t)iy)));
  else if (map_y_in_pi(o))
    snprintf(buf, size, "%.*f", d, fabs(v) <= 1e-9 * step * M_PI ? 0.0 : v / M_PI);
  else if (fabs(v) <= 1e-9 * step)
    snprintf(buf, size, " %.*f", d, 0.0);
  else if (map_rows_are_schemes(o)) /* no sign: not a strain */
    snprintf(buf, size, "%.*f", d, v);
  else
    snprintf(buf, size, "%+.*f", d, v);
}

/* Ticks at the multiples of step that are columns (to 1e-9 of the column
 * spacing), labels centred below, none touching the previous one; returns
 * the number of ticks placed. */
static int place_ticks(const options *o, double step, char *rule, char *labels, long *end)
{
  double span = o->x1 - o->x0, gap = span / (double)(o->nx - 1), v;
  double m0 = ceil(o->x0 / step - 1e-9);
  long im, n = o->nx;
  int ticks = 0;
  for (im = 0; (v = (m0 + (double)im) * step) <= o->x1 + 1e-9 * step; im++) {
    char t[32];
    long col = lround((v - o->x0) / gap), start;
    int len;
    if (col < 0 || col >= n || fabs(map_x(o, col) - v) > 1e-9 * gap)
      continue; /* not on a column: a label there would misname it */
    len = snprintf(t, sizeof t, "%g", fabs(v) < 1e-12 * step ? 0.0 : v);
    start = col - len / 2 < 0 ? 0 : col - len / 2;
    if (start <= *end)
      continue;
    rule[col] = '+';
    memcpy(labels + start, t, (size_t)len);
    *end = start + len;
    ticks++;
  }
  return ticks;
}

/* The x axis: a rule with a '+' at each tick and the tick values below, at
 * nice values that are grid columns; failing those, the first and last
 * columns with their own values. */
static void print_x_axis(const options *o, int lw)
{
  static char rule[MAX_AXIS + 2], labels[MAX_AXIS + 64];
  double span = o->x1 - o->x0;
  static const double tries[] = {5.0, 10.0, 4.0, 3.0, 2.0};
  long n = o->nx, end = -1;
  size_t i;
  memset(rule, '-', (size_t)n);
  rule[n] = '\0';
  memset(labels, ' ', (size_t)n + 63);
  labels[n + 63] = '\0';
  for (i = 0; n > 1 && span > 0.0 && i < sizeof tries / sizeof tries[0]; i++) {
    memset(rule, '-', (size_t)n);
    memset(labels, ' ', (size_t)n + 63);
    end = -1;
    if (place_ticks(o, nice_step(span / tries[i]), rule, labels, &end) >= 2)
      break;
  }
  if (end < 0 || (n > 1 && i == sizeof tries / sizeof tries[0])) {
    char t[32];
    int len = snprintf(t, sizeof t, "%g", o->x0);
    memset(rule, '-', (size_t)n);
    memset(labels, ' ', (size_t)n + 63);
    rule[0] = '+';
    memcpy(labels, t, (size_t)len);
    end = len;
    if (n > 1) {
      len = snprintf(t, sizeof t, "%g", o->x1);
      rule[n - 1] = '+';
      end = n - 1 - len / 2 > end ? n - 1 - len / 2 : end + 1;
      memcpy(labels + end, t, (size_t)len);
      end += len;
    }
  }
  printf("%*s +%s\n", lw, "", rule);
  labels[end > n ? end : n] = '\0';
  /* The axis name after the labels, or below their end when that line would
   * pass 80 columns. */
  if (lw + 2 + (long)strlen(labels) + 2 + (long)strlen(map_x_name(o)) <= 80)
    printf("%*s  %s  %s\n", lw, "", labels, map_x_name(o));
  else
    printf("%*s  %s\n%*s\n", lw, "", labels, (int)(lw + 2 + n), map_x_name(o));
}

static void print_legend(const options *o, const render *rd, const cell *cells)
{
  switch (o->with_remedy ? -1 : o->show) {
  case -1:
    map_remedy_legend(o, cells);
    break;
  case SHOW_GROWTH:
    printf("  .  no exponential growth at this dt (stable or neutral, and dt <= dt_max)\n");
    printf("  d  growth rate in ((d-1) q, d q] with q = %g c/dx; the largest is %.4g\n"
           "     c/dx (digit %d)\n",
           rd->step, rd->vmax, rd->top);
    break;
  case SHOW_DTMAX:
    printf("  U  unstable for every dt (dt_max = 0)\n");
    printf("  d  c dt_max / h in [d q, (d+1) q) with q = %g; the largest is %.4g (digit %d)\n",
           rd->step, rd->vmax, rd->top);
    printf("  *  no limit: every dt is stable\n");
    printf("     (in colour: green where c dt/h = %g is within c dt_max / h, else yellow)\n",
           o->cfl);
    break;
  case SHOW_CRITERION:
    if (map_nd_legend(o))
      break;
    printf("  +  c_T T sum_odd W'' > 0: the 2 dx mode grows for every dt and viscosity\n");
    printf("  0  zero to round-off: the 2 dx mode is neutral\n");
    printf("  -  negative: the 2 dx mode is stable for small enough dt\n");
    break;
  default:
    if (map_nd_legend(o))
      break;
    if (o->map == MAP_THETA) {
      printf("  U  s(theta) > 0: this mode grows for every dt and viscosity\n");
      printf("  t  unstable at this time step: dt above this mode's limit\n");
      printf("  -  s(theta) = 0 to round-off: neutral\n");
      printf("  .  s(theta) < 0 and dt within this mode's limit: stable\n");
    } else {
      printf("  U  unstable for every dt: the 2 dx mode grows (T sum_odd W'' > 0)\n");
      if (!o->theta_pi)
        printf("  u  unstable for every dt at some theta < pi only\n");
      printf("  t  unstable at this time step: dt > dt_max (stable for a smaller dt)\n");
      printf("  -  marginal: a neutral mode (no exponential growth; the displacement can\n"
             "     drift linearly), and dt <= dt_max\n");
      printf("  .  stable at this time step: dt <= dt_max\n");
    }
  }
  if (o->map == MAP_STRAIN)
    printf("strain = 1 - rho0/rho: negative is tension, positive compression\n");
  map_scheme_axis_note(o);
}

void map_print_term(const options *o, const cell *cells)
{
  const char *ylabel = map_y_name(o);
  render rd;
  long ix, iy, n = o->nx * o->ny, i;
  int lw = (int)strlen(ylabel), k, d = row_decimals(o);
  char label[64];

  rd.color = o->color < 0 ? isatty(STDOUT_FILENO) && getenv("NO_COLOR") == NULL : o->color;
  rd.vmax = 0.0;
  for (i = 0; i < n; i++) {
    double v = o->show == SHOW_GROWTH ? map_shown_growth(&cells[i]) : cells[i].dtmax;
    if (isfinite(v) && v > rd.vmax)
      rd.vmax = v;
  }
  rd.step = nice_step(rd.vmax / (o->show == SHOW_GROWTH ? 9.0 : 10.0));
  rd.top = digit(o, rd.vmax, rd.step);
  for (iy = 0; iy < o->ny; iy++) {
    row_label(o, iy, d, label, sizeof label);
    k = (int)strlen(label);
    lw = k > lw ? k : lw;
  }
  print_header(o);
  printf("%s\n", ylabel);
  for (k = 0; k < o->ny; k++) {
    /* The kernel map reads in table order; the others have y growing upwards. */
    const char *cur = NULL;
    iy = o->map == MAP_KERNEL ? k : o->ny - 1 - k;
    row_label(o, iy, d, label, sizeof label);
    printf("%*s |", lw, label);
    for (ix = 0; ix < o->nx; ix++) {
      const char *col;
      char ch = glyph(o, &rd, &cells[iy * o->nx + ix], &col);
      if (rd.color && col != cur) {
        fputs(col, stdout);
        cur = col;
      }
      putchar(ch);
    }
    if (rd.color)
      fputs(C_RESET, stdout);
    putchar('\n');
  }
  print_x_axis(o, lw);
  putchar('\n');
  print_legend(o, &rd, cells);
}
