/* oracle_eig.h: the reliability suites' oracles on the library's matrices (LAPACKE on the amplification matrix and on the semi-discrete companion) and their random scenes of the general eigen path. */
#ifndef SPHSTAB_ORACLE_EIG_H
#define SPHSTAB_ORACLE_EIG_H

#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "cases.h"
#include "sphstab.h"

/*
 * The oracles read only the matrices the library returns
 * (sphstab_amplification_k, sphstab_rs_k) and solve them here with
 * LAPACKE's dgeev, which is none of the library's root code: the growth
 * factor is the largest |lambda| of the amplification matrix, the
 * semi-discrete rate the largest real part of the roots of
 * omega^2 + omega R - S (the companion [[0, I], [S, -R]]).  dgeev is
 * backward stable: an eigenvalue is off by about eps |A| times its
 * condition number, so the suites take modes away from the reciprocal
 * lattice (|k| >= 0.1 from it), where the double root lambda = 1 of the
 * long waves would make that sqrt(eps), and state their tolerances in
 * those terms.
 */

/* The eigenvalues of the n x n row-major a (n <= SPHSTAB_MAX_ORDER);
 * 0 on success. */
static inline int eo_eig(const double *a0, size_t n, double *re, double *im)
{
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
  if (n == 0 || n > SPHSTAB_MAX_ORDER)
    return -1;
  memcpy(a, a0, n * n * sizeof *a);
  return LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int)n, a, (lapack_int)n, re, im, NULL, 1,
                       NULL, 1) == 0
             ? 0
             : -1;
}

/* max |lambda| of the amplification matrix at theta; 0 on success. */
static inline int eo_factor(const sphstab_scene *sc, const double *theta, double *lmax)
{
  double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER], re[SPHSTAB_MAX_ORDER], im[SPHSTAB_MAX_ORDER];
  size_t n, i;
  if (sphstab_amplification_k(sc, theta, a, &n) != SPHSTAB_OK || eo_eig(a, n, re, im) != 0)
    return -1;
  *lmax = 0.0;
  for (i = 0; i < n; i++)
    *lmax = fmax(*lmax, hypot(re[i], im[i]));
  return 0;
}

/* The semi-discrete companion [[0, I], [S, -R]] at theta (n x n
 * row-major into c, n = 2 d) from sphstab_rs_k, and S and R (d x d);
 * |S|^2 and |R|^2 (Frobenius) into *ns2 and *nr2.  0 on success. */
static inline int eo_companion(const sphstab_scene *sc, const double *theta, double *c, int *n,
                               double *S, double *R, double *ns2, double *nr2)
{
  int d = (int)sphstab_scene_dim(sc), i, j;
  *n = 2 * d;
  *ns2 = *nr2 = 0.0;
  if (sphstab_rs_k(sc, theta, R, S) != SPHSTAB_OK)
    return -1;
  memset(c, 0, (size_t)(*n * *n) * sizeof *c);
  for (i = 0; i < d; i++) {
    c[i * *n + d + i] = 1.0;
    for (j = 0; j < d; j++) {
      c[(d + i) * *n + j] = S[i * d + j];
      c[(d + i) * *n + d + j] = -R[i * d + j];
      *ns2 += S[i * d + j] * S[i * d + j];
      *nr2 += R[i * d + j] * R[i * d + j];
    }
  }
  return 0;
}

/* The largest real part of the semi-discrete roots at theta, and the
 * scale sqrt|S| + |R| (Frobenius norms) of the companion's roots; *zero
 * (may be NULL) is the oracle's own error where S has an eigenvalue
 * within 1e3 eps |S| of 0 (a zero mode: the companion's double root 0,
 * which dgeev splits by sqrt(eps |S|)), else 0.  0 on success. */
static inline int eo_semi(const sphstab_scene *sc, const double *theta, double *g, double *scale,
                          double *zero)
{
  double R[9], S[9], c[36], re[6], im[6], ns, nr;
  int d = (int)sphstab_scene_dim(sc), n, i;
  if (eo_companion(sc, theta, c, &n, S, R, &ns, &nr) != 0 || eo_eig(c, (size_t)n, re, im) != 0)
    return -1;
  *g = -HUGE_VAL;
  for (i = 0; i < n; i++)
    *g = fmax(*g, re[i]);
  *scale = sqrt(sqrt(ns)) + sqrt(nr);
  if (zero != NULL) {
    *zero = 0.0;
    if (eo_eig(S, (size_t)d, re, im) != 0)
      return -1;
    for (i = 0; i < d; i++)
      if (hypot(re[i], im[i]) <= 1e3 * DBL_EPSILON * sqrt(ns))
        *zero = sqrt(1e3 * DBL_EPSILON * sqrt(ns));
  }
  return 0;
}

/* Of p, the same scene with lengths (dx, h, as_dp), the mass and dt
 * times L: densities and stresses (units M L^-d and M L^(2-d) T^-2) times
 * L^(1-d), so that c and c dt / dx are unchanged and rates scale as
 * 1 / L. */
static inline sphstab_params eo_scaled(const sphstab_params *p, double L)
{
  sphstab_params q = *p;
  double f = p->dim == 1 ? 1.0 : p->dim == 2 ? 1.0 / L : 1.0 / (L * L);
  int i;
  q.dx *= L;
  q.h *= L;
  q.mass *= L;
  q.dt *= L;
  q.as_dp *= L;
  q.rho0 *= f;
  q.bulk_modulus *= f;
  q.background_pressure *= f;
  q.shear_modulus *= f; /* a solid's moduli and prestress are stresses too */
  for (i = 0; i < 9; i++)
    q.deviatoric_prestress[i] *= f;
  return q;
}

/* The growth factor and rate of the mode theta against dgeev on the
 * amplification matrix (c dt / dx up to about 1.5, |k| >= 0.3 from the
 * reciprocal lattice): EO_FACTOR_TOL 1e-9 of max(1, |lambda|) (dgeev's
 * error below 1e-11 there, |A| < 10), and EO_ZERO_TOL 1e-7 more where S
 * has a zero mode (its double root lambda = 1 is a Jordan block, which
 * dgeev splits by sqrt(eps |A|)).  0 if the oracle's matrices fail (then
 * a failed check), 1 otherwise; the factor and rate in *f, *g. */
#define EO_FACTOR_TOL 1e-9
#define EO_ZERO_TOL 1e-7
static inline int eo_check_factor(const sphstab_scene *sc, const sphstab_params *p,
                                  const double *th, const char *what, double *f, double *g)
{
  double lmax, gs, scale, zero, tol;
  if (eo_factor(sc, th, &lmax) != 0 || eo_semi(sc, th, &gs, &scale, &zero) != 0) {
    check_true(0, "%s: the oracle's matrices", what);
    return 0;
  }
  tol = EO_FACTOR_TOL * fmax(1.0, lmax) + (zero > 0.0 ? EO_ZERO_TOL : 0.0);
  check_int(sphstab_growth_factor_k(sc, th, f), SPHSTAB_OK, "%s: factor", what);
  check_int(sphstab_growth_rate_k(sc, th, g), SPHSTAB_OK, "%s: rate", what);
  check_abs(*f, lmax, tol, "%s: factor = |lambda|max", what);
  check_abs(*g * p->dt, log(lmax), tol / lmax, "%s: rate dt = ln|lambda|max", what);
  return 1;
}

/* A random direction of d components scaled to |theta| = len. */
static inline void eo_direction(unsigned long long *rng, int d, double len, double *theta)
{
  double n2 = 0.0;
  int a;
  do {
    n2 = 0.0;
    for (a = 0; a < d; a++) {
      theta[a] = 2.0 * tc_random(rng) - 1.0;
      n2 += theta[a] * theta[a];
    }
  } while (n2 < 0.05 || n2 > 1.0);
  for (a = 0; a < d; a++)
    theta[a] *= len / sqrt(n2);
}

/* A random scene of the general eigen path (2D/3D, viscosity on, or
 * per-particle artificial stress): lattice, kernel, h/dx, form, density
 * estimator, EOS, strain (tension or compression), viscosity, remedy and
 * integrator (all four, EPEC included: sphstab_params_check takes it for
 * fluids and solids alike) drawn from rng, rho0 set from the scene's own
 * density; the scene (NULL if planning failed) and its parameters in *p.
 * The description goes into what (room for 160). */
static inline sphstab_scene *eo_scene(unsigned long long *rng, int three_d, sphstab_params *p,
                                      char *what)
{
  static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                       SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
  size_t il = three_d ? 2 + (size_t)(3 * tc_random(rng)) : (size_t)(2 * tc_random(rng));
  const tc_lattice *L = &tc_lattices[il < TC_NLAT ? il : TC_NLAT - 1];
  const sphstab_kernel *k =
      sphstab_kernel_get((size_t)(tc_random(rng) * (double)sphstab_kernel_count()));
  double hdx = three_d ? 1.0 + 0.35 * tc_random(rng) : 0.9 + 0.9 * tc_random(rng);
  double strain = (tc_random(rng) < 0.5 ? -1.0 : 1.0) * pow(10.0, -3.0 + 1.7 * tc_random(rng));
  sphstab_form f = forms[(size_t)(4 * tc_random(rng)) % 4];
  sphstab_density dn =
      tc_random(rng) < 0.5 ? SPHSTAB_DENSITY_SUMMATION : SPHSTAB_DENSITY_CONTINUITY;
  int eos = (int)(3 * tc_random(rng)) % 3, as = tc_random(rng) < 0.3;
  sphstab_integrator ig = (sphstab_integrator)((int)(4 * tc_random(rng)) % 4);
  double alpha = as && tc_random(rng) < 0.3 ? 0.0 : 0.2 + 1.8 * tc_random(rng), rho;
  sphstab_scene *sc;
  int st;
  tc_base(p, k, L->dim, L->l, hdx, alpha, f, dn);
  p->integrator = ig;
  p->eos = (sphstab_eos)eos;
  p->gamma = eos == SPHSTAB_EOS_POLYTROPE ? 5.0 / 3.0 : 7.0;
  if (as)
    p->as_epsilon = 0.3;
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
    return NULL;
  rho = sphstab_scene_density(sc);
  /* rho0 from the strain 1 - rho0/rho at the scene's density (the
   * polytrope is always compressed: its rho0 only scales the pressure). */
  tc_strain(p, rho, strain);
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  snprintf(what, 160, "%s %s h/dx %.4g form %d %s eos %d strain %.3g alpha %.3g as %g %s", L->name,
           sphstab_kernel_name(k), hdx, (int)f,
           dn == SPHSTAB_DENSITY_SUMMATION ? "summation" : "continuity", eos, strain, alpha,
           p->as_epsilon,
           ig == SPHSTAB_INTEGRATOR_LEAPFROG ? "leapfrog"
           : ig == SPHSTAB_INTEGRATOR_KDK    ? "kdk"
           : ig == SPHSTAB_INTEGRATOR_PEC    ? "pec"
                                             : "epec");
  return sc;
}

/* The scene sc of eo_scene made an elastic solid: G = (0.1 .. 1) K, a
 * deviatoric prestress of a random kind (uniaxial, biaxial, pure shear),
 * direction and magnitude (+- 10^(-2.5 .. -1.3) rho c^2) added to the
 * strain's isotropic stress, or (one draw in three) the whole stress
 * uniaxial, s n n^T, through sphstab_material_from_stress_tensor: rank
 * one, so that the zone-boundary modes have a zero eigenvalue of S_eff
 * (neutral, often a marginal scene); viscosity off in half the draws (the
 * path where R = 0), per-particle artificial stress frozen where a
 * principal stress is 0.  0 on success (p and sc updated, the description
 * appended to what), -1 when the scene cannot be planned. */
static inline int eo_solid(unsigned long long *rng, sphstab_scene *sc, sphstab_params *p,
                           char *what)
{
  static const sphstab_prestress kinds[3] = {SPHSTAB_PRESTRESS_UNIAXIAL, SPHSTAB_PRESTRESS_BIAXIAL,
                                             SPHSTAB_PRESTRESS_SHEAR};
  double n[3] = {0, 0, 0}, rc2 = sphstab_scene_density(sc) * pow(sphstab_scene_sound_speed(sc), 2);
  double s = (tc_random(rng) < 0.5 ? -1.0 : 1.0) * pow(10.0, -2.5 + 1.2 * tc_random(rng));
  int kind = (int)(3 * tc_random(rng)) % 3, total = tc_random(rng) < 1.0 / 3.0, a;
  size_t len = strlen(what);
  eo_direction(rng, p->dim, 1.0, n);
  if (tc_random(rng) < 0.5)
    p->alpha = 0.0;
  if (total) {
    double sig[9], rho0, K;
    for (a = 0; a < 9; a++)
      sig[a] = a / 3 < p->dim && a % 3 < p->dim ? s * rc2 * n[a / 3] * n[a % 3] : 0.0;
    if (sphstab_material_from_stress_tensor(sc, sig, sphstab_scene_sound_speed(sc), &rho0, &K,
                                            p->deviatoric_prestress) != SPHSTAB_OK)
      return -1;
    p->rho0 = rho0;
    p->bulk_modulus = K;
    p->as_frozen = 1; /* two principal stresses are 0: per particle is EDOM */
  } else if (sphstab_prestress_deviator(kinds[kind], p->dim, n, s * rc2,
                                        p->deviatoric_prestress) != SPHSTAB_OK) {
    return -1;
  }
  p->shear_modulus = (0.1 + 0.9 * tc_random(rng)) * p->bulk_modulus;
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK) {
    p->as_frozen = 1; /* a principal stress 0 by the draw */
    if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK)
      return -1;
  }
  snprintf(what + len, len < 240 ? 240 - len : 0, " solid G/K %.3g %s %.3g%s alpha %g",
           p->shear_modulus / p->bulk_modulus,
           total ? "uniaxial total" : kind == 0 ? "uniaxial" : kind == 1 ? "biaxial" : "shear", s,
           p->as_frozen ? " frozen" : "", p->alpha);
  return 0;
}

/* dt = cfl dx / c for the scene's sound speed, set on sc and p. */
static inline int eo_set_cfl(sphstab_scene *sc, sphstab_params *p, double cfl)
{
  p->dt = cfl * p->dx / sphstab_scene_sound_speed(sc);
  return sphstab_scene_set_params(sc, p);
}

#endif
