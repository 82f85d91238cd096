/* test_remedies_generic.c: with artificial stress, XSPH, every EOS and integrator, the generic neighbour-table path equals the 1D fast path on the chain. */
#include <stdlib.h>

#include "cases.h"
#include "check.h"
#include "analysis/source.h" /* white-box: the generic round-off bound */
#include "plan/scene.h" /* white-box: sphstab__scene_alloc_generic */
#include "sphstab.h"

/*
 * As tests/test_generic1d.c, for the remedies and the integrators: the two
 * mode sources of the library (lib/analysis/shells.c on the shells,
 * lib/analysis/neighbours.c on the neighbour table) compute the same analysis with
 * different roundings.  Tolerances, as there: s to twice the sum of both
 * round-off bounds; matrix entries to 8 dt ds + 64 eps; eigenvalues and
 * rates to dt sqrt(8 ds) (a root moves by the square root of a change of
 * s near a double root) plus 1e-12, and sqrt(eps) where the fast path's
 * dgeev splits the double root 1 of continuity; verdicts equal, dt_max
 * and the fastest rate to 1e-9 relative (both searches refine to better
 * than 1e-12 in value, on different grids).  A stratified sample of the
 * product of kernel, form, density, h/dx, strain, remedy and integrator
 * (every value of each appears): --full (make check-deep, through
 * tests/test_remedy_docs.sh --full) every 7th scene of the product, make
 * test the scenes of a covering array of strength 2 of the seven settings
 * (tests/cases.h's tc_pairs).
 */

#define SEARCH_TOL 1e-9
#define NSCENE (8 * 4 * 3 * 3 * 2 * 6 * 3)

static const double thetas[] = {0.0, 0.0123, 0.7, 1.93, 2.81, 3.14159265358979323846};

static void set_remedy(sphstab_params *p, int kind)
{
  switch (kind) {
  case 1:
    p->as_epsilon = 0.3;
    break;
  case 2:
    p->as_epsilon = 0.3;
    p->as_frozen = 1;
    break;
  case 3:
    p->as_epsilon = 0.2;
    p->as_epsilon_c = 0.15;
    p->as_n = 2.5;
    p->as_dp = 0.9 * p->dx;
    p->eos = SPHSTAB_EOS_TAIT;
    p->background_pressure = 0.004;
    break;
  case 4:
    p->xsph_epsilon = 0.5;
    p->eos = SPHSTAB_EOS_POLYTROPE;
    p->gamma = 1.4;
    break;
  case 5:
    p->as_epsilon = 0.3;
    p->xsph_epsilon = 0.5;
    break;
  default:
    break;
  }
}

static void compare_scene(const sphstab_params *p, const char *what)
{
  sphstab_scene *f, *g;
  int st;
  size_t i, j, order;
  f = sphstab_scene_alloc(p, &st);
  g = sphstab__scene_alloc_generic(p, &st);
  check_true(f != NULL && g != NULL, "%s: both plan (%d)", what, st);
  if (f == NULL || g == NULL) {
    sphstab_scene_free(f);
    sphstab_scene_free(g);
    return;
  }
  order = sphstab_scene_order(f);
  check_int((int)sphstab_scene_order(g), (int)order, "%s: order", what);
  for (i = 0; i < sizeof thetas / sizeof thetas[0]; i++) {
    double th[1] = {thetas[i]}, rf, sf, rg, sg, b, af[36], ag[36], ef[6], fi[6], eg[6], gi[6];
    double gf, gg, ds;
    size_t nf, ng;
    sphstab_rs_k(f, th, &rf, &sf);
    check_int(sphstab_rs_k(g, th, &rg, &sg), SPHSTAB_OK, "%s: generic rs_k", what);
    sphstab_s_roundoff(f, thetas[i], &b);
    {
      sphstab__mode md;
      sphstab__mode_theta(g, th, &md);
      ds = 2 * (b + ldexp(md.tol, -2 * g->ec)) + 4 * DBL_EPSILON * fabs(sf);
    }
    check_abs(sg, sf, ds, "%s: s at theta %g", what, thetas[i]);
    check_abs(rg, rf, 64 * DBL_EPSILON * fabs(rf) + 1e-300, "%s: r at theta %g", what, thetas[i]);
    sphstab_amplification_k(f, th, af, &nf);
    check_int(sphstab_amplification_k(g, th, ag, &ng), SPHSTAB_OK, "%s: generic matrix", what);
    check_int((int)ng, (int)nf, "%s: matrix order", what);
    for (j = 0; j < nf * nf && j < 36; j++) {
      double tol = 8 * p->dt * ds + 64 * DBL_EPSILON * (fabs(af[j]) + 1.0);
      check_abs(ag[j], af[j], tol, "%s: A[%zu] at theta %g", what, j, thetas[i]);
    }
    sphstab_eigenvalues_k(f, th, ef, fi, &nf);
    check_int(sphstab_eigenvalues_k(g, th, eg, gi, &ng), SPHSTAB_OK, "%s: generic eigenvalues", what);
    check_int((int)ng, (int)nf, "%s: number of eigenvalues", what);
    for (j = 0; j < nf && j < 6; j++) {
      double tol = 1e-12 + p->dt * sqrt(8 * ds) + 4 * sqrt(DBL_EPSILON);
      double best = HUGE_VAL;
      size_t l;
      for (l = 0; l < ng && l < 6; l++)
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

/* make test's scenes: the rows of a covering array of strength 2 of the
 * seven settings, as indices of the product (kernel least significant);
 * their number. */
static size_t plan_suite(size_t *idx, size_t room)
{
  static const char *const names[7] = {"kernel", "form",   "density",   "h/dx",
                                       "strain", "remedy", "integrator"};
  static const size_t nv[7] = {8, 4, 3, 3, 2, 6, 3};
  static tc_pairs t;
  size_t row[7], n = 0, f;
  tc_pairs_init(&t, 7, nv);
  while (n < room && tc_pairs_next(&t, row, NULL)) {
    size_t i = 0;
    tc_pairs_add(&t, row);
    for (f = 7; f-- > 0;)
      i = i * nv[f] + row[f];
    idx[n++] = i;
  }
  test_begin("make test's scenes: every pair of values of two settings");
  tc_pairs_check(&t, "scenes", names);
  test_end();
  return n;
}

int main(int argc, char **argv)
{
  static const double hdx[] = {0.93, 1.5, 2.37};
  static const double strain[] = {-0.031, 0.023};
  size_t i, idx[128], nscene, is;
  char what[160];
  int full = check_tier(argc, argv) == CHECK_FULL;
  nscene = full ? (NSCENE + 6) / 7 : plan_suite(idx, sizeof idx / sizeof idx[0]);
  test_begin("generic path = 1D fast path with remedies, every EOS and integrator (a stratified "
             "sample: every value of every setting)");
  for (is = 0; is < nscene; is++) {
    sphstab_params p;
    size_t n;
    int kind, ig;
    i = full ? 7 * is : idx[is];
    n = i;
    sphstab_params_init(&p);
    p.kernel = sphstab_kernel_get(n % 8);
    n /= 8;
    p.form = (sphstab_form)(n % 4);
    n /= 4;
    p.density = (sphstab_density)(n % 3);
    n /= 3;
    p.dx = 0.731;
    p.h = hdx[n % 3] * p.dx;
    n /= 3;
    p.mass = 1.37;
    p.bulk_modulus = 2.385;
    p.rho0 = p.mass / p.dx * (1 - strain[n % 2]);
    n /= 2;
    kind = (int)(n % 6);
    n /= 6;
    ig = (int)(n % 3);
    p.integrator = (sphstab_integrator)ig;
    p.alpha = i % 2 ? 0.43 : 0.0;
    p.epsilon = p.alpha > 0 ? 0.01 : 0.0;
    p.dt = 0.05;
    set_remedy(&p, kind);
    snprintf(what, sizeof what, "%s form %d density %d h/dx %g strain %g remedy %d integ %d alpha %g",
             sphstab_kernel_name(p.kernel), (int)p.form, (int)p.density, p.h / p.dx,
             1 - p.rho0 * p.dx / p.mass, kind, ig, p.alpha);
    compare_scene(&p, what);
  }
  test_end();
  return check_summary();
}
