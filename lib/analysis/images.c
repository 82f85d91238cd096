/* images.c: the images of the zone's irreducible wedge that a search must also visit when the scene has less symmetry than its lattice (an elastic solid's anisotropic prestress), and a mode's lattice sums carried to an image. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "analysis/source.h"
#include "core/eig.h"
#include "kernel/lattice.h"

/*
 * The zone grid covers the irreducible wedge of the lattice's point group
 * G (kernel/lattice.h): enough for a fluid, whose stress is isotropic, so
 * that the modes k and g k (g in G) are the same mode turned.  A solid's
 * deviatoric prestress S0 keeps only the subgroup H of G that leaves the
 * total prestress sigma0 unchanged (g sigma0 g^T = sigma0): a uniaxial
 * load along x keeps 4 of the square's 8 operations and 16 of the cubic
 * lattices' 48.  The modes at g k and k are then different modes, and the
 * zone is covered by the images g W of the wedge W for one g of each
 * coset H g, that is one g for each distinct g^T sigma0 g (the prestress
 * that the mode g k sees, turned back to k; g and -g give the same, so
 * at most |G| / 2 images).  G itself is found, not listed: the candidates
 * (in 2D the rotations by multiples of 30 degrees with and without the
 * mirror y -> -y, in 3D the 48 signed permutations, which together hold
 * the point groups of every lattice of lattice.c in its orientation) that
 * carry every primitive vector onto a lattice vector.
 *
 * The sums at g k are the sums at k turned, exactly (the neighbour table
 * is invariant under G, so x_j -> g x_j permutes its terms): t -> g t,
 * T -> g T g^T, V -> g V g^T and the artificial stress's t_AS, T_AS alike;
 * the scales (|.| sums over the table) and phase errors, phi and the
 * XSPH sum are invariant.  So an image costs the mode's algebra, not the
 * table's sums; its sums differ from direct ones by round-off.
 */

#define LATTICE_TOL 1e-9

/* Candidate c of dimension d into g (d x d row-major); 0 when there is no
 * candidate c. */
static int candidate(int d, int c, double *g)
{
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  int a;
  if (d == 2) {
    /* c = 0..11 the rotations by c * 30 degrees, 12..23 the same after
     * the mirror y -> -y; the identity first. */
    double ang = (double)(c % 12) * SPHSTAB__PI / 6.0, cs = cos(ang), sn = sin(ang);
    double m = c < 12 ? 1.0 : -1.0;
    if (c >= 24)
      return 0;
    /* The exact values of the multiples of 30 degrees where they are
     * exact, so that the square's operations are exact. */
    if (c % 3 == 0) {
      cs = (double)((c % 12 == 0) - (c % 12 == 6));
      sn = (double)((c % 12 == 3) - (c % 12 == 9));
    }
    g[0] = cs;
    g[1] = -sn * m;
    g[2] = sn;
    g[3] = cs * m;
    return 1;
  }
  if (c >= 48)
    return 0;
  /* 3D: permutation c / 8, signs c % 8 (the identity first). */
  memset(g, 0, 9 * sizeof *g);
  for (a = 0; a < 3; a++)
    g[a * 3 + perm[c / 8][a]] = (c % 8) & (1 << a) ? -1.0 : 1.0;
  return 1;
}

/* 1 if g (d x d) carries every primitive vector of L onto a lattice
 * vector (its coordinates on the primitive basis integers, b_i the
 * reciprocal basis). */
static int in_group(const sphstab__lattice *L, double b[3][3], int d, const double *g)
{
  int i, j, a, c;
  for (j = 0; j < d; j++)
    for (i = 0; i < d; i++) {
      double x = 0.0;
      for (a = 0; a < d; a++) {
        double ga = 0.0;
        for (c = 0; c < d; c++)
          ga += g[a * d + c] * L->prim[j][c];
        x += ga * b[i][a];
      }
      x /= 2.0 * SPHSTAB__PI;
      if (fabs(x - floor(x + 0.5)) > LATTICE_TOL)
        return 0;
    }
  return 1;
}

int sphstab__scene_images(const sphstab_scene *s, double g[][9])
{
  const sphstab__lattice *L;
  double b[3][3], seen[SPHSTAB__MAX_IMAGES][9], scale = 0.0, gc[9];
  int d = s->p.dim, n = 0, c, i, a;
  if (d == 1 || !s->solid || s->sd.S0n == 0.0) {
    /* The identity alone: an isotropic stress keeps the whole group. */
    memset(g[0], 0, sizeof g[0]);
    for (a = 0; a < d; a++)
      g[0][a * d + a] = 1.0;
    return 1;
  }
  L = sphstab__lattice_get(s->p.lattice);
  sphstab__lattice_reciprocal(L, b);
  for (i = 0; i < d * d; i++)
    scale = fmax(scale, fabs(s->sd.sig[i]));
  for (c = 0; candidate(d, c, gc); c++) {
    double turned[9];
    int j, fresh = 1;
    if (!in_group(L, b, d, gc))
      continue;
    sphstab__rotate(d, gc, s->sd.sig, 0, turned); /* gc^T sigma gc */
    for (j = 0; j < n && fresh; j++) {
      double diff = 0.0;
      for (i = 0; i < d * d; i++)
        diff = fmax(diff, fabs(turned[i] - seen[j][i]));
      fresh = diff > 64.0 * DBL_EPSILON * scale;
    }
    if (!fresh || n == SPHSTAB__MAX_IMAGES)
      continue;
    memcpy(seen[n], turned, sizeof seen[n]);
    memcpy(g[n], gc, sizeof g[n]);
    n++;
  }
  return n;
}

/* g A g^T of the packed symmetric A (d x d) into packed out. */
static void turn_packed(int d, const double *g, const double *A, double *out)
{
  int a, b, c, e;
  for (a = 0; a < d; a++)
    for (b = a; b < d; b++) {
      double sum = 0.0;
      for (c = 0; c < d; c++)
        for (e = 0; e < d; e++)
          sum += g[a * d + c] * A[sphstab__pk(c, e)] * g[b * d + e];
      out[sphstab__pk(a, b)] = sum;
    }
}

void sphstab__ksums_image(int d, const double *g, const double *k, const sphstab__ksums *u,
                          const sphstab__kxsums *x, double *gk, sphstab__ksums *gu,
                          sphstab__kxsums *gx)
{
  int a;
  *gu = *u;
  for (a = d; a < 3; a++)
    gk[a] = 0.0;
  sphstab__matvec(d, g, k, gk);
  sphstab__matvec(d, g, u->t, gu->t);
  turn_packed(d, g, u->T, gu->T);
  turn_packed(d, g, u->V, gu->V);
  if (x != NULL) {
    *gx = *x;
    sphstab__matvec(d, g, x->tA, gx->tA);
    turn_packed(d, g, x->TA, gx->TA);
  }
}
