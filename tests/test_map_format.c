/* test_map_format.c: the library's number formatter (lib/core/format.c, sphstab_format_double) against the loop it replaces, byte for byte. */
#include <stdint.h>

#include "check.h"
#include "../lib/core/format.c"

/*
 * The oracle is the formatter of sphstab-map 0.3.0 and before, kept here
 * verbatim: snprintf "%.15g", "%.16g" until strtod reads the number back,
 * else "%.17g".  sphstab_format_double must give the same bytes for every
 * double: random bit patterns over the whole range (subnormals, huge
 * numbers, NaN and inf among them), log-uniform values where the fast path
 * applies and across its edges, decimals of 15, 16 and 17 digits and their
 * neighbours, the powers of two (whose ulp below is half the ulp above)
 * and their neighbours, exact halves where printf rounds half to even, and
 * the grid values of the maps.  The fast path must be the one taken for
 * nearly all of the values inside its range, or the test would not test it.
 */

static void old_format(char *buf, size_t size, double x)
{
  int prec;
  for (prec = 15; prec < 17; prec++) {
    snprintf(buf, size, "%.*g", prec, x);
    if (strtod(buf, NULL) == x)
      return;
  }
  snprintf(buf, size, "%.17g", x); /* always reads back (or NaN) */
}

static uint64_t rng = 0x9e3779b97f4a7c15ULL;
static uint64_t next(void)
{
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return rng;
}

static double from_bits(uint64_t b)
{
  double x;
  memcpy(&x, &b, sizeof x);
  return x;
}

static long nfast, nrange; /* values taken by the fast path; values inside its range */

static void same(double x)
{
  char got[40], want[40], fb[40];
  sphstab_format_double(x, got, sizeof got);
  old_format(want, sizeof want, x);
  check_true(strcmp(got, want) == 0, "%a: '%s', the old formatter '%s'", x, got, want);
  if (fabs(x) >= 1e-13 && fabs(x) < 1e16) {
    nrange++;
    nfast += fast(fb, x) > 0;
  }
}

/* x and its n neighbours either side, and their negatives. */
static void around(double x, int n)
{
  double lo = x, hi = x;
  int i;
  same(x);
  same(-x);
  for (i = 0; i < n; i++) {
    lo = nextafter(lo, -HUGE_VAL);
    hi = nextafter(hi, HUGE_VAL);
    same(lo);
    same(hi);
    same(-hi);
  }
}

int main(int argc, char **argv)
{
  /* Random values per class: 50000 in make test, 200000 in the deep tier
   * (--full), 20000 in the quick one. */
  int tier = check_tier(argc, argv);
  long i, n = tier == CHECK_FULL ? 200000 : tier == CHECK_QUICK ? 20000 : 50000;
  int k, e;
  char buf[64];
  test_begin("sphstab_format_double: special values, powers of two and ten, exact halves");
  same(0.0);
  same(-0.0);
  same(HUGE_VAL);
  same(-HUGE_VAL);
  same(nan(""));
  same(-nan(""));
  same(DBL_MIN);
  same(DBL_MAX);
  same(4.9406564584124654e-324);
  same(-4.9406564584124654e-324);
  same(M_PI);
  for (e = -1074; e <= 1023; e++)
    around(ldexp(1.0, e), 3);
  for (e = -20; e <= 20; e++)
    around(pow(10.0, e), 3);
  for (i = 0; i < 20000; i++) { /* halves, quarters of integers of 15 to 17 digits */
    double base = ldexp((double)(next() % (1ULL << 52)) + 4503599627370496.0, -(int)(i % 4));
    same(base / (1 + (double)(i % 3)));
    same(floor(base / 10) + 0.5);
    same((double)(int64_t)(next() % 900000000000000ULL + 100000000000000ULL) * 10 + 5);
  }
  test_end();

  test_begin("sphstab_format_double: decimals of 15, 16 and 17 digits and their neighbours");
  for (i = 0; i < n; i++) {
    int digits = 15 + (int)(i % 3), ex = (int)(next() % 40) - 20;
    uint64_t mant = next() % 900000000000000000ULL + 100000000000000000ULL;
    snprintf(buf, sizeof buf, "%llu", (unsigned long long)mant);
    buf[digits] = '\0';
    snprintf(buf + digits, sizeof buf - (size_t)digits, "e%d", ex);
    around(strtod(buf, NULL), 1);
  }
  test_end();

  test_begin("sphstab_format_double: random bits, and log-uniform values across the fast range");
  for (i = 0; i < n; i++) {
    double u = (double)(next() >> 11) / 9007199254740992.0;
    same(from_bits(next()));
    same(pow(10.0, -16.0 + 34.0 * u) * (next() & 1 ? 1.0 : -1.0));
    same(pow(10.0, -14.0 + 2.0 * u));
    same(pow(10.0, 15.0 + 2.0 * u));
  }
  for (k = 1; k < 1000; k++) { /* the grids of the maps: h/dx 0.8:3, theta/pi 0:1 */
    same(0.8 * (1.0 - k / 999.0) + 3.0 * (k / 999.0));
    same(M_PI * (k / 999.0));
    same(k / 999.0);
  }
  test_end();

  test_begin("sphstab_format_double: the fast path is the one taken inside its range");
  check_true(nrange > 100000 && nfast == nrange, "the fast path took %ld of %ld values", nfast,
             nrange);
  test_end();

  test_begin("sphstab_format_double: its contract (SPHSTAB_NUMBER_TEXT bytes hold any double; EINVAL)");
  {
    char text[SPHSTAB_NUMBER_TEXT] = "untouched";
    check_int(sphstab_format_double(2.385, NULL, sizeof text), SPHSTAB_EINVAL, "a NULL buffer");
    check_int(sphstab_format_double(2.385, text, sizeof text - 1), SPHSTAB_EINVAL,
              "a buffer shorter than SPHSTAB_NUMBER_TEXT");
    check_true(strcmp(text, "untouched") == 0, "nothing written on EINVAL");
    check_int(sphstab_format_double(-2.2250738585072014e-308, text, sizeof text), SPHSTAB_OK,
              "the longest text, the smallest normal");
    check_true(strcmp(text, "-2.2250738585072014e-308") == 0, "'%s'", text);
  }
  test_end();
  return check_summary();
}
