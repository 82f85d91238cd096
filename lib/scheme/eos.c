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
  *sigma = sphstab__eos_linear_sigma(rho, ir, rho0, K);
  *c = sqrt(K * rho0) * ir;
  *dsig = -K * rho0 * (ir * ir);
}

/* ln(rho / rho0): log1p of the relative difference near rho0 (no
 * cancellation at small strains), the logarithm of the ratio (or the
 * difference of logarithms) elsewhere, where log1p(-1 + x) would lose x
 * below eps. */
static double log_ratio(double rho, double rho0)
{
  double u = (rho - rho0) / rho0, x;
  if (fabs(u) <= 0.5)
    return log1p(u);
  x = rho / rho0;
  return sphstab__normal(x) ? log(x) : log(rho) - log(rho0);
}

static void tait_state(double rho, double ir, double rho0, double K, double gamma, double pb,
                       double *sigma, double *c, double *dsig)
{
  double lx = log_ratio(rho, rho0);
  *sigma = -(K / gamma) * expm1(gamma * lx) - pb + 0.0;
  *dsig = -K * exp(gamma * lx) * ir;
  *c = sqrt(-*dsig);
}

static void polytrope_state(double rho, double ir, double rho0, double K, double gamma, double pb,
                            double *sigma, double *c, double *dsig)
{
  double xg = exp(gamma * log_ratio(rho, rho0));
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

/* log2 of c^2 / (K rho0 / rho^2) of Tait and the polytrope: (gamma + 1)
 * log2 x, and log2 gamma more (the linear EOS has none: it is 0). */
static double tait_excess(double log2x, double gamma) { return (gamma + 1.0) * log2x; }

static double polytrope_excess(double log2x, double gamma)
{
  return (gamma + 1.0) * log2x + log2(gamma);
}

/* clang-format off */
const sphstab__eos_type sphstab__eos_table[SPHSTAB_EOS_COUNT] = {
    [SPHSTAB_EOS_LINEAR] = {.name = "linear", .uses_gamma = 0, .uses_pressure = 0,
                            .state = linear_state, .from_stress = linear_from, .c2_excess = NULL},
    [SPHSTAB_EOS_TAIT] = {.name = "tait", .uses_gamma = 1, .uses_pressure = 1,
                          .state = tait_state, .from_stress = tait_from, .c2_excess = tait_excess},
    [SPHSTAB_EOS_POLYTROPE] = {.name = "polytrope", .uses_gamma = 1, .uses_pressure = 0,
                               .state = polytrope_state, .from_stress = polytrope_from,
                               .c2_excess = polytrope_excess},
};
/* clang-format on */
