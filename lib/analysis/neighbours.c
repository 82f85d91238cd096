/* neighbours.c: the neighbour-table source (every dimension): the lattice sums t(k), T(k), V(k) and the fluid's mode S = M and R (an elastic solid's: solid.c); decompose.c finishes both. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "analysis/source.h"
#include "core/eig.h"
#include "core/num.h"

/*
 * docs/theory.md, the 2D/3D section: with G_j = W'_j x_j / r_j,
 * H_j = W''_j xh xh^T + (W'_j / r_j)(I - xh xh^T) and
 * V_j = (W'_j / r_j) x_j x_j^T / (r_j^2 + epsilon h^2),
 *
 *   t(k) = sum_j sin(k.x_j) G_j,  T(k) = sum_j (1 - cos k.x_j) H_j,
 *   V(k) = sum_j (cos k.x_j - 1) V_j,
 *   M = m F0 T + m q t delta^T,  R = (m nu / rho^2) V,  nu = alpha rho c h,
 *
 * delta the density response (drho = i delta.u): m t for summation and
 * continuity, -(rho^2 / m) sin(theta) for the chain's neighbour volume.
 * Each sum runs over the half table and doubles (every term is even in
 * x_j).  Method: 1 - cos phi = 2 sin^2(phi/2) and sin phi = 2 sin(phi/2)
 * cos(phi/2), one sin and cos per neighbour, so nothing cancels as k -> 0.
 * Accuracy: a few eps of the sums of magnitudes, and the rounding of the
 * phase k.x_j itself (4 eps sum_a |theta_a x_ja|: it dominates the error of
 * a sine that should vanish), which kabs and tabs carry for the round-off
 * rule (the bound of an eigenvalue of M is
 * sphstab__zero_tol(n) (|aT| kabs + |aq| tabs |delta|-scale), the 1D rule
 * with the table in place of the shells).
 */

/* The phase phi = k.x_j of a table entry with offset e (in units of dx) at
 * the mode theta: *pa = sum |theta_a e_a| (its rounding scale), *vers =
 * 2 (1 - cos phi) and *sn = 2 sin phi (both signs of x_j), from sin and cos
 * of phi / 2, without cancellation at small phi. */
static inline void entry_phase(int d, const double *theta, const double *e, double *pa,
                               double *vers, double *sn)
{
  double ph = 0.0, sa, ca;
  int a;
  *pa = 0.0;
  for (a = 0; a < d; a++) {
    ph += theta[a] * e[a];
    *pa += fabs(theta[a] * e[a]);
  }
  sa = sin(0.5 * ph);
  ca = cos(0.5 * ph);
  *vers = 4.0 * sa * sa;
  *sn = 4.0 * sa * ca;
}

/* The remedy sums of table entry j into x at its phase (pa, vers, sn). */
static inline void remedy_entry(const sphstab__ndplan *nd, size_t j, double pa, double vers,
                                double sn, sphstab__kxsums *x)
{
  int a, p;
  if (nd->nba != NULL) {
    const sphstab__nbas *na = &nd->nba[j];
    for (a = 0; a < nd->d; a++)
      x->tA[a] += sn * na->G[a];
    for (p = 0; p < 6; p++)
      x->TA[p] += vers * na->H[p];
    x->kabsA += vers * na->habs;
    x->tabsA += fabs(sn) * na->gabs;
    x->terrA += 8.0 * DBL_EPSILON * pa * na->gabs;
    x->kerrA += 4.0 * DBL_EPSILON * pa * fabs(sn) * na->habs;
  }
  x->xs += vers * nd->nb[j].w;
}

void sphstab__ksums_eval(const sphstab_scene *s, const double *theta, sphstab__ksums *out,
                         sphstab__kxsums *x)
{
  const sphstab__ndplan *nd = s->nd;
  size_t j;
  int d = nd->d, a, p, remedy = s->remedy && x != NULL;
  memset(out, 0, sizeof *out);
  if (remedy)
    memset(x, 0, sizeof *x);
  for (j = 0; j < nd->nnb; j++) {
    const sphstab__nb *nb = &nd->nb[j];
    double pa, vers, sn;
    entry_phase(d, theta, nb->e, &pa, &vers, &sn);
    for (a = 0; a < d; a++)
      out->t[a] += sn * nb->G[a];
    for (p = 0; p < 6; p++) {
      out->T[p] += vers * nb->H[p];
      out->V[p] -= vers * nb->V[p];
    }
    out->kabs += vers * nb->habs;
    out->tabs += fabs(sn) * nb->gabs;
    /* The phase itself is rounded to about 4 eps pa, which moves 2 sin phi
     * by twice that and 2 (1 - cos phi) by 2 |sin phi| times that.  Where
     * sin(k.x_j) should vanish (zone-boundary modes), t is this noise, and
     * the round-off rule must see it. */
    out->terr += 8.0 * DBL_EPSILON * pa * nb->gabs;
    out->kerr += 4.0 * DBL_EPSILON * pa * fabs(sn) * nb->habs;
    if (remedy)
      remedy_entry(nd, j, pa, vers, sn, x);
  }
  for (j = 0; j < nd->nfirst; j++) {
    double ph = 0.0, sa;
    for (a = 0; a < d; a++)
      ph += theta[a] * nd->first[j][a];
    sa = sin(0.5 * ph);
    out->phi += 2.0 * sa * sa;
  }
  out->phi /= (double)(nd->nfirst > 0 ? nd->nfirst : 1);
  out->sx = sin(theta[0]);
  out->sxerr = 4.0 * DBL_EPSILON * fabs(theta[0]);
}

int sphstab__table_mode(const sphstab_scene *s, const sphstab__ksums *u, const sphstab__kxsums *x,
                        sphstab__mode *md)
{
  int d = s->nd->d, a, b;
  double m = s->q.mass, dscale, derr, delta[3];
  int continuity = s->p.density == SPHSTAB_DENSITY_CONTINUITY;
  if (s->solid)
    return sphstab__solid_mode(s, u, x, md);
  md->d = d;
  md->continuity = continuity;
  md->chi = 1.0;
  md->general = 0;
  md->ns = 0;
  md->phi = u->phi;
  sphstab__density_response(s, u, delta, &dscale, &derr);
  for (a = 0; a < d; a++) {
    md->t[a] = u->t[a];
    md->p[a] = m * u->t[a];
    md->N[a] = s->aq * u->t[a];
    md->lim[a] = 0.0;
    for (b = 0; b < d; b++) {
      md->K[a * d + b] = s->aT * u->T[sphstab__pk(a, b)];
      md->M[a * d + b] = md->K[a * d + b] + s->aq * u->t[a] * delta[b];
      md->R[a * d + b] = s->visc_on ? s->aR * u->V[sphstab__pk(a, b)] : 0.0;
    }
  }
  /* The round-off rule: sphstab__zero_tol of the magnitudes of the terms
   * (each rounded a few eps from exact data), and 8 times the error the
   * phases' rounding causes, which is not relative to those magnitudes
   * (the product of two sines that should vanish is noise times noise). */
  md->tol =
      sphstab__zero_tol(s->nd->nnb) * (fabs(s->aT) * u->kabs + fabs(s->aq) * u->tabs * dscale) +
      8.0 * (fabs(s->aT) * u->kerr +
             fabs(s->aq) * (u->terr * dscale + u->tabs * derr + u->terr * derr));
  md->ktol = sphstab__zero_tol(s->nd->nnb) * fabs(s->aT) * u->kabs + 8.0 * fabs(s->aT) * u->kerr;
  if (s->remedy) {
    /* The remedies (docs/theory.md): K += aTA T_AS, N += aqA t_AS, the
     * summation scheme's Ms = K + N delta^T; M = chi Ms, or with
     * continuity chi K + N (m t)^T (XSPH does not scale the density
     * terms).  Per-particle AS makes N and delta point along different
     * sums, and M is then not symmetric in 2D/3D. */
    double zt = sphstab__zero_tol(s->nd->nnb), cs = 1.0, kt, nt;
    kt = zt * fabs(s->aT) * u->kabs + 8.0 * fabs(s->aT) * u->kerr;
    nt = zt * fabs(s->aq) * u->tabs * dscale +
         8.0 * fabs(s->aq) * (u->terr * dscale + u->tabs * derr + u->terr * derr);
    if (s->as_on) {
      for (a = 0; a < d; a++) {
        md->N[a] += s->aqA * x->tA[a];
        for (b = 0; b < d; b++)
          md->K[a * d + b] += s->aTA * x->TA[sphstab__pk(a, b)];
      }
      kt += zt * fabs(s->aTA) * x->kabsA + 8.0 * fabs(s->aTA) * x->kerrA;
      nt += zt * fabs(s->aqA) * x->tabsA * dscale +
            8.0 * fabs(s->aqA) * (x->terrA * dscale + x->tabsA * derr + x->terrA * derr);
    }
    if (s->xsph_on) {
      md->chi = 1.0 - s->axn * x->xs;
      cs = fabs(md->chi) + s->axn * x->xs;
    }
    for (a = 0; a < d; a++)
      for (b = 0; b < d; b++) {
        md->Ms[a * d + b] = md->K[a * d + b] + md->N[a] * delta[b];
        md->M[a * d + b] = continuity ? md->chi * md->K[a * d + b] + md->N[a] * delta[b]
                                      : md->chi * md->Ms[a * d + b];
      }
    md->tol = continuity ? cs * kt + nt : cs * (kt + nt);
    md->ktol = cs * kt;
    md->general = d > 1 && s->aqA != 0.0;
  } else {
    memcpy(md->Ms, md->M, sizeof md->Ms);
  }
  return sphstab__mode_finish(s, md);
}

/* The source's members (source.h): every field of the mode, whatever is
 * asked. */
void sphstab__table_sums(const sphstab_scene *s, const double *theta, int all, sphstab__wsums *u)
{
  (void)all;
  sphstab__ksums_eval(s, theta, &u->table.k, &u->table.x);
}

int sphstab__table_mode_u(const sphstab_scene *s, const sphstab__wsums *u, unsigned want,
                          sphstab__mode *md)
{
  (void)want;
  return sphstab__table_mode(s, &u->table.k, &u->table.x, md);
}

int sphstab__table_mode_at(const sphstab_scene *s, const double *theta, unsigned want,
                           sphstab__mode *md)
{
  sphstab__wsums u;
  (void)want;
  sphstab__ksums_eval(s, theta, &u.table.k, &u.table.x);
  return sphstab__table_mode(s, &u.table.k, &u.table.x, md);
}
