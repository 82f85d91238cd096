/* test_nd_jacobian.c: the one-step Jacobian of the 2D/3D integrator on a plane wave = sphstab_amplification_k. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "jacobian.h"

/*
 * The test: for every lattice, kernel, form, summation
 * and continuity density, h/dx in {1.0, 1.3, 1.7}, strain +-0.05, alpha in
 * {0, 0.5} and three waves (tests/cases.h), the Jacobian of one step
 * (tests/jacobian.h: Richardson central differences of each Cartesian
 * component, projected back on the wave) equals sphstab_amplification_k to
 * 1e-8 of the matrix norm, and the leak into other waves is below 1e-6 of
 * the perturbation (where no neighbour sits exactly on the support edge).
 * The zone-boundary density column (t = 0) is the identity, as THEORY-ND
 * section 5 says.  The truncated Gaussian at h/dx = 1.0 is excluded, as in
 * 1D (a neighbour on the truncation: no linear response).
 *
 * The product is too large for make test, so the program has tiers:
 *   (none)        make test (and SPHSTAB_TEST_QUICK=1, make test SANITIZE=1):
 *                 a covering array of strength 2 of the eight factors
 *                 (lattice, kernel, form, density, h/dx, strain, alpha,
 *                 wave; tests/cases.h's tc_pairs, the Gaussian at 1.0
 *                 excluded): every pair of values of two factors runs, in
 *                 about 45 cases; among rows that add as many pairs the
 *                 cheapest box is taken (particles x neighbours x order),
 *                 and a coverage check proves every pair ran.
 *   --stratified  make check-full: each of the 5 x 8 x 4 x 2 (lattice,
 *                 kernel, form, density) cells once, with h/dx, strain
 *                 sign, alpha and wave cycling through their values (so
 *                 every value of each appears with every lattice): 320
 *                 cases, about 55 s.
 *   --full        make check-full: the whole matrix of
 *                 5 x 8 x 4 x 2 x 3 x 2 x 2 x 3 = 11520 cases (less the
 *                 Gaussian at 1.0).
 * Each prints its count and worst error.
 */

static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                     SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
static const double hs[] = {1.0, 1.3, 1.7}, strains[] = {-0.05, 0.05}, alphas[] = {0.0, 0.5};

/* One case: 1 if it ran; its error and leak into *err, *leak. */
static int run_case(size_t il, size_t ik, size_t f, size_t d, size_t ih, size_t is, size_t ia,
                    size_t iw, double *err, double *leak)
{
  const tc_lattice *L = &tc_lattices[il];
  const sphstab_kernel *k = sphstab_kernel_get(ik);
  tc_case cs;
  sphstab_sim *sim;
  sphstab_scene *sc;
  double th[3], A[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], J[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
  size_t m = 0, mj = 0, i, j;
  int st, mask[SPHSTAB_MAX_ORDER];
  if (strcmp(sphstab_kernel_name(k), "gaussian") == 0 && hs[ih] == 1.0)
    return 0;
  st = tc_setup(&cs, k, L->dim, L->l, hs[ih], strains[is], alphas[ia], forms[f],
                d ? SPHSTAB_DENSITY_CONTINUITY : SPHSTAB_DENSITY_SUMMATION, L->mult, NULL);
  check_int(st, SPHSTAB_OK, "setup");
  sim = sphstab_sim_alloc(&cs.p, cs.n, SPHSTAB_PERIODIC, &st);
  sc = sphstab_scene_alloc(&cs.p, &st);
  check_true(sim != NULL && sc != NULL, "sim and scene (%s)", sphstab_strerror(st));
  if (sim == NULL || sc == NULL) {
    sphstab_sim_free(sim);
    sphstab_scene_free(sc);
    *err = HUGE_VAL;
    return 1;
  }
  tc_wave(il, iw, cs.n, cs.nw);
  tc_theta(&cs, sim, th);
  check_int(sphstab_amplification_k(sc, th, A, &m), SPHSTAB_OK, "amplification_k");
  check_int(jac_jacobian(sim, &cs, 5e-8, J, &mj, mask, leak), SPHSTAB_OK, "jacobian");
  check_true(mj == m, "the matrix's order %zu is the scheme's %zu", m, mj);
  /* The column a self-conjugate wave cannot excite (the density's) must
   * be the identity's in the analysis: compared as such. */
  for (j = 0; j < m; j++)
    for (i = 0; i < m && !mask[j]; i++)
      J[i * m + j] = i == j ? 1.0 : 0.0;
  *err = jac_error(J, A, m, NULL);
  check_abs(*err, 0, 1e-8, "%s %s %s form %zu density %zu h/dx %g strain %g alpha %g",
            sphstab_kernel_name(k), L->points[iw], L->points[0], f, d, hs[ih], strains[is], alphas[ia]);
  if (!tc_on_edge(sim, &cs))
    check_abs(*leak, 0, 1e-6, "leak");
  else
    *leak = 0.0;
  sphstab_sim_free(sim);
  sphstab_scene_free(sc);
  return 1;
}

enum { F_LATTICE, F_KERNEL, F_FORM, F_DENSITY, F_H, F_STRAIN, F_ALPHA, F_WAVE, NFACTOR };

/* The work of a (partial) row: particles x neighbours x the matrix's
 * order, once the lattice, kernel and h/dx are set (else 0). */
static double row_cost(const size_t *row, const int *set)
{
  const tc_lattice *L;
  sphstab_params p;
  double n, N, reach;
  if (!set[F_LATTICE] || !set[F_KERNEL] || !set[F_H])
    return 0.0;
  L = &tc_lattices[row[F_LATTICE]];
  tc_base(&p, sphstab_kernel_get(row[F_KERNEL]), L->dim, L->l, hs[row[F_H]], 0.0,
          SPHSTAB_FORM_PAPER, SPHSTAB_DENSITY_SUMMATION);
  n = (double)tc_cells(&p, L->mult);
  N = pow(n, L->dim);
  reach = sphstab_kernel_support(p.kernel) * hs[row[F_H]];
  return N * pow(reach, L->dim) * (2.0 * L->dim + (set[F_DENSITY] ? (double)row[F_DENSITY] : 0.0));
}

/* make test's tier: the greedy covering array of strength 2. */
static size_t pairwise(double *worst, double *wleak)
{
  static tc_pairs t;
  static const char *names[NFACTOR] = {"lattice", "kernel", "form", "density",
                                       "h/dx",    "strain", "alpha", "wave"};
  size_t nv[NFACTOR] = {TC_NLAT, 0, 4, 2, 3, 2, 2, 3}, row[NFACTOR], cases = 0, ik;
  double err, leak;
  nv[F_KERNEL] = sphstab_kernel_count();
  tc_pairs_init(&t, NFACTOR, nv);
  for (ik = 0; ik < nv[F_KERNEL]; ik++)
    if (strcmp(sphstab_kernel_name(sphstab_kernel_get(ik)), "gaussian") == 0)
      tc_pairs_exclude(&t, F_KERNEL, ik, F_H, 0); /* h/dx 1.0 */
  while (tc_pairs_next(&t, row, row_cost)) {
    if (!run_case(row[F_LATTICE], row[F_KERNEL], row[F_FORM], row[F_DENSITY], row[F_H],
                  row[F_STRAIN], row[F_ALPHA], row[F_WAVE], &err, &leak)) {
      check_true(0, "the covering array chose an excluded case");
      break;
    }
    tc_pairs_add(&t, row);
    cases++;
    worst[row[F_LATTICE]] = fmax(worst[row[F_LATTICE]], err);
    *wleak = fmax(*wleak, leak);
  }
  tc_pairs_check(&t, "pairwise", names);
  return cases;
}

int main(int argc, char **argv)
{
  int full = argc > 1 && strcmp(argv[1], "--full") == 0;
  int stratified = argc > 1 && strcmp(argv[1], "--stratified") == 0;
  size_t il, ik, f, d, ih, is, ia, iw, cases = 0, cell = 0;
  double worst[TC_NLAT] = {0}, wleak = 0, err, leak;
  if (argc > 2 || (argc == 2 && !full && !stratified)) {
    fprintf(stderr, "usage: %s [--stratified | --full]\n", argv[0]);
    return 2;
  }
  test_begin(full         ? "2D/3D Jacobian = sphstab_amplification_k, full matrix (1e-8 of the norm)"
             : stratified ? "2D/3D Jacobian = sphstab_amplification_k, stratified subset (1e-8 of "
                            "the norm)"
                          : "2D/3D Jacobian = sphstab_amplification_k, every pair of values of the "
                            "factors (1e-8 of the norm)");
  if (!full && !stratified)
    cases = pairwise(worst, &wleak);
  for (il = 0; il < TC_NLAT && (full || stratified); il++)
    for (ik = 0; ik < sphstab_kernel_count(); ik++)
      for (f = 0; f < 4; f++)
        for (d = 0; d < 2; d++, cell++) {
          if (full) {
            for (ih = 0; ih < 3; ih++)
              for (is = 0; is < 2; is++)
                for (ia = 0; ia < 2; ia++)
                  for (iw = 0; iw < 3; iw++)
                    if (run_case(il, ik, f, d, ih, is, ia, iw, &err, &leak)) {
                      cases++;
                      worst[il] = fmax(worst[il], err);
                      wleak = fmax(wleak, leak);
                    }
          } else {
            /* Cycle h, strain, alpha and the wave with co-prime periods
             * (3, 2, 2 offset, 3 offset) over the cells. */
            ih = cell % 3;
            is = (cell / 3) % 2;
            ia = (cell + cell / 2) % 2;
            iw = (cell + cell / 3) % 3;
            if (!run_case(il, ik, f, d, ih, is, ia, iw, &err, &leak))
              run_case(il, ik, f, d, 1, is, ia, iw, &err, &leak); /* the Gaussian at 1.0 */
            cases++;
            worst[il] = fmax(worst[il], err);
            wleak = fmax(wleak, leak);
          }
        }
  for (il = 0; il < TC_NLAT; il++)
    printf("  %s: worst error %.3g of the norm\n", tc_lattices[il].name, worst[il]);
  printf("  %zu cases, worst leak %.3g\n", cases, wleak);
  check_true(cases > 0, "not vacuous");
  test_end();
  return check_summary();
}
