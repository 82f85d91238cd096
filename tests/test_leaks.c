/* test_leaks.c: every block the library allocates is released, on success and on every injected allocation failure; the batch calls allocate nothing. */
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/*
 * Linked with -Wl,--wrap=malloc,--wrap=calloc,--wrap=free (mk/quality.mk):
 * the library's (and this file's) calls go through the wrappers, which count
 * the live blocks and make allocations fail once the countdown reaches zero.
 * GSL's and LAPACKE's own allocations happen inside their shared libraries
 * and are not counted.  Unlike test_nomem.c, which checks the status, this
 * checks that nothing leaks; it needs no sanitizer or valgrind, and found
 * that sphstab_kernel_alloc leaked its kernel when copying the name failed.
 */
void *__real_malloc(size_t n);
void *__real_calloc(size_t n, size_t m);
void __real_free(void *p);
void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t m);
void __wrap_free(void *p);
static long countdown = -1, live = 0, calls = 0; /* calls: every malloc and calloc */

static int fail_now(void)
{
  calls++;
  if (countdown == 0)
    return 1;
  if (countdown > 0)
    countdown--;
  return 0;
}

void *__wrap_malloc(size_t n)
{
  void *p = fail_now() ? NULL : __real_malloc(n);
  if (p)
    live++;
  return p;
}

void *__wrap_calloc(size_t n, size_t m)
{
  void *p = fail_now() ? NULL : __real_calloc(n, m);
  if (p)
    live++;
  return p;
}

void __wrap_free(void *p)
{
  if (p)
    live--;
  __real_free(p);
}

static double smooth(double q, void *data)
{
  double t = 1 - q / 2;
  (void)data;
  return t * t * t * (1 + 1.5 * q);
}

static void test_kernel_alloc(void)
{
  sphstab_kernel_def def;
  long k;
  int st, done = 0;
  test_begin("no leak from sphstab_kernel_alloc, on success and on each failing allocation");
  memset(&def, 0, sizeof def);
  def.support = 2.0;
  def.f = smooth;
  def.name = "leak-test kernel";
  for (k = 0; k < 50 && !done; k++) {
    sphstab_kernel *kern;
    live = 0;
    countdown = k;
    kern = sphstab_kernel_alloc(&def, &st);
    countdown = -1;
    if (kern != NULL) {
      check_true(live > 0, "a kernel holds memory");
      sphstab_kernel_free(kern);
      done = 1;
    } else {
      check_int(st, SPHSTAB_ENOMEM, "failure %ld: status", k);
    }
    check_true(live == 0, "allocation %ld failing: %ld blocks left", k, live);
  }
  check_true(done && k >= 3, "failures injected at %ld allocations, then success", k - 1);
  test_end();
}

static void test_gaussian_alloc(void)
{
  long k;
  int st, done = 0;
  test_begin("no leak from sphstab_kernel_gaussian_alloc; ENOMEM from each failing allocation");
  for (k = 0; k < 50 && !done; k++) {
    sphstab_kernel *kern;
    live = 0;
    countdown = k;
    kern = sphstab_kernel_gaussian_alloc(4.5, &st);
    countdown = -1;
    if (kern != NULL) {
      check_true(live > 0, "a kernel holds memory");
      sphstab_kernel_free(kern);
      done = 1;
    } else {
      check_int(st, SPHSTAB_ENOMEM, "failure %ld: status", k);
    }
    check_true(live == 0, "allocation %ld failing: %ld blocks left", k, live);
  }
  check_true(done && k >= 3, "failures injected at %ld allocations, then success", k - 1);
  test_end();
}

static void test_scene_alloc(void)
{
  sphstab_params p;
  long k;
  int st, done = 0;
  test_begin(
      "no leak from sphstab_scene_alloc and set_params, on success and on each failing allocation");
  sphstab_params_init(&p);
  p.h = 2.3;
  p.density = SPHSTAB_DENSITY_SUMMATION;
  for (k = 0; k < 50 && !done; k++) {
    sphstab_scene *s;
    live = 0;
    countdown = k;
    s = sphstab_scene_alloc(&p, &st);
    countdown = -1;
    if (s != NULL) {
      sphstab_params q = p;
      long j;
      q.h = 4.1; /* a new geometry: the arrays are re-allocated */
      for (j = 0; j < 3; j++) {
        countdown = j;
        st = sphstab_scene_set_params(s, &q);
        countdown = -1;
        if (st == SPHSTAB_OK)
          break;
        check_int(st, SPHSTAB_ENOMEM, "set_params failure %ld", j);
      }
      check_int(st, SPHSTAB_OK, "set_params eventually succeeds");
      sphstab_scene_free(s);
      done = 1;
    } else {
      check_int(st, SPHSTAB_ENOMEM, "failure %ld: status", k);
    }
    check_true(live == 0, "allocation %ld failing: %ld blocks left", k, live);
  }
  check_true(done && k >= 2, "failures injected at %ld allocations, then success", k - 1);
  test_end();
}

/*
 * The batch calls (include/sphstab/analysis.h: "They allocate nothing") and
 * sphstab_cell_eval (map.h: "It allocates nothing"), counted: after the
 * scene is planned and one warm-up search has filled its lazily planned
 * grid, not one malloc or calloc may be called.  realloc is not wrapped:
 * only the integrator (lib/sim/sim.c, lib/sim/sim_nd.c) calls it (nm -u
 * build/libsphstab.a), and GSL's and LAPACKE's own allocations are not seen
 * (the library calls only LAPACKE's _work forms here and GSL's minimiser on
 * the stack).  The 1D searches are documented as allocation-free too
 * (docs/api.md: "on the stack (nothing allocated"), and are counted; the
 * 2D/3D searches allocate their pass over the zone grid (docs/api.md: "the
 * search allocates four doubles per grid point"), so a 2D/3D cell with
 * theta NULL is only required to release what it takes.
 */
#define BN 24

static double user_f(double q, void *data)
{
  double t = 1 - q / 2;
  (void)data;
  return t * t * t * t * (1 + 2 * q); /* Wendland C2 (3D form), support 2 */
}

static long batch_calls(const sphstab_scene *s, int *status)
{
  double eq[BN], ne[BN], r[BN], sv[BN], g[BN], re[BN * 6], im[BN * 6];
  double kth[BN * 3], kr[BN * 9], ks[BN * 9], kre[BN * SPHSTAB_MAX_ORDER],
      kim[BN * SPHSTAB_MAX_ORDER], rho0[BN], K[BN];
  sphstab_params p;
  long before;
  int i, st = 0;
  sphstab_scene_get_params(s, &p);
  for (i = 0; i < BN; i++) {
    double u = (double)i / (BN - 1);
    eq[i] = M_PI * u;
    ne[i] = M_PI * u * u;
    kth[3 * i] = 0.3 + 0.2 * i;
    kth[3 * i + 1] = 1.7 - 0.1 * i;
    kth[3 * i + 2] = -0.4 + 0.05 * i;
    rho0[i] = p.rho0 * (0.98 + 0.002 * i);
    K[i] = p.bulk_modulus * (0.9 + 0.01 * i);
  }
  before = calls;
  if (sphstab_scene_dim(s) == 1) {
    int k;
    for (k = 0; k < 2; k++) { /* equispaced (the recurrence), then not */
      const double *th = k ? ne : eq;
      st |= sphstab_rs_n(s, BN, th, 1, r, sv, 1);
      st |= sphstab_growth_rate_n(s, BN, th, 1, g, 1);
      st |= sphstab_growth_factor_n(s, BN, th, 1, g, 1);
      st |= sphstab_growth_semidiscrete_n(s, BN, th, 1, g, 1);
      st |= sphstab_eigenvalues_n(s, BN, th, 1, re, im, 6);
    }
  }
  st |= sphstab_rs_kn(s, BN, kth, 3, kr, ks, 9);
  st |= sphstab_growth_rate_kn(s, BN, kth, 3, g, 1);
  st |= sphstab_growth_semidiscrete_kn(s, BN, kth, 3, g, 1);
  st |= sphstab_eigenvalues_kn(s, BN, kth, 3, kre, kim, SPHSTAB_MAX_ORDER);
  st |= sphstab_growth_rate_materials(s, kth, BN, rho0, K, 1, g, 1);
  st |= sphstab_growth_rate_materials(s, kth + 3, BN, rho0, NULL, 1, g, 1);
  *status = st;
  return calls - before;
}

/* Single-mode cells (every dimension), and in 1D the every-mode cell and
 * the searches. */
static long cell_calls(const sphstab_scene *s, int *status)
{
  double th[3] = {1.1, -0.7, 2.3}, pi = M_PI, zero = 0.0, v, t1[3], rate;
  sphstab_cell c;
  long before = calls;
  int st = 0;
  if (sphstab_scene_dim(s) == 1) {
    sphstab_verdict verdict;
    st |= sphstab_cell_eval(s, th, SPHSTAB_CELL_ALL, &c);
    st |= sphstab_cell_eval(s, &pi, SPHSTAB_CELL_ALL, &c);
    st |= sphstab_cell_eval(s, &zero, SPHSTAB_CELL_ALL, &c);
    st |= sphstab_cell_eval(s, NULL, SPHSTAB_CELL_ALL, &c);
    st |= sphstab_stability(s, &verdict, &v);
    st |= sphstab_dt_max(s, &v);
    st |= sphstab_max_growth(s, t1, &rate);
    st |= sphstab_max_growth_k(s, t1, &rate);
    st |= sphstab_criterion(s, &v);
  } else {
    st |= sphstab_cell_eval(s, th, SPHSTAB_CELL_GROWTH, &c);
  }
  *status = st;
  return calls - before;
}

static void test_batch_alloc(void)
{
  sphstab_kernel_def def;
  sphstab_kernel *uk;
  int i, st;
  test_begin("the batch calls and map cells allocate nothing once a scene is planned and searched");
  memset(&def, 0, sizeof def);
  def.support = 2.0;
  def.f = user_f;
  uk = sphstab_kernel_alloc(&def, &st);
  check_true(uk != NULL, "user kernel");
  for (i = 0; i < 6 && uk != NULL; i++) {
    sphstab_params p;
    sphstab_scene *s;
    sphstab_verdict v;
    double dtm;
    long n, held;
    sphstab_params_init(&p);
    p.dim = i < 3 ? 1 : i == 5 ? 3 : 2;
    p.kernel = i == 2 ? uk : sphstab_kernel_get((size_t)i % sphstab_kernel_count());
    p.h = 1.2 + 0.2 * (i < 3 ? i : 0);
    p.form = (sphstab_form)(i % 4);
    p.density = i == 2  ? SPHSTAB_DENSITY_NEIGHBOUR
                : i % 2 ? SPHSTAB_DENSITY_CONTINUITY
                        : SPHSTAB_DENSITY_SUMMATION;
    p.alpha = 0.3;
    p.dt = 0.05;
    p.rho0 = 1.03; /* tension: the remedy acts */
    p.as_epsilon = i == 1 || i == 3 ? 0.2 : 0.0;
    p.xsph_epsilon = i == 2 ? 0.3 : 0.0;
    p.integrator = (sphstab_integrator)(i % 3);
    live = 0;
    s = sphstab_scene_alloc(&p, &st);
    check_true(s != NULL, "scene %d (status %d)", i, st);
    if (s == NULL)
      continue;
    /* The warm-up plans the lazy parts (in 2D/3D the zone grid: blocks the
     * scene keeps until sphstab_scene_free). */
    check_int(sphstab_stability(s, &v, &dtm), SPHSTAB_OK, "scene %d: warm-up search", i);
    held = live;
    n = batch_calls(s, &st);
    check_int(st, SPHSTAB_OK, "scene %d: batch calls", i);
    check_true(n == 0, "scene %d (dim %d): the batch calls allocated %ld times", i, p.dim, n);
    n = cell_calls(s, &st);
    check_int(st, SPHSTAB_OK, "scene %d: cells", i);
    check_true(n == 0, "scene %d (dim %d): the cells allocated %ld times", i, p.dim, n);
    if (p.dim > 1) {
      sphstab_cell c;
      check_int(sphstab_cell_eval(s, NULL, SPHSTAB_CELL_DT_MAX, &c), SPHSTAB_OK,
                "scene %d: every-mode cell", i);
      check_true(live == held, "scene %d: the every-mode cell keeps %ld blocks", i, live - held);
    }
    sphstab_scene_free(s);
    check_true(live == 0, "scene %d: %ld blocks left after sphstab_scene_free", i, live);
  }
  sphstab_kernel_free(uk);
  test_end();
}

/* The integrator's solid (its stress arrays are a block of their own) on a
 * 2D body and a periodic 3D box under PEC: no leak and ENOMEM on each
 * failing allocation of sphstab_sim_alloc. */
static void test_sim_alloc(void)
{
  int b;
  test_begin("no leak from sphstab_sim_alloc of a solid (2D body, 3D box), on each failing allocation");
  for (b = 0; b < 2; b++) {
    sphstab_params p;
    long k;
    int st, done = 0;
    sphstab_params_init(&p);
    p.dim = b ? 3 : 2;
    p.h = 1.3;
    p.density = SPHSTAB_DENSITY_CONTINUITY;
    p.integrator = SPHSTAB_INTEGRATOR_PEC;
    p.shear_modulus = 0.3;
    p.deviatoric_prestress[0] = 0.01;
    p.deviatoric_prestress[4] = -0.01;
    p.as_epsilon = 0.3;
    for (k = 0; k < 50 && !done; k++) {
      sphstab_sim *sim;
      live = 0;
      countdown = k;
      sim = sphstab_sim_alloc(&p, b ? 6 : 12, b ? SPHSTAB_PERIODIC : SPHSTAB_FIXED_ENDS, &st);
      countdown = -1;
      if (sim != NULL) {
        check_int(sphstab_sim_step(sim, 2), SPHSTAB_OK, "steps");
        sphstab_sim_free(sim);
        done = 1;
      } else {
        check_int(st, SPHSTAB_ENOMEM, "failure %ld: status", k);
      }
      check_true(live == 0, "allocation %ld failing: %ld blocks left", k, live);
    }
    check_true(done && k >= 4, "failures injected at %ld allocations, then success", k - 1);
  }
  test_end();
}

int main(void)
{
  test_kernel_alloc();
  test_gaussian_alloc();
  test_scene_alloc();
  test_batch_alloc();
  test_sim_alloc();
  return check_summary();
}
