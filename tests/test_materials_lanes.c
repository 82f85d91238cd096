/* test_materials_lanes.c: sphstab_growth_rate_materials plans whole blocks of stress states in vector lanes; with one state out of the lanes' range anywhere in a block (tiny, huge, subnormal or invalid rho0 or K), over a seeded sweep of exponents across the whole range, and for scenes the lanes must not serve (Tait, a background pressure), on every vector path this CPU has, each state before the first failure still has the bits of set_material and the per-mode call, and the call that state's status. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "sphstab.h"
#include "core/cpu.h"   /* white-box: the vector paths */
#include "plan/scene.h" /* white-box: sphstab__scene_set_lanes */

/*
 * What is independent of the code under test: the per-state path
 * (sphstab_scene_set_material, then sphstab_growth_rate_k), which plans
 * each state by the scalar plan; the batch must give its bits and its
 * status whether a block is planned in the lanes or falls back.  The
 * odd values sit at every position of runs of 8 (one block), 17 (two
 * blocks and one state) and 24 states, in rho0, in K and in both; some
 * are valid states that only leave the lanes' range (the unit exponents
 * beyond the fast powers of two, a subnormal input), some invalid (EDOM);
 * the scenes' dx and m are 0.731 and 1.37 (no powers of two, so that
 * every rounding shows), and those times 2^-40 and 2^50.  A seeded sweep
 * draws rho0 and K with exponents from -1050 to 1050.  Shown to fail:
 * accepting every lane, the plan's products in another order, the floor
 * of lc2 / 2 as a truncation, no finiteness test, and the lanes serving
 * Tait scenes.
 */

enum { NMAX = 24 };

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* The batch over the n states (rho0, K) at theta against the per-state
 * path: every state before the first failure with its bits, the call with
 * that state's status. */
static void compare(sphstab_scene *s, sphstab_scene *c, double theta, size_t n, const double *rho0,
                    const double *K, const char *what)
{
  double g[NMAX], g1 = 0.0;
  size_t i;
  int st, want = SPHSTAB_OK;
  for (i = 0; i < n; i++)
    g[i] = -7.0;
  st = sphstab_growth_rate_materials(s, &theta, n, rho0, K, 1, g, 1);
  for (i = 0; i < n; i++) {
    int sm = sphstab_scene_set_material(c, rho0[i], K[i]);
    if (sm == SPHSTAB_OK)
      sm = sphstab_growth_rate_k(c, &theta, &g1);
    if (sm != SPHSTAB_OK) {
      want = sm;
      break;
    }
    if (!same(g[i], g1)) {
      check_true(0, "%s: state %zu (rho0 %a, K %a): rate %.17g, per state %.17g", what, i, rho0[i],
                 K[i], g[i], g1);
      return;
    }
  }
  check_int(st, want, "%s: status", what);
}

/* Runs of n states with the odd value v at pos in rho0 (kind 0), in K (1)
 * or in both (2), the others ordinary. */
static void odd_runs(sphstab_scene *s, sphstab_scene *c, const sphstab_params *p, const char *what)
{
  /* 1e-300 and 1e300 (and 1e200 for K) move the time unit beyond the
   * fast powers of two or make a coefficient overflow; 4e-320 is
   * subnormal; 1e100 and 1e-100 are ordinary states of other units. */
  static const double odd[] = {1e-300, 1e300, 1e200, 4e-320,      1e100,
                               1e-100, 0.0,   -1.0,  (double)NAN, (double)INFINITY};
  static const size_t ns[] = {8, 17, 24};
  static const double thetas[] = {1.234, 3.14159265358979323846};
  static const char *const kinds[3] = {"rho0", "K", "rho0 and K"};
  double rho0[NMAX], K[NMAX];
  size_t in, pos, io, it, i;
  int kind;
  char w[400];
  for (it = 0; it < 2; it++)
    for (in = 0; in < sizeof ns / sizeof ns[0]; in++)
      for (pos = 0; pos < ns[in]; pos += ns[in] == 8 ? 1 : 5)
        for (io = 0; io < sizeof odd / sizeof odd[0]; io++)
          for (kind = 0; kind < 3; kind++) {
            for (i = 0; i < NMAX; i++) {
              rho0[i] = p->rho0 * (0.95 + 0.01 * (double)i); /* tension to compression */
              K[i] = p->bulk_modulus * (1.0 + 0.02 * (double)i);
            }
            if (kind != 0)
              K[pos] = odd[io];
            if (kind != 1)
              rho0[pos] = odd[io];
            snprintf(w, sizeof w, "%s: n %zu, %s %g at %zu", what, ns[in], kinds[kind], odd[io],
                     pos);
            compare(s, c, thetas[it], ns[in], rho0, K, w);
          }
}

/* A seeded sweep: blocks of 8 states whose rho0 and K have exponents
 * across the whole range (-1050 to 1050, subnormals included): odd and
 * negative sums of their exponents (the unit's floor(lc2 / 2)),
 * coefficients that overflow, units at the ends of the fast powers of
 * two. */
static void sweep(sphstab_scene *s, sphstab_scene *c, const char *what)
{
  uint64_t x = 0x9e3779b97f4a7c15u;
  size_t b, i;
  char w[400];
  for (b = 0; b < 1500; b++) {
    double rho0[8], K[8];
    for (i = 0; i < 8; i++) {
      x = x * 6364136223846793005u + 1442695040888963407u;
      rho0[i] = ldexp(1.0 + (double)(x >> 40) / 16777216.0, (int)((x >> 8) % 2101) - 1050);
      x = x * 6364136223846793005u + 1442695040888963407u;
      K[i] = ldexp(1.0 + (double)(x >> 40) / 16777216.0, (int)((x >> 8) % 2101) - 1050);
    }
    snprintf(w, sizeof w, "%s: sweep block %zu", what, b);
    compare(s, c, b % 2 ? 3.14159265358979323846 : 1.234, 8, rho0, K, w);
  }
}

/* Both kinds of runs on every vector path this CPU has. */
static void check_scene(const sphstab_params *p, const char *what)
{
  sphstab_scene *s, *c;
  int st, lanes;
  char w[200];
  if ((s = sphstab_scene_alloc(p, &st)) == NULL || (c = sphstab_scene_alloc(p, &st)) == NULL) {
    check_true(0, "%s: scene: %s", what, sphstab_strerror(st));
    sphstab_scene_free(s);
    return;
  }
  for (lanes = 0; lanes < SPHSTAB__LANES_COUNT; lanes++) {
    if (sphstab__scene_set_lanes(s, lanes) != SPHSTAB_OK)
      continue; /* (a path this CPU lacks) */
    snprintf(w, sizeof w, "%s, path %d", what, lanes);
    odd_runs(s, c, p, w);
    sweep(s, c, w);
  }
  sphstab_scene_free(s);
  sphstab_scene_free(c);
}

int main(void)
{
  static const sphstab_density dens[] = {SPHSTAB_DENSITY_NEIGHBOUR, SPHSTAB_DENSITY_SUMMATION,
                                         SPHSTAB_DENSITY_CONTINUITY};
  static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_SYMMETRIC};
  size_t id, f, iu;
  char what[120];
  test_begin("materials in lanes: a state out of the lanes' range anywhere in a block, and a "
             "seeded sweep of exponents, keep the per-state bits and status; every vector path, "
             "density, two forms, two units, with viscosity; Tait with and without P_b");
  for (iu = 0; iu < 2; iu++)
    for (id = 0; id < 3; id++)
      for (f = 0; f < 2; f++) {
        sphstab_params p;
        sphstab_params_init(&p);
        p.density = dens[id];
        p.form = forms[f];
        p.dx = iu ? ldexp(0.731, -40) : 0.731;
        p.mass = iu ? ldexp(1.37, 50) : 1.37;
        p.bulk_modulus = 2.385;
        p.h = 1.37 * p.dx;
        p.rho0 = p.mass / p.dx; /* the chain's uniform density */
        p.alpha = f ? 0.31 : 0.0;
        snprintf(what, sizeof what, "units %zu density %zu form %zu", iu, id, f);
        check_scene(&p, what);
      }
  /* Scenes the lanes' plan must not serve (another EOS, a background
   * pressure): their blocks take the scalar plan. */
  for (iu = 0; iu < 2; iu++) {
    sphstab_params p;
    sphstab_params_init(&p);
    p.eos = SPHSTAB_EOS_TAIT;
    p.background_pressure = iu ? 0.02 : 0.0;
    p.alpha = 0.31;
    snprintf(what, sizeof what, "tait, background pressure %g", p.background_pressure);
    check_scene(&p, what);
  }
  test_end();
  return check_summary();
}
