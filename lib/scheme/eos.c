/* eos.c: the table of equations of state (eos.h has the formulas and the method). */
#include <float.h>
#include <math.h>

#include "core/num.h"
#include "scheme/eos.h"

static void linear_state(double rho, double ir, double rho0, double K, double gamma, double pb,
                         double *sigma, double *c, double *dsig)
{
  (void)gamma;
  (void)pb;
  /* sigma = -K (1 - rho0/rho) = -K (rho - rho0)/rho, without cancellation. */
  *sigma = -K * ((rho - rho0) * ir) + 0.0; /* + 0.0: no -0 at zero stress */
  *c = sqrt(K * rho0) * ir;
  *dsig = -K * rho0 * (ir * ir);
}

static void tait_state(double rho, double ir, double rho0, double K, double gamma, double pb,
                       double *sigma, double *c, double *dsig)
{
  double lx = log1p((rho - rho0) / rho0);
  *sigma = -(K / gamma) * expm1(gamma * lx) - pb + 0.0;
  *dsig = -K * exp(gamma * lx) * ir;
  *c = sqrt(-*dsig);
}

static void polytrope_state(double rho, double ir, double rho0, double K, double gamma, double pb,
                            double *sigma, double *c, double *dsig)
{
  double xg = exp(gamma * log1p((rho - rho0) / rho0));
  (void)pb;
  *sigma = -K * xg + 0.0;
  *dsig = -gamma * K * xg * ir;
  *c = sqrt(-*dsig);
}

/* K = c^2 rho - sigma from sigma(rho) = -K + K rho0 / rho = -K + c^2 rho;
 * rho0 = rho (c^2 rho / K), so that c^2 rho^2 is never formed. */
static int linear_from(double rho, double sigma, double c2rho, double gamma, double pb,
                       double *rho0, double *K)
{
  (void)gamma;
  (void)pb;
  *K = c2rho - sigma;
  if (!sphstab__finite(*K) || !(*K > 0.0))
    return SPHSTAB_EDOM;
  *rho0 = rho * (c2rho / *K);
  return SPHSTAB_OK;
}

/* sigma = -(K / gamma)(x^gamma - 1) - P_b and c^2 rho = K x^gamma give
 * K = c^2 rho + gamma (sigma + P_b) and rho0 = rho (K / (c^2 rho))^(1/gamma). */
static int tait_from(double rho, double sigma, double c2rho, double gamma, double pb,
                     double *rho0, double *K)
{
  *K = c2rho + gamma * (sigma + pb);
  if (!sphstab__finite(*K) || !(*K > 0.0))
    return SPHSTAB_EDOM;
  *rho0 = rho * exp(log(*K / c2rho) / gamma);
  return SPHSTAB_OK;
}

/* sigma = -K x^gamma and c^2 rho = gamma K x^gamma = -gamma sigma: the
 * stress fixes the sound speed, and any K, rho0 with K x^gamma = -sigma
 * describe the state; rho0 = rho, K = -sigma is the one returned. */
static int polytrope_from(double rho, double sigma, double c2rho, double gamma, double pb,
                          double *rho0, double *K)
{
  (void)pb;
  if (!(sigma < 0.0) ||
      !(fabs(c2rho + gamma * sigma) <= 64.0 * DBL_EPSILON * (c2rho - gamma * sigma)))
    return SPHSTAB_EDOM;
  *K = -sigma;
  *rho0 = rho;
  return SPHSTAB_OK;
}

static const sphstab__eos_type table[SPHSTAB_EOS_COUNT] = {
    [SPHSTAB_EOS_LINEAR] = {.name = "linear", .uses_gamma = 0, .uses_pressure = 0,
                            .state = linear_state, .from_stress = linear_from},
    [SPHSTAB_EOS_TAIT] = {.name = "tait", .uses_gamma = 1, .uses_pressure = 1,
                          .state = tait_state, .from_stress = tait_from},
    [SPHSTAB_EOS_POLYTROPE] = {.name = "polytrope", .uses_gamma = 1, .uses_pressure = 0,
                               .state = polytrope_state, .from_stress = polytrope_from},
};

const sphstab__eos_type *sphstab__eos_get(sphstab_eos e)
{
  return (unsigned)e < (unsigned)SPHSTAB_EOS_COUNT ? &table[e] : NULL;
}
