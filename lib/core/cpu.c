/* cpu.c: which vector path of the batch loops this CPU runs (cpu.h). */
#include "core/cpu.h"

int sphstab__cpu_lanes(void)
{
#if SPHSTAB__X86_TARGETS
  /* avx512f and avx2 include the operating system's support of their
   * registers (XCR0) in libgcc's answer. */
  if (__builtin_cpu_supports("avx512f"))
    return SPHSTAB__LANES_AVX512;
  if (__builtin_cpu_supports("avx2"))
    return SPHSTAB__LANES_AVX2;
#endif
  return SPHSTAB__LANES_PORTABLE;
}
