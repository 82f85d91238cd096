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

/* A loop's functions once per path, and their table.  A file writes its
 * functions as a macro FNS(p, attr) (p: the path's name prefix, portable_,
 * avx2_ or avx512_; attr: its target attribute, empty for the portable
 * one) and a macro ROW(p) for the path's entry of its table;
 * SPHSTAB__PATH_FNS(FNS) defines the functions of every path the compiler
 * can target (GCC and clang on x86: all three; elsewhere the portable
 * one), and SPHSTAB__PATH_TABLE(ROW) is the table's initialiser, indexed
 * by SPHSTAB__LANES_*, a path the compiler cannot target taking the
 * portable entry.  A loop with no AVX-512 body of its own (the wider
 * registers would not help it) uses SPHSTAB__PATH_FNS_AVX2 and
 * SPHSTAB__PATH_TABLE_AVX2, whose AVX-512 entry is the AVX2 one. */
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define SPHSTAB__X86_TARGETS 1 /* the compiler targets x86 functions and probes the CPU */
#else
#define SPHSTAB__X86_TARGETS 0
#endif
#define SPHSTAB__NO_ATTR
#if SPHSTAB__X86_TARGETS
#define SPHSTAB__PATH_FNS_AVX2(FNS)                                                                \
  FNS(portable_, SPHSTAB__NO_ATTR) FNS(avx2_, __attribute__((target("avx2"))))
#define SPHSTAB__PATH_FNS(FNS)                                                                     \
  SPHSTAB__PATH_FNS_AVX2(FNS) FNS(avx512_, __attribute__((target("avx512f"))))
#define SPHSTAB__PATH_ROWS(ROW, wide)                                                              \
  {                                                                                                \
    [SPHSTAB__LANES_PORTABLE] = ROW(portable_), [SPHSTAB__LANES_AVX2] = ROW(avx2_),                \
    [SPHSTAB__LANES_AVX512] = ROW(wide)                                                            \
  }
#define SPHSTAB__PATH_TABLE(ROW) SPHSTAB__PATH_ROWS(ROW, avx512_)
#define SPHSTAB__PATH_TABLE_AVX2(ROW) SPHSTAB__PATH_ROWS(ROW, avx2_)
#else
#define SPHSTAB__PATH_FNS_AVX2(FNS) FNS(portable_, SPHSTAB__NO_ATTR)
#define SPHSTAB__PATH_FNS(FNS) SPHSTAB__PATH_FNS_AVX2(FNS)
#define SPHSTAB__PATH_TABLE(ROW)                                                                   \
  {                                                                                                \
    [SPHSTAB__LANES_PORTABLE] = ROW(portable_), [SPHSTAB__LANES_AVX2] = ROW(portable_),            \
    [SPHSTAB__LANES_AVX512] = ROW(portable_)                                                       \
  }
#define SPHSTAB__PATH_TABLE_AVX2(ROW) SPHSTAB__PATH_TABLE(ROW)
#endif

#endif
