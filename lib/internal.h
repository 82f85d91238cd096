/* internal.h: private types and helpers shared by the files of lib/ (not installed). */
#ifndef SPHSTAB_INTERNAL_H
#define SPHSTAB_INTERNAL_H

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <string.h>

#include "sphstab.h"

/* Symbols shared between files of the library but not part of the API are
 * hidden from the shared library. */
#if defined(__GNUC__) && !defined(_WIN32)
#define SPHSTAB_HIDDEN __attribute__((visibility("hidden")))
#else
#define SPHSTAB_HIDDEN
#endif

/* f, f', f'' of a kernel at 0 <= q < kappa, in out[0..2]. */
typedef void (*kernel_fn)(const sphstab_kernel *k, double q, double out[3]);

struct sphstab_kernel {
  const char *name;
  const char *description;
  double kappa;
  double norm[3];
  double norm_abserr[3];
  size_t nbreak;
  double breaks[4];
  int edge_continuous;
  kernel_fn fn[3]; /* per dimension */
  int owned;       /* 1 if allocated: sphstab_kernel_free releases it (0 in the table) */
  /* User-defined kernels only. */
  int user;
  double (*uf)(double q, void *data);
  double (*udf)(double q, void *data);
  double (*ud2f)(double q, void *data);
  void *udata;
  char *uname; /* allocated kernels: the copy of the name (and the description) */
};

/* Evaluate f, f', f'' of k in dimension dim (1..3) at q >= 0; zero outside. */
SPHSTAB_HIDDEN void sphstab__kernel_f(const sphstab_kernel *k, int dim, double q, double out[3]);

/* f, f', f'' of the 1D function for a neighbour shell at q: as
 * sphstab__kernel_f, except exactly on the support edge (q == kappa), where
 * it is the average of the inner limit and 0. */
SPHSTAB_HIDDEN void sphstab__shell_f(const sphstab_kernel *k, double q, double out[3]);

/* The cubic kernel (the default of sphstab_params). */
SPHSTAB_HIDDEN const sphstab_kernel *sphstab__kernel_default(void);

/* Number of shells j >= 1 with j dx <= kappa h, or (size_t)-1 if more than
 * SPHSTAB__MAX_SHELLS.  The limit keeps every search bounded: planning the
 * grid costs O(n^2) (32 (n + 1) grid points of n shells) and a search
 * O(n) per refinement evaluation, seconds at the limit; it allows h/dx up
 * to 2048 for the cubic. */
#define SPHSTAB__MAX_SHELLS ((size_t)4096)
SPHSTAB_HIDDEN size_t sphstab__shell_count(double kappa, double h_over_dx);

/* A neighbour at distance q h is on the support edge when q is kappa to
 * within SPHSTAB__EDGE_TOL relative: h and dx given as h = 2.5 dx in
 * floating point put the fifth shell at 5 dx / h = kappa (1 +- 1 ulp), and
 * the edge rule (half the inner limit, sphstab__shell_f) must not depend
 * on which way that rounds. */
#define SPHSTAB__EDGE_TOL (4.0 * 2.220446049250313e-16)
/* The q of shell j, given as q: exactly kappa instead when the shell is on
 * the edge, i.e. j within SPHSTAB__EDGE_TOL of kappa h/dx. */
SPHSTAB_HIDDEN double sphstab__shell_q(double kappa, double h_over_dx, size_t j, double q);

/* Tolerance factor for deciding that a sum of n terms is zero to round-off:
 * |sum| <= sphstab__zero_tol(n) * sum |terms|. */
SPHSTAB_HIDDEN double sphstab__zero_tol(size_t n);

/* Cached trigonometric kernel sums at one theta, see linear.c.  The
 * remedy sums (kas ... xs) are computed only when the scene plans a remedy
 * (artificial stress or XSPH), and are 0 otherwise. */
typedef struct {
  double kern;  /* K(theta) = sum W''_j (1 - cos j theta) */
  double kabs;  /* sum |W''_j| (1 - cos j theta), for round-off bounds */
  double press; /* P(theta): S1 sin(theta) (neighbour) or S1^2 (summation, continuity) */
  double pabs;  /* round-off scale of P */
  double visc;  /* V(theta) = sum vis_j (cos j theta - 1) >= 0 */
  double s1;    /* S1(theta) = sum W'_j sin(j theta) */
  double kas;   /* sum a_j (1 - cos j theta), a_j = W_AS''(j dx) (artificial stress) */
  double kasabs; /* its round-off scale */
  double s1a;   /* S1A(theta) = sum f_j^n W'_j sin(j theta) */
  double pas;   /* S1A sin(theta) (neighbour) or S1 S1A (summation, continuity) */
  double pasabs; /* its round-off scale */
  double xs;    /* sum W_j (1 - cos j theta) >= 0 (XSPH) */
} sphstab__sums;

/* One 1D mode from its sums: the matrix inputs of the scheme (schemes.c)
 * and r, s with the round-off scale of s. */
typedef struct {
  double r, s;     /* r and s (s_eff: chi k_x, or chi k_x + p k_rho for continuity) */
  double scale;    /* round-off scale of s (sphstab__s_scale) */
  double kx, krho; /* acceleration per dx, and per w = -i drho (continuity) */
  double chi;      /* the XSPH drift factor (1 without XSPH) */
  double p;        /* 2 m S1: w' = w + dt p v' (continuity) */
} sphstab__mode1;

/* The generic path's plan (nd.h). */
typedef struct sphstab__ndplan sphstab__ndplan;

/* The 1D search grid: sums[i - 1] at theta_i = pi i / ngrid, i = 1..ngrid,
 * filled on first use under lock (sphstab__grid_sums). */
typedef struct {
  pthread_mutex_t lock;
  int ready;
  sphstab__sums sums[];
} sphstab__grid;

struct sphstab_scene {
  sphstab_params p; /* as given (kernel and lattice resolved) */
  /* The scene computes in units of length 2^ea, mass 2^eb and time 2^ec,
   * chosen so that dx, the mass and c / dx are of order one (scene.c); q
   * is p in those units.  Every evaluation works on q and the scaled
   * coefficients below, and converts its answer back (sphstab__unscale). */
  sphstab_params q;
  int ea, eb, ec;
  double to_rate, to_s; /* 2^E_RATE and 2^E_S as doubles (0 when out of range) */
  const sphstab_kernel *k;
  /* Geometry: depends on kernel, dx, h, mass, epsilon and the estimator. */
  size_t n;      /* shells */
  double ztol;   /* sphstab__zero_tol(n): the round-off rule's factor */
  double kabs_max, s1abs_max; /* sum 2 (|W''_j| + floor), sum (|W'_j| + floor): bounds of the scales */
  size_t cap;    /* allocated shells */
  double *w;     /* W_j, j = 1..n at index j - 1 */
  double *w1;    /* W'_j */
  double *w2;    /* W''_j */
  double *vis;   /* h (j dx) W'_j / ((j dx)^2 + epsilon h^2) */
  double *wa;    /* AS shells: a_j = f^n W''_j + n f^(n-1) W'_j^2 / W(dp) (when as_on) */
  double *wb;    /* f_j^n W'_j */
  double *waabs, *wbabs; /* their round-off scales, with the kernel's floors */
  double w0;     /* W(0) */
  double wsum;   /* W(0) + 2 sum_j W_j */
  double w1floor, w2floor; /* round-off floors: C_1 h^-2 max|f'|, C_1 h^-3 max|f''| */
  double rho;    /* uniform density of the estimator */
  sphstab__sums pi_sums;   /* sums at theta = pi (odd shells only) */
  double lw_kern, lw_press; /* long-wave limits of K/(1-cos) and P/(1-cos) */
  double lw_kabs, lw_pabs;
  double vabs;              /* sum of |vis_j|: with lw_kabs, lw_pabs it bounds |r|, |s| */
  double lw_kas, lw_pas;    /* the same limits of the AS sums kas and pas */
  double lw_kasabs, lw_pasabs;
  size_t ngrid;            /* search grid theta_i = pi i / ngrid, i = 1..ngrid */
  size_t gcap;
  sphstab__grid *grid;     /* its sums, on first use */
  /* Scalars: material, viscosity, form, dt. */
  double T;  /* stress, positive in tension */
  double c;  /* sound speed */
  double g;  /* sigma'(rho)/rho^2 + b */
  double cT; /* kernel-term factor of the form */
  double aK; /* s_K = aK K(theta) */
  double aP; /* s_sigma = aP P(theta) */
  double aV; /* r = aV V(theta) */
  int visc_on;
  /* Remedies.  as_on and xsph_on are geometry: the AS shells (wa, wb, the
   * nd table's AS entries) and the XSPH sums are planned only when the
   * parameters ask for them (as_epsilon or as_epsilon_c > 0, xsph_epsilon
   * > 0); remedy = as_on || xsph_on selects the remedy path of every
   * evaluation, and the earlier arithmetic is used, bit for bit, when it
   * is 0.  Scalars: R0 = kappa(T) T / rho^2 and Rp = dR/drho (0 when
   * frozen); s_ASK = aKA kas, s_ASR = aPA pas, chi = 1 - ax xs (1D); the
   * generic path's aTA = 2 m R0, aqA = m Rp, axn = eps_x m / rho. */
  int as_on, xsph_on, remedy;
  double R0, Rp, aKA, aPA, ax, aTA, aqA, axn;
  /* The generic path (every dimension; nd.h): its plan, and the scalars
   * M = aT T(k) + aq t(k) delta(k)^T, R = aR V(k) (aT = m F0, aq = m q,
   * aR = m alpha c h / rho).  generic is 1 for dim 2 and 3, and for a 1D
   * scene planned with sphstab__scene_alloc_generic. */
  int generic, force_generic;
  int threads; /* sphstab_scene_set_threads: 0 every core, else the number (1) */
  sphstab__ndplan *nd;
  double aT, aq, aR;
};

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

/* A scene served by the generic path even in 1D (for tests that hold it
 * against the 1D fast path); as sphstab_scene_alloc otherwise. */
SPHSTAB_HIDDEN sphstab_scene *sphstab__scene_alloc_generic(const sphstab_params *p, int *status);

/* sphstab_scene_set_material without the NULL check: only the scalar
 * layer of s is written (so a shallow copy of a scene may use it). */
SPHSTAB_HIDDEN int sphstab__set_material(sphstab_scene *s, double rho0, double bulk_modulus);

/* theta of a 1D mode reduced to [0, pi] (the analysis is even and 2 pi
 * periodic), unchanged when it is there already; theta must be finite. */
SPHSTAB_HIDDEN double sphstab__reduce_theta(double theta);

/* The number of terms of the round-off rule of s: shells (1D fast path) or
 * entries of the half neighbour table. */
SPHSTAB_HIDDEN size_t sphstab__terms(const sphstab_scene *s);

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

/* Roots of lambda^2 - 2B lambda + C with B = 1 + (s dt^2 - r dt)/2,
 * C = 1 - r dt, by decreasing modulus (the larger may be infinite for a
 * huge dt), and the rate ln|lambda_max| / dt in *rate, accurate for every
 * representable dt (amplify.c). */
SPHSTAB_HIDDEN void sphstab__roots(double r, double sv, double dt, double re[2], double im[2],
                                   double *rate);
/* ln|lambda_max| / dt of the scheme at (r, s), including the neutral root of
 * continuity density. */
SPHSTAB_HIDDEN double sphstab__rate(const sphstab_scene *s, double r, double sv);
/* The semi-discrete rate Re (-r + sqrt(r^2 + 4 s)) / 2 without overflow. */
SPHSTAB_HIDDEN double sphstab__semi(double r, double sv);
/* The dt limit at (r, s): 4 / (r + sqrt(r^2 - 4 s)) for s <= 0; +inf when
 * r = s = 0; 0 for s > 0. */
SPHSTAB_HIDDEN double sphstab__dt_limit(double r, double sv);

/* ldexp(x, e) and ilogb(x) without the library calls on the common path:
 * x times the double 2^e built from its bits when -1022 <= e <= 1023 (one
 * correctly rounded multiplication by an exact power of two, which is
 * ldexp's result, subnormal and overflowing results included); the
 * exponent field of a normal x.  The libm calls elsewhere. */
static inline double sphstab__ldexp(double x, int e)
{
  if (e >= -1022 && e <= 1023) {
    uint64_t b = (uint64_t)(e + 1023) << 52;
    double p;
    memcpy(&p, &b, sizeof p);
    return x * p;
  }
  return ldexp(x, e);
}

static inline int sphstab__ilogb(double x)
{
  uint64_t b;
  int f;
  memcpy(&b, &x, sizeof b);
  f = (int)((b >> 52) & 0x7ff);
  return f != 0 && f != 0x7ff ? f - 1023 : ilogb(x);
}

/* The time unit's exponent ec of a scene with length and mass exponents
 * ea, eb (scene.c): c^2 = K rho0 / rho^2 with rho about m / dx^d, so lc2
 * is about 2 log2 c in the length and mass units, and ec = ea -
 * floor(lc2 / 2), so that scaling the inputs by powers of two shifts ec by
 * exactly the time unit's power. */
static inline int sphstab__unit_ec(int ea, int eb, int d, double rho0, double bulk_modulus)
{
  int lc2 = sphstab__ilogb(bulk_modulus) + sphstab__ilogb(rho0) - 2 * (eb - d * ea);
  return ea - (lc2 >= 0 ? lc2 / 2 : -((1 - lc2) / 2));
}

/* The material's coefficients of a scene (scene units): those of the
 * stress terms, then the remedies' (struct sphstab_scene says what each
 * is), and pb, the background pressure in scene units. */
typedef struct {
  double T, c, g, cT, aK, aP, aV, aT, aq, aR;
  double R0, Rp, aKA, aPA, ax, aTA, aqA, axn;
  double pb;
} sphstab__coefs;

/* The stress T, the sound speed c and d sigma / d rho of the equation of
 * state of p at the uniform density rho (ir = 1 / rho; rho0, K and the
 * background pressure pb in scene units).  The analysis depends on the
 * material only through these (docs/theory.md):
 *
 *   linear:    sigma = -K (1 - rho0/rho),  sigma' = -K rho0 / rho^2 (paper Eq. 3.17);
 *   Tait:      sigma = -(K / gamma) (x^gamma - 1) - P_b,  sigma' = -K x^gamma / rho;
 *   polytrope: sigma = -K x^gamma,  sigma' = -gamma K x^gamma / rho,
 *
 * with x = rho / rho0 and c^2 = -sigma'.  Method: x^gamma - 1 as
 * expm1(gamma log1p((rho - rho0) / rho0)), so that the Tait stress keeps
 * its relative accuracy at small strains (a few eps, times gamma |log x|
 * where the exponential is large); the linear EOS keeps the expressions of
 * the earlier versions bit for bit.  A value that is not finite, or
 * c^2 <= 0 (an underflow), is caught by the caller (EDOM). */
static inline void sphstab__eos_state(const sphstab_params *p, double rho, double ir, double rho0,
                                      double K, double pb, double *T, double *c, double *dsig)
{
  double lx, xg;
  if (p->eos == SPHSTAB_EOS_LINEAR) {
    /* sigma = -K (1 - rho0/rho) = -K (rho - rho0)/rho, without cancellation. */
    *T = -K * ((rho - rho0) * ir) + 0.0; /* + 0.0: no -0 at zero stress */
    *c = sqrt(K * rho0) * ir;
    *dsig = -K * rho0 * (ir * ir);
    return;
  }
  lx = log1p((rho - rho0) / rho0);
  xg = exp(p->gamma * lx);
  if (p->eos == SPHSTAB_EOS_TAIT) {
    *T = -(K / p->gamma) * expm1(p->gamma * lx) - pb + 0.0;
    *dsig = -K * xg * ir;
  } else {
    *T = -K * xg + 0.0;
    *dsig = -p->gamma * K * xg * ir;
  }
  *c = sqrt(-*dsig);
}

/* The coefficients for the parameters p (form, density, alpha, EOS,
 * remedies; as_on, xsph_on: the remedies the geometry planned), the mass
 * m, smoothing length h, uniform density rho, rho0, K and the background
 * pressure pb in scene units: T, c and sigma' from sphstab__eos_state,
 * g = sigma' / rho^2 - c_b T / rho^3 with c_T, c_b of the form, and the
 * products the 1D and generic paths use: aK, aP, aV (1D) and
 * M = aT T + aq t delta^T, R = aR V (nd.h).  The remedies' scalars: with
 * kappa(T) = -eps in tension, +eps_c in compression (0 at T = 0 exactly,
 * where R is not differentiable: the kink of the switch), R0 = kappa T /
 * rho^2, Rp = dR/drho (0 when frozen), aKA = 4 m R0, aPA, ax = 2 eps_x m /
 * rho (1D), aTA = 2 m R0, aqA = m Rp, axn = eps_x m / rho (generic).  One
 * division; the rest multiplications by 1/rho (the per-state cost of a map
 * over the stress state).  Callers check that the results are finite. */
static inline void sphstab__coefs_eval(const sphstab_params *p, int as_on, int xsph_on, double m,
                                       double h, double rho, double rho0, double K, double pb,
                                       sphstab__coefs *o)
{
  double ir = 1.0 / rho, ir2 = ir * ir, dsig, cb;
  sphstab__eos_state(p, rho, ir, rho0, K, pb, &o->T, &o->c, &dsig);
  o->pb = pb;
  o->cT = p->form == SPHSTAB_FORM_SYMMETRIC ? 2.0 : p->form == SPHSTAB_FORM_DIFFERENCE ? 0.0 : 1.0;
  cb = p->form == SPHSTAB_FORM_SYMMETRIC ? 2.0 : p->form == SPHSTAB_FORM_ASYMMETRIC ? 1.0 : 0.0;
  o->g = dsig * ir2 - cb * o->T * ir2 * ir;
  o->aK = 2.0 * m * o->cT * o->T * ir2;
  o->aP = p->density == SPHSTAB_DENSITY_NEIGHBOUR ? -2.0 * o->g * rho * rho : 4.0 * o->g * m * m;
  o->aV = 2.0 * m * p->alpha * o->c * ir;
  o->aT = m * o->cT * o->T * ir2;
  o->aq = m * o->g;
  o->aR = m * p->alpha * o->c * h * ir;
  o->R0 = o->Rp = o->aKA = o->aPA = o->ax = o->aTA = o->aqA = o->axn = 0.0;
  if (as_on) {
    double T = o->T, kap = T > 0.0 ? -p->as_epsilon : T < 0.0 ? p->as_epsilon_c : 0.0;
    o->R0 = kap * T * ir2;
    o->Rp = p->as_frozen ? 0.0 : kap * (dsig * ir2 - 2.0 * T * ir2 * ir);
    o->aKA = 4.0 * m * o->R0;
    o->aPA = p->density == SPHSTAB_DENSITY_NEIGHBOUR ? -2.0 * o->Rp * rho * rho
                                                     : 4.0 * m * m * o->Rp;
    o->aTA = 2.0 * m * o->R0;
    o->aqA = m * o->Rp;
  }
  if (xsph_on) {
    o->ax = p->xsph_epsilon * 2.0 * m * ir;
    o->axn = p->xsph_epsilon * m * ir;
  }
}

/* Write the coefficients into a scene. */
static inline void sphstab__coefs_store(sphstab_scene *s, const sphstab__coefs *o)
{
  s->T = o->T;
  s->c = o->c;
  s->g = o->g;
  s->cT = o->cT;
  s->aK = o->aK;
  s->aP = o->aP;
  s->aV = o->aV;
  s->aT = o->aT;
  s->aq = o->aq;
  s->aR = o->aR;
  s->R0 = o->R0;
  s->Rp = o->Rp;
  s->aKA = o->aKA;
  s->aPA = o->aPA;
  s->ax = o->ax;
  s->aTA = o->aTA;
  s->aqA = o->aqA;
  s->axn = o->axn;
}

/* 1 if x is finite (x - x is NaN for NaN and infinities). */
static inline int sphstab__finite(double x) { return x - x == 0.0; }
/* 1 if x is a normal double (not 0, subnormal, infinite or NaN). */
static inline int sphstab__normal(double x) { return x - x == 0.0 && fabs(x) >= 2.2250738585072014e-308; }

/* The material layer of the scalar plan, for scene.c's plan_scalars and
 * the many-states batch (the same operations, so the same bits): for the
 * state (rho0, K) of a scene with the length exponent s->ea, the mass
 * exponent eb, and m, h and the uniform density rho in scene units, the
 * time exponent *ec, rho0, K and dt in scene units and the coefficients
 * (with the background pressure in scene units, co->pb).  SPHSTAB_EDOM
 * when a scaled input is not a normal double (the background pressure:
 * unless it is 0), when c is not positive, or when a coefficient or the
 * bounds on |s| and |r| over theta are not finite: |1 - cos j theta| <=
 * 2 j^2, |S1 sin theta| and S1^2 are below lw_pabs / 2 (the AS sums
 * likewise), and |r| <= 2 aV sum |vis_j|; they are not finite when a shell
 * value is not (C_1 / h^3 overflowing even in scene units), and then
 * neither is some s or r.  (The roots handle any dt: amplify.c.) */
static inline int sphstab__material_plan(const sphstab_scene *s, const sphstab_params *p, int eb,
                                         double m, double h, double rho, double rho0, double K,
                                         int *ec, double *qrho0, double *qK, double *qdt,
                                         sphstab__coefs *co)
{
  int d = p->dim, ea = s->ea, e = sphstab__unit_ec(ea, eb, d, rho0, K);
  double sb, rb, pb = 0.0;
  *ec = e;
  *qrho0 = sphstab__ldexp(rho0, d * ea - eb);
  *qK = sphstab__ldexp(K, 2 * e - eb - (2 - d) * ea);
  *qdt = sphstab__ldexp(p->dt, -e);
  if (!sphstab__normal(*qrho0) || !sphstab__normal(*qK) || !sphstab__normal(*qdt))
    return SPHSTAB_EDOM;
  if (p->background_pressure != 0.0) {
    /* A pressure: the unit of K. */
    pb = sphstab__ldexp(p->background_pressure, 2 * e - eb - (2 - d) * ea);
    if (!sphstab__normal(pb))
      return SPHSTAB_EDOM;
  }
  sphstab__coefs_eval(p, s->as_on, s->xsph_on, m, h, rho, *qrho0, *qK, pb, co);
  sb = 3.0 * (fabs(co->aK) * s->lw_kabs + fabs(co->aP) * s->lw_pabs);
  if (s->as_on)
    sb += 3.0 * (fabs(co->aKA) * s->lw_kasabs + fabs(co->aPA) * s->lw_pasabs);
  rb = 2.0 * co->aV * s->vabs;
  if (!sphstab__finite(co->T) || !sphstab__finite(co->c) || !(co->c > 0.0) ||
      !sphstab__finite(co->g) || !sphstab__finite(co->aK) || !sphstab__finite(co->aP) ||
      !sphstab__finite(co->aV) || !sphstab__finite(sb) || !sphstab__finite(rb) ||
      !sphstab__finite(co->R0) || !sphstab__finite(co->Rp) || !sphstab__finite(co->ax))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}

/* Threads: at most SPHSTAB__MAX_THREADS parts (parallel.c). */
#define SPHSTAB__MAX_THREADS 64
/* Work on the items [lo, hi), as part `part` of a split. */
typedef void (*sphstab__range_fn)(void *ctx, size_t lo, size_t hi, int part);
/* The number of threads that `threads` (sphstab_scene_set_threads) means. */
SPHSTAB_HIDDEN int sphstab__threads_resolve(int threads);
/* fn over the n items in contiguous parts, in order, one thread each (at
 * most `threads` parts and at least min_per_part items a part); returns
 * the number of parts.  Never fails: a part whose thread cannot be
 * created runs on the calling thread. */
SPHSTAB_HIDDEN int sphstab__parallel(int threads, size_t n, size_t min_per_part,
                                     sphstab__range_fn fn, void *ctx);

/* The time integrators of one mode (schemes.c).  The order of the state
 * (the amplification matrix) for d dimensions, and the kind of basis entry
 * i: velocity, position, density (-i drho) or acceleration (KDK's a^{n-1}). */
enum {
  SPHSTAB__BASIS_VELOCITY,
  SPHSTAB__BASIS_POSITION,
  SPHSTAB__BASIS_DENSITY,
  SPHSTAB__BASIS_ACCELERATION
};
SPHSTAB_HIDDEN size_t sphstab__scheme_order(sphstab_integrator integ, size_t d, int continuity);
SPHSTAB_HIDDEN int sphstab__scheme_basis(sphstab_integrator integ, size_t d, int continuity,
                                         size_t i);
/* The amplification matrix (row-major, order *n) of the mode with
 * acceleration -R v + Kx x + Nw w (R, Kx d x d row-major; Nw, p d-vectors,
 * used with continuity), drift chi v and density rate p.v, at dt. */
SPHSTAB_HIDDEN void sphstab__scheme_matrix(sphstab_integrator integ, size_t d, int continuity,
                                           const double *R, const double *Kx, const double *Nw,
                                           const double *p, double chi, double dt, double *a,
                                           size_t *n);
/* The scalar scheme of a decoupled mode (r, s): its roots (2, 3 or 4,
 * returned; unsorted) and ln|lambda_max| / dt in *rate (NaN when the roots
 * cannot be formed); the largest stable dt (0 for s > 0, HUGE_VAL when
 * nothing limits it); an indicator that is negative exactly when the mode
 * is unstable at dt with s <= 0 (the leapfrog's s dt^2 - 2 r dt + 4). */
SPHSTAB_HIDDEN size_t sphstab__scheme_roots(sphstab_integrator integ, double r, double sv,
                                            double dt, double *re, double *im, double *rate);
SPHSTAB_HIDDEN double sphstab__scheme_dt_limit(sphstab_integrator integ, double r, double sv);
SPHSTAB_HIDDEN double sphstab__scheme_jury(sphstab_integrator integ, double r, double sv,
                                           double dt);
/* PEC for one root omega = wr + i wi of the semi-discrete system (any
 * matrices: PEC's blocks are polynomials in F): its two roots lambda,
 * their largest ln|lambda| (not divided by dt), omega's dt limit and the
 * indicator of sphstab__scheme_jury. */
SPHSTAB_HIDDEN void sphstab__pec_omega(double wr, double wi, double dt, double *re, double *im,
                                       double *lnmax, double *limit, double *jury);
/* The neutral roots continuity density adds (lambda = 1; PEC also 0). */
SPHSTAB_HIDDEN size_t sphstab__scheme_neutral(sphstab_integrator integ, int continuity, double *re,
                                              double *im);
/* Eigenvalues in the library's order: decreasing modulus, then real part,
 * then imaginary part (insertion sort: n is at most SPHSTAB__MAX_ORDER). */
SPHSTAB_HIDDEN void sphstab__sort_eig(size_t n, double *re, double *im);
/* The largest order of an amplification matrix (3D, PEC, continuity). */
#define SPHSTAB__MAX_ORDER 14

/* The answer x, in scene units, times 2^e (the power of the unit it
 * carries): SPHSTAB_OK with the result in *out when it is 0 or a normal
 * double, SPHSTAB_EDOM when it over- or underflows (not representable). */
SPHSTAB_HIDDEN int sphstab__unscale(double x, int e, double *out);

/* sphstab__unscale by a precomputed power of two scale = 2^e (exact: the
 * product is correctly rounded, so it equals ldexp(x, e) wherever that is
 * a normal double); scale 0 falls back to sphstab__unscale(x, e). */
static inline int sphstab__unscale_by(double x, double scale, int e, double *out)
{
  double y;
  if (scale == 0.0)
    return sphstab__unscale(x, e, out);
  if (x == 0.0) {
    *out = x;
    return SPHSTAB_OK;
  }
  y = x * scale;
  if (!(fabs(y) >= 2.2250738585072014e-308 && y - y == 0.0))
    return SPHSTAB_EDOM;
  *out = y;
  return SPHSTAB_OK;
}

/* Unit exponents of the quantities a scene returns, from its ea, eb, ec:
 * time, rate (1/time), s (1/time^2), stress, density, speed, criterion. */
#define SPHSTAB__E_TIME(s) ((s)->ec)
#define SPHSTAB__E_RATE(s) (-(s)->ec)
#define SPHSTAB__E_S(s) (-2 * (s)->ec)
#define SPHSTAB__E_STRESS(s) ((s)->eb + (2 - (s)->p.dim) * (s)->ea - 2 * (s)->ec)
#define SPHSTAB__E_DENSITY(s) ((s)->eb - (s)->p.dim * (s)->ea)
#define SPHSTAB__E_SPEED(s) ((s)->ea - (s)->ec)
#define SPHSTAB__E_CRITERION(s) ((s)->eb - 2 * (s)->p.dim * (s)->ea - 2 * (s)->ec)
#define SPHSTAB__E_ACCEL(s) ((s)->ea - 2 * (s)->ec)

/* An amplification matrix of order n in scene units, m, in the caller's
 * units in a: entry (i, j) carries 2^(e_i - e_j) with e the unit exponents
 * of the basis (dv: length/time, dx: length, -i drho: density).
 * SPHSTAB_EDOM if an entry is not finite or not representable. */
SPHSTAB_HIDDEN int sphstab__to_user(const sphstab_scene *s, const double *m, size_t n, double *a);

/* 1 if theta is finite and in [0, pi]. */
SPHSTAB_HIDDEN int sphstab__theta_ok(double theta);

#define SPHSTAB__PI 3.14159265358979323846
#define SPHSTAB__NAN ((double)NAN)

#endif
