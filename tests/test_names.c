/* test_names.c: the enums as data: every value of every public enum round-trips name -> value -> name, the names are sphstab-map's, unknown names are refused, near misses are named, and a caller's own list follows the same rule. */
#include <ctype.h>
#include <limits.h>

#include "check.h"
#include "sphstab.h"

/* Each kind and the _COUNT its table must have. */
static const struct {
  sphstab_enum_kind kind;
  int count; /* -1: the kernel table's */
  const char *what;
} kinds[] = {{SPHSTAB_ENUM_KERNEL, -1, "kernel"},
             {SPHSTAB_ENUM_FORM, SPHSTAB_FORM_COUNT, "form"},
             {SPHSTAB_ENUM_DENSITY, SPHSTAB_DENSITY_COUNT, "density"},
             {SPHSTAB_ENUM_LATTICE, SPHSTAB_LATTICE_COUNT, "lattice"},
             {SPHSTAB_ENUM_EOS, SPHSTAB_EOS_COUNT, "eos"},
             {SPHSTAB_ENUM_INTEGRATOR, SPHSTAB_INTEGRATOR_COUNT, "integrator"},
             {SPHSTAB_ENUM_VERDICT, SPHSTAB_VERDICT_COUNT, "verdict"},
             {SPHSTAB_ENUM_AXIS, SPHSTAB_AXIS_COUNT, "axis"},
             {SPHSTAB_ENUM_CELL_VERDICT, SPHSTAB_CELL_COUNT, "cell verdict"},
             {SPHSTAB_ENUM_MAP_AXIS, SPHSTAB_MAP_AXIS_COUNT, "map axis"},
             {SPHSTAB_ENUM_MAP_H_CONVENTION, SPHSTAB_MAP_H_COUNT, "h convention"},
             {SPHSTAB_ENUM_BOUNDARY, SPHSTAB_BOUNDARY_COUNT, "boundary"},
             {SPHSTAB_ENUM_VISCOSITY, SPHSTAB_VISC_COUNT, "viscosity"},
             {SPHSTAB_ENUM_FIELD, SPHSTAB_FIELD_COUNT, "field"},
             {SPHSTAB_ENUM_RECORD, SPHSTAB_RECORD_COUNT, "record"},
             {SPHSTAB_ENUM_PRESTRESS, SPHSTAB_PRESTRESS_COUNT, "prestress"},
             {SPHSTAB_ENUM_MAP_SHOW, SPHSTAB_MAP_SHOW_COUNT, "map show"}};
#define NKINDS (sizeof kinds / sizeof kinds[0])

/* The names sphstab-map accepted before the library had them (its option
 * table of 0.2.0; and epec, the integrator of 0.3.0), and the values they
 * must be. */
static const struct {
  sphstab_enum_kind kind;
  const char *name;
  int value;
} cli[] = {{SPHSTAB_ENUM_FORM, "paper", SPHSTAB_FORM_PAPER},
           {SPHSTAB_ENUM_FORM, "asymmetric", SPHSTAB_FORM_ASYMMETRIC},
           {SPHSTAB_ENUM_FORM, "symmetric", SPHSTAB_FORM_SYMMETRIC},
           {SPHSTAB_ENUM_FORM, "difference", SPHSTAB_FORM_DIFFERENCE},
           {SPHSTAB_ENUM_DENSITY, "neighbour", SPHSTAB_DENSITY_NEIGHBOUR},
           {SPHSTAB_ENUM_DENSITY, "summation", SPHSTAB_DENSITY_SUMMATION},
           {SPHSTAB_ENUM_DENSITY, "continuity", SPHSTAB_DENSITY_CONTINUITY},
           {SPHSTAB_ENUM_LATTICE, "default", SPHSTAB_LATTICE_DEFAULT},
           {SPHSTAB_ENUM_LATTICE, "chain", SPHSTAB_LATTICE_CHAIN},
           {SPHSTAB_ENUM_LATTICE, "square", SPHSTAB_LATTICE_SQUARE},
           {SPHSTAB_ENUM_LATTICE, "hexagonal", SPHSTAB_LATTICE_HEXAGONAL},
           {SPHSTAB_ENUM_LATTICE, "cubic", SPHSTAB_LATTICE_CUBIC},
           {SPHSTAB_ENUM_LATTICE, "bcc", SPHSTAB_LATTICE_BCC},
           {SPHSTAB_ENUM_LATTICE, "fcc", SPHSTAB_LATTICE_FCC},
           {SPHSTAB_ENUM_EOS, "linear", SPHSTAB_EOS_LINEAR},
           {SPHSTAB_ENUM_EOS, "tait", SPHSTAB_EOS_TAIT},
           {SPHSTAB_ENUM_EOS, "polytrope", SPHSTAB_EOS_POLYTROPE},
           {SPHSTAB_ENUM_INTEGRATOR, "leapfrog", SPHSTAB_INTEGRATOR_LEAPFROG},
           {SPHSTAB_ENUM_INTEGRATOR, "kdk", SPHSTAB_INTEGRATOR_KDK},
           {SPHSTAB_ENUM_INTEGRATOR, "pec", SPHSTAB_INTEGRATOR_PEC},
           {SPHSTAB_ENUM_INTEGRATOR, "epec", SPHSTAB_INTEGRATOR_EPEC},
           {SPHSTAB_ENUM_MAP_H_CONVENTION, "sphstab", SPHSTAB_MAP_H_SPHSTAB},
           {SPHSTAB_ENUM_MAP_H_CONVENTION, "support-radius", SPHSTAB_MAP_H_SUPPORT_RADIUS},
           {SPHSTAB_ENUM_MAP_H_CONVENTION, "dehnen-aly", SPHSTAB_MAP_H_DEHNEN_ALY},
           {SPHSTAB_ENUM_CELL_VERDICT, "unstable-dt", SPHSTAB_CELL_UNSTABLE_DT},
           {SPHSTAB_ENUM_VERDICT, "unstable", SPHSTAB_UNSTABLE},
           {SPHSTAB_ENUM_KERNEL, "cubic", 0},
           {SPHSTAB_ENUM_KERNEL, "wendland-c2", 3},
           {SPHSTAB_ENUM_KERNEL, "quadratic", 7}};

/* name changed as a caller may write it: upper case, '_' for '-'. */
static void variant(const char *name, char *out, size_t size)
{
  size_t i;
  for (i = 0; name[i] != '\0' && i + 1 < size; i++)
    out[i] = name[i] == '-' ? '_' : (char)toupper((unsigned char)name[i]);
  out[i] = '\0';
}

/* The near misses of name in kind, joined by '|' ("" for none). */
static const char *suggestions(sphstab_enum_kind kind, const char *name, char *buf, size_t size)
{
  const char *s;
  size_t i, n = 0;
  buf[0] = '\0';
  for (i = 0; (s = sphstab_enum_suggest(kind, name, i)) != NULL && n < size; i++)
    n += (size_t)snprintf(buf + n, size - n, "%s%s", i ? "|" : "", s);
  return buf;
}

static void check_round_trips(void)
{
  size_t k, n;
  int v, w;
  for (k = 0; k < NKINDS; k++) {
    size_t want = kinds[k].count < 0 ? sphstab_kernel_count() : (size_t)kinds[k].count;
    n = sphstab_enum_values(kinds[k].kind);
    check_true(n == want, "%s: %zu names, its _COUNT is %zu", kinds[k].what, n, want);
    for (v = 0; v < (int)n; v++) {
      const char *name = sphstab_enum_name(kinds[k].kind, v), *p;
      char up[80];
      check_true(name != NULL, "%s %d has no name", kinds[k].what, v);
      if (name == NULL)
        continue;
      for (p = name;
           *p != '\0' && (islower((unsigned char)*p) || isdigit((unsigned char)*p) || *p == '-');
           p++)
        ;
      check_true(*p == '\0' && *name != '\0', "%s '%s': lowercase, digits and '-' only",
                 kinds[k].what, name);
      w = -1;
      check_int(sphstab_enum_find(kinds[k].kind, name, &w), SPHSTAB_OK, "%s '%s' found",
                kinds[k].what, name);
      check_int(w, v, "%s '%s' reads back as its value", kinds[k].what, name);
      check_true(sphstab_enum_name(kinds[k].kind, w) == name,
                 "%s %d: value -> name -> value -> name", kinds[k].what, v);
      variant(name, up, sizeof up);
      w = -1;
      check_int(sphstab_enum_find(kinds[k].kind, up, &w), SPHSTAB_OK, "%s '%s' found",
                kinds[k].what, up);
      check_int(w, v, "%s '%s' (upper case, '_') is '%s'", kinds[k].what, up, name);
      for (w = 0; w < v; w++)
        check_true(strcmp(sphstab_enum_name(kinds[k].kind, w), name) != 0, "%s: '%s' twice",
                   kinds[k].what, name);
    }
    /* -1 is a value only of sphstab_density: SPHSTAB_DENSITY_DEFAULT, "default". */
    if (kinds[k].kind == SPHSTAB_ENUM_DENSITY) {
      const char *d = sphstab_enum_name(kinds[k].kind, -1);
      check_true(d != NULL && strcmp(d, "default") == 0, "density -1 is 'default'");
      check_int(sphstab_enum_find(kinds[k].kind, "DEFAULT", &w), SPHSTAB_OK, "density 'DEFAULT' found");
      check_int(w, SPHSTAB_DENSITY_DEFAULT, "density 'DEFAULT' is SPHSTAB_DENSITY_DEFAULT");
    } else {
      check_true(sphstab_enum_name(kinds[k].kind, -1) == NULL, "%s -1 has a name", kinds[k].what);
    }
    check_true(sphstab_enum_name(kinds[k].kind, (int)n) == NULL, "%s %zu (its count) has a name",
               kinds[k].what, n);
    check_true(sphstab_enum_name(kinds[k].kind, INT_MAX) == NULL, "%s INT_MAX has a name",
               kinds[k].what);
  }
  check_int((int)NKINDS, SPHSTAB_ENUM_COUNT, "every kind checked");
  for (k = 0; k < sizeof cli / sizeof cli[0]; k++) {
    w = -1;
    check_int(sphstab_enum_find(cli[k].kind, cli[k].name, &w), SPHSTAB_OK, "sphstab-map's '%s'",
              cli[k].name);
    check_int(w, cli[k].value, "sphstab-map's '%s'", cli[k].name);
  }
  check_true(strcmp(sphstab_enum_name(SPHSTAB_ENUM_KERNEL, 3),
                    sphstab_kernel_name(sphstab_kernel_get(3))) == 0,
             "the kernels' names are the kernel table's");
}

static void check_refusals(void)
{
  static const char *const bad[] = {"sideways", "", "paper ", " paper", "pape", "paperr", "paper-"};
  size_t i;
  int v = 12345;
  for (i = 0; i < sizeof bad / sizeof bad[0]; i++)
    check_int(sphstab_enum_find(SPHSTAB_ENUM_FORM, bad[i], &v), SPHSTAB_EINVAL, "form '%s'",
              bad[i]);
  check_int(sphstab_enum_find(SPHSTAB_ENUM_FORM, NULL, &v), SPHSTAB_EINVAL, "a NULL name");
  check_int(sphstab_enum_find(SPHSTAB_ENUM_FORM, "paper", NULL), SPHSTAB_EINVAL, "a NULL value");
  check_int(sphstab_enum_find(SPHSTAB_ENUM_KERNEL, "gaussian-8", &v), SPHSTAB_EINVAL,
            "gaussian-8 is not of the table");
  check_int(v, 12345, "a refused name writes nothing");
  check_int(sphstab_enum_find(SPHSTAB_ENUM_COUNT, "paper", &v), SPHSTAB_EINVAL, "an unknown kind");
  check_int(sphstab_enum_find((sphstab_enum_kind)-1, "paper", &v), SPHSTAB_EINVAL, "kind -1");
  check_true(sphstab_enum_values(SPHSTAB_ENUM_COUNT) == 0, "an unknown kind has no values");
  check_true(sphstab_enum_name(SPHSTAB_ENUM_COUNT, 0) == NULL, "an unknown kind has no names");
  check_true(sphstab_enum_suggest(SPHSTAB_ENUM_COUNT, "paper", 0) == NULL, "nor near misses");
  check_int(v, 12345, "nothing written");
}

static void check_suggestions(void)
{
  static const struct {
    sphstab_enum_kind kind;
    const char *name, *want;
  } near[] = {{SPHSTAB_ENUM_KERNEL, "cubci", "cubic"},
              {SPHSTAB_ENUM_KERNEL, "wendland", "wendland-c2|wendland-c4|wendland-c6"},
              {SPHSTAB_ENUM_KERNEL, "Wendland-C", "wendland-c2|wendland-c4|wendland-c6"},
              {SPHSTAB_ENUM_KERNEL, "xyzzy", ""},
              {SPHSTAB_ENUM_KERNEL, "gausian", "gaussian"},
              {SPHSTAB_ENUM_DENSITY, "sumation", "summation"},
              {SPHSTAB_ENUM_DENSITY, "sumaton", "summation"}, /* two edits */
              {SPHSTAB_ENUM_DENSITY, "smmtn", ""},            /* four */
              {SPHSTAB_ENUM_EOS, "tiat", "tait"},
              {SPHSTAB_ENUM_FORM, "asymetric", "asymmetric"},
              {SPHSTAB_ENUM_FORM, "sym", "symmetric"},
              {SPHSTAB_ENUM_INTEGRATOR, "pc", "pec"},
              {SPHSTAB_ENUM_BOUNDARY, "fixed_end", "fixed-ends"},
              {SPHSTAB_ENUM_CELL_VERDICT, "unstable-td", "unstable-dt"},
              {SPHSTAB_ENUM_MAP_H_CONVENTION, "SUPPORT", "support-radius"},
              {SPHSTAB_ENUM_LATTICE, "hexagon", "hexagonal"},
              {SPHSTAB_ENUM_LATTICE, "triangular", ""}};
  char buf[256], longname[80];
  size_t i;
  for (i = 0; i < sizeof near / sizeof near[0]; i++)
    check_true(strcmp(suggestions(near[i].kind, near[i].name, buf, sizeof buf), near[i].want) == 0,
               "near misses of '%s': '%s', want '%s'", near[i].name, buf, near[i].want);
  memset(longname, 'a', sizeof longname - 1);
  longname[sizeof longname - 1] = '\0';
  check_true(sphstab_enum_suggest(SPHSTAB_ENUM_FORM, longname, 0) == NULL, "a 79-letter name");
  check_true(sphstab_enum_suggest(SPHSTAB_ENUM_FORM, NULL, 0) == NULL, "a NULL name");
}

static void check_lists(void)
{
  static const char *const opts[] = {"--color", "--cols", "--rows", "--threads"};
  sphstab_name_list l = {opts, 4}, empty = {NULL, 0}, broken = {NULL, 2};
  size_t i = 99;
  check_int(sphstab_name_find(&l, "--ROWS", &i), SPHSTAB_OK, "--ROWS in the list");
  check_true(i == 2, "--ROWS is index %zu, want 2", i);
  check_int(sphstab_name_find(&l, "--colr", &i), SPHSTAB_EINVAL, "--colr is not in the list");
  check_true(i == 2, "a refused name writes nothing");
  check_true(strcmp(sphstab_name_suggest(&l, "--colr", 0), "--color") == 0 &&
                 strcmp(sphstab_name_suggest(&l, "--colr", 1), "--cols") == 0 &&
                 sphstab_name_suggest(&l, "--colr", 2) == NULL,
             "--colr: --color or --cols");
  check_true(strcmp(sphstab_name_suggest(&l, "--thread", 0), "--threads") == 0, "--thread");
  check_int(sphstab_name_find(&empty, "--rows", &i), SPHSTAB_EINVAL, "an empty list");
  check_true(sphstab_name_suggest(&empty, "--rows", 0) == NULL, "an empty list has no near miss");
  check_int(sphstab_name_find(&broken, "--rows", &i), SPHSTAB_EINVAL, "names NULL with count 2");
  check_true(sphstab_name_suggest(&broken, "--rows", 0) == NULL, "names NULL with count 2");
  check_int(sphstab_name_find(NULL, "--rows", &i), SPHSTAB_EINVAL, "a NULL list");
  check_int(sphstab_name_find(&l, NULL, &i), SPHSTAB_EINVAL, "a NULL name");
  check_int(sphstab_name_find(&l, "--rows", NULL), SPHSTAB_EINVAL, "a NULL index");
}

int main(void)
{
  test_begin("enums as data: every value of every kind round-trips name -> value -> name, in any "
             "case and with '_'; sphstab-map's names; a table per _COUNT");
  check_round_trips();
  test_end();
  test_begin(
      "enums as data: unknown names, kinds and values are refused (EINVAL, NULL), nothing written");
  check_refusals();
  test_end();
  test_begin("enums as data: near misses within two edits (a swap is one) or by prefix, none for a "
             "stranger");
  check_suggestions();
  test_end();
  test_begin("a caller's own list of names: the same reading and near-miss rule");
  check_lists();
  test_end();
  return check_summary();
}
