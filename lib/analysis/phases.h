/* phases.h: the factorised phases of the neighbour table: 2 (1 - cos k.x_j) and 2 sin k.x_j of every entry from O(R d) sines and cosines a mode, with their error bound (not installed). */
#ifndef SPHSTAB_PHASES_H
#define SPHSTAB_PHASES_H

#include "core/internal.h"

/*
 * Method.  Every lattice sits on a Cartesian grid (kernel/lattice.c's
 * steps: 1 on the chain, square and simple cubic lattices, (1/2, sqrt 3/2)
 * on the hexagonal, 1/sqrt 3 on BCC, 1/sqrt 2 on FCC), so each offset is
 * x_ja = m_ja step_a with integer m, and with phi_a = theta_a step_a the
 * half phase is k.x_j / 2 = sum_a m_ja phi_a / 2: e^{i k.x_j / 2} is the
 * product of the factors e^{i m phi_a / 2}, one per axis.  A mode first
 * fills its factor table: sin and cos of x = m (phi_a / 2) for m = 1 ..
 * nmax_a on each axis, each from the C library (never from a power or a
 * recurrence: the m-th power of e^{i phi} by repeated multiplication is
 * m eps off), the negative m by symmetry, 0 exactly as (0, 1):
 * sum_a nmax_a sine-cosine pairs, O(R d) for a support of R = kappa h /
 * dx, where the table has O(R^d) entries.  Each entry's half-angle pair
 * (s, c) = (sin, cos)(k.x_j / 2) is then the product of its d factors
 * (complex multiplication, componentwise), two a time: in 3D the table
 * also holds the products of the first two axes' factors (O(R^2), formed
 * once a mode, the same operations in the same order), so that an entry
 * multiplies two factors in every dimension (in 1D its factor and an exact
 * unit), and
 *
 *   vers_j = 4 s^2 = 2 (1 - cos k.x_j),   sn_j = 4 s c = 2 sin k.x_j,
 *
 * the half-angle forms of the direct code: nothing cancels as k -> 0,
 * since s is a sum of products of sines of the small half angles (no
 * 1 - cos is ever formed), and vers_j and sn_j keep their relative
 * accuracy at |k| dx = 1e-8 and below.  The grid is Cartesian so that a
 * mirror or axis of the lattice that fixes k maps the factors of an entry
 * onto those of its image (theta_a = 0 makes axis a's factors exactly
 * (0, 1)): the two get the same bits, and a sum that vanishes by that
 * symmetry is 0, as with the direct code.  In 1D the product is the one
 * factor, and the phases are bit for bit those of a sine and cosine per
 * entry.  A table too long for the stack (zlen > SPHSTAB__ND_MAX_Z, only on
 * a chain of more than 1023 neighbours a side) takes sin and cos of
 * 0.5 sum_a m_ja phi_a per entry instead (in 1D the same numbers).
 *
 * Accuracy.  Let u = DBL_EPSILON / 2, gamma_k = k u (first order),
 * A_a = |theta_a step_a| (theta = k dx) and the entry's scale
 * P_j = sum_a |m_ja| A_a = sum_a |theta_a x_ja| (>= |k.x_j|: the phases'
 * rounding scale, as for the direct code).  With the C library's sin and
 * cos within 1 ulp (2u relative):
 *   - phi_a = fl(theta_a step_a) is within u A_a, and the rounded half
 *     angle 0.5 fl(m phi_a) within (|m| / 2) gamma_2 A_a, so the sum of
 *     the entry's half angles is within gamma_2 P_j / 2 of k.x_j / 2;
 *   - each component of the product is the sum of its 2^{d-1} monomials
 *     (products of one sine or cosine per axis), each within
 *     gamma_{4d-2} (d inputs at 2u, d - 1 products and d - 1 sums), and
 *     the monomials' magnitudes add up to at most K_d (cosine part) and
 *     min(K_d, K'_d sum_a |x_a|) (sine part), K = 1, 1, sqrt 2 and
 *     K' = 1, 1, 4/3 in 1D, 2D, 3D (Cauchy-Schwarz);
 *   - so, to first order in u, against the exact sn*_j and vers*_j,
 *
 *       |sn_j - sn*_j|     <= u (E_SN P_j + |sn*_j|),
 *       |vers_j - vers*_j| <= u (E_VP P_j |sn*_j| + E_VR vers*_j),
 *
 *     E_SN = 4 + 2 (K_d + K'_d) (4d - 2)  = 12, 28, 59,
 *     E_VP = 2 + 2 K'_d (4d - 2)           = 6, 14, 29,
 *     E_VR = (8/3) K_d (4d - 2) + 1        = 6.4, 17, 39
 *     (the 1 - cos part splits at |cos(k.x_j / 2)| = 1/2), plus the
 *     second-order E_2 (u P_j)^2, E_2 = (2 + K'_d (4d - 2))^2 = 16, 64,
 *     236.
 * The terms in P_j are the absolute errors the round-off rule must see
 * (neighbours.c: t's error where sin k.x_j should vanish, T's from the
 * phases); the relative ones are within its 8 (n + 4) eps of the sums'
 * magnitudes.  tests/test_phases.c holds every entry of every lattice,
 * h/dx up to the cap, against sin and cos of k.x_j in long double, at
 * random k over the zone and at |k| dx from 1e-12 to pi, to this bound.
 */
#define SPHSTAB__PHASE_ESN(d) ((d) == 1 ? 12.0 : (d) == 2 ? 28.0 : 59.0)
#define SPHSTAB__PHASE_EVP(d) ((d) == 1 ? 6.0 : (d) == 2 ? 14.0 : 29.0)
#define SPHSTAB__PHASE_EVR(d) ((d) == 1 ? 6.4 : (d) == 2 ? 17.0 : 39.0)
#define SPHSTAB__PHASE_E2(d) ((d) == 1 ? 16.0 : (d) == 2 ? 64.0 : 236.0)

/* A mode's factors (filled only when the plan factors):
 * z[zbase_a + nmax_a + m] = (sin, cos)(m (phi_a / 2)), m = -nmax_a ..
 * nmax_a; z[zunit] = (0, 1); in 3D z[zpair + (nmax_0 + m_0)
 * (2 nmax_1 + 1) + nmax_1 + m_1] the product of axis 0's factor m_0 and
 * axis 1's m_1; and per axis phi_a = theta_a step_a and A_a = |phi_a|
 * before rounding (|theta_a step_a|). */
typedef struct {
  double z[SPHSTAB__ND_MAX_Z][2];
  double phi[3];
  double A[3];
} sphstab__factors;

/* (s, c) = x y for half-angle pairs x = (sin, cos)(a), y = (sin, cos)(b):
 * the pair of a + b (complex multiplication, componentwise). */
static SPHSTAB__INLINE void sphstab__phase_product(const double *x, const double *y, double *s,
                                                   double *c)
{
  *s = x[0] * y[1] + x[1] * y[0];
  *c = x[1] * y[1] - x[0] * y[0];
}

/* The phases vers = 2 (1 - cos k.x) and sn = 2 sin k.x of the lattice
 * vector with factors (oa, ob) (of a plan that factors: the factors'
 * sines at f->z[0] + oa and + ob, their cosines next). */
static SPHSTAB__INLINE void sphstab__phase_of(const sphstab__factors *f, int oa, int ob,
                                              double *vers, double *sn)
{
  const double *z = f->z[0];
  double s, c;
  sphstab__phase_product(z + oa, z + ob, &s, &c);
  *vers = 4.0 * s * s;
  *sn = 4.0 * s * c;
}

/* The factors of the mode theta (d components, finite) for the plan nd. */
SPHSTAB_HIDDEN void sphstab__phase_factors(const sphstab__ndplan *nd, const double *theta,
                                           sphstab__factors *f);

/* The factors' rows of the points of a Cartesian grid of spacing h (the
 * zone grid's theta_a = i h, i < n_a), formed once for all of them: for
 * axis a and index i, the phi_a that theta_a = i h gives (the other
 * components 0) and z[a][i nmax_a + n - 1] = (sin, cos)(n (phi_a / 2)),
 * n = 1 .. nmax_a; empty where the plan does not factor. */
typedef struct sphstab__phase_rows {
  double h;
  size_t n[3];
  double *phi[3];
  double (*z[3])[2];
} sphstab__phase_rows;

/* The rows of nd's grid of spacing h with n[a] indices per axis into
 * rows (to free); SPHSTAB_ENOMEM without room (then empty). */
SPHSTAB_HIDDEN int sphstab__phase_rows_plan(const sphstab__ndplan *nd, double h, const size_t n[3],
                                            sphstab__phase_rows *rows);
SPHSTAB_HIDDEN void sphstab__phase_rows_free(sphstab__phase_rows *rows);

/* The axis factors of theta into f (f->z up to zpair: the 3D pair
 * products left out), each axis's copied from rows (NULL: none) where its
 * row's phi has theta's bits on that axis, else formed: the same bits
 * either way (the same operations on the same phi).  The zone grid forms
 * the pair products of several points at once, with sphstab__phase_
 * factors' operations (sphstab__phase_product on z[zbase_0 + nmax_0 +
 * m_0] and z[zbase_1 + nmax_1 + m_1], the -n factors (-sin, cos)
 * included: negation is exact, so these are the bits of its pair
 * table). */
SPHSTAB_HIDDEN void sphstab__phase_axes_rows(const sphstab__ndplan *nd, const double *theta,
                                             const sphstab__phase_rows *rows, sphstab__factors *f);

/* The phases of table entries lo .. hi - 1 of nd from the factors f:
 * vers[j - lo] = 2 (1 - cos k.x_j) and sn[j - lo] = 2 sin k.x_j
 * (sphstab__phase_of's for a plan that factors: the sums inline it). */
SPHSTAB_HIDDEN void sphstab__phases(const sphstab__ndplan *nd, const sphstab__factors *f, size_t lo,
                                    size_t hi, double *vers, double *sn);

/* The mean of 1 - cos k.x over the first shell (half of it: the mean over
 * +-x is the same), the verdict's normalisation phi, from the factors. */
SPHSTAB_HIDDEN double sphstab__phase_first(const sphstab__ndplan *nd, const sphstab__factors *f);

#endif
