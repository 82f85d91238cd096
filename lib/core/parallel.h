/* parallel.h: a range of independent work items split across threads (not installed). */
#ifndef SPHSTAB_PARALLEL_H
#define SPHSTAB_PARALLEL_H

#include "core/internal.h"

/* Work on the items [lo, hi), as part `part` of a split. */
typedef void (*sphstab__range_fn)(void *ctx, size_t lo, size_t hi, int part);
/* The number of threads that `threads` (sphstab_scene_set_threads) means. */
SPHSTAB_HIDDEN int sphstab__threads_resolve(int threads);
/* fn over the n items in contiguous parts, in order, one thread each (at
 * most `threads` parts and at least min_per_part items a part); returns
 * the number of parts.  Never fails: a part whose thread cannot be
 * created runs on the calling thread. */
SPHSTAB_HIDDEN int sphstab__parallel(int threads, size_t n, size_t min_per_part,
                                     sphstab__range_fn fn, void *ctx);

#endif
