/* phases.c: the factorised phases of the neighbour table (phases.h states the method and the error bound). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/phases.h"

/* phi_m = theta . prim_m and A_m = |theta_m step_m| of axis m. */
static void axis_phase(const sphstab__ndplan *nd, const double *theta, int m, double *phi,
                       double *A)
{
  int a;
  *phi = *A = 0.0;
  for (a = 0; a < nd->d; a++) {
    *phi += theta[a] * nd->prim[m][a];
    *A += fabs(theta[a] * nd->prim[m][a]);
  }
}

/* Axis m's factors at phi: z[n - 1] = (sin, cos)(n (phi / 2)), n = 1 ..
 * nmax_m, each from the C library (0.5 fl(n phi) exactly: a power of
 * two), and with mirror those of -n, (-sin, cos), at z[-n - 1]. */
static SPHSTAB__INLINE void axis_factors(const sphstab__ndplan *nd, int m, double phi,
                                         double (*z)[2], int mirror)
{
  double hphi = 0.5 * phi, dn = 0.0;
  int n;
  for (n = 1; n <= nd->nmax[m]; n++) {
    double x, sx, cx;
    dn += 1.0;
    x = dn * hphi;
    sx = sin(x);
    cx = cos(x);
    z[n - 1][0] = sx;
    z[n - 1][1] = cx;
    if (mirror) {
      z[-n - 1][0] = -sx;
      z[-n - 1][1] = cx;
    }
  }
}

/* The factors of theta into f, axis m's row from rows when rows has it at
 * theta's phi (bit for bit), else formed; in 3D the pair products too
 * when pairs is 1. */
static void factors(const sphstab__ndplan *nd, const double *theta, const sphstab__phase_rows *rows,
                    int pairs, sphstab__factors *f)
{
  int d = nd->d, m, n, i, k;
  for (m = 0; m < d; m++) {
    double phi, A;
    axis_phase(nd, theta, m, &phi, &A);
    f->phi[m] = phi;
    f->A[m] = A;
    if (nd->factored) {
      double(*z)[2] = f->z + nd->zbase[m] + nd->nmax[m];
      double ri = rows != NULL ? floor(theta[m] / rows->h + 0.5) : -1.0;
      size_t row = ri >= 0.0 && ri < (double)rows->n[m] ? (size_t)ri : (size_t)-1;
      if (row != (size_t)-1 && memcmp(&rows->phi[m][row], &phi, sizeof phi) == 0) {
        memcpy(z + 1, rows->z[m] + row * (size_t)nd->nmax[m], (size_t)nd->nmax[m] * sizeof *z);
        for (n = 1; n <= nd->nmax[m]; n++) {
          z[-n][0] = -z[n][0];
          z[-n][1] = z[n][1];
        }
      } else {
        axis_factors(nd, m, phi, z + 1, 1);
      }
      z[0][0] = 0.0;
      z[0][1] = 1.0;
    }
  }
  if (!nd->factored)
    return;
  f->z[nd->zunit][0] = 0.0;
  f->z[nd->zunit][1] = 1.0;
  if (d == 3 && pairs) {
    /* The pair products, as an entry's product of three would form its
     * first two factors: sphstab__phase_product of z0[+-i] and z1[+-k],
     * whose four share the magnitudes of their four products (the
     * factors of -n are (-sin, cos), and negation is exact), so each
     * entry gets phase_product's bits (-p - q, the same operation as its
     * (-p) + (-q), signed zeros included; tests/test_phases.c). */
    int n0 = nd->nmax[0], n1 = nd->nmax[1], w = 2 * n1 + 1;
    double(*z0)[2] = f->z + nd->zbase[0] + n0, (*z1)[2] = f->z + nd->zbase[1] + n1;
    double(*zp)[2] = f->z + nd->zpair + n0 * w + n1;
    for (i = 0; i <= n0; i++)
      for (k = 0; k <= n1; k++) {
        double p = z0[i][0] * z1[k][1], q = z0[i][1] * z1[k][0], r = z0[i][1] * z1[k][1],
               t = z0[i][0] * z1[k][0];
        zp[i * w + k][0] = p + q;
        zp[i * w + k][1] = r - t;
        if (k > 0) {
          zp[i * w - k][0] = p - q;
          zp[i * w - k][1] = r + t;
        }
        if (i > 0) {
          zp[-i * w + k][0] = q - p;
          zp[-i * w + k][1] = r + t;
        }
        if (i > 0 && k > 0) {
          zp[-i * w - k][0] = -p - q;
          zp[-i * w - k][1] = r - t;
        }
      }
  }
}

void sphstab__phase_factors(const sphstab__ndplan *nd, const double *theta, sphstab__factors *f)
{
  factors(nd, theta, NULL, 1, f);
}

void sphstab__phase_axes_rows(const sphstab__ndplan *nd, const double *theta,
                              const sphstab__phase_rows *rows, sphstab__factors *f)
{
  factors(nd, theta, rows, 0, f);
}

int sphstab__phase_rows_plan(const sphstab__ndplan *nd, double h, const size_t n[3],
                             sphstab__phase_rows *rows)
{
  int m;
  size_t i;
  memset(rows, 0, sizeof *rows);
  rows->h = h;
  if (!nd->factored)
    return SPHSTAB_OK; /* (no rows: every point forms its own) */
  for (m = 0; m < nd->d; m++) {
    size_t w = (size_t)nd->nmax[m];
    rows->phi[m] = (double *)malloc((n[m] > 0 ? n[m] : 1) * sizeof *rows->phi[m]);
    rows->z[m] = (double(*)[2])malloc((n[m] * w > 0 ? n[m] * w : 1) * sizeof *rows->z[m]);
    if (rows->phi[m] == NULL || rows->z[m] == NULL) {
      sphstab__phase_rows_free(rows);
      return SPHSTAB_ENOMEM;
    }
    rows->n[m] = n[m];
    for (i = 0; i < n[m]; i++) {
      /* theta_m = i h as the zone grid forms it, the other components 0 */
      double theta[3] = {0.0, 0.0, 0.0}, A;
      theta[m] = (double)i * h;
      axis_phase(nd, theta, m, &rows->phi[m][i], &A);
      axis_factors(nd, m, rows->phi[m][i], rows->z[m] + i * w, 0);
    }
  }
  return SPHSTAB_OK;
}

void sphstab__phase_rows_free(sphstab__phase_rows *rows)
{
  int m;
  for (m = 0; m < 3; m++) {
    free(rows->phi[m]);
    free(rows->z[m]);
    rows->phi[m] = NULL;
    rows->z[m] = NULL;
    rows->n[m] = 0;
  }
}

/* The half-angle pair (sin, cos)(k.x / 2) of the lattice vector with
 * coordinates n and factors (oa, ob). */
static SPHSTAB__INLINE void half_angle(const sphstab__ndplan *nd, const sphstab__factors *f,
                                       const int *n, int oa, int ob, double *s, double *c)
{
  if (nd->factored) {
    /* The flat view of z, as sphstab__phase_of takes it: oa and ob are
     * offsets in doubles, not indices of z's rows (indexing the row z[0]
     * by them is out of its bounds for UBSan). */
    const double *z = f->z[0];
    sphstab__phase_product(z + oa, z + ob, s, c);
  } else {
    double ph = 0.0;
    int m;
    for (m = 0; m < nd->d; m++)
      ph += (double)n[m] * f->phi[m];
    *s = sin(0.5 * ph);
    *c = cos(0.5 * ph);
  }
}

void sphstab__phases(const sphstab__ndplan *nd, const sphstab__factors *f, size_t lo, size_t hi,
                     double *vers, double *sn)
{
  const sphstab__nb *nb = nd->nb;
  size_t j;
  if (nd->factored) {
    for (j = lo; j < hi; j++)
      sphstab__phase_of(f, nb[j].oa, nb[j].ob, &vers[j - lo], &sn[j - lo]);
  } else {
    for (j = lo; j < hi; j++) {
      double s, c;
      half_angle(nd, f, nb[j].n, 0, 0, &s, &c);
      vers[j - lo] = 4.0 * s * s;
      sn[j - lo] = 4.0 * s * c;
    }
  }
}

double sphstab__phase_first(const sphstab__ndplan *nd, const sphstab__factors *f)
{
  double phi = 0.0;
  size_t j;
  for (j = 0; j < nd->nfirst; j++) {
    double s, c;
    half_angle(nd, f, nd->firstn[j], nd->firsto[j][0], nd->firsto[j][1], &s, &c);
    phi += 2.0 * s * s;
  }
  return phi / (double)(nd->nfirst > 0 ? nd->nfirst : 1);
}
