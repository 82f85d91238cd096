/* test_search_kept.c: a scene keeps its last search's answers for sphstab_stability and sphstab_max_growth_k, and every setter that changes them makes the next call search again. */
#include "cases.h"
#include "check.h"
#include "plan/scene.h" /* white-box: sphstab__set_dt and sphstab__set_material, the map's updates */
#include "scenes.h"
#include "sphstab.h"

/*
 * sphstab_stability and sphstab_max_growth_k answer from one search, kept
 * in the scene after the first of them, so that the usual pair searches
 * once.  What this holds, bit for bit (the kept answers are copies, so
 * nothing less than equality is right):
 *   - either order of the two calls, and a repeat, gives a fresh scene's
 *     answers;
 *   - after each setter that changes the scene (sphstab_scene_set_params
 *     with a new geometry, with the same geometry and another strain or dt,
 *     sphstab_scene_set_material, and the map's own sphstab__set_material
 *     and sphstab__set_dt) the answers are those of a fresh scene of the new
 *     parameters, which differ from the old ones in at least one answer
 *     (checked, so that a setter that forgot the kept answers fails here);
 *   - a refused set_params (dx < 0) keeps the scene and its answers;
 *   - sphstab_scene_set_threads(2) gives the same answers (the search's
 *     are the same on any number of threads).
 * The scenes: the chain, the square lattice (viscous fluids) and a
 * hexagonal elastic solid, each in compression (stable, dt_max finite)
 * and in tension (unstable).
 */

static int same(const search_answers *a, const search_answers *b)
{
  return search_answers_same(a, b);
}

/* The answers of a fresh scene of p. */
static search_answers fresh(const sphstab_params *p)
{
  sphstab_scene *sc = scene_or_exit(p);
  search_answers a = search_answers_of(sc, 0);
  sphstab_scene_free(sc);
  return a;
}

/* After a setter: the scene's answers are fresh(p), and differ from old. */
static void check_after(sphstab_scene *sc, int st, const sphstab_params *p,
                        const search_answers *old, const char *what, const char *setter)
{
  search_answers now, want = fresh(p);
  check_int(st, SPHSTAB_OK, "%s: %s", what, setter);
  now = search_answers_of(sc, 0);
  check_true(now.st_stab == SPHSTAB_OK && now.st_grow == SPHSTAB_OK, "%s: after %s: the searches",
             what, setter);
  check_true(same(&now, &want),
             "%s: after %s: a fresh scene's answers (dt_max %.17g / %.17g, "
             "rate %.17g / %.17g)",
             what, setter, now.dt_max, want.dt_max, now.rate, want.rate);
  check_true(!same(&want, old), "%s: %s changes an answer (else this check proves nothing)", what,
             setter);
}

static void one(sphstab_params p, double rho, const char *what)
{
  sphstab_params t = p, q;
  sphstab_scene *sc;
  search_answers a0, a1, a;
  tc_strain(&p, rho, 0.01);
  tc_strain(&t, rho, -0.01);
  sc = scene_or_exit(&p);
  a0 = search_answers_of(sc, 0);
  check_true(a0.st_stab == SPHSTAB_OK && a0.st_grow == SPHSTAB_OK && a0.v != SPHSTAB_UNSTABLE &&
                 a0.dt_max < HUGE_VAL,
             "%s: compression: the searches, not unstable, a finite dt_max (%g)", what, a0.dt_max);
  a = search_answers_of(sc, 1);
  check_true(same(&a, &a0), "%s: asked again, in the other order: the same answers", what);
  a1 = fresh(&p);
  check_true(same(&a1, &a0), "%s: a fresh scene's answers", what);
  {
    sphstab_scene *s2 = scene_or_exit(&p);
    a = search_answers_of(s2, 1);
    sphstab_scene_free(s2);
    check_true(same(&a, &a0), "%s: max_growth_k first on a fresh scene: the same answers", what);
  }

  /* A refused set_params keeps the scene and its answers. */
  q = t;
  q.dx = -1.0;
  check_true(sphstab_scene_set_params(sc, &q) != SPHSTAB_OK, "%s: dx < 0 refused", what);
  a = search_answers_of(sc, 0);
  check_true(same(&a, &a0), "%s: after a refused set_params: the same answers", what);

  /* The same geometry, another strain (tension: unstable). */
  check_after(sc, sphstab_scene_set_params(sc, &t), &t, &a0, what, "set_params (tension)");
  a1 = search_answers_of(sc, 0);
  check_true(a1.v == SPHSTAB_UNSTABLE, "%s: tension is unstable", what);
  /* Another dt (the unstable rate is the scheme's at dt). */
  q = t;
  q.dt = 0.5 * t.dt;
  check_after(sc, sphstab_scene_set_params(sc, &q), &q, &a1, what, "set_params (dt / 2)");
  /* The map's dt update. */
  a = search_answers_of(sc, 0);
  check_after(sc, sphstab__set_dt(sc, t.dt), &t, &a, what, "sphstab__set_dt");
  /* A new geometry (h/dx 1.1 larger). */
  q = t;
  q.h = 1.1 * t.h;
  check_after(sc, sphstab_scene_set_params(sc, &q), &q, &a1, what, "set_params (h 1.1x)");
  /* The material: back to compression through rho0, by both entry points. */
  a = search_answers_of(sc, 0);
  q.rho0 = p.rho0;
  check_after(sc, sphstab_scene_set_material(sc, q.rho0, q.bulk_modulus), &q, &a, what,
              "set_material (compression)");
  a = search_answers_of(sc, 0);
  q.rho0 = t.rho0;
  check_after(sc, sphstab__set_material(sc, q.rho0, q.bulk_modulus), &q, &a, what,
              "sphstab__set_material (tension)");
  /* Threads: the same answers. */
  a = search_answers_of(sc, 0);
  check_int(sphstab_scene_set_threads(sc, 2), SPHSTAB_OK, "%s: set_threads(2)", what);
  a1 = search_answers_of(sc, 0);
  check_true(same(&a1, &a), "%s: on 2 threads: the same answers", what);
  sphstab_scene_free(sc);
}

int main(int argc, char **argv)
{
  const sphstab_kernel *cubic = sphstab_kernel_find("cubic");
  sphstab_params p;
  sphstab_scene *sc;
  check_tier(argc, argv);
  test_begin("a scene's kept search: the same answers as a fresh scene's, after every setter");
  tc_base(&p, cubic, 1, SPHSTAB_LATTICE_CHAIN, 1.3, 0.5, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  sc = scene_or_exit(&p);
  one(p, sphstab_scene_density(sc), "chain, viscous fluid");
  sphstab_scene_free(sc);
  tc_base(&p, cubic, 2, SPHSTAB_LATTICE_SQUARE, 1.2, 0.5, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  sc = scene_or_exit(&p);
  one(p, sphstab_scene_density(sc), "square, viscous fluid");
  sphstab_scene_free(sc);
  tc_base(&p, cubic, 2, SPHSTAB_LATTICE_HEXAGONAL, 1.0, 0.5, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  p.shear_modulus = 0.3 * p.bulk_modulus;
  sc = scene_or_exit(&p);
  one(p, sphstab_scene_density(sc), "hexagonal, viscous elastic solid");
  sphstab_scene_free(sc);
  test_end();
  return check_summary();
}
