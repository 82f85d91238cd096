/* test_phases.c: the factorised phases of the neighbour table (lib/analysis/phases.c) against sin and cos of k.x_j in long double, to the error bound of phases.h, on every lattice up to the plan's cap of h/dx. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "oracle_nd.h"
#include "analysis/phases.h" /* white-box: the phases and their bound */
#include "analysis/source.h" /* white-box: a mode's round-off bound */
#include "core/cpu.h"        /* white-box: the vector paths */
#include "kernel/lattice.h"  /* white-box: the primitive vectors the plan uses */
#include "plan/scene.h"      /* white-box: sphstab__scene_alloc_generic (the chain's table) */
#include "sphstab.h"

/*
 * For every lattice (the chain's neighbour table too, factored and, past
 * 1023 neighbours a side, not), h/dx from 1 to the plan's cap (kappa h / dx
 * = 64 in 2D, 12 in 3D; the cubic kernel, kappa = 2), at
 *   - random k in the box that holds the first zone,
 *   - random directions at |k| dx = 10^-12 .. pi (log-uniform) and the
 *     decades 1e-12, 1e-10, 1e-8 themselves,
 *   - the criterion's zone-boundary modes K (2K in the reciprocal lattice:
 *     sin k.x_j vanishes there for every j),
 *   - k perpendicular to a table vector x_j (k.x_j = 0 exactly), and
 *   - a few large k (|k| dx ~ 50: any finite theta is accepted),
 * every entry's vers_j = 2 (1 - cos k.x_j) and sn_j = 2 sin k.x_j from
 * sphstab__phases (the operations the sums inline) is held against
 * 4 sin^2(k.x_j / 2) and 2 sin(k.x_j) in long double, with x_ja = n_ja
 * step_a from the plan's integer n and the lattice table's grid steps (the
 * double data the plan uses; n is checked against the table's offsets),
 * to the bound phases.h derives:
 *
 *   |sn - sn*|     <= u (E_SN P + |sn*|) + E_2 (u P)^2,
 *   |vers - vers*| <= u (E_VP P |sn*| + E_VR vers*) + E_2 (u P)^2,
 *
 * u = DBL_EPSILON / 2, P = sum_a |n_a| |theta_a step_a|, with the
 * constants computed here from their derivation (and the library's, which
 * the round-off rule uses, checked to be at least these).  The first
 * shell's phi, the verdict's normalisation, is held to the same bound.
 *
 * That the check can fail: the same comparison rejects the two ways the
 * phases must not be formed, 1 - cos k.x_j from the full-angle cosines
 * (it cancels as k -> 0) and the n-th power of e^{i phi_m / 2} by repeated
 * multiplication (n eps).  And end to end: sphstab_rs_k's S at
 * |k| dx = 1e-8 and 1e-10 equals the long-double oracle's (oracle_nd.h,
 * its own lattice and sums) to LW_TOL of its norm, as at ordinary k.
 */

#define NBOX 16
#define NLOG 16
#define NPERP 6
#define NBIG 3
#define LW_TOL 1e-12

typedef struct {
  const char *name;
  sphstab_lattice l;
  int dim;
  double box[3]; /* half-widths of a box holding the zone, / pi */
  double cap;    /* the largest h/dx of the cubic kernel: kappa h / dx at the plan's cap */
} lattice;

static const lattice lattices[] = {
    {"chain", SPHSTAB_LATTICE_CHAIN, 1, {1, 0, 0}, 600.0},
    {"square", SPHSTAB_LATTICE_SQUARE, 2, {1, 1, 0}, 32.0},
    {"hexagonal", SPHSTAB_LATTICE_HEXAGONAL, 2, {4.0 / 3.0, 1.1547005383792515, 0}, 32.0},
    {"cubic", SPHSTAB_LATTICE_CUBIC, 3, {1, 1, 1}, 6.0},
    {"bcc",
     SPHSTAB_LATTICE_BCC,
     3,
     {1.7320508075688772, 1.7320508075688772, 1.7320508075688772},
     6.0},
    {"fcc",
     SPHSTAB_LATTICE_FCC,
     3,
     {1.4142135623730951, 1.4142135623730951, 1.4142135623730951},
     6.0},
};
#define NLATTICE (sizeof lattices / sizeof lattices[0])

static double uniform(unsigned long long *s)
{
  *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

/* The bound's constants from their derivation (phases.h): K_d, K'_d the
 * monomial sums of the product, 4d - 2 its roundings, 2 the phase's. */
typedef struct {
  double esn, evp, evr, e2;
} bound;

static bound derive(int d)
{
  double K = d == 3 ? sqrt(2.0) : 1.0, Kp = d == 3 ? 4.0 / 3.0 : 1.0, g = 4.0 * d - 2.0;
  bound b;
  b.esn = 4.0 + 2.0 * (K + Kp) * g;
  b.evp = 2.0 + 2.0 * Kp * g;
  b.evr = (8.0 / 3.0) * K * g + 1.0;
  b.e2 = (2.0 + Kp * g) * (2.0 + Kp * g);
  return b;
}

/* The worst ratios of error to bound, over the checks of one kind. */
typedef struct {
  double sn, vers, phi;
  long n;
} worst;

/* The phases of every entry of sc at theta, each against the long-double
 * reference: each ratio error / bound into w (and a failing check named).
 * mode: 0 the library's phases; 1 and 2 the negative controls (1 - cos
 * from the full-angle cosines, powers by repeated multiplication). */
static void check_at(const sphstab_scene *sc, const lattice *L, const double *theta, int mode,
                     const bound *b, worst *w, const char *what)
{
  const sphstab__ndplan *nd = sc->nd;
  const sphstab__lattice *lat = sphstab__lattice_get(L->l);
  static double vers[SPHSTAB__ND_MAX_NB], sn[SPHSTAB__ND_MAX_NB];
  sphstab__factors f;
  double u = 0.5 * DBL_EPSILON, A[3] = {0, 0, 0};
  long double phi_ref = 0.0L, phi_tol = 0.0L;
  size_t j;
  int d = L->dim, m, a;
  for (a = 0; a < d; a++)
    A[a] = fabs(theta[a] * lat->step[a]);
  sphstab__phase_factors(nd, theta, &f);
  sphstab__phases(nd, &f, 0, nd->nnb, vers, sn);
  if (mode == 0 && d == 3 && nd->factored) {
    /* The pair table: phase_product of its two factors, bit for bit
     * (signed zeros included), however phase_factors forms it. */
    int n0 = nd->nmax[0], n1 = nd->nmax[1], i, k, same = 1;
    for (i = -n0; i <= n0; i++)
      for (k = -n1; k <= n1; k++) {
        const double *zp = f.z[nd->zpair + (n0 + i) * (2 * n1 + 1) + n1 + k];
        double ps, pc;
        sphstab__phase_product(f.z[nd->zbase[0] + n0 + i], f.z[nd->zbase[1] + n1 + k], &ps, &pc);
        same &= memcmp(&ps, &zp[0], sizeof ps) == 0 && memcmp(&pc, &zp[1], sizeof pc) == 0;
      }
    check_true(same, "%s: the pair factors are phase_product's", what);
  }
  for (j = 0; j < nd->nnb; j++) {
    const int *n = nd->nb[j].n;
    long double ph = 0.0L, P = 0.0L, vref, sref, tv, ts, ev, es;
    double v = vers[j], s = sn[j];
    for (a = 0; a < d; a++) {
      ph += (long double)theta[a] * ((long double)n[a] * (long double)lat->step[a]);
      P += fabsl((long double)n[a]) * (long double)A[a];
    }
    vref = 4.0L * sinl(ph / 2) * sinl(ph / 2);
    sref = 2.0L * sinl(ph);
    if (mode == 1) {
      /* 2 (1 - cos) from the full-angle factors (cos, sin)(n phi_m). */
      double c = 1.0, sa = 0.0;
      for (m = 0; m < d; m++) {
        double x = (double)n[m] * f.phi[m], cm = cos(x), sm = sin(x), t = sa * cm + c * sm;
        c = c * cm - sa * sm;
        sa = t;
      }
      v = 2.0 - 2.0 * c;
      s = 2.0 * sa;
    } else if (mode == 2) {
      /* e^{i n_m phi_m / 2} as |n_m| - 1 products of e^{i phi_m / 2}. */
      double hs = 0.0, hc = 1.0;
      for (m = 0; m < d; m++) {
        double s1 = sin(0.5 * f.phi[m]), c1 = cos(0.5 * f.phi[m]), ps = 0.0, pc = 1.0, t;
        int k, nn = abs(n[m]);
        for (k = 0; k < nn; k++) {
          t = ps * c1 + pc * s1;
          pc = pc * c1 - ps * s1;
          ps = t;
        }
        if (n[m] < 0)
          ps = -ps;
        t = hs * pc + hc * ps;
        hc = hc * pc - hs * ps;
        hs = t;
      }
      v = 4.0 * hs * hs;
      s = 4.0 * hs * hc;
    }
    ts = u * (b->esn * P + fabsl(sref)) + b->e2 * (u * P) * (u * P) + LDBL_MIN;
    tv = u * (b->evp * P * fabsl(sref) + b->evr * vref) + b->e2 * (u * P) * (u * P) + LDBL_MIN;
    es = fabsl((long double)s - sref);
    ev = fabsl((long double)v - vref);
    if ((double)(es / ts) > w->sn)
      w->sn = (double)(es / ts);
    if ((double)(ev / tv) > w->vers)
      w->vers = (double)(ev / tv);
    w->n++;
    if (mode == 0) {
      check_abs(s, (double)sref, (double)ts, "%s: 2 sin k.x_j, entry %zu", what, j);
      check_abs(v, (double)vref, (double)tv, "%s: 2 (1 - cos k.x_j), entry %zu", what, j);
    }
  }
  if (mode != 0)
    return;
  /* phi = the mean of vers / 2 over the first shell. */
  for (j = 0; j < nd->nfirst; j++) {
    const int *n = nd->firstn[j];
    long double ph = 0.0L, P = 0.0L, sref, vref;
    for (a = 0; a < d; a++) {
      ph += (long double)theta[a] * ((long double)n[a] * (long double)lat->step[a]);
      P += fabsl((long double)n[a]) * (long double)A[a];
    }
    vref = 4.0L * sinl(ph / 2) * sinl(ph / 2);
    sref = 2.0L * sinl(ph);
    phi_ref += vref / 2;
    phi_tol += (u * (b->evp * P * fabsl(sref) + b->evr * vref) + b->e2 * (u * P) * (u * P)) / 2 +
               u * vref / 2; /* and the mean's own rounding */
  }
  if (nd->nfirst > 0) {
    long double nf = (long double)nd->nfirst, e;
    double got = sphstab__phase_first(nd, &f);
    phi_ref /= nf;
    phi_tol = phi_tol / nf + 2.0L * u * (long double)nd->nfirst * phi_ref + LDBL_MIN;
    e = fabsl((long double)got - phi_ref);
    if ((double)(e / phi_tol) > w->phi)
      w->phi = (double)(e / phi_tol);
    check_abs(got, (double)phi_ref, (double)phi_tol, "%s: phi", what);
  }
}

static sphstab_scene *scene_of(const lattice *L, double eta)
{
  sphstab_params p;
  sphstab_scene *sc;
  int st;
  sphstab_params_init(&p);
  p.dim = L->dim;
  p.lattice = L->l;
  p.kernel = sphstab_kernel_find("cubic");
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.h = eta;
  sc = L->dim == 1 ? sphstab__scene_alloc_generic(&p, &st) : sphstab_scene_alloc(&p, &st);
  check_true(sc != NULL, "%s h/dx %g: plans (%s)", L->name, eta, sphstab_strerror(st));
  return sc;
}

/* Every kind of wave vector for the scene sc of L (mode as check_at). */
static void sweep(const sphstab_scene *sc, const lattice *L, double eta, int mode, const bound *b,
                  worst *w)
{
  const sphstab__ndplan *nd = sc->nd;
  unsigned long long seed = 2385u + (unsigned long long)(eta * 1000.0);
  double th[3], dir[3];
  char what[160];
  int d = L->dim, i, a;
  size_t c;
  for (i = 0; i < NBOX; i++) {
    for (a = 0; a < d; a++)
      th[a] = M_PI * L->box[a] * (2.0 * uniform(&seed) - 1.0);
    snprintf(what, sizeof what, "%s h/dx %g, zone k %d", L->name, eta, i);
    check_at(sc, L, th, mode, b, w, what);
  }
  for (i = 0; i < NLOG + 3; i++) {
    double r = 0.0, mag = i < NLOG ? pow(10.0, -12.0 + (12.0 + log10(M_PI)) * uniform(&seed))
                                   : pow(10.0, -12.0 + 2.0 * (i - NLOG));
    for (a = 0; a < d; a++) {
      dir[a] = 2.0 * uniform(&seed) - 1.0;
      r += dir[a] * dir[a];
    }
    for (a = 0; a < d; a++)
      th[a] = mag * dir[a] / sqrt(r);
    snprintf(what, sizeof what, "%s h/dx %g, |k| dx %.3g", L->name, eta, mag);
    check_at(sc, L, th, mode, b, w, what);
  }
  for (c = 0; c < nd->nhalf; c++) {
    snprintf(what, sizeof what, "%s h/dx %g, zone-boundary K %zu", L->name, eta, c);
    check_at(sc, L, nd->half[c], mode, b, w, what);
  }
  for (i = 0; i < NPERP && d > 1 && nd->nnb > 0; i++) {
    /* k perpendicular to entry j's x_j: k.x_j = 0, with |k| up to pi. */
    const double *e = nd->nb[(size_t)(uniform(&seed) * (double)nd->nnb)].e;
    double mag = pow(10.0, -8.0 + 8.5 * uniform(&seed)), r = 0.0;
    if (d == 2) {
      dir[0] = -e[1];
      dir[1] = e[0];
    } else {
      double q[3] = {2.0 * uniform(&seed) - 1.0, 2.0 * uniform(&seed) - 1.0,
                     2.0 * uniform(&seed) - 1.0};
      dir[0] = e[1] * q[2] - e[2] * q[1];
      dir[1] = e[2] * q[0] - e[0] * q[2];
      dir[2] = e[0] * q[1] - e[1] * q[0];
    }
    for (a = 0; a < d; a++)
      r += dir[a] * dir[a];
    for (a = 0; a < d; a++)
      th[a] = mag * dir[a] / sqrt(r);
    snprintf(what, sizeof what, "%s h/dx %g, k perpendicular to an entry, |k| dx %.3g", L->name,
             eta, mag);
    check_at(sc, L, th, mode, b, w, what);
  }
  for (i = 0; i < NBIG; i++) {
    for (a = 0; a < d; a++)
      th[a] = 50.0 * (2.0 * uniform(&seed) - 1.0);
    snprintf(what, sizeof what, "%s h/dx %g, large k %d", L->name, eta, i);
    check_at(sc, L, th, mode, b, w, what);
  }
}

static void test_phases(void)
{
  size_t il;
  worst all = {0, 0, 0, 0};
  int lattices_factored = 1, unfactored_seen = 0;
  test_begin("factorised phases = sin, cos of k.x_j in long double to phases.h's bound: every "
             "lattice, h/dx to the cap, zone, |k| dx 1e-12 to pi, zone boundary, k perpendicular "
             "to x_j, large k");
  for (il = 0; il < NLATTICE; il++) {
    const lattice *L = &lattices[il];
    double etas[6] = {1.0, 1.3, 2.0, 3.7, 0.5 * L->cap, L->cap};
    bound b = derive(L->dim);
    worst w = {0, 0, 0, 0};
    int ie;
    check_true(SPHSTAB__PHASE_ESN(L->dim) >= b.esn && SPHSTAB__PHASE_EVP(L->dim) >= b.evp &&
                   SPHSTAB__PHASE_EVR(L->dim) >= b.evr && SPHSTAB__PHASE_E2(L->dim) >= b.e2,
               "%s: the library's constants cover the derived bound", L->name);
    for (ie = 0; ie < 6; ie++) {
      sphstab_scene *sc = scene_of(L, etas[ie]);
      size_t j;
      if (sc == NULL)
        continue;
      if (L->dim > 1 && !sc->nd->factored)
        lattices_factored = 0;
      if (!sc->nd->factored)
        unfactored_seen = 1;
      /* The plan's grid coordinates n against its offsets: x_ja = n_a step_a. */
      for (j = 0; j < sc->nd->nnb; j++) {
        const sphstab__lattice *lat = sphstab__lattice_get(L->l);
        int a;
        for (a = 0; a < L->dim; a++) {
          double x = (double)sc->nd->nb[j].n[a] * lat->step[a];
          /* (A wrong coordinate is a step, >= 1/2, off; x_ja is rounded.) */
          check_abs(x, sc->nd->nb[j].e[a], 1e-12 * (fabs(x) + 1.0), "%s h/dx %g: entry %zu's n",
                    L->name, etas[ie], j);
        }
      }
      sweep(sc, L, etas[ie], 0, &b, &w);
      sphstab_scene_free(sc);
    }
    printf("  %s: %ld entries checked, worst error / bound: 2 sin %.3g, 2 (1 - cos) %.3g, phi "
           "%.3g\n",
           L->name, w.n, w.sn, w.vers, w.phi);
    all.sn = fmax(all.sn, w.sn);
    all.vers = fmax(all.vers, w.vers);
    all.phi = fmax(all.phi, w.phi);
  }
  check_true(lattices_factored, "every 2D and 3D table up to the cap is factored");
  check_true(unfactored_seen, "the chain past 1023 neighbours a side takes the unfactored path");
  test_end();
}

/* The negative controls: the same comparison, at the same points, must
 * reject 1 - cos from full-angle cosines and powers by repeated
 * multiplication somewhere. */
static void test_controls(void)
{
  worst w1 = {0, 0, 0, 0}, w2 = {0, 0, 0, 0};
  size_t il;
  test_begin("the phases' check rejects 1 - cos k.x_j from full-angle cosines and powers of "
             "e^{i phi / 2} by repeated multiplication");
  for (il = 0; il < NLATTICE; il++) {
    const lattice *L = &lattices[il];
    bound b = derive(L->dim);
    sphstab_scene *sc = scene_of(L, L->cap);
    if (sc == NULL)
      continue;
    sweep(sc, L, L->cap, 1, &b, &w1);
    sweep(sc, L, L->cap, 2, &b, &w2);
    sphstab_scene_free(sc);
  }
  printf("  worst error / bound: full-angle cosines %.3g (1 - cos), repeated multiplication "
         "%.3g (2 sin), %.3g (1 - cos)\n",
         w1.vers, w2.sn, w2.vers);
  check_true(w1.vers > 1.0, "the full-angle 1 - cos exceeds the bound");
  check_true(w2.sn > 1.0 || w2.vers > 1.0, "the repeated powers exceed the bound");
  test_end();
}

/* End to end: S at long wave against the oracle, relative to its norm. */
static void test_long_wave(void)
{
  static const double mags[] = {1e-8, 1e-10};
  size_t il, im;
  test_begin("sphstab_rs_k's S at |k| dx 1e-8 and 1e-10 = long-double oracle to 1e-12 of its "
             "norm, every 2D/3D lattice, h/dx 1.3 and 3");
  for (il = 1; il < NLATTICE; il++) {
    const lattice *L = &lattices[il];
    static const double etas[] = {1.3, 3.0};
    size_t ie;
    for (ie = 0; ie < 2; ie++)
      for (im = 0; im < 2; im++) {
        sphstab_params p;
        sphstab_scene *sc;
        ond_scene o;
        double th[3] = {0.71 * mags[im], -0.52 * mags[im], 0.47 * mags[im]}, r[9], s[9];
        long double lth[3], R[9], S[9], tt[3], nrm = 0.0L;
        int st, a, d = L->dim;
        sphstab_params_init(&p);
        p.dim = d;
        p.lattice = L->l;
        p.kernel = sphstab_kernel_find("cubic");
        p.density = SPHSTAB_DENSITY_SUMMATION;
        p.h = etas[ie];
        p.rho0 = 1.0237;
        p.alpha = 0.5;
        p.epsilon = 0.01;
        sc = sphstab_scene_alloc(&p, &st);
        if (sc == NULL || !ond_init(&o, &p, OND_NLAT)) {
          check_true(0, "%s: plans", L->name);
          sphstab_scene_free(sc);
          continue;
        }
        for (a = 0; a < 3; a++)
          lth[a] = th[a];
        ond_rs(&o, lth, R, S, tt);
        check_int(sphstab_rs_k(sc, th, r, s), SPHSTAB_OK, "%s: rs_k", L->name);
        for (a = 0; a < d * d; a++)
          nrm += S[a] * S[a];
        nrm = sqrtl(nrm);
        for (a = 0; a < d * d; a++)
          check_abs(s[a], (double)S[a], LW_TOL * (double)nrm, "%s h/dx %g |k| dx %g: S[%d]",
                    L->name, etas[ie], mags[im], a);
        ond_free(&o);
        sphstab_scene_free(sc);
      }
  }
  test_end();
}

/* The table sums' vector paths (core/cpu.h) give the same bits: S, R and
 * the verdict's bound at random k, with viscosity and with artificial
 * stress, on every 2D/3D lattice (a path this CPU lacks is named as
 * skipped). */
static void test_lanes(void)
{
  size_t il;
  int lanes, skipped = 0;
  test_begin("the neighbour table's sums: every vector path gives the portable path's bits "
             "(S, R and the round-off bound; viscosity, artificial stress)");
  for (lanes = SPHSTAB__LANES_PORTABLE + 1; lanes < SPHSTAB__LANES_COUNT; lanes++)
    for (il = 1; il < NLATTICE; il++) {
      const lattice *L = &lattices[il];
      unsigned long long seed = 77;
      int as, i;
      for (as = 0; as < 2; as++) {
        sphstab_params p;
        sphstab_scene *a, *b;
        int st;
        sphstab_params_init(&p);
        p.dim = L->dim;
        p.lattice = L->l;
        p.h = 1.7;
        p.alpha = 0.5;
        p.epsilon = 0.01;
        p.density = SPHSTAB_DENSITY_SUMMATION;
        if (as)
          p.as_epsilon = 0.2;
        a = sphstab_scene_alloc(&p, &st);
        b = sphstab_scene_alloc(&p, &st);
        if (a == NULL || b == NULL || sphstab__scene_set_lanes(a, SPHSTAB__LANES_PORTABLE) != 0) {
          check_true(0, "%s: plans", L->name);
        } else if (sphstab__scene_set_lanes(b, lanes) == SPHSTAB_ENOTSUP) {
          skipped = 1;
        } else {
          for (i = 0; i < 16; i++) {
            double th[3], ra[9], sa[9], rb[9], sb[9];
            sphstab__mode ma, mb;
            int k;
            for (k = 0; k < 3; k++)
              th[k] = 3.0 * (2.0 * uniform(&seed) - 1.0);
            sphstab_rs_k(a, th, ra, sa);
            sphstab_rs_k(b, th, rb, sb);
            sphstab__mode_theta(a, th, &ma);
            sphstab__mode_theta(b, th, &mb);
            check_true(memcmp(ra, rb, (size_t)(L->dim * L->dim) * sizeof *ra) == 0 &&
                           memcmp(sa, sb, (size_t)(L->dim * L->dim) * sizeof *sa) == 0 &&
                           ma.tol == mb.tol,
                       "%s, path %d, AS %d: the same bits at mode %d", L->name, lanes, as, i);
          }
        }
        sphstab_scene_free(a);
        sphstab_scene_free(b);
      }
    }
  if (skipped)
    printf("  (a vector path this CPU lacks was skipped)\n");
  test_end();
}

int main(void)
{
  test_phases();
  test_controls();
  test_long_wave();
  test_lanes();
  return check_summary();
}
