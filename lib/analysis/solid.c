/* solid.c: the elastic solid's mode from the neighbour table's sums (every dimension): the tensor pair factors, the stress block's rows Ns and P, and the effective stiffness S_eff = M + Ns P. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "analysis/source.h"
#include "core/eig.h"
#include "plan/solid.h"

/*
 * docs/theory.md, "The elastic solid".  A mode u e^{ik.X}, with drho =
 * i zeta e^{ik.X} and the deviatoric stress dS = i Sigma e^{ik.X} (both 90
 * degrees from the displacement), has the velocity gradient L = -i (m /
 * rho) v t^T, and with the tensor coefficients of plan/solid.h
 *
 *   dv/dt     = -R v + Kx u (+ N zeta) + Ns Sigma,
 *   K         = m F0 T + 2 m R0 T_AS,   N = m (q t + Rr t_AS),
 *   Kx        = K + N (m t)^T (summation; K with continuity),
 *   Ns Sigma  = (m / rho^2) (Sigma t + DG[Sigma] t_AS),
 *   dSigma/dt = P v = -(m / rho) [2G (sym(v t^T) - (t.v) I / 3) + A S0 - S0 A],
 *               A = (v t^T - t v^T) / 2,
 *
 * products being matrix products.  The acceleration sees (u, zeta, Sigma)
 * only through q = Kx u + N zeta + Ns Sigma, and dq/dt = S_eff v with
 * S_eff = Kx (+ N (m t)^T) + Ns P: the mode's M, on which the integrators'
 * rows work as on a fluid's.  Sigma's components, diagonal first, are
 * those of plan/solid.h; an off-diagonal component c = (a, b) stands for
 * e_a e_b^T + e_b e_a^T.  M is symmetric without a deviatoric prestress
 * and per-particle artificial stress (the shear term is -(m^2 / rho^3) G
 * (|t|^2 I + t t^T / 3)); otherwise the general path.  The round-off rule
 * is the fluid's (neighbours.c) with the matrices' row norms in place of
 * the scalars, and the products of two sums (N delta^T and Ns P) bounded
 * through the computed |t| and t's error rather than t's magnitudes
 * (tol_products below); an imaginary part of an eigenvalue of S_eff below
 * 1e-7 |S_eff| is taken as the splitting of a defective pair by round-off
 * (it splits like sqrt(eps)), not as flutter.
 */

/* The round-off of the terms of M that are products of two lattice sums,
 * N delta^T and Ns P (scales: neighbours.c's; the rule's factor 8).  The
 * computed t^ = t + e is off by |e| <= et = (zt / 16) tabs + terr: the
 * sum's rounding, (n + 4) u tabs (u = eps / 2, zt = 16 (n + 4) u), and the
 * phases' error; t_AS^ by eA likewise, delta^ by ed = (zt / 16) dscale +
 * derr.  A product B(a, b) of two sums, linear in each (Ns from t and
 * t_AS, P from t; N from t and t_AS, delta^T from t), obeys |B(a, b)| <=
 * c q(a) |b| in row norm with the rule's constants: for Ns P, c = ps =
 * ns w (4G + 2 |S0|) (ns = m / rho^2, w = m / rho) and q(a) = 2 |a| + dgn
 * |a_AS|, since |Ns(a)| <= ns q(a) (dgn: DG's row norm over every
 * component, plan/solid.c) and |P(b)| <= w (4G + 2 |S0|) |b| (2G |dev| <=
 * 2 sqrt(3) G |b|, |A S0 - S0 A| <= 2 |S0| |b|); for N delta^T, aqn |a|
 * |b| + aqAn |a_AS| |b| (its row norm |N|_inf |delta|_1 is within sqrt(d)
 * of that: the factor 8 covers it).  Exactly,
 *
 *   B(t^, t^) - B(t, t) = B(e, t^) + B(t, e),
 *
 * so the error is at most c (q(e) |t^| + q(t) |e|) <= c (eq tau + q et),
 * eq = 2 et + dgn eA, q = 2 tau + dgn tauA, for any tau >= |t^|, |t|:
 * tau = min(|t^| + et, tabs) (tabs > |t^| by far: each gabs_j is |W'_j|
 * plus the kernel's largest |W'|), tauA likewise.  The product's own
 * rounding, a few eps of c q |t^|, is within the (zt / 16) parts.  Where
 * t does not cancel (tau = tabs) this is the rule's bound before, zt c
 * tabs tq + 8 c (terr tq + tabs te) (tq = 2 tabs + dgn tabsA, te = 2 terr
 * + dgn terrA), without its 8 c terr te (but for dgn, which took one
 * component's rows, up to d times less); where it does (|t| << tabs near a
 * zone corner, t(K) = 0 with every term of the sum nonzero) it falls with
 * |t^| to 2 c et^2, t(K)'s noise squared; c zt tabs^2 was 400 to 6e9
 * times this at 1e-4 .. 1e-8 from the corners of tests/test_solid_tol.c,
 * and called their decaying modes marginal. */
static double tol_products(const sphstab_scene *s, const sphstab__ksums *u,
                           const sphstab__kxsums *x, const double *delta, double dscale,
                           double derr, double zt)
{
  const sphstab__solidc *sd = &s->sd;
  int d = s->nd->d, as = s->as_on && x != NULL, a;
  double z = zt / 16.0, tn = 0.0, tnA = 0.0, dn = 0.0, et, eA = 0.0, ed, tau, tauA = 0.0, taud;
  double ps = sd->ns * sd->w * (4.0 * sd->G + 2.0 * sd->S0n), tol;
  for (a = 0; a < d; a++) {
    tn += u->t[a] * u->t[a];
    dn += delta[a] * delta[a];
    if (as)
      tnA += x->tA[a] * x->tA[a];
  }
  et = z * u->tabs + u->terr;
  ed = z * dscale + derr;
  tau = fmin(sqrt(tn) + et, u->tabs);
  taud = fmin(sqrt(dn) + ed, dscale);
  if (as) {
    eA = z * x->tabsA + x->terrA;
    tauA = fmin(sqrt(tnA) + eA, x->tabsA);
  }
  /* N delta^T = (aq t + aqA tA) delta^T, then Ns P. */
  tol = 8.0 * sd->aqn * (et * taud + tau * ed);
  if (as)
    tol += 8.0 * sd->aqAn * (eA * taud + tauA * ed);
  tol += 8.0 * ps * ((2.0 * et + sd->dgn * eA) * tau + (2.0 * tau + sd->dgn * tauA) * et);
  return tol;
}

/* C += A B with B symmetric packed (d x d). */
static void matmul_packed(int d, const double *A, const double *B, double *C)
{
  int a, b, c;
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      double sum = 0.0;
      for (c = 0; c < d; c++)
        sum += A[a * d + c] * B[sphstab__pk(c, b)];
      C[a * d + b] += sum;
    }
}

/* The rows Ns (d x ns) and P (ns x d) of the stress block at t (and t_AS). */
static void stress_block(const sphstab_scene *s, const double *t, const double *tA,
                         sphstab__mode *md)
{
  const sphstab__solidc *sd = &s->sd;
  int d = md->d, ns = md->ns, c, a, b, k, e;
  for (c = 0; c < ns; c++) {
    double dg[3] = {0, 0, 0};
    sphstab__solid_pair(d, c, &a, &b);
    if (sd->dg)
      sphstab__matvec(d, sd->DGE[c], tA, dg);
    for (e = 0; e < d; e++) {
      /* (E_c t)_e: E_c = e_a e_b^T (+ e_b e_a^T off the diagonal). */
      double et = (e == a ? t[b] : 0.0) + (a != b && e == b ? t[a] : 0.0);
      md->Ns[e * ns + c] = sd->ns * (et + dg[e]);
    }
    for (k = 0; k < d; k++) {
      /* v = e_k: sym(v t^T)_ab - delta_ab t_k / 3 and (A S0 - S0 A)_ab
       * with A = (e_k t^T - t e_k^T) / 2. */
      double sym = 0.5 * ((a == k ? t[b] : 0.0) + (b == k ? t[a] : 0.0));
      double dev = sym - (a == b ? t[k] / 3.0 : 0.0), jau = 0.0;
      int l;
      for (l = 0; l < d; l++) {
        double Aal = 0.5 * ((a == k ? t[l] : 0.0) - (l == k ? t[a] : 0.0));
        double Alb = 0.5 * ((l == k ? t[b] : 0.0) - (b == k ? t[l] : 0.0));
        jau += Aal * sd->S0[l * d + b] - sd->S0[a * d + l] * Alb;
      }
      md->P[c * d + k] = -sd->w * (2.0 * sd->G * dev + jau);
    }
  }
}

int sphstab__solid_mode(const sphstab_scene *s, const sphstab__ksums *u, const sphstab__kxsums *x,
                        sphstab__mode *md)
{
  const sphstab__solidc *sd = &s->sd;
  int d = s->nd->d, a, b, c, as = s->as_on && x != NULL;
  int continuity = s->p.density == SPHSTAB_DENSITY_CONTINUITY;
  double m = s->q.mass, delta[3], dscale, derr, zt = sphstab__zero_tol(s->nd->nnb);
  double tA[3] = {0, 0, 0}, kt;
  md->d = d;
  md->continuity = continuity;
  md->chi = 1.0;
  md->ns = s->ns;
  md->phi = u->phi;
  sphstab__density_response(s, u, delta, &dscale, &derr);
  if (as)
    memcpy(tA, x->tA, sizeof tA);
  memset(md->K, 0, sizeof md->K);
  matmul_packed(d, sd->aT, u->T, md->K);
  if (as)
    matmul_packed(d, sd->aTA, x->TA, md->K);
  sphstab__matvec(d, sd->aq, u->t, md->N);
  if (as) {
    double nA[3];
    sphstab__matvec(d, sd->aqA, tA, nA);
    for (a = 0; a < d; a++)
      md->N[a] += nA[a];
  }
  for (a = 0; a < d; a++) {
    md->t[a] = u->t[a];
    md->p[a] = m * u->t[a];
    md->lim[a] = 0.0;
    for (b = 0; b < d; b++) {
      md->Ms[a * d + b] = md->K[a * d + b] + md->N[a] * delta[b];
      md->R[a * d + b] = s->visc_on ? s->aR * u->V[sphstab__pk(a, b)] : 0.0;
    }
  }
  stress_block(s, u->t, tA, md);
  for (a = 0; a < d; a++)
    for (b = 0; b < d; b++) {
      double sum = continuity ? md->K[a * d + b] + md->N[a] * md->p[b] : md->Ms[a * d + b];
      for (c = 0; c < md->ns; c++)
        sum += md->Ns[a * md->ns + c] * md->P[c * d + b];
      md->M[a * d + b] = sum;
    }
  /* The round-off rule (neighbours.c's, with row norms for the scalars;
   * the products of two sums by tol_products). */
  kt = zt * sd->aTn * u->kabs + 8.0 * sd->aTn * u->kerr;
  if (as)
    kt += zt * sd->aTAn * x->kabsA + 8.0 * sd->aTAn * x->kerrA;
  md->tol = kt + tol_products(s, u, x, delta, dscale, derr, zt);
  md->ktol = kt;
  md->general = d > 1 && (sd->S0n != 0.0 || sd->dg);
  md->nomega = 0;
  return sphstab__mode_finish(s, md);
}
