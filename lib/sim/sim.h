/* sim.h: the integrator's private state and the interfaces of its parts: the sites, the neighbour finders, the pair loop, the state's fields (not installed). */
#ifndef SPHSTAB_SIM_INTERNAL_H
#define SPHSTAB_SIM_INTERNAL_H

#include "core/internal.h"
#include "core/num.h"
#include "scheme/eos.h"
#include "scheme/step.h"

/* The largest displacement the integrator represents, in box lengths:
 * set_state and the perturbations refuse a larger one (EDOM) and a step
 * that would make one ends with SPHSTAB_EBLOWUP.  Below it the ring wrap
 * count floor(x / L) fits a long (even a 32-bit one) and every wrap
 * difference is far from overflow; beyond it the state has lost all
 * meaning anyway (the particle has crossed the box a million times). */
#define SPHSTAB__XI_MAX_BOXES 1048576.0

/* The neighbour list's skin, in units of dx: the list holds the pairs
 * closer than kappa h + skin and stays exact until a particle has moved
 * skin/2 from its position at the build. */
#define SPHSTAB__SKIN 0.25

/* The components of the deviatoric stress S per particle: 1, 3 or 6
 * (sphstab_field's SPHSTAB_FIELD_STRESS order). */
#define SPHSTAB__MAX_NS 6

/* A pair of the half list: x_I - x_J(image) = d0 + xi_I - xi_J, d0 (dim
 * components, sim->pd0) the lattice part fixed at the build. */
typedef struct {
  size_t i, j;
} sphstab__pair;

/*
 * A neighbour finder (chain.c: the sorted chain of 1D; cells.c: the cell
 * list of 2D and 3D): the half list of the pairs closer than the reach
 * kappa h + skin at the displacements x (count x dim), each pushed with
 * sphstab__sim_push.
 *   fits:   1 if n (particles or cells per side) is large enough for p, k
 *           and b (the size rule of sphstab_sim_alloc);
 *   setup:  the finder's own arrays (ENOMEM);
 *   build:  the pairs at x (ENOMEM if the list cannot grow);
 *   stale:  1 if the list built at sim->xib no longer serves x for a reason
 *           of the finder's own (the common one, a particle moved skin/2,
 *           is forces.c's; NULL: none);
 *   volume: the neighbour-volume density at x into rho of the free
 *           particles (NULL: the finder has no order to take it from);
 *   free:   its arrays;
 *   order_of_build: 1 if the pairs' order follows the positions at the
 *           build (the chain's ring order), so that a new state must
 *           rebuild the list for its sums to have the bits of a new
 *           simulation's; 0 if it follows the indices alone (the cells'
 *           (I, J) order), so that a list that still holds is kept.
 */
typedef struct {
  const char *name;
  int (*fits)(const sphstab_params *p, const sphstab_kernel *k, size_t n, sphstab_boundary b);
  int (*setup)(sphstab_sim *sim);
  int (*build)(sphstab_sim *sim, const double *x);
  int (*stale)(const sphstab_sim *sim, const double *x);
  void (*volume)(const sphstab_sim *sim, const double *x, double *rho);
  void (*free)(sphstab_sim *sim);
  int order_of_build;
} sphstab__finder;

SPHSTAB_HIDDEN extern const sphstab__finder sphstab__chain_finder; /* 1D */
SPHSTAB_HIDDEN extern const sphstab__finder sphstab__cell_finder;  /* 2D, 3D */

/*
 * A row of the state table: a field of the scheme's state (the state y or
 * what the time integrator keeps), in the basis order of the analysis'
 * amplification matrix.  Values are count x comps, particle-major, at
 * x = base + offset when in_kept is 0, else sim->step->kept + offset (PEC
 * swaps its arrays, so the address is taken when used); a stored value u
 * of component a stands for zero[a] + u 2^-unit (the density is stored
 * as its deviation from rho_bar, the stress as its deviation from the
 * prestress S0, KDK's acceleration per the time unit of the force pass);
 * |u| <= bound; positive: zero + u > 0 is required; quadrature: the
 * analysis' basis holds -i times the field (a wave's sin pattern).
 */
typedef struct {
  sphstab_field field;
  size_t offset, comps;
  int in_kept;
  double zero[SPHSTAB__MAX_NS], bound;
  int positive, quadrature;
  int unit; /* a stored value is the field's times 2^unit (KDK's a^{n-1}: per the pass's time unit)
             */
} sphstab__row;

/* A field's value as row r stores it, and back (exact powers of two). */
static inline double sphstab__row_store(const sphstab__row *r, double x)
{
  return r->unit == 0 ? x : ldexp(x, r->unit);
}
static inline double sphstab__row_value(const sphstab__row *r, double x)
{
  return r->unit == 0 ? x : ldexp(x, -r->unit);
}

#define SPHSTAB__MAX_ROWS 8 /* v, x, rho, S and a kept copy of each */

struct sphstab_sim {
  sphstab_params p; /* kernel and lattice resolved */
  const sphstab_kernel *k;
  const sphstab__finder *nb;
  size_t n;     /* 1D: particles; 2D/3D: conventional cells per side */
  size_t dim;   /* 1, 2 or 3 */
  size_t count; /* particles */
  int periodic;
  double box[3];       /* box lengths (1D: n dx) */
  double *X;           /* reference sites, count x dim (one block with g) */
  size_t *g;           /* site coordinates in half conventional cells, count x dim:
                          X_a / box_a = g_a / (2 n) exactly (1D: g = 2 i) */
  unsigned char *held; /* per particle: held in place (fixed ends, a body's held layer) */
  size_t nhold;        /* held particles (1D: at each end) */
  /* The force pass computes in units of its own (sites.c, forces.c):
   * lengths 2^ea, masses 2^eb and times 2^ec, chosen as a scene's (dx and
   * the mass in [1, 2), c / dx near 1, c the EOS's own), so that W ~ h^-d,
   * W' ~ h^-(d+1) and the products of the pass are of order one at any
   * scale; q is p in them (dx, h, mass, rho0, bulk_modulus,
   * background_pressure, as_dp, shear_modulus, deviatoric_prestress), xs = 2^-ea and us = 2^(ec - ea) take
   * lengths and velocities into them.  The pass reads the state in the
   * caller's units and writes its rates in them per time unit 2^ec (the
   * time integrator steps dt 2^-ec: the same products dt a, dt v), so that
   * a rate whose step is representable is, too; all exact powers of two,
   * so the state, the fields and every answer are the caller's. */
  int ea, eb, ec;
  sphstab_params q;
  double xs, us, dts; /* and dt 2^-ec, the step's */
  /* The uniform state (the caller's units) and the kernel's constants (the
   * pass's units). */
  double rho_bar, c_bar;   /* uniform density, sound speed */
  double rhos_bar, cs_bar; /* the same in the pass's units */
  double w0, wnorm, gnorm; /* W(0), C_dim / h^dim, C_dim / h^(dim + 1) */
  double kh, skin;
  /* The state y = (v, xi [, drho] [, dS]) (nv = count x dim velocities,
   * then nq entries; drho = rho - rho_bar for continuity density; dS =
   * S - S0, ns components per particle, for a solid), stepped by the time
   * integrator step on the system sys; hold marks the entries of held
   * particles (NULL: none); rows is the state table. */
  double *y, *v, *xi, *drho, *ds;
  size_t nq, ns;
  double xmax; /* the largest displacement: 2^20 box lengths */
  unsigned char *hold;
  sphstab__step *step;
  sphstab__system sys;
  sphstab__row rows[SPHSTAB__MAX_ROWS];
  size_t nrows;
  /* The force pass, per particle: density (the caller's units), then in
   * the pass's units density, isotropic stress, sound speed, artificial
   * stress R_I, the form's factors A_I and U_I (forces.c), scratch. */
  double *rho, *rhos, *sig, *cs, *ras, *fa, *fu, *tmp;
  double *xib; /* displacements at the last build */
  /* The half pair list and, per pair, grad_I W (dim values) and W at the
   * positions of the last pass. */
  sphstab__pair *pair;
  double *pd0, *pg, *pw;
  size_t npair, pcap;
  int invalid; /* the list is incomplete: rebuild */
  /* The sorted chain (chain.c). */
  double *key, *gap0;  /* sort key: position on the line or ring; lattice
                          part of the gap from rank k to rank k + 1 */
  size_t *rank, *gapj; /* rank -> particle, by position; particle at rank k + 1 */
  long *unwrap;        /* ring wraps of each particle at the last build */
  /* The cell list (cells.c): nc[a] cells per axis. */
  size_t nc[3], ncells;
  size_t *cstart, *cidx, *cof; /* ncells + 1 starts, count members, count cells */
  /* The schemes. */
  sphstab_viscosity visc;
  int as_on, xsph_on; /* artificial stress, XSPH in use */
  double wdp;         /* W(dp) of the artificial stress (the pass's units) */
  double r0;          /* its frozen R0 = kappa(T) T / rho_bar^2 (the pass's units) */
  /* The elastic solid (solid: G > 0 or S0 != 0; else none of this is
   * used and the scheme is the fluid's, operation for operation), in the
   * pass's units but for s0c: G, the prestress S0 (d x d) and its
   * components in the state's order (the caller's units: the stress rows'
   * zero); a stress in the pass's units is the caller's times 2^-es; per
   * particle (count x d x d, one block) the form's deviatoric factor
   * S_I / rho_I^a, the artificial stress tensor R_I (the frozen R0 when
   * as_frozen) and the velocity gradient L_I of the last rates; sq, the
   * stress deviations of the last accel call (the rates read them). */
  int solid, es;
  double G, s0[9], s0c[SPHSTAB__MAX_NS], r0t[9];
  double *ten, *sfa, *sras, *lgrad;
  const double *sq;
  size_t steps, rebuilds;
};

/* The stress sigma(rho) (positive in tension) and the sound speed
 * c(rho) = sqrt(-sigma'(rho)) of the simulation's equation of state in the
 * pass's units (rho in them): the table the analysis uses (scheme/eos.h). */
static inline double sphstab__sim_stress(const sphstab_sim *sim, double rho, double *c)
{
  const sphstab_params *q = &sim->q;
  double sig, cc, dsig;
  sphstab__eos_state(q, rho, 1.0 / rho, q->rho0, q->bulk_modulus, q->background_pressure, &sig, &cc,
                     &dsig);
  if (c)
    *c = cc > 0.0 ? cc : 0.0;
  return sig;
}

/* kappa(sigma) sigma / rho^2 of the artificial stress. */
static inline double sphstab__sim_as(const sphstab_params *p, double sigma, double rho)
{
  double kappa = sigma > 0.0 ? -p->as_epsilon : sigma < 0.0 ? p->as_epsilon_c : 0.0;
  return kappa * sigma / (rho * rho);
}

/* The n values of a in the pass's units times 2^e: the caller's (exact
 * powers of two). */
static inline void sphstab__sim_to_caller(double *a, size_t n, int e)
{
  size_t i;
  if (e >= -1022 && e <= 1023) {
    double f = sphstab__ldexp(1.0, e);
    for (i = 0; i < n; i++)
      a[i] *= f; /* exact, as ldexp, where the result is normal */
  } else {
    for (i = 0; i < n; i++)
      a[i] = ldexp(a[i], e);
  }
}

/* f^n of the artificial stress: n = 4 (the default) by two squarings. */
static inline double sphstab__sim_as_pow(double f, double n)
{
  double f2 = f * f;
  return n == 4.0 ? f2 * f2 : pow(f, n);
}

/* solid.c: the stress components per particle in dimension d (1, 3, 6);
 * the solid's constants (G, S0 and its components, the frozen R0 tensor;
 * EDOM if R0 is not finite) and its per-particle arrays (ENOMEM); the
 * per-particle deviatoric factors and artificial stress tensors from the
 * stress deviations ds (count x ns) after forces.c's material pass (ds
 * kept for the rates); the deviatoric and artificial-stress pair forces
 * added to acc; the stress rates at the velocities v into sdot (count x
 * ns; held particles 0), from the pairs, densities and ds of the last
 * pass. */
SPHSTAB_HIDDEN size_t sphstab__solid_components(size_t d);
SPHSTAB_HIDDEN int sphstab__solid_setup(sphstab_sim *sim);
SPHSTAB_HIDDEN void sphstab__solid_material(sphstab_sim *sim, const double *ds);
SPHSTAB_HIDDEN void sphstab__solid_forces(const sphstab_sim *sim, double *acc);
SPHSTAB_HIDDEN void sphstab__solid_rates(sphstab_sim *sim, const double *v, double *sdot);

/* sites.c: the box of n cells per side of p's lattice: its count and edges
 * (ENOTSUP for a basis off the half cells, ENOMEM for a count that cannot
 * be held); its sites X and half-cell coordinates g; the held particles of
 * a body that is not periodic (sim->held, sim->nhold); the pass's units,
 * the uniform state rho_bar, c_bar (and in the pass's units), W(0),
 * C_d / h^d and C_d / h^(d+1), and the lattice neighbours within the reach
 * in *nneigh (EDOM for a scene whose numbers are not representable even in
 * the pass's units or whose neighbours would be absurdly many). */
SPHSTAB_HIDDEN int sphstab__sim_place(sphstab_sim *sim);
SPHSTAB_HIDDEN void sphstab__sim_sites(sphstab_sim *sim);
SPHSTAB_HIDDEN void sphstab__sim_hold(sphstab_sim *sim);
SPHSTAB_HIDDEN int sphstab__sim_uniform(sphstab_sim *sim, double *nneigh);

/* forces.c: room for cap pairs in the list (one block: the pairs, then
 * their d0, grad W and W; the pairs kept; ENOMEM, nothing changed); append
 * the pair (i, j) with lattice part d0 (ENOMEM, the list marked invalid,
 * if it cannot grow); make the list serve the
 * displacements x (rebuilt when stale or sim->invalid; ENOMEM); the
 * estimator's densities of the free particles at the state's xi and drho
 * into rho (the list made to serve xi first; ENOMEM); the system's
 * accelerations and rates (scheme/step.h, params = the simulation). */
SPHSTAB_HIDDEN int sphstab__sim_pairs(sphstab_sim *sim, size_t cap);
SPHSTAB_HIDDEN int sphstab__sim_push(sphstab_sim *sim, size_t i, size_t j, const double *d0);
SPHSTAB_HIDDEN int sphstab__sim_list(sphstab_sim *sim, const double *x);
SPHSTAB_HIDDEN int sphstab__sim_density(sphstab_sim *sim, sphstab_density estimator, double *rho);
SPHSTAB_HIDDEN int sphstab__sim_accel(void *params, const double *q, const double *u, double *a);
SPHSTAB_HIDDEN void sphstab__sim_rates(void *params, const double *v, double *r);

/* sim.c: the row of field f (NULL: the scheme has no such field), its
 * values' address, and the order of the scheme's state on one wave (the
 * sum of the rows' components). */
SPHSTAB_HIDDEN const sphstab__row *sphstab__sim_row(const sphstab_sim *sim, sphstab_field f);
SPHSTAB_HIDDEN double *sphstab__sim_values(const sphstab_sim *sim, const sphstab__row *r);
SPHSTAB_HIDDEN size_t sphstab__sim_order(const sphstab_sim *sim);

/* fields.c: the wave k_a = 2 pi nwave[a] / box_a reduced to the integers
 * w[a] = nwave[a] mod 2n; cos and sin of k.X_q at site q from the exact
 * integer phase (*neutral = 1 when the sin is exactly 0). */
SPHSTAB_HIDDEN void sphstab__sim_wave(const sphstab_sim *sim, const long *nwave,
                                      unsigned long long w[3]);
SPHSTAB_HIDDEN void sphstab__sim_trig(const sphstab_sim *sim, const unsigned long long w[3],
                                      size_t q, double *c, double *s, int *neutral);

#endif
