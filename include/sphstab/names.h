/* sphstab/names.h: the enums as data: the name of every value of every public enum, names read
 * back, and near misses ("did you mean"). */
#ifndef SPHSTAB_NAMES_H
#define SPHSTAB_NAMES_H

#include <stddef.h>

#include "sphstab/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Every public enum's values 0 .. _COUNT - 1 have one name each, the one
 * sphstab-map, the Python package and the Fortran examples accept and
 * print: lowercase, words joined by '-' ("paper", "summation",
 * "unstable-dt", "fixed-ends", "support-radius"), and for the kernels the
 * names of the built-in table ("cubic", "wendland-c2"); the one value
 * below 0, SPHSTAB_DENSITY_DEFAULT (-1), is named too ("default").
 * Names are read in any case, with '_' for '-' ("Fixed_Ends" is
 * "fixed-ends").  The tables are const data: these functions only read
 * them (thread-safe), and they neither allocate nor print.
 */

/* The enums, by the name of their C type without its prefix. */
typedef enum {
  SPHSTAB_ENUM_KERNEL = 0,       /* the built-in kernel table: value i is sphstab_kernel_get(i) */
  SPHSTAB_ENUM_FORM,             /* sphstab_form */
  SPHSTAB_ENUM_DENSITY,          /* sphstab_density */
  SPHSTAB_ENUM_LATTICE,          /* sphstab_lattice */
  SPHSTAB_ENUM_EOS,              /* sphstab_eos */
  SPHSTAB_ENUM_INTEGRATOR,       /* sphstab_integrator */
  SPHSTAB_ENUM_VERDICT,          /* sphstab_verdict */
  SPHSTAB_ENUM_AXIS,             /* sphstab_axis */
  SPHSTAB_ENUM_CELL_VERDICT,     /* sphstab_cell_verdict */
  SPHSTAB_ENUM_MAP_AXIS,         /* sphstab_map_axis */
  SPHSTAB_ENUM_MAP_H_CONVENTION, /* sphstab_map_h_convention */
  SPHSTAB_ENUM_BOUNDARY,         /* sphstab_boundary */
  SPHSTAB_ENUM_VISCOSITY,        /* sphstab_viscosity */
  SPHSTAB_ENUM_FIELD,            /* sphstab_field */
  SPHSTAB_ENUM_RECORD,           /* sphstab_record */
  SPHSTAB_ENUM_PRESTRESS,        /* sphstab_prestress */
  SPHSTAB_ENUM_MAP_SHOW,         /* sphstab_map_show */
  SPHSTAB_ENUM_COUNT
} sphstab_enum_kind;

/* The number of values of kind (its _COUNT; sphstab_kernel_count() for the
 * kernels); 0 for an unknown kind. */
size_t sphstab_enum_values(sphstab_enum_kind kind);

/* The name of value of kind ("default" for SPHSTAB_DENSITY_DEFAULT); NULL
 * for an unknown kind or another value outside
 * 0 .. sphstab_enum_values(kind) - 1. */
const char *sphstab_enum_name(sphstab_enum_kind kind, int value);

/* The value of kind named name (any case, '_' for '-') into *value
 * ("default" of SPHSTAB_ENUM_DENSITY is SPHSTAB_DENSITY_DEFAULT):
 * SPHSTAB_OK, or SPHSTAB_EINVAL (nothing written) for an unknown kind, a
 * NULL name or value, or a name that is none of kind's
 * (sphstab_enum_suggest then says which were meant). */
int sphstab_enum_find(sphstab_enum_kind kind, const char *name, int *value);

/* The names of kind that an unknown name nearly is, for "did you mean":
 * the i-th (from 0, in the order of the values) of those at the smallest
 * edit distance from name, when it is at most 2 (an insertion, deletion,
 * substitution or swap of neighbours each count 1; case and '_' for '-'
 * ignored), and of those that start with name (a non-empty name shorter
 * than them).  NULL past the last, for an unknown kind, a NULL name or
 * one longer than 63 characters. */
const char *sphstab_enum_suggest(sphstab_enum_kind kind, const char *name, size_t i);

/* The same two for a caller's own names (a program's options, say), so
 * that every vocabulary is read and near misses are named by one rule: a
 * list of count names (none NULL).  sphstab_name_find gives the index of
 * the first name that name is (SPHSTAB_OK), or SPHSTAB_EINVAL (nothing
 * written) for a NULL argument or an unknown name. */
typedef struct {
  const char *const *names;
  size_t count;
} sphstab_name_list;

int sphstab_name_find(const sphstab_name_list *list, const char *name, size_t *index);
const char *sphstab_name_suggest(const sphstab_name_list *list, const char *name, size_t i);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_NAMES_H */
