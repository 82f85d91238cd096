/* shells.c: the 1D shell source: the kernel sums over the shells by a rotation recurrence, and the mode of a chain (r, s, the round-off rule, the matrix inputs), per mode and in a batch loop. */
#include <math.h>
#include <string.h>

#include "analysis/shells.h"
#include "core/cpu.h"
#include "core/log1p.h"
#include "core/num.h"
#include "core/roots.h"
#include "plan/material.h"

/*
 * docs/theory.md section 4 (paper Eqs. A.31, A.32 for nearest neighbours):
 *
 *   s = aK K + aP P,   r = aV V,
 *   K = sum_j W''_j (1 - cos j theta),    S1 = sum_j W'_j sin j theta,
 *   P = S1 sin theta (neighbour density) or S1^2 (summation, continuity),
 *   V = sum_j vis_j (cos j theta - 1),
 *
 * with aK = 2 m c_T T / rho^2, aP = -2 g rho^2 or 4 g m^2, aV = 2 m alpha c / rho
 * (scene.c).  Method: 1 - cos j theta = 2 sin^2(j theta/2) and
 * sin j theta = 2 sin(j theta/2) cos(j theta/2), with sin and cos of j theta/2
 * by the rotation recurrence, restarted from sin/cos every RESTART shells.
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
  double a = 0.5 * theta;
  sphstab__sums_eval_sc(s, theta, sin(a), cos(a), what, out);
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

double sphstab__s_scale(const sphstab_scene *s, const sphstab__sums *u)
{
  inputs m;
  if (!s->remedy)
    return fabs(s->aK) * u->kabs + fabs(s->aP) * u->pabs;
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
  return fabs(sv) <= s->ztol * sphstab__s_scale(s, &w) ? 0.0 : sv;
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
    m.scale = fabs(s->aK) * u->kabs + fabs(s->aP) * u->pabs;
  }
  if (!sphstab__finite(m.r) || !sphstab__finite(m.s))
    return SPHSTAB_EDOM;
  tol = s->ztol * m.scale;
  sphstab__shells_pair_e(s, m.r, fabs(m.s) <= tol ? 0.0 : m.s, m.s, md);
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

/* The bounds of sphstab__s_clean_at's first test (the scales' largest
 * values over theta, times the rule's factor and 1.02): *ubk for the kernel
 * term, *ubp for the stress term (times |sin theta| with the neighbour
 * density). */
static inline void clean_bounds(const sphstab_scene *sc, double *ubk, double *ubp)
{
  *ubk = 1.02 * sc->ztol * fabs(sc->aK) * sc->kabs_max;
  *ubp =
      1.02 * sc->ztol * fabs(sc->aP) *
      (sc->p.density == SPHSTAB_DENSITY_NEIGHBOUR ? sc->s1abs_max : sc->s1abs_max * sc->s1abs_max);
}

/* r and s cleaned by the round-off rule of the mode at t in (0, pi) of a
 * scene without a remedy, with sin and cos of t/2 given and the sums the
 * scene needs as constant flags: the shells' hot path, shared by the
 * per-mode calls and the batch loop, so that both give the same bits.
 * The scales are formed only when s is small enough to need them: above
 * the bounds of their largest values s stands, as the exact rule keeps
 * it. */
static SPHSTAB__INLINE int pair_at(const sphstab_scene *sc, double t, double sa, double ca,
                                   int want_k, int want_v, double ubk, double ubp, double *r,
                                   double *sv, double *raw)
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

int sphstab__shells_mode_at(const sphstab_scene *s, const double *theta, unsigned want,
                            sphstab__mode *md)
{
  sphstab__sums u;
  double t = sphstab__reduce_theta(theta[0]), sa, ca, r, sv, raw, ubk, ubp;
  unsigned w;
  int st;
  want &= SPHSTAB__MODE_FULL; /* MATRICES is FULL here */
  if (t == SPHSTAB__PI)
    return mode_of(s, &s->pi_sums, want, md); /* from the plan */
  if (want == SPHSTAB__MODE_FULL || t == 0.0) {
    sphstab__sums_at(s, t, &u);
    return mode_of(s, &u, want, md);
  }
  sa = sin(0.5 * t);
  ca = cos(0.5 * t);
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
  clean_bounds(s, &ubk, &ubp);
  w = sphstab__sums_what(s);
  if (w & SPHSTAB__SUM_KERN)
    st = w & SPHSTAB__SUM_VISC ? pair_at(s, t, sa, ca, 1, 1, ubk, ubp, &r, &sv, &raw)
                               : pair_at(s, t, sa, ca, 1, 0, ubk, ubp, &r, &sv, &raw);
  else
    st = w & SPHSTAB__SUM_VISC ? pair_at(s, t, sa, ca, 0, 1, ubk, ubp, &r, &sv, &raw)
                               : pair_at(s, t, sa, ca, 0, 0, ubk, ubp, &r, &sv, &raw);
  if (st == SPHSTAB_OK)
    sphstab__shells_pair_e(s, r, sv, raw, md);
  return st;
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

/* The leapfrog's rate of the pair (r, s cleaned) with continuity's
 * neutral root: the row's (scheme/leapfrog.c) and sphstab__mode_rate's
 * operations, inline for the loops below. */
static inline double lf_rate(const sphstab_scene *sc, double r, double sv, double dt)
{
  double rdt = r * dt, sdt2 = sv * dt * dt, g, re[2], im[2];
  if (sphstab__roots_plain_ok(sv, rdt, sdt2))
    g = sphstab__rate_plain(rdt, sdt2, dt);
  else
    sphstab__roots(r, sv, dt, re, im, &g);
  return sc->p.density == SPHSTAB_DENSITY_CONTINUITY && g < 0.0 ? 0.0 : g;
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
  *g = lf_rate(s, r, sv, s->q.dt);
  return SPHSTAB_OK;
}

/* ------------------------------------------------------------------------ */
/* Many modes (batch.c's forms): the per-mode path above, with the scene's
 * validation, the sums selection and the unit scale hoisted out of the
 * loop, bit for bit the per-mode results; over equispaced theta (every
 * theta_i within 8 eps of theta_0 + i (theta_1 - theta_0)) the 1D forms
 * take sin and cos of theta_i / 2 from a rotation recurrence restarted
 * every RESTART modes instead of a sin and a cos per mode: equal to the
 * per-mode results to round-off (the recurrence's relative error stays
 * below RESTART eps, which the shell sums carry into r and s as a few eps
 * of their terms' magnitudes).  Served: r and s, and the semi-discrete
 * rate, of any scene without a remedy, and the rate and factor of the
 * leapfrog's; the rest takes the per-mode calls. */

/* 1 if theta[i * stride] is equispaced to 8 eps. */
static int equispaced(const double *theta, size_t count, size_t stride)
{
  double t0, d;
  size_t i;
  if (count < 3)
    return 0;
  t0 = theta[0];
  d = theta[stride] - t0;
  for (i = 2; i < count; i++) {
    double want = t0 + (double)i * d, got = theta[i * stride];
    if (!(fabs(got - want) <= 8.0 * 2.220446049250313e-16 * fabs(got)))
      return 0;
  }
  return 1;
}

/* The semi-discrete rate of (r, s cleaned) with continuity's neutral mode. */
static inline double semi_rate(const sphstab_scene *sc, double r, double sv)
{
  double g = sphstab__semi(r, sv);
  return sc->p.density == SPHSTAB_DENSITY_CONTINUITY && g < 0.0 ? 0.0 : g;
}

/* One mode with sin and cos of theta/2 given, for the constant flags of
 * the sums wanted: the result in *o1 (and r, s in *o1, *o2 for OUT_RS).
 * ubk, ubp: clean_bounds. */
static SPHSTAB__INLINE int mode_n(const sphstab_scene *sc, double t, double sa, double ca,
                                  int want_k, int want_v, int what, double ubk, double ubp,
                                  double *o1, double *o2)
{
  sphstab__sums u;
  double r, sv, raw, g, dt = sc->q.dt;
  int st;
  if (what == SPHSTAB__OUT_RS || t == 0.0 || t == SPHSTAB__PI) {
    if (t == 0.0 || t == SPHSTAB__PI)
      sphstab__sums_at(sc, t, &u); /* from the plan, as the per-mode path */
    else
      sphstab__shell_loop(sc, 0.5 * t, sa, ca, want_k, 1, want_v, 0, &u);
    sphstab__rs_plain(sc, &u, &r, &sv);
    if (!sphstab__finite(r) || !sphstab__finite(sv))
      return SPHSTAB_EDOM;
    if (what == SPHSTAB__OUT_RS) {
      if (sphstab__unscale(r, SPHSTAB__E_RATE(sc), &r) != SPHSTAB_OK ||
          sphstab__unscale(sv, SPHSTAB__E_S(sc), &sv) != SPHSTAB_OK)
        return SPHSTAB_EDOM;
      *o1 = r + 0.0;
      *o2 = sv + 0.0;
      return SPHSTAB_OK;
    }
    sv = fabs(sv) <= sc->ztol * sphstab__s_scale(sc, &u) ? 0.0 : sv;
  } else if ((st = pair_at(sc, t, sa, ca, want_k, want_v, ubk, ubp, &r, &sv, &raw)) != SPHSTAB_OK) {
    return st;
  }
  if (what == SPHSTAB__OUT_SEMI) {
    g = semi_rate(sc, r, sv);
  } else {
    g = lf_rate(sc, r, sv, dt);
  }
  return sphstab__growth_out(sc, what, g, o1);
}

/* ---- Modes in vector lanes ----
 * LANES modes at a time: the shell sums, r and s, the round-off rule's
 * bound test, the regime test and the ordinary regime's rate of the
 * leapfrog (core/roots.h's operations with every branch computed and
 * selected, and core/log1p.h's log1p) are loops over the lanes that the
 * compiler vectorises; a lane that leaves the hot path (theta 0 or pi, a
 * value not finite, an s near enough to 0 to need the exact round-off
 * rule, a root regime other than the ordinary one) is marked and takes
 * the per-mode path (mode_n), in order.  Every lane does the per-mode
 * path's IEEE operations in its order, so the answers are its bits on
 * every vector path (tests/test_batch.c runs each path the CPU has). */
#define LANES 8

/* 1.0 when sphstab__roots_plain_ok would say 0, else 0.0: without
 * branches, as a chain of selects on comparisons of doubles (which
 * vectorises where integer flags mixed with them do not). */
static SPHSTAB__INLINE double plain_slow(double sv, double rdt, double sdt2)
{
  double as = fabs(sdt2), f = 0.0, t;
  f = as <= SPHSTAB__ROOTS_HUGE ? f : 1.0;
  f = rdt <= SPHSTAB__ROOTS_HUGE ? f : 1.0;
  f = as - as == 0.0 ? f : 1.0;
  f = rdt - rdt == 0.0 ? f : 1.0;
  t = as < SPHSTAB__ROOTS_TINY ? 1.0 : f;
  return sv != 0.0 ? t : f;
}

/* sphstab__rate_plain's operations with every branch computed and
 * selected (| rather than ||, each quotient formed before its select, so
 * that a loop of it vectorises), then the continuity clamp as a threshold
 * lo (0, or -inf for none): lf_rate's answer in the ordinary regime. */
static SPHSTAB__INLINE double lane_rate(double rdt, double sdt2, double dt, double lo)
{
  double beta = 0.5 * (sdt2 - rdt), B = 1.0 + beta, as = sqrt(fabs(sdt2)), m, mm, x, y, d, q;
  double den1, den2, e1, e2, e3, e4, ex, lg, g;
  m = fabs(beta) > as ? fabs(beta) : as;
  mm = m == 0.0 ? 1.0 : m;
  x = beta / mm;
  y = sdt2 / mm / mm;
  d = x * x + y;
  q = d >= 0.0 ? mm * sqrt(fabs(d)) : -mm * sqrt(fabs(d));
  q = m == 0.0 ? 0.0 : q;
  den1 = q - beta;
  den2 = q + 2.0 + beta;
  e1 = beta + q;
  e2 = sdt2 / (den1 > 0.0 ? den1 : 1.0);
  e2 = den1 > 0.0 ? e2 : 0.0;
  e3 = -(2.0 + beta) + q;
  e4 = (2.0 * rdt - sdt2 - 4.0) / (den2 != 0.0 ? den2 : 1.0);
  ex = B >= 0.0 ? (beta >= 0.0 ? e1 : e2) : (2.0 + beta <= 0.0 ? e3 : e4);
  lg = sphstab__log1p(q >= 0.0 ? ex : -rdt);
  g = q >= 0.0 ? lg / dt : 0.5 * lg / dt;
  return g < lo ? 0.0 : g;
}

/* One block: in t, sa, ca (t in [0, pi], sa and ca of t/2), the wanted
 * sums (want_k, want_v) and whether the leapfrog's rate is wanted (rate;
 * else r and s cleaned, for the semi-discrete rate); out r, sv, g and
 * slow (1: the lane takes the per-mode path). */
static SPHSTAB__INLINE void block_body(const sphstab_scene *sc, const double *t, const double *sa,
                                       const double *ca, int want_k, int want_v, int rate,
                                       double ubk, double ubp, double *ro, double *svo, double *go,
                                       int *slow)
{
  double sj[LANES], cj[LANES], kern[LANES], s1[LANES], visc[LANES], rl[LANES], sl_[LANES],
      gl[LANES], fl[LANES], st[LANES], ast[LANES], one[LANES];
  const double *pf, *pm;
  const double *w1 = sc->w1, *w2 = sc->w2, *vis = sc->vis;
  double aK = sc->aK, aP = sc->aP, aV = sc->aV, dt = sc->q.dt;
  int neighbour = sc->p.density == SPHSTAB_DENSITY_NEIGHBOUR;
  /* The continuity clamp g < 0 -> 0 as a threshold (below -inf: none). */
  double lo = sc->p.density == SPHSTAB_DENSITY_CONTINUITY ? 0.0 : -HUGE_VAL;
  size_t j, n = sc->n, restart = RESTART;
  int l;
  for (l = 0; l < LANES; l++) {
    sj[l] = sa[l];
    cj[l] = ca[l];
    kern[l] = s1[l] = visc[l] = 0.0;
  }
  for (j = 1; j <= n; j++) {
    double a2 = w2[j - 1], a1 = w1[j - 1], av = vis[j - 1];
    if (j > 1) {
      if (j == restart) {
        for (l = 0; l < LANES; l++) {
          sj[l] = sin((double)j * (0.5 * t[l]));
          cj[l] = cos((double)j * (0.5 * t[l]));
        }
        restart += RESTART;
      } else {
        for (l = 0; l < LANES; l++) {
          double x = sj[l] * ca[l] + cj[l] * sa[l];
          cj[l] = cj[l] * ca[l] - sj[l] * sa[l];
          sj[l] = x;
        }
      }
    }
    for (l = 0; l < LANES; l++) {
      double vers = 2.0 * sj[l] * sj[l];
      if (want_k)
        kern[l] += a2 * vers;
      s1[l] += a1 * (2.0 * sj[l] * cj[l]);
      if (want_v)
        visc[l] -= av * vers;
    }
  }
  /* The density's choices as operands chosen once (a select on a
   * loop-invariant flag does not vectorise): P = S1 sin theta or S1^2,
   * and pmax = ubp |sin theta| or ubp (times 1, exact).  want_v is
   * visc_on (sphstab__sums_what). */
  for (l = 0; l < LANES; l++) {
    st[l] = 2.0 * sa[l] * ca[l];
    ast[l] = fabs(st[l]);
    one[l] = 1.0;
  }
  pf = neighbour ? st : s1;
  pm = neighbour ? ast : one;
  for (l = 0; l < LANES; l++) {
    double press = s1[l] * pf[l];
    double r = want_v ? aV * visc[l] : 0.0, sv = aK * kern[l] + aP * press;
    double pmax = ubp * pm[l], rdt = r * dt, sdt2 = sv * dt * dt;
    /* (| rather than ||: no branch in the loop, so that it vectorises.) */
    int64_t sl = (t[l] == 0.0) | (t[l] == SPHSTAB__PI) | !(r - r == 0.0) | !(sv - sv == 0.0) |
                 !(fabs(sv) > ubk + pmax);
    rl[l] = r;
    sl_[l] = sv;
    sl |= rate & (plain_slow(sv, rdt, sdt2) != 0.0);
    gl[l] = lane_rate(rdt, sdt2, dt, lo);
    fl[l] = sl ? 1.0 : 0.0;
  }
  /* (Out through local arrays: the loop above then writes no memory that
   * its inputs could alias.) */
  for (l = 0; l < LANES; l++) {
    ro[l] = rl[l];
    svo[l] = sl_[l];
    go[l] = gl[l];
    slow[l] = fl[l] != 0.0;
  }
}

typedef void (*block_fn)(const sphstab_scene *sc, const double *t, const double *sa,
                         const double *ca, int rate, double ubk, double ubp, double *ro,
                         double *svo, double *go, int *slow);

/* One block function per path and combination of wanted sums (constant
 * flags, so that each loop is one straight vector body). */
#define BLOCK_FN(name, k, v, attr)                                                                 \
  attr static void name(const sphstab_scene *sc, const double *t, const double *sa,                \
                        const double *ca, int rate, double ubk, double ubp, double *ro,            \
                        double *svo, double *go, int *slow)                                        \
  {                                                                                                \
    block_body(sc, t, sa, ca, k, v, rate, ubk, ubp, ro, svo, go, slow);                            \
  }
#define BLOCK_FNS(p, attr)                                                                         \
  BLOCK_FN(p##_00, 0, 0, attr)                                                                     \
  BLOCK_FN(p##_01, 0, 1, attr)                                                                     \
  BLOCK_FN(p##_10, 1, 0, attr)                                                                     \
  BLOCK_FN(p##_11, 1, 1, attr)
#define BLOCK_ROW(p)                                                                               \
  {                                                                                                \
    {p##_00, p##_01}, { p##_10, p##_11 }                                                           \
  }
#define NO_ATTR
BLOCK_FNS(portable, NO_ATTR)
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
BLOCK_FNS(avx2, __attribute__((target("avx2"))))
BLOCK_FNS(avx512, __attribute__((target("avx512f"))))
#define AVX2_ROW BLOCK_ROW(avx2)
#define AVX512_ROW BLOCK_ROW(avx512)
#else
#define AVX2_ROW BLOCK_ROW(portable)
#define AVX512_ROW BLOCK_ROW(portable)
#endif

/* The paths by core/cpu.h's SPHSTAB__LANES_* (the plan chose one), then
 * want_k and want_v. */
static const block_fn blocks[SPHSTAB__LANES_COUNT][2][2] = {
    [SPHSTAB__LANES_PORTABLE] = BLOCK_ROW(portable),
    [SPHSTAB__LANES_AVX2] = AVX2_ROW,
    [SPHSTAB__LANES_AVX512] = AVX512_ROW,
};

/* The loop over the modes for constant flags: blocks of LANES modes
 * (what RATE, FACTOR or SEMI), the rest one by one. */
static inline int loop_n(const sphstab_scene *sc, size_t count, const double *theta, size_t ts,
                         int what, int scalar, double *out, double *out2, size_t os, int want_k,
                         int want_v)
{
  double sd = 0.0, cd = 1.0, sa = 0.0, ca = 1.0, ubk, ubp;
  int eq = scalar && equispaced(theta, count, ts), lanes = what != SPHSTAB__OUT_RS;
  int rate = what == SPHSTAB__OUT_RATE || what == SPHSTAB__OUT_FACTOR;
  block_fn block = blocks[sc->lanes][want_k != 0][want_v != 0];
  size_t i = 0;
  clean_bounds(sc, &ubk, &ubp); /* once */
  if (eq) {
    double half = 0.5 * (theta[ts] - theta[0]);
    sd = sin(half);
    cd = cos(half);
  }
  while (i < count) {
    double bt[LANES], bsa[LANES], bca[LANES], br[LANES], bs[LANES], bg[LANES];
    int slow[LANES], st, l, nb = 0;
    /* The block's modes up to the first bad theta (which then fails
     * alone, after the modes before it, as the per-mode loop would). */
    while (nb < (lanes ? LANES : 1) && i + (size_t)nb < count) {
      size_t k = i + (size_t)nb;
      double t = theta[k * ts];
      if (scalar ? !sphstab__theta_ok(t) : !sphstab__finite(t))
        break;
      t = sphstab__reduce_theta(t);
      if (eq && k % RESTART != 0) {
        double x = sa * cd + ca * sd;
        ca = ca * cd - sa * sd;
        sa = x;
      } else {
        sa = sin(0.5 * t);
        ca = cos(0.5 * t);
      }
      bt[nb] = t;
      bsa[nb] = sa;
      bca[nb] = ca;
      nb++;
    }
    if (nb == 0)
      return SPHSTAB_EDOM;
    if (nb == LANES)
      block(sc, bt, bsa, bca, rate, ubk, ubp, br, bs, bg, slow);
    for (l = 0; l < nb; l++) {
      double *o = &out[(i + (size_t)l) * os],
             *o2 = out2 != NULL ? &out2[(i + (size_t)l) * os] : NULL;
      if (nb < LANES || slow[l])
        st = mode_n(sc, bt[l], bsa[l], bca[l], want_k, want_v, what, ubk, ubp, o, o2);
      else if (rate)
        st = sphstab__growth_out(sc, what, bg[l], o);
      else
        st = sphstab__growth_out(sc, what, semi_rate(sc, br[l], bs[l]), o);
      if (st != SPHSTAB_OK)
        return st;
    }
    i += (size_t)nb;
  }
  return SPHSTAB_OK;
}

/* ---- One mode over many stress states (batch.c's
 * sphstab_growth_rate_materials) ----
 * The leapfrog without a remedy: per state its material plan
 * (plan/material.h: the operations of sphstab_scene_set_material, into
 * locals, so no copy of the scene), then in lanes r and s from the mode's
 * sums, the round-off rule and the rate (the operations of
 * sphstab__shells_rate_u); a lane outside the ordinary root regime takes
 * lf_rate. */

/* One block of states: in their coefficients aK, aP, aV and time steps
 * dt (scene units), out r, s (cleaned), the rate g and the flags bad (r or
 * s not finite) and slow (not the ordinary regime). */
static SPHSTAB__INLINE void mat_body(const sphstab_scene *sc, const sphstab__sums *u,
                                     const double *aK, const double *aP, const double *aV,
                                     const double *dt, double *ro, double *so, double *go, int *bad,
                                     int *slow)
{
  double rl[LANES], sl_[LANES], gl[LANES], fb[LANES], fs[LANES];
  double kern = u->kern, press = u->press, visc = u->visc, kabs = u->kabs, pabs = u->pabs;
  double ztol = sc->ztol, lo = sc->p.density == SPHSTAB_DENSITY_CONTINUITY ? 0.0 : -HUGE_VAL;
  int l;
  if (sc->visc_on)
    for (l = 0; l < LANES; l++)
      rl[l] = aV[l] * visc;
  else
    for (l = 0; l < LANES; l++)
      rl[l] = 0.0;
  for (l = 0; l < LANES; l++) {
    double r = rl[l], sv = aK[l] * kern + aP[l] * press, rdt, sdt2, b = 0.0;
    b = r - r == 0.0 ? b : 1.0;
    b = sv - sv == 0.0 ? b : 1.0;
    sv = fabs(sv) <= ztol * (fabs(aK[l]) * kabs + fabs(aP[l]) * pabs) ? 0.0 : sv;
    rdt = r * dt[l];
    sdt2 = sv * dt[l] * dt[l];
    sl_[l] = sv;
    fs[l] = plain_slow(sv, rdt, sdt2);
    fb[l] = b;
    gl[l] = lane_rate(rdt, sdt2, dt[l], lo);
  }
  for (l = 0; l < LANES; l++) {
    ro[l] = rl[l];
    so[l] = sl_[l];
    go[l] = gl[l];
    bad[l] = fb[l] != 0.0;
    slow[l] = fs[l] != 0.0;
  }
}

typedef void (*mat_fn)(const sphstab_scene *sc, const sphstab__sums *u, const double *aK,
                       const double *aP, const double *aV, const double *dt, double *ro, double *so,
                       double *go, int *bad, int *slow);
#define MAT_FN(name, attr)                                                                         \
  attr static void name(const sphstab_scene *sc, const sphstab__sums *u, const double *aK,         \
                        const double *aP, const double *aV, const double *dt, double *ro,          \
                        double *so, double *go, int *bad, int *slow)                               \
  {                                                                                                \
    mat_body(sc, u, aK, aP, aV, dt, ro, so, go, bad, slow);                                        \
  }
MAT_FN(mat_portable, NO_ATTR)
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
MAT_FN(mat_avx2, __attribute__((target("avx2"))))
MAT_FN(mat_avx512, __attribute__((target("avx512f"))))
#else
#define mat_avx2 mat_portable
#define mat_avx512 mat_portable
#endif
static const mat_fn mats[SPHSTAB__LANES_COUNT] = {
    [SPHSTAB__LANES_PORTABLE] = mat_portable,
    [SPHSTAB__LANES_AVX2] = mat_avx2,
    [SPHSTAB__LANES_AVX512] = mat_avx512,
};

int sphstab__shells_materials(const sphstab_scene *sc, const sphstab__wsums *w, size_t count,
                              const double *rho0, const double *K, size_t stride, double *rate,
                              size_t rate_stride, int *st)
{
  const sphstab__sums *u = &w->shells;
  mat_fn block = mats[sc->lanes];
  size_t i = 0;
  if (sc->remedy || sc->p.integrator != SPHSTAB_INTEGRATOR_LEAPFROG)
    return 0;
  while (i < count) {
    double aK[LANES], aP[LANES], aV[LANES], dt[LANES], r[LANES], sv[LANES], g[LANES];
    int ec[LANES], bad[LANES], slow[LANES], nb = 0, l, fail = SPHSTAB_OK;
    /* The states' material plans up to the first that fails (which then
     * fails after the states before it, as the per-state loop would). */
    while (nb < LANES && i + (size_t)nb < count) {
      size_t k = (i + (size_t)nb) * stride;
      double kk = K != NULL ? K[k] : sc->p.bulk_modulus, r0 = rho0[k], qr, qK, qdt;
      sphstab__coefs co;
      if (!sphstab__finite(r0) || !(r0 > 0.0) || !sphstab__finite(kk) || !(kk > 0.0)) {
        fail = SPHSTAB_EDOM;
        break;
      }
      if ((fail = sphstab__material_plan(sc, &sc->p, sc->eb, sc->q.mass, sc->q.h, sc->rho, r0, kk,
                                         &ec[nb], &qr, &qK, &qdt, &co)) != SPHSTAB_OK)
        break;
      aK[nb] = co.aK;
      aP[nb] = co.aP;
      aV[nb] = co.aV;
      dt[nb] = qdt;
      nb++;
    }
    for (l = nb; l < LANES; l++) {
      aK[l] = aP[l] = aV[l] = 0.0; /* unused lanes */
      dt[l] = 1.0;
    }
    if (nb > 0)
      block(sc, u, aK, aP, aV, dt, r, sv, g, bad, slow);
    for (l = 0; l < nb; l++) {
      double gl = slow[l] ? lf_rate(sc, r[l], sv[l], dt[l]) : g[l];
      if (bad[l] || !sphstab__finite(gl) ||
          sphstab__unscale_by(gl, sphstab__to_rate(ec[l]), -ec[l], &gl) != SPHSTAB_OK) {
        *st = SPHSTAB_EDOM;
        return 1;
      }
      rate[(i + (size_t)l) * rate_stride] = gl + 0.0;
    }
    if (fail != SPHSTAB_OK) {
      *st = fail;
      return 1;
    }
    i += (size_t)nb;
  }
  *st = SPHSTAB_OK;
  return 1;
}

int sphstab__shells_batch(const sphstab_scene *sc, size_t count, const double *theta, size_t ts,
                          int what, int scalar, double *o1, double *o2, size_t os, int *st)
{
  unsigned sums = sphstab__sums_what(sc);
  int k = (sums & SPHSTAB__SUM_KERN) != 0, v = (sums & SPHSTAB__SUM_VISC) != 0;
  /* r, s and the semi-discrete rate do not depend on the integrator. */
  if (sc->remedy || what == SPHSTAB__OUT_EIG ||
      ((what == SPHSTAB__OUT_RATE || what == SPHSTAB__OUT_FACTOR) &&
       sc->p.integrator != SPHSTAB_INTEGRATOR_LEAPFROG))
    return 0;
  if (k && v)
    *st = loop_n(sc, count, theta, ts, what, scalar, o1, o2, os, 1, 1);
  else if (k)
    *st = loop_n(sc, count, theta, ts, what, scalar, o1, o2, os, 1, 0);
  else if (v)
    *st = loop_n(sc, count, theta, ts, what, scalar, o1, o2, os, 0, 1);
  else
    *st = loop_n(sc, count, theta, ts, what, scalar, o1, o2, os, 0, 0);
  return 1;
}
