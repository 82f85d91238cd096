/* test_dim_defaults.c: the defaults that follow dim (density, lattice) and the message of a lattice of another dimension. */
#include <string.h>

#include "check.h"
#include "sphstab.h"

/*
 * SPHSTAB_DENSITY_DEFAULT (sphstab_params_init's density) is the paper's
 * neighbour density in 1D and summation in 2D/3D, as the lattice's default
 * is the chain, square or simple cubic lattice.  What is tested:
 *   - a scene of the default density has the answers of the same scene
 *     with the estimator named (verdict, dt_max, the fastest mode and its
 *     rate), bit for bit: the scene plans the resolved parameters, so the
 *     operations are the same (tolerance 0); sphstab_scene_get_params
 *     returns the resolved estimator;
 *   - the integrator does the same (the uniform density of its box);
 *   - the neighbour density named in 2D/3D is still ENOTSUP, naming
 *     density, and a value below the default is EINVAL;
 *   - a lattice of another dimension is EINVAL naming the field lattice,
 *     and its reason says what the lattice is and names exactly the
 *     lattices that fit dim (each named one fits, every fitting one is
 *     named), for every lattice and dim.
 */

typedef struct {
  sphstab_lattice l;
  const char *name;
  int dim;
} lattice_row;

/* The test's own table of the lattices (analysis.h). */
static const lattice_row lattices[] = {
    {SPHSTAB_LATTICE_CHAIN, "chain", 1},  {SPHSTAB_LATTICE_SQUARE, "square", 2},
    {SPHSTAB_LATTICE_HEXAGONAL, "hexagonal", 2}, {SPHSTAB_LATTICE_CUBIC, "cubic", 3},
    {SPHSTAB_LATTICE_BCC, "bcc", 3},      {SPHSTAB_LATTICE_FCC, "fcc", 3},
};
#define NLAT (sizeof lattices / sizeof lattices[0])

static sphstab_params scene_params(int dim, sphstab_lattice l, double hdx, sphstab_density d)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.dim = dim;
  p.lattice = l;
  p.h = hdx * p.dx;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = d;
  return p;
}

/* The scene's answers: verdict, dt_max, rate and theta of the fastest mode. */
static int answers(const sphstab_params *p, double out[6], sphstab_density *resolved)
{
  sphstab_params q;
  sphstab_verdict v;
  int st;
  sphstab_scene *sc = sphstab_scene_alloc(p, &st);
  if (sc == NULL)
    return st;
  memset(out, 0, 6 * sizeof out[0]);
  if ((st = sphstab_stability(sc, &v, &out[1])) == SPHSTAB_OK)
    st = sphstab_max_growth_k(sc, out + 3, &out[2]);
  out[0] = (double)v;
  sphstab_scene_get_params(sc, &q);
  *resolved = q.density;
  sphstab_scene_free(sc);
  return st;
}

static void test_scenes(void)
{
  static const double hdx[2] = {1.3, 2.385};
  size_t i, j, a;
  test_begin("SPHSTAB_DENSITY_DEFAULT: neighbour in 1D, summation in 2D/3D, every lattice; the same "
             "answers as the estimator named (bit for bit)");
  {
    sphstab_params p;
    sphstab_params_init(&p);
    check_int((int)p.density, (int)SPHSTAB_DENSITY_DEFAULT, "sphstab_params_init's density");
  }
  for (i = 0; i < NLAT; i++)
    for (j = 0; j < 2; j++) {
      const lattice_row *L = &lattices[i];
      /* 3D at h/dx 2.385 plans tens of thousands of neighbours: h/dx 1.3 only */
      double h = L->dim == 3 ? hdx[0] * (1.0 + 0.1 * (double)j) : hdx[j];
      sphstab_density want = L->dim == 1 ? SPHSTAB_DENSITY_NEIGHBOUR : SPHSTAB_DENSITY_SUMMATION;
      sphstab_params pd = scene_params(L->dim, L->l, h, SPHSTAB_DENSITY_DEFAULT);
      sphstab_params pn = scene_params(L->dim, L->l, h, want);
      sphstab_params pl = scene_params(L->dim, SPHSTAB_LATTICE_DEFAULT, h, SPHSTAB_DENSITY_DEFAULT);
      double got[6], ref[6];
      sphstab_density rd = SPHSTAB_DENSITY_DEFAULT, rn = SPHSTAB_DENSITY_DEFAULT;
      check_int(answers(&pd, got, &rd), SPHSTAB_OK, "%s h/dx %g: the default density plans",
                L->name, h);
      check_int(answers(&pn, ref, &rn), SPHSTAB_OK, "%s h/dx %g: named", L->name, h);
      check_int((int)rd, (int)want, "%s: get_params returns the resolved estimator", L->name);
      for (a = 0; a < 3 + (size_t)L->dim; a++)
        check_true(got[a] == ref[a] || (isnan(got[a]) && isnan(ref[a])),
                   "%s h/dx %g: answer %zu %.17g = %.17g", L->name, h, a, got[a], ref[a]);
      /* both defaults at once: dim alone chooses the scene */
      if (L->l == SPHSTAB_LATTICE_CHAIN || L->l == SPHSTAB_LATTICE_SQUARE ||
          L->l == SPHSTAB_LATTICE_CUBIC) {
        check_int(answers(&pl, got, &rd), SPHSTAB_OK, "dim %d with both defaults", L->dim);
        for (a = 0; a < 3 + (size_t)L->dim; a++)
          check_true(got[a] == ref[a], "dim %d, both defaults: answer %zu", L->dim, a);
      }
    }
  test_end();
}

static void test_sim(void)
{
  static const int dims[3] = {1, 2, 3};
  int i;
  test_begin("SPHSTAB_DENSITY_DEFAULT in the integrator: the uniform density of the named estimator");
  for (i = 0; i < 3; i++) {
    sphstab_density want = dims[i] == 1 ? SPHSTAB_DENSITY_NEIGHBOUR : SPHSTAB_DENSITY_SUMMATION;
    sphstab_params pd = scene_params(dims[i], SPHSTAB_LATTICE_DEFAULT, 1.3, SPHSTAB_DENSITY_DEFAULT);
    sphstab_params pn = scene_params(dims[i], SPHSTAB_LATTICE_DEFAULT, 1.3, want);
    size_t n = 0;
    int st1, st2;
    sphstab_sim *a, *b;
    check_int(sphstab_sim_min_size(&pd, SPHSTAB_PERIODIC, &n), SPHSTAB_OK, "dim %d: min size",
              dims[i]);
    a = sphstab_sim_alloc(&pd, n, SPHSTAB_PERIODIC, &st1);
    b = sphstab_sim_alloc(&pn, n, SPHSTAB_PERIODIC, &st2);
    check_int(st1, SPHSTAB_OK, "dim %d: the default density runs", dims[i]);
    check_int(st2, SPHSTAB_OK, "dim %d: named", dims[i]);
    if (a != NULL && b != NULL) {
      size_t np = sphstab_sim_size(a), k, same = 1;
      double *ra = (double *)malloc(2 * np * sizeof *ra);
      if (ra != NULL && sphstab_sim_get_density(a, ra) == SPHSTAB_OK &&
          sphstab_sim_get_density(b, ra + np) == SPHSTAB_OK) {
        for (k = 0; k < np; k++)
          same = same && ra[k] == ra[np + k];
        check_true((int)same, "dim %d: the same densities, bit for bit (%zu particles)", dims[i], np);
      } else {
        check_true(0, "dim %d: densities", dims[i]);
      }
      free(ra);
    }
    sphstab_sim_free(a);
    sphstab_sim_free(b);
  }
  test_end();
}

static void test_refused(void)
{
  const char *field = NULL, *reason = NULL;
  sphstab_params p = scene_params(2, SPHSTAB_LATTICE_DEFAULT, 1.3, SPHSTAB_DENSITY_NEIGHBOUR);
  test_begin("the neighbour density named in 2D/3D is ENOTSUP (density); a value below the default EINVAL");
  check_int(sphstab_params_check_field(&p, &field, &reason), SPHSTAB_ENOTSUP, "neighbour in 2D");
  check_true(field != NULL && strcmp(field, "density") == 0, "names density (%s)",
             field ? field : "NULL");
  p.dim = 3;
  check_int(sphstab_params_check(&p), SPHSTAB_ENOTSUP, "neighbour in 3D");
  p.density = (sphstab_density)((int)SPHSTAB_DENSITY_DEFAULT - 1);
  check_int(sphstab_params_check_field(&p, &field, &reason), SPHSTAB_EINVAL, "density -2");
  check_true(field != NULL && strcmp(field, "density") == 0, "names density");
  test_end();
}

/* Whether the list after "use " in reason names exactly the lattices of dim. */
static int names_fitting(const char *reason, int dim)
{
  const char *use = strstr(reason, "use ");
  size_t i;
  int named = 0, fitting = 0;
  if (use == NULL)
    return 0;
  use += 4;
  for (i = 0; i < NLAT; i++) {
    const char *at = strstr(use, lattices[i].name);
    size_t len = strlen(lattices[i].name);
    /* a whole word of the list ("cubic" is not in "bcc") */
    int here = at != NULL && (at == use || at[-1] == ' ') &&
               (at[len] == '\0' || at[len] == ',' || at[len] == ' ');
    fitting += lattices[i].dim == dim;
    if (here && lattices[i].dim != dim)
      return 0;
    named += here;
  }
  return named == fitting;
}

static void test_mismatch(void)
{
  size_t i;
  int dim;
  test_begin("a lattice of another dimension: EINVAL naming lattice, what it is and the lattices "
             "that fit (every lattice and dim)");
  for (i = 0; i < NLAT; i++)
    for (dim = 1; dim <= 3; dim++) {
      const char *field = NULL, *reason = NULL;
      char what[40];
      sphstab_params p = scene_params(dim, lattices[i].l, 1.3, SPHSTAB_DENSITY_DEFAULT);
      int st = sphstab_params_check_field(&p, &field, &reason);
      if (lattices[i].dim == dim) {
        check_int(st, SPHSTAB_OK, "%s in %dD", lattices[i].name, dim);
        continue;
      }
      check_int(st, SPHSTAB_EINVAL, "%s in %dD", lattices[i].name, dim);
      check_true(field != NULL && strcmp(field, "lattice") == 0, "%s in %dD: names lattice",
                 lattices[i].name, dim);
      if (reason == NULL) {
        check_true(0, "%s in %dD: a reason", lattices[i].name, dim);
        continue;
      }
      snprintf(what, sizeof what, lattices[i].dim == 1 ? "is the 1D chain;" : "is a %dD lattice;",
               lattices[i].dim);
      check_true(strncmp(reason, what, strlen(what)) == 0, "%s in %dD: '%s' says '%s'",
                 lattices[i].name, dim, reason, what);
      snprintf(what, sizeof what, "in %dD use ", dim);
      check_true(strstr(reason, what) != NULL && names_fitting(reason, dim),
                 "%s in %dD: '%s' names exactly the %dD lattices", lattices[i].name, dim, reason,
                 dim);
    }
  test_end();
}

int main(void)
{
  test_scenes();
  test_sim();
  test_refused();
  test_mismatch();
  return check_summary();
}
