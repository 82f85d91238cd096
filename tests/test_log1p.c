/* test_log1p.c: the library's log1p (lib/core/log1p.h) against long double log1pl on a dense sample, its special cases, and glibc's log1p for comparison. */
#include <stdint.h>

#include "check.h"
#include "ulps.h"
#include "core/log1p.h"

/* The bound held (log1p.h states it): the largest error measured on the
 * sample below is about 0.8 ulp; fdlibm's method promises < 1. */
#define SPHSTAB_LOG1P_ULPS 1.0

static double worst_mine = 0.0, worst_libm = 0.0, worst_x = 0.0;
static long nsample = 0;

static void sample(double x)
{
  long double ref = log1pl((long double)x);
  double e = ulps(sphstab__log1p(x), ref), el = ulps(log1p(x), ref);
  nsample++;
  if (e > worst_mine) {
    worst_mine = e;
    worst_x = x;
  }
  worst_libm = fmax(worst_libm, el);
  check_true(e <= SPHSTAB_LOG1P_ULPS, "log1p(%.17g): %.3g ulp", x, e);
}

int main(int argc, char **argv)
{
  uint64_t st = 2385;
  long i;
  int k;
  (void)check_tier(argc, argv);
  test_begin("sphstab__log1p within 1 ulp of log1pl on (-1, 2^1023]: every binade of |x| from "
             "2^-1074 up, both signs, the thresholds of its regimes, x near -1");
  /* Random mantissas in every binade of |x| (positive up to 2^1023,
   * negative down to -1), 400 per binade. */
  for (k = -1074; k <= 1023; k++)
    for (i = 0; i < 400; i++) {
      double m = 1.0 + (double)(splitmix64(&st) >> 12) * 0x1p-52, x = ldexp(m, k);
      sample(x);
      if (x < 1.0)
        sample(-x);
    }
  /* Dense uniform samples where the result is O(1) and k changes. */
  for (i = 0; i < 400000; i++) {
    double x = -1.0 + 5.0 * (double)(splitmix64(&st) >> 11) * 0x1p-53;
    if (x > -1.0)
      sample(x);
  }
  /* The regime thresholds and their neighbours, and x near -1. */
  {
    static const double edges[] = {
        0.41421356237309503, -0.2928932188134524, 1.0, 3.0, 0x1p53, 0x1p54, -0.5,
        -1.0 + 0x1p-53,      -1.0 + 0x1p-30};
    size_t e;
    for (e = 0; e < sizeof edges / sizeof edges[0]; e++) {
      double x = edges[e];
      for (i = 0; i < 64; i++) {
        sample(x);
        x = nextafter(x, 0.0);
      }
    }
  }
  test_end();
  printf(
      "  %ld samples: worst %.3f ulp at x = %.17g (glibc's log1p on the same sample: %.3f ulp)\n",
      nsample, worst_mine, worst_x, worst_libm);

  test_begin("sphstab__log1p special cases: -1, below -1, NaN, +-inf, +-0, subnormals, DBL_MAX");
  check_true(sphstab__log1p(-1.0) == -HUGE_VAL, "log1p(-1) = -inf");
  check_true(isnan(sphstab__log1p(-1.5)) && isnan(sphstab__log1p(-HUGE_VAL)), "below -1: NaN");
  check_true(isnan(sphstab__log1p((double)NAN)), "NaN");
  check_true(sphstab__log1p(HUGE_VAL) == HUGE_VAL, "+inf");
  check_true(sphstab__log1p(0.0) == 0.0 && !signbit(sphstab__log1p(0.0)), "+0");
  check_true(sphstab__log1p(-0.0) == 0.0 && signbit(sphstab__log1p(-0.0)), "-0 keeps its sign");
  check_true(sphstab__log1p(0x1p-1074) == 0x1p-1074 && sphstab__log1p(-0x1p-1074) == -0x1p-1074,
             "the smallest subnormals");
  check_true(sphstab__log1p(0x1p-60) == 0x1p-60, "2^-60 is its own log1p");
  check_rel(sphstab__log1p(DBL_MAX), 709.782712893384, 1e-15, "log1p(DBL_MAX)");
  test_end();
  return check_summary();
}
