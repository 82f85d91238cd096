/* test_zone_threads.c: the 2D/3D searches give the same bits on 1, 2, 3 and every thread (sphstab_scene_set_threads). */
#include <stdlib.h>

#include "check.h"
#include "core/parallel.h" /* sphstab__parallel */
#include "scenes.h"
#include "sphstab.h"

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* The searches of a fresh scene of p on `threads` threads (the zone grid
 * is planned by the first of them, on the same threads). */
static search_answers run(const sphstab_params *p, int threads)
{
  search_answers a;
  sphstab_scene *s = scene_or_exit(p);
  check_int(sphstab_scene_set_threads(s, threads), SPHSTAB_OK, "set_threads %d", threads);
  check_int(sphstab_scene_threads(s), threads, "threads %d kept", threads);
  a = search_answers_of(s, 0);
  sphstab_scene_free(s);
  return a;
}

typedef struct {
  size_t lo[SPHSTAB__MAX_THREADS], hi[SPHSTAB__MAX_THREADS];
  int calls[SPHSTAB__MAX_THREADS];
} split;

static void note(void *ctx, size_t lo, size_t hi, int part)
{
  split *w = (split *)ctx;
  w->lo[part] = lo;
  w->hi[part] = hi;
  w->calls[part]++;
}

/* sphstab__parallel: parts in order, contiguous, covering [0, n) once,
 * each run once; at most threads parts, at least min_per_part items each. */
static void check_split(int threads, size_t n, size_t min_per_part, int want_parts)
{
  split w;
  int parts, i;
  memset(&w, 0, sizeof w);
  parts = sphstab__parallel(threads, n, min_per_part, note, &w);
  check_int(parts, want_parts, "threads %d n %zu min %zu: parts", threads, n, min_per_part);
  for (i = 0; i < parts; i++) {
    check_int(w.calls[i], 1, "part %d run once", i);
    check_true(w.lo[i] == (i == 0 ? 0 : w.hi[i - 1]), "part %d starts where %d ends", i, i - 1);
    check_true(w.hi[i] >= w.lo[i] && (n == 0 || w.hi[i] - w.lo[i] >= min_per_part || parts == 1),
               "part %d has %zu items", i, w.hi[i] - w.lo[i]);
  }
  check_true(w.hi[parts - 1] == n, "the parts cover all %zu items", n);
}

int main(void)
{
  static const sphstab_lattice lats[] = {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL,
                                         SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC,
                                         SPHSTAB_LATTICE_FCC};
  static const int nthr[] = {2, 3, 0};
  /* Per lattice a stable and an unstable scene (cubic h/dx, rho0): the
   * simple cubic lattice has no stable one at these h/dx. */
  static const double hdx[5][2] = {{1.2, 1.5}, {1.0, 1.2}, {1.0, 1.2}, {1.0, 1.2}, {1.0, 1.2}};
  static const double rho0[5][2] = {{0.9, 1.01}, {0.9, 1.01}, {1.01, 0.9}, {0.9, 1.01}, {0.9, 1.01}};
  /* SPHSTAB_TEST_QUICK (make test SANITIZE=1): the 2D lattices and bcc. */
  const char *q = getenv("SPHSTAB_TEST_QUICK");
  int quick = q != NULL && strcmp(q, "1") == 0;
  size_t il, d, ih, it, a;
  int unstable = 0, stable = 0;
  sphstab_params p;
  test_begin("2D/3D searches: verdict, dt_max and the fastest mode bit for bit on 1, 2, 3 and all threads");
  check_true(sphstab__threads_resolve(0) >= 1, "every core is at least one thread");
  for (il = 0; il < 5; il++)
    for (d = 1; d < (il < 2 ? 3u : 2u); d++)
      for (ih = 0; ih < 2; ih++) {
        search_answers one, many;
        if (quick && (il == 2 || il == 4))
          continue;
        sphstab_params_init(&p);
        p.dim = il < 2 ? 2 : 3;
        p.lattice = lats[il];
        p.density = (sphstab_density)d;
        p.h = hdx[il][ih];
        p.alpha = 0.2;
        p.rho0 = rho0[il][ih];
        one = run(&p, 1);
        unstable += one.st_stab == SPHSTAB_OK && one.v == SPHSTAB_UNSTABLE;
        stable += one.st_stab == SPHSTAB_OK && one.v != SPHSTAB_UNSTABLE;
        for (it = 0; it < 3; it++) {
          /* Every core is a run of its own only when it is not 2 or 3
           * threads (on the 2-core machine it is the run of 2). */
          if (nthr[it] == 0 && sphstab__threads_resolve(0) <= 3)
            continue;
          many = run(&p, nthr[it]);
          check_int(many.st_stab, one.st_stab, "lattice %zu density %zu h %g threads %d: status", il, d,
                    p.h, nthr[it]);
          check_int(many.st_grow, one.st_grow, "status of max_growth");
          check_true(many.v == one.v && same(many.dt_max, one.dt_max) && same(many.rate, one.rate),
                     "lattice %zu density %zu h %g threads %d: verdict %d/%d dt_max %g/%g rate %g/%g",
                     il, d, p.h, nthr[it], (int)many.v, (int)one.v, many.dt_max, one.dt_max,
                     many.rate, one.rate);
          for (a = 0; a < (size_t)p.dim; a++)
            check_true(same(many.theta[a], one.theta[a]), "fastest mode component %zu", a);
        }
      }
  printf("  %d unstable and %d stable or marginal scenes\n", unstable, stable);
  check_true(unstable > 0 && stable > 0, "both verdicts among the scenes");
  test_end();
  test_begin("the split: parts in order, contiguous, each once, bounded by threads and the part size");
  check_split(3, 1000, 1, 3);
  check_split(2, 1001, 64, 2);
  check_split(8, 5, 2, 2);
  check_split(4, 3, 64, 1);
  check_split(1, 0, 64, 1);
  check_split(100, 10000, 1, SPHSTAB__MAX_THREADS);
  test_end();
  test_begin("set_threads: negative is EDOM, NULL is EINVAL, set_params keeps the number");
  {
    sphstab_scene *s;
    sphstab_params_init(&p);
    p.dim = 2;
    p.density = SPHSTAB_DENSITY_SUMMATION;
    s = scene_or_exit(&p);
    check_int(sphstab_scene_threads(s), 1, "default 1");
    check_int(sphstab_scene_set_threads(s, -1), SPHSTAB_EDOM, "-1");
    check_int(sphstab_scene_set_threads(NULL, 2), SPHSTAB_EINVAL, "NULL");
    check_int(sphstab_scene_threads(NULL), -1, "threads(NULL)");
    check_int(sphstab_scene_set_threads(s, 2), SPHSTAB_OK, "2");
    p.h = 1.7;
    check_int(sphstab_scene_set_params(s, &p), SPHSTAB_OK, "set_params (new geometry)");
    check_int(sphstab_scene_threads(s), 2, "kept across a new geometry");
    check_int(sphstab_scene_set_material(s, 1.02, 1.0), SPHSTAB_OK, "set_material");
    check_int(sphstab_scene_threads(s), 2, "kept across set_material");
    sphstab_scene_free(s);
  }
  test_end();
  return check_summary();
}
