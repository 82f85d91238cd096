/* shells_batch.c: the 1D shell source over many modes: the batch loop of batch.c's forms (modes in vector lanes) and one mode over many stress states. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "analysis/shells.h"
#include "core/cpu.h"
#include "core/log1p.h"
#include "core/num.h"
#include "core/roots.h"
#include "core/sincos.h"
#include "plan/material.h"

/* No fused multiply-adds in this file: its lanes are compiled for AVX2 and
 * AVX-512 (target attributes), and AVX-512 implies FMA, which clang's
 * default -ffp-contract=on then uses for a * b + c, while the per-mode
 * path they must equal bit for bit is compiled for the baseline without
 * FMA (found by make fuzz: sphstab_growth_rate_materials 1 ulp off the
 * per-mode rate with the Tait EOS on an AVX-512 machine).  GCC in ISO C
 * mode (-std=c99) does not contract. */
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

/* ------------------------------------------------------------------------ */
/* Many modes (batch.c's forms): the per-mode path above, with the scene's
 * validation, the sums selection and the unit scale hoisted out of the
 * loop, bit for bit the per-mode results (sin and cos of theta_i / 2 from
 * core/sincos.h, in the lanes, as the per-mode path takes them).  Served:
 * r and s, and the semi-discrete rate, of any scene without a remedy, and
 * the rate and factor of the leapfrog's; the rest takes the per-mode
 * calls. */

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
  } else if ((st = sphstab__shells_pair_at(sc, t, sa, ca, want_k, want_v, ubk, ubp, &r, &sv,
                                           &raw)) != SPHSTAB_OK) {
    return st;
  }
  if (what == SPHSTAB__OUT_SEMI) {
    g = semi_rate(sc, r, sv);
  } else {
    g = sphstab__shells_lf_rate(sc, r, sv, dt);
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
/* 32: the lanes' long chains of divisions and square roots side by side
 * (the 400 x 400 map of bench_speed, CPU time: 8 lanes 3.23 ms on the
 * AVX-512 path, 3.25 AVX2, 5.65 portable; 16: 1.85, 2.85, 5.49; 32: 1.60,
 * 2.64, 5.34; 64: 1.76, 2.75, 5.58). */
#define LANES 32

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
 * that a loop of it vectorises; its shortcut at r dt = 0 is the log1p of
 * +-0, which is its argument: the same bits), then the continuity clamp
 * as a threshold lo (0, or -inf for none): lf_rate's answer in the
 * ordinary regime. */
static SPHSTAB__INLINE double lane_rate(double rdt, double sdt2, double dt, double lo)
{
  double beta = 0.5 * (sdt2 - rdt), B = 1.0 + beta, as = sqrt(fabs(sdt2)), m, mm, x, y, d, q;
  double den1, den2, num, den, e1, e2, e3, e4, ex, lg, g;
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
  /* The two quotients of excess's branches as one: the branch's operands
   * chosen, then divided (the same operation on the same operands). */
  num = 2.0 * rdt - sdt2 - 4.0;
  num = B >= 0.0 ? sdt2 : num;
  den2 = den2 != 0.0 ? den2 : 1.0;
  den = den1 > 0.0 ? den1 : 1.0;
  den = B >= 0.0 ? den : den2;
  e4 = num / den;
  e2 = den1 > 0.0 ? e4 : 0.0;
  e3 = -(2.0 + beta) + q;
  ex = B >= 0.0 ? (beta >= 0.0 ? e1 : e2) : (2.0 + beta <= 0.0 ? e3 : e4);
  lg = sphstab__log1p(q >= 0.0 ? ex : -rdt);
  g = (q >= 0.0 ? lg : 0.5 * lg) / dt; /* (one quotient likewise) */
  return g < lo ? 0.0 : g;
}

/* One block: in t (any values), the wanted sums (want_k, want_v),
 * whether the leapfrog's rate is wanted (rate; else r and s cleaned, for
 * the semi-discrete rate, into ro and svo) and whether it is wanted in
 * the caller's units (unit: sphstab__growth_out's OUT_RATE, by the
 * scene's to_rate, nonzero); out g (the answer with unit) and slow (1.0:
 * the lane takes the per-mode path, also for a t outside [0, pi], which
 * the caller checks, and for an answer that growth_out would refuse;
 * else 0.0). */
static SPHSTAB__INLINE void block_body(const sphstab_scene *sc, const double *tin, int want_k,
                                       int want_v, int rate, int unit, double ubk, double ubp,
                                       double *ro, double *svo, double *go, double *slow)
{
  double sa[LANES], ca[LANES], sj[LANES], cj[LANES], kern[LANES], s1[LANES], visc[LANES],
      rl[LANES], sl_[LANES], gl[LANES], fl[LANES], st[LANES], ast[LANES], one[LANES], t[LANES],
      outside[LANES];
  const double *pf, *pm;
  const double *w1 = sc->w1, *w2 = sc->w2, *vis = sc->vis;
  double aK = sc->aK, aP = sc->aP, aV = sc->aV, dt = sc->q.dt;
  int neighbour = sc->p.density == SPHSTAB_DENSITY_NEIGHBOUR;
  /* The continuity clamp g < 0 -> 0 as a threshold (below -inf: none). */
  double lo = sc->p.density == SPHSTAB_DENSITY_CONTINUITY ? 0.0 : -HUGE_VAL;
  double scale = unit ? sc->to_rate : 1.0;
  size_t j, n = sc->n, restart = RESTART;
  int l;
  /* A t outside (0, pi) (0 and pi from the plan, or one the caller
   * refuses or reduces) is a slow lane, computed at 1 (no sin of an
   * infinity, no NaN) and its answer not used. */
  for (l = 0; l < LANES; l++) {
    int in = (tin[l] > 0.0) & (tin[l] < SPHSTAB__PI);
    t[l] = in ? tin[l] : 1.0;
    outside[l] = in ? 0.0 : 1.0;
  }
  for (l = 0; l < LANES; l++) {
    sphstab__sincos_half(0.5 * t[l], &sa[l], &ca[l]);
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
    int64_t sl = (outside[l] != 0.0) | !(r - r == 0.0) | !(sv - sv == 0.0) |
                 !(fabs(sv) > ubk + pmax);
    double g, y;
    rl[l] = r;
    sl_[l] = sv;
    sl |= rate & (plain_slow(sv, rdt, sdt2) != 0.0);
    g = lane_rate(rdt, sdt2, dt, lo);
    /* growth_out's unit: g 0, or g to_rate a normal double (finite g). */
    y = g * scale;
    sl |= unit & !((g == 0.0) | ((fabs(y) >= 2.2250738585072014e-308) & (y - y == 0.0)));
    gl[l] = y + 0.0; /* + 0.0: no -0, as growth_out */
    fl[l] = sl ? 1.0 : 0.0;
  }
  /* (Out through local arrays: the loop above then writes no memory that
   * its inputs could alias.) */
  for (l = 0; l < LANES; l++) {
    go[l] = gl[l];
    slow[l] = fl[l];
  }
  if (!rate)
    for (l = 0; l < LANES; l++) {
      ro[l] = rl[l];
      svo[l] = sl_[l];
    }
}

typedef void (*block_fn)(const sphstab_scene *sc, const double *t, int rate, int unit, double ubk,
                         double ubp, double *ro, double *svo, double *go, double *slow);

/* One block function per path and combination of wanted sums (constant
 * flags, so that each loop is one straight vector body). */
#define BLOCK_FN(name, k, v, attr)                                                                 \
  attr static void name(const sphstab_scene *sc, const double *t, int rate, int unit, double ubk, \
                        double ubp, double *ro, double *svo, double *go, double *slow)             \
  {                                                                                                \
    block_body(sc, t, k, v, rate, unit, ubk, ubp, ro, svo, go, slow);                              \
  }
#define BLOCK_FNS(p, attr)                                                                         \
  BLOCK_FN(block_##p##00, 0, 0, attr)                                                              \
  BLOCK_FN(block_##p##01, 0, 1, attr)                                                              \
  BLOCK_FN(block_##p##10, 1, 0, attr)                                                              \
  BLOCK_FN(block_##p##11, 1, 1, attr)
#define BLOCK_ROW(p)                                                                               \
  {                                                                                                \
    {block_##p##00, block_##p##01}, { block_##p##10, block_##p##11 }                               \
  }
SPHSTAB__PATH_FNS(BLOCK_FNS)

/* The paths by core/cpu.h's SPHSTAB__LANES_* (the plan chose one), then
 * want_k and want_v. */
static const block_fn blocks[SPHSTAB__LANES_COUNT][2][2] = SPHSTAB__PATH_TABLE(BLOCK_ROW);

/* The loop over the modes for constant flags: blocks of LANES modes
 * (what RATE, FACTOR or SEMI; a last block of LANES / 4 modes or more
 * with its lanes past count at theta 1, their answers not used), else one
 * by one.  A block's slow lane takes
 * the per-mode path, after the lanes before it, as the per-mode loop: its
 * theta checked (EDOM, after the modes before it) and reduced, sin and cos
 * of its half formed (the lanes' function). */
static inline int loop_n(const sphstab_scene *sc, size_t count, const double *theta, size_t ts,
                         int what, int scalar, double *out, double *out2, size_t os, int want_k,
                         int want_v)
{
  double ubk, ubp;
  int rate = what == SPHSTAB__OUT_RATE || what == SPHSTAB__OUT_FACTOR;
  int unit = what == SPHSTAB__OUT_RATE && sc->to_rate != 0.0; /* the lanes give the answer */
  block_fn block = blocks[sc->lanes][want_k != 0][want_v != 0];
  size_t i = 0;
  sphstab__shells_clean_bounds(sc, &ubk, &ubp); /* once */
  /* (count - i >= 0 always: i advances by the block's nb.) */
  while (what != SPHSTAB__OUT_RS && count - i >= LANES / 4) {
    double bt[LANES], br[LANES], bs[LANES], bg[LANES], slow[LANES], any = 0.0;
    int st = SPHSTAB_OK, l, nb = count - i < LANES ? (int)(count - i) : LANES;
    /* (Every theta of the block read before any answer is written.) */
    for (l = 0; l < nb; l++)
      bt[l] = theta[(i + (size_t)l) * ts];
    for (; l < LANES; l++)
      bt[l] = 1.0;
    block(sc, bt, rate, unit, ubk, ubp, br, bs, bg, slow);
    for (l = 0; l < nb; l++)
      any += slow[l]; /* (0 and 1: exact) */
    if (unit && any == 0.0) {
      /* The lanes' answers alone (the usual case): stored. */
      for (l = 0; l < nb; l++)
        out[(i + (size_t)l) * os] = bg[l];
    } else {
      for (l = 0; l < nb; l++) {
        double *o = &out[(i + (size_t)l) * os], t = bt[l], sa, ca;
        if (slow[l] == 0.0) {
          if (unit)
            *o = bg[l];
          else
            st = sphstab__growth_out(sc, what, rate ? bg[l] : semi_rate(sc, br[l], bs[l]), o);
        } else {
          if (scalar ? !sphstab__theta_ok(t) : !sphstab__finite(t))
            return SPHSTAB_EDOM;
          t = sphstab__reduce_theta(t);
          sphstab__sincos_half(0.5 * t, &sa, &ca);
          st = mode_n(sc, t, sa, ca, want_k, want_v, what, ubk, ubp, o, NULL);
        }
        if (st != SPHSTAB_OK)
          return st;
      }
    }
    i += (size_t)nb;
  }
  /* r and s, and the few modes after the blocks, one by one. */
  for (; i < count; i++) {
    double t = theta[i * ts], sa, ca;
    int st;
    if (scalar ? !sphstab__theta_ok(t) : !sphstab__finite(t))
      return SPHSTAB_EDOM;
    t = sphstab__reduce_theta(t);
    sphstab__sincos_half(0.5 * t, &sa, &ca);
    if ((st = mode_n(sc, t, sa, ca, want_k, want_v, what, ubk, ubp, &out[i * os],
                     out2 != NULL ? &out2[i * os] : NULL)) != SPHSTAB_OK)
      return st;
  }
  return SPHSTAB_OK;
}

/* ---- One mode over many stress states (batch.c's
 * sphstab_growth_rate_materials) ----
 * The leapfrog without a remedy: per block of states their material plans
 * (plan/material.h: the operations of sphstab_scene_set_material, into
 * locals, so no copy of the scene), in lanes where the scene's plan is
 * plain (mat_plan_body), else state by state; then in lanes r and s from
 * the mode's sums, the round-off rule and the rate (the operations of
 * sphstab__shells_rate_u); a lane outside the ordinary root regime takes
 * lf_rate. */

/* The states of one block (the stress-state loop's own lanes). */
#define MAT_LANES 8

/* One block of states: in their coefficients aK, aP, aV and time steps
 * dt (scene units), out r, s (cleaned), the rate g and the flags bad (r or
 * s not finite) and slow (not the ordinary regime). */
static SPHSTAB__INLINE void mat_body(const sphstab_scene *sc, const sphstab__sums *u,
                                     const double *aK, const double *aP, const double *aV,
                                     const double *dt, double *ro, double *so, double *go, int *bad,
                                     int *slow)
{
  double rl[MAT_LANES], sl_[MAT_LANES], gl[MAT_LANES], fb[MAT_LANES], fs[MAT_LANES];
  double kern = u->kern, press = u->press, visc = u->visc, kabs = u->kabs, pabs = u->pabs;
  double ztol = sc->ztol, lo = sc->p.density == SPHSTAB_DENSITY_CONTINUITY ? 0.0 : -HUGE_VAL;
  int l;
  if (sc->visc_on)
    for (l = 0; l < MAT_LANES; l++)
      rl[l] = aV[l] * visc;
  else
    for (l = 0; l < MAT_LANES; l++)
      rl[l] = 0.0;
  for (l = 0; l < MAT_LANES; l++) {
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
  for (l = 0; l < MAT_LANES; l++) {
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
#define MAT_FN(p, attr)                                                                            \
  attr static void mat_##p(const sphstab_scene *sc, const sphstab__sums *u, const double *aK,      \
                           const double *aP, const double *aV, const double *dt, double *ro,       \
                           double *so, double *go, int *bad, int *slow)                            \
  {                                                                                                \
    mat_body(sc, u, aK, aP, aV, dt, ro, so, go, bad, slow);                                        \
  }
SPHSTAB__PATH_FNS(MAT_FN)
#define MAT_ROW(p) mat_##p
static const mat_fn mats[SPHSTAB__LANES_COUNT] = SPHSTAB__PATH_TABLE(MAT_ROW);

/* The material plans of a block of states in lanes, for a scene whose
 * plan is plain (mat_plain): sphstab__material_plan's operations for the
 * linear EOS without a background pressure, a fluid without a remedy, on
 * every lane, so its bits: the exponents from the bits of rho0 and K (as
 * sphstab__ilogb and sphstab__unit_ec), the powers of two built from bits
 * (as sphstab__ldexp), the EOS's state (eos.h's linear sigma, eos.c's
 * linear_state) and the coefficients (sphstab__coefs_eval), and the
 * plan's tests.  ok[l] is 0 where a state leaves that range (rho0 or K
 * not finite and > 0, or subnormal; an exponent outside the powers of two
 * of sphstab__ldexp's fast path; a value that the plan finds not normal
 * or not finite, or c <= 0): the block then takes the scalar plan, which
 * gives its status.  p0 = 2^(d ea - eb), the first power (constant). */
typedef struct {
  double p0, m, rho, ir, ir2, cT, cb, alpha, dt, lw_kabs, lw_pabs, vabs;
  double c0, c1; /* aP = c0 g c1 c1: -2, rho with the neighbour density, else 4, m */
  int ea, eb, d;
} mat_consts;

static SPHSTAB__INLINE void mat_plan_body(const mat_consts *k, const double *rho0, const double *K,
                                          double *aK, double *aP, double *aV, double *dt, int *ec,
                                          int *ok)
{
  /* Two loops over the lanes, which the compiler vectorises on the AVX2
   * and AVX-512 paths: the exponents (integers) with their powers of two,
   * then the coefficients and tests. */
  uint64_t br[MAT_LANES], bk[MAT_LANES];
  long long e[MAT_LANES], good[MAT_LANES];
  double fK[MAT_LANES], fd[MAT_LANES], la[MAT_LANES], lb[MAT_LANES], lv[MAT_LANES], ld[MAT_LANES];
  /* The constants as locals and the results in local arrays, copied out
   * (no aliasing with the caller's arrays, which would keep the loop
   * scalar). */
  const double p0 = k->p0, m = k->m, rho = k->rho, ir = k->ir, ir2 = k->ir2, cT = k->cT, cb = k->cb;
  const double alpha = k->alpha, dt0 = k->dt, lwk = k->lw_kabs, lwp = k->lw_pabs, vabs = k->vabs;
  const double c0 = k->c0, c1 = k->c1;
  long long e0 = 2 * ((long long)k->eb - (long long)k->d * k->ea) + 2046;
  long long eK0 = (long long)k->eb + (long long)(2 - k->d) * k->ea;
  int l;
  memcpy(br, rho0, sizeof br);
  memcpy(bk, K, sizeof bk);
  for (l = 0; l < MAT_LANES; l++) {
    /* sphstab__ilogb of normal rho0 and K, sphstab__unit_ec's
     * floor(lc2 / 2) (lc2 less its low bit, halved: exact), the
     * exponents of qK and qdt within sphstab__ldexp's fast path. */
    long long fr = (long long)((br[l] >> 52) & 0x7ff), fk = (long long)((bk[l] >> 52) & 0x7ff);
    long long lc2 = fk + fr - e0, el = (long long)k->ea - (lc2 - (lc2 & 1)) / 2, eK = 2 * el - eK0;
    long long g = fr != 0 && fk != 0 && eK >= -1022 && eK <= 1023 && el >= -1023 && el <= 1022;
    fK[l] = sphstab__pow2(g ? eK : 0);
    fd[l] = sphstab__pow2(g ? -el : 0);
    e[l] = el;
    good[l] = g;
  }
  for (l = 0; l < MAT_LANES; l++) {
    double r0 = rho0[l], kk = K[l], qr = r0 * p0, qK = kk * fK[l], qdt = dt0 * fd[l];
    double T = -qK * ((rho - qr) * ir) + 0.0, c = sqrt(qK * qr) * ir;
    double dsig = -qK * qr * (ir * ir), g = dsig * ir2 - cb * T * ir2 * ir;
    double a = 2.0 * m * cT * T * ir2, b = c0 * g * c1 * c1, v = 2.0 * m * alpha * c * ir;
    double sb = 3.0 * (fabs(a) * lwk + fabs(b) * lwp), rb = 2.0 * v * vabs;
    double z = (T - T) + (c - c) + (g - g) + (a - a) + (b - b) + (v - v) + (sb - sb) + (rb - rb);
    /* sphstab__positive, sphstab__normal and the plan's finiteness test. */
    good[l] &= (r0 > 0.0) & (r0 <= DBL_MAX) & (kk > 0.0) & (kk <= DBL_MAX) & (fabs(qr) >= DBL_MIN) &
               (qr - qr == 0.0) & (fabs(qK) >= DBL_MIN) & (qK - qK == 0.0) &
               (fabs(qdt) >= DBL_MIN) & (qdt - qdt == 0.0) & (z == 0.0) & (c > 0.0);
    la[l] = a;
    lb[l] = b;
    lv[l] = v;
    ld[l] = qdt;
  }
  memcpy(aK, la, sizeof la);
  memcpy(aP, lb, sizeof lb);
  memcpy(aV, lv, sizeof lv);
  memcpy(dt, ld, sizeof ld);
  for (l = 0; l < MAT_LANES; l++) {
    ec[l] = (int)e[l];
    ok[l] = good[l] != 0;
  }
}

typedef void (*plan_fn)(const mat_consts *k, const double *rho0, const double *K, double *aK,
                        double *aP, double *aV, double *dt, int *ec, int *ok);
#define PLAN_FN(p, attr)                                                                           \
  attr static void plan_##p(const mat_consts *k, const double *rho0, const double *K, double *aK,  \
                            double *aP, double *aV, double *dt, int *ec, int *ok)                  \
  {                                                                                                \
    mat_plan_body(k, rho0, K, aK, aP, aV, dt, ec, ok);                                             \
  }
SPHSTAB__PATH_FNS(PLAN_FN)
#define PLAN_ROW(p) plan_##p
static const plan_fn plans[SPHSTAB__LANES_COUNT] = SPHSTAB__PATH_TABLE(PLAN_ROW);

/* 1 and the constants k where sc's material plan is plain (the lanes'
 * plan above serves it), else 0. */
static int mat_plain(const sphstab_scene *sc, mat_consts *k)
{
  const sphstab_params *p = &sc->p;
  const sphstab__form_type *f = sphstab__form_get(p->form);
  int e0 = p->dim * sc->ea - sc->eb;
  if (p->eos != SPHSTAB_EOS_LINEAR || p->background_pressure != 0.0 || sc->solid || sc->as_on ||
      sc->xsph_on || f == NULL || e0 < -1022 || e0 > 1023)
    return 0;
  k->p0 = sphstab__pow2(e0);
  k->m = sc->q.mass;
  k->rho = sc->rho;
  k->ir = 1.0 / sc->rho;
  k->ir2 = k->ir * k->ir;
  k->cT = f->c_T;
  k->cb = f->c_b;
  k->alpha = p->alpha;
  k->dt = p->dt;
  k->lw_kabs = sc->lw_kabs;
  k->lw_pabs = sc->lw_pabs;
  k->vabs = sc->vabs;
  k->ea = sc->ea;
  k->eb = sc->eb;
  k->d = p->dim;
  k->c0 = p->density == SPHSTAB_DENSITY_NEIGHBOUR ? -2.0 : 4.0;
  k->c1 = p->density == SPHSTAB_DENSITY_NEIGHBOUR ? sc->rho : sc->q.mass;
  return 1;
}

int sphstab__shells_materials(const sphstab_scene *sc, const sphstab__wsums *w, size_t count,
                              const double *rho0, const double *K, size_t stride, double *rate,
                              size_t rate_stride, int *st)
{
  const sphstab__sums *u = &w->shells;
  mat_fn block = mats[sc->lanes];
  plan_fn lanes_plan = plans[sc->lanes];
  mat_consts mk;
  size_t i = 0;
  int plain;
  if (sc->remedy || sc->p.integrator != SPHSTAB_INTEGRATOR_LEAPFROG)
    return 0;
  plain = mat_plain(sc, &mk);
  while (i < count) {
    double aK[MAT_LANES], aP[MAT_LANES], aV[MAT_LANES], dt[MAT_LANES], r[MAT_LANES], sv[MAT_LANES], g[MAT_LANES];
    int ec[MAT_LANES], bad[MAT_LANES], slow[MAT_LANES], nb = 0, l, fail = SPHSTAB_OK;
    if (plain && count - i >= MAT_LANES) {
      /* A whole block in the lanes' plan, where every state is plain. */
      double r0[MAT_LANES], kk[MAT_LANES];
      int ok[MAT_LANES], all = 1;
      for (l = 0; l < MAT_LANES; l++) {
        size_t k = (i + (size_t)l) * stride;
        r0[l] = rho0[k];
        kk[l] = K != NULL ? K[k] : sc->p.bulk_modulus;
      }
      lanes_plan(&mk, r0, kk, aK, aP, aV, dt, ec, ok);
      for (l = 0; l < MAT_LANES; l++)
        all &= ok[l];
      if (all)
        nb = MAT_LANES;
    }
    /* Else the states' material plans up to the first that fails (which
     * then fails after the states before it, as the per-state loop
     * would). */
    while (nb < MAT_LANES && i + (size_t)nb < count) {
      size_t k = (i + (size_t)nb) * stride;
      double kk = K != NULL ? K[k] : sc->p.bulk_modulus, r0 = rho0[k], qr, qK, qdt;
      sphstab__coefs co;
      if (!sphstab__positive(r0) || !sphstab__positive(kk)) {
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
    for (l = nb; l < MAT_LANES; l++) {
      aK[l] = aP[l] = aV[l] = 0.0; /* unused lanes */
      dt[l] = 1.0;
    }
    if (nb > 0)
      block(sc, u, aK, aP, aV, dt, r, sv, g, bad, slow);
    for (l = 0; l < nb; l++) {
      double gl = slow[l] ? sphstab__shells_lf_rate(sc, r[l], sv[l], dt[l]) : g[l];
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
