/* linear.h: the 1D linearisation: the kernel sums over the shells and r, s of a mode (not installed). */
#ifndef SPHSTAB_LINEAR_H
#define SPHSTAB_LINEAR_H

#include "core/internal.h"

/* The mode of sums u (1D fast path): r, s, its scale and the matrix inputs. */
SPHSTAB_HIDDEN void sphstab__mode1_from_sums(const sphstab_scene *s, const sphstab__sums *u,
                                             sphstab__mode1 *m);

static inline void sphstab__rs_from_sums(const sphstab_scene *s, const sphstab__sums *u, double *r,
                                         double *sv)
{
  if (s->remedy) {
    /* The remedy path (linear.c): s of the equivalent two-variable scheme. */
    sphstab__mode1 m;
    sphstab__mode1_from_sums(s, u, &m);
    *r = m.r;
    *sv = m.s;
    return;
  }
  *r = s->visc_on ? s->aV * u->visc : 0.0;
  *sv = s->aK * u->kern + s->aP * u->press;
}

/* Which sums to compute. */
#define SPHSTAB__SUM_KERN 1u
#define SPHSTAB__SUM_PRESS 2u
#define SPHSTAB__SUM_VISC 4u
#define SPHSTAB__SUM_ALL 7u
#define SPHSTAB__SUM_NOSCALE 8u /* skip the round-off scales kabs, pabs (left 0) */
/* Sums at theta in (0, pi) for scene s (O(n); no allocation); the sums not
 * asked for are set to 0. */
SPHSTAB_HIDDEN void sphstab__sums_eval(const sphstab_scene *s, double theta, unsigned what,
                                       sphstab__sums *out);
/* The same with sin and cos of theta/2 given (a batch over equispaced
 * theta computes them by a recurrence). */
SPHSTAB_HIDDEN void sphstab__sums_eval_sc(const sphstab_scene *s, double theta, double sa,
                                          double ca, unsigned what, sphstab__sums *out);
/* Which sums the scalar layer of s needs (sphstab__sums_at's choice). */
SPHSTAB_HIDDEN unsigned sphstab__sums_what(const sphstab_scene *s);
/* The sums the scalar layer of s needs at theta in [0, pi]; theta = 0 and
 * theta = pi are served from the plan. */
SPHSTAB_HIDDEN void sphstab__sums_at(const sphstab_scene *s, double theta, sphstab__sums *out);
/* The search grid's sums of a 1D fast-path scene, filled on the first call
 * (thread-safe). */
SPHSTAB_HIDDEN const sphstab__sums *sphstab__grid_sums(const sphstab_scene *s);
/* r and s from sums (the definition is below the scene struct). */
static inline void sphstab__rs_from_sums(const sphstab_scene *s, const sphstab__sums *u, double *r,
                                         double *sv);
/* Round-off scale of s from sums. */
SPHSTAB_HIDDEN double sphstab__s_scale(const sphstab_scene *s, const sphstab__sums *u);
/* s with the round-off rule applied: 0 when |s| is at most
 * sphstab__zero_tol(n) times its scale (a neutral mode), else s.  Every
 * growth rate, dt limit and verdict is decided on this value. */
SPHSTAB_HIDDEN double sphstab__s_clean(const sphstab_scene *s, const sphstab__sums *u, double sv);
/* The same for sums u taken without their scales (SPHSTAB__SUM_NOSCALE) at
 * theta (sa, ca: sin and cos of theta/2): the same value, the scales formed
 * only when s is small enough to need them. */
SPHSTAB_HIDDEN double sphstab__s_clean_at(const sphstab_scene *s, double theta, double sa,
                                          double ca, double sv);

#endif
