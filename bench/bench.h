/* bench.h: the timing and statistics helpers shared by the benchmark programs. */
#ifndef SPHSTAB_BENCH_H
#define SPHSTAB_BENCH_H

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Monotonic wall time in seconds (the programs define _POSIX_C_SOURCE for
 * clock_gettime before any header). */
static inline double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static inline int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* The median of v[0..n-1] (n >= 1), v left as it was; NaN if the scratch
 * copy cannot be allocated. */
static inline double median(const double *v, int n)
{
  double *w = (double *)malloc((size_t)n * sizeof *w), m;
  if (w == NULL)
    return (double)NAN;
  memcpy(w, v, (size_t)n * sizeof *w);
  qsort(w, (size_t)n, sizeof *w, cmp_double);
  m = n % 2 ? w[n / 2] : 0.5 * (w[n / 2 - 1] + w[n / 2]);
  free(w);
  return m;
}

#endif
