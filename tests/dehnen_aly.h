/* dehnen_aly.h: Dehnen & Aly's (2012) FCC gas and its symmetry lines out to the zone boundary, for tests/test_nd_dehnen_aly.c and tools/dehnen_aly.c. */
#ifndef SPHSTAB_TESTS_DEHNEN_ALY_H
#define SPHSTAB_TESTS_DEHNEN_ALY_H

#include <math.h>

#include "sphstab.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * The gas: the FCC lattice with d_nn = dx = 1, summation density,
 * symmetric form, fixed h, no viscosity, P/(rho c^2) = 3/5 (P = rho^(5/3)).
 * With sigma = -K (1 - rho0/rho) and c^2 = K rho0/rho^2,
 * P/(rho c^2) = rho/rho0 - 1, so rho0 = rho/1.6 is their state (the linear
 * analysis sees only sigma and c).
 *
 * The lines: k along (111), (110) and (100), where k is an eigenvector of
 * S, from |k| d_nn = 0.1 to where the line ends.  S(k) is even and has the
 * period of the reciprocal lattice, so along khat S(t khat) = S((|G| - t)
 * khat) for the shortest reciprocal vector G parallel to khat: the line
 * retraces itself beyond |G|/2.  The cubic cell of the FCC lattice is
 * a = sqrt(2) d_nn and its reciprocal lattice is BCC, (2 pi/a) times
 * (+-1, +-1, +-1) and (+-2, 0, 0) and their sums, so the lines end at
 *   (111): G = (2 pi/a)(1, 1, 1), |G|/2 = pi sqrt(3/2) = 3.848 (the L point);
 *   (110): G = (2 pi/a)(2, 2, 0), |G|/2 = 2 pi = 6.283 (an X point, reached
 *          through K at 3 pi/2 = 4.712 and then along the zone's square
 *          face; there the polarisation along (110) is perpendicular to the
 *          X point's own axis (0, 0, 1): a transverse mode of that X point);
 *   (100): G = (2 pi/a)(2, 0, 0), |G|/2 = pi sqrt(2) = 4.443 (the X point).
 * A scan that stops at 6 along every line (version 0.2) retraced (111) and
 * (100) and missed (110) beyond 6, where the quintic has an island.
 */

#define DA_NDIR 3

static const double da_dirs[DA_NDIR][3] = {
    {0.57735026918962576, 0.57735026918962576, 0.57735026918962576},
    {0.70710678118654752, 0.70710678118654752, 0},
    {1, 0, 0}};
static const char *const da_dir_names[DA_NDIR] = {"111", "110", "100"};

/* |k| d_nn where line dd ends (above). */
static inline double da_k_end(int dd)
{
  return dd == 0 ? M_PI * sqrt(1.5) : dd == 1 ? 2.0 * M_PI : M_PI * sqrt(2.0);
}

/* Point j of nk on line dd: log-spaced from 0.1 to the line's end, both
 * included (pow(x, 1) is x, so the last point is the end exactly). */
static inline double da_k(int dd, int j, int nk)
{
  return 0.1 * pow(da_k_end(dd) / 0.1, j / (double)(nk - 1));
}

/* The scene's parameters at Dehnen & Aly's width h_DA (in d_nn = 1);
 * rho0 is 1 here: da_material sets the gas's state. */
static inline sphstab_params da_params(const sphstab_kernel *k, double hda)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.dim = 3;
  p.lattice = SPHSTAB_LATTICE_FCC;
  p.kernel = k;
  p.dx = 1.0;
  p.h = sphstab_h_from_dehnen_aly(k, 3, hda);
  p.mass = 1.0;
  p.bulk_modulus = 1.0;
  p.rho0 = 1.0;
  p.alpha = 0.0;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  return p;
}

/* A library scene of the gas at h_DA, or NULL with the status. */
static inline sphstab_scene *da_scene(const sphstab_kernel *k, double hda, int *st)
{
  sphstab_params p = da_params(k, hda);
  sphstab_scene *sc = sphstab_scene_alloc(&p, st);
  if (sc != NULL && (*st = sphstab_scene_set_material(sc, sphstab_scene_density(sc) / 1.6,
                                                       p.bulk_modulus)) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    sc = NULL;
  }
  return sc;
}

/* Their neighbour number N_H = (4 pi/3) sqrt(2) (kappa h/d_nn)^3. */
static inline double da_n_h(const sphstab_kernel *k, double hda)
{
  double H = sphstab_kernel_support(k) * sphstab_h_from_dehnen_aly(k, 3, hda);
  return 4.0 * M_PI / 3.0 * sqrt(2.0) * H * H * H;
}

#endif
