/* names.c: the enums as data: one const table of names per public enum, indexed by its values; names read back in any case; the near-miss rule of "did you mean". */
#include <stddef.h>
#include <string.h>

#include "sphstab/analysis.h"
#include "sphstab/kernel.h"
#include "sphstab/map.h"
#include "sphstab/names.h"
#include "sphstab/report.h"
#include "sphstab/sim.h"

/*
 * Each table is sized by its enum's _COUNT and filled by designated
 * initialisers, so that a value added to an enum without a name here
 * reads as NULL, which tests/test_names.c reports by name.  The names are
 * the ones sphstab-map has always accepted (--form paper, --h-convention
 * support-radius, ...); the names of the kernels are the kernel table's.
 */

/* clang-format off */
static const char *const forms[SPHSTAB_FORM_COUNT] = {
    [SPHSTAB_FORM_PAPER] = "paper",
    [SPHSTAB_FORM_ASYMMETRIC] = "asymmetric",
    [SPHSTAB_FORM_SYMMETRIC] = "symmetric",
    [SPHSTAB_FORM_DIFFERENCE] = "difference"};
static const char *const densities[SPHSTAB_DENSITY_COUNT] = {
    [SPHSTAB_DENSITY_NEIGHBOUR] = "neighbour",
    [SPHSTAB_DENSITY_SUMMATION] = "summation",
    [SPHSTAB_DENSITY_CONTINUITY] = "continuity"};
static const char *const lattices[SPHSTAB_LATTICE_COUNT] = {
    [SPHSTAB_LATTICE_DEFAULT] = "default", [SPHSTAB_LATTICE_CHAIN] = "chain",
    [SPHSTAB_LATTICE_SQUARE] = "square",   [SPHSTAB_LATTICE_HEXAGONAL] = "hexagonal",
    [SPHSTAB_LATTICE_CUBIC] = "cubic",     [SPHSTAB_LATTICE_BCC] = "bcc",
    [SPHSTAB_LATTICE_FCC] = "fcc"};
static const char *const eoses[SPHSTAB_EOS_COUNT] = {[SPHSTAB_EOS_LINEAR] = "linear",
                                                     [SPHSTAB_EOS_TAIT] = "tait",
                                                     [SPHSTAB_EOS_POLYTROPE] = "polytrope"};
static const char *const integrators[SPHSTAB_INTEGRATOR_COUNT] = {
    [SPHSTAB_INTEGRATOR_LEAPFROG] = "leapfrog",
    [SPHSTAB_INTEGRATOR_KDK] = "kdk",
    [SPHSTAB_INTEGRATOR_PEC] = "pec",
    [SPHSTAB_INTEGRATOR_EPEC] = "epec"};
static const char *const verdicts[SPHSTAB_VERDICT_COUNT] = {
    [SPHSTAB_STABLE] = "stable", [SPHSTAB_MARGINAL] = "marginal", [SPHSTAB_UNSTABLE] = "unstable"};
static const char *const axes[SPHSTAB_AXIS_COUNT] = {
    [SPHSTAB_AXIS_H_OVER_DX] = "h-over-dx",
    [SPHSTAB_AXIS_STRAIN] = "strain",
    [SPHSTAB_AXIS_AS_EPSILON] = "as-epsilon",
    [SPHSTAB_AXIS_BACKGROUND_PRESSURE] = "background-pressure",
    [SPHSTAB_AXIS_DT] = "dt",
    [SPHSTAB_AXIS_SHEAR_MODULUS] = "shear-modulus",
    [SPHSTAB_AXIS_PRESTRESS] = "prestress"};
static const char *const cell_verdicts[SPHSTAB_CELL_COUNT] = {
    [SPHSTAB_CELL_STABLE] = "stable",
    [SPHSTAB_CELL_MARGINAL] = "marginal",
    [SPHSTAB_CELL_UNSTABLE_DT] = "unstable-dt",
    [SPHSTAB_CELL_UNSTABLE] = "unstable"};
static const char *const map_axes[SPHSTAB_MAP_AXIS_COUNT] = {
    [SPHSTAB_MAP_AXIS_NONE] = "none",
    [SPHSTAB_MAP_AXIS_H_OVER_DX] = "h-over-dx",
    [SPHSTAB_MAP_AXIS_KERNEL] = "kernel",
    [SPHSTAB_MAP_AXIS_STRAIN] = "strain",
    [SPHSTAB_MAP_AXIS_AS_EPSILON] = "as-epsilon",
    [SPHSTAB_MAP_AXIS_BACKGROUND_PRESSURE] = "background-pressure",
    [SPHSTAB_MAP_AXIS_CFL] = "cfl",
    [SPHSTAB_MAP_AXIS_DT] = "dt",
    [SPHSTAB_MAP_AXIS_THETA] = "theta",
    [SPHSTAB_MAP_AXIS_ZONE_U] = "zone-u",
    [SPHSTAB_MAP_AXIS_ZONE_V] = "zone-v",
    [SPHSTAB_MAP_AXIS_K] = "k"};
static const char *const h_conventions[SPHSTAB_MAP_H_COUNT] = {
    [SPHSTAB_MAP_H_SPHSTAB] = "sphstab",
    [SPHSTAB_MAP_H_SUPPORT_RADIUS] = "support-radius",
    [SPHSTAB_MAP_H_DEHNEN_ALY] = "dehnen-aly"};
static const char *const boundaries[SPHSTAB_BOUNDARY_COUNT] = {[SPHSTAB_PERIODIC] = "periodic",
                                                               [SPHSTAB_FIXED_ENDS] = "fixed-ends"};
static const char *const viscosities[SPHSTAB_VISC_COUNT] = {[SPHSTAB_VISC_ALWAYS] = "always",
                                                            [SPHSTAB_VISC_APPROACH] = "approach"};
static const char *const fields[SPHSTAB_FIELD_COUNT] = {
    [SPHSTAB_FIELD_POSITION] = "position",
    [SPHSTAB_FIELD_VELOCITY] = "velocity",
    [SPHSTAB_FIELD_DENSITY] = "density",
    [SPHSTAB_FIELD_ACCELERATION] = "acceleration",
    [SPHSTAB_FIELD_HALF_POSITION] = "half-position",
    [SPHSTAB_FIELD_HALF_VELOCITY] = "half-velocity",
    [SPHSTAB_FIELD_HALF_DENSITY] = "half-density",
    [SPHSTAB_FIELD_STRESS] = "stress",
    [SPHSTAB_FIELD_HALF_STRESS] = "half-stress"};
static const char *const records[SPHSTAB_RECORD_COUNT] = {
    [SPHSTAB_RECORD_VELOCITY] = "velocity",
    [SPHSTAB_RECORD_DISPLACEMENT] = "displacement",
    [SPHSTAB_RECORD_MODE_POSITION] = "mode-position",
    [SPHSTAB_RECORD_MODE_VELOCITY] = "mode-velocity"};
static const char *const prestresses[SPHSTAB_PRESTRESS_COUNT] = {
    [SPHSTAB_PRESTRESS_NONE] = "none",
    [SPHSTAB_PRESTRESS_UNIAXIAL] = "uniaxial",
    [SPHSTAB_PRESTRESS_BIAXIAL] = "biaxial",
    [SPHSTAB_PRESTRESS_SHEAR] = "shear"};
static const char *const map_shows[SPHSTAB_MAP_SHOW_COUNT] = {
    [SPHSTAB_MAP_SHOW_VERDICT] = "verdict",
    [SPHSTAB_MAP_SHOW_GROWTH] = "growth",
    [SPHSTAB_MAP_SHOW_DTMAX] = "dtmax",
    [SPHSTAB_MAP_SHOW_CRITERION] = "criterion"};

#define LIST(t) {t, sizeof t / sizeof t[0]}
/* The kernels' entry is empty: their names are the kernel table's. */
static const sphstab_name_list tables[SPHSTAB_ENUM_COUNT] = {
    [SPHSTAB_ENUM_KERNEL] = {NULL, 0},
    [SPHSTAB_ENUM_FORM] = LIST(forms),
    [SPHSTAB_ENUM_DENSITY] = LIST(densities),
    [SPHSTAB_ENUM_LATTICE] = LIST(lattices),
    [SPHSTAB_ENUM_EOS] = LIST(eoses),
    [SPHSTAB_ENUM_INTEGRATOR] = LIST(integrators),
    [SPHSTAB_ENUM_VERDICT] = LIST(verdicts),
    [SPHSTAB_ENUM_AXIS] = LIST(axes),
    [SPHSTAB_ENUM_CELL_VERDICT] = LIST(cell_verdicts),
    [SPHSTAB_ENUM_MAP_AXIS] = LIST(map_axes),
    [SPHSTAB_ENUM_MAP_H_CONVENTION] = LIST(h_conventions),
    [SPHSTAB_ENUM_BOUNDARY] = LIST(boundaries),
    [SPHSTAB_ENUM_VISCOSITY] = LIST(viscosities),
    [SPHSTAB_ENUM_FIELD] = LIST(fields),
    [SPHSTAB_ENUM_RECORD] = LIST(records),
    [SPHSTAB_ENUM_PRESTRESS] = LIST(prestresses),
    [SPHSTAB_ENUM_MAP_SHOW] = LIST(map_shows)};
#undef LIST
/* clang-format on */

/* The longest name the near-miss rule compares (its work rows). */
#define MAX_NAME 63

/* Where the names of one search come from: a list, or an enum kind (the
 * kernels through the kernel table). */
typedef struct {
  const sphstab_name_list *list;
  sphstab_enum_kind kind;
} source;

static size_t source_count(const source *s)
{
  if (s->list != NULL)
    return s->list->count;
  return s->kind == SPHSTAB_ENUM_KERNEL ? sphstab_kernel_count() : tables[s->kind].count;
}

static const char *source_name(const source *s, size_t i)
{
  if (s->list != NULL)
    return s->list->names[i];
  return s->kind == SPHSTAB_ENUM_KERNEL ? sphstab_kernel_name(sphstab_kernel_get(i))
                                        : tables[s->kind].names[i];
}

/* A character as names compare it: lowercase, '_' as '-'. */
static int fold(int c) { return c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c == '_' ? '-' : c; }

static int same(const char *a, const char *b)
{
  for (; *a != '\0' && fold(*a) == fold(*b); a++, b++)
    ;
  return *a == '\0' && *b == '\0';
}

/* 1 if a (not empty) is a proper prefix of b, as names compare. */
static int starts(const char *a, const char *b)
{
  if (*a == '\0')
    return 0;
  for (; *a != '\0' && fold(*a) == fold(*b); a++, b++)
    ;
  return *a == '\0' && *b != '\0';
}

/* The optimal string alignment distance of a and b (insertions,
 * deletions, substitutions and swaps of neighbours, each 1, on folded
 * characters), by the usual dynamic programme on three rows; names longer
 * than MAX_NAME are as far as anything can be (SIZE_MAX). */
static size_t distance(const char *a, const char *b)
{
  size_t row[3][MAX_NAME + 1], la = strlen(a), lb = strlen(b), i, j;
  if (la > MAX_NAME || lb > MAX_NAME)
    return (size_t)-1;
  for (j = 0; j <= lb; j++)
    row[0][j] = j;
  for (i = 1; i <= la; i++) {
    size_t *d = row[i % 3], *p = row[(i - 1) % 3], *q = row[(i + 1) % 3]; /* q: row i - 2 */
    d[0] = i;
    for (j = 1; j <= lb; j++) {
      size_t v = p[j - 1] + (fold(a[i - 1]) != fold(b[j - 1]));
      v = p[j] + 1 < v ? p[j] + 1 : v;
      v = d[j - 1] + 1 < v ? d[j - 1] + 1 : v;
      if (i > 1 && j > 1 && fold(a[i - 1]) == fold(b[j - 2]) && fold(a[i - 2]) == fold(b[j - 1]) &&
          q[j - 2] + 1 < v)
        v = q[j - 2] + 1;
      d[j] = v;
    }
  }
  return row[la % 3][lb];
}

/* The index of the name of s that name is, or SIZE_MAX. */
static size_t find(const source *s, const char *name)
{
  size_t i, n = source_count(s);
  for (i = 0; i < n; i++)
    if (same(name, source_name(s, i)))
      return i;
  return (size_t)-1;
}

/* The i-th near miss of name among the names of s (the rule of
 * sphstab_enum_suggest), or NULL. */
static const char *suggest(const source *s, const char *name, size_t i)
{
  size_t k, n = source_count(s), best = 3;
  if (name == NULL || strlen(name) > MAX_NAME)
    return NULL;
  for (k = 0; k < n; k++) {
    size_t d = distance(name, source_name(s, k));
    best = d < best ? d : best;
  }
  for (k = 0; k < n; k++) {
    const char *c = source_name(s, k);
    if (((best <= 2 && distance(name, c) == best) || starts(name, c)) && i-- == 0)
      return c;
  }
  return NULL;
}

static int known(sphstab_enum_kind kind) { return (unsigned)kind < (unsigned)SPHSTAB_ENUM_COUNT; }

size_t sphstab_enum_values(sphstab_enum_kind kind)
{
  source s = {NULL, kind};
  return known(kind) ? source_count(&s) : 0;
}

/* SPHSTAB_DENSITY_DEFAULT, the one value below 0 of a public enum: its name
 * stands outside the table, which is indexed by the values 0, 1, ... */
static const char density_default[] = "default";

const char *sphstab_enum_name(sphstab_enum_kind kind, int value)
{
  source s = {NULL, kind};
  if (kind == SPHSTAB_ENUM_DENSITY && value == SPHSTAB_DENSITY_DEFAULT)
    return density_default;
  if (!known(kind) || value < 0 || (size_t)value >= source_count(&s))
    return NULL;
  return source_name(&s, (size_t)value);
}

int sphstab_enum_find(sphstab_enum_kind kind, const char *name, int *value)
{
  source s = {NULL, kind};
  size_t i;
  if (kind == SPHSTAB_ENUM_DENSITY && name != NULL && value != NULL &&
      same(name, density_default)) {
    *value = SPHSTAB_DENSITY_DEFAULT;
    return SPHSTAB_OK;
  }
  if (!known(kind) || name == NULL || value == NULL || (i = find(&s, name)) == (size_t)-1)
    return SPHSTAB_EINVAL;
  *value = (int)i;
  return SPHSTAB_OK;
}

const char *sphstab_enum_suggest(sphstab_enum_kind kind, const char *name, size_t i)
{
  source s = {NULL, kind};
  return known(kind) ? suggest(&s, name, i) : NULL;
}

int sphstab_name_find(const sphstab_name_list *list, const char *name, size_t *index)
{
  source s = {list, SPHSTAB_ENUM_KERNEL};
  size_t i;
  if (list == NULL || (list->names == NULL && list->count > 0) || name == NULL || index == NULL ||
      (i = find(&s, name)) == (size_t)-1)
    return SPHSTAB_EINVAL;
  *index = i;
  return SPHSTAB_OK;
}

const char *sphstab_name_suggest(const sphstab_name_list *list, const char *name, size_t i)
{
  source s = {list, SPHSTAB_ENUM_KERNEL};
  if (list == NULL || (list->names == NULL && list->count > 0))
    return NULL;
  return suggest(&s, name, i);
}
