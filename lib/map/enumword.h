/* enumword.h: an enum value's name as a map's text writes it, "?" for a value out of range (not installed). */
#ifndef SPHSTAB_MAP_ENUMWORD_H
#define SPHSTAB_MAP_ENUMWORD_H

#include "sphstab/names.h"

/* The name of value of kind (sphstab_enum_name), or "?" when it has none;
 * through the macro, which converts each enum to int in this one place
 * (an enum without negative values is unsigned to clang). */
static inline const char *sphstab__enum_word_of(sphstab_enum_kind kind, int value)
{
  const char *s = sphstab_enum_name(kind, value);
  return s != NULL ? s : "?";
}
#define SPHSTAB__ENUM_WORD(kind, value) sphstab__enum_word_of((kind), (int)(value))

#endif
