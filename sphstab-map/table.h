/* table.h: the table of sphstab-map's options, shared by table.c (the rows, --help) and options.c (their reading). */
#ifndef SPHSTAB_MAP_TABLE_H
#define SPHSTAB_MAP_TABLE_H

#include "cli.h"

/* Where an option applies: a bit per map kind, and --report. */
#define A_MAP(k) (1U << (k))
#define A_REPORT (1U << MAP_KINDS)
#define A_MAPS (A_REPORT - 1U)
#define A_ALL (A_MAPS | A_REPORT)
#define A_THETA_PI                                                                                 \
  (A_MAP(MAP_STRAIN) | A_MAP(MAP_KERNEL) | A_MAP(MAP_AS_EPSILON) | A_MAP(MAP_BACKGROUND_PRESSURE))
#define A_NO_KERNEL (A_ALL & ~A_MAP(MAP_KERNEL))
#define A_NO_STRAIN (A_ALL & ~A_MAP(MAP_STRAIN))
#define A_NO_AS (A_MAPS & ~A_MAP(MAP_AS_EPSILON))
#define A_ROWS (A_MAPS & ~A_MAP(MAP_KERNEL))
/* What an option takes; the bounds of its numbers (a K_RANGE with B_ONE may be one value X). */
enum { K_FLAG, K_ACTION, K_NAME, K_NUM, K_INT, K_RANGE, K_LIST, K_KERNEL, K_PLANE };
enum { B_LO = 1, B_LO_OPEN = 2, B_HI = 4, B_HI_OPEN = 8, B_ONE = 16 };

typedef struct {
  const char *name, *arg; /* arg NULL: a switch */
  int kind;
  size_t off; /* the options' field it sets (K_ACTION: the action) */
  unsigned bounds;
  double lo, hi;     /* K_LIST: hi is the most numbers */
  unsigned applies;  /* where it means something */
  const char *field; /* the field of sphstab_params or sphstab_map_spec it sets, or NULL */
  const char *help;
} option_def;

extern const option_def cli_table[O_COUNT];
/* The names a K_NAME option takes: a library enum's (kind >= 0, a sphstab_enum_kind), or the
 * program's own list (kind -1). */
typedef struct {
  int kind;
  sphstab_name_list list;
} cli_names;
cli_names cli_names_of(int i);

#endif
