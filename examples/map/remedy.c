/* remedy.c: stability_map --with-remedy: each cell without and with the remedy, and where the remedy helps or hurts. */
#include <stdio.h>

#include "map.h"

/*
 * The remedy is the artificial stress and XSPH of the options; the map
 * without it is the same map with as_epsilon, as_epsilon_c and
 * xsph_epsilon at 0 (every other field, as_n and as_dp included, as given),
 * computed by the same calls as a plain map of those options
 * (compute.c), so that its half of every cell is that map's cell.  A cell
 * pair compares the two verdicts at the cell's time step, ordered by
 * danger: stable, marginal, unstable at this time step (dt > dt_max),
 * unstable for every dt.
 */

#define C_BGREEN "\033[1;32m"
#define C_BMAGENTA "\033[1;35m"
#define C_GREEN "\033[32m"
#define C_YELLOW "\033[33m"
#define C_BYELLOW "\033[1;33m"
#define C_RED "\033[1;31m"

options map_without_remedy(const options *o)
{
  options o0 = *o;
  o0.as_epsilon = 0.0;
  o0.as_epsilon_c = 0.0;
  o0.xsph = 0.0;
  o0.with_remedy = 0;
  return o0;
}

/* The danger of a cell code: 0 stable, 1 marginal, 2 unstable at this
 * time step, 3 unstable for every dt. */
static int danger(int code)
{
  return code == CODE_STABLE     ? 0
         : code == CODE_MARGINAL ? 1
         : code == CODE_DT       ? 2
                                 : 3;
}

/* -1 the remedy helps, 1 it hurts, 0 the same verdict. */
static int effect(const cell *c)
{
  int d0 = danger(c->code0), d1 = danger(c->code);
  return d1 < d0 ? -1 : d1 > d0 ? 1 : 0;
}

const char *map_remedy_word(const cell *c)
{
  return effect(c) < 0 ? "helps" : effect(c) > 0 ? "hurts" : "same";
}

char map_remedy_glyph(const cell *c, const char **color)
{
  switch (effect(c)) {
  case -1:
    *color = C_BGREEN;
    return '+';
  case 1:
    *color = C_BMAGENTA;
    return '!';
  default:
    break;
  }
  switch (c->code) {
  case CODE_STABLE:
    *color = C_GREEN;
    return '.';
  case CODE_MARGINAL:
    *color = C_YELLOW;
    return '-';
  case CODE_DT:
    *color = C_BYELLOW;
    return 't';
  default:
    *color = C_RED;
    return c->code == CODE_2DX ? 'U' : 'u';
  }
}

void map_remedy_legend(const options *o, const cell *cells)
{
  long i, n = o->nx * o->ny, helps = 0, hurts = 0;
  for (i = 0; i < n; i++) {
    int e = effect(&cells[i]);
    helps += e < 0;
    hurts += e > 0;
  }
  printf("  +  the remedy helps: its verdict is better than without it (e.g. unstable\n"
         "     without, stable with)\n");
  printf("  !  the remedy hurts: its verdict is worse than without it (e.g. stable\n"
         "     without, unstable with)\n");
  printf("  .  stable at this time step, with the remedy and without it\n");
  printf("  -  marginal (a neutral mode: no exponential growth, the displacement can\n"
         "     drift linearly), with and without\n");
  printf("  t  unstable at this time step (dt > dt_max), with and without\n");
  printf("  U  unstable for every dt, with and without (u: with the remedy not through\n"
         "     the %s)\n",
         o->dim > 1 ? "criterion's zone-boundary modes" : "2 dx mode");
  printf("verdicts from best to worst: stable, marginal, unstable at this time step,\n"
         "unstable for every dt; --format csv has both of every cell\n");
  printf("the remedy helps in %ld and hurts in %ld of the %ld cells\n", helps, hurts, n);
}
