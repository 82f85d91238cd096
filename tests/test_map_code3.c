/* test_map_code3.c: a map cell's code 3 ("a zone-boundary mode grows") only where one of the criterion's modes grows, held against the spectral radius of the amplification matrix there. */
#include "analysis/source.h"
#include "cases.h"
#include "check.h"
#include "sphstab.h"

/*
 * The map's code 3 (SPHSTAB_MAP_CODE_2DX) says that a zone-boundary mode
 * of the criterion grows for every dt.  The criterion's positive sign says
 * so where S is symmetric or without viscosity, but with viscosity and S
 * not symmetric the damping decides: it can stabilise a mode of positive
 * criterion and make one of criterion 0 grow.  Each case below is a
 * one-cell map (so the code is the map's own, from sphstab_map_eval's
 * record), and the growth of the criterion's modes is checked
 * independently: the spectral radius of sphstab_amplification_k there by
 * LAPACKE dgeev.
 *
 * RADIUS_TOL: a mode grows when its spectral radius exceeds 1 + RADIUS_TOL
 * and does not when it stays below.  The neutral eigenvalues (the stress
 * block's lambda = 1, a multiple eigenvalue, possibly defective) come out
 * of dgeev within about sqrt(eps |A|) ~ 1.5e-8 of 1, so the tolerance
 * sits above that; the growing modes here have |lambda| - 1 of 3e-4 and
 * more (rate dt), so it sits well below those.  Each mode's |lambda| - 1
 * must also be either above RADIUS_TOL or below a hundredth of it, so
 * that no verdict here hangs on the tolerance's choice.
 *
 * The zone-boundary modes are checked to be the library's criterion's
 * modes to 4 eps pi per component (the same decimal constants, rounded
 * once or twice) and to make every sin(theta . a) vanish to 16 eps (theta
 * . a is a multiple of pi up to 2 pi with a rounding or two: |sin| a few
 * eps).
 */
#define RADIUS_TOL 1e-6

/* The criterion's modes of a lattice, theta = k dx: 1D pi; the square's
 * and hexagonal lattice's half-reciprocal points (M and X points).  The
 * lattice vectors (dx units) check them: every sin(theta . a) is 0. */
typedef struct {
  sphstab_lattice lattice;
  int dim;
  size_t n;
  double k[3][2];
  double a[2][2];
} boundary;

static const double S3 = 1.7320508075688772935; /* sqrt 3 */

static boundary boundary_of(sphstab_lattice l)
{
  boundary b;
  memset(&b, 0, sizeof b);
  b.lattice = l;
  if (l == SPHSTAB_LATTICE_CHAIN) {
    b.dim = 1, b.n = 1;
    b.k[0][0] = M_PI, b.a[0][0] = 1.0;
  } else if (l == SPHSTAB_LATTICE_SQUARE) {
    double k[3][2] = {{M_PI, 0.0}, {0.0, M_PI}, {M_PI, M_PI}}, a[2][2] = {{1.0, 0.0}, {0.0, 1.0}};
    b.dim = 2, b.n = 3;
    memcpy(b.k, k, sizeof k), memcpy(b.a, a, sizeof a);
  } else {
    double k[3][2] = {{M_PI, -M_PI / S3}, {0.0, 2.0 * M_PI / S3}, {M_PI, M_PI / S3}},
           a[2][2] = {{1.0, 0.0}, {0.5, 0.5 * S3}};
    b.dim = 2, b.n = 3;
    memcpy(b.k, k, sizeof k), memcpy(b.a, a, sizeof a);
  }
  return b;
}

/* The largest |lambda| of sphstab_amplification_k at theta by dgeev
 * (cases.h); -1 when it fails. */
static double radius(const sphstab_scene *sc, const double *theta)
{
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], r;
  size_t n;
  if (sphstab_amplification_k(sc, theta, a, &n) != SPHSTAB_OK)
    return -1.0;
  r = tc_spectral_radius(a, (int)n);
  return r == r ? r : -1.0;
}

/* A case: the template p (h, rho0 and dt set by the map), h/dx, strain,
 * and what the cell must say. */
typedef struct {
  const char *name;
  sphstab_params p;
  double hdx, strain;
  int sign, grows, code;
} scene_case;

/* The case's one-cell map (cfl 0.1, every mode, every part) into *cell
 * and its code; the scene of that cell into *sc (the map's parameters),
 * the caller frees it.  0 on success. */
static int map_cell(const scene_case *t, sphstab_map_cell *cell, int *code, sphstab_scene **sc)
{
  sphstab_map_spec spec;
  sphstab_map_plan *mp;
  sphstab_map_error err;
  sphstab_map_point pt;
  sphstab_params p = t->p;
  int st;
  sphstab_map_spec_init(&spec);
  spec.x_axis = SPHSTAB_MAP_AXIS_H_OVER_DX, spec.y_axis = SPHSTAB_MAP_AXIS_NONE;
  spec.x_lo = spec.x_hi = t->hdx, spec.nx = spec.ny = 1;
  spec.strain = t->strain, spec.cfl = 0.1, spec.what = SPHSTAB_CELL_ALL;
  if ((mp = sphstab_map_plan_alloc(&t->p, &spec, &err)) == NULL)
    return -1;
  memset(cell, 0, sizeof *cell);
  st = sphstab_map_eval(mp, 1, cell, 1, &err, NULL, NULL);
  *code = sphstab_map_cell_code(mp, cell);
  sphstab_map_plan_point(mp, 0, 0, &pt);
  sphstab_map_plan_free(mp);
  if (st != SPHSTAB_OK)
    return -1;
  /* The cell's scene as the map builds it (map.h): h = x dx,
   * rho0 = rho (1 - strain), dt = cfl h / c. */
  p.h = pt.h_over_dx * p.dx;
  if ((*sc = sphstab_scene_alloc(&p, &st)) == NULL)
    return -1;
  p.rho0 = sphstab_scene_density(*sc) * (1.0 - t->strain);
  if (sphstab_scene_set_params(*sc, &p) == SPHSTAB_OK) {
    p.dt = 0.1 * p.h / sphstab_scene_sound_speed(*sc);
    if (sphstab_scene_set_params(*sc, &p) == SPHSTAB_OK)
      return 0;
  }
  sphstab_scene_free(*sc);
  return -1;
}

/* The NEWS scene: hexagonal, cubic, symmetric form, summation density,
 * the total stress ((0.0744, -0.1008), (-0.1008, 0.1228)) rho c^2 through
 * sphstab_material_from_stress_tensor, G 0.545 K, epsilon 0.01; its strain
 * 1 - rho0/rho into *strain.  0 on success. */
static int news_scene(double alpha, sphstab_params *p, double *strain)
{
  double sig[9] = {0}, c, rc2, rho0, K, rho;
  sphstab_scene *sc;
  int st;
  tc_base(p, sphstab_kernel_find("cubic"), 2, SPHSTAB_LATTICE_HEXAGONAL, 1.348, alpha,
          SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
    return -1;
  c = sphstab_scene_sound_speed(sc);
  rho = sphstab_scene_density(sc);
  rc2 = rho * c * c;
  sig[0] = 0.0744 * rc2, sig[1] = sig[3] = -0.1008 * rc2, sig[4] = 0.1228 * rc2;
  st = sphstab_material_from_stress_tensor(sc, sig, c, &rho0, &K, p->deviatoric_prestress);
  sphstab_scene_free(sc);
  p->bulk_modulus = K, p->shear_modulus = 0.545 * K;
  *strain = 1.0 - rho0 / rho;
  return st == SPHSTAB_OK ? 0 : -1;
}

/* The library's criterion's modes are the table's (as sets, to 4 eps),
 * and each of them is a zone-boundary mode: every sin(theta . a) is 0. */
static void check_points(const sphstab_scene *sc, const boundary *b, const char *name)
{
  double k[8][3];
  size_t n = sphstab__source_of(sc)->points(sc, k), i, j;
  int a, d;
  check_int((int)n, (int)b->n, "%s: the criterion's modes", name);
  for (i = 0; i < b->n; i++) {
    int found = 0;
    for (a = 0; a < b->dim; a++) {
      double dot = 0.0;
      for (d = 0; d < b->dim; d++)
        dot += b->k[i][d] * b->a[a][d];
      check_true(fabs(sin(dot)) <= 16.0 * DBL_EPSILON, "%s: sin(K%zu . a%d) = %g", name, i, a,
                 sin(dot));
    }
    for (j = 0; j < n; j++) {
      int same = 1;
      for (d = 0; d < b->dim; d++)
        same &= fabs(k[j][d] - b->k[i][d]) <= 4.0 * DBL_EPSILON * M_PI;
      found |= same;
    }
    check_true(found, "%s: K%zu = (%g, %g) is a criterion's mode", name, i, b->k[i][0], b->k[i][1]);
  }
}

static void run_case(const scene_case *t)
{
  sphstab_map_cell cell;
  sphstab_scene *sc = NULL;
  boundary b = boundary_of(t->p.lattice);
  int code, grows = 0;
  size_t i;
  if (map_cell(t, &cell, &code, &sc) != 0) {
    check_true(0, "%s: the map cell and its scene", t->name);
    return;
  }
  check_int(cell.verdict, SPHSTAB_CELL_UNSTABLE, "%s: unstable for every dt", t->name);
  check_int(cell.criterion_sign, t->sign, "%s: the criterion's sign (%g)", t->name, cell.criterion);
  check_int(cell.boundary_grows, t->grows, "%s: boundary_grows", t->name);
  check_int(code, t->code, "%s: the map's code", t->name);
  check_points(sc, &b, t->name);
  for (i = 0; i < b.n; i++) {
    double th[3] = {b.k[i][0], b.k[i][1], 0.0}, r = radius(sc, th);
    check_true(r >= 0.0, "%s: dgeev at K%zu", t->name, i);
    grows |= r > 1.0 + RADIUS_TOL;
    check_true(r > 1.0 + RADIUS_TOL || r <= 1.0 + RADIUS_TOL * 1e-2,
               "%s: K%zu's |lambda| - 1 = %.3g is not within a factor 100 below RADIUS_TOL",
               t->name, i, r - 1.0);
  }
  check_int(grows, t->grows, "%s: a criterion's mode grows (dgeev, |lambda| > 1 + %g)", t->name,
            RADIUS_TOL);
  sphstab_scene_free(sc);
}

/* A one-mode map's cell (spec.one_mode, the mode theta) of case t: its
 * code and cell verdict.  0 on success. */
static int one_mode_cell(const scene_case *t, const double *theta, int *code, int *verdict)
{
  sphstab_map_spec spec;
  sphstab_map_plan *mp;
  sphstab_map_error err;
  sphstab_map_cell cell;
  int st;
  sphstab_map_spec_init(&spec);
  spec.x_axis = SPHSTAB_MAP_AXIS_H_OVER_DX, spec.y_axis = SPHSTAB_MAP_AXIS_NONE;
  spec.x_lo = spec.x_hi = t->hdx, spec.nx = spec.ny = 1;
  spec.strain = t->strain, spec.cfl = 0.1, spec.what = SPHSTAB_CELL_ALL;
  spec.one_mode = 1, spec.angle_unit = 1.0; /* theta in radians */
  memcpy(spec.theta, theta, 3 * sizeof *theta);
  if ((mp = sphstab_map_plan_alloc(&t->p, &spec, &err)) == NULL)
    return -1;
  memset(&cell, 0, sizeof cell);
  st = sphstab_map_eval(mp, 1, &cell, 1, &err, NULL, NULL);
  *code = sphstab_map_cell_code(mp, &cell);
  *verdict = cell.verdict;
  sphstab_map_plan_free(mp);
  return st == SPHSTAB_OK ? 0 : -1;
}

/* One-mode maps: code 3 exactly where the map's mode is the 2 dx mode (pi
 * in 1D, a zone-boundary mode of the lattice's table above in 2D), 2 at
 * another unstable mode.  Each kind must occur (an unstable boundary mode
 * and an unstable mode elsewhere), so that neither branch goes unchecked. */
static void test_one_mode(const scene_case *c1, const scene_case *c2)
{
  static const double others[][3] = {{2.0, 0, 0},   {2.5, 0, 0},   {2.8, 0, 0},
                                     {3.0, 0.4, 0}, {2.6, 1.1, 0}, {1.9, 0.3, 0}};
  const scene_case *cs[2] = {c1, c2};
  int c, nb = 0, no = 0;
  for (c = 0; c < 2; c++) {
    const scene_case *t = cs[c];
    boundary b = boundary_of(t->p.lattice);
    size_t i;
    int code, verdict;
    for (i = 0; i < b.n; i++) {
      double th[3] = {b.k[i][0], b.k[i][1], 0.0};
      if (one_mode_cell(t, th, &code, &verdict) != 0) {
        check_true(0, "%s: the one-mode map at K%zu", t->name, i);
        continue;
      }
      if (verdict == SPHSTAB_CELL_UNSTABLE) {
        nb++;
        check_int(code, SPHSTAB_MAP_CODE_2DX, "%s: one-mode map at K%zu = (%g, %g)", t->name, i,
                  th[0], th[1]);
      }
    }
    for (i = 0; i < sizeof others / sizeof others[0]; i++) {
      double th[3] = {others[i][0], t->p.dim > 1 ? others[i][1] : 0.0, 0.0};
      if (one_mode_cell(t, th, &code, &verdict) != 0) {
        check_true(0, "%s: the one-mode map at (%g, %g)", t->name, th[0], th[1]);
        continue;
      }
      if (verdict == SPHSTAB_CELL_UNSTABLE) {
        no++;
        check_int(code, SPHSTAB_MAP_CODE_UNSTABLE,
                  "%s: one-mode map at (%g, %g), not a boundary mode", t->name, th[0], th[1]);
      }
    }
  }
  check_true(nb > 0 && no > 0,
             "one-mode maps: %d unstable boundary modes and %d other unstable modes", nb, no);
}

int main(void)
{
  scene_case t[6];
  double strain;
  size_t i, n = 0;
  test_begin("map code 3: only where a zone-boundary mode of the criterion grows");
  /* The NEWS scene with alpha 0.5: a positive criterion at K0, every
   * criterion's mode stable, the scene unstable elsewhere (k dx =
   * (-1.66, 2.25) at 0.117 c/dx): code 2, not 3. */
  if (news_scene(0.5, &t[n].p, &strain) == 0) {
    t[n].name = "hexagonal solid, alpha 0.5", t[n].hdx = 1.348, t[n].strain = strain;
    t[n].sign = 1, t[n].grows = 0, t[n].code = SPHSTAB_MAP_CODE_UNSTABLE;
    n++;
  }
  /* The same without viscosity: K0's complex pair of S_eff grows. */
  if (news_scene(0.0, &t[n].p, &strain) == 0) {
    t[n].name = "hexagonal solid, alpha 0", t[n].hdx = 1.348, t[n].strain = strain;
    t[n].sign = 1, t[n].grows = 1, t[n].code = SPHSTAB_MAP_CODE_2DX;
    n++;
  }
  /* Fluids in tension of positive criterion (sphstab-map --show
   * criterion), without and with viscosity: S symmetric, the sign
   * decides. */
  tc_base(&t[n].p, sphstab_kernel_find("cubic"), 1, SPHSTAB_LATTICE_CHAIN, 1.0, 0.0,
          SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_NEIGHBOUR);
  t[n].name = "1D fluid", t[n].hdx = 1.0, t[n].strain = -0.05;
  t[n].sign = 1, t[n].grows = 1, t[n].code = SPHSTAB_MAP_CODE_2DX;
  t[n + 1] = t[n], t[n + 1].name = "1D fluid, alpha 0.5", t[n + 1].p.alpha = 0.5;
  n += 2;
  tc_base(&t[n].p, sphstab_kernel_find("cubic"), 2, SPHSTAB_LATTICE_SQUARE, 1.2, 0.5,
          SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
  t[n].name = "square fluid, alpha 0.5", t[n].hdx = 1.2, t[n].strain = -0.05;
  t[n].sign = 1, t[n].grows = 1, t[n].code = SPHSTAB_MAP_CODE_2DX;
  n++;
  /* The other way round: a viscous solid (square, G 0.5 K, pure shear
   * 0.05 K along (1, 0.7), strain 0.05, the units of sphstab-map) whose
   * criterion is 0 to round-off, where the damping makes the mode
   * (0, pi) grow: code 3, not 2. */
  sphstab_params_init(&t[n].p);
  t[n].p.dim = 2, t[n].p.lattice = SPHSTAB_LATTICE_SQUARE, t[n].p.form = SPHSTAB_FORM_SYMMETRIC;
  t[n].p.density = SPHSTAB_DENSITY_SUMMATION, t[n].p.alpha = 0.5, t[n].p.epsilon = 0.01;
  t[n].p.shear_modulus = 0.5;
  {
    double axis[2] = {1.0, 0.7};
    if (sphstab_prestress_deviator(SPHSTAB_PRESTRESS_SHEAR, 2, axis, 0.05,
                                   t[n].p.deviatoric_prestress) == SPHSTAB_OK) {
      t[n].name = "square solid, criterion 0, alpha 0.5", t[n].hdx = 1.0, t[n].strain = 0.05;
      t[n].sign = 0, t[n].grows = 1, t[n].code = SPHSTAB_MAP_CODE_2DX;
      n++;
    }
  }
  check_int((int)n, 6, "the cases were built");
  for (i = 0; i < n; i++)
    run_case(&t[i]);
  test_end();
  test_begin("map code 3 on a one-mode map: only where its mode is the 2 dx mode");
  if (n == 6)
    test_one_mode(&t[2], &t[4]); /* the 1D fluid and the viscous square fluid */
  test_end();
  return check_summary();
}
