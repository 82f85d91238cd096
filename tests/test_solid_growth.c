/* test_solid_growth.c: the integrator's elastic solid grows from its unstable eigenmodes (uniaxial tension; a flutter pair) at the amplification matrix's rate, and a stable prestressed scene is bounded at 0.999 dt_max and grows at 1.001 dt_max under every integrator. */
#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "jacobian.h"
#include "oracle_solid_step.h"

/*
 * The reference is the library's analysis where it covers the solid
 * (sphstab_amplification_k, sphstab_dt_max), else the independent
 * linearisation of tests/oracle_solid_step.h and, for dt_max, a bisection on
 * its spectral radius over the box's waves (then dt_max is the box's,
 * which the analysis' zone-wide value can only undercut).
 *
 * A start on an eigenvector v (complex for a pair) of the matrix at the
 * wave k (a real one from the analysis: sphstab_sim_set_eigenmode_k, the
 * library's start; otherwise set here): every field of the state (tests/jacobian.h's basis) set to
 * Re(v e^{ik.X}) (the quadrature fields, densities and stresses, to
 * Re(i v e^{ik.X})).  After n steps the state is Re(lambda^n v e^{ik.X}),
 * so the wave's projections (c, s) of every component satisfy
 * c^2 + s^2 = |lambda|^(2n) |v_j|^2: the norm y_n of the projections
 * grows by exactly |lambda| per step, for a real or a complex lambda (for
 * a wave that is not self-conjugate, where cos and sin are told apart;
 * the waves below are not).
 *
 * Growth: uniaxial tension sigma0 = s e_x e_x (s = 0.05 K, G = 0.3 K,
 * symmetric form, summation density, the leapfrog) on the square and the
 * hexagonal lattice with the cubic and the Wendland C2 kernel, h/dx 1.3:
 * the box's wave whose real leading eigenvalue is largest, from 1e-10 dx;
 * and on the hexagonal lattice (cubic) the wave of largest |lambda| among
 * those whose leading pair is complex (flutter: the stiffness is not
 * symmetric).  The run ends when the mode has grown by 1e4 (or after
 * 20000 steps), before the box's fastest wave can have grown from
 * round-off (1e-16 dx) to 1e-8 dx.  The fitted rate (sphstab_fit_growth
 * of y_n) equals ln|lambda|/dt to GROW_TOL = 1e-6 relative, the
 * tolerance of tests/test_scheme_growth.c: the round-off of the force sums
 * on a 1e-10 perturbation, averaged by the fit.
 *
 * dt_max: a stable prestressed scene (square lattice, cubic h/dx 1.2, G =
 * 0.3 K, the isotropic compression sigma0 = -0.02 K I, alpha = 1 so that
 * PEC and EPEC, which amplify every undamped oscillation, have a limit;
 * a uniaxial compression -0.02 K e_x e_x is marginal by the analysis, an
 * undamped mode as k -> 0, so PEC's and EPEC's dt_max is 0 there),
 * under each integrator: started on the leading eigenvector of the box's
 * limiting wave (not a neutral eigenvalue 1 of the stress), y_n stays within BOUND_TOL = 1e-9
 * relative of its start over NSTEP steps at 0.999 dt_max (|lambda| <= 1: round-off only) and grows
 * at 1.001 dt_max (|lambda| > 1), by the rate of the matrix at that dt to GROW_TOL.
 */

#define GROW_TOL 1e-6
/* The rate at 1.001 dt_max is 100 times slower (ln|lambda| about 1e-3 per
 * step): the same round-off of the fit is a 100 times larger part of it
 * (measured 7.7e-7), so 1e-5; a wrong dt limit changes the sign. */
#define SLOW_TOL 1e-5
#define BOUND_TOL 1e-9
#define NSTEP 2000
#define MAXSTEP 20000

/* The amplification matrix of p at theta: the analysis' (*ref 0) or the
 * oracle's (*ref 1); 0 on failure. */
static int matrix(const sphstab_params *p, const double *th, double *A, size_t *m, int *ref)
{
  int st, i;
  sphstab_scene *sc = sphstab_scene_alloc(p, &st);
  if (sc != NULL) {
    st = sphstab_amplification_k(sc, th, A, m);
    sphstab_scene_free(sc);
    *ref = 0;
    return st == SPHSTAB_OK;
  }
  {
    osl_scene o;
    long double tl[3], Al[OSL_MAX * OSL_MAX];
    if (st != SPHSTAB_ENOTSUP || !osl_init(&o, p))
      return 0;
    for (i = 0; i < p->dim; i++)
      tl[i] = (long double)th[i];
    *m = (size_t)osl_amplification(&o, tl, Al);
    for (i = 0; i < (int)(*m * *m); i++)
      A[i] = (double)Al[i];
    osl_free(&o);
    *ref = 1;
  }
  return 1;
}

/* The eigenvalue of largest modulus and its eigenvector (LAPACKE dgeev);
 * want 1: the real eigenvalue of largest modulus instead, 2: the complex
 * one, 3: the largest not within 1e-9 of 1 (not one of the stress's
 * neutral eigenvalues, which a start at a self-conjugate wave cannot
 * excite); 0 if there is none. */
static int leading(const double *A, size_t m, int want, double *lre, double *lim, double *vre,
                   double *vim)
{
  double a[JAC_MAX_ORDER * JAC_MAX_ORDER], re[JAC_MAX_ORDER], im[JAC_MAX_ORDER],
      vr[JAC_MAX_ORDER * JAC_MAX_ORDER];
  size_t i, b = m;
  memcpy(a, A, m * m * sizeof *a);
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', (lapack_int)m, a, (lapack_int)m, re, im, NULL, 1,
                    vr, (lapack_int)m) != 0)
    return 0;
  for (i = 0; i < m; i++) {
    if ((want == 1 && im[i] != 0.0) || (want == 2 && !(im[i] > 0.0)) ||
        (want == 3 && hypot(re[i] - 1.0, im[i]) < 1e-9))
      continue;
    if (im[i] < 0.0)
      continue; /* a pair's first member (Im > 0) holds its vector */
    if (b == m || hypot(re[i], im[i]) > hypot(re[b], im[b]) * (1 + 1e-12))
      b = i;
  }
  if (b == m)
    return 0;
  *lre = re[b];
  *lim = im[b];
  for (i = 0; i < m; i++) {
    vre[i] = vr[i * m + b];
    vim[i] = im[b] != 0 ? vr[i * m + b + 1] : 0.0;
  }
  return 1;
}

/* The state Re(amp v e^{ik.X}) on every field of the basis b (m slots). */
static int start(sphstab_sim *sim, const tc_case *cs, const jac_slot *b, size_t m,
                 const double *vre, const double *vim, double amp)
{
  size_t N = sphstab_sim_size(sim), d = (size_t)cs->p.dim, r, r1, i, a;
  double *X = (double *)malloc(N * (d + 6) * sizeof *X), *f = X + N * d, L[3];
  int st = sphstab_sim_set_state(sim, NULL, NULL);
  if (X == NULL)
    return SPHSTAB_ENOMEM;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (r = 0; st == SPHSTAB_OK && r < m; r = r1) {
    size_t nc = b[r].fd->ncomp[d];
    for (r1 = r; r1 < m && b[r1].fd == b[r].fd; r1++)
      ;
    sphstab_sim_get_field(sim, b[r].fd->f, f);
    for (i = 0; i < N; i++) {
      double ph = 0.0, c, s;
      for (a = 0; a < d; a++)
        ph += 2.0 * M_PI * (double)cs->nw[a] / L[a] * X[i * d + a];
      c = cos(ph);
      s = sin(ph);
      for (a = r; a < r1; a++) { /* Re(v e^{i ph}) or Re(i v e^{i ph}) */
        double x = b[a].fd->sin ? -vre[a] * s - vim[a] * c : vre[a] * c - vim[a] * s;
        f[i * nc + b[a].a] += amp * x;
      }
    }
    st = sphstab_sim_set_field(sim, b[r].fd->f, f);
  }
  free(X);
  return st;
}

/* y = the norm of the wave's projections of every slot, in their scales. */
static double wave_norm(const sphstab_sim *sim, const tc_case *cs, const jac_slot *b, size_t m)
{
  size_t r;
  double y = 0.0;
  for (r = 0; r < m; r++) {
    double e[6] = {0}, c, s;
    e[b[r].a] = 1.0;
    if (sphstab_sim_wave_amplitude(sim, cs->nw, e, b[r].fd->f, &c, &s) != SPHSTAB_OK)
      return (double)NAN;
    y += (c * c + s * s) / (b[r].scale * b[r].scale);
  }
  return sqrt(y);
}

/* The scene: lattice il of tc_lattices, kernel k, h/dx, G/K, total
 * prestress sig (3 x 3), alpha, integrator; summation, symmetric. */
static int solid_case(tc_case *cs, size_t il, const char *k, double hdx, double gk,
                      const double *sig, double alpha, sphstab_integrator integ)
{
  const tc_lattice *L = &tc_lattices[il];
  tc_scheme sc;
  double iso = (sig[0] + sig[4] + sig[8]) / 3.0, c2;
  int a, b;
  memset(&sc, 0, sizeof sc);
  sc.eos = SPHSTAB_EOS_LINEAR;
  sc.gamma = 7.0;
  sc.integrator = integ;
  if (tc_setup(cs, sphstab_kernel_find(k), L->dim, L->l, hdx, -iso / 2.385, alpha,
               SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, L->mult, &sc) != SPHSTAB_OK)
    return 0;
  cs->p.shear_modulus = gk * cs->p.bulk_modulus;
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      cs->p.deviatoric_prestress[a * 3 + b] =
          (a < L->dim && b < L->dim) || (L->dim == 2 && a == 2 && b == 2)
              ? sig[a * 3 + b] - (a == b ? iso : 0.0)
              : 0.0;
  c2 = cs->c * cs->c + 4.0 * cs->p.shear_modulus / (3.0 * cs->rho);
  cs->p.dt = 0.25 * cs->p.dx / sqrt(c2);
  return 1;
}

/* Every wave of the box once (k and -k the same real wave; not k = 0). */
static int next_wave(const tc_case *cs, long *nw, size_t *idx)
{
  long n = (long)cs->n * (cs->p.lattice == SPHSTAB_LATTICE_HEXAGONAL ? 2 : 1);
  for (; *idx < (size_t)(n * n); (*idx)++) {
    long k0 = (long)(*idx % (size_t)n), k1 = (long)(*idx / (size_t)n) - n / 2 + 1;
    if (k0 > n / 2 || (k0 == 0 && k1 <= 0) || (k0 == n / 2 && k1 < 0))
      continue;
    nw[0] = k0;
    nw[1] = k1;
    nw[2] = 0;
    (*idx)++;
    return 1;
  }
  return 0;
}

/* The box's largest |lambda| (want: 0 any, 1 real, 2 complex) and its
 * wave; *rmax the largest |lambda| of every wave. */
static double box_scan(tc_case *cs, const sphstab_sim *sim, int want, long *best, double *rmax,
                       int *ref)
{
  size_t idx = 0;
  long nw[3];
  double top = 0.0;
  *rmax = 0.0;
  while (next_wave(cs, nw, &idx)) {
    double th[3], A[JAC_MAX_ORDER * JAC_MAX_ORDER], lre, lim, vre[JAC_MAX_ORDER],
        vim[JAC_MAX_ORDER];
    size_t m;
    memcpy(cs->nw, nw, sizeof nw);
    tc_theta(cs, sim, th);
    if (!matrix(&cs->p, th, A, &m, ref))
      continue;
    if (leading(A, m, 0, &lre, &lim, vre, vim))
      *rmax = fmax(*rmax, hypot(lre, lim));
    if (leading(A, m, want, &lre, &lim, vre, vim) && hypot(lre, lim) > top) {
      top = hypot(lre, lim);
      memcpy(best, nw, sizeof nw);
    }
  }
  memcpy(cs->nw, best, 3 * sizeof *best);
  return top;
}

/* Run from the eigenvector of wave cs->nw (want as box_scan) at amplitude
 * 1e-10 for nsteps (0: until 1e4 growth); the fitted rate and, into
 * *lam, |lambda|; *ratio y_n / y_0. */
static int run_mode(const tc_case *cs, sphstab_sim *sim, int want, size_t nsteps, double *rate,
                    double *lam, double *ratio)
{
  jac_slot b[JAC_MAX_ORDER];
  double th[3], A[JAC_MAX_ORDER * JAC_MAX_ORDER], lre, lim, vre[JAC_MAX_ORDER], vim[JAC_MAX_ORDER],
      *y, un = 0.0;
  size_t m, mb = jac_basis(cs, b), i, n;
  int ref;
  sphstab_growth_fit fit;
  tc_theta(cs, sim, th);
  if (!matrix(&cs->p, th, A, &m, &ref) || m != mb || !leading(A, m, want, &lre, &lim, vre, vim))
    return 0;
  *lam = hypot(lre, lim);
  for (i = 0; i < m; i++)
    un += vre[i] * vre[i] + vim[i] * vim[i];
  if (nsteps == 0)
    nsteps = (size_t)fmin(log(1e4) / log(*lam) + 1.0, MAXSTEP);
  y = (double *)malloc((nsteps + 1) * sizeof *y);
  if (y == NULL)
    return 0;
  if (ref == 0 && want == 1) {
    /* The analysis covers the solid: the library's own start, every row of
     * the state (S included) from the eigenvector. */
    sphstab_scene *sc = sphstab_scene_alloc(&cs->p, NULL);
    int st = sphstab_sim_set_eigenmode_k(sim, sc, cs->nw, 1e-10 * cs->p.dx);
    sphstab_scene_free(sc);
    check_int(st, SPHSTAB_OK, "sphstab_sim_set_eigenmode_k");
    if (st != SPHSTAB_OK) {
      free(y);
      return 0;
    }
  } else if (start(sim, cs, b, m, vre, vim, 1e-10 * cs->p.dx / sqrt(un)) != SPHSTAB_OK) {
    free(y);
    return 0;
  }
  for (n = 0; n <= nsteps; n++) {
    y[n] = wave_norm(sim, cs, b, m);
    if (n < nsteps && sphstab_sim_step(sim, 1) != SPHSTAB_OK)
      break;
  }
  *ratio = y[nsteps] / y[0];
  *rate = sphstab_fit_growth(y, nsteps + 1, cs->p.dt, &fit) == SPHSTAB_OK ? fit.rate : (double)NAN;
  free(y);
  return n > nsteps;
}

static void test_growth(void)
{
  static const char *kern[2] = {"cubic", "wendland-c2"};
  double sig[9] = {0.05 * 2.385, 0, 0, 0, 0, 0, 0, 0, 0};
  size_t il, ik;
  test_begin(
      "growth from the solid's unstable eigenmodes (uniaxial tension; flutter) = the matrix's");
  for (il = 0; il < 2; il++)
    for (ik = 0; ik < 3; ik++) {
      tc_case cs;
      sphstab_sim *sim;
      long best[3] = {0, 0, 0};
      double top, rmax, rate = 0.0, lam = 1.0, ratio = 0.0, want;
      int ref = 0, flutter = ik == 2, ok;
      if (flutter && il == 0)
        continue; /* the flutter mode: on the hexagonal lattice */
      if (!solid_case(&cs, il, kern[flutter ? 0 : ik], 1.3, 0.3, sig, 0.0,
                      SPHSTAB_INTEGRATOR_LEAPFROG)) {
        check_true(0, "setup");
        continue;
      }
      sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, NULL);
      if (sim == NULL) {
        check_true(0, "sim");
        continue;
      }
      top = box_scan(&cs, sim, flutter ? 2 : 1, best, &rmax, &ref);
      check_true(top > 1.0 + 1e-6, "%s %s%s: a growing mode (|lambda| %.9g)", tc_lattices[il].name,
                 kern[ik % 2], flutter ? " flutter" : "", top);
      ok = top > 1.0 + 1e-6 && run_mode(&cs, sim, flutter ? 2 : 1, 0, &rate, &lam, &ratio);
      want = log(lam) / cs.p.dt;
      check_true(ok, "%s: the run", tc_lattices[il].name);
      if (ok) {
        /* Round-off seeds the box's fastest wave at 1e-16: it must stay
         * below 1e-8 of the start's 1e-10 scale over the run. */
        check_true(log(ratio) / log(lam) * log(rmax) < log(1e8), "%s: the fastest wave stays small",
                   tc_lattices[il].name);
        check_rel(rate, want, GROW_TOL, "%s %s%s wave (%ld, %ld) (%s): rate", tc_lattices[il].name,
                  flutter ? "cubic" : kern[ik], flutter ? " flutter" : "", best[0], best[1],
                  ref ? "oracle" : "analysis");
        printf(
            "  %s %s%s: wave (%ld, %ld) |lambda| %.9g, measured rate %.9g, predicted %.9g (%s)\n",
            tc_lattices[il].name, flutter ? "cubic" : kern[ik], flutter ? " flutter" : "", best[0],
            best[1], lam, rate, want, ref ? "oracle" : "analysis");
      }
      sphstab_sim_free(sim);
    }
  test_end();
}

/* dt_max: the analysis' (the zone's; then the box cs->n and the wave crit
 * nearest its limiting mode), else the box's by bisection on the oracle's
 * spectral radius over its waves (<= 1 + 1e-12; crit its limiting wave). */
static double dt_limit(tc_case *cs, const sphstab_sim *sim, long *crit)
{
  sphstab_scene *sc = sphstab_scene_alloc(&cs->p, NULL);
  double lo = 0.0, hi = cs->p.dt, rmax, dt0 = cs->p.dt;
  long best[3];
  int ref, i;
  if (sc != NULL) {
    /* The zone's limit, and a box that holds its limiting mode (the
     * fastest at 1.001 dt_max) to 0.005 in theta: the box of n cells whose
     * waves 2 pi j / n come nearest, n from the smallest box up to 64. */
    double dt = 0.0, th[3] = {0, 0, 0}, r, worst = HUGE_VAL;
    size_t n, a, d = (size_t)cs->p.dim, n0 = cs->n;
    sphstab_dt_max(sc, &dt);
    cs->p.dt = 1.001 * dt;
    sphstab_scene_set_params(sc, &cs->p);
    sphstab_max_growth_k(sc, th, &r);
    sphstab_scene_free(sc);
    for (n = n0; n <= 64 && worst > 0.005; n++) {
      double e = 0.0;
      long j[3] = {0, 0, 0};
      for (a = 0; a < d; a++) {
        j[a] = lround(th[a] * (double)n / (2.0 * M_PI));
        e = fmax(e, fabs(th[a] - 2.0 * M_PI * (double)j[a] / (double)n));
      }
      if (e < worst) {
        worst = e;
        cs->n = n;
        memcpy(crit, j, sizeof j);
      }
    }
    (void)sim;
    cs->p.dt = dt0;
    return dt;
  }
  cs->p.dt = hi;
  while (box_scan(cs, sim, 0, best, &rmax, &ref) <= 1.0 + 1e-12 && hi < 64 * dt0)
    cs->p.dt = hi *= 2.0;
  for (i = 0; i < 40; i++) {
    cs->p.dt = 0.5 * (lo + hi);
    if (box_scan(cs, sim, 0, best, &rmax, &ref) <= 1.0 + 1e-12)
      lo = cs->p.dt;
    else
      hi = cs->p.dt;
  }
  cs->p.dt = 1.0001 * hi;
  box_scan(cs, sim, 0, crit, &rmax, &ref);
  cs->p.dt = dt0;
  return lo;
}

static void test_dt_max(void)
{
  static const char *iname[4] = {"leapfrog", "KDK", "PEC", "EPEC"};
  double sig[9] = {-0.02 * 2.385, 0, 0, 0, -0.02 * 2.385, 0, 0, 0, -0.02 * 2.385};
  int integ;
  test_begin("a stable prestressed solid: bounded at 0.999 dt_max, growing at 1.001 dt_max (every "
             "integrator)");
  for (integ = 0; integ < 4; integ++) {
    tc_case cs;
    sphstab_sim *sim;
    long crit[3] = {0, 0, 0};
    double dtm, rate = 0.0, lam = 0.0, ratio = 0.0, f;
    int i;
    if (!solid_case(&cs, 0, "cubic", 1.2, 0.3, sig, 1.0, (sphstab_integrator)integ)) {
      check_true(0, "setup");
      continue;
    }
    sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, NULL);
    dtm = dt_limit(&cs, sim, crit); /* may choose another box (cs.n) */
    sphstab_sim_free(sim);
    check_true(dtm > 0.0, "%s: dt_max %g > 0", iname[integ], dtm);
    for (i = 0; i < 2 && dtm > 0.0; i++) {
      f = i ? 1.001 : 0.999;
      cs.p.dt = f * dtm;
      memcpy(cs.nw, crit, sizeof crit);
      sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, NULL);
      if (sim == NULL || !run_mode(&cs, sim, 3, NSTEP, &rate, &lam, &ratio)) {
        check_true(0, "%s: the run at %g dt_max", iname[integ], f);
        sphstab_sim_free(sim);
        continue;
      }
      printf("  %s: dt_max %.9g, at %.3f dt_max wave (%ld, %ld) of %zu cells, |lambda| %.12g, "
             "y_n/y_0 %.9g after %d steps\n",
             iname[integ], dtm, f, crit[0], crit[1], cs.n, lam, ratio, NSTEP);
      if (i == 0) {
        check_true(lam <= 1.0 + 1e-12, "%s: |lambda| <= 1 at 0.999 dt_max", iname[integ]);
        check_true(ratio <= 1.0 + BOUND_TOL, "%s: bounded at 0.999 dt_max (y_n/y_0 %.12g)",
                   iname[integ], ratio);
      } else {
        check_true(lam > 1.0 && ratio > 1.0, "%s: grows at 1.001 dt_max", iname[integ]);
        check_rel(rate, log(lam) / cs.p.dt, SLOW_TOL, "%s: the rate at 1.001 dt_max", iname[integ]);
      }
      sphstab_sim_free(sim);
    }
  }
  test_end();
}

/* The chain: a 1D solid (G = 0.3 K) in tension 0.05 K, cubic h/dx 1.3,
 * started by sphstab_sim_set_eigenmode (the 1D start, every row of the
 * state, S included, from sphstab_amplification's eigenvector) on the
 * growing mode k = 22 of 48 (theta = 11 pi / 12, where sin(theta j) does not
 * vanish, so the stress takes part): the position mode's growth (the
 * 1e-10 dx start grown by 1e4, sphstab_sim_record) at
 * sphstab_growth_rate to GROW_TOL. */
static void test_chain(void)
{
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_sim *sim;
  double rate = 0.0, theta = 2.0 * M_PI * 22.0 / 48.0, *a;
  sphstab_growth_fit fit;
  size_t n, done = 0;
  int st;
  test_begin("the chain's solid from sphstab_sim_set_eigenmode grows at sphstab_growth_rate");
  sphstab_params_init(&p);
  p.h = 1.3;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.shear_modulus = 0.3;
  p.rho0 = 1.0;
  sc = sphstab_scene_alloc(&p, &st);
  check_true(sc != NULL, "scene (%s)", sphstab_strerror(st));
  if (sc == NULL) {
    test_end();
    return;
  }
  /* 5% tension of the uniform density, dt = 0.25 dx / c_L. */
  p.rho0 = 1.05 * sphstab_scene_density(sc);
  p.dt = 0.25 / sqrt((p.rho0 / (sphstab_scene_density(sc) * sphstab_scene_density(sc))) +
                     4.0 * 0.3 / (3.0 * sphstab_scene_density(sc)));
  sphstab_scene_set_params(sc, &p);
  sphstab_growth_rate(sc, theta, &rate);
  check_true(rate > 0.01, "the mode grows (%g)", rate);
  sim = sphstab_sim_alloc(&p, 48, SPHSTAB_PERIODIC, &st);
  n = rate > 0.01 ? (size_t)(log(1e4) / (rate * p.dt)) + 1 : 8;
  a = (double *)malloc((n + 1) * sizeof *a);
  if (sim != NULL && a != NULL) {
    check_int(sphstab_sim_set_eigenmode(sim, sc, 22, 1e-10), SPHSTAB_OK, "set_eigenmode");
    check_int(sphstab_sim_record(sim, n, SPHSTAB_RECORD_MODE_POSITION, 22, a, &done), SPHSTAB_OK,
              "record");
    check_int(sphstab_fit_growth(a, n + 1, p.dt, &fit), SPHSTAB_OK, "fit");
    check_rel(fit.rate, rate, GROW_TOL, "the chain's solid: measured rate");
    printf("  chain: k = 22 of 48, measured %.9g, predicted %.9g\n", fit.rate, rate);
  } else {
    check_true(0, "sim (%s)", sphstab_strerror(st));
  }
  free(a);
  sphstab_sim_free(sim);
  sphstab_scene_free(sc);
  test_end();
}

int main(void)
{
  test_growth();
  test_chain();
  test_dt_max();
  return check_summary();
}
