/* test_report.c: the library's report functions and prestress deviator against the calls and closed forms they stand for. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "sphstab.h"

/*
 * sphstab_report_cell, _mode and _basis write what sphstab-map --report
 * prints (its baselines hold the bytes, tests/test_map_report.c the
 * numbers); here, their own contract:
 *   - a number of a line is the API's value bit for bit (the text reads
 *     back exactly): mode_s and mode_growth_rate of sphstab_rs_k and
 *     sphstab_growth_rate_k, growth_rate of the cell;
 *   - the snprintf rule: the length with size 0 and a NULL buffer, a cut
 *     text that is the start of the whole, every call the same length;
 *   - every error: EINVAL for NULL and for a cell without every part,
 *     EDOM for a mode that is not finite with *failed "r and s" and the
 *     buffer untouched.
 * sphstab_report_scene: the state as given (a strain, or a stress and a
 * sound speed) and the scene's numbers bit for bit, the snprintf rule, the
 * errors.  The CSV writer's rows read back to the records they write; the
 * codes and the remedy's effect on cells made for the purpose.  The map's
 * text and matrix: the snprintf rule, a row of glyphs per y value, the
 * matrix's values the codes, and every error (EINVAL, ENOTSUP for a plan
 * that is none of sphstab-map's maps).
 * sphstab_prestress_deviator against the closed forms s (n n^T - I/3),
 * s (I/3 - n n^T) and s (n m^T + m n^T) with m a unit vector normal to n,
 * to TOL = 16 eps of |s| (a few roundings of the normalised axis), over
 * every kind and dimension, and its error codes.
 */

#define TOL (16.0 * DBL_EPSILON)

/* The number after "key: " in text, or NaN. */
static double value(const char *text, const char *key)
{
  char pat[80];
  const char *at;
  snprintf(pat, sizeof pat, "\n%s: ", key);
  at = strstr(text, pat);
  return at != NULL ? strtod(at + strlen(pat), NULL) : (double)NAN;
}

static sphstab_scene *scene(int dim)
{
  sphstab_params p;
  sphstab_scene *sc;
  int st;
  sphstab_params_init(&p);
  p.dim = dim;
  p.h = 1.385;
  p.alpha = 0.25;
  p.dt = 0.0873;
  sc = sphstab_scene_alloc(&p, &st);
  check_int(st, SPHSTAB_OK, "a %dD scene", dim);
  return sc;
}

static void test_lines(void)
{
  static char buf[1 << 15], cut[40];
  sphstab_scene *sc = scene(1), *sc2 = scene(2);
  sphstab_cell cl, part;
  double theta = 2.385, th2[2] = {2.385, -0.7}, r, s, g;
  size_t len, len0, len2;
  const char *failed = NULL;
  test_begin("sphstab_report_cell and _mode: the API's numbers, the snprintf rule, the errors");
  if (sc == NULL || sc2 == NULL)
    goto out;
  check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &cl), SPHSTAB_OK, "the cell");
  check_int(sphstab_report_cell(sc, &cl, NULL, 0, &len0), SPHSTAB_OK, "the length alone");
  check_int(sphstab_report_cell(sc, &cl, buf, sizeof buf, &len), SPHSTAB_OK, "the cell's lines");
  check_true(len == len0 && strlen(buf) == len, "length %zu, %zu alone, %zu written", len, len0,
             strlen(buf));
  check_true(strncmp(buf, "verdict: ", 9) == 0, "the cell starts with its verdict");
  check_true(value(buf, "growth_rate") == cl.rate, "growth_rate is the cell's rate exactly");
  check_int(sphstab_report_cell(sc, &cl, cut, sizeof cut, &len), SPHSTAB_OK, "a short buffer");
  check_true(len == len0 && strlen(cut) == sizeof cut - 1 && strncmp(cut, buf, sizeof cut - 1) == 0,
             "cut as snprintf cuts: '%s'", cut);
  check_int(sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_VERDICT, &part), SPHSTAB_OK, "a partial cell");
  check_int(sphstab_report_cell(sc, &part, buf, sizeof buf, &len), SPHSTAB_EINVAL,
            "a cell without every part");
  check_int(sphstab_report_cell(NULL, &cl, buf, sizeof buf, &len), SPHSTAB_EINVAL, "NULL scene");
  check_int(sphstab_report_cell(sc, &cl, NULL, 8, &len), SPHSTAB_EINVAL, "NULL buffer, size 8");
  check_int(sphstab_report_cell(sc, &cl, buf, sizeof buf, NULL), SPHSTAB_EINVAL, "NULL length");

  check_int(sphstab_report_mode(sc, &theta, buf, sizeof buf, &len, &failed), SPHSTAB_OK,
            "the mode theta = 2.385");
  check_int(sphstab_rs_k(sc, &theta, &r, &s), SPHSTAB_OK, "r and s");
  check_int(sphstab_growth_rate_k(sc, &theta, &g), SPHSTAB_OK, "its growth rate");
  check_true(buf[0] == '\n' && value(buf, "mode_theta") == theta && value(buf, "mode_s") == s &&
                 value(buf, "mode_r") == r && value(buf, "mode_growth_rate") == g,
             "theta, r, s and the growth rate read back exactly");
  check_true(strstr(buf, "\nmode_amplification_row_2: ") != NULL &&
                 strstr(buf, "\nmode_amplification_row_3: ") == NULL,
             "the 1D leapfrog's matrix has two rows");
  check_int(sphstab_report_mode(sc2, th2, buf, sizeof buf, &len2, NULL), SPHSTAB_OK, "a 2D mode");
  check_true(strstr(buf, "\nmode_R_row_2: ") != NULL && strstr(buf, "\nmode_r: ") == NULL,
             "in 2D the matrices R and S, not r and s");
  theta = NAN;
  strcpy(buf, "untouched");
  check_int(sphstab_report_mode(sc, &theta, buf, sizeof buf, &len, &failed), SPHSTAB_EDOM,
            "a mode that is not finite");
  check_true(failed != NULL && strcmp(failed, "r and s") == 0 && strcmp(buf, "untouched") == 0,
             "names r and s (%s) and writes nothing", failed ? failed : "NULL");
  check_int(sphstab_report_mode(sc, NULL, buf, sizeof buf, &len, NULL), SPHSTAB_EINVAL,
            "NULL theta");

  check_int(sphstab_report_basis(sc, buf, sizeof buf, &len), SPHSTAB_OK, "the 1D basis");
  check_true(strcmp(buf, "dv^{n-1/2}, dx^n") == 0 && len == strlen(buf), "'%s'", buf);
  check_int(sphstab_report_basis(sc2, buf, sizeof buf, &len), SPHSTAB_OK, "the 2D basis");
  check_true(strcmp(buf, "dv^{n-1/2} (2), dx^n (2)") == 0, "'%s'", buf);
  check_int(sphstab_report_basis(NULL, buf, sizeof buf, &len), SPHSTAB_EINVAL, "NULL scene");
out:
  sphstab_scene_free(sc);
  sphstab_scene_free(sc2);
  test_end();
}

/* The closed form of kind's deviator along the unit n (m: a unit normal to n) times s. */
static void closed(int kind, const double n[3], const double m[3], double s, double out[9])
{
  int a, b;
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++) {
      double nn = n[a] * n[b], third = a == b ? 1.0 / 3.0 : 0.0;
      out[3 * a + b] = kind == SPHSTAB_PRESTRESS_UNIAXIAL  ? s * (nn - third)
                       : kind == SPHSTAB_PRESTRESS_BIAXIAL ? s * (third - nn)
                       : kind == SPHSTAB_PRESTRESS_SHEAR   ? s * (n[a] * m[b] + m[a] * n[b])
                                                           : 0.0;
    }
}

static void test_prestress(void)
{
  static const double axis[3] = {2.385, -0.7, 1.3};
  const double s = -0.0173;
  double dev[9], want[9], n[3] = {0, 0, 0}, m[3], len, worst = 0.0;
  int kind, dim, a, b;
  test_begin("sphstab_prestress_deviator: the closed forms, every kind and dimension; the errors");
  for (dim = 1; dim <= 3; dim++)
    for (kind = 0; kind < SPHSTAB_PRESTRESS_COUNT; kind++) {
      int st = sphstab_prestress_deviator((sphstab_prestress)kind, dim, axis, s, dev);
      if (kind == SPHSTAB_PRESTRESS_SHEAR && dim == 1) {
        check_int(st, SPHSTAB_ENOTSUP, "shear in 1D");
        continue;
      }
      check_int(st, SPHSTAB_OK, "kind %d in %dD", kind, dim);
      for (a = 0, len = 0.0; a < 3; a++)
        len += a < dim ? axis[a] * axis[a] : 0.0;
      for (a = 0; a < 3; a++)
        n[a] = a < dim ? axis[a] / sqrt(len) : 0.0;
      len = hypot(n[0], n[1]); /* m: any unit normal to n gives the shear's n m^T + m n^T up to
                                  the choice; the library's, n turned about z */
      m[0] = -n[1] / len, m[1] = n[0] / len, m[2] = 0.0;
      closed(kind, n, m, s, want);
      if (dim == 1) /* 1D reads xx */
        for (a = 1; a < 9; a++)
          want[a] = 0.0;
      if (dim == 2) { /* the in-plane block, zz = -(xx + yy) */
        want[2] = want[5] = want[6] = want[7] = 0.0;
        want[8] = -(want[0] + want[4]);
      }
      for (a = 0; a < 3; a++)
        for (b = 0; b < 3; b++)
          worst = fmax(worst, fabs(dev[3 * a + b] - want[3 * a + b]) / fabs(s));
      check_true(fabs(dev[0] + dev[4] + dev[8]) <= TOL * fabs(s) || dim == 1, "traceless");
    }
  check_true(worst <= TOL, "the closed forms to %.3g of |s| (tolerance %.3g)", worst, TOL);
  memcpy(want, dev, sizeof dev);
  check_int(sphstab_prestress_deviator(SPHSTAB_PRESTRESS_UNIAXIAL, 2, NULL, s, dev), SPHSTAB_EINVAL,
            "NULL axis");
  check_int(sphstab_prestress_deviator(SPHSTAB_PRESTRESS_COUNT, 2, axis, s, dev), SPHSTAB_EINVAL,
            "an unknown kind");
  check_int(sphstab_prestress_deviator(SPHSTAB_PRESTRESS_UNIAXIAL, 4, axis, s, dev), SPHSTAB_EINVAL,
            "dim 4");
  n[0] = n[1] = 0.0;
  check_int(sphstab_prestress_deviator(SPHSTAB_PRESTRESS_BIAXIAL, 2, n, s, dev), SPHSTAB_EDOM,
            "a zero axis");
  n[0] = INFINITY;
  check_int(sphstab_prestress_deviator(SPHSTAB_PRESTRESS_BIAXIAL, 2, n, s, dev), SPHSTAB_EDOM,
            "an infinite axis");
  check_int(sphstab_prestress_deviator(SPHSTAB_PRESTRESS_SHEAR, 3, axis, NAN, dev), SPHSTAB_EDOM,
            "a NaN magnitude");
  check_true(memcmp(want, dev, sizeof dev) == 0, "nothing written on failure");
  check_true(
      strcmp(sphstab_enum_name(SPHSTAB_ENUM_PRESTRESS, SPHSTAB_PRESTRESS_BIAXIAL), "biaxial") == 0,
      "the kinds' names are the library's (sphstab-map --prestress)");
  test_end();
}

/* The CSV writer over a small map of the paper's scene with artificial
 * stress, against the records it writes and the contract's errors; the
 * codes and the remedy's effect on cells made for the purpose. */
static void test_csv(void)
{
  static char buf[SPHSTAB_MAP_CSV_ROW_SIZE];
  sphstab_params p;
  sphstab_map_spec s;
  sphstab_map_error e;
  sphstab_map_plan *mp;
  sphstab_map_cell cells[6], c0, c1;
  sphstab_map_csv *w;
  size_t len, i;
  int st;
  test_begin("sphstab_map_csv: the records' numbers, the schemes' columns, the errors; codes");
  sphstab_params_init(&p);
  p.as_epsilon = 0.3;
  sphstab_map_spec_init(&s);
  s.nx = 3, s.ny = 2;
  check_true(!sphstab_params_schemes_default(&p), "as_epsilon 0.3 is not the default");
  mp = sphstab_map_plan_alloc(&p, &s, &e);
  check_true(mp != NULL, "the plan");
  if (mp == NULL)
    goto out;
  check_int(sphstab_map_eval(mp, 1, cells, 6, &e, NULL, NULL), SPHSTAB_OK, "the records");
  w = sphstab_map_csv_alloc(mp, 0, &st);
  check_int(st, SPHSTAB_OK, "the writer");
  check_int(sphstab_map_csv_header(w, buf, sizeof buf, &len), SPHSTAB_OK, "the header");
  check_true(strncmp(buf, "map,theta_mode,kernel,", 22) == 0 && strstr(buf, ",as_epsilon,") &&
                 !strstr(buf, "remedy") && len == strlen(buf) && buf[len - 1] == '\n',
             "the header has the schemes' columns: %s", buf);
  for (i = 0; i < 6; i++) {
    char *f;
    size_t k;
    check_int(sphstab_map_csv_row(w, i, &cells[i], NULL, buf, sizeof buf, &len), SPHSTAB_OK,
              "row %zu", i);
    for (f = buf, k = 0; k < 14 && f != NULL; k++) /* to the 15th column, growth */
      f = strchr(f, ',') + 1;
    check_true(strncmp(buf, "strain,max,cubic,", 17) == 0 && strtod(f, NULL) == cells[i].growth,
               "row %zu: the growth reads back exactly: %s", i, buf);
  }
  check_int(sphstab_map_csv_row(w, 6, &cells[0], NULL, buf, sizeof buf, &len), SPHSTAB_EINVAL,
            "a record beyond the map");
  check_int(sphstab_map_csv_row(w, 0, &cells[0], NULL, buf, sizeof buf - 1, &len), SPHSTAB_EINVAL,
            "less room than SPHSTAB_MAP_CSV_ROW_SIZE");
  sphstab_map_csv_free(w);
  w = sphstab_map_csv_alloc(mp, 1, &st);
  check_int(sphstab_map_csv_row(w, 0, &cells[0], NULL, buf, sizeof buf, &len), SPHSTAB_EINVAL,
            "a writer with the remedy's columns needs the cell without it");
  sphstab_map_csv_free(w);
  sphstab_map_csv_free(NULL);
  check_true(sphstab_map_csv_alloc(NULL, 0, &st) == NULL && st == SPHSTAB_EINVAL, "NULL plan");
  memset(&c0, 0, sizeof c0);
  c1 = c0;
  c0.verdict = SPHSTAB_CELL_UNSTABLE, c0.criterion_sign = 1, c0.boundary_grows = 1;
  c1.verdict = SPHSTAB_CELL_UNSTABLE_DT;
  check_int(sphstab_map_cell_code(mp, &c0), SPHSTAB_MAP_CODE_2DX,
            "unstable, a zone-boundary mode grows");
  c0.criterion_sign = -1, c0.boundary_grows = 0;
  check_int(sphstab_map_cell_code(mp, &c0), SPHSTAB_MAP_CODE_UNSTABLE, "unstable elsewhere");
  check_int(sphstab_map_cell_code(mp, &c1), SPHSTAB_MAP_CODE_UNSTABLE_DT, "unstable at dt");
  check_true(strcmp(sphstab_map_remedy_effect(mp, &c1, &c0), "helps") == 0 &&
                 strcmp(sphstab_map_remedy_effect(mp, &c0, &c1), "hurts") == 0 &&
                 strcmp(sphstab_map_remedy_effect(mp, &c1, &c1), "same") == 0 &&
                 sphstab_map_remedy_effect(mp, NULL, &c1) == NULL,
             "the remedy helps, hurts or changes nothing by the codes' danger");
  check_int(sphstab_map_cell_code(NULL, &c0), -1, "NULL plan");
  sphstab_map_plan_free(mp);
out:
  test_end();
}

static void test_scene_lines(void)
{
  static char buf[4096], cut[40];
  sphstab_scene *sc = scene(2);
  double given[2] = {0.01, 1.25};
  size_t len, len0;
  test_begin("sphstab_report_scene: the state as given, the scene's numbers, the errors");
  check_int(sphstab_report_scene(sc, -0.01, NULL, NULL, 0, &len0), SPHSTAB_OK, "the length alone");
  check_int(sphstab_report_scene(sc, -0.01, NULL, buf, sizeof buf, &len), SPHSTAB_OK, "a strain");
  check_true(len == len0 && strlen(buf) == len &&
                 strncmp(buf, "sphstab report: one scene", 25) == 0 &&
                 value(buf, "strain") == -0.01 && value(buf, "rho") == sphstab_scene_density(sc) &&
                 value(buf, "sound_speed") == sphstab_scene_sound_speed(sc) &&
                 strstr(buf, "given_stress") == NULL && strstr(buf, "\nas_epsilon: ") == NULL,
             "the strain, rho and c exactly, no schemes at their defaults");
  check_int(sphstab_report_scene(sc, 0.0, given, buf, sizeof buf, &len), SPHSTAB_OK, "a stress");
  check_true(value(buf, "given_stress") == 0.01 && value(buf, "given_sound_speed") == 1.25 &&
                 strstr(buf, "\nstrain: ") == NULL,
             "the stress and sound speed as given");
  check_int(sphstab_report_scene(sc, -0.01, NULL, cut, sizeof cut, &len), SPHSTAB_OK, "cut");
  check_true(strlen(cut) == sizeof cut - 1 && len == len0, "a cut text, the whole length");
  check_int(sphstab_report_scene(NULL, 0.0, NULL, buf, sizeof buf, &len), SPHSTAB_EINVAL,
            "NULL scene");
  check_int(sphstab_report_scene(sc, 0.0, NULL, NULL, 8, &len), SPHSTAB_EINVAL, "NULL buffer");
  check_int(sphstab_report_scene(sc, 0.0, NULL, buf, sizeof buf, NULL), SPHSTAB_EINVAL,
            "NULL length");
  sphstab_scene_free(sc);
  test_end();
}

static void test_text(void)
{
  static char buf[1 << 14];
  sphstab_params p;
  sphstab_map_spec s;
  sphstab_map_error e;
  sphstab_map_plan *mp, *other;
  sphstab_map_cell cells[12];
  sphstab_map_view v;
  size_t len, len0, rows = 0;
  const char *c;
  test_begin("sphstab_map_text and _matrix: the snprintf rule, rows, codes, errors");
  sphstab_params_init(&p);
  sphstab_map_spec_init(&s);
  s.nx = 4, s.ny = 3;
  mp = sphstab_map_plan_alloc(&p, &s, &e);
  s.y_axis = SPHSTAB_MAP_AXIS_CFL; /* no map of sphstab-map's */
  s.y_lo = 0.1, s.y_hi = 0.3;
  other = sphstab_map_plan_alloc(&p, &s, &e);
  check_true(mp != NULL && other != NULL, "the plans");
  if (mp == NULL || other == NULL)
    goto out;
  check_int(sphstab_map_eval(mp, 1, cells, 12, &e, NULL, NULL), SPHSTAB_OK, "the records");
  sphstab_map_view_init(&v);
  check_int(sphstab_map_text(mp, &v, cells, NULL, NULL, 0, &len0), SPHSTAB_OK, "the length");
  check_int(sphstab_map_text(mp, &v, cells, NULL, buf, sizeof buf, &len), SPHSTAB_OK, "the text");
  for (c = buf; (c = strstr(c, " |")) != NULL; c++)
    rows++;
  check_true(len == len0 && strlen(buf) == len && rows == 3 &&
                 strncmp(buf, "sphstab stability map: verdict", 30) == 0,
             "the header and one row a strain (%zu rows)", rows);
  check_int(sphstab_map_matrix(mp, &v, cells, buf, sizeof buf, &len), SPHSTAB_OK, "the matrix");
  c = strrchr(buf, ' ');
  check_true(buf[0] == '#' && c != NULL &&
                 strtod(c, NULL) == (double)sphstab_map_cell_code(mp, &cells[11]),
             "the last value is the last cell's code");
  check_int(sphstab_map_text(other, &v, cells, NULL, buf, sizeof buf, &len), SPHSTAB_ENOTSUP,
            "a CFL axis is none of sphstab-map's maps");
  sphstab_map_plan_free(other);
  s.y_axis = SPHSTAB_MAP_AXIS_STRAIN, s.y_lo = -0.1, s.y_hi = 0.1;
  s.one_mode = 1, s.theta[0] = 1.0; /* --theta pi, in units of pi */
  other = sphstab_map_plan_alloc(&p, &s, &e);
  check_int(sphstab_map_eval(other, 1, cells, 12, &e, NULL, NULL), SPHSTAB_OK, "theta pi");
  check_int(sphstab_map_text(other, &v, cells, NULL, buf, sizeof buf, &len0), SPHSTAB_OK, "pi");
  sphstab_map_plan_free(other);
  s.angle_unit = 1.0, s.theta[0] = 3.14159265358979323846; /* the same mode in radians */
  other = sphstab_map_plan_alloc(&p, &s, &e);
  check_int(sphstab_map_text(other, &v, cells, NULL, buf + len0 + 1, sizeof buf - len0 - 1, &len),
            SPHSTAB_OK, "radians");
  check_true(len == len0 && memcmp(buf, buf + len0 + 1, len) == 0 && strstr(buf, "2 dx mode only"),
             "the mode pi in either angle unit: the same text, the 2 dx mode's words");
  s.theta[0] = 1.0; /* one radian: no map of sphstab-map's */
  sphstab_map_plan_free(other);
  other = sphstab_map_plan_alloc(&p, &s, &e);
  check_int(sphstab_map_text(other, &v, cells, NULL, buf, sizeof buf, &len), SPHSTAB_ENOTSUP,
            "one mode a cell other than pi");
  check_int(sphstab_map_text(NULL, &v, cells, NULL, buf, sizeof buf, &len), SPHSTAB_EINVAL,
            "NULL plan");
  check_int(sphstab_map_matrix(mp, &v, NULL, buf, sizeof buf, &len), SPHSTAB_EINVAL, "NULL cells");
  check_int(sphstab_map_text(mp, &v, cells, NULL, NULL, 8, &len), SPHSTAB_EINVAL, "NULL buffer");
  v.show = SPHSTAB_MAP_SHOW_COUNT;
  check_int(sphstab_map_text(mp, &v, cells, NULL, buf, sizeof buf, &len), SPHSTAB_EINVAL,
            "a show out of range");
  sphstab_map_view_init(NULL);
out:
  sphstab_map_plan_free(mp);
  sphstab_map_plan_free(other);
  test_end();
}

int main(void)
{
  test_lines();
  test_scene_lines();
  test_text();
  test_prestress();
  test_csv();
  return check_summary();
}
