/* integrators.c: the table of time integrators and what every row gives of a mode: its state, matrix, rate, dt limit, Jury indicator and eigenvalues on the commuting or the general path. */
#include <math.h>

#include "core/eig.h"
#include "core/num.h"
#include "core/roots.h"
#include "scheme/integrators.h"

/*
 * docs/theory.md, "The time integrators".  A mode of the linearised scheme
 * is the semi-discrete system dy/dt = F y of integrators.h, y = (v, x[, w]).
 * Every integrator reduces to the pair (v, q) with q = Kx x + N w, because
 * the acceleration sees x and w only through q and dq/dt = M v with
 * M = chi Kx + N p^T (summation: chi Ms): the eigenvalues are those of the
 * scheme on (v, q) with (R, M) plus neutral roots for the part of (x, w)
 * that q does not see (continuity: lambda = 1 for the leapfrog and KDK, 1
 * and 0 for PEC; the row's neutral).  Where R and M diagonalise together
 * (md->commuting) each column of the common eigenbasis is the scalar
 * scheme of a pair (r_i, m_i), in closed form; elsewhere the row's general
 * members solve the d x d problem.  A mode with m_i > 0 grows for every dt
 * under every integrator (the root near 1 is 1 + dt omega with omega > 0
 * the growing root of the semi-discrete system).
 */

static const sphstab__integrator_type *const table[SPHSTAB_INTEGRATOR_COUNT] = {
    [SPHSTAB_INTEGRATOR_LEAPFROG] = &sphstab__leapfrog,
    [SPHSTAB_INTEGRATOR_KDK] = &sphstab__kdk,
    [SPHSTAB_INTEGRATOR_PEC] = &sphstab__pec,
    [SPHSTAB_INTEGRATOR_EPEC] = &sphstab__epec,
};

const sphstab__integrator_type *sphstab__integrator_get(sphstab_integrator ig)
{
  return (unsigned)ig < (unsigned)SPHSTAB_INTEGRATOR_COUNT ? table[ig] : NULL;
}

void sphstab__mode_matrix(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                          double *a, size_t *n)
{
  it->matrix(it, md, dt, a);
  *n = sphstab__scheme_order(it, (size_t)md->d, md->continuity, (size_t)md->ns);
}

int sphstab__mode_general_rate(const sphstab__integrator_type *it, const sphstab__mode *md,
                               double dt, double *rate)
{
  double re[4 * 3], im[4 * 3], best;
  int st = it->general_roots(it, md, dt, re, im, &best);
  if (st != SPHSTAB_OK)
    return st;
  if ((md->continuity || md->ns > 0) && best < 0.0)
    best = 0.0; /* the neutral root */
  *rate = best;
  return SPHSTAB_OK;
}

int sphstab__mode_semi(const sphstab__mode *md, double *rate)
{
  double best = -HUGE_VAL;
  int i, st;
  if (md->commuting) {
    for (i = 0; i < md->d; i++)
      best = fmax(best, sphstab__semi(md->r[i], md->m[i]));
  } else {
    double wr[6], wi[6];
    if ((st = sphstab__semi_omegas(md, wr, wi)) != SPHSTAB_OK)
      return st;
    for (i = 0; i < 2 * md->d; i++)
      best = fmax(best, wr[i]);
  }
  if ((md->continuity || md->ns > 0) && best < 0.0)
    best = 0.0; /* the neutral mode */
  *rate = best;
  return SPHSTAB_OK;
}

int sphstab__mode_dtlimit(const sphstab__integrator_type *it, const sphstab__mode *md, double dt,
                          double *limit)
{
  double best = HUGE_VAL;
  int i;
  for (i = 0; i < md->d; i++)
    if (md->m[i] > 0.0) {
      *limit = 0.0; /* a growing mode for every dt */
      return SPHSTAB_OK;
    }
  if (!md->commuting)
    return it->general_limit(it, md, dt, limit);
  for (i = 0; i < md->d; i++)
    best = fmin(best, it->dt_limit(it, md->r[i], md->m[i]));
  *limit = best;
  return SPHSTAB_OK;
}

double sphstab__mode_jury(const sphstab__integrator_type *it, const sphstab__mode *md, double dt)
{
  double best = HUGE_VAL;
  int i;
  if (!md->commuting)
    return it->general_jury(it, md, dt);
  for (i = 0; i < md->d; i++)
    best = fmin(best, it->jury(it, md->r[i], md->m[i], dt));
  return best;
}

int sphstab__mode_eigenvalues(const sphstab__integrator_type *it, const sphstab__mode *md,
                              double dt, double *re, double *im, size_t *n)
{
  size_t k = 0, j;
  int i, e, st;
  double g;
  if (md->commuting) {
    for (i = 0; i < md->d; i++) {
      k += it->roots(it, md->r[i], md->e[i], dt, re + k, im + k, &g, NULL);
      if (g != g)
        return SPHSTAB_ENOCONV;
    }
  } else {
    if ((st = it->general_roots(it, md, dt, re, im, &g)) != SPHSTAB_OK)
      return st;
    k = it->npair * (size_t)md->d;
  }
  for (e = 0; e < (md->continuity ? 1 : 0) + md->ns; e++)
    for (j = 0; j < it->nneutral; j++) {
      re[k] = it->neutral[j];
      im[k++] = 0.0;
    }
  sphstab__sort_eig(k, re, im);
  *n = k;
  return SPHSTAB_OK;
}
