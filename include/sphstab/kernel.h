/* sphstab/kernel.h: the kernel table, user-defined kernels and smoothing-length conversions. */
#ifndef SPHSTAB_KERNEL_H
#define SPHSTAB_KERNEL_H

#include <stddef.h>

#include "sphstab/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * A kernel is W(u, h) = C_d h^-d f(u/h) with support kappa h; W' and W''
 * are derivatives with respect to the distance u.  Each kernel keeps its own
 * conventional kappa (cubic 2, quartic 2.5, quintic 3, Wendland 2, Gaussian
 * 3, quadratic 2); sphstab_h_from_support_radius() and
 * sphstab_h_from_dehnen_aly() convert from the other conventions.  The
 * Wendland kernels use Wendland's 1D function in 1D and his 2D/3D function
 * in 2D and 3D.
 */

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
 * are 0 for u >= kappa h.  SPHSTAB_EDOM (outputs untouched) for a bad u or
 * h, when C_d h^-(d+2) overflows, or when a user kernel's callbacks return
 * a non-finite value at u/h. */
int sphstab_kernel_eval(const sphstab_kernel *k, int dim, double u, double h,
                        double *w, double *dw, double *d2w);

/* Sigma(h/dx) = sum over odd j >= 1 with j dx <= kappa h of f''(j dx / h),
 * for the kernel's 1D function f (the chain's criterion).  A shell exactly on
 * the support edge counts with half its inner limit (the symmetric
 * derivative; it matters only where f'' does not vanish at the edge, as for
 * the quadratic).  The summed-W'' criterion is C_1 Sigma / h^3 = sum over
 * odd j of W''(j dx).  NaN for a NULL kernel or a non-finite or non-positive
 * h/dx. */
double sphstab_odd_w2_sum(const sphstab_kernel *k, double h_over_dx);

/* A user-defined kernel: the caller supplies f on [0, support) and,
 * optionally, f', f'' and the normalisations.  What is missing is computed:
 * f' and f'' by GSL's adaptive central differences of the even extension of
 * f (typical absolute error 1e-10 for f' and 1e-7 for f'' when only f is
 * given, 1e-10 for f'' when f' is given, for smooth f of order one; much
 * worse next to a kink), C_d by GSL's CQUAD quadrature to 1e-12 relative,
 * in the variable q / support with f scaled to order one, so that C_d does
 * not depend on the size of the support or of f as long as it is a normal
 * double.  The callbacks must be pure functions of q (they may be called
 * from several threads at once) and must stay valid, with data, for the
 * kernel's life.
 *
 * Points sampled at allocation: f, f' and f'' (given or numerical) at
 * q = support i / SPHSTAB_KERNEL_SAMPLES for i = 0 .. SPHSTAB_KERNEL_SAMPLES
 * - 1 (so never at q = support), which includes the points where numerical
 * derivatives evaluate f; and f at every node of the quadratures of C_d
 * that are not given.  A non-finite value at any of them refuses the kernel
 * with SPHSTAB_EDOM.  A non-finite value elsewhere makes
 * sphstab_kernel_eval return SPHSTAB_EDOM where it is met.
 *
 * Bounded work: each quadrature (a C_d, or the moment of
 * sphstab_h_from_dehnen_aly) calls f at most SPHSTAB_KERNEL_QUAD_MAX_CALLS
 * times and fails with SPHSTAB_ENOCONV past it; the numerical derivatives
 * do not iterate (at most 8 calls of f for f', 32 for f''); so
 * sphstab_kernel_alloc makes at most SPHSTAB_KERNEL_ALLOC_MAX_CALLS calls
 * of the callbacks in all. */
#define SPHSTAB_KERNEL_SAMPLES 1024
#define SPHSTAB_KERNEL_QUAD_MAX_CALLS 10000L
#define SPHSTAB_KERNEL_ALLOC_MAX_CALLS                                                             \
  (41L * SPHSTAB_KERNEL_SAMPLES + 3L * SPHSTAB_KERNEL_QUAD_MAX_CALLS)

typedef struct {
  const char *name; /* copied */
  double support;   /* kappa > 0 */
  double (*f)(double q, void *data);
  double (*df)(double q, void *data);  /* NULL: numerical */
  double (*d2f)(double q, void *data); /* NULL: numerical */
  double norm[3];                      /* C_1, C_2, C_3; 0 means compute */
  void *data;
} sphstab_kernel_def;

/* NULL on failure with *status (status may be NULL): SPHSTAB_EINVAL for a
 * NULL def or f; SPHSTAB_EDOM for a non-finite or non-positive support, a
 * negative or non-finite norm, a non-finite value at a sampled point, an f
 * without a positive integral, or a computed C_d that is not a positive
 * normal double (e.g. C_3 of an f of order one for a support beyond about
 * 1e102 or below about 1e-102); SPHSTAB_ENOCONV when a quadrature does not
 * converge within its calls (e.g. a divergent integral); SPHSTAB_ENOMEM. */
sphstab_kernel *sphstab_kernel_alloc(const sphstab_kernel_def *def, int *status);
/* Frees a kernel made by an _alloc function; NULL and the built-in kernels
 * are ignored. */
void sphstab_kernel_free(sphstab_kernel *k);

/* A Gaussian with a chosen truncation: f(q) = exp(-q^2) for q < cutoff, 0
 * beyond, renormalised over the truncated support (C_1 = 1/(sqrt(pi) erf c),
 * C_2 = 1/(pi (1 - e^-c^2)), C_3 = 1/(pi^(3/2) erf c - 2 pi c e^-c^2), from
 * the closed forms, measured within 1 eps of long double), with analytic
 * f, f', f''.  Its support
 * (kappa) is the cutoff, its name "gaussian-" followed by the cutoff in the
 * shortest form that reads back ("gaussian-8"), its one break the cutoff;
 * edge_continuous is 0 and user is 0.  At cutoff 3 it is the built-in
 * "gaussian" in every value the library computes with (kappa, C_d, f, f',
 * f'', the edge rule), bit for bit.  Freed by sphstab_kernel_free; usable
 * wherever a kernel is (scenes, simulations).
 *
 * Why: the truncation at 3h is not harmless.  The odd-shell sum Sigma of
 * the Gaussian truncated at 3 turns negative at h/dx = 2.148 (the built-in
 * kernel is unstable in compression on [2.148, 2.333] and from 2.431 on),
 * while truncated at 8 it is the untruncated Gaussian's, positive up to
 * h/dx = 4, where it is 4e-15 (stable in compression up to 3.658, marginal
 * beyond): that instability is an artefact of the truncation, not of the
 * Gaussian (docs/api.md; tests/test_kernel_edges.c measures it).
 *
 * The cutoff must lie in [SPHSTAB_GAUSSIAN_CUTOFF_MIN,
 * SPHSTAB_GAUSSIAN_CUTOFF_MAX] = [1, 26], else SPHSTAB_EDOM (also for NaN
 * and infinities).  Below 1 the function falls by less than a factor e over
 * its support and the jump at the edge dominates it; beyond 26, exp(-q^2)
 * leaves the normal range of double (q^2 > 708), so a wider truncation adds
 * only shells of zeros.  1D scenes allow at most 4096 shells, kappa h/dx
 * <= 4096: h/dx up to 157 at cutoff 26 (2D and 3D: kappa h/dx at most 64
 * and 12).  NULL on failure with *status (status
 * may be NULL): SPHSTAB_EDOM, SPHSTAB_ENOMEM. */
#define SPHSTAB_GAUSSIAN_CUTOFF_MIN 1.0
#define SPHSTAB_GAUSSIAN_CUTOFF_MAX 26.0
sphstab_kernel *sphstab_kernel_gaussian_alloc(double cutoff, int *status);

/* Conversions from other conventions for the smoothing length.
 * Support radius (GADGET's h, SWIFT's H): h = H / kappa.
 * Dehnen & Aly (2012): their h is twice the kernel's standard deviation,
 * sigma^2 = (1/d) int |x|^2 W d^d x; returns our h for their h (one
 * quadrature, in the variable q / kappa).
 * NaN for invalid input, and whenever the result cannot be computed: a
 * result or an intermediate moment that is not a positive normal double
 * (never 0, a subnormal or infinity), or a quadrature that fails. */
double sphstab_h_from_support_radius(const sphstab_kernel *k, double support_radius);
double sphstab_h_from_dehnen_aly(const sphstab_kernel *k, int dim, double h_dehnen_aly);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_KERNEL_H */
