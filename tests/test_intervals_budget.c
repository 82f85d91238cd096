/* test_intervals_budget.c: sphstab_stable_intervals along h/dx bounds its re-plans: the first changes located to 1e-10 of the range, later ones to the budget's step, every reported end a point where the verdict holds. */
#include <stdio.h>

#include "cases.h"
#include "check.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * The scene: Wendland C2, the neighbour density, zero strain, viscous, on
 * h/dx in [0.6, 12], where the verdict changes 25 times (13 intervals):
 * more than the 8 changes that the h/dx axis' budget of 320 bisection
 * re-plans locates to 1e-10 (hi - lo).  The oracle is the verdict itself
 * at a point (sphstab_stability on a fresh scene, not the intervals'
 * walk): each reported end must be good (not unstable, dt <= dt_max);
 * each of the first 8 changes must be tight (the point EDGE_TOL (hi - lo)
 * beyond it, on the bad side, is bad); and every change must be within a
 * sample spacing (hi - lo) / 64 of a bad point.  EDGE_TOL 4e-10: the
 * bisection's 1e-10 and the rounding of h = x dx.  The re-plans are
 * counted with a user kernel of the same function (its calls at q = 0).
 * Before the fix (integrate2) every change was bisected 40 times (1026
 * plans here; 65 + 40 x 64 at worst, hours in 3D); now at most 65 + 320.
 */

#define EDGE_TOL 4e-10

/* Wendland C2's 1D function as a user kernel whose f counts its calls at
 * q = 0: a 1D plan takes f(0) twice (W(0), and the first of the round-off
 * floor's samples) and a search never, so the count over 2 is the number
 * of plans. */
static long zero_calls;
static double wc2(double q, void *data)
{
  (void)data;
  if (q == 0.0)
    zero_calls++;
  return q < 2.0 ? pow(1.0 - 0.5 * q, 3.0) * (1.0 + 1.5 * q) : 0.0;
}
static double wc2d(double q, void *data)
{
  (void)data;
  return q < 2.0 ? -3.75 * q * pow(1.0 - 0.5 * q, 2.0) : 0.0;
}
static double wc2dd(double q, void *data)
{
  (void)data;
  return q < 2.0 ? -3.75 * (1.0 - 0.5 * q) * (1.0 - 1.5 * q) : 0.0;
}

static sphstab_params base(void)
{
  sphstab_params p;
  sphstab_scene *sc;
  tc_base(&p, sphstab_kernel_find("wendland-c2"), 1, SPHSTAB_LATTICE_DEFAULT, 1.3, 0.5,
          SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_NEIGHBOUR);
  sc = scene_or_exit(&p);
  tc_strain(&p, sphstab_scene_density(sc), 0.0);
  sphstab_scene_free(sc);
  p.dt = 0.01;
  return p;
}

/* 1 if the scene at h/dx x is good (the map cell's stable or marginal). */
static int good(double x)
{
  sphstab_params p = base();
  sphstab_scene *sc;
  sphstab_verdict v;
  double dtm;
  int g;
  p.h = x * p.dx;
  sc = scene_or_exit(&p);
  g = sphstab_stability(sc, &v, &dtm) == SPHSTAB_OK && v != SPHSTAB_UNSTABLE && p.dt <= dtm;
  sphstab_scene_free(sc);
  return g;
}

int main(int argc, char **argv)
{
  const double lo = 0.6, hi = 12.0, spacing = (hi - lo) / 64.0;
  sphstab_params p = base();
  double b[128];
  size_t n = 0, i, changes = 0;
  (void)check_tier(argc, argv);
  test_begin("stable_intervals along h/dx: the budget's ends good, the first 8 tight");
  check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_H_OVER_DX, lo, hi, b, 64, &n), SPHSTAB_OK,
            "stable_intervals");
  check_true(n >= 9 && n <= 64, "%zu intervals (more than 8 changes)", n);
  for (i = 0; i < 2 * n && i < 128; i++) {
    double x = b[i], out = i % 2 == 0 ? -1.0 : 1.0; /* the bad side of the end */
    int inner = x > lo && x < hi, tight;
    check_true(good(x), "end %zu (h/dx %.12g) is good", i, x);
    if (!inner)
      continue;
    changes++;
    tight = !good(x + out * EDGE_TOL * (hi - lo));
    if (changes <= 8)
      check_true(tight, "change %zu (h/dx %.12g) located to 1e-10 of the range", changes, x);
    check_true(tight || !good(x + out * spacing), "change %zu (h/dx %.12g) within a spacing",
               changes, x);
  }
  check_true(changes > 8, "%zu changes", changes);
  test_end();

  test_begin("stable_intervals along h/dx: at most 65 + 320 re-plans");
  {
    sphstab_kernel_def def = {"wc2-counting", 2.0, wc2, wc2d, wc2dd, {0.625, 0, 0}, NULL};
    sphstab_kernel *k = sphstab_kernel_alloc(&def, NULL);
    size_t n2 = 0;
    long plans;
    check_true(k != NULL, "the counting kernel");
    p.kernel = k;
    zero_calls = 0;
    check_int(sphstab_stable_intervals(&p, SPHSTAB_AXIS_H_OVER_DX, lo, hi, b, 64, &n2), SPHSTAB_OK,
              "stable_intervals");
    plans = zero_calls / 2;
    check_true(n2 == n, "the same %zu intervals as the built-in kernel's %zu", n2, n);
    check_true(plans > 65 && plans <= 65 + 320 + 1, "%ld plans (at most 65 + 320 and p's own)",
               plans);
    sphstab_kernel_free(k);
  }
  test_end();
  return check_summary();
}
