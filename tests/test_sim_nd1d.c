/* test_sim_nd1d.c: the dimension-generic Jacobian harness (tests/jacobian.h) and set_eigenmode_k validated in 1D against sphstab_amplification_k. */
#include <string.h>

#include "check.h"
#include "jacobian.h"

/*
 * The 2D/3D Jacobian and growth tests (tests/test_nd_jacobian.c, test_nd_growth.c,
 * make test-nd-sim) run this harness against the library's 2D/3D analysis.
 * Here it runs in 1D, where sphstab_amplification_k is the established 1D
 * analysis: through the wave calls (add_wave, wave_amplitude with its exact
 * integer phases, set_eigenmode_k), on every kernel, form, summation and
 * continuity density, h/dx in {1.0, 1.3, 1.7}, strain +-0.05, alpha in
 * {0, 0.5}, and waves at the zone boundary (theta = pi, self-conjugate:
 * the density column is the identity), at 5 and at 13 of 48.  Tolerance
 * 1e-8 of the matrix norm, as in 1D (tests/test_sim.c says why).  The
 * truncated Gaussian at h/dx = 1 is excluded as there (a shell on the
 * truncation: no linear response).  The leak is not checked where a
 * neighbour sits exactly on the support edge (the quadratic at h/dx = 1:
 * f'' jumps there, so the pair's response is not a wave).
 */

static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                     SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};

static void test_jacobian_1d(void)
{
  const double hs[] = {1.0, 1.3, 1.7}, strains[] = {-0.05, 0.05}, alphas[] = {0.0, 0.5};
  const long waves[] = {24, 5, 13};
  size_t ik, ih, is, ia, f, d, iw, cases = 0;
  double worst = 0, wleak = 0;
  test_begin("harness in 1D: wave Jacobian of the integrator = sphstab_amplification_k (1e-8)");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (ih = 0; ih < 3; ih++)
      for (is = 0; is < 2; is++)
        for (ia = 0; ia < 2; ia++)
          for (f = 0; f < 4; f++)
            for (d = 1; d < 3; d++) {
              const sphstab_kernel *k = sphstab_kernel_get(ik);
              tc_case cs;
              sphstab_sim *sim;
              sphstab_scene *sc;
              int st;
              if (strcmp(sphstab_kernel_name(k), "gaussian") == 0 && hs[ih] == 1.0)
                continue;
              st = tc_setup(&cs, k, 1, SPHSTAB_LATTICE_CHAIN, hs[ih], strains[is], alphas[ia],
                            forms[f], (sphstab_density)d, 48, NULL);
              check_int(st, SPHSTAB_OK, "setup");
              sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, NULL);
              sc = sphstab_scene_alloc(&cs.p, NULL);
              check_true(sim && sc && cs.n == 48, "sim and scene");
              if (!sim || !sc)
                continue;
              check_rel(cs.rho, sphstab_scene_density(sc), 1e-14, "the uniform densities agree");
              for (iw = 0; iw < 3; iw++) {
                double th[3], A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER],
                    J[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], leak = 0, e;
                size_t m = 0, mj = 0, i, j;
                int mask[SPHSTAB_MAX_ORDER];
                cs.nw[0] = waves[iw];
                tc_theta(&cs, sim, th);
                st = sphstab_amplification_k(sc, th, A, &m);
                check_int(st, SPHSTAB_OK, "amplification_k");
                check_int(jac_jacobian(sim, &cs, 5e-8, J, &mj, mask, &leak), SPHSTAB_OK, "jacobian");
                check_true(mj == m, "the matrix's order %zu is the scheme's %zu", m, mj);
                /* theta = pi: the density column is the identity's. */
                for (j = 0; j < m; j++)
                  for (i = 0; i < m && !mask[j]; i++)
                    J[i * m + j] = i == j ? 1.0 : 0.0;
                e = jac_error(J, A, m, NULL);
                worst = fmax(worst, e);
                wleak = fmax(wleak, leak);
                cases++;
                check_abs(e, 0, 1e-8, "%s h/dx %g strain %g alpha %g form %zu density %zu k %ld",
                          sphstab_kernel_name(k), hs[ih], strains[is], alphas[ia], f, d, waves[iw]);
                /* The leak is the round-off of one step on a 5e-8 wave,
                 * relative: measured below 1e-7; 1e-6 still rejects any
                 * response outside the wave (it would be O(1)). */
                if (!tc_on_edge(sim, &cs))
                  check_abs(leak, 0, 1e-6, "leak %s h/dx %g strain %g alpha %g form %zu density %zu k %ld", sphstab_kernel_name(k), hs[ih], strains[is], alphas[ia], f, d, waves[iw]);
              }
              sphstab_sim_free(sim);
              sphstab_scene_free(sc);
            }
  check_true(worst > 0 && cases == 2208, /* 8 x 3 x 2 x 2 x 4 x 2 x 3, less the Gaussian at 1 */
             "%zu cases, none vacuous", cases);
  printf("  %zu Jacobians, worst error %.3g of the norm, worst leak %.3g\n", cases, worst, wleak);
  test_end();
}

/* set_eigenmode_k in 1D starts on the same state as set_eigenmode (the
 * 1D call): the same growing eigenvector, up to round-off of the two
 * eigen-solvers, then the same growth. */
static void test_eigenmode_k_1d(void)
{
  tc_case cs;
  sphstab_sim *a, *b;
  sphstab_scene *sc;
  double xa[64], xb[64], va[64], vb[64], ua = 0, ub = 0;
  size_t i;
  long nw;
  double th, rate;
  test_begin("set_eigenmode_k in 1D = set_eigenmode (1e-12 of the amplitude)");
  check_int(tc_setup(&cs, sphstab_kernel_find("cubic"), 1, SPHSTAB_LATTICE_CHAIN, 1.3, -0.05, 0.2,
                     SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_CONTINUITY, 64, NULL),
            SPHSTAB_OK, "setup");
  a = sphstab_sim_alloc(&cs.p, 64, SPHSTAB_PERIODIC, NULL);
  b = sphstab_sim_alloc(&cs.p, 64, SPHSTAB_PERIODIC, NULL);
  sc = sphstab_scene_alloc(&cs.p, NULL);
  sphstab_max_growth(sc, &th, &rate);
  nw = (long)floor(th / (2 * M_PI) * 64 + 0.5);
  check_true(rate > 0 && nw > 0, "an unstable scene (k = %ld)", nw);
  check_int(sphstab_sim_set_eigenmode(a, sc, (size_t)nw, 1e-6), SPHSTAB_OK, "set_eigenmode");
  check_int(sphstab_sim_set_eigenmode_k(b, sc, &nw, 1e-6), SPHSTAB_OK, "set_eigenmode_k");
  sphstab_sim_get_state(a, xa, va);
  sphstab_sim_get_state(b, xb, vb);
  /* The eigenvector's sign is the solver's: align on particle 0. */
  for (i = 0; i < 64; i++) {
    ua = fmax(ua, fabs(xa[i]));
    ub = fmax(ub, fabs(va[i]));
  }
  for (i = 0; i < 64; i++) {
    double sg = xa[0] * xb[0] < 0 ? -1.0 : 1.0;
    check_abs(sg * xb[i], xa[i], 1e-12 * ua, "xi %zu", i);
    check_abs(sg * vb[i], va[i], 1e-12 * ub, "v %zu", i);
  }
  sphstab_sim_free(a);
  sphstab_sim_free(b);
  sphstab_scene_free(sc);
  test_end();
}

int main(void)
{
  test_jacobian_1d();
  test_eigenmode_k_1d();
  return check_summary();
}
