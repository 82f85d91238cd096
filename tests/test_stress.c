/* test_stress.c: numerical stress sweeps of the analysis over the whole parameter range, against a long-double oracle and LAPACKE. */
#include <lapacke.h>
#include <stdint.h>
#include <stdlib.h>

#include "check.h"
#include "oracle_stress.h"
#include "sphstab.h"

/*
 * The sweep: h/dx in [0.3, 20], strain in [-0.9, 0.9], K in [1e-12, 1e12]
 * (24 decades), alpha in {0} and [1e-4, 1e3], dt in [1e-12, 1e3] dx/c, dx and
 * m over four decades, every kernel, form and density estimator (cycled so
 * that every combination appears equally often), drawn from a fixed
 * pseudo-random sequence, plus the 32 corners of the box.  At each scene the
 * analysis is sampled at theta in {0, pi, pi j/16, 1e-7, 1e-3} and four
 * random angles.  Sections:
 *   1. every analysis function returns OK and finite values (dt_max is +inf
 *      only for a scene with no shell in the support, where every dt is
 *      stable); the only documented rejection in the box would be a uniform
 *      density outside 1e-75..1e75, and none occurs;
 *   2. r, s and the eigenvalues against the oracle and LAPACKE;
 *   3. growth factor, rate and semi-discrete rate against the oracle, the
 *      search as a supremum, the criterion and the verdict;
 *   4. dt_max against the eigenvalues just below and just above it;
 *   5. continuity of the fastest growth rate across the marginal line.
 *
 * Tolerances.  Every comparison is against a bound derived from an error
 * model (tests/oracle_stress.h): the library's r and s are off by at most
 * dr, ds (round-off of sums of n terms relative to the sums of absolute
 * values, and of T near zero strain); those move the coefficients of the
 * characteristic polynomial and hence its roots by a computable amount
 * (first order away from a double root, square root at one).  Where that
 * predicted error is below 1e-13 |lambda_max| ("away from double roots"),
 * eigenvalues must agree to 1e-12 |lambda_max|: the factor 10 covers the
 * constants of the model.  Near double roots eigenvalues are ill-conditioned
 * (they move by the square root of a perturbation), so there the test is the
 * characteristic polynomial: the symmetric functions of the computed
 * eigenvalues (sum, product; for 3x3 also the sum of pairwise products)
 * against the oracle's coefficients, which are well conditioned however
 * close the roots are, to the bound the same model gives.  LAPACKE on the
 * matrix of sphstab_amplification is held to the same 1e-12 where its own
 * error bound kappa (16 n + 2) eps |A_bal|_F (eigenvalue condition number
 * kappa of the matrix balanced as dgeev balances it, times the backward
 * error of the QR algorithm and of rounding the entries) is below 1e-13
 * |lambda_max|, and to its trace and determinant elsewhere.  Every bound
 * carries a factor 2 over the model, and the runner prints the worst ratio
 * of error to bound for each section.
 */

#define NSCENE 2400 /* random scenes (each kernel x form x density 25 times) */

/* The tiers divide the number of scenes and paths by quick: the same code
 * paths, fewer repetitions; 10 under SPHSTAB_TEST_QUICK (make valgrind,
 * make test SANITIZE=1), 2 in make test (each kernel x form x density 12
 * or 13 times), 1 with --full (make check-deep). */
#define QUICK 10
static long quick = 1;
#define FAR_REL 1e-12L   /* eigenvalue agreement away from double roots */
#define FAR_CLASS 1e-13L /* "away from double roots": predicted error below this */

static const sphstab_density densities[] = {SPHSTAB_DENSITY_NEIGHBOUR, SPHSTAB_DENSITY_SUMMATION,
                                            SPHSTAB_DENSITY_CONTINUITY};

/* splitmix64: a fixed, portable sequence. */
static uint64_t rng_state = 0x5eed5ca1ab1e2385ULL;
static double urand(void)
{
  uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

static double logu(double lo, double hi) { return lo * pow(hi / lo, urand()); }

/* The dimensionless description of a scene. */
typedef struct {
  size_t kernel;
  sphstab_form form;
  sphstab_density density;
  double eta, strain, K, alpha, epsilon, tau; /* tau = dt c / dx */
  double dx, mass;
} scene_spec;

static void print_spec(const scene_spec *q)
{
  printf("    [%s form %d density %d h/dx %.17g strain %.17g K %.17g alpha %.17g eps %g "
         "dt c/dx %.17g dx %.17g m %.17g]\n",
         sphstab_kernel_name(sphstab_kernel_get(q->kernel)), (int)q->form, (int)q->density, q->eta,
         q->strain, q->K, q->alpha, q->epsilon, q->tau, q->dx, q->mass);
}

/* Plan a scene for spec q: rho0 = rho (1 - strain) with rho the estimator's
 * uniform density (read from a first plan; the re-plan is O(1)), dt = tau dx/c.
 * Returns NULL with *status on failure. */
static sphstab_scene *make_scene(const scene_spec *q, sphstab_params *p, int *status)
{
  sphstab_scene *s;
  double rho, c;
  sphstab_params_init(p);
  p->kernel = sphstab_kernel_get(q->kernel);
  p->form = q->form;
  p->density = q->density;
  p->dx = q->dx;
  p->h = q->eta * q->dx;
  p->mass = q->mass;
  p->rho0 = q->mass / q->dx;
  p->bulk_modulus = q->K;
  p->alpha = q->alpha;
  p->epsilon = q->epsilon;
  s = sphstab_scene_alloc(p, status);
  if (s == NULL)
    return NULL;
  rho = sphstab_scene_density(s);
  p->rho0 = rho * (1.0 - q->strain);
  c = sqrt(p->bulk_modulus * p->rho0) / rho;
  p->dt = q->tau * p->dx / c;
  *status = sphstab_scene_set_params(s, p);
  if (*status != SPHSTAB_OK) {
    sphstab_scene_free(s);
    return NULL;
  }
  return s;
}

/* The i-th random scene. */
static scene_spec random_spec(size_t i)
{
  scene_spec q;
  size_t nk = sphstab_kernel_count();
  q.kernel = i % nk;
  q.form = (sphstab_form)((i / nk) % 4);
  q.density = densities[(i / (4 * nk)) % 3];
  q.eta = urand() < 0.1 ? (urand() < 0.5 ? 0.3 : 20.0) : logu(0.3, 20.0);
  q.strain =
      urand() < 0.1 ? (urand() < 0.5 ? 0.0 : (urand() < 0.5 ? -0.9 : 0.9)) : -0.9 + 1.8 * urand();
  q.K = logu(1e-12, 1e12);
  q.alpha = urand() < 0.25 ? 0.0 : (urand() < 0.1 ? 1e3 : logu(1e-4, 1e3));
  q.epsilon = urand() < 0.5 ? 0.0 : logu(1e-4, 1.0);
  q.tau = urand() < 0.1 ? (urand() < 0.5 ? 1e-12 : 1e3) : logu(1e-12, 1e3);
  q.dx = logu(1e-2, 1e2);
  q.mass = logu(1e-2, 1e2);
  return q;
}

/* The i-th corner of the box (h/dx, strain, K, alpha, dt at their ends),
 * cycling kernel, form and density. */
#define NCORNER 32
static scene_spec corner_spec(size_t i, size_t combo)
{
  scene_spec q;
  size_t nk = sphstab_kernel_count();
  q.kernel = combo % nk;
  q.form = (sphstab_form)((combo / nk) % 4);
  q.density = densities[(combo / (4 * nk)) % 3];
  q.eta = (i & 1) ? 20.0 : 0.3;
  q.strain = (i & 2) ? 0.9 : -0.9;
  q.K = (i & 4) ? 1e12 : 1e-12;
  q.alpha = (i & 8) ? 1e3 : 0.0;
  q.tau = (i & 16) ? 1e3 : 1e-12;
  q.epsilon = 0.01;
  q.dx = 0.731;
  q.mass = 1.37;
  return q;
}

/* ---------------------------------------------------------------------- */
/* Counters shared by the sections. */

static long n_far_oracle, n_near_oracle, n_far_lapack, n_near_lapack, n_far3, n_near3;
static long n_rate_skipped;

/* The angles at which a scene is sampled. */
static size_t thetas(double *th)
{
  size_t k = 0;
  int j;
  th[k++] = 0.0;
  th[k++] = M_PI;
  for (j = 1; j < 16; j++)
    th[k++] = M_PI * j / 16.0;
  th[k++] = 1e-7;
  th[k++] = 1e-3;
  for (j = 0; j < 4; j++)
    th[k++] = M_PI * urand();
  return k;
}

/* Frobenius norm of the n x n matrix m scaled by LAPACK's balancing (dgebal
 * 'S'), with the balanced matrix in b (long double). */
static long double balanced(const double *a, int n, long double *b)
{
  double m[9], sc[3];
  lapack_int ilo, ihi;
  long double f = 0;
  int i, j;
  for (i = 0; i < n * n; i++)
    m[i] = a[i];
  if (LAPACKE_dgebal(LAPACK_ROW_MAJOR, 'S', n, m, n, &ilo, &ihi, sc) != 0) {
    for (i = 0; i < n; i++)
      sc[i] = 1.0;
  }
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      b[i * n + j] = (long double)a[i * n + j] * (long double)sc[j] / (long double)sc[i];
      f += b[i * n + j] * b[i * n + j];
    }
  return sqrtl(f);
}

/* max_i |a_i - b_p(i)| minimised over the permutations p of n <= 3 entries:
 * the distance between two spectra as multisets (a nearest-neighbour match
 * would accept a spectrum that repeats one eigenvalue twice). */
static long double spectrum_distance(const long double complex *a, const long double complex *b,
                                     int n)
{
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  long double best = HUGE_VALL;
  int k, i;
  for (k = 0; k < 6; k++) {
    long double worst = 0;
    int ok = 1;
    for (i = 0; i < n; i++) {
      if (perm[k][i] >= n) {
        ok = 0;
        break;
      }
      if (cabsl(a[i] - b[perm[k][i]]) > worst)
        worst = cabsl(a[i] - b[perm[k][i]]);
    }
    if (ok && worst < best)
      best = worst;
  }
  return best;
}

/* ---------------------------------------------------------------------- */
/* Checks at one angle. */

typedef struct {
  const sphstab_scene *s;
  const sphstab_params *p;
  const ox_scene *o;
  const scene_spec *q;
} ctx;

/* Every analysis function at theta: OK status and finite outputs. */
static int check_finite_at(const ctx *c, double th)
{
  double r, sv, a[9], re[3], im[3], g1, g2, g3;
  size_t n, nn, i;
  int ok = 1;
  ok &= sphstab_rs(c->s, th, &r, &sv) == SPHSTAB_OK && isfinite(r) && isfinite(sv);
  ok &= sphstab_amplification(c->s, th, a, &n) == SPHSTAB_OK;
  for (i = 0; ok && i < n * n; i++)
    ok &= isfinite(a[i]);
  ok &= sphstab_eigenvalues(c->s, th, re, im, &nn) == SPHSTAB_OK && nn == n;
  for (i = 0; ok && i < nn; i++)
    ok &= isfinite(re[i]) && isfinite(im[i]);
  ok &= sphstab_growth_factor(c->s, th, &g1) == SPHSTAB_OK && isfinite(g1);
  ok &= sphstab_growth_rate(c->s, th, &g2) == SPHSTAB_OK && isfinite(g2);
  ok &= sphstab_growth_semidiscrete(c->s, th, &g3) == SPHSTAB_OK && isfinite(g3);
  return ok;
}

/* r, s and eigenvalues at theta against the oracle and LAPACKE. */
static void check_eig_at(const ctx *c, double th)
{
  long double rL, sL, dr, ds;
  long double complex lamL[3], muL[2], lam[3];
  double r, sv, a[9], re[3], im[3];
  long double dt = (long double)c->p->dt, D, lmax;
  size_t n, i;
  int cont = c->p->density == SPHSTAB_DENSITY_CONTINUITY;
  const char *kn = sphstab_kernel_name(c->p->kernel);

  /* The library reads the double nearest pi as pi itself (the 2 dx mode,
   * served from the plan's odd-shell sums); so does the oracle. */
  ox_rs(c->o, th == M_PI ? OX_PI : (long double)th, &rL, &sL, &dr, &ds, NULL);
  sphstab_rs(c->s, th, &r, &sv);
  check_abs(r, (double)rL, (double)dr, "r %s theta %g", kn, th);
  check_abs(sv, (double)sL, (double)ds, "s %s theta %g", kn, th);

  /* Eigenvalues against the oracle. */
  D = ox_roots(rL, sL, dt, lamL, muL);
  lamL[2] = 1;
  sphstab_eigenvalues(c->s, th, re, im, &n);
  for (i = 0; i < n; i++)
    lam[i] = (long double)re[i] + OX_I * (long double)im[i];
  lmax = cabsl(lamL[0]) > 1 || !cont ? cabsl(lamL[0]) : 1;
  {
    long double beta = 0.5L * (sL * dt * dt - rL * dt), B = 1 + beta, C = 1 - rL * dt;
    long double X = fabsl(sL) * dt * dt + beta * beta;
    long double dq = dt * dt * ds * cabsl(lamL[0]) + dt * dr * cabsl(muL[0]);
    long double err = ox_root_err(rL, sL, dt, dr, ds, lamL[0]);
    long double esum, eprod, e2;
    if (!cont) {
      long double complex sum = lam[0] + lam[1], prod = lam[0] * lam[1];
      /* Symmetric functions.  Sum: the coefficient error dt^2 ds + dt dr, the
       * rounding of B and of the two roots (8 eps (|lambda| + |B|) each), and
       * the error of the larger root from D's rounding, which enters the sum
       * multiplied by (lambda1 - lambda2)/lambda1 because lambda2 = C/lambda1:
       * 4 eps X / |lambda1|.  Product: lambda2 = C / lambda1 makes it C to a
       * few eps for real roots; complex roots give B^2 + |D| (|D|, B and X
       * rounded). */
      esum = dt * dt * ds + dt * dr + 16 * OX_EPS * (cabsl(lam[0]) + fabsl(B)) +
             4 * OX_EPS * X / cabsl(lamL[0]);
      eprod = dt * dr + 8 * OX_EPS * (fabsl(C) + B * B + fabsl(D) + X);
      check_abs((double)cabsl(sum - 2 * B), 0.0, (double)(2 * esum), "eig sum vs 2B (%s theta %g)",
                kn, th);
      check_abs((double)cabsl(prod - C), 0.0, (double)(2 * eprod), "eig product vs C (%s theta %g)",
                kn, th);
      if (err <= FAR_CLASS * lmax) {
        n_far_oracle++;
        check_abs((double)spectrum_distance(lam, lamL, 2), 0.0, (double)(FAR_REL * lmax),
                  "eigenvalues vs oracle (%s theta %g)", kn, th);
      } else {
        n_near_oracle++;
      }
    } else {
      /* 3x3: eigenvalues {lambda1, lambda2, 1}.  LAPACK (inside the library)
       * has backward error about (16 n + 2) eps |A_bal|_F; with the input
       * errors of the quadratic's coefficients this bounds the symmetric
       * functions e1 = sum, e2 = pairwise sum, e3 = product against the
       * oracle's 2B + 1, 2B + C, C. */
      long double ab[9], fa, Eb, kap = 0, e1L = 2 * B + 1, e2L = 2 * B + C, e3L = C;
      long double complex e1 = lam[0] + lam[1] + lam[2];
      long double complex e2c = lam[0] * lam[1] + lam[0] * lam[2] + lam[1] * lam[2];
      long double complex e3 = lam[0] * lam[1] * lam[2];
      sphstab_amplification(c->s, th, a, &n);
      fa = balanced(a, 3, ab);
      Eb = 50 * OX_EPS * fa;
      e2 = dt * dt * ds + dt * dr;
      check_abs((double)cabsl(e1 - e1L), 0.0, (double)(2 * (e2 + 3 * Eb)),
                "3x3 trace (%s theta %g)", kn, th);
      check_abs((double)cabsl(e2c - e2L), 0.0, (double)(2 * (e2 + dt * dr + 4 * fa * Eb)),
                "3x3 e2 (%s theta %g)", kn, th);
      check_abs((double)cabsl(e3 - e3L), 0.0, (double)(2 * (dt * dr + 3 * fa * fa * Eb)),
                "3x3 det (%s theta %g)", kn, th);
      for (i = 0; i < 3; i++) {
        long double kk = ox_kappa(ab, 3, lamL[i]);
        if (kk > kap)
          kap = kk;
      }
      if (ox_root_shift(dq, D) + kap * Eb <= FAR_CLASS * lmax) {
        n_far3++;
        check_abs((double)spectrum_distance(lam, lamL, 3), 0.0, (double)(FAR_REL * lmax),
                  "3x3 eigenvalues vs oracle (%s theta %g)", kn, th);
      } else {
        n_near3++;
      }
    }
  }

  /* LAPACKE on the library's matrix against the library's eigenvalues. */
  {
    double lr[3], li[3], m[9];
    long double ab[9], fa, Eb, kap = 0, lm = 0, tr = 0, det;
    long double complex ll[3], sum = 0, prod = 1;
    int nn;
    sphstab_amplification(c->s, th, a, &n);
    nn = (int)n;
    for (i = 0; i < n * n; i++)
      m[i] = a[i];
    LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', nn, m, nn, lr, li, NULL, 1, NULL, 1);
    fa = balanced(a, nn, ab);
    Eb = (long double)(16 * nn + 2) * OX_EPS * fa;
    /* Condition numbers at the exact eigenvalues of this matrix (the roots
     * of its (r, s) in long double, plus 1 for continuity): at LAPACK's
     * eigenvalues they would be meaningless when two of those coincide. */
    {
      long double complex mu2[2], lk[3];
      ox_roots((long double)r, (long double)sv, dt, lk, mu2);
      lk[2] = 1;
      for (i = 0; i < n; i++) {
        long double kk = ox_kappa(ab, nn, lk[i]);
        if (kk > kap)
          kap = kk;
      }
    }
    for (i = 0; i < n; i++) {
      ll[i] = (long double)lr[i] + OX_I * (long double)li[i];
      if (cabsl(ll[i]) > lm)
        lm = cabsl(ll[i]);
      sum += ll[i];
      prod *= ll[i];
      tr += (long double)a[i * n + i];
    }
    if (n == 2) {
      det = (long double)a[0] * (long double)a[3] - (long double)a[1] * (long double)a[2];
      check_abs((double)cabsl(sum - tr), 0.0, (double)(4 * Eb), "LAPACKE trace (%s theta %g)", kn,
                th);
      check_abs((double)cabsl(prod - det), 0.0, (double)(2 * (2 * fa * Eb + Eb * Eb)),
                "LAPACKE det (%s theta %g)", kn, th);
    }
    {
      long double beta = 0.5L * ((long double)sv * dt * dt - (long double)r * dt);
      long double X = fabsl((long double)sv) * dt * dt + beta * beta;
      long double Dl = beta * beta + (long double)sv * dt * dt;
      long double Ecf =
          n == 2 ? ox_root_shift(4 * OX_EPS * X, Dl) + 8 * OX_EPS * (lm + fabsl(1 + beta)) : 0;
      if (kap * Eb + Ecf <= FAR_CLASS * lm) {
        n_far_lapack++;
        check_abs((double)spectrum_distance(lam, ll, nn), 0.0, (double)(FAR_REL * lm),
                  "eigenvalues vs LAPACKE (%s theta %g)", kn, th);
      } else {
        n_near_lapack++;
      }
    }
  }
}

/* Growth factor, rate and semi-discrete rate at theta against the oracle.
 * ln|lambda_max| moves by at most the root shift (ox_root_err's terms, with
 * the library's own rounding of |lambda| - 1 a few eps of |mu| since it is
 * formed without cancellation) divided by |lambda_max|; the last operations
 * add 8 eps |ln|.  The semi-discrete rate is the larger root of
 * z^2 + r z - s, discriminant (r^2 + 4 s)/4: the same root-shift bound with
 * coefficient errors dr |z| + ds. */
static void check_growth_at(const ctx *c, double th)
{
  long double rL, sL, dr, ds, D, lnL, Emu, sdL, bound;
  long double complex lamL[2], muL[2];
  long double dt = (long double)c->p->dt, beta, X, dq;
  double g;
  int cont = c->p->density == SPHSTAB_DENSITY_CONTINUITY;
  const char *kn = sphstab_kernel_name(c->p->kernel);

  ox_rs(c->o, th == M_PI ? OX_PI : (long double)th, &rL, &sL, &dr, &ds, NULL);
  {
    /* The growth functions take s within its round-off bound as 0 (the
     * header's rule, shared with the searches): then the oracle's s is 0
     * too, after checking that the true s is indeed within that bound of
     * 0 (plus the library's own error in s). */
    double r, sv, b;
    if (sphstab_rs(c->s, th, &r, &sv) == SPHSTAB_OK &&
        sphstab_s_roundoff(c->s, th, &b) == SPHSTAB_OK && fabs(sv) <= b) {
      check_true(fabsl(sL) <= (long double)b + ds, "s = %Lg cleaned to 0 is within its bound %g",
                 sL, b);
      sL = 0;
      ds = 0;
    }
  }
  D = ox_roots(rL, sL, dt, lamL, muL);
  beta = 0.5L * (sL * dt * dt - rL * dt);
  X = fabsl(sL) * dt * dt + beta * beta;
  dq = dt * dt * ds * cabsl(lamL[0]) + dt * dr * cabsl(muL[0]);
  lnL = ox_lnmax(rL, sL, dt);
  if (cont && lnL < 0)
    lnL = 0; /* the neutral root */
  Emu = ox_root_shift(dq, D) + ox_root_shift(4 * OX_EPS * X, D) + 8 * OX_EPS * cabsl(muL[0]);
  if (!(Emu < 0.5L * cabsl(lamL[0]))) {
    n_rate_skipped++;
  } else {
    bound = Emu / (cabsl(lamL[0]) - Emu) + 8 * OX_EPS * fabsl(lnL);
    sphstab_growth_rate(c->s, th, &g);
    check_abs((double)((long double)g * dt), (double)lnL, (double)(2 * bound),
              "ln|lambda| = rate dt (%s theta %g)", kn, th);
    sphstab_growth_factor(c->s, th, &g);
    check_rel(g, (double)expl(lnL), (double)(2 * bound + 8 * OX_EPS), "growth factor (%s theta %g)",
              kn, th);
  }
  sdL = ox_semidiscrete(rL, sL);
  if (cont && sdL < 0)
    sdL = 0;
  sphstab_growth_semidiscrete(c->s, th, &g);
  bound = ox_root_shift(dr * fabsl(sdL) + ds + 4 * OX_EPS * (rL * rL / 4 + fabsl(sL)),
                        (rL * rL + 4 * sL) / 4) +
          8 * OX_EPS * fabsl(sdL);
  check_abs(g, (double)sdL, (double)(2 * bound), "semi-discrete rate (%s theta %g)", kn, th);
}
/* ---------------------------------------------------------------------- */

enum { MODE_FINITE, MODE_EIG, MODE_GROWTH };

/* One scene of the sweep, checked in the given mode. */
static void run_scene(const scene_spec *q, int mode, long *nscene, long *nrej)
{
  sphstab_params p;
  sphstab_scene *s;
  ox_scene *o;
  ctx c;
  double th[32], theta, rate, dtm, crit, d;
  sphstab_verdict v;
  size_t nth, i;
  int st, ok;
  long before = check_nfail_;

  s = make_scene(q, &p, &st);
  if (s == NULL) {
    /* The only documented rejection in this box: a uniform density outside
     * 1e-75..1e75 (none is expected: m/dx is within 1e-4..1e4). */
    (*nrej)++;
    check_int(st, SPHSTAB_EDOM, "rejection status");
    check_true(!(p.mass / p.dx > 1e-75 && p.mass / p.dx < 1e75),
               "only out-of-range densities rejected");
    if (check_nfail_ > before)
      print_spec(q);
    return;
  }
  (*nscene)++;
  o = (ox_scene *)malloc(sizeof *o);
  if (o == NULL || !ox_init(o, &p, (int)sphstab_scene_shells(s))) {
    check_true(0, "oracle plan");
    free(o);
    sphstab_scene_free(s);
    return;
  }
  c.s = s;
  c.p = &p;
  c.o = o;
  c.q = q;
  nth = thetas(th);

  if (mode == MODE_FINITE) {
    /* The documented rule j dx <= kappa h, exactly (j dx and kappa h are
     * exact in long double): the library's count may differ only by a shell
     * within a few ulp of the edge. */
    long double kh = (long double)sphstab_kernel_support(p.kernel) * (long double)p.h;
    int nex = 0, nl = (int)sphstab_scene_shells(s);
    while ((long double)(nex + 1) * (long double)p.dx <= kh)
      nex++;
    check_true(nex == nl || (abs(nex - nl) == 1 &&
                             fabsl((long double)(nex > nl ? nex : nl) * (long double)p.dx - kh) <=
                                 4 * OX_EPS * kh),
               "shells %d, j dx <= kappa h gives %d", nl, nex);
    /* Scalars and searches: OK and finite.  dt_max is +inf only when nothing
     * interacts (no shell inside the support): every dt is stable then. */
    d = sphstab_scene_density(s);
    check_true(isfinite(d) && d > 0 && isfinite(sphstab_scene_stress(s)) &&
                   isfinite(sphstab_scene_sound_speed(s)) && sphstab_scene_sound_speed(s) > 0,
               "scene scalars finite");
    ok = sphstab_criterion(s, &crit) == SPHSTAB_OK && isfinite(crit);
    check_true(ok, "criterion finite");
    ok = sphstab_stability(s, &v, &dtm) == SPHSTAB_OK && (int)v >= 0 && (int)v <= 2 && dtm >= 0 &&
         (isfinite(dtm) || sphstab_scene_shells(s) == 0);
    check_true(ok, "stability: status, verdict, dt_max (%g) finite", dtm);
    ok = sphstab_dt_max(s, &d) == SPHSTAB_OK && (d == dtm || (isinf(d) && isinf(dtm)));
    check_true(ok, "dt_max = stability's dt_max");
    ok = sphstab_max_growth(s, &theta, &rate) == SPHSTAB_OK && isfinite(theta) && isfinite(rate) &&
         theta >= 0 && theta <= M_PI && rate >= 0;
    check_true(ok, "max_growth finite (theta %g, rate %g)", theta, rate);
    for (i = 0; i < nth; i++)
      check_true(check_finite_at(&c, th[i]), "every function finite at theta %g", th[i]);
  } else if (mode == MODE_EIG) {
    for (i = 0; i < nth; i++)
      check_eig_at(&c, th[i]);
  } else {
    double best = 0;
    sphstab_criterion(s, &crit);
    sphstab_stability(s, &v, NULL);
    sphstab_max_growth(s, &theta, &rate);
    for (i = 0; i < nth; i++) {
      double g;
      check_growth_at(&c, th[i]);
      sphstab_growth_rate(s, th[i], &g);
      if (th[i] > 0 && g > best)
        best = g;
    }
    /* The search is a supremum over (0, pi]: no sampled rate above it (to
     * the resolution of its refinement, 1e-12 relative), and its own theta
     * reproduces its rate. */
    check_true(rate >= best * (1 - 1e-12), "max_growth %.17g >= sampled %.17g", rate, best);
    if (theta > 0) {
      double g;
      sphstab_growth_rate(s, theta, &g);
      check_true(g == rate, "rate at the search's theta %.17g = %.17g", g, rate);
    }
    /* Criterion: c_T T sum_odd W''_j from the oracle's shells (round-off:
     * the sum of n/2 terms and dT, as for s). */
    {
      long double cs = 0, ca = 0;
      int j;
      for (j = 1; j <= o->n; j += 2) {
        cs += o->w2[j];
        ca += fabsl(o->w2[j]);
      }
      check_abs(
          crit, (double)(o->cT * o->T * cs),
          (double)(4 * o->cT * (((long double)o->n + 16) * OX_EPS * fabsl(o->T) + o->dT) * ca),
          "criterion vs oracle");
      /* Verdict consistency: a criterion positive beyond the library's
       * zero tolerance (8 (n + 4) eps of the scale of s(pi), here with the
       * factor 2 for the oracle's own bound) means unstable; a stable
       * verdict means no sampled s is positive beyond its error bound. */
      if (o->cT * o->T * cs >
          16 * ((long double)o->n + 4) * OX_EPS * o->cT * fabsl(o->T) * ca + 4 * o->cT * o->dT * ca)
        check_int((int)v, SPHSTAB_UNSTABLE, "positive criterion: unstable");
      if (v == SPHSTAB_STABLE) {
        for (i = 0; i < nth; i++) {
          long double rL, sL, dr, ds;
          ox_rs(o, th[i] == M_PI ? OX_PI : (long double)th[i], &rL, &sL, &dr, &ds, NULL);
          check_true(sL <= ds, "stable verdict but s(%g) = %Lg > 0", th[i], sL);
        }
      }
    }
  }
  if (check_nfail_ > before)
    print_spec(q);
  free(o);
  sphstab_scene_free(s);
}

/* The whole sweep in one mode: NSCENE random scenes and the corners (a
 * tenth of each when quick). */
static void sweep(int mode, long *nscene, long *nrej)
{
  size_t i, combo;
  rng_state = 0x5eed5ca1ab1e2385ULL;
  for (i = 0; i < (size_t)(NSCENE / quick); i++) {
    scene_spec q = random_spec(i);
    run_scene(&q, mode, nscene, nrej);
  }
  for (combo = 0; combo < 96; combo += 5 * (size_t)quick)
    for (i = 0; i < NCORNER; i++) {
      scene_spec q = corner_spec(i, combo + i);
      run_scene(&q, mode, nscene, nrej);
    }
}

static void test_sweep_finite(void)
{
  long nscene = 0, nrej = 0;
  test_begin("stress: every analysis function OK and finite over the box (random scenes, corners)");
  sweep(MODE_FINITE, &nscene, &nrej);
  printf("  %ld scenes, %ld rejected\n", nscene, nrej);
  check_true(nscene > 2500 / quick, "scenes planned");
  test_end();
}

static void test_sweep_eig(void)
{
  long nscene = 0, nrej = 0;
  test_begin("stress: r, s and eigenvalues against the long-double oracle and LAPACKE");
  sweep(MODE_EIG, &nscene, &nrej);
  printf("  eigenvalues vs oracle: %ld far from double roots (1e-12), %ld near (polynomial); "
         "vs LAPACKE: %ld far, %ld near; 3x3 vs oracle: %ld far, %ld near\n",
         n_far_oracle, n_near_oracle, n_far_lapack, n_near_lapack, n_far3, n_near3);
  /* The relative test must carry the bulk of the sweep, or it proves little. */
  check_true(n_far_oracle > 4 * n_near_oracle, "2x2 mostly far from double roots");
  check_true(n_far_lapack > 10000 / quick && n_far3 > 1000 / quick,
             "LAPACKE and 3x3 far cases exercised");
  test_end();
}

static void test_sweep_growth(void)
{
  long nscene = 0, nrej = 0;
  test_begin(
      "stress: growth factor, rate, semi-discrete rate, search and criterion against the oracle");
  sweep(MODE_GROWTH, &nscene, &nrej);
  printf("  %ld rate checks skipped (root error bound above |lambda|/2)\n", n_rate_skipped);
  check_true(n_rate_skipped * 100 < nscene, "rate checks skipped rarely");
  test_end();
}

/* ---------------------------------------------------------------------- */
/* dt_max against the eigenvalues on both sides. */

/* min over theta of the dt limit 4 / (r + sqrt(r^2 - 4 s)) from the
 * library's r, s (tested above against the oracle), with s within its
 * round-off bound (sphstab_s_roundoff) taken as 0 as the header says
 * dt_max does, by a scan of M points
 * (M = 97 (n + 1), not commensurate with the library's grid of 32 (n + 1))
 * and golden-section refinement on the best scan interval to 1e-13 in theta.
 * Returns the minimum and its theta in *th. */
static long double dt_limit_at(const sphstab_scene *s, double th)
{
  double r, sv, b;
  sphstab_rs(s, th, &r, &sv);
  if (sphstab_s_roundoff(s, th, &b) == SPHSTAB_OK && fabs(sv) <= b)
    sv = 0.0;
  return ox_dt_limit((long double)r, (long double)sv);
}

static long double scan_dt_limit(const sphstab_scene *s, double *th_out)
{
  size_t n = sphstab_scene_shells(s), M = 97 * (n + 1), i, ib = M;
  long double best = HUGE_VALL, gr = 0.6180339887498948482L;
  double a, b, x1, x2;
  long double f1, f2;
  int it;
  for (i = 1; i <= M; i++) {
    long double v = dt_limit_at(s, i == M ? M_PI : M_PI * (double)i / (double)M);
    if (v < best) {
      best = v;
      ib = i;
    }
  }
  a = M_PI * (double)(ib - 1) / (double)M;
  b = ib == M ? M_PI : M_PI * (double)(ib + 1) / (double)M;
  x1 = b - (double)gr * (b - a);
  x2 = a + (double)gr * (b - a);
  f1 = dt_limit_at(s, x1);
  f2 = dt_limit_at(s, x2);
  for (it = 0; it < 80 && b - a > 1e-13; it++) {
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - (double)gr * (b - a);
      f1 = dt_limit_at(s, x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + (double)gr * (b - a);
      f2 = dt_limit_at(s, x2);
    }
  }
  *th_out = f1 < f2 ? x1 : x2;
  if ((f1 < f2 ? f1 : f2) < best)
    best = f1 < f2 ? f1 : f2;
  else
    *th_out = ib == M ? M_PI : M_PI * (double)ib / (double)M;
  return best;
}

/* Max over the scan and the critical theta of the growth factor and of
 * |lambda| from sphstab_eigenvalues (2x2 closed form; for the 3x3 only the
 * growth factor, which carries the neutral root exactly), at time step dt.
 * Where the library's s is positive (only in MARGINAL scenes, where s is 0
 * to round-off) it must be within the oracle's bound ds, and the growth it
 * allows, exp(ln|lambda_max|) at s = ds and r = 0 (the largest growth that
 * s <= ds permits), is returned in *fallow (1 where every s <= 0), and the
 * rate that 2 max ds permits in *rallow. */
static void max_modulus(sphstab_scene *s, sphstab_params *p, const ox_scene *o, double dt,
                        double th_c, double *fmax, double *emax, double *fallow, double *rallow)
{
  size_t n = sphstab_scene_shells(s), M = 97 * (n + 1), i;
  long double dsmax = 0;
  p->dt = dt;
  sphstab_scene_set_params(s, p);
  *fmax = 0;
  *emax = 0;
  *fallow = 1;
  for (i = 0; i <= M + 1; i++) {
    double th = i == M + 1 ? th_c : (i == M ? M_PI : M_PI * (double)i / (double)M), f, re[3], im[3];
    double r, sv;
    long double rL, sL, dr, ds;
    size_t k, ne;
    sphstab_growth_factor(s, th, &f);
    sphstab_rs(s, th, &r, &sv);
    ox_rs(o, th == M_PI ? OX_PI : (long double)th, &rL, &sL, &dr, &ds, NULL);
    if (ds > dsmax)
      dsmax = ds;
    if (sv > 0) {
      double fa = (double)expl(ox_lnmax(0, ds, (long double)dt)) * (1 + 4 * DBL_EPSILON);
      check_true(sv <= (double)ds, "s(%g) = %g > 0 beyond round-off %Lg", th, sv, ds);
      if (fa > *fallow)
        *fallow = fa;
    }
    if (f > *fmax)
      *fmax = f;
    sphstab_eigenvalues(s, th, re, im, &ne);
    for (k = 0; ne == 2 && k < ne; k++)
      if (hypot(re[k], im[k]) > *emax)
        *emax = hypot(re[k], im[k]);
  }
  *rallow = (double)(ox_lnmax(0, 2 * dsmax, (long double)dt) / (long double)dt);
}

/* Scenes of the random sequence with a STABLE verdict: dt_max equals the
 * scanned minimum of the dt limit (to 1e-9 relative: the scan's refinement
 * leaves (1e-13)^2 in theta, the library's Brent 1e-14, and r, s carry a few
 * eps), max |lambda| <= 1 at dt_max (1 - 1e-6) over the scan and at the
 * critical theta (exactly 1 for the growth factor: the closed form's
 * |lambda| - 1 is formed without cancellation and is <= 0 inside the Jury
 * region; 1 + 8 eps for |lambda| from re, im), and > 1 at dt_max (1 + 1e-6)
 * at the critical theta (|lambda| - 1 is then of order 1e-6, or 1e-3 where
 * two real roots meet at -1, far above round-off).  MARGINAL scenes get the
 * two sided check without the scan equality (their dt limit at a neutral
 * mode depends on how round-off is cleaned). */
#define DT_REL 1e-6
static void test_dt_max(void)
{
  long nstable = 0, nmarg = 0, nvisc = 0, ninv = 0, i;
  size_t d;
  long per_density[3] = {0, 0, 0};
  test_begin("stress: dt_max against the eigenvalues just below and just above it");
  rng_state = 0xd7ac0ffee2385ULL;
  for (i = 0; i < 4000 && nstable + nmarg < 240 / quick; i++) {
    scene_spec q = random_spec((size_t)i * 37); /* 37 is coprime with the 96 combinations */
    sphstab_params p;
    sphstab_verdict v;
    double dtm, th_c, fmax, emax, fallow, rallow, rate, th;
    long double scan;
    ox_scene *o;
    int st;
    long before = check_nfail_;
    sphstab_scene *s;
    q.eta = logu(0.6, 6.0); /* at least one shell, at most 18 (cost) */
    s = make_scene(&q, &p, &st);
    if (s == NULL || sphstab_stability(s, &v, &dtm) != SPHSTAB_OK || v == SPHSTAB_UNSTABLE ||
        !isfinite(dtm)) {
      sphstab_scene_free(s);
      continue;
    }
    o = (ox_scene *)malloc(sizeof *o);
    if (o == NULL || !ox_init(o, &p, (int)sphstab_scene_shells(s))) {
      check_true(0, "oracle plan");
      free(o);
      sphstab_scene_free(s);
      continue;
    }
    scan = scan_dt_limit(s, &th_c);
    if (v == SPHSTAB_STABLE) {
      nstable++;
      per_density[(int)p.density]++;
      check_true(dtm > 0, "dt_max > 0");
      check_rel(dtm, (double)scan, 1e-9, "dt_max = min over theta of the dt limit");
    } else {
      nmarg++;
    }
    if (p.alpha > 0)
      nvisc++;
    else if (v == SPHSTAB_STABLE)
      ninv++;
    max_modulus(s, &p, o, dtm * (1 - DT_REL), th_c, &fmax, &emax, &fallow, &rallow);
    if (v == SPHSTAB_STABLE)
      check_true(fallow == 1.0, "stable: no positive s");
    check_true(fmax <= fallow, "max growth factor %.17g <= %.17g below dt_max", fmax, fallow);
    check_true(emax <= fallow + 8 * DBL_EPSILON, "max |lambda| %.17g <= 1 below dt_max", emax);
    check_int(sphstab_max_growth(s, &th, &rate), SPHSTAB_OK, "max_growth below");
    check_true(v == SPHSTAB_STABLE ? rate == 0.0 : rate <= rallow,
               "max_growth rate %g = 0 (%g for marginal) below dt_max", rate, rallow);
    max_modulus(s, &p, o, dtm * (1 + DT_REL), th_c, &fmax, &emax, &fallow, &rallow);
    check_true(fmax > 1.0, "max growth factor %.17g > 1 above dt_max", fmax);
    if (p.density != SPHSTAB_DENSITY_CONTINUITY)
      check_true(emax > 1.0, "max |lambda| %.17g > 1 above dt_max", emax);
    check_int(sphstab_max_growth(s, &th, &rate), SPHSTAB_OK, "max_growth above");
    check_true(rate > 0.0, "max_growth rate %g > 0 above dt_max", rate);
    free(o);
    if (check_nfail_ > before)
      print_spec(&q);
    sphstab_scene_free(s);
  }
  printf("  %ld stable scenes (%ld %ld %ld by density, %ld inviscid), %ld marginal, %ld with "
         "viscosity\n",
         nstable, per_density[0], per_density[1], per_density[2], ninv, nmarg, nvisc);
  for (d = 0; d < 3; d++)
    check_true(per_density[d] >= 20 / quick, "stable scenes of density %zu", d);
  check_true(nvisc >= 50 / quick && ninv >= 20 / quick,
             "with viscosity (%ld) and stable without (%ld)", nvisc, ninv);
  test_end();
}

/* ---------------------------------------------------------------------- */
/* Growth rates across the marginal line. */

/* A one-parameter family of scenes: t is the strain, h/dx or dt c/dx. */
enum { PATH_STRAIN, PATH_ETA, PATH_DT };
typedef struct {
  sphstab_scene *s;
  sphstab_params p;
  int kind;
  double rho, dx_over_c, strain;
  long nsup;
} path;

/* max_growth at t, checked against a scan of 64 (n + 1) angles (the search
 * is a supremum: no scanned rate above it, to 1e-12 relative) and for being
 * finite and >= 0. */
static double path_rate(path *w, double t)
{
  double th, rate, best = 0;
  size_t i, M;
  int st;
  if (w->kind == PATH_STRAIN) {
    w->p.rho0 = w->rho * (1 - t);
  } else if (w->kind == PATH_ETA) {
    w->p.h = t * w->p.dx; /* a new geometry, then the strain on its density */
    sphstab_scene_set_params(w->s, &w->p);
    w->p.rho0 = sphstab_scene_density(w->s) * (1 - w->strain);
  } else {
    w->p.dt = t * w->dx_over_c;
  }
  st = sphstab_scene_set_params(w->s, &w->p);
  check_int(st, SPHSTAB_OK, "path re-plan at %g", t);
  check_int(sphstab_max_growth(w->s, &th, &rate), SPHSTAB_OK, "max_growth on the path");
  check_true(isfinite(rate) && rate >= 0, "rate %g finite and >= 0 at t = %.17g", rate, t);
  M = 64 * (sphstab_scene_shells(w->s) + 1);
  for (i = 1; i <= M; i++) {
    double g;
    sphstab_growth_rate(w->s, i == M ? M_PI : M_PI * (double)i / (double)M, &g);
    if (g > best)
      best = g;
  }
  check_true(rate >= best * (1 - 1e-12), "max_growth %.17g >= scan %.17g at t = %.17g", rate, best,
             t);
  w->nsup++;
  return rate;
}

/* Continuity of the rate over [a, b]: on a grid of N + 1 points find the
 * largest jump J0 between neighbours, then bisect that interval 32 times,
 * keeping the half with the larger jump.  A continuous rate (Hoelder-1/2 at
 * the marginal line, where it grows like sqrt(s) or, with viscosity, like s)
 * leaves a jump below 2^-16 J0 there; a discontinuity keeps its size.  The
 * test: final jump <= 0.01 J0 + 1e-9 max|rate| (the floor is the search's
 * own resolution; 0.01 allows a Hoelder exponent down to 1/4). */
static void check_path_continuous(path *w, double a, double b, int N, const char *what)
{
  double v[257] = {0.0}, vmax = 0, J0 = 0, lo, hi, flo, fhi;
  int i, j = 0, k;
  for (i = 0; i <= N; i++) {
    v[i] = path_rate(w, a + (b - a) * i / N);
    vmax = fmax(vmax, fabs(v[i]));
  }
  for (i = 0; i < N; i++)
    if (fabs(v[i + 1] - v[i]) > J0) {
      J0 = fabs(v[i + 1] - v[i]);
      j = i;
    }
  lo = a + (b - a) * j / N;
  hi = a + (b - a) * (j + 1) / N;
  flo = v[j];
  fhi = v[j + 1];
  for (k = 0; k < 32; k++) {
    double mid = 0.5 * (lo + hi), fm = path_rate(w, mid);
    if (fabs(fm - flo) >= fabs(fhi - fm)) {
      hi = mid;
      fhi = fm;
    } else {
      lo = mid;
      flo = fm;
    }
  }
  check_true(fabs(fhi - flo) <= 0.01 * J0 + 1e-9 * vmax,
             "%s: jump %.3g after bisection at t = %.17g (largest grid jump %.3g, max rate %.3g)",
             what, fabs(fhi - flo), lo, J0, vmax);
}

static void test_marginal(void)
{
  size_t nk = sphstab_kernel_count(), combo;
  long nsup = 0;
  test_begin("stress: growth rate continuous across the marginal line (strain, h/dx and dt paths)");
  /* Strain through 0 (T changes sign) for every kernel, form and density,
   * without and with viscosity. */
  for (combo = 0; combo < (size_t)12 * nk; combo += (size_t)quick) { /* 4 forms x 3 densities */
    path w;
    int st;
    char what[96];
    memset(&w, 0, sizeof w);
    sphstab_params_init(&w.p);
    w.p.kernel = sphstab_kernel_get(combo % nk);
    w.p.form = (sphstab_form)((combo / nk) % 4);
    w.p.density = densities[(combo / (4 * nk)) % 3];
    w.p.dx = 0.731;
    w.p.h = 1.37 * w.p.dx;
    w.p.mass = 1.37;
    w.p.bulk_modulus = 2.385;
    w.p.alpha = combo % 2 ? 0.4 : 0.0;
    w.p.epsilon = 0.01;
    w.s = sphstab_scene_alloc(&w.p, &st);
    w.rho = sphstab_scene_density(w.s);
    w.p.rho0 = w.rho;
    w.p.dt = 0.3 * w.p.dx / (sqrt(w.p.bulk_modulus * w.p.rho0) / w.rho);
    w.kind = PATH_STRAIN;
    w.strain = 0;
    w.nsup = 0;
    snprintf(what, sizeof what, "strain path %s form %d density %d alpha %g",
             sphstab_kernel_name(w.p.kernel), (int)w.p.form, (int)w.p.density, w.p.alpha);
    check_path_continuous(&w, -0.02, 0.02, 40, what);
    nsup += w.nsup;
    sphstab_scene_free(w.s);
  }
  /* h/dx through a zero of Sigma in tension (cubic, 1.5) and compression
   * (quartic, 2); dt through dt_max of compressed scenes. */
  {
    static const struct {
      const char *kernel;
      double a, b, strain, alpha;
      int kind;
    } v[] = {
        {"cubic", 1.40, 1.60, -0.02, 0.0, PATH_ETA},   {"cubic", 1.40, 1.60, -0.02, 0.5, PATH_ETA},
        {"quartic", 1.9, 2.1, 0.02, 0.0, PATH_ETA},    {"quartic", 1.9, 2.1, 0.02, 0.5, PATH_ETA},
        {"cubic", 0.9, 1.1, 0.02, 0.0, PATH_DT},       {"cubic", 0.9, 1.1, 0.02, 0.3, PATH_DT},
        {"wendland-c4", 0.9, 1.1, 0.03, 0.0, PATH_DT}, {"quintic", 0.9, 1.1, 0.01, 1e-6, PATH_DT},
    };
    size_t i;
    for (i = 0; i < sizeof v / sizeof v[0]; i++) {
      path w;
      int st;
      double dtm;
      char what[96];
      memset(&w, 0, sizeof w);
      sphstab_params_init(&w.p);
      w.p.kernel = sphstab_kernel_find(v[i].kernel);
      w.p.dx = 0.731;
      w.p.h = (v[i].kind == PATH_ETA ? v[i].a : 1.37) * w.p.dx;
      w.p.mass = 1.37;
      w.p.bulk_modulus = 2.385;
      w.p.alpha = v[i].alpha;
      w.s = sphstab_scene_alloc(&w.p, &st);
      w.rho = sphstab_scene_density(w.s);
      w.p.rho0 = w.rho * (1 - v[i].strain);
      w.dx_over_c = w.p.dx / (sqrt(w.p.bulk_modulus * w.p.rho0) / w.rho);
      w.p.dt = 0.3 * w.dx_over_c;
      sphstab_scene_set_params(w.s, &w.p);
      w.kind = v[i].kind;
      w.strain = v[i].strain;
      w.nsup = 0;
      if (v[i].kind == PATH_DT) {
        sphstab_dt_max(w.s, &dtm);
        w.dx_over_c = dtm; /* t in units of dt_max */
      }
      snprintf(what, sizeof what, "%s path %s strain %g alpha %g",
               v[i].kind == PATH_DT ? "dt" : "h/dx", v[i].kernel, v[i].strain, v[i].alpha);
      check_path_continuous(&w, v[i].a, v[i].b, 40, what);
      nsup += w.nsup;
      sphstab_scene_free(w.s);
    }
  }
  printf("  %ld path points, each max_growth against a scan\n", nsup);
  test_end();
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv);
  quick = tier == CHECK_FULL ? 1 : tier == CHECK_SUITE ? 2 : QUICK;
  test_sweep_finite();
  test_sweep_eig();
  test_sweep_growth();
  test_dt_max();
  test_marginal();
  return check_summary();
}
