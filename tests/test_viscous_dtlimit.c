/* test_viscous_dtlimit.c: the dt limit of a viscous mode whose S_eff is not symmetric (an elastic solid under prestress, per-particle artificial stress) against the spectral radius of its amplification matrix, by LAPACK. */
#include <lapacke.h>

#include "cases.h"
#include "check.h"
#include "sphstab.h"

/*
 * With viscosity and a non-symmetric S_eff a complex pair of roots of the
 * leapfrog's or KDK's amplification matrix can leave the unit circle away
 * from -1, where no matrix of the mode becomes singular; the library's
 * limit once saw only -1 and called such modes stable for every dt (a
 * square solid at h/dx 2, alpha 0.1: dt_max infinite, radius 1.00012 at
 * c dt/h 13.6).  The oracle here does not use the library's roots: the
 * eigenvalues of sphstab_amplification_k's matrix by LAPACK's dgeev.
 *
 * Randomised scenes (a 64-bit LCG, fixed seed): every lattice of 2D and
 * 3D, every integrator, the cubic kernel, symmetric form, summation
 * density, h/dx in [1, 2], G in [0.1, 0.5] K, alpha in [0.01, 1]
 * (log-uniform), a random total stress (diagonal entries in +-0.08, shear
 * in +-0.05, in rho c^2, c = 1), artificial stress (epsilon 0.3) frozen,
 * per particle or none, and a random mode.  For each mode whose dt_max
 * (sphstab_cell_eval, one mode) is positive:
 *
 *   - below: the spectral radius is at most 1 + TOL at NSCAN dt evenly
 *     over (0, 0.999 dt_max] (dt_max infinite: over (0, CAP h / c]);
 *   - above (dt_max finite): it exceeds 1 + TOL at one of dt_max times
 *     1.0002, 1.0005 and 1.001.
 *
 * TOL 1e-9: the neutral roots (lambda = 1 of the stress block, exactly 1
 * in exact arithmetic at every dt) and the decaying ones come out of dgeev
 * within a few eps |A| times their condition; the largest radius - 1 seen
 * below 0.999 dt_max was 4e-13 (2000 modes, --full), so 1e-9 keeps
 * round-off out of both checks, while a crossing at dt_max, whose radius
 * grows at a rate of order 1 / dt_max, passes 1 + 1e-9 within 1e-3
 * dt_max: the smallest excess seen at 1.001 dt_max was 2.4e-7 (--full).
 * A check that finds the radius above 1 + TOL below 0.999 dt_max is a
 * missed crossing; one that finds it at most 1 + TOL up to 1.001 dt_max
 * is a limit that is too small.  The scan's spacing, 1/NSCAN of dt_max,
 * can step over a band narrower than that: the scan is the oracle's
 * resolution, not a proof.
 *
 * Before the limit saw pairs leaving off -1, the two known modes failed
 * (test_known) and --full failed 2 checks of its random modes more.
 *
 * Tiers: make test the known modes and NMODE random ones (NSCAN dt each;
 * SPHSTAB_TEST_QUICK: NMODE_QUICK); --full (make check-deep) NMODE_FULL
 * random modes with NSCAN_FULL.
 */

#define TOL 1e-9
#define CAP 40.0
#define NMODE 250
#define NMODE_QUICK 25
#define NSCAN 300
#define NMODE_FULL 2000
#define NSCAN_FULL 500

static int tier;

typedef struct {
  sphstab_lattice l;
  int dim;
  const char *name;
} lattice;

static const lattice lattices[] = {
    {.l = SPHSTAB_LATTICE_SQUARE, .dim = 2, .name = "square"},
    {.l = SPHSTAB_LATTICE_HEXAGONAL, .dim = 2, .name = "hexagonal"},
    {.l = SPHSTAB_LATTICE_CUBIC, .dim = 3, .name = "cubic"},
    {.l = SPHSTAB_LATTICE_BCC, .dim = 3, .name = "bcc"},
    {.l = SPHSTAB_LATTICE_FCC, .dim = 3, .name = "fcc"},
};

static const sphstab_integrator integrators[] = {SPHSTAB_INTEGRATOR_LEAPFROG,
                                                 SPHSTAB_INTEGRATOR_KDK, SPHSTAB_INTEGRATOR_PEC,
                                                 SPHSTAB_INTEGRATOR_EPEC};
static const char *const inames[] = {"leapfrog", "kdk", "pec", "epec"};

/* A scene and mode: lattice, integrator, h/dx, alpha, G / K, artificial
 * stress (0 none, 1 frozen, 2 per particle), the total stress in rho c^2
 * (xx, yy, zz, xy, xz, yz) and theta. */
typedef struct {
  int lat, ig;
  double hdx, alpha, g;
  int as;
  double sig[6], th[3];
} draw;

static draw random_draw(unsigned long long *rng)
{
  draw w;
  int a;
  w.lat = (int)(tc_random(rng) * 5.0);
  w.ig = (int)(tc_random(rng) * 4.0);
  w.hdx = 1.0 + tc_random(rng);
  w.alpha = 0.01 * pow(100.0, tc_random(rng));
  w.g = 0.1 + 0.4 * tc_random(rng);
  w.as = (int)(tc_random(rng) * 3.0);
  for (a = 0; a < 6; a++)
    w.sig[a] = 0.0;
  for (a = 0; a < 6; a++) /* 2D: xx, yy, xy; 3D: all six */
    if (a < 3 ? a < lattices[w.lat].dim : lattices[w.lat].dim == 3 || a == 3)
      w.sig[a] = (a < 3 ? 0.08 : 0.05) * (2.0 * tc_random(rng) - 1.0);
  for (a = 0; a < 3; a++)
    w.th[a] = a < lattices[w.lat].dim ? (2.0 * tc_random(rng) - 1.0) * M_PI : 0.0;
  return w;
}

/* The solid of w (p its parameters), or NULL where the library refuses it
 * (a per-particle artificial stress at a principal stress 0, a material
 * out of range). */
static sphstab_scene *scene(const draw *w, sphstab_params *p, char *what, size_t len)
{
  const lattice *L = &lattices[w->lat];
  static const int at[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  double sig[9] = {0}, rho0, K;
  int st, a;
  sphstab_scene *sc;
  for (a = 0; a < 6; a++)
    sig[at[a][0] * 3 + at[a][1]] = sig[at[a][1] * 3 + at[a][0]] = w->sig[a];
  tc_base(p, sphstab_kernel_find("cubic"), L->dim, L->l, w->hdx, w->alpha, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  p->integrator = integrators[w->ig];
  if (w->as > 0) {
    p->as_epsilon = p->as_epsilon_c = 0.3;
    p->as_frozen = w->as == 1;
  }
  snprintf(what, len,
           "%s %s h/dx %.4f alpha %.4g G %.3f AS %s stress (%.4f %.4f %.4f; %.4f %.4f %.4f) theta "
           "(%.4f %.4f %.4f)",
           L->name, inames[w->ig], w->hdx, w->alpha, w->g,
           w->as == 0   ? "none"
           : w->as == 1 ? "frozen"
                        : "per-particle",
           w->sig[0], w->sig[1], w->sig[2], w->sig[3], w->sig[4], w->sig[5], w->th[0], w->th[1],
           w->th[2]);
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
    return NULL;
  for (a = 0; a < 9; a++)
    sig[a] *= sphstab_scene_density(sc);
  if (sphstab_material_from_stress_tensor(sc, sig, 1.0, &rho0, &K, p->deviatoric_prestress) !=
      SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  p->rho0 = rho0;
  p->bulk_modulus = K;
  p->shear_modulus = w->g * K;
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  return sc;
}

/* The spectral radius of the mode's amplification matrix at dt (NaN on
 * failure). */
static double radius_at(sphstab_scene *sc, sphstab_params *p, const double *th, double dt)
{
  double A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
  size_t n;
  p->dt = dt;
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK || sphstab_amplification_k(sc, th, A, &n))
    return (double)NAN;
  return tc_spectral_radius(A, (int)n);
}

/* The records of a sweep. */
typedef struct {
  int modes, finite;
  double worst_below, least_above;
} sweep;

/* The checks of the mode of w (above); 0 where it has no dt_max > 0 (or
 * no scene), else 1. */
static int check_mode(const draw *w, int nscan, sweep *sw)
{
  static const double f[3] = {1.0002, 1.0005, 1.001};
  sphstab_params p;
  char what[320];
  sphstab_scene *sc = scene(w, &p, what, sizeof what);
  sphstab_cell c;
  double top, h = p.h, above = 0.0; /* c = 1: the stress's material */
  int k;
  if (sc == NULL)
    return 0;
  if (sphstab_cell_eval(sc, w->th, SPHSTAB_CELL_VERDICT, &c) != SPHSTAB_OK || !(c.dt_max > 0.0)) {
    sphstab_scene_free(sc);
    return 0;
  }
  sw->modes++;
  top = c.dt_max < HUGE_VAL ? 0.999 * c.dt_max : CAP * h;
  for (k = 1; k <= nscan; k++) {
    double dt = top * k / nscan, r = radius_at(sc, &p, w->th, dt);
    check_true(r <= 1.0 + TOL, "%s: radius - 1 = %.3g at c dt/h %.6g, dt_max c/h %.7g", what,
               r - 1.0, dt / h, c.dt_max / h);
    sw->worst_below = fmax(sw->worst_below, r - 1.0);
    if (!(r <= 1.0 + TOL))
      break;
  }
  if (c.dt_max < HUGE_VAL) {
    sw->finite++;
    for (k = 0; k < 3; k++)
      above = fmax(above, radius_at(sc, &p, w->th, f[k] * c.dt_max) - 1.0);
    check_true(above > TOL, "%s: radius - 1 = %.3g up to 1.001 dt_max (c/h %.7g)", what, above,
               c.dt_max / h);
    sw->least_above = fmin(sw->least_above, above);
  }
  sphstab_scene_free(sc);
  return 1;
}

/* Two modes the limit of -1 alone got wrong: the square solid of the
 * report (leapfrog: dt_max infinite, radius 1.00012 at c dt/h 13.6) and a
 * BCC one with KDK (a pair leaves at c dt/h 3.66, -1 is crossed later). */
static void test_known(void)
{
  static const draw known[] = {
      {.lat = 0,
       .ig = 0,
       .hdx = 2.0,
       .alpha = 0.1,
       .g = 0.3,
       .as = 0,
       .sig = {-0.0287676, -0.00396133, 0.0, -0.0357111, 0.0, 0.0},
       .th = {-1.07249, 3.13682, 0.0}},
      {.lat = 3,
       .ig = 1,
       .hdx = 1.191,
       .alpha = 0.0579,
       .g = 0.494,
       .as = 2,
       .sig = {-0.0766, 0.0658, -0.0164, -0.0390, -0.0170, 0.0446},
       .th = {-0.3547, 3.0530, 0.7442}},
  };
  sweep sw = {0, 0, 0.0, HUGE_VAL};
  size_t i;
  test_begin("two modes with a pair leaving the circle off -1");
  for (i = 0; i < sizeof known / sizeof known[0]; i++)
    check_true(check_mode(&known[i], tier == CHECK_FULL ? NSCAN_FULL : NSCAN, &sw),
               "known mode %zu has a scene and dt_max > 0", i);
  test_end();
}

static void test_modes(void)
{
  unsigned long long rng = 0x5eed2026ULL;
  int nmode = tier == CHECK_FULL ? NMODE_FULL : tier == CHECK_QUICK ? NMODE_QUICK : NMODE;
  int nscan = tier == CHECK_FULL ? NSCAN_FULL : NSCAN, tries = 0;
  sweep sw = {0, 0, 0.0, HUGE_VAL};
  test_begin("viscous solids: |lambda| <= 1 + TOL below dt_max, > 1 + TOL just above (dgeev)");
  while (sw.modes < nmode && tries < 20 * nmode) {
    draw w = random_draw(&rng);
    tries++;
    check_mode(&w, nscan, &sw);
  }
  check_true(sw.modes == nmode, "%d of %d modes with dt_max > 0 in %d draws", sw.modes, nmode,
             tries);
  printf("  %d modes (%d with dt_max finite) of %d draws: largest radius - 1 below 0.999 dt_max "
         "%.3g, smallest above 1.001 dt_max %.3g\n",
         sw.modes, sw.finite, tries, sw.worst_below, sw.least_above);
  test_end();
}

int main(int argc, char **argv)
{
  tier = check_tier(argc, argv);
  test_known();
  test_modes();
  return check_summary();
}
