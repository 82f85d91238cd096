/* material.h: the scalar layer of a plan: the material's coefficients of a scene in its units (not installed). */
#ifndef SPHSTAB_MATERIAL_H
#define SPHSTAB_MATERIAL_H

#include <math.h>
#include "core/internal.h"
#include "core/num.h"
#include "plan/solid.h"
#include "scheme/eos.h"
#include "scheme/forms.h"

/* The coefficients for the parameters p (form, density, alpha, EOS,
 * remedies; as_on, xsph_on: the remedies the geometry planned), the mass
 * m, smoothing length h, uniform density rho, rho0, K and the background
 * pressure pb in scene units: T, c and sigma' from sphstab__eos_state,
 * g = sigma' / rho^2 - c_b T / rho^3 with c_T, c_b of the form (forms.h), and the
 * products the two mode sources use: aK, aP, aV (the 1D shells) and
 * M = aT T + aq t delta^T, R = aR V (the neighbour table).  The remedies' scalars: with
 * kappa(T) = -eps in tension, +eps_c in compression (0 at T = 0 exactly,
 * where R is not differentiable: the kink of the switch), R0 = kappa T /
 * rho^2, Rp = dR/drho (0 when frozen), aKA = 4 m R0, aPA, ax = 2 eps_x m /
 * rho (1D), aTA = 2 m R0, aqA = m Rp, axn = eps_x m / rho (the table).  One
 * division; the rest multiplications by 1/rho (the per-state cost of a map
 * over the stress state).  Callers check that the results are finite. */
static inline void sphstab__coefs_eval(const sphstab_params *p, int as_on, int xsph_on, double m,
                                       double h, double rho, double rho0, double K, double pb,
                                       sphstab__coefs *o)
{
  const sphstab__form_type *f = sphstab__form_get(p->form);
  double ir = 1.0 / rho, ir2 = ir * ir, dsig;
  sphstab__eos_state(p, rho, ir, rho0, K, pb, &o->T, &o->c, &dsig);
  o->pb = pb;
  o->dsig = dsig;
  o->cT = f->c_T;
  o->g = dsig * ir2 - f->c_b * o->T * ir2 * ir;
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
    o->aPA =
        p->density == SPHSTAB_DENSITY_NEIGHBOUR ? -2.0 * o->Rp * rho * rho : 4.0 * m * m * o->Rp;
    o->aTA = 2.0 * m * o->R0;
    o->aqA = m * o->Rp;
  }
  if (xsph_on) {
    o->ax = p->xsph_epsilon * 2.0 * m * ir;
    o->axn = p->xsph_epsilon * m * ir;
  }
}

/* The shells' per-call constants of a scene whose geometry (ztol,
 * kabs_max, s1abs_max), q.density, visc_on and coefficients are formed
 * (struct sphstab_scene's ubk, ubp and sums): the bounds of the largest
 * round-off scales over theta times the rule's factor and 1.02, ubk for
 * the kernel term and ubp for the stress term (to be multiplied by
 * |sin theta| with the neighbour density), and the sums: the stress
 * term's always, the kernel term's unless aK = 0, the viscous term's with
 * viscosity (the flags of analysis/shells.h). */
static inline void sphstab__shells_consts(sphstab_scene *s)
{
  s->ubk = 1.02 * s->ztol * fabs(s->aK) * s->kabs_max;
  s->ubp = 1.02 * s->ztol * fabs(s->aP) *
           (s->q.density == SPHSTAB_DENSITY_NEIGHBOUR ? s->s1abs_max : s->s1abs_max * s->s1abs_max);
  s->sums = SPHSTAB__SUM_PRESS | (s->aK != 0.0 ? SPHSTAB__SUM_KERN : 0u) |
            (s->visc_on ? SPHSTAB__SUM_VISC : 0u);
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
  if (s->solid)
    s->sd = o->sd;
}

/* 2^-ec as a double, the rates' way out of a scene of time exponent ec (0
 * when out of range: sphstab__unscale_by then takes the long way). */
static inline double sphstab__to_rate(int ec)
{
  return ec > -1000 && ec < 1000 ? sphstab__ldexp(1.0, -ec) : 0.0;
}

/* Write the material layer of a scalar plan into s: the time exponent
 * ec, rho0, K and dt in scene units and the coefficients co. */
static inline void sphstab__material_store(sphstab_scene *s, int ec, double qrho0, double qK,
                                           double qdt, const sphstab__coefs *co)
{
  s->q.rho0 = qrho0;
  s->q.bulk_modulus = qK;
  s->q.dt = qdt;
  s->q.background_pressure = co->pb;
  s->ec = ec;
  s->to_rate = sphstab__to_rate(ec);
  sphstab__coefs_store(s, co);
  sphstab__shells_consts(s);
}

/* The material layer of the scalar plan, for scene.c's plan_scalars and
 * the many-states batch (the same operations, so the same bits): for the
 * state (rho0, K) of a scene with the length exponent s->ea, the mass
 * exponent eb, and m, h and the uniform density rho in scene units, the
 * time exponent *ec, rho0, K and dt in scene units and the coefficients
 * (with the background pressure in scene units, co->pb), the time unit
 * from the EOS's own sound speed.  SPHSTAB_EDOM
 * when a scaled input is not a normal double (the background pressure:
 * when it overflows), when c is not positive, or when a coefficient or the
 * bounds on |s| and |r| over theta are not finite: |1 - cos j theta| <=
 * 2 j^2, |S1 sin theta| and S1^2 are below lw_pabs / 2 (the AS sums
 * likewise), and |r| <= 2 aV sum |vis_j|; they are not finite when a shell
 * value is not (C_1 / h^3 overflowing even in scene units), and then
 * neither is some s or r.  (The roots handle any dt: core/roots.h.) */
static inline int sphstab__material_plan(const sphstab_scene *s, const sphstab_params *p, int eb,
                                         double m, double h, double rho, double rho0, double K,
                                         int *ec, double *qrho0, double *qK, double *qdt,
                                         sphstab__coefs *co)
{
  int d = p->dim, ea = s->ea, e, rho0_normal;
  double sb, rb, pb = 0.0, nan_if_not_finite;
  *qrho0 = sphstab__ldexp(rho0, d * ea - eb);
  rho0_normal = sphstab__normal(*qrho0);
  /* The time unit from the EOS's own sound speed (its excess over the
   * linear EOS's K rho0 / rho^2, at rho / rho0 in scene units). */
  e = sphstab__unit_ec(ea, eb, d, rho0, K,
                       rho0_normal ? sphstab__eos_unit_excess(p, rho, *qrho0) : 0);
  *ec = e;
  *qK = sphstab__ldexp(K, 2 * e - eb - (2 - d) * ea);
  *qdt = sphstab__ldexp(p->dt, -e);
  if (!rho0_normal || !sphstab__normal(*qK) || !sphstab__normal(*qdt))
    return SPHSTAB_EDOM;
  if (p->background_pressure != 0.0) {
    /* A pressure: the unit of K.  Below the unit's 2^-1022 it is kept as
     * the subnormal (or 0) it becomes: its weight in the stress is below
     * 1e-300 of the unit's, and no answer sees its lost bits. */
    pb = sphstab__ldexp(p->background_pressure, 2 * e - eb - (2 - d) * ea);
    if (!sphstab__finite(pb))
      return SPHSTAB_EDOM;
  }
  sphstab__coefs_eval(p, s->as_on, s->xsph_on, m, h, rho, *qrho0, *qK, pb, co);
  if (s->solid) { /* (p's: a re-plan that changes it plans a new geometry, plan/scene.c) */
    /* G and S0 are stresses: the unit of K. */
    double qS0[9], qG = sphstab__ldexp(p->shear_modulus, 2 * e - eb - (2 - d) * ea);
    int i, st;
    for (i = 0; i < 9; i++)
      qS0[i] = sphstab__ldexp(p->deviatoric_prestress[i], 2 * e - eb - (2 - d) * ea);
    if ((st = sphstab__solid_coefs(p, s->as_on, m, rho, co->T, co->dsig, qG, qS0, &co->sd)) !=
        SPHSTAB_OK)
      return st;
  }
  sb = 3.0 * (fabs(co->aK) * s->lw_kabs + fabs(co->aP) * s->lw_pabs);
  if (s->as_on)
    sb += 3.0 * (fabs(co->aKA) * s->lw_kasabs + fabs(co->aPA) * s->lw_pasabs);
  rb = 2.0 * co->aV * s->vabs;
  /* x - x is 0 for a finite x and NaN for any other, and a NaN stays in
   * the sum: one test, without a branch per value, for the eleven. */
  nan_if_not_finite = (co->T - co->T) + (co->c - co->c) + (co->g - co->g) + (co->aK - co->aK) +
                      (co->aP - co->aP) + (co->aV - co->aV) + (sb - sb) + (rb - rb) +
                      (co->R0 - co->R0) + (co->Rp - co->Rp) + (co->ax - co->ax);
  if (!(nan_if_not_finite == 0.0) || !(co->c > 0.0))
    return SPHSTAB_EDOM;
  return SPHSTAB_OK;
}

#endif
