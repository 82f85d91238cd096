/* status.c: the text of the status codes. */
#include "core/internal.h"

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
    return "not supported: a combination of parameters this version does not analyse, or an "
           "operation that does not apply to this scene";
  case SPHSTAB_ENOCONV:
    return "an iterative search or quadrature did not reach its tolerance";
  case SPHSTAB_EBLOWUP:
    return "a simulation step produced a non-finite state; the last finite state is kept";
  default:
    return "unknown status code";
  }
}
