/* test_batch.c: the batch calls equal the per-mode calls bit for bit (equispaced 1D theta included), and the 1D per-mode growth member the mode path, for every kernel, form, density and lattice, with strides, on every vector path of the 1D loop; their bad arguments are refused. */
#include <stdint.h>
#include <stdlib.h>

#include "check.h"
#include "oracle.h"
#include "scenes.h"
#include "sphstab.h"
#include "analysis/source.h"
#include "core/cpu.h"
#include "plan/scene.h"

#define NT 37

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/*
 * Equispaced theta (the maps' columns): the batch takes sin and cos of
 * theta/2 in its lanes from core/sincos.h, as the per-mode path does (no
 * recurrence across the modes), so every output is the per-mode call's
 * bit for bit here too; r and s are also held against the long-double
 * oracle with test_analysis's tolerance for the per-mode calls (64 eps of
 * the largest |r|, |s| over the modes: the shell sums' round-off).
 */
static void check_1d_equispaced(const sphstab_params *p, sphstab_scene *s, const char *what)
{
  double th[NT], r[NT], sv[NT], g[NT], rs_scale = 0.0, ss_scale = 0.0, tr, ts;
  long double ro[NT], so[NT];
  size_t i;
  for (i = 0; i < NT; i++) {
    th[i] = 3.14159265358979323846 * (double)i / (NT - 1);
    oracle_rs(p, (long double)th[i], &ro[i], &so[i]);
    rs_scale = fmax(rs_scale, fabs((double)ro[i]));
    ss_scale = fmax(ss_scale, fabs((double)so[i]));
  }
  tr = 64 * DBL_EPSILON * rs_scale;
  ts = 64 * DBL_EPSILON * ss_scale;
  check_int(sphstab_rs_n(s, NT, th, 1, r, sv, 1), SPHSTAB_OK, "%s: rs_n", what);
  for (i = 0; i < NT; i++) {
    double r1, s1;
    check_abs(r[i], (double)ro[i], tr, "%s: equispaced rs_n r, mode %zu", what, i);
    check_abs(sv[i], (double)so[i], ts, "%s: equispaced rs_n s, mode %zu", what, i);
    sphstab_rs(s, th[i], &r1, &s1);
    check_true(same(r[i], r1) && same(sv[i], s1), "%s: equispaced rs_n mode %zu", what, i);
  }
  check_int(sphstab_growth_rate_n(s, NT, th, 1, g, 1), SPHSTAB_OK, "%s: rate_n", what);
  for (i = 0; i < NT; i++) {
    double g1;
    sphstab_growth_rate(s, th[i], &g1);
    check_true(same(g[i], g1), "%s: equispaced rate_n, mode %zu", what, i);
  }
  check_int(sphstab_growth_semidiscrete_n(s, NT, th, 1, g, 1), SPHSTAB_OK, "%s: semi_n", what);
  for (i = 0; i < NT; i++) {
    double g1;
    sphstab_growth_semidiscrete(s, th[i], &g1);
    check_true(same(g[i], g1), "%s: equispaced semi_n, mode %zu", what, i);
  }
  check_int(sphstab_growth_factor_n(s, NT, th, 1, g, 1), SPHSTAB_OK, "%s: factor_n", what);
  for (i = 0; i < NT; i++) {
    double f;
    sphstab_growth_factor(s, th[i], &f);
    check_true(same(g[i], f), "%s: equispaced factor_n, mode %zu", what, i);
  }
}

/* Theta not equispaced: every batch output equals the per-mode call's
 * bit for bit. */
static void check_1d(const sphstab_params *p, const char *what)
{
  sphstab_scene *s = scene_or_exit(p);
  double th[2 * NT], r[3 * NT], sv[3 * NT], g[2 * NT], re[5 * NT], im[5 * NT], rho0[3 * NT], K[3 * NT],
      a[11 * NT];
  size_t i, k, n;
  for (i = 0; i < NT; i++)
    th[2 * i] = 3.14159265358979323846 * (double)i / (NT - 1) * (1.0 - 0.01 * (double)(i % 5) / NT);
  check_int(sphstab_rs_n(s, NT, th, 2, r, sv, 3), SPHSTAB_OK, "%s: rs_n", what);
  for (i = 0; i < NT; i++) {
    double r1, s1, t = fabs(th[2 * i]);
    sphstab_rs(s, t, &r1, &s1);
    check_true(same(r[3 * i], r1) && same(sv[3 * i], s1), "%s: rs_n mode %zu", what, i);
  }
  check_int(sphstab_growth_rate_n(s, NT, th, 2, g, 2), SPHSTAB_OK, "%s: rate_n", what);
  for (i = 0; i < NT; i++) {
    double g1;
    sphstab_growth_rate(s, fabs(th[2 * i]), &g1);
    check_true(same(g[2 * i], g1), "%s: rate_n mode %zu", what, i);
  }
  check_int(sphstab_growth_semidiscrete_n(s, NT, th, 2, g, 2), SPHSTAB_OK, "%s: semi_n", what);
  for (i = 0; i < NT; i++) {
    double g1;
    sphstab_growth_semidiscrete(s, fabs(th[2 * i]), &g1);
    check_true(same(g[2 * i], g1), "%s: semi_n mode %zu", what, i);
  }
  check_int(sphstab_growth_factor_n(s, NT, th, 2, g, 2), SPHSTAB_OK, "%s: factor_n", what);
  for (i = 0; i < NT; i++) {
    double g1;
    sphstab_growth_factor(s, fabs(th[2 * i]), &g1);
    check_true(same(g[2 * i], g1), "%s: factor_n mode %zu", what, i);
  }
  check_int(sphstab_eigenvalues_n(s, NT, th, 2, re, im, 5), SPHSTAB_OK, "%s: eigenvalues_n", what);
  for (i = 0; i < NT; i++) {
    double e[3], f[3];
    sphstab_eigenvalues(s, fabs(th[2 * i]), e, f, &n);
    for (k = 0; k < n; k++)
      check_true(same(re[5 * i + k], e[k]) && same(im[5 * i + k], f[k]), "%s: eig_n %zu", what, i);
  }
  check_int(sphstab_amplification_n(s, NT, th, 2, a, 11), SPHSTAB_OK, "%s: amplification_n", what);
  for (i = 0; i < NT; i++) {
    double a1[9];
    sphstab_amplification(s, fabs(th[2 * i]), a1, &n);
    for (k = 0; k < n * n; k++)
      check_true(same(a[11 * i + k], a1[k]), "%s: amplification_n %zu", what, i);
  }
  /* Many stress states at one theta = set_material then the per-mode call. */
  for (i = 0; i < NT; i++) {
    rho0[3 * i] = p->rho0 * (0.9 + 0.2 * (double)i / NT);
    K[3 * i] = p->bulk_modulus * (1.0 + 0.03 * (double)i);
  }
  for (k = 0; k < 3; k++) {
    double t[1] = {k == 0 ? 0.0 : k == 1 ? 1.234 : 3.14159265358979323846};
    sphstab_scene *c = scene_or_exit(p);
    check_int(sphstab_growth_rate_materials(s, t, NT, rho0, K, 3, g, 2), SPHSTAB_OK,
              "%s: materials", what);
    for (i = 0; i < NT; i++) {
      double g1;
      sphstab_scene_set_material(c, rho0[3 * i], K[3 * i]);
      sphstab_growth_rate_k(c, t, &g1);
      check_true(same(g[2 * i], g1), "%s: materials state %zu theta %g", what, i, t[0]);
    }
    sphstab_scene_free(c);
  }
  check_1d_equispaced(p, s, what);
  sphstab_scene_free(s);
}

/* The _kn forms over 16 modes at a stride of 4 (any dim), outputs at
 * strides beyond their sizes: each equals its _k call bit for bit. */
static void check_kn(const sphstab_params *p, const char *what)
{
  enum { AS = SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER + 3 };
  sphstab_scene *s = scene_or_exit(p);
  int d = p->dim;
  static double a[AS * 16];
  double th[4 * 16], r[10 * 16], sv[10 * 16], g[3 * 16], re[16 * 16], im[16 * 16], rho0[16];
  size_t i, k, n;
  for (i = 0; i < 16; i++)
    for (k = 0; k < 4; k++)
      th[4 * i + k] = -3.0 + 0.41 * (double)i + 0.77 * (double)k;
  check_int(sphstab_rs_kn(s, 16, th, 4, r, sv, 10), SPHSTAB_OK, "%s: rs_kn", what);
  for (i = 0; i < 16; i++) {
    double r1[9], s1[9];
    sphstab_rs_k(s, &th[4 * i], r1, s1);
    for (k = 0; k < (size_t)(d * d); k++)
      check_true(same(r[10 * i + k], r1[k]) && same(sv[10 * i + k], s1[k]), "%s: rs_kn %zu", what,
                 i);
  }
  check_int(sphstab_growth_rate_kn(s, 16, th, 4, g, 1), SPHSTAB_OK, "%s: rate_kn", what);
  for (i = 0; i < 16; i++) {
    double g1;
    sphstab_growth_rate_k(s, &th[4 * i], &g1);
    check_true(same(g[i], g1), "%s: rate_kn %zu", what, i);
  }
  check_int(sphstab_growth_factor_kn(s, 16, th, 4, g, 3), SPHSTAB_OK, "%s: factor_kn", what);
  for (i = 0; i < 16; i++) {
    double g1;
    sphstab_growth_factor_k(s, &th[4 * i], &g1);
    check_true(same(g[3 * i], g1), "%s: factor_kn %zu", what, i);
  }
  check_int(sphstab_growth_semidiscrete_kn(s, 16, th, 4, g, 1), SPHSTAB_OK, "%s: semi_kn", what);
  for (i = 0; i < 16; i++) {
    double g1;
    sphstab_growth_semidiscrete_k(s, &th[4 * i], &g1);
    check_true(same(g[i], g1), "%s: semi_kn %zu", what, i);
  }
  check_int(sphstab_eigenvalues_kn(s, 16, th, 4, re, im, 16), SPHSTAB_OK, "%s: eigenvalues_kn",
            what);
  for (i = 0; i < 16; i++) {
    double e[SPHSTAB_MAX_ORDER], f[SPHSTAB_MAX_ORDER];
    sphstab_eigenvalues_k(s, &th[4 * i], e, f, &n);
    for (k = 0; k < n; k++)
      check_true(same(re[16 * i + k], e[k]) && same(im[16 * i + k], f[k]), "%s: eig_kn %zu", what,
                 i);
  }
  check_int(sphstab_amplification_kn(s, 16, th, 4, a, AS), SPHSTAB_OK, "%s: amplification_kn",
            what);
  for (i = 0; i < 16; i++) {
    double a1[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
    sphstab_amplification_k(s, &th[4 * i], a1, &n);
    check_true(n == sphstab_scene_order(s), "%s: amplification_k's order %zu", what, n);
    for (k = 0; k < n * n; k++)
      check_true(same(a[AS * i + k], a1[k]), "%s: amplification_kn %zu entry %zu", what, i, k);
  }
  for (i = 0; i < 16; i++)
    rho0[i] = p->rho0 * (0.95 + 0.01 * (double)i);
  check_int(sphstab_growth_rate_materials(s, th, 16, rho0, NULL, 1, g, 1), SPHSTAB_OK,
            "%s: materials", what);
  for (i = 0; i < 16; i++) {
    double g1;
    sphstab_scene *c = scene_or_exit(p);
    sphstab_scene_set_material(c, rho0[i], p->bulk_modulus);
    sphstab_growth_rate_k(c, th, &g1);
    check_true(same(g[i], g1), "%s: materials %zu", what, i);
    sphstab_scene_free(c);
  }
  sphstab_scene_free(s);
}

/*
 * The 1D batch loop's vector paths (core/cpu.h): on each path this CPU
 * runs, the batch rates, factors and semi-discrete rates equal the
 * per-mode calls bit for bit over theta that is not equispaced (0 and pi
 * included, where lanes take the per-mode path), and over equispaced theta
 * every path gives the portable path's bits and the per-mode calls'.  A path the CPU lacks is
 * named as skipped: its code is the same C compiled for other
 * instructions, and runs on a machine that has them (or under an emulator
 * such as Intel SDE).  Returns the number of paths run.
 */
static int check_lanes(const sphstab_params *p, const char *what, int *skipped)
{
  enum { M = 53 };
  sphstab_scene *s = scene_or_exit(p);
  double th[M], te[M], g[3][M], ge[3][M], base[3][M], g1;
  int lanes, k, ran = 0, est[3], bst[3] = {0, 0, 0};
  size_t i;
  for (i = 0; i < M; i++) {
    th[i] = 3.14159265358979323846 * (double)i / (M - 1) * (1.0 - 0.013 * (double)(i % 7) / M);
    te[i] = 3.14159265358979323846 * (double)i / (M - 1);
  }
  th[M - 1] = 3.14159265358979323846;
  for (lanes = 0; lanes < SPHSTAB__LANES_COUNT; lanes++) {
    if (sphstab__scene_set_lanes(s, lanes) != SPHSTAB_OK) {
      skipped[lanes] = 1;
      continue;
    }
    ran++;
    check_int(sphstab_growth_rate_n(s, M, th, 1, g[0], 1), SPHSTAB_OK, "%s: rate_n", what);
    check_int(sphstab_growth_factor_n(s, M, th, 1, g[1], 1), SPHSTAB_OK, "%s: factor_n", what);
    check_int(sphstab_growth_semidiscrete_n(s, M, th, 1, g[2], 1), SPHSTAB_OK, "%s: semi_n", what);
    for (i = 0; i < M; i++) {
      sphstab_growth_rate(s, th[i], &g1);
      check_true(same(g[0][i], g1), "%s: path %d rate_n mode %zu", what, lanes, i);
      sphstab_growth_factor(s, th[i], &g1);
      check_true(same(g[1][i], g1), "%s: path %d factor_n mode %zu", what, lanes, i);
      sphstab_growth_semidiscrete(s, th[i], &g1);
      check_true(same(g[2][i], g1), "%s: path %d semi_n mode %zu", what, lanes, i);
    }
    /* (A factor may overflow, EDOM: then the statuses must agree, and the
     * modes before the failure, the rest being left as set here.) */
    memset(ge, 0, sizeof ge);
    est[0] = sphstab_growth_rate_n(s, M, te, 1, ge[0], 1);
    est[1] = sphstab_growth_factor_n(s, M, te, 1, ge[1], 1);
    est[2] = sphstab_growth_semidiscrete_n(s, M, te, 1, ge[2], 1);
    for (k = 0; k < 3; k++) {
      if (lanes == SPHSTAB__LANES_PORTABLE)
        bst[k] = est[k];
      check_int(est[k], bst[k], "%s: path %d equispaced output %d status", what, lanes, k);
      for (i = 0; i < M; i++) {
        if (lanes == SPHSTAB__LANES_PORTABLE)
          base[k][i] = ge[k][i];
        check_true(same(ge[k][i], base[k][i]) &&
                       (est[k] != SPHSTAB_OK ||
                        same(ge[k][i], k == 0   ? (sphstab_growth_rate(s, te[i], &g1), g1)
                                       : k == 1 ? (sphstab_growth_factor(s, te[i], &g1), g1)
                                                : (sphstab_growth_semidiscrete(s, te[i], &g1), g1))),
                   "%s: path %d equispaced output %d mode %zu", what,
                   lanes, k, i);
      }
    }
  }
  /* Many stress states (tension to compression) at an interior theta and
   * at pi, against set_material and the per-mode call. */
  {
    double rho0[M], tk[2] = {1.234, 3.14159265358979323846};
    sphstab_scene *c = scene_or_exit(p);
    for (i = 0; i < M; i++)
      rho0[i] = p->rho0 * (0.93 + 0.14 * (double)i / M);
    for (lanes = 0; lanes < SPHSTAB__LANES_COUNT; lanes++) {
      if (sphstab__scene_set_lanes(s, lanes) != SPHSTAB_OK)
        continue;
      for (k = 0; k < 2; k++) {
        check_int(sphstab_growth_rate_materials(s, &tk[k], M, rho0, NULL, 1, g[0], 1), SPHSTAB_OK,
                  "%s: materials", what);
        for (i = 0; i < M; i++) {
          sphstab_scene_set_material(c, rho0[i], p->bulk_modulus);
          sphstab_growth_rate_k(c, &tk[k], &g1);
          check_true(same(g[0][i], g1), "%s: path %d materials state %zu", what, lanes, i);
        }
      }
    }
    sphstab_scene_free(c);
  }
  check_int(sphstab__scene_set_lanes(s, SPHSTAB__LANES_COUNT), SPHSTAB_EINVAL, "no such path");
  sphstab_scene_free(s);
  return ran;
}

/* Bad arguments of every batch form: NULL scene or arrays, a count whose
 * last mode lies beyond what a size_t addresses, and a stride that would
 * overlap a mode's several outputs with the next's are EINVAL and write
 * nothing; count 0 is OK with NULL arrays; a stride of exactly the output's
 * size is accepted. */
static void check_bad(const sphstab_params *p, const char *what)
{
  sphstab_scene *s = scene_or_exit(p);
  size_t o = sphstab_scene_order(s), d = (size_t)p->dim, huge = (size_t)-1 / 2, i;
  static double a[2 * SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
  double th[6] = {0.4, 0.5, 0.6, 1.1, 1.2, 1.3}, g[2], re[2 * SPHSTAB_MAX_ORDER],
         im[2 * SPHSTAB_MAX_ORDER], r[18], sv[18];
  for (i = 0; i < 2 * o * o; i++)
    a[i] = -7.0;
  g[0] = g[1] = -7.0;
  check_int(sphstab_amplification_kn(s, 2, NULL, d, a, o * o), SPHSTAB_EINVAL, "%s: NULL theta",
            what);
  check_int(sphstab_amplification_kn(s, 2, th, d, NULL, o * o), SPHSTAB_EINVAL, "%s: NULL a", what);
  check_int(sphstab_amplification_kn(NULL, 2, th, d, a, o * o), SPHSTAB_EINVAL, "%s: NULL scene",
            what);
  check_int(sphstab_growth_factor_kn(s, 2, th, d, NULL, 1), SPHSTAB_EINVAL, "%s: NULL factor",
            what);
  check_int(sphstab_growth_factor_kn(s, 2, NULL, d, g, 1), SPHSTAB_EINVAL, "%s: NULL theta", what);
  check_int(sphstab_amplification_kn(s, 0, NULL, d, NULL, 0), SPHSTAB_OK, "%s: count 0", what);
  check_int(sphstab_growth_factor_kn(s, 0, NULL, d, NULL, 0), SPHSTAB_OK, "%s: count 0", what);
  /* (size_t)-1 / 2 modes at a stride of 2 doubles end beyond any address. */
  check_int(sphstab_growth_factor_kn(s, huge, th, 2, g, 0), SPHSTAB_EINVAL, "%s: theta overflow",
            what);
  check_int(sphstab_growth_factor_kn(s, huge, th, 0, g, 2), SPHSTAB_EINVAL, "%s: factor overflow",
            what);
  check_int(sphstab_growth_rate_kn(s, huge, th, 2, g, 1), SPHSTAB_EINVAL, "%s: rate overflow",
            what);
  check_int(sphstab_amplification_kn(s, huge, th, 0, a, o * o), SPHSTAB_EINVAL, "%s: a overflow",
            what);
  check_int(sphstab_eigenvalues_kn(s, huge, th, 0, re, im, o), SPHSTAB_EINVAL, "%s: eig overflow",
            what);
  /* A negative count converted (SIZE_MAX, PTRDIFF_MAX / 8 + 1) at strides
   * 0, where every array would fit: refused, not 2^64 - 1 modes run. */
  check_int(sphstab_growth_rate_kn(s, (size_t)-1, th, 0, g, 0), SPHSTAB_EINVAL,
            "%s: count -1 at strides 0", what);
  check_int(sphstab_growth_rate_kn(s, (size_t)PTRDIFF_MAX / 8 + 1, th, 0, g, 0), SPHSTAB_EINVAL,
            "%s: count PTRDIFF_MAX / 8 + 1 at strides 0", what);
  check_int(sphstab_growth_rate_materials(s, th, (size_t)-1, th, NULL, 0, g, 0), SPHSTAB_EINVAL,
            "%s: materials, count -1 at strides 0", what);
  check_int(sphstab_amplification_kn(s, 2, th, d, a, o * o - 1), SPHSTAB_EINVAL, "%s: a stride",
            what);
  check_int(sphstab_eigenvalues_kn(s, 2, th, d, re, im, o - 1), SPHSTAB_EINVAL, "%s: eig stride",
            what);
  if (d > 1)
    check_int(sphstab_rs_kn(s, 2, th, d, r, sv, d * d - 1), SPHSTAB_EINVAL, "%s: rs stride", what);
  for (i = 0; i < 2 * o * o; i++)
    check_true(a[i] == -7.0, "%s: a refused call wrote a[%zu]", what, i);
  check_true(g[0] == -7.0 && g[1] == -7.0, "%s: a refused call wrote the factors", what);
  check_int(sphstab_amplification_kn(s, 1, th, 0, a, 0), SPHSTAB_OK, "%s: one mode, any stride",
            what);
  check_int(sphstab_amplification_kn(s, 2, th, d, a, o * o), SPHSTAB_OK, "%s: stride n^2", what);
  check_int(sphstab_eigenvalues_kn(s, 2, th, d, re, im, o), SPHSTAB_OK, "%s: stride n", what);
  check_int(sphstab_rs_kn(s, 2, th, d, r, sv, d * d), SPHSTAB_OK, "%s: stride dim^2", what);
  check_int(sphstab_growth_factor_kn(s, 2, th, d, g, 0), SPHSTAB_OK, "%s: one value, stride 0",
            what);
  if (d == 1) {
    check_int(sphstab_amplification_n(s, 2, th, 1, a, o * o - 1), SPHSTAB_EINVAL, "%s: _n a stride",
              what);
    check_int(sphstab_amplification_n(s, huge, th, 2, a, o * o), SPHSTAB_EINVAL, "%s: _n overflow",
              what);
    check_int(sphstab_amplification_n(s, 2, th, 1, NULL, o * o), SPHSTAB_EINVAL, "%s: _n NULL a",
              what);
    check_int(sphstab_amplification_n(s, 2, th, 1, a, o * o), SPHSTAB_OK, "%s: _n", what);
  } else {
    check_int(sphstab_amplification_n(s, 2, th, 1, a, o * o), SPHSTAB_ENOTSUP, "%s: _n in %zuD",
              what, d);
  }
  sphstab_scene_free(s);
}

/*
 * The per-mode growth calls of a 1D scene are served by the shell source's
 * growth member (lib/analysis/shells.c) where it applies: its answers and
 * statuses must be the mode path's (sphstab__mode_at, the integrator row's
 * rate or the semi-discrete rate, sphstab__growth_out) bit for bit, at
 * theta 0 and pi, over (0, pi) and beyond it, and at time steps from the
 * tiny to the huge regime of the roots.
 */
static void check_member(const sphstab_params *p, const char *what)
{
  static const double dts[] = {1e-150, 0.0371, 2.385, 1e150};
  static const int outs[] = {SPHSTAB__OUT_RATE, SPHSTAB__OUT_FACTOR, SPHSTAB__OUT_SEMI};
  size_t id, i, k;
  for (id = 0; id < sizeof dts / sizeof dts[0]; id++) {
    sphstab_params q = *p;
    sphstab_scene *s;
    q.dt = dts[id];
    if ((s = sphstab_scene_alloc(&q, NULL)) == NULL)
      continue; /* a dt the plan refuses (units) */
    for (i = 0; i <= 40; i++) {
      double t = 3.14159265358979323846 * (double)i / 40.0 * (i % 4 == 3 ? 1.7 : 1.0);
      for (k = 0; k < 3; k++) {
        sphstab__mode md;
        double got = -1.0, want = -1.0, g;
        int sg, sw;
        if (outs[k] == SPHSTAB__OUT_RATE)
          sg = sphstab_growth_rate_k(s, &t, &got);
        else if (outs[k] == SPHSTAB__OUT_FACTOR)
          sg = sphstab_growth_factor_k(s, &t, &got);
        else
          sg = sphstab_growth_semidiscrete_k(s, &t, &got);
        if ((sw = sphstab__mode_at(s, &t, SPHSTAB__MODE_RATE, &md)) == SPHSTAB_OK &&
            (sw = outs[k] == SPHSTAB__OUT_SEMI ? sphstab__mode_semi(&md, &g)
                                               : sphstab__mode_rate(s->it, &md, s->q.dt, &g)) ==
                SPHSTAB_OK)
          sw = sphstab__growth_out(s, outs[k], g, &want);
        check_int(sg, sw, "%s: dt %g theta %zu/40 output %zu status", what, dts[id], i, k);
        check_true(same(got, want), "%s: dt %g theta %zu/40 output %zu: %.17g, mode path %.17g",
                   what, dts[id], i, k, got, want);
      }
    }
    sphstab_scene_free(s);
  }
}

/* The batch forms over every count from 1 to 80 (whole blocks of the
 * lanes, a last block partly filled, a few modes after them), thetas 0
 * and pi among them and, for every third count, a NaN: each answer the
 * per-mode call's bits, the per-mode loop's status, and nothing written
 * after the failing mode. */
static void check_counts(void)
{
  typedef int (*one_fn)(const sphstab_scene *, double, double *);
  typedef int (*n_fn)(const sphstab_scene *, size_t, const double *, size_t, double *, size_t);
  static const one_fn one[] = {sphstab_growth_rate, sphstab_growth_factor,
                               sphstab_growth_semidiscrete};
  static const n_fn many[] = {sphstab_growth_rate_n, sphstab_growth_factor_n,
                              sphstab_growth_semidiscrete_n};
  sphstab_params p;
  sphstab_scene *s;
  double th[80], g[80];
  size_t count, i, f;
  sphstab_params_init(&p);
  p.h = 1.7;
  p.alpha = 0.4;
  s = scene_or_exit(&p);
  for (count = 1; count <= 80; count++)
    for (f = 0; f < 3; f++) {
      int st, want = SPHSTAB_OK, ok = 1;
      size_t stop = count;
      for (i = 0; i < count; i++) {
        th[i] = 3.14159265358979323846 * (double)((i * 7 + count) % 41) / 40.0;
        g[i] = -7.0;
      }
      if (count % 3 == 0)
        th[stop = count * 5 / 7] = NAN; /* (below count) */
      st = many[f](s, count, th, 1, g, 1);
      for (i = 0; i < count; i++) {
        double g1 = -7.0;
        if (i < stop) {
          int st1 = one[f](s, th[i], &g1);
          ok &= st1 == SPHSTAB_OK;
        } else if (i == stop) {
          want = SPHSTAB_EDOM;
        }
        ok &= same(g[i], g1);
      }
      check_int(st, want, "count %zu form %zu: status", count, f);
      check_true(ok, "count %zu form %zu: the per-mode bits, nothing after a failure", count, f);
    }
  sphstab_scene_free(s);
}

/* R that is not zero in the scene's units but underflows in the
 * caller's (a subnormal alpha: the fuzzer's scene, Tait, neighbour
 * density, rho0 = K = 2048.5): rs_k refuses it as rs_kn does (EDOM:
 * the largest entry is not representable), where it had returned 0, and
 * every other mode gives the same bits both ways. */
static void check_underflow(void)
{
  static const double alphas[4] = {4.9406564584124654e-324, 0x1p-1060, 1e-310, 1e-300};
  sphstab_params p;
  size_t ia, i;
  sphstab_params_init(&p);
  p.dx = 0.5;
  p.h = 1.1;
  p.mass = 1.1473214285714286;
  p.rho0 = p.bulk_modulus = 2048.5;
  p.eos = SPHSTAB_EOS_TAIT;
  p.density = SPHSTAB_DENSITY_NEIGHBOUR;
  p.dt = 0.090625000000000011;
  for (ia = 0; ia < 4; ia++) {
    sphstab_scene *s;
    double th[NT], r[NT], sv[NT];
    int st;
    p.alpha = alphas[ia];
    s = scene_or_exit(&p);
    for (i = 0; i < NT; i++) {
      th[i] = 2.8588493147667116 * (double)(i + 1) / NT;
      r[i] = sv[i] = -7.0;
    }
    st = sphstab_rs_kn(s, NT, th, 1, r, sv, 1);
    for (i = 0; i < NT; i++) {
      double r1 = -7.0, s1 = -7.0;
      int st1 = sphstab_rs_k(s, &th[i], &r1, &s1);
      if (st1 != SPHSTAB_OK) {
        check_int(st, st1, "alpha %g: rs_kn's status is the first failing mode's (%zu)",
                  p.alpha, i);
        break;
      }
      check_true(same(r[i], r1) && same(sv[i], s1), "alpha %g, mode %zu: the same bits",
                 p.alpha, i);
    }
    if (ia == 0)
      check_int(sphstab_rs_k(s, &th[NT - 1], r, sv), SPHSTAB_EDOM,
                "alpha %g: R underflows in the caller's units", p.alpha);
    sphstab_scene_free(s);
  }
}

int main(void)
{
  static const sphstab_lattice lats[] = {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL,
                                         SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC,
                                         SPHSTAB_LATTICE_FCC};
  size_t ik, f, d, il;
  char what[96];
  sphstab_params p;
  int st;
  test_begin("batch calls = per-mode calls, 1D: bit for bit (the _kn and _n forms, equispaced theta included); every kernel, form, density");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (f = 0; f < 4; f++)
      for (d = 0; d < 3; d++) {
        sphstab_params_init(&p);
        p.kernel = sphstab_kernel_get(ik);
        p.form = (sphstab_form)f;
        p.density = (sphstab_density)d;
        p.h = 1.37;
        p.alpha = f % 2 ? 0.31 : 0.0;
        snprintf(what, sizeof what, "%s form %zu density %zu", sphstab_kernel_name(p.kernel), f, d);
        check_1d(&p, what);
        check_kn(&p, what);
      }
  test_end();
  test_begin("batch calls = per-mode calls, 1D: R underflowing in the caller's units refused by "
             "both");
  check_underflow();
  test_end();
  test_begin("1D per-mode growth (the shell source's growth member) = the mode path bit for bit, "
             "statuses included: every kernel, form, density, leapfrog and KDK, dt from 1e-150 "
             "to 1e150");
  for (ik = 0; ik < sphstab_kernel_count(); ik++)
    for (f = 0; f < 4; f++)
      for (d = 0; d < 3; d++) {
        int ig;
        for (ig = 0; ig < 2; ig++) {
          sphstab_params_init(&p);
          p.kernel = sphstab_kernel_get(ik);
          p.form = (sphstab_form)f;
          p.density = (sphstab_density)d;
          p.h = f % 2 ? 2.385 : 1.37;
          p.alpha = (f + d) % 2 ? 0.31 : 0.0;
          p.rho0 = d % 2 ? 1.02 : 0.985;
          p.integrator = ig ? SPHSTAB_INTEGRATOR_KDK : SPHSTAB_INTEGRATOR_LEAPFROG;
          snprintf(what, sizeof what, "%s form %zu density %zu integrator %d",
                   sphstab_kernel_name(p.kernel), f, d, ig);
          check_member(&p, what);
        }
      }
  test_end();
  test_begin("1D batch loops, every vector path the CPU runs (portable, AVX2, AVX-512): the per-mode "
             "bits of modes and of stress states; every kernel, form, density, tension and "
             "compression, 1 to 24 shells");
  {
    static const double hs[] = {0.61, 1.37, 2.385, 11.7};
    static const char *names[] = {"portable", "AVX2", "AVX-512"};
    int skipped[SPHSTAB__LANES_COUNT] = {0}, l;
    size_t ih;
    for (ik = 0; ik < sphstab_kernel_count(); ik++)
      for (f = 0; f < 4; f++)
        for (d = 0; d < 3; d++)
          for (ih = 0; ih < sizeof hs / sizeof hs[0]; ih++) {
            sphstab_params_init(&p);
            p.kernel = sphstab_kernel_get(ik);
            p.form = (sphstab_form)f;
            p.density = (sphstab_density)d;
            p.h = hs[ih];
            p.alpha = (f + ih) % 2 ? 0.31 : 0.0;
            p.rho0 = ih % 2 ? 1.02 : 0.985; /* compression, tension */
            snprintf(what, sizeof what, "%s form %zu density %zu h %g", sphstab_kernel_name(p.kernel),
                     f, d, p.h);
            check_lanes(&p, what, skipped);
          }
    for (l = 0; l < SPHSTAB__LANES_COUNT; l++)
      if (skipped[l])
        printf("  the %s path was skipped: this CPU lacks its instructions\n", names[l]);
  }
  test_end();
  test_begin("batch calls = per-mode calls bit for bit, 2D/3D: every lattice, summation and continuity");
  for (il = 0; il < 5; il++)
    for (d = 1; d < 3; d++) {
      sphstab_params_init(&p);
      p.dim = il < 2 ? 2 : 3;
      p.lattice = lats[il];
      p.h = 1.21;
      p.form = SPHSTAB_FORM_SYMMETRIC;
      p.density = (sphstab_density)d;
      p.alpha = d == 2 ? 0.4 : 0.0;
      snprintf(what, sizeof what, "lattice %zu density %zu", il, d);
      check_kn(&p, what);
    }
  test_end();
  test_begin("batch calls: NULL arrays, counts beyond memory and overlapping strides are EINVAL, "
             "count 0 is OK, a failing mode stops the batch");
  for (d = 1; d <= 3; d++) {
    size_t it;
    for (it = 0; it < SPHSTAB_INTEGRATOR_COUNT; it++) {
      sphstab_params_init(&p);
      p.dim = (int)d;
      p.density = d == 1 ? SPHSTAB_DENSITY_NEIGHBOUR : SPHSTAB_DENSITY_CONTINUITY;
      p.integrator = (sphstab_integrator)it;
      p.h = 1.21;
      if (sphstab_params_check(&p) == SPHSTAB_ENOTSUP)
        continue; /* an integrator the analysis does not take (the integrator's only) */
      snprintf(what, sizeof what, "%zuD integrator %zu", d, it);
      check_bad(&p, what);
    }
  }
  sphstab_params_init(&p);
  {
    sphstab_scene *s = scene_or_exit(&p);
    double th[3] = {0.5, NAN, 1.0}, g[3] = {-1, -1, -1};
    check_int(sphstab_growth_rate_n(s, 3, NULL, 1, g, 1), SPHSTAB_EINVAL, "NULL theta");
    check_int(sphstab_growth_rate_n(NULL, 3, th, 1, g, 1), SPHSTAB_EINVAL, "NULL scene");
    check_int(sphstab_growth_rate_n(s, 0, NULL, 1, NULL, 1), SPHSTAB_OK, "count 0");
    st = sphstab_growth_rate_n(s, 3, th, 1, g, 1);
    check_int(st, SPHSTAB_EDOM, "NaN theta");
    check_true(g[0] != -1 && g[2] == -1, "modes before the failure written, after it not");
    sphstab_scene_free(s);
  }
  test_end();
  test_begin("batch calls over every count to 80: the per-mode bits and statuses, nothing written after a failure");
  check_counts();
  test_end();
  test_begin("materials batch: extreme and invalid states give the status of set_material and the per-mode call");
  {
    static const double st_rho0[] = {1.0, 1e-300, 1e300, 1.0, 1.0, NAN, -1.0, 1.0, 1e150};
    static const double st_K[] = {1.0, 1.0, 1.0, 1e-300, 1e300, 1.0, 1.0, INFINITY, 1e150};
    size_t is, id;
    for (id = 0; id < 2; id++)
      for (is = 0; is < sizeof st_K / sizeof st_K[0]; is++) {
        double t[3] = {2.5, 0.7, 0.3}, g = -1.0, g1 = -2.0;
        int sb, sm;
        sphstab_scene *s, *c;
        sphstab_params_init(&p);
        if (id == 1) {
          p.dim = 2;
          p.lattice = SPHSTAB_LATTICE_SQUARE;
          p.density = SPHSTAB_DENSITY_SUMMATION;
        }
        p.alpha = 0.5;
        s = scene_or_exit(&p);
        c = scene_or_exit(&p);
        sb = sphstab_growth_rate_materials(s, t, 1, &st_rho0[is], &st_K[is], 1, &g, 1);
        sm = sphstab_scene_set_material(c, st_rho0[is], st_K[is]);
        if (sm == SPHSTAB_OK)
          sm = sphstab_growth_rate_k(c, t, &g1);
        check_int(sb, sm, "dim %zu state %zu: status", id + 1, is);
        if (sb == SPHSTAB_OK && sm == SPHSTAB_OK)
          check_true(same(g, g1), "dim %zu state %zu: rate %g, per-mode %g", id + 1, is, g, g1);
        sphstab_scene_free(s);
        sphstab_scene_free(c);
      }
  }
  test_end();
  return check_summary();
}
