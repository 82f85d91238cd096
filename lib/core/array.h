/* array.h: the ground floor's array helpers: sizes by checked multiplication, finiteness and bounds of a whole array (not installed). */
#ifndef SPHSTAB_ARRAY_H
#define SPHSTAB_ARRAY_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

/* a * b into *out without wrapping; 0 (and *out untouched) if the product
 * does not fit a size_t. */
static inline int sphstab__mul_size(size_t a, size_t b, size_t *out)
{
  if (b != 0 && a > (size_t)-1 / b)
    return 0;
  *out = a * b;
  return 1;
}

/* 1 if n elements of size bytes could be one array: n size <= PTRDIFF_MAX,
 * the largest object C can index.  A count beyond it is not a size but a
 * negative integer converted to size_t (a Fortran or ctypes caller's -1 is
 * SIZE_MAX): the entry points that take counts refuse it (EINVAL) before
 * anything else. */
static inline int sphstab__count_ok(size_t n, size_t size)
{
  return n <= (size_t)PTRDIFF_MAX / size;
}

/* 1 if every one of the n values is at most bound in magnitude (so finite:
 * a NaN fails every comparison), or a is NULL.  No early exit: the loop
 * vectorises, and the answer is almost always 1. */
static inline int sphstab__all_within(const double *a, size_t n, double bound)
{
  size_t i;
  int ok = 1;
  if (a == NULL)
    return 1;
  for (i = 0; i < n; i++)
    ok &= fabs(a[i]) <= bound;
  return ok;
}

#endif
