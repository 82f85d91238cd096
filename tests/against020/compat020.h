/* compat020.h: the names this tree's tests use that release 0.2.0 lacks, for tests/against020.sh only. */
#ifndef SPHSTAB_COMPAT020_H
#define SPHSTAB_COMPAT020_H

/*
 * tests/against020.sh compiles a current test with 0.2.0's include/ first
 * on the path and this header forced in (-include), and links it to
 * 0.2.0's libsphstab.a.  The test's checks are unchanged; what 0.2.0 has
 * not got is supplied here so that the rest of the test can run:
 *
 *   - sphstab_params gained the elastic solid's shear_modulus and
 *     deviatoric_prestress[9] (and, in 0.3.0, size, which no test reads).
 *     The test sees 0.2.0's struct with the two solid fields after it (an
 *     unnamed member: gcc's and clang's -fms-extensions), and every call
 *     that takes parameters passes 0.2.0 its own part.  A call given a
 *     solid (either field nonzero) is refused with SPHSTAB_ENOTSUP, naming
 *     the field, as a library without solids would refuse it, instead of
 *     answering for a fluid: such a draw then counts as the test counts a
 *     scene that cannot be planned.
 *   - SPHSTAB_INTEGRATOR_EPEC is this tree's value 3, which 0.2.0 refuses as
 *     an unknown integrator (its SPHSTAB_INTEGRATOR_COUNT).
 *   - SPHSTAB_DENSITY_DEFAULT is -1, as in this tree; 0.2.0 has no default
 *     estimator to resolve (the tests' oracles only compare against it).
 *   - sphstab_prestress_deviator and sphstab_material_from_stress_tensor
 *     (the solid's prestress helpers) answer SPHSTAB_ENOTSUP.
 * Nothing in lib/ is touched and nothing here computes an answer a test
 * checks.
 */

#include <string.h>

#define sphstab_params sphstab_params020_
#include "sphstab.h"
#undef sphstab_params

typedef struct {
  sphstab_params020_;             /* 0.2.0's fields, first: its calls read only these */
  double shear_modulus;           /* not in 0.2.0: a nonzero value is refused */
  double deviatoric_prestress[9]; /* likewise */
} sphstab_params;

#define SPHSTAB_INTEGRATOR_EPEC ((sphstab_integrator)3)
#define SPHSTAB_DENSITY_DEFAULT ((sphstab_density)-1)

typedef enum {
  SPHSTAB_PRESTRESS_UNIAXIAL,
  SPHSTAB_PRESTRESS_BIAXIAL,
  SPHSTAB_PRESTRESS_SHEAR
} sphstab_prestress;

/* The solid field of p that is set, or NULL for a fluid. */
static inline const char *c020_solid(const sphstab_params *p)
{
  int i;
  if (p->shear_modulus != 0.0)
    return "shear_modulus";
  for (i = 0; i < 9; i++)
    if (p->deviatoric_prestress[i] != 0.0)
      return "deviatoric_prestress";
  return NULL;
}

static inline const sphstab_params020_ *c020_base(const sphstab_params *p)
{
  return p == NULL ? NULL : (const sphstab_params020_ *)(const void *)p;
}

static inline void c020_params_init(sphstab_params *p)
{
  memset(p, 0, sizeof *p);
  (sphstab_params_init)((sphstab_params020_ *)(void *)p);
}

static inline int c020_params_check_field(const sphstab_params *p, const char **field,
                                          const char **reason)
{
  const char *s = p == NULL ? NULL : c020_solid(p);
  if (s != NULL) {
    if (field != NULL)
      *field = s;
    if (reason != NULL)
      *reason = "0.2.0 has no elastic solid (tests/against020/compat020.h)";
    return SPHSTAB_ENOTSUP;
  }
  return (sphstab_params_check_field)(c020_base(p), field, reason);
}

static inline int c020_params_check(const sphstab_params *p)
{
  return c020_params_check_field(p, NULL, NULL);
}

static inline sphstab_scene *c020_scene_alloc(const sphstab_params *p, int *status)
{
  if (p != NULL && c020_solid(p) != NULL) {
    if (status != NULL)
      *status = SPHSTAB_ENOTSUP;
    return NULL;
  }
  return (sphstab_scene_alloc)(c020_base(p), status);
}

static inline int c020_scene_set_params(sphstab_scene *sc, const sphstab_params *p)
{
  if (p != NULL && c020_solid(p) != NULL)
    return SPHSTAB_ENOTSUP;
  return (sphstab_scene_set_params)(sc, c020_base(p));
}

static inline int c020_scene_get_params(const sphstab_scene *sc, sphstab_params *p)
{
  if (p != NULL)
    memset(p, 0, sizeof *p);
  return (sphstab_scene_get_params)(sc, (sphstab_params020_ *)(void *)p);
}

static inline int c020_stable_intervals(const sphstab_params *p, sphstab_axis axis, double lo,
                                        double hi, double *bounds, size_t cap, size_t *n)
{
  if (p != NULL && c020_solid(p) != NULL)
    return SPHSTAB_ENOTSUP;
  return (sphstab_stable_intervals)(c020_base(p), axis, lo, hi, bounds, cap, n);
}

static inline int c020_cell_cost(const sphstab_params *p, const double *theta, unsigned what,
                                 double *plan, double *cell)
{
  if (p != NULL && c020_solid(p) != NULL)
    return SPHSTAB_ENOTSUP;
  return (sphstab_cell_cost)(c020_base(p), theta, what, plan, cell);
}

static inline sphstab_sim *c020_sim_alloc(const sphstab_params *p, size_t n, sphstab_boundary b,
                                          int *status)
{
  if (p != NULL && c020_solid(p) != NULL) {
    if (status != NULL)
      *status = SPHSTAB_ENOTSUP;
    return NULL;
  }
  return (sphstab_sim_alloc)(c020_base(p), n, b, status);
}

static inline int c020_sim_min_size(const sphstab_params *p, sphstab_boundary b, size_t *n)
{
  if (p != NULL && c020_solid(p) != NULL)
    return SPHSTAB_ENOTSUP;
  return (sphstab_sim_min_size)(c020_base(p), b, n);
}

static inline int sphstab_prestress_deviator(sphstab_prestress kind, int dim, const double *n,
                                             double s, double *dev)
{
  (void)kind, (void)dim, (void)n, (void)s, (void)dev;
  return SPHSTAB_ENOTSUP;
}

static inline int sphstab_material_from_stress_tensor(const sphstab_scene *sc, const double *sig,
                                                      double c, double *rho0, double *K,
                                                      double *dev)
{
  (void)sc, (void)sig, (void)c, (void)rho0, (void)K, (void)dev;
  return SPHSTAB_ENOTSUP;
}

#define sphstab_params_init c020_params_init
#define sphstab_params_check c020_params_check
#define sphstab_params_check_field c020_params_check_field
#define sphstab_scene_alloc c020_scene_alloc
#define sphstab_scene_set_params c020_scene_set_params
#define sphstab_scene_get_params c020_scene_get_params
#define sphstab_stable_intervals c020_stable_intervals
#define sphstab_cell_cost c020_cell_cost
#define sphstab_sim_alloc c020_sim_alloc
#define sphstab_sim_min_size c020_sim_min_size

#endif /* SPHSTAB_COMPAT020_H */
