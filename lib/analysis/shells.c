/* shells.c: the 1D shell source: the kernel sums over the shells by a rotation recurrence, and the mode of a chain (r, s, the round-off rule, the matrix inputs), per mode and in a batch loop. */
#include <math.h>
#include <string.h>

#include "analysis/shells.h"
#include "core/cpu.h"
#include "core/log1p.h"
#include "core/num.h"
#include "core/roots.h"
#include "core/sincos.h"
#include "plan/material.h"

/*
 * docs/theory.md section 12.1 (paper Eqs. A.31, A.32 for nearest neighbours):
 *
 *   s = aK K + aP P,   r = aV V,
 *   K = sum_j W''_j (1 - cos j theta),    S1 = sum_j W'_j sin j theta,
 *   P = S1 sin theta (neighbour density) or S1^2 (summation, continuity),
 *   V = sum_j vis_j (cos j theta - 1),
 *
 * with aK = 2 m c_T T / rho^2, aP = -2 g rho^2 or 4 g m^2, aV = 2 m alpha c / rho
 * (scene.c).  Method: 1 - cos j theta = 2 sin^2(j theta/2) and
 * sin j theta = 2 sin(j theta/2) cos(j theta/2), with sin and cos of j theta/2
 * by the rotation recurrence, restarted from sin/cos every RESTART shells;
 * sin and cos of theta/2 itself by core/sincos.h (theta/2 in [0, pi/2]),
 * the batch loop's lanes' function too.
 * There is no cancellation as theta -> 0, where all three sums are O(theta^2).
 * Accuracy: relative error about (RESTART + 4) eps of the sums of absolute
 * values; kabs and pabs carry those sums for round-off bounds, each shell
 * counted with at least the round-off floor of its kernel value (scene.c).
 *
 * The mode (source.h) is the chain's one modal pair (r, s): always
 * commuting, in the layout of the neighbour table's modes with d = 1
 * (t = 2 S1, T = 2 K), so that every consumer reads it as it reads a 2D/3D
 * mode.  The round-off rule: s is 0 when |s| <= sphstab__zero_tol(n) times
 * the sum of the magnitudes of its terms (a neutral mode).
 */

/* The remedy sums of out at theta in (0, pi), a = theta / 2 with sine sa
 * and cosine ca (a second pass over the shells, the same recurrence, so
 * that the sums of the earlier versions keep their arithmetic): kas =
 * sum a_j (1 - cos j theta), S1A, pas = S1A sin theta or S1 S1A, and xs =
 * sum W_j (1 - cos j theta).  out->s1 must be formed. */
static void remedy_sums(const sphstab_scene *s, double a, double sa, double ca, sphstab__sums *out)
{
  double sj = sa, cj = ca, kas = 0, kasabs = 0, s1a = 0, s1aabs = 0, s1abs = 0, xs = 0;
  size_t j, n = s->n;
  for (j = 1; j <= n; j++) {
    double vers, sn;
    if (j > 1) {
      if (j % RESTART == 0) {
        sj = sin((double)j * a);
        cj = cos((double)j * a);
      } else {
        double t = sj * ca + cj * sa;
        cj = cj * ca - sj * sa;
        sj = t;
      }
    }
    vers = 2.0 * sj * sj;
    sn = 2.0 * sj * cj;
    if (s->as_on) {
      kas += s->wa[j - 1] * vers;
      kasabs += s->waabs[j - 1] * vers;
      s1a += s->wb[j - 1] * sn;
      s1aabs += s->wbabs[j - 1] * fabs(sn);
      s1abs += (fabs(s->w1[j - 1]) + s->w1floor) * fabs(sn);
    }
    if (s->xsph_on)
      xs += s->w[j - 1] * vers;
  }
  out->kas = kas;
  out->kasabs = kasabs;
  out->s1a = s1a;
  out->xs = xs;
  if (s->p.density == SPHSTAB_DENSITY_NEIGHBOUR) {
    double st = 2.0 * sa * ca;
    out->pas = s1a * st;
    out->pasabs = s1aabs * fabs(st);
  } else {
    out->pas = out->s1 * s1a;
    out->pasabs = s1abs * s1aabs;
  }
}

void sphstab__sums_eval_sc(const sphstab_scene *s, double theta, double sa, double ca,
                           unsigned what, sphstab__sums *out)
{
  double a = 0.5 * theta;
  int sc = (what & SPHSTAB__SUM_NOSCALE) == 0;
  switch (what & SPHSTAB__SUM_ALL) {
  case SPHSTAB__SUM_ALL:
    if (sc)
      sphstab__shell_loop(s, a, sa, ca, 1, 1, 1, 1, out);
    else
      sphstab__shell_loop(s, a, sa, ca, 1, 1, 1, 0, out);
    break;
  case SPHSTAB__SUM_KERN | SPHSTAB__SUM_PRESS:
    if (sc)
      sphstab__shell_loop(s, a, sa, ca, 1, 1, 0, 1, out);
    else
      sphstab__shell_loop(s, a, sa, ca, 1, 1, 0, 0, out);
    break;
  default:
    sphstab__shell_loop(s, a, sa, ca, (what & SPHSTAB__SUM_KERN) != 0,
                        (what & SPHSTAB__SUM_PRESS) != 0, (what & SPHSTAB__SUM_VISC) != 0, sc, out);
    break;
  }
  out->phi = 2.0 * sa * sa;
  if (s->remedy)
    remedy_sums(s, a, sa, ca, out);
  else
    out->kas = out->kasabs = out->s1a = out->pas = out->pasabs = out->xs = 0.0;
}

void sphstab__sums_eval(const sphstab_scene *s, double theta, unsigned what, sphstab__sums *out)
{
  double sa, ca;
  sphstab__sincos_half(0.5 * theta, &sa, &ca);
  sphstab__sums_eval_sc(s, theta, sa, ca, what, out);
}

void sphstab__sums_at(const sphstab_scene *s, double theta, sphstab__sums *out)
{
  if (theta == 0.0) {
    memset(out, 0, sizeof *out);
    return;
  }
  if (theta == SPHSTAB__PI) {
    *out = s->pi_sums;
    return;
  }
  sphstab__sums_eval(s, theta, sphstab__sums_what(s), out);
}

/*
 * With a remedy (docs/theory.md, the remedies), the mode's acceleration is
 * k_x dx (+ k_rho w with continuity), the drift chi dv and the density
 * rate p dv:
 *
 *   k_x   = s_K + s_ASK [+ s_sigma + s_ASR without continuity],
 *   k_rho = 2 m (g S1 + Rp S1A),  p = 2 m S1,  chi = 1 - ax xs,
 *
 * s_ASK = aKA kas, s_ASR = aPA pas, and the s that decides every growth
 * and limit is s = chi k_x (+ p k_rho = s_sigma + s_ASR with continuity:
 * XSPH scales the kernel terms only, as the density follows the true
 * velocity).  Its round-off scale counts each term's magnitude, chi's
 * terms 1 + ax xs included.
 */
typedef struct {
  double r, s;   /* r and s (s_eff) */
  double scale;  /* round-off scale of s */
  double kk, kp; /* the kernel terms (K) and the stress terms of the acceleration per dx */
  double kka;    /* the round-off scale of kk */
  double cs;     /* that of chi: |chi| + ax xs */
  double krho;   /* the acceleration per w = -i drho */
  double chi;    /* the XSPH drift factor (1 without XSPH) */
  double p;      /* 2 m S1: w' = w + dt p v' (continuity) */
} inputs;

static void inputs_of(const sphstab_scene *s, const sphstab__sums *u, inputs *m)
{
  double kpa;
  int continuity = s->p.density == SPHSTAB_DENSITY_CONTINUITY;
  m->r = s->visc_on ? s->aV * u->visc : 0.0;
  m->p = 2.0 * s->q.mass * u->s1;
  m->chi = m->cs = 1.0;
  if (!s->remedy) {
    m->kk = s->aK * u->kern;
    m->kp = s->aP * u->press;
    m->s = s->aK * u->kern + s->aP * u->press;
    m->kka = fabs(s->aK) * u->kabs;
    m->scale = fabs(s->aK) * u->kabs + fabs(s->aP) * u->pabs;
    m->krho = m->p * s->g;
    return;
  }
  m->kk = s->aK * u->kern + s->aKA * u->kas;
  m->kp = s->aP * u->press + s->aPA * u->pas;
  m->kka = fabs(s->aK) * u->kabs + fabs(s->aKA) * u->kasabs;
  kpa = fabs(s->aP) * u->pabs + fabs(s->aPA) * u->pasabs;
  if (s->xsph_on) {
    m->chi = 1.0 - s->ax * u->xs;
    m->cs = fabs(m->chi) + s->ax * u->xs;
  }
  m->krho = m->p * s->g + 2.0 * s->q.mass * s->Rp * u->s1a;
  if (continuity) {
    m->s = m->chi * m->kk + m->kp;
    m->scale = m->cs * m->kka + kpa;
  } else {
    m->s = m->chi * (m->kk + m->kp);
    m->scale = m->cs * (m->kka + kpa);
  }
}

void sphstab__rs_from_sums(const sphstab_scene *s, const sphstab__sums *u, double *r, double *sv)
{
  inputs m;
  if (!s->remedy) {
    sphstab__rs_plain(s, u, r, sv);
    return;
  }
  inputs_of(s, u, &m);
  *r = m.r;
  *sv = m.s;
}

/* The round-off rule's scale of s from the sums u of a scene without a
 * remedy, and s cleaned by the rule at its scale (0 where |s| is within
 * it): one place for mode_of, s_clean_at and the 2 dx mode (pi_pair). */
static inline double plain_scale(const sphstab_scene *s, const sphstab__sums *u)
{
  return fabs(s->aK) * u->kabs + fabs(s->aP) * u->pabs;
}

static inline double clean_s(const sphstab_scene *s, double sv, double scale)
{
  return fabs(sv) <= s->ztol * scale ? 0.0 : sv;
}

double sphstab__s_scale(const sphstab_scene *s, const sphstab__sums *u)
{
  inputs m;
  if (!s->remedy)
    return plain_scale(s, u);
  inputs_of(s, u, &m);
  return m.scale;
}

double sphstab__s_clean_at(const sphstab_scene *s, double theta, double sa, double ca, double sv)
{
  /* The scales are below their largest values over theta (1 - cos <= 2,
   * |sin| <= 1; 1.02 covers the rounding of the recurrences), so an s
   * above that bound's tolerance is kept by the exact rule as well; only
   * an s below it needs the exact scale, from a second pass.  The bound
   * leaves out the remedies' terms: with a remedy, always the exact rule. */
  sphstab__sums w;
  if (!s->remedy) {
    double st = 2.0 * sa * ca;
    double pmax = s->p.density == SPHSTAB_DENSITY_NEIGHBOUR ? s->s1abs_max * fabs(st)
                                                            : s->s1abs_max * s->s1abs_max;
    if (fabs(sv) > 1.02 * s->ztol * (fabs(s->aK) * s->kabs_max + fabs(s->aP) * pmax))
      return sv;
  }
  sphstab__sums_eval_sc(s, theta, sa, ca, sphstab__sums_what(s), &w);
  return clean_s(s, sv, sphstab__s_scale(s, &w));
}

/* The mode of the sums u (shells.h's sphstab__shells_mode, inline for
 * the source's member too). */
static inline int mode_of(const sphstab_scene *s, const sphstab__sums *u, unsigned want,
                          sphstab__mode *md)
{
  inputs m;
  double tol;
  want &= SPHSTAB__MODE_FULL; /* MATRICES is FULL here */
  if (want & 2u)
    md->phi = u->phi;
  if (want == SPHSTAB__MODE_FULL || s->remedy) {
    inputs_of(s, u, &m);
  } else {
    /* r, s and the scale alone (the hot loops: searches, materials). */
    sphstab__rs_plain(s, u, &m.r, &m.s);
    m.scale = plain_scale(s, u);
  }
  if (!sphstab__finite(m.r) || !sphstab__finite(m.s))
    return SPHSTAB_EDOM;
  tol = s->ztol * m.scale;
  sphstab__shells_pair_e(s, m.r, clean_s(s, m.s, m.scale), m.s, md);
  if (!(want & 2u))
    return SPHSTAB_OK;
  md->tol = tol;
  md->lam[0] = m.s;
  md->lim[0] = 0.0;
  if (want != SPHSTAB__MODE_FULL)
    return SPHSTAB_OK;
  md->M[0] = m.s;
  md->R[0] = m.r;
  md->K[0] = m.kk;
  md->Ms[0] = m.kk + m.kp;
  md->N[0] = m.krho;
  md->t[0] = 2.0 * u->s1;
  md->p[0] = m.p;
  md->chi = m.chi;
  md->ktol = s->ztol * m.cs * m.kka;
  md->Q[0] = 1.0;
  md->Mc[0] = md->m[0];
  md->Rc[0] = m.r;
  return SPHSTAB_OK;
}

int sphstab__shells_mode(const sphstab_scene *s, const sphstab__sums *u, unsigned want,
                         sphstab__mode *md)
{
  return mode_of(s, u, want, md);
}

/* sphstab__shells_pair_at at t (sin and cos of t/2 in sa, ca) with the
 * scene's clean bounds, its sums' kernel and viscosity parts as constants
 * (one inlined copy each): r, s and the raw s.  Inlined into each caller,
 * as the two copies it replaced were (left to the compiler it was a call,
 * 5.9% more instructions on bench_speed --only per-mode). */
static SPHSTAB__INLINE int pair_of(const sphstab_scene *s, double t, double sa, double ca,
                                   double *r, double *sv, double *raw)
{
  double ubk, ubp;
  unsigned w;
  sphstab__shells_clean_bounds(s, &ubk, &ubp);
  w = sphstab__sums_what(s);
  if (w & SPHSTAB__SUM_KERN)
    return w & SPHSTAB__SUM_VISC ? sphstab__shells_pair_at(s, t, sa, ca, 1, 1, ubk, ubp, r, sv, raw)
                                 : sphstab__shells_pair_at(s, t, sa, ca, 1, 0, ubk, ubp, r, sv, raw);
  return w & SPHSTAB__SUM_VISC ? sphstab__shells_pair_at(s, t, sa, ca, 0, 1, ubk, ubp, r, sv, raw)
                               : sphstab__shells_pair_at(s, t, sa, ca, 0, 0, ubk, ubp, r, sv, raw);
}

/* The source's members (source.h): theta[0] reduced to [0, pi] (the
 * analysis is even and 2 pi periodic; inside [0, pi] it is used as it is,
 * so that the wave-vector forms equal the scalar ones bit for bit). */
void sphstab__shells_sums(const sphstab_scene *s, const double *theta, int all, sphstab__wsums *u)
{
  double t = sphstab__reduce_theta(theta[0]);
  if (all && t > 0.0 && t < SPHSTAB__PI)
    sphstab__sums_eval(s, t, SPHSTAB__SUM_ALL, &u->shells);
  else
    sphstab__sums_at(s, t, &u->shells);
}

int sphstab__shells_mode_u(const sphstab_scene *s, const sphstab__wsums *u, unsigned want,
                           sphstab__mode *md)
{
  return mode_of(s, &u->shells, want, md);
}

int sphstab__shells_mode_at(const sphstab_scene *s, const double *theta, unsigned want,
                            sphstab__mode *md)
{
  sphstab__sums u;
  double t = sphstab__reduce_theta(theta[0]), sa, ca, r, sv, raw;
  int st;
  want &= SPHSTAB__MODE_FULL; /* MATRICES is FULL here */
  if (t == SPHSTAB__PI)
    return mode_of(s, &s->pi_sums, want, md); /* from the plan */
  if (want == SPHSTAB__MODE_FULL || t == 0.0) {
    sphstab__sums_at(s, t, &u);
    return mode_of(s, &u, want, md);
  }
  sphstab__sincos_half(0.5 * t, &sa, &ca);
  if (s->remedy) {
    /* Without the round-off scales, which s_clean_at forms (exactly, with
     * a remedy) only after s. */
    sphstab__sums_eval_sc(s, t, sa, ca, sphstab__sums_what(s) | SPHSTAB__SUM_NOSCALE, &u);
    sphstab__rs_from_sums(s, &u, &r, &sv);
    if (!sphstab__finite(r) || !sphstab__finite(sv))
      return SPHSTAB_EDOM;
    sphstab__shells_pair_e(s, r, sphstab__s_clean_at(s, t, sa, ca, sv), sv, md);
    return SPHSTAB_OK;
  }
  st = pair_of(s, t, sa, ca, &r, &sv, &raw);
  if (st == SPHSTAB_OK)
    sphstab__shells_pair_e(s, r, sv, raw, md);
  return st;
}

/* r and s of the 2 dx mode (t = pi) from the plan's sums, s cleaned by
 * the round-off rule: mode_of's operations for a mode record without
 * its matrices (its want of the rate), so the same bits and status. */
SPHSTAB__NOINLINE static int pi_pair(const sphstab_scene *s, double *r, double *sv)
{
  const sphstab__sums *u = &s->pi_sums;
  double raw;
  sphstab__rs_plain(s, u, r, &raw);
  if (!sphstab__finite(*r) || !sphstab__finite(raw))
    return SPHSTAB_EDOM;
  *sv = clean_s(s, raw, plain_scale(s, u));
  return SPHSTAB_OK;
}

/* The source's growth member: at t in (0, pi] of a scene without a
 * remedy, the leapfrog's rate and factor and the semi-discrete rate from
 * sphstab__shells_mode_at's r and s (the same calls), with the operations
 * of sphstab__mode_rate and the leapfrog row's rate (or of
 * sphstab__mode_semi) on them: their bits and statuses; at pi r and s
 * come from the plan's sums (pi_pair), as the mode's path takes them;
 * theta 0 takes the mode's path. */
int sphstab__shells_growth(const sphstab_scene *s, const double *theta, int what, double *out,
                           int *st)
{
  double t = theta[0], sa, ca, r, sv, raw, g;
  int e;
  if (s->remedy || (what != SPHSTAB__OUT_SEMI && s->p.integrator != SPHSTAB_INTEGRATOR_LEAPFROG))
    return 0;
  if (!(t > 0.0 && t < SPHSTAB__PI)) {
    /* (A t in (0, pi) is finite, and reduce_theta leaves it as it is.) */
    if (!sphstab__finite(t))
      return 0;
    t = sphstab__reduce_theta(t);
    if (!(t > 0.0 && t <= SPHSTAB__PI))
      return 0;
  }
  if (t == SPHSTAB__PI) {
    e = pi_pair(s, &r, &sv);
  } else {
    sphstab__sincos_half(0.5 * t, &sa, &ca);
    e = pair_of(s, t, sa, ca, &r, &sv, &raw);
  }
  if (e != SPHSTAB_OK) {
    *st = e;
    return 1;
  }
  if (what == SPHSTAB__OUT_SEMI) {
    g = sphstab__semi(r, sv);
    g = g != g ? -HUGE_VAL : g; /* mode_semi's fmax(-inf, g) */
    g = s->p.density == SPHSTAB_DENSITY_CONTINUITY && g < 0.0 ? 0.0 : g;
  } else {
    g = sphstab__shells_lf_rate(s, r, sv, s->q.dt);
    if (g != g) {
      *st = SPHSTAB_ENOCONV; /* mode_rate's status */
      return 1;
    }
  }
  *st = sphstab__growth_out(s, what, g, out);
  return 1;
}

const sphstab__sums *sphstab__grid_sums(const sphstab_scene *s)
{
  /* The grid is a cache of the plan, filled by the first search under the
   * grid's lock: a scene used only for per-mode calls never pays its
   * O(n ngrid), and searches on one const scene from several threads fill
   * it once. */
  sphstab__grid *g = s->grid;
  pthread_mutex_lock(&g->lock);
  if (!g->ready) {
    size_t i;
    for (i = 1; i < s->ngrid; i++)
      sphstab__sums_eval(s, SPHSTAB__PI * (double)i / (double)s->ngrid, SPHSTAB__SUM_ALL,
                         &g->sums[i - 1]);
    g->sums[s->ngrid - 1] = s->pi_sums;
    g->ready = 1;
  }
  pthread_mutex_unlock(&g->lock);
  return g->sums;
}

/* The source's rate member: the rate of the mode of sums u of the
 * leapfrog without a remedy from r and s alone (the stress-state loop of
 * sphstab_growth_rate_materials), the mode's otherwise. */
int sphstab__shells_rate_u(const sphstab_scene *s, const sphstab__wsums *w, double *g)
{
  const sphstab__sums *u = &w->shells;
  sphstab__mode md;
  double r, sv;
  int st;
  if (s->remedy || s->p.integrator != SPHSTAB_INTEGRATOR_LEAPFROG)
    return (st = mode_of(s, u, SPHSTAB__MODE_RATE, &md)) != SPHSTAB_OK
               ? st
               : sphstab__mode_rate(s->it, &md, s->q.dt, g);
  sphstab__rs_plain(s, u, &r, &sv);
  if (!sphstab__finite(r) || !sphstab__finite(sv))
    return SPHSTAB_EDOM;
  if (fabs(sv) <= s->ztol * (fabs(s->aK) * u->kabs + fabs(s->aP) * u->pabs))
    sv = 0.0; /* the round-off rule */
  *g = sphstab__shells_lf_rate(s, r, sv, s->q.dt);
  return SPHSTAB_OK;
}
