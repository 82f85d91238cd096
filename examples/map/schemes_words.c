/* schemes_words.c: what stability_map's outputs say about artificial stress, XSPH, the EOS and the integrator: header line, CSV columns, report lines. */
#include <stdio.h>
#include <string.h>

#include "map.h"

/*
 * Every output names the schemes that are not at their default, and says
 * nothing of them when all are, so that the outputs of earlier versions
 * (the baselines of tests/expected/) are unchanged byte for byte.
 */

/* "; " between the parts of a line. */
static void part(char *buf, size_t size, const char *text)
{
  size_t len = strlen(buf);
  if (len + 1 < size)
    snprintf(buf + len, size - len, "%s%s", len ? "; " : "", text);
}

/* The schemes that are not at their default, in words (empty if none). */
static void scheme_words(const options *o, char *buf, size_t size)
{
  char t[256];
  int as_on = o->map == MAP_AS_EPSILON || o->as_epsilon > 0.0 || o->as_epsilon_c > 0.0;
  buf[0] = '\0';
  if (as_on) {
    size_t len;
    if (o->map == MAP_AS_EPSILON)
      len = (size_t)snprintf(t, sizeof t, "artificial stress as_epsilon (rows)");
    else
      len = (size_t)snprintf(t, sizeof t, "artificial stress as_epsilon %g", o->as_epsilon);
    if (o->as_epsilon_c > 0.0)
      len += (size_t)snprintf(t + len, sizeof t - len, ", as_epsilon_c %g", o->as_epsilon_c);
    if (o->as_dp > 0.0)
      snprintf(t + len, sizeof t - len, " (n %g, dp %g dx, R %s)", o->as_n, o->as_dp,
               o->as_frozen ? "frozen" : "per particle");
    else
      snprintf(t + len, sizeof t - len, " (n %g, dp = dx, R %s)", o->as_n,
               o->as_frozen ? "frozen" : "per particle");
    part(buf, size, t);
  }
  if (o->xsph > 0.0) {
    snprintf(t, sizeof t, "XSPH %g", o->xsph);
    part(buf, size, t);
  }
  if (o->eos == SPHSTAB_EOS_TAIT && o->map == MAP_BACKGROUND_PRESSURE)
    snprintf(t, sizeof t, "EOS tait (gamma %g, P_b/K (rows))", o->gamma);
  else if (o->eos == SPHSTAB_EOS_TAIT)
    snprintf(t, sizeof t, "EOS tait (gamma %g, P_b %g K)", o->gamma, o->pb);
  else if (o->eos == SPHSTAB_EOS_POLYTROPE)
    snprintf(t, sizeof t, "EOS polytrope (gamma %g)", o->gamma);
  if (o->eos != SPHSTAB_EOS_LINEAR)
    part(buf, size, t);
  if (o->integrator != SPHSTAB_INTEGRATOR_LEAPFROG) {
    snprintf(t, sizeof t, "integrator %s", map_integrator_names[o->integrator]);
    part(buf, size, t);
  }
}

void map_scheme_header(const options *o)
{
  char buf[512];
  if (map_schemes_default(o))
    return;
  scheme_words(o, buf, sizeof buf);
  if (buf[0] != '\0')
    printf("%s\n", buf);
  if (o->with_remedy)
    printf("each cell: the scene without the remedy (as_epsilon, as_epsilon_c, xsph 0) "
           "against with it\n");
}

void map_scheme_matrix_comment(const options *o)
{
  char buf[512];
  if (map_schemes_default(o))
    return;
  scheme_words(o, buf, sizeof buf);
  if (map_rows_are_schemes(o))
    printf("# strain %g\n", o->at_strain);
  if (buf[0] != '\0')
    printf("# %s\n", buf);
}

void map_scheme_axis_note(const options *o)
{
  if (o->map == MAP_AS_EPSILON)
    printf("as_epsilon: the artificial stress R = -as_epsilon sigma/rho^2 in tension "
           "(0: none)\n");
  else if (o->map == MAP_BACKGROUND_PRESSURE)
    printf("P_b/K: the background pressure of P = (K/gamma) ((rho/rho0)^gamma - 1) + P_b, "
           "sigma = -P\n");
}

void map_report_schemes(const sphstab_params *p)
{
  sphstab_params d;
  char buf[40];
  sphstab_params_init(&d);
  if (p->as_epsilon != d.as_epsilon || p->as_epsilon_c != d.as_epsilon_c || p->as_n != d.as_n ||
      p->as_dp != d.as_dp || p->as_frozen != d.as_frozen) {
    map_format_double(buf, sizeof buf, p->as_epsilon);
    printf("as_epsilon: %s (artificial stress R = -as_epsilon sigma/rho^2 in tension)\n", buf);
    map_format_double(buf, sizeof buf, p->as_epsilon_c);
    printf("as_epsilon_c: %s (R = +as_epsilon_c sigma/rho^2 in compression)\n", buf);
    map_format_double(buf, sizeof buf, p->as_n);
    printf("as_n: %s (the exponent of f = W(r)/W(dp))\n", buf);
    map_format_double(buf, sizeof buf, p->as_dp);
    printf("as_dp: %s (%s)\n", buf, p->as_dp > 0.0 ? "dp" : "0: dp = dx");
    printf("as_frozen: %d (%s)\n", p->as_frozen,
           p->as_frozen ? "R frozen at the uniform state" : "R per particle, as PySPH");
  }
  if (p->xsph_epsilon != d.xsph_epsilon) {
    map_format_double(buf, sizeof buf, p->xsph_epsilon);
    printf("xsph_epsilon: %s (XSPH velocity smoothing)\n", buf);
  }
  if (p->eos != d.eos || p->gamma != d.gamma || p->background_pressure != d.background_pressure) {
    printf("eos: %s\n", map_eos_names[p->eos]);
    map_format_double(buf, sizeof buf, p->gamma);
    printf("gamma: %s\n", buf);
    if (p->eos == SPHSTAB_EOS_TAIT) {
      map_format_double(buf, sizeof buf, p->background_pressure);
      printf("background_pressure: %s (P_b of the Tait EOS)\n", buf);
    }
  }
  if (p->integrator != d.integrator)
    printf("integrator: %s\n", map_integrator_names[p->integrator]);
}

void map_csv_scheme_header(const options *o)
{
  if (map_schemes_default(o))
    return;
  printf(",as_epsilon,as_epsilon_c,as_n,as_dp,as_frozen,xsph_epsilon,eos,gamma,"
         "background_pressure,integrator");
  if (o->with_remedy)
    printf(",verdict_without,scene_verdict_without,growth_without,dtmax_cfl_without,remedy");
}

static const char *scene_word(int v)
{
  return v == SPHSTAB_UNSTABLE ? "unstable" : v == SPHSTAB_MARGINAL ? "marginal" : "stable";
}

/* ",x" in the shortest exact form. */
static void csv_number(double x)
{
  char buf[40];
  map_format_double(buf, sizeof buf, x);
  printf(",%s", buf);
}

void map_csv_scheme_row(const options *o, long iy, const cell *c)
{
  sphstab_params p;
  if (map_schemes_default(o))
    return;
  sphstab_params_init(&p);
  map_scheme_params(o, iy, &p);
  csv_number(p.as_epsilon);
  csv_number(p.as_epsilon_c);
  csv_number(p.as_n);
  csv_number(p.as_dp);
  printf(",%d", p.as_frozen);
  csv_number(p.xsph_epsilon);
  printf(",%s", map_eos_names[p.eos]);
  csv_number(p.gamma);
  csv_number(p.background_pressure);
  printf(",%s", map_integrator_names[p.integrator]);
  if (o->with_remedy) {
    printf(",%s,%s", map_verdict_word(c->code0), scene_word(c->scene0));
    csv_number(c->growth0);
    csv_number(c->dtmax0);
    printf(",%s", map_remedy_word(c));
  }
}

const char *map_basis_words(const sphstab_scene *sc, char *buf, size_t size)
{
  sphstab_params p;
  char dv[16] = "", rho[24] = "";
  int d = (int)sphstab_scene_dim(sc);
  if (sphstab_scene_get_params(sc, &p) != SPHSTAB_OK) {
    snprintf(buf, size, "?");
    return buf;
  }
  if (d > 1) /* the 2D/3D report names the dim components of each vector */
    snprintf(dv, sizeof dv, " (%d)", d);
  if (p.density == SPHSTAB_DENSITY_CONTINUITY)
    snprintf(rho, sizeof rho, ", -i drho^n");
  if (p.integrator == SPHSTAB_INTEGRATOR_PEC)
    snprintf(buf, size, "dv^n%s, dx^n%s%s, then the same at the half step n-1/2", dv, dv, rho);
  else
    snprintf(buf, size, "dv^{n-1/2}%s, dx^n%s%s%s%s", dv, dv, rho,
             p.integrator == SPHSTAB_INTEGRATOR_KDK ? ", da^{n-1}" : "",
             p.integrator == SPHSTAB_INTEGRATOR_KDK ? dv : "");
  return buf;
}
