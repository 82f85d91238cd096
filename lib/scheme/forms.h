/* forms.h: the momentum forms as a table: what each contributes to the analysis (c_T, c_b) and to the integrator's pair factor (not installed). */
#ifndef SPHSTAB_FORMS_H
#define SPHSTAB_FORMS_H

#include "core/internal.h"

/*
 * One row per sphstab_form value (forms.c), read by the scene's plan and
 * the integrator alike.  The pair force is a_I = sum_J m F_IJ dW/dx_I with
 * (docs/theory.md section 1)
 *
 *   F_IJ = (sigma_J + own sigma_I) / D_IJ + Q_IJ / (rho_I rho_J),
 *
 * D_IJ = rho^2 of the uniform state when the form is frozen (paper), each
 * stress over its own density squared when it is squared (symmetric),
 * rho_I rho_J otherwise.  Linearised about the uniform state the form
 * contributes c_T, the factor of the term in which the kernel gradient is
 * perturbed at constant stress (c_T = 1 + own), and b = -c_b T / rho^3, the
 * density derivative of F_IJ that joins sigma'/rho^2 in the term in which
 * the stress is perturbed (0 for frozen denominators and for the
 * difference, whose stresses cancel in the uniform state).
 */
typedef struct {
  const char *name; /* as the CLI and the bindings spell it */
  double c_T, c_b;
  double own;  /* the coefficient of sigma_I in F_IJ: 0, or 1 (symmetric), -1 (difference) */
  int frozen;  /* denominators, and rho c of the viscosity, at the uniform state (paper) */
  int squared; /* sigma_I / rho_I^2 + sigma_J / rho_J^2 (symmetric) */
} sphstab__form_type;

/* The number of forms (sphstab_form has no _COUNT of its own). */
#define SPHSTAB__FORM_COUNT ((int)SPHSTAB_FORM_DIFFERENCE + 1)

/* The rows (forms.c), and the row of f, or NULL for a value out of range
 * (inline: the plan reads it for every stress state of a map). */
SPHSTAB_HIDDEN extern const sphstab__form_type sphstab__forms[SPHSTAB__FORM_COUNT];
static inline const sphstab__form_type *sphstab__form_get(sphstab_form f)
{
  return (unsigned)f < (unsigned)SPHSTAB__FORM_COUNT ? &sphstab__forms[f] : NULL;
}

/* F_IJ and F_JI of a pair (the integrator's): stresses si, sj, the viscous
 * term q, densities ri, rj, and rb2 = 1 / rho^2 of the uniform state (used
 * by a frozen form).  The operations are those of each form's own formula,
 * so that a table-driven pair loop gives the bits of a hand-written one. */
static inline void sphstab__form_pair(const sphstab__form_type *f, double si, double sj, double q,
                                      double ri, double rj, double rb2, double *fij, double *fji)
{
  if (f->frozen) {
    *fij = (sj + q) * rb2;
    *fji = (si + q) * rb2;
  } else if (f->squared) {
    *fij = *fji = si / (ri * ri) + sj / (rj * rj) + q / (ri * rj);
  } else if (f->own == 0.0) {
    *fij = (sj + q) / (ri * rj);
    *fji = (si + q) / (ri * rj);
  } else {
    *fij = (sj + f->own * si + q) / (ri * rj);
    *fji = (si + f->own * sj + q) / (ri * rj);
  }
}

#endif
