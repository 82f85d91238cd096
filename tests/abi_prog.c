/* abi_prog.c: the program of tests/test_abi.sh, built against one header
 * and run against the library of another.  It plans a 2D scene, prints a
 * growth rate, and reads the parameters back into a struct followed by
 * guard bytes, which the library must leave alone. */
#include <stdio.h>
#include <string.h>

#include "sphstab.h"

typedef struct {
  sphstab_params p;
  unsigned char guard[256]; /* 0xA5: what a library reading past size would see */
} guarded;

static int intact(const guarded *g)
{
  size_t i;
  for (i = 0; i < sizeof g->guard; i++)
    if (g->guard[i] != 0xA5)
      return 0;
  return 1;
}

int main(void)
{
  guarded in, out;
  sphstab_scene *sc;
  const char *field = NULL, *reason = NULL;
  double theta[2] = {1.5707963267948966, 0.3}, rate = 0.0;
  int st;
  memset(&in, 0xA5, sizeof in);
  memset(&out, 0xA5, sizeof out);
  sphstab_params_init(&in.p);
  in.p.dim = 2;
  in.p.h = 1.3;
  in.p.form = SPHSTAB_FORM_SYMMETRIC;
  in.p.density = SPHSTAB_DENSITY_SUMMATION;
  printf("size %zu\n", in.p.size);
  sc = sphstab_scene_alloc(&in.p, &st);
  if (sc == NULL) {
    sphstab_params_check_field(&in.p, &field, &reason);
    printf("alloc: status %d (%s: %s)\n", st, field ? field : "-", reason ? reason : "-");
    return 1;
  }
  st = sphstab_growth_rate_k(sc, theta, &rate);
  printf("rate %.17g (status %d)\n", rate, st);
  st = sphstab_scene_get_params(sc, &out.p);
  printf("get_params: status %d, size %zu, equal %d, guard intact %d\n", st, out.p.size,
         out.p.dim == in.p.dim && out.p.h == in.p.h && out.p.form == in.p.form &&
             out.p.density == in.p.density && out.p.dt == in.p.dt &&
             out.p.shear_modulus == in.p.shear_modulus &&
             memcmp(out.p.deviatoric_prestress, in.p.deviatoric_prestress,
                    sizeof in.p.deviatoric_prestress) == 0,
         intact(&in) && intact(&out));
  sphstab_scene_free(sc);
  return 0;
}
