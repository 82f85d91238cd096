/* map_remedies_check.c: every cell of a sphstab-map CSV (stdin) recomputed from its own columns through the library's scene and search calls, not the map's. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sphstab.h"

/*
 * Used by tests/test_map_remedies.sh.  For each row of a CSV written by
 * sphstab-map --format csv with the scheme columns (as_epsilon ...
 * integrator, and with --with-remedy the *_without columns), the scene is
 * built here from the row's own values: sphstab_params from
 * sphstab_params_init with dx = m = K = 1, h = h_over_dx, the scheme
 * fields, rho0 = rho (1 - strain) with rho the estimator's uniform density
 * (sphstab_scene_density), dt = cfl h / c with c = sphstab_scene_sound_speed,
 * every change through sphstab_scene_set_params (the map uses
 * sphstab_scene_set_material and sphstab_cell_eval).  The verdict at that
 * dt follows from sphstab_stability (unstable for every dt; else
 * unstable-dt when dt > dt_max; else marginal or stable) and the criterion
 * from sphstab_criterion.  Compared with the row: the verdict words
 * exactly, dtmax_cfl = c dt_max / h and the criterion exactly (the CSV
 * holds each double in a form that reads back to the same bits, and both
 * sides compute them by the same arithmetic from the same search; a
 * difference of one bit would mean different scenes).  With
 * --with-remedy the row is recomputed a second time with as_epsilon,
 * as_epsilon_c and xsph_epsilon at 0 against the *_without columns.
 * On --map theta (one mode a cell, 1D) the row's mode is checked instead:
 * its verdict for every dt is the sign of s (sphstab_rs) beyond the
 * round-off bound of sphstab_s_roundoff.  Other maps of one mode a cell
 * are refused (exit 2).  Prints "cells N mismatches M" (and
 * each mismatch on stderr); exit 0 if M = 0 and N > 0.
 */

#define MAXCOL 64

static const char *const forms[] = {"paper", "asymmetric", "symmetric", "difference"};
static const char *const densities[] = {"neighbour", "summation", "continuity"};
static const char *const lattices[] = {"default", "chain", "square", "hexagonal",
                                       "cubic",   "bcc",   "fcc"};
static const char *const eoses[] = {"linear", "tait", "polytrope"};
static const char *const integrators[] = {"leapfrog", "kdk", "pec"};

static int lookup(const char *const *names, int n, const char *s)
{
  int i;
  for (i = 0; i < n; i++)
    if (strcmp(names[i], s) == 0)
      return i;
  return -1;
}

/* Split line at commas into at most MAXCOL fields (in place). */
static int split(char *line, char **f)
{
  int n = 0;
  char *s = line, *c;
  line[strcspn(line, "\r\n")] = '\0';
  while (n < MAXCOL) {
    f[n++] = s;
    if ((c = strchr(s, ',')) == NULL)
      break;
    *c = '\0';
    s = c + 1;
  }
  return n;
}

typedef struct {
  char *head[MAXCOL];
  int nhead;
  char *f[MAXCOL];
} row;

static const char *col(const row *r, const char *name)
{
  int i;
  for (i = 0; i < r->nhead; i++)
    if (strcmp(r->head[i], name) == 0)
      return r->f[i];
  fprintf(stderr, "map_remedies_check: no column %s\n", name);
  exit(2);
}

static double num(const row *r, const char *name) { return strtod(col(r, name), NULL); }

/* The cell of the row's scene (remedy 0: without it): its verdict word,
 * scene verdict word, c dt_max / h and criterion; 0 or a status. */
static int recompute(const row *r, int remedy, const char **verdict, const char **scene,
                     double *dtmax_cfl, double *crit)
{
  static const char *const vwords[] = {"stable", "marginal", "unstable"};
  sphstab_params p;
  sphstab_scene *sc;
  sphstab_verdict v;
  double dtmax, c, strain = num(r, "strain");
  int st;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find(col(r, "kernel"));
  p.form = (sphstab_form)lookup(forms, 4, col(r, "form"));
  p.density = (sphstab_density)lookup(densities, 3, col(r, "density"));
  p.dim = (int)num(r, "dim");
  p.lattice = (sphstab_lattice)lookup(lattices, 7, col(r, "lattice"));
  p.h = num(r, "h_over_dx");
  p.alpha = num(r, "alpha");
  p.epsilon = num(r, "epsilon");
  p.as_epsilon = remedy ? num(r, "as_epsilon") : 0.0;
  p.as_epsilon_c = remedy ? num(r, "as_epsilon_c") : 0.0;
  p.as_n = num(r, "as_n");
  p.as_dp = num(r, "as_dp");
  p.as_frozen = (int)num(r, "as_frozen");
  p.xsph_epsilon = remedy ? num(r, "xsph_epsilon") : 0.0;
  p.eos = (sphstab_eos)lookup(eoses, 3, col(r, "eos"));
  p.gamma = num(r, "gamma");
  p.background_pressure = num(r, "background_pressure");
  p.integrator = (sphstab_integrator)lookup(integrators, 3, col(r, "integrator"));
  p.rho0 = 1.0;
  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL)
    return st;
  p.rho0 = sphstab_scene_density(sc) * (1.0 - strain);
  if ((st = sphstab_scene_set_params(sc, &p)) == SPHSTAB_OK) {
    c = sphstab_scene_sound_speed(sc);
    p.dt = num(r, "cfl") * p.h / c;
    if ((st = sphstab_scene_set_params(sc, &p)) == SPHSTAB_OK &&
        (st = sphstab_stability(sc, &v, &dtmax)) == SPHSTAB_OK &&
        (st = sphstab_criterion(sc, crit)) == SPHSTAB_OK) {
      *scene = vwords[v];
      *verdict = v == SPHSTAB_UNSTABLE ? "unstable"
                 : p.dt > dtmax        ? "unstable-dt"
                                       : vwords[v];
      *dtmax_cfl = dtmax * c / p.h;
    }
  }
  sphstab_scene_free(sc);
  return st;
}

/* --map theta (1D): the scene of the row (as recompute builds it, with
 * the remedy) at its mode theta: s > bound unstable, |s| <= bound
 * marginal, else stable, against scene_verdict; 1 if it differs. */
static int mode_check(const row *r, long line)
{
  sphstab_params p;
  sphstab_scene *sc;
  double theta = num(r, "theta"), rr, ss, bound;
  const char *want = "?";
  int st;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_find(col(r, "kernel"));
  p.form = (sphstab_form)lookup(forms, 4, col(r, "form"));
  p.density = (sphstab_density)lookup(densities, 3, col(r, "density"));
  p.h = num(r, "h_over_dx");
  p.alpha = num(r, "alpha");
  p.epsilon = num(r, "epsilon");
  p.as_epsilon = num(r, "as_epsilon");
  p.as_epsilon_c = num(r, "as_epsilon_c");
  p.as_n = num(r, "as_n");
  p.as_dp = num(r, "as_dp");
  p.as_frozen = (int)num(r, "as_frozen");
  p.xsph_epsilon = num(r, "xsph_epsilon");
  p.eos = (sphstab_eos)lookup(eoses, 3, col(r, "eos"));
  p.gamma = num(r, "gamma");
  p.background_pressure = num(r, "background_pressure");
  p.integrator = (sphstab_integrator)lookup(integrators, 3, col(r, "integrator"));
  if ((sc = sphstab_scene_alloc(&p, &st)) == NULL)
    return 1;
  p.rho0 = sphstab_scene_density(sc) * (1.0 - num(r, "strain"));
  if ((st = sphstab_scene_set_params(sc, &p)) == SPHSTAB_OK &&
      (st = sphstab_rs(sc, theta, &rr, &ss)) == SPHSTAB_OK &&
      (st = sphstab_s_roundoff(sc, theta, &bound)) == SPHSTAB_OK)
    want = ss > bound ? "unstable" : ss >= -bound ? "marginal" : "stable";
  sphstab_scene_free(sc);
  if (st != SPHSTAB_OK)
    return 1;
  if (strcmp(want, col(r, "scene_verdict")) == 0)
    return 0;
  fprintf(stderr, "line %ld: theta %.17g: s says %s, the map %s\n", line, theta, want,
          col(r, "scene_verdict"));
  return 1;
}

/* One comparison; 1 if it differs (with a message). */
static int differs(long line, const char *what, const char *want, const char *got)
{
  if (strcmp(want, got) == 0)
    return 0;
  fprintf(stderr, "line %ld: %s: the library says %s, the map %s\n", line, what, want, got);
  return 1;
}

static int differs_num(long line, const char *what, double want, double got)
{
  if (want == got || (isnan(want) && isnan(got)))
    return 0;
  fprintf(stderr, "line %ld: %s: the library says %.17g, the map %.17g\n", line, what, want, got);
  return 1;
}

int main(void)
{
  static char head[8192], line[8192];
  row r;
  long n = 0, bad = 0, ln = 1;
  int with;
  if (fgets(head, sizeof head, stdin) == NULL)
    return 2;
  r.nhead = split(head, r.head);
  with = lookup((const char *const *)r.head, r.nhead, "verdict_without") >= 0;
  while (fgets(line, sizeof line, stdin) != NULL) {
    const char *v, *s;
    double d, cr;
    int st, nf = split(line, r.f);
    ln++;
    if (nf != r.nhead) {
      fprintf(stderr, "line %ld: %d fields, the header has %d\n", ln, nf, r.nhead);
      bad++;
      continue;
    }
    if (strcmp(col(&r, "theta_mode"), "max") != 0) {
      if (strcmp(col(&r, "map"), "theta") != 0) {
        fprintf(stderr, "line %ld: only maps of every mode and --map theta\n", ln);
        return 2;
      }
      /* --map theta: the mode's verdict for every dt from the sign of s
       * beyond its round-off bound (sphstab_rs, sphstab_s_roundoff). */
      n++;
      bad += mode_check(&r, ln);
      continue;
    }
    n++;
    if ((st = recompute(&r, 1, &v, &s, &d, &cr)) != SPHSTAB_OK) {
      fprintf(stderr, "line %ld: the library refuses the scene: %s\n", ln, sphstab_strerror(st));
      bad++;
      continue;
    }
    bad += differs(ln, "verdict", v, col(&r, "verdict"));
    bad += differs(ln, "scene_verdict", s, col(&r, "scene_verdict"));
    bad += differs_num(ln, "dtmax_cfl", d, num(&r, "dtmax_cfl"));
    bad += differs_num(ln, "criterion", cr, num(&r, "criterion"));
    if (!with)
      continue;
    if ((st = recompute(&r, 0, &v, &s, &d, &cr)) != SPHSTAB_OK) {
      fprintf(stderr, "line %ld: the library refuses the scene without the remedy: %s\n", ln,
              sphstab_strerror(st));
      bad++;
      continue;
    }
    bad += differs(ln, "verdict_without", v, col(&r, "verdict_without"));
    bad += differs(ln, "scene_verdict_without", s, col(&r, "scene_verdict_without"));
    bad += differs_num(ln, "dtmax_cfl_without", d, num(&r, "dtmax_cfl_without"));
  }
  printf("cells %ld mismatches %ld\n", n, bad);
  return bad == 0 && n > 0 ? 0 : 1;
}
