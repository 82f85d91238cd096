/* test_nomem.c: allocation failure at every allocation of scene and kernel construction gives ENOMEM and no crash. */
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/* Linked with -Wl,--wrap=malloc,--wrap=calloc (Makefile): the library's
 * allocations fail once the countdown reaches zero. */
void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t m);
static long countdown = -1;

void *__wrap_malloc(size_t n)
{
  if (countdown == 0)
    return NULL;
  if (countdown > 0)
    countdown--;
  return __real_malloc(n);
}

void *__wrap_calloc(size_t n, size_t m)
{
  if (countdown == 0)
    return NULL;
  if (countdown > 0)
    countdown--;
  return __real_calloc(n, m);
}

static double smooth(double q, void *data)
{
  double t = 1 - q / 2;
  (void)data;
  return t * t * t * (1 + 1.5 * q);
}

int main(void)
{
  long k;
  int st, failures = 0, successes = 0;
  sphstab_params p;
  sphstab_kernel_def def;
  test_begin("ENOMEM from every allocation of sphstab_scene_alloc and set_params");
  sphstab_params_init(&p);
  p.h = 2.3;
  for (k = 0; k < 50; k++) {
    sphstab_scene *s;
    countdown = k;
    s = sphstab_scene_alloc(&p, &st);
    countdown = -1;
    if (s != NULL) {
      sphstab_params q = p;
      int rs;
      q.h = 4.1; /* a geometry change re-allocates */
      countdown = 0;
      rs = sphstab_scene_set_params(s, &q);
      countdown = -1;
      check_int(rs, SPHSTAB_ENOMEM, "set_params under failing malloc");
      sphstab_scene_get_params(s, &q);
      check_true(q.h == p.h, "scene unchanged");
      sphstab_scene_free(s);
      successes++;
      break;
    }
    check_int(st, SPHSTAB_ENOMEM, "alloc %ld", k);
    failures++;
  }
  check_true(failures >= 2 && successes == 1, "failures injected (%d) then success", failures);
  test_end();

  test_begin("ENOMEM from every allocation of sphstab_kernel_alloc");
  memset(&def, 0, sizeof def);
  def.support = 2.0;
  def.f = smooth;
  failures = successes = 0;
  for (k = 0; k < 50; k++) {
    sphstab_kernel *kern;
    countdown = k;
    kern = sphstab_kernel_alloc(&def, &st);
    countdown = -1;
    if (kern != NULL) {
      sphstab_kernel_free(kern);
      successes++;
      break;
    }
    check_int(st, SPHSTAB_ENOMEM, "kernel alloc %ld", k);
    failures++;
  }
  check_true(failures >= 3 && successes == 1, "failures injected (%d) then success", failures);
  test_end();
  return check_summary();
}
