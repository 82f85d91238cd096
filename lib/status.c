/* status.c: the text of the status codes. */
#include "internal.h"

const char *sphstab_strerror(int status)
{
  switch (status) {
  case SPHSTAB_OK:
    return "success";
  case SPHSTAB_EINVAL:
    return "invalid argument: NULL pointer, unknown name or out-of-range enum value";
  case SPHSTAB_EDOM:
    return "argument outside its domain: NaN, infinite, non-positive length, mass, density, "
           "modulus or time step, negative viscosity, theta outside [0, pi], or a lattice "
           "that does not fit the support";
  case SPHSTAB_ENOMEM:
    return "out of memory";
  case SPHSTAB_ENOTSUP:
    return "not supported: the analysis is one-dimensional (dim must be 1)";
  case SPHSTAB_ENOCONV:
    return "an iterative search or quadrature did not reach its tolerance";
  default:
    return "unknown status code";
  }
}
