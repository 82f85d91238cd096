/* linear.c: the linearisation: kernel sums over the shells and r(theta), s(theta). */
#include <math.h>
#include <string.h>

#include "analysis/linear.h"
#include "analysis/shells.h"
#include "core/num.h"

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
    sphstab__shell_loop(s, a, sa, ca, (what & SPHSTAB__SUM_KERN) != 0, (what & SPHSTAB__SUM_PRESS) != 0,
               (what & SPHSTAB__SUM_VISC) != 0, sc, out);
    break;
  }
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

/* The sums the scalar layer of s needs at theta in (0, pi). */
unsigned sphstab__sums_what(const sphstab_scene *s)
{
  unsigned what = SPHSTAB__SUM_PRESS;
  /* Skip what the scalars make irrelevant: the kernel term when
   * c_T T = 0, the viscous term when alpha = 0. */
  if (s->aK != 0.0)
    what |= SPHSTAB__SUM_KERN;
  if (s->visc_on)
    what |= SPHSTAB__SUM_VISC;
  return what;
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
void sphstab__mode1_from_sums(const sphstab_scene *s, const sphstab__sums *u, sphstab__mode1 *m)
{
  double kk, kp, kka, kpa, cs;
  int continuity = s->p.density == SPHSTAB_DENSITY_CONTINUITY;
  m->r = s->visc_on ? s->aV * u->visc : 0.0;
  m->p = 2.0 * s->q.mass * u->s1;
  m->chi = 1.0;
  if (!s->remedy) {
    m->s = s->aK * u->kern + s->aP * u->press;
    m->scale = fabs(s->aK) * u->kabs + fabs(s->aP) * u->pabs;
    if (continuity) {
      m->kx = s->aK * u->kern;
      m->krho = m->p * s->g;
    } else {
      m->kx = m->s;
      m->krho = 0.0;
    }
    return;
  }
  kk = s->aK * u->kern + s->aKA * u->kas;
  kp = s->aP * u->press + s->aPA * u->pas;
  kka = fabs(s->aK) * u->kabs + fabs(s->aKA) * u->kasabs;
  kpa = fabs(s->aP) * u->pabs + fabs(s->aPA) * u->pasabs;
  cs = 1.0;
  if (s->xsph_on) {
    m->chi = 1.0 - s->ax * u->xs;
    cs = fabs(m->chi) + s->ax * u->xs;
  }
  if (continuity) {
    m->kx = kk;
    m->krho = m->p * s->g + 2.0 * s->q.mass * s->Rp * u->s1a;
    m->s = m->chi * kk + kp;
    m->scale = cs * kka + kpa;
  } else {
    m->kx = kk + kp;
    m->krho = 0.0;
    m->s = m->chi * m->kx;
    m->scale = cs * (kka + kpa);
  }
}

double sphstab__s_scale(const sphstab_scene *s, const sphstab__sums *u)
{
  sphstab__mode1 m;
  if (!s->remedy)
    return fabs(s->aK) * u->kabs + fabs(s->aP) * u->pabs;
  sphstab__mode1_from_sums(s, u, &m);
  return m.scale;
}

double sphstab__s_clean(const sphstab_scene *s, const sphstab__sums *u, double sv)
{
  return fabs(sv) <= s->ztol * sphstab__s_scale(s, u) ? 0.0 : sv;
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
  return sphstab__s_clean(s, &w, sv);
}


int sphstab_s_roundoff(const sphstab_scene *s, double theta, double *bound)
{
  sphstab__sums u;
  double b;
  if (s == NULL || bound == NULL)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  if (!sphstab__theta_ok(theta))
    return SPHSTAB_EDOM;
  if (theta == 0.0) {
    *bound = 0.0;
    return SPHSTAB_OK;
  }
  if (theta == SPHSTAB__PI) {
    u = s->pi_sums;
  } else {
    sphstab__sums_eval(s, theta, SPHSTAB__SUM_KERN | SPHSTAB__SUM_PRESS, &u);
  }
  b = sphstab__zero_tol(s->n) * sphstab__s_scale(s, &u);
  if (!sphstab__finite(b) || sphstab__unscale(b, SPHSTAB__E_S(s), &b) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *bound = b;
  return SPHSTAB_OK;
}

int sphstab_rs(const sphstab_scene *s, double theta, double *r, double *s_out)
{
  sphstab__sums u;
  double rr, ss;
  if (s == NULL || r == NULL || s_out == NULL)
    return SPHSTAB_EINVAL;
  if (s->p.dim != 1)
    return SPHSTAB_ENOTSUP;
  if (!sphstab__theta_ok(theta))
    return SPHSTAB_EDOM;
  sphstab__sums_at(s, theta, &u);
  sphstab__rs_from_sums(s, &u, &rr, &ss);
  if (!sphstab__finite(rr) || !sphstab__finite(ss) ||
      sphstab__unscale_by(rr, s->to_rate, SPHSTAB__E_RATE(s), &rr) != SPHSTAB_OK ||
      sphstab__unscale_by(ss, s->to_s, SPHSTAB__E_S(s), &ss) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *r = rr;
  *s_out = ss;
  return SPHSTAB_OK;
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
