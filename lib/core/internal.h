/* internal.h: the private types of lib/ and their constants, shared by every floor (no functions; not installed). */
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

/* The hot loops' pieces that must be inlined for their constant flags to
 * specialise them (the compiler's size heuristics would not always). */
#if defined(__GNUC__)
#define SPHSTAB__INLINE inline __attribute__((always_inline))
#define SPHSTAB__NOINLINE __attribute__((noinline))
#else
#define SPHSTAB__INLINE inline
#define SPHSTAB__NOINLINE
#endif

/* Unroll the next loop n times, completely where its count is a constant
 * up to n, even where the code grows, which -O2 alone does only where it
 * does not (GCC 8 and later; elsewhere nothing). */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 8
#define SPHSTAB__UNROLL(n) _Pragma(SPHSTAB__STR(GCC unroll n))
#define SPHSTAB__STR(x) #x
#else
#define SPHSTAB__UNROLL(n)
#endif

/* return f(args..., D) with D the constant 3, 2 or 1 that d is (1 for any
 * other value): an inlined f's loops over the dimension unrolled in each
 * case, the same operations in the same order, so the same bits. */
#define SPHSTAB__RETURN_BY_DIM(d, f, ...)                                                          \
  switch (d) {                                                                                     \
  case 3:                                                                                          \
    return f(__VA_ARGS__, 3);                                                                      \
  case 2:                                                                                          \
    return f(__VA_ARGS__, 2);                                                                      \
  default:                                                                                         \
    return f(__VA_ARGS__, 1);                                                                      \
  }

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
  kernel_fn fd[3]; /* f and f' only (out[2] untouched), the same bits as fn; NULL: use fn */
  int inl;         /* its f and f' inline in the integrator's pair loops (kernel/kernel.h's
                      SPHSTAB__INL_*); 0 (user and allocated kernels): through fn */
  int owned;       /* 1 if allocated: sphstab_kernel_free releases it (0 in the table) */
  /* The 1D round-off floors' samples (sphstab__kernel_floors): 1 + the j of
   * q = kappa j / 256 where |f'| and where |f''| are first largest among
   * the 256 samples, -1 when none is above 0; 0: not known (user kernels),
   * every sample is taken. */
  int floor_at[2];
  /* User-defined kernels only. */
  int user;
  double (*uf)(double q, void *data);
  double (*udf)(double q, void *data);
  double (*ud2f)(double q, void *data);
  void *udata;
  char *uname; /* allocated kernels: the copy of the name (and the description) */
};

/* Number of shells j >= 1 with j dx <= kappa h, or (size_t)-1 if more than
 * SPHSTAB__MAX_SHELLS.  The limit keeps every search bounded: planning the
 * grid costs O(n^2) (32 (n + 1) grid points of n shells) and a search
 * O(n) per refinement evaluation, seconds at the limit; it allows h/dx up
 * to 2048 for the cubic. */
#define SPHSTAB__MAX_SHELLS ((size_t)4096)

/* A neighbour at distance q h is on the support edge when q is kappa to
 * within SPHSTAB__EDGE_TOL relative: h and dx given as h = 2.5 dx in
 * floating point put the fifth shell at 5 dx / h = kappa (1 +- 1 ulp), and
 * the edge rule (half the inner limit, sphstab__shell_f) must not depend
 * on which way that rounds. */
#define SPHSTAB__EDGE_TOL (4.0 * 2.220446049250313e-16)

/* Which 1D shell sums to compute (analysis/shells.h; a scene's sums). */
#define SPHSTAB__SUM_KERN 1u
#define SPHSTAB__SUM_PRESS 2u
#define SPHSTAB__SUM_VISC 4u
#define SPHSTAB__SUM_ALL 7u
#define SPHSTAB__SUM_NOSCALE 8u /* skip the round-off scales kabs, pabs (left 0) */

/* The 1D shell sums at one theta (analysis/shells.c).  The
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
  double phi;   /* 1 - cos theta = 2 sin^2(theta / 2): the verdict's normalisation */
} sphstab__sums;

/* The neighbour table's plan (below). */
typedef struct sphstab__ndplan sphstab__ndplan;

/* The mode sources (analysis/source.h), by the geometry each evaluates:
 * the 1D shell recurrence, and the neighbour table of any lattice. */
enum { SPHSTAB__SOURCE_SHELLS, SPHSTAB__SOURCE_TABLE, SPHSTAB__SOURCE_COUNT };

/* The one search's answers (analysis/search.c): verdict, dt_max (scene
 * units; HUGE_VAL: no limit), the fastest mode and its rate (scene units). */
typedef struct {
  sphstab_verdict verdict;
  double dt_max;
  double theta[3];
  double rate;
} sphstab__result;

/* What a scene keeps between calls, under lock: the 1D search grid,
 * sums[i - 1] at theta_i = pi i / ngrid, i = 1..ngrid, filled on first use
 * (sphstab__grid_sums), and the last search's answers (have_res: res
 * holds them), which sphstab_stability and sphstab_max_growth_k share;
 * every function that changes what a search answers (plan/scene.c's
 * setters) clears have_res. */
typedef struct {
  pthread_mutex_t lock;
  int ready;
  int have_res;
  sphstab__result res;
  sphstab__sums sums[];
} sphstab__grid;

/* The elastic solid's coefficients (scene units, d x d row-major; plan/
 * solid.h): the tensor forms of aT, aq, aTA, aqA (m F0, m q, 2 m R0, m Rr),
 * the stress block's ns (m / rho^2 for Sigma t, DGE[c] = DG[E_c] for its
 * artificial-stress part t_AS), w = m / rho, G and S0 (d x d, of the
 * velocity gradient's rows P), the total prestress sigma0 and bounds of
 * the magnitudes (for the round-off rule). */
typedef struct {
  double aT[9], aq[9], aTA[9], aqA[9];
  double ns, w, G, S0[9], sig[9];
  double DGE[6][9];
  int dg;                                /* DGE is not all 0 (per-particle artificial stress) */
  double aTn, aqn, aTAn, aqAn, dgn, S0n; /* max row sums of |.| (dgn: of every DGE[c]'s
                                            row e together) */
} sphstab__solidc;

struct sphstab_scene {
  sphstab_params p; /* as given (kernel and lattice resolved) */
  /* The scene computes in units of length 2^ea, mass 2^eb and time 2^ec,
   * chosen so that dx, the mass and c / dx are of order one (scene.c); q
   * is p in those units.  Every evaluation works on q and the scaled
   * coefficients below, and converts its answer back (sphstab__unscale). */
  sphstab_params q;
  int ea, eb, ec;
  unsigned sums;  /* the 1D shell sums the scalars need (SPHSTAB__SUM_*; with ubk below) */
  double to_rate; /* 2^E_RATE as a double (0 when out of range): the rates' way out */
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
   * neighbour table's aTA = 2 m R0, aqA = m Rp, axn = eps_x m / rho. */
  int as_on, xsph_on, remedy;
  double R0, Rp, aKA, aPA, ax, aTA, aqA, axn;
  /* Formed with the scalars (plan/material.h's sphstab__material_store),
   * for the 1D shells' per-mode calls: the bounds of the round-off rule's
   * first test (analysis/shells.h's sphstab__shells_clean_bounds; with
   * sums, above: its sphstab__sums_what). */
  double ubk, ubp;
  /* The mode source that serves the scene (SPHSTAB__SOURCE_*, chosen by
   * the plan: analysis/source.h); force_table: the neighbour table even
   * in 1D (sphstab__scene_alloc_generic, for tests that hold it against
   * the shells).  The neighbour table's plan, and its scalars
   * M = aT T(k) + aq t(k) delta(k)^T, R = aR V(k) (aT = m F0, aq = m q,
   * aR = m alpha c h / rho). */
  int source, force_table;
  /* The elastic solid (plan/solid.h): solid = G > 0 or S0 != 0; ns the
   * components of its stress block (0 for a fluid). */
  int solid, ns;
  const struct sphstab__integrator_type *it; /* the integrator's row (scheme/integrators.h) */
  int threads; /* sphstab_scene_set_threads: 0 every core, else the number (1) */
  int lanes;   /* the vector path of the batch loops (core/cpu.h), chosen by the plan */
  sphstab__ndplan *nd;
  double aT, aq, aR;
  sphstab__solidc sd; /* solid only: its coefficients */
};

/* The material's coefficients of a scene (scene units): those of the
 * stress terms, then the remedies' (struct sphstab_scene says what each
 * is), and pb, the background pressure in scene units. */
typedef struct {
  double T, c, g, cT, aK, aP, aV, aT, aq, aR;
  double R0, Rp, aKA, aPA, ax, aTA, aqA, axn;
  double pb;
  double dsig;        /* d sigma / d rho of the EOS */
  sphstab__solidc sd; /* only when the scene is a solid */
} sphstab__coefs;

/* Threads: at most SPHSTAB__MAX_THREADS parts (core/parallel.c). */
#define SPHSTAB__MAX_THREADS 64

/* The largest order of an amplification matrix (3D, PEC, continuity
 * density, the elastic solid: 2 (3 + 3 + 1 + 6)), and of the state y of
 * the semi-discrete system (3 + 3 + 1 + 6). */
#define SPHSTAB__MAX_ORDER 26
#define SPHSTAB__MAX_NY 13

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

#define SPHSTAB__PI 3.14159265358979323846
#define SPHSTAB__NAN ((double)NAN)

/* The neighbour table's plan and sums (plan/table.c, analysis/neighbours.c): in
 * the scene's units with theta = k dx; packed symmetric 3x3 matrices store
 * xx, xy, xz, yy, yz, zz (fewer dimensions use the leading entries of the
 * same layout). */
/* One entry of the neighbour table: first what a mode's sums read
 * (analysis/neighbours.c), together. */
typedef struct {
  double G[3];      /* W' x_j / |x_j| */
  double H[6];      /* W'' xh xh^T + (W' / r) (I - xh xh^T), xh = x_j / |x_j| */
  double V[6];      /* (W' / r) x_j x_j^T / (r^2 + epsilon h^2) */
  double habs;      /* |W''| + (|W'| / r in 2D/3D), each with the kernel's floor */
  double gabs;      /* |W'| with the floor */
  double hn[3];     /* |n_a| habs, x_ja = n_a step_a on the lattice's Cartesian grid */
  int oa, ob;       /* e^{i k.x_j / 2} is the product of two factors of a mode's factor
                       table (analysis/phases.h), their sines at these doubles of it */
  double e[3];      /* x_j / dx */
  double r;         /* |x_j| */
  double w, w1, w2; /* W, W', W'' at |x_j| (half the inner limits on the edge) */
  double na[3];     /* |n_a| */
  int n[3];         /* n_a: the offset on the grid (kernel/lattice.h's step) */
} sphstab__nb;

/* The artificial stress's entry of a neighbour (planned only with AS on):
 * the kernel W_AS = W^{n+1} / ((n + 1) W(dp)^n) in place of W, W_AS' =
 * f^n W', W_AS'' = f^n W'' + n f^{n-1} W'^2 / W(dp), f = W / W(dp). */
typedef struct {
  double G[3];  /* W_AS' x_j / |x_j| */
  double H[6];  /* W_AS'' xh xh^T + (W_AS' / r) (I - xh xh^T) */
  double habs;  /* round-off scale of H, as sphstab__nb's */
  double gabs;  /* of G */
} sphstab__nbas;

/* The lattice sums at one wave vector (full-lattice sums from the half
 * table: every term is even in x_j). */
typedef struct {
  double t[3];  /* sum sin(k.x_j) G_j */
  double T[6];  /* sum (1 - cos k.x_j) H_j */
  double V[6];  /* sum (cos k.x_j - 1) V_j */
  double kabs;  /* sum (1 - cos k.x_j) habs_j: round-off scale of T */
  double tabs;  /* sum |sin k.x_j| gabs_j: round-off scale of t */
  double kerr;  /* the error of T from the rounding of the phases k.x_j */
  double terr;  /* the error of t from the same: where sin k.x_j should vanish, t is this noise */
  double phi;   /* mean of 1 - cos k.x over the first shell: > 0 off the reciprocal lattice */
  double sx;    /* sin(theta_x) (the neighbour-volume density of the chain) */
  double sxerr; /* its error from the rounding of theta_x */
} sphstab__ksums;

/* The remedy sums at one wave vector (planned only with a remedy on). */
typedef struct {
  double tA[3];  /* sum sin(k.x_j) G_AS_j */
  double TA[6];  /* sum (1 - cos k.x_j) H_AS_j */
  double kabsA, tabsA, kerrA, terrA; /* their round-off scales and phase errors */
  double xs;     /* sum (1 - cos k.x_j) W_j over the lattice (XSPH), >= 0 */
} sphstab__kxsums;

/* A mode, as every mode source fills it (analysis/source.h) and the
 * integrators read it (scheme/integrators.h): S (= M) and R, M's
 * eigen-decomposition and the path.  The acceleration is -R v + K u + N w
 * (w = -i drho, continuity) or -R v + Ms u, the drift chi v, the density
 * rate p.v (p = m t); M is the S that decides (M = chi Ms, or chi K + N p^T
 * with continuity), the matrix of the semi-discrete system
 * u'' = -R u' + M u.  In 1D (d = 1) the mode is always commuting, with the
 * one modal pair (r, s). */
typedef struct {
  int d;
  int continuity;      /* continuity density: the state carries w = -i drho */
  double M[9], R[9];   /* row-major d x d */
  double t[3];         /* t(k), for the continuity matrix */
  double p[3];         /* the density rate per velocity, w' = p.v (m t) */
  double tol;          /* round-off bound of M's eigenvalues */
  double ktol;         /* that of chi K's alone (the kernel terms: the criterion's) */
  double phi;          /* the verdict's normalisation: the mean of 1 - cos k.x over the first shell */
  double lam[3];       /* M's eigenvalues, ascending (real parts on the general path) */
  double lim[3];       /* their imaginary parts (0 unless general) */
  double Q[9];         /* and eigenvectors (columns; not formed in 2D/3D where R = 0,
                          since only R's rotation reads them) */
  double m[3], r[3];   /* modal values on the commuting path (m cleaned) */
  double e[3];         /* the modal values the eigenvalues take: M's as formed, 0 only where the
                          eigen-decomposition's noise (8 d eps |M|) is all that separates them
                          from 0 (a zero mode's double root 1 is exact; in 1D s as it is) */
  double K[9];         /* the kernel terms (aT T + aTA T_AS) alone (continuity's) */
  double Ms[9];        /* the acceleration per u of the summation scheme, K + N delta^T */
  double N[3];         /* the acceleration per w (aq t + aqA t_AS) */
  double chi;          /* the XSPH drift factor */
  double Mc[9];        /* M with its eigenvalues within tol set to 0, in the basis of Rc */
  double Rc[9];        /* R in that basis: Q^T R Q where M was cleaned (then Mc is
                          diag(m), its zeros exact, so that a cleaned mode's root 0
                          is exact, not the QR's noise divided by the damping), else R;
                          on the general path with R = 0, Mc is the real normal form of
                          M's cleaned eigenvalues (analysis/decompose.c) and Rc 0 */
  int commuting;       /* 1: M and R diagonalise together (R = 0 or a symmetry line) */
  int general;         /* 1: M is not symmetric (per-particle AS in 2D/3D, a deviatoric prestress) */
  /* The elastic solid (ns = 0 for a fluid): the state carries Sigma = -i dS,
   * ns components (1D xx; 2D xx, yy, xy; 3D xx, yy, zz, xy, xz, yz); the
   * acceleration gains Ns Sigma (d x ns, row-major) and dSigma/dt = P v
   * (ns x d); M includes Ns P (the effective stiffness). */
  int ns;
  double Ns[18], P[18];
  /* The semi-discrete roots omega of the general path as
   * sphstab__semi_omegas gives them, kept by the search's visit for PEC
   * and EPEC, whose verdict, dt limit, rate and Jury indicator all read
   * them: nomega = 2 d when they are held, else 0 (the same values
   * either way; read only where general is 1). */
  int nomega;
  double omega_re[6], omega_im[6];
} sphstab__mode;

/* One direction n of the long-wave scan and what its limit takes from
 * the geometry alone (analysis/longwave.c): the long-wave T(n), t(n), the
 * scales n^T K n, sum_j 2 |n.e_j| gabs_j and n^T P n, and the same of
 * the artificial stress's tensors (0 without it). */
typedef struct {
  double n[3], T[9], t[3], kabs, tabs, phi;
  double TA[9], tA[3], kabsA, tabsA;
} sphstab__lwdir;

/* One entry of the plan's cache of sums (zonegrid.c): its wave vector, 0 for
 * an empty slot, 1 with the sums but V, 2 with V, and the sums. */
typedef struct {
  double k[3];
  int state;
  sphstab__ksums u;
  sphstab__kxsums x;
} sphstab__kcentry;

struct sphstab__ndplan {
  int d;
  size_t nnb;              /* entries of the half table */
  sphstab__nb *nb;
  size_t nfirst;           /* first shell of the lattice (half): for phi */
  double first[6][3];
  int firstn[6][3];        /* its grid coordinates n and factors, as sphstab__nb's */
  int firsto[6][2];
  /* The factorised phases (analysis/phases.h): the steps of the lattice's
   * Cartesian grid as rows diag(step) (/ dx); the largest |n_a| over the
   * table and the first shell (at least 1); where the run of factors
   * n = -nmax_a .. nmax_a of axis a starts in a mode's factor table, where
   * its unit factor (1D) and its
   * products of the first two axes' factors (3D) start, and the table's
   * length; whether the factor table is used (zlen <= SPHSTAB__ND_MAX_Z:
   * always in 2D and 3D, whose kappa h / dx is capped; otherwise, on a
   * long chain, each entry's phase is formed on its own); and
   * sum_j |n_ja| gabs_j over the entries and over their AS entries (the
   * phases' error in t, formed in O(d) a mode). */
  double prim[3][3];
  int nmax[3], zbase[3], zunit, zpair;
  size_t zlen;
  int factored;
  double ngabs[3], ngabsA[3];
  double w0, wsum;         /* W(0) and W(0) + sum over the lattice of W */
  double floor1, floor2;   /* the kernel's largest |W'|, |W''| on the support */
  double recip[3][3];      /* reciprocal basis (units of 1/dx) */
  size_t nhalf;            /* half-reciprocal points K (2K in the reciprocal lattice, K != 0) */
  double half[7][3];
  /* Long-wave tensors: as theta -> 0 along n, T ~ sum_cd A[.][c][d] n_c n_d theta^2,
   * t ~ B n theta, and the scales kabs ~ sum_cd KA[c][d] n_c n_d theta^2,
   * tabs ~ sum_j |n.e_j| gabs_j theta (from the table), phi ~ n^T P n theta^2. */
  double A[6][3][3], B[3][3], KA[3][3], P[3][3];
  /* The zone grid: points of the irreducible wedge inside the Brillouin
   * zone on a Cartesian grid of spacing hk, indexed in a box.  Only the
   * searches need it, so it is planned on first use, under lock (a const
   * scene may be searched from several threads at once). */
  pthread_mutex_t lock;
  int zone_ready; /* written under lock; read under lock */
  int zone_status;
  int zone_plans; /* zone grids planned (0 or 1; under lock): tests read it */
  int zone_visc;  /* 1 once zsums hold V (a viscous scene searched; under lock) */
  /* The plan is read-only once planned (the zone grid a cache of it), so
   * the scenes of one geometry may share it (plan/scene.h,
   * sphstab__scene_alloc_shared): refs counts them, under ref_lock (not
   * lock, which a zone grid's plan holds for up to seconds), and the last
   * one frees it. */
  pthread_mutex_t ref_lock;
  int refs;
  double R;       /* kappa h / dx */
  double hk;
  size_t box[3];           /* points per axis of the box */
  long *index;             /* box cell -> zone point, or -1 */
  size_t nzone;
  double (*zk)[3];
  int32_t *znb;            /* per zone point, its neighbours' indices (-a, +a per axis; -1: none) */
  sphstab__ksums *zsums;
  sphstab__kxsums *zxsums; /* the remedy sums of the zone points (NULL without a remedy) */
  /* The artificial stress: the table's AS entries and long-wave tensors
   * (NULL and 0 without it). */
  sphstab__nbas *nba;
  double AA[6][3][3], BA[3][3], KAA[3][3];
  /* The long-wave scan's directions and their geometry (analysis/longwave.c),
   * planned with the zone grid; NULL before, or when there was no room. */
  size_t nlw;
  sphstab__lwdir *lw;
  /* The sums at the off-grid wave vectors the searches' compass steps
   * have evaluated (analysis/zonegrid.c), for the other scenes of the
   * geometry (a map's strain rows, whose steps often repeat): sets of
   * a few entries on the bits of k, under kc_lock, a full set's way
   * replaced as kc_n (the count of insertions) names it; NULL before the
   * zone grid, or without room. */
  pthread_mutex_t kc_lock;
  size_t kc_n;
  sphstab__kcentry *kc;
};

/* The largest number of entries of the half neighbour table, and of zone
 * points, that a scene plans: they bound the cost of every evaluation
 * (O(table)) and of a search (O(zone points x table) to plan the grid). */
#define SPHSTAB__ND_MAX_NB 32768
#define SPHSTAB__ND_MAX_ZONE 65536
/* The longest factor table of a mode's phases (analysis/phases.h), on the
 * stack of every evaluation: sum_a (2 nmax_a + 1) + 1 at the caps of
 * kappa h / dx (64 in 2D, 12 in 3D), with the (2 nmax_0 + 1)
 * (2 nmax_1 + 1) pair products in 3D, is what tests/test_phases.c
 * checks fits. */
#define SPHSTAB__ND_MAX_Z 2048

#endif
