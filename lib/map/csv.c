/* csv.c: a map's CSV as sphstab-map writes it, row by row, each number formatted once where it repeats; the cell codes and the remedy's effect (sphstab/report.h). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"
#include "kernel/lattice.h"
#include "map/mapplan.h"
#include "map/enumword.h"
#include "sphstab/names.h"
#include "sphstab/report.h"

/*
 * A row's text is the scene's (kernel, form, density, alpha, epsilon,
 * cfl), the cell's point and answers, the dimension and lattice, and, when
 * the scene has remedies, another EOS or integrator or the map varies
 * them, the schemes' columns; with the map without the remedy, its
 * answers and the remedy's effect; with another h convention, the h/dx
 * given.  In 2D/3D theta is the mode's x component and the others follow
 * the lattice, so that the 1D columns keep their places.  Each number is
 * formatted once where it repeats along a row (the previous row's value of
 * its field) or down a column of the map (the value of the cell above, for
 * maps of at most MEMO_NX columns): the same text, without formatting the
 * same double again, which halves the time of a 10^6-cell map's CSV.
 */

#define FIELDS 24
#define MEMO_NX 4096

typedef struct {
  uint64_t bits; /* the double's */
  size_t n;      /* the text's length; 0: none yet */
  char s[SPHSTAB_NUMBER_TEXT];
} memo;

/* A word of a row and its length: in s when it fits (copied whole, as the
 * numbers are), else at p. */
typedef struct {
  char s[24];
  const char *p;
  size_t n;
} word;

struct sphstab_map_csv {
  const sphstab_map_plan *mp;
  sphstab_map_spec spec;
  sphstab_params p;
  int without, schemes, given;
  const char *word, *mode; /* the map column's word, theta_mode's */
  const sphstab_kernel *k; /* the kernel of head */
  char head[256], mid[160], tail[32], sch[256];
  size_t nhead, ntail, nsch; /* their lengths */
  /* The words of the cell verdicts, the verdicts and the criterion's
   * signs, "?" last for a value out of range. */
  word cell_words[SPHSTAB_CELL_COUNT + 1], verdict_words[SPHSTAB_VERDICT_COUNT + 1], signs[3];
  memo own[FIELDS], *col; /* col: FIELDS per column of the map, or NULL (then own) */
  const memo *last[FIELDS]; /* per field: the memo of its previous row, or NULL */
  char *buf;                /* the row being written */
  size_t len, ix, f;        /* its length, the cell's column, the next number's field */
};

static word word_of(const char *s)
{
  word wd;
  memset(&wd, 0, sizeof wd);
  wd.p = s;
  wd.n = strlen(s);
  if (wd.n < sizeof wd.s)
    memcpy(wd.s, s, wd.n);
  return wd;
}

static int mode_axis(sphstab_map_axis a)
{
  return a == SPHSTAB_MAP_AXIS_THETA || a == SPHSTAB_MAP_AXIS_ZONE_U ||
         a == SPHSTAB_MAP_AXIS_ZONE_V || a == SPHSTAB_MAP_AXIS_K;
}

int sphstab_params_schemes_default(const sphstab_params *p)
{
  sphstab_params d;
  if (p == NULL)
    return 0;
  sphstab_params_init(&d);
  return p->as_epsilon == d.as_epsilon && p->as_epsilon_c == d.as_epsilon_c && p->as_n == d.as_n &&
         p->as_dp == d.as_dp && p->as_frozen == d.as_frozen && p->xsph_epsilon == d.xsph_epsilon &&
         p->eos == d.eos && p->gamma == d.gamma &&
         p->background_pressure == d.background_pressure && p->integrator == d.integrator;
}

/* Whether a one-mode map's mode (spec s of plan mp) is the 2 dx mode: pi
 * in 1D (as the CSV's label says), in 2D/3D a zone-boundary mode of the
 * criterion, K . a_i a multiple of pi for every primitive vector a_i (to
 * 16 eps of |K . a_i| + 1: a caller's decimals of pi rounded once or
 * twice) and not of 2 pi for all of them (a reciprocal-lattice point is
 * the uniform state). */
static int one_mode_boundary(const sphstab_map_plan *mp, const sphstab_map_spec *s)
{
  const sphstab__lattice *L = sphstab__lattice_get(sphstab__lattice_resolve(&mp->scene));
  int d = mp->scene.dim, a, i, odd = 0;
  if (d == 1 || L == NULL)
    return d == 1 && s->theta[0] * s->angle_unit == SPHSTAB__PI;
  for (i = 0; i < d; i++) {
    double x = 0.0, m;
    for (a = 0; a < d; a++)
      x += s->theta[a] * s->angle_unit * L->prim[i][a];
    m = nearbyint(x / SPHSTAB__PI);
    if (!(fabs(x - m * SPHSTAB__PI) <= 16.0 * DBL_EPSILON * (fabs(x) + 1.0)))
      return 0;
    odd |= fmod(m, 2.0) != 0.0;
  }
  return odd;
}

int sphstab_map_cell_code(const sphstab_map_plan *mp, const sphstab_map_cell *cell)
{
  sphstab_map_spec s;
  int two_dx;
  if (cell == NULL || sphstab_map_plan_spec(mp, &s) != SPHSTAB_OK)
    return -1;
  /* Which unstable: the 2 dx mode (in 2D/3D the criterion's zone-boundary
   * modes), or another; the zone and direction maps say only that their
   * mode grows.  A positive criterion is not enough: with viscosity and S
   * not symmetric the damping can stabilise the zone-boundary modes, so
   * the cell's boundary_grows (the criterion's sign elsewhere) decides. */
  two_dx = s.y_axis == SPHSTAB_MAP_AXIS_THETA           ? cell->theta[0] == SPHSTAB__PI
           : mode_axis(s.x_axis) || mode_axis(s.y_axis) ? 0
           : s.one_mode                                 ? one_mode_boundary(mp, &s)
                                                        : cell->boundary_grows > 0;
  return cell->verdict == SPHSTAB_CELL_UNSTABLE
             ? (two_dx ? SPHSTAB_MAP_CODE_2DX : SPHSTAB_MAP_CODE_UNSTABLE)
         : cell->verdict == SPHSTAB_CELL_UNSTABLE_DT ? SPHSTAB_MAP_CODE_UNSTABLE_DT
         : cell->verdict == SPHSTAB_CELL_MARGINAL    ? SPHSTAB_MAP_CODE_MARGINAL
                                                     : SPHSTAB_MAP_CODE_STABLE;
}

/* The danger of a code: 0 stable, 1 marginal, 2 unstable at this dt, 3 for every dt. */
static int danger(int code)
{
  return code == SPHSTAB_MAP_CODE_UNSTABLE_DT ? 2 : code >= SPHSTAB_MAP_CODE_UNSTABLE ? 3 : code;
}

const char *sphstab_map_remedy_effect(const sphstab_map_plan *mp, const sphstab_map_cell *with,
                                      const sphstab_map_cell *without)
{
  int d0, d1;
  if (with == NULL || without == NULL || mp == NULL)
    return NULL;
  d0 = danger(sphstab_map_cell_code(mp, without));
  d1 = danger(sphstab_map_cell_code(mp, with));
  return d1 < d0 ? "helps" : d1 > d0 ? "hurts" : "same";
}

/* ",x" for each of n numbers, then ",last" unless last is NULL, into s: the
 * fields that are every row's, formatted once. */
static void fixed(char *s, size_t size, size_t n, const double *x, const char *last)
{
  size_t len = strlen(s), i;
  for (i = 0; i < n; i++, len += strlen(s + len)) {
    s[len++] = ',';
    sphstab_format_double(x[i], s + len, size - len);
  }
  snprintf(s + len, size - len, "%s%s", last ? "," : "", last ? last : "");
}

/* The map column's word: the y axis as sphstab-map's --map names it, the
 * enum's name but "zone" for the zone's axes and "direction" for k. */
static const char *map_word(const sphstab_map_spec *s)
{
  if (s->x_axis == SPHSTAB_MAP_AXIS_ZONE_U || s->y_axis == SPHSTAB_MAP_AXIS_ZONE_U ||
      s->y_axis == SPHSTAB_MAP_AXIS_ZONE_V)
    return "zone";
  if (s->y_axis == SPHSTAB_MAP_AXIS_K)
    return "direction";
  return sphstab_enum_name(SPHSTAB_ENUM_MAP_AXIS, (int)s->y_axis);
}

sphstab_map_csv *sphstab_map_csv_alloc(const sphstab_map_plan *mp, int without, int *status)
{
  sphstab_map_csv *w;
  double a[6];
  int st = SPHSTAB_EINVAL, dim, i;
  if (mp == NULL || (w = (sphstab_map_csv *)calloc(1, sizeof *w)) == NULL) {
    st = mp == NULL ? SPHSTAB_EINVAL : SPHSTAB_ENOMEM;
    goto fail;
  }
  w->mp = mp;
  sphstab_map_plan_spec(mp, &w->spec);
  sphstab_map_plan_scene(mp, &w->p);
  w->without = without != 0;
  w->schemes = w->spec.y_axis == SPHSTAB_MAP_AXIS_AS_EPSILON ||
               w->spec.y_axis == SPHSTAB_MAP_AXIS_BACKGROUND_PRESSURE || w->without ||
               !sphstab_params_schemes_default(&w->p);
  w->given =
      w->spec.h_convention != SPHSTAB_MAP_H_SPHSTAB && w->spec.x_axis == SPHSTAB_MAP_AXIS_H_OVER_DX;
  w->word = map_word(&w->spec);
  w->mode =
      w->spec.one_mode && w->p.dim == 1 && w->spec.theta[0] * w->spec.angle_unit == SPHSTAB__PI
          ? "pi"
      : w->spec.one_mode || mode_axis(w->spec.x_axis) || mode_axis(w->spec.y_axis) ? "fixed"
                                                                                   : "max";
  w->col = w->spec.nx <= MEMO_NX ? (memo *)calloc(w->spec.nx * FIELDS, sizeof(memo)) : NULL;
  for (i = 0; i <= SPHSTAB_CELL_COUNT; i++)
    w->cell_words[i] = word_of(SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_CELL_VERDICT, i));
  for (i = 0; i <= SPHSTAB_VERDICT_COUNT; i++)
    w->verdict_words[i] = word_of(SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_VERDICT, i));
  for (i = 0; i < 3; i++)
    w->signs[i] = word_of(i == 0 ? "-1" : i == 1 ? "0" : "1");
  dim = w->p.dim;
  a[0] = w->p.alpha, a[1] = w->p.epsilon, a[2] = w->spec.cfl;
  a[3] = w->p.as_epsilon_c, a[4] = w->p.as_n, a[5] = w->p.as_dp;
  fixed(w->mid, sizeof w->mid, 3, a, NULL);
  snprintf(w->tail, sizeof w->tail, ",%d,%s", dim,
           SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_LATTICE, sphstab__lattice_resolve(&w->p)));
  fixed(w->sch, sizeof w->sch, 3, a + 3, NULL);
  snprintf(w->sch + strlen(w->sch), sizeof w->sch - strlen(w->sch), ",%d", w->p.as_frozen);
  fixed(w->sch, sizeof w->sch, 1, &w->p.xsph_epsilon,
        SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_EOS, w->p.eos));
  fixed(w->sch, sizeof w->sch, 1, &w->p.gamma, NULL);
  w->ntail = strlen(w->tail);
  w->nsch = strlen(w->sch);
  if (status != NULL)
    *status = SPHSTAB_OK;
  return w;
fail:
  if (status != NULL)
    *status = st;
  return NULL;
}

void sphstab_map_csv_free(sphstab_map_csv *w)
{
  if (w == NULL)
    return;
  free(w->col);
  free(w);
}

int sphstab_map_csv_header(const sphstab_map_csv *w, char *buf, size_t size, size_t *length)
{
  int n;
  if (w == NULL || length == NULL || (buf == NULL && size > 0))
    return SPHSTAB_EINVAL;
  n = snprintf(
      buf, size,
      "map,theta_mode,kernel,form,density,alpha,epsilon,cfl,h_over_dx,strain,theta,"
      "verdict,criterion,criterion_sign,growth,dtmax_cfl,scene_verdict,dim,lattice%s%s%s%s\n",
      w->p.dim == 3   ? ",theta_y,theta_z"
      : w->p.dim == 2 ? ",theta_y"
                      : "",
      w->schemes ? ",as_epsilon,as_epsilon_c,as_n,as_dp,as_frozen,xsph_epsilon,eos,gamma,"
                   "background_pressure,integrator"
                 : "",
      w->without ? ",verdict_without,scene_verdict_without,growth_without,"
                   "dtmax_cfl_without,remedy"
                 : "",
      w->given ? ",hdx_given" : "");
  *length = n > 0 ? (size_t)n : 0;
  return SPHSTAB_OK;
}

static void text(sphstab_map_csv *w, const char *s, size_t n)
{
  memcpy(w->buf + w->len, s, n);
  w->len += n;
}

/* The text of x as the next number's field: the memo of the field's
 * previous row when it holds x, else the column's (formatted anew unless
 * it holds x).  Each memo's text is always that of its bits, so any memo
 * that holds x gives x's text. */
static const memo *number(sphstab_map_csv *w, double x)
{
  const memo *l = w->last[w->f];
  memo *c;
  uint64_t b;
  memcpy(&b, &x, sizeof b);
  if (l != NULL && l->bits == b)
    return l;
  c = w->col != NULL ? &w->col[w->ix * FIELDS + w->f] : &w->own[w->f];
  if (c->n == 0 || c->bits != b) {
    c->bits = b;
    sphstab_format_double(x, c->s, sizeof c->s);
    c->n = strlen(c->s);
  }
  return w->last[w->f] = c;
}

/* ",x" for each of n numbers, then ",word" unless wd is NULL. */
static inline void csv(sphstab_map_csv *w, size_t n, const double *x, const word *wd)
{
  char *out = w->buf + w->len;
  size_t i;
  for (i = 0; i < n; i++, w->f++) {
    const memo *m = number(w, x[i]);
    *out++ = ',';
    memcpy(out, m->s, sizeof m->s); /* all of it: the row has room */
    out += m->n;
  }
  if (wd != NULL) {
    *out++ = ',';
    if (wd->n < sizeof wd->s)
      memcpy(out, wd->s, sizeof wd->s); /* all of it: the row has room */
    else
      memcpy(out, wd->p, wd->n);
    out += wd->n;
  }
  w->len = (size_t)(out - w->buf);
}

/* The word of a cell verdict and of a verdict ("?" out of range). */
static const word *cell_word(const sphstab_map_csv *w, sphstab_cell_verdict v)
{
  return &w->cell_words[(unsigned)v < SPHSTAB_CELL_COUNT ? (int)v : SPHSTAB_CELL_COUNT];
}

static const word *verdict_word(const sphstab_map_csv *w, sphstab_verdict v)
{
  return &w->verdict_words[(unsigned)v < SPHSTAB_VERDICT_COUNT ? (int)v : SPHSTAB_VERDICT_COUNT];
}

int sphstab_map_csv_row(sphstab_map_csv *w, size_t i, const sphstab_map_cell *cell,
                        const sphstab_map_cell *without, char *buf, size_t size, size_t *length)
{
  const sphstab_map_cell *c = cell, *c0 = without;
  word wd;
  sphstab_map_point pt;
  double a[3];
  size_t nx;
  if (w == NULL || c == NULL || buf == NULL || length == NULL || size < SPHSTAB_MAP_CSV_ROW_SIZE ||
      (w->without && c0 == NULL) || c->criterion_sign < -1 || c->criterion_sign > 1 ||
      sphstab_map_plan_point(w->mp, i % w->spec.nx, i / w->spec.nx, &pt) != SPHSTAB_OK)
    return SPHSTAB_EINVAL;
  nx = w->spec.nx;
  if (pt.kernel != w->k) { /* the fields before h/dx: the kernel's own in a kernel map */
    snprintf(w->head, sizeof w->head, "%s,%s,%s,%s,%s%s", w->word, w->mode,
             sphstab_kernel_name(w->k = pt.kernel),
             SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_FORM, w->p.form),
             SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_DENSITY, w->p.density), w->mid);
    w->nhead = strlen(w->head);
  }
  w->buf = buf;
  w->len = 0;
  w->ix = i % nx;
  w->f = 0;
  text(w, w->head, w->nhead);
  a[0] = pt.h_over_dx, a[1] = pt.strain;
  a[2] = w->spec.one_mode ? w->spec.theta[0] * w->spec.angle_unit : c->theta[0];
  csv(w, 3, a, cell_word(w, c->verdict));
  csv(w, 1, &c->criterion, &w->signs[c->criterion_sign + 1]);
  a[0] = c->growth, a[1] = c->dt_max_cfl;
  csv(w, 2, a, verdict_word(w, c->scene_verdict));
  text(w, w->tail, w->ntail);
  csv(w, (size_t)(w->p.dim - 1), c->theta + 1, NULL);
  if (w->schemes) {
    csv(w, 1, &pt.as_epsilon, NULL);
    text(w, w->sch, w->nsch);
    wd = word_of(SPHSTAB__ENUM_WORD(SPHSTAB_ENUM_INTEGRATOR, w->p.integrator));
    csv(w, 1, &pt.background_pressure, &wd);
  }
  if (w->without) {
    a[0] = c0->growth, a[1] = c0->dt_max_cfl;
    csv(w, 0, a, cell_word(w, c0->verdict));
    csv(w, 0, a, verdict_word(w, c0->scene_verdict));
    wd = word_of(sphstab_map_remedy_effect(w->mp, c, c0));
    csv(w, 2, a, &wd);
  }
  if (w->given)
    csv(w, 1, &pt.x, NULL);
  w->buf[w->len++] = '\n';
  w->buf[w->len] = '\0';
  *length = w->len;
  return SPHSTAB_OK;
}
