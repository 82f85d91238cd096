/* scenes.h: scene and simulation constructors for tests, which stop the test program when planning fails. */
#ifndef SPHSTAB_TEST_SCENES_H
#define SPHSTAB_TEST_SCENES_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

/* The one search's answers as the public calls give them: the two calls'
 * statuses, the verdict, dt_max, the fastest mode and its rate; zeroed
 * first, so that two of them compare bit for bit with memcmp. */
typedef struct {
  int st_stab, st_grow;
  sphstab_verdict v;
  double dt_max, theta[3], rate;
} search_answers;

/* sc's answers: sphstab_stability first, or sphstab_max_growth_k first
 * when growth_first. */
static inline search_answers search_answers_of(const sphstab_scene *sc, int growth_first)
{
  search_answers a;
  memset(&a, 0, sizeof a);
  if (growth_first)
    a.st_grow = sphstab_max_growth_k(sc, a.theta, &a.rate);
  a.st_stab = sphstab_stability(sc, &a.v, &a.dt_max);
  if (!growth_first)
    a.st_grow = sphstab_max_growth_k(sc, a.theta, &a.rate);
  return a;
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
