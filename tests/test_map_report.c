/* test_map_report.c: sphstab-map --report against the long-double oracle and closed forms. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>

#include "check.h"
#include "oracle.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * Runs $B/sphstab-map --report (B from the environment) for
 * scenes over kernels, estimators, forms, viscosity, time steps and both
 * ways of giving the state (a strain with K = 1, or a stress T with a sound
 * speed c), and checks what it prints against what is known independently:
 *   - the state: rho of the estimator from the oracle (m/dx, or
 *     m (W(0) + 2 sum W_j) in long double); for a strain T = -strain and
 *     c = sqrt((1 - strain) / rho) (K = 1); for T and c, K = c^2 rho - T and
 *     rho0 = c^2 rho^2 / K (the conversion of docs/api.md), and the planned
 *     scene gives T and c back;
 *   - per mode: r and s against the oracle to 64 eps of the largest |s| over
 *     theta (as tests/test_analysis.c), the amplification matrix against
 *     [[1 - r dt, s dt], [dt (1 - r dt), 1 + s dt^2]] built from the oracle's
 *     r and s (non-continuity estimators), |lambda_max| and the growth rate
 *     against the oracle's plain roots, to 1e-12 plus 2 sqrt(tol_s) dt, the
 *     most a root moves for an error tol_s in s (a mode neutral to
 *     round-off has a double root 1 that splits as 1 +- sqrt(s) dt);
 *   - the verdict at dt: "unstable-dt" only where the oracle's fastest mode
 *     grows at that dt; "stable" or "marginal" only where no oracle mode
 *     grows on 256 thetas (MARGINAL_TOL as tests/test_map_cell.c);
 *   - the long-wave speed at zero stress with neighbour density against
 *     c sqrt(-2 sum_j j W'(j dx)).
 * Numbers are read back exactly: the report prints shortest exact forms.
 */

#define MARGINAL_TOL 1e-7
#define NTHETA_REPORT 4
#define MAXKEYS 128

static const double report_theta[NTHETA_REPORT] = {0.25, 0.5, 0.9, 1.0};
static int seen[3]; /* verdicts checked: unstable at this dt, stable or marginal, unstable */

typedef struct {
  char key[MAXKEYS][48];
  char val[MAXKEYS][256];
  int n;
} block;

/* blocks[0]: the scene; blocks[1..]: the modes, in --at-theta order. */
static block blocks[1 + NTHETA_REPORT];
static int nblocks;

static int run_report(const char *args)
{
  char cmd[1024], line[512];
  const char *b = getenv("B");
  FILE *p;
  memset(blocks, 0, sizeof blocks);
  nblocks = 1;
  snprintf(cmd, sizeof cmd, "%s/sphstab-map --report %s --at-theta 0.25,0.5,0.9,1",
           b ? b : "build", args);
  if ((p = popen(cmd, "r")) == NULL)
    return -1;
  while (fgets(line, sizeof line, p) != NULL) {
    char *colon = strstr(line, ": ");
    block *bl;
    line[strcspn(line, "\n")] = '\0';
    if (strncmp(line, "mode_theta_over_pi: ", 20) == 0 && nblocks <= NTHETA_REPORT)
      nblocks++;
    bl = &blocks[nblocks - 1];
    if (colon == NULL || bl->n == MAXKEYS)
      continue;
    *colon = '\0';
    snprintf(bl->key[bl->n], sizeof bl->key[0], "%.47s", line);
    snprintf(bl->val[bl->n], sizeof bl->val[0], "%.255s", colon + 2);
    bl->n++;
  }
  return pclose(p) == 0 ? 0 : -1;
}

static const char *get(const block *bl, const char *key)
{
  int i;
  for (i = 0; i < bl->n; i++) {
    if (strcmp(bl->key[i], key) == 0)
      return bl->val[i];
  }
  check_true(0, "the report has no key %s", key);
  return "nan";
}

static double num(const block *bl, const char *key) { return strtod(get(bl, key), NULL); }

/* The word that starts a value ("unstable-dt (unstable at ...)"). */
static int word_is(const block *bl, const char *key, const char *word)
{
  const char *v = get(bl, key);
  size_t n = strlen(word);
  return strncmp(v, word, n) == 0 && (v[n] == '\0' || v[n] == ' ');
}

static double oracle_ln(const sphstab_params *p, double theta)
{
  long double r, s, l;
  oracle_rs(p, (long double)theta, &r, &s);
  l = oracle_lnmax(r, s, (long double)p->dt);
  if (p->density == SPHSTAB_DENSITY_CONTINUITY && l < 0)
    l = 0;
  return (double)l;
}

/* The parameters the report describes, rebuilt from its lines. */
static sphstab_params params_of(const block *s, const sphstab_params *base)
{
  sphstab_params p = *base;
  p.rho0 = num(s, "rho0");
  p.bulk_modulus = num(s, "bulk_modulus");
  p.dt = num(s, "dt");
  return p;
}

static void check_modes(const sphstab_params *p)
{
  long double scale = 0, ro, so;
  int j, m;
  for (j = 0; j <= 40; j++) {
    oracle_rs(p, (long double)M_PI * j / 40.0L, &ro, &so);
    scale = fmaxl(scale, fabsl(so));
  }
  check_int(nblocks, 1 + NTHETA_REPORT, "mode blocks");
  for (m = 1; m < nblocks; m++) {
    const block *b = &blocks[m];
    double theta = num(b, "mode_theta"), r = num(b, "mode_r"), s = num(b, "mode_s"), dt = p->dt;
    double tol = 64 * DBL_EPSILON * (double)scale, lnmax, rtol, a[4];
    check_rel(theta, report_theta[m - 1] == 1.0 ? M_PI : M_PI * report_theta[m - 1], DBL_EPSILON,
              "mode theta");
    oracle_rs(p, (long double)theta, &ro, &so);
    check_abs(r, (double)ro, tol + 64 * DBL_EPSILON * fabs(r), "r at theta %g", theta);
    check_abs(s, (double)so, tol, "s at theta %g (h/dx %g)", theta, p->h);
    if (p->density != SPHSTAB_DENSITY_CONTINUITY) {
      long double damp = 1 - ro * (long double)dt;
      double want[4];
      want[0] = (double)damp;
      want[1] = (double)(so * (long double)dt);
      want[2] = (double)((long double)dt * damp);
      want[3] = (double)(1 + so * (long double)dt * (long double)dt);
      for (j = 0; j < 2; j++) {
        char *end;
        const char *row = get(b, j == 0 ? "mode_amplification_row_1" : "mode_amplification_row_2");
        a[j + j] = strtod(row, &end);
        a[j + j + 1] = strtod(end, &end);
        check_true(*end == '\0', "amplification row %d: '%s'", j + 1, row);
      }
      for (j = 0; j < 4; j++)
        check_abs(a[j], want[j], 64 * DBL_EPSILON * (1.0 + (double)scale * dt * dt),
                  "amplification entry %d at theta %g", j, theta);
    }
    /* A root moves by at most sqrt(ds) dt when s moves by ds (the double
     * root lambda = 1 of s = 0 splits as 1 +- sqrt(s) dt), so where a mode
     * is neutral to round-off the roots agree only to 2 sqrt(tol) dt. */
    lnmax = oracle_ln(p, theta);
    rtol = 1e-12 + 2.0 * sqrt(tol) * dt;
    check_abs(num(b, "mode_growth_factor"), exp(lnmax), rtol, "|lambda_max| at theta %g", theta);
    check_abs(num(b, "mode_growth_rate"), lnmax / dt, rtol / dt, "growth rate at theta %g", theta);
  }
}

/* The verdict at dt against the oracle. */
static void check_verdict(const sphstab_params *p)
{
  const block *s = &blocks[0];
  double fast = num(s, "fastest_theta");
  if (word_is(s, "verdict", "unstable-dt")) {
    check_true(num(s, "dt") > num(s, "dt_max") && !word_is(s, "scene_verdict", "unstable"),
               "unstable-dt: dt %g <= dt_max %g", num(s, "dt"), num(s, "dt_max"));
    check_true(oracle_ln(p, fast) > 1e-12, "unstable-dt, but the oracle's mode %g does not grow",
               fast);
    seen[0]++;
  } else if (word_is(s, "verdict", "stable") || word_is(s, "verdict", "marginal")) {
    double worst = -1e300;
    int i;
    for (i = 1; i <= 256; i++) {
      double l = oracle_ln(p, M_PI * i / 256.0);
      worst = l > worst ? l : worst;
    }
    check_true(worst <= MARGINAL_TOL * p->dt, "verdict %s, yet the oracle grows: ln|lambda| %g",
               get(s, "verdict"), worst);
    seen[1]++;
  } else {
    check_true(word_is(s, "verdict", "unstable") && word_is(s, "scene_verdict", "unstable") &&
                   num(s, "dt_max") == 0.0 && oracle_ln(p, fast) > 1e-12,
               "verdict %s", get(s, "verdict"));
    seen[2]++;
  }
}

static void one(const sphstab_params *base, double strain, double T, double c, double cfl)
{
  char args[512];
  const block *s = &blocks[0];
  oracle_state os = oracle_init(base);
  double rho = (double)os.rho, K, rho0, cs;
  sphstab_params p;
  int stress = c > 0.0;
  if (stress)
    snprintf(args, sizeof args, "--stress %.17g --sound-speed %.17g", T, c);
  else
    snprintf(args, sizeof args, "--at-strain %.17g", strain);
  snprintf(args + strlen(args), sizeof args - strlen(args),
           " --kernel %s --form %s --density %s --alpha %.17g --epsilon %.17g --hdx %.17g --cfl %g",
           sphstab_kernel_name(base->kernel),
           base->form == SPHSTAB_FORM_PAPER ? "paper" : "symmetric",
           base->density == SPHSTAB_DENSITY_NEIGHBOUR   ? "neighbour"
           : base->density == SPHSTAB_DENSITY_SUMMATION ? "summation"
                                                        : "continuity",
           base->alpha, base->epsilon, base->h, cfl);
  if (run_report(args) != 0) {
    check_true(0, "sphstab-map --report %s failed", args);
    return;
  }
  check_rel(num(s, "rho"), rho, 8 * DBL_EPSILON, "rho (%s)", args);
  if (stress) {
    K = c * c * rho - T;
    rho0 = c * c * rho * rho / K;
    cs = c;
    check_rel(num(s, "bulk_modulus"), K, 16 * DBL_EPSILON * (c * c * rho + fabs(T)) / K, "K");
    check_rel(num(s, "rho0"), rho0, 32 * DBL_EPSILON * (c * c * rho + fabs(T)) / K, "rho0");
    check_abs(num(s, "stress"), T, 32 * DBL_EPSILON * (c * c * rho + fabs(T)), "T back");
  } else {
    cs = sqrt((1.0 - strain) / rho);
    check_rel(num(s, "bulk_modulus"), 1.0, 0.0, "K = 1 for a strain");
    check_abs(num(s, "stress"), -strain, 8 * DBL_EPSILON, "T = -K strain");
  }
  check_rel(num(s, "sound_speed"), cs, 32 * DBL_EPSILON, "c (%s)", args);
  check_rel(num(s, "dt"), cfl * base->h / cs, 64 * DBL_EPSILON, "dt = cfl h / c");
  p = params_of(s, base);
  check_modes(&p);
  check_verdict(&p);
  if (!stress && strain == 0.0 && base->density == SPHSTAB_DENSITY_NEIGHBOUR &&
      base->form == SPHSTAB_FORM_PAPER) {
    long double sum = 0;
    int j, n = oracle_shells(base);
    for (j = 1; j <= n; j++)
      sum += (long double)j * oracle_w(base, 1, j);
    check_rel(num(s, "long_wave_speed"), cs * (double)sqrtl(-2.0L * sum), 1e-10,
              "long-wave speed, %s", args);
  }
}

int main(void)
{
  static const char *const kernels[] = {"cubic", "quintic", "wendland-c4", "gaussian"};
  static const double hdx[] = {1.2, 1.45, 2.05, 1.8};
  size_t k;
  int d, f, st;
  test_begin("sphstab-map --report against the oracle: state, r, s, matrix, roots, verdict");
  for (k = 0; k < 4; k++)
    for (d = 0; d < 3; d++)
      for (f = 0; f < 2; f++)
        for (st = 0; st < 5; st++) {
          sphstab_params p;
          sphstab_params_init(&p);
          p.kernel = sphstab_kernel_find(kernels[k]);
          p.h = hdx[(k + (size_t)st) % 4];
          p.density = (sphstab_density)d;
          p.form = f ? SPHSTAB_FORM_SYMMETRIC : SPHSTAB_FORM_PAPER;
          p.alpha = st % 2 ? 0.5 : 0.0;
          p.epsilon = 0.01;
          switch (st) {
          case 0:
            one(&p, 0.0, 0.0, 0.0, 0.1);
            break;
          case 1:
            one(&p, -0.02, 0.0, 0.0, 5.0);
            break;
          case 2:
            one(&p, 0.03, 0.0, 0.0, 5.0);
            break;
          case 3:
            one(&p, 0.0, 0.0137, 1.3, 0.4);
            break;
          default:
            one(&p, 0.0, -0.05, 0.7, 2.0);
          }
        }
  /* Each kind of verdict must have been met for the checks to mean something. */
  check_true(seen[0] > 5 && seen[1] > 5 && seen[2] > 5,
             "verdicts checked: %d unstable-dt, %d "
             "stable or marginal, %d unstable",
             seen[0], seen[1], seen[2]);
  test_end();
  printf("# verdicts checked: %d unstable-dt, %d stable or marginal, %d unstable\n", seen[0],
         seen[1], seen[2]);
  return check_summary();
}
