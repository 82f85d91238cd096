// cxx_header.cc: the public header compiles and links as C++.
#include "sphstab.h"

#include <cmath>
#include <cstdio>

int main()
{
  sphstab_params p;
  sphstab_params_init(&p);
  int st = SPHSTAB_OK;
  sphstab_scene *s = sphstab_scene_alloc(&p, &st);
  double value = 0.0;
  int ok = s != nullptr && sphstab_criterion(s, &value) == SPHSTAB_OK && value > 0.0;
  sphstab_scene_free(s);
  std::printf("%s: C++ caller plans the default scene and reads a positive criterion\n",
              ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
