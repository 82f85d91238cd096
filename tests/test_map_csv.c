/* test_map_csv.c: sphstab-map's CSV and matrix, cell by cell, against the library. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>

#include "check.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * Runs $B/sphstab-map (B from the environment, as tests/run.sh is
 * called by make) and checks every CSV row against an independent
 * recomputation: a fresh sphstab_scene_alloc per cell (the example re-plans
 * one scene per column with sphstab_scene_set_params), the paper's closed
 * form of the criterion for the cubic (docs/theory.md section 14), and the
 * time-step limits against the eigenvalues of the amplification matrix on
 * either side of the reported dt_max.  The verdict at the row's dt: where the
 * CSV says "unstable-dt" the reported fastest mode must grow at that dt by
 * its eigenvalues (|lambda| > 1), and the scene's own verdict (column
 * scene_verdict) is sphstab_stability's.  Every number must be written in
 * its shortest form that reads back exactly (the first of %.15g, %.16g,
 * %.17g that strtod returns unchanged, recomputed here).
 *
 * Tolerances: values the library computes by the same arithmetic on another
 * path (verdict, criterion, dt_max, growth) must agree to SAME_PATH = 8 eps
 * relative; the closed-form criterion to CLOSED = 1e-12 relative (a few
 * roundings of sums of order one, plus the printed 17 digits); |lambda| <= 1
 * to NEUTRAL = 1e-12 below dt_max, and > 1 + NEUTRAL above it (1e-6
 * relative beyond, where |lambda| - 1 is of order sqrt(1e-6)), with
 * 2 sqrt(bound) dt for modes that are neutral to round-off (|s| at most the
 * library's round-off bound, tested at dt <= 10 h/c, where
 * |lambda| - 1 ~ sqrt(|s|) dt); matrix values
 * (printed with 10 digits) to MATRIX = 1e-9 relative.
 */

#define SAME_PATH (8.0 * DBL_EPSILON)
#define CLOSED 1e-12
#define NEUTRAL 1e-12
#define MATRIX 1e-9
#define MAXROWS 4096

typedef struct {
  char map[16], mode[16], kernel[32], form[16], density[16], verdict[16], scene[16], lattice[16];
  double alpha, epsilon, cfl, hdx, strain, theta, crit, growth, dtmax;
  int sign, dim, shortest;
} row;

#define HEADER                                                                                     \
  "map,theta_mode,kernel,form,density,alpha,epsilon,cfl,h_over_dx,strain,theta,verdict,"           \
  "criterion,criterion_sign,growth,dtmax_cfl,scene_verdict,dim,lattice\n"
#define NFIELD 19

static const char *const form_names[] = {"paper", "asymmetric", "symmetric", "difference"};
static const char *const density_names[] = {"neighbour", "summation", "continuity"};

static row rows[MAXROWS];

static FILE *run_map(const char *args)
{
  char cmd[1200];
  const char *b = getenv("B");
  snprintf(cmd, sizeof cmd, "%s/sphstab-map %s", b ? b : "build", args);
  return popen(cmd, "r");
}

/* Split a CSV line in place; returns the number of fields. */
static int split(char *line, char **f, int max)
{
  int n = 0;
  char *p = line;
  while (n < max) {
    f[n++] = p;
    p = strchr(p, ',');
    if (p == NULL)
      break;
    *p++ = '\0';
  }
  return n;
}

static void copy(char *dst, size_t size, const char *src) { snprintf(dst, size, "%s", src); }

/* 1 if the number field f is in its shortest exact form. */
static int is_shortest(const char *f)
{
  char buf[40];
  double x = strtod(f, NULL);
  int prec;
  for (prec = 15; prec <= 17; prec++) {
    snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (strtod(buf, NULL) == x)
      break;
  }
  return strcmp(buf, f) == 0;
}

/* Run the example with --format csv and read its rows; -1 on failure. */
static int read_csv(const char *args, row *out, int max)
{
  char full[1024], line[1024], *f[24];
  static const int numeric[] = {5, 6, 7, 8, 9, 10, 12, 14, 15};
  size_t k;
  FILE *p;
  int n = 0, st;
  snprintf(full, sizeof full, "%s --format csv", args);
  p = run_map(full);
  if (p == NULL)
    return -1;
  if (fgets(line, sizeof line, p) == NULL || strcmp(line, HEADER) != 0) {
    pclose(p);
    return -1;
  }
  while (n < max && fgets(line, sizeof line, p) != NULL) {
    row *w = &out[n];
    line[strcspn(line, "\n")] = '\0';
    if (split(line, f, 24) != NFIELD) {
      pclose(p);
      return -1;
    }
    copy(w->map, sizeof w->map, f[0]);
    copy(w->mode, sizeof w->mode, f[1]);
    copy(w->kernel, sizeof w->kernel, f[2]);
    copy(w->form, sizeof w->form, f[3]);
    copy(w->density, sizeof w->density, f[4]);
    w->alpha = strtod(f[5], NULL);
    w->epsilon = strtod(f[6], NULL);
    w->cfl = strtod(f[7], NULL);
    w->hdx = strtod(f[8], NULL);
    w->strain = strtod(f[9], NULL);
    w->theta = strtod(f[10], NULL);
    copy(w->verdict, sizeof w->verdict, f[11]);
    w->crit = strtod(f[12], NULL);
    w->sign = (int)strtol(f[13], NULL, 10);
    w->growth = strtod(f[14], NULL);
    w->dtmax = strtod(f[15], NULL);
    copy(w->scene, sizeof w->scene, f[16]);
    w->dim = (int)strtol(f[17], NULL, 10);
    copy(w->lattice, sizeof w->lattice, f[18]);
    w->shortest = 1;
    for (k = 0; k < sizeof numeric / sizeof numeric[0]; k++)
      w->shortest = w->shortest && is_shortest(f[numeric[k]]);
    n++;
  }
  st = pclose(p);
  return st == 0 ? n : -1;
}

static int index_of(const char *s, const char *const *names, int n)
{
  int i;
  for (i = 0; i < n; i++) {
    if (strcmp(s, names[i]) == 0)
      return i;
  }
  return 0;
}

/* The parameters of a row with time step dt (dx = m = K = 1). */
static sphstab_params params_of(const row *w, double rho, double dt)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find(w->kernel);
  p.dx = 1.0;
  p.h = w->hdx;
  p.mass = 1.0;
  p.rho0 = rho * (1.0 - w->strain);
  p.bulk_modulus = 1.0;
  p.alpha = w->alpha;
  p.epsilon = w->epsilon;
  p.dt = dt;
  p.form = (sphstab_form)index_of(w->form, form_names, 4);
  p.density = (sphstab_density)index_of(w->density, density_names, 3);
  return p;
}

/* A fresh scene for the row, with dt = cfl h / c of its state; *c, *rho. */
static sphstab_scene *scene_of(const row *w, double *c, double *rho)
{
  sphstab_params p = params_of(w, 1.0, 1.0);
  sphstab_scene *s = scene_or_exit(&p);
  *rho = sphstab_scene_density(s);
  sphstab_scene_free(s);
  p = params_of(w, *rho, 1.0);
  s = scene_or_exit(&p);
  *c = sphstab_scene_sound_speed(s);
  sphstab_scene_free(s);
  p = params_of(w, *rho, w->cfl * w->hdx / *c);
  return scene_or_exit(&p);
}

/* Largest |lambda| at theta of the row's scene with time step dt. */
static double lambda_max(const row *w, double rho, double dt, double theta)
{
  sphstab_params p = params_of(w, rho, dt);
  sphstab_scene *s = scene_or_exit(&p);
  double re[3], im[3];
  size_t n;
  int st = sphstab_eigenvalues(s, theta, re, im, &n);
  sphstab_scene_free(s);
  check_int(st, SPHSTAB_OK, "eigenvalues at theta %g", theta);
  return hypot(re[0], im[0]);
}

/* dt_max of a single mode, as c dt_max / h, against the eigenvalues on
 * either side of it. */
static void check_mode_limit(const row *w, double rho, double c, double theta, int marginal,
                             double bound)
{
  double dt = w->dtmax * w->hdx / c, dt10 = 10.0 * w->hdx / c, lo, hi;
  /* A marginal mode's s is zero to round-off: |s| <= bound (the library's
   * sphstab_s_roundoff), either sign, so at step dt its |lambda| - 1 is up
   * to sqrt(bound) dt (the root 1 + sqrt(s) dt + O(s dt^2) of a small
   * positive s); twice that is allowed. */
  double slack = marginal ? 2.0 * sqrt(bound) * dt10 + NEUTRAL : NEUTRAL;
  if (w->dtmax == 0.0) {
    check_true(lambda_max(w, rho, w->cfl * w->hdx / c, theta) > 1.0 + NEUTRAL,
               "h/dx %g strain %g theta %g: dt_max = 0 but the mode does not grow", w->hdx,
               w->strain, theta);
  } else if (!isfinite(w->dtmax)) {
    check_true(lambda_max(w, rho, dt10, theta) <= 1.0 + slack,
               "h/dx %g strain %g theta %g: no dt limit, yet |lambda| > 1 at dt = 10 h/c", w->hdx,
               w->strain, theta);
  } else {
    lo = lambda_max(w, rho, dt * (1.0 - 1e-7), theta);
    hi = lambda_max(w, rho, dt * (1.0 + 1e-6), theta);
    check_true(lo <= 1.0 + slack, "h/dx %g strain %g theta %g: |lambda| = %.17g just below dt_max",
               w->hdx, w->strain, theta, lo);
    check_true(hi > 1.0 + NEUTRAL, "h/dx %g strain %g theta %g: |lambda| = %.17g just above dt_max",
               w->hdx, w->strain, theta, hi);
  }
}

/* Sigma(eta) of the cubic (docs/theory.md section 14, from the paper's Fig. 5.1
 * geometry): sum over odd j < 2 eta of f''(j/eta). */
static double cubic_sigma(double eta)
{
  if (eta <= 1.0)
    return 3.0 - 1.5 / eta;
  if (eta <= 1.5)
    return -3.0 + 4.5 / eta;
  if (eta <= 2.5)
    return 0.0;
  return 3.0 - 7.5 / eta;
}

static const char *verdict_word(sphstab_verdict v)
{
  return v == SPHSTAB_UNSTABLE ? "unstable" : v == SPHSTAB_MARGINAL ? "marginal" : "stable";
}

/* One row: the recomputation through the API and the physics it implies. */
static void check_row(const row *w)
{
  double c, rho, crit, rate, theta;
  sphstab_scene *s = scene_of(w, &c, &rho);
  int st;

  st = sphstab_criterion(s, &crit);
  check_int(st, SPHSTAB_OK, "criterion");
  check_rel(w->crit, crit, SAME_PATH, "criterion at h/dx %g strain %g", w->hdx, w->strain);
  if (w->sign != 0)
    check_true((w->sign > 0) == (w->crit > 0), "h/dx %g strain %g: sign %d of criterion %g", w->hdx,
               w->strain, w->sign, w->crit);
  if (w->sign > 0 && strcmp(w->mode, "fixed") != 0)
    check_true(strcmp(w->verdict, "unstable") == 0,
               "h/dx %g strain %g: criterion > 0 is sufficient for instability, verdict %s", w->hdx,
               w->strain, w->verdict);

  check_true(w->shortest, "h/dx %g strain %g: a number not in its shortest exact form", w->hdx,
             w->strain);
  check_true(w->dim == 1 && strcmp(w->lattice, "chain") == 0, "dim %d lattice %s", w->dim,
             w->lattice);
  if (strcmp(w->mode, "max") == 0) {
    sphstab_verdict v;
    sphstab_params p;
    double dt;
    const char *want;
    st = sphstab_stability(s, &v, &dt);
    check_int(st, SPHSTAB_OK, "stability");
    sphstab_scene_get_params(s, &p);
    want = v == SPHSTAB_UNSTABLE ? "unstable" : p.dt > dt ? "unstable-dt" : verdict_word(v);
    check_true(strcmp(w->verdict, want) == 0, "h/dx %g strain %g cfl %g: verdict %s, want %s",
               w->hdx, w->strain, w->cfl, w->verdict, want);
    check_true(strcmp(w->scene, verdict_word(v)) == 0, "h/dx %g strain %g: scene verdict %s",
               w->hdx, w->strain, w->scene);
    if (strcmp(want, "unstable-dt") == 0)
      check_true(w->growth > 0.0 && lambda_max(w, rho, p.dt, w->theta) > 1.0 + NEUTRAL,
                 "h/dx %g strain %g cfl %g: unstable at this dt, but mode %g does not grow", w->hdx,
                 w->strain, w->cfl, w->theta);
    if (isfinite(dt))
      check_rel(w->dtmax, dt * c / w->hdx, SAME_PATH, "dt_max at h/dx %g strain %g", w->hdx,
                w->strain);
    else
      check_true(!isfinite(w->dtmax), "dt_max at h/dx %g strain %g is finite", w->hdx, w->strain);
    check_true((v == SPHSTAB_UNSTABLE) == (w->dtmax == 0.0),
               "h/dx %g strain %g: dt_max = 0 exactly when unstable", w->hdx, w->strain);
    st = sphstab_max_growth(s, &theta, &rate);
    check_int(st, SPHSTAB_OK, "max_growth");
    check_rel(w->growth, rate / c, SAME_PATH, "growth at h/dx %g strain %g", w->hdx, w->strain);
    check_rel(w->theta, theta, SAME_PATH, "fastest theta at h/dx %g strain %g", w->hdx, w->strain);
    if (v == SPHSTAB_UNSTABLE)
      check_true(w->growth > 0.0, "h/dx %g strain %g: unstable but growth %g", w->hdx, w->strain,
                 w->growth);
  } else {
    /* A single mode: theta = pi for "pi", the row's theta for "fixed". */
    /* Its sign is that of s(theta), 0 within the library's round-off bound
     * (at pi the criterion's sign). */
    double th = strcmp(w->mode, "pi") == 0 ? M_PI : w->theta, r, sv, bound;
    int sign;
    const char *want, *scene;
    check_true(strcmp(w->mode, "pi") != 0 || w->theta == M_PI, "theta of a pi map is %.17g",
               w->theta);
    st = sphstab_rs(s, th, &r, &sv);
    check_int(st, SPHSTAB_OK, "rs");
    st = sphstab_s_roundoff(s, th, &bound);
    check_int(st, SPHSTAB_OK, "s_roundoff");
    sign = fabs(sv) <= bound ? 0 : (sv > 0.0) - (sv < 0.0);
    if (th == M_PI)
      check_int(sign, w->sign, "s(pi) = %g has the criterion's sign", sv);
    scene = sign > 0 ? "unstable" : sign == 0 ? "marginal" : "stable";
    want = sign > 0 ? "unstable" : w->cfl > w->dtmax ? "unstable-dt" : scene;
    check_true(strcmp(w->verdict, want) == 0, "h/dx %g strain %g theta %g: verdict %s, want %s",
               w->hdx, w->strain, th, w->verdict, want);
    check_true(strcmp(w->scene, scene) == 0,
               "h/dx %g strain %g theta %g: scene verdict %s, want %s", w->hdx, w->strain, th,
               w->scene, scene);
    if (strcmp(want, "unstable-dt") == 0)
      check_true(lambda_max(w, rho, w->cfl * w->hdx / c, th) > 1.0 + NEUTRAL,
                 "h/dx %g strain %g theta %g: unstable at this dt, but |lambda| <= 1", w->hdx,
                 w->strain, th);
    st = sphstab_growth_rate(s, th, &rate);
    check_int(st, SPHSTAB_OK, "growth_rate");
    check_rel(w->growth, rate / c, SAME_PATH, "growth at h/dx %g strain %g theta %g", w->hdx,
              w->strain, th);
    if (th > 0.0)
      check_mode_limit(w, rho, c, th, sign == 0, bound);
  }

  /* The paper's criterion for the cubic: c_T T C_1 Sigma(h/dx) / h^3 with
   * T = -K strain, C_1 = 2/3, c_T = 1 (paper form, neighbour density). */
  if (strcmp(w->kernel, "cubic") == 0 && strcmp(w->form, "paper") == 0 &&
      strcmp(w->density, "neighbour") == 0) {
    double want = -w->strain * (2.0 / 3.0) * cubic_sigma(w->hdx) / (w->hdx * w->hdx * w->hdx);
    if (want == 0.0 || fabs(cubic_sigma(w->hdx)) < 1e-9)
      check_abs(w->crit, 0.0, 1e-15, "cubic criterion at h/dx %g strain %g (Sigma = 0)", w->hdx,
                w->strain);
    else
      check_rel(w->crit, want, CLOSED, "cubic criterion at h/dx %g strain %g", w->hdx, w->strain);
    if (w->hdx >= 1.5 - 1e-12 && w->hdx <= 2.5 + 1e-12)
      check_int(w->sign, 0, "cubic criterion sign in the band 1.5 <= h/dx <= 2.5 (%g)", w->hdx);
    else if (w->strain != 0.0)
      check_int(w->sign, (want > 0.0) - (want < 0.0), "cubic criterion sign at h/dx %g strain %g",
                w->hdx, w->strain);
  }
  sphstab_scene_free(s);
}

/* want_dt: the least number of rows that must be "unstable-dt" (the
 * regression of --cfl 5: c dt_max / h < 5 is unstable at this time step,
 * never "stable"). */
static void test_config(const char *what, const char *args, int want_rows, int want_dt)
{
  char name[256];
  int n, i, ndt = 0;
  snprintf(name, sizeof name, "sphstab-map CSV against the library: %s", what);
  test_begin(name);
  n = read_csv(args, rows, MAXROWS);
  check_int(n, want_rows, "rows of 'sphstab-map %s --format csv'", args);
  for (i = 0; i < n; i++) {
    check_row(&rows[i]);
    ndt += strcmp(rows[i].verdict, "unstable-dt") == 0;
  }
  check_true(ndt >= want_dt, "%d rows unstable at this time step, want at least %d", ndt, want_dt);
  test_end();
}

/* The matrix output of the default map against its CSV: shape, axes and
 * values (verdict codes and dt_max). */
static void test_matrix(void)
{
  static const char *const shows[] = {"verdict", "dtmax"};
  char line[8192], args[128];
  int n, k;
  test_begin("sphstab-map matrix output agrees with its CSV (default map)");
  n = read_csv("", rows, MAXROWS);
  check_int(n, 945, "CSV rows");
  for (k = 0; k < 2; k++) {
    FILE *p;
    int iy = 0, header = 0;
    snprintf(args, sizeof args, "--format matrix --show %s", shows[k]);
    p = run_map(args);
    if (p == NULL) {
      check_true(0, "popen");
      break;
    }
    while (fgets(line, sizeof line, p) != NULL) {
      char *q = line, *end;
      double v;
      int ix = -1;
      if (line[0] == '#')
        continue;
      v = strtod(q, &end);
      if (!header) {
        check_int((int)v, 45, "matrix column count");
        header = 1;
        for (q = end, ix = 0; (v = strtod(q, &end)), end != q; q = end, ix++)
          check_rel(v, rows[ix].hdx, MATRIX, "matrix x %d", ix);
        check_int(ix, 45, "matrix x values");
        continue;
      }
      check_rel(v, rows[(size_t)iy * 45].strain, MATRIX, "matrix y %d", iy);
      for (q = end, ix = 0; (v = strtod(q, &end)), end != q; q = end, ix++) {
        const row *w = &rows[(size_t)iy * 45 + (size_t)ix];
        if (k == 0) {
          int code = strcmp(w->verdict, "unstable") == 0      ? (w->sign > 0 ? 3 : 2)
                     : strcmp(w->verdict, "unstable-dt") == 0 ? 4
                     : strcmp(w->verdict, "marginal") == 0    ? 1
                                                              : 0;
          check_int((int)v, code, "verdict code at h/dx %g strain %g", w->hdx, w->strain);
        } else if (isfinite(w->dtmax)) {
          check_rel(v, w->dtmax, MATRIX, "dt_max at h/dx %g strain %g", w->hdx, w->strain);
        } else {
          check_true(!isfinite(v), "dt_max at h/dx %g strain %g", w->hdx, w->strain);
        }
      }
      check_int(ix, 45, "matrix row %d length", iy);
      iy++;
    }
    check_int(pclose(p), 0, "exit status of sphstab-map %s", args);
    check_int(iy, 21, "matrix rows (%s)", shows[k]);
  }
  test_end();
}

int main(void)
{
  test_config("default map (cubic, max over theta)", "", 945, 0);
  test_config("default map at theta = pi", "--theta pi", 945, 0);
  test_config("theta map", "--map theta --cols 12 --rows 13", 156, 0);
  test_config("kernel map", "--map kernel --cols 12", 96, 0);
  test_config("gaussian, symmetric, summation, viscous",
              "--kernel gaussian --form symmetric --density summation --alpha 0.7 "
              "--epsilon 0.01 --cfl 0.3 --cols 9 --rows 7",
              63, 0);
  test_config("quartic, asymmetric, continuity, viscous, theta = pi",
              "--kernel quartic --form asymmetric --density continuity --alpha 0.2 --cols 9 "
              "--rows 7 --theta pi",
              63, 0);
  test_config("quintic theta map, continuity, viscous",
              "--map theta --kernel quintic --density continuity --alpha 0.3 --cols 5 --rows 9 "
              "--at-strain -0.037",
              45, 0);
  /* Every stable or marginal cell of these has c dt_max / h < 5. */
  test_config("--cfl 5: unstable at this time step", "--cfl 5 --cols 12 --rows 5", 60, 20);
  test_config("--cfl 5 at theta = pi", "--theta pi --cfl 5 --cols 12 --rows 5", 60, 5);
  test_config("--cfl 5, theta map", "--map theta --cfl 5 --cols 6 --rows 9", 54, 10);
  test_config("--cfl 1.5, viscous, summation",
              "--cfl 1.5 --alpha 0.5 --density summation "
              "--cols 8 --rows 5",
              40, 5);
  test_matrix();
  return check_summary();
}
