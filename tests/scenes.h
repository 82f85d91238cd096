/* scenes.h: scene and simulation constructors for tests, which stop the test program when planning fails. */
#ifndef SPHSTAB_TEST_SCENES_H
#define SPHSTAB_TEST_SCENES_H

#include <stdio.h>
#include <stdlib.h>

#include "sphstab.h"

/* A scene for p, or exit(2) with the reason: a test cannot go on without
 * it, and tests/run.sh counts the non-zero exit as a failure. */
static inline sphstab_scene *scene_or_exit(const sphstab_params *p)
{
  int st;
  sphstab_scene *s = sphstab_scene_alloc(p, &st);
  if (s == NULL) {
    printf("  scene_alloc failed: %s\n", sphstab_strerror(st));
    exit(2);
  }
  return s;
}

/* A simulation of n particles for p, or exit(2) with the reason. */
static inline sphstab_sim *sim_or_exit(const sphstab_params *p, size_t n, sphstab_boundary b)
{
  int st;
  sphstab_sim *sim = sphstab_sim_alloc(p, n, b, &st);
  if (sim == NULL) {
    printf("  sim_alloc(n = %zu) failed: %s\n", n, sphstab_strerror(st));
    exit(2);
  }
  return sim;
}

#endif
