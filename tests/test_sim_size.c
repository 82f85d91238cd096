/* test_sim_size.c: sphstab_sim_min_size is the smallest size sphstab_sim_alloc accepts, in 1D (both boundaries) and on every lattice. */
#include "check.h"
#include "sphstab.h"

/* sim_alloc's status at n (the simulation freed). */
static int alloc_status(const sphstab_params *p, size_t n, sphstab_boundary b)
{
  int st = -1;
  sphstab_sim *sim = sphstab_sim_alloc(p, n, b, &st);
  sphstab_sim_free(sim);
  return st;
}

/* min_size n: alloc at n is OK and at n - 1 EDOM (the rule's edge, both
 * sides), for one parameter set; returns n (0 on failure). */
static size_t check_edge(const sphstab_params *p, sphstab_boundary b, const char *what)
{
  size_t n = 0;
  int st = sphstab_sim_min_size(p, b, &n);
  check_int(st, SPHSTAB_OK, "%s: min_size", what);
  if (st != SPHSTAB_OK)
    return 0;
  check_int(alloc_status(p, n, b), SPHSTAB_OK, "%s: alloc at min_size %zu", what, n);
  if (n > 1)
    check_int(alloc_status(p, n - 1, b), SPHSTAB_EDOM, "%s: alloc at min_size - 1 = %zu", what,
              n - 1);
  return n;
}

static void test_edges(void)
{
  static const char *kernels[] = {"cubic", "quintic", "wendland-c2", "quadratic"};
  static const double hdx[] = {1.0, 1.3, 1.7, 2.5};
  static const struct {
    int dim;
    sphstab_lattice l;
  } lat[] = {{1, SPHSTAB_LATTICE_CHAIN},     {2, SPHSTAB_LATTICE_SQUARE},
             {2, SPHSTAB_LATTICE_HEXAGONAL}, {3, SPHSTAB_LATTICE_CUBIC},
             {3, SPHSTAB_LATTICE_BCC},       {3, SPHSTAB_LATTICE_FCC}};
  size_t il, ik, ih;
  test_begin(
      "sphstab_sim_min_size: alloc accepts it and refuses one less (every lattice, 4 kernels, "
      "4 h/dx; 1D periodic and fixed ends)");
  for (il = 0; il < sizeof lat / sizeof lat[0]; il++)
    for (ik = 0; ik < 4; ik++)
      for (ih = 0; ih < 4; ih++) {
        sphstab_params p;
        char what[96];
        sphstab_params_init(&p);
        p.dim = lat[il].dim;
        p.lattice = lat[il].l;
        p.kernel = sphstab_kernel_find(kernels[ik]);
        p.h = hdx[ih] * p.dx;
        if (p.dim > 1)
          p.density = SPHSTAB_DENSITY_SUMMATION;
        snprintf(what, sizeof what, "dim %d lattice %d %s h/dx %g", p.dim, (int)p.lattice,
                 kernels[ik], hdx[ih]);
        check_edge(&p, SPHSTAB_PERIODIC, what);
        if (p.dim == 1) {
          strncat(what, ", fixed ends", sizeof what - strlen(what) - 1);
          check_edge(&p, SPHSTAB_FIXED_ENDS, what);
        }
      }
  test_end();
}

/* The documented example (docs/api.md, "2D and 3D"): the cubic kernel at
 * h/dx 1.3 needs n >= 6 on square, hexagonal and cubic boxes, n >= 5 on
 * BCC and FCC; by hand: reach = 2 x 1.3 + 1/4 = 2.85 dx must be below half
 * of n cell edges, cell edges 1 (square, cubic, hexagonal x), 2/sqrt 3
 * (BCC), sqrt 2 (FCC) in dx: n > 5.7, 4.94, 4.03. */
static void test_values(void)
{
  static const struct {
    int dim;
    sphstab_lattice l;
    size_t n;
  } v[] = {{2, SPHSTAB_LATTICE_SQUARE, 6},
           {2, SPHSTAB_LATTICE_HEXAGONAL, 6},
           {3, SPHSTAB_LATTICE_CUBIC, 6},
           {3, SPHSTAB_LATTICE_BCC, 5},
           {3, SPHSTAB_LATTICE_FCC, 5}};
  size_t i, n;
  sphstab_params p;
  test_begin("sphstab_sim_min_size: the values by hand (cubic, h/dx 1.3: 6 on square, hexagonal, "
             "cubic, 5 on BCC and FCC; 1D periodic and fixed ends 7); bad arguments");
  for (i = 0; i < sizeof v / sizeof v[0]; i++) {
    sphstab_params_init(&p);
    p.dim = v[i].dim;
    p.lattice = v[i].l;
    p.density = SPHSTAB_DENSITY_SUMMATION;
    p.h = 1.3;
    n = 0;
    check_true(sphstab_sim_min_size(&p, SPHSTAB_PERIODIC, &n) == SPHSTAB_OK && n == v[i].n,
               "lattice %d: n %zu, by hand %zu", (int)v[i].l, n, v[i].n);
  }
  /* 1D periodic: n dx > 2 (2.6 + 0.25) + 1 = 6.7: n = 7.  Fixed ends: the
   * 2 shells (j dx <= 2.6) and the particle itself held at each end,
   * n > 2 (2 + 1) = 6 and n >= 5.2: n = 7. */
  sphstab_params_init(&p);
  p.h = 1.3;
  check_true(sphstab_sim_min_size(&p, SPHSTAB_PERIODIC, &n) == SPHSTAB_OK && n == 7,
             "1D periodic: n %zu, by hand 7", n);
  check_true(sphstab_sim_min_size(&p, SPHSTAB_FIXED_ENDS, &n) == SPHSTAB_OK && n == 7,
             "1D fixed ends: n %zu, by hand 7", n);
  n = 42;
  check_int(sphstab_sim_min_size(NULL, SPHSTAB_PERIODIC, &n), SPHSTAB_EINVAL, "NULL params");
  check_int(sphstab_sim_min_size(&p, SPHSTAB_PERIODIC, NULL), SPHSTAB_EINVAL, "NULL n");
  check_int(sphstab_sim_min_size(&p, (sphstab_boundary)7, &n), SPHSTAB_EINVAL, "unknown boundary");
  p.h = -1.0;
  check_int(sphstab_sim_min_size(&p, SPHSTAB_PERIODIC, &n), SPHSTAB_EDOM, "h < 0");
  sphstab_params_init(&p);
  p.dim = 2;
  p.density = SPHSTAB_DENSITY_NEIGHBOUR; /* named: the default of 2D is summation */
  check_int(sphstab_sim_min_size(&p, SPHSTAB_PERIODIC, &n), SPHSTAB_ENOTSUP,
            "2D neighbour density");
  p.density = SPHSTAB_DENSITY_SUMMATION;
  check_true(n == 42, "nothing written on failure");
  /* A 2D body: kappa h = 2 dx, the held layer 3 cells (sites 0, 1, 2 dx
   * from a face), the first free site 3 dx from both faces: 8 cells. */
  check_int(sphstab_sim_min_size(&p, SPHSTAB_FIXED_ENDS, &n), SPHSTAB_OK, "2D body");
  check_true(n == 8, "2D body: %zu cells, want 8", n);
  test_end();
}

int main(void)
{
  test_edges();
  test_values();
  return check_summary();
}
