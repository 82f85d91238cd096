/* test_sincos.c: the library's sine and cosine of theta/2 (lib/core/sincos.h) against long double sinl and cosl on a dense sample of [0, pi/2], its special cases, and glibc's sin and cos for comparison. */
#include <stdint.h>

#include "check.h"
#include "ulps.h"
#include "core/sincos.h"

/* The bound held (sincos.h states it): the largest error measured on the
 * sample below is about 0.8 ulp (printed); the kernels' polynomial error
 * is below 2^-58 and the argument pi/2 - a carries about 2^-106, so the
 * rounding of the last additions dominates. */
#define SPHSTAB_SINCOS_ULPS 1.0

static double worst_s = 0.0, worst_c = 0.0, worst_xs = 0.0, worst_xc = 0.0, libm_s = 0.0,
              libm_c = 0.0;
static long nsample = 0, ndiff = 0;

static void sample(double a)
{
  long double ls, lc;
  double s, c, es, ec;
  if (!(a >= 0.0 && a <= 1.57079632679489655800))
    return;
  ls = sinl((long double)a);
  lc = cosl((long double)a);
  sphstab__sincos_half(a, &s, &c);
  es = ulps(s, ls);
  ec = ulps(c, lc);
  nsample++;
  ndiff += s != sin(a) || c != cos(a);
  if (es > worst_s) {
    worst_s = es;
    worst_xs = a;
  }
  if (ec > worst_c) {
    worst_c = ec;
    worst_xc = a;
  }
  libm_s = fmax(libm_s, ulps(sin(a), ls));
  libm_c = fmax(libm_c, ulps(cos(a), lc));
  check_true(es <= SPHSTAB_SINCOS_ULPS && ec <= SPHSTAB_SINCOS_ULPS, "sincos(%.17g): %.3g, %.3g ulp",
             a, es, ec);
}

int main(int argc, char **argv)
{
  uint64_t st = 2385;
  long i;
  int k;
  (void)check_tier(argc, argv);
  test_begin("sphstab__sincos_half within 1 ulp of sinl, cosl on [0, pi/2]: every binade of a from "
             "2^-1074 up, uniform samples, the neighbourhoods of 0, pi/4 and pi/2");
  /* Random mantissas in every binade of a (up to pi/2), 400 per binade. */
  for (k = -1074; k <= 0; k++)
    for (i = 0; i < 400; i++)
      sample(ldexp(1.0 + (double)(splitmix64(&st) >> 12) * 0x1p-52, k));
  /* Dense uniform samples of [0, pi/2]. */
  for (i = 0; i < 1000000; i++)
    sample(1.57079632679489655800 * (double)(splitmix64(&st) >> 11) * 0x1p-53);
  /* theta/2 of equispaced theta (the maps' columns), and the switch at
   * pi/4 and both ends, with their neighbours. */
  for (i = 0; i <= 4000; i++)
    sample(0.5 * (3.14159265358979323846 * (double)i / 4000.0));
  {
    static const double edges[] = {0.785398163397448309616, 1.57079632679489655800, 1e-8, 0x1p-26};
    size_t e;
    for (e = 0; e < sizeof edges / sizeof edges[0]; e++) {
      double up = edges[e], down = edges[e];
      for (i = 0; i < 64; i++) {
        sample(up);
        sample(down);
        up = nextafter(up, 2.0);
        down = nextafter(down, 0.0);
      }
    }
  }
  test_end();
  printf("  %ld samples: worst %.3f ulp (sin, a = %.17g), %.3f ulp (cos, a = %.17g); glibc's sin "
         "and cos on the same sample: %.3f, %.3f ulp; %ld samples (%.2f%%) differ from glibc's in "
         "sin or cos\n",
         nsample, worst_s, worst_xs, worst_c, worst_xc, libm_s, libm_c, ndiff,
         100.0 * (double)ndiff / (double)nsample);

  test_begin("sphstab__sincos_half special cases: +-0, the smallest subnormal, pi/4, pi/2 rounded");
  {
    double s, c;
    sphstab__sincos_half(0.0, &s, &c);
    check_true(s == 0.0 && !signbit(s) && c == 1.0, "a = 0: sin +0, cos 1");
    sphstab__sincos_half(-0.0, &s, &c);
    check_true(s == 0.0 && signbit(s) && c == 1.0, "a = -0: sin -0, cos 1");
    sphstab__sincos_half(0x1p-1074, &s, &c);
    check_true(s == 0x1p-1074 && c == 1.0, "a = 2^-1074: sin a = a, cos 1");
    sphstab__sincos_half(1.57079632679489655800, &s, &c);
    check_true(s == 1.0 && c == cos(1.57079632679489655800), "a = pi/2 rounded: sin 1, cos %.17g",
               c);
    sphstab__sincos_half(0.785398163397448309616, &s, &c);
    check_true(s == sin(0.785398163397448309616) && c == cos(0.785398163397448309616),
               "a = pi/4 rounded: glibc's correctly rounded values");
  }
  test_end();

  test_begin("sphstab__sincos_half odd (sine) and even (cosine) in a, bit for bit, on [-pi/2, 0)");
  for (i = 0; i < 100000; i++) {
    double a = 1.57079632679489655800 * (double)(splitmix64(&st) >> 11) * 0x1p-53, s, c, sm, cm;
    sphstab__sincos_half(a, &s, &c);
    sphstab__sincos_half(-a, &sm, &cm);
    check_true(sm == -s && cm == c, "sincos(-%.17g)", a);
  }
  test_end();
  return check_summary();
}
