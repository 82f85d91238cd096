/* test_scale.c: the analysis is invariant under a change of units: random 1D scenes and 2D/3D scenes on every lattice, scaled by 2^-480..2^480 (bit for bit) and 10^-150..10^150 (to round-off). */
#include <stdint.h>
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/*
 * A scene in units of length L, mass M and time T (1D: mass per unit
 * area, so density M/L, stress M L/T^2 ... see the exponents below) has the
 * same verdict, and every answer scaled by the power of the units it
 * carries.  The library computes in units of its own choosing (powers of
 * two that put dx, m and c/dx near 1), so:
 *   - scaling by powers of two must give the same bits, scaled, wherever
 *     the scaled answer is a normal double, and SPHSTAB_EDOM (NaN for the
 *     accessors) where it is not;
 *   - scaling by powers of ten rounds the inputs (1 ulp each), so the
 *     answers agree to the round-off that this perturbation causes: verdicts
 *     exactly, dt_max c/dx and the rates dx/c to TOL10.  TOL10 = 1e-10: the
 *     inputs move by 1e-16 relative, the searches' refinement resolves
 *     theta to 1e-7 (the rate to about 1e-14), and s and r carry a few
 *     hundred eps of their terms' magnitudes at these shell counts; r and s
 *     themselves are compared on the scale of their terms
 *     (sphstab_s_roundoff) because cancellation makes their relative error
 *     unbounded near a zero.
 * Exponents of each answer (length, mass, time) in 1D:
 */
typedef struct {
  int l, m, t;
} dims;

static const dims D_TIME = {0, 0, 1}, D_RATE = {0, 0, -1}, D_S = {0, 0, -2};
static const dims D_DENSITY = {-1, 1, 0}, D_STRESS = {1, 1, -2}, D_SPEED = {1, 0, -1};
static const dims D_CRIT = {-2, 1, -2}; /* c_T T sum W'': stress / length^3 */

#define TOL10 1e-10
#define NSCENE 240

static long n_outside, n_skipped; /* answers checked for a status; scaled scenes not planned */

static uint64_t rng = 88172645463325252ull;
static double unif(void)
{
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return (double)(rng >> 11) * 0x1p-53;
}
static double logu(double a, double b) { return a * pow(b / a, unif()); }

/* Units of length, mass and time drawn for one scaling: powers of two
 * 2^-480..2^480 (exact: every answer scales bit for bit) or of ten
 * 10^-150..10^150, and their base-2 logarithms for the expected factors. */
static void draw_units(int exact, double *L, double *M, double *T, long double *lL, long double *lM,
                       long double *lT)
{
  if (exact) {
    int il = (int)(960 * unif()) - 480, im = (int)(960 * unif()) - 480,
        it = (int)(960 * unif()) - 480;
    *L = ldexp(1.0, il);
    *M = ldexp(1.0, im);
    *T = ldexp(1.0, it);
    *lL = il;
    *lM = im;
    *lT = it;
  } else {
    double el = floor(300 * unif()) - 150, em = floor(300 * unif()) - 150,
           et = floor(300 * unif()) - 150;
    *L = pow(10.0, el);
    *M = pow(10.0, em);
    *T = pow(10.0, et);
    *lL = log2l((long double)*L);
    *lM = log2l((long double)*M);
    *lT = log2l((long double)*T);
  }
}

/* A random scene in ordinary units (strain in +-0.1, h/dx in 0.6..4). */
static sphstab_params random_scene(size_t i)
{
  sphstab_params p;
  double strain = 0.2 * unif() - 0.1;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_get(i % sphstab_kernel_count());
  p.form = (sphstab_form)((i / sphstab_kernel_count()) % 4);
  p.density = (sphstab_density)((i / (4 * sphstab_kernel_count())) % 3);
  p.dx = logu(0.3, 3.0);
  p.h = logu(0.6, 4.0) * p.dx;
  p.mass = logu(0.2, 5.0);
  p.bulk_modulus = logu(0.1, 10.0);
  p.rho0 = p.mass / p.dx * (1.0 - strain);
  p.alpha = unif() < 0.5 ? 0.0 : unif();
  p.epsilon = p.alpha > 0 ? 0.01 : 0.0;
  /* dt in units of dx / c, c about sqrt(K / rho0). */
  p.dt = logu(0.01, 3.0) * p.dx / sqrt(p.bulk_modulus / p.rho0);
  return p;
}

/* The scene in units scaled by L, M, T (each a factor). */
static sphstab_params scaled(const sphstab_params *p, double L, double M, double T)
{
  sphstab_params q = *p;
  q.dx = p->dx * L;
  q.h = p->h * L;
  q.mass = p->mass * M; /* 1D: mass per unit area, M/L^2 times L^2 */
  q.rho0 = p->rho0 * M / L;
  q.bulk_modulus = p->bulk_modulus * M * L / (T * T);
  q.dt = p->dt * T;
  return q;
}

/* The factor L^l M^m T^t of an answer, as a long double (it may be far
 * outside the double range), from log2 of the units. */
static long double factor(dims d, long double lL, long double lM, long double lT)
{
  return exp2l(d.l * lL + d.m * lM + d.t * lT);
}

/* The answers compared, of one scene. */
typedef struct {
  int st_alloc;
  sphstab_verdict v;
  int st_stab, st_crit, st_grow;
  double dtm, crit, theta, rate;
  double r[3], s[3], b[3], g[3];
  int st_r[3], st_g[3];
  double rho, T, c, m;
} answers;

static const double thetas[3] = {0.7123, 2.0, 3.14159265358979323846};

static void answer(const sphstab_params *p, answers *a)
{
  sphstab_scene *s = sphstab_scene_alloc(p, &a->st_alloc);
  size_t i;
  if (s == NULL)
    return;
  a->st_stab = sphstab_stability(s, &a->v, &a->dtm);
  a->st_crit = sphstab_criterion(s, &a->crit);
  a->st_grow = sphstab_max_growth(s, &a->theta, &a->rate);
  for (i = 0; i < 3; i++) {
    a->st_r[i] = sphstab_rs(s, thetas[i], &a->r[i], &a->s[i]);
    if (a->st_r[i] == SPHSTAB_OK && sphstab_s_roundoff(s, thetas[i], &a->b[i]) != SPHSTAB_OK)
      a->b[i] = HUGE_VAL;
    a->st_g[i] = sphstab_growth_rate(s, thetas[i], &a->g[i]);
  }
  a->rho = sphstab_scene_density(s);
  a->T = sphstab_scene_stress(s);
  a->c = sphstab_scene_sound_speed(s);
  a->m = p->mass;
  sphstab_scene_free(s);
}

/* Whether x times f is comfortably representable (a normal double, away
 * from the ends of the range by a factor 4 so that the rounding of the
 * scaled inputs cannot move it across). */
static int representable(double x, long double f)
{
  long double y = fabsl((long double)x * f);
  return x == 0 || (y > 4.0L * (long double)DBL_MIN && y < 0.25L * (long double)DBL_MAX);
}

/* One scaled answer against the base one: bit for bit (power-of-two
 * units), or, unscaled, to |got - base| <= rel |base| + abs. */
static void compare(const char *what, size_t i, int st, double got, double base, long double f,
                    int exact, double rel, double abs_tol)
{
  long double want = (long double)base * f;
  if (!representable(base, f)) {
    long double y = fabsl(want);
    /* Clearly outside: must be a status; at the very edge either is fine. */
    if (y > (long double)DBL_MAX * 4.0L || (y < (long double)DBL_MIN / 4.0L && base != 0)) {
      check_true(st != SPHSTAB_OK || isnan(got), "scene %zu %s: %Lg not representable: a status", i,
                 what, want);
      n_outside++;
    }
    return;
  }
  check_int(st, SPHSTAB_OK, "scene %zu %s: status", i, what);
  if (exact)
    check_true((long double)got == want, "scene %zu %s: %.17g = %.17Lg scaled bit for bit", i, what,
               got, want);
  else
    check_abs((double)((long double)got / f), base, rel * fabs(base) + abs_tol, "scene %zu %s", i,
              what);
}

/* Tolerances of the powers-of-ten comparison (see the top): each input
 * moves by up to 1 ulp, which moves
 *   - rho (m/dx, or m times kernel values at q = j dx/h, whose relative
 *     change is q W'/W times 2 eps, at most 18 for the Gaussian) and c by
 *     RHO_TOL relative;
 *   - T = -K (rho - rho0)/rho by 64 eps (|T| + rho c^2) absolute (the
 *     cancellation of rho - rho0);
 *   - s by its round-off scale (8 times the bound of sphstab_s_roundoff),
 *     r and dt_max by TOL10 relative, and a rate g by TOL10 |g| plus
 *     sqrt(8 b) (a rate is at most sqrt(s) where s is near 0). */
#define RHO_TOL (256 * DBL_EPSILON)

static void compare_all(size_t i, const answers *a, const answers *z, long double lL,
                        long double lM, long double lT, int exact)
{
  double dT = 64 * DBL_EPSILON * (fabs(a->T) + a->rho * a->c * a->c);
  size_t k;
  check_int(z->st_alloc, SPHSTAB_OK, "scene %zu: scaled scene plans", i);
  if (z->st_alloc != SPHSTAB_OK)
    return;
  check_int(z->st_stab, SPHSTAB_OK, "scene %zu: stability", i);
  check_int((int)z->v, (int)a->v, "scene %zu: verdict", i);
  if (isinf(a->dtm))
    check_true(isinf(z->dtm), "scene %zu: no dt limit", i);
  else
    compare("dt_max", i, z->st_stab, z->dtm, a->dtm, factor(D_TIME, lL, lM, lT), exact, TOL10, 0);
  /* criterion = c_T T sum W'': relative error that of T plus a few eps,
   * and the round-off of the sum, which cancels to 0 in the cubic's flat
   * ranges: s(pi) = (4 m / rho^2) criterion, so s(pi)'s bound (thetas[2]
   * is pi) times rho^2 / (4 m) bounds it. */
  compare("criterion", i, z->st_crit, z->crit, a->crit, factor(D_CRIT, lL, lM, lT), exact,
          RHO_TOL + (a->T != 0 ? dT / fabs(a->T) : 0), 8 * a->b[2] * a->rho * a->rho / (4 * a->m));
  if (z->st_grow == SPHSTAB_OK) {
    if (exact)
      check_true(z->theta == a->theta, "scene %zu: fastest theta bit for bit", i);
    else if (a->rate > TOL10)
      check_abs(z->theta, a->theta, 1e-6, "scene %zu: fastest theta", i);
  }
  compare("max rate", i, z->st_grow, z->rate, a->rate, factor(D_RATE, lL, lM, lT), exact, TOL10,
          sqrt(8 * a->b[2]));
  for (k = 0; k < 3; k++) {
    if (a->st_r[k] != SPHSTAB_OK)
      continue;
    compare("r", i, z->st_r[k], z->r[k], a->r[k], factor(D_RATE, lL, lM, lT), exact, TOL10, 0);
    compare("s", i, z->st_r[k], z->s[k], a->s[k], factor(D_S, lL, lM, lT), exact, 0, 8 * a->b[k]);
    if (a->st_g[k] == SPHSTAB_OK)
      compare("rate", i, z->st_g[k], z->g[k], a->g[k], factor(D_RATE, lL, lM, lT), exact, TOL10,
              sqrt(8 * a->b[k]));
  }
  compare("density", i, isnan(z->rho) ? SPHSTAB_EDOM : 0, z->rho, a->rho,
          factor(D_DENSITY, lL, lM, lT), exact, RHO_TOL, 0);
  compare("stress", i, isnan(z->T) ? SPHSTAB_EDOM : 0, z->T, a->T, factor(D_STRESS, lL, lM, lT),
          exact, 0, dT);
  compare("sound speed", i, isnan(z->c) ? SPHSTAB_EDOM : 0, z->c, a->c, factor(D_SPEED, lL, lM, lT),
          exact, RHO_TOL, 0);
}

/* The tier (check_tier): SPHSTAB_TEST_QUICK=1 (make test SANITIZE=1) runs
 * an eighth of the 1D scenes and a quarter of the 2D/3D ones, make test
 * every 1D scene and half the 2D/3D ones, --full (make check-deep) all. */
static int tier;

static int quick(void) { return tier == CHECK_QUICK; }

static void test_scaling(int exact)
{
  size_t i, nq = quick() ? NSCENE / 8 : NSCENE;
  test_begin(exact ? "units scaled by 2^-480..2^480: every answer scaled bit for bit, or EDOM"
                   : "units scaled by 10^-150..10^150: verdicts equal, answers to round-off");
  for (i = 0; i < nq; i++) {
    sphstab_params p = random_scene(i), q;
    answers a, z;
    long double lL, lM, lT;
    double L, M, T;
    memset(&a, 0, sizeof a);
    memset(&z, 0, sizeof z);
    answer(&p, &a);
    if (a.st_alloc != SPHSTAB_OK || a.st_stab != SPHSTAB_OK) {
      check_true(0, "scene %zu: base scene plans (%d)", i, a.st_alloc);
      continue;
    }
    draw_units(exact, &L, &M, &T, &lL, &lM, &lT);
    q = scaled(&p, L, M, T);
    /* Scaled inputs outside the range of a double are not a scene. */
    if (!(isfinite(q.bulk_modulus) && q.bulk_modulus > 0 && isfinite(q.rho0) && q.rho0 > 0 &&
          q.rho0 >= DBL_MIN && q.bulk_modulus >= DBL_MIN)) {
      n_skipped++;
      continue;
    }
    answer(&q, &z);
    compare_all(i, &a, &z, lL, lM, lT, exact);
  }
  printf("  %ld answers outside the range of a double (a status each), %ld scaled scenes with "
         "inputs outside it (skipped)\n",
         n_outside, n_skipped);
  n_outside = n_skipped = 0;
  test_end();
}

/* ------------------------------------------------------------------------ */
/* 2D and 3D                                                                */

/*
 * The same property on every lattice.  In d dimensions the mass field is a
 * mass per unit length^(3-d), so under units L, M, T: dx, h ~ L, mass ~ M,
 * rho0 ~ M L^-d, K ~ M L^(2-d) T^-2 (c^2 = K rho0 / rho^2 ~ L^2 T^-2), dt
 * ~ T; the answers: dt_max ~ T, rates ~ 1/T, density ~ M L^-d, sound
 * speed ~ L/T, the criterion (c_T T times a lattice sum of W'' ~ L^-(d+2))
 * ~ M L^-2d T^-2.  Compared: sphstab_stability's verdict and dt_max,
 * sphstab_max_growth_k's rate (and its theta, bit for bit under powers of
 * two), sphstab_criterion's value and the sign the library gives it
 * (sphstab_cell_eval's criterion_sign: -1, 0 where zero to round-off, +1),
 * the density and the sound speed.
 *
 * The scenes: every lattice x the four forms, 20 scenes, the density
 * alternating between summation and continuity so that every lattice and
 * every form meets both, each with one of four kernels (cubic, quintic,
 * wendland-c2, gaussian: two supports, compact and truncated) so that
 * every lattice and every form meets all four; random dx, mass, K, strain in
 * -0.05..0.1 (most are unstable in tension at these h/dx), viscosity half the time and dt in
 * 0.01..3 dx/c (dt-limited scenes occur).  kappa h/dx is kept small (1.6..4.4 in 2D, 1.6..2.0 in
 * 3D) for the run time: a 3D search costs about (kappa h/dx)^3 shells times the zone's modes.  Each
 * scene is scaled by factors drawn until every scaled input is a normal double (at most 16 draws),
 * so that few are skipped.
 *
 * Tolerances of the powers-of-ten scaling, as in 1D: verdicts and the
 * criterion's sign exactly; dt_max and the rate to TOL10 relative (dt_max
 * is a minimum over the modes, the rate a maximum: an input change of 1
 * ulp moves them by about as much relative, the refinement's theta
 * resolution enters only squared); density and speed to RHO_TOL (as in 1D:
 * q W'/W times the 1-ulp change of q, summed over the shells).  The
 * criterion's value is compared only under powers of two (bit for bit):
 * its round-off bound in 2D/3D is not public, so no tolerance for the
 * powers of ten could be derived; its sign, by the library's own rule, is
 * compared under both.
 *
 * Not compared: the rate of a marginal scene whose fastest rate is not
 * positive beyond noise.  In 2D the leapfrog rate of a neutral mode is
 * not always +0 as the header promises: with the difference form and
 * viscosity (summation or continuity), sphstab_growth_rate_k reports
 * 1e-14..5e-14 c/dx at some modes whose own verdict is marginal, and
 * sphstab_max_growth_k then reports it for a marginal scene at dt below
 * dt_max; a 1-ulp change of the inputs (what a power-of-ten scaling does)
 * turns it on or off.  It is a round-off defect of the rate, not of the
 * scaling (powers of two keep it bit for bit, which is checked); such
 * scenes are counted and printed, with both rates, so that the check can be
 * made strict once the rate zeroes neutral modes.
 */
typedef struct {
  sphstab_lattice lattice;
  int dim;
  const char *name;
} nd_lattice;

static const nd_lattice nd_lattices[5] = {{SPHSTAB_LATTICE_SQUARE, 2, "square"},
                                          {SPHSTAB_LATTICE_HEXAGONAL, 2, "hexagonal"},
                                          {SPHSTAB_LATTICE_CUBIC, 3, "cubic"},
                                          {SPHSTAB_LATTICE_BCC, 3, "bcc"},
                                          {SPHSTAB_LATTICE_FCC, 3, "fcc"}};
static const char *const nd_kernels[4] = {"cubic", "quintic", "wendland-c2", "gaussian"};

#define NSCENE_ND 20

static dims nd_density(int d)
{
  dims x;
  x.l = -d;
  x.m = 1;
  x.t = 0;
  return x;
}

static dims nd_criterion(int d)
{
  dims x;
  x.l = -2 * d;
  x.m = 1;
  x.t = -2;
  return x;
}

/* Scene i of the 2D/3D set in ordinary units; the status of its plan. */
static int nd_scene(size_t i, sphstab_params *p)
{
  const nd_lattice *lat = &nd_lattices[i % 5];
  double strain = 0.15 * unif() - 0.05, kh, rho, c;
  sphstab_scene *sc;
  int st;
  sphstab_params_init(p);
  p->dim = lat->dim;
  p->lattice = lat->lattice;
  /* Scene i = 5 j + l: lattice l, form j; the kernel l + j (every lattice
   * and every form meets all four) and the density l + j / 2 (both for
   * every lattice and every form, and for every kernel). */
  p->kernel = sphstab_kernel_find(nd_kernels[(i % 5 + i / 5) % 4]);
  p->form = (sphstab_form)((i / 5) % 4);
  p->density = (i % 5 + i / 10) % 2 ? SPHSTAB_DENSITY_CONTINUITY : SPHSTAB_DENSITY_SUMMATION;
  p->dx = logu(0.3, 3.0);
  kh = logu(1.6, lat->dim == 2 ? 4.4 : 2.0); /* kappa h / dx */
  p->h = kh / sphstab_kernel_support(p->kernel) * p->dx;
  p->mass = logu(0.2, 5.0);
  p->bulk_modulus = logu(0.1, 10.0);
  p->rho0 = p->mass / pow(p->dx, lat->dim);
  p->alpha = unif() < 0.5 ? 0.0 : unif();
  p->epsilon = p->alpha > 0 ? 0.01 : 0.0;
  /* The estimator's uniform density fixes the strain and c. */
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
    return st;
  rho = sphstab_scene_density(sc);
  sphstab_scene_free(sc);
  p->rho0 = rho * (1.0 - strain);
  c = sqrt(p->bulk_modulus * p->rho0) / rho;
  p->dt = logu(0.01, 3.0) * p->dx / c;
  return SPHSTAB_OK;
}

static sphstab_params nd_scaled(const sphstab_params *p, double L, double M, double T)
{
  sphstab_params q = *p;
  q.dx = p->dx * L;
  q.h = p->h * L;
  q.mass = p->mass * M;
  q.rho0 = p->rho0 * M / (p->dim == 2 ? L * L : L * L * L);
  q.bulk_modulus = p->bulk_modulus * M / (p->dim == 2 ? 1.0 : L) / (T * T);
  q.dt = p->dt * T;
  return q;
}

static int nd_inputs_ok(const sphstab_params *q)
{
  const double x[6] = {q->dx, q->h, q->mass, q->rho0, q->bulk_modulus, q->dt};
  size_t k;
  for (k = 0; k < 6; k++)
    if (!(isfinite(x[k]) && x[k] >= DBL_MIN))
      return 0;
  return 1;
}

typedef struct {
  int st_alloc, st_stab, st_grow, st_crit, st_cell;
  sphstab_verdict v;
  double dtm, theta[3], rate, crit, rho, c;
  int sign;
} nd_answers;

static void nd_answer(const sphstab_params *p, nd_answers *a)
{
  sphstab_scene *s;
  sphstab_cell cell;
  memset(a, 0, sizeof *a);
  if ((s = sphstab_scene_alloc(p, &a->st_alloc)) == NULL)
    return;
  a->st_stab = sphstab_stability(s, &a->v, &a->dtm);
  a->st_grow = sphstab_max_growth_k(s, a->theta, &a->rate);
  a->st_crit = sphstab_criterion(s, &a->crit);
  a->st_cell = sphstab_cell_eval(s, NULL, SPHSTAB_CELL_CRITERION, &cell);
  a->sign = a->st_cell == SPHSTAB_OK ? cell.criterion_sign : 9;
  a->rho = sphstab_scene_density(s);
  a->c = sphstab_scene_sound_speed(s);
  sphstab_scene_free(s);
}

static long n_noise; /* marginal scenes below dt_max whose fastest rate must be +0 */

static void nd_compare(size_t i, const sphstab_params *p, const nd_answers *a, const nd_answers *z,
                       long double lL, long double lM, long double lT, int exact)
{
  const char *lat = nd_lattices[i % 5].name;
  long double ft = factor(D_RATE, lL, lM, lT);
  double zrate;
  int d = p->dim, k;
  check_int(z->st_alloc, SPHSTAB_OK, "nd scene %zu (%s): scaled scene plans", i, lat);
  if (z->st_alloc != SPHSTAB_OK)
    return;
  check_int(z->st_stab, SPHSTAB_OK, "nd scene %zu (%s): stability", i, lat);
  check_int((int)z->v, (int)a->v, "nd scene %zu (%s): verdict", i, lat);
  if (isinf(a->dtm))
    check_true(isinf(z->dtm), "nd scene %zu (%s): no dt limit", i, lat);
  else
    compare("dt_max", i, z->st_stab, z->dtm, a->dtm, factor(D_TIME, lL, lM, lT), exact, TOL10, 0);
  zrate = (double)((long double)z->rate / ft);
  compare("max rate", i, z->st_grow, z->rate, a->rate, ft, exact, TOL10, 0);
  /* A marginal scene at a dt below dt_max has only neutral or decaying
   * modes: its fastest rate is +0 exactly (include/sphstab/analysis.h), in
   * any units.  (Before the general path took cleaned modes in M's
   * eigenbasis, 2 of these 20 scenes reported 1e-14 c/dx here.) */
  if (a->v == SPHSTAB_MARGINAL && p->dt < a->dtm) {
    check_true(a->st_grow == SPHSTAB_OK && a->rate == 0 && z->st_grow == SPHSTAB_OK && z->rate == 0,
               "nd scene %zu (%s): marginal below dt_max: fastest rate %g, scaled %g, both +0", i,
               lat, a->rate * p->dx / a->c, zrate * p->dx / a->c);
    n_noise++;
  }
  if (exact && z->st_grow == SPHSTAB_OK)
    for (k = 0; k < d; k++)
      check_true(z->theta[k] == a->theta[k], "nd scene %zu (%s): fastest theta[%d] bit for bit", i,
                 lat, k);
  /* The sign; the cell fails (EDOM) exactly when the criterion's value is
   * out of range (checked against the factor below, under powers of two). */
  check_int(z->st_cell, z->st_crit, "nd scene %zu (%s): the cell's status is the criterion's", i,
            lat);
  if (z->st_cell == SPHSTAB_OK)
    check_int(z->sign, a->sign, "nd scene %zu (%s): criterion sign", i, lat);
  if (exact)
    compare("criterion", i, z->st_crit, z->crit, a->crit, factor(nd_criterion(d), lL, lM, lT), 1, 0,
            0);
  compare("density", i, isnan(z->rho) ? SPHSTAB_EDOM : 0, z->rho, a->rho,
          factor(nd_density(d), lL, lM, lT), exact, RHO_TOL, 0);
  compare("sound speed", i, isnan(z->c) ? SPHSTAB_EDOM : 0, z->c, a->c, factor(D_SPEED, lL, lM, lT),
          exact, RHO_TOL, 0);
}

/* The base scenes and their answers, computed once for both scalings;
 * the stride between the scenes used (4 under SPHSTAB_TEST_QUICK: scenes
 * 0, 4, ..., 16 still cover every lattice and every form; 2 in make test,
 * the same and more). */
static size_t nd_prepare(sphstab_params *p, nd_answers *a)
{
  size_t i, step = tier == CHECK_FULL ? 1 : tier == CHECK_SUITE ? 2 : 4;
  test_begin("2D/3D base scenes: every lattice, form and density plan and answer");
  for (i = 0; i < NSCENE_ND; i++) {
    if (i % step != 0) {
      a[i].st_alloc = -1; /* not used */
      continue;
    }
    int st = nd_scene(i, &p[i]);
    check_int(st, SPHSTAB_OK, "nd scene %zu: plans", i);
    if (st != SPHSTAB_OK) {
      memset(&a[i], 0, sizeof a[i]);
      a[i].st_alloc = st;
      continue;
    }
    nd_answer(&p[i], &a[i]);
    check_true(a[i].st_alloc == SPHSTAB_OK && a[i].st_stab == SPHSTAB_OK &&
                   a[i].st_grow == SPHSTAB_OK && a[i].st_crit == SPHSTAB_OK &&
                   a[i].st_cell == SPHSTAB_OK,
               "nd scene %zu: answers (%d %d %d %d %d)", i, a[i].st_alloc, a[i].st_stab,
               a[i].st_grow, a[i].st_crit, a[i].st_cell);
  }
  test_end();
  return NSCENE_ND;
}

static void test_scaling_nd(int exact, const sphstab_params *p, const nd_answers *a, size_t n)
{
  size_t i;
  long ncompared = 0, nverdict[3] = {0, 0, 0};
  test_begin(exact ? "2D/3D: units scaled by 2^-480..2^480: verdict, dt_max, fastest mode, "
                     "criterion scaled bit for bit, or EDOM"
                   : "2D/3D: units scaled by 10^-150..10^150: verdicts and criterion signs equal, "
                     "dt_max and rates to round-off");
  for (i = 0; i < n; i++) {
    sphstab_params q;
    nd_answers z;
    long double lL = 0, lM = 0, lT = 0;
    int tries;
    if (a[i].st_alloc != SPHSTAB_OK || a[i].st_stab != SPHSTAB_OK || a[i].st_grow != SPHSTAB_OK ||
        a[i].st_crit != SPHSTAB_OK)
      continue; /* not used, or a failure of the base scenes' test */
    for (tries = 0; tries < 16; tries++) {
      double L, M, T;
      draw_units(exact, &L, &M, &T, &lL, &lM, &lT);
      q = nd_scaled(&p[i], L, M, T);
      if (nd_inputs_ok(&q))
        break;
    }
    if (tries == 16) {
      n_skipped++;
      continue;
    }
    ncompared++;
    nverdict[a[i].v]++;
    nd_answer(&q, &z);
    nd_compare(i, &p[i], &a[i], &z, lL, lM, lT, exact);
  }
  printf("  %ld scaled scenes compared (%ld stable, %ld marginal, %ld unstable), %ld answers "
         "outside the range of a double (a status each), %ld scenes skipped (no representable "
         "scaling in 16 draws), %ld marginal scenes below dt_max with fastest rate +0 checked\n",
         ncompared, nverdict[0], nverdict[1], nverdict[2], n_outside, n_skipped, n_noise);
  n_outside = n_skipped = n_noise = 0;
  test_end();
}

int main(int argc, char **argv)
{
  static sphstab_params nd_p[NSCENE_ND];
  static nd_answers nd_a[NSCENE_ND];
  size_t n;
  tier = check_tier(argc, argv);
  test_scaling(1);
  test_scaling(0);
  n = nd_prepare(nd_p, nd_a);
  test_scaling_nd(1, nd_p, nd_a, n);
  test_scaling_nd(0, nd_p, nd_a, n);
  return check_summary();
}
