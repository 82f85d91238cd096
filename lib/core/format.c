/* format.c: a double as text, the first of %.15g, %.16g, %.17g that reads back exactly, by exact integer arithmetic where it applies (sphstab/report.h). */
#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab/report.h"

/*
 * The text is what the loop of the slow path gives: snprintf "%.15g",
 * "%.16g" until strtod reads the number back, else "%.17g".  The fast
 * path gets the same bytes without either.  Method: a normal double
 * x = m 2^q (2^52 <= m < 2^53) with 1e-13 <= |x| < 1e16 is scaled exactly
 * to X = |x| 10^s, s = 16 - E, E = floor(log10 |x|), held as the integer
 * X 2^T = m 5^s 2^(q + s + T) in 128 bits (T >= 2 bits of fraction; at
 * most 2^126).  Its 17, 16 and 15 significant digits are X rounded half
 * to even, as glibc's printf rounds in the default rounding mode; a
 * rounded D reads back as x iff |D - X| is below half an ulp,
 * 5^s 2^(q + s - 1), the half-ulp below x halved when m = 2^52.  (D is
 * never at half an ulp here, where strtod's ties would matter: below 2^53
 * a midpoint of two doubles has more significant digits than 16, and
 * above it D - X is even where the half-ulp is 1.)  The text is then
 * printf's %g layout of the digits.  0, -0 and inf are written directly;
 * every other number (NaN, subnormals, the rest of the range), and a
 * compiler without 128-bit integers, takes the slow path.
 * tests/test_map_format.c holds the two against the old loop over
 * millions of values, boundaries and ties.
 */

static void slow(char *buf, size_t size, double x)
{
  int prec;
  for (prec = 15; prec < 17; prec++) {
    snprintf(buf, size, "%.*g", prec, x);
    if (strtod(buf, NULL) == x)
      return;
  }
  snprintf(buf, size, "%.17g", x); /* always reads back (or NaN) */
}

#ifdef __SIZEOF_INT128__
__extension__ typedef unsigned __int128 u128;

/* clang-format off */
/* 5^s for s < 28; five(s) up to 5^29. */
static const uint64_t pow5[28] = {1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL,
  390625ULL, 1953125ULL, 9765625ULL, 48828125ULL, 244140625ULL, 1220703125ULL, 6103515625ULL,
  30517578125ULL, 152587890625ULL, 762939453125ULL, 3814697265625ULL, 19073486328125ULL,
  95367431640625ULL, 476837158203125ULL, 2384185791015625ULL, 11920928955078125ULL,
  59604644775390625ULL, 298023223876953125ULL, 1490116119384765625ULL, 7450580596923828125ULL};
/* clang-format on */
static u128 five(int s) { return (u128)pow5[s < 28 ? s : 27] * (s < 28 ? 1U : s == 28 ? 5U : 25U); }
#define TEN17 100000000000000000ULL
static const char pairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536"
    "37383940414243444546474849505152535455565758596061626364656667686970717273"
    "7475767778798081828384858687888990919293949596979899";

/* The 8 digits of v (v < 10^8) into d, two at a time in 32 bits. */
static void eight(char *d, uint32_t v)
{
  uint32_t hi = v / 10000, lo = v % 10000;
  memcpy(d, pairs + 2 * (hi / 100), 2);
  memcpy(d + 2, pairs + 2 * (hi % 100), 2);
  memcpy(d + 4, pairs + 2 * (lo / 100), 2);
  memcpy(d + 6, pairs + 2 * (lo % 100), 2);
}

/* printf's %.Pg of the P digits of a (a < 10^P, P <= 17) whose first has
 * exponent e, after the sign; the length. */
static size_t g_text(char *buf, int neg, uint64_t a, int P, int e)
{
  char d[24], *p = buf;
  int k = P, i;
  /* The 17 digits of a, leading zeros included (d[0] is 0 below 10^16),
   * as 1 + 8 + 8; then the P that a has, from d + 17 - P. */
  uint64_t top = a / 100000000U;
  eight(d + 9, (uint32_t)(a % 100000000U));
  eight(d + 1, (uint32_t)(top % 100000000U));
  d[0] = (char)('0' + top / 100000000U);
  if (P < 17)
    memmove(d, d + 17 - P, (size_t)P);
  while (k > 1 && d[k - 1] == '0') /* %g drops trailing zeros */
    k--;
  if (neg)
    *p++ = '-';
  if (e < -4 || e >= P) { /* d.ddde+XX */
    *p++ = d[0];
    if (k > 1)
      *p++ = '.';
    memcpy(p, d + 1, (size_t)(k - 1));
    p += k - 1;
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    e = abs(e);
    *p++ = (char)('0' + e / 10);
    *p++ = (char)('0' + e % 10);
  } else if (e < 0) { /* 0.000ddd */
    *p++ = '0';
    *p++ = '.';
    memset(p, '0', (size_t)(-e - 1));
    p += -e - 1;
    memcpy(p, d, (size_t)k);
    p += k;
  } else { /* ddd.ddd, or ddd000 */
    for (i = 0; i <= e; i++)
      *p++ = i < k ? d[i] : '0';
    if (k > e + 1) {
      *p++ = '.';
      memcpy(p, d + i, (size_t)(k - i));
      p += k - i;
    }
  }
  *p = '\0';
  return (size_t)(p - buf);
}

/* The 17 digits I and the fraction frac / 2^T of X rounded to 17 - j digits
 * (p = 10^j: a constant where it is inlined), half to even: those digits,
 * and in *scaled that value on the scale of I. */
static inline uint64_t round_to(uint64_t I, u128 frac, int T, uint64_t p, uint64_t *scaled)
{
  uint64_t a = I / p, b = I % p;
  u128 r = ((u128)b << T) | frac, half = (u128)p << (T - 1);
  a += r > half || (r == half && (a & 1));
  *scaled = a * p;
  return a;
}

/* The fast path into buf (32 bytes); its length, or 0 where it does not apply. */
static size_t fast(char *buf, double x)
{
  uint64_t bits, m, I, a, D;
  u128 X, frac, H, lo, d;
  int q, E, s, u, T, j, e, neg;
  memcpy(&bits, &x, sizeof bits);
  neg = (int)(bits >> 63);
  q = (int)((bits >> 52) & 0x7ff);
  m = bits & ((1ULL << 52) - 1);
  if (q == 0x7ff || (q == 0 && m == 0)) { /* inf reads back at 15 digits; NaN does not */
    if (m != 0)
      return 0;
    strcpy(buf, neg ? (q ? "-inf" : "-0") : (q ? "inf" : "0"));
    return strlen(buf);
  }
  if (q < 1023 - 44 || q > 1023 + 53)
    return 0; /* subnormal, or outside 2^-44 .. 2^54 (1e-13 .. 1e16 and a little more) */
  m |= 1ULL << 52;
  q -= 1075;                                              /* |x| = m 2^q */
  /* floor(log10 |x|), or 1 low: floor of the product, |q + 52| < 100, by the
   * truncation of a positive number. */
  E = (int)((double)(q + 52) * 0.30102999566398120 + 100.0) - 100;
  for (E = E < -13 ? -13 : E > 15 ? 15 : E;;) {
    s = 16 - E;
    u = q + s;
    T = (u < 0 ? -u : 0) + 2;
    X = (u128)m * five(s) << (u + T);
    I = (uint64_t)(X >> T);
    if (I >= TEN17 / 10 && I < TEN17)
      break;
    if ((E += I < TEN17 / 10 ? -1 : 1) < -13 || E > 15)
      return 0;
  }
  frac = X & (((u128)1 << T) - 1);
  H = five(s) << (u + T - 1);
  lo = m == 1ULL << 52 ? H >> 1 : H; /* the half-ulp below a power of 2 */
  for (j = 2; j >= 0; j--) {         /* 15, 16, 17 digits */
    a = j == 2 ? round_to(I, frac, T, 100, &D)
        : j    ? round_to(I, frac, T, 10, &D)
               : round_to(I, frac, T, 1, &D);
    e = E + (D == TEN17);
    d = (u128)D << T;
    if (j == 0 || (d >= X ? d - X < H : X - d < lo))
      return g_text(buf, neg, D == TEN17 ? a / 10 : a, 17 - j, e);
  }
  return 0;
}
#endif

int sphstab_format_double(double x, char *buf, size_t size)
{
  if (buf == NULL || size < SPHSTAB_NUMBER_TEXT)
    return SPHSTAB_EINVAL;
#ifdef __SIZEOF_INT128__
  if (fast(buf, x) > 0)
    return SPHSTAB_OK;
#endif
  slow(buf, size, x);
  return SPHSTAB_OK;
}
