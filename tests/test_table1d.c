/* test_table1d.c: every 1D output of a fixed table of scenes, bit for bit against tests/expected/table_1d.txt. */
#include <stdint.h>
#include <stdlib.h>

#include "check.h"
#include "sphstab.h"

/*
 * The table was recorded with `test_table1d --write` before the 2D/3D
 * pipeline and must not change: the 1D results of the library are a
 * contract.  (First recorded at fbce268; re-recorded once, after the
 * scene's scale-free units and the single search behind the verdict,
 * dt_max and the fastest mode.  That change left r, s, the round-off
 * bound, the matrices, eigenvalues and growth factors bit-identical in all
 * 1152 scenes; it turned -0 into +0 in rates and criteria, moved dt_max by
 * at most 5.6e-16 and the fastest rate by at most 5.2e-13 relative (the
 * refinement's resolution), and three marginal scenes now report their
 * neutral mode at theta = 2 pi/3 with rate 0 instead of (0, 0).  Re-recorded
 * again when the 1D analysis became the one pipeline's shell source: the
 * matrices and criteria moved by round-off, at most 3.2e-16 and 4.2e-16
 * relative, -0 became +0 in s and the matrices, and continuity density's
 * eigenvalues became the closed-form roots, at most 2.2e-14 from dgeev's,
 * ties in the documented order; r, s, the bounds, factors, rates, dt_max,
 * the fastest mode and the verdicts stayed bit-identical.  Re-recorded a
 * third time when sin and cos of theta/2 became the library's own
 * (lib/core/sincos.h, within 1 ulp; glibc's differ from it in 4% of
 * arguments): in 165 of the 1152 scenes only the search's results moved,
 * dt_max by at most 5.6e-16 relative (114 scenes), the fastest rate by at
 * most 2.9e-13 (47) and its theta by at most 3.0e-8 (49: the refinement's
 * resolution of a flat maximum); r, s, the bounds, matrices, eigenvalues,
 * factors, rates at the five theta, the criteria and the verdicts stayed
 * bit-identical.)  Each line is one
 * scene: its index, an FNV-1a hash of the bits of every output (r, s, the
 * round-off bound, the amplification matrix, eigenvalues, growth factor,
 * rate and semi-discrete rate at five theta; criterion, verdict, dt_max,
 * fastest mode and rate) and dt_max in %.17g for a human reader.  A
 * difference names the scene; `test_table1d --dump N` prints its outputs.
 *
 * The comparison is exact (no tolerance): the claim is bit-identity, on a
 * machine and compiler that have not changed (x86-64 SSE2 arithmetic, no
 * contraction into fused multiply-adds, glibc's libm for what the library
 * does not compute itself).
 */

#define NTHETA 5

typedef struct {
  uint64_t h;
  int dump;
} hasher;

static void mix(hasher *hs, const char *what, double x)
{
  uint64_t b;
  size_t i;
  memcpy(&b, &x, sizeof b);
  if (hs->dump)
    printf("  %s = %a (%.17g)\n", what, x, x);
  for (i = 0; i < 8; i++) {
    hs->h ^= (b >> (8 * i)) & 0xffu;
    hs->h *= 1099511628211ull;
  }
}

static void mix_status(hasher *hs, const char *what, int st) { mix(hs, what, (double)st); }

/* Scene i of the table: every kernel, form and density, three h/dx, both
 * signs of the strain, with and without viscosity, two time steps. */
static size_t table_size(void) { return sphstab_kernel_count() * 4 * 3 * 3 * 2 * 2; }

static sphstab_params table_params(size_t i)
{
  static const double hdx[3] = {0.93, 1.37, 2.61}, strain[2] = {-0.031, 0.023};
  sphstab_params p;
  size_t n = i;
  sphstab_params_init(&p);
  p.kernel = sphstab_kernel_get(n % sphstab_kernel_count());
  n /= sphstab_kernel_count();
  p.form = (sphstab_form)(n % 4);
  n /= 4;
  p.density = (sphstab_density)(n % 3);
  n /= 3;
  p.dx = 0.731;
  p.h = hdx[n % 3] * p.dx;
  n /= 3;
  p.mass = 1.37;
  p.bulk_modulus = 2.385;
  p.rho0 = p.mass / p.dx * (1.0 - strain[n % 2]);
  n /= 2;
  p.alpha = n % 2 ? 0.43 : 0.0;
  p.epsilon = n % 2 ? 0.01 : 0.0;
  p.dt = (i % 3 == 0) ? 0.37 : 0.05;
  return p;
}

static uint64_t scene_hash(size_t i, int dump, double *dtmax_out)
{
  static const double thetas[NTHETA] = {0.0, 0.3141, 1.234567, 2.9, 3.14159265358979323846};
  sphstab_params p = table_params(i);
  hasher hs = {14695981039346656037ull, dump};
  sphstab_scene *s;
  sphstab_verdict v = SPHSTAB_STABLE;
  double x, y, a[9], re[3], im[3], dtm = 0.0;
  size_t n, t, k;
  int st;
  s = sphstab_scene_alloc(&p, &st);
  mix_status(&hs, "alloc", st);
  if (s == NULL) {
    *dtmax_out = -1.0;
    return hs.h;
  }
  mix(&hs, "rho", sphstab_scene_density(s));
  mix(&hs, "T", sphstab_scene_stress(s));
  mix(&hs, "c", sphstab_scene_sound_speed(s));
  for (t = 0; t < NTHETA; t++) {
    double th = thetas[t];
    x = y = 0.0;
    mix_status(&hs, "rs", sphstab_rs(s, th, &x, &y));
    mix(&hs, "r", x);
    mix(&hs, "s", y);
    x = 0.0;
    mix_status(&hs, "roundoff", sphstab_s_roundoff(s, th, &x));
    mix(&hs, "bound", x);
    n = 0;
    mix_status(&hs, "amp", sphstab_amplification(s, th, a, &n));
    for (k = 0; k < n * n; k++)
      mix(&hs, "a", a[k]);
    n = 0;
    mix_status(&hs, "eig", sphstab_eigenvalues(s, th, re, im, &n));
    for (k = 0; k < n; k++) {
      mix(&hs, "re", re[k]);
      mix(&hs, "im", im[k]);
    }
    x = 0.0;
    mix_status(&hs, "factor", sphstab_growth_factor(s, th, &x));
    mix(&hs, "factor", x);
    x = 0.0;
    mix_status(&hs, "rate", sphstab_growth_rate(s, th, &x));
    mix(&hs, "rate", x);
    x = 0.0;
    mix_status(&hs, "semi", sphstab_growth_semidiscrete(s, th, &x));
    mix(&hs, "semi", x);
  }
  x = 0.0;
  mix_status(&hs, "criterion", sphstab_criterion(s, &x));
  mix(&hs, "criterion", x);
  mix_status(&hs, "stability", sphstab_stability(s, &v, &dtm));
  mix(&hs, "verdict", (double)v);
  mix(&hs, "dt_max", dtm);
  x = y = 0.0;
  mix_status(&hs, "max_growth", sphstab_max_growth(s, &x, &y));
  mix(&hs, "theta_max", x);
  mix(&hs, "rate_max", y);
  sphstab_scene_free(s);
  *dtmax_out = dtm;
  return hs.h;
}

static int write_table(void)
{
  size_t i;
  for (i = 0; i < table_size(); i++) {
    double dtm;
    uint64_t h = scene_hash(i, 0, &dtm);
    printf("%zu %016llx %.17g\n", i, (unsigned long long)h, dtm);
  }
  return 0;
}

static void compare(const char *path)
{
  FILE *f = fopen(path, "r");
  size_t i, seen = 0;
  test_begin("1D outputs of a fixed table of scenes bit-identical to the recorded table");
  check_true(f != NULL, "open %s", path);
  if (f != NULL) {
    unsigned long long want;
    double wdt;
    while (fscanf(f, "%zu %llx %lg", &i, &want, &wdt) == 3) {
      double dtm;
      uint64_t got = scene_hash(i, 0, &dtm);
      check_true(got == (uint64_t)want, "scene %zu (dt_max %.17g, recorded %.17g): hash differs", i,
                 dtm, wdt);
      seen++;
    }
    fclose(f);
  }
  check_int((int)seen, (int)table_size(), "scenes in the table");
  test_end();
}

int main(int argc, char **argv)
{
  if (argc == 2 && strcmp(argv[1], "--write") == 0)
    return write_table();
  if (argc == 3 && strcmp(argv[1], "--dump") == 0) {
    double dtm;
    size_t i = (size_t)strtoul(argv[2], NULL, 10);
    if (i >= table_size())
      return 2;
    scene_hash(i, 1, &dtm);
    return 0;
  }
  if (argc != 1) {
    fprintf(stderr, "usage: test_table1d [--write | --dump N]\n");
    return 2;
  }
  compare("tests/expected/table_1d.txt");
  return check_summary();
}
