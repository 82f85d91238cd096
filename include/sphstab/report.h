/* sphstab/report.h: numbers as their shortest exact text, and a scene's report: what sphstab-map
 * --report prints, for any program. */
#ifndef SPHSTAB_REPORT_H
#define SPHSTAB_REPORT_H

#include <stddef.h>

#include "sphstab/analysis.h"
#include "sphstab/map.h"
#include "sphstab/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The size of sphstab_format_double's buffer: it holds the text of any double. */
#define SPHSTAB_NUMBER_TEXT 32

/* x as text: the first of printf's "%.15g", "%.16g", "%.17g" that strtod
 * reads back as x, the form of every number of sphstab-map's CSV and
 * report, so that a program that writes the same numbers writes the same
 * bytes.  Into buf of size >= SPHSTAB_NUMBER_TEXT bytes; NaN and the
 * infinities as printf writes them ("inf", "-inf").  Method: for normal |x| in about [1e-13, 1e16]
 * the digits come from exact 128-bit integer arithmetic (x 10^s held exactly, rounded half to even
 * as glibc's printf rounds, accepted when it is within half an ulp of x), the same bytes as the
 * snprintf loop without it; elsewhere, and without 128-bit integers, the loop itself.  No
 * allocation; thread-safe.  SPHSTAB_OK, or EINVAL (nothing written) for a
 * NULL buf or a smaller size. */
int sphstab_format_double(double x, char *buf, size_t size);

/*
 * A report is lines "key: value", the value a number (in the form of
 * sphstab_format_double), a few numbers separated by spaces, or a word,
 * maybe followed by a comment in parentheses, so that a script reads it
 * with awk -F': '.  Each report function writes its text as snprintf
 * does: at most size - 1 characters and a terminating NUL into buf (which
 * may be NULL when size is 0), and the length of the whole text into
 * *length; when *length >= size the text was cut, and a call with
 * *length + 1 bytes gets all of it.  They only read the scene (threads may
 * report one scene at once) and allocate nothing beyond what the analysis
 * calls they make allocate.
 */

/* The lines of scene sc that open sphstab-map --report: the kernel (and
 * its support), form, density, dimension and lattice; h/dx, also as the
 * support radius H = kappa h and in Dehnen & Aly's convention; the shells
 * (a warning when there is none); the state as it was given: the strain
 * (1 - rho0/rho) when stress is NULL, else the stress stress[0] and sound
 * speed stress[1] that sphstab_material_from_stress made it from; rho0,
 * K (the EOS's), the estimator's rho, the stress and the sound speed; alpha
 * and epsilon; the remedies, EOS and integrator unless all are at their
 * defaults (sphstab_params_schemes_default); an elastic solid's (a shear
 * modulus or a prestress) shear modulus and deviatoric prestress by rows;
 * dt and c dt / h.  SPHSTAB_OK, or EINVAL (NULL sc or length, NULL buf
 * with size > 0). */
int sphstab_report_scene(const sphstab_scene *sc, double strain, const double *stress, char *buf,
                         size_t size, size_t *length);

/* The lines of cell, sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, cell)
 * of scene sc: the verdict at sc's dt (with its meaning) and for every dt,
 * dt_max (also as c dt_max / h), the criterion and its sign, the fastest
 * mode (also over pi) and its growth rate (also in c/dx), and in 1D the
 * long-wave speed (sphstab_long_wave_speed), or why there is none.
 * SPHSTAB_OK, or EINVAL (NULL sc, cell or length, NULL buf with size > 0,
 * a cell without every part of SPHSTAB_CELL_ALL or with a verdict or
 * criterion sign out of range). */
int sphstab_report_cell(const sphstab_scene *sc, const sphstab_cell *cell, char *buf, size_t size,
                        size_t *length);

/* The lines of the mode theta[dim] (radians) of scene sc, after an empty
 * line: theta (and theta/pi); in 1D r, s and s's round-off bound
 * (sphstab_s_roundoff), in 2D/3D the matrices R and S by rows; for an
 * elastic solid (a shear modulus or a prestress) the eigenvalues of its
 * effective stiffness and whether they flutter; the mode's verdict and
 * dt limit (sphstab_cell_eval at theta); the amplification matrix (its
 * size and basis, then its rows), its eigenvalues with their moduli, and
 * the growth factor, rate and semi-discrete rate (the _k functions).
 * SPHSTAB_OK; EINVAL for NULL sc, theta or length or a NULL buf with
 * size > 0; otherwise the status of the first quantity that could not be
 * computed, with *failed (unless failed is NULL) naming it: "r and s",
 * "its verdict", "the amplification matrix", "its eigenvalues", "its
 * growth factor", "its growth rate" or "its semi-discrete rate" (all but
 * r and s and the semi-discrete rate depend on the time step).  Nothing is
 * written on failure. */
int sphstab_report_mode(const sphstab_scene *sc, const double *theta, char *buf, size_t size,
                        size_t *length, const char **failed);

/* The basis of the amplification matrix of sc (sphstab_amplification_k)
 * in words, the unknowns in their order, with (d) after a vector of d
 * components in 2D/3D: "dv^{n-1/2}, dx^n" for the 1D leapfrog, "dv^n (2),
 * dx^n (2), -i drho^n" for continuity density in 2D with epec, ", -i dS
 * (3)" for an elastic solid's stress, ", da^{n-1}" for kdk, "then the same
 * at the half step n-1/2" for pec.  Into buf as snprintf (the length into
 * *length; 160 bytes hold every basis).  SPHSTAB_OK, or EINVAL for NULL
 * sc or length or a NULL buf with size > 0. */
int sphstab_report_basis(const sphstab_scene *sc, char *buf, size_t size, size_t *length);

/*
 * A map's CSV, as sphstab-map --format csv writes it: a header line, then
 * one row per cell in the order of the records (x fastest), the numbers in
 * the form of sphstab_format_double and the names the library's
 * (sphstab_enum_name), so that a Python or Fortran program that writes the
 * CSV of the records of sphstab_map_eval writes sphstab-map's bytes.  The
 * columns: map (the y axis in the words of sphstab-map --map: strain,
 * theta, kernel, zone, direction, as-epsilon, background-pressure, else
 * the axis' name), theta_mode (pi: one mode theta = pi in 1D; fixed: one
 * mode a cell; max: the fastest of every mode), kernel, form, density,
 * alpha, epsilon, cfl, h_over_dx, strain, theta (the mode's x component),
 * verdict, criterion, criterion_sign, growth, dtmax_cfl, scene_verdict,
 * dim, lattice, theta_y and theta_z in 2D/3D; the schemes' columns
 * as_epsilon .. integrator when the map varies as_epsilon or the
 * background pressure, compares a remedy, or the scene's remedies, EOS or
 * integrator are not at their defaults (sphstab_params_schemes_default);
 * with the map without its remedy, verdict_without, scene_verdict_without,
 * growth_without, dtmax_cfl_without and remedy (sphstab_map_remedy_effect);
 * hdx_given, the h/dx axis' value, in another h convention.
 */
typedef struct sphstab_map_csv sphstab_map_csv;

/* The room sphstab_map_csv_row needs: it holds any row. */
#define SPHSTAB_MAP_CSV_ROW_SIZE 4096

/* A writer of the CSV of the map of plan mp (which must outlive it); with
 * without nonzero, each row also gets the cell of the map without its
 * remedy.  Its memory: a few numbers' text per column of maps of at most
 * 4096 columns.  NULL on failure, with EINVAL (NULL mp) or ENOMEM in
 * *status (status may be NULL). */
sphstab_map_csv *sphstab_map_csv_alloc(const sphstab_map_plan *mp, int without, int *status);
void sphstab_map_csv_free(sphstab_map_csv *w);

/* The header line (with its newline) into buf as snprintf, the length in
 * *length.  EINVAL for NULL w or length, or a NULL buf with size > 0. */
int sphstab_map_csv_header(const sphstab_map_csv *w, char *buf, size_t size, size_t *length);

/* The row of record i (ix = i mod nx, iy = i / nx) with its newline: cell,
 * and without (the same cell without the remedy, NULL unless the writer
 * has it), into buf of size >= SPHSTAB_MAP_CSV_ROW_SIZE, NUL-terminated, the
 * length in *length.  The writer remembers the text of the last numbers of
 * each field and of each column, so that rows in the order of the records
 * format each repeated number once; any order gives the same bytes.
 * EINVAL for a NULL pointer, a smaller size, i beyond the map, a missing
 * without, or a criterion sign out of range. */
int sphstab_map_csv_row(sphstab_map_csv *w, size_t i, const sphstab_map_cell *cell,
                        const sphstab_map_cell *without, char *buf, size_t size, size_t *length);

/* Whether p's remedies, equation of state and integrator (as_epsilon,
 * as_epsilon_c, as_n, as_dp, as_frozen, xsph_epsilon, eos, gamma,
 * background_pressure, integrator) all have sphstab_params_init's values:
 * 1 or 0 (0 for NULL).  Given at their defaults, options change nothing. */
int sphstab_params_schemes_default(const sphstab_params *p);

/* The codes of a cell of sphstab-map --format matrix's verdict map. */
#define SPHSTAB_MAP_CODE_STABLE 0   /* stable at the cell's dt */
#define SPHSTAB_MAP_CODE_MARGINAL 1 /* a neutral mode, dt within its limit */
#define SPHSTAB_MAP_CODE_UNSTABLE 2 /* unstable for every dt, not (only) at the 2 dx mode */
#define SPHSTAB_MAP_CODE_2DX                                                                       \
  3                                    /* unstable for every dt: the 2 dx mode (in 2D/3D a         \
                                          zone-boundary mode of the criterion) grows */
#define SPHSTAB_MAP_CODE_UNSTABLE_DT 4 /* unstable at the cell's dt, stable for a smaller one */

/* The code of a cell of the map of plan mp (SPHSTAB_MAP_CODE_*): an
 * unstable cell is 2DX on a theta axis when its mode is pi, never on the
 * zone or k axes (their one mode grows), on a one-mode map when its mode
 * is the 2 dx mode (pi in 1D; in 2D/3D a zone-boundary mode, K . a a
 * multiple of pi for every primitive vector a, not of 2 pi for all, to
 * 16 eps of |K . a| + 1), and otherwise when the cell's boundary_grows is
 * 1 (a zone-boundary mode of the criterion grows: with viscosity and S
 * not symmetric a positive criterion alone does not say so).  -1 for
 * NULL. */
int sphstab_map_cell_code(const sphstab_map_plan *mp, const sphstab_map_cell *cell);

/* What the remedy does to a cell: "helps" when the cell with it is less
 * dangerous than without (stable, marginal, unstable at this dt, unstable
 * for every dt, in that order of danger, by the codes), "hurts" when more,
 * "same" otherwise; NULL for NULL. */
const char *sphstab_map_remedy_effect(const sphstab_map_plan *mp, const sphstab_map_cell *with,
                                      const sphstab_map_cell *without);

/*
 * A map as text, as sphstab-map writes it: the terminal map (--format
 * term: a header naming the scene and what the cells show, the rows of
 * one glyph a cell with their labels, the x axis, the legend) and the
 * gnuplot matrix (--format matrix: comments, then "nonuniform matrix"
 * rows), from the plan and the records of sphstab_map_eval, so that a
 * Python or Fortran program prints sphstab-map's bytes.  The plan must be
 * one of sphstab-map's maps (--map): x the h/dx axis and y strain, theta,
 * the kernel table, K (direction), as_epsilon or the background pressure,
 * or the zone's axes U across and V down; spec.cfl > 0; angle_unit pi
 * on the mode axes (theta, K, the zone's); one_mode only with the mode pi
 * in 1D (--theta pi).  A 3D zone map names
 * its axes a and b unless its plane is that of the x and y axes.  Both
 * write as snprintf does (at most size - 1 characters and a NUL into buf,
 * which may be NULL when size is 0; the whole length into *length, so that
 * a call with *length + 1 bytes gets all of it) and allocate only the x
 * axis' two lines (ENOMEM).
 */

/* What the cells of a map's text show (sphstab-map --show). */
typedef enum {
  SPHSTAB_MAP_SHOW_VERDICT = 0, /* the verdict at the cell's dt (SPHSTAB_MAP_CODE_*) */
  SPHSTAB_MAP_SHOW_GROWTH,      /* the growth rate in c/dx (0 where no mode grows at this dt) */
  SPHSTAB_MAP_SHOW_DTMAX,       /* c dt_max / h */
  SPHSTAB_MAP_SHOW_CRITERION,   /* the sign of the criterion */
  SPHSTAB_MAP_SHOW_COUNT
} sphstab_map_show;

/* What a map's text says that its plan does not hold. */
typedef struct {
  sphstab_map_show show;       /* what a cell shows */
  int color;                   /* the terminal map's glyphs in ANSI colours (1) or not (0) */
  sphstab_prestress prestress; /* the prestress the template's deviator was made from */
  double prestress_axis[3];    /* (sphstab_prestress_deviator), named in the header: its */
  double prestress_magnitude;  /* kind, axis (dim components, as given) and s/K */
} sphstab_map_view;

/* The view of sphstab-map without options: the verdict, no colour, no
 * prestress (axis x, magnitude 0).  Nothing for NULL. */
void sphstab_map_view_init(sphstab_map_view *view);

/* The terminal map of plan mp: cells (nx ny records, as sphstab_map_eval
 * writes them) and, to compare a remedy, without (the cells of the same
 * map without it, as sphstab-map --with-remedy: the glyphs then say what
 * the remedy does, sphstab_map_remedy_effect; NULL otherwise).
 * SPHSTAB_OK; EINVAL for NULL mp, view, cells or length, a NULL buf with
 * size > 0, or a show or prestress out of range; ENOTSUP for a plan that
 * is none of sphstab-map's maps; ENOMEM. */
int sphstab_map_text(const sphstab_map_plan *mp, const sphstab_map_view *view,
                     const sphstab_map_cell *cells, const sphstab_map_cell *without, char *buf,
                     size_t size, size_t *length);

/* The gnuplot matrix of plan mp's cells, with the same statuses (the
 * view's color is not used). */
int sphstab_map_matrix(const sphstab_map_plan *mp, const sphstab_map_view *view,
                       const sphstab_map_cell *cells, char *buf, size_t size, size_t *length);

#ifdef __cplusplus
}
#endif

#endif /* SPHSTAB_REPORT_H */
