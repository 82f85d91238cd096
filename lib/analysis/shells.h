/* shells.h: the 1D fast path's shell loop, inline for the hot loops (not installed). */
#ifndef SPHSTAB_SHELLS_H
#define SPHSTAB_SHELLS_H

#include <math.h>

#include "core/internal.h"

/* lib/analysis/linear.c has the method: sin and cos of j theta/2 by the rotation
 * recurrence across the shells, restarted from sin/cos every RESTART
 * shells.  Shared by linear.c and the batch loop (batch.c) so that both
 * form every sum with the same operations. */
#define RESTART 16

/* The shell loop for one combination of wanted sums (constant flags: the
 * compiler specialises each call); want_a also forms the round-off scales
 * kabs and pabs.  a = theta/2, (sa, ca) its sine and cosine. */
static inline void sphstab__shell_loop(const sphstab_scene *s, double a, double sa, double ca, int want_k,
                              int want_p, int want_v, int want_a, sphstab__sums *out)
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

#endif
