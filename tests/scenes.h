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
 * statuses, the verdict, dt_max, the fastest mode and its rate (zeroed
 * first).  Compare two with search_answers_same: the struct's padding
 * after v is not kept by a copy, so memcmp of the whole is not a test. */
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

/* 1 if a and b are the same answers, bit for bit field by field. */
static inline int search_answers_same(const search_answers *a, const search_answers *b)
{
  return a->st_stab == b->st_stab && a->st_grow == b->st_grow && a->v == b->v &&
         memcmp(&a->dt_max, &b->dt_max, sizeof a->dt_max) == 0 &&
         memcmp(a->theta, b->theta, sizeof a->theta) == 0 &&
         memcmp(&a->rate, &b->rate, sizeof a->rate) == 0;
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
