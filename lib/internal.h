/* internal.h: private types and helpers shared by the files of lib/ (not installed). */
#ifndef SPHSTAB_INTERNAL_H
#define SPHSTAB_INTERNAL_H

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

struct sphstab_scene {
  sphstab_params p; /* as given (kernel and lattice resolved) */
  /* The scene computes in units of length 2^ea, mass 2^eb and time 2^ec,
   * chosen so that dx, the mass and c / dx are of order one (scene.c); q
   * is p in those units.  Every evaluation works on q and the scaled
   * coefficients below, and converts its answer back (sphstab__unscale). */
  sphstab_params q;
  int ea, eb, ec;
  const sphstab_kernel *k;
  /* Geometry: depends on kernel, dx, h, mass, epsilon and the estimator. */
  size_t n;      /* shells */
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
  sphstab__sums *grid;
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
  sphstab__ndplan *nd;
  double aT, aq, aR;
};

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
/* Sums at theta in (0, pi) for scene s (O(n); no allocation); the sums not
 * asked for are set to 0. */
SPHSTAB_HIDDEN void sphstab__sums_eval(const sphstab_scene *s, double theta, unsigned what,
                                       sphstab__sums *out);
/* The sums the scalar layer of s needs at theta in [0, pi]; theta = 0 and
 * theta = pi are served from the plan. */
SPHSTAB_HIDDEN void sphstab__sums_at(const sphstab_scene *s, double theta, sphstab__sums *out);
/* r and s from sums. */
SPHSTAB_HIDDEN void sphstab__rs_from_sums(const sphstab_scene *s, const sphstab__sums *u,
                                          double *r, double *sv);
/* The mode of sums u (1D fast path): r, s, its scale and the matrix inputs. */
SPHSTAB_HIDDEN void sphstab__mode1_from_sums(const sphstab_scene *s, const sphstab__sums *u,
                                             sphstab__mode1 *m);
/* Round-off scale of s from sums. */
SPHSTAB_HIDDEN double sphstab__s_scale(const sphstab_scene *s, const sphstab__sums *u);
/* s with the round-off rule applied: 0 when |s| is at most
 * sphstab__zero_tol(n) times its scale (a neutral mode), else s.  Every
 * growth rate, dt limit and verdict is decided on this value. */
SPHSTAB_HIDDEN double sphstab__s_clean(const sphstab_scene *s, const sphstab__sums *u, double sv);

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
/* The largest order of an amplification matrix (3D, PEC, continuity). */
#define SPHSTAB__MAX_ORDER 14

/* The answer x, in scene units, times 2^e (the power of the unit it
 * carries): SPHSTAB_OK with the result in *out when it is 0 or a normal
 * double, SPHSTAB_EDOM when it over- or underflows (not representable). */
SPHSTAB_HIDDEN int sphstab__unscale(double x, int e, double *out);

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

/* 1 if x is finite (x - x is NaN for NaN and infinities). */
static inline int sphstab__finite(double x) { return x - x == 0.0; }
/* 1 if theta is finite and in [0, pi]. */
SPHSTAB_HIDDEN int sphstab__theta_ok(double theta);

#define SPHSTAB__PI 3.14159265358979323846
#define SPHSTAB__NAN ((double)NAN)

#endif
