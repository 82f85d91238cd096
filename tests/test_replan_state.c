/* test_replan_state.c: set_params with only the state (rho0, K) and dt changed, held bit for bit against a fresh plan of the same parameters, and its refusals against sphstab_params_check, over random scenes of every dimension */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "oracle_eig.h"
#include "scenes.h"
#include "sphstab.h"
#include "plan/params.h"

/*
 * sphstab_scene_set_params re-plans a scene whose new parameters differ
 * from its own in rho0, bulk_modulus and dt alone by the material layer
 * (plan/scene.c), without checking or re-planning any other field.  The
 * oracle is a fresh sphstab_scene_alloc of the same parameters, which
 * takes the full path: the two must agree bit for bit (no tolerance: the
 * same operations on the same inputs), in the parameters the scene hands
 * back, in R and S and the growth rate at a few modes, and in the one
 * search's answers (the verdict, dt_max, the fastest mode), which the
 * re-planned scene is asked for before and after, so that a search kept
 * from the old state would show.  A draw in three also changes a field
 * that is not the state's (alpha, epsilon, gamma or the integrator): that
 * takes the full path, with the same oracle; a draw in three hands in the
 * defaults (a NULL kernel, SPHSTAB_LATTICE_DEFAULT,
 * SPHSTAB_DENSITY_DEFAULT) where they are the scene's.  A refused value (NaN, an
 * infinity, 0, a negative, or 1e-322, which may be outside the scene's
 * range in its units) must give the status sphstab_params_check or a
 * fresh plan gives, and leave the scene as it was.
 */

/* The answers of a compared with b's, bit for bit (the searches' too
 * when search). */
static void same_as_fresh(const sphstab_scene *a, const sphstab_scene *b, int search,
                          const char *what)
{
  static const double th[4][3] = {
      {0.31, 0, 0}, {1.7, 0.4, 0}, {3.14159, 2.2, -0.9}, {-2.5, 1.1, 0.6}};
  sphstab_params pa, pb;
  search_answers sa, sb;
  size_t d = sphstab_scene_dim(a), m;
  double ra[9], sa_[9], rb[9], sb_[9], ga, gb;
  sphstab_scene_get_params(a, &pa);
  sphstab_scene_get_params(b, &pb);
  check_true(sphstab__params_equal(&pa, &pb), "%s: the same parameters", what);
  for (m = 0; m < 4; m++) {
    int s1 = sphstab_rs_k(a, th[m], ra, sa_), s2 = sphstab_rs_k(b, th[m], rb, sb_);
    check_true(s1 == s2 && memcmp(ra, rb, d * d * sizeof *ra) == 0 &&
                   memcmp(sa_, sb_, d * d * sizeof *sa_) == 0,
               "%s: R and S at mode %zu", what, m);
    s1 = sphstab_growth_rate_k(a, th[m], &ga);
    s2 = sphstab_growth_rate_k(b, th[m], &gb);
    check_true(s1 == s2 && memcmp(&ga, &gb, sizeof ga) == 0, "%s: rate at mode %zu (%.17g, %.17g)",
               what, m, ga, gb);
  }
  if (!search)
    return;
  sa = search_answers_of(a, 0);
  sb = search_answers_of(b, 0);
  check_true(
      search_answers_same(&sa, &sb),
      "%s: the search's answers (dt_max %.17g, %.17g; rate %.17g, %.17g; theta %.17g, %.17g; "
      "st %d %d, %d %d)",
      what, sa.dt_max, sb.dt_max, sa.rate, sb.rate, sa.theta[0], sb.theta[0], sa.st_stab,
      sb.st_stab, sa.st_grow, sb.st_grow);
}

/* The sum of a's growth rates at a few modes (a changed scene moves it). */
static double rates_of(const sphstab_scene *a)
{
  static const double th[3][3] = {{0.9, 0.2, 0.1}, {2.0, -1.3, 0.7}, {3.0, 3.0, 3.0}};
  double g, sum = 0.0;
  int m;
  for (m = 0; m < 3; m++)
    sum += sphstab_growth_rate_k(a, th[m], &g) == SPHSTAB_OK ? g : 1e300;
  return sum;
}

/* A random 1D scene: every kernel, form, estimator, EOS and integrator,
 * viscosity, artificial stress or an elastic solid in some draws. */
static sphstab_scene *draw_1d(unsigned long long *rng, sphstab_params *p, char *what)
{
  static const sphstab_density dens[3] = {SPHSTAB_DENSITY_NEIGHBOUR, SPHSTAB_DENSITY_SUMMATION,
                                          SPHSTAB_DENSITY_CONTINUITY};
  for (;;) {
    const sphstab_kernel *k =
        sphstab_kernel_get((size_t)(tc_random(rng) * (double)sphstab_kernel_count()));
    double hdx = 0.8 + 2.2 * tc_random(rng), alpha = tc_random(rng) < 0.5 ? 0.0 : tc_random(rng);
    double strain = (tc_random(rng) < 0.5 ? -1.0 : 1.0) * pow(10.0, -3.0 + 1.7 * tc_random(rng));
    int eos = (int)(3 * tc_random(rng)) % 3, st;
    sphstab_scene *sc;
    tc_base(p, k, 1, SPHSTAB_LATTICE_DEFAULT, hdx, alpha,
            (sphstab_form)((int)(4 * tc_random(rng)) % 4), dens[(int)(3 * tc_random(rng)) % 3]);
    p->eos = (sphstab_eos)eos;
    p->gamma = eos == SPHSTAB_EOS_POLYTROPE ? 5.0 / 3.0 : 7.0;
    p->integrator = (sphstab_integrator)((int)(4 * tc_random(rng)) % 4);
    if (tc_random(rng) < 0.3)
      p->as_epsilon = 0.2;
    else if (tc_random(rng) < 0.3)
      p->shear_modulus = 0.5 * p->bulk_modulus;
    if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
      continue;
    tc_strain(p, sphstab_scene_density(sc), strain);
    if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK) {
      sphstab_scene_free(sc);
      continue;
    }
    snprintf(what, 240,
             "1D %s h/dx %.4g form %d density %d eos %d integrator %d alpha %.3g as %g G %g",
             sphstab_kernel_name(k), hdx, (int)p->form, (int)p->density, eos, (int)p->integrator,
             alpha, p->as_epsilon, p->shear_modulus);
    return sc;
  }
}

/* A draw of 2D or 3D (oracle_eig.h's general scenes, a solid in some:
 * in 3D with --full only, where a search takes about 2 s even without
 * viscosity, and the solid's plan is the same code in 2D). */
static sphstab_scene *draw_nd(unsigned long long *rng, int three_d, int full, sphstab_params *p,
                              char *what)
{
  for (;;) {
    sphstab_scene *sc = eo_scene(rng, three_d, p, what);
    if (sc == NULL)
      continue;
    if ((full || !three_d) && tc_random(rng) < 0.3 && eo_solid(rng, sc, p, what) != 0) {
      sphstab_scene_free(sc);
      continue;
    }
    /* Without viscosity in 3D: a viscous 3D solid's search takes seconds
     * or more (docs/benchmarks.md's cost-model table: one BCC h/dx 1.1
     * KDK cell, 6.46 s; KDK finds the crossing limit at each point of the
     * zone), and the re-plan's code is the same in 2D, where viscosity is
     * drawn. */
    if (three_d && p->alpha > 0.0) {
      p->alpha = 0.0;
      strcat(what, " (alpha 0)");
      if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK) {
        sphstab_scene_free(sc);
        continue;
      }
    }
    return sc;
  }
}

/* The re-plans of one scene a (planned for p). */
static void replan(unsigned long long *rng, sphstab_scene *a, sphstab_params *p, int full,
                   const char *what)
{
  static const double bad[5] = {NAN, INFINITY, -1.0, 0.0, -0.0};
  char w[400];
  search_answers s0, s1;
  double r0;
  int round, i, f;
  for (round = 0; round < 3; round++) {
    sphstab_params q = *p;
    sphstab_scene *b;
    int other = tc_random(rng) < 1.0 / 3.0, sa, sb, moved = 0,
        search = round == 0 || (full && sphstab_scene_dim(a) < 3);
    /* Searched before the re-plan: a search kept from the old state would
     * show.  (The first round of each scene searches; every round with
     * --full in 1D and 2D, where a search is cheap.) */
    if (search)
      (void)search_answers_of(a, 0);
    while (!moved) {
      if (tc_random(rng) < 0.6) {
        q.rho0 *= exp(0.04 * (tc_random(rng) - 0.5));
        moved = 1;
      }
      if (tc_random(rng) < 0.6) {
        q.bulk_modulus *= exp(2.0 * (tc_random(rng) - 0.5));
        moved = 1;
      }
      if (tc_random(rng) < 0.6) {
        q.dt *= exp(2.0 * (tc_random(rng) - 0.5));
        moved = 1;
      }
    }
    if (other) {
      int which = (int)(4 * tc_random(rng)) % 4;
      if (which == 0)
        q.alpha += 0.25;
      else if (which == 1)
        q.epsilon += 0.01;
      else if (which == 2)
        q.gamma = q.eos == SPHSTAB_EOS_POLYTROPE ? 1.4 : 5.0;
      else
        q.integrator = (sphstab_integrator)(((int)q.integrator + 1) % 4);
    }
    if (tc_random(rng) < 1.0 / 3.0) {
      /* The defaults handed in as a caller may, where they are the scene's
       * (resolved, they are the same bytes: the fast path still). */
      if (q.kernel == sphstab_kernel_find("cubic"))
        q.kernel = NULL;
      if (q.lattice == (q.dim == 1   ? SPHSTAB_LATTICE_CHAIN
                        : q.dim == 2 ? SPHSTAB_LATTICE_SQUARE
                                     : SPHSTAB_LATTICE_CUBIC))
        q.lattice = SPHSTAB_LATTICE_DEFAULT;
      if (q.density == (q.dim == 1 ? SPHSTAB_DENSITY_NEIGHBOUR : SPHSTAB_DENSITY_SUMMATION))
        q.density = SPHSTAB_DENSITY_DEFAULT;
    }
    snprintf(w, sizeof w, "%s, re-plan %d (rho0 x %.6g, K x %.4g, dt x %.4g%s)", what, round,
             q.rho0 / p->rho0, q.bulk_modulus / p->bulk_modulus, q.dt / p->dt,
             other ? ", another field" : "");
    sa = sphstab_scene_set_params(a, &q);
    b = sphstab_scene_alloc(&q, &sb);
    check_int(sa, sb, "%s: the status of a fresh plan", w);
    if (sa == SPHSTAB_OK && b != NULL) {
      same_as_fresh(a, b, search, w);
      sphstab_scene_get_params(a, p);
    }
    sphstab_scene_free(b);
  }
  /* Refusals: each of the three fields at a value that is no state, and a
   * value so small that it may not be a normal double in the scene's
   * units (a dt; rho0 and K may be a state there). */
  r0 = rates_of(a);
  s0 = search_answers_of(a, 0);
  for (f = 0; f < 3; f++)
    for (i = 0; i < 6; i++) {
      sphstab_params q = *p, now;
      double *x = f == 0 ? &q.rho0 : f == 1 ? &q.bulk_modulus : &q.dt;
      int want, st;
      *x = i < 5 ? bad[i] : 1e-300 * 1e-22;
      want = sphstab_params_check(&q);
      if (want == SPHSTAB_OK) {
        sphstab_scene *b = sphstab_scene_alloc(&q, &want);
        sphstab_scene_free(b);
      }
      st = sphstab_scene_set_params(a, &q);
      check_int(st, want, "%s: field %d at %g refused as params_check or a fresh plan does", what,
                f, *x);
      if (i == 5 && st == SPHSTAB_OK) {
        /* (a tiny value that is a state in the scene's units: back to p) */
        check_int(sphstab_scene_set_params(a, p), SPHSTAB_OK, "%s: back to p", what);
        continue;
      }
      check_true(st != SPHSTAB_OK, "%s: field %d at %g refused", what, f, *x);
      sphstab_scene_get_params(a, &now);
      check_true(sphstab__params_equal(&now, p) && rates_of(a) == r0,
                 "%s: field %d at %g left the scene as it was", what, f, *x);
    }
  s1 = search_answers_of(a, 0);
  check_true(search_answers_same(&s0, &s1), "%s: the search's answers after the refusals", what);
}

static void test_random(int n1, int n2, int n3, int full)
{
  unsigned long long rng = 0x5eedf00dULL;
  char what[400];
  int i;
  test_begin("set_params with a new state or dt equals a fresh plan (1D, 2D, 3D)");
  for (i = 0; i < n1 + n2 + n3; i++) {
    sphstab_params p;
    sphstab_scene *a =
        i < n1 ? draw_1d(&rng, &p, what) : draw_nd(&rng, i >= n1 + n2, full, &p, what);
    sphstab_scene_get_params(a, &p);
    replan(&rng, a, &p, full, what);
    sphstab_scene_free(a);
  }
  test_end();
}

int main(int argc, char **argv)
{
  if (check_tier(argc, argv) == CHECK_FULL)
    test_random(400, 40, 4, 1);
  else
    test_random(40, 8, 2, 0);
  return check_summary();
}
