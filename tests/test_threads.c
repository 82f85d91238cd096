/* test_threads.c: scenes, searches and simulations run from several threads at once give results bit-identical to a serial run. */
#include <pthread.h>
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/*
 * The library has no global mutable state (STYLE.md item 5), so:
 *   - threads that each plan and re-plan their own scenes, and
 *   - threads that share one const scene (and one user-defined kernel),
 * must all get, bit for bit, what one thread gets alone.  Each "record" is
 * every analysis result of one scene at NTHETA angles plus its searches,
 * compared with memcmp against the serial run.  make tsan runs this under
 * ThreadSanitizer.  Each thread walks the scenes in its own order and plans
 * them by sphstab_scene_set_params on one scene, so the re-plan paths
 * (geometry and scalars) run concurrently too.
 */

#define NTHREAD 4
#define NSPEC 24
#define NTHETA 24
#define ROUNDS 40 /* enough work (about 0.1 s per thread) for the threads to overlap */

typedef struct {
  double r[NTHETA], s[NTHETA], a[NTHETA][9], re[NTHETA][3], im[NTHETA][3];
  double factor[NTHETA], rate[NTHETA], semi[NTHETA];
  double crit, dt_max, theta_max, rate_max, rho, T, c;
  int verdict, status;
  size_t n[NTHETA], shells;
} record;

static sphstab_params specs[NSPEC];
static record serial[NSPEC];
static const sphstab_kernel *user_kernel;

static double user_f(double q, void *data)
{
  double t = 1 - q / 2;
  (void)data;
  return t * t * t * t * (1 + 2 * q); /* Wendland C2 (3D form), support 2 */
}

static void make_specs(void)
{
  int i;
  for (i = 0; i < NSPEC; i++) {
    sphstab_params *p = &specs[i];
    sphstab_params_init(p);
    p->kernel = i % 8 == 7 ? user_kernel : sphstab_kernel_get((size_t)i % sphstab_kernel_count());
    p->form = (sphstab_form)(i % 4);
    p->density = (sphstab_density)(i % 3);
    p->dx = 0.731;
    p->h = (0.9 + 0.137 * i) * p->dx;
    p->mass = 1.37;
    p->rho0 = p->mass / p->dx * (i % 2 ? 1.03 : 0.96);
    p->bulk_modulus = 2.385;
    p->alpha = i % 3 ? 0.4 : 0.0;
    p->epsilon = 0.01;
    p->dt = 0.05 + 0.01 * i;
  }
}

/* Every analysis result of scene s into *out (zeroed first, so that padding
 * and unused entries compare equal). */
static void evaluate(const sphstab_scene *s, record *out)
{
  sphstab_verdict v = SPHSTAB_STABLE;
  int j, st = 0;
  memset(out, 0, sizeof *out);
  for (j = 0; j < NTHETA; j++) {
    double th = M_PI * (j + 0.5) / NTHETA;
    st |= sphstab_rs(s, th, &out->r[j], &out->s[j]);
    st |= sphstab_amplification(s, th, out->a[j], &out->n[j]);
    st |= sphstab_eigenvalues(s, th, out->re[j], out->im[j], &out->n[j]);
    st |= sphstab_growth_factor(s, th, &out->factor[j]);
    st |= sphstab_growth_rate(s, th, &out->rate[j]);
    st |= sphstab_growth_semidiscrete(s, th, &out->semi[j]);
  }
  st |= sphstab_criterion(s, &out->crit);
  st |= sphstab_stability(s, &v, &out->dt_max);
  st |= sphstab_max_growth(s, &out->theta_max, &out->rate_max);
  out->verdict = (int)v;
  out->rho = sphstab_scene_density(s);
  out->T = sphstab_scene_stress(s);
  out->c = sphstab_scene_sound_speed(s);
  out->shells = sphstab_scene_shells(s);
  out->status = st;
}

typedef struct {
  int id;
  const sphstab_scene *shared; /* NULL: own scenes */
  long mismatches, failures;
} job;

/* Own scenes: one scene per thread, re-planned through the specs in a
 * thread-dependent order, ROUNDS rounds; also a user kernel of its own and
 * a Dehnen & Aly conversion (quadrature) per round. */
static void *own_scenes(void *arg)
{
  job *jb = (job *)arg;
  sphstab_scene *s = NULL;
  sphstab_kernel_def def;
  int round, k, st;
  memset(&def, 0, sizeof def);
  def.support = 2.0;
  def.f = user_f;
  for (round = 0; round < ROUNDS; round++) {
    sphstab_kernel *mine = sphstab_kernel_alloc(&def, &st);
    double hda = sphstab_h_from_dehnen_aly(sphstab_kernel_get((size_t)jb->id), 3, 1.37);
    if (mine == NULL || !(hda > 0))
      jb->failures++;
    sphstab_kernel_free(mine);
    for (k = 0; k < NSPEC; k++) {
      static const int mult[NTHREAD] = {1, 5, 7, 11}; /* coprime with NSPEC: permutations */
      int i = (k * mult[jb->id] + round * 7) % NSPEC;
      record got;
      if (s == NULL)
        s = sphstab_scene_alloc(&specs[i], &st);
      else
        st = sphstab_scene_set_params(s, &specs[i]);
      if (s == NULL || st != SPHSTAB_OK) {
        jb->failures++;
        continue;
      }
      evaluate(s, &got);
      if (memcmp(&got, &serial[i], sizeof got) != 0)
        jb->mismatches++;
    }
  }
  sphstab_scene_free(s);
  return NULL;
}

/* One shared const scene, read by every thread. */
static void *shared_scene(void *arg)
{
  job *jb = (job *)arg;
  int round;
  for (round = 0; round < 4 * ROUNDS; round++) {
    record got;
    evaluate(jb->shared, &got);
    if (memcmp(&got, &serial[NSPEC - 1], sizeof got) != 0)
      jb->mismatches++;
  }
  return NULL;
}

static void run(void *(*fn)(void *), const sphstab_scene *shared, const char *what)
{
  pthread_t th[NTHREAD];
  job jobs[NTHREAD];
  int i, started = 0;
  for (i = 0; i < NTHREAD; i++) {
    jobs[i].id = i;
    jobs[i].shared = shared;
    jobs[i].mismatches = jobs[i].failures = 0;
    if (pthread_create(&th[i], NULL, fn, &jobs[i]) == 0)
      started++;
    else
      break;
  }
  check_int(started, NTHREAD, "%s: threads started", what);
  for (i = 0; i < started; i++) {
    pthread_join(th[i], NULL);
    check_true(jobs[i].failures == 0, "%s: thread %d: %ld failures", what, i, jobs[i].failures);
    check_true(jobs[i].mismatches == 0, "%s: thread %d: %ld results differ from the serial run",
               what, i, jobs[i].mismatches);
  }
}

/* Simulations: each thread runs the same NSIM simulations (its own sims,
 * started from one shared const scene's eigenmode or a kick) and must get
 * the serial run's final states and growth fits bit for bit. */
#define NSIM 4
#define SIM_N 128
#define SIM_STEPS 400

typedef struct {
  double xi[SIM_N], v[SIM_N], a[SIM_STEPS + 1];
  sphstab_growth_fit fit;
  int status;
} sim_record;

static sphstab_params sim_specs[NSIM];
static sim_record sim_serial[NSIM];
static sphstab_scene *sim_scenes[NSIM]; /* shared, const while the threads run */

static void make_sim_specs(void)
{
  int i;
  for (i = 0; i < NSIM; i++) {
    sphstab_params *p = &sim_specs[i];
    sphstab_params_init(p);
    p->dt = 0.2;
    p->h = 1.0 + 0.3 * i;
    p->form = (sphstab_form)(i % 4);
    p->density = (sphstab_density)(i % 3);
    p->alpha = i == 2 ? 0.3 : 0.0;
    p->rho0 = 1.02 + 0.01 * i; /* tension */
    sim_scenes[i] = sphstab_scene_alloc(p, NULL);
  }
}

static void simulate(int i, sim_record *out)
{
  sphstab_sim *sim;
  size_t done;
  int st;
  memset(out, 0, sizeof *out);
  sim = sphstab_sim_alloc(&sim_specs[i], SIM_N, i == 3 ? SPHSTAB_FIXED_ENDS : SPHSTAB_PERIODIC, &st);
  if (sim == NULL) {
    out->status = st;
    return;
  }
  if (i == 2)
    sphstab_sim_set_viscosity(sim, SPHSTAB_VISC_APPROACH);
  if (i == 3)
    st = sphstab_sim_kick(sim, SIM_N / 2, 1e-10);
  else
    st = sphstab_sim_set_eigenmode(sim, sim_scenes[i], SIM_N / 2, 1e-10);
  if (st == SPHSTAB_OK)
    st = sphstab_sim_record(sim, SIM_STEPS,
                            i == 3 ? SPHSTAB_RECORD_VELOCITY : SPHSTAB_RECORD_MODE_POSITION,
                            SIM_N / 2, out->a, &done);
  if (st == SPHSTAB_OK)
    st = sphstab_sim_get_state(sim, out->xi, out->v);
  if (st == SPHSTAB_OK)
    st = sphstab_fit_growth(out->a, SIM_STEPS + 1, sim_specs[i].dt, &out->fit);
  out->status = st;
  sphstab_sim_free(sim);
}

static void *own_sims(void *arg)
{
  job *jb = (job *)arg;
  int round, k;
  for (round = 0; round < 3; round++)
    for (k = 0; k < NSIM; k++) {
      int i = (k + jb->id) % NSIM;
      sim_record r;
      simulate(i, &r);
      if (r.status != SPHSTAB_OK)
        jb->failures++;
      else if (memcmp(&r, &sim_serial[i], sizeof r) != 0)
        jb->mismatches++;
    }
  return NULL;
}

/* A shared const 2D scene whose zone grid is planned by the first search
 * (under the plan's lock): every thread's verdict, dt_max and fastest mode
 * equal the serial ones bit for bit. */
typedef struct {
  sphstab_verdict v;
  double dtm, theta[3], rate;
  int status;
} nd_record;

static nd_record nd_serial;

static void nd_evaluate(const sphstab_scene *s, nd_record *out)
{
  memset(out, 0, sizeof *out);
  out->status = sphstab_stability(s, &out->v, &out->dtm);
  if (out->status == SPHSTAB_OK)
    out->status = sphstab_max_growth_k(s, out->theta, &out->rate);
}

static void *shared_nd(void *arg)
{
  job *jb = (job *)arg;
  nd_record got;
  nd_evaluate(jb->shared, &got);
  if (memcmp(&got, &nd_serial, sizeof got) != 0)
    jb->mismatches++;
  return NULL;
}

int main(void)
{
  sphstab_kernel_def def;
  sphstab_kernel *uk;
  sphstab_scene *shared;
  int i, st;

  memset(&def, 0, sizeof def);
  def.name = "shared user kernel";
  def.support = 2.0;
  def.f = user_f; /* f', f'' and the norms numerically: the GSL paths */
  uk = sphstab_kernel_alloc(&def, &st);
  user_kernel = uk;
  make_specs();
  test_begin("serial reference run");
  check_true(uk != NULL, "user kernel");
  for (i = 0; i < NSPEC; i++) {
    sphstab_scene *s = sphstab_scene_alloc(&specs[i], &st);
    check_true(s != NULL, "scene %d", i);
    if (s != NULL) {
      evaluate(s, &serial[i]);
      check_int(serial[i].status, SPHSTAB_OK, "scene %d evaluates", i);
    }
    sphstab_scene_free(s);
  }
  test_end();

  test_begin(
      "threads with their own scenes (re-planned concurrently) match the serial run bit for bit");
  run(own_scenes, NULL, "own scenes");
  test_end();

  test_begin(
      "threads reading one shared const scene (user kernel) match the serial run bit for bit");
  shared = sphstab_scene_alloc(&specs[NSPEC - 1], &st);
  check_true(shared != NULL && specs[NSPEC - 1].kernel == user_kernel,
             "shared scene of the user kernel");
  if (shared != NULL)
    run(shared_scene, shared, "shared scene");
  sphstab_scene_free(shared);
  test_end();

  test_begin("threads running their own simulations (from shared const scenes) match the serial run");
  make_sim_specs();
  for (i = 0; i < NSIM; i++) {
    check_true(sim_scenes[i] != NULL, "sim scene %d", i);
    simulate(i, &sim_serial[i]);
    check_int(sim_serial[i].status, SPHSTAB_OK, "serial simulation %d", i);
  }
  run(own_sims, NULL, "own simulations");
  for (i = 0; i < NSIM; i++)
    sphstab_scene_free(sim_scenes[i]);
  test_end();

  test_begin("threads searching one fresh shared 2D scene (zone grid planned on first use) match "
             "the serial run bit for bit");
  {
    sphstab_params p;
    sphstab_scene *ref, *nd;
    sphstab_params_init(&p);
    p.dim = 2;
    p.lattice = SPHSTAB_LATTICE_HEXAGONAL;
    p.density = SPHSTAB_DENSITY_SUMMATION;
    p.form = SPHSTAB_FORM_SYMMETRIC;
    p.h = 1.37;
    p.alpha = 0.2;
    ref = sphstab_scene_alloc(&p, &st);
    nd = sphstab_scene_alloc(&p, &st);
    check_true(ref != NULL && nd != NULL, "2D scenes");
    if (ref != NULL && nd != NULL) {
      nd_evaluate(ref, &nd_serial);
      check_int(nd_serial.status, SPHSTAB_OK, "serial 2D search");
      run(shared_nd, nd, "shared 2D scene");
    }
    sphstab_scene_free(ref);
    sphstab_scene_free(nd);
  }
  test_end();

  sphstab_kernel_free(uk);
  return check_summary();
}
