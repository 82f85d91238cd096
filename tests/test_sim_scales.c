/* test_sim_scales.c: the integrator's measured growth is unchanged when dx, h, the mass and dt are scaled by 2^+-300 and 10^+-150, in every dimension, fluids and elastic solids, and its plane waves take any nonzero direction. */
#include <stdio.h>

#include "cases.h"
#include "check.h"
#include "oracle_eig.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * A random scene (lattice of any dimension, kernel, form, estimator, EOS,
 * strain, viscosity, artificial stress, integrator, and 4 in 10 an elastic
 * solid with a uniaxial prestress) runs NSTEPS steps from
 * a plane wave of 1e-6 dx in a random direction, and again in other units:
 * lengths, the mass and dt times L, densities and stresses (K, P_b, G,
 * S0) times L^(1-d)
 * (so c and c dt / dx are unchanged), the wave times L.  The oracle is the
 * unscaled run: every measured amplitude (the wave's projection, by
 * sphstab_sim_wave_amplitude, after each step) times 1 / L must equal it:
 *
 *   POW2_TOL  4 eps   relative, for L = 2^+-300 (every operation of the
 *                     integrator scales exactly, so the same bits up to the
 *                     rounding of the projection's division);
 *   DEC_TOL   1e-7    relative, for L = 10^+-150 (the inputs are rounded,
 *                     and the force of a 1e-6 dx wave is a difference of
 *                     stresses of order one: each step moves the amplitude
 *                     by about eps / 1e-6 = 2e-10 of itself, 12 steps and
 *                     their growth by less than 1e-8).
 *
 * The directions: a wave added along s e with amplitude A / s equals the
 * wave along e with A (s = 1e-200, 1e200), to 4 eps, and its projection on
 * s e is that on e over s.
 *
 * Before the fix (0.2.0's integrator in the caller's units): at dx = 2^300
 * in 3D (and 1e150 in 2D) W' underflowed (the growth measured wrong with
 * status OK), at 2^-300 (1e-150) a benign wave ended in SPHSTAB_EBLOWUP
 * on the first step (W' overflowed), and the directions (1e-200, 0) and
 * (1e200, 1e200) were refused (EDOM: |e|^2 formed unscaled).
 */

#define NSTEPS 12
#define POW2_TOL (4.0 * DBL_EPSILON)
#define DEC_TOL 1e-7

/* A random scene of any dimension and its box (cells per side), the wave
 * nw and a unit direction e; 0 if it cannot be set up. */
static int draw(unsigned long long *rng, sphstab_params *p, size_t *n, long nw[3], double e[3],
                char *what)
{
  static const sphstab_form forms[] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                       SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
  size_t il = (size_t)(6 * tc_random(rng)) % 6, a;
  int dim = il == 5 ? 1 : tc_lattices[il].dim;
  sphstab_lattice lat = il == 5 ? SPHSTAB_LATTICE_DEFAULT : tc_lattices[il].l;
  const sphstab_kernel *k =
      sphstab_kernel_get((size_t)(tc_random(rng) * (double)sphstab_kernel_count()));
  double hdx = dim == 3 ? 1.0 + 0.3 * tc_random(rng) : 1.0 + 0.8 * tc_random(rng), n2 = 0.0;
  sphstab_density dn =
      tc_random(rng) < 0.5 ? SPHSTAB_DENSITY_SUMMATION : SPHSTAB_DENSITY_CONTINUITY;
  sphstab_scene *sc;
  int st;
  tc_base(p, k, dim, lat, hdx, tc_random(rng) < 0.5 ? 0.0 : 0.8,
          forms[(size_t)(4 * tc_random(rng)) % 4], dn);
  if (dim == 1 && tc_random(rng) < 0.3)
    p->density = SPHSTAB_DENSITY_NEIGHBOUR;
  p->integrator = (sphstab_integrator)((int)(3 * tc_random(rng)) % 3);
  p->eos = (sphstab_eos)((int)(3 * tc_random(rng)) % 3);
  p->gamma = p->eos == SPHSTAB_EOS_POLYTROPE ? 5.0 / 3.0 : 7.0;
  if (tc_random(rng) < 0.3)
    p->as_epsilon = 0.3;
  if (tc_random(rng) < 0.4) {
    /* An elastic solid (G/K in [0.3, 1], a uniaxial prestress of 2% of K
     * along a random axis, in tension or compression), under any of the
     * four integrators (EPEC is the solid scheme's). */
    double u[3] = {1.0, 0.0, 0.0}, un = 0.0, s0 = (tc_random(rng) < 0.5 ? -0.02 : 0.02);
    int b;
    p->shear_modulus = (0.3 + 0.7 * tc_random(rng)) * p->bulk_modulus;
    for (a = 0; a < (size_t)dim && dim > 1; a++) {
      u[a] = 2.0 * tc_random(rng) - 1.0;
      un += u[a] * u[a];
    }
    for (a = 0; a < 3; a++)
      u[a] /= dim > 1 ? sqrt(un) : 1.0;
    for (a = 0; a < 3; a++)
      for (b = 0; b < 3; b++)
        p->deviatoric_prestress[3 * a + (size_t)b] =
            dim == 1 && a + (size_t)b > 0
                ? 0.0
                : s0 * p->bulk_modulus * (u[a] * u[b] - ((int)a == b ? 1.0 / 3.0 : 0.0));
    if (tc_random(rng) < 0.25)
      p->integrator = SPHSTAB_INTEGRATOR_EPEC;
  }
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL)
    return 0;
  tc_strain(p, sphstab_scene_density(sc), (tc_random(rng) < 0.5 ? -1.0 : 1.0) * 0.02);
  sphstab_scene_set_params(sc, p);
  /* A solid's c_L^2 = c^2 + 4G / (3 rho) is at most about 2.4 c^2: 0.13
   * keeps c_L dt / dx near the fluid's 0.2. */
  p->dt = (p->shear_modulus > 0.0 ? 0.13 : 0.2) * p->dx / sphstab_scene_sound_speed(sc);
  sphstab_scene_free(sc);
  *n = il == 5 ? tc_cells(p, 1) + 2 : tc_cells(p, tc_lattices[il].mult);
  memset(nw, 0, 3 * sizeof *nw);
  for (a = 0; a < (size_t)dim; a++) {
    nw[a] = 1 + (long)(3 * tc_random(rng));
    e[a] = 2.0 * tc_random(rng) - 1.0;
    n2 += e[a] * e[a];
  }
  for (a = 0; a < (size_t)dim; a++)
    e[a] /= sqrt(n2);
  snprintf(what, 200,
           "%s %s h/dx %.3g form %d density %d eos %d alpha %g as %g integrator %d G/K %.3g "
           "S0xx/K %.3g",
           il == 5 ? "chain" : tc_lattices[il].name, sphstab_kernel_name(k), hdx, (int)p->form,
           (int)p->density, (int)p->eos, p->alpha, p->as_epsilon, (int)p->integrator,
           p->shear_modulus / p->bulk_modulus, p->deviatoric_prestress[0] / p->bulk_modulus);
  return 1;
}

/* The projections after each of NSTEPS steps from a wave of amplitude A
 * along e; the status of the run. */
static int run(const sphstab_params *p, size_t n, const long *nw, const double *e, double A,
               double *c)
{
  int st;
  sphstab_sim *sim = sphstab_sim_alloc(p, n, SPHSTAB_PERIODIC, &st);
  size_t i;
  double s;
  if (sim == NULL)
    return st;
  if ((st = sphstab_sim_add_wave(sim, nw, e, A, 0.0, SPHSTAB_FIELD_POSITION)) == SPHSTAB_OK)
    st = sphstab_sim_restart(sim);
  for (i = 0; i < NSTEPS && st == SPHSTAB_OK; i++)
    if ((st = sphstab_sim_step(sim, 1)) == SPHSTAB_OK)
      st = sphstab_sim_wave_amplitude(sim, nw, e, SPHSTAB_FIELD_POSITION, &c[i], &s);
  sphstab_sim_free(sim);
  return st;
}

static void test_scales(int n)
{
  static const double Ls[] = {0x1p300, 0x1p-300, 1e150, 1e-150};
  unsigned long long rng = 8086;
  int i, done = 0, solids = 0;
  size_t j, l;
  test_begin("the integrator's growth unchanged by units of 2^+-300 and 10^+-150");
  for (i = 0; i < n; i++) {
    sphstab_params p;
    size_t cells;
    long nw[3];
    double e[3] = {0, 0, 0}, c0[NSTEPS], c1[NSTEPS];
    char what[200];
    int st;
    if (!draw(&rng, &p, &cells, nw, e, what))
      continue;
    if ((st = run(&p, cells, nw, e, 1e-6 * p.dx, c0)) != SPHSTAB_OK) {
      check_int(st, SPHSTAB_OK, "%s: the unscaled run", what);
      continue;
    }
    done++;
    solids += p.shear_modulus > 0.0;
    for (l = 0; l < sizeof Ls / sizeof Ls[0]; l++) {
      double L = Ls[l], tol = l < 2 ? POW2_TOL : DEC_TOL;
      sphstab_params q = eo_scaled(&p, L);
      st = run(&q, cells, nw, e, 1e-6 * q.dx, c1);
      check_int(st, SPHSTAB_OK, "%s: run at L = %g", what, L);
      for (j = 0; j < NSTEPS && st == SPHSTAB_OK; j++)
        check_rel(c1[j] / L, c0[j], tol, "%s: amplitude / L after %zu steps, L = %g", what, j + 1,
                  L);
    }
  }
  check_true(done >= n / 2, "%d of %d scenes ran", done, n);
  check_true(solids >= n / 8 && solids < done, "%d of the %d scenes run are solids", solids, done);
  printf("  %d scenes ran, %d of them elastic solids\n", done, solids);
  test_end();
}

/* Directions of any scale: the wave along s e with A / s is the wave along
 * e with A. */
static void test_directions(void)
{
  static const double ss[] = {1e-200, 1e200, 0x1p-1000, 0x1p1000};
  sphstab_params p;
  sphstab_sim *a, *b;
  size_t i, N, j;
  long nw[3] = {1, 2, 0};
  double e[2] = {0.6, 0.8}, *xa, *xb;
  test_begin("add_wave and wave_amplitude take directions of any scale");
  tc_base(&p, NULL, 2, SPHSTAB_LATTICE_SQUARE, 1.3, 0.0, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  a = sim_or_exit(&p, tc_cells(&p, 2), SPHSTAB_PERIODIC);
  b = sim_or_exit(&p, tc_cells(&p, 2), SPHSTAB_PERIODIC);
  N = sphstab_sim_size(a);
  xa = (double *)malloc(4 * N * sizeof *xa);
  xb = xa + 2 * N;
  check_int(sphstab_sim_add_wave(a, nw, e, 1e-3, 0.3, SPHSTAB_FIELD_POSITION), SPHSTAB_OK, "add");
  sphstab_sim_get_state(a, xa, NULL);
  for (i = 0; i < sizeof ss / sizeof ss[0]; i++) {
    double s = ss[i], es[2] = {e[0] * s, e[1] * s}, ex[2] = {s, 0.0}, c, sn, c1, sn1;
    sphstab_sim_set_state(b, NULL, NULL);
    check_int(sphstab_sim_add_wave(b, nw, es, 1e-3 / s, 0.3, SPHSTAB_FIELD_POSITION), SPHSTAB_OK,
              "add along %g e", s);
    sphstab_sim_get_state(b, xb, NULL);
    for (j = 0; j < 2 * N; j++)
      check_abs(xb[j], xa[j], 4 * DBL_EPSILON * 1e-3, "s = %g: entry %zu", s, j);
    check_int(sphstab_sim_wave_amplitude(a, nw, e, SPHSTAB_FIELD_POSITION, &c, &sn), SPHSTAB_OK,
              "project on e");
    check_int(sphstab_sim_wave_amplitude(a, nw, es, SPHSTAB_FIELD_POSITION, &c1, &sn1), SPHSTAB_OK,
              "project on %g e", s);
    check_rel(c1 * s, c, 8 * DBL_EPSILON, "s = %g: c", s);
    check_rel(sn1 * s, sn, 8 * DBL_EPSILON, "s = %g: s", s);
    check_int(sphstab_sim_wave_amplitude(a, nw, ex, SPHSTAB_FIELD_POSITION, &c1, &sn1), SPHSTAB_OK,
              "project on (%g, 0)", s);
  }
  free(xa);
  sphstab_sim_free(a);
  sphstab_sim_free(b);
  test_end();
}

int main(int argc, char **argv)
{
  int tier = check_tier(argc, argv);
  test_directions();
  test_scales(tier == CHECK_FULL ? 200 : tier == CHECK_QUICK ? 4 : 16);
  return check_summary();
}
