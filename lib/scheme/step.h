/* step.h: the time-stepping methods as const type objects over an abstract system (the system apart from the method, as GSL's odeiv2); pure numerics (not installed). */
#ifndef SPHSTAB_STEP_H
#define SPHSTAB_STEP_H

#include <string.h>

#include "core/internal.h"

/*
 * The system: a state y = (v, q) of nv velocity entries followed by nq
 * entries of the rest (positions and whatever else the scheme evolves),
 * with the rates
 *
 *   dv/dt = a(q, u)   the acceleration at the configuration q, u the velocity
 *                     that the velocity-dependent forces see;
 *   dq/dt = r(v)      the drift and the other rates at the velocity v, on the
 *                     configuration of the last accel call (what that pass
 *                     found: pair data, densities).
 *
 * F(y) = (a(q, v), r(v)) is the right-hand side at y.  accel returns
 * SPHSTAB_OK or a status that ends the step (ENOMEM: its work space cannot
 * grow; EBLOWUP: a value it forms on the way is not finite).  Entries with
 * hold[i] != 0 keep their values (their rates are not used; hold NULL: none
 * is held).  ok(y) is 1 when a state is representable (finite, positions
 * in range): a step forms every new value in scratch and commits nothing
 * unless ok.
 */
typedef struct {
  size_t nv, nq;
  const unsigned char *hold;
  int (*accel)(void *params, const double *q, const double *u, double *a);
  void (*rates)(void *params, const double *v, double *r);
  int (*ok)(void *params, const double *y);
  void *params;
} sphstab__system;

/* What a method keeps between steps beside y: nothing (leapfrog), a copy of
 * the acceleration (KDK's a^{n-1}: nv entries) or of the state (PEC's
 * y^{n-1/2}: nv + nq entries).  The state of the scheme, and the basis of
 * its amplification matrix, is y followed by what the method keeps. */
typedef enum { SPHSTAB__KEEPS_NOTHING, SPHSTAB__KEEPS_RATE, SPHSTAB__KEEPS_STATE } sphstab__keeps;

typedef struct sphstab__step sphstab__step;

/* A method.  nvel and nstate: the arrays of its work space (step.c's
 * alloc: velocity-sized a, u, kept (KEEPS_RATE); state-sized yn, yp, f,
 * kept (KEEPS_STATE), fk); start: the history from the state y, as for a
 * first step;
 * apply: one step of length dt, y updated in place (on failure y and the
 * history are as they were); sync: the velocity at the time of y (the
 * state's own, or v^{n-1/2} + (dt/2) a^n for the kick-drift methods) into
 * v, the state unchanged.  Each returns the status of the system's accel
 * or SPHSTAB_EBLOWUP for a value that is not representable. */
typedef struct {
  const char *name;
  sphstab__keeps keeps;
  size_t nvel, nstate;
  int (*start)(sphstab__step *s, const sphstab__system *sys, const double *y);
  int (*apply)(sphstab__step *s, const sphstab__system *sys, double dt, double *y);
  int (*sync)(sphstab__step *s, const sphstab__system *sys, double dt, const double *y, double *v);
} sphstab__step_type;

/* A method's work space for one system size, from sphstab__step_alloc (one
 * allocation: the arrays follow the struct).
 * kept is what the method keeps (its state beyond y); fresh is 1 while
 * KEEPS_STATE's stored F(kept) is valid (sphstab__step_touch after
 * changing kept from outside). */
struct sphstab__step {
  const sphstab__step_type *type;
  size_t nv, nq;
  double *kept;
  double *a, *u, *yn;  /* scratch: an acceleration, a velocity, a state */
  double *fk, *yp, *f; /* KEEPS_STATE: F(kept), the predicted state and its F */
  int fresh;
};

/* The method of an integrator (NULL for a value out of range). */
SPHSTAB_HIDDEN const sphstab__step_type *sphstab__step_get(sphstab_integrator i);

/* The work space of method t for nv + nq entries (NULL: ENOMEM); _free(NULL)
 * is a no-op. */
SPHSTAB_HIDDEN sphstab__step *sphstab__step_alloc(const sphstab__step_type *t, size_t nv,
                                                  size_t nq);
SPHSTAB_HIDDEN void sphstab__step_free(sphstab__step *s);

/* The kept entries were changed from outside: recompute what depends on
 * them at the next step. */
static inline void sphstab__step_touch(sphstab__step *s) { s->fresh = 0; }

/* The history of a system at rest at y without evaluating it: a kept rate
 * of 0 (KDK's a^{-1}), a kept state y (PEC's y^{-1/2}). */
static inline void sphstab__step_rest(sphstab__step *s, const double *y)
{
  if (s->type->keeps == SPHSTAB__KEEPS_RATE)
    memset(s->kept, 0, s->nv * sizeof *s->kept);
  else if (s->type->keeps == SPHSTAB__KEEPS_STATE)
    memcpy(s->kept, y, (s->nv + s->nq) * sizeof *s->kept);
  s->fresh = 0;
}

/* Entries that a method of type t keeps for a state of nv + nq entries. */
static inline size_t sphstab__step_kept(const sphstab__step_type *t, size_t nv, size_t nq)
{
  return t->keeps == SPHSTAB__KEEPS_RATE ? nv : t->keeps == SPHSTAB__KEEPS_STATE ? nv + nq : 0;
}

#endif
