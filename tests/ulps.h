/* ulps.h: the tests of the library's elementary functions' shared measure (the error in ulps against a long double reference) and their deterministic generator. */
#ifndef SPHSTAB_TEST_ULPS_H
#define SPHSTAB_TEST_ULPS_H

#include <math.h>
#include <stdint.h>

/* The error of y against the reference ref, in ulps of ref (as a double). */
static double ulps(double y, long double ref)
{
  double r = (double)ref;
  int e;
  if (r == 0.0)
    return y == 0.0 ? 0.0 : HUGE_VAL;
  frexp(r, &e);
  /* ulp of a double in [2^(e-1), 2^e): 2^(e - 53), subnormals 2^-1074. */
  return (double)(fabsl((long double)y - ref) / ldexpl(1.0L, e - 53 < -1074 ? -1074 : e - 53));
}

/* A deterministic 64-bit generator (splitmix64) of state *st. */
static uint64_t splitmix64(uint64_t *st)
{
  uint64_t z = (*st += UINT64_C(0x9e3779b97f4a7c15));
  z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
  z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
  return z ^ (z >> 31);
}

#endif
