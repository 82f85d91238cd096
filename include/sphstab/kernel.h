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
 * are 0 for u >= kappa h. */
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

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_KERNEL_H */
