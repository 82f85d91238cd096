/* report.c: sphstab-map --report: everything the library knows about one scene, in 1D, 2D and 3D. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

/*
 * Every number comes from the library: the state from the scene (a stress
 * and sound speed through sphstab_material_from_stress), and the lines of
 * the scene, of the cell (sphstab_cell_eval) and of each mode as the
 * library writes them (sphstab_report_scene, sphstab_report_cell,
 * sphstab_report_mode), so that a Python or Fortran
 * program reports a scene in the same words.  Lines are "key: value", the
 * value a number (shortest exact form), a vector or a word, maybe a
 * comment in parentheses, so that a script reads them with awk -F': '.
 */

/* The scene of the options: geometry first (its density fixes rho0 for a
 * strain, and K and rho0 for a stress), then the material, then dt. */
static sphstab_scene *report_scene(const options *o, sphstab_params *p, int *st)
{
  sphstab_scene *sc;
  double rho0, K = 1.0;
  *p = o->p;
  p->dx = p->mass = p->rho0 = p->bulk_modulus = p->dt = 1.0;
  p->h = cli_h(o, p->kernel, o->hdx[0]);
  if ((*st = sphstab_params_check(p)) != SPHSTAB_OK || (sc = sphstab_scene_alloc(p, st)) == NULL)
    return NULL;
  rho0 = sphstab_scene_density(sc) * (1.0 - o->at_strain);
  if (o->given[O_STRESS])
    *st = sphstab_material_from_stress(sc, o->stress, o->sound_speed, &rho0, &K);
  if (*st == SPHSTAB_OK && (*st = sphstab_scene_set_material(sc, rho0, K)) == SPHSTAB_OK) {
    sphstab_scene_get_params(sc, p);
    p->dt = o->given[O_DT] ? o->dt : o->cfl * p->h / sphstab_scene_sound_speed(sc);
    *st = sphstab_scene_set_params(sc, p);
  }
  if (*st == SPHSTAB_OK)
    return sc;
  sphstab_scene_free(sc);
  return NULL;
}

/* What a report function of the library wrote into a buffer of n bytes,
 * to stdout. */
static void put(int st, const char *buf, size_t len, size_t n)
{
  if (st == SPHSTAB_OK && len < n)
    fputs(buf, stdout);
}

/* Mode theta (radians); 0, or 1 after a message naming what is behind the
 * failure: the time step for what depends on it, else the mode. */
static int report_mode(const options *o, const sphstab_scene *sc, const double *theta)
{
  static char text[1 << 15]; /* 26 rows of 26 numbers and the rest */
  const char *failed = "", *opt;
  char msg[200];
  size_t len;
  int st = sphstab_report_mode(sc, theta, text, sizeof text, &len, &failed);
  put(st, text, len, sizeof text);
  if (st == SPHSTAB_OK)
    return 0;
  opt = strcmp(failed, "r and s") != 0 && strcmp(failed, "its verdict") != 0
            ? (o->given[O_DT] ? "--dt" : "--cfl")
        : o->given[O_AT_THETA] ? "--at-theta"
                               : "--report";
  snprintf(msg, sizeof msg, "%s of the mode theta/pi = %.17g%s cannot be computed%s: %s", failed,
           theta[0] / M_PI, sphstab_scene_dim(sc) > 1 ? ", ..." : "",
           opt[2] == 'd' || opt[2] == 'c' ? " at this time step" : "", sphstab_strerror(st));
  cli_fail(opt, NULL, msg);
  return 1;
}

/* Mode t: dim values theta/pi, 1 meaning pi exactly. */
static int report_mode_pi(const options *o, const sphstab_scene *sc, const double *t)
{
  double th[3] = {0.0, 0.0, 0.0};
  size_t i;
  for (i = 0; i < sphstab_scene_dim(sc); i++)
    th[i] = t[i] == 1.0 ? M_PI : M_PI * t[i];
  return report_mode(o, sc, th);
}

int cli_report(const options *o)
{
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_cell cl;
  size_t i, d = (size_t)o->p.dim;
  double fast[3], pi1 = 1.0, given[2];
  char text[4096];
  size_t len;
  int st;
  given[0] = o->stress;
  given[1] = o->sound_speed;
  if ((sc = report_scene(o, &p, &st)) == NULL ||
      (st = sphstab_cell_eval(sc, NULL, SPHSTAB_CELL_ALL, &cl))) {
    const char *field = NULL, *reason = NULL, *opt;
    p.dt = 1.0; /* dt follows the state: its own failures are the scene's */
    sphstab_params_check_field(&p, &field, &reason);
    if (field == NULL && st == SPHSTAB_EDOM && !p.as_frozen &&
        (p.as_epsilon > 0.0 || p.as_epsilon_c > 0.0) &&
        (p.shear_modulus > 0.0 || o->prestress != SPHSTAB_PRESTRESS_NONE)) {
      /* The one EDOM of planning that the parameter check cannot see
       * (analysis.h, sphstab_scene_alloc). */
      field = "as_frozen";
      reason = "per-particle artificial stress has no derivative where a principal stress is 0 "
               "(uniaxial stress): use --as-frozen, or add a small lateral stress";
    }
    opt = cli_option_of(o, field != NULL ? field : sc == NULL && !o->given[O_STRESS] ? "dt" : NULL);
    if (sc == NULL && field == NULL && o->given[O_STRESS])
      fprintf(stderr,
              PROG ": --stress %g --sound-speed %g: no material has this state (%s), or it is "
                   "out of range\n",
              o->stress, o->sound_speed,
              p.eos == SPHSTAB_EOS_TAIT
                  ? "with --eos tait K = c^2 rho + gamma (T + P_b) must be > 0"
              : p.eos == SPHSTAB_EOS_POLYTROPE
                  ? "a polytrope's stress fixes its sound speed: T < 0 and c^2 rho = -gamma T"
                  : "K = c^2 rho - T must be > 0");
    else
      fprintf(stderr, PROG ": %s%s%s%s%s (the scene of kernel %s at h/dx = %.17g cannot be analysed)\n",
              opt ? opt : "", opt ? ": " : "", field ? field : "", field ? ": " : "",
              reason ? reason : sphstab_strerror(st), sphstab_kernel_name(p.kernel), p.h);
    sphstab_scene_free(sc);
    return 1;
  }
  if (sphstab_scene_shells(sc) == 0)
    fprintf(stderr, PROG ": warning: no neighbour lies within the kernel's support "
                         "(kappa h < dx): the particles do not interact\n");
  st = sphstab_report_scene(sc, o->at_strain, o->given[O_STRESS] ? given : NULL, text, sizeof text,
                            &len);
  put(st, text, len, sizeof text);
  printf("\n");
  st = sphstab_report_cell(sc, &cl, text, sizeof text, &len);
  put(st, text, len, sizeof text);
  /* The modes asked for, or the fastest mode (when one grows; in 1D when
   * strictly inside (0, pi)) and, in 1D, pi. */
  for (i = 0; i < d; i++)
    fast[i] = cl.theta[i] / M_PI;
  for (i = 0, st = 0; i + d <= o->ntheta && st == 0; i += d)
    st = report_mode_pi(o, sc, &o->theta[i]);
  if (o->ntheta == 0 && d > 1 && cl.rate > 0.0)
    st = report_mode_pi(o, sc, fast);
  if (o->ntheta == 0 && d == 1 && cl.theta[0] > 0.0 && cl.theta[0] < M_PI)
    st = report_mode(o, sc, cl.theta);
  if (o->ntheta == 0 && d == 1 && st == 0)
    st = report_mode_pi(o, sc, &pi1);
  sphstab_scene_free(sc);
  return st != 0;
}
