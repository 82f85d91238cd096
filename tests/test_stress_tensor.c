/* test_stress_tensor.c: sphstab_material_from_stress_tensor: the isotropic part through the EOS as sphstab_material_from_stress, the deviator in the shape each dimension reads, and its errors. */
#include "check.h"
#include "sphstab.h"

/*
 * Uniaxial, biaxial, pure shear and a rotated uniaxial stress in 1D, 2D
 * (plane strain: the caller's zz counts in the trace) and 3D, for the
 * linear and Tait equations of state: rho0 and K equal
 * sphstab_material_from_stress at tr(sigma) / 3 bit for bit (the same
 * call), the deviator is sigma - tr/3 I to 4 eps of |sigma| (one
 * subtraction and a third), and the scene built from the result passes
 * sphstab_params_check and reports sigma_iso as its stress.
 */

static sphstab_scene *scene(int dim, sphstab_eos eos)
{
  sphstab_params p;
  int st;
  sphstab_params_init(&p);
  p.dim = dim;
  p.h = 1.3;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.eos = eos;
  return sphstab_scene_alloc(&p, &st);
}

/* sigma = s n n^T + l (I - n n^T) (uniaxial along n with lateral l). */
static void axial(double s, double l, const double n[3], double *sg)
{
  int a, b;
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      sg[3 * a + b] = (s - l) * n[a] * n[b] + (a == b ? l : 0.0);
}

static void test_values(void)
{
  static const double nx[3] = {1, 0, 0}, nd[3] = {0.6, 0.8, 0}, n3[3] = {0.48, 0.6, 0.64};
  int dim, e, c;
  test_begin("material_from_stress_tensor: rho0, K as material_from_stress at tr/3, the deviator "
             "in the dimension's shape, a valid scene");
  for (dim = 1; dim <= 3; dim++)
    for (e = 0; e < 2; e++) {
      sphstab_scene *sc = scene(dim, e ? SPHSTAB_EOS_TAIT : SPHSTAB_EOS_LINEAR);
      if (sc == NULL) {
        check_true(0, "plan");
        continue;
      }
      for (c = 0; c < 4; c++) {
        double sg[9] = {0}, dev[9], r0, K, r1, K1, iso, big = 0.0;
        sphstab_params p;
        int i, st;
        if (c == 0)
          axial(0.0237, -0.0041, nx, sg); /* uniaxial tension along x, lateral compression */
        else if (c == 1)
          axial(-0.0152, 0.0311, dim == 3 ? n3 : nx, sg); /* biaxial (two equal) */
        else if (c == 2 && dim > 1) {
          sg[1] = sg[3] = 0.0173; /* pure shear in xy */
        } else
          axial(0.0419, 0.0, dim == 1 ? nx : nd, sg); /* uniaxial stress, rotated */
        iso = (sg[0] + sg[4] + sg[8]) / 3.0;
        st = sphstab_material_from_stress_tensor(sc, sg, 1.137, &r0, &K, dev);
        check_int(st, SPHSTAB_OK, "dim %d eos %d case %d", dim, e, c);
        check_int(sphstab_material_from_stress(sc, iso, 1.137, &r1, &K1), SPHSTAB_OK, "scalar");
        check_true(r0 == r1 && K == K1, "dim %d case %d: rho0, K as the scalar helper's", dim, c);
        for (i = 0; i < 9; i++)
          big = fmax(big, fabs(sg[i]));
        for (i = 0; i < 9; i++) {
          int read = dim == 3 || (dim == 2 && i != 2 && i != 5 && i != 6 && i != 7) || i == 0;
          double want = read ? sg[i] - (i % 4 == 0 ? iso : 0.0) : 0.0;
          check_abs(dev[i], want, 4.0 * DBL_EPSILON * big, "dim %d case %d: deviator [%d]", dim, c,
                    i);
        }
        sphstab_scene_get_params(sc, &p);
        p.rho0 = r0;
        p.bulk_modulus = K;
        for (i = 0; i < 9; i++)
          p.deviatoric_prestress[i] = dev[i];
        check_int(sphstab_params_check(&p) == SPHSTAB_EDOM ||
                      sphstab_params_check(&p) == SPHSTAB_EINVAL,
                  0, "dim %d case %d: the result's shape is accepted", dim, c);
        {
          sphstab_scene *s2 = sphstab_scene_alloc(&p, &st);
          check_true(s2 != NULL, "dim %d case %d: the solid's scene plans (%d)", dim, c, st);
          if (s2 != NULL)
            /* The stress of the uniform state is sigma_iso: 64 eps of it
             * for the EOS round trip (rho0, K formed, sigma re-evaluated). */
            check_abs(sphstab_scene_stress(s2), iso, 64.0 * DBL_EPSILON * (fabs(iso) + K),
                      "dim %d case %d: sigma_iso of the scene", dim, c);
          sphstab_scene_free(s2);
        }
      }
      sphstab_scene_free(sc);
    }
  test_end();
}

static void test_errors(void)
{
  double sg[9] = {0.01, 0.002, 0, 0.002, -0.003, 0, 0, 0, 0.004}, dev[9], r0, K;
  sphstab_scene *s1 = scene(1, SPHSTAB_EOS_LINEAR), *s2 = scene(2, SPHSTAB_EOS_LINEAR),
                *s3 = scene(3, SPHSTAB_EOS_LINEAR);
  test_begin("material_from_stress_tensor: EINVAL for NULL, EDOM for a tensor the dimension does "
             "not read, not symmetric or not finite, and the scalar helper's EDOM");
  check_int(sphstab_material_from_stress_tensor(NULL, sg, 1.0, &r0, &K, dev), SPHSTAB_EINVAL, "sc");
  check_int(sphstab_material_from_stress_tensor(s3, NULL, 1.0, &r0, &K, dev), SPHSTAB_EINVAL,
            "sigma");
  check_int(sphstab_material_from_stress_tensor(s3, sg, 1.0, NULL, &K, dev), SPHSTAB_EINVAL,
            "rho0");
  check_int(sphstab_material_from_stress_tensor(s3, sg, 1.0, &r0, NULL, dev), SPHSTAB_EINVAL, "K");
  check_int(sphstab_material_from_stress_tensor(s3, sg, 1.0, &r0, &K, NULL), SPHSTAB_EINVAL, "dev");
  check_int(sphstab_material_from_stress_tensor(s3, sg, 1.0, &r0, &K, dev), SPHSTAB_OK, "3D ok");
  check_int(sphstab_material_from_stress_tensor(s2, sg, 1.0, &r0, &K, dev), SPHSTAB_OK, "2D ok");
  check_int(sphstab_material_from_stress_tensor(s1, sg, 1.0, &r0, &K, dev), SPHSTAB_EDOM,
            "1D: xy is not read");
  sg[5] = sg[7] = 0.001;
  check_int(sphstab_material_from_stress_tensor(s2, sg, 1.0, &r0, &K, dev), SPHSTAB_EDOM,
            "2D: yz is not read");
  check_int(sphstab_material_from_stress_tensor(s3, sg, 1.0, &r0, &K, dev), SPHSTAB_OK, "3D: yz");
  sg[7] = 0.0011;
  check_int(sphstab_material_from_stress_tensor(s3, sg, 1.0, &r0, &K, dev), SPHSTAB_EDOM,
            "not symmetric");
  sg[7] = sg[5];
  sg[0] = (double)NAN;
  check_int(sphstab_material_from_stress_tensor(s3, sg, 1.0, &r0, &K, dev), SPHSTAB_EDOM, "NaN");
  sg[0] = 0.01;
  check_int(sphstab_material_from_stress_tensor(s3, sg, -1.0, &r0, &K, dev), SPHSTAB_EDOM, "c < 0");
  sphstab_scene_free(s1);
  sphstab_scene_free(s2);
  sphstab_scene_free(s3);
  test_end();
}

int main(int argc, char **argv)
{
  (void)check_tier(argc, argv);
  test_values();
  test_errors();
  return check_summary();
}
