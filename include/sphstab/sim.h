/* sphstab/sim.h: the thin SPH integrator that runs the analysed schemes, and its perturbations and measurements. */
#ifndef SPHSTAB_SIM_H
#define SPHSTAB_SIM_H

#include <stddef.h>

#include "sphstab/analysis.h"
#include "sphstab/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------ */
/* The integrator                                                           */

/*
 * A thin SPH integrator, in 1D, 2D and 3D, that runs, term for term, the
 * schemes the analysis linearises (docs/theory.md section 1): the
 * scene's kernel, lattice, mass, EOS, form,
 * density estimator and viscosity, and the paper's leapfrog
 *   v^{n+1/2} = v^{n-1/2} + dt a(x^n, v^{n-1/2}),  x^{n+1} = x^n + dt v^{n+1/2}
 * (continuity density: rho^{n+1} = rho^n + dt drho/dt(x^n, v^{n+1/2})).
 * Particle i sits at its lattice site plus a displacement (1D: x_i = i dx +
 * xi_i); the state is the displacement xi, so that perturbations of 1e-10 dx
 * survive on long chains and large boxes.  It computes SPH sums only (one
 * pair loop for every dimension), steps them with the time integrators as
 * method objects apart from the forces, and never calls the linearisation
 * (only the eigenmode starts below use the analysis, to choose a state).
 *
 * It runs the artificial stress, XSPH, the equations of state, the time
 * integrators and the elastic solid of sphstab_params as docs/api.md
 * ("Schemes", "The elastic solid") defines them.  A solid (shear_modulus
 * > 0 or a deviatoric prestress S0) carries its deviatoric stress S per
 * particle (SPHSTAB_FIELD_STRESS), with Hooke's law and the Jaumann rate
 * dS/dt = 2G (D - tr(D) I/3) + Omega S - S Omega from the SPH velocity
 * gradient L_I = sum_J (m/rho_J) (v_J - v_I) (x) grad_I W, and the total
 * stress sigma_iso(rho) I + S in the pair factors of the four forms (and
 * in Gray et al.'s tensor artificial stress); at rest S = S0.  With G = 0
 * and S0 = 0 (the defaults) the scheme is the fluid's, operation for
 * operation.  The state of each integrator (what set_state, get_state,
 * the fields and the analysis' amplification matrix mean), in the basis
 * order of sphstab_amplification(_k), with S after the density:
 *   LEAPFROG  (v^{n-1/2}, x^n [, rho^n] [, S^n]);
 *   KDK       (v^{n-1/2}, x^n [, rho^n] [, S^n], a^{n-1}): the stored
 *             acceleration is SPHSTAB_FIELD_ACCELERATION; set_state
 *             computes a^{-1} = a(x^0, v^{-1/2}, rho^0) (one force pass);
 *   PEC       (y^n, y^{n-1/2}), y = (v, x [, rho] [, S]): the velocity of the
 *             state is synchronous (v^n, not v^{n-1/2}); the half state is
 *             SPHSTAB_FIELD_HALF_*; set_state sets y^{-1/2} = y^0;
 *   EPEC      y^n, synchronous as PEC's.
 * get_state, sphstab_sim_momentum(_k) and the RECORD_VELOCITY records give
 * the state's velocity (v^{n-1/2} for LEAPFROG and KDK, v^n for PEC and
 * EPEC); sphstab_sim_synchronous_velocity gives v^n for every integrator.
 * set_state resets S to S0.
 *
 * Boundaries in 1D: SPHSTAB_PERIODIC (chain length L = n dx; needs
 * L > 2 (kappa h + dx/4) + dx) and SPHSTAB_FIXED_ENDS (the particles within
 * one support of each end, i dx < kappa h from either end, are held in place
 * with the uniform density; needs at least one free particle and
 * n dx >= 2 kappa h).
 *
 * In 2D and 3D: a box of n conventional cells per side of p's lattice
 * (square and cubic 1 particle a cell, hexagonal the 1 x sqrt 3 rectangle
 * of 2, BCC 2, FCC 4; sphstab_sim_size is the count, sphstab_sim_sites and
 * sphstab_sim_box give the sites and edges), with a cell list of O(N) pair
 * work.  SPHSTAB_PERIODIC: each box edge must exceed twice the list's reach
 * kappa h + dx/4, else EDOM (e.g. the cubic kernel at h/dx 1.3 needs
 * n >= 6 on square, hexagonal and cubic boxes, n >= 5 on BCC and FCC).
 * SPHSTAB_FIXED_ENDS: the box is a body in vacuum (no images) whose layer
 * of sites within kappa h of a face of the sites' bounding box is held in
 * place (sphstab_sim_is_held), with the uniform density and S0, so that
 * every free particle has its whole support inside the body and the body
 * at rest is the uniform state; the body must have a free particle beyond
 * one support from every face (cells j = floor(kappa h / cell) + 1 per
 * axis: n >= 2 j + 2, else EDOM; sphstab_sim_min_size gives it).  The
 * neighbour density is ENOTSUP there.  State arrays are count x dim,
 * particle-major (xi[i * dim + a]), stresses count x n_S.
 *
 * Counts: a count or index argument that no array could hold (beyond
 * PTRDIFF_MAX / 8: a negative integer converted to size_t, as -1 from
 * Fortran or ctypes is SIZE_MAX) is SPHSTAB_EINVAL before anything else,
 * not a size that the memory lacks: sphstab_sim_alloc's n,
 * sphstab_sim_step's nsteps (beyond PTRDIFF_MAX), sphstab_sim_record's
 * nsteps.  A particle or mode number beyond the simulation's is EDOM.
 */

typedef struct sphstab_sim sphstab_sim; /* opaque */
typedef enum { SPHSTAB_PERIODIC, SPHSTAB_FIXED_ENDS, SPHSTAB_BOUNDARY_COUNT } sphstab_boundary;

sphstab_sim *sphstab_sim_alloc(const sphstab_params *p, size_t n, sphstab_boundary b, int *status);
void sphstab_sim_free(sphstab_sim *sim);

/* The smallest n that sphstab_sim_alloc accepts for p and b (1D: particles;
 * 2D/3D: cells per side), by the same size rule, so that a program can say
 * how large a box the support needs; a smaller n is sphstab_sim_alloc's
 * EDOM.  The status of the parameter check otherwise (EINVAL, EDOM,
 * ENOTSUP, as sphstab_sim_alloc's). */
int sphstab_sim_min_size(const sphstab_params *p, sphstab_boundary b, size_t *n);

/* xi: displacement from site i dx; v: velocity at t - dt/2 (PEC and
 * EPEC: at t); NULL means zero.  Resets the time to 0 and, for continuity density, sets
 * rho by summation over the new positions; then the integrator's history
 * as sphstab_sim_restart does.  Held particles keep xi = v = 0.
 * SPHSTAB_EDOM for a non-finite value or a displacement larger than 2^20
 * box lengths (n dx): the largest the integrator represents (a step that
 * would make one ends with SPHSTAB_EBLOWUP).  SPHSTAB_EBLOWUP when the new
 * state's density or the history's acceleration is not finite (a user
 * kernel whose function failed gives NaN): the simulation is then at the
 * uniform state at rest, with the history of rest (KDK's a^{-1} = 0). */
int sphstab_sim_set_state(sphstab_sim *sim, const double *xi, const double *v);
int sphstab_sim_get_state(const sphstab_sim *sim, double *xi, double *v); /* NULL outputs skipped */

/* Advance nsteps steps.  On SPHSTAB_EBLOWUP (a value would be non-finite,
 * or a displacement beyond 2^20 box lengths) the state is the last
 * representable one and sphstab_sim_steps() tells how many steps were
 * completed.  SPHSTAB_ENOMEM if the neighbour list cannot grow. */
int sphstab_sim_step(sphstab_sim *sim, size_t nsteps);
double sphstab_sim_time(const sphstab_sim *sim);

size_t sphstab_sim_size(const sphstab_sim *sim);      /* particle count; 0 for NULL */
size_t sphstab_sim_dim(const sphstab_sim *sim);       /* dim; 0 for NULL */
size_t sphstab_sim_steps(const sphstab_sim *sim);     /* steps taken since set_state */
size_t sphstab_sim_rebuilds(const sphstab_sim *sim);  /* neighbour-list builds so far */
int sphstab_sim_is_held(const sphstab_sim *sim, size_t i); /* 1 if particle i is held in place */

/* Density: the estimator's value of each particle at the current positions
 * (for continuity, the state variable, which set_density overrides).  Not
 * const: it may rebuild the neighbour list, as the next step would. */
int sphstab_sim_get_density(sphstab_sim *sim, double *rho);
int sphstab_sim_set_density(sphstab_sim *sim, const double *rho); /* continuity only, else ENOTSUP */

/* Viscosity: always on (the analysed, linear form; the default) or
 * Monaghan's approach-only switch (Q_IJ = 0 for separating pairs). */
typedef enum { SPHSTAB_VISC_ALWAYS, SPHSTAB_VISC_APPROACH, SPHSTAB_VISC_COUNT } sphstab_viscosity;
int sphstab_sim_set_viscosity(sphstab_sim *sim, sphstab_viscosity mode);

/* The integrator's history from the current state, as for a first step:
 * KDK's stored acceleration = a(x, v, rho) of the state (one force pass;
 * SPHSTAB_EBLOWUP, nothing changed, if it is not finite), PEC's half state
 * = the state; nothing for the leapfrog.  The step count is kept.  (The
 * perturbations, set_density and set_field change their field only.) */
int sphstab_sim_restart(sphstab_sim *sim);

/* The synchronous velocity v^n at the current time (count x dim): the
 * state's for PEC; for LEAPFROG and KDK v^{n-1/2} + (dt/2) a^n =
 * (v^{n-1/2} + v^{n+1/2}) / 2 with the acceleration the next step will use
 * (one force pass; the state is unchanged; EBLOWUP, nothing written, if it
 * is not finite). */
int sphstab_sim_synchronous_velocity(sphstab_sim *sim, double *v);

/* Total momentum m sum v_i of the state's velocity (at t - dt/2; PEC and
 * EPEC: at t); 1D only (NaN in 2D/3D). */
double sphstab_sim_momentum(const sphstab_sim *sim);
/* Its dim components into p. */
int sphstab_sim_momentum_k(const sphstab_sim *sim, double *p);

/* The reference sites X_i (count x dim, particle-major; 1D: i dx) and the
 * dim box lengths (1D: n dx). */
int sphstab_sim_sites(const sphstab_sim *sim, double *x);
int sphstab_sim_box(const sphstab_sim *sim, double *length);

/* ------------------------------------------------------------------------ */
/* Perturbations and measurement (through the integrator's state table)     */

/* The chain's calls below (sphstab_sim_add_mode, sphstab_sim_kick,
 * sphstab_sim_set_eigenmode, sphstab_sim_mode_amplitude, sphstab_sim_record)
 * index a 1D chain: SPHSTAB_ENOTSUP in 2D/3D (use the plane waves further
 * down and sphstab_sim_step). */

typedef enum {
  SPHSTAB_FIELD_POSITION,      /* xi */
  SPHSTAB_FIELD_VELOCITY,      /* v */
  SPHSTAB_FIELD_DENSITY,       /* rho, the state of continuity density (only there) */
  SPHSTAB_FIELD_ACCELERATION,  /* KDK only: the stored acceleration a^{n-1} (dim components) */
  SPHSTAB_FIELD_HALF_POSITION, /* PEC only: the half state y^{n-1/2}: xi, */
  SPHSTAB_FIELD_HALF_VELOCITY, /* v, */
  SPHSTAB_FIELD_HALF_DENSITY,  /* rho (continuity only) */
  SPHSTAB_FIELD_STRESS,        /* the deviatoric stress S of an elastic solid (shear_modulus > 0
                                  or a deviatoric prestress): n_S components, 1D xx; 2D xx, yy,
                                  xy; 3D xx, yy, zz, xy, xz, yz (tensor, not engineering, shear) */
  SPHSTAB_FIELD_HALF_STRESS,   /* PEC only: S of the half state y^{n-1/2} (a solid only) */
  SPHSTAB_FIELD_COUNT
} sphstab_field;

/* The values of a field: count x dim (positions, velocities, the
 * acceleration), count (densities: rho itself, not its deviation) or
 * count x n_S (stresses: S itself, the prestress S0 included), in the
 * order of get_state.  ENOTSUP for a field the scheme does not have,
 * EINVAL for an unknown field or NULL.  set_field changes that field only
 * (the step count is kept; a change of PEC's half state makes the next step
 * recompute F(y^{n-1/2})); held particles keep their values; EDOM, nothing
 * changed, for a non-finite value, a displacement beyond 2^20 box lengths
 * or a density <= 0. */
int sphstab_sim_get_field(const sphstab_sim *sim, sphstab_field f, double *out);
int sphstab_sim_set_field(sphstab_sim *sim, sphstab_field f, const double *in);

/* Add amplitude cos(theta i + phase), theta = 2 pi k / n, to a field of the
 * free particles (k <= n/2): sphstab_sim_add_wave with nwave = k, e = 1
 * (EDOM, nothing changed, for a value it refuses). */
int sphstab_sim_add_mode(sphstab_sim *sim, size_t k, double amplitude, double phase,
                         sphstab_field field);
/* The paper's test: add dv to the velocity of particle i. */
int sphstab_sim_kick(sphstab_sim *sim, size_t i, double dv);
/* Start on the growing eigenvector of the scene's amplification matrix at
 * theta = 2 pi k / n (the eigenvalue of largest modulus, which must be real,
 * else SPHSTAB_EDOM), scaled so that the position amplitude is |amplitude|.
 * Periodic chains only (ENOTSUP for fixed ends).  With the artificial
 * stress, XSPH, another EOS or integrator, every component of the
 * scheme's state is set from the eigenvector of sphstab_amplification
 * (densities as -w sin, the rest as cos patterns; its order must be the
 * scheme's, else EINVAL).  Uses the analysis to choose the initial state;
 * the integrator itself never does. */
int sphstab_sim_set_eigenmode(sphstab_sim *sim, const sphstab_scene *scene, size_t k,
                              double amplitude);

/* The projection of a field on the lattice mode k: c = (2/n) sum f_i cos(theta i),
 * s = (2/n) sum f_i sin(theta i) (1/n instead of 2/n for k = 0 and k = n/2):
 * the sums of sphstab_sim_wave_amplitude on the wave nwave = k. */
int sphstab_sim_mode_amplitude(const sphstab_sim *sim, size_t k, sphstab_field field, double *c,
                               double *s);

/* What sphstab_sim_record records. */
typedef enum {
  SPHSTAB_RECORD_VELOCITY,      /* v of particle index */
  SPHSTAB_RECORD_DISPLACEMENT,  /* xi of particle index */
  SPHSTAB_RECORD_MODE_POSITION, /* cos projection of xi on mode index */
  SPHSTAB_RECORD_MODE_VELOCITY, /* cos projection of v on mode index */
  SPHSTAB_RECORD_COUNT
} sphstab_record;

/* ------------------------------------------------------------------------ */
/* Plane waves: every dimension                                             */

/* Add amplitude e cos(k.X_i + phase) to a field at every site X_i, with
 * k_a = 2 pi nwave[a] / box_a (e: the field's components per particle,
 * dim, or n_S for a stress; ignored and may be NULL for the density).  The phase k.X_i is reduced exactly in integers.
 * SPHSTAB_EDOM (nothing changed) for a non-finite amplitude, phase or e,
 * e = 0, a displacement beyond 2^20 box lengths or a density <= 0;
 * ENOTSUP for the density of a scheme without density state. */
int sphstab_sim_add_wave(sphstab_sim *sim, const long *nwave, const double *e, double amplitude,
                         double phase, sphstab_field f);

/* The projection of a field on the wave: the least-squares c, s of
 * f_i = e (c cos(k.X_i) + s sin(k.X_i)) + rest, so that add_wave of
 * amplitude A and phase p on a zero field gives c = A cos p, s = -A sin p.
 * For a self-conjugate wave (sin(k.X_i) = 0 on every site: 2k in the
 * reciprocal lattice of the sites) s = 0.  For the density at k = 0, c is
 * the mean of rho. */
int sphstab_sim_wave_amplitude(const sphstab_sim *sim, const long *nwave, const double *e,
                               sphstab_field f, double *c, double *s);

/* Start on the growing eigenvector of the scene's amplification matrix
 * (sphstab_amplification_k) at theta_a = k_a dx, k_a = 2 pi nwave[a] /
 * box_a: the real eigenvalue of largest modulus (a complex one is EDOM),
 * its position part scaled to length |amplitude|, as a cos(k.X) pattern
 * (continuity: the density by summation, set_state's).  With the artificial
 * stress, XSPH, another EOS or integrator, or a solid, every component of
 * the scheme's state comes from the eigenvector (densities and the
 * stress's deviation from S0 as -w sin(k.X): the block is -i dS, as it is
 * -i drho).  The scene
 * must describe the same scheme (EINVAL otherwise, or if the matrix's order
 * is not the scheme's); k = 0 is EDOM; ENOTSUP for fixed ends (periodic
 * boxes only).  Uses the analysis to choose the initial state; the
 * integrator never does. */
int sphstab_sim_set_eigenmode_k(sphstab_sim *sim, const sphstab_scene *scene, const long *nwave,
                                double amplitude);

/* Record the quantity before the first step and after each of nsteps
 * steps: out[0..nsteps] (room for nsteps + 1).  *done is the number of
 * steps completed (less than nsteps on SPHSTAB_EBLOWUP). */
int sphstab_sim_record(sphstab_sim *sim, size_t nsteps, sphstab_record what, size_t index,
                       double *out, size_t *done);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_SIM_H */
