/* test_scheme_growth.c: measured growth of eigenmodes = sphstab_growth_rate(_k) for every integrator with the remedies, EOS and integrators; stable modes |lambda| <= 1 + 1e-9. */
#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "jacobian.h"

/*
 * The growth test per integrator: for each integrator (leapfrog,
 * KDK, PEC) and each scheme class (plain; per-particle artificial stress
 * with viscosity; frozen artificial stress with XSPH; the Tait EOS with a
 * background pressure and XSPH), in 1D and on a 2D and a 3D lattice, an
 * unstable case is found by a scan of scenes in tension (the analysis says
 * which waves grow: a real leading eigenvalue of sphstab_amplification_k
 * above 1 + 1e-6); it starts from sphstab_sim_set_eigenmode(_k) at
 * 1e-10 dx (every component of the scheme's state from the eigenvector),
 * runs until the mode has grown by 1e4, and the position projection fitted
 * by sphstab_fit_growth matches sphstab_growth_rate(_k) to GROW_TOL = 1e-6
 * relative (the tolerance of tests/test_sim.c and test_nd_growth.c: the
 * round-off of the force sums on a 1e-10 perturbation, averaged by the
 * fit).  Round-off seeds every wave of the box at about 1e-16 dx; the run
 * stops before the box's fastest wave (rate r_f, over every wave of the
 * box) can reach 1e-8 dx: t <= ln(1e8) / r_f (tests/test_nd_growth.c says
 * why).
 *
 * "s > 0 grows for every dt under every integrator": one scene in tension
 * whose 2 dx mode grows (cubic, h/dx 1.3, strain -0.05) runs under each
 * integrator at c dt / dx = 0.05, 0.3 and 0.8; each measured rate is
 * positive and equals the analysis' to GROW_TOL.
 *
 * Stable modes: per integrator a scene in compression with viscosity whose
 * leading eigenvalue at the wave is a complex pair inside the unit circle;
 * started on the real part of its eigenvector (set here with
 * sphstab_sim_set_field, every component of the state), the position
 * projection obeys a_{n+1} = 2 Re(lambda) a_n - |lambda|^2 a_{n-1} (only
 * that pair is excited), so the recurrence fit gives |lambda| <= 1 + 1e-9
 * and equal to the analysis' within 1e-6 (test_nd_growth.c's tolerances
 * and reasons).
 *
 * Tiers (the scans of one class on one lattice cost from 0.01 s to 56 s:
 * the FCC scan of the per-particle artificial stress with viscosity finds
 * its case late, after many 3D scenes whose every wave tc_box_max_rate
 * evaluates):
 *   (none)      make test: for each integrator every class on the chain
 *               and the square lattice, on FCC one class (fcc_class: a
 *               different one per integrator), every dt and the stable
 *               mode; about 7 s.
 *   SPHSTAB_TEST_QUICK=1 (make test SANITIZE=1): the same with the plain
 *               class on FCC; 11 s under the sanitizers.
 *   --full      (make test-simschemes) every class on FCC too; 214 s.
 * SCH_DEFAULTS=1 (or --defaults): the leapfrog's plain class only.
 */

#define GROW_TOL 1e-6

static int defaults_only;

static const char *kernels[] = {"cubic", "quartic", "wendland-c2", "quintic"};
static const double hs[] = {1.3, 1.7, 2.2};

/* The scheme classes. */
static tc_scheme scheme_class(size_t cls, sphstab_integrator integ)
{
  tc_scheme s;
  memset(&s, 0, sizeof s);
  s.gamma = 7.0;
  s.eos = SPHSTAB_EOS_LINEAR;
  s.integrator = integ;
  if (cls == 1) {
    s.as_epsilon = 0.3;
    s.as_epsilon_c = 0.15;
  } else if (cls == 2) {
    s.as_epsilon = 0.2;
    s.as_frozen = 1;
    s.xsph_epsilon = 0.5;
  } else if (cls == 3) {
    s.eos = SPHSTAB_EOS_TAIT;
    s.background_pressure = 0.005;
    s.xsph_epsilon = 0.3;
  }
  return s;
}

static const char *class_name[] = {"plain", "particle AS + viscosity", "frozen AS + XSPH",
                                   "Tait P_b + XSPH"};
static const char *integ_name[] = {"leapfrog", "KDK", "PEC"};

/* The projection of the positions on the wave along e. */
static double projection(const sphstab_sim *sim, const tc_case *cs, const double *e)
{
  double c = 0.0, s = 0.0;
  sphstab_sim_wave_amplitude(sim, cs->nw, e, SPHSTAB_FIELD_POSITION, &c, &s);
  return c;
}

/* Run an unstable case from the library's eigenmode start; *rate the
 * measured rate (0 if it could not run). */
static void grow(const tc_case *cs, sphstab_scene *sc, size_t nsteps, const char *what)
{
  sphstab_sim *sim = sphstab_sim_alloc(&cs->p, cs->n, SPHSTAB_PERIODIC, NULL);
  double th[3], want = 0.0, *a, e[3] = {0, 0, 0}, un = 0.0;
  size_t i, d = (size_t)cs->p.dim, b;
  sphstab_growth_fit fit;
  int st;
  tc_theta(cs, sim, th);
  check_int(sphstab_growth_rate_k(sc, th, &want), SPHSTAB_OK, "growth_rate_k");
  if (d == 1)
    st = sphstab_sim_set_eigenmode(sim, sc, (size_t)cs->nw[0], 1e-10 * cs->p.dx);
  else
    st = sphstab_sim_set_eigenmode_k(sim, sc, cs->nw, 1e-10 * cs->p.dx);
  check_int(st, SPHSTAB_OK, "%s: eigenmode start", what);
  /* The eigenvector's position direction, read back from the start. */
  for (b = 0; b < d; b++) {
    double eb[3] = {0, 0, 0}, c, s;
    eb[b] = 1.0;
    sphstab_sim_wave_amplitude(sim, cs->nw, eb, SPHSTAB_FIELD_POSITION, &c, &s);
    e[b] = c;
    un += c * c;
  }
  for (b = 0; b < d; b++)
    e[b] /= sqrt(un);
  check_rel(sqrt(un), 1e-10 * cs->p.dx, 1e-12, "%s: the start's position amplitude", what);
  a = (double *)malloc((nsteps + 1) * sizeof *a);
  for (i = 0; i <= nsteps; i++) {
    if (i > 0 && (st = sphstab_sim_step(sim, 1)) != SPHSTAB_OK)
      break;
    a[i] = projection(sim, cs, e);
  }
  check_int(st, SPHSTAB_OK, "%s: steps", what);
  check_int(sphstab_fit_growth(a, i, cs->p.dt, &fit), SPHSTAB_OK, "%s: fit", what);
  check_true(want > 0.0, "%s: the mode grows", what);
  check_rel(fit.rate, want, GROW_TOL, "%s: %zu particles, wave (%ld, %ld, %ld), %zu steps", what,
            sphstab_sim_size(sim), cs->nw[0], cs->nw[1], cs->nw[2], nsteps);
  printf("  %s: rate %.10g, predicted %.10g (rel %.2g), %zu steps\n", what, fit.rate, want,
         fabs(fit.rate / want - 1), nsteps);
  free(a);
  sphstab_sim_free(sim);
}

/* The wave iw of a scan (1D: 3, 6, ..., 21 of 48 and the 2 dx wave). */
static void scan_wave(const tc_case *base, int il, size_t iw, long nw[3])
{
  static const long extra[4][3] = {{1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {1, 1, 1}};
  if (il < 0) {
    nw[0] = iw < 7 ? (long)(iw + 1) * 3 : (long)base->n / 2;
    nw[1] = nw[2] = 0;
  } else if (iw < 3) {
    tc_wave((size_t)il, iw, base->n, nw);
  } else {
    memcpy(nw, extra[iw % 4], 3 * sizeof *nw);
  }
  if (il >= 0 && tc_lattices[il].dim < 3)
    nw[2] = 0;
}

/* Scan scenes of class cls under integrator integ on lattice il (< 0: the
 * chain) for an unstable real eigenmode; run the first found. */
static void scan_unstable(int il, size_t cls, sphstab_integrator integ)
{
  static const sphstab_form fs[] = {SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
  static const double strains[] = {-0.05, -0.1, -0.3};
  const tc_lattice *L = il >= 0 ? &tc_lattices[il] : NULL;
  tc_scheme s = scheme_class(cls, integ);
  size_t ik, ih, f, iw, is;
  char what[200];
  for (is = 0; is < 3; is++)
    for (ik = 0; ik < 4; ik++)
      for (ih = 0; ih < 3; ih++)
        for (f = 0; f < 3; f++)
          for (iw = 0; iw < 8; iw++) {
            tc_case cs;
            sphstab_scene *sc;
            sphstab_sim *sim;
            double th[3], A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], lre, lim, vre[SPHSTAB_MAX_ORDER], vim[SPHSTAB_MAX_ORDER], g, tmax;
            size_t m = 0, nsteps;
            int dens = (int)((ik + ih) % 2) ? SPHSTAB_DENSITY_CONTINUITY : SPHSTAB_DENSITY_SUMMATION;
            if (tc_setup(&cs, sphstab_kernel_find(kernels[ik]), L ? L->dim : 1,
                         L ? L->l : SPHSTAB_LATTICE_CHAIN, hs[ih], strains[is], cls == 1 ? 0.5 : 0.0,
                         fs[f], (sphstab_density)dens, L ? L->mult : 1, &s) != SPHSTAB_OK)
              continue;
            if (L == NULL && cs.n < 48)
              cs.n = 48;
            scan_wave(&cs, il, iw, cs.nw);
            sc = sphstab_scene_alloc(&cs.p, NULL);
            sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, NULL);
            if (sc == NULL || sim == NULL) {
              sphstab_scene_free(sc);
              sphstab_sim_free(sim);
              continue;
            }
            tc_theta(&cs, sim, th);
            sphstab_sim_free(sim);
            if (sphstab_amplification_k(sc, th, A, &m) != SPHSTAB_OK ||
                !tc_leading(A, m, &lre, &lim, vre, vim) || lim != 0 || !(lre > 1 + 1e-6) ||
                sphstab_growth_rate_k(sc, th, &g) != SPHSTAB_OK || !(g > 0)) {
              sphstab_scene_free(sc);
              continue;
            }
            tmax = log(1e8) / tc_box_max_rate(&cs, sc);
            nsteps = (size_t)(fmin(log(1e4) / g, tmax) / cs.p.dt) + 1;
            /* A clearly growing mode (rate >= 0.01 c/dx: a slower one needs
             * 1e5 steps and its fit's relative error grows as 1/rate). */
            if (g * cs.p.dx / cs.c < 0.01 || g * (double)nsteps * cs.p.dt < log(20.0) || nsteps < 32) {
              sphstab_scene_free(sc);
              continue;
            }
            snprintf(what, sizeof what, "%s %s %s: %s h/dx %g strain %g form %zu %s",
                     L ? L->name : "chain", integ_name[integ], class_name[cls], kernels[ik], hs[ih],
                     strains[is], f, dens == SPHSTAB_DENSITY_CONTINUITY ? "continuity" : "summation");
            grow(&cs, sc, nsteps, what);
            sphstab_scene_free(sc);
            return;
          }
  check_true(0, "%s %s %s: no unstable case found in the scan (is the analysis of the scheme there?)",
             L ? L->name : "chain", integ_name[integ], class_name[cls]);
}

/* The 2 dx mode of a scene in tension grows under every integrator at
 * every dt. */
static void every_dt(sphstab_integrator integ)
{
  static const double cdt[] = {0.05, 0.3, 0.8};
  tc_scheme s = scheme_class(0, integ);
  size_t i;
  for (i = 0; i < 3; i++) {
    tc_case cs;
    sphstab_scene *sc;
    double g = 0.0, tmax;
    size_t nsteps;
    char what[160];
    if (tc_setup(&cs, sphstab_kernel_find("cubic"), 1, SPHSTAB_LATTICE_CHAIN, 1.3, -0.05, 0.0,
                 SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 1, &s) != SPHSTAB_OK)
      continue;
    cs.n = 48;
    cs.nw[0] = 24;
    cs.nw[1] = cs.nw[2] = 0;
    cs.p.dt = cdt[i] * cs.p.dx / cs.c;
    sc = sphstab_scene_alloc(&cs.p, NULL);
    check_true(sc != NULL, "the scene");
    if (sc == NULL)
      continue;
    check_int(sphstab_growth_rate(sc, M_PI, &g), SPHSTAB_OK, "growth_rate");
    check_true(g > 0.0, "%s at c dt/dx %g: the analysis says it grows", integ_name[integ], cdt[i]);
    tmax = log(1e8) / tc_box_max_rate(&cs, sc);
    nsteps = (size_t)(fmin(log(1e4) / g, tmax) / cs.p.dt) + 1;
    snprintf(what, sizeof what, "chain %s, 2 dx mode in tension, c dt/dx %g", integ_name[integ], cdt[i]);
    if (g > 0.0)
      grow(&cs, sc, nsteps, what);
    sphstab_scene_free(sc);
  }
}

/* Start on the real part of the eigenvector vec (basis of jac_basis),
 * scaled to position length a, as cos(k.X) patterns (densities -sin,
 * about the uniform density). */
static int start_on(sphstab_sim *sim, const tc_case *cs, const double *vec, size_t m, double a)
{
  size_t d = (size_t)cs->p.dim, N = sphstab_sim_size(sim), i, j, q, c;
  double *X = (double *)malloc(N * d * sizeof *X), *f = (double *)malloc(N * m * sizeof *f);
  double L[3], un = 0.0, kk[3];
  jac_slot b[SPHSTAB_MAX_ORDER];
  int st = SPHSTAB_OK;
  jac_basis(cs, b);
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (c = 0; c < d; c++)
    kk[c] = 2.0 * M_PI * (double)cs->nw[c] / L[c];
  for (i = 0; i < m; i++)
    if (b[i].fd->f == SPHSTAB_FIELD_POSITION)
      un += vec[i] * vec[i];
  un = sqrt(un);
  sphstab_sim_set_state(sim, NULL, NULL);
  for (i = 0; i < m && st == SPHSTAB_OK; i = j) {
    size_t nc;
    for (j = i; j < m && b[j].fd == b[i].fd; j++)
      ;
    nc = j - i;
    for (q = 0; q < N; q++) {
      double ph = 0.0;
      for (c = 0; c < d; c++)
        ph += kk[c] * X[q * d + c];
      for (c = 0; c < nc; c++)
        f[q * nc + c] = b[i].fd->sin ? cs->rho - a / un * vec[i + c] * sin(ph)
                                     : a / un * vec[i + c] * cos(ph);
    }
    st = sphstab_sim_set_field(sim, b[i].fd->f, f);
  }
  free(X);
  free(f);
  return st;
}

/* A stable oscillating mode of each integrator: |lambda| from the
 * recurrence fit <= 1 + 1e-9 and = the analysis' to 1e-6. */
static void stable(sphstab_integrator integ)
{
  static const sphstab_form fs[] = {SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_ASYMMETRIC};
  size_t ik, ih, f, iw;
  char what[160];
  for (ik = 0; ik < 4; ik++)
    for (ih = 0; ih < 3; ih++)
      for (f = 0; f < 2; f++)
        for (iw = 0; iw < 7; iw++) {
          tc_scheme s = scheme_class(defaults_only ? 0 : 1 + (ik + ih) % 3, integ);
          tc_case cs;
          sphstab_scene *sc;
          sphstab_sim *sim;
          double th[3], A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], lre, lim, vre[SPHSTAB_MAX_ORDER],
              vim[SPHSTAB_MAX_ORDER], lmod;
          double e[1] = {1.0};
          size_t m = 0;
          if (tc_setup(&cs, sphstab_kernel_find(kernels[ik]), 1, SPHSTAB_LATTICE_CHAIN, hs[ih], 0.05,
                       0.1, fs[f], SPHSTAB_DENSITY_SUMMATION, 1, &s) != SPHSTAB_OK)
            continue;
          cs.n = 48;
          cs.nw[0] = (long)(iw + 1) * 3;
          cs.nw[1] = cs.nw[2] = 0;
          sc = sphstab_scene_alloc(&cs.p, NULL);
          sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, NULL);
          if (sc == NULL || sim == NULL) {
            sphstab_scene_free(sc);
            sphstab_sim_free(sim);
            continue;
          }
          tc_theta(&cs, sim, th);
          if (sphstab_amplification_k(sc, th, A, &m) != SPHSTAB_OK ||
              !tc_leading(A, m, &lre, &lim, vre, vim) || (lmod = hypot(lre, lim)) > 1.0 ||
              lmod < 0.99 || fabs(lim) < 1e-3 * lmod || tc_box_max_rate(&cs, sc) > 0.0) {
            sphstab_scene_free(sc);
            sphstab_sim_free(sim);
            continue;
          }
          check_int(start_on(sim, &cs, vre, m, 1e-10 * cs.p.dx), SPHSTAB_OK, "start");
          snprintf(what, sizeof what, "chain %s stable %s: %s h/dx %g form %zu wave %ld",
                   integ_name[integ], class_name[s.as_epsilon > 0 ? (s.as_frozen ? 2 : 1) : s.eos ? 3 : 0],
                   kernels[ik], hs[ih], f, cs.nw[0]);
          tc_check_decay(sim, &cs, e, 3000, lmod, what);
          sphstab_scene_free(sc);
          sphstab_sim_free(sim);
          return;
        }
  check_true(0, "chain %s: no stable case found in the scan", integ_name[integ]);
}

/* The class that runs on FCC under integrator ii in make test: a different
 * one per integrator (leapfrog frozen AS + XSPH, KDK Tait P_b + XSPH, PEC
 * plain), none of them the per-particle artificial stress with viscosity,
 * whose FCC scan alone takes 56 s per integrator (SPHSTAB_TEST_QUICK=1,
 * the sanitizer run: the plain class, the quickest, for each). */
static int quick_tier;

static size_t fcc_class(size_t ii)
{
  static const size_t cls[3] = {2, 3, 0};
  return quick_tier ? 0 : cls[ii];
}

int main(int argc, char **argv)
{
  const char *env = getenv("SCH_DEFAULTS"), *quick = getenv("SPHSTAB_TEST_QUICK");
  size_t ii, cls;
  int il, i, full = 0;
  defaults_only = env != NULL && strcmp(env, "1") == 0;
  for (i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--defaults") == 0)
      defaults_only = 1;
    else if (strcmp(argv[i], "--full") == 0)
      full = 1;
    else {
      fprintf(stderr, "usage: %s [--full] [--defaults]\n", argv[0]);
      return 2;
    }
  }
  quick_tier = quick != NULL && strcmp(quick, "1") == 0 && !full;
  for (ii = 0; ii < (defaults_only ? 1u : 3u); ii++) {
    char name[160];
    snprintf(name, sizeof name,
             "%s: measured growth = sphstab_growth_rate(_k) (1e-6), chain, square, fcc (%s); every dt; "
             "stable |lambda|",
             integ_name[ii], defaults_only ? class_name[0] : full ? "every class" : class_name[fcc_class(ii)]);
    test_begin(name);
    for (cls = 0; cls < (defaults_only ? 1u : 4u); cls++)
      for (il = -1; il < (int)TC_NLAT; il++)
        if (il < 0 || il == 0 || (il == 4 && (full || defaults_only || cls == fcc_class(ii))))
          scan_unstable(il, cls, (sphstab_integrator)ii);
    every_dt((sphstab_integrator)ii);
    stable((sphstab_integrator)ii);
    test_end();
  }
  return check_summary();
}
