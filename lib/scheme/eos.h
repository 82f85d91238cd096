/* eos.h: the equations of state as a table: the stress, its derivative and the sound speed at a density, and the inverse from a stress and a sound speed (not installed). */
#ifndef SPHSTAB_EOS_H
#define SPHSTAB_EOS_H

#include <math.h>

#include "core/internal.h"

/*
 * One row per sphstab_eos value (eos.c), used by the scene's plan, the
 * integrator and sphstab_material_from_stress alike, so that the three
 * cannot disagree.  With x = rho / rho0 (stress positive in tension):
 *
 *   linear:    sigma = -K (1 - rho0/rho),  sigma' = -K rho0 / rho^2 (paper Eq. 3.17);
 *   Tait:      sigma = -(K / gamma) (x^gamma - 1) - P_b,  sigma' = -K x^gamma / rho;
 *   polytrope: sigma = -K x^gamma,  sigma' = -gamma K x^gamma / rho,
 *
 * and c^2 = -sigma'.  Method: x^gamma - 1 as expm1(gamma log1p((rho -
 * rho0) / rho0)), so that the Tait stress keeps its relative accuracy at
 * small strains (a few eps, times gamma |log x| where the exponential is
 * large); the linear EOS as -K ((rho - rho0) / rho), without cancellation,
 * and c = sqrt(K rho0) / rho.  A value that is not finite, or c^2 <= 0 (an
 * underflow), is the caller's to catch (EDOM).  In terms of the linear
 * EOS's K rho0 / rho^2, the Tait c^2 is x^(gamma + 1) times it and the
 * polytrope's gamma x^(gamma + 1) times it.
 */
typedef struct {
  const char *name;  /* as the CLI and the bindings spell it */
  int uses_gamma;    /* the exponent gamma enters */
  int uses_pressure; /* the background pressure P_b enters (Tait only) */
  /* sigma, c and sigma' at rho (ir = 1 / rho) of the material (rho0, K,
   * gamma, P_b), in any consistent units. */
  void (*state)(double rho, double ir, double rho0, double K, double gamma, double pb,
                double *sigma, double *c, double *dsig);
  /* The material (rho0, K) whose state at rho has the stress sigma and the
   * sound speed c (c2rho = c^2 rho > 0): SPHSTAB_OK, or SPHSTAB_EDOM when
   * no such material exists (the polytrope fixes c by sigma: then
   * rho0 = rho, K = -sigma, and c must agree to 64 eps). */
  int (*from_stress)(double rho, double sigma, double c2rho, double gamma, double pb,
                     double *rho0, double *K);
  /* log2 of c^2 / (K rho0 / rho^2) at x = rho / rho0 given as log2 x:
   * how far the sound speed is from the linear EOS's (the scene's units
   * take c from it: plan/material.h); NULL for the linear EOS (none). */
  double (*c2_excess)(double log2x, double gamma);
} sphstab__eos_type;

/* The rows (eos.c), and the row of e, or NULL for a value out of range
 * (inline: the plan reads it for every stress state of a map). */
SPHSTAB_HIDDEN extern const sphstab__eos_type sphstab__eos_table[SPHSTAB_EOS_COUNT];
static inline const sphstab__eos_type *sphstab__eos_get(sphstab_eos e)
{
  return (unsigned)e < (unsigned)SPHSTAB_EOS_COUNT ? &sphstab__eos_table[e] : NULL;
}

/* The linear EOS's stress at rho (ir = 1 / rho): -K ((rho - rho0) / rho)
 * without cancellation, + 0.0 so that a zero stress is +0.  Its table
 * row (eos.c) and the integrator's per-particle pass (sim/forces.c) both
 * call it, so they give the same bits. */
static inline double sphstab__eos_linear_sigma(double rho, double ir, double rho0, double K)
{
  return -K * ((rho - rho0) * ir) + 0.0;
}

/* The state of p's EOS at rho with rho0, K and P_b given (the scene passes
 * them in its units, the integrator in the caller's). */
static inline void sphstab__eos_state(const sphstab_params *p, double rho, double ir, double rho0,
                                      double K, double pb, double *sigma, double *c, double *dsig)
{
  sphstab__eos_get(p->eos)->state(rho, ir, rho0, K, p->gamma, pb, sigma, c, dsig);
}

/* The excess (an integer, log2 of c^2 / (K rho0 / rho^2) rounded down,
 * clamped to what any representable state needs) of p's EOS at the
 * density rho and rho0 given in the same mass and length units: what a
 * time unit taken from K rho0 / rho^2 must add to be the EOS's own sound
 * speed's (plan/material.h, the integrator's sites.c).  It depends on
 * rho / rho0 only, so on no power-of-two change of units. */
static inline int sphstab__eos_unit_excess(const sphstab_params *p, double rho, double rho0)
{
  const sphstab__eos_type *t = sphstab__eos_get(p->eos);
  double lx, ex;
  if (t->c2_excess == NULL)
    return 0; /* the linear EOS: c^2 = K rho0 / rho^2 at every rho (no log2 a state) */
  lx = rho0 > 0.0 && rho > 0.0 ? log2(rho) - log2(rho0) : 0.0;
  ex = lx - lx == 0.0 ? t->c2_excess(lx, p->gamma) : 0.0;
  return ex - ex == 0.0 ? (int)floor(fmax(-8192.0, fmin(8192.0, ex))) : 0;
}

#endif
