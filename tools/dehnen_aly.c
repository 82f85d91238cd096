/* dehnen_aly.c: data of the FCC omega^2/(c^2 k^2) figure (Dehnen & Aly 2012): longitudinal and transverse, against |k| d_nn and h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dehnen_aly.h"
#include "oracle_nd.h"
#include "sphstab.h"
#include "../examples/finish.h"

/*
 * Usage: dehnen_aly [--oracle] [--nk N] [--dh STEP]
 *
 * For the cubic, Wendland C2 and Wendland C4 kernels on the FCC lattice
 * (symmetric form, summation density, rho0 = rho/1.6 so that
 * P/(rho c^2) = 3/5 as in Dehnen & Aly's gas), prints one gnuplot data
 * block (separated by two blank lines; index = 3 kernel + direction) per
 * kernel and direction (111), (110), (100), each a grid over
 * h_DA/d_nn in [0.9, 3] (Dehnen & Aly's kernel width, step --dh, default
 * 0.025) and |k| d_nn from 0.1 to where the line ends, the zone boundary
 * (tests/dehnen_aly.h: 3.85 along (111), 2 pi along (110), 4.44 along
 * (100); log grid of --nk points, default 64, with the end), with columns
 *   h_DA/d_nn  N_H  |k| d_nn  omega_L^2/(c^2 k^2)  omega_T1^2/(c^2 k^2)  omega_T2^2/(c^2 k^2)
 * (N_H = (4 pi/3) sqrt(2) (kappa h/d_nn)^3; T1 <= T2 the two transverse
 * modes).  On these symmetry lines k is an eigenvector of S, so the modes
 * are exact.  The values come from the library (sphstab_rs_k) or, with
 * --oracle, from the long-double oracle of the tests (tests/oracle_nd.h),
 * which gives the same figure before the library's 3D analysis exists.
 * docs/gp/dehnen_aly.gp plots it.  Exit status 2 on a bad option, 1 when
 * the library fails.
 */

static const char *kernels[3] = {"cubic", "wendland-c2", "wendland-c4"};

/* The longitudinal and the two transverse eigenvalues -s of S (3 x 3) for
 * k along khat: the eigenvector most aligned with khat is longitudinal. */
static void modes(const long double *S, const double *khat, long double *wL, long double wT[2])
{
  long double ev[3], Q[9], best = -1;
  int i, a, il = 0, n = 0;
  ond_symeig(3, S, ev, Q);
  for (i = 0; i < 3; i++) {
    long double dot = 0;
    for (a = 0; a < 3; a++)
      dot += Q[a * 3 + i] * (long double)khat[a];
    if (fabsl(dot) > best) {
      best = fabsl(dot);
      il = i;
    }
  }
  *wL = -ev[il];
  for (i = 2; i >= 0; i--) /* ascending ev: -ev descending, so T1 <= T2 from the top */
    if (i != il)
      wT[n++] = -ev[i];
}

static void usage(FILE *f)
{
  fprintf(f, "usage: dehnen_aly [--oracle] [--nk N] [--dh STEP]\n");
}

int main(int argc, char **argv)
{
  int use_oracle = 0, nk = 64, ik, dd, i;
  double dh = 0.025;
  for (i = 1; i < argc; i++) {
    char *end;
    if (strcmp(argv[i], "--oracle") == 0) {
      use_oracle = 1;
    } else if (strcmp(argv[i], "--nk") == 0 && i + 1 < argc) {
      long v = strtol(argv[++i], &end, 10);
      if (*end || v < 2 || v > 10000) {
        fprintf(stderr, "dehnen_aly: --nk wants an integer in [2, 10000]\n");
        return 2;
      }
      nk = (int)v;
    } else if (strcmp(argv[i], "--dh") == 0 && i + 1 < argc) {
      dh = strtod(argv[++i], &end);
      if (*end || !(dh >= 1e-4 && dh <= 2.1)) {
        fprintf(stderr, "dehnen_aly: --dh wants a number in [1e-4, 2.1]\n");
        return 2;
      }
    } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return finish_output("dehnen_aly");
    } else {
      fprintf(stderr, "dehnen_aly: unknown option %s\n", argv[i]);
      usage(stderr);
      return 2;
    }
  }
  printf("# FCC, symmetric form, summation density, P/(rho c^2) = 3/5; values from %s\n",
         use_oracle ? "the long-double oracle (tests/oracle_nd.h)" : "sphstab_rs_k");
  for (ik = 0; ik < 3; ik++)
    for (dd = 0; dd < 3; dd++) {
      const sphstab_kernel *k = sphstab_kernel_find(kernels[ik]);
      int nh = (int)floor((3.0 - 0.9) / dh + 1e-9) + 1, ih;
      printf("# index %d: %s along (%s)\n", 3 * ik + dd, kernels[ik], da_dir_names[dd]);
      printf("# h_DA/d_nn N_H |k|d_nn wL2/(c2k2) wT1 wT2\n");
      for (ih = 0; ih < nh; ih++) {
        double hda = 0.9 + dh * ih, nH = da_n_h(k, hda);
        sphstab_params p = da_params(k, hda);
        sphstab_scene *sc = NULL;
        ond_scene o;
        int st, j;
        if (use_oracle) {
          if (!ond_init(&o, &p, OND_NLAT)) {
            fprintf(stderr, "dehnen_aly: oracle: out of memory\n");
            return 1;
          }
          ond_set_material(&o, o.rho / 1.6L, o.K);
        } else if ((sc = da_scene(k, hda, &st)) == NULL) {
          fprintf(stderr, "dehnen_aly: %s\n", sphstab_strerror(st));
          return 1;
        }
        for (j = 0; j < nk; j++) {
          double kk = da_k(dd, j, nk), c2k2;
          long double S[9], wL, wT[2];
          int a;
          if (use_oracle) {
            long double th[3], R[9];
            for (a = 0; a < 3; a++)
              th[a] = (long double)(kk * da_dirs[dd][a]);
            ond_rs(&o, th, R, S, NULL);
            c2k2 = (double)(o.c * o.c) * kk * kk;
          } else {
            double th[3], r[9], s[9], c = sphstab_scene_sound_speed(sc);
            for (a = 0; a < 3; a++)
              th[a] = kk * da_dirs[dd][a];
            st = sphstab_rs_k(sc, th, r, s);
            if (st != SPHSTAB_OK) {
              fprintf(stderr, "dehnen_aly: sphstab_rs_k: %s\n", sphstab_strerror(st));
              sphstab_scene_free(sc);
              return 1;
            }
            for (a = 0; a < 9; a++)
              S[a] = (long double)s[a];
            c2k2 = c * c * kk * kk;
          }
          modes(S, da_dirs[dd], &wL, wT);
          printf("%.4f %.2f %.6g %.8g %.8g %.8g\n", hda, nH, kk, (double)wL / c2k2,
                 (double)wT[0] / c2k2, (double)wT[1] / c2k2);
        }
        printf("\n");
        if (use_oracle)
          ond_free(&o);
        sphstab_scene_free(sc);
      }
      printf("\n");
    }
  return finish_output("dehnen_aly");
}
