/* sphstab.h: von Neumann stability analysis of 1D SPH, after Swegle, Hicks & Attaway (1995). */
#ifndef SPHSTAB_H
#define SPHSTAB_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Conventions (docs/theory.md has the derivations):
 *
 *   - Stress T (sigma) is positive in tension.  The equation of state is
 *     sigma(rho) = -K (1 - rho0/rho), so rho < rho0 is tension.
 *   - A kernel is W(u, h) = C_d h^-d f(u/h) with support kappa h; W' and W''
 *     are derivatives with respect to the distance u.  Each kernel keeps its
 *     own conventional kappa (cubic 2, quartic 2.5, quintic 3, Wendland 2,
 *     Gaussian 3, quadratic 2); sphstab_h_from_support_radius() and
 *     sphstab_h_from_dehnen_aly() convert from the other conventions.
 *   - theta = k dx in [0, pi]; theta = pi is the 2 dx mode.
 *   - Lengths, masses and times are in any consistent units; in 1D the mass
 *     is a mass per unit area.
 *
 * Every function that can fail returns a status code and writes its outputs
 * only on success.  Functions that return a double return NaN for invalid
 * input.  The library has no global state, never prints and never aborts.
 */

#define SPHSTAB_VERSION "0.1.0"
#define SPHSTAB_VERSION_MAJOR 0
#define SPHSTAB_VERSION_MINOR 1
#define SPHSTAB_VERSION_PATCH 0

/* Status codes. */
enum {
  SPHSTAB_OK = 0,
  SPHSTAB_EINVAL,  /* NULL pointer, unknown name or enum value */
  SPHSTAB_EDOM,    /* number outside its domain: NaN, infinite, non-positive length, ... */
  SPHSTAB_ENOMEM,  /* allocation failed */
  SPHSTAB_ENOTSUP, /* valid request that this version does not support (dim 2 and 3) */
  SPHSTAB_ENOCONV, /* an iterative search or quadrature did not reach its tolerance */
  SPHSTAB_EBLOWUP  /* a simulation step produced a non-finite state (the last finite one is kept) */
};

/* A static English sentence describing a status code (never NULL). */
const char *sphstab_strerror(int status);

/* ------------------------------------------------------------------------ */
/* Kernels                                                                   */

typedef struct sphstab_kernel sphstab_kernel; /* opaque */

/* The built-in table, in a fixed order: cubic, quartic, quintic,
 * wendland-c2, wendland-c4, wendland-c6, gaussian, quadratic. */
size_t sphstab_kernel_count(void);
const sphstab_kernel *sphstab_kernel_get(size_t i); /* NULL if i is out of range */
const sphstab_kernel *sphstab_kernel_find(const char *name); /* NULL if unknown */
const char *sphstab_kernel_name(const sphstab_kernel *k);    /* NULL for NULL */
double sphstab_kernel_support(const sphstab_kernel *k);      /* kappa, NaN for NULL */

/* Descriptive data of a kernel. */
typedef struct {
  const char *name;
  const char *description;
  double support;        /* kappa, in units of h */
  double norm[3];        /* C_1, C_2, C_3 */
  double norm_abserr[3]; /* 0 where C_d is exact; quadrature error estimate otherwise */
  size_t nbreak;         /* piece boundaries of f in (0, kappa] */
  const double *breaks;  /* (the last one is kappa) */
  int edge_continuous;   /* 1 if f and f' vanish continuously at kappa */
  int user;              /* 1 for a kernel made by sphstab_kernel_alloc() */
  int numeric_df;        /* 1 if f' is computed by numerical differentiation */
  int numeric_d2f;       /* 1 if f'' is computed by numerical differentiation */
} sphstab_kernel_info;

int sphstab_kernel_get_info(const sphstab_kernel *k, sphstab_kernel_info *info);

/* W, W' = dW/du and W'' = d2W/du2 at distance u >= 0 with smoothing length
 * h > 0 in dimension dim (1, 2 or 3).  NULL outputs are skipped.  All three
 * are 0 for u >= kappa h. */
int sphstab_kernel_eval(const sphstab_kernel *k, int dim, double u, double h,
                        double *w, double *dw, double *d2w);

/* Sigma(h/dx) = sum over odd j >= 1 with j dx <= kappa h of f''(j dx / h),
 * for the kernel's 1D function f (the analysis is 1D).  A shell exactly on
 * the support edge counts with half its inner limit (the symmetric
 * derivative; it matters only where f'' does not vanish at the edge, as for
 * the quadratic).  The summed-W''
 * criterion is C_1 Sigma / h^3 = sum over odd j of W''(j dx).  NaN for a NULL
 * kernel or a non-finite or non-positive h/dx. */
double sphstab_odd_w2_sum(const sphstab_kernel *k, double h_over_dx);

/* A user-defined kernel: the caller supplies f on [0, support) and,
 * optionally, f', f'' and the normalisations.  What is missing is computed:
 * f' and f'' by GSL's adaptive central differences of the even extension of
 * f (typical absolute error 1e-10 for f' and 1e-7 for f'' when only f is
 * given, 1e-10 for f'' when f' is given, for smooth f of order one; much
 * worse next to a kink), C_d by GSL's CQUAD quadrature to 1e-12 relative.
 * The callbacks must be pure functions of q (they may be called from several
 * threads at once) and must stay valid, with data, for the kernel's life. */
typedef struct {
  const char *name; /* copied */
  double support;   /* kappa > 0 */
  double (*f)(double q, void *data);
  double (*df)(double q, void *data);  /* NULL: numerical */
  double (*d2f)(double q, void *data); /* NULL: numerical */
  double norm[3];                      /* C_1, C_2, C_3; 0 means compute */
  void *data;
} sphstab_kernel_def;

sphstab_kernel *sphstab_kernel_alloc(const sphstab_kernel_def *def, int *status);
void sphstab_kernel_free(sphstab_kernel *k);

/* Conversions from other conventions for the smoothing length.
 * Support radius (GADGET's h, SWIFT's H): h = H / kappa.
 * Dehnen & Aly (2012): their h is twice the kernel's standard deviation,
 * sigma^2 = (1/d) int |x|^2 W d^d x; returns our h for their h.
 * NaN for invalid input. */
double sphstab_h_from_support_radius(const sphstab_kernel *k, double support_radius);
double sphstab_h_from_dehnen_aly(const sphstab_kernel *k, int dim, double h_dehnen_aly);

/* ------------------------------------------------------------------------ */
/* Scenes                                                                    */

typedef struct sphstab_scene sphstab_scene; /* opaque */

typedef enum {
  SPHSTAB_FORM_PAPER,      /* (sigma_J + Q_IJ)/rho^2, denominators frozen (paper Eq. 3.7) */
  SPHSTAB_FORM_ASYMMETRIC, /* (sigma_J + Q_IJ)/(rho_I rho_J) (paper Eq. 2.9) */
  SPHSTAB_FORM_SYMMETRIC,  /* sigma_I/rho_I^2 + sigma_J/rho_J^2 + Q_IJ/(rho_I rho_J) */
  SPHSTAB_FORM_DIFFERENCE  /* (sigma_J - sigma_I + Q_IJ)/(rho_I rho_J) */
} sphstab_form;

typedef enum {
  SPHSTAB_DENSITY_NEIGHBOUR,  /* rho_l = 2m/(x_{l+1} - x_{l-1}) (paper Eq. 3.16) */
  SPHSTAB_DENSITY_SUMMATION,  /* rho_I = sum_J m W(|x_I - x_J|), J = I included */
  SPHSTAB_DENSITY_CONTINUITY  /* d rho_I/dt = sum_J m (v_I - v_J) dW/dx_I */
} sphstab_density;

typedef struct {
  const sphstab_kernel *kernel; /* NULL: cubic */
  int dim;                      /* 1 */
  double dx, h, mass, rho0;
  double bulk_modulus;          /* K in sigma = -K (1 - rho0/rho) */
  double alpha, epsilon;        /* Q_IJ = alpha rho c h v_IJ x_IJ / (x_IJ^2 + epsilon h^2) */
  double dt;
  sphstab_form form;
  sphstab_density density;
} sphstab_params;

/* The paper's scene in tension: cubic, dim 1, dx = h = 1, mass 1,
 * rho0 = 1.01 (strain -0.01), K = 1, alpha = epsilon = 0, dt = 0.1,
 * paper form, neighbour density. */
void sphstab_params_init(sphstab_params *p);

/* Check the fields of a parameter set without planning a scene: SPHSTAB_OK,
 * EINVAL, EDOM or ENOTSUP (dim 2 or 3).  Planning may still fail with EDOM
 * when a derived quantity is out of range (a uniform density outside
 * 1e-75..1e75, whose fourth power enters the coefficients). */
int sphstab_params_check(const sphstab_params *p);

/* Plan a scene: validate (kappa h/dx must be below 4097: at most 4096
 * shells, so that every search is bounded), then precompute the neighbour
 * shells j dx <= kappa h (one exactly on the edge with half its inner
 * limits, as in sphstab_odd_w2_sum)
 * with W_j, W'_j, W''_j, the uniform density of the estimator, T, c, the
 * viscous coefficients and the kernel sums on the search grid.  NULL on
 * failure, with the reason in *status (status may be NULL). */
sphstab_scene *sphstab_scene_alloc(const sphstab_params *p, int *status);
void sphstab_scene_free(sphstab_scene *s);

/* Re-plan a scene for new parameters.  Only what changed is recomputed:
 * material (mass, rho0, K), viscosity alpha, dt and form cost O(1); kernel,
 * dim, dx, h, epsilon and density recompute the shells and the grid.  On failure the
 * scene is unchanged.  A scene must not be re-planned while another thread
 * evaluates it. */
int sphstab_scene_set_params(sphstab_scene *s, const sphstab_params *p);
int sphstab_scene_get_params(const sphstab_scene *s, sphstab_params *p);

/* The fast path of a map over the stress state: new rho0 and K (both
 * finite and > 0, else EDOM), everything else kept; O(1), equal to
 * sphstab_scene_set_params with those two fields changed. */
int sphstab_scene_set_material(sphstab_scene *s, double rho0, double bulk_modulus);

double sphstab_scene_density(const sphstab_scene *s);     /* uniform rho of the chosen estimator */
double sphstab_scene_stress(const sphstab_scene *s);      /* T, positive in tension */
double sphstab_scene_sound_speed(const sphstab_scene *s); /* c, c^2 = K rho0 / rho^2 */
size_t sphstab_scene_shells(const sphstab_scene *s);      /* number of shells j >= 1, j dx <= kappa h */

/* ------------------------------------------------------------------------ */
/* Analysis                                                                  */

/* r(theta) >= 0 (viscous damping) and s(theta) (restoring, < 0 stable) of
 * dv^{n+1/2} = (1 - r dt) dv^{n-1/2} + s dt dx^n (paper Eqs. A.29-A.32,
 * generalised to all shells, forms and density estimators). */
int sphstab_rs(const sphstab_scene *s, double theta, double *r, double *s_out);

/* A bound on the round-off in s(theta): |s| at or below it is zero as far
 * as double precision can tell.  It is the rule the verdict uses: 8 (n + 4)
 * eps times the sum of the magnitudes of the terms of s, each shell's W'_j
 * and W''_j counted as its magnitude plus the kernel's largest |W'|, |W''|
 * on the support (the error of a value that should be 0, such as W'' on an
 * inflection point, is a few eps of those, whatever fused multiply-adds the
 * compiler uses). */
int sphstab_s_roundoff(const sphstab_scene *s, double theta, double *bound);

/* The amplification matrix, row-major, n = 2 (basis dv^{n-1/2}, dx^n) or,
 * for continuity density, n = 3 (basis dv^{n-1/2}, dx^n, -i drho^n).
 * a must have room for 9. */
int sphstab_amplification(const sphstab_scene *s, double theta, double *a, size_t *n);

/* Eigenvalues of the amplification matrix, by decreasing modulus (room for 3). */
int sphstab_eigenvalues(const sphstab_scene *s, double theta, double *re, double *im, size_t *n);

/* Growth: per step |lambda_max|, per unit time ln|lambda_max| / dt, and
 * semi-discrete (dt -> 0) Re (-r + sqrt(r^2 + 4 s)) / 2. */
int sphstab_growth_factor(const sphstab_scene *s, double theta, double *factor);
int sphstab_growth_rate(const sphstab_scene *s, double theta, double *rate);
int sphstab_growth_semidiscrete(const sphstab_scene *s, double theta, double *rate);

/* The summed-W'' criterion c_T T sum over odd j of W''(j dx) (paper Eq. 5.1):
 * positive means the 2 dx mode grows for every dt and viscosity. */
int sphstab_criterion(const sphstab_scene *s, double *value);

/* The largest dt with max over theta of |lambda| <= 1; 0 when no dt is
 * stable. */
int sphstab_dt_max(const sphstab_scene *s, double *dt);

/* The fastest-growing mode over theta in (0, pi]: its theta and growth rate
 * ln|lambda_max| / dt (a dense scan refined by GSL's Brent minimiser).
 * When every mode decays (viscosity, dt below dt_max) the supremum is the
 * neutral long-wave limit and the result is theta = 0, rate = 0; when all
 * modes are neutral the tie goes to the largest theta. */
int sphstab_max_growth(const sphstab_scene *s, double *theta, double *rate);

typedef enum {
  SPHSTAB_STABLE = 0, /* s < 0 for every theta in (0, pi]: stable for dt <= dt_max */
  SPHSTAB_MARGINAL,   /* max of s is 0 (to round-off): a neutral mode, no growth */
  SPHSTAB_UNSTABLE    /* s > 0 somewhere: unstable for every dt and viscosity */
} sphstab_verdict;

/* The verdict and dt_max (either output may be NULL). */
int sphstab_stability(const sphstab_scene *s, sphstab_verdict *verdict, double *dt_max);

/* ------------------------------------------------------------------------ */
/* The integrator                                                           */

/*
 * A thin 1D SPH integrator that runs, term for term, the schemes the analysis
 * linearises (THEORY.md sections 3 and 4): the scene's kernel, mass, EOS,
 * form, density estimator and viscosity, and the paper's leapfrog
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
 * over the new positions.  Held particles keep xi = v = 0. */
int sphstab_sim_set_state(sphstab_sim *sim, const double *xi, const double *v);
int sphstab_sim_get_state(const sphstab_sim *sim, double *xi, double *v); /* NULL outputs skipped */

/* Advance nsteps steps.  On SPHSTAB_EBLOWUP the state is the last finite one
 * and sphstab_sim_steps() tells how many steps were completed. */
int sphstab_sim_step(sphstab_sim *sim, size_t nsteps);
double sphstab_sim_time(const sphstab_sim *sim);

size_t sphstab_sim_size(const sphstab_sim *sim);      /* n; 0 for NULL */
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

/* Total momentum m sum v_i (at t - dt/2). */
double sphstab_sim_momentum(const sphstab_sim *sim);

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

/* Record the quantity before the first step and after each of nsteps
 * steps: out[0..nsteps] (room for nsteps + 1).  *done is the number of
 * steps completed (less than nsteps on SPHSTAB_EBLOWUP). */
int sphstab_sim_record(sphstab_sim *sim, size_t nsteps, sphstab_record what, size_t index,
                       double *out, size_t *done);

/* Growth fit of a recorded series a[0..n-1] (n >= 8) with time step dt: a
 * GSL least-squares line through y_i = ln of the envelope max|a| over the
 * last max(4, n/20) points (ln|a_i| itself for a growing exponential) over
 * the longest window, at least max(8, n/20) points long, in which y is
 * straight to 1% RMS: the exponential phase, after a start-up transient and
 * before saturation, or the whole series for a clean exponential.
 * SPHSTAB_ENOCONV if no window is that straight (e.g. an oscillating
 * series: use sphstab_fit_recurrence). */
typedef struct {
  double factor;       /* per-step growth factor exp(slope) */
  double rate;         /* per unit time, slope / dt */
  double rate_stderr;  /* standard error of rate from the fit */
  size_t first, last;  /* the window, inclusive */
  double max_dev;      /* largest |residual| of y in the window */
} sphstab_growth_fit;

int sphstab_fit_growth(const double *a, size_t n, double dt, sphstab_growth_fit *fit);

/* Least-squares fit of a_{i+1} = p a_i - q a_{i-1} over i in [first+1, last-1]
 * (THEORY.md section 6): in the linear regime p = 2B and q = C of the
 * characteristic polynomial lambda^2 - 2B lambda + C. */
int sphstab_fit_recurrence(const double *a, size_t first, size_t last, double *twoB, double *C);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_H */
