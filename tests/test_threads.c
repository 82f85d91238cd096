/* test_threads.c: scenes, searches, batch calls, map cells and simulations run from several threads at once give results bit-identical to a serial run. */
#include <math.h>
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
 * (geometry and scalars) run concurrently too.  The batch calls and
 * sphstab_cell_eval run on fresh shared scenes (test_batch_threads).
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

/*
 * Batch calls and map cells on fresh (lazily planned) shared scenes.  Each
 * scene of bspecs is planned fresh and handed at once to NTHREAD threads,
 * whose first searches (the cells with theta NULL) race to fill the lazily
 * planned search grid (1D) or zone grid (2D/3D) while the others run the
 * batch calls; every thread's batch record must equal, bit for bit, the
 * record computed beforehand on a separate scene of the same parameters.
 * The specs cover the leapfrog, KDK and PEC, artificial stress
 * (as_epsilon > 0) in 1D and 2D, XSPH, a user kernel and 2D/3D, and one
 * shared 2D scene searches on 2 threads of its own
 * (sphstab_scene_set_threads), against a serial reference.
 */
#define NBSPEC 6
#define NB 33 /* 1D modes per batch call */
#define NK 9  /* wave vectors per _kn call */
#define NM 7  /* material states per growth_rate_materials call */
#define NC 7  /* cells */
/* A cell flattened: computed, verdict, scene_verdict, dt_max, criterion,
 * sign, theta[3], rate (doubles, so that memcmp sees no padding). */
#define NCV 10
#define NCALL 24
#define BREPEAT 3 /* fresh shared scenes per 1D spec (2D/3D: 2, 1 with SPHSTAB_TEST_QUICK) */

typedef struct {
  double eq_r[NB], eq_s[NB], eq_rate[NB], eq_fac[NB], eq_semi[NB], eq_re[NB][6], eq_im[NB][6];
  double ne_r[NB][2], ne_s[NB][2], ne_rate[NB], ne_fac[NB], ne_semi[NB], ne_re[NB][6], ne_im[NB][6];
  double kr[NK][9], ks[NK][9], krate[NK][2], ksemi[NK], kre[NK][SPHSTAB_MAX_ORDER],
      kim[NK][SPHSTAB_MAX_ORDER];
  double mat[NM], mat_k[NM][2];
  double cell[NC][NCV];
  int st[NCALL];
} batch_record;

static sphstab_params bspecs[NBSPEC];
static batch_record bserial[NBSPEC];
static double ne_theta[2 * NB], k_theta[NK][3], mat_rho0[NM], mat_K[NM];

static void make_bspecs(void)
{
  int i;
  for (i = 0; i < NBSPEC; i++) {
    sphstab_params *p = &bspecs[i];
    sphstab_params_init(p);
    p->dx = 0.731;
    p->mass = 1.37;
    p->bulk_modulus = 2.385;
    p->epsilon = 0.01;
  }
  /* 1D: cubic, leapfrog, viscous, in tension. */
  bspecs[0].h = 1.31 * bspecs[0].dx;
  bspecs[0].form = SPHSTAB_FORM_SYMMETRIC;
  bspecs[0].density = SPHSTAB_DENSITY_SUMMATION;
  bspecs[0].alpha = 0.4;
  bspecs[0].dt = 0.1;
  /* 1D: artificial stress (the remedy's shells), continuity density, KDK. */
  bspecs[1].kernel = sphstab_kernel_get(1);
  bspecs[1].h = 1.73 * bspecs[1].dx;
  bspecs[1].form = SPHSTAB_FORM_ASYMMETRIC;
  bspecs[1].density = SPHSTAB_DENSITY_CONTINUITY;
  bspecs[1].as_epsilon = 0.2;
  bspecs[1].alpha = 0.2;
  bspecs[1].integrator = SPHSTAB_INTEGRATOR_KDK;
  bspecs[1].dt = 0.07;
  /* 1D: the user kernel, XSPH, PEC (which needs viscosity to be stable). */
  bspecs[2].kernel = user_kernel;
  bspecs[2].h = 1.19 * bspecs[2].dx;
  bspecs[2].form = SPHSTAB_FORM_PAPER;
  bspecs[2].density = SPHSTAB_DENSITY_NEIGHBOUR;
  bspecs[2].xsph_epsilon = 0.3;
  bspecs[2].alpha = 0.5;
  bspecs[2].integrator = SPHSTAB_INTEGRATOR_PEC;
  bspecs[2].dt = 0.05;
  /* 2D hexagonal, artificial stress, KDK. */
  bspecs[3].dim = 2;
  bspecs[3].lattice = SPHSTAB_LATTICE_HEXAGONAL;
  bspecs[3].h = 1.37 * bspecs[3].dx;
  bspecs[3].form = SPHSTAB_FORM_SYMMETRIC;
  bspecs[3].density = SPHSTAB_DENSITY_SUMMATION;
  bspecs[3].as_epsilon = 0.2;
  bspecs[3].alpha = 0.2;
  bspecs[3].integrator = SPHSTAB_INTEGRATOR_KDK;
  bspecs[3].dt = 0.06;
  /* 2D square, leapfrog; shared with 2 search threads of its own. */
  bspecs[4].dim = 2;
  bspecs[4].h = 1.21 * bspecs[4].dx;
  bspecs[4].form = SPHSTAB_FORM_DIFFERENCE;
  bspecs[4].density = SPHSTAB_DENSITY_SUMMATION;
  bspecs[4].alpha = 0.3;
  bspecs[4].dt = 0.08;
  /* 3D simple cubic, continuity density, PEC (order 14). */
  bspecs[5].dim = 3;
  bspecs[5].h = 1.05 * bspecs[5].dx;
  bspecs[5].form = SPHSTAB_FORM_ASYMMETRIC;
  bspecs[5].density = SPHSTAB_DENSITY_CONTINUITY;
  bspecs[5].alpha = 0.6;
  bspecs[5].integrator = SPHSTAB_INTEGRATOR_PEC;
  bspecs[5].dt = 0.03;
  for (i = 0; i < NBSPEC; i++) {
    sphstab_params *p = &bspecs[i];
    double rho1 = p->mass / pow(p->dx, (double)(p->dim > 0 ? p->dim : 1));
    p->rho0 = rho1 * (i % 2 ? 1.04 : 1.02); /* tension (an active remedy) */
  }
  for (i = 0; i < NB; i++) {
    double u = (double)i / (NB - 1);
    ne_theta[2 * i] = M_PI * u * u * (3 - 2 * u); /* 0 .. pi, not equispaced */
    ne_theta[2 * i + 1] = -1.0;                   /* skipped by theta_stride 2 */
  }
  for (i = 0; i < NK; i++) {
    k_theta[i][0] = -2.9 + 0.71 * i;
    k_theta[i][1] = 0.37 * i - 1.1;
    k_theta[i][2] = 1.3 - 0.29 * i;
  }
  k_theta[0][0] = k_theta[0][1] = k_theta[0][2] = M_PI; /* the zone corner */
  for (i = 0; i < NM; i++) {
    mat_rho0[i] = 0.97 + 0.013 * i;
    mat_K[i] = 2.385 * (0.8 + 0.07 * i);
  }
}

static void flatten(const sphstab_cell *c, double *v)
{
  v[0] = c->computed;
  v[1] = c->verdict;
  v[2] = c->scene_verdict;
  v[3] = c->dt_max;
  v[4] = c->criterion;
  v[5] = c->criterion_sign;
  v[6] = c->theta[0];
  v[7] = c->theta[1];
  v[8] = c->theta[2];
  v[9] = c->rate;
}

/* The cells: every mode, and single modes (the 1D rules at 0, pi and
 * inside; in 2D/3D only the parts this version computes there). */
static void eval_cells(const sphstab_scene *s, batch_record *out)
{
  static const double t1[NC] = {0.0, 0.0, M_PI, 1.1, 2.5, 0.3, 0.0};
  double tk[3] = {0.9, -2.2, 0.4};
  int i, d1 = sphstab_scene_dim(s) == 1;
  for (i = 0; i < NC; i++) {
    sphstab_cell c;
    unsigned what;
    const double *th;
    memset(&c, 0, sizeof c);
    if (d1) {
      th = i == 0 || i == NC - 1 ? NULL : &t1[i];
      what = i == NC - 1 ? SPHSTAB_CELL_GROWTH
             : i == 4    ? SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH
                         : SPHSTAB_CELL_ALL;
    } else {
      /* One every-mode cell (a 2D search costs about 0.1 s, a 3D one 0.2 s,
       * ten times that under ThreadSanitizer), the rest single modes. */
      tk[0] = 0.9 + 0.3 * i;
      th = i > 0 ? tk : NULL;
      what = th                          ? SPHSTAB_CELL_GROWTH
             : sphstab_scene_dim(s) == 3 ? SPHSTAB_CELL_DT_MAX
                                         : SPHSTAB_CELL_VERDICT | SPHSTAB_CELL_GROWTH;
    }
    out->st[12 + i] = sphstab_cell_eval(s, th, what, &c);
    flatten(&c, out->cell[i]);
  }
}

/* The batch calls; the 1D forms over equispaced and non-equispaced theta. */
static void eval_batch(const sphstab_scene *s, batch_record *out)
{
  size_t dim = sphstab_scene_dim(s);
  double eq[NB]; /* equispaced: the recurrence across theta */
  int i, *st = out->st;
  for (i = 0; i < NB; i++)
    eq[i] = M_PI * i / (NB - 1);
  if (dim == 1) {
    st[0] = sphstab_rs_n(s, NB, eq, 1, out->eq_r, out->eq_s, 1);
    st[1] = sphstab_growth_rate_n(s, NB, eq, 1, out->eq_rate, 1);
    st[2] = sphstab_growth_factor_n(s, NB, eq, 1, out->eq_fac, 1);
    st[3] = sphstab_growth_semidiscrete_n(s, NB, eq, 1, out->eq_semi, 1);
    st[4] = sphstab_eigenvalues_n(s, NB, eq, 1, out->eq_re[0], out->eq_im[0], 6);
    st[5] = sphstab_rs_n(s, NB, ne_theta, 2, out->ne_r[0], out->ne_s[0], 2);
    st[6] = sphstab_growth_rate_n(s, NB, ne_theta, 2, out->ne_rate, 1);
    st[7] = sphstab_growth_factor_n(s, NB, ne_theta, 2, out->ne_fac, 1);
    st[8] = sphstab_growth_semidiscrete_n(s, NB, ne_theta, 2, out->ne_semi, 1);
    st[9] = sphstab_eigenvalues_n(s, NB, ne_theta, 2, out->ne_re[0], out->ne_im[0], 6);
  }
  st[10] = sphstab_rs_kn(s, NK, k_theta[0], 3, out->kr[0], out->ks[0], 9);
  st[11] = sphstab_growth_rate_kn(s, NK, k_theta[0], 3, out->krate[0], 2);
  st[19] = sphstab_growth_semidiscrete_kn(s, NK, k_theta[0], 3, out->ksemi, 1);
  st[20] =
      sphstab_eigenvalues_kn(s, NK, k_theta[0], 3, out->kre[0], out->kim[0], SPHSTAB_MAX_ORDER);
  {
    double rho1[NM];
    sphstab_params p;
    sphstab_scene_get_params(s, &p);
    for (i = 0; i < NM; i++)
      rho1[i] = p.rho0 * mat_rho0[i];
    st[21] = sphstab_growth_rate_materials(s, k_theta[3], NM, rho1, mat_K, 1, out->mat, 1);
    st[22] = sphstab_growth_rate_materials(s, k_theta[5], NM, rho1, NULL, 1, out->mat_k[0], 2);
  }
}

/* order 0: cells (the searches that plan the lazy grids) first; 1: batch
 * calls first. */
static void evaluate_batch(const sphstab_scene *s, batch_record *out, int order)
{
  memset(out, 0, sizeof *out);
  if (order == 0)
    eval_cells(s, out);
  eval_batch(s, out);
  if (order != 0)
    eval_cells(s, out);
}

typedef struct {
  int id, spec;
  const sphstab_scene *shared;
  long mismatches;
} bjob;

static void *shared_batch(void *arg)
{
  bjob *jb = (bjob *)arg;
  int round;
  /* 1D twice (a fresh scene, then a planned one), 2D/3D once (the searches
   * dominate). */
  int rounds = sphstab_scene_dim(jb->shared) == 1 ? 2 : 1;
  for (round = 0; round < rounds; round++) {
    batch_record got;
    evaluate_batch(jb->shared, &got, (jb->id + round) % 2);
    if (memcmp(&got, &bserial[jb->spec], sizeof got) != 0)
      jb->mismatches++;
  }
  return NULL;
}

/* The serial reference of spec i, with the bit-for-bit claims of the batch
 * calls checked on it (the non-equispaced 1D forms and the _kn forms equal
 * the per-mode calls; the cells' searches equal sphstab_stability's), so
 * that the reference is the library's answer and not any stable garbage. */
static void batch_reference(int i)
{
  batch_record *b = &bserial[i];
  sphstab_scene *s;
  int st, j, c, bad = 0;
  size_t n, dim;
  s = sphstab_scene_alloc(&bspecs[i], &st);
  check_true(s != NULL, "batch spec %d: scene (status %d)", i, st);
  if (s == NULL)
    return;
  dim = sphstab_scene_dim(s);
  evaluate_batch(s, b, 1);
  for (c = 0; c < NCALL; c++)
    check_int(b->st[c], SPHSTAB_OK, "batch spec %d: call %d", i, c);
  for (j = 0; j < NB && dim == 1; j++) {
    double r, sv, g, f, sd, re[6] = {0}, im[6] = {0};
    st = sphstab_rs(s, ne_theta[2 * j], &r, &sv);
    st |= sphstab_growth_rate(s, ne_theta[2 * j], &g);
    st |= sphstab_growth_factor(s, ne_theta[2 * j], &f);
    st |= sphstab_growth_semidiscrete(s, ne_theta[2 * j], &sd);
    st |= sphstab_eigenvalues(s, ne_theta[2 * j], re, im, &n);
    bad += st != 0 || memcmp(&r, &b->ne_r[j][0], sizeof r) ||
           memcmp(&sv, &b->ne_s[j][0], sizeof sv) || memcmp(&g, &b->ne_rate[j], sizeof g) ||
           memcmp(&f, &b->ne_fac[j], sizeof f) || memcmp(&sd, &b->ne_semi[j], sizeof sd) ||
           memcmp(re, b->ne_re[j], sizeof re) || memcmp(im, b->ne_im[j], sizeof im);
  }
  for (j = 0; j < NK; j++) {
    double r[9] = {0}, sv[9] = {0}, g, sd, re[SPHSTAB_MAX_ORDER] = {0}, im[SPHSTAB_MAX_ORDER] = {0};
    st = sphstab_rs_k(s, k_theta[j], r, sv);
    st |= sphstab_growth_rate_k(s, k_theta[j], &g);
    st |= sphstab_growth_semidiscrete_k(s, k_theta[j], &sd);
    st |= sphstab_eigenvalues_k(s, k_theta[j], re, im, &n);
    bad += st != 0 || memcmp(r, b->kr[j], sizeof r) || memcmp(sv, b->ks[j], sizeof sv) ||
           memcmp(&g, &b->krate[j][0], sizeof g) || memcmp(&sd, &b->ksemi[j], sizeof sd) ||
           memcmp(re, b->kre[j], sizeof re) || memcmp(im, b->kim[j], sizeof im);
  }
  check_int(bad, 0, "batch spec %d: modes differing from the per-mode calls", i);
  {
    sphstab_verdict v;
    double dtm;
    st = sphstab_stability(s, &v, &dtm);
    check_true(st == SPHSTAB_OK && b->cell[0][2] == (double)v &&
                   memcmp(&b->cell[0][3], &dtm, sizeof dtm) == 0,
               "batch spec %d: the every-mode cell has sphstab_stability's verdict and dt_max", i);
  }
  {
    /* The integrators and continuity density in effect: 2 dim (+ 1), + dim
     * for KDK, twice that for PEC. */
    static const size_t order[NBSPEC] = {2, 4, 4, 6, 4, 14};
    check_true(sphstab_scene_order(s) == order[i], "batch spec %d: order %zu", i,
               sphstab_scene_order(s));
  }
  sphstab_scene_free(s);
}

static void test_batch_threads(void)
{
  const char *q = getenv("SPHSTAB_TEST_QUICK");
  int i, rep, t, quick = q != NULL && q[0] == '1';
  test_begin("threads running the batch calls and map cells on fresh shared scenes (lazy grids) "
             "match a serial reference bit for bit");
  make_bspecs();
  for (i = 0; i < NBSPEC; i++)
    batch_reference(i);
  for (i = 0; i < NBSPEC; i++)
    for (rep = 0; rep < (bspecs[i].dim > 1 ? quick ? 1 : 2 : BREPEAT); rep++) {
      pthread_t th[NTHREAD];
      bjob jobs[NTHREAD];
      int st, started = 0;
      sphstab_scene *s = sphstab_scene_alloc(&bspecs[i], &st);
      check_true(s != NULL, "batch spec %d: shared scene", i);
      if (s == NULL)
        continue;
      if (i == 4)
        check_int(sphstab_scene_set_threads(s, 2), SPHSTAB_OK, "2 search threads");
      for (t = 0; t < NTHREAD; t++) {
        jobs[t].id = t;
        jobs[t].spec = i;
        jobs[t].shared = s;
        jobs[t].mismatches = 0;
        if (pthread_create(&th[t], NULL, shared_batch, &jobs[t]) != 0)
          break;
        started++;
      }
      check_int(started, NTHREAD, "batch spec %d: threads started", i);
      for (t = 0; t < started; t++) {
        pthread_join(th[t], NULL);
        check_true(jobs[t].mismatches == 0,
                   "batch spec %d, scene %d, thread %d: %ld records differ", i, rep, t,
                   jobs[t].mismatches);
      }
      sphstab_scene_free(s);
    }
  test_end();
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

  test_batch_threads();

  sphstab_kernel_free(uk);
  return check_summary();
}
