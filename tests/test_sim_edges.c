/* test_sim_edges.c: the integrator and the fits at the edges of their domain: a status, never undefined behaviour or a wrong number. */
#include <stdint.h>
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/* The default periodic scene on n particles (cubic, h = dx = 1). */
static sphstab_sim *chain(size_t n, double dt, sphstab_density d)
{
  sphstab_params p;
  int st;
  sphstab_sim *sim;
  sphstab_params_init(&p);
  p.dt = dt;
  p.density = d;
  sim = sphstab_sim_alloc(&p, n, SPHSTAB_PERIODIC, &st);
  if (sim == NULL) {
    printf("FAIL: sim_alloc: %s\n", sphstab_strerror(st));
    exit(1);
  }
  return sim;
}

/* dt = 1e100 and a kick moved a particle by 1e90 box lengths: converting
 * its ring wrap count to a long overflowed (UBSan aborted).  Now the step
 * that would leave the representable range (2^20 box lengths) ends with
 * EBLOWUP and keeps the last state. */
static void test_huge_dt(void)
{
  static const sphstab_density d[] = {SPHSTAB_DENSITY_NEIGHBOUR, SPHSTAB_DENSITY_SUMMATION,
                                      SPHSTAB_DENSITY_CONTINUITY};
  size_t i;
  test_begin("dt = 1e100 and a kick: EBLOWUP, the state kept, no overflow");
  for (i = 0; i < 3; i++) {
    sphstab_sim *sim = chain(16, 1e100, d[i]);
    double xi[16], v[16];
    check_int(sphstab_sim_kick(sim, 3, 1.0), SPHSTAB_OK, "kick");
    check_int(sphstab_sim_step(sim, 5), SPHSTAB_EBLOWUP, "density %zu: step", i);
    check_true(sphstab_sim_steps(sim) == 0, "no step completed (%zu)", sphstab_sim_steps(sim));
    sphstab_sim_get_state(sim, xi, v);
    check_true(xi[3] == 0.0 && v[3] == 1.0, "the state before the step is kept");
    sphstab_sim_free(sim);
  }
  test_end();
}

/* set_state with a displacement of 1e300: the same overflow in the wrap
 * count and a signed subtraction of wrap counts.  Refused now; 1e5 box
 * lengths (inside the range) is accepted and steps cleanly. */
static void test_huge_displacement(void)
{
  sphstab_sim *sim = chain(16, 0.1, SPHSTAB_DENSITY_SUMMATION);
  double xi[16] = {0}, L = 16.0;
  test_begin("set_state: a displacement beyond 2^20 box lengths is EDOM, one inside works");
  xi[5] = 1e300;
  check_int(sphstab_sim_set_state(sim, xi, NULL), SPHSTAB_EDOM, "1e300");
  xi[5] = -1e300;
  check_int(sphstab_sim_set_state(sim, xi, NULL), SPHSTAB_EDOM, "-1e300");
  xi[5] = 1048577.0 * L;
  check_int(sphstab_sim_set_state(sim, xi, NULL), SPHSTAB_EDOM, "just beyond 2^20 L");
  xi[5] = 1e5 * L + 0.123;
  check_int(sphstab_sim_set_state(sim, xi, NULL), SPHSTAB_OK, "1e5 L + 0.123");
  check_int(sphstab_sim_step(sim, 10), SPHSTAB_OK, "steps from there");
  /* Perturbations keep the state representable, and change nothing when
   * they refuse. */
  check_int(sphstab_sim_set_state(sim, NULL, NULL), SPHSTAB_OK, "reset");
  check_int(sphstab_sim_add_mode(sim, 3, 1e300, 0, SPHSTAB_FIELD_POSITION), SPHSTAB_EDOM,
            "mode of 1e300 dx");
  check_int(sphstab_sim_add_mode(sim, 3, DBL_MAX, 0, SPHSTAB_FIELD_VELOCITY), SPHSTAB_OK,
            "velocity mode of DBL_MAX");
  check_int(sphstab_sim_add_mode(sim, 3, DBL_MAX, 0, SPHSTAB_FIELD_VELOCITY), SPHSTAB_EDOM,
            "a second one overflows");
  check_int(sphstab_sim_kick(sim, 0, DBL_MAX), SPHSTAB_EDOM, "kick to inf");
  sphstab_sim_get_state(sim, xi, NULL);
  check_true(xi[0] == 0.0 && xi[3] == 0.0, "refused perturbations changed nothing");
  check_int(sphstab_sim_step(sim, 3), SPHSTAB_EBLOWUP, "DBL_MAX velocities blow up in the step");
  sphstab_sim_free(sim);
  test_end();
}

/* k = 2^63 on n = 16: 2k wrapped to 0 and passed the check "2k > n". */
static void test_huge_mode(void)
{
  sphstab_sim *sim = chain(16, 0.1, SPHSTAB_DENSITY_SUMMATION);
  size_t big = (size_t)1 << (sizeof(size_t) * 8 - 1), k;
  double c, s, out[4];
  test_begin("mode numbers: k > n/2 refused without computing 2k (k = 2^63 on n = 16)");
  for (k = 0; k < 3; k++) {
    size_t kk = k == 0 ? big : k == 1 ? big + 4 : 9;
    check_int(sphstab_sim_add_mode(sim, kk, 1e-3, 0, SPHSTAB_FIELD_POSITION), SPHSTAB_EDOM,
              "add_mode %zu", kk);
    check_int(sphstab_sim_mode_amplitude(sim, kk, SPHSTAB_FIELD_POSITION, &c, &s), SPHSTAB_EDOM,
              "mode_amplitude %zu", kk);
    check_int(sphstab_sim_record(sim, 3, SPHSTAB_RECORD_MODE_POSITION, kk, out, NULL),
              SPHSTAB_EDOM, "record %zu", kk);
  }
  /* k = n/2 = 8 is the last valid one, with the 1/n weight. */
  check_int(sphstab_sim_add_mode(sim, 8, 1e-3, 0, SPHSTAB_FIELD_POSITION), SPHSTAB_OK, "k = 8");
  check_int(sphstab_sim_mode_amplitude(sim, 8, SPHSTAB_FIELD_POSITION, &c, &s), SPHSTAB_OK, "k = 8");
  check_rel(c, 1e-3, 4 * DBL_EPSILON, "k = n/2 projects back (exact cosines +-1)");
  sphstab_sim_free(sim);
  test_end();
}

/* fit_recurrence(a, SIZE_MAX - 1, SIZE_MAX): first + 4 wrapped and the
 * length check passed (then read out of bounds).  Indices beyond what any
 * array holds are EINVAL (a negative count converted); below that the
 * window's length is checked as last - first. */
static void test_recurrence_wrap(void)
{
  double a[8] = {1, 2, 3, 4, 5, 6, 7, 8}, p = -1, q = -1;
  size_t big = (size_t)PTRDIFF_MAX / sizeof(double);
  test_begin("fit_recurrence: window length checked as last - first (no wraparound)");
  check_int(sphstab_fit_recurrence(a, SIZE_MAX - 1, SIZE_MAX, &p, &q), SPHSTAB_EINVAL,
            "SIZE_MAX - 1, SIZE_MAX");
  check_int(sphstab_fit_recurrence(a, SIZE_MAX - 3, 2, &p, &q), SPHSTAB_EINVAL,
            "first beyond any array");
  check_int(sphstab_fit_recurrence(a, big - 1, big, &p, &q), SPHSTAB_EDOM, "big - 1, big");
  check_int(sphstab_fit_recurrence(a, big - 3, 2, &p, &q), SPHSTAB_EDOM, "last < first");
  check_int(sphstab_fit_recurrence(a, 5, 5, &p, &q), SPHSTAB_EDOM, "empty");
  check_true(p == -1 && q == -1, "outputs untouched on failure");
  test_end();
}

/* sim_alloc(SIZE_MAX) computed 10 n sizeof(double) wrapped (saved only by
 * a later calloc); now every size goes through a checked multiply, and an
 * n beyond what any array holds (a negative count converted) is EINVAL. */
static void test_alloc_huge(void)
{
  sphstab_params p;
  int st = -1;
  size_t big = (size_t)PTRDIFF_MAX / sizeof(double);
  test_begin("sim_alloc with n near SIZE_MAX: ENOMEM from a checked size, no wrapped allocation");
  sphstab_params_init(&p);
  check_true(sphstab_sim_alloc(&p, SIZE_MAX, SPHSTAB_PERIODIC, &st) == NULL, "periodic SIZE_MAX");
  check_int(st, SPHSTAB_EINVAL, "status: SIZE_MAX is -1, not a size");
  st = -1;
  check_true(sphstab_sim_alloc(&p, big, SPHSTAB_PERIODIC, &st) == NULL, "periodic PTRDIFF_MAX/8");
  check_int(st, SPHSTAB_ENOMEM, "status");
  st = -1;
  check_true(sphstab_sim_alloc(&p, big, SPHSTAB_FIXED_ENDS, &st) == NULL,
             "fixed ends PTRDIFF_MAX/8");
  check_int(st, SPHSTAB_ENOMEM, "status");
  test_end();
}

/* fit_growth with dt = 5e-324 returned OK with rate = inf; NaN samples
 * were read as zeros. */
static void test_fit_growth_edges(void)
{
  double a[64];
  size_t i;
  sphstab_growth_fit fit;
  test_begin("fit_growth: a rate that overflows at tiny dt is EDOM; NaN and inf samples are EDOM");
  for (i = 0; i < 64; i++)
    a[i] = 1e-10 * exp(0.0371 * (double)i);
  check_int(sphstab_fit_growth(a, 64, 5e-324, &fit), SPHSTAB_EDOM, "dt = 5e-324");
  check_int(sphstab_fit_growth(a, 64, 1e-300, &fit), SPHSTAB_OK, "dt = 1e-300 is representable");
  /* slope 0.0371 per step to round-off of the fit (64 points of ln). */
  check_rel(fit.rate * 1e-300, 0.0371, 1e-12, "rate at dt = 1e-300");
  a[30] = (double)NAN;
  check_int(sphstab_fit_growth(a, 64, 0.1, &fit), SPHSTAB_EDOM, "a NaN sample");
  a[30] = (double)INFINITY;
  check_int(sphstab_fit_growth(a, 64, 0.1, &fit), SPHSTAB_EDOM, "an infinite sample");
  a[30] = 1e-10 * exp(0.0371 * 30);
  check_int(sphstab_fit_growth(a, 64, 0.1, &fit), SPHSTAB_OK, "restored series");
  check_int(sphstab_fit_growth(a, SIZE_MAX, 0.1, &fit), SPHSTAB_EINVAL,
            "n = SIZE_MAX: -1, not a size");
  check_int(sphstab_fit_growth(a, (size_t)PTRDIFF_MAX / sizeof(double), 0.1, &fit), SPHSTAB_ENOMEM,
            "n = PTRDIFF_MAX / 8: the work space size is checked first");
  test_end();
}

int main(void)
{
  test_huge_dt();
  test_huge_displacement();
  test_huge_mode();
  test_recurrence_wrap();
  test_alloc_huge();
  test_fit_growth_edges();
  return check_summary();
}
