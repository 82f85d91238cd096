/* remedy_figdata.c: the numbers and figure data of artificial stress, XSPH, the equations of state and the time integrators (docs/guide.md questions 5 and 6). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"
#include "finish.h"

/*
 * A thin program over the public API (sphstab.h): every number it prints
 * is a library answer (sphstab_stable_intervals, sphstab_cell_eval,
 * sphstab_stability) for a 1D, 2D or 3D scene built from the options.
 * Units: dx = 1, mass 1, K = 1, so stresses are in units of K and lengths
 * in units of dx; the strain is 1 - rho0/rho at the estimator's uniform
 * density rho (T = -K strain for the linear equation of state), and the
 * time step is the CFL number c dt/h of the scene's own state (c from
 * sphstab_scene_sound_speed).  The commands:
 *
 *   intervals  sphstab_stable_intervals along one axis (--axis, --lo, --hi)
 *   dtmax      verdict and c dt_max/h under the leapfrog, KDK and PEC
 *   rings      the PySPH rings setting's working range in tension
 *   map        a verdict map, h/dx against strain (gnuplot nonuniform matrix)
 *   range      the working range in tension over h/dx and as_epsilon (matrix)
 *   speed      the long-wave speed of the discrete scheme (sphstab_long_wave_speed)
 *
 * Bad options are refused with a message naming the option, exit status
 * 2 and nothing on stdout; a library error is reported with its status
 * (exit status 1), and the matrices are printed only once every cell has
 * been computed.
 */

typedef struct {
  double lo, hi;
} range;

typedef struct {
  const char *cmd;
  sphstab_params p;       /* everything but rho0 and dt */
  double strain, cfl;     /* the state and the time step */
  range hdx, strain_r, eps_r, lohi;
  int cols, rows;
  sphstab_axis axis;
  int have_axis, have_lo, have_hi;
  double rings_h;         /* h / dx0 of the rings setting */
  int pysph;              /* range: the rings setting (h and dp fixed at dx0) */
} options;

static void usage(FILE *f)
{
  fprintf(f,
          "usage: remedy_figdata COMMAND [options]\n"
          "  intervals --axis hdx|strain|eps|pb|dt --lo A --hi B   where the scene is stable\n"
          "            (sphstab_stable_intervals; the dt axis in CFL numbers c dt/h)\n"
          "  dtmax     verdict and c dt_max/h of the scene under each integrator\n"
          "  rings     the PySPH rings setting: the most negative stretch eta such that\n"
          "            [eta, -0.001] is stable (h = H dx0 and dp = dx0 fixed, dx = dx0 (1 - eta))\n"
          "  map       verdict codes over --hdx A:B (--cols) and --strain A:B (--rows)\n"
          "  range     working range in tension over --hdx A:B (--cols) and --eps A:B (--rows)\n"
          "  speed     the long-wave speed c_lw of the discrete scheme against c (1D)\n"
          "scene options (defaults: the PySPH rings scheme at h = 1.5 dx, no remedy):\n"
          "  --kernel NAME    cubic           --dim D          1 (2, 3: default lattice)\n"
          "  --lattice NAME   the dim's default: chain|square|hexagonal|cubic|bcc|fcc (sets --dim)\n"
          "  --hdx X          1.5             --strain X       0 (1 - rho0/rho; < 0 tension)\n"
          "  --form NAME      symmetric       --density NAME   continuity\n"
          "  --alpha A        0               --epsilon E      0 (viscosity)\n"
          "  --cfl C          0.1 (c dt/h)    --integrator I   leapfrog|kdk|pec\n"
          "  --eps E          0 (as_epsilon)  --eps-c E        0 (as_epsilon_c)\n"
          "  --n N            4 (as_n)        --dp X           0 (as_dp in dx; 0: dx)\n"
          "  --frozen         R frozen at the uniform state (default: per particle)\n"
          "  --xsph E         0               --eos NAME       linear|tait|polytrope\n"
          "  --gamma G        7               --pb P           0 (background pressure, in K)\n"
          "  --h H            1.5 (rings: h/dx0)\n"
          "  --pysph          range: the rings setting (h = H dx0, dp = dx0 fixed, the\n"
          "                   lattice stretching) instead of strain at fixed h/dx and dp = dx\n"
          "  --cols N, --rows N                grid of map and range (41, 21)\n");
}

static int bad(const char *opt, const char *val, const char *want)
{
  fprintf(stderr, "remedy_figdata: %s: '%s' is not %s\n", opt, val ? val : "", want);
  return 0;
}

static int number(const char *s, double *x)
{
  char *end;
  if (s == NULL || *s == '\0')
    return 0;
  *x = strtod(s, &end);
  return *end == '\0' && isfinite(*x);
}

/* "A" or "A:B" with A <= B. */
static int parse_range(const char *s, range *r)
{
  const char *colon = s ? strchr(s, ':') : NULL;
  char buf[64];
  size_t n;
  if (s == NULL)
    return 0;
  if (colon == NULL) {
    if (!number(s, &r->lo))
      return 0;
    r->hi = r->lo;
    return 1;
  }
  n = (size_t)(colon - s);
  if (n == 0 || n >= sizeof buf)
    return 0;
  memcpy(buf, s, n);
  buf[n] = '\0';
  return number(buf, &r->lo) && number(colon + 1, &r->hi) && r->lo <= r->hi;
}

static int name_index(const char *s, const char *const *names, int count)
{
  int i;
  for (i = 0; s != NULL && i < count; i++)
    if (strcmp(s, names[i]) == 0)
      return i;
  return -1;
}

static int parse(int argc, char **argv, options *o)
{
  static const char *const axes[] = {"hdx", "strain", "eps", "pb", "dt"};
  static const char *const cmds[] = {"intervals", "dtmax", "rings", "map", "range", "speed"};
  static const int lattice_dim[SPHSTAB_LATTICE_COUNT] = {0, 1, 2, 2, 3, 3, 3}; /* default: none */
  int i, have_dim = 0;
  memset(o, 0, sizeof *o);
  sphstab_params_init(&o->p);
  o->p.form = SPHSTAB_FORM_SYMMETRIC;
  o->p.density = SPHSTAB_DENSITY_CONTINUITY;
  o->hdx.lo = o->hdx.hi = 1.5;
  o->cfl = 0.1;
  o->cols = 41;
  o->rows = 21;
  o->rings_h = 1.5;
  o->strain_r.lo = -0.1;
  o->strain_r.hi = 0.1;
  o->eps_r.lo = 0.0;
  o->eps_r.hi = 1.0;
  if (argc < 2)
    return bad("COMMAND", "", "given (remedy_figdata --help lists them)");
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
    usage(stdout);
    exit(finish_output("remedy_figdata"));
  }
  if (name_index(argv[1], cmds, 6) < 0)
    return bad("COMMAND", argv[1], "intervals, dtmax, rings, map, range or speed");
  o->cmd = argv[1];
  for (i = 2; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    double x;
    int k;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      usage(stdout);
      exit(finish_output("remedy_figdata"));
    }
    if (strcmp(a, "--frozen") == 0) {
      o->p.as_frozen = 1;
      continue;
    }
    if (strcmp(a, "--pysph") == 0) {
      o->pysph = 1;
      continue;
    }
    if (v == NULL)
      return bad(a, "", "an option with a value (remedy_figdata --help lists them)");
    i++;
    if (strcmp(a, "--kernel") == 0) {
      if ((o->p.kernel = sphstab_kernel_find(v)) == NULL)
        return bad(a, v, "a kernel name");
    } else if (strcmp(a, "--dim") == 0) {
      if (!number(v, &x) || (x != 1 && x != 2 && x != 3))
        return bad(a, v, "1, 2 or 3");
      o->p.dim = (int)x;
      have_dim = 1;
    } else if (strcmp(a, "--lattice") == 0) {
      if (sphstab_enum_find(SPHSTAB_ENUM_LATTICE, v, &k) != SPHSTAB_OK || k == SPHSTAB_LATTICE_DEFAULT)
        return bad(a, v, "chain, square, hexagonal, cubic, bcc or fcc");
      o->p.lattice = (sphstab_lattice)k;
      if (!have_dim)
        o->p.dim = lattice_dim[k];
    } else if (strcmp(a, "--hdx") == 0) {
      if (!parse_range(v, &o->hdx) || !(o->hdx.lo > 0.0))
        return bad(a, v, "X or A:B with 0 < A <= B");
    } else if (strcmp(a, "--strain") == 0) {
      if (!parse_range(v, &o->strain_r) || !(o->strain_r.hi < 1.0))
        return bad(a, v, "X or A:B with A <= B < 1");
      o->strain = o->strain_r.lo;
    } else if (strcmp(a, "--form") == 0) {
      if (sphstab_enum_find(SPHSTAB_ENUM_FORM, v, &k) != SPHSTAB_OK)
        return bad(a, v, "paper, asymmetric, symmetric or difference");
      o->p.form = (sphstab_form)k;
    } else if (strcmp(a, "--density") == 0) {
      if (sphstab_enum_find(SPHSTAB_ENUM_DENSITY, v, &k) != SPHSTAB_OK)
        return bad(a, v, "neighbour, summation or continuity");
      o->p.density = (sphstab_density)k;
    } else if (strcmp(a, "--eos") == 0) {
      if (sphstab_enum_find(SPHSTAB_ENUM_EOS, v, &k) != SPHSTAB_OK)
        return bad(a, v, "linear, tait or polytrope");
      o->p.eos = (sphstab_eos)k;
    } else if (strcmp(a, "--integrator") == 0) {
      if (sphstab_enum_find(SPHSTAB_ENUM_INTEGRATOR, v, &k) != SPHSTAB_OK)
        return bad(a, v, "leapfrog, kdk or pec");
      o->p.integrator = (sphstab_integrator)k;
    } else if (strcmp(a, "--axis") == 0) {
      if ((k = name_index(v, axes, 5)) < 0)
        return bad(a, v, "hdx, strain, eps, pb or dt");
      o->axis = (sphstab_axis)k;
      o->have_axis = 1;
    } else if (strcmp(a, "--eps") == 0) {
      if (!parse_range(v, &o->eps_r) || !(o->eps_r.lo >= 0.0))
        return bad(a, v, "E or A:B with 0 <= A <= B");
      o->p.as_epsilon = o->eps_r.lo;
    } else if (strcmp(a, "--cols") == 0 || strcmp(a, "--rows") == 0) {
      if (!number(v, &x) || x != floor(x) || x < 1 || x > 1000)
        return bad(a, v, "a whole number from 1 to 1000");
      *(a[2] == 'c' ? &o->cols : &o->rows) = (int)x;
    } else {
      /* The plain numbers: the library checks their domains (the scene's
       * status names the field), except where the program needs them. */
      static const char *const plain[] = {"--alpha", "--epsilon", "--cfl", "--eps-c", "--n",
                                          "--dp",    "--xsph",    "--gamma", "--pb", "--lo",
                                          "--hi",    "--h"};
      k = name_index(a, plain, 12);
      if (k < 0) {
        fprintf(stderr, "remedy_figdata: unknown option '%s' (remedy_figdata --help lists them)\n",
                a);
        return 0;
      }
      if (!number(v, &x))
        return bad(a, v, "a finite number");
      switch (k) {
      case 0: o->p.alpha = x; break;
      case 1: o->p.epsilon = x; break;
      case 2:
        if (!(x > 0.0))
          return bad(a, v, "a CFL number > 0");
        o->cfl = x;
        break;
      case 3: o->p.as_epsilon_c = x; break;
      case 4: o->p.as_n = x; break;
      case 5: o->p.as_dp = x; break;
      case 6: o->p.xsph_epsilon = x; break;
      case 7: o->p.gamma = x; break;
      case 8: o->p.background_pressure = x; break;
      case 9: o->lohi.lo = x; o->have_lo = 1; break;
      case 10: o->lohi.hi = x; o->have_hi = 1; break;
      default:
        if (!(x > 1.0 / 3.0 && x < 10.0))
          return bad(a, v, "an h/dx0 in (1/3, 10)");
        o->rings_h = x;
      }
    }
  }
  if (strcmp(o->cmd, "intervals") == 0 && (!o->have_axis || !o->have_lo || !o->have_hi))
    return bad("intervals", "", "given --axis, --lo and --hi");
  if (o->have_axis && o->axis == SPHSTAB_AXIS_BACKGROUND_PRESSURE && o->p.eos != SPHSTAB_EOS_TAIT)
    return bad("--axis", "pb", "available without --eos tait (P_b belongs to the Tait equation)");
  if (o->have_lo && o->have_hi && !(o->lohi.lo <= o->lohi.hi))
    return bad("--lo", "", "at most --hi");
  o->p.h = o->hdx.lo;
  if (o->p.dim > 1 && o->p.density == SPHSTAB_DENSITY_NEIGHBOUR)
    return bad("--density", "neighbour", "available in 2D/3D (use summation or continuity)");
  return 1;
}

static int fail(const char *what, int st)
{
  fprintf(stderr, "remedy_figdata: %s: %s\n", what, sphstab_strerror(st));
  return 0;
}

/* Set the state of p (rho0 at the strain, dt at the CFL number) on sc. */
static int set_state(sphstab_scene *sc, sphstab_params *p, double strain, double cfl)
{
  int st;
  p->rho0 = sphstab_scene_density(sc) * (1.0 - strain);
  if ((st = sphstab_scene_set_params(sc, p)) != SPHSTAB_OK)
    return st;
  p->dt = cfl * p->h / sphstab_scene_sound_speed(sc);
  return sphstab_scene_set_params(sc, p);
}

/* A scene of p at the strain and CFL number; NULL with the status (and,
 * for bad parameters, a message naming the field). */
static sphstab_scene *scene(sphstab_params *p, double strain, double cfl, int *st)
{
  sphstab_scene *sc;
  const char *field, *reason;
  p->rho0 = 1.0;
  p->dt = 1.0;
  if (sphstab_params_check_field(p, &field, &reason) != SPHSTAB_OK && field != NULL)
    fprintf(stderr, "remedy_figdata: the scene's %s %s\n", field, reason);
  if ((sc = sphstab_scene_alloc(p, st)) == NULL)
    return NULL;
  if ((*st = set_state(sc, p, strain, cfl)) != SPHSTAB_OK) {
    sphstab_scene_free(sc);
    return NULL;
  }
  return sc;
}

static int cmd_intervals(options *o)
{
  sphstab_params p = o->p;
  double bounds[2 * 40], lo = o->lohi.lo, hi = o->lohi.hi, c, unit = 1.0;
  size_t n, i;
  int st;
  sphstab_scene *sc = scene(&p, o->strain, o->cfl, &st);
  if (sc == NULL)
    return fail("scene", st);
  c = sphstab_scene_sound_speed(sc);
  sphstab_scene_free(sc);
  if (o->axis == SPHSTAB_AXIS_DT)
    unit = p.h / c; /* the axis in CFL numbers */
  st = sphstab_stable_intervals(&p, o->axis, lo * unit, hi * unit, bounds, 40, &n);
  if (st != SPHSTAB_OK)
    return fail("sphstab_stable_intervals", st);
  printf("# stable intervals (%zu) of [%g, %g]\n", n, lo, hi);
  for (i = 0; i < n && i < 40; i++)
    printf("%.6g %.6g\n", bounds[2 * i] / unit, bounds[2 * i + 1] / unit);
  return 1;
}

static int cmd_speed(options *o)
{
  sphstab_params p = o->p;
  double c, lw;
  int st;
  sphstab_scene *sc = scene(&p, o->strain, o->cfl, &st);
  if (sc == NULL)
    return fail("scene", st);
  c = sphstab_scene_sound_speed(sc);
  st = sphstab_long_wave_speed(sc, &lw);
  sphstab_scene_free(sc);
  if (st != SPHSTAB_OK)
    return fail("sphstab_long_wave_speed", st);
  printf("# long-wave speed of the discrete scheme against the material's c\nc_lw^2/c^2 %.4f\n",
         lw * lw / (c * c));
  return 1;
}

/* Each integrator the analysis takes (one it refuses, ENOTSUP, has no line). */
static int cmd_dtmax(options *o)
{
  int k, st;
  char line[SPHSTAB_INTEGRATOR_COUNT][96];
  for (k = 0; k < SPHSTAB_INTEGRATOR_COUNT; k++) {
    sphstab_params p = o->p;
    sphstab_scene *sc;
    sphstab_verdict v;
    double dt;
    p.integrator = (sphstab_integrator)k;
    line[k][0] = '\0';
    if (sphstab_params_check(&p) == SPHSTAB_ENOTSUP)
      continue;
    if ((sc = scene(&p, o->strain, o->cfl, &st)) == NULL)
      return fail("scene", st);
    st = sphstab_stability(sc, &v, &dt);
    if (st == SPHSTAB_OK)
      snprintf(line[k], sizeof line[k], "%-8s %-8s %.4f", sphstab_enum_name(SPHSTAB_ENUM_INTEGRATOR, k),
               sphstab_enum_name(SPHSTAB_ENUM_VERDICT, (int)v),
               dt * sphstab_scene_sound_speed(sc) / p.h);
    sphstab_scene_free(sc);
    if (st != SPHSTAB_OK)
      return fail("sphstab_stability", st);
  }
  printf("# integrator verdict c*dt_max/h\n");
  for (k = 0; k < SPHSTAB_INTEGRATOR_COUNT; k++)
    if (line[k][0] != '\0')
      printf("%s\n", line[k]);
  return 1;
}

/* Whether the scene of p is unstable for every dt (the scene verdict). */
static int unstable(sphstab_params *p, int *st)
{
  sphstab_scene *sc = sphstab_scene_alloc(p, st);
  sphstab_cell c;
  if (sc == NULL)
    return -1;
  *st = sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_DT_MAX, &c);
  sphstab_scene_free(sc);
  return *st == SPHSTAB_OK ? c.scene_verdict == SPHSTAB_UNSTABLE : -1;
}

/* The rings scene at stretch eta: h = H dx0, dp = dx0 = 1, dx = 1 - eta,
 * mass 1 and rho0 = 1, so that the lattice's density falls below rho0
 * (tension) as it stretches.  The verdict holds for small enough dt, so
 * dt is only a positive placeholder. */
static int rings_unstable(const sphstab_params *base, double H, double eta, int *st)
{
  /* The volume per particle of each lattice in units of dx^dim (index:
   * sphstab_lattice): PySPH's rho0 = m / V at the initial spacing dx0. */
  static const double vcell[SPHSTAB_LATTICE_COUNT] = {
      [SPHSTAB_LATTICE_DEFAULT] = 1.0,  [SPHSTAB_LATTICE_CHAIN] = 1.0,
      [SPHSTAB_LATTICE_SQUARE] = 1.0,   [SPHSTAB_LATTICE_HEXAGONAL] = 0.86602540378443865,
      [SPHSTAB_LATTICE_CUBIC] = 1.0,    [SPHSTAB_LATTICE_BCC] = 0.76980035891950105,
      [SPHSTAB_LATTICE_FCC] = 0.70710678118654752};
  sphstab_params p = *base;
  p.dx = 1.0 - eta;
  p.h = H;
  p.as_dp = 1.0;
  p.rho0 = p.mass / vcell[p.lattice];
  p.dt = 1e-3;
  return unstable(&p, st);
}

/* The rings setting's working range: the most negative stretch eta such
 * that the scene is not unstable on [eta, -0.001]; 0 when it is unstable
 * at -0.001, -0.6 when it is stable down to there.  Method: steps of
 * 0.0025 from -0.001, then 40 bisections of the first step that fails
 * (2.3e-15); a failure narrower than a step can be missed. */
static int rings_limit(const sphstab_params *base, double H, double *limit)
{
  double top = -0.001, lo = top, hi = top;
  int k, u, st = SPHSTAB_OK, i;
  *limit = 0.0;
  if ((u = rings_unstable(base, H, top, &st)) != 0)
    return u < 0 ? st : SPHSTAB_OK;
  for (k = 1; k <= 240; k++) {
    hi = top - 0.0025 * k;
    if (hi < -0.6)
      hi = -0.6;
    if ((u = rings_unstable(base, H, hi, &st)) < 0)
      return st;
    if (u)
      break;
    lo = hi;
    if (hi == -0.6)
      break;
  }
  if (!u) {
    *limit = -0.6;
    return SPHSTAB_OK;
  }
  for (i = 0; i < 40; i++) {
    double m = 0.5 * (lo + hi);
    if ((u = rings_unstable(base, H, m, &st)) < 0)
      return st;
    if (u)
      hi = m;
    else
      lo = m;
  }
  *limit = lo;
  return SPHSTAB_OK;
}

static int cmd_rings(options *o)
{
  double lim;
  int st = rings_limit(&o->p, o->rings_h, &lim);
  if (st != SPHSTAB_OK)
    return fail("rings scene", st);
  printf("# rings h = %g dx0, dp = dx0, eps %g, %s R: not unstable on [eta, -0.001] down to eta =\n",
         o->rings_h, o->p.as_epsilon, o->p.as_frozen ? "frozen" : "per-particle");
  if (lim == 0.0)
    printf("none\n");
  else if (lim == -0.6)
    printf("<= -0.6\n");
  else
    printf("%.4f\n", lim);
  return 1;
}

/* Grid coordinate i of n over [lo, hi]. */
static double at(range r, int i, int n) { return n == 1 ? r.lo : r.lo + (r.hi - r.lo) * i / (n - 1); }

static void print_matrix(const options *o, range x, range y, const double *v, const char *what)
{
  int i, j;
  printf("# %s\n# kernel %s, form %d, density %d, alpha %g, cfl %g, as_epsilon %g, %s R, n %g, "
         "dp %g, xsph %g\n",
         what, o->p.kernel ? sphstab_kernel_name(o->p.kernel) : "cubic",
         (int)o->p.form, (int)o->p.density, o->p.alpha, o->cfl, o->p.as_epsilon,
         o->p.as_frozen ? "frozen" : "per-particle", o->p.as_n, o->p.as_dp, o->p.xsph_epsilon);
  printf("%d", o->cols);
  for (i = 0; i < o->cols; i++)
    printf(" %.6g", at(x, i, o->cols));
  printf("\n");
  for (j = 0; j < o->rows; j++) {
    printf("%.6g", at(y, j, o->rows));
    for (i = 0; i < o->cols; i++)
      printf(" %.6g", v[(size_t)j * (size_t)o->cols + (size_t)i]);
    printf("\n");
  }
}

static int cmd_map(options *o)
{
  double *v = calloc((size_t)o->cols * (size_t)o->rows, sizeof *v);
  int i, j, st = SPHSTAB_OK;
  if (v == NULL)
    return fail("map", SPHSTAB_ENOMEM);
  for (i = 0; i < o->cols && st == SPHSTAB_OK; i++) {
    sphstab_params p = o->p;
    sphstab_scene *sc;
    p.h = at(o->hdx, i, o->cols);
    if ((sc = scene(&p, 0.0, o->cfl, &st)) == NULL)
      break;
    for (j = 0; j < o->rows && st == SPHSTAB_OK; j++) {
      sphstab_cell c;
      if ((st = set_state(sc, &p, at(o->strain_r, j, o->rows), o->cfl)) != SPHSTAB_OK ||
          (st = sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_CRITERION, &c)) !=
              SPHSTAB_OK)
        break;
      /* sphstab-map's codes: 0 stable, 1 marginal, 2 unstable at theta < pi only,
       * 3 unstable with the 2 dx mode, 4 unstable at this time step. */
      v[(size_t)j * (size_t)o->cols + (size_t)i] =
          c.verdict == SPHSTAB_CELL_STABLE     ? 0
          : c.verdict == SPHSTAB_CELL_MARGINAL ? 1
          : c.verdict == SPHSTAB_CELL_UNSTABLE_DT ? 4
          : c.criterion_sign > 0                  ? 3
                                                  : 2;
    }
    sphstab_scene_free(sc);
  }
  if (st != SPHSTAB_OK) {
    free(v);
    return fail("map cell", st);
  }
  print_matrix(o, o->hdx, o->strain_r, v,
               "verdict codes: 0 stable, 1 marginal, 2 unstable at theta < pi only, 3 unstable "
               "with the 2 dx mode, 4 unstable at this dt; x h/dx, y strain");
  free(v);
  return 1;
}

/* The working range in tension of p: the most negative strain e such that
 * the scene is stable or marginal (at p's dt) on all of [e, -0.001],
 * clipped at -0.6; 0 when it is unstable at -0.001.  Three calls of
 * sphstab_stable_intervals, from the top, so that the samples are 3e-4
 * apart near zero stress (the per-particle R's failures there are bands of
 * a few 1e-3), 1.25e-3 down to -0.1 and 7.8e-3 below. */
static int working_range(const sphstab_params *p, double *limit)
{
  static const double cuts[4] = {-0.001, -0.02, -0.1, -0.6};
  double b[2 * 40];
  size_t n;
  int k, st;
  *limit = 0.0;
  for (k = 0; k < 3; k++) {
    double hi = cuts[k], lo = cuts[k + 1];
    if ((st = sphstab_stable_intervals(p, SPHSTAB_AXIS_STRAIN, lo, hi, b, 40, &n)) != SPHSTAB_OK)
      return st;
    if (n == 0 || n > 40 || b[2 * n - 1] != hi)
      return SPHSTAB_OK; /* the range ended at hi */
    *limit = b[2 * n - 2];
    if (b[2 * n - 2] != lo)
      return SPHSTAB_OK;
  }
  return SPHSTAB_OK;
}

static int cmd_range(options *o)
{
  double *v = calloc((size_t)o->cols * (size_t)o->rows, sizeof *v);
  int i, j, st = SPHSTAB_OK;
  if (v == NULL)
    return fail("range", SPHSTAB_ENOMEM);
  for (i = 0; i < o->cols && st == SPHSTAB_OK; i++)
    for (j = 0; j < o->rows && st == SPHSTAB_OK; j++) {
      sphstab_params p = o->p;
      sphstab_scene *sc;
      double lim;
      p.h = at(o->hdx, i, o->cols);
      p.as_epsilon = at(o->eps_r, j, o->rows);
      if (o->pysph) {
        if ((st = rings_limit(&p, p.h, &lim)) != SPHSTAB_OK)
          break;
      } else {
        /* The dt of the unstressed state's CFL number, kept along the strain axis. */
        if ((sc = scene(&p, 0.0, o->cfl, &st)) == NULL)
          break;
        sphstab_scene_free(sc);
        if ((st = working_range(&p, &lim)) != SPHSTAB_OK)
          break;
      }
      v[(size_t)j * (size_t)o->cols + (size_t)i] = fabs(lim);
    }
  if (st != SPHSTAB_OK) {
    free(v);
    return fail("working range", st);
  }
  print_matrix(o, o->hdx, o->eps_r, v,
               o->pysph ? "working range of the rings setting: not unstable for stretches in "
                          "[-value, -0.001] (0: unstable at -0.001; 0.6: the whole scanned "
                          "range); x h/dx0, y as_epsilon"
                        : "working range in tension: stable on [-value, -0.001] (0: unstable at "
                          "-0.001; 0.6: the whole scanned range); x h/dx, y as_epsilon");
  free(v);
  return 1;
}

int main(int argc, char **argv)
{
  options o;
  int ok;
  if (!parse(argc, argv, &o))
    return 2;
  if (strcmp(o.cmd, "intervals") == 0)
    ok = cmd_intervals(&o);
  else if (strcmp(o.cmd, "dtmax") == 0)
    ok = cmd_dtmax(&o);
  else if (strcmp(o.cmd, "rings") == 0)
    ok = cmd_rings(&o);
  else if (strcmp(o.cmd, "speed") == 0)
    ok = cmd_speed(&o);
  else if (strcmp(o.cmd, "map") == 0)
    ok = cmd_map(&o);
  else
    ok = cmd_range(&o);
  return finish_output("remedy_figdata") != 0 || !ok ? 1 : 0;
}
