/* lattice.c: the lattice table (primitive vectors, conventional cells, symmetry wedges) and reciprocal bases. */
#include <math.h>

#include "kernel/lattice.h"

/* sqrt(2), sqrt(3) and their inverses, to double precision. */
#define R2 1.41421356237309504880
#define R3 1.73205080756887729353
#define IR2 0.70710678118654752440
#define IR3 0.57735026918962576451

/* Indexed by sphstab_lattice; entry 0 (DEFAULT) is never returned. */
static const sphstab__lattice table[SPHSTAB_LATTICE_COUNT] = {
    [SPHSTAB_LATTICE_DEFAULT] = {.name = "default"},
    [SPHSTAB_LATTICE_CHAIN] =
        {
            .name = "chain",
            .dim = 1,
            .prim = {{1.0}},
            .vcell = 1.0,
            .cell = {1.0},
            .nbasis = 1,
            .basis = {{0.0}},
            .nwedge = 1,
            .wedge = {{1.0}},
            .gram = {{1}},
            .gden = 1,
            .step = {1.0},
        },
    [SPHSTAB_LATTICE_SQUARE] =
        {
            .name = "square",
            .dim = 2,
            .prim = {{1.0, 0.0}, {0.0, 1.0}},
            .vcell = 1.0,
            .cell = {1.0, 1.0},
            .nbasis = 1,
            .basis = {{0.0, 0.0}},
            /* C4v: 0 <= k_y <= k_x. */
            .nwedge = 2,
            .wedge = {{0.0, 1.0}, {1.0, -1.0}},
            .gram = {{1, 0}, {0, 1}},
            .gden = 1,
            .step = {1.0, 1.0},
        },
    [SPHSTAB_LATTICE_HEXAGONAL] =
        {
            .name = "hexagonal",
            .dim = 2,
            .prim = {{1.0, 0.0}, {0.5, 0.5 * R3}},
            .vcell = 0.5 * R3,
            .cell = {1.0, R3},
            .nbasis = 2,
            .basis = {{0.0, 0.0}, {0.5, 0.5 * R3}},
            /* C6v with M on the k_y axis: k_x >= 0 and k_y >= sqrt(3) k_x
             * (the triangle Gamma, M, K inside the zone). */
            .nwedge = 2,
            .wedge = {{1.0, 0.0}, {-R3, 1.0}},
            .gram = {{2, 1}, {1, 2}},
            .gden = 2,
            .step = {0.5, 0.5 * R3},
        },
    [SPHSTAB_LATTICE_CUBIC] =
        {
            .name = "cubic",
            .dim = 3,
            .prim = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}},
            .vcell = 1.0,
            .cell = {1.0, 1.0, 1.0},
            .nbasis = 1,
            .basis = {{0.0, 0.0, 0.0}},
            /* Oh: 0 <= k_z <= k_y <= k_x (also for BCC and FCC). */
            .nwedge = 3,
            .wedge = {{0.0, 0.0, 1.0}, {0.0, 1.0, -1.0}, {1.0, -1.0, 0.0}},
            .gram = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
            .gden = 1,
            .step = {1.0, 1.0, 1.0},
        },
    [SPHSTAB_LATTICE_BCC] =
        {
            .name = "bcc",
            .dim = 3,
            .prim = {{-IR3, IR3, IR3}, {IR3, -IR3, IR3}, {IR3, IR3, -IR3}},
            .vcell = 4.0 / (3.0 * R3),
            .cell = {2.0 * IR3, 2.0 * IR3, 2.0 * IR3},
            .nbasis = 2,
            .basis = {{0.0, 0.0, 0.0}, {IR3, IR3, IR3}},
            .nwedge = 3,
            .wedge = {{0.0, 0.0, 1.0}, {0.0, 1.0, -1.0}, {1.0, -1.0, 0.0}},
            .gram = {{3, -1, -1}, {-1, 3, -1}, {-1, -1, 3}},
            .gden = 3,
            .step = {IR3, IR3, IR3},
        },
    [SPHSTAB_LATTICE_FCC] =
        {
            .name = "fcc",
            .dim = 3,
            .prim = {{0.0, IR2, IR2}, {IR2, 0.0, IR2}, {IR2, IR2, 0.0}},
            .vcell = IR2,
            .cell = {R2, R2, R2},
            .nbasis = 4,
            .basis = {{0.0, 0.0, 0.0}, {0.0, IR2, IR2}, {IR2, 0.0, IR2}, {IR2, IR2, 0.0}},
            .nwedge = 3,
            .wedge = {{0.0, 0.0, 1.0}, {0.0, 1.0, -1.0}, {1.0, -1.0, 0.0}},
            .gram = {{2, 1, 1}, {1, 2, 1}, {1, 1, 2}},
            .gden = 2,
            .step = {IR2, IR2, IR2},
        },
};

const sphstab__lattice *sphstab__lattice_get(sphstab_lattice l)
{
  if ((int)l <= (int)SPHSTAB_LATTICE_DEFAULT || (int)l >= (int)SPHSTAB_LATTICE_COUNT)
    return NULL;
  return &table[l];
}

sphstab_lattice sphstab__lattice_resolve(const sphstab_params *p)
{
  if (p->lattice != SPHSTAB_LATTICE_DEFAULT)
    return p->lattice;
  return p->dim == 1 ? SPHSTAB_LATTICE_CHAIN
         : p->dim == 2 ? SPHSTAB_LATTICE_SQUARE
                       : SPHSTAB_LATTICE_CUBIC;
}

void sphstab__lattice_reciprocal(const sphstab__lattice *L, double b[3][3])
{
  const double(*a)[3] = L->prim;
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      b[i][j] = 0.0;
  if (L->dim == 1) {
    b[0][0] = 2.0 * SPHSTAB__PI / a[0][0];
  } else if (L->dim == 2) {
    /* b_0 = 2 pi R a_1 / (a_0 . R a_1) with R the rotation by -90 degrees. */
    double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    b[0][0] = 2.0 * SPHSTAB__PI * a[1][1] / det;
    b[0][1] = -2.0 * SPHSTAB__PI * a[1][0] / det;
    b[1][0] = -2.0 * SPHSTAB__PI * a[0][1] / det;
    b[1][1] = 2.0 * SPHSTAB__PI * a[0][0] / det;
  } else {
    /* b_i = 2 pi (a_j x a_k) / (a_0 . (a_1 x a_2)), (i, j, k) cyclic. */
    double c[3][3], vol;
    for (i = 0; i < 3; i++) {
      const double *u = a[(i + 1) % 3], *v = a[(i + 2) % 3];
      c[i][0] = u[1] * v[2] - u[2] * v[1];
      c[i][1] = u[2] * v[0] - u[0] * v[2];
      c[i][2] = u[0] * v[1] - u[1] * v[0];
    }
    vol = a[0][0] * c[0][0] + a[0][1] * c[0][1] + a[0][2] * c[0][2];
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++)
        b[i][j] = 2.0 * SPHSTAB__PI * c[i][j] / vol;
  }
}
