/* cpu.h: the vector widths of the batch loops and which of them this CPU runs, asked once per plan (not installed). */
#ifndef SPHSTAB_CPU_H
#define SPHSTAB_CPU_H

#include "core/internal.h"

/* The paths of a loop over vector lanes (analysis/shells_batch.c's batch): the
 * portable one (what the default flags give: SSE2 on x86-64), AVX2 and
 * AVX-512.  Every path does the same IEEE operations in the same order,
 * so their answers are the same bits; only the speed differs. */
enum { SPHSTAB__LANES_PORTABLE, SPHSTAB__LANES_AVX2, SPHSTAB__LANES_AVX512, SPHSTAB__LANES_COUNT };

/* The widest path this CPU and its operating system run (the compiler's
 * CPU probe, __builtin_cpu_supports, reads what libgcc filled in at load
 * time: no state of ours, safe from any thread); the portable path where
 * the compiler has no probe or the target no such instructions.  The plan
 * asks it once per scene and keeps the answer (struct sphstab_scene's
 * lanes). */
SPHSTAB_HIDDEN int sphstab__cpu_lanes(void);

#endif
