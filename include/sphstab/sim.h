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
 * A thin 1D SPH integrator that runs, term for term, the schemes the analysis
 * linearises (docs/theory.md section 1): the scene's kernel, mass, EOS, form,
 * density estimator and viscosity, and the paper's leapfrog
 *   v^{n+1/2} = v^{n-1/2} + dt a(x^n, v^{n-1/2}),  x^{n+1} = x^n + dt v^{n+1/2}
 * (continuity density: rho^{n+1} = rho^n + dt drho/dt(x^n, v^{n+1/2})).
 * Particle i sits at x_i = i dx + xi_i; the state is the displacement xi,
 * so that perturbations of 1e-10 dx survive on long chains.  It computes SPH
 * sums only; it never calls the linearisation.
 *
 * Boundaries: SPHSTAB_PERIODIC (chain length L = n dx; needs
 * L > 2 (kappa h + dx/4) + dx) and SPHSTAB_FIXED_ENDS (the particles within
 * one support of each end, i dx < kappa h from either end, are held in place
 * with the uniform density; needs at least one free particle and
 * n dx >= 2 kappa h).
 */

typedef struct sphstab_sim sphstab_sim; /* opaque */
typedef enum { SPHSTAB_PERIODIC, SPHSTAB_FIXED_ENDS } sphstab_boundary;

sphstab_sim *sphstab_sim_alloc(const sphstab_params *p, size_t n, sphstab_boundary b, int *status);
void sphstab_sim_free(sphstab_sim *sim);

/* xi: displacement from site i dx; v: velocity at t - dt/2; NULL means zero.
 * Resets the time to 0 and, for continuity density, sets rho by summation
 * over the new positions.  Held particles keep xi = v = 0.  SPHSTAB_EDOM
 * for a non-finite value or a displacement larger than 2^20 box lengths
 * (n dx): the largest the integrator represents (a step that would make
 * one ends with SPHSTAB_EBLOWUP). */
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
typedef enum { SPHSTAB_VISC_ALWAYS, SPHSTAB_VISC_APPROACH } sphstab_viscosity;
int sphstab_sim_set_viscosity(sphstab_sim *sim, sphstab_viscosity mode);

/* Total momentum m sum v_i (at t - dt/2); 1D only (NaN in 2D/3D). */
double sphstab_sim_momentum(const sphstab_sim *sim);
/* Its dim components into p. */
int sphstab_sim_momentum_k(const sphstab_sim *sim, double *p);

/* The reference sites X_i (count x dim, particle-major; 1D: i dx) and the
 * dim box lengths (1D: n dx). */
int sphstab_sim_sites(const sphstab_sim *sim, double *x);
int sphstab_sim_box(const sphstab_sim *sim, double *length);

/* ------------------------------------------------------------------------ */
/* Perturbations and measurement (built on the integrator's public calls)   */

typedef enum {
  SPHSTAB_FIELD_POSITION, /* xi */
  SPHSTAB_FIELD_VELOCITY, /* v */
  SPHSTAB_FIELD_DENSITY   /* rho, the state of continuity density (only there) */
} sphstab_field;

/* Add amplitude cos(theta i + phase), theta = 2 pi k / n, to a field of the
 * free particles (k <= n/2). */
int sphstab_sim_add_mode(sphstab_sim *sim, size_t k, double amplitude, double phase,
                         sphstab_field field);
/* The paper's test: add dv to the velocity of particle i. */
int sphstab_sim_kick(sphstab_sim *sim, size_t i, double dv);
/* Start on the growing eigenvector of the scene's amplification matrix at
 * theta = 2 pi k / n (the eigenvalue of largest modulus, which must be real,
 * else SPHSTAB_EDOM), scaled so that the position amplitude is |amplitude|.
 * Periodic chains only.  Uses the analysis to choose the initial state; the
 * integrator itself never does. */
int sphstab_sim_set_eigenmode(sphstab_sim *sim, const sphstab_scene *scene, size_t k,
                              double amplitude);

/* The projection of a field on the lattice mode k: c = (2/n) sum f_i cos(theta i),
 * s = (2/n) sum f_i sin(theta i) (1/n instead of 2/n for k = 0 and k = n/2). */
int sphstab_sim_mode_amplitude(const sphstab_sim *sim, size_t k, sphstab_field field, double *c,
                               double *s);

/* What sphstab_sim_record records. */
typedef enum {
  SPHSTAB_RECORD_VELOCITY,      /* v of particle index */
  SPHSTAB_RECORD_DISPLACEMENT,  /* xi of particle index */
  SPHSTAB_RECORD_MODE_POSITION, /* cos projection of xi on mode index */
  SPHSTAB_RECORD_MODE_VELOCITY  /* cos projection of v on mode index */
} sphstab_record;

/* ------------------------------------------------------------------------ */
/* Plane waves: every dimension                                             */

/* Add amplitude e cos(k.X_i + phase) to a field at every site X_i, with
 * k_a = 2 pi nwave[a] / box_a (e: dim components, ignored and may be NULL
 * for the density).  The phase k.X_i is reduced exactly in integers.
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
 * (continuity: the density by summation, set_state's).  The scene must
 * describe the same scheme (EINVAL otherwise); k = 0 is EDOM.  Uses the
 * analysis to choose the initial state; the integrator never does. */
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
