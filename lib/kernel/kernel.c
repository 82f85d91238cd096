/* kernel.c: the built-in kernel table with analytic f, f', f'' and the kernel queries. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/num.h"
#include "kernel/kernel.h"

/*
 * Each kernel is W(u, h) = C_d h^-d f(u/h) with support kappa h.  The closed
 * forms of f' and f'' and the normalisations C_d were derived with sympy
 * (tools/derive_kernels.py) and are checked by tests/test_kernels.c against
 * GSL quadrature and numerical differentiation.  Every function below is
 * called only for 0 <= q < kappa; outside, sphstab__kernel_f returns zeros.
 * Accuracy: a few ulp of max |f|, |f'|, |f''| on the support.
 */

#define PI SPHSTAB__PI

/* M4 cubic B-spline, support 2 (Monaghan & Lattanzio 1985); f and f' are
 * kernel.h's sphstab__cubic_fd (the integrator's pair loops inline it). */
static void cubic(const sphstab_kernel *k, double q, double o[3])
{
  (void)k;
  sphstab__cubic_fd(q, &o[0], &o[1]);
  o[2] = q < 1.0 ? 4.5 * q - 3.0 : 1.5 * (2.0 - q);
}

/* M5 quartic B-spline, support 2.5: sum of truncated powers (kernel.h). */
static void quartic(const sphstab_kernel *k, double q, double o[3])
{
  (void)k;
  sphstab__bspline_fd(0, q, &o[0], &o[1], &o[2]);
}

/* M6 quintic B-spline, support 3: sum of truncated powers (kernel.h). */
static void quintic(const sphstab_kernel *k, double q, double o[3])
{
  (void)k;
  sphstab__bspline_fd(1, q, &o[0], &o[1], &o[2]);
}

/* Wendland functions in the support-2 convention, t = 1 - q/2.  The 1D
 * forms are Wendland's psi_{k+1,k}, the 2D/3D forms psi_{k+2,k} (with
 * l = floor(d/2) + k + 1), in r = q/2.  Here and below, NAME_fd forms f
 * and f' only (the table's .fd, for the integrator's pair loops, which
 * need no f''), NAME all three: the same operations, so the same bits. */
static void wendland_c2_1d_fd(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q;
  (void)k;
  o[0] = t * t * t * (1.0 + 1.5 * q);
  o[1] = -3.0 * q * t * t;
}

static void wendland_c2_1d(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q;
  wendland_c2_1d_fd(k, q, o);
  o[2] = 1.5 * t * (3.0 * q - 2.0);
}

static void wendland_c2_3d_fd(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t2 = t * t;
  (void)k;
  o[0] = t2 * t2 * (1.0 + 2.0 * q);
  o[1] = -5.0 * q * t2 * t;
}

static void wendland_c2_3d(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t2 = t * t;
  wendland_c2_3d_fd(k, q, o);
  o[2] = 5.0 * t2 * (2.0 * q - 1.0);
}

static void wendland_c4_1d_fd(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t3 = t * t * t;
  (void)k;
  o[0] = t3 * t * t * (1.0 + q * (2.5 + 2.0 * q));
  o[1] = -3.5 * q * (1.0 + 2.0 * q) * t3 * t;
}

static void wendland_c4_1d(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t3 = t * t * t;
  wendland_c4_1d_fd(k, q, o);
  o[2] = 1.75 * t3 * (q * (12.0 * q - 3.0) - 2.0);
}

static void wendland_c4_3d_fd(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t2 = t * t, t4 = t2 * t2;
  (void)k;
  o[0] = t4 * t2 * (1.0 + q * (3.0 + q * (35.0 / 12.0)));
  o[1] = -(7.0 / 3.0) * q * (2.0 + 5.0 * q) * t4 * t;
}

static void wendland_c4_3d(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t2 = t * t, t4 = t2 * t2;
  wendland_c4_3d_fd(k, q, o);
  o[2] = (7.0 / 6.0) * t4 * (q * (35.0 * q - 8.0) - 4.0);
}

static void wendland_c6_1d_fd(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t2 = t * t, t5 = t2 * t2 * t;
  (void)k;
  o[0] = t5 * t2 * (1.0 + q * (3.5 + q * (4.75 + 2.625 * q)));
  o[1] = -0.375 * q * (12.0 + q * (36.0 + 35.0 * q)) * t5 * t;
}

static void wendland_c6_1d(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t2 = t * t, t5 = t2 * t2 * t;
  wendland_c6_1d_fd(k, q, o);
  o[2] = 0.5625 * t5 * (q * (q * (105.0 * q + 26.0) - 20.0) - 8.0);
}

static void wendland_c6_3d_fd(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t2 = t * t, t6 = t2 * t2 * t2;
  (void)k;
  o[0] = t6 * t2 * (1.0 + q * (4.0 + q * (6.25 + 4.0 * q)));
  o[1] = -2.75 * q * (2.0 + q * (7.0 + 8.0 * q)) * t6 * t;
}

static void wendland_c6_3d(const sphstab_kernel *k, double q, double o[3])
{
  double t = 1.0 - 0.5 * q, t2 = t * t, t6 = t2 * t2 * t2;
  wendland_c6_3d_fd(k, q, o);
  o[2] = 1.375 * t6 * (q * (q * (80.0 * q + 15.0) - 12.0) - 4.0);
}

/* Gaussian exp(-q^2) truncated at q = kappa (3 in the table) and
 * renormalised over the truncated support, so that it integrates to 1
 * exactly; f jumps by e^-9 = 1.2e-4 of f(0) at the truncation at 3.  The
 * same function serves sphstab_kernel_gaussian_alloc, whose kernels differ
 * from the table's only in kappa and C_d. */
static void gaussian_fd(const sphstab_kernel *k, double q, double o[3])
{
  double e = exp(-q * q);
  (void)k;
  o[0] = e;
  o[1] = -2.0 * q * e;
}

static void gaussian(const sphstab_kernel *k, double q, double o[3])
{
  gaussian_fd(k, q, o);
  o[2] = (4.0 * q * q - 2.0) * o[0]; /* o[0] is exp(-q^2) */
}

/* Johnson, Stryk & Beissel (1996) quadratic 3/16 q^2 - 3/4 q + 3/4 =
 * 3/16 (2 - q)^2: f'' = 3/8 everywhere inside the support. */
static void quadratic_fd(const sphstab_kernel *k, double q, double o[3])
{
  double t = 2.0 - q;
  (void)k;
  o[0] = 0.1875 * t * t;
  o[1] = -0.375 * t;
}

static void quadratic(const sphstab_kernel *k, double q, double o[3])
{
  quadratic_fd(k, q, o);
  o[2] = 0.375;
}

/* The table.  floor_at: the samples of the floors' largest |f'| and |f''|
 * (every other sample is below them by 3e-5 relative or more, the
 * quadratic's constant f'' excepted: far beyond a change of rounding).
 * Normalisations: exact rationals times powers of pi, except the
 * truncated Gaussian's: 1/(sqrt(pi) erf 3), 1/(pi (1 - e^-9)),
 * 1/(pi^(3/2) erf 3 - 6 pi e^-9), correctly rounded (gaussian_norms below
 * gives the same doubles at cutoff 3, tests/test_kernel_edges.c checks it). */
static const sphstab_kernel table[] = {
    {.name = "cubic",
     .description = "M4 cubic B-spline (Monaghan & Lattanzio 1985), support 2h",
     .kappa = 2.0,
     .norm = {2.0 / 3.0, 10.0 / (7.0 * PI), 1.0 / PI},
     .nbreak = 2,
     .breaks = {1.0, 2.0},
     .edge_continuous = 1,
     .fn = {cubic, cubic, cubic},
     .inl = SPHSTAB__INL_CUBIC,
     .floor_at = {86, 1}},
    {.name = "quartic",
     .description = "M5 quartic B-spline, support 2.5h",
     .kappa = 2.5,
     .norm = {1.0 / 24.0, 96.0 / (1199.0 * PI), 1.0 / (20.0 * PI)},
     .nbreak = 3,
     .breaks = {0.5, 1.5, 2.5},
     .edge_continuous = 1,
     .fn = {quartic, quartic, quartic},
     .inl = SPHSTAB__INL_QUARTIC,
     .floor_at = {72, 1}},
    {.name = "quintic",
     .description = "M6 quintic B-spline, support 3h",
     .kappa = 3.0,
     .norm = {1.0 / 120.0, 7.0 / (478.0 * PI), 1.0 / (120.0 * PI)},
     .nbreak = 3,
     .breaks = {1.0, 2.0, 3.0},
     .edge_continuous = 1,
     .fn = {quintic, quintic, quintic},
     .inl = SPHSTAB__INL_QUINTIC,
     .floor_at = {66, 1}},
    {.name = "wendland-c2",
     .description = "Wendland C2 (1D: psi_{2,1}; 2D/3D: psi_{3,1}), support 2h",
     .kappa = 2.0,
     .norm = {5.0 / 8.0, 7.0 / (4.0 * PI), 21.0 / (16.0 * PI)},
     .nbreak = 1,
     .breaks = {2.0},
     .edge_continuous = 1,
     .fn = {wendland_c2_1d, wendland_c2_3d, wendland_c2_3d},
     .fd = {wendland_c2_1d_fd, wendland_c2_3d_fd, wendland_c2_3d_fd},
     .floor_at = {86, 1}},
    {.name = "wendland-c4",
     .description = "Wendland C4 (1D: psi_{3,2}; 2D/3D: psi_{4,2}), support 2h",
     .kappa = 2.0,
     .norm = {3.0 / 4.0, 9.0 / (4.0 * PI), 495.0 / (256.0 * PI)},
     .nbreak = 1,
     .breaks = {2.0},
     .edge_continuous = 1,
     .fn = {wendland_c4_1d, wendland_c4_3d, wendland_c4_3d},
     .fd = {wendland_c4_1d_fd, wendland_c4_3d_fd, wendland_c4_3d_fd},
     .floor_at = {72, 1}},
    {.name = "wendland-c6",
     .description = "Wendland C6 (1D: psi_{4,3}; 2D/3D: psi_{5,3}), support 2h",
     .kappa = 2.0,
     .norm = {55.0 / 64.0, 39.0 / (14.0 * PI), 1365.0 / (512.0 * PI)},
     .nbreak = 1,
     .breaks = {2.0},
     .edge_continuous = 1,
     .fn = {wendland_c6_1d, wendland_c6_3d, wendland_c6_3d},
     .fd = {wendland_c6_1d_fd, wendland_c6_3d_fd, wendland_c6_3d_fd},
     .floor_at = {62, 1}},
    {.name = "gaussian",
     .description = "Gaussian exp(-q^2) truncated at 3h, renormalised over the truncated support",
     .kappa = 3.0,
     .norm = {0.5642020470513833, 0.3183491735929349, 0.17966614821808718},
     .nbreak = 1,
     .breaks = {3.0},
     .edge_continuous = 0,
     .fn = {gaussian, gaussian, gaussian},
     .fd = {gaussian_fd, gaussian_fd, gaussian_fd},
     .floor_at = {61, 1}},
    {.name = "quadratic",
     .description = "quadratic of Johnson, Stryk & Beissel (1996), support 2h",
     .kappa = 2.0,
     .norm = {1.0, 2.0 / PI, 5.0 / (4.0 * PI)},
     .nbreak = 1,
     .breaks = {2.0},
     .edge_continuous = 1,
     .fn = {quadratic, quadratic, quadratic},
     .fd = {quadratic_fd, quadratic_fd, quadratic_fd},
     .floor_at = {1, 1}},
};

#define NKERNEL (sizeof table / sizeof table[0])

/* C_1, C_2, C_3 of exp(-q^2) truncated at c and renormalised:
 *   C_1 = 1 / int_-c^c e^-q^2 dq = 1 / (sqrt(pi) erf c),
 *   C_2 = 1 / (2 pi int_0^c q e^-q^2 dq) = 1 / (pi (1 - e^-c^2)),
 *   C_3 = 1 / (4 pi int_0^c q^2 e^-q^2 dq) = 1 / (pi^(3/2) erf c - 2 pi c e^-c^2).
 * Method: the closed forms, with expm1 for 1 - e^-c^2 and the correctly
 * rounded sqrt(pi) and pi^(3/2).  Accuracy: within 1 eps relative of a
 * long-double evaluation at the cutoffs tests/test_kernel_edges.c tries
 * (1 to 26); C_3 is the most exposed, to the cancellation of its two terms
 * at c = 1 (their ratio is 2.03).  At c = 3 these are the table's
 * constants. */
static void gaussian_norms(double c, double norm[3])
{
  static const double sqrt_pi = 1.7724538509055160273, pi_3_2 = 5.5683279968317078453;
  double e = exp(-c * c), er = erf(c);
  norm[0] = 1.0 / (sqrt_pi * er);
  norm[1] = 1.0 / (PI * -expm1(-c * c));
  norm[2] = 1.0 / (pi_3_2 * er - 2.0 * PI * c * e);
}

/* The shortest "%.*g" form of x that reads back as x, in buf[n] (with the
 * decimal point of the current locale, as strtod reads it). */
static void shortest(double x, char *buf, size_t n)
{
  int prec;
  for (prec = 1; prec < 17; prec++) {
    snprintf(buf, n, "%.*g", prec, x);
    if (strtod(buf, NULL) == x)
      return;
  }
  snprintf(buf, n, "%.17g", x);
}

#define GAUSSIAN_TEXT 192 /* room for the name and the description */

sphstab_kernel *sphstab_kernel_gaussian_alloc(double cutoff, int *status)
{
  sphstab_kernel *k = NULL;
  char num[32];
  int st = SPHSTAB_OK;
  size_t len;
  if (!(cutoff >= SPHSTAB_GAUSSIAN_CUTOFF_MIN && cutoff <= SPHSTAB_GAUSSIAN_CUTOFF_MAX)) {
    st = SPHSTAB_EDOM; /* NaN fails both comparisons */
    goto done;
  }
  k = (sphstab_kernel *)malloc(sizeof *k);
  if (k != NULL) {
    /* The table's Gaussian but for the cutoff and the text: the same f,
     * f', f'' and edge rule (not a user kernel). */
    *k = *sphstab_kernel_find("gaussian");
    k->owned = 1; /* from here on sphstab_kernel_free releases it */
    k->uname = (char *)malloc(GAUSSIAN_TEXT);
  }
  if (k == NULL || k->uname == NULL) {
    st = SPHSTAB_ENOMEM;
    goto done;
  }
  /* The name carries the cutoff ("gaussian-4.5"); the description is the
   * table's with the cutoff in place of 3. */
  shortest(cutoff, num, sizeof num);
  snprintf(k->uname, GAUSSIAN_TEXT, "gaussian-%s", num);
  len = strlen(k->uname) + 1;
  snprintf(k->uname + len, GAUSSIAN_TEXT - len,
           "Gaussian exp(-q^2) truncated at %sh, renormalised over the truncated support", num);
  k->name = k->uname;
  k->description = k->uname + len;
  k->kappa = cutoff;
  gaussian_norms(cutoff, k->norm);
  k->breaks[0] = cutoff;
done:
  return sphstab__kernel_done(k, st, status);
}

/* The largest |f'| and |f''| of the 1D function over every floor sample
 * into m (fmax's values without its call: they start at 0 and stay
 * numbers, a NaN sample is skipped) and, unless at is NULL, 1 + the first
 * j where each is reached into at (-1 when none is above 0). */
static void floor_scan(const sphstab_kernel *k, double m[2], int at[2])
{
  double m1 = 0.0, m2 = 0.0, f[3];
  int j, j1 = -1, j2 = -1;
  for (j = 0; j < SPHSTAB__FLOOR_SAMPLES; j++) {
    double a1, a2;
    sphstab__kernel_f(k, 1, k->kappa * (double)j / SPHSTAB__FLOOR_SAMPLES, f);
    a1 = fabs(f[1]);
    a2 = fabs(f[2]);
    if (a1 > m1) {
      m1 = a1;
      j1 = j + 1;
    }
    if (a2 > m2) {
      m2 = a2;
      j2 = j + 1;
    }
  }
  m[0] = m1;
  m[1] = m2;
  if (at != NULL) {
    at[0] = j1;
    at[1] = j2;
  }
}

void sphstab__kernel_floors(const sphstab_kernel *k, int all, double m[2])
{
  int i;
  if (all || k->floor_at[0] == 0 || k->floor_at[1] == 0) {
    floor_scan(k, m, NULL);
    return;
  }
  for (i = 0; i < 2; i++) {
    double f[3];
    int j = k->floor_at[i] - 1;
    m[i] = 0.0;
    if (j >= 0) {
      sphstab__kernel_f(k, 1, k->kappa * (double)j / SPHSTAB__FLOOR_SAMPLES, f);
      m[i] = fabs(f[i + 1]);
    }
  }
}

sphstab_kernel *sphstab__kernel_done(sphstab_kernel *k, int st, int *status)
{
  /* A kernel of the library's own functions (the Gaussian of a cutoff)
   * finds its floors' samples once; a user kernel's callbacks are not
   * called more than the header states, and its scenes take every sample. */
  if (st == SPHSTAB_OK && !k->user) {
    double m[2];
    floor_scan(k, m, k->floor_at);
  } else if (st == SPHSTAB_OK) {
    k->floor_at[0] = k->floor_at[1] = 0;
  }
  if (st != SPHSTAB_OK) {
    sphstab_kernel_free(k);
    k = NULL;
  }
  if (status)
    *status = st;
  return k;
}

void sphstab_kernel_free(sphstab_kernel *k)
{
  /* The built-in table is const and never freed; only kernels made by
   * sphstab_kernel_alloc and sphstab_kernel_gaussian_alloc are. */
  if (k == NULL || !k->owned)
    return;
  free(k->uname);
  free(k);
}

size_t sphstab_kernel_count(void) { return NKERNEL; }

const sphstab_kernel *sphstab_kernel_get(size_t i) { return i < NKERNEL ? &table[i] : NULL; }

const sphstab_kernel *sphstab__kernel_default(void) { return &table[0]; }

const sphstab_kernel *sphstab_kernel_find(const char *name)
{
  size_t i;
  if (name == NULL)
    return NULL;
  for (i = 0; i < NKERNEL; i++)
    if (strcmp(name, table[i].name) == 0)
      return &table[i];
  return NULL;
}

const char *sphstab_kernel_name(const sphstab_kernel *k) { return k ? k->name : NULL; }

double sphstab_kernel_support(const sphstab_kernel *k) { return k ? k->kappa : SPHSTAB__NAN; }

int sphstab_kernel_get_info(const sphstab_kernel *k, sphstab_kernel_info *info)
{
  int d;
  if (k == NULL || info == NULL)
    return SPHSTAB_EINVAL;
  info->name = k->name;
  info->description = k->description;
  info->support = k->kappa;
  for (d = 0; d < 3; d++) {
    info->norm[d] = k->norm[d];
    info->norm_abserr[d] = k->norm_abserr[d];
  }
  info->nbreak = k->nbreak;
  info->breaks = k->breaks;
  info->edge_continuous = k->edge_continuous;
  info->user = k->user;
  info->numeric_df = k->user && k->udf == NULL;
  info->numeric_d2f = k->user && k->ud2f == NULL;
  return SPHSTAB_OK;
}

void sphstab__kernel_f(const sphstab_kernel *k, int dim, double q, double out[3])
{
  if (q < k->kappa) {
    k->fn[dim - 1](k, q, out);
  } else {
    out[0] = out[1] = out[2] = 0.0;
  }
}

void sphstab__shell_f(const sphstab_kernel *k, double q, double out[3])
{
  /* A neighbour exactly on the support edge sees the inner one-sided limits
   * for compressive and zero for tensile perturbations; the symmetric
   * derivative, and the lattice-mode projection of the simulated response,
   * are their average.  This matters where f'' (quadratic) or f and f'
   * (truncated Gaussian) do not vanish at the edge.  User kernels are
   * taken to vanish smoothly there. */
  if (q == k->kappa && !k->user) {
    int i;
    k->fn[0](k, q, out);
    for (i = 0; i < 3; i++)
      out[i] *= 0.5;
  } else {
    sphstab__kernel_f(k, 1, q, out);
  }
}

int sphstab_kernel_eval(const sphstab_kernel *k, int dim, double u, double h, double *w, double *dw,
                        double *d2w)
{
  double f[3], c, hi;
  if (k == NULL)
    return SPHSTAB_EINVAL;
  if (dim < 1 || dim > 3)
    return SPHSTAB_EINVAL;
  if (!sphstab__finite(u) || !sphstab__finite(h) || u < 0.0 || h <= 0.0)
    return SPHSTAB_EDOM;
  hi = 1.0 / h;
  sphstab__kernel_f(k, dim, u * hi, f);
  c = k->norm[dim - 1] * pow(hi, (double)dim);
  if (!sphstab__finite(c * hi * hi))
    return SPHSTAB_EDOM;
  /* Only a user kernel can produce a non-finite f (a callback's NaN
   * between the points checked at allocation). */
  if (!sphstab__finite(f[0]) || !sphstab__finite(f[1]) || !sphstab__finite(f[2]))
    return SPHSTAB_EDOM;
  if (w)
    *w = c * f[0];
  if (dw)
    *dw = c * hi * f[1];
  if (d2w)
    *d2w = c * hi * hi * f[2];
  return SPHSTAB_OK;
}

size_t sphstab__shell_count(double kappa, double h_over_dx)
{
  /* Shells j dx <= kappa h, i.e. j <= kappa h/dx, with those within
   * SPHSTAB__EDGE_TOL of the edge kept (they count as on it, see
   * sphstab__shell_q and sphstab__shell_f). */
  double x = kappa * h_over_dx;
  double n;
  if (!(x < (double)SPHSTAB__MAX_SHELLS + 1.0))
    return (size_t)-1;
  n = floor(x * (1.0 + SPHSTAB__EDGE_TOL));
  if (n > (double)SPHSTAB__MAX_SHELLS)
    return (size_t)-1;
  return n > 0.0 ? (size_t)n : 0;
}

double sphstab__shell_q(double kappa, double h_over_dx, size_t j, double q)
{
  double x = kappa * h_over_dx;
  return fabs((double)j - x) <= SPHSTAB__EDGE_TOL * x ? kappa : q;
}

double sphstab_odd_w2_sum(const sphstab_kernel *k, double h_over_dx)
{
  size_t n, j;
  double sum = 0.0, f[3];
  if (k == NULL || !sphstab__finite(h_over_dx) || h_over_dx <= 0.0)
    return SPHSTAB__NAN;
  n = sphstab__shell_count(k->kappa, h_over_dx);
  if (n == (size_t)-1)
    return SPHSTAB__NAN;
  for (j = 1; j <= n; j += 2) {
    sphstab__shell_f(k, sphstab__shell_q(k->kappa, h_over_dx, j, (double)j / h_over_dx), f);
    sum += f[2];
  }
  return sum;
}
