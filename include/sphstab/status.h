/* sphstab/status.h: the version, the status codes and their messages. */
#ifndef SPHSTAB_STATUS_H
#define SPHSTAB_STATUS_H

#ifdef __cplusplus
extern "C" {
#endif

/* The one source of the version: the Makefile reads it from here. */
#define SPHSTAB_VERSION "0.3.0"
#define SPHSTAB_VERSION_MAJOR 0
#define SPHSTAB_VERSION_MINOR 3
#define SPHSTAB_VERSION_PATCH 0

/*
 * Every function that can fail returns a status code and writes its outputs
 * only on success.  Functions that return a double return NaN for invalid
 * input.  The library has no global state, never prints and never aborts.
 */
enum {
  SPHSTAB_OK = 0,
  SPHSTAB_EINVAL,  /* NULL pointer, unknown name or enum value */
  SPHSTAB_EDOM,    /* number outside its domain: NaN, infinite, non-positive length, ... */
  SPHSTAB_ENOMEM,  /* allocation failed */
  SPHSTAB_ENOTSUP, /* valid request that this version does not support, or that does not apply */
  SPHSTAB_ENOCONV, /* an iterative search or quadrature did not reach its tolerance */
  SPHSTAB_EBLOWUP  /* a simulation step produced a non-finite state (the last finite one is kept) */
};

/* A static English sentence describing a status code (never NULL). */
const char *sphstab_strerror(int status);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_STATUS_H */
