/* sphstab/analysis.h: parameters, scenes and the von Neumann analysis (r, s, amplification, growth, searches). */
#ifndef SPHSTAB_ANALYSIS_H
#define SPHSTAB_ANALYSIS_H

#include <stddef.h>

#include "sphstab/kernel.h"
#include "sphstab/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Conventions (docs/theory.md has the derivations):
 *
 *   - Stress T (sigma) is positive in tension.  Its isotropic part comes
 *     from the equation of state (the field eos), by default sigma(rho) =
 *     -K (1 - rho0/rho), so rho < rho0 is tension; the analysis depends on
 *     it only through sigma and d sigma / d rho at the uniform density,
 *     with c^2 = -d sigma / d rho.  An elastic solid (shear_modulus G > 0
 *     or a deviatoric_prestress S0 != 0) has the total prestress
 *     sigma I + S0, its deviatoric stress as state (Hooke's law with the
 *     Jaumann rate) and the effective stiffness S_eff of docs/theory.md,
 *     "The elastic solid", in place of the fluid's S.
 *   - dx is the nearest-neighbour distance of the lattice; mass is the
 *     particle mass (in 1D a mass per unit area, in 2D per unit length).
 *   - A mode is the plane wave exp(i k.x); theta[a] = k_a dx, a = 0..dim-1,
 *     in Cartesian axes.  In 1D theta = k dx in [0, pi]; theta = pi is the
 *     2 dx mode.
 *   - Lengths, masses and times are in any consistent units: the analysis
 *     is invariant under a change of units and a scene computes in units of
 *     its own (powers of two that put dx, the mass and c/dx near 1), so a
 *     scene at 1e-150 or 1e150 gets the answers of the same scene in
 *     ordinary units, scaled.  An answer that is not representable as a
 *     normal double (over- or underflow) is SPHSTAB_EDOM, or NaN from the
 *     functions that return a double, never a plausible wrong number.
 */

typedef enum {
  SPHSTAB_FORM_PAPER,      /* (sigma_J + Q_IJ)/rho^2, denominators frozen (paper Eq. 3.7) */
  SPHSTAB_FORM_ASYMMETRIC, /* (sigma_J + Q_IJ)/(rho_I rho_J) (paper Eq. 2.9) */
  SPHSTAB_FORM_SYMMETRIC,  /* sigma_I/rho_I^2 + sigma_J/rho_J^2 + Q_IJ/(rho_I rho_J) */
  SPHSTAB_FORM_DIFFERENCE, /* (sigma_J - sigma_I + Q_IJ)/(rho_I rho_J) */
  SPHSTAB_FORM_COUNT
} sphstab_form;

typedef enum {
  SPHSTAB_DENSITY_DEFAULT = -1, /* the default of dim: neighbour in 1D, summation in 2D/3D */
  SPHSTAB_DENSITY_NEIGHBOUR,  /* rho_l = 2m/(x_{l+1} - x_{l-1}) (paper Eq. 3.16; 1D only) */
  SPHSTAB_DENSITY_SUMMATION,  /* rho_I = sum_J m W(|x_I - x_J|), J = I included */
  SPHSTAB_DENSITY_CONTINUITY, /* d rho_I/dt = sum_J m (v_I - v_J).grad_I W */
  SPHSTAB_DENSITY_COUNT
} sphstab_density;

/* The particle lattice of the uniform state.  Each is oriented by its
 * primitive vectors (in units of dx, the nearest-neighbour distance):
 * chain (1); square (1, 0), (0, 1); hexagonal (1, 0), (1/2, sqrt(3)/2);
 * cubic the unit vectors; BCC (-1, 1, 1), (1, -1, 1), (1, 1, -1) over
 * sqrt(3); FCC (0, 1, 1), (1, 0, 1), (1, 1, 0) over sqrt(2) (both on the
 * cubic axes). */
typedef enum {
  SPHSTAB_LATTICE_DEFAULT = 0, /* the chain in 1D, square in 2D, simple cubic in 3D */
  SPHSTAB_LATTICE_CHAIN,       /* 1D */
  SPHSTAB_LATTICE_SQUARE,      /* 2D */
  SPHSTAB_LATTICE_HEXAGONAL,   /* 2D, triangular */
  SPHSTAB_LATTICE_CUBIC,       /* 3D, simple cubic */
  SPHSTAB_LATTICE_BCC,         /* 3D, body-centred cubic */
  SPHSTAB_LATTICE_FCC,         /* 3D, face-centred cubic */
  SPHSTAB_LATTICE_COUNT
} sphstab_lattice;

/* The equation of state sigma(rho) (stress, positive in tension). */
typedef enum {
  SPHSTAB_EOS_LINEAR = 0, /* sigma = -K (1 - rho0/rho) (paper Eq. 3.17) */
  SPHSTAB_EOS_TAIT,       /* P = (K / gamma) ((rho/rho0)^gamma - 1) + P_b, sigma = -P */
  SPHSTAB_EOS_POLYTROPE,  /* P = K (rho/rho0)^gamma, sigma = -P */
  SPHSTAB_EOS_COUNT
} sphstab_eos;

/* The time integrator of the scheme (docs/theory.md, "The time
 * integrators"), each with one force evaluation per step; a(x, v, rho) is
 * the acceleration with the viscosity at the velocity v given. */
typedef enum {
  SPHSTAB_INTEGRATOR_LEAPFROG = 0, /* the paper's: v^{n+1/2} = v^{n-1/2} + dt a(x^n, v^{n-1/2}),
                                      x^{n+1} = x^n + dt v^{n+1/2}; state (v^{n-1/2}, x^n[, rho^n]) */
  SPHSTAB_INTEGRATOR_KDK,          /* kick-drift-kick velocity Verlet (GADGET-2, SWIFT, Phantom):
                                      a^n = a(x^n, v^{n-1/2} + (dt/2) a^{n-1}), then the leapfrog's
                                      kick and drift; state (v^{n-1/2}, x^n[, rho^n], a^{n-1}) */
  SPHSTAB_INTEGRATOR_PEC,          /* PySPH's PECIntegrator: y^{n+1/2} = y^n + (dt/2) F(y^{n-1/2}),
                                      y^{n+1} = y^n + dt F(y^{n+1/2}), y = (v, x[, rho]);
                                      state (y^n, y^{n-1/2}) */
  SPHSTAB_INTEGRATOR_EPEC,         /* PySPH's EPECIntegrator (its solid scheme's default):
                                      y^{n+1/2} = y^n + (dt/2) F(y^n), y^{n+1} = y^n + dt F(y^{n+1/2});
                                      state y^n */
  SPHSTAB_INTEGRATOR_COUNT
} sphstab_integrator;

/* The largest order of an amplification matrix: 3D, PEC, continuity
 * density, an elastic solid (sphstab_scene_order): 2 (3 + 3 + 1 + 6). */
#define SPHSTAB_MAX_ORDER 26

/* The parameters of a scene, grouped by what a change re-plans (docs/api.md,
 * "Parameters").  Set every field through sphstab_params_init first: it
 * sets `size`, by which the library knows which fields a program built
 * against an older header has; fields appended after it take their
 * defaults (docs/api.md, "Binary compatibility"). */
typedef struct {
  size_t size;                  /* sizeof(sphstab_params) as the caller compiled it */
  /* Geometry (re-plans the kernel table and the shells or neighbour table). */
  const sphstab_kernel *kernel; /* NULL: cubic */
  int dim;                      /* 1, 2 or 3 */
  sphstab_lattice lattice;      /* SPHSTAB_LATTICE_DEFAULT: the default of dim */
  double dx, h;
  /* Material (re-plans the coefficients only). */
  double mass, rho0;
  double bulk_modulus;          /* K of the equation of state (sigma = -K (1 - rho0/rho)) */
  sphstab_eos eos;              /* SPHSTAB_EOS_LINEAR; Tait: K = rho0 c0^2 */
  double gamma;                 /* exponent of the Tait and polytropic EOS (7), > 0 */
  double background_pressure;   /* P_b of the Tait EOS (0; must be 0 with another eos) */
  /* The scheme. */
  sphstab_form form;
  sphstab_density density;
  /* Viscosity. */
  double alpha, epsilon;        /* Q_IJ = alpha rho c h v_IJ.x_IJ / (|x_IJ|^2 + epsilon h^2) */
  /* Remedies.  Artificial stress (Monaghan 2000; Gray, Monaghan & Swift
   * 2001): the term (R_I + R_J) f_IJ^n, f = W(r)/W(dp), R = -as_epsilon
   * sigma/rho^2 in tension and +as_epsilon_c sigma/rho^2 in compression;
   * 0 = off. */
  double as_epsilon, as_epsilon_c;
  double as_n;                  /* the exponent n (4) */
  double as_dp;                 /* dp in W(dp); 0: dx */
  int as_frozen;                /* 0: R per particle (as PySPH); 1: R of the uniform state */
  double xsph_epsilon;          /* XSPH velocity smoothing; 0 = off */
  /* The time integrator. */
  sphstab_integrator integrator; /* SPHSTAB_INTEGRATOR_LEAPFROG */
  double dt;
  /* The elastic solid (0.3.0): the shear modulus G >= 0 and the
   * deviatoric prestress S0, a symmetric traceless 3 x 3 tensor, row-major
   * (1D: [0] = xx is read; 2D, plane strain: xx [0], xy [1] = [3], yy [4],
   * zz [8] = -(xx + yy), or 0 to imply it; 3D: all nine).  The total
   * prestress is sigma_iso(rho) I + S0.  G = 0 and S0 = 0 (the defaults): the fluid. */
  double shear_modulus;
  double deviatoric_prestress[9];
} sphstab_params;

/* The paper's scene in tension: cubic, dim 1, dx = h = 1, mass 1,
 * rho0 = 1.01 (strain -0.01), K = 1, alpha = epsilon = 0, dt = 0.1,
 * paper form, the default density (SPHSTAB_DENSITY_DEFAULT: the paper's
 * neighbour density in 1D, summation in 2D/3D) and lattice; no artificial
 * stress (as_n 4, as_dp 0, per-particle R), no XSPH, the linear EOS (gamma 7,
 * no background pressure), the leapfrog. */
void sphstab_params_init(sphstab_params *p);

/* The same defaults for a struct of `size` bytes, sizeof(sphstab_params) as
 * the caller compiled it: the fields this library knows that fit in size
 * (the others zero) and p->size = size.  C and C++ programs get it through
 * sphstab_params_init, a macro below, so that their struct's size is the
 * one recorded; a binding calls it with its struct's size.  SPHSTAB_EINVAL
 * (nothing written) for NULL, a size shorter than 0.3.0's struct, the
 * first with `size`, or longer than 64 KiB (no struct: Fortran's -1 as
 * a size).  A size longer than this library's struct (a program
 * built against a later header) is recorded, and every call given that
 * struct refuses it with SPHSTAB_EINVAL naming "size". */
int sphstab_params_init_size(sphstab_params *p, size_t size);
#define sphstab_params_init(p) ((void)sphstab_params_init_size((p), sizeof(sphstab_params)))

/* Check the fields of a parameter set without planning a scene: SPHSTAB_OK,
 * EINVAL (NULL, a size that is not a header's struct, dim other than 1, 2
 * or 3, unknown enum value, a lattice of another dimension than dim, a
 * nonzero background pressure with another EOS than Tait, a nonzero
 * deviatoric_prestress entry that dim does not read), EDOM (a number
 * outside its domain, a non-finite background pressure included, kappa
 * h/dx above the limit of sphstab_scene_alloc, or, with artificial
 * stress, W(dp, h) = 0: dp outside the support) or ENOTSUP (a combination
 * this version does not analyse: the neighbour density in 2D/3D, XSPH
 * with an elastic solid). */
int sphstab_params_check(const sphstab_params *p);

/* The same check, naming what is wrong: on failure *field is the name of
 * the first offending member of sphstab_params ("h", "lattice", ...) and
 * *reason a static sentence saying why; both are NULL on success.  Either
 * pointer may be NULL. */
int sphstab_params_check_field(const sphstab_params *p, const char **field, const char **reason);

typedef struct sphstab_scene sphstab_scene; /* opaque */

/* Plan a scene: validate (kappa h/dx must be below 4097 in 1D: at most
 * 4096 shells; at most 64 in 2D and 12 in 3D, the neighbour table's
 * bound; so that every search is bounded), then precompute the neighbours
 * within the support with W, W', W'', the uniform density of the
 * estimator, T, c, the viscous coefficients and what the searches need.
 * A neighbour on the support edge counts with half its inner limits (the
 * symmetric derivative; it matters only where f, f' or f'' do not vanish
 * there, as for the quadratic and the truncated Gaussian); "on the edge"
 * means within 4 eps relative of it (a shell j with
 * |j - kappa h/dx| <= 4 eps kappa h/dx), so that h = 2.5 dx computed in
 * floating point is on the edge whichever way h/dx rounds.  Planning fails
 * with SPHSTAB_EDOM when a derived quantity is out of range even in the
 * scene's units: a uniform density of the estimator more than 1e75 from
 * m / dx^d (the summation density of a kernel far narrower than dx), rho0
 * or K more than 1e308 from their natural scale (m / dx^d, rho c^2), or
 * c dt / dx below 1e-308; and for an elastic solid with per-particle
 * artificial stress (as_frozen 0) when a principal stress of the total
 * prestress is 0 to round-off (64 eps of the largest; uniaxial stress has
 * two), where R is not differentiable: set as_frozen (R of the uniform
 * state) or add a small lateral stress.  (sphstab_params_check cannot see
 * that case: it needs the uniform density.)  NULL on failure, with the reason in *status
 * (status may be NULL). */
sphstab_scene *sphstab_scene_alloc(const sphstab_params *p, int *status);
void sphstab_scene_free(sphstab_scene *sc);

/* Re-plan a scene for new parameters.  Only what changed is recomputed:
 * material (mass, rho0, K), viscosity alpha, dt and form cost O(1); kernel,
 * dim, lattice, dx, h, epsilon and density recompute the neighbours, and so
 * does turning the artificial stress, XSPH or the elastic solid (shear
 * modulus or prestress) on or off, or changing as_n or as_dp while the
 * artificial stress is on.  Parameters that differ from the scene's in
 * rho0, bulk_modulus and dt alone (every other field the same bytes once
 * the defaults are resolved, and the padding between fields too) take
 * sphstab_scene_set_material's path, with the same results.  On failure
 * the scene is unchanged.  A scene must not be re-planned while another
 * thread evaluates it. */
int sphstab_scene_set_params(sphstab_scene *sc, const sphstab_params *p);

/* The scene's parameters into a struct of `size` bytes (sizeof as the
 * caller compiled it; p->size = size): the fields that fit, those of a
 * later header than this library's zero.  C and C++ get it through
 * sphstab_scene_get_params, a macro with the caller's sizeof; the function
 * of that name (for bindings) writes this library's struct.  EINVAL
 * (nothing written) for NULL or a size shorter than 0.3.0's struct or
 * longer than 64 KiB. */
int sphstab_scene_get_params_size(const sphstab_scene *sc, sphstab_params *p, size_t size);
int sphstab_scene_get_params(const sphstab_scene *sc, sphstab_params *p);
#define sphstab_scene_get_params(sc, p) sphstab_scene_get_params_size((sc), (p), sizeof(sphstab_params))

/* The fast path of a map over the stress state: new rho0 and K (both
 * finite and > 0, else EDOM), everything else kept; O(1), equal to
 * sphstab_scene_set_params with those two fields changed. */
int sphstab_scene_set_material(sphstab_scene *sc, double rho0, double bulk_modulus);

/* The threads the 2D/3D searches of this scene may use (the zone grid's
 * sums when it is planned, and the pass over it of sphstab_stability,
 * sphstab_dt_max and sphstab_max_growth): 1 (the default) serial, 0 every
 * online core, n > 1 up to n (at most 64); EDOM for n < 0.  The results are
 * bit for bit the same whatever the number.  Kept by set_params and
 * set_material; a setup call, not to be made while another thread uses the
 * scene.  1D searches are serial (their grid is small). */
int sphstab_scene_set_threads(sphstab_scene *sc, int threads);
int sphstab_scene_threads(const sphstab_scene *sc); /* -1 for NULL */

double sphstab_scene_density(const sphstab_scene *sc);     /* uniform rho of the chosen estimator */
double sphstab_scene_stress(const sphstab_scene *sc);      /* T, positive in tension */
/* c, with c^2 = -d sigma / d rho at the uniform density (K rho0 / rho^2 for
 * the linear EOS, (K / rho) (rho / rho0)^gamma for Tait, gamma K (rho /
 * rho0)^gamma / rho for the polytrope); it sets the viscosity's nu. */
double sphstab_scene_sound_speed(const sphstab_scene *sc);
/* 1D: the number of shells j >= 1 with j dx <= kappa h.  2D/3D: the number
 * of lattice neighbours x_j != 0 with |x_j| <= kappa h. */
size_t sphstab_scene_shells(const sphstab_scene *sc);
size_t sphstab_scene_dim(const sphstab_scene *sc);   /* dim; 0 for NULL */
/* The order of the amplification matrix, the length of the state of the
 * integrator: with n = 2 dim (+ 1 with continuity density), n for the
 * leapfrog and EPEC, n + dim for KDK (its stored acceleration), 2 n for
 * PEC (the state and its half step); at most SPHSTAB_MAX_ORDER; 0 for
 * NULL.  An elastic solid adds its stress block to n: 1, 3 or 6 components
 * (3D PEC with continuity density: 2 (3 + 3 + 1 + 6) = SPHSTAB_MAX_ORDER). */
size_t sphstab_scene_order(const sphstab_scene *sc);
/* The lattice, resolved (never DEFAULT, but SPHSTAB_LATTICE_DEFAULT for NULL). */
sphstab_lattice sphstab_scene_lattice(const sphstab_scene *sc);

/* ------------------------------------------------------------------------ */
/* Analysis at one mode: the 1D forms (dim 1; ENOTSUP otherwise)           */
/* theta in [0, pi], else SPHSTAB_EDOM; EINVAL for NULL.                    */

/* r(theta) >= 0 (viscous damping) and s(theta) (restoring, < 0 stable) of
 * dv^{n+1/2} = (1 - r dt) dv^{n-1/2} + s dt dx^n (paper Eqs. A.29-A.32,
 * generalised to all shells, forms and density estimators).  With XSPH or
 * continuity density s is that of the equivalent two-variable scheme,
 * s = chi k_x (+ 2 m S1 k_rho), the one number that decides growth, dt
 * limits and the verdict under every integrator (docs/theory.md); it
 * includes the artificial stress. */
int sphstab_rs(const sphstab_scene *sc, double theta, double *r, double *s_out);

/* A bound on the round-off in s(theta): |s| at or below it is zero as far
 * as double precision can tell.  It is the rule the verdict uses: 8 (n + 4)
 * eps times the sum of the magnitudes of the terms of s, each shell's W'_j
 * and W''_j counted as its magnitude plus the kernel's largest |W'|, |W''|
 * on the support (the error of a value that should be 0, such as W'' on an
 * inflection point, is a few eps of those, whatever fused multiply-adds the
 * compiler uses). */
int sphstab_s_roundoff(const sphstab_scene *sc, double theta, double *bound);

/* The amplification matrix, row-major, of order n = sphstab_scene_order(sc),
 * on the integrator's state: leapfrog (dv^{n-1/2}, dx^n[, -i drho^n]);
 * KDK (dv^{n-1/2}, dx^n[, -i drho^n], da^{n-1}); PEC (dv^n, dx^n[, -i
 * drho^n], dv^{n-1/2}, dx^{n-1/2}[, -i drho^{n-1/2}]); EPEC (dv^n, dx^n[,
 * -i drho^n]).  An elastic solid appends -i dS (its deviatoric stress:
 * 1D xx; 2D xx, yy, xy; 3D xx, yy, zz, xy, xz, yz) after the density in
 * each copy of the state (before KDK's da^{n-1}).  a has room for
 * sphstab_scene_order(sc)^2 values (in 1D at most 64: PEC, continuity, a solid). */
int sphstab_amplification(const sphstab_scene *sc, double theta, double *a, size_t *n);

/* Eigenvalues of the amplification matrix, by decreasing modulus (room for
 * sphstab_scene_order(sc), at most 8 in 1D).  KDK's and PEC's are formed
 * from the scalar scheme of (r, s) and the neutral roots of continuity
 * (docs/theory.md), not by a general eigensolver. */
int sphstab_eigenvalues(const sphstab_scene *sc, double theta, double *re, double *im, size_t *n);

/* Growth: per step |lambda_max|, per unit time ln|lambda_max| / dt, and
 * semi-discrete (dt -> 0) Re (-r + sqrt(r^2 + 4 s)) / 2.  An s within its
 * round-off bound (sphstab_s_roundoff) is taken as 0, as the verdict and
 * the searches take it, so a neutral mode reports +0 growth, not noise.
 * The rate is accurate for every representable dt: below c dt / dx ~
 * 1e-150 it is formed without s dt^2 (it tends to the semi-discrete rate),
 * above ~1e150 from the logarithms (the factor |lambda| ~ s dt^2 may then
 * be out of range: SPHSTAB_EDOM for the factor alone).  That is the
 * leapfrog's; KDK's and PEC's roots are formed in the same three regimes
 * (docs/theory.md), to a few eps relative to |lambda| - 1 except for a
 * nearly neutral oscillation, where 1 / |omega dt|^2 of that is lost.  The
 * semi-discrete rate does not depend on the integrator. */
int sphstab_growth_factor(const sphstab_scene *sc, double theta, double *factor);
int sphstab_growth_rate(const sphstab_scene *sc, double theta, double *rate);
int sphstab_growth_semidiscrete(const sphstab_scene *sc, double theta, double *rate);

/* ------------------------------------------------------------------------ */
/* Analysis at one wave vector: every dimension                             */

/* theta has dim components, theta[a] = k_a dx (any finite values: the
 * analysis is periodic over the reciprocal lattice).  In 1D each equals the
 * scalar function at theta[0] (reduced to [0, pi] by symmetry). */

/* The dim x dim matrices, row-major, of
 * dv^{n+1/2} = (I - R dt) dv^{n-1/2} + S dt dx^n: R >= 0 the viscous
 * damping, S the restoring matrix (a positive eigenvalue grows where S is
 * symmetric; where it is not, without viscosity).  For
 * continuity density S is the matrix of the equivalent summation scheme,
 * as sphstab_rs gives s; for an elastic solid S is the effective stiffness
 * S_eff (not symmetric under a deviatoric prestress).  Each matrix is
 * given to the accuracy of its largest entry: EDOM when that entry is not
 * 0 and not a normal double in the caller's units (subnormal, 0 by
 * underflow or beyond DBL_MAX), while smaller entries (round-off parts, in
 * units far from 1) may be subnormal or 0 there. */
int sphstab_rs_k(const sphstab_scene *sc, const double *theta, double *r, double *s_out);

/* The eigenvalues of that S, by increasing real part, into re[dim] and
 * im[dim], as the verdict reads them: an imaginary part within the
 * round-off rule is 0 (for an elastic solid 1e-7 of the Frobenius norm of
 * S: a defective pair splits like sqrt(eps)), and *flutter is 1 when a
 * pair stands off the real axis beyond it (without viscosity such a mode
 * grows for every dt, even where every real part is negative), else 0.
 * Where S is symmetric (a fluid but for per-particle artificial stress
 * in 2D/3D, a solid without prestress) they are real and *flutter is 0.
 * EDOM if one is not representable in the caller's units. */
int sphstab_stiffness_eigenvalues_k(const sphstab_scene *sc, const double *theta, double *re,
                                    double *im, int *flutter);

/* The amplification matrix, row-major, of order n = sphstab_scene_order(sc)
 * (room for its square, at most SPHSTAB_MAX_ORDER^2 = 676): the basis of
 * sphstab_amplification with dim components per vector (dv, dx, then
 * -i drho^n for continuity density; KDK then da^{n-1}; PEC then the half
 * step of the same). */
int sphstab_amplification_k(const sphstab_scene *sc, const double *theta, double *a, size_t *n);

/* Its eigenvalues by decreasing modulus, then real part, then imaginary
 * part (room for sphstab_scene_order(sc), at most SPHSTAB_MAX_ORDER). */
int sphstab_eigenvalues_k(const sphstab_scene *sc, const double *theta, double *re, double *im,
                          size_t *n);

int sphstab_growth_factor_k(const sphstab_scene *sc, const double *theta, double *factor);
int sphstab_growth_rate_k(const sphstab_scene *sc, const double *theta, double *rate);
int sphstab_growth_semidiscrete_k(const sphstab_scene *sc, const double *theta, double *rate);

/* ------------------------------------------------------------------------ */
/* Many modes per call                                                      */

/*
 * The per-mode functions over count modes of one scene.  Mode i is at
 * theta + i * theta_stride (the 1D forms: one double; the _kn forms: dim
 * doubles) and writes its outputs at out + i * out_stride (strides in
 * doubles; r and s of the _kn forms are dim x dim at a stride of at least
 * dim^2, eigenvalues sphstab_scene_order values at a stride of at least
 * that).  Each output equals the per-mode call's to the last bit, for
 * every theta (equispaced theta included).  They allocate nothing and only read the scene (several threads may use one
 * const scene).  On failure they return the status of the first failing
 * mode; the outputs of the modes before it are written, the rest are not.
 * EINVAL, nothing written, for a NULL scene or array (count > 0), for a
 * count beyond PTRDIFF_MAX / 8 (a negative count converted, whatever the
 * strides), for a count and stride whose last element lies beyond what a
 * size_t addresses,
 * and, when count > 1, for an output of several values a mode (r and s of
 * the _kn forms in 2D/3D, eigenvalues, amplification matrices) at a stride
 * below that number, which would overlap one mode's outputs with the next's.
 */
int sphstab_rs_n(const sphstab_scene *sc, size_t count, const double *theta, size_t theta_stride,
                 double *r, double *s, size_t out_stride);
int sphstab_growth_rate_n(const sphstab_scene *sc, size_t count, const double *theta,
                          size_t theta_stride, double *rate, size_t rate_stride);
int sphstab_growth_factor_n(const sphstab_scene *sc, size_t count, const double *theta,
                            size_t theta_stride, double *factor, size_t factor_stride);
int sphstab_growth_semidiscrete_n(const sphstab_scene *sc, size_t count, const double *theta,
                                  size_t theta_stride, double *rate, size_t rate_stride);
int sphstab_eigenvalues_n(const sphstab_scene *sc, size_t count, const double *theta,
                          size_t theta_stride, double *re, double *im, size_t out_stride);
int sphstab_rs_kn(const sphstab_scene *sc, size_t count, const double *theta, size_t theta_stride,
                  double *r, double *s, size_t out_stride);
int sphstab_growth_rate_kn(const sphstab_scene *sc, size_t count, const double *theta,
                           size_t theta_stride, double *rate, size_t rate_stride);
int sphstab_growth_semidiscrete_kn(const sphstab_scene *sc, size_t count, const double *theta,
                                   size_t theta_stride, double *rate, size_t rate_stride);
int sphstab_eigenvalues_kn(const sphstab_scene *sc, size_t count, const double *theta,
                           size_t theta_stride, double *re, double *im, size_t out_stride);

/* The amplification matrix of each mode (order n = sphstab_scene_order(sc):
 * n^2 values row-major at a stride of at least n^2) and the growth factor
 * of the _kn family, with the conventions above. */
int sphstab_amplification_n(const sphstab_scene *sc, size_t count, const double *theta,
                            size_t theta_stride, double *a, size_t a_stride);
int sphstab_amplification_kn(const sphstab_scene *sc, size_t count, const double *theta,
                             size_t theta_stride, double *a, size_t a_stride);
int sphstab_growth_factor_kn(const sphstab_scene *sc, size_t count, const double *theta,
                             size_t theta_stride, double *factor, size_t factor_stride);

/* The growth rate of the one mode theta (dim components) over count stress
 * states: rho0[i * stride] and K[i * stride] (K NULL: the scene's K) in place
 * of the scene's, everything else kept; each rate equals that of
 * sphstab_growth_rate_k after sphstab_scene_set_material, to the last bit.
 * The lattice sums of the mode are computed once (an h/dx x strain map at
 * fixed theta costs O(1) per cell).  Same conventions as above. */
int sphstab_growth_rate_materials(const sphstab_scene *sc, const double *theta, size_t count,
                                  const double *rho0, const double *K, size_t stride, double *rate,
                                  size_t rate_stride);

/* ------------------------------------------------------------------------ */
/* Searches over all modes                                                  */

/* The summed-W'' criterion: positive means a mode grows for every dt and
 * viscosity (an elastic solid under a deviatoric prestress: for every dt
 * without viscosity; with viscosity its damped roots decide, the verdict).  In 1D it is c_T T sum over odd j of W''(j dx) (paper Eq. 5.1);
 * in 2D/3D the largest eigenvalue of (c_T T / 4) T(K) over the zone-boundary
 * modes K at which every sin(K.x_j) vanishes (docs/theory.md); for an
 * elastic solid the largest real part of the eigenvalues of
 * (c_T sigma0 / 4) T(K), sigma0 = T I + S0 (G does not enter: its terms
 * vanish with t at those modes).  With
 * artificial stress the AS kernel's term is added (1D: 2 kappa(T) T sum
 * over odd j of W_AS''(j dx)), and with XSPH the value is multiplied by
 * chi at that mode, so that it keeps the sign of s at the 2 dx mode. */
int sphstab_criterion(const sphstab_scene *sc, double *value);

/* The largest dt with max over all modes of |lambda| <= 1 under the
 * scene's integrator; 0 when no dt is stable; +inf when no mode limits it
 * (nothing within the support).  Per mode the limit is a closed form
 * (docs/theory.md): leapfrog 4 / (r + sqrt(r^2 - 4 s)), KDK
 * 2 / (r + sqrt(r^2 - s)), PEC and EPEC the root of a cubic (for a real
 * semi-discrete root omega < 0: 1 / |omega| and 2 / |omega|); PEC and
 * EPEC amplify every undamped oscillation, so without viscosity their
 * dt_max is 0.
 *
 * The verdict, dt_max and the fastest mode come from one search over the
 * same modes with the same round-off rule, so that they cannot contradict
 * each other: unstable implies dt_max = 0, and then the fastest rate is
 * positive; otherwise the fastest rate is positive only for dt > dt_max.
 * With the leapfrog and KDK, dt_max = 0 only when the scene is unstable;
 * with PEC and EPEC also when a stable or marginal scene has an undamped
 * mode.
 * The first of the three calls on a scene runs that search (cost O(n) per
 * refinement evaluation plus a pass over the planned grid) and the scene
 * keeps its answers: the others answer from them, until
 * sphstab_scene_set_params, sphstab_scene_set_material or
 * sphstab_scene_set_threads changes the scene and the next call searches
 * again.  Calls on one scene from several threads are safe (the kept
 * answers are under a lock). */
int sphstab_dt_max(const sphstab_scene *sc, double *dt);

/* The fastest-growing mode over theta in (0, pi] (1D): its theta and growth
 * rate ln|lambda_max| / dt (a dense scan refined by GSL's Brent minimiser).
 * When every mode decays (viscosity, dt below dt_max) the supremum is the
 * neutral long-wave limit and the result is theta = 0, rate = 0; when all
 * modes are neutral the tie goes to the largest theta.  ENOTSUP in 2D/3D. */
int sphstab_max_growth(const sphstab_scene *sc, double *theta, double *rate);

/* The same over the Brillouin zone in every dimension: theta has room for
 * dim components. */
int sphstab_max_growth_k(const sphstab_scene *sc, double *theta, double *rate);

/* The verdict does not depend on the integrator: it is the sign of s (of
 * the semi-discrete system), and a mode with s > 0 grows for every dt
 * under every integrator.  Where S is not symmetric (per-particle
 * artificial stress in 2D/3D, an elastic solid's deviatoric prestress) a
 * pair of eigenvalues of S off the real axis (flutter) counts as growth
 * without viscosity; with viscosity the mode's semi-discrete rate decides
 * (damped flutter can be stable, and so can a mode with two real positive
 * eigenvalues of S or a pair of positive real part), but for a mode where
 * det(-S) < 0 forces a growing real root at every viscosity. */
typedef enum {
  SPHSTAB_STABLE = 0, /* s < 0 for every mode: stable for dt <= dt_max */
  SPHSTAB_MARGINAL,   /* max of s is 0 (to round-off): a neutral mode, no exponential
                         growth, but a double root lambda = 1 (a Jordan block without
                         viscosity) whose displacement can drift linearly in time */
  SPHSTAB_UNSTABLE,   /* s > 0 somewhere: unstable for every dt and viscosity (S not
                         symmetric: some mode grows at this viscosity however small dt) */
  SPHSTAB_VERDICT_COUNT
} sphstab_verdict;

/* The verdict and dt_max (either output may be NULL). */
int sphstab_stability(const sphstab_scene *sc, sphstab_verdict *verdict, double *dt_max);

/* ------------------------------------------------------------------------ */
/* Where is a scene stable along one parameter?                             */

/* The parameter that sphstab_stable_intervals varies. */
typedef enum {
  SPHSTAB_AXIS_H_OVER_DX = 0,        /* h = x dx (x > 0) */
  SPHSTAB_AXIS_STRAIN,               /* rho0 = rho (1 - x) at the estimator's uniform rho (x < 1) */
  SPHSTAB_AXIS_AS_EPSILON,           /* as_epsilon = x (x >= 0) */
  SPHSTAB_AXIS_BACKGROUND_PRESSURE,  /* background_pressure = x (the Tait EOS only) */
  SPHSTAB_AXIS_DT,                   /* dt = x (x > 0) */
  SPHSTAB_AXIS_SHEAR_MODULUS,        /* shear_modulus = x (x >= 0; 0 with S0 = 0: the fluid) */
  SPHSTAB_AXIS_PRESTRESS,            /* deviatoric_prestress = x S0 / |S0| (x >= 0), S0 p's own
                                        and |S0| its von Mises magnitude sqrt(3/2 S0:S0) (3 x 3;
                                        2D zz = -(xx + yy), 1D yy = zz = -xx/2): a uniaxial
                                        stress s has |s|, a pure shear tau sqrt(3) |tau| */
  SPHSTAB_AXIS_COUNT
} sphstab_axis;

/* The intervals of [lo, hi] along axis where the scene of p (with that one
 * field changed) is stable or marginal for every mode at p's dt: the full
 * verdict, sphstab_stability's verdict not unstable and dt <= dt_max (a
 * map cell's SPHSTAB_CELL_STABLE or SPHSTAB_CELL_MARGINAL), not the 2 dx
 * criterion alone, which does not certify a remedy.
 *
 * Method: the verdict at 65 equispaced points of [lo, hi] (ends
 * included), each change between neighbours located by bisection on the
 * same verdict to 1e-10 (hi - lo); every reported end is a point where
 * the verdict holds (the good side of the final bracket).  Intervals or
 * gaps narrower than (hi - lo) / 64 may be missed: narrow the range to
 * resolve them.  The dt axis needs no scan (one search: [lo, min(hi,
 * dt_max)], the stable time steps of a scene being [0, dt_max]); its end
 * is checked as a good point and moved down if the scene at that dt finds
 * a dt_max a few ulps lower (dt_max moves by up to about 1e-15 relative
 * with the dt it is computed at).  Work: at most
 * 65 + 40 x 64 searches over the modes, typically 65 + 40 per end.  The
 * h/dx axis re-plans the geometry at each point (seconds a point in 3D at
 * h/dx 5), so there the bisections share a budget of 320 points: the
 * first 8 ends to 1e-10 (hi - lo), later ones to the bisection step the
 * budget left them (at worst the sample spacing), each still a point
 * where the verdict holds; at most 65 + 320 re-plans.
 *
 * bounds receives the intervals as pairs (a0, b0, a1, b1, ...), ascending,
 * room for cap pairs; *n is the number of intervals, which may exceed cap
 * (then only the first cap are written, as snprintf does); at most 33.
 * EINVAL (NULL p or n, bounds NULL with cap > 0, a cap of more pairs than
 * any array holds (a negative count converted), an unknown axis, the
 * background-pressure axis without the Tait EOS, the prestress axis with
 * p's deviatoric_prestress 0: no direction), EDOM (lo or hi not
 * finite, lo > hi, outside the axis' domain), or the status of the plan
 * of p itself, of the parameter check at lo and at hi, or of a plan or
 * search that failed; nothing is written on failure. */
int sphstab_stable_intervals(const sphstab_params *p, sphstab_axis axis, double lo, double hi,
                             double *bounds, size_t cap, size_t *n);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_ANALYSIS_H */
