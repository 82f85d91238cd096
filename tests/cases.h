/* cases.h: the case builder of the integrator suites: the scene of a case in any dimension and scheme, its box, the lattices' waves, and covering arrays of the case factors. */
#ifndef SPHSTAB_CASES_H
#define SPHSTAB_CASES_H

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "oracle_nd.h"
#include "sphstab.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * A case is a scene (sphstab_params), the box of n cells per side that the
 * integrator runs it on, a wave of that box and the scales of the uniform
 * state (its density rho and sound speed c).  The suites that hold the
 * integrator against the analysis (tests/test_nd_*.c, test_scheme_*.c,
 * test_sim_nd*.c) build their cases here; tests/jacobian.h measures a
 * case's one-step Jacobian.  The analysis suites (test_nd_analysis.c,
 * test_oracle_nd.c, test_remedies_nd.c) take the same scene at the
 * oracle's uniform density (tc_params).  The factors the suites vary (lattice, kernel,
 * form, density, h/dx, strain, viscosity, wave, scheme) are numbered
 * values; tc_pairs makes and checks covering arrays of them, so that a
 * suite can run every pair of values instead of their product.
 */

typedef struct {
  sphstab_params p;
  size_t n;   /* cells per side (particles in 1D) */
  long nw[3]; /* the wave, k_a = 2 pi nw[a] / box_a */
  double c;   /* sound speed of the uniform state */
  double rho; /* uniform density (the integrator's) */
} tc_case;

/* The scheme fields that a case sets beyond the plain scheme's (the
 * remedies, the EOS, the integrator; background_pressure in units of K,
 * as_dp in units of dx). */
typedef struct {
  double as_epsilon, as_epsilon_c, as_dp;
  int as_frozen;
  double xsph_epsilon;
  sphstab_eos eos;
  double gamma, background_pressure;
  sphstab_integrator integrator;
} tc_scheme;

/* ------------------------------------------------------------------------ */
/* Lattices and their waves                                                 */

/* Each lattice with its box multiple (hexagonal: 6, so that K = (4 pi/3,
 * 0)/dx is commensurate) and three waves on a box of n cells, as
 * tc_wave: a zone-boundary point where sin(k.x_j) = 0 on every shell
 * (t = 0: square X, hexagonal M, cubic X, BCC H, FCC X), a second symmetry
 * point (square M, hexagonal K, cubic M, BCC P, FCC W) and an oblique wave
 * (1, 2[, 3]). */
typedef struct {
  const char *name;
  sphstab_lattice l;
  int dim;
  size_t mult;
  const char *points[3];
} tc_lattice;

static const tc_lattice tc_lattices[] = {
    {"square", SPHSTAB_LATTICE_SQUARE, 2, 2, {"X", "M", "oblique"}},
    {"hexagonal", SPHSTAB_LATTICE_HEXAGONAL, 2, 6, {"M", "K", "oblique"}},
    {"cubic", SPHSTAB_LATTICE_CUBIC, 3, 2, {"X", "M", "oblique"}},
    {"bcc", SPHSTAB_LATTICE_BCC, 3, 2, {"H", "P", "oblique"}},
    {"fcc", SPHSTAB_LATTICE_FCC, 3, 2, {"X", "W", "oblique"}},
};
#define TC_NLAT (sizeof tc_lattices / sizeof tc_lattices[0])

/* Every lattice with its dimension, the chain first (the analysis suites
 * that run 1D, 2D and 3D alike). */
#define TC_NALL 6
static const struct {
  int dim;
  sphstab_lattice l;
} tc_all_lattices[TC_NALL] = {{1, SPHSTAB_LATTICE_CHAIN},     {2, SPHSTAB_LATTICE_SQUARE},
                              {2, SPHSTAB_LATTICE_HEXAGONAL}, {3, SPHSTAB_LATTICE_CUBIC},
                              {3, SPHSTAB_LATTICE_BCC},       {3, SPHSTAB_LATTICE_FCC}};

/* The spectral radius of the n x n row-major a (n <= SPHSTAB_MAX_ORDER)
 * by LAPACK's dgeev; NaN if it fails. */
static inline double tc_spectral_radius(const double *a, int n)
{
  double m[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], wr[SPHSTAB_MAX_ORDER], wi[SPHSTAB_MAX_ORDER],
      work[2048], best = 0.0;
  int i, j;
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++)
      m[j * n + i] = a[i * n + j];
  if (LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, m, n, wr, wi, NULL, 1, NULL, 1, work,
                         2048) != 0)
    return (double)NAN;
  for (i = 0; i < n; i++)
    best = fmax(best, hypot(wr[i], wi[i]));
  return best;
}

/* The wave iw (0, 1, 2) of lattice il on a box of n cells per side. */
static inline void tc_wave(size_t il, size_t iw, size_t n, long nw[3])
{
  long h = (long)n / 2, f = (long)n;
  long w[TC_NLAT][3][3] = {
      {{h, 0, 0}, {h, h, 0}, {1, 2, 0}},         /* square: (pi, 0), (pi, pi) */
      {{0, f, 0}, {2 * f / 3, 0, 0}, {1, 2, 0}}, /* hexagonal: (0, 2pi/sqrt3), (4pi/3, 0) */
      {{h, 0, 0}, {h, h, 0}, {1, 2, 3}},         /* cubic: (pi,0,0), (pi,pi,0) */
      {{f, 0, 0}, {h, h, h}, {1, 2, 3}},         /* BCC: 2pi/a (1,0,0), pi/a (1,1,1) */
      {{f, 0, 0}, {f, h, 0}, {1, 2, 3}},         /* FCC: 2pi/a (1,0,0), 2pi/a (1,1/2,0) */
  };
  nw[0] = w[il][iw][0];
  nw[1] = w[il][iw][1];
  nw[2] = w[il][iw][2];
}

/* ------------------------------------------------------------------------ */
/* The scene of a case                                                      */

/* The smallest even n (a multiple of `mult`) whose box holds the reach
 * kappa h + dx/4 in less than half of every edge (lib/lattice.h's cells:
 * square 1 x 1, hexagonal 1 x sqrt 3, cubic 1, BCC 2/sqrt 3, FCC sqrt 2). */
static inline size_t tc_cells(const sphstab_params *p, size_t mult)
{
  static const double minedge[SPHSTAB_LATTICE_COUNT] = {[SPHSTAB_LATTICE_CHAIN] = 1.0,
                                                        [SPHSTAB_LATTICE_SQUARE] = 1.0,
                                                        [SPHSTAB_LATTICE_HEXAGONAL] = 1.0,
                                                        [SPHSTAB_LATTICE_CUBIC] = 1.0,
                                                        [SPHSTAB_LATTICE_BCC] = 1.1547005383792515,
                                                        [SPHSTAB_LATTICE_FCC] = 1.4142135623730951};
  const sphstab_kernel *k = p->kernel ? p->kernel : sphstab_kernel_get(0);
  sphstab_lattice l = p->lattice != SPHSTAB_LATTICE_DEFAULT ? p->lattice
                      : p->dim == 1                         ? SPHSTAB_LATTICE_CHAIN
                      : p->dim == 2                         ? SPHSTAB_LATTICE_SQUARE
                                                            : SPHSTAB_LATTICE_CUBIC;
  double reach = sphstab_kernel_support(k) * p->h + 0.25 * p->dx;
  size_t n = mult;
  /* 1D: sphstab_sim_alloc's chain rule L > 2 (kappa h + dx/4) + dx. */
  double extra = l == SPHSTAB_LATTICE_CHAIN ? p->dx : 0.0;
  while (!(2.0 * reach + extra < (double)n * minedge[l] * p->dx))
    n += mult;
  return n;
}

/* The high-entropy base scene every suite starts from: dx 0.731, mass
 * 1.37, K 2.385, h = h_over_dx dx, epsilon 0.01 (the viscosity's; it
 * acts only with alpha > 0), rho0 = 1 and dt = 0.05 until the caller sets
 * the strain (tc_strain) and the time step. */
static inline void tc_base(sphstab_params *p, const sphstab_kernel *k, int dim, sphstab_lattice lat,
                           double h_over_dx, double alpha, sphstab_form f, sphstab_density d)
{
  sphstab_params_init(p);
  p->kernel = k;
  p->dim = dim;
  p->lattice = lat;
  p->dx = 0.731;
  p->h = h_over_dx * p->dx;
  p->mass = 1.37;
  p->bulk_modulus = 2.385;
  p->alpha = alpha;
  p->epsilon = 0.01;
  p->form = f;
  p->density = d;
  p->rho0 = 1.0;
  p->dt = 0.05;
}

/* The volume strain eta = 1 - rho0/rho at the uniform density rho
 * (negative: tension). */
static inline void tc_strain(sphstab_params *p, double rho, double strain)
{
  p->rho0 = rho * (1.0 - strain);
}

/* The analysis suites' scene: tc_base at the strain 1 - rho0/rho of the
 * oracle's uniform density (tests/oracle_nd.h, in long double; negative:
 * tension); dt 0.05. */
static inline sphstab_params tc_params(int dim, sphstab_lattice l, const sphstab_kernel *k,
                                       double h_over_dx, double strain, double alpha,
                                       sphstab_form f, sphstab_density d)
{
  sphstab_params p;
  ond_scene o;
  tc_base(&p, k, dim, l, h_over_dx, alpha, f, d);
  if (ond_init(&o, &p, OND_NLAT)) {
    p.rho0 = (double)(o.rho * (1 - (long double)strain));
    ond_free(&o);
  }
  return p;
}

/* A deterministic generator (64-bit LCG, Knuth's constants): uniform in
 * [0, 1). */
static inline double tc_random(unsigned long long *state)
{
  *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*state >> 11) * (1.0 / 9007199254740992.0);
}

/* The sound speed c = sqrt(-sigma'(rho)) of the EOS, formed here from the
 * definitions (docs/api.md), not by the library. */
static inline double tc_sound(const sphstab_params *p, double rho)
{
  double c2;
  switch (p->eos) {
  case SPHSTAB_EOS_TAIT:
    c2 = p->bulk_modulus / p->rho0 * pow(rho / p->rho0, p->gamma - 1.0);
    break;
  case SPHSTAB_EOS_POLYTROPE:
    c2 = p->gamma * p->bulk_modulus / p->rho0 * pow(rho / p->rho0, p->gamma - 1.0);
    break;
  default:
    c2 = p->bulk_modulus * p->rho0 / (rho * rho);
  }
  return sqrt(c2);
}

/* The uniform density of p as the integrator has it: the mean of the
 * summation density at rest, or the continuity state's mean (n cells). */
static inline int tc_uniform_density(const sphstab_params *p, size_t n, double *rho)
{
  long zero[3] = {0, 0, 0};
  double c = 0.0, s;
  int st;
  sphstab_sim *sim = sphstab_sim_alloc(p, n, SPHSTAB_PERIODIC, &st);
  if (sim == NULL)
    return st;
  if (p->density == SPHSTAB_DENSITY_CONTINUITY) {
    st = sphstab_sim_wave_amplitude(sim, zero, NULL, SPHSTAB_FIELD_DENSITY, &c, &s);
  } else {
    double *r = (double *)malloc(sphstab_sim_size(sim) * sizeof *r);
    size_t i;
    st = r ? sphstab_sim_get_density(sim, r) : SPHSTAB_ENOMEM;
    for (i = 0; r && i < sphstab_sim_size(sim); i++)
      c += r[i];
    c /= (double)sphstab_sim_size(sim);
    free(r);
  }
  sphstab_sim_free(sim);
  *rho = c;
  return st;
}

/* The case: tc_base's scene on the smallest box (tc_cells), at strain
 * `strain` of the integrator's own uniform density, with the scheme s.
 * s = NULL is the plain scheme (leapfrog, no remedy, linear EOS) with
 * dt = 0.3 dx / sqrt(K/rho0) and c = sqrt(K rho0)/rho; otherwise
 * dt = 0.3 dx / c with c the EOS's at rho (tc_sound).  (The two time
 * steps are the two suites' historical choices; both are well inside
 * every integrator's limit.) */
static inline int tc_setup(tc_case *cs, const sphstab_kernel *k, int dim, sphstab_lattice lat,
                           double h_over_dx, double strain, double alpha, sphstab_form f,
                           sphstab_density d, size_t mult, const tc_scheme *s)
{
  sphstab_params *p = &cs->p;
  int st;
  tc_base(p, k, dim, lat, h_over_dx, alpha, f, d);
  p->dt = 1.0;
  cs->n = tc_cells(p, mult);
  memset(cs->nw, 0, sizeof cs->nw);
  if ((st = tc_uniform_density(p, cs->n, &cs->rho)) != SPHSTAB_OK)
    return st;
  tc_strain(p, cs->rho, strain);
  if (s == NULL) {
    cs->c = sqrt(p->bulk_modulus * p->rho0) / cs->rho;
    p->dt = 0.3 * p->dx / sqrt(p->bulk_modulus / p->rho0);
    return SPHSTAB_OK;
  }
  p->as_epsilon = s->as_epsilon;
  p->as_epsilon_c = s->as_epsilon_c;
  p->as_n = 4.0;
  p->as_dp = s->as_dp * p->dx;
  p->as_frozen = s->as_frozen;
  p->xsph_epsilon = s->xsph_epsilon;
  p->eos = s->eos;
  p->gamma = s->gamma;
  p->background_pressure = s->background_pressure * p->bulk_modulus;
  p->integrator = s->integrator;
  cs->c = tc_sound(p, cs->rho);
  p->dt = 0.3 * p->dx / cs->c;
  return SPHSTAB_OK;
}

/* theta_a = k_a dx of the case's wave. */
static inline void tc_theta(const tc_case *cs, const sphstab_sim *sim, double *theta)
{
  double L[3];
  size_t a;
  sphstab_sim_box(sim, L);
  for (a = 0; a < (size_t)cs->p.dim; a++)
    theta[a] = 2.0 * M_PI * (double)cs->nw[a] * cs->p.dx / L[a];
}

/* 1 if some site sits exactly (to 1e-12) on the support edge kappa h as
 * seen from site 0 (minimum image): there the response of that pair is not
 * linear (W, W' or W'' jump; the projection averages the two sides, as the
 * analysis does, but the rest of the response leaks into other waves). */
static inline int tc_on_edge(const sphstab_sim *sim, const tc_case *cs)
{
  size_t d = (size_t)cs->p.dim, N = sphstab_sim_size(sim), i, a;
  double L[3], kh = sphstab_kernel_support(cs->p.kernel) * cs->p.h, *X;
  int edge = 0;
  X = (double *)malloc(N * d * sizeof *X);
  if (X == NULL)
    return 1;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (i = 1; i < N && !edge; i++) {
    double r2 = 0.0;
    for (a = 0; a < d; a++) {
      double x = X[i * d + a] - X[a];
      x -= L[a] * nearbyint(x / L[a]);
      r2 += x * x;
    }
    edge = fabs(sqrt(r2) - kh) <= 1e-12 * kh;
  }
  free(X);
  return edge;
}

/* ------------------------------------------------------------------------ */
/* What the growth suites need of the analysis                              */

/* The eigenvalue of largest modulus of A (m x m, m <= SPHSTAB_MAX_ORDER)
 * and its eigenvector (real and imaginary parts), by LAPACKE's dgeev; 0 if
 * it fails.  For the growth tests' starting states. */
static inline int tc_leading(const double *A, size_t m, double *lre, double *lim, double *vre,
                             double *vim)
{
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER],
      vr[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
  size_t i, b = 0;
  if (m > SPHSTAB_MAX_ORDER)
    return 0;
  memcpy(a, A, m * m * sizeof *a);
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', (lapack_int)m, a, (lapack_int)m, re, im, NULL, 1,
                    vr, (lapack_int)m) != 0)
    return 0;
  for (i = 1; i < m; i++)
    if (hypot(re[i], im[i]) > hypot(re[b], im[b]) * (1 + 1e-12))
      b = i;
  if (im[b] < 0 && b > 0)
    b--; /* the pair's first member holds (Re, Im) in columns b, b + 1 */
  *lre = re[b];
  *lim = im[b];
  for (i = 0; i < m; i++) {
    vre[i] = vr[i * m + b];
    vim[i] = im[b] != 0 ? vr[i * m + b + 1] : 0.0;
  }
  return 1;
}

/* The fastest growth rate of sc over every wave of cs's box: k = 2 pi n /
 * L with |n_a| up to the box's sites per axis in 2D/3D (the whole zone),
 * n = 0..N/2 on a chain of N (the rest are the same modes by symmetry);
 * HUGE_VAL if the box cannot be built. */
static inline double tc_box_max_rate(const tc_case *cs, sphstab_scene *sc)
{
  sphstab_sim *sim = sphstab_sim_alloc(&cs->p, cs->n, SPHSTAB_PERIODIC, NULL);
  double L[3] = {1, 1, 1}, best = 0.0;
  long nmax[3] = {0, 0, 0}, n[3];
  int a, d = cs->p.dim;
  if (sim == NULL)
    return HUGE_VAL;
  sphstab_sim_box(sim, L);
  sphstab_sim_free(sim);
  for (a = 0; a < d; a++)
    nmax[a] = d == 1 ? (long)cs->n / 2 : (long)(L[a] / cs->p.dx) + 1;
  for (n[0] = d == 1 ? 0 : -nmax[0]; n[0] <= nmax[0]; n[0]++)
    for (n[1] = -nmax[1]; n[1] <= nmax[1]; n[1]++)
      for (n[2] = -nmax[2]; n[2] <= nmax[2]; n[2]++) {
        double th[3], g;
        for (a = 0; a < d; a++)
          th[a] = 2.0 * M_PI * (double)n[a] * cs->p.dx / L[a];
        if (sphstab_growth_rate_k(sc, th, &g) == SPHSTAB_OK && g > best)
          best = g;
      }
  return best;
}

/* The position projection on the case's wave along e, recorded before the
 * first step and after each of up to nsteps steps into rec, until the
 * mode has decayed: the run stops at the first sample n >= 2 with
 * |rec[n - 1]|, |rec[n]| <= 1e-2 |rec[0]| (below that the round-off of the
 * force sums, 1e-16 dx a step, is more than 1e-6 of the samples and no
 * recurrence fit can use them).  Returns n (nsteps if never), the samples
 * rec[0..n] that a recurrence fit of the decaying pair takes. */
static inline size_t tc_record_decay(sphstab_sim *sim, const tc_case *cs, const double *e,
                                     size_t nsteps, double *rec)
{
  size_t i;
  double c, s;
  for (i = 0; i <= nsteps; i++) {
    if (i > 0)
      sphstab_sim_step(sim, 1);
    sphstab_sim_wave_amplitude(sim, cs->nw, e, SPHSTAB_FIELD_POSITION, &c, &s);
    rec[i] = c;
    if (i >= 2 && fmax(fabs(rec[i]), fabs(rec[i - 1])) <= 1e-2 * fabs(rec[0]))
      return i;
  }
  return nsteps;
}

/* A stable mode against the analysis: the run of tc_record_decay from the
 * state sim holds, and the recurrence fit a_{n+1} = 2B a_n - C a_{n-1} of
 * its samples (sphstab_fit_recurrence) gives |lambda| (sqrt C for a
 * complex pair), which must be at most 1 + 1e-9 and equal the analysis'
 * lmod to 1e-6: the samples carry the round-off of the force sums, about
 * 1e-16 dx per step, on a wave of 1e-10 dx decaying to 1e-12 dx, 1e-6
 * relative at the start, which bounds what a fit of C can resolve
 * (measured: up to 1.8e-7 in 3D).  Prints the measured |lambda| - 1. */
static inline void tc_check_decay(sphstab_sim *sim, const tc_case *cs, const double *e,
                                  size_t nsteps, double lmod, const char *what)
{
  double *rec = (double *)malloc((nsteps + 1) * sizeof *rec), twoB, C, disc, lmax;
  size_t last;
  if (rec == NULL) {
    check_true(0, "%s: no memory for %zu samples", what, nsteps + 1);
    return;
  }
  last = tc_record_decay(sim, cs, e, nsteps, rec);
  check_int(sphstab_fit_recurrence(rec, 0, last, &twoB, &C), SPHSTAB_OK, "recurrence");
  disc = twoB * twoB / 4 - C;
  lmax = disc < 0 ? sqrt(C) : fabs(twoB) / 2 + sqrt(disc);
  check_true(lmax <= 1 + 1e-9, "%s: measured |lambda| %.12g", what, lmax);
  check_abs(lmax, lmod, 1e-6, "%s: |lambda| as the analysis", what);
  printf("  %s: measured |lambda| - 1 = %.3g (analysis %.3g) over %zu steps\n", what, lmax - 1,
         lmod - 1, last);
  free(rec);
}

/* ------------------------------------------------------------------------ */
/* Covering arrays of case factors                                          */

/*
 * A suite's factors are numbered 0..nf-1, factor f taking the values
 * 0..nv[f]-1.  tc_pairs records which pairs of values of two factors the
 * rows run (tc_pairs_add) and checks that every pair ran (tc_pairs_check),
 * so a tier that promises pairwise coverage proves it.  tc_pairs_next
 * builds such rows greedily: each new row starts from the first pair not
 * yet run and gives every other factor the value that adds the most new
 * pairs (ties: the value of least cost(row, set) when the caller gives a
 * cost, else the lowest), never a pair marked excluded (tc_pairs_exclude:
 * a combination that cannot run, which then needs no row).  The rows are
 * a deterministic function of the factors, the exclusions and the cost;
 * their number is near the product of the two largest nv.
 */

#define TC_MAXF 10
#define TC_MAXV 8

typedef struct {
  size_t nf, nv[TC_MAXF];
  /* seen[f][g][a][b] (f < g): rows that ran value a of f with value b of
   * g; excluded pairs are marked with (size_t)-1. */
  size_t seen[TC_MAXF][TC_MAXF][TC_MAXV][TC_MAXV];
} tc_pairs;

#define TC_EXCLUDED ((size_t)-1)

static inline void tc_pairs_init(tc_pairs *t, size_t nf, const size_t *nv)
{
  size_t f;
  memset(t, 0, sizeof *t);
  t->nf = nf;
  for (f = 0; f < nf; f++)
    t->nv[f] = nv[f];
}

/* The pair (value a of factor f, value b of factor g) cannot run. */
static inline void tc_pairs_exclude(tc_pairs *t, size_t f, size_t a, size_t g, size_t b)
{
  if (f < g)
    t->seen[f][g][a][b] = TC_EXCLUDED;
  else
    t->seen[g][f][b][a] = TC_EXCLUDED;
}

static inline size_t *tc_pair_(tc_pairs *t, size_t f, size_t a, size_t g, size_t b)
{
  return f < g ? &t->seen[f][g][a][b] : &t->seen[g][f][b][a];
}

/* Record a row that ran. */
static inline void tc_pairs_add(tc_pairs *t, const size_t *row)
{
  size_t f, g;
  for (f = 0; f < t->nf; f++)
    for (g = f + 1; g < t->nf; g++)
      if (t->seen[f][g][row[f]][row[g]] != TC_EXCLUDED)
        t->seen[f][g][row[f]][row[g]]++;
}

/* The first pair (value a of f, value b of g, f < g) that has not run and
 * is not excluded, in the order of the factors and values; 0 if none. */
static inline int tc_pairs_first_(const tc_pairs *t, size_t *f, size_t *a, size_t *g, size_t *b)
{
  for (*f = 0; *f < t->nf; (*f)++)
    for (*g = *f + 1; *g < t->nf; (*g)++)
      for (*a = 0; *a < t->nv[*f]; (*a)++)
        for (*b = 0; *b < t->nv[*g]; (*b)++)
          if (t->seen[*f][*g][*a][*b] == 0)
            return 1;
  return 0;
}

/* The next row of the greedy covering array into row; 0 when every pair
 * not excluded has run (rows are added with tc_pairs_add as they run). */
static inline int tc_pairs_next(tc_pairs *t, size_t *row,
                                double (*cost)(const size_t *row, const int *set))
{
  size_t f, g, a, b;
  int set[TC_MAXF] = {0};
  if (!tc_pairs_first_(t, &f, &a, &g, &b))
    return 0;
  row[f] = a;
  row[g] = b;
  set[f] = set[g] = 1;
  for (f = 0; f < t->nf; f++) {
    size_t v, best = 0, bestgain = 0, gain, h;
    double bestcost = HUGE_VAL;
    int any = 0;
    if (set[f])
      continue;
    for (v = 0; v < t->nv[f]; v++) {
      int ok = 1;
      double c = 0.0;
      gain = 0;
      for (h = 0; h < t->nf && ok; h++) {
        size_t s;
        if (!set[h])
          continue;
        s = *tc_pair_(t, f, v, h, row[h]);
        ok = s != TC_EXCLUDED;
        gain += s == 0;
      }
      if (!ok)
        continue;
      if (cost) {
        row[f] = v;
        set[f] = 1;
        c = cost(row, set);
        set[f] = 0;
      }
      if (!any || gain > bestgain || (gain == bestgain && c < bestcost)) {
        any = 1;
        best = v;
        bestgain = gain;
        bestcost = c;
      }
    }
    if (!any)
      return 0; /* every value excluded with the row so far: no row */
    row[f] = best;
    set[f] = 1;
  }
  return 1;
}

/* Every pair of values of two factors that is not excluded ran: one check
 * (check.h) per pair, named with the factors' names and prefixed by part. */
static inline void tc_pairs_check(const tc_pairs *t, const char *part, const char *const *names)
{
  size_t f, g, a, b;
  for (f = 0; f < t->nf; f++)
    for (g = f + 1; g < t->nf; g++)
      for (a = 0; a < t->nv[f]; a++)
        for (b = 0; b < t->nv[g]; b++)
          if (t->seen[f][g][a][b] != TC_EXCLUDED)
            check_true(t->seen[f][g][a][b] > 0, "%s: %s %zu with %s %zu ran (%zu times)", part,
                       names[f], a, names[g], b, t->seen[f][g][a][b]);
}

#endif
