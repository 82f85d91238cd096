/* nd.h: the generic path of the analysis, for every dimension: neighbour table, lattice sums, modes, zone search (not installed). */
#ifndef SPHSTAB_ND_H
#define SPHSTAB_ND_H

#include <pthread.h>

#include "internal.h"

/*
 * The generic path serves every scene of dim 2 and 3 (and a 1D scene when
 * asked, so that tests can hold it against the 1D fast path).  Data flow:
 *
 *   nd_plan.c    the neighbour table: half of the lattice vectors x_j within
 *                the support (one of each pair +-x_j) with W, W', W'', the
 *                gradient G_j, the Hessian H_j and the viscous factor V_j;
 *                the uniform density, the long-wave tensors, the
 *                half-reciprocal points of the criterion and the zone grid
 *                with its lattice sums;
 *   nd_linear.c  the lattice sums t(k), T(k), V(k) at a wave vector, and
 *                from them S = M and R of a mode (with the eigen-decomposition
 *                of M and the test of whether R commutes with it);
 *   nd_modes.c   from a mode: the amplification matrix, its eigenvalues, the
 *                growth rates, the dt limit and the Jury indicator;
 *   nd_zone.c    the searches over the Brillouin zone (verdict, dt_max, the
 *                fastest mode) and the criterion.
 *
 * Everything is in the scene's units (scene.c) with theta = k dx; packed
 * symmetric 3x3 matrices store xx, xy, xz, yy, yz, zz (fewer dimensions use
 * the leading entries of the same layout).
 */

/* One entry of the neighbour table. */
typedef struct {
  double e[3];      /* x_j / dx */
  double r;         /* |x_j| */
  double w, w1, w2; /* W, W', W'' at |x_j| (half the inner limits on the edge) */
  double G[3];      /* W' x_j / |x_j| */
  double H[6];      /* W'' xh xh^T + (W' / r) (I - xh xh^T), xh = x_j / |x_j| */
  double V[6];      /* (W' / r) x_j x_j^T / (r^2 + epsilon h^2) */
  double habs;      /* |W''| + (|W'| / r in 2D/3D), each with the kernel's floor */
  double gabs;      /* |W'| with the floor */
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

/* A mode: S (= M) and R, M's eigen-decomposition and the path.  The
 * acceleration is -R v + K u + N w (w = -i drho, continuity) or
 * -R v + Ms u, the drift chi v, the density rate m t.v; M is the S that
 * decides (M = chi Ms, or chi K + m N t^T with continuity), the matrix of
 * the semi-discrete system u'' = -R u' + M u. */
typedef struct {
  int d;
  double M[9], R[9];   /* row-major d x d */
  double t[3];         /* t(k), for the continuity matrix */
  double tol;          /* round-off bound of M's eigenvalues */
  double lam[3];       /* M's eigenvalues, ascending (real parts on the general path) */
  double lim[3];       /* their imaginary parts (0 unless general) */
  double Q[9];         /* and eigenvectors (columns) */
  double m[3], r[3];   /* modal values on the commuting path (m cleaned) */
  double K[9];         /* the kernel terms (aT T + aTA T_AS) alone (continuity's) */
  double Ms[9];        /* the acceleration per u of the summation scheme, K + N delta^T */
  double N[3];         /* the acceleration per w (aq t + aqA t_AS) */
  double chi;          /* the XSPH drift factor */
  double Mc[9];        /* M with its eigenvalues within tol set to 0, in the basis of Rc */
  double Rc[9];        /* R in that basis: Q^T R Q where M was cleaned (then Mc is
                          diag(m), its zeros exact, so that a cleaned mode's root 0
                          is exact, not dgeev's noise divided by the damping), else R */
  int commuting;       /* 1: M and R diagonalise together (R = 0 or a symmetry line) */
  int general;         /* 1: M is not symmetric (per-particle AS in 2D/3D) */
} sphstab__mode;

struct sphstab__ndplan {
  int d;
  size_t nnb;              /* entries of the half table */
  sphstab__nb *nb;
  size_t nfirst;           /* first shell of the lattice (half): for phi */
  double first[6][3];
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
  double R;       /* kappa h / dx */
  double hk;
  size_t box[3];           /* points per axis of the box */
  long *index;             /* box cell -> zone point, or -1 */
  size_t nzone;
  double (*zk)[3];
  sphstab__ksums *zsums;
  sphstab__kxsums *zxsums; /* the remedy sums of the zone points (NULL without a remedy) */
  /* The artificial stress: the table's AS entries and long-wave tensors
   * (NULL and 0 without it). */
  sphstab__nbas *nba;
  double AA[6][3][3], BA[3][3], KAA[3][3];
};

/* Plan the generic geometry of s for the scene-unit parameters q (lattice,
 * kernel, dx, h, epsilon, density); SPHSTAB_OK, ENOMEM or EDOM. */
SPHSTAB_HIDDEN int sphstab__nd_plan(sphstab_scene *s, const sphstab_params *q);
SPHSTAB_HIDDEN void sphstab__nd_free(sphstab__ndplan *nd);
/* The zone grid of s, planned on the first call (thread-safe); its status. */
SPHSTAB_HIDDEN int sphstab__nd_zone(const sphstab_scene *s);

/* Lattice sums at theta (d components), with the remedy sums in *x when
 * the scene plans a remedy (x may be NULL otherwise). */
SPHSTAB_HIDDEN void sphstab__ksums_eval(const sphstab_scene *s, const double *theta,
                                        sphstab__ksums *out, sphstab__kxsums *x);
/* The mode of sums u (and x: the remedy sums, ignored without a remedy);
 * SPHSTAB_EDOM if M or R is not finite. */
SPHSTAB_HIDDEN int sphstab__mode_at(const sphstab_scene *s, const sphstab__ksums *u,
                                    const sphstab__kxsums *x, sphstab__mode *md);
/* The same at theta. */
SPHSTAB_HIDDEN int sphstab__mode_theta(const sphstab_scene *s, const double *theta,
                                       sphstab__mode *md);

/* Of a mode (scene units; the round-off rule applied, continuity's
 * neutral root included): ln|lambda_max| / dt; the semi-discrete rate; the
 * largest stable dt (HUGE_VAL: no limit; 0: s > 0); the Jury indicator
 * lambda_min(4 I - 2 dt R + dt^2 M) (negative: a root below -1).  The rate
 * functions return SPHSTAB_OK or ENOCONV (LAPACK). */
SPHSTAB_HIDDEN int sphstab__mode_rate(const sphstab_scene *s, const sphstab__mode *md,
                                      double *rate);
SPHSTAB_HIDDEN int sphstab__mode_semi(const sphstab_scene *s, const sphstab__mode *md,
                                      double *rate);
SPHSTAB_HIDDEN int sphstab__mode_dtlimit(const sphstab_scene *s, const sphstab__mode *md,
                                         double *dt);
SPHSTAB_HIDDEN double sphstab__mode_jury(const sphstab_scene *s, const sphstab__mode *md);
/* The eigenvalues of the amplification matrix, sorted, with M's
 * eigenvalues within their round-off bound taken as 0 (a zero mode has the
 * double root 1 exactly, not 1 +- i sqrt(eps)); *n = order. */
SPHSTAB_HIDDEN int sphstab__mode_eigenvalues(const sphstab_scene *s, const sphstab__mode *md,
                                             double *re, double *im, size_t *n);
/* The amplification matrix in scene units, row-major; *n = order. */
SPHSTAB_HIDDEN void sphstab__mode_matrix(const sphstab_scene *s, const sphstab__mode *md,
                                         double *a, size_t *n);

/* Eigenvalues (ascending) and eigenvectors (columns of Q) of the symmetric
 * n x n matrix a (row-major, n <= 3) by cyclic Jacobi rotations. */
SPHSTAB_HIDDEN void sphstab__symeig(int n, const double *a, double *w, double *Q);

/* The searches and the criterion of the generic path. */
typedef struct {
  sphstab_verdict verdict;
  double dt_max;     /* scene units; HUGE_VAL: no limit */
  double theta[3];   /* fastest mode */
  double rate;       /* its rate (scene units) */
} sphstab__zone_result;
SPHSTAB_HIDDEN int sphstab__zone_search(const sphstab_scene *s, sphstab__zone_result *res);
/* The criterion (scene units) and the round-off bound of its value (NULL:
 * not wanted). */
SPHSTAB_HIDDEN int sphstab__nd_criterion(const sphstab_scene *s, double *value, double *bound);
/* The largest eigenvalue of the mode's M as the verdict reads it: M's
 * largest real eigenvalue; on the general path (M not symmetric) an
 * eigenvalue pair off the real axis (beyond the round-off bound) is an
 * oscillation that grows without viscosity, and counts as |Im mu| > 0
 * without viscosity, and as the square of the mode's semi-discrete rate
 * with it when that rate is positive (the flutter of per-particle
 * artificial stress, docs/theory.md). */
SPHSTAB_HIDDEN double sphstab__mode_lmax(const sphstab_scene *s, const sphstab__mode *md);
/* The verdict of the one mode theta by the round-off rule, and its dt limit
 * (scene units). */
SPHSTAB_HIDDEN int sphstab__mode_verdict(const sphstab_scene *s, const double *theta,
                                         sphstab_verdict *v, double *dt);

/* Index of (a, b) in a packed symmetric 3x3 matrix. */
static inline int sphstab__pk(int a, int b)
{
  static const int idx[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
  return idx[a][b];
}

/* The largest number of entries of the half neighbour table, and of zone
 * points, that a scene plans: they bound the cost of every evaluation
 * (O(table)) and of a search (O(zone points x table) to plan the grid). */
#define SPHSTAB__ND_MAX_NB 32768
#define SPHSTAB__ND_MAX_ZONE 65536

#endif
