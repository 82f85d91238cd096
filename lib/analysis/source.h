/* source.h: the mode sources, the one analysis pipeline's contract: where a mode at a wave vector comes from, its search grid and its local refinement (not installed). */
#ifndef SPHSTAB_SOURCE_H
#define SPHSTAB_SOURCE_H

#include "core/internal.h"
#include "core/num.h"
#include "scheme/integrators.h"

/*
 * The analysis is one pipeline in every dimension:
 *
 *   parameters -> kernel table -> plan -> linearisation -> amplification
 *     -> searches -> maps
 *
 * The plan (plan/scene.c) chooses once which mode source serves a scene,
 * the first of its table that applies: the 1D shell recurrence for the
 * chain, the neighbour table for every lattice (and for the chain when a
 * test asks).  A source is a const row (sources.c lists them) that turns a
 * wave vector into a sphstab__mode (core/internal.h: S = M and R, the
 * modal values where they commute, the general path's matrices where they
 * do not), and that knows its own search grid and local refinement.
 * Everything after the mode is written once for every source: the
 * integrators' rates, dt limits, eigenvalues and matrices
 * (scheme/integrators.h), the per-mode answers (wave.c), the batch forms
 * (batch.c), the one search behind the verdict, dt_max, the fastest mode
 * and the criterion (search.c) and the map cells (map/map.c).  Nothing on
 * the evaluation path asks which dimension it is in.
 *
 * Why two sources: the shell recurrence (2 sines per 16 shells against
 * the table's per-axis phase factors, the modal pair without an
 * eigen-decomposition, the theta grid with Brent's refinement) serves the
 * chain in fewer instructions than the neighbour table on the same chain:
 * 2.7 times fewer per-mode, 3.6 times fewer in batch calls and 5.3 times
 * fewer in the searches (callgrind, 100 cubic chains at h/dx 0.8 to 3.2,
 * planning included; measured before the table's phases were factorised), and docs/benchmarks.md's 1D figures are made of it.
 * The two give the same numbers to round-off (tests/test_generic1d.c holds
 * them against each other).
 *
 * A new physics term (elastic solids' deviatoric stress, a non-symmetric
 * effective stiffness) enters as more of the mode: a larger state and the
 * general path (commuting = 0), which every consumer already takes.
 */

/* What a mode must hold.  RATE: d, continuity, commuting, general and the
 * modal values m (cleaned by the round-off rule), e and r, with Mc and Rc
 * on the general path: enough for rates, dt limits, Jury indicators and
 * eigenvalues.  SEARCH: also what a search's visit reads (tol, lam, lim,
 * phi).  FULL: every field (also M, R, K, Ms, N, t, p, chi, ktol, Q). */
#define SPHSTAB__MODE_RATE 1u
#define SPHSTAB__MODE_SEARCH 3u
#define SPHSTAB__MODE_FULL 7u
/* FULL, of which the caller reads only d, M and R (sphstab_rs_k): a
 * source may skip the decomposition (a source that does not is FULL's). */
#define SPHSTAB__MODE_MATRICES 15u

/* The sums of one wave vector, in the member of the source that formed
 * them. */
typedef union {
  sphstab__sums shells;
  struct {
    sphstab__ksums k;
    sphstab__kxsums x;
  } table;
} sphstab__wsums;

/* The objectives of the search (each minimised): the verdict's
 * -(lambda_max(M) - tol) / phi, the dt limit, -rate, the Jury indicator,
 * and where M is not symmetric the pair gap: the least over pairs of its
 * eigenvalues of Re ((mu_i - mu_j) / 2)^2, over |M|^2, which falls to 0
 * where two real eigenvalues collide and is negative across the flutter
 * band they open (in 2D the discriminant of M over 4 |M|^2, smooth);
 * DBL_MAX where M is symmetric. */
enum {
  SPHSTAB__OBJ_UP,
  SPHSTAB__OBJ_DTLIM,
  SPHSTAB__OBJ_RATE,
  SPHSTAB__OBJ_JURY,
  SPHSTAB__OBJ_PAIR,
  SPHSTAB__NOBJ
};

/* The records of one search (modes.c has the rules; scene units). */
typedef struct {
  const sphstab_scene *s;
  double up, mp; /* max (lambda_max(M) -+ tol) / phi */
  double dtl;    /* min dt limit */
  double rate;   /* max rate, at rk (ties: the larger |k|) */
  double rk[3];
  int st; /* the first failure of an evaluation */
} sphstab__search;

typedef struct {
  const char *name;
  /* The sums at theta (dim components) into the source's member of u:
   * those the scene's scalars need, or with all every term (for other
   * scalars on the same geometry: sphstab_growth_rate_materials). */
  void (*sums)(const sphstab_scene *s, const double *theta, int all, sphstab__wsums *u);
  /* The mode of sums u (want: SPHSTAB__MODE_*); SPHSTAB_EDOM if M or R
   * is not finite, ENOCONV if an eigensolver fails. */
  int (*mode)(const sphstab_scene *s, const sphstab__wsums *u, unsigned want, sphstab__mode *md);
  /* The two at theta (finite), with what the source may skip for RATE. */
  int (*mode_at)(const sphstab_scene *s, const double *theta, unsigned want, sphstab__mode *md);
  /* The search over the source's grid: visit every grid point
   * (sphstab__visit), refine the strict local minima of each objective by
   * the local method, and give each objective's lowest point (where a band
   * refinement starts: the refined minimum in 1D, the best grid point in
   * the zone) with its value; the status of the refinement. */
  int (*scan)(sphstab__search *S, double best[SPHSTAB__NOBJ][3], double fbest[SPHSTAB__NOBJ]);
  /* The local refinement of objective obj from k (a band's rate). */
  int (*refine)(sphstab__search *S, int obj, const double *k);
  /* The long-wave limit k -> 0 of the verdict's records; 1 when it is
   * unstable (up > 0 there), with its most unstable direction n (a unit
   * vector) and the grid's spacing along it in *t0, from which the search
   * refines the rate toward k = 0 (search.c), else 0. */
  int (*long_wave)(sphstab__search *S, double n[3], double *t0);
  /* The criterion's modes (at most 8) into k; their number. */
  size_t (*points)(const sphstab_scene *s, double k[][3]);
  /* The rate (scene units) of the mode of sums u, from what the source
   * can form fastest, or NULL: the mode's (sphstab__mode_rate). */
  int (*rate)(const sphstab_scene *s, const sphstab__wsums *u, double *g);
  /* Many modes of the per-mode function `what` (SPHSTAB__OUT_*) at theta
   * (scalar: the 1D forms' domain [0, pi], otherwise any finite theta), or
   * NULL: 1 when the source served them (status in *st), 0 when the
   * per-mode calls must. */
  int (*batch)(const sphstab_scene *s, size_t count, const double *theta, size_t ts, int what,
               int scalar, double *o1, double *o2, size_t os, int *st);
  /* One mode's growth (what SPHSTAB__OUT_RATE, _FACTOR or _SEMI) at theta
   * (dim components, any values), or NULL: 1 when the source served it
   * (status in *st, the result in *out: the bits and statuses of the
   * mode's path, wave.c's growth), 0 when that path must. */
  int (*growth)(const sphstab_scene *s, const double *theta, int what, double *out, int *st);
  /* The rates (caller's units) of the mode of sums u over count stress
   * states (rho0, K or the scene's K at a stride), or NULL: 1 when the
   * source served them (status in *st: sphstab_growth_rate_materials'),
   * 0 when the per-state loop must. */
  int (*materials)(const sphstab_scene *s, const sphstab__wsums *u, size_t count,
                   const double *rho0, const double *K, size_t stride, double *rate,
                   size_t rate_stride, int *st);
} sphstab__source;

/* The batch outputs (the amplification matrix is batch.c's alone: a
 * source's batch member never sees SPHSTAB__OUT_AMP). */
enum {
  SPHSTAB__OUT_RS,
  SPHSTAB__OUT_RATE,
  SPHSTAB__OUT_FACTOR,
  SPHSTAB__OUT_SEMI,
  SPHSTAB__OUT_EIG,
  SPHSTAB__OUT_AMP
};

/* The sources by SPHSTAB__SOURCE_* (sources.c). */
SPHSTAB_HIDDEN extern const sphstab__source *const sphstab__sources[SPHSTAB__SOURCE_COUNT];

static inline const sphstab__source *sphstab__source_of(const sphstab_scene *s)
{
  return sphstab__sources[s->source];
}

/* A growth g of a mode (scene units, SPHSTAB__OUT_RATE or _SEMI: a rate,
 * OUT_FACTOR: the rate, turned into |lambda_max| = exp(g dt)) in the
 * caller's units into *out; SPHSTAB_EDOM when it is not representable. */
static inline int sphstab__growth_out(const sphstab_scene *s, int what, double g, double *out)
{
  if (what == SPHSTAB__OUT_FACTOR) {
    g = exp(g * s->q.dt);
    if (!sphstab__finite(g))
      return SPHSTAB_EDOM;
    *out = g;
    return SPHSTAB_OK;
  }
  if (!sphstab__finite(g) ||
      sphstab__unscale_by(g, s->to_rate, SPHSTAB__E_RATE(s), &g) != SPHSTAB_OK)
    return SPHSTAB_EDOM;
  *out = g + 0.0; /* + 0.0: no -0 for a neutral mode */
  return SPHSTAB_OK;
}

/* The mode of s at theta (dim components, each finite, else EDOM). */
static inline int sphstab__mode_at(const sphstab_scene *s, const double *theta, unsigned want,
                                   sphstab__mode *md)
{
  int a;
  for (a = 0; a < s->p.dim; a++)
    if (!sphstab__finite(theta[a]))
      return SPHSTAB_EDOM;
  return sphstab__source_of(s)->mode_at(s, theta, want, md);
}

/* Every field of the mode at theta (tests read its round-off bound). */
static inline int sphstab__mode_theta(const sphstab_scene *s, const double *theta,
                                      sphstab__mode *md)
{
  return sphstab__mode_at(s, theta, SPHSTAB__MODE_FULL, md);
}

/* What the analysis reads off a mode (modes.c), in scene units.  The
 * verdict's eigenvalue: M's largest real eigenvalue; on the general path
 * (M not symmetric) without viscosity the largest real part, or |Im mu|
 * for a pair off the real axis beyond the round-off bound (an
 * oscillation that grows); with viscosity the largest real part only
 * where the pencil is forced to a growing real root (no zero eigenvalue
 * and an odd number real and positive), else the sign of the mode's
 * semi-discrete rate w, as w^2 or -w^2 (damping can stabilise a pair
 * or two real eigenvalues of positive real part, and destabilise a
 * non-symmetric M whose eigenvalues all have negative real parts,
 * docs/theory.md 11.2). */
SPHSTAB_HIDDEN double sphstab__mode_lmax(const sphstab_scene *s, const sphstab__mode *md);
/* 1 when S(k) is symmetric at every mode of s (1D; a fluid but for
 * per-particle artificial stress in 2D/3D; a solid without deviatoric
 * prestress or per-particle artificial stress): only then does every
 * unstable verdict mean growth for every dt and viscosity (the words of
 * the verdicts say so only then). */
SPHSTAB_HIDDEN int sphstab__s_symmetric(const sphstab_scene *s);
/* The largest stable dt: the integrator's, and 0 where the verdict's
 * eigenvalue says the mode grows for every dt. */
SPHSTAB_HIDDEN int sphstab__mode_limit(const sphstab_scene *s, const sphstab__mode *md, double *dt);
/* The verdict of the one mode theta by the round-off rule, and its dt
 * limit (wave.c); dt NULL: the verdict alone, without the limit's cost
 * (with viscosity and M not symmetric, the integrator's general limit). */
SPHSTAB_HIDDEN int sphstab__mode_verdict(const sphstab_scene *s, const double *theta,
                                         sphstab_verdict *v, double *dt);

/* A search's records, empty. */
SPHSTAB_HIDDEN void sphstab__search_init(sphstab__search *S, const sphstab_scene *s);
/* Visit the mode md at k: the records updated with every objective of it,
 * and its values (to minimise) in val.  A mode with phi 0 (a
 * reciprocal-lattice point: the uniform state) is not recorded, and a
 * failed one (st) counts as the search's failure; both have every value
 * DBL_MAX.  md holds SEARCH (every source sets phi first, before a
 * failure); the visit may keep its semi-discrete roots in it (nomega). */
SPHSTAB_HIDDEN void sphstab__visit(sphstab__search *S, int st, sphstab__mode *md, const double *k,
                                   double val[SPHSTAB__NOBJ]);
/* Two searches' records merged (the same rules). */
SPHSTAB_HIDDEN void sphstab__search_merge(sphstab__search *S, const sphstab__search *part);

/* The one search (search.c) into res (core/internal.h's sphstab__result),
 * and the same answers kept by s from its last search when it has them
 * (sphstab_stability's and sphstab_max_growth_k's way). */
SPHSTAB_HIDDEN int sphstab__search_run(const sphstab_scene *s, sphstab__result *res);
SPHSTAB_HIDDEN int sphstab__search_kept(const sphstab_scene *s, sphstab__result *res);
/* A result in the caller's units, as sphstab_stability gives dt_max and
 * sphstab_max_growth_k the mode and rate (EDOM when not representable):
 * one search serves both (a map cell that asks for every answer). */
SPHSTAB_HIDDEN int sphstab__result_dt(const sphstab_scene *s, const sphstab__result *res,
                                      double *dt_max);
SPHSTAB_HIDDEN int sphstab__result_rate(const sphstab_scene *s, const sphstab__result *res,
                                        double *theta, double *rate);
/* The criterion (scene units) and the round-off bound of its value. */
SPHSTAB_HIDDEN int sphstab__criterion(const sphstab_scene *s, double *value, double *bound);

/* The rows (shells_search.c, zone.c), and the members they take from the
 * sums and modes of their source (shells.c and shells_batch.c,
 * neighbours.c). */
SPHSTAB_HIDDEN extern const sphstab__source sphstab__shells, sphstab__table;
SPHSTAB_HIDDEN void sphstab__shells_sums(const sphstab_scene *s, const double *theta, int all,
                                         sphstab__wsums *u);
SPHSTAB_HIDDEN int sphstab__shells_mode_u(const sphstab_scene *s, const sphstab__wsums *u,
                                          unsigned want, sphstab__mode *md);
SPHSTAB_HIDDEN int sphstab__shells_rate_u(const sphstab_scene *s, const sphstab__wsums *u,
                                          double *g);
SPHSTAB_HIDDEN int sphstab__shells_batch(const sphstab_scene *s, size_t count, const double *theta,
                                         size_t ts, int what, int scalar, double *o1, double *o2,
                                         size_t os, int *st);
SPHSTAB_HIDDEN int sphstab__shells_growth(const sphstab_scene *s, const double *theta, int what,
                                          double *out, int *st);
SPHSTAB_HIDDEN int sphstab__shells_materials(const sphstab_scene *s, const sphstab__wsums *u,
                                             size_t count, const double *rho0, const double *K,
                                             size_t stride, double *rate, size_t rate_stride,
                                             int *st);
SPHSTAB_HIDDEN int sphstab__shells_mode_at(const sphstab_scene *s, const double *theta,
                                           unsigned want, sphstab__mode *md);
/* The neighbour table's sums at theta (d components; x may be NULL
 * without a remedy), its mode from them, and its zone grid, planned on
 * the first call (thread-safe; its status). */
SPHSTAB_HIDDEN void sphstab__ksums_eval(const sphstab_scene *s, const double *theta,
                                        sphstab__ksums *out, sphstab__kxsums *x);
/* The same with V only when visc is not 0 (else V is 0); the other sums
 * are the same bits either way. */
SPHSTAB_HIDDEN void sphstab__ksums_eval_v(const sphstab_scene *s, const double *theta, int visc,
                                          sphstab__ksums *out, sphstab__kxsums *x);
/* sphstab__ksums_eval_v at the n points theta[i] into out[i] (and x[i]
 * unless NULL), the same bits, several points at a time in vector lanes
 * where the table factors and no remedy sums are asked (the zone grid's
 * plan), their factors from rows where it has them (phases.h; NULL:
 * none). */
struct sphstab__phase_rows;
SPHSTAB_HIDDEN void sphstab__ksums_eval_points(const sphstab_scene *s, const double (*theta)[3],
                                               size_t n, int visc,
                                               const struct sphstab__phase_rows *rows,
                                               sphstab__ksums *out, sphstab__kxsums *x);
SPHSTAB_HIDDEN int sphstab__table_mode(const sphstab_scene *s, const sphstab__ksums *u,
                                       const sphstab__kxsums *x, sphstab__mode *md);
/* sphstab__table_mode at a zone grid point (sphstab__mode_finish_grid's
 * eigenvalues for a fluid; a solid's as sphstab__table_mode), and the
 * same of two sums (u0, x0) and (u1, x1): the same modes and statuses
 * (st) as one at a time, a fluid's two decompositions side by side
 * (sphstab__mode_finish_pair). */
SPHSTAB_HIDDEN int sphstab__table_mode_grid(const sphstab_scene *s, const sphstab__ksums *u,
                                            const sphstab__kxsums *x, sphstab__mode *md);
SPHSTAB_HIDDEN void sphstab__table_mode_pair(const sphstab_scene *s, const sphstab__ksums *u0,
                                             const sphstab__kxsums *x0, sphstab__mode *m0,
                                             const sphstab__ksums *u1, const sphstab__kxsums *x1,
                                             sphstab__mode *m1, int st[2]);
SPHSTAB_HIDDEN int sphstab__nd_zone(const sphstab_scene *s);
/* The sums at k the scene s needs (V only with the viscosity: the others
 * are the same bits either way, neighbours.c), from the plan's cache
 * when it has them, else evaluated and kept (zonegrid.c). */
SPHSTAB_HIDDEN void sphstab__zone_cached_sums(const sphstab_scene *s, const double *k,
                                              sphstab__wsums *u);

/* A hash of the bits of k's d components (the zone's caches). */
static inline size_t sphstab__k_hash(int d, const double *k)
{
  uint64_t h = 0x9e3779b97f4a7c15u, b;
  int a;
  for (a = 0; a < d; a++) {
    memcpy(&b, &k[a], sizeof b);
    h = (h ^ b) * 0xff51afd7ed558ccdu;
    h ^= h >> 32;
  }
  return (size_t)h;
}

/* The compass searches' limits (zone.c, longwave.c): the smallest step
 * and the most evaluations of one search. */
#define SPHSTAB__COMPASS_STEP_MIN 1e-10
#define SPHSTAB__COMPASS_MAX_EVAL 200

/* The long-wave scan's directions planned into nd->lw, with the zone grid
 * (left NULL without room; longwave.c). */
SPHSTAB_HIDDEN void sphstab__plan_long_wave(sphstab__ndplan *nd);

/* The neighbour table's long_wave member (source.h's contract; longwave.c). */
SPHSTAB_HIDDEN int sphstab__table_long_wave(sphstab__search *S, double nbest[3], double *t0);
/* The zone grids s's neighbour table has planned (0 before its first
 * search, then 1, however many scenes share the table): for tests that
 * check a shared table is not planned again.  0 without a table. */
SPHSTAB_HIDDEN int sphstab__nd_zone_plans(const sphstab_scene *s);
/* The images of the zone's wedge that a search visits besides the wedge
 * itself (images.c): one lattice operation g (d x d row-major, into g[i])
 * for each distinct prestress g^T sigma0 g that the mode g k sees, the
 * identity first; their number (1 for a fluid or an isotropic stress, at
 * most SPHSTAB__MAX_IMAGES: half the largest point group). */
#define SPHSTAB__MAX_IMAGES 24
SPHSTAB_HIDDEN int sphstab__scene_images(const sphstab_scene *s, double g[][9]);
/* The wave vector g k (3 entries, those past d 0) and the sums there from
 * the sums u (and x, or NULL) at k: the same sums turned by g. */
SPHSTAB_HIDDEN void sphstab__ksums_image(int d, const double *g, const double *k,
                                         const sphstab__ksums *u, const sphstab__kxsums *x,
                                         double *gk, sphstab__ksums *gu, sphstab__kxsums *gx);
/* The density response of a table mode, drho = i delta.u: m t for
 * summation and continuity, -(rho^2 / m) sin(theta) for the chain's
 * neighbour volume; with the scale of its magnitude and its error from
 * the phases' rounding (the round-off rule's). */
static inline void sphstab__density_response(const sphstab_scene *s, const sphstab__ksums *u,
                                             double *delta, double *dscale, double *derr)
{
  double m = s->q.mass, f = s->rho * s->rho / m;
  int a;
  if (s->p.density == SPHSTAB_DENSITY_NEIGHBOUR) {
    delta[0] = -f * u->sx; /* the chain only */
    *dscale = f * fabs(u->sx);
    *derr = f * u->sxerr;
    return;
  }
  for (a = 0; a < s->nd->d; a++)
    delta[a] = m * u->t[a];
  *dscale = m * u->tabs;
  *derr = m * u->terr;
}

/* The elastic solid's mode from the table's sums (solid.c), and the tail
 * every table mode shares (decompose.c): M's eigenvalues, the path
 * (commuting or general), the cleaned Mc and Rc; SPHSTAB_EDOM if M or R is
 * not finite, ENOCONV if an eigensolver fails. */
SPHSTAB_HIDDEN int sphstab__solid_mode(const sphstab_scene *s, const sphstab__ksums *u,
                                       const sphstab__kxsums *x, sphstab__mode *md);
SPHSTAB_HIDDEN int sphstab__mode_finish(const sphstab_scene *s, sphstab__mode *md);
/* sphstab__mode_finish for the zone pass's grid points: the same but for
 * M's eigenvalues where R = 0 in 3D, from the characteristic cubic
 * (core/eig.h: within 2.5 eps |M|_F of exact) instead of Jacobi (within
 * 93), so not the same bits.  The grid only ranks the starting points of
 * the refinements, whose steps keep Jacobi's (a flat optimum's place
 * follows the last bits of its values). */
SPHSTAB_HIDDEN int sphstab__mode_finish_grid(const sphstab_scene *s, sphstab__mode *md);
/* sphstab__mode_finish_grid of two modes, their statuses into st: the
 * same modes and statuses, the two 2D Jacobi solves interleaved where
 * both take the eigenvalues alone (core/eig.h). */
SPHSTAB_HIDDEN void sphstab__mode_finish_pair(const sphstab_scene *s, sphstab__mode *m0,
                                              sphstab__mode *m1, int st[2]);
SPHSTAB_HIDDEN void sphstab__table_sums(const sphstab_scene *s, const double *theta, int all,
                                        sphstab__wsums *u);
SPHSTAB_HIDDEN int sphstab__table_mode_u(const sphstab_scene *s, const sphstab__wsums *u,
                                         unsigned want, sphstab__mode *md);
SPHSTAB_HIDDEN int sphstab__table_mode_at(const sphstab_scene *s, const double *theta,
                                          unsigned want, sphstab__mode *md);

#endif
