/* test_map_nd.c: sphstab-map in 2D/3D (zone, direction, strain and kernel maps), cell by cell, against the long-double ND oracle. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>

#include "check.h"
#include "oracle_nd.h"
#include "sphstab.h"

/*
 * Runs $B/sphstab-map with --format csv (and matrix) and checks
 * what it prints against tests/oracle_nd.h, the long-double ND analysis
 * written for the tests (plain lattice sums, no plan, no fast path):
 *
 *   - one mode a cell (--map zone, --map direction), alpha = 0 so that S
 *     and R = 0 commute and each eigenvalue s of S is a 1D mode: the mode
 *     theta of the cell's grid point; its verdict (S has an eigenvalue
 *     > 0: unstable; negative definite: stable or unstable-dt by the
 *     cell's dt); its growth rate ln|lambda_max| / dt from the roots of
 *     lambda^2 - (2 + s dt^2) lambda + 1; its dt limit 2 / sqrt(-s_min);
 *   - every map: the criterion against the oracle's largest
 *     (c_T sigma / 4) T(K) over the zone-boundary modes, and its sign;
 *   - maximum over the zone (--map strain, --map kernel): the growth the
 *     CSV reports equals the oracle's rate at the reported fastest mode,
 *     is at least the largest growth of a dense zone map of the same
 *     scene (the library's search against a scan), and the verdict is
 *     unstable wherever that scan finds an unstable mode;
 *   - the matrix output's codes equal the CSV's verdicts (3 only where a
 *     zone-boundary mode of the criterion grows; never on one-mode maps).
 *
 * Tolerances.  The library's S agrees with the oracle's to ACC_S = 1e-12
 * of the norm of S (what tests/test_nd_analysis.c holds it to), so its
 * eigenvalues do too (Weyl).  A mode's verdict is checked where the
 * oracle's largest eigenvalue is beyond DECIDE = 100 ACC_S of the norm
 * (within it the library's round-off rule decides: skipped, and counted);
 * a rate and a dt limit to 2 ACC_S |S| times their derivative in s, plus
 * 64 eps relative (the library's cancellation-free roots and logarithm;
 * the CSV's numbers are exact doubles); the criterion to 1e-12 of
 * |c_T sigma / 4| sum_j (|W''_j| + |W'_j| / r_j), the scale of T(K); the
 * grid's theta to 4 eps of pi times the range (two roundings of the grid
 * point and one of the product).
 */

#define ACC_S 1e-12L
#define DECIDE (100.0L * ACC_S)
#define EPS_L ((long double)DBL_EPSILON)
#define MAXROWS 8192
#define MAXF 24

typedef struct {
  char verdict[16], scene[16];
  double hdx, strain, theta[3], crit, growth, dtmax, cfl;
  int sign;
} row;

static row rows[MAXROWS];

static FILE *run_map(const char *args)
{
  char cmd[1600];
  const char *b = getenv("B");
  snprintf(cmd, sizeof cmd, "%s/sphstab-map %s", b ? b : "build", args);
  return popen(cmd, "r");
}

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

static int column(char **names, int n, const char *name)
{
  int i;
  for (i = 0; i < n; i++)
    if (strcmp(names[i], name) == 0)
      return i;
  return -1;
}

/* The CSV of sphstab-map ARGS --format csv; the row count, or -1 (a
 * header without the columns of dim, or a short row). */
static int read_csv(const char *args, int dim, row *out, int max)
{
  char full[1400], head[1024], line[1024], *h[MAXF], *f[MAXF];
  int nh, n = 0, c[12], i;
  static const char *const want[] = {
      "h_over_dx", "strain",    "theta",         "verdict", "criterion", "criterion_sign",
      "growth",    "dtmax_cfl", "scene_verdict", "cfl",     "theta_y",   "theta_z"};
  FILE *p;
  snprintf(full, sizeof full, "%s --format csv", args);
  if ((p = run_map(full)) == NULL)
    return -1;
  if (fgets(head, sizeof head, p) == NULL) {
    pclose(p);
    return -1;
  }
  head[strcspn(head, "\n")] = '\0';
  nh = split(head, h, MAXF);
  for (i = 0; i < 12; i++) {
    c[i] = column(h, nh, want[i]);
    if (c[i] < 0 && i < 10 + dim - 1) {
      pclose(p);
      return -1;
    }
  }
  if ((dim < 3 && c[11] >= 0) || (dim < 2 && c[10] >= 0)) {
    pclose(p);
    return -1; /* columns the dimension does not have */
  }
  while (n < max && fgets(line, sizeof line, p) != NULL) {
    row *w = &out[n];
    line[strcspn(line, "\n")] = '\0';
    if (split(line, f, MAXF) != nh) {
      pclose(p);
      return -1;
    }
    w->hdx = strtod(f[c[0]], NULL);
    w->strain = strtod(f[c[1]], NULL);
    w->theta[0] = strtod(f[c[2]], NULL);
    w->theta[1] = dim > 1 ? strtod(f[c[10]], NULL) : 0.0;
    w->theta[2] = dim > 2 ? strtod(f[c[11]], NULL) : 0.0;
    snprintf(w->verdict, sizeof w->verdict, "%s", f[c[3]]);
    w->crit = strtod(f[c[4]], NULL);
    w->sign = (int)strtol(f[c[5]], NULL, 10);
    w->growth = strtod(f[c[6]], NULL);
    w->dtmax = strtod(f[c[7]], NULL);
    snprintf(w->scene, sizeof w->scene, "%s", f[c[8]]);
    w->cfl = strtod(f[c[9]], NULL);
    n++;
  }
  return pclose(p) == 0 ? n : -1;
}

/* The scene of a cell as the map builds it: dx = m = K = 1, rho0 from the
 * strain at the estimator's uniform density, dt from the CFL number at the
 * state's sound speed. */
typedef struct {
  const char *kernel;
  int dim;
  sphstab_lattice lattice;
  sphstab_form form;
  sphstab_density density;
} scheme;

static int oracle_cell(const scheme *sc, double hdx, double strain, double cfl, ond_scene *o)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find(sc->kernel);
  p.dim = sc->dim;
  p.lattice = sc->lattice;
  p.dx = 1.0;
  p.h = hdx;
  p.mass = 1.0;
  p.bulk_modulus = 1.0;
  p.rho0 = 1.0;
  p.form = sc->form;
  p.density = sc->density;
  if (!ond_init(o, &p, OND_NLAT))
    return 0;
  ond_set_material(o, o->rho * (1 - (long double)strain), 1);
  o->dt = (long double)cfl * (long double)hdx / o->c;
  return 1;
}

/* The largest rate ln|lambda| / dt over the modes s[0..d-1] (R = 0). */
static long double rate_of(const long double *s, int d, long double dt)
{
  long double best = -HUGE_VALL;
  int i;
  for (i = 0; i < d; i++) {
    long double re[2], im[2], g;
    ond_mode_roots(s[i], 0, dt, re, im);
    g = logl(sqrtl(re[0] * re[0] + im[0] * im[0])) / dt;
    if (g > best)
      best = g;
  }
  return best;
}

/* What the oracle says of the mode theta: S's eigenvalues (ascending), the
 * norm of S, the rate at dt and its derivative in the eigenvalue that
 * sets it, and the dt limit. */
typedef struct {
  long double ev[3], norm, rate, drate, dtlim;
} oracle_mode;

/* The rate ln|lambda| / dt of one mode s (R = 0). */
static long double mode_rate(long double s, long double dt)
{
  long double re[2], im[2];
  ond_mode_roots(s, 0, dt, re, im);
  return logl(sqrtl(re[0] * re[0] + im[0] * im[0])) / dt;
}

static void mode_at(const ond_scene *o, const double *theta, oracle_mode *m)
{
  long double th[3] = {0, 0, 0}, R[9], S[9], Q[9], del;
  int a, d = o->dim, best = 0;
  for (a = 0; a < d; a++)
    th[a] = (long double)theta[a];
  ond_rs(o, th, R, S, NULL);
  m->norm = 0;
  for (a = 0; a < d * d; a++)
    m->norm += S[a] * S[a];
  m->norm = sqrtl(m->norm);
  ond_symeig(d, S, m->ev, Q);
  m->rate = rate_of(m->ev, d, o->dt);
  for (a = 1; a < d; a++)
    if (mode_rate(m->ev[a], o->dt) > mode_rate(m->ev[best], o->dt))
      best = a;
  /* d rate / ds of the eigenvalue that sets the rate, by a central
   * difference of 1e-7 of it in long double (the rate is smooth in s away
   * from s = 0, and the decided modes are away from it). */
  del = 1e-7L * fmaxl(fabsl(m->ev[best]), DECIDE * m->norm);
  m->drate =
      fabsl(mode_rate(m->ev[best] + del, o->dt) - mode_rate(m->ev[best] - del, o->dt)) / (2 * del);
  m->dtlim = m->ev[0] < 0 ? 2 / sqrtl(-m->ev[0]) : HUGE_VALL;
}

/* The scale of the criterion: |c_T sigma / 4| sum_j 2 (|W''_j| + |W'_j| / r_j). */
static long double criterion_scale(const ond_scene *o)
{
  long double s = 0;
  int j;
  for (j = 0; j < o->n; j++)
    s += 2 * (fabsl(o->nb[j].w2) + fabsl(o->nb[j].w1) / o->nb[j].r);
  return fabsl(o->cT * o->sigma / 4) * s;
}

static void check_criterion(const ond_scene *o, const row *w, const char *where)
{
  long double crit = ond_criterion(o, NULL), scale = criterion_scale(o);
  check_abs(w->crit, (double)crit, (double)(1e-12L * scale), "%s: criterion", where);
  if (fabsl(crit) > 1e-9L * scale)
    check_int(w->sign, crit > 0 ? 1 : -1, "%s: criterion sign", where);
}

static long skipped, nunstable, nstable;

/* A cell of one mode at theta (the CSV's, checked against the grid by the
 * caller): verdict, growth, dt limit against the oracle. */
static void check_mode_cell(const ond_scene *o, const row *w, const char *where)
{
  oracle_mode m;
  int d = o->dim, unstable;
  long double c = o->c, tol;
  mode_at(o, w->theta, &m);
  if (w->theta[0] == 0.0 && w->theta[1] == 0.0 && w->theta[2] == 0.0) {
    /* k = 0 is the uniform state: S = 0 exactly, a neutral mode */
    check_true(strcmp(w->verdict, "marginal") == 0, "%s: k = 0 is %s, not marginal", where,
               w->verdict);
    return;
  }
  if (fabsl(m.ev[d - 1]) <= DECIDE * m.norm) {
    skipped++;
    return;
  }
  unstable = m.ev[d - 1] > 0;
  if (unstable)
    nunstable++;
  else
    nstable++;
  if (unstable) {
    check_true(strcmp(w->verdict, "unstable") == 0 && w->dtmax == 0.0, "%s: verdict %s, dt %g",
               where, w->verdict, w->dtmax);
  } else {
    long double dtl = m.dtlim * c / (long double)w->hdx; /* as c dt / h */
    int over = (long double)w->cfl > dtl;
    check_true(strcmp(w->verdict, over ? "unstable-dt" : "stable") == 0,
               "%s: verdict %s (cfl %g, limit %Lg)", where, w->verdict, w->cfl, dtl);
    /* d dtlim / ds = dtlim / (2 |s|): the limit's own condition number */
    tol = 2 * ACC_S * m.norm / (2 * fabsl(m.ev[0])) * dtl + 64 * EPS_L * dtl;
    check_abs(w->dtmax, (double)dtl, (double)tol, "%s: dt limit", where);
  }
  tol = 2 * ACC_S * m.norm * m.drate + 64 * EPS_L * fabsl(m.rate);
  if (strcmp(w->verdict, "stable") != 0) /* elsewhere the map shows the library's neutral 0 */
    check_abs(w->growth * (double)c, (double)m.rate, (double)tol, "%s: growth", where);
}

/* A one-mode map: its grid's modes (theta = pi (a u + b v), or |k| n), and
 * every cell against the oracle.  u, v (or n in u) are unit vectors;
 * a over [x0, x1] in nx columns, b over [y0, y1] in ny rows (units of pi). */
static void one_mode_map(const char *name, const scheme *sc, const char *args, double hdx,
                         double strain, const double *u, const double *v, double x0, double x1,
                         long nx, double y0, double y1, long ny)
{
  char full[1200], where[160];
  int n, i, a, d = sc->dim;
  ond_scene o;
  double prevh = -1.0;
  test_begin(name);
  snprintf(full, sizeof full, "--dim %d --lattice %s --kernel %s --form %s --density %s %s", d,
           sc->lattice == SPHSTAB_LATTICE_SQUARE      ? "square"
           : sc->lattice == SPHSTAB_LATTICE_HEXAGONAL ? "hexagonal"
           : sc->lattice == SPHSTAB_LATTICE_CUBIC     ? "cubic"
           : sc->lattice == SPHSTAB_LATTICE_BCC       ? "bcc"
           : sc->lattice == SPHSTAB_LATTICE_FCC       ? "fcc"
                                                      : "chain",
           sc->kernel,
           sc->form == SPHSTAB_FORM_SYMMETRIC ? "symmetric"
           : sc->form == SPHSTAB_FORM_PAPER   ? "paper"
                                              : "asymmetric",
           sc->density == SPHSTAB_DENSITY_SUMMATION ? "summation" : "continuity", args);
  n = read_csv(full, d, rows, MAXROWS);
  check_int(n, (int)(nx * ny), "sphstab-map %s: rows", full);
  skipped = nunstable = nstable = 0;
  memset(&o, 0, sizeof o);
  for (i = 0; i < n && n == (int)(nx * ny); i++) {
    long ix = i % nx, iy = i / nx;
    double ta = nx > 1 ? x0 + (x1 - x0) * (double)ix / (double)(nx - 1) : x0;
    double tb = ny > 1 ? y0 + (y1 - y0) * (double)iy / (double)(ny - 1) : y0;
    double h = hdx > 0 ? hdx : rows[i].hdx, span = fabs(x0) + fabs(x1) + fabs(y0) + fabs(y1);
    snprintf(where, sizeof where, "cell (%ld, %ld) h/dx %g", ix, iy, h);
    if (hdx <= 0) /* a direction map: a over h/dx, b over |k| dx / pi */
      ta = 0.0;
    for (a = 0; a < d; a++) {
      double want = M_PI * (ta * (v != NULL ? u[a] : 0.0) + tb * (v != NULL ? v[a] : u[a]));
      check_abs(rows[i].theta[a], want, 4 * DBL_EPSILON * M_PI * span, "%s: theta_%d", where, a);
    }
    if (h != prevh) {
      if (prevh > 0)
        ond_free(&o);
      if (!oracle_cell(sc, h, strain, rows[i].cfl, &o)) {
        check_true(0, "oracle");
        return;
      }
      prevh = h;
    }
    check_criterion(&o, &rows[i], where);
    check_mode_cell(&o, &rows[i], where);
  }
  if (prevh > 0)
    ond_free(&o);
  /* Nearly every cell must be decided by the oracle, or the test would
   * test nothing: at most the neutral k = 0 and the few modes whose
   * largest eigenvalue vanishes by symmetry. */
  check_true(skipped <= n / 10, "%ld of %d cells too close to neutral to decide", skipped, n);
  printf("  %s: %ld unstable and %ld stable modes decided, %ld left to the round-off rule\n", name,
         nunstable, nstable, skipped);
  test_end();
}

static const char *lattice_word(sphstab_lattice l)
{
  return l == SPHSTAB_LATTICE_SQUARE      ? "square"
         : l == SPHSTAB_LATTICE_HEXAGONAL ? "hexagonal"
         : l == SPHSTAB_LATTICE_CUBIC     ? "cubic"
         : l == SPHSTAB_LATTICE_BCC       ? "bcc"
         : l == SPHSTAB_LATTICE_FCC       ? "fcc"
                                          : "chain";
}

static const char *form_word(sphstab_form f)
{
  return f == SPHSTAB_FORM_SYMMETRIC ? "symmetric"
         : f == SPHSTAB_FORM_PAPER   ? "paper"
                                     : "asymmetric";
}

/* The scheme's options. */
static void scheme_args(const scheme *sc, char *buf, size_t size)
{
  snprintf(buf, size, "--dim %d --lattice %s --kernel %s --form %s --density %s", sc->dim,
           lattice_word(sc->lattice), sc->kernel, form_word(sc->form),
           sc->density == SPHSTAB_DENSITY_SUMMATION ? "summation" : "continuity");
}

/* The maximum over the zone of one scene (h/dx, strain): the strain map's
 * one cell against the oracle (criterion; the rate at the reported fastest
 * mode) and against a dense one-mode map of the same scene (zone_args: a
 * --map zone grid, or a direction map): no mode of the scan grows faster
 * than the search's fastest, and a scan mode the oracle finds unstable
 * makes the verdict unstable.  want1d: the verdict of the same scheme in
 * 1D (NULL: not checked), to show a 1D-stable, 2D-unstable case. */
static void zone_max(const char *name, const scheme *sc, double hdx, double strain,
                     const char *zone_args, const char *want, const char *want1d)
{
  char args[1400], base[400], where[200];
  ond_scene o;
  oracle_mode m;
  row cell;
  int n, i, scan_unstable = 0, d = sc->dim;
  double scan_max = 0.0;
  test_begin(name);
  scheme_args(sc, base, sizeof base);
  snprintf(args, sizeof args, "%s --hdx %.17g --cols 1 --strain %.17g:%.17g --rows 1", base, hdx,
           strain, strain);
  n = read_csv(args, d, &cell, 1);
  check_int(n, 1, "sphstab-map %s", args);
  if (n != 1 || !oracle_cell(sc, hdx, strain, cell.cfl, &o)) {
    test_end();
    return;
  }
  snprintf(where, sizeof where, "h/dx %g strain %g", hdx, strain);
  check_criterion(&o, &cell, where);
  check_true(strcmp(cell.verdict, want) == 0, "%s: verdict %s, want %s", where, cell.verdict, want);
  mode_at(&o, cell.theta, &m);
  if (cell.growth > 0.0) {
    long double tol = 2 * ACC_S * m.norm * m.drate + 64 * EPS_L * fabsl(m.rate);
    check_abs(cell.growth * (double)o.c, (double)m.rate, (double)tol,
              "%s: growth at the fastest mode (%g, %g, %g)", where, cell.theta[0], cell.theta[1],
              cell.theta[2]);
  }
  if (strcmp(cell.verdict, "unstable") == 0)
    check_true(m.ev[d - 1] > -DECIDE * m.norm, "%s: fastest mode of an unstable scene has S < 0",
               where);
  /* The scan. */
  snprintf(args, sizeof args, "%s %s --at-strain %.17g", base, zone_args, strain);
  n = read_csv(args, d, rows, MAXROWS);
  check_true(n > 100, "sphstab-map %s: %d rows", args, n);
  for (i = 0; i < n; i++) {
    oracle_mode mi;
    if (rows[i].hdx != hdx)
      continue;
    mode_at(&o, rows[i].theta, &mi);
    if (mi.ev[d - 1] > DECIDE * mi.norm) {
      scan_unstable = 1;
      if (rows[i].growth > scan_max)
        scan_max = rows[i].growth;
    }
  }
  /* 1e-9: the CSV's rates are exact doubles; the search refines its
   * maximum to steps of 1e-10 in theta, so that it is the local maximum to
   * far better than this, and a grid point cannot exceed it. */
  check_true(cell.growth >= scan_max * (1 - 1e-9), "%s: the scan's fastest %.17g > search's %.17g",
             where, scan_max, cell.growth);
  if (scan_unstable)
    check_true(strcmp(cell.verdict, "unstable") == 0,
               "%s: the scan finds an unstable mode, the "
               "map says %s",
               where, cell.verdict);
  printf("  %s: %s, fastest growth %.6g c/dx at theta/pi (%.4f, %.4f, %.4f); the scan's %d modes: "
         "fastest %.6g\n",
         name, cell.verdict, cell.growth, cell.theta[0] / M_PI, cell.theta[1] / M_PI,
         cell.theta[2] / M_PI, n, scan_max);
  ond_free(&o);
  if (want1d != NULL) {
    scheme one = *sc;
    one.dim = 1;
    one.lattice = SPHSTAB_LATTICE_CHAIN;
    scheme_args(&one, base, sizeof base);
    snprintf(args, sizeof args, "%s --hdx %.17g --cols 1 --strain %.17g:%.17g --rows 1", base, hdx,
             strain, strain);
    n = read_csv(args, 1, &cell, 1);
    check_true(n == 1 && strcmp(cell.verdict, want1d) == 0, "1D: %s, want %s",
               n == 1 ? cell.verdict : "?", want1d);
  }
  test_end();
}

/* The codes a matrix output must hold for a CSV row (CODE_* of map.h). */
static int code_of(const row *w, int one_mode)
{
  if (strcmp(w->verdict, "unstable") == 0)
    return one_mode || w->sign <= 0 ? 2 : 3;
  if (strcmp(w->verdict, "unstable-dt") == 0)
    return 4;
  return strcmp(w->verdict, "marginal") == 0 ? 1 : 0;
}

/* The matrix output of ARGS against its CSV, cell by cell (the matrix has
 * y rows of x values, the CSV rows by y then x). */
static void matrix_codes(const char *name, const char *args, int dim, int one_mode)
{
  char full[1400], line[65536];
  FILE *p;
  int n, nx = 0, iy = 0, bad = 0, cells = 0;
  test_begin(name);
  n = read_csv(args, dim, rows, MAXROWS);
  snprintf(full, sizeof full, "%s --format matrix", args);
  p = run_map(full);
  check_true(n > 0 && p != NULL, "sphstab-map %s", args);
  while (p != NULL && fgets(line, sizeof line, p) != NULL) {
    char *q = line, *end;
    int ix;
    if (line[0] == '#')
      continue;
    if (nx == 0) {
      nx = (int)strtol(line, NULL, 10);
      continue;
    }
    strtod(q, &end); /* the row's y */
    for (ix = 0, q = end; ix < nx; ix++, q = end) {
      double v = strtod(q, &end);
      int k = iy * nx + ix;
      if (end == q || k >= n) {
        bad++;
        break;
      }
      cells++;
      if ((int)v != code_of(&rows[k], one_mode)) {
        if (bad++ < 4)
          printf("  cell %d: matrix %g, CSV %s sign %d\n", k, v, rows[k].verdict, rows[k].sign);
      }
    }
    iy++;
  }
  if (p != NULL)
    check_int(pclose(p), 0, "exit status");
  check_true(bad == 0 && cells == n, "%d of %d cells differ", bad, cells);
  test_end();
}

/* The program's cells equal the library's own calls on a fresh scene (the
 * plumbing: units c/dx and c dt / h, the dt of the CFL number): viscosity
 * on, so that the general eigen path serves the searches. */
static void same_as_library(const char *name, const scheme *sc, const char *grid, double alpha)
{
  char args[1400], base[400];
  int n, i, a, d = sc->dim;
  test_begin(name);
  scheme_args(sc, base, sizeof base);
  snprintf(args, sizeof args, "%s --alpha %.17g --epsilon 0.01 %s", base, alpha, grid);
  n = read_csv(args, d, rows, MAXROWS);
  check_true(n > 0, "sphstab-map %s", args);
  for (i = 0; i < n; i++) {
    const row *w = &rows[i];
    sphstab_params p;
    sphstab_scene *s;
    sphstab_verdict v;
    double dt, theta[3], rate, crit, rho, c;
    int st;
    sphstab_params_init(&p);
    p.kernel = sphstab_kernel_find(sc->kernel);
    p.dim = d;
    p.lattice = sc->lattice;
    p.dx = p.mass = p.bulk_modulus = p.rho0 = 1.0;
    p.h = w->hdx;
    p.alpha = alpha;
    p.epsilon = 0.01;
    p.form = sc->form;
    p.density = sc->density;
    s = sphstab_scene_alloc(&p, &st);
    check_true(s != NULL, "alloc: %s", sphstab_strerror(st));
    if (s == NULL)
      break;
    rho = sphstab_scene_density(s);
    p.rho0 = rho * (1.0 - w->strain);
    sphstab_scene_free(s);
    s = sphstab_scene_alloc(&p, &st);
    c = sphstab_scene_sound_speed(s);
    p.dt = w->cfl * p.h / c;
    sphstab_scene_free(s);
    s = sphstab_scene_alloc(&p, &st);
    check_int(sphstab_stability(s, &v, &dt), SPHSTAB_OK, "stability");
    check_int(sphstab_max_growth_k(s, theta, &rate), SPHSTAB_OK, "max_growth_k");
    check_int(sphstab_criterion(s, &crit), SPHSTAB_OK, "criterion");
    check_true(strcmp(w->scene, v == SPHSTAB_UNSTABLE   ? "unstable"
                                : v == SPHSTAB_MARGINAL ? "marginal"
                                                        : "stable") == 0,
               "cell %d: scene verdict %s", i, w->scene);
    check_rel(w->dtmax, dt * c / p.h, 8 * DBL_EPSILON, "cell %d: dt_max", i);
    check_rel(w->growth, rate / c, 8 * DBL_EPSILON, "cell %d: growth", i);
    check_rel(w->crit, crit, 8 * DBL_EPSILON, "cell %d: criterion", i);
    for (a = 0; a < d; a++)
      check_rel(w->theta[a], theta[a], 0.0, "cell %d: fastest theta_%d", i, a);
    sphstab_scene_free(s);
  }
  test_end();
}

/* In 1D --map direction along the chain is --map theta: the same rows. */
static void direction_is_theta(void)
{
  char a1[1400], a2[1400], l1[1024], l2[1024];
  FILE *p1, *p2;
  int n = 0, same = 1;
  test_begin("1D: --map direction (k along the chain) prints --map theta's verdicts, growth and "
             "dt limits, bit for bit");
  snprintf(a1, sizeof a1, "--map theta --rows 41 --format csv --at-strain 0.02 --alpha 0.3");
  snprintf(a2, sizeof a2, "--map direction --rows 41 --format csv --at-strain 0.02 --alpha 0.3");
  p1 = run_map(a1);
  p2 = run_map(a2);
  while (p1 && p2 && fgets(l1, sizeof l1, p1) && fgets(l2, sizeof l2, p2)) {
    char *f1[MAXF], *f2[MAXF];
    int k;
    if (split(l1, f1, MAXF) != 19 || split(l2, f2, MAXF) != 19) {
      same = 0;
      break;
    }
    for (k = 2; k < 19; k++) /* all but the map's name */
      if (strcmp(f1[k], f2[k]) != 0 && n > 0)
        same = 0;
    n++;
  }
  check_true(p1 && p2 && n == 45 * 41 + 1 && same, "%d lines, same %d", n, same);
  if (p1)
    pclose(p1);
  if (p2)
    pclose(p2);
  test_end();
}

int main(void)
{
  static const double ex[3] = {1, 0, 0}, ey[3] = {0, 1, 0}, ez[3] = {0, 0, 1};
  static const double d11[3] = {0.70710678118654752, 0.70710678118654752, 0};
  static const double d111[3] = {0.57735026918962576, 0.57735026918962576, 0.57735026918962576};
  const scheme square = {"cubic", 2, SPHSTAB_LATTICE_SQUARE, SPHSTAB_FORM_SYMMETRIC,
                         SPHSTAB_DENSITY_SUMMATION};
  const scheme hexc2 = {"wendland-c2", 2, SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_FORM_PAPER,
                        SPHSTAB_DENSITY_SUMMATION};
  const scheme fcc = {"wendland-c4", 3, SPHSTAB_LATTICE_FCC, SPHSTAB_FORM_SYMMETRIC,
                      SPHSTAB_DENSITY_SUMMATION};
  const scheme hexq = {"quartic", 2, SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_FORM_SYMMETRIC,
                       SPHSTAB_DENSITY_SUMMATION};
  const scheme bcc = {"quartic", 3, SPHSTAB_LATTICE_BCC, SPHSTAB_FORM_ASYMMETRIC,
                      SPHSTAB_DENSITY_CONTINUITY};

  one_mode_map("zone map, square, cubic h/dx 1.6, symmetric, summation, strain -0.005 (1D-stable, "
               "2D-unstable): 21 x 11 modes against the oracle",
               &square,
               "--map zone --hdx 1.6 --at-strain -0.005 --zone-x -1:1 --zone-y 0:1 --cols 21 "
               "--rows 11",
               1.6, -0.005, ex, ey, -1, 1, 21, 0, 1, 11);
  one_mode_map("zone map, hexagonal, wendland-c2 h/dx 1.5, paper, summation, strain +0.05, "
               "CFL 0.8: 25 x 13 modes",
               &hexc2,
               "--map zone --hdx 1.5 --at-strain 0.05 --cfl 0.8 --zone-x -1.5:1.5 --zone-y "
               "-1.5:1.5 --cols 25 --rows 13",
               1.5, 0.05, ex, ey, -1.5, 1.5, 25, -1.5, 1.5, 13);
  one_mode_map("zone map, FCC, wendland-c4 h/dx 0.9, symmetric, summation, strain +0.05, the "
               "plane of (1,1,0) and (0,0,1): 31 x 11 modes",
               &fcc,
               "--map zone --hdx 0.9 --at-strain 0.05 --plane 1,1,0:0,0,1 --zone-x 0:2 --zone-y "
               "0:2 --cols 31 --rows 11",
               0.9, 0.05, d11, ez, 0, 2, 31, 0, 2, 11);
  one_mode_map("direction map, square, cubic, symmetric, summation, strain -0.005, along (1,1): "
               "h/dx 0.8-2.4 x |k| dx/pi 0-1.414",
               &square,
               "--map direction --direction 1,1 --at-strain -0.005 --hdx 0.8:2.4 --cols 9 "
               "--k-range 0:1.414 --rows 11",
               0, -0.005, d11, NULL, 0, 0, 9, 0, 1.414, 11);
  one_mode_map("direction map, BCC, quartic, asymmetric, continuity, strain -0.02, along (1,1,1)",
               &bcc,
               "--map direction --direction 1,1,1 --at-strain -0.02 --hdx 1:1.8 --cols 5 "
               "--k-range 0:1.2 --rows 7",
               0, -0.02, d111, NULL, 0, 0, 5, 0, 1.2, 7);
  zone_max("maximum over the zone, square, cubic h/dx 1.6, symmetric, summation, strain -0.005: "
           "unstable (in 1D marginal), the search against a 41 x 41 scan of the zone",
           &square, 1.6, -0.005,
           "--map zone --hdx 1.6 --zone-x -1:1 --zone-y -1:1 --cols 41 --rows 41", "unstable",
           "marginal");
  zone_max("maximum over the zone, hexagonal, quartic h/dx 2.2, symmetric, summation, strain "
           "-0.005: unstable (in 1D stable), against a 49 x 43 scan",
           &hexq, 2.2, -0.005,
           "--map zone --hdx 2.2 --zone-x -1.35:1.35 --zone-y -1.2:1.2 --cols 49 --rows 43",
           "unstable", "stable");
  zone_max("maximum over the zone, hexagonal, wendland-c2 h/dx 1.5, paper, summation, strain "
           "+0.05 (transverse in compression), against a 49 x 43 scan",
           &hexc2, 1.5, 0.05,
           "--map zone --hdx 1.5 --zone-x -1.35:1.35 --zone-y -1.2:1.2 --cols 49 --rows 43",
           "unstable", NULL);
  zone_max("maximum over the zone, FCC, wendland-c4 h/dx 0.9, symmetric, summation, strain "
           "+0.05 (transverse only), against the plane of (1,1,0) and (0,0,1)",
           &fcc, 0.9, 0.05,
           "--map zone --hdx 0.9 --plane 1,1,0:0,0,1 --zone-x 0:2 --zone-y 0:2 --cols 41 --rows 21",
           "unstable", NULL);
  zone_max("maximum over the zone, square, cubic h/dx 1.2, symmetric, summation, strain +0.02: "
           "stable, and no mode of a 61 x 61 scan grows",
           &square, 1.2, 0.02,
           "--map zone --hdx 1.2 --zone-x -1:1 --zone-y -1:1 --cols 61 --rows 61", "stable", NULL);
  zone_max("maximum over the zone, square, cubic h/dx 1.6, symmetric, summation, strain -0.005, "
           "against the direction (1,1) to the zone corner",
           &square, 1.6, -0.005,
           "--map direction --direction 1,1 --hdx 1.6 --cols 1 --k-range 0:1.42 --rows 143",
           "unstable", NULL);
  matrix_codes("matrix codes = CSV verdicts: square strain map, cubic, symmetric, summation "
               "(3 only where the criterion's mode grows)",
               "--dim 2 --density summation --form symmetric --hdx 0.8:2.4 --cols 9 --rows 5", 2,
               0);
  matrix_codes("matrix codes = CSV verdicts: hexagonal zone map, CFL 2 (unstable-dt cells, "
               "never 3)",
               "--dim 2 --lattice hexagonal --density summation --map zone --cols 21 --rows 11 "
               "--cfl 2",
               2, 1);
  same_as_library("the map's cells = the library on fresh scenes, square, quartic, continuity, "
                  "alpha 0.5 (general eigen path)",
                  &(scheme){"quartic", 2, SPHSTAB_LATTICE_SQUARE, SPHSTAB_FORM_ASYMMETRIC,
                            SPHSTAB_DENSITY_CONTINUITY},
                  "--hdx 1:2 --cols 3 --strain -0.02:0.02 --rows 3", 0.5);
  same_as_library(
      "the map's cells = the library on fresh scenes, BCC, cubic, symmetric, "
      "summation, alpha 1",
      &(scheme){"cubic", 3, SPHSTAB_LATTICE_BCC, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION},
      "--hdx 1.1:1.1 --cols 1 --strain -0.01:0.01 --rows 2", 1.0);
  direction_is_theta();
  (void)ey;
  return check_summary();
}
