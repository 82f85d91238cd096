/* params.c: default parameters and their validation, naming the offending field. */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "core/num.h"
#include "kernel/kernel.h"
#include "kernel/lattice.h"
#include "plan/params.h"
#include "plan/solid.h"

/* The defaults (analysis.h): the paper's scene in tension. */
/* clang-format off */
static const sphstab_params defaults = {
    .size = sizeof(sphstab_params), .kernel = NULL, .dim = 1, .dx = 1.0, .h = 1.0, .mass = 1.0, .rho0 = 1.01,
    .bulk_modulus = 1.0, .alpha = 0.0, .epsilon = 0.0, .dt = 0.1, .form = SPHSTAB_FORM_PAPER,
    .density = SPHSTAB_DENSITY_DEFAULT, .lattice = SPHSTAB_LATTICE_DEFAULT, .as_epsilon = 0.0,
    .as_epsilon_c = 0.0, .as_n = 4.0, .as_dp = 0.0, .as_frozen = 0, .xsph_epsilon = 0.0,
    .eos = SPHSTAB_EOS_LINEAR, .gamma = 7.0, .background_pressure = 0.0,
    .integrator = SPHSTAB_INTEGRATOR_LEAPFROG, .shear_modulus = 0.0, .deviatoric_prestress = {0}};
/* clang-format on */

/* The function behind the header's macro, for bindings and for programs
 * that take its address. */
void(sphstab_params_init)(sphstab_params *p)
{
  if (p != NULL)
    *p = defaults;
}

sphstab_density sphstab__density_resolve(const sphstab_params *p)
{
  if (p->density != SPHSTAB_DENSITY_DEFAULT)
    return p->density;
  return p->dim == 1 ? SPHSTAB_DENSITY_NEIGHBOUR : SPHSTAB_DENSITY_SUMMATION;
}

/* The shortest struct a program may hand in: 0.3.0's, the first with
 * `size`.  A later release appends fields after deviatoric_prestress and
 * keeps this bound, so that a 0.3.0 program's shorter struct is read with
 * the new fields at their defaults. */
#define PARAMS_MIN_SIZE (offsetof(sphstab_params, deviatoric_prestress) + 9 * sizeof(double))
/* The longest a struct handed out may claim to be: a later header's
 * struct is longer than this library's by the fields it appends, never by
 * 64 KiB (this one is well under 1 KiB), and a larger size is no struct at
 * all (Fortran's -1 as an integer(c_size_t) arrives as SIZE_MAX), whose
 * tail must not be cleared. */
#define PARAMS_MAX_SIZE 65536u

int sphstab_params_init_size(sphstab_params *p, size_t size)
{
  return sphstab__params_export(&defaults, p, size);
}

static const char size_reason[] =
    "must be sizeof(sphstab_params) of a program's header (set by sphstab_params_init)";

int sphstab__params_import(const sphstab_params *p, sphstab_params *q)
{
  if (p == NULL || q == NULL)
    return SPHSTAB_EINVAL;
  if (p->size < PARAMS_MIN_SIZE || p->size > sizeof *q)
    return SPHSTAB_EINVAL;
  *q = defaults;
  memcpy(q, p, p->size);
  q->size = sizeof *q;
  return SPHSTAB_OK;
}

int sphstab__params_export(const sphstab_params *q, sphstab_params *p, size_t size)
{
  if (p == NULL || q == NULL || size < PARAMS_MIN_SIZE || size > PARAMS_MAX_SIZE)
    return SPHSTAB_EINVAL;
  if (size <= sizeof *q) {
    memcpy(p, q, size);
  } else {
    *p = *q;
    memset((char *)p + sizeof *p, 0, size - sizeof *p);
  }
  p->size = size;
  return SPHSTAB_OK;
}

/* The support radius in units of dx that 2D and 3D scenes allow: it keeps
 * the half neighbour table below SPHSTAB__ND_MAX_NB entries (about 7400 in
 * 2D, 5200 in 3D at these radii) and so every evaluation and search
 * bounded (analysis/zone.c). */
#define ND_MAX_R2 64.0
#define ND_MAX_R3 12.0

static int nonnegative(double x) { return sphstab__finite(x) && x >= 0.0; }

/* The outcome of a check: status, field and reason. */
typedef struct {
  int status;
  const char *field, *reason;
} verdict;

static int fail(verdict *v, int status, const char *field, const char *reason)
{
  v->status = status;
  v->field = field;
  v->reason = reason;
  return 0;
}

/* Every field but size: its name, place and kind, and for the numbers the
 * range numbers_ok checks; one row per field, in the order numbers_ok
 * names the first offending one. */
enum { F_DOUBLE, F_INT, F_PTR, F_TENSOR };
enum { R_ANY, R_POSITIVE, R_NONNEGATIVE };
#define FIELD(name, kind, range) #name, offsetof(sphstab_params, name), kind, range
static const struct {
  const char *name;
  size_t offset;
  unsigned char kind, range;
} fields[] = {
    {FIELD(dx, F_DOUBLE, R_POSITIVE)},
    {FIELD(h, F_DOUBLE, R_POSITIVE)},
    {FIELD(mass, F_DOUBLE, R_POSITIVE)},
    {FIELD(rho0, F_DOUBLE, R_POSITIVE)},
    {FIELD(bulk_modulus, F_DOUBLE, R_POSITIVE)},
    {FIELD(alpha, F_DOUBLE, R_NONNEGATIVE)},
    {FIELD(epsilon, F_DOUBLE, R_NONNEGATIVE)},
    {FIELD(dt, F_DOUBLE, R_POSITIVE)},
    {FIELD(as_epsilon, F_DOUBLE, R_NONNEGATIVE)},
    {FIELD(as_epsilon_c, F_DOUBLE, R_NONNEGATIVE)},
    {FIELD(as_n, F_DOUBLE, R_POSITIVE)},
    {FIELD(as_dp, F_DOUBLE, R_NONNEGATIVE)},
    {FIELD(xsph_epsilon, F_DOUBLE, R_NONNEGATIVE)},
    {FIELD(gamma, F_DOUBLE, R_POSITIVE)},
    {FIELD(shear_modulus, F_DOUBLE, R_NONNEGATIVE)},
    {FIELD(background_pressure, F_DOUBLE, R_ANY)},
    {FIELD(kernel, F_PTR, R_ANY)},
    {FIELD(dim, F_INT, R_ANY)},
    {FIELD(lattice, F_INT, R_ANY)},
    {FIELD(eos, F_INT, R_ANY)},
    {FIELD(form, F_INT, R_ANY)},
    {FIELD(density, F_INT, R_ANY)},
    {FIELD(as_frozen, F_INT, R_ANY)},
    {FIELD(integrator, F_INT, R_ANY)},
    {FIELD(deviatoric_prestress, F_TENSOR, R_ANY)},
};
#undef FIELD
/* F_INT reads the enums as int: a build where one is not int-sized fails here. */
typedef char enums_are_int_sized[sizeof(sphstab_lattice) == sizeof(int) &&
                                         sizeof(sphstab_eos) == sizeof(int) &&
                                         sizeof(sphstab_form) == sizeof(int) &&
                                         sizeof(sphstab_density) == sizeof(int) &&
                                         sizeof(sphstab_integrator) == sizeof(int)
                                     ? 1
                                     : -1];

/* The field of row i of `fields` in p, as bytes. */
static const void *field_at(const sphstab_params *p, size_t i)
{
  return (const char *)p + fields[i].offset;
}

int sphstab__params_equal(const sphstab_params *a, const sphstab_params *b)
{
  size_t i, j;
  for (i = 0; i < sizeof fields / sizeof fields[0]; i++) {
    const void *x = field_at(a, i), *y = field_at(b, i);
    switch (fields[i].kind) {
    case F_DOUBLE:
    case F_TENSOR:
      for (j = 0; j < (fields[i].kind == F_TENSOR ? 9u : 1u); j++)
        if (((const double *)x)[j] != ((const double *)y)[j])
          return 0;
      break;
    case F_INT: /* the enums are int-sized (enums_are_int_sized) */
      if (*(const int *)x != *(const int *)y)
        return 0;
      break;
    default:
      if (*(const void *const *)x != *(const void *const *)y)
        return 0;
    }
  }
  return 1;
}

int sphstab__params_state_only(const sphstab_params *a, const sphstab_params *b)
{
  sphstab_params t = *a;
  t.rho0 = b->rho0;
  t.bulk_modulus = b->bulk_modulus;
  t.dt = b->dt;
  return memcmp(&t, b, sizeof t) == 0;
}

/* The positive lengths and material constants. */
static int numbers_ok(const sphstab_params *p, verdict *v)
{
  size_t i;
  for (i = 0; i < sizeof fields / sizeof fields[0]; i++) {
    double x;
    if (fields[i].kind != F_DOUBLE || fields[i].range == R_ANY)
      continue;
    x = *(const double *)field_at(p, i);
    if (fields[i].range == R_NONNEGATIVE ? !nonnegative(x) : !sphstab__positive(x))
      return fail(v, SPHSTAB_EDOM, fields[i].name,
                  fields[i].range == R_NONNEGATIVE ? "must be finite and >= 0"
                                                   : "must be finite and > 0");
  }
  return 1;
}

/* log2 of the largest factor n f^n of the artificial stress a scene plans
 * (remedies_ok). */
#define AS_LOG2_MAX 900.0

/* The remedy fields beyond their ranges (numbers_ok has checked that they
 * are finite and of the right sign): the artificial stress divides by
 * W(dp, h), which must be positive, so dp (as_dp, or dx) must lie inside
 * the kernel's support. */
static int remedies_ok(const sphstab_params *p, const sphstab_kernel *k, verdict *v)
{
  if (p->as_epsilon > 0.0 || p->as_epsilon_c > 0.0) {
    double dp = p->as_dp > 0.0 ? p->as_dp : p->dx, f[3], f1[3];
    sphstab__kernel_f(k, p->dim, dp / p->h, f);
    if (!(f[0] > 0.0) || !sphstab__finite(f[0]))
      return fail(v, SPHSTAB_EDOM, "as_dp",
                  "W(dp, h) must be > 0: dp (as_dp, or dx when as_dp is 0) must lie inside the "
                  "kernel's support");
    /* The factor f^n, f = W(r) / W(dp), is largest at the nearest
     * neighbour r = dx on every lattice; the AS terms carry n f^n times
     * the kernel's sums, which a scene forms in units where they are of
     * order one: beyond 2^AS_LOG2_MAX they would overflow, in every
     * dimension (in logarithms: f^n itself may not be representable). */
    sphstab__kernel_f(k, p->dim, p->dx / p->h, f1);
    if (f1[0] > 0.0 && log2(p->as_n) + p->as_n * (log2(f1[0]) - log2(f[0])) > AS_LOG2_MAX)
      return fail(v, SPHSTAB_EDOM, "as_n",
                  "the artificial stress's factor n (W(dx) / W(dp))^n must be below 2^900 (a "
                  "smaller as_n, or as_dp nearer dx)");
  }
  return 1;
}

/* The deviatoric prestress: finite, and of the shape dim reads (1D: xx
 * alone; 2D, plane strain: xx, xy = yx, yy, with zz either 0 or -(xx + yy);
 * 3D: symmetric and traceless), each to 64 eps of its largest entry, so
 * that a tensor formed by rotating or subtracting a trace passes.  An entry
 * dim does not read must be 0: it would be ignored. */
static int prestress_ok(const sphstab_params *p, verdict *v)
{
  static const char name[] = "deviatoric_prestress";
  const double *s = p->deviatoric_prestress;
  double big = 0.0, tol;
  int i;
  for (i = 0; i < 9; i++) {
    if (!sphstab__finite(s[i]))
      return fail(v, SPHSTAB_EDOM, name, "must be finite");
    if (fabs(s[i]) > big)
      big = fabs(s[i]);
  }
  tol = 64.0 * DBL_EPSILON * big;
  if (p->dim == 1) {
    for (i = 1; i < 9; i++)
      if (s[i] != 0.0)
        return fail(v, SPHSTAB_EINVAL, name,
                    "in 1D only [0] (xx) is read: the other entries must be 0");
    return 1;
  }
  if (fabs(s[1] - s[3]) > tol || fabs(s[2] - s[6]) > tol || fabs(s[5] - s[7]) > tol)
    return fail(v, SPHSTAB_EDOM, name, "must be symmetric ([1] = [3], [2] = [6], [5] = [7])");
  if (p->dim == 2) {
    if (s[2] != 0.0 || s[5] != 0.0 || s[6] != 0.0 || s[7] != 0.0)
      return fail(v, SPHSTAB_EINVAL, name,
                  "in 2D (plane strain) xz and yz are not read: [2], [5], [6], [7] must be 0");
    if (s[8] != 0.0 && fabs(s[8] + s[0] + s[4]) > tol)
      return fail(v, SPHSTAB_EDOM, name, "in 2D zz ([8]) is -(xx + yy), or 0 to imply it");
    return 1;
  }
  if (fabs(s[0] + s[4] + s[8]) > tol)
    return fail(v, SPHSTAB_EDOM, name, "must be traceless ([0] + [4] + [8] = 0)");
  return 1;
}

/* The reason of a lattice of another dimension than dim, by the lattice's
 * dimension and dim (each minus 1): what the lattice is and which fit
 * (lattice.c's table in 1D, 2D and 3D; SPHSTAB_LATTICE_DEFAULT always
 * fits). */
static const char *const mismatch[3][3] = {
    {NULL, "is the 1D chain; in 2D use square or hexagonal",
     "is the 1D chain; in 3D use cubic, bcc or fcc"},
    {"is a 2D lattice; in 1D use chain", NULL, "is a 2D lattice; in 3D use cubic, bcc or fcc"},
    {"is a 3D lattice; in 1D use chain", "is a 3D lattice; in 2D use square or hexagonal", NULL},
};

/* Structural errors (EINVAL) first, then numbers (EDOM), then what the
 * analysis does not cover (ENOTSUP), so that the most basic problem is the
 * one reported. */
static verdict check(const sphstab_params *given)
{
  verdict v = {SPHSTAB_OK, NULL, NULL};
  const sphstab_kernel *k;
  const sphstab__lattice *L;
  sphstab_params full;
  const sphstab_params *p = &full;
  if (given == NULL) {
    fail(&v, SPHSTAB_EINVAL, "params", "is NULL");
    return v;
  }
  if (sphstab__params_import(given, &full) != SPHSTAB_OK) {
    fail(&v, SPHSTAB_EINVAL, "size", size_reason);
    return v;
  }
  if (p->dim < 1 || p->dim > 3) {
    fail(&v, SPHSTAB_EINVAL, "dim", "must be 1, 2 or 3");
    return v;
  }
  if ((int)p->form < (int)SPHSTAB_FORM_PAPER || (int)p->form > (int)SPHSTAB_FORM_DIFFERENCE) {
    fail(&v, SPHSTAB_EINVAL, "form", "is not a sphstab_form");
    return v;
  }
  if ((int)p->density < (int)SPHSTAB_DENSITY_DEFAULT ||
      (int)p->density > (int)SPHSTAB_DENSITY_CONTINUITY) {
    fail(&v, SPHSTAB_EINVAL, "density", "is not a sphstab_density");
    return v;
  }
  if ((int)p->lattice < (int)SPHSTAB_LATTICE_DEFAULT ||
      (int)p->lattice >= (int)SPHSTAB_LATTICE_COUNT) {
    fail(&v, SPHSTAB_EINVAL, "lattice", "is not a sphstab_lattice");
    return v;
  }
  if ((int)p->eos < 0 || (int)p->eos >= (int)SPHSTAB_EOS_COUNT) {
    fail(&v, SPHSTAB_EINVAL, "eos", "is not a sphstab_eos");
    return v;
  }
  if ((int)p->integrator < 0 || (int)p->integrator >= (int)SPHSTAB_INTEGRATOR_COUNT) {
    fail(&v, SPHSTAB_EINVAL, "integrator", "is not a sphstab_integrator");
    return v;
  }
  /* P_b belongs to the Tait equation only: with another EOS a nonzero
   * value would be silently ignored, so it is a wrong combination, as a
   * lattice of another dimension is.  A value that is not a number at all
   * is named as such first (it is not "nonzero"). */
  if (!sphstab__finite(p->background_pressure) && p->eos != SPHSTAB_EOS_TAIT) {
    fail(&v, SPHSTAB_EDOM, "background_pressure",
         "must be finite (and 0 with another eos than tait)");
    return v;
  }
  if (p->background_pressure != 0.0 && p->eos != SPHSTAB_EOS_TAIT) {
    fail(&v, SPHSTAB_EINVAL, "background_pressure",
         "applies to the Tait equation of state only (must be 0 with another eos)");
    return v;
  }
  if (p->as_frozen != 0 && p->as_frozen != 1) {
    fail(&v, SPHSTAB_EINVAL, "as_frozen", "must be 0 or 1");
    return v;
  }
  L = sphstab__lattice_get(sphstab__lattice_resolve(p));
  if (L->dim != p->dim) {
    fail(&v, SPHSTAB_EINVAL, "lattice", mismatch[L->dim - 1][p->dim - 1]);
    return v;
  }
  if (!numbers_ok(p, &v))
    return v;
  if (!prestress_ok(p, &v))
    return v;
  if (!sphstab__finite(p->background_pressure)) {
    fail(&v, SPHSTAB_EDOM, "background_pressure", "must be finite");
    return v;
  }
  k = p->kernel ? p->kernel : sphstab__kernel_default();
  if (!sphstab__positive(p->h / p->dx) ||
      sphstab__shell_count(k->kappa, p->h / p->dx) == (size_t)-1) {
    fail(&v, SPHSTAB_EDOM, "h",
         "h/dx must be finite and > 0, with kappa h/dx below 4097 (at most 4096 shells)");
    return v;
  }
  if (!remedies_ok(p, k, &v))
    return v;
  if (sphstab__params_solid(p) && p->xsph_epsilon > 0.0) {
    fail(&v, SPHSTAB_ENOTSUP, "xsph_epsilon",
         "XSPH with the elastic solid's stress is not analysed: xsph_epsilon must be 0 when "
         "shear_modulus or deviatoric_prestress is set");
    return v;
  }
  if (p->dim > 1 && p->density == SPHSTAB_DENSITY_NEIGHBOUR) {
    fail(&v, SPHSTAB_ENOTSUP, "density",
         "the neighbour-volume density exists in 1D only (use summation or continuity)");
    return v;
  }
  if (p->dim > 1 && !(k->kappa * (p->h / p->dx) <= (p->dim == 2 ? ND_MAX_R2 : ND_MAX_R3))) {
    fail(&v, SPHSTAB_EDOM, "h",
         p->dim == 2 ? "kappa h/dx must be at most 64 in 2D (the neighbour table's bound)"
                     : "kappa h/dx must be at most 12 in 3D (the neighbour table's bound)");
    return v;
  }
  return v;
}

int sphstab_params_check(const sphstab_params *p) { return check(p).status; }

int sphstab_params_check_field(const sphstab_params *p, const char **field, const char **reason)
{
  verdict v = check(p);
  if (field)
    *field = v.field;
  if (reason)
    *reason = v.reason;
  return v.status;
}
