/* test_nd_growth.c: measured growth of 2D/3D eigenmodes = sphstab_growth_rate_k; stable scenes |lambda| <= 1 + 1e-9. */
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "cases.h"

/*
 * The growth test: per lattice, one unstable longitudinal and one
 * unstable transverse case (the growing eigenvector's displacement along k
 * or perpendicular to it, to 1e-6), found by a scan of a few scenes in
 * tension and waves with the library's sphstab_amplification_k; each starts
 * from set_eigenmode_k at 1e-10 dx and runs until the mode has grown by
 * 1e4; the projection on the eigenvector's direction, fitted by
 * sphstab_fit_growth, matches sphstab_growth_rate_k to 1e-6 relative (the
 * 1D test's tolerance and reason: round-off of the force sums on a 1e-10
 * perturbation, averaged by the fit).  Per lattice one stable scene
 * (compression, every |lambda| <= 1 at the wave, a genuine oscillation
 * |Im lambda| >= 1e-3 |lambda|): started on the real part
 * of the leading complex eigenvector, whose projection obeys
 * a_{n+1} = 2B a_n - C a_{n-1} exactly; the recurrence fit gives
 * |lambda| = sqrt(C) <= 1 + 1e-9.
 * `test_nd_growth --1d` runs the same on the chain (longitudinal only), where
 * the analysis exists today: the harness's own check.
 */

static const char *kernels[] = {"cubic", "quartic", "wendland-c2", "quintic"};
static const double hs[] = {1.3, 1.0, 1.7};

/* Run an unstable case for nsteps steps. */
static void grow(const tc_case *cs, sphstab_scene *sc, const double *e, size_t nsteps,
                 const char *what)
{
  sphstab_sim *sim = sphstab_sim_alloc(&cs->p, cs->n, SPHSTAB_PERIODIC, NULL);
  double th[3], want, *a, c, s;
  size_t i;
  sphstab_growth_fit fit;
  tc_theta(cs, sim, th);
  check_int(sphstab_growth_rate_k(sc, th, &want), SPHSTAB_OK, "growth_rate_k");
  a = (double *)malloc((nsteps + 1) * sizeof *a);
  check_int(sphstab_sim_set_eigenmode_k(sim, sc, cs->nw, 1e-10 * cs->p.dx), SPHSTAB_OK, "eigenmode");
  for (i = 0; i <= nsteps; i++) {
    if (i > 0 && sphstab_sim_step(sim, 1) != SPHSTAB_OK)
      break;
    sphstab_sim_wave_amplitude(sim, cs->nw, e, SPHSTAB_FIELD_POSITION, &c, &s);
    a[i] = c;
  }
  check_int(sphstab_fit_growth(a, nsteps + 1, cs->p.dt, &fit), SPHSTAB_OK, "fit");
  check_rel(fit.rate, want, 1e-6, "%s: %zu particles, wave (%ld, %ld, %ld), %zu steps", what,
            sphstab_sim_size(sim), cs->nw[0], cs->nw[1], cs->nw[2], nsteps);
  printf("  %s: rate %.10g, predicted %.10g (rel %.2g), %zu steps, %zu particles\n", what, fit.rate,
         want, fabs(fit.rate / want - 1), nsteps, sphstab_sim_size(sim));
  free(a);
  sphstab_sim_free(sim);
}

/* A stable case: the recurrence of the leading pair. */
static void stable(const tc_case *cs, const double *vre, double lmod, size_t nsteps,
                   const char *what)
{
  sphstab_sim *sim = sphstab_sim_alloc(&cs->p, cs->n, SPHSTAB_PERIODIC, NULL);
  size_t d = (size_t)cs->p.dim, N = sphstab_sim_size(sim), i, a;
  double *x = (double *)malloc(2 * N * d * sizeof *x), *X = (double *)malloc(N * d * sizeof *X);
  double L[3], e[3] = {0, 0, 0}, un = 0;
  for (a = 0; a < d; a++)
    un += vre[d + a] * vre[d + a];
  un = sqrt(un);
  for (a = 0; a < d; a++)
    e[a] = vre[d + a] / un;
  sphstab_sim_sites(sim, X);
  sphstab_sim_box(sim, L);
  for (i = 0; i < N; i++) {
    double ph = 0;
    for (a = 0; a < d; a++)
      ph += 2 * M_PI * (double)cs->nw[a] / L[a] * X[i * d + a];
    for (a = 0; a < d; a++) {
      x[i * d + a] = 1e-10 * cs->p.dx * vre[d + a] / un * cos(ph);
      x[N * d + i * d + a] = 1e-10 * cs->p.dx * vre[a] / un * cos(ph);
    }
  }
  check_int(sphstab_sim_set_state(sim, x, x + N * d), SPHSTAB_OK, "set_state");
  tc_check_decay(sim, cs, e, nsteps, lmod, what);
  free(x);
  free(X);
  sphstab_sim_free(sim);
}

/* Scan scenes of lattice L for kind 0 (unstable longitudinal), 1 (unstable
 * transverse, in tension or compression) or 2 (stable); run the first
 * found.  Round-off in the force sums of the uniform lattice (which cancel
 * to about 1e-16 of their terms, whatever the perturbation) seeds every
 * wave of the box at about 1e-16 dx; the run of an unstable case stops
 * before the box's fastest wave (rate r_f) can reach 1e-8 dx, where its
 * nonlinear coupling (~(1e-8)^2 dx) would start to move the measured
 * 1e-10 dx wave: t <= ln(1e8) / r_f.  (A transverse wave at 0.046 in a box
 * whose fastest wave grows at 0.39, run to a growth of 1e4, came out 0.2%
 * low.)  A case whose wave cannot grow by 20 in that time is skipped. */
static void scan(const char *name, sphstab_lattice lat, int dim, size_t mult, size_t il, int kind)
{
  static const sphstab_form fs[] = {SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_ASYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
  static const long extra[4][3] = {{1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {1, 1, 1}};
  size_t ik, ih, f, iw, a, is, nstrain = kind == 1 ? 2 : 1;
  char what[160];
  for (is = 0; is < nstrain; is++)
  for (ik = 0; ik < 4; ik++)
    for (ih = 0; ih < 3; ih++)
      for (f = 0; f < 3; f++)
        for (iw = 0; iw < 7; iw++) {
          tc_case cs;
          sphstab_scene *sc;
          sphstab_sim *sim;
          double th[3], A[49], lre, lim, vre[7], vim[7], un = 0, uk = 0, kn = 0, lmod;
          size_t m = 0, d = (size_t)dim;
          int dens = (int)((ik + ih) % 2) ? SPHSTAB_DENSITY_CONTINUITY : SPHSTAB_DENSITY_SUMMATION;
          if (tc_setup(&cs, sphstab_kernel_find(kernels[ik]), dim, lat, hs[ih],
                       kind == 2 || is == 1 ? 0.05 : -0.05, kind == 2 ? 0.1 : 0.0, fs[f],
                       (sphstab_density)dens, mult, NULL) != SPHSTAB_OK)
            continue;
          if (dim == 1 && cs.n < 48)
            cs.n = 48;
          if (iw < 3 && dim > 1) {
            tc_wave(il, iw, cs.n, cs.nw);
          } else if (dim == 1) {
            cs.nw[0] = (long)(iw + 1) * 3;
            cs.nw[1] = cs.nw[2] = 0;
          } else {
            memcpy(cs.nw, extra[iw % 4], sizeof cs.nw);
          }
          if (dim < 3)
            cs.nw[2] = 0;
          sc = sphstab_scene_alloc(&cs.p, NULL);
          sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, NULL);
          if (sc == NULL || sim == NULL) {
            sphstab_scene_free(sc);
            sphstab_sim_free(sim);
            continue;
          }
          tc_theta(&cs, sim, th);
          sphstab_sim_free(sim);
          if (sphstab_amplification_k(sc, th, A, &m) != SPHSTAB_OK || !tc_leading(A, m, &lre, &lim, vre, vim)) {
            sphstab_scene_free(sc);
            continue;
          }
          lmod = hypot(lre, lim);
          for (a = 0; a < d; a++) {
            un += vre[d + a] * vre[d + a];
            uk += vre[d + a] * th[a];
            kn += th[a] * th[a];
          }
          uk = fabs(uk) / sqrt(un * kn);
          if ((kind < 2 && (lim != 0 || lre < 1 + 1e-6 || (kind == 0 ? uk < 1 - 1e-6 : uk > 1e-6))) ||
              (kind == 2 && (fabs(lim) < 1e-3 * lmod || lmod > 1.0 || lmod < 0.99))) {
            sphstab_scene_free(sc);
            continue;
          }
          snprintf(what, sizeof what, "%s %s %s h/dx %g form %zu %s", name,
                   kind == 0 ? "longitudinal" : kind == 1 ? "transverse" : "stable", kernels[ik],
                   hs[ih], f, dens == SPHSTAB_DENSITY_CONTINUITY ? "continuity" : "summation");
          if (kind < 2) {
            double e[3] = {0, 0, 0}, g, tmax;
            size_t nsteps;
            if (sphstab_growth_rate_k(sc, th, &g) != SPHSTAB_OK || !(g > 0)) {
              sphstab_scene_free(sc);
              continue;
            }
            tmax = log(1e8) / tc_box_max_rate(&cs, sc);
            nsteps = (size_t)(fmin(log(1e4) / g, tmax) / cs.p.dt) + 1;
            if (g * (double)nsteps * cs.p.dt < log(20.0) || nsteps < 32) {
              sphstab_scene_free(sc);
              continue;
            }
            for (a = 0; a < d; a++)
              e[a] = vre[d + a] / sqrt(un);
            grow(&cs, sc, e, nsteps, what);
          } else {
            /* The run stops before a growing wave of the box (compression
             * has some: FCC pairs) reaches 1e-8 dx, as for growth. */
            double rf = tc_box_max_rate(&cs, sc);
            size_t nsteps = rf > 0 ? (size_t)fmin(4000.0, log(1e8) / rf / cs.p.dt) : 4000;
            if (nsteps < 64) {
              sphstab_scene_free(sc);
              continue;
            }
            stable(&cs, vre, lmod, nsteps, what);
          }
          sphstab_scene_free(sc);
          return;
        }
  check_true(0, "%s: no %s case found in the scan", name, kind == 0 ? "longitudinal" : kind == 1 ? "transverse" : "stable");
}

int main(int argc, char **argv)
{
  size_t il;
  if (argc > 1 && strcmp(argv[1], "--1d") == 0) {
    test_begin("harness in 1D: measured growth = sphstab_growth_rate_k (1e-6), stable |lambda| <= 1 + 1e-9");
    scan("chain", SPHSTAB_LATTICE_CHAIN, 1, 1, 0, 0);
    scan("chain", SPHSTAB_LATTICE_CHAIN, 1, 1, 0, 2);
    test_end();
    return check_summary();
  }
  for (il = 0; il < TC_NLAT; il++) {
    const tc_lattice *L = &tc_lattices[il];
    test_begin(L->name);
    scan(L->name, L->l, L->dim, L->mult, il, 0);
    scan(L->name, L->l, L->dim, L->mult, il, 1);
    scan(L->name, L->l, L->dim, L->mult, il, 2);
    test_end();
  }
  return check_summary();
}
