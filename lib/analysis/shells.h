/* shells.h: the 1D shell source's sums and mode, with its shell loop inline for the hot loops (not installed). */
#ifndef SPHSTAB_SHELLS_H
#define SPHSTAB_SHELLS_H

#include <math.h>

#include "analysis/source.h"
#include "core/num.h"
#include "core/roots.h"

/* shells.c has the method: sin and cos of j theta/2 by the rotation
 * recurrence across the shells, restarted from sin/cos every RESTART
 * shells.  Inline so that the per-mode path and the batch loop form every
 * sum with the same operations. */
#define RESTART 16

/* The shell loop for one combination of wanted sums (constant flags: the
 * compiler specialises each call); want_a also forms the round-off scales
 * kabs and pabs.  a = theta/2, (sa, ca) its sine and cosine. */
static inline void sphstab__shell_loop(const sphstab_scene *s, double a, double sa, double ca,
                                       int want_k, int want_p, int want_v, int want_a,
                                       sphstab__sums *out)
{
  double sj = sa, cj = ca, kern = 0, kabs = 0, s1 = 0, s1abs = 0, visc = 0;
  const double *w1 = s->w1, *w2 = s->w2, *vis = s->vis;
  double f1 = s->w1floor, f2 = s->w2floor;
  size_t j, n = s->n, restart = RESTART;

  for (j = 1; j <= n; j++) {
    double vers, sn;
    if (j > 1) {
      if (j == restart) {
        sj = sin((double)j * a);
        cj = cos((double)j * a);
        restart += RESTART;
      } else {
        double t = sj * ca + cj * sa;
        cj = cj * ca - sj * sa;
        sj = t;
      }
    }
    vers = 2.0 * sj * sj; /* 1 - cos j theta */
    if (want_k) {
      kern += w2[j - 1] * vers;
      if (want_a)
        kabs += (fabs(w2[j - 1]) + f2) * vers;
    }
    if (want_p) {
      sn = 2.0 * sj * cj; /* sin j theta */
      s1 += w1[j - 1] * sn;
      if (want_a)
        s1abs += (fabs(w1[j - 1]) + f1) * fabs(sn);
    }
    if (want_v)
      visc -= vis[j - 1] * vers;
  }
  out->kern = kern;
  out->kabs = kabs;
  out->s1 = s1;
  out->visc = visc;
  if (s->p.density == SPHSTAB_DENSITY_NEIGHBOUR) {
    double st = 2.0 * sa * ca; /* sin theta */
    out->press = s1 * st;
    out->pabs = s1abs * fabs(st);
  } else {
    out->press = s1 * s1;
    out->pabs = s1abs * s1abs;
  }
}

/* r and s of the sums u without a remedy (the hot path's arithmetic). */
static inline void sphstab__rs_plain(const sphstab_scene *s, const sphstab__sums *u, double *r,
                                     double *sv)
{
  *r = s->visc_on ? s->aV * u->visc : 0.0;
  *sv = s->aK * u->kern + s->aP * u->press;
}

/* Which sums to compute: core/internal.h's SPHSTAB__SUM_*. */
/* Sums at theta in (0, pi) for scene s (O(n); no allocation); the sums not
 * asked for are set to 0.  The _sc form takes sin and cos of theta/2 (a
 * batch over equispaced theta computes them by a recurrence). */
SPHSTAB_HIDDEN void sphstab__sums_eval(const sphstab_scene *s, double theta, unsigned what,
                                       sphstab__sums *out);
SPHSTAB_HIDDEN void sphstab__sums_eval_sc(const sphstab_scene *s, double theta, double sa,
                                          double ca, unsigned what, sphstab__sums *out);
/* Which sums the scalar layer of s needs (it skips the kernel term when
 * c_T T = 0 and the viscous term when alpha = 0). */
static inline unsigned sphstab__sums_what(const sphstab_scene *s)
{
  return s->sums; /* formed with the scalars (plan/material.h) */
}
/* The sums the scalar layer of s needs at theta in [0, pi]; theta = 0 and
 * theta = pi are served from the plan. */
SPHSTAB_HIDDEN void sphstab__sums_at(const sphstab_scene *s, double theta, sphstab__sums *out);
/* The search grid's sums, filled on the first call (thread-safe). */
SPHSTAB_HIDDEN const sphstab__sums *sphstab__grid_sums(const sphstab_scene *s);
/* r and s of the sums u (with a remedy, s of the equivalent two-variable
 * scheme), and the round-off scale of s. */
SPHSTAB_HIDDEN void sphstab__rs_from_sums(const sphstab_scene *s, const sphstab__sums *u, double *r,
                                          double *sv);
SPHSTAB_HIDDEN double sphstab__s_scale(const sphstab_scene *s, const sphstab__sums *u);
/* s cleaned by the round-off rule at theta (sa, ca: sin and cos of
 * theta/2) from sums taken without their scales: the scales are formed
 * only when s is small enough to need them. */
SPHSTAB_HIDDEN double sphstab__s_clean_at(const sphstab_scene *s, double theta, double sa,
                                          double ca, double sv);
/* The mode of the sums u (scales formed). */
SPHSTAB_HIDDEN int sphstab__shells_mode(const sphstab_scene *s, const sphstab__sums *u,
                                        unsigned want, sphstab__mode *md);
/* The RATE part of a 1D mode: (r, s) with s cleaned. */
static inline void sphstab__shells_pair(const sphstab_scene *s, double r, double sv,
                                        sphstab__mode *md)
{
  md->d = 1;
  md->continuity = s->p.density == SPHSTAB_DENSITY_CONTINUITY;
  md->commuting = 1;
  md->general = 0;
  md->ns = 0;
  md->r[0] = r;
  md->m[0] = sv;
}

/* The same with the raw s, which the eigenvalues take (core/internal.h). */
static inline void sphstab__shells_pair_e(const sphstab_scene *s, double r, double sv, double raw,
                                          sphstab__mode *md)
{
  sphstab__shells_pair(s, r, sv, md);
  md->e[0] = raw;
}

/* What the per-mode path (shells.c) and the batch loop (shells_batch.c)
 * share, inline so that both take the same operations. */

/* The bounds of sphstab__s_clean_at's first test (the scales' largest
 * values over theta, times the rule's factor and 1.02): *ubk for the kernel
 * term, *ubp for the stress term (times |sin theta| with the neighbour
 * density); formed with the scalars (plan/material.h's
 * sphstab__shells_consts). */
static inline void sphstab__shells_clean_bounds(const sphstab_scene *sc, double *ubk, double *ubp)
{
  *ubk = sc->ubk;
  *ubp = sc->ubp;
}

/* r and s cleaned by the round-off rule of the mode at t in (0, pi) of a
 * scene without a remedy, with sin and cos of t/2 given and the sums the
 * scene needs as constant flags: the shells' hot path, shared by the
 * per-mode calls and the batch loop, so that both give the same bits.
 * The scales are formed only when s is small enough to need them: above
 * the bounds of their largest values s stands, as the exact rule keeps
 * it. */
static SPHSTAB__INLINE int sphstab__shells_pair_at(const sphstab_scene *sc, double t, double sa,
                                                   double ca, int want_k, int want_v, double ubk,
                                                   double ubp, double *r, double *sv, double *raw)
{
  sphstab__sums u;
  double pmax;
  sphstab__shell_loop(sc, 0.5 * t, sa, ca, want_k, 1, want_v, 0, &u);
  sphstab__rs_plain(sc, &u, r, sv);
  if (!sphstab__finite(*r) || !sphstab__finite(*sv))
    return SPHSTAB_EDOM;
  *raw = *sv;
  pmax = sc->p.density == SPHSTAB_DENSITY_NEIGHBOUR ? ubp * fabs(2.0 * sa * ca) : ubp;
  if (!(fabs(*sv) > ubk + pmax))
    *sv = sphstab__s_clean_at(sc, t, sa, ca, *sv);
  return SPHSTAB_OK;
}

/* The leapfrog's rate of the pair (r, s cleaned) with continuity's
 * neutral root: the row's (scheme/leapfrog.c) and sphstab__mode_rate's
 * operations, inline for the loops below. */
static SPHSTAB__INLINE double sphstab__shells_lf_rate(const sphstab_scene *sc, double r, double sv,
                                                      double dt)
{
  double rdt = r * dt, sdt2 = sv * dt * dt, g, re[2], im[2];
  if (sphstab__roots_plain_ok(sv, rdt, sdt2))
    g = sphstab__rate_plain(rdt, sdt2, dt);
  else
    sphstab__roots(r, sv, dt, re, im, &g);
  return sc->p.density == SPHSTAB_DENSITY_CONTINUITY && g < 0.0 ? 0.0 : g;
}

#endif
