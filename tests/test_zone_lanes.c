/* test_zone_lanes.c: the lattice sums of several wave vectors at once (sphstab__ksums_eval_points, the zone grid's plan: points in vector lanes) equal the one-point sums bit for bit, on every vector path this CPU has, for every 2D/3D lattice, with and without viscosity and remedies. */
#include <stdlib.h>
#include <string.h>

#include "cases.h"
#include "check.h"
#include "sphstab.h"
#include "analysis/phases.h" /* white-box: the grid's factor rows */
#include "analysis/source.h" /* white-box: sphstab__ksums_eval_points, _eval_v */
#include "core/cpu.h"
#include "core/internal.h"
#include "plan/scene.h" /* white-box: sphstab__scene_set_lanes */

/*
 * What is independent of the code under test: the one-point sums
 * (sphstab__ksums_eval_v, the path every mode outside the zone grid
 * takes, held against long double by test_phases and the oracle tests).
 * The lanes do the same IEEE operations in the same order on each point,
 * so the expected difference is none: every field of every point is
 * compared bit for bit (memcmp of the struct, which holds doubles only).
 * The points: the zone grid the plan itself filled through the lanes
 * (all of them: sphstab__nd_zone, the plan a search makes first), and a set of wave vectors chosen
 * to stress the phases (0 and tiny components, |k| dx = 1e-12, the zone corners, random ones), 4 n
 * + 1 .. 4 n + 3 of them so that the lanes' tail takes the one-point path, on each vector path
 * (portable, AVX2, AVX-512 where present); and the points of a small
 * grid with their factor rows planned (phases.h), the stress points, off
 * that grid, among them.
 */

#define NPT 23

/* The NPT stress points of a d-dimensional scene into k (random ones
 * over [-3.2, 3.2)^d, then the special ones). */
static void fill_points(int d, double (*k)[3])
{
  unsigned long long x = 2385;
  int i, a;
  for (i = 0; i < NPT; i++)
    for (a = 0; a < 3; a++)
      k[i][a] = a < d ? 3.2 * (2.0 * tc_random(&x) - 1.0) : 0.0;
  k[0][0] = 1e-12; /* the long wave along an axis */
  for (a = 1; a < 3; a++)
    k[0][a] = 0.0;
  for (a = 0; a < d; a++) {
    k[1][a] = 1e-12 * (a + 1);       /* off the axis */
    k[2][a] = 3.141592653589793;     /* a zone corner */
    k[3][a] = a == 0 ? 1e-300 : 0.5; /* a component near the bottom of the range */
  }
}

/* The sums of the n points k through the lanes against one at a time. */
static void check_points(const sphstab_scene *sc, const double (*k)[3], size_t n, int visc,
                         const sphstab__phase_rows *rows, const char *what, int path)
{
  sphstab__ksums *u = (sphstab__ksums *)calloc(n, sizeof *u);
  size_t i;
  if (u == NULL) {
    check_true(0, "%s: out of memory", what);
    return;
  }
  sphstab__ksums_eval_points(sc, k, n, visc, rows, u, NULL);
  for (i = 0; i < n; i++) {
    sphstab__ksums one;
    sphstab__ksums_eval_v(sc, k[i], visc, &one, NULL);
    if (memcmp(&one, &u[i], sizeof one) != 0) {
      check_true(0, "%s: path %d visc %d%s: point %zu of %zu differs from its one-point sums", what,
                 path, visc, rows != NULL ? " (rows)" : "", i, n);
      free(u);
      return;
    }
  }
  check_true(1, "%s: path %d visc %d%s: %zu points", what, path, visc,
             rows != NULL ? " (rows)" : "", n);
  free(u);
}

/* The points i h (i_a < 4 on each axis, h = 0.37) and the stress points k
 * through the lanes with the grid's factor rows. */
static void check_rows(const sphstab_scene *sc, const double (*k)[3], const char *what, int path)
{
  static double g[64 + NPT][3];
  const size_t n4[3] = {4, 4, 4};
  sphstab__phase_rows rows;
  size_t n = 0, i, c;
  int d = sc->nd->d, a;
  for (c = 0; c < ((size_t)1 << (2 * d)); c++, n++)
    for (a = 0; a < 3; a++)
      g[n][a] = a < d ? (double)((c >> (2 * a)) & 3) * 0.37 : 0.0;
  for (i = 0; i < NPT; i++, n++)
    memcpy(g[n], k[i], sizeof g[n]);
  if (sphstab__phase_rows_plan(sc->nd, 0.37, n4, &rows) != SPHSTAB_OK) {
    check_true(0, "%s: the rows' plan", what);
    return;
  }
  check_points(sc, (const double(*)[3])g, n, 0, &rows, what, path);
  check_points(sc, (const double(*)[3])g, n, 1, &rows, what, path);
  sphstab__phase_rows_free(&rows);
}

/* The zone grid (planned by a search, through the lanes) against the
 * one-point sums. */
static void check_grid(const sphstab_scene *sc, const char *what)
{
  const sphstab__ndplan *nd = sc->nd;
  size_t z, bad = 0;
  for (z = 0; z < nd->nzone; z++) {
    sphstab__ksums one;
    sphstab__ksums_eval_v(sc, nd->zk[z], sc->visc_on, &one, NULL);
    bad += memcmp(&one, &nd->zsums[z], sizeof one) != 0;
  }
  check_true(nd->nzone > 0 && bad == 0, "%s: the zone grid's %zu points (%zu differ)", what,
             nd->nzone, bad);
}

static void check_scene(const sphstab_params *p, const char *what)
{
  double k[NPT][3];
  sphstab_scene *sc;
  int st, path;
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL) {
    check_true(0, "%s: scene: %s", what, sphstab_strerror(st));
    return;
  }
  check_int(sphstab__nd_zone(sc), SPHSTAB_OK, "%s: the zone grid's plan", what);
  if (sc->nd->zone_ready && sc->nd->zone_status == SPHSTAB_OK)
    check_grid(sc, what);
  fill_points(p->dim, k);
  for (path = 0; path < SPHSTAB__LANES_COUNT; path++) {
    size_t n;
    if (sphstab__scene_set_lanes(sc, path) != SPHSTAB_OK)
      continue; /* this CPU lacks the path: test_batch says which ran */
    for (n = NPT - 2; n <= NPT; n++) {
      check_points(sc, (const double(*)[3])k, n, 0, NULL, what, path);
      check_points(sc, (const double(*)[3])k, n, 1, NULL, what, path);
    }
    check_rows(sc, (const double(*)[3])k, what, path);
  }
  sphstab_scene_free(sc);
}

int main(void)
{
  static const struct {
    int dim;
    sphstab_lattice lat;
    const char *name;
  } L[] = {{2, SPHSTAB_LATTICE_SQUARE, "square"},
           {2, SPHSTAB_LATTICE_HEXAGONAL, "hexagonal"},
           {3, SPHSTAB_LATTICE_CUBIC, "cubic"},
           {3, SPHSTAB_LATTICE_BCC, "bcc"},
           {3, SPHSTAB_LATTICE_FCC, "fcc"}};
  static const double hdx[] = {1.0, 1.7, 2.5};
  static const char *kernels[] = {"cubic", "wendland-c2"};
  size_t i, j, q;
  for (i = 0; i < sizeof L / sizeof L[0]; i++) {
    char name[64];
    snprintf(name, sizeof name, "the %s lattice's sums in lanes equal its one-point sums",
             L[i].name);
    test_begin(name);
    for (j = 0; j < sizeof hdx / sizeof hdx[0]; j++)
      for (q = 0; q < 2; q++) {
        char what[128];
        sphstab_params p;
        tc_base(&p, sphstab_kernel_find(kernels[q]), L[i].dim, L[i].lat, hdx[j], q ? 0.5 : 0.0,
                SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
        if (L[i].dim == 3 && hdx[j] > 2.0)
          continue; /* the largest 3D tables: the same code, a longer run */
        snprintf(what, sizeof what, "%s %s h/dx %g alpha %g", L[i].name, kernels[q], hdx[j],
                 p.alpha);
        check_scene(&p, what);
        /* A remedy: its sums take the one-point path, the rest the lanes. */
        p.as_epsilon = 0.2;
        p.density = SPHSTAB_DENSITY_CONTINUITY;
        snprintf(what, sizeof what, "%s %s h/dx %g alpha %g, artificial stress, continuity",
                 L[i].name, kernels[q], hdx[j], p.alpha);
        check_scene(&p, what);
      }
    test_end();
  }
  return check_summary();
}
