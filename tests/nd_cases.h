/* nd_cases.h: the lattices and wave vectors of the 2D/3D Jacobian and growth tests (tests/test_nd_jacobian.c, test_nd_growth.c). */
#ifndef SPHSTAB_ND_CASES_H
#define SPHSTAB_ND_CASES_H

#include "nd_harness.h"

/* Each lattice with its box multiple (hexagonal: 6, so that K = (4 pi/3,
 * 0)/dx is commensurate) and three waves on a box of n cells, as nwave:
 * a zone-boundary point where sin(k.x_j) = 0 on every shell (t = 0: square
 * X, hexagonal M, cubic X, BCC H, FCC X), a second symmetry point (square
 * M, hexagonal K, cubic M, BCC P, FCC W) and an oblique wave (1, 2[, 3]). */
typedef struct {
  const char *name;
  sphstab_lattice l;
  int dim;
  size_t mult;
  const char *points[3];
} ndc_lattice;

static const ndc_lattice ndc_lattices[] = {
    {"square", SPHSTAB_LATTICE_SQUARE, 2, 2, {"X", "M", "oblique"}},
    {"hexagonal", SPHSTAB_LATTICE_HEXAGONAL, 2, 6, {"M", "K", "oblique"}},
    {"cubic", SPHSTAB_LATTICE_CUBIC, 3, 2, {"X", "M", "oblique"}},
    {"bcc", SPHSTAB_LATTICE_BCC, 3, 2, {"H", "P", "oblique"}},
    {"fcc", SPHSTAB_LATTICE_FCC, 3, 2, {"X", "W", "oblique"}},
};
#define NDC_NLAT (sizeof ndc_lattices / sizeof ndc_lattices[0])

/* The wave iw (0, 1, 2) of lattice il on a box of n cells per side. */
static inline void ndc_wave(size_t il, size_t iw, size_t n, long nw[3])
{
  long h = (long)n / 2, f = (long)n;
  long w[NDC_NLAT][3][3] = {
      {{h, 0, 0}, {h, h, 0}, {1, 2, 0}},          /* square: (pi, 0), (pi, pi) */
      {{0, f, 0}, {2 * f / 3, 0, 0}, {1, 2, 0}},  /* hexagonal: (0, 2pi/sqrt3), (4pi/3, 0) */
      {{h, 0, 0}, {h, h, 0}, {1, 2, 3}},          /* cubic: (pi,0,0), (pi,pi,0) */
      {{f, 0, 0}, {h, h, h}, {1, 2, 3}},          /* BCC: 2pi/a (1,0,0), pi/a (1,1,1) */
      {{f, 0, 0}, {f, h, 0}, {1, 2, 3}},          /* FCC: 2pi/a (1,0,0), 2pi/a (1,1/2,0) */
  };
  nw[0] = w[il][iw][0];
  nw[1] = w[il][iw][1];
  nw[2] = w[il][iw][2];
}

#endif
