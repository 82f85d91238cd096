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
 * zone search's four doubles per grid point, freed before it returns, and
 * on a scene's first search its zone grid, kept by the scene).  It is
 * dimension-general: a mode is a wave vector theta[dim], and the fastest
 * mode comes from sphstab_max_growth_k.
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
  SPHSTAB_CELL_UNSTABLE,    /* SPHSTAB_UNSTABLE: unstable for every dt and viscosity (S not
                               symmetric: at this viscosity, however small dt) */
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
  int boundary_grows;            /* CRITERION: 1 when a zone-boundary mode of the criterion
                                    (theta = pi in 1D) grows for every dt, else 0; -1 when not
                                    computed (below) */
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
 * is that mode's limit under the scene's integrator, the closed form of
 * sphstab_dt_max for the one mode (leapfrog 4 / (r + sqrt(r^2 - 4 s)),
 * KDK 2 / (r + sqrt(r^2 - s)); PEC and EPEC 0 for an undamped mode), 0
 * for s > 0 and +inf for r = s = 0; the verdict follows as above; rate is
 * sphstab_growth_rate_k at theta.
 *
 * The criterion is the scene's (it does not depend on theta or dt); its
 * sign is 0 where it is zero to round-off: in 1D s(pi) has the criterion's
 * sign, and sphstab_s_roundoff at pi bounds its round-off.
 * boundary_grows says whether one of the criterion's modes grows for
 * every dt.  Where S is symmetric (1D; in 2D/3D a fluid or solid without
 * per-particle artificial stress, the solid without deviatoric prestress)
 * or without viscosity it is criterion_sign > 0, by the theory.  With
 * viscosity and S not symmetric the damping decides (it can stabilise a
 * mode of positive criterion and make one of criterion 0 or below grow),
 * so it is each mode's own verdict: 1 when one of them is
 * SPHSTAB_UNSTABLE, as the single-mode scene_verdict below gives it (one
 * such verdict per mode, in those scenes only).
 *
 * Cost: with theta == NULL, VERDICT and DT_MAX (with GROWTH or without)
 * are one search over every mode, sphstab_stability's (the scene's kept
 * answers when it has them, else run and kept), from which GROWTH is
 * read; GROWTH alone is sphstab_max_growth_k (the same kept search);
 * CRITERION and every
 * single-mode part are O(n), and O(1) at theta = 0 and pi.  Nothing is
 * allocated, except by the 2D/3D searches (theta == NULL in 2D/3D: the
 * zone search's work arrays, freed before it returns; ENOMEM if they
 * cannot be had).
 *
 * In 2D/3D the single-mode verdict is the sign of the largest eigenvalue
 * of S(theta) by the same round-off rule applied to the eigenvalues, and
 * the criterion's sign comes from the criterion's own bound (docs/api.md,
 * "Map cells").
 *
 * SPHSTAB_OK, or EINVAL (NULL sc or cell, unknown bits in what), EDOM (a
 * theta that is not finite, or a result that is not), ENOMEM (the work
 * arrays of a 2D/3D search), or the status of the analysis call that
 * failed.  The cell is written only on success. */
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

/* A total stress tensor sigma (row-major 3 x 3, positive in tension) and a
 * sound speed c as the material of sc: the isotropic part sigma_iso =
 * tr(sigma) / 3 through sc's equation of state as
 * sphstab_material_from_stress gives rho0 and K, and the deviator
 * sigma - sigma_iso I, in the shape sc's dimension reads, into
 * deviatoric (for sphstab_params.deviatoric_prestress): 1D (uniaxial
 * strain) [0] = xx - sigma_iso, the rest 0 (sigma's yy and zz, the lateral
 * stresses, count through the trace); 2D (plane strain: the caller's zz is
 * part of sigma) xx, xy = yx, yy and zz = -(xx + yy), xz and yz 0; 3D all
 * nine.  sigma must be finite and symmetric to 64 eps of its largest
 * entry, and its entries that the dimension does not read 0 (1D: the
 * off-diagonal ones; 2D: xz and yz), else EDOM; EDOM too for a deviator
 * entry that is not representable (beyond DBL_MAX); the rest as
 * sphstab_material_from_stress (EINVAL for NULL; nothing written on
 * failure). */
int sphstab_material_from_stress_tensor(const sphstab_scene *sc, const double sigma[9],
                                        double sound_speed, double *rho0, double *bulk_modulus,
                                        double deviatoric[9]);

/* The kinds of a prestress given by a unit axis n and a magnitude s: the
 * total stress before its isotropic part is taken out (positive in
 * tension). */
typedef enum {
  SPHSTAB_PRESTRESS_NONE = 0, /* no prestress */
  SPHSTAB_PRESTRESS_UNIAXIAL, /* s n n^T */
  SPHSTAB_PRESTRESS_BIAXIAL,  /* s (I - n n^T): equal stress in the plane normal to n */
  SPHSTAB_PRESTRESS_SHEAR,    /* s (n m^T + m n^T), m: n turned by 90 degrees about z
                                 (about x when n is along z); 2D and 3D */
  SPHSTAB_PRESTRESS_COUNT
} sphstab_prestress;

/* The deviator sigma - tr(sigma) I / 3 of the total stress sigma of kind
 * along axis[0 .. dim-1] (any nonzero length: it is normalised) with
 * magnitude s, in the shape of sphstab_params.deviatoric_prestress for
 * dim: 1D [0] = xx, the rest 0; 2D the in-plane block and zz = -(xx + yy)
 * (plane strain), xz and yz 0; 3D all nine; every entry 0 for
 * SPHSTAB_PRESTRESS_NONE.  The isotropic part is the state's own (a strain
 * or sphstab_material_from_stress).  The checks in this order: EINVAL for
 * NULL pointers, an unknown kind or dim outside 1 .. 3; ENOTSUP for shear
 * in 1D; EDOM for an axis of zero or non-finite length or a non-finite
 * magnitude.  Nothing is written on failure.  O(1). */
int sphstab_prestress_deviator(sphstab_prestress kind, int dim, const double *axis,
                               double magnitude, double deviatoric[9]);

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

/* The largest h/dx that a 1D scene of kernel k accepts (NULL: the cubic)
 * is just below this value: kappa h/dx must stay below 4097, so that a
 * scene has at most 4096 shells (sphstab_scene_alloc; 2D and 3D scenes
 * stop at kappa h/dx 64 and 12, their neighbour tables' bound).  NaN for a kernel with no
 * finite positive support. */
double sphstab_h_over_dx_limit(const sphstab_kernel *k);

/* An estimate of the work of a map over scenes of parameters p, in units of
 * 5 ns (one pass of the 1D shell loop on the machine of 0.1.0, kept as the
 * unit): *plan for planning a scene of p's geometry (sphstab_scene_alloc
 * or a geometry change, with the 2D/3D zone grid of its first search over
 * every mode when theta is NULL; a scene asked single modes plans none),
 * *cell for one sphstab_cell_eval(sc, theta, what) on it
 * (theta NULL or not, as the call will have it).  It is the map plan's
 * cost model (sphstab_map_plan_cost) for one scene: by dimension and
 * lattice, from the support radius kappa h/dx, in 2D/3D also by scheme
 * (viscosity, a non-symmetric S_eff, the integrator, the images of the
 * zone's wedge a prestress adds), its constants measured on
 * the machine of docs/benchmarks.md ("The map's cost model"), meant for
 * deciding before a long computation, not for timing; where every mode is
 * neutral to round-off at hundreds of shells (wendland-c6 beyond 256
 * shells) the searches refine round-off noise and take tens of times
 * longer.  EINVAL for unknown bits in what; otherwise EINVAL, EDOM or
 * ENOTSUP as sphstab_params_check (p.dt is not used); either output may
 * be NULL.  O(1), but for a prestressed 2D/3D solid, whose images come
 * from a scene of p (a neighbour table planned and freed). */
int sphstab_cell_cost(const sphstab_params *p, const double *theta, unsigned what, double *plan,
                      double *cell);

/* ------------------------------------------------------------------------ */
/* Maps: a grid of cells, planned once and evaluated over threads.          */

/*
 * A map plan (FFTW's plan once, execute many) is a template scene, one or
 * two axes and the cell questions; sphstab_map_eval fills one record per
 * cell with sphstab_cell_eval, the scene of each cell built as the
 * program sphstab-map builds it:
 *
 *   - the template's fields, with the axes' fields changed: h = x dx (the
 *     h/dx axis, in the h convention of the spec), the kernel (the kernel
 *     axis), as_epsilon, background_pressure, dt;
 *   - the state from a strain (the strain axis or spec.strain):
 *     rho0 = rho (1 - strain) with rho the estimator's uniform density
 *     (sphstab_scene_density) and K = the template's bulk_modulus;
 *   - dt = cfl h / c of the cell's own state (the CFL axis or spec.cfl >
 *     0; c = sphstab_scene_sound_speed), the DT axis' value, or the
 *     template's dt (spec.cfl = 0);
 *   - every mode (the verdict over the Brillouin zone), or one mode a cell:
 *     the mode axes (theta, a plane of the zone, |k| along a direction) or
 *     spec.theta for every cell (spec.one_mode).
 *
 * A plan is immutable once made: any number of threads may use one plan at
 * once.  The library keeps no state between calls; the plan owns only its
 * grid (its points, rounded once: SPHSTAB_MAP_MAX_AXIS doubles per axis at
 * most).  Cells are stored row-major, cell (ix, iy) at iy * nx + ix, ix
 * across (the x axis), iy down.  The grid of lo..hi in n points: point
 * i = lo (1 - i/(n-1)) + hi (i/(n-1)), the end points exact, and a point
 * within 4 ulps of a 15-digit decimal is that decimal (--hdx 0.8:3 has
 * 1.3, not 1.2999999999999998); n = 1 gives lo.
 */

/* The most points of one axis and cells of one map (a map's records take
 * sizeof(sphstab_map_cell) bytes each). */
#define SPHSTAB_MAP_MAX_AXIS 65536
#define SPHSTAB_MAP_MAX_CELLS 4194304

/* What an axis varies; the unit of its values. */
typedef enum {
  SPHSTAB_MAP_AXIS_NONE = 0,            /* no axis: one point (n 0 or 1), the values unused */
  SPHSTAB_MAP_AXIS_H_OVER_DX,           /* h/dx (> 0) in spec.h_convention; a scene planned per value */
  SPHSTAB_MAP_AXIS_KERNEL,              /* the kernel table: value i is sphstab_kernel_get(i); n at
                                           most sphstab_kernel_count(), 0 for all; lo, hi unused */
  SPHSTAB_MAP_AXIS_STRAIN,              /* strain 1 - rho0/rho (< 1), negative in tension */
  SPHSTAB_MAP_AXIS_AS_EPSILON,          /* as_epsilon (>= 0) */
  SPHSTAB_MAP_AXIS_BACKGROUND_PRESSURE, /* background_pressure (the Tait EOS), as the template gives it */
  SPHSTAB_MAP_AXIS_CFL,                 /* dt = x h / c of each cell's state (x > 0) */
  SPHSTAB_MAP_AXIS_DT,                  /* dt = x (> 0), in the template's time unit */
  SPHSTAB_MAP_AXIS_THETA,               /* one mode a cell: theta = (u x, 0, 0), u = angle_unit */
  SPHSTAB_MAP_AXIS_ZONE_U,              /* one mode a cell: theta = u (a plane_u + b plane_v), a on */
  SPHSTAB_MAP_AXIS_ZONE_V,              /* this axis and b on that one (0 without it); dim 2 or 3 */
  SPHSTAB_MAP_AXIS_K,                   /* one mode a cell: theta = u x direction (|k| dx / u) */
  SPHSTAB_MAP_AXIS_COUNT
} sphstab_map_axis;

/* The convention of the h/dx axis' values (sphstab_h_from_support_radius,
 * sphstab_h_from_dehnen_aly convert each to the library's h, per kernel). */
typedef enum {
  SPHSTAB_MAP_H_SPHSTAB = 0,    /* the library's h: W(u, h) = C_d h^-d f(u/h), support kappa h */
  SPHSTAB_MAP_H_SUPPORT_RADIUS, /* the support radius H = kappa h (GADGET's h, SWIFT's H) */
  SPHSTAB_MAP_H_DEHNEN_ALY,     /* Dehnen & Aly (2012): twice the kernel's standard deviation */
  SPHSTAB_MAP_H_COUNT
} sphstab_map_h_convention;

/* A map: plain data (pointers only to arrays the caller keeps). */
typedef struct {
  sphstab_map_axis x_axis, y_axis; /* across (columns) and down (rows); not the same twice */
  double x_lo, x_hi, y_lo, y_hi;   /* the ranges, lo <= hi, lo < hi when n > 1 */
  size_t nx, ny;                   /* points, 1 to SPHSTAB_MAP_MAX_AXIS (1 without an axis) */
  const double *x_values;          /* NULL: the grid of x_lo..x_hi; else nx values of the axis
                                      (kernel indices as whole numbers), used as they are */
  const double *y_values;          /* the same for y */
  double strain;                   /* the strain of every cell without a strain axis (< 1) */
  double cfl;                      /* > 0: dt = cfl h / c per cell; 0: the template's dt (both
                                      unused with a CFL or DT axis) */
  int one_mode;                    /* without a mode axis: 0 every mode, 1 the mode theta */
  double theta[3];                 /* that mode, in angle_unit (dim components, the rest 0) */
  double angle_unit;               /* the radians of one unit of the mode axes and theta: pi
                                      (the default: values are theta / pi) or 1 (radians) */
  double plane_u[3], plane_v[3];   /* the plane of the zone axes, normalised by the plan; they
                                      must be orthogonal, with components beyond dim 0 */
  double direction[3];             /* the K axis' direction, normalised by the plan */
  sphstab_map_h_convention h_convention; /* of the h/dx axis' values */
  unsigned what;                   /* SPHSTAB_CELL_* of every cell (sphstab_cell_eval) */
} sphstab_map_spec;

/* The map of sphstab-map without options: h/dx 0.8:3 in 45 columns across,
 * strain -0.1:0.1 in 21 rows down, strain -0.01 for maps without a strain
 * axis, cfl 0.1, every mode, angle_unit pi, the zone plane of the x and y
 * axes, the direction x, the library's h, what SPHSTAB_CELL_ALL. */
void sphstab_map_spec_init(sphstab_map_spec *spec);

/* Where a map is wrong: the spec's field or the parameter of one cell. */
typedef struct {
  int status;         /* SPHSTAB_OK when nothing failed */
  const char *field;  /* the field at fault: of sphstab_map_spec ("nx", "y_lo", "plane_v", ...)
                         when in_cell is 0, of sphstab_params ("h", "rho0", "dt", ...) for a
                         cell; NULL when no one field is (a search that failed) */
  const char *reason; /* why, a static sentence; NULL when only the status says it */
  int in_cell;        /* 1: cell (ix, iy) failed (its parameters or its analysis) */
  size_t ix, iy;
} sphstab_map_error;

typedef struct sphstab_map_plan sphstab_map_plan; /* opaque */

/* Plan a map of the template scene over spec: the spec's fields checked
 * (EINVAL: an unknown axis, the same axis twice, two mode axes that do
 * not go together (theta, K and the zone axes are three kinds), a mode
 * axis with one_mode, n out of range, more than SPHSTAB_MAP_MAX_CELLS
 * cells, the zone axes in 1D, a vector with a component beyond dim, a
 * kernel index that is not one, an unknown h convention or bits of what;
 * EDOM: a range or value that is not finite or outside its axis' domain,
 * lo > hi, lo = hi with n > 1, a mode beyond 1e6 pi, a zero vector, a
 * plane whose axes are not orthogonal to 1e-12, a conversion of h that
 * fails), and the grid planned.  The template is copied (its kernel must
 * outlive the plan); its h, kernel, dt, rho0 and the axes' fields are
 * replaced per cell as above, the rest is every cell's.  The cells'
 * parameters are not checked here (sphstab_map_plan_check does).  NULL on
 * failure (ENOMEM included), with the reason in *error (error may be
 * NULL; in_cell 0).  O(nx + ny), plus one conversion of h per h/dx point
 * and kernel with another h convention (a quadrature each for Dehnen &
 * Aly). */
sphstab_map_plan *sphstab_map_plan_alloc(const sphstab_params *scene, const sphstab_map_spec *spec,
                                         sphstab_map_error *error);
void sphstab_map_plan_free(sphstab_map_plan *mp);

/* The plan's spec, resolved: nx and ny as planned (the kernel count for a
 * kernel axis of n 0), the vectors normalised, and x_values and y_values
 * pointing to the plan's own grid (valid while the plan lives); and the
 * template, its kernel (NULL: cubic) and SPHSTAB_DENSITY_DEFAULT resolved
 * (into a struct of the caller's size, as sphstab_scene_get_params does;
 * sphstab_map_plan_scene is a macro with the caller's sizeof).
 * EINVAL for NULL (and, from the _size form, nothing written for a size
 * sphstab_scene_get_params_size refuses). */
int sphstab_map_plan_spec(const sphstab_map_plan *mp, sphstab_map_spec *spec);
int sphstab_map_plan_scene(const sphstab_map_plan *mp, sphstab_params *scene);
int sphstab_map_plan_scene_size(const sphstab_map_plan *mp, sphstab_params *scene, size_t size);
#define sphstab_map_plan_scene(mp, scene) \
  sphstab_map_plan_scene_size((mp), (scene), sizeof(sphstab_params))

/* The number of independent tasks of the plan: each is one column (all its
 * rows on one scene, planned once), or one cell when both axes change the
 * geometry (h/dx and kernel).  Threads beyond it stay idle.  0 for NULL. */
size_t sphstab_map_plan_tasks(const sphstab_map_plan *mp);

/* Where cell (ix, iy) is, from the plan's grid. */
typedef struct {
  double x, y;                      /* its grid values, in the axes' units (0 without an axis) */
  double h_over_dx;                 /* the library's h / dx (converted from x on an h/dx axis) */
  double strain;
  double as_epsilon, background_pressure;
  double cfl;                       /* c dt / h when dt follows the state, else 0 */
  double dt;                        /* the time step when it is given (template or DT axis),
                                       else 0 (cfl h / c, known once the state is planned) */
  double theta[3];                  /* the mode in radians (one mode a cell), else 0 */
  const sphstab_kernel *kernel;     /* the cell's kernel (the template's NULL: the cubic) */
} sphstab_map_point;

/* The point of cell (ix, iy); EINVAL for NULL or a cell outside the map.
 * O(1). */
int sphstab_map_plan_point(const sphstab_map_plan *mp, size_t ix, size_t iy, sphstab_map_point *pt);

/* Check every cell's parameters without planning a scene
 * (sphstab_params_check_field with the cell's fields; the state as
 * rho0 = (1 - strain) times the template's rho0, since rho is known only
 * once planned, and dt 1 when it follows the state): SPHSTAB_OK, or the
 * status of the first cell refused, in the order of the tasks (column by
 * column; cell by cell in a map of h/dx and kernel), with in_cell 1, the
 * cell and the field and reason of the check in *error (NULL allowed).
 * Each distinct parameter set is checked once: O(nx), or O(nx ny) when
 * both axes set parameters. */
int sphstab_map_plan_check(const sphstab_map_plan *mp, sphstab_map_error *error);

/* An estimate of the wall time of sphstab_map_eval(mp, threads, ...) in
 * seconds, on the machine its constants were measured on, unloaded
 * (docs/benchmarks.md, "The map's cost model", gives the machine, the
 * measured-to-estimated ratios and the command that measures them again):
 * per task the planning of its scene and of the 2D/3D zone grid, per cell
 * the cell's questions, by dimension and lattice, from the support radius
 * kappa h / dx (the shells in 1D, the neighbours and the zone grid in 2D/
 * 3D); the tasks dealt to the threads as sphstab_map_eval deals them, the
 * busiest thread's sum.  Meant for deciding before a long computation:
 * within a factor of 3 of the measured time on the model's benchmark
 * scenes (the cubic, summation density in 2D/3D); scenes whose every mode
 * is neutral to round-off at hundreds of shells (wendland-c6) take longer.
 * threads as sphstab_map_eval.  EINVAL for NULL, EDOM for threads < 0.
 * O(tasks). */
int sphstab_map_plan_cost(const sphstab_map_plan *mp, int threads, double *seconds);

/* One cell of a map: sphstab_cell's answers in the scene's units, its
 * state, and the two answers in the map's units. */
typedef struct {
  unsigned computed;             /* the parts set, as sphstab_cell.computed */
  sphstab_cell_verdict verdict;  /* at the cell's dt */
  sphstab_verdict scene_verdict; /* for every dt (of the mode, for one mode) */
  int criterion_sign;            /* -1, 0 (zero to round-off) or +1 */
  double criterion;              /* sphstab_criterion */
  double dt_max;                 /* largest stable dt; 0 when none, +inf when unlimited */
  double theta[3];               /* the fastest mode, or the cell's one mode (radians) */
  double rate;                   /* ln|lambda_max| / dt, per unit time */
  double growth;                 /* rate dx / c: in units of c / dx */
  double dt_max_cfl;             /* c dt_max / h (inf when unlimited) */
  double sound_speed;            /* c of the cell's state */
  size_t shells;                 /* sphstab_scene_shells: 0, no neighbour within the support */
  int boundary_grows;            /* a zone-boundary mode of the criterion grows for every dt:
                                    1 or 0, -1 not computed (sphstab_cell's) */
} sphstab_map_cell;

/* Evaluate every cell of the plan into cells[0 .. nx ny - 1] (count, the
 * room, at least nx ny), on threads threads: 1 serial, 0 every online
 * core, n > 1 up to n (at most 64; never more than the tasks).  The tasks
 * are dealt round-robin (task t to thread t mod n); each thread plans its
 * own scenes and writes only its own cells, so the records are the same
 * bits for any number of threads.  When the columns repeat each other's
 * geometries (an x axis that does not change it: strain, as_epsilon,
 * background pressure, CFL or dt), each geometry's neighbour table and
 * 2D/3D zone grid is planned once, by the first task that needs it, and
 * the other tasks' scenes of that geometry share it read-only: the same
 * table, so the same bits.  Every cell is written or the call
 * fails: on failure the cells' contents are unspecified and *error names
 * the first failing cell in task order (the same whatever the number of
 * threads), with the field the failing step set ("h" or "kernel" for a
 * scene that cannot be planned (the check's field when it has one),
 * "as_epsilon" or "background_pressure" for the row's scheme, "rho0" for
 * the state, "dt" for the time step; NULL for the analysis itself).
 *
 * progress, when not NULL, is called after each task with the cells done
 * so far and the total: never by two threads at once, but from any of the
 * map's threads (the caller's among them); it must not use the plan's
 * cells.  A NULL progress needs no ctx.
 *
 * Cost: sphstab_map_plan_cost.  Memory: per thread one scene at a time,
 * and, when the columns repeat their geometries, the planned geometries of
 * a column (one per distinct h/dx or kernel of the y axis) until the call
 * returns.
 * SPHSTAB_OK, EINVAL (NULL mp or cells, count < nx ny or beyond what any
 * array holds: a negative count converted), EDOM (threads <
 * 0), ENOMEM, or the status of the failing cell. */
int sphstab_map_eval(const sphstab_map_plan *mp, int threads, sphstab_map_cell *cells, size_t count,
                     sphstab_map_error *error,
                     void (*progress)(void *ctx, size_t done, size_t total), void *ctx);

/* sphstab_map_eval, with the rows handed over in order while the rest
 * compute, so that a caller writes the first rows of a map as the later
 * ones are computed (sphstab-map's CSV).  rows, when not NULL, is called
 * with consecutive ranges of rows [iy0, iy1) from 0 up to ny, each once
 * every cell of its rows is written (cells[iy0 nx .. iy1 nx - 1] are then
 * final and the computation writes no other cell of them), in order and
 * never two at once, from a thread of its own beside the `threads` that
 * compute (the caller's among neither: the computing threads are the
 * caller's and threads - 1 more), with rows_ctx, possibly while progress
 * runs on another thread.  The blocks of rows: a row a block in a
 * map of h/dx and kernel (a task is a cell); about 1/64 of the rows a
 * block when the cells are single modes (a mode axis or one_mode), each
 * column keeping its scene between its blocks; the whole map, one call,
 * when every cell searches every mode (a cell's search costs far more
 * than handing it over, and a column's scene holds its search grid).
 * rows returns 0 to go on; any other value stops the map: no further
 * call of rows, the computing threads stop after their current block, and
 * the call returns that value (in error->status too, in_cell 0).  When a
 * cell fails, rows is not called for its rows or any after (earlier rows
 * may have been handed over), and the call fails as sphstab_map_eval
 * would, naming the same cell.  rows NULL: sphstab_map_eval.  The records
 * are the same bits as sphstab_map_eval's, for any number of threads.
 * Memory: as sphstab_map_eval, and in a map of single modes one scene per
 * column until the column's last block. */
int sphstab_map_eval_rows(const sphstab_map_plan *mp, int threads, sphstab_map_cell *cells,
                          size_t count, sphstab_map_error *error,
                          void (*progress)(void *ctx, size_t done, size_t total), void *ctx,
                          int (*rows)(void *rows_ctx, size_t iy0, size_t iy1), void *rows_ctx);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_MAP_H */
