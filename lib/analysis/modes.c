/* modes.c: what the analysis reads off a mode of any source: the verdict's eigenvalue, the dt limit with flutter, and the search's records and visit. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "analysis/source.h"

/*
 * The one-search contract (search.c): every mode a search evaluates, on
 * its grid, at the criterion's modes or in a refinement, updates all the
 * records with the same round-off rule (an eigenvalue of M within tol of
 * 0 is 0, a neutral mode):
 *
 *   up, mp: the largest (lambda_max(M) -+ tol) / phi (phi > 0 off the
 *           reciprocal lattice, 1 - cos theta in 1D, ~ k^2 as k -> 0):
 *           unstable iff up > 0, marginal iff up <= 0 <= mp;
 *   dtl:    the smallest dt limit;  rate: the largest rate, and its k.
 *
 * A mode with lambda_max above its round-off bound therefore makes the
 * verdict unstable, dt_max 0 and the rate positive at once.  With
 * viscosity where M is not symmetric, lambda_max is read off the
 * semi-discrete roots, each against its own error bound
 * (sphstab__mode_lmax), on the same scale: above tol exactly where a
 * root grows beyond its error, within tol where a root is 0 to its error.
 */

/* 1 when the semi-discrete pencil omega^2 I + omega R - M has a real root
 * omega > 0 whatever R is: no eigenvalue of M is 0 by the round-off rule
 * and an odd number of them are real and positive, so that det(-M), the
 * pencil's value at omega = 0, is negative while it tends to +inf as
 * omega does (complex pairs add |mu|^2 > 0 to the product).  Every
 * integrator's characteristic polynomial has that sign at lambda = 1
 * (docs/theory.md 11.2), so such a mode grows for every dt and viscosity. */
static int forced_growth(const sphstab__mode *md)
{
  int i, npos = 0;
  for (i = 0; i < md->d; i++) {
    if (md->lim[i] != 0.0)
      continue;
    if (fabs(md->lam[i]) <= md->tol)
      return 0;
    npos += md->lam[i] > 0.0;
  }
  return npos % 2 == 1;
}

double sphstab__mode_lmax(const sphstab_scene *s, const sphstab__mode *md)
{
  double best, w, g, wr[6], wi[6], err[6];
  int i, d = md->d, zero = 0;
  if (!md->general)
    return md->lam[d - 1];
  best = -HUGE_VAL;
  for (i = 0; i < d; i++)
    best = fmax(best, md->lim[i] == 0.0 || s->visc_on ? md->lam[i] : fabs(md->lim[i]));
  if (!s->visc_on || (best > md->tol && forced_growth(md)))
    return best; /* (growing already: the semi-discrete rate is not needed) */
  /* With viscosity and M not symmetric an eigenvalue of M with a positive
   * real part does not decide: the damping can stabilise it (two real
   * positive eigenvalues in 2D, a pair with Re mu > 0, not only the damped
   * flutter of a pair with Re mu < 0), and it can destabilise a mode
   * whose eigenvalues of M all have negative real parts (a flutter pair,
   * or a real spectrum whose non-symmetric coupling the damping breaks:
   * dissipation-induced instability).  So the companion's roots omega
   * (without the stress block's neutral roots) decide, each against its
   * own error bound err (M's round-off bound tol through the root's
   * condition, and the solver's: scheme/semierr.c): the mode grows when
   * some Re omega > err, and counts as tol g, g = max Re omega / err > 1
   * (or w^2, w = max Re omega, or M's eigenvalue, when larger), so that it
   * is above tol exactly then.  Otherwise a root with |omega| <= err is a
   * zero root, the neutral double root lambda = 1: 0, marginal.  Else
   * every root decays or oscillates beyond its error: below -tol, as -w^2
   * or M's eigenvalue where that is, else tol (g - 2). */
  if (sphstab__semi_omegas(md, wr, wi) != SPHSTAB_OK)
    return HUGE_VAL;
  sphstab__semi_errors(md, wr, wi, err);
  w = g = -HUGE_VAL;
  for (i = 0; i < 2 * d; i++) {
    w = fmax(w, wr[i]);
    g = fmax(g, wr[i] / err[i]); /* (0 / 0, a zero pencil's exact root, is NaN: not taken) */
    zero |= fabs(wr[i]) <= err[i] && fabs(wi[i]) <= err[i] && hypot(wr[i], wi[i]) <= err[i];
  }
  if (g > 1.0)
    return fmax(best, fmax(w * w, md->tol * g));
  if (zero)
    return 0.0;
  return fmin(best > md->tol ? -w * w : best, md->tol * (g - 2.0));
}

/* sphstab__mode_limit with lmax, the mode's sphstab__mode_lmax (read only
 * on the general path), given: the search's visit has it already, and
 * with viscosity it costs an eigen-solve of the companion. */
static int limit_of(const sphstab_scene *s, const sphstab__mode *md, double lmax, double *dt)
{
  int i;
  if (md->general && s->visc_on) {
    /* The verdict's eigenvalue decides whether some dt is stable (a
     * positive real part of M alone does not, above). */
    if (lmax > md->tol) {
      *dt = 0.0;
      return SPHSTAB_OK;
    }
    return s->it->general_limit(s->it, md, s->q.dt, dt);
  }
  for (i = 0; i < md->d; i++)
    if (md->m[i] > 0.0) {
      *dt = 0.0; /* a growing mode for every dt */
      return SPHSTAB_OK;
    }
  if (md->general && lmax > md->tol) {
    *dt = 0.0; /* an eigenvalue pair off the real axis that grows (flutter) */
    return SPHSTAB_OK;
  }
  return sphstab__mode_dtlimit(s->it, md, s->q.dt, dt);
}

int sphstab__mode_limit(const sphstab_scene *s, const sphstab__mode *md, double *dt)
{
  return limit_of(s, md, md->general ? sphstab__mode_lmax(s, md) : 0.0, dt);
}

int sphstab__s_symmetric(const sphstab_scene *s)
{
  if (s->p.dim == 1)
    return 1;
  if (s->solid)
    return s->sd.S0n == 0.0 && !s->sd.dg;
  return s->aqA == 0.0;
}

void sphstab__search_init(sphstab__search *S, const sphstab_scene *s)
{
  memset(S, 0, sizeof *S);
  S->s = s;
  S->up = S->mp = -HUGE_VAL;
  S->dtl = HUGE_VAL;
  S->rate = -HUGE_VAL;
  S->st = SPHSTAB_OK;
}

static double finite_or_max(double x)
{
  if (x > DBL_MAX)
    return DBL_MAX;
  if (x < -DBL_MAX)
    return -DBL_MAX;
  return x;
}

static double norm2(int d, const double *k)
{
  double sum = 0.0;
  int a;
  for (a = 0; a < d; a++)
    sum += k[a] * k[a];
  return sum;
}

/* The rate's record: the larger rate, ties to the larger |k|. */
static void record_rate(sphstab__search *S, double rate, const double *k)
{
  int d = S->s->p.dim;
  if (rate > S->rate || (rate == S->rate && norm2(d, k) > norm2(d, S->rk))) {
    S->rate = rate;
    memcpy(S->rk, k, (size_t)d * sizeof *k);
  }
}

/* The pair gap of md (source.h's SPHSTAB__OBJ_PAIR), DBL_MAX unless M is
 * not symmetric. */
static double pair_gap(const sphstab__mode *md)
{
  const double *M = md->M;
  double n2 = 0.0, best = HUGE_VAL;
  int i, j, d = md->d;
  if (!md->general || d < 2)
    return DBL_MAX;
  for (i = 0; i < d * d; i++)
    n2 += M[i] * M[i];
  if (!(n2 > 0.0) || !sphstab__finite(n2))
    return DBL_MAX;
  if (d == 2) {
    double h = 0.5 * (M[0] - M[3]);
    return finite_or_max((h * h + M[1] * M[2]) / n2);
  }
  for (i = 0; i < d; i++)
    for (j = i + 1; j < d; j++) {
      double dr = md->lam[i] - md->lam[j], di = md->lim[i] - md->lim[j];
      best = fmin(best, 0.25 * (dr * dr - di * di));
    }
  return finite_or_max(best / n2);
}

/* 1 if the symmetric Rc (d x d) is positive semidefinite as computed:
 * every principal minor >= 0. */
static int psd(int d, const double *R)
{
  int i;
  for (i = 0; i < d; i++)
    if (!(R[i * d + i] >= 0.0))
      return 0;
  if (d == 2)
    return R[0] * R[3] - R[1] * R[2] >= 0.0;
  if (d == 3)
    return R[4] * R[8] - R[5] * R[7] >= 0.0 && R[0] * R[8] - R[2] * R[6] >= 0.0 &&
           R[0] * R[4] - R[1] * R[3] >= 0.0 && sphstab__det3(R) >= 0.0;
  return 1;
}

/* 1 if the rate of md at dt is 0 without its roots: a symmetric viscous
 * mode of an integrator whose row says disc_below_limit (the leapfrog,
 * KDK), Mc <= 0 and Rc >= 0 as computed, below its limit dtl (by 2^-20
 * of it) has every root in the unit disc (the discrete energy, positive
 * below the crossing of -1, does not grow: docs/theory.md, "The dt limit
 * on the general path"), and a root 1: the
 * neutral root of continuity or a stress block, or an exact zero of
 * Mc = diag(m) (the root nu = 0, lambda = 1), so its largest ln|lambda| is
 * 0 exactly.  The general path's QR would find the same 0 (its near root
 * refined by its pair) at the cost of two small eigen-solves. */
static int rate_zero(const sphstab_scene *s, const sphstab__mode *md, double dtl)
{
  int i, zero = md->continuity || md->ns > 0;
  if (!s->visc_on || md->general || md->commuting || !s->it->disc_below_limit ||
      !(s->q.dt < dtl * (1.0 - 0x1p-20)))
    return 0;
  for (i = 0; i < md->d; i++) {
    if (md->m[i] > 0.0)
      return 0;
    zero |= md->m[i] == 0.0;
  }
  return zero && psd(md->d, md->Rc);
}

void sphstab__visit(sphstab__search *S, int st, sphstab__mode *md, const double *k,
                    double val[SPHSTAB__NOBJ])
{
  const sphstab_scene *s = S->s;
  double lmax, up, mp, dtl = HUGE_VAL, rate = -HUGE_VAL;
  int o;
  if (!(md->phi > 0.0))
    st = -1; /* a reciprocal-lattice point: the uniform state, not a mode */
  /* PEC's and EPEC's members on the general path with viscosity each
   * solve the semi-discrete roots: once here, for all of them. */
  if (st == SPHSTAB_OK && md->general && s->visc_on && s->it->omega != NULL &&
      sphstab__semi_omegas(md, md->omega_re, md->omega_im) == SPHSTAB_OK)
    md->nomega = 2 * md->d;
  if (st == SPHSTAB_OK) {
    lmax = sphstab__mode_lmax(s, md); /* once: the dt limit reads it too */
    st = limit_of(s, md, lmax, &dtl);
  }
  if (st == SPHSTAB_OK) {
    if (rate_zero(s, md, dtl))
      rate = 0.0;
    else
      st = sphstab__mode_rate(s->it, md, s->q.dt, &rate);
  }
  if (st != SPHSTAB_OK) {
    if (st != -1 && S->st == SPHSTAB_OK)
      S->st = st;
    for (o = 0; o < SPHSTAB__NOBJ; o++)
      val[o] = DBL_MAX;
    return;
  }
  up = (lmax - md->tol) / md->phi;
  mp = (lmax + md->tol) / md->phi;
  if (up > S->up)
    S->up = up;
  if (mp > S->mp)
    S->mp = mp;
  if (dtl < S->dtl)
    S->dtl = dtl;
  record_rate(S, rate, k);
  val[SPHSTAB__OBJ_UP] = -finite_or_max(up);
  val[SPHSTAB__OBJ_DTLIM] = finite_or_max(dtl);
  val[SPHSTAB__OBJ_RATE] = -finite_or_max(rate);
  /* A non-symmetric viscous mode of leapfrog or KDK: the Jury indicator is
   * that of its limit (general.c's cross_jury, the same bits where the
   * mode does not grow at every dt; where it does, the limit is 0 and the
   * indicator negative at every dt), which the visit has. */
  if (md->general && s->visc_on && !md->commuting && s->it->general_jury == sphstab__cross_jury)
    val[SPHSTAB__OBJ_JURY] = finite_or_max(sphstab__limit_jury(s->q.dt, dtl));
  else
    val[SPHSTAB__OBJ_JURY] = finite_or_max(sphstab__mode_jury(s->it, md, s->q.dt));
  val[SPHSTAB__OBJ_PAIR] = pair_gap(md);
}

void sphstab__search_merge(sphstab__search *S, const sphstab__search *part)
{
  if (S->st == SPHSTAB_OK)
    S->st = part->st;
  if (part->up > S->up)
    S->up = part->up;
  if (part->mp > S->mp)
    S->mp = part->mp;
  if (part->dtl < S->dtl)
    S->dtl = part->dtl;
  record_rate(S, part->rate, part->rk);
}
