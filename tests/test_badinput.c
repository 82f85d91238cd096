/* test_badinput.c: every public analysis and kernel function on NULL, NaN, infinities, zero and negative sizes, bad enums and theta (table-driven). */
#include <limits.h>
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/*
 * The header's contract (sphstab.h): a function that can fail returns a
 * status and writes its outputs only on success; a function returning a
 * double returns NaN for invalid input; NULL pointers, unknown names and
 * enum values out of range are SPHSTAB_EINVAL, numbers outside their domain
 * (NaN, infinite, non-positive lengths, theta outside [0, pi]) SPHSTAB_EDOM,
 * dim 2 and 3 SPHSTAB_ENOTSUP.  Each case below is one bad argument with
 * every other argument valid; every output starts as a sentinel and must
 * still hold it after a failure.  tests/test_errors.c covers part of this;
 * this file covers every function and every kind of bad value.  (The
 * integrator and fit functions, sphstab_sim_* and sphstab_fit_*, are not
 * covered here.)
 */

#define SENT 12345.678
#define SENT_N ((size_t)77)

static const double nan_ = (double)NAN, inf_ = (double)INFINITY;

/* ---------------------------------------------------------------------- */
/* Analysis functions of a scene. */

typedef enum {
  F_RS,
  F_AMPLIFICATION,
  F_EIGENVALUES,
  F_GROWTH_FACTOR,
  F_GROWTH_RATE,
  F_GROWTH_SEMIDISCRETE,
  F_CRITERION,
  F_DT_MAX,
  F_MAX_GROWTH,
  F_STABILITY,
  F_GET_PARAMS,
  NFUNC
} func;

static const struct {
  const char *name;
  int takes_theta;
  int nout;          /* pointer outputs, each may be passed as NULL */
  unsigned optional; /* outputs that may be NULL (bit i): sphstab_stability's */
} funcs[NFUNC] = {
    {"sphstab_rs", 1, 2, 0},
    {"sphstab_amplification", 1, 2, 0},
    {"sphstab_eigenvalues", 1, 3, 0},
    {"sphstab_growth_factor", 1, 1, 0},
    {"sphstab_growth_rate", 1, 1, 0},
    {"sphstab_growth_semidiscrete", 1, 1, 0},
    {"sphstab_criterion", 0, 1, 0},
    {"sphstab_dt_max", 0, 1, 0},
    {"sphstab_max_growth", 0, 2, 0},
    {"sphstab_stability", 0, 2, 3},
    {"sphstab_scene_get_params", 0, 1, 0},
};

/* Outputs of one call, all sentinels to start with. */
typedef struct {
  double x, y, a[9], re[3], im[3];
  size_t n;
  sphstab_verdict v;
  sphstab_params p;
} outputs;

static void sentinels(outputs *o)
{
  int i;
  o->x = o->y = SENT;
  for (i = 0; i < 9; i++)
    o->a[i] = SENT;
  for (i = 0; i < 3; i++)
    o->re[i] = o->im[i] = SENT;
  o->n = SENT_N;
  o->v = (sphstab_verdict)77;
  memset(&o->p, 0xA5, sizeof o->p);
}

static int untouched(const outputs *o)
{
  outputs ref;
  int i, ok = o->x == SENT && o->y == SENT && o->n == SENT_N && o->v == (sphstab_verdict)77;
  for (i = 0; i < 9; i++)
    ok &= o->a[i] == SENT;
  for (i = 0; i < 3; i++)
    ok &= o->re[i] == SENT && o->im[i] == SENT;
  memset(&ref.p, 0xA5, sizeof ref.p);
  return ok && memcmp(&o->p, &ref.p, sizeof ref.p) == 0;
}

/* Call f on scene s at theta with the outputs in o, output i passed as NULL
 * when bit i of nullmask is set. */
static int call(func f, const sphstab_scene *s, double theta, unsigned nullmask, outputs *o)
{
#define OUT(i, ptr) ((nullmask >> (i)) & 1U ? NULL : (ptr))
  switch (f) {
  case F_RS:
    return sphstab_rs(s, theta, OUT(0, &o->x), OUT(1, &o->y));
  case F_AMPLIFICATION:
    return sphstab_amplification(s, theta, OUT(0, o->a), OUT(1, &o->n));
  case F_EIGENVALUES:
    return sphstab_eigenvalues(s, theta, OUT(0, o->re), OUT(1, o->im), OUT(2, &o->n));
  case F_GROWTH_FACTOR:
    return sphstab_growth_factor(s, theta, OUT(0, &o->x));
  case F_GROWTH_RATE:
    return sphstab_growth_rate(s, theta, OUT(0, &o->x));
  case F_GROWTH_SEMIDISCRETE:
    return sphstab_growth_semidiscrete(s, theta, OUT(0, &o->x));
  case F_CRITERION:
    return sphstab_criterion(s, OUT(0, &o->x));
  case F_DT_MAX:
    return sphstab_dt_max(s, OUT(0, &o->x));
  case F_MAX_GROWTH:
    return sphstab_max_growth(s, OUT(0, &o->x), OUT(1, &o->y));
  case F_STABILITY:
    return sphstab_stability(s, OUT(0, &o->v), OUT(1, &o->x));
  default:
    return sphstab_scene_get_params(s, OUT(0, &o->p));
  }
#undef OUT
}

/* theta outside [0, pi]: EDOM.  nextafter(pi, 4) is the first double above
 * the double nearest pi, which is itself below pi. */
static double bad_thetas[8];
static void init_bad_thetas(void)
{
  bad_thetas[0] = nan_;
  bad_thetas[1] = inf_;
  bad_thetas[2] = -inf_;
  bad_thetas[3] = -1e-300;
  bad_thetas[4] = -DBL_MIN;
  bad_thetas[5] = nextafter(M_PI, 4.0);
  bad_thetas[6] = 2 * M_PI;
  bad_thetas[7] = DBL_MAX;
}

static void test_analysis_table(void)
{
  static const double good_thetas[] = {0.0, -0.0, 1e-300, 1.2345, M_PI};
  sphstab_params p;
  sphstab_scene *scenes[2];
  size_t is, it;
  int f, st;
  long ncase = 0;
  test_begin(
      "analysis functions: NULL scene, each NULL output, theta outside [0, pi]; outputs untouched");
  init_bad_thetas();
  sphstab_params_init(&p);
  p.h = 1.37;
  p.alpha = 0.3;
  scenes[0] = sphstab_scene_alloc(&p, &st);
  p.density = SPHSTAB_DENSITY_CONTINUITY; /* the 3x3 path */
  scenes[1] = sphstab_scene_alloc(&p, &st);
  for (is = 0; is < 2; is++) {
    for (f = 0; f < NFUNC; f++) {
      outputs o;
      unsigned k;
      const char *name = funcs[f].name;
      /* NULL scene. */
      sentinels(&o);
      check_int(call((func)f, NULL, 1.0, 0, &o), SPHSTAB_EINVAL, "%s(NULL scene)", name);
      check_true(untouched(&o), "%s(NULL scene): outputs untouched", name);
      ncase++;
      /* Each output NULL in turn, and all of them. */
      for (k = 0; k <= (unsigned)funcs[f].nout; k++) {
        unsigned mask = k < (unsigned)funcs[f].nout ? 1U << k : (1U << funcs[f].nout) - 1U;
        int want = (mask & ~funcs[f].optional) ? SPHSTAB_EINVAL : SPHSTAB_OK;
        sentinels(&o);
        check_int(call((func)f, scenes[is], 1.0, mask, &o), want, "%s: NULL output mask %u", name,
                  mask);
        if (want != SPHSTAB_OK)
          check_true(untouched(&o), "%s: NULL output mask %u, outputs untouched", name, mask);
        ncase++;
      }
      if (!funcs[f].takes_theta)
        continue;
      for (it = 0; it < sizeof bad_thetas / sizeof bad_thetas[0]; it++) {
        sentinels(&o);
        check_int(call((func)f, scenes[is], bad_thetas[it], 0, &o), SPHSTAB_EDOM,
                  "%s(theta = %.17g)", name, bad_thetas[it]);
        check_true(untouched(&o), "%s(theta = %g): outputs untouched", name, bad_thetas[it]);
        ncase++;
      }
      /* The edges of the domain are valid (so the EDOM above is about theta). */
      for (it = 0; it < sizeof good_thetas / sizeof good_thetas[0]; it++) {
        sentinels(&o);
        check_int(call((func)f, scenes[is], good_thetas[it], 0, &o), SPHSTAB_OK, "%s(theta = %g)",
                  name, good_thetas[it]);
      }
    }
  }
  /* Scene scalars: NaN and 0 for NULL. */
  check_true(isnan(sphstab_scene_density(NULL)) && isnan(sphstab_scene_stress(NULL)) &&
                 isnan(sphstab_scene_sound_speed(NULL)),
             "scene scalars of NULL are NaN");
  check_true(sphstab_scene_shells(NULL) == 0, "shells of NULL is 0");
  sphstab_scene_free(NULL);
  printf("  %ld cases\n", ncase);
  sphstab_scene_free(scenes[0]);
  sphstab_scene_free(scenes[1]);
  test_end();
}

/* ---------------------------------------------------------------------- */
/* Parameters: sphstab_params_check, sphstab_scene_alloc, set_params. */

typedef enum {
  P_DX,
  P_H,
  P_MASS,
  P_RHO0,
  P_K,
  P_DT,
  P_ALPHA,
  P_EPSILON,
  P_DIM,
  P_FORM,
  P_DENSITY
} field;

static const char *field_name[] = {"dx",    "h",       "mass", "rho0", "bulk_modulus", "dt",
                                   "alpha", "epsilon", "dim",  "form", "density"};

static void set_field(sphstab_params *p, field f, double v)
{
  switch (f) {
  case P_DX:
    p->dx = v;
    break;
  case P_H:
    p->h = v;
    break;
  case P_MASS:
    p->mass = v;
    break;
  case P_RHO0:
    p->rho0 = v;
    break;
  case P_K:
    p->bulk_modulus = v;
    break;
  case P_DT:
    p->dt = v;
    break;
  case P_ALPHA:
    p->alpha = v;
    break;
  case P_EPSILON:
    p->epsilon = v;
    break;
  case P_DIM:
    p->dim = (int)v;
    break;
  case P_FORM:
    p->form = (sphstab_form)(int)v;
    break;
  default:
    p->density = (sphstab_density)(int)v;
    break;
  }
}

static void test_params_table(void)
{
  /* Positive lengths, mass, density, modulus and time step: NaN, +-inf, 0,
   * -0, negative: EDOM.  alpha and epsilon must be >= 0 and finite. */
  const double bad_positive[] = {nan_, inf_, -inf_, 0.0, -0.0, -1.0, -DBL_MIN, -DBL_MAX};
  const double bad_nonnegative[] = {nan_, inf_, -inf_, -1e-300, -1.0, -DBL_MAX};
  const double good_nonnegative[] = {0.0, -0.0, 2.385};
  static const struct {
    field f;
    double v;
    int want;
  } ints[] = {
      {P_DIM, 0, SPHSTAB_EINVAL},
      {P_DIM, -1, SPHSTAB_EINVAL},
      {P_DIM, 4, SPHSTAB_EINVAL},
      {P_DIM, (double)INT_MAX, SPHSTAB_EINVAL},
      {P_DIM, (double)INT_MIN, SPHSTAB_EINVAL},
      {P_DIM, 2, SPHSTAB_ENOTSUP},
      {P_DIM, 3, SPHSTAB_ENOTSUP},
      {P_FORM, -1, SPHSTAB_EINVAL},
      {P_FORM, 4, SPHSTAB_EINVAL},
      {P_FORM, (double)INT_MAX, SPHSTAB_EINVAL},
      {P_FORM, (double)INT_MIN, SPHSTAB_EINVAL},
      {P_DENSITY, -2, SPHSTAB_EINVAL}, /* -1 is SPHSTAB_DENSITY_DEFAULT */
      {P_DENSITY, 3, SPHSTAB_EINVAL},
      {P_DENSITY, (double)INT_MAX, SPHSTAB_EINVAL},
      {P_DENSITY, (double)INT_MIN, SPHSTAB_EINVAL},
  };
  sphstab_params good, q;
  sphstab_scene *s;
  size_t i;
  int f, st;
  long ncase = 0;
  test_begin(
      "parameters: each field NaN, infinite, zero, negative, enums out of range; scene unchanged");
  sphstab_params_init(&good);
  good.h = 1.37;
  /* The neighbour density named (the default of dim 1), so that dim 2 and 3
   * are the neighbour density in 2D/3D: ENOTSUP. */
  good.density = SPHSTAB_DENSITY_NEIGHBOUR;
  s = sphstab_scene_alloc(&good, &st);

  for (f = P_DX; f <= P_EPSILON; f++) {
    int positive = f <= P_DT;
    const double *bad = positive ? bad_positive : bad_nonnegative;
    size_t nbad = positive ? sizeof bad_positive / sizeof bad_positive[0]
                           : sizeof bad_nonnegative / sizeof bad_nonnegative[0];
    for (i = 0; i < nbad + (positive ? 0 : 3); i++) {
      sphstab_params p = good;
      sphstab_scene *t;
      int want = i < nbad ? SPHSTAB_EDOM : SPHSTAB_OK;
      double v = i < nbad ? bad[i] : good_nonnegative[i - nbad];
      set_field(&p, (field)f, v);
      check_int(sphstab_params_check(&p), want, "params_check(%s = %g)", field_name[f], v);
      st = -1;
      t = sphstab_scene_alloc(&p, &st);
      check_int(st, want, "scene_alloc(%s = %g)", field_name[f], v);
      check_true((t == NULL) == (want != SPHSTAB_OK), "scene_alloc(%s = %g): scene iff OK",
                 field_name[f], v);
      sphstab_scene_free(t);
      check_int(sphstab_scene_set_params(s, &p), want, "set_params(%s = %g)", field_name[f], v);
      if (want == SPHSTAB_OK) {
        check_int(sphstab_scene_set_params(s, &good), SPHSTAB_OK, "set_params back");
      } else {
        sphstab_scene_get_params(s, &q);
        check_true(q.h == good.h && q.dx == good.dx && q.rho0 == good.rho0 && q.dt == good.dt &&
                       q.alpha == good.alpha && q.mass == good.mass,
                   "set_params(%s = %g) left the scene unchanged", field_name[f], v);
      }
      ncase++;
    }
  }
  for (i = 0; i < sizeof ints / sizeof ints[0]; i++) {
    sphstab_params p = good;
    sphstab_scene *t;
    set_field(&p, ints[i].f, ints[i].v);
    check_int(sphstab_params_check(&p), ints[i].want, "params_check(%s = %g)",
              field_name[ints[i].f], ints[i].v);
    st = -1;
    t = sphstab_scene_alloc(&p, &st);
    check_true(t == NULL && st == ints[i].want, "scene_alloc(%s = %g): NULL, status %d",
               field_name[ints[i].f], ints[i].v, st);
    check_int(sphstab_scene_set_params(s, &p), ints[i].want, "set_params(%s = %g)",
              field_name[ints[i].f], ints[i].v);
    ncase++;
  }
  /* Sizes: h/dx whose support holds more than 4096 shells, and h/dx that
   * overflows or underflows. */
  {
    static const struct {
      double dx, h;
    } sz[] = {{1.0, 2049.0}, {1e-300, 1.0}, {4.9406564584124654e-324, 1.0}, {1.0, DBL_MAX}};
    for (i = 0; i < sizeof sz / sizeof sz[0]; i++) {
      sphstab_params p = good;
      p.dx = sz[i].dx;
      p.h = sz[i].h;
      check_int(sphstab_params_check(&p), SPHSTAB_EDOM, "params_check(dx %g, h %g)", p.dx, p.h);
      check_true(sphstab_scene_alloc(&p, &st) == NULL && st == SPHSTAB_EDOM, "alloc(dx %g, h %g)",
                 p.dx, p.h);
      ncase++;
    }
    /* The limit itself: 4096 shells for the cubic at h/dx = 2048 is allowed. */
    good.h = 2048.0;
    check_int(sphstab_params_check(&good), SPHSTAB_OK, "params_check at 4096 shells");
    good.h = 1.37;
  }
  check_int(sphstab_params_check(NULL), SPHSTAB_EINVAL, "params_check(NULL)");
  check_true(sphstab_scene_alloc(NULL, &st) == NULL && st == SPHSTAB_EINVAL, "scene_alloc(NULL)");
  check_true(sphstab_scene_alloc(NULL, NULL) == NULL, "scene_alloc(NULL, NULL status)");
  check_int(sphstab_scene_set_params(NULL, &good), SPHSTAB_EINVAL, "set_params(NULL scene)");
  check_int(sphstab_scene_set_params(s, NULL), SPHSTAB_EINVAL, "set_params(NULL params)");
  sphstab_params_init(NULL);
  printf("  %ld cases\n", ncase);
  sphstab_scene_free(s);
  test_end();
}

/* ---------------------------------------------------------------------- */
/* Kernel functions. */

static double user_f(double q, void *data)
{
  double t = 1 - q / 2;
  (void)data;
  return t * t * t * (1 + 1.5 * q);
}

static void test_kernel_table(void)
{
  const sphstab_kernel *k = sphstab_kernel_find("quintic");
  const double bad_u[] = {nan_, inf_, -inf_, -1e-300, -1.0, -DBL_MAX};
  const double bad_h[] = {nan_, inf_, -inf_, 0.0, -0.0, -1.0, -DBL_MAX};
  /* (odd_w2_sum also returns NaN beyond the 4096-shell limit of scenes,
   * which its documentation does not state; not tested here.) */
  const double bad_eta[] = {nan_, inf_, -inf_, 0.0, -0.0, -2.0, -DBL_MAX};
  const int bad_dim[] = {0, -1, 4, INT_MAX, INT_MIN};
  size_t i, j;
  long ncase = 0;
  test_begin("kernel functions: NULL, NaN, infinities, zero and negative values, bad dim; outputs "
             "untouched");
  /* kernel_eval: each output may be NULL (documented), so only k, dim, u, h. */
  for (j = 0; j < 4; j++) {
    for (i = 0; i < 8; i++) {
      double w = SENT, dw = SENT, d2w = SENT, u = 0.7, h = 1.3;
      int want = SPHSTAB_EDOM, st;
      const sphstab_kernel *kk = k;
      int dim = 1;
      if (j == 0 && i < sizeof bad_u / sizeof bad_u[0])
        u = bad_u[i];
      else if (j == 1 && i < sizeof bad_h / sizeof bad_h[0])
        h = bad_h[i];
      else if (j == 2 && i < sizeof bad_dim / sizeof bad_dim[0]) {
        dim = bad_dim[i];
        want = SPHSTAB_EINVAL;
      } else if (j == 3 && i == 0) {
        kk = NULL;
        want = SPHSTAB_EINVAL;
      } else
        continue;
      st = sphstab_kernel_eval(kk, dim, u, h, &w, &dw, &d2w);
      check_int(st, want, "kernel_eval(%s, dim %d, u %g, h %g)", kk ? "quintic" : "NULL", dim, u,
                h);
      check_true(w == SENT && dw == SENT && d2w == SENT, "kernel_eval: outputs untouched");
      ncase++;
    }
  }
  {
    double w = SENT;
    check_int(sphstab_kernel_eval(k, 1, 0.7, 1.3, NULL, NULL, NULL), SPHSTAB_OK,
              "all outputs NULL");
    check_int(sphstab_kernel_eval(k, 3, 0.7, 1.3, &w, NULL, NULL), SPHSTAB_OK,
              "dim 3 is a kernel dim");
    check_true(w != SENT, "written on success");
  }
  for (i = 0; i < sizeof bad_eta / sizeof bad_eta[0]; i++) {
    check_true(isnan(sphstab_odd_w2_sum(k, bad_eta[i])), "odd_w2_sum(h/dx = %g) is NaN",
               bad_eta[i]);
    ncase++;
  }
  check_true(isnan(sphstab_odd_w2_sum(NULL, 1.3)), "odd_w2_sum(NULL) is NaN");
  for (i = 0; i < sizeof bad_h / sizeof bad_h[0]; i++) {
    check_true(isnan(sphstab_h_from_support_radius(k, bad_h[i])), "h_from_support_radius(%g)",
               bad_h[i]);
    check_true(isnan(sphstab_h_from_dehnen_aly(k, 1, bad_h[i])), "h_from_dehnen_aly(%g)", bad_h[i]);
    ncase += 2;
  }
  for (i = 0; i < sizeof bad_dim / sizeof bad_dim[0]; i++) {
    check_true(isnan(sphstab_h_from_dehnen_aly(k, bad_dim[i], 1.3)), "h_from_dehnen_aly(dim %d)",
               bad_dim[i]);
    ncase++;
  }
  check_true(isnan(sphstab_h_from_support_radius(NULL, 1.3)) &&
                 isnan(sphstab_h_from_dehnen_aly(NULL, 1, 1.3)),
             "conversions of NULL are NaN");
  /* Table queries. */
  check_true(sphstab_kernel_get(sphstab_kernel_count()) == NULL &&
                 sphstab_kernel_get((size_t)-1) == NULL,
             "kernel_get out of range is NULL");
  check_true(sphstab_kernel_find(NULL) == NULL && sphstab_kernel_find("") == NULL &&
                 sphstab_kernel_find("Cubic") == NULL && sphstab_kernel_find("cubic ") == NULL,
             "kernel_find of NULL and unknown names is NULL");
  check_true(sphstab_kernel_name(NULL) == NULL, "kernel_name(NULL) is NULL");
  check_true(isnan(sphstab_kernel_support(NULL)), "kernel_support(NULL) is NaN");
  {
    sphstab_kernel_info info;
    memset(&info, 0xA5, sizeof info);
    check_int(sphstab_kernel_get_info(NULL, &info), SPHSTAB_EINVAL, "get_info(NULL kernel)");
    check_int(sphstab_kernel_get_info(k, NULL), SPHSTAB_EINVAL, "get_info(NULL info)");
    {
      sphstab_kernel_info ref;
      memset(&ref, 0xA5, sizeof ref);
      check_true(memcmp(&info, &ref, sizeof info) == 0, "get_info: info untouched");
    }
  }
  /* kernel_alloc: NULL def or f (EINVAL), support and norms out of domain
   * (EDOM); NULL on failure; status may be NULL. */
  {
    const double bad_support[] = {nan_, inf_, -inf_, 0.0, -0.0, -2.0};
    const double bad_norm[] = {nan_, inf_, -inf_, -1.0, -DBL_MIN};
    sphstab_kernel_def def;
    int st;
    memset(&def, 0, sizeof def); /* f = NULL */
    def.support = 2.0;
    st = -1;
    check_true(sphstab_kernel_alloc(NULL, &st) == NULL && st == SPHSTAB_EINVAL,
               "kernel_alloc(NULL)");
    check_true(sphstab_kernel_alloc(NULL, NULL) == NULL, "kernel_alloc(NULL, NULL status)");
    st = -1;
    check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EINVAL,
               "kernel_alloc(f NULL)");
    def.f = user_f;
    for (i = 0; i < sizeof bad_support / sizeof bad_support[0]; i++) {
      def.support = bad_support[i];
      st = -1;
      check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EDOM,
                 "kernel_alloc(support %g)", bad_support[i]);
      ncase++;
    }
    def.support = 2.0;
    for (j = 0; j < 3; j++)
      for (i = 0; i < sizeof bad_norm / sizeof bad_norm[0]; i++) {
        def.norm[0] = def.norm[1] = def.norm[2] = 0.0;
        def.norm[j] = bad_norm[i];
        st = -1;
        check_true(sphstab_kernel_alloc(&def, &st) == NULL && st == SPHSTAB_EDOM,
                   "kernel_alloc(norm[%zu] = %g)", j, bad_norm[i]);
        ncase++;
      }
    sphstab_kernel_free(NULL); /* a no-op */
  }
  printf("  %ld cases\n", ncase);
  test_end();
}

int main(void)
{
  test_analysis_table();
  test_params_table();
  test_kernel_table();
  return check_summary();
}
