/* test_leaks.c: every block the library allocates is released, on success and on every injected allocation failure. */
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/*
 * Linked with -Wl,--wrap=malloc,--wrap=calloc,--wrap=free (mk/quality.mk):
 * the library's (and this file's) calls go through the wrappers, which count
 * the live blocks and make allocations fail once the countdown reaches zero.
 * GSL's and LAPACKE's own allocations happen inside their shared libraries
 * and are not counted.  Unlike test_nomem.c, which checks the status, this
 * checks that nothing leaks; it needs no sanitizer or valgrind, and found
 * that sphstab_kernel_alloc leaked its kernel when copying the name failed.
 */
void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t m);
void __wrap_free(void *p);
static long countdown = -1, live = 0;

static int fail_now(void)
{
  if (countdown == 0)
    return 1;
  if (countdown > 0)
    countdown--;
  return 0;
}

void *__wrap_malloc(size_t n)
{
  void *p = fail_now() ? NULL : __real_malloc(n);
  if (p)
    live++;
  return p;
}

void *__wrap_calloc(size_t n, size_t m)
{
  void *p = fail_now() ? NULL : __real_calloc(n, m);
  if (p)
    live++;
  return p;
}

void __wrap_free(void *p)
{
  if (p)
    live--;
  __real_free(p);
}

static double smooth(double q, void *data)
{
  double t = 1 - q / 2;
  (void)data;
  return t * t * t * (1 + 1.5 * q);
}

static void test_kernel_alloc(void)
{
  sphstab_kernel_def def;
  long k;
  int st, done = 0;
  test_begin("no leak from sphstab_kernel_alloc, on success and on each failing allocation");
  memset(&def, 0, sizeof def);
  def.support = 2.0;
  def.f = smooth;
  def.name = "leak-test kernel";
  for (k = 0; k < 50 && !done; k++) {
    sphstab_kernel *kern;
    live = 0;
    countdown = k;
    kern = sphstab_kernel_alloc(&def, &st);
    countdown = -1;
    if (kern != NULL) {
      check_true(live > 0, "a kernel holds memory");
      sphstab_kernel_free(kern);
      done = 1;
    } else {
      check_int(st, SPHSTAB_ENOMEM, "failure %ld: status", k);
    }
    check_true(live == 0, "allocation %ld failing: %ld blocks left", k, live);
  }
  check_true(done && k >= 3, "failures injected at %ld allocations, then success", k - 1);
  test_end();
}

static void test_gaussian_alloc(void)
{
  long k;
  int st, done = 0;
  test_begin("no leak from sphstab_kernel_gaussian_alloc; ENOMEM from each failing allocation");
  for (k = 0; k < 50 && !done; k++) {
    sphstab_kernel *kern;
    live = 0;
    countdown = k;
    kern = sphstab_kernel_gaussian_alloc(4.5, &st);
    countdown = -1;
    if (kern != NULL) {
      check_true(live > 0, "a kernel holds memory");
      sphstab_kernel_free(kern);
      done = 1;
    } else {
      check_int(st, SPHSTAB_ENOMEM, "failure %ld: status", k);
    }
    check_true(live == 0, "allocation %ld failing: %ld blocks left", k, live);
  }
  check_true(done && k >= 3, "failures injected at %ld allocations, then success", k - 1);
  test_end();
}

static void test_scene_alloc(void)
{
  sphstab_params p;
  long k;
  int st, done = 0;
  test_begin(
      "no leak from sphstab_scene_alloc and set_params, on success and on each failing allocation");
  sphstab_params_init(&p);
  p.h = 2.3;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  for (k = 0; k < 50 && !done; k++) {
    sphstab_scene *s;
    live = 0;
    countdown = k;
    s = sphstab_scene_alloc(&p, &st);
    countdown = -1;
    if (s != NULL) {
      sphstab_params q = p;
      long j;
      q.h = 4.1; /* a new geometry: the arrays are re-allocated */
      for (j = 0; j < 3; j++) {
        countdown = j;
        st = sphstab_scene_set_params(s, &q);
        countdown = -1;
        if (st == SPHSTAB_OK)
          break;
        check_int(st, SPHSTAB_ENOMEM, "set_params failure %ld", j);
      }
      check_int(st, SPHSTAB_OK, "set_params eventually succeeds");
      sphstab_scene_free(s);
      done = 1;
    } else {
      check_int(st, SPHSTAB_ENOMEM, "failure %ld: status", k);
    }
    check_true(live == 0, "allocation %ld failing: %ld blocks left", k, live);
  }
  check_true(done && k >= 2, "failures injected at %ld allocations, then success", k - 1);
  test_end();
}

int main(void)
{
  test_kernel_alloc();
  test_gaussian_alloc();
  test_scene_alloc();
  return check_summary();
}
