/* bench.h: the timing and statistics helpers shared by the benchmark programs. */
#ifndef SPHSTAB_BENCH_H
#define SPHSTAB_BENCH_H

#include <math.h>
#include <stdio.h>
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

/* The command line of a benchmark program: at most max_files output paths
 * and no option but --help.  An argument that starts with '-' is refused
 * rather than taken for a file name, so that `bench_map --help` or a
 * mistyped option never creates a file named after it.  usage is the text
 * after "Usage: NAME ", ending in a newline.  Returns -1 to go on, otherwise
 * the status main should return at once: 0 after --help (usage on stdout),
 * 2 after a usage error (the reason on stderr). */
static inline int bench_args(int argc, char **argv, int max_files, const char *usage)
{
  const char *name = argc > 0 && argv[0] != NULL ? argv[0] : "bench";
  const char *why = NULL;
  int i;
  for (i = 1; i < argc && why == NULL; i++) {
    if (strcmp(argv[i], "--help") == 0) {
      printf("Usage: %s %s", name, usage);
      return 0;
    }
    if (argv[i][0] == '-')
      why = "unknown option";
    else if (argv[i][0] == '\0')
      why = "empty file name";
  }
  if (why != NULL)
    fprintf(stderr, "%s: %s '%s'\n", name, why, argv[i - 1]);
  else if (argc - 1 > max_files)
    fprintf(stderr, "%s: %d arguments; it takes at most %d (output files)\n", name, argc - 1,
            max_files);
  else
    return -1;
  fprintf(stderr, "Try '%s --help'.\n", name);
  return 2;
}

/* fopen(path, "w"), saying why on stderr when it fails (NULL then). */
static inline FILE *bench_open(const char *path)
{
  FILE *f = fopen(path, "w");
  if (f == NULL)
    perror(path);
  return f;
}

#endif
