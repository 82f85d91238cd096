/* check.h: a small gsl_test-style harness; each test prints one PASS or FAIL line for tests/run.sh. */
#ifndef SPHSTAB_CHECK_H
#define SPHSTAB_CHECK_H

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * Usage:
 *   test_begin("kernel normalisation");
 *   check_rel(got, want, 1e-10, "C_%d of %s", d, name);
 *   test_end();
 * A test fails if any of its checks fails; the first few failing checks are
 * printed with their values.  main returns check_summary().
 */

static const char *check_name_ = "";
static int check_nfail_ = 0;  /* failing checks in the current test */
static long check_ncheck_ = 0; /* checks in the current test */
static double check_worst_ = 0.0;
/* With CHECK_WORST=1 in the environment, the check that set the worst
 * ratio and its values, printed under the PASS line: which check a
 * recorded "worst" is, and why it moved when it moves. */
static char check_worst_at_[320] = "";
static int check_passed_ = 0, check_failed_ = 0;

static inline void test_begin(const char *name)
{
  check_name_ = name;
  check_nfail_ = 0;
  check_ncheck_ = 0;
  check_worst_ = 0.0;
  check_worst_at_[0] = '\0';
}

static inline void test_end(void)
{
  if (check_nfail_ == 0) {
    printf("PASS: %s (%ld checks, worst %.3g of tolerance)\n", check_name_, check_ncheck_,
           check_worst_);
    if (check_worst_at_[0] != '\0')
      printf("  worst: %s\n", check_worst_at_);
    check_passed_++;
  } else {
    printf("FAIL: %s (%d of %ld checks failed)\n", check_name_, check_nfail_, check_ncheck_);
    check_failed_++;
  }
  fflush(stdout);
}

#if defined(__GNUC__)
#define CHECK_PRINTF_(i) __attribute__((format(printf, i, 0)))
#define CHECK_PRINTF_V(i) __attribute__((format(printf, i, i + 1)))
#else
#define CHECK_PRINTF_(i)
#define CHECK_PRINTF_V(i)
#endif

/* What a check compared, for its message: formatted only when the
 * message is printed (a failure, or the worst under CHECK_WORST=1), since
 * a test makes up to millions of checks and formatting two 17-digit
 * numbers costs more than most of them. */
typedef struct {
  int kind; /* 0: a condition, 1: relative, 2: absolute, 3: integers */
  double got, want, err, tol;
} check_values_;

static inline void check_values_text_(const check_values_ *v, char *out, size_t n)
{
  if (v->kind == 1)
    snprintf(out, n, "got %.17g, want %.17g, relative error %.3g > %.3g", v->got, v->want, v->err,
             v->tol);
  else if (v->kind == 2)
    snprintf(out, n, "got %.17g, want %.17g, error %.3g > %.3g", v->got, v->want, v->err, v->tol);
  else if (v->kind == 3)
    snprintf(out, n, "got %d, want %d", (int)v->got, (int)v->want);
  else
    snprintf(out, n, "condition is false");
}

CHECK_PRINTF_(3)
static inline void check_report_(int ok, double ratio, const char *fmt, va_list ap,
                                 const check_values_ *v)
{
  char what[160];
  check_ncheck_++;
  if (ratio > check_worst_ && ratio == ratio) {
    const char *w = getenv("CHECK_WORST");
    check_worst_ = ratio;
    if (w != NULL && w[0] == '1') {
      va_list aq;
      int len;
      va_copy(aq, ap);
      len = vsnprintf(check_worst_at_, sizeof check_worst_at_ - 100, fmt, aq);
      va_end(aq);
      check_values_text_(v, what, sizeof what);
      if (len > 0)
        snprintf(check_worst_at_ + strlen(check_worst_at_), 100, ": %.96s", what);
    }
  }
  if (!ok) {
    if (check_nfail_ < 8) {
      check_values_text_(v, what, sizeof what);
      printf("  failed: ");
      vprintf(fmt, ap);
      printf(": %s\n", what);
    }
    check_nfail_++;
  }
}

/* A condition. */
CHECK_PRINTF_V(2)
static inline void check_true(int cond, const char *fmt, ...)
{
  check_values_ v = {0, 0.0, 0.0, 0.0, 0.0};
  va_list ap;
  va_start(ap, fmt);
  check_report_(cond != 0, cond ? 0.0 : 1.0, fmt, ap, &v);
  va_end(ap);
}

/* |got - want| <= tol |want| (or <= tol when want = 0). */
CHECK_PRINTF_V(4)
static inline void check_rel(double got, double want, double tol, const char *fmt, ...)
{
  va_list ap;
  double err = fabs(got - want), den = want != 0.0 ? fabs(want) : 1.0;
  int ok = err <= tol * den && got == got && want == want;
  check_values_ v;
  v.kind = 1;
  v.got = got;
  v.want = want;
  v.err = err / den;
  v.tol = tol;
  va_start(ap, fmt);
  check_report_(ok, tol > 0 ? err / den / tol : (err > 0 ? 1e300 : 0.0), fmt, ap, &v);
  va_end(ap);
}

/* |got - want| <= tol. */
CHECK_PRINTF_V(4)
static inline void check_abs(double got, double want, double tol, const char *fmt, ...)
{
  va_list ap;
  double err = fabs(got - want);
  int ok = err <= tol && got == got && want == want;
  check_values_ v;
  v.kind = 2;
  v.got = got;
  v.want = want;
  v.err = err;
  v.tol = tol;
  va_start(ap, fmt);
  check_report_(ok, tol > 0 ? err / tol : (err > 0 ? 1e300 : 0.0), fmt, ap, &v);
  va_end(ap);
}

/* An integer status. */
CHECK_PRINTF_V(3)
static inline void check_int(int got, int want, const char *fmt, ...)
{
  check_values_ v;
  va_list ap;
  v.kind = 3;
  v.got = (double)got;
  v.want = (double)want;
  v.err = v.tol = 0.0;
  va_start(ap, fmt);
  check_report_(got == want, got == want ? 0.0 : 1.0, fmt, ap, &v);
  va_end(ap);
}

static inline int check_summary(void)
{
  printf("# %d passed, %d failed\n", check_passed_, check_failed_);
  return check_failed_ ? 1 : 0;
}

/* 1 when SPHSTAB_TEST_QUICK is "1" (make test SANITIZE=1, make valgrind):
 * a test then runs its smaller subset.  make test sets it to "0", so its
 * mere presence means nothing. */
static inline int check_quick(void)
{
  const char *q = getenv("SPHSTAB_TEST_QUICK");
  return q != NULL && q[0] == '1' && q[1] == '\0';
}

/* The tiers of a test program: CHECK_SUITE is what make test runs,
 * CHECK_QUICK its smaller subset (check_quick), CHECK_FULL the deep sweep
 * that make check-full runs (the option --full, which wins over
 * SPHSTAB_TEST_QUICK).  For a program whose only option is --full; any
 * other argument prints the usage and exits with status 2, which
 * tests/run.sh counts as a failure. */
enum { CHECK_QUICK, CHECK_SUITE, CHECK_FULL };

static inline int check_tier(int argc, char **argv)
{
  int i, full = 0;
  for (i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--full") != 0) {
      fprintf(stderr, "usage: %s [--full]\n", argv[0]);
      exit(2);
    }
    full = 1;
  }
  return full ? CHECK_FULL : check_quick() ? CHECK_QUICK : CHECK_SUITE;
}

#endif
