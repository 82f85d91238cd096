/* lattice.h: the lattice table shared by the analysis and the integrator (not installed). */
#ifndef SPHSTAB_LATTICE_INTERNAL_H
#define SPHSTAB_LATTICE_INTERNAL_H

#include "core/internal.h"

/*
 * Every lattice in units of dx, the nearest-neighbour distance.  The
 * primitive vectors fix the orientation (theta is Cartesian); the
 * conventional cell is the orthorhombic box the integrator tiles; the
 * wedge is the irreducible part of the point group as half-spaces
 * n.k >= 0 (the searches intersect it with the Brillouin zone).
 */
typedef struct {
  const char *name;
  int dim;
  double prim[3][3];  /* primitive vectors, one per row (dim of them) */
  double vcell;       /* volume per particle / dx^dim */
  double cell[3];     /* edges of the conventional cell / dx */
  size_t nbasis;      /* particles per conventional cell */
  double basis[4][3]; /* their positions in the cell / dx */
  size_t nwedge;      /* half-spaces of the irreducible wedge */
  double wedge[3][3]; /* their normals */
  /* The Gram matrix a_i.a_j of the primitive vectors as gram / gden with
   * integers, so that |x|^2 / dx^2 of a lattice vector x = sum n_i a_i is
   * the exact rational n^T gram n / gden: equal distances compare equal,
   * and the support-edge test cannot break the lattice's symmetry. */
  long gram[3][3];
  long gden;
  /* Steps of the Cartesian grid that holds the lattice: every lattice
   * vector has x_a = m_a step_a / dx with integer m_a (the neighbour
   * table's factorised phases, analysis/phases.h). */
  double step[3];
} sphstab__lattice;

/* The entry of a resolved lattice (never SPHSTAB_LATTICE_DEFAULT), or NULL
 * for a value out of range. */
SPHSTAB_HIDDEN const sphstab__lattice *sphstab__lattice_get(sphstab_lattice l);

/* The lattice of p: its own, or the default of p->dim. */
SPHSTAB_HIDDEN sphstab_lattice sphstab__lattice_resolve(const sphstab_params *p);

/* The reciprocal basis b_i (rows, in units of 1/dx) with b_i.a_j = 2 pi delta_ij. */
SPHSTAB_HIDDEN void sphstab__lattice_reciprocal(const sphstab__lattice *L, double b[3][3]);

#endif
