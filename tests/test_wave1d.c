/* test_wave1d.c: the wave-vector forms in 1D equal the scalar forms; lattices and the field named by the parameter check. */
#include "check.h"
#include "scenes.h"
#include "sphstab.h"

/* Every *_k function at theta[0] equals its scalar twin bit for bit inside
 * [0, pi], and at the reduced angle outside it. */
static void test_k_equals_scalar(void)
{
  static const double th[] = {0.0, 0.4127, 1.9, 3.14159265358979323846};
  size_t ik, f, d, t;
  test_begin("1D: the _k forms equal the scalar forms bit for bit (every kernel, form, density)");
  for (ik = 0; ik < sphstab_kernel_count(); ik++) {
    for (f = 0; f < 4; f++) {
      for (d = 0; d < 3; d++) {
        sphstab_params p;
        sphstab_scene *s;
        sphstab_params_init(&p);
        p.kernel = sphstab_kernel_get(ik);
        p.h = 1.618;
        p.alpha = 0.31;
        p.form = (sphstab_form)f;
        p.density = (sphstab_density)d;
        s = scene_or_exit(&p);
        check_int((int)sphstab_scene_dim(s), 1, "dim");
        check_int((int)sphstab_scene_order(s), d == 2 ? 3 : 2, "order");
        check_int((int)sphstab_scene_lattice(s), SPHSTAB_LATTICE_CHAIN, "lattice resolved");
        for (t = 0; t < sizeof th / sizeof th[0]; t++) {
          double r1, s1, r2, s2, a1[9], a2[9], e1[3], e2[3], i1[3], i2[3], g1, g2;
          double thv[1], shifted[1];
          size_t n1, n2, k;
          thv[0] = th[t];
          shifted[0] = -th[t] - 4.0 * 3.14159265358979323846; /* even and periodic */
          check_int(sphstab_rs(s, th[t], &r1, &s1), SPHSTAB_OK, "rs");
          check_int(sphstab_rs_k(s, thv, &r2, &s2), SPHSTAB_OK, "rs_k");
          check_true(r1 == r2 && s1 == s2, "rs_k = rs at %g", th[t]);
          check_int(sphstab_rs_k(s, shifted, &r2, &s2), SPHSTAB_OK, "rs_k shifted");
          check_rel(s2, s1, 64 * DBL_EPSILON, "rs_k at -theta - 4 pi");
          sphstab_amplification(s, th[t], a1, &n1);
          sphstab_amplification_k(s, thv, a2, &n2);
          check_true(n1 == n2, "order of A");
          for (k = 0; k < n1 * n1 && k < 9; k++)
            check_true(a1[k] == a2[k], "A[%zu]", k);
          check_int(sphstab_eigenvalues(s, th[t], e1, i1, &n1), SPHSTAB_OK, "eig");
          check_int(sphstab_eigenvalues_k(s, thv, e2, i2, &n2), SPHSTAB_OK, "eig_k");
          for (k = 0; k < n1 && k < 3; k++)
            check_true(e1[k] == e2[k] && i1[k] == i2[k], "eigenvalue %zu", k);
          sphstab_growth_rate(s, th[t], &g1);
          sphstab_growth_rate_k(s, thv, &g2);
          check_true(g1 == g2, "rate");
          sphstab_growth_factor(s, th[t], &g1);
          sphstab_growth_factor_k(s, thv, &g2);
          check_true(g1 == g2, "factor");
          sphstab_growth_semidiscrete(s, th[t], &g1);
          sphstab_growth_semidiscrete_k(s, thv, &g2);
          check_true(g1 == g2, "semi-discrete");
        }
        {
          double t1, r1, t2[1], r2;
          check_int(sphstab_max_growth(s, &t1, &r1), SPHSTAB_OK, "max_growth");
          check_int(sphstab_max_growth_k(s, t2, &r2), SPHSTAB_OK, "max_growth_k");
          check_true(t1 == t2[0] && r1 == r2, "max_growth_k = max_growth");
        }
        sphstab_scene_free(s);
      }
    }
  }
  test_end();
}

static void test_bad_theta(void)
{
  sphstab_params p;
  sphstab_scene *s;
  double th[1] = {NAN}, r, sv;
  sphstab_params_init(&p);
  s = scene_or_exit(&p);
  test_begin("1D: the _k forms refuse NULL and non-finite theta");
  check_int(sphstab_rs_k(s, th, &r, &sv), SPHSTAB_EDOM, "NaN theta");
  th[0] = INFINITY;
  check_int(sphstab_growth_rate_k(s, th, &r), SPHSTAB_EDOM, "infinite theta");
  check_int(sphstab_rs_k(s, NULL, &r, &sv), SPHSTAB_EINVAL, "NULL theta");
  check_int(sphstab_rs_k(NULL, th, &r, &sv), SPHSTAB_EINVAL, "NULL scene");
  check_int(sphstab_max_growth_k(s, NULL, &r), SPHSTAB_EINVAL, "NULL theta out");
  check_int((int)sphstab_scene_order(NULL), 0, "order of NULL");
  check_int((int)sphstab_scene_dim(NULL), 0, "dim of NULL");
  test_end();
  sphstab_scene_free(s);
}

/* A lattice of the wrong dimension and an unknown lattice are EINVAL, and
 * the check names the field that is wrong. */
static void test_lattice_and_field(void)
{
  static const struct {
    int dim;
    sphstab_lattice lat;
    int want;
  } cases[] = {
      {1, SPHSTAB_LATTICE_DEFAULT, SPHSTAB_OK},      {1, SPHSTAB_LATTICE_CHAIN, SPHSTAB_OK},
      {1, SPHSTAB_LATTICE_SQUARE, SPHSTAB_EINVAL},   {2, SPHSTAB_LATTICE_CHAIN, SPHSTAB_EINVAL},
      {2, SPHSTAB_LATTICE_FCC, SPHSTAB_EINVAL},      {3, SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_EINVAL},
      {1, SPHSTAB_LATTICE_COUNT, SPHSTAB_EINVAL},    {1, (sphstab_lattice)-1, SPHSTAB_EINVAL},
  };
  size_t i;
  sphstab_params p;
  const char *field, *why;
  test_begin("lattice validation and sphstab_params_check_field");
  for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    sphstab_params_init(&p);
    p.dim = cases[i].dim;
    p.lattice = cases[i].lat;
    check_int(sphstab_params_check(&p), cases[i].want, "case %zu", i);
    if (cases[i].want == SPHSTAB_EINVAL) {
      sphstab_params_check_field(&p, &field, &why);
      check_true(field != NULL && strcmp(field, "lattice") == 0 && why != NULL,
                 "case %zu names the lattice", i);
    }
  }
  sphstab_params_init(&p);
  check_int(sphstab_params_check_field(&p, &field, &why), SPHSTAB_OK, "default OK");
  check_true(field == NULL && why == NULL, "no field on success");
  p.h = -1.0;
  check_int(sphstab_params_check_field(&p, &field, &why), SPHSTAB_EDOM, "h < 0");
  check_true(field && strcmp(field, "h") == 0, "names h");
  sphstab_params_init(&p);
  p.h = 5000.0;
  check_int(sphstab_params_check_field(&p, &field, &why), SPHSTAB_EDOM, "h/dx too large");
  check_true(field && strcmp(field, "h") == 0 && why && strstr(why, "4097"), "names h and the limit");
  sphstab_params_init(&p);
  p.alpha = NAN;
  sphstab_params_check_field(&p, &field, NULL);
  check_true(field && strcmp(field, "alpha") == 0, "names alpha");
  sphstab_params_init(&p);
  p.dt = 0.0;
  sphstab_params_check_field(&p, NULL, &why);
  check_true(why != NULL, "reason without field");
  check_int(sphstab_params_check_field(NULL, &field, &why), SPHSTAB_EINVAL, "NULL params");
  test_end();
}

int main(void)
{
  test_k_equals_scalar();
  test_bad_theta();
  test_lattice_and_field();
  return check_summary();
}
