/* test_remedies_generic.c: with artificial stress, XSPH, every EOS and integrator, the generic neighbour-table path equals the 1D fast path on the chain. */
#include <stdlib.h>

#include "cases.h"
#include "generic1d.h"

/*
 * As tests/test_generic1d.c, for the remedies and the integrators: the
 * comparison of tests/generic1d.h with its tolerances (4 sqrt(eps) more
 * on the eigenvalues of continuity, whose double root 1 the fast path's
 * dgeev splits; this test added it to every scene until the shared
 * comparison, and its worst check is the same 0.0459 of its tolerance
 * either way).  A stratified sample of the
 * product of kernel, form, density, h/dx, strain, remedy and integrator
 * (every value of each appears): --full (make check-deep, through
 * tests/test_remedy_docs.sh --full) every 7th scene of the product, make
 * test the scenes of a covering array of strength 2 of the seven settings
 * (tests/cases.h's tc_pairs).
 */

#define NSCENE (8 * 4 * 3 * 3 * 2 * 6 * 3)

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
    snprintf(what, sizeof what,
             "%s form %d density %d h/dx %g strain %g remedy %d integ %d alpha %g",
             sphstab_kernel_name(p.kernel), (int)p.form, (int)p.density, p.h / p.dx,
             1 - p.rho0 * p.dx / p.mass, kind, ig, p.alpha);
    generic_compare(&p, p.density == SPHSTAB_DENSITY_CONTINUITY ? 4 * sqrt(DBL_EPSILON) : 0.0,
                    what);
  }
  test_end();
  return check_summary();
}
