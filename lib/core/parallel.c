/* parallel.c: a range of independent work items split across threads, for the searches of sphstab_scene_set_threads. */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include <pthread.h>
#include <unistd.h>

#include "core/parallel.h"

/*
 * Part p of P covers the items [p n / P, (p + 1) n / P): contiguous ranges
 * in order, so that a caller that keeps one record per part and merges the
 * records in part order (with the serial loop's tie rule) gets the serial
 * result bit for bit, whatever P is.  Part 0 runs on the calling thread;
 * a part whose thread cannot be created runs there too, after it, so the
 * call never fails and never leaves work undone.
 */

typedef struct {
  sphstab__range_fn fn;
  void *ctx;
  size_t lo, hi;
  int part;
} job;

static void *run(void *arg)
{
  const job *j = (const job *)arg;
  j->fn(j->ctx, j->lo, j->hi, j->part);
  return NULL;
}

int sphstab__threads_resolve(int threads)
{
  long n;
  if (threads > 0)
    return threads < SPHSTAB__MAX_THREADS ? threads : SPHSTAB__MAX_THREADS;
  n = sysconf(_SC_NPROCESSORS_ONLN);
  return n < 1 ? 1 : n < SPHSTAB__MAX_THREADS ? (int)n : SPHSTAB__MAX_THREADS;
}

int sphstab__parallel(int threads, size_t n, size_t min_per_part, sphstab__range_fn fn, void *ctx)
{
  job jobs[SPHSTAB__MAX_THREADS];
  pthread_t tid[SPHSTAB__MAX_THREADS];
  int started[SPHSTAB__MAX_THREADS];
  int parts = threads, p;
  if (min_per_part < 1)
    min_per_part = 1;
  if ((size_t)parts > n / min_per_part)
    parts = (int)(n / min_per_part);
  if (parts < 1)
    parts = 1;
  if (parts > SPHSTAB__MAX_THREADS)
    parts = SPHSTAB__MAX_THREADS;
  for (p = 0; p < parts; p++) {
    jobs[p].fn = fn;
    jobs[p].ctx = ctx;
    jobs[p].lo = (size_t)p * n / (size_t)parts;
    jobs[p].hi = (size_t)(p + 1) * n / (size_t)parts;
    jobs[p].part = p;
    started[p] = p > 0 && pthread_create(&tid[p], NULL, run, &jobs[p]) == 0;
  }
  run(&jobs[0]);
  for (p = 1; p < parts; p++) {
    if (started[p])
      pthread_join(tid[p], NULL);
    else
      run(&jobs[p]);
  }
  return parts;
}
