/* general.c: what the integrator rows share: the state's order and basis, the mode's system matrix F, the companion matrices and crossings of the general path, and the members of an integrator that is a polynomial in dt F. */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <string.h>

#include "core/eig.h"
#include "core/num.h"
#include "core/qep.h"
#include "core/roots.h"
#include "scheme/integrators.h"

/*
 * The general path (integrators.h) works on a mode whose M and R do not
 * diagonalise together, with the d x d matrices Mc and Rc of the mode
 * (M cleaned by the round-off rule in its eigenbasis, and R in the same
 * basis: core/internal.h).
 *
 * Roots.  Each row writes its roots as those of a matrix polynomial
 * P(nu) = sum_j nu^j P_j in a variable that vanishes with the mode: the
 * leapfrog and KDK in nu = (lambda - 1) / dt, PEC in the semi-discrete
 * omega, so that the double root lambda = 1 of long waves and small dt is
 * never formed.  Its companion pencil, of order deg d, is solved with its
 * right eigenvectors by the library's small QR when P is monic
 * (core/hqr.c: balancing, Hessenberg form, Francis double shifts) and by
 * LAPACK's dggev for KDK's leading dt I (core/eig.c says why).  Both are
 * backward stable, which is an absolute error of about eps |pencil| in
 * each root: at long waves (M and R ~ |k|^2, nu ~ |k|) the damping
 * Re nu ~ |k|^2 would be lost below |k| ~ 1e-8, and a rate near 0 would
 * take the sign of the noise.
 * So each root is refined by the pair of its eigenvector x,
 * r = x^H Rc x / x^H x, s = x^H Mc x / x^H x: P(nu) x = 0 gives
 * x^H P(nu) x = 0, which is the scalar scheme of the pair (r, s) (the
 * coefficients are combinations of I, Rc and Mc), so nu is exactly one of
 * the pair's roots, and the row's closed forms give those in every regime
 * of dt with the 1D path's accuracy (core/roots.h, kdk.c, pec.c): for
 * symmetric Rc >= 0, Mc <= 0, r >= 0 and s <= 0, so the sign of a rate is
 * that of the scheme, and a rate is 0 only where the pair's is (s = 0, or
 * r = 0 with an oscillation).  An error of eps in x moves r and s by eps
 * of their scales, not of the pencil's.  Where Mc is not symmetric (per-
 * particle artificial stress in 2D/3D, a solid's prestress) s is complex;
 * its imaginary part (from Mc's antisymmetric part) within the round-off
 * bound tol of M's eigenvalues counts as 0, and so does its real part
 * (Mc is not cleaned in an eigenbasis there), and beyond it the root is
 * the solver's (such a mode
 * is not a long wave: there Mc is symmetric to O(|k|^4)).  The root of the
 * pair is the one nearest the solver's in ln|lambda| / dt and arg(lambda) / dt
 * (both O(|nu|) and formed without cancellation at any dt).  Where dt^2
 * |Mc| or dt |Rc| exceeds 2^900 the pencil would overflow; there every
 * growing root is of order dt^2 Mc - hr dt Rc (relative corrections below
 * 2^-900), whose eigenvalues are formed in scaled units (general_huge).
 *
 * The dt limit: the leapfrog and KDK lose stability where a root crosses
 * -1, where 4 I - cross dt R + dt^2 M becomes singular (for symmetric
 * R >= 0, M <= 0 the scheme is stable exactly while that matrix is
 * positive semi-definite, by the discrete energy): the dt limit is 1 / mu
 * for the largest real mu of det(4 mu^2 I - cross mu R + M) = 0, from a
 * companion.  For symmetric R >= 0, M <= 0 every such mu is real (the
 * quadratic x^H (...) x has the discriminant cross^2 r^2 - 16 s >= 0), so
 * the imaginary parts the solver gives a double root are dropped; otherwise a
 * mu counts as real within 1e-6 of its modulus, and, with no energy to
 * rule it out, a complex pair can leave the circle off -1: the limit is
 * also at most the smallest dt at which two roots meet on the circle
 * (crossing.c), and the Jury indicator is that of the limit.
 */

size_t sphstab__scheme_order(const sphstab__integrator_type *it, size_t d, int continuity,
                             size_t ns)
{
  return it->copies * (2 * d + (continuity ? 1 : 0) + ns) + it->accel * d;
}

int sphstab__scheme_basis(const sphstab__integrator_type *it, size_t d, int continuity, size_t ns,
                          size_t i)
{
  size_t c = continuity ? 1 : 0, ny = 2 * d + c + ns;
  if (i >= it->copies * ny)
    return SPHSTAB__BASIS_ACCELERATION;
  i %= ny;
  if (i < d)
    return SPHSTAB__BASIS_VELOCITY;
  if (i < 2 * d)
    return SPHSTAB__BASIS_POSITION;
  return i < 2 * d + c ? SPHSTAB__BASIS_DENSITY : SPHSTAB__BASIS_STRESS;
}

void sphstab__mode_F(const sphstab__mode *md, double *F, size_t *ny)
{
  size_t d = (size_t)md->d, c = md->continuity ? 1 : 0, ns = (size_t)md->ns, n = 2 * d + c + ns;
  size_t i, j;
  const double *Kx = md->continuity ? md->K : md->Ms;
  /* F = [[-R, Kx, N, Ns], [chi I, 0, 0, 0], [p^T, 0, 0, 0], [P, 0, 0, 0]]
   * (n x n). */
  memset(F, 0, n * n * sizeof *F);
  for (i = 0; i < d; i++)
    for (j = 0; j < ns; j++) {
      F[i * n + 2 * d + c + j] = md->Ns[i * ns + j];
      F[(2 * d + c + j) * n + i] = md->P[j * d + i];
    }
  for (i = 0; i < d; i++) {
    for (j = 0; j < d; j++) {
      F[i * n + j] = -md->R[i * d + j];
      F[i * n + d + j] = Kx[i * d + j];
    }
    if (md->continuity) {
      F[i * n + 2 * d] = md->N[i];
      F[2 * d * n + i] = md->p[i];
    }
    F[(d + i) * n + i] = md->chi;
  }
  *ny = n;
}

void sphstab__mode_F2(const sphstab__mode *md, double *F, double *F2, size_t *ny)
{
  size_t n, i, j, k;
  sphstab__mode_F(md, F, &n);
  for (i = 0; i < n; i++)
    for (j = 0; j < n; j++) {
      double sum = 0.0;
      for (k = 0; k < n; k++)
        sum += F[i * n + k] * F[k * n + j];
      F2[i * n + j] = sum;
    }
  *ny = n;
}

double sphstab__newton_down(void (*fdf)(double kappa, double y, double *f, double *df),
                            double kappa, double y)
{
  int it;
  for (it = 0; it < 200; it++) {
    double f, df, yn;
    fdf(kappa, y, &f, &df);
    if (!(f > 0.0) || !(df > 0.0))
      break;
    yn = y - f / df;
    if (!(yn < y))
      break;
    y = yn;
  }
  return y;
}

double sphstab__roots_rate(const sphstab__integrator_type *it, double r, double sv, double dt)
{
  double re[4], im[4], rate;
  it->roots(it, r, sv, dt, re, im, &rate, NULL);
  return rate;
}

/* The companion pencil of P (deg blocks of d, column-major of order
 * n = deg d): a = [[0, I, 0], [0, 0, I], [-P_0, -P_1, -P_2]] (deg 3),
 * b = diag(I, I, lead I); b is left out (NULL) when lead is 1. */
static void pencil(int d, int deg, const double *P, double lead, double *a, double *b)
{
  int n = deg * d, i, j, k;
  memset(a, 0, (size_t)(n * n) * sizeof *a);
  for (i = 0; i < (deg - 1) * d; i++)
    a[i + (i + d) * n] = 1.0;
  for (k = 0; k < deg; k++)
    for (i = 0; i < d; i++)
      for (j = 0; j < d; j++)
        a[((deg - 1) * d + i) + (k * d + j) * n] = -P[k * d * d + i * d + j];
  if (b != NULL) {
    memset(b, 0, (size_t)(n * n) * sizeof *b);
    for (i = 0; i < n; i++)
      b[i + i * n] = i < (deg - 1) * d ? 1.0 : lead;
  }
}

/* A root of
 * the mode's matrix polynomial P(nu) = sum_j nu^j P_j (the row's form of
 * its roots: lambda = 1 + dt nu for the leapfrog and KDK, the
 * semi-discrete omega for PEC) with the pair of its eigenvector x,
 * r = x^H Rc x / x^H x and s = Re x^H Mc x / x^H x: where Mc is symmetric
 * along x (exact), x^H P(nu) x = 0 is the scalar scheme of the pair
 * (r, s), so the root is one of the pair's, which the row's closed forms
 * give without cancellation at every dt (the method above). */
typedef struct {
  double re, im; /* the root, from the eigensolver */
  double r, s;   /* its pair (near roots only) */
  int near;      /* 1: within the solver's error of the unit circle (rate 0), so refined */
  int exact;     /* 1: the root is a root of the pair (r, s) */
  int mirror;    /* 1: the conjugate of the root before it (take that one's, conjugated) */
  double ln;     /* its ln|lambda| / dt, once general_root has formed it */
} groot;

/* x^T A y of the d x d row-major A. */
static double form(int d, const double *A, const double *x, const double *y)
{
  double sum = 0.0;
  int i, j;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      sum += x[i] * A[i * d + j] * y[j];
  return sum;
}

/* The pair of the eigenvector xr + i xi (d components) of root g. */
static void rayleigh(const sphstab__mode *md, const double *xr, const double *xi, groot *g)
{
  int d = md->d, i;
  double a = 0.0, sim;
  for (i = 0; i < d; i++)
    a += xr[i] * xr[i] + xi[i] * xi[i];
  g->exact = a > 0.0;
  if (!g->exact)
    return;
  g->r = (form(d, md->Rc, xr, xr) + form(d, md->Rc, xi, xi)) / a;
  g->s = (form(d, md->Mc, xr, xr) + form(d, md->Mc, xi, xi)) / a;
  /* Im x^H Mc x: Mc's antisymmetric part along x (0 when Mc is symmetric). */
  sim = (form(d, md->Mc, xr, xi) - form(d, md->Mc, xi, xr)) / a;
  g->exact =
      sphstab__finite(g->r) && sphstab__finite(g->s) && (!md->general || fabs(sim) <= md->tol);
  /* A non-symmetric Mc is not cleaned in an eigenbasis where R != 0
   * (analysis/decompose.c), so s within the same bound is 0 here. */
  if (md->general && fabs(g->s) <= md->tol)
    g->s = 0.0;
}

/* ln|1 + dt nu| / dt (dt > 0: nu form) or Re omega (dt = 0): what a
 * root's rate is made of. */
static double root_ln(double nr, double ni, double dt);

/* The roots of the pencil (phase 1: values, and 1 when a root is near the
 * unit circle; phase 2: with vectors, and the pairs of the near roots).  A
 * matrix (lead 1) takes both phases in one call: its QR's eigenvalues are
 * the same bits with or without vectors (hqr.c), so its vectors come from
 * the same Schur form, and phase 1 never returns 1 for it. */
static int poly_pass(const sphstab__mode *md, int deg, const double *P, double lead, double dt,
                     int vectors, groot *out)
{
  double a[SPHSTAB__EIGVEC_MAX * SPHSTAB__EIGVEC_MAX], b[SPHSTAB__EIGVEC_MAX * SPHSTAB__EIGVEC_MAX];
  double v[SPHSTAB__EIGVEC_MAX * SPHSTAB__EIGVEC_MAX], wr[SPHSTAB__EIGVEC_MAX],
      wi[SPHSTAB__EIGVEC_MAX], be[SPHSTAB__EIGVEC_MAX], na, nb, eps;
  double Q[4 * 9], mm = 0.0, rm = 0.0;
  sphstab__hqr_work w;
  int d = md->d, n = deg * d, j, st, near = 0, e = 0, f, k;
  double *bp;
  /* nu = 2^e xi with 2^e above the largest root's scale, sqrt|Mc| + |Rc|
   * + dt |Mc| (KDK's roots near lambda = 0, nu ~ -1 / dt, left out), and
   * the polynomial divided by 2^f, its largest coefficient's scale: the
   * pencil of xi has entries of order 1 or less (dggev permutes but does
   * not scale), so the largest root is off by eps of its own size, and
   * the near roots are refined (below).  A monic quadratic stays monic. */
  for (j = 0; j < d * d; j++) {
    mm = sphstab__absmax(mm, md->Mc[j]);
    rm = sphstab__absmax(rm, md->Rc[j]);
  }
  if (sqrt(mm) + rm + dt * mm > 0.0)
    e = sphstab__ilogb(sqrt(mm) + rm + dt * mm) + 1;
  f = INT_MIN;
  for (k = 0; k <= deg; k++) {
    double pk = 0.0;
    for (j = 0; j < d * d && k < deg; j++)
      pk = sphstab__absmax(pk, P[k * d * d + j]);
    if (k == deg)
      pk = lead;
    if (pk > 0.0 && sphstab__ilogb(pk) + e * k > f)
      f = sphstab__ilogb(pk) + e * k; /* in exponents: tau^k |P_k| may overflow */
  }
  for (k = 0; k < deg; k++)
    for (j = 0; j < d * d; j++)
      Q[k * d * d + j] = sphstab__ldexp(P[k * d * d + j], e * k - f);
  lead = sphstab__ldexp(lead, e * deg - f);
  bp = lead == 1.0 ? NULL : b;
  pencil(d, deg, Q, lead, a, bp);
  na = sphstab__frob(n, a);
  nb = bp != NULL ? sphstab__frob(n, b) : sqrt((double)n);
  /* A matrix (lead 1): one QR, its vectors below only where a root is
   * near; a pencil: dggev without vectors, and again with them (phase
   * 2). */
  if (bp == NULL) {
    st = sphstab__hqr_schur(&w, n, a, wr, wi);
    for (j = 0; j < n; j++)
      be[j] = 1.0;
  } else {
    st = vectors ? sphstab__eigvec(n, a, bp, wr, wi, be, v) : sphstab__eigval(n, a, bp, wr, wi, be);
  }
  if (st != SPHSTAB_OK)
    return st;
  /* The solver's backward error, 64 n eps of the pencil, as an error of each
   * root (its condition number taken as 1: the margin covers a few). */
  eps = 64.0 * (double)n * DBL_EPSILON;
  for (j = 0; j < n; j++) {
    double xr = be[j] > 0.0 ? wr[j] / be[j] : -HUGE_VAL, xim = be[j] > 0.0 ? wi[j] / be[j] : 0.0;
    double re = sphstab__ldexp(xr, e), im = sphstab__ldexp(xim, e);
    out[j].re = re;
    out[j].im = im;
    out[j].exact = 0;
    out[j].mirror = wi[j] < 0.0 && j > 0;
    /* An error dnu moves ln|1 + dt nu| / dt by dnu / |1 + dt nu|. */
    out[j].near = sphstab__finite(re) && sphstab__finite(im) &&
                  fabs(root_ln(re, im, dt)) * fmax(1.0, hypot(1.0 + dt * re, dt * im)) <=
                      sphstab__ldexp(eps * (na + hypot(xr, xim) * nb), e);
    near |= out[j].near;
  }
  if (!near)
    return SPHSTAB_OK; /* phase 2's pass finds the same near roots */
  if (bp == NULL)
    sphstab__hqr_vectors(&w, v);
  else if (!vectors)
    return 1;
  for (j = 0; j < n; j++) {
    /* The vector z = (x, nu x, nu^2 x): x from its largest block (the
     * same direction in each). */
    const double *zr, *zi = NULL;
    double xi[3] = {0, 0, 0}, best = -1.0;
    int blk, pick = 0, i;
    if (!out[j].near || out[j].mirror)
      continue;
    zr = v + (size_t)j * (size_t)n;
    if (wi[j] > 0.0)
      zi = v + (size_t)(j + 1) * (size_t)n;
    for (blk = 0; blk < deg; blk++) {
      double sum = 0.0;
      for (i = 0; i < d; i++)
        sum += zr[blk * d + i] * zr[blk * d + i] + (zi ? zi[blk * d + i] * zi[blk * d + i] : 0.0);
      if (sum > best) {
        best = sum;
        pick = blk;
      }
    }
    for (i = 0; i < d && zi != NULL; i++)
      xi[i] = zi[pick * d + i];
    rayleigh(md, zr + pick * d, xi, &out[j]);
  }
  return SPHSTAB_OK;
}

static int poly_roots(const sphstab__mode *md, int deg, const double *P, double lead, double dt,
                      groot *out)
{
  /* The vectors only where a root is within the solver's error of the unit
   * circle (rate 0): elsewhere its root is as good as the pair's. */
  int st = poly_pass(md, deg, P, lead, dt, 0, out);
  return st == 1 ? poly_pass(md, deg, P, lead, dt, 1, out) : st;
}

/* ln|1 + dt nu| / dt and arg(1 + dt nu) / dt (|arg|: the pair's conjugate
 * roots are told apart by the sign of Im), without cancellation. */
static void nu_coords(double nr, double ni, double dt, double *ln, double *ph)
{
  double am = hypot(nr, ni), g;
  if (!sphstab__finite(am)) {
    *ln = -HUGE_VAL;
    *ph = 0.0;
    return;
  }
  if (dt * am > 1e100) {
    *ln = (log(dt) + log(hypot(nr + 1.0 / dt, ni))) / dt;
    *ph = atan2(fabs(ni), nr + 1.0 / dt) / dt;
    return;
  }
  g = nr + 0.5 * dt * am * am;
  *ln = g * sphstab__log1p_ratio(2.0 * dt * g);
  *ph = atan2(dt * fabs(ni), 1.0 + dt * nr) / dt;
}

static double root_ln(double nr, double ni, double dt)
{
  double ln, ph;
  if (dt == 0.0)
    return nr;
  nu_coords(nr, ni, dt, &ln, &ph);
  return ln;
}

static double general_root(const sphstab__integrator_type *it, groot *g, int i, double dt,
                           double *re, double *im)
{
  double pr[4], pi[4], pl[4], rate, l0, p0, best = HUGE_VAL, ln;
  size_t n, j;
  if (g[i].mirror) {
    re[i] = re[i - 1];
    im[i] = -im[i - 1];
    return g[i].ln = g[i - 1].ln;
  }
  nu_coords(g[i].re, g[i].im, dt, &l0, &p0);
  /* A root at infinity of the scaled pencil (beta 0, nu -HUGE_VAL) is one
   * of KDK's near lambda = 0 whose leading dt nu^3 fell below the pencil's
   * resolution: 1 + dt nu is then below eps (of order dt |Rc| + dt^2
   * |Mc|), so lambda = 0, as the pair's own closed form gives. */
  re[i] = g[i].re == -HUGE_VAL ? 0.0 : 1.0 + dt * g[i].re;
  im[i] = g[i].re == -HUGE_VAL ? 0.0 : dt * g[i].im;
  ln = l0;
  if (g[i].exact) {
    n = it->roots(it, g[i].r, g[i].s, dt, pr, pi, &rate, pl);
    for (j = 0; j < n; j++) {
      double ph = atan2(fabs(pi[j]), pr[j]) / dt, dist = fabs(pl[j] - l0) + fabs(ph - p0);
      if (pl[j] == l0)
        dist = fabs(ph - p0); /* both -HUGE_VAL */
      if (dist < best) {
        best = dist;
        re[i] = pr[j];
        im[i] = g[i].im < 0.0 ? -fabs(pi[j]) : fabs(pi[j]);
        ln = pl[j];
      }
    }
  }
  return g[i].ln = ln;
}

static int general_huge(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                        double hr, double *re, double *im, double *rate, int *st)
{
  double H[9], wr[3], wi[3], mmax = 0.0, rmax = 0.0, dts, best = -HUGE_VAL;
  int d = md->d, i, e = ilogb(dt);
  size_t k;
  for (i = 0; i < d * d; i++) {
    mmax = sphstab__absmax(mmax, md->Mc[i]);
    rmax = sphstab__absmax(rmax, md->Rc[i]);
  }
  if (!((mmax > 0.0 && 2 * e + ilogb(mmax) > 900) || (rmax > 0.0 && e + ilogb(rmax) > 900)))
    return 0;
  /* dt^2 Mc - hr dt Rc = 2^(2e) (dts^2 Mc - hr dts 2^-e Rc), dts = dt 2^-e in [1, 2). */
  dts = ldexp(dt, -e);
  for (i = 0; i < d * d; i++)
    H[i] = dts * dts * md->Mc[i] - hr * dts * ldexp(md->Rc[i], -e);
  if ((*st = sphstab__geev(d, H, wr, wi)) != SPHSTAB_OK)
    return 1;
  for (i = 0; i < d; i++) {
    double m = hypot(wr[i], wi[i]);
    re[i] = ldexp(wr[i], 2 * e);
    im[i] = ldexp(wi[i], 2 * e);
    if (m > 0.0)
      best = fmax(best, (2.0 * e * 0.69314718055994530942 + log(m)) / dt);
  }
  for (k = (size_t)d; k < it->npair * (size_t)d; k++)
    re[k] = im[k] = 0.0;
  *rate = best;
  return 1;
}

int sphstab__general_nu(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                        double hr, int deg, const double *P, double lead, double *re, double *im,
                        double *rate)
{
  groot g[9];
  double best = -HUGE_VAL;
  int i, st;
  if (general_huge(it, md, dt, hr, re, im, rate, &st))
    return st;
  if ((st = poly_roots(md, deg, P, lead, dt, g)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < deg * md->d; i++)
    best = fmax(best, general_root(it, g, i, dt, re, im));
  *rate = best;
  return SPHSTAB_OK;
}

int sphstab__semi_omegas(const sphstab__mode *md, double *wr, double *wi)
{
  groot g[6];
  double P[27];
  int d = md->d, i, st;
  if (md->general && md->nomega == 2 * d) {
    memcpy(wr, md->omega_re, (size_t)(2 * d) * sizeof *wr);
    memcpy(wi, md->omega_im, (size_t)(2 * d) * sizeof *wi);
    return SPHSTAB_OK;
  }
  /* omega^2 I + omega Rc - Mc. */
  for (i = 0; i < d * d; i++) {
    P[i] = -md->Mc[i];
    P[d * d + i] = md->Rc[i];
  }
  if ((st = poly_roots(md, 2, P, 1.0, 0.0, g)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < 2 * d; i++) {
    wr[i] = g[i].re;
    wi[i] = g[i].im;
    if (g[i].mirror) {
      wr[i] = wr[i - 1];
      wi[i] = -wi[i - 1];
    } else if (g[i].exact) {
      double pr[2], pi[2];
      int j = 0;
      sphstab__semi_roots(g[i].r, g[i].s, pr, pi);
      if (hypot(pr[1] - g[i].re, fabs(pi[1]) - fabs(g[i].im)) <
          hypot(pr[0] - g[i].re, fabs(pi[0]) - fabs(g[i].im)))
        j = 1;
      wr[i] = pr[j];
      wi[i] = g[i].im < 0.0 ? -fabs(pi[j]) : fabs(pi[j]);
    }
  }
  return SPHSTAB_OK;
}

int sphstab__cross_limit(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                         double *limit)
{
  double P[18], c[36], wr[6], wi[6], be[6], mu = 0.0;
  int d = md->d, i, st, nonpos = !md->general;
  (void)dt;
  /* mu^2 I - (cross / 4) mu Rc + Mc / 4. */
  for (i = 0; i < d * d; i++) {
    P[i] = 0.25 * md->Mc[i];
    P[d * d + i] = -0.25 * it->cross * md->Rc[i];
  }
  /* Symmetric Rc and Mc <= 0 (its eigenvalues m): the problem is
   * hyperbolic, and its largest root is core/qep.c's. */
  for (i = 0; i < d && nonpos; i++)
    nonpos = md->m[i] <= 0.0;
  if (nonpos && sphstab__qep_hyperbolic_max(d, P + d * d, P, &mu) == 0) {
    *limit = mu > 0.0 ? 1.0 / mu : HUGE_VAL;
    return SPHSTAB_OK;
  }
  pencil(d, 2, P, 1.0, c, NULL);
  if ((st = sphstab__eigval(2 * d, c, NULL, wr, wi, be)) != SPHSTAB_OK)
    return st;
  for (i = 0; i < 2 * d; i++)
    if ((!md->general || fabs(wi[i]) <= 1e-6 * fabs(wr[i])) && wr[i] > mu)
      mu = wr[i];
  *limit = mu > 0.0 ? 1.0 / mu : HUGE_VAL;
  if (md->general) {
    /* A complex pair can leave the circle off -1 (crossing.c). */
    double lp;
    if ((st = sphstab__pair_limit(it, md, &lp)) != SPHSTAB_OK)
      return st;
    *limit = fmin(*limit, lp);
  }
  return SPHSTAB_OK;
}

double sphstab__cross_jury(const sphstab__integrator_type *it, const sphstab__mode *md, double dt)
{
  double J[9], w[3], Q[9];
  int d = md->d, i, j;
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      J[i * d + j] =
          (i == j ? 4.0 : 0.0) - it->cross * dt * md->Rc[i * d + j] + dt * dt * md->Mc[i * d + j];
  if (md->general) {
    /* Not symmetric: no matrix of dt tells the side of a crossing off -1,
     * so the limit does, in the units of the symmetric indicator (4 at
     * dt = 0). */
    double lim;
    if (sphstab__cross_limit(it, md, dt, &lim) != SPHSTAB_OK)
      return -HUGE_VAL;
    return sphstab__limit_jury(dt, lim);
  }
  sphstab__symeig(d, J, w, Q);
  return w[0];
}

/* ------------------------------------------------------------------------ */
/* The members of an integrator that is a polynomial in dt F (PEC, EPEC):
 * its roots are those of a polynomial in lambda for each root omega of the
 * semi-discrete system (the row's omega gives them, with omega's dt limit
 * and Jury indicator), npair / 2 per omega (PEC two, EPEC one): npair per
 * pair, npair d on the general path. */

/* The roots of the n roots omega into re, im (npair / 2 each), their
 * ln|lambda| / dt into ln (when not NULL) and the largest; the smallest
 * dt limit (jury 0) or Jury indicator (jury 1) of the same. */
static double omega_roots(const sphstab__integrator_type *it, const double *wr, const double *wi,
                          int n, double dt, double *re, double *im, double *ln)
{
  double best = -HUGE_VAL, g;
  size_t per = it->npair / 2, i, j;
  for (i = 0; i < (size_t)n; i++) {
    it->omega(wr[i], wi[i], dt, re + per * i, im + per * i, &g, ln != NULL ? ln + per * i : NULL,
              NULL, NULL);
    best = fmax(best, g);
    if (ln != NULL)
      for (j = 0; j < per; j++)
        ln[per * i + j] /= dt;
  }
  return best / dt;
}

static double omega_min(const sphstab__integrator_type *it, const double *wr, const double *wi,
                        int n, double dt, int jury)
{
  double best = HUGE_VAL, v;
  int i;
  for (i = 0; i < n; i++) {
    it->omega(wr[i], wi[i], dt, NULL, NULL, NULL, NULL, jury ? NULL : &v, jury ? &v : NULL);
    best = fmin(best, v);
  }
  return best;
}

size_t sphstab__fpoly_roots(const sphstab__integrator_type *it, double r, double sv, double dt,
                            double *re, double *im, double *rate, double *ln)
{
  double wr[2], wi[2];
  sphstab__semi_roots(r, sv, wr, wi);
  *rate = omega_roots(it, wr, wi, 2, dt, re, im, ln);
  return it->npair;
}

double sphstab__fpoly_limit(const sphstab__integrator_type *it, double r, double sv)
{
  double wr[2], wi[2];
  if (sv > 0.0)
    return 0.0;
  sphstab__semi_roots(r, sv, wr, wi);
  return omega_min(it, wr, wi, 2, 0.0, 0);
}

double sphstab__fpoly_jury(const sphstab__integrator_type *it, double r, double sv, double dt)
{
  double wr[2], wi[2];
  sphstab__semi_roots(r, sv, wr, wi);
  return omega_min(it, wr, wi, 2, dt, 1);
}

int sphstab__fpoly_general_roots(const sphstab__integrator_type *it, const sphstab__mode *md,
                                 double dt, double *re, double *im, double *rate)
{
  double wr[6], wi[6];
  int st = sphstab__semi_omegas(md, wr, wi);
  if (st == SPHSTAB_OK)
    *rate = omega_roots(it, wr, wi, 2 * md->d, dt, re, im, NULL);
  return st;
}

int sphstab__fpoly_general_limit(const sphstab__integrator_type *it, const sphstab__mode *md,
                                 double dt, double *limit)
{
  double wr[6], wi[6];
  int st = sphstab__semi_omegas(md, wr, wi);
  if (st == SPHSTAB_OK)
    *limit = omega_min(it, wr, wi, 2 * md->d, dt, 0);
  return st;
}

double sphstab__fpoly_general_jury(const sphstab__integrator_type *it, const sphstab__mode *md,
                                   double dt)
{
  double wr[6], wi[6];
  if (sphstab__semi_omegas(md, wr, wi) != SPHSTAB_OK)
    return -HUGE_VAL;
  return omega_min(it, wr, wi, 2 * md->d, dt, 1);
}
