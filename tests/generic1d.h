/* generic1d.h: one 1D scene planned on the neighbour table's mode source against the same scene on the 1D shells, the comparison of test_generic1d.c and test_remedies_generic.c. */
#ifndef SPHSTAB_TEST_GENERIC1D_H
#define SPHSTAB_TEST_GENERIC1D_H

#include <stdlib.h>

#include "check.h"
#include "analysis/source.h" /* white-box: the generic round-off bound */
#include "plan/scene.h"      /* white-box: sphstab__scene_alloc_generic */
#include "sphstab.h"

/*
 * The two mode sources of the library (lib/analysis/shells.c on the
 * shells: rotation recurrences, the theta grid with Brent;
 * lib/analysis/neighbours.c and zone.c on the neighbour table: lattice
 * sums by sin/cos per neighbour, the zone search) compute the same
 * analysis with different roundings, so:
 *   - r and s agree to the sum of both sides' round-off bounds, twice (the
 *     fast path's b = sphstab_s_roundoff: the rule's 8 (n + 4) eps of the
 *     terms' magnitude, and the generic mode's own bound), plus 4 eps |s|;
 *     r to 64 eps;
 *   - matrix entries to 8 dt ds + 64 eps (dt s and dt^2 s carry ds; the
 *     density column carries the same relative error as its S1 and g
 *     factors);
 *   - eigenvalues and rates to dt sqrt(8 ds) plus 1e-12: a root of the
 *     per-mode quadratic moves by the square root of a change of s near a
 *     double root; eigenvalues as sets (the fast path orders ties of
 *     modulus as dgeev returns them), with the caller's eig_split added
 *     where the fast path's dgeev splits the double root 1 by O(sqrt(eps))
 *     and the generic path has it exactly;
 *   - the order, rho and the shells equal; verdicts equal, dt_max and the
 *     fastest rate to GENERIC_SEARCH_TOL relative (both searches refine to
 *     better than 1e-12 in value; the generic zone grid is not the fast
 *     path's grid, so they refine different points of the same smooth
 *     function).
 */

#define GENERIC_SEARCH_TOL 1e-9

static const double generic_thetas[] = {0.0, 0.0123, 0.7, 1.93, 2.81, 3.14159265358979323846};

/* The checks above on the scene of p on both sources, named by what. */
static void generic_compare(const sphstab_params *p, double eig_split, const char *what)
{
  sphstab_scene *f, *g;
  int st;
  size_t i, j;
  f = sphstab_scene_alloc(p, &st);
  g = sphstab__scene_alloc_generic(p, &st);
  check_true(f != NULL && g != NULL, "%s: both plan", what);
  if (f == NULL || g == NULL) {
    sphstab_scene_free(f);
    sphstab_scene_free(g);
    return;
  }
  check_rel(sphstab_scene_density(g), sphstab_scene_density(f), 8 * DBL_EPSILON, "%s: rho", what);
  check_int((int)sphstab_scene_shells(g), (int)sphstab_scene_shells(f), "%s: shells", what);
  check_int((int)sphstab_scene_order(g), (int)sphstab_scene_order(f), "%s: order", what);
  for (i = 0; i < sizeof generic_thetas / sizeof generic_thetas[0]; i++) {
    double th[1] = {generic_thetas[i]}, rf, sf, rg, sg, b, af[36], ag[36], ef[6], fi[6], eg[6],
           gi[6];
    double gf, gg, ds;
    size_t nf, ng;
    sphstab_rs_k(f, th, &rf, &sf);
    check_int(sphstab_rs_k(g, th, &rg, &sg), SPHSTAB_OK, "%s: generic rs_k", what);
    sphstab_s_roundoff(f, generic_thetas[i], &b);
    {
      /* Both sides' bounds (the generic one in scene units, scaled back). */
      sphstab__mode md;
      sphstab__mode_theta(g, th, &md);
      ds = 2 * (b + ldexp(md.tol, -2 * g->ec)) + 4 * DBL_EPSILON * fabs(sf);
    }
    check_abs(sg, sf, ds, "%s: s at theta %g", what, generic_thetas[i]);
    check_abs(rg, rf, 64 * DBL_EPSILON * fabs(rf) + 1e-300, "%s: r at theta %g", what,
              generic_thetas[i]);
    sphstab_amplification_k(f, th, af, &nf);
    check_int(sphstab_amplification_k(g, th, ag, &ng), SPHSTAB_OK, "%s: generic matrix", what);
    check_int((int)ng, (int)nf, "%s: order", what);
    for (j = 0; j < nf * nf && j < 36; j++) {
      /* dt s and dt^2 s carry ds; the density column carries the same
       * relative error as its S1 and g factors. */
      double tol = 8 * p->dt * ds + 64 * DBL_EPSILON * (fabs(af[j]) + 1.0);
      check_abs(ag[j], af[j], tol, "%s: A[%zu] at theta %g", what, j, generic_thetas[i]);
    }
    sphstab_eigenvalues_k(f, th, ef, fi, &nf);
    check_int(sphstab_eigenvalues_k(g, th, eg, gi, &ng), SPHSTAB_OK, "%s: generic eigenvalues",
              what);
    check_int((int)ng, (int)nf, "%s: number of eigenvalues", what);
    for (j = 0; j < nf && j < 6; j++) {
      /* As sets: each fast eigenvalue has a generic one within tol. */
      double tol = 1e-12 + p->dt * sqrt(8 * ds) + eig_split;
      double best = HUGE_VAL;
      size_t l;
      for (l = 0; l < ng && l < 6; l++)
        best = fmin(best, hypot(eg[l] - ef[j], gi[l] - fi[j]));
      check_abs(best, 0, tol, "%s: eigenvalue %zu at theta %g", what, j, generic_thetas[i]);
    }
    sphstab_growth_rate_k(f, th, &gf);
    check_int(sphstab_growth_rate_k(g, th, &gg), SPHSTAB_OK, "%s: generic rate", what);
    check_abs(gg, gf, 1e-12 * fabs(gf) + sqrt(8 * ds), "%s: rate at theta %g", what,
              generic_thetas[i]);
    sphstab_growth_semidiscrete_k(f, th, &gf);
    sphstab_growth_semidiscrete_k(g, th, &gg);
    check_abs(gg, gf, 1e-12 * fabs(gf) + sqrt(8 * ds), "%s: semi-discrete at theta %g", what,
              generic_thetas[i]);
  }
  {
    double cf, cg, b;
    sphstab_criterion(f, &cf);
    check_int(sphstab_criterion(g, &cg), SPHSTAB_OK, "%s: generic criterion", what);
    /* s(pi) = (4 m / rho^2) criterion: its bound scales the same way. */
    sphstab_s_roundoff(f, generic_thetas[5], &b);
    check_abs(cg, cf, 2 * b * sphstab_scene_density(f) * sphstab_scene_density(f) / (4 * p->mass),
              "%s: criterion", what);
  }
  {
    sphstab_verdict vf, vg;
    double df, dg, tf, tg, rf, rg;
    sphstab_stability(f, &vf, &df);
    check_int(sphstab_stability(g, &vg, &dg), SPHSTAB_OK, "%s: generic stability", what);
    check_int((int)vg, (int)vf, "%s: verdict", what);
    if (isinf(df))
      check_true(isinf(dg), "%s: no dt limit", what);
    else
      check_rel(dg, df, GENERIC_SEARCH_TOL, "%s: dt_max", what);
    sphstab_max_growth(f, &tf, &rf);
    check_int(sphstab_max_growth_k(g, &tg, &rg), SPHSTAB_OK, "%s: generic max_growth", what);
    check_abs(rg, rf, GENERIC_SEARCH_TOL * fabs(rf) + 1e-12, "%s: fastest rate", what);
  }
  sphstab_scene_free(f);
  sphstab_scene_free(g);
}

#endif
