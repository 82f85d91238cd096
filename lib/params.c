/* params.c: default parameters and their validation. */
#include <math.h>

#include "internal.h"

void sphstab_params_init(sphstab_params *p)
{
  if (p == NULL)
    return;
  p->kernel = NULL;
  p->dim = 1;
  p->dx = 1.0;
  p->h = 1.0;
  p->mass = 1.0;
  p->rho0 = 1.01;
  p->bulk_modulus = 1.0;
  p->alpha = 0.0;
  p->epsilon = 0.0;
  p->dt = 0.1;
  p->form = SPHSTAB_FORM_PAPER;
  p->density = SPHSTAB_DENSITY_NEIGHBOUR;
}

static int positive(double x) { return sphstab__finite(x) && x > 0.0; }

static int nonnegative(double x) { return sphstab__finite(x) && x >= 0.0; }

/* Structural errors (EINVAL) first, then numbers (EDOM), then what the
 * analysis does not cover (ENOTSUP), so that the most basic problem is the
 * one reported. */
int sphstab_params_check(const sphstab_params *p)
{
  const sphstab_kernel *k;
  if (p == NULL)
    return SPHSTAB_EINVAL;
  if (p->dim < 1 || p->dim > 3)
    return SPHSTAB_EINVAL;
  if ((int)p->form < (int)SPHSTAB_FORM_PAPER || (int)p->form > (int)SPHSTAB_FORM_DIFFERENCE)
    return SPHSTAB_EINVAL;
  if ((int)p->density < (int)SPHSTAB_DENSITY_NEIGHBOUR ||
      (int)p->density > (int)SPHSTAB_DENSITY_CONTINUITY)
    return SPHSTAB_EINVAL;
  if (!positive(p->dx) || !positive(p->h) || !positive(p->mass) || !positive(p->rho0) ||
      !positive(p->bulk_modulus) || !positive(p->dt))
    return SPHSTAB_EDOM;
  if (!nonnegative(p->alpha) || !nonnegative(p->epsilon))
    return SPHSTAB_EDOM;
  k = p->kernel ? p->kernel : sphstab__kernel_default();
  if (!positive(p->h / p->dx) || sphstab__shell_count(k->kappa, p->h / p->dx) == (size_t)-1)
    return SPHSTAB_EDOM;
  if (p->dim != 1)
    return SPHSTAB_ENOTSUP;
  return SPHSTAB_OK;
}
