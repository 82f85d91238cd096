/* test_generic1d.c: the generic neighbour-table path equals the 1D fast path to round-off on the chain, over every kernel, form and density. */
#include <stdlib.h>

#include "check.h"
#include "analysis/source.h" /* white-box: the generic round-off bound */
#include "plan/scene.h" /* white-box: sphstab__scene_alloc_generic */
#include "sphstab.h"

/*
 * A 1D scene planned for the neighbour table's mode source
 * (lib/analysis/neighbours.c, zone.c: lattice sums by sin/cos per
 * neighbour, the zone search) against the same scene on the 1D shells
 * (lib/analysis/shells.c, shells_search.c: rotation recurrences, the theta
 * grid with Brent).  Both are right to round-off,
 * with different roundings, so:
 *   - r and s agree to R_TOL relative to the magnitude of their terms
 *     (the fast path's round-off bound b = sphstab_s_roundoff for s: the
 *     rule's 8 (n + 4) eps of that magnitude, which bounds each side's
 *     error);
 *   - matrix entries, rates and eigenvalues follow: an eigenvalue of the
 *     per-mode quadratic moves by at most dt sqrt(ds) for a change ds of s
 *     (the square root near s = 0), plus a few eps;
 *   - verdicts are equal, and dt_max and the fastest rate agree to SEARCH_TOL
 *     relative (both searches refine to better than 1e-12 in value; the
 *     generic zone grid is not the fast path's grid, so they refine
 *     different points of the same smooth function).
 */

#define SEARCH_TOL 1e-9

static const double thetas[] = {0.0, 0.0123, 0.7, 1.93, 2.81, 3.14159265358979323846};

static void compare_scene(const sphstab_params *p, const char *what)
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
  for (i = 0; i < sizeof thetas / sizeof thetas[0]; i++) {
    double th[1] = {thetas[i]}, rf, sf, rg, sg, b, af[9], ag[9], ef[3], fi[3], eg[3], gi[3];
    double gf, gg, ds;
    size_t nf, ng;
    sphstab_rs_k(f, th, &rf, &sf);
    check_int(sphstab_rs_k(g, th, &rg, &sg), SPHSTAB_OK, "%s: generic rs_k", what);
    sphstab_s_roundoff(f, thetas[i], &b);
    {
      /* Both sides' bounds (the generic one in scene units, scaled back). */
      sphstab__mode md;
      sphstab__mode_theta(g, th, &md);
      ds = 2 * (b + ldexp(md.tol, -2 * g->ec)) + 4 * DBL_EPSILON * fabs(sf);
    }
    check_abs(sg, sf, ds, "%s: s at theta %g", what, thetas[i]);
    check_abs(rg, rf, 64 * DBL_EPSILON * fabs(rf) + 1e-300, "%s: r at theta %g", what, thetas[i]);
    sphstab_amplification_k(f, th, af, &nf);
    check_int(sphstab_amplification_k(g, th, ag, &ng), SPHSTAB_OK, "%s: generic matrix", what);
    check_int((int)ng, (int)nf, "%s: order", what);
    for (j = 0; j < nf * nf && j < 9; j++) {
      /* dt s and dt^2 s carry ds; the density column carries the same
       * relative error as its S1 and g factors. */
      double tol = 8 * p->dt * ds + 64 * DBL_EPSILON * (fabs(af[j]) + 1.0);
      check_abs(ag[j], af[j], tol, "%s: A[%zu] at theta %g", what, j, thetas[i]);
    }
    sphstab_eigenvalues_k(f, th, ef, fi, &nf);
    check_int(sphstab_eigenvalues_k(g, th, eg, gi, &ng), SPHSTAB_OK, "%s: generic eigenvalues", what);
    check_int((int)ng, (int)nf, "%s: number of eigenvalues", what);
    for (j = 0; j < nf && j < 3; j++) {
      /* As sets (the fast path orders ties of modulus as dgeev returns
       * them): each fast eigenvalue has a generic one within tol.  The
       * fast path's 3x3 continuity spectrum comes from dgeev, which splits
       * the double root 1 of a zero mode by O(sqrt(eps)); the generic path
       * has it exactly: sqrt(eps) there. */
      double tol = 1e-12 + p->dt * sqrt(8 * ds) +
                   (p->density == SPHSTAB_DENSITY_CONTINUITY ? 4 * sqrt(DBL_EPSILON) : 0);
      double best = HUGE_VAL;
      size_t l;
      for (l = 0; l < ng && l < 3; l++)
        best = fmin(best, hypot(eg[l] - ef[j], gi[l] - fi[j]));
      check_abs(best, 0, tol, "%s: eigenvalue %zu at theta %g", what, j, thetas[i]);
    }
    sphstab_growth_rate_k(f, th, &gf);
    check_int(sphstab_growth_rate_k(g, th, &gg), SPHSTAB_OK, "%s: generic rate", what);
    check_abs(gg, gf, 1e-12 * fabs(gf) + sqrt(8 * ds), "%s: rate at theta %g", what, thetas[i]);
    sphstab_growth_semidiscrete_k(f, th, &gf);
    sphstab_growth_semidiscrete_k(g, th, &gg);
    check_abs(gg, gf, 1e-12 * fabs(gf) + sqrt(8 * ds), "%s: semi-discrete at theta %g", what,
              thetas[i]);
  }
  {
    double cf, cg, b;
    sphstab_criterion(f, &cf);
    check_int(sphstab_criterion(g, &cg), SPHSTAB_OK, "%s: generic criterion", what);
    /* s(pi) = (4 m / rho^2) criterion: its bound scales the same way. */
    sphstab_s_roundoff(f, thetas[5], &b);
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
      check_rel(dg, df, SEARCH_TOL, "%s: dt_max", what);
    sphstab_max_growth(f, &tf, &rf);
    check_int(sphstab_max_growth_k(g, &tg, &rg), SPHSTAB_OK, "%s: generic max_growth", what);
    check_abs(rg, rf, SEARCH_TOL * fabs(rf) + 1e-12, "%s: fastest rate", what);
  }
  sphstab_scene_free(f);
  sphstab_scene_free(g);
}

int main(void)
{
  static const double hdx[] = {0.93, 1.5, 2.37};
  static const double strain[] = {-0.031, 0.023};
  size_t ik, f, d, ih, is;
  char what[128];
  test_begin("generic path = 1D fast path on the chain (every kernel, form, density; h/dx, strain, "
             "viscosity)");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (f = 0; f < 4; f++)
      for (d = 0; d < 3; d++)
        for (ih = 0; ih < 3; ih++)
          for (is = 0; is < 2; is++) {
            sphstab_params p;
            sphstab_params_init(&p);
            p.kernel = sphstab_kernel_get(ik);
            p.form = (sphstab_form)f;
            p.density = (sphstab_density)d;
            p.dx = 0.731;
            p.h = hdx[ih] * p.dx;
            p.mass = 1.37;
            p.bulk_modulus = 2.385;
            p.rho0 = p.mass / p.dx * (1 - strain[is]);
            p.alpha = (ih + is) % 2 ? 0.43 : 0.0;
            p.epsilon = p.alpha > 0 ? 0.01 : 0.0;
            p.dt = 0.05;
            snprintf(what, sizeof what, "%s form %zu density %zu h/dx %g strain %g alpha %g",
                     sphstab_kernel_name(p.kernel), f, d, hdx[ih], strain[is], p.alpha);
            compare_scene(&p, what);
          }
  test_end();
  return check_summary();
}
