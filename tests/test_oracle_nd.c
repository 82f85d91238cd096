/* test_oracle_nd.c: proves the long-double ND oracle (tests/oracle_nd.h) right: kernels, lattices, symmetries, limits, and the library's trusted 1D results. */
#include <float.h>
#include <stdlib.h>

#include "cases.h"
#include "check.h"
#include "oracle_nd.h"
#include "scenes.h"
#include "sphstab.h"

/*
 * The oracle is the reference of tests/test_nd_analysis.c and test_nd_dehnen_aly.c,
 * which cannot run against the library until its 2D/3D analysis lands.  So
 * it must be right on its own, and this file shows it:
 *   1. its kernels against quadrature (normalisation), finite differences
 *      (f', f'') and the library's kernel table (sphstab_kernel_eval, trusted
 *      and tested in test_kernels.c);
 *   2. its lattices: volume per particle, the known shell sizes, the point
 *      groups mapping every neighbour list onto itself;
 *   3. in 1D, every number against the library's 1D analysis (trusted:
 *      test_analysis.c, test_stress.c check it against tests/oracle.h and
 *      closed forms): density, stress, sound speed, r, s, the amplification
 *      matrices of order 2 and 3, eigenvalues, criterion;
 *   4. in 2D/3D, its own structure: S and R symmetric, even, periodic over
 *      the reciprocal lattice, invariant under the point group; the
 *      continuum limit; the 1D chain embedded in 2D and 3D; the zone-boundary
 *      criterion against the lattice sums at K; the findings of THEORY-ND
 *      section 8 that fix signs and magnitudes.
 * Each tolerance says why it is what it is.  LD_EPS is the long-double
 * epsilon; the oracle computes in long double, the library in double.
 */

#define LD_EPS ((long double)LDBL_EPSILON)
#define NKERN 8

static const sphstab_form forms[4] = {SPHSTAB_FORM_PAPER, SPHSTAB_FORM_ASYMMETRIC,
                                      SPHSTAB_FORM_SYMMETRIC, SPHSTAB_FORM_DIFFERENCE};
static const char *form_names[4] = {"paper", "asym", "sym", "diff"};
static const char *dens_names[3] = {"neighbour", "summation", "continuity"};

/* n-point Gauss-Legendre nodes and weights on [-1, 1], by Newton on P_n
 * from the usual cosine guesses (converges to long-double round-off in a
 * few steps). */
static void gauss_legendre(int n, long double *x, long double *w)
{
  int i, j, it;
  for (i = 0; i < (n + 1) / 2; i++) {
    long double z = cosl(OND_PI * ((long double)i + 0.75L) / ((long double)n + 0.5L)), z1, pp = 1;
    for (it = 0; it < 100; it++) {
      long double p1 = 1, p2 = 0, p3;
      for (j = 1; j <= n; j++) {
        p3 = p2;
        p2 = p1;
        p1 = ((2 * (long double)j - 1) * z * p2 - ((long double)j - 1) * p3) / (long double)j;
      }
      pp = (long double)n * (z * p1 - p2) / (z * z - 1);
      z1 = z;
      z = z1 - p1 / pp;
      if (fabsl(z - z1) <= 4 * LD_EPS)
        break;
    }
    x[i] = -z;
    x[n - 1 - i] = z;
    w[i] = w[n - 1 - i] = 2 / ((1 - z * z) * pp * pp);
  }
}

/* 1. Kernels. */
static void test_kernels(void)
{
  long double gx[10], gw[10];
  int ik, d, i, j;
  gauss_legendre(10, gx, gw);
  test_begin("oracle kernels: int W d^d x = 1 by Gauss-Legendre, every kernel, d = 1, 2, 3");
  for (ik = 0; ik < NKERN; ik++) {
    const ond_kernel *k = &ond_kernels[ik];
    for (d = 1; d <= 3; d++) {
      /* 240 panels of 10 points: the panels end on every knot (multiples of
       * 0.5 for kappa 2, 2.5, 3 divided by 240 end on 0.5 multiples since
       * 240 is divisible by 4, 5 and 6), so the polynomial pieces (degree
       * <= 11 with the q^(d-1) factor, within the 19 of 10 points) are
       * integrated exactly; the Gaussian's panel error is far below 1e-18.
       * Tolerance 1e-16: a few hundred roundings in long double. */
      long double sum = 0, hp = k->kappa / 240, surf = d == 1 ? 2 : d == 2 ? 2 * OND_PI : 4 * OND_PI;
      for (i = 0; i < 240; i++)
        for (j = 0; j < 10; j++) {
          long double q = hp * ((long double)i + 0.5L + 0.5L * gx[j]), f[3];
          ond_f(k, d, q, f);
          sum += 0.5L * hp * gw[j] * f[0] * ond_ipow(q, d - 1);
        }
      sum *= surf * ond_norm(k, d);
      check_abs((double)(sum - 1), 0.0, 1e-16, "%s d = %d: integral - 1", k->name, d);
    }
  }
  test_end();

  test_begin("oracle kernels: f' and f'' against central differences of f and f'");
  for (ik = 0; ik < NKERN; ik++) {
    const ond_kernel *k = &ond_kernels[ik];
    for (d = 1; d <= 3; d += 2) {
      /* Points away from the knots (multiples of 0.5): step 1e-5, so the
       * truncation error is f''' h^2/6 ~ 1e-10 |f'''| and the rounding
       * 1e-19/1e-5 = 1e-14; tolerance 1e-8 of max |f'| or |f''| (~1). */
      static const long double qs[] = {0.1234L, 0.377L, 0.8123L, 1.2789L, 1.71L, 2.2345L, 2.87L};
      for (i = 0; i < 7; i++) {
        long double q = qs[i], e = 1e-5L, fp[3], fm[3], f[3];
        if (q + e >= k->kappa)
          continue;
        ond_f(k, d, q, f);
        ond_f(k, d, q + e, fp);
        ond_f(k, d, q - e, fm);
        check_abs((double)((fp[0] - fm[0]) / (2 * e)), (double)f[1], 1e-8, "%s d %d f' at %Lg",
                  k->name, d, q);
        check_abs((double)((fp[1] - fm[1]) / (2 * e)), (double)f[2], 1e-8, "%s d %d f'' at %Lg",
                  k->name, d, q);
      }
    }
  }
  test_end();

  test_begin("oracle kernels: W, W', W'', C_d equal the library's table (sphstab_kernel_eval)");
  for (ik = 0; ik < NKERN; ik++) {
    const ond_kernel *k = &ond_kernels[ik];
    const sphstab_kernel *lk = sphstab_kernel_find(k->name);
    sphstab_kernel_info info;
    check_true(lk != NULL, "library has %s", k->name);
    if (lk == NULL)
      continue;
    sphstab_kernel_get_info(lk, &info);
    check_rel(sphstab_kernel_support(lk), (double)k->kappa, 0, "%s kappa", k->name);
    check_true(ond_kernel_of(lk) == k, "ond_kernel_of(%s)", k->name);
    for (d = 1; d <= 3; d++) {
      /* C_d: the library's are double roundings of the same expressions
       * (the Gaussian's evaluated in double): 2 eps. */
      check_rel(info.norm[d - 1], (double)ond_norm(k, d), 2 * DBL_EPSILON, "%s C_%d", k->name, d);
      for (i = 0; i <= 40; i++) {
        double hdbl = 0.917, u = hdbl * (double)k->kappa * i / 40.5, w[3], wmax = 0;
        long double h = (long double)hdbl, f[3], hd = ond_ipow(h, d), want[3];
        int c;
        sphstab_kernel_eval(lk, d, u, hdbl, &w[0], &w[1], &w[2]);
        ond_f(k, d, (long double)u / h, f);
        want[0] = ond_norm(k, d) * f[0] / hd;
        want[1] = ond_norm(k, d) * f[1] / (hd * h);
        want[2] = ond_norm(k, d) * f[2] / (hd * h * h);
        /* A few ulp of the largest value on the support (lib/kernel/kernel.c's
         * stated accuracy): 64 eps of the W'' scale C_d / h^(d+2) times 10
         * covers max |f| <= 1, |f'| <= 2, |f''| <= 15 of these kernels. */
        wmax = 10 * (double)(ond_norm(k, d) / (hd * h * h) + ond_norm(k, d) / hd);
        for (c = 0; c < 3; c++)
          check_abs(w[c], (double)want[c], 64 * DBL_EPSILON * wmax, "%s d %d u %g deriv %d",
                    k->name, d, u, c);
      }
    }
  }
  test_end();
}

/* Shell sizes by 6 r^2/dx^2 (integers): the known coordination shells. */
static void test_lattices(void)
{
  static const struct {
    ond_lattice_id id;
    int ns, g6[5], count[5];
  } shells[] = {
      {OND_CHAIN, 3, {6, 24, 54}, {2, 2, 2}},
      {OND_SQUARE, 4, {6, 12, 24, 30}, {4, 4, 4, 8}},
      {OND_HEX, 5, {6, 18, 24, 42, 54}, {6, 6, 6, 12, 6}},
      {OND_SC, 4, {6, 12, 18, 24}, {6, 12, 8, 6}},
      {OND_BCC, 5, {6, 8, 16, 22, 24}, {8, 6, 12, 24, 8}},
      {OND_FCC, 5, {6, 12, 18, 24, 30}, {12, 6, 24, 12, 24}},
  };
  size_t i;
  int id;
  test_begin("oracle lattices: V_cell = |det a|, z, and the first coordination shells");
  for (i = 0; i < sizeof shells / sizeof shells[0]; i++) {
    const ond_lattice *L = &ond_lattices[shells[i].id];
    long double inv[3][3], det = ond_inverse3(L->a, L->dim, inv);
    sphstab_params p;
    ond_scene o;
    int s, j, a, b;
    check_rel((double)fabsl(det), (double)L->vcell, 4 * DBL_EPSILON, "%s V_cell", L->name);
    /* the Gram table against the vectors */
    for (a = 0; a < L->dim; a++)
      for (b = 0; b < L->dim; b++) {
        long double g = 0;
        int c;
        for (c = 0; c < L->dim; c++)
          g += L->a[a][c] * L->a[b][c];
        check_abs((double)(6 * g), L->gram6[a][b], 1e-15, "%s gram %d %d", L->name, a, b);
      }
    sphstab_params_init(&p);
    p.h = 1.6; /* cubic support 3.2 dx: r^2 <= 10.24, past the 5th shell */
    if (!ond_init(&o, &p, shells[i].id)) {
      check_true(0, "ond_init %s", L->name);
      continue;
    }
    for (s = 0; s < shells[i].ns; s++) {
      int cnt = 0;
      for (j = 0; j < o.n; j++) {
        int g6 = 0, c, e;
        for (c = 0; c < 3; c++)
          for (e = 0; e < 3; e++)
            g6 += o.nb[j].m[c] * L->gram6[c][e] * o.nb[j].m[e];
        if (g6 == shells[i].g6[s])
          cnt++;
      }
      check_int(cnt, shells[i].count[s], "%s shell 6 r^2 = %d", L->name, shells[i].g6[s]);
    }
    check_int(shells[i].count[0], L->z, "%s z", L->name);
    ond_free(&o);
  }
  test_end();

  test_begin("oracle lattices: the point group maps each neighbour list onto itself");
  for (id = 0; id < OND_NLAT; id++) {
    const ond_lattice *L = &ond_lattices[id];
    long double g[OND_MAXG][3][3];
    int ng = ond_point_group(L, g), ig, j, l, a, b;
    sphstab_params p;
    ond_scene o;
    static const int want[OND_NLAT] = {2, 8, 12, 48, 48, 48, 4, 16};
    check_int(ng, want[id], "%s group order", L->name);
    sphstab_params_init(&p);
    p.h = 1.37;
    if (!ond_init(&o, &p, (ond_lattice_id)id))
      continue;
    for (ig = 0; ig < ng; ig++) {
      int bad = 0;
      /* orthogonal */
      for (a = 0; a < L->dim; a++)
        for (b = 0; b < L->dim; b++) {
          long double s = 0;
          for (l = 0; l < L->dim; l++)
            s += g[ig][a][l] * g[ig][b][l];
          if (fabsl(s - (a == b ? 1 : 0)) > 16 * LD_EPS)
            bad++;
        }
      for (j = 0; j < o.n; j++) {
        long double y[3] = {0, 0, 0};
        int found = 0;
        for (a = 0; a < L->dim; a++)
          for (b = 0; b < L->dim; b++)
            y[a] += g[ig][a][b] * o.nb[j].x[b];
        for (l = 0; l < o.n && !found; l++) {
          long double dd = 0;
          for (a = 0; a < L->dim; a++)
            dd += fabsl(y[a] - o.nb[l].x[a]);
          found = dd < 1e-15L && o.nb[l].w == o.nb[j].w;
        }
        if (!found)
          bad++;
      }
      check_int(bad, 0, "%s element %d", L->name, ig);
    }
    ond_free(&o);
  }
  test_end();
}

/* A bound on the library's rounding error in 1D s(theta) = m F0 T +
 * m q t g: 64 (n + 4) eps of the kernel term's magnitudes
 * (|W''_j| + |W'_j|/r_j)(1 - cos j theta), plus the stress term's
 * error |m q| (|t| dg + |g| dt + dt dg) + 4 eps |m q t g|, where each
 * sin(j theta) carries an absolute error of 4 j theta eps in double (so at
 * theta = pi, where t and g vanish in exact arithmetic, what is left is the
 * product of those errors), dt = sum |W'_j| (4 j theta + 4 (n + 4)) eps and
 * dg = m dt (summation) or (rho^2/m) 4 eps (neighbour). */
static long double s_tol(const ond_scene *o, long double th)
{
  long double Tabs = 0, dt = 0, t = 0, g, dg, e = (long double)DBL_EPSILON;
  int j;
  for (j = 0; j < o->n; j++) {
    long double ph = th * o->nb[j].x[0], s2 = sinl(ph / 2);
    Tabs += (fabsl(o->nb[j].w2) + fabsl(o->nb[j].w1) / o->nb[j].r) * 2 * s2 * s2;
    long double xh = o->nb[j].x[0] > 0 ? 1.0L : -1.0L; /* t = sum sin(k x_j) W'_j xhat_j */
    t += o->nb[j].w1 * sinl(ph) * xh;
    dt += fabsl(o->nb[j].w1) * (4 * fabsl(ph) + 4 * (long double)(o->n + 4)) * e;
  }
  if (o->density == SPHSTAB_DENSITY_NEIGHBOUR) {
    g = o->rho * o->rho / o->m * sinl(th);
    dg = o->rho * o->rho / o->m * 4 * e;
  } else {
    g = o->m * t;
    dg = o->m * dt;
  }
  return 64 * (long double)(o->n + 4) * e * fabsl(o->m * o->F0) * Tabs +
         fabsl(o->m * o->q) * (fabsl(t) * dg + fabsl(g) * dt + dt * dg + 4 * e * fabsl(t * g));
}

/* 3. The 1D chain against the library, every kernel, form, density. */
static void test_1d_library(void)
{
  static const double hs[] = {1.3, 1.618, 2.05, 1.0}; /* 1.0: shells on the edge (quadratic, Gaussian) */
  static const double strains[] = {-0.0371, 0.0213};
  static const double thetas[] = {0.0123, 0.4127, 1.9, 2.71, 3.14159265358979323846};
  int ik, f, d, ih, is, it;
  long double worst_s = 0;
  test_begin("oracle 1D = library 1D: rho, T, c, r, s, A (2x2, 3x3), eigenvalues, criterion");
  for (ik = 0; ik < NKERN; ik++)
    for (f = 0; f < 4; f++)
      for (d = 0; d < 3; d++)
        for (ih = 0; ih < 4; ih++)
          for (is = 0; is < 2; is++) {
            const sphstab_kernel *lk = sphstab_kernel_get((size_t)ik);
            sphstab_params p = tc_params(1, SPHSTAB_LATTICE_CHAIN, lk, hs[ih], strains[is], 0.31,
                                         forms[f], (sphstab_density)d);
            sphstab_scene *sc;
            ond_scene o;
            double crit;
            long double ocrit, cscale = 0;
            int j;
            if (ih == 3) /* exactly on the edge: dx = h = 1 makes kappa h/dx exact */
              p.dx = 1.0, p.h = 1.0;
            sc = scene_or_exit(&p);
            if (!ond_init(&o, &p, OND_CHAIN)) {
              check_true(0, "ond_init");
              sphstab_scene_free(sc);
              continue;
            }
            check_int((int)sphstab_scene_shells(sc), o.n / 2, "shells %s h %g", o.k->name,
                      hs[ih]);
            /* rho: n + 2 roundings of positive terms in the library: 2 (n + 4) eps */
            check_rel(sphstab_scene_density(sc), (double)o.rho, 2 * (o.n + 4) * DBL_EPSILON,
                      "rho %s %s", o.k->name, dens_names[d]);
            /* T = -K (1 - rho0/rho) cancels when rho0 is close to rho: its
             * error is K (rho0/rho) times the relative error of rho. */
            check_abs(sphstab_scene_stress(sc), (double)o.sigma,
                      (double)(o.K * 4 * (o.n + 4)) * DBL_EPSILON, "T %s", o.k->name);
            check_rel(sphstab_scene_sound_speed(sc), (double)o.c, 4 * (o.n + 4) * DBL_EPSILON,
                      "c %s", o.k->name);
            for (it = 0; it < 5; it++) {
              long double th[1] = {(long double)thetas[it]}, R[9], S[9], t[3], T[9], V[9], g[3], scale, A[49];
              long double ore[7], oim[7];
              double thd[1] = {thetas[it]}, r, s, a[49], re[7], im[7];
              size_t n, ne, k;
              int on;
              ond_rs(&o, th, R, S, NULL);
              ond_sums(&o, th, t, T, V);
              ond_density_response(&o, th, t, g);
              check_int(sphstab_rs_k(sc, thd, &r, &s), SPHSTAB_OK, "rs_k");
              scale = s_tol(&o, th[0]);
              check_abs(s, (double)S[0], (double)scale,
                        "s %s %s %s h %g theta %g", o.k->name, form_names[f], dens_names[d],
                        hs[ih], thetas[it]);
              if (scale > 0 && fabsl((long double)s - S[0]) / scale > worst_s)
                worst_s = fabsl((long double)s - S[0]) / scale;
              check_abs(r, (double)R[0], 64 * (o.n + 4) * DBL_EPSILON * (double)fabsl(R[0]) + 1e-300,
                        "r %s theta %g", o.k->name, thetas[it]);
              check_int(sphstab_amplification_k(sc, thd, a, &n), SPHSTAB_OK, "amplification_k");
              on = ond_amplification(&o, th, A);
              check_int((int)n, on, "order %s", dens_names[d]);
              /* A's entries are 1 - r dt, dt s, ... of order 1 and dt s:
               * the s and r tolerances carried through dt, plus an ulp of 1. */
              for (k = 0; k < n * n && (int)k < on * on; k++)
                check_abs(a[k], (double)A[k],
                          4 * DBL_EPSILON + (double)scale * p.dt,
                          "A[%zu] %s %s theta %g", k, o.k->name, dens_names[d], thetas[it]);
              check_int(sphstab_eigenvalues_k(sc, thd, re, im, &ne), SPHSTAB_OK, "eigenvalues_k");
              on = ond_eig_commuting(&o, th, ore, oim, NULL);
              check_int((int)ne, on, "number of eigenvalues");
              /* Eigenvalues: 1e-9 absolute.  Away from a double root they
               * agree to ~1e-15; at a double root (theta -> 0, or the
               * real/complex transition) a root moves by sqrt of the
               * coefficient error, ~1e-8 * sqrt(dt^2 ds)...  The 1D library
               * is checked to its bound in test_stress.c; here it is the
               * oracle that is under test, so a loose bound that any wrong
               * matrix entry (an error of order dt^2 s ~ 1e-3) exceeds. */
              for (k = 0; k < ne && (int)k < on; k++) {
                check_abs(re[k], (double)ore[k], 1e-9, "Re lambda %zu %s %s %s theta %g", k,
                          o.k->name, form_names[f], dens_names[d], thetas[it]);
                check_abs(fabs(im[k]), (double)fabsl(oim[k]), 1e-9, "|Im lambda| %zu", k);
              }
            }
            /* The criterion: c_T T sum over odd shells of W''. */
            check_int(sphstab_criterion(sc, &crit), SPHSTAB_OK, "criterion");
            ocrit = ond_criterion(&o, NULL);
            for (j = 0; j < o.n; j++)
              cscale += fabsl(o.nb[j].w2);
            cscale *= fabsl(o.cT * o.sigma) + (long double)DBL_MIN;
            check_abs(crit, (double)ocrit, 16 * (o.n + 4) * DBL_EPSILON * (double)cscale,
                      "criterion %s %s h %g", o.k->name, form_names[f], hs[ih]);
            ond_free(&o);
            sphstab_scene_free(sc);
          }
  test_end();
  printf("  (worst |s_lib - s_oracle| / bound over the 1D table: %.3Lg)\n", worst_s);
}

/* Norm of a d x d matrix (Frobenius). */
static long double fro(int d, const long double *A)
{
  long double s = 0;
  int i;
  for (i = 0; i < d * d; i++)
    s += A[i] * A[i];
  return sqrtl(s);
}

/* 4a. Symmetry, evenness, periodicity and point-group invariance of S, R. */
static void test_nd_structure(void)
{
  static const sphstab_lattice lats[5] = {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL,
                                          SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC,
                                          SPHSTAB_LATTICE_FCC};
  static const char *kn[3] = {"cubic", "wendland-c4", "quadratic"};
  unsigned long long seed = 20240611ULL;
  int il, ik, f, rep;
  test_begin("oracle ND: S, R symmetric, even, periodic over the reciprocal lattice, point-group invariant");
  for (il = 0; il < 5; il++)
    for (ik = 0; ik < 3; ik++)
      for (f = 0; f < 4; f++) {
        int dim = il < 2 ? 2 : 3;
        sphstab_params p = tc_params(dim, lats[il], sphstab_kernel_find(kn[ik]),
                                     1.1 + 0.9 * tc_random(&seed), -0.043, 0.37, forms[f],
                                     SPHSTAB_DENSITY_SUMMATION);
        ond_scene o;
        long double b[3][3], g[OND_MAXG][3][3];
        int ng, nb;
        if (!ond_init(&o, &p, OND_NLAT)) {
          check_true(0, "ond_init");
          continue;
        }
        nb = ond_reciprocal(o.L, b);
        ng = ond_point_group(o.L, g);
        for (rep = 0; rep < 3; rep++) {
          long double th[3], thm[3], thp[3], R[9], S[9], R2[9], S2[9], ns, nr;
          int a, c, e, ig;
          for (a = 0; a < dim; a++) {
            th[a] = (long double)(6.2 * tc_random(&seed) - 3.1);
            thm[a] = -th[a];
          }
          ond_rs(&o, th, R, S, NULL);
          ns = fro(dim, S) + LDBL_MIN;
          nr = fro(dim, R) + LDBL_MIN;
          /* Each entry is a sum of n terms evaluated in long double: the
           * tolerance 1e-16 relative to the norm is ~1000 long-double
           * roundings; the phases at |k.x| <= 30 lose 30 ulp in sinl. */
          for (a = 0; a < dim; a++)
            for (c = 0; c < dim; c++) {
              check_abs((double)((S[a * dim + c] - S[c * dim + a]) / ns), 0, 1e-16, "S symmetric");
              check_abs((double)((R[a * dim + c] - R[c * dim + a]) / nr), 0, 1e-16, "R symmetric");
            }
          ond_rs(&o, thm, R2, S2, NULL);
          for (a = 0; a < dim * dim; a++) {
            check_abs((double)((S2[a] - S[a]) / ns), 0, 1e-16, "S even");
            check_abs((double)((R2[a] - R[a]) / nr), 0, 1e-16, "R even");
          }
          for (e = 0; e < nb; e++) {
            int sg = (rep % 2) ? -1 : 1;
            for (a = 0; a < dim; a++)
              thp[a] = th[a] + sg * b[e][a] * (1 + rep / 2);
            ond_rs(&o, thp, R2, S2, NULL);
            for (a = 0; a < dim * dim; a++) {
              check_abs((double)((S2[a] - S[a]) / ns), 0, 1e-15, "S periodic b%d", e);
              check_abs((double)((R2[a] - R[a]) / nr), 0, 1e-15, "R periodic b%d", e);
            }
          }
          for (ig = 0; ig < ng; ig++) {
            long double gt[3] = {0, 0, 0}, GS[9], GR[9];
            int l, m2;
            for (a = 0; a < dim; a++)
              for (c = 0; c < dim; c++)
                gt[a] += g[ig][a][c] * th[c];
            ond_rs(&o, gt, R2, S2, NULL);
            /* S(g k) = g S(k) g^T */
            for (a = 0; a < dim; a++)
              for (c = 0; c < dim; c++) {
                GS[a * dim + c] = GR[a * dim + c] = 0;
                for (l = 0; l < dim; l++)
                  for (m2 = 0; m2 < dim; m2++) {
                    GS[a * dim + c] += g[ig][a][l] * S[l * dim + m2] * g[ig][c][m2];
                    GR[a * dim + c] += g[ig][a][l] * R[l * dim + m2] * g[ig][c][m2];
                  }
              }
            for (a = 0; a < dim * dim; a++) {
              check_abs((double)((S2[a] - GS[a]) / ns), 0, 1e-16, "%s S(gk) = g S g^T (g %d)",
                        o.L->name, ig);
              check_abs((double)((R2[a] - GR[a]) / nr), 0, 1e-16, "%s R(gk) (g %d)", o.L->name, ig);
            }
          }
        }
        ond_free(&o);
      }
  test_end();
}

/* 4b. The continuum limit, THEORY-ND section 3: with summation density,
 * omega_L^2 -> c^2 k^2 What^2 - c_T (sigma/rho) k^2 What (1 - What) for the
 * sym and asym forms, c^2 k^2 What^2 for diff, and c^2 k^2 What^2 -
 * (sigma/rho) k^2 What for the paper form, with What -> 1 as k -> 0.  On a
 * lattice the sums differ from the integrals by the kernel's Fourier
 * transform at the reciprocal vectors (the lattice's summation error), so
 * the limit holds to that error, which falls with h/dx for kernels whose
 * transform decays fast.  Measured at |k| dx = 1e-3 on a generic direction
 * (where (k dx)^2 corrections are 1e-6), strain -0.05 (the stress term is
 * then 5 % of c^2), every lattice, the asym, sym, diff and paper forms
 * (command: this test prints nothing; the table is in the report):
 *   - quintic at h/dx 2.0 and 2.6: |ratio - want| <= 1.2e-4: tolerance
 *     2e-4;
 *   - Wendland C4: below 6.1e-4 at h/dx 2.6: tolerance 1e-3, and at least
 *     ten times smaller than at 1.3 (measured: 50 to 240 times; the error
 *     is not monotone in h, nor is any B-spline's, whose transforms have
 *     zeros);
 *   - the truncated Gaussian does not converge: its jump of e^-9 at 3h adds
 *     a surface term of order 27 e^-9 S_d C_d ~ 2e-3 to the first moment;
 *     the check is that the deviation stays above 1e-3 at h/dx 2 and 2.6
 *     (the docs must say so). */
static void test_nd_continuum(void)
{
  static const sphstab_lattice lats[5] = {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL,
                                          SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC,
                                          SPHSTAB_LATTICE_FCC};
  static const char *kn[3] = {"quintic", "wendland-c4", "gaussian"};
  static const double hs[4] = {1.3, 2.0, 2.3, 2.6};
  int il, ik, ih, f;
  test_begin("oracle ND: continuum limit omega_L^2/(c^2 k^2) -> 1 (asym, sym, diff), 1 - sigma/(rho c^2) (paper)");
  for (il = 0; il < 5; il++)
    for (ik = 0; ik < 3; ik++)
      for (f = 0; f < 4; f++) {
        double err_prev = 1e300;
        for (ih = 0; ih < 4; ih++) {
          int dim = il < 2 ? 2 : 3;
          sphstab_params p = tc_params(dim, lats[il], sphstab_kernel_find(kn[ik]), hs[ih], -0.05,
                                       0.0, forms[f], SPHSTAB_DENSITY_SUMMATION);
          ond_scene o;
          long double th[3] = {0.6123e-3L, 0.5234e-3L, 0.3456e-3L}, k2 = 0, want, ratio;
          long double S[9], R[9], ev[3], Q[9];
          double err;
          int a;
          if (!ond_init(&o, &p, OND_NLAT))
            continue;
          for (a = 0; a < dim; a++)
            k2 += th[a] * th[a] / (o.dx * o.dx);
          /* At |k| dx = 1e-3 the longitudinal mode is the largest omega^2
           * (c^2 k^2 against transverse ones of order sigma k^2 / rho). */
          ond_rs(&o, th, R, S, NULL);
          ond_symeig(dim, S, ev, Q);
          ratio = -ev[0] / (o.c * o.c * k2);
          want = forms[f] == SPHSTAB_FORM_PAPER ? 1 - o.sigma / (o.rho * o.c * o.c) : 1;
          err = (double)fabsl(ratio - want);
          if (ik == 0 && ih != 2 && ih > 0)
            check_abs((double)ratio, (double)want, 2e-4, "%s quintic %s h %g", o.L->name,
                      form_names[f], hs[ih]);
          if (ik == 1 && ih == 0)
            err_prev = err;
          if (ik == 1 && ih == 3) {
            check_true(err < err_prev / 10, "%s C4 %s: error %g at h 2.6, %g at 1.3", o.L->name,
                       form_names[f], err, err_prev);
            check_abs((double)ratio, (double)want, 1e-3, "%s C4 %s h %g", o.L->name,
                      form_names[f], hs[ih]);
          }
          if (ik == 2 && (ih == 1 || ih == 3))
            check_true(err > 1e-3, "%s gaussian %s h %g: truncation keeps the error %g > 1e-3",
                       o.L->name, form_names[f], hs[ih], err);
          ond_free(&o);
        }
      }
  test_end();
}

/* 4c. The chain embedded in 2D and 3D: longitudinal S_xx equals the 1D
 * chain's s (the same sums, to long-double round-off), and the transverse
 * omega^2 = -m F0 sum (1 - cos) W'/r -> c_T sigma k^2/(2 rho) (THEORY-ND
 * section 8 item 6: the string tension for sym). */
static void test_nd_chain_embedding(void)
{
  int f, e;
  test_begin("oracle ND: the embedded chain: S_xx = 1D s, transverse omega^2 -> c_T sigma k^2/(2 rho)");
  for (f = 0; f < 4; f++)
    for (e = 0; e < 2; e++) {
      sphstab_params p = tc_params(1, SPHSTAB_LATTICE_CHAIN, sphstab_kernel_find("quintic"), 1.7,
                                   -0.031, 0.29, forms[f], SPHSTAB_DENSITY_SUMMATION);
      ond_scene o1, od;
      long double th1[1] = {0.8123L}, thd[3] = {0.8123L, 0.3L, -0.7L}, R1[9], S1[9], R[9], S[9];
      long double ths[3] = {1e-3L, 0, 0}, Rs[9], Ss[9];
      int d = e == 0 ? 2 : 3, a;
      if (!ond_init(&o1, &p, OND_CHAIN))
        continue;
      if (!ond_init(&od, &p, e == 0 ? OND_CHAIN2 : OND_CHAIN3)) {
        ond_free(&o1);
        continue;
      }
      check_rel((double)od.rho, (double)o1.rho, 1e-18, "rho");
      ond_rs(&o1, th1, R1, S1, NULL);
      ond_rs(&od, thd, R, S, NULL); /* transverse theta components do not matter */
      check_rel((double)S[0], (double)S1[0], 1e-15, "%s S_xx = s", form_names[f]);
      check_rel((double)R[0], (double)R1[0], 1e-15, "%s R_xx = r", form_names[f]);
      for (a = 1; a < d; a++) {
        check_abs((double)S[a], 0, 1e-18, "S_x%d = 0", a);
        check_abs((double)R[a * d + a], 0, 1e-18, "R_%d%d = 0 (no transverse viscosity)", a, a);
      }
      check_rel((double)S[d + 1], (double)S[(d - 1) * d + d - 1], 1e-18, "S_yy = S_zz");
      /* Transverse at theta = 1e-3: -S_yy/k^2 -> -(m F0/2) sum_j r_j W'_j
       * (the k -> 0 limit of the lattice sum, to (k dx)^2/12 = 1e-7:
       * tolerance 1e-6), and that is c_T sigma/(2 rho) times
       * -(m/rho) sum r_j W'_j / dx... = 1 in the continuum; the lattice's
       * first-moment error for the quintic at h/dx 1.7 is 6.9e-4
       * (measured here: the B-spline's transform at 2 pi/dx), so the string
       * tension holds to 1e-3. */
      ond_rs(&od, ths, Rs, Ss, NULL);
      {
        long double k2 = ths[0] * ths[0] / (od.dx * od.dx), mom = 0;
        long double want = od.cT * od.sigma / (2 * od.rho);
        int j;
        for (j = 0; j < od.n; j++)
          mom += od.nb[j].r * od.nb[j].w1;
        if (od.cT == 0) {
          check_abs((double)Ss[d + 1], 0, 1e-30, "diff: no transverse restoring force");
        } else {
          check_rel((double)(-Ss[d + 1] / k2), (double)(-od.m * od.F0 / 2 * mom), 1e-6,
                    "%s transverse limit", form_names[f]);
          check_rel((double)(-Ss[d + 1] / k2), (double)want, 1e-3, "%s string tension",
                    form_names[f]);
        }
      }
      ond_free(&o1);
      ond_free(&od);
    }
  test_end();
}

/* 4d. The criterion against the lattice sums at its K, and its K a
 * zone-boundary mode (t = 0 there). */
static void test_nd_criterion(void)
{
  static const sphstab_lattice lats[5] = {SPHSTAB_LATTICE_SQUARE, SPHSTAB_LATTICE_HEXAGONAL,
                                          SPHSTAB_LATTICE_CUBIC, SPHSTAB_LATTICE_BCC,
                                          SPHSTAB_LATTICE_FCC};
  int il, ik;
  test_begin("oracle ND: criterion = max eig (c_T sigma/4) T(K) from the phases; t(K) = 0");
  for (il = 0; il < 5; il++)
    for (ik = 0; ik < NKERN; ik++) {
      int dim = il < 2 ? 2 : 3;
      sphstab_params p = tc_params(dim, lats[il], sphstab_kernel_get((size_t)ik), 1.45, -0.02, 0.0,
                                   SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
      ond_scene o;
      long double K[3], crit, b[3][3], best = -HUGE_VALL, tscale = 0;
      int nb, mask, j;
      if (!ond_init(&o, &p, OND_NLAT))
        continue;
      crit = ond_criterion(&o, K);
      nb = ond_reciprocal(o.L, b);
      for (j = 0; j < o.n; j++)
        tscale += fabsl(o.nb[j].w1);
      for (mask = 1; mask < (1 << nb); mask++) {
        long double th[3] = {0, 0, 0}, t[3], T[9], V[9], ev[3], Q[9];
        int a, i;
        for (i = 0; i < nb; i++)
          if ((mask >> i) & 1)
            for (a = 0; a < dim; a++)
              th[a] += b[i][a] / 2;
        ond_sums(&o, th, t, T, V);
        for (a = 0; a < dim; a++)
          check_abs((double)(t[a] / tscale), 0, 1e-16, "%s t(K) = 0", o.L->name);
        for (a = 0; a < dim * dim; a++)
          T[a] *= o.cT * o.sigma / 4;
        ond_symeig(dim, T, ev, Q);
        if (ev[dim - 1] > best)
          best = ev[dim - 1];
      }
      check_rel((double)crit, (double)best, 1e-15, "%s %s criterion", o.L->name, o.k->name);
      ond_free(&o);
    }
  test_end();
}

/* The largest eigenvalue of S over a zone grid (n^dim points of the
 * reciprocal cell) and at the zone-boundary modes. */
static long double max_s_scan(const ond_scene *o, int n)
{
  long double b[3][3], best = -HUGE_VALL;
  int nb = ond_reciprocal(o->L, b), i[3] = {0, 0, 0}, d = o->dim, tot = 1, c, a, e;
  for (a = 0; a < nb; a++)
    tot *= n;
  for (c = 0; c < tot; c++) {
    long double th[3] = {0, 0, 0}, R[9], S[9], ev[3], Q[9];
    int cc = c;
    for (a = 0; a < nb; a++) {
      i[a] = cc % n;
      cc /= n;
    }
    for (e = 0; e < nb; e++)
      for (a = 0; a < d; a++)
        th[a] += b[e][a] * ((long double)i[e] / n - 0.5L);
    ond_rs(o, th, R, S, NULL);
    ond_symeig(d, S, ev, Q);
    if (ev[d - 1] > best)
      best = ev[d - 1];
  }
  return best;
}

/* 4e. THEORY-ND section 8 items 3 and 4: the numbers that fix signs. */
static void test_nd_findings(void)
{
  test_begin("oracle ND: section 8 item 3: cubic h/dx 1.6, eta -0.005, sym: 1D stable, square unstable at (pi, 0)");
  {
    sphstab_params p = tc_params(1, SPHSTAB_LATTICE_CHAIN, NULL, 1.6, -0.005, 0.0,
                                 SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    ond_scene o;
    long double th[3] = {OND_PI, 0, 0}, R[9], S[9], best = -HUGE_VALL;
    int i;
    static const sphstab_lattice others[4] = {SPHSTAB_LATTICE_HEXAGONAL, SPHSTAB_LATTICE_CUBIC,
                                              SPHSTAB_LATTICE_BCC, SPHSTAB_LATTICE_FCC};
    if (ond_init(&o, &p, OND_NLAT)) {
      for (i = 1; i <= 2000; i++) {
        long double t1[1] = {OND_PI * i / 2000};
        ond_rs(&o, t1, R, S, NULL);
        if (S[0] > best)
          best = S[0];
      }
      /* marginal at pi: sum over odd shells of W'' is 0 (W''(1.6 q) ...),
       * so the maximum is 0 to round-off: 1e-15 of c^2/dx^2 */
      check_true(best <= 1e-15L * o.c * o.c / (o.dx * o.dx), "1D max s = %Lg c^2/dx^2 <= 0",
                 best / (o.c * o.c / (o.dx * o.dx)));
      ond_free(&o);
    }
    p = tc_params(2, SPHSTAB_LATTICE_SQUARE, NULL, 1.6, -0.005, 0.0, SPHSTAB_FORM_SYMMETRIC,
                  SPHSTAB_DENSITY_SUMMATION);
    if (ond_init(&o, &p, OND_NLAT)) {
      long double Dxx;
      ond_rs(&o, th, R, S, NULL);
      Dxx = -S[0] / (o.c * o.c / (o.dx * o.dx));
      printf("  square (pi, 0): D_xx = %.15Lg c^2/dx^2, D_yy = %.15Lg, D_xy = %.3Lg\n", Dxx,
             -S[3] / (o.c * o.c / (o.dx * o.dx)), -S[1] / (o.c * o.c / (o.dx * o.dx)));
      /* THEORY-ND: "about -2.4e-4": two digits */
      check_abs((double)Dxx, -2.4e-4, 0.05e-4, "D_xx at (pi, 0)");
      ond_free(&o);
    }
    for (i = 0; i < 4; i++) {
      int dim = i == 0 ? 2 : 3;
      p = tc_params(dim, others[i], NULL, 1.6, -0.005, 0.0, SPHSTAB_FORM_SYMMETRIC,
                    SPHSTAB_DENSITY_SUMMATION);
      if (ond_init(&o, &p, OND_NLAT)) {
        long double mx = max_s_scan(&o, dim == 2 ? 32 : 14);
        check_true(mx > 0, "%s unstable: max eig S = %Lg c^2/dx^2", o.L->name,
                   mx / (o.c * o.c / (o.dx * o.dx)));
        ond_free(&o);
      }
    }
  }
  {
    sphstab_params p = tc_params(1, SPHSTAB_LATTICE_CHAIN, sphstab_kernel_find("quartic"), 2.2,
                                 -0.005, 0.0, SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    ond_scene o;
    if (ond_init(&o, &p, OND_NLAT)) {
      long double mx = max_s_scan(&o, 4000);
      check_true(mx <= 1e-15L * o.c * o.c / (o.dx * o.dx), "quartic 2.2 1D stable: %Lg", mx);
      ond_free(&o);
    }
    p = tc_params(2, SPHSTAB_LATTICE_HEXAGONAL, sphstab_kernel_find("quartic"), 2.2, -0.005, 0.0,
                  SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
    if (ond_init(&o, &p, OND_NLAT)) {
      long double mx = max_s_scan(&o, 32);
      check_true(mx > 0, "quartic 2.2 hex unstable: %Lg", mx);
      ond_free(&o);
    }
  }
  test_end();

  test_begin("oracle ND: section 8 item 4: long-wave transverse (m/rho) T_perp/k^2, cubic h/dx 1.3");
  {
    /* THEORY-ND's two-digit values; k along x (square, sc: x is a 4-fold
     * axis; hex: x is a nearest-neighbour direction, and at long wavelength
     * the hexagonal T is isotropic; fcc, bcc: along (1, 0, 0)). */
    static const struct {
      sphstab_lattice l;
      int dim;
      double want;
    } cases[5] = {{SPHSTAB_LATTICE_SQUARE, 2, 0.035}, {SPHSTAB_LATTICE_CUBIC, 3, 0.030},
                  {SPHSTAB_LATTICE_HEXAGONAL, 2, -0.055}, {SPHSTAB_LATTICE_FCC, 3, -0.045},
                  {SPHSTAB_LATTICE_BCC, 3, -0.036}};
    int i;
    for (i = 0; i < 5; i++) {
      sphstab_params p = tc_params(cases[i].dim, cases[i].l, NULL, 1.3, -0.05, 0.0,
                                   SPHSTAB_FORM_SYMMETRIC, SPHSTAB_DENSITY_SUMMATION);
      ond_scene o;
      long double th[3] = {1e-3L, 0, 0}, t[3], T[9], V[9], val;
      if (!ond_init(&o, &p, OND_NLAT))
        continue;
      ond_sums(&o, th, t, T, V);
      val = o.m / o.rho * T[cases[i].dim + 1] / (th[0] * th[0] / (o.dx * o.dx));
      printf("  %s: (m/rho) T_yy/k^2 = %.6Lf\n", o.L->name, val);
      /* two printed digits: +-0.0015 */
      check_abs((double)val, cases[i].want, 0.0015, "%s transverse", o.L->name);
      ond_free(&o);
    }
  }
  test_end();
}

/* ond_sincosl, the oracle's phases, against the C library's sinl and cosl
 * (their own argument reduction): within 4 LDBL_EPSILON absolute (sinl
 * and cosl on |r| <= pi/4 within 1 ulp each, the reduction's error a few
 * ulp of r <= pi/4), on |x| <= 1e4, the quadrant boundaries included. */
static void test_sincosl(void)
{
  int i;
  test_begin("oracle phases: ond_sincosl equals sinl and cosl to 4 LDBL_EPSILON on |x| <= 1e4");
  for (i = -4000; i <= 4000; i++) {
    long double x = (long double)i * 2.5L + 0.001L * (long double)(i % 7), s, c;
    long double q = (long double)i * (OND_PI / 4);
    ond_sincosl(x, &s, &c);
    check_abs((double)((s - sinl(x)) / LDBL_EPSILON), 0.0, 4.0, "sin(%.6Lg)", x);
    check_abs((double)((c - cosl(x)) / LDBL_EPSILON), 0.0, 4.0, "cos(%.6Lg)", x);
    ond_sincosl(q, &s, &c);
    check_abs((double)((s - sinl(q)) / LDBL_EPSILON), 0.0, 4.0, "sin(%d pi/4)", i);
    check_abs((double)((c - cosl(q)) / LDBL_EPSILON), 0.0, 4.0, "cos(%d pi/4)", i);
  }
  test_end();
}

int main(void)
{
  test_sincosl();
  test_kernels();
  test_lattices();
  test_1d_library();
  test_nd_structure();
  test_nd_continuum();
  test_nd_chain_embedding();
  test_nd_criterion();
  test_nd_findings();
  return check_summary();
}
