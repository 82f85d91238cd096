/* sphstab/map.h: map cells (a map's questions of one scene, in one call) and the stress state. */
#ifndef SPHSTAB_MAP_H
#define SPHSTAB_MAP_H

#include <stddef.h>

#include "sphstab/analysis.h"
#include "sphstab/kernel.h"
#include "sphstab/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * A map is a grid of scenes; a cell is one scene evaluated at its own time
 * step dt (the dt of its parameters).  sphstab_cell_eval answers, in one
 * call, the questions a map asks of a cell, and computes only the parts
 * named in a mask, so that a map pays only for what it shows.  It only
 * reads the scene: threads may evaluate one const scene at once.  It
 * allocates nothing, except the 2D/3D searches of an every-mode cell (the
 * zone search's four doubles per grid point, freed before it returns).  It is dimension-general: a mode is a wave vector theta[dim], and
 * the fastest mode comes from sphstab_max_growth_k.
 */

/* The verdict of a cell at its own time step, by increasing danger.  Unlike
 * sphstab_verdict, which holds for every dt, it answers "is this scene
 * stable with the dt I gave?". */
typedef enum {
  SPHSTAB_CELL_STABLE = 0,  /* SPHSTAB_STABLE and dt <= dt_max: every mode bounded */
  SPHSTAB_CELL_MARGINAL,    /* SPHSTAB_MARGINAL and dt <= dt_max: a neutral mode, no
                               exponential growth (a Jordan block may drift linearly) */
  SPHSTAB_CELL_UNSTABLE_DT, /* unstable at this time step: stable or marginal for
                               dt <= dt_max, but dt > dt_max */
  SPHSTAB_CELL_UNSTABLE,    /* SPHSTAB_UNSTABLE: unstable for every dt and viscosity */
  SPHSTAB_CELL_COUNT
} sphstab_cell_verdict;

/* What sphstab_cell_eval computes (a mask); SPHSTAB_CELL_VERDICT needs
 * dt_max, so it sets the dt_max part as well. */
#define SPHSTAB_CELL_VERDICT 0x1U   /* verdict, scene_verdict and dt_max */
#define SPHSTAB_CELL_DT_MAX 0x2U    /* scene_verdict and dt_max */
#define SPHSTAB_CELL_CRITERION 0x4U /* criterion and criterion_sign */
#define SPHSTAB_CELL_GROWTH 0x8U    /* theta and rate */
#define SPHSTAB_CELL_ALL 0xfU

typedef struct {
  unsigned computed;             /* the parts set (the mask, with what they need) */
  sphstab_cell_verdict verdict;  /* VERDICT: at the scene's dt */
  sphstab_verdict scene_verdict; /* VERDICT, DT_MAX: for every dt (of the mode, for one mode) */
  double dt_max;                 /* VERDICT, DT_MAX: largest stable dt; 0 when none, +inf
                                    (HUGE_VAL) when no mode limits dt */
  double criterion;              /* CRITERION: the summed-W'' criterion (sphstab_criterion) */
  int criterion_sign;            /* CRITERION: -1, 0 (zero to round-off) or +1 */
  double theta[3];               /* GROWTH (and always for one mode): the mode; dim
                                    components, the rest 0 */
  double rate;                   /* GROWTH: ln|lambda_max| / dt at the scene's dt */
} sphstab_cell;

/* Evaluate a cell of scene sc at its dt.
 *
 * theta == NULL: every mode.  scene_verdict and dt_max are those of
 * sphstab_stability; the verdict is SPHSTAB_CELL_UNSTABLE when the scene is
 * unstable, SPHSTAB_CELL_UNSTABLE_DT when dt > dt_max, else stable or
 * marginal as the scene; theta and rate are the fastest mode of
 * sphstab_max_growth_k (theta = 0, rate = 0 when every mode decays).
 *
 * theta != NULL: the one mode theta[0..dim-1] (any finite values; in 1D
 * reduced to [0, pi] by symmetry, as the _k functions do).  scene_verdict
 * is the sign of s(theta) by the library's round-off rule
 * (sphstab_s_roundoff: |s| at or below the bound is 0, marginal); dt_max
 * is that mode's limit 4 / (r + sqrt(r^2 - 4 s)) (0 for s > 0, +inf for
 * r = s = 0); the verdict follows as above; rate is
 * sphstab_growth_rate_k at theta.
 *
 * The criterion is the scene's (it does not depend on theta or dt); its
 * sign is 0 where it is zero to round-off: in 1D s(pi) has the criterion's
 * sign, and sphstab_s_roundoff at pi bounds its round-off.
 *
 * Cost: VERDICT and DT_MAX with theta == NULL are the two searches of
 * sphstab_stability (one when the scene is unstable), GROWTH those of
 * sphstab_max_growth_k; CRITERION and every single-mode part are O(n), and
 * O(1) at theta = 0 and pi.  Nothing is allocated, except by the 2D/3D
 * searches (theta == NULL in 2D/3D: the zone search's work arrays, freed
 * before it returns; ENOMEM if they cannot be had).
 *
 * SPHSTAB_OK, or EINVAL (NULL sc or cell, unknown bits in what), EDOM (a
 * theta that is not finite, or a result that is not), ENOTSUP (a part this
 * version cannot compute for the scene's dimension: the single-mode
 * verdict and the criterion's sign are 1D only until the library has a
 * round-off rule in 2D/3D), or the status of the analysis call that failed.
 * The cell is written only on success. */
int sphstab_cell_eval(const sphstab_scene *sc, const double *theta, unsigned what,
                      sphstab_cell *cell);

/* The stress state given as a stress T (positive in tension) and a sound
 * speed c, as the material constants rho0 and K of sc's equation of state:
 * with rho the uniform density of sc's estimator (sphstab_scene_density,
 * which does not depend on the material), sigma(rho) = T and
 * c^2 = -sigma'(rho) give, for the linear EOS sigma = -K (1 - rho0/rho),
 *
 *   K = c^2 rho - T,   rho0 = c^2 rho^2 / K = rho (c^2 rho / K),
 *
 * (strain 1 - rho0/rho = -T/K); for Tait, K = c^2 rho + gamma (T + P_b)
 * and rho0 = rho (K / (c^2 rho))^(1/gamma); a polytrope's stress fixes its
 * sound speed (c^2 rho = -gamma T), and then rho0 = rho, K = -T (EDOM
 * unless T < 0 and c^2 rho = -gamma T to 64 eps).  Pass them to
 * sphstab_scene_set_material.  EINVAL for NULL pointers; EDOM when T or c
 * is not finite, c <= 0, K <= 0 (no material with a positive modulus has
 * that state) or a result is not finite and positive.  Accuracy (linear):
 * K has a relative error of about eps (2 c^2 rho + |T|) / K, rho0 a few
 * eps more; the conversion is ill-conditioned only where K is small
 * against c^2 rho.  O(1). */
int sphstab_material_from_stress(const sphstab_scene *sc, double stress, double sound_speed,
                                 double *rho0, double *bulk_modulus);

/* The long-wave sound speed of the discrete scheme: c_lw = dx sqrt(-L / 2)
 * with L the limit of s(theta) / (1 - cos theta) as theta -> 0, so that a
 * long wave exp(i (k x - omega t)) of the semi-discrete scheme has
 * omega -> c_lw k; a consistent scheme has c_lw close to the material's
 * c = sqrt(K rho0) / rho.  Method: Richardson extrapolation of
 * s / (1 - cos theta), which is even and smooth in theta, from
 * theta = 1e-3 / (n + 1) and half that (n shells), where the neglected
 * term is below 1e-12 relative; s itself is formed without cancellation as
 * theta -> 0.  0 when L is zero to round-off (sphstab_s_roundoff); EDOM
 * when L > 0 beyond round-off (long waves grow: there is no speed), ENOTSUP in 2D/3D (a direction
 * would be needed), EINVAL for NULL.  O(n). */
int sphstab_long_wave_speed(const sphstab_scene *sc, double *speed);

/* The largest h/dx that a scene of kernel k accepts (NULL: the cubic) is
 * just below this value: kappa h/dx must stay below 4097, so that a scene
 * has at most 4096 shells (sphstab_scene_alloc).  NaN for a kernel with no
 * finite positive support. */
double sphstab_h_over_dx_limit(const sphstab_kernel *k);

/* An estimate of the work of a map over scenes of parameters p, in shell
 * terms (one pass of the analysis' loop over the shells: about 5 ns on the
 * machine of docs/api.md): *plan for planning a scene of p's geometry
 * (sphstab_scene_alloc or a geometry change), *cell for one
 * sphstab_cell_eval(sc, theta, what) on it (theta NULL or not, as the call
 * will have it).  A model of the library's algorithms fitted to the cubic
 * kernel (docs/api.md, "Map cells"), meant for deciding before a long
 * computation, not for timing: most scenes take 0.3 to 5 times the
 * estimate, but where every mode is neutral to round-off at hundreds of
 * shells (wendland-c6 beyond 256 shells) the searches refine round-off
 * noise and take up to 60 times longer.  EINVAL, EDOM or ENOTSUP as
 * sphstab_params_check (p.dt is not used); either output may be NULL.
 * O(1). */
int sphstab_cell_cost(const sphstab_params *p, const double *theta, unsigned what, double *plan,
                      double *cell);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_MAP_H */
