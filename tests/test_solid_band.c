/* test_solid_band.c: an elastic solid whose anisotropic prestress breaks the lattice's symmetry has its unstable bands found by the zone search (verdict, dt_max and the fastest mode), outside the lattice's irreducible wedge as inside it. */
#include <lapacke.h>

#include "analysis/source.h" /* white-box: sphstab__scene_images, sphstab__ksums_image */
#include "check.h"
#include "plan/scene.h" /* white-box: the scene's plan */
#include "sphstab.h"

/*
 * The zone search visits the irreducible wedge of the lattice's point
 * group; a deviatoric prestress keeps only part of that group (a uniaxial
 * load along x: 4 of the square's 8 operations, 16 of the cubic lattices'
 * 48), and the search must also visit the images of the wedge that the
 * prestress makes distinct (lib/analysis/images.c).  Before it did (the
 * unreleased tree that brought the solid), the six scenes below (cubic kernel, symmetric form,
 * summation density, G = 0.3, uniaxial tension s along x with the
 * isotropic part s/3, c = 1, frozen artificial stress eps 0.3, n 4) had
 * the verdict MARGINAL, or (FCC h/dx 2) UNSTABLE with a fastest rate of
 * 8.7e-5 for a band that grows at 0.0097: every growing mode lay outside
 * the wedge (flutter bands where two eigenvalues of S_eff meet, and on FCC
 * at h/dx 2 a real positive eigenvalue around (0, 0.75, 0.75) pi).
 *
 * (BCC h/dx 1.7, whose search takes a quarter of the test's CPU time,
 * runs in the --full tier, make check-deep; the others in make test.)
 * For each scene, from one search (sphstab_cell_eval, every part):
 *   - the verdict is UNSTABLE and dt_max 0 (the one-search contract);
 *   - the fastest mode grows, at the rate of an independent evaluation at
 *     that mode: sphstab_growth_rate_k to RATE_TOL, and ln of the largest
 *     |lambda| of LAPACK's dgeev on sphstab_amplification_k, over dt, to
 *     EIG_TOL;
 *   - the fastest rate is at least that of a growing mode found by a
 *     dense scan of [0, pi]^d (40 points per pi in 3D, 200 in 2D: the mode
 *     written here), less SCAN_TOL.
 * RATE_TOL 1e-9: the search's rate at a grid image comes from the planned
 * sums turned by a lattice operation, which differ from sums formed at
 * that mode by round-off (1e-15 relative), here amplified by at most
 * 1 / (|lambda| - 1) ~ 1e4 in ln|lambda|.  EIG_TOL 1e-7: dgeev's and the
 * library's eigenvalues of a non-symmetric matrix of order 7 or 13 agree
 * to a few eps |A| times the eigenvalue's condition; ln|lambda| ~ 1e-4 to
 * 3e-3 makes that relative error 1e-12 or less for a simple eigenvalue, and
 * 1e-7 leaves room for the near-double roots of these modes.  SCAN_TOL
 * 1e-9 relative: the scan's mode is visited by no search, so the search
 * must only be at least as good as it.
 *
 * The images themselves (white-box): their number for a load along x, an
 * oblique axis and none, on each kind of lattice, and the sums at g k
 * that a search takes from the planned sums turned by g against sums
 * formed at g k (IMAGE_TOL).
 *
 * And solids that must stay as they were: three anisotropically
 * prestressed solids that are marginal (no mode of an 81 x 81 scan of
 * [0, 2 pi)^2 grows by more than NEUTRAL c/dx: the neutral long waves'
 * round-off rates are 1e-9 to 1e-7) keep the verdict MARGINAL and a
 * dt_max > 0; and a prestress along an axis of no symmetry (6 images on
 * the hexagonal lattice) gives a fastest rate at least the best of a dense
 * scan of the half zone, which no image but the right one holds.
 */

#define RATE_TOL 1e-9
#define EIG_TOL 1e-7
#define SCAN_TOL 1e-9
#define NEUTRAL 1e-6
/* The turned sums against sums formed at g k: the same terms in another
 * order, and phases k.x_j rounded differently, to 1e3 eps of the scales. */
#define IMAGE_TOL (1e3 * DBL_EPSILON)

typedef struct {
  sphstab_lattice lattice;
  double hdx, s;  /* h/dx; the uniaxial tension along x (the deviator's magnitude) */
  double mode[3]; /* a growing mode of a dense scan, / pi */
  const char *name;
  int full; /* only in the --full tier (make check-deep): CPU */
} band_scene;

static const band_scene bands[] = {
    {SPHSTAB_LATTICE_SQUARE, 1.7, 0.05, {0.405, 0.67, 0}, "square h/dx 1.7 s 0.05 (flutter)", 0},
    {SPHSTAB_LATTICE_SQUARE, 2.0, 0.01, {0.465, 0.64, 0}, "square h/dx 2 s 0.01 (flutter)", 0},
    {SPHSTAB_LATTICE_BCC, 1.7, 0.01, {0.175, 0.675, 0.675}, "BCC h/dx 1.7 s 0.01", 1},
    {SPHSTAB_LATTICE_FCC, 1.0, 0.01, {0.95, 0.625, 0.625}, "FCC h/dx 1 s 0.01", 0},
    {SPHSTAB_LATTICE_FCC, 1.5, 0.01, {0.55, 0.725, 0.725}, "FCC h/dx 1.5 s 0.01", 0},
    {SPHSTAB_LATTICE_FCC, 2.0, 0.01, {0, 0.75, 0.75}, "FCC h/dx 2 s 0.01 (a real eigenvalue)", 0},
};

static int dim_of(sphstab_lattice l)
{
  return l == SPHSTAB_LATTICE_SQUARE || l == SPHSTAB_LATTICE_HEXAGONAL ? 2 : 3;
}

/* The audit's scene: uniaxial stress s along axis (ax), the total stress
 * diag(s, 0, 0) + iso I through the EOS with c = 1, G = 0.3, frozen AS
 * (as_eps > 0), viscosity alpha, dt = 0.1 h / c; NULL if it fails. */
static sphstab_scene *scene(sphstab_lattice l, double hdx, double s, double iso, double angle,
                            double as_eps, double alpha)
{
  sphstab_params p;
  double axis[3] = {cos(angle), sin(angle), 0}, r0, K;
  sphstab_scene *sc;
  int st;
  sphstab_params_init(&p);
  p.dim = dim_of(l);
  p.lattice = l;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.h = hdx;
  p.alpha = alpha;
  p.shear_modulus = 0.3;
  p.as_epsilon = as_eps;
  p.as_frozen = 1;
  p.dt = 0.1 * hdx;
  if (sphstab_prestress_deviator(SPHSTAB_PRESTRESS_UNIAXIAL, p.dim, axis, s,
                                 p.deviatoric_prestress) != SPHSTAB_OK)
    return NULL;
  sc = sphstab_scene_alloc(&p, &st);
  if (sc == NULL)
    return NULL;
  if (sphstab_material_from_stress(sc, iso, 1.0, &r0, &K) != SPHSTAB_OK ||
      sphstab_scene_set_material(sc, r0, K) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  return sc;
}

/* ln of the largest |lambda| of dgeev on the amplification matrix at
 * theta, over dt; NaN if it fails. */
static double dgeev_rate(const sphstab_scene *sc, const double *theta, double dt)
{
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], wr[SPHSTAB_MAX_ORDER], wi[SPHSTAB_MAX_ORDER];
  double best = 0.0;
  size_t n, i;
  if (sphstab_amplification_k(sc, theta, a, &n) != SPHSTAB_OK ||
      LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int)n, a, (lapack_int)n, wr, wi, NULL, 1,
                    NULL, 1) != 0)
    return NAN;
  for (i = 0; i < n; i++)
    best = fmax(best, hypot(wr[i], wi[i]));
  return log(best) / dt;
}

static void test_bands(int full)
{
  size_t i;
  test_begin(
      "anisotropic prestress: the bands outside the lattice's wedge are found (the "
      "audit's scenes: unstable, dt_max 0, the fastest rate = growth_rate_k and dgeev there, >= a "
      "dense scan's growing mode)");
  for (i = 0; i < sizeof bands / sizeof bands[0]; i++) {
    const band_scene *b = &bands[i];
    sphstab_scene *sc;
    sphstab_cell c;
    double th[3], g, dt = 0.1 * b->hdx;
    int a;
    if (b->full && !full)
      continue;
    sc = scene(b->lattice, b->hdx, b->s, b->s / 3.0, 0.0, 0.3, 0.0);
    if (sc == NULL) {
      check_true(0, "%s: plan", b->name);
      continue;
    }
    check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &c), SPHSTAB_OK, "%s: cell", b->name);
    check_int((int)c.scene_verdict, (int)SPHSTAB_UNSTABLE, "%s: verdict", b->name);
    check_true(c.dt_max == 0.0, "%s: dt_max %g", b->name, c.dt_max);
    check_true(c.rate > 0.0, "%s: the fastest rate %g", b->name, c.rate);
    check_int(sphstab_growth_rate_k(sc, c.theta, &g), SPHSTAB_OK, "%s: rate_k", b->name);
    check_rel(c.rate, g, RATE_TOL, "%s: the fastest rate against growth_rate_k", b->name);
    check_rel(c.rate, dgeev_rate(sc, c.theta, dt), EIG_TOL,
              "%s: the fastest rate against dgeev of the amplification matrix", b->name);
    for (a = 0; a < 3; a++)
      th[a] = M_PI * b->mode[a];
    check_int(sphstab_growth_rate_k(sc, th, &g), SPHSTAB_OK, "%s: the scan's mode", b->name);
    check_true(g > 0.0 && c.rate >= g * (1.0 - SCAN_TOL),
               "%s: the fastest rate %.9g at least the scan's mode's %.9g", b->name, c.rate, g);
    sphstab_scene_free(sc);
  }
  test_end();
}

/* The largest rate over an nx x ny scan of theta_x in [x0, x1),
 * theta_y in [y0, y1), and its mode. */
static double scan2d(const sphstab_scene *sc, int nx, int ny, double x0, double x1, double y0,
                     double y1, double *at)
{
  double best = -HUGE_VAL;
  int i, j;
  for (i = 0; i < nx; i++)
    for (j = 0; j < ny; j++) {
      double th[2] = {x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny}, g;
      if ((i == 0 && j == 0 && x0 == 0.0 && y0 == 0.0) ||
          sphstab_growth_rate_k(sc, th, &g) != SPHSTAB_OK)
        continue;
      if (g > best) {
        best = g;
        at[0] = th[0];
        at[1] = th[1];
      }
    }
  return best;
}

static void test_kept(void)
{
  static const struct {
    sphstab_lattice l;
    double hdx, s, iso, as, alpha;
    const char *name;
  } kept[] = {
      {SPHSTAB_LATTICE_SQUARE, 1.7, 0.01, 0.01 / 3.0, 0.3, 0.0, "square h/dx 1.7 s 0.01, AS"},
      {SPHSTAB_LATTICE_HEXAGONAL, 1.2, 0.05, 0.05 / 3.0, 0.3, 0.0, "hexagonal h/dx 1.2 s 0.05, AS"},
      {SPHSTAB_LATTICE_SQUARE, 1.2, -0.05, -0.05 / 3.0, 0.0, 1.0,
       "square h/dx 1.2 uniaxial compression, alpha 1"},
  };
  size_t i;
  test_begin("anisotropic prestress: marginal solids stay marginal (a dense scan finds no growth), "
             "and a prestress along an axis of no symmetry is searched over the whole zone");
  for (i = 0; i < sizeof kept / sizeof kept[0]; i++) {
    sphstab_scene *sc =
        scene(kept[i].l, kept[i].hdx, kept[i].s, kept[i].iso, 0.0, kept[i].as, kept[i].alpha);
    sphstab_cell c;
    double at[2] = {0, 0}, best;
    if (sc == NULL) {
      check_true(0, "%s: plan", kept[i].name);
      continue;
    }
    best = scan2d(sc, 81, 81, 0.0, 2.0 * M_PI, 0.0, 2.0 * M_PI, at);
    check_true(best <= NEUTRAL, "%s: the scan's largest rate %g at (%g, %g) pi", kept[i].name, best,
               at[0] / M_PI, at[1] / M_PI);
    check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &c), SPHSTAB_OK, "%s: cell",
              kept[i].name);
    check_int((int)c.scene_verdict, (int)SPHSTAB_MARGINAL, "%s: verdict", kept[i].name);
    check_true(c.dt_max > 0.0 && c.rate <= NEUTRAL, "%s: dt_max %g, rate %g", kept[i].name,
               c.dt_max, c.rate);
    sphstab_scene_free(sc);
  }
  {
    /* Uniaxial tension along 0.3 rad on the hexagonal lattice: k -> -k is
     * its only symmetry, so the half zone theta_x >= 0 (the zone lies in
     * |theta| <= 4 pi / 3). */
    sphstab_scene *sc = scene(SPHSTAB_LATTICE_HEXAGONAL, 1.3, 0.05, 0.05 / 3.0, 0.3, 0.3, 0.0);
    sphstab_cell c;
    double at[2] = {0, 0}, best, lim = 4.2;
    if (sc == NULL) {
      check_true(0, "oblique axis: plan");
    } else {
      best = scan2d(sc, 60, 120, 0.0, lim, -lim, lim, at);
      check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &c), SPHSTAB_OK, "oblique: cell");
      check_true(best > 0.0 && c.rate >= best * (1.0 - SCAN_TOL),
                 "oblique axis: the fastest rate %.9g at least the scan's %.9g at (%g, %g) pi",
                 c.rate, best, at[0] / M_PI, at[1] / M_PI);
      check_int((int)c.scene_verdict, (int)SPHSTAB_UNSTABLE, "oblique axis: verdict");
      sphstab_scene_free(sc);
    }
  }
  test_end();
}

/* The images' count for a load along axis ax (NULL: no prestress), and
 * the turned sums against the sums formed at g k, at one oblique k. */
static void check_images(sphstab_lattice l, const double *ax, int want, const char *name)
{
  sphstab_params p;
  sphstab_scene *sc;
  double g[SPHSTAB__MAX_IMAGES][9], k[3] = {0.7, 1.3, 0.4}, gk[3];
  int st, n, i, a, d = dim_of(l);
  sphstab_params_init(&p);
  p.dim = d;
  p.lattice = l;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.h = 1.3;
  p.shear_modulus = 0.3;
  p.as_epsilon = 0.3;
  p.as_frozen = 1;
  if (ax != NULL)
    sphstab_prestress_deviator(SPHSTAB_PRESTRESS_UNIAXIAL, d, ax, 0.05, p.deviatoric_prestress);
  sc = sphstab_scene_alloc(&p, &st);
  if (sc == NULL) {
    check_true(0, "%s: plan %d", name, st);
    return;
  }
  n = sphstab__scene_images(sc, g);
  check_int(n, want, "%s: images", name);
  for (i = 0; i < n; i++) {
    sphstab__ksums u, gu, du;
    sphstab__kxsums x, gx, dx;
    sphstab__ksums_eval(sc, k, &u, &x);
    sphstab__ksums_image(d, g[i], k, &u, &x, gk, &gu, &gx);
    sphstab__ksums_eval(sc, gk, &du, &dx);
    for (a = 0; a < 6; a++) {
      check_true(fabs(gu.T[a] - du.T[a]) <= IMAGE_TOL * du.kabs, "%s: image %d T[%d]", name, i, a);
      check_true(fabs(gx.TA[a] - dx.TA[a]) <= IMAGE_TOL * dx.kabsA, "%s: image %d TA[%d]", name, i,
                 a);
    }
    for (a = 0; a < d; a++) {
      check_true(fabs(gu.t[a] - du.t[a]) <= IMAGE_TOL * du.tabs, "%s: image %d t[%d]", name, i, a);
      check_true(fabs(gx.tA[a] - dx.tA[a]) <= IMAGE_TOL * dx.tabsA, "%s: image %d tA[%d]", name, i,
                 a);
    }
    check_rel(gu.phi, du.phi, IMAGE_TOL, "%s: image %d phi", name, i);
  }
  sphstab_scene_free(sc);
}

static void test_images(void)
{
  static const double x[3] = {1, 0, 0}, oblique[3] = {0.955336489125606, 0.295520206661340, 0},
                      diag[3] = {1, 1, 0}, any[3] = {0.8, 0.36, 0.48};
  test_begin(
      "the wedge's images: one per distinct turned prestress (none without prestress, along x 2 on "
      "the square and 3 elsewhere, an oblique load half the group), the turned sums = "
      "the sums at g k");
  check_images(SPHSTAB_LATTICE_SQUARE, NULL, 1, "square, G 0.3 without prestress");
  check_images(SPHSTAB_LATTICE_SQUARE, x, 2, "square, along x");
  check_images(SPHSTAB_LATTICE_SQUARE, oblique, 4, "square, oblique");
  check_images(SPHSTAB_LATTICE_HEXAGONAL, x, 3, "hexagonal, along x");
  check_images(SPHSTAB_LATTICE_HEXAGONAL, oblique, 6, "hexagonal, oblique");
  check_images(SPHSTAB_LATTICE_CUBIC, x, 3, "cubic, along x");
  check_images(SPHSTAB_LATTICE_BCC, diag, 6, "BCC, along (1, 1, 0)");
  check_images(SPHSTAB_LATTICE_FCC, NULL, 1, "FCC, G 0.3 without prestress");
  check_images(SPHSTAB_LATTICE_FCC, any, 24, "FCC, along (0.8, 0.36, 0.48)");
  test_end();
}

/* The collision bands' scene: tests/cases.h's tc_base units (dx 0.731,
 * mass 1.37), cubic kernel, symmetric form, summation density, the total
 * stress sig (3 x 3, units rho c^2, c = 1) through
 * sphstab_material_from_stress_tensor, G = 0.3 K, frozen artificial
 * stress eps 0.3, inviscid, dt = 0.1 h; NULL if it fails. */
static sphstab_scene *scene_total(sphstab_lattice l, double hdx, const double *sig)
{
  sphstab_params p;
  sphstab_scene *sc;
  double s[9], r0, K;
  int st, i;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find("cubic");
  p.dim = dim_of(l);
  p.lattice = l;
  p.dx = 0.731;
  p.h = hdx * p.dx;
  p.mass = 1.37;
  p.bulk_modulus = 2.385;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.as_epsilon = p.as_epsilon_c = 0.3;
  p.as_frozen = 1;
  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL)
    return NULL;
  for (i = 0; i < 9; i++)
    s[i] = sig[i] * sphstab_scene_density(sc);
  if (sphstab_material_from_stress_tensor(sc, s, 1.0, &r0, &K, p.deviatoric_prestress) !=
      SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  p.rho0 = r0;
  p.bulk_modulus = K;
  p.shear_modulus = 0.3 * K;
  p.dt = 0.1 * p.h;
  if (sphstab_scene_set_params(sc, &p) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  return sc;
}

/*
 * Flutter bands narrower than the zone grid, where two real eigenvalues
 * of S_eff collide: before the search refined the pair gap (source.h's
 * SPHSTAB__OBJ_PAIR) toward such collisions, the scenes below were called
 * MARGINAL with a fastest rate 0 (hexagonal h/dx 1.0, uniaxial 0.01 rho
 * c^2 along (1, 2) / sqrt 5: a band about 0.015 wide in theta, the grid's
 * spacing 0.044; found by a scan of 20000 random modes over the zone of
 * each of 1152 hexagonal scenes).  The oracle: a local scan of 41 x 41
 * modes 0.001 apart around the mode of that random scan (written here),
 * sphstab_growth_rate_k at each, and LAPACK's dgeev on the amplification
 * matrix at its best; the search must be unstable with dt_max 0 and a
 * fastest rate at least the scan's best, less SCAN_TOL (the search's
 * compass climbs to the band's maximum; the scan's grid is below it).
 */
static void test_collisions(void)
{
  static const struct {
    sphstab_lattice l;
    double hdx, n[2], s, mode[2];
    const char *name;
  } cs[] = {
      {SPHSTAB_LATTICE_HEXAGONAL, 1.0, {1, 2}, 0.01, {3.0089017892464636, -1.6295364839119519},
       "hexagonal h/dx 1, uniaxial 0.01 along (1, 2)"},
  };
  size_t i;
  test_begin("collision bands: flutter bands narrower than the zone grid, where two eigenvalues of "
             "S_eff collide, are found (unstable, dt_max 0, the fastest rate >= a local scan's)");
  for (i = 0; i < sizeof cs / sizeof cs[0]; i++) {
    double nn = hypot(cs[i].n[0], cs[i].n[1]), sig[9] = {0}, best = -HUGE_VAL, at[2] = {0, 0}, g;
    sphstab_scene *sc;
    sphstab_cell c;
    int a, b;
    for (a = 0; a < 2; a++)
      for (b = 0; b < 2; b++)
        sig[a * 3 + b] = cs[i].s * cs[i].n[a] * cs[i].n[b] / (nn * nn);
    if ((sc = scene_total(cs[i].l, cs[i].hdx, sig)) == NULL) {
      check_true(0, "%s: plan", cs[i].name);
      continue;
    }
    for (a = -20; a <= 20; a++)
      for (b = -20; b <= 20; b++) {
        double th[2] = {cs[i].mode[0] + 0.001 * a, cs[i].mode[1] + 0.001 * b};
        if (sphstab_growth_rate_k(sc, th, &g) == SPHSTAB_OK && g > best) {
          best = g;
          at[0] = th[0];
          at[1] = th[1];
        }
      }
    check_true(best > 1e-3, "%s: the local scan's mode grows (%g)", cs[i].name, best);
    check_rel(best, dgeev_rate(sc, at, 0.1 * cs[i].hdx * 0.731), EIG_TOL,
              "%s: the scan's best against dgeev", cs[i].name);
    check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &c), SPHSTAB_OK, "%s: cell",
              cs[i].name);
    check_int((int)c.scene_verdict, (int)SPHSTAB_UNSTABLE, "%s: verdict", cs[i].name);
    check_true(c.dt_max == 0.0, "%s: dt_max %g", cs[i].name, c.dt_max);
    check_true(c.rate >= best * (1.0 - SCAN_TOL),
               "%s: the fastest rate %.9g at least the local scan's %.9g", cs[i].name, c.rate, best);
    check_int(sphstab_growth_rate_k(sc, c.theta, &g), SPHSTAB_OK, "%s: rate_k", cs[i].name);
    check_rel(c.rate, g, RATE_TOL, "%s: the fastest rate against growth_rate_k", cs[i].name);
    sphstab_scene_free(sc);
  }
  test_end();
}

/*
 * Wedges at a half-reciprocal point: on the square lattice at h/dx 1.5
 * with frozen artificial stress and a load along (1, 1), M(K) at K = (pi,
 * 0) and (0, pi) has an exact zero eigenvalue (the density terms vanish
 * there and the prestress leaves M(K) of rank one), and the modes grow in
 * a wedge from K about 3e-3 wide in angle, along the zone's edge: no grid
 * point lands in it.  Before the search followed the least stable
 * direction out of such points (search.c's half_ray), these six scenes
 * (uniaxial 0.01, 0.03, -0.05, -0.1 and biaxial 0.01, -0.1 rho c^2; found
 * among 192 square scenes by a scan of 20000 random modes each) were
 * called MARGINAL with a fastest rate 0.  The oracle is that random
 * scan's mode (written here) and the leapfrog's root for the largest
 * eigenvalue mu of sphstab_rs_k's 2 x 2 S_eff there, both in long double
 * in the test (lambda - 1 = x + sqrt(x (x + 2)), x = mu dt^2 / 2, the rate
 * ln(lambda) / dt): not dgeev on the amplification matrix, whose double
 * root near 1 it resolves only to sqrt(eps), 1e-5 relative at these
 * rates.  The search must be unstable with dt_max 0, a fastest rate at
 * least the scan's mode's less WEDGE_TOL, and the oracle's rate at its own
 * mode to ROOT_TOL.  ROOT_TOL 1e-6: mu (1e-10 to 3e-9 c^2/dx^2) is off
 * by at most a few eps |S| (|S| 0.04), 4e-8 relative, and the rate
 * (sqrt mu) by half that; the library's own eigenvalue of the same S the
 * same.  WEDGE_TOL 1e-3: the random scan's mode is below the wedge's
 * crest, and the search follows the crest by parabolas across it, three
 * steps (search.c's crest): it is to find the wedge's rate, not to better
 * a scan by more than that.
 */
#define WEDGE_TOL 1e-3
#define ROOT_TOL 1e-6

/* The leapfrog's rate of the largest eigenvalue of the 2 x 2 S_eff at
 * theta (real eigenvalues), in long double; NaN if they are not real. */
static double root_rate(const sphstab_scene *sc, const double *theta, double dt)
{
  double R[4], S[4];
  long double tr, det, disc, mu, x, lm1, ldt = (long double)dt;
  if (sphstab_rs_k(sc, theta, R, S) != SPHSTAB_OK)
    return NAN;
  tr = (long double)S[0] + S[3];
  det = (long double)S[0] * S[3] - (long double)S[1] * S[2];
  disc = tr * tr - 4 * det;
  if (!(disc >= 0))
    return NAN;
  disc = sqrtl(disc);
  /* The larger root without cancellation: by the product where tr < 0. */
  mu = tr < 0 ? 2 * det / (tr - disc) : 0.5L * (tr + disc);
  x = mu * ldt * ldt / 2;
  lm1 = x + sqrtl(x * (x + 2));
  return (double)(log1pl(lm1) / ldt);
}
static void test_wedges(void)
{
  static const struct {
    int biaxial;
    double s, mode[2], rate;
  } cs[] = {
      {0, 0.01, {-3.1406564545426208, -0.27656108334785134}, 4.33023e-05},
      {0, 0.03, {0.30185094336627677, 3.1406767612991624}, 2.47283e-05},
      {0, -0.05, {-0.24970562894426759, -3.1409402792221446}, 1.12665e-05},
      {0, -0.1, {-0.40223527308076978, -3.1402983135167308}, 5.07007e-05},
      {1, 0.01, {0.26312735383171526, -3.1408841674261287}, 3.94184e-05},
      {1, -0.1, {0.32902048402404699, -3.1406438909546401}, 4.96146e-05},
  };
  size_t i;
  test_begin("half-point wedges: growing wedges from a marginal zone-edge mode, narrower than the "
             "grid, are found (square h/dx 1.5, a load along (1, 1): unstable, dt_max 0, the "
             "fastest rate >= a random scan's, the leapfrog root of S_eff in long double)");
  for (i = 0; i < sizeof cs / sizeof cs[0]; i++) {
    double sig[9] = {0}, g, dt = 0.1 * 1.5 * 0.731;
    sphstab_scene *sc;
    sphstab_cell c;
    int a, b;
    for (a = 0; a < 2; a++)
      for (b = 0; b < 2; b++)
        sig[a * 3 + b] = cs[i].s * (cs[i].biaxial ? (a == b) - 0.5 : 0.5);
    if ((sc = scene_total(SPHSTAB_LATTICE_SQUARE, 1.5, sig)) == NULL) {
      check_true(0, "case %zu: plan", i);
      continue;
    }
    check_int(sphstab_growth_rate_k(sc, cs[i].mode, &g), SPHSTAB_OK, "case %zu: rate_k", i);
    check_rel(g, cs[i].rate, 1e-5, "case %zu: the scan's mode's rate as the scan found it", i);
    check_rel(g, root_rate(sc, cs[i].mode, dt), ROOT_TOL, "case %zu: the scan's mode's root", i);
    check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &c), SPHSTAB_OK, "case %zu: cell", i);
    check_int((int)c.scene_verdict, (int)SPHSTAB_UNSTABLE, "case %zu: verdict", i);
    check_true(c.dt_max == 0.0, "case %zu: dt_max %g", i, c.dt_max);
    check_true(c.rate >= g * (1.0 - WEDGE_TOL),
               "case %zu: the fastest rate %.9g at least the scan's %.9g", i, c.rate, g);
    check_rel(c.rate, root_rate(sc, c.theta, dt), ROOT_TOL,
              "case %zu: the fastest rate against the root at its mode", i);
    sphstab_scene_free(sc);
  }
  test_end();
}

int main(int argc, char **argv)
{
  test_images();
  test_bands(check_tier(argc, argv) == CHECK_FULL);
  test_kept();
  test_collisions();
  test_wedges();
  return check_summary();
}
