/* test_rate_zero.c: the fastest rate of symmetric viscous modes with a unit root (the difference form's transverse zero, continuity's and a solid's neutral roots) below and above dt_max, against LAPACK's eigenvalues of the amplification matrix. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "analysis/source.h" /* white-box: sphstab__visit against the general path */
#include "cases.h"           /* tc_random */
#include "check.h"
#include "sphstab.h"

/*
 * A viscous mode of the leapfrog or KDK whose M is symmetric has every
 * root in the unit disc below its dt limit (docs/theory.md, "The dt limit
 * on the general path"), so where it also has a root 1 (an exact zero of
 * M, the neutral root of continuity density or of a solid's stress block)
 * its fastest rate is 0; the search takes that 0 without the roots
 * (lib/analysis/modes.c).  The oracle: LAPACKE_dgeev on
 * sphstab_amplification_k, rho = max |lambda|:
 *
 *   - at the search's fastest mode, ln(rho) / dt within RATE_TOL / dt of
 *     the search's rate: dgeev's error on a simple root, a few n eps |A|
 *     cond, with a margin for cond up to 1e4;
 *   - the search's rate 0 at dt = 0.99 dt_max (a stable
 *     scene's fastest rate is 0 in any case, the long waves' limit, but
 *     the mode it reports is the largest |k| at that rate, which the
 *     check above holds), positive at 1.5 dt_max;
 *   - at random wave vectors below dt_max, rho <= 1 + RHO_TOL (every root
 *     in the disc) and, with a unit root, rho >= 1 - RHO_TOL; RHO_TOL =
 *     1e-7 because the unit root can be double and defective (a long
 *     wave: the waves' and the neutral root's), which a backward-stable
 *     solver splits by sqrt(eps |A|), about 1e-8 here;
 *   - control scenes without a unit root (symmetric form, summation
 *     density, a pressure), where the search must not take its rate as 0
 *     at modes where it is negative;
 *   - white-box, at the random wave vectors and every dt (above dt_max
 *     too): the rate the search's visit records against the general
 *     path's roots (sphstab__mode_rate), to RATE_TOL / dt.
 *
 * Tiers: make test runs KDK on the 2D lattices only (its 3D searches, on
 * every grid point with LAPACK's QZ, are most of the time); --full (make
 * check-deep) on all four.  The guard that Rc be positive semidefinite
 * is not reached here: alpha's R is.
 */

#define RHO_TOL 1e-7
#define RATE_TOL 1e-10
#define NK 8

/* rho = max |lambda| of the amplification matrix at theta (-1 on failure). */
static double rho_at(const sphstab_scene *sc, const double *theta)
{
  static double a[SPHSTAB_MAX_ORDER * SPHSTAB_MAX_ORDER];
  double wr[SPHSTAB_MAX_ORDER], wi[SPHSTAB_MAX_ORDER], best = 0.0;
  size_t n, i;
  if (sphstab_amplification_k(sc, theta, a, &n) != SPHSTAB_OK)
    return -1.0;
  if (LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int)n, a, (lapack_int)n, wr, wi, NULL,
                    (lapack_int)n, NULL, (lapack_int)n) != 0)
    return -1.0;
  for (i = 0; i < n; i++)
    best = fmax(best, hypot(wr[i], wi[i]));
  return best;
}

/* The rate a search's visit records for the mode at theta against the
 * general path's roots (sphstab__mode_rate: the QR and the refinement of
 * the near roots), at any dt: the visit takes 0 without the roots only
 * where that is the roots' answer. */
static void visit_against_roots(const sphstab_scene *sc, const double *theta, const char *lat,
                                const char *what, double f)
{
  sphstab__mode md, mv;
  sphstab__search S;
  double val[SPHSTAB__NOBJ], rate;
  int st = sphstab__mode_at(sc, theta, SPHSTAB__MODE_SEARCH, &md);
  check_int(st, SPHSTAB_OK, "%s %s: the mode at (%g %g %g)", lat, what, theta[0], theta[1],
            theta[2]);
  if (st != SPHSTAB_OK)
    return;
  mv = md;
  sphstab__search_init(&S, sc);
  sphstab__visit(&S, SPHSTAB_OK, &mv, theta, val);
  st = sphstab__mode_rate(sc->it, &md, sc->q.dt, &rate);
  check_true(st == SPHSTAB_OK && S.st == SPHSTAB_OK, "%s %s: the rates' status", lat, what);
  check_abs(-val[SPHSTAB__OBJ_RATE], rate, RATE_TOL / sc->q.dt,
            "%s %s, dt %g dt_max: the visit's rate at (%g %g %g) against the roots'", lat, what, f,
            theta[0], theta[1], theta[2]);
}

typedef struct {
  const char *name;
  sphstab_form form;
  sphstab_density density;
  double shear; /* G / K */
  int unit;     /* 1: a unit root in every mode */
} kind;

int main(int argc, char **argv)
{
  int full = check_tier(argc, argv) == CHECK_FULL;
  static const struct {
    int dim;
    sphstab_lattice l;
    double eta;
    const char *name;
  } L[] = {{2, SPHSTAB_LATTICE_SQUARE, 1.2, "square"},
           {2, SPHSTAB_LATTICE_HEXAGONAL, 1.1, "hexagonal"},
           {3, SPHSTAB_LATTICE_CUBIC, 1.2, "simple cubic"},
           {3, SPHSTAB_LATTICE_FCC, 1.1, "fcc"}};
  static const kind K[] = {
      {"difference form", SPHSTAB_FORM_DIFFERENCE, SPHSTAB_DENSITY_SUMMATION, 0.0, 1},
      {"continuity density", SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_CONTINUITY, 0.0, 1},
      {"solid G 0.3 K", SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 0.3, 1},
      {"control: symmetric form, summation", SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION, 0.0,
       0}};
  static const sphstab_integrator its[2] = {SPHSTAB_INTEGRATOR_LEAPFROG, SPHSTAB_INTEGRATOR_KDK};
  static const double fs[2] = {0.99, 1.5};
  unsigned long long st = 777;
  size_t a, b, c, g, f, j;
  for (b = 0; b < sizeof K / sizeof K[0]; b++) {
    char name[220];
    int scenes = 0;
    snprintf(name, sizeof name,
             "the fastest rate of viscous modes, %s, leapfrog and KDK: against "
             "dgeev's eigenvalues of the amplification matrix",
             K[b].name);
    test_begin(name);
    for (a = 0; a < sizeof L / sizeof L[0]; a++)
      for (c = 0; c < 2; c++)
        for (g = 0; g < 2; g++) {
          sphstab_params p;
          sphstab_scene *sc;
          double dtm, strain = g ? -0.02 : 0.02;
          int s;
          /* The symmetric form is stable at these h/dx only in 2D and in
           * compression: the other scenes' searches would find dt_max 0. */
          if (K[b].form == SPHSTAB_FORM_SYMMETRIC && (L[a].dim == 3 || g))
            continue;
          if (!full && L[a].dim == 3 && c == 1)
            continue; /* KDK in 3D: the full tier's */
          sphstab_params_init(&p);
          p.dim = L[a].dim;
          p.lattice = L[a].l;
          p.kernel = sphstab_kernel_find("cubic");
          p.dx = p.mass = p.bulk_modulus = p.rho0 = 1.0;
          p.h = L[a].eta;
          p.alpha = 0.5;
          p.epsilon = 0.01;
          p.form = K[b].form;
          p.density = K[b].density;
          p.integrator = its[c];
          p.shear_modulus = K[b].shear;
          sc = sphstab_scene_alloc(&p, &s);
          check_true(sc != NULL, "%s %s: scene (%d)", L[a].name, K[b].name, s);
          if (sc == NULL)
            continue;
          p.rho0 = sphstab_scene_density(sc) * (1.0 - strain);
          p.dt = 0.1 * p.h / sphstab_scene_sound_speed(sc);
          s = sphstab_scene_set_params(sc, &p);
          if (s == SPHSTAB_OK)
            s = sphstab_dt_max(sc, &dtm);
          check_int(s, SPHSTAB_OK, "%s %s %s strain %g: dt_max", L[a].name, K[b].name,
                    c ? "kdk" : "leapfrog", strain);
          if (s != SPHSTAB_OK || !(dtm > 0.0 && dtm < HUGE_VAL)) {
            sphstab_scene_free(sc);
            continue;
          }
          scenes++;
          for (f = 0; f < 2; f++) {
            double th[3], rate, rho;
            p.dt = fs[f] * dtm;
            if ((s = sphstab_scene_set_params(sc, &p)) == SPHSTAB_OK)
              s = sphstab_max_growth_k(sc, th, &rate);
            check_int(s, SPHSTAB_OK, "%s %s dt %g dt_max: max_growth_k", L[a].name, K[b].name,
                      fs[f]);
            if (s != SPHSTAB_OK)
              continue;
            /* The search's mode: its rate is ln(rho) / dt there. */
            rho = rho_at(sc, th);
            check_abs(rate, log(rho) / p.dt, RATE_TOL / p.dt,
                      "%s %s %s strain %g, dt %g dt_max: the rate against ln(rho) / dt at the "
                      "search's mode",
                      L[a].name, K[b].name, c ? "kdk" : "leapfrog", strain, fs[f]);
            check_true(f == 0 ? rate == 0.0 : rate > 0.0,
                       "%s %s %s strain %g, dt %g dt_max: the search's rate %.3g", L[a].name,
                       K[b].name, c ? "kdk" : "leapfrog", strain, fs[f], rate);
            for (j = 0; j < NK; j++) {
              double k[3];
              int i;
              for (i = 0; i < p.dim; i++)
                k[i] = M_PI * (2.0 * tc_random(&st) - 1.0);
              visit_against_roots(sc, k, L[a].name, K[b].name, fs[f]);
              rho = rho_at(sc, k);
              check_true(f == 1 || (rho <= 1.0 + RHO_TOL && (!K[b].unit || rho >= 1.0 - RHO_TOL)),
                         "%s %s %s strain %g, dt %g dt_max: rho %.17g at (%g %g %g)", L[a].name,
                         K[b].name, c ? "kdk" : "leapfrog", strain, fs[f], rho, k[0], k[1],
                         p.dim == 3 ? k[2] : 0.0);
            }
          }
          sphstab_scene_free(sc);
        }
    check_true(scenes == (K[b].form == SPHSTAB_FORM_DIFFERENCE ? (full ? 16 : 12) : 4),
               "%s: %d scenes with a finite dt_max", K[b].name, scenes);
    snprintf(name, sizeof name,
             "the fastest rate of viscous modes, %s, leapfrog and KDK: against "
             "dgeev's eigenvalues of the amplification matrix (%d scenes)",
             K[b].name, scenes);
    test_end();
  }
  return check_summary();
}
