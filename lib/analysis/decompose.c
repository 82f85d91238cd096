/* decompose.c: the tail every neighbour-table mode shares (fluid and solid): M's eigen-decomposition, whether M and R commute, the general path's eigenvalues and the cleaned Mc, Rc. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "analysis/source.h"
#include "core/eig.h"
#include "core/num.h"

/*
 * After a source has formed M, R (and for the general path whether M is
 * symmetric), the mode's eigenvalues and path follow from them alone:
 * the symmetric M's eigenvalues and eigenvectors (core/eig.h), rotated
 * within near-degenerate clusters until R is diagonal there (then M and R
 * commute and each column is a scalar pair), or the QR's eigenvalues of a
 * non-symmetric M (the general path).  The round-off rule cleans the
 * eigenvalues within md->tol of 0.
 */

/* After M's decomposition: rotate within M's (near-)degenerate clusters
 * so that R is diagonal there, and decide whether R is diagonal in the
 * result (to 64 eps of its norm): then M and R commute and each column of
 * Q is a mode with (m_i, r_i). */
static void commute(sphstab__mode *md)
{
  int n = md->d, i, j, k, lo;
  double Rq[9], nR = sphstab__frob(n, md->R), nM = sphstab__frob(n, md->M), off = 0.0;
  double gap = fmax(md->tol, 64.0 * DBL_EPSILON * nM);
  sphstab__rotate(n, md->Q, md->R, 0, Rq);
  for (lo = 0; lo < n;) {
    int hi = lo + 1, m;
    while (hi < n && md->lam[hi] - md->lam[hi - 1] <= gap)
      hi++;
    m = hi - lo;
    if (m > 1) {
      /* Diagonalise the m x m block of R and rotate those columns of Q. */
      double blk[9], wb[3], W[9], Qn[9];
      for (i = 0; i < m; i++)
        for (j = 0; j < m; j++)
          blk[i * m + j] = Rq[(lo + i) * n + lo + j];
      sphstab__symeig(m, blk, wb, W);
      memcpy(Qn, md->Q, sizeof Qn);
      for (k = 0; k < n; k++)
        for (j = 0; j < m; j++) {
          double sum = 0.0;
          for (i = 0; i < m; i++)
            sum += md->Q[k * n + lo + i] * W[i * m + j];
          Qn[k * n + lo + j] = sum;
        }
      memcpy(md->Q, Qn, sizeof Qn);
    }
    lo = hi;
  }
  sphstab__rotate(n, md->Q, md->R, 0, Rq);
  {
    double Mq[9];
    sphstab__rotate(n, md->Q, md->M, 0, Mq);
    for (i = 0; i < n; i++) {
      md->m[i] = fabs(Mq[i * n + i]) <= md->tol ? 0.0 : Mq[i * n + i];
      md->e[i] = fabs(Mq[i * n + i]) <= 8.0 * n * DBL_EPSILON * nM ? 0.0 : Mq[i * n + i];
    }
  }
  for (i = 0; i < n; i++) {
    md->r[i] = Rq[i * n + i];
    for (j = 0; j < n; j++)
      if (j != i)
        off = sphstab__absmax(off, Rq[i * n + j]);
  }
  md->commuting = off <= 64.0 * DBL_EPSILON * nR;
}

/* The general path's M (not symmetric): its eigenvalues by the QR, sorted
 * by real part, in lam (real parts) and lim (imaginary parts); m gets the
 * real parts cleaned by the round-off rule.  0, or -1 if the QR fails. */
static int general_eig(sphstab__mode *md)
{
  double a[9], wr[3], wi[3], itol = md->tol;
  int d = md->d, i, j;
  /* A solid's defective pair splits like sqrt(eps) (solid.c): imaginary
   * parts below 1e-7 |M| are that, not flutter. */
  if (md->ns > 0)
    itol = fmax(itol, 1e-7 * sphstab__frob(d, md->M));
  for (i = 0; i < d; i++)
    for (j = 0; j < d; j++)
      a[j * d + i] = md->M[i * d + j]; /* column-major */
  if (sphstab__geev(d, a, wr, wi) != SPHSTAB_OK)
    return -1;
  for (i = 1; i < d; i++)
    for (j = i; j > 0 && wr[j] < wr[j - 1]; j--) {
      double t = wr[j];
      wr[j] = wr[j - 1];
      wr[j - 1] = t;
      t = wi[j];
      wi[j] = wi[j - 1];
      wi[j - 1] = t;
    }
  for (i = 0; i < d; i++) {
    md->lam[i] = wr[i];
    md->lim[i] = fabs(wi[i]) <= itol ? 0.0 : wi[i];
    md->e[i] = md->m[i] = fabs(wr[i]) <= md->tol && md->lim[i] == 0.0 ? 0.0 : wr[i];
    md->r[i] = 0.0;
  }
  return 0;
}

/* The general path's Mc where R = 0: the real normal form of M's
 * eigenvalues as general_eig cleaned them, diag(m) with a block
 * [[lam, |lim|], [-|lim|, lam]] for each pair off the real axis.  Without
 * damping every integrator's matrix polynomial is a polynomial in M alone
 * (scheme/integrators.h), so its roots are functions of M's spectrum and
 * this similar matrix has the same ones; but an eigenvalue that the
 * round-off rule cleaned is now an exact 0, whose pencil block decouples,
 * so its double root lambda = 1 is exact rather than split by the QR's
 * sqrt(eps |M|) (a marginal solid reported 1e-10 to 3e-7 c/dx at its
 * neutral modes).  A pair whose imaginary part general_eig took as the
 * round-off of a defective pair is the double real root the verdict
 * reads.  Rc stays 0, and no consumer reads Mc in the Cartesian basis
 * (the amplification matrix is formed from M). */
static void normal_form(sphstab__mode *md)
{
  int d = md->d, i;
  memset(md->Mc, 0, sizeof md->Mc);
  for (i = 0; i < d; i++) {
    md->Mc[i * d + i] = md->m[i];
    if (md->lim[i] != 0.0 && i + 1 < d && md->lim[i + 1] != 0.0) {
      double b = fabs(md->lim[i]);
      md->Mc[i * d + i] = md->Mc[(i + 1) * d + i + 1] = md->lam[i];
      md->Mc[i * d + i + 1] = b;
      md->Mc[(i + 1) * d + i] = -b;
      i++;
    }
  }
}

/* 1 if every entry of the n x n a is 0 (of either sign): sphstab__frob(n,
 * a) == 0 exactly (the Frobenius norm of a scaled by its largest entry is
 * 0 only then), without the norm. */
static int all_zero(int n, const double *a)
{
  int i;
  SPHSTAB__UNROLL(9)
  for (i = 0; i < n * n; i++)
    if (a[i] != 0.0)
      return 0;
  return 1;
}

/* mode_finish up to the symmetric decomposition: 0 when *st is the
 * answer (M or R not finite, the general path), 1 when Ms (M's symmetric
 * part) is to be decomposed, 2 when lam is set (d = 1); R = 0 in *rzero. */
static SPHSTAB__INLINE int finish_head_d(sphstab__mode *md, double Ms[9], int *rzero, int *st,
                                         int d)
{
  int a, b, i;
  md->nomega = 0;
  if (!sphstab__finite_pair(d * d, md->M, md->R)) {
    *st = SPHSTAB_EDOM;
    return 0;
  }
  if (md->general) {
    /* No orthogonal decomposition: every rate and limit takes the
     * general path (scheme/integrators.h), on M as it is where R is not
     * 0, else on M's spectrum as the verdict reads it (normal_form). */
    memcpy(md->Mc, md->M, sizeof md->Mc);
    memcpy(md->Rc, md->R, sizeof md->Rc);
    md->commuting = 0;
    for (i = 0; i < d * d; i++)
      md->Q[i] = (i % (d + 1)) == 0 ? 1.0 : 0.0;
    if (general_eig(md) != 0) {
      *st = SPHSTAB_ENOCONV;
      return 0;
    }
    if (all_zero(d, md->R)) {
      normal_form(md);
      /* A real spectrum: Mc = diag(m) and R = 0 are the commuting case
       * exactly, each column the scalar pair (0, m_i) in closed form
       * (the QR of the companion gave the same roots to its round-off). */
      md->commuting = 1;
      for (i = 0; i < d; i++)
        md->commuting &= md->lim[i] == 0.0;
    }
    *st = SPHSTAB_OK;
    return 0;
  }
  *rzero = all_zero(d, md->R);
  if (d == 1) {
    md->lam[0] = md->M[0];
    md->Q[0] = 1.0;
    return 2;
  }
  /* M is symmetric; its two triangles agree to round-off (t delta^T
   * with delta = m t is symmetric exactly).  Q is read only to rotate R
   * (below), so where R = 0 the eigenvalues alone. */
  memset(Ms, 0, 9 * sizeof *Ms);
  SPHSTAB__UNROLL(3)
  for (a = 0; a < d; a++) {
    SPHSTAB__UNROLL(3)
    for (b = 0; b < d; b++)
      Ms[a * d + b] = 0.5 * (md->M[a * d + b] + md->M[b * d + a]);
  }
  return 1;
}

static int finish_head(sphstab__mode *md, double Ms[9], int *rzero, int *st)
{
  SPHSTAB__RETURN_BY_DIM(md->d, finish_head_d, md, Ms, rzero, st)
}

/* mode_finish after M's eigenvalues (and, unless rzero, Q); d = md->d. */
static SPHSTAB__INLINE int finish_tail_d(const sphstab_scene *s, sphstab__mode *md, int rzero,
                                         int d)
{
  int i, cleaned = 0;
  {
    /* noise = 8 d eps |M|_F, where |M|_F <= d max |M_ij| (its rounding
     * is far below the factor 2 here): the norm only when an eigenvalue
     * is within that bound of 0, the same e otherwise.  The bound fails
     * only where |M|_F overflows (which takes max |M_ij| > DBL_MAX / 3;
     * noise is then inf and every e 0), so from DBL_MAX / 4 up the norm
     * is formed too. */
    double top = 0.0, least = HUGE_VAL, noise;
    SPHSTAB__UNROLL(9)
    for (i = 0; i < d * d; i++)
      top = sphstab__absmax(top, md->M[i]);
    SPHSTAB__UNROLL(3)
    for (i = 0; i < d; i++)
      least = fabs(md->lam[i]) < least ? fabs(md->lam[i]) : least;
    noise = least <= 16.0 * d * d * DBL_EPSILON * top || top > 0.25 * DBL_MAX
                ? 8.0 * d * DBL_EPSILON * sphstab__frob(d, md->M)
                : 0.0;
    SPHSTAB__UNROLL(3)
    for (i = 0; i < d; i++) {
      md->m[i] = fabs(md->lam[i]) <= md->tol ? 0.0 : md->lam[i];
      md->e[i] = fabs(md->lam[i]) <= noise ? 0.0 : md->lam[i];
    }
  }
  if (!s->visc_on || rzero) {
    for (i = 0; i < d; i++)
      md->r[i] = 0.0;
    md->commuting = 1;
  } else if (d == 1) {
    md->r[0] = md->R[0];
    md->commuting = 1;
  } else {
    commute(md);
  }
  for (i = 0; i < d; i++)
    if (fabs(md->lam[i]) <= md->tol)
      cleaned = 1;
  /* M cleaned by the round-off rule, in its eigenbasis: Mc = diag(m) and
   * Rc = Q^T R Q (every use of the pair is invariant under the orthogonal
   * change of basis: eigenvalues and determinants).  Q diag(m) Q^T in the
   * Cartesian basis would put an eps |M| back on the cleaned eigenvalue,
   * and the general path's root omega ~ (that) / (R along it) would grow
   * at 1e-14 c/dx in a marginal scene. */
  if (cleaned) {
    memset(md->Mc, 0, sizeof md->Mc);
    for (i = 0; i < d; i++)
      md->Mc[i * d + i] = md->m[i];
    if (rzero)
      memset(md->Rc, 0, sizeof md->Rc); /* Q^T 0 Q, +0 in every entry */
    else
      sphstab__rotate(d, md->Q, md->R, 0, md->Rc);
  } else {
    memcpy(md->Mc, md->M, sizeof md->Mc);
    memcpy(md->Rc, md->R, sizeof md->Rc);
  }
  return SPHSTAB_OK;
}

static int finish_tail(const sphstab_scene *s, sphstab__mode *md, int rzero)
{
  SPHSTAB__RETURN_BY_DIM(md->d, finish_tail_d, s, md, rzero)
}

/* The zone pass's M eigenvalues (and, unless rzero, Q) from its
 * symmetric part Ms: without vectors in 3D the characteristic cubic's
 * (core/eig.h: within 2.5 eps |M|_F, where Jacobi's are within 93;
 * tests/test_small_eig.c), else Jacobi's.  Only the pass's grid points
 * take it: the compass steps and every per-mode call keep Jacobi's bits,
 * so that a refined answer (a flat objective's optimum moves with the
 * last bits of its values) is the one it was. */
static void decompose(sphstab__mode *md, const double *Ms, int rzero)
{
  if (rzero && md->d == 3)
    sphstab__symvals3(Ms, md->lam);
  else
    sphstab__symeig(md->d, Ms, md->lam, rzero ? NULL : md->Q);
}

/* finish_head and finish_tail around the symmetric solve: the zone
 * pass's (decompose) when grid, else Jacobi's. */
static int finish(const sphstab_scene *s, sphstab__mode *md, int grid)
{
  double Ms[9];
  int rzero = 0, st = SPHSTAB_OK, h = finish_head(md, Ms, &rzero, &st);
  if (h == 0)
    return st;
  if (h == 1 && grid)
    decompose(md, Ms, rzero);
  else if (h == 1)
    sphstab__symeig(md->d, Ms, md->lam, rzero ? NULL : md->Q);
  return finish_tail(s, md, rzero);
}

int sphstab__mode_finish(const sphstab_scene *s, sphstab__mode *md) { return finish(s, md, 0); }

int sphstab__mode_finish_grid(const sphstab_scene *s, sphstab__mode *md)
{
  return finish(s, md, 1);
}

void sphstab__mode_finish_pair(const sphstab_scene *s, sphstab__mode *m0, sphstab__mode *m1,
                               int st[2])
{
  double Ms0[9], Ms1[9];
  int rz0 = 0, rz1 = 0, h0, h1;
  st[0] = st[1] = SPHSTAB_OK;
  h0 = finish_head(m0, Ms0, &rz0, &st[0]);
  h1 = finish_head(m1, Ms1, &rz1, &st[1]);
  if (h0 == 1 && h1 == 1 && rz0 && rz1 && m0->d == m1->d && m0->d == 2) {
    sphstab__symeig_pair(2, Ms0, m0->lam, Ms1, m1->lam);
  } else {
    if (h0 == 1)
      decompose(m0, Ms0, rz0);
    if (h1 == 1)
      decompose(m1, Ms1, rz1);
  }
  if (h0 != 0)
    st[0] = finish_tail(s, m0, rz0);
  if (h1 != 0)
    st[1] = finish_tail(s, m1, rz1);
}
