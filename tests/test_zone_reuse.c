/* test_zone_reuse.c: scenes of one geometry share one neighbour table and zone grid (planned once), and a map whose columns repeat their geometries plans each once, with the same answers bit for bit. */
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "analysis/source.h" /* white-box: sphstab__nd_zone_plans */
#include "map/mapplan.h"     /* white-box: sphstab__map_eval_reuse */
#include "plan/scene.h"      /* white-box: sphstab__scene_alloc_shared */
#include "sphstab.h"

/*
 * What is independent of the code under test:
 *   - every answer of a scene that shares a table against the same
 *     questions of a scene planned alone (sphstab_scene_alloc), bit for
 *     bit: a shared table is the same table;
 *   - the zone grid's plan count (a counter the plan keeps under its lock)
 *     after both scenes have searched: 1, not 2;
 *   - the map's records with the columns sharing their geometries against
 *     the same map planned task by task (reuse 0: every task plans its own
 *     scenes, as before), and the count of geometries each planned: one per
 *     distinct geometry (ny), against nx ny without reuse.
 */

static sphstab_params base(int dim, sphstab_lattice lat, double hdx)
{
  sphstab_params p;
  sphstab_params_init(&p);
  p.dim = dim;
  p.lattice = lat;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  p.form = SPHSTAB_FORM_SYMMETRIC;
  p.h = hdx * p.dx;
  /* Viscosity (the general path) in 2D; in 3D the cheaper commuting path. */
  p.alpha = dim == 2 ? 0.385 : 0.0;
  p.epsilon = 0.01;
  return p;
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

typedef struct {
  sphstab_verdict v;
  double dt, crit, theta[3], rate;
  int st;
} answers;

/* The searches' answers of sc (the zone grid planned by the first). */
static answers ask(const sphstab_scene *sc)
{
  answers a;
  memset(&a, 0, sizeof a);
  a.st = sphstab_stability(sc, &a.v, &a.dt);
  if (a.st == SPHSTAB_OK)
    a.st = sphstab_criterion(sc, &a.crit);
  if (a.st == SPHSTAB_OK)
    a.st = sphstab_max_growth_k(sc, a.theta, &a.rate);
  return a;
}

static int same_answers(const answers *a, const answers *b)
{
  return a->st == SPHSTAB_OK && b->st == SPHSTAB_OK && a->v == b->v && same_bits(a->dt, b->dt) &&
         same_bits(a->crit, b->crit) && same_bits(a->rate, b->rate) &&
         same_bits(a->theta[0], b->theta[0]) && same_bits(a->theta[1], b->theta[1]) &&
         same_bits(a->theta[2], b->theta[2]);
}

/* p's answers on a scene planned alone. */
static answers alone(const sphstab_params *p)
{
  answers a;
  int st;
  sphstab_scene *sc = sphstab_scene_alloc(p, &st);
  if (sc == NULL) {
    memset(&a, 0, sizeof a);
    a.st = st;
    return a;
  }
  a = ask(sc);
  sphstab_scene_free(sc);
  return a;
}

static void test_scenes(const char *name, int dim, sphstab_lattice lat)
{
  sphstab_params p = base(dim, lat, dim == 3 ? 1.05 : 1.3), q = p, r = p;
  sphstab_scene *a, *b, *c;
  answers aa, ab, ac;
  int st;
  q.rho0 = 1.0237 * p.rho0; /* another state and scheme on the same geometry */
  q.alpha = dim == 2 ? 0.9 : 0.0;
  q.dt = 0.0385;
  r.h = p.h + 0.085 * r.dx; /* another geometry */
  a = sphstab_scene_alloc(&p, &st);
  b = sphstab__scene_alloc_shared(&q, a, &st);
  c = sphstab__scene_alloc_shared(&r, a, &st);
  if (a == NULL || b == NULL || c == NULL)
    exit(2);
  check_true(sphstab__scene_shares(a, b), "%s: a scene of the same geometry shares the table", name);
  check_true(!sphstab__scene_shares(a, c), "%s: a scene of another h plans its own", name);
  check_int(sphstab__nd_zone_plans(a), 0, "%s: no zone grid before a search", name);
  ab = ask(b);
  aa = ask(a);
  ac = ask(c);
  check_int(sphstab__nd_zone_plans(a), 1, "%s: one zone grid for the two scenes that share it",
            name);
  check_int(sphstab__nd_zone_plans(b), 1, "%s: the same grid seen from the second", name);
  check_int(sphstab__nd_zone_plans(c), 1, "%s: the other geometry's own grid", name);
  check_true(aa.st == SPHSTAB_OK && ab.st == SPHSTAB_OK && ac.st == SPHSTAB_OK,
             "%s: the searches succeed", name);
  {
    answers pa = alone(&p), pq = alone(&q), pr = alone(&r);
    check_true(same_answers(&aa, &pa), "%s: the first scene's answers = a scene alone", name);
    check_true(same_answers(&ab, &pq), "%s: the sharing scene's answers = a scene alone", name);
    check_true(same_answers(&ac, &pr), "%s: the other geometry's answers = a scene alone", name);
    check_true(!same_answers(&pa, &pq), "%s: the two states differ (the test can tell)", name);
  }
  /* The table outlives the scene that planned it: b still answers, and
   * its state updates and re-plans work on the shared table. */
  sphstab_scene_free(a);
  aa = ask(b);
  check_true(same_answers(&aa, &ab), "%s: the sharing scene after the first is freed", name);
  check_int(sphstab_scene_set_material(b, p.rho0, p.bulk_modulus), SPHSTAB_OK, "%s: set_material",
            name);
  q.rho0 = p.rho0;
  aa = ask(b);
  ab = alone(&q);
  check_true(same_answers(&aa, &ab), "%s: a new state on the shared table = a scene alone", name);
  check_int(sphstab_scene_set_params(b, &r), SPHSTAB_OK, "%s: re-plan to another geometry", name);
  aa = ask(b);
  check_true(same_answers(&aa, &ac), "%s: re-planned to c's geometry = c's answers", name);
  check_true(!sphstab__scene_shares(b, c), "%s: (each planned its own)", name);
  sphstab_scene_free(b);
  sphstab_scene_free(c);
}

/* A zone grid planned by an inviscid scene holds no viscous sums V (zonegrid.c
 * adds them for the first viscous scene that searches it): a viscous scene
 * that shares the grid afterwards, and the inviscid one again, answer as
 * scenes planned alone, bit for bit, and the grid is planned once. */
static void test_visc_later(const char *name, int dim, sphstab_lattice lat)
{
  sphstab_params p = base(dim, lat, dim == 3 ? 1.05 : 1.3), q;
  sphstab_scene *a, *b;
  answers aa, ab, pa, pq;
  int st;
  p.alpha = 0.0;
  q = p;
  q.alpha = 0.615;
  a = sphstab_scene_alloc(&p, &st);
  b = a != NULL ? sphstab__scene_alloc_shared(&q, a, &st) : NULL;
  if (a == NULL || b == NULL)
    exit(2);
  check_true(sphstab__scene_shares(a, b), "%s: the viscous scene shares the table", name);
  aa = ask(a); /* plans the grid without V */
  ab = ask(b); /* adds V */
  pa = alone(&p);
  pq = alone(&q);
  check_int(sphstab__nd_zone_plans(b), 1, "%s: one zone grid for both", name);
  check_true(same_answers(&aa, &pa), "%s: the inviscid scene's answers = a scene alone", name);
  check_true(same_answers(&ab, &pq), "%s: the viscous scene after it = a scene alone", name);
  check_true(!same_answers(&pa, &pq), "%s: the viscosity changes the answers (the test can tell)",
             name);
  aa = ask(a);
  check_true(same_answers(&aa, &pa), "%s: the inviscid scene again, the grid with V", name);
  sphstab_scene_free(a);
  sphstab_scene_free(b);
}

/* The map of spec s on template p with and without shared geometries, on
 * 1 and 2 threads: the same records bit for bit; want_shared geometries
 * planned with reuse, want_alone without. */
static void test_map(const char *name, const sphstab_params *p, const sphstab_map_spec *s,
                     size_t want_shared, size_t want_alone)
{
  sphstab_map_error e;
  sphstab_map_plan *mp = sphstab_map_plan_alloc(p, s, &e);
  sphstab_map_cell *ref, *got;
  size_t n, planned = 0;
  int threads;
  if (mp == NULL) {
    check_true(0, "%s: plan refused: %s", name, e.reason ? e.reason : "");
    return;
  }
  n = s->nx * s->ny;
  ref = (sphstab_map_cell *)malloc(n * sizeof *ref);
  got = (sphstab_map_cell *)malloc(n * sizeof *got);
  if (ref == NULL || got == NULL)
    exit(2);
  memset(ref, 0xa5, n * sizeof *ref);
  check_int(sphstab__map_eval_reuse(mp, 1, ref, n, &e, NULL, NULL, 0, &planned), SPHSTAB_OK,
            "%s: eval planning every task alone", name);
  check_true(planned == want_alone, "%s: %zu geometries planned without reuse (want %zu)", name,
             planned, want_alone);
  for (threads = 1; threads <= 2; threads++) {
    memset(got, 0xa5, n * sizeof *got);
    planned = 0;
    check_int(sphstab__map_eval_reuse(mp, threads, got, n, &e, NULL, NULL, 1, &planned),
              SPHSTAB_OK, "%s: eval sharing geometries, %d threads", name, threads);
    check_true(planned == want_shared,
               "%s: %zu geometries planned sharing them, %d threads (want %zu, one per geometry)",
               name, planned, threads, want_shared);
    check_true(memcmp(got, ref, n * sizeof *ref) == 0,
               "%s: every record the same bits as without reuse, %d threads", name, threads);
  }
  memset(got, 0xa5, n * sizeof *got);
  check_int(sphstab_map_eval(mp, 2, got, n, &e, NULL, NULL), SPHSTAB_OK, "%s: sphstab_map_eval",
            name);
  check_true(memcmp(got, ref, n * sizeof *ref) == 0, "%s: sphstab_map_eval = the reference", name);
  {
    /* The records are not all alike (a comparison that could not fail
     * would prove nothing). */
    size_t i, differ = 0;
    for (i = 1; i < n; i++)
      differ += !same_bits(ref[i].rate, ref[0].rate) || !same_bits(ref[i].dt_max, ref[0].dt_max);
    check_true(differ > 0, "%s: the cells differ from each other", name);
  }
  free(ref);
  free(got);
  sphstab_map_plan_free(mp);
}

static void test_maps(void)
{
  sphstab_map_spec s;
  sphstab_params p = base(3, SPHSTAB_LATTICE_FCC, 1.1);
  double hdx[2] = {1.05, 1.2};
  /* Strain across (not the geometry), h/dx down: the columns repeat the
   * rows' two geometries. */
  sphstab_map_spec_init(&s);
  s.x_axis = SPHSTAB_MAP_AXIS_STRAIN;
  s.x_lo = -0.02;
  s.x_hi = 0.03;
  s.nx = 3;
  s.y_axis = SPHSTAB_MAP_AXIS_H_OVER_DX;
  s.y_values = hdx;
  s.ny = 2;
  test_map("3D FCC strain x h/dx", &p, &s, 2, 6);
  /* dt across, strain down: one geometry for every cell. */
  p = base(2, SPHSTAB_LATTICE_HEXAGONAL, 1.3);
  sphstab_map_spec_init(&s);
  s.x_axis = SPHSTAB_MAP_AXIS_CFL;
  s.x_lo = 0.05;
  s.x_hi = 0.4;
  s.nx = 4;
  s.y_axis = SPHSTAB_MAP_AXIS_STRAIN;
  s.y_lo = -0.02;
  s.y_hi = 0.02;
  s.ny = 3;
  test_map("2D hexagonal CFL x strain", &p, &s, 1, 4);
  /* h/dx across: each column its own geometry, nothing to share. */
  p = base(3, SPHSTAB_LATTICE_CUBIC, 1.1);
  sphstab_map_spec_init(&s);
  s.x_lo = 1.0;
  s.x_hi = 1.2;
  s.nx = 2;
  s.ny = 2;
  test_map("3D cubic h/dx x strain", &p, &s, 2, 2);
}

int main(void)
{
  test_begin("scenes of one geometry share the table and its zone grid, with the same answers");
  test_scenes("2D hexagonal", 2, SPHSTAB_LATTICE_HEXAGONAL);
  test_scenes("3D FCC", 3, SPHSTAB_LATTICE_FCC);
  test_visc_later("2D hexagonal, viscous after inviscid", 2, SPHSTAB_LATTICE_HEXAGONAL);
  test_visc_later("3D cubic, viscous after inviscid", 3, SPHSTAB_LATTICE_CUBIC);
  test_end();
  test_begin("a map whose columns repeat their geometries plans each once, the same bits");
  test_maps();
  test_end();
  return check_summary();
}
