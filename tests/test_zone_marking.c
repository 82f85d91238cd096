/* test_zone_marking.c: the zone grid's points are the cells of its box that lie in the lattice's wedge and the Brillouin zone, as the rule states them, cell by cell, for every 2D/3D lattice and kernel supports up to the grid's cap. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cases.h"
#include "check.h"
#include "analysis/source.h" /* white-box: sphstab__nd_zone */
#include "core/internal.h"   /* white-box: the plan's box, spacing and index */
#include "kernel/lattice.h"  /* white-box: the wedge's half-spaces */
#include "sphstab.h"

/*
 * What is independent of the code under test: the rule of
 * lib/analysis/zonegrid.c's comment, applied to every cell of the box the
 * plan chose (its spacing hk and extent are the plan's: the test checks
 * which cells are points, not how many the grid should have):
 * k = (i0, i1, i2) hk is a point when k != 0, every wedge normal w has
 * w.k >= 0 or w.k >= -1e-12 |k| (the rule's tolerance), and every
 * reciprocal vector G = sum c_i b_i, c_i in {-1, 0, 1}, has
 * k.G <= |G|^2 (1 + 1e-12) / 2.  The plan marks a row's cells by in_zone
 * only between the bounds its planes give, the others outside; here every
 * cell takes the whole rule, its sums in the plan's order (so that a
 * cell on a plane, which the tolerance keeps, is judged alike), and the
 * expected difference is none: the index of every cell (the point's
 * number, in the box's order, or -1) and the count.
 */

#define TOL 1e-12

/* x.y over the first d components, in the order 0 .. d - 1. */
static double dotd(int d, const double *x, const double *y)
{
  double sum = 0.0;
  int a;
  for (a = 0; a < d; a++)
    sum += x[a] * y[a];
  return sum;
}

static int in_rule(const sphstab__ndplan *nd, const sphstab__lattice *L, const double *k)
{
  int d = nd->d, c[3], i, a;
  double norm = sqrt(dotd(d, k, k));
  for (i = 0; i < (int)L->nwedge; i++) /* the wedge: w.k >= -TOL |k| */
    if (!(dotd(d, L->wedge[i], k) >= -TOL * norm))
      return 0;
  for (c[0] = -1; c[0] <= 1; c[0]++) /* the zone: k.G <= |G|^2 (1 + TOL) / 2 */
    for (c[1] = -(d > 1); c[1] <= (d > 1); c[1]++)
      for (c[2] = -(d > 2); c[2] <= (d > 2); c[2]++) {
        double G[3];
        for (a = 0; a < 3; a++)
          G[a] = c[0] * nd->recip[0][a] + c[1] * nd->recip[1][a] + c[2] * nd->recip[2][a];
        if ((c[0] | c[1] | c[2]) != 0 && dotd(d, k, G) > 0.5 * dotd(d, G, G) * (1.0 + TOL))
          return 0;
      }
  return 1;
}

static void check_scene(const sphstab_params *p, const char *what)
{
  const sphstab__lattice *L = sphstab__lattice_get(p->lattice);
  const sphstab__ndplan *nd;
  sphstab_scene *sc;
  size_t cells, c, nz = 0, bad = 0;
  int st;
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL) {
    check_true(0, "%s: scene: %s", what, sphstab_strerror(st));
    return;
  }
  if ((st = sphstab__nd_zone(sc)) != SPHSTAB_OK) {
    check_true(0, "%s: the zone grid's plan: %s", what, sphstab_strerror(st));
    sphstab_scene_free(sc);
    return;
  }
  nd = sc->nd;
  cells = nd->box[0] * nd->box[1] * nd->box[2];
  for (c = 0; c < cells; c++) {
    double k[3] = {(double)(c % nd->box[0]) * nd->hk,
                   (double)(c / nd->box[0] % nd->box[1]) * nd->hk,
                   (double)(c / nd->box[0] / nd->box[1]) * nd->hk};
    long want = c != 0 && in_rule(nd, L, k) ? (long)nz++ : -1;
    bad += nd->index[c] != want;
  }
  check_true(bad == 0 && nz == nd->nzone, "%s: %zu cells, %zu points (the plan's %zu), %zu differ",
             what, cells, nz, nd->nzone, bad);
  sphstab_scene_free(sc);
}

int main(void)
{
  /* h/dx from one shell to beyond the grid's cap (the 3D grids reach it
   * near 2, the 2D ones near 5), where the plan widens its spacing. */
  static const double hdx[] = {0.6, 1.0, 1.3, 1.7, 2.1, 2.6, 3.0, 4.4, 6.0};
  size_t i, j;
  test_begin("the zone grid's points: the box's cells in the wedge and the zone, cell by cell "
             "(every 2D/3D lattice, h/dx 0.6 to 6 in 2D, to 3 in 3D)");
  for (i = 0; i < TC_NLAT; i++)
    for (j = 0; j < sizeof hdx / sizeof hdx[0]; j++) {
      const tc_lattice *L = &tc_lattices[i];
      char what[96];
      sphstab_params p;
      if (L->dim == 3 && hdx[j] > 3.0)
        continue; /* (a longer run, the same code) */
      tc_base(&p, sphstab_kernel_find("cubic"), L->dim, L->l, hdx[j], 0.0, SPHSTAB_FORM_SYMMETRIC,
              SPHSTAB_DENSITY_SUMMATION);
      snprintf(what, sizeof what, "%s h/dx %g", L->name, hdx[j]);
      check_scene(&p, what);
    }
  test_end();
  return check_summary();
}
