/* test_solid_tol.c: the elastic solid's round-off bound near a zone corner, where the lattice sum t cancels: decaying modes are stable, not marginal, and truly neutral ones stay marginal, against the long-double oracle. */
#include <stdio.h>

#include "analysis/source.h"
#include "cases.h"
#include "check.h"
#include "oracle_solid.h"

/*
 * The mode's noise bound tol (lib/analysis/solid.c) is the size below
 * which an eigenvalue of S_eff is 0.  Its products of two lattice sums
 * (N delta^T, Ns P) were bounded by zt c tabs^2, tabs the sum of the
 * magnitudes of t's terms; at a zone corner K where t(K) = 0 by symmetry
 * while every term is nonzero (the square lattice's (pi, pi), where the
 * terms alternate in sign, the hexagonal K (4 pi / 3, 0), BCC's P and
 * FCC's W) |t| << tabs, and that bound was 1e9 to 1e15 times the true
 * rounding (the oracle's) at the modes below, 400 to 6e9 times today's
 * (which is 6e3 to 8e11 times the true rounding: t's error bound, the
 * sum's eps tabs and the phases' bound, is itself far above t's error).
 * Scenes: cubic kernel, h/dx 1.3, symmetric form, summation density, G =
 * 0.3 K, c = 1, alpha 1 (viscous), the leapfrog at c dt/h 0.1.
 *
 *   - decaying: zero total stress (so m F0 T = 0 and S_eff = O(|t|^2)),
 *     at offsets from the corner along two directions where S_eff's
 *     largest eigenvalues are -1.5e-20 .. -8.8e-12: the library's S_eff
 *     equals the oracle's (tests/oracle_solid.h, long double, written
 *     apart from lib/) to within tol (the bound is a bound: ERR_IN_TOL),
 *     the oracle's largest eigenvalue is negative by more than
 *     MARGIN times tol (so that the mode truly decays, as far as double
 *     precision can tell), and the single-mode verdict is STABLE with
 *     every cleaned modal value nonzero (S_eff symmetric and negative
 *     definite, R symmetric positive semi-definite: every semi-discrete
 *     root has Re omega < 0, the mode decays).  Before the fix every one
 *     of these 16 modes read MARGINAL: 48 of the 64 checks failed (the
 *     verdict, the cleaned values and the oracle's margin over tol; the
 *     old tol bounded the error too).
 *   - neutral: at the corner itself (the double nearest K), with zero
 *     total stress (S_eff = 0 but for t(K)'s noise squared) and with a
 *     uniaxial total stress (m F0 T rank one: d - 1 exact zero
 *     eigenvalues; the sign of the load chosen so that the other is
 *     negative), the oracle's eigenvalues that vanish at K are within tol,
 *     the library's S_eff is within tol of the oracle's, and the verdict
 *     is MARGINAL: the tighter bound still calls a truly neutral mode
 *     neutral.
 *
 * Cost: twelve oracle tables and 24 modes, about 0.01 s.  With
 * SOLID_TOL_PRINT=1 in the environment each mode's oracle eigenvalues,
 * error and tol are printed (the numbers quoted here).
 */

/* The bound holds the true error with room to spare: |S - S_oracle|
 * (row norm) <= tol.  The oracle's own error, 1e-19 of the sums'
 * magnitudes, is far below either. */
#define ERR_IN_TOL 1.0
/* A decaying mode's largest eigenvalue (oracle) is below -MARGIN tol:
 * 10 keeps the check away from the bound's edge (the modes chosen are 16
 * to 6e5 times today's tol, 4e-9 to 0.9 times the old one). */
#define MARGIN 10.0

typedef struct {
  sphstab_lattice l;
  int dim;
  double K[3];   /* the corner, k dx */
  double off[2]; /* the offsets checked (decaying) */
  double load;   /* uniaxial total stress along x (units rho c^2) for the neutral case */
} corner;

/* The scene of lattice l with the total stress sx e_x e_x rho c^2, G =
 * 0.3 K, and its oracle with the library's isotropic stress; NULL on
 * failure (a failed check). */
static sphstab_scene *scene(const corner *cr, double sx, sphstab_params *p, ond_scene *o)
{
  double sig[9] = {0}, rho0, K, rho;
  sphstab_scene *sc;
  int st;
  tc_base(p, sphstab_kernel_find("cubic"), cr->dim, cr->l, 1.3, 1.0, SPHSTAB_FORM_SYMMETRIC,
          SPHSTAB_DENSITY_SUMMATION);
  if ((sc = sphstab_scene_alloc(p, &st)) == NULL) {
    check_true(0, "plan the scene (%d)", st);
    return NULL;
  }
  rho = sphstab_scene_density(sc);
  sig[0] = sx * rho;
  if (sphstab_material_from_stress_tensor(sc, sig, 1.0, &rho0, &K, p->deviatoric_prestress) !=
      SPHSTAB_OK) {
    sphstab_scene_free(sc);
    check_true(0, "material");
    return NULL;
  }
  p->rho0 = rho0;
  p->bulk_modulus = K;
  p->shear_modulus = 0.3 * K;
  p->dt = 0.1 * p->h;
  if (sphstab_scene_set_params(sc, p) != SPHSTAB_OK || !ond_init(o, p, OND_NLAT)) {
    sphstab_scene_free(sc);
    check_true(0, "set the material, the oracle");
    return NULL;
  }
  /* The oracle's isotropic stress the library's: sigma = -K (1 - rho0 /
   * rho), so rho0 / rho = 1 + sigma / K (exactly 1 at zero stress). */
  ond_set_material(o, o->rho * (1.0L + (long double)sphstab_scene_stress(sc) / (long double)K),
                   (long double)K);
  return sc;
}

/* At theta: the library's S_eff against the oracle's (row norm of the
 * difference, *err), the library's tol (caller's units), the oracle's
 * eigenvalues ev (ascending) and the single-mode verdict; 0 on failure. */
static int mode(const sphstab_scene *sc, const sphstab_params *p, const ond_scene *o,
                const double *th, double *err, double *tol, long double *ev, int *verdict,
                int *nonzero)
{
  long double thl[3] = {th[0], th[1], th[2]}, S[9], R[9], Q[9];
  double Sd[9], Rd[9];
  sphstab__mode md;
  sphstab_cell cell;
  int d = p->dim, a, b;
  if (sphstab_rs_k(sc, th, Rd, Sd) != SPHSTAB_OK ||
      sphstab__mode_at(sc, th, SPHSTAB__MODE_FULL, &md) != SPHSTAB_OK ||
      sphstab_cell_eval(sc, th, SPHSTAB_CELL_VERDICT, &cell) != SPHSTAB_OK)
    return 0;
  osol_seff(o, thl, (long double)p->shear_modulus, p->deviatoric_prestress, S, R);
  *err = 0.0;
  for (a = 0; a < d; a++) {
    double row = 0.0;
    for (b = 0; b < d; b++)
      row += fabs((double)((long double)Sd[a * d + b] - S[a * d + b]));
    *err = fmax(*err, row);
  }
  ond_symeig(d, S, ev, Q);
  /* ond_symeig's order: sort ascending. */
  for (a = 0; a < d; a++)
    for (b = a + 1; b < d; b++)
      if (ev[b] < ev[a]) {
        long double x = ev[a];
        ev[a] = ev[b];
        ev[b] = x;
      }
  *tol = ldexp(md.tol, SPHSTAB__E_S(sc));
  *verdict = (int)cell.scene_verdict;
  *nonzero = 1;
  for (a = 0; a < d; a++)
    if (md.m[a] == 0.0)
      *nonzero = 0;
  return 1;
}

static const corner corners[] = {
    {SPHSTAB_LATTICE_SQUARE, 2, {3.141592653589793, 3.141592653589793, 0}, {1e-7, 1e-8}, 0.05},
    {SPHSTAB_LATTICE_HEXAGONAL, 2, {4.1887902047863905, 0, 0}, {1e-4, 1e-6}, 0.05},
    {SPHSTAB_LATTICE_BCC,
     3,
     {2.7206990463513265, 2.7206990463513265, 2.7206990463513265},
     {1e-4, 1e-6},
     0.05},
    {SPHSTAB_LATTICE_FCC, 3, {4.442882938158366, 2.221441469079183, 0}, {1e-4, 1e-6}, 0.05},
};
static const double dirs[2][3] = {{1.0, 0.3, 0.2}, {-0.4, 1.0, 0.7}};

static void test_decaying(void)
{
  size_t i;
  int j, k, a;
  test_begin("near a zone corner (square, hexagonal, BCC, FCC; zero stress, viscous): modes "
             "that decay are STABLE, S_eff within tol of the oracle");
  for (i = 0; i < sizeof corners / sizeof corners[0]; i++) {
    sphstab_params p;
    ond_scene o;
    sphstab_scene *sc = scene(&corners[i], 0.0, &p, &o);
    if (sc == NULL)
      continue;
    for (j = 0; j < 2; j++)
      for (k = 0; k < 2; k++) {
        double th[3] = {0, 0, 0}, err, tol;
        long double ev[3];
        int v, nz;
        for (a = 0; a < p.dim; a++)
          th[a] = corners[i].K[a] + corners[i].off[j] * dirs[k][a];
        if (!mode(sc, &p, &o, th, &err, &tol, ev, &v, &nz)) {
          check_true(0, "lattice %d: the mode", (int)corners[i].l);
          continue;
        }
        if (getenv("SOLID_TOL_PRINT") != NULL)
          printf("  lattice %d off %g dir %d: mu_max %.3Le err %.3e tol %.3e verdict %d\n",
                 (int)corners[i].l, corners[i].off[j], k, ev[p.dim - 1], err, tol, v);
        check_abs(err, 0.0, ERR_IN_TOL * tol, "lattice %d off %g dir %d: |S - S_oracle| <= tol",
                  (int)corners[i].l, corners[i].off[j], k);
        check_true(ev[p.dim - 1] < -MARGIN * (long double)tol,
                   "lattice %d off %g dir %d: the oracle's mu_max %.3Le below -%g tol (%.3e)",
                   (int)corners[i].l, corners[i].off[j], k, ev[p.dim - 1], MARGIN, tol);
        check_int(v, SPHSTAB_STABLE, "lattice %d off %g dir %d: verdict STABLE", (int)corners[i].l,
                  corners[i].off[j], k);
        check_true(nz, "lattice %d off %g dir %d: no modal value cleaned to 0", (int)corners[i].l,
                   corners[i].off[j], k);
      }
    ond_free(&o);
    sphstab_scene_free(sc);
  }
  test_end();
}

static void test_neutral(void)
{
  size_t i;
  int z, a;
  test_begin("at the zone corner itself (zero stress; uniaxial stress: m F0 T rank one): the "
             "eigenvalues that vanish there are within tol (oracle) and the verdict is MARGINAL");
  for (i = 0; i < sizeof corners / sizeof corners[0]; i++)
    for (z = 0; z < 2; z++) {
      sphstab_params p;
      ond_scene o;
      sphstab_scene *sc = scene(&corners[i], z ? corners[i].load : 0.0, &p, &o);
      double th[3] = {0, 0, 0}, err, tol;
      long double ev[3];
      int v, nz, nzero = z ? p.dim - 1 : p.dim;
      if (sc == NULL)
        continue;
      for (a = 0; a < p.dim; a++)
        th[a] = corners[i].K[a];
      if (!mode(sc, &p, &o, th, &err, &tol, ev, &v, &nz)) {
        check_true(0, "lattice %d: the mode", (int)corners[i].l);
      } else {
        if (getenv("SOLID_TOL_PRINT") != NULL)
          printf("  lattice %d load %d: mu %.3Le .. %.3Le err %.3e tol %.3e verdict %d\n",
                 (int)corners[i].l, z, ev[0], ev[p.dim - 1], err, tol, v);
        check_abs(err, 0.0, ERR_IN_TOL * tol, "lattice %d load %d: |S - S_oracle| <= tol",
                  (int)corners[i].l, z);
        /* The zeros are the largest eigenvalues (the uniaxial one is
         * negative); each within tol. */
        for (a = p.dim - nzero; a < p.dim; a++)
          check_abs((double)ev[a], 0.0, tol, "lattice %d load %d: oracle's mu_%d within tol",
                    (int)corners[i].l, z, a);
        if (z)
          check_true(ev[0] < -MARGIN * (long double)tol,
                     "lattice %d: the uniaxial eigenvalue %.3Le negative", (int)corners[i].l,
                     ev[0]);
        check_int(v, SPHSTAB_MARGINAL, "lattice %d load %d: verdict MARGINAL", (int)corners[i].l,
                  z);
      }
      ond_free(&o);
      sphstab_scene_free(sc);
    }
  test_end();
}

int main(int argc, char **argv)
{
  (void)check_tier(argc, argv);
  test_decaying();
  test_neutral();
  return check_summary();
}
